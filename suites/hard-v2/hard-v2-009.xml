<mujoco model="hard-v2-009">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.275651" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.275651 0.0311989 -0.410881 0.510735" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0311989 -0.410881 0.510735 0.135405 -0.335516 0.622317" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.135405 -0.335516 0.622317 0.140869 -0.31075 0.636542" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.135405 -0.335516 0.622317 0.136838 -0.312878 0.649142" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0311989 -0.410881 0.510735 0.0335853 -0.292939 0.569868" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.275651 -0.0810559 -0.541623 0.541992" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.0810559 -0.541623 0.541992 -0.1063 -0.441174 0.692243" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.1063 -0.441174 0.692243 -0.132199 -0.34627 0.743323" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.1063 -0.441174 0.692243 -0.153017 -0.42763 0.799202" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0810559 -0.541623 0.541992 -0.241461 -0.554579 0.669653" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.241461 -0.554579 0.669653 -0.38084 -0.542342 0.72657" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.241461 -0.554579 0.669653 -0.333584 -0.614925 0.755321" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.241461 -0.554579 0.669653 -0.34436 -0.490539 0.772219" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0810559 -0.541623 0.541992 -0.111011 -0.58162 0.746577" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.111011 -0.58162 0.746577 -0.116794 -0.530517 0.869307" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.111011 -0.58162 0.746577 -0.104103 -0.648774 0.888093" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.275651 0.0181686 -0.657053 0.470135" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0181686 -0.657053 0.470135 0.133098 -0.706818 0.561229" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.133098 -0.706818 0.561229 0.237101 -0.752103 0.58881" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.133098 -0.706818 0.561229 0.191622 -0.776547 0.608364" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0181686 -0.657053 0.470135 0.126696 -0.786238 0.493888" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.126696 -0.786238 0.493888 0.19684 -0.830107 0.559194" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.126696 -0.786238 0.493888 0.163735 -0.892324 0.489146" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.126696 -0.786238 0.493888 0.228001 -0.84169 0.509738" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0181686 -0.657053 0.470135 -0.0752647 -0.736657 0.61337" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0752647 -0.736657 0.61337 -0.0970413 -0.81493 0.714353" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0752647 -0.736657 0.61337 -0.128619 -0.742975 0.731431" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0752647 -0.736657 0.61337 -0.166164 -0.735831 0.704218" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.275651 0.0799118 -0.5328 0.442066" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0799118 -0.5328 0.442066 0.153721 -0.460318 0.525639" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.153721 -0.460318 0.525639 0.193487 -0.430333 0.608696" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.153721 -0.460318 0.525639 0.214592 -0.388342 0.549111" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0799118 -0.5328 0.442066 0.100733 -0.586589 0.543486" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.100733 -0.586589 0.543486 0.0967061 -0.611413 0.624243" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.100733 -0.586589 0.543486 0.0787238 -0.606914 0.625705" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.100733 -0.586589 0.543486 0.141809 -0.579343 0.610339" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0984984 -0.472218 0.645807 -0.0481491 -0.390056 0.599338" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112809 0.05 0.001" pos="-0.184882 -0.637269 0.699256" quat="0.456358 -0.0194485 -0.107301 0.883089" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.124163 0.0389756 0.001" pos="-0.040071 -0.685228 0.821934" quat="0.887043 0.176914 -0.307692 0.295265" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0842882 0.0288641 0.001" pos="0.0333327 -0.686411 0.618293" quat="0.417688 0.0733697 -0.134341 -0.895604" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0837995 0.0356656 0.001" pos="-0.344071 -0.463231 0.663993" quat="0.40012 -0.234895 0.142641 0.87429" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0644241 0.0259189 0.001" pos="0.105674 -0.292723 0.563953" quat="0.940105 -0.271831 -0.112212 0.172394" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108698 0.0458825 0.001" pos="-0.0697141 -0.75179 0.836881" quat="0.693239 0.404751 -0.190813 -0.564967" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0961642 0.0316575 0.001" pos="-0.017219 -0.569506 0.87712" quat="0.922484 -0.297201 -0.181565 -0.166521" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0918401 0.0412664 0.001" pos="0.264231 -0.446997 0.594226" quat="0.931418 0.204816 -0.300828 -0.00362097" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0823429 0.0251171 0.001" pos="0.195907 -0.875485 0.408843" quat="0.848654 0.135091 0.462258 -0.218755" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.058689 0.0197 0.001" pos="0.141716 -0.590377 0.653428" quat="0.949194 -0.0261117 -0.30191 0.0848422" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0447772 0.015 0.001" pos="-0.174752 -0.778394 0.721105" quat="0.31315 -0.0699518 0.389747 -0.863216" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0805329 0.0361345 0.001" pos="-0.174591 -0.804992 0.650181" quat="0.162559 0.0771444 -0.156188 -0.9712" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.106584 0.0334406 0.001" pos="-0.125276 -0.554925 0.954347" quat="0.585014 0.27256 -0.256635 0.71945" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0455888 0.015 0.001" pos="0.221214 -0.909657 0.497321" quat="0.986281 -0.0397554 -0.0624565 -0.147543" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10317 0.0437514 0.001" pos="-0.168957 -0.636951 0.720299" quat="0.52649 0.00868076 -0.115418 0.842266" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.121132 0.039731 0.001" pos="0.240547 -0.364484 0.426971" quat="0.824775 -0.131942 0.444237 0.324023" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0611185 0.0223685 0.001" pos="0.190967 -0.265384 0.628129" quat="0.82137 -0.42672 -0.0534811 0.374702" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0697743 0.0261929 0.001" pos="0.195491 -0.783194 0.692789" quat="0.655659 -0.304844 -0.601596 -0.339505" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0553899 0.0186782 0.001" pos="-0.0711873 -0.479041 0.862293" quat="0.855137 0.30135 0.150303 0.394129" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0837372 0.0272642 0.001" pos="0.00359066 -0.632032 0.616542" quat="0.134289 -0.0725623 0.0516652 -0.986931" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.122977 0.0431042 0.001" pos="-0.00201907 -0.696848 0.750862" quat="0.883295 0.244718 -0.305534 0.257976" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0665996 0.0286393 0.001" pos="0.106958 -0.267107 0.56399" quat="0.92857 0.297526 0.0744703 0.209023" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.10461 0.0319265 0.001" pos="0.176594 -0.863723 0.536408" quat="0.636055 0.293963 0.0769698 -0.709292" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108651 0.041334 0.001" pos="0.256101 -0.91771 0.495136" quat="0.859909 0.013614 0.294634 -0.416608" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0564825 0.0230867 0.001" pos="-0.188295 -0.733161 0.696532" quat="0.083999 -0.0639859 0.302823 0.947179" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0524276 0.0228152 0.001" pos="-0.359808 -0.470895 0.708135" quat="0.383666 -0.18328 0.298748 0.854376" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0848183 0.0256838 0.001" pos="-0.111678 -0.746399 0.868708" quat="0.676525 -0.0661065 0.212133 -0.702099" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0403448 0.0171193 0.001" pos="-0.340984 -0.581985 0.794392" quat="0.406495 0.455799 -0.130147 0.78107" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0614782 0.0216024 0.001" pos="-0.379772 -0.565776 0.788894" quat="0.151208 -0.591365 0.0368005 -0.791246" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0690547 0.022584 0.001" pos="0.118555 -0.856122 0.571188" quat="0.295929 -0.470416 0.183947 -0.810739" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0752287 0.0249979 0.001" pos="-0.300608 -0.438597 0.825846" quat="0.822792 0.170741 -0.313383 0.442326" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0696499 0.0306658 0.001" pos="-0.261607 -0.661426 0.733019" quat="0.795411 -0.0889979 -0.100934 -0.590943" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0669714 0.0234983 0.001" pos="0.218252 -0.575921 0.583106" quat="0.826853 -0.541299 0.113696 0.101897" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0434543 0.0187665 0.001" pos="0.146154 -0.425125 0.637245" quat="0.0679827 0.368041 0.0420123 0.926369" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0684473 0.0244425 0.001" pos="0.0134807 -0.283017 0.650041" quat="0.378196 0.486359 -0.400898 0.678014" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0482546 0.0201029 0.001" pos="0.125377 -0.911077 0.451943" quat="0.419412 0.281074 0.149119 -0.850209" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0621911 0.0263465 0.001" pos="0.234905 -0.433558 0.589648" quat="0.911168 0.162657 -0.376665 0.0379318" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0439965 0.016571 0.001" pos="-0.386777 -0.469257 0.738306" quat="0.307222 -0.179361 0.395981 0.846548" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0973963 0.0352813 0.001" pos="0.0187753 -0.54084 0.650828" quat="0.295894 0.247065 0.0492687 0.9214" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.124757 0.05 0.001" pos="0.320162 -0.827608 0.613854" quat="0.854715 0.314929 -0.364588 0.193283" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.1133 0.0497535 0.001" pos="0.285111 -0.744824 0.568875" quat="0.878999 0.340552 0.0382748 0.331542" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0639151 0.0200357 0.001" pos="0.0176453 -0.320638 0.628177" quat="0.26987 0.575259 -0.241316 0.733494" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105209 0.0342535 0.001" pos="0.199441 -0.898532 0.41927" quat="0.674011 0.370797 0.170695 -0.615696" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0721098 0.0288774 0.001" pos="-0.0614804 -0.314313 0.722422" quat="0.927127 -0.0536349 0.015483 0.370566" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0943949 0.0381125 0.001" pos="-0.351891 -0.38341 0.751386" quat="0.649922 -0.207808 -0.0856262 0.726007" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0630549 0.02245 0.001" pos="0.191708 -0.54474 0.56428" quat="0.953839 0.0897678 0.163848 0.235131" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.120895 0.0371632 0.001" pos="-0.024773 -0.272563 0.690892" quat="0.10159 0.524368 -0.020768 0.845155" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0726214 0.0230791 0.001" pos="0.25443 -0.446281 0.501193" quat="0.742683 -0.640951 0.176144 0.0810975" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0424089 0.0186349 0.001" pos="0.0947005 -0.278229 0.636226" quat="0.357534 -0.0847084 -0.0105207 0.929991" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.106291 0.0386118 0.001" pos="-0.230913 -0.804518 0.712305" quat="0.274196 -0.0181813 0.324987 -0.904914" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.120152 0.05 0.001" pos="-0.304822 -0.367102 0.780241" quat="0.756955 0.172058 0.0461686 0.628716" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0753958 0.029126 0.001" pos="-0.0467007 -0.260017 0.595199" quat="0.190939 0.139506 -0.0241143 0.971339" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0940049 0.0366874 0.001" pos="0.292133 -0.776721 0.566177" quat="0.97145 -0.131608 0.195715 0.0256912" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.107131 0.0326644 0.001" pos="0.104064 -0.891344 0.395056" quat="0.441712 0.392493 0.206077 -0.779983" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.111179 0.0413303 0.001" pos="0.265162 -0.896492 0.610898" quat="0.816198 0.102302 -0.524341 -0.220048" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0741608 0.0303467 0.001" pos="-0.375352 -0.555104 0.81757" quat="0.476579 -0.228982 -0.240022 -0.814143" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0979667 0.0418328 0.001" pos="0.127787 -0.979241 0.545571" quat="0.471766 -0.354822 0.0770024 -0.803498" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0648821 0.0285292 0.001" pos="-0.276516 -0.622087 0.79802" quat="0.819172 -0.0381045 -0.525393 -0.226865" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0521514 0.0204896 0.001" pos="-0.136357 -0.299945 0.69596" quat="0.640908 -0.232011 0.294004 0.670052" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0700392 0.0301815 0.001" pos="-0.0626684 -0.889844 0.693421" quat="0.685483 -0.481885 0.422471 -0.34557" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0479091 0.0156539 0.001" pos="0.148572 -0.86015 0.572564" quat="0.374393 -0.416606 0.1349 -0.817356" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0835539 0.0367152 0.001" pos="-0.214557 -0.804398 0.661215" quat="0.40102 0.0482949 0.209157 -0.890564" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0517391 0.0200441 0.001" pos="0.118645 -0.63332 0.633399" quat="0.529102 -0.34941 -0.0493718 -0.771703" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0946145 0.0370965 0.001" pos="-0.235331 -0.757707 0.711164" quat="0.0229927 0.112733 -0.411735 -0.904012" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.120787 0.0380317 0.001" pos="0.157542 -0.258469 0.577836" quat="0.929113 -0.307398 -0.121313 0.165949" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0997962 0.0308606 0.001" pos="-0.364679 -0.71017 0.702481" quat="0.474093 0.352396 -0.136322 -0.79528" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0955885 0.0322695 0.001" pos="-0.0949616 -0.751747 0.855441" quat="0.660158 0.328342 -0.172199 -0.653246" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0515445 0.0230807 0.001" pos="0.197182 -0.731564 0.644622" quat="0.854821 -0.0647913 -0.507331 0.0877382" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0514709 0.0223507 0.001" pos="-0.397315 -0.52583 0.668219" quat="0.246326 -0.350024 0.214606 0.877924" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0828288 0.0362245 0.001" pos="0.104865 -0.701641 0.595296" quat="0.730243 0.0498307 -0.0076732 -0.681325" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0812696 0.0336842 0.001" pos="-0.0523358 -0.260924 0.592751" quat="0.152776 0.175523 0.23988 0.942501" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0550622 0.0194263 0.001" pos="-0.365504 -0.562936 0.722158" quat="0.232755 0.061767 0.396101 0.886066" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0917567 0.0381534 0.001" pos="0.229974 -0.549183 0.564424" quat="0.962391 0.165927 0.175815 0.123941" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0651387 0.021381 0.001" pos="-0.14033 -0.753249 0.778052" quat="0.771129 -0.25796 -0.494868 -0.306466" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.106161 0.0400677 0.001" pos="0.231375 -0.960554 0.487358" quat="0.6742 0.246214 -0.114147 -0.68688" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0776155 0.0315108 0.001" pos="0.258369 -0.739667 0.505923" quat="0.812026 -0.378667 0.409149 0.172689" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0410752 0.0153585 0.001" pos="-0.0853725 -0.325396 0.75057" quat="0.938401 0.092924 -0.0968012 0.318431" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0435574 0.0161297 0.001" pos="-0.131324 -0.377624 0.820595" quat="0.788137 0.253132 -0.052368 0.558589" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0462271 0.01898 0.001" pos="0.202032 -0.775243 0.668686" quat="0.729004 0.231426 -0.60965 0.20814" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0462558 0.0191468 0.001" pos="-0.344182 -0.561627 0.762879" quat="0.200733 -0.579379 -0.0652053 -0.787258" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0427746 0.0154585 0.001" pos="-0.361339 -0.540582 0.780339" quat="0.412152 -0.190645 -0.11709 -0.883218" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.084185 0.0295177 0.001" pos="-0.390933 -0.535616 0.818721" quat="0.130158 0.613993 -0.100537 0.771987" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.103014 0.0418896 0.001" pos="-0.128736 -0.759812 0.861745" quat="0.629717 0.0132774 0.125894 -0.76644" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.102606 0.0391504 0.001" pos="-0.373399 -0.436989 0.72286" quat="0.530492 0.221002 0.204805 0.792333" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0974189 0.0417441 0.001" pos="0.232711 -0.761185 0.637727" quat="0.73509 0.364795 -0.23404 0.521337" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.11859 0.0360528 0.001" pos="-0.408902 -0.528008 0.85639" quat="-0.0373567 0.627356 0.131169 0.766696" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0628028 0.027875 0.001" pos="-0.407828 -0.593567 0.77854" quat="0.47444 -0.318539 -0.164114 -0.804056" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114238 0.0379069 0.001" pos="-0.0761414 -0.927251 0.659887" quat="0.752701 -0.0797797 0.292986 -0.584153" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124783 0.0376447 0.001" pos="0.307501 -0.75145 0.54929" quat="0.91464 -0.367015 0.147569 0.0834153" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0474891 0.0207498 0.001" pos="-0.0596324 -0.540571 0.887673" quat="0.977179 -0.00664887 -0.203199 -0.0615413" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100906 0.0304567 0.001" pos="-0.306811 -0.386738 0.794236" quat="0.768395 0.206384 0.00154234 0.605782" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0880692 0.0298964 0.001" pos="-0.113031 -0.500326 0.860355" quat="0.71527 -0.427045 -0.088753 -0.546026" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0825246 0.0325776 0.001" pos="-0.012221 -0.261534 0.496326" quat="0.470474 -0.217588 0.234939 0.822261" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115718 0.0409656 0.001" pos="0.20543 -0.566244 0.681042" quat="0.952223 0.0956154 -0.207845 0.202313" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0485885 0.0175291 0.001" pos="-0.341422 -0.549471 0.727478" quat="0.184055 0.273634 0.603458 0.726007" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0942917 0.0340801 0.001" pos="0.28886 -0.466477 0.581699" quat="0.968377 -0.209422 0.0565163 -0.123268" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0740814 0.0260101 0.001" pos="0.173294 -0.840079 0.556192" quat="0.673681 0.110906 0.238468 -0.690643" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.122144 0.0416893 0.001" pos="0.185396 -0.956726 0.524763" quat="0.701555 -0.132744 0.235323 -0.659411" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124269 0.0494851 0.001" pos="-0.450911 -0.597411 0.689073" quat="0.0274821 -0.216878 -0.0730341 0.973075" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0832312 0.0266267 0.001" pos="-0.177063 -0.360372 0.708547" quat="0.351133 0.271183 0.628688 0.638684" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0701683 0.0249128 0.001" pos="-0.177078 -0.674735 0.72998" quat="0.431211 0.116464 0.174645 0.877492" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.06946 0.0289792 0.001" pos="0.044858 -0.287826 0.483934" quat="0.755411 -0.0509822 0.426451 0.494867" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.061301 0.0205285 0.001" pos="0.21978 -0.926856 0.527725" quat="0.896873 -0.250762 -0.19601 -0.30711" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0957604 0.0368355 0.001" pos="-0.19894 -0.758206 0.589595" quat="0.0623362 0.257522 -0.151774 -0.95224" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0757732 0.0242678 0.001" pos="0.302857 -0.404365 0.535245" quat="0.992628 0.0295997 0.0742299 -0.0911249" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0960224 0.0370835 0.001" pos="-0.0157223 -0.687471 0.83213" quat="0.938611 0.169035 -0.0369127 -0.298454" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106295 0.0402099 0.001" pos="-0.0188933 -0.318463 0.65627" quat="0.117076 0.523072 -0.0460662 0.842951" material="leaf"/>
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
    <body name="avocado" pos="-0.0216446 -0.363503 0.509599" quat="0.995947 0.057201 -0.0694125 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018571 0.018571 0.0214469" pos="0 0 -0.00291053" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157211 0.0157211 0.0205298" pos="0 0 0.00382755" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0223574 -0.00151452 -0.00177149 0.0465639" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00151452 -0.00177149 0.0465639 -0.0060581 -0.00708594 0.0707704" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0060581 -0.00708594 0.0707704 -0.0136307 -0.0159434 0.0949769" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00304302 -0.101441 0.499022" xyaxes="-0.998093 0.0617251 0 0.00238578 0.0385781 0.999253" fovy="69.4"/>
  </worldbody>
</mujoco>
