<mujoco model="hard-v1-140">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.262981" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.262981 0.0228125 -0.609841 0.468913" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0228125 -0.609841 0.468913 0.0832842 -0.570098 0.59816" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0832842 -0.570098 0.59816 0.0878195 -0.560686 0.715745" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0832842 -0.570098 0.59816 0.0912504 -0.502961 0.666648" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0228125 -0.609841 0.468913 0.0240835 -0.542373 0.598358" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0240835 -0.542373 0.598358 -0.0137134 -0.487609 0.66939" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0240835 -0.542373 0.598358 0.0645989 -0.514629 0.687436" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0228125 -0.609841 0.468913 0.127462 -0.668655 0.584475" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.127462 -0.668655 0.584475 0.192618 -0.647226 0.685516" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.127462 -0.668655 0.584475 0.178857 -0.743014 0.640543" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.127462 -0.668655 0.584475 0.235455 -0.715461 0.621493" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.262981 0.111749 -0.549509 0.537361" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.111749 -0.549509 0.537361 0.256357 -0.505658 0.69461" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.256357 -0.505658 0.69461 0.402909 -0.502478 0.780043" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.256357 -0.505658 0.69461 0.35353 -0.536716 0.823774" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.256357 -0.505658 0.69461 0.296799 -0.448249 0.809787" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.111749 -0.549509 0.537361 0.272006 -0.625182 0.692072" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.272006 -0.625182 0.692072 0.356545 -0.703013 0.80206" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.272006 -0.625182 0.692072 0.335946 -0.696152 0.804587" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.111749 -0.549509 0.537361 0.117351 -0.499202 0.744895" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.117351 -0.499202 0.744895 0.12469 -0.415242 0.866533" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.117351 -0.499202 0.744895 0.0796055 -0.45321 0.860607" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.262981 0.00146391 -0.450112 0.507019" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.00146391 -0.450112 0.507019 0.0418873 -0.317578 0.610819" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0418873 -0.317578 0.610819 0.0421531 -0.300592 0.618103" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0418873 -0.317578 0.610819 0.0524732 -0.301074 0.618873" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0418873 -0.317578 0.610819 0.0454245 -0.300177 0.614723" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.00146391 -0.450112 0.507019 0.0427571 -0.431307 0.664736" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0427571 -0.431307 0.664736 0.0421222 -0.377602 0.748651" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0427571 -0.431307 0.664736 0.0493372 -0.375553 0.749117" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.00146391 -0.450112 0.507019 -0.0511478 -0.30104 0.612696" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.262981 -0.0901608 -0.492728 0.522427" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0901608 -0.492728 0.522427 -0.101112 -0.45596 0.685144" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.101112 -0.45596 0.685144 -0.171197 -0.425163 0.789564" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.101112 -0.45596 0.685144 -0.0948067 -0.449129 0.786167" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.101112 -0.45596 0.685144 -0.115111 -0.382696 0.768393" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0901608 -0.492728 0.522427 -0.22943 -0.431973 0.629622" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.22943 -0.431973 0.629622 -0.336095 -0.371529 0.661689" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.22943 -0.431973 0.629622 -0.297389 -0.419674 0.730585" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.22943 -0.431973 0.629622 -0.2718 -0.370924 0.726449" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.262981 -0.0482057 -0.629635 0.472144" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="-0.0482057 -0.629635 0.472144 -0.175794 -0.665589 0.562972" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.175794 -0.665589 0.562972 -0.27612 -0.711281 0.598461" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.175794 -0.665589 0.562972 -0.237926 -0.684669 0.656128" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.0482057 -0.629635 0.472144 -0.17137 -0.623386 0.617531" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.17137 -0.623386 0.617531 -0.280263 -0.666574 0.684499" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="-0.17137 -0.623386 0.617531 -0.290188 -0.607745 0.679344" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0422544 -0.388787 0.731174 -0.0381769 -0.352377 0.707263" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0465288 0.0182063 0.001" pos="0.0737797 -0.418323 0.77473" quat="0.867837 -0.0549101 -0.393203 -0.298724" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0597146 0.0241614 0.001" pos="-0.283978 -0.419496 0.779343" quat="0.504253 -0.388856 -0.183479 -0.748903" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0711362 0.0279279 0.001" pos="0.236378 -0.391519 0.81274" quat="0.414283 0.0769023 -0.0678668 0.90435" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0621468 0.0216578 0.001" pos="0.36518 -0.604123 0.795361" quat="0.79733 0.182313 -0.0557986 -0.572637" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.12033 0.049607 0.001" pos="0.286963 -0.783093 0.569684" quat="0.910433 0.265571 0.221284 -0.227194" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0784998 0.0247153 0.001" pos="-0.266901 -0.503855 0.739924" quat="0.657965 -0.293049 -0.0955693 -0.687074" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.119816 0.0387494 0.001" pos="0.283479 -0.581407 0.929939" quat="0.148888 -0.466937 0.0781463 -0.868157" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0934574 0.0326468 0.001" pos="0.29571 -0.561716 0.911307" quat="0.245921 -0.421277 -0.216639 -0.845645" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0992339 0.0331943 0.001" pos="0.168474 -0.315988 0.830741" quat="0.819547 0.141367 0.274426 0.482751" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0929545 0.0413456 0.001" pos="0.184696 -0.482287 0.628843" quat="0.95115 0.206352 0.0983537 0.207508" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0795255 0.0348738 0.001" pos="-0.0612823 -0.533353 0.811157" quat="0.812972 0.13073 -0.257406 -0.505695" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0716571 0.0253594 0.001" pos="0.122874 -0.791799 0.675691" quat="0.438363 -0.135486 -0.286078 -0.841214" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.12495 0.0444747 0.001" pos="0.294439 -0.461687 0.914059" quat="0.273383 0.528721 0.0528598 0.801824" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0771415 0.0327548 0.001" pos="-0.318649 -0.62198 0.618513" quat="0.232656 -0.183514 0.279771 0.913193" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0784712 0.0326483 0.001" pos="0.17047 -0.730157 0.725698" quat="0.0304209 0.703478 -0.0165809 0.709872" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.11458 0.0418693 0.001" pos="0.270955 -0.588475 0.60603" quat="0.781101 0.536336 0.292188 0.129813" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.101038 0.0452801 0.001" pos="0.431994 -0.742537 0.759677" quat="0.955885 0.0484125 0.187198 -0.221125" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0776897 0.0306779 0.001" pos="0.402834 -0.500007 0.871681" quat="0.70991 0.0700175 -0.695302 0.0876353" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100357 0.0307242 0.001" pos="0.146627 -0.468677 0.626216" quat="0.870613 -0.400757 0.0144199 0.284991" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0727763 0.0259588 0.001" pos="0.0510123 -0.382782 0.840925" quat="0.296792 -0.0309307 -0.0951438 0.949687" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0620427 0.0242755 0.001" pos="0.184694 -0.573124 0.689625" quat="0.694958 -0.043303 -0.162864 0.699024" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.060692 0.024652 0.001" pos="0.15155 -0.457929 0.920539" quat="0.805986 -0.172139 -0.392802 -0.407995" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.102612 0.0398728 0.001" pos="-0.272817 -0.778906 0.688134" quat="0.678438 -0.145242 0.084744 -0.715154" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.1064 0.0431495 0.001" pos="-0.184005 -0.298468 0.768641" quat="0.927883 0.0250051 -0.178482 0.326422" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0742945 0.0235329 0.001" pos="-0.242233 -0.60999 0.704893" quat="0.628353 0.284695 -0.110389 0.715496" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0812509 0.0247638 0.001" pos="-0.212577 -0.624533 0.726876" quat="0.792461 -0.0607103 -0.491091 0.356581" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0755127 0.0257847 0.001" pos="0.314375 -0.733792 0.701822" quat="0.77678 0.0469014 0.185443 -0.600021" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.121732 0.0494928 0.001" pos="-0.0260824 -0.281088 0.747288" quat="0.860853 -0.290671 -0.0503473 0.414617" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0886378 0.0345924 0.001" pos="-0.247125 -0.751599 0.650264" quat="0.638072 -0.192145 0.261149 -0.698388" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0737761 0.0320295 0.001" pos="-0.108641 -0.531964 0.814945" quat="0.612769 -0.215867 0.00329744 -0.760201" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121748 0.0387451 0.001" pos="-0.384739 -0.298039 0.557128" quat="0.386569 -0.415575 0.11213 0.815652" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.116057 0.0475809 0.001" pos="-0.0730235 -0.44249 0.868073" quat="0.790756 -0.155912 -0.501319 -0.314762" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0623409 0.0272468 0.001" pos="-0.311973 -0.725635 0.645926" quat="0.409405 0.356907 -0.115877 -0.831611" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0834997 0.0333487 0.001" pos="0.313311 -0.667746 0.58456" quat="0.910869 -0.255977 0.121502 0.300052" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122509 0.0375908 0.001" pos="0.361986 -0.834798 0.763179" quat="0.70328 0.158686 0.0449957 -0.691514" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.102598 0.0318642 0.001" pos="0.115391 -0.555874 0.891351" quat="0.739378 0.186736 -0.553908 -0.33412" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100405 0.0345106 0.001" pos="0.444178 -0.733499 0.738865" quat="0.813381 0.501101 0.116512 -0.27154" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.112734 0.0405847 0.001" pos="-0.355616 -0.422599 0.550272" quat="0.0857241 0.376924 0.0905502 -0.917813" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0691978 0.0307779 0.001" pos="0.0519208 -0.404904 0.812884" quat="0.289362 0.0585272 0.185722 0.937204" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0731529 0.0226478 0.001" pos="-0.237603 -0.307184 0.678869" quat="0.765326 -0.159742 -0.0244243 0.623026" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0896873 0.0375183 0.001" pos="-0.0876367 -0.240605 0.540044" quat="0.550566 -0.0602231 0.487176 0.675211" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0685425 0.0222409 0.001" pos="0.304691 -0.751019 0.746009" quat="0.634976 0.0743382 -0.0105701 -0.768874" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115987 0.0449321 0.001" pos="0.213114 -0.531227 0.740055" quat="0.978568 -0.143789 -0.109354 0.0988446" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0863561 0.0278705 0.001" pos="-0.414732 -0.426803 0.644066" quat="0.272149 -0.0190344 0.340769 -0.899694" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0912999 0.0327329 0.001" pos="0.0869195 -0.360312 0.815974" quat="0.696538 -0.0276368 0.0597158 0.714496" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.121628 0.0407474 0.001" pos="-0.418358 -0.406617 0.674294" quat="0.0239599 -0.178058 -0.163242 0.970089" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115605 0.0392633 0.001" pos="0.498673 -0.537213 0.698309" quat="0.929137 0.0576336 0.326634 -0.163379" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.112738 0.0484934 0.001" pos="-0.0751668 -0.572382 0.72761" quat="0.459331 -0.0610875 -0.591413 -0.659935" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.057323 0.0199069 0.001" pos="0.289149 -0.669791 0.637676" quat="0.933195 -0.0188078 -0.126658 0.335783" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0478971 0.0183106 0.001" pos="0.157106 -0.46092 0.886448" quat="0.857133 -0.186621 -0.339153 -0.339811" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0919171 0.0399143 0.001" pos="-0.265044 -0.505633 0.772415" quat="0.752203 -0.109586 -0.322974 -0.563799" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0645672 0.0204778 0.001" pos="0.232511 -0.761933 0.677838" quat="0.716365 -0.197686 -0.375236 -0.554021" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.116735 0.0453189 0.001" pos="-0.413725 -0.377633 0.68607" quat="0.109171 -0.210325 -0.277343 0.931089" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.117925 0.043768 0.001" pos="-0.34955 -0.639013 0.572888" quat="0.341478 0.133174 0.731569 -0.57486" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0532593 0.0196011 0.001" pos="0.256298 -0.766055 0.580687" quat="0.791139 0.163619 0.269415 -0.524159" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.105055 0.0419685 0.001" pos="-0.0479867 -0.309632 0.74183" quat="0.283961 -0.128831 -0.399905 0.861884" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0755077 0.0262441 0.001" pos="-0.119311 -0.386547 0.852875" quat="0.797611 -0.387887 -0.459824 0.0438452" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0679229 0.0247575 0.001" pos="-0.266885 -0.611854 0.68325" quat="0.570376 0.00752903 -0.27651 0.773406" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0937047 0.0376383 0.001" pos="-0.19809 -0.451507 0.819985" quat="-0.00253275 -0.157895 0.0850507 -0.983783" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0550441 0.023616 0.001" pos="0.139371 -0.470674 0.632729" quat="0.908555 -0.168802 0.0988772 0.36913" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0831264 0.0371738 0.001" pos="-0.195654 -0.717222 0.69459" quat="0.67552 -0.310757 -0.117652 -0.658225" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121979 0.05 0.001" pos="0.488691 -0.672143 0.783413" quat="0.980894 -0.142145 0.0516572 0.122364" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.085892 0.0271024 0.001" pos="-0.02571 -0.285492 0.506649" quat="0.68704 -0.195746 0.23926 0.657582" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0420606 0.0187578 0.001" pos="0.286371 -0.704849 0.82201" quat="0.171543 -0.361362 0.0669767 -0.91406" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.118543 0.05 0.001" pos="-0.0735799 -0.331498 0.777123" quat="0.197195 -0.0299836 -0.644048 0.738523" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.108633 0.0431248 0.001" pos="-0.207252 -0.450889 0.789533" quat="0.1862 -0.247413 -0.243 -0.919275" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0435556 0.015 0.001" pos="0.263347 -0.483501 0.835621" quat="0.33426 -0.402458 -0.157068 -0.837632" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0988703 0.0425784 0.001" pos="-0.0893664 -0.419368 0.618535" quat="0.389736 -0.126161 0.293339 0.863795" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0732788 0.0310422 0.001" pos="-0.29378 -0.585506 0.678317" quat="0.402094 -0.11151 -0.503983 0.756232" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0897441 0.038071 0.001" pos="-0.381721 -0.328814 0.577635" quat="0.46558 -0.255804 0.477131 0.700104" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0769398 0.0321066 0.001" pos="-0.303011 -0.723055 0.685588" quat="0.480461 -0.350596 -0.580075 -0.556555" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.123241 0.05 0.001" pos="-0.31879 -0.603534 0.801342" quat="0.564258 0.205585 -0.531215 0.597627" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0617121 0.0263785 0.001" pos="-0.0299272 -0.24207 0.571605" quat="0.768431 -0.190161 0.173026 0.586015" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0400376 0.015 0.001" pos="0.171282 -0.791975 0.616574" quat="0.653076 0.0683546 0.259298 -0.708226" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0684609 0.0253768 0.001" pos="-0.138957 -0.324558 0.718022" quat="0.531079 -0.247241 0.0348482 0.809699" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0845366 0.0328117 0.001" pos="-0.326091 -0.282658 0.694619" quat="0.716154 0.00688544 -0.240353 0.655215" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.044422 0.015 0.001" pos="-0.31049 -0.55196 0.676718" quat="0.571552 0.0500292 0.109712 0.811658" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0772226 0.0244744 0.001" pos="0.296402 -0.357692 0.792343" quat="0.695803 -0.117053 0.0167492 0.708432" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0750641 0.0233843 0.001" pos="0.416365 -0.477582 0.693374" quat="0.911194 0.175807 0.361874 0.0886823" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0801833 0.0260996 0.001" pos="0.0730958 -0.611353 0.668943" quat="0.712591 -0.423084 0.0295503 -0.558874" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0405949 0.015 0.001" pos="0.327248 -0.740313 0.773081" quat="0.631213 -0.064822 0.14839 -0.758517" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0427897 0.015 0.001" pos="-0.333764 -0.382702 0.706241" quat="-0.0266547 0.540355 0.100848 0.834946" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116472 0.0432039 0.001" pos="-0.330565 -0.271156 0.590081" quat="0.65933 0.0298247 0.40278 0.634163" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.113952 0.0401253 0.001" pos="0.372462 -0.6137 0.801051" quat="0.791026 -0.0742951 -0.234073 -0.560328" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.118214 0.05 0.001" pos="0.00794465 -0.372279 0.83722" quat="0.203824 0.16841 0.541209 0.79824" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0850072 0.0380036 0.001" pos="0.00947202 -0.452712 0.653368" quat="0.308983 0.0272414 0.15633 0.937736" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0939766 0.0331314 0.001" pos="0.319469 -0.792183 0.764487" quat="0.645499 -0.025458 0.120581 -0.753753" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.102482 0.0343654 0.001" pos="-0.089805 -0.247338 0.522244" quat="0.43397 -0.329416 0.074246 0.83525" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0463776 0.0153282 0.001" pos="-0.286254 -0.727616 0.682235" quat="0.665467 0.0913459 -0.0734778 -0.737164" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0870821 0.0301341 0.001" pos="0.18477 -0.501798 0.639736" quat="0.959282 0.235255 0.0185595 0.155205" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0564869 0.019519 0.001" pos="-0.0534013 -0.361314 0.74716" quat="0.943616 -0.116465 -0.0544472 0.305057" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0404509 0.015 0.001" pos="-0.167408 -0.3772 0.761797" quat="0.114458 0.0436337 0.192894 0.973544" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0534462 0.0189479 0.001" pos="0.348585 -0.681013 0.866383" quat="0.40025 0.530707 -0.232613 0.709959" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124599 0.0407367 0.001" pos="-0.328434 -0.474725 0.697535" quat="0.600602 0.0478983 -0.0449282 0.796847" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0586104 0.0190948 0.001" pos="0.0651374 -0.419828 0.78356" quat="0.306571 0.182041 0.568282 0.741573" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0407625 0.0170131 0.001" pos="-0.291144 -0.46467 0.762924" quat="0.721916 -0.18662 -0.241083 -0.621199" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.050987 0.0172012 0.001" pos="-0.0128381 -0.365247 0.750803" quat="0.153224 0.116663 -0.0231486 0.981008" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105423 0.032483 0.001" pos="-0.289325 -0.675691 0.692235" quat="0.289874 0.449538 -0.333124 0.776477" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120357 0.05 0.001" pos="0.0773605 -0.691937 0.713556" quat="0.666617 -0.153793 -0.079858 -0.724977" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0969851 0.0404845 0.001" pos="0.288193 -0.671252 0.543142" quat="0.898509 -0.257542 0.270536 0.230573" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0795028 0.0259187 0.001" pos="0.0207215 -0.400282 0.658911" quat="0.82481 0.0392488 0.092923 0.55634" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0596155 0.0190521 0.001" pos="-0.290277 -0.63868 0.637954" quat="0.310123 0.010952 0.169981 0.935313" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.120568 0.0454928 0.001" pos="-0.053747 -0.585888 0.735866" quat="0.513135 -0.161694 -0.492607 -0.684021" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0440564 0.0168886 0.001" pos="0.240703 -0.772332 0.610172" quat="0.732987 0.149537 -0.0117023 -0.6635" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0600033 0.022684 0.001" pos="0.289657 -0.749353 0.830129" quat="0.311979 -0.30674 0.290803 -0.85089" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0867401 0.0311886 0.001" pos="0.415676 -0.706618 0.748594" quat="0.89324 0.399048 0.0979339 -0.182462" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0521851 0.0192568 0.001" pos="0.330399 -0.63274 0.820329" quat="0.66082 0.414289 -0.204924 0.591344" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.102845 0.0422348 0.001" pos="-0.353497 -0.272958 0.599492" quat="0.462683 -0.460531 -0.165442 0.739233" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0732212 0.0301392 0.001" pos="0.290398 -0.670984 0.577403" quat="0.904835 -0.269821 0.159954 0.287897" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.06947 0.0297896 0.001" pos="0.107989 -0.580922 0.716721" quat="0.818367 -0.295151 -0.0344112 -0.491911" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0433144 0.0182969 0.001" pos="-0.0662995 -0.419083 0.543867" quat="-0.013486 -0.122907 0.16293 -0.978859" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0779649 0.0307728 0.001" pos="0.142306 -0.472896 0.66079" quat="0.920744 -0.279298 0.0560647 0.266608" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.118763 0.05 0.001" pos="0.154846 -0.318073 0.702388" quat="0.908759 0.278042 0.151669 0.271746" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0513346 0.0165477 0.001" pos="0.203812 -0.745816 0.567555" quat="0.752085 0.270305 0.160455 -0.579274" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.122404 0.05 0.001" pos="0.141873 -0.345336 0.807608" quat="0.812172 -0.0219436 -0.0292054 0.582273" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0426816 0.0187595 0.001" pos="-0.211663 -0.664409 0.703319" quat="0.850263 -0.0685887 -0.494548 0.166645" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0865169 0.033514 0.001" pos="-0.297649 -0.742907 0.692493" quat="0.329916 -0.533966 -0.176718 -0.75816" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0539642 0.0183671 0.001" pos="0.334162 -0.605093 0.761881" quat="0.89252 -0.0924916 -0.312531 0.311733" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0934935 0.0342044 0.001" pos="-0.020871 -0.411936 0.8234" quat="0.187258 -0.375999 -0.00600883 -0.907482" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0512804 0.0208292 0.001" pos="-0.280588 -0.338399 0.664767" quat="0.710724 0.101751 -0.104721 0.688151" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0534753 0.0163503 0.001" pos="0.0769629 -0.451984 0.627002" quat="0.634166 0.03355 0.388532 0.667646" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.124745 0.0403412 0.001" pos="0.209684 -0.717757 0.772769" quat="0.771601 0.14382 -0.581262 0.214668" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0961036 0.0349832 0.001" pos="-0.185481 -0.390891 0.78347" quat="0.239026 0.208938 0.255626 0.913163" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0451543 0.0157208 0.001" pos="0.244474 -0.439986 0.831749" quat="0.143913 0.275885 -0.0815985 0.946847" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0618077 0.0215734 0.001" pos="-0.211418 -0.485629 0.779085" quat="0.392112 -0.0237906 -0.0891104 -0.915282" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.105293 0.0470303 0.001" pos="-0.139041 -0.511394 0.855664" quat="0.726872 -0.20663 -0.348746 -0.554381" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0919999 0.0361133 0.001" pos="-0.155689 -0.298298 0.719132" quat="0.53819 -0.133804 0.195328 0.808885" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0673686 0.0239043 0.001" pos="0.419701 -0.491182 0.810062" quat="0.889361 -0.350459 -0.0391771 0.290998" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0814862 0.0277404 0.001" pos="0.114729 -0.365973 0.85395" quat="0.805032 -0.134503 -0.112181 0.566788" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.07296 0.0240043 0.001" pos="-0.290828 -0.290521 0.696277" quat="0.609171 -0.144052 0.0986099 0.773586" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0828499 0.0314014 0.001" pos="-0.358399 -0.451216 0.659954" quat="0.164967 0.107511 0.218871 -0.955679" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.123432 0.0394361 0.001" pos="-0.0371293 -0.520355 0.89267" quat="0.278559 -0.0278162 -0.325551 -0.903132" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0420665 0.01573 0.001" pos="-0.308451 -0.634745 0.635961" quat="0.192518 0.320929 -0.102249 -0.921676" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0605184 0.0268962 0.001" pos="0.189084 -0.433899 0.896539" quat="0.92456 0.27193 -0.265683 -0.0256005" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0402768 0.0179161 0.001" pos="-0.299541 -0.472406 0.706472" quat="0.512891 -0.122415 0.0413004 -0.848676" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0662026 0.0287502 0.001" pos="0.118203 -0.408117 0.728212" quat="0.927972 -0.324055 -0.176308 -0.0526471" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0892837 0.0322512 0.001" pos="0.264086 -0.762925 0.81962" quat="0.397689 -0.207024 0.0805997 -0.890218" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0821474 0.0347215 0.001" pos="-0.0117497 -0.221387 0.574334" quat="0.815569 -0.189801 0.113725 0.534687" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.116686 0.0389526 0.001" pos="0.328519 -0.403686 0.798634" quat="0.784786 0.146404 -0.163685 0.579555" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.104606 0.0319433 0.001" pos="-0.393102 -0.452311 0.674415" quat="0.0778206 0.175912 -0.297158 -0.935252" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0866303 0.0278665 0.001" pos="0.343381 -0.525983 0.843931" quat="0.846292 0.214425 -0.385333 -0.298881" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.122766 0.05 0.001" pos="0.248263 -0.65199 0.884706" quat="0.197739 0.474114 -0.201963 0.833862" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.111033 0.0379859 0.001" pos="-0.221638 -0.421266 0.804418" quat="-0.0242689 -0.249251 0.392103 -0.885178" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0931441 0.0408729 0.001" pos="0.176748 -0.447327 0.636809" quat="0.946581 0.0446567 0.134765 0.289533" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0941001 0.0352879 0.001" pos="-0.339964 -0.696388 0.619335" quat="0.0605717 0.169396 0.0344578 -0.983081" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0725934 0.0220682 0.001" pos="0.0796488 -0.6445 0.726288" quat="0.672577 -0.0710438 -0.169749 -0.716783" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.124759 0.0467429 0.001" pos="0.0654496 -0.42825 0.691175" quat="0.642592 0.116836 0.00798023 0.757206" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0439377 0.0186708 0.001" pos="0.385108 -0.667461 0.819869" quat="0.93673 0.19901 -0.079608 0.276755" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0502865 0.0174432 0.001" pos="-0.0566115 -0.340147 0.517686" quat="0.458597 -0.179616 0.326448 0.806758" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.10337 0.0454588 0.001" pos="0.164685 -0.740327 0.741702" quat="0.62706 -0.213718 -0.282708 -0.693683" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0601954 0.0256808 0.001" pos="0.356166 -0.435278 0.759994" quat="0.66625 0.455121 0.180289 0.562559" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.110246 0.0470934 0.001" pos="-0.0211386 -0.460639 0.666991" quat="0.234512 0.0559074 -0.0235828 0.970218" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.056902 0.0191831 0.001" pos="0.300196 -0.741266 0.801384" quat="0.491397 -0.073547 -0.232605 -0.836071" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0553242 0.0237794 0.001" pos="0.30472 -0.537205 0.867012" quat="0.15009 -0.470371 -0.200882 -0.846091" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0402714 0.0164009 0.001" pos="0.232271 -0.744026 0.626372" quat="0.956445 -0.261559 0.127144 0.025197" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0499732 0.021986 0.001" pos="0.177981 -0.751977 0.617668" quat="0.685793 -0.227897 0.0400348 -0.690035" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0648535 0.0204365 0.001" pos="0.144934 -0.652031 0.747949" quat="0.17992 -0.424598 -0.292781 -0.83763" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.11939 0.047527 0.001" pos="0.311333 -0.720807 0.644724" quat="0.985864 -0.144756 -0.0274929 0.0797664" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0805075 0.0304594 0.001" pos="-0.399801 -0.426525 0.690959" quat="0.176133 -0.270647 0.365366 -0.873061" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0713074 0.0244985 0.001" pos="-0.295983 -0.740789 0.525546" quat="0.42003 0.299669 0.346924 -0.78321" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.0443729 0.0154795 0.001" pos="-0.269264 -0.581606 0.717634" quat="0.524281 0.435262 -0.25606 0.685645" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.122828 -0.321676 0.3" quat="0.958171 0 0 -0.286197" material="board"/>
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
    <body name="avocado" pos="-0.0128281 -0.361676 0.600022" quat="0.995737 -0.0501432 -0.0774168 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179849 0.0179849 0.0258717" pos="0 0 -0.0027651" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157547 0.0157547 0.0250005" pos="0 0 0.0036363" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266368 -0.000937683 -0.000183702 0.0545087" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000937683 -0.000183702 0.0545087 -0.00375073 -0.000734807 0.0823805" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00375073 -0.000734807 0.0823805 -0.00843915 -0.00165332 0.110252" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0038257 -0.031017 0.617564" xyaxes="-0.998734 0.0503018 0 -0.00266139 -0.0528415 0.998599" fovy="69.4"/>
  </worldbody>
</mujoco>
