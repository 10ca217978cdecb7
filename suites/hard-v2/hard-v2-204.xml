<mujoco model="hard-v2-204">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.338754" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.338754 0.0562215 -0.474192 0.508094" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0562215 -0.474192 0.508094 0.0699478 -0.463237 0.62971" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0699478 -0.463237 0.62971 0.0933923 -0.466238 0.706241" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0699478 -0.463237 0.62971 0.105749 -0.434473 0.68898" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0699478 -0.463237 0.62971 0.0662769 -0.468613 0.722648" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0562215 -0.474192 0.508094 0.112757 -0.397333 0.589466" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.112757 -0.397333 0.589466 0.122821 -0.314435 0.61177" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.112757 -0.397333 0.589466 0.107383 -0.346694 0.646443" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.112757 -0.397333 0.589466 0.121049 -0.320928 0.62873" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.338754 -0.08607 -0.507692 0.534197" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.08607 -0.507692 0.534197 -0.233071 -0.527989 0.614361" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.233071 -0.527989 0.614361 -0.308902 -0.576493 0.686297" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.233071 -0.527989 0.614361 -0.327259 -0.557957 0.652348" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.08607 -0.507692 0.534197 -0.0983427 -0.495927 0.694265" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0983427 -0.495927 0.694265 -0.148192 -0.514916 0.782825" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0983427 -0.495927 0.694265 -0.0976909 -0.42861 0.79345" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0983427 -0.495927 0.694265 -0.161148 -0.478851 0.796201" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.338754 0.0307852 -0.649469 0.613473" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0307852 -0.649469 0.613473 -0.0289593 -0.77614 0.791994" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0289593 -0.77614 0.791994 -0.0245032 -0.78817 0.957883" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0289593 -0.77614 0.791994 -0.0221706 -0.815 0.943755" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0289593 -0.77614 0.791994 -0.0133576 -0.791352 0.942425" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0307852 -0.649469 0.613473 0.0119013 -0.604733 0.820923" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0119013 -0.604733 0.820923 -0.0337802 -0.621918 0.939182" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0119013 -0.604733 0.820923 -0.034366 -0.645987 0.968085" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0119013 -0.604733 0.820923 -0.0440127 -0.534021 0.932454" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.067702 -0.466526 0.686569 0.0131023 -0.376262 0.689633" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0623584 0.0271894 0.001" pos="0.0456725 -0.403082 0.715112" quat="0.15863 0.396397 0.315843 0.847319" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107654 0.0387991 0.001" pos="-0.418355 -0.482134 0.620783" quat="0.357342 0.0308765 0.431605 0.82769" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0609007 0.0245672 0.001" pos="-0.0604056 -0.692995 0.938956" quat="0.569072 0.0275669 -0.0371533 -0.820985" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0965454 0.0328047 0.001" pos="-0.092502 -0.473476 0.883958" quat="0.863669 0.248555 -0.41321 0.146811" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0609559 0.0194733 0.001" pos="-0.102222 -0.61313 0.977319" quat="0.230844 0.00554814 -0.24067 0.94274" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0900074 0.0372658 0.001" pos="0.0347381 -0.288065 0.671626" quat="0.238045 0.189128 -0.183114 0.934898" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0579641 0.0202001 0.001" pos="0.0709597 -0.329508 0.66691" quat="0.274807 0.319028 -0.321467 0.848152" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.122237 0.05 0.001" pos="0.0202419 -0.237551 0.591012" quat="0.326695 -0.164524 -0.0625679 0.928594" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0529794 0.0182447 0.001" pos="0.0813834 -0.286787 0.59099" quat="0.38433 -0.265481 -0.0109305 0.884133" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104978 0.0329509 0.001" pos="-0.304101 -0.688691 0.656146" quat="0.678771 -0.147965 0.277529 -0.663591" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.108879 0.0360256 0.001" pos="0.0204015 -0.431608 0.789014" quat="0.944959 0.290891 -0.0936683 0.116879" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0564832 0.0245847 0.001" pos="0.0513841 -0.772761 0.912537" quat="0.990748 0.0371486 -0.0781559 0.104548" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0765945 0.0310487 0.001" pos="-0.0462447 -0.589812 1.00173" quat="0.636928 -0.256809 -0.39966 -0.607161" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0642811 0.0244935 0.001" pos="-0.0916647 -0.653953 0.902114" quat="0.140276 0.0847286 -0.15684 -0.973933" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116039 0.0413898 0.001" pos="-0.0514836 -0.582798 0.820511" quat="0.877026 -0.135821 -0.271102 -0.372668" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.09439 0.0313945 0.001" pos="-0.121884 -0.806776 0.902671" quat="0.132307 -0.1496 -0.150784 -0.968183" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0980609 0.04177 0.001" pos="0.185384 -0.272613 0.533784" quat="0.882683 0.0723891 0.391853 0.249162" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0933366 0.0362267 0.001" pos="-0.244075 -0.523282 0.739602" quat="0.081949 0.122217 0.219136 -0.964534" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0989425 0.0356414 0.001" pos="-0.00454474 -0.427267 0.927095" quat="0.812631 0.11324 0.10719 0.561532" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.118103 0.0366803 0.001" pos="-0.267435 -0.602453 0.810084" quat="0.79079 0.174412 -0.586681 0.00607849" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0535456 0.017518 0.001" pos="0.0172892 -0.602929 0.978337" quat="0.919495 0.11362 -0.327526 0.185328" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0522121 0.0219133 0.001" pos="-0.00712632 -0.846216 0.894502" quat="0.768752 -0.2305 0.0721957 -0.59218" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0966106 0.0310123 0.001" pos="0.123615 -0.569333 0.693951" quat="0.776629 0.259303 -0.24894 -0.517337" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.107191 0.0351352 0.001" pos="0.031076 -0.420597 0.784699" quat="0.204716 0.390553 -0.298331 0.846498" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0930876 0.034817 0.001" pos="0.0611042 -0.279941 0.540839" quat="0.317313 -0.363323 -0.0905711 0.871266" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0482193 0.0183687 0.001" pos="0.151468 -0.457638 0.688076" quat="0.829997 0.553504 0.0572438 0.0382349" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0566144 0.0201095 0.001" pos="0.0626265 -0.327878 0.651883" quat="0.213032 0.264804 -0.119395 0.932867" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113828 0.05 0.001" pos="-0.03587 -0.495272 0.922422" quat="0.557351 0.296041 0.0910931 0.770338" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121742 0.05 0.001" pos="0.102915 -0.750794 0.990534" quat="0.975531 -0.119361 -0.137465 0.123272" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.047561 0.016955 0.001" pos="0.00133527 -0.849744 0.934023" quat="0.766858 0.205615 -0.22621 -0.56434" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0938807 0.0371663 0.001" pos="0.209246 -0.271366 0.591775" quat="0.932839 0.190609 0.218067 0.214303" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.094057 0.030582 0.001" pos="-0.124364 -0.822824 0.984722" quat="0.162699 -0.125268 -0.00277726 -0.978688" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0934667 0.0345705 0.001" pos="0.0609311 -0.299667 0.533072" quat="0.255009 -0.42306 -0.22528 0.839786" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0635213 0.0206181 0.001" pos="-0.156738 -0.377582 0.784781" quat="0.331165 -0.119734 -0.166325 0.921048" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.117186 0.05 0.001" pos="-0.189006 -0.640312 0.773712" quat="0.578112 0.106799 -0.0889119 -0.804037" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.117949 0.0495841 0.001" pos="0.150944 -0.396954 0.75906" quat="0.809164 -0.0870951 -0.513758 -0.271515" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.105038 0.0403093 0.001" pos="-0.28421 -0.566961 0.801459" quat="0.743715 0.195823 -0.606027 0.203158" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0808049 0.0272337 0.001" pos="0.167563 -0.38723 0.638238" quat="0.894892 0.253852 0.283218 0.233485" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.109316 0.0470956 0.001" pos="-0.261762 -0.677362 0.648604" quat="0.733052 0.0919354 -0.0634001 -0.670942" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0636499 0.0257 0.001" pos="-0.361105 -0.558736 0.635185" quat="0.0298348 -0.217627 -0.032705 0.975028" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0880806 0.0347626 0.001" pos="-0.132352 -0.43615 0.846792" quat="0.525863 0.545462 0.0732842 0.648512" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0659117 0.027017 0.001" pos="0.121516 -0.279385 0.563851" quat="0.600169 -0.39198 0.134663 0.684116" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.119589 0.0430621 0.001" pos="-0.0475214 -0.404665 0.895456" quat="0.694966 -0.0631435 0.133845 0.703648" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0667619 0.0248584 0.001" pos="0.0180441 -0.733205 0.889335" quat="0.800344 0.360636 -0.0594742 0.475241" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.046991 0.0163209 0.001" pos="0.00177526 -0.589118 0.977949" quat="0.85207 -0.246485 -0.42151 0.188549" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.066282 0.0214041 0.001" pos="0.124139 -0.318887 0.532035" quat="0.722579 0.156182 0.618543 0.266254" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0656761 0.0211297 0.001" pos="-0.315185 -0.492753 0.667203" quat="0.280258 0.285781 0.290262 0.869214" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.10198 0.0406595 0.001" pos="-0.300534 -0.69176 0.675605" quat="0.696383 -0.207034 0.245588 -0.641774" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0432615 0.015 0.001" pos="-0.0235269 -0.84303 0.932266" quat="0.681976 0.226769 -0.326019 -0.614163" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0602633 0.026625 0.001" pos="-0.302156 -0.567279 0.708007" quat="0.459178 -0.451013 -0.367842 -0.671144" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0968203 0.0375239 0.001" pos="0.0272069 -0.735353 0.995035" quat="0.838373 -0.269168 0.00842248 -0.473929" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0752083 0.0227494 0.001" pos="0.063014 -0.747744 0.952272" quat="0.926715 -0.263558 -0.16946 0.207411" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0613155 0.0247204 0.001" pos="-0.0884197 -0.597817 0.882329" quat="0.106453 -0.0506054 -0.0869018 0.989219" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0641244 0.0276229 0.001" pos="0.163777 -0.430093 0.705836" quat="0.962792 -0.133428 -0.0296517 0.23313" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.124332 0.0374579 0.001" pos="-0.12318 -0.890922 0.867095" quat="0.385192 -0.0606389 0.0159442 -0.920704" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0630148 0.0264846 0.001" pos="-0.0816321 -0.501525 0.873944" quat="0.368747 -0.187715 0.0810311 0.906765" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.105611 0.0362748 0.001" pos="-0.126949 -0.779678 0.970259" quat="0.107952 0.155867 -0.363931 0.911924" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0415255 0.015693 0.001" pos="0.0847429 -0.279807 0.588402" quat="0.31874 -0.248159 -0.0620578 0.912672" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.111104 0.0354559 0.001" pos="-0.153347 -0.486924 0.890859" quat="0.160701 -0.201662 -0.167757 0.951507" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0611291 0.0230902 0.001" pos="-0.0895816 -0.572769 0.936382" quat="0.327132 0.0796289 0.123969 0.933421" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0737188 0.02722 0.001" pos="-0.375096 -0.540243 0.648711" quat="0.0963711 -0.177831 -0.342104 0.917635" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0842532 0.026558 0.001" pos="-0.113432 -0.84754 0.96529" quat="0.171667 -0.103886 -0.0395791 -0.978863" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.106181 0.0320664 0.001" pos="-0.346675 -0.46805 0.702458" quat="0.420926 0.228375 -0.211509 0.852015" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0918392 0.0328513 0.001" pos="-0.11345 -0.465049 0.889607" quat="0.231903 -0.348224 -0.376493 0.826568" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0803764 0.0308989 0.001" pos="-0.0766992 -0.730059 0.954636" quat="0.511871 0.119001 -0.0711674 -0.847798" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0857541 0.0341864 0.001" pos="0.0826361 -0.371941 0.736733" quat="0.642856 0.199171 -0.0385873 0.738633" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0446975 0.0166221 0.001" pos="-0.324193 -0.500958 0.637494" quat="0.390411 0.015603 -0.0298926 0.920023" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0691487 0.0217834 0.001" pos="-0.0720764 -0.47336 0.859951" quat="0.690865 -0.418214 -0.248066 -0.535038" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0600953 0.0213445 0.001" pos="-0.115672 -0.521229 0.829373" quat="0.615792 0.572633 -0.535015 0.0815515" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0811833 0.0307902 0.001" pos="-0.208815 -0.556303 0.780231" quat="0.42396 -0.0269577 -0.0212691 -0.90503" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0735516 0.0330246 0.001" pos="0.000259176 -0.699852 0.947107" quat="0.793871 -0.157679 -0.0613544 -0.584073" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.110539 0.0334385 0.001" pos="-0.154121 -0.676961 0.951235" quat="0.133054 0.0425008 0.105568 -0.984554" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0606953 0.0237787 0.001" pos="-0.347294 -0.557066 0.583599" quat="-0.0135962 0.419317 -0.160349 -0.893463" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.111027 0.0414732 0.001" pos="-0.0756923 -0.492079 0.880114" quat="0.891938 0.0513253 -0.448764 -0.0205645" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0932972 0.0307145 0.001" pos="0.159811 -0.381399 0.717154" quat="0.889764 0.122345 0.00383412 0.439701" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0498558 0.0199568 0.001" pos="0.0451442 -0.329966 0.652521" quat="0.102202 0.0975599 0.388594 0.910512" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0602657 0.0189268 0.001" pos="-0.100258 -0.588191 0.935569" quat="0.220509 -0.056739 -0.212415 0.950282" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.058962 0.0221917 0.001" pos="-0.353047 -0.53641 0.647573" quat="0.207321 -0.0025374 0.526989 0.824193" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.112414 0.0370236 0.001" pos="-0.07539 -0.926096 0.92803" quat="0.518637 -0.160011 0.221053 -0.810276" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0917908 0.038277 0.001" pos="0.196345 -0.438159 0.70217" quat="0.977919 0.160326 0.0404458 0.127806" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0945278 0.0397412 0.001" pos="-0.265844 -0.477984 0.76404" quat="-0.00349557 -0.148479 -0.0499097 0.987649" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113934 0.0348762 0.001" pos="0.0723819 -0.886893 0.954458" quat="0.843052 0.348936 -0.202549 -0.355641" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.109327 0.0385593 0.001" pos="0.0677142 -0.271644 0.561176" quat="0.497842 -0.283019 -0.04319 0.81865" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116607 0.0444964 0.001" pos="0.230962 -0.320528 0.681235" quat="0.951749 -0.145727 -0.264851 0.0528386" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0833929 0.0278399 0.001" pos="0.0712272 -0.347485 0.677333" quat="0.613323 0.0184662 -0.0199188 0.789365" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0952522 0.0412963 0.001" pos="-0.0139869 -0.443899 0.885491" quat="0.757679 -0.0338704 0.0918119 0.645249" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0795231 0.035228 0.001" pos="0.0519621 -0.834732 0.918016" quat="0.942206 0.157442 -0.138329 -0.261391" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.118798 0.0404039 0.001" pos="0.207561 -0.359302 0.734234" quat="0.45972 -0.814261 -0.128615 -0.330296" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115556 0.05 0.001" pos="-0.117066 -0.744992 0.947993" quat="0.401042 0.149815 -0.141565 -0.892569" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0595017 0.0235362 0.001" pos="-0.00515519 -0.456992 0.723804" quat="0.0548035 0.117135 0.159422 0.978704" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.114427 0.0397498 0.001" pos="0.172053 -0.536139 0.73714" quat="0.913953 -0.265863 -0.0462164 -0.303103" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0636856 0.0214254 0.001" pos="-0.360708 -0.588254 0.591433" quat="0.403075 0.25869 0.401074 -0.780864" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0844056 0.0311975 0.001" pos="-0.18548 -0.41618 0.711163" quat="0.418522 -0.0692299 0.10673 0.899253" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0571698 0.0190295 0.001" pos="-0.154722 -0.45224 0.816694" quat="0.662049 -0.0973695 -0.459075 0.584346" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0425313 0.0160482 0.001" pos="-0.1737 -0.433986 0.762074" quat="0.472029 -0.167763 -0.155489 0.851392" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0793246 0.0247317 0.001" pos="0.111607 -0.547857 0.713004" quat="0.855792 0.0416128 -0.14694 -0.494264" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.10595 0.0445051 0.001" pos="-0.11333 -0.755693 0.996686" quat="0.231515 0.263731 0.113681 0.929475" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113778 0.0459514 0.001" pos="0.0207829 -0.466904 0.789608" quat="0.978228 0.0665424 -0.196505 0.00534073" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0773291 0.0275853 0.001" pos="-0.0838485 -0.742063 0.971106" quat="0.281357 0.208132 -0.00362503 0.936753" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0517494 0.0194684 0.001" pos="-0.34904 -0.584668 0.637245" quat="0.255707 0.187337 0.464363 -0.826974" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0505884 0.0194403 0.001" pos="-0.0257862 -0.471353 0.925947" quat="0.629357 0.492804 0.417333 0.432305" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0438139 0.018009 0.001" pos="0.118057 -0.416817 0.6874" quat="0.768703 0.431883 0.168301 0.440735" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0749695 0.0314774 0.001" pos="0.0395021 -0.72186 0.934838" quat="0.887694 -0.153675 -0.211969 0.378752" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0591595 0.0222012 0.001" pos="-0.171371 -0.585163 0.777561" quat="0.569531 -0.139122 0.250502 -0.770408" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.116973 0.0392992 0.001" pos="-0.147372 -0.644702 0.901268" quat="0.059779 0.0319407 0.126717 -0.989621" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0856931 0.036016 0.001" pos="0.105908 -0.256407 0.601886" quat="0.475341 -0.516456 -0.256496 0.66448" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0750142 0.0250031 0.001" pos="0.0598259 -0.814344 0.975378" quat="0.933105 0.312628 -0.140569 -0.108716" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124436 0.0396993 0.001" pos="0.0510955 -0.256291 0.537827" quat="0.423544 -0.28765 0.0418433 0.857973" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119676 0.04389 0.001" pos="-0.175603 -0.606613 0.798492" quat="0.566491 0.173062 -0.485078 -0.643302" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.048793 0.0186286 0.001" pos="-0.192647 -0.451706 0.745142" quat="0.284926 -0.117917 0.113507 0.944473" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0783034 0.0258024 0.001" pos="0.0358943 -0.722071 0.984124" quat="0.84754 -0.324557 -0.284273 0.309075" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.106467 0.0383338 0.001" pos="-0.299455 -0.549835 0.804426" quat="0.578244 0.452237 -0.429685 0.52582" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.113888 0.0363974 0.001" pos="-0.0854107 -0.424876 0.880351" quat="0.475617 -0.326656 -0.153225 0.802251" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0650421 0.0261304 0.001" pos="0.176434 -0.422491 0.657332" quat="0.970839 -0.148436 0.146273 0.118502" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0831531 0.0313167 0.001" pos="-0.074698 -0.722055 0.96506" quat="0.442576 0.00982033 -0.426978 0.788492" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.110393 0.0377364 0.001" pos="0.0176534 -0.903497 0.965897" quat="0.812265 0.0981769 -0.16616 -0.550434" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.108416 0.0444039 0.001" pos="-0.152094 -0.587782 0.930932" quat="0.141444 -0.0257663 0.0563382 0.988006" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0664606 0.0221636 0.001" pos="-0.113757 -0.441392 0.850129" quat="0.884562 -0.0614081 -0.398977 0.233659" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0669525 0.022522 0.001" pos="0.0195209 -0.53129 0.699791" quat="0.448945 0.0658102 -0.311135 -0.835052" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0995521 0.0374667 0.001" pos="0.202537 -0.488209 0.689363" quat="0.921797 -0.373742 0.0659619 -0.0790932" material="leaf"/>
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
    <body name="avocado" pos="0.0127136 -0.356794 0.597589" quat="0.989717 0.121247 -0.0758886 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019801 0.019801 0.0323262" pos="0 0 -0.00173641" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0185046 0.0185046 0.0317791" pos="0 0 0.0022835" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0320626 0.00161878 0.000354215 0.052339" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00161878 0.000354215 0.052339 0.00647512 0.00141686 0.0726154" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00647512 0.00141686 0.0726154 0.014569 0.00318793 0.0928918" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00443812 -0.0331679 0.643443" xyaxes="-0.999984 -0.00567438 0 0.000773681 -0.136344 0.990661" fovy="69.4"/>
  </worldbody>
</mujoco>
