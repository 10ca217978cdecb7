<mujoco model="hard-v1-202">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.274431" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.274431 0.0691045 -0.543435 0.454118" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0691045 -0.543435 0.454118 0.0794705 -0.510916 0.604907" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0794705 -0.510916 0.604907 0.142555 -0.489508 0.701705" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0794705 -0.510916 0.604907 0.131228 -0.441779 0.687879" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0794705 -0.510916 0.604907 0.0401554 -0.507171 0.717156" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0691045 -0.543435 0.454118 0.164461 -0.47599 0.554571" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.164461 -0.47599 0.554571 0.197867 -0.428293 0.646437" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.164461 -0.47599 0.554571 0.174145 -0.41057 0.637591" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.164461 -0.47599 0.554571 0.212393 -0.457834 0.665689" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0691045 -0.543435 0.454118 0.0608355 -0.517659 0.571746" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0608355 -0.517659 0.571746 0.0368811 -0.466478 0.626608" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0608355 -0.517659 0.571746 0.0451522 -0.508981 0.644436" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0608355 -0.517659 0.571746 0.105775 -0.474773 0.642804" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.274431 0.0273062 -0.456018 0.4605" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0273062 -0.456018 0.4605 0.0525021 -0.362665 0.536908" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0525021 -0.362665 0.536908 0.0715333 -0.337999 0.609994" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0525021 -0.362665 0.536908 0.0886361 -0.313734 0.605763" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0525021 -0.362665 0.536908 0.0801089 -0.284654 0.558298" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0273062 -0.456018 0.4605 -0.0121569 -0.382835 0.559603" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0121569 -0.382835 0.559603 -0.0709839 -0.334877 0.628318" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0121569 -0.382835 0.559603 -0.00807995 -0.313115 0.617612" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.274431 -0.0317408 -0.506019 0.441837" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0317408 -0.506019 0.441837 -0.0603876 -0.426847 0.54308" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0603876 -0.426847 0.54308 -0.0683384 -0.390832 0.621652" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0603876 -0.426847 0.54308 -0.105989 -0.369238 0.582724" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0317408 -0.506019 0.441837 -0.0212368 -0.511774 0.576658" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0212368 -0.511774 0.576658 -0.0102816 -0.453297 0.650792" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0212368 -0.511774 0.576658 0.011051 -0.481715 0.650388" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.274431 -0.064679 -0.656981 0.468064" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.064679 -0.656981 0.468064 -0.101331 -0.684726 0.659987" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.101331 -0.684726 0.659987 -0.172535 -0.667797 0.769191" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.101331 -0.684726 0.659987 -0.111096 -0.740126 0.79144" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.064679 -0.656981 0.468064 -0.176851 -0.781036 0.514528" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.176851 -0.781036 0.514528 -0.254444 -0.880325 0.51752" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.176851 -0.781036 0.514528 -0.24077 -0.856943 0.610039" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.176851 -0.781036 0.514528 -0.218362 -0.878063 0.594156" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.274431 0.0457886 -0.592201 0.455755" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0457886 -0.592201 0.455755 0.0793268 -0.533381 0.563613" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.0793268 -0.533381 0.563613 0.0649974 -0.514146 0.644107" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.0793268 -0.533381 0.563613 0.114366 -0.536951 0.641198" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.0457886 -0.592201 0.455755 -0.00108691 -0.649206 0.576277" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.00108691 -0.649206 0.576277 0.00543952 -0.715733 0.650452" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.00108691 -0.649206 0.576277 -0.0112695 -0.709424 0.641341" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="0.12459 -0.450646 0.677238 0.024006 -0.360078 0.664515" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113796 0.0498414 0.001" pos="0.0621243 -0.523181 0.78679" quat="0.190268 -0.453341 -0.114347 -0.863252" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122175 0.05 0.001" pos="-0.350603 -0.787585 0.616325" quat="0.220276 0.0283318 -0.327335 0.918438" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0617876 0.0187074 0.001" pos="0.0214255 -0.442447 0.666685" quat="0.502467 -0.00237042 -0.0634869 0.862259" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0897247 0.0305767 0.001" pos="0.188807 -0.296704 0.580404" quat="0.973508 -0.174755 0.105966 0.102541" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0436857 0.015 0.001" pos="0.129247 -0.293829 0.57157" quat="0.961334 0.215963 -0.136596 0.102658" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0809932 0.029853 0.001" pos="-0.0411982 -0.258375 0.551668" quat="0.450759 -0.362211 -0.105382 0.809021" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0880005 0.0330717 0.001" pos="-0.139024 -0.317075 0.608517" quat="0.329381 0.219942 0.635899 0.662394" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.117996 0.0358899 0.001" pos="-0.188322 -0.343646 0.573426" quat="0.0382111 0.173444 0.152542 -0.972208" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0714916 0.0301879 0.001" pos="-0.180257 -0.777569 0.7613" quat="0.297206 0.00691798 0.0293 -0.954339" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0794016 0.0354925 0.001" pos="0.140701 -0.542529 0.692099" quat="0.843713 -0.0502968 -0.339965 -0.412362" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0446806 0.015 0.001" pos="-0.1087 -0.695086 0.830522" quat="0.706385 0.145232 -0.33935 0.603961" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0487049 0.0197453 0.001" pos="0.0449027 -0.723668 0.6678" quat="0.803132 -0.543928 -0.112638 -0.215486" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111545 0.0425079 0.001" pos="0.153402 -0.240116 0.532458" quat="0.867432 -0.200862 0.153662 0.428491" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0529007 0.0191826 0.001" pos="-0.321979 -0.873308 0.517033" quat="0.0509008 -0.0099869 -0.123972 0.990929" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0760093 0.0317864 0.001" pos="0.172076 -0.569427 0.731136" quat="0.81902 0.00527062 -0.217011 -0.531116" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101182 0.0357019 0.001" pos="0.275539 -0.497944 0.697565" quat="0.903358 -0.134952 -0.189766 -0.360168" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119926 0.0484362 0.001" pos="-0.213099 -1.00732 0.536671" quat="0.807105 -0.0423597 -0.0571682 -0.586105" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0526789 0.019776 0.001" pos="0.105279 -0.504293 0.674447" quat="0.970181 -0.0331145 -0.238399 0.0286184" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0820392 0.0294844 0.001" pos="-0.260899 -0.67729 0.734197" quat="0.0563115 0.148541 0.075056 -0.984445" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0437101 0.0150147 0.001" pos="-0.0151193 -0.43009 0.660228" quat="0.516911 0.09963 0.00174444 0.85022" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.109602 0.045531 0.001" pos="0.293763 -0.39913 0.577717" quat="0.938544 0.250031 0.167284 0.169222" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0791795 0.0272687 0.001" pos="-0.258958 -0.927891 0.436361" quat="0.664574 0.185404 0.503183 -0.520359" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.081547 0.0283635 0.001" pos="-0.0848693 -0.25636 0.603513" quat="0.317408 0.0398897 0.340377 0.884197" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0668462 0.0223068 0.001" pos="0.253824 -0.52576 0.674039" quat="0.779601 -0.406544 0.116164 -0.462007" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0980992 0.0396801 0.001" pos="0.152915 -0.518789 0.740109" quat="0.284827 -0.394879 0.0535839 -0.871822" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120239 0.0365248 0.001" pos="-0.276652 -0.96139 0.614892" quat="0.616052 -0.122555 -0.461141 -0.626745" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.078463 0.0259771 0.001" pos="-0.0282761 -0.536505 0.651316" quat="0.149341 0.0315867 0.0349829 -0.987662" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120508 0.0490832 0.001" pos="0.0892387 -0.497821 0.74161" quat="0.80593 -0.167469 -0.526938 -0.211582" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.105117 0.0381064 0.001" pos="-0.00978975 -0.23992 0.642546" quat="0.830891 -0.0862215 -0.204249 0.510361" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0764689 0.0268805 0.001" pos="0.0282373 -0.535083 0.661587" quat="0.0957059 -0.349722 -0.245439 -0.899052" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0969119 0.0356592 0.001" pos="0.269477 -0.550845 0.684384" quat="0.855488 0.177461 -0.211065 -0.438292" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0589438 0.0185729 0.001" pos="-0.121008 -0.368971 0.590342" quat="0.144517 0.0515416 0.327318 -0.932374" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0748204 0.0256881 0.001" pos="-0.0596593 -0.487763 0.698069" quat="0.181846 0.332773 -0.440989 0.813463" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121415 0.05 0.001" pos="0.12015 -0.379705 0.720303" quat="0.426181 0.0497091 -0.502915 0.750317" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.061703 0.0257463 0.001" pos="-0.213912 -0.9308 0.543055" quat="0.664948 0.232002 0.164745 -0.690564" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0948965 0.0403342 0.001" pos="0.281835 -0.487115 0.685284" quat="0.9317 -0.123194 -0.152857 -0.305603" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.104369 0.0430638 0.001" pos="0.210419 -0.467334 0.631805" quat="0.8614 -0.40368 -0.0980453 0.292267" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102748 0.0444829 0.001" pos="-0.198198 -0.675268 0.823373" quat="0.346119 0.0585725 -0.529668 0.772155" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.105059 0.0450734 0.001" pos="0.220015 -0.389666 0.629026" quat="0.926504 0.147337 0.279192 0.204778" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.12046 0.0482365 0.001" pos="-0.0305976 -0.25861 0.650195" quat="0.320067 0.143452 -0.0443636 0.93542" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100722 0.0333837 0.001" pos="0.0664268 -0.346823 0.686275" quat="0.896641 0.153002 -0.415294 0.0124627" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.104009 0.0341236 0.001" pos="0.0126723 -0.619282 0.725543" quat="0.567172 -0.196869 0.0923332 -0.794375" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0590342 0.0213936 0.001" pos="0.16618 -0.424592 0.682109" quat="0.779542 0.305899 0.273398 0.473279" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0909636 0.0372491 0.001" pos="0.292357 -0.424792 0.607489" quat="0.971273 -0.215073 0.0450744 0.0913271" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.104041 0.0370798 0.001" pos="0.30747 -0.453609 0.624954" quat="0.992046 -0.113148 -0.00422306 -0.0549936" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0520421 0.0168545 0.001" pos="-0.0088191 -0.461414 0.715589" quat="0.359933 -0.0720877 -0.151354 0.917793" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115744 0.0460718 0.001" pos="0.0918045 -0.615858 0.703553" quat="0.782291 -0.257741 -0.105417 -0.557205" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0777211 0.0308067 0.001" pos="-0.181345 -0.410115 0.588224" quat="0.136779 -0.0907965 0.0140293 -0.986332" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0593103 0.0178763 0.001" pos="-0.122606 -0.436934 0.628226" quat="0.218839 -0.261658 0.0820513 -0.936436" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0679853 0.0269074 0.001" pos="0.22689 -0.357629 0.606335" quat="0.884947 -0.199348 0.0701991 0.414971" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.101708 0.0424831 0.001" pos="0.105419 -0.381584 0.695608" quat="0.674412 -0.361183 -0.304709 -0.567334" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0555011 0.0225193 0.001" pos="-0.129171 -0.688023 0.83536" quat="0.353989 0.496491 0.196883 0.767741" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0930687 0.0367056 0.001" pos="-0.00875543 -0.758848 0.786634" quat="0.975 -0.111153 -0.103963 -0.1619" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.07255 0.025226 0.001" pos="0.0753942 -0.44361 0.610204" quat="0.942361 -0.139 0.104687 0.285789" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0948868 0.0321595 0.001" pos="0.0979044 -0.755942 0.619389" quat="0.962999 -0.00672853 0.0697058 -0.260249" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0547143 0.0189302 0.001" pos="-0.209945 -0.904337 0.542521" quat="0.701918 -0.327808 0.0275471 -0.631739" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0856658 0.0384709 0.001" pos="0.0343884 -0.331536 0.707003" quat="0.843161 0.00415589 -0.527109 -0.105916" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.074874 0.027672 0.001" pos="-0.151856 -0.819168 0.778465" quat="0.522715 0.00337088 0.132667 -0.842115" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0564904 0.0181191 0.001" pos="0.121153 -0.487945 0.61934" quat="0.24279 -0.299728 -0.35109 -0.853201" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0501409 0.0185265 0.001" pos="0.0364849 -0.247115 0.579611" quat="0.429161 0.0314157 -0.356613 0.829253" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122719 0.0425492 0.001" pos="-0.0669975 -0.478083 0.642272" quat="0.12174 -0.0596719 -0.480706 0.866337" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0532121 0.0207856 0.001" pos="0.018008 -0.444007 0.572149" quat="0.853602 0.195308 0.292259 0.384452" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0740468 0.0330751 0.001" pos="-0.00402724 -0.440559 0.646028" quat="0.914913 -0.0877363 -0.30186 -0.253211" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0528567 0.0182611 0.001" pos="0.0065829 -0.687217 0.702926" quat="0.793624 0.0413075 -0.559541 0.235306" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0633771 0.0209919 0.001" pos="0.129819 -0.414963 0.719631" quat="0.650673 0.0559293 -0.129903 0.746071" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0602574 0.023897 0.001" pos="0.0724292 -0.510067 0.62182" quat="0.906021 -0.406924 0.0568066 -0.101549" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0611073 0.0219059 0.001" pos="-0.0339688 -0.503006 0.705286" quat="0.0274139 -0.0509212 -0.0180408 0.998163" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.053929 0.0190395 0.001" pos="-0.0377169 -0.283279 0.659658" quat="0.613602 0.603991 0.116786 0.495023" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.1224 0.0453677 0.001" pos="0.0107502 -0.720272 0.851756" quat="0.967208 0.0889372 -0.218216 0.0947633" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0742265 0.0320747 0.001" pos="-0.0846484 -0.406354 0.653347" quat="0.289247 0.050104 0.0479411 0.95474" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0846826 0.0330598 0.001" pos="-0.190768 -0.75689 0.709622" quat="0.251526 0.0831172 -0.288611 -0.92007" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118863 0.0469897 0.001" pos="0.16665 -0.395251 0.669783" quat="0.888878 0.143013 -0.351414 -0.256811" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0717371 0.0283414 0.001" pos="0.161641 -0.279752 0.546715" quat="0.762343 -0.639447 -0.0154282 0.0984983" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0432132 0.0180051 0.001" pos="0.228629 -0.406407 0.627641" quat="0.967475 -0.214061 -0.0610291 0.120193" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0751883 0.0242151 0.001" pos="-0.144259 -0.352211 0.601873" quat="0.218502 -0.149773 -0.47646 0.838338" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.101808 0.0409673 0.001" pos="0.0285943 -0.618739 0.663501" quat="0.56169 -0.078483 -0.264025 -0.780151" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.117053 0.0489218 0.001" pos="0.185377 -0.638731 0.609941" quat="0.899424 -0.0582358 0.0523765 -0.430001" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0996723 0.0368905 0.001" pos="-0.185586 -0.554711 0.783009" quat="0.657788 0.102028 0.0240915 0.745872" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0727847 0.0301843 0.001" pos="-0.0490861 -0.790634 0.759496" quat="0.905793 -0.136736 0.0522806 -0.39763" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0788177 0.034808 0.001" pos="0.0855004 -0.360439 0.690579" quat="0.502201 -0.0863938 -0.184015 0.840517" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0986799 0.0337532 0.001" pos="0.243939 -0.450788 0.676126" quat="0.965838 -0.250789 0.0601227 -0.0254175" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11648 0.0498847 0.001" pos="-0.0476433 -0.367216 0.661903" quat="0.488394 0.226801 0.225734 0.811835" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.124984 0.040586 0.001" pos="-0.226294 -0.54038 0.755442" quat="0.548071 0.00692521 0.0789989 0.832664" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0769945 0.0331973 0.001" pos="0.158978 -0.575763 0.661384" quat="0.848659 -0.255482 0.0422809 -0.461215" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.10042 0.0350196 0.001" pos="0.0574889 -0.501679 0.740939" quat="0.180737 -0.523079 -0.091416 -0.827868" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0577157 0.0234689 0.001" pos="-0.148121 -0.687338 0.817956" quat="0.396305 0.284988 -0.077315 0.869337" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0405417 0.015 0.001" pos="0.0770123 -0.544839 0.726152" quat="0.871425 -0.104128 -0.245464 -0.411732" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106557 0.0330893 0.001" pos="0.185536 -0.343965 0.661016" quat="0.661678 0.031939 -0.107919 0.741293" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0862393 0.03139 0.001" pos="-0.157856 -0.671825 0.849731" quat="0.385605 0.346947 0.0223894 0.854655" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0772794 0.0238611 0.001" pos="0.0921708 -0.433578 0.715962" quat="0.834997 -0.101951 -0.300893 0.449276" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.101302 0.0423854 0.001" pos="0.246465 -0.455548 0.680329" quat="0.958383 0.277351 0.0147583 -0.0660355" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0716529 0.0307149 0.001" pos="0.23438 -0.384769 0.627636" quat="0.800957 0.261352 0.197523 0.501147" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0776746 0.0310937 0.001" pos="-0.139526 -0.791178 0.696916" quat="0.558535 0.0499878 0.0642692 -0.825475" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.044139 0.0180307 0.001" pos="0.108149 -0.382759 0.599026" quat="0.867163 -0.348353 -0.0330259 -0.354384" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.116584 0.0384704 0.001" pos="-0.313427 -0.887519 0.509326" quat="0.214569 0.28215 -0.12016 -0.927315" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0674452 0.0242506 0.001" pos="0.110869 -0.470904 0.676508" quat="0.821182 0.473509 -0.0560701 0.313536" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0705437 0.0315401 0.001" pos="-0.272703 -0.898292 0.439828" quat="0.312479 0.506723 0.177799 -0.783566" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103887 0.0401384 0.001" pos="0.113427 -0.475494 0.701924" quat="0.0356958 -0.443296 0.207216 -0.871364" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0647738 0.0287917 0.001" pos="0.199766 -0.34913 0.59778" quat="0.797194 -0.17815 0.114926 0.565276" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0661491 0.0283428 0.001" pos="-0.275102 -0.87649 0.539508" quat="0.249911 0.0866774 0.430752 -0.862835" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0807416 -0.3079 0.3" quat="0.975059 0 0 -0.221948" material="board"/>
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
    <body name="avocado" pos="0.0292584 -0.3479 0.573255" quat="0.993894 0.110325 0.00163355 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220319 0.0220319 0.0234697" pos="0 0 -0.00611136" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161863 0.0161863 0.0215442" pos="0 0 0.00803685" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027581 -0.000617011 0.000903387 0.0489511" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000617011 0.000903387 0.0489511 -0.00246804 0.00361355 0.0703211" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00246804 0.00361355 0.0703211 -0.0055531 0.00813048 0.0916911" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0250168 -0.0697288 0.59241" xyaxes="-0.999884 -0.0152463 0 0.00104726 -0.0686813 0.997638" fovy="69.4"/>
  </worldbody>
</mujoco>
