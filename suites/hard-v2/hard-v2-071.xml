<mujoco model="hard-v2-071">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.259065" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.259065 -0.0166429 -0.423086 0.43493" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0166429 -0.423086 0.43493 0.0106061 -0.322108 0.546573" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0106061 -0.322108 0.546573 0.0505097 -0.268382 0.584034" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0106061 -0.322108 0.546573 0.0262166 -0.266285 0.573569" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0106061 -0.322108 0.546573 -0.00578532 -0.266289 0.573661" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0166429 -0.423086 0.43493 -0.0838288 -0.337003 0.532063" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0838288 -0.337003 0.532063 -0.0934892 -0.270225 0.560189" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0838288 -0.337003 0.532063 -0.16147 -0.293413 0.589416" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0838288 -0.337003 0.532063 -0.0843877 -0.28433 0.622932" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0166429 -0.423086 0.43493 -0.0410661 -0.401792 0.563084" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0410661 -0.401792 0.563084 -0.059304 -0.411332 0.640977" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0410661 -0.401792 0.563084 -0.0652236 -0.338124 0.641534" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.259065 -0.0603448 -0.571829 0.392682" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0603448 -0.571829 0.392682 -0.177396 -0.5786 0.449069" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.177396 -0.5786 0.449069 -0.249928 -0.551257 0.505946" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.177396 -0.5786 0.449069 -0.250733 -0.550265 0.513315" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.177396 -0.5786 0.449069 -0.237572 -0.55237 0.493759" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0603448 -0.571829 0.392682 -0.0576082 -0.60134 0.489506" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0576082 -0.60134 0.489506 -0.0713552 -0.639494 0.543118" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0576082 -0.60134 0.489506 -0.105988 -0.603692 0.546195" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.259065 0.0709658 -0.666024 0.473086" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0709658 -0.666024 0.473086 0.143473 -0.822724 0.55296" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.143473 -0.822724 0.55296 0.19922 -0.926049 0.560797" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.143473 -0.822724 0.55296 0.155957 -0.90716 0.63165" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.143473 -0.822724 0.55296 0.189218 -0.890318 0.66782" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0709658 -0.666024 0.473086 0.070318 -0.810544 0.607353" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.070318 -0.810544 0.607353 0.101472 -0.86514 0.729974" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.070318 -0.810544 0.607353 0.136011 -0.865376 0.71431" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.070318 -0.810544 0.607353 0.0915144 -0.849003 0.75546" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0709658 -0.666024 0.473086 0.21422 -0.704127 0.616371" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.21422 -0.704127 0.616371 0.290249 -0.775719 0.698036" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.21422 -0.704127 0.616371 0.247576 -0.707203 0.755397" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.21422 -0.704127 0.616371 0.324119 -0.687343 0.702216" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.259065 0.107806 -0.530215 0.410039" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.107806 -0.530215 0.410039 0.135082 -0.531434 0.54151" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.135082 -0.531434 0.54151 0.189056 -0.530032 0.613607" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.135082 -0.531434 0.54151 0.144697 -0.556904 0.619882" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.107806 -0.530215 0.410039 0.137897 -0.497039 0.523457" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.137897 -0.497039 0.523457 0.198336 -0.463427 0.581979" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.137897 -0.497039 0.523457 0.202394 -0.445354 0.569377" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.137897 -0.497039 0.523457 0.17425 -0.442536 0.57028" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.01 -0.5 0.259065 0.0357538 -0.403125 0.687346" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0943766 0.0391702 0.001" pos="0.075007 -0.788489 0.752641" quat="0.577262 0.214634 -0.534419 0.578876" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.080543 0.032532 0.001" pos="0.312729 -0.615321 0.634225" quat="0.742764 -0.430934 -0.122062 0.497692" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0850347 0.0264445 0.001" pos="0.14293 -0.438792 0.631471" quat="0.541254 0.327957 -0.453072 0.627865" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0930115 0.0319757 0.001" pos="-0.333605 -0.516783 0.452672" quat="0.289756 -0.180038 0.459194 0.820225" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0850649 0.0298115 0.001" pos="0.0475516 -0.210156 0.497195" quat="0.777385 0.123036 0.515842 0.338292" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.104144 0.0410656 0.001" pos="0.0333841 -0.954076 0.703862" quat="0.48493 -0.10962 0.151952 -0.854246" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0480507 0.0182855 0.001" pos="-0.0111243 -0.386634 0.673291" quat="0.908118 0.239569 -0.210623 0.271232" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0688487 0.0288351 0.001" pos="0.00997333 -0.841739 0.694276" quat="0.0273153 -0.266727 0.151438 -0.951408" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107488 0.0466713 0.001" pos="0.193665 -0.893346 0.65084" quat="0.886335 -0.392668 0.163721 -0.182804" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0431028 0.015 0.001" pos="-0.21429 -0.543243 0.542011" quat="0.662591 0.410404 -0.411595 0.472368" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0630477 0.0199593 0.001" pos="-0.0801644 -0.345155 0.664164" quat="0.689005 -0.22716 -0.361831 -0.585448" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0723486 0.0303117 0.001" pos="-0.0751119 -0.303973 0.579155" quat="0.115504 0.117793 -0.48035 0.861422" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.076111 0.0272872 0.001" pos="0.23679 -0.830678 0.714051" quat="0.801484 0.360242 -0.147186 0.454077" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0823432 0.0329224 0.001" pos="0.0158976 -0.179606 0.564956" quat="0.544192 -0.165254 -0.0709112 0.819462" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10705 0.0418786 0.001" pos="-0.0703072 -0.261195 0.677137" quat="0.243487 0.419987 -0.400763 0.77699" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.089344 0.0375454 0.001" pos="0.13196 -0.252541 0.525321" quat="0.955054 -0.0404383 0.266272 0.123838" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0975808 0.0378634 0.001" pos="0.0715447 -0.95052 0.709177" quat="0.531746 -0.0885444 -0.0526226 -0.840617" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0705123 0.0253293 0.001" pos="0.0932388 -0.231308 0.533607" quat="0.940996 0.0800768 0.264893 0.194795" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.120288 0.0421171 0.001" pos="-0.0337277 -0.751445 0.486675" quat="0.638321 0.461194 -0.207926 -0.580183" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114747 0.0417598 0.001" pos="0.064747 -0.183935 0.481005" quat="0.729416 -0.341225 0.234245 0.544653" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103137 0.03226 0.001" pos="0.127979 -0.52445 0.714577" quat="0.152498 0.467168 -0.224146 0.84158" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0433494 0.0153711 0.001" pos="0.237223 -0.502151 0.596078" quat="0.954643 -0.0374574 0.147298 0.256042" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116643 0.043777 0.001" pos="-0.165477 -0.311637 0.71973" quat="0.472238 -0.511635 -0.409098 -0.589797" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0612194 0.0213252 0.001" pos="0.160514 -0.991664 0.558367" quat="0.496062 0.00320566 0.0265232 -0.867876" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0677931 0.0258961 0.001" pos="0.169244 -0.907261 0.711896" quat="0.92136 0.257736 0.0113336 -0.290756" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0716142 0.0303938 0.001" pos="-0.305217 -0.499967 0.468554" quat="0.334785 -0.270918 0.0422955 0.901517" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0670422 0.0209699 0.001" pos="0.0418712 -0.896374 0.660055" quat="0.363535 -0.392876 0.565652 -0.627319" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0940393 0.0374761 0.001" pos="-0.252515 -0.314616 0.536514" quat="0.104246 0.230674 0.0597537 -0.965584" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0480301 0.0177295 0.001" pos="0.111971 -0.793939 0.770974" quat="0.816003 0.104207 -0.206877 0.529605" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.104665 0.04181 0.001" pos="0.310074 -0.941952 0.602964" quat="0.96473 -0.180228 -0.16404 -0.0995215" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0845846 0.0302288 0.001" pos="0.0250971 -0.208789 0.50506" quat="0.714067 -0.345036 0.13489 0.594022" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114748 0.0473205 0.001" pos="0.366014 -0.802436 0.702702" quat="0.859741 0.0751755 -0.120802 -0.490511" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0963978 0.0311381 0.001" pos="0.0484293 -0.890893 0.764332" quat="0.325604 -0.269004 -0.359568 -0.832064" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0608864 0.021419 0.001" pos="-0.250666 -0.474946 0.522579" quat="0.689332 0.158948 0.0735442 0.702957" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.110818 0.0486961 0.001" pos="-0.248533 -0.441218 0.449223" quat="0.623959 -0.0227477 0.176642 0.760891" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0789023 0.0324594 0.001" pos="0.15665 -0.983053 0.508137" quat="0.371439 0.414938 -0.167759 -0.81346" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.063149 0.0244083 0.001" pos="0.170226 -0.373296 0.534268" quat="0.608757 -0.321973 -0.00499784 0.725068" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.122275 0.05 0.001" pos="0.306997 -0.848092 0.622961" quat="0.990126 0.129456 -0.000696527 0.0537673" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0719554 0.0316046 0.001" pos="-0.00714075 -0.208879 0.510313" quat="0.650342 -0.249346 0.290527 0.656107" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0833154 0.0267967 0.001" pos="0.23018 -0.842948 0.714181" quat="0.407862 -0.321723 0.245781 -0.818373" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0877822 0.0331079 0.001" pos="0.145728 -0.795686 0.787064" quat="0.738786 -0.109046 -0.555914 0.365053" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0598676 0.0221202 0.001" pos="0.0815292 -0.888378 0.753962" quat="0.153797 -0.392706 0.128342 -0.897584" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.119275 0.0359766 0.001" pos="0.216283 -0.872189 0.725298" quat="0.991269 0.0404374 -0.030143 -0.121828" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0892553 0.0279606 0.001" pos="-0.306278 -0.631731 0.508534" quat="0.380263 -0.111346 0.149085 -0.905967" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0628025 0.0275731 0.001" pos="-0.0223928 -0.276995 0.626322" quat="0.871384 -0.0789 0.0322232 0.483142" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0976793 0.0336391 0.001" pos="0.3098 -0.874765 0.647994" quat="0.759015 0.103207 0.209942 -0.607592" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0559793 0.0183784 0.001" pos="0.166246 -0.972261 0.524233" quat="0.490452 0.238294 0.113125 -0.830587" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.117923 0.0471946 0.001" pos="0.0882471 -0.386238 0.645201" quat="0.411702 0.179328 -0.419663 0.788813" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0650016 0.0277064 0.001" pos="0.231878 -0.821865 0.672838" quat="0.545063 0.162187 -0.308825 -0.762384" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.113157 0.0467337 0.001" pos="0.389352 -0.795762 0.62533" quat="0.949847 0.134579 0.239358 -0.149624" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.085347 0.0357569 0.001" pos="-0.267239 -0.466026 0.45467" quat="0.547999 -0.19796 0.045099 0.811465" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0985891 0.034626 0.001" pos="0.346844 -0.694254 0.730321" quat="0.880318 -0.261724 -0.337788 0.206012" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0822147 0.0325998 0.001" pos="0.014983 -0.292413 0.671999" quat="0.911049 -0.287252 -0.230444 0.185398" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0413081 0.015 0.001" pos="0.105853 -0.927205 0.647722" quat="0.186342 -0.142689 -0.0217116 -0.971826" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0425883 0.0163776 0.001" pos="0.210592 -0.851271 0.70261" quat="0.738199 0.387615 -0.165243 0.526794" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0676151 0.0233304 0.001" pos="-0.261949 -0.62678 0.471561" quat="0.268013 -0.267218 0.625635 -0.682162" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0413297 0.0153859 0.001" pos="0.217068 -0.66002 0.746351" quat="0.503278 -0.204237 -0.616632 0.569881" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.110559 0.0423152 0.001" pos="-0.195729 -0.264858 0.475636" quat="0.334202 -0.262235 0.273965 0.862836" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0515161 0.0164107 0.001" pos="0.141718 -0.822399 0.761245" quat="0.893617 -0.0630404 -0.286983 0.339286" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0983932 0.0378642 0.001" pos="0.148081 -0.977542 0.614525" quat="0.614864 -0.0766476 0.209721 -0.756363" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0693763 0.0304485 0.001" pos="0.197695 -0.374746 0.530053" quat="0.516965 -0.505523 -0.249059 0.644331" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0734889 0.0323413 0.001" pos="-0.253016 -0.593645 0.569924" quat="0.606319 -0.201542 -0.529964 -0.557581" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0594297 0.0265102 0.001" pos="-0.232715 -0.511398 0.430922" quat="0.355389 -0.39777 -0.238876 0.811429" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.058417 0.0188322 0.001" pos="-0.169201 -0.597938 0.511569" quat="0.117764 -0.185563 0.367804 0.903559" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11074 0.0433726 0.001" pos="0.138161 -0.600864 0.700673" quat="0.411946 -0.38165 -0.142891 -0.815" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0900941 0.0340519 0.001" pos="-0.0947463 -0.26317 0.533152" quat="0.066483 -0.186095 -0.460556 0.865353" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117204 0.037021 0.001" pos="0.288546 -0.872425 0.617203" quat="0.622237 0.4356 -0.10228 -0.642349" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0836859 0.0305775 0.001" pos="0.0220482 -0.347741 0.669283" quat="0.943276 0.0629231 -0.30886 0.104292" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0745617 0.0234816 0.001" pos="-0.155218 -0.618962 0.47308" quat="0.205372 0.11712 0.575138 -0.783148" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0580147 0.0205209 0.001" pos="0.222446 -0.394985 0.522587" quat="0.740559 0.333951 0.525191 0.253423" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0741747 0.0296836 0.001" pos="0.25444 -0.642097 0.727309" quat="0.609703 0.243041 -0.383711 0.649583" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118712 0.05 0.001" pos="0.31971 -0.493656 0.53532" quat="0.975581 0.0621625 0.169095 -0.125638" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0430303 0.015 0.001" pos="-0.0536029 -0.296348 0.606077" quat="0.636615 -0.394606 -0.123257 0.65101" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0561089 0.0209493 0.001" pos="-0.22668 -0.576309 0.558675" quat="0.520542 -0.497195 -0.370462 -0.587019" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0973587 0.0437861 0.001" pos="0.159282 -0.397599 0.651126" quat="0.605394 0.0302721 -0.647512 0.461855" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.102945 0.031747 0.001" pos="0.210017 -0.956071 0.454318" quat="0.715663 0.278829 0.441247 -0.464093" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0639648 0.0271437 0.001" pos="0.288096 -0.750565 0.769414" quat="0.328198 0.63747 -0.142405 0.682377" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103567 0.0369439 0.001" pos="-0.12477 -0.316563 0.65609" quat="0.435517 0.151942 0.0531476 0.885671" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0771504 0.0260542 0.001" pos="0.221607 -0.831249 0.713834" quat="0.977192 -0.0976579 -0.0161304 0.187881" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.116933 0.0422011 0.001" pos="0.426634 -0.700164 0.623529" quat="0.929822 0.217226 0.274869 -0.112654" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0959112 0.0338371 0.001" pos="0.397416 -0.622479 0.650048" quat="0.886084 0.212805 0.325875 0.251743" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.109532 0.0469901 0.001" pos="0.216738 -0.793882 0.649246" quat="0.91225 -0.37395 -0.0437809 0.161381" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0536424 0.021598 0.001" pos="0.173818 -0.854915 0.649721" quat="0.971853 -0.148646 0.172865 -0.0593642" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.101603 0.0416136 0.001" pos="0.301036 -0.443451 0.50723" quat="0.949514 -0.146307 0.272861 0.0506363" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0889625 0.0320806 0.001" pos="0.187993 -0.94662 0.67551" quat="0.849055 0.170621 0.122358 -0.484791" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0405282 0.0179065 0.001" pos="0.155147 -0.482562 0.606736" quat="-0.0054028 -0.618244 0.041645 -0.784864" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100753 0.0312134 0.001" pos="0.24699 -0.833917 0.704685" quat="0.980275 -0.135797 0.0227742 0.141776" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0956618 0.0411851 0.001" pos="0.206143 -0.471236 0.634501" quat="0.815663 0.362274 -0.0723309 0.445218" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106599 0.0423949 0.001" pos="0.390117 -0.619011 0.633298" quat="0.806395 -0.42578 0.080645 0.402411" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.116258 0.0381676 0.001" pos="0.238311 -0.804886 0.754538" quat="0.828043 -0.0367961 -0.415578 0.374549" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0639868 0.0228031 0.001" pos="0.192562 -0.425179 0.645109" quat="0.488179 0.44659 -0.404314 0.631481" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0682165 0.0205667 0.001" pos="0.15508 -0.875794 0.69668" quat="0.87512 0.4076 -0.106824 -0.237941" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.121923 0.0404124 0.001" pos="-0.00613856 -0.257405 0.703573" quat="0.191012 0.670923 -0.0925715 0.710498" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0433522 0.0165243 0.001" pos="-0.13906 -0.289751 0.590574" quat="0.144487 0.0923572 0.145614 0.974367" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.106902 0.0357563 0.001" pos="-0.0529844 -0.625076 0.653868" quat="0.84435 -0.0668991 -0.511608 -0.144413" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.090472 0.037377 0.001" pos="0.288659 -0.498103 0.599382" quat="0.914499 -0.269513 -0.0689631 -0.293765" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.051839 0.0188495 0.001" pos="0.0698649 -0.260145 0.528914" quat="0.934279 0.0346632 0.277712 0.2209" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0780541 0.0244517 0.001" pos="-0.114607 -0.230236 0.484327" quat="0.609141 0.025568 0.619104 0.494979" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0471324 0.0209875 0.001" pos="-0.0303863 -0.365241 0.670976" quat="0.855904 0.0118106 -0.276014 0.437156" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0436377 0.0166229 0.001" pos="0.123688 -0.86046 0.650569" quat="0.148344 -0.336899 -0.292251 -0.882656" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.115598 0.0487413 0.001" pos="0.0743568 -0.974724 0.722094" quat="0.547903 0.0327092 -0.213512 -0.808174" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0750736 0.027391 0.001" pos="0.326675 -0.715489 0.742223" quat="0.860144 -0.1842 -0.421669 0.220041" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.112939 0.0371108 0.001" pos="0.000436161 -0.584075 0.621633" quat="0.869385 -0.000249626 -0.463968 0.170011" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0583695 0.0177982 0.001" pos="0.101213 -0.601425 0.563503" quat="0.428772 0.263186 -0.483555 -0.716284" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0916527 0.0396235 0.001" pos="0.269513 -0.869575 0.529718" quat="0.989833 -0.0643354 0.126142 -0.0133848" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.042804 0.0160836 0.001" pos="-0.0521097 -0.237643 0.540991" quat="0.912941 0.136484 0.211316 0.321336" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11418 0.0372041 0.001" pos="0.0680335 -0.971348 0.737619" quat="0.641081 0.0955986 -0.1243 -0.751283" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.12071 0.05 0.001" pos="-0.182562 -0.491944 0.538059" quat="0.465392 0.035889 0.13185 0.874493" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0623114 0.0249396 0.001" pos="0.138747 -0.877546 0.607777" quat="0.904313 -0.0302778 0.231915 -0.357095" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0678193 0.0285192 0.001" pos="0.187947 -0.417336 0.645963" quat="0.201617 0.610023 0.0241499 0.765924" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0815039 0.0350896 0.001" pos="0.0489381 -0.840732 0.741187" quat="0.096239 -0.454652 -0.15846 -0.87116" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0974339 0.0305315 0.001" pos="0.157559 -0.438014 0.659174" quat="0.610418 0.196729 -0.206225 0.739025" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0947171 0.0409918 0.001" pos="0.11755 -0.252915 0.505789" quat="0.906174 -0.22364 0.266013 0.240978" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0854309 0.0302845 0.001" pos="0.269557 -0.908985 0.61647" quat="0.975657 0.0405548 0.116609 -0.181246" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0528912 0.0199944 0.001" pos="0.292076 -0.658923 0.748997" quat="0.83854 0.38377 0.112706 0.369957" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0803921 0.0324689 0.001" pos="-0.0747432 -0.279429 0.569465" quat="0.496874 -0.390827 -0.165095 0.757043" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0848567 0.0327498 0.001" pos="0.27729 -0.930012 0.607144" quat="0.948244 0.175921 -0.259706 -0.049376" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.106901 0.0476034 0.001" pos="-0.000625562 -0.770721 0.757235" quat="0.371856 0.14187 -0.38453 0.832906" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0468897 0.0170149 0.001" pos="-0.244756 -0.59237 0.533511" quat="0.460937 -0.380097 -0.191618 -0.778682" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0577175 0.0228904 0.001" pos="0.128111 -0.944789 0.578753" quat="0.564011 0.119358 0.211605 -0.78922" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0893854 0.0272474 0.001" pos="0.133547 -0.787009 0.789644" quat="0.722693 0.367267 -0.123926 0.572251" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.121936 0.0458303 0.001" pos="-0.309679 -0.442001 0.448985" quat="0.457326 -0.2696 -0.044122 0.846299" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.102807 0.0343545 0.001" pos="-0.00244427 -0.851233 0.769973" quat="0.122648 0.269418 -0.36858 0.881204" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.10855 0.0397031 0.001" pos="0.291975 -0.473113 0.575761" quat="0.840375 0.458563 0.25569 0.134582" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0614688 0.0257494 0.001" pos="0.139424 -0.812283 0.77014" quat="0.859082 0.100672 -0.25506 0.43219" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0682219 0.0300487 0.001" pos="0.166043 -0.808037 0.679181" quat="0.598005 0.368382 -0.263295 0.661333" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0884072 0.038174 0.001" pos="0.31265 -0.616308 0.776482" quat="0.623611 0.235906 -0.321472 0.672393" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0568745 0.0202499 0.001" pos="0.114135 -0.934411 0.715586" quat="0.766343 -0.0284492 0.153742 -0.623115" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0552807 0.0209817 0.001" pos="-0.0495683 -0.68876 0.500711" quat="0.567949 -0.538869 0.538327 -0.311863" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0417666 0.0158566 0.001" pos="0.218196 -0.41995 0.553925" quat="0.821147 0.179943 0.353426 0.4104" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0462411 0.0172253 0.001" pos="0.192299 -0.750162 0.691177" quat="0.257869 -0.393257 0.425225 -0.773328" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0518162 0.0177028 0.001" pos="-0.117388 -0.346561 0.596375" quat="0.157922 -0.0633757 0.0867933 0.981586" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0555984 0.023342 0.001" pos="0.199084 -0.486891 0.60752" quat="0.857658 -0.182733 -0.386407 -0.285869" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0405455 0.015 0.001" pos="0.166429 -0.825652 0.736309" quat="0.883748 0.0711204 -0.213631 0.410236" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.11091 0.046369 0.001" pos="0.0510371 -0.413299 0.700832" quat="0.949038 -0.190477 -0.244312 -0.0579398" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0639308 0.0272514 0.001" pos="-0.159708 -0.280708 0.6151" quat="0.0636916 0.133801 0.377103 0.91424" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0508457 0.0194398 0.001" pos="0.243513 -0.922067 0.648334" quat="0.856957 0.4218 0.0275251 -0.294877" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.12033 0.05 0.001" pos="0.0418988 -0.287993 0.668518" quat="0.865611 0.466083 -0.164352 0.0804477" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0473378 0.0212085 0.001" pos="-0.138301 -0.240663 0.589123" quat="0.74859 -0.0989966 -0.193798 0.626302" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.108257 0.0370693 0.001" pos="0.0483928 -0.629262 0.629121" quat="0.307626 -0.142045 0.161076 -0.926954" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.107049 0.0449104 0.001" pos="-0.211984 -0.367487 0.668048" quat="-0.0261444 -0.522521 0.590709 -0.61429" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0721499 0.0265409 0.001" pos="0.172203 -0.970255 0.49689" quat="0.504378 0.359818 0.169305 -0.766465" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0515095 0.0199982 0.001" pos="0.126835 -0.573429 0.605726" quat="0.530034 -0.240681 -0.321905 -0.746668" material="leaf"/>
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
    <body name="avocado" pos="0.0355383 -0.388521 0.571272" quat="0.996339 0.0837779 -0.0170041 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193046 0.0193046 0.0260465" pos="0 0 -0.00839216" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0132632 0.0132632 0.0234024" pos="0 0 0.0110363" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0324387 0.00046556 0.000553162 0.060562" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00046556 0.000553162 0.060562 0.00186224 0.00221265 0.0886854" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00186224 0.00221265 0.0886854 0.00419004 0.00497846 0.116809" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0683902 -0.0147065 0.535757" xyaxes="-0.995569 0.0940307 0 0.0129327 0.136927 0.990497" fovy="69.4"/>
  </worldbody>
</mujoco>
