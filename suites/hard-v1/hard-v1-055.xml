<mujoco model="hard-v1-055">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278823" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278823 -0.04501 -0.57561 0.4922" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.04501 -0.57561 0.4922 -0.066022 -0.639418 0.616728" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.066022 -0.639418 0.616728 -0.0615021 -0.658208 0.727778" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.066022 -0.639418 0.616728 -0.0585557 -0.642094 0.714059" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.066022 -0.639418 0.616728 -0.0782118 -0.719163 0.694329" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.04501 -0.57561 0.4922 -0.178568 -0.59018 0.597356" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.178568 -0.59018 0.597356 -0.224934 -0.583346 0.718579" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.178568 -0.59018 0.597356 -0.23144 -0.594684 0.720895" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.178568 -0.59018 0.597356 -0.286723 -0.583842 0.637195" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.04501 -0.57561 0.4922 -0.0341294 -0.599356 0.65169" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0341294 -0.599356 0.65169 -0.0793724 -0.586448 0.770937" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0341294 -0.599356 0.65169 -0.0161738 -0.561388 0.750608" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0341294 -0.599356 0.65169 0.0229473 -0.631734 0.753203" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.278823 0.0306659 -0.561997 0.432168" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0306659 -0.561997 0.432168 0.109758 -0.515437 0.521689" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.109758 -0.515437 0.521689 0.172553 -0.450992 0.564733" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.109758 -0.515437 0.521689 0.168555 -0.453206 0.560071" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0306659 -0.561997 0.432168 0.0420087 -0.647664 0.522689" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0420087 -0.647664 0.522689 0.0794258 -0.720077 0.557031" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0420087 -0.647664 0.522689 0.0344733 -0.691005 0.609081" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0420087 -0.647664 0.522689 0.0857822 -0.698146 0.597128" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0306659 -0.561997 0.432168 0.129539 -0.592578 0.496424" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.129539 -0.592578 0.496424 0.18022 -0.575211 0.560856" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.129539 -0.592578 0.496424 0.208677 -0.63771 0.520489" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.278823 0.0923328 -0.52747 0.408153" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0923328 -0.52747 0.408153 0.135685 -0.473411 0.498788" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.135685 -0.473411 0.498788 0.186459 -0.4169 0.532346" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.135685 -0.473411 0.498788 0.172694 -0.473312 0.580156" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0923328 -0.52747 0.408153 0.159521 -0.577022 0.473819" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.159521 -0.577022 0.473819 0.226496 -0.564885 0.523888" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.159521 -0.577022 0.473819 0.186172 -0.613091 0.535255" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0923328 -0.52747 0.408153 0.142682 -0.597614 0.479733" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.142682 -0.597614 0.479733 0.155811 -0.615363 0.545406" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.142682 -0.597614 0.479733 0.210415 -0.597198 0.53537" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.278823 0.0190447 -0.453168 0.443001" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0190447 -0.453168 0.443001 0.0596817 -0.376035 0.505125" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0596817 -0.376035 0.505125 0.111169 -0.338298 0.531674" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0596817 -0.376035 0.505125 0.0535522 -0.312002 0.540969" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0596817 -0.376035 0.505125 0.110785 -0.319439 0.530532" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0190447 -0.453168 0.443001 0.0685205 -0.426028 0.551956" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0685205 -0.426028 0.551956 0.128533 -0.41681 0.621144" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0685205 -0.426028 0.551956 0.135688 -0.419419 0.604827" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.0190447 -0.453168 0.443001 0.0760501 -0.351537 0.512592" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0760501 -0.351537 0.512592 0.0763627 -0.260332 0.564026" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0760501 -0.351537 0.512592 0.0924482 -0.262637 0.5282" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0760501 -0.351537 0.512592 0.0791761 -0.256875 0.528666" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.012" fromto="0.01 -0.5 0.278823 -0.0753924 -0.476743 0.558698" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00848528" fromto="-0.0753924 -0.476743 0.558698 -0.131145 -0.352825 0.721865" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.131145 -0.352825 0.721865 -0.139904 -0.320223 0.743344" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.131145 -0.352825 0.721865 -0.133369 -0.319506 0.744224" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="-0.131145 -0.352825 0.721865 -0.156106 -0.326636 0.747779" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00848528" fromto="-0.0753924 -0.476743 0.558698 -0.17449 -0.386148 0.72421" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.006" fromto="-0.17449 -0.386148 0.72421 -0.214188 -0.376737 0.788173" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.006" fromto="-0.17449 -0.386148 0.72421 -0.216367 -0.376194 0.786755" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="-0.0161738 -0.561388 0.750608 0.0499826 -0.397343 0.713546" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0933943 0.033912 0.001" pos="0.0181997 -0.804755 0.539712" quat="0.473198 -0.0811954 0.286039 -0.82926" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.04157 0.0178413 0.001" pos="-0.288768 -0.583366 0.581259" quat="-0.179506 -0.383349 -0.430533 0.797159" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0600312 0.0189116 0.001" pos="-0.020582 -0.724902 0.573896" quat="0.303144 -0.159076 0.565333 -0.750465" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0776765 0.0244249 0.001" pos="0.276956 -0.534639 0.457512" quat="0.902602 0.230258 0.346157 0.111652" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.105445 0.0462306 0.001" pos="0.165293 -0.231492 0.500302" quat="0.887549 -0.286396 0.0746738 0.35307" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0588257 0.0262076 0.001" pos="0.142044 -0.278762 0.483508" quat="0.819609 -0.467584 0.133081 0.303144" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0757318 0.0338076 0.001" pos="-0.312801 -0.632832 0.708344" quat="0.181832 0.136308 -0.311351 -0.922723" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0486228 0.0166352 0.001" pos="-0.118396 -0.650759 0.732156" quat="-0.00280695 -0.176131 0.403573 -0.89783" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111372 0.0350408 0.001" pos="0.200741 -0.326081 0.448412" quat="0.72687 -0.206416 0.274909 0.59454" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0801158 0.0330164 0.001" pos="-0.106329 -0.326192 0.833059" quat="0.799579 -0.0396656 -0.597131 -0.0503469" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0424198 0.0156956 0.001" pos="0.223585 -0.472118 0.580431" quat="0.7716 -0.590775 0.00339287 -0.235814" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124659 0.0396921 0.001" pos="0.172494 -0.424073 0.696601" quat="0.643949 0.315325 -0.548285 0.430447" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0415676 0.0151809 0.001" pos="0.195457 -0.4477 0.51633" quat="0.888343 0.200321 0.403642 0.0882695" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0946288 0.0286106 0.001" pos="0.0457574 -0.66485 0.749452" quat="0.777541 -0.62018 -0.0587054 -0.0857875" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0704463 0.0302151 0.001" pos="0.0345018 -0.228917 0.468312" quat="0.288549 -0.398367 -0.0371104 0.869866" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101062 0.0368498 0.001" pos="0.106002 -0.17645 0.489491" quat="0.42124 -0.671003 -0.170815 0.585776" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0963483 0.0363936 0.001" pos="0.116422 -0.708959 0.651769" quat="0.546992 0.633913 -0.372893 0.399882" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110022 0.0491107 0.001" pos="0.203893 -0.252253 0.50882" quat="0.98391 -0.021647 0.0529478 0.169259" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0952608 0.0342738 0.001" pos="0.175825 -0.739873 0.551161" quat="0.894794 0.33851 0.119333 -0.265544" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.111912 0.0348902 0.001" pos="-0.177957 -0.615801 0.720556" quat="0.0494512 0.216452 0.414744 0.882435" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0881204 0.0278614 0.001" pos="0.117748 -0.610624 0.612364" quat="0.143172 0.384363 -0.29086 0.864389" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0911393 0.02902 0.001" pos="0.264061 -0.457647 0.534999" quat="0.900788 -0.418131 0.0507996 0.105672" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0803921 0.0326067 0.001" pos="0.123849 -0.377205 0.567189" quat="0.562499 0.028624 -0.0693423 0.823387" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.109928 0.0410015 0.001" pos="0.00428234 -0.182774 0.490045" quat="0.364069 -0.120783 0.115474 0.916259" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0710272 0.0287714 0.001" pos="0.148492 -0.601076 0.63652" quat="0.241261 -0.507336 -0.0945239 -0.821869" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.117504 0.0416386 0.001" pos="0.299561 -0.481128 0.541969" quat="0.774665 0.615755 -0.00355191 -0.14397" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0432773 0.0154999 0.001" pos="-0.131928 -0.602183 0.756667" quat="0.131338 0.02372 0.127019 -0.98288" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0854386 0.034354 0.001" pos="-0.14335 -0.620434 0.675578" quat="0.128386 -0.020181 0.456402 -0.880231" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10767 0.03531 0.001" pos="-0.323061 -0.510432 0.708448" quat="0.316258 0.00415564 0.142896 0.93784" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0626676 0.0268402 0.001" pos="-0.164541 -0.632842 0.724844" quat="0.900496 0.0813233 -0.344679 -0.252368" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0917615 0.0364823 0.001" pos="0.215918 -0.426851 0.47419" quat="0.88404 -0.0888208 0.379064 0.258638" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0570349 0.0187142 0.001" pos="0.13472 -0.412165 0.567736" quat="0.59503 0.086636 -0.57757 0.552129" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.10654 0.0467279 0.001" pos="0.00216582 -0.759577 0.657485" quat="0.317259 -0.251478 -0.104876 -0.908354" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.098136 0.0387439 0.001" pos="0.0593028 -0.200078 0.476209" quat="0.620501 -0.199817 0.311527 0.691377" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0523802 0.0193085 0.001" pos="-0.180255 -0.401556 0.84083" quat="0.770336 -0.397976 -0.302878 -0.395553" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0610637 0.0248949 0.001" pos="-0.130744 -0.580972 0.700025" quat="0.0932619 -0.0467504 0.234128 0.966592" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0618668 0.0254895 0.001" pos="0.247514 -0.633301 0.531874" quat="0.791181 -0.319323 0.0573939 -0.518432" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0802673 0.0296842 0.001" pos="-0.162512 -0.761172 0.680026" quat="0.238954 0.0214376 0.22952 -0.943272" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0742644 0.0331495 0.001" pos="0.175433 -0.390157 0.525885" quat="0.91752 0.320606 -0.088438 -0.218056" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0900591 0.030239 0.001" pos="0.191545 -0.472781 0.555843" quat="0.743536 0.146239 0.123345 0.640745" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0771684 0.0306489 0.001" pos="-0.14653 -0.686232 0.747093" quat="0.193302 -0.043691 -0.40934 -0.890599" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0926455 0.0330162 0.001" pos="0.255698 -0.477634 0.513104" quat="0.911657 0.364317 0.150613 -0.116059" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0603867 0.0187079 0.001" pos="0.127672 -0.467235 0.657005" quat="0.682024 -0.197142 -0.407351 -0.574494" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0656883 0.0223211 0.001" pos="0.147662 -0.493342 0.612407" quat="0.800288 -0.200043 -0.0220354 -0.564833" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0669369 0.026063 0.001" pos="0.0700713 -0.25586 0.52774" quat="0.568054 0.0228282 0.000348307 0.822674" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0534838 0.0205522 0.001" pos="-0.0949237 -0.65016 0.784355" quat="0.57056 -0.207383 0.0341037 -0.793908" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0401852 0.0160272 0.001" pos="-0.250609 -0.611106 0.653119" quat="0.199483 0.109846 -0.351485 -0.908074" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.115893 0.0358773 0.001" pos="0.168234 -0.535185 0.660442" quat="0.729057 0.346594 -0.408448 -0.42605" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0853946 0.0262251 0.001" pos="0.135002 -0.45357 0.640525" quat="0.365921 0.571689 -0.208015 0.704275" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101451 0.0437963 0.001" pos="-0.0520178 -0.456107 0.728486" quat="0.59015 0.102882 0.177903 0.780698" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0721956 0.022456 0.001" pos="0.229508 -0.422663 0.505095" quat="0.753587 -0.508625 0.211814 0.358527" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0960233 0.0422582 0.001" pos="0.0922268 -0.573254 0.759219" quat="0.960202 -0.267473 -0.0545726 -0.0590921" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0639835 0.0254682 0.001" pos="0.192421 -0.474313 0.629157" quat="0.79457 0.249564 -0.548526 0.074125" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0945001 0.0304234 0.001" pos="-0.104903 -0.624194 0.73341" quat="0.42315 0.396596 -0.370075 0.725742" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0416769 0.015 0.001" pos="0.0695102 -0.738783 0.609605" quat="0.511674 -0.38822 -0.419977 -0.641166" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0995339 0.0368817 0.001" pos="0.174861 -0.510988 0.636715" quat="0.836553 -0.0790821 -0.527424 -0.125496" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0938596 0.0354833 0.001" pos="0.0939235 -0.241284 0.498256" quat="0.568627 -0.384706 -0.240201 0.686271" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0994111 0.0404851 0.001" pos="-0.232887 -0.485469 0.740922" quat="0.623486 0.277659 0.0788462 0.726604" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113823 0.0366148 0.001" pos="0.219837 -0.512911 0.577016" quat="0.867312 -0.272723 0.232981 -0.345125" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0772656 0.0252206 0.001" pos="0.0947837 -0.681814 0.564716" quat="0.397519 -0.10613 -0.0199547 -0.911217" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0449159 0.0200776 0.001" pos="0.14187 -0.645211 0.559659" quat="0.261425 -0.248908 0.10342 -0.926826" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107731 0.0468424 0.001" pos="0.258871 -0.371758 0.444583" quat="0.843637 -0.292831 0.307967 0.32815" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0795971 0.0242595 0.001" pos="0.157855 -0.360792 0.602931" quat="0.590438 0.0138472 -0.619754 0.516813" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.049292 0.0197244 0.001" pos="0.236778 -0.616447 0.555883" quat="0.779136 0.135722 -0.437563 -0.427862" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0740145 0.0228937 0.001" pos="-0.23346 -0.668012 0.738922" quat="0.536365 -0.389199 0.238887 -0.709768" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0671933 0.0269803 0.001" pos="0.0242193 -0.24642 0.536823" quat="0.332186 0.123125 0.0714705 0.932408" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0971512 0.0382151 0.001" pos="0.087081 -0.701539 0.566091" quat="0.434261 0.0707207 -0.347222 -0.828162" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0899221 0.0343479 0.001" pos="0.259012 -0.441712 0.506256" quat="0.815062 -0.498865 0.223185 0.192342" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0502901 0.0192883 0.001" pos="-0.0961806 -0.773016 0.662082" quat="0.595034 -0.0912584 0.509335 -0.614967" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0720782 0.029399 0.001" pos="0.193914 -0.427914 0.608704" quat="0.775714 0.115789 -0.609937 0.113303" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0478562 0.0174986 0.001" pos="0.184088 -0.434834 0.597911" quat="0.969593 0.0425139 0.183762 -0.155931" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100722 0.032854 0.001" pos="0.154231 -0.256515 0.554257" quat="0.910649 -0.325148 -0.139288 0.213533" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0455276 0.015 0.001" pos="0.212263 -0.50668 0.550518" quat="0.907437 -0.300704 0.143801 -0.255847" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0748596 0.0226338 0.001" pos="0.197182 -0.697807 0.508322" quat="0.748925 -0.0506424 0.235099 -0.617475" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0701473 0.0302578 0.001" pos="0.161081 -0.442979 0.641212" quat="0.272485 0.644899 -0.132013 0.701733" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0615129 0.0211791 0.001" pos="0.109408 -0.387114 0.661318" quat="-0.00459058 0.648509 0.344337 0.678857" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0478 0.0170893 0.001" pos="0.231118 -0.557025 0.495053" quat="0.835695 -0.376449 0.0322919 0.398568" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0906312 0.0328318 0.001" pos="-0.319626 -0.537022 0.713392" quat="0.271927 -0.0929183 -0.190172 0.938753" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0574976 0.0233959 0.001" pos="-0.270441 -0.539945 0.676347" quat="0.568731 0.200667 -0.390322 0.695648" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.120637 0.05 0.001" pos="-0.0777302 -0.614061 0.829477" quat="-0.254897 0.355428 0.577823 0.689071" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112607 0.0483571 0.001" pos="-0.143678 -0.733373 0.679976" quat="0.426132 0.0752659 -0.459502 -0.775632" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113467 0.0485494 0.001" pos="-0.307507 -0.310867 0.737095" quat="0.295616 -0.109819 0.119196 0.941458" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.123036 0.0425614 0.001" pos="-0.0277051 -0.666845 0.838924" quat="0.630186 -0.247178 -0.233896 -0.697898" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0618215 0.0226409 0.001" pos="0.0818634 -0.719719 0.626098" quat="0.73863 -0.118108 -0.628979 -0.211805" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0645965 0.0202326 0.001" pos="0.00567266 -0.226841 0.559723" quat="0.224436 -0.0751058 -0.242128 0.940936" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0571482 0.0215477 0.001" pos="-0.176093 -0.33429 0.824486" quat="0.851098 0.123415 -0.318789 0.398466" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0561085 0.019661 0.001" pos="0.0602569 -0.575606 0.775877" quat="0.872976 0.0159996 -0.174291 0.45528" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106608 0.0459192 0.001" pos="-0.148739 -0.545528 0.792873" quat="0.908489 0.0802253 -0.324842 0.25038" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.107496 0.0395854 0.001" pos="-0.345536 -0.568983 0.702641" quat="0.0440904 -0.0760582 -0.205778 0.974642" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0526358 0.0196361 0.001" pos="0.150187 -0.397953 0.537981" quat="0.611767 -0.189963 1.71821e-05 0.76789" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.103244 0.0443524 0.001" pos="0.212055 -0.349661 0.583567" quat="0.961167 -0.0661927 -0.223108 -0.148323" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.119481 0.05 0.001" pos="0.113365 -0.307424 0.653636" quat="0.785617 0.317263 -0.459003 0.267333" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0764075 0.0285969 0.001" pos="-0.00113493 -0.759096 0.683711" quat="0.888269 0.350141 -0.114381 -0.274401" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0834983 0.0283855 0.001" pos="-0.0830988 -0.550756 0.734571" quat="0.596683 0.150365 -0.0466988 0.786879" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112533 0.0464441 0.001" pos="0.250137 -0.548368 0.513081" quat="0.931389 -0.184807 0.109283 -0.293969" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0667083 0.0250947 0.001" pos="-0.28427 -0.399537 0.753239" quat="0.166026 0.093525 0.270367 -0.943711" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0629191 0.0212993 0.001" pos="0.23306 -0.611611 0.585897" quat="0.661521 -0.323277 -0.306742 -0.603152" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0495926 0.015 0.001" pos="-0.275456 -0.616249 0.7015" quat="0.241345 0.091668 -0.263118 -0.92958" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0639995 0.0225881 0.001" pos="-0.101891 -0.76393 0.637542" quat="0.528908 0.228008 0.108773 -0.810208" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0618014 0.0275073 0.001" pos="-0.0626397 -0.515542 0.740793" quat="0.706744 -0.0431824 -0.165479 0.686487" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0634025 -0.343533 0.3" quat="0.934746 0 0 -0.355317" material="board"/>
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
    <body name="avocado" pos="0.0465975 -0.383533 0.580995" quat="0.999996 -0.00237871 0.00127208 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198756 0.0198756 0.0286752" pos="0 0 -0.00609976" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153983 0.0153983 0.0267534" pos="0 0 0.0080216" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.032775 0.000338658 -0.00160444 0.0660141" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000338658 -0.00160444 0.0660141 0.00135463 -0.00641777 0.0992533" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00135463 -0.00641777 0.0992533 0.00304792 -0.01444 0.132492" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00996701 -0.0915806 0.56131" xyaxes="-0.992221 -0.124491 0 -0.00831003 0.0662326 0.99777" fovy="69.4"/>
  </worldbody>
</mujoco>
