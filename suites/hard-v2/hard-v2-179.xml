<mujoco model="hard-v2-179">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.305311" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.305311 -0.000279496 -0.438989 0.526628" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.000279496 -0.438989 0.526628 0.0153674 -0.289601 0.622546" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0153674 -0.289601 0.622546 0.0196918 -0.242816 0.628521" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0153674 -0.289601 0.622546 0.0283946 -0.24464 0.638164" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0153674 -0.289601 0.622546 0.011754 -0.243296 0.631578" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.000279496 -0.438989 0.526628 0.0557263 -0.358865 0.660411" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0557263 -0.358865 0.660411 0.0804906 -0.335912 0.786532" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0557263 -0.358865 0.660411 0.123405 -0.324167 0.753814" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.000279496 -0.438989 0.526628 -0.0619206 -0.344829 0.632512" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0619206 -0.344829 0.632512 -0.0541336 -0.257049 0.683247" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0619206 -0.344829 0.632512 -0.129385 -0.309757 0.71528" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0619206 -0.344829 0.632512 -0.0621098 -0.260494 0.693063" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.305311 -0.0670307 -0.523944 0.532592" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0670307 -0.523944 0.532592 -0.0645803 -0.530468 0.689161" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0645803 -0.530468 0.689161 -0.109282 -0.513736 0.784715" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0645803 -0.530468 0.689161 -0.0490946 -0.580143 0.79288" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0670307 -0.523944 0.532592 -0.0804392 -0.531434 0.722839" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0804392 -0.531434 0.722839 -0.0907457 -0.462023 0.848222" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0804392 -0.531434 0.722839 -0.0481368 -0.524877 0.861696" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0804392 -0.531434 0.722839 -0.159636 -0.531185 0.828397" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0670307 -0.523944 0.532592 -0.106475 -0.467649 0.675729" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.106475 -0.467649 0.675729 -0.116524 -0.384303 0.766833" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.106475 -0.467649 0.675729 -0.126391 -0.398362 0.743612" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.106475 -0.467649 0.675729 -0.104903 -0.385661 0.764574" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.305311 -0.019318 -0.583621 0.473859" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.019318 -0.583621 0.473859 -0.0515112 -0.703926 0.533322" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0515112 -0.703926 0.533322 -0.0536034 -0.75461 0.602622" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0515112 -0.703926 0.533322 -0.0405686 -0.781635 0.589905" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.019318 -0.583621 0.473859 -0.0574186 -0.570662 0.591976" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0574186 -0.570662 0.591976 -0.118776 -0.561234 0.648893" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0574186 -0.570662 0.591976 -0.0433559 -0.5679 0.67699" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.019318 -0.583621 0.473859 0.00407039 -0.601199 0.586841" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.00407039 -0.601199 0.586841 -0.00448166 -0.585614 0.658071" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.00407039 -0.601199 0.586841 0.00761731 -0.654071 0.663471" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.00407039 -0.601199 0.586841 -0.016296 -0.61524 0.655773" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.305311 0.0769203 -0.596846 0.467788" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0769203 -0.596846 0.467788 0.125547 -0.701336 0.525379" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.125547 -0.701336 0.525379 0.16497 -0.738135 0.583204" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.125547 -0.701336 0.525379 0.126492 -0.779641 0.560016" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0769203 -0.596846 0.467788 0.165747 -0.607881 0.558735" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.165747 -0.607881 0.558735 0.198902 -0.615239 0.637669" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.165747 -0.607881 0.558735 0.197332 -0.612878 0.630226" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.165747 -0.607881 0.558735 0.238348 -0.617645 0.581673" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.305311 0.0757794 -0.489916 0.452717" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0757794 -0.489916 0.452717 0.0962816 -0.509641 0.560726" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0962816 -0.509641 0.560726 0.14312 -0.490094 0.632563" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0962816 -0.509641 0.560726 0.133868 -0.475869 0.630209" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0757794 -0.489916 0.452717 0.096335 -0.498499 0.548215" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.096335 -0.498499 0.548215 0.135608 -0.470421 0.601277" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.096335 -0.498499 0.548215 0.121105 -0.466887 0.592653" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.096335 -0.498499 0.548215 0.102334 -0.456214 0.609803" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.0069282" fromto="0.0757794 -0.489916 0.452717 0.166893 -0.506612 0.537279" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="0.166893 -0.506612 0.537279 0.232595 -0.474154 0.591446" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.166893 -0.506612 0.537279 0.22469 -0.475953 0.589174" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="0.0552553 -0.359539 0.659286 0.0331488 -0.348849 0.662138" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0467676 0.0207807 0.001" pos="0.106626 -0.421827 0.626054" quat="0.367526 0.361008 0.257315 0.817549" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0468181 0.0159261 0.001" pos="0.26003 -0.518849 0.621011" quat="0.814298 -0.288515 -0.147793 -0.481492" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0883606 0.0311411 0.001" pos="0.195236 -0.521668 0.639419" quat="0.9166 -0.135827 -0.199587 -0.318685" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0981286 0.0400987 0.001" pos="0.0147014 -0.605181 0.78923" quat="0.709722 -0.60112 0.189122 -0.314931" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.103666 0.0359748 0.001" pos="0.274604 -0.726315 0.612622" quat="0.80667 -0.0452363 -0.129421 -0.57488" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.067067 0.0211067 0.001" pos="-0.089692 -0.613194 0.622981" quat="0.0258394 0.022146 0.112803 -0.993034" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.101425 0.0443872 0.001" pos="0.208925 -0.408005 0.543916" quat="0.928976 0.118987 0.255974 0.239424" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0589678 0.023963 0.001" pos="-0.1843 -0.398791 0.772338" quat="0.0124581 0.166568 0.0331731 0.985393" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111034 0.0387322 0.001" pos="0.183315 -0.366967 0.571106" quat="0.670346 -0.0888908 -0.151301 0.721001" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0434112 0.0169581 0.001" pos="-0.0914001 -0.779652 0.566708" quat="0.412463 0.0177682 0.224009 -0.882824" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0754758 0.0336159 0.001" pos="0.0284533 -0.349025 0.763953" quat="0.0600891 0.493614 -0.10069 0.86174" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0532003 0.0176022 0.001" pos="0.23579 -0.669606 0.626431" quat="0.77533 -0.438817 0.249629 -0.37946" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0629945 0.0229357 0.001" pos="0.0373696 -0.210508 0.569766" quat="0.636089 -0.504145 0.155243 0.563141" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.102357 0.0357318 0.001" pos="-0.116791 -0.582648 0.850431" quat="0.318095 -0.509255 0.140395 -0.787251" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.11914 0.0419618 0.001" pos="-0.0781874 -0.290554 0.686554" quat="0.815761 0.0716356 0.267375 0.507851" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0573978 0.0233538 0.001" pos="0.208859 -0.678659 0.605043" quat="0.74606 0.338082 -0.272588 -0.504768" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0415666 0.015 0.001" pos="-0.0573884 -0.554877 0.659906" quat="0.709585 0.380764 -0.438011 0.399568" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0542525 0.023374 0.001" pos="-0.00190615 -0.243413 0.67532" quat="0.888117 -0.381634 -0.0603609 0.248917" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110565 0.037057 0.001" pos="0.286201 -0.399541 0.512322" quat="0.847781 -0.223099 0.203361 0.43605" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0761369 0.0261551 0.001" pos="0.289458 -0.484601 0.531324" quat="0.950225 0.181092 0.248073 -0.0523313" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0552013 0.0203625 0.001" pos="0.0833572 -0.451972 0.67023" quat="0.320744 0.227676 -0.376786 0.838641" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0932949 0.033818 0.001" pos="0.0898932 -0.61995 0.688375" quat="0.917914 0.28894 -0.262538 -0.070855" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0670437 0.0282347 0.001" pos="0.0235264 -0.202508 0.557218" quat="0.657823 -0.301173 0.404237 0.559604" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0652993 0.0238931 0.001" pos="0.037509 -0.411575 0.605676" quat="0.268092 -0.165769 -0.512763 0.798575" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0600894 0.0261201 0.001" pos="0.000579342 -0.250226 0.733101" quat="0.932594 -0.218402 -0.287287 0.00603402" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0440093 0.0197555 0.001" pos="-0.0383866 -0.461366 0.788103" quat="0.798524 -0.512261 -0.188917 0.253492" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121482 0.05 0.001" pos="-0.0951171 -0.686131 0.71293" quat="0.517774 -0.221937 0.0183672 -0.826025" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.116239 0.05 0.001" pos="-0.165633 -0.515049 0.912826" quat="-0.0867751 0.23481 0.479249 0.841222" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10122 0.0401877 0.001" pos="0.24339 -0.514749 0.630876" quat="0.98378 0.0579673 -0.0128931 -0.169264" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0915048 0.0342761 0.001" pos="0.261571 -0.526019 0.566519" quat="0.850178 0.263441 0.149089 0.430776" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0862181 0.0380463 0.001" pos="0.0789703 -0.433701 0.676702" quat="0.156303 0.442483 0.100017 0.877368" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.072325 0.0250442 0.001" pos="0.00653108 -0.637817 0.691614" quat="0.849932 -0.25305 0.0331828 -0.460956" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0712233 0.0219669 0.001" pos="-0.0714333 -0.645058 0.683963" quat="0.0568923 -0.206199 -0.215549 -0.952777" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0945642 0.0392177 0.001" pos="0.0625568 -0.269218 0.824763" quat="0.0918414 0.47139 0.387735 0.786777" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112426 0.0395296 0.001" pos="0.0190506 -0.769244 0.614042" quat="0.709251 -0.207039 0.400069 -0.542257" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0520373 0.0217088 0.001" pos="-0.0764322 -0.588426 0.827017" quat="0.625414 -0.00954174 -0.278271 -0.728925" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.117601 0.0472037 0.001" pos="-0.228277 -0.334354 0.730366" quat="0.26271 0.050161 0.442531 0.85594" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.117803 0.047643 0.001" pos="0.0220226 -0.170716 0.520839" quat="0.67082 -0.29776 0.368172 0.570779" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0991021 0.0375537 0.001" pos="-0.0610227 -0.41512 0.86301" quat="0.614742 0.300982 0.163879 0.710384" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0793094 0.035649 0.001" pos="-0.134217 -0.587271 0.832116" quat="0.108298 -0.194243 -0.308639 -0.924815" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.117903 0.0374972 0.001" pos="-0.168761 -0.527123 0.907567" quat="0.114681 -0.221559 -0.42655 -0.869376" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122634 0.0419032 0.001" pos="-0.121378 -0.675621 0.706352" quat="0.0797639 -0.158171 -0.00134451 -0.984184" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0578618 0.0230487 0.001" pos="-0.0518527 -0.651594 0.77888" quat="0.686785 0.0969543 0.0383372 -0.719345" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0724444 0.0280629 0.001" pos="-0.172784 -0.476265 0.8226" quat="0.0848242 0.0638124 -0.408161 0.906718" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0974858 0.0430833 0.001" pos="-0.118794 -0.288229 0.711258" quat="0.69746 -0.0355538 0.292318 0.653326" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0572926 0.0225239 0.001" pos="-0.0733243 -0.505162 0.688814" quat="0.546433 0.0686267 -0.163809 0.818455" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0487218 0.0185729 0.001" pos="-0.0133422 -0.211141 0.582622" quat="0.400736 -0.377479 0.193683 0.812039" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0858719 0.037839 0.001" pos="-0.175176 -0.570914 0.733122" quat="0.250712 -0.0101067 0.117309 -0.960875" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.058624 0.0213053 0.001" pos="-0.0689404 -0.489593 0.763198" quat="0.0739593 0.665449 0.45874 0.584179" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0555247 0.0205395 0.001" pos="0.154012 -0.669156 0.617893" quat="0.54635 -0.155327 -0.147277 -0.809744" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.09416 0.0317224 0.001" pos="0.22997 -0.439206 0.592243" quat="0.941321 0.138155 0.216361 0.219127" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0788184 0.0325134 0.001" pos="-0.0165325 -0.357016 0.777689" quat="0.976083 0.135012 -0.0490353 0.163185" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0527259 0.0176945 0.001" pos="-0.14341 -0.567425 0.767084" quat="0.392597 0.086426 -0.327348 -0.855126" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0523732 0.0175326 0.001" pos="0.107545 -0.303384 0.690815" quat="0.913227 0.0618819 0.0408014 0.400652" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0412647 0.015 0.001" pos="-0.13633 -0.445774 0.820099" quat="0.266757 -0.0767872 -0.150746 0.948799" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123071 0.05 0.001" pos="-0.177113 -0.426564 0.87322" quat="0.147367 -0.46578 0.0235078 -0.872226" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0572251 0.0184404 0.001" pos="-0.140585 -0.330247 0.737017" quat="0.451943 -0.221372 -0.0354241 0.863416" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0790765 0.0304582 0.001" pos="0.244162 -0.534464 0.566361" quat="0.839492 0.292177 0.15004 0.432867" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0807035 0.0349029 0.001" pos="0.0504388 -0.791585 0.602628" quat="-0.00686989 -0.322056 0.495606 -0.806602" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0799876 0.0296213 0.001" pos="-0.0471852 -0.544337 0.847477" quat="0.902576 0.0275108 -0.398112 -0.161577" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0885378 0.0287325 0.001" pos="-0.0344184 -0.680211 0.770718" quat="0.583726 0.479727 -0.296654 -0.584057" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.122376 0.0437954 0.001" pos="-0.136356 -0.516275 0.872338" quat="0.304905 0.30821 -0.17765 0.883448" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.101415 0.0455365 0.001" pos="0.0715467 -0.442231 0.693499" quat="0.369313 0.303913 -0.483407 0.733186" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0576995 0.0227509 0.001" pos="0.296538 -0.487911 0.559709" quat="0.805758 -0.539009 0.241416 0.0440685" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0736741 0.0318898 0.001" pos="-0.0969277 -0.654738 0.789609" quat="0.446854 0.174953 -0.283754 -0.830178" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0602702 0.0235464 0.001" pos="-0.0895799 -0.570486 0.830068" quat="0.751868 -0.256068 -0.206036 -0.571553" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0602355 0.0183626 0.001" pos="0.187262 -0.45082 0.641617" quat="0.43428 0.379668 -0.310458 0.755559" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.107033 0.0467211 0.001" pos="-0.156401 -0.625485 0.774276" quat="0.29119 0.00761714 -0.325602 -0.899519" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123608 0.05 0.001" pos="-0.0935841 -0.581338 0.70317" quat="0.0729932 0.371281 0.19798 0.904227" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0480316 0.0201647 0.001" pos="0.0539957 -0.580883 0.681115" quat="0.978389 -0.0814157 -0.188715 0.0226548" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.123521 0.0481672 0.001" pos="0.242056 -0.801016 0.613339" quat="0.916182 -0.280492 -0.179009 -0.22336" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120546 0.0469936 0.001" pos="-0.242581 -0.399968 0.782884" quat="0.0232838 0.155401 0.0305533 0.987104" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0461898 0.0191247 0.001" pos="0.159074 -0.585981 0.669685" quat="0.158945 0.40264 0.198761 0.879268" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0797407 0.026852 0.001" pos="0.283674 -0.629176 0.604504" quat="0.933735 0.338208 0.0499519 -0.106104" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0599496 0.0220142 0.001" pos="-0.12425 -0.318079 0.732597" quat="0.578637 0.337109 0.626785 0.398344" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.111703 0.0487108 0.001" pos="0.193948 -0.398802 0.52096" quat="0.829973 -0.364207 0.0857488 0.413697" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0435588 0.01929 0.001" pos="0.14459 -0.792854 0.587637" quat="0.553379 0.140565 -0.265714 -0.776794" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0464952 0.0168212 0.001" pos="-0.194609 -0.533901 0.776051" quat="0.0652876 0.180875 0.22572 -0.955025" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116676 0.0425108 0.001" pos="0.222424 -0.564457 0.647503" quat="0.934988 0.0143837 -0.150589 -0.320801" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105997 0.0443922 0.001" pos="-0.100659 -0.706943 0.674478" quat="0.172113 -0.151473 0.480653 -0.846408" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0446406 0.015 0.001" pos="-0.00312446 -0.527942 0.650654" quat="0.605643 0.368247 0.35127 0.611719" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105768 0.045197 0.001" pos="0.235514 -0.825542 0.584349" quat="0.697859 -0.681441 0.0622221 -0.211561" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.124713 0.0478392 0.001" pos="0.165617 -0.40844 0.678041" quat="0.28316 0.522627 0.106016 0.797146" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0921319 0.0321433 0.001" pos="0.051666 -0.498673 0.648426" quat="0.836231 0.223574 0.0594509 0.49719" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.108982 0.0472841 0.001" pos="-0.129517 -0.861438 0.561655" quat="0.260625 0.273964 -0.448093 -0.810081" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0825889 0.0263677 0.001" pos="-0.0212308 -0.335979 0.757211" quat="0.652214 -0.709447 -0.16796 0.207584" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10897 0.0343285 0.001" pos="0.051885 -0.420269 0.665263" quat="0.375822 0.279113 -0.264872 0.843028" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0748253 0.026127 0.001" pos="0.0891249 -0.456962 0.676952" quat="0.174541 0.459126 -0.16217 0.855827" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0995302 0.0384277 0.001" pos="-0.159856 -0.554499 0.851972" quat="0.172618 -0.221122 -0.207687 -0.93711" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.115772 0.0424685 0.001" pos="0.135415 -0.204349 0.641153" quat="0.951356 -0.208604 -0.103863 0.20154" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0631664 0.0220595 0.001" pos="0.275424 -0.435861 0.545258" quat="0.902106 -0.103609 0.275117 0.315881" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0490395 0.0178015 0.001" pos="-0.174729 -0.581772 0.790114" quat="0.442757 0.0332016 0.0510218 -0.894573" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0882632 0.0281678 0.001" pos="-0.144774 -0.210245 0.69928" quat="0.245736 -0.0271024 -0.412604 0.87672" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0834307 0.0324092 0.001" pos="0.0126146 -0.669747 0.706216" quat="0.739624 -0.199499 -0.162941 -0.621777" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0972986 0.0327785 0.001" pos="0.102632 -0.373371 0.542194" quat="0.678431 -0.087946 0.104696 0.721828" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0491584 0.0161585 0.001" pos="0.0884898 -0.291056 0.795786" quat="0.427328 0.221452 -0.36443 0.797208" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0846688 0.035472 0.001" pos="0.073791 -0.201455 0.688563" quat="0.897609 0.0391204 -0.316302 0.304501" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0892962 0.0312517 0.001" pos="-0.200788 -0.36287 0.687316" quat="0.241027 -0.239238 -0.190603 0.921055" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0783968 0.0276599 0.001" pos="-0.145748 -0.394518 0.820709" quat="0.429186 -0.131248 -0.0463938 0.892424" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0537895 0.0165901 0.001" pos="-0.110896 -0.591313 0.652039" quat="0.0887342 -0.256171 0.297879 -0.915298" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.124569 0.05 0.001" pos="0.0204884 -0.386514 0.630351" quat="0.404096 0.0686804 -0.315094 0.855982" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0674055 0.0266737 0.001" pos="0.186049 -0.791876 0.608684" quat="0.92843 0.0066334 -0.345307 -0.136884" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0718411 0.0224373 0.001" pos="-0.0978117 -0.259676 0.750486" quat="0.118999 0.491109 -0.0821494 0.859013" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0456068 0.0189142 0.001" pos="0.274142 -0.466963 0.555734" quat="0.951898 0.0813782 0.290098 0.0557698" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0899868 0.0365857 0.001" pos="0.297236 -0.548845 0.627013" quat="0.897542 0.0476727 -0.209187 -0.38521" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0403148 0.015 0.001" pos="0.185185 -0.665812 0.655387" quat="0.408506 -0.457313 0.381985 -0.69143" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0791428 0.0254539 0.001" pos="-0.050533 -0.55116 0.853521" quat="0.697884 -0.445943 -0.184421 -0.529227" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0429642 0.0161159 0.001" pos="-0.00201007 -0.612337 0.784855" quat="0.952565 0.0233326 0.0528841 -0.298795" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0749338 0.0289311 0.001" pos="0.00819458 -0.496493 0.677505" quat="0.879007 0.152238 0.0115168 0.451706" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.053014 0.0188631 0.001" pos="-0.121247 -0.343978 0.773492" quat="0.745241 0.0666013 -0.59961 -0.283986" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.123117 0.05 0.001" pos="-0.220531 -0.573505 0.563389" quat="-0.0156729 0.263144 -0.18887 -0.945959" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.119237 0.0459758 0.001" pos="-0.0294129 -0.462217 0.623381" quat="0.617523 0.100909 0.124397 0.77007" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.087283 0.0373577 0.001" pos="0.24069 -0.669934 0.654202" quat="0.799016 0.0345009 -0.508213 -0.319536" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0428611 0.0165989 0.001" pos="0.148495 -0.437627 0.5907" quat="0.825648 -0.201749 0.0710035 0.522074" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0964467 0.0294957 0.001" pos="-0.214174 -0.585297 0.596541" quat="0.0872165 0.253766 -0.0959846 -0.958532" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0765505 0.0275342 0.001" pos="0.219427 -0.474114 0.589584" quat="0.977442 0.0493755 0.180616 0.0977082" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0690872 0.0261525 0.001" pos="0.181535 -0.428031 0.611676" quat="0.940032 0.295444 0.0402138 0.165635" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0601223 0.0207947 0.001" pos="-0.220848 -0.561555 0.800253" quat="0.179465 0.197029 -0.159825 -0.950488" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0548441 0.024557 0.001" pos="0.00929449 -0.777655 0.538625" quat="0.945096 0.0652631 0.147168 -0.284386" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0513693 0.01835 0.001" pos="0.0392779 -0.453798 0.611937" quat="0.163169 0.109045 -0.335591 0.921338" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0657569 0.0250968 0.001" pos="-0.141213 -0.459116 0.742818" quat="0.37142 0.043511 0.297825 0.878325" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0669861 0.0207935 0.001" pos="-0.104742 -0.547406 0.841643" quat="0.184203 0.360115 0.0610939 0.912499" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.124151 0.05 0.001" pos="-0.0244616 -0.303643 0.742353" quat="0.884622 0.289311 0.118287 0.346051" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0567383 0.0173807 0.001" pos="0.0289996 -0.576929 0.693576" quat="0.891509 0.102237 -0.297911 0.32559" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.059589 0.0200507 0.001" pos="0.239644 -0.516774 0.649783" quat="0.671222 -0.386917 -0.277944 -0.567894" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.117281 0.0447802 0.001" pos="0.242531 -0.441773 0.567233" quat="0.958969 -0.0520215 0.171084 0.220007" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0650338 0.0201273 0.001" pos="0.193515 -0.524445 0.652302" quat="0.788269 0.501265 -0.299002 -0.194843" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.124985 0.0478662 0.001" pos="0.0159102 -0.333362 0.737038" quat="0.960669 0.099105 0.0587989 0.252657" material="leaf"/>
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
    <body name="avocado" pos="0.0199711 -0.356682 0.537681" quat="0.998129 -0.0260592 0.0553108 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020072 0.020072 0.0273046" pos="0 0 -0.00296919" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175438 0.0175438 0.0263691" pos="0 0 0.00390468" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0282738 -7.41534e-05 0.000145502 0.0606457" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-7.41534e-05 0.000145502 0.0606457 -0.000296614 0.000582006 0.0930175" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000296614 0.000582006 0.0930175 -0.000667381 0.00130951 0.125389" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.023196 0.00185484 0.529274" xyaxes="-0.99074 -0.135772 0 0.00584482 -0.0426503 0.999073" fovy="69.4"/>
  </worldbody>
</mujoco>
