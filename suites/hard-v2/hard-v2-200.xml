<mujoco model="hard-v2-200">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.290376" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.290376 0.0521442 -0.475531 0.481523" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0521442 -0.475531 0.481523 0.0578983 -0.393396 0.579967" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0578983 -0.393396 0.579967 0.106549 -0.334284 0.64027" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0578983 -0.393396 0.579967 0.0600027 -0.362005 0.656767" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0521442 -0.475531 0.481523 0.0555415 -0.399519 0.581977" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0555415 -0.399519 0.581977 0.0313369 -0.33479 0.64202" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0555415 -0.399519 0.581977 0.0655619 -0.327465 0.613091" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.290376 -0.148437 -0.506095 0.516811" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.148437 -0.506095 0.516811 -0.173997 -0.501491 0.686621" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.173997 -0.501491 0.686621 -0.163008 -0.522383 0.807204" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.173997 -0.501491 0.686621 -0.167243 -0.521754 0.789001" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.173997 -0.501491 0.686621 -0.193969 -0.438989 0.805379" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.148437 -0.506095 0.516811 -0.228707 -0.530756 0.681407" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.228707 -0.530756 0.681407 -0.240312 -0.570119 0.810431" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.228707 -0.530756 0.681407 -0.336222 -0.499083 0.774745" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.290376 0.0806257 -0.591783 0.493247" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0806257 -0.591783 0.493247 0.151022 -0.595619 0.638476" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.151022 -0.595619 0.638476 0.163378 -0.581749 0.742479" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.151022 -0.595619 0.638476 0.22755 -0.65443 0.716696" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0806257 -0.591783 0.493247 0.205266 -0.614328 0.609999" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.205266 -0.614328 0.609999 0.251185 -0.677686 0.700527" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.205266 -0.614328 0.609999 0.25852 -0.678554 0.69596" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.003" fromto="0.0600027 -0.362005 0.656767 -0.0283212 -0.337516 0.655378" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.111835 0.0337243 0.001" pos="-0.109041 -0.420739 0.838726" quat="0.853165 -0.040476 -0.252903 0.454436" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0654296 0.0288035 0.001" pos="-0.268842 -0.453809 0.790238" quat="-0.00566468 -0.0764266 0.104853 -0.99153" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.100811 0.0441818 0.001" pos="-0.278403 -0.52348 0.770701" quat="0.0870855 -0.1529 -0.159644 -0.971366" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0408891 0.015 0.001" pos="-0.254017 -0.604733 0.748083" quat="0.465352 0.337426 -0.429072 -0.69677" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100895 0.0331914 0.001" pos="-0.273095 -0.389627 0.738424" quat="0.324435 -0.140048 -0.12841 0.926628" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0580508 0.0235091 0.001" pos="-0.187521 -0.619578 0.817557" quat="0.889327 -0.263707 0.044079 -0.370962" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0828364 0.0369754 0.001" pos="-0.366294 -0.582113 0.744725" quat="0.405679 -0.00575773 0.00230732 -0.913994" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0548621 0.0178578 0.001" pos="0.236612 -0.625532 0.779652" quat="0.599758 0.452928 -0.312577 0.580898" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0675062 0.0247607 0.001" pos="0.114852 -0.348629 0.632753" quat="0.860302 0.393269 -0.117545 0.302328" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.103713 0.0452439 0.001" pos="-0.23101 -0.436974 0.842284" quat="0.48102 0.00683733 -0.455905 0.748814" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0596798 0.0198639 0.001" pos="-0.325168 -0.435272 0.811934" quat="0.754998 -0.0631454 -0.374498 0.534549" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.080791 0.033553 0.001" pos="0.229786 -0.760929 0.666389" quat="0.575906 0.300721 -0.190561 -0.735925" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.107319 0.0438155 0.001" pos="-0.307751 -0.455136 0.77466" quat="0.0273569 0.0585907 0.0486852 0.996719" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.116682 0.05 0.001" pos="-0.357546 -0.369144 0.775826" quat="0.626962 -0.161094 -0.195823 0.736628" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0727117 0.0266283 0.001" pos="0.185791 -0.329125 0.606641" quat="0.948631 0.2583 0.182701 0.000342538" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0760385 0.0232344 0.001" pos="0.317859 -0.686545 0.630058" quat="0.901839 0.338786 0.130409 -0.234317" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0413322 0.0182101 0.001" pos="0.197933 -0.674432 0.692877" quat="0.32111 -0.259611 -0.254855 -0.87438" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0508962 0.0169116 0.001" pos="0.123785 -0.53159 0.742239" quat="0.334155 0.317409 0.423208 0.780056" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0655 0.0226435 0.001" pos="0.314191 -0.668516 0.639317" quat="0.936647 0.300783 0.123568 -0.1302" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.112213 0.0489201 0.001" pos="0.00516792 -0.374436 0.759882" quat="0.599377 -0.193823 -0.625239 -0.460712" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.059142 0.023631 0.001" pos="0.281079 -0.679223 0.673459" quat="0.92302 -0.157581 0.322173 -0.139306" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0672099 0.0230483 0.001" pos="-0.213965 -0.639236 0.777438" quat="0.721436 -0.34996 0.27004 -0.533046" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0453237 0.0177512 0.001" pos="-0.252535 -0.424553 0.806203" quat="0.0946028 0.0750138 0.571445 0.81171" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0543589 0.021414 0.001" pos="-0.242485 -0.636202 0.796074" quat="0.691053 0.0156315 0.0282868 -0.722081" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119809 0.047101 0.001" pos="0.104182 -0.35599 0.741579" quat="0.861134 0.0362062 -0.50687 0.0148316" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.100743 0.0393501 0.001" pos="0.182448 -0.726571 0.768787" quat="0.169785 -0.377555 0.145304 -0.898617" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104657 0.0415396 0.001" pos="-0.000808778 -0.239319 0.577447" quat="0.580112 -0.17072 0.241806 0.758851" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0574594 0.0238655 0.001" pos="0.138311 -0.644142 0.764315" quat="0.576878 -0.0343623 -0.317671 -0.751742" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0548037 0.018336 0.001" pos="-0.247715 -0.60972 0.712957" quat="0.5764 0.234796 -0.241742 -0.744443" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0542424 0.018983 0.001" pos="-0.215488 -0.565063 0.821993" quat="0.347782 -0.00913007 -0.283592 -0.893611" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0560158 0.021964 0.001" pos="-0.219535 -0.566291 0.783878" quat="0.353643 0.120514 -0.497289 -0.783018" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0747347 0.0285652 0.001" pos="-0.140157 -0.368546 0.799875" quat="0.824837 -0.341133 -0.159644 0.421646" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0440125 0.0173051 0.001" pos="0.151425 -0.336535 0.606528" quat="0.972353 -0.101685 0.187789 0.0944742" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115534 0.05 0.001" pos="0.169385 -0.720099 0.813358" quat="0.201597 -0.486376 0.172077 -0.832578" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.070206 0.0236171 0.001" pos="-0.0466107 -0.352239 0.659209" quat="0.0898888 -0.128869 -0.244468 -0.956843" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.11398 0.0430042 0.001" pos="-0.28044 -0.560537 0.844484" quat="0.113122 -0.178798 0.225559 -0.950977" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0924992 0.0284233 0.001" pos="0.0234023 -0.261665 0.644582" quat="0.548316 -0.17063 -0.147247 0.805328" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0790055 0.0321731 0.001" pos="-0.316717 -0.444949 0.682334" quat="0.497315 -0.0580889 0.27622 0.820369" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0541427 0.0231079 0.001" pos="-0.213455 -0.633831 0.810819" quat="0.818436 -0.156146 0.100318 -0.5438" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0569345 0.0187369 0.001" pos="-0.340102 -0.428165 0.786151" quat="0.687465 -0.0206356 -0.136729 0.712931" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.070692 0.0234986 0.001" pos="0.0974227 -0.371537 0.707267" quat="0.67833 -0.247041 -0.56868 -0.394261" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0944458 0.0305876 0.001" pos="-0.079452 -0.573571 0.753055" quat="0.95504 -0.0487208 -0.0259281 -0.291295" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0573661 0.0191846 0.001" pos="-0.214938 -0.475864 0.813969" quat="0.338353 0.205382 -0.0846657 0.914422" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0601851 0.0211859 0.001" pos="-0.39477 -0.476833 0.733153" quat="0.118281 -0.310888 -0.12008 0.935382" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0501165 0.0154286 0.001" pos="0.295766 -0.632429 0.709191" quat="0.926759 -0.052939 -0.256823 0.268992" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0879847 0.0312201 0.001" pos="0.287467 -0.707629 0.654663" quat="0.76052 0.481396 0.102018 -0.423627" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0666446 0.0283841 0.001" pos="0.3295 -0.656371 0.709366" quat="0.988662 -0.0464948 -0.0608251 0.129176" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0767432 0.0308358 0.001" pos="-0.199519 -0.50166 0.87215" quat="0.415095 -0.545394 0.0749976 -0.724305" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0990707 0.0384313 0.001" pos="0.323938 -0.643082 0.601966" quat="0.860676 -0.491287 0.133372 -0.00932218" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0922152 0.0398858 0.001" pos="-0.013325 -0.286676 0.647856" quat="0.348173 -0.194348 -0.432608 0.808613" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0461294 0.0174205 0.001" pos="0.197753 -0.701048 0.735867" quat="0.419727 -0.345734 0.201463 -0.814684" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0668522 0.0225149 0.001" pos="0.242567 -0.577809 0.735828" quat="0.996968 -0.0373576 -0.0585873 0.0350198" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0560804 0.0168689 0.001" pos="-0.3786 -0.551194 0.762922" quat="0.368204 0.0914515 -0.138043 -0.914881" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0506074 0.0224478 0.001" pos="-0.340045 -0.537322 0.827919" quat="0.507321 -0.46205 -0.150656 -0.711644" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108901 0.0388997 0.001" pos="0.291945 -0.592879 0.770487" quat="0.776876 0.310372 -0.260689 0.481845" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0835469 0.0314819 0.001" pos="0.327271 -0.648508 0.630238" quat="0.838894 0.532845 0.0847763 -0.0717332" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0719372 0.0257344 0.001" pos="0.0774022 -0.284495 0.627924" quat="0.734488 -0.251307 -0.113473 0.620077" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112051 0.0344728 0.001" pos="0.151789 -0.636087 0.751158" quat="-0.0773083 0.458891 0.178898 0.866855" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0482965 0.015394 0.001" pos="-0.276813 -0.526795 0.838664" quat="0.456868 0.0542499 -0.393666 0.795836" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0416584 0.015 0.001" pos="0.258052 -0.670394 0.674724" quat="0.852988 0.360887 0.190267 -0.32553" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0959451 0.0426604 0.001" pos="-0.162409 -0.617718 0.72682" quat="0.701042 -0.216768 0.16126 -0.659959" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.108671 0.0355715 0.001" pos="0.341303 -0.693236 0.622698" quat="0.907437 -0.343562 0.218501 -0.103831" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0664833 0.0205314 0.001" pos="-0.40213 -0.486377 0.729068" quat="-0.0433657 -0.298173 -0.392591 0.868956" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0802717 0.0338454 0.001" pos="-0.195392 -0.473889 0.776971" quat="0.679522 0.482816 -0.0182464 0.552092" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0948723 0.0301884 0.001" pos="0.136116 -0.420852 0.706151" quat="0.900339 0.191103 -0.326139 -0.215643" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0528708 0.0165332 0.001" pos="0.0721759 -0.299382 0.638612" quat="0.757954 -0.129794 -0.0129883 0.639133" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0788252 0.0298631 0.001" pos="0.172455 -0.686784 0.716226" quat="0.30023 -0.286439 -0.221098 -0.88257" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104336 0.0467657 0.001" pos="-0.281481 -0.537487 0.794764" quat="0.0877636 -0.146551 0.0198718 -0.985102" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0431899 0.0183584 0.001" pos="0.298419 -0.711126 0.668883" quat="0.773975 0.493758 0.0496888 -0.393316" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0554198 0.0240066 0.001" pos="-0.165522 -0.454765 0.814656" quat="0.432872 0.556195 0.320953 0.63266" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.120554 0.0371275 0.001" pos="0.162101 -0.454407 0.701251" quat="0.716503 0.0784015 0.00338559 0.693156" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119257 0.0398152 0.001" pos="-0.0800749 -0.276327 0.595175" quat="0.16381 -0.241343 -0.281716 0.914087" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0705416 0.0266522 0.001" pos="-0.193602 -0.597024 0.783107" quat="0.571247 0.112614 -0.248566 -0.774087" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0810992 0.0361122 0.001" pos="-0.217089 -0.504393 0.871885" quat="0.556673 -0.264245 -0.270473 -0.739685" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0965155 0.03724 0.001" pos="-0.260954 -0.371344 0.754094" quat="0.398082 -0.143079 -0.0568926 0.904335" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0745328 0.0282932 0.001" pos="0.0222888 -0.288884 0.628776" quat="0.513608 -0.16891 -0.175018 0.822828" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118399 0.0490645 0.001" pos="0.2001 -0.663895 0.81249" quat="0.192726 0.503199 -0.224164 0.812034" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117285 0.0394672 0.001" pos="-0.248222 -0.691359 0.768084" quat="0.637414 -0.228722 0.292838 -0.675007" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0705879 0.0225672 0.001" pos="0.145636 -0.499958 0.743956" quat="0.545304 0.325736 0.299692 0.711846" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.122185 0.0397245 0.001" pos="-0.0118174 -0.446511 0.737515" quat="0.486526 -0.0391025 -0.550472 -0.677306" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.12338 0.0430616 0.001" pos="-0.0497435 -0.256092 0.640652" quat="0.237219 0.164624 0.225873 0.93038" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.101231 0.0319635 0.001" pos="0.130926 -0.39575 0.724728" quat="0.801601 -0.128197 -0.484921 -0.325351" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0876891 0.0326943 0.001" pos="-0.317588 -0.508801 0.818453" quat="0.166512 0.288115 0.385864 0.860449" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0559546 0.016947 0.001" pos="0.227577 -0.648124 0.743779" quat="0.519824 0.302498 -0.570416 0.559377" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0489985 0.0168927 0.001" pos="0.0672727 -0.310149 0.620539" quat="0.745542 -0.0817762 0.0270328 0.66087" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110912 0.0341853 0.001" pos="-0.12245 -0.335479 0.800437" quat="0.884886 0.0313345 0.0385795 0.463148" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0743346 0.0265088 0.001" pos="-0.197548 -0.508085 0.855045" quat="0.605948 -0.313775 -0.242401 -0.689648" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0553396 0.0191094 0.001" pos="-0.393278 -0.505768 0.736148" quat="0.0925884 0.250963 0.186285 -0.94538" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.10292 0.0373327 0.001" pos="-0.355569 -0.567219 0.822751" quat="-0.0249468 0.0858023 0.289703 0.952936" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0827956 0.0324906 0.001" pos="0.197906 -0.742396 0.661746" quat="0.546894 0.00165426 -0.00439261 -0.837189" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10046 0.0359787 0.001" pos="-0.00523954 -0.277307 0.623454" quat="0.465354 -0.0636426 -0.0565288 0.881022" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0900728 0.0359218 0.001" pos="0.210888 -0.757082 0.655169" quat="0.59645 0.0498276 0.0288086 -0.800584" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0974984 0.0426583 0.001" pos="-0.319014 -0.425443 0.67943" quat="0.49395 -0.175973 0.0244495 0.851146" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11192 0.0350988 0.001" pos="0.144554 -0.669013 0.792944" quat="0.266648 -0.479798 -0.133401 -0.825165" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.058508 0.0245569 0.001" pos="0.0033371 -0.279424 0.602598" quat="0.554187 0.0492204 0.539948 0.631593" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123849 0.0376109 0.001" pos="0.167761 -0.692729 0.831987" quat="0.28864 -0.468486 -0.178488 -0.81569" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124196 0.0432251 0.001" pos="-0.373522 -0.547004 0.835332" quat="0.00688265 0.138467 0.501293 0.854099" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0682931 0.0298574 0.001" pos="0.0795584 -0.315275 0.563571" quat="0.789896 0.214676 0.345737 0.458743" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0464903 0.0172331 0.001" pos="0.232186 -0.664325 0.649001" quat="0.855249 -0.264852 0.393098 -0.209467" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0787598 0.0305987 0.001" pos="-0.239521 -0.571845 0.82915" quat="0.303078 -0.0140949 -0.348026 -0.88703" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.126734 -0.322304 0.3" quat="0.956648 0 0 -0.291246" material="board"/>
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
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_194" type="sphere" size="0.001" pos="244 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_195" type="sphere" size="0.001" pos="245 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_196" type="sphere" size="0.001" pos="246 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0167338 -0.362304 0.566233" quat="0.99637 -0.0795407 -0.0303392 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179834 0.0179834 0.0208144" pos="0 0 -0.00333899" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0147907 0.0147907 0.0197624" pos="0 0 0.00439101" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221534 -0.000672983 0.00114317 0.0455963" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000672983 0.00114317 0.0455963 -0.00269193 0.00457269 0.0690393" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00269193 0.00457269 0.0690393 -0.00605685 0.0102885 0.0924823" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0517602 -0.00896676 0.58851" xyaxes="-0.990572 -0.136992 0 0.0032582 -0.0235597 0.999717" fovy="69.4"/>
  </worldbody>
</mujoco>
