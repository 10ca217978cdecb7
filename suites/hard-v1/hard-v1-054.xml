<mujoco model="hard-v1-054">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.295347" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.295347 -0.0518767 -0.553781 0.509449" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0518767 -0.553781 0.509449 -0.0723529 -0.659026 0.622029" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0723529 -0.659026 0.622029 -0.105202 -0.740043 0.658489" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0723529 -0.659026 0.622029 -0.0801126 -0.737171 0.677052" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0518767 -0.553781 0.509449 -0.163909 -0.623532 0.624318" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.163909 -0.623532 0.624318 -0.274707 -0.630921 0.681922" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.163909 -0.623532 0.624318 -0.217889 -0.65218 0.746427" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0518767 -0.553781 0.509449 -0.0805278 -0.624598 0.649691" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0805278 -0.624598 0.649691 -0.151571 -0.670542 0.722475" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0805278 -0.624598 0.649691 -0.131776 -0.664774 0.72632" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.295347 0.0433575 -0.56147 0.476509" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0433575 -0.56147 0.476509 0.0315115 -0.585378 0.612561" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0315115 -0.585378 0.612561 0.0176092 -0.646804 0.695771" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0315115 -0.585378 0.612561 0.068374 -0.606166 0.68724" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0433575 -0.56147 0.476509 0.119029 -0.665739 0.549417" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.119029 -0.665739 0.549417 0.138808 -0.725319 0.62132" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.119029 -0.665739 0.549417 0.141949 -0.701693 0.635895" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0433575 -0.56147 0.476509 0.153336 -0.646504 0.544514" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.153336 -0.646504 0.544514 0.183793 -0.699496 0.625962" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.153336 -0.646504 0.544514 0.202898 -0.676872 0.63189" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.153336 -0.646504 0.544514 0.204582 -0.737886 0.591781" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.295347 0.108944 -0.470908 0.551956" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.108944 -0.470908 0.551956 0.102305 -0.400118 0.754445" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.102305 -0.400118 0.754445 0.101466 -0.406875 0.896714" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.102305 -0.400118 0.754445 0.0494244 -0.353725 0.854635" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.102305 -0.400118 0.754445 0.0446149 -0.359033 0.860468" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.108944 -0.470908 0.551956 0.232821 -0.420899 0.660282" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.232821 -0.420899 0.660282 0.279703 -0.406373 0.761084" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.232821 -0.420899 0.660282 0.282377 -0.383869 0.766794" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.232821 -0.420899 0.660282 0.285535 -0.367797 0.757438" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.108944 -0.470908 0.551956 0.225876 -0.400633 0.667342" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.225876 -0.400633 0.667342 0.310663 -0.306537 0.705961" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.225876 -0.400633 0.667342 0.270815 -0.385199 0.772562" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.295347 -0.021933 -0.46855 0.469201" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.021933 -0.46855 0.469201 -0.103701 -0.41791 0.554437" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.103701 -0.41791 0.554437 -0.171648 -0.350355 0.578196" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.103701 -0.41791 0.554437 -0.180055 -0.411646 0.601854" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.021933 -0.46855 0.469201 -0.0134994 -0.40037 0.565819" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0134994 -0.40037 0.565819 0.0206335 -0.368757 0.647676" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0134994 -0.40037 0.565819 0.00608067 -0.38248 0.653454" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0134994 -0.40037 0.565819 -0.012861 -0.378634 0.646673" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.0877761 -0.387372 0.781973 -0.0239771 -0.357482 0.709148" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.094848 0.0314258 0.001" pos="0.387263 -0.349126 0.723629" quat="0.985468 -0.00767479 0.140137 0.0956799" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0802663 0.0268679 0.001" pos="0.179422 -0.584557 0.637984" quat="0.688794 0.251529 -0.223848 0.642019" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0737174 0.0317359 0.001" pos="0.0732941 -0.688343 0.690475" quat="0.264275 0.207912 -0.580628 0.741487" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0896544 0.0320971 0.001" pos="0.352668 -0.450292 0.776505" quat="0.927162 -0.177297 0.0422748 -0.327337" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0868902 0.03011 0.001" pos="-0.24216 -0.74792 0.731391" quat="0.553061 -0.237768 0.363458 -0.710977" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0975403 0.0330689 0.001" pos="-0.134622 -0.657973 0.821914" quat="0.829423 0.42662 -0.332375 0.139928" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0614911 0.0219726 0.001" pos="-0.223522 -0.727179 0.742638" quat="0.580857 -0.335052 0.363117 -0.646909" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0762132 0.0324592 0.001" pos="0.28692 -0.468406 0.806282" quat="0.735804 0.216513 -0.399064 -0.502457" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0504406 0.0207238 0.001" pos="-0.0110149 -0.614351 0.744862" quat="0.185951 0.496709 0.189903 0.82622" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0583905 0.0208369 0.001" pos="-0.166838 -0.722724 0.69806" quat="0.486652 0.155887 0.123128 -0.85071" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103891 0.0464018 0.001" pos="-0.0102398 -0.377858 0.880944" quat="0.128131 0.112581 -0.11084 0.979093" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110815 0.0361956 0.001" pos="0.26558 -0.190696 0.725394" quat="0.503077 0.260283 0.25238 0.784519" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0413444 0.015 0.001" pos="0.0926196 -0.386345 0.868771" quat="0.759498 -0.391207 -0.350029 -0.384186" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117656 0.042826 0.001" pos="-0.0919352 -0.836958 0.59276" quat="0.59575 0.314442 0.129666 -0.727595" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0772254 0.0289255 0.001" pos="-0.0427626 -0.306865 0.673509" quat="0.476288 0.0913534 -0.0609492 0.872404" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.104758 0.0318563 0.001" pos="-0.0568781 -0.308554 0.821826" quat="0.260374 -0.0920043 0.29658 0.914211" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0810978 0.0323819 0.001" pos="0.194795 -0.404388 0.874264" quat="0.943849 -0.305485 -0.12014 -0.0373284" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0429051 0.0175982 0.001" pos="-0.101962 -0.709055 0.748754" quat="0.866116 0.0853538 -0.264594 -0.415389" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0991882 0.0326231 0.001" pos="-0.241865 -0.440059 0.517013" quat="0.106633 0.329143 -0.0470868 -0.937058" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106256 0.0463326 0.001" pos="-0.207596 -0.740476 0.671899" quat="0.281957 0.313956 -0.229875 -0.876978" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0773383 0.0256847 0.001" pos="-0.0503734 -0.442403 0.687209" quat="0.139065 -0.441967 0.452267 -0.76209" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0861846 0.0365988 0.001" pos="-0.0406044 -0.59976 0.762332" quat="0.291626 0.354029 -0.0955214 0.883456" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0743106 0.0226681 0.001" pos="0.0620301 -0.755992 0.650729" quat="0.165007 -0.220629 0.146111 -0.95013" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117554 0.0466952 0.001" pos="0.40168 -0.428137 0.778411" quat="0.968058 -0.0311216 -0.0740876 -0.237498" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103521 0.0408279 0.001" pos="0.420773 -0.337446 0.737067" quat="0.978493 -0.08408 -0.121761 -0.143725" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.101948 0.0308324 0.001" pos="0.0634814 -0.242223 0.834506" quat="0.646061 -0.346184 -0.268708 0.624947" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0472583 0.0188944 0.001" pos="0.131756 -0.459784 0.909333" quat="0.857734 -0.0869521 -0.0672427 -0.502206" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0401482 0.015 0.001" pos="0.232738 -0.358304 0.755661" quat="0.436369 0.0224162 -0.422218 0.794236" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.069101 0.023597 0.001" pos="0.243421 -0.717341 0.571347" quat="0.920747 0.27489 0.0729741 -0.267089" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0859425 0.0307002 0.001" pos="0.2966 -0.64009 0.624377" quat="0.946925 -0.259744 -0.0125325 0.188966" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0599684 0.023668 0.001" pos="-0.0843284 -0.663454 0.778743" quat="0.7143 -0.508775 -0.37178 -0.304471" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.075837 0.0234858 0.001" pos="0.265926 -0.690575 0.612659" quat="0.893543 0.384662 -0.176144 0.150297" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0956357 0.0328269 0.001" pos="0.237919 -0.49562 0.743699" quat="0.683697 -0.187714 -0.137614 -0.691653" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0867515 0.035888 0.001" pos="-0.0613263 -0.73118 0.689574" quat="0.779295 -0.255027 0.0834676 -0.566297" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.095533 0.0319879 0.001" pos="0.388796 -0.365741 0.725151" quat="0.992355 0.0473284 0.11137 0.0242614" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0967936 0.0362975 0.001" pos="0.349861 -0.307672 0.757097" quat="0.897062 0.220941 0.162449 0.346519" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0908694 0.0352356 0.001" pos="0.326171 -0.271988 0.804826" quat="0.609018 0.449817 -0.368027 0.539739" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.1055 0.0420168 0.001" pos="0.38449 -0.333131 0.730959" quat="0.964616 -0.0186986 0.133873 0.226372" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.123785 0.05 0.001" pos="-0.374589 -0.630654 0.585565" quat="0.0580199 -0.369848 0.14117 0.91647" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.119293 0.036582 0.001" pos="0.382382 -0.468846 0.787939" quat="0.933384 0.0939968 -0.134227 -0.319285" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100005 0.0385763 0.001" pos="0.0378804 -0.727726 0.661079" quat="0.169159 -0.214547 -0.0323407 -0.96141" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102242 0.0327213 0.001" pos="-0.0965666 -0.823003 0.601658" quat="0.42998 0.492563 -0.141965 -0.743199" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0851343 0.0356465 0.001" pos="-0.190579 -0.749308 0.675814" quat="0.488645 0.243713 0.0447985 -0.836555" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.118486 0.0423904 0.001" pos="0.256145 -0.800335 0.490269" quat="0.741612 0.405638 0.219724 -0.487023" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0843492 0.0279972 0.001" pos="0.121038 -0.816573 0.58629" quat="0.599124 0.227201 0.00311453 -0.767738" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.122722 0.05 0.001" pos="-0.206972 -0.286007 0.651431" quat="0.450627 0.446336 0.304466 0.710648" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0596881 0.0247223 0.001" pos="-0.20259 -0.719967 0.724124" quat="0.665931 0.274828 -0.314335 -0.618222" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0850165 0.0367122 0.001" pos="0.285646 -0.480798 0.765652" quat="0.746553 0.311147 -0.388619 -0.441386" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0681528 0.025575 0.001" pos="-0.334436 -0.610581 0.627764" quat="0.0873834 -0.364981 -0.114896 0.919756" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.124685 0.0481181 0.001" pos="-0.300872 -0.505567 0.691211" quat="0.527524 0.0772375 -0.0597993 0.843905" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0872611 0.0285094 0.001" pos="0.280731 -0.612744 0.640928" quat="0.913061 0.235518 0.0207294 0.332296" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.113603 0.0394947 0.001" pos="-0.312428 -0.737847 0.638781" quat="0.373219 0.346895 -0.392729 -0.765595" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0688026 0.0222608 0.001" pos="-0.197558 -0.607294 0.716025" quat="0.232624 0.236611 0.481663 0.811112" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0595429 0.0183348 0.001" pos="0.206003 -0.417801 0.761238" quat="0.27259 -0.323594 -0.416331 -0.804767" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.106527 0.0435554 0.001" pos="0.0953167 -0.252819 0.888894" quat="0.77327 -0.328357 -0.33811 0.424166" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121395 0.0450192 0.001" pos="0.271906 -0.731003 0.710202" quat="0.864158 0.00560655 -0.502142 0.0324596" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119993 0.0471243 0.001" pos="-0.215787 -0.32663 0.698846" quat="0.017486 0.563589 0.163569 0.80951" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0793597 0.0330364 0.001" pos="-0.177889 -0.381704 0.691311" quat="0.622816 0.35154 -0.468158 0.518988" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0758782 0.0340658 0.001" pos="0.348212 -0.348738 0.745478" quat="0.852955 -0.386519 -0.0562511 0.346276" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.108162 0.0365967 0.001" pos="0.228854 -0.479655 0.834741" quat="0.343229 -0.476369 0.236246 -0.774244" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0619476 0.0243305 0.001" pos="0.132251 -0.474427 0.883698" quat="0.835939 -0.0125719 -0.111415 -0.537248" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.063266 0.0224797 0.001" pos="0.0466002 -0.427488 0.64301" quat="0.933647 0.0997869 -0.243452 -0.243057" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0838598 0.0304256 0.001" pos="0.0360216 -0.469702 0.68303" quat="0.800312 -0.143424 -0.139518 -0.565212" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0497003 0.0175255 0.001" pos="0.315198 -0.28583 0.649199" quat="0.677019 -0.428741 0.224798 0.554339" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0844267 0.0323101 0.001" pos="-0.169909 -0.778374 0.665886" quat="0.219284 0.0185692 0.174804 -0.959694" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.120864 0.05 0.001" pos="-0.187261 -0.565421 0.796649" quat="0.461727 0.266372 -0.114719 0.838268" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110194 0.0400822 0.001" pos="0.290659 -0.271382 0.734376" quat="0.798107 0.100374 0.0664358 0.590369" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100136 0.0366177 0.001" pos="-0.063736 -0.588996 0.738682" quat="0.319466 0.167582 -0.472528 0.804099" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.116042 0.0418525 0.001" pos="-0.238827 -0.583483 0.766963" quat="0.383915 0.140286 -0.111136 0.905858" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0641593 0.020374 0.001" pos="0.0963631 -0.484386 0.911955" quat="0.670735 0.133739 -0.278009 -0.674492" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.084275 0.0335002 0.001" pos="-0.156819 -0.738714 0.655585" quat="0.533457 0.236743 0.015907 -0.811864" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0614888 0.0214283 0.001" pos="0.194789 -0.697751 0.665554" quat="0.930479 -0.0123043 -0.313269 0.189525" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101535 0.0429921 0.001" pos="0.0439183 -0.737566 0.683316" quat="0.116497 -0.293317 -0.125257 -0.940587" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0609523 0.0269737 0.001" pos="0.316716 -0.448644 0.732759" quat="0.782271 -0.514057 0.0962708 -0.338421" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0855644 0.029307 0.001" pos="-0.195672 -0.293338 0.498917" quat="0.558835 -0.261256 0.384221 0.686894" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.097766 0.0406913 0.001" pos="0.366794 -0.356051 0.766235" quat="0.889112 0.285854 -0.356784 0.0217486" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0735868 0.0261044 0.001" pos="0.071037 -0.608074 0.746215" quat="0.760292 0.454799 -0.288451 0.363194" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0688957 0.0217933 0.001" pos="0.0613225 -0.270757 0.850999" quat="0.752594 0.0671798 0.0867484 0.64928" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116895 0.0429176 0.001" pos="0.0163141 -0.50591 0.681378" quat="0.737703 0.14116 -0.398016 -0.526737" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0636395 0.0250824 0.001" pos="0.239185 -0.657729 0.660275" quat="0.927248 -0.00155723 -0.257661 0.271698" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.105238 0.0471022 0.001" pos="0.284399 -0.783826 0.514477" quat="0.907956 0.0867801 0.330917 -0.242032" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.1012 0.0343991 0.001" pos="0.13311 -0.777258 0.556801" quat="0.575749 -0.172713 0.36184 -0.71257" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.12241 0.05 0.001" pos="-0.157468 -0.75132 0.78507" quat="0.0488771 -0.554462 0.000773254 -0.830772" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0941715 0.035265 0.001" pos="-0.238356 -0.329728 0.494274" quat="0.322436 -0.300853 0.49111 0.751221" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0992895 0.0343339 0.001" pos="0.00305136 -0.258533 0.815141" quat="0.484754 -0.227581 -0.078766 0.840843" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.104999 0.0322794 0.001" pos="-0.241978 -0.685148 0.683694" quat="0.140638 0.142382 0.3157 -0.927514" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0523264 0.0160117 0.001" pos="0.0896639 -0.770673 0.622611" quat="0.366882 0.0521442 -0.178382 -0.911514" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123911 0.0486806 0.001" pos="0.168271 -0.799666 0.534551" quat="0.708969 0.0906955 0.124335 -0.688243" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.062078 0.019106 0.001" pos="-0.0482882 -0.681616 0.680547" quat="0.232459 0.122457 -0.165835 -0.950508" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0424478 0.015 0.001" pos="0.326072 -0.373265 0.732883" quat="0.908574 -0.366741 0.0591922 0.191023" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.080132 0.0310186 0.001" pos="0.358707 -0.397006 0.745673" quat="0.85933 -0.503901 0.0869125 -0.0090936" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0541675 0.0205676 0.001" pos="-0.275715 -0.614397 0.750012" quat="0.282024 0.0495426 0.0758941 0.955117" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.112528 0.0487132 0.001" pos="0.254754 -0.717193 0.584541" quat="0.965533 0.24633 -0.0160663 -0.0825247" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11918 0.0457965 0.001" pos="0.0741206 -0.739028 0.683164" quat="0.556363 -0.46811 0.44252 -0.52489" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114157 0.0371268 0.001" pos="-0.210554 -0.780381 0.756301" quat="0.686548 -0.23428 0.165214 -0.668183" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0554242 0.0209517 0.001" pos="0.24565 -0.692181 0.55089" quat="0.961315 -0.251073 0.113211 0.00432121" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0759094 0.0247105 0.001" pos="-0.223598 -0.484999 0.581967" quat="0.428609 -0.159378 0.463044 -0.759265" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0416745 0.015 0.001" pos="0.0569638 -0.687453 0.692472" quat="0.88257 -0.26128 0.140921 -0.364614" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0600523 0.0260403 0.001" pos="-0.0185854 -0.609338 0.748739" quat="0.302422 0.406792 -0.0472806 0.860712" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101749 0.0339383 0.001" pos="-0.0261314 -0.815873 0.640612" quat="0.698205 -0.571138 0.31307 -0.297151" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.114203 0.0359212 0.001" pos="-0.0996574 -0.831041 0.568065" quat="0.718143 0.0496692 0.445414 -0.532362" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0866698 0.0268398 0.001" pos="0.223394 -0.45528 0.830181" quat="0.298472 -0.366057 -0.059977 -0.879386" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0765779 0.0281034 0.001" pos="0.141533 -0.776489 0.61053" quat="0.490165 0.215383 -0.274001 -0.798919" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0770215 0.0314404 0.001" pos="0.332077 -0.309605 0.621561" quat="0.862635 -0.174222 0.394819 0.263866" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0920555 0.031758 0.001" pos="0.0455898 -0.677801 0.660483" quat="-0.0494479 0.308378 0.266018 0.911972" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0609306 0.0183085 0.001" pos="-0.0227065 -0.309926 0.668314" quat="0.41638 0.203065 0.102895 0.88023" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0486148 0.0156145 0.001" pos="0.113543 -0.706277 0.675982" quat="0.00888151 0.550687 0.248459 0.796827" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0686491 0.027008 0.001" pos="-0.235054 -0.366664 0.557707" quat="0.330823 -0.248616 0.11944 0.902485" material="leaf"/>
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
    <body name="avocado" pos="-0.0167538 -0.363556 0.605866" quat="0.99964 0.0177744 -0.0201075 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180458 0.0180458 0.0226524" pos="0 0 -0.00327407" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151192 0.0151192 0.0216208" pos="0 0 0.00430563" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239265 -0.00034109 0.00108283 0.0503534" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00034109 0.00108283 0.0503534 -0.00136436 0.00433133 0.0767804" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00136436 0.00433133 0.0767804 -0.00306981 0.00974549 0.103207" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0207946 -0.0449944 0.631606" xyaxes="-0.99992 -0.0126836 0 0.00102143 -0.080525 0.996752" fovy="69.4"/>
  </worldbody>
</mujoco>
