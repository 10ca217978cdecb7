<mujoco model="hard-v2-104">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306699" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306699 0.00177019 -0.641958 0.488945" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00177019 -0.641958 0.488945 -0.0729074 -0.735973 0.577001" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0729074 -0.735973 0.577001 -0.16149 -0.771653 0.630618" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0729074 -0.735973 0.577001 -0.0714398 -0.815111 0.624019" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0729074 -0.735973 0.577001 -0.129161 -0.776856 0.671612" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00177019 -0.641958 0.488945 0.0150515 -0.691045 0.649632" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0150515 -0.691045 0.649632 -0.0357303 -0.74594 0.749231" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0150515 -0.691045 0.649632 0.0267289 -0.757956 0.725595" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0150515 -0.691045 0.649632 0.0510418 -0.686483 0.757096" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.00177019 -0.641958 0.488945 0.0580524 -0.759642 0.564255" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0580524 -0.759642 0.564255 0.0722768 -0.817293 0.647224" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0580524 -0.759642 0.564255 0.0743417 -0.806021 0.654677" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.306699 0.0753122 -0.538414 0.494995" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0753122 -0.538414 0.494995 0.17736 -0.49199 0.607122" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.17736 -0.49199 0.607122 0.266359 -0.451922 0.637235" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.17736 -0.49199 0.607122 0.274111 -0.489399 0.655448" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.17736 -0.49199 0.607122 0.20128 -0.457786 0.712698" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0753122 -0.538414 0.494995 0.168881 -0.479317 0.612666" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.168881 -0.479317 0.612666 0.254268 -0.394297 0.654109" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.168881 -0.479317 0.612666 0.248799 -0.452428 0.665276" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.306699 0.0324499 -0.427633 0.457682" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0324499 -0.427633 0.457682 0.104419 -0.341874 0.514914" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.104419 -0.341874 0.514914 0.114891 -0.269483 0.528638" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.104419 -0.341874 0.514914 0.177006 -0.287482 0.517354" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.104419 -0.341874 0.514914 0.121897 -0.270517 0.545506" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0324499 -0.427633 0.457682 0.0216189 -0.316614 0.532114" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0216189 -0.316614 0.532114 0.0442023 -0.265184 0.547855" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0216189 -0.316614 0.532114 0.0368801 -0.265124 0.551396" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0216189 -0.316614 0.532114 0.0227307 -0.269439 0.59966" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0324499 -0.427633 0.457682 0.0913078 -0.352562 0.528058" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0913078 -0.352562 0.528058 0.12347 -0.277826 0.548793" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0913078 -0.352562 0.528058 0.130615 -0.327533 0.608595" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0913078 -0.352562 0.528058 0.148409 -0.281068 0.552484" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.306699 -0.0583397 -0.506765 0.515239" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0583397 -0.506765 0.515239 -0.0871017 -0.562595 0.671284" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.0871017 -0.562595 0.671284 -0.121526 -0.618753 0.75981" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0871017 -0.562595 0.671284 -0.0703166 -0.542773 0.785167" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.0583397 -0.506765 0.515239 -0.109141 -0.550816 0.643258" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.109141 -0.550816 0.643258 -0.182644 -0.583265 0.710226" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.109141 -0.550816 0.643258 -0.100227 -0.577173 0.755145" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.109141 -0.550816 0.643258 -0.177144 -0.602492 0.715258" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0798089 -0.553983 0.720764 -0.00753265 -0.420606 0.686897" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.123577 0.05 0.001" pos="0.266401 -0.347547 0.58948" quat="0.90615 0.410877 0.0331593 -0.0947267" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.046037 0.015 0.001" pos="0.123406 -0.77314 0.651793" quat="0.949849 0.188025 -0.142837 0.205014" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.101586 0.0450855 0.001" pos="0.153005 -0.247484 0.441935" quat="0.822697 -0.0700293 0.403538 0.394236" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.062136 0.0207895 0.001" pos="0.183529 -0.373467 0.579731" quat="0.836327 -0.491398 0.110906 -0.216298" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0956332 0.040133 0.001" pos="0.0781797 -0.206007 0.446227" quat="0.432055 -0.384648 0.14591 0.802549" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0474275 0.0205238 0.001" pos="0.0193638 -0.828967 0.673334" quat="0.223345 -0.0989084 -0.254706 -0.93566" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0573153 0.0174519 0.001" pos="0.257826 -0.466717 0.692808" quat="0.825559 -0.0167507 -0.564052 -0.00402657" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.064695 0.0209323 0.001" pos="-0.188786 -0.654796 0.736826" quat="0.276675 0.0383138 0.400344 -0.872759" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104521 0.0459748 0.001" pos="0.165313 -0.654486 0.745687" quat="0.870327 -0.471536 -0.0268488 0.139512" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0504731 0.0219836 0.001" pos="0.0683296 -0.223837 0.588349" quat="0.919109 -0.0588623 0.0694255 0.383345" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0671576 0.0211809 0.001" pos="-0.0861663 -0.462624 0.793814" quat="0.546667 0.323568 0.319818 0.702976" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0899455 0.0328988 0.001" pos="0.0799978 -0.395365 0.659842" quat="0.462531 -0.32626 -0.245326 -0.787042" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.12182 0.0391519 0.001" pos="-0.128742 -0.596505 0.826084" quat="0.632096 -0.491823 -0.411201 -0.435291" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.10496 0.043526 0.001" pos="0.278894 -0.42969 0.751814" quat="0.384292 0.65046 -0.00236058 0.655145" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0460057 0.0152735 0.001" pos="-0.150424 -0.824796 0.614805" quat="0.665439 0.00767794 0.0517149 -0.744619" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0541061 0.0229071 0.001" pos="-0.146065 -0.626417 0.753435" quat="0.36183 0.208463 -0.578571 -0.700627" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0926761 0.0315348 0.001" pos="-0.111396 -0.446733 0.780024" quat="0.456527 0.338686 0.385331 0.726908" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.100473 0.0315104 0.001" pos="0.279446 -0.345162 0.600218" quat="0.726611 0.213088 0.370555 0.537883" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.111972 0.0463621 0.001" pos="0.0843133 -0.237323 0.661404" quat="0.72986 0.366048 -0.425016 0.390735" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0820282 0.0302164 0.001" pos="0.327369 -0.457127 0.585877" quat="0.853934 0.332996 0.397705 0.0417218" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0777059 0.0296828 0.001" pos="-0.13774 -0.79564 0.668137" quat="0.0352206 -0.380149 0.111974 -0.917447" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0413755 0.015 0.001" pos="0.000496896 -0.226351 0.535755" quat="0.405611 -0.136915 0.0184656 0.903545" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0626842 0.0244336 0.001" pos="0.0375767 -0.613389 0.776918" quat="0.632634 0.139441 -0.0642515 0.75908" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0951914 0.0411176 0.001" pos="-0.0265351 -0.194766 0.521096" quat="0.406548 -0.219585 -0.223923 0.858114" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0948386 0.0315031 0.001" pos="0.100071 -0.253749 0.623067" quat="0.536117 0.376253 -0.208484 0.726324" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0505644 0.0193314 0.001" pos="-0.103037 -0.596797 0.705184" quat="0.470355 -0.664891 0.0403815 -0.578839" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0960473 0.0323739 0.001" pos="0.200415 -0.23946 0.420002" quat="0.672629 -0.391117 0.347319 0.523419" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0629667 0.0274059 0.001" pos="-0.0403998 -0.788357 0.716161" quat="0.283175 -0.0571724 0.0856474 -0.953524" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0910786 0.0348261 0.001" pos="-0.0140889 -0.180822 0.520691" quat="0.43247 -0.195486 -0.0992676 0.874586" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0660923 0.0265287 0.001" pos="0.237634 -0.520629 0.747734" quat="0.771025 -0.36325 -0.0478065 -0.520851" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0649016 0.0233169 0.001" pos="0.263312 -0.519213 0.717796" quat="0.545965 -0.523231 -0.271697 -0.595258" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0564033 0.0204305 0.001" pos="-0.0918199 -0.512294 0.777473" quat="0.724702 0.200307 -0.149914 0.642035" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0444878 0.0152623 0.001" pos="0.28211 -0.437906 0.638018" quat="0.761299 -0.393108 -0.168669 0.487279" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.122864 0.05 0.001" pos="-0.165969 -0.628547 0.818858" quat="0.344603 -0.226648 -0.0938965 -0.906125" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.102073 0.0346627 0.001" pos="0.0361388 -0.194342 0.530429" quat="0.351549 -0.116086 -0.136777 0.91882" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0832473 0.0304875 0.001" pos="0.317608 -0.522552 0.66593" quat="0.91853 0.0805375 -0.0374067 -0.385249" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0648803 0.0204407 0.001" pos="0.269047 -0.374901 0.658243" quat="0.717633 0.0427523 -0.142712 0.680301" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0458284 0.0193647 0.001" pos="0.065424 -0.754477 0.678594" quat="0.479545 0.477107 -0.0357213 0.735615" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0424314 0.0159456 0.001" pos="-0.149308 -0.619494 0.645482" quat="0.60072 0.071756 0.257992 -0.753277" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.115485 0.0471721 0.001" pos="-0.190048 -0.663579 0.664863" quat="0.363678 0.304222 0.0954739 0.875255" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0604826 0.0182942 0.001" pos="-0.199061 -0.641867 0.6715" quat="0.5242 0.182748 0.055649 -0.829892" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0758003 0.0232209 0.001" pos="0.0585757 -0.265935 0.479524" quat="0.408355 -0.259114 -0.0194642 0.875058" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.108953 0.0456962 0.001" pos="0.100005 -0.212613 0.597254" quat="0.638926 0.111328 0.0623793 0.75861" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0570145 0.0227047 0.001" pos="0.276971 -0.515936 0.614751" quat="0.935746 0.152112 -0.00243583 -0.318174" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0417658 0.0184535 0.001" pos="-0.0762183 -0.647599 0.750167" quat="0.911213 -0.0414345 -0.0777137 -0.402411" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0751076 0.0324806 0.001" pos="0.0718232 -0.746286 0.691928" quat="0.711097 0.14272 -0.484894 0.488723" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.054605 0.023741 0.001" pos="-0.140093 -0.575695 0.811251" quat="0.548671 0.256097 -0.336952 0.720998" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.10597 0.0324817 0.001" pos="0.272846 -0.414465 0.736978" quat="0.739032 0.194266 -0.37902 0.521955" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0660962 0.0240163 0.001" pos="0.234331 -0.379447 0.678768" quat="0.667935 -0.229875 -0.410022 0.576977" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0452681 0.0179339 0.001" pos="0.251485 -0.47726 0.675006" quat="0.922079 0.382057 -0.0543434 -0.0291354" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0943766 0.0366479 0.001" pos="-0.0392646 -0.201293 0.547972" quat="0.451477 -0.121625 0.0124846 0.883866" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0664771 0.0199512 0.001" pos="-0.249188 -0.557919 0.675083" quat="0.0782601 -0.224579 -0.301931 0.923189" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0545801 0.0201669 0.001" pos="-0.0204174 -0.808186 0.71582" quat="0.18243 0.35767 -0.721342 -0.564319" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0948927 0.0390125 0.001" pos="-0.279558 -0.545983 0.674252" quat="0.165879 -0.177578 -0.050331 0.968719" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0553577 0.0186018 0.001" pos="0.281124 -0.475438 0.586292" quat="0.90167 -0.187607 0.340308 0.1897" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0934056 0.0304964 0.001" pos="0.224622 -0.257055 0.540202" quat="0.952459 0.281947 0.0346247 0.110131" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.109349 0.0465054 0.001" pos="0.226612 -0.381336 0.75299" quat="0.673503 0.265276 -0.500861 0.474511" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0978758 0.0306611 0.001" pos="0.353472 -0.522322 0.651239" quat="0.900102 -0.275134 0.0338198 -0.336117" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0565647 0.021315 0.001" pos="0.144694 -0.502663 0.714706" quat="0.278294 -0.305604 -0.10717 -0.904253" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0918506 0.0360952 0.001" pos="-0.103117 -0.858123 0.537364" quat="0.504349 0.316974 0.108714 -0.795827" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0430955 0.0166156 0.001" pos="-0.0891178 -0.807626 0.695028" quat="0.784886 -0.436581 -0.0999894 -0.428198" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0638909 0.0215178 0.001" pos="0.305148 -0.427123 0.69265" quat="0.934085 -0.138538 -0.269467 -0.188892" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109217 0.0362474 0.001" pos="0.0619076 -0.920003 0.585524" quat="0.642611 -0.243975 0.468274 -0.555199" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0464457 0.0164077 0.001" pos="0.282099 -0.534183 0.691508" quat="0.740412 -0.270981 -0.225001 -0.572481" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108335 0.0474009 0.001" pos="-0.0476915 -0.685339 0.741895" quat="0.680117 0.504437 -0.314 -0.429405" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0834084 0.0341603 0.001" pos="0.289563 -0.545933 0.580836" quat="0.831919 0.364904 0.133833 -0.396037" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.112945 0.042449 0.001" pos="0.24115 -0.298225 0.6324" quat="0.91213 0.222277 -0.342515 0.0359898" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120741 0.05 0.001" pos="-0.26322 -0.636669 0.623402" quat="-0.00280522 0.341338 -0.523114 -0.780918" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0600493 0.0262834 0.001" pos="0.108985 -0.258381 0.49599" quat="0.454151 -0.481123 -0.14033 0.736597" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121276 0.0419068 0.001" pos="-0.136942 -0.667302 0.795528" quat="0.245914 0.26111 0.260896 0.896259" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.074549 0.0294886 0.001" pos="-0.233138 -0.542172 0.696945" quat="0.236181 -0.0904363 -0.448496 0.857258" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.114173 0.0499073 0.001" pos="0.0294941 -0.210266 0.661222" quat="0.62194 0.249475 -0.487882 0.559395" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100695 0.0380672 0.001" pos="0.139769 -0.778489 0.739226" quat="0.989387 0.0981737 -0.0677737 -0.0829636" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0775027 0.0308754 0.001" pos="0.197013 -0.273726 0.577334" quat="0.869862 0.344578 0.252937 0.24623" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.112814 0.0374064 0.001" pos="0.350289 -0.581366 0.609891" quat="0.841318 0.300312 0.0524978 -0.446365" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0720613 0.0244423 0.001" pos="-0.103135 -0.736864 0.744433" quat="0.777182 0.213214 -0.425055 0.412135" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.083089 0.03105 0.001" pos="0.288905 -0.454652 0.56704" quat="0.868437 -0.288421 0.268247 0.301121" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0600678 0.0196577 0.001" pos="0.0614029 -0.223512 0.50293" quat="0.322444 -0.199404 -0.0406619 0.924454" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0554813 0.0191101 0.001" pos="0.107034 -0.267367 0.606262" quat="0.356987 0.541446 -0.238861 0.722732" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0661945 0.0271427 0.001" pos="0.00813788 -0.548357 0.77874" quat="0.976159 -0.209593 -0.0483708 -0.0290501" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0759573 0.0286403 0.001" pos="-0.196456 -0.811567 0.562103" quat="0.453397 0.0953016 0.562393 -0.684882" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.112821 0.0365982 0.001" pos="0.273109 -0.353527 0.69513" quat="0.873092 0.136702 0.148216 0.443909" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0983404 0.0372739 0.001" pos="0.141298 -0.263491 0.646521" quat="0.336096 0.671231 -0.03776 0.659593" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0990717 0.0435745 0.001" pos="-0.193887 -0.632231 0.719699" quat="0.327926 -0.0366271 -0.165321 -0.929404" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.116367 0.0448402 0.001" pos="0.239003 -0.321212 0.417615" quat="0.900075 -0.111593 0.420803 -0.0183478" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0539861 0.0170461 0.001" pos="0.117585 -0.702643 0.751432" quat="0.957932 -0.259679 0.062654 -0.104915" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0565635 0.0186605 0.001" pos="0.0579583 -0.810191 0.691014" quat="0.827233 0.198878 0.124742 -0.510463" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0871811 0.0266965 0.001" pos="0.239656 -0.296624 0.437151" quat="0.84761 0.296848 0.395961 -0.191449" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0472254 0.0189263 0.001" pos="0.0758254 -0.234336 0.533736" quat="0.37314 0.0552086 0.323314 0.867863" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.057866 0.0260288 0.001" pos="0.102009 -0.264661 0.533873" quat="0.845132 0.515678 0.128153 0.0583497" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.040669 0.0150457 0.001" pos="0.106076 -0.354469 0.650682" quat="0.322337 -0.419161 -0.0731003 -0.845612" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0596981 0.0193794 0.001" pos="-0.121527 -0.491393 0.802981" quat="0.349125 0.187956 0.146372 0.906289" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0423851 0.0177138 0.001" pos="0.288137 -0.473348 0.632927" quat="0.952409 -0.053109 0.258076 -0.153276" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0827951 0.0327991 0.001" pos="-0.166032 -0.754909 0.723032" quat="0.384138 0.545542 -0.334892 0.665334" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.11443 0.0473507 0.001" pos="0.185236 -0.227062 0.408636" quat="0.730618 -0.195978 0.444205 0.480074" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0913262 0.0355651 0.001" pos="0.299833 -0.566252 0.724276" quat="0.751234 -0.23792 -0.253095 -0.561235" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0491323 0.0204577 0.001" pos="-0.0382012 -0.737335 0.681525" quat="0.208554 -0.129837 0.165568 -0.95511" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110637 0.0352212 0.001" pos="-0.205612 -0.843788 0.604743" quat="0.369671 0.0978871 0.259844 -0.886703" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0989276 0.0311968 0.001" pos="0.0772056 -0.834144 0.664031" quat="0.855394 0.0148942 0.228746 -0.464493" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0812905 0.0291619 0.001" pos="0.291216 -0.476468 0.697214" quat="0.982255 0.17339 -0.0520841 -0.0489691" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.099427 0.0402961 0.001" pos="-0.144917 -0.614395 0.827296" quat="0.418383 -0.0834122 -0.40847 -0.806939" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0626306 0.0202767 0.001" pos="0.274261 -0.464647 0.701297" quat="0.829934 0.066993 -0.553341 0.0231472" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.072592 0.0226797 0.001" pos="0.160141 -0.217802 0.544478" quat="0.690703 0.169556 -0.0571389 0.700654" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0693763 0.0216186 0.001" pos="0.0539345 -0.231118 0.558615" quat="0.330844 0.0616522 -0.146059 0.930273" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0754053 0.0228534 0.001" pos="-0.111494 -0.865384 0.676481" quat="0.67664 0.37399 -0.336847 -0.537424" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.05584 0.0249848 0.001" pos="0.157827 -0.249101 0.493509" quat="0.731868 -0.276773 0.346295 0.517538" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0548502 0.0212489 0.001" pos="0.0162072 -0.796264 0.689537" quat="0.0870702 0.285981 -0.0995221 0.949067" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0421294 0.016313 0.001" pos="-0.0561882 -0.613444 0.756778" quat="0.934482 -0.111032 0.0227557 -0.337488" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.109826 0.0358432 0.001" pos="0.107008 -0.193929 0.457845" quat="0.516796 -0.408636 0.117365 0.743077" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.111104 0.0390458 0.001" pos="0.0398336 -0.317024 0.693756" quat="-0.172127 0.34155 0.518892 0.764504" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0731865 0.0321205 0.001" pos="0.190047 -0.243107 0.498547" quat="0.956438 -0.13206 0.139685 0.219715" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0788111 0.0297478 0.001" pos="-0.0649183 -0.628406 0.820442" quat="0.724239 -0.0866756 -0.212344 -0.650288" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0519489 0.0162168 0.001" pos="0.139764 -0.283561 0.486003" quat="0.774841 -0.227251 0.391906 0.440894" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0639744 0.0274581 0.001" pos="0.0312162 -0.767309 0.706117" quat="0.35025 0.330555 -0.204398 0.852221" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.112584 -0.331615 0.3" quat="0.932535 0 0 -0.361079" material="board"/>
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
    <body name="avocado" pos="-0.00258388 -0.371615 0.575858" quat="0.992118 0.125036 0.00824985 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.019291 0.019291 0.0196396" pos="0 0 -0.00516548" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141319 0.0141319 0.0180121" pos="0 0 0.00679295" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022805 -0.000762982 -0.00221341 0.0550785" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000762982 -0.00221341 0.0550785 -0.00305193 -0.00885364 0.0873519" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00305193 -0.00885364 0.0873519 -0.00686684 -0.0199207 0.119625" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00656926 -0.100629 0.537445" xyaxes="-0.999885 -0.015168 0 -0.00304969 0.201038 0.979579" fovy="69.4"/>
  </worldbody>
</mujoco>
