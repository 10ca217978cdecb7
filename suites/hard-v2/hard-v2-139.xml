<mujoco model="hard-v2-139">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299622" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299622 0.0829448 -0.45242 0.538062" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0829448 -0.45242 0.538062 0.119283 -0.306383 0.637714" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.119283 -0.306383 0.637714 0.137513 -0.2749 0.651473" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.119283 -0.306383 0.637714 0.147036 -0.280149 0.674442" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0829448 -0.45242 0.538062 0.161543 -0.304301 0.647006" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.161543 -0.304301 0.647006 0.183846 -0.287275 0.677248" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.161543 -0.304301 0.647006 0.164645 -0.28054 0.659938" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0829448 -0.45242 0.538062 0.0696417 -0.44644 0.71144" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0696417 -0.44644 0.71144 0.0763341 -0.46499 0.825903" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0696417 -0.44644 0.71144 0.119208 -0.404654 0.832504" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.299622 -0.0478707 -0.466542 0.467672" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0478707 -0.466542 0.467672 -0.0393023 -0.420704 0.587887" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0393023 -0.420704 0.587887 -0.0679028 -0.361497 0.640752" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0393023 -0.420704 0.587887 -0.071893 -0.40033 0.658146" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0393023 -0.420704 0.587887 -0.0759037 -0.393738 0.676403" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0478707 -0.466542 0.467672 -0.0766076 -0.383465 0.544029" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0766076 -0.383465 0.544029 -0.129395 -0.330575 0.581329" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0766076 -0.383465 0.544029 -0.123415 -0.32052 0.580179" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0766076 -0.383465 0.544029 -0.0781629 -0.30874 0.581887" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0478707 -0.466542 0.467672 -0.0412852 -0.397435 0.580539" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0412852 -0.397435 0.580539 -0.0804334 -0.325159 0.630225" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0412852 -0.397435 0.580539 -0.065542 -0.315233 0.617165" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.299622 -0.0311181 -0.560361 0.447399" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0311181 -0.560361 0.447399 -0.045464 -0.519408 0.54039" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.045464 -0.519408 0.54039 -0.0899884 -0.50096 0.587781" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.045464 -0.519408 0.54039 -0.0744836 -0.46979 0.582284" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.045464 -0.519408 0.54039 -0.0849843 -0.517986 0.609617" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0311181 -0.560361 0.447399 -0.127011 -0.537623 0.514317" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.127011 -0.537623 0.514317 -0.188118 -0.485847 0.538685" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.127011 -0.537623 0.514317 -0.203087 -0.50241 0.527846" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.127011 -0.537623 0.514317 -0.179276 -0.49192 0.534747" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.299622 0.132321 -0.640507 0.51948" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.132321 -0.640507 0.51948 0.207774 -0.826822 0.617526" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.207774 -0.826822 0.617526 0.26674 -0.90111 0.734861" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.207774 -0.826822 0.617526 0.304704 -0.896922 0.720518" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.132321 -0.640507 0.51948 0.241209 -0.616431 0.689271" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.241209 -0.616431 0.689271 0.277854 -0.645973 0.817472" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.241209 -0.616431 0.689271 0.277963 -0.561081 0.815043" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0754171 -0.449036 0.63617 0.0188625 -0.385477 0.629638" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0801049 0.0330459 0.001" pos="0.327308 -0.633997 0.837025" quat="0.849762 -0.266748 -0.136032 -0.433872" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0730721 0.0301461 0.001" pos="-0.0476222 -0.46835 0.700954" quat="0.762012 -0.122864 -0.352526 -0.52912" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0571708 0.0246937 0.001" pos="0.220242 -0.246213 0.634239" quat="0.897328 0.0176505 0.258454 0.357342" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0904398 0.0403914 0.001" pos="-0.18552 -0.301656 0.501865" quat="0.287235 -0.323249 0.209757 0.876931" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0728716 0.0264519 0.001" pos="0.158896 -0.206702 0.632657" quat="0.751082 -0.193223 0.0961895 0.62393" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.103304 0.0370645 0.001" pos="-0.190619 -0.279081 0.496094" quat="0.360324 -0.314622 0.237088 0.845558" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0508816 0.0211868 0.001" pos="-0.142624 -0.315428 0.610783" quat="0.119408 -0.117269 0.319805 0.932585" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0859431 0.0258455 0.001" pos="0.360815 -0.894401 0.709091" quat="0.98793 -0.138216 0.0696605 0.00623439" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0404185 0.015 0.001" pos="0.321813 -0.897036 0.730216" quat="0.985475 0.160379 0.0473442 0.0295936" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0872779 0.0355217 0.001" pos="-0.126846 -0.262817 0.563741" quat="0.419768 -0.311284 0.15218 0.838891" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.100252 0.0393987 0.001" pos="-0.0813843 -0.215631 0.557488" quat="0.822017 0.0814354 0.172898 0.536435" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.119785 0.0370088 0.001" pos="-0.1812 -0.470393 0.643528" quat="0.236512 -0.07269 0.216097 -0.9445" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.109047 0.0485583 0.001" pos="0.0816735 -0.185505 0.720896" quat="0.446563 0.192669 -0.042764 0.872715" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.109352 0.0447893 0.001" pos="-0.198333 -0.531871 0.539317" quat="0.0872702 0.198633 -0.167071 -0.961778" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0959654 0.0334293 0.001" pos="0.285983 -0.749002 0.787137" quat="0.754464 -0.0698598 0.0675313 -0.64911" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.118069 0.05 0.001" pos="-0.123053 -0.515805 0.674482" quat="0.505907 -0.0316116 -0.287123 -0.812785" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0953123 0.0365478 0.001" pos="-0.129129 -0.307006 0.70693" quat="0.192551 0.417984 -0.296323 0.836902" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0907965 0.0386232 0.001" pos="0.115401 -0.374671 0.862288" quat="0.799537 0.21532 -0.0870512 0.553896" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0674535 0.0221412 0.001" pos="0.0824576 -0.4486 0.890719" quat="0.184298 -0.498567 0.223374 -0.817049" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0519587 0.0178434 0.001" pos="0.0898215 -0.439479 0.881566" quat="0.347474 -0.399777 -0.0831852 -0.844109" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121615 0.0388399 0.001" pos="-0.145963 -0.616367 0.601984" quat="0.448311 -0.129951 -0.0433554 -0.883317" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0746777 0.0331993 0.001" pos="-0.153096 -0.499446 0.59532" quat="0.0428154 -0.158788 0.428657 -0.888373" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.122427 0.0467107 0.001" pos="-0.00349093 -0.500623 0.708118" quat="0.81132 -0.0963608 -0.376292 -0.436896" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0672702 0.0298574 0.001" pos="0.312871 -0.840766 0.749755" quat="0.917606 -0.0693942 -0.26457 0.28842" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0923828 0.030498 0.001" pos="0.308944 -0.984912 0.686403" quat="0.75987 0.36533 0.000813785 -0.537708" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0707 0.0288788 0.001" pos="-0.0180003 -0.345793 0.695695" quat="0.716912 0.54576 0.0165758 0.433484" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105127 0.040927 0.001" pos="-0.268026 -0.541124 0.442541" quat="0.149864 0.369725 0.0240568 -0.91666" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0400382 0.0164065 0.001" pos="-0.0936762 -0.306246 0.614814" quat="0.733337 0.367097 -0.282863 0.497439" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0815134 0.0347838 0.001" pos="0.241905 -0.960576 0.727661" quat="0.552716 0.042229 -0.378528 -0.741241" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0617461 0.021461 0.001" pos="0.00337031 -0.466085 0.849674" quat="0.0482694 -0.14937 -0.260127 -0.952729" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.113657 0.0429833 0.001" pos="0.146014 -0.365081 0.85753" quat="0.795361 0.375856 0.0041527 0.475516" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.110613 0.0347761 0.001" pos="0.390854 -0.882004 0.731819" quat="0.817998 0.570012 0.0535739 0.0556391" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.069746 0.0310764 0.001" pos="-0.24339 -0.503148 0.600552" quat="0.0832604 -0.408612 0.0650897 -0.906569" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0411916 0.015 0.001" pos="0.310878 -0.66927 0.769048" quat="0.91999 0.233247 -0.0180044 -0.314468" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0662771 0.0208595 0.001" pos="0.331581 -0.857669 0.638518" quat="0.954385 -0.226251 0.181362 0.0711826" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0505732 0.0183399 0.001" pos="0.211872 -0.921979 0.667698" quat="0.551821 -0.151022 0.255407 -0.779393" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.107383 0.0381188 0.001" pos="0.234131 -0.414422 0.803" quat="0.990422 0.125938 0.0514386 -0.0236177" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.07198 0.0217124 0.001" pos="0.246755 -0.724472 0.816415" quat="0.582948 -0.0622853 -0.0380016 -0.809227" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0553966 0.0209427 0.001" pos="0.00825011 -0.476841 0.780757" quat="0.139695 -0.152006 0.141686 -0.968145" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0997581 0.0331908 0.001" pos="0.174258 -0.495801 0.866869" quat="0.812456 -0.312887 -0.0503415 -0.489371" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0932263 0.041592 0.001" pos="-0.100998 -0.235844 0.54833" quat="0.766256 0.0858398 0.23159 0.593169" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0479638 0.0209724 0.001" pos="-0.200212 -0.445733 0.511728" quat="0.669602 -0.0347835 0.13379 0.729742" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0800599 0.0304211 0.001" pos="-0.0813272 -0.326147 0.725275" quat="0.339358 -0.616551 -0.33608 -0.625901" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0799151 0.0277875 0.001" pos="0.0890792 -0.21048 0.700642" quat="0.398582 0.297454 -0.0071361 0.867527" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0757263 0.0325333 0.001" pos="-0.09419 -0.487727 0.633524" quat="0.46691 -0.147992 -0.0674025 -0.869224" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0561496 0.0198926 0.001" pos="-0.0803516 -0.267115 0.589077" quat="0.687689 -0.166306 0.261729 0.656448" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0483568 0.0214475 0.001" pos="-0.0860079 -0.564815 0.579203" quat="0.51903 0.0850533 -0.504296 -0.684879" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0486454 0.0158616 0.001" pos="0.334328 -0.586155 0.82142" quat="0.913884 -0.349794 -0.0321046 -0.203541" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0485739 0.017376 0.001" pos="0.326009 -0.899111 0.717892" quat="0.981334 0.174043 0.0752018 -0.0321954" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.114231 0.0444097 0.001" pos="-0.211953 -0.38459 0.570749" quat="0.593569 0.300157 0.0883252 0.741471" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0654168 0.0225938 0.001" pos="0.17743 -0.434497 0.775972" quat="0.985356 0.150053 0.0189125 -0.0787351" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123951 0.0473375 0.001" pos="-0.279534 -0.500244 0.443805" quat="-0.173607 0.288874 -0.503984 -0.795244" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0658364 0.0273163 0.001" pos="-0.0278106 -0.446813 0.641697" quat="0.880567 -0.0476891 -0.443992 0.15874" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.106911 0.0385428 0.001" pos="0.193209 -0.726776 0.828683" quat="0.38401 -0.188582 0.0484893 -0.902564" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.079045 0.0354395 0.001" pos="-0.0297162 -0.456381 0.630509" quat="0.823491 0.139767 -0.364709 0.41148" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100927 0.0380992 0.001" pos="-0.192662 -0.530431 0.545191" quat="0.0915952 0.19767 -0.17806 -0.9596" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.048099 0.0198792 0.001" pos="0.260441 -0.889791 0.622172" quat="0.866088 0.216758 0.125487 -0.432621" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.062773 0.0271577 0.001" pos="-0.121243 -0.380769 0.584283" quat="0.147264 -0.122947 0.14521 0.970624" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0900465 0.0390109 0.001" pos="0.27159 -0.750693 0.822884" quat="0.66313 -0.174476 0.148634 -0.712548" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0768507 0.02794 0.001" pos="-0.0171863 -0.287917 0.626789" quat="0.791847 0.37501 0.266524 0.401635" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.109733 0.047803 0.001" pos="-0.162328 -0.334166 0.573269" quat="0.217583 -0.187166 0.0905959 0.953635" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0894858 0.032816 0.001" pos="-0.181021 -0.339976 0.654305" quat="0.0498792 -0.127146 0.175168 -0.975019" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.050651 0.0223604 0.001" pos="0.311772 -0.959517 0.702029" quat="0.714509 -0.208113 0.360809 -0.562123" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.080254 0.0265482 0.001" pos="-0.168162 -0.473544 0.540765" quat="0.0670886 -0.291815 -0.283728 0.910957" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0405549 0.0170871 0.001" pos="-0.0875908 -0.326973 0.62409" quat="0.211312 0.60498 -0.175404 0.747382" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0533902 0.0205888 0.001" pos="-0.0554348 -0.467329 0.647921" quat="0.760957 -0.245378 -0.578131 -0.162784" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0545573 0.0187511 0.001" pos="0.324617 -0.930995 0.710461" quat="0.950596 -0.111379 0.208131 -0.201604" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0918434 0.0300229 0.001" pos="-0.218175 -0.357811 0.539935" quat="0.0464824 0.168332 -0.167619 -0.970262" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108732 0.0483497 0.001" pos="-0.0705263 -0.238918 0.486126" quat="0.726669 0.0355236 0.50341 0.466121" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0603527 0.026045 0.001" pos="-0.141878 -0.5617 0.591971" quat="0.291194 0.120949 -0.12724 -0.940419" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0811263 0.0358468 0.001" pos="-0.0996046 -0.396188 0.525787" quat="0.5651 -0.223598 0.21786 0.763677" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.112773 0.0360332 0.001" pos="-0.0860837 -0.383373 0.556889" quat="0.634278 -0.174372 -0.150829 0.737927" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0624053 0.0248226 0.001" pos="-0.166294 -0.473443 0.596017" quat="0.447793 0.510269 -0.180043 0.711822" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0677741 0.0258991 0.001" pos="-0.0338406 -0.322647 0.636779" quat="0.874136 -0.0117578 -0.477375 0.0886646" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0506507 0.0179349 0.001" pos="-0.185277 -0.35635 0.604196" quat="0.248242 -0.11302 -0.282881 -0.919555" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103866 0.0377468 0.001" pos="0.0963499 -0.211145 0.74296" quat="0.300157 0.486575 0.0458327 0.819176" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0898208 0.0397481 0.001" pos="-0.0497542 -0.420067 0.632761" quat="0.768376 -0.252058 -0.454408 0.373603" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0842365 0.0280427 0.001" pos="0.356662 -0.864419 0.745096" quat="0.959995 -0.206109 -0.109711 0.154572" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103672 0.0315084 0.001" pos="-0.232349 -0.334986 0.5459" quat="-0.00907737 0.129798 -0.286281 -0.94927" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0469444 0.0192928 0.001" pos="-0.0374863 -0.308447 0.662278" quat="0.889181 -0.00635012 -0.37276 0.265268" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106396 0.0382451 0.001" pos="-0.2364 -0.349704 0.61364" quat="0.121779 -0.140756 0.00391608 -0.982518" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102956 0.0405894 0.001" pos="0.330374 -0.645796 0.878211" quat="0.843069 0.106753 -0.365674 -0.379634" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0530617 0.0183882 0.001" pos="0.286349 -0.808991 0.685872" quat="0.861587 0.263749 -0.128734 0.414164" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0760445 0.0242107 0.001" pos="0.161824 -0.491293 0.831716" quat="0.984642 0.0466431 -0.0777203 -0.149214" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0798518 0.0353325 0.001" pos="-0.267718 -0.521707 0.573587" quat="0.170566 -0.211863 0.0957011 -0.957529" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.042723 0.015 0.001" pos="0.123908 -0.436211 0.834739" quat="0.947612 0.133856 -0.111549 0.267715" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.067863 0.0302822 0.001" pos="-0.126065 -0.340675 0.638834" quat="0.38212 -0.164636 -0.0851104 0.905337" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0539632 0.0167048 0.001" pos="0.174855 -0.319747 0.735978" quat="0.358425 -0.564862 -0.0699412 -0.73998" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.117319 0.0366789 0.001" pos="-0.0308253 -0.209736 0.588695" quat="0.785584 -0.265169 0.0110922 0.558945" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0934973 0.0355693 0.001" pos="0.288461 -0.544505 0.838283" quat="0.732277 0.223242 -0.115684 0.632891" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.122895 0.0409958 0.001" pos="0.16702 -0.568009 0.835376" quat="0.90986 -0.0356137 -0.0270973 -0.412495" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.058376 0.0235247 0.001" pos="-0.185908 -0.442845 0.598099" quat="0.634406 0.335542 -0.307783 0.624669" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0449686 0.0171121 0.001" pos="-0.0539346 -0.306502 0.680682" quat="0.849057 -0.00640631 -0.496845 0.179461" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.10562 0.0358332 0.001" pos="-0.182477 -0.565592 0.565346" quat="0.225318 0.0450967 0.293968 -0.927783" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0922519 0.0326448 0.001" pos="-0.197324 -0.394751 0.606468" quat="0.189129 -0.213158 0.0757732 -0.955538" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0734427 0.0257696 0.001" pos="0.316867 -0.633729 0.832653" quat="0.865931 0.115632 -0.333316 -0.354533" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0570285 0.0185301 0.001" pos="-0.101077 -0.327098 0.665749" quat="0.553333 -0.138128 -0.0706394 0.818385" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0457943 0.0156072 0.001" pos="-0.244795 -0.518651 0.486705" quat="0.227448 0.324409 0.214233 -0.892822" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0937562 0.0305127 0.001" pos="0.245254 -0.269956 0.631685" quat="0.977803 0.0761163 0.190395 0.0431019" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.096372 0.0409879 0.001" pos="0.213577 -0.402762 0.778762" quat="0.968457 0.226559 0.094012 0.0438571" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.064564 0.0274002 0.001" pos="-0.141651 -0.343017 0.677805" quat="-0.0160148 -0.339169 0.371684 -0.864036" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.087198 0.0313611 0.001" pos="-0.172975 -0.391128 0.652081" quat="0.0392117 -0.0674979 0.173865 0.981671" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0752185 0.0323144 0.001" pos="0.273647 -0.802092 0.726193" quat="0.797623 -0.130629 -0.518575 0.278951" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0591045 0.0262099 0.001" pos="-0.0865043 -0.259574 0.600541" quat="0.864974 0.0294352 -0.142494 0.480259" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0686131 0.0219819 0.001" pos="0.0107533 -0.424463 0.858274" quat="0.325997 -0.039471 -0.673927 0.661809" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0978927 0.0356623 0.001" pos="0.0945416 -0.205216 0.61549" quat="0.402611 -0.169188 0.100805 0.893934" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0999226 0.0360062 0.001" pos="-0.157161 -0.396976 0.484695" quat="0.613362 -0.412515 -0.122183 0.662336" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0680142 0.0261113 0.001" pos="-0.141821 -0.333566 0.582115" quat="0.107448 -0.187405 0.00648317 0.976367" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0461521 0.0175218 0.001" pos="0.233623 -0.521808 0.830247" quat="0.364963 0.0652653 -0.177617 0.911589" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0897451 0.0339457 0.001" pos="0.394959 -0.913899 0.670147" quat="0.945284 -0.193062 0.260986 -0.0324287" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0837706 0.0253607 0.001" pos="0.112958 -0.336978 0.740458" quat="0.779063 0.145814 0.204487 0.574442" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0613539 0.0216525 0.001" pos="-0.248611 -0.510657 0.508834" quat="0.142066 0.16056 0.095857 -0.972033" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0471839 0.0199792 0.001" pos="0.146714 -0.457773 0.779984" quat="0.960483 -0.0231391 -0.0672635 -0.269097" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0460675 0.015 0.001" pos="-0.184729 -0.450991 0.491828" quat="0.625389 -0.192935 0.336061 0.677294" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.122072 0.05 0.001" pos="0.193794 -0.382047 0.734333" quat="0.724212 0.467755 -0.497278 -0.0971417" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.043253 0.015 0.001" pos="-0.0796812 -0.32506 0.688473" quat="0.711221 0.0249235 -0.702053 0.025792" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0537025 0.0208771 0.001" pos="0.140761 -0.342128 0.817222" quat="0.811866 0.0863709 0.166539 0.552883" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0782575 0.0262957 0.001" pos="0.16384 -0.899176 0.712278" quat="0.267455 -0.259891 -0.0674265 -0.925407" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0726415 0.0289052 0.001" pos="-0.0621913 -0.468092 0.711618" quat="0.72056 -0.118169 -0.332123 -0.597096" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0401728 0.015 0.001" pos="-0.128421 -0.278603 0.544655" quat="0.553858 -0.384543 0.0708917 0.73508" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0787849 0.0255188 0.001" pos="0.151547 -0.330838 0.748324" quat="0.662601 -0.340175 -0.371091 -0.554556" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.117737 0.0493666 0.001" pos="-0.160559 -0.372979 0.689008" quat="0.0538378 -0.556763 0.0816517 -0.824893" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0936823 0.0377859 0.001" pos="-0.0690463 -0.26004 0.6162" quat="0.834913 0.0195861 -0.248487 0.490704" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.098288 0.0367877 0.001" pos="-0.243765 -0.561739 0.492259" quat="0.165839 0.106581 0.08984 -0.976251" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0889407 0.0307435 0.001" pos="0.177241 -0.81504 0.732829" quat="0.222489 0.493839 -0.108375 0.833592" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0827425 0.0318105 0.001" pos="0.00659864 -0.249518 0.622726" quat="0.919303 0.154647 0.0297277 0.360669" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0701805 0.0315182 0.001" pos="-0.156976 -0.346134 0.658646" quat="0.067736 -0.567304 0.0424928 -0.819617" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.10528 0.0419233 0.001" pos="0.146293 -0.37132 0.824789" quat="0.850659 -0.278266 -0.306348 0.32419" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.114902 0.0392278 0.001" pos="0.199309 -0.283551 0.779993" quat="0.783076 -0.156676 -0.594881 -0.0914394" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.12254 0.0406677 0.001" pos="-0.0353519 -0.380473 0.769771" quat="0.779911 -0.0364869 -0.617692 -0.0941491" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0769201 0.024279 0.001" pos="0.104509 -0.315676 0.827289" quat="0.498028 0.430966 0.486457 0.574104" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0633277 0.0252947 0.001" pos="0.277888 -0.502981 0.759386" quat="0.690385 -0.313943 -0.148991 0.634516" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.118006 0.0465674 0.001" pos="-0.192346 -0.346905 0.639058" quat="0.128621 -0.178731 -0.402373 0.888599" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.043045 0.015 0.001" pos="0.267154 -0.539949 0.725007" quat="0.77504 0.0542774 0.174367 0.604949" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0940362 0.0327746 0.001" pos="-0.0676928 -0.250094 0.496407" quat="0.491308 -0.552095 -0.0474247 0.671981" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.116031 0.0420613 0.001" pos="0.223339 -0.235789 0.562935" quat="0.854288 0.326667 0.402437 0.03905" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0747183 0.0243895 0.001" pos="-0.137486 -0.45295 0.662641" quat="0.307957 0.0218507 -0.297902 -0.903294" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0524366 0.0167253 0.001" pos="-0.120426 -0.280637 0.542447" quat="0.701655 -0.0774779 0.269908 0.654848" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.107478 0.0368358 0.001" pos="0.31545 -1.01453 0.688056" quat="0.715755 -0.177662 0.331241 -0.588566" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0769827 0.0242295 0.001" pos="-0.0120063 -0.255664 0.547977" quat="0.856677 0.354306 0.30185 0.222393" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0580156 0.0201653 0.001" pos="-0.0928965 -0.307463 0.684415" quat="0.351161 0.435163 -0.443148 0.700671" material="leaf"/>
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
    <body name="avocado" pos="0.0174637 -0.370802 0.529393" quat="0.999985 0.00459716 0.002868 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180338 0.0180338 0.021135" pos="0 0 -0.00136253" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166312 0.0166312 0.0207057" pos="0 0 0.00179182" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0204975 9.14889e-05 -0.00152816 0.047126" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="9.14889e-05 -0.00152816 0.047126 0.000365955 -0.00611265 0.0737545" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000365955 -0.00611265 0.0737545 0.0008234 -0.0137535 0.100383" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0113862 -0.0210315 0.565352" xyaxes="-0.999095 -0.0425396 0 0.0045127 -0.105986 0.994357" fovy="69.4"/>
  </worldbody>
</mujoco>
