<mujoco model="hard-v2-296">
  <compiler angle="radian"/>
  <visual><global offwidth="640" offheight="640"/><headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6"/></visual>
  <default><geom contype="0" conaffinity="0"/></default>
  <asset>
    <material name="ground" rgba="0.45 0.38 0.30 1"/>
    <material name="bark" rgba="0.40 0.28 0.18 1"/>
    <material name="leaf" rgba="0.18 0.45 0.16 1"/>
    <material name="avocado" rgba="0.22 0.32 0.10 1"/>
    <material name="peduncle" rgba="0.50 0.42 0.20 1"/>
    <material name="board" rgba="0.75 0.70 0.60 1"/>
  </asset>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="2 2 0.01" material="ground"/>
    <geom name="pot" type="box" size="0.07 0.07 0.015" pos="0.01 -0.5 0.015" material="bark"/>
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.32187" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.32187 -0.0699942 -0.447486 0.52002" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0699942 -0.447486 0.52002 -0.0793933 -0.333037 0.628424" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0793933 -0.333037 0.628424 -0.12921 -0.285941 0.678401" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0793933 -0.333037 0.628424 -0.0633621 -0.275069 0.651358" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0793933 -0.333037 0.628424 -0.0782173 -0.285334 0.708541" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0699942 -0.447486 0.52002 -0.169996 -0.379732 0.579541" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.169996 -0.379732 0.579541 -0.235145 -0.371863 0.643464" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.169996 -0.379732 0.579541 -0.19865 -0.307995 0.644362" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.169996 -0.379732 0.579541 -0.243484 -0.357882 0.614128" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0699942 -0.447486 0.52002 -0.177527 -0.444232 0.624361" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.177527 -0.444232 0.624361 -0.239215 -0.466764 0.721716" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.177527 -0.444232 0.624361 -0.270313 -0.441906 0.668844" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.177527 -0.444232 0.624361 -0.204107 -0.421002 0.730912" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.32187 -0.022373 -0.618177 0.454844" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.022373 -0.618177 0.454844 -0.0846707 -0.71627 0.468774" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0846707 -0.71627 0.468774 -0.105263 -0.790003 0.44719" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0846707 -0.71627 0.468774 -0.153482 -0.772925 0.458687" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0846707 -0.71627 0.468774 -0.141652 -0.755566 0.511437" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.022373 -0.618177 0.454844 -0.0504906 -0.738032 0.474319" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0504906 -0.738032 0.474319 -0.0394474 -0.832664 0.485171" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0504906 -0.738032 0.474319 -0.118852 -0.807477 0.453369" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0504906 -0.738032 0.474319 -0.0884929 -0.79426 0.51518" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.022373 -0.618177 0.454844 -0.136754 -0.678502 0.516327" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.136754 -0.678502 0.516327 -0.216694 -0.682377 0.589412" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.136754 -0.678502 0.516327 -0.179044 -0.745456 0.598051" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.32187 0.0767316 -0.526432 0.48733" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0767316 -0.526432 0.48733 0.0761593 -0.554934 0.601742" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0761593 -0.554934 0.601742 0.0956522 -0.528011 0.66689" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0761593 -0.554934 0.601742 0.118933 -0.566216 0.663591" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0761593 -0.554934 0.601742 0.0483255 -0.538858 0.678146" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0767316 -0.526432 0.48733 0.122155 -0.444601 0.594442" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.122155 -0.444601 0.594442 0.186437 -0.36354 0.635106" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.122155 -0.444601 0.594442 0.171785 -0.432498 0.674158" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.122155 -0.444601 0.594442 0.131171 -0.370217 0.639867" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.0483255 -0.538858 0.678146 0.0109906 -0.388877 0.670803" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0603505 0.0242313 0.001" pos="-0.256473 -0.342241 0.6621" quat="0.171775 -0.195163 -0.275158 -0.925577" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.065617 0.0259594 0.001" pos="0.237482 -0.414754 0.617921" quat="0.812133 -0.574953 0.0547477 -0.0828897" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0885376 0.0362723 0.001" pos="-0.20601 -0.609975 0.659649" quat="0.718509 0.126413 -0.398969 0.555507" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108294 0.0459283 0.001" pos="-0.265469 -0.360009 0.777531" quat="0.612227 0.136781 -0.201667 0.752197" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0982681 0.0391483 0.001" pos="-0.174727 -0.777639 0.454701" quat="0.0196639 0.18585 -0.17496 -0.966676" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11462 0.0391043 0.001" pos="-0.0956635 -0.84167 0.622381" quat="0.879563 0.219102 -0.199439 -0.372274" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0674515 0.0247412 0.001" pos="-0.139104 -0.813273 0.374852" quat="0.213446 0.566217 0.207852 -0.768529" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0918628 0.0309474 0.001" pos="-0.208046 -0.342867 0.718117" quat="0.251651 -0.233846 0.0788764 -0.935824" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0969587 0.038368 0.001" pos="-0.133208 -0.787548 0.346891" quat="0.313126 0.504001 0.317063 -0.739869" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0966642 0.0315891 0.001" pos="-0.192316 -0.225271 0.610118" quat="0.390921 -0.242211 0.236581 0.855888" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0569516 0.0215494 0.001" pos="0.083041 -0.351202 0.59435" quat="0.409362 0.155146 0.675999 0.592771" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0863237 0.0305978 0.001" pos="0.213027 -0.578171 0.627955" quat="0.901521 -0.389337 0.188218 0.0158478" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0694026 0.0247837 0.001" pos="-0.19695 -0.751494 0.395093" quat="0.296658 -0.321721 0.452392 0.777066" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117315 0.0376497 0.001" pos="-0.121564 -0.858465 0.57363" quat="0.836298 0.0209308 0.0565518 -0.54495" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.121777 0.0397145 0.001" pos="-0.305218 -0.329594 0.719547" quat="0.339275 -0.123581 -0.208617 0.9089" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0834458 0.0289881 0.001" pos="-0.101432 -0.203378 0.595656" quat="0.546586 -0.0888243 0.398795 0.73097" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0489791 0.0175411 0.001" pos="-0.129018 -0.79858 0.388407" quat="0.538772 0.155171 0.75427 -0.341648" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0638455 0.0239303 0.001" pos="-0.291421 -0.367208 0.592603" quat="0.0625575 -0.253288 0.0851736 0.961601" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0791844 0.0318535 0.001" pos="-0.299858 -0.534368 0.696759" quat="0.371401 0.200312 -0.127395 -0.897612" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0642415 0.0265542 0.001" pos="-0.244459 -0.332761 0.704089" quat="0.249644 -0.385523 -0.160396 -0.873684" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.11916 0.0394057 0.001" pos="-0.170276 -0.867828 0.532099" quat="0.308623 -0.350957 0.132537 -0.874079" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0625107 0.0241566 0.001" pos="-0.0911852 -0.227849 0.710489" quat="0.738749 0.435457 0.00952346 0.514331" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0428251 0.0183175 0.001" pos="-0.14686 -0.800902 0.491504" quat="0.439687 -0.405484 0.147582 -0.787704" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0707553 0.0256252 0.001" pos="-0.0919123 -0.809118 0.428705" quat="0.528499 0.19071 0.348933 -0.750043" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119013 0.05 0.001" pos="0.00259509 -0.253751 0.546583" quat="0.886487 -0.0720727 0.343922 0.301104" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.107431 0.0409057 0.001" pos="0.147584 -0.529257 0.739729" quat="0.415942 -0.500593 0.162177 -0.741685" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0910816 0.0399256 0.001" pos="-0.0158961 -0.255531 0.56607" quat="0.761453 -0.433718 0.193633 0.441117" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0475303 0.0171392 0.001" pos="-0.062832 -0.836673 0.483447" quat="0.757119 0.237206 0.0372939 -0.607547" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119655 0.05 0.001" pos="-0.0891165 -0.855978 0.577937" quat="0.261692 -0.521259 0.172386 -0.793782" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0442324 0.0151716 0.001" pos="0.182856 -0.368628 0.662632" quat="0.800824 -0.548816 -0.227686 -0.0751051" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0699248 0.0266946 0.001" pos="-0.227946 -0.616446 0.534416" quat="0.429568 0.0202785 0.264965 0.863049" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112618 0.038216 0.001" pos="0.0852149 -0.39285 0.741638" quat="0.133431 0.562538 -0.138537 0.804086" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0610667 0.0208257 0.001" pos="-0.180733 -0.820457 0.485764" quat="0.16299 -0.179794 -0.193176 -0.95068" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.114455 0.05 0.001" pos="0.208787 -0.367873 0.751322" quat="0.762564 0.23065 -0.559973 0.227436" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.048289 0.0204051 0.001" pos="-0.115199 -0.824094 0.469054" quat="0.282992 0.416931 -0.108236 -0.856953" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104817 0.0372927 0.001" pos="-0.203874 -0.366444 0.691385" quat="0.210756 -0.215187 0.224175 -0.926834" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.108965 0.0385543 0.001" pos="0.056817 -0.255011 0.651668" quat="0.890775 0.443195 0.0368098 0.0935026" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0765689 0.0323774 0.001" pos="-0.112324 -0.800472 0.593691" quat="0.832442 0.345333 -0.241601 -0.359743" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0411801 0.0150562 0.001" pos="-0.151112 -0.801296 0.411965" quat="0.629573 0.317335 0.35731 -0.612589" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0743336 0.027567 0.001" pos="-0.312394 -0.364007 0.656953" quat="0.476393 -0.193698 -0.199448 0.834117" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0797749 0.0316165 0.001" pos="-0.137123 -0.361075 0.760493" quat="0.911862 0.145452 -0.116003 0.365916" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0870139 0.0314831 0.001" pos="-0.0879422 -0.892733 0.418515" quat="0.786681 0.0175671 0.216843 -0.577758" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.106391 0.0461504 0.001" pos="0.0748416 -0.635043 0.747291" quat="0.741145 0.244788 -0.505669 -0.367534" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0650253 0.023667 0.001" pos="0.104382 -0.489762 0.699027" quat="0.822113 0.38427 -0.0531004 0.41671" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0927001 0.0356689 0.001" pos="-0.0324304 -0.852844 0.41823" quat="0.774478 -0.470747 0.344755 -0.244387" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.114084 0.0388456 0.001" pos="0.0527371 -0.810911 0.531848" quat="0.943929 0.0420453 -0.238688 -0.224185" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0775527 0.0268504 0.001" pos="-0.115909 -0.768936 0.661522" quat="0.916939 -0.0173146 -0.371213 -0.145342" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0725524 0.0226298 0.001" pos="0.147584 -0.372107 0.725846" quat="0.677269 0.367478 -0.566782 0.29159" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107199 0.0430132 0.001" pos="-0.116007 -0.873962 0.527473" quat="0.673266 -0.389414 0.238823 -0.581406" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.046661 0.0192192 0.001" pos="-0.269691 -0.472925 0.715145" quat="0.593847 -0.229942 -0.478452 -0.604613" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0794245 0.0283675 0.001" pos="-0.0655395 -0.271484 0.731288" quat="0.840717 0.0429858 -0.473159 0.259744" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0837519 0.0278537 0.001" pos="-0.099598 -0.86005 0.501187" quat="0.5818 0.268774 -0.560218 -0.52481" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0534857 0.0171457 0.001" pos="-0.28876 -0.380816 0.688738" quat="0.544015 0.209192 0.0227913 0.81226" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0637666 0.0220034 0.001" pos="-0.127414 -0.744419 0.65179" quat="0.761102 0.467013 -0.405915 0.194563" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0939136 0.034026 0.001" pos="-0.174634 -0.75548 0.560635" quat="0.16268 0.235431 -0.0474584 0.957003" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0416618 0.0164582 0.001" pos="-0.233906 -0.385139 0.696321" quat="0.373493 -0.177192 -0.300491 0.859541" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104389 0.0317559 0.001" pos="0.0624233 -0.873797 0.446154" quat="0.962866 0.0514148 0.155041 -0.214961" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0725025 0.0301566 0.001" pos="-0.19387 -0.254646 0.628438" quat="0.0839363 -0.351393 -0.297829 0.883615" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0891679 0.039024 0.001" pos="-0.289887 -0.734831 0.540634" quat="0.309867 0.168307 0.185635 -0.917167" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0807437 0.0246305 0.001" pos="-0.153624 -0.320693 0.747197" quat="0.153824 -0.289186 -0.015845 -0.9447" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107734 0.0385416 0.001" pos="-0.307069 -0.748712 0.539457" quat="0.359275 0.052399 0.447227 -0.817413" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.086869 0.0295806 0.001" pos="0.265985 -0.410448 0.64226" quat="0.871494 -0.450396 0.0911308 0.171283" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107337 0.0361261 0.001" pos="-0.198847 -0.861826 0.518631" quat="0.269222 -0.278804 -0.0101516 -0.921784" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0679737 0.0214869 0.001" pos="-0.113014 -0.79553 0.43488" quat="0.297235 0.326294 0.0771184 -0.894" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0827373 0.0321234 0.001" pos="-0.298533 -0.326592 0.541884" quat="0.279015 -0.340314 0.221514 0.870212" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.11012 0.0397939 0.001" pos="-0.161003 -0.721416 0.682155" quat="0.738711 -0.290052 -0.460209 -0.397975" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113029 0.05 0.001" pos="-0.126119 -0.234154 0.745845" quat="0.351501 0.381844 -0.207935 0.829099" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0474131 0.015 0.001" pos="-0.278944 -0.449218 0.730223" quat="0.49771 -0.427943 -0.509844 -0.556065" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0744527 0.0251084 0.001" pos="0.241306 -0.488439 0.667893" quat="0.906061 0.26009 -0.0558107 -0.329079" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123799 0.0435548 0.001" pos="-0.0717329 -0.163628 0.710041" quat="0.840826 -0.00793203 -0.140483 0.522698" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0616062 0.019161 0.001" pos="-0.13014 -0.758329 0.405792" quat="-0.109296 -0.420715 -0.39904 0.807354" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0443348 0.0168481 0.001" pos="-0.216559 -0.380306 0.635287" quat="0.21849 -0.342284 -0.143127 -0.902562" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0598003 0.0238253 0.001" pos="-0.166431 -0.302356 0.614948" quat="-0.00829597 -0.254665 -0.290667 0.922274" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0657849 0.0213947 0.001" pos="-0.142237 -0.45124 0.769568" quat="0.611594 -0.705693 -0.054638 -0.353504" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.111059 0.0450809 0.001" pos="-0.193829 -0.815841 0.453563" quat="0.0343325 0.259881 -0.284281 -0.922208" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0804612 0.0284995 0.001" pos="0.220238 -0.310414 0.563356" quat="0.778653 -0.265965 0.322897 0.467654" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0677426 0.0265032 0.001" pos="-0.285805 -0.683351 0.544901" quat="0.0060454 0.270988 -0.00184066 -0.962562" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0692223 0.0253224 0.001" pos="-0.254603 -0.291562 0.645679" quat="0.522164 0.299418 0.345869 0.719769" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0840093 0.029637 0.001" pos="0.217853 -0.406195 0.699783" quat="0.886161 -0.0092966 -0.458331 -0.0675692" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.119794 0.0389697 0.001" pos="-0.0854961 -0.286354 0.796865" quat="0.770108 -0.15602 -0.614389 -0.0715392" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0428747 0.0182029 0.001" pos="-0.0851398 -0.842214 0.461972" quat="0.785861 -0.237226 0.00985559 -0.571007" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0845695 0.0372786 0.001" pos="-0.161249 -0.86471 0.491135" quat="0.651693 -0.156726 -0.0697041 -0.738833" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0778087 0.0323766 0.001" pos="-0.26556 -0.38273 0.730192" quat="0.51821 -0.14995 -0.490351 0.684492" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116128 0.0361555 0.001" pos="0.181314 -0.258701 0.557239" quat="0.670873 -0.182057 0.257883 0.67103" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0422942 0.018263 0.001" pos="-0.28023 -0.409906 0.715323" quat="0.623714 0.156321 -0.506306 0.574629" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0699859 0.0272331 0.001" pos="-0.0479657 -0.209689 0.685754" quat="0.815999 0.110665 0.224869 0.520897" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.112286 0.0493387 0.001" pos="0.160968 -0.398645 0.747238" quat="0.775876 0.164903 -0.598514 0.112266" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123044 0.0472212 0.001" pos="-0.191056 -0.766357 0.440013" quat="0.0459928 0.169349 0.0103804 -0.984428" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118872 0.0445364 0.001" pos="-0.138583 -0.876287 0.374925" quat="0.736207 0.116814 0.333346 -0.577264" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0473357 0.0185465 0.001" pos="-0.161825 -0.805539 0.437344" quat="0.177131 0.0662219 0.145215 -0.97116" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0615845 0.0253729 0.001" pos="-0.135894 -0.779029 0.386559" quat="0.382094 0.341093 0.551799 -0.658162" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110465 0.0377913 0.001" pos="-0.20129 -0.274772 0.702396" quat="0.686102 0.314695 -0.141731 0.640425" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0905337 0.0406189 0.001" pos="0.0200481 -0.251553 0.714374" quat="0.918122 0.35066 0.0145217 0.184063" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0617261 0.0189513 0.001" pos="-0.163787 -0.694461 0.643232" quat="0.655365 0.290968 -0.473622 0.511387" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120441 0.0421533 0.001" pos="-0.170411 -0.400756 0.74589" quat="0.801481 -0.0692902 -0.569595 -0.168489" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0512763 0.0191763 0.001" pos="-0.137807 -0.293112 0.734504" quat="0.0816042 -0.209897 -0.146737 -0.963199" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0402177 0.0165522 0.001" pos="-0.192964 -0.29218 0.587376" quat="0.611226 -0.26061 0.122908 0.737142" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.122382 0.0475765 0.001" pos="-0.251945 -0.292339 0.725319" quat="0.568975 0.0464846 0.10233 0.814638" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120628 0.0467549 0.001" pos="-0.224686 -0.347324 0.771524" quat="0.558761 -0.302991 -0.539609 -0.552091" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0839165 0.0270085 0.001" pos="-0.113037 -0.84146 0.435765" quat="0.2718 0.287269 -0.142717 -0.907322" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0473802 0.0203826 0.001" pos="0.0322323 -0.486263 0.651368" quat="0.542544 0.106164 0.221971 0.803184" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106379 0.0433335 0.001" pos="-0.0904657 -0.188789 0.570402" quat="0.525665 -0.334705 0.145079 0.768506" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.10805 0.0402602 0.001" pos="-0.0190639 -0.88823 0.378264" quat="0.764109 -0.00468765 0.569019 -0.303864" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0472918 0.0176527 0.001" pos="0.00812013 -0.584505 0.688395" quat="0.280464 -0.303345 0.479444 -0.774245" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110737 0.0368547 0.001" pos="-0.271531 -0.258968 0.552334" quat="0.540432 -0.160585 0.151963 0.81182" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0773893 0.026292 0.001" pos="-0.0642258 -0.878919 0.409999" quat="0.479628 0.370164 0.267597 -0.749217" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.111197 0.0422316 0.001" pos="-0.3074 -0.348069 0.668145" quat="0.066189 -0.177104 0.0583115 -0.980231" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.102179 0.04145 0.001" pos="-0.236921 -0.284879 0.63227" quat="0.0295448 -0.198811 0.121661 0.972008" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.068712 0.0233967 0.001" pos="0.0678647 -0.531988 0.711741" quat="0.30342 0.433399 -0.163001 0.832786" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0503857 0.0208042 0.001" pos="-0.139159 -0.778169 0.401731" quat="0.0433276 0.442364 -0.0578213 -0.89392" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0954039 0.0347646 0.001" pos="-0.0943412 -0.844533 0.53097" quat="0.791573 0.0864206 -0.247866 -0.551821" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0644869 0.0226761 0.001" pos="0.0286131 -0.864311 0.459011" quat="0.84232 0.467569 0.0490573 -0.263569" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0940208 0.0381984 0.001" pos="-0.246318 -0.58515 0.571849" quat="0.502121 -0.112483 -0.206897 0.832115" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.114266 0.0491215 0.001" pos="-0.333078 -0.546888 0.683251" quat="0.370003 -0.00595704 0.41549 -0.830921" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0526647 0.0169883 0.001" pos="-0.128247 -0.750163 0.635257" quat="0.777396 -0.476731 -0.276384 -0.303307" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0554575 0.0177189 0.001" pos="-0.0463603 -0.865128 0.541626" quat="0.312129 -0.600117 0.0988413 -0.72984" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.044827 0.015 0.001" pos="-0.208797 -0.732889 0.613562" quat="0.702138 0.0797172 -0.437382 -0.556188" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0559641 0.0203185 0.001" pos="-0.189149 -0.32907 0.707416" quat="0.736434 -0.0744611 -0.641439 -0.201686" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.105439 0.0440211 0.001" pos="0.0384092 -0.570782 0.744145" quat="0.118049 -0.453921 -0.152924 -0.869847" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.110786 0.048283 0.001" pos="0.244206 -0.318735 0.619999" quat="0.957346 0.181123 0.118688 0.191302" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0441306 0.015 0.001" pos="0.156808 -0.601812 0.638994" quat="0.911048 0.177736 0.0923854 -0.360369" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.108562 0.0329523 0.001" pos="-0.294146 -0.595711 0.553876" quat="0.405102 -0.0241065 0.253284 0.878156" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0941127 0.0410541 0.001" pos="0.109784 -0.308098 0.599759" quat="0.555443 -0.0549537 0.0241497 0.829385" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0837568 0.033764 0.001" pos="-0.17248 -0.222827 0.617863" quat="0.318305 -0.408401 -0.156588 0.841053" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0493528 0.015 0.001" pos="0.140507 -0.391557 0.712717" quat="0.403204 0.307261 -0.0897099 0.857304" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0999831 0.0325397 0.001" pos="-0.297483 -0.35456 0.721551" quat="0.305982 0.0182423 0.188648 0.932981" material="leaf"/>
    <geom name="spare_0" type="sphere" size="0.001" pos="50 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_1" type="sphere" size="0.001" pos="51 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_2" type="sphere" size="0.001" pos="52 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_3" type="sphere" size="0.001" pos="53 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_4" type="sphere" size="0.001" pos="54 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_5" type="sphere" size="0.001" pos="55 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_6" type="sphere" size="0.001" pos="56 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_7" type="sphere" size="0.001" pos="57 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_8" type="sphere" size="0.001" pos="58 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_9" type="sphere" size="0.001" pos="59 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_10" type="sphere" size="0.001" pos="60 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_11" type="sphere" size="0.001" pos="61 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_12" type="sphere" size="0.001" pos="62 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_13" type="sphere" size="0.001" pos="63 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_14" type="sphere" size="0.001" pos="64 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_15" type="sphere" size="0.001" pos="65 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_16" type="sphere" size="0.001" pos="66 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_17" type="sphere" size="0.001" pos="67 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_18" type="sphere" size="0.001" pos="68 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_19" type="sphere" size="0.001" pos="69 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_20" type="sphere" size="0.001" pos="70 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_21" type="sphere" size="0.001" pos="71 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_22" type="sphere" size="0.001" pos="72 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_23" type="sphere" size="0.001" pos="73 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_24" type="sphere" size="0.001" pos="74 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_25" type="sphere" size="0.001" pos="75 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_26" type="sphere" size="0.001" pos="76 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_27" type="sphere" size="0.001" pos="77 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_28" type="sphere" size="0.001" pos="78 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_29" type="sphere" size="0.001" pos="79 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_30" type="sphere" size="0.001" pos="80 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_31" type="sphere" size="0.001" pos="81 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_32" type="sphere" size="0.001" pos="82 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_33" type="sphere" size="0.001" pos="83 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_34" type="sphere" size="0.001" pos="84 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_35" type="sphere" size="0.001" pos="85 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_36" type="sphere" size="0.001" pos="86 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_37" type="sphere" size="0.001" pos="87 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_38" type="sphere" size="0.001" pos="88 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_39" type="sphere" size="0.001" pos="89 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_40" type="sphere" size="0.001" pos="90 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_41" type="sphere" size="0.001" pos="91 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_42" type="sphere" size="0.001" pos="92 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_43" type="sphere" size="0.001" pos="93 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_44" type="sphere" size="0.001" pos="94 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_45" type="sphere" size="0.001" pos="95 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_46" type="sphere" size="0.001" pos="96 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_47" type="sphere" size="0.001" pos="97 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_48" type="sphere" size="0.001" pos="98 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_49" type="sphere" size="0.001" pos="99 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_50" type="sphere" size="0.001" pos="100 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_51" type="sphere" size="0.001" pos="101 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_52" type="sphere" size="0.001" pos="102 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_53" type="sphere" size="0.001" pos="103 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_54" type="sphere" size="0.001" pos="104 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_55" type="sphere" size="0.001" pos="105 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_56" type="sphere" size="0.001" pos="106 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_57" type="sphere" size="0.001" pos="107 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_58" type="sphere" size="0.001" pos="108 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_59" type="sphere" size="0.001" pos="109 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_60" type="sphere" size="0.001" pos="110 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_61" type="sphere" size="0.001" pos="111 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_62" type="sphere" size="0.001" pos="112 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_63" type="sphere" size="0.001" pos="113 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_64" type="sphere" size="0.001" pos="114 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_65" type="sphere" size="0.001" pos="115 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_66" type="sphere" size="0.001" pos="116 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_67" type="sphere" size="0.001" pos="117 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_68" type="sphere" size="0.001" pos="118 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_69" type="sphere" size="0.001" pos="119 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_70" type="sphere" size="0.001" pos="120 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_71" type="sphere" size="0.001" pos="121 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_72" type="sphere" size="0.001" pos="122 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_73" type="sphere" size="0.001" pos="123 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_74" type="sphere" size="0.001" pos="124 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_75" type="sphere" size="0.001" pos="125 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_76" type="sphere" size="0.001" pos="126 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_77" type="sphere" size="0.001" pos="127 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_78" type="sphere" size="0.001" pos="128 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_79" type="sphere" size="0.001" pos="129 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_80" type="sphere" size="0.001" pos="130 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_81" type="sphere" size="0.001" pos="131 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_82" type="sphere" size="0.001" pos="132 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_83" type="sphere" size="0.001" pos="133 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_84" type="sphere" size="0.001" pos="134 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_85" type="sphere" size="0.001" pos="135 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_86" type="sphere" size="0.001" pos="136 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_87" type="sphere" size="0.001" pos="137 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_88" type="sphere" size="0.001" pos="138 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_89" type="sphere" size="0.001" pos="139 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_90" type="sphere" size="0.001" pos="140 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_91" type="sphere" size="0.001" pos="141 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_92" type="sphere" size="0.001" pos="142 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_93" type="sphere" size="0.001" pos="143 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_94" type="sphere" size="0.001" pos="144 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_95" type="sphere" size="0.001" pos="145 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_96" type="sphere" size="0.001" pos="146 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_97" type="sphere" size="0.001" pos="147 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_98" type="sphere" size="0.001" pos="148 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_99" type="sphere" size="0.001" pos="149 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_100" type="sphere" size="0.001" pos="150 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_101" type="sphere" size="0.001" pos="151 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_102" type="sphere" size="0.001" pos="152 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_103" type="sphere" size="0.001" pos="153 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_104" type="sphere" size="0.001" pos="154 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_105" type="sphere" size="0.001" pos="155 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_106" type="sphere" size="0.001" pos="156 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_107" type="sphere" size="0.001" pos="157 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_108" type="sphere" size="0.001" pos="158 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_109" type="sphere" size="0.001" pos="159 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_110" type="sphere" size="0.001" pos="160 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_111" type="sphere" size="0.001" pos="161 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_112" type="sphere" size="0.001" pos="162 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_113" type="sphere" size="0.001" pos="163 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_114" type="sphere" size="0.001" pos="164 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_115" type="sphere" size="0.001" pos="165 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_116" type="sphere" size="0.001" pos="166 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_117" type="sphere" size="0.001" pos="167 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_118" type="sphere" size="0.001" pos="168 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_119" type="sphere" size="0.001" pos="169 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_120" type="sphere" size="0.001" pos="170 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_121" type="sphere" size="0.001" pos="171 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_122" type="sphere" size="0.001" pos="172 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_123" type="sphere" size="0.001" pos="173 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_124" type="sphere" size="0.001" pos="174 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_125" type="sphere" size="0.001" pos="175 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_126" type="sphere" size="0.001" pos="176 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_127" type="sphere" size="0.001" pos="177 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_128" type="sphere" size="0.001" pos="178 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_129" type="sphere" size="0.001" pos="179 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_130" type="sphere" size="0.001" pos="180 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_131" type="sphere" size="0.001" pos="181 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_132" type="sphere" size="0.001" pos="182 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_133" type="sphere" size="0.001" pos="183 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_134" type="sphere" size="0.001" pos="184 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_135" type="sphere" size="0.001" pos="185 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_136" type="sphere" size="0.001" pos="186 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_137" type="sphere" size="0.001" pos="187 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_138" type="sphere" size="0.001" pos="188 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_139" type="sphere" size="0.001" pos="189 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_140" type="sphere" size="0.001" pos="190 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_141" type="sphere" size="0.001" pos="191 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_142" type="sphere" size="0.001" pos="192 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_143" type="sphere" size="0.001" pos="193 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_144" type="sphere" size="0.001" pos="194 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_145" type="sphere" size="0.001" pos="195 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_146" type="sphere" size="0.001" pos="196 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_147" type="sphere" size="0.001" pos="197 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_148" type="sphere" size="0.001" pos="198 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_149" type="sphere" size="0.001" pos="199 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_150" type="sphere" size="0.001" pos="200 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_151" type="sphere" size="0.001" pos="201 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_152" type="sphere" size="0.001" pos="202 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_153" type="sphere" size="0.001" pos="203 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_154" type="sphere" size="0.001" pos="204 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_155" type="sphere" size="0.001" pos="205 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_156" type="sphere" size="0.001" pos="206 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_157" type="sphere" size="0.001" pos="207 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_158" type="sphere" size="0.001" pos="208 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_159" type="sphere" size="0.001" pos="209 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0214969 -0.364691 0.584908" quat="0.992246 0.12207 0.023375 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200542 0.0200542 0.0197206" pos="0 0 -0.00640134" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137429 0.0137429 0.0177038" pos="0 0 0.0084182" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.024122 -0.00162414 -0.00030196 0.045619" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00162414 -0.00030196 0.045619 -0.00649655 -0.00120784 0.067116" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00649655 -0.00120784 0.067116 -0.0146172 -0.00271764 0.088613" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0394015 0.0189989 0.611959" xyaxes="-0.996808 0.0798331 0 -0.0103857 -0.129677 0.991502" fovy="69.4"/>
  </worldbody>
</mujoco>
