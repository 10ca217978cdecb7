<mujoco model="hard-v2-211">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.364626" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.364626 -0.099805 -0.496921 0.637656" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.099805 -0.496921 0.637656 -0.121708 -0.469385 0.828083" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.121708 -0.469385 0.828083 -0.180807 -0.467278 0.961133" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.121708 -0.469385 0.828083 -0.203986 -0.461214 0.94993" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.099805 -0.496921 0.637656 -0.213151 -0.528846 0.807721" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.213151 -0.528846 0.807721 -0.309949 -0.559796 0.893244" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.213151 -0.528846 0.807721 -0.264063 -0.582521 0.942984" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.364626 -0.0977156 -0.647305 0.570566" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0977156 -0.647305 0.570566 -0.225012 -0.681019 0.735768" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.225012 -0.681019 0.735768 -0.290723 -0.758752 0.868091" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.225012 -0.681019 0.735768 -0.277806 -0.716405 0.881283" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.225012 -0.681019 0.735768 -0.290217 -0.757143 0.847257" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0977156 -0.647305 0.570566 -0.197152 -0.652749 0.731739" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.197152 -0.652749 0.731739 -0.250052 -0.597576 0.826588" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.197152 -0.652749 0.731739 -0.267284 -0.59584 0.840529" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0977156 -0.647305 0.570566 -0.216562 -0.670388 0.70444" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.216562 -0.670388 0.70444 -0.28329 -0.746013 0.774831" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.216562 -0.670388 0.70444 -0.328266 -0.648035 0.780922" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.364626 0.0854748 -0.587966 0.510972" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0854748 -0.587966 0.510972 0.202195 -0.592215 0.577955" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.202195 -0.592215 0.577955 0.282276 -0.631173 0.599319" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.202195 -0.592215 0.577955 0.283481 -0.603024 0.589885" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.202195 -0.592215 0.577955 0.298888 -0.566576 0.597838" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0854748 -0.587966 0.510972 0.201694 -0.606926 0.542572" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.201694 -0.606926 0.542572 0.294134 -0.601619 0.543534" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.201694 -0.606926 0.542572 0.25237 -0.601789 0.595316" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.364626 0.0796592 -0.485272 0.543783" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0796592 -0.485272 0.543783 0.118355 -0.401755 0.642738" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.118355 -0.401755 0.642738 0.19533 -0.364362 0.704196" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.118355 -0.401755 0.642738 0.119002 -0.338305 0.693977" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.118355 -0.401755 0.642738 0.193748 -0.366331 0.708668" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0796592 -0.485272 0.543783 0.142076 -0.378727 0.618451" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.142076 -0.378727 0.618451 0.197365 -0.30712 0.629938" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.142076 -0.378727 0.618451 0.144078 -0.304558 0.673276" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.142076 -0.378727 0.618451 0.21728 -0.313555 0.636563" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0796592 -0.485272 0.543783 0.155024 -0.398002 0.641494" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.155024 -0.398002 0.641494 0.181026 -0.307859 0.675369" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.155024 -0.398002 0.641494 0.169771 -0.353487 0.721325" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.155024 -0.398002 0.641494 0.177528 -0.351724 0.738911" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.364626 0.00963242 -0.475738 0.530389" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.00963242 -0.475738 0.530389 0.0511403 -0.426099 0.620479" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.0511403 -0.426099 0.620479 0.0726609 -0.40999 0.694638" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.0511403 -0.426099 0.620479 0.0739879 -0.408689 0.693368" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.00963242 -0.475738 0.530389 0.045932 -0.391939 0.593623" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.045932 -0.391939 0.593623 0.0906402 -0.353783 0.628094" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.045932 -0.391939 0.593623 0.0684696 -0.315405 0.615076" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0732755 -0.409232 0.691095 0.028743 -0.349642 0.690821" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0965588 0.0377041 0.001" pos="0.338977 -0.566947 0.44745" quat="0.825902 -0.137374 0.476932 0.267488" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122691 0.0427148 0.001" pos="-0.314011 -0.552132 0.874914" quat="0.561062 0.467955 -0.0632458 0.679873" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0940952 0.0351365 0.001" pos="0.314079 -0.528456 0.636963" quat="0.809954 -0.379552 -0.394219 0.210964" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114832 0.0383878 0.001" pos="-0.258635 -0.827157 0.80502" quat="0.678712 0.0728475 -0.083269 -0.726023" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0520692 0.0183247 0.001" pos="-0.233198 -0.520116 0.946191" quat="0.528286 0.570066 -0.000125163 0.629236" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0859725 0.0342707 0.001" pos="0.154151 -0.318566 0.753143" quat="0.505269 0.417587 -0.389107 0.64724" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.091192 0.0327145 0.001" pos="-0.299502 -0.429894 0.91569" quat="0.0774189 -0.210409 -0.368996 0.901985" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0830319 0.034775 0.001" pos="0.238965 -0.291591 0.655463" quat="0.815034 0.246024 0.40383 0.334834" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0531973 0.0222862 0.001" pos="0.0793008 -0.470665 0.714823" quat="0.594904 -0.458518 0.10306 -0.652096" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.116939 0.0376599 0.001" pos="-0.282869 -0.884751 0.814545" quat="0.712463 0.142275 0.0369814 -0.686139" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0947607 0.0378472 0.001" pos="0.17689 -0.433209 0.80881" quat="0.54955 -0.450296 -0.0658192 -0.700639" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0963744 0.0289857 0.001" pos="-0.172673 -0.623419 0.982708" quat="0.928033 -0.163096 -0.210643 -0.260354" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0967327 0.0330377 0.001" pos="0.305115 -0.677462 0.520566" quat="0.840435 -0.00998197 0.354815 -0.409482" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.105603 0.0448061 0.001" pos="0.307396 -0.676856 0.661609" quat="0.701137 -0.475411 -0.0942945 -0.522973" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0712841 0.023539 0.001" pos="-0.241011 -0.52815 0.781323" quat="0.68809 -0.0158501 0.159905 0.70761" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0835745 0.0278987 0.001" pos="0.252083 -0.306684 0.65617" quat="0.892085 0.00899211 0.301884 0.336108" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0954664 0.037025 0.001" pos="0.375375 -0.637325 0.561133" quat="0.918404 0.0522653 0.160533 -0.357815" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0665203 0.0216299 0.001" pos="-0.351326 -0.725918 0.804984" quat="0.0370917 -0.0664283 -0.244922 0.966553" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.113188 0.04842 0.001" pos="0.110916 -0.305592 0.756652" quat="0.309215 0.437601 -0.0928958 0.839203" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.102657 0.0381194 0.001" pos="-0.371591 -0.775444 0.849509" quat="0.246135 0.151037 -0.224599 -0.930677" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.05609 0.0225875 0.001" pos="0.281464 -0.685882 0.56139" quat="0.741802 0.186161 0.171152 -0.621112" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0806796 0.0287108 0.001" pos="0.144677 -0.292028 0.708136" quat="0.492337 0.41402 0.270884 0.71611" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.117941 0.0455643 0.001" pos="-0.33425 -0.703259 0.830986" quat="0.367811 0.000319389 -0.37911 -0.849112" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113393 0.0475836 0.001" pos="0.206795 -0.241391 0.676563" quat="0.755464 0.282607 0.360163 0.468711" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106777 0.0338619 0.001" pos="0.15245 -0.281822 0.781606" quat="0.423714 0.413731 0.0373433 0.804921" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.108779 0.0486334 0.001" pos="0.212957 -0.684579 0.664635" quat="0.543271 -0.367706 -0.193167 -0.729613" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116023 0.0389975 0.001" pos="-0.3348 -0.60287 0.852013" quat="0.436678 0.0668272 -0.160478 0.882663" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0867358 0.0299586 0.001" pos="0.186126 -0.237285 0.675293" quat="0.592467 0.283808 0.00544861 0.753927" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.114626 0.0456705 0.001" pos="-0.256278 -0.576801 0.95458" quat="0.5159 0.0950609 -0.251001 -0.813517" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.116051 0.0496229 0.001" pos="-0.279037 -0.364283 0.914407" quat="0.365669 -0.210084 -0.27142 0.865148" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0913574 0.0291256 0.001" pos="0.26875 -0.345966 0.695932" quat="0.972797 -0.205679 -0.0287838 0.102638" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0792476 0.0321344 0.001" pos="-0.383552 -0.503174 0.877145" quat="0.295616 -0.148777 -0.177525 0.926802" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0675474 0.0204728 0.001" pos="0.205373 -0.272735 0.636334" quat="0.874087 0.331779 0.259136 0.242369" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0957358 0.029735 0.001" pos="0.303467 -0.331319 0.703784" quat="0.81605 -0.472457 -0.235947 -0.234893" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0607636 0.0210105 0.001" pos="0.342968 -0.589818 0.542579" quat="0.834942 0.342472 0.307041 -0.302176" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0826712 0.0265766 0.001" pos="-0.157348 -0.557147 0.973147" quat="0.749193 -0.038948 -0.221835 -0.622882" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0737087 0.0249682 0.001" pos="-0.213483 -0.772617 0.883211" quat="0.860402 0.249725 -0.299689 -0.327922" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0882995 0.0272904 0.001" pos="-0.380231 -0.74504 0.807826" quat="0.0260545 0.0943805 0.212243 -0.972299" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.100945 0.033369 0.001" pos="-0.338542 -0.855356 0.82538" quat="0.460321 0.286167 -0.117198 -0.832153" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0711493 0.0240403 0.001" pos="-0.192135 -0.541664 0.84603" quat="0.708129 0.549644 0.0942885 0.433075" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0975616 0.0332475 0.001" pos="-0.21825 -0.804704 0.743247" quat="0.762583 -0.018394 0.108685 -0.637429" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0451199 0.0199996 0.001" pos="-0.275074 -0.645298 0.865774" quat="0.539597 -0.259734 -0.241784 -0.763488" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109205 0.0444461 0.001" pos="0.231475 -0.698899 0.657391" quat="0.687386 0.101768 -0.535937 -0.479495" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0713272 0.0307848 0.001" pos="0.198684 -0.231781 0.623671" quat="0.635816 -0.0481427 0.0538421 0.768454" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0583397 0.0258905 0.001" pos="-0.19015 -0.737612 0.799406" quat="0.82844 -0.372508 -0.0460023 -0.415702" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0829399 0.0276451 0.001" pos="-0.200118 -0.787731 0.765017" quat="0.8139 -0.294237 0.0149984 -0.500766" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0821747 0.0350831 0.001" pos="-0.192722 -0.543673 0.998455" quat="0.696839 -0.254498 -0.134539 -0.656921" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0446743 0.0163283 0.001" pos="-0.338403 -0.727979 0.88655" quat="0.259359 0.182302 0.0685589 0.945938" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0591326 0.019017 0.001" pos="0.1054 -0.370471 0.737092" quat="-0.0486615 0.275821 0.191582 0.940665" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0957648 0.0385843 0.001" pos="0.0560386 -0.308504 0.728511" quat="-0.0227685 0.322434 0.227802 0.91849" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.11294 0.0487487 0.001" pos="-0.212254 -0.820665 0.894222" quat="0.833916 0.181182 -0.252115 -0.456285" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0917486 0.0305646 0.001" pos="0.294999 -0.650082 0.502369" quat="0.834208 0.189261 0.420788 -0.302017" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0658242 0.0244015 0.001" pos="-0.182091 -0.667836 0.824063" quat="0.796261 0.179766 -0.571479 -0.084042" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0568232 0.0229981 0.001" pos="-0.262737 -0.473564 0.914797" quat="0.137959 0.115383 0.38679 -0.90446" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0952987 0.029115 0.001" pos="0.153312 -0.354828 0.644342" quat="0.815502 0.492846 0.213598 0.21549" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0881158 0.0297595 0.001" pos="-0.201918 -0.616943 0.9157" quat="0.773941 -0.366622 -0.409038 -0.315105" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0677 0.0293486 0.001" pos="0.148421 -0.337287 0.573827" quat="0.802948 0.47884 0.350115 -0.0583575" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.055472 0.0241792 0.001" pos="-0.242883 -0.650799 0.863679" quat="0.593668 -0.348544 -0.28376 -0.667499" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0849824 0.0309728 0.001" pos="-0.12014 -0.412639 0.967082" quat="0.774149 0.372922 -0.239089 0.452172" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116695 0.0458439 0.001" pos="-0.136856 -0.403271 1.04729" quat="0.818095 0.292554 -0.315364 0.381678" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0488113 0.0173946 0.001" pos="0.109217 -0.342547 0.696238" quat="0.253215 0.12901 0.0820652 0.955251" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0628528 0.0238154 0.001" pos="0.129369 -0.251944 0.659055" quat="0.409821 -0.016838 0.219279 0.885257" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0467974 0.0175608 0.001" pos="0.190169 -0.271932 0.611371" quat="0.627082 -0.189886 0.0395088 0.754421" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0547366 0.0234825 0.001" pos="-0.298677 -0.521879 0.906332" quat="0.313749 0.0853469 -0.145436 0.934412" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0845765 0.0321113 0.001" pos="0.226669 -0.302377 0.756733" quat="0.791451 0.343735 -0.418268 0.28373" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0419163 0.0187102 0.001" pos="-0.336677 -0.542587 0.84672" quat="0.0703427 -0.247924 -0.0802255 0.962886" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0874153 0.026346 0.001" pos="0.0794162 -0.316786 0.752597" quat="0.222917 0.0958603 -0.286282 0.92691" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0426775 0.015 0.001" pos="0.204234 -0.333577 0.674862" quat="0.915731 0.121099 0.163662 0.346392" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114941 0.0427108 0.001" pos="-0.245528 -0.470891 0.799805" quat="0.534065 -0.479447 -0.353434 0.599992" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0490571 0.0163002 0.001" pos="-0.247358 -0.761152 0.890475" quat="0.762656 -0.469938 -0.332448 -0.294945" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0583001 0.0213595 0.001" pos="0.24741 -0.658028 0.640422" quat="0.748617 0.117763 -0.542723 -0.362156" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0733629 0.0325471 0.001" pos="0.33094 -0.610083 0.463812" quat="0.774451 -0.332502 0.514165 0.159069" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.047619 0.015 0.001" pos="-0.248138 -0.651861 0.848843" quat="0.482117 -0.417323 -0.113248 -0.761958" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0872228 0.0289223 0.001" pos="0.2561 -0.442033 0.725325" quat="0.855801 0.318249 -0.245601 -0.325579" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.041488 0.0157655 0.001" pos="0.298879 -0.626316 0.574773" quat="0.836186 0.461834 0.0559994 -0.290459" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.118361 0.0482645 0.001" pos="0.307458 -0.392317 0.64755" quat="0.85589 0.45795 0.151768 -0.186283" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0481787 0.0151602 0.001" pos="-0.229733 -0.672339 0.881814" quat="0.845992 -0.216499 -0.441666 0.205806" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0764398 0.0330693 0.001" pos="0.106149 -0.315947 0.68416" quat="0.698931 0.506974 -0.300205 0.405401" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0573682 0.0223782 0.001" pos="-0.345817 -0.73317 0.827818" quat="0.0471279 -0.0378441 0.17082 0.983447" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105194 0.0386272 0.001" pos="-0.0289392 -0.411142 0.756475" quat="0.123056 -0.259668 -0.407396 -0.866867" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115027 0.0459002 0.001" pos="0.337223 -0.502171 0.620107" quat="0.896375 -0.0237505 -0.156565 0.414047" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102354 0.0337994 0.001" pos="-0.381706 -0.579085 0.70979" quat="0.263747 -0.358599 -0.222691 0.867325" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0672624 0.0220533 0.001" pos="0.260489 -0.295174 0.692453" quat="0.940978 -0.31232 -0.123898 0.0408168" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.115953 0.0351625 0.001" pos="-0.224705 -0.733027 0.978221" quat="0.837495 0.225099 -0.438858 0.235235" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0609467 0.024078 0.001" pos="0.117714 -0.401597 0.742291" quat="0.160506 -0.392464 0.0822118 -0.901915" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0522911 0.0163097 0.001" pos="0.0839271 -0.288635 0.698897" quat="0.139255 0.183471 -0.0905301 0.968892" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124317 0.05 0.001" pos="-0.0680066 -0.53236 0.992235" quat="0.897217 -0.105188 -0.312749 -0.293472" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.113007 0.0351955 0.001" pos="-0.399782 -0.723868 0.853498" quat="0.00974995 0.0705058 -0.467401 -0.881176" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0735638 0.0290196 0.001" pos="0.285993 -0.701317 0.648993" quat="0.721533 -0.153541 -0.265129 -0.620904" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.107251 0.0481999 0.001" pos="0.00423092 -0.23943 0.551269" quat="0.477151 -0.150079 0.261493 0.825485" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115098 0.0371935 0.001" pos="-0.245751 -0.364476 0.928337" quat="0.354701 -0.265121 -0.529894 0.723264" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0497719 0.0215385 0.001" pos="0.289855 -0.641773 0.54526" quat="0.801863 0.259891 0.244783 -0.479118" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0605913 0.0235552 0.001" pos="-0.255653 -0.481155 0.900399" quat="0.187497 0.0573383 0.553634 -0.809349" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0877075 0.0329826 0.001" pos="-0.392094 -0.761609 0.851821" quat="0.0280666 0.0756402 0.179866 -0.980377" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0677031 0.0263427 0.001" pos="0.11889 -0.268617 0.700084" quat="0.291764 0.241927 0.157727 0.911849" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0793745 0.0345673 0.001" pos="0.0167454 -0.47412 0.718181" quat="0.31121 -0.395156 0.0919232 -0.859389" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0928213 0.0356071 0.001" pos="-0.364207 -0.756904 0.711151" quat="0.107213 0.255469 -0.00742226 -0.960826" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0654835 0.0238069 0.001" pos="-0.295346 -0.549107 0.785031" quat="0.375976 -0.214344 0.0235709 0.90119" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0845463 0.0298857 0.001" pos="-0.309835 -0.820193 0.792874" quat="0.528667 0.164828 0.085577 -0.828263" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104608 0.0345042 0.001" pos="-0.189744 -0.668276 0.918707" quat="0.860271 -0.0535224 -0.0599328 -0.503465" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.101929 0.0340105 0.001" pos="0.171221 -0.25595 0.723441" quat="0.658606 -0.0501791 -0.227203 0.715611" material="leaf"/>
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
    <body name="avocado" pos="0.0229784 -0.370087 0.58213" quat="0.999616 -0.00314117 0.0275244 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183994 0.0183994 0.0229512" pos="0 0 -0.00747439" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0125946 0.0125946 0.0205963" pos="0 0 0.00982934" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0284256 -2.54048e-05 0.00219572 0.0552736" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-2.54048e-05 0.00219572 0.0552736 -0.000101619 0.0087829 0.0821216" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000101619 0.0087829 0.0821216 -0.000228643 0.0197615 0.10897" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0435244 0.00869817 0.530064" xyaxes="-0.998359 0.0572608 0 0.00441099 0.0769069 0.997029" fovy="69.4"/>
  </worldbody>
</mujoco>
