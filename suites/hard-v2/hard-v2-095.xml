<mujoco model="hard-v2-095">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.246388" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.246388 0.070716 -0.593405 0.435857" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.070716 -0.593405 0.435857 0.201229 -0.601207 0.534601" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.201229 -0.601207 0.534601 0.30925 -0.57947 0.560761" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.201229 -0.601207 0.534601 0.286923 -0.559463 0.610137" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.070716 -0.593405 0.435857 0.151076 -0.686131 0.489576" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.151076 -0.686131 0.489576 0.234883 -0.743997 0.497299" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.151076 -0.686131 0.489576 0.235059 -0.710954 0.517922" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.070716 -0.593405 0.435857 0.197748 -0.670427 0.502722" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.197748 -0.670427 0.502722 0.270947 -0.751832 0.525813" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.197748 -0.670427 0.502722 0.248997 -0.76374 0.527816" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.197748 -0.670427 0.502722 0.296485 -0.663802 0.56949" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.246388 0.0548086 -0.426125 0.470992" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0548086 -0.426125 0.470992 0.0263512 -0.383507 0.607563" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0263512 -0.383507 0.607563 0.01156 -0.385542 0.713945" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0263512 -0.383507 0.607563 -0.0242848 -0.367706 0.709223" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0548086 -0.426125 0.470992 0.0284088 -0.369619 0.621854" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0284088 -0.369619 0.621854 0.0495281 -0.273161 0.697349" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0284088 -0.369619 0.621854 0.0323695 -0.289965 0.694466" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0284088 -0.369619 0.621854 0.0030667 -0.371026 0.718256" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.246388 -0.0604856 -0.528369 0.484509" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0604856 -0.528369 0.484509 -0.0760814 -0.51318 0.646156" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0760814 -0.51318 0.646156 -0.0739274 -0.559394 0.76256" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0760814 -0.51318 0.646156 -0.0670299 -0.458444 0.753049" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0760814 -0.51318 0.646156 -0.085943 -0.462925 0.749709" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0604856 -0.528369 0.484509 -0.138532 -0.420303 0.622087" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.138532 -0.420303 0.622087 -0.242248 -0.359393 0.701422" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.138532 -0.420303 0.622087 -0.214465 -0.312688 0.665478" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.138532 -0.420303 0.622087 -0.189177 -0.310785 0.663744" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.0212699 -0.370015 0.64901 0.0173016 -0.375148 0.647892" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108403 0.0337281 0.001" pos="0.289569 -0.671255 0.621272" quat="0.843787 0.0942512 -0.469123 0.243031" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117681 0.0430741 0.001" pos="0.215927 -0.846877 0.437001" quat="0.620981 0.133467 0.385092 -0.669532" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0650131 0.0270602 0.001" pos="-0.108426 -0.390625 0.727699" quat="0.52377 -0.286652 -0.219739 0.771499" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117473 0.05 0.001" pos="0.0991216 -0.2938 0.73257" quat="0.88408 -0.183735 -0.27179 0.332828" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.062678 0.0214065 0.001" pos="-0.177835 -0.246747 0.684025" quat="0.844284 -0.151545 -0.224411 0.462449" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108256 0.0432631 0.001" pos="-0.179977 -0.206159 0.613959" quat="0.797378 -0.0639649 0.217226 0.559383" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0601073 0.0185302 0.001" pos="0.22385 -0.813016 0.506018" quat="0.560295 -0.406111 0.346737 -0.63318" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0893609 0.0350193 0.001" pos="-0.173733 -0.259582 0.734395" quat="0.804891 -0.0525732 -0.465626 0.364114" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0784298 0.035218 0.001" pos="-0.161025 -0.407862 0.741969" quat="0.313225 0.00891724 0.158895 0.936249" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0863171 0.0337549 0.001" pos="-0.0589283 -0.284449 0.724858" quat="0.0907241 0.210275 -0.00350954 0.973417" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0807174 0.0319331 0.001" pos="-0.176763 -0.231409 0.637679" quat="0.716047 0.412259 0.412366 0.383762" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.104256 0.0398386 0.001" pos="0.337831 -0.764318 0.623754" quat="0.821118 0.325867 -0.453906 0.116383" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0702171 0.0295752 0.001" pos="-0.178644 -0.248882 0.606133" quat="0.741884 -0.106818 0.37732 0.543901" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0484717 0.017675 0.001" pos="0.0170194 -0.422912 0.698766" quat="0.795635 -0.0265212 -0.363908 -0.483562" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.107184 0.036288 0.001" pos="-0.114439 -0.354151 0.709575" quat="0.492031 -0.368564 -0.321991 0.719992" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.116785 0.05 0.001" pos="0.330619 -0.566576 0.440342" quat="0.864159 0.156855 0.477939 0.014169" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0817339 0.0355179 0.001" pos="0.00643809 -0.396414 0.742452" quat="0.933197 0.094261 0.0924513 0.334231" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0474783 0.0162147 0.001" pos="0.242602 -0.7957 0.531493" quat="0.567738 -0.489474 0.0840101 -0.65653" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.123025 0.0399287 0.001" pos="0.296855 -0.791772 0.424645" quat="0.850584 -0.0190859 0.404774 -0.335114" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0746826 0.0328352 0.001" pos="0.107116 -0.313074 0.721525" quat="0.947288 -0.160257 -0.273188 -0.0482777" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0940515 0.036188 0.001" pos="0.342665 -0.689023 0.513625" quat="0.972085 0.205858 0.0290811 0.108756" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0553248 0.0220173 0.001" pos="0.272243 -0.737313 0.464367" quat="0.874025 -0.0211977 0.440593 -0.203736" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115012 0.0397517 0.001" pos="0.21155 -0.848396 0.619108" quat="0.496443 -0.330959 -0.186934 -0.780427" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0528918 0.0187362 0.001" pos="0.341905 -0.70232 0.538953" quat="0.912916 0.144639 0.178188 -0.337511" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.123558 0.0481412 0.001" pos="-0.150745 -0.321263 0.676832" quat="0.102489 -0.182077 -0.424576 0.880953" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0850841 0.0305688 0.001" pos="0.0808973 -0.214 0.650977" quat="0.861646 0.000765392 0.252539 0.440215" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0885815 0.0392638 0.001" pos="0.126308 -0.291673 0.725286" quat="0.976096 -0.0586375 -0.206195 0.0358056" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0902483 0.0384122 0.001" pos="-0.269536 -0.27211 0.585491" quat="-0.0245511 -0.487619 -0.433465 0.757451" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0510585 0.0206072 0.001" pos="-0.0835023 -0.395703 0.740557" quat="0.60613 -0.0890244 0.04005 0.789352" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0761881 0.0336394 0.001" pos="0.318024 -0.708429 0.509033" quat="0.924949 0.316777 0.00237012 0.21004" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111555 0.0367941 0.001" pos="-0.0484598 -0.448837 0.803903" quat="0.621294 0.466177 -0.0263368 0.629269" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.109469 0.0351061 0.001" pos="-0.308521 -0.314917 0.65687" quat="0.0155161 -0.0239364 -0.552955 0.832723" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108751 0.040167 0.001" pos="0.338766 -0.774163 0.611242" quat="0.930087 -0.0119949 -0.36302 -0.0548627" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.108495 0.0437416 0.001" pos="0.268919 -0.686046 0.625228" quat="0.733409 -0.394109 -0.527593 -0.168624" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0449993 0.0194194 0.001" pos="0.103275 -0.287417 0.687849" quat="0.94748 -0.303325 -0.089498 0.0476022" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.10547 0.0316776 0.001" pos="-0.0449973 -0.282568 0.723199" quat="0.506992 -0.0115012 -0.209511 0.836022" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0941182 0.0371711 0.001" pos="-0.333168 -0.412048 0.68065" quat="0.229683 0.100007 -0.0745799 -0.965237" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0624034 0.0189397 0.001" pos="0.0731048 -0.308371 0.755919" quat="0.8704 -0.0798009 -0.458895 -0.159532" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119885 0.0450328 0.001" pos="-0.326345 -0.330325 0.73873" quat="0.153264 -0.248572 -0.297433 -0.908986" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.109624 0.0488319 0.001" pos="0.345303 -0.466033 0.551882" quat="0.760695 0.394426 0.443517 0.262801" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0782359 0.032504 0.001" pos="-0.232477 -0.388045 0.581182" quat="0.151143 -0.24139 0.342501 0.89531" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0733516 0.0291853 0.001" pos="0.333916 -0.50969 0.518471" quat="0.798361 -0.220336 0.135652 0.543755" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0840738 0.0306265 0.001" pos="0.0686737 -0.29138 0.680223" quat="0.848232 0.0873057 -0.189953 0.486619" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0843484 0.0325401 0.001" pos="-0.18478 -0.269228 0.740389" quat="0.766502 0.140166 -0.442097 0.444274" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110959 0.0467633 0.001" pos="0.147836 -0.291575 0.769335" quat="0.944473 0.0532625 -0.322143 -0.0368478" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0776789 0.0250216 0.001" pos="0.0730169 -0.368318 0.710168" quat="0.861461 -0.332686 -0.373936 -0.0858891" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0973934 0.0319896 0.001" pos="-0.0542082 -0.280482 0.696744" quat="0.447994 0.0712661 0.0205718 0.890954" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0734866 0.0317817 0.001" pos="0.281663 -0.678165 0.650316" quat="0.33988 -0.59535 -0.258322 -0.680669" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0779924 0.0335169 0.001" pos="0.29079 -0.738157 0.609686" quat="0.73889 0.209196 -0.51171 -0.385268" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.096672 0.035215 0.001" pos="0.0230706 -0.343772 0.763456" quat="0.150172 -0.643169 -0.0712568 -0.747465" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0927688 0.0328113 0.001" pos="-0.098352 -0.361359 0.720692" quat="0.635649 -0.189009 -0.0540229 0.74653" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0650594 0.0209898 0.001" pos="0.279555 -0.753871 0.58638" quat="0.857373 -0.200505 -0.426379 -0.207149" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10289 0.0440437 0.001" pos="-0.0730613 -0.246909 0.690071" quat="0.232491 0.0316035 0.0380394 0.97134" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113248 0.0406684 0.001" pos="0.289518 -0.47066 0.530205" quat="0.702965 -0.401783 -0.221298 0.543542" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.109845 0.0417366 0.001" pos="-0.118634 -0.398781 0.716041" quat="0.112204 -0.00196968 0.0964133 -0.988995" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.115965 0.0452411 0.001" pos="-0.0541145 -0.2019 0.654489" quat="0.393947 0.123407 0.579507 0.702673" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0795037 0.028318 0.001" pos="-0.027101 -0.391939 0.738951" quat="0.897793 0.0420085 0.0425967 0.436334" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0666998 0.0279891 0.001" pos="-0.0309637 -0.626237 0.749879" quat="0.870047 -0.0811638 0.0943504 -0.476999" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0463137 0.015 0.001" pos="-0.119778 -0.41295 0.738885" quat="0.472223 -0.0330094 0.125964 0.871808" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0403471 0.0172362 0.001" pos="0.0894462 -0.300966 0.711544" quat="0.904423 0.295905 -0.303503 0.0484309" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114213 0.0386794 0.001" pos="0.0316282 -0.376164 0.73917" quat="0.924817 -0.162723 -0.00242854 0.343845" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0747939 0.0286063 0.001" pos="-0.12349 -0.498312 0.81037" quat="0.244468 -0.354753 0.00390552 -0.902425" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0529119 0.0169368 0.001" pos="0.0733326 -0.294855 0.752273" quat="0.823407 0.103519 -0.555731 -0.0494744" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0798494 0.0275521 0.001" pos="-0.282732 -0.302369 0.604397" quat="0.176436 -0.292078 0.246724 0.907021" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.107408 0.0404909 0.001" pos="0.0361369 -0.171552 0.630416" quat="0.611985 0.266037 0.623699 0.407061" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0433843 0.015 0.001" pos="-0.271433 -0.318669 0.656221" quat="0.0400614 0.0802836 -0.0702555 -0.993486" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0794252 0.0251242 0.001" pos="-0.0875701 -0.383337 0.703548" quat="0.635467 -0.0332844 0.118122 0.762313" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0927083 0.038679 0.001" pos="-0.0977525 -0.54287 0.801048" quat="0.554604 -0.247701 -0.323991 -0.72532" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0510274 0.0191106 0.001" pos="-0.22745 -0.377527 0.680948" quat="0.15884 -0.269322 -0.306381 -0.899092" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.108441 0.0331674 0.001" pos="0.376503 -0.712012 0.550086" quat="0.983432 -0.0869311 -0.123912 0.099752" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0793125 0.0349691 0.001" pos="0.211328 -0.840396 0.487819" quat="0.337187 0.431978 -0.346502 -0.761338" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0970796 0.0294008 0.001" pos="0.268334 -0.671706 0.607321" quat="0.790441 0.305972 -0.399028 0.349801" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0933847 0.0369343 0.001" pos="0.167597 -0.791508 0.435809" quat="0.561476 0.423393 -0.0777408 -0.70671" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0905961 0.0375541 0.001" pos="0.249309 -0.509868 0.692872" quat="0.418318 0.403897 -0.212401 0.785343" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0415496 0.0167977 0.001" pos="0.083953 -0.277005 0.686586" quat="0.963624 0.177618 0.03197 0.197124" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0559704 0.0198926 0.001" pos="-0.186501 -0.313762 0.591906" quat="0.250292 -0.559056 -0.172846 0.77132" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.117299 0.0435232 0.001" pos="0.37324 -0.751504 0.547762" quat="0.995975 0.0213998 -0.0867934 0.00648566" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0784494 0.0310703 0.001" pos="-0.218181 -0.299226 0.577614" quat="0.289623 -0.507577 -0.0674802 0.80866" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0895357 0.0355311 0.001" pos="0.372718 -0.62462 0.509648" quat="0.921371 0.125299 0.332174 0.15823" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0920355 0.0348916 0.001" pos="-0.111682 -0.255019 0.644438" quat="0.89234 -0.0333978 0.0246834 0.44945" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.10451 0.0457752 0.001" pos="0.234005 -0.845945 0.434941" quat="0.378361 0.594282 -0.31182 -0.637526" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0698185 0.0210709 0.001" pos="-0.143722 -0.348924 0.705267" quat="0.74948 0.284948 -0.275567 0.530233" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0449469 0.0158416 0.001" pos="-0.0737661 -0.340362 0.692067" quat="0.197467 -0.181832 -0.279217 0.921945" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103714 0.0407439 0.001" pos="0.0244997 -0.445035 0.789399" quat="0.972628 -0.138413 -0.179268 0.0519551" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117934 0.0416845 0.001" pos="0.248076 -0.747686 0.62702" quat="0.745786 -0.234481 -0.462259 -0.418495" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0434338 0.015 0.001" pos="-0.0905954 -0.411675 0.725831" quat="0.653398 -0.154693 -0.0126966 0.740932" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.114967 0.0438618 0.001" pos="-0.15739 -0.287328 0.770886" quat="0.756528 0.00104266 -0.598791 0.262896" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0831506 0.0312442 0.001" pos="-0.156916 -0.608817 0.763548" quat="0.276033 0.0408403 -0.276299 -0.919672" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0818864 0.0360308 0.001" pos="0.227061 -0.797514 0.504408" quat="0.671654 -0.388326 0.339393 -0.53188" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0947837 0.0307255 0.001" pos="0.305897 -0.686522 0.52363" quat="0.974475 0.00870071 -0.133394 0.180355" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0931954 0.0282264 0.001" pos="-0.147217 -0.503505 0.801856" quat="0.19299 -0.313225 -0.0222167 -0.929597" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114892 0.0457805 0.001" pos="0.216275 -0.849291 0.482241" quat="0.599527 0.0777768 0.138032 -0.784516" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0925846 0.0316688 0.001" pos="-0.113226 -0.428126 0.70558" quat="0.287483 -0.0632289 0.261097 -0.919339" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.107919 0.0457235 0.001" pos="0.00445303 -0.528928 0.821895" quat="0.832629 -0.314203 -0.198774 -0.41048" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0618328 0.0222028 0.001" pos="0.355413 -0.633523 0.589925" quat="0.861046 0.242923 -0.310919 -0.320808" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120378 0.05 0.001" pos="0.0588685 -0.410475 0.807118" quat="0.898015 -0.0261639 -0.397163 -0.187474" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110997 0.0447187 0.001" pos="0.132402 -0.386253 0.728929" quat="0.978772 -0.0534776 -0.197181 -0.016284" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0942596 0.0372383 0.001" pos="0.0185922 -0.450618 0.72933" quat="0.937226 -0.282147 -0.165303 0.121142" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0414661 0.015 0.001" pos="0.0401534 -0.431148 0.729544" quat="0.864109 -0.0657236 -0.141653 -0.478466" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120742 0.0389034 0.001" pos="0.304529 -0.644211 0.613553" quat="0.852876 0.16879 -0.342552 0.356048" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0991721 0.0432909 0.001" pos="0.00963462 -0.179508 0.64565" quat="0.478427 -0.310483 -0.0584778 0.819322" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0508327 0.0220037 0.001" pos="-0.0408605 -0.33636 0.672792" quat="0.234407 -0.130423 -0.512868 0.815481" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0589182 0.0202961 0.001" pos="-0.0517856 -0.509129 0.804648" quat="0.757117 -0.172885 -0.339875 -0.530443" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.104588 0.0342835 0.001" pos="0.320561 -0.800238 0.439229" quat="0.786578 -0.424865 0.445649 0.0467106" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0702398 0.0258752 0.001" pos="-0.012983 -0.260912 0.628428" quat="0.474741 -0.138694 0.155074 0.855182" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.116778 0.0473883 0.001" pos="-0.116648 -0.460481 0.713462" quat="0.360748 -0.118967 0.22229 -0.897939" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0549455 0.0186358 0.001" pos="0.309637 -0.753555 0.547639" quat="0.970888 0.175149 -0.160745 0.0293187" material="leaf"/>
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
    <body name="avocado" pos="0.00904455 -0.366745 0.563469" quat="0.999981 0.00352546 -0.00507941 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202463 0.0202463 0.0242199" pos="0 0 -0.00740128" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141604 0.0141604 0.021888" pos="0 0 0.00973319" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296212 0.00101273 -0.00086757 0.0478782" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00101273 -0.00086757 0.0478782 0.00405093 -0.00347028 0.0661353" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00405093 -0.00347028 0.0661353 0.00911459 -0.00780813 0.0843923" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0281761 0.0304981 0.553807" xyaxes="-0.994809 0.101759 0 -0.00267359 -0.0261374 0.999655" fovy="69.4"/>
  </worldbody>
</mujoco>
