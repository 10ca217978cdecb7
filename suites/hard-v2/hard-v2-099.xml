<mujoco model="hard-v2-099">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287482" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287482 0.112601 -0.576359 0.453834" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.112601 -0.576359 0.453834 0.167034 -0.58343 0.600687" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.167034 -0.58343 0.600687 0.18956 -0.536716 0.688841" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.167034 -0.58343 0.600687 0.244863 -0.614195 0.692058" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.112601 -0.576359 0.453834 0.171599 -0.668039 0.576974" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.171599 -0.668039 0.576974 0.254619 -0.721813 0.640516" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.171599 -0.668039 0.576974 0.233108 -0.678392 0.671867" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.171599 -0.668039 0.576974 0.248719 -0.691241 0.680995" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.112601 -0.576359 0.453834 0.186633 -0.692791 0.54439" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.186633 -0.692791 0.54439 0.208369 -0.744483 0.658169" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.186633 -0.692791 0.54439 0.300457 -0.737082 0.584458" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.287482 -0.0177738 -0.422018 0.560596" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0177738 -0.422018 0.560596 -0.0435098 -0.403621 0.730392" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0435098 -0.403621 0.730392 -0.0613886 -0.413671 0.838022" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0435098 -0.403621 0.730392 -0.0989605 -0.393741 0.830516" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0177738 -0.422018 0.560596 -0.0846202 -0.403515 0.766168" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0846202 -0.403515 0.766168 -0.132449 -0.405695 0.847195" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0846202 -0.403515 0.766168 -0.153795 -0.437248 0.877396" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0177738 -0.422018 0.560596 -0.0944478 -0.323051 0.692868" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.287482 -0.112731 -0.632839 0.511626" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.112731 -0.632839 0.511626 -0.26344 -0.646519 0.607169" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.26344 -0.646519 0.607169 -0.324413 -0.616794 0.699089" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.26344 -0.646519 0.607169 -0.344588 -0.697282 0.702298" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.112731 -0.632839 0.511626 -0.287644 -0.704333 0.577866" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.287644 -0.704333 0.577866 -0.382348 -0.741196 0.670899" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.287644 -0.704333 0.577866 -0.397685 -0.713844 0.673465" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="-0.0390585 -0.406803 0.701024 -0.0353241 -0.342066 0.694576" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.077374 0.0310026 0.001" pos="-0.108657 -0.404124 0.720776" quat="0.358571 -0.414605 -0.0455678 -0.835136" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0930758 0.0384208 0.001" pos="-0.136131 -0.30293 0.864287" quat="0.659922 0.0770208 -0.140791 0.733995" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.082899 0.0273539 0.001" pos="-0.159275 -0.317613 0.81823" quat="0.423277 -0.113103 -0.0907309 0.894322" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0605465 0.0263928 0.001" pos="-0.0426061 -0.286389 0.733802" quat="0.917942 -0.0222264 -0.301362 0.257039" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.104921 0.0375869 0.001" pos="-0.438985 -0.68433 0.561207" quat="0.0864489 -0.272326 -0.0703575 0.955728" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0547869 0.024241 0.001" pos="-0.435361 -0.708751 0.617709" quat="0.0925169 -0.26409 0.237363 0.930245" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.116082 0.0429601 0.001" pos="0.316156 -0.510118 0.676898" quat="0.912213 -0.39339 -0.0161099 0.113365" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0752143 0.0258605 0.001" pos="0.320158 -0.704538 0.653559" quat="0.852834 -0.000386072 -0.497903 0.157372" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0864184 0.0320898 0.001" pos="0.299475 -0.765126 0.628066" quat="0.925155 0.342778 -0.0357498 -0.1591" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0967994 0.0403242 0.001" pos="0.329098 -0.833016 0.534704" quat="0.774416 -0.168447 0.389415 -0.46932" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.116978 0.05 0.001" pos="0.126899 -0.834466 0.616511" quat="0.467006 -0.0700746 0.114256 -0.874037" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0601348 0.0252927 0.001" pos="0.27102 -0.554602 0.650345" quat="0.93807 -0.104817 -0.0124028 0.329977" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.086936 0.037925 0.001" pos="-0.415626 -0.661153 0.722297" quat="0.523261 0.229063 -0.148097 0.807338" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0520771 0.0169362 0.001" pos="-0.116065 -0.383473 0.809249" quat="0.195435 0.0881532 0.103988 0.971196" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.072316 0.0261904 0.001" pos="0.206946 -0.830474 0.643082" quat="0.635859 0.295861 -0.184508 -0.688554" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0426077 0.015 0.001" pos="-0.438504 -0.724425 0.636949" quat="-0.00802265 0.297874 -0.348735 -0.888589" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0938902 0.0329069 0.001" pos="0.332324 -0.824699 0.5282" quat="0.667999 0.447329 -0.011461 -0.594594" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0873398 0.0355887 0.001" pos="-0.1179 -0.489961 0.831065" quat="0.580425 -0.0683388 -0.115076 -0.80324" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0772416 0.0293811 0.001" pos="-0.260497 -0.580991 0.746559" quat="0.856688 -0.238288 -0.436552 0.136846" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.123049 0.038527 0.001" pos="0.264409 -0.829183 0.565122" quat="0.775536 -0.0939081 0.341542 -0.522564" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0573767 0.0253546 0.001" pos="-0.367494 -0.807448 0.689777" quat="0.757094 0.039829 -0.240279 -0.606208" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0408142 0.015 0.001" pos="-0.119817 -0.43374 0.920134" quat="0.847787 -0.265662 -0.445339 -0.111152" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0974604 0.0356632 0.001" pos="0.292427 -0.731997 0.592479" quat="0.933278 -0.178836 0.194596 -0.243192" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0411282 0.0165202 0.001" pos="-0.378011 -0.733952 0.676058" quat="0.416083 0.170687 0.205193 -0.869274" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0736427 0.0284449 0.001" pos="-0.127929 -0.359902 0.828794" quat="0.264976 0.178197 0.287784 0.902892" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123634 0.0431353 0.001" pos="-0.305996 -0.481317 0.714176" quat="0.724294 -0.185848 -0.248291 0.615801" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0858856 0.0293508 0.001" pos="0.165601 -0.829452 0.635222" quat="0.539291 0.114512 -0.118909 -0.82578" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0803825 0.0242655 0.001" pos="-0.4072 -0.584872 0.664088" quat="0.180738 -0.182649 0.0393444 0.965622" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.061454 0.0234009 0.001" pos="0.328843 -0.697756 0.633965" quat="0.875734 -0.077703 -0.424088 0.21726" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.11602 0.0473984 0.001" pos="0.0998161 -0.810984 0.689155" quat="0.268934 -0.11581 -0.0281115 -0.955758" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0434717 0.0163171 0.001" pos="-0.416386 -0.696843 0.668268" quat="0.383272 0.0677248 0.0736867 0.918197" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.117897 0.0494543 0.001" pos="0.180182 -0.67681 0.79139" quat="0.0952486 0.496255 -0.0637669 0.860577" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0691207 0.0246543 0.001" pos="0.25682 -0.711722 0.577358" quat="0.952933 0.0665734 0.131314 -0.265034" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0448724 0.0167018 0.001" pos="-0.318681 -0.742546 0.731704" quat="0.814262 0.230921 -0.40099 -0.350513" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101316 0.0348943 0.001" pos="-0.361669 -0.847713 0.712802" quat="0.732819 -0.227754 -0.0470631 -0.639445" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0659705 0.0238852 0.001" pos="-0.445318 -0.648913 0.665022" quat="0.437407 0.12057 0.345617 0.821394" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0670383 0.0291301 0.001" pos="0.211458 -0.747905 0.709675" quat="0.521555 -0.309884 0.0301713 -0.794381" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0415127 0.0154676 0.001" pos="0.18251 -0.72677 0.623089" quat="0.566272 -0.30691 0.121547 -0.755228" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119471 0.05 0.001" pos="-0.306978 -0.84691 0.64157" quat="0.668873 0.317909 -0.424836 -0.520632" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0785016 0.0280052 0.001" pos="0.292321 -0.629724 0.622196" quat="0.939108 0.213145 0.151549 0.222886" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0715552 0.0297264 0.001" pos="-0.154759 -0.275238 0.653577" quat="0.323134 -0.214232 0.0870929 0.917662" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0840041 0.0316178 0.001" pos="-0.0231465 -0.501878 0.849842" quat="0.666308 -0.489968 0.211253 -0.5209" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0865039 0.0324147 0.001" pos="0.205664 -0.769073 0.693184" quat="0.605905 -0.228163 -0.024911 -0.761709" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.115302 0.0382205 0.001" pos="0.289344 -0.841968 0.641878" quat="0.727673 -0.0766542 -0.27483 -0.623766" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0966775 0.0299423 0.001" pos="0.33839 -0.62581 0.668759" quat="0.861724 -0.39863 -0.0771731 0.304255" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.123831 0.0474056 0.001" pos="0.154581 -0.655237 0.783762" quat="0.0441114 0.465017 0.095586 0.87902" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.12085 0.047137 0.001" pos="-0.448807 -0.657572 0.668359" quat="0.149813 0.0941037 0.0276555 -0.983837" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0407721 0.015 0.001" pos="0.236836 -0.771412 0.645384" quat="0.400856 -0.486685 0.501551 -0.592367" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0921832 0.0390772 0.001" pos="0.349373 -0.684443 0.65597" quat="0.880225 -0.0206281 -0.403631 0.248719" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0829434 0.0265974 0.001" pos="0.172094 -0.617952 0.685115" quat="0.290877 0.544089 0.121663 0.777532" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0603003 0.0188196 0.001" pos="-0.359512 -0.797004 0.716" quat="0.743615 0.314115 -0.520379 -0.278522" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0695136 0.0258071 0.001" pos="-0.056602 -0.492309 0.797998" quat="0.62758 -0.288177 0.202883 -0.694216" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.101249 0.0343969 0.001" pos="0.261897 -0.716416 0.651233" quat="0.74263 0.311437 -0.125486 -0.579448" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.092329 0.0354381 0.001" pos="0.314212 -0.61911 0.647778" quat="0.922686 -0.195967 -0.026329 0.330991" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100936 0.0432409 0.001" pos="-0.442983 -0.649419 0.707526" quat="0.467919 0.139829 -0.0778568 0.869159" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0532513 0.0201076 0.001" pos="0.21497 -0.476304 0.669787" quat="0.825311 0.0707669 0.213538 0.517934" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0620815 0.0234454 0.001" pos="-0.354413 -0.800172 0.705404" quat="0.699056 -0.385129 -0.0515843 -0.60028" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0564656 0.0222438 0.001" pos="-0.132531 -0.307832 0.634835" quat="0.225669 -0.270103 -0.145845 0.92458" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.108799 0.0399173 0.001" pos="0.327654 -0.743402 0.630722" quat="0.949006 0.0121898 0.140745 -0.281834" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0581962 0.0259231 0.001" pos="-0.390051 -0.674236 0.734544" quat="0.681286 0.296644 -0.36945 0.557996" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112346 0.0344067 0.001" pos="-0.335556 -0.619247 0.792375" quat="0.611367 0.324847 -0.351268 0.63033" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0737955 0.0301974 0.001" pos="-0.143973 -0.41495 0.808782" quat="0.027565 -0.0333234 -0.0506847 -0.997778" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0791762 0.0240792 0.001" pos="-0.374271 -0.7219 0.764328" quat="0.752305 -0.241546 -0.564766 -0.238184" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113844 0.0428189 0.001" pos="0.320112 -0.601652 0.633289" quat="0.934075 -0.11965 -0.00338804 0.336416" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.124787 0.05 0.001" pos="-0.501452 -0.689871 0.623039" quat="0.230883 -0.0835778 0.356961 0.901269" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107284 0.0438026 0.001" pos="0.343672 -0.680778 0.578536" quat="0.971477 -0.0746065 0.18375 0.130011" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.069621 0.0219862 0.001" pos="-0.419919 -0.771406 0.604579" quat="0.236075 0.286897 -0.0492006 -0.927113" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111991 0.0465801 0.001" pos="-0.0783714 -0.27383 0.830435" quat="0.674259 0.240545 0.0648362 0.695204" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0993421 0.0331751 0.001" pos="-0.0634907 -0.47634 0.920177" quat="0.83518 -0.325825 -0.259463 -0.359155" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.101827 0.0309166 0.001" pos="0.3408 -0.821061 0.51397" quat="0.820159 0.00176629 0.366883 -0.439014" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0580431 0.0194907 0.001" pos="-0.111758 -0.361965 0.752209" quat="0.532522 -0.312938 -0.348496 -0.705012" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0773861 0.0325658 0.001" pos="-0.152377 -0.328658 0.800093" quat="0.400311 -0.0492426 0.0816297 0.911407" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0443043 0.0163145 0.001" pos="0.237371 -0.775604 0.648709" quat="0.599111 0.184489 -0.374695 -0.683106" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0573788 0.023363 0.001" pos="0.274638 -0.793481 0.56022" quat="0.691453 0.310993 -0.169888 -0.629535" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0925807 0.0372083 0.001" pos="0.338512 -0.732355 0.575895" quat="0.937374 -0.156023 0.311282 -0.00950948" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110983 0.0438965 0.001" pos="-0.374024 -0.825221 0.698923" quat="0.684313 -0.0238217 -0.283029 -0.671597" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124632 0.05 0.001" pos="-0.217856 -0.545141 0.825168" quat="0.478208 0.0800771 0.126779 -0.865351" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.055745 0.0240654 0.001" pos="0.201853 -0.598863 0.737804" quat="-0.0215058 0.557646 0.144022 0.817206" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.122257 0.0461326 0.001" pos="0.191439 -0.439369 0.589528" quat="0.705724 -0.262171 -0.0631052 0.655163" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0789671 0.0303628 0.001" pos="-0.137368 -0.316878 0.820039" quat="0.542891 -0.212674 -0.423242 0.693474" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.096518 0.0346445 0.001" pos="-0.0549543 -0.34418 0.794996" quat="0.755126 -0.326889 -0.464948 -0.326727" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0805862 0.0294301 0.001" pos="0.246043 -0.588071 0.662987" quat="0.820153 -0.00510982 -0.144358 0.55361" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0729424 0.0313033 0.001" pos="0.364555 -0.678385 0.597871" quat="0.917307 -0.151591 -0.139451 0.340765" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0484546 0.0180907 0.001" pos="-0.416065 -0.774265 0.679633" quat="0.532044 -0.26851 0.287129 -0.749925" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0443484 0.0173776 0.001" pos="-0.392658 -0.657995 0.655993" quat="0.538354 0.0390394 -0.0707926 0.838832" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0936529 0.0335433 0.001" pos="0.189908 -0.593843 0.710034" quat="0.458678 0.424167 0.0385881 0.779877" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100659 0.0401935 0.001" pos="-0.492066 -0.684804 0.614522" quat="0.189075 -0.220181 0.230453 0.928796" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123407 0.0448546 0.001" pos="-0.0345152 -0.372756 0.794221" quat="0.8061 -0.110157 -0.542389 -0.209483" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0871868 0.0337299 0.001" pos="-0.221176 -0.363756 0.882605" quat="0.372427 0.0895087 0.0513658 0.922306" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0428548 0.015 0.001" pos="-0.36199 -0.774136 0.713884" quat="0.761493 -0.309949 -0.287969 -0.491054" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0748785 0.030394 0.001" pos="0.267896 -0.791569 0.61412" quat="0.927841 0.0281699 0.0808347 -0.363019" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117839 0.0418649 0.001" pos="-0.366961 -0.831524 0.691867" quat="0.664121 -0.149333 -0.141899 -0.718684" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0778948 0.0342947 0.001" pos="0.211426 -0.66786 0.70245" quat="0.692614 0.235833 -0.27432 0.624033" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.111143 0.0463005 0.001" pos="0.175522 -0.531959 0.74223" quat="0.624848 0.166246 -0.536451 0.542353" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.100131 0.0449271 0.001" pos="-0.230906 -0.392452 0.79606" quat="0.0837136 -0.124183 0.206966 0.966817" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.124437 0.0434468 0.001" pos="-0.431113 -0.59759 0.735442" quat="0.275075 0.301887 0.380697 0.829619" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0940381 0.0336415 0.001" pos="0.230463 -0.662408 0.724236" quat="0.716277 -0.303229 -0.565777 0.273671" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.114284 0.0396399 0.001" pos="-0.27883 -0.693866 0.782529" quat="0.737651 -0.284913 -0.346864 -0.504362" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0981911 0.0333881 0.001" pos="0.20151 -0.65686 0.777956" quat="0.275401 0.464344 -0.162751 0.825864" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0838824 0.0305032 0.001" pos="-0.467198 -0.751772 0.621237" quat="-0.0147474 0.265965 -0.252644 -0.93017" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0909019 0.0380548 0.001" pos="-0.150405 -0.458892 0.811905" quat="0.228068 -0.0570489 0.13594 -0.962419" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100385 0.0372656 0.001" pos="-0.471487 -0.71509 0.609623" quat="0.0590815 -0.223576 -0.146944 0.961733" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.058447 0.0222007 0.001" pos="-0.0990865 -0.353276 0.844313" quat="0.391828 0.27772 0.283714 0.829969" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0555481 0.0178367 0.001" pos="0.207859 -0.656445 0.728317" quat="0.449865 -0.301969 -0.163521 -0.824438" material="leaf"/>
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
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.029568 -0.366295 0.590489" quat="0.995824 -0.0544139 -0.0733064 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208351 0.0208351 0.0206266" pos="0 0 -0.00684484" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141682 0.0141682 0.01847" pos="0 0 0.00900144" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0254714 0.0010773 0.0014177 0.0522535" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0010773 0.0014177 0.0522535 0.00430921 0.0056708 0.0790355" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00430921 0.0056708 0.0790355 0.00969572 0.0127593 0.105818" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0420456 -0.0577139 0.609159" xyaxes="-0.997416 -0.0718468 0 0.00841541 -0.116827 0.993117" fovy="69.4"/>
  </worldbody>
</mujoco>
