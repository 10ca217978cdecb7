<mujoco model="hard-v1-152">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336241" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336241 0.13282 -0.558832 0.584264" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.13282 -0.558832 0.584264 0.222835 -0.492418 0.75225" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.222835 -0.492418 0.75225 0.299276 -0.491027 0.864694" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.222835 -0.492418 0.75225 0.317411 -0.474623 0.841914" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.13282 -0.558832 0.584264 0.163253 -0.510035 0.778066" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.163253 -0.510035 0.778066 0.162083 -0.518972 0.923872" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.163253 -0.510035 0.778066 0.222006 -0.528023 0.891668" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.163253 -0.510035 0.778066 0.227733 -0.544053 0.915337" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.13282 -0.558832 0.584264 0.199542 -0.46914 0.767022" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.199542 -0.46914 0.767022 0.206497 -0.408639 0.827222" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.199542 -0.46914 0.767022 0.255547 -0.430279 0.832565" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.199542 -0.46914 0.767022 0.272472 -0.448932 0.843777" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.336241 0.0485239 -0.464325 0.521924" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0485239 -0.464325 0.521924 0.0284862 -0.3918 0.620172" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0284862 -0.3918 0.620172 -0.00319356 -0.354706 0.706159" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0284862 -0.3918 0.620172 0.0238269 -0.369402 0.705445" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0485239 -0.464325 0.521924 0.138628 -0.409154 0.611726" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.138628 -0.409154 0.611726 0.203957 -0.408729 0.699884" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.138628 -0.409154 0.611726 0.200378 -0.342323 0.635171" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0485239 -0.464325 0.521924 0.0326381 -0.392461 0.62155" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0326381 -0.392461 0.62155 0.0578281 -0.33494 0.662338" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0326381 -0.392461 0.62155 0.060617 -0.321252 0.674969" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.336241 -0.079102 -0.521229 0.538873" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.079102 -0.521229 0.538873 -0.216431 -0.492468 0.609803" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.216431 -0.492468 0.609803 -0.328313 -0.467509 0.613444" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.216431 -0.492468 0.609803 -0.302345 -0.427836 0.657262" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.079102 -0.521229 0.538873 -0.107362 -0.43826 0.692015" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.107362 -0.43826 0.692015 -0.0992739 -0.427946 0.82038" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.107362 -0.43826 0.692015 -0.163352 -0.387612 0.773536" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.336241 -0.0763763 -0.633237 0.508382" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0763763 -0.633237 0.508382 -0.198551 -0.660608 0.630018" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.198551 -0.660608 0.630018 -0.294062 -0.623459 0.721367" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.198551 -0.660608 0.630018 -0.264726 -0.623011 0.746272" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.198551 -0.660608 0.630018 -0.258476 -0.650347 0.732815" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0763763 -0.633237 0.508382 -0.104397 -0.742151 0.639124" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.104397 -0.742151 0.639124 -0.176126 -0.81904 0.715655" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.104397 -0.742151 0.639124 -0.127698 -0.754975 0.764049" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.104397 -0.742151 0.639124 -0.167883 -0.759848 0.750205" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.336241 0.0420858 -0.607747 0.552071" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0420858 -0.607747 0.552071 0.133417 -0.681582 0.668882" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.133417 -0.681582 0.668882 0.1893 -0.672832 0.755205" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.133417 -0.681582 0.668882 0.159959 -0.762517 0.737975" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0420858 -0.607747 0.552071 0.137926 -0.673365 0.703444" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.137926 -0.673365 0.703444 0.166802 -0.774625 0.803688" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.137926 -0.673365 0.703444 0.176126 -0.748549 0.814335" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.0247018 -0.373608 0.689432 0.0081268 -0.373946 0.688616" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0606157 0.0212592 0.001" pos="0.0999178 -0.31312 0.608244" quat="0.905192 -0.0876682 0.278 0.309285" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0468417 0.0180338 0.001" pos="0.174635 -0.552315 0.93864" quat="0.206142 -0.305849 -0.268625 -0.889833" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0824343 0.033271 0.001" pos="-0.224828 -0.761084 0.768732" quat="0.0247082 -0.0308573 0.239136 -0.970181" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.115653 0.0420366 0.001" pos="0.249507 -0.834496 0.754883" quat="0.781245 0.430877 -0.0141363 -0.451443" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0595501 0.0199441 0.001" pos="-0.115288 -0.34467 0.805699" quat="0.872227 0.185503 -0.207074 0.402405" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124617 0.0453807 0.001" pos="0.0791615 -0.761919 0.844726" quat="-0.221463 -0.417233 0.478863 -0.739974" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0559361 0.0249696 0.001" pos="0.345125 -0.490979 0.810007" quat="0.983787 -0.0547372 0.170319 0.0125491" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0449403 0.0157049 0.001" pos="0.165788 -0.397272 0.739834" quat="0.0954284 0.486309 0.0270294 0.86814" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0555222 0.0239511 0.001" pos="0.335487 -0.455954 0.812927" quat="0.963581 0.135878 0.215243 -0.0819675" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0711175 0.0288487 0.001" pos="0.0547935 -0.295666 0.722607" quat="0.879839 -0.222712 -0.236345 0.34702" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0874869 0.0353806 0.001" pos="-0.367029 -0.482664 0.614867" quat="0.149324 0.152663 -0.119695 -0.969572" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.046293 0.0156087 0.001" pos="0.108879 -0.492497 0.92451" quat="0.224496 0.120714 -0.0689573 0.964507" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0427377 0.0164756 0.001" pos="0.300299 -0.475084 0.897056" quat="-0.0945595 -0.585551 0.135003 -0.793702" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0725976 0.0244482 0.001" pos="0.00832451 -0.28694 0.689489" quat="0.637453 -0.0301895 -0.0157821 0.769736" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104428 0.0346478 0.001" pos="0.253412 -0.44698 0.913803" quat="0.907261 -0.240294 -0.227867 0.259255" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0647957 0.0247605 0.001" pos="-0.0285376 -0.433279 0.68829" quat="0.427132 -0.189005 -0.132844 -0.874178" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105826 0.0444932 0.001" pos="-0.305066 -0.333316 0.589711" quat="0.634798 -0.194725 0.175771 0.726786" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106906 0.047589 0.001" pos="-0.122745 -0.300017 0.699365" quat="0.694002 -0.198292 -0.064003 0.689163" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0800914 0.0254532 0.001" pos="0.0101745 -0.245297 0.65105" quat="0.47265 -0.124205 0.0205104 0.872213" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120317 0.05 0.001" pos="0.13944 -0.446638 0.945731" quat="0.327769 0.404912 -0.00608853 0.853567" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0534791 0.021217 0.001" pos="0.23648 -0.761781 0.790918" quat="0.89621 -0.405911 0.14802 -0.100667" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106249 0.0389768 0.001" pos="0.188982 -0.654096 0.913522" quat="0.582285 -0.218257 0.132198 -0.771901" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.103751 0.044527 0.001" pos="0.176806 -0.274418 0.551114" quat="0.629167 -0.310151 0.165733 0.693173" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0622717 0.0210273 0.001" pos="0.261796 -0.441703 0.665552" quat="0.962195 -0.00667396 0.160029 -0.220288" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0949436 0.0289998 0.001" pos="-0.178264 -0.495954 0.84714" quat="0.314358 -0.212678 0.071095 -0.922438" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0710305 0.0293642 0.001" pos="0.321585 -0.442204 0.77604" quat="0.940508 0.216072 0.261066 0.0245541" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0419528 0.015 0.001" pos="-0.107498 -0.3738 0.81077" quat="0.568441 0.339584 0.269036 0.699412" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123157 0.05 0.001" pos="-0.280774 -0.73347 0.827689" quat="0.659802 -0.081133 -0.366535 -0.650946" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.078034 0.0270342 0.001" pos="0.0947166 -0.705446 0.828542" quat="-0.0923435 0.392782 0.290985 0.867481" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0454313 0.0178231 0.001" pos="0.246089 -0.665825 0.735768" quat="0.934701 -0.310168 0.136443 0.107299" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.101814 0.0448224 0.001" pos="0.207114 -0.733411 0.905284" quat="0.820049 -0.00837605 -0.532431 0.20968" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0484611 0.0186132 0.001" pos="0.29843 -0.500429 0.825691" quat="0.890006 0.213082 -0.091173 -0.392648" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.102612 0.0424197 0.001" pos="-0.189458 -0.551923 0.792752" quat="0.807665 -0.368344 -0.409885 0.20975" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0996155 0.0405552 0.001" pos="0.271964 -0.362135 0.558368" quat="0.941007 0.112191 0.317734 -0.0310556" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100522 0.0307162 0.001" pos="0.0749883 -0.275867 0.721555" quat="0.815547 0.389994 0.0508255 0.424504" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0723832 0.0279221 0.001" pos="0.281245 -0.610908 0.897935" quat="0.819482 0.36693 -0.0728947 -0.434163" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0401396 0.015915 0.001" pos="0.198621 -0.356936 0.678013" quat="0.786454 0.182473 0.0451791 0.588347" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0751869 0.0289176 0.001" pos="0.289296 -0.445664 0.922566" quat="0.350504 0.470402 -0.235962 0.77472" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106001 0.0434705 0.001" pos="0.297191 -0.621833 0.861517" quat="0.863593 0.30788 -0.0167599 -0.398918" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0687209 0.0219012 0.001" pos="0.186978 -0.768922 0.651151" quat="0.861857 -0.127775 0.356399 -0.337426" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0825382 0.0265012 0.001" pos="-0.217609 -0.748948 0.729663" quat="0.0188736 0.0235175 -0.335562 0.941535" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105567 0.0421239 0.001" pos="0.244204 -0.644839 0.890264" quat="0.77331 -0.0842966 0.0432298 -0.62691" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0509101 0.0189314 0.001" pos="0.262441 -0.509824 0.852568" quat="0.781681 -0.00208438 -0.335858 -0.525519" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0654394 0.027699 0.001" pos="0.14939 -0.823735 0.690773" quat="0.618314 0.260508 0.0980382 -0.734991" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0569077 0.0237179 0.001" pos="0.153112 -0.516366 0.904961" quat="0.0856807 0.395015 -0.102337 0.908927" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0795697 0.0311646 0.001" pos="0.0429788 -0.278607 0.697943" quat="0.756525 0.163841 0.13592 0.618346" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0685123 0.0261676 0.001" pos="0.324586 -0.427725 0.786346" quat="0.953586 -0.0342379 0.245764 0.17059" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0837391 0.0294527 0.001" pos="0.0156115 -0.238707 0.644797" quat="0.51954 -0.046659 0.220047 0.824306" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0946332 0.0357647 0.001" pos="0.360879 -0.570848 0.867931" quat="0.829586 0.136227 -0.233037 -0.488798" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0801907 0.0304025 0.001" pos="-0.195698 -0.824651 0.679934" quat="0.430616 0.0905049 0.0172014 -0.897821" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0978233 0.0348964 0.001" pos="-0.0555924 -0.452882 0.693585" quat="0.41161 0.079174 -0.602533 -0.679163" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0456139 0.0151239 0.001" pos="-0.122019 -0.826587 0.731386" quat="0.866591 -0.0381318 -0.374028 -0.32813" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101597 0.0320574 0.001" pos="-0.253399 -0.339913 0.692158" quat="0.77531 -0.147512 -0.350905 0.503984" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0953406 0.0329923 0.001" pos="0.309123 -0.539087 0.931081" quat="0.577633 -0.358863 -0.278008 -0.678431" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0624325 0.0235726 0.001" pos="0.259707 -0.362925 0.801082" quat="0.623991 -0.439191 -0.208645 0.611731" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.109189 0.0360977 0.001" pos="-0.0768471 -0.324218 0.821377" quat="0.825521 0.341129 -0.146628 0.425025" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0894211 0.0291648 0.001" pos="-0.230474 -0.528186 0.75508" quat="0.767792 0.2066 0.035181 0.605454" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.10662 0.0338029 0.001" pos="0.237469 -0.444066 0.95832" quat="0.20005 0.453741 0.0431042 0.867318" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0945318 0.0318077 0.001" pos="0.258722 -0.737715 0.750324" quat="0.918422 0.370808 -0.118224 0.0708924" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0450406 0.0195139 0.001" pos="-0.213212 -0.366264 0.747892" quat="0.234072 -0.171097 0.228582 0.929347" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.115771 0.0431508 0.001" pos="0.276144 -0.789109 0.749098" quat="0.956324 0.0834824 0.120013 -0.253126" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0614076 0.0205317 0.001" pos="-0.341307 -0.393057 0.60149" quat="0.260713 -0.420792 -0.00251445 0.868882" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.118997 0.0359229 0.001" pos="0.16259 -0.451403 0.984158" quat="0.327063 0.413915 0.0196333 0.849305" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0736147 0.0235553 0.001" pos="0.14203 -0.674587 0.842779" quat="0.617316 0.139607 -0.581494 0.511171" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0854671 0.0284713 0.001" pos="0.303628 -0.535554 0.815035" quat="0.897348 -0.104437 0.0203308 -0.428306" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.11483 0.0437312 0.001" pos="-0.288366 -0.364405 0.769676" quat="0.564693 0.484722 -0.227619 0.627977" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0540289 0.0207676 0.001" pos="-0.209411 -0.644519 0.7772" quat="0.905256 0.0412983 -0.416662 0.0721098" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0702778 0.0241021 0.001" pos="0.304926 -0.53104 0.871985" quat="0.986813 0.111258 0.113482 -0.0307189" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0704264 0.0295011 0.001" pos="0.000772071 -0.287321 0.725615" quat="0.124438 0.366392 0.239613 0.890425" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0408312 0.015 0.001" pos="0.257325 -0.500356 0.901738" quat="0.917849 -0.117834 -0.125055 0.357811" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.118797 0.0375728 0.001" pos="0.192515 -0.82488 0.702532" quat="0.768976 0.222544 0.0705943 -0.595119" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0495723 0.0166276 0.001" pos="0.0992058 -0.372565 0.679099" quat="0.951019 -0.0682737 -0.279351 -0.113424" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.093241 0.035437 0.001" pos="0.22953 -0.316966 0.774481" quat="0.777456 -0.0442709 0.281438 0.560709" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.108874 0.0350905 0.001" pos="0.0187257 -0.395751 0.839982" quat="0.977444 0.14454 -0.0599775 0.141822" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.044648 0.0154347 0.001" pos="0.214016 -0.581304 0.86115" quat="0.741905 -0.17742 0.109235 -0.637313" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.063193 0.0206209 0.001" pos="0.359455 -0.484808 0.819057" quat="0.915867 -0.361181 0.142965 0.101477" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.098143 0.0323122 0.001" pos="-0.364498 -0.667964 0.700607" quat="0.132769 0.0689997 0.51651 -0.843107" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0743539 0.0250713 0.001" pos="0.172052 -0.598842 0.958718" quat="0.402206 -0.163262 -0.252528 -0.864757" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0859945 0.0272296 0.001" pos="0.256239 -0.539941 0.863801" quat="0.752529 -0.163563 -0.246377 -0.588427" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0804274 0.0346973 0.001" pos="0.0742741 -0.542008 0.848326" quat="0.150949 -0.114417 0.029898 -0.981442" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.053933 0.0239137 0.001" pos="-0.304759 -0.555579 0.715927" quat="0.645572 0.0751624 0.147912 0.745459" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0893898 0.0281511 0.001" pos="-0.173606 -0.2878 0.744733" quat="0.671287 -0.0161218 0.188307 0.716697" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0585082 0.0177896 0.001" pos="0.235301 -0.770529 0.782091" quat="0.939598 -0.22745 0.178644 -0.183056" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.094423 0.0292438 0.001" pos="0.0584733 -0.494588 0.863616" quat="0.0876593 0.125215 0.00277312 0.988246" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117309 0.035573 0.001" pos="0.255192 -0.338845 0.747018" quat="0.786743 -0.348958 -0.48579 -0.152551" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0653811 0.0247524 0.001" pos="0.0704618 -0.44496 0.668732" quat="0.786577 -0.381297 -0.0825112 -0.478646" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.120901 0.05 0.001" pos="-0.19776 -0.316739 0.664725" quat="0.357331 -0.349355 -0.206092 0.841304" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0902741 0.039797 0.001" pos="0.320108 -0.59104 0.890112" quat="0.706553 -0.315787 0.108033 -0.624011" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0960026 0.036782 0.001" pos="0.0600762 -0.781653 0.693886" quat="0.362121 -0.0438527 0.0644965 -0.928862" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103868 0.0359473 0.001" pos="-0.10537 -0.842944 0.799575" quat="0.856123 -0.00767572 -0.299999 -0.420708" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0857145 0.0314765 0.001" pos="0.213675 -0.48637 0.903108" quat="0.417608 -0.436948 -0.355657 -0.712873" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117948 0.0433807 0.001" pos="0.144096 -0.639692 0.923185" quat="0.468617 -0.193142 -0.0325592 -0.861414" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0474506 0.0203143 0.001" pos="0.222074 -0.510165 0.919605" quat="0.978932 -0.143819 -0.138919 0.0413436" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0984302 0.0321716 0.001" pos="-0.395996 -0.518848 0.675067" quat="0.265919 -0.262211 -0.122389 -0.91954" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109905 0.0362852 0.001" pos="0.0705739 -0.432185 0.755956" quat="0.846704 -0.111509 -0.403621 -0.328252" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0698577 0.0260371 0.001" pos="0.248379 -0.770921 0.824608" quat="0.961766 -0.239987 -0.13086 -0.0169624" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0905342 0.0312748 0.001" pos="0.259224 -0.818756 0.778232" quat="0.955873 -0.15552 0.157589 -0.193096" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.114673 0.0486721 0.001" pos="-0.2289 -0.349654 0.59252" quat="0.630295 -0.376645 -0.204637 0.647295" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.122274 0.0384763 0.001" pos="-0.317992 -0.490337 0.703662" quat="0.59235 0.234253 0.365779 0.678566" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0835626 0.0263139 0.001" pos="0.340826 -0.428772 0.780928" quat="0.955781 0.0826444 0.261684 0.105706" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.101768 -0.328154 0.3" quat="0.975591 0 0 -0.219593" material="board"/>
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
    <body name="avocado" pos="0.00823158 -0.368154 0.590179" quat="0.998462 0.0356371 0.0424682 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221896 0.0221896 0.0299541" pos="0 0 -0.00361874" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019118 0.019118 0.028814" pos="0 0 0.00475889" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315729 -0.000941101 0.000136368 0.0537935" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000941101 0.000136368 0.0537935 -0.00376441 0.000545472 0.0760141" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00376441 0.000545472 0.0760141 -0.00846991 0.00122731 0.0982347" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0168036 -0.065296 0.609094" xyaxes="-0.9996 0.0282925 0 -0.00176289 -0.0622844 0.998057" fovy="69.4"/>
  </worldbody>
</mujoco>
