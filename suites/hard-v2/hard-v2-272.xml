<mujoco model="hard-v2-272">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250368" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250368 -0.10867 -0.628822 0.497707" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.10867 -0.628822 0.497707 -0.175999 -0.796362 0.659363" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.175999 -0.796362 0.659363 -0.279745 -0.869548 0.759553" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.175999 -0.796362 0.659363 -0.163809 -0.897696 0.774489" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.10867 -0.628822 0.497707 -0.28778 -0.748869 0.590899" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.28778 -0.748869 0.590899 -0.353555 -0.847719 0.669152" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.28778 -0.748869 0.590899 -0.454408 -0.760916 0.628221" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.28778 -0.748869 0.590899 -0.361165 -0.869938 0.626999" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.250368 0.0922187 -0.57322 0.459418" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0922187 -0.57322 0.459418 0.183894 -0.650012 0.560432" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.183894 -0.650012 0.560432 0.228042 -0.718461 0.618134" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.183894 -0.650012 0.560432 0.201071 -0.688479 0.647069" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.183894 -0.650012 0.560432 0.283633 -0.676377 0.589745" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0922187 -0.57322 0.459418 0.104617 -0.603193 0.630015" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.104617 -0.603193 0.630015 0.136486 -0.567004 0.731661" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.104617 -0.603193 0.630015 0.167276 -0.65786 0.731766" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.104617 -0.603193 0.630015 0.178191 -0.626492 0.739972" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0922187 -0.57322 0.459418 0.226445 -0.628269 0.555612" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.226445 -0.628269 0.555612 0.281362 -0.674133 0.6625" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.226445 -0.628269 0.555612 0.329068 -0.659241 0.581901" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.226445 -0.628269 0.555612 0.334041 -0.602174 0.634509" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.250368 0.0393077 -0.394459 0.47118" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0393077 -0.394459 0.47118 0.125136 -0.278296 0.595131" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.125136 -0.278296 0.595131 0.12552 -0.245634 0.617866" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.125136 -0.278296 0.595131 0.152941 -0.248765 0.61445" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0393077 -0.394459 0.47118 -0.0196524 -0.287504 0.596577" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0196524 -0.287504 0.596577 -0.0178557 -0.247522 0.655181" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0196524 -0.287504 0.596577 -0.0673936 -0.247806 0.645378" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0196524 -0.287504 0.596577 -0.0124989 -0.239175 0.619516" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0393077 -0.394459 0.47118 0.131547 -0.31171 0.578888" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.131547 -0.31171 0.578888 0.140902 -0.258536 0.662824" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.131547 -0.31171 0.578888 0.177001 -0.270002 0.680367" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.131547 -0.31171 0.578888 0.227144 -0.26427 0.618532" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.12398 -0.581205 0.691774 0.0156957 -0.333289 0.637458" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0616583 0.0276223 0.001" pos="-0.234527 -0.912269 0.790991" quat="0.120759 -0.170223 0.10336 -0.972501" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0672525 0.0294522 0.001" pos="-0.124089 -0.850276 0.818606" quat="0.855902 -0.147895 -0.478743 0.127922" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0754839 0.0294293 0.001" pos="0.121476 -0.203716 0.694014" quat="0.4697 0.00431254 -0.283402 0.83609" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.054799 0.0243107 0.001" pos="0.182591 -0.568151 0.659442" quat="0.98077 -0.0982924 0.0519045 0.160423" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0896399 0.0300634 0.001" pos="-0.351768 -0.912957 0.698325" quat="0.230586 0.309632 0.00155862 -0.922473" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.122471 0.05 0.001" pos="0.169265 -0.14994 0.524447" quat="0.747034 -0.149317 0.304392 0.571831" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109022 0.0476526 0.001" pos="0.395246 -0.648472 0.632975" quat="0.900535 -0.423868 0.0194636 0.094832" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0597874 0.019467 0.001" pos="0.302456 -0.712602 0.613508" quat="0.997968 0.0395358 0.0324932 0.0379631" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0666967 0.0274506 0.001" pos="0.230562 -0.756018 0.617274" quat="0.800662 -0.234336 0.270801 -0.480306" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.085186 0.0363567 0.001" pos="0.27874 -0.764643 0.606834" quat="0.731462 -0.258751 0.0549399 -0.628484" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.080711 0.0243548 0.001" pos="-0.121955 -0.948959 0.709255" quat="0.778514 0.357884 0.0125806 -0.515439" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0403775 0.0179284 0.001" pos="-0.299475 -0.882613 0.710667" quat="0.270627 0.297382 0.055066 -0.913944" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111154 0.0381117 0.001" pos="0.252066 -0.36261 0.703003" quat="0.843125 -0.347126 -0.0273231 -0.409752" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.094513 0.0402894 0.001" pos="0.249009 -0.649599 0.661659" quat="0.897906 0.37355 0.108741 -0.205914" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0409373 0.015 0.001" pos="0.2028 -0.258365 0.621646" quat="0.516722 -0.796766 -0.14901 0.275607" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0664187 0.0240232 0.001" pos="0.272122 -0.735693 0.62518" quat="0.774689 -0.0327551 -0.323178 -0.542531" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113405 0.0340797 0.001" pos="0.0423633 -0.139807 0.619698" quat="0.777762 0.359966 0.35187 0.376429" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0962048 0.0304973 0.001" pos="-0.335539 -0.937642 0.694259" quat="0.415224 0.243432 0.161284 -0.861578" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0765451 0.0231832 0.001" pos="0.224316 -0.62783 0.658629" quat="0.992207 -0.0426705 0.115876 0.0166329" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0952187 0.0348899 0.001" pos="0.121329 -0.690235 0.808699" quat="0.37868 -0.320868 -0.110729 -0.861037" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0683888 0.0286822 0.001" pos="0.255652 -0.737176 0.612461" quat="0.876553 -0.28746 0.207131 -0.325759" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0459972 0.0203671 0.001" pos="-0.307376 -0.832659 0.799508" quat="0.43902 0.284199 -0.2115 0.825687" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0418454 0.015 0.001" pos="0.19361 -0.629522 0.672261" quat="0.724623 -0.680048 0.061221 0.0933162" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0671322 0.0269879 0.001" pos="-0.453871 -0.692725 0.597155" quat="0.46758 -0.0352654 0.203908 0.859387" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.102108 0.040898 0.001" pos="0.334344 -0.582665 0.704379" quat="0.863062 0.0661379 -0.224845 0.44743" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0764663 0.0333325 0.001" pos="0.245927 -0.612794 0.743977" quat="0.96139 0.0753341 -0.0490499 0.260092" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.091239 0.027666 0.001" pos="-0.0583093 -0.157633 0.619847" quat="0.541946 -0.129265 0.0608602 0.828179" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0967427 0.0395891 0.001" pos="-0.226666 -0.985492 0.745726" quat="0.465003 0.0501675 0.183496 -0.86463" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10107 0.0411165 0.001" pos="0.380146 -0.701409 0.640922" quat="0.835222 0.278726 -0.237332 -0.410353" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0525483 0.0235302 0.001" pos="0.180453 -0.339496 0.674703" quat="0.806437 -0.125294 -0.25647 -0.517865" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0861025 0.0314558 0.001" pos="0.175596 -0.686558 0.682523" quat="-0.0705097 -0.599411 0.14873 -0.783335" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0423853 0.015 0.001" pos="-0.29073 -0.894183 0.710131" quat="0.454353 0.188009 0.258239 -0.831582" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0715195 0.0306949 0.001" pos="0.286479 -0.260179 0.555696" quat="0.916673 0.0510644 0.396344 0.00371251" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0885245 0.0296501 0.001" pos="-0.211952 -0.89931 0.815964" quat="0.82752 -0.129132 -0.422093 -0.346948" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.117942 0.05 0.001" pos="0.401025 -0.559133 0.59022" quat="0.851708 0.354459 0.0947796 0.374124" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.079546 0.0275202 0.001" pos="-0.331566 -0.805145 0.797625" quat="0.328874 0.289392 0.0760045 0.895722" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0694587 0.0286236 0.001" pos="0.0792093 -0.261932 0.638405" quat="0.375453 0.00194139 -0.642497 0.668003" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101507 0.0373107 0.001" pos="-0.0687656 -0.957843 0.749616" quat="0.943534 0.138932 0.052838 -0.296057" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0922762 0.0339242 0.001" pos="-0.428217 -0.764327 0.708319" quat="-0.0389788 -0.531386 0.137185 -0.835039" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.118156 0.0399469 0.001" pos="0.322991 -0.780791 0.522493" quat="0.814358 0.110508 0.229365 -0.521538" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122983 0.0392892 0.001" pos="0.164403 -0.373184 0.763996" quat="0.40747 -0.557386 0.111474 -0.714746" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0829886 0.0293591 0.001" pos="-0.491778 -0.836925 0.675654" quat="0.302708 -0.457523 0.345204 -0.761495" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0887219 0.0290918 0.001" pos="0.386051 -0.585103 0.60865" quat="0.781187 0.477705 0.0572989 0.397822" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0637716 0.0228028 0.001" pos="0.251456 -0.679487 0.673149" quat="0.825386 0.164785 -0.461952 0.279614" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.101802 0.043143 0.001" pos="0.310868 -0.338163 0.642122" quat="0.896786 0.275681 -0.207781 -0.276773" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0727969 0.0283744 0.001" pos="-0.393989 -0.784204 0.594398" quat="0.0922223 0.0864166 0.608659 -0.783302" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0534685 0.0203382 0.001" pos="0.0822574 -0.20762 0.585484" quat="0.424297 -0.0686424 0.328065 0.84121" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119709 0.0388914 0.001" pos="-0.520925 -0.842583 0.544242" quat="0.492854 0.101002 0.485996 -0.714633" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121236 0.0399704 0.001" pos="0.300671 -0.274094 0.512293" quat="0.914776 -0.117714 0.382686 0.0536724" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0758739 0.0287391 0.001" pos="0.201069 -0.505655 0.713681" quat="0.924158 0.0357716 0.121006 0.360569" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.122345 0.0411617 0.001" pos="-0.123138 -0.963792 0.660534" quat="0.81501 0.0740385 0.209384 -0.535197" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0763957 0.0324931 0.001" pos="0.335481 -0.708807 0.646811" quat="0.681534 -0.405396 -0.217837 -0.568957" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0457466 0.0187653 0.001" pos="-0.313181 -0.881082 0.645488" quat="0.794579 0.29491 -0.117617 -0.517531" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0853489 0.0283788 0.001" pos="0.230645 -0.218896 0.651833" quat="0.883323 -0.412417 -0.069296 0.211781" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0495457 0.017103 0.001" pos="0.174558 -0.516479 0.718859" quat="0.809597 0.37347 0.284884 0.352015" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106616 0.034728 0.001" pos="-0.0249559 -0.262382 0.747698" quat="0.77553 0.084358 -0.622656 0.0611297" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0553762 0.0184845 0.001" pos="0.231616 -0.698761 0.705544" quat="0.031192 -0.383179 0.391229 -0.836146" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0673284 0.02992 0.001" pos="-0.352209 -0.862861 0.691251" quat="0.406887 -0.501615 -0.225914 -0.729238" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0789587 0.0279495 0.001" pos="-0.229564 -0.811211 0.803924" quat="0.683594 0.211109 -0.590633 0.373208" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.085165 0.0297362 0.001" pos="0.415056 -0.603261 0.575616" quat="0.800539 -0.513365 0.2633 0.162069" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106434 0.0450181 0.001" pos="0.107572 -0.642099 0.837462" quat="0.221266 -0.400698 -0.301305 -0.836479" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.116418 0.05 0.001" pos="0.136079 -0.775192 0.697813" quat="0.65936 0.0378928 0.0176084 -0.750665" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.113701 0.0388199 0.001" pos="0.286453 -0.755279 0.673677" quat="0.739743 -0.253992 -0.291787 -0.550572" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0603172 0.0246651 0.001" pos="-0.432712 -0.865875 0.650175" quat="-0.0506315 0.149873 0.472826 0.866839" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.119364 0.0382342 0.001" pos="-0.39222 -0.81333 0.727513" quat="0.188354 -0.0708541 0.0551033 0.977991" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0938583 0.0389617 0.001" pos="0.137892 -0.258533 0.723705" quat="0.743631 0.0631022 -0.665568 -0.00703864" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.120122 0.0434193 0.001" pos="0.344957 -0.696162 0.476652" quat="0.881937 -0.081564 0.460663 -0.0576589" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0960016 0.0378911 0.001" pos="0.216881 -0.186218 0.59679" quat="0.929046 0.220009 0.161354 0.249868" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0887114 0.0367356 0.001" pos="0.15904 -0.715412 0.67875" quat="0.206529 -0.471312 -0.0844978 -0.853271" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0517881 0.0177832 0.001" pos="0.228722 -0.708494 0.670805" quat="0.379047 -0.201872 -0.0885002 -0.898743" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0527795 0.021868 0.001" pos="-0.281703 -0.830254 0.672241" quat="0.125423 0.199961 0.467517 -0.851888" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.111729 0.042 0.001" pos="0.17994 -0.747781 0.727395" quat="0.650391 -0.370494 0.29262 -0.595062" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.122318 0.0430167 0.001" pos="0.190376 -0.510329 0.812179" quat="0.507176 0.535856 0.1714 0.652881" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0559385 0.0217426 0.001" pos="0.323382 -0.544356 0.597807" quat="0.810518 0.0761106 0.156498 0.559264" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0519134 0.0173256 0.001" pos="0.238196 -0.672868 0.713613" quat="0.21695 0.361091 -0.447697 0.788742" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0982786 0.0332931 0.001" pos="-0.456234 -0.830427 0.692605" quat="0.461354 -0.294884 -0.188099 -0.815362" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0539637 0.020078 0.001" pos="0.282834 -0.689564 0.646146" quat="0.802195 -0.0982351 -0.538888 -0.237555" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0979264 0.0431788 0.001" pos="0.219857 -0.173622 0.681686" quat="0.488127 0.495884 0.130642 0.706232" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104082 0.0454348 0.001" pos="0.287416 -0.235757 0.651795" quat="0.97838 -0.0798771 0.109887 0.155939" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0623187 0.0225774 0.001" pos="-0.0933056 -0.893954 0.806007" quat="0.971284 -0.111969 -0.209928 0.000711202" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.118578 0.0489087 0.001" pos="-0.0454765 -0.858584 0.789374" quat="0.95533 0.213259 -0.194231 0.0643369" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11057 0.0345441 0.001" pos="0.0786939 -0.672383 0.783882" quat="0.239118 -0.407372 0.0241342 -0.881072" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0703256 0.0212717 0.001" pos="-0.395371 -0.843932 0.557167" quat="0.0331595 0.374928 -0.208445 -0.902707" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0914441 0.033427 0.001" pos="-0.23717 -0.841392 0.811284" quat="0.0698634 0.414013 0.0667466 0.905128" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100376 0.0358316 0.001" pos="0.169496 -0.79892 0.636231" quat="0.558869 0.225456 -0.224847 -0.765689" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.104724 0.0365205 0.001" pos="0.0421478 -0.575672 0.804522" quat="0.0170866 -0.326401 0.0587143 -0.943251" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0846956 0.0283367 0.001" pos="0.252105 -0.771658 0.626673" quat="0.865522 -0.0825654 0.162684 -0.466464" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110134 0.0376835 0.001" pos="0.143584 -0.735219 0.621844" quat="0.649697 0.412752 -0.180677 -0.612279" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.08924 0.0272444 0.001" pos="-0.422808 -0.836365 0.663096" quat="0.334519 -0.434813 0.286257 -0.785552" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.117894 0.049877 0.001" pos="0.0792239 -0.257683 0.768408" quat="-0.111786 0.350589 0.407328 0.835868" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115798 0.0378166 0.001" pos="0.101525 -0.652546 0.842328" quat="0.105109 -0.44448 0.0149255 -0.889475" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0537538 0.0217899 0.001" pos="0.180735 -0.545936 0.677597" quat="0.902292 0.320384 0.180041 0.225408" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0774268 0.0261426 0.001" pos="-0.356501 -0.886834 0.71105" quat="0.162811 0.241391 0.237647 -0.926686" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0659713 0.0213916 0.001" pos="-0.439085 -0.822039 0.585279" quat="0.517557 0.0606435 0.277971 -0.806963" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0870969 0.0389802 0.001" pos="0.141304 -0.769171 0.64444" quat="0.462175 0.0084017 -0.0577807 -0.884864" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0919342 0.0367026 0.001" pos="0.248002 -0.759649 0.60749" quat="0.678972 0.00876643 0.0338014 -0.733334" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113791 0.0352961 0.001" pos="-0.433505 -0.861055 0.565861" quat="0.373257 0.367012 -0.314372 -0.791929" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0452643 0.0158085 0.001" pos="0.0833398 -0.541278 0.722246" quat="0.320167 0.180372 0.0109703 0.929967" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0418999 0.018551 0.001" pos="0.353756 -0.651096 0.645341" quat="0.859361 -0.0495196 -0.140339 -0.489236" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117991 0.0404327 0.001" pos="0.442961 -0.618478 0.559963" quat="0.787322 0.538169 0.206345 -0.218906" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0639226 0.0254298 0.001" pos="-0.0371834 -0.20099 0.560292" quat="0.561715 -0.21277 0.287278 0.746108" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.080674 0.0305646 0.001" pos="-0.0732824 -0.1766 0.628704" quat="0.348994 -0.299414 -0.391218 0.797184" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11317 0.0384857 0.001" pos="-0.232236 -0.97659 0.731747" quat="0.683076 -0.332231 0.288989 -0.58268" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0484457 0.0180892 0.001" pos="0.302492 -0.637989 0.625561" quat="0.880237 0.00891162 -0.359683 0.309407" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0536712 0.0226016 0.001" pos="0.208263 -0.611469 0.761492" quat="0.891848 0.0551499 -0.218426 0.392245" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0984505 0.0333844 0.001" pos="-0.107785 -0.19714 0.602634" quat="0.309966 0.00752831 0.0966552 0.945792" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0523394 0.0190043 0.001" pos="0.135871 -0.644012 0.7884" quat="0.436661 0.294731 -0.589731 0.61211" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.110295 0.0483919 0.001" pos="-0.255107 -0.812858 0.792717" quat="0.106366 0.393826 -0.0356774 0.912313" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0995536 0.0411115 0.001" pos="0.297175 -0.738493 0.619839" quat="0.960762 -0.0929425 0.0834512 -0.247656" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0676385 0.0276992 0.001" pos="0.188805 -0.197136 0.638329" quat="0.764513 -0.455895 -0.100338 0.444536" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0710382 0.0283173 0.001" pos="0.352743 -0.735069 0.548851" quat="0.601128 0.525575 -0.182161 -0.573789" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0920841 0.0313752 0.001" pos="0.375675 -0.624442 0.540211" quat="0.946099 -0.11753 0.301295 -0.0174786" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0716757 0.0300099 0.001" pos="-0.0896709 -0.271976 0.687751" quat="0.1812 -0.235444 -0.330552 -0.895806" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0833849 0.0311992 0.001" pos="-0.0125309 -0.180152 0.676829" quat="0.846084 -0.0754212 -0.296985 0.43618" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.108679 0.0479467 0.001" pos="-0.421472 -0.802791 0.678325" quat="0.00956303 -0.302507 -0.0298359 -0.952632" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.111302 0.0402117 0.001" pos="0.0893148 -0.245227 0.672958" quat="0.937409 -0.199566 -0.284212 0.0257023" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.124348 0.0433773 0.001" pos="-0.194017 -1.02166 0.718466" quat="0.435176 0.449704 -0.287399 -0.725114" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0648654 0.0210134 0.001" pos="0.120327 -0.657323 0.794245" quat="-0.112408 -0.455818 0.230255 -0.852395" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0709583 0.0286734 0.001" pos="0.364576 -0.666808 0.646152" quat="0.986858 -0.136406 0.073306 0.0461581" material="leaf"/>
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
    <body name="avocado" pos="-0.00492602 -0.362381 0.530261" quat="0.99148 -0.0575635 0.116852 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217638 0.0217638 0.0266945" pos="0 0 -0.00636305" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163839 0.0163839 0.0246897" pos="0 0 0.00836784" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0310575 -0.000574637 0.0018207 0.0579245" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000574637 0.0018207 0.0579245 -0.00229855 0.00728279 0.0847915" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00229855 0.00728279 0.0847915 -0.00517174 0.0163863 0.111659" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0073673 -0.0576618 0.561554" xyaxes="-0.99826 -0.0589663 0 0.00687299 -0.116355 0.993184" fovy="69.4"/>
  </worldbody>
</mujoco>
