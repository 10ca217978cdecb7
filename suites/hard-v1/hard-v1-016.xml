<mujoco model="hard-v1-016">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.34793" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.34793 -0.00066206 -0.586763 0.518763" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00066206 -0.586763 0.518763 -0.0580179 -0.583716 0.641039" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0580179 -0.583716 0.641039 -0.09048 -0.556717 0.713808" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0580179 -0.583716 0.641039 -0.0631105 -0.600235 0.73254" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.00066206 -0.586763 0.518763 -0.0406484 -0.712412 0.572818" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0406484 -0.712412 0.572818 -0.0517945 -0.76909 0.664757" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0406484 -0.712412 0.572818 -0.0177609 -0.794261 0.610924" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.00066206 -0.586763 0.518763 -0.0978982 -0.631119 0.610122" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0978982 -0.631119 0.610122 -0.152434 -0.686816 0.6639" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0978982 -0.631119 0.610122 -0.115971 -0.661697 0.70588" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0978982 -0.631119 0.610122 -0.145739 -0.697322 0.662133" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.34793 0.0934413 -0.506906 0.535429" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0934413 -0.506906 0.535429 0.212738 -0.491502 0.62508" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.212738 -0.491502 0.62508 0.309207 -0.529326 0.669761" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.212738 -0.491502 0.62508 0.305194 -0.431729 0.66935" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.212738 -0.491502 0.62508 0.300303 -0.504807 0.645396" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0934413 -0.506906 0.535429 0.162491 -0.432035 0.635749" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.162491 -0.432035 0.635749 0.239986 -0.402797 0.706741" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.162491 -0.432035 0.635749 0.235756 -0.40559 0.687203" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.162491 -0.432035 0.635749 0.177819 -0.396835 0.725224" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.34793 0.00521323 -0.458007 0.493832" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.00521323 -0.458007 0.493832 -0.0616415 -0.429006 0.569008" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0616415 -0.429006 0.569008 -0.0814897 -0.392002 0.637381" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0616415 -0.429006 0.569008 -0.103696 -0.433399 0.620432" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0616415 -0.429006 0.569008 -0.117574 -0.426338 0.597847" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.00521323 -0.458007 0.493832 -0.0496762 -0.405049 0.549068" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0496762 -0.405049 0.549068 -0.0743059 -0.340738 0.562868" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0496762 -0.405049 0.549068 -0.0760273 -0.348486 0.57127" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0496762 -0.405049 0.549068 -0.101011 -0.376961 0.561372" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.34793 -0.0735354 -0.531069 0.531663" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0735354 -0.531069 0.531663 -0.0844004 -0.5183 0.654353" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0844004 -0.5183 0.654353 -0.109117 -0.541658 0.743371" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.0844004 -0.5183 0.654353 -0.0563963 -0.514632 0.744309" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0735354 -0.531069 0.531663 -0.18387 -0.490105 0.6271" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.18387 -0.490105 0.6271 -0.271133 -0.478139 0.665401" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.18387 -0.490105 0.6271 -0.282406 -0.452415 0.659997" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0795876 -0.395548 0.630828 0.0188426 -0.344794 0.631934" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0592679 0.022419 0.001" pos="0.217788 -0.339806 0.680428" quat="0.660183 -0.332093 -0.305171 0.600619" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.054822 0.0227864 0.001" pos="-0.034629 -0.287965 0.540356" quat="0.873942 0.141336 0.247852 0.39347" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.101721 0.0445028 0.001" pos="0.25787 -0.479362 0.792228" quat="0.64774 -0.401547 -0.187027 -0.61985" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0567564 0.0249469 0.001" pos="-0.0962773 -0.331266 0.620754" quat="0.348443 0.429111 -0.242053 0.797409" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0742186 0.0223285 0.001" pos="-0.176521 -0.568748 0.700174" quat="0.0748127 0.0132645 0.508655 -0.857612" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0426907 0.015 0.001" pos="-0.289072 -0.450979 0.710557" quat="0.120014 0.572372 -0.080526 0.807157" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0947128 0.0320732 0.001" pos="0.245672 -0.375493 0.716003" quat="0.537485 0.376292 -0.048042 0.753131" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0690425 0.025634 0.001" pos="-0.144233 -0.588691 0.751223" quat="0.0054816 0.131698 0.48554 0.86422" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0660355 0.0199444 0.001" pos="-0.0460008 -0.692583 0.732654" quat="0.964867 0.0275565 -0.176713 -0.192469" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.117164 0.0445376 0.001" pos="0.0105114 -0.402561 0.744702" quat="0.872072 0.0336847 -0.0142413 0.488009" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0823084 0.0326032 0.001" pos="-0.0596916 -0.461464 0.70256" quat="0.851911 0.0187794 -0.498841 -0.158278" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124162 0.0448067 0.001" pos="0.260177 -0.616438 0.737427" quat="0.513574 -0.483612 0.0364087 -0.707839" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.045274 0.0167559 0.001" pos="-0.0904438 -0.595964 0.733078" quat="0.786485 0.0348005 -0.0793911 -0.611496" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0417675 0.015 0.001" pos="0.229811 -0.391518 0.624477" quat="0.893825 -0.107745 0.294316 0.320697" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.111313 0.0440431 0.001" pos="-0.220565 -0.679676 0.562517" quat="0.0635601 0.294718 -0.185489 -0.935251" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.112024 0.0403007 0.001" pos="0.223505 -0.393495 0.813055" quat="0.165855 0.65136 -0.113222 0.731713" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0607214 0.0203666 0.001" pos="0.316233 -0.555391 0.602644" quat="0.682615 0.538579 0.131318 -0.476157" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0660693 0.0224902 0.001" pos="0.332517 -0.50138 0.738477" quat="0.821424 -0.0535672 -0.545337 0.158117" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.118806 0.0412258 0.001" pos="-0.180284 -0.794655 0.59119" quat="0.545769 0.303796 0.0537319 -0.779075" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0586727 0.0207073 0.001" pos="-0.0846152 -0.328194 0.505605" quat="0.445424 -0.414755 0.138114 0.781345" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0713667 0.0223303 0.001" pos="0.183365 -0.426359 0.75563" quat="0.362013 -0.512147 -0.377955 -0.68103" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.118505 0.0373641 0.001" pos="-0.349928 -0.521837 0.582321" quat="0.131656 0.32337 -0.293607 -0.889884" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0417626 0.015 0.001" pos="0.334772 -0.564598 0.63337" quat="0.824729 0.212163 0.273656 -0.447125" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0716649 0.0259379 0.001" pos="-0.0977404 -0.514172 0.642059" quat="0.704005 -0.0337614 -0.210035 -0.677586" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.06651 0.0292425 0.001" pos="0.317586 -0.56846 0.683997" quat="0.712275 -0.398178 -0.0292173 -0.577291" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0833618 0.0269189 0.001" pos="-0.0299849 -0.704867 0.730177" quat="0.776251 0.0247735 -0.497737 0.386107" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116088 0.0427811 0.001" pos="-0.179735 -0.551198 0.752599" quat="0.154072 0.167949 0.172281 0.958318" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0884962 0.0310081 0.001" pos="0.373019 -0.529523 0.59213" quat="0.897554 0.214756 0.369483 -0.10844" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124989 0.05 0.001" pos="-0.0954968 -0.889915 0.614652" quat="0.583334 0.00963936 0.243967 -0.774667" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0613199 0.0255874 0.001" pos="0.210364 -0.338143 0.693617" quat="0.833261 -0.200963 -0.0261724 0.514397" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0816851 0.035676 0.001" pos="0.299977 -0.454843 0.709154" quat="0.864585 0.0198649 -0.386639 0.320326" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0780024 0.0327013 0.001" pos="-0.0698585 -0.366994 0.665178" quat="0.764796 0.103642 -0.383757 0.507027" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0613027 0.0249738 0.001" pos="-0.0469572 -0.332897 0.609977" quat="0.770858 -0.303077 -0.158072 0.537528" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0978199 0.0326546 0.001" pos="0.200652 -0.314886 0.723454" quat="0.649329 -0.161102 -0.496268 0.553296" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.060724 0.0235246 0.001" pos="0.327568 -0.544675 0.703718" quat="0.819159 -0.094889 -0.427149 -0.370834" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0746493 0.0253875 0.001" pos="-0.093813 -0.296049 0.536812" quat="0.63218 -0.282944 -0.124248 0.710531" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0545995 0.0203347 0.001" pos="-0.0872057 -0.541157 0.760348" quat="0.443918 0.360331 0.196534 0.796538" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111746 0.0488226 0.001" pos="0.067761 -0.539308 0.73794" quat="0.994872 -0.00414912 0.0256636 -0.0977392" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10351 0.0319992 0.001" pos="0.30529 -0.610137 0.652611" quat="0.723593 -0.379448 0.195405 -0.542448" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0911418 0.031667 0.001" pos="-0.0977847 -0.284435 0.604321" quat="0.68666 -0.107589 -0.399511 0.597757" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123563 0.05 0.001" pos="-0.00586508 -0.256409 0.509092" quat="0.834161 0.154708 0.314231 0.426027" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0572078 0.021558 0.001" pos="-0.179215 -0.654567 0.719795" quat="0.153157 0.519264 0.143467 0.828447" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117532 0.0457144 0.001" pos="-0.165065 -0.306783 0.586501" quat="0.536522 -0.0346699 -0.00524293 0.843158" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.058445 0.0235193 0.001" pos="0.297984 -0.504227 0.61126" quat="0.965121 -0.0798496 0.182258 -0.170141" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0489764 0.0161863 0.001" pos="0.279837 -0.382025 0.647272" quat="0.592254 -0.702669 0.0656256 0.388825" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0933127 0.0295248 0.001" pos="-0.178596 -0.746307 0.577328" quat="0.451335 0.281517 0.196113 -0.823762" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0788443 0.0307573 0.001" pos="0.340404 -0.430232 0.665567" quat="0.745052 0.487488 0.118698 0.439504" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.10799 0.0380522 0.001" pos="-0.0435029 -0.849356 0.512155" quat="0.618303 0.228617 0.286798 -0.695113" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0992496 0.0297969 0.001" pos="-0.114691 -0.359404 0.679275" quat="0.587526 0.297714 -0.334037 0.674239" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0939914 0.0390059 0.001" pos="0.38217 -0.476879 0.618435" quat="0.953631 0.154818 0.173632 -0.190977" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0716999 0.022325 0.001" pos="-0.288688 -0.447329 0.735193" quat="0.291863 0.514974 -0.285907 0.753575" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0633873 0.0267564 0.001" pos="-0.0262466 -0.585559 0.758628" quat="0.800885 0.2256 -0.253083 -0.493596" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0985432 0.0375132 0.001" pos="0.275372 -0.317029 0.649634" quat="0.79991 -0.295688 0.0400739 0.52068" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.106215 0.0336817 0.001" pos="-0.180311 -0.340377 0.598185" quat="0.246851 -0.123286 -0.0509642 0.959827" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0998962 0.0338415 0.001" pos="-0.299544 -0.575549 0.692098" quat="0.500002 -0.117921 -0.13111 -0.847881" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0584747 0.0178253 0.001" pos="-0.0441435 -0.34736 0.612369" quat="0.705022 0.289578 -0.353998 0.54201" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0809139 0.0297528 0.001" pos="-0.256771 -0.38188 0.612518" quat="0.626291 0.049327 0.323539 0.707566" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0704188 0.030472 0.001" pos="-0.132703 -0.3627 0.652781" quat="0.577765 0.278615 -0.199296 0.740839" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0437902 0.01868 0.001" pos="-0.0974623 -0.647814 0.736074" quat="0.455417 -0.0209722 -0.0250323 -0.889679" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0481935 0.0192549 0.001" pos="-0.244307 -0.406999 0.647083" quat="0.651791 0.134914 0.125461 0.73568" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0729772 0.0238215 0.001" pos="0.239923 -0.318241 0.696832" quat="0.72019 -0.0707881 -0.142363 0.675313" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0770645 0.0267095 0.001" pos="-0.0985492 -0.742671 0.726883" quat="0.869571 0.0114626 -0.408063 -0.277847" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.049262 0.0152486 0.001" pos="-0.295157 -0.522226 0.705511" quat="0.513108 -0.223164 -0.266964 -0.784633" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0408121 0.0151257 0.001" pos="-0.0557656 -0.821694 0.641223" quat="0.22138 -0.332446 0.135489 -0.906705" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0601118 0.0200388 0.001" pos="0.239439 -0.425678 0.759486" quat="0.53824 -0.484574 -0.370223 -0.581739" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.114754 0.0416993 0.001" pos="0.0590804 -0.582542 0.76155" quat="0.932719 0.312794 -0.141742 0.110019" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121855 0.0376632 0.001" pos="-0.345066 -0.489282 0.77471" quat="0.384994 -0.341955 -0.440603 -0.735333" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0649368 0.0218602 0.001" pos="-0.123026 -0.753738 0.61715" quat="0.677485 0.335357 -0.0218749 -0.654272" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0441608 0.0151226 0.001" pos="-0.149087 -0.418196 0.58917" quat="0.146073 -0.174706 0.111867 0.967278" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0738455 0.0296805 0.001" pos="-0.0173432 -0.278155 0.58146" quat="0.856454 -0.279702 -0.244904 0.358154" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0541978 0.0178601 0.001" pos="0.329526 -0.487315 0.703084" quat="0.855615 0.0707354 -0.479093 0.182731" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0691223 0.0275736 0.001" pos="0.0258198 -0.507363 0.734185" quat="0.997888 0.033293 0.0352942 0.0432005" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.112559 0.0361708 0.001" pos="-0.337438 -0.391087 0.599849" quat="0.468194 -0.144559 0.295603 0.820071" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.104614 0.0431599 0.001" pos="-0.200913 -0.602386 0.718945" quat="0.169275 0.0986103 -0.585234 -0.786843" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0422319 0.0182642 0.001" pos="0.293033 -0.493588 0.607255" quat="0.927257 0.15216 0.336855 0.0597605" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0416557 0.0160244 0.001" pos="-0.0775032 -0.445243 0.669254" quat="0.854599 0.0285326 -0.507686 -0.105361" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0952456 0.0333999 0.001" pos="-0.130692 -0.684346 0.72741" quat="0.404645 -0.163412 0.268679 -0.858703" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.075906 0.0291133 0.001" pos="0.341318 -0.557473 0.584253" quat="0.849689 0.0950128 0.351685 -0.381208" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.114744 0.0398014 0.001" pos="0.00648515 -0.491394 0.759474" quat="0.905798 0.166796 -0.19504 0.337149" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0414435 0.0167842 0.001" pos="-0.138539 -0.472528 0.581799" quat="0.350784 0.314828 -0.424131 -0.77327" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.100757 0.0432173 0.001" pos="-0.0120869 -0.587423 0.777563" quat="0.856056 -0.412581 -0.0975792 -0.295674" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0987497 0.0340369 0.001" pos="-0.219521 -0.56776 0.735077" quat="0.118623 0.0252562 0.0969997 -0.987867" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0827947 0.0265984 0.001" pos="-0.00590296 -0.723633 0.738183" quat="0.844194 0.148222 -0.384504 0.342818" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106523 0.0445122 0.001" pos="-0.0677744 -0.652012 0.737089" quat="0.802433 0.0668231 -0.113826 -0.581961" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0992959 0.0371929 0.001" pos="-0.175625 -0.402155 0.482459" quat="0.190202 0.328036 0.232973 -0.895511" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.123578 0.05 0.001" pos="-0.0435276 -0.404635 0.741907" quat="0.830966 0.163057 -0.484294 0.219927" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.116457 0.0441087 0.001" pos="0.315517 -0.504409 0.710704" quat="0.911962 -0.0192459 -0.052913 -0.406394" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.06236 0.0270885 0.001" pos="-0.15024 -0.328993 0.553885" quat="0.0565116 -0.0776224 -0.283263 0.954224" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11884 0.038061 0.001" pos="-0.217865 -0.377656 0.578346" quat="0.266742 -0.0483178 0.433782 0.859271" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0976145 0.0329013 0.001" pos="-0.27558 -0.535185 0.746792" quat="0.475378 -0.359467 -0.318131 -0.737287" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0972176 0.0318282 0.001" pos="-0.336721 -0.404135 0.574488" quat="0.414289 -0.293867 0.366778 0.779411" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0892087 0.0371439 0.001" pos="-0.258376 -0.545002 0.722601" quat="0.111484 -0.569304 0.367007 -0.727166" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0801416 0.0347165 0.001" pos="0.220836 -0.472376 0.752289" quat="0.686938 -0.523185 0.0109338 -0.504255" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0960062 0.04046 0.001" pos="0.0719215 -0.746527 0.609361" quat="0.969844 0.201382 -0.132633 -0.0354372" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.106282 0.0418363 0.001" pos="-0.00745232 -0.684754 0.754883" quat="0.869024 -0.438382 -0.141329 -0.180675" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0401852 0.015 0.001" pos="0.319959 -0.456076 0.70838" quat="0.669812 -0.547437 -0.258432 -0.429974" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0809996 0.0329667 0.001" pos="0.193756 -0.325776 0.708152" quat="0.635968 -0.168661 -0.426361 0.620738" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0456346 0.0193667 0.001" pos="-0.0847734 -0.329053 0.540476" quat="0.675806 0.142047 0.334116 0.641464" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114918 0.0476347 0.001" pos="-0.168673 -0.627659 0.765292" quat="0.195105 0.576908 0.00848616 0.79312" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120229 0.05 0.001" pos="0.38014 -0.492395 0.588432" quat="0.962054 -0.0292825 0.240505 -0.125508" material="leaf"/>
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
    <body name="avocado" pos="0.0236652 -0.385946 0.510226" quat="0.991932 -0.126086 -0.0131874 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223076 0.0223076 0.0314494" pos="0 0 -0.00740965" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168449 0.0168449 0.0291148" pos="0 0 0.0097442" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.036859 -0.00016666 0.0010426 0.0673112" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00016666 0.0010426 0.0673112 -0.000666639 0.0041704 0.0977634" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000666639 0.0041704 0.0977634 -0.00149994 0.00938341 0.128216" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0470803 -0.0865778 0.502221" xyaxes="-0.996955 0.077977 0 0.0020778 0.0265652 0.999645" fovy="69.4"/>
  </worldbody>
</mujoco>
