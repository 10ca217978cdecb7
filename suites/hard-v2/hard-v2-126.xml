<mujoco model="hard-v2-126">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.249532" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.249532 -0.0260694 -0.468431 0.455917" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0260694 -0.468431 0.455917 -0.116388 -0.453116 0.568924" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.116388 -0.453116 0.568924 -0.178084 -0.466945 0.629375" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.116388 -0.453116 0.568924 -0.166954 -0.395267 0.625402" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0260694 -0.468431 0.455917 -0.106639 -0.404303 0.536146" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.106639 -0.404303 0.536146 -0.141002 -0.361587 0.622229" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.106639 -0.404303 0.536146 -0.134291 -0.33404 0.579643" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.249532 -0.111559 -0.547713 0.47513" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.111559 -0.547713 0.47513 -0.170411 -0.62066 0.615694" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="-0.170411 -0.62066 0.615694 -0.268188 -0.654853 0.677404" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.170411 -0.62066 0.615694 -0.188286 -0.684709 0.703978" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.111559 -0.547713 0.47513 -0.18964 -0.64043 0.577597" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.18964 -0.64043 0.577597 -0.253659 -0.707464 0.61733" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.18964 -0.64043 0.577597 -0.21172 -0.734797 0.65672" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.249532 0.00413249 -0.666067 0.468027" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.00413249 -0.666067 0.468027 -0.0873499 -0.805555 0.602339" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0873499 -0.805555 0.602339 -0.0968787 -0.847863 0.718952" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0873499 -0.805555 0.602339 -0.0890381 -0.865827 0.65834" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0873499 -0.805555 0.602339 -0.150828 -0.861174 0.642103" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.00413249 -0.666067 0.468027 0.0575129 -0.714163 0.645045" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0575129 -0.714163 0.645045 0.0466237 -0.714247 0.782102" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0575129 -0.714163 0.645045 0.0214508 -0.744029 0.768874" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.00413249 -0.666067 0.468027 0.0105676 -0.872303 0.523072" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0105676 -0.872303 0.523072 0.0168072 -0.887026 0.522151" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0105676 -0.872303 0.523072 0.0192105 -0.886747 0.531619" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0105676 -0.872303 0.523072 0.0132537 -0.886597 0.536547" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.249532 0.0749939 -0.562149 0.386617" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0749939 -0.562149 0.386617 0.10425 -0.564787 0.483" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.10425 -0.564787 0.483 0.114339 -0.53883 0.543579" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.10425 -0.564787 0.483 0.103275 -0.550531 0.557123" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.10425 -0.564787 0.483 0.116698 -0.539846 0.53725" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0749939 -0.562149 0.386617 0.16453 -0.626885 0.424466" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.16453 -0.626885 0.424466 0.214103 -0.682754 0.416758" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.16453 -0.626885 0.424466 0.226715 -0.656896 0.405549" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.16453 -0.626885 0.424466 0.223497 -0.634939 0.474229" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0749939 -0.562149 0.386617 0.147168 -0.540819 0.455457" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.147168 -0.540819 0.455457 0.18366 -0.50433 0.514689" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.147168 -0.540819 0.455457 0.196658 -0.501717 0.475898" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.249532 0.0510545 -0.434976 0.411133" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0510545 -0.434976 0.411133 0.0661072 -0.435536 0.531379" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0661072 -0.435536 0.531379 0.0491075 -0.436704 0.60405" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0661072 -0.435536 0.531379 0.0761397 -0.387741 0.610597" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.0661072 -0.435536 0.531379 0.0562866 -0.386274 0.606751" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.0510545 -0.434976 0.411133 0.0172445 -0.364679 0.514362" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.0172445 -0.364679 0.514362 0.0462468 -0.312556 0.594432" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.0172445 -0.364679 0.514362 -0.0411563 -0.320624 0.575688" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0575129 -0.714163 0.645045 -0.0335271 -0.358915 0.621376" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0869573 0.0349071 0.001" pos="0.266026 -0.491199 0.462721" quat="0.937658 -0.27555 0.135246 0.163027" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.082196 0.0251748 0.001" pos="-0.0216241 -0.907574 0.725499" quat="0.940194 -0.0404377 -0.0412788 -0.335703" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0597767 0.0187519 0.001" pos="-0.13607 -0.322157 0.504411" quat="0.490138 -0.374816 0.0833044 0.78252" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0608861 0.0209869 0.001" pos="-0.113743 -0.372632 0.66237" quat="0.87197 -0.0106279 -0.398285 0.284471" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0779097 0.0297824 0.001" pos="-0.228133 -0.820329 0.672987" quat="0.181587 0.2225 0.221441 0.931925" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.107001 0.0451231 0.001" pos="-0.134101 -0.511321 0.732038" quat="0.806266 0.131276 -0.560057 -0.137981" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0655718 0.0227963 0.001" pos="0.0684092 -0.586504 0.583544" quat="0.425258 -0.218028 -0.362187 -0.800275" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0774359 0.0263646 0.001" pos="-0.100583 -0.40004 0.695932" quat="0.710885 -0.461816 -0.260706 -0.461953" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.041751 0.0174495 0.001" pos="0.270825 -0.636857 0.442971" quat="0.949427 0.124754 0.28285 -0.0549612" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.10717 0.0469505 0.001" pos="-0.159261 -0.571366 0.688612" quat="0.751914 0.0811252 -0.386036 -0.528224" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.118619 0.0358168 0.001" pos="-0.239325 -0.59226 0.770391" quat="0.393391 0.359981 -0.186307 0.825195" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123317 0.0373492 0.001" pos="-0.180917 -0.814304 0.656203" quat="0.610292 0.392659 -0.149155 -0.671651" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.100395 0.0396722 0.001" pos="-0.206699 -0.883799 0.550314" quat="0.00905043 0.428495 -0.363091 -0.82733" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0479391 0.0180071 0.001" pos="0.107499 -0.363054 0.579711" quat="0.932099 -0.0983486 -0.039596 0.346341" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.121709 0.0425878 0.001" pos="-0.151459 -0.270976 0.575171" quat="0.736362 -0.0545208 0.184053 0.648786" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0431819 0.0171328 0.001" pos="0.0402978 -0.658061 0.795822" quat="0.666744 0.0330046 -0.140642 0.731152" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119029 0.05 0.001" pos="0.0249528 -0.921987 0.635242" quat="0.956353 0.0956219 0.0106843 -0.275919" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0636275 0.0252493 0.001" pos="0.0405176 -0.318906 0.597366" quat="0.518876 -0.0651462 0.0553586 0.850564" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110571 0.0440764 0.001" pos="-0.0538051 -0.284366 0.658946" quat="0.844651 0.317917 -0.25407 0.347767" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0938482 0.0361745 0.001" pos="0.296564 -0.544122 0.467629" quat="0.979245 -0.00229342 0.0392542 -0.19883" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0896543 0.0314374 0.001" pos="-0.0746446 -0.287526 0.608977" quat="0.83425 0.262446 0.0701533 0.479821" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0809712 0.0250685 0.001" pos="-0.221636 -0.666554 0.74459" quat="0.667898 -0.299321 -0.52472 -0.434728" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.121871 0.0486176 0.001" pos="-0.238855 -0.319465 0.539803" quat="0.470442 -0.0555879 0.552987 0.68542" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0652474 0.0270833 0.001" pos="0.168405 -0.491833 0.504385" quat="0.915897 -0.083237 0.0761447 0.385235" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0892906 0.0313192 0.001" pos="0.210705 -0.46865 0.572678" quat="0.593768 0.470376 -0.348751 0.551868" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.124111 0.0461028 0.001" pos="-0.279672 -0.809615 0.63808" quat="0.187095 0.0145453 0.147142 0.97115" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0615517 0.0211841 0.001" pos="-0.279548 -0.715046 0.663365" quat="0.0101858 -0.158748 -0.0231457 -0.986995" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.105355 0.0451059 0.001" pos="-0.0441189 -0.239934 0.626764" quat="0.341433 0.089495 -0.151388 0.923307" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0776949 0.0321115 0.001" pos="-0.259684 -0.649332 0.748098" quat="0.139439 0.301578 0.148862 0.931369" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108483 0.0444023 0.001" pos="0.0219488 -0.983331 0.454728" quat="0.653245 0.290446 0.175692 -0.67679" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.104407 0.0461633 0.001" pos="-0.142006 -0.969544 0.596228" quat="0.713082 -0.13021 0.365865 -0.583697" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118765 0.0465073 0.001" pos="-0.0555966 -0.229654 0.554334" quat="0.731644 0.506764 0.33736 0.306717" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117361 0.05 0.001" pos="-0.0599904 -0.248686 0.632598" quat="0.311821 0.107673 -0.236579 0.913895" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.115451 0.0382265 0.001" pos="-0.188053 -0.845306 0.591566" quat="0.629402 0.441096 -0.0502012 -0.637784" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0603922 0.0191328 0.001" pos="0.08961 -0.589045 0.583965" quat="0.16344 -0.552518 0.326739 -0.749168" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0649808 0.0278904 0.001" pos="-0.242917 -0.744276 0.552123" quat="0.519397 0.396966 0.0402527 -0.755661" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.122014 0.05 0.001" pos="-0.191599 -0.27248 0.535906" quat="0.349433 -0.358683 -0.366527 0.784156" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0640432 0.0265623 0.001" pos="-0.026301 -0.427161 0.591659" quat="0.0591933 -0.00403424 -0.149297 0.987011" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0637438 0.0225703 0.001" pos="-0.204395 -0.460031 0.625405" quat="0.0597418 -0.296213 0.574661 -0.760561" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0695164 0.0224263 0.001" pos="0.11092 -0.332201 0.560454" quat="0.835289 -0.167671 0.0611466 0.520038" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0746226 0.0289321 0.001" pos="0.0354897 -0.540105 0.586007" quat="0.0912811 -0.227999 -0.335344 -0.909521" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0790417 0.0258115 0.001" pos="0.192064 -0.608551 0.550677" quat="0.424312 0.484318 -0.335713 0.687526" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0692965 0.0285138 0.001" pos="0.280907 -0.608393 0.376843" quat="0.933441 -0.115406 0.166395 0.29611" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0502901 0.0177632 0.001" pos="0.00731786 -0.681675 0.76622" quat="0.385256 0.423082 0.312083 0.758409" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110051 0.0423211 0.001" pos="-0.237743 -0.699083 0.722307" quat="0.350392 -0.572202 -0.273097 -0.689368" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0560372 0.0212574 0.001" pos="-0.113219 -0.459514 0.655433" quat="0.808412 -0.0849266 -0.577218 -0.0779576" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.109905 0.0487434 0.001" pos="0.17369 -0.365698 0.597861" quat="0.924618 0.308162 -0.0560294 0.216745" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.12054 0.0409749 0.001" pos="0.0288904 -0.473462 0.694916" quat="0.255728 -0.51954 0.12382 -0.805823" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122889 0.0487779 0.001" pos="-0.271618 -0.812731 0.530096" quat="0.625324 0.209398 0.271047 -0.701182" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0922015 0.0407487 0.001" pos="0.014133 -0.599371 0.585164" quat="0.286759 -0.0389768 -0.47016 -0.833786" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0531066 0.0213109 0.001" pos="-0.281565 -0.700616 0.679078" quat="-0.146374 0.523169 0.313952 0.778655" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.108096 0.0416273 0.001" pos="0.161611 -0.434605 0.506378" quat="0.746011 0.380786 0.342999 0.425231" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0793384 0.0321939 0.001" pos="0.276011 -0.508535 0.495891" quat="0.975747 0.19335 0.0938901 -0.0414479" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.103613 0.0336033 0.001" pos="-0.137254 -0.36145 0.531832" quat="0.121034 0.121366 -0.0286148 -0.984785" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0782427 0.024477 0.001" pos="0.130106 -0.438832 0.481371" quat="0.576557 -0.00498592 -0.0339429 0.816336" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0807398 0.0316173 0.001" pos="0.0628255 -0.623105 0.799685" quat="0.680465 -0.344353 -0.433431 0.48013" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0490984 0.0191447 0.001" pos="0.250541 -0.683586 0.453368" quat="0.932342 0.174342 -0.303815 -0.0896667" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0573146 0.0225316 0.001" pos="0.117002 -0.425819 0.656529" quat="0.87437 -0.134187 -0.309712 -0.348638" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0602544 0.0232603 0.001" pos="-0.274975 -0.663205 0.658426" quat="0.146073 0.41433 -0.0247789 0.897986" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.123219 0.05 0.001" pos="-0.0253586 -0.187817 0.55219" quat="0.649588 -0.34215 -0.23411 0.637308" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0828334 0.035964 0.001" pos="0.111148 -0.784441 0.773974" quat="0.887141 -0.166127 -0.0892058 -0.421218" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.053917 0.0203452 0.001" pos="0.125314 -0.472894 0.523366" quat="0.596061 -0.455211 -0.286349 0.596236" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.111322 0.0474246 0.001" pos="-0.125083 -0.717755 0.731116" quat="0.825275 0.369991 -0.405019 0.134113" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.057096 0.0190113 0.001" pos="-0.277801 -0.73974 0.640794" quat="0.13382 0.028398 -0.000786697 -0.990598" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0864214 0.0370246 0.001" pos="-0.189072 -0.372232 0.604725" quat="0.46224 0.169075 0.145305 0.858274" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.108879 0.0487833 0.001" pos="0.129576 -0.766242 0.817114" quat="0.958379 -0.0400456 -0.256696 -0.11838" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.101232 0.0338364 0.001" pos="0.11938 -0.758552 0.829775" quat="0.957992 -0.0592831 -0.268407 -0.0818245" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0412363 0.015089 0.001" pos="-0.0955194 -0.892025 0.680451" quat="0.692587 -0.0946035 0.174452 -0.693499" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0692055 0.0289541 0.001" pos="-0.249206 -0.765743 0.562305" quat="0.682829 0.0631651 0.369401 -0.627134" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0866267 0.0329269 0.001" pos="0.118882 -0.434128 0.532264" quat="0.27061 0.386395 0.484779 0.736518" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0436581 0.0155365 0.001" pos="0.0700459 -0.50208 0.547746" quat="0.356274 0.028825 -0.114321 0.926914" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0571348 0.0256243 0.001" pos="0.118385 -0.353914 0.607505" quat="0.956351 0.0940771 -0.0344328 0.274513" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0604189 0.0195241 0.001" pos="-0.0153519 -0.388535 0.598107" quat="0.082063 0.0465421 -0.269722 0.958306" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.121253 0.0384405 0.001" pos="0.18315 -0.704557 0.575611" quat="0.614872 -0.154488 -0.532855 -0.560475" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.071617 0.0235448 0.001" pos="0.283702 -0.614823 0.355702" quat="0.901189 0.129696 0.350814 0.219015" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0618434 0.0251985 0.001" pos="0.00536542 -0.412714 0.613201" quat="-0.0601149 -0.256566 0.292604 -0.919208" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.105027 0.0420738 0.001" pos="-0.0846191 -0.703841 0.76137" quat="0.896876 -0.357014 -0.199569 -0.168304" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0784117 0.0245501 0.001" pos="0.0859362 -0.804034 0.798703" quat="0.903916 -0.160717 -0.117996 -0.378395" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.122463 0.0432664 0.001" pos="-0.309931 -0.745107 0.682752" quat="0.225254 0.0824311 -0.0124768 -0.970727" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.065678 0.0203401 0.001" pos="-0.0359815 -0.946215 0.515803" quat="0.415549 0.154893 -0.0460649 -0.895101" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0856323 0.0349508 0.001" pos="0.079362 -0.456898 0.502466" quat="0.55911 0.200873 0.34007 0.728971" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0965072 0.0340653 0.001" pos="0.0104297 -0.876457 0.703262" quat="0.971808 -0.0334869 -0.221201 -0.0744215" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0644579 0.0269347 0.001" pos="0.0504895 -0.815596 0.768779" quat="0.797589 -0.160111 0.0271873 -0.580928" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.069895 0.0290783 0.001" pos="-0.206787 -0.313964 0.597502" quat="0.303295 -0.143383 0.0351277 0.941392" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120718 0.0460357 0.001" pos="0.158079 -0.415861 0.511983" quat="0.794346 -0.184005 -0.0155008 0.578719" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113138 0.0422522 0.001" pos="0.174996 -0.430813 0.505814" quat="0.854013 0.00857961 0.138811 0.501317" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11056 0.0386937 0.001" pos="0.14441 -0.27229 0.535956" quat="0.923121 -0.27199 0.0694695 0.262759" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0914053 0.0312985 0.001" pos="0.0581412 -0.539272 0.581605" quat="0.669801 -0.203345 0.0390988 -0.713084" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115536 0.0364123 0.001" pos="-0.102289 -0.350606 0.725934" quat="0.752808 0.408876 -0.306696 0.414774" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103255 0.0320043 0.001" pos="0.0718391 -0.664289 0.840196" quat="0.836832 -0.112964 -0.407324 0.347905" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0797203 0.0327224 0.001" pos="-0.291368 -0.764505 0.623556" quat="0.229688 0.116241 0.0669403 -0.963976" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0967883 0.0399239 0.001" pos="-0.0720734 -0.685402 0.78656" quat="0.283873 -0.0332707 -0.38169 0.878989" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0475404 0.0191491 0.001" pos="-0.166653 -0.738356 0.683565" quat="0.80274 -0.147228 0.255964 -0.518088" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0847088 0.0326492 0.001" pos="0.195383 -0.439755 0.405276" quat="0.745258 -0.147188 0.316757 0.567971" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103412 0.0402171 0.001" pos="0.189222 -0.367898 0.603886" quat="0.973046 0.194934 -0.00564174 0.123088" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0739764 0.0222952 0.001" pos="-0.0153736 -0.964683 0.506185" quat="0.550855 0.0470542 0.190154 -0.811287" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0474058 0.017519 0.001" pos="0.134334 -0.598076 0.58238" quat="0.865161 -0.0154771 -0.234948 -0.442783" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.113706 0.0386323 0.001" pos="0.168388 -0.473042 0.613951" quat="0.954389 -0.0824097 -0.230379 -0.171099" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100113 0.0390979 0.001" pos="-0.161162 -0.937874 0.696861" quat="0.464302 -0.0321852 0.157172 -0.871025" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0817791 0.0299397 0.001" pos="-0.129631 -0.758034 0.688343" quat="0.892086 -0.0429659 0.0821282 -0.442257" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0743911 0.0297463 0.001" pos="-0.169867 -0.41286 0.712997" quat="0.186242 -0.670091 -0.0523224 -0.716627" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.12188 0.0407447 0.001" pos="0.352654 -0.627214 0.440413" quat="0.954102 -0.251932 -0.147016 0.0678681" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.108022 0.0346168 0.001" pos="-0.313428 -0.666677 0.61405" quat="-0.0299042 -0.102428 0.655005 -0.748052" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0520287 0.0188535 0.001" pos="-0.243412 -0.69763 0.711441" quat="0.707223 -0.229119 -0.280195 -0.607314" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0570035 0.0186374 0.001" pos="-0.170413 -0.719713 0.705498" quat="0.705054 -0.515298 -0.394213 -0.286291" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0813141 0.024975 0.001" pos="0.234691 -0.748967 0.474444" quat="0.799126 0.00543863 -0.371777 -0.472387" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0864341 0.0342502 0.001" pos="-0.12855 -0.764023 0.61487" quat="0.882582 0.291808 -0.0720441 -0.361534" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0874205 0.0371611 0.001" pos="-0.0396296 -0.360456 0.597329" quat="0.155383 -0.036459 -0.23893 0.957831" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0578155 0.0227223 0.001" pos="0.202036 -0.552497 0.563981" quat="0.756252 -0.260236 -0.296916 -0.521728" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.117669 0.0456854 0.001" pos="0.0153149 -0.837426 0.705732" quat="0.570838 -0.156884 0.0302345 -0.805368" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0630196 0.0233512 0.001" pos="-0.231327 -0.441224 0.58349" quat="0.138553 -0.218478 -0.0484344 0.964741" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0453041 0.015 0.001" pos="-0.0551023 -0.889139 0.616039" quat="0.873373 -0.116212 0.260878 -0.394533" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.041273 0.015 0.001" pos="0.0339501 -0.679305 0.730373" quat="0.642469 0.169552 -0.182434 0.724709" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.114169 0.05 0.001" pos="-0.351019 -0.660483 0.565455" quat="0.0621587 -0.15343 -0.13629 0.97674" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0730371 0.0273432 0.001" pos="0.192113 -0.74343 0.35994" quat="0.595524 -0.19424 0.674065 -0.391483" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0542741 0.0199634 0.001" pos="-0.11953 -0.355389 0.6007" quat="0.829666 -0.0338087 -0.013513 0.557071" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0657086 0.0245303 0.001" pos="-0.0242811 -0.877179 0.723921" quat="0.970166 0.0534879 -0.114638 -0.206823" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.114991 -0.346762 0.3" quat="0.935914 0 0 -0.352228" material="board"/>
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
    <body name="avocado" pos="-0.00499096 -0.386762 0.532171" quat="0.992856 -0.0786512 -0.0897229 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185497 0.0185497 0.0261859" pos="0 0 -0.0046297" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149707 0.0149707 0.0247272" pos="0 0 0.00608837" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288156 -0.00131007 0.00146311 0.051243" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00131007 0.00146311 0.051243 -0.00524028 0.00585244 0.0736704" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00524028 0.00585244 0.0736704 -0.0117906 0.013168 0.0960978" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.026671 -0.059396 0.517446" xyaxes="-0.999982 0.00601592 0 -8.26161e-06 -0.00137327 0.999999" fovy="69.4"/>
  </worldbody>
</mujoco>
