<mujoco model="hard-v2-252">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.275494" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.275494 0.108276 -0.634631 0.53383" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.108276 -0.634631 0.53383 0.180045 -0.628929 0.752449" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.180045 -0.628929 0.752449 0.266811 -0.591233 0.860852" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.180045 -0.628929 0.752449 0.299125 -0.660357 0.885466" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.180045 -0.628929 0.752449 0.285145 -0.605659 0.860877" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.108276 -0.634631 0.53383 0.183115 -0.789699 0.642307" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.183115 -0.789699 0.642307 0.249799 -0.886939 0.681413" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.183115 -0.789699 0.642307 0.182824 -0.892018 0.73195" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.275494 0.0291443 -0.425707 0.437857" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0291443 -0.425707 0.437857 0.0213063 -0.30453 0.495866" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0213063 -0.30453 0.495866 -0.0125146 -0.241165 0.517131" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0213063 -0.30453 0.495866 0.00444725 -0.241668 0.494802" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0291443 -0.425707 0.437857 0.0403085 -0.316322 0.509634" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0403085 -0.316322 0.509634 0.0159832 -0.241063 0.538006" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0403085 -0.316322 0.509634 0.0628672 -0.243231 0.532772" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0403085 -0.316322 0.509634 0.0210011 -0.269714 0.580346" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0291443 -0.425707 0.437857 0.0313179 -0.322429 0.505231" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0313179 -0.322429 0.505231 0.0750602 -0.261272 0.567435" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0313179 -0.322429 0.505231 0.00991588 -0.266935 0.550913" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0313179 -0.322429 0.505231 0.035522 -0.241328 0.511508" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.275494 -0.0512446 -0.544536 0.489932" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0512446 -0.544536 0.489932 -0.123653 -0.490905 0.607694" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.123653 -0.490905 0.607694 -0.140813 -0.428003 0.677981" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.123653 -0.490905 0.607694 -0.184637 -0.481623 0.673544" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.123653 -0.490905 0.607694 -0.14648 -0.415097 0.672631" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0512446 -0.544536 0.489932 -0.121351 -0.451958 0.613845" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.121351 -0.451958 0.613845 -0.163916 -0.448952 0.707465" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.121351 -0.451958 0.613845 -0.142103 -0.359053 0.673964" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.121351 -0.451958 0.613845 -0.117221 -0.405502 0.724802" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.118895 -0.424329 0.679834 0.0525114 -0.368515 0.650086" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.117862 0.05 0.001" pos="-0.100023 -0.283257 0.685428" quat="0.724421 0.206213 0.278195 0.596069" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0928292 0.0349954 0.001" pos="0.353596 -0.615368 0.808952" quat="0.977575 -0.0989206 0.172626 -0.0690053" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.124691 0.0374109 0.001" pos="-0.0611491 -0.265177 0.627967" quat="0.0233129 0.419887 0.0911425 0.902687" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0520892 0.0210544 0.001" pos="0.0594767 -0.223994 0.554199" quat="0.926311 0.0453239 -0.029531 0.372856" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0932691 0.0355112 0.001" pos="-0.0304899 -0.189858 0.533463" quat="0.36664 -0.340757 -0.285583 0.817253" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.112469 0.0489569 0.001" pos="0.103592 -0.296302 0.672108" quat="0.835646 -0.350246 -0.336083 -0.257043" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0919566 0.0295098 0.001" pos="0.310889 -0.71935 0.785294" quat="0.874538 0.226846 0.0932138 -0.418373" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0498075 0.0211596 0.001" pos="0.0176876 -0.210356 0.457446" quat="0.444671 -0.405799 0.244207 0.760236" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.069192 0.0232582 0.001" pos="-0.054562 -0.214349 0.500616" quat="0.0772016 -0.274017 -0.324892 0.901887" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0512113 0.0159345 0.001" pos="-0.209477 -0.470329 0.660681" quat="0.1721 0.0190653 0.340718 -0.924083" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0944244 0.0292763 0.001" pos="0.163221 -0.663111 0.863019" quat="0.158217 -0.590172 0.0719853 -0.788341" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0681122 0.0290174 0.001" pos="0.0736876 -0.194859 0.466485" quat="0.60689 -0.445489 0.19215 0.629526" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.111955 0.0421321 0.001" pos="-0.00820717 -0.208764 0.610428" quat="0.295567 0.416647 0.0342921 0.858993" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0412528 0.015 0.001" pos="0.0312792 -0.209337 0.457397" quat="0.859352 0.00288636 0.388006 0.333102" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117579 0.05 0.001" pos="-0.085002 -0.37077 0.775413" quat="0.864357 0.19231 -0.24271 0.396226" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0934369 0.0412877 0.001" pos="-0.0792341 -0.338188 0.759766" quat="0.726649 -0.511662 -0.426716 -0.167622" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0994112 0.0316899 0.001" pos="0.0783504 -0.896022 0.760848" quat="0.134726 -0.158392 -0.266852 -0.941037" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105821 0.0370954 0.001" pos="-0.0557604 -0.342383 0.67224" quat="0.894465 0.227838 0.119698 0.365642" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.116404 0.0425251 0.001" pos="0.101534 -0.172241 0.483958" quat="0.87929 0.127749 0.24264 0.38943" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114648 0.044404 0.001" pos="0.284088 -0.781839 0.92114" quat="0.667774 -0.115101 -0.109385 -0.727231" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0907908 0.0402924 0.001" pos="0.0237391 -0.168979 0.548147" quat="0.700855 -0.147453 0.0710677 0.694269" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0837805 0.0304224 0.001" pos="-0.0764681 -0.257054 0.577569" quat="0.0690964 -0.00171706 0.0800738 0.99439" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0816617 0.0246004 0.001" pos="-0.155544 -0.398485 0.693955" quat="0.703398 0.220697 -0.104952 0.667465" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0688444 0.025803 0.001" pos="0.209135 -0.958182 0.698756" quat="0.506915 -0.0232438 -0.165255 -0.845688" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.092345 0.0308468 0.001" pos="-0.112318 -0.37152 0.767507" quat="0.777423 -0.132179 -0.609557 -0.0811349" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.118706 0.0426205 0.001" pos="0.180153 -0.98087 0.730416" quat="0.509093 -0.104632 -0.225825 -0.823941" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.119104 0.05 0.001" pos="-0.101224 -0.270241 0.589266" quat="0.00990966 0.326246 -0.000845829 0.945232" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.103399 0.0331938 0.001" pos="-0.229454 -0.380476 0.753012" quat="0.1122 0.115976 -0.0426033 0.985974" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0422058 0.0179837 0.001" pos="-0.0384903 -0.229491 0.526786" quat="0.122766 -0.0793673 0.142043 0.979006" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0909343 0.0339906 0.001" pos="-0.237808 -0.39252 0.66293" quat="0.289013 0.0347194 0.329116 0.898303" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.05474 0.0172066 0.001" pos="-0.0809092 -0.408519 0.650618" quat="0.8516 -0.391556 -0.157581 0.310855" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0467005 0.0202887 0.001" pos="-0.140445 -0.391534 0.680381" quat="0.722942 0.0236624 -0.182684 0.665899" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0489317 0.0181809 0.001" pos="0.29275 -0.720297 0.906539" quat="0.667966 0.0715132 -0.320174 -0.667979" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.113815 0.047809 0.001" pos="-0.247369 -0.355187 0.622342" quat="0.274278 -0.172327 0.0835634 0.942386" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0717091 0.0309232 0.001" pos="-0.123381 -0.457867 0.757497" quat="0.716291 -0.295712 -0.462116 -0.431197" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112067 0.0388686 0.001" pos="-0.0622719 -0.207169 0.546734" quat="0.322713 0.138659 -0.0660797 0.933951" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11184 0.0340108 0.001" pos="0.0981966 -0.169078 0.579085" quat="0.791226 -0.422215 -0.203359 0.392863" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.124918 0.0382703 0.001" pos="0.271683 -0.976507 0.576172" quat="0.756985 0.0719655 0.452525 -0.465849" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0565246 0.0216758 0.001" pos="-0.0840924 -0.459424 0.750687" quat="0.803135 -0.301155 -0.183385 -0.480261" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.104127 0.0394352 0.001" pos="-0.0758308 -0.341413 0.769157" quat="0.836911 0.273403 -0.409889 0.238375" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.102561 0.0435185 0.001" pos="0.358612 -0.888925 0.636956" quat="0.948118 0.252717 0.18398 -0.0579468" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0400508 0.015 0.001" pos="0.0437003 -0.244386 0.609082" quat="0.34819 0.310376 -0.387236 0.795285" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0760813 0.0316114 0.001" pos="-0.230889 -0.345485 0.689089" quat="0.0557691 0.097416 0.208374 0.971586" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0594929 0.0184633 0.001" pos="-0.157773 -0.378496 0.730862" quat="0.733528 0.0562975 -0.163647 0.657257" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0909881 0.0376414 0.001" pos="-0.122896 -0.441107 0.766847" quat="0.70941 -0.306438 -0.536692 -0.338814" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0948102 0.0385329 0.001" pos="-0.243249 -0.368266 0.669416" quat="0.100421 0.032012 -0.310306 0.944776" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0733669 0.0294086 0.001" pos="0.274333 -0.50802 0.842984" quat="0.708872 -0.291068 -0.188305 0.614264" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119536 0.0493807 0.001" pos="-0.21486 -0.329502 0.693794" quat="0.492414 0.183459 0.2517 0.812723" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0676758 0.0208876 0.001" pos="-0.143628 -0.375883 0.740399" quat="0.764099 0.197111 -0.104521 0.605289" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0863759 0.0310654 0.001" pos="0.335465 -0.856281 0.702819" quat="0.930858 0.329748 -0.105143 0.117112" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0725612 0.0290157 0.001" pos="-0.0130433 -0.182647 0.451997" quat="0.441168 -0.549865 -0.0395437 0.708135" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0519711 0.0200827 0.001" pos="0.25959 -0.685886 0.771507" quat="0.899968 -0.0392698 0.209013 -0.380565" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0975638 0.0325112 0.001" pos="0.0530512 -0.158411 0.546101" quat="0.835462 0.282887 -0.00445136 0.471125" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0426143 0.0154154 0.001" pos="0.105709 -0.255934 0.503606" quat="0.965409 0.126465 0.196398 0.115844" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.054403 0.0196806 0.001" pos="-0.194487 -0.370615 0.630137" quat="0.189871 -0.15556 -0.0800689 0.966095" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.105752 0.0413189 0.001" pos="0.0327505 -0.185468 0.404489" quat="0.531142 -0.454326 0.266682 0.663594" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.041467 0.0177231 0.001" pos="0.329958 -0.583711 0.834446" quat="0.945998 0.0435807 0.256317 0.193625" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.115456 0.0360348 0.001" pos="-0.17317 -0.328125 0.553041" quat="0.47678 -0.319288 0.115112 0.810854" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0809278 0.0356432 0.001" pos="-0.17786 -0.367699 0.600306" quat="0.52427 -0.158992 0.283339 0.787135" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.061476 0.0253688 0.001" pos="-0.196085 -0.433388 0.727889" quat="0.12413 -0.40035 0.0172576 -0.907752" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0815137 0.0313783 0.001" pos="0.0980838 -0.214872 0.532533" quat="0.919873 -0.105804 -0.0973334 0.364918" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.122391 0.05 0.001" pos="0.111449 -0.143698 0.529261" quat="0.896173 0.205928 0.119114 0.374538" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.106479 0.0375725 0.001" pos="0.327238 -0.85908 0.604491" quat="0.964079 -0.00804905 0.261402 -0.0464397" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0674194 0.0288935 0.001" pos="0.229459 -0.690037 0.830411" quat="0.768884 -0.0518553 -0.300965 -0.561738" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0886456 0.0374115 0.001" pos="0.0194213 -0.208622 0.470934" quat="0.689706 -0.130088 0.270351 0.659009" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0870205 0.0339223 0.001" pos="-0.113907 -0.239104 0.506018" quat="0.0197286 -0.051852 0.178969 0.982289" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0663439 0.0262646 0.001" pos="0.0951862 -0.2522 0.592635" quat="0.854228 -0.13939 -0.49879 0.0455363" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0534568 0.0180347 0.001" pos="0.241196 -0.534057 0.882174" quat="0.559555 0.185428 -0.0894668 0.802814" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.111328 0.0473125 0.001" pos="0.283537 -0.687918 0.938553" quat="0.524345 -0.546868 0.0715131 -0.648755" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0916243 0.0358531 0.001" pos="0.189245 -0.530407 0.88108" quat="0.515883 0.152583 -0.32469 0.77792" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0575992 0.0238532 0.001" pos="-0.206174 -0.436527 0.697049" quat="0.156539 -0.200722 -0.362491 -0.896553" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.063462 0.0195614 0.001" pos="0.240048 -0.613439 0.915705" quat="0.103843 -0.563824 -0.107246 -0.812291" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0754331 0.0265578 0.001" pos="-0.252702 -0.453897 0.691009" quat="-0.0401518 0.0865842 -0.660948 -0.744338" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100797 0.0367482 0.001" pos="-0.0895922 -0.242791 0.51881" quat="0.209834 -0.0196952 -0.554692 0.804921" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115062 0.0460673 0.001" pos="0.330282 -0.493584 0.824574" quat="0.831683 -0.1585 0.0127098 0.531995" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0653195 0.0219803 0.001" pos="0.107895 -0.915062 0.741827" quat="0.1819 -0.0204339 -0.324111 -0.928142" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.112116 0.0431595 0.001" pos="0.266862 -0.97842 0.691568" quat="0.734252 -0.539845 0.361317 -0.197208" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0814982 0.0303653 0.001" pos="-0.197311 -0.358929 0.717084" quat="0.567115 0.0731223 0.0178687 0.820192" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0594118 0.0201174 0.001" pos="0.360505 -0.677769 0.848832" quat="0.962775 0.0247015 0.234762 -0.131685" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115972 0.05 0.001" pos="-0.0610515 -0.232904 0.443456" quat="0.201026 -0.332997 -0.0454793 0.920127" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0705521 0.0311669 0.001" pos="0.0926223 -0.253702 0.624313" quat="0.951404 -0.115817 -0.277946 0.0645255" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0997366 0.0315653 0.001" pos="0.254367 -0.720274 0.972478" quat="0.435237 -0.339886 -0.25016 -0.795277" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0825932 0.0252503 0.001" pos="0.219141 -0.636104 0.922199" quat="0.38809 -0.455487 -0.243293 -0.763365" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0455777 0.0204028 0.001" pos="0.307509 -0.658469 0.880385" quat="0.813476 -0.151171 -0.0950815 -0.553502" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.116418 0.0474309 0.001" pos="0.320208 -0.84385 0.58816" quat="0.957478 0.0531414 0.273471 -0.0750017" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121204 0.0398607 0.001" pos="-0.264404 -0.526116 0.670028" quat="0.294832 0.0348157 0.0328295 -0.95435" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0816371 0.0338984 0.001" pos="0.0760201 -0.227997 0.618734" quat="0.767079 -0.0457874 -0.61943 0.160624" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0971043 0.0383043 0.001" pos="0.0256133 -0.189831 0.62403" quat="0.185422 0.547231 0.16434 0.799468" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0761485 0.026275 0.001" pos="-0.158476 -0.399216 0.641937" quat="0.458943 0.451173 0.448177 0.620445" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0868914 0.0323488 0.001" pos="-0.223598 -0.453845 0.731467" quat="0.275997 -0.132614 -0.593235 -0.744521" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0880743 0.0289163 0.001" pos="0.113324 -0.20439 0.455565" quat="0.842902 0.217352 0.467929 0.152701" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0763026 0.0296636 0.001" pos="-0.000899436 -0.186487 0.51388" quat="0.390032 -0.120912 -0.0590651 0.910915" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0999168 0.0394023 0.001" pos="-0.0740359 -0.222979 0.492248" quat="0.233197 -0.250668 -0.0726652 0.936752" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0752848 0.0262613 0.001" pos="0.351393 -0.719032 0.845574" quat="0.889912 -0.180239 0.26937 -0.320953" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0824615 0.0272521 0.001" pos="-0.230524 -0.448086 0.684764" quat="0.00923132 -0.130191 0.0813967 -0.988099" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0827331 0.0298823 0.001" pos="0.24885 -0.582348 0.948575" quat="0.113564 0.549019 0.0462065 0.826768" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104787 0.0395193 0.001" pos="-0.117881 -0.235551 0.468037" quat="0.0660239 -0.195484 0.0414627 0.977603" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0783502 0.0338872 0.001" pos="-0.0713908 -0.374445 0.652099" quat="0.906592 -0.207099 -0.0781108 0.359303" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0863554 0.0377778 0.001" pos="-0.0307171 -0.210466 0.521693" quat="0.459376 -0.0248872 0.320126 0.828175" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0956884 0.0356057 0.001" pos="-0.0742812 -0.230045 0.601116" quat="-0.0201308 0.303074 0.225699 0.925635" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0666529 0.0245894 0.001" pos="-0.145605 -0.375534 0.736342" quat="0.624414 -0.46481 -0.54144 0.31765" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0873624 0.028799 0.001" pos="-0.213767 -0.537849 0.716967" quat="0.503262 0.0567978 -0.187211 -0.841697" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0664761 0.0199679 0.001" pos="-0.074936 -0.381045 0.687652" quat="0.944165 0.11325 -0.0258749 0.308315" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0726291 0.0259932 0.001" pos="0.0374264 -0.191349 0.516147" quat="0.807953 0.0646813 0.286422 0.510873" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0612636 0.0245408 0.001" pos="0.213717 -0.701639 0.858886" quat="0.589352 -0.0952028 -0.379242 -0.706948" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.110946 0.0406223 0.001" pos="0.186282 -0.305393 0.5639" quat="0.905608 -0.405111 0.00457339 -0.125455" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.120388 0.0403248 0.001" pos="-0.209288 -0.561525 0.641038" quat="0.452243 0.0782334 -0.199647 -0.865735" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0981737 0.0349226 0.001" pos="-0.0563819 -0.29107 0.659153" quat="0.885256 -0.296908 -0.066588 0.351759" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0705821 -0.309171 0.3" quat="0.970702 0 0 -0.240287" material="board"/>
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
    <body name="avocado" pos="0.0394179 -0.349171 0.573636" quat="0.999907 0.0136047 -0.000750291 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211238 0.0211238 0.026307" pos="0 0 -0.00143685" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0197188 0.0197188 0.0258543" pos="0 0 0.00188956" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0257438 0.00146762 -0.00191754 0.0428055" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00146762 -0.00191754 0.0428055 0.00587047 -0.00767017 0.0598671" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00587047 -0.00767017 0.0598671 0.0132085 -0.0172579 0.0769288" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0653009 -0.0184968 0.572233" xyaxes="-0.996195 0.0871523 0 -0.00256072 -0.0292703 0.999568" fovy="69.4"/>
  </worldbody>
</mujoco>
