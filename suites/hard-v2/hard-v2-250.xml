<mujoco model="hard-v2-250">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.305065" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.305065 -0.0560215 -0.581679 0.443434" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0560215 -0.581679 0.443434 -0.118513 -0.665043 0.469537" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.118513 -0.665043 0.469537 -0.162836 -0.705149 0.517409" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.118513 -0.665043 0.469537 -0.191468 -0.704904 0.459374" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0560215 -0.581679 0.443434 -0.158859 -0.572482 0.484197" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.158859 -0.572482 0.484197 -0.217431 -0.538961 0.53392" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.158859 -0.572482 0.484197 -0.226543 -0.56321 0.470376" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.158859 -0.572482 0.484197 -0.217793 -0.567854 0.535285" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.305065 0.101537 -0.613716 0.538645" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.101537 -0.613716 0.538645 0.23863 -0.666188 0.640807" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.23863 -0.666188 0.640807 0.290614 -0.725778 0.744296" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.23863 -0.666188 0.640807 0.302154 -0.737629 0.716951" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.101537 -0.613716 0.538645 0.115506 -0.614988 0.723318" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.115506 -0.614988 0.723318 0.114963 -0.66627 0.855551" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.115506 -0.614988 0.723318 0.120395 -0.676152 0.843855" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.115506 -0.614988 0.723318 0.101701 -0.568483 0.833489" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.305065 0.0020323 -0.445611 0.528206" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0020323 -0.445611 0.528206 -0.0224672 -0.428447 0.706367" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0224672 -0.428447 0.706367 -0.0711191 -0.433957 0.835025" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0224672 -0.428447 0.706367 -0.0773841 -0.364417 0.795592" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0020323 -0.445611 0.528206 -0.0427778 -0.420833 0.664161" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0427778 -0.420833 0.664161 -0.0956063 -0.431841 0.738055" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0427778 -0.420833 0.664161 -0.0958163 -0.425977 0.760281" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0020323 -0.445611 0.528206 -0.0609784 -0.352784 0.661909" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0609784 -0.352784 0.661909 -0.104159 -0.325615 0.724306" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0609784 -0.352784 0.661909 -0.0785755 -0.314333 0.685889" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="-0.0382347 -0.410063 0.731985 -0.00536988 -0.355457 0.713025" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.124875 0.047651 0.001" pos="0.39578 -0.802338 0.63732" quat="0.91714 0.00660438 0.299967 -0.262355" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.123868 0.0452556 0.001" pos="-0.343963 -0.602344 0.533347" quat="0.110779 -0.254858 0.139763 -0.95039" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.102178 0.0321576 0.001" pos="-0.00311082 -0.224782 0.689924" quat="0.905431 -0.0469525 -0.04079 0.419912" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0585665 0.0184714 0.001" pos="-0.191793 -0.56409 0.587775" quat="0.687672 -0.230487 -0.605364 -0.3279" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.103337 0.0355921 0.001" pos="-0.211471 -0.374729 0.715606" quat="0.146118 0.158849 -0.592315 -0.77626" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0705214 0.0291144 0.001" pos="0.0363426 -0.623667 0.815823" quat="0.274599 -0.0784959 -0.435227 -0.853821" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0802715 0.0286854 0.001" pos="0.256236 -0.806427 0.718424" quat="0.60877 -0.0020558 0.058837 -0.791159" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0770873 0.0312045 0.001" pos="0.0383127 -0.703101 0.824824" quat="0.286498 -0.0307261 0.0124481 -0.957507" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0902412 0.037515 0.001" pos="-0.290847 -0.506392 0.468216" quat="0.214581 -0.294875 0.112547 0.924304" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0873932 0.0336075 0.001" pos="0.0747275 -0.594 0.915904" quat="0.485766 0.259916 -0.169457 0.817166" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0729033 0.0306778 0.001" pos="0.301293 -0.809587 0.720025" quat="0.747453 0.0453305 0.145482 -0.646603" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0631762 0.024502 0.001" pos="-0.147376 -0.484933 0.715381" quat="0.393526 0.0675786 0.180509 -0.898881" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0905326 0.0380021 0.001" pos="-0.152242 -0.343903 0.74651" quat="0.455892 -0.134668 -0.344478 0.809544" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.122409 0.0406094 0.001" pos="0.0185899 -0.400144 0.868602" quat="0.79897 -0.325433 -0.464945 -0.198911" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10669 0.0467435 0.001" pos="0.135345 -0.747722 0.743331" quat="0.67604 0.353665 -0.224598 -0.606173" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0674419 0.0267989 0.001" pos="-0.157297 -0.288115 0.678096" quat="0.265171 -0.234655 -0.0545632 0.933619" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0990247 0.0378749 0.001" pos="0.209042 -0.758042 0.816935" quat="0.226211 -0.302965 -0.204665 -0.902858" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0530124 0.0191028 0.001" pos="-0.258142 -0.585315 0.561581" quat="0.368607 -0.244189 0.0301738 -0.896432" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.111843 0.044015 0.001" pos="-0.282398 -0.742304 0.537952" quat="0.117593 -0.350592 0.118949 -0.921471" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0969199 0.0427163 0.001" pos="0.0134765 -0.511067 0.816854" quat="0.771387 -0.404391 -0.0475741 -0.489047" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0543186 0.0179824 0.001" pos="0.264229 -0.792001 0.725534" quat="0.438713 -0.252061 0.252062 -0.824901" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0588338 0.0208951 0.001" pos="-0.0114088 -0.450301 0.871455" quat="0.913626 0.223457 -0.337141 -0.0411256" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0828051 0.0307752 0.001" pos="-0.15387 -0.415541 0.785641" quat="0.149931 -0.12173 0.316483 -0.928731" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0801805 0.0287881 0.001" pos="0.377839 -0.718799 0.716043" quat="0.996925 -0.0112385 0.0774674 -0.00349364" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.066669 0.0225587 0.001" pos="0.136287 -0.743056 0.842244" quat="0.780737 -0.144592 0.181832 -0.580069" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0993806 0.0324551 0.001" pos="-0.195448 -0.321265 0.662504" quat="0.0443558 -0.184304 -0.0898029 0.977753" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0536098 0.0207126 0.001" pos="0.233716 -0.709981 0.770149" quat="-0.0210294 -0.431091 0.0452867 -0.900926" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0853065 0.0324704 0.001" pos="-0.137378 -0.706061 0.614427" quat="0.70178 -0.366617 -0.53871 -0.287904" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0779904 0.0299675 0.001" pos="0.0471153 -0.733391 0.8449" quat="0.322416 0.0450778 -0.148004 -0.933869" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0460623 0.015 0.001" pos="-0.0221063 -0.340877 0.782053" quat="0.889981 0.0530495 -0.137711 0.431457" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0578862 0.0194264 0.001" pos="-0.233838 -0.51242 0.426913" quat="0.50951 -0.316628 0.130772 0.789332" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.102609 0.0404256 0.001" pos="-0.172999 -0.488442 0.819223" quat="0.209927 0.126325 -0.317445 -0.916079" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0413211 0.015 0.001" pos="0.156358 -0.563666 0.79025" quat="0.96157 -0.0228019 -0.105459 0.252471" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0438481 0.0184511 0.001" pos="0.326937 -0.687021 0.765283" quat="0.804128 0.427409 -0.055352 0.409434" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0966934 0.0386019 0.001" pos="0.198799 -0.530748 0.781073" quat="0.937816 -0.131381 -0.114416 0.30025" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0620045 0.0216813 0.001" pos="-0.242677 -0.495227 0.539464" quat="0.565088 -0.131787 -0.2327 0.780486" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.111722 0.0398442 0.001" pos="0.0156175 -0.242304 0.687055" quat="0.836476 0.365208 0.104139 0.395079" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0977703 0.0293511 0.001" pos="-0.117724 -0.332825 0.852839" quat="0.531555 0.103977 0.0158151 0.840469" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0991673 0.0393559 0.001" pos="0.257918 -0.830121 0.724377" quat="0.614674 0.0478749 0.00510278 -0.78731" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0446527 0.0195444 0.001" pos="0.3422 -0.715458 0.721453" quat="0.991562 -0.11058 0.0641408 0.0215141" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0923169 0.0319778 0.001" pos="-0.0524869 -0.334308 0.856179" quat="0.720968 -0.182748 -0.396431 0.538193" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0611 0.0188292 0.001" pos="0.0530199 -0.537637 0.774877" quat="0.371417 0.0324884 0.231413 0.898578" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0872842 0.0377177 0.001" pos="-0.26308 -0.565857 0.535882" quat="-0.0747009 0.273314 0.320548 0.903863" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0796281 0.0278681 0.001" pos="0.20473 -0.690658 0.872915" quat="0.985506 0.0556309 -0.100161 -0.125105" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0618062 0.0258064 0.001" pos="0.353594 -0.775368 0.674185" quat="0.709063 -0.576278 0.406032 -0.0164879" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0751339 0.0322106 0.001" pos="0.129934 -0.593701 0.902678" quat="0.638196 0.418998 -0.0626929 0.642818" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0574562 0.0237383 0.001" pos="0.189938 -0.675639 0.840277" quat="0.989957 0.0714837 -0.109085 -0.0545538" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0769571 0.0275541 0.001" pos="-0.195994 -0.522864 0.621883" quat="0.742908 0.254257 -0.540202 0.302694" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109978 0.0337618 0.001" pos="-0.173132 -0.4162 0.678602" quat="0.270808 0.0908138 -0.380055 -0.879758" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104951 0.0405514 0.001" pos="-0.127406 -0.279049 0.732383" quat="0.492567 -0.166593 0.183083 0.834329" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0672627 0.0251242 0.001" pos="-0.267308 -0.51114 0.50164" quat="0.401062 0.0615709 -0.296482 0.864556" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0532595 0.0180341 0.001" pos="-0.138095 -0.462465 0.697713" quat="0.178607 0.253399 -0.334017 -0.890124" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0896732 0.0312031 0.001" pos="-0.0167585 -0.364229 0.891055" quat="0.751765 0.441042 -0.071484 0.484996" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109778 0.0436478 0.001" pos="-0.146213 -0.456412 0.815625" quat="0.343554 -0.147683 -0.248483 -0.893542" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0942667 0.0371548 0.001" pos="-0.303832 -0.621899 0.503004" quat="0.255288 -0.179772 0.118026 -0.942645" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.104074 0.0390228 0.001" pos="-0.126291 -0.52767 0.710018" quat="0.500447 0.0919004 -0.143845 -0.848773" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0951645 0.0368364 0.001" pos="0.313831 -0.817812 0.648892" quat="0.613604 0.477554 -0.0825036 -0.623399" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0440996 0.015 0.001" pos="-0.121329 -0.407915 0.823677" quat="0.208289 0.0869753 0.501668 0.835093" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0995755 0.0397948 0.001" pos="0.00446376 -0.672771 0.865578" quat="0.0516291 -0.121728 0.0495518 -0.98998" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0711218 0.0214773 0.001" pos="0.179445 -0.606294 0.843706" quat="0.915386 0.187492 -0.206314 0.290431" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0712323 0.0258962 0.001" pos="0.197352 -0.633537 0.816118" quat="0.937787 0.284 -0.155492 0.125388" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0823949 0.0273018 0.001" pos="0.190284 -0.567864 0.872515" quat="0.975966 -0.0314811 -0.215634 0.000658503" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0625083 0.0255894 0.001" pos="-0.203545 -0.780477 0.467858" quat="0.582167 -0.279951 0.253406 -0.720066" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0982626 0.0350339 0.001" pos="-0.000382468 -0.37384 0.899914" quat="0.862919 -0.260076 -0.389292 0.19022" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0979065 0.0411632 0.001" pos="0.114262 -0.569005 0.902719" quat="0.657712 0.252763 -0.214223 0.676487" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0770736 0.0255501 0.001" pos="-0.0608217 -0.304676 0.774093" quat="0.740392 0.205164 -0.588409 0.251994" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105918 0.0332416 0.001" pos="-0.217379 -0.579084 0.363297" quat="0.242501 0.55046 0.257703 -0.756159" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.105191 0.0409153 0.001" pos="-0.295514 -0.650693 0.425256" quat="0.447314 0.113973 0.199379 -0.864389" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.119581 0.0461426 0.001" pos="-0.0074704 -0.702106 0.826481" quat="0.177663 -0.113499 0.271496 -0.939065" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0702275 0.0239741 0.001" pos="-0.085581 -0.351108 0.799697" quat="0.738113 -0.123435 -0.401574 0.527913" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0739243 0.025776 0.001" pos="0.366338 -0.728207 0.704353" quat="0.985201 -0.0987194 0.124158 -0.0649449" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.109726 0.0335994 0.001" pos="0.215234 -0.725925 0.780496" quat="0.929566 0.158455 -0.022381 -0.332112" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0764503 0.030168 0.001" pos="0.31044 -0.709891 0.803698" quat="0.271326 0.686793 -0.044981 0.672811" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0918921 0.0387429 0.001" pos="0.392772 -0.743947 0.718614" quat="0.885255 -0.440658 0.147053 -0.0228027" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0532933 0.0194994 0.001" pos="-0.260299 -0.535066 0.484836" quat="-0.145642 -0.271857 -0.662321 0.682798" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.060204 0.0254053 0.001" pos="0.061505 -0.716245 0.847171" quat="0.376828 -0.0487623 0.135211 -0.915063" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113984 0.0431013 0.001" pos="-0.0520229 -0.245365 0.762339" quat="0.717318 -0.25395 -0.0913685 0.642351" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0634837 0.0263674 0.001" pos="0.16204 -0.617442 0.89124" quat="0.88132 0.151688 -0.243579 0.375413" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0691938 0.0310602 0.001" pos="0.13872 -0.746474 0.845981" quat="0.793902 0.103951 -0.006851 -0.599056" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0467988 0.0152648 0.001" pos="-0.126023 -0.372805 0.757685" quat="0.475571 -0.311347 -0.0295943 -0.822204" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0464627 0.017714 0.001" pos="-0.0475726 -0.31202 0.730745" quat="0.832295 -0.0754459 -0.536959 0.115183" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0570062 0.0185188 0.001" pos="0.181164 -0.65492 0.881502" quat="0.858273 -0.472293 -0.19994 -0.0181973" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.121074 0.0498306 0.001" pos="-0.175328 -0.485245 0.650922" quat="0.798535 0.11647 -0.495142 0.321886" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0913211 0.0327406 0.001" pos="-0.111495 -0.425296 0.875806" quat="0.520131 -0.262768 -0.35625 -0.730412" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.093928 0.0410639 0.001" pos="0.408152 -0.71353 0.70996" quat="0.878598 -0.46327 -0.0233673 0.113583" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114323 0.0471419 0.001" pos="0.231182 -0.838826 0.733732" quat="0.438744 -0.24974 0.243562 -0.828137" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113783 0.0401345 0.001" pos="-0.168028 -0.468232 0.623771" quat="0.694098 0.42691 -0.202532 0.543099" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0887704 0.0325226 0.001" pos="-0.17 -0.447579 0.813787" quat="0.0250068 0.088858 -0.518565 -0.850041" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0829051 0.0253263 0.001" pos="0.175549 -0.510391 0.822095" quat="0.926891 -0.0726418 -0.0751579 0.360484" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124405 0.0405767 0.001" pos="-0.0380668 -0.218607 0.784429" quat="0.857098 0.049346 -0.225067 0.460753" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.117295 0.0476174 0.001" pos="0.00942622 -0.437802 0.826674" quat="0.894092 0.179756 -0.409456 0.0251708" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0615148 0.0267031 0.001" pos="-0.234589 -0.749063 0.504536" quat="0.370577 -0.283891 -0.125642 -0.875381" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0823133 0.0350207 0.001" pos="-0.05989 -0.24638 0.624299" quat="0.741421 -0.1371 0.265124 0.601006" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116092 0.0368998 0.001" pos="-0.243899 -0.688598 0.543367" quat="0.468917 0.312405 -0.598497 -0.569492" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0660707 0.0226206 0.001" pos="-0.105618 -0.752547 0.526524" quat="0.825442 0.225329 -0.334038 -0.395336" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119443 0.0476559 0.001" pos="-0.068335 -0.551062 0.793892" quat="0.704383 0.32445 -0.482404 -0.407263" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.105143 0.0336684 0.001" pos="0.27006 -0.737904 0.832728" quat="0.0731355 -0.600905 -0.0942926 -0.790363" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.052564 0.021674 0.001" pos="-0.272642 -0.550816 0.499701" quat="0.0825318 -0.295442 -0.164916 0.937393" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.075646 0.0299543 0.001" pos="-0.173338 -0.463377 0.735463" quat="0.193427 0.14864 -0.149364 -0.958218" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.094865 0.0414249 0.001" pos="0.353124 -0.786446 0.638645" quat="0.884598 -0.096739 0.35326 -0.288679" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0854082 0.0284898 0.001" pos="0.0411136 -0.642386 0.84672" quat="0.300572 -0.292815 0.0725211 -0.904797" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0897492 0.0298158 0.001" pos="-0.0952824 -0.221246 0.725124" quat="0.686692 -0.266134 -0.2494 0.62883" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.121315 0.044765 0.001" pos="-0.187585 -0.431094 0.840217" quat="0.20631 -0.230693 0.236486 -0.921027" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.115769 0.0440523 0.001" pos="0.162173 -0.650172 0.913006" quat="0.79852 -0.301579 -0.230623 -0.467149" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110751 0.0344154 0.001" pos="0.00249244 -0.721108 0.868059" quat="0.212548 -0.0873341 0.160429 -0.959926" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0897905 0.0354763 0.001" pos="0.020986 -0.694987 0.865551" quat="0.122425 -0.107565 -0.168612 -0.972117" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.047722 0.015 0.001" pos="0.145761 -0.593665 0.870348" quat="0.884711 -0.261764 -0.243654 -0.298997" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0621391 0.0195273 0.001" pos="0.0415176 -0.650785 0.786513" quat="0.0698147 -0.129758 0.351644 -0.924465" material="leaf"/>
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
    <body name="avocado" pos="-0.0129628 -0.360899 0.601879" quat="0.999739 -0.0156534 0.016614 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177818 0.0177818 0.0179471" pos="0 0 -0.00428274" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0133823 0.0133823 0.0165978" pos="0 0 0.0056321" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0202298 0.000432635 0.000217438 0.0506376" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000432635 0.000217438 0.0506376 0.00173054 0.000869754 0.0810453" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00173054 0.000869754 0.0810453 0.00389371 0.00195695 0.111453" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0364482 -0.0292412 0.556048" xyaxes="-0.999173 -0.0406503 0 -0.00403196 0.0991045 0.995069" fovy="69.4"/>
  </worldbody>
</mujoco>
