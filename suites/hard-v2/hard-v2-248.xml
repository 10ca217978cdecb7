<mujoco model="hard-v2-248">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.332364" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.332364 -0.0239488 -0.569761 0.502122" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0239488 -0.569761 0.502122 -0.116787 -0.523 0.596597" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.116787 -0.523 0.596597 -0.193374 -0.542484 0.667297" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.116787 -0.523 0.596597 -0.194799 -0.462772 0.638786" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0239488 -0.569761 0.502122 -0.00160144 -0.546991 0.615933" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.00160144 -0.546991 0.615933 0.0416021 -0.508592 0.684638" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.00160144 -0.546991 0.615933 -0.0250618 -0.539079 0.701478" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.332364 0.0880316 -0.533134 0.559681" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0880316 -0.533134 0.559681 0.228785 -0.527314 0.693032" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="0.228785 -0.527314 0.693032 0.32356 -0.574319 0.787133" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.228785 -0.527314 0.693032 0.278519 -0.535219 0.803954" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0880316 -0.533134 0.559681 0.17384 -0.452792 0.693092" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.17384 -0.452792 0.693092 0.195278 -0.37906 0.805041" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.17384 -0.452792 0.693092 0.267295 -0.37505 0.760888" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.332364 -0.0115959 -0.46119 0.500407" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0115959 -0.46119 0.500407 -0.0827893 -0.384938 0.556328" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0827893 -0.384938 0.556328 -0.108451 -0.343911 0.612444" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0827893 -0.384938 0.556328 -0.160247 -0.354623 0.582369" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0115959 -0.46119 0.500407 -0.0789602 -0.423259 0.596789" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0789602 -0.423259 0.596789 -0.0971202 -0.404212 0.691491" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0789602 -0.423259 0.596789 -0.11064 -0.423948 0.682834" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0789602 -0.423259 0.596789 -0.0868135 -0.378273 0.674871" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0115959 -0.46119 0.500407 -0.0703074 -0.380929 0.561699" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0703074 -0.380929 0.561699 -0.141397 -0.329932 0.584324" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0703074 -0.380929 0.561699 -0.0740972 -0.326429 0.632366" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="0.183921 -0.41812 0.745736 0.0398453 -0.317056 0.706763" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.117995 0.05 0.001" pos="-0.207587 -0.468735 0.674309" quat="0.221072 -0.0822504 -0.0318283 -0.971262" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0933446 0.0359899 0.001" pos="0.414532 -0.535906 0.749128" quat="0.961815 0.157885 0.174194 0.140147" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.118438 0.0468681 0.001" pos="-0.259781 -0.435423 0.552022" quat="0.298587 0.154528 -0.118474 -0.934308" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0818337 0.0310194 0.001" pos="0.39086 -0.621977 0.736377" quat="0.89077 -0.232443 0.342952 -0.186769" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.102107 0.0448293 0.001" pos="0.337631 -0.438341 0.797232" quat="0.872883 -0.151945 -0.128068 0.44563" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0791646 0.0317838 0.001" pos="0.359454 -0.581063 0.789299" quat="0.837692 -0.47752 0.195132 -0.179362" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0445181 0.0150057 0.001" pos="-0.181238 -0.517532 0.717246" quat="0.409689 0.630425 -0.105279 0.650873" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0999646 0.0403312 0.001" pos="-0.0705182 -0.32841 0.73263" quat="0.800534 0.183411 -0.144053 0.552045" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0708421 0.0309473 0.001" pos="-0.159726 -0.345557 0.688505" quat="0.366275 0.0344126 0.133934 0.920174" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0726313 0.0305805 0.001" pos="0.273335 -0.63758 0.739442" quat="0.655742 -0.252269 0.247374 -0.66721" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0745878 0.0237001 0.001" pos="0.0301204 -0.602276 0.720782" quat="0.874321 -0.0682117 -0.253557 -0.408189" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0815896 0.033406 0.001" pos="-0.1542 -0.577804 0.742109" quat="0.776742 -0.220263 -0.451344 -0.380059" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0488666 0.0172581 0.001" pos="-0.108104 -0.307424 0.574529" quat="0.293248 -0.36233 -0.447545 0.763168" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0495454 0.0214613 0.001" pos="-0.0574208 -0.593331 0.713917" quat="0.477313 -0.141976 0.0454385 -0.865997" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0504441 0.0177871 0.001" pos="-0.198172 -0.350568 0.55915" quat="0.13888 0.216674 -0.112498 -0.959744" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0509074 0.0216583 0.001" pos="0.211411 -0.346575 0.723937" quat="0.593333 0.228027 0.338141 0.693989" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0691001 0.0267425 0.001" pos="-0.0204233 -0.267886 0.610212" quat="0.904029 0.00788111 0.112651 0.412285" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0734232 0.0303661 0.001" pos="-0.163894 -0.610193 0.704976" quat="0.728502 -0.245672 -0.181511 -0.613175" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112873 0.0414583 0.001" pos="-0.184628 -0.416555 0.679619" quat="0.411038 -0.144334 -0.426383 -0.792725" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.115801 0.0393201 0.001" pos="-0.224502 -0.3857 0.481945" quat="0.0517 0.384569 -0.0798111 -0.918185" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.107991 0.0323976 0.001" pos="-0.124116 -0.381732 0.730175" quat="0.489536 -0.238769 -0.475203 -0.691033" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.115921 0.0432783 0.001" pos="0.194242 -0.478121 0.883307" quat="0.307773 0.305676 -0.180621 0.882731" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.120195 0.0379046 0.001" pos="0.145337 -0.509673 0.8159" quat="-0.00922822 0.373245 0.219228 0.901411" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0589862 0.0244728 0.001" pos="0.198538 -0.430547 0.852338" quat="0.725102 -0.111093 -0.483472 -0.477641" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0957746 0.0408274 0.001" pos="-0.194115 -0.351816 0.679539" quat="0.345699 0.032411 0.109443 0.931378" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0754873 0.0266248 0.001" pos="-0.174244 -0.394248 0.693977" quat="0.752654 0.214572 -0.242507 0.57329" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0826306 0.0349742 0.001" pos="0.274998 -0.368089 0.660485" quat="0.875327 -0.123138 0.342103 0.318755" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0720224 0.0236837 0.001" pos="0.311003 -0.602698 0.758669" quat="0.890366 -0.0100906 0.0313177 -0.454055" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113584 0.0455836 0.001" pos="-0.223958 -0.363774 0.674359" quat="0.242374 -0.0247967 0.0368218 0.969167" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0490616 0.0198554 0.001" pos="-0.155157 -0.455741 0.570315" quat="0.622924 -0.046956 0.445687 0.641189" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0951603 0.0385433 0.001" pos="-0.0232736 -0.429792 0.651692" quat="0.496961 -0.28672 -0.478323 0.664852" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100536 0.0303168 0.001" pos="-0.0902118 -0.235166 0.580261" quat="0.554994 0.516859 0.554756 0.342175" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.057925 0.0205376 0.001" pos="0.337981 -0.547539 0.766391" quat="0.919324 0.36987 0.0497731 -0.124749" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124112 0.0445228 0.001" pos="-0.199629 -0.316496 0.671897" quat="0.348275 0.00201092 0.0539501 0.935837" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122366 0.0445687 0.001" pos="0.308866 -0.307793 0.656172" quat="0.840242 0.124053 0.436857 0.296242" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0773783 0.0311362 0.001" pos="-0.172227 -0.391216 0.691412" quat="0.782582 -0.0623556 -0.405339 0.468377" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.049735 0.0180244 0.001" pos="-0.0320924 -0.433605 0.663209" quat="0.95398 -0.0501471 -0.253162 -0.152699" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.100322 0.0365824 0.001" pos="-0.179848 -0.269673 0.493827" quat="0.355779 -0.454655 0.062444 0.814132" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119807 0.0371198 0.001" pos="0.305089 -0.305475 0.659298" quat="0.803946 -0.250577 0.259036 0.473056" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0762698 0.0331678 0.001" pos="0.303559 -0.452973 0.776066" quat="0.753552 -0.411266 -0.313966 0.405518" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.120841 0.05 0.001" pos="0.39292 -0.425823 0.751244" quat="0.927729 0.318932 -0.0277145 -0.191917" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0465834 0.0179357 0.001" pos="-0.141906 -0.405461 0.644635" quat="-0.0196635 -0.123262 0.220071 -0.967465" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0832379 0.0261841 0.001" pos="-0.132603 -0.27201 0.653809" quat="0.510949 0.47764 -0.061101 0.71208" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.049591 0.0153352 0.001" pos="-0.16414 -0.591635 0.616313" quat="0.5723 -0.160751 0.297873 -0.746929" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0460721 0.0168861 0.001" pos="-0.22278 -0.473406 0.589519" quat="-0.0942761 -0.329363 -0.345655 0.873587" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0727474 0.0224526 0.001" pos="-0.15714 -0.299118 0.639951" quat="0.157461 0.0448499 0.00649854 0.986485" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119277 0.05 0.001" pos="-0.190818 -0.244145 0.516436" quat="0.571445 -0.202887 0.140933 0.782576" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0591417 0.0194841 0.001" pos="0.374453 -0.522625 0.794143" quat="0.923377 0.0915639 -0.0335124 0.371304" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0526617 0.0225206 0.001" pos="-0.11308 -0.30599 0.574979" quat="0.443096 -0.0112577 0.284702 0.84999" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0986766 0.0354116 0.001" pos="-0.204702 -0.375975 0.682015" quat="0.126942 -0.0447218 -0.354693 0.925245" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0789031 0.0242304 0.001" pos="-0.19705 -0.296526 0.518432" quat="0.414942 -0.363127 0.0951555 0.828799" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.117636 0.0441132 0.001" pos="0.271222 -0.266769 0.691865" quat="0.718287 -0.190289 0.15187 0.651759" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121796 0.0401813 0.001" pos="0.388874 -0.470482 0.843248" quat="0.862524 0.0873185 -0.206667 0.45356" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0776847 0.0324565 0.001" pos="0.0629165 -0.585629 0.717579" quat="0.763427 -0.335568 -0.169482 -0.525213" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0448237 0.0162335 0.001" pos="-0.107788 -0.481357 0.692508" quat="0.642 -0.300447 0.109597 -0.696819" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0603578 0.022408 0.001" pos="0.262227 -0.407257 0.816723" quat="0.707254 -0.338635 -0.500388 -0.367057" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0673102 0.0268202 0.001" pos="-0.170982 -0.425794 0.664686" quat="0.0816211 -0.061387 0.1248 -0.986912" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0445624 0.0163987 0.001" pos="0.333867 -0.622171 0.758001" quat="0.721539 -0.382534 0.431449 -0.383276" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0837457 0.0335606 0.001" pos="-0.227873 -0.633594 0.651186" quat="0.548041 0.158002 -0.0866325 -0.816812" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.122528 0.05 0.001" pos="-0.188062 -0.499875 0.730122" quat="0.378776 -0.160937 0.0163794 -0.911241" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0945907 0.0312397 0.001" pos="0.235708 -0.559294 0.838209" quat="-0.241771 -0.52904 0.414485 -0.699904" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.053805 0.0210352 0.001" pos="-0.231997 -0.460284 0.58524" quat="-0.0252539 -0.382371 -0.272832 0.88245" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0714874 0.0215964 0.001" pos="0.154748 -0.322431 0.756478" quat="0.508098 0.206493 0.472143 0.690129" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.114448 0.0499465 0.001" pos="-0.216698 -0.326897 0.474956" quat="0.281316 -0.37845 0.277569 0.837014" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104408 0.0433407 0.001" pos="-0.077623 -0.528897 0.729243" quat="0.796539 -0.061462 -0.200204 -0.567157" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122776 0.05 0.001" pos="0.0677603 -0.446442 0.796651" quat="-0.249518 -0.195187 0.797264 -0.513821" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.102435 0.0424279 0.001" pos="0.0313057 -0.392488 0.670325" quat="0.674072 0.0422946 0.135888 0.724826" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0875338 0.0290974 0.001" pos="-0.149516 -0.264648 0.606848" quat="0.344221 -0.110543 -0.0199447 0.932145" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101495 0.0393371 0.001" pos="-0.192664 -0.3054 0.549051" quat="0.144101 -0.273601 -0.400782 0.86241" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.123379 0.0408966 0.001" pos="-0.181478 -0.320469 0.706365" quat="0.462732 0.403724 -0.417335 0.669864" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.106989 0.0363682 0.001" pos="-0.0735272 -0.290314 0.66931" quat="0.60581 0.452265 0.347617 0.554629" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0792732 0.0252042 0.001" pos="0.275045 -0.336789 0.784027" quat="0.954794 -0.130999 0.0494117 0.262233" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0805598 0.0254597 0.001" pos="-0.0554502 -0.239414 0.597548" quat="0.756473 -0.159107 0.109401 0.624872" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0444433 0.015 0.001" pos="-0.179339 -0.337729 0.542315" quat="0.285395 0.226991 0.672339 -0.644194" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102308 0.0316769 0.001" pos="0.0766327 -0.4038 0.645235" quat="0.662329 -0.458945 -0.144389 0.574318" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.047245 0.0184537 0.001" pos="-0.0651558 -0.305553 0.599127" quat="0.876922 -0.121991 -0.100518 0.453897" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0604892 0.0221638 0.001" pos="0.326517 -0.363447 0.715537" quat="0.925341 -0.189739 0.295176 0.143579" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0628682 0.0249422 0.001" pos="-0.01366 -0.463891 0.718219" quat="0.756747 -0.0233622 -0.161586 0.632991" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0833544 0.0335892 0.001" pos="0.13472 -0.313104 0.774324" quat="0.414198 -0.203172 -0.294462 0.836931" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0810623 0.0254238 0.001" pos="0.323347 -0.670381 0.787091" quat="0.56546 0.423257 -0.423951 -0.566899" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.1078 0.0339899 0.001" pos="0.193265 -0.333541 0.826581" quat="0.413483 0.420056 -0.0928033 0.802478" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0527599 0.0182055 0.001" pos="0.349364 -0.51966 0.757926" quat="0.891243 -0.326103 -0.101592 0.298365" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0453297 0.015 0.001" pos="0.265224 -0.578787 0.803319" quat="0.458895 -0.314036 -0.445331 -0.701767" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0551607 0.0235437 0.001" pos="0.221626 -0.362066 0.725213" quat="0.871389 0.0866183 0.22175 0.428959" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0528385 0.0204224 0.001" pos="-0.0528405 -0.420715 0.713204" quat="0.903465 -0.283597 -0.313128 -0.0726198" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114085 0.0433069 0.001" pos="-0.0371895 -0.295718 0.673211" quat="0.834125 0.0893474 -0.0344232 0.543202" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0941918 0.0408397 0.001" pos="-0.118013 -0.491519 0.680476" quat="0.209696 0.0993735 0.497827 0.835656" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0724391 0.0270286 0.001" pos="0.177417 -0.42514 0.877174" quat="0.463983 -0.427304 -0.198029 -0.750277" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.040025 0.0168322 0.001" pos="-0.0574656 -0.404448 0.712799" quat="0.873683 0.0490488 -0.418896 -0.242484" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.12487 0.0499217 0.001" pos="-0.151871 -0.296878 0.660121" quat="0.488705 0.244814 0.264862 0.794406" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.123703 0.0422175 0.001" pos="0.289963 -0.277292 0.672144" quat="0.750588 0.249398 0.500688 0.351753" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101991 0.0383646 0.001" pos="0.186134 -0.490807 0.847054" quat="0.049094 0.410605 0.335576 0.846394" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0652678 0.0273964 0.001" pos="-0.172233 -0.516533 0.736145" quat="0.65073 0.406759 -0.413401 0.490099" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0676396 0.0275009 0.001" pos="-0.0281896 -0.621589 0.656717" quat="0.564853 0.221309 -0.494212 -0.62267" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.049662 0.0203046 0.001" pos="-0.0510692 -0.379531 0.654502" quat="0.762595 -0.288653 -0.382574 -0.434471" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0509189 0.0215999 0.001" pos="0.335677 -0.520069 0.779533" quat="0.783545 0.606996 0.127065 0.0383178" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0729953 0.0308637 0.001" pos="-0.111687 -0.318468 0.6884" quat="0.529863 -0.362898 -0.442548 0.625861" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0822714 0.0358661 0.001" pos="0.250842 -0.450241 0.825193" quat="0.906572 -0.034052 -0.319508 -0.273647" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120503 0.05 0.001" pos="-0.150598 -0.4756 0.72821" quat="0.332892 -0.374922 -0.0127927 -0.865132" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111074 0.0446874 0.001" pos="-0.0411814 -0.293189 0.712457" quat="0.811221 0.252526 0.0605879 0.523909" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0965883 0.0332088 0.001" pos="0.280138 -0.431221 0.843627" quat="0.899348 -0.29194 -0.185704 -0.267317" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0629494 0.0268955 0.001" pos="-0.146286 -0.35352 0.608416" quat="0.0629151 0.132143 -0.093479 0.984805" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0661461 0.0261044 0.001" pos="-0.151071 -0.285343 0.557228" quat="0.623353 0.171073 0.358543 0.673507" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0519199 0.0226347 0.001" pos="0.0283015 -0.5596 0.716998" quat="0.631009 -0.327918 -0.323636 -0.624146" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0689452 0.027894 0.001" pos="-0.170894 -0.271573 0.576366" quat="0.589046 0.299349 0.387415 0.642903" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0801643 0.0321742 0.001" pos="0.0460771 -0.580447 0.73675" quat="0.7089 -0.288157 -0.292308 -0.57357" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0868619 0.030208 0.001" pos="0.241862 -0.294785 0.771822" quat="0.849205 0.0866769 0.239239 0.462712" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.109483 0.0346605 0.001" pos="-0.138666 -0.542058 0.658278" quat="0.00290103 -0.0149998 0.0136668 0.99979" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.103704 0.0384484 0.001" pos="-0.14054 -0.508473 0.711325" quat="0.521181 -0.162451 -0.0917169 -0.832808" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.107608 0.0445223 0.001" pos="-0.155124 -0.370154 0.58667" quat="0.648083 -0.333718 -0.127243 0.672629" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.100689 0.0330008 0.001" pos="0.325286 -0.518505 0.888306" quat="0.649039 0.295075 -0.419625 0.561778" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0815537 0.0311522 0.001" pos="0.0175492 -0.415084 0.685255" quat="0.450016 -0.415847 -0.540168 0.576867" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.121124 0.05 0.001" pos="-0.10998 -0.256315 0.625741" quat="0.507178 0.391769 0.621573 0.450482" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0754103 0.0256221 0.001" pos="0.123845 -0.344078 0.758913" quat="0.387507 -0.0578569 -0.132027 0.910527" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.109109 0.033973 0.001" pos="-0.0894873 -0.638162 0.671235" quat="0.388333 -0.186182 0.217454 -0.875927" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0773396 0.0325674 0.001" pos="-0.0602405 -0.35509 0.690402" quat="0.768169 -0.413483 -0.393184 -0.290439" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0535218 0.0237802 0.001" pos="0.288851 -0.62809 0.788257" quat="0.613079 0.122746 -0.383055 -0.679953" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0598956 0.0191985 0.001" pos="-0.180503 -0.310022 0.523631" quat="0.306046 -0.381136 0.306976 0.816601" material="leaf"/>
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
    <body name="avocado" pos="0.0117698 -0.333597 0.607532" quat="0.994556 -0.037685 0.097146 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200489 0.0200489 0.0329511" pos="0 0 -0.00162451" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0188392 0.0188392 0.0324393" pos="0 0 0.00213635" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0325756 0.000916619 0.000983321 0.0562976" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000916619 0.000983321 0.0562976 0.00366648 0.00393328 0.0800196" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00366648 0.00393328 0.0800196 0.00824957 0.00884989 0.103742" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0289814 -0.0525501 0.602256" xyaxes="-0.999949 0.0101171 0 7.31045e-05 0.00722547 0.999974" fovy="69.4"/>
  </worldbody>
</mujoco>
