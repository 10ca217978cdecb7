<mujoco model="hard-v1-201">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.288984" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.288984 -0.038873 -0.544058 0.427377" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.038873 -0.544058 0.427377 -0.0752073 -0.611613 0.478389" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0752073 -0.611613 0.478389 -0.130947 -0.620683 0.520249" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0752073 -0.611613 0.478389 -0.101925 -0.669854 0.503885" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0752073 -0.611613 0.478389 -0.0898491 -0.647847 0.529654" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.038873 -0.544058 0.427377 -0.031253 -0.543329 0.530797" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.031253 -0.543329 0.530797 -0.0598145 -0.53532 0.598449" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.031253 -0.543329 0.530797 -0.0115097 -0.515406 0.59698" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.288984 0.0951367 -0.530837 0.432501" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0951367 -0.530837 0.432501 0.141165 -0.476896 0.54044" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.141165 -0.476896 0.54044 0.173359 -0.409845 0.579766" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.141165 -0.476896 0.54044 0.217742 -0.460864 0.598588" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0951367 -0.530837 0.432501 0.2087 -0.507111 0.47948" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.2087 -0.507111 0.47948 0.263039 -0.451473 0.496183" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.2087 -0.507111 0.47948 0.256282 -0.472455 0.543089" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0951367 -0.530837 0.432501 0.181908 -0.485783 0.470737" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.181908 -0.485783 0.470737 0.217046 -0.463655 0.521044" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.181908 -0.485783 0.470737 0.229773 -0.433832 0.492141" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.181908 -0.485783 0.470737 0.226742 -0.460691 0.530873" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.288984 0.0161668 -0.432166 0.443032" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0161668 -0.432166 0.443032 0.0785812 -0.346308 0.50206" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0785812 -0.346308 0.50206 0.102517 -0.311036 0.571957" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0785812 -0.346308 0.50206 0.134879 -0.296165 0.509811" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0161668 -0.432166 0.443032 0.00244685 -0.321293 0.516664" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.00244685 -0.321293 0.516664 -0.0274206 -0.259924 0.579896" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.00244685 -0.321293 0.516664 0.024948 -0.26897 0.596436" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.01 -0.5 0.288984 -0.0234471 -0.36854 0.663655" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0487826 0.0212398 0.001" pos="0.00551797 -0.227923 0.535279" quat="0.760975 -0.285615 -0.030125 0.58175" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111849 0.0442301 0.001" pos="0.363869 -0.503513 0.470176" quat="0.953641 0.263101 0.0427767 -0.139703" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113176 0.0389649 0.001" pos="-0.0746036 -0.405123 0.603402" quat="0.501128 0.0816902 0.0638098 0.859142" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.105764 0.0318209 0.001" pos="0.164312 -0.319467 0.503128" quat="0.548553 -0.414469 0.00719415 0.726122" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0585167 0.0177635 0.001" pos="-0.0672668 -0.307386 0.606578" quat="0.246784 -0.321739 -0.105584 -0.907983" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.101744 0.0311797 0.001" pos="-0.0674062 -0.413269 0.605502" quat="0.503786 -0.0824714 -0.208991 0.834099" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0949295 0.0408195 0.001" pos="0.298445 -0.532399 0.504091" quat="0.947202 -0.142885 0.0419026 -0.283964" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.088845 0.0300221 0.001" pos="0.157091 -0.439082 0.66392" quat="0.490187 0.414489 -0.410083 0.64788" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0512942 0.0161141 0.001" pos="0.226273 -0.472297 0.602202" quat="-0.0855924 0.516084 0.14169 0.84039" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0421575 0.017643 0.001" pos="0.128532 -0.387914 0.560312" quat="0.444292 0.112985 0.313266 0.831687" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0939932 0.042115 0.001" pos="-0.0125601 -0.717286 0.516028" quat="0.882518 -0.231652 0.0882215 -0.399644" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0489221 0.0164288 0.001" pos="0.183565 -0.325197 0.496361" quat="0.958527 0.221723 0.0580591 -0.169393" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0985339 0.043427 0.001" pos="-0.0629198 -0.422008 0.571581" quat="0.556223 -0.0146018 -0.0376782 0.83005" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0604898 0.0215182 0.001" pos="0.199581 -0.307008 0.547158" quat="0.956026 0.120677 -0.264015 -0.0417993" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.111428 0.0337301 0.001" pos="0.221889 -0.347547 0.590858" quat="0.973138 -0.160663 -0.0531867 -0.156079" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0964227 0.0322927 0.001" pos="0.0913987 -0.365396 0.620663" quat="0.0520023 0.420756 0.628752 0.651867" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0843201 0.0258304 0.001" pos="0.111755 -0.214723 0.549529" quat="0.735027 0.0789959 0.22194 0.635797" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0688916 0.0287397 0.001" pos="0.290335 -0.454929 0.484878" quat="0.939554 0.280543 0.195843 0.0134079" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0758201 0.0300179 0.001" pos="-0.0132349 -0.680501 0.56588" quat="0.938116 -0.204279 -0.163129 -0.227151" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.124664 0.038004 0.001" pos="-0.0629036 -0.39423 0.566902" quat="0.573668 -0.127803 -0.160854 0.792904" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0454594 0.015 0.001" pos="0.013003 -0.212381 0.580224" quat="0.626002 0.111052 0.321678 0.70165" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123362 0.045626 0.001" pos="-0.122073 -0.530054 0.673986" quat="-0.0436078 -0.32889 0.240552 -0.912176" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.105698 0.0370339 0.001" pos="0.154733 -0.22343 0.514559" quat="0.737991 0.450469 0.391092 0.315426" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.122358 0.05 0.001" pos="0.304726 -0.410532 0.557992" quat="0.978441 0.195267 0.063722 0.0215161" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0534927 0.0204967 0.001" pos="0.139013 -0.312061 0.559309" quat="0.868384 0.17359 -0.414441 0.209794" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0800432 0.0288949 0.001" pos="0.204651 -0.294412 0.574325" quat="0.875829 0.316187 -0.339467 0.133083" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0524566 0.0200738 0.001" pos="-0.163673 -0.667725 0.487574" quat="0.0693766 0.0796268 0.194681 -0.975164" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0529431 0.0197226 0.001" pos="0.229045 -0.394402 0.607031" quat="0.642926 0.412104 0.277123 0.583112" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0886935 0.0364303 0.001" pos="0.339526 -0.468673 0.435665" quat="0.953784 -0.0657902 0.292634 -0.0182219" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0655498 0.0284342 0.001" pos="-0.0923963 -0.482326 0.538919" quat="0.393587 -0.0950328 -0.0862247 0.910288" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0535667 0.017933 0.001" pos="0.208368 -0.370614 0.480491" quat="0.552052 -0.220118 -0.167299 0.786637" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.108076 0.0478548 0.001" pos="-0.136285 -0.736871 0.541105" quat="0.59505 -0.274862 0.139063 -0.742313" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.081179 0.0303493 0.001" pos="0.113271 -0.29429 0.624869" quat="0.975351 -0.0885915 -0.138147 -0.147502" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0737872 0.023595 0.001" pos="-0.11493 -0.629857 0.605662" quat="0.717122 -0.24985 -0.587404 -0.279762" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0844628 0.0325402 0.001" pos="-0.193842 -0.666744 0.54095" quat="-0.00432569 0.191465 0.0894007 0.97741" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.107983 0.0369298 0.001" pos="0.163371 -0.444006 0.60148" quat="0.31382 0.351079 -0.226344 0.85266" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0627051 0.0264003 0.001" pos="0.152744 -0.358934 0.606311" quat="0.482731 -0.769272 0.153088 -0.389558" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119397 0.0364435 0.001" pos="0.290857 -0.361718 0.544858" quat="0.875609 -0.0729362 0.191867 0.437238" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0564897 0.0225022 0.001" pos="-0.148558 -0.56348 0.559344" quat="0.588616 0.174235 -0.242117 0.751367" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0450347 0.016613 0.001" pos="-0.105897 -0.701019 0.506865" quat="0.605263 -0.00121888 0.315057 -0.731023" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0505795 0.0191447 0.001" pos="0.0867545 -0.283235 0.613083" quat="0.898638 0.404578 -0.162741 -0.0477625" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0493536 0.0195306 0.001" pos="0.268642 -0.469327 0.465238" quat="0.970199 -0.180589 0.148187 -0.0643584" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0961606 0.0382143 0.001" pos="-0.0317287 -0.749171 0.488767" quat="0.889833 0.0638828 0.0227234 -0.451221" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0597606 0.0238662 0.001" pos="0.171953 -0.450489 0.629354" quat="0.768149 -0.164125 -0.60284 -0.139979" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0661126 0.0218164 0.001" pos="0.0643637 -0.218283 0.551369" quat="0.822418 0.310814 0.336075 0.337752" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0694985 0.0282676 0.001" pos="0.188939 -0.386775 0.542006" quat="0.5759 0.0449221 -0.152839 0.801849" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0919303 0.0294449 0.001" pos="-0.180631 -0.567628 0.448301" quat="0.319732 -0.0736971 0.490231 0.807474" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106355 0.0457411 0.001" pos="-0.204854 -0.69424 0.460609" quat="0.353825 0.237307 0.0593318 -0.902759" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0597099 0.019692 0.001" pos="0.203588 -0.381979 0.531792" quat="0.486847 0.355763 0.00221957 0.797752" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0459011 0.0151037 0.001" pos="0.102338 -0.251313 0.560041" quat="0.702358 -0.0722802 0.0667447 0.704992" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0842136 0.037689 0.001" pos="-0.0678479 -0.709897 0.426784" quat="0.766361 0.0386165 0.377635 -0.518258" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0504682 0.0152876 0.001" pos="0.0492409 -0.292305 0.605076" quat="0.223612 0.207632 -0.28844 0.907573" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0520285 0.0180634 0.001" pos="0.172243 -0.298064 0.456633" quat="0.892904 -0.110721 0.431039 0.0683263" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0816876 0.0271695 0.001" pos="-0.145834 -0.568992 0.578691" quat="0.172606 -0.0344172 0.435956 -0.88259" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0712843 0.0277117 0.001" pos="-0.118078 -0.581459 0.553441" quat="0.22153 -0.110905 0.509856 -0.823815" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.065308 0.028744 0.001" pos="-0.102772 -0.479532 0.563943" quat="0.306912 -0.264256 -0.492226 0.770512" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0668491 0.0222761 0.001" pos="-0.189447 -0.617113 0.466559" quat="-0.0891052 -0.293247 -0.319779 0.896553" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0629208 0.0189464 0.001" pos="-0.0469248 -0.2645 0.611608" quat="0.120938 0.254154 0.0261499 0.959216" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0841116 0.0322915 0.001" pos="0.203601 -0.300585 0.575035" quat="0.873328 -0.332478 -0.333246 -0.125315" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.103819 0.0410933 0.001" pos="0.303871 -0.538183 0.571725" quat="0.92866 -0.00509049 0.123643 -0.349681" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0640247 0.0207316 0.001" pos="0.208789 -0.388046 0.594002" quat="0.751826 -0.108228 -0.186065 0.623237" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106247 0.0366802 0.001" pos="0.305034 -0.41497 0.402155" quat="0.848585 -0.331565 0.330788 0.246065" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0980977 0.032442 0.001" pos="0.295347 -0.423603 0.397694" quat="0.79857 -0.258465 0.403677 0.364041" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0470843 0.0209793 0.001" pos="-0.106634 -0.576029 0.600729" quat="0.331725 -0.113551 0.253274 -0.901619" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.068084 0.0272114 0.001" pos="-0.0825961 -0.707144 0.43814" quat="0.666259 0.324182 0.183014 -0.64615" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0642293 0.0263965 0.001" pos="-0.00420305 -0.501211 0.642973" quat="0.909771 0.145755 -0.269205 0.28036" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.114952 0.0390405 0.001" pos="0.270444 -0.426872 0.489866" quat="0.915467 0.184139 0.339377 0.113299" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0824476 0.035651 0.001" pos="0.265183 -0.386112 0.486899" quat="0.823823 -0.261353 0.0540098 0.500094" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0570119 0.0177818 0.001" pos="0.220191 -0.5187 0.630732" quat="0.565139 -0.548881 0.0610592 -0.612878" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0963002 0.0296812 0.001" pos="-0.189738 -0.69915 0.471717" quat="0.416833 0.195513 0.0646941 -0.885347" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.069679 0.02128 0.001" pos="0.294976 -0.495577 0.512178" quat="0.648652 -0.734435 0.179544 -0.0872923" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106575 0.0369837 0.001" pos="0.11753 -0.402697 0.643892" quat="0.716204 -0.257504 -0.272912 -0.588441" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.091899 0.0300357 0.001" pos="0.120716 -0.338386 0.531394" quat="0.543553 0.0123266 0.339637 0.767493" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0859523 0.0268131 0.001" pos="-0.116064 -0.292242 0.568826" quat="0.0606895 -0.048566 -0.237626 -0.968242" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0720176 0.0284235 0.001" pos="-0.0211502 -0.296871 0.652293" quat="0.554363 -0.447922 -0.382538 -0.587973" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0512047 0.0210407 0.001" pos="0.133607 -0.393974 0.621827" quat="0.0961399 0.485631 0.278148 0.823136" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.073188 0.028291 0.001" pos="-0.129355 -0.572369 0.591079" quat="0.485526 0.497901 -0.144529 0.703896" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0633688 0.0223619 0.001" pos="0.300789 -0.461064 0.554156" quat="0.794243 -0.424402 -0.388891 -0.194485" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.11696 0.05 0.001" pos="0.343586 -0.482165 0.50698" quat="0.886631 0.434979 -0.12937 -0.0891227" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.110213 0.0459188 0.001" pos="0.0347824 -0.219016 0.530652" quat="0.507917 0.170913 0.263122 0.802232" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0564388 0.0231183 0.001" pos="-0.11506 -0.571221 0.557648" quat="0.609699 0.284183 -0.312075 0.670907" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0693336 0.0253635 0.001" pos="0.221343 -0.381669 0.627351" quat="0.711577 -0.122497 -0.343083 0.600788" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0893219 0.0289121 0.001" pos="0.0706973 -0.215885 0.55394" quat="0.59624 0.0878669 0.182272 0.776888" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0824819 0.0254611 0.001" pos="0.134419 -0.222976 0.544929" quat="0.814184 0.0270443 0.188489 0.548493" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0819379 0.0260885 0.001" pos="0.318551 -0.470935 0.501493" quat="0.986679 -0.00310505 0.153751 -0.0530661" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.081847 0.0263642 0.001" pos="0.292366 -0.505771 0.55823" quat="0.907266 -0.271754 0.271243 -0.171595" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0480739 0.0182281 0.001" pos="0.163099 -0.330722 0.47408" quat="0.94756 0.137629 0.249966 -0.143893" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0559503 0.0194086 0.001" pos="0.158235 -0.402181 0.506351" quat="0.705273 -0.220723 0.276863 0.614181" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11187 0.041288 0.001" pos="-0.0608181 -0.757161 0.428773" quat="0.795735 0.0751158 0.294786 -0.523703" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0783286 0.0337926 0.001" pos="0.0291556 -0.303575 0.629164" quat="0.0178948 0.326575 0.0707598 0.942349" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0644639 0.0235348 0.001" pos="0.266381 -0.453827 0.540432" quat="0.945916 -0.0541569 0.308426 0.0847494" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110799 0.0411815 0.001" pos="0.167968 -0.220647 0.520822" quat="0.808812 -0.353972 -0.0237735 0.469001" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.063469 0.0219488 0.001" pos="0.29831 -0.418812 0.506082" quat="0.751179 0.465426 0.419407 0.20786" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118353 0.05 0.001" pos="0.0304853 -0.268217 0.699735" quat="0.844887 -0.05728 -0.526902 -0.0725255" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117746 0.0487734 0.001" pos="0.253277 -0.344444 0.517626" quat="0.70179 -0.115067 -0.0111045 0.702942" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.102163 0.0307771 0.001" pos="-0.103322 -0.753575 0.483586" quat="0.64051 0.167367 0.0893293 -0.744147" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.049917 0.0217478 0.001" pos="0.317116 -0.46977 0.520589" quat="0.908584 0.378188 0.170644 -0.0482695" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0534682 0.0211828 0.001" pos="-0.155719 -0.637256 0.545043" quat="0.133344 0.0345085 -0.649195 0.748047" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0691032 0.0221465 0.001" pos="0.230283 -0.401619 0.515378" quat="0.670193 0.00955587 0.0492919 0.740487" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0496264 0.0215834 0.001" pos="-0.0356761 -0.661367 0.56119" quat="0.908892 -0.300591 -0.214809 -0.193436" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0999563 -0.324565 0.3" quat="0.923542 0 0 -0.383497" material="board"/>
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
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0100437 -0.364565 0.550419" quat="0.997099 -0.0090535 -0.0755749 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216556 0.0216556 0.0287961" pos="0 0 -0.00121165" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0205327 0.0205327 0.0284143" pos="0 0 0.0015934" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0280077 -0.00178308 -0.000673864 0.0576384" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00178308 -0.000673864 0.0576384 -0.00713233 -0.00269546 0.0872691" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00713233 -0.00269546 0.0872691 -0.0160477 -0.00606478 0.1169" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0296174 0.0227392 0.524558" xyaxes="-0.998725 0.0504739 0 0.00335847 0.0664538 0.997784" fovy="69.4"/>
  </worldbody>
</mujoco>
