<mujoco model="hard-v2-092">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.338178" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.338178 0.0185605 -0.46106 0.525576" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0185605 -0.46106 0.525576 -0.0332686 -0.384141 0.603299" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0332686 -0.384141 0.603299 -0.0287171 -0.327686 0.660347" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0332686 -0.384141 0.603299 -0.0763532 -0.364843 0.673467" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0332686 -0.384141 0.603299 -0.091761 -0.347625 0.644405" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0185605 -0.46106 0.525576 0.0900862 -0.388675 0.619801" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0900862 -0.388675 0.619801 0.113235 -0.340086 0.707491" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0900862 -0.388675 0.619801 0.151631 -0.358322 0.669474" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0185605 -0.46106 0.525576 0.0374244 -0.364287 0.59765" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0374244 -0.364287 0.59765 0.0630156 -0.284279 0.623631" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0374244 -0.364287 0.59765 0.0184363 -0.310407 0.650045" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0374244 -0.364287 0.59765 0.042014 -0.269423 0.610024" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.338178 -0.131272 -0.477884 0.595179" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.131272 -0.477884 0.595179 -0.201564 -0.35197 0.719014" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.201564 -0.35197 0.719014 -0.235456 -0.320256 0.854855" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.201564 -0.35197 0.719014 -0.235844 -0.324988 0.845042" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.201564 -0.35197 0.719014 -0.255731 -0.325978 0.832452" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.131272 -0.477884 0.595179 -0.280861 -0.476033 0.718864" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.280861 -0.476033 0.718864 -0.39958 -0.503551 0.773308" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.280861 -0.476033 0.718864 -0.408727 -0.482275 0.758073" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.280861 -0.476033 0.718864 -0.353693 -0.516902 0.830946" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.131272 -0.477884 0.595179 -0.27972 -0.353475 0.725203" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.27972 -0.353475 0.725203 -0.30198 -0.300311 0.784114" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.27972 -0.353475 0.725203 -0.366931 -0.332944 0.800877" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.338178 -0.0354631 -0.614725 0.536453" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0354631 -0.614725 0.536453 -0.0753924 -0.61877 0.676401" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0753924 -0.61877 0.676401 -0.0742699 -0.610197 0.779074" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0753924 -0.61877 0.676401 -0.154561 -0.642784 0.749365" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0354631 -0.614725 0.536453 -0.165457 -0.667416 0.633529" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.165457 -0.667416 0.633529 -0.252177 -0.724549 0.668652" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.165457 -0.667416 0.633529 -0.223133 -0.687091 0.731484" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.338178 0.0490691 -0.563565 0.507745" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0490691 -0.563565 0.507745 0.0453756 -0.606208 0.627333" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0453756 -0.606208 0.627333 0.0590969 -0.600195 0.715822" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0453756 -0.606208 0.627333 0.0102743 -0.634011 0.694939" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0453756 -0.606208 0.627333 0.0287202 -0.66471 0.689878" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0490691 -0.563565 0.507745 0.111816 -0.533148 0.605329" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.111816 -0.533148 0.605329 0.136753 -0.511266 0.687541" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.111816 -0.533148 0.605329 0.182285 -0.541978 0.648557" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.111816 -0.533148 0.605329 0.178921 -0.519819 0.638741" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0490691 -0.563565 0.507745 0.0550875 -0.566922 0.643714" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.0550875 -0.566922 0.643714 0.0635077 -0.540495 0.722963" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.0550875 -0.566922 0.643714 0.0693555 -0.600851 0.720307" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0550875 -0.566922 0.643714 0.1024 -0.556738 0.721599" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.338178 0.0643075 -0.484842 0.489725" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0643075 -0.484842 0.489725 0.150466 -0.448883 0.552185" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.150466 -0.448883 0.552185 0.223117 -0.428877 0.571296" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.150466 -0.448883 0.552185 0.228998 -0.43631 0.570255" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.150466 -0.448883 0.552185 0.223267 -0.440634 0.568662" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="0.0643075 -0.484842 0.489725 0.141806 -0.439338 0.533483" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.141806 -0.439338 0.533483 0.176975 -0.425992 0.587257" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.141806 -0.439338 0.533483 0.213755 -0.435798 0.562277" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.141806 -0.439338 0.533483 0.181792 -0.392128 0.533998" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.0069282" fromto="0.0643075 -0.484842 0.489725 0.0808768 -0.410909 0.586369" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.004" fromto="0.0808768 -0.410909 0.586369 0.108874 -0.385714 0.659748" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.004" fromto="0.0808768 -0.410909 0.586369 0.103624 -0.337402 0.625671" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.004" fromto="0.0808768 -0.410909 0.586369 0.114517 -0.343582 0.613913" material="bark"/>
    <geom name="branch_57" type="capsule" size="0.003" fromto="0.0922646 -0.384103 0.628053 0.0365558 -0.354858 0.626554" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0451044 0.0154001 0.001" pos="0.122787 -0.534201 0.730634" quat="0.994993 -0.0559286 -0.0668772 0.0488632" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0892848 0.0278677 0.001" pos="0.18359 -0.268314 0.679665" quat="0.854675 0.326883 0.270514 0.299165" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0628827 0.0223489 0.001" pos="-0.0156023 -0.5609 0.792988" quat="0.902506 -0.249248 -0.181945 0.300425" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0987902 0.0444304 0.001" pos="0.280986 -0.469854 0.663199" quat="0.861243 -0.0429509 -0.468686 -0.191699" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0825644 0.0280918 0.001" pos="0.265416 -0.411407 0.557062" quat="0.954705 0.27035 -0.124295 0.000951576" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11069 0.0364381 0.001" pos="-0.464202 -0.542699 0.669315" quat="0.328638 0.333588 0.131447 -0.873749" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0418061 0.01578 0.001" pos="0.0945746 -0.259688 0.583621" quat="0.858356 0.206474 0.444698 0.151119" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109946 0.0452677 0.001" pos="-0.201898 -0.804148 0.717508" quat="0.665667 -0.256021 0.152448 -0.684178" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.042881 0.0165695 0.001" pos="-0.000774036 -0.583029 0.668349" quat="0.213713 0.170824 -0.0934568 0.957294" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0755563 0.0339895 0.001" pos="-0.0642847 -0.271463 0.621193" quat="0.72287 -0.077052 -0.0156812 0.686496" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113429 0.0390841 0.001" pos="-0.327396 -0.662445 0.738229" quat="0.228658 0.314077 -0.0188244 0.921258" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0804131 0.0287817 0.001" pos="0.259749 -0.357418 0.543101" quat="0.838721 0.00653696 0.160437 0.52035" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.091489 0.0304652 0.001" pos="0.188559 -0.595885 0.726216" quat="0.830611 -0.230933 -0.0794883 -0.500437" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123418 0.0457759 0.001" pos="0.137587 -0.372851 0.68739" quat="0.657522 0.26585 0.264965 0.653285" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0687952 0.0269425 0.001" pos="-0.315633 -0.337797 0.851844" quat="0.0845006 -0.0508297 0.231898 -0.967729" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0650223 0.025587 0.001" pos="0.0398361 -0.524708 0.728281" quat="0.619977 0.0173993 -0.156219 0.768714" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0578501 0.0197633 0.001" pos="0.231547 -0.547309 0.597198" quat="0.875204 -0.319834 0.352835 -0.0850395" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.117237 0.0406214 0.001" pos="-0.412806 -0.446401 0.779435" quat="0.405428 0.189815 -0.435614 -0.780922" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115125 0.0417224 0.001" pos="0.0401482 -0.203399 0.527694" quat="0.470449 -0.446711 0.0432795 0.759772" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0553486 0.0175563 0.001" pos="-0.0448705 -0.394236 0.681466" quat="0.557798 -0.314856 -0.507248 -0.576565" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0905628 0.0402116 0.001" pos="-0.417502 -0.500633 0.847688" quat="0.0479245 -0.576253 0.0940031 -0.810432" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0883015 0.0325838 0.001" pos="-0.207226 -0.751956 0.735459" quat="0.610468 -0.347775 -0.314672 -0.63825" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0812561 0.0253267 0.001" pos="-0.179522 -0.375554 0.85489" quat="0.867866 -0.156343 -0.36603 -0.297299" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0914074 0.0355344 0.001" pos="0.124827 -0.468687 0.67897" quat="0.883274 -0.16076 -0.0364012 0.438928" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0790367 0.0288145 0.001" pos="0.0508273 -0.512245 0.713853" quat="0.1721 0.234367 -0.476417 0.829747" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0996863 0.0314671 0.001" pos="-0.139277 -0.294289 0.898757" quat="0.959076 0.0343471 -0.238871 0.148104" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.110143 0.0348188 0.001" pos="-0.32851 -0.226698 0.809921" quat="0.453969 -0.0559464 0.0892598 0.884768" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0452729 0.015615 0.001" pos="0.0362824 -0.256752 0.555817" quat="0.529807 -0.422852 0.265829 0.685446" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0814962 0.0244556 0.001" pos="0.213889 -0.432887 0.615685" quat="0.825337 -0.00315409 0.142658 0.546313" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0810333 0.0273059 0.001" pos="0.0763065 -0.262664 0.571908" quat="0.542031 -0.252927 0.148992 0.787421" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0944158 0.0353999 0.001" pos="0.279003 -0.530768 0.566364" quat="0.772977 0.437632 -0.223623 -0.40122" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0592902 0.0231457 0.001" pos="0.173852 -0.325809 0.566522" quat="0.61136 0.269819 -0.0299879 0.743328" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0691841 0.0242684 0.001" pos="-0.41817 -0.549696 0.791813" quat="0.282111 0.0863713 0.393674 -0.870617" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0415782 0.0173468 0.001" pos="0.0858629 -0.33022 0.568577" quat="0.588467 -0.191787 0.248344 0.745151" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0930699 0.0362964 0.001" pos="0.21752 -0.3318 0.583407" quat="0.940549 0.303191 0.152863 0.00868028" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0728069 0.0308485 0.001" pos="-0.43259 -0.578864 0.742515" quat="0.523602 0.194601 0.026776 -0.829008" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114703 0.0380111 0.001" pos="0.0360901 -0.43983 0.706017" quat="0.362017 0.113135 -0.205364 0.902203" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111302 0.0367411 0.001" pos="-0.136595 -0.335206 0.712062" quat="0.0817619 0.266739 -0.17336 0.944517" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.121953 0.0375802 0.001" pos="0.254112 -0.344623 0.477611" quat="0.833114 0.0395104 0.402404 0.3774" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0978599 0.0297327 0.001" pos="0.029391 -0.571913 0.802011" quat="0.947082 0.249561 -0.0562009 0.193896" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0580588 0.0186343 0.001" pos="-0.00418054 -0.605089 0.745529" quat="0.990893 0.0391369 -0.109251 0.0682919" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0542645 0.0236443 0.001" pos="-0.401995 -0.480927 0.801226" quat="0.210444 0.00411371 0.255315 0.943669" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0459749 0.0172875 0.001" pos="-0.398365 -0.451435 0.740254" quat="0.393175 0.00314293 0.281878 0.875185" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.117626 0.0410832 0.001" pos="0.107074 -0.637025 0.784669" quat="0.625261 -0.624959 -0.372088 -0.282887" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0861905 0.0340865 0.001" pos="-0.294259 -0.527731 0.912124" quat="0.874665 0.169216 -0.453456 0.0265533" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0466953 0.0158322 0.001" pos="0.0285214 -0.659934 0.659623" quat="0.470662 -0.360201 0.206211 -0.778594" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0846373 0.0261178 0.001" pos="-0.0637478 -0.29354 0.566842" quat="0.539407 -0.231693 0.048013 0.808117" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110076 0.0458463 0.001" pos="-0.224633 -0.442675 0.85791" quat="0.390316 -0.576556 0.318308 -0.643363" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0815801 0.0328716 0.001" pos="0.237421 -0.50532 0.584513" quat="0.933566 -0.0780374 0.276679 0.214039" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0571461 0.0193149 0.001" pos="0.174483 -0.355199 0.591458" quat="0.705361 -0.0446 -0.121734 0.696891" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0569972 0.0174469 0.001" pos="0.105776 -0.236158 0.613404" quat="0.955216 -0.174272 -0.0664866 0.229719" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106869 0.0416281 0.001" pos="-0.021981 -0.19814 0.618162" quat="0.379757 0.0952353 0.274005 0.878428" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.118718 0.0441918 0.001" pos="-0.310112 -0.638156 0.848245" quat="0.697855 -0.384401 0.165338 -0.581289" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.057907 0.0208679 0.001" pos="-0.0066095 -0.530318 0.712578" quat="0.0815056 0.187493 0.355103 0.912198" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0493036 0.015 0.001" pos="-0.37833 -0.389657 0.817192" quat="0.467622 -0.32089 0.121254 -0.814652" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0584318 0.0183426 0.001" pos="0.248025 -0.42077 0.506865" quat="0.865482 -0.118122 0.430447 0.227385" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0643553 0.0244418 0.001" pos="-0.111409 -0.431035 0.699676" quat="0.526951 -0.037997 -0.254979 -0.809855" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106848 0.0446919 0.001" pos="0.0830214 -0.482071 0.733745" quat="0.769019 -0.0823563 -0.16129 0.613035" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0979768 0.0392259 0.001" pos="-0.418257 -0.589442 0.714336" quat="0.408136 0.361295 -0.213358 -0.810783" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0657186 0.0230549 0.001" pos="-0.0235343 -0.301281 0.577099" quat="0.737197 0.102201 0.40273 0.532827" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0898115 0.0367541 0.001" pos="0.182197 -0.278935 0.664335" quat="0.920412 -0.0419392 0.124842 0.368099" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0782388 0.0332497 0.001" pos="0.255145 -0.385294 0.584598" quat="0.91724 0.271658 -0.253744 0.14313" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0984872 0.0358574 0.001" pos="-0.207908 -0.599661 0.80222" quat="0.725545 0.201655 -0.261759 0.603657" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0628581 0.0231722 0.001" pos="-0.356312 -0.57148 0.771022" quat="0.483943 0.277113 -0.211914 -0.802558" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0761071 0.0290127 0.001" pos="0.136788 -0.592124 0.705968" quat="0.869754 0.415791 -0.240786 -0.112549" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113419 0.0397105 0.001" pos="-0.450989 -0.388393 0.823745" quat="0.447429 0.296028 -0.0466287 0.842616" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.112005 0.0393098 0.001" pos="-0.41767 -0.332407 0.780612" quat="0.0458869 -0.0792106 -0.070607 -0.993295" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.090525 0.0377283 0.001" pos="0.195024 -0.638752 0.682439" quat="0.737248 -0.197743 -0.0638607 -0.642873" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0436765 0.015 0.001" pos="-0.16175 -0.710179 0.719207" quat="0.872551 -0.145046 -0.287502 -0.367366" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0701929 0.024902 0.001" pos="0.0647833 -0.282888 0.64709" quat="0.3171 0.327964 0.264669 0.84961" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0654025 0.0205151 0.001" pos="-0.109907 -0.293297 0.658639" quat="0.539697 -0.0080467 0.15854 0.826757" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0810949 0.0330864 0.001" pos="0.142645 -0.425795 0.648452" quat="0.649193 0.404014 0.368137 0.528958" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.109571 0.0457477 0.001" pos="-0.129145 -0.345316 0.897573" quat="0.788106 -0.537404 -0.201402 -0.222537" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.056169 0.0202869 0.001" pos="-0.182325 -0.286512 0.871881" quat="0.93289 -0.0756033 -0.224135 0.271596" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0651193 0.0213195 0.001" pos="0.0960917 -0.624045 0.764599" quat="0.250224 -0.630886 0.429525 -0.595717" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0891329 0.0282788 0.001" pos="-0.132666 -0.726724 0.806504" quat="0.764148 0.137621 -0.442564 -0.448637" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0727328 0.0295917 0.001" pos="0.0046762 -0.259646 0.583905" quat="0.59072 -0.17372 0.217041 0.757473" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.109737 0.0382786 0.001" pos="0.282521 -0.37807 0.47918" quat="0.887538 0.126247 0.392034 0.20651" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0449611 0.0188166 0.001" pos="-0.24734 -0.373032 0.868658" quat="0.750252 0.0842153 -0.455374 -0.471873" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112579 0.0455657 0.001" pos="-0.195829 -0.586346 0.809583" quat="0.0577502 0.142325 0.271228 0.950181" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0548082 0.0165064 0.001" pos="-0.266471 -0.257001 0.832132" quat="0.644955 0.0843093 0.101944 0.752684" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0778392 0.0235979 0.001" pos="0.116986 -0.229148 0.641276" quat="0.951113 0.0141423 -0.176149 0.253289" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0663694 0.026974 0.001" pos="0.23032 -0.356005 0.593782" quat="0.739777 -0.238124 -0.371514 0.507941" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0630987 0.0255342 0.001" pos="-0.225848 -0.616302 0.755226" quat="0.490281 0.440054 0.17775 0.731014" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.10275 0.0400336 0.001" pos="-0.124967 -0.251794 0.585018" quat="0.450026 -0.392868 -0.133324 0.790794" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0759293 0.0248425 0.001" pos="0.169498 -0.284923 0.667859" quat="0.900783 -0.141054 0.0868506 0.401437" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.12231 0.0404549 0.001" pos="0.0243772 -0.232883 0.585052" quat="0.453519 -0.0758396 0.180744 0.869425" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0437468 0.0174582 0.001" pos="-0.0356498 -0.300345 0.635798" quat="0.133856 -0.0758775 0.0161594 0.98796" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0868153 0.0325586 0.001" pos="0.284155 -0.509147 0.524334" quat="0.893724 0.0163437 0.23661 -0.380796" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0908651 0.0395587 0.001" pos="0.130885 -0.408779 0.675712" quat="0.625958 -0.313885 -0.324691 0.63579" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0876543 0.0305755 0.001" pos="0.186688 -0.591362 0.681738" quat="0.968396 -0.153966 0.136306 -0.141151" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0793139 0.0265351 0.001" pos="0.0856919 -0.687353 0.726845" quat="0.798454 0.12306 -0.249805 -0.533783" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.096409 0.0362144 0.001" pos="-0.0383364 -0.538658 0.690477" quat="0.424387 -0.073022 -0.517536 0.739406" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0773427 0.0313753 0.001" pos="0.025097 -0.263024 0.526502" quat="0.618461 -0.190925 0.510514 0.566064" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0606726 0.0239303 0.001" pos="0.119249 -0.489459 0.71915" quat="0.896325 -0.254769 -0.0729316 0.355494" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0414876 0.0172654 0.001" pos="0.0102342 -0.591693 0.696784" quat="0.106905 -0.203226 -0.0209773 -0.973052" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0830045 0.0355506 0.001" pos="0.0719613 -0.287592 0.555283" quat="0.583253 -0.0261281 0.399804 0.706605" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0475412 0.0154662 0.001" pos="0.049075 -0.627424 0.743082" quat="0.753024 0.489466 -0.335521 0.28426" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120149 0.038956 0.001" pos="0.245321 -0.348051 0.60342" quat="0.763595 0.645007 0.0291112 -0.00644773" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.105652 0.0365404 0.001" pos="-0.464556 -0.471448 0.817021" quat="0.198447 -0.0312767 0.136273 0.970088" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0591373 0.025185 0.001" pos="-0.236463 -0.744889 0.599899" quat="0.274915 0.514012 -0.184878 -0.791223" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0569277 0.0229451 0.001" pos="-0.397581 -0.551723 0.725071" quat="0.446085 0.292281 -0.0379203 -0.845069" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.111993 0.0395251 0.001" pos="0.190926 -0.618559 0.710905" quat="0.856052 0.0893345 -0.259147 -0.438221" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0758836 0.027363 0.001" pos="0.0457903 -0.28622 0.694802" quat="0.39633 0.0638927 0.0159083 0.915744" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.063652 0.0280269 0.001" pos="0.0421266 -0.621238 0.745522" quat="0.74294 -0.0563742 -0.641946 0.181017" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.100417 0.0443184 0.001" pos="-0.30916 -0.616113 0.869611" quat="0.826223 0.101378 -0.262606 -0.487971" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106684 0.0400513 0.001" pos="0.300259 -0.410858 0.535473" quat="0.98343 0.168411 -0.0173771 -0.0648183" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.118601 0.0438012 0.001" pos="-0.0964737 -0.614919 0.852052" quat="0.751566 0.215478 -0.567318 0.258588" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0734606 0.0289392 0.001" pos="-0.366153 -0.600959 0.813532" quat="0.634054 -0.0784784 0.195412 -0.744063" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0914608 0.0356982 0.001" pos="0.131297 -0.466117 0.68209" quat="0.846111 -0.0955561 -0.0136793 0.524192" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0934152 0.0306008 0.001" pos="-0.0167316 -0.420191 0.73423" quat="0.836804 -0.0345121 -0.466254 -0.284913" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0780634 0.0278387 0.001" pos="0.000321288 -0.224168 0.541728" quat="0.375329 -0.368631 0.149988 0.837104" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.116409 0.0459094 0.001" pos="0.043431 -0.249116 0.649048" quat="0.499863 -0.183486 -0.226796 0.815495" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0507407 0.0190329 0.001" pos="0.178699 -0.320041 0.626946" quat="0.829167 -0.283392 0.176543 0.448334" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0933784 0.0353261 0.001" pos="0.238571 -0.510014 0.581768" quat="0.89023 0.203231 -0.143882 -0.381427" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0782639 0.0270914 0.001" pos="-0.231073 -0.779723 0.738856" quat="0.509657 0.444618 -0.526734 -0.514894" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0598104 0.021594 0.001" pos="-0.114066 -0.314747 0.637392" quat="0.430407 0.0130659 0.348865 0.83239" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.113031 0.0439103 0.001" pos="0.142571 -0.443055 0.693745" quat="0.811829 -0.217447 -0.108529 0.530917" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0965977 0.0339767 0.001" pos="0.156266 -0.554434 0.700267" quat="0.89096 0.397081 0.0563768 0.21293" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0929222 0.0328672 0.001" pos="0.220364 -0.514154 0.555481" quat="0.924176 -0.16984 0.298928 0.166422" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0863822 0.0356347 0.001" pos="-0.0686418 -0.267629 0.665117" quat="0.565307 0.417929 0.387531 0.596308" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0545566 0.019871 0.001" pos="-0.0147189 -0.279907 0.615543" quat="0.755957 -0.189265 0.164075 0.604804" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0964596 0.0424203 0.001" pos="0.183485 -0.25923 0.67666" quat="0.869841 0.241897 0.255224 0.34601" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.113399 0.0470316 0.001" pos="0.118984 -0.206834 0.689801" quat="0.885167 -0.128651 -0.385038 0.22732" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.115235 0.0460988 0.001" pos="-0.332818 -0.617567 0.721636" quat="0.259 -0.108707 -0.243642 0.9283" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0512708 0.0162279 0.001" pos="0.191262 -0.475781 0.676817" quat="0.938942 -0.181517 0.0181911 0.291735" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0710228 0.0287436 0.001" pos="0.102291 -0.671943 0.735481" quat="0.861123 0.0976147 -0.18521 -0.463287" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.10929 0.0412956 0.001" pos="0.0254297 -0.556562 0.819187" quat="-0.0135902 0.436089 0.0296521 0.899312" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0857241 0.0312996 0.001" pos="0.138488 -0.47184 0.668264" quat="0.0822932 -0.549709 0.297841 -0.776105" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.051218 0.0216148 0.001" pos="0.128747 -0.532548 0.731053" quat="0.996288 -0.00474624 -0.0615988 0.059939" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0736867 0.0246045 0.001" pos="-0.246958 -0.693656 0.57706" quat="0.178318 0.372721 0.251922 -0.87511" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.041989 0.0173977 0.001" pos="0.0788813 -0.294672 0.709759" quat="0.436832 0.0881595 0.133098 0.885263" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0467537 0.0182301 0.001" pos="0.1462 -0.388248 0.716347" quat="0.903599 0.0230547 -0.297292 -0.307564" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0853035 0.0262529 0.001" pos="0.029332 -0.228843 0.596991" quat="0.611005 -0.410522 -0.0753621 0.672655" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0745193 0.0334859 0.001" pos="-0.396769 -0.416747 0.794117" quat="0.521596 -0.135628 -0.678299 0.499453" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.07123 0.0221569 0.001" pos="0.182009 -0.326607 0.602829" quat="0.973897 0.159316 0.119487 0.108929" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0430307 0.0182181 0.001" pos="0.211267 -0.531863 0.602687" quat="0.928109 -0.147869 0.317426 0.126445" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0834219 0.0256714 0.001" pos="-0.437757 -0.521435 0.690344" quat="0.0705732 0.41529 -0.138238 -0.89635" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0765412 0.0287702 0.001" pos="-0.0730653 -0.36029 0.72668" quat="0.0160737 -0.51231 0.201558 -0.834658" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.101698 0.0404395 0.001" pos="-0.44162 -0.361589 0.722896" quat="0.156275 0.220762 0.221235 -0.936962" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0421664 0.0160648 0.001" pos="-0.00572156 -0.258609 0.617309" quat="0.271195 0.132804 0.140323 0.942935" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0493087 0.0182752 0.001" pos="0.232981 -0.415863 0.524965" quat="0.986401 -0.127367 0.0787537 -0.0677357" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.101361 0.0310832 0.001" pos="0.174652 -0.563814 0.753184" quat="0.83571 0.504027 -0.0397383 0.214398" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.047926 0.0158147 0.001" pos="-0.365807 -0.578033 0.822312" quat="0.550016 0.317895 -0.289547 -0.715952" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0957761 0.0307282 0.001" pos="0.181279 -0.609919 0.67597" quat="0.857847 -0.180145 -0.0991718 -0.470969" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0627867 0.0275434 0.001" pos="0.134561 -0.566166 0.735158" quat="0.958361 -0.114605 -0.190804 0.178897" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.114204 0.0446971 0.001" pos="-0.146774 -0.574008 0.85543" quat="0.696261 0.167757 -0.493359 0.493635" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0965 -0.312613 0.3" quat="0.926762 0 0 -0.375649" material="board"/>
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
    <body name="avocado" pos="0.0135 -0.352613 0.530271" quat="0.997499 0.0551663 0.0441935 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198403 0.0198403 0.0212692" pos="0 0 -0.00285661" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168234 0.0168234 0.0203692" pos="0 0 0.00375664" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221258 0.00160733 0.000942001 0.0472839" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00160733 0.000942001 0.0472839 0.00642933 0.00376801 0.072442" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00642933 0.00376801 0.072442 0.014466 0.00847801 0.0976001" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0376521 -0.0123352 0.48753" xyaxes="-0.999063 0.0432897 0 0.00698418 0.161184 0.9869" fovy="69.4"/>
  </worldbody>
</mujoco>
