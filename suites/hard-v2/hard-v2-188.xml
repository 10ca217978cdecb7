<mujoco model="hard-v2-188">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.358612" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.358612 -0.00540595 -0.607082 0.579136" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00540595 -0.607082 0.579136 -0.0629933 -0.602188 0.729475" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0629933 -0.602188 0.729475 -0.0690691 -0.643544 0.816616" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0629933 -0.602188 0.729475 -0.118663 -0.573415 0.806895" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0629933 -0.602188 0.729475 -0.0707877 -0.562846 0.837429" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.00540595 -0.607082 0.579136 -0.0878724 -0.627898 0.739588" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0878724 -0.627898 0.739588 -0.127867 -0.578654 0.857123" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0878724 -0.627898 0.739588 -0.177903 -0.641356 0.825483" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.00540595 -0.607082 0.579136 -0.0897655 -0.65913 0.694146" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0897655 -0.65913 0.694146 -0.0996958 -0.665936 0.795535" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0897655 -0.65913 0.694146 -0.125378 -0.663468 0.788205" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.358612 0.102422 -0.554668 0.505424" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.102422 -0.554668 0.505424 0.162236 -0.612556 0.579675" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.162236 -0.612556 0.579675 0.195229 -0.666679 0.615003" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.162236 -0.612556 0.579675 0.187503 -0.648642 0.636359" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.162236 -0.612556 0.579675 0.223012 -0.630826 0.613855" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.102422 -0.554668 0.505424 0.230414 -0.610339 0.542879" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.230414 -0.610339 0.542879 0.327829 -0.603412 0.542437" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.230414 -0.610339 0.542879 0.322753 -0.643207 0.529259" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.358612 -0.039601 -0.45129 0.519877" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.039601 -0.45129 0.519877 -0.100281 -0.370245 0.586794" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.100281 -0.370245 0.586794 -0.159873 -0.324151 0.606281" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.100281 -0.370245 0.586794 -0.103572 -0.301053 0.639093" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.100281 -0.370245 0.586794 -0.157752 -0.352222 0.629041" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.039601 -0.45129 0.519877 -0.0287116 -0.390143 0.630592" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0287116 -0.390143 0.630592 -0.00434968 -0.372093 0.716313" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0287116 -0.390143 0.630592 -0.0607719 -0.344956 0.713728" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="-0.0394108 -0.604192 0.66791 -0.0353475 -0.410344 0.663156" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108151 0.0471688 0.001" pos="0.369482 -0.508583 0.483141" quat="0.837181 -0.0596849 0.253466 0.480958" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0903406 0.0349035 0.001" pos="0.368843 -0.575549 0.449495" quat="0.828848 0.0876514 0.543043 0.102135" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.107929 0.0390526 0.001" pos="-0.0364266 -0.760353 0.796573" quat="0.77842 0.163801 -0.0227007 -0.60557" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.082935 0.0363867 0.001" pos="-0.179144 -0.616697 0.761336" quat="0.24458 0.0905196 -0.029737 0.964937" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.124548 0.0490198 0.001" pos="-0.116852 -0.534048 0.83778" quat="0.654497 -0.100811 -0.334541 0.670488" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.085272 0.033079 0.001" pos="-0.0087292 -0.644001 0.831568" quat="0.959485 -0.181627 -0.201619 0.0758327" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0403919 0.0161582 0.001" pos="-0.107068 -0.370607 0.72996" quat="0.201625 -0.202862 0.210109 -0.934906" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0891087 0.028162 0.001" pos="-0.115114 -0.73502 0.797892" quat="0.528067 0.00223867 0.166766 -0.832664" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.100812 0.0449846 0.001" pos="0.00857899 -0.678236 0.834749" quat="0.983566 0.00753118 -0.172531 -0.0526702" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0735729 0.0234016 0.001" pos="-0.0863372 -0.350718 0.726754" quat="0.217466 0.198606 -0.224638 0.928871" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0824458 0.0297679 0.001" pos="0.202408 -0.715611 0.536812" quat="0.649582 0.427101 0.0977732 -0.621344" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0819961 0.0280605 0.001" pos="0.232915 -0.72302 0.547319" quat="0.827988 -0.135443 0.457184 -0.295084" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0958603 0.0385002 0.001" pos="-0.048413 -0.591102 0.880117" quat="0.82663 0.238889 -0.500415 0.0959173" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0553215 0.0217818 0.001" pos="-0.00579422 -0.330368 0.754969" quat="0.941404 0.0650008 -0.303587 0.131789" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0783109 0.0285246 0.001" pos="0.339442 -0.6529 0.441816" quat="0.606829 -0.519077 0.508921 0.321431" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0913115 0.0289117 0.001" pos="-0.156234 -0.335336 0.677251" quat="0.0915474 -0.0853399 -0.0512896 0.990811" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.110713 0.036178 0.001" pos="-0.147444 -0.605417 0.942036" quat="0.783327 0.0868567 -0.564615 0.245082" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.107597 0.0334434 0.001" pos="-0.161991 -0.403998 0.712071" quat="0.138256 -0.162369 0.341574 -0.915341" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0817128 0.0255197 0.001" pos="0.392097 -0.662976 0.588446" quat="0.939354 0.00695328 -0.322846 -0.115484" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.046147 0.0202261 0.001" pos="-0.0569615 -0.382719 0.761611" quat="0.555422 -0.471513 -0.136743 -0.67118" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0809613 0.0268728 0.001" pos="0.288633 -0.651633 0.631057" quat="0.993262 -0.0104952 -0.0850439 0.0780273" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0607342 0.0205056 0.001" pos="-0.181298 -0.579217 0.864259" quat="0.456318 0.486154 0.148125 0.730402" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.110863 0.0350215 0.001" pos="0.134718 -0.712483 0.709931" quat="0.229699 -0.472928 0.0301591 -0.850099" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.102573 0.0404501 0.001" pos="0.389035 -0.688806 0.489663" quat="0.856652 0.16259 0.175216 -0.457177" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.061503 0.0230786 0.001" pos="-0.191206 -0.616324 0.857859" quat="0.235655 0.0019775 -0.408171 -0.881964" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.103318 0.0374989 0.001" pos="0.356916 -0.693727 0.570094" quat="0.866152 -0.260848 -0.00553847 -0.426273" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0512955 0.0157887 0.001" pos="0.353154 -0.638242 0.49503" quat="0.834206 -0.194367 0.475542 -0.200454" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0761579 0.0253199 0.001" pos="-0.0107431 -0.284527 0.705298" quat="0.666755 0.213809 0.178532 0.691266" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0835519 0.0292092 0.001" pos="0.293412 -0.658189 0.614325" quat="0.990815 -0.128124 -0.00211689 0.0431987" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0711274 0.0288008 0.001" pos="-0.152854 -0.263849 0.585096" quat="0.344598 -0.298572 -0.130125 0.88044" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121414 0.05 0.001" pos="-0.180584 -0.481916 0.835413" quat="0.304091 -0.0713652 -0.193951 0.929956" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118541 0.0383112 0.001" pos="-0.178271 -0.542945 0.810568" quat="0.524703 0.162673 0.0968069 0.829971" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114749 0.0401052 0.001" pos="-0.246827 -0.398905 0.581502" quat="0.154419 0.135182 -0.416856 -0.885501" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0601812 0.0189678 0.001" pos="-0.0680731 -0.350708 0.747133" quat="0.214252 0.197694 -0.248689 0.92367" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.124217 0.0393431 0.001" pos="0.0073231 -0.748474 0.790304" quat="0.833001 0.418197 -0.282351 -0.226934" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0788421 0.0348312 0.001" pos="-0.224693 -0.349851 0.666163" quat="0.224734 -0.299726 -0.249564 -0.89296" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.12081 0.047492 0.001" pos="0.369927 -0.548373 0.475542" quat="0.896558 0.194628 0.303959 0.256734" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102193 0.0406221 0.001" pos="-0.207045 -0.347802 0.6962" quat="-0.227256 -0.406495 0.500486 -0.729815" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0612637 0.0231118 0.001" pos="-0.160382 -0.514975 0.781198" quat="0.440418 -0.180312 0.022576 0.87921" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0632595 0.0195941 0.001" pos="-0.00805608 -0.358946 0.767058" quat="0.902928 -0.0928215 -0.402073 -0.12018" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0487288 0.0190968 0.001" pos="0.200968 -0.689413 0.558653" quat="0.775676 0.206388 0.295047 -0.518341" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0864726 0.0363853 0.001" pos="0.334917 -0.715214 0.460921" quat="0.732104 0.196338 0.308809 -0.574554" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0567591 0.0195411 0.001" pos="-0.174202 -0.627234 0.875829" quat="0.386044 -0.0996828 -0.248072 -0.882889" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120877 0.05 0.001" pos="-0.122008 -0.444813 0.770136" quat="0.23775 -0.436335 0.311081 -0.810133" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0623566 0.0203865 0.001" pos="0.251594 -0.694974 0.57021" quat="0.872641 0.320655 0.224459 -0.292056" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.106701 0.0351716 0.001" pos="-0.0469989 -0.588069 0.89551" quat="0.856863 -0.0930879 -0.49841 -0.093316" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0504335 0.0159829 0.001" pos="-0.0507266 -0.707052 0.778458" quat="0.914719 -0.106542 -0.105267 -0.37531" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123879 0.05 0.001" pos="0.120529 -0.770236 0.640451" quat="0.498134 -0.103626 0.146882 -0.848263" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.104005 0.0424634 0.001" pos="-0.210143 -0.312307 0.662575" quat="0.104746 0.187734 -0.118221 0.969437" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0678451 0.0272417 0.001" pos="-0.198454 -0.626247 0.781116" quat="0.17044 -0.157908 -0.561708 0.79404" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0739582 0.0329015 0.001" pos="-0.212198 -0.565159 0.813036" quat="0.457062 -0.115168 -0.238466 0.849096" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0769319 0.0264885 0.001" pos="0.235266 -0.706255 0.587914" quat="0.888313 0.0400545 0.199934 -0.411487" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.085005 0.0277426 0.001" pos="-0.0284336 -0.725513 0.78435" quat="0.804905 0.220599 -0.0675757 -0.546716" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0865235 0.0363508 0.001" pos="-0.146344 -0.671304 0.917212" quat="0.758148 -0.283971 -0.458659 -0.36634" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.11551 0.0370187 0.001" pos="-0.234967 -0.587446 0.756319" quat="0.1053 0.122033 0.441592 -0.882619" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0825056 0.0250455 0.001" pos="0.267179 -0.703002 0.565406" quat="0.723062 0.451289 0.0173615 -0.522702" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.106635 0.0368196 0.001" pos="-0.0352438 -0.225457 0.579952" quat="0.870809 -0.142022 0.163474 0.441359" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0675306 0.0279539 0.001" pos="0.339429 -0.556729 0.586427" quat="0.887014 0.115128 -0.251272 0.369883" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.116204 0.0454581 0.001" pos="-0.147331 -0.568977 0.890975" quat="0.287772 0.344877 0.0815586 0.889716" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119552 0.0479869 0.001" pos="-0.0543879 -0.472251 0.846589" quat="0.845124 0.164329 0.034379 0.507522" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120435 0.05 0.001" pos="-0.0872422 -0.643688 0.916264" quat="0.741613 -0.237711 -0.410125 -0.47466" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0953985 0.0388496 0.001" pos="-0.228712 -0.712315 0.765768" quat="0.391739 0.151752 0.114184 -0.900263" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0986753 0.0350797 0.001" pos="-0.162786 -0.370505 0.68402" quat="0.0422206 -0.00682788 0.214834 -0.975714" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0951124 0.0422096 0.001" pos="-0.148046 -0.623607 0.887066" quat="0.362385 -0.133639 -0.300352 -0.872127" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0498933 0.0218249 0.001" pos="-0.125265 -0.352113 0.71447" quat="0.050491 -0.0231086 0.319728 -0.945881" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0500251 0.0212313 0.001" pos="0.0601616 -0.376313 0.713998" quat="0.825976 -0.562845 0.0230805 -0.0208891" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0725664 0.0306905 0.001" pos="-0.0177219 -0.673827 0.825299" quat="0.962799 0.202695 -0.17846 -0.00922464" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.123404 0.0399855 0.001" pos="-0.270725 -0.596038 0.741942" quat="0.0921868 -0.257793 -0.25103 0.928455" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0516339 0.0169913 0.001" pos="-0.114999 -0.602117 0.807096" quat="0.739018 -0.113446 -0.346208 0.566677" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0746276 0.0314693 0.001" pos="0.124483 -0.704575 0.620918" quat="0.44981 -0.107631 0.0762937 -0.883327" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.103523 0.0315412 0.001" pos="-0.0476564 -0.615233 0.931688" quat="0.907364 -0.0394057 -0.383134 -0.168366" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.102271 0.0383294 0.001" pos="-0.065977 -0.556717 0.791784" quat="0.782339 0.116227 -0.128208 0.598331" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0640452 0.0279103 0.001" pos="-0.167986 -0.312508 0.67419" quat="-0.141513 0.583186 0.410344 0.686648" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.106349 0.0452965 0.001" pos="0.209151 -0.734776 0.522355" quat="0.752148 0.201484 0.2886 -0.557125" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0707082 0.0247979 0.001" pos="-0.0915341 -0.258927 0.569235" quat="0.747604 -0.0615796 0.338453 0.568107" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0639889 0.0220069 0.001" pos="-0.20095 -0.663185 0.771043" quat="-0.0179424 0.0590083 -0.296231 -0.953123" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0844261 0.0275724 0.001" pos="-0.209357 -0.610359 0.784681" quat="0.277846 0.0219115 0.138722 0.950304" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119421 0.05 0.001" pos="-0.0625931 -0.542797 0.90094" quat="0.683685 0.232981 -0.295733 0.62517" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.123842 0.0398452 0.001" pos="-0.215574 -0.668478 0.812682" quat="0.356717 0.0379276 -0.241298 -0.901715" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0623346 0.0250754 0.001" pos="0.251454 -0.683569 0.568726" quat="0.941199 0.0768072 0.270485 -0.187304" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0438408 0.0172256 0.001" pos="0.359737 -0.557336 0.560356" quat="0.865455 0.148765 -0.0953531 0.468791" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0957369 0.0427835 0.001" pos="-0.169556 -0.500492 0.794914" quat="0.505914 0.0347636 0.293663 0.810311" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.092097 0.0414384 0.001" pos="-0.123937 -0.562716 0.823899" quat="0.703183 -0.105058 -0.334026 0.618807" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119392 0.0385737 0.001" pos="0.400477 -0.579483 0.440044" quat="0.859108 0.226057 0.429253 0.163016" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103816 0.0458302 0.001" pos="-0.123248 -0.549822 0.803667" quat="0.684341 -0.0763736 -0.302952 0.658836" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106455 0.0377952 0.001" pos="-0.0694516 -0.220921 0.560862" quat="0.732553 -0.317248 0.114518 0.591274" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11645 0.05 0.001" pos="-0.106341 -0.438619 0.789042" quat="0.450658 -0.33456 -0.092077 -0.822496" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.107313 0.0371015 0.001" pos="-0.229153 -0.357832 0.536835" quat="0.102039 -0.292996 0.275416 0.909883" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115855 0.0353126 0.001" pos="0.374855 -0.621388 0.411225" quat="0.833709 0.0633636 0.545424 0.0585465" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0721137 0.0221105 0.001" pos="0.0111608 -0.453196 0.730262" quat="0.764439 0.199381 -0.389719 -0.473285" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0769413 0.0332073 0.001" pos="-0.178445 -0.602062 0.711704" quat="0.233858 -0.142529 0.387586 0.880212" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.087472 0.0303156 0.001" pos="-0.0442322 -0.639776 0.899695" quat="0.790239 -0.0713932 -0.338784 -0.505619" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0950215 0.0392232 0.001" pos="-0.157964 -0.561105 0.80817" quat="0.556376 0.19355 0.0929223 0.802714" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0903065 0.0291385 0.001" pos="-0.146778 -0.5753 0.791472" quat="0.258595 0.441674 0.581699 0.632202" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0422066 0.015 0.001" pos="-0.140345 -0.309625 0.655291" quat="0.741826 0.121781 -0.299012 0.587755" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0523834 0.0206114 0.001" pos="-0.0629618 -0.500817 0.81787" quat="0.721185 0.1764 0.22418 0.631283" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109577 0.0392243 0.001" pos="0.355457 -0.665194 0.411079" quat="0.794358 -0.0159951 0.59911 -0.0990279" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0560708 0.0201329 0.001" pos="-0.0681374 -0.713205 0.80256" quat="0.70498 -0.0977595 0.232207 -0.662967" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100065 0.0434867 0.001" pos="-0.11458 -0.648153 0.901028" quat="0.556161 0.0197794 -0.519954 -0.648029" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0790739 0.0245094 0.001" pos="-0.199012 -0.542412 0.769045" quat="0.214416 -0.164227 0.220341 0.937286" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.123715 0.05 0.001" pos="-0.182445 -0.560316 0.758307" quat="0.402512 0.123442 -0.0092924 0.907006" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0618881 0.0199294 0.001" pos="-0.14276 -0.580759 0.835635" quat="-0.0232652 -0.145448 0.57345 -0.80589" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0536481 0.0191666 0.001" pos="-0.207197 -0.3603 0.586502" quat="0.213024 -0.0160717 0.567884 -0.794903" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.116017 0.0449217 0.001" pos="0.115729 -0.747 0.676706" quat="0.36163 -0.273585 -0.00359086 -0.89127" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.124566 0.0462384 0.001" pos="0.00246013 -0.755934 0.764373" quat="0.907818 0.132956 -0.199243 -0.344227" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0921884 0.0391659 0.001" pos="-0.103671 -0.358913 0.739304" quat="0.0382977 0.27604 0.202436 0.938805" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0821744 0.0351097 0.001" pos="0.0197781 -0.582694 0.84873" quat="0.977622 -0.00848058 -0.203231 -0.0536709" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0600688 0.0231727 0.001" pos="0.351262 -0.591096 0.474635" quat="0.82165 0.146822 0.550736 0.00494258" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.114682 0.0422425 0.001" pos="-0.277876 -0.37094 0.579757" quat="0.190401 0.0936858 0.0570902 -0.975557" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.07337 0.0252062 0.001" pos="0.381283 -0.593416 0.485654" quat="0.908557 0.0765433 0.295602 0.285104" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0462954 0.0171762 0.001" pos="-0.178552 -0.568373 0.827033" quat="0.155711 -0.0814503 0.0106098 0.984382" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.088426 0.033022 0.001" pos="-0.0154061 -0.724468 0.79069" quat="0.863105 -0.0952493 0.108813 -0.483877" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0939719 0.0371254 0.001" pos="0.290519 -0.548445 0.614342" quat="0.913769 0.0262433 -0.00675477 0.405328" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0963076 0.0326941 0.001" pos="-0.178199 -0.539417 0.846948" quat="0.06899 0.107279 0.481297 0.867229" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.107083 0.0477461 0.001" pos="-0.0500716 -0.607129 0.891344" quat="0.829201 -0.158806 -0.48965 -0.217829" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.118411 -0.344201 0.3" quat="0.960398 0 0 -0.278632" material="board"/>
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
    <body name="avocado" pos="-0.00841096 -0.384201 0.546159" quat="0.985768 0.152216 -0.0713512 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211982 0.0211982 0.0209021" pos="0 0 -0.00733712" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141249 0.0141249 0.0185904" pos="0 0 0.00964882" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0262392 -0.0010707 0.001196 0.0581658" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0010707 0.001196 0.0581658 -0.00428279 0.004784 0.0900923" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00428279 0.004784 0.0900923 -0.00963629 0.010764 0.122019" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0335184 0.00676942 0.502952" xyaxes="-0.992384 -0.123182 0 -0.0111067 0.0894777 0.995927" fovy="69.4"/>
  </worldbody>
</mujoco>
