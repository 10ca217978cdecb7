<mujoco model="hard-v2-268">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.292047" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.292047 0.0224011 -0.404597 0.510749" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0224011 -0.404597 0.510749 0.103967 -0.313239 0.622414" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.103967 -0.313239 0.622414 0.158143 -0.298193 0.734364" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.103967 -0.313239 0.622414 0.176199 -0.258964 0.670227" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.103967 -0.313239 0.622414 0.166875 -0.249959 0.656822" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0224011 -0.404597 0.510749 0.0740794 -0.366411 0.688384" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0740794 -0.366411 0.688384 0.131555 -0.298194 0.777688" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0740794 -0.366411 0.688384 0.0909702 -0.290338 0.77251" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0224011 -0.404597 0.510749 0.0365041 -0.404488 0.680416" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0365041 -0.404488 0.680416 0.103844 -0.3924 0.797292" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0365041 -0.404488 0.680416 0.0320785 -0.430707 0.811017" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0365041 -0.404488 0.680416 0.0538211 -0.437313 0.807754" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.292047 -0.074181 -0.524529 0.459317" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.074181 -0.524529 0.459317 -0.179192 -0.542453 0.524559" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.179192 -0.542453 0.524559 -0.246306 -0.504798 0.566542" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.179192 -0.542453 0.524559 -0.233321 -0.577919 0.563773" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.179192 -0.542453 0.524559 -0.25845 -0.545584 0.529386" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.074181 -0.524529 0.459317 -0.182743 -0.497495 0.50384" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.182743 -0.497495 0.50384 -0.24851 -0.448945 0.512384" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.182743 -0.497495 0.50384 -0.26577 -0.488335 0.501073" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.292047 0.081895 -0.590405 0.533966" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.081895 -0.590405 0.533966 0.224441 -0.683393 0.646223" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.224441 -0.683393 0.646223 0.345365 -0.713501 0.696658" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.224441 -0.683393 0.646223 0.292276 -0.69162 0.783328" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.224441 -0.683393 0.646223 0.291905 -0.73068 0.774523" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.081895 -0.590405 0.533966 0.222814 -0.579271 0.694978" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.222814 -0.579271 0.694978 0.260933 -0.569932 0.853387" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.222814 -0.579271 0.694978 0.265488 -0.560201 0.856145" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.081895 -0.590405 0.533966 0.111582 -0.561047 0.738479" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.111582 -0.561047 0.738479 0.0653545 -0.520026 0.87477" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.111582 -0.561047 0.738479 0.0706425 -0.551781 0.887893" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.111582 -0.561047 0.738479 0.186655 -0.553233 0.842537" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.0668999 -0.371716 0.663706 0.0430401 -0.348119 0.665575" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0989953 0.035833 0.001" pos="0.254287 -0.599716 0.832167" quat="0.547803 0.240807 -0.135027 0.789741" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0719743 0.0218661 0.001" pos="-0.231896 -0.469156 0.642313" quat="0.722567 0.207105 -0.492572 0.438609" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.105997 0.0469828 0.001" pos="-0.0205565 -0.268765 0.78136" quat="0.22523 0.103305 -0.222237 0.942979" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0722075 0.0258277 0.001" pos="0.14211 -0.186769 0.711584" quat="0.499687 0.329128 -0.105158 0.794311" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.111138 0.0369264 0.001" pos="-0.230067 -0.388284 0.543583" quat="0.692444 0.147061 0.217031 0.672154" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0856358 0.0379319 0.001" pos="0.330411 -0.802724 0.699193" quat="0.763753 -0.091912 -0.0303723 -0.638209" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.103292 0.0452603 0.001" pos="-0.296443 -0.477175 0.585944" quat="0.15228 0.358303 -0.184515 0.902432" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0965465 0.0373467 0.001" pos="0.349007 -0.802867 0.718022" quat="0.847749 0.303978 0.0193858 -0.434215" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0761549 0.0342363 0.001" pos="-0.00326277 -0.382285 0.849298" quat="0.395358 0.188075 -0.255482 0.862003" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0622384 0.0190993 0.001" pos="-0.287265 -0.601516 0.513784" quat="0.169042 0.349596 0.00861899 -0.921484" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0826302 0.0337554 0.001" pos="0.376656 -0.768965 0.744805" quat="0.920977 -0.292992 0.211572 -0.145583" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0790824 0.0321505 0.001" pos="0.0854989 -0.364232 0.849543" quat="0.858104 0.217281 -0.138115 0.444265" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0844808 0.0298021 0.001" pos="0.350783 -0.565091 0.800596" quat="0.999357 0.0335008 0.0107747 0.00685305" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0896301 0.0388269 0.001" pos="0.201633 -0.451778 0.863275" quat="0.755377 0.0313076 -0.104414 0.64616" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123257 0.0411723 0.001" pos="-0.221021 -0.50588 0.687247" quat="0.306962 0.632386 -0.244122 0.668032" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0504616 0.0190106 0.001" pos="-0.292926 -0.506423 0.563573" quat="0.395154 0.201304 -0.225007 0.867584" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0882712 0.0363932 0.001" pos="0.325279 -0.823311 0.747858" quat="0.794627 0.204571 -0.0126428 -0.571454" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0703029 0.0256212 0.001" pos="0.0787702 -0.454355 0.850296" quat="0.204318 -0.557928 0.394106 -0.701178" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0707803 0.0236346 0.001" pos="0.0161073 -0.254528 0.794223" quat="0.225803 0.112468 -0.0801945 0.96433" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110177 0.0470186 0.001" pos="0.175495 -0.308063 0.766479" quat="0.639341 -0.47134 -0.407853 -0.450264" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0905975 0.0312233 0.001" pos="0.386788 -0.790928 0.640665" quat="0.79036 0.299402 0.129399 -0.5186" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0628599 0.021496 0.001" pos="-0.305985 -0.424557 0.520497" quat="0.486536 0.0709436 -0.130849 0.860888" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0905785 0.0400383 0.001" pos="0.357395 -0.519296 0.834476" quat="0.866483 0.453324 0.117272 0.173064" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0642885 0.0257106 0.001" pos="0.191576 -0.238172 0.698548" quat="0.88398 0.107207 0.116954 0.439782" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.107289 0.0344916 0.001" pos="0.11106 -0.51751 0.792651" quat="0.87433 0.232422 -0.168527 -0.391313" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0546086 0.0167258 0.001" pos="0.166383 -0.337379 0.82348" quat="0.865253 -0.038852 -0.364808 -0.341676" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.113061 0.0346596 0.001" pos="0.229646 -0.83503 0.814952" quat="0.498601 0.0911771 -0.450932 -0.734673" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120425 0.0466549 0.001" pos="0.439894 -0.698657 0.600825" quat="0.887924 0.246167 0.385931 -0.0452712" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0971095 0.042631 0.001" pos="0.0541481 -0.443731 0.889461" quat="0.53249 -0.353151 -0.516047 0.570468" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0485488 0.0164283 0.001" pos="0.241638 -0.635619 0.782204" quat="0.658334 -0.295114 0.0718149 -0.688729" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0780192 0.02346 0.001" pos="-0.288788 -0.573342 0.533495" quat="0.262297 0.081646 -0.0886657 -0.95743" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105317 0.0330768 0.001" pos="0.208713 -0.737522 0.851431" quat="0.142105 -0.392319 0.16942 -0.892854" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0508138 0.0187681 0.001" pos="-0.290083 -0.457005 0.463548" quat="0.0553204 0.403048 0.00761066 -0.913474" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11532 0.04236 0.001" pos="0.194416 -0.301652 0.773952" quat="0.918027 -0.0687357 0.0687628 0.384413" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.119289 0.05 0.001" pos="-0.0578 -0.470819 0.853669" quat="0.196547 -0.0531774 0.137461 0.969353" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0985825 0.035063 0.001" pos="-0.337148 -0.576494 0.495218" quat="0.429313 -0.0384821 0.139943 -0.891418" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0988361 0.0392136 0.001" pos="0.236375 -0.217344 0.716989" quat="0.836161 0.380064 0.235626 0.317594" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.04955 0.0157914 0.001" pos="-0.225267 -0.64104 0.559741" quat="0.718723 0.183121 -0.136261 -0.656763" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0893775 0.0373281 0.001" pos="-0.0340321 -0.525805 0.854226" quat="-0.00413491 0.031517 -0.356116 -0.933901" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0678218 0.0281101 0.001" pos="0.172972 -0.478002 0.865736" quat="0.66317 0.131916 -0.150944 0.721124" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.09169 0.0371423 0.001" pos="0.0966668 -0.347324 0.854589" quat="0.656294 -0.331762 -0.427086 -0.526127" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.11043 0.0431163 0.001" pos="0.286288 -0.284195 0.618239" quat="0.9494 -0.216169 0.222744 -0.0479063" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111208 0.0399567 0.001" pos="0.350736 -0.787355 0.733012" quat="0.841089 0.323261 -0.116572 -0.417711" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.102463 0.0387687 0.001" pos="0.334861 -0.645954 0.810953" quat="0.929617 -0.0331443 -0.0645326 -0.361316" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0729022 0.0302763 0.001" pos="0.275119 -0.652691 0.766203" quat="0.804026 -0.278678 0.0564975 -0.522197" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.122911 0.0471816 0.001" pos="0.372743 -0.664557 0.65739" quat="0.992456 -0.0164792 0.0579043 0.106804" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0963897 0.0373925 0.001" pos="0.193037 -0.372156 0.739785" quat="0.769941 0.613457 0.175576 -0.00583434" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.112319 0.0481651 0.001" pos="0.287225 -0.684723 0.786892" quat="0.832305 0.0225518 -0.176953 -0.524832" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105554 0.0447234 0.001" pos="-0.0314789 -0.340328 0.859236" quat="0.46833 0.130616 -0.18909 0.853142" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.09417 0.0371173 0.001" pos="-0.0531568 -0.498174 0.821084" quat="0.32886 -0.0383675 -0.0301694 -0.943117" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.043789 0.015 0.001" pos="0.0407571 -0.467331 0.866151" quat="0.527991 -0.109656 -0.0359053 0.841375" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109569 0.0377872 0.001" pos="-0.0209913 -0.26601 0.805394" quat="0.105531 0.225847 0.22201 0.942639" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102987 0.0440683 0.001" pos="0.0240797 -0.273693 0.795597" quat="0.364812 0.2043 -0.278737 0.864569" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110004 0.0345755 0.001" pos="0.372159 -0.609774 0.825322" quat="0.892495 0.411073 -0.0987123 -0.15725" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0959394 0.0398709 0.001" pos="-0.306388 -0.59654 0.602229" quat="0.135906 -0.435763 0.269404 -0.847975" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.124275 0.0496039 0.001" pos="0.141969 -0.409534 0.879184" quat="0.844697 0.177902 -0.0168129 0.504534" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0420576 0.0159891 0.001" pos="0.110241 -0.44091 0.812131" quat="0.989589 0.129872 -0.0553851 -0.027921" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0824646 0.0298832 0.001" pos="0.0112449 -0.618384 0.844609" quat="0.329539 -0.118661 0.199214 -0.915225" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.044898 0.0174508 0.001" pos="0.218198 -0.527536 0.836974" quat="0.46635 0.0467488 -0.303841 0.829466" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0921022 0.0331724 0.001" pos="0.0570223 -0.302471 0.841327" quat="0.10926 0.463372 -0.058887 0.877429" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123246 0.0457449 0.001" pos="0.393132 -0.774335 0.748007" quat="0.85953 -0.390426 0.204097 -0.259076" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0458435 0.015 0.001" pos="0.0653529 -0.497018 0.805673" quat="0.739501 0.218871 -0.159289 -0.616329" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115753 0.0432805 0.001" pos="0.250774 -0.634221 0.838414" quat="0.510358 0.3864 -0.159612 0.751501" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0917937 0.0377812 0.001" pos="-0.227113 -0.473692 0.66096" quat="0.694717 0.256128 -0.514217 0.432838" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0443904 0.0196967 0.001" pos="0.0905332 -0.396195 0.829861" quat="0.682236 0.586198 0.0938774 0.426746" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.066258 0.02773 0.001" pos="0.317785 -0.678875 0.605288" quat="0.81863 0.427713 0.371827 -0.0930112" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.049812 0.0209743 0.001" pos="-0.291324 -0.513791 0.524599" quat="0.098048 0.284051 0.200861 -0.932393" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.109769 0.0459001 0.001" pos="0.320363 -0.67699 0.877344" quat="0.813572 0.276158 -0.266314 -0.436937" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0830642 0.0296412 0.001" pos="-0.0252389 -0.572333 0.886905" quat="0.0868213 0.05993 -0.524982 -0.84455" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0682629 0.0291427 0.001" pos="0.0775648 -0.25161 0.820672" quat="0.374649 0.18821 -0.250628 0.872583" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0573933 0.0182024 0.001" pos="0.236394 -0.597091 0.819589" quat="0.90937 -0.251938 0.179811 -0.277923" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0568813 0.0208964 0.001" pos="0.0386023 -0.357923 0.799297" quat="0.72362 -0.106404 -0.394522 0.556242" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0603636 0.0234103 0.001" pos="0.158407 -0.366345 0.76388" quat="0.689301 0.195387 -0.465928 -0.51923" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0418188 0.0181338 0.001" pos="0.235966 -0.655014 0.717449" quat="0.497611 0.458975 -0.0343937 0.735216" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0696703 0.0312832 0.001" pos="0.10579 -0.472204 0.810735" quat="0.642872 -0.396007 0.115801 -0.645356" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0539334 0.0200728 0.001" pos="-0.288373 -0.49116 0.437752" quat="-0.096529 0.544243 -0.175933 -0.814573" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.079145 0.0284506 0.001" pos="-0.236251 -0.664467 0.53195" quat="0.679037 0.0215984 0.202049 -0.705421" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0851046 0.0299873 0.001" pos="0.179632 -0.285462 0.688382" quat="0.930614 -0.122039 0.208146 0.275209" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0400173 0.0161706 0.001" pos="0.219615 -0.597266 0.841273" quat="0.844321 0.294392 -0.135219 -0.426815" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0946124 0.0314139 0.001" pos="0.190761 -0.619002 0.754456" quat="0.413337 0.293933 -0.15589 0.847617" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0556447 0.0172053 0.001" pos="0.041984 -0.501057 0.783547" quat="0.662019 0.0425167 -0.0541192 -0.74632" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0922114 0.0405564 0.001" pos="0.18992 -0.4347 0.75746" quat="0.972666 -0.0852673 0.1144 -0.183204" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0405036 0.0157191 0.001" pos="0.0454249 -0.573435 0.83966" quat="0.404533 0.0393762 -0.428311 -0.807064" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117811 0.046298 0.001" pos="0.419405 -0.717188 0.754633" quat="0.980566 0.130754 0.0953836 -0.110884" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0722999 0.0316008 0.001" pos="0.0182699 -0.352345 0.788002" quat="0.151237 0.449653 0.320315 0.819962" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109468 0.0332369 0.001" pos="-0.297367 -0.391709 0.440701" quat="0.560266 -0.0197979 0.410956 0.718906" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0797386 0.0306927 0.001" pos="0.132051 -0.387148 0.735792" quat="0.682186 0.0948723 -0.431579 -0.582547" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0556084 0.0190238 0.001" pos="-0.295641 -0.47024 0.549696" quat="0.206316 0.345807 -0.12975 0.9061" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.078691 0.0272466 0.001" pos="-0.00898371 -0.558602 0.834352" quat="0.0166948 0.0172194 -0.181774 -0.983048" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0424145 0.0189731 0.001" pos="-0.285795 -0.512591 0.4558" quat="0.428515 0.301116 0.392931 -0.75585" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0486023 0.0165338 0.001" pos="0.379497 -0.664944 0.686428" quat="0.877148 -0.263389 -0.0609874 0.396885" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0905858 0.0336121 0.001" pos="0.204289 -0.214338 0.585043" quat="0.839946 -0.165453 0.321906 0.404342" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0677916 0.0261563 0.001" pos="0.177314 -0.254355 0.751288" quat="0.538731 0.479114 -0.481658 0.498222" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0852943 0.0366745 0.001" pos="0.19511 -0.250622 0.749736" quat="0.717865 -0.379938 -0.52438 -0.255621" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0475276 0.0192922 0.001" pos="0.176116 -0.199635 0.650484" quat="0.679773 -0.192992 0.0315592 0.706871" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108882 0.0428038 0.001" pos="0.186776 -0.484428 0.797493" quat="0.844182 0.349394 -0.156294 -0.375303" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.102127 0.032965 0.001" pos="0.213942 -0.174497 0.598397" quat="0.807477 -0.0954046 0.322478 0.484652" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0815179 0.0364158 0.001" pos="0.301333 -0.497447 0.784629" quat="0.861251 0.244216 0.0927645 0.435891" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0639451 0.0233197 0.001" pos="0.20663 -0.625111 0.854531" quat="0.45026 -0.0816974 -0.360882 -0.812623" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0837567 0.0277624 0.001" pos="0.0188867 -0.520116 0.773597" quat="0.652088 0.0312861 -0.0630288 -0.754871" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0644466 0.0256596 0.001" pos="-0.27385 -0.420283 0.48904" quat="0.526846 -0.106687 -0.0168463 0.84307" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.118694 0.05 0.001" pos="0.109347 -0.178899 0.731862" quat="0.638794 -0.195334 -0.0302722 0.743553" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124461 0.0385302 0.001" pos="0.0607453 -0.257297 0.825417" quat="0.160856 0.353457 -0.004554 0.921506" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0909664 0.0324624 0.001" pos="-0.0648413 -0.399034 0.829863" quat="0.174445 0.102394 -0.254163 0.945773" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0994959 0.0427866 0.001" pos="-0.322802 -0.511368 0.589725" quat="0.306907 0.122667 0.00795237 0.943768" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.112762 0.0447733 0.001" pos="-0.257107 -0.686161 0.503507" quat="0.312701 0.542675 -0.419721 -0.656929" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101799 0.0447636 0.001" pos="0.161612 -0.542287 0.90828" quat="0.247899 0.115627 -0.595657 0.755228" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0945429 0.0369235 0.001" pos="0.18462 -0.498488 0.868754" quat="0.359829 0.227575 0.0352001 0.904154" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0480852 0.01945 0.001" pos="0.206779 -0.530863 0.817687" quat="0.174043 0.393382 0.537375 0.725388" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.110399 0.0356916 0.001" pos="0.0706077 -0.486515 0.873204" quat="0.560403 -0.231139 -0.225558 -0.762658" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0436339 0.0174247 0.001" pos="0.202909 -0.27071 0.621521" quat="0.970758 -0.0429753 0.234267 -0.0300177" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.120356 0.043673 0.001" pos="0.396167 -0.564209 0.853113" quat="0.913281 0.40678 0.00952903 0.0189035" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0901562 0.0300576 0.001" pos="-5.95338e-05 -0.265067 0.818692" quat="0.236335 0.10637 -0.582338 0.770528" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.117045 0.0396698 0.001" pos="0.0202911 -0.322857 0.861875" quat="0.237034 0.41269 0.160023 0.864809" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.06658 -0.302118 0.3" quat="0.921569 0 0 -0.388215" material="board"/>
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
    <body name="avocado" pos="0.04342 -0.342118 0.590166" quat="0.999633 0.011036 0.0247518 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176922 0.0176922 0.0178663" pos="0 0 -0.0065452" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0116002 0.0116002 0.0158041" pos="0 0 0.00860738" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0224115 -0.000457144 -0.000481769 0.0400783" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000457144 -0.000481769 0.0400783 -0.00182858 -0.00192708 0.057745" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00182858 -0.00192708 0.057745 -0.00411429 -0.00433593 0.0754117" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0107729 -0.085148 0.628241" xyaxes="-0.997849 -0.0655517 0 0.0116759 -0.177734 0.984009" fovy="69.4"/>
  </worldbody>
</mujoco>
