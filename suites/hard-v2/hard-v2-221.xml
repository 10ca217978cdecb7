<mujoco model="hard-v2-221">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.291824" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.291824 -0.00895555 -0.387218 0.54534" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00895555 -0.387218 0.54534 0.00573085 -0.336711 0.75459" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.00573085 -0.336711 0.75459 0.0094471 -0.350527 0.876086" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.00573085 -0.336711 0.75459 0.0208302 -0.308612 0.796741" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.00573085 -0.336711 0.75459 -0.0320625 -0.329636 0.839292" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.00895555 -0.387218 0.54534 -0.0344456 -0.266024 0.627458" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.00895555 -0.387218 0.54534 -0.0234569 -0.364781 0.71396" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0234569 -0.364781 0.71396 -0.0747703 -0.313155 0.79968" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0234569 -0.364781 0.71396 -0.0715369 -0.341603 0.80487" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0234569 -0.364781 0.71396 -0.0106054 -0.394359 0.845383" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.291824 -0.088136 -0.580669 0.554803" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.088136 -0.580669 0.554803 -0.227571 -0.547058 0.687813" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.227571 -0.547058 0.687813 -0.293501 -0.533154 0.826583" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.227571 -0.547058 0.687813 -0.266247 -0.546532 0.802583" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.227571 -0.547058 0.687813 -0.336501 -0.528638 0.732666" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.088136 -0.580669 0.554803 -0.121283 -0.574299 0.772846" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.121283 -0.574299 0.772846 -0.188845 -0.629707 0.894251" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.121283 -0.574299 0.772846 -0.14882 -0.62582 0.901584" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.088136 -0.580669 0.554803 -0.191401 -0.526463 0.74149" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.191401 -0.526463 0.74149 -0.297136 -0.467245 0.82783" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.191401 -0.526463 0.74149 -0.203207 -0.474489 0.89884" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.291824 0.0610625 -0.554205 0.445612" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0610625 -0.554205 0.445612 0.0939415 -0.623509 0.514789" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0939415 -0.623509 0.514789 0.105934 -0.662499 0.579482" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0939415 -0.623509 0.514789 0.111782 -0.690276 0.543831" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0939415 -0.623509 0.514789 0.106012 -0.687708 0.555733" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0610625 -0.554205 0.445612 0.16095 -0.609928 0.487105" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.16095 -0.609928 0.487105 0.245661 -0.613752 0.490368" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.16095 -0.609928 0.487105 0.237102 -0.602927 0.529758" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.16095 -0.609928 0.487105 0.252834 -0.633926 0.491522" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0610625 -0.554205 0.445612 0.144777 -0.509174 0.506675" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.144777 -0.509174 0.506675 0.182677 -0.472255 0.561964" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.144777 -0.509174 0.506675 0.22702 -0.510733 0.543087" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.00399444 -0.342683 0.72985 0.0164392 -0.318247 0.723078" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.065267 0.0217709 0.001" pos="-0.122134 -0.40189 0.817555" quat="0.411435 0.0992188 -0.412726 -0.806557" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.104096 0.032518 0.001" pos="-0.363963 -0.416984 0.725082" quat="0.571502 -0.138295 -0.164031 0.792056" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0796366 0.033427 0.001" pos="-0.290792 -0.487152 0.843421" quat="0.0535277 0.080744 0.031411 0.994801" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0420848 0.0162536 0.001" pos="0.157847 -0.698656 0.543504" quat="0.872479 -0.45398 0.134125 -0.121214" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0938387 0.0282326 0.001" pos="-0.38883 -0.463216 0.769334" quat="-0.0190572 -0.279993 -0.130814 0.950857" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0495497 0.0203404 0.001" pos="-0.013348 -0.458691 0.846122" quat="0.57751 0.381752 -0.410869 -0.59324" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0450592 0.0156465 0.001" pos="-0.317977 -0.417971 0.800538" quat="0.493015 -0.288844 -0.0198182 0.820434" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0659638 0.0209353 0.001" pos="0.0511337 -0.743879 0.545757" quat="0.329484 0.13 -0.374244 -0.857019" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0809575 0.0336123 0.001" pos="-0.137326 -0.405077 0.90588" quat="0.906727 0.145345 0.0228978 0.395217" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0671774 0.0241228 0.001" pos="-0.297069 -0.471166 0.813677" quat="0.539455 0.146485 0.0984445 0.82331" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0720102 0.031474 0.001" pos="-0.115967 -0.286846 0.757989" quat="0.380493 -0.148343 -0.0347143 0.912148" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107185 0.0351449 0.001" pos="-0.263238 -0.645917 0.877928" quat="0.117327 -0.00461198 0.146504 -0.982217" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0998883 0.0370962 0.001" pos="0.234043 -0.614663 0.638635" quat="0.638589 -0.34669 -0.570031 -0.383503" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117444 0.0413471 0.001" pos="-0.283162 -0.664542 0.779709" quat="0.585009 -0.205944 0.0230603 -0.784104" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0841132 0.0339657 0.001" pos="-0.0603343 -0.197177 0.563043" quat="0.568816 -0.204149 0.279951 0.745921" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0682628 0.0248691 0.001" pos="-0.216824 -0.619165 0.838002" quat="0.109911 -0.00374118 0.124187 -0.986146" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0927932 0.0337256 0.001" pos="-0.356283 -0.547518 0.846217" quat="0.338254 -0.202411 0.123222 -0.910731" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0481233 0.0189751 0.001" pos="-0.00896553 -0.334193 0.854622" quat="0.557793 0.466639 0.139582 0.672035" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112848 0.0340007 0.001" pos="0.299785 -0.666172 0.387082" quat="0.705014 0.463277 0.266704 -0.466045" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0478209 0.0177206 0.001" pos="-0.332565 -0.58213 0.831256" quat="0.43188 -0.050641 0.0194564 -0.900298" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0761252 0.0272496 0.001" pos="-0.114221 -0.660586 0.922859" quat="0.869456 -0.28092 -0.225467 -0.338076" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100495 0.0326944 0.001" pos="0.184938 -0.606795 0.642685" quat="0.89871 0.18532 -0.238964 0.317606" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.102643 0.0345793 0.001" pos="-0.385653 -0.539557 0.633726" quat="-0.0288022 0.400762 -0.12628 -0.90698" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.105855 0.0437627 0.001" pos="-0.401625 -0.484719 0.802726" quat="0.184881 -0.135971 -0.170843 0.958198" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0687463 0.0304749 0.001" pos="-0.232051 -0.475471 0.820043" quat="0.677279 0.461627 0.0899361 0.565778" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.1243 0.05 0.001" pos="-0.249109 -0.365954 0.824245" quat="0.56419 0.00718013 0.0863398 0.821087" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0842871 0.0363688 0.001" pos="-0.212458 -0.562985 0.944711" quat="0.321143 0.276395 0.0986648 0.90041" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0503685 0.021078 0.001" pos="0.270584 -0.69483 0.475751" quat="0.774637 -0.188965 0.285442 -0.531745" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0750284 0.0306333 0.001" pos="-0.100055 -0.271685 0.828161" quat="0.344676 -0.059849 0.0167158 0.936663" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0725764 0.0280487 0.001" pos="-0.213867 -0.603904 0.839198" quat="0.884748 -0.060313 -0.252274 -0.387222" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0595 0.0254912 0.001" pos="0.11963 -0.69725 0.613898" quat="0.57764 -0.479549 -0.425493 -0.505292" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114591 0.0435107 0.001" pos="-0.420473 -0.531124 0.800739" quat="-0.00498832 -0.100408 -0.127009 0.986794" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0548831 0.0190104 0.001" pos="-0.355931 -0.588646 0.724891" quat="0.438196 0.108956 -0.234712 -0.860827" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0625696 0.026035 0.001" pos="0.272738 -0.587444 0.442988" quat="0.891255 0.10436 0.369695 0.24104" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.083129 0.0267471 0.001" pos="0.278751 -0.582261 0.503023" quat="0.866779 -0.167792 0.297714 -0.363191" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0411638 0.015 0.001" pos="-0.145291 -0.521141 0.814037" quat="0.942044 0.236035 -0.234387 -0.0436259" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0862527 0.0330738 0.001" pos="-0.0263471 -0.440585 0.856143" quat="0.565038 -0.0958614 0.0116015 -0.819395" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.107361 0.0382294 0.001" pos="-0.0859296 -0.458665 0.889243" quat="0.94984 0.253146 -0.0992137 0.154527" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0420333 0.0177932 0.001" pos="-0.0882771 -0.26244 0.624846" quat="0.0976001 0.0524564 0.232663 0.966225" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0921308 0.0318576 0.001" pos="0.256312 -0.686554 0.584744" quat="0.7835 0.164699 -0.447904 -0.397975" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.110601 0.0446189 0.001" pos="-0.0416105 -0.406564 0.860377" quat="0.400995 -0.600664 -0.0272641 -0.691131" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.070042 0.0303973 0.001" pos="0.236447 -0.626199 0.439696" quat="0.932732 -0.019071 0.345094 -0.102752" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.044983 0.0163659 0.001" pos="-0.0295302 -0.295788 0.822043" quat="0.110976 0.294021 0.125815 0.94096" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0472029 0.0173023 0.001" pos="-0.270387 -0.48642 0.817936" quat="0.665694 -0.152798 -0.335351 0.648879" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.118439 0.0362172 0.001" pos="-0.13118 -0.525245 0.796132" quat="0.909517 -0.271972 -0.314305 -0.00471983" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0401395 0.0153887 0.001" pos="-0.030121 -0.320614 0.829628" quat="0.825108 -0.387098 -0.406137 0.0663719" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.122585 0.0475962 0.001" pos="-0.173649 -0.3423 0.884877" quat="0.777614 -0.0320931 0.0101392 0.627841" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0727301 0.0251443 0.001" pos="0.293822 -0.541352 0.478733" quat="0.880036 0.00438176 0.0776838 0.468489" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0664932 0.0269251 0.001" pos="-0.249324 -0.469535 0.800761" quat="0.716628 0.185805 -0.041285 0.670982" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0947344 0.0333127 0.001" pos="0.210708 -0.720037 0.549799" quat="0.908045 -0.390509 0.0840076 -0.126095" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0874337 0.0315003 0.001" pos="0.00941281 -0.475519 0.767449" quat="0.786476 -0.127447 0.0982477 -0.596288" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0540922 0.0206914 0.001" pos="-0.277676 -0.46891 0.80673" quat="0.583433 0.396837 0.270831 0.654811" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0694782 0.0215618 0.001" pos="-0.0990156 -0.606229 0.894442" quat="0.774017 -0.46884 -0.342088 -0.253105" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.1211 0.0422561 0.001" pos="-0.272179 -0.726146 0.846518" quat="0.357255 0.257336 -0.147142 -0.885718" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0845113 0.0370856 0.001" pos="-0.207203 -0.700664 0.829529" quat="0.555412 0.00673566 0.254865 -0.791528" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0941286 0.0334257 0.001" pos="-0.0883368 -0.209514 0.768319" quat="0.656129 -0.0856563 0.122421 0.73971" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0532262 0.0163473 0.001" pos="-0.223453 -0.684019 0.871726" quat="0.492737 0.0598864 0.2334 -0.836151" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0448401 0.0152944 0.001" pos="-0.280782 -0.417155 0.856193" quat="0.662153 0.445196 0.0461816 0.601017" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0406215 0.0165249 0.001" pos="0.159216 -0.431274 0.535393" quat="0.640103 0.0549972 0.155804 0.750312" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0984992 0.0306057 0.001" pos="0.201338 -0.690668 0.617265" quat="0.958563 0.0331682 -0.282918 -0.00381343" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106055 0.0423188 0.001" pos="-0.000675619 -0.287891 0.90213" quat="0.718665 -0.156631 -0.438662 0.516297" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.124426 0.0395572 0.001" pos="-0.194991 -0.406112 0.79877" quat="0.239283 0.004443 0.073446 -0.968158" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0412095 0.015 0.001" pos="-0.32492 -0.579335 0.832874" quat="0.421474 -0.207058 0.278783 -0.837715" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0490841 0.0190798 0.001" pos="0.0370551 -0.356935 0.866232" quat="0.826952 0.4336 -0.00907598 0.357853" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0420351 0.0156441 0.001" pos="0.271854 -0.58198 0.45157" quat="0.83805 -0.192127 0.312886 0.403562" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.064798 0.0287709 0.001" pos="0.294048 -0.647737 0.543954" quat="0.896167 -0.00797669 -0.372522 -0.240932" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0545489 0.0182235 0.001" pos="-0.25878 -0.416817 0.800983" quat="0.697014 0.215392 0.194255 0.655777" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.123205 0.0490783 0.001" pos="0.123469 -0.349571 0.578864" quat="0.538631 -0.0313018 -0.17574 0.823415" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0492457 0.0212495 0.001" pos="-0.209299 -0.634294 0.815131" quat="0.264131 0.162278 0.0845997 -0.946965" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100102 0.0325466 0.001" pos="-0.0980902 -0.243828 0.811313" quat="0.406157 -0.109718 -0.142409 0.895945" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.113337 0.0366937 0.001" pos="-0.121609 -0.546111 0.967268" quat="0.89769 0.10981 -0.330062 -0.270469" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0616961 0.018872 0.001" pos="0.278237 -0.634975 0.424256" quat="0.771232 0.342883 0.400012 -0.357243" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0686387 0.0275028 0.001" pos="-0.211956 -0.529268 0.839235" quat="0.686808 -0.623585 -0.309793 -0.208483" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100738 0.0410656 0.001" pos="0.275698 -0.726098 0.432275" quat="0.532174 0.594895 -0.168901 -0.578242" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0868551 0.0332187 0.001" pos="-0.049245 -0.24441 0.825635" quat="0.706876 -0.331294 -0.377593 0.49799" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0485837 0.0217477 0.001" pos="-0.113482 -0.630182 0.874187" quat="0.816373 -0.413027 -0.188757 -0.356812" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0584004 0.0229267 0.001" pos="-0.0527692 -0.222843 0.574693" quat="0.600075 -0.00590119 0.512102 0.614513" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0669701 0.0259441 0.001" pos="-0.364935 -0.549314 0.795591" quat="0.104856 0.0671188 0.202177 -0.971404" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0967561 0.0292786 0.001" pos="-0.139806 -0.522952 0.930032" quat="0.618473 0.340694 -0.138878 0.694357" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101785 0.0411265 0.001" pos="-0.186424 -0.477197 0.841359" quat="0.899587 0.0562303 -0.259637 0.346654" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0763345 0.027751 0.001" pos="0.0168583 -0.311657 0.858033" quat="0.771954 0.262304 -0.0854672 0.572695" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0900007 0.0389789 0.001" pos="0.143304 -0.402279 0.491332" quat="0.679172 0.101594 0.255321 0.680599" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.074489 0.0254144 0.001" pos="-0.0615118 -0.423422 0.825461" quat="0.590894 -0.349257 -0.0370134 -0.726288" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0584778 0.0204198 0.001" pos="-0.0383253 -0.285882 0.83393" quat="0.213328 0.227928 -0.19219 0.930378" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.110777 0.0364942 0.001" pos="0.294219 -0.551703 0.564918" quat="0.863785 0.268326 -0.238941 0.353247" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0471705 0.019161 0.001" pos="-0.177009 -0.52005 0.929725" quat="0.796954 -0.269842 -0.1857 -0.507508" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0676061 0.028125 0.001" pos="0.0196507 -0.365904 0.891781" quat="0.701228 -0.563365 -0.130602 -0.416944" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0698893 0.0289486 0.001" pos="-0.101406 -0.28226 0.826911" quat="0.300461 -0.0359337 0.129778 0.94424" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.043003 0.015 0.001" pos="-0.264087 -0.602556 0.789341" quat="0.596715 -0.289703 0.155679 -0.731961" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.122104 0.0492188 0.001" pos="-0.365291 -0.442859 0.718537" quat="0.101889 -0.349875 -0.177924 0.914084" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0823492 0.0323285 0.001" pos="0.0380203 -0.29675 0.896478" quat="0.915817 -0.115253 -0.357927 0.141015" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0868133 0.0344656 0.001" pos="-0.211739 -0.699786 0.876738" quat="0.327784 0.275898 -0.411178 -0.804593" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0556327 0.0232457 0.001" pos="-0.263156 -0.514284 0.78717" quat="0.0571844 0.077021 -0.499681 0.860882" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0727667 0.0313871 0.001" pos="0.0265218 -0.25063 0.685009" quat="0.894096 -0.205253 -0.396266 0.0379075" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0753483 0.0268596 0.001" pos="-0.15239 -0.597425 0.970354" quat="0.793624 0.268162 -0.408035 0.362985" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0462399 0.015 0.001" pos="-0.27481 -0.478268 0.838575" quat="0.635672 0.463284 0.16702 0.594469" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0558369 0.0210949 0.001" pos="-0.0978769 -0.278149 0.635923" quat="-0.0410783 0.151779 0.525411 0.836193" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0864363 0.0267215 0.001" pos="0.282761 -0.70283 0.423361" quat="0.803772 -0.0383246 0.437157 -0.401716" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.105509 0.0443249 0.001" pos="0.25747 -0.647439 0.381842" quat="0.792417 -0.268827 0.544833 0.0544422" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111863 0.0482934 0.001" pos="0.144729 -0.549769 0.638722" quat="0.594294 -0.318001 -0.450943 -0.585099" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0741111 0.0324646 0.001" pos="-0.0203057 -0.316893 0.887864" quat="0.587701 0.317233 -0.0118385 0.744198" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0850186 0.0294675 0.001" pos="-0.228557 -0.388084 0.861618" quat="0.60138 -0.0315517 0.0321875 0.797691" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0871494 0.0307663 0.001" pos="-0.163856 -0.725493 0.885286" quat="0.616132 -0.21594 0.361565 -0.665599" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0798125 0.026648 0.001" pos="0.286049 -0.634671 0.407177" quat="0.812389 0.230241 0.464249 -0.26737" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0801484 0.0356295 0.001" pos="0.283399 -0.669623 0.542559" quat="0.888747 0.0159943 -0.318502 -0.329287" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.109157 0.0329886 0.001" pos="-0.0393584 -0.645276 0.956851" quat="0.969936 -0.00682434 -0.228886 -0.0823923" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0663849 0.0287001 0.001" pos="-0.353573 -0.588285 0.771906" quat="0.423628 -0.322763 -0.0330708 -0.845736" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0453496 0.0183425 0.001" pos="-0.205117 -0.444305 0.80475" quat="0.649703 -0.0830211 -0.0284087 0.755107" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.092689 0.0338552 0.001" pos="-0.0703415 -0.384185 0.871892" quat="0.486671 -0.488605 -0.127659 -0.712825" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.103852 0.0338842 0.001" pos="-0.10447 -0.414502 0.833838" quat="0.460915 -0.258157 -0.197014 -0.825892" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0997564 0.0361038 0.001" pos="-0.0343964 -0.175669 0.556712" quat="0.660173 0.253743 0.606515 0.363215" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0777248 0.0243252 0.001" pos="0.249836 -0.528378 0.577756" quat="0.940032 -0.125924 -0.1087 -0.297771" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.118505 0.0369083 0.001" pos="0.337729 -0.557561 0.42235" quat="0.767641 -0.478198 0.0759228 0.419869" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0530048 0.0161476 0.001" pos="-0.258425 -0.474022 0.872764" quat="0.667828 0.381435 -0.51346 0.38062" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0798026 0.0350203 0.001" pos="-0.0312083 -0.373731 0.846234" quat="0.742809 -0.241901 -0.462778 -0.418994" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.103466 0.0312741 0.001" pos="0.0310954 -0.285002 0.80616" quat="0.884314 0.122861 -0.244526 0.378287" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.100249 0.0422863 0.001" pos="-0.355956 -0.484154 0.836932" quat="0.238508 0.597541 0.0179575 0.765334" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.04258 0.0174921 0.001" pos="0.227712 -0.584548 0.577481" quat="0.521551 0.496226 -0.311693 0.620154" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0694676 0.0272566 0.001" pos="-0.189851 -0.665845 0.79546" quat="0.484484 0.154952 0.0595511 -0.858905" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.114408 0.0425846 0.001" pos="-0.400535 -0.551332 0.6302" quat="0.139045 0.370622 0.147232 -0.906437" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0841204 0.0324852 0.001" pos="0.24866 -0.5881 0.403412" quat="0.8287 0.193179 0.52482 0.0224216" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0690302 0.0278457 0.001" pos="-0.0869495 -0.420212 0.869138" quat="0.18099 -0.113916 -0.176226 -0.960838" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0824561 0.0370258 0.001" pos="0.277148 -0.532336 0.489848" quat="0.866553 -0.179007 -0.0964705 0.455781" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0515882 0.0160561 0.001" pos="-0.219425 -0.567281 0.80131" quat="0.580796 -0.683148 -0.073843 -0.4365" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0640158 0.021534 0.001" pos="-0.0511274 -0.323945 0.66763" quat="0.0366515 -0.571968 0.0401324 -0.818474" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0492691 0.0153652 0.001" pos="-0.312001 -0.409017 0.805046" quat="0.563458 -0.258586 -0.0449142 0.783346" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.092779 0.0289219 0.001" pos="-0.37842 -0.438169 0.763302" quat="0.234498 -0.260626 0.285107 0.892076" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.121909 0.05 0.001" pos="-0.109191 -0.247179 0.517834" quat="0.2065 -0.370491 -0.317758 0.848012" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0478001 0.0212451 0.001" pos="0.118101 -0.730429 0.513009" quat="0.66881 0.392882 0.116818 -0.620234" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.103246 0.0430764 0.001" pos="-0.324897 -0.521624 0.710085" quat="0.194751 0.155998 0.612503 -0.750051" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.108811 0.0385722 0.001" pos="0.0448342 -0.241704 0.719395" quat="0.894213 0.143345 -0.387635 0.171974" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0808758 0.0286513 0.001" pos="0.259783 -0.62196 0.404675" quat="0.771425 -0.367897 0.462576 0.235751" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0720031 0.0228262 0.001" pos="0.0323042 -0.243752 0.674896" quat="0.857696 0.377971 -0.216708 0.273007" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0765237 0.029473 0.001" pos="0.157644 -0.721616 0.494586" quat="0.6966 0.564157 0.0163398 -0.442954" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.111682 0.0450508 0.001" pos="0.0175151 -0.76253 0.587895" quat="0.13481 -0.33131 0.555223 -0.750857" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0736553 0.0290796 0.001" pos="-0.341418 -0.56324 0.760895" quat="0.0861048 0.0551787 -0.159243 -0.981928" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0732378 0.0245405 0.001" pos="-0.199892 -0.436829 0.815313" quat="0.714197 -0.364423 -0.518739 0.296695" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0871489 0.0296635 0.001" pos="0.0139935 -0.69032 0.608073" quat="0.235373 0.00307406 -0.727711 -0.644225" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0490444 0.0152144 0.001" pos="-0.318876 -0.577766 0.790355" quat="0.250647 0.0307435 -0.0378884 -0.966848" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0866306 0.038157 0.001" pos="-0.0793932 -0.466087 0.85031" quat="0.373246 -0.165558 0.190169 -0.892812" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0474674 0.0153045 0.001" pos="-0.0247183 -0.268442 0.804402" quat="0.372901 -0.0833672 -0.426897 0.819606" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.108877 0.0333014 0.001" pos="0.0614889 -0.304991 0.913443" quat="0.915573 0.166896 -0.32397 0.170043" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0585503 0.0186226 0.001" pos="0.287669 -0.62882 0.426946" quat="0.844694 0.152658 0.510461 -0.0511576" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0795727 0.0328799 0.001" pos="0.193848 -0.641396 0.576723" quat="0.977487 -0.177864 -0.111812 0.0195527" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0724833 0.0266436 0.001" pos="-0.226146 -0.698911 0.859888" quat="0.5162 -0.00345565 0.314997 -0.796431" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.100206 0.0314499 0.001" pos="0.0476404 -0.454087 0.856049" quat="0.818483 -0.0188368 -0.0606929 -0.571006" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0811851 0.0259854 0.001" pos="0.277475 -0.686808 0.553959" quat="0.747792 -0.388172 0.105906 -0.528123" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0654958 0.0205587 0.001" pos="-0.268807 -0.468782 0.814538" quat="0.630867 0.263104 0.104173 0.722448" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0637681 0.0216528 0.001" pos="-0.317336 -0.60237 0.790928" quat="0.355473 -0.144064 0.320504 -0.866119" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.101616 0.0336425 0.001" pos="0.248659 -0.51882 0.609651" quat="0.717202 0.188324 -0.323502 0.587794" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0464628 0.0160081 0.001" pos="-0.295894 -0.478406 0.888258" quat="0.636254 -0.324479 -0.555396 -0.425946" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.113909 0.0408072 0.001" pos="-0.0298691 -0.630089 0.934817" quat="0.887282 -0.39009 -0.194692 -0.150517" material="leaf"/>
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
    <body name="avocado" pos="0.0181828 -0.334939 0.602173" quat="0.995041 -0.0830691 -0.0547046 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186427 0.0186427 0.0269254" pos="0 0 -0.00199725" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169894 0.0169894 0.0262961" pos="0 0 0.00262652" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0269226 0.00128679 -0.00039347 0.0584358" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00128679 -0.00039347 0.0584358 0.00514716 -0.00157388 0.089949" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00514716 -0.00157388 0.089949 0.0115811 -0.00354123 0.121462" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0126187 0.0492192 0.600191" xyaxes="-0.998465 -0.0553871 0 -0.0029474 0.0531329 0.998583" fovy="69.4"/>
  </worldbody>
</mujoco>
