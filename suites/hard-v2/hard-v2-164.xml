<mujoco model="hard-v2-164">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.261369" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.261369 0.0899877 -0.501859 0.550555" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0899877 -0.501859 0.550555 0.212799 -0.521849 0.73972" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.212799 -0.521849 0.73972 0.280183 -0.565714 0.8883" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.212799 -0.521849 0.73972 0.247689 -0.467493 0.852196" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0899877 -0.501859 0.550555 0.201207 -0.432571 0.699345" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.201207 -0.432571 0.699345 0.207766 -0.389638 0.756622" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.201207 -0.432571 0.699345 0.242133 -0.390625 0.734559" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.261369 -0.0940482 -0.446635 0.53403" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0940482 -0.446635 0.53403 -0.077293 -0.336051 0.662362" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0940482 -0.446635 0.53403 -0.121604 -0.476371 0.716829" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.121604 -0.476371 0.716829 -0.0936896 -0.48769 0.848271" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.121604 -0.476371 0.716829 -0.100296 -0.437148 0.858878" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.261369 -0.059698 -0.640734 0.508044" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.059698 -0.640734 0.508044 -0.180004 -0.770267 0.617725" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.180004 -0.770267 0.617725 -0.277701 -0.873898 0.641109" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.180004 -0.770267 0.617725 -0.275977 -0.804949 0.692869" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.180004 -0.770267 0.617725 -0.316109 -0.856461 0.646587" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.059698 -0.640734 0.508044 -0.0516626 -0.685999 0.691407" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0516626 -0.685999 0.691407 -0.0107718 -0.765105 0.813236" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0516626 -0.685999 0.691407 -0.0399148 -0.65496 0.831738" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.059698 -0.640734 0.508044 -0.083582 -0.660849 0.735784" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.083582 -0.660849 0.735784 -0.147782 -0.644598 0.859809" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.083582 -0.660849 0.735784 -0.0882773 -0.735236 0.859976" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.261369 0.0781299 -0.676122 0.492531" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0781299 -0.676122 0.492531 0.120399 -0.738861 0.708214" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.120399 -0.738861 0.708214 0.21583 -0.72769 0.839071" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.120399 -0.738861 0.708214 0.0924853 -0.768307 0.841023" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.120399 -0.738861 0.708214 0.166485 -0.847121 0.822014" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0781299 -0.676122 0.492531 0.218952 -0.779485 0.560577" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.218952 -0.779485 0.560577 0.298316 -0.861853 0.584485" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.218952 -0.779485 0.560577 0.332346 -0.79585 0.608705" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.218952 -0.779485 0.560577 0.350856 -0.83136 0.576773" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0781299 -0.676122 0.492531 0.184738 -0.679777 0.64488" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.184738 -0.679777 0.64488 0.254692 -0.643721 0.736844" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.184738 -0.679777 0.64488 0.231927 -0.715419 0.742713" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.184738 -0.679777 0.64488 0.226816 -0.636037 0.74228" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.117949 -0.469643 0.741195 0.00797656 -0.406401 0.704844" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.086527 0.0321451 0.001" pos="0.178337 -0.781362 0.916669" quat="0.527313 -0.193125 -0.477133 -0.676009" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107273 0.0425254 0.001" pos="-0.0865447 -0.370417 0.861528" quat="0.733326 -0.119362 -0.316324 0.589852" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.086474 0.0283652 0.001" pos="0.300486 -0.682596 0.805953" quat="0.956439 0.0485513 0.181941 0.22308" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0627684 0.0247473 0.001" pos="0.140403 -0.901355 0.778077" quat="0.604136 0.107057 0.149812 -0.775316" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0548674 0.0217073 0.001" pos="-0.261424 -0.81366 0.759457" quat="0.731399 0.236023 -0.630029 0.111411" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0664627 0.0251733 0.001" pos="0.0983126 -0.872036 0.848772" quat="0.274102 -0.175947 -0.231612 -0.91666" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0745599 0.0284276 0.001" pos="0.175991 -0.568716 0.723818" quat="0.534523 0.00327975 -0.10286 0.838865" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.1001 0.0365143 0.001" pos="-0.114731 -0.743097 0.894354" quat="0.754078 0.109586 -0.430535 -0.483733" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0483819 0.0203697 0.001" pos="0.2402 -0.606206 0.916211" quat="0.335052 -0.268927 0.0657095 -0.900611" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0609322 0.0246187 0.001" pos="0.368658 -0.854573 0.635894" quat="0.84275 0.116904 -0.499925 -0.161804" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.11148 0.0397304 0.001" pos="0.365303 -0.945473 0.532279" quat="0.758718 -0.0913589 0.29645 -0.572816" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0796563 0.0292882 0.001" pos="-0.127698 -0.259679 0.638142" quat="0.483475 0.000202227 0.264961 0.834294" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111354 0.0436355 0.001" pos="0.0251653 -0.282489 0.623151" quat="0.949379 -0.110338 0.0651127 0.286818" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0687883 0.0255825 0.001" pos="0.360925 -0.870524 0.589562" quat="0.831379 0.0505857 0.0923602 -0.545638" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0430106 0.0180026 0.001" pos="0.015855 -0.810413 0.790083" quat="0.845248 0.144461 0.13055 -0.497638" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0585769 0.0198643 0.001" pos="0.239784 -0.751132 0.756025" quat="0.972782 -0.0997003 0.177779 -0.110225" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0883469 0.0339895 0.001" pos="-0.169035 -0.88761 0.607299" quat="0.785151 0.157045 -0.0285987 -0.598379" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.123586 0.0375288 0.001" pos="-0.0207461 -0.788152 0.840082" quat="0.761052 0.0805882 -0.355902 -0.536319" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0444901 0.0166412 0.001" pos="0.225703 -0.420286 0.803834" quat="0.785087 -0.187783 -0.414686 -0.420013" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.122349 0.0403858 0.001" pos="-0.213443 -0.470254 0.913231" quat="0.0169911 0.25252 0.187507 0.949098" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0768365 0.0289352 0.001" pos="0.238079 -0.698978 0.730292" quat="0.946305 0.183202 0.211106 0.162412" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.119985 0.05 0.001" pos="0.181685 -0.63948 0.84536" quat="-0.0423184 0.502596 0.128609 0.853854" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.100585 0.0404541 0.001" pos="0.167672 -0.851327 0.869564" quat="0.85016 -0.320112 0.0121126 -0.417864" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0403158 0.015 0.001" pos="-0.0881698 -0.68638 0.813631" quat="0.123654 -0.283294 0.314977 -0.897354" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116158 0.0397049 0.001" pos="-0.322265 -0.965737 0.718858" quat="0.650345 -0.231482 -0.173645 -0.702364" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.1059 0.0372633 0.001" pos="-0.151052 -0.62105 0.865138" quat="0.0700914 0.188321 0.414306 0.887679" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.106405 0.0411786 0.001" pos="-0.0564303 -0.535656 0.914655" quat="0.786437 -0.249351 -0.116794 -0.552902" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0610238 0.0267628 0.001" pos="0.377265 -0.826838 0.510203" quat="0.793984 0.359517 0.444645 -0.206464" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0985211 0.0397522 0.001" pos="0.117128 -0.410525 0.813947" quat="0.102718 -0.310071 -0.137793 -0.93505" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0939285 0.0404679 0.001" pos="-0.351725 -0.741545 0.658135" quat="0.264169 -0.160437 -0.136369 0.941211" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0976111 0.0354 0.001" pos="-0.0704605 -0.692699 0.915441" quat="0.849232 0.252895 -0.452751 -0.0993245" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.11431 0.0439558 0.001" pos="0.307411 -0.68691 0.764322" quat="0.940084 0.232017 0.216469 0.124701" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0821966 0.031677 0.001" pos="0.159172 -0.572808 0.722962" quat="0.484615 -0.0502865 -0.288179 0.824362" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0544947 0.0226066 0.001" pos="-0.0769949 -0.399141 0.686679" quat="0.73248 0.0358157 -0.624882 -0.267794" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0571065 0.0204197 0.001" pos="-0.136789 -0.544929 0.805566" quat="0.539085 -0.0492719 -0.178331 -0.82168" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.10388 0.0374599 0.001" pos="-0.298432 -0.966838 0.632468" quat="0.722504 -0.0190362 0.0850055 -0.685856" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.118996 0.05 0.001" pos="-0.114334 -0.387196 0.77981" quat="0.531947 -0.281819 -0.504798 -0.6187" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0481063 0.0151761 0.001" pos="0.0545879 -0.808663 0.812239" quat="0.394426 -0.0506445 0.191642 -0.897294" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0857221 0.0329304 0.001" pos="-0.144626 -0.816069 0.8391" quat="0.466451 -0.0519416 0.314068 -0.82528" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102205 0.0457645 0.001" pos="-0.0643125 -0.682365 0.9234" quat="0.898515 0.0146655 -0.408885 -0.158964" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105032 0.0428287 0.001" pos="0.0256177 -0.500643 0.850651" quat="0.869942 0.490084 -0.035174 -0.0422063" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0863687 0.0352976 0.001" pos="0.361757 -0.929176 0.566025" quat="0.746637 -0.138865 0.183319 -0.624214" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0621648 0.024306 0.001" pos="0.333826 -0.817722 0.614528" quat="0.917965 0.283054 -0.225028 0.163043" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0726064 0.028708 0.001" pos="0.29205 -0.384971 0.759684" quat="0.815349 -0.568649 -0.107853 0.0145944" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.070393 0.0313912 0.001" pos="0.290455 -0.525495 0.898007" quat="0.840945 0.207901 -0.394691 -0.306281" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0862265 0.0320477 0.001" pos="0.250485 -0.809697 0.783321" quat="0.938383 -0.344865 -0.0118825 -0.0191113" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.114375 0.0437852 0.001" pos="0.315847 -0.719787 0.685752" quat="0.813808 0.0247851 -0.473889 0.335457" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0583586 0.0180495 0.001" pos="-0.070214 -0.66336 0.857406" quat="0.90313 0.119527 -0.411192 -0.0314627" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.084249 0.0371829 0.001" pos="-0.024243 -0.55696 0.832596" quat="0.69751 -0.304026 -0.264469 0.59254" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0962948 0.0431409 0.001" pos="-0.191697 -0.388432 0.757529" quat="0.411897 0.00597658 -0.181603 0.892931" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114288 0.0411067 0.001" pos="0.249696 -0.626197 0.769213" quat="0.881731 0.029383 0.092646 0.461631" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0943145 0.029794 0.001" pos="-0.202413 -0.734511 0.851885" quat="0.449027 0.0500535 -0.213705 -0.866141" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0515641 0.0171724 0.001" pos="-0.043376 -0.822877 0.809306" quat="0.495382 -0.102437 0.226849 -0.832252" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.12241 0.0467819 0.001" pos="0.349484 -0.459168 0.763043" quat="0.948228 -0.18581 -0.102018 -0.236496" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107467 0.0435021 0.001" pos="0.268309 -0.968691 0.539018" quat="0.555063 -0.294801 0.592538 -0.50388" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.101872 0.0445657 0.001" pos="-0.0239681 -0.242754 0.616413" quat="0.850728 0.0663081 0.26602 0.44844" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0869813 0.0261677 0.001" pos="0.292868 -0.706296 0.75975" quat="0.909946 0.170543 -0.234301 -0.296675" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0830635 0.0320353 0.001" pos="0.334047 -0.604233 0.694893" quat="0.858096 0.410221 0.294203 0.0939912" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0683755 0.0303316 0.001" pos="-0.121804 -0.648814 0.852315" quat="0.378471 0.374909 -0.105349 0.839705" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0554506 0.0173171 0.001" pos="0.290591 -0.635237 0.883663" quat="0.754873 -0.0635155 0.0979008 -0.645405" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0781353 0.0319391 0.001" pos="0.221295 -0.543631 0.732037" quat="0.61309 0.30738 0.395864 0.61068" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0610705 0.0236098 0.001" pos="0.0494131 -0.710688 0.865752" quat="0.357459 0.298522 0.253377 0.847884" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0641867 0.0201348 0.001" pos="-0.135983 -0.569395 0.860597" quat="0.704775 0.159459 0.00578433 0.691254" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.100451 0.0368213 0.001" pos="-0.0465327 -0.636264 0.890405" quat="0.814273 0.0925551 -0.415234 0.394935" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12261 0.04902 0.001" pos="0.229132 -0.960888 0.600054" quat="0.587065 -0.101716 -0.0118064 -0.803038" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103266 0.0396413 0.001" pos="0.301605 -0.805673 0.819739" quat="0.860994 0.35825 -0.0640855 -0.355302" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.114059 0.0496766 0.001" pos="-0.0402772 -0.851235 0.830035" quat="0.818823 0.124463 0.0569224 -0.557492" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0871034 0.0366107 0.001" pos="-0.111485 -0.555929 0.883404" quat="0.734296 0.322368 0.0137236 0.597243" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0947435 0.0323283 0.001" pos="0.00193666 -0.528456 0.824163" quat="0.968992 -0.145473 0.0244068 -0.198233" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0554492 0.0229387 0.001" pos="0.191393 -0.845361 0.741655" quat="0.898973 -0.087878 0.283817 -0.321827" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121734 0.0473618 0.001" pos="0.343188 -0.738263 0.790448" quat="0.962629 0.197637 0.169324 -0.0749247" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0712053 0.0293405 0.001" pos="-0.29979 -0.878258 0.660006" quat="0.551009 0.138571 0.0845576 -0.818558" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0666284 0.025698 0.001" pos="-0.0833753 -0.342228 0.534719" quat="0.726442 -0.0938088 0.215033 0.645943" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.107759 0.0411091 0.001" pos="0.139683 -0.86678 0.758799" quat="0.7689 0.146063 -0.171268 -0.598436" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0576407 0.0238726 0.001" pos="0.271005 -0.616777 0.663481" quat="0.913424 -0.081083 0.192776 0.349169" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0498371 0.0170241 0.001" pos="-0.0629177 -0.296797 0.615034" quat="0.792922 -0.0422238 0.240747 0.558152" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.107202 0.0363284 0.001" pos="0.0366344 -0.691736 0.898694" quat="0.427032 0.71527 0.0942485 0.545114" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.100457 0.0361875 0.001" pos="0.335164 -0.722279 0.699811" quat="0.934541 0.333832 0.0823435 -0.0916971" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0797653 0.0331074 0.001" pos="0.162741 -0.730487 0.892153" quat="0.926927 0.107173 -0.262636 0.245646" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0726044 0.0222306 0.001" pos="-0.297834 -0.92985 0.618486" quat="0.699562 0.135845 0.0643675 -0.698582" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.08728 0.0311913 0.001" pos="-0.147301 -0.510296 0.909271" quat="0.210352 -0.480526 0.395104 -0.754148" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0422001 0.015 0.001" pos="-0.0411733 -0.718198 0.800626" quat="0.707529 -0.17529 -0.165613 -0.664265" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104791 0.0390711 0.001" pos="-0.0327958 -0.70073 0.908899" quat="0.620362 0.176295 -0.523008 0.557255" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0867087 0.0266455 0.001" pos="0.0642651 -0.6997 0.783938" quat="0.884426 -0.422761 -0.182975 0.0747273" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0788439 0.0328502 0.001" pos="-0.172524 -0.698389 0.8521" quat="0.0385999 0.201857 0.0879415 0.974695" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0642312 0.02517 0.001" pos="0.296778 -0.605131 0.721598" quat="0.968769 0.0546857 0.145623 0.193104" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0792597 0.0342626 0.001" pos="0.162882 -0.761536 0.902669" quat="0.247492 -0.459074 -0.0803417 -0.849437" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0760058 0.0329999 0.001" pos="-0.361363 -0.842574 0.715054" quat="0.177563 0.396323 -0.289889 0.852857" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0608003 0.0185138 0.001" pos="0.192655 -0.667059 0.755579" quat="0.850409 -0.0630227 -0.00387472 0.522319" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.111041 0.0356015 0.001" pos="-0.362804 -0.882735 0.548559" quat="0.0208179 0.402447 -0.0398072 -0.914341" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0717711 0.0273635 0.001" pos="0.0352679 -0.832336 0.833363" quat="0.400985 0.0809471 -0.107904 -0.906099" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0868882 0.0299048 0.001" pos="-0.165722 -0.492286 0.914198" quat="0.3245 -0.271347 -0.0820036 -0.902411" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0991556 0.0364309 0.001" pos="0.284617 -0.946119 0.659226" quat="0.649485 -0.147324 -0.357122 -0.654927" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0624742 0.0222062 0.001" pos="0.226267 -0.815679 0.775549" quat="0.968616 0.240539 0.0133197 -0.0612032" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0508884 0.0207158 0.001" pos="0.199677 -0.806987 0.85293" quat="0.517338 0.728869 -0.0499625 0.445662" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0910004 0.0327618 0.001" pos="0.154497 -0.643244 0.819443" quat="-0.038122 -0.396764 0.172234 -0.900811" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0952761 0.0302157 0.001" pos="0.0507574 -0.851056 0.776188" quat="0.475702 -0.167475 0.333638 -0.796458" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.122505 0.05 0.001" pos="0.386637 -0.794623 0.490831" quat="0.91414 -0.0256716 0.404544 -0.00568847" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0752275 0.0238192 0.001" pos="-0.0508818 -0.55245 0.787842" quat="0.900625 -0.0408164 -0.00367791 -0.432661" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.113279 0.0371566 0.001" pos="-0.065077 -0.591408 0.942188" quat="0.87713 -0.230231 -0.400517 0.131232" material="leaf"/>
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
    <body name="avocado" pos="-0.0138928 -0.388591 0.600464" quat="0.994327 0.0982107 0.0408354 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217513 0.0217513 0.0302214" pos="0 0 -0.00484672" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178905 0.0178905 0.0286944" pos="0 0 0.00637377" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0330682 0.00146413 0.000343912 0.0578031" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00146413 0.000343912 0.0578031 0.00585652 0.00137565 0.0825379" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00585652 0.00137565 0.0825379 0.0131772 0.00309521 0.107273" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0128539 -0.0876551 0.608072" xyaxes="-0.997605 0.0691714 0 -0.00193577 -0.0279181 0.999608" fovy="69.4"/>
  </worldbody>
</mujoco>
