<mujoco model="hard-v2-213">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.28054" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.28054 0.0686737 -0.50895 0.454091" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0686737 -0.50895 0.454091 0.117061 -0.43797 0.550992" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.117061 -0.43797 0.550992 0.160556 -0.412212 0.631842" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.117061 -0.43797 0.550992 0.153126 -0.42114 0.639399" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.117061 -0.43797 0.550992 0.172842 -0.370062 0.582111" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0686737 -0.50895 0.454091 0.130456 -0.434418 0.556596" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.130456 -0.434418 0.556596 0.194423 -0.424222 0.622073" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.130456 -0.434418 0.556596 0.139267 -0.383091 0.624139" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.130456 -0.434418 0.556596 0.1675 -0.424505 0.661873" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0686737 -0.50895 0.454091 0.130379 -0.434711 0.558459" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.130379 -0.434711 0.558459 0.158269 -0.427118 0.645305" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.130379 -0.434711 0.558459 0.12563 -0.360799 0.62157" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.130379 -0.434711 0.558459 0.128567 -0.369325 0.640479" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.28054 -0.0119007 -0.425502 0.505444" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0119007 -0.425502 0.505444 -0.0504792 -0.322355 0.587748" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.0119007 -0.425502 0.505444 -0.0774112 -0.377096 0.670017" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0774112 -0.377096 0.670017 -0.107026 -0.369831 0.716146" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0774112 -0.377096 0.670017 -0.0951231 -0.355287 0.688056" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.28054 -0.108698 -0.579269 0.523092" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.108698 -0.579269 0.523092 -0.259476 -0.528159 0.663659" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.259476 -0.528159 0.663659 -0.337639 -0.448201 0.724745" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.259476 -0.528159 0.663659 -0.329428 -0.539471 0.794169" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.259476 -0.528159 0.663659 -0.315441 -0.465398 0.759617" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.108698 -0.579269 0.523092 -0.105494 -0.630896 0.707202" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.105494 -0.630896 0.707202 -0.147005 -0.681792 0.810986" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.105494 -0.630896 0.707202 -0.149653 -0.644008 0.815402" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.105494 -0.630896 0.707202 -0.164022 -0.634 0.820319" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.28054 0.000705839 -0.623215 0.490687" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.000705839 -0.623215 0.490687 0.0475905 -0.631213 0.636052" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0475905 -0.631213 0.636052 0.0660154 -0.590888 0.745757" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0475905 -0.631213 0.636052 0.0372491 -0.632285 0.741135" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.000705839 -0.623215 0.490687 0.0419875 -0.627274 0.675685" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0419875 -0.627274 0.675685 0.0395758 -0.600934 0.793351" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0419875 -0.627274 0.675685 0.110967 -0.596552 0.805403" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.000705839 -0.623215 0.490687 -0.0626204 -0.665228 0.644903" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0626204 -0.665228 0.644903 -0.0926355 -0.725199 0.746286" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0626204 -0.665228 0.644903 -0.0874621 -0.73536 0.759383" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0626204 -0.665228 0.644903 -0.152402 -0.673381 0.727429" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0660154 -0.590888 0.745757 0.0076146 -0.357624 0.719853" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0670417 0.0286961 0.001" pos="-0.173152 -0.609166 0.824079" quat="0.483126 0.177578 -0.256174 0.818187" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102949 0.0429902 0.001" pos="0.00890255 -0.530332 0.784148" quat="0.484601 0.0662555 -0.373326 0.788289" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.114404 0.034882 0.001" pos="0.191278 -0.695367 0.828452" quat="0.895742 -0.0891964 -0.0564196 -0.431865" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0661094 0.0217616 0.001" pos="0.238571 -0.461922 0.658043" quat="0.884522 0.402594 -0.0923677 -0.216812" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0534563 0.0193103 0.001" pos="0.104462 -0.416705 0.678395" quat="0.152214 0.275463 -0.24251 0.917682" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.123784 0.05 0.001" pos="-0.0362647 -0.69452 0.861961" quat="0.893987 -0.247316 -0.240406 -0.286053" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.123524 0.0474355 0.001" pos="-0.184646 -0.765342 0.766659" quat="0.549008 -0.0273515 0.0427629 -0.834274" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.122008 0.0489807 0.001" pos="0.302788 -0.414258 0.544611" quat="0.965604 0.0576903 0.251842 0.0292592" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0530084 0.0160413 0.001" pos="-0.318901 -0.411295 0.674163" quat="0.641405 -0.259946 0.0963977 0.715357" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0659286 0.0224213 0.001" pos="0.0983644 -0.300475 0.577189" quat="0.48398 -0.309637 0.00351524 0.81846" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0487798 0.0186225 0.001" pos="-0.312514 -0.489729 0.830327" quat="0.676413 0.418411 -0.0451762 0.604447" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0552216 0.0174223 0.001" pos="0.230459 -0.364116 0.542413" quat="0.9348 -0.19079 0.281416 0.102725" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.074401 0.0247139 0.001" pos="0.191773 -0.339506 0.596765" quat="0.847147 0.0668797 0.166746 0.500065" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110414 0.0379393 0.001" pos="0.204954 -0.618118 0.725712" quat="0.951553 -0.28616 0.112446 -0.00382398" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0403992 0.015 0.001" pos="-0.277984 -0.441307 0.792566" quat="0.892294 0.204642 -0.263527 0.304114" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0466899 0.015 0.001" pos="0.0997349 -0.430959 0.646685" quat="0.112545 -0.294055 -0.301582 -0.899952" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0869298 0.037012 0.001" pos="0.0729854 -0.695795 0.792877" quat="0.810561 -0.0451999 -0.258859 -0.523393" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0441332 0.0179585 0.001" pos="-0.318157 -0.402067 0.700739" quat="0.75711 -0.104192 0.0971053 0.637573" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0583265 0.0177358 0.001" pos="-0.285811 -0.597417 0.789984" quat="0.800599 0.147069 -0.36201 -0.454269" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0833401 0.0372625 0.001" pos="0.235595 -0.406868 0.58275" quat="0.758794 -0.637155 -0.0498366 0.125627" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0658499 0.0201455 0.001" pos="0.175719 -0.558009 0.779166" quat="0.951217 -0.0974522 0.115624 0.268925" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0956298 0.0341892 0.001" pos="0.170066 -0.502936 0.69112" quat="0.743424 -0.053523 -0.350973 -0.56681" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108751 0.040655 0.001" pos="0.252873 -0.491691 0.639454" quat="0.906662 0.302086 -0.117932 -0.269815" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.123217 0.0430909 0.001" pos="0.234412 -0.591502 0.75239" quat="0.840201 -0.526949 0.0856735 0.0951144" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0938917 0.0393163 0.001" pos="0.246862 -0.415566 0.59" quat="0.995364 -0.00872479 0.0786125 0.0547256" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0983107 0.0316301 0.001" pos="-0.425858 -0.483616 0.777128" quat="0.250253 -0.0831392 -0.0563569 0.962956" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0648246 0.0256072 0.001" pos="-0.135192 -0.562223 0.822075" quat="0.746761 0.125689 -0.186671 0.625863" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0690276 0.0241921 0.001" pos="-0.058406 -0.651474 0.76568" quat="0.760909 0.196386 -0.415874 0.457711" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0468232 0.015449 0.001" pos="-0.369874 -0.506382 0.763136" quat="0.267372 0.0317861 0.345023 0.899145" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0517542 0.0160342 0.001" pos="-0.17832 -0.69629 0.813115" quat="0.576641 0.0663988 -0.185364 -0.792916" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0902133 0.0341402 0.001" pos="0.0292646 -0.259549 0.59003" quat="0.928987 -0.0106239 -0.0522185 0.366255" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0923593 0.0388477 0.001" pos="-0.271244 -0.520808 0.827971" quat="0.775326 -0.162805 -0.514692 -0.327805" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0997632 0.0432158 0.001" pos="0.230749 -0.331623 0.62484" quat="0.882376 0.418207 0.0179447 0.214927" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0962201 0.0293076 0.001" pos="0.227715 -0.336997 0.590725" quat="0.880908 0.223268 0.244977 0.337844" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.116231 0.036099 0.001" pos="0.100495 -0.466355 0.725614" quat="0.67368 -0.422719 -0.244471 0.554705" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0982223 0.0375357 0.001" pos="-0.240432 -0.686356 0.769906" quat="0.22212 -0.00883503 0.391843 -0.892773" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11657 0.0410178 0.001" pos="0.169799 -0.550506 0.6895" quat="0.730028 0.104295 -0.315391 -0.597252" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0664391 0.0243528 0.001" pos="-0.0965042 -0.414059 0.539602" quat="0.0474999 -0.125704 -0.132616 -0.982016" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.110551 0.0451605 0.001" pos="-0.265334 -0.368398 0.765555" quat="0.837666 0.105554 -0.201542 0.496543" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111368 0.0398877 0.001" pos="0.194194 -0.374027 0.726892" quat="0.871377 -0.109506 -0.463376 -0.118297" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.10922 0.0328567 0.001" pos="0.118886 -0.532826 0.689658" quat="0.330478 -0.49848 0.375197 -0.708187" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.076537 0.0290529 0.001" pos="-0.230709 -0.647652 0.825378" quat="0.183249 0.0959447 0.0814838 0.974974" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0921171 0.0393082 0.001" pos="0.226673 -0.336792 0.579836" quat="0.807949 -0.306835 -0.0674354 0.49852" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108789 0.0411475 0.001" pos="0.0492242 -0.472395 0.724718" quat="0.659977 -0.0625068 -0.00799014 0.748638" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0512255 0.0222561 0.001" pos="0.22433 -0.405832 0.615171" quat="0.961147 0.240189 0.135044 0.0163692" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0629632 0.0266479 0.001" pos="-0.184771 -0.708327 0.831419" quat="0.555583 -0.241364 0.205762 -0.768591" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.124586 0.05 0.001" pos="-0.180365 -0.79716 0.748729" quat="0.57219 0.136099 0.0466054 -0.807405" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101317 0.0417483 0.001" pos="-0.424595 -0.505748 0.759997" quat="0.255119 -0.131203 -0.253374 -0.923852" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0806776 0.0316844 0.001" pos="0.154234 -0.296128 0.587157" quat="0.701462 -0.293546 0.00374043 0.649437" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0439927 0.0163279 0.001" pos="-0.277615 -0.424032 0.764904" quat="0.879826 -0.0611415 -0.164962 0.441537" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.086182 0.0280687 0.001" pos="0.0138002 -0.509353 0.72998" quat="0.453081 0.228658 0.36181 0.782002" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0737335 0.022496 0.001" pos="0.137855 -0.457379 0.662088" quat="0.619419 -0.369551 -0.331323 -0.608258" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0736862 0.0250165 0.001" pos="-0.0669001 -0.656613 0.785697" quat="0.702069 0.313034 -0.334041 0.545459" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105874 0.0319988 0.001" pos="-0.176484 -0.464865 0.711275" quat="0.426545 0.0335123 -0.131188 -0.894274" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0982551 0.0385159 0.001" pos="0.137902 -0.59596 0.773367" quat="0.908644 -0.340346 -0.223586 0.0924154" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0965175 0.0416762 0.001" pos="0.140699 -0.52058 0.677842" quat="0.683486 0.101003 -0.45395 -0.56265" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.113058 0.0399129 0.001" pos="-0.06865 -0.70133 0.758694" quat="0.291849 -0.0252462 -0.178179 -0.939382" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109615 0.0417705 0.001" pos="-0.437403 -0.59505 0.766213" quat="0.166938 0.197235 -0.378292 -0.88889" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.067832 0.0271242 0.001" pos="0.146874 -0.295146 0.560196" quat="0.589503 0.0312447 0.259955 0.764156" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0414537 0.017367 0.001" pos="0.151749 -0.397415 0.640065" quat="0.330009 0.488138 0.0137542 0.807853" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0613464 0.024926 0.001" pos="-0.107977 -0.653549 0.751404" quat="0.369764 0.379965 -0.0421933 0.84683" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.054351 0.0202512 0.001" pos="-0.147332 -0.58157 0.845496" quat="0.636375 0.334298 0.0240256 0.694762" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0898584 0.0321804 0.001" pos="-0.181725 -0.701668 0.757477" quat="0.0807285 0.124123 0.000582902 0.988977" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102754 0.0390721 0.001" pos="-0.150612 -0.587994 0.808495" quat="0.461336 0.542925 0.0749543 0.697698" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115247 0.0434262 0.001" pos="0.0362266 -0.50616 0.756444" quat="0.662709 -0.223997 -0.393318 0.596609" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0648762 0.028378 0.001" pos="0.210161 -0.356979 0.661165" quat="0.875199 0.0327263 0.0230895 0.482101" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0427384 0.016092 0.001" pos="-0.0472495 -0.294847 0.539093" quat="0.602753 -0.317204 0.0899695 0.72662" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0478992 0.017585 0.001" pos="-0.363931 -0.483046 0.760055" quat="0.233196 -0.377537 -0.0729349 -0.893177" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0674186 0.025965 0.001" pos="-0.301569 -0.607384 0.831645" quat="0.815643 -0.0611427 -0.239526 -0.523083" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0672334 0.0285292 0.001" pos="-0.110805 -0.587019 0.856332" quat="0.528267 0.662523 0.0988287 0.521757" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.110834 0.0409275 0.001" pos="0.119297 -0.504752 0.66644" quat="0.542611 -0.359995 -0.27554 -0.707145" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0427338 0.015 0.001" pos="-0.0687845 -0.33651 0.735765" quat="0.851264 0.133646 -0.297295 0.411223" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0533141 0.0175413 0.001" pos="0.143164 -0.495573 0.616429" quat="0.716021 0.0427204 -0.28662 -0.635089" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0610621 0.0190646 0.001" pos="0.200552 -0.372599 0.641551" quat="0.966751 0.188517 -0.127525 0.116582" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0545466 0.019726 0.001" pos="-0.199068 -0.690452 0.682515" quat="0.0825931 0.286581 -0.182167 -0.936944" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0744226 0.0319606 0.001" pos="-0.0409415 -0.275717 0.516004" quat="0.699696 -0.0752907 0.32842 0.629998" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0786761 0.0272781 0.001" pos="-0.387873 -0.490639 0.66059" quat="0.0393776 0.194078 0.0469977 -0.979068" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.117301 0.0395729 0.001" pos="0.0700916 -0.387455 0.738652" quat="0.394806 -0.36638 -0.474953 -0.695926" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0640079 0.0237004 0.001" pos="0.243592 -0.371095 0.546962" quat="0.970769 0.0731622 0.227343 -0.0238642" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0525885 0.017135 0.001" pos="0.120032 -0.466678 0.671874" quat="0.422532 -0.3287 -0.0981019 -0.838927" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115663 0.0492024 0.001" pos="-0.425178 -0.625691 0.772468" quat="0.365276 0.0132419 0.194342 -0.910291" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0910835 0.0322957 0.001" pos="-0.203672 -0.747589 0.756036" quat="0.41376 0.140487 0.0677533 -0.896926" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0948114 0.0324289 0.001" pos="0.240328 -0.521461 0.644342" quat="0.754332 -0.374163 0.12577 -0.524563" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.110633 0.046233 0.001" pos="0.154495 -0.479451 0.792131" quat="0.7731 -0.274868 -0.129619 0.556742" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0455022 0.0183457 0.001" pos="-0.383932 -0.561487 0.779846" quat="0.176038 0.136319 -0.0799843 -0.971612" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0412163 0.0183617 0.001" pos="-0.0179497 -0.625267 0.749142" quat="0.0643393 0.0700763 -0.0229018 0.995201" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111598 0.0454669 0.001" pos="0.0256159 -0.766976 0.797749" quat="0.964115 -0.0940802 -0.179812 -0.171167" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0818782 0.0358276 0.001" pos="0.204688 -0.349855 0.56239" quat="0.918748 -0.138698 0.0779669 0.361368" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0700782 0.0263906 0.001" pos="-0.267065 -0.461486 0.829493" quat="0.833751 -0.298603 -0.445303 -0.131909" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0980361 0.0366556 0.001" pos="0.22632 -0.500925 0.625896" quat="0.86184 -0.357574 0.0813744 -0.350358" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0735635 0.0248207 0.001" pos="-0.356432 -0.457857 0.811513" quat="0.442438 0.378297 0.363809 0.727174" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0870445 0.0271963 0.001" pos="-0.139205 -0.615704 0.888347" quat="0.62119 0.39031 -0.202662 0.648621" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0786528 0.0297077 0.001" pos="0.157667 -0.673506 0.806313" quat="0.881011 -0.150183 -0.0347369 -0.447278" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0624184 0.0250573 0.001" pos="0.213633 -0.422245 0.588944" quat="0.949783 0.300591 0.0855607 0.0153591" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0709468 0.0302958 0.001" pos="0.0599636 -0.529315 0.778313" quat="0.597585 -0.0390377 -0.274282 0.752421" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0453139 0.0172959 0.001" pos="0.0084546 -0.581307 0.744687" quat="0.0901028 0.211657 0.291124 0.928617" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108681 0.0433387 0.001" pos="-0.307466 -0.436103 0.858433" quat="0.749982 0.162212 -0.215797 0.603859" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.119819 0.0390701 0.001" pos="0.179026 -0.298852 0.475875" quat="0.662922 -0.377597 0.193172 0.61696" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.119416 0.0483331 0.001" pos="-0.237581 -0.767752 0.765052" quat="0.327873 0.21918 -0.143141 -0.907728" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0840459 0.0292929 0.001" pos="0.20413 -0.495516 0.643708" quat="0.856547 0.194237 -0.27089 -0.393976" material="leaf"/>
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
    <body name="avocado" pos="0.0145676 -0.375996 0.606252" quat="0.993955 -0.1061 -0.0281989 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223328 0.0223328 0.0281981" pos="0 0 -0.0110882" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142379 0.0142379 0.0247045" pos="0 0 0.0145817" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0372863 -5.15428e-05 -0.000671532 0.0632336" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-5.15428e-05 -0.000671532 0.0632336 -0.000206171 -0.00268613 0.0891809" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000206171 -0.00268613 0.0891809 -0.000463885 -0.00604379 0.115128" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0465214 -0.0972155 0.621247" xyaxes="-0.995598 0.093726 0 -0.00188682 -0.0200426 0.999797" fovy="69.4"/>
  </worldbody>
</mujoco>
