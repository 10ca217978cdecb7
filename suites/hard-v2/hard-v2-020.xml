<mujoco model="hard-v2-020">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.345099" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.345099 -0.0265322 -0.606029 0.476984" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0265322 -0.606029 0.476984 -0.119901 -0.622094 0.56525" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.119901 -0.622094 0.56525 -0.169307 -0.593695 0.634259" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.119901 -0.622094 0.56525 -0.204772 -0.59592 0.595297" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.119901 -0.622094 0.56525 -0.215331 -0.64056 0.590986" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0265322 -0.606029 0.476984 -0.00812472 -0.594118 0.588902" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.00812472 -0.594118 0.588902 0.000564603 -0.613945 0.658599" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.00812472 -0.594118 0.588902 -0.0212273 -0.550277 0.65387" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0265322 -0.606029 0.476984 -0.0991988 -0.681109 0.515226" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0991988 -0.681109 0.515226 -0.180559 -0.683327 0.549628" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0991988 -0.681109 0.515226 -0.150145 -0.703354 0.583405" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0991988 -0.681109 0.515226 -0.172208 -0.706373 0.524654" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.345099 0.054427 -0.591478 0.530232" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.054427 -0.591478 0.530232 0.122352 -0.705061 0.634918" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.122352 -0.705061 0.634918 0.176222 -0.720242 0.74184" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.122352 -0.705061 0.634918 0.127093 -0.743564 0.734247" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.054427 -0.591478 0.530232 0.16311 -0.595576 0.609752" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.16311 -0.595576 0.609752 0.247893 -0.579324 0.632741" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.16311 -0.595576 0.609752 0.244088 -0.634617 0.648337" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.16311 -0.595576 0.609752 0.245738 -0.588387 0.625374" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.054427 -0.591478 0.530232 0.0249795 -0.590569 0.660928" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0249795 -0.590569 0.660928 0.041259 -0.596813 0.758679" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0249795 -0.590569 0.660928 -0.0280919 -0.589064 0.72828" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0249795 -0.590569 0.660928 -0.0293974 -0.556706 0.745065" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.345099 0.0809713 -0.518038 0.522335" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0809713 -0.518038 0.522335 0.0919351 -0.456201 0.629971" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0919351 -0.456201 0.629971 0.071082 -0.430139 0.714236" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0919351 -0.456201 0.629971 0.0916551 -0.433621 0.7114" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0919351 -0.456201 0.629971 0.0824005 -0.43068 0.703736" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0809713 -0.518038 0.522335 0.145248 -0.424607 0.605762" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.145248 -0.424607 0.605762 0.202684 -0.377114 0.688394" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.145248 -0.424607 0.605762 0.196526 -0.347482 0.629713" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.345099 -0.000121537 -0.414831 0.548472" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.000121537 -0.414831 0.548472 -0.0386593 -0.37628 0.672171" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0386593 -0.37628 0.672171 -0.0476827 -0.33692 0.706634" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0386593 -0.37628 0.672171 -0.0592868 -0.379982 0.768586" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0386593 -0.37628 0.672171 -0.0697082 -0.378442 0.750775" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.000121537 -0.414831 0.548472 -0.0862519 -0.342449 0.65333" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0862519 -0.342449 0.65333 -0.0923713 -0.334932 0.671183" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0862519 -0.342449 0.65333 -0.0940574 -0.33345 0.656104" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0862519 -0.342449 0.65333 -0.100947 -0.334399 0.658622" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.000121537 -0.414831 0.548472 -0.0357306 -0.326888 0.616959" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.345099 -0.0711476 -0.50762 0.535446" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0711476 -0.50762 0.535446 -0.0755161 -0.470033 0.673583" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0755161 -0.470033 0.673583 -0.0481282 -0.426993 0.749463" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0755161 -0.470033 0.673583 -0.0520131 -0.444402 0.757986" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0711476 -0.50762 0.535446 -0.0476259 -0.493418 0.658852" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.0476259 -0.493418 0.658852 -0.0558429 -0.499314 0.743321" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.0476259 -0.493418 0.658852 -0.0632771 -0.489017 0.747007" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.0476259 -0.493418 0.658852 -0.0648768 -0.509944 0.754379" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="-0.0711476 -0.50762 0.535446 -0.131864 -0.408357 0.617466" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="-0.131864 -0.408357 0.617466 -0.19718 -0.382621 0.675336" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="-0.131864 -0.408357 0.617466 -0.147116 -0.353644 0.691325" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="-0.131864 -0.408357 0.617466 -0.148921 -0.338362 0.630271" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="-0.0292692 -0.385673 0.64203 0.0443563 -0.316098 0.643285" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0467837 0.0175623 0.001" pos="0.0592489 -0.606139 0.649059" quat="0.979192 -0.187348 -0.0778124 0.00534833" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0974344 0.0397129 0.001" pos="-0.0981719 -0.658399 0.688871" quat="0.18108 -0.167705 0.144064 -0.958296" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0438674 0.0168282 0.001" pos="0.0409415 -0.539086 0.747854" quat="0.733472 -0.00183623 -0.209305 0.646689" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0676838 0.0230731 0.001" pos="0.00700477 -0.620134 0.796394" quat="0.797912 -0.274901 -0.388926 -0.369462" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.106703 0.0419556 0.001" pos="-0.181401 -0.532572 0.744295" quat="0.103949 0.0119328 -0.26179 -0.959436" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0536024 0.0177113 0.001" pos="-0.127036 -0.483014 0.765213" quat="0.201453 0.0798738 -0.00488903 0.976224" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.093756 0.0380224 0.001" pos="-0.226981 -0.727087 0.468721" quat="0.146286 0.401332 -0.185832 -0.884873" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0786951 0.0322534 0.001" pos="-0.173811 -0.744299 0.590186" quat="0.268128 -0.481244 0.0936608 -0.829301" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0419648 0.015 0.001" pos="-0.206549 -0.553646 0.56375" quat="0.567863 -0.125762 0.223277 0.782217" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106055 0.0375043 0.001" pos="-0.022293 -0.498639 0.682952" quat="0.22222 -0.0938482 -0.0296809 -0.970015" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.107964 0.0446026 0.001" pos="0.274626 -0.463963 0.643294" quat="0.720072 0.354469 0.203158 0.56087" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.049145 0.0173813 0.001" pos="-0.00282014 -0.386218 0.729485" quat="0.910321 0.156477 0.224453 0.310566" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0644663 0.0259829 0.001" pos="0.0307308 -0.37584 0.685553" quat="0.406458 -0.0251776 0.0526751 0.911802" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0994112 0.0388732 0.001" pos="-0.22768 -0.466926 0.742279" quat="0.528599 -0.258617 -0.205024 -0.78209" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.079727 0.0254711 0.001" pos="0.010457 -0.470207 0.736279" quat="0.0219498 -0.265973 0.607755 -0.747937" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0983956 0.0411861 0.001" pos="0.225874 -0.739144 0.650122" quat="0.704196 0.0275443 -0.0907789 -0.70364" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.12145 0.0402382 0.001" pos="-0.0552547 -0.468352 0.705272" quat="0.0798641 -0.097699 0.433457 -0.892296" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118218 0.0495378 0.001" pos="-0.17453 -0.239242 0.633121" quat="0.545153 -0.307522 -0.0841427 0.775344" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.109187 0.042222 0.001" pos="-0.284035 -0.682858 0.635065" quat="0.390765 -0.16785 -0.021092 -0.904812" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100246 0.0329801 0.001" pos="-0.128191 -0.507193 0.806698" quat="0.149298 -0.421399 0.265211 -0.854281" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.105164 0.0442657 0.001" pos="-0.0174114 -0.506275 0.695734" quat="0.624842 0.222794 -0.179019 0.726559" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0778036 0.0318734 0.001" pos="-0.0734029 -0.310741 0.665657" quat="0.92771 -0.0792439 -0.039657 0.362632" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0850722 0.0273221 0.001" pos="-0.0256447 -0.493352 0.820915" quat="0.773845 -0.116191 -0.388251 -0.486748" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.106892 0.033393 0.001" pos="0.0188327 -0.45041 0.753737" quat="0.745372 -0.311252 -0.342346 0.479939" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0970202 0.0302879 0.001" pos="0.163096 -0.825517 0.718688" quat="0.693014 0.219209 -0.295839 -0.619805" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0833729 0.0310196 0.001" pos="-0.220332 -0.651849 0.546962" quat="0.244154 -0.0106783 0.259922 0.934192" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0434066 0.0187659 0.001" pos="-0.248361 -0.649254 0.543606" quat="0.175419 0.431823 0.179582 -0.866318" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0845822 0.030812 0.001" pos="-0.251248 -0.595318 0.662991" quat="0.113402 0.491616 0.2455 0.827758" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0445715 0.0182607 0.001" pos="-0.0652915 -0.635078 0.721372" quat="0.410238 0.139565 -0.160379 -0.886851" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112547 0.0475381 0.001" pos="-0.0755976 -0.490725 0.645764" quat="0.387064 -0.184191 0.035875 0.902756" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0938909 0.0401784 0.001" pos="0.294412 -0.357149 0.674975" quat="0.972451 -0.0819039 -0.210157 -0.0588539" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0590153 0.0259198 0.001" pos="0.0296869 -0.668073 0.770796" quat="0.544588 -0.359583 0.271999 -0.707206" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0770446 0.027868 0.001" pos="-0.235742 -0.562122 0.59261" quat="0.434392 0.0414922 -0.0579089 0.897902" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0754693 0.0300587 0.001" pos="0.0159566 -0.309379 0.687829" quat="0.881348 -0.0709031 -0.459569 0.0836405" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0953325 0.038922 0.001" pos="0.019574 -0.584006 0.84009" quat="0.848983 -0.0339822 -0.500596 -0.165763" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.058544 0.0202762 0.001" pos="-0.0202428 -0.639477 0.72215" quat="0.376659 -0.0961478 -0.21589 -0.895698" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100564 0.0412688 0.001" pos="0.0257178 -0.33571 0.67386" quat="0.512722 -0.116755 -0.0668445 0.847948" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0902682 0.0288271 0.001" pos="0.0647334 -0.357796 0.629049" quat="0.890656 0.224971 -0.282573 0.276176" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106994 0.0394104 0.001" pos="-0.224702 -0.632351 0.456837" quat="0.175679 -0.378441 -0.123677 0.900346" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0904682 0.0364101 0.001" pos="-0.209718 -0.626522 0.678468" quat="0.335958 -0.444564 -0.355821 -0.750258" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124579 0.0488552 0.001" pos="-0.0684386 -0.386305 0.723153" quat="0.302102 -0.499526 -0.249108 -0.772757" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100235 0.0360469 0.001" pos="-0.0943004 -0.354399 0.712309" quat="0.179034 -0.462401 -0.0767596 -0.865009" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0989798 0.0342701 0.001" pos="-0.199716 -0.58378 0.691194" quat="0.498113 0.35377 -0.537728 0.581015" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106902 0.0428105 0.001" pos="0.0437931 -0.716302 0.774417" quat="0.70636 -0.124947 -0.00353172 -0.696729" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0609145 0.0255584 0.001" pos="-0.166041 -0.667812 0.638727" quat="0.419072 -0.41103 0.124617 -0.79994" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0507459 0.0178102 0.001" pos="0.134333 -0.752051 0.780859" quat="0.223239 -0.366621 0.116642 -0.895627" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0712597 0.0278016 0.001" pos="-0.248614 -0.644653 0.67046" quat="-0.0923098 -0.546402 0.18069 -0.812573" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0486809 0.0197971 0.001" pos="0.25102 -0.594649 0.676074" quat="0.845947 0.16402 -0.503828 0.0602435" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0686715 0.0230531 0.001" pos="0.0354951 -0.527547 0.777675" quat="0.738187 0.507538 -0.156822 0.415802" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0983906 0.0380851 0.001" pos="-0.0489675 -0.615644 0.742272" quat="0.490159 -0.370706 -0.222991 -0.756701" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124421 0.0376105 0.001" pos="-0.0595498 -0.422991 0.719578" quat="0.591259 -0.205618 -0.113709 0.771495" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0577995 0.0201795 0.001" pos="-0.213809 -0.54322 0.606481" quat="0.40984 -0.162425 0.11259 0.89049" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0430555 0.0169482 0.001" pos="0.163177 -0.788843 0.729973" quat="0.76338 0.47751 -0.195008 -0.388854" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0493196 0.0207502 0.001" pos="-0.0528196 -0.280088 0.577115" quat="0.599344 -0.0593106 0.436438 0.668424" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.102428 0.0424963 0.001" pos="0.274387 -0.6222 0.722369" quat="0.739401 -0.429174 -0.324552 -0.404675" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0966137 0.0300122 0.001" pos="0.101434 -0.769702 0.805176" quat="0.321501 -0.272531 -0.213599 -0.881328" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0929169 0.0291289 0.001" pos="0.272978 -0.35388 0.699405" quat="0.864113 0.356551 -0.328428 0.135331" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0907755 0.0307647 0.001" pos="-0.145352 -0.493172 0.64269" quat="0.75375 0.159147 0.0447845 0.636025" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.112913 0.0339422 0.001" pos="0.136478 -0.857612 0.685586" quat="0.723432 0.138659 -0.0373297 -0.675297" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.113294 0.0379625 0.001" pos="-0.0612613 -0.526551 0.729304" quat="0.459209 0.219484 -0.199899 0.837254" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0421499 0.015 0.001" pos="-0.103155 -0.309367 0.706553" quat="0.546356 0.376487 -0.332261 0.670339" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0856567 0.028843 0.001" pos="0.246977 -0.677316 0.739442" quat="0.557541 -0.451106 -0.304535 -0.626825" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0997966 0.0333256 0.001" pos="-0.152011 -0.240988 0.64297" quat="0.473769 -0.125617 0.0283772 0.871182" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0766157 0.0326645 0.001" pos="0.0686461 -0.677744 0.723197" quat="0.830235 -0.049076 -0.0394481 -0.553847" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0426963 0.0173567 0.001" pos="0.203858 -0.768795 0.732204" quat="0.866199 -0.0856138 0.102455 -0.481532" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.10736 0.0481129 0.001" pos="0.00167875 -0.42381 0.804453" quat="0.810728 0.32681 -0.116105 0.471629" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0446706 0.015 0.001" pos="-0.187047 -0.657044 0.517499" quat="0.34768 0.0198241 0.130884 0.928221" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0677006 0.0247004 0.001" pos="0.0179276 -0.379132 0.69869" quat="0.193549 -0.269705 -0.709138 0.62203" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.100934 0.0337563 0.001" pos="0.0362405 -0.606207 0.817329" quat="0.781528 -0.357586 -0.42318 -0.286819" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0836806 0.0256407 0.001" pos="-0.0750968 -0.514218 0.777956" quat="0.590096 -0.327536 -0.30406 -0.67235" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108365 0.033261 0.001" pos="-0.248471 -0.335484 0.57922" quat="0.243023 -0.313515 -0.0692063 0.915346" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0880717 0.0378585 0.001" pos="-0.251785 -0.625042 0.681342" quat="0.40923 0.34753 -0.553042 0.637101" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0511909 0.0220346 0.001" pos="-0.196846 -0.734163 0.551024" quat="0.327769 0.0834205 0.394789 -0.854254" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0739115 0.0326463 0.001" pos="0.15304 -0.43059 0.737349" quat="0.932025 -0.249452 -0.26088 -0.0323127" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0899476 0.0334019 0.001" pos="-0.124626 -0.566832 0.706793" quat="0.257943 -0.304796 0.552805 -0.731417" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0487496 0.0166539 0.001" pos="0.0297664 -0.520009 0.63867" quat="0.822194 0.441568 0.146438 0.327981" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.11175 0.0465157 0.001" pos="0.317758 -0.56632 0.58615" quat="0.955595 0.0163215 0.199171 0.21657" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.065593 0.0280154 0.001" pos="0.0159102 -0.575091 0.804218" quat="0.839158 -0.192134 -0.462487 -0.212141" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.074402 0.0251391 0.001" pos="0.13501 -0.822909 0.699618" quat="0.713412 0.203413 -0.0957181 -0.663705" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10512 0.0442171 0.001" pos="-0.128931 -0.330207 0.550703" quat="0.106879 -0.187297 -0.252272 0.943322" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0894132 0.0383516 0.001" pos="-0.118288 -0.597614 0.747051" quat="0.487673 -0.0115857 0.0214417 -0.872686" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.116535 0.0469165 0.001" pos="-0.0224342 -0.467422 0.765311" quat="0.678564 0.156675 -0.11206 0.708834" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0944954 0.0334383 0.001" pos="0.286206 -0.576987 0.721081" quat="0.860995 -0.11449 -0.448268 0.211269" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0836193 0.0273477 0.001" pos="0.0136886 -0.462435 0.629006" quat="0.755235 0.321969 0.34218 0.457022" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.102129 0.0406697 0.001" pos="0.245502 -0.751703 0.651162" quat="0.711022 0.0219341 -0.038612 -0.701766" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0642296 0.0227787 0.001" pos="-0.260164 -0.579001 0.582512" quat="0.410221 -0.10514 -0.124432 0.897319" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.112884 0.0451791 0.001" pos="0.0505451 -0.512167 0.746839" quat="0.929815 -0.270532 -0.0228158 -0.248468" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0499115 0.0201006 0.001" pos="0.0692451 -0.494397 0.703478" quat="0.530661 -0.28538 -0.0890897 -0.793108" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0707579 0.0223332 0.001" pos="0.0181774 -0.535453 0.721584" quat="0.874116 -0.392812 -0.0745113 -0.275803" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113502 0.05 0.001" pos="-0.198528 -0.807474 0.589071" quat="0.515656 -0.306842 -0.019599 -0.799727" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0864223 0.0273101 0.001" pos="-0.237778 -0.333602 0.661992" quat="0.102805 -0.148775 -0.636603 0.749689" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0849879 0.0339857 0.001" pos="0.247483 -0.406581 0.570603" quat="0.816049 0.540258 0.176579 -0.104905" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0583894 0.0203412 0.001" pos="-0.0523974 -0.371062 0.755318" quat="0.670603 0.218344 0.243848 0.6657" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.078737 0.023806 0.001" pos="-0.102581 -0.604989 0.724597" quat="0.222885 0.0523963 -0.133976 -0.964172" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103575 0.0437543 0.001" pos="-0.00422368 -0.351362 0.816009" quat="0.751793 -0.343602 -0.476841 -0.298945" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0766599 0.0241492 0.001" pos="0.0198892 -0.494383 0.790762" quat="0.844713 -0.235194 -0.377867 0.297255" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0930155 0.028527 0.001" pos="0.00634722 -0.330041 0.805279" quat="0.875692 0.259169 -0.243667 0.326531" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0840955 0.0257396 0.001" pos="0.233572 -0.68118 0.728153" quat="0.600811 -0.370687 -0.321852 -0.630895" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0983299 0.042622 0.001" pos="0.217944 -0.734696 0.638459" quat="0.682635 0.198634 -0.215282 -0.669483" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0799641 0.0305206 0.001" pos="0.0556821 -0.684643 0.720479" quat="0.787275 0.0384193 -0.119785 -0.603633" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0693183 0.0310469 0.001" pos="-0.228031 -0.535593 0.545824" quat="0.454017 -0.32755 0.0104715 0.828535" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0874932 0.0327296 0.001" pos="0.122509 -0.801343 0.753435" quat="0.538372 -0.14768 -0.153028 -0.815432" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0753465 0.0266721 0.001" pos="-0.146499 -0.460758 0.739248" quat="0.145203 0.0770392 0.310988 0.936092" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0759202 0.0333947 0.001" pos="-0.010291 -0.390585 0.705267" quat="0.18494 -0.13528 -0.386726 0.893275" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110214 0.034994 0.001" pos="-0.263733 -0.616101 0.561904" quat="0.0327195 0.15381 -0.0045763 -0.987548" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0987732 0.0426045 0.001" pos="-0.203453 -0.356354 0.673896" quat="0.0772107 -0.0520352 0.353488 -0.930794" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.120004 0.05 0.001" pos="-0.159112 -0.355001 0.627857" quat="0.0378555 -0.0984162 -0.122822 -0.986811" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.115558 0.0476046 0.001" pos="-0.240874 -0.763738 0.517838" quat="0.297256 0.162544 0.16863 -0.925625" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0782545 0.03486 0.001" pos="0.123567 -0.797339 0.711039" quat="0.510561 -0.345789 0.206075 -0.759796" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102153 0.0385334 0.001" pos="-0.151757 -0.319713 0.692494" quat="0.254241 -0.0280677 0.0313224 0.966226" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.122566 0.0484022 0.001" pos="0.136713 -0.626703 0.673609" quat="0.996164 0.0500485 -0.0569624 -0.0436869" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0467179 0.015 0.001" pos="-0.232305 -0.698233 0.583249" quat="0.54653 0.209392 -0.196552 -0.786656" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0608251 0.0260746 0.001" pos="0.16071 -0.670435 0.72076" quat="0.858608 -0.0443711 -0.343015 0.378371" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0952306 0.039088 0.001" pos="-0.155893 -0.46312 0.730481" quat="0.095762 0.151624 0.47085 0.863794" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0732369 0.0229317 0.001" pos="0.164971 -0.438439 0.72169" quat="0.90348 0.371065 -0.200973 0.075122" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0551986 0.0222113 0.001" pos="0.224149 -0.679349 0.687366" quat="0.527771 -0.438393 -0.0245639 -0.727094" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0826325 0.0276735 0.001" pos="-0.0408445 -0.353778 0.732348" quat="0.746267 -0.159254 -0.0815669 0.641148" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0703488 0.0275519 0.001" pos="-0.00089145 -0.267863 0.573027" quat="0.693008 0.436231 0.478152 0.317511" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0864906 0.0345319 0.001" pos="-0.0270948 -0.496534 0.769964" quat="0.705708 0.0830013 -0.212091 0.670899" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.115353 0.0371922 0.001" pos="0.0511154 -0.22968 0.616272" quat="0.911578 0.0463043 0.023606 0.40783" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0772474 0.0295822 0.001" pos="0.160065 -0.327172 0.692661" quat="0.536762 0.368582 -0.249175 0.7169" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0781505 0.0250388 0.001" pos="-0.202261 -0.711394 0.599507" quat="0.210584 -0.430836 -0.259797 -0.838177" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.113906 0.0434695 0.001" pos="-0.0265685 -0.506647 0.732988" quat="0.309603 0.102399 -0.654841 -0.681795" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0626843 0.0212125 0.001" pos="-0.0321713 -0.311383 0.783666" quat="0.775991 -0.23216 -0.371942 0.45343" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0566859 0.0180899 0.001" pos="0.0936906 -0.362006 0.708928" quat="0.686963 -0.205619 -0.176711 0.674223" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0433066 0.015 0.001" pos="-0.245774 -0.376006 0.6438" quat="0.0811239 -0.27696 0.0747987 0.954525" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0984704 0.0368352 0.001" pos="-0.0350494 -0.466102 0.728285" quat="0.160365 -0.0666956 -0.0314353 -0.9843" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0413585 0.0179194 0.001" pos="0.121072 -0.392401 0.698833" quat="0.890555 -0.195202 -0.139201 0.386563" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.11908 0.0382571 0.001" pos="-0.00914822 -0.521806 0.830064" quat="0.80818 0.0759872 -0.453074 -0.368503" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.10052 0.0443537 0.001" pos="0.284585 -0.381747 0.583275" quat="0.952671 0.258725 0.151765 -0.0494717" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.11615 0.05 0.001" pos="-0.0644201 -0.468481 0.718336" quat="0.553008 0.0566461 0.0332132 0.830584" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.101381 0.0410407 0.001" pos="-0.0884567 -0.683954 0.663317" quat="0.237496 0.263733 -0.835486 -0.419527" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.114804 0.0347603 0.001" pos="0.0558116 -0.493236 0.766196" quat="0.919871 -0.289737 -0.0802906 -0.251881" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0405024 0.0156382 0.001" pos="0.0498014 -0.625794 0.63689" quat="0.9043 0.390763 -0.0865148 -0.148528" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.120034 0.05 0.001" pos="-0.0831951 -0.517125 0.689285" quat="0.8718 -0.00922366 -0.33162 0.360428" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.10021 0.0342093 0.001" pos="0.147847 -0.825667 0.778632" quat="0.502958 -0.351978 0.214227 -0.759771" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0552737 0.019221 0.001" pos="-0.171596 -0.325696 0.644097" quat="0.647923 -0.168988 -0.16534 0.724086" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0443566 0.019458 0.001" pos="-0.0685193 -0.353704 0.759062" quat="0.225769 -0.521417 -0.0963488 -0.817233" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0537872 0.0190428 0.001" pos="-0.207649 -0.720218 0.581959" quat="0.290471 -0.397507 -0.334133 -0.803722" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0633691 0.0221864 0.001" pos="-0.0561081 -0.666538 0.671197" quat="0.347287 -0.133848 0.120933 -0.920245" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0526185 0.0233479 0.001" pos="-0.0873867 -0.549991 0.748775" quat="0.479812 -0.271599 0.220051 -0.804731" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.107875 0.0327573 0.001" pos="-0.184882 -0.504425 0.755554" quat="0.0610473 -0.0379557 0.049672 -0.996175" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0569878 0.019737 0.001" pos="-0.202873 -0.673454 0.566807" quat="0.294252 0.257063 -0.291038 0.873288" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.108041 0.0444706 0.001" pos="-0.246396 -0.723916 0.5163" quat="0.149917 0.178689 0.198042 -0.952037" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0447236 0.0189021 0.001" pos="-0.20159 -0.572435 0.590504" quat="0.149103 -0.305229 -0.377646 0.861387" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.107133 0.0444019 0.001" pos="-0.00934621 -0.222054 0.560123" quat="0.676397 -0.387947 -0.0149879 0.625908" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0894793 0.0335721 0.001" pos="-0.198665 -0.424595 0.733918" quat="0.323635 -0.345783 -0.133679 -0.870531" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0860739 0.0331732 0.001" pos="-0.188004 -0.619549 0.623707" quat="0.536591 0.13756 -0.177665 0.813377" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0634011 0.0270079 0.001" pos="0.135776 -0.390314 0.702372" quat="0.775153 0.509499 0.067348 0.36744" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.10616 0.0350149 0.001" pos="0.0247033 -0.38618 0.825777" quat="0.880394 -0.335869 -0.299079 -0.150502" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0703637 -0.329323 0.3" quat="0.923388 0 0 -0.383868" material="board"/>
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
    <body name="avocado" pos="0.0396363 -0.369323 0.546561" quat="0.986557 -0.160729 -0.0295351 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196231 0.0196231 0.0290039" pos="0 0 -0.00161137" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0182967 0.0182967 0.0284962" pos="0 0 0.00211906" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286153 0.00120598 0.00220513 0.0551309" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00120598 0.00220513 0.0551309 0.00482392 0.00882051 0.0816465" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00482392 0.00882051 0.0816465 0.0108538 0.0198461 0.108162" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0044398 0.00657752 0.552961" xyaxes="-0.999587 -0.0287257 0 0.000863685 -0.0300542 0.999548" fovy="69.4"/>
  </worldbody>
</mujoco>
