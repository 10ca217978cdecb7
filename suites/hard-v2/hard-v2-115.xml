<mujoco model="hard-v2-115">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.296132" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.296132 0.0749197 -0.458887 0.455748" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0749197 -0.458887 0.455748 0.0673869 -0.4211 0.558559" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0673869 -0.4211 0.558559 0.0914258 -0.39434 0.630196" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0673869 -0.4211 0.558559 0.0480468 -0.352263 0.605941" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0673869 -0.4211 0.558559 0.0907473 -0.396392 0.620607" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0749197 -0.458887 0.455748 0.0796185 -0.357768 0.53829" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0796185 -0.357768 0.53829 0.070708 -0.317294 0.553624" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0796185 -0.357768 0.53829 0.0832031 -0.323653 0.617039" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0796185 -0.357768 0.53829 0.100203 -0.3229 0.601411" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.296132 -0.105078 -0.561393 0.557137" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.105078 -0.561393 0.557137 -0.165179 -0.629228 0.755754" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.165179 -0.629228 0.755754 -0.131578 -0.683603 0.914584" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.165179 -0.629228 0.755754 -0.182395 -0.604554 0.92462" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.105078 -0.561393 0.557137 -0.250724 -0.618418 0.726722" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.250724 -0.618418 0.726722 -0.275636 -0.622538 0.866281" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.250724 -0.618418 0.726722 -0.293659 -0.602331 0.899187" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.105078 -0.561393 0.557137 -0.260004 -0.513068 0.717935" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.260004 -0.513068 0.717935 -0.388677 -0.535341 0.814421" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.260004 -0.513068 0.717935 -0.374694 -0.458908 0.761155" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.296132 0.0538652 -0.595463 0.435688" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0538652 -0.595463 0.435688 0.136771 -0.593543 0.512719" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.136771 -0.593543 0.512719 0.215899 -0.557384 0.535072" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.136771 -0.593543 0.512719 0.172418 -0.566071 0.583117" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.136771 -0.593543 0.512719 0.1603 -0.572455 0.576496" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0538652 -0.595463 0.435688 0.0107406 -0.664776 0.54729" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0107406 -0.664776 0.54729 -0.0360137 -0.684645 0.61376" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0107406 -0.664776 0.54729 0.0362803 -0.683712 0.630724" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0538652 -0.595463 0.435688 0.0279449 -0.63371 0.540533" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0279449 -0.63371 0.540533 -0.000707361 -0.657656 0.613674" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0279449 -0.63371 0.540533 0.0248288 -0.611548 0.612015" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0279449 -0.63371 0.540533 0.058545 -0.660082 0.603565" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.260004 -0.513068 0.717935 0.00751465 -0.338495 0.706215" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0759248 0.0319196 0.001" pos="-0.445852 -0.591675 0.771703" quat="0.388036 0.187137 0.178784 -0.884558" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111837 0.0337151 0.001" pos="0.202506 -0.293876 0.539607" quat="0.942356 0.248847 0.150393 0.165596" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0513885 0.0228737 0.001" pos="0.121122 -0.367495 0.645921" quat="0.810769 -0.0143925 -0.40598 -0.421458" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.075891 0.0275635 0.001" pos="-0.247818 -0.57745 0.805238" quat="0.26045 0.0366669 -0.0137203 0.964693" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.106439 0.0351124 0.001" pos="-0.486024 -0.544215 0.742364" quat="0.166173 0.267543 0.398465 -0.861413" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.109457 0.0426964 0.001" pos="-0.3237 -0.442613 0.847715" quat="0.439888 0.481279 -0.245243 0.717444" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105321 0.0457487 0.001" pos="-0.364017 -0.70266 0.873239" quat="0.301195 -0.198222 0.40606 -0.839705" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0543643 0.0213509 0.001" pos="-0.218651 -0.650768 0.893978" quat="0.946699 0.120537 -0.234456 -0.185099" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0662568 0.0216499 0.001" pos="-0.0190778 -0.76088 0.616689" quat="0.745257 -0.0343659 -0.0845727 -0.660499" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0995242 0.0340924 0.001" pos="-0.0683493 -0.587609 0.865779" quat="0.948165 0.238447 -0.1207 0.171922" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.106857 0.0408891 0.001" pos="0.0142343 -0.430761 0.709002" quat="0.100251 -0.419527 0.122553 -0.893827" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.045542 0.0190864 0.001" pos="-0.117775 -0.683323 0.777738" quat="0.889508 -0.218092 0.165652 -0.365746" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0549298 0.0212185 0.001" pos="-0.160943 -0.638324 0.959055" quat="0.4267 0.328577 -0.101028 0.836515" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0630232 0.0231285 0.001" pos="-0.385975 -0.607926 0.809706" quat="0.61811 0.125568 -0.245605 -0.736105" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0434694 0.0184839 0.001" pos="0.133135 -0.362349 0.608498" quat="0.930688 -0.130214 0.0677416 0.335074" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.108235 0.0421714 0.001" pos="0.0190583 -0.795652 0.587145" quat="0.687726 -0.134818 0.105557 -0.705489" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.054947 0.0246759 0.001" pos="-0.3992 -0.471877 0.701675" quat="-0.0850599 0.383221 -0.229231 -0.890707" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0707747 0.0301364 0.001" pos="0.20421 -0.528405 0.459591" quat="0.731717 -0.383654 0.236382 0.511393" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0493247 0.0217747 0.001" pos="-0.432665 -0.527323 0.771454" quat="0.139727 -0.26901 0.283484 0.909806" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.116004 0.042499 0.001" pos="-0.295023 -0.546795 0.909944" quat="0.23876 -0.057334 -0.383521 0.890291" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121453 0.0425142 0.001" pos="0.151625 -0.5706 0.641433" quat="0.959562 0.209421 -0.0746567 0.172658" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0807348 0.0307239 0.001" pos="-0.0399127 -0.554548 0.573179" quat="0.383031 -0.0799164 -0.183925 0.901705" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0638504 0.0198273 0.001" pos="-0.260206 -0.606978 0.934846" quat="0.0173098 -0.0733419 -0.0434192 -0.996211" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.102139 0.0394288 0.001" pos="-0.145078 -0.651679 0.586561" quat="0.170045 -0.0745116 0.268558 0.945203" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0563657 0.0208584 0.001" pos="-0.0166364 -0.663564 0.674162" quat="0.290376 0.211987 -0.452186 0.816255" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.121349 0.05 0.001" pos="-0.33767 -0.505699 0.863206" quat="0.484492 -0.138873 -0.408755 0.760856" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.114809 0.0363263 0.001" pos="-0.378665 -0.506126 0.894256" quat="0.373387 0.165365 0.359894 0.838876" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0713335 0.0224292 0.001" pos="0.0250767 -0.270988 0.586574" quat="0.410334 0.0496361 0.138552 0.899981" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0620135 0.0250137 0.001" pos="-0.106493 -0.584527 0.837338" quat="0.949226 0.141871 -0.104256 0.260719" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0876429 0.0293285 0.001" pos="0.0242746 -0.422108 0.694469" quat="0.240785 -0.343827 -0.247254 -0.87331" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0609458 0.0239847 0.001" pos="-0.450129 -0.533386 0.769978" quat="0.00175086 -0.306537 -0.0357358 0.951186" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0978033 0.037592 0.001" pos="-0.0169335 -0.792276 0.6229" quat="0.670601 -0.323321 0.184628 -0.641616" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108099 0.0444284 0.001" pos="-0.092651 -0.525237 0.953051" quat="0.821667 -0.43518 -0.271929 0.248065" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0821275 0.0319362 0.001" pos="0.0805526 -0.475537 0.667116" quat="0.651466 -0.245342 -0.267859 -0.666071" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0891508 0.0274555 0.001" pos="0.135551 -0.486409 0.622055" quat="0.862609 -0.211554 -0.126861 -0.441652" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0950085 0.0298437 0.001" pos="-0.40953 -0.633108 0.784757" quat="0.556916 0.0747955 0.0105397 -0.827127" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0617846 0.0207663 0.001" pos="-0.0915979 -0.729108 0.585445" quat="0.365828 -0.0405041 0.57488 -0.730782" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119032 0.0451645 0.001" pos="-0.398764 -0.526083 0.881002" quat="0.274021 0.133179 0.437599 0.84598" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.120558 0.0381716 0.001" pos="0.056694 -0.546709 0.662783" quat="0.348021 0.653655 0.230935 0.631099" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0634443 0.0202816 0.001" pos="0.0337977 -0.364142 0.662572" quat="0.36167 -0.232996 -0.242244 -0.869612" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0565612 0.0211387 0.001" pos="-0.30243 -0.685323 0.850652" quat="0.527401 0.0519217 -0.213071 -0.820825" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0491039 0.0193522 0.001" pos="-0.213507 -0.574884 0.763757" quat="0.766733 0.467772 0.0112672 0.439525" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0405571 0.0158274 0.001" pos="-0.359282 -0.478141 0.787639" quat="0.447709 0.278468 0.231897 0.817457" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0516456 0.0162423 0.001" pos="0.0635276 -0.297896 0.570638" quat="0.777347 0.108968 0.40628 0.467754" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0595929 0.0194578 0.001" pos="0.0855114 -0.320125 0.625594" quat="0.453042 0.505082 0.576158 0.455727" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110885 0.0333699 0.001" pos="-0.363496 -0.340629 0.776521" quat="0.599486 0.367181 0.269663 0.658086" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0542706 0.0177908 0.001" pos="0.064083 -0.440468 0.662814" quat="0.479149 -0.319602 -0.250997 -0.777992" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0439013 0.0184854 0.001" pos="0.115047 -0.540507 0.587959" quat="0.315057 0.226193 0.0543577 0.92012" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0903103 0.040507 0.001" pos="-0.107753 -0.667873 0.955048" quat="0.914038 -0.110162 -0.189805 -0.341136" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0655461 0.0242294 0.001" pos="0.159799 -0.311997 0.546696" quat="0.923543 -0.307091 0.03571 0.226911" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0738198 0.0284363 0.001" pos="-0.101081 -0.628779 0.603499" quat="0.291274 -0.124669 -0.342856 0.884346" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0959851 0.0336525 0.001" pos="-0.282387 -0.494789 0.906237" quat="0.717629 -0.144049 -0.255262 0.631743" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0803915 0.0275001 0.001" pos="-0.214549 -0.518724 0.910422" quat="0.549232 -0.137415 -0.255639 0.783652" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0787105 0.0246356 0.001" pos="0.0125044 -0.366499 0.66635" quat="-0.0502419 0.304513 0.660498 0.684463" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0975867 0.0347437 0.001" pos="0.0269636 -0.312266 0.590265" quat="0.533479 -0.063314 -0.202437 0.818786" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0634472 0.0251199 0.001" pos="-0.254018 -0.551861 0.892576" quat="0.721069 0.343288 0.052981 0.599504" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10487 0.0367886 0.001" pos="0.274112 -0.569974 0.438055" quat="0.842162 -0.335405 0.398606 0.139212" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0827995 0.0275879 0.001" pos="-0.105217 -0.549843 0.896541" quat="0.846599 -0.389003 -0.256078 0.257624" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0773916 0.0297945 0.001" pos="-0.090292 -0.736311 0.565134" quat="0.323627 0.202969 -0.0311741 -0.923633" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0954888 0.0366355 0.001" pos="-0.287416 -0.601932 0.898099" quat="0.0486643 0.0588795 -0.152608 0.98533" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0649349 0.0291127 0.001" pos="0.0956414 -0.244969 0.584218" quat="0.686442 0.016273 0.173413 0.706017" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0659456 0.029644 0.001" pos="-0.208125 -0.542826 0.850131" quat="0.538798 0.0255237 -0.0184386 0.841846" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0627209 0.0257304 0.001" pos="0.0641297 -0.755963 0.625343" quat="0.822525 0.0583252 -0.00115093 -0.56573" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0973155 0.0328476 0.001" pos="-0.465665 -0.523182 0.746739" quat="0.284598 0.118426 -0.164399 -0.936991" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.10111 0.0436299 0.001" pos="-0.0752767 -0.576541 0.953104" quat="0.977171 -0.053972 -0.167272 0.119347" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0736387 0.0323862 0.001" pos="-0.419791 -0.460101 0.689708" quat="-0.106083 -0.398458 -0.301563 0.859673" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0587146 0.023429 0.001" pos="-0.0134619 -0.638006 0.651064" quat="0.396152 0.240314 -0.264758 0.845704" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.116335 0.0386103 0.001" pos="-0.412952 -0.386335 0.664536" quat="0.373765 -0.405811 0.0287414 0.833541" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0571705 0.017343 0.001" pos="0.237913 -0.56885 0.558521" quat="0.992178 -0.0753947 0.0981537 0.0162861" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.109239 0.035489 0.001" pos="-0.355307 -0.347632 0.742569" quat="0.68255 -0.0770023 -0.0309741 0.726111" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0857348 0.0373644 0.001" pos="0.0873239 -0.270761 0.561643" quat="0.742751 -0.378515 0.0146593 0.552116" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.046714 0.015 0.001" pos="0.0239136 -0.330751 0.556622" quat="0.454494 -0.235292 0.219849 0.830505" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101546 0.0398878 0.001" pos="-0.246805 -0.6746 0.909472" quat="-0.0165792 -0.242684 0.261477 -0.934056" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0723084 0.0280154 0.001" pos="-0.395013 -0.616903 0.844919" quat="0.676619 0.0768087 -0.332214 -0.652627" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.044217 0.0165943 0.001" pos="-0.00750609 -0.710978 0.593713" quat="0.629291 0.0585757 0.0206481 -0.774684" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.122108 0.0401962 0.001" pos="0.159217 -0.299755 0.654652" quat="0.924418 -0.200473 -0.261957 0.191419" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0436613 0.015 0.001" pos="0.231463 -0.535095 0.587054" quat="0.790732 -0.0860484 -0.579607 0.177183" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.120155 0.05 0.001" pos="-0.312643 -0.63151 0.948612" quat="0.130848 -0.0321088 -0.463394 -0.87585" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0933126 0.0358562 0.001" pos="-0.0442284 -0.716266 0.861411" quat="0.944474 -0.23375 0.0946157 -0.210661" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121899 0.0453682 0.001" pos="0.218525 -0.445263 0.544228" quat="0.794905 -0.222274 -0.0111536 0.564444" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0761551 0.0271069 0.001" pos="0.0801396 -0.669855 0.650726" quat="0.847824 -0.287604 -0.159926 -0.415816" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0657545 0.0227193 0.001" pos="-0.108263 -0.577833 0.911614" quat="0.944653 0.209351 -0.100094 0.231914" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.120929 0.0494551 0.001" pos="-0.304487 -0.656413 0.948695" quat="0.206371 -0.080691 -0.13709 -0.965457" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.111206 0.0356679 0.001" pos="-0.395274 -0.527501 0.897509" quat="0.27815 0.141622 0.449931 0.836742" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.079055 0.0347973 0.001" pos="-0.35096 -0.572322 0.853959" quat="0.23351 0.154438 0.360488 0.889759" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.1193 0.0447377 0.001" pos="0.233795 -0.45197 0.547757" quat="0.812114 0.262633 0.299898 0.426094" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0738614 0.0325006 0.001" pos="-0.200914 -0.685086 0.956249" quat="0.587576 -0.222914 -0.0222743 -0.77754" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0756792 0.0284311 0.001" pos="0.159228 -0.259687 0.574156" quat="0.899748 0.126165 0.217083 0.356946" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105941 0.0360578 0.001" pos="-0.410676 -0.429074 0.776673" quat="0.442471 -0.0990295 -0.18714 0.871431" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0921991 0.0374075 0.001" pos="0.221646 -0.453171 0.559532" quat="0.70934 0.153764 -0.0117451 0.687791" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0954076 0.0353535 0.001" pos="-0.084941 -0.658017 0.904188" quat="0.950523 -0.0875578 -0.193151 -0.227008" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.12308 0.0421485 0.001" pos="0.18675 -0.475665 0.613366" quat="0.703276 0.253479 -0.24693 0.616584" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0499094 0.017122 0.001" pos="9.79919e-05 -0.606508 0.653629" quat="0.711414 -0.00966198 -0.440075 0.547842" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0635533 0.0239264 0.001" pos="0.165377 -0.399061 0.604067" quat="0.937828 -0.344179 0.0391252 0.0221298" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.112839 0.0499675 0.001" pos="0.0655755 -0.486986 0.702902" quat="0.604984 -0.219609 -0.33856 -0.686399" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0499673 0.0218973 0.001" pos="-0.0440157 -0.742452 0.591641" quat="0.587409 0.135554 -0.0750011 -0.794324" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0501079 0.0170673 0.001" pos="0.0620129 -0.719125 0.581911" quat="0.719101 -0.224228 0.297441 -0.586639" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0842125 0.0320411 0.001" pos="0.083049 -0.666746 0.657685" quat="0.859919 0.387487 -0.326378 0.0622098" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.107601 0.0340914 0.001" pos="0.269945 -0.590293 0.516667" quat="0.920971 0.379341 0.0686412 -0.0565844" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0407578 0.015 0.001" pos="-0.0367839 -0.633171 0.624357" quat="0.61753 0.00553962 -0.405038 0.674219" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0642993 0.0259926 0.001" pos="0.263993 -0.592786 0.583665" quat="0.830064 -0.371349 -0.218878 -0.353816" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.120093 0.05 0.001" pos="0.132682 -0.665919 0.672526" quat="0.917465 -0.239667 -0.174876 -0.265021" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0565737 0.0198763 0.001" pos="0.114382 -0.271031 0.524001" quat="0.831022 0.330128 0.348993 0.280395" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.115514 -0.322043 0.3" quat="0.979979 0 0 -0.199098" material="board"/>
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
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00551367 -0.362043 0.60296" quat="0.988628 -0.110656 0.101835 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198945 0.0198945 0.0247962" pos="0 0 -0.00252554" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175328 0.0175328 0.0240005" pos="0 0 0.00332126" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253218 -0.000951491 9.57573e-06 0.0523345" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000951491 9.57573e-06 0.0523345 -0.00380596 3.83029e-05 0.0793472" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00380596 3.83029e-05 0.0793472 -0.00856342 8.61816e-05 0.10636" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0123578 -0.00153993 0.625501" xyaxes="-0.996105 -0.0881755 0 0.00275226 -0.0310918 0.999513" fovy="69.4"/>
  </worldbody>
</mujoco>
