<mujoco model="hard-v2-185">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299537" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299537 -0.0915276 -0.53781 0.529653" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0915276 -0.53781 0.529653 -0.133099 -0.594366 0.684573" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.133099 -0.594366 0.684573 -0.195377 -0.607056 0.765381" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.133099 -0.594366 0.684573 -0.230886 -0.626265 0.765136" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.133099 -0.594366 0.684573 -0.17658 -0.656399 0.756514" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0915276 -0.53781 0.529653 -0.19489 -0.467812 0.657774" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.19489 -0.467812 0.657774 -0.290603 -0.425919 0.69974" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.19489 -0.467812 0.657774 -0.222416 -0.387611 0.753777" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.19489 -0.467812 0.657774 -0.279685 -0.487251 0.745427" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.299537 -0.00401161 -0.58486 0.46882" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.00401161 -0.58486 0.46882 -0.0613084 -0.71101 0.514258" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0613084 -0.71101 0.514258 -0.130538 -0.787001 0.527407" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0613084 -0.71101 0.514258 -0.0653603 -0.810899 0.565527" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.00401161 -0.58486 0.46882 -0.0116073 -0.713063 0.500511" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0116073 -0.713063 0.500511 -0.0675574 -0.796519 0.509239" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0116073 -0.713063 0.500511 -0.0117943 -0.795838 0.495794" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0116073 -0.713063 0.500511 0.0129697 -0.792308 0.495696" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.00401161 -0.58486 0.46882 -0.0586293 -0.601622 0.596495" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0586293 -0.601622 0.596495 -0.103571 -0.57296 0.668795" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0586293 -0.601622 0.596495 -0.0654321 -0.581946 0.692651" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.299537 0.127474 -0.557555 0.482937" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.127474 -0.557555 0.482937 0.268431 -0.62399 0.566416" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.268431 -0.62399 0.566416 0.338366 -0.72243 0.615958" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.268431 -0.62399 0.566416 0.386678 -0.621069 0.642342" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.268431 -0.62399 0.566416 0.349265 -0.620052 0.652727" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.127474 -0.557555 0.482937 0.26749 -0.61834 0.550871" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.26749 -0.61834 0.550871 0.377788 -0.615753 0.610201" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.26749 -0.61834 0.550871 0.3689 -0.588322 0.620006" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.26749 -0.61834 0.550871 0.374044 -0.609396 0.590684" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.299537 0.0188128 -0.466494 0.465918" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0188128 -0.466494 0.465918 -0.0257635 -0.46647 0.580639" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0257635 -0.46647 0.580639 -0.038936 -0.47983 0.671105" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0257635 -0.46647 0.580639 -0.0592736 -0.419118 0.650257" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0257635 -0.46647 0.580639 -0.0799772 -0.436427 0.630353" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0188128 -0.466494 0.465918 0.0563994 -0.396322 0.534142" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0563994 -0.396322 0.534142 0.0559145 -0.324204 0.557899" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0563994 -0.396322 0.534142 0.0513118 -0.319508 0.565608" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0188128 -0.466494 0.465918 -0.0285901 -0.431831 0.585032" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0285901 -0.431831 0.585032 -0.0307205 -0.409292 0.670258" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0285901 -0.431831 0.585032 -0.0126764 -0.383835 0.669878" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0285901 -0.431831 0.585032 -0.0753188 -0.428122 0.676432" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0139386 -0.387642 0.663149 -0.00790177 -0.388366 0.662427" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0468819 0.0167352 0.001" pos="-0.165685 -0.381474 0.76425" quat="0.946623 -0.154989 -0.25149 0.128978" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0844518 0.032805 0.001" pos="-0.274949 -0.549988 0.747996" quat="0.312066 0.0506547 0.418304 0.851511" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11587 0.0489498 0.001" pos="0.429572 -0.495873 0.618825" quat="0.834153 0.0450851 -0.00979131 0.5496" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0943436 0.0332742 0.001" pos="-0.118767 -0.807078 0.650954" quat="0.273003 -0.422035 -0.364908 -0.783708" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0776489 0.0246799 0.001" pos="0.313803 -0.654161 0.727543" quat="0.327893 -0.481949 -0.162798 -0.796058" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.119611 0.0415999 0.001" pos="-0.340274 -0.347487 0.606392" quat="0.508635 -0.163528 0.419922 0.733631" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0977807 0.0294162 0.001" pos="-0.000563379 -0.869238 0.513337" quat="0.811272 -0.226673 0.108301 -0.527946" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0883204 0.0267395 0.001" pos="0.386217 -0.642688 0.549906" quat="0.942498 0.222883 0.1989 -0.149866" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102184 0.0416095 0.001" pos="-0.329367 -0.406294 0.727241" quat="0.0437027 0.0249036 -0.127246 0.990595" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0859084 0.0339776 0.001" pos="-0.141679 -0.831045 0.513862" quat="0.338783 0.0111998 0.469412 -0.815324" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0894173 0.0335199 0.001" pos="0.438613 -0.70185 0.632632" quat="0.958702 -0.255377 -0.104727 0.0685885" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113895 0.0356925 0.001" pos="-0.154514 -0.43308 0.661793" quat="0.122264 0.140341 0.379816 0.906144" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.1192 0.0496619 0.001" pos="0.447374 -0.680882 0.524436" quat="0.905141 0.14575 0.255289 -0.30709" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0978662 0.0407222 0.001" pos="0.0623102 -0.303758 0.643354" quat="0.912163 -0.0122994 0.123552 0.390566" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0936798 0.0327022 0.001" pos="-0.0551353 -0.482042 0.695902" quat="0.836109 -0.0786015 -0.229244 0.492128" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0682905 0.0277713 0.001" pos="-0.267354 -0.560155 0.800305" quat="0.443709 0.290176 0.0764374 0.844439" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0506563 0.0185447 0.001" pos="0.0391837 -0.411272 0.699348" quat="0.929129 0.17792 -0.27454 -0.172313" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0415411 0.0170007 0.001" pos="0.101045 -0.30199 0.569249" quat="0.95836 -0.125644 -0.100379 0.235976" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0774314 0.0234921 0.001" pos="-0.115121 -0.431367 0.687947" quat="0.113382 0.270401 0.680952 0.671068" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0887647 0.0267529 0.001" pos="0.401363 -0.714596 0.665206" quat="0.747572 0.302633 -0.394198 -0.440632" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.104987 0.0414373 0.001" pos="0.0565411 -0.779072 0.413732" quat="0.876662 0.124928 0.3673 -0.284513" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0485703 0.017166 0.001" pos="0.331138 -0.585016 0.702578" quat="0.410298 0.434836 -0.114849 0.793336" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0417968 0.015 0.001" pos="0.41897 -0.611984 0.571269" quat="0.861571 -0.346744 0.329013 0.170921" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0655036 0.0242386 0.001" pos="0.380106 -0.515715 0.597629" quat="0.661089 -0.449305 -0.236645 0.552345" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.117619 0.0483664 0.001" pos="0.403606 -0.487952 0.601335" quat="0.819123 0.0746843 -0.0269169 0.568099" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0675441 0.0205214 0.001" pos="-0.0417534 -0.810562 0.42649" quat="0.17891 0.535062 -0.0794215 -0.821822" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116999 0.0380949 0.001" pos="-0.177205 -0.640714 0.731083" quat="0.238868 -0.13985 -0.0475284 -0.959753" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0810781 0.0332883 0.001" pos="-0.0209959 -0.474626 0.740599" quat="0.883994 0.0354397 -0.388103 -0.258213" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0487319 0.0157545 0.001" pos="-0.0373753 -0.327522 0.657033" quat="0.532714 0.165916 0.369694 0.742976" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0462477 0.015 0.001" pos="0.325429 -0.550335 0.630092" quat="0.666343 0.107436 -0.335182 0.657341" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.10584 0.033211 0.001" pos="0.351174 -0.508295 0.622288" quat="0.789715 0.203682 0.0941441 0.570965" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0722284 0.0293209 0.001" pos="0.425838 -0.573239 0.530528" quat="0.82029 0.352157 0.446536 0.0609612" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0570242 0.0252089 0.001" pos="0.292926 -0.575371 0.632748" quat="0.391871 0.613818 0.112684 0.675994" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0408076 0.015 0.001" pos="0.312441 -0.74024 0.570693" quat="0.66812 -0.0228829 0.437609 -0.601324" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0815614 0.0280243 0.001" pos="-0.289152 -0.339068 0.70955" quat="0.351776 -0.119618 0.178775 0.911035" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.074433 0.0297936 0.001" pos="0.346946 -0.530614 0.676884" quat="0.576968 0.326814 -0.219578 0.715602" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.099035 0.0375178 0.001" pos="0.428409 -0.517712 0.550157" quat="0.857285 -0.0585696 0.174429 0.480839" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101994 0.044566 0.001" pos="0.0849301 -0.851761 0.497714" quat="0.955522 -0.0160076 -0.00112741 -0.294482" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0977449 0.0374015 0.001" pos="0.1322 -0.251883 0.525666" quat="0.910883 0.170343 0.247382 0.282982" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0675946 0.0217911 0.001" pos="-0.0177772 -0.287174 0.562391" quat="0.226959 -0.0488309 -0.317601 0.919366" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0870935 0.0268953 0.001" pos="0.310359 -0.655246 0.736801" quat="0.53469 -0.224441 -0.586061 -0.56592" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0431288 0.015 0.001" pos="0.408315 -0.653425 0.574378" quat="0.884057 0.115031 0.1012 -0.441554" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0762483 0.0264315 0.001" pos="-0.109958 -0.34392 0.682466" quat="0.555411 -0.0413495 -0.120708 0.821729" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0751725 0.0300343 0.001" pos="-0.0681514 -0.848589 0.5339" quat="0.407985 -0.144807 -0.200837 -0.878774" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0897341 0.0352945 0.001" pos="-0.161975 -0.438462 0.654517" quat="0.0869661 -0.0362841 0.156679 -0.983144" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0689486 0.0225083 0.001" pos="-0.253914 -0.335133 0.700805" quat="0.2595 -0.46527 -0.451589 0.715717" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0512105 0.0180046 0.001" pos="0.406381 -0.604704 0.62296" quat="0.930498 -0.255915 0.192743 0.177572" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0767033 0.0300724 0.001" pos="-0.284046 -0.445721 0.77372" quat="0.314093 -0.513213 -0.370743 -0.707466" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.099028 0.0396076 0.001" pos="0.454647 -0.567227 0.547862" quat="0.900123 0.256461 0.352138 0.00243558" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0671 0.0224541 0.001" pos="0.0357507 -0.838303 0.534382" quat="0.748921 -0.478015 -0.0151155 -0.458684" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0893812 0.0351221 0.001" pos="-0.0830699 -0.850297 0.475922" quat="0.722091 0.295234 0.0554976 -0.623171" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0614772 0.0198815 0.001" pos="0.369888 -0.663253 0.586705" quat="0.836422 -0.435378 0.282824 -0.175654" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0870186 0.026426 0.001" pos="0.461373 -0.606201 0.576033" quat="0.916818 0.201054 0.34497 0.00422871" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0743636 0.0244827 0.001" pos="0.0433309 -0.794441 0.419191" quat="0.830501 -0.132233 0.53601 -0.0740006" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0797107 0.0336456 0.001" pos="-0.283705 -0.619665 0.691411" quat="0.037703 0.284867 0.089832 -0.953603" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.087487 0.0356744 0.001" pos="-0.354831 -0.476678 0.648343" quat="0.164919 0.266555 -0.211033 -0.925859" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0875202 0.0392091 0.001" pos="0.421456 -0.694829 0.579175" quat="0.875724 0.465804 0.121429 -0.0372597" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0798437 0.0339653 0.001" pos="-0.162865 -0.688799 0.782044" quat="0.749769 -0.140959 -0.153779 -0.627957" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.103548 0.0461268 0.001" pos="-0.127265 -0.462178 0.714257" quat="0.303342 -0.0280728 -0.539089 -0.785225" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0980003 0.0400255 0.001" pos="0.0302503 -0.803056 0.40219" quat="0.812427 0.160129 0.456911 -0.324891" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0650078 0.0216679 0.001" pos="-0.318893 -0.515659 0.684434" quat="0.253455 0.214078 0.122896 -0.935322" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0797888 0.0295132 0.001" pos="0.400284 -0.624574 0.573725" quat="0.750715 0.616236 0.173574 -0.16295" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.075938 0.027937 0.001" pos="0.440947 -0.689696 0.617545" quat="0.859789 0.243201 0.0318883 -0.447883" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.102614 0.0394702 0.001" pos="-0.0537964 -0.297653 0.654054" quat="0.596876 0.21023 0.273818 0.72427" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0925901 0.0416003 0.001" pos="0.454385 -0.589131 0.554681" quat="0.597464 -0.735057 0.205223 0.246196" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0531955 0.0168225 0.001" pos="-0.0242185 -0.802501 0.459452" quat="0.75284 0.200919 0.29342 -0.553866" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.120122 0.05 0.001" pos="0.0162682 -0.397806 0.77104" quat="0.913254 -0.0698096 -0.390445 0.0929907" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0806705 0.0261901 0.001" pos="0.39719 -0.721432 0.548094" quat="0.897629 -0.28463 0.33631 -0.0119308" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0654434 0.0229172 0.001" pos="0.416832 -0.717122 0.599047" quat="0.986721 0.118721 0.108969 0.020329" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0911764 0.0300382 0.001" pos="-0.0881164 -0.329057 0.638875" quat="0.475287 -0.00257828 -0.014531 0.879707" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0939287 0.0406626 0.001" pos="-0.150354 -0.450591 0.595739" quat="0.117311 0.0790053 0.252199 -0.957284" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0431592 0.0182466 0.001" pos="-0.314343 -0.494615 0.701666" quat="0.198174 0.183135 0.42666 -0.863221" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0780425 0.0278885 0.001" pos="-0.202836 -0.69278 0.742624" quat="0.595603 0.0859523 -0.121628 -0.789352" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0452523 0.0173113 0.001" pos="-0.121922 -0.562103 0.699401" quat="0.115445 0.133784 0.4984 0.848747" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.107875 0.0342136 0.001" pos="0.28738 -0.820751 0.575992" quat="0.386015 0.421437 -0.414472 -0.708235" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.123442 0.05 0.001" pos="0.422111 -0.727649 0.561874" quat="0.814544 0.335836 -0.0560969 -0.469665" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110013 0.0416476 0.001" pos="0.413701 -0.524987 0.614179" quat="0.896924 0.0170607 0.123954 0.424112" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0583149 0.0217756 0.001" pos="-0.133331 -0.626641 0.790407" quat="0.852649 0.136214 -0.489726 -0.12085" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0691561 0.0305844 0.001" pos="-0.147017 -0.634831 0.823416" quat="0.861073 0.0590402 -0.475912 -0.169043" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101211 0.0325596 0.001" pos="-0.0477958 -0.272292 0.565265" quat="0.219025 0.0762354 0.187535 0.954488" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0947006 0.034967 0.001" pos="-0.279001 -0.473163 0.775615" quat="0.170072 -0.38561 0.128115 -0.897757" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0754364 0.0316369 0.001" pos="-0.147374 -0.608002 0.83991" quat="0.864309 0.0415858 -0.501039 0.0141362" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0824426 0.0261477 0.001" pos="-0.267274 -0.427644 0.818992" quat="0.576865 0.46144 -0.163539 0.653877" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0635726 0.0239995 0.001" pos="0.0280793 -0.799957 0.539531" quat="0.79979 -0.336684 -0.12262 -0.481606" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0827373 0.026186 0.001" pos="0.0205459 -0.865537 0.556199" quat="0.809438 0.101265 -0.430143 -0.386694" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0918093 0.0309187 0.001" pos="0.444009 -0.640226 0.516101" quat="0.908752 0.0411397 0.37624 -0.175844" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0786658 0.0339526 0.001" pos="0.291297 -0.793137 0.592628" quat="0.505782 0.210466 -0.166852 -0.819786" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0534639 0.0199757 0.001" pos="-0.110509 -0.458569 0.653257" quat="0.231646 -0.116865 -0.136998 -0.955989" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0492238 0.0200542 0.001" pos="-0.0220589 -0.474939 0.661384" quat="0.746945 0.036866 -0.370996 -0.550523" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.123018 0.05 0.001" pos="0.385033 -0.662514 0.729661" quat="0.766434 -0.035919 -0.528182 -0.363748" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0990618 0.030531 0.001" pos="0.347836 -0.486111 0.637193" quat="0.664559 0.261571 0.0562036 0.697698" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.088691 0.0296478 0.001" pos="-0.290303 -0.326862 0.730389" quat="0.690682 0.156215 -0.0547592 0.703958" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0594362 0.0204767 0.001" pos="-0.153759 -0.559493 0.617652" quat="0.157323 -0.185919 -0.0212991 0.969655" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0803282 0.0270555 0.001" pos="0.366303 -0.668442 0.650263" quat="0.749415 0.347729 -0.505592 -0.248672" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0804573 0.0358455 0.001" pos="0.427064 -0.562765 0.527605" quat="0.833144 -0.307839 0.248848 0.38624" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0758309 0.0273944 0.001" pos="-0.191733 -0.536437 0.76274" quat="0.585344 -0.0202583 -0.523174 0.619073" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0850288 0.0274508 0.001" pos="0.450148 -0.633059 0.543341" quat="0.914952 0.156714 0.339125 -0.152633" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0413064 0.0175946 0.001" pos="0.368422 -0.656482 0.563073" quat="0.691258 0.559032 -0.172298 -0.424216" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114949 0.0402756 0.001" pos="-0.186479 -0.820039 0.415857" quat="-0.0202829 0.527691 -0.283905 -0.800331" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.099267 0.0422526 0.001" pos="0.348933 -0.791211 0.530189" quat="0.735495 0.192299 0.334063 -0.557198" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0529628 0.0220322 0.001" pos="0.0123483 -0.427075 0.715954" quat="0.812944 -0.152409 -0.331951 -0.453544" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0505162 0.0202975 0.001" pos="0.333084 -0.713509 0.544946" quat="0.834258 0.0465549 0.427893 -0.344608" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0712362 0.0246951 0.001" pos="0.405856 -0.675526 0.631815" quat="0.799197 -0.263531 -0.137194 -0.522507" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.08493 0.0285459 0.001" pos="-0.0269802 -0.381745 0.682178" quat="0.816839 0.106809 -0.357023 0.440342" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.101039 0.0428288 0.001" pos="-0.121862 -0.480597 0.695675" quat="0.443879 0.244582 0.393327 0.767101" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0876166 0.0335681 0.001" pos="-0.228181 -0.484753 0.825689" quat="0.811025 -0.138279 -0.559336 -0.101297" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.102478 0.0409978 0.001" pos="-0.214891 -0.303008 0.678774" quat="0.667469 0.231005 0.483878 0.516705" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0584155 0.0187643 0.001" pos="0.399866 -0.712992 0.585055" quat="0.915986 -0.359319 0.167987 0.0603248" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0839278 0.025647 0.001" pos="-0.152691 -0.791531 0.54651" quat="0.011088 -0.197796 0.0474218 -0.979033" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0889755 0.0373134 0.001" pos="0.0131949 -0.440108 0.710278" quat="0.786535 -0.416983 -0.390375 -0.234723" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.130611 -0.338423 0.3" quat="0.940611 0 0 -0.339488" material="board"/>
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
    <body name="avocado" pos="-0.0206109 -0.378423 0.541738" quat="0.99973 0.0167297 0.0161486 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0177824 0.0177824 0.0294025" pos="0 0 -0.00134067" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167866 0.0167866 0.0289801" pos="0 0 0.00176307" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0287431 0.00097781 -0.000654912 0.0595957" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00097781 -0.000654912 0.0595957 0.00391124 -0.00261965 0.0904483" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00391124 -0.00261965 0.0904483 0.00880029 -0.0058942 0.121301" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0711197 -0.0213748 0.504221" xyaxes="-0.984193 -0.177097 0 -0.0176217 0.0979305 0.995037" fovy="69.4"/>
  </worldbody>
</mujoco>
