<mujoco model="hard-v2-177">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279097" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279097 -0.0591769 -0.487285 0.490858" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0591769 -0.487285 0.490858 -0.132031 -0.371732 0.597906" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.132031 -0.371732 0.597906 -0.160797 -0.279442 0.645514" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.132031 -0.371732 0.597906 -0.126352 -0.286774 0.673531" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.132031 -0.371732 0.597906 -0.205786 -0.288543 0.641909" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0591769 -0.487285 0.490858 -0.0667913 -0.458597 0.63346" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0667913 -0.458597 0.63346 -0.0804937 -0.396583 0.71465" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0667913 -0.458597 0.63346 -0.0459488 -0.421345 0.717963" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0667913 -0.458597 0.63346 -0.112901 -0.420335 0.705938" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.279097 -0.0374517 -0.638631 0.474607" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0374517 -0.638631 0.474607 -0.182101 -0.732696 0.550102" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.182101 -0.732696 0.550102 -0.231789 -0.824318 0.626201" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.182101 -0.732696 0.550102 -0.230902 -0.774917 0.65495" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.182101 -0.732696 0.550102 -0.278567 -0.728796 0.609514" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0374517 -0.638631 0.474607 -0.0452549 -0.706407 0.611842" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0452549 -0.706407 0.611842 -0.0712872 -0.715245 0.710243" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0452549 -0.706407 0.611842 -0.111209 -0.724142 0.712062" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0374517 -0.638631 0.474607 -0.148725 -0.714194 0.581382" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.148725 -0.714194 0.581382 -0.206141 -0.720911 0.69011" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.148725 -0.714194 0.581382 -0.174651 -0.788369 0.661302" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.148725 -0.714194 0.581382 -0.180841 -0.804913 0.668779" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.279097 0.104786 -0.560261 0.420719" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.104786 -0.560261 0.420719 0.147703 -0.625905 0.502519" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.147703 -0.625905 0.502519 0.170321 -0.680261 0.551768" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.147703 -0.625905 0.502519 0.186615 -0.621087 0.581156" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.104786 -0.560261 0.420719 0.116436 -0.559878 0.539462" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.116436 -0.559878 0.539462 0.105499 -0.564838 0.632606" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.116436 -0.559878 0.539462 0.147781 -0.51826 0.596835" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.116436 -0.559878 0.539462 0.118919 -0.529924 0.614182" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.104786 -0.560261 0.420719 0.149895 -0.561005 0.548545" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.149895 -0.561005 0.548545 0.215127 -0.576699 0.606476" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.149895 -0.561005 0.548545 0.17264 -0.5313 0.636458" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.279097 0.034403 -0.471367 0.44189" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.034403 -0.471367 0.44189 0.00245766 -0.413926 0.536245" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.00245766 -0.413926 0.536245 -0.022215 -0.34912 0.571967" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.00245766 -0.413926 0.536245 0.0103896 -0.343144 0.575253" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.034403 -0.471367 0.44189 -0.00109264 -0.459297 0.570179" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.00109264 -0.459297 0.570179 0.000567939 -0.391358 0.649263" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.00109264 -0.459297 0.570179 0.0220994 -0.457117 0.660612" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.034403 -0.471367 0.44189 0.0535852 -0.466406 0.545079" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0535852 -0.466406 0.545079 0.0442023 -0.449672 0.612751" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0535852 -0.466406 0.545079 0.0609032 -0.479199 0.609364" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.000471507 -0.395303 0.64467 0.0120781 -0.353986 0.608931" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0407261 0.015 0.001" pos="-0.0721296 -0.727384 0.74722" quat="0.828129 -0.328059 -0.401616 -0.212799" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0729335 0.0269558 0.001" pos="0.00507834 -0.520702 0.642408" quat="0.392369 -0.344098 0.20184 -0.828797" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0866881 0.0311837 0.001" pos="0.261238 -0.714131 0.521316" quat="0.972292 -0.041082 0.16095 -0.164484" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0615428 0.0226534 0.001" pos="0.0963507 -0.515834 0.61344" quat="0.193257 0.22681 0.143008 0.9438" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0497112 0.017967 0.001" pos="-0.131597 -0.785499 0.70938" quat="0.582497 0.0563184 -0.0427246 -0.809753" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0774271 0.0256779 0.001" pos="0.183525 -0.462083 0.568497" quat="0.72903 -0.324671 -0.167127 0.57894" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0782167 0.0251992 0.001" pos="-0.340852 -0.749397 0.546778" quat="0.0770586 0.342573 -0.108329 -0.930038" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.08619 0.0385631 0.001" pos="-0.147468 -0.806637 0.690559" quat="0.84898 -0.378615 -0.187575 -0.317332" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0819934 0.0273864 0.001" pos="-0.213466 -0.253359 0.671754" quat="0.22495 -0.0613953 -0.40447 0.884326" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0556914 0.0181686 0.001" pos="-0.0222816 -0.505287 0.680439" quat="0.28952 -0.351269 0.263224 -0.850589" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0508383 0.0185174 0.001" pos="-0.201914 -0.74912 0.698738" quat="0.258651 0.438128 -0.0497185 0.85946" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0838275 0.0300818 0.001" pos="0.203761 -0.438509 0.622743" quat="0.756575 0.291624 0.28809 0.509464" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104691 0.0397895 0.001" pos="-0.000616598 -0.441553 0.779163" quat="0.854237 0.294678 -0.427908 0.0184261" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.107882 0.0432202 0.001" pos="-0.16868 -0.831413 0.695028" quat="0.49832 0.133545 -0.0892394 -0.851986" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0401861 0.0159961 0.001" pos="-0.134911 -0.734398 0.654941" quat="0.124429 0.199356 -0.180226 -0.95514" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0762023 0.0303343 0.001" pos="0.138443 -0.738438 0.495209" quat="0.613483 -0.00281832 0.327235 -0.718712" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.118854 0.041112 0.001" pos="-0.0406632 -0.286173 0.584239" quat="0.274773 -0.521056 -0.49832 0.636142" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.058915 0.0178151 0.001" pos="0.137723 -0.575539 0.6837" quat="0.362062 -0.367073 -0.0363453 -0.856065" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0898688 0.0273245 0.001" pos="0.266419 -0.658399 0.575739" quat="0.976878 0.137022 -0.137636 0.0893911" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0598204 0.0185169 0.001" pos="-0.10344 -0.251072 0.673166" quat="0.897849 -0.231289 -0.305367 0.217079" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0401447 0.015 0.001" pos="0.0695379 -0.445736 0.634934" quat="0.987468 0.113625 0.0196335 0.107752" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114958 0.0442818 0.001" pos="0.176838 -0.791219 0.484425" quat="0.705285 -0.166268 0.4832 -0.491371" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0487616 0.0213566 0.001" pos="-0.268271 -0.823238 0.636669" quat="0.319455 0.323904 -0.371744 -0.809222" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.121984 0.05 0.001" pos="-0.032096 -0.768204 0.814845" quat="0.851905 0.25105 -0.456381 -0.054295" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0439604 0.0192712 0.001" pos="-0.117058 -0.245656 0.666049" quat="0.924148 0.129901 -0.142043 0.330001" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0594983 0.0204705 0.001" pos="0.243208 -0.512861 0.626977" quat="0.916219 0.375722 0.0850891 0.110164" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0545696 0.0185399 0.001" pos="-0.206854 -0.810651 0.60393" quat="0.447352 -0.0744926 0.598402 -0.660486" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0807517 0.0308228 0.001" pos="0.264242 -0.581499 0.548209" quat="0.946893 0.214798 0.145062 0.190296" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0856444 0.0272095 0.001" pos="-0.0134983 -0.279826 0.505302" quat="0.539298 -0.310953 0.144262 0.769191" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0449822 0.0167798 0.001" pos="0.120245 -0.533422 0.661646" quat="-0.100004 0.261745 0.35011 0.893819" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.112493 0.0361113 0.001" pos="-0.0807896 -0.307534 0.474651" quat="0.172301 -0.447287 -0.28255 0.83091" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0928241 0.0321093 0.001" pos="-0.305458 -0.877797 0.568417" quat="0.271607 0.290886 0.00405426 -0.917387" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0512755 0.0164573 0.001" pos="-0.265651 -0.746125 0.67544" quat="0.224382 -0.0263102 0.584622 -0.779216" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0590622 0.0196414 0.001" pos="-0.0333761 -0.307768 0.515085" quat="0.551143 -0.3096 0.212396 0.745169" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0552009 0.0168954 0.001" pos="-0.120186 -0.434395 0.752501" quat="0.273604 -0.360719 -0.0813935 -0.887917" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.100688 0.0378495 0.001" pos="-0.172437 -0.870581 0.68348" quat="0.746752 -0.441638 0.120262 -0.48255" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0916298 0.0353925 0.001" pos="0.0397383 -0.272125 0.540508" quat="0.809154 -0.350074 -0.044615 0.469817" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0952078 0.0295007 0.001" pos="-0.16885 -0.902332 0.618663" quat="0.620644 0.411342 -0.0733944 -0.663485" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.118881 0.0403062 0.001" pos="-0.122199 -0.495123 0.789664" quat="0.208807 -0.438301 0.133547 -0.863977" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0463937 0.0195988 0.001" pos="0.176244 -0.508974 0.620822" quat="0.974094 0.134193 -0.0307993 0.1794" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0496829 0.015 0.001" pos="-0.207931 -0.782479 0.723063" quat="0.379914 0.382439 -0.320368 0.778955" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.069419 0.0285528 0.001" pos="-0.180126 -0.791559 0.728302" quat="0.791018 -0.168442 -0.165804 -0.564293" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0690829 0.030388 0.001" pos="-0.212223 -0.802726 0.708527" quat="0.581151 -0.355101 0.235249 -0.693415" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0720231 0.0261883 0.001" pos="-0.159012 -0.229966 0.614731" quat="0.729482 -0.345838 -0.151961 0.570228" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0621285 0.0220958 0.001" pos="0.0384321 -0.383192 0.671597" quat="0.27649 0.730617 0.534268 0.32297" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.115728 0.0478388 0.001" pos="-0.105398 -0.909715 0.648417" quat="0.856858 -0.233117 0.203127 -0.412542" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0848901 0.027331 0.001" pos="-0.0511172 -0.39793 0.68057" quat="0.356564 0.191434 -0.124849 0.905885" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.052981 0.0213052 0.001" pos="-0.0497584 -0.323342 0.576935" quat="0.261094 0.0212718 -0.17749 0.948617" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.103489 0.0353637 0.001" pos="-0.216498 -0.73521 0.742517" quat="0.499314 0.239898 -0.55951 0.616509" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0852824 0.0348527 0.001" pos="-0.184992 -0.876441 0.614473" quat="0.657336 -0.127851 0.467446 -0.577111" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.105764 0.0414989 0.001" pos="-0.0307668 -0.441379 0.815172" quat="0.83262 -0.112378 -0.461387 -0.285023" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0466535 0.0182178 0.001" pos="-0.133922 -0.422399 0.710533" quat="0.0995624 -0.150552 -0.26221 -0.947981" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0617332 0.0210121 0.001" pos="0.157707 -0.453877 0.560198" quat="0.748606 -0.17007 0.115392 0.630357" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0648375 0.0289179 0.001" pos="0.2507 -0.541998 0.636962" quat="0.993506 0.0931578 -0.0350478 -0.0551238" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108894 0.0369305 0.001" pos="-0.258777 -0.724797 0.707619" quat="0.0509209 0.351982 0.325717 0.876027" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0574952 0.0224429 0.001" pos="-0.178647 -0.277689 0.695497" quat="0.476307 0.576892 -0.153875 0.645484" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0808483 0.0362597 0.001" pos="0.154876 -0.483259 0.612696" quat="0.997242 0.0278336 -0.0627017 -0.0283386" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0409612 0.015 0.001" pos="-0.0840195 -0.438749 0.745391" quat="0.835264 0.0538356 -0.536989 -0.105252" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.114905 0.0356974 0.001" pos="-0.0308077 -0.300124 0.760181" quat="0.820543 0.441096 -0.341996 0.123215" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0895352 0.0389774 0.001" pos="0.15332 -0.527603 0.614114" quat="0.836879 -0.491835 0.0990871 -0.218892" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0906435 0.0273196 0.001" pos="-0.183191 -0.747551 0.745296" quat="0.512416 0.431358 -0.386949 0.633743" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100058 0.0382672 0.001" pos="-0.187735 -0.720779 0.625827" quat="0.0557471 0.156588 0.197183 -0.966173" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0632462 0.0233604 0.001" pos="0.159195 -0.679785 0.624874" quat="0.468807 -0.325298 -0.0299623 -0.820673" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0671813 0.0221725 0.001" pos="0.0217487 -0.387094 0.692984" quat="0.926536 -0.269087 0.00455311 0.262875" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0731138 0.023479 0.001" pos="-0.0993822 -0.236833 0.610819" quat="0.659499 -0.475398 -0.0387869 0.580993" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0446516 0.0171166 0.001" pos="-0.261289 -0.294075 0.620762" quat="0.0333297 0.183487 -0.0747666 -0.979608" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0932221 0.0353993 0.001" pos="-0.206272 -0.893586 0.61219" quat="0.589629 0.186663 0.203091 -0.759111" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0491811 0.0218812 0.001" pos="-0.214967 -0.830282 0.634152" quat="0.388393 0.187273 0.112954 -0.895165" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0646336 0.0235517 0.001" pos="-0.253818 -0.664917 0.667466" quat="0.28449 0.239266 0.645291 0.667396" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.118726 0.0397175 0.001" pos="-0.207284 -0.808301 0.673657" quat="0.370848 0.0195772 0.329642 -0.868" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0683555 0.0275014 0.001" pos="-0.110512 -0.503907 0.711059" quat="0.527153 -0.236657 -0.247086 -0.777851" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106957 0.0377614 0.001" pos="0.0390445 -0.573212 0.626195" quat="0.706646 -0.365647 0.152254 -0.586321" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104075 0.0461703 0.001" pos="-0.268826 -0.716454 0.651661" quat="0.122111 0.410027 0.111437 0.896966" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0708787 0.0225261 0.001" pos="-0.164883 -0.661378 0.701617" quat="0.379791 -0.0577895 -0.138517 0.912816" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0585618 0.0235018 0.001" pos="0.116295 -0.562053 0.664753" quat="0.16946 -0.345722 0.0346288 -0.922258" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123433 0.05 0.001" pos="-0.287199 -0.799073 0.612638" quat="0.296106 0.132012 -0.126082 -0.937549" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.105431 0.0411654 0.001" pos="-0.120793 -0.704652 0.769035" quat="0.911498 0.0549786 -0.396308 0.0953302" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.11295 0.0459996 0.001" pos="-0.373468 -0.700279 0.528571" quat="-0.00451137 -0.359343 -0.321116 0.876206" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0944073 0.0319004 0.001" pos="-0.247483 -0.252552 0.592781" quat="0.239094 -0.166513 0.230169 0.928509" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10349 0.0432142 0.001" pos="-0.270331 -0.863968 0.620632" quat="0.272101 0.211504 -0.0188784 -0.938547" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.114376 0.0435883 0.001" pos="-0.104434 -0.844416 0.680169" quat="0.573714 -0.305349 0.309389 -0.694184" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0441978 0.0167879 0.001" pos="-0.232842 -0.796097 0.659135" quat="0.0744862 0.00116307 0.108218 -0.991332" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115126 0.0444373 0.001" pos="0.101866 -0.681074 0.658172" quat="0.214369 -0.448198 -0.325002 -0.804698" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.072901 0.0323352 0.001" pos="-0.113108 -0.842142 0.635086" quat="0.740154 -0.528146 0.269889 -0.31685" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.102416 0.0354185 0.001" pos="-0.276965 -0.626912 0.564184" quat="0.518257 0.0740193 0.213663 0.82479" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0881376 0.0307395 0.001" pos="-0.299166 -0.738014 0.654895" quat="0.0580377 0.137783 -0.218179 -0.964389" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108869 0.0439598 0.001" pos="0.160034 -0.425821 0.631959" quat="0.971024 -0.108561 -0.186926 0.10191" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0583995 0.0229035 0.001" pos="-0.127925 -0.822033 0.610202" quat="0.783188 -0.375684 0.322014 -0.376543" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100182 0.0353635 0.001" pos="-0.0596024 -0.322794 0.724187" quat="0.816438 -0.21359 -0.257126 0.470845" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.076986 0.0295762 0.001" pos="-0.0406648 -0.293713 0.664557" quat="0.977892 -0.141707 -0.109928 0.107527" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.121776 0.0397393 0.001" pos="-0.18206 -0.46643 0.750565" quat="0.153591 -0.286524 0.0205902 -0.945457" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0884382 0.0275039 0.001" pos="0.240787 -0.489177 0.647953" quat="0.802924 0.112868 -0.209823 0.546395" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119632 0.0464699 0.001" pos="-0.236296 -0.714225 0.666687" quat="0.0158139 -0.157873 -0.117601 0.980304" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0893852 0.0277885 0.001" pos="-0.121414 -0.822779 0.696352" quat="0.600169 0.180332 -0.244774 -0.73984" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0776492 0.0246443 0.001" pos="-0.0427017 -0.800032 0.724922" quat="0.772161 0.211885 -0.307923 -0.513863" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0545257 0.0230131 0.001" pos="-0.0162041 -0.392202 0.727825" quat="0.968045 -0.0868309 -0.214783 0.0960029" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0950049 0.0393937 0.001" pos="-0.0452026 -0.37803 0.683146" quat="0.467728 0.0230141 -0.390084 0.792803" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0461498 0.015 0.001" pos="-0.148676 -0.676081 0.717129" quat="0.435145 -0.0655758 -0.226175 0.869019" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0958254 0.0365136 0.001" pos="-0.20796 -0.705489 0.738231" quat="0.640164 0.440107 -0.170128 0.606261" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.115144 0.05 0.001" pos="-0.128732 -0.819328 0.712547" quat="0.928989 -0.0397316 -0.29329 -0.222222" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0600921 0.0257053 0.001" pos="-0.167061 -0.295713 0.560461" quat="0.571483 -0.0109012 0.599229 0.560547" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.042943 0.0152046 0.001" pos="0.20939 -0.538854 0.645039" quat="0.422333 0.58152 0.0297559 0.694682" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11479 0.0478348 0.001" pos="-0.278367 -0.861421 0.515386" quat="0.354466 0.327003 0.0161687 -0.875878" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.102832 0.0382356 0.001" pos="-0.291897 -0.898194 0.55682" quat="0.325622 0.37271 -0.0856104 -0.864713" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0961028 0.032876 0.001" pos="0.0535897 -0.374157 0.703499" quat="0.968117 -0.103468 0.0432993 0.223983" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.100789 0.0364577 0.001" pos="-0.0339877 -0.349556 0.733444" quat="0.847727 -0.250864 -0.343609 0.316796" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.119349 0.0468576 0.001" pos="-0.0865267 -0.754427 0.725233" quat="0.902337 0.123713 -0.401038 -0.0982461" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.085727 0.0291702 0.001" pos="-0.222681 -0.737796 0.676352" quat="0.44786 -0.552819 -0.404527 -0.574604" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0796647 0.0243351 0.001" pos="-0.133022 -0.816182 0.713284" quat="0.610444 0.107056 -0.14747 -0.770811" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0612188 0.0239745 0.001" pos="0.246076 -0.574763 0.569849" quat="0.890405 0.311843 0.18067 0.278014" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0654357 0.0256205 0.001" pos="0.0269376 -0.43052 0.689719" quat="0.88563 0.463551 0.00158518 0.0278989" material="leaf"/>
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
    <body name="avocado" pos="0.0054215 -0.361918 0.519412" quat="0.997179 -0.0416365 0.0624465 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021679 0.021679 0.0221296" pos="0 0 -0.00395686" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017456 0.017456 0.0208829" pos="0 0 0.00520354" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0240864 -0.000509478 4.8461e-05 0.046057" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000509478 4.8461e-05 0.046057 -0.00203791 0.000193844 0.0680276" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00203791 0.000193844 0.0680276 -0.0045853 0.000436149 0.0899982" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00322314 0.00429535 0.503699" xyaxes="-0.998473 0.0552455 0 0.00152682 0.0275949 0.999618" fovy="69.4"/>
  </worldbody>
</mujoco>
