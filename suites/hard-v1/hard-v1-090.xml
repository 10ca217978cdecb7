<mujoco model="hard-v1-090">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264928" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264928 -0.000799347 -0.450678 0.439668" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.000799347 -0.450678 0.439668 -0.03841 -0.430344 0.544904" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.03841 -0.430344 0.544904 -0.0523673 -0.387273 0.598013" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.03841 -0.430344 0.544904 -0.0795088 -0.448049 0.616835" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.000799347 -0.450678 0.439668 0.058135 -0.396455 0.515544" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.058135 -0.396455 0.515544 0.124019 -0.374488 0.546776" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.058135 -0.396455 0.515544 0.086601 -0.372538 0.583521" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.000799347 -0.450678 0.439668 0.0516565 -0.415248 0.560942" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0516565 -0.415248 0.560942 0.13388 -0.38616 0.619358" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0516565 -0.415248 0.560942 0.0605606 -0.336485 0.630699" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.264928 -0.046581 -0.505208 0.421857" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.046581 -0.505208 0.421857 -0.0745075 -0.441459 0.527873" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.0745075 -0.441459 0.527873 -0.0599529 -0.39176 0.586524" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.0745075 -0.441459 0.527873 -0.133234 -0.390632 0.568611" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.046581 -0.505208 0.421857 -0.116343 -0.425038 0.480868" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.116343 -0.425038 0.480868 -0.176901 -0.394119 0.540386" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.116343 -0.425038 0.480868 -0.15535 -0.339999 0.49613" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.116343 -0.425038 0.480868 -0.142026 -0.385147 0.537017" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.264928 0.0392222 -0.573944 0.414246" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0392222 -0.573944 0.414246 0.11919 -0.606123 0.481534" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.11919 -0.606123 0.481534 0.190632 -0.610248 0.510003" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.11919 -0.606123 0.481534 0.191566 -0.608824 0.518938" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.11919 -0.606123 0.481534 0.187833 -0.615772 0.508819" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0392222 -0.573944 0.414246 -0.0119744 -0.637708 0.488328" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0119744 -0.637708 0.488328 -0.0224678 -0.660799 0.554098" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0119744 -0.637708 0.488328 -0.0109237 -0.684633 0.551165" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0119744 -0.637708 0.488328 -0.0565322 -0.697943 0.504323" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0392222 -0.573944 0.414246 0.120211 -0.634022 0.475816" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.120211 -0.634022 0.475816 0.187864 -0.652385 0.530457" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.120211 -0.634022 0.475816 0.156024 -0.693081 0.49777" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.264928 0.081948 -0.486695 0.428574" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.081948 -0.486695 0.428574 0.12508 -0.498058 0.531142" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.12508 -0.498058 0.531142 0.168645 -0.462297 0.598291" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.12508 -0.498058 0.531142 0.139908 -0.474708 0.595528" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.081948 -0.486695 0.428574 0.208541 -0.484843 0.488972" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.208541 -0.484843 0.488972 0.28067 -0.513167 0.568232" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.208541 -0.484843 0.488972 0.274853 -0.43646 0.525666" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.208541 -0.484843 0.488972 0.295115 -0.441341 0.524268" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.081948 -0.486695 0.428574 0.16476 -0.525757 0.512142" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.16476 -0.525757 0.512142 0.210996 -0.554811 0.594496" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.16476 -0.525757 0.512142 0.197874 -0.575285 0.572889" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.16476 -0.525757 0.512142 0.194038 -0.539419 0.591177" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.01 -0.5 0.264928 0.0014744 -0.431971 0.684793" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0691798 0.0229645 0.001" pos="-0.192354 -0.408446 0.51867" quat="0.10861 0.218015 0.325263 -0.913716" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0990583 0.0435709 0.001" pos="-0.0727064 -0.442517 0.685034" quat="0.483093 -0.464906 -0.276621 -0.688451" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0745203 0.0230314 0.001" pos="0.33817 -0.447772 0.468789" quat="0.94752 0.103862 0.296947 -0.0569274" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.062108 0.0215472 0.001" pos="0.314414 -0.45063 0.598167" quat="0.830296 0.171518 -0.127455 0.514728" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0640771 0.0211565 0.001" pos="0.123197 -0.439032 0.663766" quat="0.549349 -0.553071 -0.118535 -0.615043" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0521096 0.0185046 0.001" pos="0.0479077 -0.351733 0.694817" quat="0.478834 -0.420057 -0.446158 -0.62866" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0432801 0.0167942 0.001" pos="0.26604 -0.465934 0.589723" quat="0.640119 0.357486 -0.206041 0.648073" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0466799 0.015 0.001" pos="0.197061 -0.618105 0.579667" quat="0.616672 -0.40529 -0.501508 -0.451603" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0839845 0.0305761 0.001" pos="0.164596 -0.449525 0.580188" quat="0.377327 -0.803843 0.258263 -0.380475" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0456806 0.0198358 0.001" pos="0.1377 -0.397463 0.493647" quat="0.777598 0.521802 0.2169 -0.275716" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.102254 0.0451192 0.001" pos="0.264144 -0.515417 0.648868" quat="0.866252 -0.179433 -0.417161 0.208298" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.057256 0.0231201 0.001" pos="-0.180885 -0.339023 0.434399" quat="0.300705 -0.398149 0.210777 0.840611" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.109424 0.0371832 0.001" pos="0.273193 -0.590002 0.419146" quat="0.895163 -0.174527 0.375863 0.164167" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0669245 0.0273925 0.001" pos="0.209224 -0.615876 0.575959" quat="0.714537 0.343111 -0.267598 -0.547816" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110012 0.0366206 0.001" pos="0.211097 -0.691862 0.610323" quat="0.680759 -0.338646 -0.235856 -0.605192" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0480173 0.0153133 0.001" pos="-0.0963252 -0.347571 0.558712" quat="0.924742 0.0863468 -0.154691 0.33685" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.056621 0.0219978 0.001" pos="0.0114269 -0.601495 0.5669" quat="0.812524 0.202977 -0.261955 0.479567" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118443 0.05 0.001" pos="0.312279 -0.475773 0.583821" quat="0.941492 -0.180065 -0.0839926 0.27224" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105973 0.0346971 0.001" pos="0.094072 -0.425309 0.686071" quat="0.261269 0.351452 -0.21411 0.873142" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120668 0.05 0.001" pos="-0.120547 -0.655159 0.618932" quat="0.211809 0.22734 -0.424557 0.850414" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0954259 0.0345125 0.001" pos="0.17217 -0.695257 0.560249" quat="0.776094 -0.0388546 -0.363843 -0.513602" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0952518 0.0287366 0.001" pos="0.287186 -0.596165 0.57509" quat="0.949595 0.143878 0.0349615 -0.276308" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0900299 0.0385006 0.001" pos="0.17506 -0.56912 0.582072" quat="0.72835 0.353818 -0.379542 0.447512" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108632 0.0347284 0.001" pos="0.198383 -0.640932 0.635311" quat="0.24134 -0.698732 -0.0452311 -0.671925" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0565492 0.0171791 0.001" pos="0.330298 -0.464177 0.582233" quat="0.858211 -0.0966423 -0.44541 -0.2361" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.107164 0.0350047 0.001" pos="0.195168 -0.681773 0.608121" quat="0.521672 -0.545474 -0.0724054 -0.651977" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0546631 0.0244626 0.001" pos="0.0465363 -0.409573 0.620711" quat="0.331775 -0.382466 -0.139654 -0.850965" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.116347 0.0422157 0.001" pos="-0.0400526 -0.566914 0.656411" quat="0.533086 -0.604994 0.297505 -0.511167" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0532356 0.0206334 0.001" pos="-0.165888 -0.446907 0.571063" quat="0.0885125 -0.636622 0.38078 -0.664745" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111071 0.0473254 0.001" pos="0.108731 -0.269909 0.597165" quat="0.699266 0.16489 -0.179379 0.672058" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0761764 0.0251979 0.001" pos="0.266778 -0.412629 0.438536" quat="0.804742 -0.215014 0.30702 0.460325" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.120862 0.0494773 0.001" pos="-0.177963 -0.275076 0.471657" quat="0.582997 -0.103036 0.210446 0.777953" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.122167 0.0401716 0.001" pos="0.104164 -0.787604 0.42493" quat="0.538507 0.250035 0.0737178 -0.801286" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0827497 0.0263438 0.001" pos="-0.139563 -0.354115 0.621384" quat="0.809285 0.18985 -0.429023 0.353488" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0598961 0.0256248 0.001" pos="-0.058443 -0.600361 0.568526" quat="0.485738 0.0413755 -0.419238 0.765889" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119779 0.0471805 0.001" pos="0.124638 -0.719019 0.606121" quat="0.471893 -0.485052 -0.229325 -0.699608" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0596205 0.0207891 0.001" pos="0.0079839 -0.735681 0.503264" quat="0.791963 0.0434555 0.192166 -0.577909" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0766266 0.0297057 0.001" pos="0.202551 -0.689349 0.484169" quat="0.843524 0.106063 0.0264919 -0.525848" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108886 0.0411145 0.001" pos="0.182335 -0.373748 0.51057" quat="0.934412 0.0171277 0.336761 0.114776" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0927554 0.0285839 0.001" pos="0.199573 -0.552996 0.532839" quat="0.849765 0.115976 -0.116903 0.500783" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.062491 0.0188702 0.001" pos="-0.044994 -0.32926 0.546412" quat="0.76464 -0.146772 0.171524 0.603625" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123047 0.0487791 0.001" pos="0.30053 -0.304084 0.510555" quat="0.718439 -0.0588119 0.0124036 0.692988" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.104815 0.0314578 0.001" pos="-0.157874 -0.286398 0.510659" quat="0.694507 -0.0212563 0.019904 0.718896" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124423 0.05 0.001" pos="0.234501 -0.70343 0.429268" quat="0.834578 0.276699 0.140767 -0.455085" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.053506 0.0193677 0.001" pos="0.20686 -0.680084 0.522783" quat="0.597463 -0.530956 0.29478 -0.523668" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0933032 0.0371429 0.001" pos="-0.000426853 -0.27559 0.573502" quat="0.335376 -0.342825 -0.318562 0.817626" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116047 0.0359894 0.001" pos="-0.131591 -0.601347 0.595705" quat="0.20056 0.208391 0.184475 0.939318" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0955779 0.0286968 0.001" pos="0.184189 -0.575082 0.613088" quat="0.672202 0.327655 -0.481871 0.456713" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0979846 0.0322723 0.001" pos="-0.137492 -0.303323 0.590068" quat="0.765028 -0.266084 -0.44414 0.382977" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.107821 0.0440131 0.001" pos="0.173873 -0.289596 0.623852" quat="0.979932 -0.0319794 0.0220657 0.195509" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102619 0.0444983 0.001" pos="-0.157663 -0.330421 0.609425" quat="0.284039 0.0628752 -0.132999 0.947459" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.047796 0.0173724 0.001" pos="0.157008 -0.490726 0.65306" quat="0.525473 -0.362249 -0.361259 -0.679813" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0839836 0.0310824 0.001" pos="-0.038757 -0.776142 0.446299" quat="0.696537 0.323458 0.129511 -0.627246" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.107567 0.0355122 0.001" pos="0.172038 -0.313733 0.606728" quat="0.970148 -0.154184 -0.0112398 0.186854" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0892959 0.0329749 0.001" pos="0.330258 -0.493474 0.579832" quat="0.877357 0.253485 -0.380891 -0.144612" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.092574 0.0416395 0.001" pos="0.131033 -0.362656 0.613429" quat="0.568268 0.0474676 -0.0553571 0.819606" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0863119 0.0312505 0.001" pos="0.228215 -0.584769 0.472279" quat="0.91343 -0.239703 0.0590575 0.323574" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.119525 0.0447648 0.001" pos="0.333653 -0.499816 0.58922" quat="0.916877 -0.339448 -0.0537768 0.203025" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0898683 0.0324709 0.001" pos="-0.0864325 -0.311373 0.539674" quat="0.376053 -0.422771 -0.300086 0.767982" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0505598 0.0215437 0.001" pos="-0.216308 -0.332216 0.51897" quat="-0.0196392 0.186315 0.412575 0.89145" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.047528 0.0160635 0.001" pos="0.23894 -0.502148 0.577139" quat="0.922887 -0.0612969 -0.1282 0.357892" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.11467 0.0470711 0.001" pos="0.209869 -0.708315 0.59423" quat="0.628865 -0.449453 -0.0308668 -0.633694" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.121142 0.0483273 0.001" pos="0.0429439 -0.546674 0.642731" quat="0.370157 -0.200091 -0.423854 -0.802057" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0675102 0.0244454 0.001" pos="0.280082 -0.419445 0.606233" quat="0.718188 0.126054 -0.635042 0.255026" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0888951 0.0393524 0.001" pos="-0.0687309 -0.367657 0.608544" quat="0.647421 0.658469 -0.196352 0.329714" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0741174 0.0316136 0.001" pos="0.265766 -0.527238 0.582647" quat="0.925739 -0.282272 -0.211304 0.13668" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0691469 0.0303512 0.001" pos="0.220099 -0.466503 0.581695" quat="0.89034 -0.448754 -0.0293099 0.0710989" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0933383 0.030747 0.001" pos="0.117567 -0.354746 0.721751" quat="0.290468 0.583387 -0.124044 0.748265" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0865993 0.0290313 0.001" pos="0.0557122 -0.280193 0.571598" quat="0.588293 -0.197711 -0.29534 0.726358" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0665664 0.0240395 0.001" pos="0.201157 -0.597935 0.584699" quat="0.732602 -0.288573 -0.600811 -0.138006" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.110967 0.0352979 0.001" pos="0.231744 -0.529651 0.597649" quat="0.78568 0.214229 -0.308805 0.491378" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0822431 0.0296712 0.001" pos="-0.235678 -0.406582 0.545074" quat="0.114704 -0.0159611 -0.326964 -0.937914" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0804386 0.0299914 0.001" pos="-0.140786 -0.335213 0.606222" quat="0.805988 0.198968 -0.314264 0.460471" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0930754 0.0372642 0.001" pos="-0.049337 -0.547272 0.619136" quat="0.648984 0.407512 -0.4472 -0.461265" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.111363 0.0347154 0.001" pos="0.248313 -0.502431 0.656376" quat="0.833374 -0.159323 -0.482637 0.217176" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103325 0.0436364 0.001" pos="-0.13263 -0.319804 0.482132" quat="0.624814 -0.0609275 0.399303 0.668171" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0427204 0.0173506 0.001" pos="-0.0308389 -0.464697 0.635066" quat="0.87116 0.248494 -0.411997 -0.0979299" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0684892 0.0223289 0.001" pos="-0.0470969 -0.742598 0.439832" quat="0.505709 0.497482 0.0333287 -0.704031" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0445203 0.015 0.001" pos="0.214995 -0.577316 0.539779" quat="0.898072 -0.0975501 0.105112 -0.415814" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.11447 0.0489422 0.001" pos="0.325335 -0.499844 0.582256" quat="0.960173 0.185999 0.0601408 0.199636" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0555117 0.0175107 0.001" pos="0.322896 -0.493162 0.543912" quat="0.924106 -0.0126811 -0.215733 -0.31516" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0418634 0.0161958 0.001" pos="0.19606 -0.64883 0.467242" quat="0.929752 -0.202313 0.307603 0.00325167" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0603038 0.0225141 0.001" pos="0.01739 -0.373539 0.668418" quat="0.0831253 -0.477669 -0.0392027 -0.873719" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0661813 0.0205251 0.001" pos="0.189486 -0.692068 0.565153" quat="0.860239 0.00146076 -0.506705 -0.0568998" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.105144 0.0322857 0.001" pos="0.310756 -0.329197 0.4841" quat="0.60985 -0.439519 -0.182592 0.633693" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.123811 0.047842 0.001" pos="-0.132842 -0.271015 0.552945" quat="0.748039 0.173241 -0.00292886 0.640638" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0541005 0.0226166 0.001" pos="0.275568 -0.530797 0.58914" quat="0.982168 -0.0507551 0.0302342 0.17848" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0869282 0.0314006 0.001" pos="0.326923 -0.367654 0.461437" quat="0.670086 -0.454994 0.0641176 0.58297" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0705531 0.0267117 0.001" pos="0.241236 -0.551854 0.489274" quat="0.882466 0.18264 0.208133 0.380232" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0488065 0.0156357 0.001" pos="0.199357 -0.681959 0.535664" quat="0.806584 -0.480572 -0.305028 -0.159468" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.114032 0.05 0.001" pos="0.236246 -0.459143 0.590307" quat="0.927677 0.189959 0.0565561 -0.316439" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0711026 0.0283992 0.001" pos="-0.0322944 -0.387221 0.644491" quat="0.610445 0.533289 -0.0939403 0.578044" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0448852 0.0183438 0.001" pos="-0.00952219 -0.649383 0.596731" quat="0.441717 0.563358 -0.0832479 0.693242" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0563952 0.0220803 0.001" pos="-0.158997 -0.321581 0.432191" quat="0.520542 -0.385537 0.300472 0.700082" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0641084 0.0281498 0.001" pos="0.157854 -0.444989 0.660107" quat="0.809607 -0.206535 -0.231949 -0.498075" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0818971 0.0361474 0.001" pos="0.0835157 -0.296846 0.54622" quat="0.79941 -0.0429899 0.297279 0.520308" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0928701 0.0330536 0.001" pos="0.370031 -0.517974 0.512237" quat="0.966304 0.104396 0.227502 -0.0600066" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0791781 0.0339773 0.001" pos="0.261226 -0.4811 0.576102" quat="0.89657 -0.254414 -0.182397 0.313318" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.044394 0.0166571 0.001" pos="0.316102 -0.446841 0.579558" quat="0.815546 0.107525 -0.568324 0.0181601" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.108164 0.0423064 0.001" pos="0.171842 -0.692534 0.584836" quat="0.609337 -0.459513 -0.0948506 -0.639187" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0934214 0.0302836 0.001" pos="0.261783 -0.457144 0.611095" quat="0.884896 0.171387 -0.0200051 0.432649" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102526 0.0317219 0.001" pos="0.315221 -0.519323 0.582871" quat="0.881441 -0.13222 -0.333369 -0.307319" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0898323 0.0321628 0.001" pos="0.291618 -0.612471 0.560361" quat="0.895981 -0.285918 0.253808 -0.225943" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0452276 0.018311 0.001" pos="0.111597 -0.516028 0.624134" quat="0.346905 -0.407047 0.0420339 -0.843921" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0459136 0.0193819 0.001" pos="0.142617 -0.593391 0.537229" quat="0.363769 -0.305115 0.505993 -0.720103" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.102427 0.0354308 0.001" pos="0.167107 -0.451686 0.613375" quat="0.911866 0.122275 -0.194594 -0.34012" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0619933 0.0211669 0.001" pos="-0.0371297 -0.435555 0.639858" quat="0.648761 -0.493986 -0.23465 -0.529175" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0496792 0.0175917 0.001" pos="0.0536823 -0.301035 0.579606" quat="0.585301 -0.348221 0.011581 0.732141" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0751763 0.02437 0.001" pos="0.197913 -0.635192 0.591126" quat="0.703981 -0.329242 -0.491824 -0.392581" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0589837 0.021845 0.001" pos="0.0988508 -0.51434 0.641552" quat="0.203676 -0.429338 0.205993 -0.855425" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0802432 0.0256296 0.001" pos="0.240433 -0.537251 0.65113" quat="0.0934376 -0.529181 0.0908858 -0.838437" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0617779 0.0215604 0.001" pos="0.211998 -0.57513 0.574585" quat="0.737338 0.312964 -0.372968 0.468274" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0544067 0.0201969 0.001" pos="-0.177574 -0.359088 0.484905" quat="0.390395 -0.110232 0.27071 0.873016" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0680411 0.0263668 0.001" pos="0.266066 -0.590723 0.594068" quat="0.614019 -0.187207 -0.0196525 -0.766517" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.115063 0.0438684 0.001" pos="0.105312 -0.354958 0.616183" quat="0.535181 -0.0100652 -0.230186 0.812708" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0645542 0.0211971 0.001" pos="-0.120219 -0.436683 0.584072" quat="0.680569 -0.325278 -0.407037 -0.515113" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0407015 0.0176247 0.001" pos="-0.145865 -0.332422 0.44573" quat="0.685499 0.135151 0.659359 0.277616" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0506933 0.0167676 0.001" pos="0.129453 -0.432575 0.551278" quat="0.954672 -0.0634595 0.221097 -0.188918" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.12285 0.0422149 0.001" pos="-0.189311 -0.379385 0.611678" quat="0.0242052 0.0519639 0.0873227 0.994529" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.109523 0.0343238 0.001" pos="0.348537 -0.48265 0.62382" quat="0.842027 -0.179307 -0.429591 -0.272562" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.122433 0.0386104 0.001" pos="-0.181246 -0.303366 0.475847" quat="0.287969 -0.4815 -0.197578 0.803862" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.123064 0.0461902 0.001" pos="0.273736 -0.334461 0.443544" quat="0.665532 -0.35664 0.034336 0.654749" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122388 0.048493 0.001" pos="-0.135809 -0.432199 0.685263" quat="0.0945843 -0.477837 0.0399762 -0.872426" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0447661 0.0187266 0.001" pos="0.206048 -0.689281 0.530253" quat="0.957917 0.0299174 -0.282374 0.0420048" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0620697 0.0212995 0.001" pos="0.264055 -0.551979 0.551783" quat="0.960606 -0.273203 -0.00188544 0.0509118" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0529415 0.0222396 0.001" pos="-0.17182 -0.423033 0.609722" quat="0.272487 -0.330725 -0.103368 -0.897601" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.11016 0.0331552 0.001" pos="0.364475 -0.492448 0.615055" quat="0.879986 -0.0520629 -0.39703 -0.255501" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0473158 0.0154552 0.001" pos="0.317867 -0.401037 0.482541" quat="0.82456 -0.0515644 0.380022 0.415962" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0528396 0.0169575 0.001" pos="-0.0244585 -0.412689 0.651293" quat="0.832492 0.0422891 -0.529388 -0.15785" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0524354 0.0161665 0.001" pos="0.231444 -0.579821 0.476018" quat="0.822575 -0.409764 0.181904 0.349821" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.108665 0.0343093 0.001" pos="0.246632 -0.629454 0.477082" quat="0.813568 -0.340766 0.398826 -0.250844" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0663481 0.0282084 0.001" pos="0.292335 -0.372768 0.567943" quat="0.687094 0.104012 -0.291166 0.657499" material="leaf"/>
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
    <body name="avocado" pos="0.00964555 -0.378306 0.582075" quat="0.986825 0.160561 -0.0198974 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190151 0.0190151 0.0267768" pos="0 0 -0.00185466" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174333 0.0174333 0.0261925" pos="0 0 0.002439" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266315 -0.00042089 -0.00203276 0.0559767" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00042089 -0.00203276 0.0559767 -0.00168356 -0.00813104 0.085322" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00168356 -0.00813104 0.085322 -0.00378801 -0.0182949 0.114667" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0466147 -0.0492487 0.608716" xyaxes="-0.993748 0.111646 0 -0.00895365 -0.0796953 0.996779" fovy="69.4"/>
  </worldbody>
</mujoco>
