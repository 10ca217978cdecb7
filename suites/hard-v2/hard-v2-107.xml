<mujoco model="hard-v2-107">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250079" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250079 0.0447142 -0.459845 0.505115" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0447142 -0.459845 0.505115 0.145035 -0.461689 0.669955" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.145035 -0.461689 0.669955 0.249259 -0.4651 0.741092" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.145035 -0.461689 0.669955 0.199461 -0.503125 0.777597" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0447142 -0.459845 0.505115 0.0754804 -0.342693 0.640841" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.250079 -0.0322255 -0.504148 0.413869" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.0322255 -0.504148 0.413869 -0.114687 -0.517265 0.503974" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.114687 -0.517265 0.503974 -0.16431 -0.461917 0.560346" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.114687 -0.517265 0.503974 -0.185664 -0.476834 0.539859" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.114687 -0.517265 0.503974 -0.186628 -0.512829 0.525638" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0322255 -0.504148 0.413869 -0.0840691 -0.44653 0.488832" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0840691 -0.44653 0.488832 -0.131372 -0.388443 0.505423" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0840691 -0.44653 0.488832 -0.0923463 -0.415066 0.544972" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0322255 -0.504148 0.413869 -0.00289659 -0.513308 0.52605" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.00289659 -0.513308 0.52605 0.0253071 -0.467479 0.598092" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.00289659 -0.513308 0.52605 0.009338 -0.452677 0.59287" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.00289659 -0.513308 0.52605 0.056645 -0.52225 0.595689" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.250079 -0.0272264 -0.630058 0.506755" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0272264 -0.630058 0.506755 -0.127987 -0.642582 0.675169" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.127987 -0.642582 0.675169 -0.209884 -0.704981 0.770717" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.127987 -0.642582 0.675169 -0.135869 -0.68268 0.8014" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0272264 -0.630058 0.506755 -0.113262 -0.712406 0.648334" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.113262 -0.712406 0.648334 -0.119588 -0.790243 0.74556" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.113262 -0.712406 0.648334 -0.209976 -0.766562 0.706969" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.250079 0.132059 -0.613081 0.467712" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.132059 -0.613081 0.467712 0.24337 -0.590604 0.650107" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.24337 -0.590604 0.650107 0.272965 -0.550917 0.775815" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.24337 -0.590604 0.650107 0.331402 -0.515302 0.76929" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.132059 -0.613081 0.467712 0.231902 -0.575034 0.618878" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.231902 -0.575034 0.618878 0.252525 -0.568822 0.742168" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.231902 -0.575034 0.618878 0.312645 -0.519649 0.683935" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.231902 -0.575034 0.618878 0.336251 -0.594147 0.711646" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.25664 -0.572808 0.706475 0.0573724 -0.404624 0.700291" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.103972 0.0318087 0.001" pos="0.316554 -0.495639 0.757915" quat="0.919717 -0.382395 0.0645556 0.0610505" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119862 0.0492329 0.001" pos="0.0785185 -0.509584 0.68813" quat="0.857951 -0.161759 -0.394208 -0.286974" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0408825 0.015 0.001" pos="0.296073 -0.535935 0.73929" quat="0.840332 0.44048 0.110731 0.295902" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.100211 0.0366885 0.001" pos="-0.223729 -0.839426 0.742504" quat="0.217878 -0.0239284 0.166456 -0.961379" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0931185 0.0301577 0.001" pos="0.105026 -0.410186 0.572661" quat="0.930723 -0.282283 0.0099048 0.23232" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0872864 0.0380091 0.001" pos="-0.277201 -0.639465 0.811196" quat="0.413297 -0.0111844 -0.499358 0.761382" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.103414 0.0447586 0.001" pos="0.286835 -0.451314 0.715004" quat="0.645881 -0.435934 -0.295367 0.552773" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0515842 0.0174725 0.001" pos="-0.206461 -0.820666 0.675635" quat="0.645842 -0.0920163 0.364366 -0.664574" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.110658 0.0377719 0.001" pos="0.429659 -0.491036 0.701705" quat="0.902231 -0.34493 0.156047 0.206523" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0449961 0.018384 0.001" pos="-0.184882 -0.781082 0.749831" quat="0.604955 -0.433206 -0.330513 -0.580623" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0438635 0.0162477 0.001" pos="0.271956 -0.492136 0.772851" quat="0.68086 -0.166903 -0.134702 0.700306" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.111669 0.0443086 0.001" pos="0.38938 -0.417735 0.713038" quat="0.847917 -0.0994633 0.205758 0.478338" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0880549 0.0355294 0.001" pos="0.134468 -0.268404 0.600567" quat="0.883294 -0.0773684 0.184068 0.424176" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0773277 0.0326824 0.001" pos="-0.113843 -0.405442 0.613147" quat="0.876378 -0.072599 -0.35277 0.319757" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109812 0.0347628 0.001" pos="-0.196136 -0.88556 0.695236" quat="0.661568 -0.278391 0.298795 -0.628926" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.106137 0.0337293 0.001" pos="-0.0883557 -0.586954 0.848588" quat="0.707302 0.436544 -0.0530656 0.553478" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0977082 0.0406085 0.001" pos="-0.212978 -0.731625 0.746843" quat="-0.0012827 0.26468 0.259675 0.928715" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0888858 0.0299813 0.001" pos="-0.222129 -0.47386 0.443255" quat="0.232972 -0.401687 0.0290464 0.885171" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0990263 0.0353075 0.001" pos="0.297415 -0.455933 0.721569" quat="0.701409 0.397285 0.351019 0.47642" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0561721 0.022148 0.001" pos="0.315582 -0.494745 0.76612" quat="0.876114 -0.178376 -0.0134149 0.447689" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.101895 0.0329906 0.001" pos="-0.094705 -0.423059 0.631218" quat="0.0657199 0.233347 0.371123 0.89638" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0588042 0.0177279 0.001" pos="-0.16081 -0.454078 0.500099" quat="0.0920805 -0.0648058 -0.00559837 -0.993625" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0699334 0.0225335 0.001" pos="-0.0363868 -0.413959 0.621397" quat="0.359916 0.0852642 -0.164566 0.91439" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0991486 0.044491 0.001" pos="-0.198403 -0.441483 0.545684" quat="0.0329368 -0.129219 0.125336 -0.983112" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0692763 0.027266 0.001" pos="0.313398 -0.620678 0.788303" quat="0.420811 -0.432821 -0.338228 -0.721933" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0694449 0.0292948 0.001" pos="0.268832 -0.391815 0.778201" quat="0.563572 0.546148 0.18373 0.591906" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.040954 0.0150391 0.001" pos="-0.188456 -0.533301 0.525842" quat="0.302496 -0.0790165 0.0314283 -0.94935" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.12025 0.0486052 0.001" pos="-0.170845 -0.502996 0.596594" quat="0.423875 -0.123967 -0.461447 -0.769434" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.105345 0.0374637 0.001" pos="0.36743 -0.61719 0.748025" quat="0.969965 0.0535183 -0.116663 -0.206624" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0411685 0.0154027 0.001" pos="0.298441 -0.566139 0.778592" quat="0.613664 0.314897 -0.723996 0.00925067" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.106773 0.0375074 0.001" pos="-0.0177697 -0.683858 0.792552" quat="0.984665 0.0620459 -0.153615 -0.0546534" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0956341 0.0323624 0.001" pos="-0.206158 -0.560044 0.610034" quat="0.425309 -0.356522 -0.330241 -0.763509" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0497126 0.0201714 0.001" pos="-0.210192 -0.711162 0.689835" quat="0.0719145 0.420754 -0.563818 -0.707039" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0552674 0.0240926 0.001" pos="-0.132677 -0.613237 0.805053" quat="0.533907 0.470818 0.0863585 0.697005" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.103011 0.0313807 0.001" pos="-0.196931 -0.451355 0.608619" quat="0.369511 0.444849 -0.0725748 0.812591" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0833225 0.0352445 0.001" pos="0.304122 -0.646197 0.6974" quat="0.893864 0.128211 -0.157402 -0.399742" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0746717 0.0312188 0.001" pos="0.283582 -0.644845 0.754902" quat="0.745724 -0.298839 -0.099403 -0.58712" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0709481 0.0311194 0.001" pos="-0.200836 -0.808837 0.745123" quat="0.131532 -0.0830887 0.255719 -0.954151" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0834435 0.0255275 0.001" pos="-0.225022 -0.400686 0.477659" quat="0.0714283 0.138722 0.0594144 -0.985964" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117681 0.0428064 0.001" pos="0.0423702 -0.238432 0.57394" quat="0.62115 -0.0703105 0.210401 0.751639" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0472807 0.0182091 0.001" pos="0.334022 -0.540807 0.732903" quat="0.771109 -0.055751 -0.390723 0.499619" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.058919 0.0245519 0.001" pos="0.373842 -0.543583 0.710361" quat="0.989302 0.0365442 0.137655 -0.0315896" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0540238 0.0164537 0.001" pos="0.265202 -0.501945 0.753614" quat="0.769288 -0.00514381 -0.111988 0.62899" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0585921 0.0195142 0.001" pos="0.322753 -0.539985 0.753936" quat="0.644437 -0.391627 -0.443815 -0.484104" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0616009 0.0254027 0.001" pos="0.104656 -0.382831 0.694404" quat="0.553331 -0.629557 -0.123759 -0.531193" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0947663 0.0405415 0.001" pos="0.220636 -0.374967 0.771611" quat="0.715421 0.263922 -0.16575 0.625336" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0488679 0.0213845 0.001" pos="0.0160201 -0.510183 0.615145" quat="0.75323 -0.185509 -0.493141 -0.393755" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.100913 0.0338817 0.001" pos="-0.140626 -0.46382 0.673797" quat="0.762641 0.143327 -0.621757 0.106085" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100812 0.0370001 0.001" pos="0.265594 -0.471781 0.85407" quat="0.140713 0.442815 0.146834 0.873244" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0737477 0.0293781 0.001" pos="0.241806 -0.468626 0.829455" quat="0.541898 -0.405407 -0.571437 -0.464168" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.068524 0.0294265 0.001" pos="-0.217301 -0.613774 0.702839" quat="0.256063 0.0715775 0.101113 0.958689" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0575736 0.024823 0.001" pos="-0.21138 -0.775865 0.755428" quat="0.698905 0.0252117 0.124345 -0.703871" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0968228 0.031935 0.001" pos="0.265389 -0.444768 0.820437" quat="0.464871 0.0795347 -0.409608 0.780891" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0505709 0.0178627 0.001" pos="0.244571 -0.493206 0.657475" quat="0.576988 -0.197536 -0.425292 0.668723" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0903218 0.0320308 0.001" pos="-0.237976 -0.439325 0.494454" quat="0.0616178 -0.31592 -0.33132 0.886919" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.10621 0.0363091 0.001" pos="0.0786985 -0.406313 0.736881" quat="0.72427 -0.0315509 -0.607713 -0.324225" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0584523 0.025522 0.001" pos="-0.249942 -0.754481 0.734106" quat="0.318012 0.355227 -0.177904 -0.860832" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0590564 0.0241844 0.001" pos="0.136282 -0.45746 0.784201" quat="0.223431 0.450337 -0.0467301 0.863187" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0683984 0.0221527 0.001" pos="0.272625 -0.646816 0.763809" quat="0.778171 0.122288 -0.254868 -0.560837" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0460353 0.0202229 0.001" pos="0.133921 -0.346428 0.658046" quat="0.989181 -0.016384 -0.141929 -0.0332899" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0774289 0.0317774 0.001" pos="-0.194583 -0.496119 0.619792" quat="0.151775 -0.582392 -0.114422 -0.790374" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.108834 0.0394138 0.001" pos="-0.0549219 -0.883267 0.702698" quat="0.831748 -0.258494 0.286386 -0.399197" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0823232 0.0326298 0.001" pos="-0.272694 -0.798559 0.639779" quat="0.116588 0.405206 -0.148288 -0.894553" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0748129 0.0281086 0.001" pos="-0.166095 -0.767412 0.818164" quat="0.862412 0.00530318 -0.308752 -0.40111" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103846 0.042851 0.001" pos="0.332534 -0.702732 0.683688" quat="0.792564 -0.00634505 -0.00804838 -0.609703" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.090065 0.0303333 0.001" pos="-0.0106455 -0.284077 0.65445" quat="0.297362 0.0413016 -0.0858385 0.950001" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.102715 0.0455147 0.001" pos="-0.0921894 -0.390275 0.608799" quat="0.831764 -0.286092 -0.387137 0.276485" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0408848 0.015 0.001" pos="-0.0804146 -0.679753 0.746309" quat="0.97795 -0.0451572 -0.105728 -0.174344" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.068489 0.0219773 0.001" pos="-0.112605 -0.338909 0.519525" quat="0.611906 0.0444755 0.277666 0.739253" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103911 0.0330502 0.001" pos="-0.00138227 -0.516436 0.694999" quat="0.101788 0.523326 -0.124155 0.836872" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116511 0.036601 0.001" pos="-0.13972 -0.781191 0.690145" quat="0.660975 0.156124 -0.115103 -0.724906" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0717609 0.0270059 0.001" pos="0.0703255 -0.519335 0.651119" quat="0.86777 0.0800893 -0.380696 -0.309243" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0829052 0.02842 0.001" pos="-0.17343 -0.776608 0.592172" quat="0.417723 0.288845 0.202245 -0.837361" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0802142 0.0318263 0.001" pos="0.243476 -0.377269 0.738493" quat="0.754954 0.313688 0.075631 0.570899" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.116179 0.045912 0.001" pos="-0.206509 -0.769957 0.831605" quat="0.538656 -0.429999 -0.533845 -0.489857" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0857409 0.0385808 0.001" pos="-0.0147305 -0.314648 0.623651" quat="0.282092 0.0896005 0.0526957 0.953739" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110659 0.0447904 0.001" pos="-0.190295 -0.468912 0.598288" quat="0.259185 -0.199629 -0.190036 -0.925666" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102291 0.0421496 0.001" pos="0.113731 -0.40102 0.559087" quat="0.891118 -0.28784 0.0759752 0.342469" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0536311 0.0162238 0.001" pos="0.328453 -0.563192 0.772401" quat="0.601138 0.286043 -0.454817 0.591569" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0503008 0.0156492 0.001" pos="0.372377 -0.612284 0.663722" quat="0.945007 0.0345557 0.271087 -0.179664" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.10938 0.036562 0.001" pos="-0.143382 -0.372238 0.548115" quat="0.741917 -0.000327212 -0.126482 0.658454" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0851279 0.0382836 0.001" pos="-0.250299 -0.453062 0.467176" quat="0.154202 -0.39174 0.0534028 0.905489" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0524586 0.0185783 0.001" pos="0.0107701 -0.353881 0.640934" quat="0.117058 0.243159 0.0169857 0.962747" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0527002 0.0223883 0.001" pos="0.033669 -0.351734 0.693314" quat="0.0301834 -0.436223 0.0911679 -0.894699" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0620998 0.0245381 0.001" pos="0.293914 -0.523532 0.717939" quat="0.880688 -0.118249 0.224218 -0.400165" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106257 0.0462908 0.001" pos="-0.241983 -0.54346 0.556938" quat="0.160226 -0.183605 0.293707 -0.924312" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0516154 0.0155968 0.001" pos="0.3294 -0.582615 0.791319" quat="0.82489 -0.493454 0.0215728 -0.274944" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0938419 0.0293757 0.001" pos="0.246667 -0.597266 0.750106" quat="0.843842 -0.0691934 0.190403 -0.496881" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0789369 0.0265214 0.001" pos="0.134134 -0.514307 0.547643" quat="0.976 -0.0253555 0.212061 0.0425553" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0888102 0.0276173 0.001" pos="-0.227372 -0.419819 0.514564" quat="0.482495 0.229543 0.441944 0.720551" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0711571 0.0307653 0.001" pos="-0.186345 -0.506058 0.441722" quat="0.0546204 -0.444768 -0.0203013 0.893748" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0545825 0.0181361 0.001" pos="0.0797936 -0.495294 0.559657" quat="0.936659 0.349378 -0.00799217 -0.0232705" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0435779 0.0155772 0.001" pos="-0.0456267 -0.456772 0.552092" quat="0.31258 0.00172802 -0.0495844 0.948595" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0880676 0.0328138 0.001" pos="0.0130655 -0.264963 0.620899" quat="0.448848 0.00887571 0.19025 0.873076" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0854934 0.036638 0.001" pos="0.165966 -0.302205 0.624349" quat="0.974226 -0.0330566 0.0771233 0.209389" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0914955 0.0401199 0.001" pos="0.0478616 -0.39461 0.527941" quat="0.571588 -0.580551 -0.225107 0.534392" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.107083 0.0438297 0.001" pos="0.257166 -0.569212 0.833898" quat="0.0374293 -0.585906 0.108456 -0.802216" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107859 0.0409204 0.001" pos="-0.253972 -0.706344 0.807413" quat="0.10963 -0.0686506 0.0140671 -0.991499" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0927402 0.0410113 0.001" pos="0.214797 -0.66185 0.781289" quat="0.560447 -0.103971 -0.175015 -0.802782" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116353 0.0444221 0.001" pos="0.0116691 -0.636002 0.612488" quat="0.65991 0.132565 -0.436985 -0.596649" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0858324 0.0284857 0.001" pos="0.256188 -0.665652 0.759431" quat="0.726025 0.0363285 -0.234763 -0.645333" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.052206 0.021198 0.001" pos="-0.0522942 -0.439368 0.60094" quat="0.216688 0.103771 -0.235816 0.941631" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0573894 0.024611 0.001" pos="0.193681 -0.452745 0.829256" quat="0.45933 0.499094 0.0212581 0.734485" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.114549 0.05 0.001" pos="0.393702 -0.584746 0.768285" quat="0.953549 0.276895 -0.0829583 -0.084797" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0694917 0.0304473 0.001" pos="0.326291 -0.477682 0.683276" quat="0.760662 -0.335245 0.0307758 0.555028" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.076025 0.0327138 0.001" pos="0.289714 -0.383653 0.745002" quat="0.802665 -0.279195 -0.196824 0.488916" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0632382 0.0242012 0.001" pos="0.280324 -0.639191 0.731326" quat="0.774943 -0.327886 0.0810264 -0.534219" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0821942 0.0329645 0.001" pos="0.332502 -0.534707 0.69059" quat="0.979582 -0.0399914 -0.0406232 0.192796" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0717597 0.0288997 0.001" pos="-0.0568688 -0.711463 0.803936" quat="0.866316 -0.44652 -0.00131771 -0.223863" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.100521 -0.341821 0.3" quat="0.957408 0 0 -0.288739" material="board"/>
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
    <body name="avocado" pos="0.00947924 -0.381821 0.579468" quat="0.990056 0.0841739 0.112708 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197488 0.0197488 0.0286977" pos="0 0 -0.00680087" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148898 0.0148898 0.0265549" pos="0 0 0.0089436" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0334986 0.00214212 -0.000159193 0.0658425" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00214212 -0.000159193 0.0658425 0.00856848 -0.000636774 0.0981864" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00856848 -0.000636774 0.0981864 0.0192791 -0.00143274 0.13053" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0377626 -0.0140382 0.569442" xyaxes="-0.992979 -0.118294 0 -0.00193579 0.0162493 0.999866" fovy="69.4"/>
  </worldbody>
</mujoco>
