<mujoco model="hard-v1-125">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.288587" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.288587 0.00575258 -0.459337 0.519477" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00575258 -0.459337 0.519477 0.0171069 -0.467754 0.693354" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0171069 -0.467754 0.693354 0.0245651 -0.417833 0.815209" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0171069 -0.467754 0.693354 0.0318946 -0.410855 0.784522" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0171069 -0.467754 0.693354 0.00515272 -0.492981 0.800004" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00575258 -0.459337 0.519477 0.064994 -0.37615 0.64519" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.064994 -0.37615 0.64519 0.0791799 -0.344782 0.759664" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.064994 -0.37615 0.64519 0.0700328 -0.286283 0.710209" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00575258 -0.459337 0.519477 0.0399247 -0.362545 0.624529" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0399247 -0.362545 0.624529 0.0628868 -0.343606 0.731439" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0399247 -0.362545 0.624529 0.0361562 -0.324202 0.707837" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0399247 -0.362545 0.624529 0.0834987 -0.277879 0.663769" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.288587 -0.0299986 -0.562122 0.434615" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0299986 -0.562122 0.434615 -0.022994 -0.609214 0.536284" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.022994 -0.609214 0.536284 0.00119175 -0.650974 0.605144" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.022994 -0.609214 0.536284 -0.060978 -0.639797 0.597303" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.022994 -0.609214 0.536284 -0.0369005 -0.666299 0.578838" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0299986 -0.562122 0.434615 -0.10559 -0.646214 0.480384" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.10559 -0.646214 0.480384 -0.140753 -0.713374 0.4793" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.10559 -0.646214 0.480384 -0.122184 -0.725056 0.528181" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.10559 -0.646214 0.480384 -0.168838 -0.686743 0.485219" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0299986 -0.562122 0.434615 -0.0345695 -0.600398 0.525055" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0345695 -0.600398 0.525055 -0.0404081 -0.601931 0.585921" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0345695 -0.600398 0.525055 -0.0200545 -0.620554 0.588351" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.288587 0.0758656 -0.541463 0.475745" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0758656 -0.541463 0.475745 0.0753681 -0.540827 0.60271" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0753681 -0.540827 0.60271 0.114811 -0.56558 0.67746" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0753681 -0.540827 0.60271 0.054987 -0.563036 0.68775" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0753681 -0.540827 0.60271 0.0698413 -0.512937 0.682097" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0758656 -0.541463 0.475745 0.0878187 -0.593242 0.590845" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0878187 -0.593242 0.590845 0.120694 -0.59028 0.672327" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0878187 -0.593242 0.590845 0.0785444 -0.60889 0.679461" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0758656 -0.541463 0.475745 0.141838 -0.600755 0.589336" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.141838 -0.600755 0.589336 0.188873 -0.584972 0.66523" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.141838 -0.600755 0.589336 0.230482 -0.640824 0.646542" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.141838 -0.600755 0.589336 0.156983 -0.603454 0.683233" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.0699465 -0.365199 0.685155 0.0686584 -0.363925 0.684966" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0943277 0.0324295 0.001" pos="-0.0433146 -0.584047 0.689675" quat="0.758244 -0.0764762 -0.585111 0.277242" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115176 0.0461667 0.001" pos="-0.0954285 -0.430051 0.858586" quat="0.0949886 -0.178344 -0.298229 -0.932861" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0846712 0.0263986 0.001" pos="0.0515131 -0.5176 0.693328" quat="0.57696 0.135702 -0.15146 0.791051" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.106905 0.0384672 0.001" pos="0.278472 -0.60009 0.692706" quat="0.996802 0.0684283 -0.0378531 0.0164421" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0622106 0.0194619 0.001" pos="0.00851286 -0.623351 0.649547" quat="0.138575 -0.0453113 -0.018642 -0.989139" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.114302 0.0456375 0.001" pos="0.059767 -0.535139 0.733111" quat="0.334783 0.114276 -0.292605 0.888394" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.113798 0.0349566 0.001" pos="0.282914 -0.672934 0.668001" quat="0.848204 0.381607 -0.161181 -0.330072" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121139 0.0411865 0.001" pos="-0.200445 -0.741902 0.361205" quat="0.262699 0.456653 0.228096 -0.818797" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.115045 0.0453142 0.001" pos="-0.162117 -0.663643 0.526864" quat="0.210801 0.0971058 0.451406 -0.861607" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0529198 0.0163789 0.001" pos="0.042413 -0.690935 0.57279" quat="0.905162 -0.0980969 0.220865 -0.349682" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0662495 0.0231651 0.001" pos="0.123531 -0.259996 0.600693" quat="0.846946 -0.284487 0.287099 0.345433" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124195 0.05 0.001" pos="0.0718022 -0.530521 0.867935" quat="0.818986 -0.0751275 -0.321959 -0.469" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0876709 0.0274072 0.001" pos="-0.0711266 -0.549102 0.632663" quat="0.316272 0.416817 0.119692 0.843747" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0829212 0.0293388 0.001" pos="-0.00193875 -0.657917 0.665778" quat="0.280028 0.0173783 -0.161468 -0.946156" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0780251 0.0321156 0.001" pos="0.126528 -0.499858 0.693388" quat="0.719792 -0.11514 -0.258653 0.63383" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.085352 0.0356168 0.001" pos="-0.0260734 -0.73115 0.599542" quat="0.783429 0.19048 -0.198658 -0.557217" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0501338 0.0217052 0.001" pos="0.00220349 -0.60069 0.68155" quat="0.284435 0.117913 -0.216726 -0.926403" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0882279 0.0284323 0.001" pos="0.047581 -0.192445 0.618306" quat="0.561835 -0.101825 0.250231 0.781893" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0959337 0.0399592 0.001" pos="-0.123022 -0.533167 0.579117" quat="0.310811 0.139061 0.123314 0.932122" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.101153 0.0418593 0.001" pos="0.201965 -0.690246 0.699635" quat="0.761772 0.140023 -0.379654 -0.505925" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0963672 0.0430485 0.001" pos="-0.162562 -0.772822 0.422219" quat="0.696084 -0.0152425 0.414409 -0.586088" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0657348 0.0243213 0.001" pos="0.127732 -0.675463 0.697038" quat="0.572475 -0.013293 -0.229151 -0.787138" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0784512 0.0313533 0.001" pos="0.10544 -0.697435 0.686511" quat="0.801242 -0.0184905 -0.0520724 -0.595783" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0750529 0.0311845 0.001" pos="-0.0137427 -0.594378 0.668232" quat="0.530468 0.396572 -0.247521 0.707155" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0458936 0.0195768 0.001" pos="0.0189553 -0.275399 0.685427" quat="0.30074 0.0296476 0.305548 0.902949" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.065055 0.0239748 0.001" pos="-0.122028 -0.680591 0.565405" quat="0.315874 0.13756 0.234905 -0.908911" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109747 0.0341825 0.001" pos="0.0362841 -0.611955 0.747591" quat="0.583986 -0.152071 -0.288752 -0.743274" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0574667 0.0219793 0.001" pos="0.0422831 -0.455136 0.651825" quat="0.543804 0.0545889 0.171747 0.819634" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0569714 0.0210951 0.001" pos="0.149261 -0.533742 0.674297" quat="0.679027 0.136064 -0.0681478 0.718168" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0458761 0.0174887 0.001" pos="-0.176573 -0.688437 0.429688" quat="-0.191605 0.510799 -0.463366 -0.698329" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122514 0.0403854 0.001" pos="0.00393859 -0.165765 0.66048" quat="0.458259 0.02681 0.0778705 0.884995" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0884153 0.0391824 0.001" pos="0.148877 -0.239723 0.594592" quat="0.765046 -0.485994 0.191624 0.376556" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0622865 0.0259121 0.001" pos="0.148006 -0.300558 0.646401" quat="0.961055 0.273319 0.0408585 -0.000508555" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.102441 0.0433481 0.001" pos="-0.0890247 -0.714722 0.630084" quat="0.786114 -0.0784711 -0.603619 -0.10729" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0463717 0.015 0.001" pos="-0.0855858 -0.586506 0.596683" quat="0.402668 0.141837 -0.140612 0.893291" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0889959 0.038995 0.001" pos="0.0297922 -0.700193 0.680834" quat="0.512735 -0.0405433 0.0350596 -0.856872" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.12085 0.0429738 0.001" pos="-0.101675 -0.418306 0.822123" quat="0.28224 0.139657 -0.0617309 0.947114" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.112078 0.0408058 0.001" pos="0.195433 -0.297588 0.756505" quat="0.975389 0.097328 0.00392276 0.197806" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0407321 0.0162919 0.001" pos="0.0587339 -0.472783 0.637709" quat="0.591368 0.163069 0.291786 0.733862" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0770512 0.0303863 0.001" pos="0.00284808 -0.386785 0.766552" quat="0.561432 -0.0622309 -0.49486 -0.66033" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0886126 0.0322399 0.001" pos="0.132203 -0.418215 0.807784" quat="0.875413 0.467511 -0.119779 0.0271828" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0400425 0.0157712 0.001" pos="0.156313 -0.556188 0.642764" quat="0.985153 -0.136289 0.100272 0.0290639" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124613 0.0484252 0.001" pos="0.268468 -0.641436 0.514022" quat="0.921065 0.116551 0.337257 -0.155924" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0744186 0.02873 0.001" pos="-0.0982755 -0.638745 0.627673" quat="0.129528 -0.214093 -0.107044 -0.962252" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0996334 0.0382185 0.001" pos="0.0388059 -0.463603 0.740342" quat="0.650152 -0.0555324 -0.42952 0.624284" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0926019 0.0327664 0.001" pos="0.0917094 -0.207612 0.642798" quat="0.697354 -0.340311 0.12144 0.618981" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0813886 0.025967 0.001" pos="0.153406 -0.326318 0.714001" quat="0.984901 0.136785 0.0157153 0.104938" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.049825 0.017293 0.001" pos="0.0317047 -0.643933 0.559926" quat="0.863539 -0.43935 0.15328 -0.194364" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0844156 0.0277715 0.001" pos="0.211351 -0.5465 0.66334" quat="0.960026 0.252761 0.0937891 0.0752657" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.108058 0.0338307 0.001" pos="0.262104 -0.751325 0.602577" quat="0.79044 0.060736 0.181278 -0.58194" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124344 0.0462052 0.001" pos="-0.109556 -0.407794 0.77529" quat="0.10558 0.152988 0.276434 0.942885" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0690915 0.0218783 0.001" pos="0.0198568 -0.570342 0.77753" quat="0.717138 -0.238039 0.189442 -0.627027" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.077657 0.0261281 0.001" pos="0.198205 -0.629408 0.648296" quat="0.822175 0.525777 -0.0759731 -0.204487" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0770601 0.0280035 0.001" pos="0.0670362 -0.552455 0.759496" quat="0.886288 -0.135207 -0.00949777 -0.442857" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118755 0.0357993 0.001" pos="0.272287 -0.576546 0.756137" quat="0.621044 0.520172 -0.197244 0.552105" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122573 0.0377514 0.001" pos="0.312901 -0.705767 0.557571" quat="0.891597 -0.0678418 0.380612 -0.235771" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107118 0.0411208 0.001" pos="-0.020619 -0.718823 0.599595" quat="0.732575 0.196098 -0.313413 -0.571534" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0628272 0.0200138 0.001" pos="-0.000749699 -0.262118 0.721277" quat="0.206142 0.0683133 -0.144067 0.965445" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0653929 0.0216936 0.001" pos="0.12194 -0.304276 0.694768" quat="0.736794 -0.608023 -0.173931 0.239147" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102416 0.0414247 0.001" pos="0.187751 -0.638495 0.689964" quat="0.937175 -0.274864 -0.107265 -0.186136" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0616044 0.0250126 0.001" pos="0.08918 -0.624819 0.655543" quat="0.81079 -0.0616451 -0.0155394 -0.581874" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0738085 0.0315245 0.001" pos="-0.0868301 -0.590005 0.635529" quat="0.31951 0.169845 -0.510751 0.779872" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0483552 0.0178358 0.001" pos="0.0134329 -0.307221 0.729894" quat="0.381532 0.00937853 -0.386048 0.839829" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0487143 0.0193914 0.001" pos="0.0517596 -0.37132 0.744912" quat="0.709593 0.341737 -0.578692 -0.211682" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0975581 0.0344044 0.001" pos="0.0641238 -0.672632 0.540662" quat="0.914745 -0.270174 0.139419 -0.266101" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103083 0.0327896 0.001" pos="0.131449 -0.272517 0.771544" quat="0.825207 0.148561 -0.530861 0.123087" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0600333 0.0238109 0.001" pos="0.0416927 -0.675219 0.544084" quat="0.879075 0.290193 0.0573659 -0.373796" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.121334 0.0367585 0.001" pos="0.114822 -0.464405 0.801478" quat="0.800041 -0.038347 -0.275327 -0.531656" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.10725 0.0322932 0.001" pos="0.048758 -0.178173 0.60215" quat="0.534833 -0.268077 0.0711587 0.798139" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.101362 0.0320607 0.001" pos="0.254476 -0.661081 0.675586" quat="0.925015 -0.274601 0.0315574 -0.260664" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0836625 0.0274501 0.001" pos="-0.0902549 -0.514732 0.805968" quat="0.114408 -0.0436023 -0.00324128 -0.992471" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.11268 0.0450485 0.001" pos="0.161532 -0.425714 0.686763" quat="0.881949 0.282973 0.0787358 0.368636" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0973478 0.0308196 0.001" pos="0.14361 -0.323344 0.719276" quat="0.920466 -0.355509 -0.162154 -0.00789934" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.055578 0.0171376 0.001" pos="-0.0789442 -0.659879 0.597676" quat="0.449913 -0.156762 0.118452 -0.87119" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0721998 0.0298208 0.001" pos="0.259846 -0.635357 0.659934" quat="0.909918 -0.281072 0.120005 -0.280439" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0662628 0.0264372 0.001" pos="-0.0152584 -0.700955 0.615326" quat="0.823102 -0.268392 -0.0339243 -0.499318" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0971482 0.0435262 0.001" pos="-0.16793 -0.648675 0.564751" quat="-0.0284124 0.14953 -0.433475 -0.888219" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115912 0.0382416 0.001" pos="-0.149708 -0.720912 0.541027" quat="0.194935 0.176484 -0.125256 -0.956642" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0607635 0.0182676 0.001" pos="0.242667 -0.638236 0.66827" quat="0.816092 0.434744 -0.19788 -0.325322" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0623036 0.0274114 0.001" pos="0.187444 -0.535323 0.673321" quat="0.684476 0.504953 0.20969 0.48223" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0512088 0.0208909 0.001" pos="0.0514641 -0.552574 0.695708" quat="0.533936 0.0635474 -0.247825 0.805889" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0999365 0.0406604 0.001" pos="0.169861 -0.373969 0.720831" quat="0.951244 0.28203 -0.0744319 -0.100273" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0599418 0.0215328 0.001" pos="-0.116409 -0.745992 0.522576" quat="0.624765 -0.416928 -0.0168732 -0.659965" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0427783 0.0173003 0.001" pos="-0.0570246 -0.548374 0.599848" quat="0.596265 -0.0259444 -0.235492 0.767032" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.107823 0.036426 0.001" pos="0.114215 -0.228039 0.562637" quat="0.81558 -0.0603442 0.428001 0.384712" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0988442 0.0393964 0.001" pos="0.276853 -0.550709 0.608189" quat="0.969927 -0.0398687 0.157784 0.180985" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0544261 0.0228274 0.001" pos="0.150191 -0.652367 0.68208" quat="0.842359 0.0535059 -0.116626 -0.523419" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.065301 0.0234132 0.001" pos="-0.137792 -0.738608 0.446689" quat="0.545229 0.450925 -0.156867 -0.689047" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0895045 0.0328849 0.001" pos="0.00874594 -0.212427 0.668853" quat="0.454471 0.0151655 0.460814 0.762153" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0674052 0.0211616 0.001" pos="0.014413 -0.375804 0.80008" quat="0.229232 -0.233397 -0.114759 -0.937981" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109805 0.0339789 0.001" pos="0.144213 -0.643917 0.686885" quat="0.889945 -0.186669 -0.0530731 -0.412717" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.108278 0.0444378 0.001" pos="0.11773 -0.480504 0.847142" quat="0.845918 -0.489901 -0.20211 -0.0597597" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0927626 0.0296515 0.001" pos="0.0261168 -0.60702 0.708807" quat="0.162728 -0.308064 -0.243602 -0.905137" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0916859 0.0302069 0.001" pos="0.0702907 -0.417319 0.823588" quat="0.840251 -0.289062 -0.384376 0.250352" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0756773 0.0316502 0.001" pos="0.0851188 -0.648072 0.696875" quat="0.804137 -0.139687 0.0375855 -0.576575" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0851473 0.0372954 0.001" pos="0.156697 -0.68121 0.677982" quat="0.739312 0.390596 -0.333351 -0.43558" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0842505 0.0307537 0.001" pos="-0.0472597 -0.723312 0.552575" quat="0.661326 -0.205178 0.323078 -0.645112" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117097 0.05 0.001" pos="0.0100979 -0.775155 0.563731" quat="0.733262 -0.00219958 0.200324 -0.649764" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0694635 0.0297856 0.001" pos="-0.045087 -0.388151 0.766884" quat="0.325201 -0.0402054 -0.22325 0.918034" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.119474 0.0493655 0.001" pos="0.0801287 -0.702513 0.734308" quat="0.589945 0.0336907 -0.429634 -0.682821" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0693692 0.0221634 0.001" pos="-0.00441538 -0.55058 0.659402" quat="0.18269 -0.0808538 -0.453172 -0.868747" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0988594 0.0383773 0.001" pos="0.104013 -0.199295 0.645076" quat="0.797629 0.114058 0.418518 0.419072" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0719026 0.0264574 0.001" pos="0.148507 -0.293107 0.724312" quat="0.943102 0.263475 -0.147902 0.138796" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0472918 0.0208944 0.001" pos="0.161059 -0.616031 0.7095" quat="0.410215 -0.357572 -0.242408 -0.803184" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.108146 0.0464221 0.001" pos="0.0538475 -0.451877 0.804151" quat="0.588709 -0.248531 -0.141143 -0.75613" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0788294 0.0347566 0.001" pos="-0.105676 -0.622608 0.617119" quat="0.025385 -0.25167 0.0577998 -0.965752" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.077162 0.0326719 0.001" pos="0.117189 -0.406479 0.760289" quat="0.977507 -0.175773 -0.0348331 0.111224" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.101094 0.0418142 0.001" pos="0.262943 -0.567177 0.719235" quat="0.838563 0.0161467 -0.415557 0.351944" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.102678 0.0404417 0.001" pos="0.000306361 -0.708277 0.604927" quat="0.7694 0.276562 -0.334721 -0.468507" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0912474 0.036443 0.001" pos="-0.0964544 -0.779411 0.414505" quat="0.818351 0.139447 0.292451 -0.474689" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0625283 0.0197909 0.001" pos="0.109398 -0.614378 0.685262" quat="0.904651 -0.00653842 -0.129111 -0.406071" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.11688 0.0404924 0.001" pos="0.259718 -0.719775 0.554084" quat="0.833334 0.171747 0.236349 -0.469252" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.116513 0.039076 0.001" pos="-0.0330511 -0.472112 0.699426" quat="0.367446 0.0875042 -0.160427 0.911916" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.113889 0.043405 0.001" pos="-0.0342107 -0.612549 0.786151" quat="0.581673 0.0628778 -0.0716192 -0.80782" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0951193 0.0381124 0.001" pos="-0.0469279 -0.586866 0.669456" quat="0.4593 0.33748 -0.362659 0.737312" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0722529 0.0245415 0.001" pos="0.191547 -0.526135 0.683579" quat="0.834261 -0.134792 -0.201933 0.495037" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0544547 0.0227235 0.001" pos="0.0785929 -0.450551 0.840437" quat="0.893133 0.306006 -0.296395 -0.144305" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.102313 0.0387969 0.001" pos="0.185174 -0.301316 0.698695" quat="0.790678 0.583603 -0.168077 0.0773692" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.123483 0.04074 0.001" pos="0.194922 -0.554994 0.722033" quat="0.950973 -0.0994176 -0.23913 0.169063" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.105268 0.0463164 0.001" pos="0.129511 -0.468521 0.812662" quat="0.954636 -0.191054 -0.152143 -0.170354" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.108071 0.043454 0.001" pos="0.12225 -0.196115 0.644715" quat="0.843857 -0.00693801 0.311728 0.436672" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.100376 0.0352802 0.001" pos="0.140548 -0.514199 0.681069" quat="0.863215 -0.0222668 -0.274317 0.423218" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0687589 0.0272456 0.001" pos="-0.0412826 -0.587038 0.651922" quat="0.749019 -0.0112371 -0.561567 0.351407" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0959434 0.0403453 0.001" pos="0.13098 -0.409498 0.806395" quat="0.986057 0.120001 -0.0661227 0.0944435" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0531419 0.0217016 0.001" pos="-0.170262 -0.739992 0.518673" quat="0.651732 -0.084285 -0.293634 -0.694205" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0644212 0.0258985 0.001" pos="0.0777094 -0.414296 0.794155" quat="0.52971 -0.464642 0.116566 -0.699948" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0904598 0.0347524 0.001" pos="0.250632 -0.532318 0.602275" quat="0.939131 -0.0659998 0.135456 0.308753" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.110221 0.0365767 0.001" pos="-0.0950495 -0.402233 0.803044" quat="0.144888 0.10819 -0.0969053 0.97873" material="leaf"/>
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
    <body name="avocado" pos="0.0442354 -0.345978 0.575863" quat="0.997625 0.0292737 0.0623488 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192305 0.0192305 0.03174" pos="0 0 -0.00278235" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172401 0.0172401 0.0308633" pos="0 0 0.00365898" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0325223 0.00117723 -0.00127267 0.0590661" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00117723 -0.00127267 0.0590661 0.00470893 -0.00509068 0.0856098" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00470893 -0.00509068 0.0856098 0.0105951 -0.011454 0.112154" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0928881 0.0470547 0.601073" xyaxes="-0.992425 0.12285 0 -0.0078044 -0.0630466 0.99798" fovy="69.4"/>
  </worldbody>
</mujoco>
