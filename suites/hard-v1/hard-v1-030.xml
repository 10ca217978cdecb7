<mujoco model="hard-v1-030">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.305012" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.305012 -0.0334885 -0.597061 0.534905" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0334885 -0.597061 0.534905 -0.0871406 -0.718939 0.662814" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0871406 -0.718939 0.662814 -0.0837849 -0.821205 0.732435" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0871406 -0.718939 0.662814 -0.0870485 -0.835573 0.732585" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0871406 -0.718939 0.662814 -0.144879 -0.795183 0.719365" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0334885 -0.597061 0.534905 -0.00385806 -0.692664 0.690045" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.00385806 -0.692664 0.690045 0.0651372 -0.734361 0.793749" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.00385806 -0.692664 0.690045 -0.0359751 -0.752586 0.79963" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0334885 -0.597061 0.534905 -0.0478337 -0.595014 0.71331" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0478337 -0.595014 0.71331 -0.0822141 -0.54278 0.832603" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0478337 -0.595014 0.71331 -0.0387373 -0.64135 0.831788" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0478337 -0.595014 0.71331 -0.00892785 -0.572726 0.839014" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.305012 0.0998693 -0.678013 0.531177" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0998693 -0.678013 0.531177 0.19958 -0.721517 0.705077" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.19958 -0.721517 0.705077 0.31501 -0.720314 0.788153" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.19958 -0.721517 0.705077 0.301355 -0.7567 0.789739" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0998693 -0.678013 0.531177 0.111883 -0.725987 0.740859" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.111883 -0.725987 0.740859 0.196187 -0.772445 0.849228" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.111883 -0.725987 0.740859 0.177902 -0.740198 0.871299" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.305012 0.103866 -0.490521 0.526727" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.103866 -0.490521 0.526727 0.239602 -0.462787 0.640178" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.239602 -0.462787 0.640178 0.318519 -0.473132 0.744233" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.239602 -0.462787 0.640178 0.334989 -0.423283 0.680872" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.239602 -0.462787 0.640178 0.334707 -0.48775 0.70233" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.103866 -0.490521 0.526727 0.202749 -0.410124 0.614196" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.202749 -0.410124 0.614196 0.274423 -0.394864 0.707167" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.202749 -0.410124 0.614196 0.259233 -0.339694 0.641379" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.202749 -0.410124 0.614196 0.296098 -0.390128 0.67312" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.103866 -0.490521 0.526727 0.119423 -0.427067 0.681603" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.119423 -0.427067 0.681603 0.0888357 -0.406532 0.790111" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.119423 -0.427067 0.681603 0.169732 -0.397832 0.770246" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.119423 -0.427067 0.681603 0.172261 -0.396287 0.796836" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.305012 0.0163039 -0.414244 0.589121" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0163039 -0.414244 0.589121 0.0275106 -0.388533 0.805881" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0275106 -0.388533 0.805881 0.0507546 -0.400007 0.912947" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0275106 -0.388533 0.805881 0.000972714 -0.372243 0.883239" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0275106 -0.388533 0.805881 0.00749686 -0.383688 0.896847" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0163039 -0.414244 0.589121 0.0299351 -0.28065 0.691456" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.305012 -0.0985856 -0.495197 0.524258" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.0985856 -0.495197 0.524258 -0.231463 -0.530183 0.663291" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.231463 -0.530183 0.663291 -0.365662 -0.525523 0.739225" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.231463 -0.530183 0.663291 -0.314781 -0.48991 0.771917" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.0985856 -0.495197 0.524258 -0.168276 -0.389703 0.619512" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.168276 -0.389703 0.619512 -0.249108 -0.350848 0.684123" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.168276 -0.389703 0.619512 -0.251081 -0.363773 0.681465" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.168276 -0.389703 0.619512 -0.220062 -0.296597 0.6451" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.020436 -0.373746 0.620143 0.0635939 -0.378199 0.620207" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.103981 0.0367024 0.001" pos="0.107665 -0.805601 0.941625" quat="0.391729 -0.226691 -0.261006 -0.852664" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.087511 0.031952 0.001" pos="0.105982 -0.806047 0.739146" quat="0.850798 0.203328 0.0823538 -0.477513" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.103319 0.0426866 0.001" pos="0.0440861 -0.719463 0.875125" quat="0.887393 0.196945 -0.35889 0.211999" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.122912 0.0447613 0.001" pos="0.421013 -0.678131 0.710669" quat="0.894049 -0.291528 0.233595 0.247226" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.103305 0.0395942 0.001" pos="-0.0705404 -0.868461 0.757689" quat="0.877814 0.00469821 -0.2354 -0.417142" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.042232 0.015 0.001" pos="0.0466758 -0.377395 0.916347" quat="0.944567 0.0395196 -0.324503 -0.0304918" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.118784 0.05 0.001" pos="0.0488884 -0.855201 0.812534" quat="0.826711 -0.36567 0.122824 -0.409572" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109229 0.0390524 0.001" pos="0.336953 -0.406424 0.559754" quat="0.911531 0.237944 0.319237 -0.102866" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.106374 0.0450818 0.001" pos="-0.0210971 -0.778837 0.854571" quat="0.211148 -0.397597 0.0763772 -0.889662" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0964229 0.0362538 0.001" pos="-0.327282 -0.304567 0.65603" quat="-0.0027931 -0.0572956 0.183517 -0.981341" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0846572 0.0362105 0.001" pos="0.347447 -0.352864 0.619912" quat="0.794659 -0.165892 0.220162 0.540857" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113002 0.040782 0.001" pos="0.250786 -0.48242 0.742148" quat="0.851818 -0.439772 0.100787 -0.266175" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123926 0.05 0.001" pos="-0.0182224 -0.531174 0.910601" quat="0.744322 0.14697 -0.29787 0.57936" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0801987 0.0274207 0.001" pos="0.0947037 -0.388426 0.926413" quat="0.969301 -0.0262147 -0.242891 -0.0277966" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0746259 0.0244822 0.001" pos="0.216987 -0.791171 0.750125" quat="0.931621 0.0826743 0.211273 -0.283919" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0467902 0.0183355 0.001" pos="-0.383174 -0.566355 0.70143" quat="0.330875 0.263231 -0.0993019 -0.900761" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0599792 0.0245815 0.001" pos="-0.00215045 -0.643125 0.853365" quat="0.7596 0.0339694 -0.292086 -0.58012" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0494116 0.0184343 0.001" pos="-0.0892981 -0.815205 0.654159" quat="0.625706 0.282997 0.174744 -0.705598" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.066127 0.0225191 0.001" pos="-0.0252692 -0.674861 0.776654" quat="0.372266 0.403565 -0.334808 0.765805" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.124139 0.05 0.001" pos="0.170171 -0.391238 0.825706" quat="0.92014 0.391384 -0.0125616 0.00165237" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0870415 0.0352929 0.001" pos="-0.127749 -0.90832 0.673731" quat="0.439973 0.3271 0.034208 -0.835619" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0774896 0.0321175 0.001" pos="0.250519 -0.70468 0.836113" quat="0.864794 0.369658 0.0873989 0.328399" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0606723 0.0261564 0.001" pos="0.336245 -0.367957 0.732484" quat="0.597071 0.389619 -0.120368 0.690808" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0536711 0.0184226 0.001" pos="0.190726 -0.709335 0.863849" quat="0.661538 0.427741 -0.0774063 0.611076" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112691 0.0452748 0.001" pos="-0.198216 -0.764461 0.831242" quat="0.460396 0.281398 -0.576465 0.613628" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0489982 0.0181257 0.001" pos="-0.0711889 -0.788242 0.762639" quat="0.425003 0.0378672 0.259 -0.86652" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107161 0.0323864 0.001" pos="0.225777 -0.659332 0.845098" quat="0.802414 0.358932 -0.0085503 0.476682" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0926081 0.0414228 0.001" pos="0.189766 -0.291264 0.788361" quat="0.755462 -0.12967 -0.075251 0.637809" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0430589 0.0152534 0.001" pos="0.125537 -0.439961 0.792381" quat="0.405389 -0.339366 -0.191702 -0.826886" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0882657 0.0322658 0.001" pos="0.16989 -0.869349 0.873349" quat="0.549748 0.265421 -0.506453 -0.608962" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0717748 0.0226467 0.001" pos="0.087642 -0.477349 0.912505" quat="0.823244 0.202822 -0.157045 -0.506428" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.103482 0.0457997 0.001" pos="0.0886974 -0.638569 0.852126" quat="0.811185 -0.503948 0.104324 -0.277727" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.067128 0.0258039 0.001" pos="-0.0929842 -0.815059 0.813815" quat="-0.197766 0.636304 0.27431 0.693369" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0636573 0.023809 0.001" pos="0.180043 -0.704499 0.87343" quat="0.663209 0.341261 -0.215739 0.630199" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0438035 0.0164711 0.001" pos="0.242728 -0.371961 0.748563" quat="0.119123 0.495305 0.204628 0.835829" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0804953 0.0318202 0.001" pos="0.147035 -0.795343 0.927836" quat="0.11555 -0.478851 0.0406012 -0.869311" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0796813 0.0283893 0.001" pos="-0.0341997 -0.826548 0.80119" quat="0.873364 0.128023 -0.46922 0.0260373" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0995079 0.0388948 0.001" pos="0.291128 -0.301643 0.544315" quat="0.823526 -0.12176 0.431935 0.347003" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.101206 0.0315688 0.001" pos="0.034289 -0.186439 0.623565" quat="0.687839 -0.213568 0.220449 0.657775" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.078312 0.0286458 0.001" pos="0.276665 -0.336204 0.737763" quat="0.624322 0.288122 -0.335392 0.643988" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0856622 0.0332752 0.001" pos="-0.425392 -0.601133 0.710098" quat="0.448997 -0.0414392 0.39604 -0.799898" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0433774 0.0173945 0.001" pos="0.198545 -0.445699 0.785087" quat="0.906116 -0.0174686 -0.112696 -0.407368" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0684401 0.0261539 0.001" pos="-0.239429 -0.416605 0.732613" quat="0.428625 -0.493405 -0.100556 -0.750147" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0634591 0.0221274 0.001" pos="0.0358824 -0.510378 0.82878" quat="0.890019 -0.0484295 0.0162556 0.453052" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0658105 0.023202 0.001" pos="0.0503447 -0.320944 0.924371" quat="0.839045 0.247218 -0.0613138 0.480757" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.12016 0.0412296 0.001" pos="0.281789 -0.262998 0.723244" quat="0.735621 -0.0537046 -0.158347 0.656433" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116855 0.0431708 0.001" pos="0.0328034 -0.881646 0.720607" quat="0.951939 0.18952 -0.000782819 -0.24061" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0505451 0.0194151 0.001" pos="0.0381636 -0.708675 0.844855" quat="0.245724 0.511427 -0.0446677 0.822233" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.12274 0.0434998 0.001" pos="0.145727 -0.266869 0.76239" quat="0.6572 -0.129138 -0.193279 0.716976" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.041236 0.0156215 0.001" pos="0.00268608 -0.282999 0.740593" quat="0.258864 -0.43671 -0.403428 -0.761262" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.121544 0.043973 0.001" pos="0.0518329 -0.17183 0.611939" quat="0.721324 -0.244699 0.193945 0.618223" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0539682 0.0230054 0.001" pos="-0.146614 -0.84642 0.745601" quat="0.201492 -0.0625029 -0.175407 -0.961627" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.081851 0.0313695 0.001" pos="0.140614 -0.844236 0.857031" quat="0.438456 -0.361103 0.236272 -0.788376" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0648505 0.0232855 0.001" pos="0.309851 -0.712308 0.855566" quat="0.654172 0.353915 -0.309596 0.592413" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122899 0.0427859 0.001" pos="0.282568 -0.476655 0.778671" quat="0.940549 -0.156503 0.0175931 -0.30094" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0856833 0.0350492 0.001" pos="0.387992 -0.541363 0.718633" quat="0.896025 -0.205289 0.217123 -0.32841" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0540073 0.0225305 0.001" pos="-0.0465448 -0.425963 0.904221" quat="0.284777 0.165341 -0.607365 -0.722961" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0930837 0.0323475 0.001" pos="0.093496 -0.33447 0.795814" quat="0.399589 0.24104 -0.0750314 0.881248" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.108182 0.0379248 0.001" pos="-0.200364 -0.208063 0.561749" quat="0.622183 -0.439136 0.0908545 0.641711" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0697277 0.0299114 0.001" pos="-0.295307 -0.312944 0.633684" quat="-0.018464 -0.0361407 -0.480301 0.876164" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0584232 0.0209196 0.001" pos="0.00241201 -0.701649 0.82393" quat="0.815916 -0.338381 0.23405 -0.406202" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0562829 0.0219881 0.001" pos="0.335123 -0.512542 0.631496" quat="0.899085 0.0737368 0.301327 -0.308887" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0662253 0.0224476 0.001" pos="0.374883 -0.465744 0.73478" quat="0.848065 0.213634 -0.44784 -0.185972" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0743617 0.025596 0.001" pos="-0.30048 -0.417384 0.681762" quat="0.361401 0.00193892 -0.149637 -0.920323" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0992426 0.0402561 0.001" pos="0.0940264 -0.330359 0.84006" quat="0.423641 0.0223962 -0.522651 0.739501" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0663006 0.0221499 0.001" pos="0.00971574 -0.466849 0.841266" quat="0.594658 -0.113839 -0.0279158 -0.795388" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.103813 0.0373872 0.001" pos="-0.328432 -0.561309 0.827397" quat="0.595956 -0.336101 -0.504766 -0.526388" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0448972 0.0172528 0.001" pos="0.226283 -0.748369 0.780058" quat="0.335196 -0.598946 -0.0280809 -0.726718" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0911421 0.035909 0.001" pos="-0.0605878 -0.225235 0.692398" quat="0.271158 -0.00712343 -0.041627 0.961608" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100945 0.0377269 0.001" pos="-0.260036 -0.394961 0.79079" quat="0.257571 -0.621717 -0.000461363 -0.739679" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0412444 0.015 0.001" pos="-0.334624 -0.534928 0.799178" quat="0.567664 -0.0369026 -0.379482 -0.72965" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118889 0.0489155 0.001" pos="0.112175 -0.229114 0.608751" quat="0.898452 -0.114269 0.185362 0.381271" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.089435 0.0355153 0.001" pos="0.242094 -0.680614 0.813568" quat="0.844489 -0.460024 -0.08885 0.259464" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0864446 0.0315102 0.001" pos="0.339752 -0.461537 0.800199" quat="0.397729 0.605536 -0.216476 0.654428" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0585904 0.0210999 0.001" pos="0.307672 -0.676099 0.716559" quat="0.915556 -0.00152185 0.225662 0.332915" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0604003 0.0234915 0.001" pos="-0.150909 -0.841752 0.759957" quat="0.204814 -0.11373 -0.39874 -0.886636" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118369 0.0399781 0.001" pos="-0.345038 -0.297092 0.607724" quat="-0.0331521 -0.132673 -0.386861 0.911942" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0484771 0.0169968 0.001" pos="0.116585 -0.699812 0.789874" quat="0.917272 0.294417 0.0782179 0.256539" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0575527 0.0210425 0.001" pos="0.243165 -0.414348 0.769629" quat="0.307313 -0.436545 -0.259229 -0.804852" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0921233 0.032898 0.001" pos="-0.368298 -0.591367 0.815426" quat="0.340186 -0.558874 0.0890686 -0.751" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0871858 0.03623 0.001" pos="0.187669 -0.868669 0.831214" quat="0.714293 -0.00499342 0.0348583 -0.698961" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0868893 0.0390385 0.001" pos="0.315701 -0.306644 0.563273" quat="0.630502 -0.616093 0.182396 0.435463" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0422352 0.0188308 0.001" pos="0.116272 -0.387463 0.780939" quat="0.29758 0.285419 -0.300365 0.860095" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103307 0.0314172 0.001" pos="0.134383 -0.245668 0.665109" quat="0.883837 -0.408566 -0.0347511 0.225163" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0858445 0.0275554 0.001" pos="-0.123055 -0.614259 0.880019" quat="0.179528 0.222962 -0.158447 0.944961" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0654434 0.0262514 0.001" pos="0.358556 -0.532201 0.71382" quat="0.894924 -0.110876 0.165895 -0.399119" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.070021 0.0298133 0.001" pos="0.0420732 -0.66335 0.822507" quat="0.582184 0.398185 -0.162223 0.690068" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0874262 0.0292102 0.001" pos="0.20639 -0.490095 0.764558" quat="0.754392 -0.477096 0.109311 -0.437405" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11548 0.0497941 0.001" pos="-0.0299892 -0.804183 0.826748" quat="0.391133 -0.276349 -0.0655399 -0.875415" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.10979 0.0339554 0.001" pos="-0.0573101 -0.430175 0.967578" quat="0.178596 -0.187396 -0.245356 -0.93423" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0621124 0.0204174 0.001" pos="0.243026 -0.766545 0.828265" quat="0.448852 -0.415525 -0.383747 -0.691816" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0709209 0.0245157 0.001" pos="0.243064 -0.362262 0.767071" quat="0.954815 0.15786 0.157748 0.196277" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0541516 0.0190428 0.001" pos="0.127233 -0.411286 0.82044" quat="0.0580662 -0.459876 0.0720441 -0.883149" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.105504 0.0317056 0.001" pos="0.0328667 -0.561474 0.87839" quat="0.82162 0.355858 -0.122731 0.428069" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0534679 0.0167744 0.001" pos="-0.00289707 -0.812519 0.798339" quat="0.798578 0.322229 -0.180032 -0.475426" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0935759 0.0360057 0.001" pos="-0.035242 -0.460678 0.914912" quat="0.372826 -0.0470721 -0.377448 -0.846356" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.102653 0.041214 0.001" pos="0.120168 -0.642976 0.843374" quat="0.74774 0.418035 0.00634331 0.515841" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0735086 0.0248234 0.001" pos="-0.131282 -0.86121 0.664922" quat="0.490113 0.100318 0.376999 -0.779486" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11562 0.0458666 0.001" pos="0.164924 -0.307183 0.818133" quat="0.876457 -0.11103 -0.218422 0.414473" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0907458 0.0398435 0.001" pos="-0.40416 -0.427697 0.750634" quat="0.533305 0.183185 0.176 0.806878" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.06577 0.029061 0.001" pos="-0.257806 -0.3638 0.656641" quat="-0.0912267 -0.165331 0.480235 -0.856573" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.108167 0.0433187 0.001" pos="0.243793 -0.844175 0.766842" quat="0.789017 0.417663 0.0165396 -0.450262" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.04327 0.015 0.001" pos="0.0687033 -0.455259 0.917479" quat="0.716774 -0.374498 0.228857 -0.541859" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0569739 0.0255282 0.001" pos="-0.0810824 -0.571296 0.838366" quat="0.0998853 0.272205 -0.131763 0.947927" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.063004 0.0232038 0.001" pos="-0.0470112 -0.808921 0.748374" quat="0.575895 0.208073 -0.0366149 -0.789753" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.059445 0.0236071 0.001" pos="-0.0840116 -0.703965 0.8184" quat="0.292823 0.24783 -0.000868244 0.92349" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0522415 0.0179047 0.001" pos="0.227066 -0.315847 0.591007" quat="0.660151 -0.092402 0.340796 0.662963" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0782053 0.0338472 0.001" pos="0.290651 -0.491212 0.769615" quat="0.560899 -0.39009 -0.533159 -0.498963" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119158 0.0419867 0.001" pos="0.143206 -0.860565 0.918369" quat="0.579516 0.191907 -0.510101 -0.605912" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.066751 0.0237401 0.001" pos="0.0155409 -0.647366 0.844505" quat="0.830139 0.001647 -0.195153 -0.522285" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0900139 0.0350177 0.001" pos="0.375986 -0.458205 0.769246" quat="0.838459 -0.0605584 -0.491206 -0.228112" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0676868 0.0215785 0.001" pos="0.362968 -0.411582 0.60909" quat="0.881157 -0.164255 0.387422 0.215609" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0952017 0.0405839 0.001" pos="0.289605 -0.327056 0.763254" quat="0.41239 0.548156 -0.0250407 0.727209" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.120236 0.0373563 0.001" pos="0.169694 -0.66335 0.763951" quat="0.687792 -0.686768 -0.148728 0.182131" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0933776 0.0382889 0.001" pos="0.2357 -0.691346 0.842663" quat="0.613677 0.269244 -0.571341 0.47379" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0480386 0.0151834 0.001" pos="0.0691316 -0.364059 0.881948" quat="0.95023 -0.108661 -0.24783 0.154389" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0701094 0.0242862 0.001" pos="-0.279521 -0.420679 0.79967" quat="0.782509 0.253506 -0.0767211 0.563496" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0448373 0.0152306 0.001" pos="0.221267 -0.430289 0.801609" quat="0.925473 0.230199 -0.112492 -0.279023" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.104857 0.0398556 0.001" pos="-0.181201 -0.82813 0.666812" quat="0.306206 0.0911103 0.0401515 -0.946744" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0795405 0.0349433 0.001" pos="-0.273726 -0.421074 0.730581" quat="0.373972 -0.389245 0.0499706 -0.840319" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0444017 0.0197116 0.001" pos="0.33451 -0.797191 0.761635" quat="0.87548 -0.11227 0.314946 -0.348912" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0778136 0.0243455 0.001" pos="0.153352 -0.5001 0.747437" quat="0.782441 0.111196 -0.361371 -0.494806" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0617128 0.0260494 0.001" pos="-0.20483 -0.283803 0.705155" quat="0.700695 0.135904 -0.53409 0.453106" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.058396 0.0179235 0.001" pos="-0.0525888 -0.329887 0.861953" quat="0.296127 -0.147766 -0.220126 0.917616" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0757261 0.0270538 0.001" pos="-0.0920963 -0.850886 0.761118" quat="0.820678 -0.306056 -0.136035 -0.462939" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.107671 0.0463352 0.001" pos="0.305927 -0.772964 0.897822" quat="0.369706 -0.575433 -0.0921039 -0.723679" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0811983 0.026047 0.001" pos="0.332355 -0.468117 0.793653" quat="0.575695 0.425166 -0.472056 0.514755" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.116512 0.05 0.001" pos="0.288214 -0.684545 0.847788" quat="0.940416 -0.0514701 -0.0630303 0.330145" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.11667 0.0393807 0.001" pos="0.156197 -0.652149 0.765459" quat="0.959463 -0.0576142 -0.0268639 0.274573" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.058111 0.018299 0.001" pos="-0.00164354 -0.356127 0.929662" quat="0.371645 0.17699 -0.232366 0.881227" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0783582 0.0282635 0.001" pos="-0.222199 -0.345915 0.761179" quat="0.713413 0.27728 -0.527142 0.36916" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.114835 0.0410333 0.001" pos="0.114218 -0.613759 0.841911" quat="0.98549 -0.0552325 -0.00232535 -0.160477" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0782353 0.0311701 0.001" pos="0.339709 -0.356549 0.68507" quat="0.711488 -0.652795 -0.116484 -0.232541" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0686929 0.0220606 0.001" pos="-0.298956 -0.385082 0.632238" quat="0.180183 0.170603 0.198763 -0.948115" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.105919 0.0464188 0.001" pos="0.185024 -0.44787 0.842032" quat="0.828943 -0.435587 -0.194934 -0.291749" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.112199 0.0415264 0.001" pos="0.383502 -0.753845 0.693643" quat="0.941854 0.0505588 0.294137 -0.1544" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0603684 0.0268581 0.001" pos="-0.341512 -0.555436 0.748792" quat="0.368005 -0.128225 0.129478 -0.911793" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.100572 0.0451013 0.001" pos="0.344319 -0.366594 0.73404" quat="0.839763 -0.0250494 -0.111252 0.530842" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0681886 0.0228786 0.001" pos="-0.242704 -0.2707 0.573743" quat="0.516571 -0.239383 0.484438 0.664207" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.114089 0.045458 0.001" pos="-0.36122 -0.432602 0.664483" quat="0.383605 -0.0938656 0.315723 0.86276" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0783293 -0.332421 0.3" quat="0.952056 0 0 -0.305924" material="board"/>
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
    <body name="avocado" pos="0.0316707 -0.372421 0.541095" quat="0.99305 0.0900615 0.0757669 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.019375 0.019375 0.0251711" pos="0 0 -0.00893915" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128542 0.0128542 0.0223547" pos="0 0 0.0117556" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0321103 0.00217479 0.000989137 0.0489925" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00217479 0.000989137 0.0489925 0.00869917 0.00395655 0.0658746" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00869917 0.00395655 0.0658746 0.0195731 0.00890223 0.0827568" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0467665 -0.104454 0.558863" xyaxes="-0.998417 0.0562453 0 -0.00371534 -0.0659514 0.997816" fovy="69.4"/>
  </worldbody>
</mujoco>
