<mujoco model="hard-v1-006">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306329" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306329 -0.00112776 -0.43051 0.525291" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00112776 -0.43051 0.525291 0.0272531 -0.316422 0.603224" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0272531 -0.316422 0.603224 0.0472457 -0.268605 0.620515" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0272531 -0.316422 0.603224 0.0451947 -0.267614 0.615818" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.00112776 -0.43051 0.525291 -0.0801907 -0.412887 0.666348" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0801907 -0.412887 0.666348 -0.126159 -0.356535 0.746193" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0801907 -0.412887 0.666348 -0.165952 -0.408675 0.73173" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0801907 -0.412887 0.666348 -0.132556 -0.442217 0.7749" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.306329 -0.0551656 -0.606292 0.452121" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0551656 -0.606292 0.452121 -0.170966 -0.630439 0.490095" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.170966 -0.630439 0.490095 -0.244973 -0.685781 0.519731" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.170966 -0.630439 0.490095 -0.240251 -0.664125 0.547491" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.170966 -0.630439 0.490095 -0.224422 -0.632902 0.546662" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0551656 -0.606292 0.452121 -0.12223 -0.614281 0.570315" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.12223 -0.614281 0.570315 -0.196013 -0.62477 0.621024" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.12223 -0.614281 0.570315 -0.181589 -0.656833 0.62625" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.12223 -0.614281 0.570315 -0.163706 -0.667332 0.642839" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.306329 0.118115 -0.587715 0.4718" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.118115 -0.587715 0.4718 0.163438 -0.608446 0.607804" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.163438 -0.608446 0.607804 0.230838 -0.605171 0.685192" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.163438 -0.608446 0.607804 0.20303 -0.57005 0.706056" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.163438 -0.608446 0.607804 0.163811 -0.629465 0.699901" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.118115 -0.587715 0.4718 0.141809 -0.692373 0.606649" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.141809 -0.692373 0.606649 0.197521 -0.732335 0.68485" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.141809 -0.692373 0.606649 0.150591 -0.79297 0.665154" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.141809 -0.692373 0.606649 0.116057 -0.731719 0.707907" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.118115 -0.587715 0.4718 0.161532 -0.590668 0.595204" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.161532 -0.590668 0.595204 0.226761 -0.597847 0.640204" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.161532 -0.590668 0.595204 0.180127 -0.615643 0.677628" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.161532 -0.590668 0.595204 0.22256 -0.572602 0.665711" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.1988 -0.574153 0.695557 -0.00764251 -0.368944 0.698551" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0808698 0.028224 0.001" pos="0.0729445 -0.608386 0.691026" quat="0.0597631 0.152666 0.0441681 0.98548" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102038 0.0451222 0.001" pos="-0.125126 -0.761195 0.595524" quat="0.751307 -0.195994 0.273049 -0.567952" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0969798 0.0362482 0.001" pos="0.270448 -0.670004 0.631102" quat="0.949078 0.253485 0.0904591 0.163747" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0426524 0.015 0.001" pos="-0.168489 -0.399111 0.785451" quat="0.393953 0.159928 0.0932855 0.90029" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0719413 0.0290384 0.001" pos="-0.193312 -0.328491 0.729642" quat="0.540325 -0.137641 -0.226052 0.798752" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0997099 0.0434249 0.001" pos="-0.330942 -0.683988 0.443806" quat="-0.0980753 -0.340088 -0.280305 0.892272" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0884858 0.0326759 0.001" pos="0.127754 -0.530721 0.685105" quat="0.571808 -0.00695231 -0.41391 0.708284" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106954 0.035313 0.001" pos="-0.207908 -0.769074 0.581615" quat="0.69188 -0.300343 -0.135941 -0.642352" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0853861 0.0293032 0.001" pos="0.192619 -0.644509 0.769523" quat="0.655794 0.172587 -0.62717 -0.383153" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0601352 0.0246442 0.001" pos="-0.147422 -0.652237 0.683974" quat="0.783944 0.0908345 -0.613978 0.014553" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.104626 0.0426542 0.001" pos="-0.221476 -0.777649 0.580201" quat="0.53885 -0.536766 0.312931 -0.568856" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0893704 0.0340499 0.001" pos="-0.236188 -0.601134 0.646157" quat="0.212191 0.176863 0.0923863 0.95664" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0705551 0.0312457 0.001" pos="-0.206313 -0.555151 0.659758" quat="0.556476 0.244562 -0.151045 0.779557" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0560199 0.0206743 0.001" pos="-0.154085 -0.467993 0.679795" quat="0.432224 -0.152673 0.456623 -0.762475" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0530024 0.0216724 0.001" pos="-0.201684 -0.684921 0.574678" quat="0.748912 -0.0956536 -0.340793 -0.560215" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0949336 0.0416955 0.001" pos="0.096387 -0.867972 0.608077" quat="0.491381 0.115532 0.321897 -0.800987" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.116056 0.0419689 0.001" pos="0.277674 -0.68527 0.689949" quat="0.577227 -0.636362 0.265958 -0.437172" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0449847 0.0193779 0.001" pos="0.133215 -0.79345 0.601863" quat="0.621876 -0.0265729 0.527322 -0.578356" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0896524 0.0337604 0.001" pos="-0.140359 -0.351936 0.806435" quat="0.730774 -0.108832 -0.610583 0.285156" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0790423 0.0304688 0.001" pos="-0.244925 -0.72243 0.562071" quat="0.583899 -0.198748 0.106056 -0.779944" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0548169 0.0200241 0.001" pos="0.171021 -0.635112 0.70363" quat="0.39281 -0.412379 -0.254353 -0.781632" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0946754 0.0302108 0.001" pos="-0.206042 -0.723989 0.596107" quat="0.690544 0.249688 -0.542376 -0.408208" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0573672 0.0184923 0.001" pos="0.1146 -0.795811 0.72424" quat="0.0229505 -0.5043 0.0796222 -0.859543" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111239 0.0348283 0.001" pos="-0.22137 -0.779118 0.452478" quat="0.613102 0.339439 -0.0270638 -0.71285" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0661415 0.0228465 0.001" pos="-0.113559 -0.512473 0.737424" quat="0.695035 0.121306 -0.144554 -0.693769" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0716804 0.0246939 0.001" pos="-0.108677 -0.656917 0.700758" quat="0.838863 -0.250811 -0.461226 -0.143781" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0516896 0.0178625 0.001" pos="-0.238699 -0.622672 0.630599" quat="0.252496 0.0897968 0.205624 0.941223" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.112964 0.0488835 0.001" pos="-0.20433 -0.797175 0.528129" quat="0.766567 -0.00930816 -0.0722013 -0.638025" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0525242 0.0203461 0.001" pos="-0.195215 -0.676153 0.664827" quat="0.620558 -0.347587 -0.136442 -0.689547" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0689607 0.0211366 0.001" pos="0.187905 -0.757192 0.743099" quat="0.861529 0.43085 -0.26503 -0.043536" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0493282 0.0193743 0.001" pos="-0.204156 -0.594626 0.59005" quat="0.673994 0.393498 -0.239095 0.57769" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0709746 0.0264867 0.001" pos="-0.126975 -0.732402 0.608265" quat="0.792635 0.0952819 0.0130609 -0.602063" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0823676 0.0247802 0.001" pos="0.211712 -0.481755 0.652727" quat="0.641236 0.363497 0.275397 0.617124" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104255 0.035084 0.001" pos="0.108101 -0.84904 0.690524" quat="0.681084 0.034492 0.0609896 -0.728845" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0778114 0.0285398 0.001" pos="0.299891 -0.576389 0.587236" quat="0.800155 -0.503706 0.190272 0.264252" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.05097 0.0192486 0.001" pos="0.195911 -0.79795 0.678202" quat="0.527987 0.4572 -0.411572 -0.585497" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0504108 0.0218811 0.001" pos="0.110504 -0.600442 0.724285" quat="0.16986 0.252326 0.262832 0.915641" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0947503 0.0319841 0.001" pos="-0.0505246 -0.291136 0.785494" quat="0.840379 -0.352488 -0.339729 0.232593" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0669842 0.0229313 0.001" pos="0.217011 -0.683431 0.664605" quat="0.656121 -0.448019 0.204586 -0.571776" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.053478 0.018384 0.001" pos="0.244314 -0.668361 0.677703" quat="0.733974 -0.395973 0.200017 -0.514276" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108538 0.0407965 0.001" pos="0.102223 -0.614308 0.726179" quat="0.582764 -0.221489 -0.659744 0.419604" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0577829 0.0226071 0.001" pos="-0.284999 -0.658563 0.515528" quat="0.182723 0.22464 -0.00619622 -0.957137" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.118583 0.05 0.001" pos="0.200574 -0.44683 0.666836" quat="0.580211 -0.435822 -0.346521 0.594422" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101672 0.0435963 0.001" pos="-0.203785 -0.620167 0.633367" quat="0.481671 0.531735 -0.330564 0.613171" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0775242 0.0239265 0.001" pos="0.131815 -0.562472 0.76347" quat="-0.178616 0.29616 0.591944 0.728003" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.073441 0.0274304 0.001" pos="0.234382 -0.685757 0.71495" quat="0.604819 -0.429624 0.131319 -0.657551" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105771 0.0328315 0.001" pos="-0.258281 -0.521314 0.553129" quat="0.559302 -0.0693107 -0.226167 0.794498" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0809432 0.0314694 0.001" pos="-0.200432 -0.581997 0.624368" quat="0.774202 0.160106 -0.433658 0.432341" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0798169 0.0246189 0.001" pos="0.11056 -0.544128 0.692658" quat="0.272297 0.239437 -0.00652204 0.931924" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.103717 0.0324627 0.001" pos="-0.247463 -0.594056 0.651877" quat="0.281491 0.0313364 -0.457728 0.842773" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0650376 0.0276695 0.001" pos="0.210803 -0.664286 0.66553" quat="0.629755 -0.374419 0.00390796 -0.680591" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0460804 0.0151474 0.001" pos="0.234049 -0.531871 0.672654" quat="0.891615 0.129838 0.2014 0.384192" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0620628 0.0239618 0.001" pos="-0.113994 -0.296273 0.704821" quat="0.693967 -0.160547 0.0456548 0.700393" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0828082 0.0279416 0.001" pos="-0.185586 -0.588024 0.617593" quat="0.800433 0.0372902 -0.513318 0.307282" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0614632 0.0240409 0.001" pos="0.0655547 -0.787332 0.693649" quat="0.396358 -0.112507 0.458711 -0.787291" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.109044 0.0372069 0.001" pos="-0.0405665 -0.190456 0.637687" quat="0.417359 0.00951064 -0.224737 0.880463" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0951368 0.0297389 0.001" pos="-0.206418 -0.507669 0.732897" quat="0.355826 0.0739042 0.155141 -0.918617" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0481891 0.0174124 0.001" pos="-0.128712 -0.366349 0.750107" quat="0.690056 0.198857 -0.344692 0.604538" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0427594 0.0162965 0.001" pos="0.159467 -0.739817 0.722932" quat="0.0452497 -0.470337 0.134253 -0.871041" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0486122 0.016274 0.001" pos="-0.181889 -0.383178 0.757901" quat="0.146961 -0.179953 0.377348 -0.896453" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0952207 0.0373925 0.001" pos="0.141463 -0.529329 0.725398" quat="0.503142 0.301959 -0.124283 0.800139" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106072 0.0436638 0.001" pos="0.28024 -0.554622 0.707831" quat="0.88996 0.348446 -0.0253952 0.293105" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.108153 0.0427043 0.001" pos="0.267219 -0.459475 0.646359" quat="0.796316 -0.217245 -0.0546193 0.561873" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.115923 0.0382247 0.001" pos="-0.242645 -0.783581 0.441647" quat="0.454517 0.497956 -0.177267 -0.716959" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.117874 0.0414 0.001" pos="0.110363 -0.23495 0.512484" quat="0.846137 -0.238222 0.343744 0.330367" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122646 0.05 0.001" pos="0.181477 -0.261426 0.650125" quat="0.932821 0.342698 -0.092546 0.0619534" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0412681 0.015 0.001" pos="0.259038 -0.628036 0.608062" quat="0.802456 0.434826 0.101755 -0.395773" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100628 0.043981 0.001" pos="0.0689034 -0.81569 0.742053" quat="0.15275 -0.352491 -0.0927955 -0.918589" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.107313 0.0445502 0.001" pos="0.237852 -0.522472 0.735892" quat="0.639613 0.369098 -0.250238 0.626134" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.122514 0.05 0.001" pos="-0.0251552 -0.487148 0.836562" quat="0.884164 -0.266389 -0.256066 -0.285867" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0859759 0.0300431 0.001" pos="-0.232751 -0.746162 0.593608" quat="0.651848 -0.318585 -0.273524 -0.631493" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0803929 0.0284988 0.001" pos="-0.174898 -0.619503 0.70662" quat="0.706605 0.198173 -0.647272 0.206094" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0793085 0.0248484 0.001" pos="-0.0809498 -0.693864 0.658838" quat="0.913285 0.097537 -0.302281 -0.254998" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120702 0.05 0.001" pos="0.230487 -0.694 0.702727" quat="0.698925 -0.36421 -0.0266682 -0.614934" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0516425 0.0175783 0.001" pos="0.234759 -0.61019 0.616416" quat="0.956853 -0.2844 0.0444929 -0.0396196" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0973809 0.0346132 0.001" pos="-0.213739 -0.505305 0.717901" quat="0.464318 0.163991 -0.237006 -0.837463" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0456077 0.0168076 0.001" pos="0.224608 -0.54822 0.684588" quat="0.728589 -0.201465 -0.341206 0.558702" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.121866 0.05 0.001" pos="0.0958814 -0.72052 0.702845" quat="0.296398 0.323081 -0.785966 -0.435917" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0425596 0.015 0.001" pos="-0.282489 -0.68327 0.513395" quat="0.155106 0.33021 -0.0674624 -0.928629" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.102228 0.0449215 0.001" pos="0.318433 -0.575234 0.571311" quat="0.750277 0.576336 0.305759 -0.106924" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.122372 0.0369236 0.001" pos="0.121608 -0.584323 0.740394" quat="-0.032176 0.537587 0.0576724 0.840618" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119289 0.0392798 0.001" pos="-0.246343 -0.587369 0.704312" quat="0.258275 0.326833 0.125936 0.900341" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0824064 0.0368654 0.001" pos="0.073196 -0.815599 0.686314" quat="0.484462 0.202983 -0.154906 -0.836719" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0410174 0.015 0.001" pos="0.232966 -0.723501 0.641814" quat="0.867941 0.464912 0.136672 -0.108881" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0403955 0.0163683 0.001" pos="-0.219331 -0.586406 0.572042" quat="0.265695 0.657359 0.400911 0.580134" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0714212 0.0298323 0.001" pos="-0.127831 -0.274277 0.719746" quat="0.692049 0.106725 0.319552 0.638408" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111074 0.0428101 0.001" pos="-0.159251 -0.473965 0.839373" quat="0.678076 -0.258432 -0.422652 -0.542947" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117456 0.05 0.001" pos="-0.320623 -0.641771 0.433214" quat="0.194851 -0.228272 0.413405 0.859664" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0708785 0.0252584 0.001" pos="-0.193506 -0.617885 0.625363" quat="0.808899 0.16024 -0.524471 0.211981" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0469663 0.0156917 0.001" pos="-0.226834 -0.721054 0.562187" quat="0.744619 0.162067 -0.313242 -0.566707" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0754281 0.0264583 0.001" pos="0.158548 -0.809516 0.701155" quat="0.488163 0.267702 -0.582601 -0.592122" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0576109 0.0193166 0.001" pos="0.27693 -0.591071 0.62588" quat="0.886096 -0.410647 0.214218 -0.0177216" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0862848 0.0281444 0.001" pos="-0.178331 -0.745148 0.485257" quat="0.730683 0.170888 -0.0666054 -0.657619" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.077306 0.0326528 0.001" pos="0.296177 -0.545168 0.659681" quat="0.810749 -0.443412 -0.0375723 0.380343" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.100189 0.0415283 0.001" pos="-0.279812 -0.725325 0.517" quat="0.407609 0.223522 -0.260911 -0.84606" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0442767 0.0166038 0.001" pos="-0.231574 -0.72083 0.562421" quat="0.756093 -0.0388963 -0.133671 -0.639486" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.107314 0.0461645 0.001" pos="0.0977408 -0.562687 0.750902" quat="0.183566 0.359893 0.14045 0.903911" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.115316 0.0383248 0.001" pos="0.00103544 -0.69671 0.661414" quat="0.0548541 0.0305623 -0.11983 0.990807" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.104135 0.0357453 0.001" pos="-0.0410529 -0.305269 0.806816" quat="0.758018 0.517637 -0.10857 0.381672" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.074994 0.0249258 0.001" pos="-0.275382 -0.660461 0.44425" quat="-0.132223 0.341072 -0.353714 -0.860856" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.112879 0.0396815 0.001" pos="0.21686 -0.659068 0.752039" quat="0.162913 -0.659352 0.18772 -0.70956" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0819879 0.0286636 0.001" pos="-0.133847 -0.733056 0.63463" quat="0.79608 0.149792 -0.259646 -0.52574" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.10116 0.0368179 0.001" pos="-0.251445 -0.440948 0.663745" quat="0.106108 0.301524 -0.125342 -0.939209" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0994065 0.0345899 0.001" pos="-0.283999 -0.637184 0.54941" quat="0.034037 0.332976 -0.0683339 -0.93984" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.118855 -0.331894 0.3" quat="0.961528 0 0 -0.274708" material="board"/>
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
    <body name="avocado" pos="-0.00885525 -0.371894 0.593679" quat="0.996529 -0.0644269 0.0527184 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0219371 0.0219371 0.0281198" pos="0 0 -0.000279806" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0216595 0.0216595 0.0280317" pos="0 0 0.000367964" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0263996 -0.00109257 -0.00117205 0.0522417" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00109257 -0.00117205 0.0522417 -0.00437028 -0.0046882 0.0780837" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00437028 -0.0046882 0.0780837 -0.00983313 -0.0105485 0.103926" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0142994 -0.102924 0.553463" xyaxes="-0.999795 -0.0202366 0 -0.00299181 0.147811 0.989011" fovy="69.4"/>
  </worldbody>
</mujoco>
