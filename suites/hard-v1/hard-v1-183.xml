<mujoco model="hard-v1-183">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.292169" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.292169 -0.0629956 -0.496554 0.473914" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0629956 -0.496554 0.473914 -0.0945758 -0.421536 0.56698" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0945758 -0.421536 0.56698 -0.15406 -0.369434 0.609767" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0945758 -0.421536 0.56698 -0.115797 -0.343322 0.610238" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0945758 -0.421536 0.56698 -0.0889623 -0.360958 0.625102" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0629956 -0.496554 0.473914 -0.147454 -0.442252 0.536464" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.147454 -0.442252 0.536464 -0.232136 -0.432208 0.56042" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.147454 -0.442252 0.536464 -0.210298 -0.441356 0.576697" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.147454 -0.442252 0.536464 -0.201568 -0.42841 0.603278" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0629956 -0.496554 0.473914 -0.155511 -0.449383 0.550998" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.155511 -0.449383 0.550998 -0.206861 -0.384603 0.57745" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.155511 -0.449383 0.550998 -0.198285 -0.424827 0.628747" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.292169 -0.0570773 -0.622702 0.525531" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0570773 -0.622702 0.525531 -0.164656 -0.69188 0.643689" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.164656 -0.69188 0.643689 -0.25633 -0.731239 0.68123" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.164656 -0.69188 0.643689 -0.199431 -0.78805 0.730519" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0570773 -0.622702 0.525531 -0.127605 -0.628737 0.722199" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.127605 -0.628737 0.722199 -0.139867 -0.673149 0.858599" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.127605 -0.628737 0.722199 -0.21911 -0.584651 0.842154" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.127605 -0.628737 0.722199 -0.150563 -0.592479 0.846684" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0570773 -0.622702 0.525531 -0.0598882 -0.763779 0.662702" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0598882 -0.763779 0.662702 -0.0630858 -0.867977 0.723899" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0598882 -0.763779 0.662702 -0.106696 -0.821917 0.768934" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0598882 -0.763779 0.662702 -0.103174 -0.89835 0.72493" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.292169 0.0553157 -0.608184 0.470404" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0553157 -0.608184 0.470404 0.0397171 -0.660892 0.615147" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0397171 -0.660892 0.615147 0.0546037 -0.666089 0.708954" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0397171 -0.660892 0.615147 0.0704005 -0.662891 0.72993" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0397171 -0.660892 0.615147 0.0108476 -0.71461 0.709714" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0553157 -0.608184 0.470404 0.116464 -0.724754 0.537977" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.116464 -0.724754 0.537977 0.161145 -0.768514 0.610929" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.116464 -0.724754 0.537977 0.18209 -0.764993 0.606296" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.116464 -0.724754 0.537977 0.19417 -0.788672 0.560707" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.292169 0.161146 -0.5489 0.50778" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.161146 -0.5489 0.50778 0.243427 -0.51333 0.701052" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.243427 -0.51333 0.701052 0.25601 -0.496241 0.830494" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.243427 -0.51333 0.701052 0.328987 -0.454571 0.800358" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.243427 -0.51333 0.701052 0.284949 -0.539695 0.858169" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.161146 -0.5489 0.50778 0.256755 -0.50367 0.675384" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.256755 -0.50367 0.675384 0.367794 -0.49986 0.75134" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.256755 -0.50367 0.675384 0.354866 -0.449346 0.73721" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.256755 -0.50367 0.675384 0.329292 -0.531393 0.79636" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.161146 -0.5489 0.50778 0.243061 -0.504172 0.690963" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.243061 -0.504172 0.690963 0.337883 -0.458526 0.758678" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.243061 -0.504172 0.690963 0.254559 -0.423018 0.799673" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.243061 -0.504172 0.690963 0.33626 -0.445334 0.766633" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.292169 0.0349152 -0.452462 0.473889" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="0.0349152 -0.452462 0.473889 0.0361879 -0.434726 0.622252" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0361879 -0.434726 0.622252 -0.01213 -0.402177 0.715906" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.0361879 -0.434726 0.622252 0.00260037 -0.403309 0.724891" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="0.0361879 -0.434726 0.622252 -0.00920393 -0.406689 0.726648" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00848528" fromto="0.0349152 -0.452462 0.473889 0.0375269 -0.341008 0.56865" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="0.0375269 -0.341008 0.56865 0.0731446 -0.276771 0.617917" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.0375269 -0.341008 0.56865 0.0535807 -0.271418 0.588634" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.00489898" fromto="0.0375269 -0.341008 0.56865 0.071497 -0.278356 0.626798" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.003" fromto="0.0251184 -0.42727 0.643708 -0.0151106 -0.414824 0.618628" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0735564 0.0328298 0.001" pos="-0.0330999 -0.382125 0.688527" quat="0.805131 -0.410552 -0.314547 -0.290293" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0766891 0.0336556 0.001" pos="-0.159639 -0.313866 0.58901" quat="0.763943 0.356208 0.12931 0.522289" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0713426 0.0245432 0.001" pos="-0.0485208 -0.298187 0.638354" quat="0.920139 0.202711 -0.111411 0.315976" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.120594 0.05 0.001" pos="-0.0188398 -0.283124 0.555885" quat="0.89696 0.117839 0.185009 0.38386" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0936148 0.0310967 0.001" pos="0.0375344 -0.655685 0.796966" quat="0.773022 0.159023 -0.42924 0.439206" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0508648 0.0206227 0.001" pos="-0.00257995 -0.346424 0.683155" quat="0.676006 -0.0743257 -0.0281293 0.732598" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0694794 0.0301613 0.001" pos="-0.0783154 -0.380131 0.673136" quat="0.0582763 -0.219718 -0.555204 0.800048" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0504719 0.0209712 0.001" pos="-0.2133 -0.580658 0.840891" quat="0.0957332 0.0462081 0.365549 0.924702" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0634906 0.0193973 0.001" pos="-0.0477923 -0.950491 0.71617" quat="0.90116 -0.177503 0.1214 -0.376383" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.120325 0.0366195 0.001" pos="-0.312574 -0.623609 0.677953" quat="0.325939 0.137025 0.21029 0.911463" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110476 0.0376433 0.001" pos="0.22668 -0.670825 0.664078" quat="0.837219 0.162191 -0.247553 0.459865" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0500747 0.0213548 0.001" pos="0.397568 -0.482076 0.699718" quat="0.93734 -0.00986335 0.312107 0.154548" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0521981 0.0190041 0.001" pos="-0.117589 -0.899848 0.659737" quat="0.338797 0.433619 -0.0182344 -0.834781" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0679954 0.0283602 0.001" pos="0.358133 -0.531681 0.820236" quat="0.928788 -0.370412 0.00103151 0.0120841" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.049643 0.0163455 0.001" pos="-0.0256394 -0.466708 0.69179" quat="0.298423 -0.355775 0.39924 -0.790554" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0568001 0.0236526 0.001" pos="0.337451 -0.560964 0.759193" quat="0.668994 -0.381323 -0.0295952 -0.63731" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.116233 0.0435946 0.001" pos="0.0247168 -0.488542 0.801628" quat="0.448771 -0.644849 0.0573718 -0.616022" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0853709 0.0367231 0.001" pos="0.322202 -0.432425 0.787847" quat="0.831062 0.404257 0.129125 0.359498" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.123635 0.0428523 0.001" pos="0.191858 -0.261103 0.571626" quat="0.896153 -0.399784 0.0913674 0.169513" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.113036 0.0420105 0.001" pos="0.100493 -0.421921 0.757887" quat="0.812457 0.413545 -0.36816 0.182625" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.107148 0.0367692 0.001" pos="0.141404 -0.399657 0.827516" quat="0.14441 0.141995 -0.107445 0.973365" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0882785 0.03536 0.001" pos="0.271196 -0.742261 0.591816" quat="0.967085 0.053573 -0.165156 0.186013" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.122983 0.0377746 0.001" pos="-0.323364 -0.466233 0.599411" quat="0.147816 0.0368186 0.187796 -0.970323" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0514286 0.0206322 0.001" pos="0.207251 -0.734699 0.577057" quat="0.961415 0.245176 0.0597804 0.109526" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0758387 0.0318445 0.001" pos="0.0915192 -0.578712 0.706136" quat="0.81432 0.110562 -0.0334319 0.568807" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.106237 0.038744 0.001" pos="-0.171685 -0.308544 0.642937" quat="0.75648 -0.172019 -0.229849 0.587636" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0608944 0.021796 0.001" pos="-0.220307 -0.610202 0.829354" quat="0.0799539 -0.0418146 -0.265764 -0.959806" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0725694 0.0250778 0.001" pos="-0.0255097 -0.75557 0.75976" quat="0.843534 -0.22287 -0.488146 0.0221969" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119895 0.05 0.001" pos="-0.171318 -0.706009 0.916518" quat="0.645518 -0.0798562 -0.315516 -0.690926" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0881593 0.034819 0.001" pos="-0.0367442 -0.821379 0.844751" quat="0.850706 0.339629 -0.371528 0.151392" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.110135 0.0401431 0.001" pos="-0.00294765 -0.215362 0.502462" quat="0.499008 -0.22531 0.268127 0.792675" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.109096 0.0440797 0.001" pos="0.169562 -0.325018 0.568898" quat="0.99845 -0.0307958 0.0461529 0.00429496" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0564457 0.0232263 0.001" pos="-0.0463425 -0.850852 0.77896" quat="0.92876 -0.0218911 -0.213324 -0.302353" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0720307 0.0294291 0.001" pos="0.278454 -0.461634 0.893439" quat="0.64176 0.239404 -0.0839913 0.723723" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0623145 0.0192524 0.001" pos="-0.0311241 -0.33472 0.713241" quat="0.516107 -0.124639 -0.058181 0.845407" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0411073 0.015 0.001" pos="-0.143463 -0.416499 0.609429" quat="0.787466 0.339662 -0.34956 0.377272" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112678 0.0463631 0.001" pos="0.161592 -0.727144 0.693094" quat="0.920393 0.29576 -0.113157 -0.229342" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106738 0.0452934 0.001" pos="0.38913 -0.544176 0.768516" quat="0.932538 -0.0170355 -0.135197 -0.334373" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0672116 0.022636 0.001" pos="0.299422 -0.463903 0.879532" quat="0.663767 0.403914 0.0935445 0.622509" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.079064 0.0292168 0.001" pos="0.0464174 -0.298418 0.693742" quat="-0.241718 0.604449 0.287133 0.702687" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113281 0.0457852 0.001" pos="0.374582 -0.506077 0.763277" quat="0.997117 0.0208629 -0.0725783 0.00735928" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0736416 0.0279389 0.001" pos="0.330916 -0.504475 0.817577" quat="0.530138 -0.596897 -0.138731 -0.586021" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105422 0.0354854 0.001" pos="0.000495953 -0.564692 0.711541" quat="0.487954 0.215289 -0.0434557 0.844786" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.107231 0.0371494 0.001" pos="-0.0263473 -0.260266 0.603835" quat="0.900748 -0.23357 -0.064395 0.360487" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0837792 0.0287516 0.001" pos="0.094931 -0.746539 0.745157" quat="0.952631 0.0910582 -0.237948 -0.166081" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0504814 0.0204549 0.001" pos="-0.175699 -0.537098 0.808682" quat="0.660686 0.36957 0.218596 0.615734" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0912106 0.035313 0.001" pos="0.13254 -0.728508 0.703637" quat="0.388483 0.470785 -0.238332 0.755407" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.080878 0.03007 0.001" pos="-0.227611 -0.744204 0.802528" quat="0.256983 0.509999 -0.107598 0.813808" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0860504 0.0268925 0.001" pos="-0.0305313 -0.656274 0.72761" quat="0.0957143 0.25191 -0.242737 0.931911" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0413009 0.015 0.001" pos="-0.120365 -0.722083 0.843985" quat="0.784291 -0.218124 0.170894 -0.555072" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0569367 0.0240109 0.001" pos="-0.289473 -0.688108 0.720349" quat="0.348121 0.289642 -0.122169 0.883173" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.089736 0.0317369 0.001" pos="0.314669 -0.354668 0.786166" quat="0.636181 0.238213 0.302447 0.668621" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0628503 0.0240727 0.001" pos="-0.0854179 -0.398855 0.712838" quat="0.03899 -0.0948117 -0.124842 0.986866" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120957 0.0410063 0.001" pos="-0.216493 -0.759231 0.733417" quat="0.119892 0.0802334 0.294422 0.944724" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.091851 0.0301535 0.001" pos="-0.266394 -0.811581 0.621126" quat="0.515028 0.314029 -0.0109736 -0.797504" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.107415 0.0340657 0.001" pos="-0.244982 -0.355581 0.637496" quat="0.280532 0.512643 0.205455 0.78504" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0432232 0.0189704 0.001" pos="0.404302 -0.541803 0.734079" quat="0.848111 0.306959 0.0186272 -0.431436" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0844525 0.0356662 0.001" pos="-0.208136 -0.718654 0.79142" quat="0.307508 -0.182449 0.514453 -0.779416" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0857435 0.0358231 0.001" pos="-0.0158177 -0.715108 0.722436" quat="0.244694 -0.289904 0.137848 -0.91492" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.117021 0.0473036 0.001" pos="-0.293193 -0.530845 0.616316" quat="0.464012 -0.173286 -0.151025 -0.855486" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.104456 0.0363384 0.001" pos="0.142915 -0.87927 0.534431" quat="0.450413 0.463529 -0.464638 -0.605294" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0418759 0.0156316 0.001" pos="-0.0719259 -0.892819 0.676631" quat="0.646017 0.0178834 0.4899 -0.585098" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0749423 0.0281462 0.001" pos="-0.218352 -0.52395 0.5778" quat="0.56566 0.0114835 -0.180112 -0.804647" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0844826 0.0275443 0.001" pos="-0.287179 -0.781937 0.696947" quat="0.108982 0.0249275 0.264284 -0.957943" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.107848 0.0450733 0.001" pos="0.0295935 -0.641202 0.805131" quat="0.725057 0.217951 -0.392598 0.522165" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0832285 0.0262814 0.001" pos="-0.132365 -0.492414 0.650571" quat="0.811899 0.154708 -0.519428 -0.216979" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0892063 0.034745 0.001" pos="0.147854 -0.265364 0.571591" quat="0.864628 0.479689 0.112576 0.0982024" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0818064 0.0284386 0.001" pos="0.262033 -0.76365 0.504062" quat="0.763229 0.571823 0.28178 -0.105362" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.117873 0.0437416 0.001" pos="0.317346 -0.422935 0.884986" quat="0.396663 0.515427 -0.282528 0.705104" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0435285 0.015 0.001" pos="0.401245 -0.526087 0.714841" quat="0.928664 -0.0803692 0.292956 -0.212838" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.101908 0.0367801 0.001" pos="-0.206431 -0.746582 0.833517" quat="0.288825 0.609118 -0.124922 0.727977" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.078141 0.0243956 0.001" pos="0.391347 -0.466453 0.656598" quat="0.900459 0.286988 0.316493 -0.0815048" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0567661 0.0236905 0.001" pos="0.0135983 -0.259966 0.63282" quat="0.239554 0.45218 0.112642 0.851739" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0748882 0.0258411 0.001" pos="-0.207916 -0.35893 0.57816" quat="0.555627 0.189727 0.06664 0.806747" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.108297 0.0365681 0.001" pos="-0.321076 -0.806973 0.723692" quat="0.0786007 0.0228442 0.0631672 -0.994641" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0781509 0.033013 0.001" pos="0.0956294 -0.738353 0.719454" quat="0.949023 -0.107489 -0.176102 -0.238305" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.122421 0.05 0.001" pos="-0.324275 -0.545947 0.769343" quat="0.148041 -0.232603 -0.0814633 0.95778" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.118647 0.0406965 0.001" pos="-0.233259 -0.768567 0.852702" quat="0.3835 0.0594025 -0.0846253 -0.917735" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.061269 0.0254462 0.001" pos="0.0189046 -0.719217 0.718202" quat="0.411065 -0.26081 0.0610843 -0.871362" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.124021 0.0423724 0.001" pos="-0.152654 -0.759867 0.850985" quat="0.795083 0.142449 -0.563421 0.173518" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0525581 0.0196593 0.001" pos="0.366948 -0.502743 0.778779" quat="0.963169 0.0539017 -0.0291709 -0.261819" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105495 0.0451624 0.001" pos="0.231729 -0.792577 0.502011" quat="0.721664 -0.587577 0.365982 0.00337296" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.076513 0.0333007 0.001" pos="-0.0315698 -0.638208 0.70303" quat="0.0545796 0.253886 0.354254 0.898369" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.111876 0.0357083 0.001" pos="0.293636 -0.366672 0.784301" quat="0.450866 0.44604 0.140019 0.76037" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.090179 0.0368348 0.001" pos="0.114797 -0.244329 0.66953" quat="0.889385 -0.0179033 -0.435604 0.137563" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.115992 0.0418032 0.001" pos="0.40035 -0.59382 0.83924" quat="0.964322 -0.145422 0.0653087 -0.211355" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0745311 0.0252169 0.001" pos="0.332716 -0.528157 0.79724" quat="0.659963 -0.497083 -0.145197 -0.544312" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.112985 0.0400739 0.001" pos="0.14827 -0.202276 0.558257" quat="0.874777 0.18627 0.362032 0.262682" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0951392 0.0330849 0.001" pos="-0.29824 -0.453606 0.560554" quat="0.129477 0.164287 0.0976484 -0.97299" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0963483 0.0300457 0.001" pos="0.177948 -0.421028 0.8551" quat="0.382336 0.0602355 -0.154903 0.908953" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106458 0.0380106 0.001" pos="0.421589 -0.40872 0.737899" quat="0.939557 -0.0711993 0.248461 0.224569" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0911739 0.0329418 0.001" pos="-0.106333 -0.276384 0.533397" quat="0.716407 -0.12156 0.358581 0.586006" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.107535 0.0426387 0.001" pos="-0.261163 -0.504257 0.765807" quat="0.422391 -0.21265 -0.0309198 0.880573" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0472677 0.0200788 0.001" pos="0.0360798 -0.605919 0.684847" quat="0.582293 -0.173255 -0.49303 0.622768" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113381 0.0387983 0.001" pos="-0.144715 -0.464285 0.842978" quat="0.7157 0.102709 0.117852 0.680687" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0806206 0.0290463 0.001" pos="0.105836 -0.746151 0.719376" quat="0.876083 0.0193008 -0.0726962 -0.476257" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.117225 0.0405889 0.001" pos="0.223062 -0.302295 0.755885" quat="0.616755 0.0225171 0.295104 0.729396" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0960649 0.0294599 0.001" pos="-0.1294 -0.87666 0.812569" quat="0.128932 -0.42993 -0.17205 -0.87689" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0582712 0.0245805 0.001" pos="-0.161119 -0.613741 0.893685" quat="0.561297 0.19365 -0.206178 0.777776" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.114943 0.0362616 0.001" pos="-0.0309697 -0.182777 0.545286" quat="0.372936 -0.188631 -0.0122114 0.908399" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0729682 0.028357 0.001" pos="-0.00196771 -0.491835 0.718957" quat="0.602735 0.133565 -0.541529 -0.570629" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0593787 0.0241919 0.001" pos="0.355065 -0.400664 0.760262" quat="0.826321 -0.191266 0.146433 0.509085" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.067262 0.0215329 0.001" pos="-0.19903 -0.657432 0.862482" quat="0.613637 -0.280995 -0.237162 -0.698746" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.100529 0.0400425 0.001" pos="0.0170595 -0.500662 0.776532" quat="0.732817 0.0166462 -0.422511 -0.533091" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.111734 0.040543 0.001" pos="0.148763 -0.208272 0.542742" quat="0.828823 -0.333749 0.194934 0.404555" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0560265 0.0174519 0.001" pos="0.0421159 -0.41701 0.751724" quat="0.795065 0.425364 -0.407355 0.14491" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0779261 0.0348026 0.001" pos="0.118623 -0.250393 0.546626" quat="0.896264 -0.0855397 0.295807 0.319206" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0470509 0.0183557 0.001" pos="-0.20001 -0.352692 0.630224" quat="0.503052 0.549672 -0.130727 0.653995" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.105821 0.0336422 0.001" pos="-0.240957 -0.610516 0.832168" quat="0.100336 0.218274 0.379549 0.893438" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0530975 0.0159685 0.001" pos="0.369032 -0.438672 0.73271" quat="0.768581 -0.338198 -0.215759 0.49835" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.078157 0.0347032 0.001" pos="0.166198 -0.41555 0.791262" quat="0.16408 0.127866 0.0266998 0.97776" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0738929 0.0258998 0.001" pos="0.310784 -0.45903 0.79842" quat="0.313008 0.625722 -0.217398 0.680614" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.10397 0.0464079 0.001" pos="-0.0860156 -0.919271 0.710768" quat="0.700829 0.174847 -0.0345936 -0.690704" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0895635 0.0284227 0.001" pos="0.369268 -0.46276 0.839905" quat="0.753034 -0.0425268 -0.645245 -0.121619" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.117006 0.0374757 0.001" pos="0.366716 -0.559006 0.797125" quat="0.857878 0.454088 -0.198399 -0.135965" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0851572 0.0296604 0.001" pos="0.391985 -0.492142 0.819806" quat="0.820893 0.106956 -0.527257 -0.191558" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.108406 0.0440763 0.001" pos="-0.290531 -0.74717 0.643573" quat="0.11294 0.108902 -0.168736 -0.973095" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.11439 0.05 0.001" pos="-0.0231789 -0.186803 0.531225" quat="0.403406 -0.209727 0.0783627 0.887208" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0820301 0.0351608 0.001" pos="-0.00383229 -0.483412 0.779268" quat="0.664308 -0.159835 -0.257399 -0.683296" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0553377 0.0233592 0.001" pos="0.272583 -0.504413 0.793237" quat="0.804411 0.167114 -0.535052 -0.196762" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0749854 0.0229901 0.001" pos="0.186083 -0.859778 0.614106" quat="0.478357 -0.481057 0.107454 -0.726782" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0996993 0.0321521 0.001" pos="0.399918 -0.419422 0.685443" quat="0.892353 -0.0877027 0.155493 0.414531" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0884897 0.0346111 0.001" pos="-0.174565 -0.508137 0.895741" quat="0.829843 0.163028 -0.216126 0.487926" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0901206 0.0278326 0.001" pos="0.116188 -0.262582 0.660368" quat="0.876027 -0.223086 -0.426088 0.0354772" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.100341 0.0331057 0.001" pos="-0.0332378 -0.195483 0.588404" quat="0.351113 -0.0191096 -0.0480463 0.934904" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0444187 0.0170206 0.001" pos="-0.18238 -0.452786 0.653955" quat="0.615738 -0.531349 -0.232189 -0.533501" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0453237 0.0191526 0.001" pos="-0.112961 -0.83283 0.685156" quat="0.437096 0.167278 0.0620971 -0.881538" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0749591 0.0226159 0.001" pos="0.359705 -0.425624 0.720896" quat="0.601464 -0.687709 -0.0442266 0.404155" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.107623 0.0359243 0.001" pos="0.153118 -0.870972 0.568759" quat="0.692891 0.0977213 -0.041619 -0.713176" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0551897 0.0209357 0.001" pos="0.226946 -0.499238 0.857465" quat="0.182647 0.358452 0.218021 0.889168" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.109532 0.0356591 0.001" pos="0.442243 -0.505939 0.757914" quat="0.955787 0.253974 0.134969 0.0612497" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.113726 0.0376911 0.001" pos="-0.106364 -0.817962 0.812763" quat="0.90983 -0.176827 -0.319468 -0.197183" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0977061 0.0350638 0.001" pos="0.0113661 -0.292529 0.727209" quat="0.765999 -0.132217 -0.170007 0.605691" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0659878 0.0286897 0.001" pos="-0.216828 -0.680216 0.844628" quat="0.101623 -0.0387599 -0.206433 -0.972397" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0543243 0.0242283 0.001" pos="-0.153592 -0.409908 0.641452" quat="0.851624 0.110183 -0.448773 0.247383" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.115408 -0.346072 0.3" quat="0.956706 0 0 -0.291055" material="board"/>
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
    <body name="avocado" pos="-0.0054076 -0.386072 0.510832" quat="0.993246 0.0973851 -0.0630727 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178618 0.0178618 0.0239941" pos="0 0 -0.00686448" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.012759 0.012759 0.0218314" pos="0 0 0.00902727" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288586 0.000470398 -0.000803699 0.0564629" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000470398 -0.000803699 0.0564629 0.00188159 -0.0032148 0.0840673" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00188159 -0.0032148 0.0840673 0.00423358 -0.00723329 0.111672" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00949576 -0.0980775 0.503748" xyaxes="-0.998664 0.0516796 0 0.00126901 0.0245225 0.999698" fovy="69.4"/>
  </worldbody>
</mujoco>
