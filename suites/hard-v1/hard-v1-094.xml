<mujoco model="hard-v1-094">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.280533" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.280533 0.0969008 -0.5177 0.438004" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0969008 -0.5177 0.438004 0.198909 -0.492831 0.498395" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.198909 -0.492831 0.498395 0.237016 -0.476059 0.558686" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.198909 -0.492831 0.498395 0.244645 -0.445998 0.537149" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0969008 -0.5177 0.438004 0.167095 -0.471465 0.512511" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.167095 -0.471465 0.512511 0.198289 -0.426834 0.558621" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.167095 -0.471465 0.512511 0.234993 -0.458513 0.530038" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.167095 -0.471465 0.512511 0.247879 -0.455043 0.541391" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.280533 -0.0539109 -0.435987 0.439766" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0539109 -0.435987 0.439766 -0.0982044 -0.412732 0.557169" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0982044 -0.412732 0.557169 -0.158162 -0.370313 0.622775" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0982044 -0.412732 0.557169 -0.106165 -0.394006 0.655988" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0982044 -0.412732 0.557169 -0.0884952 -0.404917 0.638198" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0539109 -0.435987 0.439766 -0.119104 -0.353119 0.493453" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.119104 -0.353119 0.493453 -0.181326 -0.299738 0.497161" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.119104 -0.353119 0.493453 -0.137429 -0.272056 0.520351" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.119104 -0.353119 0.493453 -0.180393 -0.294733 0.488139" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0539109 -0.435987 0.439766 -0.129268 -0.410826 0.541553" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.129268 -0.410826 0.541553 -0.201467 -0.370652 0.581335" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.129268 -0.410826 0.541553 -0.161724 -0.414184 0.615225" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.129268 -0.410826 0.541553 -0.142827 -0.409571 0.620519" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.280533 -0.0443873 -0.559401 0.510668" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0443873 -0.559401 0.510668 -0.0577737 -0.630685 0.669526" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0577737 -0.630685 0.669526 -0.0932157 -0.628885 0.775762" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0577737 -0.630685 0.669526 -0.116877 -0.688941 0.759275" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0577737 -0.630685 0.669526 -0.0150856 -0.65921 0.785823" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0443873 -0.559401 0.510668 -0.106971 -0.522121 0.651411" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.106971 -0.522121 0.651411 -0.158521 -0.547021 0.746101" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.106971 -0.522121 0.651411 -0.120706 -0.535569 0.770391" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.0884952 -0.404917 0.638198 0.000658038 -0.352208 0.632065" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0629788 0.0282556 0.001" pos="-0.22438 -0.507303 0.740862" quat="0.226546 -0.124759 -0.418788 0.870476" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100654 0.0418033 0.001" pos="0.223514 -0.558153 0.639024" quat="0.640922 -0.17563 -0.362909 -0.653201" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0486726 0.021663 0.001" pos="-0.114211 -0.684913 0.756083" quat="0.512374 0.0299445 -0.167088 -0.841819" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0911661 0.0336995 0.001" pos="-0.146513 -0.48621 0.676091" quat="0.41788 -0.356617 0.218775 -0.806435" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0646213 0.0228763 0.001" pos="-0.165129 -0.442784 0.666109" quat="0.301318 -0.17778 0.0397662 -0.935959" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0578262 0.0179339 0.001" pos="-0.218195 -0.406626 0.614902" quat="0.232325 0.00475451 0.0533865 -0.97116" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0445206 0.0168087 0.001" pos="-0.215294 -0.389106 0.608588" quat="0.218772 0.0461257 0.4384 0.870527" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0934248 0.0346045 0.001" pos="0.224744 -0.416097 0.618945" quat="0.678975 0.382985 -0.344572 0.523054" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0497163 0.0174568 0.001" pos="-0.139664 -0.651795 0.729381" quat="0.17497 0.0238918 0.0300422 -0.983825" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0565093 0.0227447 0.001" pos="0.256596 -0.446623 0.467581" quat="0.875634 -0.0781351 0.448421 0.161489" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119842 0.0428068 0.001" pos="-0.0582745 -0.748657 0.824537" quat="0.789715 -0.0440475 -0.212095 -0.573957" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0528885 0.0169575 0.001" pos="0.197628 -0.365131 0.530318" quat="0.677423 -0.190335 0.1105 0.701898" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0890158 0.0271218 0.001" pos="-0.240391 -0.44377 0.554984" quat="0.0988178 0.14513 -0.447927 -0.876661" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0868851 0.035552 0.001" pos="-0.155738 -0.271447 0.603353" quat="0.707366 0.0207828 0.137932 0.692948" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.057523 0.0223937 0.001" pos="-0.175564 -0.570388 0.655057" quat="0.322105 0.115196 0.100682 -0.93426" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0642281 0.028474 0.001" pos="-0.114561 -0.315296 0.659349" quat="0.665046 0.0687354 0.0448217 0.74228" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114112 0.0383493 0.001" pos="-0.231037 -0.25961 0.597308" quat="0.0714474 0.347049 0.0997249 0.929789" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0670998 0.0210624 0.001" pos="-0.0591201 -0.66195 0.800201" quat="0.839907 -0.127622 -0.526224 -0.036828" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.087181 0.0290072 0.001" pos="-0.0511917 -0.2476 0.530907" quat="0.89591 0.278503 -0.0186511 0.345592" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0482096 0.0166707 0.001" pos="-0.214478 -0.329832 0.502232" quat="0.079718 -0.0867819 -0.0860415 -0.989298" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0417055 0.015 0.001" pos="-0.160193 -0.416168 0.646559" quat="0.373983 -0.449421 0.00379434 -0.81126" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0640402 0.0239666 0.001" pos="-0.0573951 -0.69299 0.796539" quat="0.74957 -0.368402 -0.0213258 -0.549518" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.113604 0.0419193 0.001" pos="0.315427 -0.405292 0.513002" quat="0.97965 -0.0442594 0.166995 0.102172" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.112715 0.0388309 0.001" pos="0.315991 -0.501352 0.44107" quat="0.903161 -0.037502 0.392684 -0.16939" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119942 0.05 0.001" pos="-0.144782 -0.291325 0.664806" quat="0.742838 0.057337 -0.222226 0.628903" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.101221 0.0323019 0.001" pos="-0.235763 -0.529983 0.78582" quat="0.000393489 0.0707691 0.33434 0.939792" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.088267 0.0378795 0.001" pos="0.241633 -0.455668 0.432378" quat="0.849661 -0.244823 0.424575 0.194612" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122264 0.05 0.001" pos="0.166465 -0.506764 0.672357" quat="0.348006 -0.349143 -0.43227 -0.755072" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0751885 0.0233806 0.001" pos="0.304119 -0.410726 0.479246" quat="0.886686 -0.208585 0.293892 0.289668" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0595574 0.0194621 0.001" pos="-0.0469523 -0.523076 0.754028" quat="0.92821 0.313882 -0.166616 0.110198" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0652928 0.0222995 0.001" pos="-0.174878 -0.59329 0.770967" quat="0.39688 0.0338932 -0.173198 -0.900744" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0883472 0.0324403 0.001" pos="-0.243671 -0.430205 0.643598" quat="0.258887 -0.403814 0.0617935 -0.875268" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0402603 0.015 0.001" pos="0.271449 -0.490535 0.532832" quat="0.96766 0.0557422 -0.143596 -0.199768" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.117963 0.0418767 0.001" pos="0.164741 -0.51578 0.657397" quat="0.454047 -0.220994 -0.617179 -0.6034" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0751237 0.0305006 0.001" pos="-0.251588 -0.417239 0.639984" quat="0.377128 -0.282323 -0.22413 -0.853132" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.114652 0.0493614 0.001" pos="0.239535 -0.333674 0.477229" quat="0.616288 -0.342816 -0.042158 0.707735" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0479879 0.016871 0.001" pos="-0.170977 -0.537104 0.68061" quat="0.0761504 -0.0826498 0.330069 -0.937243" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110982 0.0365101 0.001" pos="-0.139362 -0.520325 0.739576" quat="0.47588 -0.1694 -0.365193 0.781969" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0561698 0.0218824 0.001" pos="-0.103052 -0.602471 0.769102" quat="0.782487 -0.0370699 -0.0739611 -0.617146" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0755654 0.0333041 0.001" pos="-0.250854 -0.326743 0.451556" quat="0.152061 0.247601 0.0926197 -0.952362" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0987363 0.0320283 0.001" pos="-0.202551 -0.447693 0.74945" quat="0.37099 0.319894 0.327785 0.807831" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.124366 0.0468874 0.001" pos="-0.0675786 -0.819079 0.766801" quat="0.785016 0.246204 -0.201142 -0.531672" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120214 0.0482761 0.001" pos="-0.284 -0.498725 0.731771" quat="0.188561 -0.0210651 0.173066 0.966462" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.116578 0.040395 0.001" pos="-0.0432994 -0.775138 0.729504" quat="0.692223 0.0337587 -0.0702927 -0.717458" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0529689 0.0175771 0.001" pos="-0.148997 -0.231585 0.466983" quat="0.519324 -0.381064 0.217965 0.733201" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0550672 0.024605 0.001" pos="-0.223262 -0.558687 0.724237" quat="0.119022 0.113421 0.226708 -0.959986" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0437034 0.0168201 0.001" pos="-0.207703 -0.295954 0.446298" quat="0.163625 -0.475993 0.182955 0.844503" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0651611 0.0289129 0.001" pos="-0.169902 -0.286681 0.416582" quat="0.593997 -0.267716 0.525289 0.547327" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.110511 0.0382298 0.001" pos="-0.0715753 -0.428191 0.800227" quat="0.824478 -0.081055 -0.289922 0.479178" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0706173 0.0305293 0.001" pos="0.275361 -0.416997 0.475482" quat="0.849558 -0.206267 0.320935 0.364287" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.105293 0.034744 0.001" pos="-0.207183 -0.650265 0.695571" quat="0.0157904 -0.103703 -0.327076 0.939158" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0672562 0.0257093 0.001" pos="-0.0769896 -0.327373 0.620383" quat="0.643452 0.419933 0.279104 0.575957" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0473634 0.0187993 0.001" pos="-0.175343 -0.364941 0.552395" quat="0.401361 0.0658695 0.128852 0.904416" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.122552 0.0450332 0.001" pos="-0.228937 -0.743211 0.700811" quat="0.264127 0.151335 0.283579 -0.90935" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0682175 0.0245272 0.001" pos="0.236146 -0.368212 0.508823" quat="0.66594 -0.0739094 0.175523 0.721286" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0609033 0.0261197 0.001" pos="-0.226706 -0.536551 0.719967" quat="0.0789328 -0.0853015 0.283598 0.951875" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0961868 0.0365651 0.001" pos="-0.0763601 -0.766295 0.689747" quat="0.733839 -0.000787433 0.129462 -0.666873" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0646842 0.0253171 0.001" pos="-0.223516 -0.379752 0.58359" quat="0.173 -0.139926 -0.396457 0.890681" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.111304 0.047396 0.001" pos="-0.263922 -0.326757 0.485503" quat="0.210885 -0.406036 -0.0258354 0.888817" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0629973 0.0218364 0.001" pos="-0.200013 -0.54393 0.665298" quat="0.0582118 0.14816 -0.164048 -0.973524" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0912969 0.0322892 0.001" pos="-0.264178 -0.428397 0.644831" quat="0.222138 -0.394557 0.199121 -0.869097" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0934711 0.03344 0.001" pos="-0.147588 -0.617256 0.829987" quat="0.461183 0.353919 -0.162362 0.797302" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0573232 0.021884 0.001" pos="-0.0544643 -0.521557 0.79094" quat="0.975718 0.00426877 -0.197687 0.0942119" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113589 0.0384786 0.001" pos="0.18682 -0.338272 0.570564" quat="0.456575 0.278379 0.196484 0.821851" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.113046 0.0477439 0.001" pos="-0.198845 -0.477999 0.640355" quat="0.324695 -0.123913 -0.119006 -0.930084" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.093054 0.0337873 0.001" pos="-0.222413 -0.681118 0.73744" quat="0.0424291 -0.0992707 0.0594838 0.992374" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105755 0.0320454 0.001" pos="0.00361304 -0.654163 0.841701" quat="0.945144 -0.0575089 -0.294782 -0.128448" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107458 0.0340539 0.001" pos="-0.250919 -0.326049 0.485039" quat="0.256226 -0.398572 0.00646242 0.880594" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0708898 0.0307782 0.001" pos="-0.0732604 -0.334537 0.599932" quat="0.821633 0.153325 -0.132474 0.532786" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0545363 0.0226805 0.001" pos="-0.168151 -0.236447 0.509941" quat="0.74305 0.0672202 -0.0667909 0.662493" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0794856 0.0353897 0.001" pos="-0.13436 -0.477201 0.799124" quat="0.768115 0.0736015 -0.395095 0.498481" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0819278 0.029427 0.001" pos="-0.207393 -0.276459 0.559252" quat="0.611758 -0.308524 -0.170893 0.708068" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0505511 0.0217219 0.001" pos="0.154813 -0.384713 0.580737" quat="0.337418 0.254636 0.131527 0.896666" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0422088 0.0172798 0.001" pos="-0.091469 -0.458516 0.656701" quat="0.68098 0.11006 -0.361401 -0.627329" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0600605 0.0231547 0.001" pos="-0.0146178 -0.398577 0.643198" quat="0.883484 -0.462934 -0.070503 0.0133487" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0823827 0.028131 0.001" pos="-0.0622614 -0.31512 0.616977" quat="0.814939 -0.202268 -0.190846 0.508468" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0494709 0.018611 0.001" pos="-0.17669 -0.557044 0.747599" quat="0.196476 -0.0410737 -0.0213729 -0.979415" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.120592 0.05 0.001" pos="0.323709 -0.561797 0.533138" quat="0.742136 0.516346 -0.228453 -0.36115" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0779922 0.025463 0.001" pos="-0.170634 -0.333745 0.636173" quat="0.377537 0.0152107 -0.0289224 0.925418" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0584818 0.0198799 0.001" pos="-0.0209331 -0.417798 0.609165" quat="0.901784 -0.422236 -0.0351013 -0.0852638" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0873338 0.0299755 0.001" pos="-0.166565 -0.449318 0.800886" quat="0.450597 0.269995 0.169036 0.833961" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0501879 0.0160704 0.001" pos="-0.1029 -0.69071 0.764213" quat="0.602608 0.0221761 -0.190367 -0.774682" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0655319 0.0232915 0.001" pos="-0.205171 -0.243 0.488098" quat="0.204213 -0.193544 0.0719354 0.956903" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.109691 0.0483222 0.001" pos="0.25721 -0.384242 0.632963" quat="0.767196 0.108721 -0.444251 0.449701" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.107888 0.044227 0.001" pos="-0.150801 -0.181215 0.46456" quat="0.773412 -0.0590755 0.0783061 0.626269" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0581042 0.0240652 0.001" pos="-0.0829271 -0.674396 0.796895" quat="0.199101 -0.259986 -0.133715 -0.935353" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0490465 0.0173159 0.001" pos="-0.23013 -0.320883 0.518521" quat="0.155125 -0.12862 -0.345003 -0.916715" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0839342 0.0283475 0.001" pos="0.29661 -0.431676 0.462281" quat="0.888829 -0.0773259 0.414138 0.180263" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0766536 0.0305601 0.001" pos="-0.107484 -0.489718 0.624783" quat="0.674415 -0.0822137 -0.237405 -0.694294" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0620605 0.027112 0.001" pos="0.223466 -0.431955 0.584995" quat="0.754067 -0.310705 -0.57634 0.0517471" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.107601 0.0326809 0.001" pos="-0.203517 -0.211933 0.436394" quat="0.377816 -0.296197 0.246171 0.841975" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0842727 0.0314868 0.001" pos="-0.277573 -0.314393 0.4931" quat="0.0607073 -0.0827945 0.633869 -0.766596" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.095504 0.0344504 0.001" pos="0.32261 -0.416585 0.521974" quat="0.938017 -0.086091 0.149499 0.300605" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0801688 0.0303061 0.001" pos="-0.0947599 -0.720737 0.752417" quat="0.627844 -0.135111 -0.0190262 -0.766286" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.120903 0.0449003 0.001" pos="0.366831 -0.499774 0.526202" quat="0.970951 0.1867 0.102038 -0.10948" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0919261 0.0317077 0.001" pos="0.285186 -0.469469 0.603316" quat="0.841353 0.447376 -0.293 -0.0782958" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0952911 0.0286306 0.001" pos="-0.215709 -0.268005 0.584128" quat="0.116243 0.33602 -0.0224211 0.934385" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0618173 0.0191551 0.001" pos="-0.231449 -0.541364 0.725829" quat="0.0342612 -0.109398 0.0281345 0.993009" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.115441 0.0478653 0.001" pos="0.252722 -0.452127 0.667196" quat="0.699753 -0.20324 -0.647962 -0.221776" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.10383 0.0452917 0.001" pos="-0.0637856 -0.411123 0.672994" quat="0.82311 0.441115 -0.310698 0.177126" material="leaf"/>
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
    <body name="avocado" pos="0.00305238 -0.373346 0.545228" quat="0.988338 -0.108999 -0.106331 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200308 0.0200308 0.0252097" pos="0 0 -0.0051263" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0156838 0.0156838 0.0235946" pos="0 0 0.00674143" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.028336 0.00182236 0.000207838 0.0481797" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00182236 0.000207838 0.0481797 0.00728944 0.000831351 0.0680233" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00728944 0.000831351 0.0680233 0.0164012 0.00187054 0.0878669" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0131552 -0.041174 0.530312" xyaxes="-0.998812 -0.0487347 0 -0.00218357 0.0447521 0.998996" fovy="69.4"/>
  </worldbody>
</mujoco>
