<mujoco model="hard-v1-173">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.253049" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.253049 -0.0458165 -0.64065 0.416106" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0458165 -0.64065 0.416106 -0.142681 -0.772232 0.45462" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.142681 -0.772232 0.45462 -0.220039 -0.845317 0.444953" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.142681 -0.772232 0.45462 -0.230442 -0.807401 0.491142" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0458165 -0.64065 0.416106 -0.0859152 -0.630012 0.584409" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0859152 -0.630012 0.584409 -0.142878 -0.654578 0.694085" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0859152 -0.630012 0.584409 -0.08196 -0.576013 0.676136" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0859152 -0.630012 0.584409 -0.138035 -0.590046 0.680637" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0458165 -0.64065 0.416106 -0.141383 -0.640102 0.515437" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.141383 -0.640102 0.515437 -0.165626 -0.627547 0.600562" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.141383 -0.640102 0.515437 -0.226213 -0.670186 0.552572" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.141383 -0.640102 0.515437 -0.234535 -0.632309 0.545591" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.253049 0.167632 -0.56474 0.467942" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.167632 -0.56474 0.467942 0.345367 -0.557927 0.52762" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.345367 -0.557927 0.52762 0.42575 -0.501343 0.582558" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.345367 -0.557927 0.52762 0.466834 -0.492792 0.523711" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.167632 -0.56474 0.467942 0.222652 -0.548918 0.636132" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.222652 -0.548918 0.636132 0.269516 -0.488439 0.747" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.222652 -0.548918 0.636132 0.293834 -0.587695 0.731316" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.253049 -0.0143901 -0.484248 0.422941" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0143901 -0.484248 0.422941 0.0422176 -0.434664 0.532949" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0422176 -0.434664 0.532949 0.0697814 -0.412812 0.627044" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0422176 -0.434664 0.532949 0.0629675 -0.350755 0.588832" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0143901 -0.484248 0.422941 -0.0267552 -0.408119 0.502571" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0267552 -0.408119 0.502571 -0.0248699 -0.382026 0.586077" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0267552 -0.408119 0.502571 -0.0591734 -0.348755 0.529125" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="-0.08196 -0.576013 0.676136 -0.0478347 -0.369841 0.675212" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0901499 0.0300498 0.001" pos="0.10653 -0.502359 0.668121" quat="0.820806 -0.031965 -0.217438 -0.527236" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0782844 0.0323834 0.001" pos="0.505538 -0.431234 0.581559" quat="0.571112 0.619585 0.0398047 0.536994" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0936012 0.0411875 0.001" pos="0.154656 -0.477475 0.647274" quat="0.943744 -0.0104139 -0.0952017 -0.316505" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11765 0.0357054 0.001" pos="0.175287 -0.48329 0.607544" quat="0.893167 0.373691 -0.152475 -0.198392" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.106329 0.0447366 0.001" pos="0.0189868 -0.281308 0.541723" quat="0.816498 0.132696 0.120902 0.548732" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0570467 0.0202075 0.001" pos="-0.149001 -0.558831 0.614436" quat="0.760372 -0.192909 -0.26846 0.559061" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.112487 0.05 0.001" pos="0.0252781 -0.276157 0.545231" quat="0.786876 0.283861 0.212816 0.504934" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0913273 0.0362605 0.001" pos="-0.299481 -0.698582 0.493675" quat="0.343309 0.277001 -0.0129116 -0.897353" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0462981 0.0185083 0.001" pos="-0.206556 -0.896193 0.415669" quat="0.754658 -0.164865 0.422339 -0.474279" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0412343 0.015 0.001" pos="-0.234757 -0.653384 0.494468" quat="0.115005 0.414376 -0.141531 -0.891647" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0908281 0.0391222 0.001" pos="0.383135 -0.459797 0.483637" quat="0.740854 -0.249393 0.137911 0.60821" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0727777 0.023822 0.001" pos="-0.142199 -0.700286 0.643749" quat="0.785836 -0.126128 -0.222679 -0.562998" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0746284 0.0331548 0.001" pos="-0.112575 -0.73501 0.700373" quat="0.788068 -0.0439155 -0.123546 -0.601462" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.111045 0.0426959 0.001" pos="0.54976 -0.563237 0.542713" quat="0.95509 -0.179668 -0.0310924 -0.233572" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116741 0.0379963 0.001" pos="-0.25615 -0.624322 0.646828" quat="0.10873 0.0443665 0.134636 -0.983912" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0952819 0.0376292 0.001" pos="0.365428 -0.615773 0.657456" quat="0.885534 0.364172 0.133858 -0.25552" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0792092 0.0308415 0.001" pos="-0.241325 -0.844545 0.577033" quat="0.355444 -0.562049 -0.115844 -0.737794" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103543 0.0321014 0.001" pos="-0.141324 -0.728871 0.657088" quat="0.630927 -0.452147 0.0710555 -0.626455" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.061758 0.0232002 0.001" pos="0.388693 -0.441756 0.582432" quat="0.622593 0.0241358 -0.110923 0.774268" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.11661 0.0478828 0.001" pos="-0.0264347 -0.25697 0.565751" quat="0.400285 0.0111513 0.243676 0.883329" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0961187 0.0369084 0.001" pos="0.509621 -0.424498 0.594136" quat="0.846999 -0.00250881 -0.37431 0.377463" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0620502 0.0187525 0.001" pos="-0.267022 -0.657524 0.493311" quat="0.083326 -0.363078 0.080047 0.924567" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0717845 0.0284221 0.001" pos="0.141405 -0.363156 0.601427" quat="0.950012 -0.27469 -0.148227 -0.00710014" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0485819 0.0192827 0.001" pos="-0.235335 -0.581038 0.517876" quat="0.524226 0.00309426 0.285333 0.802348" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0804745 0.0284151 0.001" pos="-0.287923 -0.587532 0.480322" quat="0.419913 -0.209949 0.427852 0.772358" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0782955 0.0278276 0.001" pos="0.3494 -0.51704 0.716594" quat="0.909842 -0.409597 0.030323 -0.0591412" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109938 0.041578 0.001" pos="0.498208 -0.483463 0.409104" quat="0.814497 -0.138478 0.535706 0.174462" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0964508 0.0330414 0.001" pos="-0.218133 -0.906325 0.351703" quat="0.651246 0.29057 0.379345 -0.589529" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0633556 0.0238618 0.001" pos="-0.177718 -0.562824 0.61659" quat="0.308606 -0.147099 0.101865 0.93421" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.095633 0.0390703 0.001" pos="0.0168909 -0.26306 0.539576" quat="0.418222 -0.341834 -0.145255 0.82894" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0775793 0.0328806 0.001" pos="-0.257141 -0.567939 0.492812" quat="0.498871 -0.0426144 0.424389 0.754457" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0417262 0.0157974 0.001" pos="0.511857 -0.495822 0.557795" quat="0.905462 -0.28116 -0.294538 -0.119732" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0723604 0.0273887 0.001" pos="0.494429 -0.549644 0.605728" quat="0.930071 0.174896 -0.19315 -0.258985" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.116274 0.0432922 0.001" pos="-0.310557 -0.742064 0.422796" quat="0.311675 -0.101202 0.448418 0.831588" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.058279 0.0226691 0.001" pos="-0.0783069 -0.550034 0.672195" quat="0.869754 -0.141147 -0.274633 0.384944" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105211 0.0371194 0.001" pos="0.0852295 -0.352591 0.557104" quat="0.976667 0.0906763 -0.0477408 0.188733" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0573201 0.0235085 0.001" pos="0.106369 -0.472385 0.583539" quat="0.891849 0.276134 -0.207476 -0.292077" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0578978 0.0197817 0.001" pos="0.313494 -0.435918 0.722067" quat="0.883997 -0.142093 0.124727 0.427554" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.103871 0.0453843 0.001" pos="0.0121506 -0.277663 0.55308" quat="0.789369 0.187365 0.16888 0.559706" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0561771 0.0188002 0.001" pos="-0.1221 -0.559528 0.583178" quat="0.508704 -0.230443 -0.115339 0.82147" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.116659 0.0398835 0.001" pos="0.021118 -0.526909 0.615667" quat="0.932734 0.172095 0.0990675 0.300958" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.115616 0.0373096 0.001" pos="-0.0133341 -0.654118 0.746383" quat="0.86528 -0.129609 -0.333403 -0.35119" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.094127 0.0328414 0.001" pos="-0.240033 -0.702542 0.595871" quat="0.357806 -0.0582838 -0.0598625 -0.930051" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0403151 0.015 0.001" pos="0.0297245 -0.451651 0.628586" quat="0.389589 -0.267195 -0.192973 -0.859993" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0822082 0.0260048 0.001" pos="-0.261403 -0.639093 0.637686" quat="0.295385 0.481399 -0.164035 0.808761" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110379 0.0482221 0.001" pos="0.0882023 -0.53274 0.632345" quat="0.787374 0.0970901 -0.332217 -0.510144" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0985054 0.0432903 0.001" pos="0.0848888 -0.330104 0.477861" quat="0.794032 -0.176769 0.281268 0.509072" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0884686 0.0397332 0.001" pos="0.403966 -0.401189 0.596713" quat="0.603826 -0.173568 -0.317451 0.710277" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0797538 0.0294962 0.001" pos="-0.0874904 -0.64827 0.646256" quat="0.939929 0.133759 -0.306926 -0.0666288" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0990415 0.0308418 0.001" pos="0.0203768 -0.286708 0.552904" quat="0.879447 0.134061 -0.104204 0.444681" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0563792 0.023455 0.001" pos="-0.275494 -0.829093 0.467529" quat="0.008402 0.151652 0.144004 0.977852" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0890065 0.0268917 0.001" pos="-0.201128 -0.514559 0.646897" quat="0.431265 -0.103422 0.164826 0.880992" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0911735 0.0387491 0.001" pos="0.449775 -0.424073 0.569657" quat="0.792449 0.0147723 -0.254245 0.554225" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112403 0.0393291 0.001" pos="-0.251939 -0.620984 0.64523" quat="0.109801 0.0189662 0.428624 -0.896586" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0557367 0.0218221 0.001" pos="-0.22364 -0.872955 0.493241" quat="0.626518 -0.270438 0.222176 -0.696402" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.108102 0.0340732 0.001" pos="-0.131394 -0.538537 0.710666" quat="0.654299 0.154214 -0.214778 0.708506" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.120556 0.0489443 0.001" pos="0.587182 -0.553253 0.539081" quat="0.949865 -0.20411 -0.00882634 -0.23668" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.11929 0.05 0.001" pos="0.521704 -0.473269 0.494201" quat="0.916706 0.156318 0.363132 0.0578799" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0413317 0.0182016 0.001" pos="0.24715 -0.622846 0.695726" quat="0.613658 0.125616 -0.300798 -0.719142" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0551131 0.0202028 0.001" pos="-0.145045 -0.571198 0.630597" quat="0.250057 -0.0551475 -0.334105 0.907085" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.070284 0.025366 0.001" pos="0.344972 -0.523661 0.765416" quat="0.923159 -0.300262 -0.0399725 -0.236692" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.11708 0.0459544 0.001" pos="-0.231147 -0.512892 0.598051" quat="0.406707 -0.294203 -0.491449 0.711697" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0401998 0.0170659 0.001" pos="-0.123061 -0.702602 0.673949" quat="0.739147 -0.0139389 -0.087026 -0.667753" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111858 0.0355435 0.001" pos="-0.190063 -0.635908 0.682651" quat="0.137073 -0.255357 -0.123517 -0.949077" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0640964 0.0252931 0.001" pos="-0.264955 -0.713811 0.499166" quat="0.494543 0.102584 0.543598 -0.670376" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0657725 0.0215006 0.001" pos="-0.273186 -0.603801 0.483896" quat="0.123751 -0.44225 -0.164166 0.873012" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0829802 0.029049 0.001" pos="-0.23831 -0.789244 0.394828" quat="-0.00490559 0.402615 -0.0773114 -0.912086" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103109 0.0341393 0.001" pos="-0.237752 -0.731913 0.46103" quat="0.482945 0.215172 0.291738 -0.797091" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113858 0.0453496 0.001" pos="-0.111967 -0.668749 0.777091" quat="0.769048 -0.0343895 -0.488794 -0.410443" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0735399 0.0223179 0.001" pos="-0.257847 -0.738969 0.50682" quat="0.563621 0.0507114 0.392301 -0.725162" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.110116 0.0463292 0.001" pos="0.508116 -0.496175 0.411039" quat="0.747514 0.393646 0.480188 -0.235977" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119602 0.0470933 0.001" pos="0.386265 -0.547188 0.775824" quat="0.967778 0.0214678 -0.123729 -0.218254" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0937396 0.0301286 0.001" pos="-0.0846374 -0.501013 0.712982" quat="0.857766 0.0988291 -0.116849 0.490732" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0911029 0.0343242 0.001" pos="-0.256018 -0.572526 0.592814" quat="0.272102 0.00110467 0.138061 0.952312" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0842325 0.026465 0.001" pos="-0.0971396 -0.64828 0.734635" quat="0.277922 -0.591727 0.181048 -0.734738" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.116266 0.0394498 0.001" pos="-0.20065 -0.587545 0.725269" quat="-0.00857812 -0.22135 0.163795 -0.961302" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0769662 0.0232366 0.001" pos="-0.221407 -0.606765 0.691847" quat="0.269342 0.0226746 0.125522 0.95456" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0435313 0.015 0.001" pos="-0.241064 -0.722478 0.531725" quat="0.596524 -0.105042 0.413637 -0.679728" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120842 0.0470448 0.001" pos="0.345065 -0.707574 0.69314" quat="0.809402 0.182858 0.0479968 -0.555992" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.086129 0.0321361 0.001" pos="-0.0745865 -0.591847 0.759365" quat="0.894932 0.113126 -0.429343 0.0443221" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0942961 0.0326313 0.001" pos="-0.223561 -0.651832 0.67682" quat="0.239198 -0.124607 0.275747 -0.922616" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.117571 0.05 0.001" pos="-0.095677 -0.562029 0.768444" quat="0.804352 -0.00524686 -0.425602 0.414551" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0960617 0.03349 0.001" pos="-0.187265 -0.560977 0.697037" quat="0.158804 0.0499664 -0.611782 0.773309" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0705119 0.0297551 0.001" pos="0.289597 -0.433242 0.685853" quat="0.804543 -0.227773 0.0493616 0.546254" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.110977 0.0475378 0.001" pos="0.0103814 -0.628189 0.739159" quat="0.909631 0.201015 -0.338416 -0.132811" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0850785 0.0342073 0.001" pos="-0.0143949 -0.402616 0.680205" quat="-0.0806309 0.270087 0.442714 0.851209" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.122541 0.0481881 0.001" pos="0.0407682 -0.279162 0.641649" quat="0.598953 0.189167 0.152354 0.76306" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.098072 0.0359192 0.001" pos="0.0488319 -0.365532 0.693219" quat="0.163885 -0.65111 -0.164197 -0.722659" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122928 0.0457857 0.001" pos="-0.156939 -0.367713 0.559993" quat="0.0718071 0.143778 0.340071 0.926565" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.106019 0.0351913 0.001" pos="0.250699 -0.564922 0.833316" quat="0.645171 -0.159153 -0.482921 -0.570274" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0821322 0.0254419 0.001" pos="0.333551 -0.508003 0.75945" quat="0.838181 0.204852 -0.116487 0.491853" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0728442 0.0271764 0.001" pos="-0.156327 -0.542985 0.652162" quat="0.28292 -0.0556627 -0.227882 0.930015" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0431984 0.015 0.001" pos="0.343888 -0.604779 0.70703" quat="0.964188 0.0192454 0.21327 -0.156482" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0939245 0.0392423 0.001" pos="-0.277999 -0.711143 0.602693" quat="0.430942 -0.308064 -0.0169629 -0.847997" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0769129 0.0331523 0.001" pos="-0.270352 -0.739905 0.519171" quat="0.401982 0.11198 -0.248382 0.874172" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.068607 0.023708 0.001" pos="0.235112 -0.578473 0.780049" quat="0.0638198 -0.504012 -0.0996434 -0.855552" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118161 0.0405191 0.001" pos="0.171325 -0.380207 0.638065" quat="0.910652 -0.320137 -0.242836 -0.0962064" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0572214 0.0210408 0.001" pos="-0.203809 -0.814014 0.383415" quat="0.27633 0.493447 0.307641 -0.765185" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.118412 0.0471588 0.001" pos="-0.157352 -0.358171 0.618041" quat="-0.0228034 -0.359908 0.146281 -0.921167" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.092602 0.0400091 0.001" pos="0.105003 -0.506758 0.658054" quat="0.823203 -0.0247794 -0.219891 -0.522849" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0856683 0.0309724 0.001" pos="0.159018 -0.344216 0.618255" quat="0.98418 0.0919372 -0.144145 0.046464" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105809 0.0423084 0.001" pos="-0.0422168 -0.49028 0.623517" quat="0.650456 -0.0889084 -0.336074 -0.675319" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0712087 0.0309776 0.001" pos="-0.213586 -0.812349 0.560588" quat="0.393054 -0.505754 -0.332624 -0.692158" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0960901 0.0393995 0.001" pos="0.526577 -0.43949 0.600722" quat="0.552935 0.680554 -0.03692 0.479318" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0497818 0.0155523 0.001" pos="0.210271 -0.46979 0.749655" quat="0.328309 0.133489 -0.299369 0.885874" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.119129 0.05 0.001" pos="0.387023 -0.520185 0.672742" quat="0.946418 -0.244191 0.0240154 0.209968" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.116961 0.0411635 0.001" pos="-0.251337 -0.579414 0.694923" quat="0.298409 0.00107354 -0.00720235 0.95441" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0943742 0.0352393 0.001" pos="0.44655 -0.407668 0.53007" quat="0.619889 -0.459156 -0.0804705 0.63122" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.101419 0.0412022 0.001" pos="-0.220455 -0.756645 0.487709" quat="0.593519 -0.0165567 0.362404 -0.718418" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0739183 0.0329742 0.001" pos="0.112486 -0.387639 0.637884" quat="0.743008 0.515876 -0.377119 0.198979" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0787791 0.0294921 0.001" pos="-0.0292753 -0.623349 0.737602" quat="0.863415 0.188182 -0.42317 -0.200074" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0773811 0.0279428 0.001" pos="-0.237112 -0.826706 0.365165" quat="0.257994 0.460721 0.379885 -0.759514" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0850664 0.0323023 0.001" pos="0.193901 -0.441392 0.792632" quat="0.197943 0.288088 0.184896 0.918498" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0843658 0.0323033 0.001" pos="0.22419 -0.402531 0.742694" quat="0.475152 -0.248362 -0.415729 0.734654" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0952099 0.0339855 0.001" pos="-0.0768843 -0.625507 0.777427" quat="0.884498 -0.130631 -0.439907 0.0841412" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.116311 0.0481613 0.001" pos="-0.243358 -0.669062 0.614431" quat="0.0851572 0.135775 -0.0804728 -0.983787" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.128027 -0.327175 0.3" quat="0.928146 0 0 -0.372217" material="board"/>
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
    <body name="avocado" pos="-0.0180271 -0.367175 0.601836" quat="0.988518 -0.113742 -0.099469 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205644 0.0205644 0.0198577" pos="0 0 -0.0066147" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0139654 0.0139654 0.0177736" pos="0 0 0.00869878" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0244724 -0.00164983 -0.00219685 0.0414109" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00164983 -0.00219685 0.0414109 -0.0065993 -0.00878739 0.0583494" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0065993 -0.00878739 0.0583494 -0.0148484 -0.0197716 0.0752879" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0587361 -0.0484948 0.616814" xyaxes="-0.991939 -0.126713 0 0.00590114 -0.0461957 0.998915" fovy="69.4"/>
  </worldbody>
</mujoco>
