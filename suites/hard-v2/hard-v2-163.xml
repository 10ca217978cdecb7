<mujoco model="hard-v2-163">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.26233" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.26233 0.0984156 -0.555449 0.445778" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0984156 -0.555449 0.445778 0.116075 -0.50953 0.595229" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.116075 -0.50953 0.595229 0.165329 -0.43686 0.671934" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.116075 -0.50953 0.595229 0.185035 -0.459603 0.684572" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.116075 -0.50953 0.595229 0.173005 -0.472897 0.666545" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0984156 -0.555449 0.445778 0.218095 -0.622297 0.507844" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.218095 -0.622297 0.507844 0.270348 -0.699517 0.536198" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.218095 -0.622297 0.507844 0.322335 -0.664631 0.511232" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.218095 -0.622297 0.507844 0.317927 -0.639225 0.514375" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.26233 0.00266808 -0.477376 0.405125" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.00266808 -0.477376 0.405125 0.04537 -0.427027 0.484904" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.04537 -0.427027 0.484904 0.0928894 -0.414378 0.548021" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.04537 -0.427027 0.484904 0.0819755 -0.379224 0.514458" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.00266808 -0.477376 0.405125 0.0327257 -0.468867 0.499321" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0327257 -0.468867 0.499321 0.0518419 -0.479474 0.559861" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0327257 -0.468867 0.499321 0.0313893 -0.482579 0.567474" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00266808 -0.477376 0.405125 -0.0294209 -0.395851 0.474647" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0294209 -0.395851 0.474647 -0.0669407 -0.358984 0.538241" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0294209 -0.395851 0.474647 -0.0210719 -0.362526 0.536291" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0294209 -0.395851 0.474647 -0.0457028 -0.355288 0.538006" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.26233 -0.0222767 -0.614227 0.490836" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0222767 -0.614227 0.490836 -0.00462435 -0.64422 0.664802" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.00462435 -0.64422 0.664802 -0.037544 -0.686424 0.792264" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.00462435 -0.64422 0.664802 0.0380615 -0.68068 0.770532" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0222767 -0.614227 0.490836 -0.0713353 -0.596143 0.658671" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0713353 -0.596143 0.658671 -0.0927184 -0.554043 0.757012" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0713353 -0.596143 0.658671 -0.0496576 -0.579995 0.761169" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0713353 -0.596143 0.658671 -0.079734 -0.532189 0.777096" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0222767 -0.614227 0.490836 -0.0532522 -0.716858 0.603383" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0532522 -0.716858 0.603383 -0.116083 -0.760702 0.667499" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0532522 -0.716858 0.603383 -0.0772495 -0.803417 0.664089" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.079734 -0.532189 0.777096 -0.00633133 -0.340225 0.684902" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.109379 0.0380717 0.001" pos="0.141292 -0.624555 0.746609" quat="0.758602 -0.623642 -0.139244 0.127298" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0649622 0.0198272 0.001" pos="0.0147161 -0.553949 0.537533" quat="0.625726 0.0129272 -0.0464146 -0.778553" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.116652 0.0475475 0.001" pos="-0.0408367 -0.231869 0.524095" quat="0.765046 -0.082692 -0.0143142 0.638484" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0619623 0.0201046 0.001" pos="0.294979 -0.718235 0.478846" quat="0.739837 0.167432 0.128706 -0.638782" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.112013 0.0372363 0.001" pos="0.412372 -0.585794 0.48673" quat="0.925587 0.188764 0.161162 0.285802" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.040797 0.0180551 0.001" pos="-0.130595 -0.555331 0.750625" quat="0.0666546 -0.116425 -0.442401 -0.886726" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0734629 0.023119 0.001" pos="-0.145979 -0.351514 0.504677" quat="0.0724882 -0.144193 0.0177537 0.986731" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0898273 0.0320844 0.001" pos="0.047212 -0.285789 0.515375" quat="0.726996 0.545137 0.32949 0.256396" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0778683 0.0304383 0.001" pos="0.363361 -0.586669 0.457359" quat="0.807244 -0.364925 0.184635 0.425554" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.090166 0.0290322 0.001" pos="0.249504 -0.513697 0.621148" quat="0.986377 0.022308 0.0832877 -0.140094" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103917 0.042222 0.001" pos="0.0082599 -0.456375 0.766194" quat="0.930308 0.0427635 0.0254017 0.363391" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.106642 0.0454529 0.001" pos="-0.164657 -0.782456 0.559724" quat="0.216121 0.298606 -0.0110478 -0.929518" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0667374 0.0295298 0.001" pos="-0.15063 -0.697913 0.622623" quat="0.225999 -0.020151 0.0570177 0.972249" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0772309 0.0340993 0.001" pos="0.156468 -0.398955 0.583903" quat="0.767779 0.0984983 0.387211 0.50088" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123736 0.0439434 0.001" pos="0.334595 -0.737708 0.434459" quat="0.8152 0.107721 0.278405 -0.496323" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111729 0.0410429 0.001" pos="-0.0479935 -0.234445 0.524406" quat="0.653419 -0.384445 -0.266606 0.595119" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0548998 0.0184296 0.001" pos="0.324108 -0.682243 0.551481" quat="0.857035 -0.0594104 -0.29553 -0.417879" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0455513 0.0183679 0.001" pos="0.115211 -0.452001 0.667515" quat="0.421292 0.269963 -0.149257 0.852851" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0571507 0.0236397 0.001" pos="0.337192 -0.690466 0.561804" quat="0.973633 0.123551 -0.17132 0.0861578" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0553282 0.0166014 0.001" pos="-0.0995384 -0.702466 0.768631" quat="0.163365 -0.00730486 0.30003 -0.939809" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0971703 0.0311988 0.001" pos="-0.12245 -0.435242 0.597018" quat="0.257828 -0.424185 0.289678 -0.818338" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0925697 0.0384073 0.001" pos="-0.0687732 -0.823423 0.740978" quat="0.847678 0.0366913 -0.417019 -0.325869" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107045 0.0457254 0.001" pos="0.0667584 -0.330634 0.550909" quat="0.927502 0.258961 -0.131476 0.235358" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0551966 0.0211919 0.001" pos="-0.0169071 -0.748393 0.773085" quat="0.773993 -0.109358 0.083884 -0.618012" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.114569 0.0361659 0.001" pos="0.0193993 -0.271167 0.506021" quat="0.533014 0.0232501 0.058316 0.843774" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0680676 0.0285954 0.001" pos="0.306689 -0.734544 0.503009" quat="0.739221 -0.183411 0.21129 -0.612592" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.103675 0.0460585 0.001" pos="-0.00220013 -0.481323 0.781129" quat="0.927603 -0.143754 -0.158297 0.306315" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.116802 0.05 0.001" pos="0.364958 -0.699587 0.604652" quat="0.843528 -0.228578 -0.311533 -0.373042" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11649 0.0373958 0.001" pos="0.0709885 -0.752947 0.770218" quat="0.866816 -0.325078 -0.0101594 -0.377956" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0953968 0.0311338 0.001" pos="0.0140883 -0.277351 0.497133" quat="0.436881 0.739103 0.47009 0.20464" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0471991 0.015 0.001" pos="0.0931401 -0.655517 0.76725" quat="0.844408 0.50112 0.0723552 0.174982" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.10704 0.0459885 0.001" pos="0.148206 -0.546405 0.53563" quat="0.904953 0.300505 -0.0399815 -0.298595" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.071049 0.0265669 0.001" pos="0.328624 -0.663256 0.496819" quat="0.970302 0.184233 0.155379 -0.020717" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0489795 0.015 0.001" pos="-0.0383345 -0.574737 0.792326" quat="0.893008 0.107108 -0.388001 -0.201298" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0827892 0.0360783 0.001" pos="-0.0429925 -0.469887 0.759787" quat="0.775981 0.390006 0.207898 0.450031" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.097606 0.0343837 0.001" pos="-0.154493 -0.595097 0.823082" quat="0.057052 -0.399026 0.482491 -0.777641" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0958666 0.0327264 0.001" pos="0.131956 -0.624756 0.781599" quat="0.962734 -0.0549437 -0.0827158 0.25156" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0857583 0.0302288 0.001" pos="-0.0200185 -0.496966 0.71337" quat="0.829423 -0.341125 -0.211685 0.388434" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0439874 0.0189258 0.001" pos="-0.000548448 -0.319307 0.542498" quat="0.8888 -0.292149 -0.175988 0.306124" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117629 0.0455929 0.001" pos="0.0217344 -0.275675 0.577315" quat="0.723028 -0.530451 -0.405114 0.178144" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.116345 0.0420311 0.001" pos="0.0200488 -0.291554 0.45583" quat="0.574581 -0.166915 0.0240465 0.800886" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116845 0.038779 0.001" pos="-0.168652 -0.694555 0.789225" quat="0.0333479 0.00160088 0.102716 -0.99415" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0620764 0.0236167 0.001" pos="0.0800146 -0.430129 0.590996" quat="0.896853 -0.10016 -0.267995 0.337345" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0954172 0.039895 0.001" pos="-0.142146 -0.392767 0.502483" quat="0.0243465 -0.066235 0.00298609 -0.997503" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0814502 0.0255743 0.001" pos="-0.101508 -0.282961 0.507066" quat="0.403513 -0.218818 -0.0822105 0.884611" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0833254 0.0258078 0.001" pos="0.0290284 -0.7549 0.810636" quat="0.878276 -0.248825 -0.0139057 -0.408074" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0903395 0.0355317 0.001" pos="0.340084 -0.705958 0.443816" quat="0.815814 0.121726 0.336735 -0.454137" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0541365 0.0220668 0.001" pos="0.0860611 -0.324324 0.472634" quat="0.687252 -0.239231 0.213187 0.651923" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.120619 0.05 0.001" pos="-0.20329 -0.821991 0.637861" quat="0.134823 0.0350274 0.165045 -0.9764" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.111494 0.0339607 0.001" pos="0.059908 -0.658487 0.867917" quat="0.899826 0.274803 -0.269698 0.205086" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0466813 0.0200804 0.001" pos="0.0827734 -0.455981 0.586043" quat="0.951502 0.102708 -0.165989 0.237787" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0671898 0.0258396 0.001" pos="-0.0735627 -0.591703 0.829358" quat="0.642605 -0.347599 -0.229812 -0.642977" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.041616 0.0180273 0.001" pos="0.1566 -0.463233 0.730225" quat="0.305141 -0.440009 -0.474109 -0.698929" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0679516 0.0268919 0.001" pos="-0.0890325 -0.829471 0.641297" quat="0.688491 0.267595 -0.195389 -0.645133" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0680016 0.0213387 0.001" pos="-0.148851 -0.704375 0.604939" quat="0.137744 -0.12874 -0.149633 0.970599" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.118988 0.0403464 0.001" pos="0.197026 -0.376164 0.584562" quat="0.815764 0.158771 0.309772 0.461912" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0980462 0.0303733 0.001" pos="-0.133877 -0.86141 0.590969" quat="0.418311 0.241651 0.180444 -0.856774" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116287 0.0416194 0.001" pos="0.122271 -0.445046 0.798962" quat="-0.0778583 0.504883 0.237231 0.826288" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0913359 0.0332471 0.001" pos="-0.0737994 -0.432197 0.596079" quat="0.507101 -0.294276 -0.283285 -0.758947" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0664284 0.0228734 0.001" pos="0.239682 -0.505537 0.652107" quat="0.979891 0.00144152 0.0383622 -0.195808" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123392 0.0462887 0.001" pos="0.20328 -0.427123 0.527929" quat="0.987288 0.0605687 -0.0892829 -0.116713" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0612694 0.01968 0.001" pos="0.0943594 -0.418952 0.573177" quat="0.802612 -0.379344 -0.307566 0.342512" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.103007 0.0325727 0.001" pos="-0.0560204 -0.609929 0.861006" quat="0.762322 -0.135474 -0.397085 -0.492784" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109239 0.0362346 0.001" pos="-0.0207422 -0.611188 0.840613" quat="0.516229 -0.723309 -0.00929768 -0.458525" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.044793 0.0182691 0.001" pos="0.0660561 -0.709258 0.722114" quat="0.883376 -0.262238 0.228956 -0.313779" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0913598 0.0290858 0.001" pos="0.00285359 -0.468825 0.770285" quat="0.9365 -0.0923783 -0.0393129 0.33599" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0910262 0.0388291 0.001" pos="0.212954 -0.390616 0.617926" quat="0.840837 -0.103136 0.167234 0.504371" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.116913 0.0444298 0.001" pos="0.0623578 -0.764212 0.81545" quat="0.866423 0.3389 -0.260877 -0.257684" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113104 0.0444596 0.001" pos="0.0329686 -0.672933 0.79193" quat="0.902659 -0.0877609 -0.0930555 -0.410907" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.12151 0.0432107 0.001" pos="0.000571111 -0.808718 0.766925" quat="0.579139 -0.21339 0.222782 -0.754606" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0860017 0.0310395 0.001" pos="-0.181528 -0.695457 0.708258" quat="0.338731 0.247551 0.0659541 0.905334" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.103715 0.039888 0.001" pos="0.341413 -0.692548 0.404947" quat="0.803306 0.154215 0.498578 -0.286944" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0857214 0.035776 0.001" pos="-0.169699 -0.801667 0.704024" quat="0.0113964 0.20232 -0.0122185 0.979177" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.081112 0.0329392 0.001" pos="-0.187152 -0.536187 0.75601" quat="0.0879863 -0.0314742 -0.282334 0.954754" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0737168 0.0316982 0.001" pos="0.136688 -0.349637 0.453275" quat="0.901311 -0.105059 0.340369 0.246474" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.121022 0.05 0.001" pos="-0.200021 -0.828308 0.627439" quat="0.140975 0.111862 -0.112578 -0.97721" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0918283 0.030823 0.001" pos="-0.00126986 -0.282879 0.521427" quat="0.807801 0.255751 0.0762066 0.525587" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.122176 0.0414641 0.001" pos="0.0747002 -0.522139 0.758942" quat="0.755305 -0.618704 -0.130435 0.172357" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0610069 0.0226654 0.001" pos="0.124926 -0.480475 0.567563" quat="0.840731 -0.0625857 -0.113779 -0.525651" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0725096 0.0316313 0.001" pos="0.000865321 -0.647722 0.740031" quat="0.904084 -0.144914 -0.0626684 -0.39712" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.105951 0.0352332 0.001" pos="0.0304799 -0.596265 0.57089" quat="0.613475 -0.211333 0.135494 -0.748751" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0610184 0.0264754 0.001" pos="0.250788 -0.761338 0.497817" quat="0.549402 0.275362 0.0589652 -0.786674" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0725073 0.0275209 0.001" pos="0.0575185 -0.299444 0.488103" quat="0.584199 -0.137728 0.0699145 0.796778" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0952987 0.0402349 0.001" pos="0.234322 -0.543436 0.725078" quat="0.619238 -0.618858 0.0883228 -0.47514" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0798758 0.0246705 0.001" pos="-0.16967 -0.81517 0.613174" quat="0.400985 0.206593 0.234344 -0.86117" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0948395 0.0330548 0.001" pos="-0.0650505 -0.590057 0.824509" quat="0.578333 0.113955 -0.288092 0.754684" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0441473 0.0158681 0.001" pos="-0.123596 -0.570775 0.776971" quat="0.259934 -0.209299 -0.226843 -0.91497" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0791467 0.0279921 0.001" pos="0.145538 -0.464322 0.769152" quat="-0.298937 -0.453703 0.494369 -0.67852" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0647103 0.0279947 0.001" pos="0.180124 -0.380365 0.677437" quat="0.589605 0.348658 0.425591 0.591334" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0449116 0.0192475 0.001" pos="-0.0388798 -0.54948 0.77873" quat="0.966075 -0.0681658 -0.244949 0.0453135" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.123355 0.0456573 0.001" pos="0.199338 -0.421115 0.569738" quat="0.875352 -0.408568 -0.133127 -0.221604" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0746859 0.0225307 0.001" pos="-0.114957 -0.663651 0.750375" quat="0.0375118 0.0297383 0.178495 0.982776" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114282 0.05 0.001" pos="-0.112805 -0.277006 0.523812" quat="0.364415 0.139969 0.318905 0.863661" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.100358 0.0398664 0.001" pos="-0.147404 -0.720388 0.783059" quat="0.125336 0.0901189 -0.346872 -0.925121" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0745964 0.0332867 0.001" pos="0.321747 -0.591785 0.537665" quat="0.943131 -0.137753 -0.203316 0.224031" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0717992 0.0303033 0.001" pos="-0.172596 -0.579925 0.761404" quat="0.128264 -0.0873991 -0.0930354 -0.983491" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0460489 0.01978 0.001" pos="0.0752647 -0.446534 0.58651" quat="0.915108 -0.145241 -0.259705 0.272094" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0476875 0.0183911 0.001" pos="0.0811769 -0.682219 0.717921" quat="0.945289 0.285185 0.0559091 -0.148229" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0608055 0.026531 0.001" pos="-0.100106 -0.774342 0.720867" quat="-0.106727 0.551633 0.278949 0.77878" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0424164 0.0150653 0.001" pos="0.309717 -0.713529 0.496823" quat="0.917279 -0.0378775 0.378659 -0.117395" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0513499 0.0181002 0.001" pos="0.0325389 -0.662061 0.770191" quat="0.949612 0.105815 -0.286653 0.0697873" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0806493 0.030962 0.001" pos="-0.0494914 -0.58896 0.780736" quat="0.423709 0.420067 0.173669 0.783488" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0429976 0.0160889 0.001" pos="-0.125093 -0.522413 0.72065" quat="0.399201 -0.117794 -0.0319645 0.908703" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0778223 0.0310771 0.001" pos="-0.0245758 -0.550209 0.545579" quat="0.388945 -0.210381 0.355461 -0.823474" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0590198 0.0197803 0.001" pos="-0.131111 -0.782456 0.596484" quat="0.287878 0.336578 -0.0934006 -0.891694" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.104375 0.0318066 0.001" pos="0.141872 -0.520213 0.589422" quat="0.979174 -0.061326 -0.0941906 -0.169071" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0495535 0.0175409 0.001" pos="-0.0253507 -0.320934 0.569699" quat="0.718821 0.55266 -0.0149293 0.421475" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.118297 0.0388289 0.001" pos="0.342396 -0.760147 0.423957" quat="0.761242 0.124919 0.341045 -0.537209" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.042378 0.0172044 0.001" pos="-0.0488855 -0.520137 0.756829" quat="0.909688 -0.188069 -0.163331 0.332297" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.113913 0.0446331 0.001" pos="0.153409 -0.522384 0.543647" quat="0.87831 0.131446 -0.128366 -0.44138" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.101664 0.0350971 0.001" pos="-0.138837 -0.450147 0.732131" quat="0.544288 0.0708484 0.288923 0.784382" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0610696 0.0213111 0.001" pos="0.217788 -0.485366 0.669658" quat="0.969091 0.0960175 -0.166306 -0.154873" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.102196 0.042151 0.001" pos="-0.0541159 -0.256427 0.505961" quat="0.544977 0.258516 0.475917 0.640056" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0966067 0.0398231 0.001" pos="-0.184709 -0.820871 0.65524" quat="0.100254 0.0369384 -0.147562 -0.983265" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.109631 0.0429432 0.001" pos="-0.13503 -0.885985 0.590761" quat="0.451224 0.254151 0.181035 -0.836081" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.10199 0.0414757 0.001" pos="-0.0445904 -0.686531 0.809245" quat="0.694592 -0.197986 -0.100775 -0.684243" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119245 0.0459165 0.001" pos="0.0813894 -0.701456 0.844453" quat="0.955802 0.128243 -0.261388 -0.0409002" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0997543 0.0342489 0.001" pos="0.0252449 -0.60897 0.837049" quat="0.832114 0.218165 -0.278775 0.426936" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.041093 0.015 0.001" pos="0.210121 -0.470922 0.628842" quat="0.971271 0.105293 0.208489 0.0455946" material="leaf"/>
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
    <body name="avocado" pos="0.0183646 -0.367038 0.592963" quat="0.991012 -0.0958751 -0.0932907 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217901 0.0217901 0.0200074" pos="0 0 -0.00733887" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142801 0.0142801 0.0176952" pos="0 0 0.00965111" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253463 -0.000754057 0.000934106 0.0496674" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000754057 0.000934106 0.0496674 -0.00301623 0.00373643 0.0739885" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00301623 0.00373643 0.0739885 -0.00678651 0.00840696 0.0983096" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00891991 0.0245565 0.63519" xyaxes="-0.99893 -0.0462522 0 0.00127525 -0.0275422 0.99962" fovy="69.4"/>
  </worldbody>
</mujoco>
