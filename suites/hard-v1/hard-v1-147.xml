<mujoco model="hard-v1-147">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.326388" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.326388 -0.057661 -0.533256 0.472379" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.057661 -0.533256 0.472379 -0.0705885 -0.491718 0.571383" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0705885 -0.491718 0.571383 -0.111131 -0.465753 0.625184" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0705885 -0.491718 0.571383 -0.115209 -0.478724 0.620789" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0705885 -0.491718 0.571383 -0.0623286 -0.46929 0.64499" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.057661 -0.533256 0.472379 -0.168434 -0.510609 0.53758" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.168434 -0.510609 0.53758 -0.241474 -0.460419 0.556656" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.168434 -0.510609 0.53758 -0.247989 -0.477844 0.555432" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.168434 -0.510609 0.53758 -0.264503 -0.476552 0.55732" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.326388 0.00700887 -0.620915 0.537941" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.00700887 -0.620915 0.537941 -0.0623402 -0.692028 0.647004" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0623402 -0.692028 0.647004 -0.133556 -0.695911 0.718686" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0623402 -0.692028 0.647004 -0.119363 -0.743626 0.693515" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0623402 -0.692028 0.647004 -0.143012 -0.743134 0.708669" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.00700887 -0.620915 0.537941 0.0651781 -0.731478 0.627236" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0651781 -0.731478 0.627236 0.0687016 -0.822825 0.656955" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0651781 -0.731478 0.627236 0.148054 -0.767646 0.708679" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.326388 0.0844967 -0.571389 0.464952" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0844967 -0.571389 0.464952 0.190689 -0.558448 0.518942" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.190689 -0.558448 0.518942 0.239192 -0.544433 0.595512" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.190689 -0.558448 0.518942 0.262755 -0.53494 0.525306" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.190689 -0.558448 0.518942 0.234199 -0.558779 0.583661" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0844967 -0.571389 0.464952 0.208157 -0.582424 0.497556" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.208157 -0.582424 0.497556 0.287396 -0.588608 0.558601" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.208157 -0.582424 0.497556 0.285799 -0.562574 0.557772" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.208157 -0.582424 0.497556 0.294117 -0.615701 0.511225" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0844967 -0.571389 0.464952 0.200495 -0.632315 0.494483" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.200495 -0.632315 0.494483 0.255095 -0.669982 0.553482" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.200495 -0.632315 0.494483 0.274394 -0.644663 0.541275" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.326388 0.0544639 -0.465244 0.457842" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0544639 -0.465244 0.457842 0.0360194 -0.430907 0.550825" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0360194 -0.430907 0.550825 0.0153106 -0.369231 0.586344" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0360194 -0.430907 0.550825 0.0413235 -0.369342 0.584602" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0360194 -0.430907 0.550825 0.053652 -0.366627 0.594821" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0544639 -0.465244 0.457842 0.0580005 -0.443797 0.566776" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0580005 -0.443797 0.566776 0.042389 -0.426537 0.652209" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0580005 -0.443797 0.566776 0.0969494 -0.401203 0.614111" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0580005 -0.443797 0.566776 0.0363975 -0.425443 0.637355" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0544639 -0.465244 0.457842 0.0600263 -0.374959 0.523882" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0600263 -0.374959 0.523882 0.0559602 -0.305709 0.526531" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0600263 -0.374959 0.523882 0.0891508 -0.325475 0.567993" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.326388 -0.0479408 -0.44405 0.587909" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0479408 -0.44405 0.587909 -0.0842928 -0.311891 0.69809" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0479408 -0.44405 0.587909 -0.0182935 -0.348965 0.757591" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0182935 -0.348965 0.757591 -0.0304918 -0.331367 0.7792" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0182935 -0.348965 0.757591 -0.00468428 -0.336535 0.794664" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0479408 -0.44405 0.587909 -0.038425 -0.351389 0.733202" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.038425 -0.351389 0.733202 -0.0534263 -0.337582 0.793164" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.038425 -0.351389 0.733202 -0.0375928 -0.323158 0.75347" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.0322351 -0.393679 0.677798 0.0107593 -0.367406 0.655564" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0573392 0.0205912 0.001" pos="0.178388 -0.757072 0.64125" quat="0.872301 -0.418104 0.238808 0.085156" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0831434 0.0309894 0.001" pos="0.328232 -0.618109 0.528279" quat="0.934649 -0.280024 -0.019778 0.218235" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0710454 0.0272479 0.001" pos="0.289097 -0.643699 0.550644" quat="0.820574 -0.271347 0.00150562 -0.503017" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0430561 0.015 0.001" pos="0.258231 -0.498845 0.568542" quat="0.707845 -0.507269 -0.203154 0.447618" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122674 0.0446005 0.001" pos="0.211269 -0.654837 0.722561" quat="0.892291 0.088723 -0.0955435 0.432223" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0766345 0.0289546 0.001" pos="0.311147 -0.596816 0.581315" quat="0.938465 -0.174271 0.103415 -0.279677" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102636 0.0424241 0.001" pos="0.0771757 -0.317047 0.650608" quat="0.787684 -0.127019 -0.163286 0.580309" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0751168 0.0285144 0.001" pos="-0.106946 -0.362485 0.756278" quat="0.288649 -0.497666 -0.210785 -0.790304" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0429089 0.0150837 0.001" pos="0.105895 -0.801658 0.650214" quat="0.700649 -0.303256 0.333166 -0.553287" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0546961 0.0241317 0.001" pos="-0.265276 -0.527411 0.511905" quat="0.232092 0.296592 -0.0869973 -0.922279" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0493811 0.021477 0.001" pos="0.195615 -0.72695 0.702036" quat="0.893818 -0.311118 -0.0801322 0.312847" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0590367 0.0216642 0.001" pos="-0.311489 -0.52608 0.573878" quat="0.341846 -0.126947 -0.0112214 -0.931075" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0966545 0.0427986 0.001" pos="0.327678 -0.548641 0.529846" quat="0.980956 0.0878617 0.170495 0.0306143" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.113252 0.0472157 0.001" pos="-0.292929 -0.533976 0.638095" quat="0.286565 -0.32144 -0.266487 -0.862288" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0905348 0.0394506 0.001" pos="0.0418842 -0.513451 0.695338" quat="0.683543 -0.242413 -0.16483 -0.668458" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0728016 0.0301942 0.001" pos="-0.0911884 -0.310069 0.593341" quat="0.55253 -0.227689 0.190316 0.778876" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0627716 0.0245376 0.001" pos="0.262613 -0.617805 0.602738" quat="0.471467 0.628894 -0.00623219 0.618201" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0776679 0.027121 0.001" pos="-0.00560625 -0.260638 0.812663" quat="0.870274 -0.0253403 -0.134667 0.473124" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0528322 0.0172723 0.001" pos="0.17747 -0.755435 0.64664" quat="0.962813 -0.110878 0.245479 0.0209077" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0659054 0.0229978 0.001" pos="0.31634 -0.620708 0.492733" quat="0.829176 -0.427455 0.35216 -0.0757189" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0956048 0.0422348 0.001" pos="-0.284565 -0.52708 0.626288" quat="0.285981 -0.322142 -0.265415 -0.862551" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0532347 0.0194707 0.001" pos="-0.157817 -0.482582 0.58033" quat="0.109181 0.116847 0.477317 -0.864057" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.103325 0.0399675 0.001" pos="0.284458 -0.511355 0.644264" quat="0.610093 0.372756 -0.217002 0.664642" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.120327 0.039912 0.001" pos="-0.135071 -0.816383 0.780312" quat="0.644447 -0.281236 -0.0435926 -0.709715" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0714737 0.0230738 0.001" pos="0.154176 -0.69788 0.746706" quat="0.797941 0.0211201 -0.388693 0.460175" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0441088 0.0192553 0.001" pos="-0.132029 -0.791449 0.661168" quat="0.573423 0.253064 0.138811 -0.766731" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0486046 0.0197771 0.001" pos="-0.0862105 -0.711048 0.749936" quat="0.814974 -0.0405803 -0.546977 -0.187047" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108054 0.0329604 0.001" pos="-0.152745 -0.582947 0.674371" quat="0.521157 -0.275456 0.00916523 -0.807735" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.124093 0.0452355 0.001" pos="-0.295404 -0.461668 0.432302" quat="0.13011 -0.483245 0.0207391 0.865515" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0743371 0.0328921 0.001" pos="0.337539 -0.634535 0.568985" quat="0.829725 0.318013 -0.22816 -0.397953" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.043333 0.015 0.001" pos="0.264319 -0.519675 0.580783" quat="0.595725 0.293981 -0.131263 0.735838" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.123378 0.0482548 0.001" pos="0.085162 -0.90097 0.546799" quat="0.564388 0.491825 0.123373 -0.651424" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0908895 0.0292907 0.001" pos="-0.0595749 -0.382197 0.651696" quat="0.823902 0.155373 -0.116758 0.532365" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0608516 0.0246629 0.001" pos="-0.297685 -0.500069 0.540387" quat="0.18797 0.139714 -0.23441 -0.943504" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0783549 0.0274144 0.001" pos="-0.167828 -0.476324 0.545224" quat="0.0865469 -0.22795 0.106803 0.96392" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0480913 0.0152587 0.001" pos="0.14265 -0.804246 0.651941" quat="0.837352 -0.146824 0.301104 -0.431996" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112827 0.044358 0.001" pos="0.381524 -0.567526 0.58967" quat="0.91788 0.0690334 -0.318153 0.226958" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.122316 0.05 0.001" pos="-0.178689 -0.812225 0.678709" quat="0.487556 0.104089 -0.0658144 -0.864363" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0888082 0.0312762 0.001" pos="-0.00286051 -0.268877 0.664539" quat="0.923163 -0.00268856 0.0426474 0.382027" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0950297 0.0320309 0.001" pos="-0.148282 -0.279642 0.620423" quat="0.393696 -0.114232 0.333102 0.849115" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0812317 0.0335214 0.001" pos="-0.0939363 -0.76063 0.764681" quat="0.593407 -0.491166 -0.0687923 -0.63395" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0971267 0.0352644 0.001" pos="-0.0461334 -0.563565 0.701635" quat="0.7482 0.11877 -0.435004 -0.486684" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.107379 0.0325793 0.001" pos="-0.298224 -0.466004 0.65733" quat="0.0381972 0.478594 -0.0634801 0.874905" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.115435 0.0411217 0.001" pos="0.377231 -0.528136 0.525345" quat="0.859637 -0.385694 -0.197266 0.270834" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0799514 0.0249286 0.001" pos="0.0576579 -0.396349 0.660216" quat="0.731445 0.255549 -0.585995 0.237262" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.109734 0.0484101 0.001" pos="-0.0237808 -0.324316 0.638026" quat="0.467614 0.0902067 0.193913 0.85767" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0482938 0.0173584 0.001" pos="-0.25464 -0.427828 0.528902" quat="0.539086 -0.317055 -0.109164 0.772622" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0561523 0.0216562 0.001" pos="-0.0565366 -0.402019 0.817658" quat="0.674351 -0.0813182 -0.27254 -0.68144" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0910976 0.034689 0.001" pos="0.0857022 -0.325923 0.547127" quat="0.690783 -0.247059 0.0542206 0.677378" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0710715 0.0261597 0.001" pos="-0.0991948 -0.404734 0.821522" quat="0.36443 -0.318301 0.273921 -0.831169" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104564 0.0445127 0.001" pos="0.309165 -0.452248 0.533319" quat="0.791111 0.142565 0.183696 0.56575" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0661641 0.0279307 0.001" pos="-0.166588 -0.538485 0.61385" quat="0.371971 0.117052 -0.256878 -0.884279" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0826135 0.0261357 0.001" pos="-0.04178 -0.47895 0.637466" quat="0.267501 0.0693271 -0.498358 -0.821752" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0425361 0.0151001 0.001" pos="-0.0777655 -0.715965 0.73044" quat="0.799457 -0.122242 -0.495822 -0.316364" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0426183 0.0158425 0.001" pos="0.294418 -0.626163 0.492355" quat="0.931062 0.1495 0.322579 0.081955" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.11896 0.05 0.001" pos="-0.195895 -0.561719 0.642659" quat="0.38153 -0.0276854 -0.235826 -0.893339" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107518 0.0370694 0.001" pos="-0.32204 -0.505942 0.623965" quat="0.161417 -0.30664 -0.00249385 -0.938035" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0950905 0.0401175 0.001" pos="0.158714 -0.81445 0.68689" quat="0.946662 -0.145268 -0.185256 -0.220019" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.042155 0.015 0.001" pos="-0.104841 -0.748125 0.687375" quat="0.617938 -0.0452744 -0.097962 -0.778785" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.077667 0.03243 0.001" pos="0.284672 -0.59318 0.615402" quat="0.702673 0.281967 -0.368904 0.539124" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0883758 0.027519 0.001" pos="-0.146816 -0.541594 0.685692" quat="0.568458 -0.0652278 -0.435059 -0.695216" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.11177 0.0457382 0.001" pos="-0.117956 -0.580485 0.686747" quat="0.59686 -0.296356 -0.157682 -0.728744" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.102512 0.044984 0.001" pos="-0.303717 -0.469723 0.453889" quat="0.113647 -0.472934 0.0753519 0.870482" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0833273 0.0373915 0.001" pos="-0.0376817 -0.231633 0.665621" quat="0.834128 0.203105 0.299327 0.416393" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.102302 0.0370762 0.001" pos="-0.308071 -0.497479 0.650245" quat="0.238702 -0.406568 -0.302421 -0.828411" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0476046 0.0212623 0.001" pos="-0.168352 -0.712794 0.683827" quat="0.174139 -0.0502547 -0.189632 0.964982" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0547999 0.0207877 0.001" pos="0.154076 -0.433562 0.63774" quat="0.948665 0.0973317 -0.201624 -0.223403" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110117 0.0443293 0.001" pos="-0.122872 -0.588416 0.766839" quat="0.67904 -0.117135 -0.477972 0.544726" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0811856 0.03159 0.001" pos="0.129784 -0.453946 0.681506" quat="0.735736 -0.402044 -0.271084 -0.472829" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0984164 0.0399367 0.001" pos="0.352296 -0.620764 0.534304" quat="0.90486 -0.370038 -0.0245124 0.209043" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0426355 0.015 0.001" pos="0.313257 -0.649017 0.500987" quat="0.904013 0.248631 0.319475 -0.137401" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106224 0.0325454 0.001" pos="-0.332283 -0.478145 0.478332" quat="0.139318 0.325635 0.168989 -0.91978" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0927186 0.0412982 0.001" pos="-0.153886 -0.685654 0.764268" quat="0.405262 0.311974 -0.371082 0.77507" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.093283 0.0408144 0.001" pos="0.104 -0.32727 0.604561" quat="0.925304 0.135052 -0.106648 0.337934" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0646205 0.0201952 0.001" pos="0.323578 -0.50404 0.522221" quat="0.762977 -0.423838 -0.00345329 0.488072" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0817623 0.0266423 0.001" pos="-0.321738 -0.536064 0.536546" quat="0.322328 0.0720101 0.0859154 -0.939967" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0561383 0.0228964 0.001" pos="0.320022 -0.610732 0.525505" quat="0.836813 -0.423465 0.259016 -0.230936" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0575689 0.0190757 0.001" pos="0.099166 -0.385855 0.661202" quat="0.916446 -0.191312 -0.213755 0.278991" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0945061 0.0296871 0.001" pos="0.372483 -0.560163 0.49767" quat="0.94668 0.0774587 0.291911 0.11218" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101518 0.0426763 0.001" pos="-0.30624 -0.451653 0.457978" quat="0.0785245 -0.493831 -0.0906409 0.861249" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121232 0.0497002 0.001" pos="0.0157836 -0.230364 0.675283" quat="0.922563 -0.0402965 0.0261925 0.382841" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.066374 0.0298036 0.001" pos="-0.11185 -0.406011 0.647729" quat="0.445553 -0.0097322 -0.11503 0.887781" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116632 0.0453495 0.001" pos="0.25913 -0.536558 0.667015" quat="0.428249 0.520049 -0.212003 0.707959" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0814061 0.0299158 0.001" pos="-0.281443 -0.539016 0.501807" quat="0.303494 0.179863 0.229403 -0.907146" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0937955 0.0327935 0.001" pos="0.312505 -0.603567 0.595677" quat="0.860335 -0.18265 -0.460991 -0.118111" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0645621 0.0269028 0.001" pos="-0.162934 -0.302531 0.705706" quat="0.0673062 0.0354179 -0.196781 0.977493" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0887374 0.039921 0.001" pos="-0.282525 -0.396405 0.615585" quat="0.572107 0.248079 -0.168572 0.76337" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.10155 0.0400924 0.001" pos="0.381529 -0.589291 0.497985" quat="0.956451 -0.0481864 0.268212 -0.104603" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.108309 0.0341816 0.001" pos="0.306644 -0.496141 0.418411" quat="0.820211 -0.139798 0.479327 0.279206" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.104486 0.0441961 0.001" pos="0.251638 -0.59105 0.656992" quat="0.330488 -0.585102 -0.234424 -0.70248" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.09853 0.0420716 0.001" pos="-0.187834 -0.627935 0.652436" quat="0.295488 -0.193302 -0.0862154 0.931605" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0657873 0.0233451 0.001" pos="0.0686586 -0.305724 0.543906" quat="0.679783 -0.361624 0.131395 0.624386" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116092 0.0359979 0.001" pos="0.221448 -0.751385 0.605028" quat="0.968846 -0.0237999 0.246513 -0.00168672" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0857419 0.0351339 0.001" pos="-0.16096 -0.358148 0.720895" quat="-0.0300292 -0.269044 0.329971 -0.904341" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0704296 0.0257791 0.001" pos="-0.0867106 -0.397472 0.606812" quat="0.583249 -0.202893 -0.244377 0.74762" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.10732 0.045467 0.001" pos="0.0564827 -0.840922 0.765425" quat="0.484792 -0.46728 -0.339094 -0.656994" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.050749 0.0164389 0.001" pos="-0.111942 -0.751934 0.758314" quat="0.682937 -0.30005 -0.570731 -0.343268" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0944367 0.0309881 0.001" pos="-0.0117384 -0.279322 0.582437" quat="0.139326 0.4022 0.426317 0.798171" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114435 0.0345655 0.001" pos="0.3582 -0.531325 0.475221" quat="0.940972 0.040984 0.258636 0.214477" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0570676 0.0224079 0.001" pos="-0.022098 -0.340529 0.596353" quat="0.218621 0.118723 0.0950413 0.963886" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.124804 0.0401381 0.001" pos="0.157775 -0.476774 0.683329" quat="0.186841 0.43282 0.196948 0.859633" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0779115 0.0344043 0.001" pos="0.217213 -0.706726 0.707594" quat="0.926451 0.149696 0.0523972 0.34137" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0940043 0.0320633 0.001" pos="-0.288706 -0.422768 0.465918" quat="0.509979 -0.152538 0.656147 0.534907" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.122861 0.05 0.001" pos="0.35455 -0.575841 0.615157" quat="0.860255 0.331465 -0.387051 -0.0168619" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0931672 0.0390635 0.001" pos="0.286162 -0.764838 0.511799" quat="0.729467 0.333897 -0.00909373 -0.596916" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0489386 0.0181798 0.001" pos="0.265462 -0.575311 0.610672" quat="0.262641 0.6012 -0.162263 0.737055" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0531909 0.0171368 0.001" pos="0.241764 -0.495179 0.568267" quat="0.798722 0.185106 0.0559513 0.569779" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.110511 0.0432182 0.001" pos="0.320836 -0.488224 0.62269" quat="0.862844 0.0611895 -0.433415 0.2528" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.104929 0.0325997 0.001" pos="-0.00205489 -0.336179 0.763719" quat="0.890979 -0.0939184 -0.444212 0.00354216" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0535801 0.0215465 0.001" pos="-0.0419896 -0.399959 0.810532" quat="0.71705 -0.189188 -0.193447 -0.642359" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.102231 0.0381362 0.001" pos="0.289398 -0.420864 0.529753" quat="0.757398 -0.199958 -0.181955 0.594354" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.100062 0.0346059 0.001" pos="0.164047 -0.461008 0.684732" quat="0.850911 -0.267837 -0.2477 -0.377967" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.103111 0.0336754 0.001" pos="-0.32261 -0.449969 0.457986" quat="0.103162 -0.49333 -0.0477796 0.86238" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0594169 0.0229286 0.001" pos="0.0124831 -0.404246 0.639051" quat="-0.162909 0.612465 0.200457 0.747104" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0413248 0.015 0.001" pos="-0.161098 -0.699851 0.728184" quat="0.368516 0.27096 -0.0897181 0.884719" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0776574 0.0301088 0.001" pos="0.288311 -0.481289 0.526086" quat="0.798752 -0.0989509 0.0102095 0.59338" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0911736 0.033227 0.001" pos="-0.261483 -0.405583 0.645344" quat="0.636072 0.0344097 -0.6328 0.440219" material="leaf"/>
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
    <body name="avocado" pos="-0.00518392 -0.379618 0.547465" quat="0.990884 -0.0447097 0.127085 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0187306 0.0187306 0.0204871" pos="0 0 -0.00631204" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.013065 0.013065 0.0184983" pos="0 0 0.00830076" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247991 -0.00132619 0.000267106 0.052957" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00132619 0.000267106 0.052957 -0.00530477 0.00106842 0.0811149" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00530477 0.00106842 0.0811149 -0.0119357 0.00240396 0.109273" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0197092 -0.103402 0.513744" xyaxes="-0.99862 -0.0525142 0 -0.00635506 0.120849 0.992651" fovy="69.4"/>
  </worldbody>
</mujoco>
