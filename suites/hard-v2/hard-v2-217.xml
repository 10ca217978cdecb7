<mujoco model="hard-v2-217">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.245893" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.245893 0.101915 -0.476916 0.413303" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.101915 -0.476916 0.413303 0.227446 -0.433825 0.470687" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.227446 -0.433825 0.470687 0.281728 -0.379886 0.534985" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.227446 -0.433825 0.470687 0.274586 -0.38552 0.544836" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.101915 -0.476916 0.413303 0.113255 -0.389257 0.519215" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.113255 -0.389257 0.519215 0.156474 -0.342991 0.574976" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.113255 -0.389257 0.519215 0.0867718 -0.311386 0.568684" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.113255 -0.389257 0.519215 0.150909 -0.352637 0.601362" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.245893 -0.0372004 -0.462255 0.420213" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0372004 -0.462255 0.420213 -0.1186 -0.441525 0.523021" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.1186 -0.441525 0.523021 -0.190929 -0.408034 0.56404" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.1186 -0.441525 0.523021 -0.191674 -0.438261 0.568934" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.1186 -0.441525 0.523021 -0.171712 -0.371724 0.566576" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0372004 -0.462255 0.420213 -0.025455 -0.37904 0.49635" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.025455 -0.37904 0.49635 -0.0442082 -0.307889 0.524184" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.025455 -0.37904 0.49635 -0.0090156 -0.337988 0.558936" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.025455 -0.37904 0.49635 -0.0651308 -0.311023 0.541219" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.245893 -0.0322666 -0.540045 0.390365" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0322666 -0.540045 0.390365 -0.114186 -0.495928 0.467077" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.114186 -0.495928 0.467077 -0.152517 -0.435898 0.529075" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.114186 -0.495928 0.467077 -0.19131 -0.45455 0.482415" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.114186 -0.495928 0.467077 -0.129268 -0.44741 0.529598" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0322666 -0.540045 0.390365 -0.0699749 -0.60831 0.444281" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0699749 -0.60831 0.444281 -0.101985 -0.660063 0.460865" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0699749 -0.60831 0.444281 -0.11699 -0.646486 0.457627" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.245893 0.0393515 -0.567592 0.394153" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0393515 -0.567592 0.394153 0.0891067 -0.648072 0.450189" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0891067 -0.648072 0.450189 0.110128 -0.717635 0.476552" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0891067 -0.648072 0.450189 0.158558 -0.660362 0.49878" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0891067 -0.648072 0.450189 0.108207 -0.71139 0.480465" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0393515 -0.567592 0.394153 0.123405 -0.644624 0.438507" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.123405 -0.644624 0.438507 0.203398 -0.656634 0.454368" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.123405 -0.644624 0.438507 0.200829 -0.672384 0.435778" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0393515 -0.567592 0.394153 0.0429101 -0.540418 0.491864" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0429101 -0.540418 0.491864 0.0381073 -0.486121 0.53651" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0429101 -0.540418 0.491864 0.0794948 -0.521401 0.545363" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0429101 -0.540418 0.491864 0.0530656 -0.476629 0.539366" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="0.01 -0.5 0.245893 0.015087 -0.356529 0.617184" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112475 0.0423205 0.001" pos="-0.107183 -0.259307 0.579483" quat="0.329534 -0.0797437 -0.445124 0.828802" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0803983 0.0322563 0.001" pos="-0.174522 -0.674743 0.402181" quat="-0.0342778 0.3343 -0.353011 -0.873185" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0535161 0.0204204 0.001" pos="-0.107316 -0.427868 0.57384" quat="0.684474 0.568454 -0.250841 0.381358" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0585748 0.0210558 0.001" pos="0.176092 -0.714159 0.46542" quat="0.820954 0.025742 -0.19529 -0.535942" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.120532 0.0478742 0.001" pos="0.259387 -0.711867 0.564746" quat="0.315316 -0.779185 0.0429835 -0.539999" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0405736 0.015 0.001" pos="0.144234 -0.290353 0.564543" quat="0.626086 0.0780144 0.225556 0.74233" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0599081 0.0197443 0.001" pos="-0.184879 -0.33453 0.507196" quat="0.483061 -0.343118 0.155452 0.790416" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0488621 0.015 0.001" pos="0.223927 -0.642546 0.505855" quat="0.842417 -0.20479 -0.498351 -0.00641253" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0957965 0.0374635 0.001" pos="-0.277917 -0.415643 0.495843" quat="-0.0930121 0.314307 -0.366893 -0.870603" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0949923 0.036784 0.001" pos="-0.166709 -0.316431 0.511938" quat="0.00645146 -0.105109 -0.148728 0.983255" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0427908 0.0171018 0.001" pos="0.300379 -0.349436 0.510861" quat="0.767302 -0.423365 0.0258093 0.480982" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0722709 0.0319996 0.001" pos="-0.0441156 -0.23585 0.502908" quat="0.740734 -0.263213 0.0745766 0.613572" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108302 0.0355998 0.001" pos="-0.0308479 -0.405424 0.495883" quat="0.406917 0.0659707 0.444841 0.795099" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123089 0.0491072 0.001" pos="0.341611 -0.28116 0.484131" quat="0.763555 -0.399591 0.0226683 0.506752" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.115714 0.0403649 0.001" pos="0.271242 -0.402541 0.612123" quat="0.962827 -0.182357 -0.00502428 -0.199212" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.117698 0.0415856 0.001" pos="-0.284218 -0.510439 0.507009" quat="0.31741 0.224829 0.0853657 -0.917287" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0800956 0.0282637 0.001" pos="-0.0921965 -0.373892 0.50503" quat="0.865097 0.00645997 0.0213946 0.501106" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0799621 0.0317736 0.001" pos="0.15627 -0.345213 0.608613" quat="0.825245 0.282941 -0.391914 0.292093" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.073546 0.0251622 0.001" pos="0.103316 -0.284406 0.610243" quat="0.343916 0.312061 0.153067 0.872302" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0553346 0.0189267 0.001" pos="-0.209906 -0.46078 0.538229" quat="-0.0739068 0.479155 0.187962 0.854177" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.106281 0.0340861 0.001" pos="0.194659 -0.522769 0.50736" quat="0.940059 0.301786 0.149347 -0.0539446" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0842759 0.0298201 0.001" pos="0.210698 -0.34048 0.606035" quat="0.0635371 0.417362 0.421329 0.802655" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.101861 0.0408998 0.001" pos="-0.272647 -0.503475 0.515577" quat="0.368635 0.132883 0.306608 -0.867434" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0958087 0.0293732 0.001" pos="-0.101144 -0.284937 0.59006" quat="0.249816 0.148298 0.00415591 0.956861" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.1083 0.0433567 0.001" pos="0.169867 -0.469221 0.549221" quat="0.988748 0.0774853 -0.0797934 0.100036" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0532688 0.0214107 0.001" pos="0.0759083 -0.756261 0.444785" quat="0.499907 0.171857 0.187381 -0.827917" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0970476 0.0371054 0.001" pos="0.0285035 -0.235551 0.487303" quat="0.860324 0.274205 0.279571 0.326336" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.104095 0.0406422 0.001" pos="-0.17076 -0.300682 0.546077" quat="0.68216 0.119573 0.147026 0.706217" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0572304 0.0246154 0.001" pos="0.174608 -0.414125 0.61974" quat="0.843337 -0.103918 -0.243155 -0.467824" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.121702 0.0408427 0.001" pos="0.175887 -0.538879 0.524911" quat="0.78939 0.266137 -0.0510992 0.550839" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123152 0.0473932 0.001" pos="0.0625623 -0.396993 0.441565" quat="0.675601 -0.352089 0.0610319 0.644881" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0694534 0.0240512 0.001" pos="-0.195628 -0.51418 0.582955" quat="0.562134 -0.159332 -0.0696104 -0.808562" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.101531 0.0353551 0.001" pos="-0.176984 -0.499842 0.612038" quat="0.113681 -0.578888 0.192868 -0.784071" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109039 0.0362381 0.001" pos="0.2477 -0.609613 0.352967" quat="0.890446 -0.0901798 0.351503 0.274624" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0836063 0.0269714 0.001" pos="0.107382 -0.435324 0.497948" quat="0.88681 0.24 0.23126 0.320135" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.116471 0.0372518 0.001" pos="0.355436 -0.466358 0.609745" quat="0.762069 -0.476165 -0.051682 -0.435715" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0600474 0.0198632 0.001" pos="0.109696 -0.373131 0.660637" quat="0.446656 -0.160979 -0.68501 -0.55258" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106954 0.0349209 0.001" pos="0.22424 -0.634715 0.406276" quat="0.914917 -0.253209 0.268363 0.16369" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0686763 0.0213334 0.001" pos="-0.0420479 -0.285466 0.604771" quat="0.584622 0.413673 -0.440801 0.541097" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.113903 0.05 0.001" pos="0.226803 -0.79607 0.435826" quat="0.779663 0.100027 -0.0781328 -0.613201" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.109157 0.0358931 0.001" pos="-0.0616095 -0.685894 0.552041" quat="0.317157 -0.679758 0.0847284 -0.655867" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102297 0.0449698 0.001" pos="-0.210125 -0.300616 0.482983" quat="0.459927 -0.342135 0.163859 0.802845" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0740421 0.028027 0.001" pos="-0.252559 -0.460576 0.538966" quat="0.232384 0.186754 -0.284975 -0.910994" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.090896 0.0369902 0.001" pos="-0.205657 -0.389382 0.455985" quat="0.132725 -0.42451 -0.467697 0.763829" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117476 0.0386716 0.001" pos="0.233753 -0.799016 0.448554" quat="0.71229 0.351135 -0.32159 -0.515681" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0931193 0.0361803 0.001" pos="0.222083 -0.304236 0.504126" quat="0.906314 -0.187456 0.222481 0.306524" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0754886 0.0234742 0.001" pos="0.125814 -0.479874 0.593081" quat="0.929895 0.193059 -0.309831 0.0450418" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0933101 0.0292227 0.001" pos="0.342909 -0.452485 0.593844" quat="0.901285 0.0907711 -0.291008 -0.307832" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0775806 0.0331486 0.001" pos="-0.165391 -0.292838 0.518532" quat="0.719543 -0.128048 0.247405 0.636123" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102923 0.046092 0.001" pos="0.289387 -0.277106 0.503686" quat="0.70453 -0.27236 -0.0229109 0.65493" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0701049 0.028343 0.001" pos="-0.176178 -0.598821 0.461082" quat="0.198178 0.0268471 -0.131708 0.970906" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0741237 0.0317617 0.001" pos="-0.264883 -0.451462 0.539796" quat="0.252766 0.145645 -0.0129803 -0.956415" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.108986 0.0459734 0.001" pos="0.216086 -0.554572 0.528303" quat="0.829441 0.209817 -0.012622 0.517537" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0440098 0.0196942 0.001" pos="0.0635935 -0.456241 0.495798" quat="0.818502 -0.182623 0.161709 0.520148" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0401813 0.0179128 0.001" pos="-0.0658955 -0.298538 0.574056" quat="0.247588 0.492128 -0.231253 0.801893" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0520309 0.0213937 0.001" pos="-0.0770604 -0.409584 0.525031" quat="0.92761 -0.11859 -0.0741622 0.346377" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.111862 0.0375642 0.001" pos="-0.211973 -0.4471 0.366738" quat="0.219861 -0.462065 0.156459 0.844794" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0866179 0.0387101 0.001" pos="0.220958 -0.397898 0.63113" quat="0.887743 -0.170879 -0.243633 -0.351219" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0550341 0.0206124 0.001" pos="-0.179219 -0.437273 0.61446" quat="0.341356 -0.518453 -0.261174 -0.739236" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0924758 0.029627 0.001" pos="-0.196711 -0.363243 0.431157" quat="0.662935 -0.0916551 0.25513 0.697872" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105335 0.0364353 0.001" pos="0.0863853 -0.273991 0.644309" quat="0.40602 0.209584 -0.272442 0.846757" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0786602 0.0238611 0.001" pos="-0.119511 -0.273686 0.478184" quat="0.28474 -0.328277 0.0632 0.898423" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.079074 0.0318646 0.001" pos="0.120522 -0.401034 0.676089" quat="0.528988 -0.242212 -0.436629 -0.686192" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.101092 0.0352704 0.001" pos="0.0983592 -0.494084 0.644822" quat="0.82908 0.0877633 -0.551252 -0.0323254" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.109449 0.0391958 0.001" pos="-0.24286 -0.412008 0.377438" quat="0.111972 -0.529477 -0.147745 0.827821" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0617827 0.02166 0.001" pos="-0.00739102 -0.43362 0.503813" quat="0.379574 -0.244221 -0.0131364 0.892249" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0584729 0.0248431 0.001" pos="-0.154108 -0.382089 0.60821" quat="0.643342 0.361881 -0.312142 0.598097" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110366 0.0392548 0.001" pos="0.00968642 -0.235643 0.607829" quat="0.88847 -0.0949566 -0.331388 0.302963" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.103449 0.0403078 0.001" pos="-0.0507094 -0.231589 0.532726" quat="0.562814 -0.108011 0.00938627 0.819442" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0459163 0.0150531 0.001" pos="0.0502764 -0.510661 0.584383" quat="0.742458 -0.197311 -0.577207 -0.276869" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0462573 0.0203876 0.001" pos="0.335447 -0.407014 0.546419" quat="0.892217 -0.377388 0.000318018 -0.248048" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0874285 0.0294496 0.001" pos="0.125294 -0.50408 0.593224" quat="0.848977 -0.384078 -0.313193 -0.183391" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0868599 0.0378624 0.001" pos="0.00985648 -0.477863 0.595462" quat="0.290822 0.36397 -0.0351824 0.884144" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0696523 0.0241732 0.001" pos="0.323869 -0.322756 0.488872" quat="0.828548 -0.249826 0.188769 0.464179" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102341 0.0431126 0.001" pos="-0.0253305 -0.489129 0.611681" quat="-0.102613 0.414003 0.323202 0.844756" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.049435 0.0176003 0.001" pos="0.124722 -0.291178 0.616677" quat="0.878034 0.153441 -0.381285 0.245222" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0693356 0.0271323 0.001" pos="-0.172388 -0.39329 0.46266" quat="0.494913 -0.244585 0.135996 0.822645" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0892654 0.0374452 0.001" pos="-0.0375568 -0.423094 0.565266" quat="0.951884 0.157521 -0.188044 0.183693" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.112065 0.0448375 0.001" pos="-0.263632 -0.389261 0.483433" quat="0.216597 -0.310147 0.014078 0.925579" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.11085 0.0405046 0.001" pos="0.261854 -0.710892 0.524036" quat="0.814769 -0.384466 -0.265318 -0.34343" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0463944 0.0173045 0.001" pos="-0.22786 -0.47036 0.438936" quat="0.2049 0.331198 0.242922 -0.888433" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102259 0.0444077 0.001" pos="-0.111017 -0.334441 0.593977" quat="0.178431 0.368768 -0.24552 0.878574" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.049799 0.0153576 0.001" pos="-0.215515 -0.448925 0.536845" quat="0.0570875 -0.103116 0.499747 -0.858115" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.11452 0.035778 0.001" pos="-0.0800265 -0.298263 0.556249" quat="0.719702 -0.468734 -0.331403 0.390499" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0613662 0.0237255 0.001" pos="0.0740083 -0.418419 0.494591" quat="0.651339 -0.461387 0.0237024 0.601929" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0936672 0.036035 0.001" pos="-0.272002 -0.478326 0.507691" quat="0.221164 0.285447 0.0743982 -0.929554" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117853 0.0422116 0.001" pos="0.178803 -0.243523 0.519857" quat="0.881576 -0.158221 0.035325 0.44333" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.122631 0.0446868 0.001" pos="-0.231624 -0.639415 0.474722" quat="-0.0105716 0.0719831 0.623146 0.778714" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100153 0.0350198 0.001" pos="0.222013 -0.274543 0.559531" quat="0.85994 -0.284845 0.0414193 0.421487" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0684461 0.0274022 0.001" pos="-0.250315 -0.502824 0.46355" quat="0.277436 0.065717 0.135994 -0.948797" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.107299 0.0472175 0.001" pos="-0.150751 -0.261511 0.469284" quat="0.296354 -0.249257 0.244748 0.8889" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0590261 0.0233781 0.001" pos="-0.226478 -0.437584 0.419525" quat="0.123232 -0.497265 -0.0176699 0.85862" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0463642 0.0164907 0.001" pos="0.262532 -0.326163 0.537005" quat="0.605654 -0.197071 -0.150721 0.756062" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0480424 0.0158243 0.001" pos="-0.0979151 -0.673682 0.497627" quat="0.547723 -0.438902 -0.0958557 -0.705817" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0498519 0.017837 0.001" pos="0.157072 -0.72111 0.51781" quat="0.932576 -0.0399921 -0.350389 -0.0770073" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0534834 0.0212623 0.001" pos="0.141738 -0.727463 0.421577" quat="0.883276 0.0274855 0.374479 -0.280775" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0980747 0.0388557 0.001" pos="0.148793 -0.657396 0.611393" quat="0.171952 0.653648 -0.168674 0.717444" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0646587 0.0235768 0.001" pos="0.1766 -0.308369 0.537552" quat="0.873772 -0.109042 0.116124 0.459508" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.061372 0.0212955 0.001" pos="0.180137 -0.594151 0.48408" quat="0.878016 0.138633 0.0626465 0.453811" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0404474 0.0158489 0.001" pos="-0.134108 -0.384252 0.596559" quat="0.785653 -0.0149053 -0.579564 0.215944" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.053282 0.0229743 0.001" pos="-0.105863 -0.673597 0.520594" quat="0.547038 -0.35349 -0.449236 -0.611541" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0406497 0.0174483 0.001" pos="0.198675 -0.623192 0.420818" quat="0.72068 0.591697 0.328664 0.14998" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0860291 0.0278862 0.001" pos="0.211513 -0.277697 0.520994" quat="0.831243 -0.285358 0.168133 0.446472" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0768716 0.0294212 0.001" pos="0.071456 -0.581157 0.614681" quat="0.660223 -0.142673 -0.444217 -0.588576" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0414496 0.0162527 0.001" pos="-0.203289 -0.37647 0.523689" quat="0.230962 -0.225182 0.391908 0.861602" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0848136 0.0341153 0.001" pos="0.118503 -0.602066 0.589345" quat="0.774053 -0.310236 -0.0649679 -0.548064" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0866687 0.0324459 0.001" pos="0.216157 -0.385025 0.623916" quat="-0.172362 0.452182 0.358473 0.798323" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.117305 0.0470664 0.001" pos="-0.270585 -0.410375 0.642687" quat="-0.0652891 -0.338737 0.549423 -0.761005" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0439473 0.0175788 0.001" pos="-0.120704 -0.392861 0.509146" quat="0.703269 -0.278682 -0.0147166 0.653859" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0891775 0.0332704 0.001" pos="0.196915 -0.681722 0.407883" quat="0.914916 0.188948 0.289524 -0.208334" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.119138 0.0412321 0.001" pos="0.128316 -0.409682 0.671692" quat="0.628718 -0.298489 -0.523296 -0.491711" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.108824 0.0445517 0.001" pos="0.222059 -0.381193 0.632815" quat="-0.116422 0.549532 0.258994 0.785737" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0819815 0.0331007 0.001" pos="0.271878 -0.288717 0.507295" quat="0.642995 -0.217329 -0.0468047 0.732895" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0555281 0.0173792 0.001" pos="0.22288 -0.366416 0.578937" quat="0.904707 -0.390239 0.0405874 -0.166048" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.121376 0.0397056 0.001" pos="0.0336639 -0.250091 0.615399" quat="0.83397 0.290651 -0.279564 0.376644" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.114817 0.0494187 0.001" pos="-0.153873 -0.697448 0.353877" quat="0.49678 0.138462 0.632875 -0.5775" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0737341 0.0283847 0.001" pos="-0.117022 -0.280901 0.485239" quat="0.280734 -0.061108 0.577499 0.764166" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0695277 0.0210255 0.001" pos="-0.157754 -0.492422 0.579543" quat="0.363904 -0.495899 -0.176107 -0.768534" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.119426 0.0476627 0.001" pos="0.186393 -0.227568 0.565151" quat="0.915097 0.143062 0.046972 0.374065" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0706232 0.0218754 0.001" pos="0.15907 -0.736833 0.415395" quat="0.877601 -0.219958 0.398092 -0.151518" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0450097 0.0174163 0.001" pos="0.191777 -0.717509 0.408851" quat="0.767053 -0.0227013 0.31654 -0.5576" material="leaf"/>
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
    <body name="avocado" pos="0.0171711 -0.359266 0.512024" quat="0.99679 -0.054514 0.0586342 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200474 0.0200474 0.0227105" pos="0 0 -0.00863908" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0129525 0.0129525 0.0199886" pos="0 0 0.011361" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0293496 -0.00159772 -0.000966101 0.0541882" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00159772 -0.000966101 0.0541882 -0.0063909 -0.00386441 0.0790268" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0063909 -0.00386441 0.0790268 -0.0143795 -0.00869491 0.103865" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00285903 0.00824877 0.556595" xyaxes="-0.997064 -0.0765777 0 0.00535073 -0.0696681 0.997556" fovy="69.4"/>
  </worldbody>
</mujoco>
