<mujoco model="hard-v2-016">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.267167" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.267167 -0.0454922 -0.450063 0.426207" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0454922 -0.450063 0.426207 -0.0336225 -0.35731 0.510932" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0336225 -0.35731 0.510932 -0.0138914 -0.27128 0.548435" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0336225 -0.35731 0.510932 -0.048962 -0.317277 0.585876" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0454922 -0.450063 0.426207 -0.109563 -0.444667 0.531242" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.109563 -0.444667 0.531242 -0.130006 -0.443928 0.602569" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.109563 -0.444667 0.531242 -0.156209 -0.413636 0.579956" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.109563 -0.444667 0.531242 -0.151001 -0.471664 0.605465" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.267167 -0.0866546 -0.612377 0.515164" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0866546 -0.612377 0.515164 -0.078994 -0.642202 0.713337" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.078994 -0.642202 0.713337 -0.101341 -0.622342 0.83005" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.078994 -0.642202 0.713337 -0.12937 -0.699083 0.837423" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.078994 -0.642202 0.713337 -0.0672641 -0.623906 0.865096" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0866546 -0.612377 0.515164 -0.209117 -0.702707 0.607664" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.209117 -0.702707 0.607664 -0.325887 -0.759251 0.656202" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.209117 -0.702707 0.607664 -0.271652 -0.710803 0.710342" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.209117 -0.702707 0.607664 -0.247503 -0.797612 0.692612" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0866546 -0.612377 0.515164 -0.124641 -0.619212 0.688304" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.124641 -0.619212 0.688304 -0.210691 -0.653811 0.783178" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.124641 -0.619212 0.688304 -0.202381 -0.648282 0.798029" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.267167 0.057187 -0.602751 0.508267" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.057187 -0.602751 0.508267 0.00841988 -0.661916 0.68025" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.00841988 -0.661916 0.68025 0.0341773 -0.685032 0.808699" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.00841988 -0.661916 0.68025 -0.00630457 -0.656135 0.811112" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.057187 -0.602751 0.508267 0.110477 -0.737018 0.597227" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.110477 -0.737018 0.597227 0.124389 -0.829596 0.639413" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.110477 -0.737018 0.597227 0.100546 -0.825922 0.680724" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.110477 -0.737018 0.597227 0.121942 -0.805591 0.696057" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.267167 0.105502 -0.468822 0.501042" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.105502 -0.468822 0.501042 0.115027 -0.356577 0.6496" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.115027 -0.356577 0.6496 0.121668 -0.270488 0.71013" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.115027 -0.356577 0.6496 0.169574 -0.313021 0.740632" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.115027 -0.356577 0.6496 0.168817 -0.301329 0.735395" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.105502 -0.468822 0.501042 0.233023 -0.487716 0.600936" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.233023 -0.487716 0.600936 0.342202 -0.487819 0.621793" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.233023 -0.487716 0.600936 0.267376 -0.491615 0.699922" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.105502 -0.468822 0.501042 0.12671 -0.414173 0.644639" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.12671 -0.414173 0.644639 0.115704 -0.390948 0.738886" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.12671 -0.414173 0.644639 0.116505 -0.36566 0.745527" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.114783 -0.359442 0.645808 -0.00435912 -0.336914 0.636426" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.115901 0.0407234 0.001" pos="-0.13049 -0.617711 0.8265" quat="0.159519 0.0143917 -0.28317 0.945601" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0857195 0.0282966 0.001" pos="-0.0579161 -0.397392 0.636799" quat="0.456999 -0.474039 -0.00760017 -0.752583" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.104231 0.0379314 0.001" pos="0.270921 -0.338903 0.693582" quat="0.993933 -0.00653128 0.0932066 -0.0580205" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0728861 0.0302044 0.001" pos="0.0871073 -0.799348 0.763412" quat="0.275102 0.589802 -0.0950263 0.753275" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0961564 0.0357311 0.001" pos="-0.154134 -0.303389 0.565916" quat="0.688405 -0.188233 -0.097911 0.693599" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.04324 0.0172273 0.001" pos="-0.164624 -0.689164 0.801688" quat="0.825813 0.0231434 -0.293614 -0.480924" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0579119 0.0201276 0.001" pos="0.187133 -0.372708 0.740969" quat="0.894838 -0.402615 -0.191058 -0.0257368" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118761 0.0381219 0.001" pos="-0.113089 -0.232819 0.509654" quat="0.477392 -0.0139655 0.242642 0.844409" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0850409 0.0310127 0.001" pos="-0.233026 -0.784443 0.765959" quat="0.782864 0.283157 -0.464369 -0.302172" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0958583 0.0301658 0.001" pos="0.0476802 -0.738253 0.728569" quat="0.0476463 0.433044 0.265034 0.860209" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.058559 0.0185305 0.001" pos="0.0449741 -0.351324 0.751592" quat="0.109752 0.029778 -0.18757 0.975646" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0656011 0.024254 0.001" pos="0.190613 -0.815019 0.65542" quat="0.953431 -0.206562 0.0766305 -0.205982" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0469022 0.0183281 0.001" pos="0.139284 -0.248073 0.746507" quat="0.474118 0.191484 0.152281 0.845787" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0701993 0.0265287 0.001" pos="0.25042 -0.304599 0.714495" quat="0.986089 0.125455 0.106499 -0.0234161" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0499851 0.015976 0.001" pos="-0.203516 -0.712672 0.802394" quat="0.678167 -0.157187 0.101365 -0.710709" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0872854 0.0273796 0.001" pos="-0.0450659 -0.481857 0.635017" quat="0.913766 -0.227756 -0.218072 -0.256133" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.122893 0.05 0.001" pos="0.1871 -0.309337 0.809608" quat="0.842585 0.188063 -0.500004 0.0684018" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.112224 0.0487213 0.001" pos="-0.140277 -0.734515 0.874651" quat="0.537451 -0.238813 0.0224853 -0.808461" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0831245 0.0349115 0.001" pos="0.224584 -0.407017 0.70576" quat="0.506867 0.29996 0.0494926 0.806635" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0557966 0.017496 0.001" pos="-0.232641 -0.852542 0.654512" quat="0.756096 -0.111168 0.372097 -0.526786" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0832415 0.026473 0.001" pos="-0.222375 -0.5843 0.851611" quat="0.643946 0.160838 -0.379947 0.644287" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0472894 0.0179386 0.001" pos="0.0462635 -0.620765 0.765933" quat="0.92425 -0.098365 -0.198913 0.310675" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.109912 0.0380193 0.001" pos="0.040064 -0.567905 0.855035" quat="0.952281 -0.174068 -0.101841 0.229105" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0603519 0.0219634 0.001" pos="-0.283974 -0.773885 0.754132" quat="0.382645 0.334031 -0.401614 0.762045" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0987121 0.0374504 0.001" pos="0.248962 -0.245823 0.695677" quat="0.923269 -0.00415179 0.206558 0.32387" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0509851 0.0179894 0.001" pos="0.167011 -0.385834 0.782894" quat="0.936483 -0.0755125 -0.287316 -0.186404" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0541302 0.0235732 0.001" pos="0.0615784 -0.621052 0.767139" quat="0.880785 0.108246 -0.109369 0.447816" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0839332 0.0363946 0.001" pos="-0.0745211 -0.373663 0.643161" quat="0.881169 -0.0241128 -0.257014 0.39611" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120781 0.0473591 0.001" pos="-0.10708 -0.495208 0.792823" quat="0.623748 0.240962 0.227471 0.707907" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.119861 0.0485331 0.001" pos="0.207139 -0.767534 0.715869" quat="0.887973 -0.286879 -0.3414 -0.112474" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0736133 0.0231157 0.001" pos="0.00494439 -0.253754 0.46803" quat="0.711143 -0.38531 0.212922 0.548157" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.123636 0.0374891 0.001" pos="-0.298477 -0.581576 0.752779" quat="0.284205 0.567874 0.548456 0.544006" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.100538 0.0401308 0.001" pos="0.00398253 -0.783635 0.700961" quat="0.198376 0.155651 -0.717635 0.649168" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0584659 0.0190902 0.001" pos="-0.0324974 -0.591918 0.783122" quat="0.932046 -0.0929988 -0.197154 0.289435" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0853449 0.0376036 0.001" pos="0.116992 -0.2412 0.686036" quat="0.621283 -0.135653 -0.17331 0.752043" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0559844 0.0195867 0.001" pos="0.110659 -0.265767 0.703181" quat="0.495489 0.176269 0.155909 0.83613" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0467979 0.0161473 0.001" pos="-0.134565 -0.574224 0.816222" quat="0.435354 0.144937 0.288965 0.840214" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0847208 0.0342775 0.001" pos="0.202162 -0.318751 0.753012" quat="0.939984 -0.20601 -0.12892 0.239519" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109494 0.04122 0.001" pos="0.018033 -0.461677 0.734757" quat="0.281748 -0.0967174 -0.197818 -0.93388" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0611481 0.0271526 0.001" pos="-0.246022 -0.707904 0.747135" quat="0.418845 0.223552 -0.0167725 -0.87995" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0886235 0.038783 0.001" pos="0.00176123 -0.374758 0.649362" quat="0.766203 -0.380194 -0.261695 -0.447103" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.12383 0.0405942 0.001" pos="-0.183624 -0.755433 0.69225" quat="0.584254 -0.0261156 0.142938 -0.798457" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0523704 0.0226755 0.001" pos="-0.115602 -0.32012 0.595355" quat="0.0138051 -0.0723416 0.102307 -0.992023" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0725224 0.026345 0.001" pos="0.0313291 -0.353107 0.751024" quat="0.0926643 0.0457723 -0.143111 0.984295" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0937458 0.0330284 0.001" pos="0.0906498 -0.238347 0.685814" quat="0.553043 -0.00961341 -0.0790974 0.829334" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.12118 0.0464527 0.001" pos="-0.381775 -0.648561 0.669502" quat="0.23846 -0.0851708 0.0668457 0.965098" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0529809 0.0167148 0.001" pos="-0.184357 -0.579238 0.760985" quat="0.564549 0.0792876 -0.324923 0.754601" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101295 0.0306049 0.001" pos="-0.169382 -0.576682 0.874266" quat="0.174649 0.194064 0.270115 0.926755" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0945185 0.0314347 0.001" pos="-0.196452 -0.584213 0.800829" quat="0.200671 -0.00698074 -0.0318392 0.979116" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0478148 0.0199105 0.001" pos="-0.00304235 -0.594763 0.824095" quat="0.688002 -0.22939 -0.34824 0.593937" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0700315 0.0273592 0.001" pos="-0.124112 -0.342997 0.614744" quat="0.767913 -0.314715 -0.417879 0.36965" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.103277 0.0436941 0.001" pos="-0.234861 -0.495181 0.595456" quat="0.221466 0.0149527 -0.0476484 -0.973889" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121226 0.05 0.001" pos="-0.225471 -0.561092 0.542796" quat="0.429069 -0.0166247 0.391084 -0.81405" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0480836 0.0168676 0.001" pos="0.193044 -0.363151 0.678538" quat="0.874758 0.451946 -0.062452 -0.163227" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0890815 0.0355379 0.001" pos="-0.133147 -0.546938 0.871733" quat="0.378485 0.213558 0.224854 0.872114" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0977829 0.0319535 0.001" pos="-0.349008 -0.774694 0.730466" quat="0.167093 0.121418 -0.483344 0.850715" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.046719 0.0207712 0.001" pos="0.153701 -0.397029 0.781687" quat="0.892853 -0.0362628 -0.347873 -0.283696" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0417966 0.0164784 0.001" pos="-0.0157231 -0.60681 0.854201" quat="0.981974 0.0420292 -0.0569768 0.175253" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.118215 0.0390094 0.001" pos="0.0129031 -0.871862 0.610616" quat="0.230651 0.222956 -0.554425 -0.767922" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100471 0.0408666 0.001" pos="0.138875 -0.260154 0.712341" quat="0.763125 -0.094123 0.0364415 0.63832" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.04372 0.0196398 0.001" pos="-0.124311 -0.568306 0.830728" quat="0.547855 -0.0653083 -0.1091 0.826854" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0802267 0.026651 0.001" pos="-0.402858 -0.708056 0.635814" quat="0.295289 -0.0485402 0.200306 0.932913" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.117031 0.0472293 0.001" pos="0.165031 -0.375407 0.839077" quat="0.686855 -0.190855 -0.482593 -0.508831" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109833 0.037741 0.001" pos="0.269666 -0.305128 0.67059" quat="0.927438 -0.338064 0.12019 0.105475" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0550973 0.0188107 0.001" pos="0.125404 -0.255848 0.766385" quat="0.368703 0.233224 -0.0306887 0.89929" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0781685 0.0268008 0.001" pos="-0.101134 -0.648009 0.910049" quat="0.785909 -0.184071 -0.547576 0.220512" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117679 0.0470584 0.001" pos="0.371161 -0.481868 0.50196" quat="0.831531 -0.27781 0.447539 0.176311" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0573671 0.020691 0.001" pos="0.13193 -0.454872 0.76141" quat="0.770447 -0.0810522 -0.274919 -0.56944" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0531194 0.0180088 0.001" pos="0.226243 -0.316351 0.70838" quat="0.937058 -0.33546 0.0966206 -0.0073421" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.10928 0.045119 0.001" pos="0.0531129 -0.278683 0.74972" quat="0.323645 0.27622 -0.11862 0.897154" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108381 0.0363984 0.001" pos="0.0540945 -0.757131 0.834461" quat="0.854671 0.074922 -0.240854 -0.453776" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.062898 0.020017 0.001" pos="0.187744 -0.255064 0.696096" quat="0.832496 0.0168128 0.20004 0.516383" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0997543 0.0387869 0.001" pos="0.268671 -0.290294 0.693096" quat="0.970705 -0.119236 0.153549 0.141197" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.112425 0.0473494 0.001" pos="0.39234 -0.392708 0.564457" quat="0.830516 -0.255448 0.108981 0.482817" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0747175 0.0237992 0.001" pos="-0.305406 -0.838496 0.65461" quat="0.378461 -0.594717 0.566135 -0.427282" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106977 0.0429098 0.001" pos="0.0552788 -0.709758 0.723854" quat="0.296146 0.413336 -0.120755 0.852566" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.100603 0.0406308 0.001" pos="0.282167 -0.31801 0.714902" quat="0.993358 -0.0148486 0.112332 -0.0200435" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0936792 0.0300468 0.001" pos="-0.156809 -0.343128 0.586865" quat="0.494414 0.299144 0.302923 0.75783" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0928811 0.0408872 0.001" pos="-0.202151 -0.554102 0.5644" quat="0.475101 0.0975311 0.118299 -0.866471" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10585 0.0407276 0.001" pos="0.153639 -0.903298 0.638987" quat="0.766226 0.226768 0.0477289 -0.59933" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0926008 0.0385385 0.001" pos="-0.157599 -0.344593 0.585256" quat="0.571113 -0.033066 -0.177465 0.800776" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0737891 0.022248 0.001" pos="-0.100768 -0.544199 0.864853" quat="0.455389 0.332006 0.364947 0.741084" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.100477 0.0328663 0.001" pos="-0.24721 -0.559481 0.833862" quat="0.492528 0.282756 -0.0164435 0.822919" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0616765 0.026277 0.001" pos="0.342662 -0.427402 0.587469" quat="0.783099 0.373732 0.378579 0.322117" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100313 0.0313484 0.001" pos="0.175283 -0.202004 0.716328" quat="0.698325 0.222865 0.313513 0.603641" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111313 0.0438963 0.001" pos="-0.185694 -0.598366 0.89033" quat="0.163185 0.0917008 -0.415958 0.88991" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0853656 0.0264548 0.001" pos="-0.217122 -0.562788 0.844036" quat="0.634027 -0.0686913 -0.47167 0.608949" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0546378 0.0200908 0.001" pos="0.0499488 -0.688207 0.836731" quat="0.94515 0.102912 -0.218559 -0.219846" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.113303 0.0383798 0.001" pos="-0.312198 -0.575783 0.774831" quat="0.308008 -0.0977605 -0.188721 0.927339" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0428816 0.015 0.001" pos="-0.237567 -0.730704 0.752679" quat="0.880861 -0.136102 -0.376055 -0.253266" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0882611 0.0368329 0.001" pos="-0.0470357 -0.537646 0.848357" quat="0.852866 -0.178031 -0.219335 0.439109" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0922102 0.0324585 0.001" pos="0.0887917 -0.24214 0.538384" quat="0.857304 -0.493879 -0.0275115 0.142674" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.120647 0.05 0.001" pos="0.193289 -0.590325 0.748839" quat="0.46771 -0.151403 -0.202285 -0.846998" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0580673 0.0248949 0.001" pos="0.00655968 -0.750946 0.813913" quat="0.565907 -0.00328268 -0.139837 -0.812517" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.11179 0.0437011 0.001" pos="0.109781 -0.630892 0.855412" quat="0.978417 0.022121 -0.176163 0.105723" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0905593 0.029225 0.001" pos="0.130748 -0.288776 0.730699" quat="0.740024 -0.134591 -0.128912 0.646245" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11492 0.0458455 0.001" pos="0.192335 -0.901665 0.649929" quat="0.807717 -0.349478 0.329094 -0.34228" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0788246 0.0263046 0.001" pos="0.0725401 -0.272006 0.788244" quat="-0.00818227 0.489143 0.0281219 0.871712" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0500277 0.0222065 0.001" pos="-0.330676 -0.788421 0.713695" quat="0.542656 -0.405353 -0.325 -0.659991" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.118752 0.0447224 0.001" pos="-0.100236 -0.747738 0.8371" quat="0.384373 0.0334248 -0.327744 -0.862394" material="leaf"/>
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
    <body name="avocado" pos="0.0304384 -0.335201 0.520453" quat="0.99377 -0.0754165 -0.082062 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213658 0.0213658 0.0258416" pos="0 0 -0.000479541" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0208659 0.0208659 0.0256905" pos="0 0 0.00063063" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0243211 -0.00171497 -0.00216754 0.0557176" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00171497 -0.00216754 0.0557176 -0.00685987 -0.00867016 0.087114" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00685987 -0.00867016 0.087114 -0.0154347 -0.0195079 0.11851" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0772991 0.0559704 0.464098" xyaxes="-0.99605 0.0887889 0 0.00853561 0.095754 0.995368" fovy="69.4"/>
  </worldbody>
</mujoco>
