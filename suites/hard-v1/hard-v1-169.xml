<mujoco model="hard-v1-169">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.295287" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.295287 -0.0313999 -0.457554 0.452378" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0313999 -0.457554 0.452378 -0.0351014 -0.365732 0.519618" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0351014 -0.365732 0.519618 -0.0234957 -0.330497 0.585014" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0351014 -0.365732 0.519618 -0.067081 -0.294719 0.558923" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0351014 -0.365732 0.519618 -0.0426251 -0.32605 0.593228" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0313999 -0.457554 0.452378 -0.030525 -0.435055 0.565272" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.030525 -0.435055 0.565272 -0.00403625 -0.397882 0.63332" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.030525 -0.435055 0.565272 -0.0660749 -0.400308 0.635724" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.295287 -0.0211501 -0.591849 0.44905" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0211501 -0.591849 0.44905 -0.128003 -0.64801 0.523385" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.128003 -0.64801 0.523385 -0.210038 -0.643613 0.60095" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.128003 -0.64801 0.523385 -0.214611 -0.638055 0.568856" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.128003 -0.64801 0.523385 -0.238053 -0.669205 0.539703" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0211501 -0.591849 0.44905 -0.116861 -0.560967 0.533571" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.116861 -0.560967 0.533571 -0.151636 -0.522139 0.609812" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.116861 -0.560967 0.533571 -0.190618 -0.524577 0.562659" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.116861 -0.560967 0.533571 -0.156462 -0.521358 0.600325" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0211501 -0.591849 0.44905 -0.0772885 -0.538711 0.570582" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0772885 -0.538711 0.570582 -0.0851333 -0.490995 0.655381" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0772885 -0.538711 0.570582 -0.142639 -0.497567 0.622309" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.295287 0.114995 -0.580523 0.552191" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.114995 -0.580523 0.552191 0.160874 -0.521566 0.727038" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.160874 -0.521566 0.727038 0.161336 -0.516165 0.870498" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.160874 -0.521566 0.727038 0.151363 -0.480232 0.855857" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.160874 -0.521566 0.727038 0.182349 -0.545835 0.847012" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.114995 -0.580523 0.552191 0.15362 -0.64814 0.753491" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.15362 -0.64814 0.753491 0.172193 -0.738008 0.855723" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.15362 -0.64814 0.753491 0.182068 -0.621797 0.910924" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.114995 -0.580523 0.552191 0.290165 -0.597952 0.698467" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.290165 -0.597952 0.698467 0.368701 -0.611269 0.854692" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.290165 -0.597952 0.698467 0.3705 -0.653605 0.800141" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.290165 -0.597952 0.698467 0.335712 -0.630336 0.834923" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.158622 -0.511778 0.757541 -0.0065038 -0.357145 0.695733" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0669247 0.0252784 0.001" pos="0.0157322 -0.275166 0.576655" quat="0.871415 0.295648 0.135245 0.367337" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0674714 0.0252631 0.001" pos="-0.0571159 -0.259635 0.566395" quat="0.511345 0.208147 0.419082 0.720813" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0854279 0.029528 0.001" pos="0.464975 -0.624314 0.782755" quat="0.966769 -0.188999 0.0578359 0.16215" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.123427 0.0424235 0.001" pos="0.357537 -0.505868 0.880825" quat="0.617512 0.466086 0.107147 0.624469" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.119238 0.0485333 0.001" pos="-0.0212315 -0.18381 0.498784" quat="0.740599 0.349701 0.462689 0.339327" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.041626 0.0174617 0.001" pos="0.406525 -0.623096 0.771032" quat="0.96175 0.203054 0.104324 0.151402" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0947259 0.0405004 0.001" pos="0.0826781 -0.683557 0.875919" quat="0.0961996 0.358547 -0.169808 0.912883" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0924737 0.0340764 0.001" pos="-0.156601 -0.6056 0.667806" quat="0.655353 -0.0852698 -0.469848 -0.585221" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.12212 0.0460494 0.001" pos="-0.260876 -0.572671 0.464833" quat="0.358563 -0.240643 0.0622711 0.899803" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.120573 0.05 0.001" pos="0.276382 -0.648742 0.946632" quat="0.220233 -0.333193 -0.179464 -0.89904" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0845259 0.0259605 0.001" pos="-0.111587 -0.29529 0.61511" quat="0.191037 0.14474 -0.0571621 0.969168" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0646573 0.0225464 0.001" pos="-0.10176 -0.436568 0.619274" quat="0.758093 0.174093 0.0111698 0.62838" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0525744 0.0191799 0.001" pos="0.138864 -0.661544 0.94439" quat="0.397964 -0.148134 -0.304895 -0.852479" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0861262 0.0317612 0.001" pos="-0.191346 -0.565814 0.669276" quat="0.334668 -0.317016 0.0356477 -0.886695" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0743162 0.0323632 0.001" pos="0.270637 -0.610984 0.914927" quat="0.951211 -0.301685 -0.0397457 0.0510357" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0614429 0.0231144 0.001" pos="-0.0905376 -0.422505 0.626264" quat="0.648849 -0.19582 -0.0166497 0.7351" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0624151 0.0201008 0.001" pos="0.200898 -0.470408 0.831362" quat="0.779532 0.25464 -0.0622756 0.568868" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0985031 0.0339008 0.001" pos="0.440585 -0.523561 0.85948" quat="0.541077 -0.723807 -0.356411 0.237298" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.111757 0.0421501 0.001" pos="0.447571 -0.735674 0.7419" quat="0.896495 0.0175606 0.249091 -0.36598" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0700349 0.0230278 0.001" pos="-0.262817 -0.721371 0.481546" quat="0.397603 0.383338 0.038778 -0.832743" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0413494 0.0184815 0.001" pos="0.340593 -0.683047 0.837743" quat="0.372667 -0.30943 -0.185412 -0.854982" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0845093 0.0305115 0.001" pos="0.434879 -0.627824 0.77581" quat="0.9779 -0.13746 0.128016 -0.0918052" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0975968 0.032824 0.001" pos="0.425226 -0.651136 0.745752" quat="0.942888 0.230129 0.0527746 -0.234986" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0829538 0.0372436 0.001" pos="-0.0613782 -0.308708 0.609672" quat="0.667235 -0.228609 -0.118879 0.698859" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10458 0.0356672 0.001" pos="-0.249012 -0.584952 0.581692" quat="0.186865 0.0794709 -0.569386 -0.796596" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0636849 0.0242825 0.001" pos="-0.189319 -0.447704 0.579396" quat="0.693441 -0.165512 -0.304184 0.631837" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0748459 0.0268416 0.001" pos="-0.231021 -0.58926 0.530521" quat="0.199476 -0.336054 -0.465493 0.794099" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106728 0.045806 0.001" pos="-0.262994 -0.697104 0.483068" quat="0.237424 0.295658 -0.0161781 -0.925178" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.103248 0.0325864 0.001" pos="-0.228932 -0.545227 0.639462" quat="0.658354 0.0115155 -0.447589 0.605063" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0791845 0.0239798 0.001" pos="-0.19588 -0.43133 0.550494" quat="0.686004 0.0382486 0.133958 0.714136" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.108707 0.0335921 0.001" pos="-0.0857161 -0.412163 0.725124" quat="0.0202549 -0.411649 0.0956362 -0.906084" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0493935 0.0150047 0.001" pos="-0.136161 -0.495688 0.686349" quat="0.729296 0.135739 -0.655393 0.141995" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0595922 0.0223928 0.001" pos="0.208023 -0.433384 0.860034" quat="0.641007 -0.68329 -0.291762 0.192617" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0859998 0.0368024 0.001" pos="-0.153999 -0.52893 0.716117" quat="0.0589107 -0.655583 0.160658 -0.735479" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104734 0.0427559 0.001" pos="0.10064 -0.689473 0.962707" quat="0.221417 -0.341438 0.241022 -0.881081" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0729949 0.0325377 0.001" pos="-0.0310834 -0.532284 0.707454" quat="0.875684 0.191221 -0.416926 -0.15095" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0776178 0.0280584 0.001" pos="-0.19613 -0.562474 0.603255" quat="0.257962 -0.0987761 0.330348 -0.902535" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.108296 0.0355744 0.001" pos="-0.28274 -0.747029 0.457089" quat="0.433577 0.342712 0.115773 -0.825322" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0816088 0.0353845 0.001" pos="0.215771 -0.438935 0.890637" quat="0.87592 0.120394 -0.0552301 0.463917" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0672809 0.0293922 0.001" pos="-0.180984 -0.507383 0.552801" quat="0.0683681 -0.293949 0.047618 0.952183" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0691256 0.0209258 0.001" pos="-0.0722566 -0.262328 0.581328" quat="0.402066 0.222161 0.46211 0.758579" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0812841 0.0356329 0.001" pos="0.261346 -0.559484 0.775744" quat="0.871615 -0.466977 0.0638124 -0.134718" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117342 0.0415559 0.001" pos="-0.207114 -0.417292 0.557044" quat="0.50555 -0.133104 0.097211 0.846907" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0817137 0.034906 0.001" pos="0.186847 -0.605649 0.891996" quat="0.784124 -0.13088 -0.0779337 -0.601619" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0864919 0.0380619 0.001" pos="0.142021 -0.418714 0.891257" quat="0.635441 0.0325532 -0.121916 0.761769" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.107831 0.0464154 0.001" pos="0.0977569 -0.338401 0.598861" quat="0.605619 -0.739993 -0.103045 0.273894" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0576114 0.021261 0.001" pos="-0.148111 -0.450524 0.598352" quat="0.654312 -0.310073 -0.193176 0.662128" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0945325 0.0330609 0.001" pos="0.0842413 -0.538972 0.893173" quat="0.14144 0.186764 -0.486303 0.841798" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0826614 0.0269734 0.001" pos="-0.0813279 -0.491452 0.64405" quat="0.785089 0.464789 -0.179554 0.367921" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121129 0.040513 0.001" pos="-0.282595 -0.695361 0.420689" quat="0.422252 0.291062 0.562369 -0.648635" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.116746 0.05 0.001" pos="0.310974 -0.758947 0.849222" quat="0.564155 -0.296386 0.280836 -0.717646" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0505804 0.0180323 0.001" pos="-0.140883 -0.507718 0.59218" quat="0.692769 0.0641072 -0.502328 0.513447" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0514906 0.0167818 0.001" pos="0.100027 -0.520105 0.852428" quat="0.258608 -0.177112 -0.0748364 -0.946654" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0790393 0.0268815 0.001" pos="-0.10765 -0.379195 0.624966" quat="0.328732 -0.190599 -0.299927 -0.875015" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0750428 0.0332469 0.001" pos="-0.0880799 -0.268031 0.590896" quat="0.367309 0.0803375 0.11225 0.919799" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.117872 0.0423196 0.001" pos="0.421452 -0.493138 0.861753" quat="0.755698 0.3912 0.156905 0.501262" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0645773 0.0202539 0.001" pos="-0.246069 -0.544318 0.512384" quat="-0.0869854 0.328956 -0.528932 -0.777465" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.100569 0.0328794 0.001" pos="-0.0831252 -0.386567 0.612578" quat="0.655179 0.272659 0.430752 0.55754" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0753601 0.0336393 0.001" pos="0.164681 -0.633713 0.852576" quat="0.633867 -0.0523818 -0.00505456 -0.77165" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0800799 0.0255473 0.001" pos="0.427666 -0.606163 0.83552" quat="0.932446 0.337794 0.0406848 0.12159" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107831 0.0366177 0.001" pos="-0.0879629 -0.406974 0.722545" quat="0.0372652 -0.396201 0.00712867 -0.917379" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0776234 0.0337365 0.001" pos="0.115517 -0.441247 0.800879" quat="0.413496 0.288491 0.3085 0.806612" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.103682 0.0386635 0.001" pos="0.255008 -0.709829 0.935189" quat="0.839799 -0.32873 0.00757979 -0.431991" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0687635 0.0260287 0.001" pos="-0.056899 -0.275061 0.479169" quat="0.644982 -0.184551 0.338309 0.659913" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0723716 0.023582 0.001" pos="0.302163 -0.704152 0.798363" quat="0.62978 -0.0246941 -0.0619014 -0.773909" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0981305 0.0394908 0.001" pos="0.0506381 -0.484591 0.663968" quat="0.837741 -0.295335 -0.154525 -0.432538" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0880541 0.0288282 0.001" pos="0.22424 -0.59286 0.898446" quat="0.894153 0.0754216 -0.185434 -0.40052" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11787 0.039898 0.001" pos="0.1836 -0.642489 0.887233" quat="0.757752 0.0992044 -0.262494 -0.589124" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0560922 0.0198138 0.001" pos="-0.282513 -0.62939 0.577992" quat="0.308836 0.29963 0.00277971 0.902682" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104003 0.0360359 0.001" pos="0.236405 -0.602713 0.902681" quat="0.885918 -0.174814 -0.0689498 -0.42407" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0791583 0.0340268 0.001" pos="0.0928703 -0.665375 0.884441" quat="0.234385 -0.201016 -0.239871 -0.92039" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0587963 0.0257965 0.001" pos="0.112778 -0.7261 0.88883" quat="-0.0389107 -0.336192 0.114279 -0.934024" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0949443 0.040518 0.001" pos="0.153572 -0.374386 0.836122" quat="0.708195 0.0672332 0.116312 0.693117" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100474 0.0307819 0.001" pos="-0.185792 -0.461857 0.527203" quat="0.200606 -0.383286 -0.144622 0.889906" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.072373 0.0221532 0.001" pos="0.165617 -0.770412 0.765017" quat="0.666263 0.270106 0.0477568 -0.693438" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0586362 0.0251365 0.001" pos="0.261947 -0.642416 0.828887" quat="0.0854165 -0.301253 0.245644 -0.917393" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0600316 0.0232338 0.001" pos="0.0886453 -0.517578 0.889041" quat="0.0487378 -0.114998 -0.316639 -0.940287" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.123219 0.05 0.001" pos="-0.160831 -0.403228 0.532672" quat="0.450531 -0.365206 -0.106817 0.807611" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.105467 0.0366703 0.001" pos="-0.0936995 -0.227715 0.553047" quat="0.531913 -0.000505909 0.219239 0.817926" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0656189 0.0283077 0.001" pos="0.333668 -0.529706 0.803684" quat="0.730362 0.0382577 -0.219851 0.645579" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0741023 0.0282991 0.001" pos="-0.145381 -0.583495 0.669701" quat="0.544739 -0.465246 -0.117737 -0.687709" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.104059 0.0340576 0.001" pos="0.134887 -0.519144 0.876561" quat="0.582852 0.0454571 -0.0684444 0.808413" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0615237 0.0253207 0.001" pos="0.263382 -0.630565 0.84892" quat="0.0740456 -0.294267 -0.0776178 -0.949684" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.105688 0.0359033 0.001" pos="0.0897 -0.607408 0.903793" quat="0.437667 -0.108007 -0.096166 -0.887431" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0615747 0.0205322 0.001" pos="-0.162195 -0.566415 0.661975" quat="0.544224 -0.4079 -0.214181 -0.701116" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0918556 0.0355965 0.001" pos="0.254518 -0.695406 0.897546" quat="0.894931 -0.264971 -0.0224767 -0.358306" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0599441 0.0246281 0.001" pos="0.43614 -0.660499 0.767019" quat="0.97496 -0.0649411 0.207808 -0.0452999" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.100714 0.0356115 0.001" pos="0.212736 -0.616998 0.841012" quat="0.731195 -0.433946 0.115882 -0.513435" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0522925 0.0221713 0.001" pos="-0.238647 -0.566968 0.556753" quat="0.291275 -0.0952938 0.370841 -0.876673" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0420551 0.015 0.001" pos="0.383233 -0.627403 0.728228" quat="0.9225 -0.337891 0.17998 0.0492925" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.121478 0.0466718 0.001" pos="0.456361 -0.676678 0.801238" quat="0.92754 0.316195 0.00605242 -0.199133" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0541984 0.0170469 0.001" pos="0.41473 -0.605265 0.798597" quat="0.944577 -0.021046 -0.093112 0.314106" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0623922 0.0197386 0.001" pos="-0.0231913 -0.446631 0.654426" quat="0.931496 0.172926 0.0355547 0.318038" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.114983 0.0465111 0.001" pos="0.102364 -0.702336 0.973755" quat="0.419772 -0.135083 -0.31979 -0.838617" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113829 0.0447448 0.001" pos="0.0674166 -0.734772 0.922676" quat="0.0201229 -0.316602 0.0115066 -0.948275" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0432964 0.0184135 0.001" pos="-0.25158 -0.621302 0.526309" quat="0.350977 -0.227715 -0.313933 0.852295" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.111832 0.0469505 0.001" pos="0.44919 -0.581434 0.735908" quat="0.936488 -0.293656 0.00346728 0.19169" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0553759 0.0237264 0.001" pos="-0.0719273 -0.448567 0.593349" quat="0.702557 -0.266101 -0.0738921 0.655854" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11971 0.0460472 0.001" pos="-0.325018 -0.572332 0.50507" quat="0.420212 -0.0252195 0.25364 0.870892" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120692 0.0388929 0.001" pos="0.17033 -0.597483 0.910687" quat="0.713475 -0.233745 -0.19417 -0.63136" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.112083 0.042569 0.001" pos="0.352278 -0.77048 0.770481" quat="0.682964 -0.126667 0.198692 -0.691402" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0868558 0.0375008 0.001" pos="-0.0924866 -0.529842 0.672029" quat="0.880331 -0.0158369 -0.473951 -0.0117342" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0534205 0.0160694 0.001" pos="-0.202456 -0.683903 0.52026" quat="0.309048 0.152958 0.11125 -0.93205" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0967994 0.0311918 0.001" pos="-0.168592 -0.378188 0.601272" quat="0.158382 -0.0730857 0.423996 0.888707" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.121503 0.0417261 0.001" pos="-0.0420715 -0.596804 0.714487" quat="0.69158 -0.405976 -0.214443 -0.557598" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0621351 0.020587 0.001" pos="0.215011 -0.553013 0.908118" quat="0.8391 -0.117729 -0.0810573 0.524863" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0647316 0.0288607 0.001" pos="-0.222339 -0.573408 0.611394" quat="0.633272 0.162145 -0.259271 0.710953" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0691892 0.0289875 0.001" pos="-0.159994 -0.454251 0.650317" quat="0.232475 0.0111139 0.118123 0.965339" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0881047 0.0334092 0.001" pos="-0.252342 -0.611537 0.597798" quat="0.398495 0.182397 -0.436012 0.786019" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0956602 0.0290875 0.001" pos="0.159633 -0.837988 0.809984" quat="0.510754 0.427058 -0.197105 -0.719654" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0577089 0.0258196 0.001" pos="-0.0594712 -0.277182 0.556158" quat="0.526184 -0.0398562 0.0359891 0.848673" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0662223 0.0234424 0.001" pos="0.410494 -0.59054 0.818023" quat="0.885356 0.157314 -0.139888 0.414521" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0747167 0.0312039 0.001" pos="-0.194228 -0.699796 0.593768" quat="0.226385 -0.483045 0.145735 -0.833174" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0861659 0.0283963 0.001" pos="-0.150978 -0.314051 0.601466" quat="0.168224 -0.185412 -0.505416 -0.825759" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0899979 0.0340616 0.001" pos="0.248005 -0.512975 0.857943" quat="0.736902 0.634545 -0.223394 0.0665004" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.123905 0.0374941 0.001" pos="0.133316 -0.49913 0.875859" quat="0.597991 0.0520017 -0.0506656 0.798208" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0561425 0.0197944 0.001" pos="-0.124992 -0.369453 0.611374" quat="0.276445 -0.0759089 0.347053 0.892956" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0580423 0.0198984 0.001" pos="-0.183977 -0.535798 0.621228" quat="0.0870417 0.586865 -0.0869214 0.800286" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0408458 0.0152127 0.001" pos="0.367768 -0.592533 0.788151" quat="0.865461 -0.0726112 -0.315676 0.382169" material="leaf"/>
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
    <body name="avocado" pos="-0.00484455 -0.352706 0.603565" quat="0.999784 -0.0186671 -0.00917589 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186307 0.0186307 0.0248865" pos="0 0 -0.00172104" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170831 0.0170831 0.0243442" pos="0 0 0.00226329" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0246075 3.39982e-06 -0.000875268 0.047056" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="3.39982e-06 -0.000875268 0.047056 1.35993e-05 -0.00350107 0.0695045" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="1.35993e-05 -0.00350107 0.0695045 3.05983e-05 -0.00787741 0.091953" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0307868 -0.091387 0.578802" xyaxes="-0.990832 0.135102 0 0.0126297 0.0926254 0.995621" fovy="69.4"/>
  </worldbody>
</mujoco>
