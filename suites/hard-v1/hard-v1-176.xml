<mujoco model="hard-v1-176">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.329336" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.329336 0.0671319 -0.459276 0.490578" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0671319 -0.459276 0.490578 0.093131 -0.362015 0.560125" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.093131 -0.362015 0.560125 0.10423 -0.320326 0.626332" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.093131 -0.362015 0.560125 0.143858 -0.301437 0.579453" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.093131 -0.362015 0.560125 0.131371 -0.31851 0.625151" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0671319 -0.459276 0.490578 0.110403 -0.341394 0.553861" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.110403 -0.341394 0.553861 0.141802 -0.265722 0.566241" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.110403 -0.341394 0.553861 0.0928203 -0.26158 0.588417" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.329336 -0.0261231 -0.483123 0.47698" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0261231 -0.483123 0.47698 -0.0205625 -0.468492 0.571456" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0205625 -0.468492 0.571456 -0.0349262 -0.416891 0.624284" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0205625 -0.468492 0.571456 -0.0348736 -0.468926 0.637524" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0205625 -0.468492 0.571456 -0.00667582 -0.478312 0.635159" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0261231 -0.483123 0.47698 -0.0112092 -0.501671 0.582681" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0112092 -0.501671 0.582681 -0.0194325 -0.47113 0.662454" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0112092 -0.501671 0.582681 -0.0219949 -0.468744 0.63957" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0112092 -0.501671 0.582681 -0.0303969 -0.517004 0.656978" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.329336 -0.0448424 -0.571915 0.502825" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0448424 -0.571915 0.502825 -0.100591 -0.555652 0.621821" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.100591 -0.555652 0.621821 -0.124942 -0.525102 0.69782" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.100591 -0.555652 0.621821 -0.158574 -0.585295 0.700409" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0448424 -0.571915 0.502825 -0.150763 -0.581216 0.593947" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.150763 -0.581216 0.593947 -0.211634 -0.554868 0.649308" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.150763 -0.581216 0.593947 -0.230219 -0.552471 0.647383" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.329336 0.0865994 -0.568008 0.5421" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0865994 -0.568008 0.5421 0.0953909 -0.553437 0.719858" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0953909 -0.553437 0.719858 0.0576469 -0.517533 0.838496" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0953909 -0.553437 0.719858 0.0632559 -0.50752 0.833351" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0953909 -0.553437 0.719858 0.0700817 -0.559364 0.855596" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0865994 -0.568008 0.5421 0.186116 -0.539513 0.665687" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.186116 -0.539513 0.665687 0.293872 -0.556727 0.732954" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.186116 -0.539513 0.665687 0.225094 -0.48884 0.764304" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0865994 -0.568008 0.5421 0.173078 -0.523598 0.69912" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.173078 -0.523598 0.69912 0.246437 -0.549303 0.810757" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.173078 -0.523598 0.69912 0.190807 -0.479829 0.812343" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.173078 -0.523598 0.69912 0.179795 -0.484169 0.809532" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0341762 -0.419585 0.621525 0.0254984 -0.381825 0.600867" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0980207 0.0384013 0.001" pos="0.0795092 -0.178848 0.529551" quat="0.432327 -0.193678 -0.0189934 0.880467" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0656575 0.0214717 0.001" pos="-0.0164042 -0.555673 0.62833" quat="0.679451 0.000946325 -0.0869841 -0.728546" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0512252 0.0191844 0.001" pos="-0.092739 -0.430465 0.650195" quat="0.0546504 -0.233215 0.119079 -0.963558" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.071218 0.0311538 0.001" pos="-0.070641 -0.402416 0.652989" quat="0.450173 0.0193199 0.159628 0.878345" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0979285 0.0385424 0.001" pos="0.106399 -0.388343 0.716453" quat="0.682374 -0.209688 -0.410383 -0.567436" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.081566 0.0262034 0.001" pos="0.172848 -0.566492 0.852513" quat="0.677455 -0.0991312 -0.349984 -0.639327" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0712228 0.0285788 0.001" pos="0.0258197 -0.474282 0.706465" quat="0.784194 -0.459386 -0.410229 0.0756037" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0716897 0.0263207 0.001" pos="0.0990335 -0.488329 0.839972" quat="0.0658835 -0.173778 -0.235356 -0.953975" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0986122 0.0325694 0.001" pos="-0.251115 -0.45493 0.612411" quat="0.376488 -0.429538 -0.391683 0.721345" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.053575 0.0222429 0.001" pos="-0.0742172 -0.483934 0.679486" quat="0.713564 -0.536787 -0.34631 0.287672" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0745926 0.0325548 0.001" pos="-0.0924137 -0.496513 0.635137" quat="0.232911 -0.116848 -0.498278 -0.826933" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.066868 0.0273962 0.001" pos="0.196713 -0.347037 0.591008" quat="0.916074 -0.365988 -0.0831307 -0.141248" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0434551 0.0180875 0.001" pos="-0.0864477 -0.505157 0.654139" quat="0.0935474 0.015192 -0.0584372 0.993782" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0522522 0.0216689 0.001" pos="0.04495 -0.47064 0.668301" quat="0.981056 0.0508741 -0.175508 0.0643248" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.072871 0.0227151 0.001" pos="0.267516 -0.568186 0.737021" quat="0.93449 -0.0210333 -0.185309 -0.303226" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0762107 0.0269872 0.001" pos="-0.269725 -0.607457 0.612577" quat="0.232191 0.146541 -0.148283 -0.950066" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0987779 0.0433365 0.001" pos="-0.222083 -0.656854 0.644827" quat="0.363053 0.222098 -0.0289816 -0.904447" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108738 0.0416992 0.001" pos="0.163562 -0.465239 0.781474" quat="0.876598 -0.125884 -0.283035 0.368266" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0479878 0.0160086 0.001" pos="0.0172235 -0.552073 0.675707" quat="0.889167 0.282222 -0.274828 -0.232815" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.121756 0.0397683 0.001" pos="0.0511917 -0.453985 0.814447" quat="0.151008 0.113789 -0.0262476 0.981611" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.122682 0.0431241 0.001" pos="0.12938 -0.611983 0.829892" quat="0.288256 -0.392251 0.0862706 -0.869255" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0457932 0.0198669 0.001" pos="0.012099 -0.515316 0.682933" quat="0.746983 -0.43274 -0.125158 -0.488966" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115995 0.0399823 0.001" pos="0.307209 -0.471565 0.820967" quat="0.991443 -0.0765012 -0.0895334 0.0563175" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0533282 0.0219328 0.001" pos="0.00714474 -0.365698 0.611205" quat="0.88342 0.153469 0.163664 0.411377" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0961957 0.0428091 0.001" pos="0.101063 -0.375407 0.706086" quat="0.562083 -0.315174 -0.461583 -0.609647" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0919176 0.0277161 0.001" pos="0.134688 -0.224319 0.591281" quat="0.801091 0.0376494 0.225188 0.553286" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.12336 0.037975 0.001" pos="0.379794 -0.631429 0.655418" quat="0.884706 0.183893 0.238504 -0.3558" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0972508 0.0297225 0.001" pos="0.100579 -0.223766 0.632735" quat="0.321 0.503373 0.340968 0.726165" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0731163 0.0261595 0.001" pos="-0.0136796 -0.545179 0.854019" quat="0.201221 -0.151503 0.138322 -0.957823" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.119949 0.05 0.001" pos="0.311429 -0.466335 0.755139" quat="0.948183 0.286892 0.0317452 0.132793" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.120971 0.05 0.001" pos="0.169065 -0.509021 0.915966" quat="0.948661 0.098763 -0.293679 0.0635691" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0693322 0.0256516 0.001" pos="0.139441 -0.218189 0.496621" quat="0.558708 -0.416947 0.232747 0.678107" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.112237 0.0365758 0.001" pos="-0.197246 -0.45085 0.698724" quat="0.737853 0.085425 -0.273641 0.611062" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0627997 0.0206462 0.001" pos="0.142858 -0.398575 0.623512" quat="0.868383 -0.0498765 -0.324381 -0.371753" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0629769 0.0231591 0.001" pos="-0.0148398 -0.450513 0.691314" quat="0.720806 0.265103 -0.127902 0.627535" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0630696 0.023906 0.001" pos="0.248169 -0.42554 0.72958" quat="0.779113 -0.264625 -0.0025905 0.568286" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.122208 0.0459745 0.001" pos="-0.0157516 -0.650682 0.795215" quat="0.360914 -0.0942572 0.135042 -0.917943" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.062734 0.0208853 0.001" pos="-0.231454 -0.541785 0.563548" quat="0.18646 -0.357793 -0.0488825 0.913689" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0726401 0.0301341 0.001" pos="-0.0069942 -0.549437 0.632651" quat="0.710914 0.338192 -0.42743 -0.444445" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.122446 0.0490202 0.001" pos="0.386745 -0.615453 0.650388" quat="0.884595 -0.235259 0.377099 -0.141216" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0659772 0.020775 0.001" pos="0.143575 -0.422756 0.772768" quat="0.428166 -0.3249 -0.47804 0.694688" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116737 0.0354156 0.001" pos="-0.246483 -0.421797 0.643562" quat="0.656317 -0.0867152 -0.07641 0.74558" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0402824 0.015 0.001" pos="-0.00430621 -0.428309 0.65925" quat="0.754036 0.455957 0.0249006 0.472137" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0431994 0.015 0.001" pos="0.182275 -0.431128 0.79004" quat="0.722431 0.0794657 0.148159 0.670692" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0498257 0.0159427 0.001" pos="0.113952 -0.518289 0.875494" quat="0.781279 0.466588 -0.0196246 0.414142" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0649073 0.0224499 0.001" pos="0.14753 -0.245847 0.596097" quat="0.55153 -0.544906 -0.245355 0.581974" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0827104 0.0306335 0.001" pos="0.119748 -0.526159 0.852306" quat="0.139379 -0.362128 0.212864 -0.896731" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0912569 0.0365452 0.001" pos="0.024845 -0.439318 0.773202" quat="0.517544 0.0610759 0.240465 0.818898" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0764401 0.0321546 0.001" pos="0.194332 -0.374214 0.591799" quat="0.966118 0.198778 -0.068427 -0.149737" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102146 0.0406793 0.001" pos="0.123968 -0.457947 0.848982" quat="0.639183 0.530615 0.15364 0.535058" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0742105 0.0251133 0.001" pos="0.0799408 -0.475454 0.884241" quat="0.563996 0.486997 0.249401 0.6185" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121619 0.0425199 0.001" pos="0.384779 -0.478531 0.674067" quat="0.928911 -0.0347062 0.199337 0.310136" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0523305 0.0196143 0.001" pos="0.0911401 -0.25726 0.650678" quat="0.561618 0.397548 -0.500692 0.525213" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0814206 0.0249737 0.001" pos="-0.30666 -0.55165 0.588622" quat="-0.0966886 -0.30701 -0.296984 0.898998" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0615923 0.0202941 0.001" pos="0.104949 -0.250569 0.507656" quat="0.579329 -0.144974 0.423535 0.68116" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.095619 0.0357827 0.001" pos="0.0811278 -0.476299 0.708252" quat="0.93572 0.281001 -0.209806 0.0380371" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0612734 0.0275638 0.001" pos="-0.260955 -0.537067 0.583126" quat="0.298933 -0.244648 0.388618 0.836518" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0856549 0.0326475 0.001" pos="-0.0891765 -0.445542 0.678202" quat="0.267983 0.164963 -0.427696 0.847377" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0924106 0.0354141 0.001" pos="0.180692 -0.230599 0.616545" quat="0.891956 0.294745 -0.0966815 0.328926" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0725346 0.0316244 0.001" pos="0.03162 -0.404159 0.660933" quat="0.71519 0.456218 0.117782 0.516233" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.110191 0.0448099 0.001" pos="0.197558 -0.648276 0.869814" quat="0.479669 -0.27331 -0.0167377 -0.83363" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0682658 0.0284326 0.001" pos="0.103599 -0.209578 0.521277" quat="0.520203 -0.102536 0.359707 0.76778" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.112124 0.04931 0.001" pos="-0.0249102 -0.346231 0.635238" quat="0.54746 0.456621 0.288402 0.639225" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0530032 0.0204525 0.001" pos="-0.00996998 -0.523562 0.704103" quat="0.748601 -0.0908789 -0.3537 -0.553384" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0763913 0.0247023 0.001" pos="0.0931723 -0.203734 0.525832" quat="0.49839 0.0203863 0.461818 0.733428" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0695835 0.0230091 0.001" pos="0.123877 -0.477851 0.871443" quat="0.934956 -0.115497 -0.249539 0.224161" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.108816 0.0418218 0.001" pos="0.175122 -0.191646 0.540654" quat="0.899087 -0.0955769 0.139101 0.403928" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119966 0.0407296 0.001" pos="-0.0551197 -0.648851 0.653986" quat="0.617861 0.153398 -0.187387 -0.748066" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0706993 0.0216305 0.001" pos="0.290005 -0.536328 0.81236" quat="0.70278 0.145825 -0.632145 0.291938" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0799274 0.0292824 0.001" pos="0.144907 -0.49259 0.803829" quat="-0.158628 0.31603 0.522058 0.776155" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.077081 0.0335053 0.001" pos="0.20653 -0.363209 0.619893" quat="0.965416 0.171783 -0.0950495 -0.171544" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.059357 0.02433 0.001" pos="-0.255988 -0.611178 0.659005" quat="0.414364 -0.00851824 -0.204936 -0.886697" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.113808 0.0454031 0.001" pos="0.169869 -0.551202 0.912537" quat="0.145832 -0.435992 -0.260198 -0.849083" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0657183 0.0198412 0.001" pos="0.0592148 -0.481903 0.852334" quat="0.609708 0.181406 0.0160616 0.771421" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0925644 0.0413798 0.001" pos="0.325267 -0.622159 0.661453" quat="0.861434 -0.219454 0.35499 -0.289401" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0584527 0.0229406 0.001" pos="-0.176861 -0.572925 0.678001" quat="0.25576 -0.053846 -0.23026 -0.937373" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.116153 0.0417661 0.001" pos="-0.308974 -0.522157 0.552901" quat="0.100847 -0.363281 -0.120564 0.918325" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.11185 0.0369213 0.001" pos="-0.140328 -0.416539 0.641758" quat="0.511378 -0.367944 -0.332134 0.701995" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0608474 0.023336 0.001" pos="0.134177 -0.509883 0.848094" quat="0.951599 0.1181 -0.269362 0.0891993" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.116993 0.0395411 0.001" pos="-0.000929071 -0.451719 0.866316" quat="0.427242 0.198175 0.189176 0.861628" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.066658 0.0278914 0.001" pos="-0.00895965 -0.55949 0.643703" quat="0.663939 0.212605 -0.288902 -0.65614" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119828 0.05 0.001" pos="0.268731 -0.678762 0.79769" quat="0.725943 -0.28175 0.241759 -0.578944" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0463235 0.015 0.001" pos="0.231404 -0.604777 0.795087" quat="0.685587 0.179833 -0.262707 -0.654688" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0580709 0.0230587 0.001" pos="-0.194992 -0.544541 0.705201" quat="0.143527 0.00838154 -0.404624 -0.903111" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.11793 0.047066 0.001" pos="0.385201 -0.477552 0.681655" quat="0.902533 -0.212587 0.11892 0.355105" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0986535 0.0374828 0.001" pos="0.360526 -0.582079 0.650043" quat="0.900687 -0.227576 0.367552 -0.0433426" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.107945 0.0414948 0.001" pos="-0.0471368 -0.578433 0.859163" quat="0.268977 -0.0388864 -0.17569 -0.946188" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.105705 0.0425266 0.001" pos="-0.049062 -0.490974 0.798135" quat="0.137482 -0.0753363 -0.0866137 0.98383" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0526382 0.0227165 0.001" pos="0.242762 -0.43709 0.805349" quat="0.877644 0.337359 0.171891 0.293911" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.080777 0.0351567 0.001" pos="0.277211 -0.547607 0.818433" quat="0.61425 0.346351 -0.592392 0.389627" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0991987 0.0312426 0.001" pos="0.21405 -0.263565 0.488676" quat="0.63194 -0.681053 0.138552 0.34296" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0462141 0.0152404 0.001" pos="0.040261 -0.553807 0.865949" quat="0.535679 -0.156448 -0.273147 -0.783558" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0584331 0.0224684 0.001" pos="-0.196881 -0.490738 0.627198" quat="0.663774 0.136025 0.179291 0.713271" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.05628 0.0208527 0.001" pos="0.289592 -0.592106 0.777987" quat="0.84084 -0.384407 0.291412 -0.245557" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0429322 0.015 0.001" pos="-0.22043 -0.50121 0.634207" quat="0.585056 -0.220021 -0.119224 0.771419" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0405528 0.0161206 0.001" pos="0.26643 -0.522091 0.759948" quat="0.896907 -0.359921 -0.0285635 -0.255341" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.068795 0.0210324 0.001" pos="0.038315 -0.220227 0.540036" quat="0.402325 -0.113597 0.504183 0.755665" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0861091 0.0266807 0.001" pos="0.316599 -0.515406 0.642825" quat="0.940479 -0.0227268 0.288653 0.177937" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.123327 0.0481748 0.001" pos="0.256581 -0.275198 0.512684" quat="0.980167 0.0310335 0.181033 0.0744147" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0712839 0.0229092 0.001" pos="0.0397208 -0.217669 0.536483" quat="0.251823 -0.359002 -0.0809417 0.89507" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0611398 0.0249916 0.001" pos="0.125036 -0.447051 0.832272" quat="0.254301 0.0585209 -0.303745 0.916322" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0695444 0.0240252 0.001" pos="-0.0187774 -0.387237 0.652001" quat="0.616047 -0.352648 -0.271653 0.649869" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0452059 0.015 0.001" pos="-0.0775949 -0.483828 0.648186" quat="0.264629 0.0213336 -0.197374 0.943695" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0572608 0.0244488 0.001" pos="0.215048 -0.609198 0.822734" quat="0.590456 -0.0614153 -0.239853 -0.768153" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0946209 0.0414416 0.001" pos="-0.306871 -0.5999 0.618998" quat="0.18623 0.175852 -0.158124 -0.95362" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0471073 0.017036 0.001" pos="0.140464 -0.442341 0.790323" quat="0.436688 -0.0505063 -0.120904 0.890019" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.122397 0.0382467 0.001" pos="0.0930661 -0.247894 0.717111" quat="0.663886 0.221777 -0.618745 0.356686" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.119201 0.0422757 0.001" pos="0.0547251 -0.364648 0.651327" quat="0.77994 -0.372091 -0.353793 0.357872" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0719165 0.0264196 0.001" pos="0.0258175 -0.558906 0.636966" quat="0.766292 -0.315782 0.201536 -0.521978" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.049616 0.0173373 0.001" pos="-0.151972 -0.574098 0.729209" quat="0.471272 -0.255559 -0.0825366 -0.840107" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0475941 0.0174738 0.001" pos="0.174702 -0.33442 0.605696" quat="0.823107 -0.486077 -0.212468 -0.202687" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0585459 0.0246478 0.001" pos="-0.101664 -0.45864 0.686231" quat="0.74376 -0.285355 -0.210691 0.566571" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0904345 0.0290703 0.001" pos="0.126491 -0.308201 0.657607" quat="0.761628 -0.0609887 -0.635507 0.111061" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0874709 0.0273606 0.001" pos="0.139601 -0.593441 0.78842" quat="0.200402 -0.456012 0.326223 -0.803411" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0680497 0.0215761 0.001" pos="-0.102785 -0.506154 0.615929" quat="0.0140852 0.00185678 0.0870767 0.9961" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0893188 0.0299954 0.001" pos="0.150981 -0.517881 0.82225" quat="0.0106686 -0.429104 0.182825 -0.884495" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0621604 0.0204891 0.001" pos="0.113954 -0.472675 0.777114" quat="0.193032 0.151244 0.018478 0.96929" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0755532 0.0320174 0.001" pos="0.361028 -0.572068 0.674178" quat="0.932396 0.0380448 0.343789 -0.104877" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0822277 0.0293839 0.001" pos="0.0203904 -0.642243 0.866321" quat="0.493541 0.0295991 -0.162952 -0.853808" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0488129 0.0214742 0.001" pos="-0.22924 -0.555971 0.711093" quat="0.636157 -0.320898 -0.608193 -0.3499" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.109865 0.0462355 0.001" pos="-0.172687 -0.561099 0.761549" quat="0.736887 0.268761 -0.585878 0.203743" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.08537 0.0310717 0.001" pos="-0.181704 -0.602375 0.704831" quat="0.277684 -0.301856 0.270239 -0.87106" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0984763 0.0317915 0.001" pos="0.0788835 -0.406292 0.842435" quat="0.769913 -0.000652772 -0.0263737 0.637603" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0517099 0.0163828 0.001" pos="0.24941 -0.504518 0.832499" quat="0.702941 -0.66717 0.0183816 -0.245805" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.110669 0.0458763 0.001" pos="0.239982 -0.609305 0.781961" quat="0.753369 -0.299782 -0.20487 -0.548264" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0621205 0.0191212 0.001" pos="0.300591 -0.595533 0.783625" quat="0.911621 0.184503 0.0979539 -0.353994" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0911236 -0.321743 0.3" quat="0.96161 0 0 -0.274421" material="board"/>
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
    <body name="avocado" pos="0.0188764 -0.361743 0.521963" quat="0.996388 0.0699586 -0.0481407 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178601 0.0178601 0.0189556" pos="0 0 -0.00476716" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0132509 0.0132509 0.0174537" pos="0 0 0.00626915" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0217228 0.00158845 -0.00099215 0.0411251" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00158845 -0.00099215 0.0411251 0.00635381 -0.0039686 0.0605275" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00635381 -0.0039686 0.0605275 0.0142961 -0.00892935 0.0799298" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0109429 -0.0386202 0.546442" xyaxes="-0.995769 -0.0918942 0 0.00691264 -0.0749057 0.997167" fovy="69.4"/>
  </worldbody>
</mujoco>
