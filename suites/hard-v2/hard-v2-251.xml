<mujoco model="hard-v2-251">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.323663" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.323663 0.140428 -0.553038 0.540006" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.140428 -0.553038 0.540006 0.289089 -0.618179 0.654142" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.289089 -0.618179 0.654142 0.420709 -0.621186 0.695754" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.289089 -0.618179 0.654142 0.420229 -0.657182 0.678586" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.140428 -0.553038 0.540006 0.201364 -0.496166 0.694985" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.201364 -0.496166 0.694985 0.204409 -0.476599 0.814576" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.201364 -0.496166 0.694985 0.237311 -0.503678 0.795207" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.323663 -0.00536647 -0.449832 0.565384" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.00536647 -0.449832 0.565384 0.0515681 -0.361278 0.683518" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0515681 -0.361278 0.683518 0.0881211 -0.336127 0.7272" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0515681 -0.361278 0.683518 0.0870394 -0.331682 0.70824" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0515681 -0.361278 0.683518 0.0721875 -0.341278 0.750652" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.00536647 -0.449832 0.565384 -0.0578645 -0.32886 0.660537" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0578645 -0.32886 0.660537 -0.0626345 -0.324493 0.669887" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0578645 -0.32886 0.660537 -0.0654021 -0.324703 0.669926" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.323663 -0.10338 -0.509853 0.496725" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.10338 -0.509853 0.496725 -0.197238 -0.445043 0.570577" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.197238 -0.445043 0.570577 -0.24028 -0.402464 0.655435" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.197238 -0.445043 0.570577 -0.275414 -0.390858 0.58756" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.197238 -0.445043 0.570577 -0.269182 -0.402809 0.591284" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.10338 -0.509853 0.496725 -0.123099 -0.444759 0.609769" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.123099 -0.444759 0.609769 -0.122153 -0.378188 0.662129" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.123099 -0.444759 0.609769 -0.16683 -0.403483 0.665825" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.123099 -0.444759 0.609769 -0.10591 -0.377477 0.675336" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.323663 -0.0357878 -0.587294 0.467906" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0357878 -0.587294 0.467906 -0.0870428 -0.56355 0.560135" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0870428 -0.56355 0.560135 -0.146945 -0.524694 0.587567" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0870428 -0.56355 0.560135 -0.0900866 -0.552469 0.632327" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0870428 -0.56355 0.560135 -0.133584 -0.522036 0.592972" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0357878 -0.587294 0.467906 -0.134708 -0.566007 0.546037" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.134708 -0.566007 0.546037 -0.18854 -0.557459 0.627482" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.134708 -0.566007 0.546037 -0.225057 -0.559733 0.57201" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.134708 -0.566007 0.546037 -0.204165 -0.509327 0.575078" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0357878 -0.587294 0.467906 -0.128542 -0.665586 0.522602" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.128542 -0.665586 0.522602 -0.187086 -0.676111 0.581808" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.128542 -0.665586 0.522602 -0.161395 -0.732602 0.575438" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.128542 -0.665586 0.522602 -0.182285 -0.700015 0.60685" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.323663 0.0520092 -0.674893 0.518796" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0520092 -0.674893 0.518796 0.153035 -0.83344 0.5797" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.153035 -0.83344 0.5797 0.172494 -0.970651 0.597538" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.153035 -0.83344 0.5797 0.244989 -0.927647 0.582566" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.153035 -0.83344 0.5797 0.185929 -0.965186 0.586493" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0520092 -0.674893 0.518796 0.19007 -0.779103 0.59267" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.19007 -0.779103 0.59267 0.263935 -0.891765 0.63595" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.19007 -0.779103 0.59267 0.298253 -0.820284 0.59494" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.19007 -0.779103 0.59267 0.312515 -0.814526 0.615699" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0438319 -0.373311 0.667467 0.0281957 -0.363363 0.667546" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11614 0.0373526 0.001" pos="-0.287273 -0.662496 0.624609" quat="0.500531 -0.110705 -0.216916 -0.830759" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0558501 0.023218 0.001" pos="0.303098 -0.836908 0.619132" quat="0.980625 -0.189063 -0.0201059 0.0471835" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.10955 0.0335524 0.001" pos="0.282684 -0.874993 0.737041" quat="0.813618 0.10046 -0.571966 -0.0280873" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11156 0.0485771 0.001" pos="-0.117497 -0.669127 0.706416" quat="0.841679 0.157401 -0.46945 0.21545" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0416187 0.0182423 0.001" pos="-0.255362 -0.607521 0.570131" quat="0.48156 -0.0216737 0.0737682 -0.873034" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.103899 0.0421969 0.001" pos="-0.256119 -0.499342 0.662895" quat="0.269525 0.506717 0.0728148 0.815654" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0861245 0.0269292 0.001" pos="-0.239576 -0.492649 0.488181" quat="0.295589 -0.379201 0.238506 0.843771" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0519191 0.0231618 0.001" pos="0.0777341 -0.272842 0.717696" quat="0.662513 0.138585 0.191401 0.7108" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0918344 0.0398339 0.001" pos="-0.234341 -0.315706 0.571752" quat="0.66674 -0.255331 -0.18744 0.674633" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0574959 0.0217304 0.001" pos="0.25284 -0.864893 0.567624" quat="0.731843 -0.219852 0.398426 -0.507275" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103357 0.0374983 0.001" pos="-0.254961 -0.514433 0.670137" quat="0.349383 0.454379 -0.185637 0.798129" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0742395 0.0258577 0.001" pos="0.162634 -0.310712 0.685182" quat="0.865088 0.411232 0.285803 0.0287447" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0798216 0.0279097 0.001" pos="-0.347301 -0.453169 0.586186" quat="0.264982 0.0212536 0.00521429 -0.964005" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0904037 0.0334246 0.001" pos="0.426304 -0.646863 0.58044" quat="0.870706 0.104965 0.473262 -0.0829218" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.120704 0.0487679 0.001" pos="0.355633 -0.774316 0.490011" quat="0.761444 -0.45427 0.291511 0.358976" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0568581 0.0249 0.001" pos="0.156034 -0.351321 0.709296" quat="0.791053 0.588885 0.0373119 -0.161424" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.124873 0.0402536 0.001" pos="-0.221858 -0.349268 0.742694" quat="0.0837784 0.289224 0.145282 0.942456" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110132 0.0340154 0.001" pos="-0.226516 -0.564357 0.578526" quat="0.487431 -0.141866 -0.374693 0.775816" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.10145 0.0359374 0.001" pos="-0.268838 -0.579195 0.678147" quat="0.320018 -0.457827 -0.34479 -0.75439" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0738346 0.0304443 0.001" pos="-0.184317 -0.424812 0.593916" quat="0.724674 0.29421 0.103181 0.614525" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.112519 0.0475236 0.001" pos="0.18459 -1.03918 0.704399" quat="0.705147 -0.224049 -0.429752 -0.517574" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.11899 0.05 0.001" pos="-0.0324444 -0.309336 0.600935" quat="0.893197 0.194853 0.26088 0.310119" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0586361 0.0251078 0.001" pos="0.0732445 -0.367797 0.78771" quat="0.260967 -0.609839 -0.0138414 -0.748198" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0952428 0.0314806 0.001" pos="0.176998 -0.397979 0.730553" quat="0.949484 0.136213 -0.0764311 -0.272185" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0457279 0.0159544 0.001" pos="0.283838 -0.515255 0.754494" quat="0.962586 -0.237559 0.0835003 -0.100111" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0828398 0.0352891 0.001" pos="-0.243635 -0.587886 0.576827" quat="0.208164 -0.11794 0.0228553 -0.970688" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118089 0.0438777 0.001" pos="-0.300747 -0.305309 0.488806" quat="0.487192 -0.409232 0.121594 0.761832" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113954 0.0491941 0.001" pos="-0.299065 -0.516995 0.579371" quat="0.172287 -0.156296 0.0492558 0.97132" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0637367 0.0279895 0.001" pos="-0.310529 -0.456541 0.571037" quat="0.249342 0.0924021 -0.0338201 -0.963404" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0687195 0.025358 0.001" pos="-0.18814 -0.419886 0.713856" quat="0.884224 -0.0303664 -0.45494 -0.101272" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.110713 0.0389751 0.001" pos="-0.164612 -0.824295 0.613626" quat="0.600925 -0.457363 0.36802 -0.542466" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0556389 0.0176101 0.001" pos="0.354448 -0.762978 0.621637" quat="0.910653 0.160584 0.0089251 0.380585" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0778603 0.0247706 0.001" pos="-0.141835 -0.628607 0.63501" quat="0.535996 0.55811 -0.173435 0.609214" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0579384 0.0193836 0.001" pos="-0.237407 -0.412299 0.649665" quat="-0.0147621 0.126361 -0.572844 -0.809731" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0898965 0.0311592 0.001" pos="0.19585 -1.03069 0.66782" quat="0.566256 -0.476071 -0.129484 -0.660261" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0665316 0.0234888 0.001" pos="-0.0335281 -0.38807 0.711336" quat="0.900782 -0.363982 -0.185642 -0.147127" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101648 0.04549 0.001" pos="0.478262 -0.569817 0.659103" quat="0.926331 0.0414795 0.0841472 0.364841" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0950158 0.0401343 0.001" pos="-0.108436 -0.380129 0.753124" quat="0.851934 0.15768 -0.44651 0.223551" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.044703 0.0197994 0.001" pos="-0.128404 -0.677925 0.621202" quat="0.73303 0.468812 -0.373466 0.321567" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.107376 0.0399962 0.001" pos="0.464426 -0.561155 0.793022" quat="0.664248 0.48723 -0.212899 0.52541" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0549703 0.0233326 0.001" pos="0.392125 -0.589427 0.626305" quat="0.772101 -0.451864 0.203249 0.397955" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0653086 0.0205668 0.001" pos="-0.217787 -0.634739 0.517673" quat="0.246105 -0.151169 0.112089 0.950798" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.063202 0.0212436 0.001" pos="0.306162 -0.752311 0.56999" quat="0.916931 0.0773247 0.263673 0.28937" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0665226 0.0203107 0.001" pos="0.450371 -0.648264 0.608513" quat="0.856458 0.222074 0.457472 -0.0887784" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0736461 0.0325578 0.001" pos="0.231981 -0.967747 0.604413" quat="0.539858 0.176788 0.0574653 -0.820973" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0757931 0.0262482 0.001" pos="0.14706 -0.332957 0.699065" quat="0.980881 -0.147366 0.0338151 0.122526" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.12141 0.0454695 0.001" pos="-0.0213334 -0.400046 0.736178" quat="0.930416 0.070934 -0.35842 0.028811" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11658 0.0423101 0.001" pos="0.37086 -0.897948 0.558326" quat="0.989067 0.00740814 0.0939795 0.1134" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0756733 0.0299966 0.001" pos="-0.0619933 -0.337983 0.615108" quat="0.895701 0.176037 0.257343 0.317025" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.120487 0.0363632 0.001" pos="0.317796 -0.934542 0.643276" quat="0.769076 -0.159381 -0.0280045 -0.618333" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0945472 0.0388952 0.001" pos="0.195583 -0.951211 0.497285" quat="0.648406 0.250377 0.347179 -0.629561" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.041688 0.0159345 0.001" pos="0.300904 -0.908141 0.596218" quat="0.724526 0.548757 0.21142 -0.359485" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0544491 0.0202919 0.001" pos="0.228918 -0.995153 0.567383" quat="0.953127 -0.00288353 0.226237 -0.200892" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105027 0.0403222 0.001" pos="0.369939 -0.87605 0.597148" quat="0.989986 -0.0134538 0.140272 0.00845244" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.054327 0.0208401 0.001" pos="-0.256466 -0.370335 0.536778" quat="0.620711 -0.0423878 0.497126 0.604804" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.101223 0.0316468 0.001" pos="0.0667297 -0.231427 0.665348" quat="0.681291 -0.0567084 0.155485 0.713058" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0888025 0.0316192 0.001" pos="0.139724 -0.415349 0.75422" quat="0.774184 -0.454268 0.00228348 -0.440765" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.110323 0.0361611 0.001" pos="0.202149 -1.00503 0.488421" quat="0.740439 0.288917 0.3899 -0.465033" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100758 0.0427684 0.001" pos="0.484389 -0.615522 0.760053" quat="0.877188 0.188538 -0.348893 0.270679" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0984055 0.0309528 0.001" pos="-0.0438288 -0.300312 0.62178" quat="0.867281 0.154758 0.323299 0.345473" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106677 0.0395476 0.001" pos="0.346218 -0.741272 0.536881" quat="0.921391 0.0571426 0.272232 0.271411" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.101452 0.0349035 0.001" pos="0.141461 -0.416854 0.792001" quat="0.757978 -0.39305 -0.102408 -0.510386" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0679969 0.0264705 0.001" pos="-0.340065 -0.441213 0.571554" quat="0.244526 0.114837 0.0341788 -0.962212" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0413175 0.0169185 0.001" pos="-0.114127 -0.748798 0.548977" quat="0.889551 -0.0144202 0.0397871 -0.454871" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0467907 0.0202275 0.001" pos="0.437619 -0.655074 0.623641" quat="0.875015 0.0621679 0.476554 -0.0581386" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0638673 0.0215743 0.001" pos="0.345564 -0.805429 0.64676" quat="0.904697 0.225863 -0.325766 0.156161" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.119779 0.0462898 0.001" pos="0.455467 -0.570352 0.807908" quat="0.681824 0.456181 -0.308489 0.481507" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0507399 0.0175169 0.001" pos="-0.132902 -0.741011 0.633183" quat="0.83188 -0.141211 -0.507473 -0.174662" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0854752 0.028903 0.001" pos="0.471518 -0.610657 0.613274" quat="0.839846 0.354841 0.40324 0.0783819" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0927144 0.0386994 0.001" pos="-0.111225 -0.320177 0.705457" quat="0.869624 0.0431773 -0.189007 0.454056" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0710628 0.0243615 0.001" pos="0.173602 -0.477848 0.846983" quat="0.0839434 0.350456 0.210536 0.90874" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0866515 0.0302893 0.001" pos="-0.14862 -0.613231 0.702508" quat="0.833076 -0.0483631 -0.422439 -0.353823" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0579623 0.0216558 0.001" pos="0.23836 -0.970213 0.526561" quat="0.549671 0.425608 0.152713 -0.702424" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.04408 0.0184194 0.001" pos="-0.274868 -0.383009 0.612367" quat="0.331468 -0.0102331 0.496097 0.802442" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0778506 0.026904 0.001" pos="0.333751 -0.904611 0.623108" quat="0.770178 0.145533 -0.164933 -0.598702" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0488592 0.0213674 0.001" pos="0.392497 -0.566963 0.662944" quat="0.842612 -0.225487 -0.00673091 0.488993" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0416147 0.0165351 0.001" pos="-0.190766 -0.463027 0.552812" quat="0.724393 -0.137732 0.101413 0.667832" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0509992 0.0165611 0.001" pos="0.12386 -0.379067 0.755224" quat="0.933103 -0.200688 -0.0415867 -0.295489" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0936466 0.0411761 0.001" pos="-0.279557 -0.691382 0.527596" quat="0.0583139 0.257953 -0.0579574 -0.962653" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0524368 0.0200956 0.001" pos="-0.0611035 -0.612257 0.62896" quat="0.836672 -0.0725827 -0.198559 -0.505259" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0521952 0.0221658 0.001" pos="0.220808 -0.923469 0.659687" quat="0.443385 -0.278368 0.0109794 -0.851939" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10999 0.0453355 0.001" pos="-0.273568 -0.682959 0.498482" quat="0.0766633 0.244682 0.123522 -0.958643" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0568719 0.0202642 0.001" pos="0.22646 -0.90956 0.608676" quat="0.888158 -0.369584 -0.101627 -0.253485" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116824 0.0353419 0.001" pos="0.283744 -0.878199 0.491011" quat="0.448925 0.64885 -0.0178301 -0.614119" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0447027 0.0169083 0.001" pos="-0.19608 -0.468502 0.537832" quat="0.582146 -0.367863 0.0105179 0.725032" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0742891 0.0261775 0.001" pos="-0.135155 -0.415733 0.744974" quat="0.791141 -0.166818 -0.561242 -0.176846" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0710575 0.0221648 0.001" pos="-0.148708 -0.666458 0.676591" quat="0.825145 0.00265565 -0.517337 0.226915" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0729689 0.0226646 0.001" pos="-0.337292 -0.445847 0.564456" quat="0.150561 0.229305 -0.3947 -0.876905" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0961429 0.0320404 0.001" pos="0.237471 -0.95845 0.519581" quat="0.909919 0.0306917 0.340659 -0.234642" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0494522 0.016243 0.001" pos="-0.242829 -0.354232 0.574159" quat="0.645704 0.295723 0.386156 0.588641" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.065759 0.025574 0.001" pos="0.260513 -0.941265 0.575887" quat="0.694412 0.164642 0.368533 -0.595709" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.115951 0.0483589 0.001" pos="0.240497 -0.969988 0.542663" quat="0.599964 0.319395 0.162666 -0.715241" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.102777 0.0311028 0.001" pos="-0.106032 -0.663115 0.654112" quat="0.529052 -0.384678 0.163434 -0.738523" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.114886 0.039594 0.001" pos="0.104009 -0.455904 0.788919" quat="0.792586 0.146107 -0.380543 -0.453484" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112281 0.0485607 0.001" pos="0.121499 -0.444737 0.806014" quat="0.817968 -0.156974 -0.164469 -0.52843" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0623753 0.0200094 0.001" pos="-0.0923734 -0.475399 0.638792" quat="0.687542 0.111842 0.0555946 0.715323" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0543797 0.016638 0.001" pos="0.13733 -0.960839 0.543536" quat="0.457032 0.158834 0.362421 -0.796583" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.084971 0.027684 0.001" pos="0.00932611 -0.268207 0.755188" quat="0.46105 0.044172 -0.170079 0.869801" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0478348 0.0177324 0.001" pos="0.339281 -0.841245 0.565521" quat="0.839381 0.0918019 0.442694 -0.301719" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.110661 0.0491113 0.001" pos="-0.0914504 -0.451995 0.736647" quat="0.639506 -0.490722 -0.428035 -0.408668" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0423241 0.01548 0.001" pos="0.296072 -0.848308 0.620987" quat="0.951639 0.303514 0.0173879 0.0442745" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.113985 0.0444975 0.001" pos="0.332101 -0.726953 0.62897" quat="0.951381 -0.0311966 -0.153419 0.265262" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.108629 0.0378285 0.001" pos="-0.238455 -0.577619 0.626123" quat="0.255452 -0.0901073 -0.199552 -0.941703" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0830286 0.0251266 0.001" pos="0.226943 -1.01191 0.527234" quat="0.859516 -0.197371 0.449705 -0.141574" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110157 0.0450554 0.001" pos="-0.162277 -0.814874 0.578377" quat="0.718173 -0.0261012 0.0450457 -0.693914" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0722689 0.0300207 0.001" pos="0.202248 -0.972893 0.659657" quat="0.789175 -0.283727 -0.334573 -0.429841" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106941 0.0418671 0.001" pos="-0.0127795 -0.405393 0.748936" quat="0.879777 -0.328421 -0.258443 -0.226581" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0802323 0.0270676 0.001" pos="0.324588 -0.876614 0.573554" quat="0.949943 -0.110623 0.289839 -0.0369439" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0759616 0.0297351 0.001" pos="-0.10264 -0.304504 0.624393" quat="0.516152 -0.509521 -0.174405 0.666001" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0780832 0.0248815 0.001" pos="0.365456 -0.775265 0.554281" quat="0.824934 -0.382827 0.229147 0.347014" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0490503 0.0179846 0.001" pos="-0.178489 -0.498834 0.649492" quat="0.728566 0.19645 -0.0789996 0.651428" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0515233 0.0223479 0.001" pos="0.157395 -0.948153 0.629978" quat="0.597872 -0.213457 -0.339448 -0.69409" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0700728 0.0315219 0.001" pos="-0.128144 -0.621888 0.663473" quat="0.46066 -0.253214 0.0687044 -0.847912" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0829342 -0.322405 0.3" quat="0.943569 0 0 -0.331175" material="board"/>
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
    <body name="avocado" pos="0.0270658 -0.362405 0.586335" quat="0.999896 0.0144033 0.00083169 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.020505 0.020505 0.0218164" pos="0 0 -0.00317721" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0171575 0.0171575 0.0208154" pos="0 0 0.00417824" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0229936 0.000110531 0.000153415 0.042398" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000110531 0.000153415 0.042398 0.000442124 0.000613658 0.0618024" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000442124 0.000613658 0.0618024 0.000994779 0.00138073 0.0812068" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0614962 -0.0128908 0.569042" xyaxes="-0.988011 0.154384 0 0.0149448 0.0956422 0.995304" fovy="69.4"/>
  </worldbody>
</mujoco>
