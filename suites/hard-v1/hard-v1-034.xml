<mujoco model="hard-v1-034">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.29134" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.29134 0.086464 -0.452004 0.491126" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.086464 -0.452004 0.491126 0.170557 -0.325573 0.565177" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.170557 -0.325573 0.565177 0.209615 -0.272126 0.665659" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.170557 -0.325573 0.565177 0.176412 -0.258456 0.60848" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.170557 -0.325573 0.565177 0.18537 -0.260153 0.614006" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.086464 -0.452004 0.491126 0.212314 -0.401149 0.556256" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.212314 -0.401149 0.556256 0.257543 -0.372355 0.636509" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.212314 -0.401149 0.556256 0.279649 -0.329403 0.599895" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.212314 -0.401149 0.556256 0.265388 -0.376381 0.640624" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.29134 -0.00483381 -0.458324 0.474606" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.00483381 -0.458324 0.474606 0.0446811 -0.366912 0.557379" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0446811 -0.366912 0.557379 0.0360679 -0.275142 0.608953" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.0446811 -0.366912 0.557379 0.0778117 -0.293405 0.581486" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.00483381 -0.458324 0.474606 -0.0538263 -0.369995 0.548418" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0538263 -0.369995 0.548418 -0.12719 -0.316133 0.580407" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0538263 -0.369995 0.548418 -0.100887 -0.328012 0.605213" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0538263 -0.369995 0.548418 -0.0597612 -0.275396 0.575057" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.29134 -0.0671033 -0.517358 0.52044" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0671033 -0.517358 0.52044 -0.221211 -0.50953 0.630276" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.221211 -0.50953 0.630276 -0.345198 -0.488712 0.65992" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.221211 -0.50953 0.630276 -0.290793 -0.496263 0.747672" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0671033 -0.517358 0.52044 -0.155225 -0.447522 0.662927" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.155225 -0.447522 0.662927 -0.247394 -0.446938 0.732207" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.155225 -0.447522 0.662927 -0.163939 -0.36544 0.75859" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.29134 -0.0187462 -0.579376 0.450987" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0187462 -0.579376 0.450987 -0.11935 -0.636888 0.516803" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.11935 -0.636888 0.516803 -0.208555 -0.690712 0.52576" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.11935 -0.636888 0.516803 -0.199567 -0.651545 0.574254" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0187462 -0.579376 0.450987 -0.1166 -0.635676 0.491551" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.1166 -0.635676 0.491551 -0.197027 -0.652856 0.504869" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.1166 -0.635676 0.491551 -0.186701 -0.688094 0.474792" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0187462 -0.579376 0.450987 -0.0963178 -0.602385 0.531894" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0963178 -0.602385 0.531894 -0.118654 -0.612698 0.596146" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0963178 -0.602385 0.531894 -0.143246 -0.586775 0.600163" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0963178 -0.602385 0.531894 -0.139224 -0.602292 0.607293" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.29134 0.0703333 -0.542309 0.457944" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0703333 -0.542309 0.457944 0.151721 -0.514451 0.527377" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.151721 -0.514451 0.527377 0.220623 -0.50695 0.547441" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.151721 -0.514451 0.527377 0.199456 -0.515214 0.582468" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.151721 -0.514451 0.527377 0.20883 -0.464985 0.560687" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0703333 -0.542309 0.457944 0.145318 -0.609772 0.531019" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.145318 -0.609772 0.531019 0.174033 -0.654336 0.589934" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.145318 -0.609772 0.531019 0.214442 -0.634104 0.556715" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0703333 -0.542309 0.457944 0.0879199 -0.585229 0.589072" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.0879199 -0.585229 0.589072 0.105776 -0.647937 0.656219" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0879199 -0.585229 0.589072 0.0723396 -0.63142 0.676522" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.157593 -0.425215 0.688925 0.00251085 -0.348403 0.637601" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0797571 0.0276114 0.001" pos="-0.178111 -0.365208 0.577511" quat="0.0982402 0.111123 -0.400908 -0.904032" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114351 0.0388088 0.001" pos="0.130683 -0.549203 0.677049" quat="0.224388 -0.495502 -0.109598 -0.831935" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0432686 0.0170808 0.001" pos="0.192373 -0.563986 0.611755" quat="0.628228 -0.245509 -0.146107 -0.723677" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.122456 0.05 0.001" pos="-0.399667 -0.494342 0.7824" quat="0.117319 -0.518761 -0.154947 -0.832535" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0625198 0.0192684 0.001" pos="0.108459 -0.22176 0.615193" quat="0.247554 0.0204995 -0.0950844 0.963979" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0619016 0.0278205 0.001" pos="-0.243265 -0.473595 0.803718" quat="0.893046 0.107173 -0.382723 0.210963" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0574292 0.0175822 0.001" pos="-0.222799 -0.510763 0.736515" quat="0.633252 -0.108474 -0.226637 -0.732025" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123299 0.05 0.001" pos="-0.15925 -0.733881 0.60814" quat="0.582781 -0.19245 0.0998134 -0.783177" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.07558 0.0262677 0.001" pos="-0.110567 -0.250366 0.636122" quat="0.752752 0.0447624 -0.390551 0.528045" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11274 0.0469566 0.001" pos="0.0879457 -0.674963 0.682026" quat="0.103698 -0.390233 -0.036017 -0.914149" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.112604 0.049201 0.001" pos="0.0778035 -0.200563 0.628043" quat="0.278951 0.0936516 0.0282089 0.955311" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0604947 0.0246918 0.001" pos="-0.139821 -0.514115 0.597645" quat="0.66536 -0.182305 -0.262042 0.67483" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0886364 0.0350127 0.001" pos="-0.206771 -0.569223 0.575117" quat="0.196552 0.0127649 0.0518035 0.979041" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123379 0.05 0.001" pos="0.134387 -0.752925 0.577027" quat="0.768455 -0.159793 0.407411 -0.466862" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.112162 0.0448504 0.001" pos="-0.337494 -0.605972 0.718568" quat="0.432688 0.187348 -0.434518 -0.767383" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0978398 0.032879 0.001" pos="-0.202265 -0.366573 0.587567" quat="0.125725 0.0931577 -0.322321 -0.933608" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0428068 0.0189073 0.001" pos="0.0875854 -0.309119 0.559628" quat="0.741684 0.583011 0.273644 0.187406" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0593644 0.0206341 0.001" pos="0.328073 -0.36148 0.615597" quat="0.974326 0.157822 0.152464 0.0503524" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0494897 0.0174024 0.001" pos="-0.101348 -0.263826 0.582791" quat="0.76326 0.0788689 -0.0217225 0.640891" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.064914 0.0245054 0.001" pos="0.174289 -0.611678 0.653956" quat="0.657251 0.297696 -0.419181 0.551077" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0869842 0.0292885 0.001" pos="-0.34064 -0.442842 0.575796" quat="0.477059 -0.194999 0.433776 0.739073" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.101681 0.0404513 0.001" pos="0.38011 -0.349564 0.553029" quat="0.981759 -0.0154408 0.183148 -0.0486535" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.103289 0.0434203 0.001" pos="-0.104905 -0.206854 0.619827" quat="0.765358 0.091791 -0.143263 0.620707" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0789938 0.0355226 0.001" pos="-0.173656 -0.499169 0.588638" quat="0.55894 -0.140412 -0.109646 0.809844" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0938497 0.0419852 0.001" pos="0.179348 -0.297937 0.565167" quat="0.963076 0.260172 0.0635245 0.0275683" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0752075 0.0289549 0.001" pos="0.263691 -0.288515 0.635697" quat="0.715364 -0.0743761 -0.0927113 0.688569" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115301 0.040435 0.001" pos="0.186537 -0.589544 0.701977" quat="0.547384 0.499292 -0.205854 0.639298" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0870125 0.03566 0.001" pos="-0.373897 -0.393834 0.674648" quat="0.404514 0.421781 0.487455 0.648735" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112498 0.0361829 0.001" pos="0.232072 -0.660268 0.668583" quat="0.943725 -0.323531 -0.0302552 -0.0616147" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.077118 0.0309326 0.001" pos="0.313098 -0.428073 0.58253" quat="0.967379 -0.142347 0.0493768 -0.203657" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0940671 0.0385555 0.001" pos="0.261836 -0.203214 0.572358" quat="0.934754 0.137891 0.205525 0.254912" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.075049 0.0266813 0.001" pos="-0.0437233 -0.262622 0.586705" quat="0.208783 -0.0328422 0.0861172 0.973609" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0421285 0.0177645 0.001" pos="-0.212572 -0.656777 0.492246" quat="0.107966 0.0579705 -0.342088 0.931643" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104356 0.0437555 0.001" pos="-0.306603 -0.605518 0.793052" quat="0.644557 -0.135333 -0.13969 -0.739404" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.110304 0.0383815 0.001" pos="0.189547 -0.399065 0.738314" quat="-0.113711 -0.464485 0.418488 -0.772134" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0429347 0.015 0.001" pos="-0.0996688 -0.568174 0.627984" quat="0.792861 0.187665 -0.219543 0.536614" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0821191 0.0301177 0.001" pos="-0.109043 -0.506511 0.640404" quat="0.805406 0.133588 -0.183695 0.547478" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0980241 0.0355477 0.001" pos="-0.355169 -0.427909 0.575468" quat="0.461456 -0.2459 0.287451 0.802473" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0926216 0.0346251 0.001" pos="0.132965 -0.563244 0.721161" quat="0.838275 -0.227638 -0.470916 0.153997" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.122982 0.0396531 0.001" pos="-0.420989 -0.489625 0.705194" quat="0.0699304 -0.128392 0.313518 0.93826" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124531 0.05 0.001" pos="0.152763 -0.372445 0.72759" quat="0.56612 -0.216034 -0.468938 -0.6426" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0881644 0.0325638 0.001" pos="0.133303 -0.337536 0.687436" quat="0.279056 -0.407256 -0.185415 -0.849642" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0487146 0.0157312 0.001" pos="-0.195563 -0.74415 0.506827" quat="0.695233 -0.131664 0.318538 -0.630753" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104753 0.0406671 0.001" pos="0.296336 -0.262548 0.650798" quat="0.972071 0.155316 -0.170601 0.0430248" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.120773 0.038434 0.001" pos="-0.166987 -0.235193 0.518608" quat="0.262227 -0.175441 0.0636777 0.946785" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0820209 0.0267972 0.001" pos="-0.045018 -0.241676 0.578194" quat="0.275664 -0.0162457 0.395993 0.875748" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0423843 0.015 0.001" pos="0.25006 -0.324682 0.629207" quat="0.665938 0.140856 0.072348 0.729007" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0546466 0.0183471 0.001" pos="0.147151 -0.259002 0.681928" quat="0.259712 0.19718 -0.315722 0.891061" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0892219 0.0376761 0.001" pos="-0.154719 -0.23268 0.579599" quat="0.165858 -0.130139 -0.681362 0.700928" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0916633 0.0333971 0.001" pos="0.375389 -0.367353 0.620025" quat="0.979726 -0.0299273 -0.0989857 -0.171591" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.118887 0.0406862 0.001" pos="0.032844 -0.297878 0.726846" quat="0.321475 0.612196 -0.310209 0.652411" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0950537 0.0305328 0.001" pos="0.238729 -0.573696 0.471991" quat="0.865323 -0.247071 0.380425 -0.213188" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0799769 0.0301871 0.001" pos="0.222599 -0.721879 0.592066" quat="0.719502 0.158943 -0.381894 -0.557863" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.055124 0.017273 0.001" pos="-0.19338 -0.591596 0.553548" quat="-0.0359802 -0.165217 -0.230052 0.958376" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.052377 0.0205908 0.001" pos="0.130373 -0.700084 0.622678" quat="0.824561 0.0801119 0.235224 -0.508283" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0731922 0.0327469 0.001" pos="-0.170349 -0.347778 0.649671" quat="0.573332 -0.313517 -0.0382811 0.755998" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.109302 0.0433215 0.001" pos="0.207086 -0.724968 0.486615" quat="0.768457 0.231204 0.106328 -0.587123" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117344 0.05 0.001" pos="0.277253 -0.431948 0.525659" quat="0.838565 -0.405049 -0.0206851 0.363754" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0753515 0.0333872 0.001" pos="0.107804 -0.268047 0.650733" quat="0.237258 0.276821 -0.393482 0.843949" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107117 0.0368055 0.001" pos="-0.282393 -0.711316 0.507322" quat="0.233047 0.32644 -0.0995952 -0.910608" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.089944 0.0349258 0.001" pos="-0.144817 -0.289655 0.680415" quat="0.244872 0.596702 -0.0995204 0.757681" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.105221 0.0447648 0.001" pos="-0.135852 -0.755965 0.413042" quat="0.743483 0.0261014 0.376868 -0.551835" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0731003 0.026354 0.001" pos="0.263656 -0.568676 0.569024" quat="0.919089 -0.0435641 -0.120892 0.37251" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0574944 0.0243077 0.001" pos="-0.281167 -0.382911 0.728292" quat="0.515047 -0.0423034 -0.0178759 0.855931" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.102617 0.0330204 0.001" pos="-0.25667 -0.658932 0.385365" quat="0.139071 -0.424821 0.00583998 0.894512" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0656164 0.0284989 0.001" pos="0.122378 -0.612615 0.625718" quat="0.266307 0.465391 -0.262758 0.802153" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0413599 0.015 0.001" pos="0.231452 -0.328586 0.645575" quat="0.897151 -0.200523 -0.154528 -0.361983" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104506 0.0319368 0.001" pos="0.171751 -0.175872 0.536115" quat="0.53568 -0.411053 -0.0363219 0.736724" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0857916 0.0265394 0.001" pos="-0.100923 -0.38109 0.683371" quat="0.495575 -0.45347 -0.269187 -0.690151" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0490231 0.0218988 0.001" pos="-0.0704211 -0.23955 0.523731" quat="0.462342 -0.449758 0.127082 0.753531" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104744 0.0416997 0.001" pos="-0.209961 -0.734311 0.611689" quat="0.539491 -0.19311 -0.450992 -0.684298" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100316 0.0389278 0.001" pos="-0.193276 -0.743355 0.45345" quat="0.389318 0.429099 -0.326994 -0.746579" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0605596 0.0251443 0.001" pos="-0.252882 -0.699445 0.50944" quat="-0.0170725 -0.248533 0.363871 -0.897518" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0535921 0.0225741 0.001" pos="0.109904 -0.585217 0.702277" quat="0.80418 0.309873 -0.290216 0.415989" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0771433 0.0285562 0.001" pos="-0.0155748 -0.631951 0.664292" quat="0.0256535 -0.0629797 0.576689 -0.814128" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.102927 0.0390111 0.001" pos="0.272637 -0.472567 0.452663" quat="0.883653 -0.0254129 0.42936 0.184831" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0577893 0.0180569 0.001" pos="-0.172598 -0.308054 0.525869" quat="0.142065 -0.381637 0.147305 0.901372" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0406348 0.0160926 0.001" pos="-0.276764 -0.453639 0.658074" quat="0.58681 -0.00502284 -0.292185 0.755153" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0980099 0.0377236 0.001" pos="0.254273 -0.47836 0.451103" quat="0.858205 -0.216184 0.385205 0.261469" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0890031 0.0375244 0.001" pos="-0.295046 -0.643322 0.495558" quat="0.247258 -0.124126 0.104586 0.955258" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.101831 0.0356935 0.001" pos="0.26678 -0.510555 0.477312" quat="0.955844 -0.134432 0.261323 -0.000819133" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0943847 0.0402993 0.001" pos="0.257005 -0.410313 0.583534" quat="0.813003 -0.0729876 -0.249692 0.520915" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.123178 0.0386235 0.001" pos="0.101497 -0.216115 0.730977" quat="0.156221 0.290462 0.201761 0.922236" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116134 0.0463081 0.001" pos="-0.128686 -0.394406 0.714826" quat="0.440898 -0.446782 -0.180623 -0.757212" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0876256 0.0340233 0.001" pos="-0.246315 -0.704853 0.434596" quat="0.428056 0.313491 0.570183 -0.627202" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0401484 0.0161359 0.001" pos="0.206571 -0.61341 0.545296" quat="0.97731 -0.203406 -0.0204649 0.0554219" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.079256 0.0314414 0.001" pos="0.242013 -0.31389 0.669371" quat="0.614984 0.206097 -0.549653 0.526497" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.101694 0.0332948 0.001" pos="-0.24032 -0.560721 0.83083" quat="0.81269 -0.236211 -0.313194 -0.43087" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0917117 0.0343534 0.001" pos="-0.377765 -0.397707 0.704235" quat="0.488758 0.32449 0.10657 0.802786" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.116224 0.05 0.001" pos="-0.293062 -0.325639 0.745029" quat="0.444588 0.346251 0.426731 0.707356" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0474834 0.0181975 0.001" pos="0.261997 -0.301207 0.683396" quat="0.862023 0.419622 -0.239346 -0.15345" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.105793 0.0387304 0.001" pos="0.366525 -0.303857 0.520623" quat="0.837126 -0.40286 0.264993 0.258266" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0530796 0.0223313 0.001" pos="-0.216956 -0.591146 0.566983" quat="0.438744 -0.191601 -0.442893 0.758049" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0681453 0.0298692 0.001" pos="-0.223359 -0.728215 0.481614" quat="0.496715 0.308099 -0.205349 -0.784972" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0480311 0.0204637 0.001" pos="0.26532 -0.297684 0.676145" quat="0.921225 -0.318253 -0.0365245 -0.220739" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.113237 0.0490543 0.001" pos="-0.0836367 -0.229152 0.608255" quat="0.182161 0.00929674 0.0650082 0.981073" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0495149 0.019578 0.001" pos="-0.183859 -0.721995 0.420992" quat="0.414368 0.581919 0.0312629 -0.699065" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0662001 0.0202882 0.001" pos="-0.205144 -0.608021 0.444961" quat="0.389618 -0.200947 0.430236 0.789123" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0826892 0.0362488 0.001" pos="-0.199219 -0.644148 0.580557" quat="0.183642 -0.456426 -0.309569 -0.813707" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.10231 0.039662 0.001" pos="-0.360414 -0.573522 0.701524" quat="0.333305 -0.0148262 0.165972 -0.927977" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0724556 0.0223666 0.001" pos="-0.152823 -0.535655 0.598942" quat="0.487991 -0.165216 -0.499677 0.696341" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0949843 0.034776 0.001" pos="0.277591 -0.499752 0.512375" quat="0.970164 -0.0793321 0.211436 0.0882228" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0425075 0.0174742 0.001" pos="-0.177851 -0.339975 0.706471" quat="0.408776 -0.435504 -0.287432 0.748747" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.123741 0.0404146 0.001" pos="-0.0339222 -0.347205 0.755716" quat="0.975385 -0.078933 -0.125839 0.162964" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.122881 0.0456587 0.001" pos="-0.270792 -0.405952 0.825443" quat="0.104232 -0.311614 0.0180496 -0.944302" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0626044 0.0226954 0.001" pos="0.101758 -0.585772 0.729823" quat="0.635749 0.529517 -0.128778 0.546672" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0508728 0.0184305 0.001" pos="-0.234544 -0.668512 0.475852" quat="0.0992168 -0.400978 0.00388859 0.910691" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0522318 0.0166783 0.001" pos="0.213828 -0.396045 0.670947" quat="0.129456 -0.467566 -0.0475711 -0.873132" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0641645 0.019291 0.001" pos="0.235612 -0.280434 0.665192" quat="0.911605 0.00653967 -0.404828 -0.0710512" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.100829 0.0304099 0.001" pos="-0.175771 -0.692562 0.67492" quat="0.717421 0.228367 -0.656468 -0.0469691" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0482574 0.0185002 0.001" pos="0.237468 -0.680479 0.520374" quat="0.517741 0.643391 -0.12774 -0.54925" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.075379 0.0337147 0.001" pos="-0.242157 -0.664202 0.512364" quat="0.0258044 0.169571 -0.0920105 0.980874" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0756083 0.0284264 0.001" pos="0.330747 -0.358011 0.537343" quat="0.859266 0.443933 0.228398 -0.111448" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0885916 0.0287377 0.001" pos="-0.129435 -0.284587 0.709602" quat="0.748563 -0.318244 -0.00350188 0.581689" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0682902 0.0304666 0.001" pos="-0.0255258 -0.31361 0.630871" quat="0.0658204 0.313548 0.00256874 0.947285" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0521809 0.0186984 0.001" pos="-0.220042 -0.707174 0.472727" quat="0.569272 0.0681399 0.33049 -0.749709" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0897209 0.0285276 0.001" pos="-0.181947 -0.722557 0.642737" quat="0.735057 -0.0298633 -0.466717 -0.490891" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0754607 0.0316447 0.001" pos="-0.228368 -0.584202 0.569654" quat="0.0253259 -0.169906 0.0628462 0.983128" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.112477 0.0400255 0.001" pos="0.0487006 -0.204371 0.510753" quat="0.665242 -0.313412 0.194114 0.649266" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0731546 0.0294467 0.001" pos="0.118753 -0.212885 0.567672" quat="0.364875 -0.216695 -0.0471138 0.904262" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0756436 0.0231137 0.001" pos="-0.180603 -0.657819 0.542751" quat="0.207071 0.262224 -0.58013 -0.742838" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.112699 0.0499783 0.001" pos="-0.198123 -0.741532 0.420525" quat="0.417317 0.472888 0.0780336 -0.772097" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114209 0.0428713 0.001" pos="-0.201906 -0.815102 0.534629" quat="0.70356 0.046216 -0.0989893 -0.702188" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0744354 0.029105 0.001" pos="0.144818 -0.51491 0.644636" quat="-0.221105 0.485091 0.35135 0.769645" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.068894 0.0279871 0.001" pos="0.312407 -0.282455 0.538805" quat="0.83467 0.0232006 0.443718 0.325427" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0592126 0.0246765 0.001" pos="-0.215841 -0.596975 0.621843" quat="0.585036 0.219295 -0.273988 0.731145" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0750348 0.0323855 0.001" pos="0.264994 -0.490484 0.503312" quat="0.947875 -0.184054 0.259872 0.0111304" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0755239 0.0336222 0.001" pos="-0.205573 -0.596247 0.584935" quat="0.0881164 0.0197947 0.511049 0.854794" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.110974 0.042597 0.001" pos="0.32415 -0.291645 0.49563" quat="0.784667 -0.369963 0.26671 0.419871" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.123836 0.0386019 0.001" pos="-0.232331 -0.357815 0.577001" quat="0.0996996 0.0952473 -0.0190681 -0.990265" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0837073 0.0345992 0.001" pos="-0.214183 -0.525706 0.56883" quat="0.318258 -0.198453 -0.0773211 0.923769" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.10525 0.0397519 0.001" pos="-0.227086 -0.653713 0.572174" quat="0.18632 0.0414259 0.122231 -0.973976" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0840889 0.0374702 0.001" pos="-0.233875 -0.687649 0.600906" quat="-0.0164589 -0.454078 0.21756 -0.863835" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.081105 0.0311106 0.001" pos="-0.223268 -0.671117 0.391852" quat="0.355166 -0.381152 0.492857 0.696902" material="leaf"/>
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
    <body name="avocado" pos="-0.00757203 -0.385445 0.552043" quat="0.991608 -0.129108 0.00674386 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200318 0.0200318 0.0266191" pos="0 0 -0.00303822" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173963 0.0173963 0.0256618" pos="0 0 0.00399547" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0276573 0.000985906 0.00154251 0.0492107" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000985906 0.00154251 0.0492107 0.00394362 0.00617003 0.0707641" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00394362 0.00617003 0.0707641 0.00887316 0.0138826 0.0923175" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0140356 -0.00163114 0.499706" xyaxes="-0.998419 0.0562082 0 0.00758255 0.134688 0.990859" fovy="69.4"/>
  </worldbody>
</mujoco>
