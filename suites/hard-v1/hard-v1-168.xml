<mujoco model="hard-v1-168">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.253524" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.253524 0.0193365 -0.651457 0.467469" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0193365 -0.651457 0.467469 -0.0662013 -0.761961 0.614491" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0662013 -0.761961 0.614491 -0.0752697 -0.803091 0.643391" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0662013 -0.761961 0.614491 -0.115862 -0.796302 0.659076" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0193365 -0.651457 0.467469 0.0253792 -0.688167 0.627042" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0253792 -0.688167 0.627042 -0.0244166 -0.705179 0.72438" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0253792 -0.688167 0.627042 0.0210508 -0.689007 0.748974" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.253524 0.0958259 -0.439582 0.457211" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0958259 -0.439582 0.457211 0.127325 -0.346393 0.566159" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.127325 -0.346393 0.566159 0.193269 -0.317798 0.635373" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.127325 -0.346393 0.566159 0.118863 -0.316722 0.653686" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.127325 -0.346393 0.566159 0.149574 -0.253225 0.602371" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0958259 -0.439582 0.457211 0.106156 -0.363064 0.571008" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.106156 -0.363064 0.571008 0.0738252 -0.309435 0.64714" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.106156 -0.363064 0.571008 0.0870197 -0.332978 0.658749" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.106156 -0.363064 0.571008 0.0682193 -0.297301 0.646698" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.253524 -0.0364857 -0.468401 0.427868" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0364857 -0.468401 0.427868 -0.0431929 -0.403711 0.528523" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0431929 -0.403711 0.528523 -0.0512767 -0.328119 0.581223" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0431929 -0.403711 0.528523 -0.0155789 -0.352669 0.594375" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0364857 -0.468401 0.427868 -0.0749857 -0.475932 0.559802" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0749857 -0.475932 0.559802 -0.0599949 -0.485028 0.645392" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0749857 -0.475932 0.559802 -0.0757473 -0.472027 0.660066" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0364857 -0.468401 0.427868 -0.063531 -0.477192 0.557971" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.063531 -0.477192 0.557971 -0.067402 -0.504348 0.654691" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.063531 -0.477192 0.557971 -0.102923 -0.50177 0.630509" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.063531 -0.477192 0.557971 -0.0691178 -0.438224 0.629761" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.0229086 -0.688647 0.69664 -0.0343884 -0.35567 0.696898" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0765467 0.0303682 0.001" pos="0.0980784 -0.393566 0.693155" quat="0.59834 -0.150209 -0.277504 -0.736491" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0985066 0.0361658 0.001" pos="-0.172981 -0.728229 0.729697" quat="0.276967 0.414344 0.153325 0.853288" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.059865 0.0264408 0.001" pos="0.0755617 -0.243962 0.598929" quat="0.50216 -0.48883 -0.246458 0.669432" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.124336 0.0376511 0.001" pos="-0.14836 -0.616679 0.650394" quat="0.447786 -0.0920693 0.18561 -0.869805" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0873142 0.0347684 0.001" pos="-0.13294 -0.790837 0.72701" quat="-0.116918 0.452219 0.343119 0.814922" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.100804 0.0315904 0.001" pos="0.0353799 -0.491341 0.625932" quat="0.963367 0.222791 -0.143177 -0.0422983" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0652831 0.0292568 0.001" pos="0.00425455 -0.341344 0.657334" quat="0.174997 -0.103986 -0.126051 -0.970914" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0730864 0.0323755 0.001" pos="0.128324 -0.323898 0.710227" quat="0.868296 -0.188857 -0.43311 -0.151033" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0616021 0.0200587 0.001" pos="0.0915989 -0.232173 0.619567" quat="0.786705 -0.104671 0.0873156 0.602092" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.121456 0.0382024 0.001" pos="-0.106419 -0.892379 0.550439" quat="0.594586 -0.148412 0.634995 -0.470344" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0919778 0.0384112 0.001" pos="0.0162442 -0.456898 0.701554" quat="0.925545 -0.185249 -0.273646 0.184841" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0854999 0.0369888 0.001" pos="0.151353 -0.266446 0.694486" quat="0.916839 -0.21241 -0.295119 0.164901" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.122739 0.0392423 0.001" pos="-0.0457142 -0.62017 0.621418" quat="0.729311 -0.330677 0.14142 -0.58203" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0425813 0.015 0.001" pos="0.088155 -0.331929 0.698172" quat="0.76249 -0.207459 -0.476213 -0.385734" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109055 0.0462616 0.001" pos="-0.0095566 -0.376311 0.655812" quat="0.848263 0.0106884 -0.15334 0.506777" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0452155 0.0180818 0.001" pos="0.196711 -0.285414 0.582543" quat="0.880812 -0.456839 -0.0452579 0.115843" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0904586 0.0296161 0.001" pos="0.139437 -0.314716 0.729029" quat="0.854292 -0.282181 -0.406051 -0.160257" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.09712 0.0359804 0.001" pos="0.0353716 -0.44694 0.652978" quat="0.893399 0.400484 -0.180004 0.0951311" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0983351 0.0363964 0.001" pos="-0.0382079 -0.574015 0.692221" quat="0.767883 0.275624 -0.349973 -0.460333" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0569878 0.0254479 0.001" pos="-0.149283 -0.754129 0.706896" quat="0.444931 0.264397 -0.26257 0.814364" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.11128 0.0381367 0.001" pos="0.0465704 -0.808793 0.779741" quat="0.773619 -0.0505769 -0.116888 -0.62072" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.107832 0.0432206 0.001" pos="0.119458 -0.623492 0.776531" quat="0.910294 0.266447 -0.0615387 0.310778" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0655798 0.0215587 0.001" pos="-0.144196 -0.491091 0.648446" quat="0.0841096 0.0995282 -0.39928 0.907521" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113889 0.0417402 0.001" pos="0.192202 -0.189219 0.644245" quat="0.702528 0.0481133 -0.000363611 0.710028" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0920371 0.0380769 0.001" pos="-0.127494 -0.718745 0.698927" quat="0.0602599 0.121917 -0.0303339 -0.990245" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0643112 0.0224504 0.001" pos="-0.163089 -0.455384 0.621727" quat="0.27708 0.00423591 -0.0773568 0.957719" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0995154 0.0431594 0.001" pos="0.0194496 -0.351667 0.7349" quat="0.473669 -0.250396 -0.428404 -0.727605" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0826651 0.0362461 0.001" pos="-0.123562 -0.372072 0.589611" quat="0.45495 -0.0763699 0.06431 0.884903" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0841965 0.035242 0.001" pos="-0.0825964 -0.792043 0.741213" quat="-0.00287417 0.679838 0.0791246 0.729075" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.116518 0.0438363 0.001" pos="-0.0358762 -0.289374 0.648304" quat="0.16458 -0.0581881 -0.166108 0.970534" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0893633 0.029318 0.001" pos="0.0393405 -0.487097 0.624807" quat="0.910741 -0.411174 -0.0180202 -0.0340785" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.073227 0.0327427 0.001" pos="0.256236 -0.379166 0.642654" quat="0.922986 0.070329 -0.0729912 -0.371246" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0829588 0.029879 0.001" pos="0.116614 -0.239599 0.659454" quat="0.80645 0.0263367 0.0148227 0.590529" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0484177 0.0154205 0.001" pos="0.116494 -0.372634 0.69775" quat="0.850708 -0.0781496 -0.339127 -0.393931" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0918028 0.0376676 0.001" pos="-0.166053 -0.396439 0.62613" quat="0.205358 0.0496484 0.215778 0.953312" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0829959 0.0323699 0.001" pos="-0.169667 -0.855262 0.602226" quat="0.340822 0.330629 -0.00267478 -0.880067" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10812 0.0345443 0.001" pos="-0.181875 -0.473879 0.66931" quat="0.15915 0.0800236 -0.469976 0.864517" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103178 0.03284 0.001" pos="-0.09179 -0.6181 0.643817" quat="0.629102 -0.00150949 0.0334693 -0.776601" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.094683 0.0333843 0.001" pos="-0.208807 -0.806254 0.602089" quat="0.00990431 0.272244 -0.137304 -0.95233" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0616093 0.0252615 0.001" pos="-0.0203957 -0.750602 0.743515" quat="0.397825 -0.257167 0.270582 -0.838084" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0962446 0.0294872 0.001" pos="-0.174347 -0.426613 0.684377" quat="0.229994 0.0627322 -0.216893 0.946639" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0952844 0.038969 0.001" pos="0.0507817 -0.229899 0.643774" quat="0.577935 -0.0411998 0.0595208 0.812866" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0716414 0.0276824 0.001" pos="-0.0170569 -0.614587 0.704329" quat="0.50741 0.096778 -0.0651752 0.853769" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101006 0.0371025 0.001" pos="0.134383 -0.202059 0.64965" quat="0.608715 -0.643924 -0.346523 0.307813" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.103212 0.0353914 0.001" pos="-0.00895761 -0.882565 0.594441" quat="0.813854 0.328307 0.0206973 -0.478987" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.082101 0.0317814 0.001" pos="-0.0690864 -0.867372 0.575816" quat="0.528407 0.487228 -0.0710884 -0.691622" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0807017 0.0244073 0.001" pos="0.113175 -0.673885 0.734374" quat="0.986514 -0.0203227 -0.143735 0.0756112" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0546813 0.0183798 0.001" pos="0.217965 -0.378364 0.632702" quat="0.895597 0.0535774 -0.153103 -0.414241" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.119577 0.0491528 0.001" pos="-0.010279 -0.331336 0.6487" quat="-0.0260179 -0.0926915 0.425108 -0.900008" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.066759 0.0237406 0.001" pos="0.0827313 -0.402463 0.696724" quat="0.678768 0.0165949 -0.442753 -0.585635" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0936623 0.0403335 0.001" pos="-0.104721 -0.600712 0.596214" quat="0.650963 -0.0859782 0.168157 -0.735241" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.095382 0.0387864 0.001" pos="-0.0182604 -0.323644 0.640828" quat="0.0689523 -0.0165492 -0.256455 0.963952" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.118244 0.0444561 0.001" pos="0.0270118 -0.388301 0.67333" quat="0.671524 0.613201 0.181648 0.374224" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.101983 0.0334889 0.001" pos="0.0670047 -0.403036 0.713231" quat="0.461441 -0.255778 -0.0829057 -0.845444" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108003 0.0430006 0.001" pos="0.050443 -0.212349 0.569176" quat="0.356616 0.104715 0.432066 0.821693" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0802464 0.0327954 0.001" pos="-0.175301 -0.73746 0.626455" quat="0.206985 0.0881593 0.56856 0.791281" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124049 0.0492758 0.001" pos="-0.043659 -0.619978 0.644512" quat="0.74394 -0.126473 0.0335435 -0.655312" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0797287 0.0307783 0.001" pos="-0.139839 -0.451284 0.677364" quat="0.226445 0.193297 -0.203005 0.932817" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0804186 0.0298775 0.001" pos="-0.103557 -0.560069 0.66643" quat="0.535666 -0.257939 0.122089 -0.794748" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0801413 0.0315908 0.001" pos="0.223954 -0.288823 0.618465" quat="0.919679 0.330891 -0.153724 0.145156" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.068941 0.0266718 0.001" pos="-0.144027 -0.481982 0.680662" quat="0.0880116 0.189294 0.266277 0.94102" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.103441 0.0450262 0.001" pos="0.0383356 -0.648979 0.805756" quat="0.764909 0.414517 -0.234527 0.43369" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0557351 0.0217715 0.001" pos="0.0321491 -0.37291 0.666634" quat="0.206967 -0.223696 0.285851 -0.908523" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0801039 0.0313992 0.001" pos="0.075739 -0.206441 0.6282" quat="0.324737 0.129728 -0.0984267 0.93168" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.109582 0.0422056 0.001" pos="-0.184097 -0.472747 0.638044" quat="0.0772456 0.132772 -0.044826 0.987115" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0753373 0.0252131 0.001" pos="0.101832 -0.198247 0.554666" quat="0.257348 -0.426682 -0.360555 0.788488" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0783375 0.0314679 0.001" pos="0.234005 -0.25736 0.611469" quat="0.976689 -0.164424 -0.111386 0.0814696" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0971359 0.031299 0.001" pos="0.258659 -0.227967 0.608457" quat="0.991356 -0.0600693 -0.0341338 0.111535" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0741013 0.0289948 0.001" pos="0.153677 -0.250842 0.681272" quat="0.735661 0.0827102 -0.631161 0.23151" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.070103 0.0280857 0.001" pos="0.0115154 -0.528069 0.640498" quat="0.765826 -0.584498 0.1484 -0.223269" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116101 0.0470302 0.001" pos="-0.0101581 -0.309799 0.671142" quat="0.0494038 0.0668231 -0.261897 0.961511" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0583941 0.0181553 0.001" pos="0.250337 -0.289985 0.598545" quat="0.746754 -0.575448 0.088121 0.321642" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0555748 0.0166816 0.001" pos="-0.0360912 -0.421947 0.665928" quat="0.797636 0.182808 -0.0533314 0.572288" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0624549 0.023037 0.001" pos="-0.0461821 -0.489759 0.679382" quat="0.686137 -0.416705 -0.191987 -0.564547" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0815268 0.0296791 0.001" pos="0.113721 -0.689225 0.775986" quat="0.983774 -0.110505 -0.140328 -0.0169089" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0865328 0.0278668 0.001" pos="-0.184613 -0.80022 0.590557" quat="0.0302298 0.288762 -0.15265 -0.94467" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.109815 0.0418264 0.001" pos="-0.0201964 -0.408731 0.71956" quat="0.676378 0.481263 0.0124459 0.557443" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0498447 0.0195396 0.001" pos="-0.0815199 -0.409278 0.6603" quat="0.598507 0.31069 0.200804 0.710591" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0846812 0.0258799 0.001" pos="0.131538 -0.233922 0.691974" quat="0.294508 0.579367 -0.121263 0.750263" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0611611 0.0259353 0.001" pos="-0.0918373 -0.386809 0.578132" quat="0.575453 -0.0524016 0.137175 0.804544" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0803828 0.0264124 0.001" pos="-0.202557 -0.785371 0.620835" quat="-0.0274905 -0.211626 -0.387265 0.896931" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.118176 0.05 0.001" pos="-0.0220931 -0.355398 0.630168" quat="0.826616 0.128459 -0.0413296 0.546347" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0925853 0.0363934 0.001" pos="0.00849031 -0.580077 0.663634" quat="0.92332 -0.0137099 -0.0393454 -0.381765" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.104714 0.0380317 0.001" pos="-0.182372 -0.44969 0.66682" quat="0.0603701 -0.152756 -0.0751874 -0.983549" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119452 0.0360377 0.001" pos="-0.109651 -0.70267 0.771284" quat="-0.0362539 -0.10928 0.699996 -0.704805" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.11512 0.0433389 0.001" pos="-0.116204 -0.590671 0.684975" quat="0.584389 -0.0519665 -0.168086 -0.792172" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0917437 0.034323 0.001" pos="0.0518676 -0.382215 0.71297" quat="0.404406 -0.447298 -0.0798038 -0.793733" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0802042 0.0272383 0.001" pos="-0.030176 -0.877643 0.605019" quat="0.821607 0.248571 0.0926262 -0.504573" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0750504 0.030152 0.001" pos="-0.139242 -0.515254 0.667623" quat="0.156828 -0.216633 0.114415 -0.956757" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0475132 0.0185666 0.001" pos="-0.117907 -0.452003 0.620171" quat="0.272811 0.193656 -0.175703 0.925851" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0401286 0.015736 0.001" pos="-0.106346 -0.850571 0.660934" quat="0.666296 0.377305 -0.335901 -0.548508" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0598287 0.0190423 0.001" pos="-0.123681 -0.840074 0.603455" quat="0.40253 0.0747438 0.444476 -0.796758" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0671804 0.0292573 0.001" pos="0.119942 -0.234863 0.652212" quat="0.800023 -0.410252 -0.244115 0.363408" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0946122 0.0352759 0.001" pos="0.128142 -0.339458 0.713948" quat="0.785022 -0.288697 -0.482675 -0.259653" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0926979 0.0315125 0.001" pos="-0.173553 -0.433704 0.68382" quat="0.143692 0.158991 0.270876 0.938456" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0533208 0.0232069 0.001" pos="-0.130704 -0.509009 0.66141" quat="0.270621 -0.153807 0.06078 -0.948374" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.119089 0.0427336 0.001" pos="-0.0248 -0.241298 0.591792" quat="0.308132 -0.162883 0.094611 0.932509" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105064 0.0352134 0.001" pos="-0.00994074 -0.821309 0.741492" quat="0.687779 0.271827 -0.365066 -0.565506" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0524495 0.0222127 0.001" pos="-0.118833 -0.423983 0.631328" quat="0.383491 0.17647 0.142495 0.895259" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122457 0.0380444 0.001" pos="-0.110666 -0.391536 0.715985" quat="0.525411 0.255855 -0.0839436 0.807115" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0907537 0.02926 0.001" pos="-0.151445 -0.568338 0.659774" quat="0.301716 0.107769 -0.388272 -0.864059" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0515827 0.021075 0.001" pos="-0.0773949 -0.426747 0.672481" quat="0.607705 0.00554522 -0.328146 0.723177" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.121204 0.0365695 0.001" pos="-0.104498 -0.813306 0.703235" quat="0.452795 0.0316501 0.10962 -0.884284" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0548306 0.0192921 0.001" pos="-0.136941 -0.501048 0.66043" quat="0.227049 -0.0966864 -0.149245 -0.957511" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.079414 0.0308023 0.001" pos="-0.135423 -0.73705 0.72001" quat="0.469512 0.323708 -0.294789 0.766727" material="leaf"/>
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
    <body name="avocado" pos="-0.0239723 -0.331728 0.571165" quat="0.99913 0.021886 0.0355098 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202634 0.0202634 0.0238503" pos="0 0 -0.00864596" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0133397 0.0133397 0.0211263" pos="0 0 0.01137" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0304963 -0.00214987 -0.00204847 0.0621988" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00214987 -0.00204847 0.0621988 -0.00859948 -0.00819389 0.0939014" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00859948 -0.00819389 0.0939014 -0.0193488 -0.0184363 0.125604" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0148298 0.0474391 0.550569" xyaxes="-0.999709 0.0241048 0 0.00130707 0.0542087 0.998529" fovy="69.4"/>
  </worldbody>
</mujoco>
