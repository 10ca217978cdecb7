<mujoco model="hard-v1-112">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.26314" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.26314 -0.0314284 -0.420141 0.515679" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0314284 -0.420141 0.515679 -0.107927 -0.339323 0.640346" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.107927 -0.339323 0.640346 -0.17748 -0.287091 0.673835" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.107927 -0.339323 0.640346 -0.190545 -0.298643 0.691205" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.107927 -0.339323 0.640346 -0.109713 -0.305846 0.744883" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0314284 -0.420141 0.515679 -0.131296 -0.405507 0.673776" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.131296 -0.405507 0.673776 -0.199351 -0.419572 0.772026" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.131296 -0.405507 0.673776 -0.219635 -0.350143 0.73606" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.26314 -0.0690019 -0.540546 0.496642" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0690019 -0.540546 0.496642 -0.147042 -0.611115 0.640623" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.147042 -0.611115 0.640623 -0.177924 -0.685495 0.722278" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.147042 -0.611115 0.640623 -0.212302 -0.688927 0.733007" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0690019 -0.540546 0.496642 -0.203067 -0.572945 0.59471" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.203067 -0.572945 0.59471 -0.273254 -0.632177 0.65675" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.203067 -0.572945 0.59471 -0.309375 -0.542749 0.639029" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0690019 -0.540546 0.496642 -0.159819 -0.624636 0.59858" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.159819 -0.624636 0.59858 -0.194011 -0.696997 0.670076" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.159819 -0.624636 0.59858 -0.243009 -0.628514 0.672616" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.159819 -0.624636 0.59858 -0.224882 -0.702301 0.6571" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.26314 0.0310356 -0.6391 0.466592" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0310356 -0.6391 0.466592 -0.0158774 -0.777268 0.537194" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0158774 -0.777268 0.537194 0.0127545 -0.857943 0.619884" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0158774 -0.777268 0.537194 -0.0350724 -0.851958 0.631596" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0310356 -0.6391 0.466592 0.114681 -0.706318 0.602584" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.114681 -0.706318 0.602584 0.186315 -0.790632 0.666737" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.114681 -0.706318 0.602584 0.130846 -0.749404 0.718485" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.114681 -0.706318 0.602584 0.137096 -0.735628 0.702651" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.26314 0.0704077 -0.508476 0.430927" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0704077 -0.508476 0.430927 0.127707 -0.433815 0.524583" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.127707 -0.433815 0.524583 0.122603 -0.377262 0.591124" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.127707 -0.433815 0.524583 0.134818 -0.363592 0.589738" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.127707 -0.433815 0.524583 0.160574 -0.362154 0.547435" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0704077 -0.508476 0.430927 0.0852497 -0.427133 0.540223" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0852497 -0.427133 0.540223 0.0906222 -0.389239 0.639707" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0852497 -0.427133 0.540223 0.0672013 -0.384176 0.630255" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0852497 -0.427133 0.540223 0.0850555 -0.396858 0.624384" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0704077 -0.508476 0.430927 0.0893893 -0.425066 0.527372" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0893893 -0.425066 0.527372 0.115902 -0.389515 0.609007" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0893893 -0.425066 0.527372 0.141075 -0.400334 0.590443" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0893893 -0.425066 0.527372 0.0824545 -0.343174 0.56527" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.107927 -0.339323 0.640346 -0.0422695 -0.370612 0.611865" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.12285 0.0443592 0.001" pos="-0.0725972 -0.712578 0.803577" quat="0.859608 -0.370903 -0.256345 -0.240401" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.053107 0.0218175 0.001" pos="-0.188955 -0.754019 0.647321" quat="0.834171 -0.033213 0.0358996 -0.549333" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0930413 0.0379934 0.001" pos="0.166855 -0.309347 0.619146" quat="0.942338 0.0280378 -0.269224 0.196805" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.073918 0.025476 0.001" pos="-0.266637 -0.464599 0.738894" quat="0.302666 0.0966946 0.222444 -0.921717" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0633695 0.021943 0.001" pos="0.195555 -0.356686 0.611469" quat="0.864032 0.0309846 -0.488123 0.119266" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0780982 0.0291984 0.001" pos="-0.184624 -0.74225 0.727275" quat="0.797496 -0.248288 -0.365668 -0.410659" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0768988 0.0282218 0.001" pos="-0.105701 -0.791594 0.617741" quat="0.123626 0.206249 -0.0798747 0.967367" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0942947 0.0330702 0.001" pos="-0.22929 -0.725926 0.654417" quat="0.795118 0.108084 -0.129387 -0.58255" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102826 0.033684 0.001" pos="-0.112741 -0.741733 0.701003" quat="0.863786 -0.123741 -0.0369523 -0.487029" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124386 0.0452131 0.001" pos="-0.319192 -0.675815 0.56904" quat="0.111135 0.195639 0.328966 -0.917146" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122421 0.0450281 0.001" pos="-0.223895 -0.295081 0.821393" quat="0.577202 0.262635 0.0191293 0.772978" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0544795 0.0179752 0.001" pos="0.186847 -0.370589 0.570824" quat="0.85039 -0.473145 -0.156592 0.168671" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.121213 0.0428323 0.001" pos="0.268706 -0.710733 0.705968" quat="0.947883 -0.304305 -0.070569 0.0627439" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119434 0.049744 0.001" pos="-0.297387 -0.34743 0.681185" quat="0.230592 0.0292887 -0.238322 -0.942959" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0647423 0.0238997 0.001" pos="0.152603 -0.687485 0.763778" quat="0.797076 -0.0329851 -0.375812 0.471538" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0550757 0.0187119 0.001" pos="-0.238314 -0.68856 0.721778" quat="0.295323 0.543741 -0.267566 0.738606" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.101834 0.0379055 0.001" pos="0.176623 -0.319097 0.542732" quat="0.898564 -0.0646973 0.108069 0.420378" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0754182 0.0276848 0.001" pos="0.207489 -0.366321 0.588087" quat="0.947026 0.251263 -0.0614045 0.190361" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0832657 0.0364661 0.001" pos="-0.0660572 -0.890246 0.570666" quat="0.408489 0.0907245 -0.124814 -0.899626" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0412131 0.0160674 0.001" pos="-0.199034 -0.733466 0.695263" quat="0.722192 0.449722 -0.520917 -0.069528" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.110152 0.0475369 0.001" pos="-0.154201 -0.612299 0.742175" quat="0.645587 0.458619 -0.455069 0.407183" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0576911 0.0224346 0.001" pos="0.116026 -0.315798 0.555506" quat="0.672337 0.0172418 0.334236 0.660266" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.119602 0.05 0.001" pos="-0.276945 -0.755508 0.642659" quat="0.311878 0.331708 -0.103135 -0.884344" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0987665 0.0362638 0.001" pos="0.0941285 -0.4668 0.687812" quat="0.474189 -0.429533 -0.0699077 -0.765349" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0431117 0.0159709 0.001" pos="0.120609 -0.381411 0.645919" quat="0.967287 0.0760114 -0.225888 0.0869066" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0779008 0.0302971 0.001" pos="-0.143489 -0.232812 0.698864" quat="0.555616 0.0758267 0.161024 0.812165" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0680006 0.0265658 0.001" pos="0.109616 -0.331712 0.619817" quat="0.494637 0.298431 0.0753112 0.812774" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0805917 0.0301349 0.001" pos="-0.262152 -0.357888 0.654931" quat="0.140163 -0.300621 0.213764 0.91885" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0415784 0.015 0.001" pos="0.0930317 -0.337805 0.611036" quat="0.494514 0.230957 0.324544 0.772519" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0603827 0.0188635 0.001" pos="0.0832839 -0.847374 0.644306" quat="0.953993 -0.240222 -0.177077 0.0288913" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0817676 0.0312539 0.001" pos="-0.263768 -0.330551 0.67927" quat="0.22878 -0.0425129 0.0576502 -0.970839" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0873467 0.0341955 0.001" pos="-0.283765 -0.668693 0.70598" quat="0.0818931 0.218291 0.207593 0.950025" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0624237 0.0233064 0.001" pos="0.132832 -0.348868 0.65124" quat="0.925102 0.260815 -0.0713322 0.266595" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0510268 0.0204571 0.001" pos="0.213396 -0.386413 0.548859" quat="0.996744 0.016167 -0.0758597 0.0220109" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0934384 0.0410576 0.001" pos="-0.30344 -0.646861 0.626691" quat="0.109024 0.0111676 0.344083 0.932521" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0989648 0.0399446 0.001" pos="-0.349968 -0.602105 0.721533" quat="0.500041 -0.191757 -0.489138 -0.688428" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0976772 0.040319 0.001" pos="-0.173766 -0.289058 0.80631" quat="0.785637 0.110812 -0.398311 0.460265" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0731903 0.0222206 0.001" pos="-0.10083 -0.881792 0.586679" quat="0.236612 0.210086 -0.288538 -0.903673" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.114105 0.0355373 0.001" pos="-0.187335 -0.274366 0.835472" quat="0.78982 0.0357033 -0.469701 0.392799" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.081687 0.0349864 0.001" pos="-0.27131 -0.717886 0.669581" quat="0.545654 0.130068 -0.22476 -0.79676" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0737323 0.0287132 0.001" pos="0.0407252 -0.89429 0.6477" quat="0.960314 -0.0604754 -0.0846146 -0.258806" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0665995 0.0266461 0.001" pos="-0.311515 -0.520768 0.71133" quat="0.391734 0.51897 -0.247565 0.71828" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.056073 0.0248574 0.001" pos="0.10637 -0.798416 0.704569" quat="0.518591 -0.150763 0.147498 -0.8286" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0830041 0.0258232 0.001" pos="-0.257453 -0.488827 0.680094" quat="0.668361 -0.0767707 -0.56335 0.479621" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.121375 0.05 0.001" pos="0.209116 -0.332068 0.623463" quat="0.849766 -0.465341 -0.13522 0.207533" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.107645 0.0408645 0.001" pos="0.208853 -0.834302 0.686914" quat="0.868718 -0.271029 0.181068 -0.372942" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.1176 0.0364871 0.001" pos="-0.20965 -0.640776 0.781908" quat="0.414534 0.499093 -0.255737 0.716705" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0800019 0.0347249 0.001" pos="-0.32837 -0.449684 0.637167" quat="0.632475 -0.00019972 0.0152526 0.77443" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0953518 0.0350149 0.001" pos="-0.037547 -0.937185 0.571087" quat="0.509192 0.19915 -0.0450797 -0.836081" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.103136 0.037153 0.001" pos="0.182251 -0.825971 0.644408" quat="0.85594 0.0366958 0.0423927 -0.514026" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0666128 0.0244696 0.001" pos="0.0121476 -0.33519 0.593894" quat="0.0937099 0.232852 0.14241 0.957454" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0524711 0.0192715 0.001" pos="0.155192 -0.391031 0.627573" quat="0.968191 0.225647 -0.0771435 0.0757482" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0626183 0.0226852 0.001" pos="0.228409 -0.830588 0.615198" quat="0.873125 0.0938861 0.344559 -0.331838" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0952349 0.0421537 0.001" pos="0.140873 -0.305852 0.62652" quat="0.886884 0.193629 0.0531345 0.416077" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0946315 0.0381319 0.001" pos="-0.28079 -0.596297 0.571685" quat="0.134616 -0.260221 -0.0269107 0.95574" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0778014 0.0334044 0.001" pos="-0.28351 -0.654341 0.696181" quat="0.291349 0.185489 -0.375217 0.860187" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0801825 0.0244323 0.001" pos="0.22039 -0.694114 0.722611" quat="0.884179 0.394684 -0.00707755 0.249805" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.084035 0.0261338 0.001" pos="-0.159758 -0.28782 0.757917" quat="0.7857 0.107037 -0.21869 0.568677" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0836001 0.0303425 0.001" pos="-0.159828 -0.663229 0.746211" quat="0.769259 0.196413 -0.555908 0.246229" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0792729 0.0278587 0.001" pos="-0.265176 -0.727456 0.58113" quat="0.150719 0.424629 -0.243378 -0.858919" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0691632 0.0265379 0.001" pos="0.0776224 -0.38101 0.641009" quat="0.0499186 -0.406332 -0.0368208 -0.911618" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0899018 0.0306122 0.001" pos="-0.255417 -0.333565 0.724722" quat="0.267967 -0.224603 -0.139954 -0.926369" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.120735 0.046549 0.001" pos="0.226467 -0.654764 0.698868" quat="0.889388 0.312479 -0.100581 0.318165" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0976409 0.0433325 0.001" pos="-0.0694307 -0.875958 0.694777" quat="0.233907 -0.283685 -0.407393 -0.835967" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108721 0.047913 0.001" pos="0.0152722 -0.34314 0.664051" quat="0.178906 0.247613 0.0708224 0.94956" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.120899 0.0479403 0.001" pos="-0.307823 -0.427346 0.698124" quat="-0.0318275 0.179685 -0.396322 -0.899794" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0411241 0.015 0.001" pos="0.0674539 -0.869474 0.614891" quat="0.94753 -0.299156 0.0738122 -0.0851127" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0897191 0.0339876 0.001" pos="0.206837 -0.38865 0.61601" quat="0.889912 -0.1283 -0.43762 0.00915998" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0668038 0.0224412 0.001" pos="-0.240088 -0.653857 0.571778" quat="0.249425 0.195551 0.268581 -0.909621" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0563221 0.0245348 0.001" pos="-0.0771016 -0.821782 0.680686" quat="0.182116 0.414958 0.12227 0.883003" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112861 0.0485959 0.001" pos="-0.0818982 -0.925814 0.586031" quat="0.407139 0.0492628 -0.0568662 -0.910262" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.124859 0.05 0.001" pos="-0.389107 -0.64811 0.675248" quat="0.438159 -0.0484766 -0.218825 -0.870507" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0611638 0.0211266 0.001" pos="-0.302679 -0.483096 0.601958" quat="0.586427 -0.0494562 0.208634 0.781108" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0829195 0.0361675 0.001" pos="0.0369374 -0.343109 0.635824" quat="0.265218 0.202796 0.0335619 0.942023" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.11985 0.0479062 0.001" pos="-0.396226 -0.624552 0.601939" quat="0.035793 -0.206787 0.0324208 0.977193" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0794497 0.0325899 0.001" pos="0.0481994 -0.724475 0.746168" quat="0.210465 0.180289 -0.462697 0.842088" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0814337 0.0247882 0.001" pos="0.174669 -0.330724 0.637469" quat="0.702492 0.282329 -0.491818 0.430012" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0963736 0.0433012 0.001" pos="-0.163196 -0.265603 0.71758" quat="0.718437 0.238111 0.149205 0.636309" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0964789 0.0332258 0.001" pos="0.0966677 -0.270992 0.540776" quat="0.523063 -0.235152 0.0522988 0.817541" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100135 0.0398617 0.001" pos="-0.254207 -0.350997 0.692166" quat="0.286808 0.0180921 0.363146 0.886306" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.116221 0.040055 0.001" pos="0.224802 -0.320622 0.445956" quat="0.846882 0.218551 0.470316 0.117598" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0472014 0.0174707 0.001" pos="-0.280814 -0.66577 0.643852" quat="0.314909 0.223443 -0.0521072 -0.920972" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0497721 0.0183458 0.001" pos="-0.274758 -0.587863 0.638533" quat="0.374948 -0.0302207 0.363801 0.852144" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0732593 0.0254568 0.001" pos="0.160825 -0.363807 0.599342" quat="0.89196 -0.365 -0.140526 0.226794" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0860938 0.0319521 0.001" pos="0.0895648 -0.670908 0.764068" quat="0.312921 0.40865 0.134969 0.846681" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0883773 0.0365298 0.001" pos="-0.327898 -0.654085 0.619503" quat="0.179724 0.238236 0.186865 -0.935962" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.065883 0.0200091 0.001" pos="0.0529263 -0.391414 0.659727" quat="0.0479601 -0.329236 -0.100928 -0.937613" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0552546 0.0220009 0.001" pos="0.0588559 -0.812804 0.632777" quat="0.925726 0.187261 -0.257214 0.204464" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0830592 0.0254348 0.001" pos="-0.268256 -0.640669 0.570443" quat="0.12233 0.258244 0.15564 -0.94558" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0870456 0.0390362 0.001" pos="-0.247761 -0.764618 0.677267" quat="0.557378 0.0303918 0.413524 -0.719308" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0983673 0.042361 0.001" pos="-0.173226 -0.738924 0.741601" quat="0.792812 -0.234068 -0.4053 -0.390376" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0766604 0.0301827 0.001" pos="-0.268513 -0.299705 0.677166" quat="0.324044 -0.358283 0.0236826 0.875253" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0837353 0.0286819 0.001" pos="0.20067 -0.465203 0.556169" quat="0.951685 -0.10904 0.0659033 -0.279399" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0710489 0.0230009 0.001" pos="-0.16605 -0.64112 0.692789" quat="0.664235 -0.277027 -0.622901 -0.306664" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117804 0.0427379 0.001" pos="-0.329322 -0.465523 0.543588" quat="0.455054 -0.259892 0.176055 0.833299" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.107839 0.0438898 0.001" pos="-0.210666 -0.281112 0.791955" quat="0.206561 0.567675 -0.234287 0.7617" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0519416 0.0157541 0.001" pos="0.242423 -0.76887 0.648601" quat="0.980212 0.163889 0.0870432 0.0689064" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0861156 0.0260325 0.001" pos="-0.0784525 -0.219874 0.707726" quat="0.801781 0.0950248 0.101159 0.581278" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0987228 0.0332767 0.001" pos="-0.266445 -0.4238 0.664834" quat="0.184587 0.138393 0.0474682 -0.971865" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.110836 0.0375446 0.001" pos="-0.2057 -0.224592 0.749255" quat="0.343948 -0.0174643 -0.0979135 0.933706" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.116258 0.05 0.001" pos="0.00903417 -0.742735 0.752489" quat="-0.0694728 -0.206825 0.33484 -0.916667" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0635528 0.0262664 0.001" pos="-0.180934 -0.341153 0.742739" quat="0.130891 -0.589677 0.120047 -0.787869" material="leaf"/>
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
    <body name="avocado" pos="-0.027633 -0.380057 0.518581" quat="0.998884 0.0388984 -0.0268074 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213898 0.0213898 0.029603" pos="0 0 -0.00818827" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154379 0.0154379 0.0270232" pos="0 0 0.0107681" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0357913 -0.00107103 0.00185514 0.0548333" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00107103 0.00185514 0.0548333 -0.00428413 0.00742058 0.0738753" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00428413 0.00742058 0.0738753 -0.0096393 0.0166963 0.0929173" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0199309 -0.0329428 0.487322" xyaxes="-0.990742 0.135758 0 0.0120645 0.0880449 0.996043" fovy="69.4"/>
  </worldbody>
</mujoco>
