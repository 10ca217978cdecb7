<mujoco model="hard-v1-000">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.328551" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.328551 0.0697773 -0.472097 0.480163" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0697773 -0.472097 0.480163 0.0721379 -0.456493 0.582829" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0721379 -0.456493 0.582829 0.0862062 -0.400242 0.634392" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0721379 -0.456493 0.582829 0.104192 -0.433513 0.639664" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0697773 -0.472097 0.480163 0.0607751 -0.395596 0.555883" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0607751 -0.395596 0.555883 0.0473126 -0.318038 0.59079" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0607751 -0.395596 0.555883 0.0820275 -0.336484 0.589981" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.328551 -0.123627 -0.510064 0.588111" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.123627 -0.510064 0.588111 -0.151374 -0.425502 0.795139" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.151374 -0.425502 0.795139 -0.165429 -0.399635 0.826744" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.151374 -0.425502 0.795139 -0.164257 -0.427683 0.862705" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.123627 -0.510064 0.588111 -0.221628 -0.554379 0.745492" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.221628 -0.554379 0.745492 -0.313021 -0.523937 0.834411" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.221628 -0.554379 0.745492 -0.26626 -0.616222 0.872888" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.123627 -0.510064 0.588111 -0.219375 -0.387848 0.707417" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.219375 -0.387848 0.707417 -0.225042 -0.360773 0.719829" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.219375 -0.387848 0.707417 -0.226884 -0.371433 0.745343" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.219375 -0.387848 0.707417 -0.242218 -0.364658 0.715967" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.328551 0.0340788 -0.668897 0.535189" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0340788 -0.668897 0.535189 0.130689 -0.761595 0.644743" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.130689 -0.761595 0.644743 0.201278 -0.838216 0.685075" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.130689 -0.761595 0.644743 0.168562 -0.85579 0.73196" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.130689 -0.761595 0.644743 0.161692 -0.80338 0.736296" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0340788 -0.668897 0.535189 0.131368 -0.775793 0.633489" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.131368 -0.775793 0.633489 0.163506 -0.810429 0.739993" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.131368 -0.775793 0.633489 0.138255 -0.841073 0.732629" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.131368 -0.775793 0.633489 0.150061 -0.827031 0.754678" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0340788 -0.668897 0.535189 0.0645573 -0.684898 0.701219" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0645573 -0.684898 0.701219 0.133303 -0.682109 0.783753" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0645573 -0.684898 0.701219 0.12773 -0.699414 0.78832" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.13804 -0.466137 0.695654 0.0016856 -0.378931 0.67876" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114486 0.0458359 0.001" pos="0.0644157 -0.795596 0.821405" quat="-0.131717 0.32715 0.427099 0.832592" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0425335 0.015 0.001" pos="0.178945 -0.851788 0.68427" quat="0.931392 0.0995607 0.0464598 -0.347042" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0870345 0.0335261 0.001" pos="0.086431 -0.312689 0.581995" quat="0.695574 -0.131445 0.243866 0.662894" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0953103 0.0424063 0.001" pos="-0.284972 -0.522322 0.913943" quat="0.514568 0.321406 -0.133446 0.783652" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0620246 0.0198558 0.001" pos="-0.188603 -0.499625 0.873137" quat="0.582734 0.0220472 -0.163367 -0.795768" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.119566 0.0466577 0.001" pos="0.243671 -0.894218 0.687605" quat="0.641648 -0.639827 0.383662 -0.178079" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0717327 0.0250158 0.001" pos="-0.293709 -0.54283 0.897449" quat="0.537829 -0.0438096 -0.581327 0.608999" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109842 0.0406463 0.001" pos="0.153645 -0.274211 0.603865" quat="0.895021 -0.329012 -0.191809 0.232158" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0684887 0.0246904 0.001" pos="0.193819 -0.853221 0.676756" quat="0.869313 0.111417 0.0924035 -0.472592" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.114426 0.0439911 0.001" pos="0.0550803 -0.317149 0.66542" quat="0.559448 0.0217536 -0.156311 0.813703" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0744207 0.0306625 0.001" pos="0.118827 -0.866773 0.670867" quat="0.553467 -0.0827325 -0.0156683 -0.828604" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0795395 0.0281122 0.001" pos="0.107634 -0.601065 0.809444" quat="0.671385 0.0797724 -0.287874 0.678239" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0799358 0.0297712 0.001" pos="0.245927 -0.807774 0.612232" quat="0.952061 -0.0671563 0.298245 -0.0109652" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0496941 0.0182713 0.001" pos="0.0063483 -0.283889 0.554169" quat="0.24647 -0.350218 -0.123624 0.895163" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0772897 0.024458 0.001" pos="-0.307477 -0.34756 0.759163" quat="0.107723 0.204405 -0.155909 0.960368" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0420075 0.015 0.001" pos="-0.301273 -0.472269 0.848228" quat="0.746459 0.0190583 -0.205465 0.632629" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.101944 0.0336141 0.001" pos="0.217911 -0.91112 0.718669" quat="0.837772 0.315639 -0.0701645 -0.439985" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0764725 0.0278281 0.001" pos="0.122134 -0.899762 0.708687" quat="0.579743 0.205288 -0.183456 -0.766876" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100449 0.0319933 0.001" pos="0.0641257 -0.813648 0.791753" quat="-0.0201419 -0.292585 0.17287 -0.940268" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0833936 0.0334752 0.001" pos="0.139469 -0.843871 0.825195" quat="0.0237229 0.592957 0.0700661 0.801829" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0736579 0.0234116 0.001" pos="0.123193 -0.619738 0.814099" quat="0.697771 0.246365 -0.119214 0.661973" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0783605 0.0241355 0.001" pos="-0.284265 -0.520902 0.923181" quat="0.767145 -0.25592 -0.564016 -0.16697" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.110083 0.0378194 0.001" pos="0.110062 -0.257473 0.500383" quat="0.77875 0.124822 0.497311 0.361454" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.110293 0.0349024 0.001" pos="-0.119829 -0.376564 0.810023" quat="0.873852 0.404153 -0.253258 0.0943566" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0490755 0.0200442 0.001" pos="0.0961158 -0.289066 0.620531" quat="0.900286 0.26516 -0.169152 0.300936" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0595052 0.0222052 0.001" pos="-0.253066 -0.673819 0.827572" quat="0.683643 0.211607 -0.0885921 -0.692825" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102202 0.04354 0.001" pos="0.0732803 -0.90191 0.770526" quat="0.230367 -0.239179 0.0928209 -0.938674" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0675692 0.0286426 0.001" pos="0.0785939 -0.742809 0.830499" quat="0.191401 -0.480003 0.252128 -0.818165" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0871636 0.0350074 0.001" pos="-0.21542 -0.566253 0.940894" quat="0.783382 -0.341107 -0.516767 0.0539465" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110664 0.0350036 0.001" pos="-0.381931 -0.656459 0.84736" quat="0.19016 0.0293329 0.351693 -0.916128" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0876624 0.028909 0.001" pos="-0.307373 -0.346234 0.638799" quat="-0.0216343 -0.426855 -0.254189 0.867591" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0664075 0.0269805 0.001" pos="0.101822 -0.873182 0.764183" quat="0.150985 -0.3136 0.140651 -0.926864" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.094994 0.0299729 0.001" pos="0.179155 -0.917876 0.621981" quat="0.680214 0.0191639 0.350064 -0.643737" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0514899 0.0186403 0.001" pos="0.0805959 -0.796623 0.71676" quat="0.0073747 0.239629 0.0109684 0.970775" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.107172 0.0420141 0.001" pos="0.0410301 -0.81827 0.803008" quat="-0.0386333 0.317181 0.39892 0.859515" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0614497 0.0275547 0.001" pos="0.104172 -0.749792 0.787576" quat="0.683867 -0.161137 -0.198888 -0.683231" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0770336 0.0252302 0.001" pos="-0.371828 -0.476985 0.78468" quat="0.290691 -0.259243 0.0117083 0.920953" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103483 0.0406063 0.001" pos="0.0642406 -0.797985 0.796085" quat="0.0389099 0.312889 -0.0132624 0.9489" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106112 0.0411882 0.001" pos="0.0579179 -0.318525 0.707302" quat="0.229742 0.589647 -0.168703 0.755694" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.114895 0.05 0.001" pos="0.243449 -0.711308 0.725827" quat="0.970818 0.0597567 0.194568 -0.126826" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100444 0.0338171 0.001" pos="-0.0284674 -0.258239 0.527475" quat="0.358636 -0.207768 0.25925 0.872354" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0759918 0.0305504 0.001" pos="0.147641 -0.841503 0.819353" quat="0.24868 0.568503 -0.194241 0.759759" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.106197 0.0415943 0.001" pos="-0.00260826 -0.317022 0.692547" quat="0.164919 0.506558 -0.146512 0.833508" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.118804 0.0464015 0.001" pos="0.29553 -0.838291 0.768708" quat="0.976162 0.151475 -0.130933 0.083784" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0934445 0.0355768 0.001" pos="0.125737 -0.741165 0.807494" quat="0.551564 0.313032 -0.184161 0.750915" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.040228 0.0176819 0.001" pos="-0.295834 -0.569994 0.864165" quat="0.32009 0.188702 -0.0465875 0.927234" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118683 0.0363448 0.001" pos="0.265995 -0.825034 0.57829" quat="0.839468 0.403474 0.276735 -0.236475" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0630175 0.0225264 0.001" pos="0.184185 -0.662118 0.755533" quat="0.955125 0.146961 0.148314 0.2101" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0925809 0.0300357 0.001" pos="0.0886728 -0.631165 0.853936" quat="0.574298 0.194317 -0.420524 0.674969" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0944561 0.0342727 0.001" pos="-0.00116137 -0.334812 0.642542" quat="0.313646 -0.0502745 -0.264644 0.910529" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.111428 0.0465557 0.001" pos="-0.193804 -0.297797 0.762097" quat="0.607256 -0.0692845 0.284078 0.738741" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123586 0.0384371 0.001" pos="-0.349918 -0.39825 0.799491" quat="0.536887 -0.224435 -0.150638 0.79918" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.123905 0.0426202 0.001" pos="0.304515 -0.879462 0.716115" quat="0.980238 -0.168841 0.0710491 -0.0746879" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10161 0.03097 0.001" pos="0.0698929 -0.794555 0.793394" quat="0.614446 -0.108796 -0.210422 -0.752557" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114629 0.0389035 0.001" pos="0.0445503 -0.772491 0.789092" quat="0.205503 0.272888 -0.163808 0.925455" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121301 0.0425168 0.001" pos="0.0735978 -0.897891 0.713073" quat="0.464634 -0.104727 0.0631607 -0.877017" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0500275 0.0174802 0.001" pos="0.148068 -0.835649 0.655738" quat="0.622574 0.427781 -0.252345 -0.604753" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0410219 0.0170453 0.001" pos="0.174923 -0.750356 0.710923" quat="0.859966 0.0596262 -0.210457 0.461097" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.10907 0.0360833 0.001" pos="0.0378232 -0.471949 0.731979" quat="0.449043 -0.23399 -0.599902 -0.619457" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0972514 0.030926 0.001" pos="0.272974 -0.838412 0.769329" quat="0.982274 0.014815 -0.16823 0.0813397" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0848331 0.026654 0.001" pos="0.11924 -0.522663 0.665883" quat="0.76175 -0.273576 -0.154518 -0.566583" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0927727 0.0345463 0.001" pos="-0.365459 -0.624957 0.841855" quat="0.062841 0.079747 -0.264511 -0.959023" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0832722 0.0322085 0.001" pos="-0.370515 -0.565473 0.771509" quat="0.194014 0.157867 0.143795 -0.957476" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110876 0.0393534 0.001" pos="0.104717 -0.247247 0.504151" quat="0.625583 -0.445838 0.0936203 0.633332" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0945634 0.0360847 0.001" pos="-0.374488 -0.599886 0.877792" quat="0.0779825 0.00376309 -0.240281 0.967559" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.121113 0.05 0.001" pos="-0.286911 -0.371356 0.869404" quat="0.211233 0.0421888 0.00298157 0.97652" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.118395 0.0423354 0.001" pos="-0.303555 -0.357949 0.830977" quat="0.0359839 0.506353 0.0133195 0.861472" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.117182 0.0476132 0.001" pos="0.16079 -0.962997 0.668871" quat="0.540159 0.234688 -0.223915 -0.776539" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0861242 0.030647 0.001" pos="0.159809 -0.644736 0.675987" quat="0.823443 0.492886 0.270365 0.0768645" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.065006 0.025043 0.001" pos="-0.203017 -0.359258 0.877421" quat="0.48628 0.145949 0.068625 0.85879" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.103098 0.0367207 0.001" pos="0.288901 -0.777142 0.683901" quat="0.807671 0.56828 0.0394652 0.152209" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0463185 0.0190883 0.001" pos="0.162588 -0.445576 0.628452" quat="0.978381 0.169583 0.0577256 -0.103346" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.110446 0.0496843 0.001" pos="0.131058 -0.578274 0.76979" quat="0.817039 -0.0687262 -0.222314 0.527541" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0525225 0.0190619 0.001" pos="0.0724923 -0.827821 0.713514" quat="0.117715 -0.13997 -0.137029 -0.973537" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0478504 0.0193699 0.001" pos="-0.228772 -0.310618 0.690218" quat="0.734523 0.214733 0.412479 0.494194" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0680415 0.0225035 0.001" pos="-0.137841 -0.35262 0.873721" quat="0.788349 -0.132164 -0.304631 0.517918" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.111802 0.0442528 0.001" pos="-0.235309 -0.506149 0.916557" quat="0.784563 0.236066 -0.491785 0.294756" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0745399 0.0304472 0.001" pos="0.151241 -0.840097 0.818395" quat="0.293559 0.563118 -0.228984 0.737759" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.045442 0.0163294 0.001" pos="0.133458 -0.345771 0.613136" quat="0.946622 -0.223831 -0.220398 -0.0723289" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0654839 0.0250537 0.001" pos="0.110493 -0.910329 0.706228" quat="0.511359 0.261225 -0.152136 -0.804443" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.12189 0.0423974 0.001" pos="0.233013 -0.479062 0.631339" quat="0.981485 -0.084937 0.0453078 -0.165588" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0436741 0.015 0.001" pos="0.190608 -0.847268 0.711774" quat="0.907558 0.264036 -0.0334889 -0.32481" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0420642 0.0177361 0.001" pos="0.184996 -0.801656 0.614488" quat="0.78935 0.422222 0.274176 -0.351401" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.089875 0.0355213 0.001" pos="0.124501 -0.800069 0.788698" quat="0.633292 0.371781 -0.430137 -0.525074" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117838 0.0429183 0.001" pos="-0.232808 -0.320164 0.75111" quat="0.462114 -0.0808537 0.345898 0.812569" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0856467 0.0379415 0.001" pos="0.104747 -0.918149 0.683528" quat="0.57952 0.0722579 0.134044 -0.800604" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0992919 0.0429209 0.001" pos="0.149988 -0.344685 0.681506" quat="0.850492 -0.271979 -0.414869 -0.174854" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0976942 0.0360283 0.001" pos="0.276645 -0.788484 0.633416" quat="0.95741 -0.233439 0.131576 0.107521" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0583446 0.0179181 0.001" pos="-0.0103062 -0.284762 0.559931" quat="0.249233 -0.212338 0.0397565 0.944042" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.121919 0.0383777 0.001" pos="0.260488 -0.877737 0.678027" quat="0.942519 -0.0932793 0.118796 -0.298069" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0781802 0.0294796 0.001" pos="0.0841736 -0.777594 0.787658" quat="0.567817 -0.29365 0.0571461 -0.766869" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.113168 0.0432444 0.001" pos="-0.204282 -0.251712 0.759724" quat="0.771671 -0.214527 -0.357823 0.480067" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0772017 0.0345719 0.001" pos="0.227297 -0.851456 0.742332" quat="0.964972 -0.232867 -0.0682623 -0.0997075" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.110014 0.0415524 0.001" pos="0.129713 -0.31488 0.613428" quat="0.654096 -0.424948 -0.233869 0.580416" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0984314 0.0341109 0.001" pos="-0.163109 -0.654894 0.778523" quat="0.881604 -0.0905598 -0.0287021 -0.462331" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108774 0.0460692 0.001" pos="0.141964 -0.567927 0.751252" quat="0.758363 0.316024 0.177288 0.541833" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0580342 0.0195856 0.001" pos="0.210215 -0.85448 0.717103" quat="0.835205 -0.366911 0.286115 -0.293166" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.115399 0.0347235 0.001" pos="0.119006 -0.294699 0.565191" quat="0.783562 -0.108615 0.262008 0.552798" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124464 0.0377644 0.001" pos="-0.0211394 -0.237086 0.500173" quat="0.271626 -0.425216 -0.138124 0.852251" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0405935 0.0173991 0.001" pos="0.115999 -0.838032 0.658939" quat="0.507693 -0.0650344 0.330446 -0.792984" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0958145 0.0381534 0.001" pos="-0.267162 -0.452039 0.809842" quat="0.450421 -0.339685 -0.0236924 -0.825332" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0517741 0.0174311 0.001" pos="0.0818126 -0.793337 0.720528" quat="0.155612 0.205046 -0.45133 0.854425" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0910885 0.0338314 0.001" pos="0.110945 -0.913809 0.714921" quat="0.575361 -0.0861747 0.187073 -0.791541" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.101278 0.0404124 0.001" pos="-0.259339 -0.702792 0.793663" quat="0.669131 0.0150839 0.14376 -0.728951" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0471317 0.015 0.001" pos="-0.220411 -0.30894 0.72186" quat="0.720674 0.362748 0.201076 0.555528" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0861911 0.0271696 0.001" pos="0.193322 -0.479019 0.637463" quat="0.86322 0.452515 -0.109311 -0.195278" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0481696 0.0209854 0.001" pos="-0.139841 -0.48396 0.859118" quat="0.811654 0.0387649 -0.204135 -0.545934" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.111302 0.0478583 0.001" pos="-0.303632 -0.402731 0.868661" quat="0.714923 0.161414 -0.03627 0.679349" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.122826 0.0442895 0.001" pos="0.121116 -0.840296 0.769023" quat="0.496519 -0.426313 -0.253969 -0.712198" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109611 0.0354318 0.001" pos="0.132859 -0.796648 0.818205" quat="0.721239 0.161741 -0.394242 -0.546102" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0847487 0.0336827 0.001" pos="-0.186305 -0.333473 0.876664" quat="0.610298 0.0877761 -0.0820607 0.783005" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0756939 0.0270533 0.001" pos="0.173377 -0.758887 0.770132" quat="0.872957 0.0808961 -0.0240536 -0.480441" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.087872 0.034372 0.001" pos="-0.332663 -0.613171 0.864669" quat="0.464137 -0.321818 0.0737259 -0.821934" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0718697 0.0318846 0.001" pos="-0.240607 -0.452684 0.833159" quat="0.141859 -0.0593949 0.236522 -0.959378" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0451972 0.0179315 0.001" pos="-0.216115 -0.643614 0.878921" quat="0.933641 0.0600567 -0.198464 -0.292096" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.102766 0.0424369 0.001" pos="0.126736 -0.793941 0.772059" quat="0.728039 0.298153 -0.374789 -0.490507" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0491655 0.0198173 0.001" pos="0.205912 -0.832781 0.693384" quat="0.951905 -0.0972654 0.112487 -0.267885" material="leaf"/>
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
    <body name="avocado" pos="0.0113352 -0.364578 0.566428" quat="0.99956 0.0288814 0.00670763 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185796 0.0185796 0.0234506" pos="0 0 -0.00338092" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.015573 0.015573 0.0223854" pos="0 0 0.00444614" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248316 -0.00124007 -0.000871868 0.0541658" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00124007 -0.000871868 0.0541658 -0.00496028 -0.00348747 0.0835" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00496028 -0.00348747 0.0835 -0.0111606 -0.00784682 0.112834" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0123634 0.0160789 0.531439" xyaxes="-0.998068 -0.0621369 0 -0.00567648 0.091178 0.995818" fovy="69.4"/>
  </worldbody>
</mujoco>
