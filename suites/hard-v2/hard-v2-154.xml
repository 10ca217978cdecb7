<mujoco model="hard-v2-154">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.364641" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.364641 0.00197805 -0.463699 0.542715" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00197805 -0.463699 0.542715 0.0529625 -0.411886 0.644122" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0529625 -0.411886 0.644122 0.116113 -0.373756 0.682416" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0529625 -0.411886 0.644122 0.0590356 -0.387247 0.739501" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0529625 -0.411886 0.644122 0.0859065 -0.393267 0.736375" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00197805 -0.463699 0.542715 -0.0403956 -0.391426 0.63764" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0403956 -0.391426 0.63764 -0.0950696 -0.354769 0.686347" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0403956 -0.391426 0.63764 -0.0199132 -0.330949 0.706312" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0403956 -0.391426 0.63764 -0.0429016 -0.312283 0.691512" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.00197805 -0.463699 0.542715 -0.0117097 -0.367892 0.630822" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0117097 -0.367892 0.630822 -0.00611226 -0.277662 0.648799" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0117097 -0.367892 0.630822 -0.0369574 -0.293276 0.661714" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.364641 -0.0862998 -0.548707 0.531616" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0862998 -0.548707 0.531616 -0.191616 -0.501563 0.624566" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.191616 -0.501563 0.624566 -0.272255 -0.50637 0.71085" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.191616 -0.501563 0.624566 -0.246908 -0.432598 0.677396" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.191616 -0.501563 0.624566 -0.238015 -0.459061 0.704279" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0862998 -0.548707 0.531616 -0.231077 -0.552476 0.583808" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.231077 -0.552476 0.583808 -0.333708 -0.521939 0.600928" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.231077 -0.552476 0.583808 -0.312497 -0.591095 0.617755" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.364641 -0.0310376 -0.622208 0.596411" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0310376 -0.622208 0.596411 -0.145249 -0.649168 0.770199" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.145249 -0.649168 0.770199 -0.268322 -0.663816 0.846196" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.145249 -0.649168 0.770199 -0.223074 -0.611695 0.872293" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.145249 -0.649168 0.770199 -0.229845 -0.713814 0.85394" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0310376 -0.622208 0.596411 -0.00433964 -0.64611 0.78613" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.00433964 -0.64611 0.78613 0.0580081 -0.660014 0.882899" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.00433964 -0.64611 0.78613 -0.00205521 -0.707905 0.924546" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.364641 0.0973405 -0.579519 0.529135" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0973405 -0.579519 0.529135 0.195827 -0.543034 0.608588" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.195827 -0.543034 0.608588 0.267835 -0.491387 0.640484" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.195827 -0.543034 0.608588 0.234611 -0.496722 0.681607" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0973405 -0.579519 0.529135 0.219913 -0.552001 0.627679" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.219913 -0.552001 0.627679 0.2718 -0.556037 0.718761" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.219913 -0.552001 0.627679 0.294536 -0.572989 0.700437" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0973405 -0.579519 0.529135 0.201482 -0.639886 0.561008" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.201482 -0.639886 0.561008 0.263591 -0.700964 0.601334" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.201482 -0.639886 0.561008 0.249981 -0.69482 0.627026" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.364641 0.0771758 -0.502835 0.579684" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0771758 -0.502835 0.579684 0.178757 -0.412134 0.693526" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.178757 -0.412134 0.693526 0.251591 -0.390005 0.805" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.178757 -0.412134 0.693526 0.264254 -0.404951 0.767828" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0771758 -0.502835 0.579684 0.0937628 -0.398902 0.695165" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.0937628 -0.398902 0.695165 0.0738577 -0.321079 0.787896" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.0937628 -0.398902 0.695165 0.134642 -0.304605 0.761935" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0937628 -0.398902 0.695165 0.14614 -0.295704 0.736359" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.021942 -0.33694 0.69951 0.0020872 -0.346606 0.700856" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0897738 0.0312073 0.001" pos="0.250133 -0.389049 0.654308" quat="0.62356 -0.163397 -0.291048 0.706941" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0900393 0.0385228 0.001" pos="-0.332103 -0.469493 0.64589" quat="0.082674 0.0540692 0.197199 -0.975374" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0483074 0.0215617 0.001" pos="0.128739 -0.355476 0.792054" quat="0.92706 0.0919298 -0.362948 0.0194348" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0446471 0.0184526 0.001" pos="0.243441 -0.756749 0.607647" quat="0.563775 0.115089 -0.252663 -0.777865" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0694377 0.0282611 0.001" pos="0.00809843 -0.320273 0.74655" quat="0.41976 0.148913 0.209374 0.87051" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0841235 0.0345921 0.001" pos="0.177361 -0.419718 0.688913" quat="0.477272 0.0799627 -0.0212301 0.874852" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0731306 0.0317916 0.001" pos="-0.358662 -0.450039 0.556491" quat="0.483095 -0.353618 -0.0626505 0.798529" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0500087 0.0216403 0.001" pos="0.288759 -0.648345 0.601373" quat="0.983156 -0.072204 -0.0513532 0.159857" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0746822 0.0256385 0.001" pos="-0.34109 -0.45868 0.680486" quat="0.321784 -0.0639626 0.320911 0.88847" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.123719 0.0440878 0.001" pos="-0.37218 -0.445911 0.497101" quat="0.319763 -0.464873 -0.050142 0.824094" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0875438 0.0347927 0.001" pos="0.0630694 -0.258292 0.70393" quat="0.833522 0.387241 -0.190778 0.344804" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0916571 0.0294239 0.001" pos="-0.177099 -0.414979 0.676483" quat="0.252886 -0.0531968 0.209767 -0.942983" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0597884 0.0221132 0.001" pos="-0.24168 -0.486327 0.773195" quat="0.722026 0.390012 -0.405886 0.402275" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0466451 0.0158828 0.001" pos="0.113537 -0.315307 0.716151" quat="0.721978 0.450544 0.39335 0.347898" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104152 0.0341917 0.001" pos="-0.387526 -0.587611 0.52923" quat="-0.144616 0.358682 -0.350257 -0.853084" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.117182 0.05 0.001" pos="-0.257176 -0.403524 0.787857" quat="0.681163 -0.268834 -0.592663 0.335403" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0661985 0.0219187 0.001" pos="0.194392 -0.428874 0.679915" quat="0.521849 -0.0572207 -0.155695 0.836755" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0815479 0.0283151 0.001" pos="0.169945 -0.429724 0.717247" quat="0.949465 -0.263005 0.0455574 -0.165137" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.119722 0.05 0.001" pos="-0.308533 -0.573308 0.764852" quat="0.389879 -0.0419877 0.371713 0.841463" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0620564 0.0217786 0.001" pos="-0.0820477 -0.267364 0.646923" quat="0.267112 -0.415699 -0.321628 0.807714" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0499137 0.0198914 0.001" pos="0.220449 -0.551679 0.705511" quat="0.663892 -0.271651 -0.392334 -0.575784" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100603 0.036286 0.001" pos="-0.302804 -0.562573 0.874037" quat="0.542719 0.067096 -0.179746 0.817708" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.111547 0.0373335 0.001" pos="-0.364443 -0.426099 0.678375" quat="0.344782 -0.127362 0.0266947 0.929619" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0612158 0.021255 0.001" pos="0.265674 -0.4079 0.691902" quat="0.93119 0.328207 0.149204 -0.0538775" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0763956 0.0278263 0.001" pos="0.0212302 -0.254101 0.662269" quat="0.910556 -0.147429 0.116052 0.368354" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0796809 0.034925 0.001" pos="0.183935 -0.337051 0.653911" quat="0.889391 -0.299598 0.248609 0.239619" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0999063 0.0345351 0.001" pos="-0.293004 -0.614647 0.709566" quat="0.588634 -0.0783794 0.0128563 -0.804488" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120313 0.05 0.001" pos="0.0498801 -0.221014 0.75583" quat="0.827662 0.150262 -0.418384 0.342566" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0829798 0.0296981 0.001" pos="0.236394 -0.289336 0.704407" quat="0.935669 -0.311473 0.129926 0.103085" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.124643 0.0417173 0.001" pos="-0.278164 -0.79335 0.839264" quat="0.500678 0.323916 -0.494275 -0.632528" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0892656 0.0340327 0.001" pos="-0.193056 -0.666717 0.949609" quat="0.776111 -0.0352978 -0.530511 -0.339062" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.113022 0.040659 0.001" pos="-0.319077 -0.634277 0.890536" quat="0.258092 0.253135 0.247937 0.898798" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.120499 0.0471149 0.001" pos="0.362961 -0.480102 0.716499" quat="0.900849 0.25472 0.103509 -0.335967" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0529794 0.0172187 0.001" pos="-0.0220416 -0.348493 0.734167" quat="0.800574 -0.06991 -0.589259 -0.0834691" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0462906 0.019436 0.001" pos="0.115365 -0.276337 0.782863" quat="0.915574 -0.0099508 0.0392763 0.400102" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108276 0.0370747 0.001" pos="0.154885 -0.601295 0.844296" quat="0.945104 -0.204927 0.0417753 0.251074" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0996036 0.0301967 0.001" pos="0.344038 -0.356193 0.705968" quat="0.93604 0.0729348 0.273594 0.208939" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.107076 0.0441349 0.001" pos="0.191869 -0.329501 0.597534" quat="0.880413 -0.187497 0.335809 0.2774" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.105721 0.0368795 0.001" pos="0.125827 -0.50364 0.715928" quat="0.821388 -0.267468 -0.00860047 -0.503695" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.063555 0.0220499 0.001" pos="0.30721 -0.462228 0.743231" quat="0.885922 -0.213038 0.206684 -0.356424" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0521869 0.0184761 0.001" pos="0.0816044 -0.32516 0.660578" quat="0.630118 -0.26964 -0.252404 0.683036" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0755385 0.0306708 0.001" pos="-0.307757 -0.614003 0.840346" quat="-0.0314685 0.177042 -0.241507 -0.953593" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0786206 0.0283536 0.001" pos="-0.151303 -0.56745 0.896926" quat="0.837226 0.20886 -0.267549 0.428774" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.07072 0.0310189 0.001" pos="0.198013 -0.309835 0.71073" quat="0.865354 -0.443593 0.0918763 0.214352" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0620065 0.0211193 0.001" pos="-0.260129 -0.635843 0.800636" quat="0.0111636 0.17315 -0.205817 -0.963086" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101601 0.0343392 0.001" pos="-0.39145 -0.607519 0.573615" quat="0.352862 -0.128694 0.551069 -0.745151" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0987618 0.04272 0.001" pos="-0.303014 -0.439491 0.615136" quat="0.336141 -0.0329216 0.368524 0.866092" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0855188 0.0315757 0.001" pos="-0.0339353 -0.248209 0.564158" quat="0.570186 -0.21125 0.450331 0.653807" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109835 0.0370978 0.001" pos="0.197868 -0.522817 0.751583" quat="0.214304 0.582548 -0.0737441 0.78056" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.106915 0.0462778 0.001" pos="0.304633 -0.491182 0.531663" quat="0.697427 -0.567757 0.244514 0.362575" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.110643 0.0386484 0.001" pos="0.267555 -0.304244 0.747172" quat="0.994799 -0.0860972 -0.0532404 -0.0113092" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.119478 0.0468241 0.001" pos="-0.0399276 -0.212472 0.558392" quat="0.678582 -0.127946 0.435375 0.577586" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0961809 0.0306096 0.001" pos="-0.348353 -0.538165 0.694701" quat="0.181526 0.461858 0.0806622 0.864424" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0845235 0.0289814 0.001" pos="-0.168114 -0.372162 0.628247" quat="0.0768251 0.215043 0.187166 -0.955418" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0646406 0.025447 0.001" pos="0.0141619 -0.373009 0.752604" quat="0.186119 0.271217 -0.0557987 0.942702" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.101881 0.0448903 0.001" pos="0.132995 -0.233085 0.747853" quat="0.84656 0.157049 0.223017 0.457095" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0471095 0.0160612 0.001" pos="0.277975 -0.51391 0.702511" quat="0.775827 0.151253 -0.23566 0.565402" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.079493 0.0354851 0.001" pos="0.0702758 -0.668925 0.971212" quat="0.900243 -0.268877 -0.314653 0.135134" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0817623 0.0343104 0.001" pos="0.0890985 -0.572379 0.901724" quat="0.737728 -0.368989 -0.38189 0.416851" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0986023 0.0321781 0.001" pos="0.126328 -0.245006 0.671832" quat="0.72156 -0.0496636 0.374506 0.580197" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0979526 0.0429229 0.001" pos="0.221782 -0.758588 0.679535" quat="0.475991 -0.36495 -0.193043 -0.776517" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106898 0.0414009 0.001" pos="0.262979 -0.304759 0.755398" quat="0.993601 0.0691431 -0.0891191 -0.00584529" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107499 0.0366473 0.001" pos="-0.132961 -0.313005 0.768483" quat="0.211764 0.294151 -0.475606 0.801517" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0680725 0.0264326 0.001" pos="0.0195558 -0.362571 0.825576" quat="0.0463533 -0.38978 0.348003 -0.851362" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0718575 0.0256401 0.001" pos="-0.0123666 -0.35856 0.744257" quat="0.780981 -0.241009 -0.542299 -0.194667" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.116379 0.0434625 0.001" pos="0.270183 -0.433954 0.760802" quat="0.675332 0.231221 -0.0382784 0.699285" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0830656 0.0272533 0.001" pos="-0.29053 -0.53152 0.732217" quat="0.415298 -0.140904 -0.21181 -0.87339" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0885796 0.0285045 0.001" pos="0.175812 -0.330304 0.770391" quat="0.95166 0.17702 -0.142849 0.206401" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0934751 0.041093 0.001" pos="-0.363628 -0.466183 0.668391" quat="0.274766 -0.0577055 0.546574 0.788942" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.080179 0.0245761 0.001" pos="-0.033449 -0.236519 0.588968" quat="0.708645 -0.0308376 0.490839 0.505913" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0507032 0.0184542 0.001" pos="-0.137555 -0.323338 0.647308" quat="0.291071 -0.303254 0.0788879 0.903931" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.122725 0.0493538 0.001" pos="-0.226692 -0.322817 0.687615" quat="0.732705 -0.0651931 0.0223248 0.677049" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0936074 0.0394683 0.001" pos="-0.00510621 -0.786517 0.841962" quat="0.700536 -0.00321438 0.130162 -0.701639" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0989368 0.0323898 0.001" pos="-0.368203 -0.464065 0.666287" quat="0.174132 -0.220499 -0.0871918 0.955749" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0417032 0.0181073 0.001" pos="0.27164 -0.351801 0.786153" quat="0.745671 -0.0954097 -0.29233 0.591113" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0459095 0.0150942 0.001" pos="0.118328 -0.304974 0.777199" quat="0.60005 0.233688 -0.531981 0.549842" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0587209 0.022997 0.001" pos="-0.266548 -0.382034 0.628902" quat="0.57418 -0.158197 0.354042 0.721072" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112778 0.0421689 0.001" pos="0.268093 -0.685376 0.74388" quat="0.626106 -0.205888 -0.0847536 -0.747274" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0959154 0.0375598 0.001" pos="0.306979 -0.481235 0.801161" quat="0.808504 -0.381651 0.129805 -0.428736" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0982676 0.0381994 0.001" pos="0.103327 -0.25197 0.649442" quat="0.619732 -0.152636 0.324931 0.697892" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0926771 0.0364296 0.001" pos="0.286279 -0.58081 0.703353" quat="0.814656 -0.391414 -0.102122 -0.415574" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.110742 0.0359671 0.001" pos="-0.31606 -0.454371 0.596326" quat="0.218139 -0.182192 0.088323 0.954683" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.102703 0.0449738 0.001" pos="0.158974 -0.413925 0.709494" quat="0.415304 -0.136999 -0.571272 0.694552" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0958782 0.0290272 0.001" pos="-0.282627 -0.790437 0.793633" quat="0.499684 0.110903 0.372429 -0.774153" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0565391 0.0186083 0.001" pos="0.222631 -0.599988 0.735953" quat="0.35543 -0.369329 0.0282561 -0.858177" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.124828 0.0453301 0.001" pos="0.0216221 -0.835438 0.882135" quat="0.734126 -0.216309 0.288301 -0.575459" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111438 0.0450307 0.001" pos="-0.364691 -0.47069 0.496943" quat="0.36647 -0.405779 0.181227 0.817435" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0687177 0.0287733 0.001" pos="0.222289 -0.403485 0.830397" quat="0.0507563 0.611412 -0.033723 0.788963" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0532391 0.0228937 0.001" pos="-0.284156 -0.467594 0.629667" quat="0.043152 0.153032 0.239263 -0.957848" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0837904 0.0353733 0.001" pos="0.0414449 -0.751822 0.860164" quat="0.688918 -0.256128 0.134645 -0.664576" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0424502 0.0172319 0.001" pos="0.1138 -0.319642 0.668516" quat="0.681715 -0.213102 -0.067249 0.696656" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0893274 0.0279303 0.001" pos="0.090591 -0.292546 0.720161" quat="0.799676 -0.130017 -0.0797215 0.58074" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0903295 0.0300299 0.001" pos="0.103673 -0.480875 0.738151" quat="0.851583 0.0380226 -0.283987 -0.438991" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0988273 0.037541 0.001" pos="0.233013 -0.2679 0.717974" quat="0.873972 -0.410218 0.110101 0.236162" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0876216 0.0306469 0.001" pos="0.230017 -0.315253 0.748578" quat="0.982623 0.183333 0.0137032 0.0255599" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0442524 0.0167644 0.001" pos="-0.310721 -0.681902 0.808965" quat="0.204874 0.316623 0.11281 -0.919266" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0982327 0.0400038 0.001" pos="0.133577 -0.603879 0.825641" quat="0.924324 -0.287186 0.0225446 0.250283" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0891658 0.0284246 0.001" pos="0.182443 -0.754732 0.671896" quat="0.385643 -0.224023 -0.125164 -0.886243" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.113567 0.05 0.001" pos="0.151827 -0.572299 0.877093" quat="0.808618 -0.459347 -0.160069 0.330931" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120016 0.0379999 0.001" pos="0.0482879 -0.212194 0.718081" quat="0.300942 -0.552874 -0.447861 0.634969" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0445443 0.0194011 0.001" pos="-0.274475 -0.609533 0.842733" quat="0.510575 -0.0755956 -0.282778 0.808477" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.041951 0.0166039 0.001" pos="-0.0808943 -0.304862 0.684072" quat="-0.135168 0.225393 0.596112 0.758668" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0970474 0.0398786 0.001" pos="-0.0844537 -0.232711 0.580313" quat="0.306578 -0.440437 -0.0270876 0.843381" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117185 0.0473796 0.001" pos="-0.279254 -0.806191 0.777895" quat="0.497847 0.199708 0.19826 -0.82034" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0760804 0.0287042 0.001" pos="-0.149373 -0.564725 0.882056" quat="0.823851 -0.225301 -0.425625 0.298919" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0895008 0.0279859 0.001" pos="0.0641868 -0.381566 0.864732" quat="0.361821 -0.554223 -0.0751293 -0.745841" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.088677 0.032085 0.001" pos="0.281084 -0.632989 0.696489" quat="0.828458 0.0407085 -0.450579 0.330118" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0657164 0.0271412 0.001" pos="-0.0853272 -0.371725 0.760913" quat="0.496233 -0.528867 -0.382301 -0.572625" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0606519 0.0255439 0.001" pos="0.288331 -0.544046 0.670886" quat="0.912922 -0.334221 -0.0228174 -0.233128" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0827061 0.0256277 0.001" pos="-0.203114 -0.37023 0.703053" quat="0.802298 -0.119484 -0.121583 0.572066" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.122517 0.0461292 0.001" pos="0.104034 -0.256988 0.73957" quat="0.670038 -0.341991 -0.313197 0.579654" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0456306 0.015 0.001" pos="-0.246863 -0.660441 0.899384" quat="0.49556 -0.24132 -0.0451041 -0.833157" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0739166 0.0297338 0.001" pos="0.0220105 -0.331641 0.698441" quat="0.499778 0.137447 -0.0555368 0.853373" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0851143 0.0367865 0.001" pos="-0.391876 -0.560974 0.564703" quat="0.0526634 -0.317463 -0.326414 0.888762" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.1137 0.0490183 0.001" pos="0.163283 -0.325902 0.857447" quat="0.341626 0.345974 -0.0704274 0.870996" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0523641 0.019022 0.001" pos="-0.00556999 -0.268297 0.659068" quat="0.858594 0.197761 0.337004 0.331866" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0866785 0.0339121 0.001" pos="-0.185638 -0.785752 0.910589" quat="0.801139 0.274891 -0.446641 -0.28831" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0705729 0.0225508 0.001" pos="0.072544 -0.469376 0.76428" quat="0.617028 -0.274888 -0.0944093 -0.7313" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0594328 0.0245706 0.001" pos="0.230805 -0.449573 0.595432" quat="0.709396 -0.028444 0.24225 0.661259" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0604034 0.0197481 0.001" pos="-0.20918 -0.385856 0.722974" quat="0.859601 0.106122 -0.302468 0.397916" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.119807 0.0491702 0.001" pos="0.0718061 -0.26696 0.684163" quat="0.736971 -0.128845 -0.0996123 0.656011" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0603926 0.0220182 0.001" pos="0.295124 -0.676716 0.56688" quat="0.976856 0.096531 0.171218 -0.0843744" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.118271 0.0431292 0.001" pos="0.0705418 -0.202198 0.715129" quat="0.24454 -0.464369 -0.57687 0.625925" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0519742 0.0177343 0.001" pos="0.204747 -0.709896 0.540217" quat="0.662647 0.135522 0.152409 -0.720628" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0606683 0.0193058 0.001" pos="0.0739668 -0.591441 0.910625" quat="0.753411 -0.194481 -0.373529 0.505" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.100351 0.0447512 0.001" pos="0.306357 -0.767957 0.561164" quat="0.870635 0.0545526 0.276675 -0.403076" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0550111 0.0173914 0.001" pos="-0.338362 -0.542895 0.582036" quat="0.198272 -0.227187 -0.241928 0.92225" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0614975 0.0195512 0.001" pos="-0.109771 -0.276147 0.682876" quat="0.249041 -0.0301585 0.110172 0.961733" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.060187 0.0247522 0.001" pos="0.309395 -0.61988 0.644713" quat="0.883256 0.0764426 0.175906 -0.42787" material="leaf"/>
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
    <body name="avocado" pos="0.0166765 -0.358773 0.606773" quat="0.999696 0.0244457 -0.00310657 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021671 0.021671 0.0238273" pos="0 0 -0.00758808" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149487 0.0149487 0.0214365" pos="0 0 0.00997885" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294154 -0.00155627 0.00186153 0.0507651" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00155627 0.00186153 0.0507651 -0.0062251 0.00744611 0.0721148" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0062251 0.00744611 0.0721148 -0.0140065 0.0167537 0.0934645" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0300744 0.0129026 0.64572" xyaxes="-0.988372 -0.152053 0 0.0222078 -0.144355 0.989277" fovy="69.4"/>
  </worldbody>
</mujoco>
