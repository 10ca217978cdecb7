<mujoco model="hard-v1-049">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285995" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285995 0.024808 -0.619865 0.410919" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.024808 -0.619865 0.410919 0.0753526 -0.637154 0.530836" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0753526 -0.637154 0.530836 0.0826997 -0.628454 0.614091" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0753526 -0.637154 0.530836 0.110385 -0.692998 0.609075" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.024808 -0.619865 0.410919 0.021604 -0.757145 0.423649" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.021604 -0.757145 0.423649 0.0398127 -0.845136 0.460972" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.021604 -0.757145 0.423649 0.0423881 -0.834824 0.388552" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.285995 0.177056 -0.588944 0.542484" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.177056 -0.588944 0.542484 0.217834 -0.545442 0.773392" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="0.217834 -0.545442 0.773392 0.321965 -0.562303 0.924727" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.217834 -0.545442 0.773392 0.325653 -0.545811 0.924111" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.177056 -0.588944 0.542484 0.265406 -0.535109 0.761633" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.265406 -0.535109 0.761633 0.363906 -0.539696 0.888496" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.265406 -0.535109 0.761633 0.378693 -0.505189 0.849237" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.285995 0.0618736 -0.452856 0.476602" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0618736 -0.452856 0.476602 0.126554 -0.345451 0.538834" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.126554 -0.345451 0.538834 0.126529 -0.295109 0.576944" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.126554 -0.345451 0.538834 0.141967 -0.296468 0.546256" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.126554 -0.345451 0.538834 0.146922 -0.299037 0.594548" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0618736 -0.452856 0.476602 0.0493041 -0.369403 0.584234" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0493041 -0.369403 0.584234 0.0327811 -0.325811 0.677547" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0493041 -0.369403 0.584234 0.0303294 -0.291488 0.617827" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0493041 -0.369403 0.584234 0.0573129 -0.291676 0.61083" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0618736 -0.452856 0.476602 0.160278 -0.415402 0.584771" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.160278 -0.415402 0.584771 0.207342 -0.335807 0.658511" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.160278 -0.415402 0.584771 0.206907 -0.429995 0.661359" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.160278 -0.415402 0.584771 0.187847 -0.344535 0.654825" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.285995 -0.042199 -0.467589 0.582665" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.042199 -0.467589 0.582665 -0.0499521 -0.494566 0.763296" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0499521 -0.494566 0.763296 -0.0146624 -0.490743 0.897338" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0499521 -0.494566 0.763296 -0.040101 -0.530731 0.88813" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0499521 -0.494566 0.763296 -0.0616463 -0.447358 0.862597" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.042199 -0.467589 0.582665 -0.00938865 -0.437372 0.776858" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.00938865 -0.437372 0.776858 0.00541677 -0.374181 0.851682" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.00938865 -0.437372 0.776858 -0.0103847 -0.480344 0.926913" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.285995 -0.132327 -0.578874 0.477676" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.132327 -0.578874 0.477676 -0.230112 -0.516716 0.614681" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.230112 -0.516716 0.614681 -0.330726 -0.442184 0.673921" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.230112 -0.516716 0.614681 -0.245033 -0.4861 0.738123" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.132327 -0.578874 0.477676 -0.322697 -0.594206 0.516132" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.322697 -0.594206 0.516132 -0.441392 -0.672063 0.546696" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.322697 -0.594206 0.516132 -0.415547 -0.584838 0.602765" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.322697 -0.594206 0.516132 -0.435228 -0.658487 0.591829" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.132327 -0.578874 0.477676 -0.227142 -0.672219 0.606068" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.227142 -0.672219 0.606068 -0.271154 -0.726352 0.734495" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.227142 -0.672219 0.606068 -0.284912 -0.676242 0.735615" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.227142 -0.672219 0.606068 -0.283023 -0.685006 0.734237" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.0188663 -0.4461 0.720763 0.0154845 -0.349854 0.699982" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0501995 0.0192206 0.001" pos="-0.303797 -0.507422 0.721109" quat="0.114179 -0.0926508 -0.065502 -0.986959" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0445595 0.0198531 0.001" pos="0.397529 -0.51762 0.792602" quat="0.857792 0.42275 0.243047 -0.162491" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.08132 0.0336799 0.001" pos="0.287262 -0.600522 0.993467" quat="0.503056 -0.218282 -0.396136 -0.736453" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117391 0.0413704 0.001" pos="0.343986 -0.438164 0.930971" quat="0.764437 0.267736 0.0356224 0.585392" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0489745 0.0188078 0.001" pos="-0.307977 -0.627806 0.689828" quat="0.400501 -0.0239402 -0.0500533 0.914615" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0657656 0.0205291 0.001" pos="-0.438115 -0.635086 0.662747" quat="0.408805 0.502226 -0.33861 0.682635" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0438389 0.0179735 0.001" pos="-0.00557305 -0.869064 0.483634" quat="0.350991 -0.0343321 -0.532078 -0.769752" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104326 0.0382247 0.001" pos="-0.13704 -0.446317 0.746933" quat="0.930774 0.271678 -0.0823133 0.230379" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.121782 0.0446324 0.001" pos="-0.50051 -0.59295 0.498227" quat="0.143613 -0.208409 0.0568047 0.965771" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0945692 0.0368314 0.001" pos="-0.354091 -0.596841 0.719058" quat="0.385069 0.0704283 0.1803 0.90236" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0885345 0.0380711 0.001" pos="0.418437 -0.546367 0.891295" quat="0.975726 0.126494 0.169596 0.0565313" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0411461 0.015 0.001" pos="-0.0270264 -0.329492 0.841546" quat="0.429029 -0.164366 -0.126429 0.879166" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0497095 0.0191018 0.001" pos="0.296 -0.509868 0.887079" quat="-0.0940522 0.53625 0.51766 0.660014" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0847052 0.0285067 0.001" pos="-0.0818653 -0.553844 0.850493" quat="0.540474 -0.247215 -0.251192 -0.763986" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123465 0.0480952 0.001" pos="-0.141002 -0.461704 0.968917" quat="0.0296719 0.165707 0.234753 0.957367" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.05657 0.0251381 0.001" pos="0.193837 -0.32328 0.577092" quat="0.53174 -0.559618 -0.142809 0.619424" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0432963 0.015 0.001" pos="0.307533 -0.611566 0.952356" quat="0.555093 -0.260938 -0.0565891 -0.787769" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.063649 0.022061 0.001" pos="0.277963 -0.520783 0.892966" quat="0.404887 0.315796 -0.530113 0.674773" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0854958 0.0296273 0.001" pos="-0.376331 -0.535038 0.671946" quat="0.776091 0.140732 -0.456625 0.411546" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.043754 0.015 0.001" pos="0.229957 -0.373016 0.609743" quat="0.974388 -0.197811 0.0335832 0.101546" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0708466 0.030372 0.001" pos="-0.0844755 -0.499102 0.857557" quat="0.150432 -0.206854 0.633555 -0.730199" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.111951 0.0499787 0.001" pos="-0.0230274 -0.215124 0.650155" quat="0.521175 -0.0925908 0.0566062 0.846522" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0760382 0.0253096 0.001" pos="0.404281 -0.418564 0.837865" quat="0.751457 -0.275397 -0.131281 0.585007" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.107208 0.0368769 0.001" pos="0.240202 -0.261683 0.61009" quat="0.904359 0.289911 -0.216132 0.226659" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.114223 0.03905 0.001" pos="-0.189632 -0.72138 0.80346" quat="0.91837 0.0344614 -0.35133 -0.178817" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0866582 0.0334157 0.001" pos="0.384094 -0.628664 0.916732" quat="0.854081 -0.240806 0.163979 -0.430894" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0530277 0.0172488 0.001" pos="0.257006 -0.564439 0.932145" quat="0.0639361 -0.49021 0.169852 -0.8525" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0750026 0.0251876 0.001" pos="-0.186556 -0.422608 0.724803" quat="0.725669 0.530105 0.192972 0.393897" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0524518 0.0222909 0.001" pos="-0.332327 -0.653166 0.690964" quat="0.172824 -0.0533993 0.110533 0.977273" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0793594 0.0243611 0.001" pos="0.276618 -0.368589 0.655097" quat="0.856341 0.387064 0.151 0.306692" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104643 0.0439903 0.001" pos="0.160699 -0.269308 0.574402" quat="0.613696 -0.181064 0.0809141 0.764229" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100045 0.0368109 0.001" pos="0.416695 -0.584323 0.872068" quat="0.969006 0.064707 0.152695 -0.183096" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.040336 0.015 0.001" pos="-0.236372 -0.69387 0.757178" quat="0.933283 -0.0242682 -0.341987 -0.106952" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0426496 0.015 0.001" pos="0.173447 -0.421144 0.707463" quat="0.108839 0.444916 -0.0446386 0.887813" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.053981 0.0233352 0.001" pos="0.23058 -0.338583 0.600468" quat="0.775254 -0.53719 0.0165506 0.331866" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0833299 0.0263404 0.001" pos="-0.336525 -0.488778 0.570957" quat="0.13581 -0.302275 0.301542 0.894012" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.124361 0.0473056 0.001" pos="0.366896 -0.430391 0.86515" quat="0.84815 0.245242 0.160255 0.44138" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0614592 0.0243876 0.001" pos="0.282327 -0.529574 0.982571" quat="0.189828 0.449867 -0.128369 0.863195" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109905 0.0415053 0.001" pos="0.128235 -0.623178 0.70952" quat="0.742818 -0.1561 -0.605618 0.238916" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.123666 0.0462576 0.001" pos="-0.118117 -0.396888 0.921204" quat="0.300337 0.14085 -0.257695 0.907498" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113074 0.0420585 0.001" pos="-0.468962 -0.563324 0.48764" quat="0.162526 -0.237397 0.198874 0.936844" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.109464 0.0436445 0.001" pos="0.0595717 -0.442422 0.839492" quat="0.977736 0.0522466 -0.142804 0.144603" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.074266 0.0282624 0.001" pos="0.394407 -0.457654 0.895061" quat="0.768075 0.3156 0.142139 0.538753" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0756753 0.031642 0.001" pos="-0.318259 -0.474856 0.651988" quat="0.189613 0.013242 -0.0482437 0.980584" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0892088 0.0391433 0.001" pos="0.290959 -0.649784 0.965556" quat="0.613374 0.0449977 -0.431806 -0.659766" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0561775 0.021082 0.001" pos="-0.427499 -0.665583 0.475685" quat="0.306141 0.428534 0.205355 -0.824903" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100887 0.0419379 0.001" pos="-0.0925492 -0.618588 0.828877" quat="0.481739 0.250067 -0.401828 -0.737515" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0602073 0.0191011 0.001" pos="-0.431255 -0.700082 0.601565" quat="0.504207 -0.404943 -0.210995 -0.732992" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0996962 0.0390036 0.001" pos="0.419866 -0.604033 0.863803" quat="0.862873 0.113995 -0.202822 -0.448686" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.123514 0.05 0.001" pos="0.253917 -0.640996 0.975705" quat="0.450946 -0.371418 -0.056945 -0.809601" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.091379 0.0274505 0.001" pos="-0.458753 -0.680439 0.620378" quat="0.397939 -0.372247 0.452384 -0.705993" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0498137 0.0197789 0.001" pos="0.0400522 -0.397784 0.668549" quat="0.683661 -0.123975 -0.395269 -0.600833" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0400043 0.015 0.001" pos="0.342233 -0.568694 0.929906" quat="0.35319 -0.422192 -0.0714879 -0.831806" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0853219 0.0282994 0.001" pos="-0.505575 -0.656509 0.622215" quat="0.0834451 0.416119 0.00472357 0.905461" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.105735 0.0317297 0.001" pos="0.169612 -0.250761 0.623705" quat="0.958622 0.215817 -0.0155867 0.184997" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0842752 0.0282363 0.001" pos="-0.168157 -0.544139 0.745985" quat="0.788744 0.489965 -0.36242 -0.0804268" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.116144 0.0394617 0.001" pos="0.356663 -0.532294 0.969904" quat="0.622287 -0.257215 -0.618084 -0.405674" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0913381 0.0388852 0.001" pos="0.0109713 -0.283378 0.800289" quat="0.717049 -0.132951 0.174006 0.66173" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0600281 0.0204779 0.001" pos="0.0777583 -0.822556 0.506587" quat="0.794644 -0.407852 -0.36045 -0.268837" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0825148 0.0325378 0.001" pos="-0.516427 -0.628348 0.512391" quat="0.204215 -0.166417 0.0174854 0.964519" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0464773 0.0199091 0.001" pos="0.149262 -0.346294 0.699218" quat="-0.193689 0.405182 0.435873 0.779953" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0491967 0.0159896 0.001" pos="-0.428058 -0.672904 0.653373" quat="0.738872 0.0567279 -0.662993 -0.106252" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.119281 0.0366042 0.001" pos="0.0249828 -0.609377 0.921287" quat="0.690035 0.394341 -0.284437 -0.536136" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0976789 0.034862 0.001" pos="0.299498 -0.661425 0.973375" quat="0.596367 -0.211314 -0.08941 -0.76922" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11791 0.0433254 0.001" pos="-0.549806 -0.594189 0.571762" quat="0.25445 -0.064957 0.0507074 0.963569" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.084251 0.0343297 0.001" pos="-0.456096 -0.5795 0.625476" quat="0.38474 0.267247 -0.141525 0.872081" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113018 0.0452478 0.001" pos="0.140565 -0.329925 0.690879" quat="0.712026 -0.218648 -0.601117 -0.289605" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0539669 0.0194972 0.001" pos="0.358858 -0.616935 0.909185" quat="0.861645 0.216808 -0.0216125 -0.458361" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11465 0.035677 0.001" pos="-0.358341 -0.638494 0.743243" quat="0.333226 -0.103337 -0.671986 0.653235" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0879604 0.0394171 0.001" pos="0.372422 -0.535085 0.947077" quat="0.541298 -0.424566 -0.417363 -0.593757" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0580906 0.0238072 0.001" pos="-0.10129 -0.509527 0.836463" quat="0.0125425 -0.289995 0.338322 -0.895144" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0724975 0.0279849 0.001" pos="-0.322559 -0.445594 0.740301" quat="0.225156 0.07927 0.272841 0.931976" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103576 0.0348599 0.001" pos="0.241197 -0.532536 0.908988" quat="0.252157 0.434688 -0.403127 0.764821" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.109628 0.0477988 0.001" pos="-0.309128 -0.396167 0.781223" quat="0.742776 -0.0242132 -0.615357 0.262742" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.116895 0.0450472 0.001" pos="0.23485 -0.261124 0.462281" quat="0.754798 -0.536223 0.184067 0.329946" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106562 0.0408318 0.001" pos="-0.0353005 -0.343043 0.814364" quat="0.766407 -0.0861074 0.0371202 0.635475" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0491532 0.0193998 0.001" pos="-0.384205 -0.697789 0.553617" quat="0.723895 -0.0843174 -0.144021 -0.669421" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0821999 0.0256037 0.001" pos="-0.0551827 -0.407518 0.915026" quat="0.50288 0.245238 0.060047 0.826659" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0897943 0.0335234 0.001" pos="-0.0299481 -0.256844 0.546314" quat="0.352002 -0.26092 0.220739 0.871372" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0911958 0.0402291 0.001" pos="-0.0928235 -0.355003 0.857204" quat="0.225441 0.100568 -0.22079 0.943565" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0726748 0.0273106 0.001" pos="0.350508 -0.552064 0.813506" quat="0.857167 0.480865 0.139242 -0.121013" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.049268 0.0209705 0.001" pos="0.330512 -0.466916 0.777325" quat="0.822649 -0.105326 0.0803696 0.552897" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0570727 0.0199162 0.001" pos="0.33922 -0.5898 0.85073" quat="0.917049 0.196943 0.0458929 -0.343699" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0566029 0.022243 0.001" pos="0.16375 -0.313744 0.595184" quat="0.60876 -0.0575897 0.194959 0.766867" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120121 0.05 0.001" pos="-0.265871 -0.616315 0.743936" quat="0.464368 -0.42585 0.184004 -0.754425" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114941 0.0398436 0.001" pos="-0.285549 -0.605385 0.745431" quat="0.548655 -0.140588 -0.197721 -0.800074" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0573814 0.020946 0.001" pos="0.338305 -0.605523 0.882302" quat="0.563142 -0.430834 0.185674 -0.680278" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.105094 0.0358148 0.001" pos="0.33229 -0.660836 0.848638" quat="0.797491 -0.310078 0.232344 -0.462467" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0599408 0.0208599 0.001" pos="0.304324 -0.499339 0.905045" quat="0.436146 0.355469 -0.240889 0.790816" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0556937 0.0210376 0.001" pos="0.0926987 -0.299723 0.640293" quat="0.927733 0.078446 -0.0318806 0.363514" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.105713 0.0358992 0.001" pos="0.161014 -0.24484 0.577162" quat="0.847887 0.461268 0.22678 0.129958" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.053721 0.0181384 0.001" pos="0.063836 -0.403376 0.852537" quat="0.903973 -0.378497 -0.149955 -0.130713" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0677133 0.0227671 0.001" pos="-0.256439 -0.65262 0.758473" quat="0.529251 0.49023 -0.0102712 0.692432" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.064199 0.0264544 0.001" pos="-0.193717 -0.748139 0.710656" quat="0.863555 -0.360592 -0.0631719 -0.346778" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0540191 0.0196382 0.001" pos="-0.218471 -0.689504 0.752109" quat="0.87281 0.19909 -0.352104 0.273108" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0592142 0.0262314 0.001" pos="-0.431508 -0.732586 0.590023" quat="0.693372 -0.21047 0.216185 -0.654371" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0827807 0.0264905 0.001" pos="-0.0233529 -0.882194 0.407059" quat="0.442571 0.120696 0.234323 -0.857121" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0986823 0.0364398 0.001" pos="0.334213 -0.636911 0.923991" quat="0.609928 -0.259802 -0.0872837 -0.743554" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0548964 0.0194059 0.001" pos="-0.499108 -0.64312 0.573468" quat="0.221845 0.194731 -0.0248855 0.955115" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0816792 0.0333602 0.001" pos="-0.207206 -0.79461 0.758958" quat="0.76142 -0.500961 0.096918 -0.399856" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.121257 0.0401428 0.001" pos="-0.399219 -0.784205 0.518399" quat="0.726873 -0.0249457 0.121475 -0.675483" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0648099 0.0269956 0.001" pos="0.114331 -0.260341 0.508751" quat="0.605774 -0.237749 0.187257 0.735832" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0892714 0.0291831 0.001" pos="-0.023501 -0.883786 0.33016" quat="0.413764 0.142853 0.4361 -0.786263" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.04154 0.015 0.001" pos="0.31292 -0.571714 0.889907" quat="0.349561 -0.443891 0.0165917 -0.824919" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0426435 0.0191233 0.001" pos="0.360594 -0.475961 0.786904" quat="0.864861 -0.136329 0.175491 0.450147" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0645211 0.022922 0.001" pos="0.0711058 -0.412876 0.851391" quat="0.849073 0.481485 -0.214558 0.0348068" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.076062 0.0291366 0.001" pos="0.167503 -0.654508 0.618377" quat="0.948939 0.26722 -0.129505 -0.106477" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0766376 0.0255556 0.001" pos="0.00479169 -0.587173 0.634807" quat="0.105118 0.257178 0.570343 0.772993" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.107884 0.0366022 0.001" pos="0.23774 -0.64315 0.943456" quat="0.510537 -0.221889 -0.237649 -0.796015" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0500739 0.0155788 0.001" pos="-0.293971 -0.449502 0.721793" quat="0.329497 0.0229859 0.0726513 0.941077" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.101697 0.0339675 0.001" pos="0.229437 -0.262742 0.476758" quat="0.848041 0.394457 0.353831 0.00581776" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0565498 0.0194958 0.001" pos="0.147341 -0.444359 0.689259" quat="0.298016 -0.316968 -0.3565 -0.826817" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0424893 0.015 0.001" pos="0.15258 -0.673358 0.569433" quat="0.997438 -0.0244656 0.0587385 -0.0326752" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0902991 0.0305954 0.001" pos="0.118973 -0.259087 0.540454" quat="0.86649 -0.230606 0.244522 0.369086" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.114968 0.0441254 0.001" pos="-0.13768 -0.527455 0.926707" quat="0.280566 -0.354152 0.133069 -0.882129" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0640837 0.02103 0.001" pos="0.288044 -0.514641 0.986306" quat="0.436167 0.26829 -0.452442 0.73012" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0539448 0.0223175 0.001" pos="0.0477479 -0.507555 0.9014" quat="0.697508 -0.658395 0.149195 -0.240291" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0571283 0.020483 0.001" pos="0.269267 -0.5803 0.962661" quat="-0.0096683 -0.473504 0.310947 -0.824022" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0838297 0.0298725 0.001" pos="0.232933 -0.303453 0.55487" quat="0.986466 0.118538 0.0699599 0.0891059" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.117034 0.05 0.001" pos="-0.0808435 -0.260042 0.663516" quat="0.263497 -0.0168681 0.140559 0.954216" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0951266 0.033313 0.001" pos="0.310746 -0.330047 0.629052" quat="0.957287 0.262046 0.120218 0.0219474" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0826598 0.0354833 0.001" pos="0.375919 -0.448979 0.922608" quat="0.749312 -0.0057532 -0.237823 0.618011" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0435116 0.0153634 0.001" pos="-0.278934 -0.443501 0.721522" quat="0.431302 -0.0937562 -0.160236 0.882901" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0924493 0.0375206 0.001" pos="0.278276 -0.371434 0.609052" quat="0.866763 0.493749 0.0537655 0.0452129" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0771998 0.0241324 0.001" pos="0.162902 -0.666298 0.591844" quat="0.955638 0.203182 -0.140214 -0.160667" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.104448 0.0444207 0.001" pos="0.106617 -0.256966 0.655868" quat="0.325098 0.233 0.525001 0.751263" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0664634 0.0275216 0.001" pos="0.350956 -0.478438 0.746375" quat="0.867745 0.247568 0.362351 0.233302" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.048334 0.0202177 0.001" pos="-0.332438 -0.712364 0.719913" quat="0.306321 0.0289002 0.0948067 -0.946754" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0688024 0.0299829 0.001" pos="-0.480692 -0.627952 0.572796" quat="0.203077 0.260966 -0.284783 -0.899753" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.054535 0.0222747 0.001" pos="0.0996503 -0.249124 0.59595" quat="0.401533 -0.0630997 -0.200127 0.891481" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.113964 0.0449036 0.001" pos="-0.344868 -0.796442 0.65957" quat="0.396065 0.00844775 0.292935 -0.870201" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0600177 0.0235512 0.001" pos="-0.443317 -0.731255 0.592742" quat="0.582623 -0.384345 -0.0557802 -0.713946" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0582701 0.0192911 0.001" pos="0.126702 -0.284862 0.601274" quat="0.552075 0.395823 -0.24013 0.693451" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.102989 0.046301 0.001" pos="0.129518 -0.251834 0.681728" quat="0.38257 0.171479 0.123248 0.89947" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0782317 0.0284034 0.001" pos="0.0212848 -0.567631 0.796787" quat="0.931454 0.0033176 0.00211251 -0.363838" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.1143 0.040946 0.001" pos="-0.392246 -0.60575 0.723324" quat="0.235016 -0.166562 -0.424785 0.858244" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.108205 0.0326009 0.001" pos="-0.365535 -0.748828 0.511863" quat="0.694189 -0.217665 0.29459 -0.61963" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0674438 0.0291521 0.001" pos="0.349319 -0.606766 0.87" quat="0.880792 0.230125 -0.0292338 -0.412788" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0838273 0.0317339 0.001" pos="0.331616 -0.452245 0.91226" quat="0.793307 0.0818426 -0.0489315 0.601308" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0721871 0.0302761 0.001" pos="-0.46201 -0.711898 0.533106" quat="0.509008 0.16143 0.334365 -0.776563" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.124929 0.0425703 0.001" pos="0.410846 -0.661374 0.856759" quat="0.858782 0.0501704 -0.00615785 -0.509841" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0836869 0.0285906 0.001" pos="-0.153437 -0.459319 0.737956" quat="0.954451 0.188182 -0.11251 0.202366" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0966138 0.0320633 0.001" pos="0.161754 -0.245235 0.611449" quat="0.595939 -0.16916 0.102363 0.778308" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.108946 0.0422927 0.001" pos="0.26681 -0.299317 0.583346" quat="0.99921 -0.0209203 0.00283149 0.033657" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.107384 0.0444733 0.001" pos="-0.313525 -0.629823 0.789921" quat="0.543682 0.126609 -0.32024 0.765393" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0469501 0.0201703 0.001" pos="0.288391 -0.592648 0.931363" quat="0.584575 -0.17529 -0.293675 -0.735731" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0439124 0.0187954 0.001" pos="0.41302 -0.512171 0.871148" quat="0.956909 0.0340478 0.16234 0.238352" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0651169 0.0265872 0.001" pos="0.218007 -0.534919 0.900363" quat="0.00867221 0.482345 0.122472 0.867334" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.114369 0.0480028 0.001" pos="0.082992 -0.246043 0.455107" quat="0.472645 -0.297885 0.196731 0.80571" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0598947 0.0227259 0.001" pos="0.0300011 -0.524363 0.854916" quat="0.987668 0.127424 -0.0842679 -0.0342574" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.103395 0.0312802 0.001" pos="-0.354091 -0.522362 0.748006" quat="0.171503 -0.0443882 -0.398668 -0.899822" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0509702 0.0162515 0.001" pos="0.397648 -0.481534 0.792035" quat="0.910289 -0.125206 0.265708 0.291714" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0415648 0.0186491 0.001" pos="0.34328 -0.499025 0.916395" quat="0.532769 0.314496 -0.167034 0.76769" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0766814 0.0259706 0.001" pos="0.387778 -0.623212 0.875172" quat="0.792632 0.265029 -0.191415 -0.51464" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0926058 0.036007 0.001" pos="0.418805 -0.59126 0.899852" quat="0.827364 -0.0430247 -0.258426 -0.496824" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0847804 0.0311072 0.001" pos="-0.464742 -0.515998 0.557593" quat="0.423249 0.0666289 0.499272 0.753093" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.108084 0.0436135 0.001" pos="0.268611 -0.507907 1.02139" quat="0.0713732 0.527418 0.312493 0.786819" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.107473 0.0467759 0.001" pos="-0.0107662 -0.217704 0.529133" quat="0.288759 -0.498842 -0.137574 0.805511" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0763042 0.0265265 0.001" pos="0.128171 -0.642515 0.683046" quat="0.725958 0.265302 -0.369474 0.515838" material="leaf"/>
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
    <body name="avocado" pos="-0.00773975 -0.359471 0.590052" quat="0.990537 -0.00913882 0.13694 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021062 0.021062 0.0264685" pos="0 0 -0.00502333" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167473 0.0167473 0.0248858" pos="0 0 0.00660602" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294918 -0.000832635 0.000840763 0.0570825" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000832635 0.000840763 0.0570825 -0.00333054 0.00336305 0.0846731" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00333054 0.00336305 0.0846731 -0.00749371 0.00756687 0.112264" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00408962 -0.0192044 0.547156" xyaxes="-0.999942 0.0107266 0 0.00134157 0.125062 0.992148" fovy="69.4"/>
  </worldbody>
</mujoco>
