<mujoco model="hard-v2-124">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306924" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306924 -0.063544 -0.515324 0.526638" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.063544 -0.515324 0.526638 -0.165551 -0.480694 0.620189" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.165551 -0.480694 0.620189 -0.199523 -0.482744 0.701218" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.165551 -0.480694 0.620189 -0.207105 -0.445063 0.713802" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.165551 -0.480694 0.620189 -0.200251 -0.434382 0.709578" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.063544 -0.515324 0.526638 -0.16258 -0.578913 0.66879" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.16258 -0.578913 0.66879 -0.252721 -0.626911 0.715669" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.16258 -0.578913 0.66879 -0.190526 -0.567094 0.775445" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.16258 -0.578913 0.66879 -0.279642 -0.593338 0.728361" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.306924 0.0110124 -0.587307 0.440026" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0110124 -0.587307 0.440026 0.0581573 -0.680895 0.465891" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0581573 -0.680895 0.465891 0.0890877 -0.729577 0.516875" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0581573 -0.680895 0.465891 0.0650381 -0.753831 0.464682" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0110124 -0.587307 0.440026 -0.0302811 -0.652494 0.502511" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0302811 -0.652494 0.502511 -0.0370689 -0.694808 0.564834" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0302811 -0.652494 0.502511 -0.0785823 -0.682956 0.533439" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0110124 -0.587307 0.440026 -0.051396 -0.651877 0.51236" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.051396 -0.651877 0.51236 -0.0995027 -0.716641 0.528261" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.051396 -0.651877 0.51236 -0.110786 -0.715639 0.521909" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.051396 -0.651877 0.51236 -0.0780229 -0.727324 0.54739" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.306924 0.0611739 -0.52008 0.475122" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0611739 -0.52008 0.475122 0.067019 -0.49218 0.595449" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.067019 -0.49218 0.595449 0.054855 -0.484916 0.676536" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.067019 -0.49218 0.595449 0.0871418 -0.517382 0.685577" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.067019 -0.49218 0.595449 0.114928 -0.479301 0.67521" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0611739 -0.52008 0.475122 0.109117 -0.462741 0.586113" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.109117 -0.462741 0.586113 0.194244 -0.428105 0.640296" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.109117 -0.462741 0.586113 0.141943 -0.469598 0.686637" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.306924 0.0276982 -0.442541 0.45763" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0276982 -0.442541 0.45763 0.0762032 -0.415235 0.550443" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0762032 -0.415235 0.550443 0.0974118 -0.357641 0.600746" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0762032 -0.415235 0.550443 0.0762102 -0.377684 0.622053" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0762032 -0.415235 0.550443 0.100077 -0.410178 0.621982" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0276982 -0.442541 0.45763 0.0784535 -0.387363 0.521888" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.0784535 -0.387363 0.521888 0.0838734 -0.358742 0.57822" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.0784535 -0.387363 0.521888 0.101824 -0.321111 0.557505" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.054855 -0.484916 0.676536 0.0225641 -0.332008 0.664133" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11569 0.0378032 0.001" pos="0.215856 -0.332616 0.609051" quat="0.974292 -0.0261837 -0.223472 -0.0114299" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.124381 0.0418553 0.001" pos="-0.00456919 -0.835314 0.498913" quat="0.810101 0.327153 0.0179834 -0.486194" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0534642 0.0227835 0.001" pos="-0.3004 -0.538387 0.704207" quat="0.419063 -0.129786 -0.0463672 0.897436" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11936 0.0370488 0.001" pos="-0.12088 -0.332778 0.700466" quat="0.867029 0.101164 -0.00318905 0.487869" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0936399 0.0317413 0.001" pos="0.0509675 -0.431828 0.7349" quat="0.518612 0.281935 -0.133946 0.795998" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0561062 0.0238005 0.001" pos="-0.154976 -0.402344 0.661749" quat="0.718908 -0.399091 -0.340739 0.455845" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.120856 0.05 0.001" pos="0.177387 -0.520228 0.638704" quat="0.886537 0.0114023 -0.0805207 -0.455454" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0801888 0.0288128 0.001" pos="0.0792055 -0.270225 0.548984" quat="0.692596 0.00798936 0.165714 0.701987" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0890555 0.0373757 0.001" pos="-0.211354 -0.341572 0.703843" quat="0.692516 -0.00137112 0.0676807 0.71822" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.084101 0.030588 0.001" pos="-0.192841 -0.697218 0.526461" quat="0.0618278 0.0187706 0.302486 0.950961" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113723 0.0343622 0.001" pos="-0.299445 -0.522219 0.681311" quat="0.281663 -0.098616 -0.270326 0.915349" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0749861 0.0262912 0.001" pos="-0.209643 -0.653388 0.704459" quat="0.418242 -0.291559 0.287092 -0.810953" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0863425 0.026851 0.001" pos="-0.0795838 -0.810218 0.516862" quat="0.797456 0.0826979 -0.0329095 -0.596776" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0528403 0.0167807 0.001" pos="0.0862496 -0.318852 0.594185" quat="0.75744 0.0169408 0.166291 0.631146" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0544212 0.0211571 0.001" pos="-0.30116 -0.629278 0.678021" quat="0.270204 0.356228 -0.102878 -0.888543" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0711283 0.0233523 0.001" pos="0.162143 -0.506054 0.638603" quat="0.864562 -0.5021 -0.00537605 -0.0200023" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0485273 0.0168588 0.001" pos="0.040053 -0.364185 0.613816" quat="0.1716 0.313702 0.0115154 0.933816" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0613211 0.0202687 0.001" pos="0.113648 -0.544229 0.715304" quat="0.558561 -0.423817 0.0682677 -0.709738" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0746725 0.0232885 0.001" pos="0.0981269 -0.694777 0.596694" quat="0.551538 0.507561 -0.296312 0.591935" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0984041 0.036862 0.001" pos="-0.00235605 -0.751042 0.561589" quat="0.206506 -0.351499 0.0440397 -0.912066" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0694572 0.026248 0.001" pos="-0.0949435 -0.782233 0.485489" quat="0.582376 0.246305 0.333519 -0.699241" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.104683 0.0461354 0.001" pos="0.179885 -0.30277 0.545467" quat="0.938943 0.169578 0.094485 0.284081" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114044 0.0428162 0.001" pos="-0.303547 -0.449363 0.636624" quat="0.143394 -0.0095006 0.416916 0.897513" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.106497 0.0416223 0.001" pos="-0.146626 -0.715443 0.443232" quat="0.303767 0.284061 0.330838 -0.847102" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.117438 0.05 0.001" pos="-0.175276 -0.728536 0.636395" quat="0.0622336 -0.357216 -0.137012 -0.92182" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0615695 0.0233198 0.001" pos="-0.299357 -0.547244 0.786236" quat="0.425 0.436618 -0.0786502 0.78902" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0771748 0.0310789 0.001" pos="0.109361 -0.413928 0.664705" quat="0.874508 0.0415685 -0.126845 0.466281" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.105626 0.0349051 0.001" pos="0.0907089 -0.23806 0.474748" quat="0.462084 -0.502665 -0.0872009 0.725398" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0745538 0.032822 0.001" pos="0.0745904 -0.402942 0.670748" quat="0.435444 0.449388 0.336822 0.703555" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0529298 0.0161031 0.001" pos="-0.138211 -0.651704 0.524372" quat="0.235421 -0.0753531 -0.0265299 0.968605" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.063333 0.0273699 0.001" pos="-0.25848 -0.512845 0.661538" quat="0.192288 0.0904335 -0.113307 -0.970571" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0870415 0.0300658 0.001" pos="-0.0380978 -0.762794 0.491236" quat="0.757385 -0.250298 0.320578 -0.510831" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.056632 0.0176861 0.001" pos="-0.0788225 -0.673078 0.599129" quat="0.120931 0.652766 -0.0876121 0.742696" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0625786 0.0272997 0.001" pos="-0.188947 -0.556729 0.699655" quat="0.687285 0.183818 -0.361706 -0.602511" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0609133 0.0226219 0.001" pos="0.0813864 -0.317001 0.62416" quat="0.470542 0.411575 -0.470844 0.622497" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105622 0.0451518 0.001" pos="-0.288031 -0.496198 0.771419" quat="0.307899 0.0319596 0.151636 0.938714" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.102244 0.030855 0.001" pos="0.193085 -0.691353 0.555211" quat="0.94749 -0.213942 -0.20114 0.126626" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0619296 0.0231087 0.001" pos="-0.302594 -0.582109 0.7534" quat="0.282946 0.309507 0.117924 0.900134" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0414558 0.015 0.001" pos="-0.249611 -0.683014 0.721144" quat="0.725711 -0.0298025 -0.0386364 -0.686268" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.109105 0.0440158 0.001" pos="-0.217716 -0.724041 0.764949" quat="0.705961 -0.249219 -0.109758 -0.653806" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0747442 0.0261409 0.001" pos="-0.184424 -0.355458 0.677526" quat="0.741213 0.0149248 0.120204 0.660252" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0912601 0.0380936 0.001" pos="-0.229275 -0.548245 0.70717" quat="0.504066 -0.16203 -0.187661 -0.827313" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0586013 0.0205491 0.001" pos="-0.246812 -0.467081 0.634326" quat="0.019044 -0.044474 -0.02004 0.998628" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0657654 0.0245287 0.001" pos="-0.129458 -0.52045 0.787789" quat="0.909404 -0.139847 -0.261053 0.292026" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0428496 0.015 0.001" pos="-0.166734 -0.703194 0.51406" quat="0.128043 -0.00682795 0.483651 0.865818" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0935718 0.0351622 0.001" pos="-0.177687 -0.385842 0.74306" quat="0.771446 -0.0161884 -0.277774 0.572233" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0520952 0.0197207 0.001" pos="0.0854656 -0.347066 0.61639" quat="0.649986 -0.152326 -0.342396 0.66112" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0627423 0.0256179 0.001" pos="0.127004 -0.480415 0.62187" quat="0.749239 0.380653 -0.344061 -0.418768" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.062792 0.0247164 0.001" pos="-0.057579 -0.651258 0.625943" quat="0.331259 0.508371 0.0331039 0.794186" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116216 0.0458453 0.001" pos="-0.282317 -0.711267 0.755874" quat="0.622792 -0.0321088 -0.211992 -0.752435" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0978374 0.0378193 0.001" pos="-0.115488 -0.771946 0.539684" quat="0.362972 0.1441 -0.0577247 -0.918779" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0545735 0.0195044 0.001" pos="0.152855 -0.517244 0.670312" quat="0.999194 -0.0218049 -0.00875843 -0.0325486" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10463 0.037504 0.001" pos="-0.00555708 -0.382735 0.683723" quat="0.476738 -0.135143 -0.319413 0.807733" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0769888 0.0256997 0.001" pos="-0.275597 -0.545797 0.641534" quat="0.294706 -0.237828 0.22277 0.898309" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108601 0.0419894 0.001" pos="0.069821 -0.364188 0.698399" quat="0.711347 0.23351 0.091212 0.656611" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.113247 0.0359331 0.001" pos="0.148255 -0.594592 0.696652" quat="0.728207 0.100709 -0.209319 -0.644792" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0532674 0.0200095 0.001" pos="0.0855844 -0.267988 0.518158" quat="0.525367 -0.326079 0.0583818 0.783743" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.121434 0.0446271 0.001" pos="0.0226545 -0.246686 0.574018" quat="0.473882 -0.0382936 0.136473 0.869106" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0924718 0.0325541 0.001" pos="0.101321 -0.255642 0.5534" quat="0.522847 -0.554801 -0.354015 0.541757" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0990235 0.0428796 0.001" pos="-0.313569 -0.475259 0.699785" quat="0.114701 0.0286922 -0.0880147 -0.989077" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11519 0.0443177 0.001" pos="0.0494495 -0.409213 0.735584" quat="0.562508 0.246688 -0.179867 0.768361" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0986308 0.0368449 0.001" pos="0.197885 -0.560618 0.659238" quat="0.740963 -0.488216 0.248329 -0.388525" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0935472 0.037071 0.001" pos="0.160621 -0.801448 0.467276" quat="0.951007 -0.193021 0.0361581 -0.238791" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.112416 0.0474837 0.001" pos="-0.0507638 -0.811673 0.505545" quat="0.799017 -0.0639655 0.108716 -0.587929" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0998466 0.0389135 0.001" pos="-0.146372 -0.742085 0.626203" quat="0.0834129 -0.524517 0.113255 -0.839701" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0826371 0.0339073 0.001" pos="0.0366248 -0.821542 0.527671" quat="0.558436 -0.208067 -0.299869 -0.74494" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.119257 0.0453344 0.001" pos="-0.0733566 -0.783824 0.426215" quat="0.456136 0.572537 -0.100889 -0.673767" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0983668 0.0345093 0.001" pos="-0.129925 -0.761333 0.611923" quat="0.367824 -0.476886 -0.0716116 -0.795083" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0914708 0.0375372 0.001" pos="0.0266869 -0.348229 0.661453" quat="0.25333 0.329011 0.214511 0.884059" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.122031 0.0383058 0.001" pos="0.181589 -0.786428 0.476371" quat="0.875304 -0.412971 0.0678697 -0.242263" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121837 0.0466556 0.001" pos="-0.079283 -0.481137 0.739381" quat="0.918831 -0.0161918 -0.390982 -0.0511953" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.123785 0.0477479 0.001" pos="0.166588 -0.544623 0.729666" quat="0.935461 0.156067 -0.257545 -0.185004" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0541784 0.0164954 0.001" pos="0.0731038 -0.300253 0.616883" quat="0.260042 0.474124 -0.137214 0.829914" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0693196 0.0260699 0.001" pos="-0.163024 -0.363637 0.694715" quat="0.82707 0.0621297 0.046088 0.55675" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0763484 0.0280082 0.001" pos="-0.26868 -0.507226 0.732737" quat="0.319754 -0.213834 0.176156 -0.906091" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10682 0.0364496 0.001" pos="0.273269 -0.381205 0.560323" quat="0.802949 -0.423816 0.220754 0.356259" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0608122 0.0205021 0.001" pos="-0.281447 -0.651423 0.68654" quat="0.506597 -0.0932037 0.454397 -0.726771" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102934 0.0398314 0.001" pos="-0.108257 -0.376235 0.748045" quat="0.774295 -0.527185 -0.330667 0.114902" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.101088 0.0435771 0.001" pos="-0.304012 -0.556823 0.779337" quat="0.32119 0.328259 -0.0582592 0.886391" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.104419 0.0322983 0.001" pos="-0.143071 -0.695618 0.622328" quat="-0.0575432 -0.41616 0.152957 -0.894485" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.104643 0.0342534 0.001" pos="-0.202023 -0.598237 0.732353" quat="0.654142 0.248291 -0.418661 -0.578941" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0432497 0.0153849 0.001" pos="0.16922 -0.399042 0.674613" quat="0.554025 0.351819 -0.245899 0.713312" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0789915 0.0270157 0.001" pos="0.144502 -0.41835 0.606098" quat="0.875623 -0.259965 -0.204643 -0.351887" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0437504 0.0177015 0.001" pos="-0.146021 -0.413468 0.691069" quat="0.864168 0.314438 -0.0203795 0.392335" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0971218 0.0401226 0.001" pos="-0.244231 -0.737012 0.735086" quat="0.701255 -0.214718 0.083114 -0.674707" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0543483 0.0239245 0.001" pos="-0.253127 -0.451525 0.661477" quat="0.047689 -0.0334774 0.397229 0.915868" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113012 0.0467995 0.001" pos="-0.0130851 -0.589629 0.681339" quat="0.373648 -0.0399611 -0.252133 -0.89175" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0670247 0.0217989 0.001" pos="0.138001 -0.791124 0.460974" quat="0.705182 -0.668939 0.17783 -0.153676" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0561092 0.0188987 0.001" pos="0.12444 -0.45612 0.653674" quat="0.893522 0.220702 -0.0795986 0.382849" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0460162 0.0157671 0.001" pos="0.143677 -0.350166 0.586764" quat="0.828341 -0.55128 -0.0977145 0.0198119" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112053 0.0485105 0.001" pos="-0.347835 -0.49868 0.690423" quat="0.370595 -0.215594 -0.178047 0.885707" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.113729 0.05 0.001" pos="0.127339 -0.531422 0.619936" quat="0.747253 0.300711 -0.35303 -0.475979" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.106771 0.0383684 0.001" pos="-0.308918 -0.533928 0.685688" quat="0.152124 0.166364 -0.497143 -0.837873" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0641229 0.0279893 0.001" pos="-0.024691 -0.703909 0.586479" quat="0.835297 0.134521 -0.511048 -0.151701" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112316 0.0405523 0.001" pos="0.0322506 -0.843869 0.548512" quat="0.358914 -0.492358 0.150675 -0.778499" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0928957 0.036145 0.001" pos="0.0634836 -0.244838 0.496932" quat="0.468306 -0.34386 -0.0467843 0.812565" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11251 0.0490123 0.001" pos="-0.245078 -0.694365 0.823606" quat="0.614445 -0.390421 -0.295855 -0.618465" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.119679 0.0478693 0.001" pos="-0.304235 -0.474959 0.702515" quat="0.462633 -0.0980434 -0.178982 0.862742" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0579138 0.0187806 0.001" pos="-0.0669172 -0.730899 0.467873" quat="0.63677 0.35675 0.182221 -0.658824" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0510545 0.0211345 0.001" pos="0.152491 -0.336361 0.523577" quat="0.959555 0.21586 0.155307 0.0923997" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0851876 0.0296711 0.001" pos="0.18189 -0.705914 0.509719" quat="0.988604 -0.133237 -0.0259151 0.0650994" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0901135 0.0377739 0.001" pos="-0.0327924 -0.789779 0.523965" quat="0.690912 0.199483 0.0386712 -0.693795" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.100248 0.0377539 0.001" pos="-0.301206 -0.567565 0.755974" quat="0.0041017 -0.010474 -0.217846 0.975918" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0880587 0.0389717 0.001" pos="0.0152769 -0.79304 0.526814" quat="0.336119 -0.258779 0.321705 -0.846501" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0982306 0.0328794 0.001" pos="0.0371708 -0.458856 0.68206" quat="0.259423 -0.510215 0.214756 -0.791366" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0581017 0.0200571 0.001" pos="-0.251369 -0.612516 0.642113" quat="0.343733 0.23858 0.374579 -0.827416" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0405654 0.015 0.001" pos="-0.250506 -0.624101 0.656381" quat="0.116756 0.419093 -0.110856 -0.893555" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0937722 0.0296799 0.001" pos="-0.034804 -0.781735 0.49483" quat="0.821191 0.108117 0.0691062 -0.556041" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.110538 0.0438909 0.001" pos="-0.242862 -0.676654 0.80734" quat="0.526389 0.120283 -0.409382 -0.735427" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0400352 0.016925 0.001" pos="-0.162414 -0.707119 0.538964" quat="0.0748896 0.159215 0.0232494 0.984125" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0556887 0.0241901 0.001" pos="0.16317 -0.382372 0.670402" quat="0.633233 0.181623 -0.291973 0.693384" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.102213 0.0369343 0.001" pos="-0.340404 -0.629207 0.637917" quat="0.0225707 0.354203 0.031882 -0.934352" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0561179 0.0169848 0.001" pos="0.202961 -0.480701 0.65408" quat="0.956061 -0.275311 0.0663211 -0.0758472" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0974545 0.0373715 0.001" pos="0.191077 -0.370968 0.60868" quat="0.949616 0.274487 -0.150877 -0.0110586" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0532579 0.0163041 0.001" pos="0.093201 -0.504038 0.718985" quat="0.251144 -0.288108 0.0750381 -0.921027" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.108837 0.0416095 0.001" pos="0.185443 -0.355178 0.622317" quat="0.829587 -0.437129 -0.297181 -0.179962" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0531611 0.0179287 0.001" pos="-0.100285 -0.775372 0.553015" quat="0.677409 -0.343731 -0.00685425 -0.650323" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0500049 0.0169899 0.001" pos="-0.213988 -0.421011 0.715553" quat="0.623413 0.00969347 -0.164979 0.764228" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0990299 0.0404791 0.001" pos="0.0730378 -0.478029 0.662616" quat="0.678604 -0.160013 -0.395798 -0.597692" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0747253 0.0331188 0.001" pos="0.131563 -0.30846 0.609923" quat="0.889259 -0.132944 0.00456864 0.437634" material="leaf"/>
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
    <body name="avocado" pos="0.0255137 -0.333358 0.557271" quat="0.998123 -0.0528828 0.0308755 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195872 0.0195872 0.0278784" pos="0 0 -0.00206082" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178557 0.0178557 0.0272291" pos="0 0 0.00271013" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0279392 -0.00105943 -0.00110323 0.0539664" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00105943 -0.00110323 0.0539664 -0.00423771 -0.00441291 0.0799936" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00423771 -0.00441291 0.0799936 -0.00953484 -0.00992906 0.106021" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0228859 -0.0615126 0.571254" xyaxes="-0.999859 0.0167954 0 -0.000342162 -0.0203695 0.999792" fovy="69.4"/>
  </worldbody>
</mujoco>
