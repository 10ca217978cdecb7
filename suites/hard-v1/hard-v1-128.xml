<mujoco model="hard-v1-128">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.309968" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.309968 0.108424 -0.609593 0.571745" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.108424 -0.609593 0.571745 0.210749 -0.598377 0.749735" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.210749 -0.598377 0.749735 0.225722 -0.642469 0.896515" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.210749 -0.598377 0.749735 0.32283 -0.581487 0.849978" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.210749 -0.598377 0.749735 0.262973 -0.555571 0.868742" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.108424 -0.609593 0.571745 0.0951817 -0.646228 0.788795" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0951817 -0.646228 0.788795 0.0541973 -0.708303 0.909263" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0951817 -0.646228 0.788795 0.101408 -0.716181 0.914911" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0951817 -0.646228 0.788795 0.0878255 -0.70914 0.919353" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.309968 0.0801039 -0.434152 0.533827" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0801039 -0.434152 0.533827 0.077241 -0.354043 0.674315" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.077241 -0.354043 0.674315 0.125191 -0.301997 0.767587" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.077241 -0.354043 0.674315 0.120188 -0.299544 0.770355" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.077241 -0.354043 0.674315 0.0236605 -0.278729 0.753176" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0801039 -0.434152 0.533827 0.0628711 -0.38311 0.694122" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0628711 -0.38311 0.694122 0.0237903 -0.353667 0.807033" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0628711 -0.38311 0.694122 0.0247509 -0.319148 0.789984" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0801039 -0.434152 0.533827 0.13505 -0.414174 0.709126" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.13505 -0.414174 0.709126 0.194302 -0.424429 0.819184" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.13505 -0.414174 0.709126 0.157536 -0.45404 0.829197" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.309968 -0.0337708 -0.47284 0.460569" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0337708 -0.47284 0.460569 -0.113956 -0.469999 0.523418" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.113956 -0.469999 0.523418 -0.173746 -0.461693 0.538189" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.113956 -0.469999 0.523418 -0.179295 -0.478669 0.541652" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.113956 -0.469999 0.523418 -0.186179 -0.466982 0.536397" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0337708 -0.47284 0.460569 -0.128325 -0.418598 0.512608" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.128325 -0.418598 0.512608 -0.1565 -0.35578 0.555389" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.128325 -0.418598 0.512608 -0.193838 -0.417155 0.576245" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.128325 -0.418598 0.512608 -0.187343 -0.41549 0.569758" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0337708 -0.47284 0.460569 -0.0624187 -0.488573 0.5583" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0624187 -0.488573 0.5583 -0.10281 -0.499054 0.609369" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0624187 -0.488573 0.5583 -0.0780791 -0.45752 0.613302" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0624187 -0.488573 0.5583 -0.0828809 -0.513292 0.613073" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.309968 -0.0457934 -0.584396 0.455559" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0457934 -0.584396 0.455559 -0.0604533 -0.690968 0.501276" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0604533 -0.690968 0.501276 -0.0911763 -0.752092 0.556347" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0604533 -0.690968 0.501276 -0.0866101 -0.770289 0.499998" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0604533 -0.690968 0.501276 -0.108379 -0.741501 0.53689" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0457934 -0.584396 0.455559 -0.155406 -0.600401 0.500586" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.155406 -0.600401 0.500586 -0.213678 -0.630474 0.560455" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.155406 -0.600401 0.500586 -0.231364 -0.578025 0.516295" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.155406 -0.600401 0.500586 -0.22392 -0.591836 0.557632" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0457934 -0.584396 0.455559 -0.113046 -0.585366 0.57841" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.113046 -0.585366 0.57841 -0.195143 -0.620206 0.641093" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.113046 -0.585366 0.57841 -0.176488 -0.619475 0.662505" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.113046 -0.585366 0.57841 -0.17508 -0.554344 0.633639" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0485767 -0.359126 0.730068 0.00392302 -0.364793 0.716093" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0771375 0.0293708 0.001" pos="-0.287002 -0.63323 0.509097" quat="0.0602132 0.239289 0.0913811 -0.964761" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0792684 0.0271202 0.001" pos="-0.241477 -0.358423 0.526985" quat="0.35215 -0.150539 0.0705581 0.921059" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0919109 0.0386914 0.001" pos="-0.165317 -0.355071 0.654068" quat="0.763658 0.141629 -0.429514 0.460745" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.123309 0.05 0.001" pos="-0.229209 -0.746015 0.562619" quat="0.0170795 0.0265706 0.196941 0.979906" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0878139 0.0389517 0.001" pos="0.0732209 -0.426639 0.850034" quat="0.780945 -0.302607 -0.217642 -0.501184" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0761452 0.0293723 0.001" pos="-0.112461 -0.313978 0.492138" quat="0.749071 -0.304413 0.0468513 0.586541" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0585395 0.022184 0.001" pos="0.0937162 -0.363017 0.791124" quat="0.167974 -0.642237 0.249103 -0.70517" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0752224 0.03249 0.001" pos="0.105753 -0.769361 0.86813" quat="0.842221 -0.00156791 0.00511174 -0.539106" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0840388 0.0335017 0.001" pos="-0.0753621 -0.582251 0.652778" quat="0.791452 -0.0109941 -0.288675 -0.538655" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0445899 0.015 0.001" pos="-0.186082 -0.419171 0.552295" quat="0.523362 -0.0123117 -0.35101 0.776359" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0400841 0.015 0.001" pos="-0.0827236 -0.744299 0.61014" quat="0.558531 0.514047 -0.412037 0.504008" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0865145 0.0270408 0.001" pos="-0.249346 -0.339874 0.548144" quat="0.368487 -0.243557 -0.272424 0.8548" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.101627 0.0372115 0.001" pos="-0.202087 -0.537924 0.562091" quat="0.22635 0.152149 0.275919 -0.921675" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0784619 0.0254744 0.001" pos="0.354423 -0.574072 0.863301" quat="0.981436 -0.161317 0.0450206 -0.093451" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.106407 0.0388883 0.001" pos="0.245395 -0.312393 0.754078" quat="0.941296 -0.330164 0.0668375 -0.0220417" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100148 0.031574 0.001" pos="0.306479 -0.724439 0.892246" quat="0.908245 -0.16049 0.0869442 -0.37653" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.122484 0.0450788 0.001" pos="0.00666353 -0.179224 0.667474" quat="0.561465 -0.285513 0.0524766 0.77491" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0991654 0.0409562 0.001" pos="-0.00487866 -0.77557 0.91418" quat="0.306428 -0.00968716 0.103851 -0.946162" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0797424 0.0251422 0.001" pos="0.256813 -0.376668 0.768442" quat="0.967164 -0.0337794 0.0635499 0.243751" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0949318 0.0298138 0.001" pos="-0.267464 -0.578718 0.578132" quat="0.0273608 -0.26281 -0.466637 0.844057" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.113247 0.0384971 0.001" pos="-0.0122596 -0.695585 0.962889" quat="0.0144897 0.242218 0.180058 0.953257" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0490654 0.015483 0.001" pos="0.0533498 -0.308218 0.767421" quat="0.10293 0.341901 0.0751917 0.931051" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.099639 0.0349372 0.001" pos="0.0201678 -0.425034 0.82139" quat="0.403977 -0.467204 -0.0443411 -0.785212" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0628412 0.0248403 0.001" pos="0.0152102 -0.723414 0.906568" quat="0.104276 -0.124399 0.542343 -0.824327" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0702938 0.0233244 0.001" pos="-0.197486 -0.553502 0.710922" quat="0.457021 0.40031 0.0506677 0.792664" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0713852 0.0260244 0.001" pos="0.0256662 -0.276758 0.70529" quat="0.61482 -0.0712111 0.209738 0.756925" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.085063 0.0376121 0.001" pos="0.1018 -0.310171 0.848635" quat="0.805166 0.471995 -0.266306 0.240851" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119128 0.0465765 0.001" pos="0.11511 -0.713879 0.922129" quat="0.287605 -0.0703442 -0.0996441 -0.949951" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0568779 0.0196072 0.001" pos="0.114925 -0.699765 0.938352" quat="0.876317 -0.336571 -0.320563 -0.126602" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0512374 0.0171837 0.001" pos="0.0580739 -0.647629 0.917748" quat="0.413059 0.294519 -0.140312 0.850267" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.106544 0.035396 0.001" pos="-0.267999 -0.687987 0.571302" quat="0.35001 0.278897 0.11345 -0.887039" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.121761 0.05 0.001" pos="-0.192152 -0.516193 0.654012" quat="0.156965 -0.226775 0.241781 -0.93031" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0704989 0.0276054 0.001" pos="0.169467 -0.716168 0.897355" quat="0.978439 0.0835119 -0.119155 -0.14658" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0422402 0.0158061 0.001" pos="-0.133733 -0.782958 0.519811" quat="0.256436 -0.0116494 -0.637606 -0.726335" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.115467 0.0387686 0.001" pos="0.0562925 -0.220587 0.716995" quat="0.742844 -0.0899159 0.0905805 0.657186" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0968612 0.0310899 0.001" pos="-0.0139915 -0.773137 0.855459" quat="0.398917 -0.0569291 0.472785 -0.783644" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0510713 0.0180257 0.001" pos="-0.25145 -0.61055 0.607901" quat="0.176742 -0.206533 0.396566 0.876836" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0880387 0.0269003 0.001" pos="0.239785 -0.516854 0.816769" quat="0.670425 0.520808 -0.313196 -0.425673" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.124864 0.0376647 0.001" pos="-0.124505 -0.81073 0.373873" quat="0.37343 0.468116 0.257581 -0.758334" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.110636 0.0368902 0.001" pos="-0.219398 -0.364517 0.491689" quat="0.514386 0.0378872 0.367352 0.773966" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0485206 0.0172127 0.001" pos="0.359655 -0.5445 0.817307" quat="0.839358 0.368399 0.34287 0.205426" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105587 0.0397036 0.001" pos="0.0189515 -0.233177 0.80687" quat="0.678089 -0.141888 -0.14674 0.706067" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0437826 0.0176078 0.001" pos="-0.185057 -0.43257 0.560938" quat="0.413275 0.262637 0.0144688 0.871789" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0746824 0.0225978 0.001" pos="0.0902439 -0.339546 0.83739" quat="0.478069 -0.312544 -0.451704 -0.685368" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0591868 0.0179782 0.001" pos="0.137416 -0.397266 0.87026" quat="0.498032 0.349361 -0.0616051 0.791275" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0874592 0.0369787 0.001" pos="-0.0277753 -0.831424 0.555339" quat="0.896174 -0.0403079 0.0160611 -0.441577" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0422305 0.015 0.001" pos="0.0660951 -0.280552 0.734385" quat="0.44916 -0.0836856 -0.355116 0.815564" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0558154 0.0190893 0.001" pos="-0.241718 -0.603461 0.566639" quat="0.320891 -0.344502 -0.390906 -0.79091" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105863 0.0438765 0.001" pos="0.28744 -0.719633 0.817163" quat="0.787077 0.407908 -0.183628 -0.424736" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0623339 0.019682 0.001" pos="-0.274327 -0.598637 0.531582" quat="0.172044 -0.140127 -0.057913 0.973351" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0887315 0.033424 0.001" pos="-0.0791967 -0.30696 0.592428" quat="0.802672 0.453072 -0.0488496 0.384783" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104534 0.0460624 0.001" pos="0.107512 -0.367948 0.864537" quat="0.329836 0.342497 -0.183755 0.860313" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.116338 0.0366959 0.001" pos="-0.135875 -0.545778 0.686419" quat="0.451628 -0.258504 -0.214634 -0.826523" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113597 0.0345032 0.001" pos="0.394737 -0.676959 0.817543" quat="0.903941 -0.135972 0.141257 -0.380063" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0461903 0.0201412 0.001" pos="-0.205013 -0.359464 0.588087" quat="0.614377 -0.0902423 -0.300358 0.724004" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.120651 0.0481306 0.001" pos="0.154781 -0.546199 0.842956" quat="0.633276 0.0407242 -0.32531 -0.701054" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0850912 0.0320909 0.001" pos="0.124629 -0.202597 0.745866" quat="0.651564 -0.312495 -0.137175 0.677491" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0969942 0.0358436 0.001" pos="0.320782 -0.463458 0.841981" quat="0.858482 0.145248 0.214089 0.442807" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0826559 0.0279252 0.001" pos="-0.277768 -0.646588 0.546231" quat="0.371841 -0.141256 -0.124858 -0.908951" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0915977 0.0325444 0.001" pos="0.29919 -0.640799 0.921539" quat="0.797232 -0.185199 -0.184206 -0.544234" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0498481 0.0204694 0.001" pos="0.28977 -0.646698 0.905749" quat="0.985828 -0.148231 -0.0657602 -0.0429609" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.041295 0.015 0.001" pos="0.230052 -0.595333 0.926988" quat="0.711843 0.178159 -0.219283 0.643004" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0582904 0.0261961 0.001" pos="-0.267771 -0.539011 0.531979" quat="0.351042 -0.278584 -0.193992 0.872655" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0593605 0.0223714 0.001" pos="0.223168 -0.55153 0.841" quat="0.740196 0.0224081 -0.346598 0.575742" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.072028 0.0261682 0.001" pos="0.161516 -0.675579 0.960377" quat="0.910892 0.12972 -0.273796 0.280149" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.121438 0.0372972 0.001" pos="0.0245774 -0.827432 0.89659" quat="0.420516 0.203982 -0.251464 -0.84754" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.069213 0.0218454 0.001" pos="0.122772 -0.738162 0.947543" quat="0.948535 -0.0797763 -0.22546 -0.207572" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.116038 0.0411966 0.001" pos="0.0304552 -0.221355 0.768504" quat="0.30565 0.336066 0.420382 0.78544" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0625155 0.0198565 0.001" pos="-0.198881 -0.485545 0.474705" quat="0.0412362 0.442621 -0.222746 -0.867623" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0729545 0.0299264 0.001" pos="-0.0729101 -0.376865 0.583957" quat="0.709779 -0.109981 0.0608196 0.693122" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0577483 0.0208301 0.001" pos="-0.101308 -0.795755 0.433457" quat="0.510511 0.371967 0.422014 -0.650326" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.1045 0.0315766 0.001" pos="0.0212649 -0.210536 0.659598" quat="0.57618 -0.250475 0.100864 0.771431" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106427 0.0457349 0.001" pos="0.0837498 -0.271878 0.853447" quat="0.803044 -0.288262 -0.50905 -0.113548" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0908612 0.0337807 0.001" pos="-0.199478 -0.587869 0.74171" quat="0.627096 0.292632 -0.52979 0.490346" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115286 0.0364046 0.001" pos="-0.239191 -0.402379 0.442413" quat="0.352393 -0.353074 0.19754 0.843881" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.111894 0.0415382 0.001" pos="-0.237136 -0.354203 0.464409" quat="0.117796 -0.294413 -0.277028 0.907028" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124853 0.05 0.001" pos="-0.2381 -0.315343 0.49928" quat="0.42805 -0.0134831 0.256199 0.866576" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0613332 0.0199371 0.001" pos="0.362222 -0.582074 0.786911" quat="0.96058 0.0239283 0.276563 0.0150362" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118577 0.0432242 0.001" pos="0.358551 -0.583582 0.765808" quat="0.994448 -0.0745046 0.0732134 0.0127349" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0958096 0.0372926 0.001" pos="-0.182418 -0.576144 0.639377" quat="0.659183 0.325684 -0.443637 0.512438" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111392 0.0373331 0.001" pos="-0.236845 -0.38084 0.584703" quat="0.376641 0.301632 0.20124 0.852445" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10381 0.0435033 0.001" pos="0.0350086 -0.323095 0.838464" quat="0.151318 -0.40452 -0.223065 -0.873904" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0836292 0.0277339 0.001" pos="-0.217323 -0.718859 0.527531" quat="0.619127 0.175864 -0.0588101 -0.763083" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0696086 0.0309167 0.001" pos="-0.163681 -0.65167 0.705463" quat="0.622669 -0.474596 -0.275077 -0.558009" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114465 0.0371121 0.001" pos="-0.0317016 -0.681293 0.943752" quat="0.0909117 0.161315 -0.1012 0.977482" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.102704 0.0397343 0.001" pos="0.0874136 -0.622399 0.99633" quat="0.7035 -0.0456014 -0.527314 0.474288" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0549194 0.0230137 0.001" pos="-0.192665 -0.540145 0.560544" quat="0.549599 -0.194207 0.008491 -0.812498" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0433936 0.0170807 0.001" pos="-0.0463073 -0.498639 0.656171" quat="0.898671 0.0745328 -0.39634 0.172482" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0802432 0.033991 0.001" pos="0.148445 -0.66271 0.9749" quat="0.879645 0.2091 -0.267061 0.333436" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0455131 0.0159334 0.001" pos="0.0771314 -0.647311 0.920341" quat="0.577069 0.244889 -0.279328 0.727321" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0444008 0.015 0.001" pos="0.339185 -0.621008 0.807683" quat="0.935204 -0.0423122 0.166379 -0.309711" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.065844 0.0215457 0.001" pos="-0.190802 -0.699058 0.646344" quat="0.607986 0.366235 -0.422108 -0.563959" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0869975 0.035153 0.001" pos="0.135529 -0.760244 0.93055" quat="0.923466 -0.164446 -0.114785 -0.327098" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0748663 0.0279928 0.001" pos="0.334541 -0.537687 0.765417" quat="0.875119 0.284892 0.321911 0.222208" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0672612 0.0253636 0.001" pos="0.0904134 -0.65045 0.976935" quat="0.716975 -0.040946 -0.514889 0.468145" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.065268 0.027294 0.001" pos="-0.0912082 -0.796514 0.558238" quat="0.639691 -0.0716923 -0.497606 -0.581415" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.04733 0.015 0.001" pos="0.140246 -0.401457 0.833978" quat="0.00588962 0.446261 0.35056 0.823361" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0536352 0.0188837 0.001" pos="-0.220059 -0.61998 0.577971" quat="0.206209 0.259911 0.358368 -0.872637" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0702831 0.0313156 0.001" pos="-0.263235 -0.569827 0.631162" quat="0.317468 0.00149589 0.187776 0.92949" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101843 0.0308168 0.001" pos="-0.160023 -0.440699 0.647996" quat="0.743684 0.000101014 -0.0961238 0.661584" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0908181 0.0383447 0.001" pos="-0.285328 -0.426617 0.523922" quat="0.0571479 0.253849 0.0410442 -0.964681" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0925766 0.0400611 0.001" pos="0.12144 -0.803967 0.88912" quat="0.789138 -0.173795 0.223999 -0.544868" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0885837 0.0302496 0.001" pos="0.224006 -0.638322 0.904438" quat="0.578831 -0.241124 -0.322226 -0.709214" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0471493 0.0164358 0.001" pos="-0.168172 -0.725098 0.532616" quat="0.134826 -0.0279094 0.0503068 0.989198" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.096756 0.0325923 0.001" pos="-0.0790596 -0.342775 0.777118" quat="0.0389307 -0.0413133 0.37321 -0.926009" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0590093 0.0219388 0.001" pos="-0.197395 -0.399651 0.569946" quat="0.571014 -0.0955874 -0.48733 0.653693" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0974872 0.0407749 0.001" pos="-0.0196705 -0.779036 0.867911" quat="0.331833 0.218536 -0.162978 -0.903087" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.074264 0.0268738 0.001" pos="0.101735 -0.767141 0.857072" quat="0.808818 0.144487 -0.0710742 -0.565585" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0480223 0.0172839 0.001" pos="-0.156066 -0.715089 0.515639" quat="0.0978988 -0.0982114 -0.0477533 0.989187" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.07565 0.0250248 0.001" pos="-0.0312292 -0.421446 0.816609" quat="0.411914 -0.0366897 -0.228644 -0.881307" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.065133 0.0280196 0.001" pos="0.306808 -0.530721 0.909872" quat="0.385361 0.501524 0.0371118 0.773689" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.105322 0.0461643 0.001" pos="0.384985 -0.523699 0.771941" quat="0.892746 0.254641 0.315536 0.196467" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0660429 0.0218896 0.001" pos="-0.194079 -0.490157 0.550929" quat="0.507605 0.182341 -0.363582 -0.759537" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0479129 0.0170665 0.001" pos="0.242988 -0.591239 0.928689" quat="0.788494 -0.124523 -0.396018 0.453808" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.104495 0.0389676 0.001" pos="0.0739616 -0.293326 0.851879" quat="0.723307 -0.386013 -0.5009 -0.277345" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0849973 0.0322034 0.001" pos="-0.159481 -0.456529 0.638536" quat="0.330278 0.00978356 -0.423792 0.843339" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.117148 -0.314321 0.3" quat="0.934554 0 0 -0.355823" material="board"/>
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
    <body name="avocado" pos="-0.0071481 -0.354321 0.599258" quat="0.999899 0.0140335 -0.00239696 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019615 0.019615 0.02163" pos="0 0 -0.00672457" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0136408 0.0136408 0.0195113" pos="0 0 0.00884326" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0263546 0.00129242 -0.000798835 0.0565791" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00129242 -0.000798835 0.0565791 0.00516966 -0.00319534 0.0868037" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00516966 -0.00319534 0.0868037 0.0116317 -0.00718952 0.117028" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0509146 0.0273441 0.62125" xyaxes="-0.993489 -0.113926 0 0.00651115 -0.0567804 0.998365" fovy="69.4"/>
  </worldbody>
</mujoco>
