<mujoco model="hard-v2-026">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.26672" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.26672 0.15268 -0.529638 0.488115" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.15268 -0.529638 0.488115 0.229654 -0.467412 0.660971" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.229654 -0.467412 0.660971 0.334695 -0.412253 0.762826" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.229654 -0.467412 0.660971 0.316807 -0.377787 0.754413" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.15268 -0.529638 0.488115 0.187077 -0.488832 0.666157" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.187077 -0.488832 0.666157 0.218636 -0.517221 0.777038" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.187077 -0.488832 0.666157 0.175947 -0.42338 0.759677" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.15268 -0.529638 0.488115 0.217253 -0.58329 0.649908" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.217253 -0.58329 0.649908 0.256589 -0.659529 0.749648" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.217253 -0.58329 0.649908 0.240398 -0.55239 0.770362" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.26672 -0.0296144 -0.404219 0.51792" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0296144 -0.404219 0.51792 0.0208453 -0.29802 0.673516" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.0208453 -0.29802 0.673516 0.0339509 -0.263609 0.698179" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0208453 -0.29802 0.673516 0.0140842 -0.263092 0.697387" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0296144 -0.404219 0.51792 0.0361863 -0.351794 0.679615" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0361863 -0.351794 0.679615 0.115979 -0.290004 0.755509" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0361863 -0.351794 0.679615 0.0841911 -0.372945 0.809413" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.26672 -0.112818 -0.505083 0.532261" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.112818 -0.505083 0.532261 -0.115941 -0.455919 0.734194" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.115941 -0.455919 0.734194 -0.110782 -0.367013 0.826742" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.115941 -0.455919 0.734194 -0.19031 -0.422294 0.832921" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.112818 -0.505083 0.532261 -0.241931 -0.402389 0.655621" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.241931 -0.402389 0.655621 -0.267997 -0.356349 0.773592" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.241931 -0.402389 0.655621 -0.353981 -0.368909 0.730589" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.112818 -0.505083 0.532261 -0.227766 -0.422746 0.689827" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.227766 -0.422746 0.689827 -0.290611 -0.343603 0.766193" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.227766 -0.422746 0.689827 -0.277634 -0.413537 0.83628" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.227766 -0.422746 0.689827 -0.312944 -0.431449 0.79989" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.26672 -0.00748616 -0.626382 0.490312" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.00748616 -0.626382 0.490312 -0.0257816 -0.79887 0.585616" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0257816 -0.79887 0.585616 0.0117536 -0.892271 0.616044" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0257816 -0.79887 0.585616 -0.0391452 -0.894591 0.589301" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0257816 -0.79887 0.585616 -0.0174524 -0.895177 0.591113" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.00748616 -0.626382 0.490312 0.0225738 -0.759046 0.623752" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0225738 -0.759046 0.623752 -0.00297683 -0.872796 0.694835" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0225738 -0.759046 0.623752 0.092246 -0.836258 0.683942" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0225738 -0.759046 0.623752 -0.000419497 -0.881007 0.672328" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.00748616 -0.626382 0.490312 -0.0458571 -0.804339 0.573714" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0458571 -0.804339 0.573714 -0.0333412 -0.891251 0.616882" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0458571 -0.804339 0.573714 -0.0418691 -0.893276 0.599491" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.0361863 -0.351794 0.679615 0.00289121 -0.342781 0.67878" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.110073 0.0445962 0.001" pos="-0.297517 -0.548888 0.806083" quat="0.609439 0.316118 -0.503978 -0.52408" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0549975 0.0212915 0.001" pos="-0.0365469 -0.940155 0.642375" quat="0.600091 -0.398059 -0.188881 -0.667655" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0502696 0.0191117 0.001" pos="-0.137863 -0.380543 0.819105" quat="0.802205 -0.16241 -0.344808 0.459563" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119125 0.0402734 0.001" pos="-0.299605 -0.250178 0.678495" quat="0.639645 -0.0451068 0.358217 0.678602" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0859095 0.0267167 0.001" pos="0.130045 -0.522911 0.81853" quat="0.11864 -0.252301 -0.263054 -0.923619" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0872952 0.0276503 0.001" pos="0.28189 -0.638599 0.795878" quat="0.845686 -0.0535023 -0.210443 -0.48751" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0844816 0.0337949 0.001" pos="-0.379771 -0.299021 0.672587" quat="0.499328 -0.130749 0.228383 0.82548" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0587669 0.0239004 0.001" pos="0.105357 -0.266498 0.716467" quat="0.843263 0.522401 -0.116623 0.0490221" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0577469 0.0189507 0.001" pos="-0.265375 -0.366391 0.820802" quat="0.687591 -0.322441 -0.568077 -0.317077" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0670153 0.0207955 0.001" pos="0.170929 -0.586385 0.785965" quat="-0.100434 -0.314916 0.715462 -0.615512" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0960285 0.041354 0.001" pos="0.296394 -0.383311 0.861957" quat="-0.0282556 -0.644187 0.059749 -0.762007" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.108369 0.0383571 0.001" pos="-0.313413 -0.549237 0.811524" quat="0.530931 -0.402721 0.298096 -0.683423" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.064158 0.0244665 0.001" pos="0.268701 -0.62077 0.789444" quat="0.83022 -0.0828685 -0.202809 -0.512578" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.115038 0.0349208 0.001" pos="0.0634703 -0.228443 0.857307" quat="0.327657 0.43674 -0.0834372 0.833629" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.105896 0.0463135 0.001" pos="0.0343801 -0.941179 0.673046" quat="0.829011 -0.188147 -0.320513 -0.417866" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0557227 0.0188844 0.001" pos="0.374249 -0.376125 0.719736" quat="0.894471 -0.146089 0.238284 0.348999" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.102824 0.0318659 0.001" pos="-0.144663 -0.939271 0.561876" quat="0.19724 0.115404 0.0205716 -0.973322" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0883345 0.0393001 0.001" pos="-0.0955559 -0.886407 0.669015" quat="0.135503 -0.0293127 0.0137211 -0.990248" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0629077 0.0267988 0.001" pos="-0.00496671 -0.936208 0.546222" quat="0.753659 0.411054 0.193403 -0.475004" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0426555 0.0188689 0.001" pos="-0.0283398 -0.912666 0.631016" quat="0.752833 -0.0515013 -0.457237 -0.470664" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121617 0.0484169 0.001" pos="-0.400614 -0.371032 0.80639" quat="0.164441 -0.0367826 0.0609561 0.983814" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114467 0.045078 0.001" pos="0.014397 -0.178346 0.610568" quat="0.569703 -0.36311 0.0186778 0.737049" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0450073 0.0196868 0.001" pos="0.312075 -0.387249 0.812464" quat="0.345179 0.438605 -0.164955 0.813184" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0906631 0.0359029 0.001" pos="-0.148768 -0.396164 0.762791" quat="0.915976 0.238931 -0.253589 0.198978" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.078551 0.0343804 0.001" pos="-0.388101 -0.416323 0.660515" quat="0.154776 0.265746 -0.156098 -0.938646" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0428744 0.015 0.001" pos="0.116726 -0.406227 0.773589" quat="0.894228 0.269642 -0.0370065 -0.35536" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0718689 0.025291 0.001" pos="-0.0753001 -0.395605 0.900347" quat="0.819408 -0.181575 -0.454754 -0.297995" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106366 0.0380299 0.001" pos="0.301047 -0.304764 0.805783" quat="0.589707 0.140717 -0.122776 0.785729" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0933753 0.0393099 0.001" pos="0.0303627 -0.899996 0.659444" quat="0.826568 0.395851 -0.399256 -0.0261101" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0991075 0.0303885 0.001" pos="-0.129596 -0.355333 0.89764" quat="0.854721 0.112064 -0.31539 0.396765" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0682374 0.0278949 0.001" pos="-0.103337 -0.875182 0.561105" quat="0.371511 -0.0439787 0.437774 -0.817557" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114053 0.0410862 0.001" pos="-0.108976 -0.929313 0.648257" quat="0.197599 0.223179 -0.156765 -0.941579" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0997563 0.0300742 0.001" pos="-0.255437 -0.305634 0.862995" quat="0.757942 0.118621 -0.0857296 0.635691" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0834532 0.0286914 0.001" pos="-0.0920069 -0.925965 0.61746" quat="0.364335 -0.0439757 -0.284447 -0.885673" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0549107 0.0224524 0.001" pos="-0.0409479 -0.935732 0.639353" quat="0.505156 -0.281729 -0.254036 -0.775185" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119266 0.0400527 0.001" pos="0.0956202 -0.362759 0.673288" quat="0.408579 -0.105591 0.0856345 0.902541" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0582642 0.0202471 0.001" pos="0.0686 -0.302983 0.810799" quat="0.646872 -0.242061 -0.542382 0.478314" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.11916 0.037999 0.001" pos="0.103383 -0.810652 0.80661" quat="0.761721 -0.0107578 -0.645061 0.0596798" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.103483 0.0348742 0.001" pos="0.324619 -0.695912 0.661794" quat="0.90307 -0.208008 0.26949 -0.261862" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0624756 0.0272357 0.001" pos="0.180715 -0.507259 0.766217" quat="0.377735 0.0183164 -0.274714 0.884032" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.115498 0.0460329 0.001" pos="-0.275594 -0.308378 0.789617" quat="0.663601 -0.105339 -0.41159 0.615736" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.061492 0.0248663 0.001" pos="-0.0411642 -0.925218 0.534209" quat="0.708285 0.0836182 0.508541 -0.482416" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0637985 0.0270791 0.001" pos="0.0599063 -0.87943 0.741383" quat="0.449452 -0.304611 -0.272644 -0.794273" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.08965 0.0296965 0.001" pos="-0.373848 -0.447874 0.783231" quat="0.556089 -0.114746 -0.403754 -0.717343" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0547095 0.0207641 0.001" pos="0.0784651 -0.895399 0.631272" quat="0.976953 -0.175194 -0.106722 -0.0589986" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.10812 0.0449279 0.001" pos="-0.226928 -0.437674 0.856405" quat="0.798901 -0.168944 -0.319266 -0.48092" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0899056 0.037864 0.001" pos="0.170266 -0.60817 0.820805" quat="0.320716 -0.264896 -0.123874 -0.900903" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0728173 0.0254142 0.001" pos="0.32465 -0.705635 0.718766" quat="0.941661 -0.028162 0.194886 -0.272948" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0784303 0.0350195 0.001" pos="0.0333981 -0.90872 0.634921" quat="0.948926 -0.0840897 -0.212808 -0.21721" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116015 0.0421835 0.001" pos="-0.107038 -0.391942 0.91964" quat="0.874055 -0.0435757 -0.464293 0.136238" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0636925 0.0239341 0.001" pos="0.0208494 -0.879073 0.769571" quat="0.772024 -0.235302 -0.548395 -0.218803" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0475546 0.0173624 0.001" pos="-0.048603 -0.833729 0.649195" quat="0.123723 0.122432 -0.330665 -0.927558" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.111676 0.0481582 0.001" pos="0.185505 -0.664492 0.778121" quat="0.57243 0.0589997 -0.550634 -0.604685" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.051301 0.0227933 0.001" pos="0.0716158 -0.895787 0.669286" quat="0.569153 0.205164 -0.122228 -0.786787" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115139 0.0465004 0.001" pos="-0.342501 -0.461872 0.757341" quat="0.244745 -0.309973 0.290597 -0.871533" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0942659 0.0399926 0.001" pos="0.1784 -0.622707 0.820967" quat="0.41137 -0.23827 -0.187825 -0.859491" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.106423 0.0473784 0.001" pos="-0.351749 -0.492231 0.776558" quat="0.323617 0.0375416 -0.152978 -0.932985" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.110553 0.0381866 0.001" pos="0.122341 -0.340248 0.863849" quat="0.629977 -0.405055 -0.398018 -0.529755" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0427032 0.0191354 0.001" pos="0.327842 -0.424425 0.680498" quat="0.928234 -0.194635 0.247654 0.197906" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0813483 0.028043 0.001" pos="0.0337024 -0.917416 0.519876" quat="0.801815 0.361101 0.281766 -0.383804" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0512525 0.0163956 0.001" pos="0.154185 -0.814496 0.692743" quat="0.950177 0.254494 -0.0222044 0.178616" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0749443 0.0308025 0.001" pos="0.0694648 -0.897645 0.629075" quat="0.915994 0.0624615 0.131979 -0.373677" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.044856 0.0179078 0.001" pos="0.127918 -0.281206 0.695014" quat="0.876765 0.228943 0.383013 0.17936" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0769909 0.0257619 0.001" pos="0.299899 -0.372645 0.83821" quat="0.472345 0.296247 -0.417405 0.717566" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0980447 0.0329962 0.001" pos="0.111332 -0.849908 0.573165" quat="0.875012 -0.00859012 0.383853 -0.294852" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107636 0.0456781 0.001" pos="0.20168 -0.334567 0.684308" quat="0.715693 -0.273913 -0.0238069 0.642019" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0722935 0.0235908 0.001" pos="0.199271 -0.714714 0.724594" quat="0.470048 0.0498659 -0.0670131 -0.878679" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0656869 0.0234136 0.001" pos="-0.250429 -0.35265 0.749218" quat="0.659549 0.188421 -0.136458 0.714753" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0490342 0.0160937 0.001" pos="-0.0444546 -0.270681 0.692233" quat="0.0462516 0.105235 0.523746 0.844083" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.10818 0.0345402 0.001" pos="0.0679205 -0.930034 0.617704" quat="0.964101 0.136272 -0.120234 -0.193607" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0969027 0.0391898 0.001" pos="-0.378756 -0.510474 0.763794" quat="0.403897 -0.0737655 0.426918 -0.805709" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108563 0.0421589 0.001" pos="0.06448 -0.81405 0.785389" quat="0.46771 -0.521254 -0.450583 -0.55364" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0898056 0.0328049 0.001" pos="-0.351833 -0.322675 0.68974" quat="0.304977 -0.187948 0.343913 0.86798" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0820207 0.0312754 0.001" pos="0.151333 -0.308716 0.796365" quat="0.942092 -0.000870803 -0.0480967 0.331887" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109524 0.0347445 0.001" pos="-0.368849 -0.364786 0.674906" quat="0.123114 -0.188742 0.174638 0.958499" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0489767 0.0180449 0.001" pos="0.230416 -0.457262 0.762265" quat="0.871015 0.36519 -0.323284 0.0587878" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0779549 0.0349047 0.001" pos="-0.358038 -0.399821 0.719634" quat="0.0801563 -0.216597 -0.353721 0.90639" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108495 0.0402614 0.001" pos="-0.267134 -0.452745 0.849022" quat="0.68908 -0.160114 -0.316204 -0.632097" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0512899 0.0214156 0.001" pos="-0.334213 -0.49414 0.803316" quat="0.511257 -0.279634 0.350483 -0.7332" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0503331 0.0158499 0.001" pos="0.0274957 -0.914211 0.61055" quat="0.951502 0.245429 0.00308498 -0.185472" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0487818 0.0179334 0.001" pos="-0.285371 -0.32638 0.699781" quat="0.586692 0.0126382 0.493787 0.641721" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0889436 0.038541 0.001" pos="0.185774 -0.440479 0.838966" quat="0.558284 0.173914 -0.298622 0.754253" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.084203 0.0345584 0.001" pos="0.223784 -0.347651 0.751647" quat="0.466059 0.168224 -0.154703 0.854726" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.124119 0.05 0.001" pos="-0.00699057 -0.300636 0.87602" quat="0.350928 0.276941 -0.207891 0.87002" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0869241 0.0267827 0.001" pos="-0.364343 -0.518861 0.789608" quat="0.491637 -0.0784056 0.235706 -0.834619" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0525885 0.020798 0.001" pos="0.100655 -0.826797 0.610369" quat="0.89889 -0.0881111 0.381146 -0.197386" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0811786 0.0244497 0.001" pos="-0.36398 -0.356839 0.779705" quat="-0.0152694 -0.0280085 0.547064 -0.836483" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0715021 0.0270797 0.001" pos="0.0238226 -0.928393 0.608904" quat="0.741725 0.276262 0.247205 -0.558939" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0992464 0.038803 0.001" pos="0.0565045 -0.948486 0.527221" quat="0.616158 0.562318 0.145405 -0.531982" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0701396 0.0287765 0.001" pos="-0.228482 -0.465804 0.882116" quat="0.844645 -0.274282 -0.181542 -0.422359" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115577 0.05 0.001" pos="-0.205125 -0.271215 0.705393" quat="0.822437 0.0522922 0.0995601 0.55763" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.081158 0.0253878 0.001" pos="-0.213587 -0.285321 0.746285" quat="0.853057 0.135185 0.0499349 0.501524" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0734415 0.0290233 0.001" pos="0.232438 -0.449069 0.822691" quat="0.904256 0.0410897 -0.400437 -0.142416" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0930622 0.0409834 0.001" pos="0.124103 -0.32274 0.858172" quat="0.621874 -0.388407 -0.440064 -0.518417" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0646657 0.024603 0.001" pos="-0.0291155 -0.917315 0.666559" quat="0.325153 -0.433471 0.0200939 -0.840223" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106612 0.0479439 0.001" pos="-0.123387 -0.945062 0.571629" quat="0.359761 0.123755 0.05618 -0.923093" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0849253 0.0334865 0.001" pos="-0.0194859 -0.892359 0.764315" quat="0.195335 -0.598254 -0.0817271 -0.772824" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107945 0.0327031 0.001" pos="0.289991 -0.394322 0.866174" quat="0.33407 -0.562168 -0.347 -0.672277" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0783911 0.0316566 0.001" pos="0.0872962 -0.432368 0.761321" quat="-0.0158592 0.113614 0.339168 0.933705" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0408425 0.0178518 0.001" pos="0.0630379 -0.24677 0.705883" quat="0.912134 0.299392 -0.058127 0.273855" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0894587 0.0295833 0.001" pos="0.176247 -0.717427 0.782883" quat="0.288576 -0.17933 0.0328475 -0.939939" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0892502 0.0305374 0.001" pos="-0.322405 -0.50367 0.705887" quat="0.426143 0.0488465 0.134962 -0.893197" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.102487 0.046008 0.001" pos="-0.181417 -0.294452 0.776275" quat="0.447761 0.0524109 0.417956 0.788718" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.112541 0.0350067 0.001" pos="-0.378906 -0.359812 0.788184" quat="0.204723 -0.104561 -0.275088 0.933532" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.102537 0.0343248 0.001" pos="0.180087 -0.281946 0.662953" quat="0.825544 0.462921 0.321915 -0.0235129" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.073297 0.0246389 0.001" pos="0.044509 -0.895054 0.626278" quat="0.91089 0.208061 -0.283861 -0.215438" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0564615 0.0193557 0.001" pos="-0.0256631 -0.92332 0.620568" quat="0.49829 0.274013 0.307173 -0.763065" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0865908 0.0363357 0.001" pos="0.141998 -0.456053 0.800923" quat="0.885698 -0.00665852 0.0506428 -0.461442" material="leaf"/>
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
    <geom name="spare_160" type="sphere" size="0.001" pos="210 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_161" type="sphere" size="0.001" pos="211 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_162" type="sphere" size="0.001" pos="212 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_163" type="sphere" size="0.001" pos="213 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_164" type="sphere" size="0.001" pos="214 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_165" type="sphere" size="0.001" pos="215 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_166" type="sphere" size="0.001" pos="216 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_167" type="sphere" size="0.001" pos="217 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_168" type="sphere" size="0.001" pos="218 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_169" type="sphere" size="0.001" pos="219 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0186224 -0.362074 0.5533" quat="0.994158 -0.102982 -0.0323314 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022381 0.022381 0.0285141" pos="0 0 -0.00957512" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151555 0.0151555 0.0254972" pos="0 0 0.0125919" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0360892 -0.000833703 -0.000768283 0.0665654" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000833703 -0.000768283 0.0665654 -0.00333481 -0.00307313 0.0970416" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00333481 -0.00307313 0.0970416 -0.00750333 -0.00691455 0.127518" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0560183 -0.0950521 0.546433" xyaxes="-0.997931 0.0643009 0 0.000457584 0.00710156 0.999975" fovy="69.4"/>
  </worldbody>
</mujoco>
