<mujoco model="hard-v1-137">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.350094" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.350094 -0.053995 -0.511728 0.512398" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.053995 -0.511728 0.512398 -0.109348 -0.536618 0.630145" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.109348 -0.536618 0.630145 -0.117055 -0.518622 0.715897" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.109348 -0.536618 0.630145 -0.159639 -0.575033 0.700815" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.053995 -0.511728 0.512398 -0.135416 -0.452456 0.564477" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.135416 -0.452456 0.564477 -0.218653 -0.442453 0.594496" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.135416 -0.452456 0.564477 -0.153023 -0.402635 0.609072" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.053995 -0.511728 0.512398 -0.154415 -0.472876 0.577185" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.154415 -0.472876 0.577185 -0.210717 -0.455183 0.643581" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.154415 -0.472876 0.577185 -0.183348 -0.444589 0.649235" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.350094 0.0666367 -0.702143 0.56167" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.0666367 -0.702143 0.56167 0.0722106 -0.777148 0.781022" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0722106 -0.777148 0.781022 0.105083 -0.890752 0.910248" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0722106 -0.777148 0.781022 0.119411 -0.793124 0.911362" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0722106 -0.777148 0.781022 0.061613 -0.754918 0.920326" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0666367 -0.702143 0.56167 0.182747 -0.806261 0.699298" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.182747 -0.806261 0.699298 0.279963 -0.884148 0.746678" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.182747 -0.806261 0.699298 0.287917 -0.904159 0.769959" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.350094 0.0756726 -0.413377 0.590601" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0756726 -0.413377 0.590601 0.159317 -0.372677 0.774063" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.159317 -0.372677 0.774063 0.24973 -0.390823 0.882241" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.159317 -0.372677 0.774063 0.170977 -0.385412 0.90246" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.159317 -0.372677 0.774063 0.208641 -0.334704 0.812111" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0756726 -0.413377 0.590601 0.188421 -0.328622 0.712521" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.188421 -0.328622 0.712521 0.201823 -0.31223 0.762294" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.188421 -0.328622 0.712521 0.190427 -0.30382 0.743442" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.159317 -0.372677 0.774063 0.0202724 -0.370959 0.693553" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0921983 0.0289341 0.001" pos="-0.136191 -0.679547 0.705134" quat="0.686635 -0.37135 0.274374 -0.561562" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0623642 0.0278347 0.001" pos="0.247724 -0.934397 0.781503" quat="0.428185 -0.4554 0.171468 -0.76149" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122131 0.05 0.001" pos="0.283365 -0.935251 0.873433" quat="0.426569 -0.576549 -0.173451 -0.674941" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0651262 0.0228712 0.001" pos="-0.111662 -0.438736 0.718968" quat="0.72981 -0.0321493 -0.0562377 0.680574" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0447835 0.0188516 0.001" pos="0.288067 -0.888958 0.690032" quat="0.833545 -0.256252 0.481933 -0.0853131" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.051008 0.0169751 0.001" pos="0.23136 -0.332194 0.893733" quat="0.639656 0.340305 -0.0787906 0.684708" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0476358 0.0162297 0.001" pos="0.16125 -0.340064 0.799497" quat="0.3075 -0.297105 -0.193638 -0.882993" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106363 0.0387382 0.001" pos="0.0988093 -0.278442 0.816843" quat="0.142982 0.234849 0.00739489 0.96143" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0854698 0.0356493 0.001" pos="0.0922078 -0.442522 0.907366" quat="0.312587 -0.140994 0.00757386 -0.939336" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.112125 0.0369074 0.001" pos="0.123005 -0.917199 0.913608" quat="0.545593 -0.486185 0.38521 -0.563529" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121226 0.0396696 0.001" pos="0.327266 -0.885512 0.64161" quat="0.923193 -0.0288887 0.362307 -0.124957" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122617 0.036873 0.001" pos="0.250239 -0.750945 0.904782" quat="0.987405 0.0191437 0.0272102 0.154677" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0647759 0.027626 0.001" pos="0.288425 -0.816047 0.770934" quat="0.923855 -0.043271 -0.332684 0.184228" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0878297 0.0316777 0.001" pos="0.324084 -0.417307 0.821935" quat="0.839068 0.475692 0.117349 -0.236456" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116927 0.0418519 0.001" pos="0.201472 -0.896086 0.903012" quat="0.852586 -0.290011 0.172807 -0.39891" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.122246 0.0467644 0.001" pos="0.179454 -0.792755 0.948391" quat="0.881875 0.208519 -0.314773 0.282371" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.12386 0.0417374 0.001" pos="-0.0715095 -0.729162 0.920807" quat="0.110288 0.058581 -0.0948829 0.987624" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.102568 0.04228 0.001" pos="0.0368285 -0.857983 0.99136" quat="0.248619 0.405659 -0.304111 0.825316" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.110757 0.0498193 0.001" pos="-0.318603 -0.422388 0.587904" quat="0.134757 -0.229985 -0.00221502 0.963817" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0718331 0.0306052 0.001" pos="0.136025 -0.93148 0.841515" quat="0.801789 0.283582 0.0890692 -0.518443" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0765249 0.0268415 0.001" pos="0.35324 -0.866171 0.730661" quat="0.981703 -0.0723519 0.133481 0.114923" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116418 0.0444842 0.001" pos="-0.084916 -0.370126 0.675959" quat="0.908493 0.127086 -0.150801 0.368442" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0458798 0.015 0.001" pos="0.228512 -0.370761 0.905087" quat="0.979501 -0.138755 -0.105403 0.10107" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0767316 0.0332551 0.001" pos="0.195546 -0.354432 0.815427" quat="0.671986 -0.281587 -0.427373 -0.535253" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0911357 0.0359864 0.001" pos="-0.0412433 -0.751665 0.915066" quat="0.0074844 0.0861586 0.28907 0.953394" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.108291 0.0422772 0.001" pos="0.326182 -0.305801 0.850027" quat="0.90836 -0.206097 -0.0144751 0.363588" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122676 0.05 0.001" pos="-0.209103 -0.321268 0.520203" quat="0.448175 -0.271415 0.083556 0.847639" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0760576 0.0238542 0.001" pos="0.0263706 -0.913742 0.944921" quat="0.191482 -0.193998 -0.16825 -0.947307" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0632845 0.0201286 0.001" pos="-0.140473 -0.650757 0.706016" quat="0.788811 -0.0137681 -0.031402 -0.613679" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.040068 0.0177599 0.001" pos="0.300032 -0.85501 0.705926" quat="0.867151 0.418693 0.265162 -0.0493313" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0518076 0.016981 0.001" pos="-0.071026 -0.560293 0.733407" quat="0.872567 -0.272599 -0.144118 -0.378875" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0526101 0.0236165 0.001" pos="0.267495 -0.330515 0.906449" quat="0.754706 0.255356 -0.0385618 0.603096" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0858311 0.0360369 0.001" pos="0.210624 -0.834217 0.898773" quat="0.972708 -0.0783883 0.0805389 -0.202998" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0594998 0.0212292 0.001" pos="0.108746 -0.914114 0.829616" quat="0.763941 -0.144748 0.390262 -0.493091" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0539473 0.0224017 0.001" pos="0.259686 -0.939359 0.777128" quat="0.607829 -0.120726 -0.239786 -0.74731" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.105574 0.0391096 0.001" pos="0.334318 -0.957041 0.677384" quat="0.841414 0.173625 0.341015 -0.381557" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0995427 0.0431953 0.001" pos="-0.29411 -0.478924 0.516419" quat="0.291434 0.292713 0.309034 -0.85667" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0830042 0.0318239 0.001" pos="-0.0441465 -0.569499 0.753317" quat="0.924644 -0.118634 -0.203255 -0.29941" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0500803 0.0193231 0.001" pos="0.0800055 -0.811415 0.945103" quat="0.775289 -0.196339 -0.12541 -0.587069" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.113288 0.036777 0.001" pos="0.135872 -0.654304 0.921978" quat="0.790545 0.398609 0.124987 0.447804" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.107613 0.0464639 0.001" pos="0.230215 -0.966856 0.800203" quat="0.470977 -0.40829 0.112798 -0.773794" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0478667 0.0196782 0.001" pos="0.265311 -0.954845 0.799489" quat="0.456603 -0.334242 0.0858797 -0.820012" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.050567 0.0184353 0.001" pos="0.115086 -0.862481 0.968555" quat="0.722556 0.232802 -0.470405 0.449928" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0910511 0.0375043 0.001" pos="0.329753 -0.867576 0.838837" quat="0.660562 0.546264 -0.332543 0.393279" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.104266 0.0406923 0.001" pos="0.125057 -0.797403 0.965682" quat="0.700683 0.378079 -0.344841 0.497176" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0575083 0.0255124 0.001" pos="0.266531 -0.887527 0.671463" quat="0.837072 -0.0635516 0.467514 -0.276951" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0980577 0.0352885 0.001" pos="-0.284346 -0.533852 0.583886" quat="0.422469 0.17604 -0.245076 -0.854674" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.124986 0.0433365 0.001" pos="-0.230528 -0.325647 0.612947" quat="0.591795 -0.14143 -0.120182 0.784431" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.113443 0.0380115 0.001" pos="0.245682 -0.51331 0.920689" quat="0.61628 -0.323177 0.127738 -0.70671" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0778908 0.0238213 0.001" pos="0.103967 -0.673242 0.933126" quat="0.852499 0.0349787 -0.0595593 0.518145" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0891622 0.0383055 0.001" pos="-0.200059 -0.461788 0.70303" quat="0.306411 0.00257103 -0.0689878 0.949393" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0979111 0.0395116 0.001" pos="0.268979 -0.292366 0.934053" quat="0.674685 -0.360611 -0.533155 0.361255" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.095558 0.0414946 0.001" pos="-0.221603 -0.547309 0.696515" quat="0.644596 -0.0314481 -0.402411 -0.649287" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.075875 0.0287427 0.001" pos="0.0148988 -0.682549 0.900016" quat="0.451724 0.167446 0.242816 0.84199" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0707236 0.0245161 0.001" pos="0.254986 -0.39298 0.909375" quat="0.775849 -0.625141 -0.025475 -0.0812882" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0904301 0.0383854 0.001" pos="0.292986 -0.282941 0.726236" quat="0.969443 -0.156485 0.023676 0.187435" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10128 0.0314086 0.001" pos="-0.0622039 -0.36422 0.668105" quat="0.930358 0.145266 -0.247735 0.227946" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0716889 0.0296287 0.001" pos="0.0517 -0.669022 0.926532" quat="0.653629 0.124871 0.0868714 0.74137" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0783996 0.0272669 0.001" pos="-0.256602 -0.533228 0.666536" quat="0.468723 0.186169 -0.532249 -0.679964" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0958183 0.0331954 0.001" pos="-0.199088 -0.349398 0.674485" quat="0.728975 -0.14513 -0.309369 0.593147" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123022 0.040756 0.001" pos="-0.0498727 -0.312475 0.620846" quat="0.903266 0.237463 0.0421579 0.354886" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0465254 0.018373 0.001" pos="-0.241493 -0.473687 0.642331" quat="0.46975 -0.306145 -0.333666 -0.75781" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0442322 0.0173834 0.001" pos="0.122283 -0.861324 0.956199" quat="0.536314 0.605378 -0.145463 0.569846" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.106149 0.0448192 0.001" pos="0.0610269 -0.997463 0.87352" quat="0.452879 0.336266 -0.249698 -0.787069" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0806771 0.0271123 0.001" pos="0.183375 -0.429982 0.925793" quat="0.446448 -0.2983 -0.362912 -0.761575" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0541039 0.0190157 0.001" pos="0.255757 -0.868642 0.666284" quat="0.857271 0.0698385 0.418932 -0.291041" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.120688 0.05 0.001" pos="-7.63716e-05 -0.975956 0.919887" quat="0.325607 -0.0804685 0.121783 -0.93417" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0631598 0.0209874 0.001" pos="0.0417528 -0.874768 0.941334" quat="-0.0579513 -0.3553 0.198706 -0.911548" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120264 0.0460745 0.001" pos="0.235738 -0.294632 0.976303" quat="0.587694 0.320773 -0.201402 0.714953" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0558474 0.019303 0.001" pos="0.11569 -0.71162 0.935169" quat="0.879026 0.330087 0.00996121 0.343883" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0875298 0.0378943 0.001" pos="0.185566 -0.396125 0.812551" quat="0.610025 -0.256617 -0.203315 -0.721582" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0481608 0.0199299 0.001" pos="0.338353 -0.892685 0.738718" quat="0.974401 0.0281884 0.219757 0.0381493" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.122548 0.0486733 0.001" pos="-0.273767 -0.613684 0.638232" quat="0.161147 0.212409 0.0190842 -0.963613" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0798836 0.030374 0.001" pos="0.257377 -0.350968 0.921211" quat="0.951864 -0.221915 -0.14062 0.157906" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0797262 0.0311747 0.001" pos="0.305322 -0.35476 0.816729" quat="0.954695 -0.179005 0.13784 0.193686" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106817 0.0385629 0.001" pos="0.385239 -0.856446 0.733344" quat="0.986124 -0.0181633 0.100034 0.131236" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0781375 0.0320532 0.001" pos="0.277845 -0.272003 0.747967" quat="0.978461 0.109117 -0.00529583 0.175157" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0442068 0.0167609 0.001" pos="0.149898 -0.297998 0.782901" quat="0.0944236 0.257778 0.186555 0.943309" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.121985 0.05 0.001" pos="-0.316588 -0.390605 0.585393" quat="0.318463 -0.110214 0.366824 0.867107" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.103513 0.0420983 0.001" pos="0.28706 -0.390071 0.908491" quat="0.940378 -0.331281 -0.0608407 -0.0473405" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0644483 0.0243821 0.001" pos="0.175373 -0.239541 0.703536" quat="0.638478 -0.0394332 0.253088 0.725767" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0756561 0.0291995 0.001" pos="-0.136142 -0.63784 0.634694" quat="0.66878 0.0281032 0.133138 -0.730902" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0774301 0.0312549 0.001" pos="0.212695 -0.308797 0.891003" quat="0.656901 0.277794 -0.164772 0.681294" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0644025 0.0196685 0.001" pos="0.0255368 -0.883215 0.889328" quat="0.207776 -0.17145 0.0379855 -0.962284" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0801532 0.0277285 0.001" pos="-0.227394 -0.484242 0.666043" quat="0.338525 -0.460112 -0.149857 -0.806995" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.102509 0.0451286 0.001" pos="0.061861 -0.934941 0.796274" quat="0.62501 -0.0430969 0.343603 -0.699602" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.112784 0.0376802 0.001" pos="0.395109 -0.847097 0.799251" quat="0.960527 -0.121416 -0.156552 0.195288" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0948191 0.0337347 0.001" pos="-0.283997 -0.46322 0.62116" quat="0.057025 -0.00311251 0.604283 -0.79472" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.121387 0.0391074 0.001" pos="0.285264 -1.01842 0.701071" quat="0.644129 0.312875 0.0298516 -0.697363" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0822851 0.0333947 0.001" pos="0.173608 -0.290728 0.900607" quat="0.727582 0.0244335 -0.214008 0.651328" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0486014 0.0164391 0.001" pos="-0.24827 -0.393083 0.567467" quat="0.516799 -0.00916372 0.39771 0.758065" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0893578 0.0324724 0.001" pos="0.245165 -0.258336 0.751083" quat="0.817941 -0.0772369 0.312456 0.476842" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0638648 0.0255751 0.001" pos="0.0308266 -0.685208 0.910946" quat="0.524621 -0.150779 -0.284844 0.787974" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115873 0.0347697 0.001" pos="0.251887 -1.02926 0.764351" quat="0.596688 -0.0996881 0.162069 -0.779589" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0649511 0.0207801 0.001" pos="0.331621 -0.901773 0.688258" quat="0.844983 0.33025 0.330853 -0.259761" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0544631 0.0238527 0.001" pos="0.31519 -0.873617 0.712877" quat="0.96488 -0.0159798 0.262147 0.0055287" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0589254 0.0245554 0.001" pos="-0.111097 -0.617117 0.728717" quat="0.866823 0.158319 -0.358166 -0.308659" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0462996 0.0183088 0.001" pos="0.275249 -0.928225 0.82355" quat="0.591218 -0.244244 -0.519607 -0.566405" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.122996 0.0453898 0.001" pos="0.230283 -0.896029 0.870136" quat="0.989514 0.0682901 0.0183417 -0.125948" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117647 0.05 0.001" pos="0.396641 -0.825642 0.765218" quat="0.969281 -0.0731815 -0.0909854 0.216474" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.050202 0.0209316 0.001" pos="-0.251205 -0.402457 0.555575" quat="0.3986 -0.281568 0.127814 0.863424" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106752 0.0469606 0.001" pos="-0.0565758 -0.73101 0.937161" quat="0.0390697 0.114487 0.583542 0.803023" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.123658 0.05 0.001" pos="-0.274167 -0.318507 0.566537" quat="0.52373 0.159759 0.414271 0.727023" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0682121 0.029899 0.001" pos="-0.197371 -0.37461 0.55809" quat="0.522231 0.164871 0.420723 0.723246" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0934389 0.0358239 0.001" pos="-0.074843 -0.604044 0.767668" quat="0.712331 -0.432689 0.000547079 -0.552598" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0489536 0.0208761 0.001" pos="-0.176749 -0.530458 0.693608" quat="0.0587935 -0.0781172 -0.250196 -0.963246" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.057424 0.0198298 0.001" pos="0.291225 -0.940631 0.702769" quat="0.690162 0.318471 0.14717 -0.632924" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0877848 0.029518 0.001" pos="0.0923364 -0.70401 0.945911" quat="0.587425 0.224343 -0.120118 0.768227" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0476752 0.0159978 0.001" pos="0.0746285 -0.694582 0.922111" quat="0.766768 -0.114715 -0.157063 0.61175" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0870858 0.0381901 0.001" pos="0.00252612 -0.67377 0.918303" quat="0.45138 0.0604688 0.0478094 0.888996" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0811387 0.0284063 0.001" pos="0.157772 -0.944714 0.856377" quat="0.885494 0.101676 0.177904 -0.417028" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.12396 0.0395192 0.001" pos="0.256046 -0.425177 0.81487" quat="0.838736 -0.0529175 -0.244517 -0.483667" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0675903 0.0250495 0.001" pos="0.227677 -0.902188 0.66985" quat="0.713474 0.217908 0.203394 -0.634115" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.123044 0.0448116 0.001" pos="0.185476 -0.987225 0.853813" quat="0.886709 -0.0766082 0.258811 -0.375361" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.074757 0.0266506 0.001" pos="0.213909 -0.360817 0.956549" quat="0.221297 0.520145 -0.0366141 0.824097" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0463751 0.015 0.001" pos="0.0102936 -0.725659 0.91215" quat="0.164752 0.214853 0.646766 0.713014" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0846218 0.0262863 0.001" pos="0.303582 -0.892831 0.655796" quat="0.882236 0.00122586 0.428477 -0.195106" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0711332 0.0235824 0.001" pos="0.114174 -0.851696 0.984941" quat="0.699338 0.259809 -0.463888 0.477739" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0718114 0.0234729 0.001" pos="0.0383941 -0.946089 0.915405" quat="0.340431 0.00204903 -0.0928712 -0.935669" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0892045 0.0337011 0.001" pos="-0.104088 -0.442801 0.715081" quat="0.929519 -0.100447 -0.354116 -0.0224982" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0715473 0.0314556 0.001" pos="0.285522 -0.341133 0.772889" quat="0.835761 -0.49564 0.220081 0.086076" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.106591 0.0353549 0.001" pos="0.265529 -0.280276 0.826985" quat="0.781518 -0.41501 -0.251338 0.392206" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0523406 0.0201705 0.001" pos="0.252517 -0.355444 0.793429" quat="0.722948 -0.645383 -0.000619123 0.246631" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.120873 0.0461873 0.001" pos="0.0985219 -1.0035 0.840956" quat="0.652317 0.247445 0.0542863 -0.714357" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0430248 0.015 0.001" pos="0.157906 -0.896156 0.894531" quat="0.986132 -0.0891729 0.0486226 -0.131253" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0884999 0.0351279 0.001" pos="0.071139 -0.386798 0.910136" quat="0.0490259 -0.164947 -0.168937 -0.970489" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.09544 0.0392179 0.001" pos="-0.199934 -0.349415 0.673479" quat="0.74081 0.00424886 -0.179008 0.64741" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0802934 0.0342823 0.001" pos="0.246683 -0.482179 0.89827" quat="0.694465 -0.177199 0.00571205 -0.697342" material="leaf"/>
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
    <body name="avocado" pos="0.0489977 -0.377014 0.566621" quat="0.999109 0.00141855 -0.0421914 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018237 0.018237 0.0266076" pos="0 0 -0.00494505" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145664 0.0145664 0.0250495" pos="0 0 0.00650308" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0295526 -0.00199137 0.000713154 0.0626632" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00199137 0.000713154 0.0626632 -0.0079655 0.00285261 0.0957738" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0079655 0.00285261 0.0957738 -0.0179224 0.00641838 0.128884" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.012869 -0.041316 0.60912" xyaxes="-0.994259 -0.107005 0 0.0133637 -0.124172 0.992171" fovy="69.4"/>
  </worldbody>
</mujoco>
