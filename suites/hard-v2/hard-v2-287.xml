<mujoco model="hard-v2-287">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287658" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287658 0.0757693 -0.459461 0.471577" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0757693 -0.459461 0.471577 0.164734 -0.379247 0.516089" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.164734 -0.379247 0.516089 0.226293 -0.315743 0.522439" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.164734 -0.379247 0.516089 0.205249 -0.289887 0.52825" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0757693 -0.459461 0.471577 0.153561 -0.388715 0.54004" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.153561 -0.388715 0.54004 0.231083 -0.35457 0.55276" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.153561 -0.388715 0.54004 0.20261 -0.375037 0.615739" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.153561 -0.388715 0.54004 0.175988 -0.347706 0.610266" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.287658 -0.00299774 -0.437483 0.439188" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.00299774 -0.437483 0.439188 0.0229512 -0.42225 0.554864" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0229512 -0.42225 0.554864 0.0691171 -0.408878 0.626251" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0229512 -0.42225 0.554864 0.0214247 -0.420162 0.630835" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.00299774 -0.437483 0.439188 -0.0680168 -0.366797 0.490145" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0680168 -0.366797 0.490145 -0.133148 -0.312285 0.487585" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0680168 -0.366797 0.490145 -0.10114 -0.291096 0.504918" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0680168 -0.366797 0.490145 -0.0962661 -0.294027 0.511254" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.00299774 -0.437483 0.439188 0.0448414 -0.373319 0.540247" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0448414 -0.373319 0.540247 0.0400788 -0.296421 0.590751" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0448414 -0.373319 0.540247 0.0768067 -0.358879 0.623466" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0448414 -0.373319 0.540247 0.104428 -0.341192 0.581374" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.287658 -0.0482945 -0.556978 0.512837" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0482945 -0.556978 0.512837 -0.0520743 -0.535857 0.683957" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0520743 -0.535857 0.683957 -0.00585424 -0.555685 0.804942" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0520743 -0.535857 0.683957 -0.090946 -0.555785 0.795317" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0520743 -0.535857 0.683957 -0.00837354 -0.500633 0.784892" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0482945 -0.556978 0.512837 -0.174146 -0.584139 0.594879" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.174146 -0.584139 0.594879 -0.22278 -0.578213 0.683579" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.174146 -0.584139 0.594879 -0.212918 -0.634241 0.670876" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.174146 -0.584139 0.594879 -0.226418 -0.602947 0.691749" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0482945 -0.556978 0.512837 -0.0966724 -0.648164 0.625157" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0966724 -0.648164 0.625157 -0.147985 -0.721695 0.665586" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0966724 -0.648164 0.625157 -0.175845 -0.704775 0.695671" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.287658 0.0923135 -0.620283 0.487395" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0923135 -0.620283 0.487395 0.105431 -0.677131 0.651248" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.105431 -0.677131 0.651248 0.0852977 -0.754259 0.739185" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.105431 -0.677131 0.651248 0.166437 -0.733185 0.754085" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.105431 -0.677131 0.651248 0.0752746 -0.716179 0.747522" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0923135 -0.620283 0.487395 0.180091 -0.654634 0.61601" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.180091 -0.654634 0.61601 0.21157 -0.703506 0.702123" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.180091 -0.654634 0.61601 0.19033 -0.670904 0.730603" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.180091 -0.654634 0.61601 0.240127 -0.644802 0.702264" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0119137 -0.503487 0.776715 0.0368153 -0.371817 0.709668" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.102424 0.0421914 0.001" pos="0.00996931 -0.82917 0.692376" quat="0.383469 0.168455 0.0788715 -0.904629" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0875835 0.0284468 0.001" pos="0.100012 -0.788795 0.809022" quat="0.406087 -0.106577 -0.453083 -0.786416" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0551284 0.0233322 0.001" pos="-0.0435604 -0.45089 0.731072" quat="0.645438 -0.0699698 -0.103956 0.753463" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.089957 0.0370469 0.001" pos="0.0701122 -0.566416 0.807883" quat="0.810454 -0.465896 0.0654981 -0.34902" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.124554 0.0408462 0.001" pos="-0.148479 -0.701603 0.739311" quat="0.704684 -0.49613 0.0190017 -0.506868" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.121151 0.040418 0.001" pos="-0.0879467 -0.806656 0.753416" quat="0.785939 -0.320599 -0.213011 -0.483883" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0701203 0.0234023 0.001" pos="0.235052 -0.718686 0.739657" quat="0.617355 -0.337334 -0.0252602 -0.71024" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0783004 0.0331191 0.001" pos="0.115231 -0.277726 0.62105" quat="0.415611 -0.0408388 -0.22554 0.880188" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0649682 0.0245536 0.001" pos="-0.236044 -0.728977 0.648924" quat="0.134429 0.324866 -0.079835 -0.932747" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0766654 0.0321952 0.001" pos="0.00654334 -0.398077 0.686536" quat="0.0663588 0.443543 0.0268998 0.893388" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0670587 0.0253158 0.001" pos="0.113136 -0.673694 0.758296" quat="0.0534633 -0.163647 -0.210479 -0.96232" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.095337 0.0348751 0.001" pos="0.184051 -0.31395 0.510014" quat="0.909775 -0.182009 0.315663 0.198843" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10235 0.0327755 0.001" pos="-0.158852 -0.219687 0.554934" quat="0.552706 0.291539 -0.111612 0.772699" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124795 0.0395217 0.001" pos="-0.270853 -0.737843 0.600892" quat="-0.0105025 0.245828 -0.274652 -0.929529" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0748533 0.0313659 0.001" pos="0.199586 -0.810568 0.722673" quat="0.823264 0.0818528 0.158747 -0.538828" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.103416 0.0316868 0.001" pos="0.108813 -0.221254 0.535614" quat="0.887159 -0.0344823 0.223099 0.402476" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0404696 0.015 0.001" pos="-0.228884 -0.527688 0.663606" quat="0.574606 -0.010451 -0.0655625 0.815733" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0706214 0.0227776 0.001" pos="0.0948881 -0.484294 0.596755" quat="0.88816 0.0950764 -0.10933 -0.436096" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0923243 0.0305904 0.001" pos="-0.0551911 -0.466868 0.833037" quat="0.792741 -0.0611084 -0.382291 0.470831" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0655714 0.0215165 0.001" pos="-0.0914043 -0.635266 0.797859" quat="0.629625 0.302276 -0.363585 -0.616448" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.107636 0.0458685 0.001" pos="0.301364 -0.275999 0.458723" quat="0.829966 0.465466 0.300634 -0.0641575" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0446762 0.015 0.001" pos="0.164539 -0.710335 0.736984" quat="0.301975 -0.143551 -0.747007 -0.574617" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.100696 0.0435052 0.001" pos="0.304122 -0.373119 0.538498" quat="0.989742 -0.0607467 -0.0791579 -0.10225" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.09695 0.0401444 0.001" pos="-0.233451 -0.714231 0.701706" quat="0.573563 0.373647 -0.450758 -0.572914" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.062856 0.0193386 0.001" pos="0.107329 -0.274667 0.623395" quat="0.94244 -0.209042 -0.243358 0.0942641" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.115764 0.0384019 0.001" pos="-0.120758 -0.432921 0.793009" quat="0.527613 0.217181 0.0262911 0.820832" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.124378 0.05 0.001" pos="0.141379 -0.214587 0.587731" quat="0.60998 0.0614031 0.209219 0.761828" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.12212 0.05 0.001" pos="-0.120597 -0.749673 0.787246" quat="0.689231 -0.298757 -0.495076 -0.436582" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0970842 0.0433813 0.001" pos="-0.0618923 -0.490039 0.62491" quat="0.269975 -0.229021 0.298339 -0.886373" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110973 0.0438239 0.001" pos="-0.219223 -0.299798 0.567237" quat="0.0292296 0.345287 0.15805 0.924631" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.095746 0.0418989 0.001" pos="-0.189524 -0.785391 0.585075" quat="0.480875 0.284984 0.297129 -0.774117" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.104749 0.0469995 0.001" pos="-0.239462 -0.349206 0.446671" quat="0.210444 0.108668 0.342235 -0.909274" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0753116 0.0287799 0.001" pos="0.15237 -0.801448 0.712767" quat="0.859206 0.327733 -0.104809 -0.378644" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0450651 0.0163355 0.001" pos="0.0538501 -0.767464 0.728468" quat="0.550829 0.043584 0.12806 -0.823582" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101723 0.0342592 0.001" pos="0.288752 -0.278903 0.613359" quat="0.827709 0.290485 -0.358829 0.318995" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.120698 0.0458297 0.001" pos="-0.258532 -0.61404 0.73663" quat="0.270369 0.27803 0.215415 0.896212" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0443622 0.015 0.001" pos="-0.182967 -0.614762 0.727303" quat="0.883533 0.238579 -0.402754 -0.0154559" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0964111 0.0313201 0.001" pos="0.264812 -0.767559 0.714675" quat="0.956276 0.164421 0.152703 -0.187574" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0605316 0.0252407 0.001" pos="-0.13036 -0.294539 0.420308" quat="0.390233 -0.51407 0.170736 0.744513" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0622804 0.0232109 0.001" pos="0.149302 -0.732923 0.735858" quat="0.257925 -0.185363 -0.223856 -0.921414" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0964088 0.0393104 0.001" pos="-0.32911 -0.599393 0.657944" quat="0.0489659 0.142806 -0.348399 -0.925109" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0928711 0.0401374 0.001" pos="0.0415521 -0.311429 0.656247" quat="0.547397 0.304868 0.117598 0.770443" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0942293 0.0316642 0.001" pos="-0.0313216 -0.2447 0.54598" quat="0.808643 0.308177 -0.0831109 0.494183" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0904622 0.0322409 0.001" pos="-0.0581788 -0.354554 0.65277" quat="0.346153 -0.052679 -0.427285 0.833565" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0950567 0.0317126 0.001" pos="0.145132 -0.355519 0.573856" quat="0.945672 0.0717581 0.182904 0.259038" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.116603 0.0471156 0.001" pos="0.0752773 -0.270216 0.639313" quat="0.277092 0.212217 0.244346 0.904698" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.106172 0.0432855 0.001" pos="-0.265254 -0.717206 0.684057" quat="0.577075 0.0698149 -0.0492364 -0.812211" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106592 0.0320109 0.001" pos="0.0790687 -0.704279 0.765174" quat="0.0923113 -0.185861 0.277551 -0.93803" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0923036 0.0297468 0.001" pos="-0.0364784 -0.59356 0.816428" quat="0.632548 -0.225281 -0.287911 -0.682817" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0955138 0.0315274 0.001" pos="-0.283557 -0.696087 0.675214" quat="0.473821 0.130296 -0.0805844 -0.867193" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0735196 0.0262182 0.001" pos="0.0538076 -0.458222 0.743604" quat="0.928111 -0.187526 0.0752964 0.31269" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0855987 0.0345815 0.001" pos="-0.22055 -0.648694 0.766215" quat="0.394895 0.349089 -0.148146 0.836808" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110441 0.0386454 0.001" pos="0.23723 -0.348218 0.436556" quat="0.830194 -0.197409 0.458774 0.247655" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0940041 0.0298366 0.001" pos="0.288545 -0.343176 0.562958" quat="0.934306 -0.266405 0.118537 0.205059" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0685216 0.0251036 0.001" pos="-0.27411 -0.629964 0.647399" quat="0.314662 0.0591113 -0.0124713 -0.947279" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0948313 0.0310844 0.001" pos="-0.182824 -0.283267 0.574522" quat="-0.0911732 0.302458 0.463899 0.82765" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0820166 0.0345976 0.001" pos="-0.172637 -0.503928 0.802359" quat="0.266833 -0.0882203 -0.42113 0.862361" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0867833 0.0299621 0.001" pos="-0.0352167 -0.404151 0.786621" quat="0.610121 0.0920782 0.0568643 0.784882" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0916948 0.03824 0.001" pos="0.107005 -0.391605 0.668189" quat="0.368733 -0.277496 -0.484746 -0.743003" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0559129 0.023232 0.001" pos="0.241382 -0.36913 0.62739" quat="0.960394 -0.196806 -0.0897204 -0.175674" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0528231 0.023326 0.001" pos="-0.263504 -0.547631 0.704585" quat="0.46513 0.10125 -0.0120238 0.879351" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0548834 0.0221549 0.001" pos="-0.119008 -0.619717 0.792335" quat="0.509968 0.197879 -0.26614 -0.793692" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0995743 0.0365797 0.001" pos="0.245675 -0.288975 0.430608" quat="0.863861 0.0160628 0.472159 0.174791" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0675034 0.0271743 0.001" pos="-0.220669 -0.724219 0.633748" quat="0.326132 0.185403 0.451033 -0.809835" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0454373 0.0191537 0.001" pos="0.169361 -0.345059 0.655937" quat="0.388433 0.278592 -0.271087 0.835475" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.122846 0.0497446 0.001" pos="0.16361 -0.245807 0.625095" quat="0.972981 -0.0372526 -0.135062 0.183517" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0563165 0.0199687 0.001" pos="0.201802 -0.350919 0.484034" quat="0.819254 -0.138484 0.454667 0.320816" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120797 0.05 0.001" pos="0.0839335 -0.274436 0.638354" quat="0.730632 0.143979 0.0698081 0.663757" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.115232 0.0436966 0.001" pos="0.104329 -0.705248 0.8623" quat="-0.0151164 0.522378 0.208921 0.826586" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11718 0.0446955 0.001" pos="0.283042 -0.253713 0.427696" quat="0.815758 -0.358899 0.328828 0.312414" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107654 0.0478692 0.001" pos="-0.179616 -0.725245 0.784038" quat="0.0711381 -0.604975 -0.068976 -0.790055" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0504611 0.0220887 0.001" pos="-0.14438 -0.751106 0.665208" quat="0.733788 -0.0689239 0.139926 -0.661231" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0584917 0.020286 0.001" pos="0.205767 -0.771008 0.708679" quat="0.905455 -0.105825 0.26021 -0.318186" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0726616 0.0236172 0.001" pos="-0.118293 -0.268539 0.427464" quat="0.365648 -0.474748 0.130022 0.789943" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102473 0.0456137 0.001" pos="-0.154604 -0.243772 0.422535" quat="0.36787 -0.341128 0.262004 0.824413" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0749011 0.0280579 0.001" pos="-0.263764 -0.520737 0.625675" quat="0.334687 -0.160907 -0.204274 0.90574" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.112142 0.0351558 0.001" pos="-0.175067 -0.250832 0.409635" quat="0.215312 -0.403629 0.0801302 0.885609" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.106552 0.0325859 0.001" pos="-0.0124563 -0.610828 0.818742" quat="0.676855 -0.30665 -0.145066 -0.653291" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0648712 0.0220689 0.001" pos="0.289425 -0.644545 0.637903" quat="0.907462 -0.38004 0.152286 0.0942969" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.119891 0.05 0.001" pos="0.212703 -0.381091 0.5184" quat="0.909781 -0.326718 0.250492 -0.0529895" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.06528 0.0278326 0.001" pos="0.0156984 -0.481736 0.750435" quat="0.781049 -0.434944 -0.302403 0.330663" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108285 0.0465924 0.001" pos="-0.177321 -0.573541 0.763702" quat="0.778411 0.062219 -0.546509 0.302544" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0764313 0.0268691 0.001" pos="0.104722 -0.2484 0.555404" quat="0.917995 0.0842075 0.198372 0.332931" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0634731 0.0224229 0.001" pos="0.160945 -0.372357 0.543804" quat="0.936297 0.243986 0.145834 -0.206281" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0983069 0.0341294 0.001" pos="0.0300513 -0.807735 0.705896" quat="0.500377 0.16405 -0.0586442 -0.848098" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0871735 0.039222 0.001" pos="0.146076 -0.402801 0.646815" quat="0.854444 -0.00363778 -0.394589 -0.337951" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0480197 0.0195872 0.001" pos="0.122004 -0.74457 0.789487" quat="0.856046 -0.241691 -0.455269 -0.0387392" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0474243 0.0152887 0.001" pos="0.0144618 -0.603617 0.768551" quat="0.822777 -0.287809 0.201692 -0.446682" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0760459 0.0304092 0.001" pos="-0.0247771 -0.496026 0.590318" quat="0.415277 -0.258411 0.217625 -0.844635" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0853233 0.0350831 0.001" pos="0.156509 -0.797053 0.685581" quat="0.806162 0.399844 -0.120975 -0.419037" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0564462 0.0188773 0.001" pos="0.181854 -0.272426 0.576963" quat="0.538099 0.375396 -0.173741 0.734399" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0902852 0.0301384 0.001" pos="-0.098643 -0.283081 0.600723" quat="0.58661 0.307677 -0.491275 0.565573" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0608423 0.0210363 0.001" pos="-0.170602 -0.281255 0.533733" quat="0.102316 0.177749 -0.187923 0.960532" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0841397 0.0266156 0.001" pos="0.167706 -0.801938 0.736332" quat="0.829549 -0.462012 0.107661 -0.294624" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0464388 0.0207589 0.001" pos="0.236016 -0.647803 0.702745" quat="0.889727 -0.0470666 -0.314732 0.327284" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.112001 0.0445689 0.001" pos="0.296742 -0.378555 0.634681" quat="0.985354 0.0669561 -0.10544 -0.116093" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0476485 0.0179151 0.001" pos="-0.0684646 -0.287023 0.454201" quat="0.552565 -0.566849 -0.00254162 0.611022" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0959285 0.0382868 0.001" pos="-0.189328 -0.286699 0.463469" quat="0.121755 -0.192166 0.0582038 0.972039" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0760006 0.0341767 0.001" pos="0.045319 -0.567865 0.752466" quat="0.912871 0.271298 -0.164388 -0.256985" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0808725 0.0288318 0.001" pos="-0.239355 -0.70245 0.687327" quat="0.0930337 0.121765 0.0712287 0.985619" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.123326 0.0405373 0.001" pos="0.114497 -0.323249 0.65862" quat="0.913707 0.0346902 -0.114756 0.388287" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0674159 0.0244102 0.001" pos="0.074127 -0.536635 0.799239" quat="0.990847 -0.058744 0.0279012 0.11829" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.094655 0.0340323 0.001" pos="0.0898377 -0.606552 0.788213" quat="0.729135 -0.636155 0.216981 -0.128792" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0763351 0.0245807 0.001" pos="0.0643498 -0.548906 0.774024" quat="0.970752 0.0182334 -0.0491775 -0.234285" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0426611 0.015 0.001" pos="0.0916985 -0.30916 0.627249" quat="0.334741 0.53046 0.03658 0.777961" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.122192 0.0419533 0.001" pos="0.282587 -0.255106 0.631453" quat="0.809177 0.227334 -0.383687 0.382539" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.107964 0.0398116 0.001" pos="0.110169 -0.71817 0.762064" quat="0.178739 -0.273229 -0.267332 -0.906605" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124506 0.0465473 0.001" pos="0.146984 -0.644051 0.805638" quat="0.105596 0.519773 0.204617 0.822689" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0657898 0.0253465 0.001" pos="-0.154356 -0.268504 0.448485" quat="0.20061 -0.361122 0.114701 0.903433" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0460376 0.015 0.001" pos="-0.0491536 -0.459295 0.753999" quat="0.546362 -0.111986 -0.308217 0.770681" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.079412 0.0331774 0.001" pos="0.14186 -0.400304 0.67589" quat="0.214369 -0.43641 -0.153119 -0.860318" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.101846 0.0359011 0.001" pos="0.181046 -0.309444 0.604938" quat="0.971427 -0.0488218 0.0704912 0.221308" material="leaf"/>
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
    <body name="avocado" pos="0.0264809 -0.364728 0.601512" quat="0.99776 0.0106334 0.0660446 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188229 0.0188229 0.0203305" pos="0 0 -0.00573315" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135055 0.0135055 0.0185242" pos="0 0 0.00753949" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0240637 -0.00044666 -0.000530977 0.0522759" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00044666 -0.000530977 0.0522759 -0.00178664 -0.00212391 0.0804881" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00178664 -0.00212391 0.0804881 -0.00401994 -0.0047788 0.1087" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00766029 -0.023338 0.585033" xyaxes="-0.99242 -0.122896 0 0.00254349 -0.0205394 0.999786" fovy="69.4"/>
  </worldbody>
</mujoco>
