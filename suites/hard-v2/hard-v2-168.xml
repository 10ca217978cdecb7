<mujoco model="hard-v2-168">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.252945" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.252945 0.105418 -0.512574 0.517173" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.105418 -0.512574 0.517173 0.223967 -0.464639 0.628267" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.223967 -0.464639 0.628267 0.338448 -0.440777 0.679231" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.223967 -0.464639 0.628267 0.278417 -0.485613 0.73368" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.223967 -0.464639 0.628267 0.270018 -0.399469 0.706484" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.105418 -0.512574 0.517173 0.179409 -0.427939 0.670501" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.179409 -0.427939 0.670501 0.27578 -0.40905 0.753083" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.179409 -0.427939 0.670501 0.163314 -0.370101 0.781701" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.179409 -0.427939 0.670501 0.218334 -0.334124 0.75628" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.105418 -0.512574 0.517173 0.234028 -0.452159 0.668154" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.234028 -0.452159 0.668154 0.309009 -0.474368 0.809838" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.234028 -0.452159 0.668154 0.365419 -0.387889 0.719311" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.234028 -0.452159 0.668154 0.320716 -0.472133 0.759436" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.252945 0.00253999 -0.424218 0.476479" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.00253999 -0.424218 0.476479 -0.00361044 -0.274846 0.562978" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.00361044 -0.274846 0.562978 -0.0266173 -0.225851 0.58239" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.00361044 -0.274846 0.562978 -0.00948991 -0.233263 0.630867" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.00253999 -0.424218 0.476479 0.0517229 -0.307506 0.558827" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0517229 -0.307506 0.558827 0.100912 -0.234744 0.595481" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0517229 -0.307506 0.558827 0.106147 -0.229027 0.577455" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0517229 -0.307506 0.558827 0.118508 -0.264374 0.626067" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.252945 -0.0427172 -0.514414 0.428108" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0427172 -0.514414 0.428108 -0.0441226 -0.532914 0.568245" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0441226 -0.532914 0.568245 -0.0363635 -0.577929 0.65608" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0441226 -0.532914 0.568245 -0.0952597 -0.533413 0.652192" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0427172 -0.514414 0.428108 -0.098861 -0.550671 0.528879" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.098861 -0.550671 0.528879 -0.150496 -0.582454 0.576458" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.098861 -0.550671 0.528879 -0.11895 -0.553125 0.602787" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.252945 -0.0668464 -0.660506 0.463983" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0668464 -0.660506 0.463983 -0.0416052 -0.755097 0.636321" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0416052 -0.755097 0.636321 0.015358 -0.859054 0.722909" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0416052 -0.755097 0.636321 -0.000889903 -0.843939 0.741939" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0416052 -0.755097 0.636321 -0.0564815 -0.78747 0.768914" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0668464 -0.660506 0.463983 -0.189818 -0.706719 0.605245" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.189818 -0.706719 0.605245 -0.256697 -0.784978 0.69872" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.189818 -0.706719 0.605245 -0.31891 -0.691267 0.683426" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.189818 -0.706719 0.605245 -0.301181 -0.751305 0.659032" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.252945 0.072052 -0.596555 0.415647" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.072052 -0.596555 0.415647 0.193373 -0.627748 0.486805" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.193373 -0.627748 0.486805 0.278077 -0.614783 0.533058" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.193373 -0.627748 0.486805 0.274438 -0.689095 0.536649" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.193373 -0.627748 0.486805 0.279839 -0.619497 0.559599" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.072052 -0.596555 0.415647 0.0946115 -0.641001 0.535215" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.0946115 -0.641001 0.535215 0.154454 -0.6709 0.5928" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.0946115 -0.641001 0.535215 0.0909638 -0.676079 0.613934" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0946115 -0.641001 0.535215 0.129106 -0.714065 0.598752" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.171502 -0.399524 0.725132 0.0242987 -0.356519 0.681457" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114099 0.0466647 0.001" pos="0.187202 -0.30682 0.719924" quat="0.415687 0.171158 0.144422 0.881505" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115602 0.05 0.001" pos="0.359869 -0.359144 0.811947" quat="0.791348 0.153819 -0.142414 0.574305" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0651579 0.0214587 0.001" pos="0.208953 -0.418404 0.818361" quat="0.873933 -0.0599119 -0.378155 -0.299416" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.067201 0.0257692 0.001" pos="0.306558 -0.412059 0.735564" quat="0.85126 0.0832126 -0.101149 0.508134" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122099 0.05 0.001" pos="0.241051 -0.261687 0.564649" quat="0.919525 0.318412 0.22081 -0.065806" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.100782 0.0336147 0.001" pos="0.183881 -0.334097 0.722441" quat="0.419193 0.00035026 -0.356958 0.83478" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0430899 0.0179176 0.001" pos="0.371493 -0.462533 0.640324" quat="0.926045 0.0553392 0.312827 -0.20376" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124801 0.05 0.001" pos="-0.33908 -0.588129 0.603074" quat="0.338152 -0.357643 -0.333137 0.804217" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0616342 0.0203876 0.001" pos="0.342156 -0.676263 0.503146" quat="0.817257 -0.52337 0.143153 0.194121" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0935994 0.039674 0.001" pos="0.305944 -0.709063 0.514588" quat="0.886104 -0.0342239 0.0164099 -0.46193" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0402381 0.0163887 0.001" pos="-0.27991 -0.826348 0.67042" quat="0.464812 0.271717 0.059729 -0.840567" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122728 0.0373037 0.001" pos="0.226831 -0.409256 0.890091" quat="0.305838 0.381657 -0.10378 0.866043" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0891111 0.0285454 0.001" pos="-0.0949998 -0.52308 0.71916" quat="0.274245 0.381822 0.0165141 0.882456" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0481061 0.0164465 0.001" pos="0.0297644 -0.677575 0.629256" quat="0.0144255 -0.122064 -0.0201677 -0.992212" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0831504 0.0310059 0.001" pos="-0.349982 -0.728201 0.583956" quat="-0.0133996 -0.347569 -0.223505 0.910528" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0706183 0.0282746 0.001" pos="0.328463 -0.525595 0.72404" quat="0.888689 -0.203608 0.185129 -0.366746" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.096589 0.032006 0.001" pos="0.374538 -0.278878 0.697272" quat="0.727579 -0.107184 0.0360458 0.676639" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0657574 0.0207578 0.001" pos="0.337787 -0.670102 0.535044" quat="0.926696 -0.00366768 0.165392 -0.337442" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.111809 0.03606 0.001" pos="0.0423933 -0.746164 0.679284" quat="0.322133 -0.261706 -0.404725 -0.814824" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0977314 0.0316692 0.001" pos="-0.0658886 -0.92668 0.718209" quat="0.431173 0.0351783 -0.191013 -0.881117" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0518311 0.0203779 0.001" pos="-0.294504 -0.7381 0.585705" quat="0.238935 0.315351 0.429049 -0.812023" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120006 0.0433744 0.001" pos="0.417389 -0.48605 0.587114" quat="0.860134 -0.34691 0.372871 -0.0281114" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0436419 0.015 0.001" pos="-0.3254 -0.70551 0.671009" quat="0.38306 0.160568 -0.0381551 0.908861" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0769655 0.033644 0.001" pos="-0.34695 -0.800291 0.596456" quat="0.203392 0.454063 -0.21308 -0.840866" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0778086 0.0314799 0.001" pos="0.265816 -0.548076 0.836564" quat="0.516135 -0.192487 -0.102396 -0.828293" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0501793 0.0218892 0.001" pos="0.144962 -0.315928 0.754559" quat="0.579226 0.106864 0.3474 0.729651" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.124364 0.0477849 0.001" pos="0.233762 -0.243983 0.622593" quat="0.961599 0.213407 -0.172579 0.00104779" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0912285 0.033957 0.001" pos="0.0109107 -0.626004 0.657887" quat="0.167104 0.306071 0.222771 0.910368" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0712767 0.0257289 0.001" pos="-0.0272917 -0.152846 0.60518" quat="0.406496 -0.481242 -0.412682 0.657921" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0786637 0.0314496 0.001" pos="-0.0382993 -0.479011 0.6923" quat="0.787428 0.330447 -0.232573 0.465481" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0439415 0.0155478 0.001" pos="-0.0554545 -0.200959 0.617957" quat="0.316828 -0.0765833 -0.0226621 0.945115" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101018 0.0416973 0.001" pos="-0.0898295 -0.679823 0.641273" quat="0.445161 0.267228 -0.329922 -0.788399" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0494742 0.0207343 0.001" pos="0.060965 -0.88091 0.686162" quat="0.927646 -0.131531 0.294366 -0.188473" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0474103 0.015 0.001" pos="0.264613 -0.750595 0.53262" quat="0.490383 0.425221 -0.45974 -0.606094" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111135 0.0468459 0.001" pos="0.181109 -0.761795 0.607176" quat="0.9234 -0.0592536 0.0262546 -0.378327" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0581523 0.018378 0.001" pos="0.158467 -0.688676 0.584401" quat="0.933862 -0.276719 -0.0106608 -0.226308" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0745393 0.0290356 0.001" pos="-0.261762 -0.811605 0.689523" quat="0.649622 -0.299717 -0.0977711 -0.69181" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.1037 0.0340418 0.001" pos="0.242835 -0.736437 0.573166" quat="0.926072 0.348506 0.0683946 -0.127503" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119796 0.0473703 0.001" pos="0.25601 -0.386717 0.868198" quat="0.802655 0.102183 -0.574159 -0.125077" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0575946 0.0216433 0.001" pos="0.110573 -0.281798 0.696091" quat="0.587983 -0.315622 -0.551718 -0.500266" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0907777 0.0349744 0.001" pos="-0.118767 -0.434146 0.6511" quat="0.551387 0.194215 0.149881 0.797364" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.118534 0.044133 0.001" pos="-0.193181 -0.449752 0.624332" quat="0.344028 -0.00954262 0.20673 0.915869" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.107174 0.040721 0.001" pos="0.154619 -0.239218 0.723064" quat="0.433907 0.25463 0.605006 0.617136" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.049562 0.0182505 0.001" pos="0.26159 -0.435547 0.806129" quat="0.382135 -0.546083 -0.154071 -0.729402" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0785246 0.0333462 0.001" pos="0.341622 -0.56328 0.760843" quat="0.77553 -0.101591 0.0713831 -0.61898" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118719 0.0448559 0.001" pos="0.338581 -0.675897 0.42829" quat="0.937207 0.0548481 0.334724 -0.0812044" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.120034 0.0463634 0.001" pos="0.218174 -0.448292 0.902101" quat="0.022934 0.424356 0.167631 0.889548" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.067979 0.0231011 0.001" pos="0.233008 -0.440371 0.75744" quat="-0.0875556 -0.604941 0.288057 -0.737159" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11562 0.0352508 0.001" pos="0.0940488 -0.808118 0.805653" quat="0.85208 0.310233 -0.302333 0.293786" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0836164 0.0256984 0.001" pos="0.152694 -0.791709 0.542715" quat="0.786646 -0.0280039 0.378508 -0.486966" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.055917 0.0238784 0.001" pos="0.340472 -0.529591 0.78398" quat="0.770002 0.434803 -0.158755 -0.439135" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0627526 0.0252825 0.001" pos="0.309735 -0.375096 0.760124" quat="0.730953 0.0430553 -0.54499 0.408461" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0912761 0.0350052 0.001" pos="-0.341025 -0.591243 0.711724" quat="0.617077 0.123163 -0.0611054 0.774798" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0672334 0.0279686 0.001" pos="0.348942 -0.363363 0.694491" quat="0.754313 0.172781 0.00139615 0.63337" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0621273 0.0229649 0.001" pos="-0.07391 -0.471342 0.690907" quat="0.792541 -0.00277234 -0.339737 0.506409" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0576532 0.0249049 0.001" pos="0.0103625 -0.889885 0.658328" quat="0.755555 0.0290344 0.353645 -0.550662" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0739961 0.0312178 0.001" pos="0.0749697 -0.814547 0.756329" quat="0.944055 0.0217285 -0.286625 0.161661" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0861312 0.0375843 0.001" pos="0.282833 -0.530518 0.607571" quat="0.628629 0.345877 0.00594987 0.696534" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0563519 0.0209078 0.001" pos="0.312806 -0.425837 0.739008" quat="0.857483 0.195553 -0.00848408 0.475826" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0880737 0.0302736 0.001" pos="-0.148068 -0.621278 0.649717" quat="0.486557 -0.0443644 0.0865512 -0.868218" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0643232 0.0225721 0.001" pos="0.288533 -0.540058 0.539752" quat="0.758515 0.214977 0.0772743 0.610303" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.050798 0.0216904 0.001" pos="0.298658 -0.652519 0.575824" quat="0.880301 0.0908718 -0.379579 0.269689" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0958556 0.0354358 0.001" pos="0.181043 -0.203844 0.525387" quat="0.919153 -0.128756 0.316507 0.195966" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0501033 0.0204331 0.001" pos="0.227816 -0.46337 0.787547" quat="0.115452 -0.385638 -0.262216 -0.877039" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0822696 0.0265258 0.001" pos="0.104899 -0.649813 0.65409" quat="0.618582 0.324309 -0.561379 0.443885" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0841461 0.0325934 0.001" pos="-0.376814 -0.750075 0.635637" quat="0.250534 0.289929 -0.223138 -0.896317" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0841014 0.0328235 0.001" pos="0.341546 -0.308315 0.683079" quat="0.738217 -0.0516143 0.112619 0.66309" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110528 0.0483414 0.001" pos="0.213705 -0.260058 0.568938" quat="0.986036 0.1453 0.067119 -0.04599" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0765571 0.0325956 0.001" pos="-0.315413 -0.761008 0.726727" quat="0.523275 -0.325589 -0.129793 -0.776742" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110486 0.0398391 0.001" pos="0.204581 -0.436967 0.853703" quat="0.0450431 0.432366 0.180785 0.88224" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0719367 0.0317956 0.001" pos="-0.228852 -0.789318 0.681508" quat="0.704528 0.125412 -0.539381 -0.443825" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108322 0.037622 0.001" pos="0.0671225 -0.886899 0.652412" quat="0.894644 -0.191397 0.288486 -0.28241" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.084278 0.0378374 0.001" pos="0.391451 -0.435096 0.600248" quat="0.899841 0.166569 0.402302 -0.0263371" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.106692 0.0370223 0.001" pos="-0.151151 -0.598524 0.667711" quat="0.109042 -0.155343 0.149452 -0.970383" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.086782 0.0367519 0.001" pos="0.244037 -0.35049 0.823148" quat="0.490703 0.392603 -0.185926 0.755318" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.100394 0.0410543 0.001" pos="0.207637 -0.323314 0.599078" quat="0.872079 -0.432705 0.149015 -0.173317" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0872478 0.030119 0.001" pos="0.064517 -0.795974 0.800478" quat="0.906717 0.0810536 -0.317308 0.265726" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112853 0.047296 0.001" pos="0.330554 -0.321567 0.630987" quat="0.874514 -0.00307718 0.281764 0.394746" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0612758 0.0197753 0.001" pos="0.110286 -0.775913 0.56225" quat="0.551977 0.29933 -0.0466832 -0.77688" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0527629 0.0228862 0.001" pos="0.100973 -0.18175 0.529185" quat="0.26516 -0.625709 -0.268136 0.682848" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0416217 0.015 0.001" pos="0.215592 -0.359149 0.795473" quat="0.974117 0.0770479 -0.162263 0.137227" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115761 0.0415635 0.001" pos="-0.274761 -0.855617 0.602982" quat="0.543143 -0.335626 0.553252 -0.535036" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0779073 0.0318929 0.001" pos="0.365503 -0.296148 0.717903" quat="0.710873 -0.0870933 -0.0811021 0.693178" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0481355 0.0212077 0.001" pos="-0.0664603 -0.235102 0.599596" quat="0.143278 0.0670192 0.256095 0.953622" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0991344 0.0379557 0.001" pos="0.329336 -0.713767 0.53639" quat="0.872966 0.163362 -0.0385935 -0.457989" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0666365 0.0211501 0.001" pos="-0.0315926 -0.925837 0.722504" quat="0.42026 -0.189269 0.369321 -0.806945" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0539349 0.0223814 0.001" pos="0.1579 -0.67008 0.600478" quat="0.986875 -0.0188135 -0.145239 -0.0680444" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0961148 0.0330259 0.001" pos="-0.369805 -0.597958 0.652811" quat="0.496769 -0.136034 0.0358528 0.856405" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0920724 0.0294115 0.001" pos="-0.0895376 -0.694115 0.799569" quat="0.578305 -0.0466206 -0.441809 0.684247" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0527915 0.0216643 0.001" pos="0.14985 -0.64803 0.619361" quat="0.888029 0.369814 -0.17582 0.209117" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0978301 0.0416413 0.001" pos="0.10046 -0.347637 0.726026" quat="0.199406 0.274035 0.353939 0.871705" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0709894 0.0296658 0.001" pos="0.0885 -0.162235 0.526253" quat="0.42213 -0.468184 -0.1413 0.763311" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0570254 0.0221854 0.001" pos="0.299597 -0.684699 0.558568" quat="0.837107 0.137971 -0.157817 -0.505282" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117335 0.05 0.001" pos="-0.117674 -0.706391 0.589785" quat="0.755782 0.161714 -0.22599 -0.592934" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112172 0.0378136 0.001" pos="0.207188 -0.29565 0.688394" quat="0.506734 0.15948 0.292588 0.795097" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0477667 0.0172897 0.001" pos="-0.101409 -0.593381 0.654211" quat="0.630392 -0.0114364 -0.151002 -0.761363" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.116296 0.0386226 0.001" pos="0.0559961 -0.923391 0.661378" quat="0.861417 -0.0774051 0.2979 -0.404012" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.104349 0.0453756 0.001" pos="0.174103 -0.392344 0.758792" quat="0.118595 0.405006 0.0887694 0.902234" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0570568 0.0195804 0.001" pos="0.312437 -0.359454 0.666833" quat="0.792707 0.430207 0.397627 0.168611" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0508016 0.0156218 0.001" pos="0.316235 -0.411525 0.768062" quat="0.766382 0.423449 0.146474 0.46032" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0907604 0.0364159 0.001" pos="-0.0917906 -0.683728 0.736825" quat="0.5404 0.00037873 -0.395611 0.742603" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0600328 0.0235487 0.001" pos="0.275336 -0.428734 0.856415" quat="0.079363 0.535411 0.453398 0.708143" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.107331 0.0333803 0.001" pos="-0.303667 -0.862443 0.626236" quat="0.638453 0.100752 0.0351509 -0.762228" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.115651 0.0465793 0.001" pos="0.214295 -0.737373 0.504913" quat="0.900202 0.00887006 0.283323 -0.330583" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.123215 0.05 0.001" pos="0.0309579 -0.933377 0.648425" quat="0.793633 0.166369 0.170579 -0.559795" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0921516 0.0411985 0.001" pos="0.131496 -0.170844 0.582803" quat="0.720548 0.285579 0.41346 0.477813" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0652384 0.0200453 0.001" pos="0.180056 -0.335519 0.825203" quat="-0.0571501 0.513943 0.105375 0.849407" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0492348 0.0194334 0.001" pos="0.0587178 -0.862029 0.72754" quat="0.981777 -0.049493 0.115147 -0.14285" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.086634 0.0305306 0.001" pos="-0.308213 -0.6876 0.778871" quat="0.546431 0.452475 -0.520669 0.474957" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0541636 0.0239058 0.001" pos="-0.319707 -0.697667 0.752288" quat="0.30886 -0.631542 -0.251975 -0.665033" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0619775 0.0258445 0.001" pos="0.133739 -0.740203 0.612489" quat="0.550541 -0.298293 0.137045 -0.767557" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0691862 0.0302882 0.001" pos="0.0116626 -0.661515 0.622148" quat="0.0458534 0.149312 -0.0213205 0.987496" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.085845 0.0259782 0.001" pos="0.2537 -0.334857 0.809231" quat="0.852699 0.470157 -0.0361064 0.22484" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0793691 0.0316906 0.001" pos="0.0231624 -0.787773 0.806209" quat="0.788061 -0.183954 -0.562214 0.170399" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0762997 0.0311183 0.001" pos="0.307679 -0.560937 0.794714" quat="0.745051 0.0744726 -0.126159 -0.65072" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.11582 0.0449023 0.001" pos="0.284636 -0.503658 0.620196" quat="0.675661 0.248634 -0.0895295 0.688221" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.077944 0.033638 0.001" pos="0.215064 -0.476827 0.799632" quat="-0.0428628 0.40693 0.202076 0.889795" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.103512 0.0420928 0.001" pos="-0.134095 -0.548985 0.712534" quat="0.0794389 0.28935 0.114697 0.947001" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.120331 0.0429447 0.001" pos="-0.121219 -0.662951 0.681525" quat="0.634448 -0.0395823 -0.12327 -0.762045" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0518172 0.0160975 0.001" pos="0.261887 -0.415708 0.8181" quat="0.378062 -0.503097 -0.401151 -0.665613" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0663185 0.0292606 0.001" pos="0.179733 -0.743548 0.56642" quat="0.787891 -0.186169 0.321858 -0.490893" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0818125 0.0262002 0.001" pos="0.168574 -0.629953 0.634222" quat="0.75488 -0.569168 -0.325318 -0.0192994" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.124298 0.0484155 0.001" pos="0.045593 -0.148308 0.498413" quat="0.593347 -0.111412 0.291649 0.741935" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0769444 0.0301946 0.001" pos="-0.10691 -0.856334 0.741999" quat="0.434441 0.147749 -0.263524 -0.84852" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0706704 0.0272974 0.001" pos="0.299303 -0.34466 0.652043" quat="0.806705 -0.249482 0.145816 0.515484" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0751676 0.0333581 0.001" pos="0.26641 -0.564255 0.629586" quat="0.525276 0.386808 -0.200604 0.730905" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0435905 0.0162431 0.001" pos="0.0950469 -0.755646 0.583112" quat="0.403521 0.278284 -0.358352 -0.794552" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0477185 0.0207327 0.001" pos="0.324957 -0.392708 0.681573" quat="0.952457 -0.246332 0.121032 0.132276" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0664378 0.0228993 0.001" pos="0.376549 -0.502771 0.712808" quat="0.933863 -0.154774 0.274515 -0.169075" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.113945 0.0421815 0.001" pos="0.281705 -0.381778 0.81329" quat="0.949427 -0.204909 -0.234692 -0.0389997" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0737278 0.0279531 0.001" pos="0.140335 -0.225262 0.502311" quat="0.794206 -0.376958 0.340182 0.33379" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0786296 0.0266602 0.001" pos="0.106442 -0.847472 0.724983" quat="0.919821 -0.389115 -0.0419798 0.0275041" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.123312 0.0397794 0.001" pos="0.257995 -0.747431 0.561277" quat="0.946844 0.263484 0.0998926 -0.155189" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0445679 0.015 0.001" pos="0.381248 -0.45655 0.64092" quat="0.925137 0.0580975 0.337279 -0.164283" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0946106 0.0398712 0.001" pos="-0.028261 -0.5774 0.721514" quat="0.873676 -0.110335 -0.383403 -0.27842" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0764545 0.0252734 0.001" pos="0.160735 -0.207457 0.507321" quat="0.880004 0.155047 0.445502 0.0555163" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0892698 0.03608 0.001" pos="0.0390306 -0.213938 0.648426" quat="0.416081 0.350412 0.0204165 0.838851" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.105094 0.0393921 0.001" pos="-0.13045 -0.561866 0.689209" quat="0.602254 0.443857 -0.472252 0.46611" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0884892 0.0325413 0.001" pos="0.187523 -0.226056 0.641322" quat="0.909058 0.258416 -0.309908 0.103888" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0861981 0.0376909 0.001" pos="-0.132365 -0.828325 0.70315" quat="0.289925 0.0613232 -0.221206 -0.929113" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0700636 0.0273566 0.001" pos="-0.0144302 -0.86603 0.80228" quat="0.217392 -0.526923 -0.245655 -0.784058" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.112918 0.0463084 0.001" pos="0.0434776 -0.49187 0.688201" quat="0.807079 0.417347 -0.141365 0.393014" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0841019 0.0334351 0.001" pos="-0.0412219 -0.596435 0.641617" quat="0.922214 -0.173782 -0.205997 -0.277283" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.066706 0.0252431 0.001" pos="-0.044314 -0.219478 0.656377" quat="0.214481 0.5668 -0.135938 0.783745" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0874811 0.0275491 0.001" pos="-0.149447 -0.752417 0.794035" quat="0.145575 0.15885 0.200843 0.955634" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.051859 0.0212276 0.001" pos="0.12519 -0.437366 0.748803" quat="0.257315 -0.27723 0.0245927 -0.92538" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.106702 0.0414518 0.001" pos="0.256142 -0.522599 0.587133" quat="0.738873 0.0260214 -0.382201 0.554358" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0771478 0.0334133 0.001" pos="0.355514 -0.647561 0.533357" quat="0.90069 0.372384 0.0965004 0.201929" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0667765 0.0256529 0.001" pos="-0.086304 -0.205335 0.63351" quat="0.172743 0.0223833 0.0339645 0.984127" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.124908 0.05 0.001" pos="0.40253 -0.369915 0.583038" quat="0.763467 -0.44065 0.167461 0.441478" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.102075 0.0382991 0.001" pos="-0.0343971 -0.669952 0.5867" quat="0.718774 0.0882877 0.0755253 -0.685467" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.107625 0.0477509 0.001" pos="0.428186 -0.340068 0.625448" quat="0.808856 -0.318875 0.327271 0.370087" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.114872 0.0445814 0.001" pos="0.302445 -0.366898 0.765837" quat="0.776084 -0.160153 -0.350906 0.498908" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0649062 0.0219739 0.001" pos="-0.0950572 -0.45712 0.656771" quat="0.65846 -0.0460615 -0.256391 0.706097" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.112279 0.038661 0.001" pos="0.155455 -0.188313 0.470282" quat="0.814207 -0.215771 0.421388 0.336069" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.123688 0.039644 0.001" pos="0.424562 -0.38265 0.738375" quat="0.916109 0.187426 0.148703 0.32172" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.047758 0.0191249 0.001" pos="-0.0612565 -0.841504 0.734686" quat="0.653128 0.0747646 -0.0748652 -0.74982" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0557624 0.0195242 0.001" pos="0.32335 -0.540639 0.764297" quat="0.646998 -0.367068 0.243484 -0.622391" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.105593 0.0415598 0.001" pos="-0.119697 -0.648709 0.675521" quat="0.447962 -0.441112 0.417544 -0.656054" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0996126 0.0441025 0.001" pos="-0.0406994 -0.947865 0.714541" quat="0.5712 0.00781503 0.198354 -0.796446" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.08474 0.0376941 0.001" pos="0.0982649 -0.711161 0.693559" quat="0.0751016 0.582884 -0.0787768 0.805233" material="leaf"/>
    <geom name="leaf_161" type="ellipsoid" size="0.106065 0.0453831 0.001" pos="0.117689 -0.150108 0.510558" quat="0.73169 0.184174 0.563872 0.335794" material="leaf"/>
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
    <body name="avocado" pos="-0.0059668 -0.359558 0.564887" quat="0.996951 0.042615 0.065372 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178028 0.0178028 0.0191448" pos="0 0 -0.00351934" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142525 0.0142525 0.018036" pos="0 0 0.00462817" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0206641 0.0016477 0.00145572 0.0533887" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0016477 0.00145572 0.0533887 0.0065908 0.00582289 0.0861133" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0065908 0.00582289 0.0861133 0.0148293 0.0131015 0.118838" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00143603 -0.0502338 0.597886" xyaxes="-0.999518 0.0310463 0 -0.00248871 -0.0801225 0.996782" fovy="69.4"/>
  </worldbody>
</mujoco>
