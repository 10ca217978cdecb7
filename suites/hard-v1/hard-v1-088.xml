<mujoco model="hard-v1-088">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306527" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306527 -0.0558277 -0.511231 0.4719" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0558277 -0.511231 0.4719 -0.137743 -0.480969 0.539356" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.137743 -0.480969 0.539356 -0.162325 -0.46587 0.603303" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.137743 -0.480969 0.539356 -0.190929 -0.475219 0.608095" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.137743 -0.480969 0.539356 -0.15438 -0.441987 0.60093" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0558277 -0.511231 0.4719 -0.139964 -0.457592 0.53209" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.139964 -0.457592 0.53209 -0.191614 -0.427527 0.602498" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.139964 -0.457592 0.53209 -0.206246 -0.407578 0.531095" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.306527 -0.0488601 -0.6107 0.472106" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0488601 -0.6107 0.472106 -0.133212 -0.587962 0.591502" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.133212 -0.587962 0.591502 -0.158703 -0.527586 0.679216" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.133212 -0.587962 0.591502 -0.168254 -0.602791 0.682436" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.133212 -0.587962 0.591502 -0.218442 -0.585856 0.632107" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0488601 -0.6107 0.472106 -0.0625785 -0.743428 0.554763" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0625785 -0.743428 0.554763 -0.116496 -0.827315 0.585571" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0625785 -0.743428 0.554763 -0.115888 -0.80017 0.626733" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0625785 -0.743428 0.554763 -0.0349632 -0.830945 0.611275" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.306527 0.0790393 -0.652948 0.516377" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0790393 -0.652948 0.516377 0.224937 -0.655297 0.673388" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.224937 -0.655297 0.673388 0.336123 -0.705086 0.787079" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.224937 -0.655297 0.673388 0.270208 -0.637144 0.801153" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0790393 -0.652948 0.516377 0.182899 -0.765046 0.608353" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.182899 -0.765046 0.608353 0.313208 -0.807849 0.645047" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.182899 -0.765046 0.608353 0.265349 -0.772883 0.693942" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.182899 -0.765046 0.608353 0.263297 -0.852076 0.642874" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0790393 -0.652948 0.516377 0.0801061 -0.770108 0.642821" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0801061 -0.770108 0.642821 0.0345168 -0.878633 0.711254" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0801061 -0.770108 0.642821 0.0624754 -0.815705 0.740572" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0801061 -0.770108 0.642821 0.0366228 -0.848281 0.730426" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.306527 0.0909563 -0.528029 0.45385" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0909563 -0.528029 0.45385 0.196301 -0.528654 0.522229" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.196301 -0.528654 0.522229 0.250383 -0.562035 0.588363" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.196301 -0.528654 0.522229 0.244839 -0.52162 0.601327" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.196301 -0.528654 0.522229 0.269211 -0.548893 0.583652" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0909563 -0.528029 0.45385 0.106621 -0.511429 0.564616" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.106621 -0.511429 0.564616 0.148612 -0.517742 0.628492" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.106621 -0.511429 0.564616 0.0921912 -0.461918 0.625871" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.106621 -0.511429 0.564616 0.154719 -0.487661 0.61949" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0909563 -0.528029 0.45385 0.148801 -0.568958 0.542346" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.148801 -0.568958 0.542346 0.192424 -0.555179 0.602981" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.148801 -0.568958 0.542346 0.212143 -0.551287 0.601008" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.306527 0.0183774 -0.472903 0.482756" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0183774 -0.472903 0.482756 0.0848292 -0.397326 0.578646" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.0848292 -0.397326 0.578646 0.126766 -0.38559 0.654299" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.0848292 -0.397326 0.578646 0.112325 -0.322721 0.609968" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0183774 -0.472903 0.482756 0.0310953 -0.374022 0.573138" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0310953 -0.374022 0.573138 0.0152593 -0.316117 0.593252" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0310953 -0.374022 0.573138 0.0384986 -0.316606 0.594647" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0310953 -0.374022 0.573138 0.0599905 -0.318945 0.607237" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.01 -0.5 0.306527 -0.0171923 -0.334476 0.696069" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112383 0.0370948 0.001" pos="-0.222169 -0.844466 0.516539" quat="0.215528 0.196879 0.529795 -0.796306" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0733592 0.0295488 0.001" pos="0.231424 -0.631662 0.597959" quat="0.868343 -0.0124139 -0.128002 -0.479001" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113816 0.0393659 0.001" pos="0.3226 -0.441106 0.546663" quat="0.864547 -0.347026 -0.0246277 0.362663" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.101266 0.0324895 0.001" pos="-0.198231 -0.832585 0.511079" quat="0.103382 0.310461 0.0338714 -0.94434" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0859779 0.0261229 0.001" pos="0.36438 -0.840802 0.564474" quat="0.773099 -0.394591 0.494865 0.0415204" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0402303 0.015 0.001" pos="0.090695 -0.851468 0.705762" quat="0.728025 0.418044 -0.234592 -0.490088" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.104954 0.0447699 0.001" pos="0.278239 -0.666739 0.596989" quat="0.721022 -0.164117 0.0647 -0.670079" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0923459 0.0333101 0.001" pos="0.257095 -0.633055 0.583505" quat="0.908112 0.19786 -0.0746485 -0.361403" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0501029 0.019773 0.001" pos="0.326123 -0.613859 0.782424" quat="0.839783 -0.502799 -0.0445661 0.19993" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0785445 0.0335571 0.001" pos="-0.191534 -0.319713 0.525392" quat="0.714727 -0.176634 -0.121121 0.665804" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0858439 0.0265462 0.001" pos="0.166261 -0.55376 0.681321" quat="0.210194 0.562833 -0.260219 0.755859" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0931809 0.0358115 0.001" pos="-0.11547 -0.384603 0.653062" quat="0.820862 0.316621 -0.260699 0.397458" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0781003 0.0307916 0.001" pos="0.260676 -0.903088 0.571263" quat="0.697812 0.258745 0.285405 -0.603865" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0871045 0.0339395 0.001" pos="-0.0380011 -0.814337 0.747071" quat="-0.0209047 -0.0539134 0.444376 -0.893972" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110266 0.0467215 0.001" pos="0.176066 -0.666112 0.878546" quat="0.107206 -0.335765 0.0459248 -0.934698" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113056 0.0418215 0.001" pos="0.215164 -0.426106 0.627824" quat="0.693064 0.17736 0.0275962 0.698171" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.041468 0.015 0.001" pos="0.234105 -0.856158 0.67854" quat="0.609256 -0.309757 -0.352312 -0.639323" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0987787 0.0397319 0.001" pos="0.200145 -0.569487 0.689855" quat="-0.190246 -0.494831 0.363055 -0.76625" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.107136 0.0456558 0.001" pos="0.177204 -0.404334 0.632036" quat="0.783508 -0.25211 -0.292429 0.486869" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.113533 0.0448142 0.001" pos="0.248639 -0.876929 0.767536" quat="0.623013 -0.216451 -0.208627 -0.722134" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0423474 0.015 0.001" pos="0.30989 -0.536894 0.54841" quat="0.908066 -0.319407 0.212551 0.167983" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.09608 0.0426042 0.001" pos="0.141072 -0.358678 0.65411" quat="0.947031 -0.127588 -0.265619 -0.127671" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0725513 0.0263 0.001" pos="-0.0205306 -0.825616 0.658" quat="0.144832 0.111211 0.159947 -0.970089" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0996167 0.0387467 0.001" pos="0.375271 -0.833806 0.552249" quat="0.694867 0.536565 0.286136 -0.383906" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119849 0.0407362 0.001" pos="-0.0329289 -0.941861 0.663355" quat="0.434009 0.228328 0.110734 -0.864431" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0715879 0.0280833 0.001" pos="0.178891 -0.442972 0.6075" quat="0.778214 -0.411009 -0.251748 0.402588" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0665833 0.0262203 0.001" pos="0.0293252 -0.286381 0.541764" quat="0.652337 0.00513658 0.414781 0.634339" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0968734 0.03961 0.001" pos="-0.249254 -0.487189 0.623786" quat="0.146536 -0.189967 0.090753 -0.966542" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11827 0.0383075 0.001" pos="0.391034 -0.817465 0.741073" quat="0.822717 0.17073 0.099182 -0.533058" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0679301 0.0239427 0.001" pos="-0.0969087 -0.787422 0.641315" quat="0.332413 -0.522573 -0.237976 -0.748189" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0847123 0.0314628 0.001" pos="0.368201 -0.654348 0.794528" quat="0.928207 -0.360293 0.0624547 -0.068697" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.109584 0.0432551 0.001" pos="0.04654 -0.513002 0.684936" quat="-0.000677603 0.456583 0.00409204 0.889671" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0486413 0.0196611 0.001" pos="0.0644135 -0.282507 0.588759" quat="0.9145 -0.169256 -0.0580386 0.362868" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0884345 0.034226 0.001" pos="0.164661 -0.499981 0.666607" quat="0.296498 0.514971 0.0647939 0.801683" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10684 0.0441273 0.001" pos="0.361866 -0.717761 0.653684" quat="0.933955 -0.131888 0.296356 -0.150025" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0890351 0.0336313 0.001" pos="0.183559 -0.290418 0.545801" quat="0.708907 -0.59493 0.107449 0.363268" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0701429 0.0221527 0.001" pos="0.202371 -0.587803 0.676812" quat="0.613743 -0.264975 -0.490363 -0.559153" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103083 0.0361139 0.001" pos="0.311172 -0.464006 0.51794" quat="0.931041 -0.133984 0.0634627 0.333442" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0490848 0.0203449 0.001" pos="0.323213 -0.834934 0.657811" quat="0.97913 -0.0936939 -0.130892 0.124068" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0489022 0.0176989 0.001" pos="-0.0141781 -0.877454 0.704897" quat="0.238151 0.213997 -0.0124662 -0.947277" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.102303 0.0361602 0.001" pos="-0.262127 -0.384596 0.586228" quat="0.438539 -0.0648441 0.080544 0.892744" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0653726 0.0230633 0.001" pos="0.291345 -0.7103 0.824888" quat="0.790959 0.103735 -0.274511 -0.536904" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0955172 0.0326513 0.001" pos="-0.270283 -0.44875 0.586994" quat="0.0819997 -0.0696682 0.0565226 0.992586" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110694 0.0449051 0.001" pos="0.0776592 -0.826079 0.666876" quat="0.969774 -0.086843 -0.228027 -0.000462412" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0581085 0.0220142 0.001" pos="-0.127109 -0.660974 0.671518" quat="0.832967 0.00818766 -0.188058 -0.52032" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0930639 0.0389121 0.001" pos="-0.189213 -0.50898 0.677096" quat="0.558088 -0.157851 -0.457003 -0.674365" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.112953 0.05 0.001" pos="-0.0340462 -0.237087 0.528594" quat="0.428749 -0.186851 0.213133 0.857809" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0664244 0.0209659 0.001" pos="0.0813124 -0.289096 0.606565" quat="0.898375 -0.240518 -0.22609 0.289751" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0919294 0.0370995 0.001" pos="-0.246931 -0.664796 0.69837" quat="0.522588 -0.306083 -0.133424 -0.784482" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0727663 0.0277663 0.001" pos="0.229505 -0.630844 0.610209" quat="0.830407 -0.25755 0.0286255 -0.493226" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0695812 0.0311159 0.001" pos="0.0602076 -0.821735 0.802956" quat="0.697079 0.364157 -0.460372 0.411738" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0670558 0.0259583 0.001" pos="0.238593 -0.753385 0.769022" quat="0.400301 0.42038 -0.395264 0.711903" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.122749 0.0482836 0.001" pos="0.191647 -0.473064 0.717471" quat="0.920377 -0.100275 -0.371408 -0.0700474" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.111399 0.0471161 0.001" pos="-0.176215 -0.724852 0.671889" quat="0.614653 0.248189 -0.327008 -0.67355" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0906627 0.0318978 0.001" pos="0.314809 -0.477813 0.53957" quat="0.962782 -0.0244829 0.134349 0.233241" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0567875 0.0176452 0.001" pos="0.186382 -0.620305 0.619824" quat="0.747026 0.0693691 -0.401119 -0.525589" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0913005 0.0309288 0.001" pos="0.24294 -0.520268 0.584653" quat="0.879206 -0.446938 0.153869 0.0597369" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0621409 0.0192647 0.001" pos="0.120654 -0.527367 0.650992" quat="0.715475 -0.326037 -0.410278 -0.462025" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.049935 0.0178847 0.001" pos="-0.131682 -0.806431 0.631775" quat="0.300934 -0.400496 -0.445746 -0.741857" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.084235 0.0268063 0.001" pos="0.0876536 -0.883126 0.782146" quat="0.847248 -0.052485 -0.493367 -0.189751" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.091367 0.0352713 0.001" pos="0.347484 -0.803879 0.760502" quat="0.758292 -0.147955 0.222153 -0.594769" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.116653 0.0372805 0.001" pos="0.316128 -0.567475 0.559638" quat="0.934995 0.309186 0.143813 -0.0975013" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0923686 0.0381273 0.001" pos="-0.287981 -0.396275 0.599795" quat="0.204245 0.27867 -0.424508 0.836911" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.117016 0.0352987 0.001" pos="-0.0410776 -0.842704 0.801238" quat="0.124338 0.412737 -0.101217 0.896629" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103214 0.035842 0.001" pos="0.191017 -0.777848 0.77144" quat="0.227761 -0.514777 -0.279169 -0.777942" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0903082 0.0357852 0.001" pos="-0.209935 -0.362782 0.562235" quat="0.385765 -0.28694 -0.206377 0.852209" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0627704 0.0280574 0.001" pos="0.0357435 -0.827298 0.641269" quat="0.972417 -0.11178 -0.204435 -0.0108091" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0520356 0.0199568 0.001" pos="-0.00254002 -0.872785 0.570142" quat="0.838303 0.197694 0.26353 -0.434416" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0732999 0.0292942 0.001" pos="-0.0669999 -0.866886 0.65765" quat="0.796515 -0.37735 0.00400947 -0.472393" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0903708 0.0298927 0.001" pos="0.157437 -0.469116 0.652702" quat="0.553669 0.165623 -0.188606 0.794007" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0949073 0.0360389 0.001" pos="0.250951 -0.731015 0.854976" quat="0.641068 0.0377598 -0.419732 -0.641429" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0528974 0.0178443 0.001" pos="0.282576 -0.746796 0.783561" quat="0.50442 -0.32027 0.0500016 -0.800305" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.123503 0.05 0.001" pos="-0.173133 -0.352838 0.670458" quat="0.71311 -0.236047 -0.469354 0.46418" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.124995 0.05 0.001" pos="0.253595 -0.385263 0.631802" quat="0.630351 0.36596 0.206331 0.652808" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0842676 0.0288286 0.001" pos="-0.205473 -0.378947 0.587806" quat="0.440615 -0.283939 -0.365276 0.769292" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0454541 0.0169567 0.001" pos="0.0761133 -0.85934 0.774843" quat="0.836305 -0.356665 -0.332205 -0.251046" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114038 0.048527 0.001" pos="0.232443 -0.971151 0.603888" quat="0.577268 -0.217275 0.492725 -0.613821" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0847233 0.0338237 0.001" pos="-0.0693482 -0.421635 0.646937" quat="0.956269 0.0927125 -0.240583 0.138107" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0882062 0.0292449 0.001" pos="0.186682 -0.55022 0.681647" quat="0.148983 -0.442776 0.0154743 -0.884033" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0881189 0.0271949 0.001" pos="0.363558 -0.676454 0.793016" quat="0.973117 -0.130729 0.0325351 -0.186798" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0476313 0.0178037 0.001" pos="-0.0602941 -0.822731 0.604355" quat="0.816244 0.178341 -0.43305 -0.338242" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0633358 0.023681 0.001" pos="0.215425 -0.551221 0.605005" quat="0.958648 -0.0862945 0.175028 -0.207151" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.110594 0.0440071 0.001" pos="0.366991 -0.521929 0.56453" quat="0.904754 -0.381636 0.0258364 0.18737" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0580725 0.0219107 0.001" pos="-0.0664718 -0.847529 0.626186" quat="0.861403 0.0924018 -0.182768 -0.464804" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0892244 0.0299348 0.001" pos="0.226597 -0.947311 0.637464" quat="0.568638 0.123927 -0.140084 -0.801042" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0739733 0.0270244 0.001" pos="0.39946 -0.725562 0.7323" quat="0.786929 -0.536378 0.303393 0.0315318" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.107805 0.0389988 0.001" pos="0.15955 -0.298416 0.545941" quat="0.934689 0.23598 0.25538 0.0738359" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0795951 0.0253337 0.001" pos="0.0255124 -0.244846 0.56526" quat="0.580092 -0.0289349 0.304996 0.75474" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0898031 0.032185 0.001" pos="0.283737 -0.479308 0.660663" quat="0.591026 0.469029 -0.107921 0.647343" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0592348 0.0233677 0.001" pos="-0.186747 -0.578894 0.717474" quat="0.397087 -0.354495 -0.144905 -0.834061" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0825634 0.0264014 0.001" pos="0.231403 -0.805069 0.77956" quat="0.340782 -0.458143 -0.226849 -0.788995" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.124655 0.0383615 0.001" pos="0.259042 -0.903503 0.71623" quat="0.737903 0.0446758 -0.243337 -0.627925" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0489461 0.0195144 0.001" pos="0.0366927 -0.912619 0.660938" quat="0.654305 0.198555 0.283782 -0.672257" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0726249 0.0266645 0.001" pos="0.313964 -0.716348 0.655476" quat="0.82446 -0.434587 -0.0385876 0.360432" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0536193 0.0184637 0.001" pos="0.0596511 -0.803654 0.768048" quat="0.652881 0.378284 -0.443319 0.483855" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0488073 0.0151681 0.001" pos="-0.0967326 -0.867094 0.54524" quat="0.761065 -0.137785 0.452991 -0.443389" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0621626 0.0196052 0.001" pos="0.386761 -0.749628 0.749585" quat="0.901222 -0.12619 0.308383 -0.277084" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0791459 0.0316152 0.001" pos="0.144832 -0.564397 0.683687" quat="0.0223186 -0.496731 0.0596645 -0.865564" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.117581 0.0486384 0.001" pos="-0.030613 -0.230763 0.522117" quat="0.48932 -0.0273642 0.514778 0.703435" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.083658 0.0368015 0.001" pos="-0.113928 -0.855283 0.67341" quat="0.540847 -0.435981 -0.347574 -0.62976" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0448205 0.0188861 0.001" pos="0.203252 -0.512563 0.639724" quat="-0.143168 0.413978 0.46314 0.770472" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0444787 0.0181978 0.001" pos="-0.217636 -0.377642 0.583211" quat="0.504537 -0.163383 0.0472489 0.846473" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.104893 0.0465725 0.001" pos="0.404855 -0.770359 0.719034" quat="0.896099 -0.154904 0.317155 -0.269116" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0547174 0.0218936 0.001" pos="0.0456519 -0.911289 0.703623" quat="0.746092 -0.0453778 0.278022 -0.603317" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.119961 0.0449996 0.001" pos="0.163485 -0.461044 0.684549" quat="0.34901 0.318467 -0.219532 0.853567" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0614716 0.0237854 0.001" pos="0.0785453 -0.328882 0.64404" quat="0.868352 -0.180118 -0.460977 0.0319901" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.087093 0.038097 0.001" pos="-0.264476 -0.49505 0.624481" quat="0.522208 -0.0429569 0.0014596 0.851734" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122626 0.0466185 0.001" pos="0.17946 -0.3896 0.63979" quat="0.776376 0.244413 0.0309622 0.580125" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0779511 0.0255217 0.001" pos="-0.190966 -0.341993 0.475043" quat="0.711233 -0.130595 0.312031 0.616221" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.108096 0.0328067 0.001" pos="0.0980367 -0.271613 0.637393" quat="0.682818 -0.104568 -0.251261 0.678007" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0845313 0.0326973 0.001" pos="-0.283283 -0.44954 0.574608" quat="0.0367873 0.157268 -0.4478 -0.879425" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.115431 0.0371503 0.001" pos="0.234076 -0.422501 0.598906" quat="0.941571 0.295984 0.0580908 -0.149875" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0504696 0.0205873 0.001" pos="-0.260549 -0.619949 0.595745" quat="0.256886 0.328516 -0.0846101 -0.904946" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.092281 0.0340699 0.001" pos="0.105883 -0.295852 0.712214" quat="0.575098 0.377995 -0.475845 0.547681" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0527141 0.0232674 0.001" pos="-0.156365 -0.474372 0.641218" quat="0.64782 -0.254285 -0.0235242 0.717715" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0415197 0.0181302 0.001" pos="0.233785 -0.883794 0.665589" quat="0.537552 -0.259497 -0.0823071 -0.798076" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0914436 0.0394738 0.001" pos="0.110963 -0.909297 0.732493" quat="0.75876 -0.386978 0.264061 -0.452553" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0600227 0.0223173 0.001" pos="-0.0499211 -0.792731 0.651986" quat="0.81598 0.318834 -0.481589 0.024352" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.106809 0.0427228 0.001" pos="-0.141788 -0.504588 0.66708" quat="0.745105 0.178025 -0.615371 -0.185591" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.11885 0.042842 0.001" pos="-0.261426 -0.68932 0.650678" quat="0.361985 0.0286381 0.110434 -0.925176" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0727321 0.0269348 0.001" pos="-0.228207 -0.510937 0.602864" quat="0.499739 -0.101663 -0.0171321 0.860019" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.107063 0.0331802 0.001" pos="-0.232181 -0.506055 0.715985" quat="0.495522 0.393822 -0.127974 0.763535" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0547671 0.0194624 0.001" pos="-0.165145 -0.8423 0.538867" quat="0.189416 0.329024 0.163702 -0.910531" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0970402 0.0435134 0.001" pos="0.25265 -0.511734 0.52088" quat="0.840228 -0.442442 0.0534452 0.308878" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.115217 0.0385682 0.001" pos="-0.119853 -0.436209 0.703931" quat="0.647724 0.565508 -0.393822 0.324897" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0962177 0.036284 0.001" pos="-0.293321 -0.470137 0.58802" quat="0.185719 0.090932 -0.124662 -0.970412" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0633388 0.0242142 0.001" pos="0.0979341 -0.90597 0.729279" quat="0.894286 -0.231411 -0.120989 -0.363404" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.057225 0.0220778 0.001" pos="-0.173394 -0.53936 0.6223" quat="0.569771 -0.420513 0.0736452 -0.702215" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0454446 0.0163404 0.001" pos="0.231624 -0.712549 0.653893" quat="0.744029 -0.325427 -0.365452 0.454932" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0684048 0.023645 0.001" pos="0.233347 -0.577644 0.524349" quat="0.960211 0.217711 0.144062 -0.0992119" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0690984 0.0264973 0.001" pos="0.218997 -0.580683 0.65533" quat="0.51919 -0.277119 -0.200332 -0.783271" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0529029 0.0167598 0.001" pos="0.0110936 -0.279509 0.603227" quat="0.434535 0.0748867 0.0741528 0.894468" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.103329 0.0389441 0.001" pos="0.411831 -0.709954 0.70224" quat="0.953174 -0.144402 0.263652 -0.0330785" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0806626 0.0300498 0.001" pos="-0.0134924 -0.804555 0.799185" quat="0.281078 0.398821 -0.0414501 0.871905" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0804605 0.0336874 0.001" pos="0.398225 -0.753028 0.735367" quat="0.907196 -0.152818 0.314262 -0.234268" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0961149 0.0377822 0.001" pos="-0.180542 -0.372401 0.570915" quat="0.612658 0.00689395 -0.0795273 0.786306" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.111327 0.0490123 0.001" pos="0.0724239 -0.578019 0.70021" quat="0.322012 -0.373555 -0.0892455 -0.865333" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0777707 0.0289744 0.001" pos="0.300633 -0.552654 0.508917" quat="0.950702 -0.215761 0.222364 -0.0129299" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.104641 0.0425514 0.001" pos="-0.0947931 -0.526402 0.679162" quat="0.541388 -0.69433 -0.0114685 -0.473997" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0576192 0.0252151 0.001" pos="-0.0995459 -0.84722 0.610306" quat="0.321778 -0.100241 -0.0569857 -0.939768" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.074369 0.0253027 0.001" pos="-0.154074 -0.441571 0.682375" quat="0.712819 -0.449355 -0.398922 -0.361705" material="leaf"/>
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
    <body name="avocado" pos="-0.0130354 -0.362593 0.596814" quat="0.991531 -0.083974 -0.0990671 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193084 0.0193084 0.0302773" pos="0 0 -0.00316246" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0169633 0.0169633 0.0292809" pos="0 0 0.00415885" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0314398 0.00176576 0.00123584 0.0547618" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00176576 0.00123584 0.0547618 0.00706304 0.00494337 0.0780838" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00706304 0.00494337 0.0780838 0.0158918 0.0111226 0.101406" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0260731 -0.0600187 0.558127" xyaxes="-0.999073 -0.0430493 0 -0.00545482 0.126594 0.99194" fovy="69.4"/>
  </worldbody>
</mujoco>
