<mujoco model="hard-v1-185">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285997" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285997 0.0708947 -0.493746 0.51684" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0708947 -0.493746 0.51684 0.121341 -0.398601 0.611746" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.121341 -0.398601 0.611746 0.157131 -0.366344 0.702113" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.121341 -0.398601 0.611746 0.136442 -0.360032 0.709946" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0708947 -0.493746 0.51684 0.110992 -0.385454 0.647422" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.110992 -0.385454 0.647422 0.137859 -0.341849 0.770494" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.110992 -0.385454 0.647422 0.0928065 -0.307118 0.744747" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.285997 -0.00196161 -0.42713 0.47306" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.00196161 -0.42713 0.47306 -0.059748 -0.332979 0.54244" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.059748 -0.332979 0.54244 -0.0895286 -0.279501 0.626445" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.059748 -0.332979 0.54244 -0.116388 -0.276437 0.574839" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.059748 -0.332979 0.54244 -0.108609 -0.26528 0.559486" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.00196161 -0.42713 0.47306 -0.0910868 -0.363886 0.566814" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0910868 -0.363886 0.566814 -0.100532 -0.307876 0.66458" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0910868 -0.363886 0.566814 -0.150998 -0.292047 0.588668" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0910868 -0.363886 0.566814 -0.126076 -0.265641 0.611672" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.285997 -0.103114 -0.51796 0.448637" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.103114 -0.51796 0.448637 -0.168316 -0.441272 0.527428" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.168316 -0.441272 0.527428 -0.235272 -0.380287 0.549531" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.168316 -0.441272 0.527428 -0.233615 -0.420331 0.585314" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.103114 -0.51796 0.448637 -0.237999 -0.523108 0.494584" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.237999 -0.523108 0.494584 -0.310085 -0.477568 0.545311" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.237999 -0.523108 0.494584 -0.328976 -0.530855 0.498825" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.285997 -0.0273948 -0.597303 0.457851" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0273948 -0.597303 0.457851 -0.0321737 -0.661194 0.597724" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0321737 -0.661194 0.597724 -0.0643432 -0.664998 0.716411" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0321737 -0.661194 0.597724 -0.00377371 -0.69033 0.682811" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0273948 -0.597303 0.457851 -0.0338903 -0.672522 0.595068" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0338903 -0.672522 0.595068 -0.0698105 -0.698208 0.702128" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.0338903 -0.672522 0.595068 0.00786778 -0.742248 0.688582" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.285997 0.0737052 -0.624107 0.473487" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0737052 -0.624107 0.473487 0.150649 -0.621459 0.629696" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.150649 -0.621459 0.629696 0.192443 -0.58884 0.735089" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.150649 -0.621459 0.629696 0.242254 -0.607739 0.713253" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0737052 -0.624107 0.473487 0.172912 -0.652198 0.619834" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.172912 -0.652198 0.619834 0.197896 -0.711334 0.706444" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.172912 -0.652198 0.619834 0.209642 -0.655365 0.730468" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.172912 -0.652198 0.619834 0.235845 -0.634288 0.714468" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0737052 -0.624107 0.473487 0.204633 -0.721141 0.54789" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.204633 -0.721141 0.54789 0.24115 -0.80313 0.658409" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.204633 -0.721141 0.54789 0.304573 -0.743311 0.619485" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0942763 -0.344973 0.599827 0.010506 -0.32995 0.601344" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0440597 0.0156769 0.001" pos="0.223152 -0.634849 0.754616" quat="0.838982 -0.245771 -0.069225 -0.480534" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120116 0.0469291 0.001" pos="-0.383673 -0.552873 0.472255" quat="0.149625 0.174177 -0.137639 -0.963499" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.123637 0.05 0.001" pos="0.0905914 -0.454752 0.800201" quat="0.578412 -0.00882891 -0.553623 -0.599052" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11789 0.05 0.001" pos="-0.21957 -0.33706 0.715437" quat="0.169271 -0.152522 -0.311749 -0.922441" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.123592 0.05 0.001" pos="-0.0135706 -0.828475 0.677566" quat="0.680625 -0.0374826 0.0679227 -0.728513" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.114782 0.0364842 0.001" pos="-0.273693 -0.308653 0.549765" quat="0.0329229 0.161922 -0.198672 -0.966037" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.108579 0.0434159 0.001" pos="0.156103 -0.441249 0.841618" quat="0.551231 -0.519577 0.0877192 -0.646907" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0827429 0.0287175 0.001" pos="0.325523 -0.766327 0.672723" quat="0.97654 -0.067009 -0.165424 0.120474" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.113758 0.0408261 0.001" pos="0.248026 -0.414558 0.701325" quat="0.979285 -0.00802473 -0.135606 -0.150156" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.047352 0.015228 0.001" pos="0.049534 -0.68053 0.652771" quat="0.998252 -0.0530102 0.0253585 0.00623306" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.11898 0.0364825 0.001" pos="-0.0302475 -0.593444 0.771485" quat="0.547733 0.318105 -0.165105 0.756001" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.119755 0.0475934 0.001" pos="0.319545 -0.85813 0.568727" quat="0.91739 0.00870373 0.191832 -0.348597" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0676739 0.028484 0.001" pos="0.301738 -0.800131 0.596873" quat="0.969974 -0.116909 0.129272 -0.169623" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0626354 0.0221245 0.001" pos="0.248423 -0.713951 0.698877" quat="0.888774 -0.17555 0.0708472 -0.417426" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0437455 0.015 0.001" pos="0.0970146 -0.39651 0.726219" quat="0.400322 -0.173672 -0.423963 -0.793622" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0922659 0.034944 0.001" pos="-0.1705 -0.265479 0.48965" quat="0.179165 -0.370819 0.0899807 0.906806" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0873675 0.0284629 0.001" pos="-0.0544176 -0.762727 0.673243" quat="0.66931 -0.122171 -0.023006 -0.732509" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.11825 0.049757 0.001" pos="-0.0222992 -0.604407 0.783979" quat="0.818885 -0.0877841 -0.416355 0.385189" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.06399 0.0252695 0.001" pos="0.272002 -0.534888 0.706385" quat="0.807713 -0.189485 -0.0759303 0.553109" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0448631 0.0173923 0.001" pos="-0.177892 -0.330556 0.608102" quat="0.0804502 -0.244711 -0.0273507 -0.965865" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.112468 0.0407621 0.001" pos="-0.422702 -0.520389 0.505738" quat="0.180795 0.141621 0.0771254 -0.97021" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0745435 0.0283706 0.001" pos="0.276541 -0.746468 0.710874" quat="0.846344 -0.064551 -0.449121 0.278974" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118826 0.0422803 0.001" pos="0.0748352 -0.530832 0.730774" quat="0.302308 0.24608 0.0402159 0.92002" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111385 0.034337 0.001" pos="-0.316575 -0.503589 0.554481" quat="0.334584 -0.0588803 0.367542 -0.865736" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109383 0.0441174 0.001" pos="-0.379564 -0.601586 0.409891" quat="0.476326 0.264122 0.320885 -0.774846" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.102912 0.0355847 0.001" pos="-0.255852 -0.387372 0.44064" quat="0.212683 -0.435795 0.12054 0.866209" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0530297 0.0175668 0.001" pos="0.102056 -0.24463 0.719492" quat="0.750796 -0.0654582 0.192433 0.628482" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.100919 0.0322886 0.001" pos="-0.413676 -0.512497 0.506761" quat="0.0704801 0.219561 -0.401701 -0.886263" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0539115 0.018059 0.001" pos="-0.262955 -0.4367 0.554372" quat="0.724119 0.320726 -0.0293718 0.609856" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0714518 0.0286388 0.001" pos="0.260726 -0.637151 0.732242" quat="0.932038 -0.238259 0.00480818 -0.272975" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0682799 0.03013 0.001" pos="-0.133942 -0.232781 0.537998" quat="0.721948 -0.206163 0.224441 0.62122" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105309 0.0396212 0.001" pos="0.14436 -0.217077 0.692722" quat="0.821017 0.159931 0.261893 0.481421" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.122071 0.04411 0.001" pos="-0.0496909 -0.5344 0.734956" quat="0.634698 0.355126 0.128296 0.674228" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0601965 0.0255413 0.001" pos="-0.107357 -0.215846 0.50337" quat="0.539438 -0.461741 0.0914128 0.698173" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0815215 0.0365015 0.001" pos="-0.193219 -0.341549 0.597212" quat="0.717032 0.210194 -0.079131 0.659865" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0495918 0.0189284 0.001" pos="-0.276858 -0.385584 0.598669" quat="0.108564 -0.407795 -0.13799 -0.896033" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0841441 0.0310212 0.001" pos="-0.314929 -0.442589 0.536449" quat="0.165061 0.196992 0.251008 -0.933244" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.100846 0.0336588 0.001" pos="0.232466 -0.700543 0.76732" quat="0.585545 -0.449401 -0.0165118 -0.674466" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0877579 0.0315036 0.001" pos="0.20157 -0.875891 0.603383" quat="0.550637 0.230196 -0.113906 -0.794251" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105675 0.0375789 0.001" pos="0.248511 -0.392775 0.617162" quat="0.711026 0.701192 0.0356004 -0.0387885" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0673352 0.0212688 0.001" pos="-0.133986 -0.258161 0.522378" quat="0.679183 -0.15537 0.39198 0.600768" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0654309 0.0277369 0.001" pos="-0.281069 -0.429333 0.524912" quat="-0.0460809 0.262936 -0.214366 -0.939568" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.066712 0.0231429 0.001" pos="-0.308482 -0.596851 0.508241" quat="0.511752 0.0483362 -0.223706 -0.828088" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0951579 0.0364914 0.001" pos="0.177152 -0.45471 0.764766" quat="0.675275 -0.367257 -0.0757046 -0.635134" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0927177 0.04022 0.001" pos="0.17364 -0.629448 0.802275" quat="0.0417332 0.457729 -0.0318374 0.887541" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0980297 0.0343696 0.001" pos="-0.0103259 -0.328435 0.713345" quat="0.0598031 0.060549 0.0597951 0.994576" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0665809 0.0236978 0.001" pos="-0.264217 -0.389441 0.61437" quat="0.139744 0.467382 -0.208567 0.847659" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0732215 0.0247274 0.001" pos="0.31097 -0.573983 0.669417" quat="0.935566 -0.119035 0.23572 0.234483" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.078027 0.0317673 0.001" pos="-0.0356753 -0.629495 0.744587" quat="0.445728 0.365052 -0.103775 0.810737" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0922527 0.0370424 0.001" pos="-0.216442 -0.290684 0.671182" quat="-0.0519826 0.427358 0.149998 0.890036" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0576913 0.0241938 0.001" pos="-0.151924 -0.344482 0.695045" quat="0.274286 -0.255369 -0.13918 -0.916615" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.113632 0.0422591 0.001" pos="-0.0715438 -0.217002 0.514777" quat="0.761384 -0.251567 0.191524 0.565974" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0578684 0.0208323 0.001" pos="0.247034 -0.862218 0.62026" quat="0.733455 0.15985 0.119845 -0.649715" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.06072 0.0243785 0.001" pos="-0.0957162 -0.604452 0.666522" quat="0.423294 0.0978757 0.0785868 0.897255" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114742 0.0386451 0.001" pos="0.0464723 -0.662686 0.783846" quat="0.954047 0.129836 -0.266198 0.0455644" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0524119 0.0203214 0.001" pos="-0.263071 -0.42666 0.525119" quat="0.0650718 -0.267796 0.159449 0.947959" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0726806 0.0231631 0.001" pos="-0.191806 -0.308169 0.559017" quat="0.149057 -0.00430766 0.447758 -0.881632" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0641998 0.024696 0.001" pos="0.0735037 -0.302036 0.793861" quat="0.187894 0.241691 0.352438 0.884347" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102735 0.0313842 0.001" pos="-0.20655 -0.314735 0.467658" quat="0.701948 -0.00164104 0.433236 0.565308" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.121336 0.05 0.001" pos="0.0532831 -0.20469 0.671104" quat="0.576866 0.100346 0.469833 0.660617" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120741 0.0461612 0.001" pos="-0.08787 -0.733984 0.77362" quat="0.0922327 -0.411758 -0.149723 -0.894165" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0568213 0.0208432 0.001" pos="-0.0444658 -0.640977 0.706905" quat="0.211528 0.481487 0.225784 0.820029" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.046633 0.0189269 0.001" pos="-0.354054 -0.520019 0.544297" quat="0.031133 0.420618 0.11843 0.898936" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119212 0.05 0.001" pos="0.126273 -0.67437 0.669487" quat="0.97985 -0.194161 0.000641728 0.0468599" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.120097 0.0481945 0.001" pos="0.354899 -0.584961 0.642236" quat="0.904309 0.31485 0.288174 -0.00711001" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0598547 0.0219557 0.001" pos="-0.0782725 -0.688671 0.684235" quat="0.0319557 -0.30114 0.167969 -0.938126" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0967569 0.0333041 0.001" pos="0.1459 -0.231017 0.758606" quat="0.727745 0.079765 0.146014 0.66536" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0834937 0.0269755 0.001" pos="-0.0740157 -0.188261 0.597691" quat="0.751537 -0.0635453 0.102207 0.64862" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.044718 0.0185885 0.001" pos="0.216876 -0.598114 0.735618" quat="0.752059 0.145397 -0.0380475 0.641731" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.047023 0.0181094 0.001" pos="0.127098 -0.642881 0.667549" quat="0.110075 0.293785 -0.0890537 0.945327" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124075 0.0487473 0.001" pos="0.0913853 -0.372447 0.867514" quat="0.653274 -0.261005 -0.458755 -0.54282" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.11539 0.0498355 0.001" pos="-0.355754 -0.414543 0.513308" quat="0.102223 0.165961 -0.200096 -0.960192" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0883668 0.0283053 0.001" pos="0.216219 -0.556162 0.798966" quat="0.578227 0.199303 -0.507963 0.606552" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0953577 0.037097 0.001" pos="0.318467 -0.622272 0.647389" quat="0.9439 0.26917 0.188839 0.0306772" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.092331 0.0294814 0.001" pos="0.271614 -0.535288 0.70148" quat="0.804256 0.180741 0.172356 0.539257" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0532474 0.020521 0.001" pos="-0.0948938 -0.718554 0.68384" quat="0.443451 -0.0797605 0.0891502 -0.88828" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0566227 0.0224899 0.001" pos="0.12383 -0.558598 0.705198" quat="0.365526 0.210528 0.0104471 0.90662" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0500582 0.0183504 0.001" pos="-0.144614 -0.261513 0.652755" quat="0.390668 -0.0926742 0.015388 0.915725" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0894784 0.0322623 0.001" pos="-0.112826 -0.260025 0.704889" quat="0.506539 0.525231 -0.349891 0.587475" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0430669 0.0155149 0.001" pos="0.207366 -0.394323 0.710199" quat="0.93732 0.232361 -0.130011 -0.224805" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0587312 0.0209102 0.001" pos="0.123153 -0.421947 0.740509" quat="0.653044 0.0365241 -0.526184 -0.543443" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0767374 0.0334853 0.001" pos="0.00475299 -0.626217 0.762644" quat="0.934938 -0.04988 -0.280785 0.211098" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0763714 0.0292585 0.001" pos="-0.218731 -0.49644 0.616489" quat="0.498184 -0.385586 -0.0724197 -0.773235" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.114771 0.05 0.001" pos="-0.0675093 -0.345677 0.735882" quat="0.751863 -0.139788 -0.481134 -0.428569" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117247 0.0465356 0.001" pos="0.11928 -0.81759 0.703264" quat="0.450362 -0.00646409 0.038738 -0.891982" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.102331 0.0355297 0.001" pos="-0.249131 -0.292504 0.524355" quat="0.108146 0.264795 0.35599 -0.88964" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.073368 0.0252501 0.001" pos="-0.166993 -0.300993 0.597018" quat="0.011275 -0.00680303 -0.0210838 -0.999691" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0576785 0.025044 0.001" pos="0.20507 -0.518944 0.724513" quat="0.772117 0.00937563 0.0712475 0.631405" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119799 0.0493538 0.001" pos="-0.0634351 -0.207761 0.518425" quat="0.772911 -0.271921 0.151791 0.552836" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0743139 0.0267831 0.001" pos="0.133133 -0.615092 0.794891" quat="0.1057 -0.404885 0.113998 -0.901055" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0644444 0.0264005 0.001" pos="0.180097 -0.515038 0.718067" quat="0.675046 0.103111 0.104682 0.722996" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.121242 0.05 0.001" pos="0.333691 -0.648682 0.629225" quat="0.94883 -0.15064 0.257445 -0.103691" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0951602 0.0304273 0.001" pos="0.272729 -0.898815 0.613884" quat="0.725507 0.342011 -0.00297652 -0.597209" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0419868 0.015 0.001" pos="0.0367176 -0.298419 0.749832" quat="0.0824872 0.0327628 -0.149813 0.984723" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0526596 0.0198023 0.001" pos="-0.109515 -0.31027 0.652087" quat="0.284281 0.625827 -0.174641 0.705" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0896967 0.0307621 0.001" pos="0.124805 -0.670357 0.78996" quat="0.0922684 -0.293818 -0.0545986 -0.94983" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0694807 0.0250079 0.001" pos="-0.0727651 -0.189269 0.568122" quat="0.777485 0.328111 0.151472 0.5147" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0800788 0.0286855 0.001" pos="0.0600155 -0.810427 0.64769" quat="0.743961 0.469848 -0.0109442 -0.475022" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.055844 0.0250099 0.001" pos="-0.178269 -0.290101 0.547478" quat="0.0691144 0.184327 -0.0229554 -0.980163" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.115634 0.0423309 0.001" pos="0.2805 -0.758748 0.62036" quat="0.78881 0.495423 -0.0359745 -0.361996" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0560092 0.0216218 0.001" pos="-0.0882338 -0.211748 0.5865" quat="0.873041 -0.0348264 0.180535 0.451657" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0885299 0.0283665 0.001" pos="0.288823 -0.722032 0.728392" quat="0.883152 -0.320078 0.126825 -0.318604" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0947745 0.0419471 0.001" pos="-0.167125 -0.36404 0.731374" quat="0.10946 -0.42977 0.389663 -0.807143" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0471085 0.0169072 0.001" pos="0.187376 -0.317059 0.746304" quat="0.963741 -0.0316541 0.0453851 0.261039" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.122875 0.0466095 0.001" pos="-0.207683 -0.4409 0.719157" quat="0.766551 -0.0802548 -0.616254 -0.161829" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0745727 0.0255532 0.001" pos="0.169665 -0.850622 0.684057" quat="0.246934 -0.199986 0.174944 -0.931892" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0874697 0.0318136 0.001" pos="0.214151 -0.540098 0.744271" quat="0.570999 0.2833 0.0928214 0.764909" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.118901 0.038733 0.001" pos="0.265877 -0.367036 0.704258" quat="0.9876 -0.144072 -0.062318 -0.00250589" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0422032 0.0156381 0.001" pos="-0.224608 -0.37708 0.547421" quat="0.48896 -0.304372 -0.254106 0.776985" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0978332 0.0324258 0.001" pos="-0.0648211 -0.555183 0.668352" quat="0.636755 -0.0402941 -0.238001 0.732308" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.119048 0.0401014 0.001" pos="0.355704 -0.596296 0.642777" quat="0.91254 -0.300734 0.245946 0.127824" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.101029 0.0424103 0.001" pos="-0.396632 -0.437446 0.486173" quat="0.412098 -0.196543 -0.27174 0.847174" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0752928 0.0300049 0.001" pos="0.143959 -0.299327 0.628173" quat="0.763821 -0.126857 -0.00510748 0.632818" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0538051 0.0199588 0.001" pos="0.131474 -0.722234 0.681818" quat="0.28933 -0.135945 0.0462467 -0.946398" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0413821 0.015 0.001" pos="-0.00737593 -0.646014 0.701467" quat="0.947036 0.0525612 -0.261318 0.17909" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.044763 0.0154609 0.001" pos="-0.221102 -0.322229 0.54923" quat="0.780139 0.099674 0.081444 0.612222" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.060002 0.0211836 0.001" pos="0.263527 -0.700709 0.721692" quat="0.842797 0.132096 -0.209165 -0.47801" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.100869 0.0434471 0.001" pos="-0.247399 -0.335277 0.58597" quat="0.0930456 -0.0347933 0.199064 -0.974939" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.105346 0.0427029 0.001" pos="-0.376681 -0.414866 0.467101" quat="0.182173 -0.436038 -0.24358 0.846967" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0854073 0.0307471 0.001" pos="0.202568 -0.498106 0.701688" quat="0.751798 -0.17784 -0.0833314 0.629467" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.120242 0.0365829 0.001" pos="-0.0848063 -0.535766 0.74473" quat="0.644098 -0.0619755 -0.263708 0.71537" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0806277 0.0301367 0.001" pos="-0.0709632 -0.6668 0.746659" quat="0.152541 0.354152 -0.0494551 0.921337" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122406 0.0468792 0.001" pos="-0.369941 -0.646075 0.453801" quat="0.449635 0.297003 -0.184786 -0.821871" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.052695 0.0228413 0.001" pos="0.246737 -0.663344 0.686174" quat="0.975224 0.00661302 -0.166696 0.145281" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0409074 0.0174759 0.001" pos="-0.0426998 -0.264328 0.573848" quat="0.862014 -0.108635 -0.0528041 0.492283" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0879576 0.0274559 0.001" pos="0.235736 -0.368969 0.70708" quat="0.994465 -0.077937 -0.0686047 -0.0160803" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0564047 0.0190963 0.001" pos="-0.0315421 -0.251993 0.580056" quat="0.885702 -0.0108476 -0.0257343 0.463413" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.123531 0.05 0.001" pos="0.110731 -0.485707 0.686025" quat="0.485448 0.272676 0.262376 0.788129" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.093535 0.0289572 0.001" pos="-0.106139 -0.201939 0.532341" quat="0.751575 -0.00260308 0.438545 0.492753" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0904177 0.0367811 0.001" pos="-0.0612674 -0.181881 0.6034" quat="0.626994 -0.484031 -0.27588 0.544503" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.11254 -0.312748 0.3" quat="0.93593 0 0 -0.352185" material="board"/>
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
    <body name="avocado" pos="-0.00254 -0.352748 0.515757" quat="0.988433 -0.149502 -0.0254868 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189723 0.0189723 0.0254105" pos="0 0 -0.0057165" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144976 0.0144976 0.0236094" pos="0 0 0.00751759" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029127 0.00194611 -0.000379593 0.0486613" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00194611 -0.000379593 0.0486613 0.00778444 -0.00151837 0.0681956" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00778444 -0.00151837 0.0681956 0.017515 -0.00341634 0.08773" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00377859 -0.0463204 0.541587" xyaxes="-0.999992 -0.00404202 0 0.000339507 -0.0839939 0.996466" fovy="69.4"/>
  </worldbody>
</mujoco>
