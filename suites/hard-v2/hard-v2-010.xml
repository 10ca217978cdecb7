<mujoco model="hard-v2-010">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.308886" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.308886 0.0937485 -0.511294 0.479827" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0937485 -0.511294 0.479827 0.180404 -0.545564 0.548164" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.180404 -0.545564 0.548164 0.247084 -0.534229 0.598409" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.180404 -0.545564 0.548164 0.235363 -0.59049 0.582492" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0937485 -0.511294 0.479827 0.221819 -0.500402 0.528667" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.221819 -0.500402 0.528667 0.289456 -0.5083 0.587111" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.221819 -0.500402 0.528667 0.328501 -0.499328 0.515363" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.221819 -0.500402 0.528667 0.301072 -0.540474 0.581672" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.308886 -0.000962149 -0.428613 0.471509" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.000962149 -0.428613 0.471509 -0.0795583 -0.376611 0.572726" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0795583 -0.376611 0.572726 -0.116255 -0.293287 0.605224" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0795583 -0.376611 0.572726 -0.17149 -0.352099 0.610377" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.000962149 -0.428613 0.471509 0.013904 -0.32388 0.522038" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.013904 -0.32388 0.522038 -0.0119441 -0.24294 0.539693" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.013904 -0.32388 0.522038 0.0580399 -0.265451 0.562168" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.013904 -0.32388 0.522038 0.040111 -0.269208 0.581384" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.308886 -0.0919828 -0.532397 0.539765" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0919828 -0.532397 0.539765 -0.15489 -0.605872 0.675323" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.15489 -0.605872 0.675323 -0.193114 -0.67084 0.74259" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.15489 -0.605872 0.675323 -0.188949 -0.682963 0.73593" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0919828 -0.532397 0.539765 -0.112348 -0.540271 0.723265" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.112348 -0.540271 0.723265 -0.168157 -0.570523 0.819382" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.112348 -0.540271 0.723265 -0.167882 -0.516378 0.826826" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0919828 -0.532397 0.539765 -0.160804 -0.48977 0.673619" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.160804 -0.48977 0.673619 -0.218371 -0.50587 0.76033" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.160804 -0.48977 0.673619 -0.236224 -0.51257 0.761851" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.160804 -0.48977 0.673619 -0.159467 -0.465397 0.794833" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.308886 -0.0180184 -0.60409 0.501564" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0180184 -0.60409 0.501564 0.00995142 -0.685517 0.621579" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.00995142 -0.685517 0.621579 0.0358062 -0.712149 0.717215" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.00995142 -0.685517 0.621579 0.0383382 -0.765375 0.679865" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0180184 -0.60409 0.501564 -0.0961732 -0.656433 0.601973" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.0961732 -0.656433 0.601973 -0.170781 -0.671865 0.67643" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.0961732 -0.656433 0.601973 -0.130162 -0.67245 0.704389" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="-0.160396 -0.482326 0.710639 0.0887369 -0.327537 0.676767" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.087066 0.0354189 0.001" pos="-0.17481 -0.306201 0.694756" quat="0.166054 0.636454 0.184122 0.730378" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0888438 0.0323462 0.001" pos="-0.107699 -0.542068 0.894289" quat="0.874236 0.02265 -0.460426 0.15234" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.082301 0.0252794 0.001" pos="-0.309562 -0.488385 0.732119" quat="0.105494 -0.131882 0.108457 0.979651" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0411367 0.015 0.001" pos="-0.153841 -0.678564 0.776861" quat="0.82638 -0.363349 -0.31467 -0.293352" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.121591 0.044667 0.001" pos="-0.213141 -0.304193 0.498373" quat="0.175726 -0.435591 -0.127888 0.873513" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0913622 0.0328628 0.001" pos="-0.223239 -0.390397 0.533714" quat="0.306198 0.211884 0.46207 -0.804885" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0981532 0.0319483 0.001" pos="0.140622 -0.232101 0.493603" quat="0.926683 -0.108714 0.2977 0.202024" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100559 0.0349049 0.001" pos="-0.0289839 -0.818044 0.609521" quat="0.521192 -0.0531223 0.401511 -0.751216" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116044 0.05 0.001" pos="-0.165598 -0.334593 0.799842" quat="0.686316 0.0746733 0.0506733 0.721683" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.118903 0.0492244 0.001" pos="0.310777 -0.541558 0.681731" quat="0.882674 0.0498594 -0.406828 0.229981" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0724904 0.0296457 0.001" pos="-0.137564 -0.748504 0.645203" quat="0.657115 -0.0691434 -0.0341397 -0.749836" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0936288 0.0407611 0.001" pos="-0.0447557 -0.821182 0.72207" quat="0.313841 -0.137973 -0.217184 -0.913947" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104901 0.0379754 0.001" pos="0.307527 -0.532027 0.519509" quat="0.977908 -0.0373885 0.163686 0.124518" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0831808 0.0303593 0.001" pos="-0.254384 -0.666159 0.627146" quat="-0.0203732 -0.245898 -0.185742 0.951114" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0405243 0.0180995 0.001" pos="0.0563415 -0.661932 0.714677" quat="0.800133 0.320791 -0.0378441 0.505418" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0470531 0.0201521 0.001" pos="-0.247287 -0.553291 0.715287" quat="0.422793 0.204937 -0.0653318 -0.880329" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.100496 0.041501 0.001" pos="-0.0896125 -0.503952 0.910842" quat="0.887502 0.226234 -0.370313 0.155008" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0557034 0.0216831 0.001" pos="-0.232541 -0.544102 0.819784" quat="0.2033 0.0375922 0.0644054 -0.976272" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.09959 0.042312 0.001" pos="-0.115865 -0.70338 0.763071" quat="0.739443 -0.356275 -0.407198 -0.400602" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0416481 0.015 0.001" pos="0.300424 -0.542197 0.63829" quat="0.297224 -0.637138 -0.280898 -0.653307" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0460665 0.0184738 0.001" pos="-0.149907 -0.69454 0.729149" quat="0.614585 -0.541473 -0.245571 -0.518447" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.113702 0.048061 0.001" pos="-0.205199 -0.229737 0.589036" quat="0.554491 0.248152 0.44422 0.658505" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0627367 0.0193788 0.001" pos="-0.14967 -0.732074 0.734327" quat="0.799176 0.348623 -0.175259 -0.457236" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117507 0.0379119 0.001" pos="-0.167196 -0.333215 0.799934" quat="0.656096 0.200929 0.186031 0.703248" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103933 0.0402377 0.001" pos="-0.0612616 -0.811528 0.69324" quat="0.233106 -0.250012 0.37138 -0.863268" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0978565 0.0355982 0.001" pos="-0.240897 -0.487852 0.837442" quat="0.409058 -0.0226975 -0.285321 0.866457" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.109607 0.0401293 0.001" pos="-0.103673 -0.675751 0.768611" quat="0.49319 -0.653439 -0.309754 -0.483564" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0867416 0.0305651 0.001" pos="0.207849 -0.645594 0.506504" quat="0.722904 -0.182349 0.470548 -0.471957" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10548 0.0398763 0.001" pos="0.389029 -0.597219 0.479736" quat="0.824863 -0.266076 0.306249 -0.39372" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.077757 0.0269297 0.001" pos="-0.0695285 -0.464998 0.804738" quat="0.989033 0.0856557 -0.117565 0.0255851" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0817175 0.0349793 0.001" pos="-0.221513 -0.593674 0.728248" quat="0.514017 -0.333472 0.433772 -0.660625" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0916162 0.0385413 0.001" pos="0.306833 -0.465647 0.546578" quat="0.895696 -0.0623921 0.223105 0.379554" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0890765 0.028509 0.001" pos="0.273071 -0.599985 0.614656" quat="0.663287 -0.275756 -0.0339952 -0.694877" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0404101 0.0176608 0.001" pos="-0.201359 -0.541146 0.786306" quat="0.827574 0.132202 -0.469682 -0.277565" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100138 0.0333572 0.001" pos="-0.0546254 -0.756664 0.683713" quat="0.858521 0.0867175 -0.233568 -0.448183" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112397 0.05 0.001" pos="-0.239146 -0.612012 0.7962" quat="0.276982 -0.239337 0.519852 -0.77185" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.120907 0.0475093 0.001" pos="-0.052572 -0.809161 0.742402" quat="0.425381 0.0548313 -0.401269 -0.809338" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0756685 0.0324745 0.001" pos="-0.171004 -0.645449 0.770179" quat="0.55174 -0.249448 0.427888 -0.671022" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.068499 0.0276156 0.001" pos="0.269689 -0.537142 0.662936" quat="0.131666 -0.603571 0.116497 -0.777686" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0687947 0.0256364 0.001" pos="-0.210473 -0.746338 0.685513" quat="0.609092 0.0239687 0.468752 -0.6393" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0511995 0.022556 0.001" pos="-0.267989 -0.460559 0.745598" quat="0.392056 0.0039134 0.00492912 0.91992" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119046 0.0384592 0.001" pos="-0.232804 -0.375483 0.502284" quat="-0.152315 0.357886 -0.487102 -0.781953" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0759747 0.0326692 0.001" pos="-0.123226 -0.63064 0.729772" quat="0.547653 0.55315 -0.227729 0.585013" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0463288 0.0190772 0.001" pos="0.0969659 -0.707703 0.718187" quat="0.931746 0.361207 0.00572289 0.036687" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0810352 0.0284844 0.001" pos="0.0883421 -0.639487 0.75161" quat="0.861369 0.177674 -0.112513 0.462403" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0451312 0.0175794 0.001" pos="-0.169253 -0.627979 0.714879" quat="0.400837 0.119509 0.0527475 0.906788" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0504295 0.0191825 0.001" pos="0.322507 -0.53159 0.55281" quat="0.931293 -0.0435741 -0.239002 -0.271426" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.07308 0.0277845 0.001" pos="0.257036 -0.479919 0.530509" quat="0.707422 -0.540296 -0.0521222 0.452678" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0682583 0.0205263 0.001" pos="-0.130452 -0.717584 0.740113" quat="0.866233 -0.266335 0.0349248 -0.421292" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0438342 0.0184946 0.001" pos="-0.140763 -0.726964 0.691396" quat="0.483692 0.367816 -0.496422 -0.619935" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102353 0.0403246 0.001" pos="0.314265 -0.489063 0.676711" quat="0.631488 0.470947 -0.314317 0.529752" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0546314 0.0201783 0.001" pos="0.342153 -0.538119 0.552725" quat="0.882793 0.314768 0.171415 -0.303669" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0968983 0.0325392 0.001" pos="0.337884 -0.60815 0.572763" quat="0.846223 0.0172565 0.064981 -0.52857" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0654542 0.0217746 0.001" pos="0.281175 -0.584922 0.642332" quat="0.496078 -0.397689 -0.199899 -0.745513" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0537391 0.023077 0.001" pos="-0.172872 -0.302415 0.570203" quat="0.537039 -0.15831 0.170538 0.810829" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0478652 0.0210265 0.001" pos="0.221263 -0.522513 0.647033" quat="0.55176 0.337334 -0.540963 0.537705" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.115224 0.0423273 0.001" pos="0.3043 -0.388031 0.594854" quat="0.823193 0.0115894 -0.155217 0.54601" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0977826 0.0311023 0.001" pos="-0.184008 -0.26814 0.684633" quat="0.459335 0.483232 0.0644666 0.742525" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0778644 0.0341203 0.001" pos="-0.152916 -0.375889 0.783119" quat="0.695538 0.22891 0.188678 0.654391" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0700506 0.0258913 0.001" pos="-0.0527727 -0.236558 0.472578" quat="0.291875 -0.355088 0.179791 0.869711" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0409204 0.015 0.001" pos="-0.198674 -0.495095 0.783169" quat="0.155355 -0.253253 -0.475033 0.828295" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107144 0.0426914 0.001" pos="-0.169373 -0.643387 0.857103" quat="0.722073 0.261746 -0.545111 0.336085" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109293 0.0344044 0.001" pos="-0.204996 -0.564088 0.639485" quat="0.424397 -0.142251 -0.311723 0.838141" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.121381 0.049066 0.001" pos="-0.100001 -0.647999 0.77584" quat="0.782594 -0.198441 -0.586428 -0.0653497" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0560754 0.0180528 0.001" pos="-0.169443 -0.327645 0.608239" quat="0.0338817 0.116208 -0.191416 0.974016" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112138 0.0383983 0.001" pos="0.0285184 -0.602927 0.775262" quat="0.6952 -0.0346755 -0.427204 0.577054" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0716224 0.0233336 0.001" pos="-0.15869 -0.595403 0.731839" quat="0.467477 0.341757 0.232364 0.781456" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0708812 0.0236744 0.001" pos="0.360042 -0.566894 0.525103" quat="0.858757 -0.325365 0.394716 -0.0295617" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0491484 0.0209116 0.001" pos="0.00976837 -0.222146 0.556364" quat="0.541675 0.0882995 0.327716 0.769021" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0525318 0.0228067 0.001" pos="-0.0652522 -0.711328 0.637741" quat="0.862406 0.129373 -0.25914 -0.415169" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0902227 0.0317003 0.001" pos="-0.0466656 -0.247194 0.556048" quat="0.854161 -0.144846 0.10783 0.487648" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0468052 0.0168415 0.001" pos="0.335182 -0.537554 0.55756" quat="0.907616 0.214833 0.190975 -0.305957" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0833491 0.027693 0.001" pos="0.232652 -0.682482 0.547812" quat="0.695724 0.0467601 0.207302 -0.686154" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0750405 0.028286 0.001" pos="0.293746 -0.57196 0.520061" quat="0.884654 0.0436853 0.144454 -0.441148" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.07034 0.0225019 0.001" pos="-0.0246337 -0.218883 0.592548" quat="0.365348 -0.0558385 -0.405552 0.836021" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123145 0.0453776 0.001" pos="-0.187885 -0.552535 0.724109" quat="0.508498 -0.111919 -0.422104 0.742113" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.112555 0.0429852 0.001" pos="-0.0689053 -0.687488 0.780037" quat="0.226998 0.222976 -0.462827 0.827372" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0849791 0.0270319 0.001" pos="-0.107969 -0.222015 0.5356" quat="0.680325 -0.28035 0.25295 0.628154" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116676 0.0476423 0.001" pos="0.321332 -0.591294 0.490526" quat="0.937191 0.0987374 0.321956 -0.090935" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.110359 0.0494363 0.001" pos="-0.0894893 -0.527754 0.896328" quat="0.8693 -0.0210465 -0.470857 0.14889" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0687967 0.0283321 0.001" pos="0.00751017 -0.649264 0.761532" quat="0.570829 0.12632 -0.372718 0.72061" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0850388 0.0365611 0.001" pos="0.305919 -0.588292 0.517036" quat="0.927074 0.204856 0.298547 -0.0971449" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0871934 0.0310372 0.001" pos="0.0764087 -0.783908 0.587996" quat="0.799707 -0.35355 0.445828 -0.191595" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0514064 0.0166966 0.001" pos="-0.224118 -0.448492 0.761953" quat="0.527524 0.321865 0.0140662 0.786081" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0744935 0.0242081 0.001" pos="-0.196729 -0.616079 0.702404" quat="0.314573 0.0912373 0.108141 0.938629" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0777769 0.0266485 0.001" pos="-0.255252 -0.651834 0.78481" quat="-0.112985 0.327745 0.603939 0.717688" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0575367 0.0221683 0.001" pos="-0.105711 -0.243506 0.555124" quat="0.7406 -0.123554 0.363648 0.551367" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.120103 0.05 0.001" pos="-0.289763 -0.452655 0.803894" quat="0.0650542 0.120428 -0.000292682 0.990588" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0583718 0.0216959 0.001" pos="-0.258678 -0.692104 0.717437" quat="0.194251 0.124413 0.286917 -0.929767" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0767035 0.0316531 0.001" pos="-0.230276 -0.632409 0.817099" quat="0.277439 0.469476 -0.0482103 0.836837" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0688432 0.0305034 0.001" pos="-0.0958438 -0.235151 0.551165" quat="0.770857 -0.120413 0.319251 0.537921" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0772214 0.0286505 0.001" pos="-0.190872 -0.759564 0.684614" quat="0.699691 0.0023282 0.395658 -0.594879" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0516424 0.0203912 0.001" pos="-0.224572 -0.53523 0.802585" quat="0.122414 0.0791556 0.0325789 -0.988781" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.090898 0.0311064 0.001" pos="-0.21125 -0.73421 0.683779" quat="0.29279 0.129202 -0.225248 -0.920241" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0791263 0.0306333 0.001" pos="-0.228794 -0.42416 0.805878" quat="0.59057 0.30961 -0.0191243 0.744985" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.109366 0.0466144 0.001" pos="-0.196187 -0.630541 0.843072" quat="0.546136 -0.16356 -0.083759 -0.817293" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0984211 0.0391081 0.001" pos="-0.236069 -0.622187 0.761073" quat="0.676318 -0.0274314 -0.038677 -0.735082" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0747716 0.0238854 0.001" pos="0.132504 -0.300606 0.550283" quat="0.939441 -0.329139 0.0286772 -0.0910792" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0480283 0.0205021 0.001" pos="-0.176334 -0.680901 0.797649" quat="0.748904 -0.198028 -0.616442 -0.141164" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0853199 0.0359991 0.001" pos="-0.0955894 -0.393514 0.778947" quat="0.905137 -0.0203922 -0.054139 0.421166" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108694 0.0358383 0.001" pos="-0.0816161 -0.781244 0.728706" quat="0.826943 0.0299573 -0.180042 -0.531839" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0730384 0.028441 0.001" pos="-0.308169 -0.488658 0.722325" quat="0.195882 -0.0923261 0.479305 0.850513" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0584774 0.0214759 0.001" pos="-0.170966 -0.279577 0.562484" quat="0.165415 -0.27919 0.0435519 0.944878" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.109324 0.0462894 0.001" pos="-0.0877159 -0.588956 0.912365" quat="0.901505 -0.10394 -0.400015 -0.128349" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.041369 0.0156217 0.001" pos="0.305725 -0.454216 0.501562" quat="0.721883 0.462089 0.428263 0.28627" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0693324 0.0270335 0.001" pos="0.0412249 -0.640825 0.761886" quat="0.717199 0.133236 -0.251084 0.636262" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0742206 0.0320076 0.001" pos="-0.199326 -0.733902 0.684896" quat="0.580529 0.290179 0.0440154 -0.759503" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0510517 0.0206693 0.001" pos="0.0117617 -0.75962 0.6525" quat="0.627518 0.241866 -0.275647 -0.686834" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0453028 0.0195639 0.001" pos="-0.164479 -0.629456 0.817132" quat="0.661766 0.268873 -0.284382 -0.639453" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.103514 0.032492 0.001" pos="0.285533 -0.432937 0.678074" quat="0.696953 0.0111625 -0.546196 0.464545" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0557428 0.0179285 0.001" pos="-0.185882 -0.329711 0.54922" quat="0.427427 -0.191725 0.519347 0.714721" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0901683 0.0344295 0.001" pos="0.301728 -0.480702 0.532529" quat="0.737858 0.540339 0.398204 0.0709393" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0413512 0.0165185 0.001" pos="0.304249 -0.560205 0.58045" quat="0.801919 0.191739 -0.111301 -0.554774" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.071396 0.0292642 0.001" pos="-0.257449 -0.687997 0.691445" quat="0.116963 0.194248 -0.181563 -0.956881" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0427982 0.0167452 0.001" pos="-0.221438 -0.670743 0.648623" quat="0.0327853 -0.246379 0.0889497 0.964526" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0898802 0.0395115 0.001" pos="-0.197106 -0.594796 0.713348" quat="0.378091 0.156158 0.150989 0.899924" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0652309 0.0277559 0.001" pos="0.249423 -0.514369 0.627203" quat="0.700597 0.10304 -0.698726 0.101632" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0593912 0.0222852 0.001" pos="-0.177174 -0.50714 0.851951" quat="0.495406 0.403675 0.0741403 0.765586" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0542411 0.0201694 0.001" pos="0.329287 -0.502588 0.632297" quat="0.819049 0.181395 -0.354946 0.412635" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.088901 0.0330194 0.001" pos="-0.248254 -0.644032 0.619172" quat="0.123916 -0.219761 -0.00406447 0.967643" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0823322 0.0358236 0.001" pos="-0.16318 -0.256002 0.531825" quat="0.461181 -0.172944 0.526258 0.693148" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.111663 0.0478417 0.001" pos="-0.106354 -0.75596 0.778237" quat="0.834446 0.382341 -0.291863 -0.268944" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0442807 0.015 0.001" pos="-0.210873 -0.453412 0.715683" quat="0.260963 0.0808582 -0.000539694 0.961956" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0802818 0.0326201 0.001" pos="-0.292662 -0.58269 0.7306" quat="0.406141 0.197196 -0.0292184 -0.891801" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0902695 0.0334621 0.001" pos="-0.217759 -0.656825 0.789236" quat="0.492129 0.0983139 0.074883 -0.861705" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0903056 0.0326758 0.001" pos="-0.187408 -0.251859 0.601099" quat="0.566627 -0.2556 -0.279778 0.73166" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.09823 0.0346208 0.001" pos="-0.198207 -0.596824 0.638333" quat="0.298488 0.00162518 -0.132431 0.945179" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0671836 0.024435 0.001" pos="-0.201246 -0.586652 0.853333" quat="0.511562 -0.187939 -0.00722634 -0.83841" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.064651 0.0285117 0.001" pos="0.0877527 -0.802325 0.633047" quat="0.83046 0.367987 0.142925 -0.393057" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0710698 0.0238626 0.001" pos="-0.101522 -0.620193 0.822724" quat="0.712956 -0.504863 0.0178189 -0.486301" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0703932 0.0242224 0.001" pos="-0.0236185 -0.774097 0.72645" quat="0.218935 -0.353811 -0.127441 -0.900358" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.061417 0.0191339 0.001" pos="-0.0107815 -0.823122 0.671144" quat="0.400808 0.136041 -0.162932 -0.891234" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.072851 0.0235327 0.001" pos="-0.168454 -0.751642 0.718493" quat="0.79685 0.0733866 0.117957 -0.587989" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0513515 0.0228043 0.001" pos="-0.0735218 -0.240619 0.54214" quat="0.0782324 0.0677937 0.350447 0.930844" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0691521 0.0306867 0.001" pos="0.257587 -0.560281 0.634314" quat="0.581549 -0.284659 -0.300886 -0.700169" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0944618 0.0317978 0.001" pos="0.118439 -0.750288 0.656408" quat="0.958714 0.134635 0.0239427 -0.249335" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0971357 0.0372247 0.001" pos="0.0599295 -0.259024 0.674103" quat="0.171709 0.692056 -0.129554 0.68905" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0826476 0.0253404 0.001" pos="-0.0147311 -0.21692 0.521557" quat="0.504897 -0.223388 -0.140947 0.821773" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.11431 0.0433343 0.001" pos="-0.259291 -0.758634 0.674518" quat="0.424802 0.252304 0.107173 -0.862786" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0420019 0.0178803 0.001" pos="-0.142946 -0.707264 0.747226" quat="0.930379 -0.0257667 -0.168766 -0.32442" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.122104 0.0498061 0.001" pos="0.38091 -0.547459 0.499772" quat="0.942864 0.0939799 0.260401 -0.185381" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0662019 0.0211434 0.001" pos="-0.255534 -0.569829 0.733385" quat="0.321157 0.350111 -0.491909 -0.729593" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.114575 0.0493327 0.001" pos="0.0848743 -0.828455 0.696322" quat="0.783261 0.288777 -0.129953 -0.534998" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0882437 0.0385458 0.001" pos="0.193456 -0.638425 0.650255" quat="0.51196 -0.345831 -0.238058 -0.749417" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0426151 0.015 0.001" pos="0.0473207 -0.808033 0.643205" quat="0.726009 0.237682 0.224193 -0.605108" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0477206 0.0213571 0.001" pos="-0.24594 -0.460075 0.792314" quat="0.601913 0.202758 -0.18833 0.74908" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.042386 0.0161688 0.001" pos="0.341473 -0.556018 0.543999" quat="0.923039 -0.0040025 0.356239 -0.145177" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0587811 0.0248847 0.001" pos="-0.248971 -0.461279 0.698679" quat="0.260917 0.0197531 0.374552 0.889518" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.10363 0.0434885 0.001" pos="-0.0846459 -0.741934 0.701363" quat="0.78801 -0.0843888 -0.379831 -0.477124" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.10383 0.0328726 0.001" pos="-0.261874 -0.419072 0.753334" quat="0.267873 -0.0120628 -0.335798 0.902961" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0420847 0.015 0.001" pos="-0.192969 -0.434973 0.719158" quat="0.462493 0.02093 -0.0507843 0.88492" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0704037 0.0309056 0.001" pos="-0.0959612 -0.535648 0.858521" quat="0.898769 -0.0903292 -0.41284 -0.116698" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0743666 0.0319502 0.001" pos="0.265238 -0.455368 0.573184" quat="0.830654 0.0208934 0.103052 0.546771" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.12202 0.0439902 0.001" pos="-0.289424 -0.393513 0.781727" quat="0.506532 0.0649985 -0.138393 0.848556" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0700766 0.0255168 0.001" pos="-0.217572 -0.642675 0.794343" quat="0.279948 0.450816 -0.232799 0.814984" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.056785 0.0215674 0.001" pos="0.318859 -0.604188 0.553792" quat="0.789669 -0.0177156 0.258394 -0.556184" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.102005 0.0357261 0.001" pos="-0.230511 -0.606776 0.690131" quat="0.525893 0.221182 -0.195255 -0.797741" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0690203 0.0298499 0.001" pos="0.0602255 -0.737395 0.576688" quat="0.786332 0.419009 0.12028 -0.437773" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.043114 0.015 0.001" pos="-0.206315 -0.33485 0.56717" quat="0.28354 -0.346371 0.269507 0.852642" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0897976 0.0323692 0.001" pos="0.264211 -0.616402 0.656117" quat="0.777757 -0.0706376 -0.333334 -0.528197" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.0965398 0.0385682 0.001" pos="0.407865 -0.43648 0.562188" quat="0.923088 0.0605992 -0.206468 0.31876" material="leaf"/>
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
    <body name="avocado" pos="0.0475427 -0.338076 0.560159" quat="0.987946 -0.0839949 0.130033 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206377 0.0206377 0.0259757" pos="0 0 -0.000245398" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0203897 0.0203897 0.0258984" pos="0 0 0.000322715" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0242211 0.00106786 -0.00109585 0.0572648" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00106786 -0.00109585 0.0572648 0.00427144 -0.00438339 0.0903085" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00427144 -0.00438339 0.0903085 0.00961074 -0.00986262 0.123352" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0865568 0.0305509 0.601956" xyaxes="-0.998838 0.0481867 0 -0.0031056 -0.0643744 0.997921" fovy="69.4"/>
  </worldbody>
</mujoco>
