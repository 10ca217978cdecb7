<mujoco model="hard-v1-058">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.323803" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.323803 -0.0347014 -0.619176 0.521252" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0347014 -0.619176 0.521252 -0.120413 -0.73679 0.619475" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.120413 -0.73679 0.619475 -0.120205 -0.837132 0.690568" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.120413 -0.73679 0.619475 -0.173624 -0.780965 0.71021" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0347014 -0.619176 0.521252 -0.0976502 -0.730873 0.600291" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0976502 -0.730873 0.600291 -0.0966072 -0.795986 0.674751" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0976502 -0.730873 0.600291 -0.137912 -0.837282 0.631372" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0976502 -0.730873 0.600291 -0.131074 -0.826803 0.632762" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0347014 -0.619176 0.521252 -0.133496 -0.70747 0.621404" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.133496 -0.70747 0.621404 -0.230738 -0.742852 0.675135" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.133496 -0.70747 0.621404 -0.194175 -0.722104 0.738666" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.323803 0.141588 -0.525064 0.515277" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.141588 -0.525064 0.515277 0.18631 -0.54119 0.651336" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.18631 -0.54119 0.651336 0.255724 -0.569327 0.731246" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.18631 -0.54119 0.651336 0.246849 -0.563555 0.711907" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.18631 -0.54119 0.651336 0.184793 -0.555398 0.75109" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.141588 -0.525064 0.515277 0.222593 -0.602921 0.612563" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.222593 -0.602921 0.612563 0.310786 -0.61536 0.686307" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.222593 -0.602921 0.612563 0.285616 -0.612717 0.701268" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.222593 -0.602921 0.612563 0.272987 -0.672046 0.654561" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.323803 -0.02944 -0.484366 0.468185" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.02944 -0.484366 0.468185 -0.104461 -0.468165 0.544057" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.104461 -0.468165 0.544057 -0.133603 -0.466235 0.618131" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.104461 -0.468165 0.544057 -0.175222 -0.462544 0.585209" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.104461 -0.468165 0.544057 -0.172651 -0.443266 0.558313" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.02944 -0.484366 0.468185 -0.094904 -0.467581 0.535873" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.094904 -0.467581 0.535873 -0.111939 -0.448873 0.592398" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.094904 -0.467581 0.535873 -0.122627 -0.471979 0.586402" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.094904 -0.467581 0.535873 -0.111411 -0.460702 0.592667" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.01 -0.5 0.323803 0.00294997 -0.327233 0.682921" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0525762 0.0220368 0.001" pos="-0.156423 -0.522198 0.58079" quat="0.456219 -0.0428724 0.0139812 -0.888724" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.050966 0.0186064 0.001" pos="0.314062 -0.668847 0.651101" quat="0.853207 -0.0226876 0.126618 -0.505461" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.107842 0.0437367 0.001" pos="-0.315415 -0.709226 0.599094" quat="0.160323 -0.279004 0.116901 0.939568" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0828461 0.0294882 0.001" pos="-0.259274 -0.69858 0.75616" quat="0.431065 0.397671 -0.268719 0.764088" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.121569 0.0491874 0.001" pos="-0.130975 -0.822673 0.806067" quat="0.855005 -0.0187542 -0.279029 -0.436757" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.105952 0.0351689 0.001" pos="-0.132567 -0.554249 0.637388" quat="0.555485 -0.286613 -0.0775122 -0.776712" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.122673 0.0407942 0.001" pos="-0.0454929 -0.853947 0.69703" quat="0.738789 -0.44294 -0.125531 -0.492175" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0893878 0.0280266 0.001" pos="-0.215405 -0.522052 0.574035" quat="0.351135 -0.0759905 -0.1129 -0.926382" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116422 0.05 0.001" pos="-0.046275 -0.911973 0.602066" quat="0.900857 0.00223089 0.0909336 -0.42448" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0579375 0.0226972 0.001" pos="0.273659 -0.580058 0.645117" quat="0.884145 -0.324559 0.322521 -0.0944978" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.105531 0.0409899 0.001" pos="-0.10932 -0.719157 0.821961" quat="0.891822 0.216605 -0.383257 0.10416" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0882843 0.038207 0.001" pos="-0.190801 -0.370527 0.561888" quat="0.544728 -0.0298502 0.025802 0.837684" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0885729 0.0376115 0.001" pos="0.262436 -0.656292 0.755009" quat="0.286721 -0.558808 -0.0133195 -0.778041" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0625931 0.0268796 0.001" pos="0.248324 -0.642273 0.721276" quat="0.718689 -0.0862247 0.0571418 -0.687594" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0465944 0.015 0.001" pos="-0.157982 -0.771772 0.727535" quat="0.777437 -0.211308 -0.0841842 -0.586391" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10653 0.0439546 0.001" pos="-0.0598911 -0.747974 0.780185" quat="0.651274 0.47634 -0.289401 0.514965" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0869492 0.0349977 0.001" pos="-0.251949 -0.646719 0.71266" quat="0.381082 -0.0198587 -0.0735391 0.921398" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0791373 0.0305572 0.001" pos="-0.155713 -0.873382 0.709909" quat="0.771439 0.00387886 -0.00112484 -0.63629" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0550413 0.0210963 0.001" pos="-0.25115 -0.718395 0.614256" quat="0.124043 -0.304301 0.103437 0.938784" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0605202 0.022319 0.001" pos="-0.15319 -0.687858 0.792058" quat="0.809236 0.341306 -0.270527 0.394287" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.107215 0.0354955 0.001" pos="-0.0348657 -0.482097 0.682412" quat="0.921702 0.185317 -0.340768 -0.000450982" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0655432 0.0275621 0.001" pos="0.257319 -0.488282 0.705787" quat="0.875725 0.0342374 -0.140903 0.460522" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0545531 0.0181314 0.001" pos="-0.212679 -0.453 0.531239" quat="0.0903412 -0.354004 0.0218618 0.930614" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.105092 0.0453415 0.001" pos="-0.291559 -0.787681 0.713405" quat="0.203873 0.230175 -0.43791 -0.844802" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0878139 0.0371418 0.001" pos="0.259492 -0.705725 0.715124" quat="0.662681 -0.112808 -0.14574 -0.725871" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0783804 0.034422 0.001" pos="-0.0339731 -0.824576 0.672959" quat="0.911108 0.363462 -0.138745 -0.136113" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0607669 0.0266624 0.001" pos="-0.0810199 -0.382125 0.588775" quat="0.751818 0.343962 0.184461 0.531445" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.086113 0.0264833 0.001" pos="-0.204922 -0.751701 0.758445" quat="0.300825 -0.628409 -0.180367 -0.694316" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113263 0.05 0.001" pos="0.177903 -0.574104 0.806388" quat="0.24667 -0.51407 -0.230845 -0.788414" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.115883 0.0491343 0.001" pos="0.314675 -0.736443 0.66539" quat="0.791745 0.106483 -0.108898 -0.591559" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107955 0.0396022 0.001" pos="-0.212195 -0.860547 0.726549" quat="-0.0011228 -0.444887 0.214855 -0.869432" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.07363 0.0280496 0.001" pos="0.313228 -0.5853 0.670044" quat="0.940828 -0.197184 0.262602 -0.0836713" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0974898 0.0376915 0.001" pos="-0.230936 -0.457229 0.559841" quat="0.0421977 -0.129619 -0.189254 0.97242" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0953115 0.0372214 0.001" pos="-0.0430809 -0.504802 0.651013" quat="0.78144 -0.425132 -0.206278 -0.407509" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111487 0.0366095 0.001" pos="0.0871066 -0.629442 0.742352" quat="0.323656 0.0865882 -0.440982 -0.832637" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0950013 0.0308158 0.001" pos="-0.232496 -0.624993 0.718141" quat="0.488483 0.0339427 -0.0891614 0.867342" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0404545 0.0159302 0.001" pos="0.131182 -0.562756 0.76035" quat="0.00463757 -0.127536 0.514216 -0.848113" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0439637 0.0167662 0.001" pos="-0.156835 -0.421124 0.583387" quat="0.424848 -0.0827659 -0.170906 0.885124" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.049568 0.0219793 0.001" pos="-0.183264 -0.476748 0.509113" quat="0.27271 0.292074 0.256669 -0.880024" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11695 0.0399006 0.001" pos="-0.334531 -0.71814 0.5975" quat="0.0833193 -0.315838 -0.0474604 0.943955" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0667107 0.023378 0.001" pos="-0.194714 -0.864681 0.691342" quat="0.169561 -0.124036 0.458616 -0.863444" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0645095 0.0219142 0.001" pos="-0.169086 -0.709342 0.732652" quat="0.30882 0.560714 0.222418 0.735364" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0781083 0.031105 0.001" pos="0.27455 -0.56341 0.774515" quat="0.984867 -0.109718 -0.121354 -0.0572018" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104977 0.0446554 0.001" pos="-0.0107643 -0.463324 0.657919" quat="0.909558 0.303558 -0.272619 0.0789712" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0839718 0.032183 0.001" pos="-0.196562 -0.851832 0.568606" quat="0.316693 0.220508 0.374183 -0.843249" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.105116 0.0464308 0.001" pos="-0.127562 -0.359316 0.614306" quat="0.661583 0.084458 -0.178629 0.723371" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0444996 0.0165688 0.001" pos="0.201132 -0.612261 0.757403" quat="0.395578 -0.693414 0.486982 -0.354323" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0636139 0.0231471 0.001" pos="-0.221366 -0.42749 0.535283" quat="0.311474 -0.258068 0.199955 0.892414" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0687095 0.020712 0.001" pos="-0.0836287 -0.810233 0.681873" quat="0.808192 -0.113594 -0.453673 -0.357914" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0988305 0.0376902 0.001" pos="0.243836 -0.646359 0.725775" quat="0.869678 0.0188304 -0.0832519 -0.486184" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0462736 0.0167428 0.001" pos="0.274437 -0.65327 0.703276" quat="0.776129 -0.124304 -0.611915 -0.0879288" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0614445 0.0205473 0.001" pos="-0.141613 -0.392458 0.623508" quat="0.648553 0.0473956 -0.0961004 0.753589" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.12145 0.0474418 0.001" pos="0.367586 -0.492454 0.717242" quat="0.895351 0.329009 0.152348 0.25863" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0503741 0.021624 0.001" pos="0.206382 -0.496261 0.757015" quat="0.812818 0.0467986 -0.207332 0.542356" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110301 0.0379468 0.001" pos="-0.0547552 -0.355262 0.624051" quat="0.82801 0.182344 -0.0654064 0.526186" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0976297 0.0436999 0.001" pos="-0.0654149 -0.894801 0.694004" quat="0.871127 -0.180609 -0.230352 -0.394279" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124546 0.05 0.001" pos="-0.0743369 -0.575837 0.673774" quat="0.817266 0.166939 -0.377577 -0.402049" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0658508 0.0276774 0.001" pos="-0.172935 -0.798992 0.668996" quat="0.108919 -0.134221 0.251725 -0.952237" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0426528 0.0179155 0.001" pos="0.287642 -0.544523 0.679928" quat="0.97133 0.0418215 0.196784 0.12667" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0583372 0.0198962 0.001" pos="-0.230147 -0.46776 0.536893" quat="0.0449944 0.351443 0.0185211 -0.934944" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0477536 0.0159284 0.001" pos="-0.0977559 -0.854265 0.593782" quat="0.826727 -0.169898 0.3891 -0.369132" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0412054 0.015 0.001" pos="0.313834 -0.576277 0.726585" quat="0.403565 0.603529 0.123755 0.676441" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0457818 0.0177622 0.001" pos="0.266791 -0.62884 0.725764" quat="0.691128 0.336722 -0.226186 -0.598165" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0837392 0.037336 0.001" pos="-0.14679 -0.566542 0.59082" quat="0.588738 -0.144922 0.124305 -0.785451" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0773309 0.0263178 0.001" pos="-0.155863 -0.82072 0.707313" quat="0.233054 -0.511703 -0.156 -0.812103" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122693 0.0410669 0.001" pos="0.21344 -0.788076 0.625962" quat="0.549614 -0.0722995 0.257383 -0.791486" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0740513 0.0325275 0.001" pos="-0.134111 -0.747835 0.799168" quat="0.908142 0.111893 -0.387774 -0.111303" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0780053 0.0241791 0.001" pos="-0.0156816 -0.83418 0.66244" quat="0.871367 0.420005 -0.0896254 -0.237241" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0641853 0.0196037 0.001" pos="-0.128341 -0.772586 0.723673" quat="0.84231 -0.165581 -0.205415 -0.470001" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0775662 0.0298755 0.001" pos="-0.248931 -0.772281 0.593422" quat="0.393153 0.229388 0.379189 -0.805623" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0804751 0.0329711 0.001" pos="-0.113607 -0.691017 0.711172" quat="0.71402 0.256446 -0.389633 0.522109" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0468348 0.0195683 0.001" pos="0.305234 -0.691609 0.608524" quat="0.740014 0.501969 0.181799 -0.409091" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0636798 0.0259498 0.001" pos="0.295402 -0.686297 0.688298" quat="0.799462 0.00148332 -0.0335054 -0.599779" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100985 0.03574 0.001" pos="-0.0867195 -0.798512 0.774459" quat="0.839969 -0.345692 -0.319116 -0.270397" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0927976 0.0303633 0.001" pos="-0.208475 -0.718434 0.761075" quat="0.148127 0.640983 -0.0927906 0.747388" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0435647 0.015 0.001" pos="-0.148892 -0.827092 0.579919" quat="0.308517 0.412469 0.0591153 -0.855098" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0771291 0.0303682 0.001" pos="0.215663 -0.64659 0.710558" quat="0.672318 -0.0732828 -0.052218 -0.734773" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0738898 0.0280859 0.001" pos="0.265917 -0.657594 0.728721" quat="0.676873 0.314922 -0.263299 -0.611016" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0477805 0.0198662 0.001" pos="-0.223943 -0.745408 0.722255" quat="0.255585 0.184181 0.27851 0.907296" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0577653 0.0246959 0.001" pos="0.2345 -0.70376 0.69919" quat="0.202066 -0.495309 0.251054 -0.806728" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0422826 0.015 0.001" pos="-0.24049 -0.71968 0.707338" quat="-0.0693251 -0.0912368 -0.6096 0.784384" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0425822 0.0159143 0.001" pos="0.297488 -0.579626 0.696052" quat="0.963684 -0.00748753 0.239074 -0.118746" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0444267 0.0173394 0.001" pos="-0.150624 -0.85147 0.642296" quat="0.492275 -0.0470756 0.548095 -0.674568" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.093553 0.0342455 0.001" pos="0.368192 -0.523388 0.691733" quat="0.823016 -0.295058 -0.190427 0.446456" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0640799 0.028795 0.001" pos="-0.107455 -0.384276 0.588318" quat="0.699317 0.0871112 -0.0119269 0.709384" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.081556 0.0318917 0.001" pos="-0.064539 -0.874782 0.627875" quat="0.878877 0.127053 0.187689 -0.419769" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0664722 0.020452 0.001" pos="-0.130218 -0.382749 0.592169" quat="0.606753 0.077177 0.0460963 0.789791" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0455049 0.015 0.001" pos="0.277865 -0.571596 0.704268" quat="0.688847 0.18191 -0.403274 0.574255" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0473345 0.0157728 0.001" pos="-0.255923 -0.693301 0.660629" quat="0.361772 -0.0186034 0.0190113 0.931887" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120127 0.0475247 0.001" pos="0.398129 -0.514649 0.66601" quat="0.908378 0.0225424 0.0905221 0.407612" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0723233 0.0302168 0.001" pos="-0.13291 -0.384731 0.533783" quat="0.398064 0.379185 0.670331 0.498418" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0886959 0.0266492 0.001" pos="-0.231161 -0.8491 0.675164" quat="0.0861799 -0.207232 -0.126815 -0.966202" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0998285 0.0324091 0.001" pos="0.35067 -0.506105 0.718059" quat="0.955273 -0.0296533 0.0511101 0.289763" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0769927 0.0249196 0.001" pos="-0.0920021 -0.405925 0.642629" quat="0.662543 0.476959 -0.046874 0.575629" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.052255 0.0194303 0.001" pos="-0.16908 -0.671727 0.770778" quat="0.764942 0.260094 -0.210273 0.550454" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0571287 0.0210836 0.001" pos="-0.0896386 -0.835145 0.667298" quat="0.84151 -0.0949506 -0.359493 -0.391931" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113408 0.0477222 0.001" pos="0.39092 -0.639232 0.690558" quat="0.974986 0.111716 -0.130957 0.140613" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0645234 0.0202267 0.001" pos="-0.22509 -0.415741 0.54463" quat="0.346906 -0.257129 0.068879 0.899331" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114139 0.0491605 0.001" pos="-0.170732 -0.912711 0.606569" quat="0.55092 0.0320021 0.443548 -0.706207" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100972 0.0337418 0.001" pos="-0.0514074 -0.907311 0.657687" quat="0.918216 -0.018767 -0.109262 -0.380249" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0818878 0.0270354 0.001" pos="-0.108435 -0.755379 0.76192" quat="0.657062 0.0850284 -0.63276 0.400817" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.115868 0.0413849 0.001" pos="0.259477 -0.693804 0.713382" quat="0.731959 -0.111726 0.093886 -0.665536" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0901452 0.0313678 0.001" pos="-0.0239691 -0.8678 0.69018" quat="0.905524 -0.371169 0.0435109 -0.200915" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0863973 0.0291786 0.001" pos="-0.166502 -0.542698 0.603575" quat="0.444156 -0.133866 0.0437597 -0.884811" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.124184 0.05 0.001" pos="0.0955057 -0.458951 0.79095" quat="0.306452 0.291368 0.262834 0.867243" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.121397 0.05 0.001" pos="0.144907 -0.565223 0.793444" quat="-0.151471 -0.510463 0.349907 -0.770746" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0519108 0.0186668 0.001" pos="-0.248842 -0.706885 0.72461" quat="0.180624 0.538704 0.203256 0.797408" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0765665 0.032654 0.001" pos="-0.267685 -0.753104 0.699536" quat="0.198687 0.0988215 0.113698 -0.968417" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.114332 0.0380203 0.001" pos="-0.0790905 -0.916957 0.604548" quat="0.699335 0.412347 0.0584886 -0.580929" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.096907 0.0407929 0.001" pos="0.220223 -0.664502 0.771694" quat="0.588617 -0.132664 -0.176108 -0.777764" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0981578 0.0315181 0.001" pos="-0.0655727 -0.920823 0.614388" quat="0.841118 -0.32766 0.227178 -0.365444" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.100727 0.0348056 0.001" pos="-0.205901 -0.54071 0.552528" quat="0.334374 0.0314448 0.201711 -0.920064" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.069967 0.0281783 0.001" pos="-0.113276 -0.751291 0.739185" quat="0.405262 0.488473 -0.19981 0.746481" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0677411 0.0249159 0.001" pos="-0.196601 -0.466262 0.489245" quat="0.164448 0.400104 0.17004 -0.885415" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0916544 -0.313756 0.3" quat="0.959365 0 0 -0.28217" material="board"/>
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
    <body name="avocado" pos="0.0183456 -0.353756 0.589858" quat="0.985625 -0.167694 -0.0205651 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188472 0.0188472 0.0209214" pos="0 0 -0.00579375" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135979 0.0135979 0.019096" pos="0 0 0.00761918" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247152 -0.00126966 -0.000648768 0.0488576" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00126966 -0.000648768 0.0488576 -0.00507864 -0.00259507 0.0729999" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00507864 -0.00259507 0.0729999 -0.0114269 -0.00583892 0.0971423" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0430227 0.0433791 0.6289" xyaxes="-0.998075 0.0620182 0 -0.00605617 -0.0974636 0.995221" fovy="69.4"/>
  </worldbody>
</mujoco>
