<mujoco model="hard-v2-028">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.343781" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.343781 0.0723289 -0.558118 0.481085" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0723289 -0.558118 0.481085 0.176369 -0.532187 0.525608" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.176369 -0.532187 0.525608 0.229733 -0.52476 0.582344" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.176369 -0.532187 0.525608 0.264088 -0.542601 0.529503" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0723289 -0.558118 0.481085 0.185046 -0.541497 0.535766" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.185046 -0.541497 0.535766 0.254576 -0.510225 0.529262" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.185046 -0.541497 0.535766 0.257282 -0.556882 0.583818" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.343781 0.0491618 -0.439958 0.488495" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0491618 -0.439958 0.488495 0.129116 -0.370197 0.540481" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.129116 -0.370197 0.540481 0.212565 -0.336805 0.548206" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.129116 -0.370197 0.540481 0.169557 -0.335327 0.59788" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0491618 -0.439958 0.488495 0.113839 -0.349187 0.553402" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.113839 -0.349187 0.553402 0.121267 -0.302684 0.57901" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.113839 -0.349187 0.553402 0.119878 -0.302709 0.573141" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0491618 -0.439958 0.488495 0.0891673 -0.336011 0.531503" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0891673 -0.336011 0.531503 0.114354 -0.304525 0.535447" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0891673 -0.336011 0.531503 0.0812794 -0.300766 0.54471" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.343781 -0.0547458 -0.558003 0.458778" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0547458 -0.558003 0.458778 -0.147322 -0.57849 0.476946" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.147322 -0.57849 0.476946 -0.209431 -0.58056 0.513009" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.147322 -0.57849 0.476946 -0.210189 -0.591163 0.512033" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.147322 -0.57849 0.476946 -0.200014 -0.616949 0.481918" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0547458 -0.558003 0.458778 -0.150244 -0.541479 0.490631" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.150244 -0.541479 0.490631 -0.206639 -0.510653 0.494402" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.150244 -0.541479 0.490631 -0.219503 -0.506116 0.487506" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="0.01 -0.5 0.343781 -0.00781399 -0.32089 0.70158" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0732283 0.0275039 0.001" pos="0.216886 -0.272126 0.558512" quat="0.75748 -0.440953 0.0143945 0.481224" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.108515 0.0385219 0.001" pos="-0.293139 -0.507169 0.479593" quat="0.386237 0.064286 0.45716 0.798557" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11361 0.0493718 0.001" pos="-0.243803 -0.383272 0.51682" quat="0.559124 0.304807 0.201841 0.744133" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0445645 0.015 0.001" pos="0.0747503 -0.284582 0.601822" quat="0.154583 0.322859 0.200328 0.911995" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118637 0.0437051 0.001" pos="0.242568 -0.272213 0.5531" quat="0.977035 -0.0956798 0.0461665 0.184707" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.118033 0.0372357 0.001" pos="0.143605 -0.208046 0.488222" quat="0.721117 -0.252876 0.267343 0.587002" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.101309 0.0389967 0.001" pos="0.292623 -0.654383 0.541693" quat="0.626059 0.562665 -0.215692 -0.494909" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115326 0.05 0.001" pos="-0.282573 -0.518831 0.374168" quat="0.0750986 0.502387 0.0315814 -0.860796" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0467939 0.0155667 0.001" pos="-0.202267 -0.628928 0.539392" quat="0.604915 -0.229998 -0.20756 -0.733552" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0559104 0.0206462 0.001" pos="-0.217944 -0.518021 0.53148" quat="0.542415 0.225685 -0.00493509 0.809215" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.062791 0.0254721 0.001" pos="-0.260923 -0.55842 0.467138" quat="0.175545 -0.303131 -0.122472 0.928599" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0936974 0.040962 0.001" pos="0.310826 -0.496692 0.519886" quat="0.907661 -0.246642 0.138306 0.310146" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0546047 0.0186233 0.001" pos="-0.218985 -0.548802 0.456036" quat="0.23622 -0.267865 -0.0828146 0.930371" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0503174 0.0223217 0.001" pos="0.242794 -0.308902 0.598941" quat="0.837995 0.170771 -0.395101 0.335406" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0853616 0.0334403 0.001" pos="0.293319 -0.511216 0.436685" quat="0.76681 0.324068 0.508017 -0.221135" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0659069 0.0276927 0.001" pos="-0.206154 -0.642413 0.554123" quat="0.651356 0.0232098 -0.495623 -0.574069" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0642801 0.0206057 0.001" pos="0.273083 -0.471604 0.577812" quat="0.836368 0.250806 -0.219257 0.43533" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0427805 0.017349 0.001" pos="0.262452 -0.473889 0.485033" quat="0.689866 -0.303711 0.296646 0.586383" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0894168 0.0395403 0.001" pos="-0.24311 -0.503189 0.538597" quat="0.492165 0.142896 -0.101273 0.852701" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0717984 0.0259803 0.001" pos="0.248852 -0.36946 0.59734" quat="0.95914 -0.203553 0.0373633 -0.192924" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0838945 0.0258768 0.001" pos="-0.265325 -0.574368 0.462616" quat="0.296285 0.0564239 0.278059 -0.911984" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0539271 0.0202604 0.001" pos="0.229068 -0.278825 0.579925" quat="0.787917 0.0903726 -0.228343 0.564694" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0529744 0.0160091 0.001" pos="0.220533 -0.336058 0.486066" quat="0.849126 -0.0431067 0.514805 0.110016" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.11993 0.0499624 0.001" pos="-0.260775 -0.474891 0.362896" quat="0.0442168 -0.587457 -0.137025 0.796344" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0538177 0.019895 0.001" pos="0.204552 -0.487139 0.631718" quat="0.451013 0.372228 -0.206777 0.784395" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.113163 0.0416996 0.001" pos="-0.29581 -0.572383 0.533113" quat="0.158533 0.193118 -0.1288 0.959679" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0721873 0.0224875 0.001" pos="0.128158 -0.243694 0.517105" quat="0.638197 -0.368884 0.155349 0.657645" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.066622 0.0265218 0.001" pos="-0.26736 -0.553659 0.470043" quat="0.259379 0.141161 0.045377 -0.954325" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0898389 0.0273625 0.001" pos="0.267381 -0.324129 0.561876" quat="0.972695 -0.142856 0.164909 0.079127" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0406711 0.015 0.001" pos="-0.2404 -0.538913 0.514252" quat="0.239063 -0.136034 -0.251625 -0.927916" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0627893 0.0260555 0.001" pos="0.258833 -0.484835 0.583699" quat="0.699346 0.496383 0.138217 0.495394" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.067134 0.0206928 0.001" pos="0.178479 -0.493046 0.627242" quat="0.457854 0.336723 -0.370064 0.734875" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0904554 0.0371521 0.001" pos="0.1078 -0.273337 0.656736" quat="0.336006 0.307064 -0.0169581 0.890238" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0497498 0.0217594 0.001" pos="-0.245922 -0.600364 0.441449" quat="0.18143 -0.303052 0.177287 0.918593" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.121296 0.0433191 0.001" pos="0.350653 -0.541117 0.521619" quat="0.918464 0.316252 0.196723 -0.133071" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0453108 0.0161268 0.001" pos="0.294438 -0.512381 0.563475" quat="0.896038 -0.172267 -0.35683 0.200281" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0807032 0.0283099 0.001" pos="0.22065 -0.419938 0.520856" quat="0.726728 0.599182 -0.109231 -0.317673" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103026 0.0412301 0.001" pos="-0.18931 -0.705133 0.411853" quat="0.612839 0.355291 0.070473 -0.702304" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0733285 0.0300281 0.001" pos="-0.241066 -0.523528 0.556735" quat="0.137098 0.370502 -0.298321 0.868871" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0658798 0.0213797 0.001" pos="0.314304 -0.554948 0.591693" quat="0.890828 0.129836 -0.434823 -0.0223079" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.111123 0.0464231 0.001" pos="0.0140475 -0.237469 0.592478" quat="0.272556 0.08056 -0.00183171 0.95876" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0564946 0.0252732 0.001" pos="0.273898 -0.626408 0.585058" quat="0.705326 -0.344555 0.261961 -0.561403" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0849068 0.0290212 0.001" pos="0.301599 -0.600633 0.457981" quat="0.801611 -0.224965 0.508116 -0.220519" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0431894 0.0185142 0.001" pos="0.28252 -0.606087 0.565711" quat="0.649582 0.543055 -0.179301 -0.500985" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.087401 0.0285618 0.001" pos="0.246205 -0.61425 0.629313" quat="0.7618 0.00930251 -0.308008 -0.569829" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0452241 0.0179421 0.001" pos="0.250402 -0.469298 0.577149" quat="0.815193 0.152189 0.133227 0.542724" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0654425 0.0235676 0.001" pos="-0.187945 -0.443984 0.47565" quat="0.693981 0.00341885 0.158447 0.702335" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.113016 0.0390101 0.001" pos="-0.258763 -0.697286 0.51184" quat="0.460447 -0.28907 0.442739 -0.713028" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0637974 0.020076 0.001" pos="0.114385 -0.313322 0.641904" quat="0.217027 0.397577 -0.0155502 0.891398" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121493 0.0388602 0.001" pos="0.248689 -0.32115 0.552996" quat="0.989011 -0.118127 -0.0568334 -0.0683666" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0625366 0.0192845 0.001" pos="-0.184417 -0.639714 0.538648" quat="0.639318 -0.117856 -0.351168 -0.673842" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0949746 0.0288974 0.001" pos="0.253519 -0.268012 0.623601" quat="0.702358 0.439205 -0.150666 0.539529" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0628573 0.027962 0.001" pos="-0.199805 -0.443787 0.491436" quat="0.648516 -0.135938 -0.178353 0.727418" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0419726 0.0150124 0.001" pos="-0.247082 -0.541646 0.500178" quat="0.218607 -0.0994369 -0.0259932 -0.970385" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0582609 0.0175378 0.001" pos="-0.218941 -0.496584 0.428326" quat="0.422881 -0.381721 0.407874 0.713513" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0571704 0.0179088 0.001" pos="0.310979 -0.493664 0.553746" quat="0.90881 -0.0340569 -0.198603 0.365323" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0415833 0.0179061 0.001" pos="0.217068 -0.556377 0.626399" quat="0.536786 -0.33775 -0.306633 -0.709762" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.040058 0.0154588 0.001" pos="0.0958433 -0.271545 0.545273" quat="0.530226 0.0401363 0.538652 0.653531" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0899242 0.027833 0.001" pos="0.344175 -0.529532 0.580334" quat="0.945429 -0.18203 -0.230153 -0.141627" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100704 0.0325536 0.001" pos="0.298064 -0.568178 0.427152" quat="0.770808 0.336062 0.423314 -0.337228" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0801925 0.0262242 0.001" pos="0.247943 -0.305484 0.465568" quat="0.826987 -0.0437454 0.512909 0.226061" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10366 0.0372799 0.001" pos="0.0726326 -0.283228 0.685483" quat="0.327453 0.433407 -0.377467 0.749968" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0458162 0.0186734 0.001" pos="0.194816 -0.556719 0.612016" quat="0.473034 -0.396354 -0.275634 -0.736999" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102218 0.0321798 0.001" pos="0.28841 -0.473319 0.659487" quat="0.516003 0.60713 0.0769785 0.59934" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0965825 0.0415737 0.001" pos="0.334894 -0.482437 0.587547" quat="0.909183 -0.0738705 -0.308693 0.269513" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0875401 0.0381595 0.001" pos="0.128944 -0.232501 0.506622" quat="0.676895 -0.287283 0.234948 0.635674" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0898698 0.0324464 0.001" pos="-0.299589 -0.515256 0.549429" quat="0.123059 -0.286306 -0.27613 -0.909196" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110593 0.0422637 0.001" pos="0.34624 -0.574773 0.47265" quat="0.921689 0.124151 0.203286 -0.306187" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11198 0.0485271 0.001" pos="0.347194 -0.456856 0.572689" quat="0.901181 0.122933 -0.135076 0.393084" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0896564 0.0310683 0.001" pos="-0.310691 -0.557475 0.487707" quat="0.229706 0.107624 -0.413807 -0.874309" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102125 0.0421032 0.001" pos="0.340457 -0.478778 0.557364" quat="0.840043 -0.386522 -0.039769 0.378612" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.10068 0.0303283 0.001" pos="0.334933 -0.567273 0.61756" quat="0.873891 0.206221 -0.439836 -0.0182367" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0628401 0.0263898 0.001" pos="0.266554 -0.46678 0.573231" quat="0.851035 -0.107055 -0.360517 0.366479" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0907997 0.0393789 0.001" pos="0.303018 -0.542148 0.434165" quat="0.7195 -0.449885 0.449936 0.278352" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0508489 0.0179475 0.001" pos="0.202807 -0.512007 0.639954" quat="0.310562 0.460485 -0.307014 0.772818" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0746002 0.0334358 0.001" pos="-0.258932 -0.45573 0.545555" quat="0.400573 0.308795 -0.151233 0.849303" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0597126 0.01881 0.001" pos="-0.22281 -0.533767 0.425409" quat="-0.232249 0.439362 -0.520053 -0.694671" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.040146 0.015 0.001" pos="0.0859516 -0.281042 0.547925" quat="0.286888 -0.350078 -0.329729 0.828504" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0635151 0.0235603 0.001" pos="0.243779 -0.37091 0.492486" quat="0.881555 0.212785 0.324693 -0.26862" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0789835 0.0339078 0.001" pos="-0.196047 -0.69907 0.436385" quat="0.718105 0.0736731 0.272051 -0.636306" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.122958 0.0423777 0.001" pos="0.254142 -0.404514 0.450933" quat="0.845415 -0.333254 0.41509 -0.0437666" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0632841 0.0206254 0.001" pos="0.296667 -0.491804 0.602312" quat="0.835743 0.230404 -0.00392166 0.49843" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0520606 0.0168693 0.001" pos="0.240477 -0.586408 0.569049" quat="0.842695 -0.147879 0.0167884 -0.517412" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0934492 0.0283979 0.001" pos="-0.285441 -0.542422 0.447102" quat="0.124261 -0.350558 -0.177551 0.911122" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0609436 0.0201171 0.001" pos="0.255759 -0.602589 0.54543" quat="0.849736 -0.0836188 -0.0877456 -0.513087" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0594406 0.0266284 0.001" pos="0.307774 -0.487944 0.546606" quat="0.90553 -0.0543046 -0.151837 0.392443" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0554081 0.0243601 0.001" pos="0.274436 -0.499633 0.538027" quat="0.949466 0.0694659 0.245351 0.183006" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11842 0.0398627 0.001" pos="-0.313563 -0.57314 0.446201" quat="0.0399998 0.306514 -0.669119 -0.675818" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0684847 0.0233981 0.001" pos="0.22001 -0.283169 0.557861" quat="0.895795 0.0847958 0.286834 0.328765" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124132 0.0421673 0.001" pos="0.344351 -0.448402 0.580866" quat="0.900456 0.0456215 0.0336307 0.431238" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.103984 0.0333693 0.001" pos="0.225159 -0.23234 0.499969" quat="0.384489 -0.659244 -0.378234 0.523931" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0724145 0.0260505 0.001" pos="-0.22325 -0.659872 0.548156" quat="0.47248 -0.325642 -0.278665 -0.770108" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0955247 0.0356062 0.001" pos="0.212532 -0.26451 0.535752" quat="0.88342 -0.37999 0.0549504 0.268622" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115488 0.05 0.001" pos="0.267666 -0.3855 0.523235" quat="0.719353 0.254976 0.247825 0.596742" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0942505 0.0398079 0.001" pos="0.293297 -0.483928 0.589161" quat="0.895936 -0.172689 -0.354132 0.205106" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0714371 0.0216857 0.001" pos="-0.199872 -0.615708 0.583975" quat="0.488279 -0.489915 -0.253687 -0.676173" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0745649 0.0323975 0.001" pos="-0.239901 -0.500752 0.539916" quat="0.574159 -0.0154882 -0.282351 0.768361" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0524655 0.0170532 0.001" pos="0.244719 -0.469943 0.484413" quat="0.564478 -0.489382 0.0350787 0.663807" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.057152 0.0186323 0.001" pos="0.225723 -0.276006 0.51165" quat="0.752626 -0.157273 0.210417 0.603775" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0928767 0.0402082 0.001" pos="-0.273427 -0.558888 0.494913" quat="0.163935 0.11283 0.220634 0.954838" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.113992 0.0421853 0.001" pos="-0.274172 -0.689143 0.487366" quat="0.496958 -0.0456636 0.275502 -0.821612" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0708254 0.0274924 0.001" pos="-0.226427 -0.439814 0.43382" quat="0.558774 -0.380487 0.0598375 0.734452" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0664693 0.0265549 0.001" pos="0.050843 -0.283467 0.592043" quat="0.294139 0.0714248 -0.349174 0.886825" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0723842 0.0265995 0.001" pos="0.117743 -0.284714 0.658625" quat="0.384035 0.583352 -0.261963 0.666028" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118183 0.0469979 0.001" pos="-0.241549 -0.469006 0.575425" quat="0.535388 0.287134 -0.0230678 0.793966" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.116575 0.0451996 0.001" pos="-0.281967 -0.483269 0.534809" quat="0.452992 0.148436 0.0952881 0.873891" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0874599 0.0341194 0.001" pos="-0.234431 -0.686293 0.495809" quat="0.441849 0.386708 -0.453984 -0.670167" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0504879 0.0175211 0.001" pos="0.218169 -0.37443 0.617793" quat="0.932884 -0.029659 -0.152648 -0.324878" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0778757 0.0264728 0.001" pos="-0.236593 -0.524936 0.567165" quat="0.413555 0.397812 0.0309895 0.818387" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0533377 0.0236518 0.001" pos="-0.233241 -0.648116 0.486909" quat="0.487291 0.232381 -0.0685296 -0.838958" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.104592 0.0385519 0.001" pos="0.190782 -0.298962 0.658268" quat="0.875781 0.196661 -0.398509 0.188477" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0726632 0.0325666 0.001" pos="-0.248927 -0.521186 0.411814" quat="0.314678 0.399149 0.455368 -0.730957" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0425281 0.0158203 0.001" pos="0.249247 -0.337479 0.592517" quat="0.904223 -0.0345662 -0.425052 -0.0227279" material="leaf"/>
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
    <body name="avocado" pos="0.0201656 -0.340117 0.575133" quat="0.986404 -0.0674219 -0.149869 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214216 0.0214216 0.0275916" pos="0 0 -0.00639711" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0162437 0.0162437 0.0255761" pos="0 0 0.00841264" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0319887 0.00122794 0.000185362 0.0648082" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00122794 0.000185362 0.0648082 0.00491175 0.000741448 0.0976276" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00491175 0.000741448 0.0976276 0.0110514 0.00166826 0.130447" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0229548 -0.0334357 0.579749" xyaxes="-0.993665 -0.112382 0 0.00911651 -0.080607 0.996704" fovy="69.4"/>
  </worldbody>
</mujoco>
