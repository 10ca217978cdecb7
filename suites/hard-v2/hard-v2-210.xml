<mujoco model="hard-v2-210">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.257709" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.257709 0.0990837 -0.575125 0.49377" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0990837 -0.575125 0.49377 0.20935 -0.685854 0.620277" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.20935 -0.685854 0.620277 0.276679 -0.796895 0.65473" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.20935 -0.685854 0.620277 0.314405 -0.697898 0.736077" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0990837 -0.575125 0.49377 0.214359 -0.670941 0.599836" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.214359 -0.670941 0.599836 0.259818 -0.693122 0.726483" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.214359 -0.670941 0.599836 0.291834 -0.689414 0.684681" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0990837 -0.575125 0.49377 0.234079 -0.670141 0.611709" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.234079 -0.670141 0.611709 0.295635 -0.69076 0.75782" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.234079 -0.670141 0.611709 0.332089 -0.662738 0.686397" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.257709 0.0839926 -0.454664 0.474203" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0839926 -0.454664 0.474203 0.180855 -0.360692 0.548595" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.180855 -0.360692 0.548595 0.235222 -0.265246 0.585676" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.180855 -0.360692 0.548595 0.262485 -0.33013 0.590922" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0839926 -0.454664 0.474203 0.104307 -0.458572 0.645105" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.104307 -0.458572 0.645105 0.0826414 -0.487103 0.770155" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.104307 -0.458572 0.645105 0.157197 -0.430601 0.750875" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0839926 -0.454664 0.474203 0.143766 -0.345015 0.55691" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.143766 -0.345015 0.55691 0.158371 -0.277707 0.638272" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.143766 -0.345015 0.55691 0.221568 -0.289176 0.599886" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.257709 -0.0143369 -0.423805 0.452792" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0143369 -0.423805 0.452792 0.0328517 -0.325357 0.542086" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0328517 -0.325357 0.542086 0.106358 -0.252543 0.579928" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0328517 -0.325357 0.542086 0.0388056 -0.242272 0.579914" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0143369 -0.423805 0.452792 -0.0446075 -0.313528 0.521257" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0446075 -0.313528 0.521257 -0.0402837 -0.231107 0.543092" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0446075 -0.313528 0.521257 -0.0354902 -0.234445 0.590396" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.257709 -0.11915 -0.521387 0.483376" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.11915 -0.521387 0.483376 -0.141053 -0.549102 0.661026" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.141053 -0.549102 0.661026 -0.213858 -0.577301 0.761836" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.141053 -0.549102 0.661026 -0.126201 -0.56088 0.80307" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.141053 -0.549102 0.661026 -0.197698 -0.600096 0.763545" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.11915 -0.521387 0.483376 -0.261089 -0.476304 0.575029" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.261089 -0.476304 0.575029 -0.320401 -0.411224 0.646706" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.261089 -0.476304 0.575029 -0.316301 -0.46788 0.666" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.261089 -0.476304 0.575029 -0.34774 -0.483399 0.650053" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.11915 -0.521387 0.483376 -0.176272 -0.569651 0.647183" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.176272 -0.569651 0.647183 -0.223674 -0.629517 0.729108" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.176272 -0.569651 0.647183 -0.209044 -0.542302 0.758386" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.257709 -0.0144387 -0.585981 0.413443" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0144387 -0.585981 0.413443 -0.0989324 -0.601764 0.491918" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.0989324 -0.601764 0.491918 -0.139451 -0.639671 0.554991" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="-0.0989324 -0.601764 0.491918 -0.13033 -0.630253 0.554489" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0144387 -0.585981 0.413443 0.00765966 -0.614691 0.528773" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.00765966 -0.614691 0.528773 0.0555074 -0.623148 0.608997" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.00765966 -0.614691 0.528773 -0.00205039 -0.613306 0.622878" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0996628 -0.464688 0.671912 -0.00631133 -0.395979 0.669227" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0890899 0.0395178 0.001" pos="-0.322902 -0.642306 0.701476" quat="-0.000683299 0.145638 -0.444588 -0.883816" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115918 0.0428383 0.001" pos="-0.209937 -0.655923 0.828426" quat="0.387858 -0.181462 0.0928534 -0.898897" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0638003 0.0222951 0.001" pos="-0.0109714 -0.199165 0.54136" quat="0.430983 0.0417282 0.584921 0.685842" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118448 0.05 0.001" pos="0.252634 -0.791799 0.756321" quat="0.606338 0.0574961 -0.530769 -0.58935" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.08983 0.0362864 0.001" pos="0.225814 -0.851282 0.711612" quat="0.399255 -0.394109 0.0618463 -0.825499" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0503826 0.0185481 0.001" pos="0.181013 -0.402305 0.685863" quat="0.921643 -0.13505 0.0850179 0.353704" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0530079 0.0232452 0.001" pos="-0.145364 -0.500401 0.827567" quat="0.542749 0.254036 0.0423513 0.799435" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.112732 0.0461131 0.001" pos="0.263573 -0.730477 0.848639" quat="0.306541 -0.455034 -0.255911 -0.795918" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.122473 0.0434721 0.001" pos="-0.160297 -0.691465 0.802679" quat="0.800772 -0.124124 -0.164314 -0.562458" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0605253 0.0220054 0.001" pos="0.308378 -0.270532 0.603686" quat="0.925691 -0.356944 -0.0994401 -0.0761523" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.114064 0.0436295 0.001" pos="-0.0167054 -0.558908 0.742758" quat="0.292627 -0.117488 0.398921 -0.861062" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.096149 0.0338426 0.001" pos="-0.154497 -0.692298 0.731337" quat="0.753227 -0.216894 0.172066 -0.596657" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0622882 0.0245706 0.001" pos="0.117082 -0.372528 0.782369" quat="0.380351 0.309546 0.161333 0.856438" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0599678 0.021749 0.001" pos="0.131706 -0.277282 0.515695" quat="0.937957 -0.0537657 0.335558 0.0688993" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.101613 0.0318666 0.001" pos="-0.0919757 -0.6049 0.649924" quat="0.821158 -0.00583741 -0.552118 0.144333" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0688113 0.023891 0.001" pos="-0.395477 -0.456114 0.64116" quat="-0.0182037 -0.165287 -0.51715 0.839586" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0867192 0.0338091 0.001" pos="0.101328 -0.215527 0.671029" quat="0.590019 0.38271 -0.390474 0.594088" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0973399 0.0418932 0.001" pos="0.192217 -0.501645 0.7606" quat="0.969802 -0.0835916 -0.183547 -0.137138" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0922409 0.0345424 0.001" pos="-0.180015 -0.518306 0.81807" quat="0.565761 0.433689 -0.164301 0.681787" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120373 0.0370015 0.001" pos="-0.232946 -0.495542 0.854668" quat="0.210048 0.248231 0.187963 0.926785" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.123398 0.043059 0.001" pos="-0.264886 -0.732093 0.65284" quat="0.560452 0.0723176 0.294195 -0.770787" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0800222 0.0293777 0.001" pos="0.185147 -0.610516 0.685272" quat="0.46612 0.271542 -0.151523 0.828274" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106562 0.0470437 0.001" pos="0.21207 -0.264621 0.522953" quat="0.921581 0.303357 0.212212 -0.116743" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.103603 0.0429119 0.001" pos="0.217258 -0.341819 0.708422" quat="0.874751 -0.156204 0.0398097 0.456976" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.120532 0.0398505 0.001" pos="-0.281854 -0.693845 0.713566" quat="0.425047 0.0941805 0.241631 -0.867225" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0652228 0.0219802 0.001" pos="-0.2799 -0.578571 0.768374" quat="0.223375 -0.0921257 0.11852 -0.963104" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102734 0.0401094 0.001" pos="0.324885 -0.771666 0.557429" quat="0.62991 0.668448 0.158881 -0.362143" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0483152 0.0209874 0.001" pos="0.26568 -0.8448 0.614818" quat="0.606693 0.212295 0.26844 -0.717491" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0676591 0.024583 0.001" pos="0.294152 -0.768825 0.683694" quat="0.73453 0.16428 -0.209722 -0.624095" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.061314 0.019317 0.001" pos="0.0630136 -0.226551 0.51289" quat="0.732034 -0.37225 0.188589 0.538507" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0747198 0.0253349 0.001" pos="-0.0895293 -0.202303 0.481999" quat="0.424678 -0.22819 0.272734 0.832583" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0692254 0.0211121 0.001" pos="-0.24196 -0.66521 0.733631" quat="0.45614 0.170816 0.0631202 -0.871076" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0950575 0.03549 0.001" pos="-0.239076 -0.636893 0.805961" quat="0.602819 -0.0132278 -0.342733 -0.720394" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0876871 0.0368738 0.001" pos="-0.194259 -0.67279 0.752702" quat="0.612755 0.375587 -0.437131 -0.540724" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.078086 0.0256809 0.001" pos="-0.270747 -0.526923 0.713772" quat="0.762159 -0.334106 -0.227845 -0.505542" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0734033 0.0225989 0.001" pos="-0.24429 -0.499436 0.771598" quat="0.476001 0.189204 0.034562 0.858155" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112418 0.0413998 0.001" pos="-0.246566 -0.572005 0.833507" quat="-0.00172464 -0.182336 0.272577 -0.944697" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.113616 0.0362876 0.001" pos="-0.129425 -0.566187 0.653823" quat="0.561233 0.443345 -0.24306 0.655274" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0447289 0.015 0.001" pos="0.331847 -0.726226 0.682712" quat="0.937203 -0.0481547 0.214585 -0.270713" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0744125 0.0280593 0.001" pos="-0.176319 -0.692722 0.695259" quat="0.814126 0.10889 -0.0350261 -0.569311" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.09227 0.0344928 0.001" pos="0.307913 -0.345345 0.596417" quat="0.911939 -0.332515 0.0767414 -0.227841" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.114702 0.0436816 0.001" pos="-0.0460169 -0.491068 0.775713" quat="-0.00773342 -0.0392312 0.624688 -0.77985" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0905276 0.0367457 0.001" pos="-0.091382 -0.176657 0.472269" quat="0.29943 -0.412387 -0.0888136 0.855798" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0793818 0.0248077 0.001" pos="0.247701 -0.247578 0.633761" quat="0.985419 0.0467446 0.0318632 0.160463" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0430945 0.015 0.001" pos="-0.182155 -0.540922 0.780804" quat="0.183207 0.156335 -0.211936 0.947142" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0650134 0.0230857 0.001" pos="0.312626 -0.752587 0.717685" quat="0.907542 0.0797805 0.0243922 -0.411593" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0592206 0.024989 0.001" pos="-0.0922038 -0.49804 0.82213" quat="0.853521 0.0364341 -0.137971 0.501137" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0926933 0.0315837 0.001" pos="0.276089 -0.594045 0.712537" quat="0.760353 0.13719 -0.143111 0.618516" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.103877 0.0447788 0.001" pos="0.396567 -0.698555 0.599977" quat="0.854614 0.411036 0.188205 -0.255469" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0689639 0.0251485 0.001" pos="-0.0889558 -0.635475 0.812991" quat="0.728009 -0.437945 0.209932 -0.483875" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0411925 0.015 0.001" pos="0.282504 -0.714014 0.670284" quat="0.675309 -0.367036 -0.0410081 -0.638404" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0473456 0.0180737 0.001" pos="0.267809 -0.636962 0.752351" quat="0.609217 -0.439247 -0.574778 0.32488" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.084337 0.0376968 0.001" pos="-0.00692093 -0.201362 0.461473" quat="0.642284 -0.512013 0.147216 0.551037" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120459 0.05 0.001" pos="0.254074 -0.613824 0.764378" quat="0.46738 0.460368 -0.282511 0.69986" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0486338 0.0157513 0.001" pos="0.250882 -0.823342 0.608772" quat="0.507212 0.382293 0.0230076 -0.772049" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.118318 0.05 0.001" pos="0.137733 -0.521347 0.601768" quat="0.823147 -0.386041 -0.180222 0.375394" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.103448 0.0353718 0.001" pos="-0.0286335 -0.482999 0.739281" quat="0.0242258 -0.032459 -0.112919 -0.992778" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0932588 0.0301819 0.001" pos="0.328396 -0.408633 0.582595" quat="0.93039 0.0438787 -0.0110064 -0.363769" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0549179 0.0183749 0.001" pos="0.335124 -0.714718 0.634297" quat="0.781997 0.469416 -0.0684852 -0.404277" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.109514 0.0408718 0.001" pos="0.237877 -0.223662 0.625064" quat="0.452865 0.540906 0.333659 0.625304" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0681199 0.0217023 0.001" pos="0.192794 -0.710047 0.771403" quat="0.039287 -0.316408 0.214582 -0.923199" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0700232 0.0282261 0.001" pos="-0.171804 -0.49668 0.835128" quat="0.472794 0.0910261 -0.236242 0.84402" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.120428 0.0371572 0.001" pos="-0.41477 -0.539396 0.553725" quat="0.219485 0.266925 -0.0446157 -0.93733" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113266 0.0383372 0.001" pos="0.406438 -0.678731 0.628666" quat="0.88387 0.409909 0.218485 -0.0548842" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121199 0.05 0.001" pos="0.254795 -0.873164 0.765428" quat="0.520687 -0.385419 -0.247067 -0.720622" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.105395 0.0429009 0.001" pos="-0.149545 -0.629631 0.849131" quat="0.857159 -0.179913 -0.354129 -0.327876" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.098185 0.0313801 0.001" pos="0.269264 -0.566148 0.674627" quat="0.728479 0.170138 -0.129306 0.650885" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0660593 0.0203147 0.001" pos="0.264689 -0.254972 0.54065" quat="0.875437 0.0491304 0.427909 0.219297" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.106742 0.0417032 0.001" pos="0.0503714 -0.234911 0.674684" quat="0.142742 0.189915 0.213202 0.947682" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0796927 0.0261072 0.001" pos="-0.0208309 -0.182673 0.466396" quat="0.472875 -0.616974 0.0194636 0.628772" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0578715 0.022088 0.001" pos="0.149817 -0.477217 0.787961" quat="0.966387 0.0924002 -0.230357 0.0670406" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.084884 0.0371309 0.001" pos="-0.243389 -0.655004 0.622525" quat="0.363374 0.306584 -0.102559 -0.873754" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0880049 0.0368999 0.001" pos="0.340832 -0.744565 0.696989" quat="0.956704 0.0670516 0.0529055 -0.278249" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0618856 0.0247861 0.001" pos="0.278227 -0.331988 0.620539" quat="0.916355 -0.250727 -0.0849468 -0.300355" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.081111 0.0338719 0.001" pos="0.0256296 -0.241449 0.500368" quat="0.81384 -0.441725 0.00259041 0.377541" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.12183 0.0382778 0.001" pos="0.125556 -0.694509 0.738594" quat="0.145014 -0.280088 -0.292367 -0.902797" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.109599 0.0396697 0.001" pos="0.406418 -0.741583 0.633832" quat="0.889113 -0.246141 0.26864 -0.276994" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.051669 0.0188386 0.001" pos="0.326517 -0.740156 0.728509" quat="0.871626 0.208494 -0.0482692 -0.440986" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0404253 0.0171175 0.001" pos="0.284227 -0.641813 0.696627" quat="0.667654 0.466323 0.1957 0.546336" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0832346 0.0273182 0.001" pos="0.371896 -0.720211 0.662948" quat="0.884042 0.384111 0.157639 -0.214657" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.11616 0.04387 0.001" pos="0.427606 -0.728953 0.677562" quat="0.964498 0.0358284 0.226405 -0.131154" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0947738 0.0346311 0.001" pos="0.199293 -0.834826 0.69015" quat="0.525566 0.00818162 -0.443633 -0.725881" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0482232 0.0164168 0.001" pos="0.366347 -0.639453 0.642382" quat="0.908207 -0.225539 0.228733 0.268279" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.068438 0.0275065 0.001" pos="0.247159 -0.755486 0.756343" quat="0.396598 -0.36545 0.270391 -0.797524" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0633101 0.0256918 0.001" pos="0.0816291 -0.273987 0.503152" quat="0.799473 0.411749 0.410497 0.150988" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0650422 0.0197157 0.001" pos="0.0167879 -0.446189 0.774088" quat="0.250036 0.104666 -0.0457383 0.961476" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0913562 0.0341576 0.001" pos="-0.026105 -0.529678 0.820926" quat="0.922404 -0.346035 -0.132074 0.109483" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.110867 0.0364275 0.001" pos="-0.0547267 -0.72372 0.561292" quat="0.861816 -0.10356 -0.0808928 -0.489903" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106253 0.0389226 0.001" pos="-0.310936 -0.588414 0.731205" quat="0.0608353 -0.0711149 0.407326 0.908475" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0945862 0.0415986 0.001" pos="-0.290952 -0.616646 0.63703" quat="0.076012 0.199769 -0.28165 -0.935408" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.111209 0.0380751 0.001" pos="-0.188097 -0.666374 0.797576" quat="0.502692 -0.126666 -0.00676665 -0.855109" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0500621 0.0155135 0.001" pos="0.21549 -0.794329 0.614431" quat="0.477217 0.26694 -0.1044 -0.830727" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0494597 0.0154491 0.001" pos="0.208851 -0.215445 0.558256" quat="0.547867 -0.117319 0.192716 0.805567" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0480634 0.0171096 0.001" pos="0.211091 -0.674803 0.758313" quat="0.184238 0.320309 -0.111984 0.922452" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.11322 0.0442118 0.001" pos="0.284797 -0.578739 0.819254" quat="0.472015 0.484704 0.215528 0.704139" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0821597 0.0360736 0.001" pos="-0.345644 -0.331109 0.597876" quat="0.544694 -0.270928 0.0680245 0.790746" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11306 0.05 0.001" pos="0.133032 -0.598159 0.745549" quat="0.819347 0.00732661 -0.0665053 -0.56938" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0804627 0.0352183 0.001" pos="0.15354 -0.320137 0.72365" quat="0.39173 -0.566787 -0.103675 -0.717322" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0744717 0.028343 0.001" pos="0.2743 -0.249911 0.561774" quat="0.783737 0.0323483 0.199483 0.587296" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0894821 0.0368634 0.001" pos="0.305588 -0.407342 0.551414" quat="0.916297 0.217902 0.024316 -0.335152" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0899514 0.0352042 0.001" pos="0.312877 -0.313909 0.596759" quat="0.947226 -0.290707 -0.113973 -0.0725382" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.060492 0.0270262 0.001" pos="0.179695 -0.227045 0.579346" quat="0.474194 0.0340787 0.0167332 0.879601" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0416588 0.0182917 0.001" pos="0.00953281 -0.663747 0.592762" quat="0.520768 -0.234781 -0.104957 -0.814041" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0881321 0.0348096 0.001" pos="0.376007 -0.635001 0.660383" quat="0.829691 0.468717 0.243793 0.180227" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0735231 0.0285586 0.001" pos="-0.0583627 -0.266281 0.66245" quat="0.266178 -0.555731 -0.182009 -0.76628" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.112368 0.0415145 0.001" pos="0.395325 -0.780084 0.63599" quat="0.745956 -0.663284 0.0330412 0.0501135" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0854836 0.0367152 0.001" pos="-0.0266462 -0.562899 0.81655" quat="0.973354 -0.219 -0.0633798 -0.0245804" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.063691 0.023738 0.001" pos="0.332056 -0.744866 0.650976" quat="0.849063 -0.285011 0.301841 -0.326731" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0447635 0.0159636 0.001" pos="-0.309428 -0.519556 0.693049" quat="0.618074 -0.400099 0.0303945 -0.676004" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0835042 0.0303537 0.001" pos="0.0870344 -0.419763 0.818251" quat="-0.0653871 0.379338 0.3014 0.872345" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0931588 0.0346984 0.001" pos="-0.00832613 -0.670881 0.680527" quat="0.190315 -0.420099 0.130978 -0.877577" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0467137 0.0196347 0.001" pos="0.0366207 -0.496114 0.706448" quat="0.175161 -0.0842902 0.427217 -0.883006" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0579261 0.0253439 0.001" pos="-0.230942 -0.631669 0.719057" quat="0.484211 0.156194 -0.0264539 -0.86049" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.10941 0.0402332 0.001" pos="-0.0817713 -0.743608 0.570934" quat="0.830926 0.0686807 -0.124011 -0.53802" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.071814 0.0245138 0.001" pos="0.23563 -0.219197 0.55173" quat="0.75308 -0.151349 0.242564 0.59256" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0828338 0.0335218 0.001" pos="-0.0222951 -0.195507 0.631345" quat="0.685857 0.349224 -0.412679 0.487174" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0520478 0.0162114 0.001" pos="0.308049 -0.720887 0.690159" quat="0.88778 0.378957 -0.0317641 -0.259286" material="leaf"/>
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
    <body name="avocado" pos="-0.018629 -0.365437 0.555114" quat="0.991405 0.0906187 0.0943677 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192946 0.0192946 0.0253271" pos="0 0 -0.0044769" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0155725 0.0155725 0.0239166" pos="0 0 0.00588744" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027804 -0.00108624 -0.00103618 0.057869" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00108624 -0.00103618 0.057869 -0.00434494 -0.00414472 0.0879339" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00434494 -0.00414472 0.0879339 -0.00977613 -0.00932562 0.117999" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0658218 -0.0501974 0.531254" xyaxes="-0.989124 -0.147086 0 -0.00155064 0.0104277 0.999944" fovy="69.4"/>
  </worldbody>
</mujoco>
