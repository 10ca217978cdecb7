<mujoco model="hard-v2-125">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255006" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255006 0.0251342 -0.42275 0.451267" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0251342 -0.42275 0.451267 0.112868 -0.347861 0.563876" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.112868 -0.347861 0.563876 0.124013 -0.308574 0.676929" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.112868 -0.347861 0.563876 0.123525 -0.305603 0.667053" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0251342 -0.42275 0.451267 -2.8695e-05 -0.279089 0.523117" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-2.8695e-05 -0.279089 0.523117 0.00758285 -0.242317 0.535014" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-2.8695e-05 -0.279089 0.523117 0.0123649 -0.242236 0.532221" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0251342 -0.42275 0.451267 0.0955877 -0.359946 0.549838" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0955877 -0.359946 0.549838 0.178732 -0.33431 0.607951" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0955877 -0.359946 0.549838 0.166132 -0.306896 0.584241" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0955877 -0.359946 0.549838 0.110655 -0.301473 0.635704" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.255006 -0.0676111 -0.48571 0.457082" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0676111 -0.48571 0.457082 -0.164561 -0.436474 0.534541" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.164561 -0.436474 0.534541 -0.243365 -0.446091 0.591714" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.164561 -0.436474 0.534541 -0.223774 -0.437178 0.615967" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.164561 -0.436474 0.534541 -0.200934 -0.376806 0.576682" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0676111 -0.48571 0.457082 -0.0663235 -0.496964 0.601526" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0663235 -0.496964 0.601526 -0.100668 -0.506332 0.685682" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0663235 -0.496964 0.601526 -0.0562987 -0.461187 0.680784" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0676111 -0.48571 0.457082 -0.0744683 -0.400994 0.602331" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0744683 -0.400994 0.602331 -0.0565421 -0.357608 0.704906" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0744683 -0.400994 0.602331 -0.100925 -0.393139 0.712274" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0744683 -0.400994 0.602331 -0.0292781 -0.353848 0.716835" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.255006 -0.0426688 -0.604598 0.41267" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0426688 -0.604598 0.41267 -0.144164 -0.65578 0.46273" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.144164 -0.65578 0.46273 -0.188772 -0.695967 0.512172" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.144164 -0.65578 0.46273 -0.214991 -0.683235 0.466653" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.144164 -0.65578 0.46273 -0.190244 -0.726644 0.495432" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0426688 -0.604598 0.41267 -0.0935029 -0.712025 0.4271" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0935029 -0.712025 0.4271 -0.153617 -0.782564 0.404646" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0935029 -0.712025 0.4271 -0.105284 -0.784119 0.438194" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0426688 -0.604598 0.41267 -0.148612 -0.602023 0.517932" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.148612 -0.602023 0.517932 -0.204547 -0.556152 0.591227" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.148612 -0.602023 0.517932 -0.241148 -0.60826 0.553368" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.148612 -0.602023 0.517932 -0.249895 -0.570266 0.566927" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.255006 0.0495203 -0.610831 0.526904" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0495203 -0.610831 0.526904 0.112036 -0.746298 0.658441" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.112036 -0.746298 0.658441 0.207307 -0.80653 0.717166" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.112036 -0.746298 0.658441 0.0970029 -0.817232 0.761385" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.112036 -0.746298 0.658441 0.179337 -0.787699 0.791598" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0495203 -0.610831 0.526904 0.124854 -0.736617 0.637714" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.124854 -0.736617 0.637714 0.143525 -0.776186 0.741688" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.124854 -0.736617 0.637714 0.139117 -0.801216 0.751229" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.124854 -0.736617 0.637714 0.184269 -0.765915 0.763769" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0495203 -0.610831 0.526904 0.0667955 -0.600335 0.706538" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0667955 -0.600335 0.706538 0.0960043 -0.549394 0.816757" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.0667955 -0.600335 0.706538 0.0381 -0.599831 0.848124" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0667955 -0.600335 0.706538 0.0548941 -0.540226 0.821452" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.012" fromto="0.01 -0.5 0.255006 0.119792 -0.517248 0.41606" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00848528" fromto="0.119792 -0.517248 0.41606 0.163443 -0.460658 0.538259" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="0.163443 -0.460658 0.538259 0.157807 -0.418002 0.612457" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="0.163443 -0.460658 0.538259 0.226653 -0.411104 0.593469" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00848528" fromto="0.119792 -0.517248 0.41606 0.251508 -0.486327 0.456841" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.251508 -0.486327 0.456841 0.313245 -0.427225 0.49478" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.00489898" fromto="0.251508 -0.486327 0.456841 0.330004 -0.418478 0.491999" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.00489898" fromto="0.251508 -0.486327 0.456841 0.353215 -0.51121 0.466518" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.003" fromto="-0.0492244 -0.374657 0.666294 0.040705 -0.370776 0.629204" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0654538 0.0239045 0.001" pos="0.132861 -0.882139 0.735807" quat="0.845222 -0.0340458 0.149644 -0.511905" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0899233 0.0322247 0.001" pos="-0.147856 -0.319908 0.65273" quat="0.343827 -0.0608846 -0.378442 0.857239" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0985581 0.0424703 0.001" pos="-0.0202747 -0.327653 0.758127" quat="0.849814 0.364582 -0.077709 0.372635" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0868925 0.0369199 0.001" pos="4.54686e-05 -0.813181 0.753077" quat="0.0741517 -0.0508622 -0.285419 -0.954175" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.105557 0.0434476 0.001" pos="-0.303064 -0.504825 0.55461" quat="0.482907 -0.100048 -0.186705 0.849666" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0568011 0.0247995 0.001" pos="0.0455457 -0.502662 0.810121" quat="0.420026 0.0424439 -0.0645569 0.904217" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0515279 0.0205368 0.001" pos="-0.204566 -0.546226 0.507125" quat="0.372406 -0.247305 0.0485269 0.893196" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11862 0.0397352 0.001" pos="-0.221996 -0.336834 0.710909" quat="0.208118 0.0575033 0.276553 0.936429" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.11486 0.0463358 0.001" pos="0.334665 -0.450444 0.545244" quat="0.897791 0.400269 0.0852614 -0.162746" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0982803 0.0392197 0.001" pos="0.21267 -0.423131 0.658213" quat="0.834113 -0.0913791 -0.259071 -0.478317" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0400669 0.0178439 0.001" pos="0.197856 -0.292375 0.581288" quat="0.83942 -0.138943 0.163896 0.499206" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.1053 0.0435158 0.001" pos="-0.292825 -0.538357 0.466512" quat="0.262563 -0.353325 0.166864 0.882258" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0496195 0.0222797 0.001" pos="-0.147657 -0.524309 0.559946" quat="0.818081 -0.127938 -0.19414 0.526008" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0897449 0.0296456 0.001" pos="-0.268858 -0.682923 0.621405" quat="0.432427 -0.425126 0.0301196 -0.794586" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0645174 0.0265993 0.001" pos="0.188441 -0.285258 0.638759" quat="0.960873 0.256593 0.00779222 0.104034" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.106994 0.0381598 0.001" pos="0.185883 -0.215202 0.614724" quat="0.742658 0.0297689 -0.0323529 0.668226" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113056 0.0465537 0.001" pos="0.0789987 -0.786818 0.860131" quat="-0.104262 -0.380728 0.305201 -0.866619" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0413693 0.0170106 0.001" pos="0.00496023 -0.608828 0.739178" quat="0.0782983 -0.010477 -0.116664 -0.990025" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.100449 0.0369585 0.001" pos="-0.250427 -0.732452 0.405532" quat="0.165061 0.360605 0.000426707 -0.917997" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0852971 0.0371356 0.001" pos="0.0600919 -0.78138 0.809719" quat="0.0905919 0.312792 0.0425762 0.944532" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0487592 0.0196969 0.001" pos="-0.12414 -0.448 0.666161" quat="0.429654 -0.159963 0.126931 -0.879601" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.122724 0.0434669 0.001" pos="0.11832 -0.674118 0.830652" quat="0.63913 0.002548 -0.503025 0.581784" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0973076 0.0324788 0.001" pos="-0.251773 -0.726688 0.369844" quat="0.320311 0.483369 0.132475 -0.803869" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115053 0.0473501 0.001" pos="0.21262 -0.881195 0.619624" quat="0.757848 0.292863 0.165163 -0.559123" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.111129 0.0422366 0.001" pos="-0.277783 -0.752271 0.442779" quat="0.333456 0.189604 0.335794 -0.860291" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0807846 0.030978 0.001" pos="0.217722 -0.709047 0.830269" quat="0.828667 0.120212 -0.170074 0.519552" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0940802 0.0322891 0.001" pos="0.0840138 -0.642903 0.858728" quat="0.627582 -0.305757 -0.230715 -0.677808" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108052 0.044632 0.001" pos="-0.0844653 -0.246869 0.720598" quat="0.510369 0.176061 0.175966 0.823141" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0510953 0.020044 0.001" pos="-0.264799 -0.554203 0.578281" quat="0.501076 0.196121 -0.0715016 0.839849" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109114 0.0373795 0.001" pos="0.158586 -0.298478 0.579025" quat="0.677086 -0.211398 -0.0210635 0.704572" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0928529 0.031045 0.001" pos="0.0552581 -0.909782 0.724995" quat="0.505292 0.22617 -0.038487 -0.831893" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0963337 0.0350222 0.001" pos="-0.290453 -0.622978 0.656212" quat="0.25416 -0.503245 0.0541752 -0.824143" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0424039 0.0155853 0.001" pos="-0.250855 -0.547831 0.561433" quat="0.119071 -0.208606 0.0526996 0.969293" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104459 0.0366181 0.001" pos="0.256683 -0.37797 0.399806" quat="0.630144 -0.318507 0.0378589 0.707134" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0423863 0.015 0.001" pos="-0.268236 -0.437191 0.542767" quat="0.0900116 -0.299387 0.100593 0.944535" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0544629 0.0241547 0.001" pos="-0.231811 -0.633535 0.487736" quat="0.277912 0.152306 -0.0838087 0.944746" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0491636 0.0216438 0.001" pos="-0.24962 -0.504485 0.617561" quat="0.670513 0.0409144 -0.340533 -0.657857" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0608081 0.0224145 0.001" pos="-0.245658 -0.731783 0.516146" quat="0.280212 -0.468206 0.196315 -0.814693" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0546095 0.0206452 0.001" pos="0.145893 -0.820651 0.763485" quat="0.472069 -0.276687 0.149678 -0.823524" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.080258 0.025783 0.001" pos="-0.0797035 -0.414025 0.760203" quat="0.436421 -0.323534 -0.282876 -0.790471" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.10363 0.0344928 0.001" pos="0.0132795 -0.293728 0.716812" quat="0.0220055 0.181095 0.229349 0.956096" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0829727 0.0351211 0.001" pos="0.23484 -0.438628 0.684923" quat="0.547542 -0.506893 -0.354656 -0.56345" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0656239 0.0209245 0.001" pos="0.326821 -0.356442 0.4451" quat="0.709272 0.125751 0.475255 0.505225" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120654 0.0382888 0.001" pos="-0.140838 -0.365974 0.649102" quat="0.447021 0.053692 0.114537 0.885534" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0841919 0.0342965 0.001" pos="-0.231441 -0.638523 0.615877" quat="0.362136 -0.419883 -0.105757 -0.825452" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.100107 0.0390239 0.001" pos="-0.160795 -0.487452 0.711351" quat="0.437007 0.163407 -0.48025 -0.742754" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.10353 0.0331435 0.001" pos="0.0243601 -0.196526 0.429817" quat="0.675179 -0.348329 0.318346 0.566971" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0604463 0.0228124 0.001" pos="-0.207641 -0.431394 0.645357" quat="0.701739 -0.23692 -0.661571 -0.117284" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.121564 0.05 0.001" pos="0.362098 -0.490828 0.583478" quat="0.854703 0.231979 -0.463524 -0.0285181" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0690804 0.0253396 0.001" pos="0.104363 -0.797371 0.816994" quat="-0.0593822 -0.379139 0.430735 -0.81682" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10194 0.0313471 0.001" pos="0.286931 -0.340288 0.522571" quat="0.729108 -0.475534 0.101667 0.481594" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0694208 0.0304012 0.001" pos="0.0290128 -0.55584 0.867722" quat="0.19565 -0.254852 -0.477858 -0.817572" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.104248 0.0467684 0.001" pos="0.0831854 -0.878949 0.746051" quat="0.495633 -0.0366937 0.0273002 -0.867327" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0402189 0.0166997 0.001" pos="0.20698 -0.745658 0.760888" quat="0.846325 -0.441406 -0.173734 0.242302" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108622 0.0478196 0.001" pos="0.0180746 -0.755568 0.82644" quat="0.416689 0.01176 -0.731246 0.539917" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103697 0.0440945 0.001" pos="0.285575 -0.71688 0.73916" quat="0.939893 0.28018 0.0835148 0.176422" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0849563 0.0259862 0.001" pos="-0.251113 -0.319565 0.511899" quat="0.421577 -0.266967 0.241664 0.832226" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0618914 0.0210653 0.001" pos="0.0749427 -0.256336 0.655016" quat="0.441121 0.0514609 0.0519355 0.894464" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0693757 0.0212133 0.001" pos="0.0866241 -0.53868 0.880144" quat="0.562785 0.686164 0.180127 0.424272" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0404042 0.015 0.001" pos="-0.252966 -0.544701 0.520465" quat="0.488841 -0.104478 0.484191 0.718107" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0664059 0.0261064 0.001" pos="0.0575264 -0.523893 0.857554" quat="0.652971 0.417921 0.163572 0.610095" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0578967 0.0246069 0.001" pos="0.202144 -0.445846 0.641167" quat="0.720228 -0.0321504 -0.675087 -0.15651" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.07161 0.0239661 0.001" pos="-0.170588 -0.310079 0.537802" quat="0.797876 -0.0527256 0.191723 0.569084" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0714882 0.0302198 0.001" pos="0.0853251 -0.227679 0.514588" quat="0.885254 0.425523 0.156344 0.103977" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.112787 0.0497359 0.001" pos="0.256936 -0.779791 0.704975" quat="0.898937 -0.429037 -0.0359558 -0.0809142" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.114007 0.0349614 0.001" pos="0.15856 -0.465658 0.827009" quat="0.815197 -0.485351 -0.194553 0.249073" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0943083 0.0304614 0.001" pos="-0.0714371 -0.406465 0.699641" quat="0.748064 -0.0739421 -0.364519 0.549599" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0854731 0.0379983 0.001" pos="-0.128092 -0.790944 0.520487" quat="0.871489 0.0154975 -0.19146 -0.451232" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.102892 0.0448115 0.001" pos="0.253207 -0.859139 0.742427" quat="0.889636 -0.0304096 0.116802 -0.440431" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0940689 0.0355499 0.001" pos="-0.0439143 -0.379501 0.607357" quat="0.691631 0.329795 0.385089 0.514382" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0827195 0.0367531 0.001" pos="0.115604 -0.402575 0.69031" quat="0.692283 -0.0168614 -0.415224 -0.589957" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120534 0.036284 0.001" pos="0.00741808 -0.474674 0.799847" quat="0.574668 0.0491776 -0.0854866 0.812423" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.105737 0.0442479 0.001" pos="0.252706 -0.726631 0.699028" quat="0.896683 -0.414667 -0.0231784 0.153214" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0561145 0.0193515 0.001" pos="0.372297 -0.529535 0.404249" quat="0.723156 0.428953 0.351777 -0.411459" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.06914 0.021542 0.001" pos="-0.0225413 -0.657554 0.856502" quat="0.373299 -0.0169826 -0.0913812 -0.923043" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0464555 0.015 0.001" pos="-0.191183 -0.4136 0.610259" quat="0.707399 0.0959659 -0.587063 0.381751" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0616703 0.025269 0.001" pos="0.140769 -0.303449 0.65455" quat="0.542333 0.360409 -0.32605 0.685326" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.113219 0.0383312 0.001" pos="0.275538 -0.693738 0.718154" quat="0.956277 -0.153773 -0.0359383 0.246164" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0882594 0.0269887 0.001" pos="0.00623071 -0.295184 0.656951" quat="0.910772 -0.0313941 0.0742835 0.404957" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.124838 0.05 0.001" pos="-0.275006 -0.593806 0.699126" quat="0.180974 -0.59892 -0.102946 -0.773269" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.060854 0.0230044 0.001" pos="-0.137881 -0.327093 0.717369" quat="0.505149 -0.0349361 -0.125498 0.853144" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.107521 0.033466 0.001" pos="0.00644974 -0.44597 0.719265" quat="0.936002 0.0962319 -0.283972 -0.184387" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.045014 0.0181131 0.001" pos="0.185941 -0.724769 0.756468" quat="0.836464 -0.281982 -0.301761 0.360215" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.123732 0.05 0.001" pos="-0.246993 -0.775947 0.368536" quat="0.551739 0.283284 0.261134 -0.739691" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0981894 0.0340602 0.001" pos="0.0954565 -0.217319 0.601836" quat="0.812515 -0.477483 -0.329398 -0.0576724" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0559313 0.0228052 0.001" pos="-0.255209 -0.523204 0.555362" quat="0.356434 -0.0771134 0.503468 0.783281" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0719181 0.0222744 0.001" pos="0.103615 -0.857965 0.672318" quat="0.655423 -0.241926 0.461821 -0.546455" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.103785 0.0427519 0.001" pos="-0.32683 -0.482872 0.578532" quat="0.210017 0.148663 0.0679601 -0.963937" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11135 0.0426297 0.001" pos="0.182204 -0.882846 0.665634" quat="0.822334 0.141952 0.0670525 -0.546919" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.122368 0.0430722 0.001" pos="0.254204 -0.278901 0.668847" quat="0.865661 0.480931 0.0298876 0.135806" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0709908 0.0247809 0.001" pos="0.174766 -0.253895 0.600339" quat="0.709999 0.249904 0.195413 0.6287" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.111407 0.0469034 0.001" pos="0.244095 -0.869631 0.727427" quat="0.876653 0.224247 0.0397177 -0.423811" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0598532 0.0256955 0.001" pos="0.0675559 -0.222753 0.501033" quat="0.952628 0.0742172 0.2321 0.181996" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0978922 0.0395312 0.001" pos="0.16621 -0.899544 0.799531" quat="0.614904 0.252493 -0.331962 -0.669284" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0455766 0.015 0.001" pos="-0.0565527 -0.530653 0.718182" quat="0.909165 -0.175002 -0.261122 -0.273146" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0592077 0.0262325 0.001" pos="0.362424 -0.491627 0.401808" quat="0.828185 0.278501 0.482343 -0.0623854" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.074582 0.0257686 0.001" pos="0.37885 -0.596007 0.453209" quat="0.801346 -0.0303696 0.114923 -0.586272" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.082383 0.0308082 0.001" pos="-0.0616692 -0.420889 0.771934" quat="0.490445 -0.357994 -0.19554 -0.770109" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0728178 0.0235954 0.001" pos="-0.0330142 -0.650878 0.855116" quat="0.304742 -0.0472856 0.0169288 -0.95111" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0768253 0.0287132 0.001" pos="0.136687 -0.839301 0.710249" quat="0.636418 -0.107673 0.00137798 -0.763791" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0953675 0.0298363 0.001" pos="-0.317541 -0.424024 0.518678" quat="0.126239 -0.287192 0.0950371 0.94475" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0479173 0.0151696 0.001" pos="-0.0639113 -0.557344 0.668554" quat="0.795808 -0.18395 -0.0816919 -0.57112" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.118212 0.05 0.001" pos="-0.220614 -0.448925 0.714892" quat="0.191722 0.0973729 -0.556687 -0.80241" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0769505 0.0284463 0.001" pos="-0.0121707 -0.675555 0.859073" quat="0.450445 -0.147907 0.133164 -0.870339" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0823468 0.0311387 0.001" pos="0.111984 -0.89599 0.71203" quat="0.728264 -0.180827 0.35589 -0.557024" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.092146 0.0279754 0.001" pos="0.0787248 -0.396906 0.703484" quat="0.391369 -0.390622 0.0690397 -0.830348" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.117339 0.0372008 0.001" pos="0.229072 -0.883706 0.709805" quat="0.919877 -0.0375657 0.118563 -0.371965" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0922195 0.0277386 0.001" pos="0.0501238 -0.890906 0.705476" quat="0.515707 0.0315295 0.264038 -0.814455" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0858218 0.038162 0.001" pos="0.0648284 -0.220249 0.455579" quat="0.886706 -0.0503294 0.391274 0.241092" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0796284 0.0288044 0.001" pos="0.0842767 -0.23682 0.613158" quat="0.533707 -0.182067 -0.200043 0.801244" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0430831 0.015 0.001" pos="0.227135 -0.755022 0.796213" quat="0.923244 0.243052 0.0347699 0.295528" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.116223 0.0416253 0.001" pos="0.211276 -0.228246 0.61586" quat="0.612929 -0.688237 -0.251006 0.296046" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0480475 0.0156251 0.001" pos="-0.0448798 -0.365441 0.707892" quat="0.883572 -0.322473 -0.299929 0.15923" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0913751 0.0393271 0.001" pos="0.195926 -0.811128 0.778964" quat="0.937909 -0.255915 -0.19904 -0.123358" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0623261 0.0197768 0.001" pos="-0.10188 -0.817032 0.371152" quat="0.637757 0.327635 0.36197 -0.595734" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0766472 0.0280693 0.001" pos="0.387749 -0.421199 0.44175" quat="0.871994 0.382224 0.292172 -0.0903681" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.108141 0.044663 0.001" pos="-0.00187302 -0.483126 0.746696" quat="0.918394 0.160129 -0.329052 0.15045" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.107878 0.0452652 0.001" pos="0.167176 -0.542188 0.864659" quat="0.909129 0.356013 -0.197208 0.0885882" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0552645 0.0178063 0.001" pos="0.0737084 -0.228099 0.54724" quat="0.931547 0.327755 -0.0484937 0.149815" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0709817 0.0230351 0.001" pos="0.285971 -0.464558 0.586029" quat="0.940378 -0.232154 0.0205496 -0.247734" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0570089 0.0200804 0.001" pos="0.117128 -0.455852 0.65826" quat="0.328657 -0.330948 -0.0806563 -0.880881" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0885408 0.0274082 0.001" pos="-0.0921228 -0.606705 0.697628" quat="0.686238 0.230694 -0.345847 -0.596865" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0745424 0.0283085 0.001" pos="0.298288 -0.398387 0.573391" quat="0.57949 0.336154 -0.448641 0.591534" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0823901 0.0360444 0.001" pos="0.227735 -0.708993 0.812574" quat="0.878955 -0.00904083 -0.181473 0.440934" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0664487 0.0264169 0.001" pos="0.0431388 -0.351782 0.624197" quat="0.146761 -0.188326 -0.309818 -0.92033" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.120952 0.0499791 0.001" pos="0.112295 -0.898491 0.813683" quat="0.336644 -0.415946 0.449267 -0.715415" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.099407 0.0369831 0.001" pos="-0.125769 -0.322564 0.517767" quat="0.824869 -0.150113 0.0368352 0.543783" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0781214 0.0350687 0.001" pos="-0.225579 -0.389285 0.651129" quat="0.364306 0.585193 0.0460316 0.722988" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0460002 0.0171997 0.001" pos="-0.231696 -0.655185 0.575454" quat="0.464418 -0.377177 0.0769357 -0.797581" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0965008 0.0418595 0.001" pos="0.174104 -0.477553 0.787012" quat="0.889568 0.255124 0.213444 0.313085" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0516004 0.0190541 0.001" pos="0.151778 -0.818284 0.789018" quat="0.499088 -0.0835691 -0.241136 -0.828119" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.10979 0.0485199 0.001" pos="0.0918548 -0.862686 0.820829" quat="0.362583 -0.269871 0.0410877 -0.891075" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.10262 0.0313883 0.001" pos="-0.00357476 -0.354333 0.765674" quat="0.939736 -0.175292 -0.265082 0.126098" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.100438 -0.334114 0.3" quat="0.926862 0 0 -0.375402" material="board"/>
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
    <body name="avocado" pos="0.00956246 -0.374114 0.554922" quat="0.995925 -0.0167353 0.0886168 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198122 0.0198122 0.0280836" pos="0 0 -0.00115798" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0188046 0.0188046 0.0277187" pos="0 0 0.00152283" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0272416 0.00194799 8.52724e-05 0.0443884" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00194799 8.52724e-05 0.0443884 0.00779195 0.000341089 0.0615353" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00779195 0.000341089 0.0615353 0.0175319 0.000767451 0.0786821" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0167282 -0.10498 0.524133" xyaxes="-0.998542 -0.0539748 0 -0.00424132 0.078465 0.996908" fovy="69.4"/>
  </worldbody>
</mujoco>
