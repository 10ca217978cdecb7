<mujoco model="hard-v2-223">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.258827" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.258827 0.0197085 -0.376338 0.51681" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0197085 -0.376338 0.51681 0.00361673 -0.248318 0.585974" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="0.0197085 -0.376338 0.51681 0.0750187 -0.252443 0.600992" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.012" fromto="0.01 -0.5 0.258827 -0.0560643 -0.60699 0.465449" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0560643 -0.60699 0.465449 -0.171973 -0.737669 0.540494" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.171973 -0.737669 0.540494 -0.249292 -0.771442 0.62462" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.171973 -0.737669 0.540494 -0.245989 -0.785729 0.659652" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.171973 -0.737669 0.540494 -0.266143 -0.751013 0.612419" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0560643 -0.60699 0.465449 -0.185252 -0.714677 0.557088" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="-0.185252 -0.714677 0.557088 -0.27725 -0.723336 0.632303" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.185252 -0.714677 0.557088 -0.250288 -0.83064 0.62924" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.258827 0.065829 -0.567026 0.448166" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.065829 -0.567026 0.448166 0.0589385 -0.642028 0.553177" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0589385 -0.642028 0.553177 0.0935176 -0.693584 0.619897" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0589385 -0.642028 0.553177 0.038893 -0.658388 0.63162" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0589385 -0.642028 0.553177 0.0852026 -0.660016 0.62653" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.065829 -0.567026 0.448166 0.118739 -0.644993 0.567652" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.118739 -0.644993 0.567652 0.210874 -0.673422 0.641061" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.118739 -0.644993 0.567652 0.200629 -0.665225 0.648298" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.118739 -0.644993 0.567652 0.151537 -0.649604 0.671183" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.003" fromto="0.01 -0.5 0.258827 0.00130971 -0.395662 0.651506" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.102363 0.0428346 0.001" pos="0.165686 -0.579012 0.640501" quat="0.754578 0.536577 0.121977 0.357517" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.109259 0.0346978 0.001" pos="0.218253 -0.563297 0.668115" quat="0.803474 0.223762 -0.152383 0.530226" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.111208 0.0453426 0.001" pos="-0.175703 -0.892797 0.55973" quat="0.828251 0.0615069 0.151093 -0.536086" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0770079 0.0232677 0.001" pos="0.0922933 -0.59861 0.670057" quat="0.876637 0.0473728 -0.305193 0.368945" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.117672 0.041808 0.001" pos="-0.106534 -0.210914 0.53807" quat="0.180135 -0.204679 -0.291079 0.917023" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.123146 0.05 0.001" pos="0.219867 -0.731089 0.578504" quat="0.895764 0.393587 0.0843751 -0.188616" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109971 0.0487576 0.001" pos="-0.0179711 -0.18992 0.642634" quat="0.360755 0.134191 -0.212994 0.898044" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0567028 0.0227573 0.001" pos="0.0140416 -0.286623 0.621535" quat="0.189824 0.459276 -0.0375414 0.866962" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0677257 0.0217573 0.001" pos="0.120313 -0.320666 0.605893" quat="0.952488 0.122561 -0.274604 -0.0483612" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.10287 0.0446177 0.001" pos="-0.242059 -0.690186 0.730857" quat="0.663497 0.373239 -0.457573 0.459447" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122113 0.044583 0.001" pos="-0.0886474 -0.700164 0.614826" quat="0.155555 0.0515913 -0.133001 -0.977472" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.102063 0.0390548 0.001" pos="-0.295767 -0.773225 0.699928" quat="0.032331 0.462805 0.119835 0.877728" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.080011 0.0288508 0.001" pos="0.209495 -0.595291 0.602445" quat="0.906721 -0.314611 -0.0967809 0.263648" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0655672 0.0260791 0.001" pos="0.106149 -0.295025 0.647957" quat="0.877715 -0.0307264 -0.463432 -0.117912" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104925 0.0347412 0.001" pos="0.166593 -0.728476 0.579002" quat="0.936946 -0.0505159 0.10677 -0.328908" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0459869 0.0159493 0.001" pos="-0.197127 -0.787735 0.688526" quat="0.652887 -0.617357 -0.253901 -0.357971" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0783694 0.0332975 0.001" pos="-0.176144 -0.758309 0.703778" quat="0.862621 -0.12159 -0.490809 0.0143783" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104284 0.0439062 0.001" pos="0.200802 -0.680138 0.608684" quat="0.994041 0.00226316 0.0650386 -0.0874528" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.091147 0.0365279 0.001" pos="0.086453 -0.646465 0.712584" quat="0.639821 0.257308 -0.497426 0.526297" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0779418 0.0325112 0.001" pos="0.038777 -0.201526 0.538811" quat="0.596858 -0.124696 0.231873 0.757923" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0767925 0.0248786 0.001" pos="-0.185793 -0.816848 0.719219" quat="0.899916 0.0721905 -0.396806 -0.165786" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0744781 0.0241879 0.001" pos="-0.2556 -0.785048 0.684385" quat="0.623007 -0.397524 -0.145634 -0.657745" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0766547 0.0251092 0.001" pos="0.0353525 -0.732238 0.646355" quat="0.469063 -0.144024 -0.038959 -0.870471" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0657587 0.0241487 0.001" pos="-0.320225 -0.711823 0.571899" quat="0.0993113 -0.319707 -0.484324 0.808304" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.116518 0.0489295 0.001" pos="-0.210692 -0.659864 0.674274" quat="0.620914 0.267657 -0.249684 0.693169" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114185 0.0384803 0.001" pos="0.281926 -0.705336 0.563266" quat="0.926551 -0.196533 0.294496 -0.12708" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102849 0.0376665 0.001" pos="0.153004 -0.601961 0.63873" quat="0.862617 0.319742 -0.172283 0.352101" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0406379 0.015 0.001" pos="-0.273478 -0.693915 0.679375" quat="0.730517 0.0155574 -0.571101 0.374094" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0711384 0.0276434 0.001" pos="0.17642 -0.674479 0.624847" quat="0.848537 0.517616 0.0170195 0.108488" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.120701 0.0387542 0.001" pos="0.270171 -0.583722 0.670643" quat="0.907384 -0.337296 -0.0854468 0.235763" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115463 0.0364162 0.001" pos="-0.317929 -0.852455 0.559924" quat="0.483933 0.0652348 0.201722 -0.849035" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0907372 0.0282876 0.001" pos="-0.295299 -0.859973 0.589606" quat="0.526452 0.0727844 0.200728 -0.822957" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105771 0.0447762 0.001" pos="-0.365914 -0.84251 0.596449" quat="0.0892186 0.115496 0.302194 -0.942008" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0458153 0.0160795 0.001" pos="0.0525725 -0.226047 0.614361" quat="0.948393 0.0551844 -0.234061 0.206688" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0893204 0.0390073 0.001" pos="-0.336767 -0.784515 0.578449" quat="0.242249 0.318936 -0.270467 -0.875467" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0769175 0.0261831 0.001" pos="-0.0405391 -0.189871 0.530449" quat="0.505972 -0.0616404 0.51279 0.690825" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0700975 0.0239581 0.001" pos="0.041557 -0.729387 0.636024" quat="0.493679 -0.158631 0.0184032 -0.854856" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0727038 0.0240228 0.001" pos="0.100606 -0.589505 0.703607" quat="0.470514 0.0905146 -0.373822 0.794154" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0413201 0.0168754 0.001" pos="0.00487336 -0.617306 0.597597" quat="0.26477 0.166208 0.236583 0.919946" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0556957 0.0227842 0.001" pos="0.0455861 -0.714185 0.648761" quat="0.455718 0.110144 -0.517937 -0.715494" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0866657 0.0305766 0.001" pos="0.135891 -0.765272 0.565612" quat="0.845619 0.112072 0.208409 -0.478471" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.120276 0.0385016 0.001" pos="-0.0272176 -0.677211 0.693906" quat="0.0451151 -0.311278 0.0991393 -0.944056" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0659782 0.0295049 0.001" pos="0.207493 -0.591348 0.676887" quat="0.916835 0.0701153 -0.00836019 0.392972" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0690505 0.0254722 0.001" pos="-0.294711 -0.821147 0.578616" quat="0.40309 0.143566 0.242731 -0.870625" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0576583 0.0203587 0.001" pos="-0.301498 -0.790248 0.602421" quat="0.0198214 -0.0182614 0.185612 0.982253" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.121215 0.05 0.001" pos="0.163917 -0.755031 0.726899" quat="0.628404 0.0275293 -0.608813 -0.483423" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0872133 0.0331753 0.001" pos="-0.263366 -0.86905 0.606496" quat="0.590706 0.244048 -0.198632 -0.743003" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.108226 0.0354304 0.001" pos="-0.243955 -0.701281 0.723934" quat="0.656279 0.284504 -0.374994 0.58969" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100114 0.0429259 0.001" pos="-0.188976 -0.874424 0.705846" quat="0.788562 -0.354698 -0.028852 -0.501525" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0484645 0.0195962 0.001" pos="0.245967 -0.656329 0.608438" quat="0.954238 -0.170761 0.227305 0.092752" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.101501 0.0315948 0.001" pos="-0.00550398 -0.252671 0.459313" quat="0.591951 -0.252096 0.273277 0.715095" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0967832 0.0296474 0.001" pos="-0.254171 -0.661425 0.712935" quat="0.72677 0.0543806 -0.546463 0.412586" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0858767 0.0353338 0.001" pos="0.189634 -0.667076 0.63523" quat="0.970298 -0.186882 -0.100674 0.116022" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123424 0.0380962 0.001" pos="-0.204298 -0.757587 0.754792" quat="0.640015 0.502897 -0.416231 0.40525" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.11206 0.0490557 0.001" pos="0.284045 -0.572828 0.657069" quat="0.793496 -0.415183 -0.276094 0.34894" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0858569 0.0318986 0.001" pos="0.188401 -0.614694 0.734722" quat="0.589651 0.302802 -0.402349 0.631457" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11282 0.0399102 0.001" pos="-0.301204 -0.766388 0.487537" quat="0.145994 0.291087 0.13753 -0.935435" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.100671 0.0370265 0.001" pos="-0.24442 -0.708786 0.721729" quat="0.583546 0.424895 -0.24925 0.645611" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0926086 0.0365168 0.001" pos="-0.338591 -0.861124 0.575828" quat="0.080636 0.288443 -0.232367 -0.925367" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0547534 0.0226854 0.001" pos="0.234557 -0.620355 0.679642" quat="0.80511 0.146834 -0.249043 0.517895" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0540898 0.0177675 0.001" pos="0.183504 -0.707854 0.575919" quat="0.829602 0.261079 0.0247657 -0.492935" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0523695 0.0211163 0.001" pos="0.0848566 -0.219174 0.54702" quat="0.658866 -0.435653 0.0892209 0.606747" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.117465 0.049793 0.001" pos="-0.0245541 -0.713329 0.661739" quat="0.259531 -0.236517 -0.0652863 -0.934045" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0787379 0.0278183 0.001" pos="0.0974114 -0.292671 0.669216" quat="0.826049 0.00432974 -0.556951 -0.0861906" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0995795 0.0382613 0.001" pos="0.00286987 -0.181272 0.564309" quat="0.478321 0.0307184 0.246901 0.842202" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0484354 0.016933 0.001" pos="0.211819 -0.646752 0.69861" quat="0.671078 0.238971 -0.500867 0.49161" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0573537 0.02532 0.001" pos="0.0746559 -0.285604 0.560849" quat="0.792849 0.547535 0.0601623 0.260723" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0425879 0.0162086 0.001" pos="-0.309195 -0.771683 0.580237" quat="0.296868 0.195135 0.379766 -0.854149" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0425506 0.015 0.001" pos="0.167553 -0.597935 0.64627" quat="0.827059 0.219952 0.0428642 0.515516" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0918188 0.030364 0.001" pos="-0.0978165 -0.221014 0.605367" quat="0.0867572 0.132974 0.361736 0.918661" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0733033 0.0246736 0.001" pos="0.158141 -0.695655 0.562769" quat="0.970802 0.106498 0.140712 -0.162487" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.109538 0.0442658 0.001" pos="0.0438052 -0.629012 0.698961" quat="0.208926 0.575326 -0.0287625 0.790267" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0529358 0.0200937 0.001" pos="0.244252 -0.637796 0.608501" quat="0.896001 0.356758 0.245819 0.097358" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.119267 0.05 0.001" pos="-0.0089658 -0.155399 0.58007" quat="0.450797 0.0356611 0.183663 0.872799" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0867765 0.0323057 0.001" pos="-0.324679 -0.697178 0.549434" quat="0.0703586 -0.28917 -0.157208 0.941656" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0408995 0.0150541 0.001" pos="0.198305 -0.663973 0.691334" quat="0.484839 0.453073 -0.471191 0.581064" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0516382 0.0193007 0.001" pos="0.0834254 -0.212642 0.551681" quat="0.505449 -0.583339 -0.0924016 0.629046" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0831524 0.0317677 0.001" pos="-0.24332 -0.883791 0.656392" quat="0.716636 -0.00563774 0.0286599 -0.696835" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0588279 0.0192848 0.001" pos="0.147406 -0.651254 0.592147" quat="0.992866 0.0273238 -0.0440163 0.10739" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.106771 0.0370055 0.001" pos="0.191236 -0.775112 0.612518" quat="0.77558 0.0901902 -0.0709788 -0.620728" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0467943 0.0192834 0.001" pos="-0.202131 -0.79402 0.652684" quat="0.790572 0.150504 -0.590691 -0.0585566" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0665075 0.0277594 0.001" pos="-0.279471 -0.740325 0.545367" quat="0.0838887 -0.191397 0.0496663 0.976659" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0654375 0.0209276 0.001" pos="0.264625 -0.713857 0.596946" quat="0.811715 -0.41861 0.392991 -0.106971" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0877814 0.0350355 0.001" pos="-0.249909 -0.7998 0.712381" quat="-0.223303 0.60951 0.271103 0.71073" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0613771 0.0230787 0.001" pos="0.267268 -0.644837 0.61704" quat="0.967553 -0.00947252 0.210122 0.140003" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0663765 0.0253786 0.001" pos="-0.271004 -0.843432 0.598838" quat="0.529626 0.236519 -0.122481 -0.805328" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106844 0.0328858 0.001" pos="-0.188673 -0.809917 0.716988" quat="0.687901 -0.489934 -0.283734 -0.454151" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0473727 0.0196348 0.001" pos="-0.198444 -0.809323 0.562583" quat="0.524116 0.432574 -0.452902 -0.577115" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0969071 0.0306708 0.001" pos="0.161627 -0.670345 0.751533" quat="-0.173473 -0.553496 0.285254 -0.763007" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0457648 0.0196379 0.001" pos="-0.305764 -0.776098 0.622533" quat="0.472862 0.204377 -0.191118 -0.835527" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112611 0.0498264 0.001" pos="-0.359585 -0.731503 0.579939" quat="0.129882 -0.17454 -0.124877 0.968025" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0433799 0.0153997 0.001" pos="-0.273211 -0.832567 0.577153" quat="0.204468 0.378647 -0.118332 -0.894884" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0757976 0.0262417 0.001" pos="-0.214789 -0.909568 0.601774" quat="0.793769 0.255761 0.0127924 -0.551683" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115307 0.043255 0.001" pos="-0.172451 -0.781393 0.767138" quat="0.827584 0.311892 -0.429746 0.18206" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117771 0.0468514 0.001" pos="-0.360389 -0.715736 0.585944" quat="0.195218 -0.137337 -0.0725884 0.96838" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0846925 0.0300398 0.001" pos="0.042349 -0.660899 0.68883" quat="0.228803 0.494574 -0.206091 0.812756" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0557015 0.0190664 0.001" pos="0.0619963 -0.74411 0.587041" quat="0.593103 0.0275839 0.109224 -0.797206" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0775946 0.0241227 0.001" pos="-0.0356496 -0.610064 0.619351" quat="0.22074 0.118994 0.197707 0.947642" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.119307 0.0461245 0.001" pos="-0.269178 -0.872866 0.546955" quat="0.445364 0.31979 -0.233624 -0.802998" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0804687 0.0292146 0.001" pos="0.259736 -0.597839 0.632135" quat="0.909835 0.0787363 0.0182181 0.407025" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.096148 0.0360216 0.001" pos="-0.20005 -0.881629 0.66238" quat="0.806972 0.0515479 -0.156756 -0.567068" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105729 0.0360207 0.001" pos="-0.108178 -0.239495 0.597887" quat="0.157533 -0.0320296 -0.748483 0.643375" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.102392 0.0460582 0.001" pos="0.16506 -0.745023 0.548957" quat="0.889123 0.241624 0.146012 -0.360221" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0596537 0.024417 0.001" pos="-0.217494 -0.840638 0.687429" quat="0.818059 -0.0392742 -0.532414 -0.213947" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0522317 0.0201728 0.001" pos="-0.244171 -0.717577 0.65641" quat="0.499276 0.291186 -0.0555264 0.814156" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.114853 0.0367752 0.001" pos="0.271015 -0.557736 0.667106" quat="0.86023 -0.176135 -0.175351 0.445233" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0469397 0.0168891 0.001" pos="-0.311865 -0.825557 0.633587" quat="0.0477582 0.0253511 -0.217424 0.974578" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0466061 0.0193674 0.001" pos="0.0239787 -0.203297 0.549283" quat="0.814615 0.0385999 0.385124 0.431962" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0564166 0.0179932 0.001" pos="0.0392238 -0.32326 0.624031" quat="0.285582 0.624363 -0.300483 0.662061" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.115679 0.0449352 0.001" pos="-0.01008 -0.631663 0.711349" quat="0.0159628 0.367665 0.256256 0.893812" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.114254 0.0469687 0.001" pos="-0.220924 -0.873264 0.546187" quat="0.617723 -0.0512922 0.218678 -0.753636" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.103547 0.0411646 0.001" pos="0.270135 -0.582278 0.614693" quat="0.920134 0.147287 0.127921 0.339552" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0930606 0.0298271 0.001" pos="-0.274623 -0.702046 0.721736" quat="0.560926 0.22994 -0.196185 0.770715" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0692407 0.0245965 0.001" pos="-0.346976 -0.709867 0.586989" quat="-0.0159551 -0.293075 -0.321784 0.900171" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0538868 0.0178946 0.001" pos="0.204949 -0.603757 0.60496" quat="0.845175 0.346736 0.170417 0.369338" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0954928 0.0400388 0.001" pos="0.171093 -0.269023 0.652986" quat="0.88002 -0.400399 -0.189371 -0.171419" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0436427 0.0169892 0.001" pos="0.0229516 -0.237671 0.599389" quat="0.384578 0.0102198 -0.305192 0.871122" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0766661 0.033976 0.001" pos="0.0966812 -0.624739 0.667937" quat="0.773264 0.0272629 -0.529805 0.347314" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0619543 0.0267817 0.001" pos="-0.0105263 -0.193919 0.533413" quat="0.623682 -0.138306 0.402126 0.655886" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0952186 0.0337415 0.001" pos="-0.332647 -0.843467 0.565516" quat="0.164339 0.237493 0.0917631 -0.952979" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0453123 0.0176665 0.001" pos="-0.220821 -0.765301 0.672847" quat="0.740898 0.351953 -0.503857 0.270792" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0582654 0.0226837 0.001" pos="-0.219989 -0.833659 0.613948" quat="0.716689 0.195033 -0.288016 -0.604455" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0624943 0.0243792 0.001" pos="0.248803 -0.616762 0.61962" quat="0.928669 -0.169675 0.0545568 0.325281" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0508148 0.0177082 0.001" pos="-0.0367357 -0.323421 0.507009" quat="0.244891 -0.178296 -0.0284548 0.952591" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.082707 0.035613 0.001" pos="0.176602 -0.736898 0.710203" quat="0.592052 -0.162846 -0.339024 -0.712754" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0418879 0.0156577 0.001" pos="0.0216378 -0.608397 0.650066" quat="0.552398 0.188235 -0.0728944 0.808771" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.112436 0.0449471 0.001" pos="-0.341682 -0.806056 0.71458" quat="-0.0186091 0.375591 0.300246 0.876606" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.106921 0.0329373 0.001" pos="0.204091 -0.650013 0.610938" quat="0.984259 -0.169563 0.0298568 0.0398982" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0572208 0.0213388 0.001" pos="0.0644757 -0.7267 0.62324" quat="0.550244 -0.29127 0.271946 -0.733784" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.115683 0.0485688 0.001" pos="-0.232221 -0.915237 0.660913" quat="0.737367 0.0774531 -0.0829711 -0.665887" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.111712 0.0472857 0.001" pos="-0.015594 -0.766492 0.60667" quat="0.516434 0.00859536 0.038343 -0.855425" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0899584 0.0349813 0.001" pos="0.148419 -0.550597 0.705884" quat="0.694242 -0.05634 -0.29133 0.655729" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.117629 0.05 0.001" pos="-0.171398 -0.910524 0.699847" quat="0.887158 -0.101782 -0.257699 -0.36903" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0644564 0.0250884 0.001" pos="0.227961 -0.701036 0.56807" quat="0.856057 0.323446 0.187742 -0.356795" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.116144 0.0409756 0.001" pos="-0.337326 -0.886834 0.548833" quat="0.190979 0.362886 -0.114179 -0.904878" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.06166 0.0220777 0.001" pos="-0.18916 -0.819683 0.618246" quat="0.682997 -0.425284 0.0397584 -0.59251" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0750286 0.0239227 0.001" pos="0.0059159 -0.578728 0.64111" quat="0.511111 0.157266 -0.080774 0.841135" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0466306 0.0163068 0.001" pos="0.123024 -0.698482 0.695602" quat="0.425617 -0.29585 0.122813 -0.846309" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0940109 0.0332803 0.001" pos="0.259954 -0.657781 0.663289" quat="0.973785 0.221399 0.0270268 -0.0446604" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0457167 0.0150801 0.001" pos="0.0153387 -0.604031 0.625079" quat="0.401965 0.299432 0.223309 0.836001" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0450143 0.0176937 0.001" pos="-0.234583 -0.837457 0.635553" quat="0.679907 0.16792 -0.125806 -0.702639" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.071349 0.0288812 0.001" pos="-0.296496 -0.84932 0.630302" quat="0.297254 0.34523 -0.369088 -0.810081" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.121409 0.0473855 0.001" pos="-0.296785 -0.64013 0.685143" quat="0.530568 0.32248 -0.0294394 0.78335" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0955623 0.0305455 0.001" pos="0.0841987 -0.168168 0.531083" quat="0.738297 -0.00404132 0.417928 0.529374" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0512438 0.0198681 0.001" pos="0.0784846 -0.745055 0.585742" quat="0.61249 0.26351 -0.080715 -0.74088" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.114984 0.05 0.001" pos="-0.0160479 -0.164276 0.62979" quat="0.354131 0.155863 0.0910547 0.917609" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0912933 0.0350011 0.001" pos="0.0804204 -0.580281 0.690552" quat="0.833578 -0.022157 -0.344031 0.431624" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.111933 0.0477986 0.001" pos="0.112341 -0.18837 0.612379" quat="0.916601 0.296848 -0.0271881 0.266429" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0761181 0.0305612 0.001" pos="0.14612 -0.737432 0.637758" quat="0.632036 0.23672 -0.506288 -0.536811" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0905466 0.029925 0.001" pos="0.274386 -0.590157 0.640239" quat="0.883088 0.26374 0.150106 0.357863" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.121797 0.0479879 0.001" pos="-0.150469 -0.832313 0.694984" quat="0.852624 -0.126354 -0.392986 -0.320357" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0585351 0.0216867 0.001" pos="-0.301959 -0.792572 0.63411" quat="0.567709 0.0984748 -0.160647 -0.801375" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.101875 0.0319837 0.001" pos="0.149543 -0.567846 0.637881" quat="0.889546 0.116127 -0.0908319 0.432403" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0552151 0.0205264 0.001" pos="0.194182 -0.721616 0.686943" quat="0.440289 -0.456763 0.0209217 -0.772706" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0618247 0.0185853 0.001" pos="0.104915 -0.651181 0.680011" quat="0.682742 0.352363 -0.338093 0.543504" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0749435 0.0305383 0.001" pos="-0.279512 -0.84297 0.602526" quat="0.30578 0.355326 -0.381501 -0.79668" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0621469 0.0226144 0.001" pos="0.147786 -0.577068 0.697184" quat="0.685145 0.079161 -0.164486 0.705163" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.106458 0.0388059 0.001" pos="-0.321685 -0.748164 0.56359" quat="0.0218379 -0.124504 -0.171557 0.977031" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.111544 0.0499704 0.001" pos="-0.350578 -0.787736 0.530961" quat="0.0627461 0.338464 -0.282777 -0.895289" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0902809 0.0389858 0.001" pos="-0.275611 -0.871449 0.604871" quat="0.596696 0.137692 -0.0251531 -0.790166" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.0954181 0.0371775 0.001" pos="-0.076608 -0.253465 0.650149" quat="-0.00963064 0.357045 0.163394 0.919635" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.10976 -0.34334 0.3" quat="0.979326 0 0 -0.202288" material="board"/>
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
    <body name="avocado" pos="0.000239577 -0.38334 0.561161" quat="0.999265 -0.0153846 -0.0351078 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220009 0.0220009 0.0285376" pos="0 0 -0.0101877" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145678 0.0145678 0.0253278" pos="0 0 0.0133975" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0367253 0.000821463 -0.00167692 0.0543587" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000821463 -0.00167692 0.0543587 0.00328585 -0.00670767 0.0719922" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00328585 -0.00670767 0.0719922 0.00739316 -0.0150923 0.0896257" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0123422 -0.0943034 0.539272" xyaxes="-0.993276 0.115768 0 0.00879384 0.07545 0.997111" fovy="69.4"/>
  </worldbody>
</mujoco>
