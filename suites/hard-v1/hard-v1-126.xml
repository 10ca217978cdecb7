<mujoco model="hard-v1-126">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.269151" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.269151 -0.0792536 -0.487285 0.401065" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0792536 -0.487285 0.401065 -0.100941 -0.413763 0.492566" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.100941 -0.413763 0.492566 -0.152435 -0.372556 0.54814" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.100941 -0.413763 0.492566 -0.126472 -0.382108 0.573318" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.100941 -0.413763 0.492566 -0.126815 -0.335664 0.521396" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0792536 -0.487285 0.401065 -0.187566 -0.482862 0.415507" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.187566 -0.482862 0.415507 -0.264359 -0.512586 0.439481" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.187566 -0.482862 0.415507 -0.245268 -0.49857 0.451294" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.269151 -0.00273428 -0.632631 0.47387" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.00273428 -0.632631 0.47387 -0.0944383 -0.773232 0.542671" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0944383 -0.773232 0.542671 -0.132201 -0.838203 0.631032" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0944383 -0.773232 0.542671 -0.185926 -0.814623 0.62455" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0944383 -0.773232 0.542671 -0.150078 -0.846847 0.551591" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.00273428 -0.632631 0.47387 -0.0272257 -0.704915 0.651844" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0272257 -0.704915 0.651844 -0.0361656 -0.72154 0.768355" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0272257 -0.704915 0.651844 -0.0665145 -0.80631 0.750915" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0272257 -0.704915 0.651844 -0.0586119 -0.788426 0.726287" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.269151 0.0658908 -0.449554 0.404377" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0658908 -0.449554 0.404377 0.132811 -0.389684 0.428192" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.132811 -0.389684 0.428192 0.187742 -0.357069 0.464189" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.132811 -0.389684 0.428192 0.184254 -0.363925 0.421705" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.132811 -0.389684 0.428192 0.198388 -0.370136 0.446551" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0658908 -0.449554 0.404377 0.157583 -0.409102 0.462589" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.157583 -0.409102 0.462589 0.211096 -0.354956 0.480558" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.157583 -0.409102 0.462589 0.183742 -0.377587 0.521378" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.157583 -0.409102 0.462589 0.215409 -0.362917 0.472195" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0658908 -0.449554 0.404377 0.0603891 -0.416454 0.502595" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0603891 -0.416454 0.502595 0.0580838 -0.358071 0.540818" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0603891 -0.416454 0.502595 0.0455386 -0.403508 0.583146" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="0.01 -0.5 0.269151 0.0210132 -0.352475 0.676616" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0810103 0.0341769 0.001" pos="0.284567 -0.392056 0.419556" quat="0.840462 -0.448596 0.302819 0.0261739" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0473138 0.0163941 0.001" pos="-0.0999781 -0.325913 0.578136" quat="0.834182 -0.129337 -0.127089 0.520828" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0720255 0.0246515 0.001" pos="0.274326 -0.350251 0.420949" quat="0.847621 0.380558 0.348184 -0.12443" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0658334 0.0281928 0.001" pos="0.224567 -0.323448 0.405582" quat="0.719539 -0.281219 0.358564 0.524034" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.12429 0.05 0.001" pos="-0.265782 -0.710535 0.671353" quat="0.235052 0.397615 0.511249 0.72476" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0919557 0.0286569 0.001" pos="-0.0510134 -0.623772 0.809104" quat="0.641463 0.138252 -0.137038 0.742045" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0927447 0.0305454 0.001" pos="0.293729 -0.383132 0.428621" quat="0.96136 0.136613 0.215166 -0.104055" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0785151 0.0299999 0.001" pos="-0.111864 -0.917042 0.513704" quat="0.667485 0.466111 -0.105274 -0.57107" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0929359 0.0392171 0.001" pos="-0.184848 -0.88043 0.548799" quat="0.215173 0.365966 -0.41954 -0.802344" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0647018 0.0258927 0.001" pos="-0.0778395 -0.276178 0.501019" quat="0.89661 0.0577254 0.168671 0.40535" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0820502 0.0355099 0.001" pos="-0.131583 -0.764164 0.799507" quat="0.155258 0.341336 0.0320853 0.926475" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.053836 0.0193015 0.001" pos="-0.25644 -0.57113 0.418006" quat="0.623593 0.16455 -0.0223083 -0.763909" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0830493 0.0315677 0.001" pos="0.249814 -0.313419 0.487753" quat="0.903395 0.144257 0.24149 0.323652" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0845306 0.028746 0.001" pos="0.245378 -0.446382 0.430349" quat="0.868215 -0.320931 0.178217 -0.333833" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.122247 0.05 0.001" pos="-0.264647 -0.800285 0.519233" quat="0.075404 0.255217 0.228897 -0.936368" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0626114 0.0203061 0.001" pos="0.190014 -0.320191 0.471701" quat="0.767262 0.172305 0.308862 0.534999" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.056631 0.0238107 0.001" pos="-0.111515 -0.804732 0.686259" quat="0.238731 0.183833 0.0399596 -0.952689" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0888102 0.0314482 0.001" pos="-0.141524 -0.46681 0.626324" quat="0.617375 -0.179371 -0.278895 -0.713366" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0887106 0.0295047 0.001" pos="-0.234062 -0.570171 0.521782" quat="0.71322 -0.148692 -0.377515 -0.571568" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0695111 0.0307338 0.001" pos="-0.234067 -0.837726 0.553784" quat="0.0484256 0.0272887 0.273253 0.960335" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.114635 0.0482234 0.001" pos="-0.0148649 -0.337633 0.60633" quat="0.941639 0.12981 -0.192035 0.244107" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0839488 0.036623 0.001" pos="-0.319813 -0.473033 0.511253" quat="0.324459 0.338394 -0.227682 0.85345" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0768914 0.0337202 0.001" pos="0.189014 -0.289605 0.45798" quat="0.695971 0.327776 0.146119 0.621961" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0462355 0.0157947 0.001" pos="0.196712 -0.343586 0.365306" quat="0.661464 -0.405199 0.394405 0.49267" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0817833 0.0251853 0.001" pos="0.214078 -0.277053 0.416535" quat="0.400169 -0.689873 -0.293459 0.527087" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.108148 0.0328517 0.001" pos="-0.228828 -0.828736 0.509014" quat="0.0178437 0.339268 -0.404807 -0.848947" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0963608 0.0371349 0.001" pos="-0.236579 -0.858464 0.619789" quat="0.107348 -0.312201 -0.142642 -0.933092" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.097888 0.0393674 0.001" pos="0.0932526 -0.373391 0.578307" quat="0.0273486 0.369828 0.106851 0.92253" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0754059 0.022795 0.001" pos="0.247192 -0.438522 0.45426" quat="0.839131 -0.376108 0.0948515 -0.38132" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0692219 0.0303724 0.001" pos="0.254452 -0.33102 0.412436" quat="0.51501 -0.701542 0.143375 0.47122" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.101616 0.0315663 0.001" pos="-0.0389174 -0.885266 0.668006" quat="0.541748 0.531664 -0.187005 -0.623596" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0709776 0.024454 0.001" pos="0.25463 -0.408229 0.468349" quat="0.873982 -0.380338 0.0841302 -0.290553" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0719276 0.0286415 0.001" pos="-0.100267 -0.30629 0.548082" quat="0.598673 0.500636 0.414039 0.468536" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0825717 0.0333576 0.001" pos="-0.142998 -0.905968 0.619149" quat="0.696688 -0.108863 -0.416204 -0.574064" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0460315 0.0186201 0.001" pos="-0.140651 -0.893968 0.607714" quat="0.58307 0.301332 -0.0610101 -0.752001" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.116368 0.0464398 0.001" pos="-0.13053 -0.482558 0.657881" quat="0.665335 -0.204658 -0.280455 -0.660901" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0455333 0.0154027 0.001" pos="0.173366 -0.374927 0.510586" quat="0.715459 -0.200392 -0.624983 -0.239496" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0879815 0.0387072 0.001" pos="0.133944 -0.289661 0.523425" quat="0.492612 0.169959 0.204848 0.828543" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0812025 0.0307711 0.001" pos="0.252692 -0.329985 0.47927" quat="0.939286 0.0215643 0.18136 0.29049" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0607221 0.0203034 0.001" pos="-0.171256 -0.891927 0.596425" quat="0.420977 0.239831 0.00344122 -0.874785" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122154 0.05 0.001" pos="-0.0798934 -0.851092 0.779095" quat="0.575181 -0.0987648 0.0708395 -0.808946" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.115229 0.0397105 0.001" pos="-0.245599 -0.793723 0.570619" quat="0.0207735 0.0999893 0.2127 0.971766" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0546782 0.0174926 0.001" pos="0.157337 -0.312203 0.496448" quat="0.385668 0.486829 0.184667 0.76168" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0980158 0.0401019 0.001" pos="0.207425 -0.263251 0.419513" quat="0.662455 -0.160724 0.179764 0.709229" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117368 0.046199 0.001" pos="-0.198931 -0.888618 0.435877" quat="0.410627 0.383212 0.377275 -0.736341" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0764209 0.0280348 0.001" pos="-0.0728609 -0.701696 0.759034" quat="0.16743 0.534175 0.0786116 0.824891" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0649634 0.0285781 0.001" pos="-0.0844507 -0.290195 0.478671" quat="0.789158 -0.335235 0.0806103 0.50828" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123726 0.0489361 0.001" pos="-0.120644 -0.237906 0.548705" quat="0.758612 0.191538 0.146705 0.605226" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0842901 0.0346901 0.001" pos="0.238186 -0.425335 0.385064" quat="0.790065 0.478577 0.116733 -0.364877" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0748502 0.033236 0.001" pos="-0.115616 -0.909242 0.587765" quat="0.782279 -0.115504 -0.184785 -0.583569" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0797633 0.0342147 0.001" pos="0.297293 -0.402345 0.470357" quat="0.968717 0.16655 -0.0271235 -0.181968" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.11822 0.047256 0.001" pos="-0.0380286 -0.715731 0.826128" quat="0.508049 0.52008 -0.325497 0.604528" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0992463 0.032144 0.001" pos="-0.0650263 -0.826723 0.747056" quat="0.601776 -0.0365773 -0.0179227 -0.797626" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0469456 0.0208037 0.001" pos="-0.113667 -0.329749 0.537423" quat="0.773752 0.249926 0.0860657 0.575707" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0621517 0.0213135 0.001" pos="0.129888 -0.327592 0.5327" quat="0.421578 0.0415862 -0.239664 0.873558" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0894184 0.0309135 0.001" pos="-0.245905 -0.592276 0.497359" quat="0.683929 -0.170855 -0.1493 -0.693368" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.113857 0.0411388 0.001" pos="-0.11227 -0.820207 0.754294" quat="0.367377 -0.250097 0.429112 -0.786352" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0512926 0.0197794 0.001" pos="-0.141062 -0.886869 0.595293" quat="0.698689 -0.172025 -0.333284 -0.609231" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0541687 0.0216849 0.001" pos="-0.00115006 -0.777073 0.747416" quat="0.830488 0.214057 -0.214211 -0.467528" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0461602 0.018385 0.001" pos="0.240162 -0.364085 0.420156" quat="0.84731 -0.243732 0.434363 0.184362" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0548938 0.0175369 0.001" pos="-0.28538 -0.544089 0.384424" quat="0.455532 0.271722 0.360016 -0.767493" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121758 0.0464253 0.001" pos="-0.167095 -0.700914 0.762473" quat="0.0826199 0.075011 -0.268212 0.956875" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0450849 0.0191871 0.001" pos="0.173721 -0.333324 0.514563" quat="0.242753 0.599714 0.0565803 0.760403" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0659513 0.0234967 0.001" pos="-0.0762799 -0.894333 0.647627" quat="0.904399 -0.165718 -0.0416933 -0.390975" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0913377 0.0341562 0.001" pos="-0.187994 -0.916766 0.586057" quat="0.379193 0.306391 -0.138829 -0.862012" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0533292 0.021277 0.001" pos="0.247529 -0.415434 0.432333" quat="0.927139 0.00200042 0.111446 -0.357756" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0916987 0.035129 0.001" pos="0.275601 -0.41735 0.469789" quat="0.930014 -0.21632 0.0402576 -0.29438" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100405 0.0409427 0.001" pos="0.00626532 -0.881805 0.706545" quat="0.872409 -0.141376 0.168761 -0.436389" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0674008 0.0237525 0.001" pos="-0.213309 -0.825508 0.546673" quat="0.297537 0.177102 0.456988 -0.819309" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.118987 0.0396449 0.001" pos="-0.22758 -0.303781 0.538936" quat="0.319828 -0.113447 -0.0069872 0.940633" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0728497 0.0298227 0.001" pos="-0.205439 -0.8119 0.507619" quat="0.11024 -0.211513 0.335425 0.911373" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0944174 0.0296005 0.001" pos="0.0261835 -0.852682 0.74958" quat="0.940556 -0.0329812 -0.106338 -0.320873" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0572915 0.0190148 0.001" pos="0.261466 -0.363164 0.416475" quat="0.884739 -0.189179 0.416941 0.0872276" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0654502 0.0271359 0.001" pos="-0.188161 -0.769879 0.687105" quat="0.500157 0.444043 -0.214878 0.711686" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10112 0.0414012 0.001" pos="-0.0835707 -0.873098 0.654987" quat="0.558908 0.259372 0.13451 -0.776051" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0682448 0.0215952 0.001" pos="-0.202355 -0.33035 0.500318" quat="0.0978713 -0.109671 -0.0909939 0.984943" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0837433 0.0365558 0.001" pos="-0.165016 -0.810558 0.756356" quat="0.022115 -0.0270973 -0.0216208 -0.999154" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0870159 0.0363064 0.001" pos="-0.114024 -0.940889 0.567818" quat="0.732894 0.373597 -0.340602 -0.455283" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0878001 0.0377429 0.001" pos="-0.0920035 -0.850719 0.65696" quat="0.344886 0.43882 -0.219725 -0.800132" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115448 0.0483816 0.001" pos="0.195666 -0.239287 0.423205" quat="0.755725 -0.0731037 -0.0647892 0.647563" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0582218 0.0191741 0.001" pos="-0.125032 -0.914017 0.566501" quat="0.799243 0.179543 -0.243993 -0.519079" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102391 0.0412285 0.001" pos="0.259696 -0.30864 0.385083" quat="0.883795 -0.159311 0.328493 0.292608" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0750902 0.0310179 0.001" pos="0.0273397 -0.785929 0.7298" quat="0.897635 -0.290901 -0.156065 -0.292014" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0858697 0.0373858 0.001" pos="0.210192 -0.345443 0.326582" quat="0.713959 -0.35302 0.478907 0.369173" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0907333 0.0275597 0.001" pos="0.040591 -0.790792 0.79054" quat="0.863754 -0.341909 0.0247472 -0.369344" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0908393 0.0284466 0.001" pos="-0.106382 -0.283179 0.553101" quat="0.74186 -0.152539 -0.0948526 0.646049" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.116578 0.0481741 0.001" pos="-0.278327 -0.730389 0.604366" quat="0.309747 0.0615962 0.285565 0.904829" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110852 0.0385887 0.001" pos="-0.105222 -0.898954 0.678858" quat="0.527332 0.241346 0.127307 -0.804653" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0719445 0.027364 0.001" pos="0.196529 -0.321343 0.346903" quat="0.66995 -0.34894 0.355326 0.550592" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0844346 0.0296816 0.001" pos="-0.259543 -0.750539 0.619429" quat="0.33012 0.0406349 0.140745 0.932502" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.120959 0.05 0.001" pos="0.06452 -0.820267 0.719129" quat="0.936747 -0.106554 -0.0891227 -0.321262" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.073112 0.0232572 0.001" pos="-0.129864 -0.294726 0.562516" quat="0.610957 -0.327845 -0.260243 0.671954" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0828197 0.0300848 0.001" pos="0.257546 -0.350762 0.468527" quat="0.960293 -0.102726 0.12732 0.225994" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.044339 0.0192581 0.001" pos="-0.112137 -0.786689 0.709498" quat="0.0976998 0.0285579 0.227051 -0.968549" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0940533 0.0329803 0.001" pos="-0.0961133 -0.758397 0.682565" quat="0.355315 0.670186 -0.0303288 0.650908" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0430301 0.0171242 0.001" pos="-0.271621 -0.555962 0.47734" quat="0.561386 -0.349679 -0.119877 -0.740405" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0827703 0.0327069 0.001" pos="-0.0327833 -0.630748 0.799726" quat="0.709822 0.102872 -0.181147 0.672872" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0988585 0.0424229 0.001" pos="0.166631 -0.271779 0.435197" quat="0.613647 0.147243 0.428593 0.646579" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.119638 0.05 0.001" pos="0.217452 -0.251785 0.548175" quat="0.677682 0.219849 -0.197963 0.673219" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.090409 0.033185 0.001" pos="-0.223282 -0.817479 0.496727" quat="-0.0137714 -0.255557 -0.144842 0.955783" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105104 0.0350701 0.001" pos="-0.21078 -0.928108 0.596613" quat="0.615516 -0.10871 0.30718 -0.717609" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0839187 0.0280673 0.001" pos="0.199948 -0.270368 0.430503" quat="0.648516 -0.151916 0.223436 0.711635" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0855577 0.0264392 0.001" pos="-0.0439781 -0.783557 0.845085" quat="0.77892 0.0443754 -0.602459 0.168397" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.087699 0.0295533 0.001" pos="-0.0586556 -0.28091 0.567874" quat="0.830257 0.362411 -0.10891 0.409231" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0629429 0.0248974 0.001" pos="-0.0937207 -0.824612 0.697437" quat="0.827698 0.248528 -0.443085 0.238382" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0485769 0.0156749 0.001" pos="-0.00725818 -0.817948 0.742289" quat="0.937918 -0.102353 -0.0970274 -0.316889" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0578785 0.0195529 0.001" pos="0.196068 -0.287799 0.45657" quat="0.629353 0.028576 0.294126 0.71874" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.103657 0.0356523 0.001" pos="-0.221642 -0.442745 0.550403" quat="0.129147 -0.162123 0.459868 -0.863458" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.113264 0.0391661 0.001" pos="0.327563 -0.398082 0.52246" quat="0.933394 -0.261311 -0.157434 -0.18896" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.122764 0.0470699 0.001" pos="0.222477 -0.252086 0.47981" quat="0.707806 -0.373623 -0.0989687 0.591288" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0826209 0.0273261 0.001" pos="-0.107959 -0.661517 0.796155" quat="0.363566 -0.0101832 -0.414986 0.833968" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0749829 -0.296049 0.3" quat="0.956689 0 0 -0.291111" material="board"/>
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
    <body name="avocado" pos="0.0350171 -0.336049 0.554563" quat="0.997378 0.0690528 -0.021665 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209186 0.0209186 0.0306298" pos="0 0 -0.00485238" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172448 0.0172448 0.0291009" pos="0 0 0.00638121" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0334821 -0.000962989 6.49184e-05 0.0635355" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000962989 6.49184e-05 0.0635355 -0.00385195 0.000259673 0.0935888" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00385195 0.000259673 0.0935888 -0.0086669 0.000584265 0.123642" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00471416 -0.0400326 0.516703" xyaxes="-0.994801 -0.101837 0 -0.0128534 0.12556 0.992003" fovy="69.4"/>
  </worldbody>
</mujoco>
