<mujoco model="hard-v2-262">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.327207" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.327207 -0.043753 -0.629631 0.592987" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.043753 -0.629631 0.592987 -0.174185 -0.641003 0.765854" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.174185 -0.641003 0.765854 -0.232919 -0.701612 0.913501" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.174185 -0.641003 0.765854 -0.288048 -0.609043 0.837845" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.043753 -0.629631 0.592987 -0.151707 -0.628869 0.798552" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.151707 -0.628869 0.798552 -0.174074 -0.616624 0.936351" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.151707 -0.628869 0.798552 -0.253041 -0.62211 0.900788" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.043753 -0.629631 0.592987 -0.155376 -0.712132 0.708412" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.155376 -0.712132 0.708412 -0.199111 -0.808233 0.773239" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.155376 -0.712132 0.708412 -0.229828 -0.799214 0.778455" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.327207 0.0809778 -0.558731 0.541668" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0809778 -0.558731 0.541668 0.109111 -0.505894 0.70656" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.109111 -0.505894 0.70656 0.175611 -0.472233 0.802411" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.109111 -0.505894 0.70656 0.0872931 -0.481835 0.818765" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.109111 -0.505894 0.70656 0.0992496 -0.426275 0.795359" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0809778 -0.558731 0.541668 0.0950667 -0.499072 0.687856" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0950667 -0.499072 0.687856 0.0946957 -0.493158 0.799834" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0950667 -0.499072 0.687856 0.158186 -0.497511 0.795474" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.327207 -0.0194425 -0.406889 0.539383" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0194425 -0.406889 0.539383 0.0199705 -0.299002 0.626504" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0194425 -0.406889 0.539383 -0.0781595 -0.301744 0.61691" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0194425 -0.406889 0.539383 -0.0772549 -0.302147 0.625776" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.003" fromto="0.102655 -0.453767 0.764696 0.0538 -0.349071 0.665398" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113762 0.0406261 0.001" pos="-0.275344 -0.658808 0.941664" quat="0.56642 -0.352309 -0.467394 -0.580163" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0987734 0.0395698 0.001" pos="0.00567948 -0.55549 0.828142" quat="0.346181 -0.0704996 -0.177402 -0.918541" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122014 0.05 0.001" pos="-0.193012 -0.260302 0.554747" quat="0.191687 -0.210064 0.14487 0.947703" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114198 0.0446231 0.001" pos="0.0881784 -0.48825 0.883131" quat="0.143014 -0.470076 -0.211137 -0.844983" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.106192 0.0325375 0.001" pos="-0.0017192 -0.450226 0.851799" quat="-0.052651 -0.278319 0.424874 -0.859796" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124718 0.0389966 0.001" pos="-0.249747 -0.500061 0.945097" quat="0.419913 0.227355 0.345584 0.807808" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0854778 0.0380892 0.001" pos="-0.0509875 -0.232979 0.617158" quat="0.400515 -0.0249609 -0.0189764 0.915754" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0805725 0.0354255 0.001" pos="0.149172 -0.349482 0.768068" quat="0.817556 -0.304593 -0.00741872 0.488641" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0579904 0.0211072 0.001" pos="-0.197164 -0.825658 0.713519" quat="0.638948 0.305753 0.0318592 -0.705157" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.112328 0.0361737 0.001" pos="-0.34412 -0.70229 0.789391" quat="0.338754 0.133205 -0.0782278 -0.928107" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0809364 0.0342313 0.001" pos="-0.288058 -0.626207 0.929688" quat="0.481311 -0.496365 -0.409392 -0.595281" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101345 0.0442806 0.001" pos="0.138777 -0.574013 0.855884" quat="0.725733 0.41724 -0.496693 -0.229169" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0878934 0.0357 0.001" pos="-0.239015 -0.790207 0.880541" quat="0.190307 0.647408 -0.145094 0.723598" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107141 0.045115 0.001" pos="0.121578 -0.335058 0.66493" quat="0.966639 0.0971542 -0.231569 -0.0504522" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0888884 0.0325739 0.001" pos="0.195103 -0.499695 0.819974" quat="0.906624 -0.401481 -0.103175 -0.0787459" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0513489 0.0199486 0.001" pos="0.141686 -0.421801 0.820029" quat="0.541943 0.055062 -0.304956 0.781196" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0885878 0.0368454 0.001" pos="-0.175071 -0.322419 0.65319" quat="0.118364 -0.117685 -0.148849 -0.974671" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0639836 0.0278759 0.001" pos="-0.311036 -0.599576 0.764921" quat="0.0978885 -0.362351 -0.0814135 0.923305" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0537189 0.0228917 0.001" pos="0.104458 -0.558557 0.810342" quat="0.752628 0.0658955 -0.250921 -0.605185" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0423778 0.0189781 0.001" pos="-0.253935 -0.605581 0.828055" quat="0.0973965 -0.280487 -0.294149 0.90847" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0597367 0.0228651 0.001" pos="0.0521671 -0.391275 0.753786" quat="0.403723 -0.0925692 0.184565 0.891277" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.04612 0.0170574 0.001" pos="-0.086514 -0.262221 0.583561" quat="0.615562 -0.103359 0.360505 0.693135" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0913901 0.028187 0.001" pos="-0.178252 -0.322301 0.652462" quat="0.0696165 -0.143166 0.190551 -0.968683" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0915585 0.0360736 0.001" pos="-0.0059849 -0.461703 0.772648" quat="0.139025 -0.0303492 -0.210736 0.96713" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0507942 0.022585 0.001" pos="-0.176856 -0.55164 0.94626" quat="0.668014 -0.180593 -0.291294 0.660524" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0442359 0.0173041 0.001" pos="-0.256566 -0.566327 0.913651" quat="0.657008 -0.0335745 -0.258904 0.707235" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0995047 0.0439646 0.001" pos="0.114654 -0.251246 0.58331" quat="0.930957 0.216258 0.241596 0.16788" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0609229 0.0229165 0.001" pos="0.0299993 -0.529058 0.783887" quat="0.21337 -0.166188 0.12069 -0.955138" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10215 0.0342128 0.001" pos="-0.284531 -0.730419 0.919136" quat="0.580489 -0.000823083 -0.183532 -0.793314" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.124128 0.05 0.001" pos="-0.212564 -0.483848 0.952019" quat="0.598154 0.0623054 -0.0109205 0.79888" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0488775 0.0172194 0.001" pos="-0.242854 -0.849121 0.740772" quat="0.460534 0.431216 -0.0819301 -0.771523" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0631666 0.0241125 0.001" pos="-0.311329 -0.656579 0.865452" quat="0.224941 0.205709 -0.0195111 -0.95221" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0509349 0.0171484 0.001" pos="-0.196037 -0.754235 0.928263" quat="0.83623 -0.283556 0.0250687 -0.468708" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0780991 0.0288626 0.001" pos="0.00869056 -0.466696 0.77999" quat="0.0725089 0.179219 0.520746 0.831533" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0933222 0.0366822 0.001" pos="-0.12324 -0.525015 0.963044" quat="0.851435 -0.0952681 -0.202296 0.474405" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0470703 0.0153521 0.001" pos="0.165907 -0.415114 0.789532" quat="0.671253 -0.223281 -0.235869 0.666281" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0785645 0.0326949 0.001" pos="-0.029248 -0.230683 0.593616" quat="0.50454 -0.0153458 0.245106 0.827724" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.12378 0.0405751 0.001" pos="0.152743 -0.612576 0.837872" quat="0.838119 -0.0816013 -0.12435 -0.524819" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0626874 0.0251664 0.001" pos="-0.331868 -0.660666 0.809418" quat="0.351805 -0.0264579 0.415067 -0.838602" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0767903 0.0273637 0.001" pos="0.16064 -0.552011 0.81689" quat="0.865532 0.331525 -0.264991 -0.265943" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0873995 0.0352285 0.001" pos="0.149755 -0.409371 0.817728" quat="0.876286 0.0304604 -0.0968968 0.470962" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108805 0.0385632 0.001" pos="-0.107108 -0.402779 0.672489" quat="0.168808 -0.45884 0.0104387 -0.872273" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0875048 0.0348835 0.001" pos="-0.253026 -0.877948 0.717054" quat="0.620716 0.0394512 0.441404 -0.646775" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.116199 0.0412068 0.001" pos="-0.320615 -0.7848 0.779022" quat="0.0211918 0.0688173 -0.0235311 0.997127" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0807007 0.0248408 0.001" pos="-0.0164418 -0.235812 0.607777" quat="0.875053 -0.141184 -0.07472 0.45691" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0770586 0.030772 0.001" pos="0.176135 -0.53065 0.784797" quat="0.964734 -0.104382 -0.116278 -0.211833" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.10731 0.0469087 0.001" pos="0.0320314 -0.582881 0.851882" quat="0.432121 -0.280821 0.135434 -0.846209" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0474177 0.0211824 0.001" pos="-0.0773008 -0.31941 0.670242" quat="0.46652 -0.487297 -0.455766 -0.58067" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0597508 0.0227166 0.001" pos="0.133911 -0.483355 0.859776" quat="0.305566 -0.401231 -0.427817 -0.750077" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0516617 0.0196348 0.001" pos="0.13487 -0.441103 0.812872" quat="0.604918 0.151961 -0.206452 0.753896" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0594453 0.0195499 0.001" pos="0.159393 -0.382457 0.793156" quat="0.94148 0.132513 0.0585481 0.304349" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.083927 0.0264934 0.001" pos="-0.270756 -0.780723 0.68839" quat="0.157705 0.281362 0.0749301 -0.943583" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0709028 0.0282394 0.001" pos="-0.31697 -0.534706 0.808953" quat="0.532872 -0.178589 0.0196844 0.826901" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10894 0.0349953 0.001" pos="-0.295354 -0.604854 0.942536" quat="0.392014 0.243451 0.026324 0.886772" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.097361 0.0376946 0.001" pos="-0.280846 -0.760639 0.868404" quat="0.48393 0.168306 -0.65378 0.556827" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0871461 0.0351272 0.001" pos="-0.1538 -0.697033 0.973012" quat="0.930097 0.0619702 -0.360981 0.0277714" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.105973 0.0327709 0.001" pos="0.0157741 -0.244084 0.632397" quat="0.906524 0.0648591 -0.132991 0.395375" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.119979 0.0418825 0.001" pos="0.0124025 -0.369684 0.813037" quat="0.420364 -0.214192 -0.359701 0.805003" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0762411 0.023219 0.001" pos="-0.158378 -0.301151 0.582858" quat="0.0969891 -0.123038 0.212097 0.964609" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0659278 0.0285463 0.001" pos="-0.270388 -0.796259 0.809645" quat="0.0666245 0.23491 0.0401369 0.9689" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107913 0.0428869 0.001" pos="-0.275841 -0.711697 0.876415" quat="0.544206 -0.144422 -0.361349 -0.743242" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0931145 0.0342853 0.001" pos="0.181326 -0.494061 0.870699" quat="0.96689 -0.00101367 -0.24834 -0.0587365" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0604685 0.0219892 0.001" pos="0.216891 -0.451864 0.782605" quat="0.917275 0.218037 0.162156 0.291157" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0677913 0.0238442 0.001" pos="0.104343 -0.40902 0.779812" quat="0.675477 0.308635 0.241944 0.624451" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0655162 0.0279579 0.001" pos="-0.125241 -0.313324 0.561368" quat="0.122442 -0.246549 -0.176781 0.944971" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0793391 0.02519 0.001" pos="-0.256639 -0.754876 0.804193" quat="0.148052 0.290635 -0.171254 0.929669" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.123236 0.0470339 0.001" pos="0.257605 -0.575006 0.790648" quat="0.790106 -0.49064 0.13999 -0.339717" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0508584 0.0166696 0.001" pos="-0.243973 -0.761797 0.762871" quat="0.0481174 0.129319 -0.027291 0.990059" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0910331 0.0345277 0.001" pos="-0.0826783 -0.359339 0.699339" quat="0.507016 -0.364037 -0.508054 -0.593543" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.109779 0.0334141 0.001" pos="-0.0805739 -0.23658 0.517436" quat="0.590737 -0.265727 0.184091 0.739276" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116174 0.04274 0.001" pos="-0.304513 -0.598337 0.915819" quat="0.339506 0.21774 0.0814706 0.911421" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.121999 0.0497704 0.001" pos="-0.20307 -0.335576 0.642792" quat="0.0707923 -0.133484 0.118983 -0.981333" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0563363 0.023744 0.001" pos="-0.319798 -0.663338 0.871502" quat="0.526646 0.010268 -0.461849 -0.713607" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100882 0.0329197 0.001" pos="-0.181092 -0.27416 0.571385" quat="0.118071 -0.20477 -0.0210944 0.971434" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0754525 0.0312885 0.001" pos="-0.153694 -0.320431 0.583278" quat="0.0536977 -0.0765632 0.292491 0.951685" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0614367 0.0252241 0.001" pos="-0.214207 -0.66317 0.941672" quat="0.501734 -0.597874 -0.0864952 -0.619134" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0533317 0.0194998 0.001" pos="0.196577 -0.466457 0.745762" quat="0.905779 0.330312 0.189573 0.185795" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0990386 0.0349268 0.001" pos="-0.143194 -0.901301 0.742083" quat="0.854724 0.0978474 0.0937207 -0.501089" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0739389 0.0332393 0.001" pos="-0.16697 -0.749166 0.946707" quat="0.626136 -0.686333 0.0694854 -0.363419" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0847814 0.0284158 0.001" pos="-0.117797 -0.368746 0.659872" quat="0.101022 -0.419718 0.0933053 -0.897176" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.120606 0.05 0.001" pos="0.106864 -0.363342 0.801502" quat="0.555809 0.20367 0.0317336 0.805349" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.116434 0.0375636 0.001" pos="-0.0618065 -0.192281 0.559198" quat="0.701952 -0.234899 0.116088 0.662276" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0813716 0.0306881 0.001" pos="0.205794 -0.576915 0.78191" quat="0.857196 -0.223243 0.123754 -0.447284" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0738111 0.0247279 0.001" pos="-0.15996 -0.319406 0.608847" quat="0.0309447 0.00144262 -0.221558 -0.974655" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0947708 0.0353179 0.001" pos="-0.326139 -0.702909 0.83995" quat="0.448672 -0.047243 -0.101281 -0.886681" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0510949 0.0223492 0.001" pos="-0.193695 -0.845853 0.803578" quat="0.867425 -0.00719165 -0.238107 -0.436839" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106687 0.0382485 0.001" pos="0.0251557 -0.586882 0.832617" quat="0.434378 -0.159864 -0.00226287 -0.886428" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0933939 0.0388429 0.001" pos="0.221367 -0.564263 0.789139" quat="0.7039 0.572807 -0.341934 -0.243925" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0734499 0.0238413 0.001" pos="-0.219739 -0.689299 0.957716" quat="0.486103 0.0745838 -0.369432 -0.788455" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.118749 0.0426681 0.001" pos="-0.270386 -0.8838 0.689605" quat="0.474027 0.0846589 0.529613 -0.698314" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0750177 0.026371 0.001" pos="-0.0754077 -0.331788 0.702429" quat="0.39377 -0.557815 -0.3137 -0.659834" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.121693 0.05 0.001" pos="0.00804601 -0.228003 0.693173" quat="0.899012 -0.0842719 -0.335469 0.268582" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.105319 0.0441613 0.001" pos="-0.0716748 -0.566368 0.962984" quat="0.86441 -0.40894 -0.265349 0.123098" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0461659 0.015 0.001" pos="-0.249868 -0.693012 0.809626" quat="0.164552 0.212305 -0.393618 -0.879155" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0991501 0.0428212 0.001" pos="-0.313493 -0.755019 0.842307" quat="0.21112 0.298255 -0.00980463 0.930793" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0600261 0.0211267 0.001" pos="-0.240272 -0.567921 0.951082" quat="0.730913 0.225525 -0.279504 0.580329" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0688992 0.0295668 0.001" pos="-0.184397 -0.53726 0.918936" quat="0.624044 0.147702 0.0781265 0.763315" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0569665 0.0252804 0.001" pos="0.204999 -0.549991 0.78573" quat="0.916386 0.00832435 0.0431019 -0.39788" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0457013 0.0167497 0.001" pos="-0.036059 -0.267186 0.65344" quat="0.904006 0.14868 -0.194416 0.350528" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.047396 0.0178061 0.001" pos="-0.283376 -0.565237 0.882031" quat="0.733087 -0.00517678 -0.48636 0.475405" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0913677 0.0383353 0.001" pos="0.152701 -0.353107 0.747354" quat="0.851388 -0.13528 0.100466 0.496734" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.11008 0.0342164 0.001" pos="0.142505 -0.613353 0.823018" quat="0.686136 -0.117789 -0.157892 -0.700295" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0454072 0.0156548 0.001" pos="-0.133693 -0.290743 0.607508" quat="0.0671001 -0.168375 -0.17495 0.96775" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0842224 0.035118 0.001" pos="-0.161692 -0.775832 0.831596" quat="0.795764 -0.0291149 -0.577307 -0.180634" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0666631 0.0231701 0.001" pos="0.034528 -0.440931 0.80914" quat="0.350137 0.0941569 -0.0408684 0.931058" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.100302 0.0433715 0.001" pos="-0.276443 -0.528552 0.844669" quat="0.459556 0.153833 0.425988 0.763988" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0707709 0.0283594 0.001" pos="-0.137744 -0.862985 0.789605" quat="0.850537 0.351909 -0.253511 -0.297453" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0792777 0.0291421 0.001" pos="-0.228064 -0.864104 0.716336" quat="0.540674 0.393465 -0.039257 -0.742506" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0837159 0.037558 0.001" pos="-0.193622 -0.823704 0.671035" quat="0.440494 0.449532 -0.0587121 -0.77488" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0945545 0.0333243 0.001" pos="-0.0791257 -0.209069 0.568025" quat="0.445036 -0.541669 -0.229527 0.675171" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.103209 0.0334071 0.001" pos="0.0792022 -0.524245 0.839557" quat="0.452597 -0.282013 -0.56918 -0.625827" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0804765 0.0270317 0.001" pos="0.180872 -0.587652 0.80515" quat="0.799888 0.0333897 -0.134904 -0.583836" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0550638 0.023436 0.001" pos="0.219564 -0.526109 0.778708" quat="0.952963 -0.185628 0.153224 -0.184191" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.122869 0.0383598 0.001" pos="0.00688153 -0.342205 0.744385" quat="0.39519 -0.071157 0.221708 0.888598" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0658468 0.0207145 0.001" pos="0.158882 -0.461534 0.849343" quat="0.859338 -0.450019 -0.241978 0.0216548" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0519223 0.018757 0.001" pos="-0.258355 -0.55915 0.796229" quat="0.599156 0.0637624 0.221908 0.766618" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0832305 0.0271295 0.001" pos="0.00848649 -0.409958 0.778885" quat="0.157375 0.056092 0.29089 0.942056" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0514143 0.0182211 0.001" pos="0.139627 -0.538268 0.818669" quat="0.813531 0.420039 -0.308306 -0.25823" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.114772 0.0437292 0.001" pos="-0.188382 -0.264236 0.559595" quat="0.139669 -0.236252 -0.0437903 0.960604" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.107602 0.0433002 0.001" pos="-0.201135 -0.812065 0.891759" quat="0.42683 -0.640979 -0.261857 -0.581715" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0876839 0.0294619 0.001" pos="-0.177986 -0.873681 0.826529" quat="0.74282 -0.447943 -0.0152304 -0.497327" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0429139 0.015 0.001" pos="-0.00646909 -0.272221 0.584277" quat="0.578996 -0.0919016 0.231751 0.776279" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.056238 0.020867 0.001" pos="-0.148509 -0.298893 0.606062" quat="0.0393451 -0.0684693 0.260718 0.96218" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0844236 0.0300943 0.001" pos="0.190364 -0.400332 0.797453" quat="0.752798 0.618763 0.0604449 0.216273" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.11174 0.0429175 0.001" pos="-0.199459 -0.286251 0.596172" quat="0.0127459 -0.133155 -0.383498 0.913803" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0699881 0.0312909 0.001" pos="-0.15604 -0.705274 0.937404" quat="0.941607 -0.0310904 -0.318635 -0.10431" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0833008 0.0322205 0.001" pos="0.0121803 -0.294726 0.631459" quat="0.90579 -0.00973919 -0.287597 0.311026" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0865632 0.0261644 0.001" pos="-0.0133824 -0.296391 0.67924" quat="0.74665 0.431792 -0.314109 0.396743" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0744042 0.0297833 0.001" pos="-0.185503 -0.665745 0.979336" quat="0.822624 0.290406 -0.334278 0.356668" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0630314 0.0279994 0.001" pos="-0.322044 -0.672456 0.859049" quat="0.441616 -0.21039 0.0458904 -0.87098" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0964015 0.0343315 0.001" pos="-0.250967 -0.601027 0.94084" quat="0.57045 0.171956 -0.26908 0.756712" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0438097 0.0183601 0.001" pos="-0.214424 -0.657762 0.948104" quat="0.355767 -0.174269 0.161849 -0.903806" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0906212 0.0280169 0.001" pos="0.0834578 -0.333204 0.747985" quat="0.563912 -0.327485 -0.0419148 0.756968" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0633906 0.0232748 0.001" pos="-0.0304155 -0.247493 0.600661" quat="0.8539 0.178491 0.151253 0.464886" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0542215 0.0205675 0.001" pos="-0.114077 -0.64754 0.938583" quat="0.790352 -0.525408 -0.0708611 -0.307031" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.116374 0.0402579 0.001" pos="0.0314954 -0.604513 0.786327" quat="0.50873 0.00289758 -0.288657 -0.811087" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.123455 0.05 0.001" pos="0.0245567 -0.36086 0.704903" quat="0.364471 -0.284542 -0.187018 0.86673" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0520087 0.0198916 0.001" pos="-0.284508 -0.814048 0.742675" quat="-0.0196753 0.302659 -0.421263 -0.854721" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0658533 -0.324552 0.3" quat="0.923049 0 0 -0.384683" material="board"/>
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
    <body name="avocado" pos="0.0441467 -0.364552 0.586687" quat="0.995385 -0.0817394 -0.0502664 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205008 0.0205008 0.0232943" pos="0 0 -0.00362677" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016954 0.016954 0.0221517" pos="0 0 0.00476944" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0249211 0.00195648 0.000282754 0.0428856" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00195648 0.000282754 0.0428856 0.00782592 0.00113102 0.0608502" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00782592 0.00113102 0.0608502 0.0176083 0.00254479 0.0788147" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0613812 0.0347609 0.576599" xyaxes="-0.999436 0.033575 0 0.000691982 0.0205984 0.999788" fovy="69.4"/>
  </worldbody>
</mujoco>
