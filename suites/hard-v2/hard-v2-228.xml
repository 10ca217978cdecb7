<mujoco model="hard-v2-228">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.289633" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.289633 -0.0981183 -0.570537 0.544703" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0981183 -0.570537 0.544703 -0.121676 -0.69379 0.719092" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.121676 -0.69379 0.719092 -0.14598 -0.70717 0.856277" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.121676 -0.69379 0.719092 -0.103905 -0.725594 0.843921" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.121676 -0.69379 0.719092 -0.168521 -0.807471 0.806207" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0981183 -0.570537 0.544703 -0.157884 -0.669758 0.723558" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.157884 -0.669758 0.723558 -0.139751 -0.719285 0.878221" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.157884 -0.669758 0.723558 -0.159867 -0.738318 0.865373" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.157884 -0.669758 0.723558 -0.16487 -0.775273 0.837603" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.289633 0.0593442 -0.568678 0.475881" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0593442 -0.568678 0.475881 0.182891 -0.557885 0.561018" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.182891 -0.557885 0.561018 0.25885 -0.517505 0.592847" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.182891 -0.557885 0.561018 0.242705 -0.512551 0.637695" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.182891 -0.557885 0.561018 0.282129 -0.52595 0.577441" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0593442 -0.568678 0.475881 0.103779 -0.539649 0.599851" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.103779 -0.539649 0.599851 0.108053 -0.551748 0.687085" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.103779 -0.539649 0.599851 0.0998408 -0.494676 0.686987" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.103779 -0.539649 0.599851 0.178153 -0.525281 0.662815" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0593442 -0.568678 0.475881 0.101942 -0.641018 0.578736" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.101942 -0.641018 0.578736 0.103397 -0.688648 0.653179" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.101942 -0.641018 0.578736 0.128712 -0.720992 0.63115" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.101942 -0.641018 0.578736 0.141333 -0.645075 0.653305" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.289633 0.0280951 -0.455019 0.444809" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0280951 -0.455019 0.444809 0.0805102 -0.357379 0.509601" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0805102 -0.357379 0.509601 0.132677 -0.275425 0.534091" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0805102 -0.357379 0.509601 0.10178 -0.308702 0.571698" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0280951 -0.455019 0.444809 -0.0232441 -0.435447 0.558532" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0232441 -0.435447 0.558532 -0.0711934 -0.388227 0.623796" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0232441 -0.435447 0.558532 -0.0640985 -0.436107 0.641528" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0232441 -0.435447 0.558532 -0.0753018 -0.446331 0.63557" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0280951 -0.455019 0.444809 0.0915583 -0.420002 0.519919" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0915583 -0.420002 0.519919 0.154164 -0.396703 0.548413" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0915583 -0.420002 0.519919 0.101434 -0.379652 0.574722" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.0998408 -0.494676 0.686987 0.014711 -0.335483 0.675589" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.106857 0.0344531 0.001" pos="-0.0322222 -0.544601 0.686843" quat="0.705311 -0.395073 -0.0174407 -0.588344" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107259 0.0417321 0.001" pos="0.227213 -0.416439 0.570994" quat="0.625751 -0.402502 -0.211324 0.633853" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.067602 0.0254862 0.001" pos="0.213225 -0.281967 0.551189" quat="0.902279 0.416484 -0.111258 0.007463" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0583759 0.0183553 0.001" pos="-0.0819558 -0.728481 0.885101" quat="0.967611 -0.00105382 -0.202822 -0.150301" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0988919 0.0417981 0.001" pos="0.267401 -0.407382 0.601628" quat="0.753674 -0.200989 0.0436153 0.624241" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0401383 0.015 0.001" pos="-0.214529 -0.770204 0.855113" quat="0.0759638 -0.201849 -0.335388 -0.917061" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0414805 0.015 0.001" pos="0.102872 -0.276527 0.524886" quat="0.741179 0.178375 0.399954 0.508795" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0465203 0.0164752 0.001" pos="0.15681 -0.378782 0.491502" quat="0.848501 0.213749 0.455482 0.163994" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0621444 0.0193788 0.001" pos="-0.0380029 -0.395615 0.671071" quat="0.758819 0.278494 -0.286897 0.514126" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0778583 0.0337041 0.001" pos="0.0715813 -0.394287 0.596622" quat="0.520491 -0.417167 -0.322973 -0.671378" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0752971 0.0286101 0.001" pos="-0.172722 -0.79232 0.83739" quat="0.578861 0.0899379 -0.113389 -0.80248" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.111124 0.0352624 0.001" pos="-0.0135694 -0.682005 0.688617" quat="-0.066057 -0.181377 0.359626 -0.912912" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0896259 0.040276 0.001" pos="0.342778 -0.530368 0.612905" quat="0.941582 -0.302763 0.140378 -0.0452887" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.103728 0.0335817 0.001" pos="0.343298 -0.546357 0.51978" quat="0.932208 -0.154333 0.322591 -0.0557256" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0874378 0.0367997 0.001" pos="0.154048 -0.360365 0.641982" quat="0.845865 -0.205512 -0.324668 -0.369957" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0718344 0.0222387 0.001" pos="0.293286 -0.496484 0.503184" quat="0.836616 -0.0313511 0.473807 0.273125" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0898924 0.0301707 0.001" pos="-0.20391 -0.735833 0.854762" quat="0.151812 -0.137608 -0.391851 -0.896923" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105426 0.0380435 0.001" pos="-0.0884114 -0.649732 0.888104" quat="0.835466 0.309403 -0.217182 0.398871" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0716279 0.0285563 0.001" pos="0.056025 -0.340887 0.629993" quat="0.128398 -0.500544 0.00925073 -0.856086" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0998146 0.0349545 0.001" pos="0.219477 -0.539048 0.711702" quat="0.980581 0.153917 -0.0980573 0.0717945" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0529808 0.018177 0.001" pos="0.226463 -0.49163 0.628827" quat="0.923067 0.0571546 0.286321 0.250401" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0910969 0.0402905 0.001" pos="-0.0743326 -0.830173 0.764608" quat="0.88702 0.219653 -0.104335 -0.392507" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.101572 0.0341729 0.001" pos="-0.13264 -0.804604 0.709594" quat="0.727773 0.296632 0.0409758 -0.61699" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0455652 0.0158299 0.001" pos="-0.100419 -0.388695 0.568011" quat="0.196031 -0.217484 0.0922476 0.951716" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.113998 0.0342698 0.001" pos="0.0396627 -0.659186 0.720153" quat="0.171168 -0.361742 -0.250481 -0.881535" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.105588 0.0453062 0.001" pos="-0.213457 -0.693636 0.895095" quat="0.284604 0.454409 -0.143443 0.831828" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10612 0.0473869 0.001" pos="0.354577 -0.554555 0.668975" quat="0.894175 -0.0733473 -0.410249 -0.163607" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0435259 0.015 0.001" pos="0.117839 -0.351927 0.523048" quat="0.825277 -0.0720734 0.178436 0.530927" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11053 0.033866 0.001" pos="0.238701 -0.695131 0.601991" quat="0.816535 0.573244 -0.0358238 -0.0581277" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0943928 0.0315639 0.001" pos="-0.130614 -0.738332 0.867372" quat="0.743617 -0.0644188 -0.665392 -0.0117015" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0630833 0.0268 0.001" pos="-0.115311 -0.387267 0.614823" quat="0.296095 -0.1568 -0.30492 0.891496" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101706 0.0352925 0.001" pos="-0.0720936 -0.804222 0.848162" quat="0.841808 0.354181 -0.40528 -0.0407887" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.058217 0.0229439 0.001" pos="0.176168 -0.45823 0.689845" quat="0.705601 0.0334461 -0.245185 0.663998" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0607322 0.0240155 0.001" pos="0.200825 -0.720331 0.654274" quat="0.737455 0.657468 -0.112401 0.106127" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.107698 0.0426193 0.001" pos="-0.208006 -0.605687 0.886422" quat="0.47965 0.131061 -0.019093 0.867407" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0731689 0.0224658 0.001" pos="-0.256393 -0.80865 0.813339" quat="0.00984126 -0.0398323 -0.0781992 -0.996093" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0954884 0.037575 0.001" pos="0.130332 -0.221148 0.444137" quat="0.719927 -0.125751 0.446026 0.516675" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0912099 0.0292331 0.001" pos="-0.0655323 -0.719389 0.910353" quat="0.925026 -0.297359 -0.235543 0.0206154" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0826315 0.0282357 0.001" pos="0.204974 -0.699156 0.676901" quat="0.925412 0.237943 -0.270361 0.117901" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0671964 0.0287622 0.001" pos="0.160038 -0.350505 0.52878" quat="0.882515 0.326462 0.22752 0.250648" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0876746 0.034017 0.001" pos="0.223207 -0.455961 0.510598" quat="0.885853 0.325439 0.0604767 -0.325111" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113885 0.0464692 0.001" pos="0.364933 -0.609984 0.53857" quat="0.928197 0.0331784 0.142854 -0.341968" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.083881 0.0342169 0.001" pos="0.05209 -0.479643 0.724237" quat="0.351852 0.305847 0.196859 0.862499" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0905781 0.0273469 0.001" pos="0.0666545 -0.570693 0.745823" quat="0.517471 -0.268622 -0.263591 -0.768496" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.098211 0.0351101 0.001" pos="0.258507 -0.466261 0.499377" quat="0.805979 -0.174273 0.316437 0.46893" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0863058 0.031397 0.001" pos="-0.0499517 -0.759816 0.867845" quat="0.951708 -0.210003 0.0427858 -0.219818" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0883913 0.0311042 0.001" pos="-0.084852 -0.831902 0.745704" quat="0.869493 0.177827 -0.00792133 -0.460756" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0989376 0.0390275 0.001" pos="0.206151 -0.728672 0.621683" quat="0.901575 -0.133058 0.11545 -0.395132" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0699644 0.0250654 0.001" pos="-0.0911658 -0.660832 0.916191" quat="0.730026 0.502966 0.0125879 0.462525" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0586374 0.0211662 0.001" pos="0.303808 -0.520692 0.537841" quat="0.893907 -0.234423 0.368367 0.101398" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0795097 0.0311053 0.001" pos="-0.115703 -0.619785 0.847328" quat="0.670158 0.47659 0.0241874 0.568476" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0847493 0.0297645 0.001" pos="0.101493 -0.192937 0.487472" quat="0.507009 -0.29433 -0.00937174 0.810076" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0851714 0.0290291 0.001" pos="-0.207486 -0.666534 0.926539" quat="0.215914 0.344761 0.173712 0.896853" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0842628 0.0351185 0.001" pos="0.28679 -0.447544 0.619056" quat="0.778328 -0.140108 -0.37769 0.481587" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110449 0.0383284 0.001" pos="0.145734 -0.785437 0.59326" quat="0.750152 0.328519 -0.0617742 -0.570554" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0455599 0.016322 0.001" pos="0.216234 -0.560636 0.636917" quat="0.94039 -0.0467352 0.176707 -0.286805" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0980326 0.0417742 0.001" pos="-0.240605 -0.729993 0.895387" quat="0.0788072 0.391354 0.111674 0.910033" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0900702 0.0353868 0.001" pos="0.118034 -0.590573 0.705129" quat="0.367904 -0.587578 -0.0101035 -0.720623" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.111532 0.040529 0.001" pos="0.231787 -0.403776 0.593217" quat="0.604406 -0.345662 -0.404952 0.592643" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.090888 0.0327953 0.001" pos="0.296609 -0.582253 0.647587" quat="0.878314 -0.196169 -0.283014 -0.33164" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0857142 0.0329601 0.001" pos="-0.19237 -0.796259 0.863656" quat="0.515905 -0.0594646 0.0274396 -0.854139" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0890778 0.0351107 0.001" pos="0.197281 -0.733404 0.657009" quat="0.885139 -0.409342 0.0754254 -0.208036" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0853546 0.0366513 0.001" pos="-0.0467859 -0.756972 0.881099" quat="0.941405 0.277374 -0.0680881 -0.179397" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0923907 0.0360049 0.001" pos="-0.181773 -0.732069 0.933488" quat="0.413015 0.500267 -0.214487 0.730169" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0468727 0.0172482 0.001" pos="0.101064 -0.681586 0.675657" quat="0.400624 -0.278379 -0.153356 -0.859353" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0649399 0.0265165 0.001" pos="-0.127716 -0.78272 0.794531" quat="0.834251 -0.00737479 0.101846 -0.541848" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0554811 0.0180265 0.001" pos="-0.214 -0.79246 0.751455" quat="0.197304 0.158551 0.130435 -0.958603" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107996 0.0460567 0.001" pos="-0.0270116 -0.335431 0.701666" quat="0.806126 0.0304346 -0.2837 0.51841" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0436414 0.015 0.001" pos="0.210891 -0.494791 0.682881" quat="0.372989 0.311222 -0.416685 0.768371" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0664362 0.0289254 0.001" pos="-0.105369 -0.781402 0.841036" quat="0.852757 -0.0740764 0.0959324 -0.508051" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119957 0.0413308 0.001" pos="0.0250732 -0.793467 0.624363" quat="0.431937 -0.153275 0.483198 -0.745961" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0951722 0.0402534 0.001" pos="0.147494 -0.79853 0.557278" quat="0.729564 0.243308 0.2461 -0.589892" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0820502 0.0342203 0.001" pos="0.11896 -0.431254 0.655027" quat="0.723071 -0.259733 -0.389813 -0.507694" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.10972 0.0382893 0.001" pos="-0.24294 -0.675001 0.923193" quat="0.186202 0.243756 -0.0830641 0.948163" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.114707 0.0374972 0.001" pos="-0.24067 -0.671463 0.944192" quat="0.181828 0.27912 0.0470002 0.941712" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0661564 0.0280232 0.001" pos="-0.199066 -0.768422 0.860325" quat="0.415677 -0.0122661 -0.0331828 -0.908824" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.102086 0.0376628 0.001" pos="-0.0759714 -0.610367 0.830344" quat="0.803562 0.309155 -0.073675 0.503273" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0821375 0.0315268 0.001" pos="-0.0723238 -0.752629 0.820335" quat="0.8602 -0.470457 -0.0864283 -0.176795" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0906755 0.0360511 0.001" pos="-0.131512 -0.825859 0.840487" quat="0.601455 -0.112993 0.114069 -0.782606" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0757173 0.0314491 0.001" pos="0.149639 -0.245704 0.616504" quat="0.506586 0.58641 -0.215232 0.59428" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0625602 0.0228325 0.001" pos="-0.221053 -0.69765 0.876627" quat="0.299182 0.116683 -0.513828 0.795523" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108034 0.0399826 0.001" pos="0.149405 -0.764013 0.664172" quat="0.746271 0.0678958 -0.189756 -0.634399" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.119904 0.0428027 0.001" pos="-0.22566 -0.773747 0.826761" quat="0.240819 -0.138625 -0.0135523 -0.960524" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117743 0.0386655 0.001" pos="0.143223 -0.77316 0.666382" quat="0.734763 -0.00121781 -0.150334 -0.661455" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0686927 0.0238025 0.001" pos="-0.0480112 -0.670544 0.873073" quat="0.858286 0.31188 -0.0562515 0.403623" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0690269 0.0306447 0.001" pos="-0.148383 -0.650535 0.924713" quat="0.587225 0.324329 -0.0843827 0.736789" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11159 0.044266 0.001" pos="0.0475065 -0.203922 0.545013" quat="0.430961 0.265387 0.297564 0.809505" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0898583 0.0370481 0.001" pos="0.337331 -0.602813 0.560936" quat="0.615094 0.699844 -0.224788 -0.285217" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0590429 0.0243237 0.001" pos="0.160366 -0.337053 0.51298" quat="0.784341 0.15395 0.345299 0.49181" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.119657 0.0438369 0.001" pos="0.234222 -0.451961 0.690166" quat="0.369514 0.609155 0.0619882 0.698962" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.119539 0.0434525 0.001" pos="0.23256 -0.257427 0.44874" quat="0.707948 -0.616678 0.192788 0.28522" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0511715 0.0185959 0.001" pos="-0.0209071 -0.376104 0.655403" quat="0.655291 0.597365 -0.165643 0.431638" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0990222 0.0429484 0.001" pos="0.244121 -0.287247 0.539632" quat="0.936558 -0.347312 -0.013722 -0.0452211" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0408552 0.015 0.001" pos="-0.189117 -0.676399 0.838106" quat="0.295008 0.3787 0.0786479 0.873711" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.107428 0.0431202 0.001" pos="-0.0691001 -0.842866 0.838973" quat="0.783337 0.168905 -0.101328 -0.589565" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108273 0.0336989 0.001" pos="-0.0554349 -0.800374 0.863766" quat="0.942807 0.185198 -0.0755333 -0.266668" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108784 0.0471086 0.001" pos="-0.0356021 -0.751703 0.867835" quat="0.889346 0.360318 -0.257631 -0.113409" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.093355 0.0404561 0.001" pos="-0.17975 -0.733042 0.936274" quat="0.531322 0.386053 -0.386437 0.647554" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0626045 0.0239169 0.001" pos="-0.131313 -0.85458 0.763726" quat="0.794102 0.241461 0.0569323 -0.554848" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0494129 0.0216114 0.001" pos="-0.21376 -0.739894 0.848592" quat="0.137842 0.297215 -0.175194 0.928423" material="leaf"/>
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
    <body name="avocado" pos="0.00150024 -0.333004 0.560809" quat="0.99995 0.00997436 -0.00111317 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202234 0.0202234 0.0297033" pos="0 0 -0.000716599" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0196116 0.0196116 0.0294776" pos="0 0 0.000942377" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0284199 0.00149626 -2.09368e-05 0.0572056" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00149626 -2.09368e-05 0.0572056 0.00598503 -8.37471e-05 0.0859913" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00598503 -8.37471e-05 0.0859913 0.0134663 -0.000188431 0.114777" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.020988 0.0415644 0.591376" xyaxes="-0.99999 0.00443276 0 -0.000539641 -0.121738 0.992562" fovy="69.4"/>
  </worldbody>
</mujoco>
