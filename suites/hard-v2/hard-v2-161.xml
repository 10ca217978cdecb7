<mujoco model="hard-v2-161">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314833" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314833 0.0890555 -0.567937 0.525306" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0890555 -0.567937 0.525306 0.180465 -0.527803 0.639771" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.180465 -0.527803 0.639771 0.23904 -0.540276 0.74298" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.180465 -0.527803 0.639771 0.233867 -0.464135 0.714937" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0890555 -0.567937 0.525306 0.167092 -0.688522 0.61842" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.167092 -0.688522 0.61842 0.199764 -0.746532 0.72067" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.167092 -0.688522 0.61842 0.271408 -0.75816 0.642441" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.167092 -0.688522 0.61842 0.167994 -0.765228 0.6926" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0890555 -0.567937 0.525306 0.171684 -0.669575 0.648658" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.171684 -0.669575 0.648658 0.190103 -0.73775 0.730352" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.171684 -0.669575 0.648658 0.195299 -0.733251 0.745197" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.314833 0.00582455 -0.459957 0.494776" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.00582455 -0.459957 0.494776 0.0365587 -0.374569 0.565145" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0365587 -0.374569 0.565145 0.0194675 -0.319074 0.611681" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0365587 -0.374569 0.565145 0.0384305 -0.332054 0.632444" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0365587 -0.374569 0.565145 0.0895793 -0.339155 0.630932" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00582455 -0.459957 0.494776 0.0621529 -0.428433 0.596823" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0621529 -0.428433 0.596823 0.0856602 -0.369284 0.632907" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0621529 -0.428433 0.596823 0.0561219 -0.401782 0.684543" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.00582455 -0.459957 0.494776 0.0511118 -0.360932 0.588976" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0511118 -0.360932 0.588976 0.129722 -0.301372 0.646647" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0511118 -0.360932 0.588976 0.12875 -0.321356 0.66232" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.314833 -0.0258159 -0.573233 0.454613" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0258159 -0.573233 0.454613 -0.0139473 -0.656144 0.530385" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0139473 -0.656144 0.530385 -0.0474179 -0.720951 0.557662" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0139473 -0.656144 0.530385 -0.0247253 -0.723309 0.553784" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0139473 -0.656144 0.530385 -0.00459329 -0.683276 0.605873" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0258159 -0.573233 0.454613 -0.0625058 -0.540108 0.555068" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0625058 -0.540108 0.555068 -0.123861 -0.499393 0.596209" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.0625058 -0.540108 0.555068 -0.0678057 -0.545879 0.639105" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.0823966 -0.377496 0.627898 0.0032095 -0.346815 0.629193" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0763857 0.0249621 0.001" pos="0.188589 -0.820283 0.718146" quat="0.673556 0.0980372 0.114407 -0.723617" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0485295 0.0204393 0.001" pos="0.184871 -0.49549 0.735948" quat="0.514336 0.186146 -0.398549 0.736184" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0911478 0.0318014 0.001" pos="0.162639 -0.400798 0.750619" quat="0.41356 0.156474 -0.179525 0.878781" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.091344 0.0370022 0.001" pos="0.0168406 -0.396948 0.711533" quat="0.526332 -0.349384 -0.263985 -0.728846" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0556102 0.0193737 0.001" pos="-0.023178 -0.747646 0.590554" quat="0.607196 -0.097072 0.172607 -0.769478" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.120031 0.05 0.001" pos="0.340016 -0.411847 0.650547" quat="0.81291 -0.483982 0.107991 0.305412" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0820088 0.025064 0.001" pos="0.224918 -0.836099 0.658723" quat="0.870172 0.19025 0.103913 -0.442502" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115694 0.0400652 0.001" pos="0.0842544 -0.220137 0.563866" quat="0.855585 -0.0749981 0.138086 0.493237" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104333 0.0327183 0.001" pos="-0.00342356 -0.226063 0.541989" quat="0.63236 -0.0336729 0.413702 0.654093" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0635462 0.0202505 0.001" pos="-0.194372 -0.528635 0.577701" quat="0.22148 0.0457651 0.343602 -0.911477" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0929164 0.0352367 0.001" pos="0.175422 -0.510548 0.824924" quat="0.289923 0.348119 -0.302692 0.838532" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107448 0.0440176 0.001" pos="0.161054 -0.687416 0.835624" quat="0.200517 0.587565 0.0574362 0.781832" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0972096 0.0372482 0.001" pos="0.291492 -0.712265 0.756419" quat="0.976797 -0.101924 -0.181869 0.0490082" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.122122 0.044399 0.001" pos="0.208999 -0.639193 0.806619" quat="0.775348 0.0462465 -0.535702 0.331241" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0551293 0.0244409 0.001" pos="-0.0398041 -0.606365 0.600453" quat="0.794477 0.211473 -0.261322 -0.505762" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0645848 0.0206094 0.001" pos="-0.0514273 -0.472503 0.66521" quat="0.708731 0.317173 0.0497255 0.628194" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.109919 0.0368759 0.001" pos="0.356679 -0.484396 0.704378" quat="0.994815 -0.0436974 0.0459758 -0.0795008" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103854 0.0334512 0.001" pos="0.306358 -0.774473 0.743433" quat="0.839281 -0.0800423 -0.506471 -0.180797" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0425456 0.015 0.001" pos="0.24554 -0.714191 0.724067" quat="0.993581 0.0952861 -0.0600904 0.0102779" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107553 0.0387178 0.001" pos="0.0274387 -0.573062 0.631493" quat="0.807087 -0.0247703 -0.357075 0.469568" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.122696 0.0417154 0.001" pos="0.248573 -0.738027 0.800893" quat="0.83161 0.317839 -0.37298 0.261322" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0875368 0.0263345 0.001" pos="0.222301 -0.345194 0.641891" quat="0.757371 -0.61468 0.156516 -0.155113" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0945274 0.042127 0.001" pos="0.289659 -0.724751 0.698115" quat="0.977162 0.194567 -0.0381048 -0.0764608" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0984 0.0393487 0.001" pos="0.0486605 -0.238736 0.664118" quat="0.535155 0.182185 0.00737895 0.824842" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0579011 0.022099 0.001" pos="0.100256 -0.285439 0.58714" quat="0.819824 -0.0110577 0.209332 0.532866" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.086057 0.0377506 0.001" pos="0.00415763 -0.330465 0.607779" quat="0.410477 -0.0303574 -0.0361989 0.910646" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105741 0.039317 0.001" pos="0.0558102 -0.225278 0.652609" quat="0.581621 0.147904 0.0486948 0.798417" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.109913 0.0392002 0.001" pos="0.223901 -0.369724 0.630132" quat="0.934931 -0.274525 0.0759601 -0.211592" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0535237 0.0221261 0.001" pos="0.299489 -0.774612 0.702743" quat="0.837914 0.0528739 -0.532044 -0.109695" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0566947 0.0241325 0.001" pos="0.108841 -0.235566 0.665978" quat="0.594023 -0.0388228 -0.276254 0.754528" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0768456 0.0264713 0.001" pos="0.280974 -0.746535 0.740397" quat="0.960576 0.268307 -0.0657088 -0.0314348" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0662172 0.0265647 0.001" pos="0.258674 -0.796583 0.579373" quat="0.757541 0.109165 0.388709 -0.512953" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120512 0.0439731 0.001" pos="0.153565 -0.233829 0.574578" quat="0.650454 -0.559462 -0.111634 0.501447" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0788897 0.0256441 0.001" pos="0.134683 -0.265453 0.588304" quat="0.805339 0.266534 0.38811 0.360223" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101853 0.0387907 0.001" pos="0.25949 -0.553703 0.766459" quat="0.719943 -0.445339 -0.213898 -0.487446" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0471921 0.0172161 0.001" pos="-0.106434 -0.727469 0.539156" quat="0.0791986 0.138779 0.176674 -0.971213" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0652041 0.0196015 0.001" pos="-0.00725058 -0.608794 0.625071" quat="0.680834 0.205866 -0.242809 0.659642" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0663635 0.0212743 0.001" pos="0.165254 -0.711873 0.785692" quat="0.417891 0.336589 -0.330953 0.776238" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0969798 0.0291056 0.001" pos="0.0704838 -0.615881 0.65446" quat="0.911658 0.0640748 -0.213713 0.34511" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0542819 0.0206918 0.001" pos="-0.0405058 -0.632327 0.628083" quat="0.413548 0.295624 -0.121442 0.852547" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.049026 0.0152704 0.001" pos="0.245181 -0.766266 0.725678" quat="0.927104 -0.194146 0.185376 -0.261573" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0499875 0.0193661 0.001" pos="0.29306 -0.471359 0.695259" quat="0.86861 -0.483941 0.0996666 0.0371987" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0432334 0.0193216 0.001" pos="0.0695675 -0.299896 0.601275" quat="0.917912 -0.199805 -0.114435 0.32314" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.123993 0.0456685 0.001" pos="0.292029 -0.668178 0.788984" quat="0.906501 -0.100804 -0.301936 0.27736" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.109911 0.0398215 0.001" pos="0.0743 -0.817275 0.640542" quat="0.312617 0.168756 -0.160373 -0.920909" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0818183 0.0297545 0.001" pos="0.312019 -0.780004 0.727573" quat="0.842453 -0.000321857 -0.521814 -0.134103" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100947 0.038673 0.001" pos="-0.03627 -0.463612 0.695619" quat="0.241903 -0.184138 -0.022842 -0.952394" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.124093 0.05 0.001" pos="0.0715373 -0.676694 0.761688" quat="0.0620231 0.340361 -0.0845706 0.934428" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0786845 0.0340222 0.001" pos="0.0210365 -0.534179 0.657739" quat="0.934355 0.312046 -0.134475 0.107354" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.095427 0.0394436 0.001" pos="0.0981333 -0.753335 0.788797" quat="0.163757 -0.239835 -0.311696 -0.904715" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0974713 0.0368927 0.001" pos="0.114461 -0.275946 0.636972" quat="0.938371 -0.158186 -0.206717 0.227389" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.070561 0.0264328 0.001" pos="0.145824 -0.315702 0.575485" quat="0.933856 -0.169717 0.208101 0.236226" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0407933 0.0181503 0.001" pos="0.228129 -0.724263 0.676801" quat="0.948664 0.133514 0.0746053 -0.276849" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0704953 0.0283333 0.001" pos="0.16975 -0.369126 0.643668" quat="0.947776 -0.311369 -0.0679737 -0.0122028" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122092 0.0458838 0.001" pos="0.125555 -0.28878 0.534161" quat="0.813081 -0.015021 0.405351 0.417569" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0754814 0.0228598 0.001" pos="0.183005 -0.386983 0.692922" quat="0.787124 -0.424553 0.0260748 -0.446665" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0438456 0.015441 0.001" pos="0.202755 -0.419332 0.703736" quat="0.495408 0.235969 0.364462 0.752368" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0880939 0.0361298 0.001" pos="0.148496 -0.223017 0.638492" quat="0.754256 0.163902 0.277516 0.57203" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.122619 0.0412656 0.001" pos="0.0689918 -0.775837 0.539614" quat="0.843786 0.280171 -0.0851469 -0.449755" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0479056 0.0187508 0.001" pos="0.198899 -0.80127 0.693919" quat="0.690925 0.20642 -0.0208318 -0.692517" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0510172 0.0187841 0.001" pos="0.255188 -0.770917 0.582196" quat="0.799527 -0.0143234 0.50107 -0.330877" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0413273 0.0151822 0.001" pos="0.161973 -0.776818 0.628881" quat="0.623127 -0.249251 0.581761 -0.459501" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.121137 0.0474736 0.001" pos="0.239619 -0.400241 0.658017" quat="0.940936 0.147767 -0.0308011 -0.303077" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0939505 0.0347281 0.001" pos="0.133953 -0.700283 0.809047" quat="0.155968 0.480338 -0.020344 0.862865" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108883 0.0375546 0.001" pos="0.110954 -0.72789 0.608221" quat="0.971791 -0.14825 0.0180923 -0.182528" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0971984 0.0301799 0.001" pos="-0.0701182 -0.451647 0.664648" quat="0.736324 0.273638 -0.331532 0.522528" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0596501 0.0223246 0.001" pos="0.140513 -0.337602 0.59369" quat="0.927857 -0.0863956 0.257693 0.255366" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.080381 0.0242909 0.001" pos="-0.00092661 -0.779835 0.616558" quat="0.859316 0.0727323 -0.38692 -0.326464" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.058048 0.0231411 0.001" pos="0.119896 -0.395096 0.6818" quat="0.872758 -0.144571 -0.445645 -0.137086" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0491876 0.0154719 0.001" pos="0.0467607 -0.344223 0.655033" quat="0.812927 -0.0528306 -0.574035 -0.0827261" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0603109 0.0207194 0.001" pos="0.31723 -0.712227 0.655418" quat="0.959497 -0.119088 -0.147043 0.208717" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0662964 0.0208155 0.001" pos="0.00455881 -0.773772 0.499106" quat="0.822356 0.0124587 0.392981 -0.411268" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.114569 0.0359585 0.001" pos="-0.159976 -0.687021 0.547986" quat="0.0129982 0.0102045 -0.595551 0.803148" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.093154 0.0355908 0.001" pos="0.150671 -0.264263 0.582389" quat="0.884021 0.0306058 0.267093 0.382403" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0747718 0.0266428 0.001" pos="-0.0610622 -0.328932 0.65011" quat="0.122692 -0.190845 -0.306587 -0.924408" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0753267 0.025782 0.001" pos="0.00902557 -0.768714 0.58664" quat="0.671492 0.360939 -0.23515 -0.602931" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.117046 0.0437558 0.001" pos="0.0221434 -0.260918 0.713196" quat="0.479007 0.123295 -0.460594 0.737024" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0430777 0.0177561 0.001" pos="0.254936 -0.732974 0.726117" quat="0.950676 -0.283155 -0.101448 0.0758005" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0723915 0.0263945 0.001" pos="-0.111647 -0.675943 0.539145" quat="0.0020095 0.00102169 -0.627589 0.778542" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.071325 0.0255766 0.001" pos="0.126398 -0.783792 0.723116" quat="0.334738 0.0559009 -0.545355 -0.766429" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112384 0.0392896 0.001" pos="0.0067915 -0.644989 0.668072" quat="0.774357 0.439518 -0.326721 -0.316936" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0958002 0.0322933 0.001" pos="0.293459 -0.671296 0.675016" quat="0.941431 -0.154171 -0.257328 0.154017" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0534266 0.0164627 0.001" pos="0.125806 -0.253037 0.664762" quat="0.691295 -0.0243633 -0.0512041 0.720344" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103883 0.0373138 0.001" pos="0.179418 -0.654659 0.823724" quat="0.514394 0.435257 -0.207708 0.70909" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0598105 0.0262641 0.001" pos="0.225208 -0.759522 0.688617" quat="0.758598 -0.149167 -0.44049 -0.456341" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.068292 0.0276496 0.001" pos="-0.0089732 -0.44477 0.708099" quat="0.220951 -0.239214 0.158925 -0.932041" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106367 0.037557 0.001" pos="-0.0762193 -0.303192 0.655708" quat="0.159757 0.0495132 -0.386627 0.906943" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0812743 0.0254797 0.001" pos="0.257918 -0.437627 0.622621" quat="0.877837 0.0911135 0.333641 0.331339" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101247 0.04424 0.001" pos="0.0944877 -0.302898 0.742647" quat="0.232592 0.634552 -0.145843 0.722478" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0787035 0.0245 0.001" pos="0.261239 -0.672543 0.673137" quat="0.829502 0.451618 -0.167421 0.282733" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0641646 0.0232209 0.001" pos="0.0454834 -0.350925 0.694734" quat="0.386178 0.333268 -0.417861 0.751792" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.100872 0.0359541 0.001" pos="-0.0367135 -0.269508 0.529985" quat="0.407759 -0.237958 0.123604 0.872829" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.086497 0.0370113 0.001" pos="0.0676314 -0.30732 0.658489" quat="0.722539 0.165786 0.181902 0.646038" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0873298 0.0332837 0.001" pos="0.0696795 -0.23258 0.612604" quat="0.641028 -0.038203 -0.0216544 0.76626" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0504965 0.0204859 0.001" pos="0.17733 -0.708138 0.764617" quat="0.450083 0.384625 -0.239067 0.769634" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.12429 0.0415492 0.001" pos="0.217101 -0.645111 0.80585" quat="0.760976 -0.0533115 -0.510588 0.396703" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118581 0.036583 0.001" pos="0.24805 -0.877824 0.611" quat="0.616 0.306193 -0.180996 -0.702873" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.118809 0.0385743 0.001" pos="0.179475 -0.363005 0.681175" quat="0.975751 0.0204489 -0.108656 0.188908" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0820721 0.0257526 0.001" pos="0.181634 -0.3574 0.624489" quat="0.97188 0.223136 0.0561167 0.0500989" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116652 0.05 0.001" pos="0.16512 -0.311427 0.659754" quat="0.938438 -0.317202 -0.12997 0.0427106" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0440347 0.015 0.001" pos="0.116909 -0.744098 0.699707" quat="0.0443594 -0.260214 -0.0824885 -0.960998" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.111405 0.0418519 0.001" pos="0.186477 -0.682384 0.843929" quat="0.493857 0.491694 -0.235119 0.677541" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.058394 0.0225055 0.001" pos="0.207805 -0.689903 0.803086" quat="0.659643 0.387391 -0.24905 0.593948" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0654222 0.025781 0.001" pos="0.334602 -0.721191 0.618317" quat="0.911167 0.324839 0.206289 0.147306" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0916442 0.0332144 0.001" pos="0.0697123 -0.23735 0.624755" quat="0.65879 -0.0170724 -0.0272039 0.751641" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113086 0.0339738 0.001" pos="0.217214 -0.260303 0.562813" quat="0.744609 -0.536958 0.185605 0.350406" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0782343 0.0290096 0.001" pos="-0.111578 -0.626043 0.643373" quat="0.441787 -0.258541 0.302593 -0.804001" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.118481 0.0497649 0.001" pos="0.0895879 -0.210176 0.606193" quat="0.7137 0.0882881 0.182984 0.670339" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0570778 0.0243835 0.001" pos="0.0448454 -0.633635 0.606084" quat="0.864853 0.346035 -0.0919034 0.351914" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.11264 0.0481221 0.001" pos="0.0813779 -0.248201 0.754823" quat="0.489475 0.279865 -0.309141 0.765847" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0667302 0.0253791 0.001" pos="0.133557 -0.400308 0.706159" quat="0.977514 -0.126126 -0.168977 -0.00225506" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0545886 0.0196654 0.001" pos="0.202196 -0.770135 0.667629" quat="0.799933 -0.00417051 0.272205 -0.534784" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0505761 0.0173411 0.001" pos="-0.0225705 -0.329603 0.656384" quat="0.0343146 0.183595 -0.0811987 0.979041" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0529145 0.0193134 0.001" pos="0.291144 -0.490892 0.703322" quat="0.988212 -0.0918483 0.00771211 -0.122238" material="leaf"/>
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
    <body name="avocado" pos="-0.00375624 -0.335249 0.512215" quat="0.999077 0.0266387 0.0336876 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.01856 0.01856 0.0227197" pos="0 0 -0.00502277" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142446 0.0142446 0.0211371" pos="0 0 0.00660529" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0257424 -0.00010499 -0.000590031 0.0563717" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00010499 -0.000590031 0.0563717 -0.000419961 -0.00236013 0.087001" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000419961 -0.00236013 0.087001 -0.000944912 -0.00531028 0.11763" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.000531902 0.00172395 0.549846" xyaxes="-0.999476 -0.0323814 0 0.00561913 -0.173438 0.984829" fovy="69.4"/>
  </worldbody>
</mujoco>
