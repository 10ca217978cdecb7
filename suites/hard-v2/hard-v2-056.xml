<mujoco model="hard-v2-056">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314189" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314189 -0.0901007 -0.458516 0.480901" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0901007 -0.458516 0.480901 -0.170271 -0.370608 0.561045" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.170271 -0.370608 0.561045 -0.261431 -0.329026 0.596012" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.170271 -0.370608 0.561045 -0.2092 -0.330252 0.64033" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0901007 -0.458516 0.480901 -0.126415 -0.457958 0.626125" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.126415 -0.457958 0.626125 -0.12909 -0.47093 0.743626" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.126415 -0.457958 0.626125 -0.127154 -0.461423 0.738649" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.314189 0.0129599 -0.62442 0.50174" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0129599 -0.62442 0.50174 0.068802 -0.767344 0.57795" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.068802 -0.767344 0.57795 0.0575613 -0.842431 0.652271" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.068802 -0.767344 0.57795 0.0974356 -0.848099 0.589417" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.068802 -0.767344 0.57795 0.0985598 -0.848023 0.589276" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0129599 -0.62442 0.50174 0.0147724 -0.788376 0.549839" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0147724 -0.788376 0.549839 0.00396596 -0.850376 0.60186" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0147724 -0.788376 0.549839 0.0256853 -0.852755 0.553165" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.314189 0.0701111 -0.450685 0.46872" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0701111 -0.450685 0.46872 0.157585 -0.453001 0.551083" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.157585 -0.453001 0.551083 0.185438 -0.468977 0.632468" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.157585 -0.453001 0.551083 0.20895 -0.415053 0.589825" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.157585 -0.453001 0.551083 0.216371 -0.472159 0.606103" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0701111 -0.450685 0.46872 0.139632 -0.36019 0.534487" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.139632 -0.36019 0.534487 0.216061 -0.331399 0.587517" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.139632 -0.36019 0.534487 0.177509 -0.327943 0.600063" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0701111 -0.450685 0.46872 0.108006 -0.341632 0.530237" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.108006 -0.341632 0.530237 0.0990506 -0.245463 0.544467" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.108006 -0.341632 0.530237 0.109491 -0.249002 0.56095" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.108006 -0.341632 0.530237 0.150587 -0.287981 0.587055" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="-0.12654 -0.458544 0.645137 0.0659825 -0.342848 0.649964" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.119633 0.05 0.001" pos="0.117141 -0.172974 0.656467" quat="0.602031 0.452486 -0.226734 0.617581" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.108971 0.0401186 0.001" pos="-0.00710834 -0.461786 0.769596" quat="0.991609 0.0296486 -0.125806 0.00228489" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.115784 0.0484162 0.001" pos="0.0215494 -0.202274 0.626833" quat="0.241366 0.37329 0.0392243 0.894907" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0910457 0.0356277 0.001" pos="0.0405605 -0.897828 0.458335" quat="0.608106 0.447596 0.310058 -0.577692" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0698112 0.0261611 0.001" pos="0.221637 -0.373296 0.52185" quat="0.832194 -0.103736 0.309171 0.448448" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0718701 0.0230611 0.001" pos="-0.221441 -0.389944 0.702245" quat="0.214154 -0.61942 0.317777 -0.685183" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0789169 0.0318253 0.001" pos="0.195571 -0.235904 0.527165" quat="0.876914 0.0339926 0.330438 0.347386" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118384 0.0445594 0.001" pos="0.156693 -0.180049 0.515796" quat="0.659531 0.343197 0.545721 0.386553" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0881461 0.0294771 0.001" pos="0.0260758 -0.882191 0.561142" quat="0.548751 -0.122901 0.565005 -0.603769" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0938059 0.0286015 0.001" pos="0.0698145 -0.210312 0.630703" quat="0.457815 0.384547 -0.25593 0.759624" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.11461 0.037928 0.001" pos="0.208573 -0.221919 0.520807" quat="0.853656 -0.418858 -0.0746214 0.300435" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0726639 0.0300421 0.001" pos="0.0994808 -0.881482 0.660118" quat="0.642751 -0.351035 -0.318304 -0.601937" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.100771 0.0407117 0.001" pos="-0.193752 -0.371746 0.766619" quat="0.364083 0.282382 0.28784 0.839555" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0504974 0.0164364 0.001" pos="0.0278908 -0.882161 0.55235" quat="0.739488 0.325175 0.0574689 -0.586615" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0699654 0.0271222 0.001" pos="-0.289773 -0.35694 0.644171" quat="0.160075 -0.0148639 -0.0496761 -0.985742" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0931673 0.041676 0.001" pos="0.0885018 -0.913831 0.67453" quat="0.615349 -0.273593 -0.351206 -0.650498" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0862199 0.0359461 0.001" pos="0.224071 -0.552752 0.552545" quat="0.763832 0.321328 -0.0694392 -0.555416" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0772948 0.0272604 0.001" pos="0.0714978 -0.883912 0.515352" quat="0.503308 0.379431 0.202022 -0.7496" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119585 0.05 0.001" pos="0.287421 -0.401678 0.624466" quat="0.949358 -0.0840088 -0.0694188 -0.294691" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0410816 0.0154104 0.001" pos="-0.0744454 -0.471255 0.72997" quat="0.954702 -0.264514 -0.119558 -0.0654404" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0641779 0.0206698 0.001" pos="0.176139 -0.862048 0.596623" quat="0.959668 0.262564 -0.0684686 -0.0735514" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0899476 0.0302143 0.001" pos="-0.0268329 -0.862991 0.600982" quat="0.227408 0.155138 -0.209297 -0.938303" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0955625 0.0339874 0.001" pos="0.278822 -0.459168 0.525952" quat="0.97471 -0.066524 0.195071 -0.086387" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0828508 0.0333756 0.001" pos="0.178238 -0.538136 0.658337" quat="0.466689 -0.384362 -0.0377363 -0.79564" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0939644 0.0399272 0.001" pos="0.107887 -0.193208 0.567423" quat="0.561317 -0.118592 -0.0715076 0.815933" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0848008 0.0358431 0.001" pos="0.283962 -0.405611 0.587291" quat="0.916544 -0.200804 -0.0155011 0.345521" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0697532 0.0281392 0.001" pos="-0.287693 -0.361344 0.647759" quat="0.191408 0.0170925 -0.312059 -0.930425" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.121239 0.0393552 0.001" pos="0.156715 -0.934117 0.634289" quat="0.928205 0.0482607 0.0521094 -0.365226" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0825335 0.0331029 0.001" pos="0.20127 -0.242354 0.564965" quat="0.775589 0.205157 0.317085 0.505797" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114179 0.0377289 0.001" pos="0.0118001 -0.935175 0.58049" quat="0.404222 0.134941 -0.224801 -0.876277" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0457293 0.0195889 0.001" pos="0.0802929 -0.238044 0.492117" quat="0.381203 -0.428614 0.158027 0.803742" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0411713 0.015 0.001" pos="0.169672 -0.385462 0.60173" quat="0.759959 -0.189993 -0.301413 -0.543613" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0682987 0.0259233 0.001" pos="-0.284148 -0.349757 0.619447" quat="0.0461168 0.0665508 -0.472427 -0.877643" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0542961 0.0199262 0.001" pos="-0.182282 -0.498609 0.704575" quat="0.264734 -0.172668 0.193072 -0.928883" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100164 0.0449901 0.001" pos="0.250306 -0.334986 0.602585" quat="0.874547 0.439971 -0.171485 -0.110392" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0979424 0.0381628 0.001" pos="0.126729 -0.898281 0.574925" quat="0.97236 0.0429131 -0.108007 -0.202508" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0676969 0.0258996 0.001" pos="0.057764 -0.906749 0.547734" quat="0.434554 0.253976 0.0748709 -0.860845" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0553425 0.023564 0.001" pos="0.145135 -0.226359 0.617207" quat="0.716946 -0.489235 -0.485071 -0.106511" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0522093 0.0206292 0.001" pos="0.0220952 -0.890119 0.604342" quat="0.466831 -0.512483 -0.0297828 -0.7201" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.109218 0.0447929 0.001" pos="0.00213812 -0.211009 0.589158" quat="0.238738 0.108999 -0.124709 0.956855" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0787199 0.0341163 0.001" pos="0.156619 -0.233614 0.631089" quat="0.750057 -0.436013 -0.492123 -0.0715647" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0865622 0.0277372 0.001" pos="0.188423 -0.467805 0.70284" quat="0.027291 0.606502 -0.0037337 0.794605" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.100151 0.0430859 0.001" pos="-0.257043 -0.258052 0.67851" quat="0.67125 0.151707 -0.427077 0.586526" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0959862 0.0338332 0.001" pos="-0.235939 -0.456696 0.770055" quat="0.0662055 0.119383 -0.0121882 0.990563" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119746 0.0480418 0.001" pos="0.185449 -0.168376 0.613384" quat="0.774871 0.469223 -0.0779167 0.416333" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.120021 0.0400543 0.001" pos="-0.127494 -0.604825 0.760955" quat="0.694525 0.153438 -0.238475 -0.661227" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.050243 0.0202004 0.001" pos="0.162351 -0.271189 0.578299" quat="0.672184 -0.0634955 -0.00704485 0.737623" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0678742 0.0259535 0.001" pos="-0.122622 -0.541071 0.715415" quat="0.690318 -0.221791 0.0675898 -0.685347" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0488634 0.0154278 0.001" pos="0.210907 -0.388297 0.601597" quat="0.807085 -0.249308 -0.20171 -0.495755" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0632586 0.0248433 0.001" pos="0.16793 -0.25042 0.595293" quat="0.585332 -0.310144 -0.309422 0.682243" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0986261 0.0368943 0.001" pos="0.192129 -0.230933 0.614816" quat="0.464732 0.500333 0.334055 0.649691" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0822335 0.0297535 0.001" pos="-0.289618 -0.380244 0.662423" quat="0.219216 -0.19599 0.29466 -0.909235" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0480374 0.0156165 0.001" pos="-0.0925831 -0.41071 0.730621" quat="0.845394 -0.241257 -0.273014 0.390598" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0515908 0.0228136 0.001" pos="0.209948 -0.377406 0.627132" quat="0.796183 -0.357004 -0.0776973 -0.48229" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0742041 0.0271273 0.001" pos="0.105354 -0.874987 0.561256" quat="0.875648 -0.437641 0.0438211 -0.199475" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0956514 0.0361077 0.001" pos="-0.181708 -0.369411 0.753814" quat="0.472091 0.173763 0.0351401 0.86354" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0867403 0.0307989 0.001" pos="0.240267 -0.414638 0.620383" quat="0.858859 0.0487877 -0.308904 -0.405659" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.11099 0.0375056 0.001" pos="0.0546326 -0.183559 0.644808" quat="0.479208 0.306731 -0.356697 0.740975" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0890246 0.0372602 0.001" pos="0.0681019 -0.238463 0.453711" quat="0.288943 -0.498632 -0.00571168 0.817218" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0750288 0.0246629 0.001" pos="0.158773 -0.822155 0.540152" quat="0.931331 0.243684 0.210782 -0.169737" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.061573 0.0210005 0.001" pos="0.0240557 -0.901849 0.617482" quat="0.348402 0.399792 -0.270138 -0.803621" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0527155 0.0203771 0.001" pos="0.219813 -0.281582 0.574639" quat="0.871278 -0.230752 0.104101 0.420466" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0954521 0.0400366 0.001" pos="0.185559 -0.814509 0.565232" quat="0.944027 0.307339 0.0427431 -0.11193" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0410628 0.0154144 0.001" pos="0.105854 -0.854047 0.538292" quat="0.627508 0.481888 0.264039 -0.551635" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.119491 0.0478863 0.001" pos="-0.000441794 -0.428911 0.711964" quat="0.961303 0.213262 -0.102417 0.141161" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0520709 0.016231 0.001" pos="0.241036 -0.375906 0.54639" quat="0.756286 -0.416657 0.157841 0.479077" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0781661 0.035011 0.001" pos="0.261257 -0.403331 0.61793" quat="0.875479 0.0937937 -0.255157 -0.399543" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0987609 0.0393958 0.001" pos="-0.0142813 -0.911347 0.602735" quat="0.42187 0.0359819 0.367579 -0.82802" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101688 0.0374721 0.001" pos="-0.099149 -0.364773 0.77278" quat="0.785225 -0.102264 -0.298819 0.532607" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105786 0.0443197 0.001" pos="0.152461 -0.897545 0.685356" quat="0.819004 -0.228823 -0.385594 -0.358035" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0734594 0.0306546 0.001" pos="0.140027 -0.844941 0.620025" quat="0.939263 -0.220992 0.00892042 -0.262428" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.103807 0.0466748 0.001" pos="-0.289488 -0.403978 0.65845" quat="0.40636 -0.205374 -0.412778 -0.788864" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0733782 0.0290956 0.001" pos="0.0992618 -0.859744 0.522849" quat="0.84746 0.469914 0.061587 -0.239163" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.11443 0.045793 0.001" pos="0.066027 -0.201958 0.433903" quat="0.494541 -0.347755 0.332406 0.72388" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123414 0.0419905 0.001" pos="0.280936 -0.310063 0.560657" quat="0.984917 0.151102 0.0575196 -0.0616321" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0979445 0.040723 0.001" pos="-0.217936 -0.238829 0.599339" quat="0.700529 2.65022e-05 -0.1315 0.701404" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.054492 0.0211084 0.001" pos="-0.0893389 -0.419365 0.767918" quat="0.882059 0.0893399 -0.153964 0.436216" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0529482 0.0207437 0.001" pos="0.225824 -0.371148 0.620458" quat="0.918723 -0.107145 -0.121345 -0.360199" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.123291 0.0463911 0.001" pos="-0.244766 -0.219637 0.662054" quat="0.703694 0.0244478 -0.353057 0.616091" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0815274 0.0344543 0.001" pos="-0.287172 -0.283275 0.60822" quat="0.20115 -0.235909 -0.249155 0.917501" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0593864 0.0222445 0.001" pos="0.138594 -0.426616 0.665924" quat="0.364075 0.286626 -0.170377 0.869636" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0604202 0.0214138 0.001" pos="0.131206 -0.821823 0.635594" quat="0.96987 0.070069 -0.187005 -0.139539" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0573397 0.0203596 0.001" pos="0.22502 -0.411307 0.646637" quat="0.72317 0.509416 0.141667 0.444355" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0987347 0.0367793 0.001" pos="0.305274 -0.477197 0.539813" quat="0.961404 -0.0560668 0.268642 -0.019778" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0733343 0.0295468 0.001" pos="0.0241255 -0.243171 0.521051" quat="0.234474 -0.0517927 0.233551 0.942228" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.107688 0.0444632 0.001" pos="0.0422854 -0.904975 0.443405" quat="0.616403 0.433263 0.3232 -0.572601" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0842672 0.0333832 0.001" pos="0.287757 -0.51907 0.555531" quat="0.530006 0.760693 -0.0520446 -0.371122" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0428938 0.0192249 0.001" pos="0.114703 -0.250264 0.610995" quat="0.360616 0.258014 0.0430744 0.895282" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.113356 0.0471528 0.001" pos="0.156161 -0.173441 0.634058" quat="0.843814 0.102211 -0.367919 0.377049" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0724712 0.0221242 0.001" pos="0.238556 -0.341135 0.501682" quat="0.883886 0.331413 0.322098 -0.071862" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0720936 0.0263965 0.001" pos="-0.324855 -0.340467 0.53746" quat="0.0467039 0.365282 -0.0608615 -0.92773" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0827984 0.0330135 0.001" pos="0.101219 -0.222067 0.473585" quat="0.670273 -0.10598 0.494454 0.543156" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0676722 0.0212139 0.001" pos="0.0426701 -0.884402 0.53901" quat="0.831725 0.084852 0.201717 -0.51024" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0461 0.015165 0.001" pos="-0.254442 -0.326754 0.600449" quat="0.141543 -0.122982 0.0949438 0.977664" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.124737 0.05 0.001" pos="0.123526 -0.918863 0.707052" quat="0.759811 -0.126666 -0.484947 -0.414088" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.114249 0.0494215 0.001" pos="0.285793 -0.397296 0.611769" quat="0.823794 -0.500317 -0.171291 0.204221" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0629058 0.0190434 0.001" pos="-0.177291 -0.259631 0.647471" quat="0.801716 -0.247609 -0.213558 0.500335" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0921174 0.0306712 0.001" pos="0.211878 -0.31334 0.556515" quat="0.593239 -0.402726 -0.193155 0.669754" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101291 0.0414125 0.001" pos="0.0671509 -0.886198 0.493123" quat="0.637287 -0.0993071 0.676125 -0.356172" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0973521 0.0359044 0.001" pos="0.012856 -0.233343 0.583578" quat="0.228574 0.141371 -0.0527117 0.961764" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0796221 0.0350241 0.001" pos="0.0336328 -0.229753 0.597616" quat="0.207113 0.24044 0.00997244 0.948258" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.114902 0.0469221 0.001" pos="0.292601 -0.367374 0.569676" quat="0.827114 0.547576 -0.0263513 -0.123889" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0893282 0.0314548 0.001" pos="-0.225879 -0.4392 0.764023" quat="0.110961 0.120587 -0.0242298 0.986184" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.058896 0.0252345 0.001" pos="0.0260314 -0.900087 0.618473" quat="0.505574 0.176224 0.163499 -0.828618" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.122224 0.0391397 0.001" pos="0.247274 -0.260802 0.481584" quat="0.790174 0.382084 0.441284 0.18683" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.121017 0.05 0.001" pos="0.0818116 -0.253007 0.646312" quat="0.365603 0.232806 -0.0812507 0.897516" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0712879 0.0288325 0.001" pos="-0.0847638 -0.390078 0.762284" quat="0.801777 0.320606 0.0304908 0.503424" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.110907 0.0432043 0.001" pos="-0.163135 -0.345708 0.772827" quat="0.594537 0.0603364 -0.148326 0.787962" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0836634 0.0317376 0.001" pos="0.0876629 -0.878809 0.645688" quat="0.896805 -0.346258 -0.161545 -0.223045" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0622747 0.0246058 0.001" pos="0.177739 -0.272684 0.552847" quat="0.936789 -0.264343 -0.127212 0.190702" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.080103 0.0290658 0.001" pos="-0.0336751 -0.898109 0.592857" quat="0.359534 -0.276294 0.0863141 -0.8871" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.113022 0.0394883 0.001" pos="0.155026 -0.823723 0.719778" quat="0.932254 0.0224344 -0.361023 0.00785326" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0491447 0.0190869 0.001" pos="0.256397 -0.453093 0.597968" quat="0.951281 0.0915219 -0.126759 -0.265743" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0857933 0.0345504 0.001" pos="0.122848 -0.834287 0.728629" quat="0.779019 0.465828 -0.335326 0.252369" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0938081 0.0286734 0.001" pos="0.299621 -0.342878 0.521929" quat="0.920002 -0.251042 0.298952 0.03466" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.101649 0.0431749 0.001" pos="0.174302 -0.444065 0.701431" quat="0.299931 0.55265 -0.229882 0.742815" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0900161 0.0329286 0.001" pos="0.0227725 -0.934735 0.544666" quat="0.675412 0.36069 0.0369999 -0.642146" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0886784 0.0380314 0.001" pos="0.299314 -0.331491 0.525727" quat="0.939509 0.137195 0.310487 -0.0458109" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0811951 0.026521 0.001" pos="-0.242986 -0.244039 0.608344" quat="0.701551 0.00448881 -0.143584 0.69799" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0788742 0.0243119 0.001" pos="-0.291776 -0.309638 0.606184" quat="0.171527 -0.0906363 0.299009 0.934322" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0526349 0.0201045 0.001" pos="-0.231761 -0.271466 0.61739" quat="0.56867 0.0460489 0.331465 0.751416" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.102894 0.0451098 0.001" pos="-0.247605 -0.222468 0.575763" quat="0.672045 -0.100221 -0.036822 0.732772" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.113597 0.0368552 0.001" pos="0.0720122 -0.925706 0.533013" quat="0.8641 0.0112063 0.204798 -0.459633" material="leaf"/>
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
    <body name="avocado" pos="0.0493551 -0.339685 0.574463" quat="0.999451 -0.0268754 0.01938 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018571 0.018571 0.0174246" pos="0 0 -0.00618784" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.012321 0.012321 0.015475" pos="0 0 0.00813744" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0216124 0.00152149 -0.000803468 0.0396779" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00152149 -0.000803468 0.0396779 0.00608597 -0.00321387 0.0577434" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00608597 -0.00321387 0.0577434 0.0136934 -0.00723121 0.0758089" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0675822 0.0234335 0.576406" xyaxes="-0.998531 0.0541768 0 0.000736852 0.0135809 0.999908" fovy="69.4"/>
  </worldbody>
</mujoco>
