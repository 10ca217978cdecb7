<mujoco model="hard-v2-012">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.310459" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.310459 -0.0485839 -0.643695 0.493454" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0485839 -0.643695 0.493454 -0.166801 -0.673503 0.576168" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.166801 -0.673503 0.576168 -0.240142 -0.656619 0.639497" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.166801 -0.673503 0.576168 -0.22045 -0.674405 0.661728" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0485839 -0.643695 0.493454 -0.166224 -0.683277 0.567814" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.166224 -0.683277 0.567814 -0.227453 -0.704774 0.6593" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.166224 -0.683277 0.567814 -0.255834 -0.725636 0.57957" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.166224 -0.683277 0.567814 -0.255318 -0.718694 0.592523" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0485839 -0.643695 0.493454 -0.155633 -0.667525 0.58986" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.155633 -0.667525 0.58986 -0.217614 -0.710415 0.654952" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.155633 -0.667525 0.58986 -0.203911 -0.69804 0.682029" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.155633 -0.667525 0.58986 -0.255335 -0.711743 0.622217" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.310459 0.0962151 -0.52984 0.499205" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0962151 -0.52984 0.499205 0.164555 -0.574934 0.625231" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.164555 -0.574934 0.625231 0.240957 -0.63927 0.687383" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.164555 -0.574934 0.625231 0.230518 -0.604751 0.684317" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.164555 -0.574934 0.625231 0.231526 -0.56462 0.69311" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0962151 -0.52984 0.499205 0.146349 -0.58503 0.629598" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.146349 -0.58503 0.629598 0.164617 -0.57497 0.747576" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.146349 -0.58503 0.629598 0.145973 -0.593575 0.744486" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.310459 -0.0129606 -0.477411 0.463123" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0129606 -0.477411 0.463123 -0.0205795 -0.393651 0.524261" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0205795 -0.393651 0.524261 -0.0124603 -0.359758 0.584137" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0205795 -0.393651 0.524261 -0.0164527 -0.353829 0.588025" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0129606 -0.477411 0.463123 -0.0768836 -0.392232 0.525953" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0768836 -0.392232 0.525953 -0.112913 -0.320966 0.536392" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0768836 -0.392232 0.525953 -0.0885032 -0.330167 0.579809" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0129606 -0.477411 0.463123 -0.0476156 -0.393058 0.518189" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0476156 -0.393058 0.518189 -0.0938988 -0.359957 0.550752" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0476156 -0.393058 0.518189 -0.0395918 -0.335589 0.55066" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.164555 -0.574934 0.625231 0.0424196 -0.367023 0.618097" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105125 0.0393632 0.001" pos="-0.329399 -0.696759 0.576469" quat="0.157693 0.231072 -0.0179289 -0.959905" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0859753 0.0328598 0.001" pos="-0.279107 -0.739574 0.613732" quat="0.37939 -0.17929 0.418758 -0.805332" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11081 0.0485531 0.001" pos="-0.199291 -0.616459 0.738849" quat="0.627819 0.438385 -0.123736 0.631151" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119162 0.0456836 0.001" pos="-0.323171 -0.738408 0.639297" quat="0.208042 0.0600008 0.43387 -0.874572" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0635663 0.0260912 0.001" pos="-0.111067 -0.272527 0.598221" quat="0.622934 0.351703 -0.267119 0.645682" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0729388 0.0310438 0.001" pos="-0.316356 -0.654184 0.616457" quat="0.321309 0.0402853 0.169944 0.930729" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0955619 0.033333 0.001" pos="0.196083 -0.587712 0.779607" quat="0.24705 0.5904 -0.22671 0.734164" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0795435 0.0257324 0.001" pos="-0.234892 -0.773458 0.592301" quat="0.478319 0.282303 -0.0178303 -0.831384" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0522161 0.02091 0.001" pos="-0.258511 -0.660365 0.683964" quat="0.276227 0.0805546 0.147452 0.946291" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.101163 0.043522 0.001" pos="0.171569 -0.535777 0.777674" quat="0.292131 0.489124 -0.19673 0.797944" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0820956 0.0328529 0.001" pos="-0.280236 -0.785185 0.506864" quat="0.312169 0.526206 -0.118836 -0.782008" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0564009 0.0249631 0.001" pos="-0.26466 -0.758493 0.631204" quat="0.416679 -0.394012 -0.138719 -0.807397" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0569875 0.0179346 0.001" pos="-0.158061 -0.371959 0.520399" quat="0.186002 0.140545 0.505927 -0.830475" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0957118 0.0290476 0.001" pos="0.248127 -0.737798 0.639519" quat="0.559977 0.477017 -0.182406 -0.652387" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0415964 0.018062 0.001" pos="-0.185403 -0.73094 0.691342" quat="0.848979 -0.0268437 -0.447871 -0.279152" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124635 0.040157 0.001" pos="-0.203582 -0.632686 0.771488" quat="0.792047 -0.00266859 -0.600966 0.10721" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0556805 0.0210305 0.001" pos="-0.286287 -0.735273 0.634724" quat="0.186643 0.221272 -0.182485 -0.939629" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0817448 0.0344454 0.001" pos="0.303743 -0.560287 0.633839" quat="0.966759 -0.0359194 0.249573 0.0424202" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0740892 0.0225497 0.001" pos="0.317933 -0.617683 0.654619" quat="0.951988 -0.243861 0.130795 0.130935" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0867073 0.0360762 0.001" pos="0.0048597 -0.333017 0.59243" quat="0.958779 0.0902895 -0.200364 0.180126" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0756505 0.0294155 0.001" pos="-0.274484 -0.766341 0.523565" quat="0.410718 0.380174 0.11117 -0.821231" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0920896 0.0338059 0.001" pos="0.329 -0.586607 0.683826" quat="0.975083 -0.0495491 -0.0290381 0.214275" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0525811 0.0217105 0.001" pos="0.197048 -0.552102 0.739735" quat="0.936614 0.00602286 -0.155053 0.314129" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0687838 0.0266528 0.001" pos="-0.256025 -0.761904 0.682341" quat="0.556198 -0.36303 -0.208461 -0.717911" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0624046 0.0224311 0.001" pos="0.125453 -0.510928 0.724834" quat="0.528251 -0.0974688 -0.369528 0.758222" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.12276 0.0409548 0.001" pos="-0.142905 -0.22578 0.508244" quat="0.423132 -0.351436 -0.0768242 0.831595" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0504636 0.0156595 0.001" pos="0.161573 -0.529239 0.708358" quat="0.785483 -0.0272816 -0.223171 0.5766" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106416 0.0345329 0.001" pos="0.219502 -0.722621 0.690023" quat="0.657184 -0.222041 0.164939 -0.701144" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0614734 0.0249716 0.001" pos="-0.241386 -0.769859 0.527724" quat="0.596522 0.227089 0.249948 -0.728092" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0569346 0.0209872 0.001" pos="-0.301303 -0.680533 0.59122" quat="0.296545 -0.0271214 -0.394717 0.869209" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.040315 0.0174882 0.001" pos="-0.159951 -0.312338 0.564189" quat="0.121741 0.244934 -0.153535 0.949533" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.085458 0.0365222 0.001" pos="0.0516235 -0.619444 0.759169" quat="0.0342476 -0.170613 0.616555 -0.76784" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0506181 0.0171136 0.001" pos="-0.0787749 -0.367968 0.552938" quat="0.125642 0.175122 0.189263 0.95798" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0701228 0.0255373 0.001" pos="-0.260726 -0.714643 0.540885" quat="0.0851681 0.467296 -0.107624 -0.873383" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0629501 0.0195108 0.001" pos="-0.139279 -0.740345 0.640308" quat="0.699827 -0.460416 0.0412067 -0.544574" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0579901 0.0185627 0.001" pos="-0.00133208 -0.41754 0.611754" quat="0.780292 -0.0949616 -0.438311 -0.435902" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.111994 0.0390311 0.001" pos="-0.299141 -0.78377 0.496025" quat="0.532851 0.126544 0.548677 -0.631672" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0787022 0.0350044 0.001" pos="-0.146647 -0.293537 0.456144" quat="0.363619 -0.413774 0.263133 0.792044" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0645526 0.0201192 0.001" pos="-0.0416593 -0.309211 0.553017" quat="0.787633 -0.119898 -0.273076 0.539154" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0510897 0.0190525 0.001" pos="-0.261237 -0.716878 0.530162" quat="-0.0353011 0.46785 -0.234616 -0.851367" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0876722 0.0326508 0.001" pos="-0.263656 -0.73182 0.49722" quat="0.201318 0.454971 0.0573838 -0.865552" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105995 0.0476276 0.001" pos="-0.278774 -0.611816 0.658594" quat="0.306962 0.116277 0.153046 0.932111" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.102869 0.0391379 0.001" pos="-0.336175 -0.658687 0.56253" quat="0.244155 -0.22646 0.10667 0.93687" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0419248 0.0173126 0.001" pos="-0.254716 -0.629046 0.658752" quat="0.38234 -0.229879 -0.409957 0.795555" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.121721 0.05 0.001" pos="-0.228489 -0.829383 0.660849" quat="0.632812 -0.00533448 0.0998024 -0.767828" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0663657 0.0281946 0.001" pos="-0.263682 -0.72663 0.61761" quat="0.432093 -0.0566093 0.0978876 -0.894712" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0633989 0.0253343 0.001" pos="-0.252562 -0.700176 0.544161" quat="0.125267 0.43019 0.103325 -0.888014" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0662781 0.0228793 0.001" pos="-0.295649 -0.698236 0.631132" quat="0.297032 0.237002 -0.491549 0.78357" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.12361 0.0379639 0.001" pos="0.0903235 -0.288089 0.541793" quat="0.861269 -0.47629 -0.0558096 0.168077" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0527374 0.0166681 0.001" pos="0.267067 -0.611509 0.630784" quat="0.947246 -0.0650118 0.299123 -0.0949901" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0752654 0.0292695 0.001" pos="-0.00574641 -0.315192 0.56913" quat="0.961281 0.0630179 -0.0679136 0.25953" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0480802 0.0160924 0.001" pos="0.218714 -0.60306 0.73829" quat="0.454621 -0.478165 -0.0845814 -0.746675" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0482091 0.0157742 0.001" pos="0.139537 -0.633902 0.729809" quat="0.570402 -0.166351 -0.103141 -0.797704" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.073516 0.0225728 0.001" pos="-0.216549 -0.658564 0.722678" quat="0.73725 -0.2646 -0.582276 -0.217725" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10259 0.036414 0.001" pos="0.0604939 -0.616979 0.764268" quat="0.18648 -0.210729 -0.0572824 -0.957881" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.116204 0.0368523 0.001" pos="-0.316937 -0.640808 0.524036" quat="0.329351 -0.110377 0.384058 0.855479" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0941752 0.0318405 0.001" pos="-0.211731 -0.618193 0.737658" quat="0.791784 -0.0564996 -0.580677 0.180828" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117098 0.0413795 0.001" pos="-0.290821 -0.752758 0.560522" quat="0.165432 0.335805 -0.20198 -0.905026" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.059284 0.0233615 0.001" pos="0.236212 -0.566245 0.741216" quat="0.955194 -0.286172 -0.0545816 0.0522647" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.101528 0.0355165 0.001" pos="-0.23943 -0.815417 0.60168" quat="0.670995 -0.0654042 0.146871 -0.723821" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0440159 0.015 0.001" pos="-0.0479579 -0.331587 0.608943" quat="0.146401 0.638503 -0.118015 0.746293" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.09974 0.0366549 0.001" pos="0.248465 -0.709814 0.604699" quat="0.558994 0.568127 -0.108469 -0.594131" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0427025 0.015 0.001" pos="0.231417 -0.513649 0.670252" quat="0.813297 -0.108943 -0.0498994 0.569376" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0648282 0.0231292 0.001" pos="-0.267376 -0.61349 0.581912" quat="0.320611 -0.272254 -0.0547553 0.905587" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0436961 0.016215 0.001" pos="-0.0857816 -0.307006 0.537027" quat="0.333463 -0.0683285 0.0425334 0.939321" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0475886 0.0189099 0.001" pos="-0.15619 -0.642054 0.672263" quat="0.801268 -0.0392037 -0.485867 0.346938" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.051273 0.0199384 0.001" pos="-0.179064 -0.317103 0.535289" quat="0.0303085 0.00094467 0.304125 0.952149" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.090694 0.0334271 0.001" pos="-0.318115 -0.651643 0.572962" quat="-0.0916932 -0.271764 -0.41874 0.861623" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0910482 0.0307471 0.001" pos="-0.256065 -0.816668 0.615168" quat="0.651496 -0.0680315 -0.195467 -0.729875" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0417579 0.0163345 0.001" pos="0.197164 -0.522602 0.627099" quat="0.814421 0.218131 0.207716 0.495975" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0884071 0.0299859 0.001" pos="0.301411 -0.514315 0.640663" quat="0.896077 -0.271899 0.141496 0.321084" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0578989 0.0213427 0.001" pos="0.101121 -0.593256 0.778367" quat="0.210483 -0.142085 -0.412952 -0.874631" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.124278 0.05 0.001" pos="-0.113555 -0.304649 0.408639" quat="0.050665 -0.637952 -0.309247 0.703431" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0791308 0.026168 0.001" pos="-0.260177 -0.760801 0.499908" quat="0.403817 0.428688 0.165913 -0.790969" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0936997 0.0289693 0.001" pos="-0.114925 -0.366937 0.597606" quat="-0.042665 0.216381 0.407212 0.886305" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.108616 0.0376571 0.001" pos="-0.341714 -0.664538 0.526935" quat="0.253114 -0.251105 0.10099 0.928806" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120574 0.05 0.001" pos="-0.303501 -0.651853 0.522071" quat="0.0792243 -0.349967 -0.178378 0.916203" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.106943 0.0355411 0.001" pos="0.172269 -0.492622 0.755828" quat="0.567646 0.207408 -0.393028 0.693029" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0584388 0.0203942 0.001" pos="0.158427 -0.643404 0.773494" quat="0.667864 -0.108676 -0.146808 -0.721522" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0970531 0.0374778 0.001" pos="-0.300543 -0.657414 0.693901" quat="0.148771 0.427715 0.16542 0.876107" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0596702 0.0209925 0.001" pos="-0.230814 -0.633411 0.626275" quat="0.308089 0.0510821 -0.00839757 0.949948" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0922357 0.036458 0.001" pos="-0.318892 -0.668094 0.696748" quat="0.123052 0.434187 0.22393 0.863826" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.111515 0.0498976 0.001" pos="-0.323456 -0.682819 0.595835" quat="-0.0497651 0.149691 -0.510738 -0.84514" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0801589 0.0351523 0.001" pos="-0.0836036 -0.266119 0.502784" quat="0.471318 -0.215881 0.147954 0.842237" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0660793 0.0227365 0.001" pos="0.216536 -0.608588 0.758551" quat="0.513962 -0.390312 -0.256372 -0.719565" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.123685 0.05 0.001" pos="-0.323238 -0.616325 0.567099" quat="0.296349 0.15993 0.577864 0.74342" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0450494 0.0185161 0.001" pos="-0.234447 -0.675511 0.700825" quat="0.597719 0.0506919 -0.593517 0.536563" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.108255 0.035416 0.001" pos="-0.242031 -0.594352 0.698128" quat="0.618908 0.0978978 -0.254413 0.736643" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.102207 0.0368275 0.001" pos="-0.0687083 -0.370744 0.65043" quat="0.458462 0.540561 -0.424157 0.563646" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0765812 0.0269903 0.001" pos="-0.263805 -0.816203 0.568554" quat="0.554382 -0.386192 0.491358 -0.549622" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115592 0.04329 0.001" pos="-0.23354 -0.765851 0.467391" quat="0.313341 0.50574 -0.0229428 -0.803442" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0886848 0.0357353 0.001" pos="-0.0974253 -0.377685 0.648232" quat="0.0722385 -0.322966 0.147743 -0.932012" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0804906 0.0336277 0.001" pos="-0.218412 -0.775633 0.57706" quat="0.528021 0.166436 -0.12546 -0.823258" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0683041 0.0243642 0.001" pos="0.242152 -0.634926 0.770565" quat="0.414543 0.579077 -0.378307 0.591361" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0566803 0.0246443 0.001" pos="0.146628 -0.522581 0.725771" quat="0.639838 0.306955 0.0849411 0.699407" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.112555 0.0480829 0.001" pos="-0.305434 -0.612558 0.636641" quat="0.345592 0.0692413 -0.146892 0.924227" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0453878 0.0181525 0.001" pos="-0.21403 -0.723648 0.584319" quat="0.28137 0.377239 -0.218088 -0.854962" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.112737 0.0483263 0.001" pos="-0.334811 -0.624643 0.563602" quat="0.0723074 -0.31288 -0.205763 0.924413" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0731882 0.0242128 0.001" pos="-0.290917 -0.695502 0.512416" quat="-0.0309364 -0.418896 -0.329631 0.845525" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.109339 0.0331176 0.001" pos="-0.330738 -0.717471 0.494527" quat="-0.0779936 -0.428648 -0.166048 0.88465" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.109451 0.0416569 0.001" pos="0.201365 -0.613226 0.803636" quat="0.337666 -0.514593 -0.130541 -0.777261" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0488972 0.015 0.001" pos="-0.245916 -0.75586 0.621518" quat="0.35045 0.376049 -0.193112 -0.835751" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.101723 0.0427672 0.001" pos="0.26631 -0.453207 0.694256" quat="0.623695 -0.509908 -0.37969 0.45479" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0436255 0.0164329 0.001" pos="0.0907423 -0.579857 0.740427" quat="0.115558 0.122733 -0.0714662 0.983095" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0527285 0.0188983 0.001" pos="-0.253166 -0.657331 0.669653" quat="0.255313 0.0974109 0.250801 0.928669" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0875089 0.0302707 0.001" pos="0.228795 -0.538077 0.738367" quat="0.855679 -0.413783 -0.254771 0.178013" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11253 0.0425863 0.001" pos="0.0233132 -0.282145 0.586497" quat="0.94603 0.179666 -0.0314223 0.267882" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124454 0.05 0.001" pos="-0.307919 -0.593477 0.680184" quat="0.455653 -0.0164419 -0.20738 0.865507" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.107628 0.0456673 0.001" pos="0.323519 -0.610851 0.611021" quat="0.966714 -0.116647 0.222266 0.0495562" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.106886 0.0340726 0.001" pos="-0.287527 -0.80011 0.547051" quat="0.401723 0.437673 -0.112356 -0.796515" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0823728 0.0328345 0.001" pos="-0.195303 -0.59173 0.69823" quat="0.719554 0.269362 -0.110512 0.630455" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.117102 0.0480567 0.001" pos="-0.254701 -0.833428 0.547183" quat="0.622691 0.157676 0.0418515 -0.765273" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.112483 0.0366008 0.001" pos="-0.168607 -0.818622 0.703609" quat="0.786379 0.141669 -0.209188 -0.563718" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.12446 0.0440245 0.001" pos="0.255753 -0.67386 0.727304" quat="0.92346 0.0209465 -0.114709 -0.365546" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0614796 0.023728 0.001" pos="0.072562 -0.583542 0.754815" quat="0.0547621 0.129894 0.055136 0.988478" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0761179 0.0318706 0.001" pos="-0.0923984 -0.377981 0.612284" quat="-0.0122486 -0.275277 0.184153 -0.943483" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0635684 0.0266285 0.001" pos="-0.190307 -0.689346 0.68" quat="0.575685 -0.488132 -0.346757 -0.556842" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0477498 0.0207498 0.001" pos="0.150531 -0.515147 0.760241" quat="0.622347 -0.0210807 -0.187885 0.759565" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0767447 0.031982 0.001" pos="-0.305908 -0.694238 0.634882" quat="0.158999 0.0947706 0.379991 -0.906281" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0766455 0.0252723 0.001" pos="-0.182328 -0.621631 0.660632" quat="0.719452 0.128425 -0.345482 0.588675" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0832839 0.0270962 0.001" pos="0.174771 -0.647965 0.738661" quat="0.449153 -0.368506 -0.212482 -0.785695" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.116132 0.0421382 0.001" pos="0.0275776 -0.284764 0.45922" quat="0.856208 -0.197772 0.235225 0.415286" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0746731 0.0247004 0.001" pos="-0.138197 -0.285052 0.458707" quat="0.0391703 -0.595497 -0.296751 0.745512" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0584087 0.0186141 0.001" pos="-0.28032 -0.739994 0.626404" quat="0.245798 0.20673 -0.103579 -0.941338" material="leaf"/>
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
    <body name="avocado" pos="0.0316206 -0.352468 0.539216" quat="0.994756 0.0347719 0.0961794 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215549 0.0215549 0.026637" pos="0 0 -0.000721606" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0208248 0.0208248 0.0264096" pos="0 0 0.000948962" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253586 -0.000510223 -0.000998962 0.0436736" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000510223 -0.000998962 0.0436736 -0.00204089 -0.00399585 0.0619887" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00204089 -0.00399585 0.0619887 -0.00459201 -0.00899066 0.0803037" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0397188 0.0420032 0.510032" xyaxes="-0.999585 0.0287959 0 0.00273786 0.0950388 0.99547" fovy="69.4"/>
  </worldbody>
</mujoco>
