<mujoco model="hard-v2-284">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.291502" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.291502 0.0939862 -0.535445 0.469879" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0939862 -0.535445 0.469879 0.168832 -0.476016 0.577369" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.168832 -0.476016 0.577369 0.235455 -0.434142 0.612875" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.168832 -0.476016 0.577369 0.18192 -0.438417 0.659068" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.168832 -0.476016 0.577369 0.261497 -0.430229 0.617884" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0939862 -0.535445 0.469879 0.155353 -0.475784 0.591809" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.155353 -0.475784 0.591809 0.153177 -0.43071 0.670141" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.155353 -0.475784 0.591809 0.23169 -0.466364 0.671631" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.291502 -0.0102909 -0.474262 0.427105" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0102909 -0.474262 0.427105 -0.00184034 -0.385037 0.483852" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00184034 -0.385037 0.483852 -0.0291971 -0.336792 0.544859" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00184034 -0.385037 0.483852 0.0186453 -0.340979 0.539332" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0102909 -0.474262 0.427105 -0.00646354 -0.383119 0.48501" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.00646354 -0.383119 0.48501 -0.00834505 -0.303578 0.489487" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.00646354 -0.383119 0.48501 -0.028745 -0.327184 0.53408" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.00646354 -0.383119 0.48501 -0.0174363 -0.345798 0.543955" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0102909 -0.474262 0.427105 -0.0838705 -0.410583 0.478136" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0838705 -0.410583 0.478136 -0.142345 -0.358581 0.484759" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0838705 -0.410583 0.478136 -0.156776 -0.364364 0.475102" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.291502 -0.0782796 -0.572044 0.453222" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0782796 -0.572044 0.453222 -0.115031 -0.548063 0.596886" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.115031 -0.548063 0.596886 -0.181133 -0.527752 0.656641" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.115031 -0.548063 0.596886 -0.150443 -0.567747 0.703948" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.115031 -0.548063 0.596886 -0.126341 -0.569184 0.686266" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0782796 -0.572044 0.453222 -0.199056 -0.559469 0.536171" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.199056 -0.559469 0.536171 -0.265676 -0.54433 0.630384" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.199056 -0.559469 0.536171 -0.283603 -0.599367 0.588266" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.199056 -0.559469 0.536171 -0.29751 -0.581451 0.575817" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0782796 -0.572044 0.453222 -0.103572 -0.65839 0.578227" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.103572 -0.65839 0.578227 -0.150149 -0.748624 0.647932" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.103572 -0.65839 0.578227 -0.0870071 -0.692499 0.665904" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.103572 -0.65839 0.578227 -0.131487 -0.674297 0.683008" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.01 -0.5 0.291502 0.0525249 -0.366972 0.682172" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0507636 0.0201189 0.001" pos="0.315904 -0.463766 0.60239" quat="0.914982 -0.27651 0.195143 -0.219702" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114833 0.0365318 0.001" pos="0.228101 -0.305159 0.599997" quat="0.686787 -0.001529 0.0706011 0.72342" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.111848 0.0399873 0.001" pos="-0.0162819 -0.62384 0.687606" quat="0.939774 0.0493616 -0.283148 0.184974" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0763584 0.0282736 0.001" pos="-0.18282 -0.595879 0.708234" quat="0.53761 -0.361007 -0.14267 -0.748528" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0714472 0.0301262 0.001" pos="-0.208183 -0.713704 0.691459" quat="0.109349 0.339904 0.0849533 0.93021" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0565131 0.020087 0.001" pos="-0.116613 -0.306082 0.456351" quat="0.760262 -0.0302558 0.22194 0.609778" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0841983 0.025534 0.001" pos="-0.223253 -0.561195 0.692189" quat="0.0483077 0.0619222 -0.261786 0.961925" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0600146 0.0242859 0.001" pos="-0.313744 -0.531585 0.575366" quat="0.153117 -0.157506 0.199509 0.954957" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0484823 0.0178529 0.001" pos="0.197842 -0.498634 0.705927" quat="0.52568 -0.323527 -0.385279 -0.685967" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0476589 0.0190864 0.001" pos="-0.308632 -0.639447 0.596767" quat="0.602939 -0.218426 0.000697088 -0.767303" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.100564 0.0448836 0.001" pos="0.288208 -0.37935 0.62991" quat="0.841234 -0.296305 -0.00801223 0.452178" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124198 0.0395552 0.001" pos="-0.122952 -0.306526 0.368761" quat="0.559508 -0.380438 0.216284 0.703874" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.121239 0.05 0.001" pos="-0.307821 -0.666841 0.670321" quat="0.563146 -0.153702 -0.0505593 -0.810362" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0493159 0.0212499 0.001" pos="-0.186431 -0.707497 0.679072" quat="0.235841 0.131289 -0.366037 -0.890595" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.090213 0.0385263 0.001" pos="-0.0833113 -0.763599 0.66555" quat="0.820648 0.059286 -0.175643 -0.54053" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0576506 0.0252264 0.001" pos="-0.167113 -0.296402 0.498606" quat="0.639025 0.143212 -0.0848379 0.750959" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0935593 0.0284127 0.001" pos="-0.0605078 -0.49827 0.728772" quat="0.887079 0.0943487 -0.246362 0.378806" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0962563 0.0291262 0.001" pos="0.078797 -0.462392 0.673292" quat="0.140894 -0.214517 -0.45158 -0.854522" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0565895 0.0196155 0.001" pos="-0.281048 -0.601181 0.657035" quat="0.298225 -0.631179 -0.270375 -0.663003" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104601 0.0469785 0.001" pos="-0.212988 -0.603766 0.713947" quat="0.688243 -0.462085 -0.234672 -0.50767" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0570675 0.0217766 0.001" pos="-0.198015 -0.700909 0.677847" quat="0.180723 0.0631994 -0.176451 -0.96551" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0418826 0.015 0.001" pos="-0.309245 -0.636876 0.554326" quat="0.371649 0.36437 -0.039661 -0.852959" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0941064 0.0389701 0.001" pos="-0.142861 -0.289641 0.402802" quat="0.659472 -0.212091 0.366768 0.620964" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.109346 0.0432005 0.001" pos="0.280455 -0.380042 0.513993" quat="0.848886 0.0488447 0.433685 0.2982" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0892025 0.0374793 0.001" pos="0.317015 -0.445017 0.550804" quat="0.889491 -0.336159 0.302663 0.0647956" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.122726 0.0387066 0.001" pos="-0.31551 -0.666015 0.623831" quat="0.497547 0.038331 -0.215975 -0.839245" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122471 0.0410818 0.001" pos="-0.251048 -0.669886 0.644949" quat="0.131102 0.108749 -0.336077 0.926304" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118929 0.05 0.001" pos="-0.209989 -0.833461 0.564437" quat="0.229991 0.469351 -0.297383 -0.798985" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122351 0.05 0.001" pos="-0.378248 -0.474268 0.60512" quat="0.404781 0.205527 0.179596 0.872729" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.104297 0.0394946 0.001" pos="-0.167679 -0.459847 0.748774" quat="0.346344 0.549439 0.415788 0.636618" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0639628 0.0237011 0.001" pos="-0.16995 -0.342184 0.403353" quat="0.260757 -0.556689 0.0715845 0.78548" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111848 0.0458569 0.001" pos="-0.0318721 -0.442574 0.611572" quat="0.604432 -0.234476 -0.389678 -0.65409" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.119647 0.05 0.001" pos="-0.0218215 -0.602499 0.695928" quat="0.918236 0.0580926 -0.283266 0.270608" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0518472 0.0222635 0.001" pos="-0.149295 -0.32796 0.428073" quat="0.581023 -0.280296 0.413586 0.642489" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0889198 0.0289717 0.001" pos="0.275058 -0.40314 0.640949" quat="0.92539 0.319133 0.0896457 0.183767" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124884 0.0390147 0.001" pos="-0.369583 -0.588026 0.462795" quat="-0.0290183 0.414453 -0.157025 -0.895952" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0457337 0.0191491 0.001" pos="-0.0596546 -0.302271 0.508549" quat="0.351634 -0.301215 -0.123004 0.877777" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0773009 0.0345915 0.001" pos="0.135444 -0.494616 0.729869" quat="0.365972 -0.518267 0.0681277 -0.769949" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0704173 0.0259812 0.001" pos="-0.0824712 -0.510481 0.730147" quat="0.856496 0.152363 -0.221519 0.440601" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0542664 0.0229377 0.001" pos="-0.0431915 -0.374253 0.599381" quat="0.331134 -0.52786 -0.0140048 -0.781996" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0575271 0.0173931 0.001" pos="0.111204 -0.466752 0.717039" quat="0.217824 -0.403969 0.142172 -0.877012" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100409 0.0356384 0.001" pos="-0.321077 -0.487028 0.606627" quat="0.477364 0.0691681 -0.299751 0.823097" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0522904 0.0226415 0.001" pos="-0.287697 -0.633434 0.602868" quat="0.642506 -0.104631 -0.292231 -0.7006" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124121 0.0443965 0.001" pos="0.0226902 -0.384542 0.684155" quat="0.176126 -0.00339392 -0.304014 0.936239" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111372 0.0409004 0.001" pos="-0.0493333 -0.236694 0.476884" quat="0.618768 -0.11229 0.209206 0.748832" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0566637 0.0210689 0.001" pos="-0.191209 -0.511417 0.715653" quat="0.448031 0.063617 -0.129842 0.882248" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0500063 0.0220016 0.001" pos="-0.0791301 -0.355377 0.562063" quat="0.0227591 -0.157987 0.332456 -0.929513" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.117536 0.0465393 0.001" pos="-0.369018 -0.646594 0.498603" quat="0.244016 0.343834 0.119714 -0.898834" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0430632 0.0185407 0.001" pos="-0.299706 -0.550878 0.614921" quat="0.305711 0.467637 -0.0585132 0.827305" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0668317 0.0292192 0.001" pos="-0.158151 -0.659846 0.677773" quat="0.211593 0.245672 -0.295638 0.898594" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.120765 0.05 0.001" pos="-0.107944 -0.826922 0.553769" quat="0.645169 -0.404514 0.563294 -0.320663" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0846724 0.0262032 0.001" pos="-0.0240466 -0.627061 0.701815" quat="0.875288 -0.238258 -0.322195 0.270729" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0517291 0.0163161 0.001" pos="0.0187287 -0.280596 0.539424" quat="0.91486 -0.136933 -0.098667 0.366804" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0997752 0.0357817 0.001" pos="-0.301451 -0.558356 0.673548" quat="0.0288023 0.600348 0.0842358 0.794768" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0563146 0.0192111 0.001" pos="0.0157882 -0.291051 0.518639" quat="0.831337 0.155866 0.193458 0.49715" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0797507 0.0288426 0.001" pos="0.271269 -0.480207 0.679556" quat="0.793313 0.325671 -0.514341 -0.00679911" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0659164 0.029501 0.001" pos="-0.123636 -0.754069 0.694066" quat="0.669893 -0.315849 0.200388 -0.641349" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112425 0.0469914 0.001" pos="-0.117886 -0.458983 0.749681" quat="0.729803 0.0237521 -0.321335 0.602965" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0844751 0.0348797 0.001" pos="0.181171 -0.353598 0.612489" quat="0.64111 -0.328032 -0.193742 0.666211" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0934832 0.0414433 0.001" pos="-0.364901 -0.531635 0.579501" quat="0.302997 0.0988076 0.369705 0.872782" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112727 0.0450357 0.001" pos="-0.227065 -0.770452 0.556141" quat="0.308249 0.188586 0.292297 -0.885427" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0838045 0.0279874 0.001" pos="-0.0610502 -0.732408 0.720745" quat="0.924488 -0.0420528 -0.191699 -0.326811" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0690119 0.0223709 0.001" pos="-0.104304 -0.60681 0.725014" quat="0.762092 0.284604 -0.11516 0.570048" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0715519 0.024227 0.001" pos="-0.0576831 -0.673577 0.728215" quat="0.713203 0.646297 -0.198161 0.185403" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.113 0.0460402 0.001" pos="0.259003 -0.463005 0.730828" quat="0.944046 -0.146896 -0.248507 -0.15951" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0879024 0.0320246 0.001" pos="0.0159777 -0.422846 0.591234" quat="0.664084 -0.434541 -0.24447 -0.557136" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.090031 0.0352592 0.001" pos="0.319733 -0.435639 0.623299" quat="0.86361 -0.416302 0.149935 0.241641" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.115556 0.0418578 0.001" pos="-0.18324 -0.312014 0.358466" quat="0.517665 -0.361489 0.398247 0.665393" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0797691 0.0279094 0.001" pos="-0.168115 -0.645945 0.656383" quat="0.477569 -0.182305 0.3303 -0.79347" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0402899 0.0162279 0.001" pos="-0.309257 -0.634752 0.577722" quat="0.598717 0.148412 -0.224697 -0.754336" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0417095 0.015 0.001" pos="-0.295226 -0.564542 0.582093" quat="0.171311 0.102222 0.27617 -0.940177" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0511423 0.0222094 0.001" pos="0.126968 -0.454496 0.687541" quat="0.211858 -0.222878 -0.402641 -0.862161" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104161 0.0380706 0.001" pos="-0.0094117 -0.576989 0.670876" quat="0.965096 0.170716 -0.189778 -0.0585736" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0449097 0.015 0.001" pos="-0.209587 -0.751725 0.6411" quat="-0.00614841 0.0624443 -0.499645 -0.863955" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0402194 0.015 0.001" pos="-0.176978 -0.406365 0.466157" quat="0.238173 0.0451821 0.20535 -0.94819" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0465039 0.0195246 0.001" pos="-0.333453 -0.534591 0.567805" quat="0.410041 -0.0470513 0.0175696 0.910683" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0944718 0.0312037 0.001" pos="-0.330822 -0.675783 0.525706" quat="0.52421 0.0973237 0.407342 -0.741488" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.118151 0.0481821 0.001" pos="-0.392321 -0.525023 0.501279" quat="0.145801 -0.350304 -0.232117 0.895629" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124752 0.0377435 0.001" pos="-0.16387 -0.339562 0.562047" quat="0.0114895 -0.113644 0.214081 -0.970115" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.117646 0.0462976 0.001" pos="0.348289 -0.490409 0.613137" quat="0.967887 0.0520099 0.222131 -0.105579" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0772884 0.0340506 0.001" pos="0.328346 -0.470073 0.574929" quat="0.936493 -0.182116 0.256294 -0.155332" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.046036 0.0188662 0.001" pos="0.259373 -0.510727 0.64564" quat="0.83032 -0.398346 0.247898 -0.300725" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0785149 0.0318648 0.001" pos="-0.211869 -0.71194 0.69801" quat="0.236584 0.284389 -0.274522 0.887575" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0974713 0.0326563 0.001" pos="-0.213272 -0.620409 0.680386" quat="0.787957 -0.106177 -0.401822 -0.4543" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0531551 0.0238223 0.001" pos="0.251064 -0.527232 0.662176" quat="0.828706 0.242634 -0.184341 -0.469461" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0693221 0.0212749 0.001" pos="-0.203714 -0.354085 0.542412" quat="-0.123894 0.347499 0.37926 0.848561" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.054792 0.0216842 0.001" pos="-0.00968447 -0.369614 0.597613" quat="0.635675 -0.447074 -0.354612 -0.519896" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.124437 0.0435739 0.001" pos="-0.378582 -0.513564 0.494232" quat="0.245513 -0.289368 -0.00592441 0.925178" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0854245 0.0274967 0.001" pos="-0.0598212 -0.615686 0.67983" quat="0.917802 0.0205378 -0.233458 -0.320492" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0698128 0.023245 0.001" pos="-0.16885 -0.321126 0.403145" quat="0.52197 -0.395431 0.281308 0.701461" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0706367 0.0264675 0.001" pos="-0.105593 -0.820876 0.63662" quat="0.862569 0.126964 0.00448931 -0.489729" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0875157 0.0273118 0.001" pos="-0.319049 -0.595514 0.675052" quat="-0.122641 -0.616365 0.257338 -0.734051" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0902217 0.0404446 0.001" pos="0.275426 -0.382472 0.534374" quat="0.853884 0.034842 0.423885 0.299981" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115087 0.05 0.001" pos="-0.0411716 -0.239595 0.480189" quat="0.620739 -0.0892652 0.150927 0.764157" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0876428 0.0303892 0.001" pos="0.250151 -0.382459 0.698395" quat="0.516343 0.497485 -0.16601 0.677007" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.103847 0.0403784 0.001" pos="-0.165548 -0.666117 0.629883" quat="0.506617 0.223499 -0.315408 -0.770652" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0632455 0.0250696 0.001" pos="-0.334326 -0.53014 0.622013" quat="0.328156 0.3963 0.124902 0.848328" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.044806 0.019783 0.001" pos="-0.281154 -0.612185 0.646631" quat="0.601538 -0.398278 -0.481947 -0.497246" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11344 0.0495523 0.001" pos="0.348715 -0.514893 0.638264" quat="0.716849 0.605604 -0.291897 -0.184843" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0920783 0.0377404 0.001" pos="-0.2618 -0.441382 0.633694" quat="0.631723 -0.264811 -0.391498 0.614435" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.086078 0.0319722 0.001" pos="0.289622 -0.497056 0.667178" quat="0.89249 0.0255112 -0.358441 -0.272636" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.11831 0.0488212 0.001" pos="-0.353565 -0.497627 0.659429" quat="0.47889 0.211697 -0.318694 0.790116" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.118261 0.0478195 0.001" pos="-0.0061379 -0.210546 0.473723" quat="0.760806 0.0774389 0.352557 0.539334" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0666539 0.0287827 0.001" pos="-0.0634934 -0.617988 0.699165" quat="0.906194 0.245322 -0.194417 -0.284307" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.116465 0.0431363 0.001" pos="0.0246748 -0.219661 0.524222" quat="0.83174 -0.0953078 0.0209715 0.546522" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.107238 0.0452641 0.001" pos="-0.283983 -0.652561 0.684171" quat="0.64034 0.122805 -0.459277 -0.603282" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0741254 0.0270776 0.001" pos="-0.0477448 -0.299243 0.545812" quat="0.406238 0.327834 -0.136188 0.841991" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0437703 0.0156562 0.001" pos="-0.285505 -0.631977 0.562298" quat="0.606799 -0.0217511 0.0630126 -0.792055" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0470776 0.0165906 0.001" pos="-0.143423 -0.713126 0.650094" quat="0.266934 -0.14647 0.0645246 -0.950331" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0937859 0.0292675 0.001" pos="0.0152368 -0.665079 0.677517" quat="0.987069 -0.0624439 -0.105001 0.103781" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0937621 0.0345588 0.001" pos="0.234645 -0.380571 0.524932" quat="0.565904 -0.586794 -0.0429611 0.577564" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.085732 0.0274837 0.001" pos="-0.0359256 -0.541273 0.707745" quat="0.879166 0.40168 -0.160358 0.200015" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0442603 0.0182066 0.001" pos="-0.162988 -0.762726 0.592228" quat="0.413236 0.335285 0.059203 -0.84458" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0580607 0.0243273 0.001" pos="-0.0285387 -0.372189 0.606724" quat="0.600369 -0.365146 -0.378738 -0.602314" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0756766 0.0284301 0.001" pos="0.0591263 -0.255015 0.51964" quat="0.933444 0.0144154 -0.174606 0.313028" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.04351 0.015 0.001" pos="-0.107597 -0.597652 0.730279" quat="0.910463 -0.192873 -0.179617 -0.318738" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.116935 0.040276 0.001" pos="-0.286849 -0.574104 0.709557" quat="0.304079 0.58711 -0.244835 0.70915" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0824355 0.0342429 0.001" pos="0.307211 -0.483068 0.582214" quat="0.951742 -0.18381 0.161181 -0.185531" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.120455 0.05 0.001" pos="-0.0361187 -0.555618 0.767243" quat="0.93295 -0.175497 -0.313463 -0.0233731" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0606149 0.0237 0.001" pos="0.222973 -0.403666 0.680856" quat="0.950168 -0.242284 -0.115075 0.158862" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0909599 0.0404757 0.001" pos="-0.152748 -0.663673 0.660615" quat="0.615467 -0.19502 0.20979 -0.734272" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0915542 0.0356817 0.001" pos="-0.225444 -0.711535 0.582208" quat="0.116103 0.078003 0.413316 -0.899781" material="leaf"/>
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
    <body name="avocado" pos="0.0451338 -0.349111 0.554121" quat="0.999331 -0.00415231 0.0363452 0">
      <geom name="avocado_body" type="ellipsoid" size="0.022004 0.022004 0.0313331" pos="0 0 -0.0029391" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195807 0.0195807 0.030407" pos="0 0 0.00386512" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0322722 -0.000213872 -0.0021028 0.0642138" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000213872 -0.0021028 0.0642138 -0.000855489 -0.0084112 0.0961555" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000855489 -0.0084112 0.0961555 -0.00192485 -0.0189252 0.128097" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00775487 0.0350072 0.510447" xyaxes="-0.986693 -0.162592 0 -0.0155397 0.0943034 0.995422" fovy="69.4"/>
  </worldbody>
</mujoco>
