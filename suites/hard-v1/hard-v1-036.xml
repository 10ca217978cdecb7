<mujoco model="hard-v1-036">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.249106" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.249106 0.151061 -0.611875 0.490391" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.151061 -0.611875 0.490391 0.203024 -0.774836 0.636638" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.203024 -0.774836 0.636638 0.253491 -0.847224 0.662298" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.203024 -0.774836 0.636638 0.281782 -0.831649 0.683419" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.203024 -0.774836 0.636638 0.186718 -0.842584 0.718513" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.151061 -0.611875 0.490391 0.186635 -0.670944 0.67465" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.186635 -0.670944 0.67465 0.166079 -0.686407 0.814181" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.186635 -0.670944 0.67465 0.175169 -0.677476 0.813256" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.249106 0.0281666 -0.421861 0.40607" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0281666 -0.421861 0.40607 -0.0142648 -0.318609 0.473028" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0142648 -0.318609 0.473028 -0.0574602 -0.226811 0.496213" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0142648 -0.318609 0.473028 -0.0642623 -0.242771 0.474681" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0281666 -0.421861 0.40607 0.0237034 -0.31563 0.451709" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0237034 -0.31563 0.451709 0.0506726 -0.258236 0.512007" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0237034 -0.31563 0.451709 -0.00025571 -0.238937 0.452166" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0237034 -0.31563 0.451709 0.0623362 -0.246454 0.46265" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.249106 -0.119837 -0.613863 0.472974" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.119837 -0.613863 0.472974 -0.207635 -0.633232 0.654095" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.207635 -0.633232 0.654095 -0.289089 -0.678212 0.735339" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.207635 -0.633232 0.654095 -0.220371 -0.618949 0.77585" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.119837 -0.613863 0.472974 -0.125891 -0.737618 0.65408" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.125891 -0.737618 0.65408 -0.114463 -0.762276 0.794014" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.125891 -0.737618 0.65408 -0.19879 -0.818021 0.741923" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.125891 -0.737618 0.65408 -0.103983 -0.837877 0.751643" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.003" fromto="-0.207635 -0.633232 0.654095 -0.000628517 -0.379082 0.614334" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120019 0.0490977 0.001" pos="0.273722 -0.622534 0.85376" quat="0.938608 0.0856511 -0.206676 0.262609" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0553929 0.019131 0.001" pos="0.271115 -0.867281 0.743183" quat="0.606654 0.237072 -0.748475 -0.124711" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.109305 0.032901 0.001" pos="-0.188578 -0.741346 0.821151" quat="0.409956 0.505103 -0.233391 0.722728" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114395 0.0393982 0.001" pos="0.00884521 -0.223475 0.576478" quat="0.752657 0.235348 -0.349727 0.505776" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.076268 0.0296025 0.001" pos="-0.196171 -0.707697 0.75469" quat="0.764347 -0.126278 -0.152291 -0.613706" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.084881 0.034395 0.001" pos="0.245375 -0.607422 0.79034" quat="0.899189 0.139296 -0.127185 0.394815" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0637584 0.0255871 0.001" pos="0.222117 -0.738065 0.789456" quat="0.771162 -0.42468 0.0915524 -0.465376" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0649679 0.0244458 0.001" pos="-0.0689731 -0.701741 0.81422" quat="0.885438 -0.0648303 -0.224319 0.401843" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111662 0.0341732 0.001" pos="0.062842 -0.867331 0.722642" quat="0.0909331 -0.0467659 0.281655 -0.954052" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.099671 0.0376612 0.001" pos="0.0751703 -0.624515 0.790452" quat="0.227117 0.154057 0.241319 0.930833" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0599961 0.0238264 0.001" pos="-0.16844 -0.844005 0.780365" quat="0.0833484 -0.279341 0.103545 -0.950947" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0500869 0.0191767 0.001" pos="-0.251988 -0.673799 0.771123" quat="0.460549 -0.160955 -0.0126889 -0.872827" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0620928 0.0212958 0.001" pos="0.264953 -0.868993 0.733355" quat="0.447253 -0.621099 -0.189182 -0.615151" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0492402 0.0198005 0.001" pos="0.0483698 -0.267788 0.399163" quat="0.778043 -0.0702745 0.524858 0.337985" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0499402 0.0212781 0.001" pos="0.154546 -0.617761 0.800456" quat="0.51277 0.243723 0.133182 0.81236" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0944732 0.0368202 0.001" pos="0.0104131 -0.298256 0.594898" quat="0.365638 -0.47217 -0.353168 -0.720165" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0690909 0.0277773 0.001" pos="0.205172 -0.907645 0.656885" quat="0.475636 -0.215606 0.355002 -0.775408" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0757829 0.0326098 0.001" pos="0.203114 -0.78218 0.77359" quat="0.651883 0.369435 -0.380521 0.542006" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0940981 0.0404659 0.001" pos="0.104176 -0.806836 0.777829" quat="0.240675 0.247066 -0.261186 0.901563" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0553412 0.0192953 0.001" pos="0.0126435 -0.206358 0.491676" quat="0.498195 -0.102917 -0.0183713 0.860739" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.104085 0.0413369 0.001" pos="-0.00489806 -0.166226 0.423444" quat="0.727084 -0.402672 -0.0146321 0.555869" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.107713 0.0482617 0.001" pos="0.164949 -0.233814 0.396549" quat="0.947836 0.140383 0.285929 0.0119851" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0712859 0.0225104 0.001" pos="0.103171 -0.729637 0.765459" quat="0.236828 0.183904 -0.65345 -0.69505" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.101123 0.038707 0.001" pos="-0.204339 -0.888732 0.777172" quat="0.25807 -0.0527153 -0.261998 -0.928428" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0884209 0.0267795 0.001" pos="-0.131867 -0.574508 0.803067" quat="0.962476 0.00399285 -0.150745 0.225609" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0594335 0.0264198 0.001" pos="0.184762 -0.605261 0.802083" quat="0.72782 -0.126546 -0.311446 0.597717" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0892578 0.0399223 0.001" pos="-0.017685 -0.229808 0.358" quat="0.297029 -0.53548 0.105122 0.783572" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0665566 0.0221785 0.001" pos="-0.0037543 -0.172904 0.496648" quat="0.874601 0.173686 0.0649476 0.447982" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.117193 0.0460372 0.001" pos="-0.0968568 -0.592426 0.800603" quat="0.978536 0.0482105 -0.161299 0.118851" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0946366 0.0299676 0.001" pos="0.126701 -0.582831 0.807993" quat="0.475473 0.201706 0.101032 0.850313" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0846042 0.0311286 0.001" pos="-0.101442 -0.252585 0.416349" quat="0.178129 -0.3493 0.0745797 0.916896" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0580226 0.024069 0.001" pos="0.24188 -0.661054 0.837999" quat="0.951734 0.225798 -0.141994 0.151839" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.112184 0.0360239 0.001" pos="0.0963095 -0.923031 0.679394" quat="0.34344 0.163165 0.00839861 -0.924854" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0828211 0.0370026 0.001" pos="0.0790891 -0.679437 0.82221" quat="0.00444178 -0.0788728 0.0903388 -0.992773" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.069231 0.0222114 0.001" pos="-0.0435511 -0.722759 0.814051" quat="0.853935 -0.439287 -0.234661 0.150851" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0811793 0.0296731 0.001" pos="0.0815881 -0.222702 0.428761" quat="0.852637 0.124613 0.347151 0.370092" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114525 0.0407935 0.001" pos="-0.00985196 -0.125491 0.466827" quat="0.836882 -0.0983202 -0.0269575 0.537806" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0689119 0.0242997 0.001" pos="-0.0231338 -0.180546 0.442691" quat="0.787514 -0.198956 0.240158 0.531566" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0413054 0.015 0.001" pos="-0.0761143 -0.200708 0.449943" quat="0.452359 -0.360167 0.306213 0.756231" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0718993 0.0238748 0.001" pos="-0.13975 -0.626093 0.80705" quat="0.882384 0.430015 -0.185778 0.0444111" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0655913 0.0263132 0.001" pos="-0.160444 -0.661951 0.808321" quat="0.923106 -0.140269 -0.170387 -0.314911" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.068097 0.0280424 0.001" pos="-0.0314182 -0.173282 0.443096" quat="0.736794 -0.393396 -0.0350646 0.548767" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0940819 0.0326372 0.001" pos="-0.119613 -0.282783 0.404124" quat="0.0162759 -0.339242 0.000302718 0.940558" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0405157 0.0152004 0.001" pos="-0.224619 -0.792369 0.691256" quat="0.0664192 0.164379 0.210829 -0.961311" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0425662 0.0154765 0.001" pos="0.0136331 -0.264337 0.550053" quat="0.144776 0.438798 -0.232347 0.855869" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.115071 0.04466 0.001" pos="0.0166161 -0.136985 0.542159" quat="0.875364 -0.0529262 -0.236673 0.418238" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0562952 0.0174704 0.001" pos="0.262901 -0.889953 0.718536" quat="0.409704 -0.455023 0.228793 -0.756803" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0669319 0.0276043 0.001" pos="-0.0121357 -0.214669 0.500213" quat="0.393712 0.102596 0.140706 0.902589" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0807488 0.0296649 0.001" pos="0.0922655 -0.852924 0.730329" quat="0.0503381 -0.0650706 0.0602128 -0.99479" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.108354 0.040318 0.001" pos="-0.0726746 -0.186043 0.365468" quat="0.552598 -0.400671 0.327307 0.653428" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0921655 0.0290281 0.001" pos="0.15021 -0.245349 0.484607" quat="0.95322 0.271475 0.112332 0.0710931" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0595384 0.0251748 0.001" pos="0.235875 -0.665849 0.815481" quat="0.967686 0.0446905 -0.211911 0.129149" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10524 0.0356284 0.001" pos="-0.301636 -0.614821 0.836677" quat="0.439915 0.503954 -0.117931 0.733892" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0883439 0.0317564 0.001" pos="0.00974423 -0.156702 0.495882" quat="0.837155 -0.306689 -0.17111 0.419326" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.07744 0.0258414 0.001" pos="-0.141029 -0.242621 0.423183" quat="0.0209289 -0.290411 0.0659843 0.954395" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0486858 0.0208941 0.001" pos="-0.0237358 -0.207733 0.479249" quat="0.835223 -0.019518 -0.0604621 0.546229" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0672126 0.0216832 0.001" pos="-0.146234 -0.592137 0.790407" quat="0.960128 0.149036 -0.129505 0.197918" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114951 0.05 0.001" pos="0.232206 -0.934586 0.723298" quat="0.603823 -0.106892 -0.183802 -0.768237" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117011 0.0371808 0.001" pos="0.00376678 -0.183295 0.37731" quat="0.591152 -0.032648 0.476209 0.650153" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102608 0.0309003 0.001" pos="-0.319489 -0.561649 0.768542" quat="0.168765 0.205499 0.627645 0.731676" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0952214 0.0341618 0.001" pos="-0.293143 -0.781227 0.707225" quat="0.62462 0.229584 -0.12799 -0.735364" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0542621 0.0180335 0.001" pos="-0.184556 -0.88442 0.728292" quat="0.643168 0.434843 -0.240802 -0.582461" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0655416 0.028256 0.001" pos="0.202333 -0.891462 0.634662" quat="0.508453 0.206853 -0.118118 -0.827487" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.11405 0.0345958 0.001" pos="-0.0110138 -0.872165 0.67701" quat="0.878184 -0.345398 0.257404 -0.207932" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0777916 0.0238479 0.001" pos="-0.254224 -0.696179 0.818002" quat="0.808489 -0.153177 -0.521404 -0.225875" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.121043 0.0499813 0.001" pos="-0.15335 -0.946069 0.735102" quat="0.815026 0.0523532 -0.00630789 -0.577021" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0930849 0.0393545 0.001" pos="0.0223196 -0.166018 0.468726" quat="0.616136 0.0512437 0.335414 0.710808" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0449003 0.0181647 0.001" pos="-0.197107 -0.670503 0.788798" quat="0.81621 -0.135689 -0.154869 -0.539819" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.122933 0.05 0.001" pos="-0.184953 -0.270171 0.480561" quat="0.00770331 -0.0227153 -0.0997693 -0.994721" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0695265 0.0256998 0.001" pos="-0.24928 -0.673314 0.801242" quat="0.781228 0.193742 -0.581303 0.119305" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.100842 0.0348388 0.001" pos="0.205893 -0.947807 0.635171" quat="0.45816 0.303675 -0.275562 -0.788629" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0814611 0.0248037 0.001" pos="0.360151 -0.830741 0.627185" quat="0.936275 -0.172074 0.300259 0.0602069" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0646823 0.0264412 0.001" pos="0.178033 -0.753722 0.719246" quat="0.690363 -0.0358901 -0.0545383 -0.720511" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0699936 0.0218148 0.001" pos="-0.11112 -0.912235 0.711099" quat="0.600346 0.312407 0.0142656 -0.736059" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.105791 0.0321644 0.001" pos="0.151134 -0.307564 0.529664" quat="0.906445 0.368256 -0.201529 -0.0461635" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0543344 0.0172937 0.001" pos="0.0868851 -0.313245 0.521408" quat="0.905246 -0.205823 -0.264114 -0.261552" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0717231 0.0306334 0.001" pos="0.191856 -0.902624 0.660009" quat="0.676399 -0.213424 0.467898 -0.527263" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0717272 0.0305043 0.001" pos="-0.137691 -0.225176 0.522936" quat="-0.0198085 0.163672 0.304487 0.93814" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0670583 0.0216617 0.001" pos="0.139304 -0.241449 0.490659" quat="0.965992 -0.189313 -0.176101 -0.00294085" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0627087 0.0276556 0.001" pos="-0.133144 -0.22244 0.513286" quat="0.0171125 0.11285 0.0993455 0.988485" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0607605 0.0232621 0.001" pos="-0.072901 -0.860659 0.685108" quat="0.837605 0.224918 0.146402 -0.475811" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105479 0.0372002 0.001" pos="0.0646376 -0.15214 0.492752" quat="0.854012 0.172441 -0.100448 0.480455" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0707993 0.030793 0.001" pos="-0.3064 -0.728687 0.6717" quat="0.347366 0.370441 -0.224757 -0.831622" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0789806 0.0311066 0.001" pos="-0.0857558 -0.845859 0.769734" quat="0.749426 -0.321684 0.202612 -0.54206" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0740812 0.0232554 0.001" pos="-0.284649 -0.738746 0.671541" quat="0.584823 -0.0143504 0.319004 -0.745663" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105858 0.0330807 0.001" pos="-0.038149 -0.669799 0.759823" quat="0.837761 -0.372155 -0.305497 0.257545" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0579024 0.0238944 0.001" pos="-0.351548 -0.641132 0.729118" quat="0.265968 -0.0297635 0.0527467 0.962078" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0780692 0.0321805 0.001" pos="-0.0485513 -0.185626 0.419048" quat="0.677723 -0.216107 0.392668 0.582926" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0665213 0.0298221 0.001" pos="-0.28621 -0.581042 0.748096" quat="0.264214 -0.0629236 -0.377802 0.885154" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0502503 0.0203225 0.001" pos="-0.135898 -0.820436 0.779561" quat="0.58784 -0.0576339 -0.00590266 -0.8069" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.104526 0.0359094 0.001" pos="-0.151791 -0.659919 0.83764" quat="0.58749 -0.043632 -0.428166 0.685292" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0750173 0.0251104 0.001" pos="-0.133904 -0.226152 0.524918" quat="0.248122 0.197627 -0.470403 0.823468" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0631297 0.0208002 0.001" pos="0.154248 -0.613912 0.840804" quat="0.648327 -0.0629311 -0.329154 0.683645" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.091873 0.0378212 0.001" pos="0.0896332 -0.340806 0.550137" quat="0.847685 0.221774 -0.467013 -0.118935" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0620779 0.0263636 0.001" pos="-0.342708 -0.677799 0.684494" quat="0.0987093 0.23643 0.203716 -0.944911" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0831144 0.0364204 0.001" pos="0.0188313 -0.193172 0.513318" quat="0.565882 0.147659 -0.290581 0.757322" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0762596 0.0249941 0.001" pos="-0.181833 -0.797326 0.824372" quat="0.636544 0.394876 -0.500781 0.433708" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103803 0.0462006 0.001" pos="0.120632 -0.780296 0.821009" quat="0.510367 0.0781776 -0.279961 -0.809343" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0649307 0.0276375 0.001" pos="0.126075 -0.269549 0.506411" quat="0.995328 0.0920488 -0.027456 -0.00981183" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0947197 0.0340334 0.001" pos="-0.191411 -0.921415 0.706437" quat="0.713669 -0.15194 0.349647 -0.587654" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.050066 0.0185041 0.001" pos="-0.260021 -0.821046 0.720124" quat="0.0695417 0.156952 0.271511 -0.947001" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0677457 0.0278705 0.001" pos="-0.261136 -0.850657 0.698395" quat="0.280877 0.210651 0.262329 -0.898842" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.114838 0.0345447 0.001" pos="-0.242023 -0.77652 0.805895" quat="0.682247 -0.464529 -0.0139618 -0.564409" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0554186 0.0213359 0.001" pos="0.106391 -0.667808 0.824871" quat="0.0596088 0.089979 0.108219 0.988251" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0430593 0.0155002 0.001" pos="0.0119303 -0.248486 0.554136" quat="0.0934525 0.397017 -0.00341754 0.913035" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0556835 0.024617 0.001" pos="0.213248 -0.734598 0.792378" quat="0.863189 0.0427869 -0.166647 -0.474661" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0489435 0.0197411 0.001" pos="0.314334 -0.787296 0.660051" quat="0.973051 -0.0671395 0.0528757 0.214167" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105538 0.0431345 0.001" pos="0.352612 -0.836488 0.730042" quat="0.884479 -0.358966 -0.290322 -0.067478" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.105872 0.0405179 0.001" pos="-0.121041 -0.204243 0.403067" quat="0.0856782 -0.442791 -0.203901 0.868919" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0673805 0.029064 0.001" pos="-0.364382 -0.658625 0.708247" quat="0.156852 -0.135711 0.224486 0.952148" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.108086 0.0422591 0.001" pos="-0.316503 -0.781184 0.681817" quat="0.469421 0.352964 -0.21616 -0.779958" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0671632 0.0301918 0.001" pos="0.208448 -0.753982 0.825159" quat="0.771398 -0.394275 0.0991688 -0.489548" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.10089 0.0448815 0.001" pos="0.0745886 -0.195776 0.557975" quat="0.757652 -0.0589597 -0.575545 0.302053" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.112549 0.0475926 0.001" pos="-0.405685 -0.649642 0.692235" quat="0.114932 -0.172418 0.00256179 0.978292" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.106202 0.0390147 0.001" pos="-0.125595 -0.550561 0.804723" quat="0.937777 -0.100414 -0.1725 0.284139" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.106559 0.0462193 0.001" pos="0.340931 -0.843168 0.585276" quat="0.751273 -0.526676 0.382157 0.11026" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.112166 -0.301417 0.3" quat="0.962445 0 0 -0.271477" material="board"/>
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
    <body name="avocado" pos="-0.00216617 -0.341417 0.516598" quat="0.989348 0.14081 -0.03691 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217886 0.0217886 0.0293554" pos="0 0 -0.000390913" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0214209 0.0214209 0.0292322" pos="0 0 0.000514077" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0277463 0.00100701 -0.000995186 0.0531564" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00100701 -0.000995186 0.0531564 0.00402802 -0.00398074 0.0785665" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00402802 -0.00398074 0.0785665 0.00906305 -0.00895668 0.103977" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0137347 0.036244 0.567542" xyaxes="-0.999531 -0.0306178 0 0.00409121 -0.133559 0.991032" fovy="69.4"/>
  </worldbody>
</mujoco>
