<mujoco model="hard-v2-047">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.325071" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.325071 -0.0731259 -0.583292 0.58317" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0731259 -0.583292 0.58317 -0.20144 -0.676757 0.718333" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.20144 -0.676757 0.718333 -0.250901 -0.73885 0.844701" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.20144 -0.676757 0.718333 -0.272793 -0.668093 0.829193" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0731259 -0.583292 0.58317 -0.228644 -0.587626 0.739348" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.228644 -0.587626 0.739348 -0.271422 -0.578645 0.879852" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.228644 -0.587626 0.739348 -0.297288 -0.528605 0.843943" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.228644 -0.587626 0.739348 -0.282568 -0.608668 0.865288" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0731259 -0.583292 0.58317 -0.186322 -0.586548 0.711656" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.186322 -0.586548 0.711656 -0.223707 -0.624979 0.799945" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.186322 -0.586548 0.711656 -0.235469 -0.596349 0.836546" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.325071 0.0368663 -0.610238 0.493425" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0368663 -0.610238 0.493425 0.00140925 -0.726469 0.567147" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.00140925 -0.726469 0.567147 -0.0300142 -0.811485 0.591739" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.00140925 -0.726469 0.567147 -0.0327128 -0.764238 0.648947" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0368663 -0.610238 0.493425 0.0393065 -0.726247 0.589906" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0393065 -0.726247 0.589906 0.0272134 -0.768291 0.680412" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0393065 -0.726247 0.589906 0.0696029 -0.825181 0.622273" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0393065 -0.726247 0.589906 0.0331918 -0.774082 0.673785" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.325071 0.0986266 -0.561502 0.484006" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0986266 -0.561502 0.484006 0.182216 -0.640567 0.526122" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.182216 -0.640567 0.526122 0.253061 -0.656706 0.573277" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.182216 -0.640567 0.526122 0.26485 -0.665734 0.527901" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.182216 -0.640567 0.526122 0.214444 -0.707516 0.549816" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0986266 -0.561502 0.484006 0.148909 -0.626176 0.583917" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.148909 -0.626176 0.583917 0.222703 -0.660288 0.630208" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.148909 -0.626176 0.583917 0.178061 -0.692813 0.651649" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.325071 0.043866 -0.456005 0.512894" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.043866 -0.456005 0.512894 0.0796313 -0.374183 0.591671" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0796313 -0.374183 0.591671 0.12202 -0.310706 0.625105" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0796313 -0.374183 0.591671 0.0795821 -0.295095 0.640425" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0796313 -0.374183 0.591671 0.0706461 -0.320678 0.648998" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.043866 -0.456005 0.512894 0.0355738 -0.340112 0.613932" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0355738 -0.340112 0.613932 0.00112434 -0.278372 0.656213" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0355738 -0.340112 0.613932 0.0488814 -0.277097 0.642965" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0355738 -0.340112 0.613932 0.0596952 -0.284334 0.681444" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.043866 -0.456005 0.512894 0.0988324 -0.346098 0.600646" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0988324 -0.346098 0.600646 0.167668 -0.289902 0.649121" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0988324 -0.346098 0.600646 0.159551 -0.286831 0.636599" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.325071 -0.0816424 -0.513362 0.58345" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="-0.0816424 -0.513362 0.58345 -0.0697855 -0.536497 0.781272" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0697855 -0.536497 0.781272 -0.111719 -0.52939 0.895754" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0697855 -0.536497 0.781272 -0.0866279 -0.493404 0.893551" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0816424 -0.513362 0.58345 -0.0997238 -0.417766 0.771042" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0997238 -0.417766 0.771042 -0.157716 -0.382057 0.864269" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0997238 -0.417766 0.771042 -0.0857715 -0.358669 0.849865" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0816424 -0.513362 0.58345 -0.0808598 -0.433504 0.767205" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.0808598 -0.433504 0.767205 -0.0970764 -0.349567 0.833574" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.0808598 -0.433504 0.767205 -0.136211 -0.397258 0.8883" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.0811455 -0.46266 0.700116 -0.00112797 -0.40225 0.673522" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.116513 0.0450298 0.001" pos="0.31113 -0.745626 0.469224" quat="0.872491 0.326114 0.253674 -0.260881" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0702386 0.026702 0.001" pos="-0.335312 -0.727003 0.844988" quat="0.0690969 -0.00900654 -0.152812 0.985796" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.112082 0.0481533 0.001" pos="0.283501 -0.743896 0.455067" quat="0.857507 0.243811 0.32532 -0.315284" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.106976 0.0426563 0.001" pos="-0.136421 -0.516835 0.826015" quat="0.869146 -0.137601 -0.380341 0.28459" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0922431 0.038454 0.001" pos="0.00359205 -0.303051 0.829326" quat="0.890657 0.351242 0.192407 0.215265" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0633009 0.0276013 0.001" pos="0.169012 -0.284249 0.727206" quat="0.515553 0.492739 -0.470478 0.519677" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.107979 0.0361806 0.001" pos="-0.178124 -0.566442 0.908923" quat="0.249614 -0.216471 0.063302 -0.941714" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.107484 0.0339919 0.001" pos="0.0288996 -0.286707 0.763999" quat="0.714961 0.24272 -0.599914 0.264615" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0730118 0.0250508 0.001" pos="-0.0987194 -0.44561 0.884319" quat="0.688697 -0.185443 -0.330419 0.618167" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0801192 0.0323512 0.001" pos="0.127168 -0.199269 0.65482" quat="0.542815 -0.187431 -0.419249 0.703172" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.05286 0.0205464 0.001" pos="-0.305468 -0.730593 0.804441" quat="0.075411 0.0366791 0.412267 -0.907196" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107249 0.0436691 0.001" pos="-0.0585142 -0.704004 0.739257" quat="0.323124 0.212045 -0.147381 0.910443" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0976792 0.0385116 0.001" pos="-0.0784319 -0.771789 0.652757" quat="0.0982979 -0.00669313 -0.324864 -0.940615" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0901591 0.0329371 0.001" pos="-0.154865 -0.376641 0.911301" quat="0.189045 -0.425798 -0.181711 -0.86599" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0879121 0.0281589 0.001" pos="0.16437 -0.791315 0.517239" quat="0.498023 0.0932144 0.15922 -0.847309" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0963966 0.0297941 0.001" pos="0.189417 -0.791406 0.480929" quat="0.566495 0.258367 0.200879 -0.756292" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0613065 0.0196865 0.001" pos="0.0323231 -0.289078 0.700032" quat="-0.0454868 0.433895 0.183225 0.880962" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0740111 0.0248322 0.001" pos="0.277541 -0.651193 0.487654" quat="0.934456 -0.121918 0.334189 0.0156598" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0739066 0.0322609 0.001" pos="-0.0504082 -0.47601 0.922207" quat="0.88919 0.135672 -0.219378 0.377899" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0562923 0.0239232 0.001" pos="0.0186352 -0.873532 0.6344" quat="0.372481 -0.0616591 -0.0755747 -0.9229" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0781726 0.0322652 0.001" pos="0.309432 -0.722744 0.586582" quat="0.805697 -0.300162 -0.218985 -0.461304" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123273 0.05 0.001" pos="-0.218912 -0.520043 0.92373" quat="0.145012 -0.0250653 -0.61921 -0.771312" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0603287 0.0192982 0.001" pos="-0.249999 -0.50886 0.845484" quat="0.728062 -0.0875619 -0.234662 0.638116" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118809 0.0425736 0.001" pos="0.239616 -0.712147 0.694316" quat="0.601128 -0.297331 -0.467544 -0.575884" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.041512 0.0172125 0.001" pos="0.0735821 -0.301057 0.676392" quat="0.86489 -0.1597 -0.474823 -0.0316843" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0476391 0.0192284 0.001" pos="-0.0785949 -0.81123 0.623385" quat="0.154448 -0.250201 -0.291474 -0.910268" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.112098 0.0432803 0.001" pos="-0.0132199 -0.278829 0.72573" quat="0.198977 0.308751 -0.348485 0.862345" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0980617 0.0424973 0.001" pos="0.0373911 -0.844494 0.713138" quat="0.356172 -0.518099 -0.124939 -0.767532" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.12083 0.0437682 0.001" pos="-0.324596 -0.487321 0.909542" quat="0.414179 0.416831 0.343828 0.732455" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0438824 0.015 0.001" pos="0.260944 -0.613432 0.531653" quat="0.92041 0.159234 0.21266 0.286819" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0931829 0.0302378 0.001" pos="0.22127 -0.335372 0.72898" quat="0.868763 -0.0692002 -0.413404 -0.263742" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0931631 0.029456 0.001" pos="-0.355021 -0.605228 0.778158" quat="0.185459 0.0256477 -0.122385 -0.974664" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0921039 0.0303389 0.001" pos="-0.023543 -0.368644 0.893575" quat="0.794672 -0.431852 -0.394701 -0.161899" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.108241 0.0475955 0.001" pos="-0.0469453 -0.836735 0.480627" quat="0.295012 0.532953 -0.060286 -0.790755" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0875025 0.0377053 0.001" pos="-0.0666386 -0.782217 0.695568" quat="0.0705319 -0.0897769 -0.301657 -0.946556" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0462482 0.0180041 0.001" pos="-0.0904201 -0.314674 0.810123" quat="0.693355 -0.079459 0.184887 0.691926" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0745474 0.0285076 0.001" pos="0.248111 -0.736193 0.616579" quat="0.837637 -0.435314 0.302383 -0.132025" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0803391 0.0309158 0.001" pos="-0.0159879 -0.233665 0.709626" quat="0.161718 0.277366 0.483122 0.81456" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0568023 0.0222692 0.001" pos="-0.0838436 -0.309287 0.800203" quat="0.734209 0.0438848 0.295368 0.609728" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.117594 0.05 0.001" pos="-0.206604 -0.292695 0.791335" quat="0.266756 -0.107924 0.150375 0.945823" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114028 0.0395607 0.001" pos="-0.00150647 -0.194673 0.621964" quat="0.55303 0.020846 0.227136 0.801332" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.101055 0.0409151 0.001" pos="0.232948 -0.269054 0.553072" quat="0.746035 -0.541684 0.228481 0.312741" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0401978 0.015 0.001" pos="0.231286 -0.713129 0.501168" quat="0.856755 0.0464957 0.427109 -0.285285" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0632262 0.0256269 0.001" pos="-0.123961 -0.320877 0.822676" quat="0.729186 0.101322 0.0749331 0.672612" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111673 0.0445708 0.001" pos="-0.160755 -0.261889 0.767971" quat="0.490533 -0.0896028 0.386128 0.77605" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0438923 0.015 0.001" pos="-0.201791 -0.689551 0.837347" quat="0.566654 0.645735 -0.133211 0.494151" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.102241 0.0376951 0.001" pos="-0.138656 -0.453813 0.954166" quat="0.589557 -0.479386 -0.145777 -0.63353" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0655718 0.0293121 0.001" pos="0.0502716 -0.315997 0.754932" quat="0.577448 -0.328746 -0.450137 -0.596537" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.124264 0.05 0.001" pos="-0.0432666 -0.239873 0.727423" quat="0.125717 0.408291 0.211414 0.879089" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0692223 0.0281474 0.001" pos="-0.239573 -0.484326 0.877996" quat="0.895156 0.0129744 -0.291006 0.337406" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.088009 0.0338345 0.001" pos="-0.207321 -0.643849 0.926206" quat="0.827337 0.42516 -0.366647 -0.0179892" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0758402 0.0306194 0.001" pos="-0.324966 -0.585398 0.825489" quat="0.0527559 -0.06789 -0.119259 0.989133" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0464741 0.0158143 0.001" pos="-0.0814522 -0.298718 0.802763" quat="0.778027 0.147493 0.4082 0.454195" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0653319 0.028237 0.001" pos="0.234175 -0.325878 0.635859" quat="0.979984 -0.0418949 0.0575635 -0.185911" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10053 0.0408931 0.001" pos="-0.314659 -0.769053 0.810698" quat="0.464867 0.166509 -0.361672 -0.790801" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0486417 0.0174632 0.001" pos="0.104352 -0.268732 0.673021" quat="0.905791 -0.339621 -0.252413 -0.0220924" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.10003 0.0304965 0.001" pos="-0.221621 -0.837586 0.803231" quat="0.749835 -0.126236 0.178299 -0.624517" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0496804 0.0185775 0.001" pos="-0.296596 -0.729455 0.790706" quat="0.114142 0.0492335 0.311102 -0.942212" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.095947 0.0414819 0.001" pos="0.100391 -0.243151 0.697797" quat="0.564223 0.218386 -0.351498 0.714429" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0662138 0.0279194 0.001" pos="-0.221784 -0.496881 0.763809" quat="0.749808 -0.262494 -0.218613 0.566651" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0445256 0.015 0.001" pos="-0.00133599 -0.275216 0.592587" quat="0.318998 -0.458774 -0.142492 0.816984" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0984734 0.0310299 0.001" pos="-0.298371 -0.658534 0.909294" quat="0.45072 0.296118 -0.0807586 0.838238" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.121585 0.0379546 0.001" pos="0.0885271 -0.196333 0.561524" quat="0.607061 0.130516 0.502197 0.601864" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110044 0.0425164 0.001" pos="-0.280492 -0.69846 0.894053" quat="0.561242 0.347777 -0.568167 -0.491167" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115329 0.0491061 0.001" pos="0.111201 -0.179093 0.6866" quat="0.512288 0.252205 0.0163016 0.820785" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0426812 0.015 0.001" pos="0.0668092 -0.319457 0.721643" quat="0.735758 -0.223362 -0.447412 -0.45672" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.106086 0.0357405 0.001" pos="-0.192777 -0.292681 0.865367" quat="0.489274 -0.164425 -0.0925994 0.85147" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0879255 0.0388183 0.001" pos="-0.376464 -0.571508 0.802918" quat="0.112587 0.0782054 -0.209426 -0.968168" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.052756 0.0234694 0.001" pos="-0.107321 -0.344515 0.84304" quat="0.739161 -0.0479829 -0.0784362 0.667223" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0722271 0.0266331 0.001" pos="-0.161385 -0.677029 0.825894" quat="0.911376 -0.105088 -0.161687 -0.363604" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.122488 0.04595 0.001" pos="0.172569 -0.235036 0.607682" quat="0.913492 -0.34561 0.0518533 0.208321" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0662898 0.0215749 0.001" pos="0.257683 -0.723716 0.48391" quat="0.689396 0.377521 0.0499927 -0.616207" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0566694 0.01965 0.001" pos="0.185161 -0.306771 0.714781" quat="0.797719 0.0362398 -0.59278 -0.104614" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0957084 0.0422665 0.001" pos="-0.128744 -0.619319 0.842875" quat="0.923475 -0.126832 -0.35139 -0.0873671" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118903 0.0491871 0.001" pos="0.0833844 -0.786332 0.666505" quat="0.382164 0.0206414 -0.193944 -0.903277" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0692321 0.0251233 0.001" pos="-0.0505672 -0.748153 0.705703" quat="0.0920564 0.172689 0.178167 0.964345" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.086496 0.030892 0.001" pos="-0.0284535 -0.211775 0.63563" quat="0.344119 -0.0246355 0.0378584 0.937839" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0872884 0.0288271 0.001" pos="-0.338609 -0.784431 0.818385" quat="0.266356 0.0180455 0.42434 -0.865254" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.100633 0.0325087 0.001" pos="-0.216779 -0.289095 0.829048" quat="0.437174 -0.231274 -0.107868 0.862413" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101907 0.0379608 0.001" pos="0.294229 -0.566781 0.635615" quat="0.652913 0.499778 0.0268353 0.568513" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0582373 0.0247794 0.001" pos="-0.0734707 -0.304622 0.805841" quat="0.652054 -0.421696 -0.1056 0.621166" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119621 0.0448977 0.001" pos="-0.179281 -0.502599 0.941802" quat="0.908633 0.128191 -0.205905 0.339935" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.121221 0.0490117 0.001" pos="-0.103614 -0.806022 0.684519" quat="0.139327 0.0196749 -0.243722 -0.959584" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.122534 0.0410401 0.001" pos="-0.133419 -0.295864 0.678744" quat="0.0806965 -0.0660279 -0.221794 -0.969503" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0508895 0.0153544 0.001" pos="-0.316275 -0.743006 0.837602" quat="0.0211594 0.0588602 -0.183126 -0.981098" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119654 0.0374292 0.001" pos="-0.365318 -0.586201 0.784551" quat="0.295354 -0.189317 -0.200555 0.914715" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0513979 0.0210088 0.001" pos="-0.130538 -0.334204 0.800812" quat="0.428841 -0.175158 -0.174519 0.868883" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.113156 0.0403319 0.001" pos="-0.349609 -0.422358 0.794973" quat="0.540645 -0.0597707 0.265377 0.796056" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106635 0.0361848 0.001" pos="0.17905 -0.306071 0.690459" quat="0.812897 0.526767 -0.129949 0.211729" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0962372 0.0413133 0.001" pos="0.281047 -0.668399 0.658302" quat="0.994134 -0.0290977 -0.0927818 0.0473471" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.103322 0.0441933 0.001" pos="-0.2882 -0.672539 0.710681" quat="0.340956 0.11222 0.118492 -0.925805" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0833542 0.0342974 0.001" pos="-0.318629 -0.647596 0.825069" quat="0.229471 0.156792 -0.355491 -0.892404" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115458 0.0429218 0.001" pos="-0.321193 -0.464895 0.855396" quat="0.501136 -0.143396 -0.288825 0.803045" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0957789 0.0422091 0.001" pos="-0.251379 -0.473776 0.909394" quat="0.673654 -0.369664 -0.448455 0.456538" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114356 0.0379356 0.001" pos="-0.0745657 -0.875775 0.488711" quat="0.450305 0.353581 0.279027 -0.770941" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106547 0.0420001 0.001" pos="-0.116692 -0.810007 0.661169" quat="0.146052 -0.304092 -0.198312 -0.920255" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.10129 0.040363 0.001" pos="-0.0628661 -0.630145 0.905421" quat="0.753601 0.271414 -0.446739 -0.398553" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110237 0.044468 0.001" pos="0.25569 -0.622112 0.692984" quat="0.638614 0.326614 -0.50942 0.475381" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0475834 0.0210078 0.001" pos="-0.046038 -0.51279 0.881795" quat="0.929906 -0.121454 -0.323144 0.126893" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0800235 0.0278388 0.001" pos="-0.0238842 -0.818719 0.614091" quat="0.44138 -0.0341559 0.261037 -0.857833" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0548478 0.0195486 0.001" pos="0.197363 -0.760548 0.50769" quat="0.536617 0.299618 0.12728 -0.778506" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0555081 0.0171947 0.001" pos="0.015128 -0.246436 0.644187" quat="0.503198 0.0133383 0.161379 0.848864" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0852161 0.026282 0.001" pos="0.228188 -0.754775 0.594881" quat="0.832934 0.267227 0.150118 -0.460734" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0766449 0.0234616 0.001" pos="-0.19767 -0.711941 0.798309" quat="0.757203 0.24914 -0.196712 -0.570857" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0747865 0.0280903 0.001" pos="0.10432 -0.808065 0.62955" quat="0.924066 0.156961 -0.0526343 -0.344522" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0769959 0.0251681 0.001" pos="-0.123021 -0.316887 0.847795" quat="0.678246 -0.127461 -0.117427 0.714106" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.110574 0.048935 0.001" pos="0.306124 -0.689378 0.414373" quat="0.789999 0.255155 0.479878 -0.28375" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122288 0.0421813 0.001" pos="-0.227416 -0.561927 0.903475" quat="0.812525 0.0711781 -0.289047 0.501188" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0708286 0.0254581 0.001" pos="-0.00769631 -0.480078 0.920912" quat="0.957333 -0.198465 -0.204192 0.0493028" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.041553 0.015 0.001" pos="-0.000928647 -0.817803 0.662718" quat="0.399364 0.19708 -0.187074 -0.875598" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0851166 0.0272019 0.001" pos="-0.113708 -0.43181 0.909583" quat="0.651531 0.232388 0.100589 0.715111" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.112889 0.042591 0.001" pos="0.173028 -0.79177 0.646675" quat="0.930885 0.317026 -0.180608 -0.0181076" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0549487 0.0169977 0.001" pos="0.0931831 -0.287233 0.56746" quat="0.668654 -0.0840552 0.345028 0.653293" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0753284 0.0330372 0.001" pos="0.303983 -0.710945 0.523817" quat="0.86246 0.230735 0.197376 -0.404927" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.124938 0.0422262 0.001" pos="-0.32069 -0.702438 0.841154" quat="0.498056 0.0889515 -0.314241 -0.803294" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.101565 0.0442309 0.001" pos="-0.208449 -0.284563 0.828339" quat="0.517547 -0.0794672 0.143317 0.839815" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0497279 0.0166826 0.001" pos="-0.265942 -0.521061 0.816334" quat="0.572785 -0.215113 -0.369316 0.699463" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0973523 0.0396149 0.001" pos="-0.185886 -0.458784 0.857679" quat="0.328534 -0.107321 -0.203035 0.916147" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0517143 0.0162987 0.001" pos="-0.116485 -0.434579 0.883602" quat="0.523361 -0.0482333 0.0642878 0.848313" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0777314 0.024177 0.001" pos="0.282313 -0.72034 0.519841" quat="0.821979 0.289221 0.0992144 -0.480477" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0861477 0.0376429 0.001" pos="-0.16285 -0.292799 0.825766" quat="0.605979 -0.192092 -0.114947 0.763334" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.107062 0.0432942 0.001" pos="0.153946 -0.801608 0.548963" quat="0.886947 0.368506 0.147814 -0.235963" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0525523 0.0196378 0.001" pos="0.204215 -0.322084 0.692934" quat="0.833354 -0.314182 -0.270472 -0.365589" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0714989 0.0281425 0.001" pos="-0.366024 -0.587724 0.856419" quat="0.127608 -0.0361887 0.122833 0.983524" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0508759 0.0224379 0.001" pos="-0.136021 -0.463545 0.86452" quat="0.311696 -0.0358989 0.0273149 0.949111" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0508147 0.0172678 0.001" pos="-0.111539 -0.466237 0.887127" quat="0.617431 0.25326 0.157122 0.727978" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.102023 0.0378381 0.001" pos="0.0224583 -0.465077 0.893786" quat="0.970566 0.0481946 -0.141152 0.189091" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.11316 0.0408655 0.001" pos="-0.221673 -0.332023 0.855583" quat="0.0875696 0.0744994 -0.181659 0.976617" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0586547 0.02393 0.001" pos="-0.0599751 -0.306881 0.648687" quat="0.0444309 -0.0524435 0.0979392 -0.992816" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0968468 0.0347161 0.001" pos="-0.351384 -0.591631 0.807132" quat="0.373701 -0.0949457 0.0296015 0.922202" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0644021 0.0263138 0.001" pos="-0.219309 -0.527661 0.906004" quat="0.896873 -0.0873969 -0.275345 0.334911" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.103161 0.0321208 0.001" pos="-0.193278 -0.662979 0.887845" quat="0.843709 -0.230943 -0.170893 -0.453448" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0871874 0.0361674 0.001" pos="-0.259279 -0.481093 0.862644" quat="0.708787 0.00762727 -0.137802 0.69179" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0802892 0.0284269 0.001" pos="-0.119737 -0.323013 0.815609" quat="0.646949 -0.0953549 -0.0586348 0.754272" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0548434 0.020957 0.001" pos="-0.205754 -0.535334 0.840134" quat="0.648626 0.456364 0.058871 0.606259" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.054016 0.0189385 0.001" pos="0.244365 -0.719824 0.575955" quat="0.693353 -0.283892 0.119407 -0.651467" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.122969 0.0451853 0.001" pos="-0.397766 -0.627926 0.786723" quat="0.0972841 -0.193992 -0.28166 0.93465" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.099367 0.0442505 0.001" pos="0.33308 -0.584193 0.54044" quat="0.923809 -0.114578 0.0997717 0.351418" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0813529 0.0302588 0.001" pos="0.107137 -0.242828 0.611966" quat="0.704599 -0.551355 -0.051112 0.443774" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.105351 0.0325063 0.001" pos="-0.0631374 -0.250286 0.774618" quat="0.795583 -0.0897034 0.24628 0.546211" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0762731 0.0272726 0.001" pos="-0.0431648 -0.838735 0.602205" quat="0.586058 0.203327 -0.0710839 -0.781116" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0879672 0.0375615 0.001" pos="-0.0333274 -0.552527 0.958377" quat="0.91265 -0.218479 -0.287268 -0.19187" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0453571 0.015 0.001" pos="-0.143173 -0.324217 0.873542" quat="0.675096 0.405859 0.229836 0.571576" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.106833 -0.336899 0.3" quat="0.974148 0 0 -0.225912" material="board"/>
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
    <body name="avocado" pos="0.00316697 -0.376899 0.585314" quat="0.99306 0.107242 -0.0482748 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196161 0.0196161 0.0182606" pos="0 0 -0.00575066" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135827 0.0135827 0.0164487" pos="0 0 0.00756251" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0220112 0.000493882 -0.000659562 0.0452008" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000493882 -0.000659562 0.0452008 0.00197553 -0.00263825 0.0683903" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00197553 -0.00263825 0.0683903 0.00444494 -0.00593606 0.0915799" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0259793 -0.0233425 0.555446" xyaxes="-0.998973 -0.0453007 0 -0.00623426 0.137478 0.990485" fovy="69.4"/>
  </worldbody>
</mujoco>
