<mujoco model="hard-v2-127">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.332904" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.332904 0.0868464 -0.555758 0.464753" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0868464 -0.555758 0.464753 0.123946 -0.562086 0.586007" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.123946 -0.562086 0.586007 0.179105 -0.595718 0.664277" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.123946 -0.562086 0.586007 0.125946 -0.546448 0.663241" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.123946 -0.562086 0.586007 0.185048 -0.538417 0.637232" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0868464 -0.555758 0.464753 0.146593 -0.513947 0.550555" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.146593 -0.513947 0.550555 0.195472 -0.511602 0.605013" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.146593 -0.513947 0.550555 0.195441 -0.465682 0.584142" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.146593 -0.513947 0.550555 0.173323 -0.51192 0.630071" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.332904 0.0822019 -0.459631 0.466704" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0822019 -0.459631 0.466704 0.168048 -0.437762 0.519363" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.168048 -0.437762 0.519363 0.232022 -0.420133 0.52954" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.168048 -0.437762 0.519363 0.209744 -0.402594 0.579253" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0822019 -0.459631 0.466704 0.091292 -0.385741 0.563366" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.091292 -0.385741 0.563366 0.133534 -0.343086 0.621682" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.091292 -0.385741 0.563366 0.125172 -0.322057 0.601068" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.091292 -0.385741 0.563366 0.136346 -0.31923 0.61619" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.332904 -0.00636023 -0.438203 0.495645" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.00636023 -0.438203 0.495645 -0.0815042 -0.372837 0.581514" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0815042 -0.372837 0.581514 -0.095369 -0.294223 0.637606" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.0815042 -0.372837 0.581514 -0.155011 -0.334271 0.63533" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.00636023 -0.438203 0.495645 0.050483 -0.366687 0.591425" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.050483 -0.366687 0.591425 0.0514263 -0.330476 0.686023" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.050483 -0.366687 0.591425 0.108674 -0.322579 0.627967" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.050483 -0.366687 0.591425 0.0675796 -0.337586 0.664275" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.332904 -0.0636068 -0.539024 0.539475" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0636068 -0.539024 0.539475 -0.11575 -0.478784 0.675662" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.11575 -0.478784 0.675662 -0.173105 -0.468029 0.758552" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.11575 -0.478784 0.675662 -0.118433 -0.477917 0.795336" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.11575 -0.478784 0.675662 -0.193762 -0.430428 0.747816" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0636068 -0.539024 0.539475 -0.170334 -0.559509 0.636266" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.170334 -0.559509 0.636266 -0.250663 -0.520074 0.68698" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.170334 -0.559509 0.636266 -0.250153 -0.54327 0.681186" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.170334 -0.559509 0.636266 -0.21235 -0.596703 0.72178" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.332904 -0.0153241 -0.634114 0.590574" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0153241 -0.634114 0.590574 -0.0146422 -0.629175 0.81493" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0146422 -0.629175 0.81493 -0.0852332 -0.59988 0.973442" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0146422 -0.629175 0.81493 0.0132654 -0.665983 0.960896" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0146422 -0.629175 0.81493 -0.0658965 -0.635616 0.968073" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.0153241 -0.634114 0.590574 -0.0368841 -0.785707 0.726263" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0368841 -0.785707 0.726263 -0.0717559 -0.842705 0.77062" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0368841 -0.785707 0.726263 -0.0817278 -0.814956 0.821745" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0368841 -0.785707 0.726263 -0.0623106 -0.847494 0.761176" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="0.0511317 -0.341786 0.656477 -0.0174791 -0.351732 0.660968" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.074768 0.0329825 0.001" pos="-0.15972 -0.379768 0.813642" quat="0.823598 -0.106271 -0.481367 0.280497" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0651429 0.0239558 0.001" pos="-0.202606 -0.334232 0.575604" quat="-0.0323753 -0.319338 -0.257521 0.911404" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0965085 0.0291774 0.001" pos="0.0763599 -0.506752 0.6763" quat="0.130066 0.275143 -0.330542 0.893376" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0476339 0.0190703 0.001" pos="-0.168957 -0.602132 0.76662" quat="0.755963 -0.524327 -0.292861 -0.260448" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0900401 0.0274923 0.001" pos="0.0602034 -0.74616 0.915924" quat="0.774895 0.396706 -0.188675 -0.454492" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.071286 0.0301353 0.001" pos="0.135148 -0.382732 0.693285" quat="0.944043 0.0178848 -0.18325 -0.273647" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106446 0.0437438 0.001" pos="0.0577175 -0.638214 0.689171" quat="0.428728 -0.195124 -0.100737 -0.87634" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0514761 0.0164977 0.001" pos="0.234171 -0.516578 0.608813" quat="0.997646 0.043258 0.041015 -0.0338887" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0402125 0.015 0.001" pos="0.0481964 -0.280943 0.665611" quat="0.668149 -0.159824 -0.078612 0.722394" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0491312 0.0191516 0.001" pos="-0.0862009 -0.531739 0.765139" quat="0.731743 -0.455682 0.127167 -0.490646" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0933 0.0324748 0.001" pos="-0.0307904 -0.528994 0.902466" quat="0.626465 0.337205 0.113196 0.693557" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0704721 0.0286313 0.001" pos="0.0888654 -0.616396 0.687976" quat="0.496113 -0.197288 -0.111636 -0.838145" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0486519 0.0203276 0.001" pos="-0.0594607 -0.459151 0.787529" quat="0.882059 0.425317 -0.0547983 0.195128" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0724967 0.0320582 0.001" pos="-0.215785 -0.373582 0.690559" quat="0.514105 -0.148486 0.244976 0.808477" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118011 0.0442137 0.001" pos="0.0347279 -0.59321 1.04402" quat="0.902911 -0.251012 -0.339077 0.0822855" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0800839 0.0311909 0.001" pos="0.161264 -0.554162 0.680141" quat="0.239698 -0.532618 0.0538081 -0.809918" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0527857 0.0205812 0.001" pos="0.187966 -0.339969 0.578973" quat="0.597632 -0.0513199 -0.113667 0.792011" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.101916 0.0406504 0.001" pos="-0.168946 -0.590641 0.94815" quat="0.159569 -0.111257 -0.468672 0.861688" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110903 0.0365739 0.001" pos="0.116959 -0.403831 0.632127" quat="0.573763 -0.0843367 -0.428002 0.693179" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0786157 0.0310459 0.001" pos="0.0884473 -0.696234 0.91258" quat="0.908115 -0.35054 0.0989282 -0.20655" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.102857 0.0329786 0.001" pos="0.188518 -0.307421 0.546485" quat="0.929424 -0.0640606 0.344154 0.116724" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116988 0.0401521 0.001" pos="-0.218765 -0.436551 0.654953" quat="0.311544 -0.250149 0.239572 -0.884857" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.122774 0.0495518 0.001" pos="0.0398339 -0.609879 1.01335" quat="0.922051 0.130862 -0.360715 0.0508093" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0884473 0.0369058 0.001" pos="0.0765582 -0.23782 0.638534" quat="0.457777 -0.03826 -0.305622 0.834009" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106841 0.0374063 0.001" pos="0.206538 -0.460194 0.651481" quat="0.909187 0.0794351 -0.00489329 0.408712" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0897257 0.0278148 0.001" pos="-0.175986 -0.393599 0.818696" quat="0.352751 0.317474 0.392766 0.787726" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0905266 0.0345198 0.001" pos="-0.21921 -0.49326 0.771515" quat="0.0876164 -0.0991365 -0.14906 -0.979937" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0830514 0.0315105 0.001" pos="-0.0301736 -0.388488 0.667119" quat="0.15182 -0.253014 0.118912 -0.948048" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.115664 0.0438816 0.001" pos="0.127654 -0.44627 0.681377" quat="0.865162 -0.147573 -0.200373 -0.435393" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0624659 0.0192344 0.001" pos="0.284506 -0.419215 0.567622" quat="0.952317 0.275031 0.0427309 -0.124994" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0843466 0.02871 0.001" pos="-0.0147801 -0.363969 0.703517" quat="0.0705244 -0.322432 0.0823809 -0.94036" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0810497 0.0300502 0.001" pos="0.0981173 -0.232526 0.600485" quat="0.490133 0.246507 0.502761 0.668008" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0484263 0.015452 0.001" pos="0.138294 -0.462066 0.635486" quat="0.444901 0.286068 0.0737947 0.845448" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0989365 0.0381585 0.001" pos="-0.265958 -0.370734 0.682964" quat="0.297867 -0.307321 0.0232865 0.903486" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0978447 0.0341867 0.001" pos="0.0481069 -0.560605 0.956088" quat="0.823205 0.143566 -0.161482 0.525019" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0905229 0.0303855 0.001" pos="0.271881 -0.557883 0.5837" quat="0.960727 -0.0997399 0.251613 -0.0612126" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.078325 0.0275464 0.001" pos="0.290216 -0.453191 0.4645" quat="0.836189 0.335512 0.285735 -0.326459" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103259 0.0453292 0.001" pos="-0.295747 -0.460406 0.702055" quat="0.112463 0.173487 -0.00322233 -0.978388" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0484915 0.0194244 0.001" pos="0.0550948 -0.621782 0.969537" quat="0.800833 -0.452329 -0.320715 0.22629" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0895123 0.0297629 0.001" pos="-0.00432302 -0.814126 0.888205" quat="0.923765 0.018662 -0.382505 0.000284756" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0951245 0.0335126 0.001" pos="0.226846 -0.317364 0.572086" quat="0.950186 0.181434 0.236692 0.0905794" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0584593 0.0258906 0.001" pos="0.178739 -0.340158 0.558921" quat="0.932809 -0.277771 0.173626 0.150213" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103711 0.0416505 0.001" pos="-0.204774 -0.576654 0.78843" quat="0.577619 -0.137656 -0.0617505 -0.802243" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.109514 0.0432932 0.001" pos="0.299576 -0.453198 0.433576" quat="0.834269 0.320251 0.347813 -0.283654" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0711963 0.0268388 0.001" pos="-0.160317 -0.7965 0.799593" quat="0.0966995 -0.036049 0.23109 0.967444" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.117289 0.0432843 0.001" pos="-0.264271 -0.400213 0.607957" quat="0.263155 -0.051961 0.512261 -0.815866" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0898477 0.0345833 0.001" pos="-0.113696 -0.838869 0.850867" quat="0.107768 0.48968 -0.122146 0.856551" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0567897 0.0174241 0.001" pos="0.235417 -0.476899 0.624836" quat="0.944598 0.207868 0.0820384 0.240408" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0824968 0.0300177 0.001" pos="-0.0184317 -0.621961 1.0404" quat="0.890085 -0.218836 -0.340375 -0.20977" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0974725 0.0298746 0.001" pos="-0.0175299 -0.536569 0.965693" quat="0.797641 0.0689948 -0.215663 0.559015" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0811292 0.0244687 0.001" pos="-0.228924 -0.506411 0.770351" quat="0.639499 0.347241 -0.513888 0.454294" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0933558 0.0327752 0.001" pos="-0.030198 -0.746668 0.878531" quat="0.778605 0.287397 -0.295869 0.472905" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0589389 0.0189903 0.001" pos="0.127842 -0.276359 0.595644" quat="0.678514 -0.176082 0.0136606 0.713041" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0913197 0.0285808 0.001" pos="-0.0628741 -0.930745 0.714599" quat="0.709916 0.162882 0.200617 -0.655165" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0893744 0.0318186 0.001" pos="-0.0167116 -0.283711 0.691041" quat="0.235602 0.209438 0.219319 0.923324" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.105037 0.0351458 0.001" pos="0.150063 -0.489213 0.739398" quat="0.404376 0.447449 -0.225293 0.765188" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.040715 0.015 0.001" pos="-0.144219 -0.525188 0.74988" quat="0.494671 -0.109946 -0.048755 -0.860718" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0467189 0.0198681 0.001" pos="-0.235736 -0.639944 0.687699" quat="0.460439 0.190648 -0.0339559 -0.866312" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100891 0.0410849 0.001" pos="-0.207892 -0.35781 0.664702" quat="0.498736 -0.238107 0.0749519 0.83003" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0578259 0.0229827 0.001" pos="-0.0982502 -0.497263 0.761321" quat="0.83466 -0.215574 -0.417424 -0.287449" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0978022 0.0360267 0.001" pos="0.137631 -0.368591 0.714588" quat="0.783026 -0.303117 -0.417196 -0.347762" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0429319 0.0178866 0.001" pos="-0.0783817 -0.580816 0.982116" quat="0.549252 0.30094 0.19316 0.755279" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0516551 0.0159101 0.001" pos="-0.0880537 -0.535048 0.79202" quat="0.738497 -0.423121 0.116976 -0.511769" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0767524 0.0269954 0.001" pos="0.136871 -0.585048 0.745029" quat="0.228333 0.466594 -0.271812 0.810107" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0639613 0.0222945 0.001" pos="0.166158 -0.532772 0.699409" quat="0.509152 0.512965 -0.0322411 0.690356" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.102963 0.0457773 0.001" pos="-0.299331 -0.443985 0.641505" quat="0.511994 -0.162895 0.0576259 0.841431" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0749262 0.0320606 0.001" pos="9.12289e-05 -0.902583 0.795203" quat="0.918022 0.0647781 -0.228496 -0.317534" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0680767 0.022002 0.001" pos="0.121591 -0.272676 0.568048" quat="0.808503 -0.0280733 0.370602 0.456278" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0806245 0.0328525 0.001" pos="-0.139477 -0.675522 0.980178" quat="0.391699 -0.201833 0.229915 -0.867741" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0912845 0.0330767 0.001" pos="-0.109085 -0.580334 0.822162" quat="0.737439 0.012732 -0.182359 -0.650205" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0700228 0.0231352 0.001" pos="0.248761 -0.54723 0.669356" quat="0.936034 0.182949 0.0266205 0.299434" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0749006 0.025938 0.001" pos="-0.142286 -0.519288 0.82567" quat="0.80787 -0.136926 -0.391024 -0.419163" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0494009 0.0204382 0.001" pos="-0.00914466 -0.327726 0.650005" quat="0.175896 0.0489999 -0.197401 0.963168" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0714316 0.0292186 0.001" pos="-0.101396 -0.676498 0.869438" quat="0.349026 0.0133338 -0.141961 -0.926202" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0734865 0.0297451 0.001" pos="0.108777 -0.410419 0.677638" quat="0.874319 -0.0796373 -0.233426 -0.418014" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0440089 0.0190544 0.001" pos="0.123688 -0.288346 0.570056" quat="0.682368 0.198707 0.51831 0.475652" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0628108 0.0202086 0.001" pos="-0.25074 -0.442264 0.686996" quat="0.6897 -0.154343 -0.154638 0.690348" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0792377 0.0337676 0.001" pos="-0.323876 -0.579061 0.690385" quat="0.32517 -0.0642905 0.126031 -0.935012" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0727754 0.0258402 0.001" pos="0.105606 -0.555227 0.654847" quat="0.396302 -0.0345978 -0.627959 -0.668891" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100072 0.042715 0.001" pos="-0.228787 -0.702895 0.688465" quat="0.628985 0.104513 0.0309433 -0.769739" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0982884 0.037993 0.001" pos="0.102735 -0.252756 0.522243" quat="0.669572 -0.0750796 0.359087 0.645827" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0577262 0.0227935 0.001" pos="0.0511894 -0.38846 0.713593" quat="0.53602 -0.316223 -0.183684 -0.760884" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.100835 0.0417843 0.001" pos="-0.280645 -0.49962 0.739703" quat="0.264843 -0.0970249 0.306663 -0.909067" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0849663 0.0281468 0.001" pos="-0.252595 -0.521325 0.773662" quat="0.539218 0.0891592 -0.355898 0.758044" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0801293 0.029876 0.001" pos="-0.135241 -0.279124 0.558468" quat="0.445258 -0.386691 -0.19455 0.783815" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0585342 0.0244927 0.001" pos="0.217112 -0.336896 0.551762" quat="0.541952 -0.535311 -0.301474 0.573449" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0454888 0.016378 0.001" pos="-0.13871 -0.280063 0.642851" quat="0.662032 0.361033 0.177781 0.632268" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0766996 0.0306178 0.001" pos="0.00620017 -0.700449 0.932978" quat="0.860639 0.126643 -0.307819 -0.38537" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11238 0.0348865 0.001" pos="-0.0708995 -0.33019 0.707065" quat="-0.024718 0.1407 0.326957 0.93418" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.107801 0.0416357 0.001" pos="0.122126 -0.628006 0.920727" quat="0.950403 -0.28833 -0.0884866 0.0759552" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0865216 0.0329638 0.001" pos="0.199487 -0.410083 0.638341" quat="0.925813 -0.175542 -0.123779 -0.311022" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0428685 0.0183829 0.001" pos="0.00792192 -0.602835 0.937598" quat="0.530303 0.508455 0.163496 0.658423" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.096802 0.0428682 0.001" pos="0.0201681 -0.91334 0.779957" quat="0.921919 -0.0193284 -0.110966 -0.370645" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0433125 0.0160052 0.001" pos="0.141965 -0.603509 0.652179" quat="0.719995 -0.356442 -0.0075558 -0.595399" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0893924 0.0271543 0.001" pos="-0.290273 -0.440937 0.631606" quat="0.504554 -0.236036 0.142937 0.818096" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0869401 0.0326137 0.001" pos="0.207692 -0.319426 0.561783" quat="0.904057 0.312176 0.277907 0.0894096" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0473893 0.0190965 0.001" pos="-0.147989 -0.351509 0.688937" quat="0.339048 -0.59878 -0.231254 -0.687772" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0521998 0.0206203 0.001" pos="-0.0750733 -0.898623 0.733499" quat="0.686948 0.05847 0.347988 -0.635286" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0996624 0.0435331 0.001" pos="-0.0689377 -0.228655 0.554173" quat="0.68409 -0.355796 0.0810156 0.631559" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0530146 0.0231958 0.001" pos="0.229658 -0.609051 0.624571" quat="0.966036 0.0673332 0.194105 -0.156726" material="leaf"/>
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
    <body name="avocado" pos="-0.0211053 -0.351404 0.569386" quat="0.996527 0.038429 0.073878 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217992 0.0217992 0.0274321" pos="0 0 -0.00302506" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0190186 0.0190186 0.026479" pos="0 0 0.00397816" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0284572 -0.00110002 0.000745333 0.049262" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00110002 0.000745333 0.049262 -0.00440008 0.00298133 0.0700669" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00440008 0.00298133 0.0700669 -0.00990019 0.00670799 0.0908717" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0325269 -0.0709751 0.60608" xyaxes="-0.992651 -0.121014 0 0.0177955 -0.145973 0.989129" fovy="69.4"/>
  </worldbody>
</mujoco>
