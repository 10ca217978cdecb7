<mujoco model="hard-v1-072">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.28712" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.28712 0.0123915 -0.587871 0.447542" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0123915 -0.587871 0.447542 -0.0459056 -0.602528 0.545491" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0459056 -0.602528 0.545491 -0.112302 -0.599092 0.595803" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0459056 -0.602528 0.545491 -0.10602 -0.597625 0.586706" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0123915 -0.587871 0.447542 0.0196456 -0.564991 0.555713" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0196456 -0.564991 0.555713 -0.0160816 -0.53136 0.624222" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0196456 -0.564991 0.555713 0.00714488 -0.560391 0.622874" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0196456 -0.564991 0.555713 0.00799096 -0.519748 0.621638" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0123915 -0.587871 0.447542 -0.044189 -0.685611 0.494179" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.044189 -0.685611 0.494179 -0.103972 -0.750646 0.489869" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.044189 -0.685611 0.494179 -0.109217 -0.729995 0.540982" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.28712 0.0703177 -0.558584 0.497578" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0703177 -0.558584 0.497578 0.051164 -0.547924 0.651438" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.051164 -0.547924 0.651438 0.0588934 -0.500807 0.745643" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.051164 -0.547924 0.651438 0.00528106 -0.551613 0.748713" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.051164 -0.547924 0.651438 0.0823992 -0.541901 0.751677" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0703177 -0.558584 0.497578 0.0662112 -0.601106 0.664598" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0662112 -0.601106 0.664598 0.116484 -0.610488 0.771813" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0662112 -0.601106 0.664598 0.111282 -0.634197 0.788653" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.28712 0.0805766 -0.43403 0.483884" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0805766 -0.43403 0.483884 0.18211 -0.345836 0.560756" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.18211 -0.345836 0.560756 0.203407 -0.287142 0.614168" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.18211 -0.345836 0.560756 0.201565 -0.284103 0.590986" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.18211 -0.345836 0.560756 0.199287 -0.283194 0.585644" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0805766 -0.43403 0.483884 0.16311 -0.40717 0.59022" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.16311 -0.40717 0.59022 0.209417 -0.422517 0.677606" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.16311 -0.40717 0.59022 0.190498 -0.414271 0.685526" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.16311 -0.40717 0.59022 0.186876 -0.368913 0.684913" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0805766 -0.43403 0.483884 0.0725959 -0.332986 0.614125" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0725959 -0.332986 0.614125 0.08219 -0.275902 0.64367" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0725959 -0.332986 0.614125 0.051224 -0.287817 0.700351" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.28712 -0.0280875 -0.494412 0.478984" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0280875 -0.494412 0.478984 -0.0429952 -0.383508 0.565001" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0429952 -0.383508 0.565001 -0.0239022 -0.316907 0.652631" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0429952 -0.383508 0.565001 -0.0244165 -0.292387 0.607634" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0429952 -0.383508 0.565001 -0.0790012 -0.30993 0.604706" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0280875 -0.494412 0.478984 -0.103336 -0.440655 0.559567" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.103336 -0.440655 0.559567 -0.121678 -0.374922 0.613259" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.103336 -0.440655 0.559567 -0.129318 -0.396522 0.638878" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.103336 -0.440655 0.559567 -0.169411 -0.396922 0.57875" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.28712 -0.137311 -0.546783 0.5485" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.137311 -0.546783 0.5485 -0.309839 -0.636711 0.665109" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.309839 -0.636711 0.665109 -0.466712 -0.674744 0.719507" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.309839 -0.636711 0.665109 -0.458778 -0.677172 0.707663" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.137311 -0.546783 0.5485 -0.267109 -0.641141 0.656428" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.267109 -0.641141 0.656428 -0.296174 -0.694234 0.755798" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="-0.267109 -0.641141 0.656428 -0.389001 -0.634793 0.706918" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0588934 -0.500807 0.745643 0.0326921 -0.331558 0.706002" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0987368 0.0382654 0.001" pos="0.299134 -0.380597 0.68498" quat="0.967727 -0.202685 -0.0283177 0.14704" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0481875 0.0164526 0.001" pos="0.0628306 -0.444265 0.72185" quat="0.732266 0.0358662 0.183578 0.654827" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0722112 0.0221777 0.001" pos="0.113417 -0.434142 0.7319" quat="0.859035 -0.273226 -0.0452162 0.430537" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0892928 0.0286581 0.001" pos="-0.112029 -0.431722 0.685238" quat="0.471793 -0.523223 -0.368368 -0.606592" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0809537 0.028095 0.001" pos="-0.064188 -0.293423 0.695331" quat="0.737411 0.151551 -0.600724 0.26905" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.102657 0.0319476 0.001" pos="0.198491 -0.683016 0.738147" quat="0.880614 0.32652 -0.0451084 -0.340396" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0847789 0.0300288 0.001" pos="-0.530953 -0.598896 0.728229" quat="0.405261 0.117687 0.151713 0.89381" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116695 0.0446258 0.001" pos="-0.551726 -0.592387 0.668731" quat="0.347634 0.162047 0.70388 0.597866" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0487596 0.0201143 0.001" pos="-0.44186 -0.615787 0.707365" quat="0.416438 -0.0287912 -0.366397 0.831567" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0824349 0.0291993 0.001" pos="0.039191 -0.630253 0.734227" quat="0.605675 -0.0678841 -0.262003 -0.748267" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0633456 0.0270703 0.001" pos="0.0167717 -0.443565 0.719128" quat="0.467066 0.15086 0.364086 0.791537" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0849381 0.0294123 0.001" pos="-0.0781749 -0.782443 0.459336" quat="0.468214 0.428119 -0.199104 -0.746891" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111237 0.0471768 0.001" pos="0.131838 -0.520341 0.697721" quat="0.377289 -0.397739 0.362992 -0.753455" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119988 0.0496373 0.001" pos="0.208523 -0.55603 0.697485" quat="0.693947 0.122995 -0.225333 -0.672707" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0462361 0.0158982 0.001" pos="-0.170473 -0.371081 0.627736" quat="0.307911 0.570305 0.0421532 0.760372" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10219 0.040024 0.001" pos="-0.0323082 -0.299216 0.61714" quat="0.931064 0.120097 0.0265216 0.343502" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0816834 0.0322416 0.001" pos="0.12688 -0.234846 0.641672" quat="0.319083 -0.0492701 -0.563229 0.760613" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.123841 0.0377449 0.001" pos="0.201206 -0.478847 0.764711" quat="0.56314 -0.490841 0.0231772 -0.664387" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.123034 0.05 0.001" pos="-0.238043 -0.432533 0.47617" quat="-0.00429625 0.367469 -0.152213 -0.917486" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.119942 0.05 0.001" pos="-0.150221 -0.297238 0.513965" quat="0.597338 0.0984098 0.57127 0.554215" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0448998 0.015 0.001" pos="-0.0582602 -0.302009 0.644356" quat="0.322114 0.401037 -0.276401 0.811797" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0541739 0.022684 0.001" pos="-0.489343 -0.670279 0.784721" quat="0.0928166 0.57254 -0.0751208 0.811135" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0732732 0.026046 0.001" pos="-0.127441 -0.392584 0.699555" quat="0.634461 -0.254592 -0.609076 -0.402081" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0893025 0.0313045 0.001" pos="0.0414855 -0.555639 0.806447" quat="0.317285 0.340469 -0.0900118 0.880516" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.041509 0.015 0.001" pos="-0.0650095 -0.269492 0.58339" quat="0.396916 -0.111267 0.119031 0.903277" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0997371 0.0375448 0.001" pos="0.151812 -0.200577 0.533672" quat="0.522544 -0.130201 0.257824 0.802198" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0871736 0.0331464 0.001" pos="-0.0614535 -0.36533 0.695237" quat="0.744417 -0.49047 -0.40475 -0.203619" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11277 0.0359506 0.001" pos="0.258941 -0.286317 0.700362" quat="0.853622 0.0686098 -0.512384 0.0639178" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0514456 0.0201116 0.001" pos="-0.118255 -0.72947 0.471992" quat="0.245198 0.327096 0.135883 -0.902453" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0969935 0.0310257 0.001" pos="-0.0299534 -0.662312 0.618333" quat="0.384078 -0.400534 0.427377 -0.713726" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0643384 0.0194394 0.001" pos="0.259923 -0.243622 0.579433" quat="0.921616 0.0824495 0.262043 0.274151" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0819332 0.0312199 0.001" pos="-0.0719758 -0.78136 0.46331" quat="0.638087 0.12607 0.178535 -0.738293" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0474352 0.0185247 0.001" pos="-0.0695861 -0.790662 0.486422" quat="0.59649 0.520518 -0.363969 -0.490702" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0512096 0.0167396 0.001" pos="-0.438642 -0.607596 0.694273" quat="0.401944 0.0924597 0.210499 0.886331" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10116 0.0339526 0.001" pos="0.148988 -0.302906 0.708724" quat="-0.109174 -0.520526 0.211747 -0.819937" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0962618 0.0393336 0.001" pos="0.169093 -0.318463 0.706587" quat="0.131022 -0.594493 -0.0526311 -0.791607" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0804953 0.0324061 0.001" pos="0.27118 -0.38753 0.644272" quat="0.99976 0.00996726 -0.0191975 -0.00357522" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0567085 0.0207516 0.001" pos="0.0623071 -0.529221 0.778406" quat="0.682988 0.607651 -0.166572 0.369516" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0741382 0.0302128 0.001" pos="-0.078388 -0.251376 0.635111" quat="0.418904 -0.166271 -0.206046 0.868573" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.066899 0.0219125 0.001" pos="0.137995 -0.22936 0.592901" quat="0.233254 0.267209 0.615918 0.703446" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0839225 0.0359512 0.001" pos="-0.154427 -0.514014 0.565456" quat="0.500045 -0.0726704 0.0900722 0.858232" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119858 0.05 0.001" pos="-0.473913 -0.719451 0.599593" quat="0.0946883 0.47872 -0.30347 -0.818393" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.104715 0.033251 0.001" pos="-0.10253 -0.822059 0.475729" quat="0.598197 0.266413 -0.000249367 -0.755767" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0700002 0.021814 0.001" pos="-0.161396 -0.682578 0.588459" quat="0.267145 0.348859 0.117563 0.890567" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.100039 0.0434049 0.001" pos="-0.111405 -0.250349 0.516566" quat="0.527592 -0.236307 0.342124 0.740781" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101115 0.0420488 0.001" pos="0.0649309 -0.704043 0.806537" quat="0.447575 -0.329755 0.12357 -0.821991" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0458546 0.0189801 0.001" pos="0.033483 -0.324948 0.67122" quat="0.855426 -0.489634 -0.101189 -0.135152" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0522547 0.0193405 0.001" pos="0.117243 -0.29364 0.699531" quat="0.92463 -0.273214 -0.264941 0.0148401" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0994376 0.0312013 0.001" pos="-0.0763823 -0.799291 0.556585" quat="0.539767 -0.383401 0.0164931 -0.749255" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0406346 0.015 0.001" pos="0.188641 -0.319602 0.663023" quat="0.736275 0.0643564 0.159961 0.654346" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0953431 0.0358165 0.001" pos="0.17588 -0.58612 0.723532" quat="0.93303 -0.300993 0.0673004 -0.18528" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0794322 0.0345127 0.001" pos="-0.10458 -0.521559 0.596946" quat="0.100391 -0.0940274 0.322762 0.936432" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0672521 0.0289312 0.001" pos="-0.400259 -0.605489 0.631485" quat="0.30234 -0.244033 0.12924 0.912324" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0827595 0.0264676 0.001" pos="0.177369 -0.56605 0.812011" quat="0.876501 0.264104 -0.015107 0.402203" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0514427 0.0230672 0.001" pos="-0.42025 -0.685438 0.636476" quat="0.306581 0.400205 0.134407 -0.8531" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0485751 0.0201216 0.001" pos="0.0340951 -0.301503 0.639004" quat="0.975984 -0.12864 0.0259406 0.173878" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0743678 0.0275612 0.001" pos="-0.459014 -0.754762 0.717604" quat="0.590572 -0.197559 0.181463 -0.761095" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0880007 0.0313719 0.001" pos="-0.0410191 -0.420094 0.671978" quat="0.917245 -0.175044 -0.347286 -0.0861058" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0442848 0.0176629 0.001" pos="-0.0997628 -0.550892 0.553901" quat="0.499183 0.0319721 0.221841 0.837007" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0851552 0.0278828 0.001" pos="-0.113919 -0.660276 0.664446" quat="0.501494 -0.45724 -0.112072 -0.725862" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0470058 0.0181881 0.001" pos="-0.110016 -0.669972 0.548797" quat="0.0924949 0.429562 0.486749 0.754982" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.113442 0.0454189 0.001" pos="-0.272354 -0.453577 0.626671" quat="0.221363 -0.202039 0.0155356 -0.953906" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0482537 0.0210675 0.001" pos="-0.156153 -0.415535 0.624182" quat="-0.0637556 0.535729 0.210006 0.815369" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.117962 0.0396865 0.001" pos="0.219537 -0.324465 0.74076" quat="0.698157 -0.270618 -0.525053 -0.40455" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0697355 0.0245818 0.001" pos="-0.191026 -0.406079 0.630081" quat="-0.0662803 -0.215706 0.454542 -0.861667" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0674438 0.0276542 0.001" pos="-0.108836 -0.525415 0.61885" quat="0.661535 -9.69902e-05 -0.341715 0.667535" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0685222 0.0292529 0.001" pos="-0.22733 -0.702144 0.801614" quat="0.861896 0.408829 -0.289682 0.0779613" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0855774 0.0331865 0.001" pos="-0.528962 -0.598714 0.740957" quat="0.404384 0.164354 0.0997167 0.894158" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.104955 0.0409868 0.001" pos="-0.133952 -0.291679 0.666059" quat="0.20908 0.142868 -0.112485 0.960844" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0711512 0.0277808 0.001" pos="-0.347544 -0.567834 0.723152" quat="0.585919 0.128183 -0.264876 0.755056" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0484705 0.0170473 0.001" pos="0.0305739 -0.516793 0.772367" quat="0.226727 0.261772 -0.0355898 0.937445" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0490251 0.015 0.001" pos="-0.0883089 -0.289544 0.548209" quat="0.583682 -0.0953082 0.507014 0.627031" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.118797 0.0372276 0.001" pos="0.160142 -0.521842 0.84148" quat="0.793826 -0.232537 -0.376573 0.417083" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.093413 0.0280751 0.001" pos="0.113703 -0.280557 0.656934" quat="0.161012 0.318876 -0.0191732 0.933823" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.041622 0.015 0.001" pos="0.00650629 -0.314225 0.722912" quat="0.287227 -0.150403 -0.210707 -0.922216" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0797974 0.0254548 0.001" pos="0.272898 -0.386064 0.654156" quat="0.987854 -0.0710882 -0.00553398 0.138057" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0625236 0.0224573 0.001" pos="-0.0796384 -0.608249 0.649261" quat="0.57381 -0.454807 -0.481341 -0.481875" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.116493 0.0408819 0.001" pos="0.31224 -0.498473 0.646805" quat="0.92487 -0.188667 0.182735 -0.275004" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.074295 0.0333304 0.001" pos="-0.0105653 -0.284769 0.635038" quat="0.876685 -0.188661 -0.351106 0.269359" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0829374 0.0339377 0.001" pos="0.109168 -0.240198 0.562403" quat="0.774271 -0.251243 0.269972 0.514292" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0469605 0.0203594 0.001" pos="-0.141421 -0.749423 0.440521" quat="0.20784 -0.393194 0.398821 0.801962" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0639788 0.0243742 0.001" pos="-0.175329 -0.618854 0.552505" quat="0.128703 0.290557 -0.0106383 -0.948103" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0965954 0.0409666 0.001" pos="0.286744 -0.480359 0.628802" quat="0.947076 -0.0456735 0.139883 -0.285296" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0925819 0.0380529 0.001" pos="0.134586 -0.481787 0.714353" quat="0.294947 -0.352396 0.0983524 -0.882695" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.12035 0.05 0.001" pos="-0.0196182 -0.68254 0.772335" quat="0.625086 -0.131478 0.022163 -0.769083" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.122913 0.0417442 0.001" pos="-0.447261 -0.510033 0.699127" quat="0.532765 0.0703006 0.162225 0.827588" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113402 0.0476987 0.001" pos="-0.0257446 -0.392936 0.748288" quat="0.178384 -0.688595 0.187831 -0.677301" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0829469 0.0356843 0.001" pos="-0.4803 -0.766618 0.710197" quat="0.60872 0.0527524 -0.0231514 -0.791291" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0879962 0.0313135 0.001" pos="-0.168241 -0.284711 0.55989" quat="0.224776 -0.1275 0.498545 0.82745" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0837145 0.0307766 0.001" pos="-0.0799232 -0.605127 0.631988" quat="0.221765 -0.0905281 0.144617 -0.960058" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0634786 0.0193057 0.001" pos="-0.417836 -0.696778 0.745457" quat="0.550568 0.114722 -0.570657 -0.598384" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.103552 0.0444424 0.001" pos="-0.114587 -0.499855 0.653207" quat="0.666163 0.141755 -0.276772 0.677886" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0487081 0.0182243 0.001" pos="0.0247897 -0.275426 0.648354" quat="0.289784 0.0684967 -0.331394 0.895272" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0961955 0.0348492 0.001" pos="-0.0054484 -0.229337 0.693826" quat="0.320404 0.0571675 -0.569176 0.755058" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.106793 0.0446648 0.001" pos="-0.0852008 -0.213979 0.630679" quat="0.43847 -0.236841 -0.243864 0.831974" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.122805 0.05 0.001" pos="0.0955807 -0.198172 0.613595" quat="0.353639 -0.017088 -0.335636 0.872924" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0853085 0.0318133 0.001" pos="0.0617406 -0.637786 0.6434" quat="0.839316 -0.219598 -0.120237 -0.482564" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0900924 0.0298839 0.001" pos="0.0611354 -0.72277 0.806618" quat="0.522172 0.013598 -0.245218 -0.816713" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0759048 0.0300668 0.001" pos="0.0985129 -0.62779 0.77672" quat="0.711096 -0.288048 0.0647714 -0.638102" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0577853 0.0229656 0.001" pos="-0.419266 -0.581551 0.673164" quat="0.277929 -0.395711 -0.377164 0.789884" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0772128 0.0248167 0.001" pos="-0.371568 -0.743036 0.734883" quat="0.301564 -0.0160587 0.421584 -0.855025" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0507086 0.0190197 0.001" pos="0.142453 -0.276491 0.611218" quat="0.309626 0.0885191 -0.210594 0.923009" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0625805 0.022717 0.001" pos="-0.231093 -0.414543 0.535122" quat="0.173106 0.269245 0.176615 -0.930778" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0978895 0.0363912 0.001" pos="-0.258646 -0.453121 0.605877" quat="0.272979 -0.00877535 -0.444801 -0.85297" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0776158 0.0273307 0.001" pos="-0.200328 -0.450079 0.62692" quat="0.147623 -0.175092 0.231386 -0.945521" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0900673 0.0360506 0.001" pos="-0.0572288 -0.327473 0.625253" quat="0.894247 0.0749485 -0.0194705 0.440825" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.108292 0.0379985 0.001" pos="0.0274037 -0.584424 0.725516" quat="0.805825 0.149784 -0.550262 -0.159443" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0917774 0.03334 0.001" pos="-0.061123 -0.517015 0.659117" quat="0.0912751 -0.146884 -0.482157 0.858847" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.111906 0.0438484 0.001" pos="-0.114297 -0.680181 0.643343" quat="0.474092 0.405398 -0.431212 0.651878" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.122365 0.0484525 0.001" pos="-0.0466568 -0.594942 0.722309" quat="0.487856 -0.250146 -0.373296 -0.74838" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.055647 0.0171556 0.001" pos="-0.49975 -0.631541 0.679905" quat="0.368997 -0.103953 0.231714 0.89406" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0855981 0.0368617 0.001" pos="0.188299 -0.279948 0.644727" quat="0.70132 -0.2163 -0.101643 0.67159" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0585881 0.0254938 0.001" pos="-0.0163853 -0.291277 0.576404" quat="0.738043 -0.494011 -0.215439 0.405994" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0961672 0.0398758 0.001" pos="0.161915 -0.23488 0.58603" quat="0.931928 0.0339091 0.251076 0.259462" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.109383 0.044121 0.001" pos="-0.446167 -0.588195 0.614014" quat="0.270358 -0.33594 0.145911 0.890371" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.123401 0.0434836 0.001" pos="0.0678948 -0.351567 0.75345" quat="0.158546 0.212178 -0.370036 0.890459" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119631 0.0386152 0.001" pos="-0.0774992 -0.621598 0.667725" quat="0.265023 0.118869 -0.154198 -0.944381" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0766 0.0259018 0.001" pos="-0.115623 -0.25639 0.54003" quat="0.544405 -0.0609886 0.581041 0.601909" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0900508 0.035917 0.001" pos="-0.0568782 -0.793634 0.420914" quat="0.718102 0.258489 0.258018 -0.592401" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.087047 0.0356037 0.001" pos="-0.181596 -0.337523 0.502207" quat="0.589449 -0.19057 0.387732 0.682566" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0571221 0.0202595 0.001" pos="-0.274222 -0.736248 0.688393" quat="0.737845 0.00392753 0.130508 -0.662221" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.106667 0.032261 0.001" pos="-0.0956886 -0.653201 0.698931" quat="0.677564 -0.280237 -0.448313 -0.511262" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.114806 0.0354269 0.001" pos="0.182927 -0.21732 0.589345" quat="0.918648 0.214937 0.266822 0.196707" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.102915 0.0405113 0.001" pos="-0.0161745 -0.281692 0.685935" quat="0.814827 -0.238297 -0.51681 0.110363" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0433033 0.015 0.001" pos="-0.0558873 -0.569174 0.641541" quat="0.364744 -0.128717 -0.132618 -0.912582" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0521801 0.0199671 0.001" pos="0.254584 -0.303091 0.565165" quat="0.968344 -0.215222 0.0212938 0.124648" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0764218 0.0259195 0.001" pos="-0.0990937 -0.568157 0.629629" quat="0.202439 -0.0352085 -0.0116048 -0.978593" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0581095 0.0243022 0.001" pos="0.118902 -0.601428 0.739086" quat="0.727158 0.516864 -0.315559 -0.32329" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0527755 0.0159606 0.001" pos="0.160994 -0.240709 0.597066" quat="0.440543 -0.115189 -0.0610659 0.888214" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0699825 0.0216805 0.001" pos="0.204643 -0.251095 0.512438" quat="0.456862 -0.598779 -0.0317692 0.657062" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0916511 0.0381753 0.001" pos="-0.00855294 -0.424687 0.725297" quat="0.435109 -0.00729658 0.0480129 0.899067" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0527062 0.0200634 0.001" pos="-0.0841048 -0.711811 0.590021" quat="0.161998 0.683921 -0.158961 0.693355" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0952969 0.0330846 0.001" pos="-0.00719882 -0.245681 0.607658" quat="0.33567 -0.22078 -0.219257 0.889105" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0408918 0.0162467 0.001" pos="-0.153725 -0.755101 0.514942" quat="0.00813213 -0.234195 0.136783 -0.962485" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.081642 0.0341798 0.001" pos="0.0695721 -0.539192 0.806672" quat="0.40421 0.381626 0.0633898 0.828829" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0971124 0.0378074 0.001" pos="-0.166666 -0.550219 0.511899" quat="0.25045 -0.285329 0.0456635 0.924001" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.121668 0.0448609 0.001" pos="0.116212 -0.252375 0.69511" quat="0.488879 -0.0497487 -0.163358 0.855474" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.078759 0.025557 0.001" pos="0.0121594 -0.470656 0.602857" quat="0.598483 0.363519 0.256219 0.666351" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0641463 0.0248384 0.001" pos="-0.0700465 -0.8009 0.511974" quat="0.751881 -0.0311476 -0.144924 -0.642419" material="leaf"/>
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
    <body name="avocado" pos="0.0431272 -0.341278 0.57901" quat="0.997245 -0.0599591 -0.0436685 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195127 0.0195127 0.0284369" pos="0 0 -0.00647546" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148648 0.0148648 0.0263966" pos="0 0 0.00851567" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0329123 7.95604e-05 -0.000621243 0.0644967" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="7.95604e-05 -0.000621243 0.0644967 0.000318242 -0.00248497 0.096081" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000318242 -0.00248497 0.096081 0.000716044 -0.00559119 0.127665" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0191612 -0.00937436 0.573975" xyaxes="-0.997403 -0.0720202 0 -0.00108958 0.0150895 0.999886" fovy="69.4"/>
  </worldbody>
</mujoco>
