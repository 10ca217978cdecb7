<mujoco model="hard-v2-057">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.270644" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.270644 0.088493 -0.5103 0.434887" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.088493 -0.5103 0.434887 0.116502 -0.544601 0.56353" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.116502 -0.544601 0.56353 0.0975594 -0.534344 0.666506" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.116502 -0.544601 0.56353 0.0899787 -0.544879 0.651478" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.088493 -0.5103 0.434887 0.0873937 -0.525445 0.548234" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0873937 -0.525445 0.548234 0.0634761 -0.543002 0.62354" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0873937 -0.525445 0.548234 0.0776892 -0.553909 0.633578" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.088493 -0.5103 0.434887 0.167824 -0.459128 0.508812" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.167824 -0.459128 0.508812 0.194224 -0.397525 0.547673" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.167824 -0.459128 0.508812 0.194304 -0.400399 0.546313" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.167824 -0.459128 0.508812 0.238467 -0.407547 0.525712" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.270644 0.0181706 -0.463013 0.44852" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0181706 -0.463013 0.44852 0.04445 -0.466514 0.58038" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.04445 -0.466514 0.58038 0.0166712 -0.459406 0.668794" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.04445 -0.466514 0.58038 0.0329849 -0.416916 0.663592" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0181706 -0.463013 0.44852 0.0654243 -0.471386 0.568024" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0654243 -0.471386 0.568024 0.119373 -0.440905 0.637817" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0654243 -0.471386 0.568024 0.0689035 -0.497941 0.664696" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0654243 -0.471386 0.568024 0.0695791 -0.486289 0.645965" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.270644 -0.0515471 -0.548512 0.465476" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0515471 -0.548512 0.465476 -0.0398296 -0.574219 0.606301" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0398296 -0.574219 0.606301 -0.0663226 -0.541609 0.682608" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0398296 -0.574219 0.606301 -0.043865 -0.527419 0.70905" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0515471 -0.548512 0.465476 -0.0436753 -0.545001 0.605257" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0436753 -0.545001 0.605257 -0.0379914 -0.489712 0.676707" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0436753 -0.545001 0.605257 -0.0129458 -0.532952 0.690077" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0515471 -0.548512 0.465476 -0.0847211 -0.615323 0.585714" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0847211 -0.615323 0.585714 -0.116413 -0.66242 0.655173" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0847211 -0.615323 0.585714 -0.0908589 -0.664448 0.681504" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.270644 -0.0301752 -0.628085 0.502426" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0301752 -0.628085 0.502426 0.0153716 -0.701653 0.649604" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.0153716 -0.701653 0.649604 0.0274732 -0.797455 0.738951" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.0153716 -0.701653 0.649604 0.00791585 -0.717846 0.769093" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0301752 -0.628085 0.502426 -0.073945 -0.762009 0.617913" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.073945 -0.762009 0.617913 -0.111592 -0.850157 0.67266" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.073945 -0.762009 0.617913 -0.0733588 -0.794899 0.724499" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.270644 0.0587351 -0.58104 0.406207" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0587351 -0.58104 0.406207 0.0833501 -0.56438 0.526801" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0833501 -0.56438 0.526801 0.139374 -0.53818 0.595706" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0833501 -0.56438 0.526801 0.0953113 -0.510235 0.5813" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0587351 -0.58104 0.406207 0.158458 -0.637756 0.44842" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.158458 -0.637756 0.44842 0.207601 -0.688607 0.488471" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.158458 -0.637756 0.44842 0.230739 -0.632548 0.469009" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.158458 -0.637756 0.44842 0.203687 -0.678992 0.489202" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0587351 -0.58104 0.406207 0.105743 -0.541204 0.508723" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.105743 -0.541204 0.508723 0.141097 -0.535656 0.576198" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.105743 -0.541204 0.508723 0.134826 -0.535102 0.590835" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0330025 -0.416992 0.663464 0.024116 -0.38541 0.643415" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0448747 0.015 0.001" pos="0.0752764 -0.545399 0.619479" quat="0.730046 -0.182266 0.181666 -0.633095" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0477318 0.0186967 0.001" pos="-0.0319789 -0.828395 0.682024" quat="0.85101 0.327881 -0.155976 -0.379404" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.121467 0.0377588 0.001" pos="-0.0547293 -0.573396 0.691847" quat="0.488254 -0.00189937 -0.169658 -0.856049" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.122849 0.0423583 0.001" pos="0.0882487 -0.35414 0.720891" quat="0.804433 0.333577 -0.0365301 0.490183" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0721791 0.023468 0.001" pos="0.0666965 -0.627372 0.666411" quat="0.576435 0.181781 -0.376575 -0.702047" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0602559 0.0206435 0.001" pos="0.0996642 -0.494232 0.669672" quat="0.757654 0.255929 -0.200336 0.565974" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0729164 0.0312169 0.001" pos="-0.086752 -0.728457 0.619475" quat="0.693773 0.163319 -0.00222279 -0.701428" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0581988 0.0193391 0.001" pos="0.178357 -0.484111 0.641309" quat="0.938477 0.14887 -0.0734522 -0.302825" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0668025 0.0256415 0.001" pos="-0.143222 -0.705683 0.634069" quat="0.407074 -0.00801112 0.18655 -0.894106" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0885584 0.0357326 0.001" pos="0.275938 -0.415855 0.607791" quat="0.845754 0.23952 -0.44947 0.159081" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0910832 0.037508 0.001" pos="0.0288284 -0.590975 0.645139" quat="0.438371 -0.349754 0.513858 -0.649195" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.119822 0.05 0.001" pos="-0.03844 -0.459416 0.637553" quat="0.321621 0.0867906 -0.0154813 0.942755" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.118588 0.038272 0.001" pos="0.0449334 -0.550918 0.661898" quat="0.209958 -0.346265 -0.356421 -0.842011" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107337 0.0368592 0.001" pos="-0.177879 -0.542708 0.643401" quat="0.0517509 -0.0369521 0.166558 0.983979" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.111985 0.0348917 0.001" pos="-0.189183 -0.60765 0.728579" quat="0.213836 0.251659 -0.0335032 0.943302" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0485421 0.0182338 0.001" pos="0.112525 -0.591774 0.684577" quat="0.710098 -0.321312 0.00453818 -0.626497" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0502128 0.0224577 0.001" pos="0.0537771 -0.813462 0.678029" quat="0.843673 0.148736 0.186854 -0.480811" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0691195 0.0218774 0.001" pos="0.128194 -0.51637 0.665206" quat="0.90598 0.209741 -0.290213 0.225799" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105158 0.0365381 0.001" pos="0.16357 -0.790544 0.461512" quat="0.606218 0.019013 0.091604 -0.789776" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114795 0.0445661 0.001" pos="0.213258 -0.689637 0.618139" quat="0.608197 -0.389731 -0.57926 -0.377709" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0778059 0.0260288 0.001" pos="0.0839768 -0.530036 0.662329" quat="0.325911 0.395474 -0.429586 0.743531" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0928523 0.029877 0.001" pos="0.0896249 -0.64419 0.617864" quat="0.752279 0.172788 -0.209403 -0.600309" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0460285 0.0191226 0.001" pos="-0.145128 -0.666638 0.645645" quat="0.17545 0.0642388 -0.463219 -0.866325" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117936 0.0436418 0.001" pos="0.0146776 -0.437579 0.654119" quat="0.412182 0.193954 0.296371 0.839436" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0553637 0.0240444 0.001" pos="0.238097 -0.722139 0.445552" quat="0.841383 -0.191296 0.429304 -0.266792" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0956293 0.0371832 0.001" pos="0.239215 -0.712295 0.519028" quat="0.788455 -0.324253 -0.148747 -0.501073" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115974 0.0356573 0.001" pos="0.170964 -0.48585 0.68574" quat="0.920762 -0.0122487 -0.29729 0.252322" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0553804 0.0222701 0.001" pos="0.118019 -0.438465 0.648638" quat="0.705446 -0.595493 -0.359059 0.137154" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0869887 0.0346698 0.001" pos="-0.134533 -0.508622 0.673444" quat="0.028753 0.205899 0.196327 0.958246" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0827122 0.0338018 0.001" pos="-0.0226986 -0.810224 0.777852" quat="0.555867 -0.185352 0.182629 -0.789495" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0552024 0.02393 0.001" pos="-0.074909 -0.508581 0.600947" quat="0.523348 -0.0727073 0.115747 0.841085" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0490005 0.0218011 0.001" pos="0.291901 -0.425062 0.495148" quat="0.95453 -0.0794937 0.260285 -0.121677" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117132 0.0380457 0.001" pos="0.0761502 -0.58593 0.687835" quat="0.921516 0.305478 -0.239341 -0.0144065" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0518851 0.0189548 0.001" pos="-0.0374432 -0.694199 0.658553" quat="0.792974 0.508778 -0.189988 -0.276117" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.117341 0.0386237 0.001" pos="0.0994341 -0.418891 0.690871" quat="0.722302 -0.118337 -0.30581 0.608898" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.050121 0.0176896 0.001" pos="-0.049703 -0.463709 0.696901" quat="0.649428 0.18281 0.329559 0.660466" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.117562 0.0362184 0.001" pos="0.143618 -0.787595 0.523892" quat="0.522643 -0.153413 -0.0446612 -0.837445" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110494 0.043486 0.001" pos="0.00508482 -0.314592 0.603937" quat="0.612813 -0.02918 0.204107 0.762856" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0501208 0.0164731 0.001" pos="-0.171329 -0.842142 0.663536" quat="0.0331174 0.00973005 0.0594147 -0.997636" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0642131 0.0254998 0.001" pos="-0.164203 -0.643896 0.679893" quat="0.0142161 0.16223 0.195584 0.967071" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112828 0.0488721 0.001" pos="0.156864 -0.64494 0.649242" quat="0.783337 -0.132014 -0.27433 -0.54194" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0980117 0.0422373 0.001" pos="0.080992 -0.4772 0.743108" quat="0.815328 0.209445 -0.510279 -0.176032" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0687865 0.0280349 0.001" pos="0.0268281 -0.820828 0.650757" quat="0.615236 0.392359 -0.0162407 -0.683575" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0974431 0.032717 0.001" pos="0.18308 -0.359565 0.593447" quat="0.880251 0.0918848 0.264155 0.383324" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.048589 0.0173054 0.001" pos="-0.0148941 -0.511575 0.659868" quat="0.452532 -0.0481487 -0.0647933 -0.888087" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.116966 0.0473058 0.001" pos="-0.223208 -0.834417 0.741282" quat="0.159478 0.227305 -0.361976 0.889872" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0613451 0.0265644 0.001" pos="0.138022 -0.601975 0.652022" quat="0.852902 0.151316 -0.321973 -0.382093" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0428333 0.015 0.001" pos="-0.0992071 -0.720098 0.668163" quat="0.654083 0.000126038 0.176201 -0.735614" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0535973 0.0192373 0.001" pos="0.167726 -0.72316 0.521531" quat="0.268241 -0.466137 0.255243 -0.803501" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0876119 0.0351668 0.001" pos="0.0259809 -0.612498 0.722232" quat="0.721133 0.203744 -0.0864059 0.656498" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0941843 0.0356833 0.001" pos="0.196101 -0.328883 0.484671" quat="0.57422 -0.36632 -0.189641 0.70719" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0768386 0.0273214 0.001" pos="0.216128 -0.587907 0.567563" quat="0.949104 -0.0877232 0.0765808 -0.292646" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0979305 0.0426855 0.001" pos="-0.0378646 -0.555213 0.677328" quat="0.469461 0.151277 -0.428006 -0.75732" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109873 0.0466601 0.001" pos="-0.192903 -0.81949 0.750911" quat="0.123922 -0.0773194 -0.257432 -0.955193" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0420805 0.0152591 0.001" pos="-0.0920006 -0.713966 0.652889" quat="0.839395 -0.0962037 0.0843765 -0.528244" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122388 0.0466053 0.001" pos="-0.150659 -0.457915 0.670825" quat="0.32021 0.0636795 0.238508 0.914617" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0741249 0.0278464 0.001" pos="0.159062 -0.34093 0.495867" quat="0.56513 -0.162112 0.176009 0.789537" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0657997 0.0288094 0.001" pos="-0.059806 -0.654735 0.705899" quat="0.897669 -0.10647 -0.424414 -0.0522323" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117263 0.0475612 0.001" pos="-0.195459 -0.837134 0.731853" quat="0.194506 -0.029524 -0.266362 -0.943582" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0707006 0.0231869 0.001" pos="0.101249 -0.813445 0.708435" quat="0.932367 0.277043 -0.00183526 -0.232239" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0978723 0.03609 0.001" pos="0.167156 -0.353102 0.590476" quat="0.844437 -0.154028 0.118811 0.499085" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0624424 0.0256774 0.001" pos="-0.152595 -0.710863 0.675887" quat="0.315291 -0.044679 0.244814 -0.915785" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.05809 0.0217782 0.001" pos="-0.11402 -0.529326 0.702256" quat="0.0760147 0.0915356 -0.200177 0.972508" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0732054 0.023903 0.001" pos="0.0125311 -0.546173 0.626323" quat="0.597852 -0.0508316 -0.15083 -0.785646" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115599 0.0469269 0.001" pos="0.0760487 -0.436572 0.656507" quat="0.816106 -0.523271 -0.0989926 0.224409" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0991742 0.0354125 0.001" pos="0.0540641 -0.635956 0.666372" quat="0.501301 0.183976 -0.510482 -0.673987" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0491778 0.0216416 0.001" pos="-0.0338617 -0.576144 0.722027" quat="0.820128 -0.239744 -0.339661 -0.39312" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112765 0.05 0.001" pos="0.252473 -0.584647 0.585502" quat="0.85973 0.470391 -0.0762819 -0.183788" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.107752 0.0424703 0.001" pos="0.0688691 -0.37318 0.684594" quat="0.689185 -0.159743 -0.447291 0.547209" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0978072 0.033154 0.001" pos="-0.0628123 -0.840283 0.70035" quat="0.340077 -0.00273888 0.166747 -0.925492" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.117971 0.0406585 0.001" pos="-0.0211848 -0.51457 0.62184" quat="0.1295 0.264197 -0.105461 0.949899" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0715596 0.0216374 0.001" pos="0.0830456 -0.61495 0.694518" quat="0.523812 -0.376542 0.217622 -0.732447" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0780606 0.024273 0.001" pos="0.0789712 -0.545366 0.682498" quat="0.992761 0.0910013 0.0345674 -0.0703538" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0794264 0.0290031 0.001" pos="-0.209356 -0.64653 0.660218" quat="0.0721784 0.0514259 0.305391 0.948094" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0717871 0.0304288 0.001" pos="-0.109133 -0.60525 0.74228" quat="0.526773 0.342389 -0.17145 0.758871" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0606588 0.0201538 0.001" pos="0.086016 -0.427381 0.674301" quat="0.60288 0.506407 0.0922922 0.609565" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0558439 0.0242658 0.001" pos="-0.0970622 -0.729675 0.644167" quat="0.76601 -0.223158 0.259873 -0.543963" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0553054 0.0244529 0.001" pos="0.0267299 -0.529992 0.630176" quat="0.102632 -0.0364327 -0.112766 0.987635" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.107135 0.0335104 0.001" pos="-0.13465 -0.418007 0.666751" quat="0.323273 -0.0333719 -0.0228964 0.94544" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0752518 0.0230333 0.001" pos="0.0753114 -0.458436 0.63867" quat="0.666762 0.255799 -0.123778 0.688966" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111868 0.0377025 0.001" pos="0.155099 -0.633259 0.721285" quat="0.843062 -0.126552 -0.182553 -0.489802" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10408 0.0435033 0.001" pos="0.0197223 -0.69782 0.694485" quat="0.94634 -0.256433 -0.0559141 -0.188566" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0417287 0.0171013 0.001" pos="0.126948 -0.591137 0.573842" quat="0.700796 -0.224703 -0.016636 -0.676844" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0907949 0.0348877 0.001" pos="-0.00937236 -0.877632 0.719738" quat="0.893703 -0.0618854 0.0301969 -0.443344" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0737309 0.0316023 0.001" pos="0.0277661 -0.42606 0.685" quat="0.469894 0.228825 -0.126889 0.843053" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.04181 0.0171708 0.001" pos="0.26083 -0.621959 0.42322" quat="0.856 0.240373 0.457364 -0.0173994" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10307 0.0435055 0.001" pos="-0.091589 -0.755642 0.594847" quat="0.700942 0.236292 -0.0431833 -0.671551" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.111151 0.0435757 0.001" pos="-0.00184167 -0.411592 0.678552" quat="0.755569 -0.0596049 -0.101525 0.644404" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0515496 0.01862 0.001" pos="0.0148301 -0.762688 0.786337" quat="0.359687 0.540196 -0.235257 0.72351" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0656123 0.0268316 0.001" pos="-0.145395 -0.829423 0.73514" quat="0.228874 -0.0284801 -0.171753 -0.957761" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0451955 0.015 0.001" pos="0.0531994 -0.487011 0.633298" quat="0.581582 0.186266 -0.114188 0.7836" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0529718 0.0162748 0.001" pos="-0.163196 -0.877509 0.637888" quat="0.1203 0.32547 -0.28832 -0.892451" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0840685 0.0316628 0.001" pos="0.0184192 -0.364727 0.650366" quat="0.674388 -0.00378197 -0.121066 0.728374" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0940204 0.0378147 0.001" pos="0.147769 -0.338748 0.612458" quat="0.784558 -0.121248 0.0546499 0.605625" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0754327 0.028373 0.001" pos="0.0639775 -0.549178 0.645244" quat="0.0364315 -0.327033 0.133844 -0.934777" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104585 0.0400491 0.001" pos="0.232339 -0.302803 0.583086" quat="0.658478 -0.201952 -0.519428 0.505784" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0896385 0.0284813 0.001" pos="0.19154 -0.476425 0.535367" quat="0.87718 0.221721 0.306281 0.295951" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0858628 0.0360862 0.001" pos="0.143191 -0.747863 0.503633" quat="0.422441 -0.34178 0.270508 -0.794705" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.095395 0.0424159 0.001" pos="0.0549274 -0.480323 0.723508" quat="0.898029 0.375491 0.022471 0.228135" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.062831 0.0278623 0.001" pos="0.175281 -0.664492 0.541795" quat="0.465445 -0.516092 -0.434606 -0.572824" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.111679 0.0362514 0.001" pos="-0.0824276 -0.40709 0.622087" quat="0.143612 0.00355807 -0.0391022 0.988855" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.112686 0.0397617 0.001" pos="0.0696286 -0.824093 0.750963" quat="0.841582 -0.155551 0.00475816 -0.517224" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0628211 0.0262305 0.001" pos="0.0190378 -0.448894 0.695031" quat="0.360109 0.226828 -0.0910679 0.900321" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0651173 0.0288945 0.001" pos="0.135408 -0.478176 0.541366" quat="0.810591 0.0428273 0.16926 0.55898" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120035 0.0375458 0.001" pos="0.295264 -0.747285 0.466614" quat="0.787782 0.38244 -0.209935 -0.434818" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.107604 0.0424473 0.001" pos="0.288667 -0.535723 0.421039" quat="0.837003 -0.188854 0.121113 0.499091" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0777089 0.0264579 0.001" pos="0.00910551 -0.71461 0.773824" quat="0.156137 0.644761 0.0311692 0.747619" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0462507 0.0203276 0.001" pos="0.0339772 -0.52153 0.649917" quat="0.941104 0.304256 0.103181 0.105385" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.072839 0.0315028 0.001" pos="-0.147311 -0.730486 0.668549" quat="0.421506 0.031564 0.107566 -0.89987" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0850861 0.0359975 0.001" pos="-0.187865 -0.881893 0.620221" quat="0.281491 0.163671 0.354072 -0.876703" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.117042 0.0369626 0.001" pos="-0.124694 -0.914419 0.565648" quat="0.280248 0.567683 -0.276174 -0.723136" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0444243 0.015 0.001" pos="-0.0514647 -0.571958 0.705295" quat="0.418853 -0.248676 -0.206354 -0.848611" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0912027 0.0396859 0.001" pos="0.320948 -0.461996 0.520652" quat="0.831761 -0.51267 0.118575 -0.176871" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0754549 0.0319155 0.001" pos="-0.177372 -0.613674 0.700888" quat="0.0582273 0.399563 0.570082 0.715518" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0404649 0.015 0.001" pos="0.01822 -0.405789 0.666763" quat="0.688251 -0.0834082 -0.210977 0.689088" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.11513 0.0450926 0.001" pos="0.100421 -0.329505 0.590775" quat="0.259607 0.29495 0.261188 0.881697" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.124159 0.05 0.001" pos="-0.176912 -0.540432 0.718566" quat="-0.0527827 -0.123631 0.400416 -0.906419" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.118802 0.05 0.001" pos="0.0393361 -0.628418 0.662542" quat="0.6045 0.155211 -0.181794 -0.759895" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.107695 0.0465228 0.001" pos="-0.0773875 -0.517108 0.617397" quat="0.211643 0.0727261 -0.327583 -0.917937" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0915796 0.0297403 0.001" pos="0.225523 -0.567537 0.552003" quat="0.860275 0.488418 -0.0421083 -0.14001" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0736798 0.030789 0.001" pos="-0.0615394 -0.709737 0.734081" quat="0.718066 0.228556 -0.182126 0.631643" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.113557 0.0447649 0.001" pos="-0.0799483 -0.614655 0.76882" quat="0.796051 0.0901339 -0.522141 0.292485" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0442406 0.0166676 0.001" pos="0.252128 -0.579326 0.462534" quat="0.775383 -0.330035 -0.159293 0.514279" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0504636 0.0165133 0.001" pos="-0.0759686 -0.882424 0.633774" quat="0.836264 0.00315073 0.226789 -0.499219" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0526454 0.0184605 0.001" pos="0.00277338 -0.397731 0.648577" quat="0.514085 0.27074 0.316105 0.749996" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0664766 0.0248476 0.001" pos="-0.168839 -0.796252 0.663913" quat="0.00701252 0.138548 0.150493 0.978829" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.087252 0.0367532 0.001" pos="0.0539299 -0.523237 0.722286" quat="0.979906 -0.121783 -0.153016 0.0392427" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0722186 0.0263492 0.001" pos="-0.0747188 -0.722305 0.772825" quat="0.39389 0.580564 0.269167 0.659807" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.089985 0.0304719 0.001" pos="0.228295 -0.481092 0.555194" quat="0.956636 0.0115455 0.10783 0.270344" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0567242 0.0193101 0.001" pos="0.0376599 -0.589887 0.56693" quat="0.430108 -0.167536 0.435502 -0.772837" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0527141 0.0213772 0.001" pos="0.0733532 -0.841111 0.714984" quat="0.859245 0.316979 0.059473 -0.397096" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0654534 0.0236467 0.001" pos="-0.0266766 -0.400001 0.640948" quat="0.412234 -0.0907277 -0.180556 0.888387" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.120356 0.0446056 0.001" pos="0.162941 -0.647702 0.676158" quat="0.806531 -0.241477 -0.106313 -0.52905" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0856283 0.0365217 0.001" pos="0.131281 -0.439783 0.599242" quat="0.675387 -0.0937143 -0.300779 0.666785" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.119101 0.0481423 0.001" pos="0.174875 -0.626538 0.715568" quat="0.888055 -0.167022 -0.197612 -0.380016" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0507089 0.0228151 0.001" pos="0.184898 -0.548392 0.552342" quat="0.981612 0.00886126 0.189031 -0.0250173" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.100595 0.0307296 0.001" pos="0.156035 -0.483659 0.66793" quat="0.901981 -0.103531 -0.335806 0.250891" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0401126 0.015 0.001" pos="-0.0351624 -0.831184 0.715045" quat="0.915547 -0.0940604 0.025834 -0.390204" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0486461 0.0192097 0.001" pos="0.145834 -0.488305 0.555057" quat="0.811058 0.506053 0.252233 0.149913" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0457533 0.0191912 0.001" pos="0.031038 -0.506179 0.659493" quat="0.945473 -0.189915 0.0146365 0.264195" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0823247 0.035199 0.001" pos="0.273166 -0.631291 0.464678" quat="0.953698 -0.259974 -0.032009 0.147816" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.112401 0.0450004 0.001" pos="-0.00705656 -0.668655 0.701179" quat="0.705181 -0.607019 -0.177055 -0.320779" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0699704 0.0282106 0.001" pos="0.209095 -0.576362 0.589491" quat="0.930719 0.266054 -0.0610817 -0.243404" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.108728 0.0362865 0.001" pos="-0.0475899 -0.763873 0.661978" quat="0.813515 -0.334181 0.140494 -0.454728" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0960079 0.036085 0.001" pos="0.171892 -0.440922 0.540635" quat="0.81035 -0.433899 0.0153448 0.393483" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0742552 -0.341342 0.3" quat="0.938349 0 0 -0.345689" material="board"/>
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
    <body name="avocado" pos="0.0357448 -0.381342 0.566266" quat="0.989584 0.143737 -0.00793959 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195747 0.0195747 0.0177973" pos="0 0 -0.00700519" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0124746 0.0124746 0.0155902" pos="0 0 0.0092123" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0228025 -0.00115619 0.00200828 0.0402986" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00115619 0.00200828 0.0402986 -0.00462478 0.00803313 0.0577947" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00462478 0.00803313 0.0577947 -0.0104058 0.0180745 0.0752907" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0179134 -0.0739323 0.611865" xyaxes="-0.995187 -0.0979898 0 0.0176701 -0.179459 0.983607" fovy="69.4"/>
  </worldbody>
</mujoco>
