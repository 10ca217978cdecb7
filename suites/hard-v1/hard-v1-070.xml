<mujoco model="hard-v1-070">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313463" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313463 0.0466462 -0.449579 0.462215" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0466462 -0.449579 0.462215 0.0195301 -0.371139 0.549785" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0195301 -0.371139 0.549785 -0.0192151 -0.338718 0.609076" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0195301 -0.371139 0.549785 0.0311931 -0.302994 0.602023" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0195301 -0.371139 0.549785 -0.00376632 -0.287637 0.588626" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0466462 -0.449579 0.462215 0.0465861 -0.425666 0.559877" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0465861 -0.425666 0.559877 0.0519297 -0.378429 0.598388" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0465861 -0.425666 0.559877 0.0700743 -0.387981 0.614241" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0465861 -0.425666 0.559877 0.0767952 -0.387072 0.601904" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.313463 -0.0507926 -0.477362 0.490529" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0507926 -0.477362 0.490529 -0.108121 -0.392181 0.551115" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.108121 -0.392181 0.551115 -0.111584 -0.318449 0.604708" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.108121 -0.392181 0.551115 -0.113739 -0.318098 0.582872" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0507926 -0.477362 0.490529 -0.153067 -0.402653 0.572422" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.153067 -0.402653 0.572422 -0.235852 -0.335148 0.578589" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.153067 -0.402653 0.572422 -0.231917 -0.354293 0.580907" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.153067 -0.402653 0.572422 -0.184275 -0.334587 0.655204" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.313463 -0.0437481 -0.579066 0.485788" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0437481 -0.579066 0.485788 -0.0980419 -0.573112 0.59634" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0980419 -0.573112 0.59634 -0.108037 -0.574722 0.684569" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0980419 -0.573112 0.59634 -0.153344 -0.541517 0.652513" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0437481 -0.579066 0.485788 -0.125739 -0.667488 0.531682" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.125739 -0.667488 0.531682 -0.1863 -0.717646 0.537479" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.125739 -0.667488 0.531682 -0.190859 -0.680391 0.589956" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.125739 -0.667488 0.531682 -0.157722 -0.753085 0.57415" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.313463 0.0587013 -0.587849 0.482479" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0587013 -0.587849 0.482479 0.104721 -0.684874 0.556904" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.104721 -0.684874 0.556904 0.118975 -0.728394 0.649001" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.104721 -0.684874 0.556904 0.160719 -0.716039 0.628166" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0587013 -0.587849 0.482479 0.131554 -0.690239 0.524725" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.131554 -0.690239 0.524725 0.150563 -0.74994 0.582244" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.131554 -0.690239 0.524725 0.184556 -0.766474 0.518381" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.131554 -0.690239 0.524725 0.206527 -0.727711 0.545337" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.313463 0.0819591 -0.500828 0.467142" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0819591 -0.500828 0.467142 0.151497 -0.415841 0.53744" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.151497 -0.415841 0.53744 0.218768 -0.374852 0.56993" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.151497 -0.415841 0.53744 0.234787 -0.389473 0.579752" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.151497 -0.415841 0.53744 0.210018 -0.389804 0.593866" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0819591 -0.500828 0.467142 0.182693 -0.515441 0.530629" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.182693 -0.515441 0.530629 0.258849 -0.560129 0.551997" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.182693 -0.515441 0.530629 0.233372 -0.498005 0.593585" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.01 -0.5 0.313463 0.0198155 -0.368064 0.620784" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0559257 0.020149 0.001" pos="-0.227628 -0.360021 0.514715" quat="-0.0104832 -0.538056 -0.215102 0.814934" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.105267 0.0354676 0.001" pos="-0.26626 -0.710991 0.615989" quat="-0.230431 -0.267908 0.626369 -0.69483" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0574175 0.02103 0.001" pos="-0.128516 -0.492161 0.600114" quat="0.651214 -0.0285217 0.138367 0.745628" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0563637 0.0219894 0.001" pos="0.240995 -0.605856 0.508553" quat="0.739947 -0.0980998 0.411581 -0.522931" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0473369 0.0201876 0.001" pos="0.225694 -0.372547 0.628347" quat="0.765355 -0.105784 -0.634121 -0.0305319" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0869288 0.0337781 0.001" pos="-0.311415 -0.372871 0.532251" quat="0.197181 0.191292 0.225683 -0.934663" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0771149 0.0273758 0.001" pos="-0.0299273 -0.281545 0.601993" quat="0.964289 -0.108579 -0.0371452 0.2387" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0948434 0.0324061 0.001" pos="0.162634 -0.297197 0.533396" quat="0.692275 0.0214579 0.098272 0.714589" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.099273 0.0344889 0.001" pos="0.175313 -0.75588 0.415385" quat="0.728442 0.256299 0.505882 -0.384403" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0480542 0.0158984 0.001" pos="0.193971 -0.706542 0.584287" quat="0.835334 -0.472695 -0.278463 -0.035149" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.115763 0.0414451 0.001" pos="0.226521 -0.763617 0.586679" quat="0.9646 -0.109513 0.0641577 -0.231167" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0976616 0.0348685 0.001" pos="-0.154598 -0.703956 0.690977" quat="0.780146 -0.175099 -0.540934 -0.260965" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0554879 0.0230978 0.001" pos="-0.23481 -0.270465 0.606581" quat="0.622951 0.345434 0.0685864 0.698501" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.105526 0.0411659 0.001" pos="0.119259 -0.289475 0.565209" quat="0.715612 0.43811 0.461043 0.288787" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124388 0.0487569 0.001" pos="0.313079 -0.492639 0.556807" quat="0.92589 0.0429722 0.0285757 -0.374252" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0529376 0.0178056 0.001" pos="-0.0606038 -0.618237 0.706295" quat="0.907873 0.157675 -0.230439 -0.312734" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113708 0.0358798 0.001" pos="-0.301635 -0.34455 0.620674" quat="0.0550655 -0.0135546 0.22811 0.971982" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0413573 0.015 0.001" pos="-0.20572 -0.302502 0.592057" quat="0.712739 -0.162052 -0.328071 0.598424" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0847285 0.0322188 0.001" pos="0.105035 -0.737841 0.668652" quat="0.271832 0.448744 -0.357513 0.772606" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0623816 0.0267843 0.001" pos="0.302455 -0.526941 0.57414" quat="0.947217 -0.221719 0.16956 -0.157703" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0880212 0.0328205 0.001" pos="0.180601 -0.782829 0.424797" quat="0.510513 0.539971 0.249789 -0.620817" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0969646 0.0356611 0.001" pos="-0.0124263 -0.321466 0.648042" quat="0.260191 0.259453 0.275175 0.888405" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114671 0.0464023 0.001" pos="-0.0811655 -0.452826 0.689145" quat="0.806008 -0.169589 -0.388142 0.413445" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113673 0.0352606 0.001" pos="0.293826 -0.605796 0.625029" quat="0.829584 -0.235475 -0.016749 -0.506024" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0733995 0.0240875 0.001" pos="0.161096 -0.411611 0.609247" quat="0.864064 -0.482176 0.02746 -0.141935" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0427068 0.0154461 0.001" pos="0.242116 -0.361443 0.522165" quat="0.88339 -0.0867654 0.399127 0.229763" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.124876 0.0401873 0.001" pos="0.0872207 -0.198282 0.544192" quat="0.863058 -0.259895 0.029129 0.432132" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113304 0.0343965 0.001" pos="-0.0981344 -0.255597 0.479228" quat="0.705061 -0.237421 0.315774 0.588903" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11281 0.0406203 0.001" pos="0.0550999 -0.268135 0.563442" quat="0.367338 -0.53482 -0.476401 0.593357" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.077375 0.0267697 0.001" pos="0.00515756 -0.307489 0.562151" quat="0.450887 -0.208655 0.0337021 0.867196" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0676028 0.0224313 0.001" pos="0.212003 -0.655572 0.633387" quat="0.901741 -0.203507 -0.173917 0.339413" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.089631 0.0400192 0.001" pos="0.259181 -0.662582 0.530763" quat="0.66223 0.251076 -0.111107 -0.697186" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0989599 0.0429603 0.001" pos="-0.0231893 -0.278888 0.697015" quat="0.0215593 0.638188 0.0737672 0.766035" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115065 0.045752 0.001" pos="-0.200273 -0.433188 0.59948" quat="0.552478 -0.0932644 0.223987 0.797433" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.115179 0.0459343 0.001" pos="-0.0752756 -0.852306 0.556706" quat="0.895782 0.11934 0.0178013 -0.427804" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0660441 0.0273889 0.001" pos="-0.29856 -0.387536 0.606551" quat="0.183962 -0.182154 0.0803224 -0.962562" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0943927 0.0320829 0.001" pos="0.115068 -0.302345 0.544256" quat="0.801467 -0.180508 0.209318 0.530334" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0658995 0.0293359 0.001" pos="-0.25056 -0.693426 0.498739" quat="0.212943 -0.185156 0.330985 0.900456" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0798544 0.0290388 0.001" pos="-0.160865 -0.376983 0.730897" quat="0.774955 -0.0318447 -0.579271 -0.25075" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111569 0.0498182 0.001" pos="0.184674 -0.406579 0.552064" quat="0.950867 -0.28844 0.107326 0.0337116" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124391 0.0464837 0.001" pos="0.159909 -0.30027 0.556158" quat="0.900486 0.128412 0.263954 0.32088" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0790794 0.0237924 0.001" pos="0.144536 -0.811122 0.618047" quat="0.745288 0.298494 -0.0906991 -0.589255" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.12049 0.0407917 0.001" pos="-0.125171 -0.247827 0.496857" quat="0.660488 0.0850075 0.521551 0.533399" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0690376 0.0268728 0.001" pos="0.0817123 -0.318457 0.557782" quat="0.720471 -0.193741 0.136262 0.651781" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0743558 0.0278065 0.001" pos="0.279847 -0.444974 0.589883" quat="0.923902 -0.20095 0.0888741 -0.313248" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0718193 0.0256791 0.001" pos="0.186369 -0.474627 0.659481" quat="0.37122 0.342615 -0.40612 0.761497" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0976421 0.0408153 0.001" pos="0.146008 -0.81449 0.435091" quat="0.456862 0.433656 0.0953802 -0.770793" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0452355 0.015 0.001" pos="0.254777 -0.3784 0.527446" quat="0.860172 -0.28837 0.320713 0.272195" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0622125 0.0250419 0.001" pos="0.262103 -0.519811 0.484359" quat="0.908338 -0.180537 0.35047 0.139641" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0546536 0.0217206 0.001" pos="0.137681 -0.369197 0.573179" quat="0.925401 0.284062 0.242527 0.0642045" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0499076 0.0198452 0.001" pos="0.207454 -0.428688 0.641058" quat="0.69581 -0.224542 -0.425691 -0.533119" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0516738 0.017953 0.001" pos="0.252777 -0.557543 0.602009" quat="0.836912 0.141456 -0.264097 -0.458063" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0743041 0.031316 0.001" pos="-0.270487 -0.348764 0.673689" quat="0.110426 -0.0715393 -0.332156 -0.934003" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108848 0.0486492 0.001" pos="-0.30873 -0.303271 0.673515" quat="0.289396 0.349323 -0.320498 0.831568" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.084831 0.0293182 0.001" pos="0.186313 -0.301892 0.634804" quat="0.585834 0.195124 -0.089707 0.781458" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0967016 0.0329065 0.001" pos="-0.146453 -0.237253 0.538674" quat="0.560069 -0.171433 0.270268 0.764126" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0824739 0.0333281 0.001" pos="0.156047 -0.657421 0.699934" quat="0.764748 0.334988 -0.170628 0.523287" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.076507 0.0311787 0.001" pos="-0.215531 -0.253674 0.554948" quat="0.627726 -0.419289 -0.213363 0.620189" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0607591 0.0261867 0.001" pos="0.201252 -0.764374 0.570945" quat="0.847478 -0.268085 -0.265924 -0.37309" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107664 0.0479205 0.001" pos="0.0205724 -0.276239 0.60376" quat="0.546029 -0.008658 0.0650008 0.835196" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0559015 0.0201533 0.001" pos="-0.0690258 -0.383584 0.60256" quat="0.254173 -0.101727 0.118569 -0.954458" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0679817 0.020728 0.001" pos="-0.204215 -0.324148 0.507087" quat="0.404604 -0.519506 0.0536233 0.750689" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0449156 0.0152979 0.001" pos="-0.148798 -0.753461 0.511104" quat="0.643338 0.178409 0.373435 -0.644075" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0780789 0.0319321 0.001" pos="0.105507 -0.662049 0.710956" quat="0.374261 0.539293 0.126286 0.743736" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0945466 0.0339882 0.001" pos="-0.215667 -0.238966 0.539006" quat="0.746641 -0.0740548 0.175857 0.637274" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0729733 0.0259929 0.001" pos="-0.0937609 -0.263278 0.543376" quat="0.689817 -0.348616 0.100819 0.626462" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0698305 0.0241647 0.001" pos="0.0887289 -0.41576 0.654064" quat="0.854008 0.0472268 -0.512274 -0.0775615" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0445654 0.015 0.001" pos="0.0583767 -0.33108 0.601066" quat="0.586876 -0.239553 -0.123227 0.763548" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0403245 0.0167302 0.001" pos="-0.0259086 -0.300046 0.571975" quat="0.555498 -0.156116 0.0816852 0.812636" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0598165 0.0251713 0.001" pos="-0.291487 -0.39192 0.566246" quat="0.240979 0.0876681 0.0390852 -0.965772" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0714047 0.0241083 0.001" pos="-0.099842 -0.263688 0.519177" quat="0.547946 -0.527469 0.0281381 0.648645" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.110023 0.0344044 0.001" pos="0.120861 -0.848276 0.618806" quat="0.518164 -0.492504 0.571807 -0.40247" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0973918 0.0375046 0.001" pos="0.138319 -0.291119 0.63388" quat="0.988144 -0.0120688 -0.144055 0.0517064" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.103853 0.0440897 0.001" pos="-0.239043 -0.237924 0.640794" quat="0.683481 0.0320875 -0.354976 0.637037" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.119596 0.0428376 0.001" pos="-0.166147 -0.803164 0.568379" quat="0.650909 0.023786 -0.134497 -0.746768" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0511786 0.0159789 0.001" pos="-0.226804 -0.315096 0.624382" quat="0.473555 0.374106 -0.14302 0.784433" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.101366 0.0377544 0.001" pos="-0.21923 -0.731584 0.657332" quat="-0.256675 0.369401 0.515204 0.729538" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0501517 0.0214751 0.001" pos="-0.0570749 -0.313798 0.594404" quat="0.816869 -0.503958 -0.262983 0.0979365" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0414888 0.0155415 0.001" pos="-0.227736 -0.279756 0.571048" quat="0.734887 0.17827 0.238623 0.609278" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0759141 0.026366 0.001" pos="0.268844 -0.315375 0.539566" quat="0.673935 0.482824 0.502987 0.244331" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.046954 0.0170317 0.001" pos="-0.108729 -0.275983 0.537711" quat="0.7327 0.0598799 0.531795 0.420428" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0965949 0.038166 0.001" pos="-0.22344 -0.619989 0.68969" quat="0.414032 -0.120468 -0.143117 -0.890833" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.070819 0.0251895 0.001" pos="0.117415 -0.384419 0.65353" quat="0.934788 0.0877759 -0.344153 -0.00502275" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.060806 0.0193206 0.001" pos="0.163254 -0.756912 0.484321" quat="0.773341 0.102171 0.30844 -0.544398" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0766022 0.0330639 0.001" pos="0.109347 -0.324695 0.555557" quat="0.88067 0.203963 0.304157 0.300513" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0811272 0.0344681 0.001" pos="0.0701181 -0.234131 0.581411" quat="0.837981 -0.406378 -0.149906 0.331924" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.118325 0.05 0.001" pos="-0.27612 -0.578105 0.583344" quat="0.387198 -0.174149 -0.317346 0.847963" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110927 0.0452788 0.001" pos="-0.176029 -0.22941 0.543253" quat="0.444999 -0.214699 0.133874 0.859045" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106824 0.0369247 0.001" pos="0.106797 -0.22587 0.545657" quat="0.887847 -0.148411 0.195505 0.389203" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.110016 0.0408849 0.001" pos="0.22072 -0.383293 0.563154" quat="0.747138 0.0196163 -0.00122239 0.664378" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0729613 0.028386 0.001" pos="0.0448452 -0.306814 0.650962" quat="0.898734 -0.0540347 -0.369799 0.229359" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.11799 0.0469291 0.001" pos="-0.274879 -0.646606 0.552423" quat="0.135097 0.103743 0.22337 0.959735" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0855439 0.0340607 0.001" pos="0.0514003 -0.263846 0.659833" quat="0.80642 -0.323192 -0.493917 0.0357722" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.100975 0.0381607 0.001" pos="0.30817 -0.471056 0.548639" quat="0.956545 0.100541 -0.0184823 0.273077" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0449745 0.0196162 0.001" pos="0.200819 -0.347648 0.550282" quat="0.80732 0.0525417 0.209664 0.549104" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0516767 0.0192951 0.001" pos="0.193625 -0.394856 0.658298" quat="0.14708 -0.596188 -0.128558 -0.778717" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0884348 0.0336481 0.001" pos="0.264881 -0.450925 0.50756" quat="0.916137 -0.220442 0.2877 -0.171252" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0463506 0.0187266 0.001" pos="0.217338 -0.74144 0.482974" quat="0.902786 -0.285489 0.300451 0.1149" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0697248 0.0271814 0.001" pos="0.272597 -0.426631 0.598105" quat="0.902906 -0.239337 -0.124825 -0.33451" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0650573 0.0272123 0.001" pos="0.305424 -0.496756 0.560055" quat="0.978478 -0.0368363 0.202178 0.0186667" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0406196 0.0161863 0.001" pos="-0.23401 -0.700351 0.561093" quat="0.14454 0.301982 -0.148852 -0.930461" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.101192 0.0374569 0.001" pos="-0.22672 -0.733972 0.494843" quat="0.319416 0.218363 0.10614 -0.915983" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0662057 0.0230168 0.001" pos="-0.312105 -0.362514 0.573493" quat="0.160066 0.0677241 -0.21107 -0.961895" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124136 0.05 0.001" pos="0.102014 -0.203205 0.620883" quat="0.921759 0.17462 -0.061204 0.340767" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.112188 0.0374788 0.001" pos="-0.0163484 -0.302117 0.641374" quat="0.863878 0.357489 -0.2033 0.290835" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0898892 0.0361868 0.001" pos="0.0876461 -0.247478 0.539353" quat="0.792933 0.389709 0.416786 0.213713" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0546866 0.0236745 0.001" pos="-0.112013 -0.801798 0.562419" quat="0.877354 0.215206 -0.0270611 -0.428023" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0735749 0.032441 0.001" pos="0.250543 -0.332781 0.520719" quat="0.846871 0.0480393 0.338295 0.407502" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0476649 0.0205297 0.001" pos="-0.207046 -0.313704 0.533044" quat="0.56359 -0.423645 0.0848007 0.70406" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.100567 0.035316 0.001" pos="0.0411001 -0.246649 0.624998" quat="0.828643 0.193931 -0.028179 0.524355" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.07067 0.0234641 0.001" pos="-0.119714 -0.523549 0.727832" quat="0.770831 0.301487 -0.45845 0.323649" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0608219 0.024167 0.001" pos="-0.241185 -0.707123 0.486235" quat="0.164217 -0.333322 0.234379 0.898329" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0707903 0.0277589 0.001" pos="0.266003 -0.770794 0.538225" quat="0.86503 -0.48662 -0.0806532 -0.0917496" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0793703 0.0308463 0.001" pos="-0.196332 -0.286556 0.56243" quat="0.239873 -0.0313626 0.237133 0.940875" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0841274 0.0317025 0.001" pos="-0.187562 -0.758887 0.668501" quat="-0.000957078 -0.591174 0.0508071 -0.804942" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.101545 -0.320268 0.3" quat="0.921883 0 0 -0.387469" material="board"/>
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
    <body name="avocado" pos="0.00845486 -0.360268 0.510799" quat="0.998177 0.0447672 0.0404841 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220312 0.0220312 0.0224751" pos="0 0 -0.00396417" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017789 0.017789 0.0212262" pos="0 0 0.00521316" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0244393 0.00026735 0.000234 0.0532256" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00026735 0.000234 0.0532256 0.0010694 0.000935999 0.0820119" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0010694 0.000935999 0.0820119 0.00240615 0.002106 0.110798" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0153159 0.0139797 0.497943" xyaxes="-0.997989 -0.0633883 0 -0.00217179 0.0341927 0.999413" fovy="69.4"/>
  </worldbody>
</mujoco>
