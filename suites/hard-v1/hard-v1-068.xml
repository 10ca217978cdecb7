<mujoco model="hard-v1-068">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.334865" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.334865 0.00709561 -0.44058 0.488485" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00709561 -0.44058 0.488485 0.0241133 -0.356206 0.539261" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0241133 -0.356206 0.539261 0.0294943 -0.285057 0.540064" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0241133 -0.356206 0.539261 0.0518403 -0.290503 0.559904" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.00709561 -0.44058 0.488485 -0.0613496 -0.381154 0.563992" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0613496 -0.381154 0.563992 -0.132633 -0.370249 0.612301" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0613496 -0.381154 0.563992 -0.110256 -0.358969 0.610817" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0613496 -0.381154 0.563992 -0.0637639 -0.310115 0.612406" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.334865 -0.067065 -0.554073 0.543191" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.067065 -0.554073 0.543191 -0.134906 -0.509698 0.680134" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.134906 -0.509698 0.680134 -0.161578 -0.441838 0.758528" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.134906 -0.509698 0.680134 -0.20103 -0.538184 0.769691" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.134906 -0.509698 0.680134 -0.190907 -0.521714 0.772827" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.067065 -0.554073 0.543191 -0.117052 -0.514802 0.693408" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.117052 -0.514802 0.693408 -0.162044 -0.531012 0.79006" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.117052 -0.514802 0.693408 -0.182235 -0.479734 0.768244" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.117052 -0.514802 0.693408 -0.179109 -0.5243 0.794269" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.067065 -0.554073 0.543191 -0.178768 -0.597336 0.650932" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.178768 -0.597336 0.650932 -0.253656 -0.675268 0.701922" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.178768 -0.597336 0.650932 -0.239119 -0.569726 0.739138" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.334865 0.0933858 -0.606737 0.538503" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0933858 -0.606737 0.538503 0.193591 -0.699882 0.609636" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.193591 -0.699882 0.609636 0.245206 -0.722373 0.706063" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.193591 -0.699882 0.609636 0.212158 -0.785711 0.680635" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.193591 -0.699882 0.609636 0.279396 -0.741072 0.623318" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0933858 -0.606737 0.538503 0.121407 -0.715652 0.644631" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.121407 -0.715652 0.644631 0.109722 -0.81142 0.700458" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.121407 -0.715652 0.644631 0.141737 -0.826043 0.687725" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0933858 -0.606737 0.538503 0.0831566 -0.713847 0.680168" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0831566 -0.713847 0.680168 0.116189 -0.809119 0.763215" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0831566 -0.713847 0.680168 0.071978 -0.741798 0.782674" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.156967 -0.453568 0.744977 -0.0188834 -0.320636 0.676888" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0428965 0.0165117 0.001" pos="-0.167349 -0.552109 0.692011" quat="0.339028 0.104698 0.035998 -0.934239" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.105113 0.0407798 0.001" pos="-0.227714 -0.383238 0.540065" quat="-0.0305775 0.321353 -0.25498 -0.911473" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0828106 0.0329321 0.001" pos="-0.272618 -0.655525 0.751625" quat="0.449871 -0.241334 0.0952127 -0.854581" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0413411 0.0170335 0.001" pos="-0.241018 -0.513306 0.751796" quat="0.0818736 -0.12645 0.101892 0.983324" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.110892 0.0376627 0.001" pos="-0.267345 -0.432382 0.694403" quat="0.342058 -0.0171659 0.674597 0.653927" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0532024 0.0213354 0.001" pos="0.163526 -0.792477 0.726062" quat="0.194946 -0.330711 -0.308474 -0.870328" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0468764 0.015 0.001" pos="0.159465 -0.812994 0.698179" quat="0.264341 -0.0658187 -0.309464 -0.911056" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0555261 0.0201432 0.001" pos="-0.130929 -0.482708 0.797925" quat="0.810036 -0.0427649 -0.549392 -0.200453" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.112019 0.0498313 0.001" pos="-0.357083 -0.619262 0.729643" quat="0.223097 0.0617024 -0.358937 0.904204" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0605393 0.0223218 0.001" pos="0.211781 -0.848768 0.639044" quat="0.704915 -0.0244277 0.410564 -0.577871" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0998429 0.0336394 0.001" pos="-0.257428 -0.607624 0.743484" quat="0.431319 0.0106198 0.181439 -0.883703" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101945 0.0366774 0.001" pos="0.0713466 -0.870037 0.613604" quat="0.503788 0.265672 0.208328 -0.79512" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0415136 0.0184137 0.001" pos="-0.107333 -0.437679 0.722238" quat="0.814321 -0.441426 -0.214026 0.310188" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0509972 0.0210185 0.001" pos="0.0722867 -0.852415 0.66477" quat="0.269242 0.37934 -0.208048 -0.860422" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0402168 0.015 0.001" pos="-0.216562 -0.590527 0.761459" quat="0.597051 -0.0536625 0.194631 -0.776382" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0713471 0.0273557 0.001" pos="-0.188517 -0.452854 0.803704" quat="0.399852 0.394764 0.367564 0.741065" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.107641 0.0338507 0.001" pos="0.240414 -0.877843 0.636536" quat="0.84721 0.429579 0.0954096 -0.297649" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.120014 0.05 0.001" pos="-0.276498 -0.430305 0.691058" quat="0.271257 -0.197826 0.225019 0.914686" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0855992 0.0338336 0.001" pos="-0.257331 -0.542774 0.764825" quat="0.303049 0.0853098 -0.301959 -0.899836" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.118998 0.05 0.001" pos="-0.231282 -0.405148 0.649072" quat="0.290476 -0.291296 -0.200703 0.889094" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0664648 0.0250722 0.001" pos="-0.131803 -0.294426 0.617216" quat="0.600852 -0.208126 -0.393768 0.663783" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0653625 0.0245431 0.001" pos="-0.151812 -0.605789 0.76891" quat="0.68931 0.042827 -0.123497 -0.712577" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0544434 0.0173685 0.001" pos="0.0960421 -0.801914 0.82928" quat="0.424838 0.417677 -0.508306 0.621839" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.102632 0.03192 0.001" pos="-0.041051 -0.773128 0.791626" quat="0.11894 -0.0736079 0.269708 -0.952729" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0460918 0.0184815 0.001" pos="-0.145082 -0.414022 0.653058" quat="0.601823 -0.189533 -0.333704 -0.700377" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0578627 0.024168 0.001" pos="-0.16162 -0.413617 0.790884" quat="0.798763 -0.0586934 -0.234975 0.550744" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0527013 0.0236906 0.001" pos="-0.125401 -0.301574 0.630555" quat="0.143124 0.150301 -0.163552 0.964456" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0803367 0.0302173 0.001" pos="-0.242682 -0.457715 0.778084" quat="0.319607 0.346032 0.43826 0.765534" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0739162 0.0254896 0.001" pos="-0.150823 -0.477251 0.838572" quat="0.850259 0.0496248 -0.41623 0.318354" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0787093 0.0313684 0.001" pos="0.275784 -0.820595 0.654883" quat="0.743601 -0.0824385 -0.172401 -0.640734" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111742 0.0398815 0.001" pos="-0.0557048 -0.570961 0.830117" quat="0.746846 -0.540976 -0.153011 -0.355181" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0869258 0.0374643 0.001" pos="-0.196797 -0.380179 0.751943" quat="0.653891 0.0315115 0.157918 0.739253" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118662 0.0456008 0.001" pos="-0.0537823 -0.44878 0.820251" quat="0.903857 0.22785 -0.32914 0.150972" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0823028 0.0329811 0.001" pos="-0.165205 -0.482447 0.846877" quat="0.666461 -0.192846 -0.544964 -0.470802" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0415208 0.0160395 0.001" pos="-0.147553 -0.582923 0.779382" quat="0.71308 -0.184596 0.0491065 -0.674559" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0975497 0.0416372 0.001" pos="-0.113957 -0.382974 0.672925" quat="0.746916 -0.278535 -0.0153562 0.603572" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0683641 0.0240816 0.001" pos="0.0563318 -0.282959 0.481203" quat="0.770089 -0.173093 0.419263 0.448575" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0742844 0.0266437 0.001" pos="-0.222068 -0.44675 0.80486" quat="0.485288 0.154656 0.14795 0.847755" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0577406 0.0211865 0.001" pos="-0.233898 -0.434065 0.757791" quat="0.0509454 -0.0171106 -0.22711 0.972385" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.110118 0.0435349 0.001" pos="0.319714 -0.80299 0.522347" quat="0.808076 0.0901805 0.459445 -0.35748" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0961324 0.0293887 0.001" pos="-0.287552 -0.653173 0.799197" quat="0.118795 0.548452 -0.0593958 0.825566" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0555726 0.0224062 0.001" pos="-0.111279 -0.568773 0.813426" quat="0.805302 -0.404665 -0.123289 -0.415372" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.106847 0.0335261 0.001" pos="-0.182183 -0.41168 0.829809" quat="0.66713 0.103255 -0.18521 0.714124" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.12032 0.05 0.001" pos="-0.268852 -0.423052 0.791726" quat="0.390345 -0.126625 -0.259514 0.874214" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0820141 0.0306256 0.001" pos="-0.121422 -0.509827 0.870915" quat="0.889855 -0.0739574 -0.44779 0.0466066" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0901902 0.0313534 0.001" pos="-0.0101712 -0.265932 0.453786" quat="0.428742 -0.371334 0.283139 0.773384" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0585508 0.0250425 0.001" pos="0.20246 -0.779788 0.695697" quat="0.562944 -0.121233 -0.105733 -0.810689" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0702093 0.0259472 0.001" pos="0.156105 -0.852932 0.706787" quat="0.808269 0.328875 0.133825 -0.469715" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0888006 0.0396612 0.001" pos="0.265379 -0.831781 0.600062" quat="0.719167 0.155461 -0.0147356 -0.677062" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0797923 0.0278094 0.001" pos="-0.26071 -0.532882 0.766662" quat="0.288859 0.0512661 -0.138991 -0.94584" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0401456 0.0169732 0.001" pos="-0.176313 -0.377368 0.579401" quat="0.123286 0.297919 0.168799 -0.931424" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101666 0.0403691 0.001" pos="-0.00324271 -0.211767 0.619444" quat="0.582681 0.148535 -0.40943 0.686139" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0953081 0.033161 0.001" pos="-0.016623 -0.209866 0.591182" quat="0.426363 0.0888072 -0.147559 0.888006" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0575977 0.0220398 0.001" pos="0.113782 -0.741734 0.789871" quat="0.751258 0.183472 -0.551672 0.312422" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0409205 0.0162074 0.001" pos="-0.151723 -0.571692 0.790887" quat="0.767778 -0.110049 -0.177063 -0.605851" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.115006 0.05 0.001" pos="0.0544151 -0.266058 0.643936" quat="0.971442 -0.103995 -0.141878 0.159235" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0588476 0.0220202 0.001" pos="-0.29409 -0.613526 0.726659" quat="0.285263 -0.0500137 0.233832 -0.928141" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0498924 0.022437 0.001" pos="0.151847 -0.745179 0.677822" quat="0.223629 -0.270746 -0.363421 -0.862909" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.108395 0.046829 0.001" pos="0.237917 -0.817614 0.765211" quat="0.991825 -0.117282 -0.0131206 -0.0485456" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0821291 0.0351176 0.001" pos="-0.263788 -0.457722 0.767592" quat="0.34952 0.0515747 0.211576 0.911269" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0941792 0.0421216 0.001" pos="-0.072664 -0.491304 0.808396" quat="0.828488 0.315726 -0.364878 0.284234" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0965484 0.0341915 0.001" pos="0.153264 -0.897857 0.603149" quat="0.700991 0.245526 0.338448 -0.577739" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.113254 0.0429537 0.001" pos="0.370267 -0.666601 0.651693" quat="0.902436 -0.304191 -0.207329 0.223814" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113454 0.0398137 0.001" pos="0.102479 -0.845023 0.696067" quat="0.762521 -0.0270545 0.0254261 -0.645897" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0487277 0.0217739 0.001" pos="0.156822 -0.851894 0.686154" quat="0.923743 0.127454 0.0726744 -0.353798" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0792741 0.0263873 0.001" pos="0.0712257 -0.658745 0.822134" quat="0.64797 0.265538 -0.113919 0.704732" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.11943 0.0373162 0.001" pos="-0.165442 -0.525956 0.848869" quat="0.352528 -0.568595 -0.0782628 -0.73912" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0918145 0.0362604 0.001" pos="-0.178761 -0.623005 0.80448" quat="0.746142 0.0113208 -0.208169 -0.632305" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0767058 0.0234597 0.001" pos="-0.097873 -0.519821 0.854611" quat="0.919093 -0.0717028 -0.385758 0.0362912" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.073884 0.0272801 0.001" pos="-0.0136128 -0.737579 0.774415" quat="-0.00342773 -0.0738939 0.166145 -0.983323" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0658617 0.0243488 0.001" pos="0.0786611 -0.817966 0.633266" quat="0.323495 0.277027 -0.185366 -0.885577" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0748636 0.0248463 0.001" pos="-0.0773018 -0.371933 0.669084" quat="0.651619 0.339887 -0.580173 0.351096" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0489072 0.0200897 0.001" pos="-0.125604 -0.389233 0.669283" quat="0.670602 -0.235072 -0.571495 -0.410399" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101996 0.0361604 0.001" pos="-0.272655 -0.457778 0.728095" quat="0.260066 -0.0968258 -0.0896731 0.95653" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.062567 0.0254172 0.001" pos="-0.133246 -0.466823 0.823196" quat="0.782806 -0.24121 -0.479073 -0.315469" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0849937 0.0314054 0.001" pos="0.245414 -0.732473 0.744341" quat="0.836001 0.015294 -0.52859 0.146493" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0461244 0.015 0.001" pos="-0.193915 -0.556639 0.737873" quat="0.292352 0.0484417 0.192116 -0.935561" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0401462 0.0170457 0.001" pos="-0.207031 -0.570154 0.785865" quat="0.47906 -0.0326933 0.162692 -0.861953" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0529959 0.0223235 0.001" pos="-0.272649 -0.624885 0.760508" quat="0.502386 -0.0323947 -0.259643 -0.824102" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0765801 0.0306915 0.001" pos="-0.125865 -0.368983 0.703622" quat="0.712926 -0.169376 -0.664166 -0.148092" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106122 0.0366998 0.001" pos="-0.28964 -0.483473 0.766222" quat="0.20714 -0.0285067 0.438662 0.873988" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.106443 0.0319368 0.001" pos="0.0534762 -0.861716 0.777626" quat="0.650364 -0.0291871 0.0658951 -0.756197" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.071138 0.0260272 0.001" pos="0.260555 -0.810688 0.595545" quat="0.723668 -0.150245 0.312381 -0.596783" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100721 0.0369349 0.001" pos="-0.171134 -0.728655 0.730452" quat="0.727097 -0.410236 -0.00843274 -0.550423" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0849202 0.0339811 0.001" pos="-0.282478 -0.54846 0.743104" quat="0.169914 0.113619 0.240942 -0.948771" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0981166 0.0340408 0.001" pos="0.138506 -0.819105 0.809581" quat="0.774586 -0.165073 -0.586722 -0.168893" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110294 0.0491663 0.001" pos="0.253945 -0.82804 0.664754" quat="0.98488 0.0677691 0.0245547 -0.157533" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0997422 0.0444913 0.001" pos="-0.19708 -0.290643 0.561761" quat="0.458414 -0.0543348 0.376232 0.803339" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0501302 0.0194644 0.001" pos="-0.206218 -0.452592 0.715288" quat="0.360993 -0.189197 0.180709 0.895116" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0653171 0.025065 0.001" pos="0.206423 -0.789246 0.695888" quat="0.601339 0.0484203 -0.282155 -0.745946" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100049 0.0392766 0.001" pos="0.186454 -0.882468 0.623946" quat="0.559645 0.274018 0.0583418 -0.779941" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0417657 0.0168876 0.001" pos="-0.283608 -0.701267 0.661311" quat="0.408379 0.263445 0.363082 -0.794981" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0602498 0.0252601 0.001" pos="0.282491 -0.78618 0.569239" quat="0.719393 0.30931 0.230607 -0.5776" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.108114 0.0479382 0.001" pos="0.346815 -0.77423 0.664782" quat="0.950239 -0.159917 0.178708 -0.198835" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.108925 0.0379384 0.001" pos="-0.0501506 -0.75723 0.796953" quat="0.0620433 -0.0582994 0.00768512 -0.99634" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.047429 0.0174051 0.001" pos="-0.250988 -0.730407 0.672769" quat="0.722051 -0.00230929 0.325328 -0.610572" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.123009 0.0424567 0.001" pos="0.300257 -0.82175 0.719682" quat="0.781389 -0.157494 -0.361514 -0.483668" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.112469 0.05 0.001" pos="-0.161362 -0.285551 0.53034" quat="0.460992 0.0826716 0.571335 0.673965" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0831926 0.0317156 0.001" pos="-0.0959663 -0.525096 0.834802" quat="0.775278 0.45572 -0.388627 0.20058" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.113363 0.034394 0.001" pos="-0.305261 -0.661088 0.590555" quat="0.0785647 0.359768 -0.117666 -0.922252" material="leaf"/>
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
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00759865 -0.336709 0.582984" quat="0.999825 -0.0168172 -0.00817574 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220097 0.0220097 0.0251373" pos="0 0 -0.00971603" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.01413 0.01413 0.0220761" pos="0 0 0.0127772" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328533 -0.00108263 0.00143365 0.0534232" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00108263 0.00143365 0.0534232 -0.0043305 0.00573461 0.0739932" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0043305 0.00573461 0.0739932 -0.00974363 0.0129029 0.0945631" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00811152 0.0154205 0.555419" xyaxes="-0.999006 0.0445704 0 0.00347489 0.0778866 0.996956" fovy="69.4"/>
  </worldbody>
</mujoco>
