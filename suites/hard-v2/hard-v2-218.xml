<mujoco model="hard-v2-218">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264281" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264281 0.0706979 -0.546881 0.430895" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0706979 -0.546881 0.430895 0.187881 -0.528296 0.502166" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.187881 -0.528296 0.502166 0.267242 -0.545296 0.54917" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.187881 -0.528296 0.502166 0.243086 -0.501421 0.573447" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.187881 -0.528296 0.502166 0.258686 -0.477119 0.523813" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0706979 -0.546881 0.430895 0.179448 -0.526667 0.523234" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.179448 -0.526667 0.523234 0.26938 -0.475738 0.54701" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.179448 -0.526667 0.523234 0.267535 -0.540641 0.571104" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.264281 -0.0275762 -0.403824 0.544325" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0275762 -0.403824 0.544325 -0.058422 -0.38987 0.752492" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.058422 -0.38987 0.752492 -0.051375 -0.391397 0.864532" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.058422 -0.38987 0.752492 -0.0321015 -0.371917 0.840025" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0275762 -0.403824 0.544325 0.0148548 -0.290294 0.645681" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0275762 -0.403824 0.544325 -0.109754 -0.335518 0.703745" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.109754 -0.335518 0.703745 -0.11034 -0.321472 0.728232" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.109754 -0.335518 0.703745 -0.11119 -0.320419 0.725097" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.109754 -0.335518 0.703745 -0.117949 -0.318428 0.717" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.264281 -0.043356 -0.56896 0.427522" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.043356 -0.56896 0.427522 -0.0584357 -0.523606 0.561894" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0584357 -0.523606 0.561894 -0.0891434 -0.533445 0.64407" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0584357 -0.523606 0.561894 -0.0555866 -0.50987 0.671814" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0584357 -0.523606 0.561894 -0.0346596 -0.500979 0.646749" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.043356 -0.56896 0.427522 -0.0924007 -0.524226 0.548707" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0924007 -0.524226 0.548707 -0.139009 -0.532873 0.646975" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0924007 -0.524226 0.548707 -0.124664 -0.437985 0.600106" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0924007 -0.524226 0.548707 -0.164077 -0.527089 0.623973" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="-0.0474153 -0.394849 0.678212 -0.0391797 -0.375908 0.678163" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0906873 0.0394979 0.001" pos="0.291758 -0.585549 0.614961" quat="0.831311 -0.197954 -0.115688 -0.506312" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.120558 0.0373832 0.001" pos="0.364751 -0.504083 0.457468" quat="0.902512 0.227481 0.314792 -0.186089" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.110312 0.0418191 0.001" pos="-0.0337805 -0.35446 0.620582" quat="0.928471 0.00047472 -0.0887901 0.360636" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0593285 0.0241236 0.001" pos="-0.0231072 -0.245177 0.606475" quat="0.48734 -0.231502 -0.0845022 0.837714" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0551298 0.0213662 0.001" pos="-0.214334 -0.48174 0.605646" quat="0.281187 -0.25024 -0.311725 0.872434" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0840114 0.0270389 0.001" pos="-0.128941 -0.400291 0.513466" quat="0.623747 -0.160895 0.366159 0.67155" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0945925 0.0411013 0.001" pos="0.337254 -0.590424 0.502755" quat="0.902425 -0.0609165 0.360892 -0.227322" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0807518 0.0272829 0.001" pos="-0.0749954 -0.477196 0.679783" quat="0.707106 0.512291 -0.112932 0.474135" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0650353 0.0204194 0.001" pos="-0.12995 -0.608293 0.625091" quat="0.670076 0.0545548 -0.183533 -0.717173" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0566679 0.0190384 0.001" pos="0.270475 -0.579801 0.486679" quat="0.88806 0.037993 0.297596 -0.348343" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0570196 0.0219085 0.001" pos="0.320434 -0.507165 0.545521" quat="0.9481 0.172609 -0.192629 -0.18495" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.117023 0.05 0.001" pos="0.0256059 -0.287989 0.893009" quat="0.886503 -0.0752056 -0.157994 0.428362" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10144 0.0406017 0.001" pos="0.247196 -0.547658 0.672276" quat="0.616591 -0.383928 -0.545523 -0.418113" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114744 0.0493844 0.001" pos="0.361225 -0.465336 0.509083" quat="0.863533 -0.341315 0.0327427 0.369786" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0463985 0.0161413 0.001" pos="-0.157313 -0.477665 0.632643" quat="0.496731 0.118353 0.0565739 0.857934" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.109782 0.0363531 0.001" pos="0.272801 -0.652828 0.612229" quat="0.703753 -0.16433 -0.204899 -0.660108" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119076 0.0463713 0.001" pos="-0.016211 -0.621474 0.690084" quat="0.626638 -0.445686 0.0661347 -0.635858" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0927007 0.0319614 0.001" pos="-0.163852 -0.627714 0.6434" quat="0.648374 0.123951 -0.369829 -0.653815" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110766 0.0380764 0.001" pos="0.0597426 -0.248329 0.538681" quat="0.776118 -0.377727 0.102564 0.494412" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0635375 0.0266065 0.001" pos="0.280321 -0.483023 0.506732" quat="0.812213 -0.435647 -0.0665056 0.38223" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.120212 0.0470647 0.001" pos="-0.0680835 -0.623522 0.717932" quat="0.871963 0.0441962 -0.319581 -0.368232" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121383 0.0391012 0.001" pos="-0.254053 -0.476462 0.54307" quat="0.246934 -0.140745 0.302693 0.90972" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0980556 0.0329415 0.001" pos="-0.105098 -0.637043 0.607814" quat="0.402521 -0.59222 0.470342 -0.515782" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0547537 0.0191121 0.001" pos="-0.0870742 -0.263616 0.692088" quat="0.731992 -0.407858 -0.0975632 0.536955" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.122161 0.0372268 0.001" pos="0.0977608 -0.535567 0.655792" quat="0.991249 0.0119343 -0.0347829 -0.12678" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0886628 0.032552 0.001" pos="0.259708 -0.410415 0.600503" quat="0.575229 0.432871 -0.138307 0.680151" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123045 0.0423309 0.001" pos="0.173354 -0.542672 0.673485" quat="0.358215 -0.432194 -0.351509 -0.749221" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0796201 0.032399 0.001" pos="-0.15688 -0.438345 0.5095" quat="0.309549 -0.35976 -0.0140067 0.880089" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0969326 0.0306362 0.001" pos="0.288484 -0.412764 0.437925" quat="0.738039 -0.306225 0.301852 0.52001" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0835492 0.0348527 0.001" pos="-0.0961788 -0.50197 0.677713" quat="0.710258 0.409385 -0.406067 0.403792" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0556553 0.0167686 0.001" pos="-0.100663 -0.368181 0.845973" quat="0.149523 0.243316 -0.269429 0.9197" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.093523 0.0334867 0.001" pos="-0.204666 -0.589068 0.546007" quat="0.346503 0.106517 0.207059 -0.908689" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0803997 0.0274763 0.001" pos="0.0321655 -0.476339 0.688437" quat="0.979431 0.0251702 -0.0842874 0.181597" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0716348 0.0224938 0.001" pos="0.231294 -0.420983 0.558249" quat="0.677266 0.215774 0.204199 0.673093" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0736513 0.0262867 0.001" pos="0.321335 -0.523534 0.584769" quat="0.937855 -0.0508984 -0.238821 -0.24658" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0438427 0.0194633 0.001" pos="-0.0850415 -0.473727 0.616655" quat="0.610155 0.125887 -0.101682 0.77558" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0988296 0.0423758 0.001" pos="-0.207494 -0.610923 0.609672" quat="0.387274 0.00328864 0.147589 -0.910069" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0590839 0.0217243 0.001" pos="-0.0489922 -0.439167 0.855503" quat="0.65002 -0.100332 -0.291884 -0.694414" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11453 0.0417632 0.001" pos="0.362183 -0.533913 0.536907" quat="0.962602 -0.199533 0.157107 -0.0943451" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0712243 0.0265578 0.001" pos="0.296095 -0.481798 0.471512" quat="0.880174 -0.145779 0.434694 0.122817" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.1117 0.0345859 0.001" pos="-0.057868 -0.26785 0.811835" quat="0.698546 0.087328 -0.0972158 0.703532" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.104895 0.0360217 0.001" pos="-0.0582005 -0.202 0.621936" quat="0.454554 -0.0029586 0.152802 0.87751" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0819973 0.0342521 0.001" pos="-0.194017 -0.487908 0.565377" quat="0.214134 -0.00572305 0.259791 0.941606" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105719 0.0395356 0.001" pos="-0.0382692 -0.534217 0.701676" quat="0.792973 -0.481452 -0.309806 -0.20837" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.052841 0.018069 0.001" pos="-0.133803 -0.490658 0.664946" quat="0.515835 0.598614 -0.0814491 0.607406" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.121402 0.0434249 0.001" pos="-0.18299 -0.382237 0.823223" quat="0.216954 -0.435586 0.0872796 -0.86924" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0743377 0.028372 0.001" pos="0.198705 -0.516986 0.64452" quat="0.189473 -0.505697 -0.174744 -0.823307" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.114394 0.0361712 0.001" pos="-0.0160044 -0.319054 0.762271" quat="0.320004 -0.540299 -0.289399 -0.722442" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118709 0.0469379 0.001" pos="0.24358 -0.37083 0.596355" quat="0.496829 0.468632 0.119575 0.720588" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0594423 0.0240002 0.001" pos="-0.0861725 -0.440001 0.652874" quat="0.787272 0.294091 -0.435327 0.322807" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0489192 0.0179793 0.001" pos="-0.0763566 -0.330788 0.854927" quat="0.411078 0.0493303 -0.323871 0.850699" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0435161 0.0159656 0.001" pos="-0.131268 -0.437535 0.658247" quat="-0.101176 0.658284 0.119018 0.736383" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0560534 0.0212008 0.001" pos="0.265638 -0.588605 0.605476" quat="0.393177 -0.578033 0.0416952 -0.713829" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.101637 0.0424559 0.001" pos="0.234733 -0.391067 0.463258" quat="0.695707 -0.138306 0.191784 0.678294" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0775483 0.0251695 0.001" pos="-0.171538 -0.265972 0.663185" quat="0.373694 -0.26312 0.154307 0.875962" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0851911 0.0336976 0.001" pos="-0.158484 -0.629916 0.654504" quat="0.5503 0.303293 -0.449016 -0.63527" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0621668 0.0241612 0.001" pos="0.309481 -0.48063 0.540368" quat="0.948448 -0.180394 0.189354 0.179024" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.1116 0.0377636 0.001" pos="-0.160372 -0.211254 0.694821" quat="0.409635 -0.366379 -0.380437 0.743796" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0734347 0.0293951 0.001" pos="-0.05608 -0.391199 0.610863" quat="0.8926 -0.25914 -0.200641 0.309605" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.088989 0.0367149 0.001" pos="0.346481 -0.52596 0.517554" quat="0.970322 -0.100467 0.0440383 -0.215503" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0830444 0.0348195 0.001" pos="0.31203 -0.511435 0.474947" quat="0.927062 -0.166018 0.271472 0.198235" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0497147 0.0181422 0.001" pos="-0.0506334 -0.298105 0.737011" quat="0.828968 0.523563 0.0398455 0.192628" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.105754 0.0336114 0.001" pos="0.0710068 -0.419998 0.811985" quat="0.900225 -0.398873 0.0463102 -0.168378" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.101693 0.0434554 0.001" pos="-0.030667 -0.232123 0.558082" quat="0.59798 0.133425 0.485477 0.623642" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0922662 0.0385193 0.001" pos="-0.152479 -0.247954 0.646872" quat="0.463524 -0.333933 0.0719627 0.817591" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.120659 0.0470108 0.001" pos="0.350761 -0.528294 0.597207" quat="0.914194 0.210998 -0.332046 -0.0973403" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0484232 0.0203066 0.001" pos="0.246952 -0.485244 0.4593" quat="0.670598 -0.530327 0.252721 0.452972" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110024 0.0358013 0.001" pos="0.0673499 -0.479329 0.575878" quat="0.98054 -0.115468 0.0273927 0.156391" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0955954 0.0426001 0.001" pos="0.322694 -0.471141 0.501483" quat="0.922658 -0.0983845 0.12543 0.351127" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.106466 0.0393515 0.001" pos="0.353566 -0.536883 0.498877" quat="0.89406 -0.34015 0.255037 -0.141103" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104815 0.0437188 0.001" pos="-0.0884287 -0.397132 0.65333" quat="0.504965 -0.186668 -0.424082 0.728231" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.044278 0.0162119 0.001" pos="-0.118151 -0.579664 0.625822" quat="0.452896 -0.0543705 0.165599 -0.87436" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0734713 0.0307653 0.001" pos="-0.0945265 -0.318189 0.869676" quat="0.341884 0.1902 -0.0355345 0.919607" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.106353 0.0437355 0.001" pos="0.258683 -0.372937 0.498756" quat="0.511585 -0.518506 -0.282564 0.624172" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.100488 0.0445932 0.001" pos="0.0465639 -0.230441 0.557953" quat="0.684038 -0.461567 0.0219044 0.564418" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0404598 0.0160915 0.001" pos="-0.144518 -0.421118 0.554302" quat="0.244392 -0.454218 -0.211542 0.830186" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.121198 0.0453287 0.001" pos="-0.116824 -0.39229 0.476799" quat="0.528514 -0.416197 0.0451307 0.738523" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0886876 0.0306469 0.001" pos="-0.185816 -0.516426 0.619885" quat="0.0589896 -0.0646463 -0.263043 0.960807" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0635401 0.020231 0.001" pos="0.314863 -0.515586 0.549846" quat="0.915519 -0.284804 -0.121759 -0.256684" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0429573 0.015 0.001" pos="-0.135391 -0.524256 0.608368" quat="0.0666466 -0.0230749 0.457922 0.88619" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0651604 0.0205971 0.001" pos="-0.0165998 -0.574641 0.626496" quat="0.905456 0.0506943 -0.280943 -0.314087" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0791322 0.0268986 0.001" pos="0.239071 -0.399043 0.48849" quat="0.657839 0.205235 0.430365 0.58302" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0775529 0.0282348 0.001" pos="0.328275 -0.528118 0.578251" quat="0.945685 -0.0457387 -0.187696 -0.261453" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0831982 0.0312354 0.001" pos="-0.160743 -0.435068 0.629226" quat="0.59897 0.190304 -0.0114183 0.777746" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119203 0.05 0.001" pos="-0.14758 -0.417355 0.649112" quat="0.502311 -0.00125226 -0.199121 0.841447" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0781594 0.0345892 0.001" pos="0.311032 -0.524507 0.475118" quat="0.928025 0.156035 0.337036 0.0288115" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113949 0.0347961 0.001" pos="0.314591 -0.51176 0.642244" quat="0.887453 0.0577687 -0.454056 -0.0540622" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0709137 0.0282823 0.001" pos="0.297755 -0.565159 0.591612" quat="0.904357 0.0173569 -0.124723 -0.407776" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0853582 0.0359823 0.001" pos="0.305978 -0.459709 0.613868" quat="0.701622 0.458167 0.0433084 0.543997" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0608271 0.0200808 0.001" pos="0.223414 -0.421704 0.506956" quat="0.643054 -0.177179 -0.11438 0.736211" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0554378 0.0195851 0.001" pos="-0.131727 -0.589387 0.639754" quat="0.433451 0.0992236 -0.132106 -0.885902" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.120459 0.0374542 0.001" pos="-0.147841 -0.407328 0.697071" quat="0.646703 0.221749 -0.035994 0.728908" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0960548 0.0303948 0.001" pos="0.0476798 -0.334248 0.735665" quat="0.734082 -0.355634 -0.41262 -0.405454" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.104785 0.0402425 0.001" pos="-0.154053 -0.441876 0.899993" quat="0.243182 -0.110761 -0.177254 -0.947194" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0812798 0.0295534 0.001" pos="0.289165 -0.475463 0.439255" quat="0.882812 0.0475014 0.459337 0.085998" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.117934 0.05 0.001" pos="0.193137 -0.561123 0.671595" quat="0.487798 -0.358331 -0.390938 -0.693412" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0668646 0.0223104 0.001" pos="0.205864 -0.434118 0.580925" quat="0.599312 0.00596957 -0.255134 0.758746" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.064806 0.0279312 0.001" pos="-0.0816748 -0.556857 0.669049" quat="0.463088 -0.197035 -0.330648 -0.798373" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0953728 0.0359939 0.001" pos="-0.109064 -0.60328 0.670691" quat="0.503422 -0.0960573 -0.207933 -0.833129" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0834587 0.0319678 0.001" pos="-0.095621 -0.442781 0.681916" quat="0.656908 0.188617 -0.0843725 0.725104" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.114555 0.0357491 0.001" pos="0.350725 -0.531494 0.466298" quat="0.920488 -0.29153 0.244101 -0.0901512" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0713559 0.0319756 0.001" pos="-0.0549478 -0.417309 0.653456" quat="0.597536 -0.159633 -0.262826 0.740534" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.114863 0.0376025 0.001" pos="-0.187882 -0.451569 0.644311" quat="0.332159 -0.00112854 -0.0825699 0.939602" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0707405 0.0215358 0.001" pos="-0.0841048 -0.435283 0.634011" quat="0.452985 0.231165 0.218854 0.832749" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120113 0.043948 0.001" pos="0.350438 -0.610783 0.490712" quat="0.694058 -0.570152 0.439364 -0.0130594" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0619678 0.0270177 0.001" pos="-0.167792 -0.465187 0.637244" quat="0.35969 -0.34856 -0.692139 0.519684" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0672835 0.0233975 0.001" pos="-0.116948 -0.434986 0.888421" quat="0.30387 -0.0959357 -0.184158 -0.929809" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0448121 0.015 0.001" pos="0.283551 -0.599077 0.534333" quat="0.780351 0.254728 -0.0550691 -0.568448" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.108289 0.0368733 0.001" pos="-0.123282 -0.409636 0.680299" quat="0.409883 0.241928 0.302509 0.825806" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0406027 0.015 0.001" pos="-0.075467 -0.425162 0.599056" quat="0.865766 0.339774 0.0126012 0.367211" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0467563 0.0179048 0.001" pos="0.0215885 -0.486212 0.631549" quat="0.93164 0.331434 0.0888495 0.119604" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0630354 0.0204852 0.001" pos="0.240867 -0.448273 0.510844" quat="0.823287 0.123824 0.237293 0.500558" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0651014 0.0219999 0.001" pos="0.217372 -0.422533 0.50074" quat="0.583208 -0.331359 -0.257226 0.695632" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.113127 0.0419722 0.001" pos="0.291774 -0.426869 0.554436" quat="0.875215 -0.103288 -0.0934095 0.463255" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.063187 0.0203847 0.001" pos="-0.0832749 -0.516244 0.697096" quat="0.906556 0.145887 -0.356777 0.171998" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0756166 0.0326182 0.001" pos="0.3231 -0.513303 0.481446" quat="0.960842 0.0743305 0.206924 -0.168645" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.124922 0.0382658 0.001" pos="-0.0708863 -0.271794 0.754696" quat="0.073851 0.433771 -0.000475901 0.897991" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0973073 0.0373556 0.001" pos="-0.0129565 -0.200545 0.589707" quat="0.487421 -0.391106 -0.170427 0.761848" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0698394 0.0254722 0.001" pos="0.080477 -0.334532 0.650141" quat="0.977229 -0.0275081 -0.193189 -0.0833406" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.118917 0.0478901 0.001" pos="0.0259015 -0.412809 0.634433" quat="0.881952 -0.177905 -0.153509 0.408589" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0998708 0.0427805 0.001" pos="0.317573 -0.446965 0.550125" quat="0.896983 -0.0118596 0.0433294 0.439776" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0427116 0.0165896 0.001" pos="0.249621 -0.543379 0.61253" quat="0.67587 -0.315935 -0.204815 -0.633589" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0566336 0.0226523 0.001" pos="0.255993 -0.57035 0.555889" quat="0.872325 -0.171587 -0.0669102 -0.452913" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0644017 0.0264133 0.001" pos="-0.202287 -0.424876 0.58974" quat="0.103074 -0.0240096 0.423775 0.899563" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0616759 0.0244284 0.001" pos="-0.198649 -0.439835 0.612471" quat="0.0305285 0.0901503 -0.21162 0.972707" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0768938 0.0304777 0.001" pos="0.0478364 -0.22954 0.588765" quat="0.743438 -0.376218 0.0932265 0.545039" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0695662 0.0303549 0.001" pos="-0.133537 -0.572699 0.683495" quat="0.798152 -0.0307197 -0.483138 -0.358592" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.124146 0.0459038 0.001" pos="-0.133155 -0.285502 0.888709" quat="0.456448 0.0398684 -0.248144 0.853516" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.10425 0.0314949 0.001" pos="-0.0571246 -0.276436 0.895698" quat="0.689784 -0.00947638 -0.199007 0.696063" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0985916 0.0383608 0.001" pos="-0.256128 -0.499422 0.567501" quat="0.151874 -0.210653 0.118063 0.958447" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0684695 0.02694 0.001" pos="0.26654 -0.573396 0.520659" quat="0.806882 -0.492779 0.15976 -0.283879" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0973347 0.0338729 0.001" pos="0.264364 -0.400939 0.537898" quat="0.78573 -0.151892 0.0103213 0.599542" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0936956 0.0338083 0.001" pos="0.0554286 -0.412838 0.786074" quat="0.990274 -0.0268881 -0.0100826 -0.136135" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0843627 0.0276073 0.001" pos="-0.0158196 -0.305261 0.752348" quat="0.942584 0.294944 -0.0984621 0.121855" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.118599 0.0412411 0.001" pos="0.0749835 -0.409236 0.826978" quat="0.872983 0.474509 -0.11116 -0.0196188" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0976251 0.0328174 0.001" pos="0.0881213 -0.233164 0.586563" quat="0.91485 0.0163737 0.261179 0.307518" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.101872 0.0391563 0.001" pos="-0.154418 -0.623682 0.688746" quat="0.628599 -0.380538 -0.0330122 -0.677469" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0800774 0.0302497 0.001" pos="-0.133753 -0.371674 0.801733" quat="0.518602 -0.335057 -0.315111 -0.720759" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.100088 0.0444314 0.001" pos="-0.15431 -0.353211 0.894632" quat="0.171744 0.15752 -0.00912384 0.972424" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0918252 0.0334668 0.001" pos="-0.0598202 -0.228658 0.616641" quat="0.396712 -0.173307 -0.25721 0.86396" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0917833 0.0303572 0.001" pos="0.113904 -0.292011 0.62402" quat="0.973087 -0.216668 0.0132168 0.0773378" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.108276 0.0403824 0.001" pos="-0.0197834 -0.50493 0.804043" quat="0.800604 0.0958689 -0.197698 -0.557456" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0419344 0.015 0.001" pos="-0.0899455 -0.348802 0.79743" quat="0.399238 0.00793365 -0.441872 0.803303" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.112897 0.0482574 0.001" pos="0.339176 -0.601535 0.464239" quat="0.888278 0.176129 0.285722 -0.313535" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0726304 0.0261766 0.001" pos="-0.112051 -0.333924 0.890884" quat="0.338559 0.197926 0.0910348 0.915377" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0470939 0.0199767 0.001" pos="-0.0421222 -0.423782 0.872662" quat="0.56036 -0.32451 -0.0279909 -0.761516" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0652981 0.0248936 0.001" pos="-0.0999083 -0.451942 0.874068" quat="0.438916 -0.100014 -0.109275 -0.886233" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.113714 0.0453664 0.001" pos="0.0324134 -0.329379 0.76452" quat="0.597662 -0.465527 -0.384174 -0.527726" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.11115 0.049557 0.001" pos="0.0713513 -0.305354 0.81954" quat="0.953206 0.0956047 0.0857611 0.273685" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0762753 0.0337059 0.001" pos="0.266596 -0.482033 0.619073" quat="0.824693 0.13285 -0.51672 0.187703" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0604396 0.0223107 0.001" pos="-0.196446 -0.441851 0.614997" quat="-0.00255228 0.116483 0.0464868 0.992101" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0607477 0.0238694 0.001" pos="0.282901 -0.619165 0.555157" quat="0.717907 -0.296597 0.192671 -0.599598" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0520894 0.016709 0.001" pos="0.027193 -0.309121 0.708881" quat="0.688199 -0.343998 -0.466066 -0.43684" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0569932 0.0252319 0.001" pos="-0.121377 -0.485829 0.684796" quat="0.178072 0.109441 -0.0375644 0.977191" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0706385 0.0307196 0.001" pos="0.289224 -0.622973 0.580323" quat="0.791579 0.00556175 -0.072263 -0.606754" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0471719 0.015 0.001" pos="0.00875174 -0.539642 0.615103" quat="0.965462 -0.0952191 -0.053371 -0.236574" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0930339 0.0344195 0.001" pos="-0.0749342 -0.253749 0.607747" quat="0.393432 -0.0500953 -0.112129 0.911114" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0760381 0.0311341 0.001" pos="-0.0663409 -0.297345 0.667024" quat="0.260492 0.245174 -0.29331 0.886568" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0896225 0.0338438 0.001" pos="-0.210244 -0.306907 0.729858" quat="0.119076 0.0807391 -0.0454694 0.988552" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0434616 0.015 0.001" pos="-0.00394111 -0.419855 0.858098" quat="0.813662 -0.280712 -0.0144137 -0.508868" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.06173 0.0247057 0.001" pos="-0.00195506 -0.301467 0.836092" quat="0.767305 -0.328158 -0.188077 0.517863" material="leaf"/>
    <geom name="leaf_161" type="ellipsoid" size="0.0538508 0.0191884 0.001" pos="-0.105466 -0.365865 0.780635" quat="0.683798 -0.260412 -0.329228 -0.596837" material="leaf"/>
    <geom name="leaf_162" type="ellipsoid" size="0.0626287 0.0238632 0.001" pos="-0.100837 -0.499495 0.685525" quat="-0.0272125 0.280501 0.145312 0.9484" material="leaf"/>
    <geom name="leaf_163" type="ellipsoid" size="0.0757571 0.0228331 0.001" pos="-0.0770424 -0.40789 0.671264" quat="0.642282 0.591465 -0.201644 0.443827" material="leaf"/>
    <geom name="leaf_164" type="ellipsoid" size="0.100663 0.0317318 0.001" pos="-0.158651 -0.392721 0.801221" quat="0.510886 -0.171169 -0.44856 -0.713085" material="leaf"/>
    <geom name="leaf_165" type="ellipsoid" size="0.112765 0.047265 0.001" pos="0.173383 -0.53304 0.664183" quat="-0.0801828 -0.542562 0.278554 -0.788419" material="leaf"/>
    <geom name="leaf_166" type="ellipsoid" size="0.0799569 0.0340755 0.001" pos="0.284755 -0.466361 0.439575" quat="0.804435 -0.3244 0.376356 0.325585" material="leaf"/>
    <geom name="leaf_167" type="ellipsoid" size="0.0679026 0.0250445 0.001" pos="-0.0599391 -0.568541 0.680369" quat="0.601421 -0.109425 -0.364493 -0.70247" material="leaf"/>
    <geom name="leaf_168" type="ellipsoid" size="0.0652555 0.0276612 0.001" pos="0.0313707 -0.474646 0.614067" quat="0.925071 -0.31233 -0.0144577 0.215604" material="leaf"/>
    <geom name="leaf_169" type="ellipsoid" size="0.0541772 0.0173514 0.001" pos="0.289872 -0.52737 0.532508" quat="0.978793 -0.0895343 0.144095 -0.114822" material="leaf"/>
    <geom name="leaf_170" type="ellipsoid" size="0.117026 0.0371179 0.001" pos="0.075231 -0.413068 0.863843" quat="0.99096 -0.0561441 -0.0834459 -0.0887896" material="leaf"/>
    <geom name="leaf_171" type="ellipsoid" size="0.0777523 0.0255245 0.001" pos="0.0249019 -0.441258 0.849246" quat="0.908605 -0.0369009 -0.110295 -0.401136" material="leaf"/>
    <geom name="leaf_172" type="ellipsoid" size="0.0720736 0.0291063 0.001" pos="-0.170449 -0.357654 0.771744" quat="0.26487 -0.293862 -0.195956 -0.897268" material="leaf"/>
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
    <body name="avocado" pos="0.000926866 -0.358491 0.561599" quat="0.994591 0.0596686 -0.0850183 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022417 0.022417 0.0278401" pos="0 0 -0.00678821" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167735 0.0167735 0.0257013" pos="0 0 0.00892696" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0326283 -0.0021819 -0.000339057 0.0627185" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0021819 -0.000339057 0.0627185 -0.00872762 -0.00135623 0.0928088" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00872762 -0.00135623 0.0928088 -0.0196371 -0.00305151 0.122899" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0243599 -0.0114652 0.587903" xyaxes="-0.997828 0.0658778 0 -0.0100617 -0.152401 0.988267" fovy="69.4"/>
  </worldbody>
</mujoco>
