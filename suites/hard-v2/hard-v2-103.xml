<mujoco model="hard-v2-103">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.260611" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.260611 -0.0731387 -0.476869 0.525952" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0731387 -0.476869 0.525952 -0.211126 -0.532841 0.69218" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.211126 -0.532841 0.69218 -0.261827 -0.583281 0.821084" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.211126 -0.532841 0.69218 -0.238883 -0.60304 0.832657" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.211126 -0.532841 0.69218 -0.247894 -0.521108 0.838547" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0731387 -0.476869 0.525952 -0.108199 -0.395035 0.697988" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.108199 -0.395035 0.697988 -0.188489 -0.361651 0.78663" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.108199 -0.395035 0.697988 -0.0738814 -0.359626 0.814345" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.108199 -0.395035 0.697988 -0.0743807 -0.352037 0.815669" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.260611 -0.0445379 -0.540245 0.466879" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0445379 -0.540245 0.466879 -0.153977 -0.566041 0.553284" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.153977 -0.566041 0.553284 -0.185391 -0.576336 0.642597" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.153977 -0.566041 0.553284 -0.240649 -0.614547 0.600315" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0445379 -0.540245 0.466879 -0.155041 -0.553988 0.578422" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.155041 -0.553988 0.578422 -0.208243 -0.536037 0.673648" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.155041 -0.553988 0.578422 -0.240799 -0.570717 0.626532" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.260611 0.0717883 -0.597998 0.421943" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0717883 -0.597998 0.421943 0.124868 -0.71427 0.460505" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.124868 -0.71427 0.460505 0.164458 -0.765196 0.530951" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.124868 -0.71427 0.460505 0.179055 -0.769654 0.518506" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.124868 -0.71427 0.460505 0.145881 -0.810992 0.454196" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0717883 -0.597998 0.421943 0.0814449 -0.714278 0.476557" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0814449 -0.714278 0.476557 0.107413 -0.808895 0.472413" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0814449 -0.714278 0.476557 0.0467124 -0.783667 0.513117" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0717883 -0.597998 0.421943 0.0790655 -0.725509 0.515254" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0790655 -0.725509 0.515254 0.101471 -0.778051 0.605388" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0790655 -0.725509 0.515254 0.0528711 -0.830302 0.548966" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0790655 -0.725509 0.515254 0.0411324 -0.810746 0.568789" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.260611 0.0854814 -0.515707 0.527911" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0854814 -0.515707 0.527911 0.0917725 -0.48647 0.741676" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0917725 -0.48647 0.741676 0.137885 -0.416838 0.87338" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0917725 -0.48647 0.741676 0.106499 -0.522807 0.901704" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0854814 -0.515707 0.527911 0.143215 -0.451888 0.690113" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.143215 -0.451888 0.690113 0.225308 -0.403657 0.779786" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.143215 -0.451888 0.690113 0.135364 -0.439989 0.805192" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0854814 -0.515707 0.527911 0.0634267 -0.451041 0.734895" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0634267 -0.451041 0.734895 -0.000148506 -0.392925 0.877705" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0634267 -0.451041 0.734895 0.11939 -0.372839 0.867719" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0634267 -0.451041 0.734895 -0.00275454 -0.441394 0.8808" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.260611 0.0126595 -0.425742 0.430805" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0126595 -0.425742 0.430805 -0.00772554 -0.327652 0.481367" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.00772554 -0.327652 0.481367 -0.0420106 -0.28501 0.524115" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.00772554 -0.327652 0.481367 -0.000563974 -0.270824 0.534079" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.0126595 -0.425742 0.430805 0.0531815 -0.312113 0.498378" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0531815 -0.312113 0.498378 0.111052 -0.251676 0.515662" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0531815 -0.312113 0.498378 0.0344885 -0.253938 0.559791" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.0531815 -0.312113 0.498378 0.0894508 -0.236227 0.515874" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0126595 -0.425742 0.430805 0.0645563 -0.391667 0.529038" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0645563 -0.391667 0.529038 0.101535 -0.382567 0.605485" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.0645563 -0.391667 0.529038 0.114724 -0.37689 0.576589" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="0.065391 -0.4568 0.716461 0.0440864 -0.37696 0.689247" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0835539 0.0324713 0.001" pos="0.10638 -0.845498 0.561186" quat="0.868 0.221073 -0.35099 -0.272964" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0828678 0.0265149 0.001" pos="0.0555669 -0.836188 0.520658" quat="0.552111 -0.0268485 -0.390275 -0.7363" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0825733 0.0284846 0.001" pos="-0.199741 -0.688195 0.814401" quat="0.791485 0.254935 -0.115255 -0.543393" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0916191 0.0367269 0.001" pos="-0.246032 -0.666285 0.513677" quat="0.497125 0.244123 0.24278 -0.796448" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0692825 0.0275401 0.001" pos="0.180505 -0.284835 0.504932" quat="0.985938 -0.103682 0.0555973 -0.118679" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0803868 0.0334655 0.001" pos="0.239097 -0.809007 0.491306" quat="0.923854 0.198246 0.160723 -0.285239" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0429516 0.015 0.001" pos="-0.149715 -0.320702 0.744032" quat="0.670425 -0.184133 -0.218167 0.684856" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0665845 0.0298056 0.001" pos="0.154347 -0.241475 0.584054" quat="0.867937 0.109643 -0.466387 0.130948" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0477649 0.0193164 0.001" pos="0.161251 -0.834648 0.491846" quat="0.902785 -0.337443 -0.0759303 -0.255629" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0656436 0.0275916 0.001" pos="0.177809 -0.423704 0.559874" quat="0.936613 0.136649 0.059544 -0.317076" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0675208 0.023047 0.001" pos="0.163624 -0.482761 0.906348" quat="0.768755 -0.32136 -0.184215 -0.521352" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0423818 0.015 0.001" pos="-0.0455582 -0.403729 0.874329" quat="0.336313 -0.117989 -0.155563 0.921288" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110074 0.0426336 0.001" pos="0.0654687 -0.894433 0.479164" quat="0.234247 -0.36538 0.614338 -0.65895" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0731305 0.0305127 0.001" pos="0.11348 -0.710499 0.568336" quat="0.155268 0.569842 0.0130987 0.806846" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0664237 0.0214677 0.001" pos="-0.323531 -0.500737 0.825102" quat="0.127757 -0.0349743 -0.1812 0.974485" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111271 0.0474195 0.001" pos="0.0683649 -0.837797 0.553695" quat="0.625553 -0.167362 -0.309328 -0.696412" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.055547 0.0228363 0.001" pos="0.168881 -0.37298 0.53461" quat="0.90622 -0.325949 0.236032 0.129663" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0844109 0.0352715 0.001" pos="0.0802062 -0.852825 0.457164" quat="0.796987 -0.0273203 0.327522 -0.506749" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.118348 0.0462874 0.001" pos="0.131076 -0.886392 0.565958" quat="0.691027 -0.354555 -0.197309 -0.598199" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0662279 0.0208326 0.001" pos="-0.253784 -0.659624 0.774962" quat="0.587489 0.130405 0.0300196 -0.798091" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0478458 0.020023 0.001" pos="0.0452417 -0.28083 0.575927" quat="0.913695 0.172018 -0.367765 -0.0178847" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0737609 0.0250779 0.001" pos="0.0527168 -0.448918 0.886453" quat="0.448156 0.162609 -0.234327 0.847234" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0816966 0.0342047 0.001" pos="-0.152392 -0.321383 0.855864" quat="0.240335 0.190462 -0.148166 0.940218" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.123888 0.05 0.001" pos="0.0179722 -0.88903 0.606559" quat="0.418328 0.156212 -0.321837 -0.834877" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0562744 0.0251595 0.001" pos="-0.00367541 -0.510424 0.849922" quat="0.586165 -0.0434632 -0.128106 -0.798818" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0817779 0.0360306 0.001" pos="-0.0251293 -0.291663 0.622916" quat="0.343104 -0.260507 -0.396209 -0.810823" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.114385 0.0422173 0.001" pos="0.224085 -0.479821 0.934355" quat="0.966118 -0.144987 -0.152962 0.148987" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0886755 0.0392384 0.001" pos="-0.153535 -0.302711 0.83981" quat="0.134567 0.335029 0.566395 0.74084" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0626799 0.0221313 0.001" pos="-0.251301 -0.484339 0.640051" quat="0.364416 -0.174108 -0.13244 0.905178" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114487 0.0387472 0.001" pos="0.134838 -0.208853 0.403124" quat="0.800498 0.11663 0.549825 0.208068" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0553973 0.0202541 0.001" pos="0.123223 -0.490112 0.875808" quat="0.578357 -0.431188 -0.139174 -0.678388" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118596 0.0433803 0.001" pos="-0.0953631 -0.478499 0.913784" quat="0.369523 -0.064629 -0.225958 -0.89901" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0561227 0.0193494 0.001" pos="-0.242707 -0.582318 0.696676" quat="0.535405 -0.447138 -0.467647 -0.542877" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0713682 0.0318382 0.001" pos="0.262024 -0.760571 0.496302" quat="0.962819 -0.230876 0.113863 0.081919" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0586467 0.0243818 0.001" pos="-0.0436911 -0.380216 0.878512" quat="0.470921 0.0175637 0.0657865 0.879544" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0930298 0.0399278 0.001" pos="-0.302729 -0.68668 0.808193" quat="0.301502 0.337034 -0.471074 -0.75736" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0985439 0.0359999 0.001" pos="-0.0339547 -0.254291 0.800114" quat="0.705615 -0.421816 -0.224082 0.523418" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0794234 0.027864 0.001" pos="-0.194072 -0.612243 0.724457" quat="0.708584 0.240542 -0.545802 -0.377026" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0803877 0.0357492 0.001" pos="0.0564638 -0.441917 0.898784" quat="0.430323 0.27661 -0.0173774 0.859074" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.113212 0.0412474 0.001" pos="0.148102 -0.910951 0.57838" quat="0.867184 -0.345503 0.0105493 -0.358481" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112037 0.0499777 0.001" pos="-0.0112175 -0.297747 0.642302" quat="0.774329 -0.052397 -0.625918 -0.0767884" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0690775 0.0291345 0.001" pos="0.165953 -0.245573 0.523138" quat="0.970667 -0.230295 -0.0677244 0.0135022" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0491798 0.0157945 0.001" pos="0.114869 -0.316252 0.842509" quat="0.699355 0.0854855 0.254467 0.662451" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0541371 0.0227513 0.001" pos="0.0998006 -0.322029 0.826071" quat="0.649791 0.147324 0.305125 0.680416" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0857038 0.0346612 0.001" pos="0.0240104 -0.814704 0.443362" quat="0.338376 0.239927 -0.16728 -0.894402" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0534956 0.023343 0.001" pos="0.0461973 -0.383045 0.820192" quat="0.762213 -0.0503132 -0.250848 0.594622" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110498 0.0440547 0.001" pos="0.0512966 -0.498723 0.904049" quat="0.0905971 -0.491093 0.219556 -0.838102" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0940021 0.0344675 0.001" pos="0.176949 -0.834782 0.39338" quat="0.555146 0.71585 0.136551 -0.400906" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118272 0.05 0.001" pos="0.191831 -0.425755 0.906879" quat="0.242413 -0.561817 -0.184317 -0.769171" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0906025 0.0357456 0.001" pos="0.127752 -0.220477 0.548599" quat="0.933175 -0.170516 -0.141673 0.282909" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.075073 0.0229625 0.001" pos="-0.238916 -0.503595 0.669192" quat="0.294143 0.505721 0.217457 0.781306" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0822554 0.0300169 0.001" pos="0.176522 -0.575486 0.859296" quat="0.918349 0.194614 -0.084764 -0.33403" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.114838 0.05 0.001" pos="-0.0251425 -0.159764 0.471473" quat="0.607444 -0.190685 0.160097 0.754334" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0443404 0.0195748 0.001" pos="0.127355 -0.273683 0.520387" quat="0.949283 0.289467 -0.104572 0.064302" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115849 0.0489622 0.001" pos="0.0932803 -0.325483 0.939707" quat="0.900456 0.214917 -0.184305 0.330185" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0813592 0.0271719 0.001" pos="-0.0679 -0.415991 0.801612" quat="0.00403366 -0.0749428 -0.0914162 0.992981" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0620178 0.0189694 0.001" pos="0.129266 -0.799801 0.558638" quat="0.446034 -0.224337 -0.362217 -0.7871" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0818008 0.0309261 0.001" pos="0.0982093 -0.834004 0.576898" quat="0.873516 -0.0201549 -0.37303 -0.31211" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0602822 0.0223232 0.001" pos="0.092124 -0.769897 0.539734" quat="0.167181 -0.355194 0.14784 -0.907762" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.109807 0.0470535 0.001" pos="0.104103 -0.888288 0.646893" quat="0.635094 -0.549454 -0.172303 -0.514847" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0827402 0.0288469 0.001" pos="0.123434 -0.201668 0.598722" quat="0.612979 0.433124 -0.265654 0.605052" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0698955 0.0307531 0.001" pos="-0.31868 -0.47425 0.837579" quat="0.284354 0.0473458 0.176747 0.941096" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116571 0.05 0.001" pos="0.0790912 -0.864992 0.358785" quat="0.56411 0.279971 0.453772 -0.630465" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.116758 0.05 0.001" pos="0.145757 -0.214918 0.400935" quat="0.787569 -0.260791 0.403599 0.385786" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11422 0.0482416 0.001" pos="-0.15631 -0.399514 0.905914" quat="0.760169 0.216002 -0.612484 -0.0186917" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113912 0.0437724 0.001" pos="0.0633344 -0.865779 0.369382" quat="0.558145 0.160365 0.54441 -0.605289" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0546018 0.0208812 0.001" pos="-0.208963 -0.647261 0.781135" quat="0.807196 -0.0500569 0.112718 -0.577255" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0435622 0.015 0.001" pos="0.0140055 -0.439349 0.903819" quat="0.564813 -0.489799 -0.0681415 -0.660636" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0476806 0.015 0.001" pos="0.109094 -0.831446 0.550481" quat="0.923217 -0.140073 -0.0664348 -0.351619" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0721903 0.0304635 0.001" pos="0.175547 -0.259608 0.461476" quat="0.915554 0.244239 0.303896 -0.0987701" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0933511 0.0325587 0.001" pos="0.0915463 -0.864001 0.379252" quat="0.375839 0.334332 0.169245 -0.847539" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0745433 0.026614 0.001" pos="-0.160745 -0.409358 0.84806" quat="0.750673 0.070903 -0.607571 -0.249639" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0823261 0.0254967 0.001" pos="0.173425 -0.243018 0.547249" quat="0.948076 0.25883 -0.164565 0.0841242" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.065608 0.0285371 0.001" pos="-0.234543 -0.459964 0.669303" quat="0.566206 -0.127587 -0.133414 0.803326" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.100954 0.0413131 0.001" pos="0.208506 -0.488852 0.930582" quat="0.752535 0.48807 -0.419103 -0.140824" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.053071 0.0196533 0.001" pos="0.0716827 -0.459328 0.819489" quat="0.176846 -0.0311758 -0.438593 -0.880562" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.121614 0.0416916 0.001" pos="0.0267137 -0.627131 0.883823" quat="0.464968 0.0558075 -0.22633 -0.854087" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.061637 0.0238082 0.001" pos="0.0440566 -0.849931 0.619866" quat="0.550128 -0.364967 -0.46515 -0.589739" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.056721 0.022328 0.001" pos="-0.00383807 -0.371574 0.897167" quat="0.684414 -0.154994 -0.311786 0.64058" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111223 0.0364191 0.001" pos="0.244258 -0.492846 0.821472" quat="0.945922 0.169977 -0.217906 -0.169869" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.101579 0.0352867 0.001" pos="0.247918 -0.481302 0.860172" quat="0.590384 -0.516166 -0.0792429 -0.615419" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102787 0.0341519 0.001" pos="0.240156 -0.394178 0.795339" quat="0.962899 0.0762541 -0.11876 0.230015" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.1035 0.035204 0.001" pos="-0.0906383 -0.441597 0.817241" quat="0.110305 0.00656369 0.0958129 -0.989247" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.118941 0.0432519 0.001" pos="0.135701 -0.253264 0.612805" quat="0.74311 -0.274457 -0.243461 0.559631" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0518779 0.0222241 0.001" pos="0.142633 -0.823756 0.582126" quat="0.863575 0.264982 0.031725 -0.427804" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119948 0.0380793 0.001" pos="0.0612366 -0.837854 0.54569" quat="0.368568 -0.204233 0.0634491 -0.904666" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108852 0.037351 0.001" pos="0.218181 -0.352128 0.825952" quat="0.90636 -0.105759 -0.163197 0.375092" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0861946 0.038354 0.001" pos="-0.336552 -0.560652 0.822885" quat="0.167681 -0.0941318 0.377391 -0.905869" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.110249 0.0336078 0.001" pos="0.0452864 -0.357442 0.801739" quat="0.356373 0.0918572 0.073269 0.926926" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0641294 0.0211307 0.001" pos="-0.288962 -0.521694 0.862704" quat="0.571262 -0.0468886 -0.512817 0.639124" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0769629 0.0287933 0.001" pos="0.00908016 -0.788762 0.644782" quat="0.0870423 0.538044 -0.0330915 0.837758" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109797 0.0453548 0.001" pos="-0.247624 -0.687928 0.630119" quat="0.623491 -0.0700748 -0.00662304 -0.778655" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0858833 0.0274048 0.001" pos="0.186381 -0.556247 0.829954" quat="0.962689 0.0647869 -0.0437598 -0.25907" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.058568 0.0226664 0.001" pos="0.0928535 -0.797264 0.555564" quat="0.822783 0.249231 -0.489827 -0.144851" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0856127 0.0353071 0.001" pos="0.00691855 -0.852891 0.634619" quat="-0.100574 -0.509787 0.383672 -0.763412" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.108183 0.0344757 0.001" pos="0.195746 -0.410113 0.531829" quat="0.866343 0.48372 0.0346948 -0.119417" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109089 0.045468 0.001" pos="-0.134884 -0.310245 0.886038" quat="0.842782 -0.0755936 -0.493348 0.201523" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.10245 0.0455603 0.001" pos="0.291103 -0.736518 0.511169" quat="0.985922 -0.0870854 0.016314 0.141801" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0962039 0.0323791 0.001" pos="0.142612 -0.227037 0.600432" quat="0.849086 0.236567 -0.398769 0.253123" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.123338 0.0447633 0.001" pos="-0.166046 -0.230326 0.82388" quat="0.76164 0.0319362 -0.150372 0.629501" material="leaf"/>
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
    <body name="avocado" pos="0.0350255 -0.341334 0.580089" quat="0.992304 0.11967 -0.0318044 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191104 0.0191104 0.025752" pos="0 0 -0.00628668" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142947 0.0142947 0.0237713" pos="0 0 0.00826741" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0300387 0.00180041 -0.000972212 0.0579256" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00180041 -0.000972212 0.0579256 0.00720162 -0.00388885 0.0858125" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00720162 -0.00388885 0.0858125 0.0162037 -0.0087499 0.113699" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0127647 0.0242989 0.602169" xyaxes="-0.981854 -0.189639 0 0.00197417 -0.0102213 0.999946" fovy="69.4"/>
  </worldbody>
</mujoco>
