<mujoco model="hard-v2-120">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.288711" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.288711 0.0755356 -0.495788 0.490447" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0755356 -0.495788 0.490447 0.109557 -0.399928 0.612497" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.109557 -0.399928 0.612497 0.137594 -0.36642 0.704813" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.109557 -0.399928 0.612497 0.130488 -0.382822 0.723856" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.109557 -0.399928 0.612497 0.139187 -0.312333 0.667656" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0755356 -0.495788 0.490447 0.128714 -0.512936 0.634888" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.128714 -0.512936 0.634888 0.123482 -0.528526 0.728639" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.128714 -0.512936 0.634888 0.16937 -0.477387 0.733622" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.288711 0.0149072 -0.4256 0.492229" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0149072 -0.4256 0.492229 0.0635328 -0.405001 0.623101" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0635328 -0.405001 0.623101 0.0679356 -0.354177 0.695222" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0635328 -0.405001 0.623101 0.0892912 -0.408615 0.719059" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0149072 -0.4256 0.492229 0.0596651 -0.322732 0.597691" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0596651 -0.322732 0.597691 0.0471717 -0.271176 0.658406" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0596651 -0.322732 0.597691 0.0532948 -0.272 0.661303" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.288711 -0.0860241 -0.509814 0.430837" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0860241 -0.509814 0.430837 -0.137317 -0.455141 0.510404" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.137317 -0.455141 0.510404 -0.174442 -0.443579 0.576756" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.137317 -0.455141 0.510404 -0.189462 -0.443039 0.571674" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.137317 -0.455141 0.510404 -0.161685 -0.431682 0.588314" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0860241 -0.509814 0.430837 -0.112435 -0.5304 0.545575" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.112435 -0.5304 0.545575 -0.158626 -0.49976 0.619149" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.112435 -0.5304 0.545575 -0.147797 -0.574696 0.620312" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.112435 -0.5304 0.545575 -0.178745 -0.545787 0.607287" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.288711 -0.00892333 -0.574166 0.417413" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.00892333 -0.574166 0.417413 -0.0907351 -0.615837 0.477405" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0907351 -0.615837 0.477405 -0.133652 -0.643247 0.538439" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0907351 -0.615837 0.477405 -0.132571 -0.647472 0.540597" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0907351 -0.615837 0.477405 -0.156464 -0.622259 0.489156" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.00892333 -0.574166 0.417413 0.0242123 -0.615441 0.507642" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0242123 -0.615441 0.507642 0.0284457 -0.625435 0.583292" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0242123 -0.615441 0.507642 0.009253 -0.651719 0.564907" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0242123 -0.615441 0.507642 0.0456767 -0.677223 0.547371" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.00892333 -0.574166 0.417413 0.00817629 -0.569702 0.514026" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.00817629 -0.569702 0.514026 0.00772362 -0.534004 0.577448" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.00817629 -0.569702 0.514026 0.0326319 -0.540747 0.566682" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.288711 0.054154 -0.574823 0.488616" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.054154 -0.574823 0.488616 0.143954 -0.652885 0.593727" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.143954 -0.652885 0.593727 0.179495 -0.726659 0.676192" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.143954 -0.652885 0.593727 0.238321 -0.683227 0.640152" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.143954 -0.652885 0.593727 0.192608 -0.741474 0.634863" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.054154 -0.574823 0.488616 0.0831064 -0.683973 0.581255" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.0831064 -0.683973 0.581255 0.108678 -0.724926 0.67078" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0831064 -0.683973 0.581255 0.156993 -0.743319 0.63729" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0831064 -0.683973 0.581255 0.0913642 -0.722795 0.661552" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.054154 -0.574823 0.488616 0.0416855 -0.651774 0.597537" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0416855 -0.651774 0.597537 0.0637838 -0.671083 0.674238" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0416855 -0.651774 0.597537 0.0813556 -0.714955 0.666449" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0674914 -0.359305 0.687946 -0.012051 -0.346797 0.683988" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.076113 0.0322655 0.001" pos="-0.254622 -0.561912 0.559494" quat="0.178089 0.227798 0.317565 -0.903075" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0836743 0.0296952 0.001" pos="-0.0616224 -0.4646 0.566925" quat="0.384578 0.0266796 0.201119 0.900522" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0485838 0.0192962 0.001" pos="-0.0967639 -0.691034 0.568791" quat="0.81434 -0.334568 -0.0932542 -0.464994" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0869564 0.0360606 0.001" pos="-0.177057 -0.708288 0.516064" quat="0.54068 0.0718167 -0.377057 -0.748556" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0928096 0.0327416 0.001" pos="-0.139673 -0.404503 0.65749" quat="0.706785 0.469572 -0.285006 0.44579" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0838933 0.0258928 0.001" pos="0.170929 -0.764538 0.60368" quat="0.934931 0.0796782 0.0883428 -0.334292" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.117767 0.0496586 0.001" pos="0.0911079 -0.168101 0.595881" quat="0.805734 -0.0465994 0.174671 0.564013" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0645981 0.0242427 0.001" pos="-0.0927205 -0.71182 0.550005" quat="0.83926 -0.0389863 -0.125909 -0.527513" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.105194 0.0426143 0.001" pos="-0.104693 -0.7602 0.529766" quat="0.764386 -0.0103924 0.00531209 -0.644653" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.045561 0.0198096 0.001" pos="0.0643363 -0.670644 0.671632" quat="0.548194 0.0572249 -0.565583 0.613453" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0907546 0.0304316 0.001" pos="-0.147659 -0.731288 0.484732" quat="0.593333 0.0203879 0.224599 -0.772719" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0675034 0.0232112 0.001" pos="-0.221492 -0.593748 0.560613" quat="0.403732 0.0872268 0.357529 -0.837595" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0980265 0.0410704 0.001" pos="0.0810017 -0.629931 0.719423" quat="0.548948 0.0818506 -0.178542 -0.812453" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0641702 0.0257653 0.001" pos="0.0928603 -0.315288 0.740922" quat="0.51148 0.0274249 -0.165527 0.842755" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109869 0.0419464 0.001" pos="0.1266 -0.838004 0.631871" quat="0.785984 -0.156854 0.244267 -0.545856" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0409131 0.0150482 0.001" pos="0.0434116 -0.63747 0.606817" quat="0.893026 0.0892527 -0.401401 0.182799" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0427632 0.0186491 0.001" pos="-0.201487 -0.495683 0.619446" quat="0.507343 0.135512 -0.0305172 0.850475" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0557527 0.0224782 0.001" pos="0.174889 -0.539161 0.759915" quat="0.733927 -0.207893 -0.223078 -0.606933" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0981099 0.0304966 0.001" pos="0.282031 -0.748868 0.642441" quat="0.967582 -0.181705 0.136569 -0.110081" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0743274 0.0240573 0.001" pos="0.147184 -0.787288 0.562622" quat="0.78037 0.146762 0.251279 -0.553483" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0530628 0.0183781 0.001" pos="0.08705 -0.232452 0.620124" quat="0.836925 0.176614 0.260982 0.447495" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0877946 0.0389978 0.001" pos="-0.122291 -0.671721 0.604643" quat="0.783243 -0.0399552 0.104234 -0.611612" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0550699 0.0219314 0.001" pos="0.168951 -0.421602 0.729956" quat="0.812032 -0.280703 -0.106469 -0.500474" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114223 0.0462542 0.001" pos="0.273525 -0.782838 0.614388" quat="0.939097 0.0179502 0.203918 -0.276029" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0939178 0.0302938 0.001" pos="0.143709 -0.811781 0.626975" quat="0.606559 -0.0176828 0.269928 -0.747604" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0890057 0.0317576 0.001" pos="0.190126 -0.384006 0.701049" quat="0.759442 -0.231459 -0.0753469 0.603322" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0546124 0.0174365 0.001" pos="-0.212693 -0.500635 0.588044" quat="0.473533 -0.0320622 -0.112105 -0.873024" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0504252 0.0190578 0.001" pos="0.0613463 -0.529091 0.705013" quat="0.0663357 -0.0759773 -0.206002 -0.97334" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0910475 0.0312996 0.001" pos="0.0930041 -0.773951 0.654657" quat="0.380742 -0.118835 0.141868 -0.905973" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0640881 0.0286682 0.001" pos="0.121329 -0.4804 0.727747" quat="0.827804 0.13147 -0.149649 -0.524463" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.120639 0.0462912 0.001" pos="0.123585 -0.661154 0.722455" quat="0.697146 0.105264 -0.156185 -0.691746" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.121621 0.05 0.001" pos="-0.130057 -0.32313 0.612609" quat="0.454575 0.657654 0.338113 0.49652" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118677 0.0444938 0.001" pos="-0.218393 -0.72544 0.479111" quat="0.395585 0.115881 0.257806 -0.873854" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.122695 0.05 0.001" pos="0.129126 -0.791615 0.731715" quat="0.419669 -0.365306 -0.221729 -0.800791" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0651537 0.0255468 0.001" pos="-0.177915 -0.560827 0.667341" quat="0.570473 -0.232773 -0.218327 -0.756776" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0685724 0.0217538 0.001" pos="-0.225218 -0.597136 0.598248" quat="0.0768222 0.175794 -0.365724 -0.910737" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0935803 0.0371932 0.001" pos="0.0888965 -0.631026 0.630244" quat="0.91279 0.147895 -0.357376 0.131238" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0465892 0.0184221 0.001" pos="-0.227403 -0.42492 0.529447" quat="0.224297 -0.178957 0.207866 0.935124" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.055536 0.0221009 0.001" pos="0.134449 -0.807466 0.655694" quat="0.578164 0.0839132 -0.334443 -0.739482" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117491 0.05 0.001" pos="0.0690939 -0.422582 0.521889" quat="0.785839 -0.160327 0.0788472 0.59206" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.106674 0.0389693 0.001" pos="-0.0225289 -0.628336 0.748585" quat="0.22425 0.308261 -0.0988372 0.919194" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0991978 0.030186 0.001" pos="0.0417752 -0.755749 0.469365" quat="0.6407 0.298438 0.16451 -0.688023" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0783129 0.025262 0.001" pos="-0.119968 -0.663532 0.613913" quat="0.706613 0.387059 -0.246509 -0.538624" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0507722 0.0171816 0.001" pos="0.143531 -0.698124 0.67975" quat="0.976728 0.136604 -0.0835657 0.142684" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.070464 0.0260348 0.001" pos="0.157592 -0.70028 0.642606" quat="0.963451 -0.263114 0.047369 0.0169942" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0840038 0.0326517 0.001" pos="0.24912 -0.780769 0.65322" quat="0.629896 -0.397199 0.277881 -0.606833" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.10557 0.0473744 0.001" pos="0.0131688 -0.572453 0.736993" quat="0.184715 -0.0821077 0.0841373 -0.975735" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0566599 0.0230139 0.001" pos="0.230771 -0.70295 0.622454" quat="0.971026 -0.201947 0.10145 -0.0776754" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0734695 0.0291361 0.001" pos="0.187966 -0.433063 0.720324" quat="0.882416 0.189992 -0.281609 -0.325486" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0696935 0.0260208 0.001" pos="-0.184581 -0.612439 0.415179" quat="-0.105517 -0.467916 -0.289027 0.828483" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0509403 0.0189761 0.001" pos="-0.178367 -0.382448 0.587758" quat="0.679707 -0.287226 -0.457577 0.496107" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0433396 0.0159835 0.001" pos="0.143834 -0.761443 0.630937" quat="0.400924 -0.214938 0.274577 -0.847153" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0775854 0.0296501 0.001" pos="0.191972 -0.690905 0.687097" quat="0.946496 -0.244886 -0.15267 0.144458" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0722766 0.0300031 0.001" pos="-0.12152 -0.425557 0.646246" quat="0.820332 0.199084 -0.0599442 0.532755" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.117251 0.0479748 0.001" pos="0.193955 -0.7041 0.756969" quat="0.700835 0.391989 -0.40831 0.434116" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0450057 0.015 0.001" pos="-0.196161 -0.458192 0.597609" quat="0.413387 -0.127879 0.159704 0.887272" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11899 0.0457464 0.001" pos="-0.117122 -0.468783 0.679501" quat="0.458568 0.559964 -0.059886 0.687437" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0624757 0.0247301 0.001" pos="0.212751 -0.537252 0.739564" quat="0.905327 0.0903094 -0.20651 -0.359974" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106385 0.0438812 0.001" pos="0.146019 -0.536477 0.533428" quat="0.95497 -0.279916 0.0710295 0.0680806" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0737305 0.0275898 0.001" pos="0.132458 -0.688974 0.540429" quat="0.976849 -0.19671 0.046706 -0.0699224" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0927153 0.0298182 0.001" pos="0.0496079 -0.645848 0.715131" quat="0.4173 0.376998 -0.0884693 0.822135" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0646355 0.0273488 0.001" pos="0.213088 -0.539157 0.690827" quat="0.823542 -0.489778 0.0680661 -0.277961" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0556403 0.0233894 0.001" pos="-0.00553317 -0.234666 0.650482" quat="0.273239 -0.0932263 -0.0552337 0.955823" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0443517 0.015 0.001" pos="0.0999332 -0.687513 0.714581" quat="0.788192 0.206531 -0.42839 0.390615" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0487566 0.0215243 0.001" pos="-0.194125 -0.474928 0.574223" quat="0.157752 -0.306486 -0.427783 0.835573" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.065524 0.0255906 0.001" pos="0.100508 -0.295521 0.713875" quat="0.510326 -0.0963804 -0.263779 0.812834" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0698255 0.0294221 0.001" pos="0.132022 -0.305608 0.67476" quat="0.773316 -0.531213 -0.119201 0.32494" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0695524 0.025411 0.001" pos="0.136754 -0.343863 0.700595" quat="0.891567 0.171542 0.020649 0.418636" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0432448 0.015 0.001" pos="0.0803599 -0.566601 0.553246" quat="0.982115 -0.119327 -0.016405 -0.144712" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110803 0.0375674 0.001" pos="0.0990299 -0.309609 0.779292" quat="0.022672 0.597387 0.0718987 0.798402" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0761737 0.0338754 0.001" pos="-0.0128822 -0.732041 0.530528" quat="0.610803 0.0111413 0.261159 -0.74739" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.11822 0.0427303 0.001" pos="0.052152 -0.668942 0.677388" quat="0.635535 0.355376 -0.588544 0.35131" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0745268 0.0275406 0.001" pos="0.136043 -0.467694 0.739049" quat="0.717913 -0.191278 -0.0970829 -0.66226" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0681477 0.0266566 0.001" pos="-0.226495 -0.549388 0.629235" quat="0.141361 0.0822956 0.184628 0.969101" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0511382 0.0209151 0.001" pos="0.0972302 -0.308819 0.673564" quat="0.907095 0.0459054 -0.415506 -0.0492631" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.112286 0.05 0.001" pos="0.00451893 -0.729408 0.743714" quat="-0.0478798 -0.297862 0.209509 -0.930103" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0862806 0.0318282 0.001" pos="0.0358077 -0.714904 0.75691" quat="0.238531 0.467165 -0.386739 0.758481" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0491977 0.0206781 0.001" pos="0.201726 -0.424541 0.717901" quat="0.866178 0.0703432 0.170101 0.4646" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.105107 0.0386849 0.001" pos="0.0967333 -0.835529 0.647321" quat="0.566999 -0.155899 0.019396 -0.808599" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111029 0.0371038 0.001" pos="-0.283215 -0.464341 0.595186" quat="0.119478 -0.0597894 0.251521 -0.958586" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119592 0.05 0.001" pos="0.162539 -0.248164 0.721739" quat="0.960361 -0.0680548 -0.25889 0.0777943" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122408 0.0478286 0.001" pos="-0.185199 -0.756968 0.486744" quat="0.502462 0.20262 -0.0180062 -0.840329" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0534492 0.0206619 0.001" pos="0.194265 -0.334336 0.685779" quat="0.971718 -0.0680957 -0.222656 -0.0393827" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0553553 0.0181983 0.001" pos="-0.124973 -0.471368 0.610834" quat="0.879422 -0.0286394 -0.425746 -0.211037" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0545486 0.0178491 0.001" pos="0.106833 -0.463047 0.749765" quat="0.259249 0.223478 -0.30752 0.887851" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106744 0.0322357 0.001" pos="-0.0571796 -0.215 0.632785" quat="0.182116 -0.192692 -0.386947 0.883162" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103628 0.0336069 0.001" pos="-0.198707 -0.575646 0.397139" quat="0.227404 -0.409601 0.0348836 0.882778" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0468211 0.0150297 0.001" pos="0.155198 -0.769989 0.583096" quat="0.81203 -0.099274 0.41661 -0.396469" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0821836 0.027752 0.001" pos="0.175623 -0.450472 0.736106" quat="0.858228 0.148884 -0.163549 0.463174" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0703171 0.0299799 0.001" pos="0.137957 -0.740654 0.613205" quat="0.926823 0.153347 0.194787 -0.282031" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0744597 0.0225174 0.001" pos="0.160918 -0.78519 0.706191" quat="0.437703 -0.362348 -0.26624 -0.778612" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0826123 0.0272612 0.001" pos="0.227892 -0.384596 0.729648" quat="0.934933 -0.353431 -0.0249654 -0.0190899" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0480892 0.015 0.001" pos="0.13583 -0.303547 0.699893" quat="0.690659 0.0949589 0.152762 0.700455" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0971859 0.03817 0.001" pos="0.0926674 -0.774373 0.728823" quat="0.285108 -0.178136 -0.256561 -0.906177" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0659467 0.0247904 0.001" pos="0.186568 -0.706178 0.682354" quat="0.958054 -0.251502 -0.0994987 0.0947548" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0620103 0.0190751 0.001" pos="-0.129824 -0.435906 0.591816" quat="0.740876 0.127147 0.0895129 0.653394" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101822 0.0455846 0.001" pos="0.175678 -0.369006 0.725341" quat="0.946167 0.263124 -0.186777 0.0254692" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.121413 0.0450666 0.001" pos="-0.0659769 -0.463102 0.613557" quat="0.364128 0.13207 -0.214443 0.89665" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0555776 0.0246232 0.001" pos="0.0375129 -0.620519 0.62081" quat="0.715104 -0.431534 -0.549034 -0.0310758" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.112917 0.0433378 0.001" pos="0.184498 -0.651222 0.652656" quat="0.91353 0.402911 0.0202239 0.0521172" material="leaf"/>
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
    <body name="avocado" pos="-0.0153988 -0.340558 0.60599" quat="0.995172 0.0116681 0.0974521 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195944 0.0195944 0.0273324" pos="0 0 -0.00180171" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180382 0.0180382 0.0267647" pos="0 0 0.00236937" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0271341 -0.00131763 -0.000490952 0.0438525" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00131763 -0.000490952 0.0438525 -0.00527052 -0.00196381 0.0605709" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00527052 -0.00196381 0.0605709 -0.0118587 -0.00441857 0.0772893" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.033511 0.0124951 0.657897" xyaxes="-0.98467 0.174427 0 -0.0362992 -0.204916 0.978106" fovy="69.4"/>
  </worldbody>
</mujoco>
