<mujoco model="hard-v2-102">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.332052" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.332052 -0.00175782 -0.427786 0.545274" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00175782 -0.427786 0.545274 0.00509517 -0.285855 0.617402" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.00509517 -0.285855 0.617402 0.0461138 -0.217192 0.665064" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.00509517 -0.285855 0.617402 -0.0411489 -0.21713 0.659544" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.00175782 -0.427786 0.545274 -0.0604807 -0.338437 0.637538" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0604807 -0.338437 0.637538 -0.127591 -0.277708 0.6657" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0604807 -0.338437 0.637538 -0.12434 -0.281761 0.673843" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0604807 -0.338437 0.637538 -0.136806 -0.278644 0.693557" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.00175782 -0.427786 0.545274 0.0755141 -0.346091 0.684967" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0755141 -0.346091 0.684967 0.172377 -0.306561 0.779843" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0755141 -0.346091 0.684967 0.0813641 -0.284712 0.784744" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0755141 -0.346091 0.684967 0.0841206 -0.24587 0.762706" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.332052 -0.0633424 -0.505217 0.5083" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0633424 -0.505217 0.5083 -0.170183 -0.457389 0.592701" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.170183 -0.457389 0.592701 -0.236453 -0.385042 0.616536" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.170183 -0.457389 0.592701 -0.252819 -0.414992 0.609509" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0633424 -0.505217 0.5083 -0.133743 -0.439927 0.586975" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.133743 -0.439927 0.586975 -0.201942 -0.423242 0.619284" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.133743 -0.439927 0.586975 -0.209823 -0.398837 0.600036" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.133743 -0.439927 0.586975 -0.216745 -0.428365 0.629306" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.332052 -0.0130421 -0.612549 0.508135" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0130421 -0.612549 0.508135 0.0330705 -0.683612 0.639036" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0330705 -0.683612 0.639036 0.090786 -0.777904 0.69012" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0330705 -0.683612 0.639036 0.0889758 -0.769731 0.706016" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0130421 -0.612549 0.508135 0.00392091 -0.663252 0.65036" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.00392091 -0.663252 0.65036 0.053796 -0.704147 0.746012" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.00392091 -0.663252 0.65036 -0.0228794 -0.677845 0.75478" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.00392091 -0.663252 0.65036 0.0521503 -0.683446 0.729302" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0130421 -0.612549 0.508135 0.0093032 -0.750908 0.554829" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0093032 -0.750908 0.554829 0.0464081 -0.839214 0.542997" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0093032 -0.750908 0.554829 0.0756374 -0.82671 0.614916" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0093032 -0.750908 0.554829 0.0722647 -0.837286 0.571354" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.332052 0.0785395 -0.504355 0.547175" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0785395 -0.504355 0.547175 0.150829 -0.576487 0.678316" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.150829 -0.576487 0.678316 0.207343 -0.655712 0.742982" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.150829 -0.576487 0.678316 0.20468 -0.658749 0.743405" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0785395 -0.504355 0.547175 0.14387 -0.56625 0.660462" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.14387 -0.56625 0.660462 0.179634 -0.58129 0.76751" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.14387 -0.56625 0.660462 0.192805 -0.622691 0.720019" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.14387 -0.56625 0.660462 0.206057 -0.562243 0.75038" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.0604807 -0.338437 0.637538 0.00102974 -0.364433 0.641738" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.106162 0.043437 0.001" pos="0.0386534 -0.209649 0.696996" quat="0.557412 -0.164389 -0.018292 0.813593" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0534077 0.0214575 0.001" pos="0.13399 -0.213842 0.733902" quat="0.923048 -0.132785 0.129231 0.33712" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0789113 0.0297117 0.001" pos="0.180025 -0.705841 0.683978" quat="0.67526 -0.0231169 0.263478 -0.688527" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.103523 0.037041 0.001" pos="0.311376 -0.65297 0.696176" quat="0.966694 0.195709 0.150397 -0.0676851" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0781665 0.0326956 0.001" pos="0.0359871 -0.606803 0.769778" quat="0.672277 0.149228 -0.328012 0.646671" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0616497 0.0264737 0.001" pos="0.137286 -0.652454 0.751276" quat="0.42871 -0.176362 -0.361587 -0.808925" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0657255 0.0230946 0.001" pos="0.251415 -0.584336 0.760148" quat="0.770274 0.519324 -0.0788859 0.361604" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0630331 0.0234233 0.001" pos="0.129232 -0.640614 0.737827" quat="0.528309 -0.110811 -0.112835 -0.834193" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.103759 0.0456537 0.001" pos="-0.229564 -0.330291 0.699852" quat="0.143131 -0.191044 0.409957 -0.880313" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0508034 0.0218763 0.001" pos="0.111815 -0.331235 0.812031" quat="0.79498 -0.328121 -0.256284 -0.441205" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0705996 0.0217332 0.001" pos="0.125257 -0.663446 0.727237" quat="0.462465 -0.0909034 -0.230966 -0.851186" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0777915 0.0279224 0.001" pos="-0.203758 -0.320271 0.570405" quat="0.757865 -0.135923 0.17857 0.6126" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0736608 0.0274668 0.001" pos="0.151369 -0.339754 0.853931" quat="0.528778 -0.38897 -0.421276 -0.625798" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0836179 0.0361883 0.001" pos="0.0925918 -0.166007 0.705472" quat="0.693689 -0.248487 0.185428 0.650129" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.114004 0.0396863 0.001" pos="0.202276 -0.612832 0.850027" quat="0.615576 0.41148 -0.499752 0.449442" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0418487 0.0153369 0.001" pos="0.086995 -0.822458 0.610544" quat="0.884756 0.122637 -0.446658 -0.051612" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0939285 0.0325635 0.001" pos="-0.00104242 -0.183863 0.748917" quat="0.807651 0.0755098 -0.51075 0.284839" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0546597 0.023103 0.001" pos="-0.173979 -0.319779 0.655974" quat="0.193257 -0.00965607 0.687459 -0.699971" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0733936 0.0235344 0.001" pos="0.18677 -0.254684 0.71093" quat="0.692098 -0.534768 -0.0675011 0.480071" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0971214 0.0293732 0.001" pos="-0.337639 -0.420035 0.610813" quat="0.118038 -0.0225907 0.293151 -0.948482" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0445339 0.0196241 0.001" pos="-0.00374661 -0.712502 0.752253" quat="0.285717 -0.262504 -0.272874 -0.88034" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0886616 0.0275516 0.001" pos="0.00493728 -0.815192 0.688906" quat="0.463503 -0.0403243 -0.0599846 -0.883142" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0941682 0.0364586 0.001" pos="0.115721 -0.538286 0.793493" quat="0.362546 0.31061 -0.477956 0.737319" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.069201 0.0301065 0.001" pos="-0.27355 -0.40536 0.571568" quat="0.160268 -0.370129 0.0269781 0.914654" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103195 0.043183 0.001" pos="0.0534253 -0.880468 0.64479" quat="0.551232 0.19518 0.0614731 -0.808869" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.09918 0.0335349 0.001" pos="-0.133837 -0.699842 0.747287" quat="0.0987127 0.0189178 -0.0165273 -0.994799" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0472752 0.0184456 0.001" pos="-0.246904 -0.456454 0.592562" quat="0.348908 0.104115 0.348438 -0.863721" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0660592 0.0260425 0.001" pos="-0.24662 -0.37333 0.584115" quat="0.472951 -0.102365 0.325644 0.812277" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112625 0.0462173 0.001" pos="-0.350755 -0.485303 0.58069" quat="0.252228 0.151781 -0.144748 -0.944665" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0573753 0.0210706 0.001" pos="0.0261064 -0.747304 0.734712" quat="0.598094 -0.148515 -0.0304406 -0.786956" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122691 0.0371855 0.001" pos="0.292606 -0.616275 0.700989" quat="0.969499 0.181287 0.0255581 -0.162953" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114039 0.0417415 0.001" pos="0.173299 -0.662629 0.734456" quat="0.931357 0.330582 0.0683764 0.136434" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.102583 0.0460559 0.001" pos="0.105925 -0.799128 0.722492" quat="0.755696 0.264316 -0.50968 0.315098" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124511 0.0423102 0.001" pos="0.29791 -0.649161 0.640021" quat="0.955917 0.0512322 0.240788 -0.160062" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111771 0.0484175 0.001" pos="-0.259357 -0.310183 0.618549" quat="0.465084 -0.330753 -0.41819 0.706694" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0963356 0.0314901 0.001" pos="-0.27968 -0.502165 0.583551" quat="0.403089 0.0254281 0.388919 -0.828019" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0632703 0.0275802 0.001" pos="-0.192698 -0.333107 0.580607" quat="0.691975 0.0492761 0.196904 0.692799" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0660021 0.0224426 0.001" pos="0.165807 -0.670526 0.807081" quat="0.320205 -0.44155 -0.27896 -0.790369" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.049211 0.0153635 0.001" pos="0.109069 -0.853222 0.542331" quat="0.992396 0.0554898 -0.000916973 -0.109862" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0702248 0.023977 0.001" pos="-0.18845 -0.370825 0.528018" quat="0.540529 -0.285508 0.319227 0.72416" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123008 0.0415626 0.001" pos="-0.264713 -0.467063 0.673534" quat="0.280019 -0.22142 -0.384148 -0.851465" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.10414 0.0399854 0.001" pos="0.216306 -0.691316 0.756116" quat="0.819569 -0.0200324 0.00590758 -0.572599" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0897529 0.0298206 0.001" pos="0.163393 -0.185619 0.730165" quat="0.936394 0.039294 0.178445 0.299632" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.11277 0.0467121 0.001" pos="0.209116 -0.745311 0.695014" quat="0.99671 -0.0590788 0.00775214 0.0549522" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0628334 0.0272916 0.001" pos="-0.0936164 -0.227185 0.697688" quat="0.743546 0.248887 -0.131737 0.606498" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0726333 0.0240623 0.001" pos="-0.193079 -0.399279 0.693757" quat="0.170215 0.651135 0.0538171 0.737668" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0866207 0.0262148 0.001" pos="0.172654 -0.726844 0.707966" quat="0.989969 0.00396813 -0.0919595 0.10719" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106173 0.0476148 0.001" pos="0.140611 -0.713783 0.823945" quat="0.374834 -0.299681 -0.232143 -0.84605" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0663659 0.0294851 0.001" pos="-0.0321018 -0.755309 0.742715" quat="0.636646 -0.0986959 0.0616313 -0.762327" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0679173 0.0220006 0.001" pos="-0.164266 -0.311481 0.733297" quat="0.217208 -0.406464 -0.130475 -0.877829" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0683231 0.0280556 0.001" pos="-0.0195998 -0.644578 0.746918" quat="0.403588 0.299201 -0.462189 0.730737" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0447527 0.0194537 0.001" pos="-0.23738 -0.384424 0.651058" quat="0.0646045 0.515009 0.128172 0.845082" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0585025 0.0227273 0.001" pos="0.0540559 -0.65287 0.798674" quat="0.705779 0.0603689 -0.461914 0.533729" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120296 0.0465208 0.001" pos="-0.00741853 -0.131679 0.586993" quat="0.429927 -0.437627 -0.280758 0.73812" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0714931 0.023458 0.001" pos="-0.231324 -0.367757 0.537363" quat="0.448717 -0.415637 0.182196 0.769872" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123679 0.05 0.001" pos="-0.24801 -0.333263 0.689077" quat="0.159898 -0.131634 0.2009 -0.957468" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.105275 0.0387365 0.001" pos="0.139066 -0.680649 0.825852" quat="0.314841 -0.413482 -0.199075 -0.830829" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109859 0.0405057 0.001" pos="-0.0251873 -0.92657 0.497533" quat="0.4311 0.192592 0.0359697 -0.880776" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0671182 0.0298917 0.001" pos="-0.263607 -0.387207 0.683833" quat="0.149713 0.490593 -0.126707 0.849029" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0582217 0.0223473 0.001" pos="-0.0032778 -0.708458 0.784985" quat="0.208233 -0.339331 -0.323462 -0.858409" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.043612 0.0169756 0.001" pos="0.108398 -0.71787 0.729714" quat="0.964996 -0.185955 0.161456 -0.0901992" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0624278 0.0256021 0.001" pos="0.26893 -0.680004 0.702832" quat="0.945476 0.0615018 0.262318 -0.182981" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115652 0.0478721 0.001" pos="0.0118103 -0.839173 0.784062" quat="0.20025 -0.409489 0.241698 -0.856622" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0513868 0.018241 0.001" pos="0.0374865 -0.262099 0.72919" quat="0.41841 0.122847 0.396359 0.807924" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0575134 0.0249027 0.001" pos="-0.0058159 -0.175734 0.656427" quat="0.45959 0.0744369 0.0830892 0.881097" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0749633 0.0309916 0.001" pos="-0.237756 -0.322591 0.553303" quat="0.571177 -0.394411 0.118036 0.710116" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0793602 0.0355239 0.001" pos="0.155577 -0.768282 0.630805" quat="0.964487 -0.0191068 0.24756 -0.0900775" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118159 0.0450193 0.001" pos="-0.0922677 -0.168982 0.754565" quat="0.793302 0.194703 -0.152203 0.556414" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113938 0.0464913 0.001" pos="0.269998 -0.288827 0.703047" quat="0.947114 -0.152401 0.250261 0.130841" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0447812 0.0167879 0.001" pos="0.052426 -0.310554 0.769353" quat="-0.0822842 -0.520988 0.201254 -0.825408" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0763612 0.0239386 0.001" pos="0.179812 -0.729343 0.704309" quat="0.460016 0.420723 -0.298585 -0.722651" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0730002 0.0226793 0.001" pos="-0.183338 -0.274238 0.624303" quat="0.0776657 -0.34689 -0.1111 0.928058" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0533551 0.0191289 0.001" pos="-0.0856704 -0.252185 0.617321" quat="0.676793 -0.262763 0.0845813 0.682461" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0927334 0.0413393 0.001" pos="0.0622565 -0.727454 0.795587" quat="0.921538 -0.202429 -0.162907 -0.288532" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0475536 0.0157316 0.001" pos="-0.166314 -0.306031 0.641758" quat="0.0568011 0.205758 -0.163982 -0.963092" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.11159 0.040119 0.001" pos="0.157493 -0.841136 0.627075" quat="0.642246 0.598453 0.0408355 -0.477186" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0496728 0.0153881 0.001" pos="0.165904 -0.331949 0.83897" quat="0.541151 -0.396373 -0.376873 -0.638758" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0923284 0.0399767 0.001" pos="0.150337 -0.191162 0.705797" quat="0.840815 -0.328278 0.0831352 0.422317" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.056293 0.0205022 0.001" pos="0.0423737 -0.322285 0.826775" quat="0.470321 -0.0940841 -0.632155 -0.608544" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.122673 0.05 0.001" pos="-0.355406 -0.394962 0.547937" quat="0.114513 0.234257 0.295478 -0.919077" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.075459 0.0258793 0.001" pos="0.0956062 -0.6081 0.747299" quat="0.867748 -0.0658974 -0.181719 0.457875" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115275 0.05 0.001" pos="0.155795 -0.266137 0.661568" quat="0.912157 -0.397751 -0.0329168 -0.0931621" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0614191 0.026952 0.001" pos="-0.230226 -0.377666 0.569437" quat="0.254884 -0.425217 -0.240942 0.834369" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0713727 0.0274526 0.001" pos="0.150573 -0.70991 0.725571" quat="0.508093 -0.0508417 0.0827282 -0.855811" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0507427 0.0192185 0.001" pos="0.169238 -0.55898 0.804747" quat="0.126914 0.451517 -0.187628 0.86303" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.120735 0.0415141 0.001" pos="0.0908014 -0.630527 0.797876" quat="0.84137 0.427346 -0.177655 0.279125" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0630281 0.0230194 0.001" pos="0.0290382 -0.211793 0.737965" quat="0.549805 0.325042 -0.606066 0.474074" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0667386 0.0250708 0.001" pos="0.123593 -0.849519 0.556924" quat="0.91609 -1.6597e-05 0.341875 -0.209525" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0928627 0.0365563 0.001" pos="-0.256903 -0.309744 0.630637" quat="0.548998 0.419755 0.316966 0.649568" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.079004 0.0309487 0.001" pos="0.0678402 -0.834341 0.708285" quat="0.28075 -0.616203 -0.249527 -0.692249" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.085824 0.0335347 0.001" pos="0.100837 -0.240358 0.746234" quat="0.876809 -0.0600405 -0.449495 -0.15986" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0726578 0.0305474 0.001" pos="-0.0502569 -0.222835 0.741708" quat="-0.0568465 0.646103 0.079185 0.757" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0581007 0.0235526 0.001" pos="0.0620594 -0.813159 0.676426" quat="0.242462 -0.660134 -0.235438 -0.670824" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.06395 0.0228949 0.001" pos="-0.0625692 -0.743276 0.74458" quat="0.44834 0.179292 -0.316941 -0.81633" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0759592 0.0340316 0.001" pos="0.121179 -0.648904 0.741823" quat="0.884626 -0.3692 -0.173368 0.22599" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0619454 0.0221536 0.001" pos="0.165937 -0.365199 0.684146" quat="0.927143 -0.283288 0.203606 -0.136738" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0596181 0.0200364 0.001" pos="0.240601 -0.608571 0.73896" quat="0.874415 0.435296 -0.0417838 -0.210167" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0805536 0.0349066 0.001" pos="0.0632977 -0.352686 0.841533" quat="0.625418 -0.140991 -0.494497 -0.586896" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.112263 0.0361885 0.001" pos="-0.17441 -0.231171 0.58883" quat="0.404218 -0.281478 0.235417 0.837828" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122402 0.0440454 0.001" pos="0.0287685 -0.865862 0.619933" quat="0.584693 0.0440175 0.274257 -0.76222" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0704077 0.0263646 0.001" pos="-0.194689 -0.322333 0.597697" quat="0.805668 0.0114314 0.102635 0.583296" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.119633 0.05 0.001" pos="-0.27007 -0.405758 0.486014" quat="0.268941 -0.438335 0.228287 0.826691" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0943353 0.0327982 0.001" pos="-0.0919852 -0.186947 0.706541" quat="0.791725 -0.129515 -0.222507 0.553974" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0901436 0.0305677 0.001" pos="0.0985558 -0.368048 0.834694" quat="0.766957 -0.0469969 -0.476529 -0.427187" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0928731 0.037983 0.001" pos="0.184194 -0.2639 0.786185" quat="0.985948 -0.0870264 -0.070372 0.124015" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0547791 0.0232498 0.001" pos="-0.10907 -0.222843 0.718286" quat="0.804501 0.13168 -0.160343 0.556533" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11987 0.0388366 0.001" pos="-0.283314 -0.397707 0.723058" quat="0.166079 0.462355 -0.205107 0.846509" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112443 0.0362532 0.001" pos="-0.0473404 -0.198999 0.640359" quat="0.773527 -0.147458 -0.0932736 0.609271" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0672212 0.0243176 0.001" pos="-0.197816 -0.398257 0.691264" quat="0.644205 0.217302 -0.537704 0.498653" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102992 0.0339499 0.001" pos="0.278663 -0.604881 0.660566" quat="0.976957 -0.146856 0.154778 -0.00563367" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.11526 0.0493408 0.001" pos="0.104087 -0.815268 0.704696" quat="0.836529 0.0620373 0.12603 -0.52961" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0767204 0.0240339 0.001" pos="-0.111735 -0.700312 0.751243" quat="0.121087 -0.0308885 0.391775 -0.911535" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.123123 0.0383627 0.001" pos="-0.0141042 -0.343785 0.855133" quat="0.217489 -0.3332 -0.0781408 -0.914095" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0984258 0.0407257 0.001" pos="0.295616 -0.585154 0.713136" quat="0.96175 -0.239326 -0.0370505 0.12801" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0582267 0.0206735 0.001" pos="0.152407 -0.762454 0.678677" quat="0.990622 0.0386221 0.127071 -0.0320953" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0994925 0.0373531 0.001" pos="0.151726 -0.260001 0.852642" quat="0.887626 0.090002 -0.451468 -0.0139956" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0636163 0.0270241 0.001" pos="-0.0122866 -0.862825 0.520039" quat="0.46664 -0.062234 0.476772 -0.742336" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0915661 0.0287168 0.001" pos="-0.00152111 -0.21261 0.72147" quat="0.270286 -0.194475 -0.341089 0.879081" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.082853 0.0324588 0.001" pos="0.234194 -0.630086 0.688319" quat="0.94603 -0.050372 0.0687303 -0.312674" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.124018 -0.310389 0.3" quat="0.939872 0 0 -0.341526" material="board"/>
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
    <body name="avocado" pos="-0.0140184 -0.350389 0.538309" quat="0.999994 0.00148141 -0.00319845 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176293 0.0176293 0.024645" pos="0 0 -0.00224824" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157366 0.0157366 0.0239367" pos="0 0 0.00295659" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248933 0.0017455 -0.00152638 0.0510529" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0017455 -0.00152638 0.0510529 0.00698202 -0.00610551 0.0772124" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00698202 -0.00610551 0.0772124 0.0157095 -0.0137374 0.103372" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0172216 -0.0853425 0.566815" xyaxes="-0.999775 -0.0212084 0 0.00370728 -0.174763 0.984603" fovy="69.4"/>
  </worldbody>
</mujoco>
