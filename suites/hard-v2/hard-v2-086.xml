<mujoco model="hard-v2-086">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306872" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306872 0.0731691 -0.512326 0.494287" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0731691 -0.512326 0.494287 0.167437 -0.524455 0.579102" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.167437 -0.524455 0.579102 0.206761 -0.552029 0.658727" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.167437 -0.524455 0.579102 0.204476 -0.520775 0.659857" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0731691 -0.512326 0.494287 0.0949765 -0.53179 0.638116" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0949765 -0.53179 0.638116 0.096648 -0.480844 0.742251" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0949765 -0.53179 0.638116 0.088054 -0.54867 0.745181" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0949765 -0.53179 0.638116 0.139142 -0.567554 0.739061" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.306872 0.0592686 -0.38778 0.564383" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0592686 -0.38778 0.564383 0.0607896 -0.291167 0.635872" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0592686 -0.38778 0.564383 0.104176 -0.293199 0.632133" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0592686 -0.38778 0.564383 0.0262305 -0.294575 0.663741" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.306872 -0.0780052 -0.509355 0.477548" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0780052 -0.509355 0.477548 -0.188226 -0.474226 0.54801" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.188226 -0.474226 0.54801 -0.269432 -0.491079 0.578551" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.188226 -0.474226 0.54801 -0.275712 -0.485602 0.586217" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.188226 -0.474226 0.54801 -0.270729 -0.482501 0.602321" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0780052 -0.509355 0.477548 -0.0799106 -0.451418 0.583128" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0799106 -0.451418 0.583128 -0.0842336 -0.445558 0.668344" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0799106 -0.451418 0.583128 -0.0620853 -0.412302 0.64185" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0780052 -0.509355 0.477548 -0.189794 -0.518063 0.540894" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.189794 -0.518063 0.540894 -0.234868 -0.494013 0.60077" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.189794 -0.518063 0.540894 -0.23069 -0.521861 0.608485" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.189794 -0.518063 0.540894 -0.231985 -0.529295 0.61429" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.306872 -0.0930888 -0.595743 0.547433" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0930888 -0.595743 0.547433 -0.237625 -0.649587 0.650165" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.237625 -0.649587 0.650165 -0.346064 -0.673505 0.690304" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.237625 -0.649587 0.650165 -0.356842 -0.70912 0.687088" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.237625 -0.649587 0.650165 -0.378075 -0.633409 0.688242" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0930888 -0.595743 0.547433 -0.163242 -0.737442 0.687596" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.163242 -0.737442 0.687596 -0.171685 -0.801219 0.817469" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.163242 -0.737442 0.687596 -0.180711 -0.802071 0.807365" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.163242 -0.737442 0.687596 -0.163549 -0.83261 0.826827" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0930888 -0.595743 0.547433 -0.257552 -0.569764 0.67618" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.257552 -0.569764 0.67618 -0.380427 -0.614529 0.727177" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.257552 -0.569764 0.67618 -0.311147 -0.570068 0.822484" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.306872 0.0238991 -0.654213 0.524729" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0238991 -0.654213 0.524729 0.0191163 -0.697036 0.710451" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0191163 -0.697036 0.710451 0.0562173 -0.716105 0.824277" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0191163 -0.697036 0.710451 -0.0151286 -0.685035 0.822137" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0191163 -0.697036 0.710451 0.00868877 -0.771271 0.807048" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.0238991 -0.654213 0.524729 -0.0229213 -0.821629 0.630121" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0229213 -0.821629 0.630121 -0.0656804 -0.874885 0.74063" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0229213 -0.821629 0.630121 -0.0154081 -0.903111 0.745593" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0229213 -0.821629 0.630121 -0.0287642 -0.923302 0.665755" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.096648 -0.480844 0.742251 0.0148538 -0.349509 0.701579" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0447267 0.0155313 0.001" pos="0.00451587 -0.280585 0.605991" quat="0.481926 -0.0368825 0.416282 0.770127" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0431412 0.0162679 0.001" pos="-0.260565 -0.46542 0.651899" quat="0.500499 0.504862 -0.337193 0.617184" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0888478 0.0399595 0.001" pos="-0.3959 -0.539556 0.697602" quat="0.506007 0.258736 0.261064 0.780293" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0766723 0.0296355 0.001" pos="0.134626 -0.622313 0.72203" quat="0.617384 -0.600197 0.29275 -0.415811" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0440834 0.0163421 0.001" pos="-0.107321 -0.845683 0.839412" quat="0.984611 0.079834 -0.116512 -0.102917" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0656681 0.0269214 0.001" pos="-0.146005 -0.877116 0.733539" quat="0.00462097 0.0458899 -0.202862 -0.97812" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0608925 0.0229896 0.001" pos="-0.180654 -0.549798 0.663759" quat="0.839397 -0.339321 -0.30866 -0.291553" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11873 0.03967 0.001" pos="-0.0970155 -0.808363 0.77797" quat="0.431539 0.156586 -0.611773 0.644196" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0860315 0.0288403 0.001" pos="0.0041706 -0.473981 0.672278" quat="0.914085 -0.155328 -0.228887 -0.296535" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.10311 0.0333789 0.001" pos="-0.177607 -0.887047 0.723713" quat="0.659107 0.212444 -0.0441602 -0.720066" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0863357 0.038746 0.001" pos="-0.0752578 -0.31565 0.614393" quat="0.633742 -0.182694 -0.00291377 0.751656" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0918716 0.0297235 0.001" pos="0.00100798 -0.502317 0.685689" quat="0.915626 0.237182 -0.236237 -0.222635" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.119409 0.0435371 0.001" pos="-0.0990687 -0.315103 0.707837" quat="0.0323905 -0.181215 0.25157 -0.950171" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124771 0.0441926 0.001" pos="0.0275795 -0.597947 0.890255" quat="0.625697 -0.109321 -0.507791 0.58198" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0673156 0.0281474 0.001" pos="-0.187162 -0.580069 0.636825" quat="0.765177 -0.330703 -0.144779 -0.533083" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0977554 0.0381327 0.001" pos="0.182799 -0.646406 0.675623" quat="0.872959 -0.0510827 0.162896 -0.456945" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0803872 0.0245731 0.001" pos="-0.292745 -0.594237 0.585816" quat="0.350502 0.181459 -0.169408 -0.903063" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104041 0.0316849 0.001" pos="-0.027499 -0.543808 0.694267" quat="0.849538 -0.117021 -0.126539 -0.498578" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.10805 0.0472933 0.001" pos="-0.0661317 -0.990521 0.706967" quat="0.62879 0.293116 -0.177222 -0.698068" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0770728 0.0296344 0.001" pos="-0.00803191 -0.855076 0.809634" quat="0.894755 0.11168 -0.397604 0.169857" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.10393 0.0331515 0.001" pos="-0.101715 -0.558159 0.692402" quat="0.635527 -0.14131 -0.0731507 -0.755504" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0467926 0.015 0.001" pos="0.057804 -0.282481 0.595581" quat="0.765035 -0.214169 0.0630544 0.604051" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0404382 0.0160751 0.001" pos="-0.264873 -0.435314 0.567387" quat="0.439936 0.0656609 0.310433 0.840105" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0560637 0.0192788 0.001" pos="0.0424232 -0.656837 0.847784" quat="0.926147 -0.167114 -0.293071 0.168625" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0625728 0.0188538 0.001" pos="-0.23481 -0.82554 0.779644" quat="0.185635 -0.0738966 0.157521 -0.967092" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0616424 0.0266994 0.001" pos="-0.301428 -0.48309 0.566776" quat="0.101151 -0.194829 0.0904319 0.971407" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121193 0.05 0.001" pos="-0.0649314 -0.79137 0.911221" quat="0.927625 -0.039537 -0.340347 0.148706" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0647518 0.0203407 0.001" pos="0.211414 -0.545333 0.723095" quat="0.982525 -0.146156 0.00657715 0.115068" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.107653 0.0457209 0.001" pos="-0.138914 -0.967441 0.653815" quat="0.220933 -0.0163654 0.238176 -0.945618" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108367 0.0398815 0.001" pos="-0.350122 -0.528237 0.69144" quat="0.559264 0.11087 -3.19443e-05 0.821542" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0530802 0.0216916 0.001" pos="-0.266449 -0.514356 0.80017" quat="0.828705 -0.0367862 -0.28528 0.480115" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.116909 0.0494562 0.001" pos="-0.206411 -0.635216 0.850894" quat="0.875394 -0.262242 -0.212397 -0.346125" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.107161 0.0413169 0.001" pos="-0.0011237 -0.826514 0.833002" quat="0.633387 0.401137 -0.270254 0.604046" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.105671 0.044244 0.001" pos="-0.210972 -0.903781 0.757363" quat="0.602248 0.0257621 0.182739 -0.776685" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0661636 0.0284239 0.001" pos="-0.286972 -0.56755 0.599337" quat="0.606968 0.153404 -0.38268 -0.679421" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0920521 0.0361368 0.001" pos="-0.406096 -0.618489 0.831031" quat="0.215629 -0.577596 -0.247058 -0.747562" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0511554 0.0197785 0.001" pos="-0.128019 -0.886153 0.8111" quat="0.846017 -0.229756 0.251824 -0.409942" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.12297 0.05 0.001" pos="-0.394832 -0.548477 0.824178" quat="0.345799 0.414901 -0.233911 0.808434" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.120571 0.0374235 0.001" pos="-0.266762 -0.862653 0.721094" quat="0.379594 0.0764232 0.0623717 -0.919879" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0617176 0.0218892 0.001" pos="0.0238345 -0.495879 0.737403" quat="-0.0267901 -0.167065 0.161597 -0.972244" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.106278 0.036621 0.001" pos="0.0457391 -0.798408 0.760166" quat="0.84205 -0.249594 -0.460683 0.128162" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0818127 0.0265504 0.001" pos="0.11454 -0.315493 0.701914" quat="0.88222 -0.0289631 -0.46767 -0.0461811" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0810781 0.0357776 0.001" pos="-0.170866 -0.748247 0.861635" quat="0.658955 0.164898 -0.486621 0.549351" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0409407 0.0174901 0.001" pos="0.00270914 -0.86923 0.782801" quat="0.809172 0.105621 -0.437313 0.377945" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0728296 0.0226161 0.001" pos="0.111665 -0.78384 0.817096" quat="0.89503 -0.120729 0.10193 -0.41708" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0800803 0.0321579 0.001" pos="-0.236017 -0.748343 0.856156" quat="0.18897 0.348937 0.223082 0.890375" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0575928 0.0183383 0.001" pos="-0.20509 -0.855948 0.788362" quat="0.495295 -0.132264 0.388669 -0.765588" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0915414 0.0400999 0.001" pos="0.0381791 -0.870839 0.750379" quat="0.934803 -0.131255 -0.294294 -0.149351" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0551494 0.0236976 0.001" pos="-0.284721 -0.557345 0.595754" quat="0.615417 0.110824 -0.32685 -0.708625" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0458434 0.0179812 0.001" pos="-0.274058 -0.541781 0.605356" quat="0.570259 -0.285878 -0.0369676 -0.769228" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0576211 0.0174217 0.001" pos="-0.188849 -0.572162 0.649427" quat="0.870258 0.0956253 -0.372744 -0.307519" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0572855 0.0176412 0.001" pos="0.114188 -0.634632 0.749205" quat="0.566711 -0.0789323 -0.00959468 -0.820071" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0428131 0.019126 0.001" pos="-0.269233 -0.591913 0.855777" quat="0.901402 -0.223526 -0.251966 -0.272073" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0427885 0.0172874 0.001" pos="-0.201521 -0.844757 0.798269" quat="0.483388 -0.0542307 0.269983 -0.830966" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0980893 0.0431695 0.001" pos="-0.0360161 -0.31887 0.589388" quat="0.757361 -0.23965 0.0460133 0.605685" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.073775 0.0277975 0.001" pos="0.17071 -0.616985 0.666576" quat="0.787409 -0.426056 0.324472 -0.305256" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0745156 0.0333132 0.001" pos="-0.0732025 -0.358998 0.671143" quat="0.746061 0.0357126 -0.0880587 0.659063" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0499692 0.0209533 0.001" pos="0.158812 -0.628173 0.727098" quat="0.762631 -0.266942 0.294834 -0.510107" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0582035 0.0246429 0.001" pos="0.0785225 -0.586606 0.768145" quat="0.159605 -0.316095 0.040957 -0.934309" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0577179 0.0250221 0.001" pos="-0.36374 -0.694824 0.702003" quat="0.472093 0.127602 -0.582357 -0.649389" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.108245 0.0416303 0.001" pos="-0.0257625 -1.00159 0.570618" quat="0.664985 0.264523 0.337074 -0.611721" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.104466 0.0375509 0.001" pos="-0.305617 -0.474093 0.691132" quat="0.377611 0.45383 -0.417901 0.690512" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0845492 0.0322454 0.001" pos="-0.345629 -0.661912 0.832386" quat="0.464881 -0.322105 0.364749 -0.739657" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0854446 0.0328143 0.001" pos="-0.365021 -0.757424 0.650381" quat="0.531261 -0.199918 0.547364 -0.614969" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0504228 0.0216371 0.001" pos="0.168435 -0.595265 0.681309" quat="0.899881 0.223179 0.0538058 -0.370823" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106848 0.0437972 0.001" pos="0.171522 -0.75322 0.811073" quat="0.985227 -0.0497537 0.0626414 -0.151421" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0920747 0.0356607 0.001" pos="-0.244205 -0.420506 0.598912" quat="0.537877 0.24155 0.164075 0.790836" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0909598 0.0374672 0.001" pos="-0.272384 -0.569585 0.657012" quat="0.668576 0.122959 -0.512161 -0.524955" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0951738 0.0378542 0.001" pos="-0.0896047 -0.868904 0.804009" quat="0.905667 -0.219512 0.0836154 -0.352972" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0615694 0.0249401 0.001" pos="-0.390284 -0.675021 0.634766" quat="0.0683006 -0.338217 -0.23482 0.908737" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0732535 0.0238692 0.001" pos="0.155875 -0.602263 0.762979" quat="0.818745 -0.462491 0.0654406 -0.33388" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0916423 0.0372314 0.001" pos="-0.363692 -0.650382 0.627021" quat="0.352103 0.376115 0.0507982 -0.855559" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0526823 0.0203861 0.001" pos="0.0406043 -0.649219 0.822245" quat="0.908346 0.139796 -0.188481 0.346179" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.119278 0.04809 0.001" pos="-0.437927 -0.589855 0.640608" quat="0.325045 -0.219355 -0.0551191 0.918254" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0448629 0.0175055 0.001" pos="-0.0415055 -0.631313 0.8235" quat="0.528836 0.00459435 -0.0141512 0.848593" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0671363 0.0221873 0.001" pos="0.0362908 -0.915969 0.692461" quat="0.720281 -0.602406 -0.0643961 -0.337869" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0804836 0.0326063 0.001" pos="-0.311619 -0.523911 0.567492" quat="0.0350139 -0.12846 0.181377 0.974358" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0570595 0.0228166 0.001" pos="0.0943116 -0.660932 0.787299" quat="0.922604 -0.139764 -0.12671 0.336471" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.108468 0.0354857 0.001" pos="0.060181 -0.516106 0.808829" quat="0.284116 0.374937 -0.186575 0.862491" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.04494 0.0196947 0.001" pos="-0.114002 -0.893354 0.714364" quat="0.220492 0.0997005 0.108062 -0.964244" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0716566 0.0282857 0.001" pos="-0.324359 -0.42816 0.566373" quat="0.387687 -0.0452531 0.371811 0.842263" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113622 0.0373783 0.001" pos="-0.421183 -0.617341 0.609609" quat="0.288519 -0.259079 0.206698 0.898282" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0806204 0.031043 0.001" pos="0.0563517 -0.309898 0.726276" quat="0.649375 -0.235746 -0.639633 -0.337054" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.074968 0.0322911 0.001" pos="0.0887607 -0.79935 0.820606" quat="0.811016 -0.163974 0.12172 -0.548224" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0871279 0.0325042 0.001" pos="0.19192 -0.454527 0.73861" quat="0.967584 -0.177353 -0.0898949 0.155711" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0950465 0.0333881 0.001" pos="-0.26798 -0.814024 0.756038" quat="0.207652 0.0140003 -0.140907 -0.9679" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124335 0.0482129 0.001" pos="-0.428344 -0.747096 0.655783" quat="0.435414 0.125537 -0.0600676 -0.889408" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0524923 0.0209836 0.001" pos="-0.171291 -0.841021 0.724227" quat="0.654038 0.116491 0.124437 -0.737007" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.117916 0.040446 0.001" pos="-0.23627 -0.884331 0.719629" quat="0.497995 0.112514 0.0510997 -0.85833" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0819147 0.0363595 0.001" pos="0.020958 -0.347505 0.688666" quat="0.0566316 -0.543315 -0.00787388 -0.83758" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0640086 0.026977 0.001" pos="0.0410694 -0.528422 0.760459" quat="0.220685 -0.319798 0.0493774 -0.920103" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0612053 0.023884 0.001" pos="0.0034063 -0.948386 0.730121" quat="0.843109 0.0156391 -0.504361 -0.185855" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118836 0.0412214 0.001" pos="-0.0462794 -0.346368 0.7636" quat="0.370396 -0.303176 -0.347072 -0.806494" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0755294 0.0242715 0.001" pos="-0.0777193 -0.62438 0.806748" quat="0.32997 -0.163551 -0.353275 0.859981" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.070382 0.0227337 0.001" pos="-0.259684 -0.438012 0.544738" quat="0.391473 -0.294261 -0.19095 0.850704" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.102518 0.0337251 0.001" pos="-0.370811 -0.753737 0.58777" quat="0.532274 0.14042 0.547622 -0.63014" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0664633 0.0260827 0.001" pos="-0.32992 -0.598759 0.624251" quat="0.318438 0.309976 0.410403 -0.796293" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101855 0.0437141 0.001" pos="-0.092241 -0.597321 0.818266" quat="0.350553 -0.217169 -0.445158 0.794849" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0837134 0.0362378 0.001" pos="-0.370811 -0.76902 0.693303" quat="0.59372 0.148836 -0.216265 -0.760641" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0505181 0.0181583 0.001" pos="-0.357162 -0.665934 0.739075" quat="0.657893 -0.198169 -0.0492663 -0.7249" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0988108 0.0354964 0.001" pos="-0.269792 -0.870041 0.838677" quat="0.175495 -0.049305 -0.0607945 -0.981364" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.118726 0.042376 0.001" pos="-0.388754 -0.747897 0.651098" quat="0.399466 0.217396 -0.283642 -0.844223" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0822796 0.027303 0.001" pos="0.0347187 -0.230848 0.642113" quat="0.386649 0.109372 0.0538994 0.914131" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0852237 0.0341908 0.001" pos="-0.0818712 -0.784428 0.850899" quat="0.971781 -0.0113785 -0.228933 0.0556953" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0940509 0.0399682 0.001" pos="-0.333609 -0.536269 0.583287" quat="0.211268 0.0213409 0.270857 -0.938907" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0710395 0.0272291 0.001" pos="0.133835 -0.546831 0.693632" quat="0.100398 -0.379086 -0.175345 -0.903033" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.082312 0.025287 0.001" pos="-0.265133 -0.419803 0.66616" quat="0.610407 0.263216 -0.345406 0.662432" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0887302 0.0279021 0.001" pos="-0.343916 -0.473058 0.838887" quat="0.566286 0.145492 0.0671583 0.808481" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.121896 0.0445192 0.001" pos="0.219473 -0.463855 0.726554" quat="0.925375 -0.0929083 -0.160549 0.330563" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0975601 0.0436373 0.001" pos="0.0909971 -0.646578 0.81555" quat="0.941819 -0.021734 -0.264308 0.206509" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0917867 0.0330777 0.001" pos="0.122394 -0.464064 0.682601" quat="0.293906 0.338438 0.0338752 0.89327" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0610826 0.026376 0.001" pos="-0.302704 -0.433453 0.560591" quat="0.276923 -0.274184 -0.222545 0.89365" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0753806 0.0320679 0.001" pos="-0.347101 -0.579121 0.619062" quat="0.452619 -0.245275 0.144217 0.84509" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0692639 0.0281524 0.001" pos="0.128686 -0.758034 0.81476" quat="0.961155 -0.078702 0.0794141 -0.252352" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.118941 0.0460221 0.001" pos="0.0184281 -0.705419 0.923275" quat="0.63069 0.372274 -0.339563 0.590203" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.117987 0.0424617 0.001" pos="-0.417513 -0.500302 0.797065" quat="0.273328 0.0204001 0.170983 0.946383" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.077986 0.0343543 0.001" pos="-0.230812 -0.527642 0.830577" quat="0.913933 -0.0971953 -0.330966 0.213874" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0649589 0.0210701 0.001" pos="-0.0635587 -0.757155 0.830155" quat="0.112598 0.173115 -0.320587 0.924433" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0826939 0.0336769 0.001" pos="-0.0823163 -0.814887 0.878123" quat="0.721796 -0.628299 -0.269164 -0.108631" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0975826 0.0354788 0.001" pos="-0.326505 -0.555242 0.543996" quat="0.390101 0.207676 0.0928644 -0.892227" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0800302 0.0348043 0.001" pos="-0.275107 -0.520636 0.492456" quat="0.39695 0.251159 0.410166 -0.781738" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0683911 0.0216685 0.001" pos="-0.0751152 -0.951276 0.609004" quat="0.241646 0.396502 -0.178747 -0.867435" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.12212 0.0406116 0.001" pos="-0.224426 -0.929868 0.760505" quat="0.526026 0.0328683 0.208279 -0.823915" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.103341 0.0335086 0.001" pos="0.023937 -0.942265 0.70205" quat="0.866335 0.180917 -0.185537 -0.426977" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.105786 0.0443043 0.001" pos="-0.122278 -0.725623 0.796989" quat="0.131085 -0.0902765 0.573455 -0.803627" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0833803 0.0319377 0.001" pos="-0.205546 -0.404793 0.600354" quat="0.76194 -0.088145 -0.174484 0.617441" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.101765 0.0335534 0.001" pos="0.0955628 -0.82559 0.760326" quat="0.890948 0.249123 -0.0486936 -0.376534" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0665067 0.0220691 0.001" pos="0.1719 -0.490675 0.771982" quat="0.949451 0.245296 -0.195455 -0.0130239" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.113251 0.0346458 0.001" pos="0.155002 -0.37978 0.652206" quat="0.902631 0.241397 -0.338837 0.110334" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0541905 0.0221864 0.001" pos="0.0115195 -0.655027 0.804917" quat="0.501587 0.248043 -0.150646 0.814979" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.101253 0.0366651 0.001" pos="-0.416051 -0.623922 0.681245" quat="0.30223 0.0498526 0.0842928 0.948191" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0720502 0.0300633 0.001" pos="-0.328008 -0.617458 0.781916" quat="0.218368 -0.615085 -0.0193768 -0.757371" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.121021 0.0468315 0.001" pos="0.0748539 -0.589419 0.827869" quat="0.865927 0.172415 -0.12722 0.451949" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0560105 0.0200225 0.001" pos="0.147433 -0.348297 0.586712" quat="0.691103 0.721949 0.0338146 -0.00469894" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0658111 0.0230182 0.001" pos="-0.121074 -0.864038 0.8127" quat="0.778146 -0.455668 0.246047 -0.355409" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.124665 0.0470305 0.001" pos="-0.0561169 -0.794636 0.86028" quat="0.964821 0.0883569 -0.246641 0.0219478" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0830104 0.0364174 0.001" pos="0.06964 -0.94785 0.735204" quat="0.831083 0.494602 -0.101842 -0.233021" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.09956 0.037802 0.001" pos="-0.1126 -0.79304 0.805621" quat="0.493897 0.226459 -0.200537 0.81521" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0459977 0.0178611 0.001" pos="-0.0970403 -0.38674 0.678199" quat="0.607767 0.160131 0.0711613 0.774541" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0699006 0.0260654 0.001" pos="-0.313882 -0.524083 0.592522" quat="-0.0503694 -0.123095 -0.578607 0.804689" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0954445 0.0304271 0.001" pos="-0.171844 -0.473161 0.686652" quat="0.869616 0.0434989 -0.409012 0.273104" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.099438 -0.326614 0.3" quat="0.949904 0 0 -0.312541" material="board"/>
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
    <body name="avocado" pos="0.010562 -0.366614 0.569625" quat="0.99828 0.00537123 -0.0583813 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220317 0.0220317 0.0257636" pos="0 0 -0.010624" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137707 0.0137707 0.0224163" pos="0 0 0.0139713" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0343876 0.0021814 0.00205737 0.0663794" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0021814 0.00205737 0.0663794 0.00872558 0.00822948 0.0983713" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00872558 0.00822948 0.0983713 0.0196326 0.0185163 0.130363" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0195612 -0.0694564 0.584767" xyaxes="-0.992567 -0.121698 0 0.0112399 -0.0916724 0.995726" fovy="69.4"/>
  </worldbody>
</mujoco>
