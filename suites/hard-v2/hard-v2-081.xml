<mujoco model="hard-v2-081">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.358086" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.358086 -0.0252004 -0.489896 0.5098" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0252004 -0.489896 0.5098 -0.00660748 -0.413242 0.60165" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.00660748 -0.413242 0.60165 -0.0432647 -0.362597 0.654186" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.00660748 -0.413242 0.60165 0.0287901 -0.332894 0.63135" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0252004 -0.489896 0.5098 -0.0243651 -0.422718 0.584173" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0243651 -0.422718 0.584173 -0.00798129 -0.373767 0.617272" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0243651 -0.422718 0.584173 -0.0488773 -0.372264 0.627967" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.358086 -0.0561844 -0.584395 0.553094" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0561844 -0.584395 0.553094 -0.0965795 -0.685373 0.640712" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0965795 -0.685373 0.640712 -0.154809 -0.714494 0.703456" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0965795 -0.685373 0.640712 -0.14503 -0.703849 0.715689" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0965795 -0.685373 0.640712 -0.0965599 -0.767223 0.682075" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0561844 -0.584395 0.553094 -0.122614 -0.677569 0.632767" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.122614 -0.677569 0.632767 -0.154833 -0.711395 0.713725" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.122614 -0.677569 0.632767 -0.170154 -0.759467 0.667219" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.358086 0.0701801 -0.609276 0.515927" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0701801 -0.609276 0.515927 0.0798619 -0.671946 0.632816" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0798619 -0.671946 0.632816 0.0702842 -0.701003 0.71665" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0798619 -0.671946 0.632816 0.12791 -0.676728 0.717977" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0798619 -0.671946 0.632816 0.065216 -0.715842 0.699512" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0701801 -0.609276 0.515927 0.138267 -0.699304 0.567514" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.138267 -0.699304 0.567514 0.182702 -0.778587 0.582437" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.138267 -0.699304 0.567514 0.210167 -0.717117 0.587953" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.138267 -0.699304 0.567514 0.168353 -0.781243 0.579879" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0701801 -0.609276 0.515927 0.128976 -0.709321 0.568512" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.128976 -0.709321 0.568512 0.206229 -0.738673 0.619104" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.128976 -0.709321 0.568512 0.184633 -0.764324 0.569158" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.128976 -0.709321 0.568512 0.138432 -0.788475 0.584592" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.358086 0.160975 -0.497479 0.595099" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.160975 -0.497479 0.595099 0.206715 -0.37207 0.759942" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.206715 -0.37207 0.759942 0.213749 -0.358222 0.766639" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.206715 -0.37207 0.759942 0.211825 -0.358591 0.768932" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.160975 -0.497479 0.595099 0.27747 -0.525846 0.724838" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.27747 -0.525846 0.724838 0.304131 -0.528196 0.857013" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.27747 -0.525846 0.724838 0.347147 -0.478505 0.831759" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.183938 -0.43452 0.677856 0.0662776 -0.34564 0.642886" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0849205 0.031474 0.001" pos="0.202837 -0.82759 0.650212" quat="0.866874 0.266112 -0.409512 -0.100075" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.106375 0.0454211 0.001" pos="0.135658 -0.561473 0.680312" quat="0.816276 -0.0677881 -0.157506 0.551625" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.106314 0.0334524 0.001" pos="-0.0429109 -0.67097 0.748303" quat="0.154693 0.0976332 -0.241936 0.952893" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0615866 0.0237313 0.001" pos="-0.0413472 -0.774916 0.634821" quat="0.927486 0.0169084 0.195008 -0.31852" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0879935 0.0340383 0.001" pos="0.0753271 -0.603358 0.754948" quat="0.545562 0.13975 -0.37581 0.735934" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0879031 0.0324296 0.001" pos="0.427968 -0.42941 0.791179" quat="0.913864 0.239911 0.265958 0.191213" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0519814 0.0158815 0.001" pos="-0.000599136 -0.728284 0.699799" quat="0.0914411 0.0185655 -0.220534 -0.970906" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0902609 0.0292315 0.001" pos="0.117195 -0.354556 0.658072" quat="0.970929 0.166269 -0.167355 0.0405468" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10897 0.0452733 0.001" pos="0.1718 -0.712321 0.752165" quat="0.941331 -0.172497 -0.278644 -0.0806113" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.057198 0.0233102 0.001" pos="-0.215029 -0.702506 0.676589" quat="0.0188175 0.0590975 -0.0492935 -0.996857" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0798237 0.0313467 0.001" pos="0.193082 -0.830747 0.628378" quat="0.690194 -0.317508 -0.163446 -0.62937" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0487994 0.0161725 0.001" pos="0.25621 -0.496245 0.884456" quat="0.329287 0.126531 -0.314487 0.881282" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0934275 0.0375625 0.001" pos="-0.1007 -0.788956 0.766167" quat="0.815352 0.199059 -0.380334 -0.388487" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0434444 0.015 0.001" pos="0.212593 -0.778575 0.62332" quat="0.89788 0.105565 -0.421149 -0.0728061" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0695826 0.0304116 0.001" pos="0.394158 -0.482928 0.755334" quat="0.97852 0.0301377 0.181484 0.0930276" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.1142 0.05 0.001" pos="0.435012 -0.411323 0.770485" quat="0.839809 0.401006 0.319748 0.17798" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0624409 0.0247732 0.001" pos="-0.172718 -0.814044 0.612339" quat="0.633399 0.28679 0.255205 -0.671883" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.111366 0.0338154 0.001" pos="0.287987 -0.649083 0.884939" quat="0.629359 -0.210405 0.040765 -0.746978" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121882 0.0479173 0.001" pos="-0.092661 -0.333281 0.716905" quat="0.349573 0.261698 -0.464219 0.770593" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.108792 0.0452833 0.001" pos="0.25973 -0.832858 0.559177" quat="0.741728 0.40735 0.0343118 -0.531722" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.114751 0.0387444 0.001" pos="0.0259271 -0.282318 0.520411" quat="0.73656 -0.0434286 0.489879 0.46434" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.112827 0.0447526 0.001" pos="0.447161 -0.509977 0.766491" quat="0.909715 0.394054 0.081735 -0.102273" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0807966 0.0246851 0.001" pos="0.145088 -0.85107 0.535167" quat="0.452714 0.328204 -0.0610916 -0.826801" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.050681 0.0160503 0.001" pos="-0.154257 -0.786572 0.614211" quat="0.606686 0.396718 0.105864 -0.680691" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0580422 0.0234682 0.001" pos="-0.236198 -0.74342 0.673054" quat="0.00777237 0.0797135 0.391903 0.916514" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.108832 0.039969 0.001" pos="-0.194943 -0.597783 0.753079" quat="0.443476 0.310081 0.209357 0.814462" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121203 0.0432229 0.001" pos="0.190803 -0.866352 0.624602" quat="0.707706 0.113146 -0.200347 -0.667991" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.111019 0.0453586 0.001" pos="-0.145565 -0.408437 0.700242" quat="0.244442 -0.237956 -0.308871 -0.88782" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.093304 0.035895 0.001" pos="-0.266819 -0.733237 0.668728" quat="0.036628 0.0414575 -0.0651051 0.996344" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0704178 0.0216277 0.001" pos="0.158357 -0.678496 0.669023" quat="0.970412 -0.143054 -0.185523 -0.0584527" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0460567 0.0201541 0.001" pos="0.182909 -0.653184 0.70578" quat="0.969199 -0.105078 0.0805402 0.207664" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111506 0.0375428 0.001" pos="0.0365672 -0.861967 0.599634" quat="0.31127 0.0224144 -0.256865 -0.914674" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0558783 0.0193776 0.001" pos="0.00160894 -0.716565 0.72073" quat="0.119798 -0.0102891 -0.236607 -0.964137" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0620467 0.0277322 0.001" pos="0.0961193 -0.810417 0.632348" quat="0.450847 -0.191869 -0.416914 -0.765576" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122076 0.0385165 0.001" pos="0.0376501 -0.255543 0.522919" quat="0.722926 -0.161178 0.409437 0.532692" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0744534 0.0263248 0.001" pos="-0.113969 -0.777946 0.714396" quat="0.639199 -0.539683 -0.0850649 -0.541231" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0775775 0.0300505 0.001" pos="0.239299 -0.673821 0.670473" quat="0.844854 0.0301642 -0.341696 0.410555" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0908678 0.0350824 0.001" pos="0.241378 -0.803763 0.550168" quat="0.864418 -0.0257091 0.325971 -0.381921" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0599753 0.0263932 0.001" pos="0.236818 -0.7584 0.609134" quat="0.957834 -0.189103 -0.204091 -0.0717017" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0755306 0.0276082 0.001" pos="-0.0716183 -0.781864 0.597643" quat="0.782992 0.157287 0.320608 -0.509308" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.111535 0.0487945 0.001" pos="0.224876 -0.806999 0.508643" quat="0.917889 -0.128374 0.321764 -0.193568" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.09461 0.0323332 0.001" pos="-0.181152 -0.793275 0.746726" quat="0.216874 -0.259011 -0.290725 -0.895186" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0537711 0.0200401 0.001" pos="-0.180052 -0.647063 0.732372" quat="0.493283 0.0452562 -0.16769 0.852352" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0759516 0.030673 0.001" pos="0.147553 -0.591276 0.724754" quat="0.745545 0.301999 0.0947591 0.586498" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0636674 0.0253842 0.001" pos="0.304843 -0.417794 0.812001" quat="0.595393 0.085326 -0.0113323 0.79881" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.119249 0.05 0.001" pos="0.414407 -0.604264 0.865708" quat="0.954019 -0.0237456 -0.0265373 -0.297624" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.111487 0.0364194 0.001" pos="0.28591 -0.795527 0.538995" quat="0.900676 -0.0613277 0.36688 -0.224544" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0784692 0.0351317 0.001" pos="-0.140426 -0.804749 0.712394" quat="0.747433 -0.00479772 -0.0860606 -0.658721" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0720427 0.0274377 0.001" pos="-0.173814 -0.791749 0.670999" quat="0.232838 0.0451397 -0.106572 -0.965604" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0641925 0.0245029 0.001" pos="-0.116941 -0.773891 0.714142" quat="0.60733 -0.470194 0.249828 -0.589621" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0819051 0.0275309 0.001" pos="-0.222536 -0.706649 0.640087" quat="-0.0223446 0.224491 -0.137679 -0.964442" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0981914 0.0430365 0.001" pos="0.38004 -0.374095 0.802969" quat="0.706341 0.3826 0.412658 0.429434" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.097214 0.0420519 0.001" pos="0.203157 -0.800594 0.482044" quat="0.760993 0.274685 0.40667 -0.424332" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.098198 0.039584 0.001" pos="0.140158 -0.848187 0.494916" quat="0.544999 0.289967 0.296681 -0.728612" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107309 0.0438274 0.001" pos="0.385661 -0.438287 0.872136" quat="0.904615 0.122335 -0.0131526 0.408085" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0401962 0.0172877 0.001" pos="0.231775 -0.76199 0.595064" quat="0.924728 -0.293672 -0.232864 -0.0664006" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0727879 0.0316847 0.001" pos="0.246672 -0.793051 0.640791" quat="0.838491 -0.401598 -0.284142 -0.23434" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0554426 0.0218718 0.001" pos="0.236276 -0.789734 0.538078" quat="0.856606 0.382745 0.271991 -0.2139" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.11826 0.0416059 0.001" pos="0.230764 -0.429713 0.908158" quat="0.391996 0.267807 0.0995739 0.874473" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119326 0.0379516 0.001" pos="-0.0942262 -0.434265 0.72523" quat="0.426843 -0.33418 -0.447651 -0.711152" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0479595 0.0166075 0.001" pos="0.170072 -0.787952 0.608461" quat="0.695376 -0.309871 -0.17375 -0.624694" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0952591 0.0354813 0.001" pos="-0.075475 -0.701881 0.788416" quat="0.903583 0.197977 -0.359902 0.121708" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115282 0.0438891 0.001" pos="0.0639341 -0.297706 0.54053" quat="0.880169 -0.0543711 0.308809 0.356346" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.124699 0.049952 0.001" pos="0.222477 -0.76929 0.683427" quat="0.919133 -0.137942 0.137043 -0.342615" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121987 0.05 0.001" pos="0.234866 -0.684632 0.637811" quat="0.965645 0.219294 0.122307 -0.0669451" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0567323 0.0244269 0.001" pos="0.393519 -0.529241 0.837725" quat="0.929876 -0.00337613 -0.111851 -0.35044" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0797119 0.0292514 0.001" pos="-0.119463 -0.766993 0.767802" quat="0.306285 -0.534128 -0.309381 -0.724694" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.101459 0.0444962 0.001" pos="0.0103977 -0.269164 0.626303" quat="0.759575 -0.333552 -0.157258 0.535779" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0473449 0.0163979 0.001" pos="0.160477 -0.814537 0.52902" quat="0.596417 0.298313 0.349207 -0.658293" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0943081 0.0343289 0.001" pos="0.235142 -0.792835 0.578369" quat="0.953436 0.23151 -0.0515227 -0.1863" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.117052 0.05 0.001" pos="0.177308 -0.807254 0.685741" quat="0.681042 -0.354541 -0.339154 -0.54356" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0738773 0.0224564 0.001" pos="-0.178923 -0.793697 0.692611" quat="0.590412 -0.10627 0.31408 -0.735849" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0626008 0.0262624 0.001" pos="0.385323 -0.536839 0.865841" quat="0.854788 0.12375 -0.313984 -0.394255" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0409164 0.0177126 0.001" pos="-0.153852 -0.680077 0.74456" quat="0.280847 0.627218 0.142803 0.712271" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0435472 0.015 0.001" pos="-0.0124574 -0.326427 0.628539" quat="0.845839 0.30917 0.144135 0.410116" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0684336 0.0255886 0.001" pos="-0.0781018 -0.771688 0.598272" quat="0.779336 -0.0576893 0.464855 -0.416193" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.068905 0.0224161 0.001" pos="-0.233638 -0.728611 0.694536" quat="0.0745421 0.126023 -0.33897 -0.929334" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0654953 0.0277831 0.001" pos="0.147463 -0.824859 0.515881" quat="0.747077 0.0532293 0.532108 -0.394847" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.11124 0.0353078 0.001" pos="0.272706 -0.759221 0.544061" quat="0.978599 -0.143446 0.128364 -0.0727297" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.1181 0.0397295 0.001" pos="-0.192189 -0.757092 0.750745" quat="0.285453 -0.243545 -0.486811 -0.788808" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0646429 0.0223723 0.001" pos="0.0184187 -0.738158 0.633337" quat="0.372039 0.0784982 0.170502 -0.90904" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0406047 0.0177664 0.001" pos="0.221611 -0.768547 0.551355" quat="0.829629 0.489925 0.200029 -0.177984" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0490522 0.0185263 0.001" pos="0.12253 -0.726798 0.672988" quat="0.88383 -0.284761 0.0524688 -0.367426" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0410355 0.0182988 0.001" pos="-0.19813 -0.72963 0.626665" quat="0.0964681 0.218053 0.118457 -0.963906" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0463376 0.0168917 0.001" pos="-0.107433 -0.734264 0.74523" quat="0.93296 0.126386 -0.296889 -0.159592" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113558 0.0465315 0.001" pos="0.28494 -0.643204 0.621403" quat="0.874132 0.294176 0.0834145 0.377355" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124286 0.0389041 0.001" pos="-0.0713469 -0.74178 0.698858" quat="0.0954665 -0.00278453 0.0224803 -0.995175" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0435312 0.015 0.001" pos="0.228666 -0.734094 0.640825" quat="0.809689 0.0492624 -0.566616 -0.144649" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0922335 0.0289681 0.001" pos="0.153974 -0.851364 0.525072" quat="0.455281 0.433853 -0.250778 -0.735936" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0623593 0.0240981 0.001" pos="-0.144998 -0.631436 0.727266" quat="0.521142 0.352687 0.0707136 0.773965" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0856302 0.029457 0.001" pos="0.410259 -0.537651 0.780509" quat="0.957969 0.204401 -0.0107777 -0.200995" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101015 0.030867 0.001" pos="0.281202 -0.637998 0.863097" quat="0.65052 -0.00406027 -0.203491 -0.731709" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0972115 0.0406258 0.001" pos="-0.133151 -0.78983 0.754818" quat="0.747311 -0.226837 -0.441518 -0.441738" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.113717 0.0348401 0.001" pos="0.259661 -0.80288 0.485677" quat="0.833005 -0.345143 0.43098 0.035138" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.111671 0.0480078 0.001" pos="0.11733 -0.822815 0.483698" quat="0.595988 0.0252999 0.573708 -0.561265" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0657365 0.0254156 0.001" pos="-0.232185 -0.691044 0.713065" quat="0.118791 0.0221148 0.0839998 0.989113" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0928853 0.0316567 0.001" pos="0.329361 -0.625164 0.79517" quat="0.764516 -0.325317 0.129323 -0.541258" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101853 0.0414974 0.001" pos="-0.201782 -0.803259 0.678434" quat="0.222929 -0.00921148 -0.0319945 -0.974266" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0764149 0.034311 0.001" pos="-0.124286 -0.711999 0.789589" quat="0.791509 -0.20115 -0.563209 -0.125892" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0919048 0.0305626 0.001" pos="0.280568 -0.764641 0.547983" quat="0.908178 0.181648 0.31865 -0.201691" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0682793 0.028507 0.001" pos="0.247198 -0.687147 0.576418" quat="0.899989 0.311519 0.234876 0.194447" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0602901 0.0234356 0.001" pos="0.137707 -0.606073 0.698468" quat="0.808873 0.174184 0.0190709 0.561268" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0766719 0.0290107 0.001" pos="0.209337 -0.638388 0.700562" quat="0.950044 0.203815 0.140728 0.189923" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117902 0.0470238 0.001" pos="0.227846 -0.797795 0.448246" quat="0.665319 0.470441 0.365608 -0.449852" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0447711 0.015 0.001" pos="0.0485972 -0.358642 0.605326" quat="0.986534 -0.00654674 0.100442 0.128912" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0813245 0.0342029 0.001" pos="0.238157 -0.714827 0.502342" quat="0.892707 -0.0198501 0.449805 -0.0188734" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0697937 0.0277963 0.001" pos="0.388867 -0.528036 0.860142" quat="0.98834 0.151138 -0.0180971 0.00372031" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0932492 0.0312637 0.001" pos="0.00586723 -0.799491 0.664893" quat="0.450008 0.152847 0.0571278 -0.87799" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0519825 0.0224774 0.001" pos="-0.131059 -0.771238 0.685958" quat="0.682754 0.248439 -0.273808 -0.630201" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0796921 0.0286775 0.001" pos="-0.157843 -0.809076 0.700059" quat="0.690582 0.0841362 -0.0612235 -0.71573" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0725122 0.024348 0.001" pos="0.136427 -0.764345 0.714836" quat="0.942815 -0.134037 -0.0500648 -0.301044" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.105349 0.0347523 0.001" pos="0.0976036 -0.820379 0.637985" quat="0.269933 -0.452132 0.31789 -0.788454" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0896744 0.0357168 0.001" pos="0.392136 -0.472172 0.865571" quat="0.850969 0.442974 0.0910062 0.267103" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.104683 0.0438115 0.001" pos="-0.159095 -0.399717 0.645739" quat="0.124684 -0.04936 -0.588844 -0.797044" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.104072 0.0321992 0.001" pos="-0.263112 -0.665771 0.721729" quat="0.186105 -0.0576359 -0.534687 0.822285" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0998857 0.0348984 0.001" pos="0.206206 -0.699825 0.718972" quat="0.577561 0.476407 -0.36464 0.553622" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0779088 0.0275642 0.001" pos="0.118959 -0.333444 0.638465" quat="0.998223 0.0253863 -0.0476692 0.0251701" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0991667 0.036561 0.001" pos="0.0587193 -0.82028 0.65736" quat="0.681473 -0.0496024 0.288436 -0.670775" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0621755 0.0242539 0.001" pos="-0.0469921 -0.813867 0.646436" quat="0.88105 0.21187 0.165041 -0.389388" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.121715 0.05 0.001" pos="-0.0297944 -0.400837 0.754464" quat="0.5531 -0.497355 -0.428573 -0.512877" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.119887 0.05 0.001" pos="-0.284273 -0.783008 0.599268" quat="0.0180478 0.276874 -0.254784 -0.926337" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0715185 -0.331794 0.3" quat="0.977792 0 0 -0.20958" material="board"/>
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
    <body name="avocado" pos="0.0384815 -0.371794 0.537826" quat="0.992873 -0.0648823 0.0999675 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180195 0.0180195 0.0207152" pos="0 0 -0.00109534" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168574 0.0168574 0.0203701" pos="0 0 0.00144044" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0198105 0.000671755 0.00133751 0.0501947" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000671755 0.00133751 0.0501947 0.00268702 0.00535002 0.0805789" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00268702 0.00535002 0.0805789 0.00604579 0.0120376 0.110963" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0282013 -0.0865198 0.545593" xyaxes="-0.997602 -0.0692092 0 0.00715485 -0.103132 0.994642" fovy="69.4"/>
  </worldbody>
</mujoco>
