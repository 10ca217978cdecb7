<mujoco model="hard-v2-235">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.34017" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.34017 -0.0734248 -0.520671 0.495638" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0734248 -0.520671 0.495638 -0.16643 -0.463912 0.579498" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.16643 -0.463912 0.579498 -0.241447 -0.406852 0.603033" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.16643 -0.463912 0.579498 -0.253238 -0.444704 0.601741" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0734248 -0.520671 0.495638 -0.178147 -0.501062 0.534614" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.178147 -0.501062 0.534614 -0.246194 -0.499144 0.593044" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.178147 -0.501062 0.534614 -0.229177 -0.476661 0.601418" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.178147 -0.501062 0.534614 -0.225157 -0.479663 0.579938" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0734248 -0.520671 0.495638 -0.155681 -0.464051 0.54548" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.155681 -0.464051 0.54548 -0.232156 -0.44186 0.558547" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.155681 -0.464051 0.54548 -0.237784 -0.440044 0.56825" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.155681 -0.464051 0.54548 -0.207024 -0.394434 0.561741" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.34017 0.0119864 -0.703345 0.565877" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0119864 -0.703345 0.565877 0.0162997 -0.87013 0.641952" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0162997 -0.87013 0.641952 -0.0297346 -0.963155 0.692308" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0162997 -0.87013 0.641952 -0.00400204 -0.934234 0.740044" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0162997 -0.87013 0.641952 0.00634208 -0.968925 0.664196" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0119864 -0.703345 0.565877 0.0236481 -0.788679 0.732853" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0236481 -0.788679 0.732853 0.0595318 -0.875308 0.833883" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0236481 -0.788679 0.732853 0.0857138 -0.839159 0.844359" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0236481 -0.788679 0.732853 0.028145 -0.876883 0.812148" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0119864 -0.703345 0.565877 0.0570803 -0.790821 0.726499" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0570803 -0.790821 0.726499 0.0974749 -0.812376 0.8407" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0570803 -0.790821 0.726499 0.0423194 -0.842623 0.828872" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.34017 0.0920595 -0.561833 0.610032" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0920595 -0.561833 0.610032 0.229233 -0.54713 0.766075" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.229233 -0.54713 0.766075 0.339897 -0.590935 0.863882" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.229233 -0.54713 0.766075 0.258983 -0.539384 0.924866" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.229233 -0.54713 0.766075 0.343273 -0.559345 0.83199" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0920595 -0.561833 0.610032 0.238771 -0.525732 0.736932" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.238771 -0.525732 0.736932 0.301208 -0.468996 0.846879" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.238771 -0.525732 0.736932 0.323103 -0.446356 0.83628" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.34017 0.00659653 -0.412818 0.529766" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.00659653 -0.412818 0.529766 0.0396678 -0.388926 0.688802" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.0396678 -0.388926 0.688802 0.0214779 -0.388551 0.793468" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.0396678 -0.388926 0.688802 0.0825382 -0.405147 0.79713" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.00659653 -0.412818 0.529766 -0.0644509 -0.386804 0.66972" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.0644509 -0.386804 0.66972 -0.136323 -0.348778 0.742499" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.0644509 -0.386804 0.66972 -0.155529 -0.338949 0.740538" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0390237 -0.389391 0.685705 0.026575 -0.370215 0.685413" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10876 0.0386311 0.001" pos="-0.283279 -0.326846 0.615025" quat="0.59056 -0.135629 -0.267884 0.749054" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0618331 0.0226291 0.001" pos="-0.00232398 -0.813031 0.833211" quat="0.0783597 -0.41776 -0.0823963 -0.901414" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0633138 0.0259642 0.001" pos="-0.262763 -0.447936 0.523111" quat="0.223196 -0.324914 -0.14664 0.907255" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0970063 0.0434923 0.001" pos="-0.294154 -0.563025 0.608845" quat="0.436088 -0.0426412 -0.21045 -0.873911" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0908932 0.0375327 0.001" pos="0.040364 -0.288727 0.823332" quat="0.760955 -0.100612 -0.262611 0.584688" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0972266 0.036261 0.001" pos="-0.2709 -0.435776 0.668882" quat="0.282825 0.477677 -0.373196 0.743343" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0942928 0.0414681 0.001" pos="-0.27524 -0.423085 0.504549" quat="0.323767 -0.362798 0.344632 0.802983" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.111493 0.0482821 0.001" pos="-0.0703107 -0.471373 0.791844" quat="0.332843 -0.124091 0.17176 -0.918866" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107796 0.0479362 0.001" pos="0.257352 -0.370979 0.907513" quat="0.305905 0.372425 0.110121 0.86925" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0858873 0.0289095 0.001" pos="0.186565 -0.603838 0.935437" quat="0.328568 -0.250662 0.0518181 -0.909135" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0751055 0.0233737 0.001" pos="0.211153 -0.463475 0.874383" quat="0.546207 0.123592 -0.0726295 0.825293" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114353 0.0406548 0.001" pos="0.273041 -0.68904 0.879349" quat="0.442521 -0.461908 0.278111 -0.716568" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115329 0.0424926 0.001" pos="-0.0672987 -0.858683 0.753844" quat="0.202021 -0.00856014 0.141684 -0.969041" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114947 0.0416637 0.001" pos="-0.236887 -0.428161 0.740422" quat="0.296604 0.101617 -0.328647 -0.890893" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0896395 0.0372749 0.001" pos="0.0358141 -1.04382 0.69892" quat="0.806577 -0.400439 0.158706 -0.40484" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102148 0.032888 0.001" pos="-0.239138 -0.390533 0.709282" quat="0.146093 0.16409 -0.193086 -0.956268" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.122078 0.0394164 0.001" pos="-0.313859 -0.47643 0.662996" quat="0.147135 -0.424412 -0.0127452 -0.893344" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.119127 0.05 0.001" pos="0.154133 -0.933695 0.832849" quat="0.755971 -0.373789 0.268801 -0.465334" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0509644 0.0170376 0.001" pos="-0.0297621 -0.350095 0.788789" quat="0.31005 -0.0283888 -0.242052 0.918953" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117455 0.0392115 0.001" pos="0.31374 -0.370076 0.729642" quat="0.786073 0.006002 0.28655 0.54767" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0824789 0.0347613 0.001" pos="0.1754 -0.863034 0.814551" quat="0.870309 -0.450101 0.196021 -0.039338" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.110883 0.0368012 0.001" pos="-0.140126 -0.261435 0.643901" quat="0.497116 -0.306037 -0.0705459 0.808851" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11412 0.0481205 0.001" pos="-0.293963 -0.447573 0.459572" quat="0.209666 0.389698 0.417258 -0.793771" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0404887 0.0159647 0.001" pos="-0.202296 -0.435913 0.553961" quat="0.634945 -0.268556 -0.266567 0.673546" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0491524 0.0218595 0.001" pos="0.233285 -0.474411 0.847207" quat="0.282021 0.294012 -0.349185 0.843855" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0878191 0.031743 0.001" pos="-0.192152 -0.4242 0.784527" quat="0.415281 -0.236749 0.00856929 -0.878304" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0703945 0.0277933 0.001" pos="0.0524917 -0.880299 0.856775" quat="0.505006 0.0563427 -0.392764 -0.766506" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.10351 0.0317406 0.001" pos="0.267207 -0.652476 0.959323" quat="0.694975 -0.227396 0.0139654 -0.681987" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0637229 0.0259357 0.001" pos="0.326762 -0.504483 0.877005" quat="0.626533 -0.505652 -0.19609 -0.559751" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0752794 0.0318075 0.001" pos="-0.261822 -0.378847 0.501106" quat="0.551878 -0.176436 0.339577 0.740938" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0702911 0.0245485 0.001" pos="-0.113622 -0.271915 0.771678" quat="0.768995 0.204262 -0.062398 0.60252" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0952019 0.0301684 0.001" pos="-0.0252555 -0.430166 0.798605" quat="0.219486 -0.272489 -0.170555 -0.921133" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0456411 0.0150847 0.001" pos="-0.206843 -0.403459 0.580366" quat="0.502117 0.332283 0.0511872 0.796773" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.109946 0.0478802 0.001" pos="-0.0983368 -0.237299 0.738453" quat="0.752646 0.0393403 -0.0572623 0.65475" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0400494 0.0166313 0.001" pos="0.0738053 -0.809501 0.889181" quat="0.473852 0.409026 -0.211136 0.750722" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0667606 0.0228373 0.001" pos="0.0614378 -1.01714 0.627798" quat="0.638585 0.655089 -0.0609451 -0.39919" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0965887 0.0336738 0.001" pos="0.116911 -0.738606 0.857395" quat="0.843285 0.167271 -0.186552 0.475489" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0909454 0.0335298 0.001" pos="0.0238368 -0.488176 0.802945" quat="0.527821 -0.0552612 -0.248094 -0.810432" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0540069 0.016588 0.001" pos="0.00836063 -0.990687 0.646041" quat="0.80164 0.158861 0.160925 -0.55339" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.121976 0.0376068 0.001" pos="-0.0738745 -0.90737 0.807177" quat="0.263729 0.0400984 0.0302806 -0.963287" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.040805 0.015 0.001" pos="-0.0402223 -1.00151 0.653153" quat="0.529097 0.355091 0.156608 -0.754613" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122734 0.05 0.001" pos="-0.334124 -0.50867 0.526895" quat="0.0434979 0.167878 -0.188336 -0.966672" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0538663 0.0166865 0.001" pos="-0.117559 -0.409913 0.760161" quat="0.535702 -0.328173 -0.243259 -0.73902" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0738311 0.0298517 0.001" pos="0.0733903 -0.789324 0.892555" quat="0.747424 0.340411 -0.249238 0.513184" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0628902 0.0266299 0.001" pos="0.0107732 -0.896117 0.784348" quat="0.393689 0.342997 -0.377992 -0.764516" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0965863 0.0377576 0.001" pos="-0.220917 -0.419569 0.746433" quat="0.282263 -0.173596 0.417845 -0.84593" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0949422 0.0362174 0.001" pos="0.226817 -0.396353 0.8097" quat="0.522631 -0.0329743 -0.297224 0.79839" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.111263 0.0463314 0.001" pos="0.422864 -0.464313 0.815554" quat="0.969466 0.213666 0.120282 -0.00386015" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.103608 0.0421018 0.001" pos="-0.0150846 -0.838957 0.908432" quat="0.360113 0.436852 -0.366506 0.738345" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0430575 0.0178045 0.001" pos="0.210607 -0.577343 0.898529" quat="0.406714 -0.0100779 -0.501366 -0.763619" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.119959 0.0426123 0.001" pos="-0.0484524 -0.771224 0.898706" quat="0.180084 0.362321 0.300842 0.86359" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0859811 0.0358655 0.001" pos="0.197315 -0.800365 0.833317" quat="0.951321 -0.300603 0.0143704 0.0664834" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.116546 0.0445436 0.001" pos="0.182851 -0.320885 0.80525" quat="0.930806 0.128339 0.00970458 0.342104" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0532059 0.022799 0.001" pos="-0.230833 -0.341054 0.593797" quat="0.699083 0.277544 0.320116 0.576002" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.113072 0.0370262 0.001" pos="0.40667 -0.648948 0.771902" quat="0.870027 0.15361 0.170652 -0.436273" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0888534 0.0377219 0.001" pos="-0.145382 -0.427479 0.79642" quat="0.559085 -0.234105 -0.32078 -0.727818" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.121922 0.05 0.001" pos="0.238318 -0.685511 0.839217" quat="0.644707 -0.106629 -0.145908 -0.742761" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0436851 0.015 0.001" pos="0.370017 -0.549792 0.841639" quat="0.944066 -0.0904967 0.0368373 0.31495" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0907711 0.0352366 0.001" pos="0.225462 -0.42737 0.902327" quat="0.142229 0.378341 0.239755 0.882693" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0481456 0.015 0.001" pos="-0.223969 -0.39029 0.585077" quat="0.634806 -0.0611915 -0.363876 0.678875" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.115215 0.042314 0.001" pos="-0.0113789 -0.801708 0.902992" quat="-0.00973366 0.324989 0.115266 0.938616" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0721643 0.0286548 0.001" pos="0.321862 -0.670467 0.883031" quat="0.494189 -0.443116 0.309522 -0.680897" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0536643 0.0164958 0.001" pos="-0.195981 -0.379107 0.558403" quat="0.705169 -0.108818 0.214703 0.666932" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0892668 0.0284668 0.001" pos="-0.0841765 -1.01254 0.636345" quat="0.200465 0.160442 -0.102896 -0.960981" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.080396 0.0305979 0.001" pos="0.0708019 -0.809495 0.890144" quat="0.778247 -0.046315 -0.570601 0.258074" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106267 0.0320707 0.001" pos="-0.31011 -0.435485 0.47102" quat="0.0282157 -0.448321 0.0142882 0.893313" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.07088 0.022055 0.001" pos="0.276586 -0.50545 0.920637" quat="0.49141 -0.339362 -0.389738 -0.701038" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.057287 0.0181673 0.001" pos="0.0489962 -0.923721 0.788066" quat="0.924909 -0.10548 -0.363367 0.0371783" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0617343 0.0248272 0.001" pos="0.365928 -0.450978 0.813988" quat="0.932031 0.285027 0.204466 0.0909419" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0565949 0.0224149 0.001" pos="0.0668449 -0.899157 0.814535" quat="0.666948 -0.14127 0.201195 -0.703381" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.101281 0.0304994 0.001" pos="0.0841443 -0.961049 0.765346" quat="0.70113 0.371234 0.0033629 -0.608761" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0571582 0.0204806 0.001" pos="-0.204687 -0.414467 0.581647" quat="0.728818 -0.0160568 -0.0753646 0.680358" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0528181 0.0194555 0.001" pos="-0.0545259 -0.335282 0.732229" quat="0.803595 0.226897 -0.284098 0.471212" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0740533 0.0229551 0.001" pos="-0.210262 -0.341026 0.567482" quat="0.671805 -0.295997 -0.0642996 0.675965" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0866815 0.0324839 0.001" pos="0.0736881 -0.997681 0.606059" quat="0.900087 0.0740367 0.250393 -0.348805" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.113246 0.0395421 0.001" pos="-0.0188863 -0.80687 0.87849" quat="0.0414371 -0.31442 -0.100503 -0.943039" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.116307 0.05 0.001" pos="-0.0942434 -0.837103 0.799141" quat="0.180083 -0.121301 -0.423175 -0.879647" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0472675 0.0168688 0.001" pos="0.248944 -0.438244 0.841059" quat="0.458034 -0.00407154 -0.402805 0.792424" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.108979 0.0400269 0.001" pos="-0.218053 -0.349167 0.65603" quat="0.106766 -0.235127 0.202284 0.944668" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.103513 0.0413152 0.001" pos="-0.0507922 -0.877588 0.764803" quat="0.236232 0.139732 -0.325596 -0.904796" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0667201 0.0256693 0.001" pos="-0.0985859 -0.975587 0.654888" quat="0.148629 0.194796 0.14675 -0.958347" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.112707 0.036235 0.001" pos="-0.104282 -0.371874 0.860866" quat="0.764629 -0.151369 -0.585835 -0.221872" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0943494 0.0381717 0.001" pos="0.0828556 -0.961547 0.712011" quat="0.901979 0.0830836 -0.338637 -0.254668" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119963 0.05 0.001" pos="-0.279686 -0.367592 0.457937" quat="0.199392 -0.522653 -0.228572 0.796763" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0950142 0.0381746 0.001" pos="0.0817114 -0.948644 0.834355" quat="0.692587 0.0461773 0.0176653 -0.719638" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119805 0.05 0.001" pos="-0.311063 -0.410062 0.459146" quat="0.0687258 -0.472735 -0.108496 0.871795" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0653294 0.0255163 0.001" pos="-0.0199446 -0.911431 0.762443" quat="0.406291 0.208336 -0.0331023 -0.88906" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0808463 0.030672 0.001" pos="0.127385 -0.873836 0.802483" quat="0.921249 -0.253225 -0.00233289 -0.295248" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0456236 0.0162889 0.001" pos="-0.257192 -0.38974 0.608932" quat="0.603029 -0.0733513 -0.232528 0.759543" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0486465 0.0171791 0.001" pos="0.100347 -0.861255 0.840215" quat="0.967503 0.112424 -0.16184 -0.158453" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0636043 0.0206182 0.001" pos="-0.289328 -0.461529 0.538324" quat="0.228799 -0.198636 0.41013 0.860226" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0797119 0.0294208 0.001" pos="0.00822305 -0.953196 0.821057" quat="0.466521 -0.119124 0.335588 -0.809659" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.100516 0.0303845 0.001" pos="-0.292501 -0.409802 0.507279" quat="0.290669 -0.319923 0.501604 0.749369" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116356 0.0464961 0.001" pos="0.424504 -0.630936 0.758818" quat="0.734996 0.525365 0.0712613 -0.422722" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0436519 0.0152555 0.001" pos="0.0649975 -0.872383 0.767771" quat="0.774316 -0.174589 0.232607 -0.562003" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0407142 0.015 0.001" pos="-0.0354168 -0.993483 0.637102" quat="0.206487 0.286614 -0.115936 -0.928318" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0641159 0.020941 0.001" pos="-0.264953 -0.410081 0.578041" quat="0.493338 -0.174687 -0.00226343 0.852113" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0484799 0.0156918 0.001" pos="0.34396 -0.55233 0.762843" quat="0.93442 0.0253407 0.355195 0.0072683" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0822265 0.0268989 0.001" pos="0.103484 -0.909231 0.84671" quat="0.590493 -0.426874 0.366114 -0.578841" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.104425 0.0453862 0.001" pos="-0.00469575 -1.03726 0.61017" quat="0.582989 0.470701 -0.0258273 -0.661737" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.110166 0.0384991 0.001" pos="-0.287437 -0.353982 0.680902" quat="0.461516 0.387798 -0.0148629 0.797744" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.090488 0.0370464 0.001" pos="0.261079 -0.574951 0.91876" quat="0.239636 -0.568653 -0.267949 -0.739873" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0579439 0.022501 0.001" pos="0.0861031 -0.887952 0.772257" quat="0.878772 -0.367593 0.203455 -0.226365" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.100018 0.0385373 0.001" pos="0.128801 -0.41229 0.809273" quat="0.961921 0.129246 -0.228517 -0.0760505" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0860609 0.0261505 0.001" pos="-0.0151288 -0.300872 0.749001" quat="0.511666 0.0699198 -0.0401304 0.855394" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0504702 0.0174907 0.001" pos="0.111418 -0.902846 0.808405" quat="0.874221 0.379733 0.0539557 -0.297707" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0782822 0.0245448 0.001" pos="-0.284822 -0.405788 0.683578" quat="0.122667 0.489916 -0.18037 0.844039" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0440034 0.0183103 0.001" pos="0.0871585 -0.462758 0.796849" quat="0.727726 0.165367 -0.202552 -0.634068" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0557773 0.0196486 0.001" pos="0.14999 -0.389462 0.787283" quat="0.985726 -0.121227 0.0314892 0.112505" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.119103 0.043916 0.001" pos="-0.235995 -0.345772 0.588357" quat="0.674079 0.0224106 0.0584625 0.736001" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.101683 0.035522 0.001" pos="0.406795 -0.395133 0.773625" quat="0.837028 0.400291 0.361552 0.0918229" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.124004 0.05 0.001" pos="0.153876 -0.690782 0.833831" quat="0.859947 -0.13511 -0.220828 0.439853" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.053234 0.0166923 0.001" pos="0.242191 -0.478274 0.87096" quat="0.0367011 0.431966 0.019327 0.900936" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0722282 0.0253245 0.001" pos="0.0405381 -0.768109 0.864209" quat="0.539419 0.420306 -0.0969192 0.723171" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.100174 0.0358475 0.001" pos="-0.262256 -0.340799 0.604868" quat="0.538561 0.281569 0.0412497 0.793076" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0944194 0.0290913 0.001" pos="-0.248105 -0.349173 0.616989" quat="0.603267 0.0796066 -0.076334 0.789876" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.124486 0.0488371 0.001" pos="0.297172 -0.553284 0.957945" quat="0.503859 -0.481312 -0.11364 -0.708202" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0606298 0.0202414 0.001" pos="0.0532013 -0.899823 0.81771" quat="0.623283 0.0578737 -0.0969681 -0.7738" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0667995 0.0221434 0.001" pos="0.032424 -1.0004 0.598752" quat="0.799101 0.104223 0.417935 -0.419412" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0881821 0.0393191 0.001" pos="0.114154 -0.846168 0.838661" quat="0.873939 -0.400888 -0.248838 -0.116615" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.103841 0.0339984 0.001" pos="0.010507 -0.832714 0.924963" quat="0.105879 0.553007 0.0646497 0.823889" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.100237 0.0387206 0.001" pos="-0.189257 -0.321623 0.643745" quat="0.746757 -0.0379224 -0.505942 0.430044" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.123994 0.0395239 0.001" pos="0.409379 -0.483131 0.917454" quat="0.865197 0.037161 -0.203113 0.456944" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0945896 0.0335164 0.001" pos="0.231833 -0.393547 0.872223" quat="0.275301 0.373954 0.42774 0.775504" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.122319 0.05 0.001" pos="0.0116707 -1.04645 0.550977" quat="0.648072 0.315286 0.343026 -0.602437" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0430991 0.0186543 0.001" pos="0.279825 -0.499153 0.790856" quat="0.847007 -0.102627 -0.169974 0.493107" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0565254 0.0242216 0.001" pos="-0.288153 -0.450333 0.603262" quat="0.132401 -0.171989 0.642761 -0.734675" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.106032 0.0393005 0.001" pos="0.336449 -0.5293 0.962626" quat="0.440018 0.570564 -0.105457 0.685361" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0490607 0.017441 0.001" pos="-0.254932 -0.409874 0.621936" quat="0.290317 0.529361 0.00857432 0.797132" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0629233 0.0233122 0.001" pos="-0.0969722 -0.336361 0.802036" quat="0.794451 0.233269 -0.482081 0.28641" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.101829 0.031482 0.001" pos="-0.25922 -0.562582 0.654347" quat="0.140254 -0.576332 0.451671 -0.666456" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.107913 0.0376459 0.001" pos="-0.156042 -0.286797 0.541199" quat="0.828992 -0.0956157 0.0331504 0.550028" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0978029 0.0302731 0.001" pos="-0.222305 -0.301778 0.578691" quat="0.717876 -0.204854 -0.0510389 0.663388" material="leaf"/>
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
    <body name="avocado" pos="0.029744 -0.370371 0.608198" quat="0.999628 -0.00887393 -0.0257842 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202367 0.0202367 0.0199522" pos="0 0 -0.0048451" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0151588 0.0151588 0.0184257" pos="0 0 0.00637164" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0227973 9.06241e-05 -0.000135049 0.0409536" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="9.06241e-05 -0.000135049 0.0409536 0.000362496 -0.000540198 0.0591098" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000362496 -0.000540198 0.0591098 0.000815617 -0.00121544 0.0772661" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00204844 -0.00389328 0.592114" xyaxes="-0.9936 -0.112954 0 -0.0132439 0.1165 0.993102" fovy="69.4"/>
  </worldbody>
</mujoco>
