<mujoco model="hard-v1-107">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.302625" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.302625 0.0752923 -0.494675 0.452067" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0752923 -0.494675 0.452067 0.0823738 -0.411985 0.53808" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0823738 -0.411985 0.53808 0.117463 -0.359382 0.57652" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0823738 -0.411985 0.53808 0.118087 -0.369694 0.588829" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0752923 -0.494675 0.452067 0.14027 -0.4337 0.508898" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.14027 -0.4337 0.508898 0.167272 -0.39914 0.561249" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.14027 -0.4337 0.508898 0.195799 -0.395217 0.527539" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0752923 -0.494675 0.452067 0.167779 -0.452449 0.493001" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.167779 -0.452449 0.493001 0.200616 -0.39528 0.517695" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.167779 -0.452449 0.493001 0.198971 -0.411095 0.554864" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.302625 -0.0803224 -0.469066 0.485385" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0803224 -0.469066 0.485385 -0.10138 -0.451314 0.606711" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.10138 -0.451314 0.606711 -0.119318 -0.39712 0.680741" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.10138 -0.451314 0.606711 -0.0938321 -0.405923 0.685959" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0803224 -0.469066 0.485385 -0.215149 -0.480007 0.571427" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.215149 -0.480007 0.571427 -0.32768 -0.470269 0.582367" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.215149 -0.480007 0.571427 -0.326471 -0.487718 0.608851" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.302625 0.0256159 -0.631052 0.498849" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0256159 -0.631052 0.498849 0.106216 -0.704967 0.612169" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.106216 -0.704967 0.612169 0.182556 -0.762274 0.663221" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.106216 -0.704967 0.612169 0.171085 -0.791034 0.656015" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.106216 -0.704967 0.612169 0.110472 -0.763362 0.701418" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0256159 -0.631052 0.498849 0.118886 -0.729459 0.619697" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.118886 -0.729459 0.619697 0.165645 -0.757833 0.73357" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.118886 -0.729459 0.619697 0.134639 -0.806082 0.725553" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.118886 -0.729459 0.619697 0.145534 -0.772838 0.721515" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0256159 -0.631052 0.498849 0.0024401 -0.665223 0.674957" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0024401 -0.665223 0.674957 -0.053787 -0.70527 0.783454" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0024401 -0.665223 0.674957 -0.00111667 -0.737451 0.764183" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.0956718 -0.416986 0.666644 0.0248699 -0.3639 0.624757" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0423602 0.0181945 0.001" pos="-0.0355274 -0.674236 0.828105" quat="0.621768 0.522082 -0.152868 0.563441" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.042512 0.015 0.001" pos="0.220857 -0.726677 0.65401" quat="0.877332 -0.421163 -0.0960387 0.209014" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0884845 0.0316769 0.001" pos="0.243534 -0.696576 0.72074" quat="0.91119 -0.297261 -0.128159 0.254841" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11267 0.049553 0.001" pos="-0.34163 -0.487515 0.67888" quat="0.0778381 -0.446516 -0.0503774 -0.889959" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0896032 0.0365644 0.001" pos="-0.309137 -0.554683 0.536222" quat="0.445862 0.150109 0.120305 -0.874186" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0849546 0.036107 0.001" pos="0.12689 -0.35111 0.577818" quat="0.319364 0.248343 0.186216 0.895352" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0587216 0.0188462 0.001" pos="0.0797774 -0.308218 0.601061" quat="0.460135 0.175843 0.140304 0.858877" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.122056 0.0366881 0.001" pos="0.294351 -0.429672 0.59171" quat="0.922939 0.200947 -0.326961 0.0300121" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0424979 0.0177682 0.001" pos="0.0635849 -0.786192 0.682254" quat="0.314866 -0.0216594 0.105463 -0.94301" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0644212 0.0230694 0.001" pos="-0.364569 -0.535485 0.583284" quat="0.455515 -0.00344378 -0.0187978 -0.890023" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0797958 0.0299928 0.001" pos="0.0319174 -0.80599 0.683032" quat="0.292334 -0.0684868 0.22703 -0.926449" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.045369 0.015 0.001" pos="-0.17367 -0.374361 0.669831" quat="0.20382 -0.0749639 0.0303305 0.975663" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0480588 0.015 0.001" pos="0.163863 -0.749712 0.732069" quat="0.959008 -0.0604114 -0.259501 0.0965082" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0546056 0.0212396 0.001" pos="0.176005 -0.786155 0.706964" quat="0.973813 -0.149789 -0.0147017 -0.170396" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0745296 0.0296837 0.001" pos="0.212678 -0.790717 0.589039" quat="0.879388 0.031293 0.380306 -0.284719" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105586 0.0330828 0.001" pos="0.227031 -0.392367 0.608636" quat="0.777931 0.598143 -0.192138 -0.0114409" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.116262 0.0403569 0.001" pos="0.243816 -0.34085 0.420976" quat="0.753234 -0.370121 0.309755 0.446878" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0749555 0.0236724 0.001" pos="0.18188 -0.322957 0.467592" quat="0.373766 -0.506119 -0.251018 0.735617" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0687985 0.0305347 0.001" pos="-0.0377099 -0.703152 0.831315" quat="0.41161 0.335018 -0.341941 0.775511" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.112261 0.0472084 0.001" pos="0.204813 -0.33784 0.412168" quat="0.743479 -0.147933 0.395679 0.518453" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0928961 0.0347066 0.001" pos="0.224356 -0.774916 0.773572" quat="0.816952 0.500949 -0.141654 0.248139" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0905389 0.0405154 0.001" pos="-0.137547 -0.462527 0.76357" quat="0.272817 -0.467407 0.0854572 -0.83654" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0826501 0.0339356 0.001" pos="0.0877781 -0.343896 0.665086" quat="0.19198 0.571136 -0.088296 0.793191" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0473393 0.0170884 0.001" pos="0.189443 -0.452658 0.593589" quat="0.469233 -0.513959 -0.149367 -0.702393" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0706813 0.021688 0.001" pos="-0.16978 -0.334628 0.650915" quat="0.325897 -0.315145 -0.283184 0.845152" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0420598 0.015 0.001" pos="0.246225 -0.421573 0.531832" quat="0.941609 0.235037 -0.0952428 -0.221494" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0550943 0.0190087 0.001" pos="0.242733 -0.372174 0.468099" quat="0.843509 -0.315656 0.288116 0.325335" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0814319 0.0352182 0.001" pos="-0.0904095 -0.73981 0.736608" quat="0.171239 0.0155115 -0.340576 -0.924362" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0439772 0.0181383 0.001" pos="-0.164891 -0.372588 0.656957" quat="0.303015 -0.0526284 0.24636 0.919086" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.123379 0.05 0.001" pos="0.00835061 -0.641393 0.885216" quat="0.790385 0.29052 -0.352912 0.407852" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.116358 0.0366932 0.001" pos="0.0329227 -0.77548 0.852786" quat="0.87234 -0.262821 -0.192731 -0.364421" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.104207 0.0457753 0.001" pos="0.205349 -0.863847 0.568082" quat="0.677278 0.430206 0.183825 -0.567825" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0456503 0.015 0.001" pos="-0.339555 -0.416951 0.57658" quat="0.532961 0.0218109 0.102424 0.839635" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.119287 0.0429675 0.001" pos="0.233314 -0.649055 0.769188" quat="0.800479 0.343636 0.0239061 0.490485" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0795059 0.0270153 0.001" pos="0.123186 -0.436608 0.641895" quat="0.789732 -0.0530186 -0.512174 -0.333453" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0523536 0.0233336 0.001" pos="0.195157 -0.727379 0.59759" quat="0.679531 0.678688 0.20589 -0.187695" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0527385 0.0172258 0.001" pos="0.197223 -0.809422 0.702015" quat="0.942396 0.084041 0.069234 -0.31628" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0697512 0.0232251 0.001" pos="0.240964 -0.802667 0.609493" quat="0.915054 0.273747 0.254712 -0.151196" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0501336 0.0185071 0.001" pos="0.0766325 -0.320832 0.604705" quat="0.450572 0.0673526 -0.413366 0.788401" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.103366 0.0398477 0.001" pos="0.290021 -0.471798 0.597186" quat="0.917112 0.220791 -0.256851 -0.210202" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0467136 0.0172263 0.001" pos="-0.168265 -0.418994 0.711308" quat="0.213013 -0.240956 -0.0971545 -0.941874" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0460994 0.015 0.001" pos="0.0583883 -0.764986 0.648522" quat="0.28258 -0.119287 0.391444 -0.867578" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0444158 0.016106 0.001" pos="0.168021 -0.796149 0.70982" quat="0.495848 -0.363069 -0.240805 -0.751218" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0533337 0.0176483 0.001" pos="0.111378 -0.388982 0.65404" quat="0.410512 -0.531403 -0.268074 -0.690816" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115242 0.048416 0.001" pos="0.103811 -0.288605 0.558766" quat="0.509315 -0.113034 -0.224146 0.823152" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0490714 0.0177476 0.001" pos="0.154216 -0.414327 0.59544" quat="0.236136 0.363019 -0.444969 0.783875" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0405498 0.015 0.001" pos="-0.335627 -0.452151 0.622231" quat="-0.133757 0.457788 0.585721 0.65534" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0654127 0.021667 0.001" pos="0.186525 -0.773132 0.721337" quat="0.756392 -0.333414 -0.51274 -0.231959" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.124681 0.05 0.001" pos="0.104399 -0.797582 0.706688" quat="0.897875 0.256954 -0.0264104 -0.356507" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0923013 0.0369124 0.001" pos="-0.0135643 -0.343879 0.659785" quat="0.894957 -0.279223 -0.0291917 0.346749" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0886442 0.0370591 0.001" pos="0.193376 -0.77287 0.742756" quat="0.820726 0.073824 -0.564974 0.0419877" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0614578 0.0189403 0.001" pos="-0.0808812 -0.770406 0.758642" quat="0.528257 -0.141874 0.415957 -0.726496" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.088877 0.0308456 0.001" pos="-0.188731 -0.427461 0.703338" quat="-0.0940458 -0.220157 0.4527 -0.858923" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0836453 0.0346229 0.001" pos="0.0989205 -0.842373 0.662705" quat="0.426817 0.394168 -0.531551 -0.616371" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0597475 0.0263175 0.001" pos="-0.0716913 -0.731362 0.76362" quat="0.0828997 -0.125098 -0.102098 -0.983389" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121448 0.0369517 0.001" pos="0.231761 -0.743095 0.760547" quat="0.970973 -0.040784 -0.225962 0.0669935" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10331 0.0329468 0.001" pos="0.0138453 -0.844479 0.716619" quat="0.748951 -0.0467307 0.301062 -0.58843" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0940218 0.0397972 0.001" pos="-0.0565314 -0.816883 0.719915" quat="0.490764 -0.0577278 0.417826 -0.762391" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0472621 0.0202526 0.001" pos="0.156406 -0.771224 0.646539" quat="0.939021 0.0717011 0.0413259 -0.333751" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0407638 0.015 0.001" pos="0.105058 -0.799922 0.659074" quat="0.590542 0.336591 -0.142576 -0.719472" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0862022 0.0356244 0.001" pos="0.142572 -0.84212 0.652687" quat="0.814122 -0.0100014 0.191765 -0.548026" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0979658 0.0384769 0.001" pos="0.107633 -0.867653 0.625925" quat="0.536836 0.135419 -0.0712202 -0.829697" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.085907 0.0289157 0.001" pos="0.232216 -0.685087 0.754824" quat="0.861779 0.29568 0.0184402 0.411789" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0799138 0.0275113 0.001" pos="0.161823 -0.852014 0.655999" quat="0.64484 -0.0394325 0.0778475 -0.75932" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0848658 0.0337322 0.001" pos="-0.338571 -0.575192 0.586661" quat="0.535971 0.00182418 0.109002 -0.837168" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0906796 0.039708 0.001" pos="0.0970754 -0.290517 0.529527" quat="0.694635 -0.0226096 0.212915 0.686759" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0996667 0.041209 0.001" pos="-0.298783 -0.385054 0.571016" quat="0.475363 0.0779409 0.21161 0.850398" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0941884 0.0304233 0.001" pos="0.293336 -0.419165 0.5537" quat="0.974897 -0.0951027 -0.189358 -0.0683665" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.105258 0.0404533 0.001" pos="0.278907 -0.481713 0.60394" quat="0.850936 -0.350703 -0.120845 -0.371904" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0816449 0.0330856 0.001" pos="0.250561 -0.756703 0.680921" quat="0.974108 0.102384 -0.151777 0.132648" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0944028 0.0400451 0.001" pos="0.152802 -0.703545 0.781681" quat="0.779038 -0.294862 -0.534863 0.141696" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.085929 0.0333519 0.001" pos="0.255447 -0.460928 0.538143" quat="0.961307 0.0921827 -0.124379 -0.227861" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103698 0.0319166 0.001" pos="-0.112154 -0.292379 0.656611" quat="0.628065 -0.168388 -0.00684397 0.759693" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101398 0.043151 0.001" pos="-0.189353 -0.313239 0.640648" quat="0.442629 -0.0568796 0.279863 0.850012" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0467482 0.0193755 0.001" pos="0.1971 -0.369967 0.509557" quat="0.700856 -0.300487 -0.0271387 0.646352" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110645 0.0393938 0.001" pos="0.145294 -0.865415 0.724541" quat="0.592996 -0.00846747 -0.401539 -0.69789" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0907405 0.0279036 0.001" pos="0.218225 -0.46609 0.622412" quat="0.851103 -0.161336 -0.283398 -0.411437" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.122462 0.05 0.001" pos="0.135959 -0.77955 0.763753" quat="0.509919 -0.494911 -0.354678 -0.607659" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0447944 0.015 0.001" pos="0.162699 -0.347236 0.536315" quat="0.645196 -0.286121 -0.0973513 0.701698" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.104604 0.0409137 0.001" pos="0.262093 -0.705656 0.695351" quat="0.965149 -0.187242 -0.029372 0.180459" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0918652 0.0412644 0.001" pos="0.0505343 -0.367092 0.640671" quat="0.233853 0.507743 -0.0802023 0.825274" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122689 0.040885 0.001" pos="0.251495 -0.301287 0.493833" quat="0.835254 -0.0443125 0.217574 0.503039" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.11497 0.0454876 0.001" pos="0.213642 -0.901697 0.686712" quat="0.896574 0.0091326 0.162465 -0.411919" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106487 0.0375053 0.001" pos="0.165354 -0.686245 0.766499" quat="0.799451 0.302151 -0.29193 0.429371" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.102084 0.0448594 0.001" pos="-0.395964 -0.420458 0.544495" quat="0.225174 -0.377199 -0.243379 0.864745" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0787099 0.029035 0.001" pos="0.123821 -0.758142 0.805341" quat="0.222781 0.626615 0.147963 0.732003" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0744053 0.0289217 0.001" pos="-0.0420629 -0.701528 0.835079" quat="0.252867 0.455046 -0.0326239 0.853187" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0537607 0.0196642 0.001" pos="0.110473 -0.299394 0.543646" quat="0.634561 -0.215651 0.128282 0.731006" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.107307 0.0386089 0.001" pos="-0.363144 -0.424239 0.670066" quat="0.0563269 0.476096 0.321383 0.816623" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0480127 0.015 0.001" pos="0.174646 -0.840739 0.695621" quat="0.788615 0.458703 -0.0610425 -0.40491" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0668151 0.0258103 0.001" pos="0.0696774 -0.364427 0.648094" quat="-0.0643716 0.49294 0.275981 0.822618" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.098654 0.035406 0.001" pos="0.291831 -0.426138 0.556748" quat="0.938464 -0.265862 -0.193088 -0.106391" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0729823 0.0242594 0.001" pos="0.149624 -0.838326 0.677163" quat="0.735216 -0.426564 0.391789 -0.35214" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116447 0.0377924 0.001" pos="0.156439 -0.901689 0.644383" quat="0.744798 0.215984 0.0659957 -0.62791" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0787338 0.0306691 0.001" pos="0.222528 -0.746552 0.701053" quat="0.857399 -0.37926 -0.345808 -0.0380217" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0763713 0.0322031 0.001" pos="0.0100903 -0.728961 0.844341" quat="0.893283 -0.227142 -0.315672 -0.225396" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124106 0.0408295 0.001" pos="0.19155 -0.34814 0.648255" quat="0.448188 0.516276 -0.262827 0.680814" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0765344 0.0325255 0.001" pos="-0.00805897 -0.38449 0.678015" quat="0.985441 0.0611228 -0.0133017 0.158089" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0694863 0.0273679 0.001" pos="-0.352661 -0.551505 0.657669" quat="0.372218 -0.454378 0.185474 -0.787778" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0458623 0.0206285 0.001" pos="0.136101 -0.771907 0.595453" quat="0.745498 0.161603 0.19751 -0.615716" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0812138 0.0304958 0.001" pos="0.16688 -0.346261 0.591504" quat="0.489789 0.301883 -0.332202 0.747405" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0648917 0.0259296 0.001" pos="0.238354 -0.464402 0.593192" quat="0.824161 -0.307705 -0.195239 -0.433541" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.110177 0.0441888 0.001" pos="0.135554 -0.723475 0.809547" quat="0.671248 0.256921 -0.415986 0.557111" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.121382 0.05 0.001" pos="0.0228501 -0.849555 0.654297" quat="0.371011 0.213876 -0.289499 -0.856036" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0543179 0.0170259 0.001" pos="-0.340178 -0.466286 0.66765" quat="0.125368 0.563547 0.085327 0.812045" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0859601 0.0377279 0.001" pos="0.155339 -0.827451 0.735361" quat="0.567591 -0.207485 -0.371867 -0.704631" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0455837 0.0201552 0.001" pos="0.186029 -0.702945 0.687873" quat="0.874916 0.305246 0.0317049 0.374621" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122987 0.0474999 0.001" pos="0.128663 -0.758014 0.76587" quat="0.976817 0.111245 -0.117588 -0.140094" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0576432 0.0198114 0.001" pos="0.145793 -0.332931 0.547129" quat="0.549649 0.260995 0.429823 0.667098" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0960599 0.0428274 0.001" pos="-0.344448 -0.532471 0.700121" quat="0.397684 -0.444484 -0.225949 -0.770213" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0601837 0.0248416 0.001" pos="0.159385 -0.749775 0.759151" quat="0.826085 0.0784743 -0.432197 0.353031" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.075412 0.0283752 0.001" pos="0.192574 -0.785073 0.68339" quat="0.95757 0.206522 -0.0588642 -0.192207" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.111074 0.0498513 0.001" pos="-0.00296946 -0.816908 0.812598" quat="0.821959 -0.161 -0.0338145 -0.545269" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.105934 0.0352998 0.001" pos="-0.364666 -0.47056 0.722305" quat="0.419097 0.407971 -0.490075 0.646331" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0660059 0.02924 0.001" pos="0.108841 -0.873845 0.694241" quat="0.516339 0.285583 -0.159708 -0.79141" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0939263 0.0395047 0.001" pos="0.100085 -0.405276 0.642735" quat="-0.00811932 -0.455963 0.0316435 -0.889399" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0808358 0.0315557 0.001" pos="0.1758 -0.403439 0.59199" quat="0.630187 0.297537 -0.518587 0.495381" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0651471 0.0201752 0.001" pos="0.147501 -0.762876 0.79182" quat="0.761731 0.00225298 -0.541675 0.355457" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0733626 0.0283375 0.001" pos="-0.281634 -0.408812 0.563657" quat="0.437235 0.18206 0.484187 0.735692" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.108532 0.0395976 0.001" pos="-0.118991 -0.757824 0.777183" quat="0.132921 -0.0610354 -0.238982 -0.959945" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0732635 0.0300886 0.001" pos="0.151701 -0.305649 0.516933" quat="0.821338 -0.170138 0.304721 0.451222" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0612179 0.0237451 0.001" pos="-0.374381 -0.484578 0.549656" quat="0.201656 -0.380843 0.379429 0.818735" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.097031 0.0303999 0.001" pos="-0.391617 -0.559608 0.560426" quat="0.462713 0.0232165 0.16797 -0.87014" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.100257 0.0397814 0.001" pos="0.268074 -0.358611 0.485307" quat="0.895742 -0.218437 0.137224 0.36208" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0684495 0.020763 0.001" pos="-0.0174471 -0.777195 0.805136" quat="0.83896 0.117818 -0.222589 -0.482409" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0856876 0.0272803 0.001" pos="-0.098233 -0.626149 0.82707" quat="0.52844 0.00618935 -0.401103 0.748217" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.120257 0.05 0.001" pos="-0.235426 -0.39383 0.617256" quat="0.158149 0.0153628 0.38389 0.909605" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0676161 0.0213025 0.001" pos="-0.00777553 -0.670371 0.836788" quat="0.84581 0.152826 -0.419459 0.292068" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0877365 0.0325638 0.001" pos="0.28607 -0.44281 0.539411" quat="0.863801 -0.439519 0.0552439 -0.240038" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0943328 0.0315494 0.001" pos="-0.149947 -0.698982 0.739961" quat="-0.0302433 0.10003 -0.345611 -0.932541" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0959332 -0.313218 0.3" quat="0.960787 0 0 -0.277287" material="board"/>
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
    <body name="avocado" pos="0.0140668 -0.353218 0.531415" quat="0.999562 0.0124646 0.026838 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217262 0.0217262 0.0270447" pos="0 0 -0.010263" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0140507 0.0140507 0.0238112" pos="0 0 0.0134965" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0353077 0.000641383 -0.000927338 0.0548796" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000641383 -0.000927338 0.0548796 0.00256553 -0.00370935 0.0744516" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00256553 -0.00370935 0.0744516 0.00577244 -0.00834604 0.0940235" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0522684 -0.0405311 0.564765" xyaxes="-0.99262 0.12127 0 -0.0127675 -0.104504 0.994442" fovy="69.4"/>
  </worldbody>
</mujoco>
