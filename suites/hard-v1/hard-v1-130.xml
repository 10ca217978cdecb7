<mujoco model="hard-v1-130">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300146" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300146 0.0129845 -0.593776 0.436055" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0129845 -0.593776 0.436055 0.0377851 -0.706479 0.446232" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0377851 -0.706479 0.446232 0.0167302 -0.780335 0.439856" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0377851 -0.706479 0.446232 0.0661876 -0.758147 0.486181" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0129845 -0.593776 0.436055 0.00738578 -0.692733 0.448148" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.00738578 -0.692733 0.448148 -0.0208691 -0.744393 0.460943" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.00738578 -0.692733 0.448148 -0.00523929 -0.760343 0.437186" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.00738578 -0.692733 0.448148 0.0128741 -0.755208 0.433709" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.300146 0.129372 -0.538841 0.567984" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.129372 -0.538841 0.567984 0.135008 -0.568107 0.750562" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.135008 -0.568107 0.750562 0.159648 -0.52408 0.881484" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.135008 -0.568107 0.750562 0.101151 -0.562352 0.885109" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.135008 -0.568107 0.750562 0.097885 -0.570804 0.863141" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.129372 -0.538841 0.567984 0.279288 -0.543141 0.682324" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.279288 -0.543141 0.682324 0.360039 -0.490614 0.767085" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.279288 -0.543141 0.682324 0.335937 -0.507377 0.78195" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.129372 -0.538841 0.567984 0.148211 -0.552532 0.764274" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.148211 -0.552532 0.764274 0.115753 -0.570648 0.88099" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.148211 -0.552532 0.764274 0.216053 -0.584612 0.888674" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.300146 -0.0532344 -0.474576 0.445957" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0532344 -0.474576 0.445957 -0.114226 -0.474051 0.523664" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.114226 -0.474051 0.523664 -0.144265 -0.478694 0.58168" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.114226 -0.474051 0.523664 -0.152132 -0.489049 0.589699" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0532344 -0.474576 0.445957 -0.0512857 -0.439305 0.544664" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0512857 -0.439305 0.544664 -0.0792067 -0.423129 0.610778" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0512857 -0.439305 0.544664 -0.0841998 -0.416227 0.601057" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0512857 -0.439305 0.544664 -0.0800361 -0.405626 0.594035" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0532344 -0.474576 0.445957 -0.0586048 -0.436329 0.563779" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0586048 -0.436329 0.563779 -0.0308128 -0.394889 0.637171" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0586048 -0.436329 0.563779 -0.0652582 -0.427013 0.650507" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0308128 -0.394889 0.637171 0.00850396 -0.372698 0.641146" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.107892 0.0408864 0.001" pos="0.0694535 -0.674861 0.83001" quat="0.491749 -0.221256 0.177623 -0.823213" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.06309 0.0257588 0.001" pos="0.125491 -0.638576 0.88532" quat="0.687295 -0.435935 0.093776 -0.573405" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0999088 0.0351404 0.001" pos="0.0012733 -0.560853 0.879443" quat="0.0429167 0.00484753 0.265629 0.963107" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0700694 0.0253011 0.001" pos="0.00415211 -0.473778 0.643813" quat="0.943386 0.0267103 -0.204306 -0.259939" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0947943 0.0349372 0.001" pos="0.0646898 -0.798904 0.354963" quat="0.560391 0.598963 0.115795 -0.560176" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0524139 0.0200276 0.001" pos="0.243391 -0.640438 0.867764" quat="0.825501 0.236466 -0.0354435 -0.51125" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0820293 0.0319841 0.001" pos="-0.160579 -0.374347 0.561659" quat="0.221407 -0.204105 -0.0807028 0.950162" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0576571 0.0254903 0.001" pos="0.0292057 -0.794168 0.375013" quat="0.521314 0.533354 0.235733 -0.623053" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.06287 0.0276539 0.001" pos="0.329533 -0.434949 0.720493" quat="0.66235 -0.272943 -0.159567 0.679215" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.112433 0.046436 0.001" pos="0.268491 -0.537436 0.885589" quat="0.157189 -0.459984 -0.0431425 -0.872838" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0723503 0.027195 0.001" pos="-0.0263876 -0.341453 0.609626" quat="0.839873 0.286729 0.0111865 0.460732" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0863244 0.0295511 0.001" pos="-0.119121 -0.324545 0.575728" quat="0.558047 -0.127506 0.0368238 0.819128" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0655201 0.0288954 0.001" pos="-0.0647642 -0.753209 0.40035" quat="0.265104 0.159939 0.480999 -0.820231" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0940162 0.0341655 0.001" pos="-0.1215 -0.514542 0.683064" quat="0.481936 -0.0989185 -0.133252 -0.860347" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0584058 0.0188018 0.001" pos="0.0587956 -0.839143 0.45253" quat="0.882943 -0.0832958 -0.0544872 -0.458808" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0802964 0.0316097 0.001" pos="0.0819868 -0.776685 0.4576" quat="0.900872 -0.262314 0.0133505 -0.345604" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0756172 0.0235183 0.001" pos="0.0620628 -0.80231 0.412293" quat="0.784837 -0.489198 0.320512 -0.20491" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106886 0.0320804 0.001" pos="0.422092 -0.584333 0.787244" quat="0.913346 0.00228243 -0.182996 -0.36374" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0533273 0.0224459 0.001" pos="-0.0977538 -0.445633 0.612275" quat="0.871959 0.131911 -0.347271 0.318888" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0599281 0.0246216 0.001" pos="-0.19993 -0.543969 0.571996" quat="0.367293 -0.214798 0.674487 -0.603345" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0691808 0.0235685 0.001" pos="0.0640243 -0.49725 0.838206" quat="0.448908 -0.00361653 -0.076669 0.890275" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0579639 0.0247252 0.001" pos="0.00531148 -0.761825 0.371771" quat="0.619526 0.401085 0.420754 -0.527527" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0822345 0.0298108 0.001" pos="0.0171283 -0.822541 0.417313" quat="0.806546 0.211834 0.137802 -0.534434" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104515 0.040378 0.001" pos="0.0866768 -0.415205 0.645379" quat="0.994176 0.0560212 -0.0392336 -0.0832837" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0980011 0.029944 0.001" pos="-0.0768644 -0.75389 0.371588" quat="0.0347004 0.441675 -0.259349 -0.858171" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.106232 0.0340001 0.001" pos="-0.0202213 -0.324714 0.649921" quat="0.762881 -0.401606 -0.385015 0.329375" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0637161 0.0231103 0.001" pos="-0.0632903 -0.763371 0.395902" quat="0.0130888 0.330628 -0.376646 -0.865247" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0636136 0.0237291 0.001" pos="0.430507 -0.524564 0.759221" quat="0.973123 0.0349211 0.043376 -0.223451" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.115692 0.0449424 0.001" pos="0.013872 -0.486376 0.814417" quat="0.307129 -0.14211 -0.416129 0.843986" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0630984 0.0211118 0.001" pos="0.027893 -0.567336 0.865737" quat="0.0262907 0.00632339 -0.0961572 -0.994999" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.075869 0.0241729 0.001" pos="-0.233437 -0.519238 0.562584" quat="0.125613 0.191951 -0.249764 -0.940741" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101511 0.0389535 0.001" pos="0.0724748 -0.859258 0.48438" quat="0.825831 0.19233 -0.322019 -0.42109" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0616678 0.0268842 0.001" pos="-0.121313 -0.476027 0.637103" quat="0.324515 -0.112633 -0.0655097 -0.936863" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0751313 0.0240221 0.001" pos="0.138181 -0.720461 0.46178" quat="0.95104 0.307806 0.00363911 0.027677" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0767286 0.0247023 0.001" pos="0.304834 -0.575666 0.868486" quat="0.971474 0.206552 0.113845 0.0247796" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124862 0.048064 0.001" pos="0.176412 -0.705057 0.533127" quat="0.947317 0.185623 -0.200584 0.167035" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0882255 0.0352848 0.001" pos="0.189784 -0.547639 0.935934" quat="0.910492 0.316736 -0.216912 0.153727" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0933495 0.0394885 0.001" pos="0.414518 -0.554423 0.727111" quat="0.962409 -0.220589 0.0880104 -0.13177" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0899097 0.0290357 0.001" pos="0.394721 -0.583859 0.74186" quat="0.90158 0.313506 -0.13582 -0.265367" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0584473 0.0195845 0.001" pos="-0.0233444 -0.767377 0.37733" quat="0.217053 0.462749 0.0317203 -0.858921" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0609198 0.0207907 0.001" pos="0.0479901 -0.628005 0.864683" quat="0.403181 0.0940358 -0.230575 -0.880589" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0970293 0.0315987 0.001" pos="0.191107 -0.592915 0.916098" quat="0.948978 0.0276436 -0.298968 -0.0964099" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.113109 0.0408246 0.001" pos="0.0305289 -0.660783 0.796591" quat="0.364284 -0.133144 0.308793 -0.868457" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0686445 0.0275208 0.001" pos="0.0411553 -0.363565 0.611957" quat="0.967097 -0.0693467 0.113306 0.216972" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0491007 0.0173617 0.001" pos="-0.092708 -0.353392 0.591663" quat="0.599019 0.273515 0.410373 0.630841" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0415594 0.0184864 0.001" pos="0.0592228 -0.541537 0.831153" quat="0.26147 -0.005083 0.0209541 0.964971" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0416695 0.0180743 0.001" pos="-0.150554 -0.443054 0.622766" quat="0.710604 0.0946867 -0.328629 0.614881" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.122005 0.0396062 0.001" pos="0.169072 -0.504376 0.989299" quat="0.559692 0.12366 -0.515379 0.637054" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0768796 0.0240643 0.001" pos="0.0377114 -0.526524 0.79641" quat="0.217321 -0.10211 -0.356436 0.902939" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0519452 0.0205071 0.001" pos="-0.000354265 -0.440127 0.638355" quat="0.897416 0.39916 -0.187836 0.00571659" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0915965 0.0354443 0.001" pos="0.185831 -0.59947 0.938159" quat="0.909328 -0.265188 -0.200738 -0.250005" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0742251 0.0232903 0.001" pos="-0.0985875 -0.729436 0.480262" quat="-0.00876585 -0.130565 0.0875051 -0.987532" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11087 0.0467642 0.001" pos="0.140232 -0.677372 0.891958" quat="0.685106 -0.38257 0.0747207 -0.615376" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0584499 0.0253115 0.001" pos="-0.109092 -0.480596 0.60991" quat="0.402521 -0.290192 0.112079 -0.860932" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119332 0.0433782 0.001" pos="-0.028372 -0.53686 0.874143" quat="0.097042 -0.000647317 0.0665033 0.993056" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0942897 0.0417589 0.001" pos="0.0360382 -0.402154 0.683147" quat="0.96105 -0.199533 -0.17251 0.0825207" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0704692 0.0309325 0.001" pos="-0.0818518 -0.448888 0.667412" quat="0.55624 -0.422202 -0.275632 -0.660583" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0652174 0.0221569 0.001" pos="0.353112 -0.537698 0.823021" quat="0.426013 -0.600021 -0.080078 -0.672365" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0956082 0.0358248 0.001" pos="0.159447 -0.792588 0.437697" quat="0.954907 0.0986309 0.210436 -0.184774" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0859543 0.0287454 0.001" pos="0.263698 -0.487475 0.844467" quat="0.177332 0.370596 -0.121146 0.903624" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0913313 0.0391883 0.001" pos="0.217422 -0.448169 0.84167" quat="0.891614 -0.00827419 0.0665407 0.447803" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0621728 0.0208635 0.001" pos="0.417989 -0.46048 0.725982" quat="0.896897 0.266515 0.332261 0.118949" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.114763 0.05 0.001" pos="-0.000266137 -0.65127 0.850022" quat="0.323037 0.0654747 -0.155856 -0.931165" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0956082 0.0298811 0.001" pos="-0.0212253 -0.810276 0.340372" quat="0.264319 0.508487 0.152384 -0.805205" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.099327 0.03995 0.001" pos="-0.188494 -0.389463 0.632491" quat="0.581442 0.0538284 -0.250372 0.772232" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0737344 0.0316491 0.001" pos="-0.0112116 -0.397981 0.660344" quat="0.935883 -0.0242544 -0.319131 0.147275" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100324 0.0376334 0.001" pos="-0.242012 -0.465708 0.528779" quat="0.0146449 -0.119816 -0.27378 0.954188" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0764339 0.0337463 0.001" pos="-0.111096 -0.447145 0.659844" quat="0.811573 0.256425 -0.348624 0.392502" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.084741 0.0368322 0.001" pos="0.0724487 -0.54188 0.918804" quat="-0.0366354 -0.273163 0.360564 -0.891085" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.117975 0.0435531 0.001" pos="-0.107014 -0.811312 0.433707" quat="0.15629 0.00790618 0.118132 -0.980589" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.054025 0.0189018 0.001" pos="0.284823 -0.522645 0.818166" quat="0.0543753 -0.454304 0.026432 -0.888793" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0528603 0.0166336 0.001" pos="-0.131359 -0.459406 0.589707" quat="0.272137 -0.0714869 0.0962556 -0.95476" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0492938 0.0199544 0.001" pos="0.104808 -0.561805 0.876559" quat="0.319183 -0.181898 -0.434064 -0.822572" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0549956 0.0244033 0.001" pos="-0.0399846 -0.812612 0.465175" quat="0.260037 -0.165075 -0.0945535 -0.946673" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0643775 0.0216751 0.001" pos="0.0781263 -0.504174 0.902582" quat="0.49978 -0.114919 -0.441445 0.736302" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0502373 0.0188698 0.001" pos="0.00992396 -0.434148 0.669653" quat="0.901112 0.0147252 -0.281661 -0.329313" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0770573 0.0331903 0.001" pos="0.15376 -0.436595 0.862281" quat="0.673783 0.164439 0.219714 0.686077" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103902 0.0431208 0.001" pos="0.184585 -0.662338 0.885341" quat="0.85826 -0.132149 -0.0945674 -0.48681" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.115275 0.0431723 0.001" pos="-0.0108462 -0.6004 0.873318" quat="0.113752 0.0341416 -0.0389565 -0.992158" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10964 0.0364769 0.001" pos="-0.00313997 -0.316763 0.54387" quat="0.576227 0.59885 0.511505 0.218411" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0734861 0.0296875 0.001" pos="0.0276493 -0.562505 0.879915" quat="0.0446646 -0.0127856 -0.146896 0.98806" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.110392 0.0410458 0.001" pos="0.0788389 -0.444133 0.634793" quat="0.98558 -0.0124987 -0.0803736 -0.148378" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0555655 0.0194547 0.001" pos="0.315694 -0.566231 0.805619" quat="0.629089 -0.260127 -0.286551 -0.674143" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0879181 0.0322176 0.001" pos="0.217482 -0.573002 0.883065" quat="0.957186 0.0948307 -0.272335 -0.0252167" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0569449 0.0187077 0.001" pos="0.396279 -0.4958 0.705256" quat="0.940994 -0.210069 0.228128 0.135493" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.111145 0.0420297 0.001" pos="-0.0181512 -0.533432 0.87013" quat="0.117137 0.0133948 0.170158 0.978338" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0443029 0.0178397 0.001" pos="-0.120122 -0.412991 0.637932" quat="0.15267 0.0269934 -0.281461 0.946965" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0878769 0.038189 0.001" pos="0.0629051 -0.808019 0.384058" quat="0.711769 0.562699 0.0417386 -0.418346" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.064345 0.0249012 0.001" pos="0.0918566 -0.639882 0.856062" quat="0.540153 0.117948 -0.178084 -0.814008" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0879996 0.0367289 0.001" pos="0.0661887 -0.421963 0.640851" quat="0.898841 0.420239 -0.0966018 -0.0784412" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0781385 0.0325533 0.001" pos="0.174793 -0.595642 0.931405" quat="0.937072 -0.131274 -0.233919 -0.223484" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0845135 0.0337778 0.001" pos="0.19379 -0.596479 0.884845" quat="0.854608 -0.414678 -0.162553 -0.266953" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122016 0.05 0.001" pos="-0.182792 -0.481189 0.634651" quat="0.30629 -0.122188 -0.207809 -0.920908" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.112294 0.0484846 0.001" pos="0.0791141 -0.357546 0.593735" quat="0.975908 0.0210089 0.121723 0.179848" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0642386 0.0225648 0.001" pos="-0.152986 -0.387692 0.573984" quat="0.193654 -0.168688 0.0410801 0.965585" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0744703 0.0256586 0.001" pos="-0.0164298 -0.352538 0.614517" quat="0.903695 0.012407 -0.194859 0.381066" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0616115 0.0277011 0.001" pos="0.00337379 -0.451749 0.667043" quat="0.870091 -0.0143775 -0.321539 -0.373294" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0884495 0.0340971 0.001" pos="0.20924 -0.584744 0.91213" quat="0.945204 0.17382 -0.27368 -0.0384165" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0691576 0.0225714 0.001" pos="0.0860047 -0.649369 0.881715" quat="0.535576 -0.190824 0.268951 -0.777438" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.089238 0.0277637 0.001" pos="0.0921363 -0.788662 0.375958" quat="0.932279 -0.107483 0.314903 -0.141913" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.106656 0.0437644 0.001" pos="-0.115085 -0.804725 0.426329" quat="0.132156 0.16579 -0.603284 -0.768828" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102283 0.0429985 0.001" pos="0.208759 -0.492498 0.960613" quat="0.637446 0.252318 -0.208134 0.697624" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0891026 0.0377788 0.001" pos="0.123491 -0.42647 0.88301" quat="0.561456 -0.1054 -0.164032 0.804209" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0557901 0.0236309 0.001" pos="0.0736702 -0.519209 0.850593" quat="0.347943 -0.0287257 -0.292257 0.890335" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0498036 0.0209374 0.001" pos="0.364584 -0.475065 0.733314" quat="0.916531 -0.0550319 0.153349 0.365277" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0478623 0.015 0.001" pos="-0.0770887 -0.738881 0.442896" quat="-0.0400886 0.123935 -0.459561 -0.878542" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0844457 0.0358369 0.001" pos="0.149523 -0.594021 0.961986" quat="0.212246 -0.347057 -0.373517 -0.833659" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0491359 0.0213503 0.001" pos="-0.0339313 -0.767523 0.447129" quat="0.398166 -0.000754289 -0.106228 -0.911141" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.103993 0.0350737 0.001" pos="0.30159 -0.400533 0.723877" quat="0.63823 0.16463 0.176908 0.730933" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0530411 0.0206155 0.001" pos="0.357524 -0.485278 0.709308" quat="0.851469 0.379096 0.289829 0.217451" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0853815 0.0379795 0.001" pos="0.188479 -0.542908 0.92631" quat="0.941449 0.197358 -0.227047 0.152225" material="leaf"/>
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
    <body name="avocado" pos="0.00231974 -0.382631 0.529888" quat="0.99837 0.0206896 0.053197 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194516 0.0194516 0.0213855" pos="0 0 -0.00541998" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144006 0.0144006 0.0196779" pos="0 0 0.00712764" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0248055 -0.000627427 0.00161494 0.0534637" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000627427 0.00161494 0.0534637 -0.00250971 0.00645977 0.0821219" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00250971 0.00645977 0.0821219 -0.00564684 0.0145345 0.11078" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0210351 -0.00825199 0.551781" xyaxes="-0.998753 0.0499282 0 -0.00291115 -0.058234 0.998299" fovy="69.4"/>
  </worldbody>
</mujoco>
