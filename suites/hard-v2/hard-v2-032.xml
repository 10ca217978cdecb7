<mujoco model="hard-v2-032">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.334682" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.334682 -0.0155959 -0.629442 0.493702" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0155959 -0.629442 0.493702 0.0283318 -0.733542 0.558617" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0283318 -0.733542 0.558617 0.0225353 -0.825012 0.597301" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0283318 -0.733542 0.558617 0.0265493 -0.786455 0.646037" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0283318 -0.733542 0.558617 0.0227657 -0.800045 0.626974" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0155959 -0.629442 0.493702 -0.0355083 -0.748532 0.530052" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0355083 -0.748532 0.530052 -0.08251 -0.798981 0.567688" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0355083 -0.748532 0.530052 -0.066838 -0.810248 0.58555" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.334682 0.0601991 -0.574512 0.525788" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0601991 -0.574512 0.525788 0.138969 -0.508344 0.643826" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.138969 -0.508344 0.643826 0.200179 -0.426125 0.70433" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.138969 -0.508344 0.643826 0.151993 -0.466388 0.759851" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.138969 -0.508344 0.643826 0.169318 -0.48616 0.75087" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0601991 -0.574512 0.525788 0.0346873 -0.563292 0.67072" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0346873 -0.563292 0.67072 -0.0220756 -0.561796 0.75545" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0346873 -0.563292 0.67072 -0.0204784 -0.52934 0.756069" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0346873 -0.563292 0.67072 -0.00343436 -0.56163 0.75769" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0601991 -0.574512 0.525788 0.10768 -0.540789 0.649968" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.10768 -0.540789 0.649968 0.1197 -0.548782 0.736805" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.10768 -0.540789 0.649968 0.11877 -0.486912 0.741179" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.334682 0.0546283 -0.43938 0.476219" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0546283 -0.43938 0.476219 0.0424007 -0.415806 0.588308" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0424007 -0.415806 0.588308 0.0674063 -0.415401 0.655907" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0424007 -0.415806 0.588308 0.0292047 -0.418988 0.665821" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0424007 -0.415806 0.588308 0.0468432 -0.417591 0.659678" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0546283 -0.43938 0.476219 0.0965156 -0.353465 0.514835" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0965156 -0.353465 0.514835 0.149496 -0.320881 0.559333" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0965156 -0.353465 0.514835 0.103739 -0.301874 0.553257" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0965156 -0.353465 0.514835 0.113343 -0.289033 0.521242" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.334682 -0.0642069 -0.520941 0.54346" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.0642069 -0.520941 0.54346 -0.132119 -0.443808 0.663612" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.132119 -0.443808 0.663612 -0.133089 -0.414627 0.773893" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.132119 -0.443808 0.663612 -0.207451 -0.407045 0.713734" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.132119 -0.443808 0.663612 -0.214073 -0.417047 0.744679" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0642069 -0.520941 0.54346 -0.101327 -0.450779 0.691131" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.101327 -0.450779 0.691131 -0.131431 -0.441326 0.821252" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.101327 -0.450779 0.691131 -0.185788 -0.422277 0.788108" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="0.0357291 -0.417415 0.627496 0.0261179 -0.385302 0.627179" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.089079 0.0307084 0.001" pos="0.073766 -0.236119 0.484607" quat="0.602476 -0.0723835 0.35412 0.711606" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.108743 0.039437 0.001" pos="0.0894192 -0.226917 0.41907" quat="0.419415 -0.481943 0.10405 0.762231" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.10472 0.0364668 0.001" pos="-0.136912 -0.554448 0.860063" quat="0.674479 -0.148951 -0.0816505 -0.718488" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0438879 0.015 0.001" pos="-0.00342799 -0.465843 0.661288" quat="0.43801 -0.123695 0.125297 -0.88156" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0516424 0.022553 0.001" pos="0.0786077 -0.803135 0.663214" quat="0.865425 -0.412318 -0.245658 -0.143823" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0726874 0.0231891 0.001" pos="0.000565115 -0.339136 0.656996" quat="0.551023 -0.0750701 -0.306384 0.772572" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.078928 0.0278367 0.001" pos="0.0603196 -0.413742 0.733966" quat="0.432653 0.0407961 0.172096 0.884042" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0569467 0.0234442 0.001" pos="-0.0257653 -0.862843 0.561178" quat="0.372776 0.156483 0.294095 -0.86606" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.120357 0.0416004 0.001" pos="0.0440242 -0.450789 0.8192" quat="0.804417 0.167995 -0.168796 0.544242" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106325 0.0374949 0.001" pos="-0.178558 -0.826539 0.549604" quat="0.113289 0.109149 0.132839 -0.978573" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0683815 0.0290781 0.001" pos="-0.219177 -0.337499 0.734842" quat="0.64497 0.0578093 0.0825679 0.757531" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0725875 0.0258926 0.001" pos="0.139851 -0.458354 0.640298" quat="0.903163 -0.345087 0.121029 -0.224865" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0706708 0.0256566 0.001" pos="-0.156587 -0.440664 0.866521" quat="0.780477 -0.247561 -0.493135 -0.293916" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.047885 0.0184141 0.001" pos="0.0911729 -0.431415 0.73055" quat="0.49054 0.199854 0.462071 0.71128" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0848025 0.0338375 0.001" pos="-0.245205 -0.36632 0.736042" quat="0.383144 -0.0832516 0.350334 0.850609" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0956792 0.0343897 0.001" pos="0.229113 -0.562096 0.746873" quat="0.989526 0.122959 -0.0527045 -0.0542353" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0679914 0.0248115 0.001" pos="-0.00648606 -0.740014 0.706366" quat="0.326202 0.441094 0.0161238 0.835924" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.117924 0.037403 0.001" pos="-0.15558 -0.566245 0.859733" quat="0.632143 -0.0977698 -0.111351 -0.760551" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.104586 0.0456862 0.001" pos="-0.0324439 -0.883777 0.567681" quat="0.511961 0.0605233 0.308269 -0.799502" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0527269 0.0166873 0.001" pos="-0.195032 -0.428045 0.809766" quat="0.0985873 0.0353963 0.341153 0.934153" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0550817 0.0183231 0.001" pos="-0.185175 -0.481609 0.810433" quat="0.27386 -0.111544 0.202465 -0.933577" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.111366 0.0483155 0.001" pos="0.252534 -0.415577 0.690849" quat="0.893972 -0.288593 -0.0535713 0.338613" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116649 0.0364027 0.001" pos="0.108286 -0.600969 0.799141" quat="0.916976 -0.100756 -0.332551 -0.195993" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100618 0.0450634 0.001" pos="-0.0312242 -0.898208 0.590076" quat="0.82677 -0.165049 -0.0204794 -0.537393" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0413775 0.0184684 0.001" pos="-0.0829999 -0.483704 0.780733" quat="0.888179 0.064121 -0.285518 -0.35427" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.12013 0.0393824 0.001" pos="-0.0625724 -0.756838 0.714594" quat="0.239272 0.351551 -0.252305 0.869197" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0773829 0.0338756 0.001" pos="0.0783264 -0.840913 0.66153" quat="0.875815 -0.176154 -0.377362 -0.243958" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0562236 0.0236872 0.001" pos="-0.0535869 -0.609482 0.713201" quat="0.364808 0.028711 0.147897 -0.918813" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0564549 0.0245023 0.001" pos="0.0698516 -0.324962 0.601809" quat="-0.0502922 -0.530274 0.103544 -0.839975" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.119934 0.0431569 0.001" pos="-0.175005 -0.286184 0.704818" quat="0.698727 -0.168417 -0.211087 0.662464" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0698519 0.0227383 0.001" pos="0.182266 -0.411078 0.69291" quat="0.787768 -0.308857 -0.127184 0.517545" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.091753 0.0296424 0.001" pos="0.20677 -0.357916 0.628681" quat="0.761883 -0.0456502 0.36611 0.532366" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0939698 0.0384724 0.001" pos="0.276638 -0.472605 0.754882" quat="0.923424 0.189609 -0.314548 -0.111338" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0473929 0.015 0.001" pos="-0.238114 -0.455711 0.700126" quat="0.280156 0.00768506 0.443254 -0.851457" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0978 0.0297988 0.001" pos="-0.122695 -0.560209 0.709455" quat="-0.0558749 -0.158388 -0.370925 0.913349" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0552458 0.0220089 0.001" pos="-0.0204764 -0.857763 0.576749" quat="0.855899 0.255454 -0.122525 -0.43263" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.088083 0.0373532 0.001" pos="0.212224 -0.591496 0.738965" quat="0.943041 -0.251225 0.0187809 -0.217271" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0584811 0.0232286 0.001" pos="0.0411444 -0.347177 0.679896" quat="0.679134 0.000299938 -0.202264 0.705597" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.124533 0.05 0.001" pos="-0.15197 -0.27641 0.770873" quat="0.657242 0.019444 0.0387224 0.752433" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0863109 0.0339749 0.001" pos="-0.140288 -0.845731 0.498935" quat="0.234533 0.399036 -0.0600397 -0.884398" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0479343 0.0210195 0.001" pos="0.138448 -0.263515 0.546669" quat="0.685191 0.104845 0.170348 0.700359" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121853 0.05 0.001" pos="-0.259056 -0.496586 0.792688" quat="0.510951 -0.0616912 -0.545331 -0.661617" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0761662 0.0304376 0.001" pos="0.00508625 -0.75944 0.701769" quat="0.458063 0.435271 -0.329621 0.701475" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0554085 0.0238129 0.001" pos="-0.0775387 -0.532473 0.72773" quat="0.248321 -0.0794028 0.266607 0.927875" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0449197 0.0152765 0.001" pos="-0.178773 -0.370991 0.741346" quat="0.711615 0.259844 -0.0295229 0.652084" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0569811 0.0171396 0.001" pos="0.0842775 -0.856055 0.617438" quat="0.963667 -0.0149371 -0.141652 -0.225957" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108858 0.043332 0.001" pos="0.261844 -0.362051 0.62023" quat="0.843229 -0.219903 0.286532 0.398129" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0572621 0.0222975 0.001" pos="-0.0472982 -0.627364 0.753958" quat="0.504889 -0.191872 0.228472 -0.809983" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118471 0.0496244 0.001" pos="0.0418401 -0.453784 0.784949" quat="0.387614 0.247819 0.0397287 0.886996" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.110121 0.0423483 0.001" pos="-0.00131964 -0.528901 0.690432" quat="0.537953 -0.134691 -0.0201679 -0.8319" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106254 0.0427125 0.001" pos="-0.17108 -0.303583 0.739966" quat="0.741306 0.127827 -0.109365 0.649743" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0401774 0.0174873 0.001" pos="0.0849536 -0.538266 0.736818" quat="0.393339 -0.296361 -0.311378 -0.81271" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.10683 0.0429378 0.001" pos="0.271619 -0.465483 0.772597" quat="0.974891 0.208265 -0.0733657 0.0288359" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0430776 0.015 0.001" pos="0.0652851 -0.372806 0.651011" quat="0.853292 -0.168346 -0.300724 0.391303" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0979487 0.0422168 0.001" pos="-0.0726811 -0.483701 0.724299" quat="0.338612 -0.163619 -0.33202 0.865063" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.067284 0.0227975 0.001" pos="0.0372595 -0.493687 0.712317" quat="0.172746 0.115723 -0.174674 0.962422" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0720043 0.0282747 0.001" pos="-0.279474 -0.415645 0.665688" quat="0.0529228 0.288604 0.00404769 -0.955976" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0895339 0.030547 0.001" pos="0.0734062 -0.512133 0.797863" quat="0.899949 0.0991263 -0.301806 0.298629" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0469356 0.015 0.001" pos="0.148536 -0.314445 0.587696" quat="0.856786 0.371336 -0.338968 0.114579" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.115498 0.0457638 0.001" pos="0.266595 -0.411031 0.600515" quat="0.92269 0.00477709 0.328322 0.20205" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0456345 0.015 0.001" pos="0.0362963 -0.457772 0.686131" quat="0.394731 -0.29606 0.020789 -0.869542" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0895419 0.0370904 0.001" pos="0.101863 -0.649131 0.741022" quat="0.629514 -0.1669 0.0600499 -0.756472" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.045575 0.0159425 0.001" pos="-0.0153583 -0.775915 0.661009" quat="0.0528021 0.419213 0.169506 0.89036" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0612376 0.0251107 0.001" pos="-0.273861 -0.389826 0.705993" quat="0.293157 -0.148136 0.444299 0.833495" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104674 0.0422292 0.001" pos="0.0398792 -0.203529 0.561417" quat="0.426079 0.107341 -0.171816 0.881711" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.111857 0.040104 0.001" pos="-0.0132382 -0.42091 0.698833" quat="0.576455 0.307699 0.445462 0.612033" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0415166 0.0179893 0.001" pos="0.0685167 -0.48577 0.766778" quat="0.0566796 0.229159 -0.185079 0.953949" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0702548 0.0240443 0.001" pos="-0.170685 -0.514629 0.834625" quat="0.51334 -0.0129496 -0.182983 -0.83835" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0623822 0.0257272 0.001" pos="-0.0171275 -0.460307 0.728691" quat="0.659483 -0.0975831 -0.0231351 0.744999" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.075459 0.0320876 0.001" pos="-0.238506 -0.341486 0.7094" quat="0.546994 0.00933187 0.251373 0.79845" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.103549 0.0451887 0.001" pos="-0.074921 -0.339592 0.776636" quat="0.807112 0.109341 -0.0906308 0.573063" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.113959 0.0354297 0.001" pos="0.120915 -0.50089 0.68899" quat="0.910463 0.110262 -0.231387 -0.324593" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.113585 0.0359937 0.001" pos="-0.0020631 -0.473739 0.760995" quat="0.133188 0.153466 -0.152628 0.967168" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.115668 0.0415919 0.001" pos="-0.0185604 -0.348131 0.727729" quat="0.254035 0.326366 0.0829825 0.906678" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.121287 0.0450088 0.001" pos="0.00940386 -0.899747 0.489848" quat="0.663698 -0.0871788 0.611822 -0.4214" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.044193 0.0183263 0.001" pos="0.0204067 -0.508148 0.748716" quat="0.739446 -0.202183 -0.388213 0.511499" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0653292 0.0292561 0.001" pos="0.155303 -0.540346 0.780721" quat="0.725111 0.116959 -0.487134 -0.472478" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0823123 0.0310121 0.001" pos="0.0916887 -0.543165 0.757523" quat="0.35031 -0.229544 -0.279206 -0.864081" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0848633 0.033741 0.001" pos="0.135396 -0.459041 0.668082" quat="0.845738 0.480469 -0.183082 -0.142684" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.104983 0.0431086 0.001" pos="-0.154154 -0.843256 0.484821" quat="0.20597 0.378644 -0.0412975 -0.901388" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106775 0.040796 0.001" pos="-0.0534233 -0.887311 0.500552" quat="0.708888 -0.180167 0.428329 -0.530616" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0440516 0.015 0.001" pos="-0.0971696 -0.848821 0.552698" quat="0.39464 0.295697 0.054271 -0.868261" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0557098 0.0192092 0.001" pos="0.131331 -0.541931 0.743647" quat="0.601152 -0.19983 -0.271265 -0.724637" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0741818 0.0265017 0.001" pos="0.258178 -0.462968 0.753397" quat="0.926801 -0.00129339 -0.332617 -0.174366" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0494409 0.0162608 0.001" pos="-0.0309511 -0.815491 0.647828" quat="0.21393 -0.0899183 0.321001 -0.918209" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0785991 0.0270426 0.001" pos="-0.0923344 -0.534307 0.705298" quat="0.143296 -0.165794 -0.0559748 0.974087" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.109696 0.0408178 0.001" pos="-0.0816723 -0.470924 0.667891" quat="0.303108 -0.234294 -0.0943112 0.918878" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.073714 0.030456 0.001" pos="-0.107197 -0.8582 0.5081" quat="0.568137 0.158126 0.37339 -0.716098" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0845565 0.0269478 0.001" pos="-0.157863 -0.346512 0.829518" quat="0.599568 -0.0621743 -0.178025 0.777791" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.117984 0.0385252 0.001" pos="-0.141698 -0.860908 0.470605" quat="0.380443 0.32139 0.181105 -0.84804" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.114827 0.0473024 0.001" pos="-0.257366 -0.297357 0.719084" quat="0.560648 0.137623 0.356181 0.734758" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.103549 0.0441703 0.001" pos="0.0952521 -0.363738 0.754674" quat="0.508516 -0.0660373 -0.107332 0.851781" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0948513 0.0423746 0.001" pos="0.159072 -0.357468 0.747458" quat="0.717024 0.134523 0.201303 0.653649" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.104229 0.039182 0.001" pos="-0.0854842 -0.398826 0.833123" quat="0.824793 0.205795 -0.427909 0.307015" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0609021 0.0262125 0.001" pos="0.207987 -0.547228 0.774034" quat="0.861919 0.108747 -0.232225 -0.437426" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0950756 0.0298485 0.001" pos="0.238396 -0.410623 0.730969" quat="0.871922 0.3801 0.144256 0.272886" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0499071 0.020639 0.001" pos="0.212675 -0.4758 0.739515" quat="0.974177 -0.211526 -0.0788356 -0.00453531" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0774295 0.0245471 0.001" pos="0.0141976 -0.477019 0.738897" quat="0.705909 0.111735 -0.157388 0.681496" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0914504 0.0401063 0.001" pos="-0.0363825 -0.890338 0.596978" quat="0.845543 -0.0414588 -0.137497 -0.514231" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0922091 0.0406725 0.001" pos="-0.0677513 -0.363635 0.85764" quat="0.877451 -0.15986 -0.267324 0.364778" material="leaf"/>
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
    <body name="avocado" pos="0.0420162 -0.353532 0.514516" quat="0.995794 0.09154 -0.00376653 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193858 0.0193858 0.0235743" pos="0 0 -0.00698766" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0136935 0.0136935 0.0213727" pos="0 0 0.00918925" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0285619 -0.00167009 -0.00118742 0.0579354" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00167009 -0.00118742 0.0579354 -0.00668035 -0.00474969 0.0873089" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00668035 -0.00474969 0.0873089 -0.0150308 -0.0106868 0.116682" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0563932 0.0347633 0.456876" xyaxes="-0.999353 0.0359675 0 0.00622927 0.173079 0.984888" fovy="69.4"/>
  </worldbody>
</mujoco>
