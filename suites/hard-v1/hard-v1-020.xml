<mujoco model="hard-v1-020">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.353867" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.353867 0.0781054 -0.489566 0.556592" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0781054 -0.489566 0.556592 0.109369 -0.397842 0.684667" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.109369 -0.397842 0.684667 0.136585 -0.378906 0.806249" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.109369 -0.397842 0.684667 0.084292 -0.338435 0.759992" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.109369 -0.397842 0.684667 0.0919488 -0.317397 0.766804" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0781054 -0.489566 0.556592 0.0880787 -0.484787 0.69438" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0880787 -0.484787 0.69438 0.114188 -0.448172 0.787656" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0880787 -0.484787 0.69438 0.069614 -0.441388 0.779325" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0880787 -0.484787 0.69438 0.142568 -0.499719 0.778309" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.353867 -0.0153782 -0.434463 0.529704" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0153782 -0.434463 0.529704 0.0215963 -0.380707 0.628036" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0215963 -0.380707 0.628036 0.00461337 -0.331496 0.701566" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0215963 -0.380707 0.628036 0.00895462 -0.337635 0.689683" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0215963 -0.380707 0.628036 0.0212912 -0.314628 0.691812" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0153782 -0.434463 0.529704 -0.00689949 -0.342691 0.597454" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.00689949 -0.342691 0.597454 -0.0334513 -0.304103 0.648252" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.00689949 -0.342691 0.597454 -0.0196172 -0.310768 0.66121" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.00689949 -0.342691 0.597454 0.00381417 -0.270958 0.613129" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0153782 -0.434463 0.529704 0.0286546 -0.405612 0.655455" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0286546 -0.405612 0.655455 0.0264314 -0.364243 0.726859" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0286546 -0.405612 0.655455 0.0223709 -0.397724 0.737627" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.353867 -0.0601788 -0.524841 0.596152" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0601788 -0.524841 0.596152 -0.0880823 -0.500699 0.749439" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0880823 -0.500699 0.749439 -0.0936825 -0.448914 0.846287" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0880823 -0.500699 0.749439 -0.082661 -0.449573 0.830306" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0880823 -0.500699 0.749439 -0.158357 -0.488444 0.834133" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0601788 -0.524841 0.596152 -0.181376 -0.520632 0.743656" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.181376 -0.520632 0.743656 -0.241046 -0.4589 0.837317" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.181376 -0.520632 0.743656 -0.249026 -0.57138 0.845959" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.181376 -0.520632 0.743656 -0.225073 -0.552655 0.858014" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.353867 0.0301269 -0.572242 0.51696" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0301269 -0.572242 0.51696 0.0924146 -0.633658 0.585605" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.0924146 -0.633658 0.585605 0.11461 -0.648132 0.647984" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.0924146 -0.633658 0.585605 0.110997 -0.669608 0.663511" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0301269 -0.572242 0.51696 0.0282523 -0.684979 0.573124" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0282523 -0.684979 0.573124 0.00266948 -0.760119 0.595654" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0282523 -0.684979 0.573124 -0.00212364 -0.739248 0.62244" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0282523 -0.684979 0.573124 0.0310384 -0.743041 0.655259" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0281674 -0.396546 0.671103 0.0190075 -0.377369 0.659707" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.073062 0.0224543 0.001" pos="0.178835 -0.442953 0.708887" quat="0.808314 -0.516248 -0.0912157 0.267948" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114712 0.0378979 0.001" pos="0.0780669 -0.227376 0.679344" quat="0.915278 -0.196999 -0.145235 0.319946" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0477567 0.0161105 0.001" pos="0.0782169 -0.373033 0.820746" quat="0.179753 0.167827 -0.502911 0.828615" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108938 0.034519 0.001" pos="0.159603 -0.539813 0.672897" quat="0.835623 0.0984711 -0.147974 0.519752" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0475812 0.0172262 0.001" pos="0.0703339 -0.31792 0.730547" quat="0.918138 0.221031 -0.325123 0.0496228" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0813595 0.0340748 0.001" pos="-0.02173 -0.26177 0.645507" quat="0.570766 0.105107 0.435457 0.688154" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.111631 0.0346439 0.001" pos="0.0227874 -0.21675 0.725987" quat="0.696188 0.300394 -0.427781 0.492025" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0780997 0.0262721 0.001" pos="-0.196128 -0.382359 0.830104" quat="0.825112 -0.117622 -0.118616 0.539708" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.103218 0.0463704 0.001" pos="-0.268193 -0.684962 0.819365" quat="0.644666 0.0577828 0.106824 -0.754755" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0425634 0.0168844 0.001" pos="0.115692 -0.59867 0.677411" quat="0.608792 0.372516 0.00871157 0.700378" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0740174 0.0239923 0.001" pos="0.00555063 -0.331511 0.717145" quat="0.800861 0.207873 -0.561384 0.0160601" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0939684 0.0421069 0.001" pos="0.123546 -0.312878 0.685674" quat="0.982637 -0.0547726 -0.110727 0.138431" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.101429 0.0315748 0.001" pos="-0.323283 -0.643648 0.795108" quat="0.396492 0.122063 0.246844 -0.875764" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.108232 0.0391706 0.001" pos="0.0662805 -0.212995 0.706574" quat="0.589225 -0.220607 0.127678 0.76671" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.042759 0.0191077 0.001" pos="-0.0278949 -0.451806 0.847649" quat="0.987168 0.00610681 -0.158923 -0.0143307" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0554815 0.0168101 0.001" pos="-0.0162708 -0.777931 0.534858" quat="0.384249 0.418395 0.141206 -0.810777" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0975663 0.0409765 0.001" pos="-0.0700783 -0.769622 0.626956" quat="0.235983 -0.0213299 -0.039841 -0.970706" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.107714 0.0412498 0.001" pos="0.0568744 -0.380322 0.855397" quat="0.537508 -0.227637 -0.570261 -0.577987" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0526521 0.0222694 0.001" pos="-0.148602 -0.410095 0.841172" quat="0.305498 -0.0215942 0.0392386 0.951139" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.101752 0.0353887 0.001" pos="0.131513 -0.236764 0.732333" quat="0.816945 0.17176 0.230524 0.499959" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0603564 0.0184054 0.001" pos="-0.274372 -0.519134 0.791531" quat="0.0999524 -0.0357222 -0.168746 0.979928" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.110317 0.0433772 0.001" pos="-0.346052 -0.497193 0.794484" quat="0.0117289 0.0986279 -0.720973 -0.685808" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.109883 0.040993 0.001" pos="0.224255 -0.635841 0.6383" quat="0.994604 -0.0567596 -0.0661213 0.0562922" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0789581 0.0239059 0.001" pos="0.0557167 -0.264762 0.668191" quat="0.851978 0.141753 0.156138 0.479229" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.042733 0.0158711 0.001" pos="0.175587 -0.542426 0.761207" quat="0.853849 -0.283919 0.249663 -0.357772" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.089717 0.0336066 0.001" pos="-0.303855 -0.627387 0.782121" quat="0.314142 0.270862 -0.12523 -0.901258" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0861575 0.0355097 0.001" pos="0.16744 -0.308366 0.807488" quat="0.838847 -0.452124 -0.302354 0.0224224" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.101342 0.0419854 0.001" pos="-0.110435 -0.342773 0.795759" quat="0.524774 0.325529 0.587117 0.52339" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0526304 0.0187478 0.001" pos="0.0723065 -0.334637 0.683954" quat="0.90445 0.113906 0.110932 0.395841" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109617 0.0350736 0.001" pos="-0.0875832 -0.789729 0.552465" quat="0.31967 0.187265 0.254099 -0.893407" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.108879 0.0387934 0.001" pos="-0.00477383 -0.362766 0.84184" quat="0.903952 0.204266 0.101588 0.361699" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.103644 0.0435203 0.001" pos="-0.137835 -0.348964 0.807293" quat="0.553366 -0.0685926 0.100793 0.823967" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0697616 0.0266051 0.001" pos="0.153648 -0.715947 0.605753" quat="0.897577 -0.0255632 0.135993 -0.41858" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0903037 0.0287214 0.001" pos="0.0660763 -0.565792 0.678981" quat="0.495556 0.285076 -0.158852 0.804936" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.113712 0.049495 0.001" pos="-0.0256293 -0.217556 0.626531" quat="0.445429 -0.345223 -0.130871 0.815651" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0586323 0.0188325 0.001" pos="0.155513 -0.4494 0.7854" quat="0.83056 -0.0766225 -0.141624 -0.533143" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.041843 0.015 0.001" pos="0.126717 -0.305241 0.714359" quat="0.85821 0.0554913 0.203917 0.467775" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0852004 0.0313175 0.001" pos="0.0594169 -0.250606 0.686819" quat="0.856751 -0.18486 -0.0442056 0.479426" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.101695 0.0337361 0.001" pos="-0.112214 -0.349629 0.784796" quat="0.607761 -0.0888662 0.11095 0.781293" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0577615 0.0200167 0.001" pos="0.0955386 -0.44361 0.787948" quat="0.479376 -0.267694 -0.0501089 -0.834283" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.106324 0.0338987 0.001" pos="-0.0166573 -0.374613 0.796552" quat="0.661451 -0.6089 -0.256342 0.354981" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0409693 0.015 0.001" pos="0.0621498 -0.428514 0.755407" quat="0.340267 0.18291 0.138727 0.911875" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.048691 0.0192799 0.001" pos="-0.152124 -0.459959 0.866737" quat="0.112163 -0.165715 -0.192306 -0.960717" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0473193 0.0198916 0.001" pos="0.00579734 -0.799954 0.547831" quat="0.671216 0.273066 0.324266 -0.608076" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0744379 0.0245439 0.001" pos="-0.178978 -0.411312 0.872727" quat="0.902977 -0.00467957 -0.275865 0.329407" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.113854 0.0498106 0.001" pos="0.0993446 -0.23629 0.672663" quat="0.553286 -0.442065 -0.126161 0.694648" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0486712 0.015648 0.001" pos="0.0308951 -0.724866 0.666344" quat="0.823515 -0.0884324 -0.554417 -0.0813985" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0536964 0.0166182 0.001" pos="-0.277708 -0.501806 0.876487" quat="0.28161 -0.392249 0.181026 -0.856777" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0429238 0.0154919 0.001" pos="-0.185318 -0.587167 0.882172" quat="0.914312 -0.0848716 -0.196134 -0.344037" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104421 0.0393248 0.001" pos="0.100768 -0.549779 0.714291" quat="0.58299 0.319635 -0.0683733 0.743829" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.052897 0.0218769 0.001" pos="0.0474162 -0.362704 0.736523" quat="0.882299 0.0875901 -0.446454 -0.120647" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0403755 0.015 0.001" pos="0.0682851 -0.32352 0.702332" quat="0.365623 -0.343669 -0.215297 0.83777" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0989637 0.0384702 0.001" pos="0.0345298 -0.835714 0.518613" quat="0.787119 -0.12137 0.479995 -0.367856" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0563491 0.0172594 0.001" pos="0.163283 -0.398397 0.773416" quat="0.815885 0.42235 0.271008 0.287239" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107203 0.0445569 0.001" pos="0.0324032 -0.775435 0.69291" quat="0.548616 -0.517402 -0.230316 -0.615037" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0866522 0.0316109 0.001" pos="-0.148702 -0.424419 0.837925" quat="0.7465 0.503183 -0.0129619 0.435175" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0673818 0.026296 0.001" pos="-0.250645 -0.481102 0.882669" quat="0.538554 -0.178279 -0.582259 0.582366" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116094 0.0432885 0.001" pos="-0.04701 -0.33038 0.81874" quat="0.801809 -0.185712 -0.0139744 0.567819" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0562242 0.0168779 0.001" pos="0.0733663 -0.714272 0.704792" quat="0.88064 0.147031 -0.346898 0.287257" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.114389 0.0354288 0.001" pos="-0.150544 -0.640988 0.863913" quat="0.847184 -0.237143 -0.145493 -0.45263" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0511378 0.0193158 0.001" pos="0.0638025 -0.361674 0.707589" quat="0.934998 -0.0343817 -0.347111 -0.0641195" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0913786 0.0294852 0.001" pos="0.122417 -0.553667 0.691207" quat="0.737184 -0.0818808 -0.387654 0.547339" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.095164 0.0304721 0.001" pos="-0.105836 -0.353068 0.800305" quat="0.644319 0.157249 0.351813 0.660571" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.104425 0.0397021 0.001" pos="0.0871905 -0.496423 0.723325" quat="0.850571 -0.170787 -0.1209 -0.482436" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.044217 0.0177306 0.001" pos="-0.0508693 -0.401782 0.815747" quat="0.869159 -0.114 0.0791738 0.474655" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0992468 0.039701 0.001" pos="-0.0248961 -0.26452 0.613592" quat="0.465464 -0.325397 -0.183189 0.802435" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.058437 0.0220976 0.001" pos="-0.273908 -0.507794 0.856646" quat="0.448412 0.175461 -0.157901 0.862095" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0552917 0.0192243 0.001" pos="0.0871931 -0.303894 0.701797" quat="0.965599 -0.190158 -0.144386 0.103012" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0666199 0.0235935 0.001" pos="0.0898213 -0.588165 0.697495" quat="0.555391 0.199213 -0.27365 0.759586" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0887902 0.0396292 0.001" pos="0.213534 -0.68561 0.661953" quat="0.864461 0.49666 -0.0319926 -0.0707965" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119079 0.05 0.001" pos="-0.000521444 -0.360304 0.823256" quat="0.851002 0.346141 0.175814 0.353654" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0828472 0.032427 0.001" pos="-0.00500253 -0.824037 0.573689" quat="0.507548 0.477162 -0.16547 -0.698091" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0796438 0.0259924 0.001" pos="-0.087634 -0.355073 0.706765" quat="0.417431 -0.198763 -0.353283 -0.813287" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0888008 0.0323996 0.001" pos="-0.191895 -0.465707 0.822802" quat="0.013838 0.117394 0.216505 0.969099" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.068717 0.0261057 0.001" pos="0.0306987 -0.260029 0.66703" quat="0.675839 0.416062 0.451337 0.407957" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0508567 0.0192453 0.001" pos="-0.0517545 -0.769675 0.565647" quat="0.177624 0.185837 0.188193 -0.947891" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120814 0.0373872 0.001" pos="-0.186845 -0.334844 0.848166" quat="0.828018 -0.118014 -0.124324 0.533856" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117577 0.0380667 0.001" pos="-0.0660002 -0.832054 0.639872" quat="0.364405 0.0351744 0.0696762 -0.927964" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0612631 0.0195745 0.001" pos="-0.0727509 -0.720253 0.634525" quat="0.042499 0.137471 0.417402 0.897257" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0732947 0.0253439 0.001" pos="0.0913491 -0.729529 0.590735" quat="0.683259 -0.0325124 0.151375 -0.713572" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111984 0.0434094 0.001" pos="0.102606 -0.647954 0.684048" quat="0.888746 -0.00153799 -0.395794 0.231247" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0910744 0.027955 0.001" pos="-0.0898754 -0.771813 0.575732" quat="0.234655 0.147759 0.29747 -0.913573" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0721654 0.0220137 0.001" pos="-0.0691279 -0.246418 0.634207" quat="0.443243 -0.107125 0.0435164 0.888913" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0627883 0.026521 0.001" pos="-0.0490907 -0.789217 0.545403" quat="0.231237 0.337388 0.0692649 -0.909891" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0686321 0.0280085 0.001" pos="0.0910743 -0.305342 0.672028" quat="0.600745 -0.269432 0.0025357 0.752666" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0527581 0.0205935 0.001" pos="-0.0426902 -0.235386 0.584276" quat="0.333916 -0.228931 -0.0201071 0.914159" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0838792 0.0291059 0.001" pos="0.183507 -0.728702 0.637054" quat="0.897324 0.264895 0.0042304 -0.353019" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0914043 0.0350952 0.001" pos="-0.0824238 -0.303818 0.654491" quat="0.234936 -0.0668262 0.0892144 0.965598" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109252 0.0483614 0.001" pos="0.193125 -0.727052 0.593323" quat="0.916761 0.184783 0.0353673 -0.352353" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.075616 0.0285675 0.001" pos="0.0295057 -0.252251 0.670969" quat="0.732956 -0.299415 -0.0789838 0.605712" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113508 0.0343216 0.001" pos="0.000924267 -0.408769 0.796406" quat="0.274387 -0.62727 0.127301 -0.717662" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0718351 0.0323141 0.001" pos="0.118455 -0.571274 0.684116" quat="0.731767 -0.0156984 -0.349064 0.585171" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0618274 0.0252679 0.001" pos="-0.269897 -0.58625 0.80203" quat="0.279475 0.17031 -0.205708 -0.922265" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0554916 0.0207868 0.001" pos="0.151705 -0.717191 0.635805" quat="0.84427 -0.310408 0.260428 -0.350761" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0496984 0.0176189 0.001" pos="0.0421761 -0.76916 0.658388" quat="0.916352 0.0244259 -0.313425 -0.247926" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0613113 0.0201508 0.001" pos="-0.0758311 -0.725664 0.636797" quat="0.0940001 0.0906906 -0.0451466 0.990404" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124972 0.05 0.001" pos="-0.165635 -0.342769 0.663349" quat="0.14449 -0.0236081 -0.303977 -0.941362" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11422 0.0475348 0.001" pos="-0.0883453 -0.772556 0.51729" quat="0.220272 0.248447 0.182479 -0.925449" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0997421 0.0358496 0.001" pos="0.0207632 -0.638236 0.718236" quat="0.0831228 0.34363 0.0697524 0.932815" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0611815 0.0239133 0.001" pos="0.0435937 -0.360411 0.738264" quat="0.773205 -0.218651 -0.497704 -0.326552" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104011 0.0355825 0.001" pos="-0.0930851 -0.533989 0.910336" quat="0.604393 -0.562573 -0.237993 -0.51145" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0499014 0.0198033 0.001" pos="-0.240747 -0.493259 0.867142" quat="0.50109 0.272468 0.0244681 0.821018" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.120634 0.0470895 0.001" pos="-0.208849 -0.41823 0.828086" quat="0.20097 0.0319608 -0.300222 0.93191" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0682988 0.0287657 0.001" pos="-0.0100879 -0.430502 0.750944" quat="0.432847 -0.295172 -0.246161 -0.815427" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0486067 0.0195027 0.001" pos="0.152529 -0.31475 0.751613" quat="0.946879 -0.182132 -0.147574 0.220158" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0820396 0.0330125 0.001" pos="0.0409367 -0.222743 0.537539" quat="0.827635 -0.0793432 0.437798 0.342137" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0593678 0.0200526 0.001" pos="-0.124266 -0.435773 0.864597" quat="0.795681 -0.115762 -0.44073 0.399058" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.107515 0.0406764 0.001" pos="-0.192488 -0.460794 0.874541" quat="0.139377 -0.188381 -0.520925 -0.820807" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.054287 0.0213014 0.001" pos="-0.276277 -0.514729 0.836379" quat="0.331151 -0.130673 -0.182054 -0.916581" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.117572 0.0484543 0.001" pos="-0.0218897 -0.285421 0.72148" quat="0.196276 -0.116796 -0.146011 0.962557" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0682685 0.02437 0.001" pos="0.188622 -0.650817 0.656328" quat="0.924171 0.371067 -0.0364661 0.0829914" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0761625 0.0250722 0.001" pos="-0.0336666 -0.297123 0.712944" quat="0.405921 -0.074883 0.0200262 0.910615" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0897266 0.0389189 0.001" pos="-0.0431899 -0.712221 0.721235" quat="0.299783 0.236708 -0.436033 0.814846" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0795876 0.0312121 0.001" pos="-0.264375 -0.662255 0.824673" quat="0.644432 0.0597527 0.104585 -0.755115" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0406335 0.0157489 0.001" pos="0.0286157 -0.297339 0.659809" quat="0.804181 -0.0357169 0.134049 0.577969" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0560752 0.0186592 0.001" pos="0.0780537 -0.342217 0.804836" quat="0.338292 0.122955 -0.183746 0.914701" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.107518 0.0393827 0.001" pos="-0.0412506 -0.358881 0.777393" quat="0.153251 -0.47007 -0.0430673 -0.868155" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0745359 0.0309427 0.001" pos="-0.299556 -0.599078 0.840296" quat="0.283893 0.0588957 0.15251 -0.944816" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0629214 0.0257613 0.001" pos="0.0671448 -0.613153 0.698928" quat="0.399193 0.189931 -0.449583 0.776174" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0974685 0.0323643 0.001" pos="-0.1884 -0.361532 0.852991" quat="0.84955 -0.0884548 -0.142389 0.500165" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0931438 0.0304168 0.001" pos="-0.0935724 -0.361262 0.686818" quat="0.00330493 -0.0964392 0.290832 -0.951896" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0649102 0.0248877 0.001" pos="-0.0849256 -0.516071 0.865099" quat="0.448876 -0.544502 -0.0297278 -0.707916" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0758477 0.0232484 0.001" pos="0.194222 -0.33298 0.740667" quat="0.885413 -0.332704 -0.0991495 0.309064" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0852827 0.027609 0.001" pos="-0.211538 -0.424101 0.785539" quat="0.362106 -0.171249 -0.0118172 0.916195" material="leaf"/>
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
    <body name="avocado" pos="0.0196437 -0.351875 0.557414" quat="0.996096 0.0399054 -0.0787394 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197923 0.0197923 0.0274867" pos="0 0 -0.00180087" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0182294 0.0182294 0.0269193" pos="0 0 0.00236827" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0272876 0.00173089 -0.00191959 0.0524669" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00173089 -0.00191959 0.0524669 0.00692356 -0.00767835 0.0776462" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00692356 -0.00767835 0.0776462 0.015578 -0.0172763 0.102826" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0313349 -0.0600336 0.582018" xyaxes="-0.999199 0.0400281 0 -0.00336001 -0.083874 0.996471" fovy="69.4"/>
  </worldbody>
</mujoco>
