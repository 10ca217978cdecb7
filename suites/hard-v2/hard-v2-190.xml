<mujoco model="hard-v2-190">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.310229" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.310229 -0.11405 -0.591755 0.498963" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.11405 -0.591755 0.498963 -0.148527 -0.611039 0.668191" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.148527 -0.611039 0.668191 -0.223905 -0.630803 0.766441" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.148527 -0.611039 0.668191 -0.216436 -0.584982 0.748559" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.148527 -0.611039 0.668191 -0.130594 -0.65095 0.795625" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.11405 -0.591755 0.498963 -0.187123 -0.590039 0.66114" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.187123 -0.590039 0.66114 -0.264633 -0.531835 0.762995" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.187123 -0.590039 0.66114 -0.210183 -0.575084 0.778434" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.11405 -0.591755 0.498963 -0.246127 -0.721065 0.552531" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.246127 -0.721065 0.552531 -0.350065 -0.802196 0.535619" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.246127 -0.721065 0.552531 -0.357512 -0.756247 0.538017" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.310229 0.034223 -0.602189 0.463" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.034223 -0.602189 0.463 0.0980796 -0.578059 0.569074" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0980796 -0.578059 0.569074 0.123146 -0.530905 0.623765" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0980796 -0.578059 0.569074 0.153856 -0.53292 0.601797" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.034223 -0.602189 0.463 -0.00176535 -0.584821 0.568897" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.00176535 -0.584821 0.568897 -0.0323564 -0.584461 0.637954" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.00176535 -0.584821 0.568897 -0.0526691 -0.564203 0.613331" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.00176535 -0.584821 0.568897 0.00267623 -0.564533 0.634787" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.310229 0.0699936 -0.491744 0.478136" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0699936 -0.491744 0.478136 0.160536 -0.523702 0.580547" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.160536 -0.523702 0.580547 0.232556 -0.560309 0.641471" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.160536 -0.523702 0.580547 0.180446 -0.521088 0.675148" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.160536 -0.523702 0.580547 0.195452 -0.520717 0.67384" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0699936 -0.491744 0.478136 0.0799072 -0.402223 0.571935" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0799072 -0.402223 0.571935 0.11115 -0.356993 0.643231" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0799072 -0.402223 0.571935 0.0877851 -0.318435 0.599999" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0799072 -0.402223 0.571935 0.0829116 -0.326581 0.607885" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0699936 -0.491744 0.478136 0.133437 -0.399756 0.546095" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.133437 -0.399756 0.546095 0.147279 -0.326803 0.615806" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.133437 -0.399756 0.546095 0.198064 -0.336182 0.569291" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.310229 -0.0203406 -0.459409 0.514376" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0203406 -0.459409 0.514376 -0.0870613 -0.398287 0.614749" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0870613 -0.398287 0.614749 -0.135568 -0.381865 0.682584" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0870613 -0.398287 0.614749 -0.149741 -0.346742 0.64177" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0870613 -0.398287 0.614749 -0.110898 -0.372318 0.712733" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0203406 -0.459409 0.514376 -0.090971 -0.379839 0.619609" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.090971 -0.379839 0.619609 -0.0974974 -0.327108 0.66432" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.090971 -0.379839 0.619609 -0.164915 -0.35805 0.680018" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.01 -0.5 0.310229 0.0575894 -0.377839 0.686616" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113885 0.0430083 0.001" pos="-0.225408 -0.427141 0.733603" quat="0.152501 -0.178117 0.452684 -0.860288" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0568328 0.0208614 0.001" pos="0.259189 -0.6196 0.610889" quat="0.820295 -0.111789 0.32208 -0.459221" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.095623 0.036786 0.001" pos="-0.168637 -0.344268 0.747279" quat="0.251552 -0.339385 -0.381038 -0.822405" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0680878 0.028164 0.001" pos="-0.30971 -0.839453 0.487165" quat="0.719569 0.166063 0.31192 -0.597787" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0885004 0.0318035 0.001" pos="-0.158277 -0.29198 0.561153" quat="0.451982 -0.417258 0.059205 0.786195" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.120011 0.0363401 0.001" pos="-0.100027 -0.478952 0.647122" quat="0.346999 -0.000153751 -0.164544 0.923318" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114867 0.0496153 0.001" pos="0.0921351 -0.607713 0.694833" quat="0.39114 -0.187621 -0.107157 -0.894609" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0845823 0.0337554 0.001" pos="0.192796 -0.364652 0.591007" quat="0.952107 0.283771 0.104269 0.0457529" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0529822 0.022811 0.001" pos="0.166462 -0.389541 0.633236" quat="0.986184 0.00657591 -0.0786573 -0.145643" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0524819 0.020686 0.001" pos="0.198454 -0.55922 0.690434" quat="0.232871 -0.579448 -0.192929 -0.756828" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113657 0.0484754 0.001" pos="-0.302292 -0.434318 0.695733" quat="0.495037 -0.243466 -0.0129975 0.833963" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.115421 0.0381397 0.001" pos="-0.277837 -0.520125 0.748982" quat="0.443385 0.0946289 0.0825847 0.887488" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0511913 0.0157069 0.001" pos="-0.304564 -0.488681 0.732589" quat="0.374368 -0.241281 0.0369658 0.894576" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110535 0.0371181 0.001" pos="-0.105649 -0.469037 0.5554" quat="0.515641 0.000972417 0.409788 0.752454" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.119068 0.0383167 0.001" pos="0.0188469 -0.266101 0.667959" quat="0.866792 -0.423829 -0.145779 0.218605" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0987965 0.0372571 0.001" pos="-0.34824 -0.491562 0.701863" quat="0.248088 -0.20377 0.159235 0.933581" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.103133 0.0454409 0.001" pos="0.0426831 -0.292953 0.597768" quat="0.27773 0.0643142 0.0616759 0.956517" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0409692 0.015 0.001" pos="0.131191 -0.351685 0.580558" quat="0.916974 0.328655 0.108339 0.198514" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0615595 0.0259692 0.001" pos="-0.203454 -0.42066 0.698303" quat="0.478259 -0.0931815 -0.0992652 -0.867601" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0625966 0.0261669 0.001" pos="-0.129401 -0.711841 0.738558" quat="0.719844 -0.189478 0.218897 -0.630878" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0627257 0.0272587 0.001" pos="-0.0280615 -0.309048 0.686937" quat="0.881314 0.406726 -0.0991797 0.21914" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.12194 0.0477573 0.001" pos="-0.170833 -0.570577 0.544417" quat="-0.0608105 0.254669 -0.309657 -0.914089" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.120919 0.05 0.001" pos="0.2715 -0.326925 0.582102" quat="0.913794 0.38359 0.04899 0.124254" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0562028 0.0248582 0.001" pos="-0.204676 -0.51775 0.768845" quat="0.760055 0.0699364 -0.12917 0.633041" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0894199 0.0398438 0.001" pos="-0.128268 -0.351256 0.761137" quat="0.35795 -0.473849 -0.315185 -0.740269" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0841037 0.0254183 0.001" pos="-0.0470845 -0.704209 0.792258" quat="0.598224 -0.750633 0.229947 -0.160632" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104424 0.0448576 0.001" pos="0.295006 -0.545664 0.669045" quat="0.994263 -0.0245742 -0.0172895 -0.102656" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.12009 0.0442264 0.001" pos="-0.13852 -0.351304 0.812333" quat="0.760115 -0.141142 -0.628702 -0.0838935" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112838 0.0487955 0.001" pos="-0.132188 -0.255866 0.729952" quat="0.753334 0.0337884 -0.435787 0.491361" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.101925 0.0417156 0.001" pos="-0.326857 -0.456932 0.702539" quat="0.423092 -0.176595 0.173553 0.8716" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0454189 0.015 0.001" pos="0.0826261 -0.544892 0.658649" quat="-0.0856491 -0.464589 0.171616 -0.864505" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0713422 0.0306465 0.001" pos="-0.390802 -0.796553 0.459701" quat="-0.200097 -0.473344 -0.39168 0.763212" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0856871 0.0372427 0.001" pos="-0.112664 -0.540932 0.603253" quat="0.231904 0.0237954 0.378844 0.895618" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0903947 0.0274923 0.001" pos="-0.15505 -0.753451 0.793757" quat="0.602468 -0.144947 0.197464 -0.759625" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0717395 0.0251694 0.001" pos="-0.157858 -0.277147 0.590639" quat="0.671961 -0.0410053 0.400701 0.621471" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.115057 0.0356761 0.001" pos="0.198832 -0.591829 0.709008" quat="0.887157 -0.081164 -0.34939 -0.29033" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0556242 0.0173519 0.001" pos="0.2499 -0.364813 0.594205" quat="0.907134 0.338802 -0.243298 -0.0559246" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0879276 0.0289651 0.001" pos="-0.292118 -0.594367 0.702574" quat="0.187246 -0.101485 0.293755 0.931852" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.123096 0.046542 0.001" pos="0.000333262 -0.306026 0.757192" quat="0.947531 -0.032719 -0.195239 0.250991" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105821 0.0433249 0.001" pos="-0.167028 -0.240435 0.69752" quat="0.687948 0.0286198 -0.0957566 0.718845" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0501879 0.0151317 0.001" pos="0.0522378 -0.358738 0.64384" quat="-0.000223569 0.52753 0.179954 0.830258" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0570283 0.025604 0.001" pos="-0.164662 -0.603221 0.83745" quat="0.449285 0.248295 -0.182835 0.838489" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.092916 0.0341739 0.001" pos="0.284588 -0.634521 0.584316" quat="0.815429 0.291463 0.144482 -0.4788" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0856463 0.0258304 0.001" pos="-0.388311 -0.852056 0.536676" quat="0.588921 -0.0129615 0.0290842 -0.807563" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0745991 0.0259329 0.001" pos="0.0467618 -0.328554 0.679965" quat="0.00291183 0.549799 0.159629 0.819897" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0559203 0.0245147 0.001" pos="0.192715 -0.568743 0.560958" quat="0.887725 0.405542 0.124702 -0.178686" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.117751 0.0453322 0.001" pos="0.110878 -0.446318 0.744088" quat="0.399424 0.148048 -0.353783 0.832694" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0744305 0.0327609 0.001" pos="0.231261 -0.333642 0.624701" quat="0.991459 -0.0270171 -0.123122 0.0334733" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0594504 0.0220002 0.001" pos="0.208233 -0.596581 0.700613" quat="0.420849 -0.411911 -0.196966 -0.78385" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0466406 0.0184538 0.001" pos="-0.28111 -0.627784 0.743679" quat="-0.0643688 -0.178442 -0.45168 0.87178" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.107039 0.0358043 0.001" pos="-0.0479826 -0.26999 0.734276" quat="0.849735 -0.188995 -0.203539 0.44811" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106388 0.0361522 0.001" pos="0.0854602 -0.505345 0.707765" quat="0.0154515 0.328093 0.165072 0.929982" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.050151 0.0158732 0.001" pos="-0.156814 -0.708719 0.789798" quat="0.552385 0.0395243 -0.0802717 -0.828773" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0643052 0.0249926 0.001" pos="-0.0639347 -0.693826 0.792869" quat="0.819926 -0.497985 0.161758 -0.231444" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0634467 0.0255085 0.001" pos="-0.413522 -0.707359 0.540106" quat="0.306544 0.0647082 0.172747 0.93381" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0544903 0.0221848 0.001" pos="0.151212 -0.31945 0.604527" quat="0.906018 0.0827122 0.238973 0.339385" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0744249 0.0312864 0.001" pos="-0.0503206 -0.624806 0.666425" quat="0.281303 -0.361053 0.181794 -0.870322" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0730451 0.023033 0.001" pos="-0.104945 -0.283946 0.652876" quat="0.766682 0.167085 -0.025255 0.61939" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0779063 0.0326828 0.001" pos="-0.140707 -0.283606 0.582175" quat="0.653723 -0.189751 0.232781 0.694589" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.052239 0.0171287 0.001" pos="-0.0926939 -0.325559 0.656526" quat="0.742287 0.228124 -0.145998 0.612906" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0700089 0.0290169 0.001" pos="-0.201898 -0.613869 0.810587" quat="0.119517 0.300305 0.179678 0.929112" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.109339 0.0466273 0.001" pos="0.101367 -0.415329 0.583416" quat="0.640465 0.0471595 0.305112 0.703198" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.062292 0.020286 0.001" pos="0.179136 -0.44757 0.663262" quat="0.678752 -0.104643 -0.304837 0.659863" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.106863 0.0443476 0.001" pos="-0.0382584 -0.437525 0.785686" quat="0.892792 0.0310111 -0.34526 -0.287674" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0950095 0.0382221 0.001" pos="-0.146407 -0.562353 0.555782" quat="0.0294721 -0.270345 0.0735012 0.959501" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.121226 0.0494828 0.001" pos="0.0127832 -0.254199 0.64814" quat="0.827772 0.464772 0.185005 0.254076" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100603 0.0442112 0.001" pos="0.157808 -0.22791 0.55687" quat="0.478178 -0.562923 -0.217927 0.637943" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104918 0.0432325 0.001" pos="-0.224043 -0.742474 0.740838" quat="0.575467 0.270818 -0.352531 -0.686452" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0812118 0.0313426 0.001" pos="0.203028 -0.375724 0.638529" quat="0.993034 0.0914066 -0.0210074 -0.071317" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.122368 0.0376007 0.001" pos="0.093557 -0.463882 0.740614" quat="0.330339 0.186612 -0.378863 0.844106" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0809761 0.0348367 0.001" pos="-0.286212 -0.65084 0.750878" quat="0.355222 -0.101541 0.223813 -0.901895" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0980294 0.0367443 0.001" pos="-0.202572 -0.73568 0.755636" quat="0.691833 -0.0996551 -0.0273143 -0.714625" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0588676 0.0217311 0.001" pos="-0.115765 -0.344402 0.733773" quat="0.526942 -0.314141 -0.560514 -0.556302" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0595411 0.0231546 0.001" pos="-0.163695 -0.286468 0.699166" quat="0.707889 0.0336798 -0.15555 0.68816" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.108809 0.0454809 0.001" pos="-0.302392 -0.840463 0.443552" quat="0.637844 0.31989 0.316132 -0.625208" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0449831 0.0178074 0.001" pos="-0.113796 -0.407295 0.732355" quat="0.8238 -0.053296 -0.484941 -0.288695" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0609028 0.0185063 0.001" pos="-0.234357 -0.465177 0.773788" quat="0.772445 0.281462 0.073604 0.564526" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114236 0.0431384 0.001" pos="0.177598 -0.432746 0.524663" quat="0.768859 -0.0748758 0.331665 0.541524" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0526979 0.0181835 0.001" pos="-0.221132 -0.576924 0.80521" quat="0.596841 0.383753 -0.0657803 0.701561" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0444416 0.0177565 0.001" pos="-0.147438 -0.605775 0.830391" quat="0.337393 0.494445 0.249008 0.761371" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0937416 0.0297515 0.001" pos="0.117465 -0.253329 0.611004" quat="0.707519 -0.16868 0.0461996 0.684711" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0619156 0.0231884 0.001" pos="0.170082 -0.481133 0.588611" quat="0.813303 -0.379015 0.0785341 0.434417" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0727977 0.0231411 0.001" pos="-0.391877 -0.828716 0.565246" quat="0.513806 -0.115328 -0.105616 -0.843533" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0546418 0.0217617 0.001" pos="0.218797 -0.625165 0.640768" quat="0.679241 0.0186182 -0.0878935 -0.728395" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.123567 0.05 0.001" pos="0.301593 -0.585034 0.677381" quat="0.930521 0.277064 -0.101315 -0.217028" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0997185 0.0372765 0.001" pos="-0.357752 -0.493355 0.70952" quat="0.131972 -0.265932 -0.182474 0.937319" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0425951 0.015 0.001" pos="-0.238887 -0.526694 0.774004" quat="0.453425 -0.186124 -0.359713 0.793959" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0899788 0.0384901 0.001" pos="-0.230458 -0.611997 0.77973" quat="0.243169 0.0957 -0.719112 0.643886" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.116406 0.0459423 0.001" pos="0.110748 -0.325149 0.727057" quat="0.693995 0.356064 -0.511337 0.360726" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0757983 0.032971 0.001" pos="-0.0411193 -0.335776 0.730775" quat="0.716116 -0.541655 -0.341872 -0.27733" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0807606 0.0269498 0.001" pos="0.175111 -0.300757 0.602713" quat="0.919472 0.00944965 0.204861 0.335432" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.112013 0.0346963 0.001" pos="-0.0612644 -0.349065 0.783853" quat="0.792326 -0.121226 -0.565588 -0.193997" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0833812 0.0267834 0.001" pos="-0.262585 -0.4504 0.715567" quat="0.640978 0.124495 0.335612 0.678979" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0487623 0.0213538 0.001" pos="-0.0732163 -0.651561 0.763366" quat="0.886236 0.452348 -0.0716196 -0.069554" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.121725 0.0463257 0.001" pos="0.269301 -0.409194 0.664533" quat="0.79876 0.385967 0.189373 0.42089" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0833921 0.0304187 0.001" pos="-0.267007 -0.506633 0.717173" quat="0.384159 -0.308924 -0.25399 0.832152" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0597299 0.0190663 0.001" pos="-0.155001 -0.531423 0.803597" quat="0.804185 0.471695 0.00276496 0.361638" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0660074 0.0259334 0.001" pos="-0.18728 -0.342141 0.60248" quat="0.271116 -0.227413 0.31244 0.881567" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124023 0.0449219 0.001" pos="-0.104534 -0.25297 0.685929" quat="0.719692 -0.161053 -0.285289 0.61214" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0751752 0.0276568 0.001" pos="-0.139548 -0.301012 0.740523" quat="0.510071 0.588323 0.0108538 0.627364" material="leaf"/>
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
    <body name="avocado" pos="0.0167465 -0.37548 0.5916" quat="0.991724 -0.0222083 0.126453 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194046 0.0194046 0.0199826" pos="0 0 -0.00619293" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135087 0.0135087 0.0180314" pos="0 0 0.00814413" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0241755 0.00174654 -0.000752373 0.0501247" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00174654 -0.000752373 0.0501247 0.00698617 -0.00300949 0.0760739" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00698617 -0.00300949 0.0760739 0.0157189 -0.00677136 0.102023" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0208017 -0.112545 0.553694" xyaxes="-0.991177 -0.132547 0 -0.0110472 0.0826102 0.996521" fovy="69.4"/>
  </worldbody>
</mujoco>
