<mujoco model="hard-v2-214">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.291284" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.291284 0.0943724 -0.593286 0.524901" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0943724 -0.593286 0.524901 0.193858 -0.69743 0.674842" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.193858 -0.69743 0.674842 0.230638 -0.810464 0.748708" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.193858 -0.69743 0.674842 0.303402 -0.803914 0.732534" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.193858 -0.69743 0.674842 0.333082 -0.723037 0.753851" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0943724 -0.593286 0.524901 0.227806 -0.579411 0.679384" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.227806 -0.579411 0.679384 0.298394 -0.646775 0.808846" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.227806 -0.579411 0.679384 0.256721 -0.591772 0.830224" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.291284 0.0418482 -0.467929 0.449687" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0418482 -0.467929 0.449687 0.0415521 -0.382287 0.539228" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0415521 -0.382287 0.539228 0.021498 -0.307748 0.571714" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0415521 -0.382287 0.539228 0.0793798 -0.308416 0.568737" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0418482 -0.467929 0.449687 0.0853888 -0.387729 0.529635" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0853888 -0.387729 0.529635 0.0788345 -0.35487 0.594318" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0853888 -0.387729 0.529635 0.0765035 -0.329489 0.583992" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0853888 -0.387729 0.529635 0.138115 -0.3198 0.568716" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0418482 -0.467929 0.449687 0.0179947 -0.398729 0.548454" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0179947 -0.398729 0.548454 0.0062809 -0.376992 0.631624" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0179947 -0.398729 0.548454 -0.00406519 -0.381215 0.627247" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.291284 -0.0655654 -0.532345 0.414518" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0655654 -0.532345 0.414518 -0.109074 -0.491376 0.495538" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.109074 -0.491376 0.495538 -0.125179 -0.434077 0.52466" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.109074 -0.491376 0.495538 -0.162282 -0.444853 0.533438" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.109074 -0.491376 0.495538 -0.1473 -0.496062 0.551126" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0655654 -0.532345 0.414518 -0.136292 -0.587208 0.474346" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.136292 -0.587208 0.474346 -0.171012 -0.586666 0.529241" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.136292 -0.587208 0.474346 -0.158657 -0.60266 0.538803" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.136292 -0.587208 0.474346 -0.167603 -0.613045 0.539564" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0655654 -0.532345 0.414518 -0.123235 -0.481757 0.483018" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.123235 -0.481757 0.483018 -0.181684 -0.471593 0.519281" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.123235 -0.481757 0.483018 -0.194029 -0.465872 0.508844" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.227806 -0.579411 0.679384 -0.0387417 -0.386293 0.651482" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0540012 0.0228849 0.001" pos="-0.219132 -0.441501 0.473121" quat="0.290851 -0.291612 0.118245 0.903541" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0814091 0.0297093 0.001" pos="0.279336 -0.678813 0.795975" quat="0.813249 -0.00736251 -0.0595129 -0.578818" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122053 0.0407359 0.001" pos="0.370921 -0.747339 0.753752" quat="0.728057 0.493712 -0.0664959 -0.470914" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0597496 0.025382 0.001" pos="0.066998 -0.337831 0.629477" quat="0.934486 0.123551 -0.0754125 0.325245" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113232 0.044519 0.001" pos="0.114493 -0.410308 0.691017" quat="0.920888 -0.270507 -0.198934 -0.198031" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.12327 0.0420632 0.001" pos="0.13824 -0.836945 0.642779" quat="0.298644 0.419889 -0.429771 -0.741486" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0529514 0.0207637 0.001" pos="0.334735 -0.712827 0.680789" quat="0.932755 0.0548173 0.356132 -0.0115468" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0601835 0.0194392 0.001" pos="0.0508009 -0.335069 0.639195" quat="0.888553 0.226022 -0.0879226 0.389431" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0673804 0.0244938 0.001" pos="-0.0265468 -0.28887 0.513905" quat="0.28948 -0.302769 0.0819516 0.904332" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0800537 0.0335002 0.001" pos="-0.214445 -0.431442 0.518152" quat="0.0917882 0.0104168 0.0541265 0.994252" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0704401 0.0300213 0.001" pos="0.325621 -0.633489 0.809487" quat="0.963414 -0.0372354 -0.00645167 -0.26534" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123468 0.0471494 0.001" pos="-0.0654187 -0.55942 0.633109" quat="0.852281 -0.147236 -0.369981 -0.339195" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0701679 0.0284149 0.001" pos="-0.0736599 -0.420902 0.604832" quat="0.200756 -0.0312974 -0.0845735 -0.975482" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123899 0.0443989 0.001" pos="-0.300417 -0.572535 0.536038" quat="0.146172 -0.0232257 -0.0699133 0.986512" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0989175 0.0406564 0.001" pos="0.224515 -0.901024 0.67987" quat="0.614182 0.309688 0.132041 -0.713749" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.112066 0.0344724 0.001" pos="-0.206193 -0.421798 0.423118" quat="0.31854 -0.309695 0.230863 0.865635" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0647088 0.021135 0.001" pos="0.0856353 -0.369303 0.606799" quat="0.920159 -0.325059 -0.206364 0.0711149" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0545246 0.0230228 0.001" pos="-0.211739 -0.643401 0.498138" quat="0.315845 0.10912 0.154333 -0.929794" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105931 0.0409077 0.001" pos="-0.157898 -0.42656 0.652897" quat="0.546361 0.468632 -0.452421 0.526488" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0606896 0.020904 0.001" pos="0.270295 -0.824604 0.665092" quat="0.665126 0.318808 0.145757 -0.659337" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0663754 0.0234539 0.001" pos="-0.233 -0.629758 0.504246" quat="0.231647 0.188005 -0.282487 -0.911699" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0508306 0.0221929 0.001" pos="0.201139 -0.634051 0.740762" quat="0.303713 -0.281258 0.0673376 -0.907809" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0880723 0.0332308 0.001" pos="0.349132 -0.716717 0.758131" quat="0.882852 -0.00677559 0.212608 -0.418718" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.103942 0.038414 0.001" pos="-0.172965 -0.515712 0.59836" quat="0.541956 0.386255 -0.0585362 0.744086" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0453258 0.01568 0.001" pos="0.32361 -0.597976 0.823697" quat="0.878804 0.0189142 -0.26437 0.396804" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.113202 0.0453554 0.001" pos="-0.00208958 -0.327976 0.677138" quat="0.11292 0.595612 -0.0303681 0.794716" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116066 0.0353535 0.001" pos="-0.244243 -0.508159 0.469419" quat="0.0310092 0.182032 -0.152842 -0.970846" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.109465 0.0484332 0.001" pos="-0.221003 -0.346706 0.532582" quat="0.595574 -0.192172 -0.379911 0.681197" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0565352 0.0228271 0.001" pos="0.261932 -0.704609 0.805467" quat="0.539614 -0.0522619 -0.0406869 -0.839303" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111552 0.0471061 0.001" pos="-0.226521 -0.391824 0.467388" quat="0.255958 -0.161167 0.247076 0.920578" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.109786 0.0436074 0.001" pos="0.36315 -0.633154 0.783432" quat="0.9793 0.079125 -0.0303275 -0.183821" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0797733 0.0306532 0.001" pos="0.177243 -0.799725 0.811838" quat="0.352056 -0.379245 -0.43344 -0.737808" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0704287 0.0291364 0.001" pos="0.313663 -0.655304 0.834621" quat="0.814528 -0.41209 0.158736 -0.376204" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.112931 0.0402633 0.001" pos="0.222116 -0.276435 0.482519" quat="0.901469 -0.125133 0.341038 0.235349" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.09485 0.0294306 0.001" pos="0.25025 -0.883971 0.760759" quat="0.571114 -0.103586 -0.15256 -0.79989" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0718115 0.0289991 0.001" pos="0.0510959 -0.372012 0.646307" quat="0.31823 -0.487394 -0.209968 -0.785551" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0999125 0.0325668 0.001" pos="0.22765 -0.858073 0.669789" quat="0.637979 0.0658892 0.151335 -0.752156" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0962891 0.0379906 0.001" pos="0.194816 -0.88174 0.678729" quat="0.565541 0.218466 0.153253 -0.780352" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0832496 0.0255423 0.001" pos="0.306759 -0.775104 0.818284" quat="0.446492 -0.553028 -0.0415185 -0.702198" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.072471 0.031307 0.001" pos="-0.216745 -0.493913 0.496898" quat="0.150346 0.0876907 0.0658048 -0.982536" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0931681 0.0390403 0.001" pos="0.164862 -0.381506 0.654235" quat="0.946767 -0.0359245 -0.28719 -0.140941" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119954 0.038693 0.001" pos="0.324763 -0.703278 0.877261" quat="0.555236 0.476891 -0.458746 0.503826" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0713836 0.024215 0.001" pos="-0.0921686 -0.393937 0.462022" quat="0.792376 0.14592 0.435776 0.401183" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0989534 0.0322959 0.001" pos="-0.197807 -0.37548 0.563873" quat="0.55625 0.319113 -0.0418755 0.766159" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0568476 0.0214209 0.001" pos="0.263792 -0.844768 0.759322" quat="0.388221 -0.444152 0.235669 -0.772317" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0457681 0.0196357 0.001" pos="-0.173579 -0.548055 0.540387" quat="0.468771 -0.177478 0.381604 -0.776617" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0836601 0.028024 0.001" pos="0.0883949 -0.252576 0.614295" quat="0.306677 0.419175 0.291974 0.803114" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0525755 0.0200603 0.001" pos="0.348857 -0.792112 0.689813" quat="0.760689 0.583558 0.229783 -0.167367" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121474 0.0487609 0.001" pos="0.00294422 -0.49699 0.690771" quat="0.674889 -0.163904 -0.211233 -0.687779" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0613612 0.0223916 0.001" pos="0.326594 -0.724908 0.824782" quat="0.714504 -0.0898945 -0.683574 -0.118872" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113823 0.0419857 0.001" pos="0.32077 -0.74509 0.735652" quat="0.696022 -0.415413 0.448236 -0.376922" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.120288 0.044914 0.001" pos="-0.189866 -0.715473 0.539705" quat="0.588281 -0.203353 0.087818 -0.777728" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0677848 0.0291181 0.001" pos="0.128467 -0.265962 0.512421" quat="0.636718 -0.312151 0.122424 0.69438" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0665196 0.0216979 0.001" pos="-0.101292 -0.490292 0.617557" quat="0.767953 0.433021 -0.390283 0.265367" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.116196 0.0448871 0.001" pos="0.410157 -0.690992 0.660356" quat="0.816664 0.461097 0.34138 -0.0625287" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.10313 0.0436142 0.001" pos="0.19026 -0.776139 0.836204" quat="0.130765 -0.607917 -0.114606 -0.774728" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0756235 0.0238038 0.001" pos="0.336683 -0.659732 0.683705" quat="0.921664 0.109284 0.243058 0.281984" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.108152 0.0367783 0.001" pos="0.0216981 -0.261582 0.604205" quat="0.734193 0.0883213 0.0796797 0.668439" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0521238 0.0169651 0.001" pos="-0.144592 -0.431698 0.546484" quat="0.610191 0.138671 -0.0733673 0.776566" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0683149 0.0211574 0.001" pos="0.301599 -0.739206 0.651113" quat="0.898154 -0.155564 0.383673 -0.148036" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.110704 0.0414823 0.001" pos="0.0537614 -0.474792 0.689226" quat="0.821794 -0.0868385 -0.278686 -0.489333" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0758731 0.0231294 0.001" pos="0.235163 -0.505191 0.823638" quat="0.564882 0.323537 0.103436 0.752019" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107709 0.0427612 0.001" pos="-0.286585 -0.602782 0.517736" quat="0.0265466 -0.073636 -0.109144 0.990939" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0746458 0.0228507 0.001" pos="0.327144 -0.632858 0.794081" quat="0.898508 -0.356572 0.0790233 -0.243508" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0987781 0.0309816 0.001" pos="-0.258048 -0.597897 0.461734" quat="0.0672736 0.147024 0.1221 -0.97926" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112083 0.0461225 0.001" pos="0.334173 -0.794292 0.859073" quat="0.663695 -0.252593 -0.404422 -0.576324" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0579708 0.0189433 0.001" pos="0.316105 -0.627981 0.816206" quat="0.953114 -0.141364 0.0225842 -0.266608" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.052272 0.0185741 0.001" pos="-0.164695 -0.680135 0.535554" quat="0.696203 -0.192142 0.223457 -0.65456" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118456 0.0357535 0.001" pos="0.332934 -0.747786 0.883486" quat="0.604974 -0.37775 -0.513734 -0.476853" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0532997 0.0189718 0.001" pos="-0.167498 -0.561157 0.555556" quat="0.565912 -0.178557 0.189515 -0.782269" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0959998 0.0381367 0.001" pos="-0.247071 -0.67441 0.497368" quat="0.349063 0.036175 0.341502 -0.871907" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0842996 0.026236 0.001" pos="0.0872099 -0.352765 0.63519" quat="0.944278 0.130359 -0.20429 0.222736" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0580867 0.01861 0.001" pos="-0.176281 -0.537761 0.495368" quat="0.300728 0.187772 -0.158257 -0.921553" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0691476 0.0210316 0.001" pos="0.0584281 -0.313333 0.634499" quat="0.785837 -0.430006 -0.278325 0.346541" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0769282 0.0254397 0.001" pos="0.286798 -0.538749 0.781934" quat="0.804134 0.187804 -0.259781 0.500612" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0598581 0.0233644 0.001" pos="-0.208771 -0.493128 0.512805" quat="0.012785 -0.171426 0.00193096 0.985112" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114893 0.0397667 0.001" pos="-0.102148 -0.51575 0.613328" quat="0.805231 0.24332 -0.246313 0.481381" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0705263 0.0270394 0.001" pos="-0.149211 -0.421782 0.446302" quat="0.515754 -0.169039 0.422675 0.725788" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0982058 0.0303645 0.001" pos="-0.230301 -0.701702 0.507558" quat="0.468822 0.0573106 0.19649 -0.859251" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121995 0.0452784 0.001" pos="-0.098427 -0.305023 0.624399" quat="0.0823716 0.208644 -0.120633 0.967021" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.111466 0.0494354 0.001" pos="0.383166 -0.669424 0.658663" quat="0.725826 -0.592468 0.106053 0.333035" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0585533 0.0213032 0.001" pos="0.175781 -0.832296 0.785558" quat="0.348004 -0.155558 -0.468744 -0.796853" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.105985 0.0450589 0.001" pos="0.00690253 -0.217949 0.554839" quat="0.441931 -0.157348 -0.210038 0.857801" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0786945 0.0352919 0.001" pos="0.288828 -0.674178 0.804681" quat="0.655417 -0.386668 -0.644873 -0.0710978" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122348 0.0426698 0.001" pos="-0.278293 -0.560263 0.478432" quat="0.345719 0.169654 -0.0226079 -0.922597" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.103748 0.0430981 0.001" pos="0.373433 -0.777906 0.650635" quat="0.896818 0.328368 0.276755 -0.106297" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0732504 0.0261012 0.001" pos="0.190343 -0.654404 0.73843" quat="0.483468 0.13184 -0.49109 -0.712536" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110385 0.036501 0.001" pos="-0.270724 -0.49228 0.508964" quat="0.168673 0.0464154 0.154956 -0.972308" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122673 0.040498 0.001" pos="-0.2185 -0.570188 0.607635" quat="0.39024 -0.460737 0.10753 -0.789855" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0886125 0.0321334 0.001" pos="-0.0161669 -0.319281 0.587225" quat="0.188576 0.0471429 0.222952 0.955253" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.116677 0.05 0.001" pos="-0.227848 -0.507765 0.576931" quat="0.431845 0.23217 -0.00879574 0.87151" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0906314 0.0407083 0.001" pos="-0.201724 -0.414836 0.592805" quat="0.588818 0.239026 -0.460318 0.619893" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119414 0.05 0.001" pos="0.423721 -0.76918 0.665973" quat="0.910238 0.0928937 0.336382 -0.222899" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0883825 0.0333387 0.001" pos="0.156308 -0.309183 0.510039" quat="0.961107 0.0442281 0.256145 0.0933105" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.105682 0.0339539 0.001" pos="0.167314 -0.666504 0.836571" quat="0.207539 -0.337968 0.465233 -0.791369" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0812135 0.0299744 0.001" pos="-0.223906 -0.502741 0.559905" quat="0.294818 -0.121843 -0.280878 -0.905176" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113615 0.0445117 0.001" pos="-0.0386479 -0.334025 0.641102" quat="0.0770665 -0.215414 -0.254312 -0.939672" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0768422 0.0305173 0.001" pos="0.292057 -0.673669 0.68538" quat="0.840282 -0.171234 0.296497 -0.42035" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0573859 0.0198625 0.001" pos="0.358221 -0.735532 0.690681" quat="0.829429 -0.403661 0.383698 0.0433707" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.123956 0.0376986 0.001" pos="-0.0793147 -0.267732 0.624958" quat="0.413145 0.145999 0.350556 0.827711" material="leaf"/>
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
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0214722 -0.381211 0.535524" quat="0.998616 0.0101593 -0.051599 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220913 0.0220913 0.0323371" pos="0 0 -0.00648489" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173523 0.0173523 0.030294" pos="0 0 0.00852807" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.036822 -0.000580238 -0.00030102 0.0636145" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000580238 -0.00030102 0.0636145 -0.00232095 -0.00120408 0.0904071" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00232095 -0.00120408 0.0904071 -0.00522214 -0.00270918 0.1172" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0147822 0.00609554 0.55747" xyaxes="-0.999987 0.00515056 0 -0.00040619 -0.0788622 0.996885" fovy="69.4"/>
  </worldbody>
</mujoco>
