<mujoco model="hard-v1-011">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.321415" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.321415 0.0471111 -0.636695 0.58203" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0471111 -0.636695 0.58203 0.168381 -0.717631 0.711343" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.168381 -0.717631 0.711343 0.211962 -0.793799 0.83575" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.168381 -0.717631 0.711343 0.214171 -0.728809 0.839227" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.168381 -0.717631 0.711343 0.224529 -0.729574 0.836801" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0471111 -0.636695 0.58203 0.0652183 -0.769564 0.701061" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0652183 -0.769564 0.701061 0.0865353 -0.871487 0.756742" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0652183 -0.769564 0.701061 0.038363 -0.848386 0.782389" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.321415 0.122115 -0.519798 0.504815" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.122115 -0.519798 0.504815 0.149219 -0.522332 0.63861" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.149219 -0.522332 0.63861 0.199056 -0.543789 0.703333" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.149219 -0.522332 0.63861 0.150856 -0.531889 0.732534" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.149219 -0.522332 0.63861 0.219027 -0.511456 0.703654" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.122115 -0.519798 0.504815 0.256179 -0.478477 0.592682" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.256179 -0.478477 0.592682 0.32601 -0.432796 0.683797" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.256179 -0.478477 0.592682 0.310766 -0.427203 0.666906" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.122115 -0.519798 0.504815 0.143446 -0.524693 0.661974" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.143446 -0.524693 0.661974 0.134423 -0.531786 0.779746" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.143446 -0.524693 0.661974 0.22098 -0.546379 0.750426" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.143446 -0.524693 0.661974 0.178205 -0.553459 0.759487" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.321415 0.0059051 -0.459224 0.474561" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0059051 -0.459224 0.474561 -0.0561195 -0.409399 0.542645" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0561195 -0.409399 0.542645 -0.0738711 -0.359212 0.594593" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0561195 -0.409399 0.542645 -0.0891657 -0.403046 0.607738" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0059051 -0.459224 0.474561 0.0257828 -0.376668 0.5221" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0257828 -0.376668 0.5221 0.0322855 -0.313243 0.531999" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0257828 -0.376668 0.5221 0.00840973 -0.309269 0.529891" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0257828 -0.376668 0.5221 0.00890823 -0.309185 0.534275" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.321415 -0.0791273 -0.543842 0.530734" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0791273 -0.543842 0.530734 -0.24232 -0.558625 0.605872" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.24232 -0.558625 0.605872 -0.350251 -0.618978 0.675196" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.24232 -0.558625 0.605872 -0.351643 -0.599725 0.636481" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0791273 -0.543842 0.530734 -0.207475 -0.507949 0.652573" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.207475 -0.507949 0.652573 -0.258064 -0.50291 0.758322" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.207475 -0.507949 0.652573 -0.308974 -0.538488 0.72328" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.143012 -0.525034 0.667639 0.0575784 -0.343253 0.672042" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0401457 0.015 0.001" pos="-0.353909 -0.516615 0.699969" quat="0.13222 -0.274033 -0.285194 0.908894" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.124905 0.0454421 0.001" pos="0.209443 -0.600538 0.809186" quat="0.635291 -0.267578 -0.337547 -0.64099" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0580433 0.0235808 0.001" pos="0.15524 -0.894229 0.746852" quat="0.97299 -0.153592 0.0925314 -0.145387" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0470281 0.0150947 0.001" pos="-0.0304493 -0.311358 0.493437" quat="0.154115 -0.333691 -0.0910299 0.925534" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0822526 0.0270185 0.001" pos="-0.149346 -0.332443 0.586224" quat="0.404258 -0.0609003 0.021835 0.912354" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.118029 0.0385512 0.001" pos="-0.419569 -0.63877 0.528972" quat="0.311493 0.384278 0.283924 -0.821395" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0816233 0.0335979 0.001" pos="0.383151 -0.369134 0.640144" quat="0.729914 -0.519193 -0.0183683 0.444215" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.073238 0.0276053 0.001" pos="0.302283 -0.459519 0.748574" quat="0.285848 -0.60846 -0.0461588 -0.738875" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0677054 0.0264781 0.001" pos="-0.261859 -0.582205 0.760718" quat="0.626179 -0.160718 -0.0247951 -0.762531" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.064643 0.0284267 0.001" pos="0.256404 -0.542768 0.674467" quat="0.968596 -0.0926057 0.229932 -0.0194022" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0549436 0.0227128 0.001" pos="-0.351198 -0.530595 0.67221" quat="0.179586 -0.253852 0.478796 0.821013" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0855063 0.0266819 0.001" pos="0.300287 -0.770696 0.8169" quat="0.968409 -0.105674 0.0784904 -0.211794" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0588564 0.0188965 0.001" pos="0.0882892 -0.773606 0.785303" quat="0.812235 0.188565 -0.504234 0.224645" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0511622 0.0168748 0.001" pos="-0.356125 -0.575402 0.712711" quat="0.415311 0.347568 -0.266404 0.797334" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10732 0.0428999 0.001" pos="0.249038 -0.484719 0.726253" quat="0.917615 -0.310944 -0.222405 0.108774" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0732481 0.0269038 0.001" pos="0.297465 -0.772725 0.816983" quat="0.909927 0.314176 -0.0030786 -0.27077" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119042 0.0389518 0.001" pos="0.258867 -0.508984 0.822676" quat="0.976455 -0.101103 -0.177915 0.0682723" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0697331 0.0216413 0.001" pos="-0.0396032 -0.278454 0.59658" quat="0.273506 0.372739 -0.154219 0.873199" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121451 0.0413942 0.001" pos="0.345845 -0.522174 0.784916" quat="0.755379 -0.0481569 -0.461425 -0.462786" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100306 0.0334076 0.001" pos="0.19804 -0.835405 0.874132" quat="0.620238 -0.0210689 -0.235592 -0.747902" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0804541 0.0298312 0.001" pos="-0.0736813 -0.281788 0.573516" quat="0.166467 0.199185 -0.083579 0.962096" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100609 0.0442542 0.001" pos="0.0929489 -0.616734 0.800656" quat="0.353218 -0.125643 -0.261361 -0.889462" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0484033 0.015 0.001" pos="-0.314937 -0.493016 0.67122" quat="0.282561 -0.148712 0.0910984 0.943263" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.10078 0.0312777 0.001" pos="-0.00869687 -0.912401 0.729599" quat="0.344851 0.011051 0.0803793 -0.935144" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.104916 0.0405171 0.001" pos="0.0865778 -0.247632 0.476724" quat="0.896325 0.054555 0.259187 0.355594" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.081221 0.0347507 0.001" pos="0.376488 -0.405242 0.605623" quat="0.914912 -0.26759 0.176521 0.245301" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0630655 0.0240195 0.001" pos="0.0625172 -0.287306 0.558122" quat="0.881776 0.122995 -0.173761 0.420893" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0692518 0.0207778 0.001" pos="0.383753 -0.486905 0.671338" quat="0.903976 -0.319778 0.0684554 -0.27547" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.1022 0.0316938 0.001" pos="-0.431612 -0.545087 0.715892" quat="0.332885 0.205142 0.0449523 0.919284" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0922854 0.0359574 0.001" pos="0.290176 -0.497605 0.677626" quat="0.970962 -0.0594887 0.0811449 0.217047" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0404302 0.0173336 0.001" pos="0.18487 -0.562316 0.698012" quat="0.630439 -0.403027 -0.0398066 -0.662217" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0611034 0.0188385 0.001" pos="0.172062 -0.721284 0.841274" quat="0.490485 0.361797 -0.314962 0.727548" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0673512 0.023202 0.001" pos="0.174249 -0.502918 0.762624" quat="0.271927 0.525541 -0.260013 0.763057" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0974986 0.0346907 0.001" pos="-0.346924 -0.443337 0.731285" quat="0.208334 -0.201807 -0.450913 0.844126" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.115948 0.0490546 0.001" pos="-0.0734859 -0.519811 0.656969" quat="0.67258 -0.292327 -0.0493694 -0.678044" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0920124 0.0410598 0.001" pos="-0.122395 -0.428443 0.643989" quat="0.220848 -0.419103 -0.0216997 -0.880402" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0417159 0.015 0.001" pos="0.166918 -0.748311 0.857751" quat="0.146476 -0.318512 0.144499 -0.925319" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119087 0.05 0.001" pos="0.269021 -0.399765 0.661782" quat="0.856562 0.0884352 0.171752 0.478521" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0679054 0.0271953 0.001" pos="0.0639917 -0.259375 0.50404" quat="0.89504 -0.145966 0.130477 0.400717" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0989617 0.0433008 0.001" pos="-0.353519 -0.702105 0.605697" quat="0.611984 -0.193924 0.392897 -0.658408" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0975477 0.0347565 0.001" pos="-0.360996 -0.623687 0.731165" quat="0.120739 -0.576017 0.0895326 -0.803499" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.103262 0.0438126 0.001" pos="0.322719 -0.769634 0.821715" quat="0.934206 0.304238 -0.000452533 -0.186276" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0474086 0.0204542 0.001" pos="0.177661 -0.583035 0.700172" quat="0.81835 0.225386 -0.21814 -0.48158" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0492384 0.0155858 0.001" pos="0.209547 -0.505176 0.795143" quat="0.592109 0.308586 -0.299756 0.681416" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0679402 0.0240176 0.001" pos="-0.322733 -0.665863 0.641941" quat="0.663057 0.0290888 -0.180209 -0.725971" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.106421 0.039273 0.001" pos="-0.380487 -0.655019 0.739498" quat="0.502793 -0.34953 -0.356732 -0.705529" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108279 0.0436515 0.001" pos="0.249462 -0.901294 0.79072" quat="0.794435 0.15834 0.099984 -0.577759" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0969669 0.0321304 0.001" pos="-0.287405 -0.63438 0.760536" quat="0.721974 -0.0530879 -0.25296 -0.641831" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0945468 0.0297854 0.001" pos="-0.0565825 -0.297598 0.494234" quat="0.340009 -0.0342902 0.317465 0.884553" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0577026 0.0247553 0.001" pos="-0.206174 -0.507637 0.809024" quat="0.873291 -0.306968 -0.343734 -0.158051" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.11764 0.0490543 0.001" pos="0.109445 -0.957513 0.757245" quat="0.871294 -0.0937883 0.157776 -0.455145" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0632849 0.0229081 0.001" pos="-0.335491 -0.688463 0.708097" quat="0.770892 0.000340753 -0.272847 -0.575569" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110813 0.0468379 0.001" pos="-0.373721 -0.666133 0.566985" quat="0.373152 0.319895 0.129976 -0.861122" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0916742 0.0295512 0.001" pos="-0.329388 -0.664799 0.564375" quat="0.583763 0.136658 0.286583 -0.747272" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10345 0.0431099 0.001" pos="-0.359085 -0.708186 0.605975" quat="0.58442 0.265595 -0.148581 -0.752221" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0681079 0.026322 0.001" pos="0.149375 -0.661548 0.80426" quat="0.506554 -0.153055 -0.676099 0.512705" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.121232 0.0443045 0.001" pos="0.339998 -0.716657 0.772374" quat="0.989425 -0.112595 0.0809403 0.0425384" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0551563 0.0175413 0.001" pos="0.271065 -0.54357 0.705096" quat="0.748594 0.624988 0.165716 -0.146751" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.116325 0.0375519 0.001" pos="0.291294 -0.833872 0.737743" quat="0.927659 -0.137453 0.205535 -0.279841" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0816113 0.0307838 0.001" pos="0.0503095 -0.492139 0.759954" quat="0.217189 -0.0464252 -0.613129 0.758121" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11409 0.0455341 0.001" pos="-0.426227 -0.562163 0.544945" quat="0.270539 -0.283029 0.368652 0.843089" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0440092 0.0194124 0.001" pos="0.231266 -0.497797 0.782302" quat="0.762472 -0.0761383 -0.40411 0.499535" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100953 0.0422465 0.001" pos="0.182792 -0.835416 0.86188" quat="0.504874 -0.355687 0.241388 -0.748545" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.055096 0.024474 0.001" pos="0.147223 -0.812506 0.83347" quat="0.315622 -0.0792094 -0.339091 -0.882681" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0570805 0.0191318 0.001" pos="-0.30828 -0.557123 0.697723" quat="0.0258849 0.589794 0.274533 0.759016" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.047876 0.0164808 0.001" pos="-0.044101 -0.298574 0.509027" quat="0.18912 -0.162124 0.183893 0.950859" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.081065 0.0333915 0.001" pos="-0.398107 -0.603243 0.556462" quat="-0.0395304 0.450405 -0.162485 -0.877024" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0980245 0.0392448 0.001" pos="0.18883 -0.504844 0.850505" quat="0.215235 0.558075 0.0202671 0.801134" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123374 0.0461236 0.001" pos="0.428216 -0.363886 0.620926" quat="0.930208 0.0634301 0.261259 0.249865" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0825412 0.0312208 0.001" pos="-0.04206 -0.289224 0.541332" quat="0.79234 0.0649693 0.274292 0.541054" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0691684 0.0286002 0.001" pos="0.374174 -0.44819 0.620984" quat="0.99081 0.0262637 0.129472 -0.0290363" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119511 0.0422585 0.001" pos="-0.383713 -0.544411 0.73543" quat="0.176738 0.015299 0.385687 -0.905414" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106178 0.0345395 0.001" pos="-0.390713 -0.588389 0.530859" quat="0.0931004 0.430314 0.172692 -0.881101" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.123323 0.045155 0.001" pos="0.198648 -0.45011 0.837355" quat="0.586445 0.353266 -0.211862 0.697423" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0448401 0.015 0.001" pos="0.0999791 -0.485154 0.792333" quat="0.432137 0.154944 0.0311541 0.887851" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103369 0.0396208 0.001" pos="0.0888629 -0.228203 0.501712" quat="0.785879 -0.469179 -0.0625489 0.397935" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120714 0.05 0.001" pos="0.139581 -0.455675 0.842878" quat="0.599767 -0.0645039 -0.597925 0.52783" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0978798 0.0354569 0.001" pos="-0.00846644 -0.80516 0.875558" quat="0.325513 0.431985 -0.176451 0.822372" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0583954 0.0215818 0.001" pos="0.169347 -0.845127 0.812387" quat="0.508651 -0.0442345 0.100953 -0.853889" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0549351 0.0213826 0.001" pos="0.0661347 -0.804166 0.81955" quat="0.727225 0.321435 -0.475174 0.376872" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0451667 0.01714 0.001" pos="0.3648 -0.450904 0.665282" quat="0.946039 -0.266422 0.0406022 -0.179947" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0951268 0.0348162 0.001" pos="0.370592 -0.352107 0.613186" quat="0.84369 -0.246452 0.155939 0.450702" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.102483 0.0440694 0.001" pos="0.148637 -0.683058 0.912038" quat="0.186187 0.384365 0.0755919 0.901046" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0627799 0.0240525 0.001" pos="-0.120272 -0.331757 0.607743" quat="0.544493 -0.0597253 -0.0912839 0.831642" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.121764 0.0387931 0.001" pos="-0.400727 -0.621136 0.762326" quat="0.146625 -0.54686 -0.0769093 -0.820689" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0404429 0.015 0.001" pos="0.035002 -0.871594 0.750132" quat="0.239181 -0.18836 0.326712 -0.894747" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0724368 0.0277728 0.001" pos="0.292809 -0.690649 0.836974" quat="0.934425 0.276648 0.0762469 0.210955" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0483349 0.0170829 0.001" pos="-0.385728 -0.553016 0.632418" quat="0.350061 -0.0110742 -0.024559 0.936339" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0671244 0.023228 0.001" pos="0.0952019 -0.895536 0.75697" quat="0.879788 0.19446 -0.0373815 -0.432159" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0699511 0.0252967 0.001" pos="0.069465 -0.544284 0.746829" quat="0.105335 -0.102689 -0.23593 -0.960571" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.110331 0.0423109 0.001" pos="0.137759 -0.261032 0.575095" quat="0.953849 0.104656 -0.154426 0.235314" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0856871 0.0379678 0.001" pos="0.283922 -0.354043 0.639486" quat="0.655337 0.157328 0.182638 0.715838" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0768107 0.0257926 0.001" pos="-0.410592 -0.608724 0.612483" quat="0.0311575 -0.305618 0.0550392 0.950051" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.108276 0.0461322 0.001" pos="-0.106394 -0.276371 0.508731" quat="0.131501 -0.11632 -0.0878053 0.980544" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0818883 0.0283039 0.001" pos="-0.312014 -0.680684 0.610698" quat="0.651183 0.0745794 0.162598 -0.737536" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0652134 0.025896 0.001" pos="0.0983278 -0.89612 0.774376" quat="0.915673 -0.12986 0.0470242 -0.377448" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0545494 0.0219691 0.001" pos="0.0610334 -0.832498 0.845525" quat="0.735142 -0.346575 -0.569529 -0.122833" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117236 0.0380339 0.001" pos="-0.290813 -0.379489 0.748904" quat="0.580577 -0.0129406 -0.0968605 0.80832" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.113053 0.0447356 0.001" pos="-0.390221 -0.700731 0.591406" quat="0.434621 0.324273 0.0534323 -0.838509" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.092177 0.0397415 0.001" pos="0.187904 -0.879358 0.764505" quat="0.990766 0.0627081 -0.075803 -0.0932998" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0854114 0.0344851 0.001" pos="0.408463 -0.489515 0.691973" quat="0.954218 0.00666079 -0.0447297 -0.295672" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0813288 0.0356018 0.001" pos="0.398308 -0.465098 0.668461" quat="0.97285 0.126594 -0.0441248 -0.188654" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0726036 0.0289118 0.001" pos="0.285633 -0.515619 0.650959" quat="0.950404 -0.164863 0.262159 0.0287242" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0822103 0.0246822 0.001" pos="0.345654 -0.514952 0.716379" quat="0.669546 -0.492687 -0.0168353 -0.555594" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.114426 0.0366416 0.001" pos="0.112257 -0.806604 0.917272" quat="0.065949 -0.332367 -0.0376872 -0.940087" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0685821 0.021287 0.001" pos="0.262544 -0.745731 0.881761" quat="0.894405 0.0512259 -0.28838 0.338013" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0574361 0.0224008 0.001" pos="-0.0543405 -0.310362 0.512793" quat="0.0855828 -0.149794 -0.39482 0.902416" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0579312 0.0241009 0.001" pos="0.117831 -0.463931 0.800704" quat="0.610099 -0.118429 -0.369602 0.690759" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119763 0.05 0.001" pos="0.294158 -0.876562 0.775507" quat="0.862412 0.284421 0.0572057 -0.414823" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0479939 0.0177426 0.001" pos="0.134618 -0.471853 0.799143" quat="0.700389 -0.104895 -0.314484 0.632101" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0826178 0.0360994 0.001" pos="-0.273792 -0.561453 0.600342" quat="0.307335 0.306759 0.0360788 -0.900079" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0655626 0.0239803 0.001" pos="0.219051 -0.805801 0.828017" quat="0.760205 0.0209135 -0.102686 -0.641176" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.118474 0.0374365 0.001" pos="0.280195 -0.548352 0.761098" quat="0.988479 0.0861218 -0.112828 -0.0525582" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0672564 0.0251746 0.001" pos="-0.336747 -0.517701 0.741378" quat="0.0733193 0.107492 -0.165147 -0.977648" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0987356 0.0374311 0.001" pos="-0.101219 -0.417134 0.679944" quat="0.32989 -0.499234 -0.134791 -0.789791" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0524242 0.0177047 0.001" pos="-0.0487399 -0.288494 0.506086" quat="0.165323 -0.21252 0.0268955 0.962694" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0939412 0.0300336 0.001" pos="-0.327393 -0.419155 0.751481" quat="0.420445 -0.0709431 -0.0773855 0.901224" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0946004 0.0359557 0.001" pos="-0.31851 -0.646256 0.732013" quat="0.666488 0.0414353 -0.116532 -0.735185" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0647434 0.0278789 0.001" pos="-0.332623 -0.568655 0.69049" quat="0.268075 0.440691 -0.338078 0.787166" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0784492 0.0333517 0.001" pos="0.236209 -0.73471 0.903966" quat="0.792303 0.0445753 -0.436835 0.423608" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0908671 0.0291072 0.001" pos="0.125095 -0.844831 0.826675" quat="0.28226 -0.249781 0.372955 -0.847846" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0799698 0.0261328 0.001" pos="-0.345951 -0.680866 0.604886" quat="0.598496 -0.221773 0.451601 -0.623439" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0824282 0.0274603 0.001" pos="0.301563 -0.540534 0.660821" quat="0.921675 0.272186 0.175388 -0.213705" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0567376 0.0191255 0.001" pos="-0.276275 -0.592906 0.680505" quat="0.521752 -0.334125 0.499701 -0.605338" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.107337 0.0446715 0.001" pos="0.0612185 -0.611287 0.747741" quat="0.338964 -0.138921 0.102489 -0.924825" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0942711 0.0389321 0.001" pos="0.120973 -0.70767 0.881829" quat="0.160738 0.294369 -0.205704 0.919345" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0766812 0.023162 0.001" pos="0.248044 -0.595187 0.723347" quat="0.953575 -0.0926699 0.122952 -0.258825" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0523943 0.0230602 0.001" pos="-0.209654 -0.498935 0.805041" quat="0.845634 0.379548 -0.32813 0.182145" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.103262 0.0327783 0.001" pos="-0.0283339 -0.315094 0.646115" quat="0.838909 -0.111421 -0.343755 0.407" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0705105 -0.304785 0.3" quat="0.94876 0 0 -0.315999" material="board"/>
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
    <body name="avocado" pos="0.0394895 -0.344785 0.572898" quat="0.986363 0.0705658 0.148689 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212018 0.0212018 0.0285513" pos="0 0 -0.00126718" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0200447 0.0200447 0.0281521" pos="0 0 0.00166642" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0278185 -0.00130666 0.00174426 0.0515007" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00130666 0.00174426 0.0515007 -0.00522665 0.00697704 0.0751829" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00522665 0.00697704 0.0751829 -0.01176 0.0156983 0.0988651" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0122783 -0.0787051 0.559963" xyaxes="-0.994811 -0.101736 0 -0.00491454 0.0480559 0.998833" fovy="69.4"/>
  </worldbody>
</mujoco>
