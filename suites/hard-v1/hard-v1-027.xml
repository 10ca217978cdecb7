<mujoco model="hard-v1-027">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.355506" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.355506 -0.0431045 -0.570534 0.578121" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0431045 -0.570534 0.578121 -0.161949 -0.583366 0.691871" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.161949 -0.583366 0.691871 -0.257324 -0.547016 0.757338" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.161949 -0.583366 0.691871 -0.237784 -0.622013 0.751354" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.161949 -0.583366 0.691871 -0.185198 -0.58758 0.791603" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0431045 -0.570534 0.578121 -0.0337206 -0.533086 0.758293" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0337206 -0.533086 0.758293 -0.0710622 -0.461418 0.868312" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0337206 -0.533086 0.758293 -0.0360509 -0.570815 0.875199" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.355506 0.0738676 -0.559536 0.584673" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0738676 -0.559536 0.584673 0.145963 -0.504308 0.742548" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.145963 -0.504308 0.742548 0.156678 -0.430389 0.84807" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.145963 -0.504308 0.742548 0.246421 -0.465515 0.812061" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.145963 -0.504308 0.742548 0.242184 -0.4783 0.833226" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0738676 -0.559536 0.584673 0.0655522 -0.594479 0.772498" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0655522 -0.594479 0.772498 0.122339 -0.628604 0.907939" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0655522 -0.594479 0.772498 0.131377 -0.630397 0.896116" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0655522 -0.594479 0.772498 0.0469012 -0.572561 0.909033" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0738676 -0.559536 0.584673 0.124985 -0.632061 0.710993" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.124985 -0.632061 0.710993 0.131146 -0.65198 0.807921" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.124985 -0.632061 0.710993 0.193179 -0.694243 0.788927" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.124985 -0.632061 0.710993 0.162642 -0.635695 0.799809" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.355506 -0.0135906 -0.463415 0.543186" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0135906 -0.463415 0.543186 -0.0852912 -0.39736 0.638094" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0852912 -0.39736 0.638094 -0.130888 -0.316661 0.672513" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0852912 -0.39736 0.638094 -0.101037 -0.323767 0.673136" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0135906 -0.463415 0.543186 -0.0144789 -0.379481 0.633615" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0144789 -0.379481 0.633615 -0.0242154 -0.356066 0.705643" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0144789 -0.379481 0.633615 0.0161625 -0.322195 0.673414" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0144789 -0.379481 0.633615 0.0156507 -0.309287 0.686401" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0135906 -0.463415 0.543186 -0.0281041 -0.370493 0.638536" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0281041 -0.370493 0.638536 -0.0633676 -0.323093 0.705885" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0281041 -0.370493 0.638536 0.00106625 -0.317147 0.716014" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.00588941 -0.35947 0.648664 -0.0182049 -0.345684 0.637362" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0486317 0.0170889 0.001" pos="-0.122155 -0.488843 0.894511" quat="0.294174 -0.109496 -0.375162 -0.872196" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0531197 0.0206453 0.001" pos="0.00126474 -0.35581 0.770389" quat="0.667341 -0.254382 -0.418376 -0.561167" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.121357 0.0466059 0.001" pos="0.181919 -0.741735 0.871148" quat="0.82587 0.248674 -0.0613501 -0.502331" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.105052 0.0458792 0.001" pos="0.157352 -0.544896 0.93666" quat="0.905877 -0.362481 -0.212701 0.0524676" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0658816 0.0273596 0.001" pos="0.239698 -0.645424 0.830577" quat="0.882187 0.156051 -0.245877 0.370052" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0542412 0.0235116 0.001" pos="-0.252796 -0.602573 0.791823" quat="0.108723 -0.00663772 0.0460303 -0.992984" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.119885 0.0362378 0.001" pos="0.0538668 -0.430346 0.870484" quat="0.949719 -0.0295957 -0.20278 0.236724" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0516586 0.0186659 0.001" pos="0.176639 -0.384655 0.806826" quat="0.804395 -0.129766 0.119627 0.567273" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0481558 0.0201339 0.001" pos="-0.0854163 -0.27757 0.633006" quat="0.625526 -0.482066 0.0359533 0.612403" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0421222 0.015 0.001" pos="0.0517366 -0.350943 0.696373" quat="0.936229 -0.0959601 -0.302286 -0.151296" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0996945 0.03698 0.001" pos="0.136598 -0.785084 0.775386" quat="0.567535 -0.115409 0.103183 -0.808664" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0491902 0.0167298 0.001" pos="-0.244434 -0.572611 0.805848" quat="0.509477 -0.443714 -0.391584 -0.62467" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0552495 0.0180812 0.001" pos="-0.0589376 -0.394224 0.851792" quat="0.722807 -0.25268 -0.0611545 0.640284" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0613854 0.0198994 0.001" pos="0.193119 -0.76741 0.766988" quat="0.666214 0.236142 -0.034875 -0.706526" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.114335 0.0404001 0.001" pos="0.23253 -0.677572 0.868876" quat="0.92877 0.28844 0.040504 -0.229232" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0733197 0.0225649 0.001" pos="0.257183 -0.3913 0.835747" quat="0.747578 -0.161357 -0.15411 0.625572" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.110399 0.0458552 0.001" pos="0.0840096 -0.385463 0.755448" quat="0.886727 -0.373547 -0.188821 -0.196275" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0920721 0.0409125 0.001" pos="0.0565236 -0.410527 0.852821" quat="0.168754 0.117345 -0.0316282 0.978137" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0930686 0.0396752 0.001" pos="-0.103101 -0.655554 0.87365" quat="0.426816 0.0872204 -0.164064 -0.885044" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0523582 0.0223467 0.001" pos="-0.0876956 -0.302566 0.622264" quat="0.794261 0.126121 0.377302 0.459224" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.120914 0.05 0.001" pos="-0.0515579 -0.209986 0.685438" quat="0.807079 -0.362169 -0.245518 0.396458" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.105196 0.036973 0.001" pos="0.0301106 -0.259904 0.717285" quat="0.888845 -0.203884 -0.250842 0.324751" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0814091 0.0287733 0.001" pos="0.0418018 -0.270781 0.600971" quat="0.818246 -0.0418196 0.376249 0.432622" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0966665 0.0308245 0.001" pos="0.244034 -0.48807 0.917953" quat="0.639786 -0.323869 -0.553816 -0.423167" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.114007 0.0410685 0.001" pos="-0.19887 -0.281788 0.60946" quat="0.214864 -0.249585 -0.0729453 0.941392" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0484903 0.0162183 0.001" pos="0.21165 -0.399212 0.841974" quat="0.964749 0.0465893 0.0619128 0.251507" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0896172 0.0297482 0.001" pos="0.0543567 -0.562888 0.91582" quat="0.436066 0.309932 -0.326813 0.779091" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0740483 0.0236407 0.001" pos="0.0701218 -0.632025 0.958861" quat="0.267169 -0.308921 -0.568816 -0.713888" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0493453 0.0208068 0.001" pos="0.108828 -0.690835 0.917163" quat="0.497766 -0.383717 0.379427 -0.678989" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.100011 0.0443341 0.001" pos="0.217404 -0.659083 0.857964" quat="0.969607 -0.148734 0.126258 -0.147646" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0471717 0.0179092 0.001" pos="-0.206828 -0.532723 0.766865" quat="0.505576 0.058236 -0.0765822 0.857401" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.121226 0.0424529 0.001" pos="0.307542 -0.626588 0.818953" quat="0.947824 0.146231 -0.07409 0.273416" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108138 0.0329081 0.001" pos="-0.0143059 -0.480723 0.851915" quat="0.394396 -0.249486 -0.49899 0.730217" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0973073 0.0374629 0.001" pos="0.224039 -0.658151 0.876992" quat="0.897448 0.404957 0.03171 -0.172021" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.059767 0.0190869 0.001" pos="0.000790477 -0.262992 0.633689" quat="0.622354 -0.165371 0.19374 0.74013" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0749829 0.027832 0.001" pos="-0.0914153 -0.635371 0.855071" quat="0.434366 -0.0400451 0.0992473 -0.894356" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0954135 0.0391623 0.001" pos="-0.0187712 -0.475866 0.920655" quat="0.746854 0.137565 -0.269618 0.592107" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0609874 0.0206718 0.001" pos="-0.0705061 -0.27526 0.626965" quat="0.626109 -0.546503 -0.0355541 0.55503" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0975612 0.0305289 0.001" pos="-0.182103 -0.644148 0.831185" quat="0.769079 -0.157506 -0.528602 -0.322939" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117324 0.0481987 0.001" pos="0.135938 -0.331765 0.667286" quat="0.986755 -0.160843 -0.00980459 0.0186575" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0925656 0.0282107 0.001" pos="0.120234 -0.334104 0.67293" quat="0.998735 0.0386946 -0.0185394 -0.0262358" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.117954 0.0437604 0.001" pos="0.112001 -0.520755 0.985001" quat="0.622824 0.270576 -0.153447 0.717867" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0898016 0.0349255 0.001" pos="-0.252644 -0.691251 0.681151" quat="0.332414 0.439334 -0.311861 -0.7741" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.11053 0.042175 0.001" pos="0.051226 -0.63799 0.80378" quat="0.909095 -0.123207 0.0355255 -0.396364" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11186 0.0485515 0.001" pos="0.0457653 -0.640549 0.989181" quat="0.0180882 -0.402799 0.0583238 -0.913249" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0701229 0.0294233 0.001" pos="-0.0762148 -0.629887 0.823898" quat="0.506259 -0.0469737 0.12161 -0.852471" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0532934 0.020554 0.001" pos="-0.018924 -0.566249 0.902715" quat="0.0386892 0.0647705 0.389824 0.917793" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0987633 0.0353755 0.001" pos="0.271689 -0.372081 0.814606" quat="0.767286 -0.249673 -0.108553 0.580648" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107969 0.0358764 0.001" pos="0.0424073 -0.418855 0.877533" quat="0.11446 0.168014 -0.13653 0.969551" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.06591 0.0198098 0.001" pos="0.08755 -0.5042 0.923892" quat="0.84153 -0.207425 -0.219517 0.447901" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.101528 0.0416537 0.001" pos="-0.233356 -0.488907 0.852037" quat="0.629409 0.430821 -0.264675 0.590072" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0738994 0.0256355 0.001" pos="-0.112555 -0.534417 0.88761" quat="0.191549 0.175177 -0.0979478 0.960744" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0616843 0.0208909 0.001" pos="0.28188 -0.443495 0.752034" quat="0.912103 -0.0902545 0.323211 0.235493" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0453174 0.0185404 0.001" pos="0.131879 -0.653335 0.809059" quat="0.871136 -0.246078 0.246528 -0.34611" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0568716 0.0196743 0.001" pos="-0.111929 -0.293102 0.732393" quat="0.755063 0.179134 -0.486024 0.40196" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0745929 0.0321552 0.001" pos="-0.0130618 -0.527824 0.840499" quat="0.321861 -0.085631 -0.288521 0.89768" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0631607 0.0247244 0.001" pos="0.27409 -0.463963 0.740999" quat="0.80719 0.475611 0.337677 -0.090617" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0420459 0.015 0.001" pos="0.21889 -0.632544 0.790836" quat="0.980622 0.177158 0.0825871 0.013243" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0567892 0.0195068 0.001" pos="-0.0961344 -0.281358 0.661372" quat="0.399329 -0.254004 -0.0125499 0.88083" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0866332 0.034234 0.001" pos="0.0875552 -0.539729 0.907269" quat="0.606459 0.257511 -0.253239 0.708354" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.108931 0.0351356 0.001" pos="0.0338942 -0.606654 0.99017" quat="0.116628 0.368092 -0.0607252 0.920445" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.097824 0.0312244 0.001" pos="0.15353 -0.52536 0.915856" quat="0.78057 0.301116 -0.0224555 0.547298" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0765681 0.0312264 0.001" pos="-0.143717 -0.297309 0.602886" quat="0.435788 -0.217697 0.323618 0.811152" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0870164 0.0365564 0.001" pos="-0.0409775 -0.522775 0.908607" quat="0.257162 0.0053983 -0.0607509 0.964442" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0802839 0.0346695 0.001" pos="0.254955 -0.553589 0.885188" quat="0.732908 0.245693 -0.528771 -0.350546" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0599402 0.0221171 0.001" pos="0.0741693 -0.636813 0.928289" quat="0.817662 -0.0094876 -0.27004 -0.508347" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0743381 0.0317936 0.001" pos="0.077056 -0.410698 0.815241" quat="0.258916 -0.0978773 -0.456043 0.845818" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0524877 0.0208892 0.001" pos="0.0831719 -0.549363 0.843292" quat="0.706331 0.111822 -0.328107 0.617202" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0575783 0.0177611 0.001" pos="0.00213363 -0.28844 0.705908" quat="0.772829 0.290271 0.196356 0.529077" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0826675 0.0353375 0.001" pos="-0.0724034 -0.252141 0.613229" quat="0.733033 -0.330531 0.160244 0.57248" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0962191 0.038822 0.001" pos="-0.00122073 -0.378259 0.864877" quat="0.835206 0.321807 0.136704 0.424481" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106955 0.0369902 0.001" pos="0.317938 -0.428779 0.725679" quat="0.905547 -0.16245 0.306673 0.244022" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0571619 0.0250549 0.001" pos="0.105907 -0.379484 0.841883" quat="0.384406 -0.0210232 0.0611671 0.920896" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0981527 0.0428718 0.001" pos="0.26625 -0.674647 0.780117" quat="0.981498 0.00707098 0.0740132 -0.17645" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0441147 0.015 0.001" pos="0.103421 -0.571957 0.916865" quat="0.960012 0.197988 -0.186966 0.0649689" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0615752 0.0222272 0.001" pos="-0.0449364 -0.285698 0.648793" quat="0.894103 0.216577 0.208443 0.332004" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0584324 0.0211877 0.001" pos="-0.273386 -0.654155 0.69956" quat="0.368918 0.232405 0.272069 -0.857826" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0825166 0.0252482 0.001" pos="0.0730608 -0.625807 0.825074" quat="0.0468511 0.349922 -0.00353759 0.9356" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.121126 0.040932 0.001" pos="-0.0475405 -0.196752 0.664262" quat="0.728406 -0.122446 0.0641361 0.671058" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0810745 0.0340136 0.001" pos="-0.0416119 -0.567688 0.870682" quat="0.0640948 0.0446969 0.0120199 0.99687" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0696484 0.0282705 0.001" pos="0.0178482 -0.617271 0.814967" quat="0.870368 -0.231533 0.104687 -0.421773" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0482702 0.0172547 0.001" pos="-0.262872 -0.565368 0.817634" quat="0.568809 -0.36416 -0.478387 -0.561239" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0458028 0.0161021 0.001" pos="0.0896975 -0.643015 0.938549" quat="0.165498 -0.360371 -0.129447 -0.908838" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0425919 0.015 0.001" pos="0.069995 -0.312448 0.655417" quat="0.890401 -0.417787 0.107271 0.145369" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0991577 0.0359857 0.001" pos="0.0181072 -0.481991 0.923958" quat="0.923198 -0.0331136 -0.381381 -0.0340271" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114421 0.0363034 0.001" pos="-0.0462773 -0.200669 0.652981" quat="0.483011 0.165681 0.505805 0.695278" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0534916 0.0189331 0.001" pos="-0.0135664 -0.252089 0.700378" quat="0.623324 0.0681661 0.263293 0.733142" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106182 0.0355189 0.001" pos="0.335836 -0.524405 0.778545" quat="0.957318 0.107764 0.171441 -0.206243" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0625168 0.0198201 0.001" pos="-0.255682 -0.623757 0.740549" quat="0.39663 -0.166763 0.0875175 -0.898452" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0698065 0.0214718 0.001" pos="0.0578173 -0.660514 0.912284" quat="0.232644 -0.344885 0.0722789 -0.90648" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.068034 0.0292324 0.001" pos="-0.226379 -0.659251 0.799478" quat="0.474078 -0.165148 0.193608 -0.842907" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0706187 0.02388 0.001" pos="-0.197805 -0.295824 0.623335" quat="0.221841 -0.24495 0.310439 0.891299" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.1245 0.047552 0.001" pos="0.221393 -0.817342 0.729676" quat="0.770965 0.0820897 0.212121 -0.594877" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0907564 0.0346093 0.001" pos="-0.207761 -0.676086 0.835855" quat="0.652 -0.457089 -0.230001 -0.559522" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.116239 0.040849 0.001" pos="-0.144101 -0.397574 0.730835" quat="0.193431 -0.0435236 -0.451327 -0.870054" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0479132 0.0168324 0.001" pos="0.216579 -0.424395 0.814813" quat="0.702364 0.202678 0.0845559 0.677094" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0648295 0.0280145 0.001" pos="-0.18151 -0.665237 0.809729" quat="0.723251 -0.0025218 -0.154625 -0.673047" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0640815 0.0279092 0.001" pos="0.104756 -0.690993 0.831918" quat="0.708857 0.199772 -0.17012 -0.65473" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0438816 0.0189428 0.001" pos="-0.285333 -0.587315 0.749909" quat="0.310113 -0.00760128 0.0162688 0.95053" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0566299 0.0170873 0.001" pos="-0.0333958 -0.257372 0.691891" quat="0.389919 0.0748497 0.0772877 0.914542" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0582672 0.0190884 0.001" pos="-0.248351 -0.553283 0.825674" quat="0.38601 -0.603607 -0.346568 -0.60543" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0409996 0.0164522 0.001" pos="-0.0212791 -0.302015 0.703889" quat="0.28352 0.345913 -0.0262638 0.894019" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.101538 0.0311054 0.001" pos="0.0527198 -0.667527 0.812134" quat="0.202044 -0.312399 -0.123799 -0.919923" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0661756 0.0263447 0.001" pos="0.0862174 -0.430844 0.888376" quat="0.0548168 -0.250984 -0.195529 -0.946452" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.13269 -0.315075 0.3" quat="0.959205 0 0 -0.28271" material="board"/>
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
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0226903 -0.355075 0.562461" quat="0.998738 0.0100987 -0.0492029 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205476 0.0205476 0.0242599" pos="0 0 -0.00154414" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0189685 0.0189685 0.0237734" pos="0 0 0.00203065" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.023804 0.00131287 0.00121054 0.0405003" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00131287 0.00121054 0.0405003 0.00525148 0.00484217 0.0571967" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00525148 0.00484217 0.0571967 0.0118158 0.0108949 0.073893" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0406483 -0.0926008 0.558935" xyaxes="-0.997668 -0.0682586 0 -0.000914718 0.0133695 0.99991" fovy="69.4"/>
  </worldbody>
</mujoco>
