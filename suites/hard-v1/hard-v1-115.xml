<mujoco model="hard-v1-115">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.333249" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.333249 -0.0396233 -0.661209 0.513057" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0396233 -0.661209 0.513057 -0.156655 -0.709442 0.590764" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.156655 -0.709442 0.590764 -0.209586 -0.745006 0.668331" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.156655 -0.709442 0.590764 -0.249583 -0.697033 0.618221" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0396233 -0.661209 0.513057 -0.186606 -0.719602 0.568749" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.186606 -0.719602 0.568749 -0.314121 -0.717479 0.596325" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.186606 -0.719602 0.568749 -0.290636 -0.784472 0.55972" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.333249 0.0628382 -0.546392 0.502083" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0628382 -0.546392 0.502083 0.0584047 -0.532611 0.637741" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0584047 -0.532611 0.637741 0.0523027 -0.465282 0.708296" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0584047 -0.532611 0.637741 0.0966353 -0.499008 0.710578" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0584047 -0.532611 0.637741 0.0257138 -0.507374 0.725867" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0628382 -0.546392 0.502083 0.11888 -0.473639 0.592731" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.11888 -0.473639 0.592731 0.120851 -0.418373 0.665452" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.11888 -0.473639 0.592731 0.173236 -0.419842 0.62096" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0628382 -0.546392 0.502083 0.147263 -0.491084 0.582856" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.147263 -0.491084 0.582856 0.16754 -0.425598 0.62231" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.147263 -0.491084 0.582856 0.169181 -0.432053 0.637637" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.333249 0.0424562 -0.478661 0.49895" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0424562 -0.478661 0.49895 0.0652129 -0.398187 0.5693" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0652129 -0.398187 0.5693 0.10407 -0.333502 0.59835" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0652129 -0.398187 0.5693 0.110887 -0.351847 0.613714" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0424562 -0.478661 0.49895 0.0396383 -0.383331 0.565857" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0396383 -0.383331 0.565857 0.0744972 -0.322776 0.598577" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0396383 -0.383331 0.565857 0.0138708 -0.321474 0.590672" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0424562 -0.478661 0.49895 0.0266501 -0.385587 0.588725" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0266501 -0.385587 0.588725 -0.00313771 -0.311974 0.630384" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0266501 -0.385587 0.588725 -0.00730853 -0.311555 0.633818" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.333249 -0.0751507 -0.555049 0.593773" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0751507 -0.555049 0.593773 -0.173717 -0.501667 0.733476" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.173717 -0.501667 0.733476 -0.259619 -0.459255 0.800794" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.173717 -0.501667 0.733476 -0.17652 -0.464588 0.836012" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.173717 -0.501667 0.733476 -0.242806 -0.414908 0.796746" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0751507 -0.555049 0.593773 -0.226537 -0.611319 0.740726" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.226537 -0.611319 0.740726 -0.343884 -0.702086 0.815788" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.226537 -0.611319 0.740726 -0.305546 -0.700938 0.859736" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.226537 -0.611319 0.740726 -0.295797 -0.660983 0.882242" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0751507 -0.555049 0.593773 -0.183844 -0.593615 0.716593" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.183844 -0.593615 0.716593 -0.25211 -0.565341 0.818267" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.183844 -0.593615 0.716593 -0.274785 -0.61148 0.766066" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.00930376 -0.34272 0.612984 0.0269747 -0.328625 0.600713" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0832623 0.0305974 0.001" pos="0.173354 -0.315397 0.535425" quat="0.925313 -0.139815 0.299104 0.186507" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118214 0.0447364 0.001" pos="-0.178912 -0.333832 0.880949" quat="0.847375 0.147553 -0.301303 0.411583" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0434166 0.015405 0.001" pos="-0.291397 -0.423897 0.76721" quat="0.211405 -0.422854 -0.308234 0.825527" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119308 0.05 0.001" pos="-0.224702 -0.767889 0.898487" quat="0.840307 -0.149553 -0.0680243 -0.516615" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0898506 0.0332065 0.001" pos="-0.215128 -0.339096 0.739276" quat="0.745317 -0.0796228 0.214614 0.626181" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0677699 0.0208952 0.001" pos="-0.30746 -0.591471 0.920299" quat="0.516021 0.371232 0.00899555 0.771899" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0464881 0.0199534 0.001" pos="-0.280627 -0.555667 0.756062" quat="0.457069 0.0680241 0.0255135 0.886459" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0528059 0.0189617 0.001" pos="0.168796 -0.399723 0.681211" quat="0.527283 0.476772 -0.308696 0.631956" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.073525 0.0251765 0.001" pos="0.11949 -0.361579 0.620769" quat="0.471696 -0.00763022 0.170939 0.865" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0476473 0.0199678 0.001" pos="-0.237131 -0.459947 0.840852" quat="0.0272054 0.117261 0.294939 0.947903" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0964394 0.0409901 0.001" pos="-0.308204 -0.731933 0.534978" quat="0.173373 0.393214 0.0175879 -0.902782" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0970741 0.0421489 0.001" pos="-0.254523 -0.406319 0.777114" quat="0.379838 -0.0275915 -0.0457172 0.92351" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.122179 0.0368179 0.001" pos="0.213964 -0.344161 0.526402" quat="0.824405 0.00710099 0.402707 0.39766" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0722725 0.0230119 0.001" pos="-0.302777 -0.601651 0.7523" quat="0.153795 0.090427 0.164281 -0.970145" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0485487 0.015 0.001" pos="-0.164237 -0.758242 0.704625" quat="0.876681 0.161364 -0.445254 -0.0845099" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.107259 0.0442259 0.001" pos="-0.370917 -0.609595 0.605405" quat="0.50982 0.0883635 0.074911 0.852446" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0997889 0.0404382 0.001" pos="-0.255358 -0.570539 0.859726" quat="0.477168 0.451958 -0.222837 0.719991" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0777876 0.0241699 0.001" pos="-0.28805 -0.363073 0.734491" quat="0.358465 -0.357348 0.0797861 0.858743" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0612071 0.0247099 0.001" pos="-0.0202535 -0.456867 0.730029" quat="0.0838036 0.13012 -0.198955 0.96771" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0924103 0.0343051 0.001" pos="0.0542419 -0.253571 0.558279" quat="0.52895 0.153706 0.497416 0.670197" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0986147 0.029586 0.001" pos="-0.3726 -0.754756 0.79124" quat="0.334407 0.230788 0.0948818 -0.908794" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.073174 0.0312733 0.001" pos="0.0543525 -0.436994 0.720278" quat="0.134431 -0.323791 -0.061866 -0.934484" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115281 0.0446224 0.001" pos="-0.458637 -0.642516 0.818908" quat="0.227467 -0.0362969 -0.222192 0.947403" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0627216 0.023188 0.001" pos="-0.295479 -0.861888 0.564616" quat="0.684508 0.0171229 -0.0641764 -0.725973" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.100799 0.0406234 0.001" pos="0.0650239 -0.220529 0.610359" quat="0.789749 0.413047 0.291292 0.347617" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0784706 0.0245016 0.001" pos="-0.154925 -0.571341 0.829378" quat="0.86137 0.217547 -0.422174 0.180231" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0834026 0.0301915 0.001" pos="0.18105 -0.547754 0.724035" quat="0.942211 0.202881 -0.123448 -0.2363" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0608515 0.0273676 0.001" pos="-0.296624 -0.693636 0.745417" quat="0.451854 0.129651 0.303779 -0.828696" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0736972 0.0257703 0.001" pos="-0.256996 -0.829396 0.504324" quat="0.619927 0.329081 0.163252 -0.693357" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0938974 0.0333901 0.001" pos="-0.147608 -0.808175 0.73179" quat="0.885268 -0.0294883 -0.317866 -0.338219" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.12005 0.0462378 0.001" pos="-0.317407 -0.792876 0.684948" quat="0.494145 -0.0686685 -0.392576 -0.772651" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112466 0.0473232 0.001" pos="-0.259325 -0.832258 0.460143" quat="0.578858 0.350447 0.289719 -0.676886" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0926235 0.0391683 0.001" pos="-0.260825 -0.811444 0.607035" quat="0.421068 0.152849 0.142611 -0.88261" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0693533 0.027718 0.001" pos="0.107894 -0.27328 0.583158" quat="0.625363 -0.301954 -0.0567181 0.717306" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0437209 0.015892 0.001" pos="-0.297245 -0.600179 0.774887" quat="0.189825 0.250349 0.32206 0.893067" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0478685 0.0204963 0.001" pos="-0.258304 -0.624331 0.909593" quat="0.776561 0.334825 -0.311823 0.433142" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0704403 0.0289521 0.001" pos="-0.24303 -0.723431 0.857131" quat="0.639412 -0.527904 0.253606 -0.49815" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0676247 0.0213315 0.001" pos="0.11808 -0.389984 0.600884" quat="0.877589 0.42992 -0.211325 0.018663" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.111564 0.0377712 0.001" pos="-0.306851 -0.699729 0.917475" quat="0.473381 -0.532691 -0.354444 -0.605409" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0973318 0.0372159 0.001" pos="-0.109799 -0.333898 0.637316" quat="0.0198297 -0.0661711 -0.0809268 -0.994323" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0912908 0.027576 0.001" pos="-0.382689 -0.671666 0.795581" quat="0.00308426 0.116491 0.00548026 -0.993172" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0766824 0.0239087 0.001" pos="0.24097 -0.446036 0.676375" quat="0.931341 0.0658022 -0.334783 -0.127253" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105663 0.0420562 0.001" pos="-0.0697861 -0.492907 0.88465" quat="0.969913 -0.0393346 -0.202555 -0.129198" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0534593 0.0174194 0.001" pos="-0.29596 -0.587719 0.861904" quat="0.538342 0.151688 -0.203549 0.803584" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0819751 0.0289526 0.001" pos="0.0970422 -0.551351 0.763925" quat="0.882601 -0.185121 -0.330408 -0.278525" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0655134 0.0266281 0.001" pos="-0.305624 -0.682884 0.74526" quat="0.550483 0.0738561 0.124411 -0.822214" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.106115 0.0319167 0.001" pos="0.0571652 -0.265947 0.723742" quat="0.870967 -0.0555297 -0.445784 0.199021" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0459665 0.0204814 0.001" pos="0.152454 -0.373795 0.641944" quat="0.815785 0.308122 0.319349 0.370906" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0621713 0.0208732 0.001" pos="0.0524327 -0.275188 0.661636" quat="0.90696 -0.13636 -0.292978 0.270174" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0546279 0.018606 0.001" pos="-0.238383 -0.785756 0.623014" quat="0.44442 0.0783891 0.287967 -0.844642" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0740376 0.025812 0.001" pos="-0.258496 -0.610019 0.869296" quat="0.461795 0.533875 -0.197159 0.680331" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123432 0.0403631 0.001" pos="-0.325153 -0.633367 0.978956" quat="0.611067 0.236174 -0.478793 0.584445" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0847116 0.0299363 0.001" pos="0.0724439 -0.551708 0.791695" quat="0.571663 -0.227805 -0.455053 -0.643609" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0953649 0.0406341 0.001" pos="0.177873 -0.344882 0.548507" quat="0.681246 -0.29095 0.213214 0.637018" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0555826 0.0192425 0.001" pos="0.139652 -0.393918 0.653435" quat="0.878308 0.0645442 -0.416474 -0.225741" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0548981 0.0240002 0.001" pos="-0.27212 -0.478631 0.789223" quat="0.200932 -0.120275 -0.241702 -0.941669" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0611711 0.0251494 0.001" pos="0.116892 -0.441809 0.682314" quat="-0.144356 0.420549 0.387133 0.80773" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0720739 0.0281725 0.001" pos="0.0843399 -0.294789 0.673808" quat="0.242816 0.572488 0.0570242 0.781054" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0880054 0.0372549 0.001" pos="-0.282473 -0.875603 0.574277" quat="0.666625 -0.110997 0.0274411 -0.736571" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0914515 0.0380026 0.001" pos="-0.307941 -0.664673 0.663867" quat="0.395019 0.351394 -0.207555 0.823045" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0882702 0.0295976 0.001" pos="-0.20304 -0.369254 0.880407" quat="0.797077 -0.239163 -0.542544 0.114523" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.101695 0.0341639 0.001" pos="0.124325 -0.404773 0.728689" quat="0.117658 0.548628 -0.0148534 0.827613" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0960536 0.0429327 0.001" pos="0.156295 -0.376121 0.529469" quat="0.702161 0.0770356 0.511554 0.489232" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0643138 0.0199248 0.001" pos="0.0476432 -0.295881 0.57192" quat="0.51061 0.0277697 0.200141 0.835733" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0403822 0.0174964 0.001" pos="-0.0120113 -0.352286 0.662932" quat="0.132885 -0.539824 -0.120864 -0.822389" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0609402 0.0210414 0.001" pos="-0.276341 -0.484057 0.769535" quat="0.133602 -0.0548745 -0.0234877 -0.989236" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0776893 0.0278624 0.001" pos="0.261434 -0.429346 0.646201" quat="0.974165 0.220568 -0.0418791 0.0244705" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.043354 0.015 0.001" pos="0.10319 -0.460971 0.676564" quat="0.955393 0.0350954 0.0289113 0.291815" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0742129 0.023803 0.001" pos="-0.279015 -0.640731 0.571227" quat="0.507963 -0.0650241 -0.0179836 0.858733" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.062554 0.0241251 0.001" pos="-0.241911 -0.54783 0.754079" quat="0.358121 -0.0892538 0.026656 -0.929017" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0749139 0.0255593 0.001" pos="-0.371099 -0.647523 0.862169" quat="0.210281 0.147338 0.110305 0.960159" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0890987 0.0339017 0.001" pos="0.0254817 -0.284422 0.603556" quat="0.458309 0.117696 0.00631536 0.880943" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0787483 0.0302589 0.001" pos="0.160923 -0.352663 0.563783" quat="0.623457 -0.275699 0.188007 0.707068" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.11813 0.0450432 0.001" pos="-0.219228 -0.757213 0.933237" quat="0.887269 0.0181133 -0.22408 -0.402758" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0588932 0.0194984 0.001" pos="-0.202129 -0.405675 0.802024" quat="0.563529 0.0644448 0.175719 0.804615" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0749616 0.0305445 0.001" pos="-0.289697 -0.532296 0.76063" quat="0.29371 0.0764251 -0.127957 -0.944204" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0758044 0.0235778 0.001" pos="-0.341658 -0.801511 0.620501" quat="0.1753 -0.344057 -0.0691929 -0.919841" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.122456 0.0469076 0.001" pos="-0.366145 -0.459759 0.793376" quat="0.119426 0.00169804 -0.195579 -0.973388" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.111796 0.0414883 0.001" pos="-0.12514 -0.314437 0.626393" quat="0.033246 0.0113679 0.0710615 0.996853" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0684997 0.0213096 0.001" pos="-0.319437 -0.542881 0.782572" quat="0.481437 -0.0289336 -0.255647 0.83787" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0605317 0.0204482 0.001" pos="-0.315195 -0.77064 0.494967" quat="0.321582 -0.393248 0.478631 0.716137" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0675856 0.0239091 0.001" pos="-0.253545 -0.644201 0.562966" quat="0.380577 -0.348228 -0.0655229 0.854169" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0819343 0.0349056 0.001" pos="0.0440857 -0.585136 0.775489" quat="0.696602 -0.299815 -0.172878 -0.628466" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0539535 0.0198851 0.001" pos="0.188343 -0.440464 0.680066" quat="0.733033 -0.37206 -0.491848 -0.286915" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0653128 0.0278727 0.001" pos="0.0361285 -0.291225 0.567041" quat="0.795189 -0.0678779 0.253219 0.54676" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0725844 0.0288663 0.001" pos="-0.317982 -0.708959 0.886933" quat="0.557815 -0.467516 -0.39199 -0.562685" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.123201 0.044124 0.001" pos="0.162211 -0.284599 0.489191" quat="0.836985 -0.206653 0.352618 0.363884" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0609524 0.0266417 0.001" pos="-0.0361457 -0.342542 0.678627" quat="0.0798393 -0.458419 -0.0714815 -0.882252" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0750378 0.0275967 0.001" pos="0.0669745 -0.290409 0.66313" quat="0.909021 0.0608078 -0.270514 0.311137" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0489824 0.0202286 0.001" pos="-0.305432 -0.739907 0.783219" quat="0.742187 -0.0262196 0.151399 -0.652341" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.121566 0.0421467 0.001" pos="-0.287729 -0.455889 0.753935" quat="0.49898 -0.179109 -0.0946626 0.842602" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110834 0.0463859 0.001" pos="-0.340996 -0.720212 0.482307" quat="0.0463561 0.470082 0.069573 -0.878655" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0906771 0.0328615 0.001" pos="-0.304536 -0.754492 0.626784" quat="-0.0340352 0.180678 -0.473701 -0.861281" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0922096 0.0339774 0.001" pos="0.0377144 -0.234711 0.553544" quat="0.488707 -0.316406 -0.111797 0.805329" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.123768 0.05 0.001" pos="0.0877584 -0.58793 0.816741" quat="0.600365 -0.327989 -0.266155 -0.679077" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.105146 0.0319048 0.001" pos="-0.285606 -0.601973 0.885346" quat="0.0239427 0.674086 0.032497 0.737549" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0725013 0.0236885 0.001" pos="-0.254964 -0.478519 0.820865" quat="0.690308 -0.0233567 -0.0601615 0.720631" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.121845 0.0492571 0.001" pos="0.0622227 -0.311685 0.725113" quat="0.583242 0.381428 -0.516172 0.497904" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0744573 0.02685 0.001" pos="-0.282087 -0.673816 0.938318" quat="0.776139 0.0887912 -0.579889 0.231199" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0428961 0.0158769 0.001" pos="0.143641 -0.318466 0.560233" quat="0.86439 0.326201 0.381548 0.0290437" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.087028 0.0316178 0.001" pos="-0.23387 -0.634895 0.89279" quat="0.747282 -0.298793 -0.583422 -0.109139" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0425712 0.0191197 0.001" pos="-0.343066 -0.756499 0.796999" quat="0.711819 0.0204596 0.209988 -0.669926" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0848084 0.0307375 0.001" pos="0.121991 -0.353267 0.651593" quat="0.498782 0.299015 0.0789047 0.809679" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0651791 0.0246849 0.001" pos="-0.197705 -0.693494 0.723323" quat="0.712795 0.157124 -0.453293 0.511626" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0532277 0.0176086 0.001" pos="0.133281 -0.300976 0.574146" quat="0.813991 -0.0390688 0.333491 0.474001" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0795534 0.0312427 0.001" pos="0.0710302 -0.266762 0.640691" quat="0.873679 0.298723 0.00542346 0.383954" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0971966 0.0389133 0.001" pos="-0.162766 -0.721745 0.767603" quat="0.840945 0.0382851 -0.519387 0.146914" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0598421 0.0206412 0.001" pos="0.136758 -0.442894 0.683317" quat="0.877408 -0.0797382 0.149069 0.448971" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0857444 0.0385624 0.001" pos="0.10031 -0.533759 0.783216" quat="0.919098 0.0783022 -0.374473 -0.0943223" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0607146 0.0196048 0.001" pos="-0.354328 -0.770805 0.560653" quat="0.419451 0.241959 0.0580194 -0.873012" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.114169 0.0451281 0.001" pos="-0.24705 -0.537793 0.883152" quat="0.616415 0.15543 -0.748511 -0.188697" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.106459 0.0334653 0.001" pos="0.151182 -0.367308 0.521446" quat="0.703353 0.266794 0.583112 0.306752" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.111761 0.0434142 0.001" pos="-0.294905 -0.743808 0.721797" quat="0.385347 -0.378663 -0.316556 -0.779689" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0494498 0.0167306 0.001" pos="0.0508024 -0.457791 0.70653" quat="0.470202 0.120053 -0.0799139 0.870696" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.108226 0.0378062 0.001" pos="-0.282736 -0.455216 0.783891" quat="0.575944 0.0125821 0.14633 0.804188" material="leaf"/>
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
    <body name="avocado" pos="0.0276126 -0.359077 0.522229" quat="0.987433 -0.134054 0.0836977 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200739 0.0200739 0.019985" pos="0 0 -0.00444905" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153798 0.0153798 0.0185833" pos="0 0 0.00585081" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0224341 -0.00158723 0.000954847 0.0424627" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00158723 0.000954847 0.0424627 -0.00634891 0.00381939 0.0624914" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00634891 0.00381939 0.0624914 -0.014285 0.00859362 0.08252" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0404051 -0.0126348 0.516681" xyaxes="-0.999319 0.0369004 0 0.000590524 0.0159923 0.999872" fovy="69.4"/>
  </worldbody>
</mujoco>
