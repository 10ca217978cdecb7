<mujoco model="hard-v2-256">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.319125" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.319125 0.100675 -0.46295 0.4937" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.100675 -0.46295 0.4937 0.211116 -0.435416 0.544616" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.211116 -0.435416 0.544616 0.26574 -0.376726 0.595411" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.211116 -0.435416 0.544616 0.248529 -0.396838 0.612082" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.100675 -0.46295 0.4937 0.156533 -0.351322 0.584565" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.156533 -0.351322 0.584565 0.157168 -0.33787 0.589152" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.156533 -0.351322 0.584565 0.161619 -0.339322 0.602317" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.156533 -0.351322 0.584565 0.161724 -0.338474 0.588473" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.100675 -0.46295 0.4937 0.116642 -0.383418 0.600194" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.116642 -0.383418 0.600194 0.1597 -0.350595 0.66595" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.116642 -0.383418 0.600194 0.0985414 -0.336844 0.642924" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.116642 -0.383418 0.600194 0.126204 -0.3527 0.697406" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.319125 -0.0631205 -0.502805 0.465978" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0631205 -0.502805 0.465978 -0.142094 -0.466672 0.520746" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.142094 -0.466672 0.520746 -0.160901 -0.427333 0.585796" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.142094 -0.466672 0.520746 -0.189667 -0.466691 0.565378" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.142094 -0.466672 0.520746 -0.183147 -0.410496 0.556102" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0631205 -0.502805 0.465978 -0.0830563 -0.411017 0.548125" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0830563 -0.411017 0.548125 -0.0764529 -0.331312 0.589615" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0830563 -0.411017 0.548125 -0.0730831 -0.35436 0.602335" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0631205 -0.502805 0.465978 -0.124701 -0.413059 0.532625" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.124701 -0.413059 0.532625 -0.191241 -0.359796 0.566338" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.124701 -0.413059 0.532625 -0.165168 -0.34179 0.543795" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.319125 0.0455448 -0.621134 0.509746" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0455448 -0.621134 0.509746 0.0839499 -0.7618 0.610847" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0839499 -0.7618 0.610847 0.122648 -0.866624 0.645842" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0839499 -0.7618 0.610847 0.114944 -0.7971 0.736567" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0839499 -0.7618 0.610847 0.142986 -0.855331 0.666491" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0455448 -0.621134 0.509746 0.0634163 -0.586701 0.647781" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0634163 -0.586701 0.647781 0.0701439 -0.518008 0.7224" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0634163 -0.586701 0.647781 0.100559 -0.542953 0.72571" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0634163 -0.586701 0.647781 0.0516864 -0.532827 0.715232" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.0701439 -0.518008 0.7224 -0.0219377 -0.366123 0.672782" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.097233 0.0415201 0.001" pos="-0.207649 -0.569886 0.605674" quat="0.481446 -0.433705 0.269025 -0.712556" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.055276 0.0197176 0.001" pos="-0.17784 -0.318637 0.481779" quat="0.232195 -0.570017 -0.0648398 0.78547" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.114136 0.0433668 0.001" pos="0.0472684 -0.241121 0.573037" quat="0.482928 -0.26126 0.112272 0.828202" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0645848 0.0281509 0.001" pos="0.310943 -0.435362 0.579036" quat="0.908556 0.372035 -0.128295 -0.140201" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0874021 0.0370575 0.001" pos="-0.153699 -0.487523 0.668327" quat="0.71503 -0.154571 -0.453538 -0.509061" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0636772 0.0192986 0.001" pos="-0.223144 -0.350932 0.500737" quat="0.0663699 -0.263334 0.0758331 0.959427" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0429962 0.0186826 0.001" pos="0.108133 -0.898368 0.666897" quat="0.479856 -0.00429654 -0.0598665 -0.875292" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100156 0.0353486 0.001" pos="0.179175 -0.314638 0.586545" quat="0.534945 0.0591 -0.00565418 0.842798" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0474743 0.0158742 0.001" pos="0.123012 -0.882515 0.702833" quat="0.720015 -0.00246168 -0.652148 -0.237224" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0783616 0.0342659 0.001" pos="0.304505 -0.367063 0.546552" quat="0.907832 0.252446 0.267543 0.201326" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.115468 0.0420457 0.001" pos="0.19516 -0.242335 0.688087" quat="0.874215 -0.00347467 0.0389254 0.483965" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0804122 0.0323462 0.001" pos="0.188475 -0.529946 0.696916" quat="0.98813 0.0488365 0.118525 0.0846566" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.123949 0.0484984 0.001" pos="-0.17165 -0.361828 0.694058" quat="-0.0599201 0.383085 0.146792 0.910004" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0879324 0.0272029 0.001" pos="-0.154368 -0.32805 0.559428" quat="0.717231 0.131575 0.292103 0.618824" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.112802 0.0479668 0.001" pos="0.110012 -0.387927 0.708654" quat="0.437639 -0.326447 -0.402523 -0.734765" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0512402 0.0229373 0.001" pos="-0.214788 -0.455093 0.503135" quat="0.202569 -0.186233 0.452851 0.848062" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.086276 0.0344811 0.001" pos="0.186986 -0.576615 0.696487" quat="0.992409 0.0837257 -5.61675e-05 -0.0900792" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0771289 0.0317138 0.001" pos="0.0576277 -0.469431 0.702208" quat="0.517749 -0.241305 -0.341715 0.746283" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.070765 0.0258791 0.001" pos="-0.251145 -0.403065 0.537923" quat="0.186352 0.0770262 0.192639 -0.960328" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.06435 0.0220118 0.001" pos="0.23373 -0.378811 0.661497" quat="0.933934 0.306996 -0.0293619 -0.180717" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0819753 0.0316547 0.001" pos="0.0810861 -0.469986 0.65081" quat="0.779964 -0.122236 0.122999 0.60132" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0911268 0.0273915 0.001" pos="0.0174032 -0.442729 0.671551" quat="0.44245 -0.376818 -0.213179 0.785367" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0479934 0.0184867 0.001" pos="0.141117 -0.405194 0.726468" quat="0.718518 -0.32491 -0.0953295 -0.607518" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.055318 0.0211109 0.001" pos="-0.013886 -0.331501 0.603842" quat="0.963857 -0.161839 -0.188451 0.0962993" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0475814 0.0179747 0.001" pos="-0.123556 -0.293335 0.57363" quat="0.320466 -0.14481 -0.0243478 0.935809" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114986 0.0443987 0.001" pos="0.238704 -0.784485 0.715937" quat="0.997288 -0.0686057 -0.0163941 0.0209857" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.116389 0.0471363 0.001" pos="0.167643 -0.786434 0.751151" quat="0.847519 -0.0679387 -0.52576 0.0259298" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0634506 0.0273659 0.001" pos="-0.139682 -0.296847 0.569795" quat="0.319227 0.0309101 0.365189 0.873942" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0683007 0.0242102 0.001" pos="-0.223526 -0.390687 0.569378" quat="0.514554 0.17889 0.233371 0.805463" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0933698 0.0384857 0.001" pos="0.0272957 -0.472366 0.760736" quat="0.337967 0.228487 0.107176 0.906689" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0463192 0.015 0.001" pos="0.181448 -0.374333 0.676898" quat="0.955821 0.254559 -0.136589 -0.0542985" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0459132 0.015 0.001" pos="-0.10811 -0.331572 0.635121" quat="0.232852 0.44006 -0.234771 0.834871" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.122659 0.05 0.001" pos="-0.111801 -0.314093 0.536675" quat="0.806191 0.0206758 0.116183 0.579767" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0693638 0.023866 0.001" pos="0.186193 -0.755884 0.748642" quat="0.963215 0.0373875 -0.0937227 0.249068" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0808702 0.0341093 0.001" pos="0.18784 -0.417616 0.721111" quat="0.903048 -0.120431 -0.183882 -0.369038" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.111188 0.0435329 0.001" pos="0.223112 -0.864524 0.708404" quat="0.916608 0.281782 -0.281768 0.0321659" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112378 0.045178 0.001" pos="-0.279343 -0.381985 0.48641" quat="0.00225313 0.294666 -0.105395 -0.949768" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0491193 0.0178605 0.001" pos="0.0017642 -0.583373 0.684785" quat="0.0603213 -0.185053 0.00279468 -0.980872" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.12111 0.0498454 0.001" pos="0.28662 -0.273301 0.513904" quat="0.693275 -0.342469 0.093632 0.62715" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0905025 0.0391616 0.001" pos="0.0470969 -0.460141 0.703625" quat="0.543771 0.08901 0.108087 0.827471" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0951824 0.0308393 0.001" pos="-0.268614 -0.492347 0.498645" quat="0.0900073 0.267831 -0.114742 -0.952365" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.079257 0.0283312 0.001" pos="-0.145156 -0.347436 0.662684" quat="0.0236908 0.342223 0.0423591 0.938365" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0689839 0.0230953 0.001" pos="-0.184092 -0.36602 0.490205" quat="0.578223 -0.288497 0.196125 0.737538" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0848947 0.0268148 0.001" pos="0.210044 -0.302322 0.591375" quat="0.543332 0.047478 -0.0200826 0.837934" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0816352 0.0257036 0.001" pos="-0.157827 -0.413014 0.630823" quat="0.738281 0.221127 -0.400066 0.495975" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.106686 0.0396543 0.001" pos="0.202454 -0.317766 0.671975" quat="0.225076 0.474302 0.198842 0.827551" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0609592 0.0210529 0.001" pos="-0.119295 -0.368292 0.572099" quat="0.865609 -0.0690188 -0.014598 0.495726" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0766464 0.0241446 0.001" pos="-0.00552866 -0.487852 0.689655" quat="0.315033 -0.0320702 0.00841786 0.948501" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0452363 0.0185233 0.001" pos="-0.125215 -0.378822 0.587071" quat="0.883473 -0.125265 -0.0750948 0.445135" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0991735 0.0398715 0.001" pos="-0.214436 -0.396507 0.65505" quat="-0.0209883 -0.533448 0.16383 -0.829549" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.04571 0.0159352 0.001" pos="-0.213573 -0.449593 0.604899" quat="0.220208 -0.122136 -0.237984 -0.938059" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0598177 0.0189019 0.001" pos="0.063796 -0.31457 0.705854" quat="0.2825 0.0807299 -0.0491232 0.954601" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.117022 0.0405809 0.001" pos="0.0628515 -0.254375 0.619514" quat="0.352554 0.0592053 -0.0464793 0.93276" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0942691 0.0327525 0.001" pos="0.137241 -0.245518 0.66192" quat="0.589292 0.254763 0.297981 0.706427" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0884883 0.0304767 0.001" pos="0.0892547 -0.886946 0.693808" quat="0.46575 0.460791 -0.541956 -0.526339" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0668317 0.0211883 0.001" pos="0.0705402 -0.470766 0.712878" quat="0.58727 0.026548 0.0663187 0.806232" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0706985 0.0265971 0.001" pos="0.14884 -0.27942 0.625024" quat="0.732071 -0.0118493 0.107866 0.67253" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0770741 0.0344018 0.001" pos="0.146453 -0.274974 0.523572" quat="0.549054 -0.34002 0.182844 0.741279" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117372 0.0486585 0.001" pos="0.122569 -0.938318 0.539618" quat="0.718364 -0.0326982 0.555612 -0.417347" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.106627 0.0382098 0.001" pos="-0.183228 -0.28653 0.589651" quat="0.253789 0.0426663 0.0337134 0.96573" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0826047 0.0323292 0.001" pos="0.118007 -0.931175 0.572778" quat="0.680538 0.11443 0.455403 -0.562479" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0848521 0.0261378 0.001" pos="0.198646 -0.866642 0.591197" quat="0.843242 0.378198 0.224131 -0.309314" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0882884 0.0362947 0.001" pos="0.181962 -0.598816 0.731786" quat="0.928763 -0.264712 -0.0461241 -0.255341" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.118424 0.038306 0.001" pos="-0.100934 -0.389107 0.728108" quat="0.264783 -0.570542 -0.127662 -0.76686" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0507316 0.0201261 0.001" pos="-0.243526 -0.390529 0.553492" quat="0.143404 0.138159 -0.401246 -0.894063" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.079002 0.0292058 0.001" pos="0.218488 -0.356679 0.714847" quat="0.813317 -0.573914 -0.0638874 -0.0711091" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.119321 0.0465172 0.001" pos="0.0997938 -0.234354 0.646971" quat="0.641677 -0.0786023 -0.0578738 0.760738" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0700879 0.0262484 0.001" pos="-0.0344044 -0.289884 0.562501" quat="0.850146 -0.0673747 0.23852 0.464566" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118071 0.0388415 0.001" pos="-0.281355 -0.384471 0.556989" quat="0.172091 -0.100061 -0.0945384 0.975415" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0526675 0.0160798 0.001" pos="0.0952795 -0.475411 0.679989" quat="0.763449 -0.334889 0.033898 0.551222" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112901 0.0391095 0.001" pos="0.185335 -0.886623 0.686217" quat="0.899236 0.0202565 0.0564045 -0.433339" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0959638 0.0319869 0.001" pos="0.0787953 -0.584129 0.799597" quat="0.458675 -0.581726 -0.171935 -0.649346" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0422311 0.0151228 0.001" pos="0.104607 -0.531718 0.725371" quat="0.93552 -0.257089 -0.237401 0.0484611" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.068259 0.0281132 0.001" pos="0.0760554 -0.743868 0.787421" quat="0.495511 0.144672 -0.394345 0.760284" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0631792 0.0230243 0.001" pos="-0.235585 -0.528405 0.551418" quat="0.359523 0.277621 -0.375507 -0.807876" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0779779 0.0314592 0.001" pos="-0.238165 -0.426931 0.54079" quat="0.200611 -0.0277913 0.292423 -0.934597" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0604692 0.0185932 0.001" pos="0.270293 -0.387427 0.508247" quat="0.897089 -0.0780461 0.32791 0.285684" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0987669 0.0353641 0.001" pos="-0.237397 -0.433922 0.650834" quat="0.00249882 -0.501839 0.174424 -0.847188" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0928074 0.0313839 0.001" pos="0.362736 -0.38136 0.552651" quat="0.978213 0.0880914 0.186635 -0.0225227" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.046432 0.0172941 0.001" pos="0.00539475 -0.514187 0.682827" quat="0.269 -0.155766 -0.133185 0.941083" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0766335 0.0313948 0.001" pos="0.0570353 -0.293904 0.709876" quat="0.314838 0.153155 0.226073 0.909017" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11273 0.0351702 0.001" pos="0.0758171 -0.917806 0.744567" quat="0.297667 -0.495142 0.00745077 -0.816194" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0430677 0.0191318 0.001" pos="-0.124804 -0.443035 0.627387" quat="0.810362 -0.386194 -0.317671 -0.305372" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0635352 0.0276368 0.001" pos="0.0441168 -0.462053 0.682603" quat="0.661265 -0.117236 0.179825 0.718782" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.118837 0.05 0.001" pos="0.0599779 -0.921817 0.738039" quat="0.469654 -0.261266 -0.351055 -0.766763" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121001 0.0416893 0.001" pos="0.203657 -0.257388 0.676593" quat="0.93829 -0.077877 -0.156684 0.298323" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11341 0.0414684 0.001" pos="0.126414 -0.419619 0.665508" quat="0.770339 -0.35684 0.0191658 0.528087" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.122179 0.0496526 0.001" pos="0.154484 -0.459654 0.636686" quat="0.766569 -0.420134 -0.0274483 0.484877" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0614398 0.0274805 0.001" pos="0.0333111 -0.356842 0.615885" quat="0.0509819 0.0101263 0.382301 0.922575" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0965002 0.0366323 0.001" pos="0.0962349 -0.685423 0.731704" quat="0.520275 0.46753 0.106516 0.706672" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0905213 0.029987 0.001" pos="0.109692 -0.882825 0.736182" quat="0.636748 -0.270235 -0.513294 -0.50799" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0888792 0.0360952 0.001" pos="0.177879 -0.869853 0.70559" quat="0.795152 0.438967 -0.142126 -0.393499" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0469463 0.020065 0.001" pos="0.116857 -0.480161 0.707472" quat="0.883204 0.311439 0.229816 0.264842" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.112511 0.0442262 0.001" pos="0.196108 -0.909964 0.555382" quat="0.894831 -0.00396298 0.38459 -0.22661" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0484093 0.0185825 0.001" pos="0.146644 -0.297287 0.654847" quat="0.931476 -0.107952 -0.137889 0.318881" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0425754 0.0182437 0.001" pos="0.122637 -0.845617 0.687548" quat="0.606614 -0.4985 -0.352297 -0.509317" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0691291 0.0286168 0.001" pos="0.147633 -0.912237 0.579714" quat="0.499599 0.631582 0.038758 -0.591611" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0993485 0.032332 0.001" pos="0.229206 -0.800323 0.679301" quat="0.968217 -0.179748 -0.160551 0.0668548" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0519086 0.0198001 0.001" pos="0.0643972 -0.83728 0.720431" quat="0.391464 -0.165555 0.0842435 -0.901249" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0487986 0.015 0.001" pos="0.140547 -0.576904 0.67239" quat="0.994378 0.0863397 0.0297737 -0.0535818" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.101477 0.0334959 0.001" pos="-0.275774 -0.431616 0.500547" quat="0.190207 -0.223643 0.132048 0.946767" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0869929 0.0263004 0.001" pos="0.0740401 -0.886394 0.71503" quat="0.443168 -0.350821 -0.264717 -0.781314" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.104658 0.03867 0.001" pos="0.00950102 -0.315634 0.57455" quat="0.141053 -0.247192 -0.334487 0.898398" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0801269 0.0265368 0.001" pos="0.104265 -0.889084 0.726936" quat="0.673399 0.057049 -0.0644441 -0.734252" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0416603 0.015 0.001" pos="0.137568 -0.302437 0.6778" quat="0.704827 0.341311 0.317149 0.534923" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0791839 0.031945 0.001" pos="0.221264 -0.291305 0.626861" quat="0.909061 0.0500153 0.243213 0.334596" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.103442 0.0405809 0.001" pos="0.155706 -0.577035 0.758544" quat="0.901406 0.251467 -0.352219 -0.013129" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0619477 0.0214417 0.001" pos="-0.220401 -0.396283 0.569755" quat="0.503414 -0.216492 -0.377503 0.746457" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0533936 0.019585 0.001" pos="0.181013 -0.870375 0.619007" quat="0.961379 0.1825 0.147778 -0.143549" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.114208 0.0389443 0.001" pos="0.158741 -0.255405 0.489553" quat="0.695265 -0.0711617 0.498033 0.513328" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0503476 0.0153108 0.001" pos="0.215305 -0.327752 0.640326" quat="0.953044 0.131007 0.226645 0.15224" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0794841 0.0348874 0.001" pos="0.0829447 -0.319422 0.650681" quat="-0.0250142 0.288246 0.439531 0.850354" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.124054 0.05 0.001" pos="0.0839312 -0.919903 0.684958" quat="0.657363 -0.063371 0.0603897 -0.748472" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.124867 0.0482877 0.001" pos="0.0159995 -0.401516 0.71975" quat="0.375052 -0.182802 -0.589172 -0.69195" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.103608 0.0422738 0.001" pos="0.172844 -0.460421 0.7081" quat="0.885675 0.38538 0.157508 0.205559" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.106849 0.0381644 0.001" pos="0.335164 -0.376015 0.534125" quat="0.960129 0.12578 0.198657 0.151216" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.115229 0.0437027 0.001" pos="0.241336 -0.81778 0.725071" quat="0.98387 0.155143 0.00278967 -0.0890137" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0511032 0.0198497 0.001" pos="0.0604219 -0.353777 0.675092" quat="0.080769 0.166818 0.0922222 0.978337" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0560373 0.0236301 0.001" pos="0.226568 -0.325972 0.563571" quat="0.978419 -0.0449334 0.172065 0.105219" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.100495 0.0319994 0.001" pos="0.211948 -0.438862 0.71325" quat="0.573791 -0.111342 -0.676305 -0.448306" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.119095 0.0416129 0.001" pos="-0.00572164 -0.247197 0.512783" quat="0.856492 -0.173657 0.249962 0.416873" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.123586 0.0377585 0.001" pos="0.143762 -0.218533 0.589919" quat="0.568749 -0.578949 -0.229375 0.537336" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0506657 0.0154972 0.001" pos="-0.0807222 -0.297298 0.570751" quat="0.598619 -0.288945 0.0416898 0.745941" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0877235 0.0317029 0.001" pos="0.0532907 -0.450721 0.659192" quat="0.551861 -0.436327 -0.182887 0.686747" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0453073 0.0152036 0.001" pos="0.264477 -0.45593 0.606716" quat="0.793401 -0.402569 -0.0777663 -0.449896" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.107602 0.0378971 0.001" pos="0.0557039 -0.927107 0.719227" quat="0.398576 -0.291517 -0.164626 -0.853846" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0518058 0.0189272 0.001" pos="0.100204 -0.539619 0.760651" quat="0.906266 -0.204472 -0.344879 -0.133908" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.12305 0.05 0.001" pos="0.0395682 -0.594669 0.833532" quat="0.179437 -0.512527 0.0354711 -0.838964" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0475635 0.0188274 0.001" pos="-0.191789 -0.417891 0.520494" quat="0.414109 -0.173671 -0.141308 0.882261" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.115229 0.05 0.001" pos="-0.2507 -0.508096 0.61113" quat="0.182838 -0.292002 0.230383 -0.910071" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0928517 0.032507 0.001" pos="0.0659825 -0.581188 0.810567" quat="0.727446 -0.19261 -0.491505 -0.438345" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0995076 0.0337081 0.001" pos="0.222296 -0.787684 0.638313" quat="0.98898 -0.135042 -0.0260356 0.0548132" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0687124 0.0239607 0.001" pos="0.30155 -0.356673 0.526952" quat="0.789687 -0.436327 0.184534 0.389822" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0868427 0.0272893 0.001" pos="0.245124 -0.301665 0.625553" quat="0.93532 0.23874 -0.13384 0.224203" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0427095 0.0173573 0.001" pos="0.0467714 -0.317136 0.626742" quat="0.192585 -0.119881 0.126933 0.965623" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0892717 0.0285358 0.001" pos="-0.168868 -0.303108 0.603863" quat="0.212409 0.136178 0.0943986 0.96303" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0951609 0.030244 0.001" pos="0.0847133 -0.351424 0.736654" quat="0.146193 0.444472 -0.190641 0.862976" material="leaf"/>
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
    <body name="avocado" pos="-0.0283743 -0.370976 0.556484" quat="0.994387 -0.00242919 0.105774 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215699 0.0215699 0.030997" pos="0 0 -0.00330078" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018904 0.018904 0.029957" pos="0 0 0.00434076" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0322978 -0.00201941 0.000476432 0.0598893" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00201941 0.000476432 0.0598893 -0.00807763 0.00190573 0.0874807" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00807763 0.00190573 0.0874807 -0.0181747 0.00428789 0.115072" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0199055 -0.0400378 0.581882" xyaxes="-0.979779 0.200082 0 -0.0060489 -0.0296208 0.999543" fovy="69.4"/>
  </worldbody>
</mujoco>
