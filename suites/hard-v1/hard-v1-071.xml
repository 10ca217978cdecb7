<mujoco model="hard-v1-071">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336495" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336495 0.0987852 -0.632654 0.555026" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0987852 -0.632654 0.555026 0.166076 -0.813814 0.646371" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.166076 -0.813814 0.646371 0.218361 -0.869241 0.682616" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.166076 -0.813814 0.646371 0.23118 -0.869075 0.673166" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.166076 -0.813814 0.646371 0.159722 -0.875562 0.695889" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0987852 -0.632654 0.555026 0.200489 -0.632995 0.698939" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.200489 -0.632995 0.698939 0.235758 -0.603957 0.800729" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.200489 -0.632995 0.698939 0.275103 -0.606189 0.77111" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0987852 -0.632654 0.555026 0.089514 -0.71467 0.753108" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.089514 -0.71467 0.753108 0.0426454 -0.7504 0.871019" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.089514 -0.71467 0.753108 0.122755 -0.725285 0.890251" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.336495 0.0445463 -0.411785 0.502269" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0445463 -0.411785 0.502269 0.121947 -0.390209 0.612" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.121947 -0.390209 0.612 0.126395 -0.362413 0.694716" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.121947 -0.390209 0.612 0.156716 -0.321892 0.670051" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.121947 -0.390209 0.612 0.176721 -0.393968 0.69178" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0445463 -0.411785 0.502269 0.0719137 -0.376235 0.642497" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0719137 -0.376235 0.642497 0.118944 -0.332712 0.720508" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0719137 -0.376235 0.642497 0.123533 -0.311839 0.709451" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0719137 -0.376235 0.642497 0.112638 -0.386058 0.730856" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.336495 -0.064912 -0.538714 0.46502" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.064912 -0.538714 0.46502 -0.152417 -0.507377 0.52484" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.152417 -0.507377 0.52484 -0.192516 -0.461624 0.58828" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.152417 -0.507377 0.52484 -0.223642 -0.480336 0.538442" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.152417 -0.507377 0.52484 -0.226529 -0.474302 0.530472" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.064912 -0.538714 0.46502 -0.121829 -0.490843 0.541293" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.121829 -0.490843 0.541293 -0.178751 -0.471021 0.575143" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.121829 -0.490843 0.541293 -0.185475 -0.485737 0.585657" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.121829 -0.490843 0.541293 -0.158424 -0.431251 0.579554" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.126395 -0.362413 0.694716 0.0289254 -0.299167 0.69169" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0994836 0.0428445 0.001" pos="0.216742 -0.313982 0.652406" quat="0.974265 -0.122781 0.168895 0.0848997" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.10266 0.0345012 0.001" pos="0.251307 -0.933604 0.665" quat="0.871491 -0.350626 0.201708 -0.277271" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.101174 0.035755 0.001" pos="0.225256 -0.95819 0.605695" quat="0.650462 0.3038 0.0987121 -0.689101" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0447271 0.0171517 0.001" pos="0.215691 -0.897698 0.627556" quat="0.720163 0.171256 0.283712 -0.609544" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.103458 0.0343132 0.001" pos="0.165618 -0.964293 0.721482" quat="0.428403 -0.335112 0.220547 -0.809648" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.093893 0.0382876 0.001" pos="-0.19455 -0.478809 0.653935" quat="0.22705 -0.449055 -0.228541 -0.833407" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0826908 0.0296305 0.001" pos="0.161597 -0.557621 0.844279" quat="0.289745 0.190987 -0.160174 0.924076" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0957607 0.0360415 0.001" pos="0.301908 -0.703561 0.792657" quat="0.819256 -0.225759 -0.0952749 -0.518435" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0533955 0.0215837 0.001" pos="0.155567 -0.263038 0.635226" quat="0.691758 -0.114331 0.258181 0.664637" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.114899 0.037026 0.001" pos="-0.0680452 -0.687891 0.870147" quat="0.220851 0.0879239 0.195441 0.951471" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0696481 0.0245934 0.001" pos="-0.288728 -0.534453 0.537702" quat="0.329665 0.0828896 -0.21683 -0.915115" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0886505 0.0369637 0.001" pos="0.135444 -0.297792 0.677137" quat="0.637074 0.3043 -0.00258449 0.708189" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0899574 0.0285783 0.001" pos="0.172558 -0.359215 0.789252" quat="0.79406 0.320962 -0.510267 -0.0779712" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.106296 0.0420435 0.001" pos="-0.246148 -0.397593 0.535953" quat="0.303181 -0.342927 -0.344253 0.819739" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.115514 0.0397537 0.001" pos="0.101602 -0.207778 0.638833" quat="0.537413 -0.0070022 0.211906 0.816232" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.119363 0.0438871 0.001" pos="0.338836 -0.715092 0.758565" quat="0.896843 0.166166 -0.122637 -0.39118" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.118123 0.0458722 0.001" pos="0.273075 -0.476562 0.656626" quat="0.874793 -0.330688 0.231158 -0.268234" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0724587 0.0269155 0.001" pos="-0.00362351 -0.680766 0.836164" quat="0.344138 -0.00859114 -0.298342 0.890218" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.118003 0.0471177 0.001" pos="0.322518 -0.884259 0.603605" quat="0.946082 -0.0816794 0.310315 -0.0442981" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0572699 0.0201763 0.001" pos="0.263352 -0.549533 0.764716" quat="0.866077 -0.0249712 0.0741505 0.493749" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0864392 0.0263759 0.001" pos="0.104947 -0.825391 0.863295" quat="0.812119 0.287463 -0.299386 -0.410116" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0441373 0.0195732 0.001" pos="0.22706 -0.882375 0.628104" quat="0.829161 0.188368 0.339556 -0.402132" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0579738 0.0225645 0.001" pos="-0.219871 -0.445945 0.480699" quat="0.580697 0.0236204 0.639923 0.502725" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.119558 0.0365421 0.001" pos="0.341069 -0.862168 0.627859" quat="0.938416 -0.274494 0.192187 0.0842244" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0672973 0.0257418 0.001" pos="0.193319 -0.30716 0.671732" quat="0.972094 -0.120856 0.176217 0.0968237" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0657342 0.0256339 0.001" pos="0.100829 -0.654794 0.922452" quat="0.593609 0.113653 -0.195593 0.772305" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0564147 0.0171322 0.001" pos="-0.209286 -0.421414 0.535365" quat="0.154166 -0.273878 0.0145396 0.949217" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0450662 0.016489 0.001" pos="0.178329 -0.576563 0.729463" quat="0.493566 -0.145268 -0.435077 0.738916" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.100494 0.0425711 0.001" pos="-0.191388 -0.386477 0.546657" quat="0.523663 0.387032 0.350841 0.672974" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0642916 0.0193745 0.001" pos="-0.216959 -0.411887 0.516681" quat="0.616346 0.188952 0.38576 0.660003" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11167 0.0385481 0.001" pos="0.130245 -0.603496 0.899572" quat="0.706492 0.243438 0.00853077 0.664481" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.109567 0.036572 0.001" pos="0.356835 -0.583886 0.686442" quat="0.911774 -0.27976 0.225067 0.199368" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0793467 0.024426 0.001" pos="-0.126144 -0.356781 0.538337" quat="0.798598 0.0736103 0.285376 0.52477" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0999442 0.0348441 0.001" pos="-0.11358 -0.387788 0.597664" quat="0.875494 -0.132696 -0.216079 0.411354" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0899804 0.0328403 0.001" pos="0.0821479 -0.261227 0.712246" quat="0.340581 0.169866 -0.133687 0.915029" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.102499 0.0428596 0.001" pos="0.0167994 -0.732255 0.932325" quat="0.0231912 -0.253504 0.0483906 -0.965845" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0430668 0.0163194 0.001" pos="0.158179 -0.339428 0.623767" quat="0.891943 -0.0985202 -0.0222552 0.440723" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.124667 0.05 0.001" pos="0.356698 -0.712021 0.761944" quat="0.920275 0.02222 -0.0318607 -0.389338" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112815 0.044377 0.001" pos="0.321304 -0.81262 0.712235" quat="0.967665 -0.0904864 -0.165397 0.16757" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100733 0.0401205 0.001" pos="0.233246 -0.955781 0.601273" quat="0.657467 0.325045 0.12382 -0.668395" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.045875 0.0182071 0.001" pos="0.127857 -0.312894 0.72289" quat="0.096271 0.503684 -0.0173231 0.858332" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0649046 0.027892 0.001" pos="-0.274383 -0.519837 0.495861" quat="0.265632 0.262305 0.0577561 -0.925905" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0988249 0.0309945 0.001" pos="0.226747 -0.495332 0.687923" quat="0.851967 0.0244648 -0.00658616 -0.522982" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0583551 0.0203851 0.001" pos="0.0560929 -0.726567 0.914748" quat="-0.0244579 -0.253073 0.150855 -0.9553" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0569994 0.0192602 0.001" pos="-0.212463 -0.415559 0.541464" quat="0.547464 0.351257 0.287415 0.703061" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101112 0.0441651 0.001" pos="0.227375 -0.374159 0.723086" quat="0.800085 0.571658 -0.114706 -0.141116" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0815031 0.03069 0.001" pos="-0.144787 -0.445631 0.64872" quat="0.691347 0.246998 -0.471216 0.488862" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0642501 0.027842 0.001" pos="0.0943511 -0.832672 0.695033" quat="-0.0291344 -0.237449 0.218056 -0.946161" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100029 0.0368985 0.001" pos="0.194557 -0.962042 0.635834" quat="0.590697 -0.282002 0.488933 -0.576625" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0444931 0.0175529 0.001" pos="0.0853116 -0.320942 0.692753" quat="0.38754 0.0826345 0.126365 0.909404" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0925735 0.040595 0.001" pos="0.112249 -0.485335 0.690393" quat="0.750587 -0.202861 0.110492 -0.619079" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0864408 0.0374906 0.001" pos="0.0586018 -0.841498 0.836426" quat="0.715126 0.0239118 -0.0194644 -0.698315" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0817227 0.0273656 0.001" pos="-0.246712 -0.453232 0.607201" quat="0.0196387 -0.183793 0.440755 -0.87839" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0740524 0.0253433 0.001" pos="0.254061 -0.920812 0.6194" quat="0.619633 0.562585 0.0814238 -0.541225" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122879 0.0378361 0.001" pos="0.241362 -0.955928 0.630182" quat="0.82544 0.326752 0.0319198 -0.459197" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0891607 0.0303194 0.001" pos="-0.296271 -0.476598 0.607803" quat="-0.197317 -0.355362 0.467036 -0.785278" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0961443 0.0428569 0.001" pos="-0.239354 -0.365023 0.514767" quat="0.661073 -0.0727121 0.0247788 0.746379" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0599991 0.0199868 0.001" pos="0.0972149 -0.661675 0.918557" quat="0.517137 0.260071 0.0026053 0.81543" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0413253 0.0179866 0.001" pos="-0.269079 -0.502741 0.506951" quat="0.277179 0.213188 0.0331561 -0.936282" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0987945 0.0385579 0.001" pos="0.212804 -0.357009 0.762626" quat="0.857655 0.104272 -0.488921 -0.120466" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.102017 0.0330726 0.001" pos="-0.268144 -0.443264 0.439631" quat="0.432621 -0.307461 0.455606 0.714653" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0847388 0.0358327 0.001" pos="0.255624 -0.336177 0.672226" quat="0.835328 0.44472 0.235303 0.221548" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0708959 0.0263252 0.001" pos="0.201744 -0.759013 0.889194" quat="0.867898 -0.45448 0.098528 -0.174624" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102347 0.044467 0.001" pos="0.204243 -0.982842 0.683264" quat="0.611706 0.105082 -0.200552 -0.757993" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.109842 0.0433026 0.001" pos="0.158586 -0.237986 0.656809" quat="0.837356 -0.0159013 0.210617 0.504204" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0589383 0.0190814 0.001" pos="-0.200879 -0.427723 0.503093" quat="0.443386 -0.452888 -0.298416 0.713617" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0886446 0.032094 0.001" pos="0.21603 -0.333567 0.689698" quat="0.992155 0.0250188 0.122205 0.0082794" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0729369 0.031086 0.001" pos="0.0926021 -0.289066 0.666473" quat="0.548193 0.122045 0.214617 0.799081" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.124521 0.0467705 0.001" pos="0.259413 -0.711665 0.882095" quat="0.893248 -0.447157 -0.0244637 0.0394999" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0872242 0.0346271 0.001" pos="-0.255236 -0.450235 0.606329" quat="0.106291 -0.123192 -0.0937283 -0.982212" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.045624 0.0201122 0.001" pos="0.140026 -0.333302 0.740441" quat="0.766356 0.379617 0.129767 0.501747" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0620618 0.0233738 0.001" pos="0.0591168 -0.36876 0.782903" quat="0.223846 0.326178 -0.262651 0.880066" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.110256 0.0470229 0.001" pos="0.129476 -0.270251 0.775515" quat="0.704989 0.264967 -0.0056219 0.657838" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0891832 0.0336479 0.001" pos="0.192853 -0.301655 0.640393" quat="0.905046 0.113728 0.0697046 0.403854" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.12404 0.0468548 0.001" pos="0.141461 -0.511093 0.824695" quat="0.426889 0.065748 -0.241532 0.868968" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0864301 0.0353794 0.001" pos="-0.234299 -0.386788 0.485284" quat="0.537971 -0.38016 -0.115257 0.743493" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0783011 0.0324984 0.001" pos="0.163136 -0.476167 0.733777" quat="0.5954 -0.269621 -0.0356556 -0.755998" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.104344 0.0467916 0.001" pos="0.120902 -0.402625 0.817211" quat="0.529767 -0.477024 -0.147401 -0.685615" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0900362 0.0394178 0.001" pos="0.135557 -0.349281 0.76001" quat="0.184095 -0.635861 -0.129024 -0.738338" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.119307 0.05 0.001" pos="-0.265417 -0.410404 0.418923" quat="0.534216 -0.26427 0.447554 0.666686" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.123437 0.05 0.001" pos="0.346984 -0.525344 0.775957" quat="0.894062 -0.319957 -0.0120333 0.313266" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113444 0.0420869 0.001" pos="0.0871237 -0.212097 0.706119" quat="0.629117 0.034155 0.076087 0.772823" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0592431 0.0242388 0.001" pos="0.177084 -0.57021 0.82621" quat="0.161553 0.309612 0.320016 0.880699" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0533611 0.0166783 0.001" pos="-0.252327 -0.47301 0.469854" quat="0.257859 -0.444498 0.378037 0.770077" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0481022 0.0207723 0.001" pos="0.152966 -0.436066 0.732342" quat="0.555384 -0.0576305 -0.510875 -0.653632" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0631938 0.0204242 0.001" pos="0.220553 -0.577096 0.806629" quat="0.486912 0.300475 -0.36243 0.735715" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.057715 0.0230581 0.001" pos="0.145807 -0.315651 0.632386" quat="0.778259 0.501368 0.3745 0.0518957" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0534735 0.0233132 0.001" pos="0.111846 -0.853036 0.728909" quat="-0.0406688 0.368497 0.204445 0.905957" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0597238 0.0234921 0.001" pos="-0.261363 -0.468296 0.475072" quat="0.240049 -0.435859 0.269274 0.824557" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.111017 0.0378419 0.001" pos="0.0235636 -0.357324 0.812553" quat="0.0371501 0.393952 0.198721 0.896622" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0701179 0.0260483 0.001" pos="0.144212 -0.298202 0.583439" quat="0.588564 -0.467042 -0.0491891 0.658062" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0652305 0.0213073 0.001" pos="0.0888025 -0.31561 0.749085" quat="0.644135 -0.0103003 -0.400867 0.651375" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.113879 0.0376042 0.001" pos="0.279474 -0.481116 0.764558" quat="0.739506 0.0621113 0.0463697 0.668673" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0489916 0.0185718 0.001" pos="0.140731 -0.400653 0.744268" quat="-0.164788 -0.437764 0.413405 -0.781219" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114236 0.0344078 0.001" pos="0.143225 -0.765381 0.950009" quat="0.925914 0.172365 -0.33611 -0.00176327" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0480626 0.0205006 0.001" pos="0.211237 -0.357998 0.654748" quat="0.936192 -0.16404 0.0583274 0.305342" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.112409 0.0360804 0.001" pos="0.223057 -0.802784 0.88788" quat="0.915771 -0.239978 0.0801994 -0.311997" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0967186 0.0365431 0.001" pos="-0.262317 -0.519891 0.516914" quat="0.13158 0.305625 -0.0838582 -0.939281" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0415157 0.015 0.001" pos="0.0528302 -0.805514 0.87305" quat="0.752345 -0.136452 0.0739642 -0.640224" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0513244 0.0213722 0.001" pos="0.217068 -0.933867 0.671825" quat="0.5829 0.232037 -0.27298 -0.729293" material="leaf"/>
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
    <body name="avocado" pos="0.0423744 -0.335807 0.604024" quat="0.988188 -0.15321 0.00332453 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195176 0.0195176 0.0275402" pos="0 0 -0.0058675" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151153 0.0151153 0.0256915" pos="0 0 0.00771616" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0314077 -0.00156245 0.000932113 0.0524567" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00156245 0.000932113 0.0524567 -0.0062498 0.00372845 0.0735057" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0062498 0.00372845 0.0735057 -0.014062 0.00838902 0.0945547" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0471104 -0.0309648 0.562329" xyaxes="-0.999879 0.0155339 0 0.00210483 0.135483 0.990777" fovy="69.4"/>
  </worldbody>
</mujoco>
