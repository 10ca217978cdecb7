<mujoco model="hard-v2-196">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.293456" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.293456 -0.0577706 -0.541405 0.409508" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0577706 -0.541405 0.409508 -0.086344 -0.571773 0.50277" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.086344 -0.571773 0.50277 -0.14357 -0.603095 0.536614" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.086344 -0.571773 0.50277 -0.140794 -0.555131 0.551302" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.086344 -0.571773 0.50277 -0.141701 -0.60013 0.550925" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0577706 -0.541405 0.409508 -0.115626 -0.51671 0.469438" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.115626 -0.51671 0.469438 -0.164571 -0.479049 0.476972" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.115626 -0.51671 0.469438 -0.162396 -0.474324 0.494502" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.115626 -0.51671 0.469438 -0.148292 -0.470118 0.486854" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0577706 -0.541405 0.409508 -0.150024 -0.533949 0.427076" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.150024 -0.533949 0.427076 -0.201192 -0.512023 0.47293" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.150024 -0.533949 0.427076 -0.209857 -0.554721 0.41967" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.150024 -0.533949 0.427076 -0.196865 -0.50266 0.416345" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.293456 0.105618 -0.59174 0.481126" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.105618 -0.59174 0.481126 0.219011 -0.547182 0.617858" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.219011 -0.547182 0.617858 0.266154 -0.480741 0.704085" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.219011 -0.547182 0.617858 0.312005 -0.49149 0.675957" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.219011 -0.547182 0.617858 0.291394 -0.58477 0.704708" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.105618 -0.59174 0.481126 0.187772 -0.582307 0.61556" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.187772 -0.582307 0.61556 0.249427 -0.53399 0.69675" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.187772 -0.582307 0.61556 0.208485 -0.584086 0.719909" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.187772 -0.582307 0.61556 0.197598 -0.602251 0.723618" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.293456 0.0423076 -0.43479 0.437863" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0423076 -0.43479 0.437863 0.0299749 -0.387281 0.547069" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0299749 -0.387281 0.547069 0.0233945 -0.310623 0.59063" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0299749 -0.387281 0.547069 0.0445089 -0.313793 0.587819" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0299749 -0.387281 0.547069 -0.0153056 -0.358971 0.613231" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0423076 -0.43479 0.437863 0.07056 -0.404753 0.540972" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.07056 -0.404753 0.540972 0.112879 -0.392094 0.603815" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.07056 -0.404753 0.540972 0.102728 -0.393442 0.609078" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.07056 -0.404753 0.540972 0.107158 -0.389335 0.603932" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0423076 -0.43479 0.437863 0.0698186 -0.330636 0.498485" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0698186 -0.330636 0.498485 0.0997681 -0.290517 0.522124" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0698186 -0.330636 0.498485 0.0782036 -0.288861 0.555964" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0698186 -0.330636 0.498485 0.103135 -0.291195 0.511267" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.241774 -0.5151 0.659494 0.00299849 -0.318017 0.638181" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.087652 0.0281768 0.001" pos="0.375335 -0.462733 0.602841" quat="0.865461 -0.2857 0.30388 0.277506" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122351 0.0413602 0.001" pos="0.0585889 -0.482642 0.682193" quat="0.498743 -0.342533 -0.18772 -0.773749" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0552391 0.0248024 0.001" pos="-0.106028 -0.514516 0.586719" quat="0.787655 -0.0968357 -0.496522 0.351693" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.10748 0.0341506 0.001" pos="-0.109223 -0.703499 0.581559" quat="0.738025 -0.190222 -0.132854 -0.633628" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0568289 0.0196954 0.001" pos="-0.120696 -0.657255 0.588718" quat="0.787191 -0.155926 -0.227401 -0.551639" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0543047 0.0198949 0.001" pos="-0.253455 -0.527257 0.449735" quat="0.255665 0.0772861 -0.555001 0.787804" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0868674 0.033946 0.001" pos="-0.0181657 -0.344583 0.660525" quat="-0.0167959 0.528943 0.0629266 0.846155" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0680566 0.0295237 0.001" pos="0.342931 -0.553102 0.649525" quat="0.978056 -0.0933509 0.137438 0.125712" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.063609 0.0266817 0.001" pos="-0.216556 -0.499061 0.545825" quat="0.187451 -0.346946 -0.0424595 -0.91798" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0986436 0.0376604 0.001" pos="-0.0936594 -0.667094 0.620164" quat="0.760352 -0.28789 -0.261248 -0.520321" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.047253 0.0167232 0.001" pos="0.0229999 -0.337912 0.656042" quat="0.538248 0.710501 -0.0873378 0.444802" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0480462 0.0164348 0.001" pos="0.14798 -0.351498 0.59706" quat="0.928117 0.00939281 0.100364 0.358381" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0708903 0.0234395 0.001" pos="-0.224974 -0.478057 0.455924" quat="0.000602741 0.169628 -0.0601717 -0.983669" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0440731 0.018577 0.001" pos="0.229988 -0.638196 0.728198" quat="0.826916 -0.0068336 -0.0914242 -0.554802" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0983516 0.0408514 0.001" pos="-0.0225811 -0.32209 0.684731" quat="0.0320089 0.538789 -0.0167195 0.841667" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0857453 0.0286216 0.001" pos="0.285936 -0.403975 0.647401" quat="0.769244 -0.203101 0.12652 0.592458" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0856355 0.0310763 0.001" pos="0.278019 -0.499758 0.740626" quat="0.759668 -0.0115439 -0.468695 0.450662" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0606097 0.0186481 0.001" pos="0.152263 -0.3473 0.580767" quat="0.928352 -0.101298 0.0616765 0.352275" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0864174 0.0272999 0.001" pos="0.365022 -0.566779 0.685194" quat="0.935668 -0.0817824 -0.100632 -0.328193" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0421153 0.0156684 0.001" pos="0.0789266 -0.34639 0.62591" quat="0.489937 0.177775 -0.154081 0.839415" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0863726 0.0295617 0.001" pos="-0.236484 -0.59799 0.488971" quat="0.311409 -0.356113 0.367619 -0.800665" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.11132 0.0336431 0.001" pos="-0.219754 -0.393437 0.443754" quat="0.631619 -0.00525789 0.13739 0.76299" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0743659 0.0296998 0.001" pos="0.241737 -0.467026 0.710171" quat="0.623592 0.119769 -0.489028 0.59803" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0443531 0.0171976 0.001" pos="0.293809 -0.449084 0.665329" quat="0.876847 0.125037 0.313669 0.342224" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0442074 0.0151383 0.001" pos="0.0192556 -0.331513 0.652659" quat="0.872743 0.172979 -0.316813 0.328675" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0848572 0.0336203 0.001" pos="0.33575 -0.507953 0.579191" quat="0.826197 0.436025 0.343331 -0.0969758" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0908377 0.0339842 0.001" pos="0.251153 -0.671867 0.745691" quat="0.526611 -0.213331 -0.064802 -0.820348" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0743773 0.0316878 0.001" pos="0.0739766 -0.253797 0.547123" quat="0.809457 0.354076 0.392834 0.255127" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11573 0.0422965 0.001" pos="-0.193227 -0.658259 0.372315" quat="0.625005 0.139473 0.152189 -0.752831" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.122295 0.05 0.001" pos="0.198888 -0.322474 0.602483" quat="0.88727 0.397209 -0.234462 -0.00202995" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0455552 0.0184405 0.001" pos="0.0677081 -0.345631 0.622577" quat="0.847826 -0.160899 -0.497628 -0.0875729" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0829073 0.0303768 0.001" pos="-0.201729 -0.507339 0.495168" quat="0.379483 -0.0992719 0.465845 0.793175" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0833233 0.0296653 0.001" pos="0.259298 -0.387365 0.674062" quat="0.655363 -0.188772 0.0224 0.731002" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0601573 0.0214187 0.001" pos="0.0752338 -0.41608 0.662566" quat="0.439463 -0.266805 -0.52968 -0.674631" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101025 0.0346868 0.001" pos="0.164372 -0.295479 0.601565" quat="0.888602 0.0852705 -0.445832 0.0659542" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0765444 0.0323498 0.001" pos="0.357382 -0.551544 0.716254" quat="0.894623 -0.116078 -0.246118 -0.354402" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0584041 0.0232712 0.001" pos="0.262111 -0.577432 0.664591" quat="0.852022 -0.508664 -0.122526 0.0174868" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0535158 0.0217012 0.001" pos="-0.0169315 -0.268094 0.555141" quat="0.383247 -0.242567 0.116536 0.883574" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0494976 0.0207483 0.001" pos="0.285855 -0.515065 0.755013" quat="0.780265 0.20957 -0.557373 -0.191318" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11722 0.0372806 0.001" pos="-0.152156 -0.535101 0.661246" quat="0.46068 0.474378 -0.206902 0.721062" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114704 0.0373099 0.001" pos="0.374488 -0.53921 0.709972" quat="0.968091 -0.154609 -0.0765758 -0.181745" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0904875 0.028997 0.001" pos="-0.0305853 -0.291986 0.648862" quat="0.347794 0.18781 -0.52184 0.755943" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.104429 0.0411833 0.001" pos="0.338549 -0.531966 0.624431" quat="0.908488 0.359236 0.213484 -0.00497486" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0890746 0.0300232 0.001" pos="0.292888 -0.394542 0.708623" quat="0.547838 0.328679 0.16443 0.751536" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0466078 0.0202404 0.001" pos="0.0593301 -0.317415 0.606753" quat="0.453092 -0.377464 -0.299043 -0.750202" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.067323 0.0214047 0.001" pos="-0.186243 -0.559424 0.59183" quat="0.312765 0.378147 -0.0190521 0.871103" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0583486 0.0183697 0.001" pos="-0.22552 -0.502759 0.446084" quat="0.166707 0.209435 0.0418038 -0.9626" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0456144 0.0197406 0.001" pos="-0.14938 -0.445561 0.510576" quat="0.622323 0.283435 -0.160221 0.711834" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122748 0.0417505 0.001" pos="0.242216 -0.530522 0.765412" quat="0.631979 0.35473 -0.583114 0.367078" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0472888 0.0157906 0.001" pos="-0.180529 -0.559503 0.52946" quat="0.284656 -0.105197 -0.355985 0.883844" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0561344 0.0241982 0.001" pos="-0.263707 -0.510299 0.438315" quat="0.109463 -0.122616 -0.388659 -0.906602" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.118615 0.0401524 0.001" pos="-0.199576 -0.394609 0.396487" quat="0.447849 -0.380464 0.120693 0.80007" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0604737 0.023691 0.001" pos="0.0555428 -0.325279 0.616675" quat="0.457004 -0.378851 -0.297909 -0.747576" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0591436 0.0233989 0.001" pos="0.0632699 -0.291383 0.523294" quat="0.812762 0.0492825 0.432937 0.386722" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0566022 0.0198688 0.001" pos="-0.0546441 -0.305 0.587415" quat="0.466966 -0.0850952 0.231289 0.849239" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0512448 0.0182867 0.001" pos="-0.163439 -0.651456 0.518215" quat="0.526652 0.159133 0.166632 -0.818259" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.111699 0.0426854 0.001" pos="0.191592 -0.552993 0.800613" quat="0.220724 -0.511225 -0.25354 -0.790979" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0468691 0.0164689 0.001" pos="0.276585 -0.563456 0.636976" quat="0.959284 -0.239994 0.14892 6.17101e-05" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0448952 0.0190263 0.001" pos="0.0947636 -0.452277 0.584756" quat="0.763054 0.191294 -0.407649 -0.463656" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.114191 0.0439251 0.001" pos="-0.0577715 -0.302914 0.640768" quat="0.177347 0.317687 0.0629912 0.929331" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.117306 0.0359834 0.001" pos="-0.259492 -0.557466 0.508382" quat="0.174276 -0.156467 0.0508878 0.970853" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0886567 0.0397544 0.001" pos="-0.175031 -0.419961 0.455591" quat="0.70522 0.0251832 -0.0190489 0.708285" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0814927 0.0316652 0.001" pos="0.0775524 -0.304466 0.636651" quat="0.605109 0.0582118 -0.161323 0.77745" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0500664 0.0163078 0.001" pos="-0.161995 -0.443052 0.427479" quat="0.608965 0.274907 0.708524 0.227116" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0780122 0.0309823 0.001" pos="0.142948 -0.251867 0.504783" quat="0.897248 0.25712 0.212813 0.289041" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0916978 0.0302257 0.001" pos="0.348222 -0.429173 0.659476" quat="0.935126 0.100603 0.248471 0.23169" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.116318 0.043864 0.001" pos="0.396563 -0.57557 0.718784" quat="0.920464 -0.0881832 -0.166811 -0.342262" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0620117 0.022033 0.001" pos="0.208456 -0.658902 0.738165" quat="0.501406 -0.4984 0.365471 -0.605491" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0489059 0.0175088 0.001" pos="0.130387 -0.448762 0.62516" quat="0.846146 -0.0210354 -0.135906 -0.514901" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0985822 0.0409339 0.001" pos="-0.182735 -0.447499 0.567095" quat="0.329782 0.458088 -0.114895 0.817434" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0828278 0.0314199 0.001" pos="-0.159051 -0.549383 0.632742" quat="0.262175 0.585312 0.102542 0.760368" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0875988 0.0363873 0.001" pos="-0.168511 -0.669259 0.486845" quat="0.492548 0.192448 0.149124 -0.835537" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0941102 0.030069 0.001" pos="-0.187562 -0.677814 0.470381" quat="0.489618 0.242235 0.220056 -0.80819" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0550711 0.0200126 0.001" pos="0.114978 -0.322752 0.613676" quat="0.717614 0.00201555 -0.0961145 0.689774" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0677494 0.0220719 0.001" pos="-0.178197 -0.431601 0.420714" quat="0.430528 -0.358235 0.269452 0.783396" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0634603 0.0256233 0.001" pos="-0.133867 -0.406156 0.443764" quat="0.715906 -0.281791 0.138071 0.623706" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110326 0.041632 0.001" pos="-0.175751 -0.656733 0.435715" quat="0.390367 0.314453 0.164587 -0.849496" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0742411 0.0317085 0.001" pos="-0.115508 -0.67297 0.571158" quat="0.749443 0.146015 -0.413473 -0.496038" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120575 0.0456666 0.001" pos="-0.20531 -0.629609 0.426667" quat="0.11938 0.399389 -0.11018 -0.902273" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0547954 0.0177805 0.001" pos="-0.121074 -0.419848 0.525543" quat="0.666155 0.495446 -0.00607064 0.557435" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0876105 0.0334207 0.001" pos="0.155845 -0.475043 0.629477" quat="0.861266 0.0451851 -0.182434 -0.47212" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0522704 0.0186054 0.001" pos="0.263922 -0.547669 0.721147" quat="0.855431 0.43228 0.0876667 0.271453" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0796259 0.0319715 0.001" pos="0.22498 -0.443601 0.698829" quat="0.529686 0.315428 0.370135 0.694937" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0464629 0.0164092 0.001" pos="-0.186239 -0.495709 0.513183" quat="0.0862129 -0.276235 -0.0989075 -0.952092" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114832 0.0438464 0.001" pos="-0.196669 -0.423597 0.365999" quat="0.431559 -0.419863 0.246536 0.759402" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0664708 0.0237014 0.001" pos="-0.186511 -0.480867 0.548431" quat="-0.186266 0.419033 0.386103 0.8004" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.119883 0.05 0.001" pos="0.0567495 -0.275003 0.654375" quat="0.493915 0.29259 0.13814 0.807066" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121929 0.0442184 0.001" pos="-0.252839 -0.484104 0.372611" quat="-0.218122 0.359167 -0.50633 -0.753028" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0819571 0.0267946 0.001" pos="0.356888 -0.594914 0.638746" quat="0.96608 -0.0478221 0.235284 -0.0950988" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0913275 0.0276176 0.001" pos="0.115618 -0.269752 0.624245" quat="0.936221 0.239094 -0.109287 0.233195" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.061193 0.0242798 0.001" pos="-0.232386 -0.50895 0.465645" quat="0.19461 0.0599736 0.0703312 -0.976516" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110119 0.0372316 0.001" pos="-0.192228 -0.392296 0.433746" quat="0.540004 0.384877 0.368863 0.651311" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0452286 0.015 0.001" pos="-0.112985 -0.513821 0.575165" quat="0.708414 0.328705 -0.150583 0.606157" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0979041 0.0423008 0.001" pos="-0.152315 -0.370124 0.452215" quat="0.636643 -0.373267 -0.0973516 0.667743" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.124094 0.0432912 0.001" pos="0.173996 -0.306083 0.577727" quat="0.967717 -0.21875 -0.0436813 0.11732" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0803317 0.0263021 0.001" pos="-0.221066 -0.573294 0.5427" quat="0.617453 -0.105937 -0.493978 -0.602923" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0510043 0.0194867 0.001" pos="-0.117456 -0.634246 0.59978" quat="0.788195 -0.20251 -0.380251 -0.439486" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.109237 0.038496 0.001" pos="0.177404 -0.403495 0.710356" quat="0.403209 0.162152 0.0889241 0.896227" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.10126 0.0410194 0.001" pos="-0.256532 -0.530454 0.498756" quat="0.204975 -0.0226285 -0.405276 -0.890631" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.118778 0.0357701 0.001" pos="0.202633 -0.324194 0.544494" quat="0.889687 0.328321 0.242864 0.204154" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.113423 -0.290114 0.3" quat="0.948735 0 0 -0.316074" material="board"/>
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
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0034232 -0.330114 0.545945" quat="0.99982 0.0168606 -0.0087206 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184819 0.0184819 0.0300546" pos="0 0 -0.000643092" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179847 0.0179847 0.0298519" pos="0 0 0.00084571" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286977 0.00089173 0.0016886 0.0496817" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00089173 0.0016886 0.0496817 0.00356692 0.00675438 0.0706657" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00356692 0.00675438 0.0706657 0.00802557 0.0151974 0.0916497" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0237947 0.0157653 0.574839" xyaxes="-0.991333 0.131374 0 -0.0029256 -0.0220762 0.999752" fovy="69.4"/>
  </worldbody>
</mujoco>
