<mujoco model="hard-v2-038">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.2989" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.2989 -0.0374336 -0.418484 0.510684" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0374336 -0.418484 0.510684 0.00307337 -0.383997 0.664934" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.00307337 -0.383997 0.664934 0.05738 -0.326454 0.724432" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.00307337 -0.383997 0.664934 0.0395083 -0.38228 0.784005" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.00307337 -0.383997 0.664934 -0.0201618 -0.337234 0.752601" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0374336 -0.418484 0.510684 -0.029221 -0.409489 0.651161" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.029221 -0.409489 0.651161 -0.0203047 -0.423591 0.74562" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.029221 -0.409489 0.651161 -0.0134322 -0.41275 0.734653" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.2989 -0.0501304 -0.539333 0.44899" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0501304 -0.539333 0.44899 -0.10255 -0.590647 0.5305" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.10255 -0.590647 0.5305 -0.120281 -0.6279 0.607495" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.10255 -0.590647 0.5305 -0.120042 -0.603983 0.611052" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.10255 -0.590647 0.5305 -0.116174 -0.604007 0.611455" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0501304 -0.539333 0.44899 -0.0656999 -0.564133 0.559338" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0656999 -0.564133 0.559338 -0.083382 -0.597405 0.624243" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0656999 -0.564133 0.559338 -0.0803027 -0.521676 0.637433" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0501304 -0.539333 0.44899 -0.141572 -0.503166 0.529286" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.141572 -0.503166 0.529286 -0.183545 -0.5086 0.601127" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.141572 -0.503166 0.529286 -0.177193 -0.483783 0.597127" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.141572 -0.503166 0.529286 -0.178381 -0.493116 0.607363" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.2989 -0.0238524 -0.657276 0.516057" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0238524 -0.657276 0.516057 -0.0359717 -0.694239 0.684948" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0359717 -0.694239 0.684948 -0.0144065 -0.740445 0.80508" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0359717 -0.694239 0.684948 -0.0410052 -0.65626 0.806774" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0238524 -0.657276 0.516057 -0.0598286 -0.823332 0.626943" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0598286 -0.823332 0.626943 -0.113544 -0.903228 0.757127" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0598286 -0.823332 0.626943 -0.0120267 -0.925347 0.731639" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0598286 -0.823332 0.626943 -0.165272 -0.922547 0.689981" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0238524 -0.657276 0.516057 -0.0252369 -0.813172 0.650773" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0252369 -0.813172 0.650773 0.0280139 -0.885671 0.741737" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0252369 -0.813172 0.650773 -0.0105086 -0.876006 0.788221" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0252369 -0.813172 0.650773 0.0265649 -0.925482 0.738463" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.2989 0.0845996 -0.558371 0.496858" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0845996 -0.558371 0.496858 0.201835 -0.515274 0.605504" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.201835 -0.515274 0.605504 0.292856 -0.496877 0.646616" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.201835 -0.515274 0.605504 0.279538 -0.452092 0.663544" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0845996 -0.558371 0.496858 0.0782971 -0.555169 0.635231" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0782971 -0.555169 0.635231 0.0679192 -0.576923 0.741391" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0782971 -0.555169 0.635231 0.112691 -0.572039 0.732909" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0782971 -0.555169 0.635231 0.0862779 -0.517586 0.717643" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.2989 0.062814 -0.454979 0.571935" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.062814 -0.454979 0.571935 0.068041 -0.456662 0.770252" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.068041 -0.456662 0.770252 0.0505424 -0.411286 0.865908" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.068041 -0.456662 0.770252 0.114902 -0.45818 0.894909" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.068041 -0.456662 0.770252 0.128262 -0.425794 0.86987" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.062814 -0.454979 0.571935 0.0102078 -0.356821 0.752816" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="0.0102078 -0.356821 0.752816 0.0010706 -0.343841 0.767784" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="0.0102078 -0.356821 0.752816 0.0170079 -0.349137 0.778261" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.00107155 -0.379968 0.672487 -0.0113293 -0.382057 0.670314" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0646166 0.0261719 0.001" pos="-0.00592406 -0.945802 0.755325" quat="0.715036 -0.171506 0.281481 -0.616504" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.073449 0.0256709 0.001" pos="-0.0773094 -0.694645 0.837719" quat="0.234346 0.333569 -0.0051972 0.913119" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0572198 0.023601 0.001" pos="-0.108638 -0.539583 0.643211" quat="0.730111 -0.138237 -0.402368 0.534723" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0487201 0.0175237 0.001" pos="0.167018 -0.44111 0.864345" quat="0.949423 0.279519 0.0880369 0.112759" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0742636 0.0281796 0.001" pos="-0.100023 -0.751082 0.80546" quat="0.0796896 -0.215658 0.251024 -0.940281" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0843711 0.0319904 0.001" pos="0.0989044 -0.943204 0.680311" quat="0.933753 0.1955 0.179448 -0.240175" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.100161 0.0331927 0.001" pos="-0.114421 -0.821864 0.777781" quat="0.12276 0.256732 -0.0754409 0.955681" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11745 0.0486967 0.001" pos="0.212702 -0.486677 0.748854" quat="0.929253 -0.118435 -0.10723 0.333111" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108287 0.0485317 0.001" pos="0.0215699 -0.63239 0.678656" quat="0.909721 0.313128 -0.264878 -0.0647955" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.109516 0.0370795 0.001" pos="-0.0551503 -0.514012 0.706185" quat="0.740904 -0.224228 -0.586403 0.238567" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0630373 0.0270443 0.001" pos="-0.043015 -0.660242 0.612255" quat="0.859287 -0.0306921 0.0250632 -0.509956" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0625399 0.0209608 0.001" pos="-0.0743218 -0.941312 0.765921" quat="0.216642 -0.287685 -0.107144 -0.926727" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0659387 0.0296117 0.001" pos="0.00106276 -0.318397 0.811779" quat="0.518589 0.0633182 -0.299168 0.79847" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0426038 0.0170686 0.001" pos="-0.131288 -0.660423 0.613542" quat="0.611592 -0.168328 0.172095 -0.75366" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0600896 0.0209514 0.001" pos="-0.0819294 -0.723273 0.822394" quat="0.159603 0.224948 -0.366771 0.888484" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105754 0.037862 0.001" pos="-0.0358401 -0.301725 0.824205" quat="0.400389 0.216268 -0.0930729 0.885581" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.12287 0.05 0.001" pos="-0.274731 -0.855743 0.709265" quat="0.166745 0.148158 0.231038 0.94703" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0423758 0.015268 0.001" pos="0.0681315 -0.888965 0.725541" quat="0.929294 0.352371 -0.0775198 0.0789861" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0472264 0.0159348 0.001" pos="-0.0650877 -0.611259 0.639323" quat="0.969798 -0.032504 -0.231953 -0.0680663" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0688453 0.0244595 0.001" pos="0.1337 -0.416637 0.855519" quat="0.887903 -0.398956 -0.229034 0.00238738" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0954888 0.0368208 0.001" pos="0.249341 -0.41353 0.758753" quat="0.565376 0.255726 -0.528819 0.579055" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0695928 0.0277976 0.001" pos="-0.0393315 -0.877268 0.778492" quat="0.911506 -0.0914082 -0.399555 -0.034013" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0927827 0.0325508 0.001" pos="0.0763334 -0.356472 0.736598" quat="0.869338 0.410633 0.067225 0.266668" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0857332 0.0273785 0.001" pos="0.0523938 -0.642584 0.772086" quat="0.413162 -0.173215 -0.0981129 -0.888632" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.121242 0.0419196 0.001" pos="-0.125121 -0.418519 0.718747" quat="0.129415 -0.171001 0.213187 -0.953185" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114077 0.0384918 0.001" pos="0.121901 -0.844564 0.662101" quat="0.922089 0.37599 0.077977 -0.047998" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0595802 0.0251643 0.001" pos="0.0650783 -0.396507 0.884658" quat="0.443708 0.0608287 -0.59486 0.667506" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0529536 0.0185304 0.001" pos="0.03413 -0.317329 0.803244" quat="0.675696 0.0621436 -0.143242 0.720455" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.121809 0.0453771 0.001" pos="-0.293653 -0.424331 0.580947" quat="0.250275 -0.126792 -0.0979773 0.954823" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.094418 0.0313224 0.001" pos="0.113378 -0.462749 0.790362" quat="0.86008 -0.31276 0.10748 -0.388447" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0980692 0.0388373 0.001" pos="-0.0288449 -0.999034 0.68386" quat="0.530343 0.151637 0.0601074 -0.831943" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0521291 0.0205057 0.001" pos="0.314271 -0.54289 0.685468" quat="0.673819 -0.502179 -0.0592513 -0.538771" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0518315 0.0174408 0.001" pos="0.0527735 -0.86607 0.780406" quat="0.993878 0.0494672 -0.0984992 0.00759893" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0560597 0.0211594 0.001" pos="0.157856 -0.518801 0.746148" quat="0.904247 0.0115349 -0.0977134 0.41552" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0656381 0.0226407 0.001" pos="0.0151646 -0.95585 0.663477" quat="0.858476 0.0942214 0.246976 -0.439482" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0786718 0.0340888 0.001" pos="0.0750282 -0.889121 0.758737" quat="0.972225 0.174888 -0.0492584 -0.147532" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.104715 0.0422215 0.001" pos="0.163485 -0.412265 0.883814" quat="0.972318 0.012557 -0.223067 0.0684233" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0685528 0.0221961 0.001" pos="-0.0774649 -0.679196 0.608238" quat="0.698771 -0.217091 0.323465 -0.599968" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0457017 0.0196375 0.001" pos="-0.018678 -0.95892 0.756606" quat="0.333073 -0.169098 -0.0401832 -0.926744" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111222 0.0431903 0.001" pos="0.00293731 -0.98981 0.743997" quat="0.732725 0.157416 -0.0101537 -0.661991" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103772 0.0371822 0.001" pos="-0.173118 -0.621583 0.620673" quat="0.697415 -0.154773 -0.0453625 -0.698284" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0544119 0.0221074 0.001" pos="0.0629468 -0.325543 0.739469" quat="0.875851 -0.105218 -0.0970923 0.460856" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0767992 0.0264823 0.001" pos="-0.257818 -0.452512 0.587442" quat="0.249926 -0.0316445 0.284159 0.925089" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0850536 0.0279146 0.001" pos="-0.256926 -0.555093 0.60685" quat="0.320902 -0.0671401 0.201126 -0.923072" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0492313 0.0178125 0.001" pos="-0.0877031 -0.623216 0.776693" quat="0.354602 0.027998 0.054255 0.933022" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0671515 0.0228951 0.001" pos="0.264417 -0.384562 0.628422" quat="0.697535 -0.0212886 0.200834 0.687501" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0659526 0.0214191 0.001" pos="0.19322 -0.569177 0.725678" quat="0.9975 0.0528479 0.044386 0.015163" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0922408 0.0350347 0.001" pos="-0.231005 -0.394738 0.572913" quat="0.478845 -0.127344 -0.00951847 0.868562" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.114386 0.0488543 0.001" pos="-0.130319 -0.730711 0.863526" quat="0.371371 -0.130152 -0.284141 -0.874304" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0750908 0.0337079 0.001" pos="-0.0437818 -0.576281 0.642998" quat="0.932618 0.191294 -0.232633 0.198777" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.116779 0.05 0.001" pos="-0.00415035 -0.504713 0.936729" quat="0.460391 -0.274277 -0.151737 -0.830535" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106625 0.0377788 0.001" pos="-0.102346 -0.545442 0.682357" quat="0.890501 0.0540418 -0.398793 -0.212252" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110647 0.0412704 0.001" pos="0.0311431 -0.529989 0.712356" quat="0.830107 0.176344 -0.145635 -0.508543" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0482212 0.0206633 0.001" pos="0.00605038 -0.293113 0.71481" quat="0.722302 -0.351224 -0.186412 0.565838" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.111769 0.0347196 0.001" pos="-0.210733 -0.995367 0.597837" quat="0.452906 0.329769 0.210029 -0.801259" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.097484 0.0380222 0.001" pos="-0.104264 -0.696929 0.582808" quat="0.559744 0.280455 -0.153732 -0.76446" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.101829 0.0327446 0.001" pos="-0.0377527 -1.01332 0.708326" quat="0.445605 0.214835 -0.194793 -0.846958" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0859752 0.035523 0.001" pos="0.112514 -0.889188 0.741155" quat="0.945433 0.300763 -0.0922335 0.0848055" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0576361 0.0191472 0.001" pos="0.0771243 -0.414862 0.915906" quat="0.186417 0.385656 -0.185214 0.884428" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0673434 0.021988 0.001" pos="-0.00601953 -0.499152 0.658495" quat="0.949679 -0.204275 -0.203039 0.123115" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107365 0.0360174 0.001" pos="-0.033892 -0.80555 0.797095" quat="0.435046 0.446936 -0.370128 0.688468" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0809847 0.0280748 0.001" pos="0.0531636 -0.392789 0.778283" quat="0.531985 -0.588286 -0.203703 -0.573949" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.12235 0.0420383 0.001" pos="0.330119 -0.544156 0.770071" quat="0.739126 -0.298901 -0.441648 -0.411459" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0840606 0.0269501 0.001" pos="0.303591 -0.410913 0.614906" quat="0.818387 0.0331656 0.153582 0.552771" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0618633 0.0250312 0.001" pos="-0.108677 -0.895702 0.587794" quat="0.503926 0.297676 0.237613 -0.775234" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0746629 0.0294085 0.001" pos="0.357085 -0.541157 0.602419" quat="0.925013 -0.0501953 0.2801 -0.251744" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0712025 0.0241048 0.001" pos="-0.089635 -0.291541 0.732208" quat="0.265939 -0.151871 -0.139072 0.941738" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0839817 0.0322154 0.001" pos="0.0844677 -0.982703 0.682157" quat="0.889432 0.0374636 0.305552 -0.337855" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0580104 0.0219737 0.001" pos="-0.0504466 -0.584034 0.801788" quat="0.654554 0.0830733 0.145731 0.73717" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.076046 0.0327152 0.001" pos="0.336572 -0.497595 0.57204" quat="0.903574 0.165066 0.391821 -0.0527636" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0967022 0.0399368 0.001" pos="0.131293 -0.386745 0.713049" quat="0.991506 0.125548 0.0278016 -0.0194922" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0890059 0.030701 0.001" pos="0.0769723 -0.478263 0.743679" quat="0.466959 0.42924 0.138203 0.760659" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0659266 0.0282185 0.001" pos="0.124563 -0.397793 0.888832" quat="0.870855 0.435053 -0.128967 0.188968" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114399 0.0463456 0.001" pos="-0.131881 -0.887639 0.81965" quat="0.00690518 -0.191551 0.328826 -0.924734" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104529 0.0404671 0.001" pos="-0.0450839 -0.465423 0.912062" quat="0.194201 -0.247917 0.174141 -0.933005" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10311 0.0441201 0.001" pos="0.0492481 -0.808658 0.729984" quat="0.833033 0.345442 -0.0868153 -0.423308" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0503366 0.0214836 0.001" pos="-0.13063 -0.459641 0.63346" quat="0.915497 -0.00279542 -0.342194 0.211568" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119561 0.0419426 0.001" pos="-0.0275031 -0.908509 0.846788" quat="-0.129105 -0.569369 0.225109 -0.780049" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0780931 0.0322406 0.001" pos="-0.197494 -0.915882 0.726751" quat="0.135505 0.057221 0.316957 -0.936964" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0534494 0.0172203 0.001" pos="-0.0497403 -0.563408 0.677113" quat="0.840777 0.0252398 -0.453476 -0.294647" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0485912 0.0187098 0.001" pos="0.266331 -0.525039 0.685448" quat="0.575579 -0.54609 -0.285974 -0.537321" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.089976 0.0313516 0.001" pos="-0.0951682 -1.00038 0.728701" quat="0.752531 0.0813125 0.0625697 -0.650515" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0647656 0.0208223 0.001" pos="-0.133476 -0.527619 0.660236" quat="0.899051 -0.0745752 -0.398379 -0.165649" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0510822 0.018274 0.001" pos="0.0981039 -0.431029 0.90732" quat="0.924952 -0.0657971 -0.325627 -0.184664" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100849 0.0452556 0.001" pos="0.177603 -0.567257 0.768765" quat="0.822997 0.465654 -0.314723 -0.0824114" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0755115 0.0257788 0.001" pos="-0.0612418 -0.65847 0.803037" quat="0.421763 0.352085 -0.0788917 0.831822" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0540136 0.0190706 0.001" pos="-0.0623776 -0.660101 0.619735" quat="0.916859 0.262193 -0.207162 -0.21842" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0616123 0.0187643 0.001" pos="0.0861348 -0.422042 0.720015" quat="0.895056 0.360296 -0.0945005 -0.245217" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115061 0.0365415 0.001" pos="0.199363 -0.330604 0.823402" quat="0.857063 -0.247524 0.0349186 0.450506" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0956913 0.0345646 0.001" pos="-0.0448667 -0.433033 0.826822" quat="0.270661 -0.257174 -0.0845955 -0.923822" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0740463 0.026367 0.001" pos="-0.0037721 -0.393726 0.817646" quat="0.724437 -0.248688 -0.346164 -0.541771" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0431557 0.015769 0.001" pos="0.32817 -0.539725 0.634472" quat="0.894516 0.177587 0.0211995 -0.4097" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115103 0.0431124 0.001" pos="-0.0343548 -0.506329 0.779907" quat="0.325011 -0.0363196 -0.541948 0.774171" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0874225 0.0314341 0.001" pos="0.151222 -0.589363 0.734062" quat="0.894851 -0.182389 -0.215058 -0.346015" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.108883 0.0462102 0.001" pos="0.0139006 -0.296243 0.838168" quat="0.575795 -0.143425 -0.00604388 0.804893" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0664634 0.0266393 0.001" pos="-0.198339 -0.582609 0.61805" quat="0.138198 0.0182373 -0.182354 0.973301" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124194 0.047804 0.001" pos="0.0920642 -0.662941 0.827461" quat="0.944099 0.288516 -0.151946 0.0484614" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0471077 0.0195449 0.001" pos="0.133495 -0.487248 0.695712" quat="0.926426 -0.187051 -0.0215744 0.326008" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.105294 0.0456257 0.001" pos="-0.0145247 -0.929734 0.84927" quat="0.382598 -0.434808 -0.496931 -0.646236" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0466409 0.0178449 0.001" pos="-0.000694197 -0.469838 0.716249" quat="0.803825 0.00149913 -0.0970276 -0.586897" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0429779 0.015 0.001" pos="-0.156095 -0.950461 0.739962" quat="0.754025 -0.102908 -0.518415 -0.390003" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.048773 0.0199593 0.001" pos="-0.0715603 -0.747159 0.832564" quat="-0.0468531 -0.222938 0.42068 -0.878141" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0557503 0.0198144 0.001" pos="-0.0718398 -0.866612 0.822219" quat="0.123976 0.226265 -0.221826 0.940334" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0688686 0.0277524 0.001" pos="-0.0100726 -0.326686 0.822539" quat="0.415814 0.177516 -0.179494 0.87371" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0950358 0.0290401 0.001" pos="-0.0485853 -0.861046 0.824926" quat="0.559415 0.662667 -0.194454 0.458384" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0699114 0.0308237 0.001" pos="0.133384 -0.399613 0.83106" quat="0.958472 -0.0905967 -0.154427 0.22198" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101956 0.0327531 0.001" pos="0.0989199 -0.917207 0.790778" quat="0.945489 -0.27179 0.0387833 -0.175147" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0593211 0.0188353 0.001" pos="0.344759 -0.454944 0.628023" quat="0.967678 0.048757 0.245329 -0.0321842" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0679666 0.0284768 0.001" pos="0.145258 -0.567281 0.763446" quat="0.978032 0.0638188 -0.189147 0.0600374" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0535247 0.0173025 0.001" pos="-0.0430977 -0.924107 0.702412" quat="0.409728 0.0103748 -0.109262 -0.905581" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.1131 0.05 0.001" pos="0.0166026 -0.419191 0.962801" quat="0.09575 0.346308 0.185365 0.914627" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.118137 0.0467095 0.001" pos="-0.0422252 -1.0018 0.630116" quat="0.663901 -0.149868 0.451686 -0.576849" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0954369 0.0402572 0.001" pos="0.367442 -0.508089 0.700061" quat="0.942358 -0.0997352 -0.145341 -0.284413" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0640289 0.0213132 0.001" pos="0.0216086 -0.375666 0.803293" quat="0.849597 -0.165401 -0.381339 -0.324665" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0625089 0.0235737 0.001" pos="-0.15785 -0.578434 0.601245" quat="0.746314 -0.0804351 -0.166738 -0.639331" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0601469 0.0251476 0.001" pos="-0.00555162 -0.606139 0.750376" quat="0.788223 -0.315175 -0.189852 0.49328" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0773801 0.0257142 0.001" pos="-0.260564 -0.507014 0.574275" quat="0.011639 0.107466 -0.496143 -0.861486" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0948456 0.0352169 0.001" pos="-0.164893 -0.590895 0.64755" quat="0.629784 -0.372051 0.0233948 -0.681471" material="leaf"/>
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
    <body name="avocado" pos="-0.00469616 -0.370221 0.568997" quat="0.998128 0.0367641 0.0488757 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198332 0.0198332 0.0250777" pos="0 0 -0.000968958" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0188857 0.0188857 0.0247725" pos="0 0 0.00127425" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0240467 -0.00183659 -0.000487974 0.0496246" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00183659 -0.000487974 0.0496246 -0.00734636 -0.0019519 0.0752024" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00734636 -0.0019519 0.0752024 -0.0165293 -0.00439177 0.10078" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00678764 -0.0540241 0.539051" xyaxes="-0.999442 0.0334136 0 0.00231012 0.0690984 0.997607" fovy="69.4"/>
  </worldbody>
</mujoco>
