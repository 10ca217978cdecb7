<mujoco model="hard-v1-192">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.26887" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.26887 0.095477 -0.521284 0.487357" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.095477 -0.521284 0.487357 0.133685 -0.425535 0.598171" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.133685 -0.425535 0.598171 0.125677 -0.374002 0.69952" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.133685 -0.425535 0.598171 0.142427 -0.389883 0.684048" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.133685 -0.425535 0.598171 0.153348 -0.403752 0.694489" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.095477 -0.521284 0.487357 0.164404 -0.425873 0.618571" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.164404 -0.425873 0.618571 0.265051 -0.386476 0.688147" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.164404 -0.425873 0.618571 0.179304 -0.364017 0.738487" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.164404 -0.425873 0.618571 0.181548 -0.342548 0.698424" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.26887 0.0287456 -0.48942 0.434041" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0287456 -0.48942 0.434041 0.0480263 -0.413219 0.508831" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0480263 -0.413219 0.508831 0.0336737 -0.366277 0.57547" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0480263 -0.413219 0.508831 0.0258038 -0.372112 0.565211" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0287456 -0.48942 0.434041 -0.00875066 -0.464271 0.537738" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.00875066 -0.464271 0.537738 -0.0469903 -0.405999 0.576083" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.00875066 -0.464271 0.537738 -0.0697888 -0.451258 0.601907" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.00875066 -0.464271 0.537738 -0.000804316 -0.409518 0.589977" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0287456 -0.48942 0.434041 0.103921 -0.454109 0.499684" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.103921 -0.454109 0.499684 0.167635 -0.443054 0.54642" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.103921 -0.454109 0.499684 0.135119 -0.43569 0.566977" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.103921 -0.454109 0.499684 0.141815 -0.397483 0.52899" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.26887 -0.0337275 -0.501669 0.451193" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0337275 -0.501669 0.451193 -0.0568692 -0.530024 0.588001" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0568692 -0.530024 0.588001 -0.09027 -0.561206 0.664231" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0568692 -0.530024 0.588001 -0.121744 -0.536761 0.673437" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0337275 -0.501669 0.451193 -0.0995997 -0.524078 0.572492" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0995997 -0.524078 0.572492 -0.111932 -0.550116 0.675114" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0995997 -0.524078 0.572492 -0.104345 -0.526172 0.6609" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0337275 -0.501669 0.451193 -0.00274907 -0.458982 0.585463" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.00274907 -0.458982 0.585463 0.0550246 -0.449017 0.666652" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.00274907 -0.458982 0.585463 0.019188 -0.384989 0.644186" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.26887 -0.0859925 -0.62829 0.518516" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0859925 -0.62829 0.518516 -0.211328 -0.631443 0.663732" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.211328 -0.631443 0.663732 -0.299685 -0.678907 0.778927" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.211328 -0.631443 0.663732 -0.326776 -0.687327 0.747277" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0859925 -0.62829 0.518516 -0.109318 -0.682344 0.71275" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.109318 -0.682344 0.71275 -0.13661 -0.645608 0.850688" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.109318 -0.682344 0.71275 -0.0599273 -0.709427 0.847978" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.26887 0.0581193 -0.63968 0.462101" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0581193 -0.63968 0.462101 0.0447911 -0.78695 0.561754" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0447911 -0.78695 0.561754 0.0176998 -0.888316 0.611766" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0447911 -0.78695 0.561754 0.013586 -0.863683 0.66307" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0447911 -0.78695 0.561754 0.0872444 -0.871524 0.652465" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.0581193 -0.63968 0.462101 0.191978 -0.684849 0.569219" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.191978 -0.684849 0.569219 0.26142 -0.758234 0.641703" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.191978 -0.684849 0.569219 0.25691 -0.723177 0.686934" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.128732 -0.39366 0.660858 0.0042944 -0.396263 0.652349" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.067956 0.021782 0.001" pos="0.109329 -0.313162 0.645931" quat="0.47346 -0.400955 -0.352883 0.700389" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0767285 0.0252042 0.001" pos="-0.00884385 -0.594422 0.670733" quat="0.926212 0.00537737 -0.251673 -0.280647" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.072728 0.0248804 0.001" pos="0.168965 -0.894575 0.630406" quat="0.982663 0.0115346 0.12636 -0.13518" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0563785 0.0177026 0.001" pos="-0.0877085 -0.596107 0.866599" quat="0.893262 -0.211277 -0.205117 0.339666" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0559182 0.0207848 0.001" pos="0.168414 -0.457075 0.68236" quat="0.777942 -0.329198 -0.150563 -0.513581" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0911727 0.0323011 0.001" pos="-0.218865 -0.515981 0.635909" quat="0.122308 -0.166336 0.125233 0.970407" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0568328 0.0228144 0.001" pos="0.0846931 -0.418154 0.734509" quat="0.311502 -0.337015 0.0122642 -0.88839" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0825338 0.0252731 0.001" pos="0.0773973 -0.324141 0.665045" quat="0.416991 0.0616159 0.106419 0.900554" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0414165 0.0182852 0.001" pos="0.209611 -0.338103 0.693894" quat="0.896964 -0.0340001 0.0914022 0.431213" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0871357 0.033476 0.001" pos="0.243563 -0.294035 0.694754" quat="0.665704 0.218086 0.0839766 0.708678" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0568777 0.0209682 0.001" pos="-0.0353591 -0.338323 0.647838" quat="0.347202 0.00272978 -0.0658134 0.935474" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107858 0.0480461 0.001" pos="0.0194153 -0.791367 0.704463" quat="0.275931 0.516789 -0.24153 0.773598" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0875074 0.0380395 0.001" pos="0.121952 -0.321967 0.60288" quat="0.940324 0.215373 -0.0850753 0.249334" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0456946 0.0186241 0.001" pos="0.0539978 -0.828176 0.684259" quat="0.866717 0.0923885 -0.456497 0.178541" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0996011 0.038792 0.001" pos="0.0762445 -0.810751 0.736903" quat="0.576956 0.408319 -0.403666 0.580906" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0988304 0.0340919 0.001" pos="0.0893401 -0.449845 0.776232" quat="0.367348 -0.453259 0.0799657 -0.808218" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0908836 0.0274106 0.001" pos="0.216645 -0.385844 0.527791" quat="0.95073 -0.0992748 0.100566 0.275941" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118975 0.047792 0.001" pos="-0.114957 -0.432112 0.733502" quat="0.678815 0.154545 -0.214517 0.685062" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0436518 0.015 0.001" pos="-0.327294 -0.63327 0.80332" quat="0.504613 0.100024 -0.249471 0.820442" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.052162 0.0198859 0.001" pos="-0.196616 -0.657429 0.820476" quat="0.0271917 -0.0300967 -0.257385 -0.965457" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0686112 0.0278902 0.001" pos="0.00193191 -0.833112 0.650584" quat="0.125895 -0.377865 -0.0234325 -0.916962" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0531874 0.01951 0.001" pos="-0.117939 -0.428536 0.5627" quat="0.26516 -0.155854 0.358752 0.881304" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0783599 0.0316956 0.001" pos="-0.064479 -0.480767 0.692227" quat="0.707056 0.216533 -0.326508 0.588709" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0641298 0.0198027 0.001" pos="0.104229 -0.476703 0.611821" quat="0.961424 -0.173352 0.17318 -0.124989" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0705902 0.0260751 0.001" pos="-0.0248389 -0.552414 0.644756" quat="0.965484 -0.139666 -0.122757 -0.182387" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0916286 0.0315035 0.001" pos="-0.0846038 -0.837026 0.668924" quat="0.079685 0.0965326 -0.126297 0.984063" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0421739 0.015 0.001" pos="-0.142058 -0.48599 0.641621" quat="0.346658 -0.187162 -0.66286 0.636722" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113412 0.0412714 0.001" pos="0.00733885 -0.348605 0.721424" quat="0.554252 0.208588 -0.181567 0.785067" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113435 0.0397358 0.001" pos="0.0474534 -0.276957 0.673827" quat="0.440523 -0.00292825 0.180868 0.879328" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.119553 0.05 0.001" pos="-0.395199 -0.69761 0.693052" quat="0.0455447 0.24166 -0.302063 -0.921024" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0751697 0.0308051 0.001" pos="0.0823603 -0.953468 0.615159" quat="0.624341 0.288298 -0.00390336 -0.725994" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0774706 0.0314973 0.001" pos="0.172586 -0.848307 0.660265" quat="0.83502 0.53645 -0.0356886 0.116998" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118892 0.0478403 0.001" pos="-0.393762 -0.755438 0.722186" quat="0.316222 0.220649 0.0265278 -0.922287" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0431058 0.015 0.001" pos="0.00389458 -0.389028 0.700098" quat="0.102643 -0.598218 -0.0776104 -0.790934" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0703336 0.0230924 0.001" pos="0.13083 -0.453245 0.740017" quat="0.642513 -0.138654 -0.36855 -0.657361" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.092809 0.0402487 0.001" pos="0.0697168 -0.44443 0.75173" quat="0.442843 -0.198362 -0.326572 -0.811106" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.122108 0.05 0.001" pos="0.358077 -0.774403 0.617769" quat="0.958463 0.0576999 0.148582 -0.23652" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101189 0.0382393 0.001" pos="0.0147629 -0.864921 0.734413" quat="-0.0754126 -0.457433 0.197208 -0.863815" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0771191 0.0313946 0.001" pos="0.0364823 -0.916783 0.588348" quat="0.52256 0.234673 -0.121905 -0.810555" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0930781 0.0359204 0.001" pos="0.00896359 -0.392842 0.651927" quat="0.7337 0.376455 -0.36366 0.433264" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108876 0.0350209 0.001" pos="-0.22619 -0.558754 0.616042" quat="0.0280411 0.21435 -0.308317 -0.926395" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.090074 0.0309423 0.001" pos="-0.246316 -0.739114 0.846509" quat="0.761378 -0.417447 -0.166134 -0.467377" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0474646 0.0165312 0.001" pos="0.303298 -0.432894 0.690199" quat="0.917917 -0.0827769 -0.0155155 -0.387731" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124585 0.0472132 0.001" pos="0.181509 -0.438241 0.635696" quat="0.795725 -0.302591 -0.480312 -0.211093" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.075966 0.0311322 0.001" pos="-0.152141 -0.63164 0.671673" quat="0.52159 -0.0832535 0.169081 -0.83212" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0417124 0.016413 0.001" pos="0.180945 -0.489253 0.573935" quat="0.700237 -0.388093 -0.0397905 -0.597886" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0414099 0.015 0.001" pos="-0.0893063 -0.661575 0.850705" quat="0.513711 0.273295 -0.149358 0.799439" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0824211 0.0274546 0.001" pos="0.309214 -0.69306 0.574917" quat="0.991337 0.0401602 0.0972342 0.078632" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0494485 0.0187734 0.001" pos="-0.169925 -0.59347 0.838238" quat="0.401953 -0.262779 -0.40553 0.77777" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0495329 0.0182521 0.001" pos="0.101973 -0.423232 0.728336" quat="0.230293 -0.221159 -0.264991 -0.909854" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106007 0.0451293 0.001" pos="-0.107169 -0.86901 0.668764" quat="0.0122502 -0.0298186 0.354184 -0.93462" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0543887 0.0175666 0.001" pos="-0.0908581 -0.513549 0.606973" quat="0.49015 -0.192757 0.105426 -0.843495" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.120447 0.0459876 0.001" pos="-0.00990226 -0.954464 0.638098" quat="0.382079 0.184338 -0.454757 -0.783091" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.054576 0.022254 0.001" pos="0.287867 -0.435177 0.645835" quat="0.683546 0.664703 -0.0845163 -0.289468" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0476205 0.0197194 0.001" pos="0.266446 -0.784824 0.681455" quat="0.75519 -0.0763436 0.122566 -0.639404" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0844621 0.0338061 0.001" pos="0.0652723 -0.426356 0.731412" quat="0.294257 -0.169927 -0.440063 -0.831193" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0804101 0.0300405 0.001" pos="0.0673317 -0.420908 0.732872" quat="0.163086 -0.284477 0.0147832 -0.944594" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0671387 0.0205001 0.001" pos="0.234629 -0.800713 0.702377" quat="0.456409 -0.39505 0.393972 -0.693118" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113156 0.0443436 0.001" pos="-0.394095 -0.597495 0.705061" quat="0.257626 -0.149461 -0.303337 0.905139" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0598977 0.0247023 0.001" pos="-0.103373 -0.485868 0.725226" quat="0.763006 -0.201159 -0.533436 0.304636" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123813 0.0469414 0.001" pos="0.316739 -0.701436 0.755645" quat="0.716069 -0.431861 -0.546634 -0.0439705" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0404654 0.0153602 0.001" pos="0.129065 -0.3729 0.752571" quat="-0.00543064 -0.246756 0.113411 -0.962403" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0467404 0.0153542 0.001" pos="0.262664 -0.784556 0.683552" quat="0.724828 0.145672 -0.0961571 -0.666452" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109883 0.0476228 0.001" pos="0.304239 -0.788223 0.532151" quat="0.884078 0.148122 0.283013 -0.34113" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.059806 0.0247405 0.001" pos="0.10352 -0.359958 0.48364" quat="0.576056 -0.188228 0.103034 0.788742" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0796372 0.0333392 0.001" pos="0.216428 -0.477904 0.555812" quat="0.972152 0.0971025 -0.0158745 -0.212695" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0757865 0.0289866 0.001" pos="-0.0714571 -0.363665 0.625713" quat="0.697582 -0.0647389 -0.24998 0.668354" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119433 0.05 0.001" pos="-0.0339339 -0.566193 0.863688" quat="0.777381 0.512127 0.0740148 0.357668" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0976414 0.0357959 0.001" pos="0.0669976 -0.36099 0.61665" quat="0.274482 0.349683 0.280482 0.850712" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.051437 0.0219862 0.001" pos="-0.139401 -0.590469 0.808737" quat="0.637934 0.117926 0.171433 0.741447" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107708 0.041797 0.001" pos="0.0107087 -0.393168 0.730815" quat="0.108436 -0.132346 -0.291094 -0.941271" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0763515 0.030222 0.001" pos="-0.174862 -0.462453 0.67205" quat="0.40524 0.212241 0.427199 0.779895" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.072469 0.0298469 0.001" pos="0.310615 -0.782594 0.578541" quat="0.920853 0.00310152 0.315635 -0.228901" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101633 0.0400448 0.001" pos="0.163721 -0.807859 0.64364" quat="0.483384 -0.130248 -0.153542 -0.851939" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0833826 0.0371082 0.001" pos="-0.188602 -0.47962 0.680865" quat="0.264409 0.0423449 -0.240093 0.933086" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.116229 0.0427318 0.001" pos="-0.0127683 -0.592279 0.850017" quat="0.673409 0.526515 0.16558 0.491818" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0435462 0.015 0.001" pos="0.113578 -0.363413 0.709281" quat="0.383917 0.113851 -0.0578549 0.914494" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0770447 0.0322735 0.001" pos="0.248798 -0.305073 0.725506" quat="0.928504 -0.124016 0.0293613 0.348768" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0827546 0.0249792 0.001" pos="-0.201222 -0.587081 0.811526" quat="0.353239 -0.113367 -0.18154 0.910721" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0685972 0.024224 0.001" pos="0.124862 -0.293322 0.679231" quat="0.702807 0.0213751 0.18049 0.687771" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0868364 0.0332058 0.001" pos="0.076575 -0.33026 0.536085" quat="0.439648 -0.21396 -0.523337 0.697888" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.121262 0.038291 0.001" pos="0.0534888 -0.990776 0.529375" quat="0.786577 0.112345 0.309769 -0.522225" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0803489 0.0313835 0.001" pos="-0.0791559 -0.400303 0.641592" quat="0.0854857 0.288792 -0.0764108 0.950501" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0668615 0.0218157 0.001" pos="-0.0785432 -0.556415 0.738463" quat="0.81955 0.279435 -0.499763 0.022133" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0514374 0.0189402 0.001" pos="0.0649513 -0.920281 0.645816" quat="0.827865 0.412611 -0.363963 -0.109189" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.118267 0.0433187 0.001" pos="-0.055726 -0.678619 0.624911" quat="0.754057 -0.0554373 0.0681617 -0.650906" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.116606 0.0433782 0.001" pos="0.0589723 -0.30948 0.5467" quat="0.483349 0.0566511 -0.120304 0.865269" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0960438 0.0374748 0.001" pos="-0.0774649 -0.344674 0.600062" quat="0.643972 -0.0165359 -0.0889903 0.759676" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115053 0.044968 0.001" pos="-0.0277402 -0.433325 0.757739" quat="0.153738 0.450396 -0.145036 0.867452" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.081214 0.0353204 0.001" pos="-0.12983 -0.522275 0.588474" quat="0.371566 0.140851 -0.233635 -0.88742" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0937405 0.0355753 0.001" pos="-0.0654465 -0.428406 0.670371" quat="0.160824 -0.42645 -0.203226 -0.866588" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.113667 0.046914 0.001" pos="0.354617 -0.684045 0.631771" quat="0.97752 -0.0686723 -0.0781512 0.183387" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0798263 0.0333749 0.001" pos="0.320159 -0.756759 0.628443" quat="0.945806 -0.151158 0.198488 -0.207856" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0824783 0.0276169 0.001" pos="-0.285096 -0.759793 0.777481" quat="0.724004 -0.270268 -0.0963301 -0.627291" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0925316 0.0375371 0.001" pos="-0.0291708 -0.499271 0.713518" quat="0.908634 0.226546 -0.196207 0.290797" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0607086 0.0236559 0.001" pos="0.0908914 -0.42099 0.747623" quat="0.446726 -0.265895 -0.219804 -0.825483" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0546229 0.0191341 0.001" pos="0.113781 -0.811977 0.667162" quat="0.8731 0.196021 -0.320751 0.310469" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0966424 0.0344474 0.001" pos="0.18317 -0.797059 0.705673" quat="0.435627 -0.221194 -0.0369391 -0.871744" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0848165 0.0365766 0.001" pos="-0.370973 -0.756419 0.69181" quat="0.457755 0.242675 0.143907 -0.843125" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0562793 0.0252502 0.001" pos="-0.274733 -0.723964 0.764479" quat="0.773007 -0.1118 -0.317031 -0.538008" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.101948 -0.325094 0.3" quat="0.971338 0 0 -0.237704" material="board"/>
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
    <body name="avocado" pos="0.00805152 -0.365094 0.555824" quat="0.985647 0.167636 0.0199421 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210626 0.0210626 0.0218332" pos="0 0 -0.00345977" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173626 0.0173626 0.0207432" pos="0 0 0.00454983" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.023293 -0.0008619 0.000272845 0.0492539" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0008619 0.000272845 0.0492539 -0.0034476 0.00109138 0.0752148" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0034476 0.00109138 0.0752148 -0.0077571 0.00245561 0.101176" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.006012 -0.0566578 0.52349" xyaxes="-0.998962 -0.0455489 0 -0.00474404 0.104045 0.994561" fovy="69.4"/>
  </worldbody>
</mujoco>
