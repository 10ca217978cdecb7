<mujoco model="hard-v2-265">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264089" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264089 0.0427674 -0.399897 0.508554" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0427674 -0.399897 0.508554 0.0395657 -0.38874 0.692293" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0395657 -0.38874 0.692293 0.0666815 -0.416165 0.797848" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0395657 -0.38874 0.692293 0.0521155 -0.438217 0.828778" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0395657 -0.38874 0.692293 0.00622177 -0.425333 0.829997" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0427674 -0.399897 0.508554 0.0920068 -0.28854 0.616712" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0920068 -0.28854 0.616712 0.108741 -0.255185 0.716177" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0920068 -0.28854 0.616712 0.0993025 -0.251933 0.710523" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0920068 -0.28854 0.616712 0.143174 -0.255751 0.707538" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.264089 -0.0531051 -0.498648 0.420797" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0531051 -0.498648 0.420797 -0.0652533 -0.430742 0.525534" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0652533 -0.430742 0.525534 -0.102076 -0.360168 0.573808" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0652533 -0.430742 0.525534 -0.0664565 -0.415179 0.6058" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0531051 -0.498648 0.420797 -0.0556931 -0.429776 0.535741" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0556931 -0.429776 0.535741 -0.046024 -0.415095 0.623958" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0556931 -0.429776 0.535741 -0.102531 -0.372995 0.61054" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0556931 -0.429776 0.535741 -0.0989394 -0.418131 0.626468" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0531051 -0.498648 0.420797 -0.121021 -0.437835 0.486233" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.121021 -0.437835 0.486233 -0.185009 -0.415314 0.512204" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.121021 -0.437835 0.486233 -0.154538 -0.424613 0.558594" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.121021 -0.437835 0.486233 -0.132423 -0.384276 0.549137" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.264089 -0.0335837 -0.538252 0.398513" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0335837 -0.538252 0.398513 -0.124654 -0.590956 0.447166" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.124654 -0.590956 0.447166 -0.202008 -0.638958 0.444347" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.124654 -0.590956 0.447166 -0.200848 -0.61664 0.454158" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.124654 -0.590956 0.447166 -0.21151 -0.601495 0.450999" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0335837 -0.538252 0.398513 -0.12637 -0.527805 0.450095" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.12637 -0.527805 0.450095 -0.17124 -0.507877 0.503686" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.12637 -0.527805 0.450095 -0.177928 -0.541952 0.511788" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.264089 0.0472927 -0.568256 0.459264" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0472927 -0.568256 0.459264 0.102466 -0.573395 0.575552" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.102466 -0.573395 0.575552 0.165577 -0.566477 0.622574" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.102466 -0.573395 0.575552 0.159114 -0.579199 0.636124" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.102466 -0.573395 0.575552 0.168572 -0.548194 0.645496" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0472927 -0.568256 0.459264 0.116958 -0.664336 0.532859" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.116958 -0.664336 0.532859 0.191779 -0.70454 0.57988" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.116958 -0.664336 0.532859 0.181853 -0.726147 0.55169" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0472927 -0.568256 0.459264 0.120203 -0.55858 0.577603" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.120203 -0.55858 0.577603 0.20445 -0.570317 0.631382" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.120203 -0.55858 0.577603 0.133117 -0.57153 0.664095" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.120203 -0.55858 0.577603 0.157958 -0.524164 0.666503" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.264089 0.0975701 -0.491146 0.495664" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0975701 -0.491146 0.495664 0.164193 -0.559593 0.656641" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.164193 -0.559593 0.656641 0.186235 -0.575306 0.800696" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.164193 -0.559593 0.656641 0.152615 -0.610234 0.781726" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0975701 -0.491146 0.495664 0.208721 -0.440792 0.594486" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.208721 -0.440792 0.594486 0.259033 -0.422555 0.693402" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.208721 -0.440792 0.594486 0.234439 -0.387031 0.682095" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.208721 -0.440792 0.594486 0.237151 -0.380675 0.686299" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.0397691 -0.389449 0.680618 -0.0123549 -0.338058 0.67659" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0522538 0.0168105 0.001" pos="0.237843 -0.598538 0.747125" quat="0.954144 0.195678 -0.0718436 -0.214845" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.1035 0.0393753 0.001" pos="0.135187 -0.791293 0.604799" quat="0.624442 0.162418 -0.479228 -0.595007" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113691 0.0380578 0.001" pos="0.12334 -0.349677 0.7197" quat="0.210238 0.199672 -0.118667 0.949657" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0450743 0.0192764 0.001" pos="0.288329 -0.402421 0.664577" quat="0.982355 -0.17806 -0.0414561 -0.0394251" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.094076 0.0308904 0.001" pos="0.142675 -0.486253 0.846188" quat="0.535217 0.117758 -0.211573 0.809267" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0719623 0.0287561 0.001" pos="0.210448 -0.477928 0.615974" quat="0.860376 -0.0228343 0.18469 0.474469" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0457732 0.0154686 0.001" pos="-0.0787762 -0.41843 0.636742" quat="0.606426 -0.416402 -0.374011 -0.564776" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0579167 0.0216915 0.001" pos="-0.20184 -0.711044 0.433374" quat="0.688384 -0.165174 0.26627 -0.654175" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0620896 0.0274528 0.001" pos="0.0240761 -0.251008 0.654897" quat="0.177958 0.128676 0.116326 0.968629" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.06102 0.0198619 0.001" pos="0.147565 -0.479869 0.652629" quat="0.603684 0.274804 0.121509 0.738433" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0663086 0.0253655 0.001" pos="-0.0237564 -0.457038 0.84344" quat="0.151987 -0.120899 -0.125955 -0.972841" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.040139 0.015 0.001" pos="0.0314348 -0.378106 0.809411" quat="0.207603 0.433578 0.27978 0.831044" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0830152 0.024985 0.001" pos="-0.184502 -0.681046 0.427365" quat="0.54592 0.0596635 0.103033 -0.829335" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117418 0.0417852 0.001" pos="-0.0550917 -0.330791 0.694074" quat="0.792246 -0.223064 -0.567624 -0.0198066" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0492951 0.015 0.001" pos="0.167632 -0.613209 0.61872" quat="0.787978 0.412932 -0.311761 -0.33374" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0946276 0.0342219 0.001" pos="0.248852 -0.582257 0.686039" quat="0.896862 -0.331958 0.00879572 -0.292175" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0830375 0.0268715 0.001" pos="-0.242277 -0.670296 0.496075" quat="0.462364 -0.183466 -0.168684 -0.850944" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0699899 0.0251446 0.001" pos="-0.224948 -0.583316 0.458893" quat="0.171397 0.313483 -0.398093 -0.844911" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103349 0.03902 0.001" pos="0.171254 -0.808395 0.47404" quat="0.567279 0.418988 0.0336931 -0.708173" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0950202 0.0362926 0.001" pos="0.31969 -0.442374 0.701393" quat="0.935786 0.198976 -0.24527 -0.156704" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0927306 0.0335313 0.001" pos="0.285869 -0.450176 0.745781" quat="0.86154 -0.0171515 -0.375235 -0.341545" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0771525 0.0341516 0.001" pos="-0.109976 -0.329532 0.621001" quat="0.469151 -0.432281 -0.566083 0.522093" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.110846 0.0469241 0.001" pos="-0.180371 -0.665702 0.534528" quat="0.694704 0.0876352 -0.2159 -0.68051" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115614 0.0360056 0.001" pos="0.00741009 -0.508754 0.657832" quat="0.859861 -0.208054 -0.132725 -0.446919" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.06399 0.0284216 0.001" pos="0.162049 -0.472327 0.646018" quat="0.685357 -0.18437 -0.251337 0.658121" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0588584 0.0219451 0.001" pos="0.0287103 -0.245146 0.716146" quat="0.0876185 0.151533 0.0164039 0.984424" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0676228 0.0240082 0.001" pos="0.166055 -0.775914 0.573367" quat="0.629307 -0.265097 0.232557 -0.692542" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0857311 0.0360253 0.001" pos="-0.24976 -0.479803 0.451031" quat="0.206463 -0.196131 0.208424 0.935663" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0727857 0.0256319 0.001" pos="0.241701 -0.505669 0.595981" quat="0.899032 0.15838 0.200855 0.355409" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.047271 0.017852 0.001" pos="0.194179 -0.527764 0.634555" quat="0.870604 -0.153634 -0.0671586 0.462531" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0579168 0.025528 0.001" pos="0.182897 -0.602649 0.691823" quat="0.616245 -0.46741 -0.0354917 -0.632859" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0617333 0.0199474 0.001" pos="-0.041976 -0.371645 0.754635" quat="0.218174 0.016785 -0.290828 0.931417" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0837602 0.0359541 0.001" pos="-0.0635398 -0.448635 0.572216" quat="0.847256 -0.28549 -0.379175 -0.238493" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0757263 0.0233938 0.001" pos="0.143334 -0.68598 0.735616" quat="0.587843 0.294638 -0.230207 -0.71738" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0599545 0.0226506 0.001" pos="0.0838142 -0.596275 0.739946" quat="0.0125671 -0.0900989 0.432474 -0.897045" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0652091 0.02163 0.001" pos="0.0262847 -0.354177 0.818627" quat="0.475286 0.25653 -0.186013 0.820789" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0763957 0.0250366 0.001" pos="0.190867 -0.264415 0.671009" quat="0.904263 0.423206 -0.0132188 0.0550585" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0797127 0.0354988 0.001" pos="0.156243 -0.489248 0.625533" quat="0.807352 0.0700851 -0.108416 0.575775" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.045725 0.0181864 0.001" pos="-0.215219 -0.384662 0.469364" quat="0.288643 -0.409806 -0.00641472 0.865276" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0991157 0.0306055 0.001" pos="-0.22786 -0.489509 0.571715" quat="0.377822 -0.286779 -0.122125 -0.871834" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0479964 0.0203439 0.001" pos="0.189896 -0.598537 0.676791" quat="0.801851 -0.162125 -0.200805 -0.538914" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.048902 0.0193131 0.001" pos="-0.223106 -0.406856 0.462816" quat="0.158414 -0.394905 0.170361 0.888781" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.101755 0.038763 0.001" pos="0.212212 -0.668846 0.69354" quat="0.613659 -0.395806 0.00686581 -0.683164" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0599194 0.0200012 0.001" pos="0.00613621 -0.417411 0.601664" quat="0.9791 0.153124 -0.128786 0.0364665" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.122191 0.0457613 0.001" pos="-0.0734533 -0.481272 0.849809" quat="0.19985 -0.0800087 -0.219372 -0.951596" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0475568 0.015 0.001" pos="-0.140957 -0.375662 0.612059" quat="0.36318 -0.117394 -0.0870969 0.920181" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.121196 0.05 0.001" pos="0.386321 -0.410553 0.652908" quat="0.982283 0.137069 0.123271 0.0336984" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.062688 0.0227447 0.001" pos="-0.0111368 -0.358118 0.862343" quat="0.542731 0.295652 -0.00336606 0.786144" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118822 0.0482635 0.001" pos="-0.285018 -0.454553 0.432413" quat="0.218738 0.280157 0.191066 -0.914964" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101483 0.0342923 0.001" pos="0.150012 -0.310309 0.6834" quat="0.385493 -0.0182591 -0.202832 0.899956" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0437528 0.0192888 0.001" pos="-0.0566206 -0.467655 0.628104" quat="0.760017 -0.0748593 -0.232202 -0.602373" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109056 0.048155 0.001" pos="0.194141 -0.765586 0.65625" quat="0.603736 -0.493544 -0.260998 -0.569032" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102416 0.0359242 0.001" pos="0.294076 -0.329167 0.635412" quat="0.392108 -0.768435 -0.414486 0.28976" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109237 0.0490974 0.001" pos="0.361177 -0.358223 0.664028" quat="0.838754 -0.455605 -0.0206401 0.297472" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100513 0.0420187 0.001" pos="-0.180749 -0.472233 0.567508" quat="0.208722 0.0663357 -0.0707803 -0.973152" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.124883 0.0422587 0.001" pos="0.372192 -0.364107 0.673972" quat="0.981784 0.168776 0.0426631 0.0761273" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0943224 0.0354935 0.001" pos="-0.0716783 -0.269649 0.523929" quat="0.734494 -0.300273 0.0457496 0.606846" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0655541 0.0238578 0.001" pos="0.235329 -0.627484 0.757369" quat="0.920872 0.0442235 -0.0474305 -0.384434" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0722773 0.023155 0.001" pos="-0.166824 -0.651055 0.371293" quat="0.439477 0.475884 0.172065 -0.742151" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.11537 0.0404735 0.001" pos="-0.1701 -0.385905 0.682005" quat="0.245842 -0.422698 -0.252146 -0.835051" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105502 0.0366291 0.001" pos="-0.176036 -0.533592 0.600707" quat="0.586754 -0.235639 -0.0273225 -0.77424" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.115869 0.0414263 0.001" pos="0.0784795 -0.427153 0.683678" quat="0.294812 0.370305 0.482179 0.737199" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0902051 0.0366612 0.001" pos="-0.0220023 -0.459694 0.823158" quat="0.270271 -0.154086 -0.175711 -0.93399" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0492676 0.0204197 0.001" pos="0.20386 -0.6293 0.759284" quat="0.810315 0.189766 -0.173311 -0.526632" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0959778 0.0358908 0.001" pos="0.0927665 -0.352175 0.756183" quat="0.484152 -0.46227 0.085918 -0.737917" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0540491 0.0236772 0.001" pos="0.222942 -0.738931 0.531333" quat="0.861543 0.150593 0.314952 -0.368606" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117664 0.0414704 0.001" pos="0.361747 -0.361801 0.664505" quat="0.992179 0.040757 0.0496958 0.107002" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0640757 0.019358 0.001" pos="0.0441135 -0.214992 0.70873" quat="0.339226 -0.0367963 -0.393078 0.853851" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.095327 0.0338612 0.001" pos="-0.0442093 -0.346255 0.654999" quat="0.841704 0.101049 -0.477246 0.231431" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0704244 0.0273379 0.001" pos="0.306502 -0.414683 0.638952" quat="0.947753 0.318044 -0.0238876 0.00652733" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0518149 0.0229237 0.001" pos="0.179126 -0.625931 0.595402" quat="0.820554 0.0407858 0.0162594 -0.569879" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0794602 0.0334173 0.001" pos="0.123269 -0.576515 0.723477" quat="0.179448 0.527319 -0.243278 0.794071" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0622108 0.0190507 0.001" pos="0.073353 -0.434336 0.867063" quat="0.774344 0.578895 -0.234948 0.100362" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0660115 0.0218781 0.001" pos="0.167896 -0.550345 0.834097" quat="0.68598 0.351775 -0.154297 0.617962" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0847149 0.0313336 0.001" pos="-0.187687 -0.377653 0.605768" quat="0.130471 -0.194864 -0.472935 0.849316" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0755311 0.0326672 0.001" pos="0.0931532 -0.476011 0.70746" quat="0.281958 0.250166 0.0193599 0.926036" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.063288 0.0197099 0.001" pos="-0.0637055 -0.479909 0.648625" quat="0.80778 -0.0137041 -0.355056 -0.47036" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0846047 0.0350243 0.001" pos="0.096171 -0.451557 0.678144" quat="0.455837 0.117311 -0.0655625 0.879859" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.121338 0.0372846 0.001" pos="0.137307 -0.615416 0.751188" quat="0.496143 -0.434994 -0.274794 -0.699364" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0923413 0.0301183 0.001" pos="-0.1089 -0.312134 0.64017" quat="0.649389 0.178604 0.103034 0.731969" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121914 0.0473749 0.001" pos="-0.244495 -0.437606 0.581943" quat="0.0559554 -0.257987 0.165848 -0.950161" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0777163 0.0248758 0.001" pos="0.183697 -0.65445 0.702042" quat="0.732001 -0.201176 0.100173 -0.643171" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.123241 0.0464965 0.001" pos="-0.217699 -0.437766 0.628578" quat="0.22863 0.0545141 -0.653876 -0.719168" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.041614 0.0183587 0.001" pos="0.298671 -0.461245 0.69144" quat="0.858504 -0.366387 0.116468 -0.339363" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0836262 0.0259643 0.001" pos="-0.0304491 -0.504221 0.609531" quat="0.782496 -0.259365 -0.0926405 -0.558433" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0476386 0.0178178 0.001" pos="0.0543765 -0.291941 0.718759" quat="0.274745 -0.286958 -0.0518259 -0.916234" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0660814 0.0259251 0.001" pos="0.218337 -0.610606 0.659722" quat="0.731503 0.521334 -0.3282 -0.292233" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0607717 0.0214849 0.001" pos="-0.067766 -0.431095 0.639458" quat="0.743312 -0.074149 -0.595466 -0.295651" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109381 0.0398122 0.001" pos="-0.0432518 -0.270453 0.595198" quat="0.813703 0.195907 0.129608 0.531705" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.101013 0.0414779 0.001" pos="0.0940305 -0.494789 0.827598" quat="0.911397 0.113284 -0.190206 -0.346905" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.117069 0.0367466 0.001" pos="0.154912 -0.460917 0.69209" quat="0.447651 0.54862 0.179552 0.682925" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0778764 0.0338602 0.001" pos="0.0454688 -0.307199 0.759166" quat="0.404528 -0.221345 -0.261202 -0.84802" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0666029 0.0238185 0.001" pos="0.161743 -0.803339 0.568895" quat="0.613166 0.0284599 -0.207285 -0.761742" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0895068 0.0389048 0.001" pos="0.150358 -0.568591 0.725389" quat="0.00967253 -0.656902 0.00355625 -0.753906" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0938127 0.0294042 0.001" pos="0.0750575 -0.497594 0.731785" quat="-0.0150502 0.344731 0.391394 0.853079" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0809797 0.0354551 0.001" pos="0.021923 -0.529154 0.823207" quat="0.584328 0.0357073 0.000125184 -0.810732" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.106062 0.0334762 0.001" pos="0.103017 -0.398928 0.897743" quat="0.944106 0.091864 -0.282446 0.142997" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0612252 0.0185612 0.001" pos="-0.19931 -0.479957 0.468005" quat="0.374352 0.0140452 0.100453 0.921723" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0848731 0.0378016 0.001" pos="0.223729 -0.593735 0.552051" quat="0.94146 -0.122901 0.299844 -0.092961" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0943958 0.0325134 0.001" pos="-0.149309 -0.458364 0.639273" quat="0.297167 -0.322788 0.0300627 -0.898107" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0615955 0.0257938 0.001" pos="0.166257 -0.545746 0.813232" quat="0.759248 -0.0413613 -0.451197 0.467175" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0993473 -0.310282 0.3" quat="0.965266 0 0 -0.261268" material="board"/>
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
    <body name="avocado" pos="0.0106527 -0.350282 0.584734" quat="0.997466 -0.0655945 -0.0275412 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188248 0.0188248 0.0247051" pos="0 0 -0.00761543" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0131285 0.0131285 0.0223057" pos="0 0 0.0100148" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0303205 -0.00198685 1.75102e-06 0.0514767" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00198685 1.75102e-06 0.0514767 -0.00794741 7.00408e-06 0.0726329" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00794741 7.00408e-06 0.0726329 -0.0178817 1.57592e-05 0.0937891" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0113733 -0.0137585 0.606792" xyaxes="-0.999279 0.0379728 0 -0.00360536 -0.0948776 0.995482" fovy="69.4"/>
  </worldbody>
</mujoco>
