<mujoco model="hard-v2-050">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.330766" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.330766 -0.0176537 -0.644562 0.489878" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0176537 -0.644562 0.489878 0.00319267 -0.766733 0.60846" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.00319267 -0.766733 0.60846 0.0474946 -0.825673 0.719458" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.00319267 -0.766733 0.60846 0.0282771 -0.79145 0.706715" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0176537 -0.644562 0.489878 -0.0190824 -0.805583 0.513963" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0190824 -0.805583 0.513963 -0.0679716 -0.902882 0.531634" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0190824 -0.805583 0.513963 -0.0425548 -0.885832 0.587022" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0190824 -0.805583 0.513963 0.0188826 -0.894334 0.49849" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0176537 -0.644562 0.489878 -0.0736123 -0.772094 0.509714" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0736123 -0.772094 0.509714 -0.103545 -0.878001 0.498322" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0736123 -0.772094 0.509714 -0.0796377 -0.861801 0.570855" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.330766 0.11706 -0.525042 0.572248" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.11706 -0.525042 0.572248 0.134313 -0.484724 0.748515" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.134313 -0.484724 0.748515 0.172609 -0.514425 0.876217" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.134313 -0.484724 0.748515 0.221235 -0.478265 0.860752" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.134313 -0.484724 0.748515 0.0859122 -0.439566 0.865629" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.11706 -0.525042 0.572248 0.184363 -0.579859 0.757296" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.184363 -0.579859 0.757296 0.179889 -0.649407 0.872629" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.184363 -0.579859 0.757296 0.2578 -0.548564 0.85702" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.330766 -0.0410053 -0.456108 0.507009" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0410053 -0.456108 0.507009 -0.128958 -0.428212 0.603373" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.128958 -0.428212 0.603373 -0.207072 -0.410247 0.642654" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.128958 -0.428212 0.603373 -0.20664 -0.424758 0.649605" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0410053 -0.456108 0.507009 -0.0114538 -0.390316 0.631781" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0114538 -0.390316 0.631781 0.0111417 -0.315451 0.672055" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0114538 -0.390316 0.631781 0.0510873 -0.338692 0.708397" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.130633 -0.493325 0.710912 0.0148147 -0.402384 0.701446" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0410935 0.015 0.001" pos="-0.0706034 -0.912575 0.468896" quat="0.650627 0.608538 -0.0212772 -0.453776" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111264 0.0355407 0.001" pos="0.0105217 -0.222206 0.709131" quat="0.599696 0.0421066 0.00622551 0.799095" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0610629 0.0208904 0.001" pos="-0.0375428 -0.776939 0.73531" quat="0.198298 0.225061 -0.426928 0.853087" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0784427 0.0343724 0.001" pos="0.162725 -0.560162 0.845267" quat="0.610707 -0.297961 -0.0901507 -0.7281" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0907753 0.0376671 0.001" pos="0.124504 -0.346073 0.852414" quat="0.792332 0.127056 0.0565582 0.594027" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0472205 0.0182716 0.001" pos="0.246046 -0.534778 0.868635" quat="0.815921 -0.183438 0.0452069 -0.546424" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0983394 0.0440047 0.001" pos="0.327911 -0.57308 0.77011" quat="0.969374 -0.175623 0.1714 -0.00963742" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0735522 0.0298586 0.001" pos="-0.0706242 -0.849174 0.425503" quat="0.729585 0.225431 0.485733 -0.425382" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116758 0.0448987 0.001" pos="0.169749 -0.347383 0.823787" quat="0.757974 0.38042 0.148969 0.508492" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0461498 0.015855 0.001" pos="0.189468 -0.455438 0.857699" quat="0.824529 0.233492 -0.0618043 0.511677" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.078353 0.0325449 0.001" pos="-0.044159 -0.766896 0.76024" quat="0.14146 0.303348 -0.00589727 0.942303" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.06547 0.0285704 0.001" pos="0.0163468 -0.257149 0.616835" quat="0.628596 -0.370417 0.153077 0.666503" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0912316 0.0369997 0.001" pos="0.310046 -0.432625 0.824492" quat="0.943003 -0.169559 0.135634 0.252188" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0688036 0.0274801 0.001" pos="-0.00417155 -0.795723 0.771892" quat="0.122187 0.457675 0.0609627 0.878571" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0816682 0.0279921 0.001" pos="0.0963959 -0.883004 0.510881" quat="0.982991 0.124302 -0.0476968 -0.126501" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0628321 0.0215826 0.001" pos="0.252505 -0.670123 0.877955" quat="0.919381 -0.345303 -0.022846 -0.187034" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0517322 0.0168866 0.001" pos="0.228762 -0.481572 0.875811" quat="0.950011 0.191312 -0.0117128 0.246457" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0698749 0.0237224 0.001" pos="0.0969607 -0.813211 0.661508" quat="0.977549 -0.0843714 0.0555755 -0.18491" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0572688 0.0178676 0.001" pos="0.134364 -0.511344 0.849011" quat="0.759536 -0.242664 -0.320644 -0.511279" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0747493 0.0276015 0.001" pos="-0.0756368 -0.808951 0.62921" quat="0.526292 0.477737 -0.481093 0.51316" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0447392 0.0198575 0.001" pos="-0.0106904 -0.891148 0.545027" quat="0.843266 0.144138 -0.309939 -0.414806" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0428491 0.0177933 0.001" pos="0.258755 -0.458193 0.824219" quat="0.935651 0.233962 0.225702 0.137397" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104429 0.0421195 0.001" pos="0.0686745 -0.913084 0.391567" quat="0.743054 0.395384 0.425693 -0.332157" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.107574 0.0428886 0.001" pos="-0.0300792 -0.912467 0.704268" quat="0.480674 -0.019812 -0.0846889 -0.872575" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.100582 0.0320073 0.001" pos="-0.0962306 -0.844076 0.396841" quat="0.568911 0.349532 0.478895 -0.569936" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0612281 0.0252878 0.001" pos="-0.0688765 -0.832427 0.438035" quat="0.760934 0.082693 0.555085 -0.32561" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0403436 0.015 0.001" pos="0.242169 -0.466329 0.803255" quat="0.929896 -0.283956 0.147427 0.181461" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0645504 0.0237541 0.001" pos="0.0183875 -0.292565 0.599582" quat="0.763787 -0.148774 0.355622 0.517715" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121629 0.0452554 0.001" pos="-0.201436 -0.402058 0.780854" quat="0.612936 0.349609 -0.547757 0.449495" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0987309 0.0328574 0.001" pos="0.166675 -0.446863 0.955472" quat="0.327342 0.391131 -0.316423 0.799838" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0968612 0.0321602 0.001" pos="-0.110447 -0.93689 0.497997" quat="0.511078 0.313649 0.0957398 -0.794517" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0473144 0.0201641 0.001" pos="-0.0979436 -0.910228 0.481688" quat="0.28615 0.36636 0.263512 -0.845257" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108015 0.0414709 0.001" pos="0.159658 -0.35843 0.663078" quat="0.784756 0.601228 0.0814097 -0.126708" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.078893 0.0316108 0.001" pos="0.203414 -0.612951 0.88811" quat="0.515338 -0.351239 -0.299721 -0.72196" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0470599 0.0179259 0.001" pos="-0.217819 -0.442781 0.590643" quat="0.27876 0.226588 0.43199 -0.827246" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0484387 0.0211776 0.001" pos="0.213901 -0.618288 0.915261" quat="0.866418 0.129854 -0.354522 0.32676" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.117676 0.0409789 0.001" pos="0.142152 -0.727712 0.727821" quat="0.945764 0.190846 -0.038847 0.26" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0951097 0.0293945 0.001" pos="-0.170266 -0.863595 0.51509" quat="0.239323 0.124368 -0.105925 -0.957098" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0734942 0.0322839 0.001" pos="-0.253653 -0.479922 0.671058" quat="0.450283 -0.184549 0.00163797 -0.873604" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0927821 0.028505 0.001" pos="0.112883 -0.600176 0.941212" quat="0.335829 0.276372 -0.23116 0.870289" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0994341 0.0310511 0.001" pos="0.203515 -0.588535 0.82298" quat="0.793938 -0.100138 -0.0712297 -0.595451" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119118 0.05 0.001" pos="0.284378 -0.489642 0.7311" quat="0.785436 -0.586471 0.172795 0.0963545" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0579919 0.0209766 0.001" pos="0.0317484 -0.778702 0.7687" quat="0.552742 0.33401 -0.29878 0.702598" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.111345 0.0368479 0.001" pos="0.0524659 -0.235092 0.584385" quat="0.632101 -0.51519 0.0772984 0.573631" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.066169 0.02006 0.001" pos="0.11874 -0.366166 0.876733" quat="0.779498 -0.30757 -0.273961 0.471942" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0819107 0.0267226 0.001" pos="-0.0643049 -0.856273 0.419924" quat="0.654151 0.427902 0.322232 -0.533996" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.106286 0.0374346 0.001" pos="-0.270891 -0.505731 0.681641" quat="0.33254 -0.355416 0.364948 -0.793668" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.054723 0.0180713 0.001" pos="-0.0816777 -0.88234 0.521472" quat="0.278323 0.232939 -0.0696749 -0.929204" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0812282 0.02683 0.001" pos="-0.029442 -0.930681 0.593672" quat="0.743014 -0.229742 -0.311374 -0.546073" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0515357 0.0161214 0.001" pos="-0.13232 -0.90766 0.515402" quat="-0.0475246 0.11908 -0.61276 -0.779799" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0454056 0.016859 0.001" pos="0.151928 -0.692672 0.844952" quat="0.513426 -0.0258707 0.272344 -0.813359" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0553979 0.0240744 0.001" pos="-0.14312 -0.837924 0.553249" quat="0.146198 -0.0829004 -0.0346948 -0.985165" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.120524 0.039584 0.001" pos="-0.222506 -0.886967 0.46821" quat="0.128343 0.129528 -0.0431126 -0.982289" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0818109 0.0255432 0.001" pos="0.162418 -0.569694 0.877153" quat="0.0393809 -0.497836 -0.0563346 -0.864543" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0775193 0.0269518 0.001" pos="-0.18225 -0.918426 0.524346" quat="0.261449 -0.0749475 -0.272337 -0.922962" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.050819 0.0210807 0.001" pos="-0.133618 -0.895881 0.554829" quat="0.286089 0.0899308 0.128389 -0.945294" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0608967 0.0251068 0.001" pos="0.173439 -0.60194 0.931499" quat="0.532776 0.416723 -0.166804 0.717404" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0797618 0.0350204 0.001" pos="-0.0420008 -0.943265 0.467784" quat="0.88113 0.21987 0.0803441 -0.410867" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.119133 0.05 0.001" pos="0.165852 -0.637394 0.831141" quat="0.72405 -0.056364 0.0431567 -0.686084" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.09522 0.0325911 0.001" pos="-0.0259391 -0.282651 0.74514" quat="0.394605 0.286545 -0.0608196 0.870908" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.116156 0.0368072 0.001" pos="-0.211715 -0.468123 0.744797" quat="0.557583 -0.255091 -0.523683 -0.591427" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0627085 0.0205825 0.001" pos="-0.0517362 -0.319794 0.699206" quat="0.26714 0.312742 -0.0833907 0.907675" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.046996 0.0199871 0.001" pos="0.0277772 -0.738531 0.739008" quat="0.613024 0.346656 -0.0236108 0.709559" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0592187 0.0179135 0.001" pos="0.016474 -0.860684 0.691099" quat="0.661015 -0.122246 0.108526 -0.732351" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12152 0.0456059 0.001" pos="-0.0218832 -0.261628 0.79427" quat="0.382401 0.294137 -0.160035 0.861186" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107064 0.0383206 0.001" pos="-0.135664 -0.811092 0.647261" quat="-0.0213814 0.50777 0.0869786 0.856824" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0821301 0.0343245 0.001" pos="0.109947 -0.584011 0.875831" quat="0.464788 -0.0538177 -0.193541 -0.862333" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0903481 0.0356854 0.001" pos="0.152451 -0.567895 0.921709" quat="0.503461 0.332822 -0.244205 0.759026" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0651539 0.0266544 0.001" pos="-0.0924527 -0.84304 0.469253" quat="0.0532944 0.333712 -0.122424 -0.933171" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.118269 0.0392556 0.001" pos="0.231703 -0.627882 0.850237" quat="0.858206 0.0276631 0.036582 -0.511252" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102728 0.04308 0.001" pos="-0.0107746 -0.867288 0.66569" quat="0.878351 -0.14409 -0.444034 -0.102813" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.107527 0.0347221 0.001" pos="0.0891408 -0.276462 0.594246" quat="0.908715 -0.129806 0.258756 0.30072" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0798188 0.0352906 0.001" pos="-0.238836 -0.484392 0.59103" quat="0.358736 0.196362 0.0937739 -0.907721" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.069431 0.0219044 0.001" pos="0.00998603 -0.89061 0.652883" quat="0.900481 -0.0121508 -0.433081 -0.0377695" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0736325 0.0231859 0.001" pos="0.131739 -0.827288 0.700482" quat="0.961481 0.266584 0.0446868 -0.0499067" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.066667 0.0208889 0.001" pos="0.017348 -0.309399 0.75326" quat="0.643749 0.351546 -0.570688 0.369212" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113344 0.0438327 0.001" pos="-0.0633513 -0.949904 0.442367" quat="0.486029 0.0163993 0.472745 -0.73486" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0694715 0.0255956 0.001" pos="0.0598799 -0.2699 0.620237" quat="0.851729 -0.251091 0.245458 0.388923" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0615155 0.0265934 0.001" pos="-0.0950331 -0.93364 0.46701" quat="0.504176 0.26262 0.495496 -0.65675" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.120976 0.0384746 0.001" pos="0.206539 -0.468576 0.904023" quat="0.577899 -0.723998 -0.211499 -0.311653" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.113354 0.0458493 0.001" pos="-0.0361178 -0.91854 0.471" quat="0.798868 -0.142697 0.420045 -0.406212" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.114336 0.0476028 0.001" pos="-0.0948064 -0.746969 0.70408" quat="0.216598 0.227329 -0.390638 0.865337" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0925691 0.0327886 0.001" pos="0.314507 -0.62975 0.827977" quat="0.68581 -0.636565 0.226316 -0.270611" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.113899 0.0459388 0.001" pos="-0.187787 -0.914257 0.577784" quat="-0.000355883 -0.187712 0.236873 -0.953234" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0813538 0.0287298 0.001" pos="-0.0758876 -0.953595 0.613179" quat="0.677352 0.0107949 -0.63075 -0.37846" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0572403 0.019069 0.001" pos="0.0241481 -0.892954 0.59204" quat="0.925005 0.241581 -0.24145 -0.166452" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0589744 0.0206065 0.001" pos="0.192813 -0.410423 0.841499" quat="0.724546 0.0539042 -0.162767 0.667558" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0456659 0.0176489 0.001" pos="0.100934 -0.478165 0.909955" quat="0.419866 -0.668971 0.0952734 -0.605899" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0583214 0.0223938 0.001" pos="-0.100805 -0.921259 0.4714" quat="0.271043 0.42679 0.150395 -0.849569" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.106905 0.0361862 0.001" pos="0.108555 -0.33878 0.720941" quat="0.864182 0.428106 -0.234348 0.122457" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0434421 0.015 0.001" pos="-0.0931543 -0.844841 0.619023" quat="-0.0417045 0.61289 0.120127 0.779869" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114187 0.0385429 0.001" pos="0.0300678 -0.907778 0.543727" quat="0.958304 -0.00553548 0.0453159 -0.282079" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11582 0.0384729 0.001" pos="0.0989014 -0.41602 0.903803" quat="0.481537 0.213 -0.270785 0.805871" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0780835 0.0249416 0.001" pos="0.234853 -0.582465 0.864603" quat="0.908645 -0.0980272 0.107567 -0.391387" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103196 0.0341797 0.001" pos="0.274427 -0.61377 0.926862" quat="0.942897 0.0950174 -0.277642 0.157582" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0938976 0.0344687 0.001" pos="-0.235726 -0.324874 0.681789" quat="0.60534 -0.00435755 -0.249557 0.755821" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.119518 0.0394303 0.001" pos="0.156978 -0.762561 0.703121" quat="0.994727 0.0138817 -0.0297056 0.0971715" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0459201 0.0152631 0.001" pos="-0.0164973 -0.909933 0.543555" quat="0.848969 0.168743 -0.272511 -0.420136" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.123641 0.05 0.001" pos="-0.223654 -0.527686 0.676532" quat="0.369102 -0.348725 0.209929 -0.835515" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0750304 0.0294507 0.001" pos="0.25906 -0.49281 0.874835" quat="0.920004 -0.374115 -0.0559686 0.102456" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.073263 0.0263071 0.001" pos="0.203836 -0.436463 0.888999" quat="0.760164 0.362761 0.019035 0.538695" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105985 0.0401848 0.001" pos="0.05185 -0.969731 0.571874" quat="0.766756 0.271979 -0.491894 -0.310083" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0551621 0.0196132 0.001" pos="0.00833353 -0.857412 0.707566" quat="0.554679 0.2457 -0.389634 -0.692927" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0754207 0.031063 0.001" pos="0.227784 -0.560244 0.898336" quat="0.726841 0.0889754 -0.35693 -0.579989" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0996946 0.0412385 0.001" pos="-0.235464 -0.507729 0.613337" quat="0.416916 -0.0243355 0.115728 -0.901219" material="leaf"/>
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
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.00709999 -0.368864 0.606057" quat="0.997115 0.0701125 0.0290879 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218589 0.0218589 0.0203946" pos="0 0 -0.00819554" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138118 0.0138118 0.0178124" pos="0 0 0.0107777" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0265901 0.000225729 -0.00220237 0.0508683" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000225729 -0.00220237 0.0508683 0.000902916 -0.00880948 0.0751465" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000902916 -0.00880948 0.0751465 0.00203156 -0.0198213 0.0994247" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0294015 -0.0170817 0.63527" xyaxes="-0.994099 0.108479 0 -0.0136963 -0.125513 0.991997" fovy="69.4"/>
  </worldbody>
</mujoco>
