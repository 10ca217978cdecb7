<mujoco model="hard-v2-017">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.312588" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.312588 0.00936571 -0.431699 0.468569" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00936571 -0.431699 0.468569 0.0673114 -0.376825 0.556696" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0673114 -0.376825 0.556696 0.0951406 -0.305064 0.601162" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0673114 -0.376825 0.556696 0.115752 -0.358665 0.618178" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.00936571 -0.431699 0.468569 -0.0229024 -0.336802 0.54295" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0229024 -0.336802 0.54295 -0.015897 -0.27668 0.588049" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0229024 -0.336802 0.54295 -0.0414914 -0.308149 0.61357" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0229024 -0.336802 0.54295 -0.0196888 -0.255602 0.566059" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00936571 -0.431699 0.468569 -0.033199 -0.32229 0.520296" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.033199 -0.32229 0.520296 -0.0847582 -0.275265 0.571869" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.033199 -0.32229 0.520296 -0.0372769 -0.256765 0.574215" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.033199 -0.32229 0.520296 -0.0385599 -0.255489 0.534035" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.312588 -0.0929124 -0.499588 0.506005" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0929124 -0.499588 0.506005 -0.211533 -0.46442 0.583695" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.211533 -0.46442 0.583695 -0.318516 -0.452869 0.622659" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.211533 -0.46442 0.583695 -0.269068 -0.39733 0.61261" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.211533 -0.46442 0.583695 -0.268365 -0.473437 0.652344" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0929124 -0.499588 0.506005 -0.112004 -0.43849 0.634008" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.112004 -0.43849 0.634008 -0.176965 -0.396965 0.696525" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.112004 -0.43849 0.634008 -0.145435 -0.445085 0.734521" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0929124 -0.499588 0.506005 -0.211034 -0.53416 0.586073" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.211034 -0.53416 0.586073 -0.29287 -0.5142 0.6124" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.211034 -0.53416 0.586073 -0.312077 -0.49929 0.624764" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.211034 -0.53416 0.586073 -0.316548 -0.563786 0.594545" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.312588 -0.0271835 -0.644284 0.557238" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0271835 -0.644284 0.557238 -0.0162767 -0.700506 0.721082" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0162767 -0.700506 0.721082 0.0274794 -0.695513 0.821955" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0162767 -0.700506 0.721082 0.0162042 -0.704912 0.821034" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0271835 -0.644284 0.557238 -0.114652 -0.782418 0.659614" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.114652 -0.782418 0.659614 -0.184635 -0.862206 0.702012" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.114652 -0.782418 0.659614 -0.180071 -0.871813 0.676797" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.312588 0.0539534 -0.626525 0.496462" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0539534 -0.626525 0.496462 0.0971396 -0.767182 0.570272" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.0971396 -0.767182 0.570272 0.0843626 -0.84063 0.677967" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.0971396 -0.767182 0.570272 0.114115 -0.840678 0.659275" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0539534 -0.626525 0.496462 0.0634231 -0.703142 0.655314" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.0634231 -0.703142 0.655314 0.107278 -0.712612 0.779377" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.0634231 -0.703142 0.655314 0.112014 -0.745442 0.741135" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.312588 0.0824881 -0.484108 0.599348" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0824881 -0.484108 0.599348 0.04598 -0.449369 0.791849" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.04598 -0.449369 0.791849 0.071033 -0.421129 0.890703" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.04598 -0.449369 0.791849 -0.00537617 -0.408033 0.88332" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0824881 -0.484108 0.599348 0.100687 -0.36788 0.778432" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.100687 -0.36788 0.778432 0.0873666 -0.341133 0.809039" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.100687 -0.36788 0.778432 0.125829 -0.346067 0.809278" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.100687 -0.36788 0.778432 0.120681 -0.34259 0.805545" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0942453 -0.409019 0.715045 0.0556467 -0.32551 0.664769" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0756309 0.0239067 0.001" pos="0.116155 -0.501013 0.83953" quat="0.838666 -0.392074 0.00452445 -0.378017" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0592707 0.0221095 0.001" pos="-0.203118 -0.450801 0.680521" quat="0.0659493 0.0344437 0.159616 -0.984371" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0622381 0.0255143 0.001" pos="0.124965 -0.68004 0.769443" quat="0.800416 0.119178 -0.311532 0.498075" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0664505 0.0256688 0.001" pos="-0.338447 -0.402766 0.683705" quat="0.471341 0.394318 -0.146566 0.775158" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.1157 0.0398879 0.001" pos="0.0248733 -0.768663 0.765406" quat="0.413366 0.313575 -0.256178 0.815581" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0466283 0.0207134 0.001" pos="-0.318876 -0.416789 0.59218" quat="0.0786806 0.126747 0.0450879 -0.987781" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105823 0.0402756 0.001" pos="-0.0945473 -0.240223 0.483931" quat="0.446123 0.00995799 0.632323 0.63328" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0432445 0.0159278 0.001" pos="0.0764133 -0.270366 0.562566" quat="0.616068 0.0527819 0.4794 0.622777" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0574743 0.0214785 0.001" pos="-0.146948 -0.373343 0.755766" quat="0.803756 -0.19908 -0.554568 0.0824437" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.101248 0.0350305 0.001" pos="0.147027 -0.35266 0.906314" quat="0.775413 0.387414 -0.464372 0.181668" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0967096 0.0343437 0.001" pos="-0.254446 -0.801016 0.734951" quat="0.185295 0.196233 -0.166226 0.948434" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0872104 0.0279335 0.001" pos="-0.232296 -0.498301 0.727259" quat="0.272786 -0.0107494 0.161448 -0.948371" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0904296 0.0361647 0.001" pos="-0.269917 -0.844547 0.695896" quat="0.00782964 0.116875 0.34023 0.933018" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0648304 0.0282382 0.001" pos="0.0853487 -0.665017 0.820475" quat="0.951747 0.165072 0.0477767 0.254255" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0892268 0.0391973 0.001" pos="-0.385098 -0.51482 0.571747" quat="0.424955 0.000469632 0.573959 -0.699989" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121687 0.0409837 0.001" pos="-0.123646 -0.20394 0.561679" quat="0.328024 0.0545199 0.347257 0.876836" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.103885 0.0459212 0.001" pos="0.0139322 -0.886204 0.590009" quat="0.365714 0.202536 -0.153188 -0.895414" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0440208 0.015 0.001" pos="-0.313973 -0.554346 0.617696" quat="0.325674 -0.211689 0.347111 -0.853603" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0837564 0.0297266 0.001" pos="-0.34507 -0.369115 0.666828" quat="0.544423 0.255289 -0.039206 0.798057" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0710328 0.0282695 0.001" pos="-0.209502 -0.410364 0.683862" quat="0.187595 -0.00267584 0.0735579 0.979485" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0675347 0.0249111 0.001" pos="0.0303911 -0.301757 0.649693" quat="0.924307 -0.266569 -0.272402 -0.0198774" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0660881 0.0265688 0.001" pos="-0.304958 -0.480812 0.545464" quat="0.374999 -0.335665 0.200572 0.840521" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0603835 0.0270844 0.001" pos="-0.107915 -0.243289 0.596827" quat="0.0307399 0.174725 0.349743 0.919894" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.088416 0.0390353 0.001" pos="0.025543 -0.804774 0.821462" quat="0.756901 0.0183225 -0.132397 -0.639716" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.092552 0.0305912 0.001" pos="-0.156818 -0.339734 0.54198" quat="0.160483 0.0879753 -0.43668 -0.880804" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0966157 0.032682 0.001" pos="-0.00831086 -0.810092 0.732163" quat="0.109349 0.269995 0.122414 0.948768" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0948353 0.0398181 0.001" pos="0.0832936 -0.851379 0.745158" quat="0.601571 0.0858346 -0.141934 -0.781409" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0814716 0.0329763 0.001" pos="0.0264422 -0.864002 0.675996" quat="0.234966 -0.0575174 -0.446106 -0.861668" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0489192 0.0178812 0.001" pos="-0.314027 -0.442356 0.606264" quat="0.608381 -0.158399 -0.0208801 0.777397" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.086277 0.0344047 0.001" pos="0.181178 -0.7284 0.698892" quat="0.964908 0.234373 0.0287393 -0.114869" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.124415 0.05 0.001" pos="-0.0912647 -0.563445 0.784229" quat="0.813766 -0.178122 -0.101259 -0.543879" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0523154 0.0227968 0.001" pos="-0.208983 -0.87298 0.644459" quat="0.296764 0.364887 0.17771 -0.864412" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0523385 0.0220408 0.001" pos="-0.178959 -0.35805 0.642821" quat="0.402916 -0.383761 -0.198232 0.806902" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124668 0.0385275 0.001" pos="-0.413549 -0.519057 0.68453" quat="0.134651 0.366896 0.100649 0.914946" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0446568 0.0167336 0.001" pos="0.136419 -0.669429 0.739854" quat="0.922377 -0.140708 -0.0818004 0.350329" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0745965 0.0325039 0.001" pos="-0.276999 -0.560652 0.670962" quat="0.643006 -0.195859 0.063123 -0.737698" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.118525 0.05 0.001" pos="-0.371162 -0.554671 0.517608" quat="0.264138 0.303631 0.291765 -0.867705" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0547229 0.0173348 0.001" pos="0.105821 -0.794631 0.689461" quat="0.668271 0.386875 -0.171464 -0.611835" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.12071 0.0485515 0.001" pos="-0.341794 -0.571732 0.605404" quat="0.466132 -0.0873553 0.151004 -0.867345" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101038 0.0315691 0.001" pos="-0.0123185 -0.787115 0.881032" quat="0.572996 -0.013728 -0.427505 -0.69909" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103942 0.0330223 0.001" pos="-0.279263 -0.873674 0.742408" quat="0.0411898 -0.285179 -0.109963 -0.951254" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0465889 0.0208217 0.001" pos="0.0808157 -0.795898 0.750878" quat="0.256294 -0.448586 0.607767 -0.603078" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0942972 0.0316716 0.001" pos="-0.145625 -0.384767 0.800519" quat="0.776336 -0.201673 -0.591557 -0.0817914" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0785267 0.0243351 0.001" pos="0.0619481 -0.608851 0.828939" quat="0.821375 -0.0980538 -0.111208 0.550782" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0859519 0.0287818 0.001" pos="0.00912903 -0.206304 0.464056" quat="0.855786 0.0213447 0.402984 0.323695" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0619972 0.0203081 0.001" pos="0.00232857 -0.455468 0.943479" quat="0.731708 0.120981 -0.587443 -0.323848" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0899777 0.0372471 0.001" pos="-0.351104 -0.562898 0.562024" quat="0.262038 0.229062 0.0396207 -0.936641" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101175 0.0436593 0.001" pos="-0.338903 -0.66387 0.547641" quat="0.547964 -0.265536 0.609546 -0.507622" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0906006 0.0281342 0.001" pos="0.180298 -0.900085 0.609182" quat="0.88118 0.224533 0.0848874 -0.40731" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.109164 0.0471165 0.001" pos="-0.102229 -0.206872 0.544094" quat="0.388682 0.0911575 0.516467 0.757547" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.12147 0.05 0.001" pos="-0.260462 -0.418279 0.597226" quat="-0.0523653 -0.233458 -0.250596 0.93806" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.061049 0.018397 0.001" pos="-0.290566 -0.480005 0.548885" quat="0.476777 -0.197884 0.39203 0.761471" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0953711 0.0391328 0.001" pos="-0.340197 -0.524914 0.527095" quat="-0.157744 0.359575 -0.46203 -0.795205" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0684303 0.0264299 0.001" pos="0.108397 -0.706693 0.807168" quat="0.978285 0.17956 0.0656594 -0.0800357" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0893136 0.0348403 0.001" pos="0.134352 -0.237372 0.532158" quat="0.829221 0.018478 0.40739 0.382211" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121662 0.0426001 0.001" pos="-0.192904 -0.321996 0.727517" quat="0.519182 0.131288 0.0337556 0.843844" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0433732 0.015 0.001" pos="-0.148466 -0.86968 0.647175" quat="0.699041 0.132042 0.287584 -0.641251" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0647254 0.0261829 0.001" pos="-0.341304 -0.416884 0.595566" quat="0.119288 0.0435187 0.442227 -0.887869" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115136 0.0382253 0.001" pos="0.217779 -0.779676 0.766761" quat="0.957489 0.096007 0.0191498 -0.271351" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0422376 0.0172356 0.001" pos="-0.317007 -0.398852 0.582878" quat="0.0708755 -0.253151 0.257102 0.929941" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.118299 0.05 0.001" pos="0.173319 -0.383399 0.809393" quat="0.898882 -0.375349 -0.0398632 0.222566" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0661677 0.025946 0.001" pos="-0.248418 -0.434996 0.690494" quat="0.243817 0.0199272 0.0733539 -0.966838" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0641709 0.0251321 0.001" pos="-0.320442 -0.567341 0.651858" quat="0.370409 -0.301172 -0.0443034 -0.877571" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0847734 0.0339513 0.001" pos="0.0763106 -0.268606 0.57468" quat="0.848133 -0.505956 -0.0957672 0.124526" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0501462 0.0191125 0.001" pos="-0.345567 -0.445499 0.567708" quat="0.0162969 -0.430721 -0.124232 0.893745" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0927709 0.0342405 0.001" pos="-0.00469621 -0.899325 0.66254" quat="0.291532 0.0427007 0.106416 -0.949664" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117011 0.0426459 0.001" pos="0.107936 -0.770182 0.787092" quat="0.757007 0.127377 -0.47328 0.432113" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0650558 0.0212607 0.001" pos="0.0606601 -0.899715 0.651144" quat="0.406439 0.0307317 0.0560278 -0.911441" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0804249 0.0258264 0.001" pos="-9.91301e-05 -0.212416 0.487687" quat="0.688012 -0.363166 0.270238 0.567205" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0919528 0.0289407 0.001" pos="0.10329 -0.765869 0.807301" quat="0.937076 0.0262724 0.00334059 -0.348121" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.111579 0.0379059 0.001" pos="0.118436 -0.227067 0.774564" quat="0.666419 -0.214643 -0.059114 0.711561" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0594974 0.0252206 0.001" pos="-0.235563 -0.846012 0.753915" quat="0.17295 0.358161 -0.134774 0.907549" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.111869 0.0438517 0.001" pos="-0.362977 -0.616994 0.687726" quat="0.385312 -0.326729 -0.271256 -0.81927" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0536965 0.0237856 0.001" pos="0.0944596 -0.685722 0.81025" quat="0.993132 -0.0345847 0.0831824 0.0746539" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0847856 0.033033 0.001" pos="-0.356315 -0.400722 0.565246" quat="-0.0176985 0.242434 -0.122382 -0.962255" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0403338 0.0157291 0.001" pos="-0.144426 -0.86663 0.728285" quat="0.793118 -0.0740354 -0.434916 -0.419917" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0518524 0.0180044 0.001" pos="-0.0345704 -0.691955 0.838404" quat="0.0678798 0.347321 -0.0762157 0.932176" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0969622 0.0428049 0.001" pos="-0.110679 -0.381845 0.661711" quat="0.434246 -0.0495288 -0.403401 -0.803894" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.117644 0.0482625 0.001" pos="-0.329274 -0.440166 0.700742" quat="0.0501281 -0.419749 0.014356 -0.906141" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0780808 0.0264398 0.001" pos="-0.251581 -0.439419 0.604704" quat="0.593437 -0.190873 -0.33778 0.705199" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0794043 0.0291424 0.001" pos="-0.126434 -0.238024 0.595769" quat="0.118874 0.114458 -0.0756308 0.983386" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0640657 0.027574 0.001" pos="0.0872432 -0.358182 0.869417" quat="0.387486 -0.422601 -0.536124 -0.619544" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0853746 0.033217 0.001" pos="0.106164 -0.74899 0.814756" quat="0.968618 0.0995 0.00890222 -0.227597" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0538078 0.0193034 0.001" pos="-0.33406 -0.629027 0.581449" quat="0.591721 -0.150364 0.342313 -0.714198" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0455739 0.015 0.001" pos="-0.331928 -0.619962 0.577905" quat="0.610505 -0.018131 0.247315 -0.75219" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105254 0.0427781 0.001" pos="0.172078 -0.616723 0.76686" quat="0.885119 -0.154602 -0.135303 0.417559" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0993807 0.0305719 0.001" pos="-0.13936 -0.962709 0.723503" quat="0.810297 -0.0222235 -0.24414 -0.532278" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104855 0.0443952 0.001" pos="0.0589656 -0.580818 0.836747" quat="0.751177 0.259007 0.122872 0.594602" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119473 0.0491356 0.001" pos="0.149959 -0.925005 0.601025" quat="0.841114 0.124696 0.0532733 -0.523585" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.11705 0.0421173 0.001" pos="-0.378108 -0.526251 0.512268" quat="-0.102768 0.408276 -0.324922 -0.846862" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0535077 0.0197596 0.001" pos="0.0505251 -0.767132 0.749117" quat="0.381002 -0.160821 -0.354223 -0.838749" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0570771 0.0203011 0.001" pos="-0.105062 -0.232836 0.57948" quat="0.169362 0.0330616 -0.0234219 0.984721" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.123021 0.0402615 0.001" pos="-0.178405 -0.443913 0.826307" quat="0.592227 -0.379543 -0.432285 -0.56422" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0773178 0.0295247 0.001" pos="0.00863767 -0.608674 0.821401" quat="0.678691 -0.0255762 -0.236852 0.694713" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0948144 0.0337924 0.001" pos="0.148355 -0.37397 0.827791" quat="0.906073 0.29861 0.148945 0.260152" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0978902 0.0357203 0.001" pos="0.0695308 -0.344277 0.934263" quat="0.900142 0.0866249 -0.244723 0.349787" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0779808 0.0248682 0.001" pos="-0.231835 -0.362371 0.539825" quat="0.705699 -0.144859 0.296907 0.626778" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0557746 0.0231468 0.001" pos="-0.0730554 -0.226556 0.537353" quat="0.307949 -0.176044 0.0587373 0.933127" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.062382 0.0254495 0.001" pos="-0.33808 -0.382525 0.61349" quat="0.554248 -0.0585455 -0.0221527 0.829994" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104366 0.0340271 0.001" pos="0.125067 -0.925301 0.609913" quat="0.802162 0.0968911 0.0997589 -0.580685" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0726246 -0.330409 0.3" quat="0.971567 0 0 -0.236765" material="board"/>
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
    <body name="avocado" pos="0.0373754 -0.370409 0.549309" quat="0.992547 -0.105527 0.0609401 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177025 0.0177025 0.0236632" pos="0 0 -0.00320626" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149897 0.0149897 0.022653" pos="0 0 0.00421645" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248695 0.000398973 0.00216414 0.0577952" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000398973 0.00216414 0.0577952 0.00159589 0.00865657 0.090721" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00159589 0.00865657 0.090721 0.00359076 0.0194773 0.123647" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0267058 -0.0535443 0.539377" xyaxes="-0.999846 -0.0175364 0 -0.00118327 0.067465 0.997721" fovy="69.4"/>
  </worldbody>
</mujoco>
