<mujoco model="hard-v1-135">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306216" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306216 0.10539 -0.49392 0.546114" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.10539 -0.49392 0.546114 0.234623 -0.501605 0.666021" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.234623 -0.501605 0.666021 0.292173 -0.558973 0.774849" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.234623 -0.501605 0.666021 0.314701 -0.557626 0.739463" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.10539 -0.49392 0.546114 0.162409 -0.421139 0.73051" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.162409 -0.421139 0.73051 0.1634 -0.3711 0.848724" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.162409 -0.421139 0.73051 0.252717 -0.355581 0.821321" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.306216 -0.0625496 -0.468801 0.499544" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0625496 -0.468801 0.499544 -0.0526233 -0.402438 0.62624" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0526233 -0.402438 0.62624 -0.0641994 -0.318967 0.6992" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0526233 -0.402438 0.62624 -0.01746 -0.35523 0.716712" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0526233 -0.402438 0.62624 -0.02759 -0.330247 0.692676" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0625496 -0.468801 0.499544 -0.0829715 -0.404276 0.640948" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0829715 -0.404276 0.640948 -0.126793 -0.410849 0.758226" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0829715 -0.404276 0.640948 -0.0617402 -0.327983 0.731523" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0829715 -0.404276 0.640948 -0.127735 -0.40153 0.737345" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.306216 -0.00328524 -0.580919 0.516313" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.00328524 -0.580919 0.516313 -0.0818854 -0.63697 0.632231" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0818854 -0.63697 0.632231 -0.132643 -0.701368 0.672919" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.0818854 -0.63697 0.632231 -0.140353 -0.689084 0.680937" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.00328524 -0.580919 0.516313 0.0212714 -0.622133 0.667527" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0212714 -0.622133 0.667527 0.068068 -0.632181 0.766822" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0212714 -0.622133 0.667527 -0.000812491 -0.65465 0.785203" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0212714 -0.622133 0.667527 0.0624578 -0.64488 0.755668" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.003" fromto="-0.0339438 -0.34857 0.675814 1.35438e-05 -0.352643 0.667445" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.082063 0.0323451 0.001" pos="0.246751 -0.619313 0.731537" quat="0.543422 -0.225296 0.0778887 -0.804902" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0922833 0.0281284 0.001" pos="-0.0415178 -0.437144 0.814012" quat="0.940448 0.0144286 -0.314783 -0.127519" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0561263 0.0231955 0.001" pos="-0.139198 -0.741138 0.637792" quat="0.644519 0.131334 0.226661 -0.718312" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119369 0.0485826 0.001" pos="0.0205363 -0.232249 0.67815" quat="0.800371 0.028174 0.199161 0.564754" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0641932 0.0277832 0.001" pos="0.355665 -0.516526 0.779373" quat="0.960938 -0.0895233 -0.111896 0.236775" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.115179 0.041661 0.001" pos="-0.0931739 -0.283017 0.756461" quat="0.727434 0.230334 -0.0463804 0.644697" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0919073 0.0399437 0.001" pos="0.37521 -0.620198 0.677482" quat="0.88131 -0.0826279 0.3564 -0.299072" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0961653 0.0341306 0.001" pos="0.151154 -0.70568 0.728235" quat="0.806414 -0.50008 0.260069 -0.17883" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0421923 0.015 0.001" pos="-0.0924892 -0.686192 0.704841" quat="0.810285 0.0193022 -0.532576 -0.243777" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11674 0.0353093 0.001" pos="0.154884 -0.719034 0.729877" quat="0.88883 0.270138 -0.0342216 -0.368559" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0613945 0.0264666 0.001" pos="0.322061 -0.387071 0.815334" quat="0.959381 -0.182881 0.0789233 -0.199783" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0892876 0.0372213 0.001" pos="-0.0244719 -0.427311 0.764354" quat="0.941322 -0.0631606 -0.308842 -0.120581" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0726588 0.0232846 0.001" pos="0.336253 -0.621419 0.735777" quat="0.788549 0.38813 -0.00258275 -0.47701" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101703 0.0440863 0.001" pos="0.0825183 -0.604745 0.849896" quat="0.909449 0.17298 -0.250967 0.282835" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118242 0.05 0.001" pos="0.213643 -0.465096 0.926142" quat="0.823273 -0.104476 -0.316881 -0.45923" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0545991 0.0189141 0.001" pos="0.315933 -0.625523 0.724216" quat="0.607844 -0.373329 0.488716 -0.502303" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0417298 0.015 0.001" pos="0.12679 -0.416081 0.845272" quat="0.324398 -0.273262 -0.0941037 -0.900688" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.10828 0.0465866 0.001" pos="0.107761 -0.539455 0.796196" quat="0.810334 -0.191955 -0.333303 0.442065" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0959939 0.0378709 0.001" pos="-0.00332248 -0.39457 0.784269" quat="0.821532 -0.339585 -0.280017 -0.362432" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0933316 0.0342191 0.001" pos="-0.223899 -0.709559 0.616646" quat="0.140475 0.292261 0.100555 -0.940606" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0563234 0.0215121 0.001" pos="0.0117709 -0.679363 0.788922" quat="0.329341 -0.230182 -0.190936 -0.895597" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0686943 0.0260239 0.001" pos="-0.198885 -0.370351 0.712286" quat="0.19441 -0.0814316 0.0227176 0.977271" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0836473 0.0307003 0.001" pos="-0.146449 -0.506447 0.772573" quat="0.631562 -0.0387616 -0.0678028 -0.771382" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104363 0.0339787 0.001" pos="0.0143303 -0.764216 0.749897" quat="0.677319 0.278779 -0.253727 -0.631778" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0897235 0.0381987 0.001" pos="-0.235188 -0.684582 0.636744" quat="0.0796216 -0.202167 0.263818 0.939781" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.10942 0.0328961 0.001" pos="0.0611226 -0.309427 0.7379" quat="0.994829 0.0637111 -0.0208747 0.0762939" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0582872 0.0257932 0.001" pos="0.00329061 -0.642561 0.790475" quat="-0.0375158 -0.372636 0.324839 -0.868456" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0625919 0.0215612 0.001" pos="0.132086 -0.438488 0.861511" quat="0.532302 0.129501 -0.694523 -0.466392" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.105223 0.0370156 0.001" pos="0.247514 -0.670221 0.783962" quat="0.556484 -0.0677781 0.0326734 -0.827445" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.113378 0.0394708 0.001" pos="-0.062163 -0.250454 0.605408" quat="0.635191 0.0791867 0.429073 0.637305" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.074877 0.0261067 0.001" pos="-0.0320162 -0.572483 0.785005" quat="0.483067 0.229137 -0.0447432 0.843884" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.117124 0.0471619 0.001" pos="0.150585 -0.281503 0.818482" quat="0.541389 0.130477 -0.148411 0.81722" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0928697 0.0349205 0.001" pos="-0.0342073 -0.756928 0.777464" quat="0.585834 0.0447915 -0.000635631 -0.809192" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.078534 0.0258298 0.001" pos="0.377381 -0.521527 0.784122" quat="0.976323 -0.0478213 -0.0606716 0.202053" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0768404 0.0302866 0.001" pos="0.0399403 -0.55488 0.798267" quat="0.59118 0.199439 -0.18568 0.759114" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0681982 0.0286608 0.001" pos="0.271066 -0.62619 0.734956" quat="0.66415 0.148978 -0.0594618 -0.730188" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0541966 0.0240144 0.001" pos="0.0654957 -0.616564 0.760145" quat="0.945334 0.039388 -0.274348 0.17183" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0911854 0.031431 0.001" pos="0.216564 -0.568116 0.843622" quat="0.133208 -0.386018 -0.140868 -0.901888" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0695295 0.022235 0.001" pos="0.144628 -0.654475 0.738313" quat="0.973096 -0.19781 0.112695 -0.0354195" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101825 0.0357671 0.001" pos="0.389101 -0.49885 0.800113" quat="0.95449 0.061576 -0.0954944 0.275751" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0933671 0.0308709 0.001" pos="0.0893247 -0.373254 0.72066" quat="0.959619 -0.268012 0.00484237 -0.085308" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0607727 0.0254123 0.001" pos="0.300532 -0.599548 0.675858" quat="0.738287 -0.28967 0.452227 -0.408061" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.106089 0.036641 0.001" pos="0.407892 -0.543882 0.752009" quat="0.986489 -0.143136 0.0572173 0.0554751" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106694 0.0479097 0.001" pos="-0.16029 -0.331205 0.772865" quat="0.153064 -0.285955 -0.303693 -0.895864" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0477031 0.015 0.001" pos="-0.122649 -0.296544 0.69565" quat="0.18395 -0.00912221 0.105438 0.977222" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0843063 0.029541 0.001" pos="-0.0938226 -0.624585 0.802722" quat="0.161759 0.0743961 -0.0948271 0.979442" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0867033 0.0332414 0.001" pos="-0.0463129 -0.406458 0.819782" quat="0.929353 0.174031 -0.315117 0.0819635" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0537757 0.017704 0.001" pos="-0.109816 -0.70672 0.608129" quat="0.632544 0.0318995 0.380225 -0.674018" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105413 0.0409126 0.001" pos="0.0913059 -0.312426 0.750654" quat="0.447381 -0.060094 -0.0420033 0.891333" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102907 0.0379975 0.001" pos="0.179353 -0.65393 0.738453" quat="0.989733 -0.0257125 0.106121 -0.0922307" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.047934 0.0171872 0.001" pos="-0.0850037 -0.353561 0.698368" quat="0.268375 0.195296 -0.192156 0.923532" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0623194 0.0198738 0.001" pos="0.054154 -0.584284 0.80297" quat="0.566925 0.35341 -0.0782653 0.739981" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0683785 0.0228869 0.001" pos="-0.0297067 -0.259768 0.695851" quat="0.811255 0.184289 0.359671 0.422539" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0860464 0.0362215 0.001" pos="-0.138702 -0.328366 0.795062" quat="-0.140716 0.320047 0.400706 0.846879" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0847813 0.0272116 0.001" pos="0.0368045 -0.318658 0.74" quat="0.979489 -0.188847 -0.0568152 0.0413633" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.112153 0.0460474 0.001" pos="-0.0139126 -0.761342 0.713651" quat="0.519473 0.362328 -0.40433 -0.659836" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0545537 0.0237282 0.001" pos="-0.106408 -0.756627 0.647945" quat="0.787821 0.138775 0.0734392 -0.595555" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0553621 0.0195924 0.001" pos="0.113706 -0.432321 0.821348" quat="0.244832 -0.301291 0.0509061 -0.920157" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.123816 0.0468727 0.001" pos="0.221947 -0.269104 0.778566" quat="0.83592 -0.117153 -0.0019549 0.536198" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0476457 0.0174515 0.001" pos="-0.177182 -0.427801 0.726554" quat="0.145894 0.0651283 -0.033938 -0.986571" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0524371 0.0162843 0.001" pos="-0.0559861 -0.436086 0.735263" quat="0.900893 0.214579 -0.344669 -0.153464" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0521657 0.0211602 0.001" pos="-0.0732473 -0.299714 0.631956" quat="0.569811 -0.266782 0.111455 0.769233" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0468118 0.0189947 0.001" pos="0.230891 -0.30098 0.840374" quat="0.555387 -0.122444 -0.431841 0.700047" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0507169 0.0177453 0.001" pos="0.00205474 -0.704709 0.727347" quat="0.49258 0.448105 -0.476486 -0.574046" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0921994 0.0344256 0.001" pos="0.210816 -0.266981 0.864751" quat="0.532165 0.146174 -0.155606 0.81928" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0414459 0.0152131 0.001" pos="0.295973 -0.607633 0.75688" quat="0.387779 -0.433552 0.390143 -0.713757" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0997214 0.0418743 0.001" pos="0.336324 -0.46725 0.785202" quat="0.850637 0.104162 -0.337851 0.389132" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0450598 0.015 0.001" pos="-0.00931959 -0.341744 0.704657" quat="0.731526 0.676132 0.0479021 0.0736258" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0629701 0.0196917 0.001" pos="0.372587 -0.58384 0.694281" quat="0.850015 0.385589 0.208295 -0.292248" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0978215 0.0422453 0.001" pos="-0.0167129 -0.613581 0.833072" quat="0.0235804 0.387172 0.142925 0.910557" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0619231 0.0229717 0.001" pos="-0.120107 -0.339645 0.784783" quat="0.708657 0.189067 -0.0844904 0.674478" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0875973 0.0344251 0.001" pos="0.0591642 -0.730411 0.755184" quat="0.810583 -0.310193 0.10935 -0.484539" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0473951 0.018211 0.001" pos="0.0443602 -0.361131 0.714985" quat="0.982665 -0.180007 0.0148274 -0.0418013" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0521671 0.0228281 0.001" pos="0.194917 -0.414746 0.888887" quat="0.825398 -0.23095 -0.233783 -0.459049" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0935085 0.0394547 0.001" pos="-0.0535438 -0.3631 0.82248" quat="0.826233 0.393532 -0.188704 0.356178" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0844188 0.0292195 0.001" pos="0.386331 -0.576852 0.748417" quat="0.986406 0.0233643 0.132533 -0.0942953" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0664707 0.0215069 0.001" pos="0.224258 -0.374518 0.886688" quat="0.264573 -0.585937 -0.23921 -0.727638" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0695248 0.0233053 0.001" pos="-0.11252 -0.726958 0.751188" quat="0.759601 -0.296055 -0.375146 -0.441161" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103608 0.0398433 0.001" pos="0.0269738 -0.296391 0.619419" quat="0.798897 -0.382714 -0.0222924 0.463462" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.114384 0.0485446 0.001" pos="0.313008 -0.301249 0.727531" quat="0.892013 -0.137035 0.261956 0.341926" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0526258 0.0236567 0.001" pos="0.22668 -0.387743 0.774852" quat="0.981609 0.0977255 -0.0650754 0.15053" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0675785 0.0249314 0.001" pos="0.013633 -0.683719 0.791111" quat="0.45759 -0.1273 -0.353067 -0.80607" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0569441 0.024852 0.001" pos="0.159016 -0.448679 0.840837" quat="0.687445 -0.0121299 -0.464901 -0.557799" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123822 0.05 0.001" pos="0.339154 -0.405603 0.731093" quat="0.978256 -0.0897312 0.179114 -0.0536725" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115313 0.0437172 0.001" pos="-0.203927 -0.312544 0.68941" quat="0.374755 0.0194924 0.154246 0.913995" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0597575 0.0241427 0.001" pos="0.133075 -0.64713 0.738066" quat="0.881147 -0.447904 0.142593 -0.0512777" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0789411 0.0330642 0.001" pos="0.301635 -0.649904 0.75324" quat="0.735785 -0.0947838 0.23711 -0.627228" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123483 0.0380254 0.001" pos="0.0203762 -0.248402 0.599219" quat="0.722654 -0.421731 0.049869 0.545369" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.120532 0.0368101 0.001" pos="-0.184305 -0.756278 0.567062" quat="0.348615 0.374645 0.0930975 -0.854074" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0639896 0.0254831 0.001" pos="0.21969 -0.29564 0.860763" quat="0.490053 0.225359 -0.126633 0.832481" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106923 0.0453666 0.001" pos="0.11167 -0.643965 0.816681" quat="0.879038 -0.410949 -0.224972 -0.0883218" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.113409 0.0426128 0.001" pos="0.353487 -0.452096 0.772042" quat="0.81431 0.362582 -0.123238 0.436172" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0410039 0.015 0.001" pos="0.185142 -0.414267 0.81207" quat="0.053822 -0.677163 0.110639 -0.725474" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0553976 0.0184976 0.001" pos="-0.122073 -0.309885 0.76296" quat="0.0786313 0.255549 0.213909 0.93955" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0944864 0.0340567 0.001" pos="0.410596 -0.561606 0.686778" quat="0.930268 -0.269312 0.243854 0.0510589" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0880008 0.03655 0.001" pos="0.067035 -0.307825 0.667579" quat="0.952909 0.250305 0.126538 0.115324" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0641794 0.0200896 0.001" pos="0.335817 -0.586626 0.671365" quat="0.885471 -0.0450606 0.343214 -0.310026" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0694761 0.0245241 0.001" pos="0.00234886 -0.265561 0.647337" quat="0.818999 0.0802684 0.369924 0.431223" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0849052 0.0281419 0.001" pos="0.407027 -0.527956 0.715449" quat="0.951822 -0.236859 0.0823492 0.176499" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0595904 0.0224627 0.001" pos="0.0245137 -0.724649 0.789944" quat="0.81722 0.0438162 -0.069472 -0.570443" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.106073 0.0433001 0.001" pos="0.21968 -0.647367 0.814723" quat="0.381565 -0.234589 0.113667 -0.886824" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0907988 0.0347339 0.001" pos="-0.0246001 -0.686295 0.78421" quat="0.239666 -0.312771 0.0399464 -0.918226" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0582253 0.0200579 0.001" pos="0.100945 -0.36437 0.776635" quat="0.274334 0.0514913 0.0748784 0.957331" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0932434 0.0327699 0.001" pos="0.0678043 -0.370629 0.647947" quat="0.994116 0.0612932 0.0689426 0.0567735" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.123221 0.0469847 0.001" pos="-0.180827 -0.288473 0.78951" quat="0.118256 0.235016 0.126906 0.956388" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.110208 0.0443453 0.001" pos="0.0833219 -0.749457 0.741365" quat="0.791233 0.015777 -0.058995 -0.608458" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0566867 0.0214141 0.001" pos="0.267003 -0.625966 0.779019" quat="0.545041 -0.165446 0.189411 -0.799801" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.100155 0.0415802 0.001" pos="-0.220113 -0.374525 0.704881" quat="0.151144 -0.0337177 0.0583363 0.986213" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.088384 0.0386933 0.001" pos="0.247158 -0.427256 0.850829" quat="0.758831 -0.575406 -0.0778718 -0.29499" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.107789 0.0362503 0.001" pos="0.0911416 -0.538649 0.808083" quat="0.747856 0.250544 -0.0970707 0.607056" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0897639 0.0393616 0.001" pos="0.212954 -0.333749 0.913854" quat="0.0686554 0.563247 0.100494 0.817276" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0847478 0.0338048 0.001" pos="-0.0632495 -0.490426 0.729749" quat="0.795451 -0.243012 -0.079031 -0.549506" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.101283 0.0408668 0.001" pos="-0.217743 -0.724603 0.604599" quat="0.0886017 0.375022 -0.241372 -0.890644" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0809097 0.0259802 0.001" pos="-0.0586685 -0.412332 0.80301" quat="0.927183 0.0198183 -0.370338 -0.0528166" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0749055 0.0232467 0.001" pos="0.0175958 -0.35803 0.705488" quat="0.844693 0.529094 -0.0553806 0.0590431" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0823996 0.0266438 0.001" pos="-0.215123 -0.425143 0.727243" quat="0.0369135 0.0934586 -0.505092 -0.857196" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0791251 0.0324862 0.001" pos="0.325397 -0.610184 0.666234" quat="0.836249 -0.000948649 0.309407 -0.452718" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0767078 0.0238594 0.001" pos="0.0318579 -0.584985 0.817209" quat="0.557776 0.16098 -0.414013 0.701117" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.103103 0.043407 0.001" pos="0.395108 -0.551607 0.726987" quat="0.990964 0.0835888 0.100356 -0.0305266" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0891762 0.0365411 0.001" pos="0.336808 -0.477875 0.784342" quat="0.766555 0.379713 -0.193387 0.48043" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.120733 0.05 0.001" pos="-0.238286 -0.614357 0.72334" quat="0.211076 0.246015 0.20223 0.924136" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0459433 0.0154909 0.001" pos="-0.178064 -0.420228 0.728604" quat="0.0528713 0.0932653 -0.424523 -0.899048" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0729674 0.0278561 0.001" pos="0.344081 -0.591882 0.714832" quat="0.924092 0.157232 0.144069 -0.317137" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0713498 0.0227052 0.001" pos="-0.0797677 -0.360834 0.809318" quat="0.520735 -0.352773 -0.423312 -0.652069" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.109737 0.0493625 0.001" pos="0.268252 -0.408634 0.933139" quat="0.749818 -0.00647537 -0.595273 -0.288757" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.107423 0.0463242 0.001" pos="0.0456099 -0.369776 0.855235" quat="0.0860938 0.111258 -0.289584 0.946758" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.124388 0.0432286 0.001" pos="-0.261715 -0.436213 0.738342" quat="0.106181 0.0319517 0.291901 -0.949999" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0634569 0.0224331 0.001" pos="-0.11322 -0.485315 0.751131" quat="0.721693 -0.0522838 -0.12149 -0.67946" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0610737 0.026494 0.001" pos="-0.0717011 -0.272515 0.67546" quat="0.450693 -0.122428 -0.03625 0.8835" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.1016 0.0410334 0.001" pos="0.12445 -0.737839 0.727832" quat="0.78387 0.403802 -0.115226 -0.4574" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0691057 0.0231907 0.001" pos="-0.0220754 -0.604722 0.748888" quat="0.229103 0.367788 -0.185975 0.881849" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0914609 0.0385766 0.001" pos="-0.0505795 -0.343384 0.773979" quat="0.867867 0.168599 -0.24307 0.399121" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0401279 0.0172674 0.001" pos="0.0794098 -0.693131 0.739915" quat="0.816267 0.155019 -0.0264092 -0.555859" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.100334 0.0387886 0.001" pos="-0.18532 -0.75801 0.589423" quat="0.159106 0.483952 -0.270589 -0.816858" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0403227 0.015 0.001" pos="0.326303 -0.561922 0.728649" quat="0.96555 0.113399 0.142962 -0.185513" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0638079 0.0234406 0.001" pos="0.25391 -0.389274 0.889069" quat="0.557032 -0.476931 -0.306517 -0.606877" material="leaf"/>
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
    <body name="avocado" pos="-0.0246891 -0.356526 0.579784" quat="0.995617 0.0806105 0.0474194 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185139 0.0185139 0.0223838" pos="0 0 -0.00292981" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.015762 0.015762 0.0214607" pos="0 0 0.0038529" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233136 0.001816 0.0020102 0.0448212" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.001816 0.0020102 0.0448212 0.007264 0.0080408 0.0663288" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.007264 0.0080408 0.0663288 0.016344 0.0180918 0.0878364" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0107871 0.0383438 0.623153" xyaxes="-0.995988 0.0894822 0 -0.00973039 -0.108305 0.99407" fovy="69.4"/>
  </worldbody>
</mujoco>
