<mujoco model="hard-v1-102">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.260449" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.260449 0.0840165 -0.465524 0.423589" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0840165 -0.465524 0.423589 0.0953374 -0.405828 0.551089" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0953374 -0.405828 0.551089 0.0856915 -0.331733 0.620385" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0953374 -0.405828 0.551089 0.114567 -0.340708 0.605932" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0953374 -0.405828 0.551089 0.092264 -0.340051 0.608199" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0840165 -0.465524 0.423589 0.19804 -0.424591 0.501028" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.19804 -0.424591 0.501028 0.266675 -0.404262 0.590501" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.19804 -0.424591 0.501028 0.243215 -0.340688 0.560789" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.19804 -0.424591 0.501028 0.288263 -0.391467 0.517531" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.260449 -0.0769946 -0.51756 0.482836" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0769946 -0.51756 0.482836 -0.13638 -0.555215 0.635894" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.13638 -0.555215 0.635894 -0.149451 -0.540545 0.766435" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.13638 -0.555215 0.635894 -0.169857 -0.59768 0.725358" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.13638 -0.555215 0.635894 -0.201483 -0.594772 0.716692" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0769946 -0.51756 0.482836 -0.174692 -0.574297 0.619626" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.174692 -0.574297 0.619626 -0.236717 -0.648939 0.682493" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.174692 -0.574297 0.619626 -0.271093 -0.636424 0.681228" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.174692 -0.574297 0.619626 -0.22117 -0.637841 0.726912" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0769946 -0.51756 0.482836 -0.215162 -0.484719 0.593855" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.215162 -0.484719 0.593855 -0.297605 -0.396933 0.65717" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.215162 -0.484719 0.593855 -0.263439 -0.466972 0.698068" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.260449 0.0527097 -0.652641 0.515657" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0527097 -0.652641 0.515657 0.115537 -0.811909 0.614432" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.115537 -0.811909 0.614432 0.2011 -0.893918 0.677411" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.115537 -0.811909 0.614432 0.117415 -0.919582 0.702251" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0527097 -0.652641 0.515657 0.0108124 -0.764125 0.664096" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0108124 -0.764125 0.664096 0.0396472 -0.812282 0.793897" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0108124 -0.764125 0.664096 -0.0221921 -0.885913 0.722769" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0108124 -0.764125 0.664096 0.0328471 -0.81418 0.797674" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.138474 -0.552866 0.656799 0.0219603 -0.363052 0.651532" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0696933 0.0288691 0.001" pos="0.0530308 -0.873453 0.733344" quat="0.817646 0.0323734 0.0679529 -0.57078" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0490135 0.0152709 0.001" pos="-0.219089 -0.650732 0.705528" quat="0.768316 0.1255 -0.546951 -0.307873" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0406659 0.0160942 0.001" pos="-0.31146 -0.493217 0.692701" quat="0.23137 0.0635107 -0.15809 -0.957832" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.112363 0.0482892 0.001" pos="0.00446981 -0.259001 0.565741" quat="0.344726 -0.19037 -0.037832 0.918418" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0651649 0.0199385 0.001" pos="0.171775 -0.328016 0.512111" quat="0.482076 -0.083811 -0.0294068 0.871616" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0722886 0.0259671 0.001" pos="0.354425 -0.445673 0.500106" quat="0.852487 -0.390189 0.234636 -0.256834" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.069014 0.0236697 0.001" pos="0.196011 -0.939932 0.717105" quat="0.856881 -0.48359 -0.0222014 -0.17721" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0565939 0.0229471 0.001" pos="0.161764 -0.924824 0.716886" quat="0.544354 -0.171409 -0.420053 -0.705587" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0593145 0.0184737 0.001" pos="0.194113 -0.292613 0.589078" quat="0.39211 0.126013 -0.199688 0.889098" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0941885 0.0299472 0.001" pos="-0.140615 -0.593208 0.798974" quat="0.838004 0.140601 -0.52432 0.0554001" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.117358 0.05 0.001" pos="-0.0676379 -0.791467 0.868564" quat="0.148516 0.269552 -0.218515 0.926032" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0760405 0.0304336 0.001" pos="0.278063 -0.885807 0.633879" quat="0.9396 0.256297 0.223323 -0.0398738" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.107621 0.0377449 0.001" pos="-0.191001 -0.516375 0.783789" quat="0.879739 -0.146399 -0.349533 -0.287147" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.103526 0.0406948 0.001" pos="0.360316 -0.341477 0.549541" quat="0.975389 0.216429 0.0418678 -0.00462819" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108822 0.0429654 0.001" pos="-0.250817 -0.635437 0.610444" quat="0.365132 0.0923532 0.426833 -0.82217" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0945765 0.0311344 0.001" pos="0.0598687 -0.937485 0.767334" quat="0.929545 -0.0572919 -0.214208 -0.294583" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.056614 0.0242422 0.001" pos="0.0303045 -0.870302 0.751097" quat="0.631574 0.30191 -0.241933 -0.671888" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0871129 0.0276567 0.001" pos="0.040829 -0.982519 0.677745" quat="0.350005 0.0498847 0.213022 -0.91084" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0572173 0.019739 0.001" pos="-0.261531 -0.644223 0.659028" quat="0.178925 0.228946 -0.294389 -0.910442" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.109987 0.0356687 0.001" pos="-0.297743 -0.348061 0.547591" quat="0.522293 -0.28756 0.199451 0.777649" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.118829 0.0486548 0.001" pos="0.251955 -0.843775 0.780973" quat="0.607609 0.602292 -0.225748 0.465933" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0436373 0.0193902 0.001" pos="-0.261801 -0.624781 0.726405" quat="0.256102 0.439356 -0.104619 0.854654" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0515099 0.018032 0.001" pos="-0.26727 -0.350634 0.69105" quat="0.843438 0.00801525 -0.312942 0.436594" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0810578 0.0331916 0.001" pos="-0.256323 -0.576411 0.638086" quat="0.0194925 0.192304 0.0365304 -0.980462" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0454484 0.0203227 0.001" pos="-0.00618416 -0.785168 0.832752" quat="0.299943 0.298869 -0.11513 0.898586" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0638746 0.0202886 0.001" pos="-0.28841 -0.619867 0.695238" quat="0.0310231 -0.0199556 0.548535 0.835314" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109283 0.0423145 0.001" pos="-0.355832 -0.670723 0.597031" quat="0.0258939 0.39802 -0.290093 -0.869917" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.040589 0.0181398 0.001" pos="0.0333028 -0.870723 0.714786" quat="0.931997 -0.120113 -0.102378 -0.326304" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0899693 0.0295562 0.001" pos="0.0119705 -0.964903 0.662667" quat="0.765719 0.276408 0.173844 -0.554122" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.102514 0.0438478 0.001" pos="-0.270341 -0.73589 0.684744" quat="0.459306 0.282534 -0.121947 -0.833272" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104141 0.0327851 0.001" pos="0.337872 -0.324816 0.499404" quat="0.951635 0.167676 0.237501 0.0993435" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0873185 0.0377321 0.001" pos="-0.324852 -0.581744 0.745585" quat="0.144848 0.446024 0.304765 0.828975" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0514183 0.0156665 0.001" pos="-0.28209 -0.695292 0.652505" quat="0.371553 0.528357 -0.368653 -0.668493" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0877417 0.0308377 0.001" pos="-0.19351 -0.487033 0.770617" quat="0.904805 -0.147116 -0.363067 -0.166932" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0692017 0.0217262 0.001" pos="0.295663 -0.350949 0.450993" quat="0.743091 -0.344555 0.264395 0.50911" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.045687 0.0160762 0.001" pos="-0.30873 -0.495895 0.673042" quat="0.216815 -0.00270428 0.168164 -0.961616" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0412854 0.017085 0.001" pos="0.0213053 -0.865494 0.793567" quat="0.579521 0.0349044 -0.0439163 -0.813024" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.104464 0.0437984 0.001" pos="-0.320898 -0.305735 0.583602" quat="0.593535 -0.224119 0.2415 0.734278" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0748844 0.0261981 0.001" pos="-0.254764 -0.552743 0.718777" quat="0.333854 0.272905 -0.0063457 0.902233" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0983883 0.0345966 0.001" pos="-0.0945517 -0.55135 0.785408" quat="0.878978 0.128925 -0.397934 0.228963" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0792025 0.0333153 0.001" pos="-0.156524 -0.700654 0.754289" quat="0.9164 0.0577416 -0.180773 -0.352418" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0706775 0.0223458 0.001" pos="-0.252493 -0.570195 0.757232" quat="0.374397 0.350809 -0.00105575 0.858347" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.118803 0.0423589 0.001" pos="-0.00217007 -0.964136 0.689643" quat="0.226969 0.0515455 -0.222524 -0.946737" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0803994 0.0315617 0.001" pos="-0.182808 -0.672456 0.587838" quat="0.698193 0.160953 0.163461 -0.67816" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0986161 0.0391178 0.001" pos="0.046223 -0.969403 0.687309" quat="0.893495 0.052405 0.150017 -0.420017" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0592896 0.0180936 0.001" pos="-0.216055 -0.542927 0.708173" quat="0.0426178 0.0628804 -0.106561 0.9914" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0939689 0.0396218 0.001" pos="0.161153 -0.984606 0.651022" quat="0.619029 0.0391934 0.0652211 -0.781673" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.120487 0.05 0.001" pos="-0.285226 -0.745465 0.676278" quat="0.511311 -0.0114334 0.373543 -0.773884" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0757121 0.025801 0.001" pos="0.336316 -0.448246 0.551261" quat="0.891834 0.25998 -0.294119 -0.224802" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.111082 0.0363782 0.001" pos="0.0625913 -0.226085 0.555566" quat="0.517067 -0.375545 -0.0598181 0.766831" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0909609 0.0371983 0.001" pos="-0.126156 -0.906279 0.724856" quat="0.0970616 -0.000552749 -0.0958589 -0.990651" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0976043 0.0409389 0.001" pos="0.000263348 -0.958918 0.644634" quat="0.653371 0.400542 0.10924 -0.633039" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121912 0.0374978 0.001" pos="-0.365595 -0.644794 0.639312" quat="-0.0342895 -0.150242 -0.27273 0.949668" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0531329 0.018708 0.001" pos="-0.0347003 -0.802566 0.788703" quat="0.0387922 -0.223385 -0.0711487 -0.971356" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.123933 0.05 0.001" pos="0.0407214 -0.902145 0.814162" quat="0.0469928 0.471197 0.0155016 0.880639" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.065331 0.024698 0.001" pos="-0.0814274 -0.834656 0.720783" quat="0.0458282 -0.170173 0.0340431 -0.983759" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0678499 0.0210782 0.001" pos="0.187259 -0.898874 0.751994" quat="0.434653 -0.533453 -0.356445 -0.632022" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0969863 0.0407549 0.001" pos="0.0258896 -0.719303 0.845977" quat="0.662805 0.135253 -0.34756 0.649306" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0728576 0.0228886 0.001" pos="-0.170907 -0.703516 0.711649" quat="0.842087 -0.171158 0.0753732 -0.505879" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0978181 0.029767 0.001" pos="0.336187 -0.326722 0.507119" quat="0.88066 -0.410277 0.129999 0.198016" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0884868 0.0305549 0.001" pos="-0.0949091 -0.618648 0.80532" quat="0.791872 -0.367853 -0.0255698 -0.486795" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.108209 0.0428632 0.001" pos="-0.304328 -0.651902 0.585792" quat="0.190285 0.273866 0.10435 -0.936963" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0689755 0.0253644 0.001" pos="-0.199362 -0.551009 0.733097" quat="0.677494 0.123727 -0.486059 0.537997" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0666805 0.0288193 0.001" pos="-0.206305 -0.659873 0.612637" quat="0.588625 0.118404 0.125636 -0.789758" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.098717 0.0361071 0.001" pos="-0.0518634 -0.876065 0.747692" quat="0.408725 -0.0733768 0.0348922 -0.909034" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0837727 0.0358684 0.001" pos="-0.211473 -0.689363 0.695475" quat="0.645275 -0.136371 0.285587 -0.695315" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117836 0.0498695 0.001" pos="-0.188905 -0.684213 0.799146" quat="0.806754 -0.144678 -0.50655 -0.267625" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.064251 0.021869 0.001" pos="-0.160652 -0.614634 0.787731" quat="0.598809 -0.258589 0.0376186 -0.757063" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0811842 0.0253611 0.001" pos="-0.256201 -0.631623 0.702366" quat="0.208713 0.0584828 0.255221 -0.942274" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0837829 0.0360543 0.001" pos="-0.272194 -0.620908 0.771009" quat="0.281711 0.594366 -0.268443 0.70378" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0642728 0.0212368 0.001" pos="-0.172518 -0.466969 0.761661" quat="0.550038 -0.20949 -0.366433 0.720624" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118563 0.0436204 0.001" pos="-0.00407805 -0.351186 0.700033" quat="0.1353 -0.347899 -0.229738 -0.898822" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0891806 0.0352611 0.001" pos="0.15075 -0.268718 0.577959" quat="0.638366 -0.628895 -0.18306 0.404312" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0888175 0.0358695 0.001" pos="0.168208 -0.992288 0.68184" quat="0.583111 0.0395999 -0.0913323 -0.806271" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0479508 0.0192502 0.001" pos="0.293115 -0.37998 0.460492" quat="0.708412 -0.468147 0.309597 0.42795" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.124051 0.0388029 0.001" pos="-0.27397 -0.393773 0.780935" quat="0.672513 0.264247 -0.595816 0.350576" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0508048 0.0205432 0.001" pos="-0.263182 -0.678986 0.699657" quat="0.26139 0.317277 -0.339051 -0.8462" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0727239 0.0316244 0.001" pos="-0.259716 -0.324978 0.69007" quat="0.845847 0.0223303 -0.208749 0.490376" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0809404 0.031988 0.001" pos="-0.254792 -0.557619 0.744165" quat="0.221936 0.0843925 -0.0854285 0.967638" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0989806 0.0315489 0.001" pos="-0.371546 -0.445376 0.671783" quat="0.106131 -0.0967237 0.0830587 0.986145" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0729598 0.0230691 0.001" pos="0.0415576 -0.27803 0.572382" quat="0.454664 -0.0700096 0.314077 0.830503" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0731047 0.0253563 0.001" pos="-0.252759 -0.336122 0.625834" quat="0.788262 -0.107668 0.024483 0.605352" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0638006 0.0273926 0.001" pos="0.23857 -0.930237 0.620473" quat="0.863657 0.119182 0.352309 -0.340251" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0408559 0.0156638 0.001" pos="-0.279728 -0.627938 0.661206" quat="0.0807303 -0.0705799 0.211964 0.971377" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114626 0.0362866 0.001" pos="-0.106192 -0.938708 0.644593" quat="0.131101 0.3857 -0.335287 -0.849488" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0730371 0.0327688 0.001" pos="-0.249472 -0.716679 0.704227" quat="0.759721 -0.164344 -0.0519572 -0.62699" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.120691 0.0381639 0.001" pos="-0.296734 -0.546354 0.714889" quat="0.209331 0.292484 0.00959887 0.933028" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.111714 0.0485844 0.001" pos="-0.359221 -0.616797 0.686484" quat="0.127855 0.0161814 0.00235607 0.991658" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101131 0.0314059 0.001" pos="0.0163746 -0.724039 0.862204" quat="0.581993 0.260547 -0.228587 0.735628" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0705011 0.0298867 0.001" pos="0.254243 -0.460886 0.653347" quat="0.583375 -0.294912 -0.273214 -0.70573" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0708473 0.0302816 0.001" pos="-0.275028 -0.361064 0.731826" quat="0.700803 0.374659 -0.358598 0.48981" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0998635 0.0331151 0.001" pos="-0.304931 -0.571033 0.678505" quat="0.131762 -0.106253 0.308547 0.936028" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.10581 0.0408814 0.001" pos="-0.140738 -0.90904 0.725417" quat="0.0895871 -0.036656 0.269666 -0.958077" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0503972 0.0185696 0.001" pos="0.0800756 -0.858774 0.790083" quat="0.915681 -0.150392 0.121266 -0.352428" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.043839 0.0165027 0.001" pos="0.170363 -0.911024 0.710723" quat="0.973375 0.0717184 -0.207086 -0.0671824" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0861188 0.035519 0.001" pos="-0.210088 -0.393723 0.741864" quat="0.823238 0.287621 -0.104822 0.478085" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124622 0.05 0.001" pos="-0.374398 -0.331076 0.56094" quat="0.132189 -0.455548 -0.275035 0.836276" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0884265 0.0329891 0.001" pos="-0.195666 -0.411346 0.750754" quat="0.902147 -0.0763167 -0.324503 0.273871" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.107789 0.0448371 0.001" pos="0.168585 -0.243484 0.568459" quat="0.442007 0.0270594 -0.0157833 0.896464" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122279 0.0471619 0.001" pos="-0.173533 -0.409885 0.753752" quat="0.57599 0.265338 0.242834 0.734073" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0732388 0.0256552 0.001" pos="-0.164283 -0.622056 0.796801" quat="0.644856 -0.0107965 -0.254762 -0.720514" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0541898 0.0198904 0.001" pos="-0.265778 -0.594864 0.691129" quat="-0.0905481 0.164856 -0.475921 -0.859141" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0875503 0.0359127 0.001" pos="-0.0176897 -0.889673 0.749949" quat="0.538871 -0.0356086 0.0592346 -0.839548" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0434932 0.0182802 0.001" pos="0.226909 -0.927967 0.63746" quat="0.784287 0.324828 0.240477 -0.470693" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0690338 0.0207627 0.001" pos="-0.290986 -0.593069 0.740202" quat="-0.0860355 0.533409 0.486017 0.686921" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0866773 0.0313565 0.001" pos="-0.113695 -0.894177 0.766326" quat="0.0551946 -0.216764 -0.0602362 -0.972799" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0756113 0.0332462 0.001" pos="0.301175 -0.336585 0.547639" quat="0.862072 -0.176161 0.0510541 0.472434" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.108956 0.0393308 0.001" pos="-0.327907 -0.615771 0.677106" quat="-0.0156864 0.0427176 -0.407656 -0.912001" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119056 0.05 0.001" pos="0.35874 -0.303709 0.503712" quat="0.952545 0.153422 0.240569 0.106048" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0646035 0.0284788 0.001" pos="-0.177752 -0.697577 0.70777" quat="0.787057 -0.314057 0.190338 -0.495662" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0515295 0.0212423 0.001" pos="0.00449458 -0.750004 0.793628" quat="0.517315 0.277937 -0.198703 0.784635" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0827492 0.0332745 0.001" pos="0.0817074 -0.263204 0.551386" quat="0.623004 -0.238154 0.153434 0.729114" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.104615 0.0433861 0.001" pos="0.307257 -0.440777 0.419433" quat="0.849823 0.311714 0.334881 -0.261705" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0738121 0.026487 0.001" pos="-0.0696596 -0.511453 0.786929" quat="0.895248 0.37948 -0.0772194 0.22037" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.113351 0.0411519 0.001" pos="-0.125175 -0.919442 0.663897" quat="0.00138312 0.288204 -0.65162 -0.70166" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0643146 0.0195712 0.001" pos="0.317619 -0.354261 0.584679" quat="0.981703 0.0727841 -0.158998 -0.0753695" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0912491 0.035498 0.001" pos="-0.190362 -0.736739 0.661915" quat="0.791693 -0.218792 0.212878 -0.529184" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0508938 0.0163476 0.001" pos="-0.263284 -0.399869 0.701494" quat="0.754484 0.150822 -0.553492 0.318832" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0586556 0.0212935 0.001" pos="0.132519 -0.352591 0.66478" quat="0.888084 0.127703 -0.441316 0.015428" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0838514 0.0323756 0.001" pos="-0.302837 -0.313162 0.604952" quat="0.652159 -0.219605 0.167247 0.706039" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0825893 0.0252015 0.001" pos="0.0469871 -0.285096 0.547622" quat="0.492478 -0.144928 0.216631 0.830381" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0550234 0.0171897 0.001" pos="-0.330453 -0.452893 0.683435" quat="0.0495936 -0.137938 -0.404242 0.90283" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0617812 0.0188351 0.001" pos="-0.307478 -0.626935 0.676478" quat="0.11033 0.0236586 0.314034 0.942682" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0615546 0.0275899 0.001" pos="0.18431 -0.316197 0.588354" quat="0.947766 -0.244754 0.062892 0.194627" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0448188 0.015723 0.001" pos="0.217746 -0.375115 0.60122" quat="0.296588 0.436287 0.113213 0.841945" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0613789 0.0195447 0.001" pos="-0.239597 -0.542046 0.685867" quat="0.697932 -0.13726 -0.218503 -0.668062" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0466393 0.0153077 0.001" pos="0.142173 -0.912 0.675695" quat="0.546044 -0.0784884 -0.240267 -0.798716" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0725867 0.0243392 0.001" pos="0.166951 -0.35321 0.622615" quat="0.963193 -0.0814553 -0.240701 0.087672" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0920633 0.0286373 0.001" pos="-0.137769 -0.685768 0.768151" quat="0.929252 0.11241 -0.26801 -0.228092" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.103288 0.0442673 0.001" pos="0.25486 -0.255646 0.483163" quat="0.68621 -0.307262 0.16088 0.639393" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.109627 0.0332656 0.001" pos="0.307166 -0.842759 0.662631" quat="0.985454 -0.0462594 0.0168884 0.162653" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0460692 0.017068 0.001" pos="0.24173 -0.465174 0.579706" quat="0.733779 -0.169781 -0.218284 -0.62056" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0986369 0.0443447 0.001" pos="-0.115876 -0.688854 0.698042" quat="0.810182 0.18027 -0.132594 -0.541781" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0426164 0.015 0.001" pos="0.303663 -0.35982 0.560723" quat="0.810105 -0.0537102 -0.489539 0.318115" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0910093 0.0356954 0.001" pos="0.0863689 -0.905797 0.776291" quat="0.846933 -0.0554206 0.131561 -0.512177" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0914301 0.0338008 0.001" pos="0.195283 -0.954073 0.6473" quat="0.880318 -0.305624 0.249312 -0.263586" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.113799 0.0400688 0.001" pos="-0.0718613 -0.854517 0.842591" quat="0.23119 -0.116929 -0.365475 -0.89404" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.120315 0.0447239 0.001" pos="0.247827 -0.309645 0.431031" quat="0.771831 0.166469 0.441397 0.426303" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0884932 0.0339229 0.001" pos="-0.331187 -0.441803 0.617526" quat="0.198738 -0.049882 0.304789 0.930118" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.11783 0.05 0.001" pos="0.00725109 -0.717236 0.880848" quat="0.289873 0.542243 0.262193 0.743775" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0514712 0.0207974 0.001" pos="0.0698169 -0.866055 0.783058" quat="0.787159 -0.406187 0.280337 -0.369871" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.04894 0.0205344 0.001" pos="0.175344 -0.905063 0.672165" quat="0.966754 -0.154356 0.0124711 -0.203482" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0495161 0.015 0.001" pos="0.186086 -0.920262 0.734358" quat="0.143823 -0.602458 0.155155 -0.769601" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0507515 0.0223852 0.001" pos="0.163866 -0.91065 0.743446" quat="0.92406 0.013591 -0.381045 0.0270857" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0402966 0.015 0.001" pos="-0.269799 -0.685252 0.660164" quat="0.669772 0.123325 0.10525 -0.724651" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.113115 0.0445251 0.001" pos="0.311906 -0.270245 0.483477" quat="0.767622 0.0550359 0.21621 0.600817" material="leaf"/>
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
    <body name="avocado" pos="0.025261 -0.371213 0.563124" quat="0.999904 -0.000748205 -0.013833 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185276 0.0185276 0.0288442" pos="0 0 -0.00361068" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158805 0.0158805 0.0277065" pos="0 0 0.00474829" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304548 -9.48479e-05 0.000892081 0.0497957" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-9.48479e-05 0.000892081 0.0497957 -0.000379391 0.00356833 0.0691366" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000379391 0.00356833 0.0691366 -0.000853631 0.00802873 0.0884774" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0234649 0.00939634 0.610965" xyaxes="-0.999989 -0.00471901 0 0.000588524 -0.124712 0.992193" fovy="69.4"/>
  </worldbody>
</mujoco>
