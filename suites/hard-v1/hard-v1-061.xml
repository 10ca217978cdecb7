<mujoco model="hard-v1-061">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.273341" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.273341 -0.00373828 -0.650146 0.479672" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00373828 -0.650146 0.479672 0.0379538 -0.688924 0.669459" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0379538 -0.688924 0.669459 0.102937 -0.723096 0.79451" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0379538 -0.688924 0.669459 0.10533 -0.680882 0.800729" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.00373828 -0.650146 0.479672 0.0145261 -0.666717 0.631731" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0145261 -0.666717 0.631731 0.040931 -0.6437 0.717884" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0145261 -0.666717 0.631731 -0.0110911 -0.669103 0.725089" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.273341 0.0835075 -0.497545 0.443066" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0835075 -0.497545 0.443066 0.161678 -0.428419 0.508446" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.161678 -0.428419 0.508446 0.23837 -0.395687 0.547372" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.161678 -0.428419 0.508446 0.217445 -0.411311 0.587775" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.161678 -0.428419 0.508446 0.179662 -0.381981 0.566756" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0835075 -0.497545 0.443066 0.131159 -0.510395 0.576994" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.131159 -0.510395 0.576994 0.129215 -0.491603 0.679552" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.131159 -0.510395 0.576994 0.185578 -0.533549 0.649947" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.131159 -0.510395 0.576994 0.139491 -0.47593 0.676566" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0835075 -0.497545 0.443066 0.187842 -0.488908 0.526605" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.187842 -0.488908 0.526605 0.265269 -0.498362 0.568496" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.187842 -0.488908 0.526605 0.26255 -0.510588 0.559464" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.187842 -0.488908 0.526605 0.269293 -0.482625 0.556592" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.273341 -0.0750816 -0.51966 0.445048" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0750816 -0.51966 0.445048 -0.106378 -0.444673 0.552166" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.106378 -0.444673 0.552166 -0.156093 -0.407972 0.636026" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.106378 -0.444673 0.552166 -0.135836 -0.355587 0.591544" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.106378 -0.444673 0.552166 -0.0932893 -0.412468 0.653788" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0750816 -0.51966 0.445048 -0.138406 -0.447851 0.555491" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.138406 -0.447851 0.555491 -0.145853 -0.373676 0.619885" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.138406 -0.447851 0.555491 -0.207589 -0.382331 0.593929" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0750816 -0.51966 0.445048 -0.0761127 -0.443391 0.574481" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0761127 -0.443391 0.574481 -0.0547043 -0.399636 0.659566" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0761127 -0.443391 0.574481 -0.100771 -0.344415 0.635687" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0761127 -0.443391 0.574481 -0.0986874 -0.421393 0.673166" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.0547043 -0.399636 0.659566 -0.0259364 -0.36853 0.64372" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.117506 0.0460551 0.001" pos="0.00592732 -0.270711 0.661108" quat="0.881208 0.354099 0.0148706 0.312835" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0951145 0.0384141 0.001" pos="0.089361 -0.396762 0.646541" quat="0.561333 0.0227006 -0.0212796 0.827005" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.109945 0.0383702 0.001" pos="0.0203281 -0.481795 0.691905" quat="-0.113507 0.141308 0.685025 0.705613" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0836548 0.0374332 0.001" pos="-0.0728628 -0.317978 0.536122" quat="0.868157 0.0459783 0.248619 0.427058" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0651547 0.0233548 0.001" pos="-0.0195662 -0.745451 0.709535" quat="0.587021 -0.227129 0.144391 -0.763525" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.094433 0.0294472 0.001" pos="0.296655 -0.459208 0.537063" quat="0.973338 -0.0363565 0.118406 -0.193056" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0414331 0.0160824 0.001" pos="0.237369 -0.445753 0.529058" quat="0.887694 -0.0822301 0.0214022 0.452526" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0711806 0.0258554 0.001" pos="-0.0288079 -0.32426 0.630714" quat="0.802964 -0.119082 0.0796702 0.578551" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0457135 0.015 0.001" pos="0.136427 -0.772004 0.781373" quat="0.860422 0.188349 0.022208 -0.472974" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0438849 0.0172765 0.001" pos="0.265218 -0.443554 0.578663" quat="0.956105 0.0379062 0.0548422 -0.28534" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0807511 0.0349588 0.001" pos="-0.165365 -0.306014 0.579596" quat="0.787921 -0.111083 -0.0516725 0.603466" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0714492 0.0249531 0.001" pos="-0.225354 -0.385881 0.594226" quat="0.200398 -0.133469 0.229497 0.943058" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0995598 0.0402348 0.001" pos="0.290526 -0.380426 0.508614" quat="0.926309 0.274144 0.231539 0.114831" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0777149 0.0271938 0.001" pos="0.0629565 -0.632059 0.76083" quat="0.906787 -0.245722 -0.315683 0.133051" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0719045 0.0262861 0.001" pos="-0.0686393 -0.491745 0.708293" quat="0.747264 -0.313901 -0.123179 -0.572617" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0658486 0.0240345 0.001" pos="0.29133 -0.457751 0.508586" quat="0.862525 -0.339863 0.174423 0.331842" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.112233 0.0482698 0.001" pos="0.284534 -0.4164 0.655895" quat="0.787534 -0.0183604 -0.476041 0.390945" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0640205 0.028157 0.001" pos="0.319245 -0.479852 0.495781" quat="0.726121 -0.541929 0.326922 0.268669" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0942238 0.0296028 0.001" pos="0.298188 -0.450755 0.636299" quat="0.709197 0.454099 -0.20516 0.498742" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0678272 0.0228529 0.001" pos="0.268316 -0.563102 0.502656" quat="0.675411 0.503546 -0.00780527 -0.538702" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0901063 0.0322666 0.001" pos="-0.0945654 -0.430767 0.712087" quat="0.868383 0.0637451 -0.488144 -0.0596815" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0745817 0.0281669 0.001" pos="0.276115 -0.420501 0.539609" quat="0.717043 -0.523538 -0.235576 0.3953" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107611 0.0378022 0.001" pos="-0.191317 -0.49338 0.645684" quat="0.263122 -0.0803835 -0.0545082 -0.959862" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0445064 0.015329 0.001" pos="0.00639056 -0.725037 0.698629" quat="0.68139 -0.291044 0.0871622 -0.665886" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0477613 0.0201569 0.001" pos="-0.0930333 -0.319462 0.619862" quat="0.558255 0.727563 0.0992238 0.38621" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0597569 0.0181108 0.001" pos="-0.146173 -0.450637 0.685938" quat="0.256693 -0.296045 0.00442392 -0.920025" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0814671 0.0329057 0.001" pos="0.0374562 -0.698219 0.854443" quat="0.110889 0.431652 0.0224988 0.894915" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0640554 0.0282702 0.001" pos="0.125315 -0.768517 0.724931" quat="0.896694 -0.0671956 0.162712 -0.406141" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0744021 0.0328979 0.001" pos="-0.0613383 -0.323336 0.557358" quat="0.754264 -0.287497 0.13478 0.574688" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.044249 0.0158748 0.001" pos="-0.0733441 -0.359547 0.563024" quat="0.76421 -0.132083 0.282616 0.564504" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0946556 0.029195 0.001" pos="-0.138452 -0.522528 0.651743" quat="0.481358 -0.15763 -0.0801708 -0.858499" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0865472 0.0357856 0.001" pos="0.0447687 -0.450847 0.686319" quat="0.0866631 0.180598 0.405231 0.891999" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0993272 0.0368072 0.001" pos="-0.180311 -0.359447 0.709073" quat="0.0453882 -0.373243 -0.0521744 -0.925152" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0585014 0.0254166 0.001" pos="0.0862303 -0.544138 0.707746" quat="0.419655 -0.177434 -0.0822723 -0.886362" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0454265 0.0184206 0.001" pos="0.119266 -0.669806 0.811797" quat="0.790403 -0.207015 -0.374794 0.438106" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0978072 0.0340854 0.001" pos="-0.0544127 -0.278587 0.604459" quat="0.879203 -0.296477 -0.175994 0.328831" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0594334 0.0231981 0.001" pos="-0.22283 -0.389418 0.609992" quat="0.161139 -0.141715 0.182194 0.959561" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.065347 0.0213068 0.001" pos="0.0941796 -0.654677 0.827599" quat="0.646411 0.276464 -0.168248 0.690951" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102567 0.0307814 0.001" pos="-0.053873 -0.509969 0.698055" quat="0.632353 -0.52532 0.0709223 -0.564923" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111097 0.0399899 0.001" pos="-0.214108 -0.371018 0.666754" quat="0.200373 0.0467752 0.341018 0.917262" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0918166 0.0401123 0.001" pos="-0.0152338 -0.556227 0.742457" quat="0.458194 0.164788 0.0622964 0.871219" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0636349 0.0281636 0.001" pos="-0.220413 -0.350484 0.623136" quat="0.15875 0.00256932 -0.152669 0.97544" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.11595 0.0352992 0.001" pos="0.131758 -0.5733 0.718277" quat="0.859677 0.13031 0.0883233 0.485976" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0773011 0.026054 0.001" pos="0.100449 -0.709488 0.7028" quat="0.898885 -0.269502 -0.0169367 -0.34509" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115495 0.0423321 0.001" pos="0.202549 -0.751295 0.761" quat="0.954859 0.0935478 0.0340453 -0.279882" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0437675 0.0164436 0.001" pos="-0.0444945 -0.429356 0.587374" quat="0.953061 0.293727 -0.0343559 0.0649478" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0953944 0.0317874 0.001" pos="0.0902859 -0.736454 0.73351" quat="0.654388 -0.572277 0.144663 -0.472597" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0670306 0.0263592 0.001" pos="0.241152 -0.476749 0.645091" quat="0.932518 -0.0680047 -0.0449111 0.351808" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0904743 0.0325741 0.001" pos="0.229702 -0.472101 0.690253" quat="0.973735 -0.164227 -0.133015 0.0847202" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.120644 0.0466912 0.001" pos="-0.0747421 -0.629985 0.782419" quat="0.148277 0.248122 -0.303851 0.907813" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.117876 0.0389166 0.001" pos="0.290996 -0.517899 0.591171" quat="0.862294 0.248592 -0.178316 -0.403551" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0813129 0.0359059 0.001" pos="0.0517465 -0.501965 0.690306" quat="-0.0528821 -0.231616 0.552344 -0.799046" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0709641 0.0315096 0.001" pos="-0.0171478 -0.445165 0.661583" quat="0.87396 0.436124 -0.195191 -0.088829" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0879524 0.0326467 0.001" pos="-0.0195888 -0.319055 0.585819" quat="0.901558 -0.1521 0.0400434 0.403057" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0927454 0.0410931 0.001" pos="-0.152225 -0.336482 0.643265" quat="0.474824 0.0416773 0.144084 0.867205" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.072075 0.0287638 0.001" pos="-0.214012 -0.385495 0.668213" quat="0.0393959 -0.322318 -0.00321382 -0.945806" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0617885 0.0259235 0.001" pos="-0.0372088 -0.598497 0.737637" quat="0.566178 -0.0774538 -0.271993 0.774251" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107753 0.0433391 0.001" pos="0.0457723 -0.625045 0.825891" quat="0.605552 0.120856 -0.444283 0.649086" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102695 0.0450739 0.001" pos="0.147707 -0.365699 0.665842" quat="0.427493 0.218077 -0.494563 0.724638" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0768611 0.0268566 0.001" pos="0.305612 -0.557472 0.590369" quat="0.826575 -0.192472 -0.112124 -0.516872" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0935185 0.0414824 0.001" pos="0.0773837 -0.700227 0.779677" quat="0.856338 -0.417534 -0.171324 -0.250996" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121778 0.05 0.001" pos="-0.113749 -0.260455 0.498353" quat="0.388196 -0.651271 -0.18945 0.623906" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0716339 0.0285909 0.001" pos="-0.247518 -0.394204 0.669703" quat="0.113804 -0.505419 -0.0587207 -0.853318" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0964851 0.0424757 0.001" pos="-0.187692 -0.484234 0.696794" quat="0.316592 0.0243792 -0.400883 -0.859342" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0768472 0.0291028 0.001" pos="0.0440817 -0.654398 0.863841" quat="0.301076 0.275546 -0.382506 0.828925" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0439476 0.0186717 0.001" pos="-0.0534026 -0.388478 0.608221" quat="0.93088 0.135611 0.0746966 0.330898" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0845433 0.0346694 0.001" pos="0.133281 -0.385398 0.642974" quat="0.688755 -0.0690317 -0.00682507 0.721668" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0834295 0.0331349 0.001" pos="-0.0101741 -0.370684 0.631944" quat="0.966279 0.0440967 0.0184529 0.253022" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0898379 0.0289639 0.001" pos="-0.0889054 -0.343996 0.677877" quat="0.688899 0.566989 0.0218177 0.451071" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.113581 0.041543 0.001" pos="-0.202229 -0.333062 0.712574" quat="0.63541 0.342193 -0.436981 0.536848" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0448103 0.0162074 0.001" pos="-0.21361 -0.428715 0.619368" quat="0.252923 -0.343081 -0.250391 -0.86927" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100099 0.0363483 0.001" pos="-0.210379 -0.340654 0.65056" quat="0.0995532 0.051392 -0.482304 0.86881" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0468012 0.015 0.001" pos="0.185061 -0.515757 0.669598" quat="0.884497 0.405972 -0.2192 -0.0693045" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.10175 0.0312175 0.001" pos="-0.112538 -0.642372 0.677546" quat="0.109653 0.0143964 0.212646 0.97085" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.12029 0.0364959 0.001" pos="0.24509 -0.42213 0.698399" quat="0.842414 0.101397 -0.151535 0.507044" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0764344 0.0276085 0.001" pos="-0.105623 -0.291138 0.536946" quat="0.810386 0.00462132 0.357092 0.464477" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118881 0.0379289 0.001" pos="0.275653 -0.38253 0.622734" quat="0.614541 0.511977 0.0280007 0.599529" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0878729 0.0342196 0.001" pos="-0.0779457 -0.277373 0.558165" quat="0.872992 -0.138755 0.113751 0.453533" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0510274 0.017116 0.001" pos="0.290817 -0.511697 0.512821" quat="0.920952 -0.0256589 0.369872 -0.119937" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0828399 0.036386 0.001" pos="-0.0595448 -0.350322 0.659489" quat="0.761941 0.600387 -0.0877602 0.226452" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0948121 0.0370065 0.001" pos="0.218899 -0.436089 0.661934" quat="0.941953 0.134397 -0.040219 0.305032" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.123646 0.0438931 0.001" pos="0.344083 -0.445996 0.546426" quat="0.971823 0.142698 0.12045 -0.143837" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0400175 0.0155676 0.001" pos="0.179384 -0.517447 0.646956" quat="0.939921 -0.252438 -0.124427 -0.193238" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0744872 0.0282836 0.001" pos="0.0387931 -0.697102 0.852595" quat="0.12665 -0.385409 -0.0754382 -0.910895" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0769219 0.0287762 0.001" pos="-0.00320908 -0.473338 0.660295" quat="0.911681 0.0874136 -0.287153 -0.280607" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0490647 0.0213094 0.001" pos="-0.248861 -0.365118 0.548053" quat="0.18129 -0.380816 0.0773058 0.903403" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.073888 0.0232733 0.001" pos="0.204012 -0.417259 0.667389" quat="0.921596 -0.127039 -0.0274004 0.365748" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0597815 0.0198104 0.001" pos="0.166062 -0.643364 0.782305" quat="0.93628 -0.211051 0.0374109 0.278278" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.074229 0.0223719 0.001" pos="0.283213 -0.414432 0.603103" quat="0.69091 0.404099 -0.0618716 0.596254" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0590522 0.0214191 0.001" pos="-0.0530839 -0.32629 0.687316" quat="0.697859 0.574853 -0.208359 0.372992" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.117556 0.05 0.001" pos="0.243001 -0.613458 0.617208" quat="0.734079 0.00636064 -0.369149 -0.569927" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0861129 0.0353355 0.001" pos="0.0653603 -0.563192 0.69959" quat="0.264372 -0.33567 0.34979 -0.833714" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.062188 0.0235892 0.001" pos="-0.272763 -0.383741 0.552596" quat="-0.152281 0.233741 -0.551334 -0.786261" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0779719 0.0311152 0.001" pos="0.138968 -0.558438 0.710024" quat="0.70661 -0.0863687 -0.341554 -0.613664" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.1245 0.0436202 0.001" pos="0.152675 -0.323239 0.674427" quat="0.434862 0.280617 -0.173518 0.837879" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0920915 0.0308036 0.001" pos="-0.12599 -0.357179 0.734478" quat="0.0930392 -0.603977 -0.0811654 -0.78738" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.123468 0.05 0.001" pos="0.121108 -0.439766 0.667869" quat="0.188725 -0.524683 -0.0108353 -0.830044" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108422 0.038444 0.001" pos="-0.255772 -0.375293 0.577918" quat="0.187888 -0.153012 0.133932 0.96091" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.11273 0.0483833 0.001" pos="0.131927 -0.348992 0.66508" quat="0.679569 -0.0929625 -0.034404 0.726884" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0600084 0.019996 0.001" pos="0.17308 -0.431381 0.686822" quat="0.846816 -0.274268 -0.195543 0.411635" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0780906 0.0240909 0.001" pos="0.184281 -0.561921 0.690026" quat="0.795918 -0.399385 -0.0266329 -0.4542" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.049376 0.0190035 0.001" pos="-0.0531348 -0.454906 0.680824" quat="0.896166 -0.0935971 -0.193783 -0.388039" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11809 0.049856 0.001" pos="0.262578 -0.51089 0.695055" quat="0.340921 -0.642263 -0.257195 -0.636492" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.12052 0.05 0.001" pos="-0.148994 -0.284008 0.544271" quat="0.770198 0.0512829 0.191426 0.606235" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0414367 0.0152692 0.001" pos="0.116191 -0.734103 0.811973" quat="0.664883 -0.412048 0.174912 -0.597957" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0960365 0.0350297 0.001" pos="0.170494 -0.321896 0.619529" quat="0.537443 0.236177 -0.0596022 0.807355" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.105888 0.032089 0.001" pos="0.302173 -0.404889 0.505742" quat="0.977797 -0.0803547 0.177587 0.0769326" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112007 0.0345282 0.001" pos="-0.137803 -0.340303 0.711437" quat="0.346699 0.599134 -0.229428 0.684252" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.111674 0.0433396 0.001" pos="0.276684 -0.598096 0.594022" quat="0.93039 -0.108271 0.241248 -0.253875" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0516607 0.0177353 0.001" pos="-0.105614 -0.360178 0.524536" quat="0.766886 -0.0720091 0.374409 0.516255" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.088576 0.0328175 0.001" pos="-0.0552856 -0.323945 0.627122" quat="0.966781 0.0503605 -0.0231369 0.249524" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.108238 0.032578 0.001" pos="0.139794 -0.372396 0.667672" quat="0.299135 0.368475 -0.228109 0.850124" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0485193 0.0166582 0.001" pos="0.180894 -0.514553 0.705354" quat="0.891471 -0.176592 -0.179595 -0.376618" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.042733 0.0166219 0.001" pos="0.0824201 -0.627855 0.772003" quat="0.688437 -0.150291 -0.327731 0.629333" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0600354 0.0233288 0.001" pos="0.0664017 -0.784416 0.80326" quat="0.545818 0.0892464 -0.400245 -0.7307" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0939111 0.0376569 0.001" pos="-0.0164016 -0.359416 0.708514" quat="0.932535 0.090246 -0.14315 0.31897" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0692664 0.0299625 0.001" pos="-0.000233232 -0.356152 0.61663" quat="0.921729 -0.0914645 0.0902815 0.365923" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0728389 0.0326901 0.001" pos="-0.221266 -0.348287 0.606248" quat="0.0668191 0.0776156 -0.181003 0.978135" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0865227 0.03082 0.001" pos="-0.0543949 -0.335647 0.641468" quat="0.900671 -0.372916 -0.176139 0.136749" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0430757 0.0187704 0.001" pos="-0.139212 -0.460162 0.685612" quat="0.382165 -0.0105334 -0.313013 -0.869403" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.107232 0.0459077 0.001" pos="0.1888 -0.749174 0.75108" quat="0.875886 0.386854 -0.0603871 -0.281994" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.114624 0.0473078 0.001" pos="0.297027 -0.523187 0.591804" quat="0.977707 -0.114054 0.170767 0.0438176" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122611 0.0486809 0.001" pos="-0.129265 -0.518252 0.73409" quat="0.604974 -0.0575435 -0.418342 -0.675045" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0506428 0.0221688 0.001" pos="0.13078 -0.740417 0.811537" quat="0.825544 0.11101 -0.170507 -0.526385" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.114218 0.0423394 0.001" pos="-0.172677 -0.352664 0.742733" quat="0.262529 -0.390953 -0.43407 -0.767996" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0663137 0.0259545 0.001" pos="-0.112716 -0.346988 0.655073" quat="0.390286 0.108426 0.111135 0.907508" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0882323 0.0298925 0.001" pos="0.111786 -0.583315 0.72362" quat="0.61065 -0.206614 -0.0927905 -0.75882" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0800374 0.0254232 0.001" pos="0.150385 -0.374912 0.633326" quat="0.203526 0.438471 0.093224 0.870419" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.119134 0.05 0.001" pos="0.305915 -0.361598 0.587736" quat="0.816959 0.00851484 -0.150265 0.55671" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0519866 0.0187146 0.001" pos="0.145764 -0.714525 0.756476" quat="0.952975 0.166243 0.0287453 -0.251745" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0971909 0.0335308 0.001" pos="-0.0581288 -0.313197 0.62472" quat="0.81325 -0.0779274 0.0014228 0.576672" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0418756 0.015 0.001" pos="-0.021081 -0.374722 0.620535" quat="0.86066 0.333811 0.250535 0.291663" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.113624 0.035975 0.001" pos="0.170263 -0.598439 0.726393" quat="0.917426 0.155296 0.13205 0.341725" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.11714 0.05 0.001" pos="-0.146747 -0.540444 0.671008" quat="0.519059 -0.0746985 -0.229661 -0.819911" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0456805 0.0167804 0.001" pos="0.0779669 -0.774753 0.814262" quat="0.500037 -0.210258 0.0275835 -0.839639" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0426977 0.018785 0.001" pos="0.14094 -0.420949 0.664008" quat="0.714827 0.081389 0.145231 0.679195" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0597434 0.0217609 0.001" pos="0.311643 -0.442296 0.510045" quat="0.884957 0.0125883 0.35612 0.299785" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0477819 0.0198395 0.001" pos="0.291556 -0.446208 0.557853" quat="0.868286 0.188527 0.142409 0.436184" material="leaf"/>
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
    <body name="avocado" pos="-0.0178115 -0.384928 0.514881" quat="0.990253 -0.0982919 -0.0986794 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224182 0.0224182 0.034034" pos="0 0 -0.000391537" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0220908 0.0220908 0.0339106" pos="0 0 0.000514898" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0324255 0.00194788 -0.0010174 0.0644903" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00194788 -0.0010174 0.0644903 0.00779153 -0.00406961 0.0965551" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00779153 -0.00406961 0.0965551 0.0175309 -0.00915663 0.12862" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0393354 -0.0545826 0.52179" xyaxes="-0.997884 -0.0650181 0 0.00135666 -0.0208217 0.999782" fovy="69.4"/>
  </worldbody>
</mujoco>
