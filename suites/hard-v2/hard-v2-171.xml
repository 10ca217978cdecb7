<mujoco model="hard-v2-171">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.31311" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.31311 0.101488 -0.549341 0.461979" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.101488 -0.549341 0.461979 0.207063 -0.501216 0.531757" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.207063 -0.501216 0.531757 0.310962 -0.486166 0.544151" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.207063 -0.501216 0.531757 0.283978 -0.492888 0.607093" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.101488 -0.549341 0.461979 0.193264 -0.625855 0.543407" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.193264 -0.625855 0.543407 0.255087 -0.618711 0.612536" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.193264 -0.625855 0.543407 0.281723 -0.632048 0.601151" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.31311 -0.00231756 -0.385123 0.53296" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.00231756 -0.385123 0.53296 -0.00680247 -0.249995 0.609311" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.00680247 -0.249995 0.609311 -0.029658 -0.218882 0.626689" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00680247 -0.249995 0.609311 0.00290018 -0.220136 0.642119" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00680247 -0.249995 0.609311 -0.021888 -0.221162 0.645128" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.00231756 -0.385123 0.53296 -0.030276 -0.251991 0.625892" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.030276 -0.251991 0.625892 -0.0219916 -0.222918 0.655508" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.030276 -0.251991 0.625892 -0.0334902 -0.219694 0.631593" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.31311 -0.0823821 -0.519845 0.581484" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0823821 -0.519845 0.581484 -0.164801 -0.430743 0.731418" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.164801 -0.430743 0.731418 -0.264495 -0.411685 0.844978" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.164801 -0.430743 0.731418 -0.213479 -0.421332 0.850975" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0823821 -0.519845 0.581484 -0.244624 -0.493124 0.723589" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.244624 -0.493124 0.723589 -0.28107 -0.481536 0.87153" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.244624 -0.493124 0.723589 -0.377223 -0.432428 0.772026" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.31311 -0.018335 -0.637065 0.513592" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.018335 -0.637065 0.513592 -0.0745867 -0.78306 0.558507" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0745867 -0.78306 0.558507 -0.13725 -0.868708 0.555393" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0745867 -0.78306 0.558507 -0.108358 -0.888898 0.548352" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0745867 -0.78306 0.558507 -0.0615438 -0.88007 0.612425" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.018335 -0.637065 0.513592 -0.00487934 -0.684308 0.652589" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.00487934 -0.684308 0.652589 -0.0278338 -0.751659 0.745068" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.00487934 -0.684308 0.652589 -0.0215464 -0.744997 0.741472" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.00487934 -0.684308 0.652589 -0.0250799 -0.751392 0.716946" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.018335 -0.637065 0.513592 -0.117899 -0.675658 0.674606" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.117899 -0.675658 0.674606 -0.230585 -0.674408 0.765034" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.117899 -0.675658 0.674606 -0.116265 -0.722192 0.820882" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="-0.164801 -0.430743 0.731418 0.0530268 -0.35377 0.711414" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120233 0.0434515 0.001" pos="-0.046982 -0.917737 0.446415" quat="0.771548 0.290641 0.335095 -0.456019" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0416584 0.017762 0.001" pos="-0.0923022 -0.868686 0.648924" quat="0.231999 -0.447171 -0.236231 -0.830909" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0970167 0.0328106 0.001" pos="-0.136342 -0.805054 0.72792" quat="0.633697 0.114394 -0.0863124 -0.760192" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.085123 0.0295848 0.001" pos="0.369686 -0.55625 0.504852" quat="0.860833 0.242788 0.104395 -0.434882" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0907237 0.0338355 0.001" pos="-0.377463 -0.492859 0.835399" quat="0.0400116 0.00265051 -0.108718 -0.993264" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0786602 0.0275549 0.001" pos="0.329375 -0.600795 0.562557" quat="0.846262 0.46955 0.250866 -0.0207063" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.117285 0.0476358 0.001" pos="0.31105 -0.610417 0.661438" quat="0.760529 -0.15466 -0.145298 -0.613648" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.09804 0.0422366 0.001" pos="0.0493827 -0.69496 0.802605" quat="0.890673 0.0255156 -0.416907 0.179551" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0681021 0.0220879 0.001" pos="0.319313 -0.427601 0.496367" quat="0.668856 -0.496622 -0.0064946 0.553133" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0615522 0.0213406 0.001" pos="-0.115874 -0.920593 0.50559" quat="0.632886 -0.474724 0.600842 -0.114373" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0905149 0.038013 0.001" pos="-0.255104 -0.75927 0.717046" quat="0.319865 0.335274 -0.488359 -0.739448" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0939847 0.033173 0.001" pos="0.351251 -0.683151 0.537921" quat="0.917418 -0.0698347 0.314385 -0.233728" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0595272 0.0210934 0.001" pos="-0.266642 -0.339616 0.857838" quat="0.666046 0.152041 0.00489746 0.730235" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0582748 0.0202571 0.001" pos="-0.170685 -0.879855 0.491151" quat="0.00536918 0.521366 -0.137217 -0.842211" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0552011 0.0244149 0.001" pos="-0.107848 -0.910899 0.576871" quat="0.37301 0.218437 -0.0333406 -0.901131" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0541257 0.0194569 0.001" pos="-0.23127 -0.485598 0.852118" quat="0.508802 -0.265796 0.197189 -0.794726" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117696 0.0417953 0.001" pos="-0.140517 -0.594287 0.83084" quat="0.620032 0.163955 -0.259996 0.72186" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0982838 0.0399632 0.001" pos="0.320626 -0.537333 0.57184" quat="0.88271 0.00811896 0.0713042 0.464406" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0698473 0.0271518 0.001" pos="0.00504239 -0.821268 0.71795" quat="0.773562 -0.235879 0.312821 -0.498102" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110118 0.0375376 0.001" pos="-0.334032 -0.451669 0.836789" quat="0.13167 0.030115 0.20901 -0.968541" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0422027 0.0180811 0.001" pos="-0.22361 -0.373679 0.850552" quat="0.530006 0.594834 0.0987636 0.596249" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0714098 0.0311679 0.001" pos="0.299809 -0.711671 0.629432" quat="0.763423 0.147761 -0.319202 -0.541721" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0876836 0.0313956 0.001" pos="0.344884 -0.64859 0.572691" quat="0.967638 -0.030462 0.205041 -0.143899" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0456533 0.0178328 0.001" pos="0.304764 -0.594521 0.587518" quat="0.90127 0.311804 0.272736 0.126906" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.097637 0.0422882 0.001" pos="-0.0502686 -0.636701 0.834438" quat="0.802501 0.388614 -0.0908801 0.443523" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0817816 0.02747 0.001" pos="0.0449085 -0.261228 0.718081" quat="0.846312 0.0536181 -0.485524 -0.212482" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0768406 0.0231863 0.001" pos="0.061352 -0.768107 0.765948" quat="0.956523 -0.170562 -0.146875 -0.185474" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0981622 0.034401 0.001" pos="-0.0706676 -0.84581 0.702661" quat="0.398616 -0.570116 -0.376894 -0.611575" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0892731 0.0295227 0.001" pos="-0.0171753 -0.691925 0.771482" quat="0.848997 0.508486 -0.108197 0.0945512" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.12407 0.0443684 0.001" pos="-0.273638 -0.541831 0.847804" quat="0.424372 0.263528 -0.573882 -0.648938" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.058782 0.0250084 0.001" pos="0.355657 -0.539811 0.520311" quat="0.886997 0.126963 0.120998 -0.427173" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0552581 0.0223393 0.001" pos="-0.228347 -0.51172 0.906822" quat="0.899756 0.256209 -0.321084 -0.147313" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0447213 0.0188892 0.001" pos="-0.00904842 -0.720106 0.788151" quat="0.786902 -0.144766 -0.576468 0.16587" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0589582 0.0209707 0.001" pos="0.0721951 -0.231829 0.656564" quat="0.977124 0.156928 -0.141556 -0.0237631" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0758586 0.0257643 0.001" pos="-0.15804 -0.874408 0.620028" quat="0.427877 -0.223498 -0.409102 -0.774342" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0872396 0.0275166 0.001" pos="-0.239876 -0.565897 0.905675" quat="0.812185 0.171344 -0.358027 -0.427566" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0526363 0.0191873 0.001" pos="-0.194229 -0.613403 0.715858" quat="0.539536 0.0701257 0.0792262 0.835289" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0571127 0.0219467 0.001" pos="0.326189 -0.538746 0.569202" quat="0.887704 -0.162084 -0.149947 -0.404013" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0988732 0.0407384 0.001" pos="-0.120957 -0.179917 0.665209" quat="0.190112 0.2196 0.415873 0.861791" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.106414 0.0408496 0.001" pos="0.370342 -0.580899 0.517475" quat="0.89831 -0.0114653 0.119381 -0.422677" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0414319 0.0159233 0.001" pos="-0.169309 -0.727601 0.791618" quat="0.177273 -0.0496853 -0.226481 -0.956458" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0630043 0.0231013 0.001" pos="-0.100605 -0.737067 0.769071" quat="0.0623128 0.172229 0.194389 0.963674" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0875886 0.0285355 0.001" pos="-0.185174 -0.699993 0.840626" quat="0.632764 -0.431055 -0.424144 -0.483635" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0805945 0.0249767 0.001" pos="-0.203736 -0.686048 0.805085" quat="0.129592 0.169176 -0.118159 0.969858" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.124097 0.0406436 0.001" pos="-0.225045 -0.593141 0.932796" quat="0.783026 0.297078 -0.415783 -0.354597" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0600543 0.025867 0.001" pos="-0.158964 -0.918121 0.607547" quat="0.497385 -0.32856 -0.181952 -0.782017" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0522216 0.0163881 0.001" pos="0.319696 -0.543425 0.535865" quat="0.783243 0.44429 -0.182646 -0.394686" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0769201 0.0287386 0.001" pos="-0.0966793 -0.749692 0.661292" quat="0.195325 0.113049 0.013936 -0.974102" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.097233 0.0300422 0.001" pos="-0.0548209 -0.816077 0.818344" quat="0.830964 0.288503 -0.143813 -0.453413" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.11852 0.0421983 0.001" pos="0.0853782 -0.16406 0.690632" quat="0.91876 0.207977 -0.155079 0.297618" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114617 0.034879 0.001" pos="0.18021 -0.624763 0.706172" quat="0.333709 -0.43008 -0.494414 -0.677661" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115435 0.0473922 0.001" pos="-0.0442807 -0.805539 0.740246" quat="0.872821 0.132139 -0.0589753 -0.466095" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.118177 0.05 0.001" pos="-0.399718 -0.381316 0.89293" quat="0.541273 0.350095 -0.42959 0.632384" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.056656 0.0179008 0.001" pos="0.275159 -0.427812 0.622988" quat="0.619422 -0.366304 -0.552966 0.41996" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0703227 0.0225694 0.001" pos="0.329792 -0.409331 0.547067" quat="0.819167 0.137245 0.0603115 0.553617" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0885752 0.0378933 0.001" pos="0.0528153 -0.751276 0.808896" quat="0.931009 -0.143368 -0.331077 -0.0552877" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0413138 0.0181948 0.001" pos="-0.126153 -0.868089 0.50453" quat="0.154242 0.473325 0.0490018 -0.865894" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0847402 0.0284328 0.001" pos="-0.256799 -0.507901 0.850881" quat="0.467887 -0.183313 0.173693 -0.846941" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.058208 0.0196411 0.001" pos="-0.319444 -0.456849 0.830008" quat="0.32144 0.113622 -0.0438945 -0.939063" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0816594 0.0313545 0.001" pos="0.359618 -0.451132 0.563757" quat="0.795587 -0.508244 0.0769327 0.320642" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0841887 0.0275614 0.001" pos="-0.114674 -0.900967 0.533823" quat="0.390435 0.338119 -0.0889143 -0.851663" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0811445 0.0323015 0.001" pos="-0.30803 -0.683859 0.709752" quat="0.0898757 0.285502 0.125884 -0.945814" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0589107 0.0198016 0.001" pos="0.00890493 -0.236308 0.710589" quat="0.837809 0.079928 -0.535365 -0.0712184" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103873 0.0432327 0.001" pos="-0.0955785 -0.605694 0.824075" quat="0.728488 0.243451 -0.1754 0.615851" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12259 0.05 0.001" pos="0.00797756 -0.0955699 0.578638" quat="0.791511 -0.101373 0.145712 0.584809" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107606 0.0452729 0.001" pos="-0.179984 -0.512356 0.933693" quat="0.9087 0.29411 -0.293043 -0.0434679" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0516152 0.0191838 0.001" pos="-0.175246 -0.749931 0.822669" quat="0.230371 -0.0692932 0.0122137 -0.970556" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0763446 0.026353 0.001" pos="-0.19938 -0.69838 0.840289" quat="0.179462 0.116896 -0.430987 0.876572" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.122207 0.0419996 0.001" pos="-0.186882 -0.821718 0.760352" quat="0.494671 0.0180862 -0.0136587 -0.868785" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0411623 0.0162967 0.001" pos="-0.138034 -0.770693 0.808318" quat="0.552631 0.0426669 -0.0273673 -0.831883" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0457436 0.015 0.001" pos="0.33784 -0.474441 0.491562" quat="0.742813 -0.425386 0.380456 0.35004" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.122038 0.0430123 0.001" pos="-0.295498 -0.311692 0.845379" quat="0.445854 0.0442516 0.133527 0.883983" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0680907 0.026744 0.001" pos="-0.36064 -0.364623 0.742154" quat="0.491026 -0.445614 -0.352369 0.660423" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0400538 0.0161177 0.001" pos="-0.333494 -0.498084 0.873157" quat="0.150834 0.0248586 -0.268548 -0.951059" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0879989 0.032766 0.001" pos="-0.104024 -0.685359 0.7277" quat="0.00592826 0.227093 0.482929 0.845679" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0668603 0.0255871 0.001" pos="-0.19222 -0.6983 0.81746" quat="0.147176 0.128702 -0.377988 0.904931" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.066739 0.0265962 0.001" pos="-0.0932683 -0.228211 0.680008" quat="-0.0445775 0.316055 0.436783 0.841037" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0456143 0.0163574 0.001" pos="-0.0577343 -0.731639 0.833491" quat="0.984882 -0.113228 -0.095257 -0.0900708" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118286 0.0491946 0.001" pos="-0.34633 -0.447592 0.750397" quat="0.162442 0.160199 0.274562 -0.934112" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0434983 0.015 0.001" pos="-0.0863373 -0.195824 0.623883" quat="0.20171 -0.0872674 -0.0934148 0.971067" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0936112 0.032202 0.001" pos="0.0379412 -0.709072 0.824941" quat="0.868508 -0.13982 -0.461135 0.116185" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119829 0.05 0.001" pos="-0.134291 -0.905574 0.425277" quat="0.225592 0.572388 0.0630953 -0.785811" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.046895 0.0194002 0.001" pos="-0.145325 -0.420991 0.839783" quat="0.849527 0.403233 -0.289547 0.178518" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0696804 0.0231709 0.001" pos="-0.274499 -0.746263 0.756133" quat="0.46368 0.160339 -0.181364 -0.85229" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124135 0.0378621 0.001" pos="0.0279833 -0.959433 0.541872" quat="0.897169 -0.13086 0.32109 -0.273615" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.042028 0.0175602 0.001" pos="-0.238286 -0.66699 0.701878" quat="0.0480275 -0.29893 -0.0775873 0.949902" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.123871 0.0465483 0.001" pos="0.365139 -0.694277 0.574281" quat="0.939164 0.119206 0.108147 -0.303423" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0716392 0.026187 0.001" pos="-0.258649 -0.477286 0.89893" quat="0.701155 -0.161398 -0.329438 -0.611394" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0600387 0.0218056 0.001" pos="-0.180009 -0.911176 0.549108" quat="0.141823 0.0495694 -0.357678 -0.921681" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0990637 0.033625 0.001" pos="-0.415567 -0.431683 0.879449" quat="0.161093 0.55314 -0.223098 0.786329" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0594244 0.02595 0.001" pos="0.0342857 -0.785392 0.700544" quat="0.894961 -0.25224 0.100936 -0.353882" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117107 0.0471798 0.001" pos="0.196553 -0.518438 0.652836" quat="0.358907 0.524134 0.251662 0.730161" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119743 0.0418248 0.001" pos="0.0405714 -0.866138 0.72581" quat="0.676217 -0.54458 0.370989 -0.32944" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.103579 0.0315426 0.001" pos="-0.309484 -0.486843 0.839537" quat="0.28412 0.0330219 -0.0570136 -0.956522" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0808213 0.033663 0.001" pos="-0.179652 -0.882369 0.620021" quat="0.19803 -0.381351 0.056194 -0.90122" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0587884 0.018462 0.001" pos="0.00449555 -0.713358 0.792406" quat="0.735658 0.390976 -0.341954 0.434756" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11267 0.0450641 0.001" pos="-0.237863 -0.853538 0.599811" quat="0.109147 -0.140897 -0.398742 -0.899578" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0847355 0.0349056 0.001" pos="-0.0486058 -0.248007 0.748295" quat="0.4665 -0.385945 -0.459537 -0.649808" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0936802 0.0293443 0.001" pos="-0.193814 -0.652125 0.831724" quat="0.262755 0.276107 0.0794417 0.921094" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122112 0.0460879 0.001" pos="0.00789394 -0.888227 0.495827" quat="0.840669 0.288136 0.181884 -0.420918" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0958309 0.0417926 0.001" pos="-0.127129 -0.730986 0.754549" quat="0.0101269 0.11617 0.142541 0.982896" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0904039 0.0394141 0.001" pos="-0.116352 -0.184629 0.615942" quat="0.126415 -0.189508 -0.295604 0.927752" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0998797 0.0372998 0.001" pos="-0.316399 -0.493117 0.789629" quat="0.348943 0.0861829 -0.0131182 -0.93308" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0950493 0.0374942 0.001" pos="-0.190641 -0.80325 0.823826" quat="0.399829 -0.0470711 0.0739579 -0.912388" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0632326 0.0210784 0.001" pos="0.240308 -0.428825 0.605585" quat="0.69088 -0.0036448 -0.352928 0.630962" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.065481 0.0203228 0.001" pos="0.249055 -0.692599 0.626386" quat="0.753184 -0.0936758 -0.205979 -0.617666" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0594127 0.0263901 0.001" pos="-0.10116 -0.944687 0.592723" quat="0.626819 -0.383453 -0.0581945 -0.675777" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0447238 0.0188952 0.001" pos="-0.294207 -0.438377 0.800269" quat="0.22867 0.120841 0.221604 -0.940212" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.113502 0.0462452 0.001" pos="-0.248201 -0.786001 0.826267" quat="0.601998 -0.262789 -0.0679653 -0.750947" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0583269 0.0208883 0.001" pos="-0.130977 -0.908311 0.481357" quat="0.103082 0.578913 -0.0854443 -0.804321" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0730071 0.0244166 0.001" pos="-0.0710801 -0.804275 0.667846" quat="0.366377 0.302067 -0.0761014 -0.876774" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.115795 0.0488364 0.001" pos="0.237172 -0.508354 0.680416" quat="0.61054 0.242392 -0.130169 0.742659" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0810505 0.0265077 0.001" pos="-0.0800635 -0.867126 0.482389" quat="0.637117 0.404801 0.222148 -0.617145" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0434481 0.015 0.001" pos="-0.268519 -0.369916 0.799663" quat="0.430009 0.206896 0.586357 0.654578" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0533987 0.0191686 0.001" pos="-0.00605364 -0.793295 0.669818" quat="0.684284 0.361502 -0.0179305 -0.633048" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0761515 0.0292188 0.001" pos="-0.100273 -0.789325 0.686013" quat="0.22054 0.180923 -0.10156 -0.953055" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0516745 0.0231511 0.001" pos="0.270383 -0.632429 0.662652" quat="0.0657067 -0.684766 -0.0592752 -0.72337" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.100452 0.0451089 0.001" pos="-0.128161 -0.882919 0.445551" quat="0.41901 0.432171 0.369798 -0.707748" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0900202 0.0387177 0.001" pos="-0.0792706 -0.208748 0.703113" quat="0.189857 0.280411 -0.336846 0.878555" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.106794 0.04533 0.001" pos="-0.328861 -0.701543 0.698591" quat="0.073998 0.29991 -0.139252 -0.940844" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.115496 0.0379821 0.001" pos="-0.175779 -0.888646 0.43697" quat="0.349583 0.451421 0.332256 -0.750745" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0980041 0.0423072 0.001" pos="-0.13506 -0.925499 0.45772" quat="0.693859 0.168083 0.505452 -0.484588" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.075508 0.0277304 0.001" pos="-0.191894 -0.337173 0.859272" quat="0.750651 -0.127984 -0.288865 0.580259" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.106035 0.0353019 0.001" pos="-0.179507 -0.505563 0.932825" quat="0.858018 0.428214 -0.282487 0.0253008" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.109677 0.0362218 0.001" pos="-0.312542 -0.696005 0.680265" quat="0.032865 0.302227 -0.181993 -0.935124" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0751464 0.0307935 0.001" pos="-0.203759 -0.711794 0.777689" quat="0.00692947 -0.136793 0.374774 -0.916943" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0797516 0.035481 0.001" pos="-0.00800382 -0.837188 0.712825" quat="0.774074 -0.012 0.201479 -0.60006" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0541198 0.0172268 0.001" pos="0.313535 -0.437012 0.574079" quat="0.818544 -0.20706 -0.386643 0.37097" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.111072 0.0494683 0.001" pos="-0.0864207 -0.654403 0.781827" quat="0.313725 0.336378 -0.0925467 0.883098" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0945435 0.0352552 0.001" pos="-0.340289 -0.393499 0.773687" quat="0.138919 -0.210223 0.154121 0.955382" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0625619 -0.290187 0.3" quat="0.951771 0 0 -0.306808" material="board"/>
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
    <body name="avocado" pos="0.0474381 -0.330187 0.593777" quat="0.998337 0.0291203 0.0497419 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216352 0.0216352 0.0270099" pos="0 0 -0.00827215" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151208 0.0151208 0.0244036" pos="0 0 0.0108784" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0332821 -0.000687875 -0.00185411 0.061782" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000687875 -0.00185411 0.061782 -0.0027515 -0.00741645 0.090282" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0027515 -0.00741645 0.090282 -0.00619088 -0.016687 0.118782" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00262472 0.0125707 0.638126" xyaxes="-0.993071 -0.117512 0 0.0124921 -0.105568 0.994334" fovy="69.4"/>
  </worldbody>
</mujoco>
