<mujoco model="hard-v2-003">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.280377" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.280377 0.0826848 -0.456389 0.452348" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0826848 -0.456389 0.452348 0.159098 -0.355199 0.510368" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.159098 -0.355199 0.510368 0.196802 -0.316997 0.505604" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.159098 -0.355199 0.510368 0.203329 -0.317935 0.516769" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0826848 -0.456389 0.452348 0.0874325 -0.381451 0.54658" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0874325 -0.381451 0.54658 0.0546013 -0.324697 0.611491" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0874325 -0.381451 0.54658 0.0872385 -0.310079 0.57375" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0826848 -0.456389 0.452348 0.161912 -0.391698 0.514672" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.161912 -0.391698 0.514672 0.180676 -0.331959 0.560764" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.161912 -0.391698 0.514672 0.201274 -0.324579 0.523752" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.280377 -0.0682142 -0.543635 0.52373" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0682142 -0.543635 0.52373 -0.125806 -0.616436 0.656411" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.125806 -0.616436 0.656411 -0.181412 -0.677845 0.709144" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.125806 -0.616436 0.656411 -0.183514 -0.600548 0.739339" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0682142 -0.543635 0.52373 -0.21803 -0.52469 0.644382" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.21803 -0.52469 0.644382 -0.275523 -0.541776 0.782132" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.21803 -0.52469 0.644382 -0.339643 -0.530422 0.711108" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.21803 -0.52469 0.644382 -0.294408 -0.451067 0.704845" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.280377 0.068854 -0.630025 0.4353" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.068854 -0.630025 0.4353 0.161765 -0.635817 0.546161" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.161765 -0.635817 0.546161 0.232087 -0.673029 0.618085" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.161765 -0.635817 0.546161 0.225548 -0.672118 0.62632" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.161765 -0.635817 0.546161 0.187789 -0.625339 0.640126" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.068854 -0.630025 0.4353 0.118755 -0.647196 0.557296" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.118755 -0.647196 0.557296 0.200957 -0.669345 0.610729" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.118755 -0.647196 0.557296 0.191343 -0.650409 0.621288" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.118755 -0.647196 0.557296 0.153733 -0.609852 0.630992" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.068854 -0.630025 0.4353 0.160955 -0.754039 0.455279" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.160955 -0.754039 0.455279 0.235018 -0.815108 0.531489" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.160955 -0.754039 0.455279 0.197379 -0.844329 0.438003" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.160955 -0.754039 0.455279 0.252246 -0.822825 0.435526" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.21803 -0.52469 0.644382 -0.033508 -0.371553 0.644059" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0673059 0.0250462 0.001" pos="-0.345366 -0.43871 0.646085" quat="0.0974349 -0.347792 -0.123146 0.924328" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.108877 0.0400996 0.001" pos="0.0318828 -0.218976 0.552432" quat="0.635191 -0.035066 0.325441 0.699564" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0637764 0.021511 0.001" pos="0.13988 -0.874503 0.434874" quat="0.457475 0.121893 -0.0974692 -0.875419" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119815 0.05 0.001" pos="-0.225325 -0.492479 0.680272" quat="0.49396 -0.0964847 0.00814761 0.864076" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100049 0.0401449 0.001" pos="0.219802 -0.258542 0.603964" quat="0.550642 0.560014 -0.0751881 0.61443" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.122922 0.0464435 0.001" pos="-0.39817 -0.417039 0.620595" quat="0.17139 -0.307352 0.116531 0.928752" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0779993 0.0308704 0.001" pos="0.186153 -0.72195 0.680481" quat="0.610928 -0.314426 -0.155658 -0.7097" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0762335 0.0311867 0.001" pos="0.11037 -0.532381 0.63197" quat="0.526125 -0.0873242 -0.233564 0.813029" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0408072 0.0153182 0.001" pos="0.269136 -0.695703 0.585116" quat="0.904963 0.21279 0.220482 -0.295213" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.122206 0.0453347 0.001" pos="-0.416786 -0.570943 0.612082" quat="0.168011 0.347575 0.011555 -0.922405" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0662944 0.0247698 0.001" pos="-0.318165 -0.474014 0.796233" quat="0.485217 -0.0479599 -0.261079 0.833128" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0874981 0.038008 0.001" pos="0.280454 -0.896849 0.486182" quat="0.805052 -0.198592 -0.161508 -0.535133" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115304 0.0477331 0.001" pos="0.199988 -0.872648 0.314721" quat="0.613179 0.383395 0.458627 -0.516411" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0644325 0.0267744 0.001" pos="-0.232138 -0.470374 0.767906" quat="0.76903 0.184595 -0.205033 0.57661" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0678646 0.0253856 0.001" pos="-0.272027 -0.467573 0.818851" quat="0.643076 0.327944 0.00835478 0.69198" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0467392 0.0200907 0.001" pos="-0.230283 -0.48906 0.761526" quat="0.763058 -0.309841 -0.48882 0.287742" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0954442 0.0371952 0.001" pos="0.269355 -0.584541 0.610562" quat="0.889014 -0.186461 -0.095833 0.407066" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0796758 0.0351738 0.001" pos="-0.13913 -0.627637 0.818458" quat="0.849935 -0.109582 -0.46223 -0.227916" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.123499 0.05 0.001" pos="0.366745 -0.772349 0.379135" quat="0.914573 0.289481 0.259498 0.111436" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0816343 0.0340594 0.001" pos="-0.121341 -0.726918 0.752533" quat="0.855451 -0.109263 -0.283215 -0.419588" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.050484 0.0176564 0.001" pos="-0.255875 -0.432173 0.743055" quat="0.819117 0.00554823 -0.473087 0.324355" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.112899 0.0370872 0.001" pos="0.18796 -0.259425 0.396802" quat="0.581563 -0.397649 0.297547 0.644302" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11602 0.0430907 0.001" pos="0.215754 -0.571687 0.67811" quat="0.766962 0.268766 -0.236847 0.532388" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0614715 0.0261724 0.001" pos="-0.176102 -0.527752 0.737488" quat="0.657933 0.228152 0.124714 0.706765" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0749528 0.0228551 0.001" pos="0.262635 -0.610078 0.589194" quat="0.929015 0.0665873 0.135797 0.337723" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0982603 0.0347263 0.001" pos="0.162683 -0.244806 0.520127" quat="0.905762 -0.11249 0.218474 0.345269" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118425 0.0448748 0.001" pos="0.309639 -0.641012 0.528892" quat="0.983416 -0.0358298 0.174073 0.0361732" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0695141 0.0263074 0.001" pos="0.185375 -0.676471 0.67902" quat="0.161377 -0.544656 -0.108111 -0.815855" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0914377 0.0373385 0.001" pos="0.196067 -0.277652 0.433593" quat="0.529193 -0.478512 0.171395 0.679415" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.106266 0.0413395 0.001" pos="0.251228 -0.820253 0.325455" quat="0.741408 0.257142 0.544343 -0.29645" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.109073 0.0479706 0.001" pos="0.17468 -0.914453 0.527809" quat="0.5229 -0.256442 0.246258 -0.774707" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0969395 0.0415197 0.001" pos="-0.270628 -0.443823 0.805156" quat="0.718254 0.192925 -0.60729 0.279445" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120557 0.0368842 0.001" pos="-0.37599 -0.452614 0.783195" quat="0.346232 0.0471527 0.0652551 0.934688" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.120178 0.0407263 0.001" pos="-0.0199751 -0.263915 0.64192" quat="0.13221 0.293183 0.161692 0.932963" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0701643 0.0304728 0.001" pos="0.299796 -0.806244 0.366845" quat="0.869494 0.152131 0.468981 0.0299007" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.064991 0.0229168 0.001" pos="-0.151672 -0.747398 0.694507" quat="0.7568 0.280364 -0.135327 -0.574749" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.110784 0.0356179 0.001" pos="0.0568116 -0.229448 0.482128" quat="0.48962 -0.373261 0.154825 0.772643" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.121312 0.0484356 0.001" pos="0.170636 -0.229654 0.501933" quat="0.897232 0.0296996 0.304151 0.318723" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0819354 0.0256721 0.001" pos="-0.283699 -0.462649 0.790983" quat="0.0309618 0.695901 -0.020791 0.717168" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0878176 0.034174 0.001" pos="0.311412 -0.608056 0.625672" quat="0.800096 0.49558 0.143457 0.30605" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0645336 0.0236223 0.001" pos="0.272226 -0.617084 0.601777" quat="0.875172 0.388979 0.115633 0.263435" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0739889 0.0299436 0.001" pos="0.284853 -0.811772 0.460923" quat="0.949923 0.136899 0.244665 -0.137999" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0491247 0.020818 0.001" pos="0.144639 -0.311827 0.517634" quat="0.497546 -0.0921241 -0.15292 0.848868" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105627 0.0329341 0.001" pos="0.275907 -0.721007 0.571134" quat="0.686646 0.562137 -0.0401826 0.459242" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0631558 0.0271968 0.001" pos="-0.342197 -0.503951 0.774492" quat="0.246421 0.00801448 0.106535 0.963256" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0839515 0.0344684 0.001" pos="0.146352 -0.260502 0.507706" quat="0.412331 -0.418427 -0.243408 0.771786" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.101866 0.0313877 0.001" pos="0.281362 -0.740317 0.556188" quat="0.869453 -0.228429 0.322705 -0.296197" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0484204 0.015 0.001" pos="0.227033 -0.604467 0.579771" quat="0.811164 -0.455856 -0.247802 0.26982" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0415566 0.015 0.001" pos="-0.243329 -0.495042 0.782228" quat="0.739068 -0.349048 -0.50769 0.272388" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0737544 0.0283262 0.001" pos="0.304071 -0.777708 0.396167" quat="0.89219 0.322668 0.304873 0.0832731" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124763 0.0386787 0.001" pos="-0.211727 -0.661686 0.76529" quat="0.798183 -0.0491487 -0.155108 -0.580026" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109647 0.0462221 0.001" pos="-0.329902 -0.650134 0.766631" quat="0.493036 -0.142707 0.272183 -0.81392" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101262 0.0410194 0.001" pos="0.226604 -0.788234 0.62059" quat="0.670223 0.235243 -0.200103 -0.674848" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0419786 0.015 0.001" pos="-0.227982 -0.589839 0.708542" quat="0.112287 -0.185431 -0.00889584 0.97618" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0985166 0.036904 0.001" pos="-0.336845 -0.440821 0.64215" quat="0.334801 -0.304051 -0.344353 0.822729" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0726926 0.0235191 0.001" pos="-0.342965 -0.574794 0.784043" quat="0.566352 -0.370334 -0.324563 -0.660876" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0608543 0.02629 0.001" pos="-0.320421 -0.589746 0.659474" quat="0.433755 0.235696 -0.163913 -0.854071" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.111954 0.0347807 0.001" pos="0.154686 -0.906291 0.335752" quat="0.537301 0.207758 0.499243 -0.647225" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0546512 0.0189622 0.001" pos="-0.220217 -0.570306 0.805747" quat="0.835589 -0.389599 -0.177135 -0.344424" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0933052 0.0378042 0.001" pos="0.26472 -0.591803 0.67469" quat="0.757374 0.335175 -0.1543 0.538733" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0755248 0.0252889 0.001" pos="-0.268391 -0.661909 0.692291" quat="0.0879418 -0.08506 0.0499388 0.99123" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10292 0.0395575 0.001" pos="0.230098 -0.597996 0.699977" quat="0.788158 0.0486822 -0.454694 0.411935" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0795689 0.0244712 0.001" pos="-0.303782 -0.631968 0.785304" quat="0.586008 0.0847676 -0.143323 -0.793011" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0529043 0.0237093 0.001" pos="0.255213 -0.350544 0.509235" quat="0.952003 -0.251496 0.0851929 -0.152255" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.102475 0.0457976 0.001" pos="-0.400695 -0.439176 0.677845" quat="0.267978 -0.369935 -0.526248 0.717217" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0472498 0.0182568 0.001" pos="0.222834 -0.873627 0.521017" quat="0.650971 0.0660499 0.0114082 -0.756138" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0421722 0.015196 0.001" pos="-0.235013 -0.616329 0.721975" quat="0.171512 0.0913345 0.286404 -0.938198" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.08338 0.03212 0.001" pos="0.203893 -0.766331 0.643121" quat="0.62154 -0.0777375 -0.0449365 -0.778219" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11294 0.0356222 0.001" pos="0.307979 -0.841555 0.436722" quat="0.900583 0.255638 0.231975 -0.264174" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0854254 0.0259485 0.001" pos="0.279401 -0.323994 0.564858" quat="0.995414 0.0722238 -0.0275729 0.0563354" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0947277 0.0339889 0.001" pos="0.265226 -0.312768 0.440305" quat="0.888231 -0.167026 0.387214 0.182244" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0843927 0.0286747 0.001" pos="0.20771 -0.540525 0.588958" quat="0.74278 0.488707 0.389166 0.240817" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0471284 0.0182688 0.001" pos="0.0938553 -0.310471 0.511428" quat="0.526658 -0.524397 0.0513565 0.667085" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0922456 0.0403251 0.001" pos="0.233613 -0.563143 0.589659" quat="0.786624 -0.412113 -0.143904 0.436665" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0848157 0.0313464 0.001" pos="0.23133 -0.535857 0.641806" quat="0.841153 0.110499 0.0521597 0.526812" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.101549 0.0397545 0.001" pos="0.299309 -0.315782 0.461339" quat="0.959189 -0.0230257 0.278043 0.0460224" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0871646 0.0388699 0.001" pos="-0.365921 -0.571174 0.751881" quat="0.11977 0.129745 -0.305719 -0.935605" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0587362 0.0207226 0.001" pos="-0.306076 -0.471462 0.769431" quat="0.468523 -0.393406 -0.496254 -0.615995" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0538133 0.0172541 0.001" pos="0.257872 -0.614323 0.600832" quat="0.879594 -0.311843 -0.18097 0.310353" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0505507 0.0192993 0.001" pos="0.300182 -0.797383 0.403228" quat="0.89705 0.301917 0.310967 0.0862981" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0586247 0.0234003 0.001" pos="0.289609 -0.630695 0.610022" quat="0.926248 -0.24516 -0.0459294 0.282581" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0450124 0.0167159 0.001" pos="0.102756 -0.581306 0.621649" quat="0.315604 0.294931 0.29876 0.850971" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.121064 0.05 0.001" pos="-0.0130643 -0.227273 0.544833" quat="0.437273 -0.245232 0.0768488 0.861828" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0912194 0.0302118 0.001" pos="0.222537 -0.267156 0.427224" quat="0.705566 -0.327136 0.353416 0.519861" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0894077 0.0299255 0.001" pos="-0.21167 -0.49419 0.849655" quat="0.834766 0.330084 -0.241635 0.368541" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0958037 0.0316306 0.001" pos="0.211958 -0.289917 0.46743" quat="0.830372 -0.0628333 0.318187 0.453091" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0611331 0.0196247 0.001" pos="0.234243 -0.311886 0.581452" quat="0.844102 -0.229136 -0.480193 0.066355" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.043551 0.0152972 0.001" pos="0.201883 -0.845994 0.563054" quat="0.504342 -0.110436 -0.480235 -0.709097" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101486 0.0444067 0.001" pos="-0.375269 -0.433949 0.675626" quat="0.363499 -0.303358 -0.414956 0.776952" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.104065 0.0327328 0.001" pos="0.229304 -0.782573 0.594019" quat="0.719627 -0.335628 0.326333 -0.512832" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.099152 0.0398419 0.001" pos="-0.303013 -0.418352 0.59814" quat="0.391226 -0.368328 0.0508463 0.841838" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0503045 0.0156549 0.001" pos="0.20891 -0.856312 0.421718" quat="0.638919 0.204419 0.0237584 -0.741236" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0840136 0.0310186 0.001" pos="0.0902478 -0.24472 0.574195" quat="0.800631 -0.0708977 0.0994017 0.586585" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119958 0.0499095 0.001" pos="0.255718 -0.950049 0.457821" quat="0.728126 -0.103232 -0.00906824 -0.677564" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0756311 0.0279958 0.001" pos="0.0914307 -0.555692 0.668397" quat="0.361167 0.160764 -0.169519 0.902761" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123212 0.0479902 0.001" pos="-0.306404 -0.622778 0.686685" quat="0.066757 0.159735 -0.0484636 -0.983707" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0976625 0.0341873 0.001" pos="-0.386496 -0.434808 0.642009" quat="0.165292 -0.252962 0.304903 0.903174" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0756384 0.0289309 0.001" pos="0.231362 -0.596124 0.661979" quat="0.788821 0.0759831 -0.354417 0.496363" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0704515 0.0224718 0.001" pos="0.32618 -0.792475 0.405282" quat="0.928208 0.266522 0.226882 0.126174" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0744482 0.0231654 0.001" pos="0.137225 -0.825116 0.381828" quat="0.517659 0.208521 0.465128 -0.687172" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0599884 0.0231338 0.001" pos="0.179699 -0.727121 0.600464" quat="0.619812 -0.114651 0.0100807 -0.776264" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.06744 0.0296472 0.001" pos="-0.250681 -0.647299 0.729378" quat="0.302983 0.0288579 0.109272 -0.946271" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.09143 0.0335121 0.001" pos="0.241089 -0.31469 0.423958" quat="0.838206 0.220439 0.497332 -0.0384422" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0557168 0.0200034 0.001" pos="0.169895 -0.907645 0.453386" quat="0.552377 0.0236245 -0.231136 -0.800561" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0814844 0.0306814 0.001" pos="-0.344365 -0.612922 0.675094" quat="0.513666 -0.0706783 0.254871 -0.816206" material="leaf"/>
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
    <body name="avocado" pos="-0.0299732 -0.362143 0.556965" quat="0.996663 0.0663979 -0.0474774 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184778 0.0184778 0.0204139" pos="0 0 -0.00626961" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0129021 0.0129021 0.0184386" pos="0 0 0.00824496" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0246836 0.000531419 0.000246952 0.0456267" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000531419 0.000246952 0.0456267 0.00212568 0.000987807 0.0665699" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00212568 0.000987807 0.0665699 0.00478277 0.00222256 0.087513" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0812001 0.0115682 0.543294" xyaxes="-0.98782 -0.155599 0 -0.00534242 0.0339164 0.99941" fovy="69.4"/>
  </worldbody>
</mujoco>
