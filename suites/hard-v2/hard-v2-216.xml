<mujoco model="hard-v2-216">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.283706" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.283706 -0.0413248 -0.61845 0.519374" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0413248 -0.61845 0.519374 -0.0858693 -0.56513 0.675071" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0858693 -0.56513 0.675071 -0.0754368 -0.498001 0.783441" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0858693 -0.56513 0.675071 -0.0858111 -0.569882 0.787547" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0413248 -0.61845 0.519374 -0.159055 -0.6846 0.614853" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.159055 -0.6846 0.614853 -0.259684 -0.720987 0.632424" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.159055 -0.6846 0.614853 -0.221554 -0.679459 0.714436" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.159055 -0.6846 0.614853 -0.253591 -0.760349 0.648869" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0413248 -0.61845 0.519374 -0.134014 -0.713078 0.659913" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.134014 -0.713078 0.659913 -0.144745 -0.797755 0.753503" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.134014 -0.713078 0.659913 -0.191487 -0.820621 0.71941" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.283706 0.073637 -0.612968 0.469829" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.073637 -0.612968 0.469829 0.217053 -0.659212 0.551227" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.217053 -0.659212 0.551227 0.29514 -0.694672 0.645683" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.217053 -0.659212 0.551227 0.327197 -0.656619 0.578569" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.217053 -0.659212 0.551227 0.289177 -0.637144 0.645581" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.073637 -0.612968 0.469829 0.0694537 -0.640515 0.609759" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0694537 -0.640515 0.609759 0.0309362 -0.651769 0.692515" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0694537 -0.640515 0.609759 0.101111 -0.669702 0.700162" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0694537 -0.640515 0.609759 0.0749887 -0.609843 0.70893" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.283706 0.0921312 -0.511823 0.438279" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0921312 -0.511823 0.438279 0.16375 -0.551019 0.522253" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.16375 -0.551019 0.522253 0.189742 -0.530933 0.597365" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.16375 -0.551019 0.522253 0.197855 -0.534823 0.588928" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.16375 -0.551019 0.522253 0.215865 -0.513843 0.583981" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0921312 -0.511823 0.438279 0.155921 -0.418694 0.506626" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.155921 -0.418694 0.506626 0.231573 -0.366698 0.52526" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.155921 -0.418694 0.506626 0.224404 -0.383309 0.563851" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0921312 -0.511823 0.438279 0.102564 -0.429161 0.542737" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.102564 -0.429161 0.542737 0.129118 -0.354787 0.571788" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.102564 -0.429161 0.542737 0.133528 -0.348116 0.572972" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.102564 -0.429161 0.542737 0.088368 -0.399074 0.636575" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.283706 -0.00427272 -0.448674 0.569142" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.00427272 -0.448674 0.569142 -0.0406923 -0.339661 0.677753" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.00427272 -0.448674 0.569142 -0.010978 -0.334006 0.656851" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.00427272 -0.448674 0.569142 0.0505793 -0.377404 0.753322" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0505793 -0.377404 0.753322 0.0486628 -0.379163 0.788786" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0505793 -0.377404 0.753322 0.0632485 -0.370014 0.767659" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0505793 -0.377404 0.753322 0.0484037 -0.370765 0.770926" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.283706 -0.0728348 -0.533604 0.537113" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0728348 -0.533604 0.537113 -0.0722803 -0.491704 0.714829" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.0722803 -0.491704 0.714829 -0.0957977 -0.501875 0.852475" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.0722803 -0.491704 0.714829 -0.0456886 -0.398282 0.81765" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0728348 -0.533604 0.537113 -0.136681 -0.440462 0.690306" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.136681 -0.440462 0.690306 -0.200099 -0.433201 0.790595" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.136681 -0.440462 0.690306 -0.199795 -0.386995 0.757148" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.136681 -0.440462 0.690306 -0.15861 -0.370361 0.73668" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.0281666 -0.377154 0.640399 -0.0482128 -0.362145 0.618613" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118945 0.0472688 0.001" pos="0.0544247 -0.486251 0.793368" quat="0.984644 -0.138774 -0.088353 0.0584078" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.12045 0.05 0.001" pos="-0.150112 -0.329987 0.785411" quat="0.37118 -0.0656716 -0.128735 0.917246" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0643124 0.0221148 0.001" pos="-0.251233 -0.648301 0.642187" quat="0.343608 0.0953071 -0.139433 0.923801" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.110152 0.0461223 0.001" pos="0.377071 -0.560245 0.526589" quat="0.865254 -0.044744 0.20163 0.456813" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.10362 0.0361782 0.001" pos="-0.230425 -0.876053 0.659272" quat="0.769523 -0.0661878 -0.00286616 -0.635173" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.073894 0.0249955 0.001" pos="0.101253 -0.680747 0.755673" quat="0.800633 -0.0819544 -0.274519 -0.526222" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0941058 0.0353941 0.001" pos="-0.318784 -0.6437 0.609499" quat="0.345396 0.0487463 0.37127 0.860514" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0521025 0.0217877 0.001" pos="0.197712 -0.326898 0.492025" quat="0.506596 -0.483294 -0.26251 0.663984" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0464731 0.0154497 0.001" pos="-0.0982879 -0.530068 0.830647" quat="0.426829 -0.363256 -0.220089 -0.798388" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0641648 0.028687 0.001" pos="-0.0989586 -0.3441 0.804202" quat="0.413353 -0.0448629 0.0195804 0.909254" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0621032 0.0195792 0.001" pos="-0.155716 -0.746431 0.666184" quat="0.735532 0.0926015 -0.495841 -0.452282" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0430447 0.0181022 0.001" pos="0.0411283 -0.596959 0.696806" quat="0.692528 -0.144045 -0.439794 0.553387" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0789258 0.0286847 0.001" pos="-0.179534 -0.46093 0.86404" quat="0.229064 0.0420945 -0.090843 0.968249" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.076099 0.0324551 0.001" pos="0.308334 -0.784461 0.637754" quat="0.756296 0.0207555 0.0396309 -0.652698" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0539017 0.0210706 0.001" pos="-0.129941 -0.750476 0.792521" quat="0.725907 0.246495 -0.483575 0.42244" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113838 0.0441376 0.001" pos="-0.0247104 -0.813812 0.765879" quat="0.971247 -0.107111 -0.130049 -0.168207" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119815 0.0460411 0.001" pos="0.096478 -0.763254 0.698173" quat="0.802723 -0.158533 -0.111718 -0.563935" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0413253 0.0164131 0.001" pos="-0.0678938 -0.549189 0.828229" quat="0.813058 0.168291 -0.25742 -0.494318" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0978062 0.0300382 0.001" pos="-0.174089 -0.294343 0.658654" quat="0.594038 0.257968 0.684745 0.334208" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0865319 0.0387494 0.001" pos="0.0712998 -0.272176 0.762879" quat="0.779075 0.076127 0.110699 0.612366" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103795 0.0371086 0.001" pos="-0.033165 -0.23446 0.623088" quat="0.707505 -0.176404 0.159259 0.665549" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.118759 0.0384103 0.001" pos="-0.300673 -0.758579 0.765233" quat="0.12529 -0.517058 -0.151204 -0.833121" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0481612 0.015 0.001" pos="-0.0593306 -0.552673 0.796918" quat="0.774799 -0.302631 0.0523466 -0.552595" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0584626 0.0210317 0.001" pos="0.0230502 -0.400022 0.677729" quat="0.833609 -0.113816 -0.526148 -0.123735" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0502864 0.0216898 0.001" pos="-0.0751324 -0.409066 0.660872" quat="0.136907 -0.287173 -0.00841597 -0.948007" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119595 0.0438064 0.001" pos="0.368819 -0.54936 0.632431" quat="0.799503 0.267341 -0.0903691 0.530243" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0902262 0.0349511 0.001" pos="-0.227281 -0.85855 0.729747" quat="0.223608 0.240449 -0.410134 -0.850866" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0996775 0.0315998 0.001" pos="-0.0877034 -0.459943 0.890953" quat="0.493433 -0.329 -0.500941 -0.63035" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0488646 0.0157065 0.001" pos="-0.139499 -0.833839 0.737063" quat="0.866736 0.208476 -0.359852 -0.27534" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117488 0.0466518 0.001" pos="0.296707 -0.353635 0.63989" quat="0.86358 -0.00633383 -0.501336 0.0534089" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123966 0.0373008 0.001" pos="0.10006 -0.474229 0.66019" quat="0.31057 0.269764 -0.182726 0.892964" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100039 0.0313167 0.001" pos="-0.00178075 -0.547173 0.660418" quat="0.499547 0.0216259 -0.147379 0.853384" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0767138 0.0327658 0.001" pos="-0.291707 -0.632227 0.684265" quat="0.257839 -0.154182 -0.0980284 0.948756" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0807903 0.0298156 0.001" pos="0.0438723 -0.31292 0.692068" quat="0.794757 0.52821 -0.0109 0.298726" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11468 0.0448793 0.001" pos="-0.345133 -0.689078 0.627014" quat="0.164668 -0.109087 -0.334721 0.921383" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0577817 0.0178905 0.001" pos="-0.128276 -0.626893 0.799409" quat="0.449043 -0.0815219 -0.0700416 -0.887023" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0719859 0.0323162 0.001" pos="-0.152565 -0.693704 0.755496" quat="0.865911 -0.215047 -0.411033 -0.187093" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.115528 0.0430839 0.001" pos="-0.274147 -0.381646 0.700061" quat="0.0857805 -0.0706414 -0.264848 0.957866" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.120057 0.0464391 0.001" pos="0.215523 -0.728494 0.666246" quat="0.966998 -0.00203184 0.0963262 -0.235862" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117503 0.0387228 0.001" pos="0.135583 -0.558056 0.756866" quat="0.786484 -0.153023 -0.401548 0.443605" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101235 0.0376811 0.001" pos="0.0829152 -0.283293 0.627876" quat="0.606969 -0.328836 -0.29601 0.660177" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.054046 0.0240774 0.001" pos="0.250179 -0.516183 0.572426" quat="0.987153 0.0380238 0.0761553 0.135218" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116991 0.0477711 0.001" pos="-0.324236 -0.7517 0.760026" quat="-0.0228548 0.48152 0.109301 0.869292" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108282 0.0400818 0.001" pos="0.0573763 -0.351458 0.733086" quat="0.913466 -0.155088 -0.375995 0.0124653" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0994108 0.0369719 0.001" pos="-0.13043 -0.409547 0.876999" quat="0.842878 0.296056 -0.370829 0.253758" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0753365 0.0262248 0.001" pos="-0.00466369 -0.537589 0.805696" quat="0.916736 0.329772 -0.0633227 0.216415" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.113138 0.0495786 0.001" pos="0.241257 -0.78368 0.720473" quat="0.535907 -0.0504995 -0.479238 -0.693242" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.122201 0.0475443 0.001" pos="0.400794 -0.69487 0.56612" quat="0.921843 0.32353 0.18799 -0.100964" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.077411 0.0234981 0.001" pos="0.100354 -0.544299 0.63218" quat="0.800505 0.133448 0.135131 0.568439" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0773316 0.0341031 0.001" pos="-0.134061 -0.889267 0.742106" quat="0.900364 -0.0179327 -0.128232 -0.415426" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0468512 0.015 0.001" pos="0.27996 -0.628761 0.543517" quat="0.796924 -0.521456 0.0477992 0.301184" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0641472 0.0249194 0.001" pos="-0.154639 -0.86763 0.717672" quat="0.660227 0.0399172 0.301322 -0.686813" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0478728 0.018025 0.001" pos="0.156712 -0.643512 0.70011" quat="0.970352 -0.131476 -0.0742692 0.188722" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.124757 0.047274 0.001" pos="0.319913 -0.392168 0.625491" quat="0.830133 -0.381448 -0.325397 -0.243913" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.124152 0.0465096 0.001" pos="0.337654 -0.459695 0.547226" quat="0.938058 -0.197736 0.108337 -0.263078" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0587654 0.0219099 0.001" pos="0.264951 -0.692671 0.67779" quat="0.597708 -0.29319 -0.256719 -0.700629" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117605 0.05 0.001" pos="0.0527052 -0.778143 0.723061" quat="0.698831 -0.298482 0.0955882 -0.642967" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0719985 0.0293544 0.001" pos="-0.240712 -0.802415 0.782647" quat="0.116192 0.422331 -0.109503 0.89227" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0967097 0.0334514 0.001" pos="0.389831 -0.717582 0.509001" quat="0.878684 0.0908622 0.318844 -0.343507" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0518005 0.0220276 0.001" pos="0.105549 -0.308092 0.532554" quat="0.508184 -0.250007 0.137562 0.812602" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0573792 0.0207295 0.001" pos="-0.154985 -0.861285 0.679496" quat="0.821109 -0.0245377 0.253561 -0.510768" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0832225 0.0260613 0.001" pos="-0.312732 -0.676403 0.680768" quat="-0.022209 -0.15404 -0.245161 0.956909" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0795448 0.0321746 0.001" pos="-0.138356 -0.456839 0.719495" quat="0.386802 -0.211255 -0.310609 0.842186" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.122102 0.0436706 0.001" pos="-0.00408916 -0.526581 0.734887" quat="0.541905 0.276671 0.108083 0.7862" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0799632 0.0304423 0.001" pos="0.133696 -0.749081 0.666482" quat="0.795556 -0.268204 0.263616 -0.475041" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0555546 0.0177263 0.001" pos="0.272608 -0.582725 0.587062" quat="0.765267 0.273932 0.254137 0.524158" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.122127 0.0492761 0.001" pos="-0.132783 -0.695719 0.815156" quat="0.563181 0.107493 -0.322507 -0.753167" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119571 0.05 0.001" pos="0.182678 -0.536193 0.694237" quat="0.927401 -0.209297 -0.0812843 0.299189" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111214 0.0360059 0.001" pos="0.0371887 -0.27936 0.563508" quat="0.371805 -0.147549 -0.323291 0.857598" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0664418 0.0265714 0.001" pos="0.151477 -0.47863 0.622214" quat="0.433913 0.200156 -0.129055 0.868908" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0425851 0.0161849 0.001" pos="0.129299 -0.533628 0.590246" quat="0.20189 0.233534 -0.434303 0.846217" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120726 0.0403409 0.001" pos="0.154147 -0.499154 0.701095" quat="0.178136 0.504399 -0.166165 0.828395" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0988668 0.0415486 0.001" pos="0.25845 -0.536551 0.680896" quat="0.614647 0.11664 -0.163565 0.762792" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0410113 0.015 0.001" pos="0.24094 -0.34518 0.572183" quat="0.667902 0.425501 -0.306885 0.527899" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0476298 0.0181139 0.001" pos="0.263171 -0.717858 0.693044" quat="0.484866 -0.149271 -0.63034 -0.587618" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0594448 0.0197963 0.001" pos="0.191016 -0.593858 0.633371" quat="0.576507 -0.352035 -0.0775332 -0.73328" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0570163 0.0186064 0.001" pos="0.151773 -0.493186 0.622484" quat="0.319004 0.306534 0.0347508 0.896139" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.111038 0.0458901 0.001" pos="0.399302 -0.692169 0.618558" quat="0.95073 -0.181621 0.151103 -0.200736" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.110383 0.0334824 0.001" pos="0.012274 -0.768942 0.668304" quat="0.609142 -0.029022 0.00691038 -0.7925" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123055 0.0403743 0.001" pos="-0.259055 -0.807093 0.714399" quat="0.534084 -0.174124 0.121977 -0.818264" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.12411 0.05 0.001" pos="0.033604 -0.572229 0.758171" quat="0.432024 0.343122 -0.14043 0.822132" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0594768 0.023319 0.001" pos="-0.1481 -0.606114 0.776372" quat="0.277472 -0.0701908 -0.158482 -0.944969" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.119121 0.05 0.001" pos="0.332704 -0.558852 0.548226" quat="0.924863 0.338638 0.0381647 -0.16881" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0696054 0.0210996 0.001" pos="-0.0839773 -0.302748 0.619606" quat="0.448833 -0.0659208 0.393028 0.799833" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111232 0.0429836 0.001" pos="-0.281814 -0.467024 0.796068" quat="0.0364806 -0.36971 0.713777 -0.593723" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0890944 0.0272319 0.001" pos="-0.348169 -0.718454 0.660505" quat="0.211061 0.0341025 -0.107948 0.970895" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0796023 0.0283779 0.001" pos="-0.212383 -0.317757 0.700089" quat="0.482989 -0.364101 -0.117632 0.787601" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0598634 0.0263249 0.001" pos="0.285173 -0.567252 0.631239" quat="0.694588 0.288331 0.221668 0.620705" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0890037 0.0392032 0.001" pos="-0.266753 -0.799891 0.575484" quat="0.475583 0.391607 -0.099574 -0.781377" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.121228 0.0488892 0.001" pos="-0.0778355 -0.569755 0.691774" quat="0.316835 -0.0197153 -0.0503338 0.946939" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0436193 0.0195916 0.001" pos="-0.248794 -0.824368 0.707659" quat="0.0674119 0.0815373 0.370863 -0.922642" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0926285 0.0391469 0.001" pos="-0.284703 -0.494331 0.769304" quat="0.26887 0.15269 -0.223811 -0.924285" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110608 0.0394696 0.001" pos="-0.0111064 -0.29266 0.759123" quat="0.781906 -0.162118 0.178787 0.574783" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.106637 0.039633 0.001" pos="-0.21865 -0.564396 0.753777" quat="0.665751 0.262132 0.031882 0.697887" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.078384 0.0323601 0.001" pos="-0.286869 -0.660607 0.672628" quat="0.247869 0.291107 0.0671673 0.921578" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0406196 0.015 0.001" pos="-0.0836602 -0.314698 0.655354" quat="0.123462 -0.298979 -0.513525 0.794771" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0741777 0.0291173 0.001" pos="-0.0357735 -0.389837 0.793356" quat="0.143518 -0.0862537 -0.314794 -0.934274" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100743 0.0452725 0.001" pos="-0.0558336 -0.651967 0.612943" quat="0.0338941 0.099129 -0.00515801 -0.994484" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0424864 0.015 0.001" pos="0.0698737 -0.636829 0.731432" quat="0.863126 0.297356 -0.316449 0.257785" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.12181 0.0404173 0.001" pos="0.00322162 -0.473065 0.825185" quat="0.906928 -0.0535604 -0.174107 0.379867" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118736 0.05 0.001" pos="0.0137597 -0.29371 0.612057" quat="0.439851 -0.145371 -0.175764 0.868623" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0541451 0.0186251 0.001" pos="0.235941 -0.463411 0.545336" quat="0.755928 0.361318 0.437039 0.327137" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0939197 0.0390476 0.001" pos="-0.159478 -0.842756 0.814518" quat="0.734295 -0.288724 -0.476457 -0.387864" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0554216 0.021612 0.001" pos="0.286803 -0.407123 0.541526" quat="0.815135 0.527823 0.0423738 -0.234868" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0778211 0.0254997 0.001" pos="0.306716 -0.399285 0.568934" quat="0.944666 -0.111259 -0.224042 -0.212208" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.105004 0.0424677 0.001" pos="-0.153308 -0.305878 0.656877" quat="0.157316 -0.0643604 0.116732 0.978511" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106539 0.0405823 0.001" pos="-0.175176 -0.580189 0.804143" quat="0.355161 0.0889116 -0.309179 -0.877704" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0604829 0.0243726 0.001" pos="-0.0236597 -0.435577 0.875558" quat="0.810168 -0.026875 -0.517711 -0.273644" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0816005 0.0317993 0.001" pos="-0.0555561 -0.658507 0.782231" quat="0.808929 -0.0479473 -0.0896005 -0.579057" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0503403 0.0178327 0.001" pos="-0.251678 -0.778241 0.634201" quat="0.622777 -0.163911 0.135261 -0.752985" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0696828 0.0251098 0.001" pos="-0.0671818 -0.327402 0.780435" quat="0.53021 -0.317006 -0.112982 0.778216" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.119322 0.0397639 0.001" pos="-0.280717 -0.574979 0.665474" quat="0.445951 0.00033159 0.120302 0.886936" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.11334 0.0489752 0.001" pos="0.185403 -0.660984 0.737723" quat="0.906565 -0.334074 -0.101692 -0.23705" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0764897 0.0264833 0.001" pos="-0.271398 -0.43664 0.754745" quat="0.207586 -0.116108 0.311893 -0.919864" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0891751 0.0358001 0.001" pos="-0.0484087 -0.420804 0.723827" quat="0.798723 -0.0703184 0.135598 0.581988" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0963092 0.035135 0.001" pos="0.198027 -0.633389 0.669941" quat="0.987966 0.100673 0.00233976 0.117397" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0568166 0.017203 0.001" pos="0.0395829 -0.590427 0.728848" quat="0.732109 0.155612 -0.211947 0.628394" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0789018 0.0258566 0.001" pos="-0.28841 -0.397008 0.72774" quat="0.0625587 0.155696 0.0531039 -0.984391" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0912653 0.0349633 0.001" pos="-0.27201 -0.725138 0.725928" quat="-0.0552482 0.485332 0.150718 0.859467" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0953904 0.0368342 0.001" pos="0.24413 -0.43917 0.565711" quat="0.84508 -0.101098 0.0275215 0.524273" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0800152 0.031917 0.001" pos="-0.134979 -0.328039 0.679443" quat="0.0616261 0.00605799 -0.0462517 0.997009" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0846343 0.0343252 0.001" pos="-0.167418 -0.458232 0.805601" quat="0.566187 -0.365423 -0.432699 -0.598891" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.119489 0.05 0.001" pos="0.163066 -0.529883 0.64663" quat="0.89008 0.218435 0.103349 0.386474" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.105245 0.0470887 0.001" pos="0.314357 -0.809837 0.625534" quat="0.736565 0.232467 -0.110994 -0.625389" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0934322 0.0379405 0.001" pos="0.0491755 -0.307226 0.627853" quat="0.917935 -0.0181764 0.0106588 0.396171" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.043825 0.0172349 0.001" pos="0.261307 -0.388451 0.561011" quat="0.90882 -0.180561 -0.325661 -0.188118" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.103628 0.0355613 0.001" pos="-0.241833 -0.331314 0.76004" quat="0.507985 -0.0141482 0.024554 0.8609" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0746262 0.0307904 0.001" pos="-0.257261 -0.383222 0.693539" quat="0.069523 -0.273297 -0.1454 0.948332" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0990482 0.0358273 0.001" pos="-0.235239 -0.538755 0.815704" quat="0.556887 -0.189254 0.0759565 -0.805165" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0913292 0.0341343 0.001" pos="-0.134913 -0.35162 0.792911" quat="0.797583 0.121349 -0.240164 0.539868" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0446953 0.0198995 0.001" pos="0.315298 -0.637867 0.521942" quat="0.87393 -0.123321 0.400391 0.246426" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0956207 0.0373403 0.001" pos="0.087982 -0.285453 0.666148" quat="0.964364 -0.131513 -0.0732477 0.217579" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.07397 0.0286202 0.001" pos="0.0758432 -0.287037 0.549711" quat="0.446217 -0.0386146 0.202695 0.870812" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.1008 0.0430341 0.001" pos="-0.0720044 -0.682427 0.808055" quat="0.748077 -0.00108294 -0.131773 -0.650397" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.114219 0.04296 0.001" pos="0.382158 -0.549885 0.626366" quat="0.821008 -0.196499 -0.326939 0.424788" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.11894 0.0474912 0.001" pos="0.0544862 -0.718971 0.783834" quat="0.650158 0.0275366 -0.4558 -0.607275" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0767112 0.0254975 0.001" pos="0.37436 -0.639298 0.611665" quat="0.980927 0.0467724 0.187502 -0.0209107" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0531437 0.0220045 0.001" pos="0.335286 -0.698598 0.618287" quat="0.59033 -0.608503 -0.0142723 -0.530124" material="leaf"/>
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
    <body name="avocado" pos="-0.020369 -0.385675 0.534306" quat="0.995034 -0.0559537 -0.0823149 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175365 0.0175365 0.018462" pos="0 0 -0.00757512" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0109843 0.0109843 0.0160754" pos="0 0 0.0099618" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0240372 -0.00149325 0.00152655 0.045964" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00149325 0.00152655 0.045964 -0.00597301 0.00610618 0.0678908" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00597301 0.00610618 0.0678908 -0.0134393 0.0137389 0.0898176" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0388305 -0.0847068 0.576236" xyaxes="-0.997512 -0.070491 0 0.0126059 -0.178385 0.98388" fovy="69.4"/>
  </worldbody>
</mujoco>
