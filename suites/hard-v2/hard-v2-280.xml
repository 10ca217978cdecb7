<mujoco model="hard-v2-280">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.329698" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.329698 -0.0768214 -0.443498 0.497065" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0768214 -0.443498 0.497065 -0.172056 -0.432895 0.588751" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.172056 -0.432895 0.588751 -0.218082 -0.445934 0.682783" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.172056 -0.432895 0.588751 -0.267374 -0.452621 0.625579" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.172056 -0.432895 0.588751 -0.23012 -0.377697 0.631453" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0768214 -0.443498 0.497065 -0.116992 -0.415574 0.623281" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.116992 -0.415574 0.623281 -0.108199 -0.379688 0.705276" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.116992 -0.415574 0.623281 -0.130803 -0.432888 0.714268" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0768214 -0.443498 0.497065 -0.108146 -0.394087 0.63298" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.108146 -0.394087 0.63298 -0.173613 -0.355571 0.694576" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.108146 -0.394087 0.63298 -0.167762 -0.334248 0.684069" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.108146 -0.394087 0.63298 -0.118248 -0.37638 0.742405" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.329698 -0.0449521 -0.581884 0.546535" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0449521 -0.581884 0.546535 -0.11138 -0.70473 0.634602" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.11138 -0.70473 0.634602 -0.143014 -0.798111 0.65474" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.11138 -0.70473 0.634602 -0.115198 -0.799391 0.68349" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.11138 -0.70473 0.634602 -0.150963 -0.794039 0.662422" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0449521 -0.581884 0.546535 -0.105055 -0.709649 0.653284" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.105055 -0.709649 0.653284 -0.191673 -0.778552 0.721103" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.105055 -0.709649 0.653284 -0.185648 -0.761962 0.732312" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.105055 -0.709649 0.653284 -0.160053 -0.813647 0.686229" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0449521 -0.581884 0.546535 -0.121498 -0.559919 0.702608" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.121498 -0.559919 0.702608 -0.157112 -0.597354 0.80969" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.121498 -0.559919 0.702608 -0.203316 -0.578958 0.7705" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.329698 0.100134 -0.572587 0.557569" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.100134 -0.572587 0.557569 0.20072 -0.687489 0.643038" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.20072 -0.687489 0.643038 0.280071 -0.752639 0.67399" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.20072 -0.687489 0.643038 0.225009 -0.779196 0.708851" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.20072 -0.687489 0.643038 0.30062 -0.731371 0.680128" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.100134 -0.572587 0.557569 0.113961 -0.60888 0.754939" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.113961 -0.60888 0.754939 0.105662 -0.579457 0.907671" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.113961 -0.60888 0.754939 0.068908 -0.634839 0.878113" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.113961 -0.60888 0.754939 0.130278 -0.699736 0.870147" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.100134 -0.572587 0.557569 0.10673 -0.627673 0.742482" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.10673 -0.627673 0.742482 0.0893544 -0.69486 0.869395" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.10673 -0.627673 0.742482 0.156133 -0.694574 0.838113" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.10673 -0.627673 0.742482 0.11723 -0.699305 0.840153" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.329698 0.0329491 -0.449559 0.487288" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0329491 -0.449559 0.487288 0.0767666 -0.336655 0.536451" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.0767666 -0.336655 0.536451 0.114159 -0.293089 0.603331" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.0767666 -0.336655 0.536451 0.125922 -0.260284 0.526821" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.0329491 -0.449559 0.487288 0.0266662 -0.358353 0.536116" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0266662 -0.358353 0.536116 0.0583522 -0.298353 0.55811" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.0266662 -0.358353 0.536116 0.0413424 -0.279155 0.545102" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.0266662 -0.358353 0.536116 0.0389998 -0.320042 0.585577" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="-0.108592 -0.381294 0.701609 -0.0312314 -0.339223 0.6749" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0822228 0.0277836 0.001" pos="0.0904122 -0.747693 0.752181" quat="0.621832 -0.079517 0.353871 -0.694102" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0813705 0.0293778 0.001" pos="-0.178551 -0.279422 0.611494" quat="0.547297 -0.239192 0.213456 0.773104" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.106772 0.0341433 0.001" pos="0.268855 -0.827255 0.588733" quat="0.740338 0.0684001 0.369263 -0.557553" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.12108 0.0402562 0.001" pos="-0.0542389 -0.875803 0.701217" quat="0.889309 -0.114022 -0.154805 -0.414927" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0848852 0.0281394 0.001" pos="-0.240286 -0.785469 0.687448" quat="0.0280874 -0.147774 -0.0164007 -0.988486" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0644211 0.0209673 0.001" pos="-0.126526 -0.272898 0.680933" quat="0.824803 0.0531244 -0.0192912 0.562589" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0666206 0.0215965 0.001" pos="0.0516071 -0.235149 0.61236" quat="0.639634 0.3934 -0.27617 0.599863" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.107579 0.0360698 0.001" pos="-0.0577707 -0.234156 0.537613" quat="0.349665 0.0106366 0.0691062 0.934262" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0531192 0.0161347 0.001" pos="-0.173987 -0.761827 0.677292" quat="0.138009 -0.180563 0.040772 -0.972979" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.116656 0.05 0.001" pos="0.117936 -0.847606 0.743332" quat="0.291012 -0.0931479 -0.148968 -0.940449" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0422794 0.0166587 0.001" pos="-0.156147 -0.790649 0.767375" quat="0.757192 -0.364583 -0.235593 -0.488093" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0589991 0.0244017 0.001" pos="-0.145273 -0.843839 0.607984" quat="0.718058 0.151128 0.396082 -0.551971" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0470706 0.0186996 0.001" pos="0.0526044 -0.605996 0.925928" quat="0.26458 -0.0510007 -0.385785 -0.882364" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0681729 0.0298527 0.001" pos="0.116297 -0.754079 0.778869" quat="0.712591 0.0805434 0.181484 -0.672897" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124578 0.0477339 0.001" pos="0.238355 -0.757844 0.773008" quat="0.754665 0.0276053 -0.595232 -0.274623" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0715034 0.0259241 0.001" pos="-0.0797981 -0.307418 0.67315" quat="0.807015 -0.152464 0.00262811 0.570504" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0769629 0.0280636 0.001" pos="0.124523 -0.264829 0.544628" quat="0.969864 -0.170182 -0.0381472 0.170136" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.107593 0.0471016 0.001" pos="0.222353 -0.713439 0.781048" quat="0.88107 0.418581 -0.0662873 -0.21003" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0982103 0.0332347 0.001" pos="0.16209 -0.792074 0.787365" quat="0.711417 -0.21515 0.405086 -0.532449" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0809911 0.0347761 0.001" pos="0.0899685 -0.710764 0.788299" quat="0.656348 -0.0695563 0.0669977 -0.748252" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.063279 0.0276561 0.001" pos="-0.117429 -0.836405 0.613048" quat="0.812112 -0.0847924 0.391535 -0.424245" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.11392 0.0456056 0.001" pos="0.126001 -0.455497 0.89815" quat="0.758463 0.00637521 -0.0326429 0.650866" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0768807 0.031523 0.001" pos="-0.241051 -0.545955 0.694118" quat="0.0785352 -0.269975 -0.206798 0.937113" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0691031 0.0247111 0.001" pos="-0.315915 -0.386594 0.644486" quat="0.415205 0.197544 0.146019 0.875934" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0795861 0.0341213 0.001" pos="-0.0528036 -0.481372 0.700162" quat="0.915181 -0.208266 -0.0674709 -0.338403" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0966915 0.0358615 0.001" pos="0.121245 -0.626841 0.916535" quat="0.698355 0.197554 -0.462034 0.509702" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0498845 0.0211604 0.001" pos="-0.135661 -0.865958 0.656587" quat="0.829117 0.023039 0.261787 -0.493459" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0539935 0.0191015 0.001" pos="0.0791417 -0.355176 0.625555" quat="0.86615 0.225973 -0.420851 -0.146985" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0959547 0.0351446 0.001" pos="-0.287617 -0.53106 0.667764" quat="0.426805 0.0659839 0.0185318 -0.901743" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.093096 0.0325949 0.001" pos="0.0687679 -0.740206 0.863822" quat="0.212134 -0.318275 0.293786 -0.876008" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0871431 0.0377234 0.001" pos="0.257119 -0.7484 0.568626" quat="0.835001 0.0350129 0.459915 -0.300043" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105671 0.0411911 0.001" pos="-0.0293237 -0.708582 0.880309" quat="0.0782585 -0.028193 -0.369214 -0.925614" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.08618 0.0372536 0.001" pos="-0.0940678 -0.842017 0.587909" quat="0.81097 -0.202126 0.451193 -0.312885" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0432188 0.0192347 0.001" pos="-0.134569 -0.640425 0.767552" quat="0.753078 -0.0904179 0.0857634 -0.646021" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0507049 0.0216864 0.001" pos="-0.157113 -0.662474 0.803733" quat="0.649443 -0.274327 0.322808 -0.631477" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124913 0.0482273 0.001" pos="-0.235709 -0.86611 0.65897" quat="0.263199 0.00782627 0.30572 -0.914986" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.083005 0.0264239 0.001" pos="0.208543 -0.746954 0.779298" quat="0.900805 -0.00348502 0.239793 -0.36199" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.109434 0.0362548 0.001" pos="-0.0407833 -0.850886 0.608793" quat="0.885132 -0.103573 0.308243 -0.332866" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0622531 0.0276347 0.001" pos="-0.0461964 -0.811057 0.695491" quat="0.963504 0.116826 -0.163281 -0.177064" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0681414 0.0244241 0.001" pos="-0.256736 -0.51527 0.768891" quat="0.382866 -0.179315 -0.363507 0.830134" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0550491 0.0207273 0.001" pos="-0.111815 -0.573793 0.857648" quat="0.86683 0.268192 -0.305624 0.288571" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0637263 0.0248806 0.001" pos="-0.24084 -0.513927 0.656754" quat="0.483211 -0.229887 0.403081 -0.742418" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105183 0.0431768 0.001" pos="-0.000611118 -0.714271 0.773805" quat="0.266552 0.0857407 -0.111214 -0.953535" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0788469 0.0289474 0.001" pos="0.0990096 -0.631268 0.936391" quat="0.683599 0.286657 -0.289099 0.605757" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0496282 0.0152914 0.001" pos="0.0884132 -0.632643 0.861939" quat="0.30241 0.387589 -0.252885 0.83329" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0633143 0.0245389 0.001" pos="0.275968 -0.748425 0.595612" quat="0.855888 0.0641247 0.445837 -0.254114" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.112646 0.0391389 0.001" pos="-0.0597968 -0.88728 0.60933" quat="0.840384 -0.103757 0.390295 -0.361469" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0988694 0.0383685 0.001" pos="0.213639 -0.663456 0.93871" quat="0.908483 0.201736 -0.278705 0.237243" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0638832 0.0266266 0.001" pos="0.194942 -0.706084 0.824094" quat="0.970967 0.0135336 0.0567948 -0.231978" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118049 0.05 0.001" pos="0.367757 -0.669846 0.770864" quat="0.669416 0.576408 -0.139764 0.447328" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0767508 0.0266666 0.001" pos="0.0102659 -0.729369 0.847954" quat="0.228968 -0.0742602 0.438265 -0.866016" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0441654 0.015 0.001" pos="-0.281731 -0.509591 0.628337" quat="0.610151 -0.00923389 -0.0302133 -0.791655" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0865199 0.0302722 0.001" pos="-0.0083128 -0.233372 0.605808" quat="0.419051 0.312074 -0.10939 0.8456" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0585892 0.0211711 0.001" pos="0.198797 -0.725122 0.790227" quat="0.894626 0.223873 0.142636 -0.359416" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0453579 0.015 0.001" pos="-0.163206 -0.852051 0.639771" quat="0.638929 0.256222 0.346876 -0.637022" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0591933 0.0238434 0.001" pos="-0.231198 -0.516542 0.676255" quat="0.567894 -0.239248 0.273915 -0.738395" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0933913 0.0357884 0.001" pos="0.222225 -0.275972 0.50122" quat="0.991635 0.0209821 0.126615 -0.0137092" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0789969 0.0269304 0.001" pos="-0.244109 -0.41357 0.693464" quat="0.304351 0.0257021 -0.157913 -0.939028" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0741762 0.0259597 0.001" pos="-0.266977 -0.749393 0.698673" quat="0.0687575 -0.189588 -0.00509555 0.97944" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0418178 0.0187898 0.001" pos="-0.16974 -0.393673 0.722536" quat="0.0962223 -0.111569 0.122124 -0.981519" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.104419 0.0373496 0.001" pos="0.00970905 -0.737852 0.866082" quat="0.448589 -0.225624 0.475572 -0.722283" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0695874 0.0226146 0.001" pos="0.142234 -0.300525 0.563376" quat="0.996983 -0.0697778 -0.0326597 -0.00943735" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0955167 0.0369579 0.001" pos="0.191154 -0.65462 0.906103" quat="0.902604 0.148154 -0.310789 0.258391" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0904492 0.0325421 0.001" pos="-0.25954 -0.821386 0.652701" quat="0.24991 0.340216 0.0670859 -0.904045" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0596431 0.0263636 0.001" pos="0.269298 -0.692674 0.724633" quat="0.815459 0.191075 -0.502668 0.214107" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0703218 0.0230656 0.001" pos="-0.24408 -0.375123 0.655961" quat="0.116205 0.177232 0.128618 -0.968784" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0974741 0.0349819 0.001" pos="-0.275162 -0.63481 0.707894" quat="0.271258 0.284188 -0.0175857 -0.919428" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110996 0.0434992 0.001" pos="0.228551 -0.664382 0.940627" quat="0.876478 0.348958 -0.220437 0.247834" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0961662 0.039824 0.001" pos="0.00285589 -0.213905 0.521044" quat="0.400548 -0.330673 -0.283026 0.806296" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0585027 0.0214034 0.001" pos="0.151116 -0.733046 0.880796" quat="0.955812 -0.080967 -0.0577061 -0.276655" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0526083 0.016311 0.001" pos="-0.169386 -0.801193 0.714049" quat="0.0903442 -0.295526 0.0696988 -0.948496" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0834751 0.0369023 0.001" pos="0.101336 -0.262692 0.541045" quat="0.906636 -0.0917898 0.149018 0.383899" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0989875 0.0349534 0.001" pos="0.130389 -0.72598 0.869104" quat="0.836507 0.0869365 -0.208524 -0.499216" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0877286 0.038474 0.001" pos="0.283211 -0.80909 0.727714" quat="0.683111 -0.217839 -0.177831 -0.674004" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0499024 0.0157267 0.001" pos="0.301317 -0.761987 0.7346" quat="0.772669 -0.258193 -0.51559 -0.265493" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110107 0.0370527 0.001" pos="-0.167052 -0.232347 0.684555" quat="0.700214 -0.15826 -0.112681 0.686991" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0457379 0.0179835 0.001" pos="-0.192287 -0.409975 0.676743" quat="0.336342 -0.0521216 -0.0627529 -0.9382" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0464604 0.0185007 0.001" pos="-0.17994 -0.399309 0.715023" quat="0.253583 0.139889 0.0764116 0.95409" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0788454 0.0258561 0.001" pos="-0.142491 -0.842763 0.751274" quat="0.760738 -0.315714 -0.0635179 -0.563532" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105237 0.0380565 0.001" pos="0.144513 -0.807729 0.795917" quat="0.514041 0.590945 -0.280189 -0.555013" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124298 0.0424867 0.001" pos="-0.235894 -0.310836 0.727324" quat="0.26272 0.00644107 -0.127485 0.956391" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.103236 0.0400093 0.001" pos="-0.259385 -0.613314 0.677785" quat="0.317008 0.149367 0.495658 -0.794682" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.107222 0.0391617 0.001" pos="-0.284478 -0.561321 0.671114" quat="0.63063 0.0831603 -0.398122 -0.660975" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123086 0.0429061 0.001" pos="-0.142475 -0.30698 0.817053" quat="0.682337 0.354934 -0.496175 0.402801" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0509567 0.0169709 0.001" pos="-0.120467 -0.650194 0.818405" quat="0.858161 0.176928 -0.202401 -0.437368" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100589 0.0404457 0.001" pos="0.13652 -0.239068 0.493188" quat="0.837955 0.457754 0.293459 0.0466223" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0567186 0.0244836 0.001" pos="0.140595 -0.269087 0.464019" quat="0.830635 0.0401255 0.55138 0.0664553" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0480355 0.021327 0.001" pos="-0.172574 -0.802329 0.686255" quat="0.151034 -0.127465 0.174377 -0.964642" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0693125 0.0255562 0.001" pos="0.182605 -0.693313 0.775061" quat="0.914785 0.189615 0.0614256 -0.351343" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0972515 0.0398726 0.001" pos="0.0943251 -0.19544 0.561581" quat="0.674945 0.0167381 0.176223 0.71632" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0466624 0.015 0.001" pos="0.0807146 -0.3517 0.611374" quat="0.875871 -0.301877 -0.227023 -0.300301" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0750231 0.0304485 0.001" pos="-0.181251 -0.333203 0.69698" quat="0.322865 -0.0264809 -0.240792 0.914919" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0525362 0.0171451 0.001" pos="-0.094624 -0.433912 0.764357" quat="0.67747 -0.459221 0.0661956 -0.570762" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116017 0.05 0.001" pos="0.296387 -0.798297 0.780768" quat="0.733178 -0.108787 -0.488757 -0.460143" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0830837 0.0349658 0.001" pos="-0.243553 -0.384002 0.639464" quat="0.0792733 0.197043 -0.049219 -0.975944" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0509539 0.022335 0.001" pos="-0.154303 -0.332612 0.708135" quat="0.367821 0.123249 0.239331 0.890078" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108891 0.0329023 0.001" pos="-0.234486 -0.283658 0.557669" quat="0.647052 -0.151961 0.248572 0.704587" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0752156 0.0322144 0.001" pos="0.0879986 -0.692135 0.886939" quat="0.0533995 -0.417788 0.0301143 -0.906474" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0848368 0.0254698 0.001" pos="0.164566 -0.656108 0.914417" quat="0.871738 0.158397 -0.311897 -0.34308" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0700791 0.0271751 0.001" pos="0.342523 -0.671263 0.704121" quat="0.86783 -0.312956 -0.296429 0.247101" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0769253 0.0285024 0.001" pos="-0.220965 -0.763958 0.633196" quat="0.0450874 0.33327 -0.179947 -0.924401" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.055729 0.0177935 0.001" pos="0.192741 -0.731811 0.861648" quat="0.882944 -0.402459 0.153259 -0.186945" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.118962 0.0415642 0.001" pos="-0.229795 -0.654719 0.701938" quat="0.346561 0.0931888 0.0427828 -0.932406" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0749514 0.0262417 0.001" pos="0.100825 -0.769145 0.791079" quat="0.647727 0.0152092 0.246678 -0.720672" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0902366 0.0355806 0.001" pos="-0.170341 -0.866018 0.73589" quat="0.751803 -0.0867119 0.0525346 -0.651547" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.094576 0.0310138 0.001" pos="0.228266 -0.682042 0.913689" quat="0.96517 0.130274 -0.20222 0.102868" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0989295 0.0372645 0.001" pos="-0.229642 -0.839803 0.666901" quat="0.276584 0.438571 -0.340703 -0.78427" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.109054 0.0371304 0.001" pos="0.0411459 -0.74321 0.832442" quat="0.527535 0.229433 -0.281392 -0.768041" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0769731 0.0299513 0.001" pos="-0.0844332 -0.510781 0.72981" quat="0.851287 -0.165515 -0.0024427 -0.497904" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0889604 0.0345229 0.001" pos="0.0655074 -0.666151 0.946408" quat="0.546327 -0.0866197 -0.245085 -0.796214" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.118124 0.0416776 0.001" pos="-0.222501 -0.420126 0.744543" quat="0.195076 -0.209739 -0.332462 -0.898568" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0746932 0.0239265 0.001" pos="-0.291028 -0.431659 0.641197" quat="0.204358 -0.146635 0.0766818 -0.964809" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0877698 0.0390063 0.001" pos="-0.190014 -0.304852 0.74141" quat="0.363695 0.124103 0.224566 0.895486" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.116302 0.03798 0.001" pos="0.326405 -0.75647 0.56019" quat="0.887739 -0.0904016 0.443866 -0.0820403" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0863095 0.0330899 0.001" pos="0.191086 -0.25735 0.449306" quat="0.903951 0.0669381 0.422089 -0.0152408" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0865227 0.0364047 0.001" pos="0.301757 -0.820346 0.727474" quat="0.694104 -0.173241 -0.170108 -0.677695" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.106986 0.0351873 0.001" pos="0.372872 -0.749337 0.584845" quat="0.833561 -0.335698 0.431476 0.0794359" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0475914 0.0208312 0.001" pos="0.0312204 -0.680365 0.875569" quat="0.118815 0.0985343 -0.384584 0.910093" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0632351 0.0273183 0.001" pos="-0.151492 -0.446406 0.727865" quat="0.384297 -0.339425 0.267598 -0.81578" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0740033 0.0279248 0.001" pos="-0.0984085 -0.565963 0.866895" quat="0.904376 -0.0698782 -0.390742 0.156659" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.100959 0.0398914 0.001" pos="0.190653 -0.646366 0.939539" quat="0.899458 0.231687 -0.289439 -0.231349" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0450014 0.0174011 0.001" pos="-0.166776 -0.391189 0.734631" quat="0.526323 -0.40837 -0.310318 -0.678175" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.106745 0.0364451 0.001" pos="0.137904 -0.813896 0.786508" quat="0.0474617 -0.374187 0.268427 -0.886385" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0560122 0.0199279 0.001" pos="0.159325 -0.615872 0.9366" quat="0.870184 -0.347314 -0.100473 -0.334751" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0983869 0.0353389 0.001" pos="-0.254353 -0.651775 0.788733" quat="0.243922 0.10818 -0.04803 -0.962545" material="leaf"/>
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
    <body name="avocado" pos="-0.00840126 -0.354493 0.567393" quat="0.995693 -0.0410014 -0.083156 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200553 0.0200553 0.0278354" pos="0 0 -0.00174713" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0185342 0.0185342 0.0272849" pos="0 0 0.0022976" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0275825 -0.000511935 0.000698395 0.055284" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000511935 0.000698395 0.055284 -0.00204774 0.00279358 0.0829855" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00204774 0.00279358 0.0829855 -0.00460741 0.00628555 0.110687" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0305645 -0.0933499 0.58673" xyaxes="-0.97933 0.20227 0 -0.00878129 -0.0425164 0.999057" fovy="69.4"/>
  </worldbody>
</mujoco>
