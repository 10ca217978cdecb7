<mujoco model="hard-v2-253">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.330932" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.330932 -0.0346863 -0.45552 0.470059" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0346863 -0.45552 0.470059 -0.107648 -0.382444 0.529681" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.107648 -0.382444 0.529681 -0.128862 -0.342088 0.599593" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.107648 -0.382444 0.529681 -0.177549 -0.357153 0.565671" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.107648 -0.382444 0.529681 -0.165623 -0.321578 0.534122" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0346863 -0.45552 0.470059 -0.0517214 -0.376113 0.528227" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0517214 -0.376113 0.528227 -0.026094 -0.315928 0.563565" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0517214 -0.376113 0.528227 -0.0394342 -0.327478 0.572352" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0346863 -0.45552 0.470059 -0.0341529 -0.423169 0.578359" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0341529 -0.423169 0.578359 -0.0109158 -0.378841 0.637477" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0341529 -0.423169 0.578359 -0.055464 -0.417013 0.645398" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.330932 -0.0333444 -0.611572 0.589028" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0333444 -0.611572 0.589028 -0.0124854 -0.652869 0.766301" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0124854 -0.652869 0.766301 0.0180316 -0.641072 0.890146" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0124854 -0.652869 0.766301 -0.00110249 -0.622759 0.895852" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0124854 -0.652869 0.766301 0.0120673 -0.634101 0.898832" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0333444 -0.611572 0.589028 0.0157796 -0.730173 0.773234" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0157796 -0.730173 0.773234 0.00688524 -0.773676 0.93611" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0157796 -0.730173 0.773234 -0.0129453 -0.78081 0.899363" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0157796 -0.730173 0.773234 -0.0110963 -0.825893 0.893423" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0333444 -0.611572 0.589028 -0.00185182 -0.68776 0.762503" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.00185182 -0.68776 0.762503 -0.0377129 -0.705233 0.896466" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.00185182 -0.68776 0.762503 -0.0321602 -0.764843 0.86677" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.00185182 -0.68776 0.762503 0.0650885 -0.688775 0.893406" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.330932 0.165675 -0.535824 0.548588" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.165675 -0.535824 0.548588 0.206755 -0.559243 0.719412" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.206755 -0.559243 0.719412 0.201292 -0.544244 0.827597" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.206755 -0.559243 0.719412 0.195873 -0.570981 0.834428" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.206755 -0.559243 0.719412 0.257329 -0.623488 0.834501" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.165675 -0.535824 0.548588 0.259644 -0.470393 0.729145" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.259644 -0.470393 0.729145 0.379311 -0.421322 0.800632" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.259644 -0.470393 0.729145 0.282926 -0.423773 0.874594" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.165675 -0.535824 0.548588 0.310613 -0.606573 0.625603" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.310613 -0.606573 0.625603 0.391954 -0.601802 0.715582" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.310613 -0.606573 0.625603 0.393757 -0.611762 0.736887" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.259644 -0.470393 0.729145 0.00496216 -0.37393 0.692433" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.067797 0.02928 0.001" pos="0.316424 -0.670986 0.803395" quat="0.801791 -0.470994 0.319305 -0.182591" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0644248 0.0208138 0.001" pos="0.152575 -0.634836 0.828787" quat="0.461258 0.0809825 -0.257203 -0.845299" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0556319 0.0178989 0.001" pos="0.0264664 -0.719422 0.913463" quat="0.950543 0.13485 -0.266713 -0.0845399" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0664365 0.0293971 0.001" pos="0.440632 -0.655483 0.69089" quat="0.943852 -0.0430463 0.163392 -0.283891" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.110203 0.0458371 0.001" pos="0.35447 -0.699526 0.817074" quat="0.508043 -0.291549 -0.176342 -0.791072" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0687413 0.0228929 0.001" pos="-0.0164322 -0.568505 0.912336" quat="0.540524 -0.0658475 -0.354808 0.760006" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0901991 0.0288255 0.001" pos="-0.045393 -0.551984 0.833566" quat="0.483844 0.26241 0.22808 0.803129" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0465154 0.0189854 0.001" pos="0.259094 -0.371708 0.857367" quat="0.56913 0.0761532 0.0977804 0.812853" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.047557 0.0183311 0.001" pos="0.306114 -0.391607 0.782041" quat="0.678713 0.0896313 -0.175 0.707594" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0667494 0.0297641 0.001" pos="0.361646 -0.571122 0.800134" quat="0.406451 0.372018 -0.213301 0.806786" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.106676 0.0416084 0.001" pos="0.232325 -0.741703 0.820185" quat="0.623244 0.0939065 -0.0225378 -0.776042" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0921485 0.0400794 0.001" pos="-0.185192 -0.45043 0.586429" quat="0.422019 -0.196878 -0.122594 -0.876419" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11257 0.0422892 0.001" pos="0.0963952 -0.641489 0.810891" quat="0.308087 -0.0405909 -0.039904 -0.949654" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0668467 0.025767 0.001" pos="-0.204644 -0.365839 0.619389" quat="0.17748 -0.0745012 -0.287546 -0.938226" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0883543 0.0382336 0.001" pos="0.0913426 -0.375729 0.631034" quat="0.976377 -0.213862 0.0146439 0.0271256" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0637605 0.0197891 0.001" pos="0.0689681 -0.594446 0.88413" quat="0.870562 -0.443424 -0.127895 0.170702" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.070146 0.0217127 0.001" pos="-0.0982824 -0.266658 0.562992" quat="0.391059 -0.0387334 0.049595 0.918212" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.11908 0.0471812 0.001" pos="0.157205 -0.438467 0.898048" quat="0.0123834 -0.229848 -0.00404207 -0.973139" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.120451 0.0459697 0.001" pos="-0.00994778 -0.782945 0.939782" quat="0.529186 0.0194054 -0.559015 -0.638034" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0898216 0.0315888 0.001" pos="0.0214705 -0.78483 0.929105" quat="0.874611 -0.124277 -0.121896 -0.452496" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0612792 0.0214892 0.001" pos="-0.0869297 -0.785437 0.892063" quat="0.0497001 -0.0167118 0.205392 -0.977274" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0686016 0.0233799 0.001" pos="-0.0391951 -0.490591 0.681603" quat="0.660989 -0.400492 0.0554332 -0.63216" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0784719 0.0314224 0.001" pos="0.0169336 -0.370583 0.672168" quat="0.906317 -0.189773 -0.307476 0.219166" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0909658 0.0335395 0.001" pos="0.318109 -0.335819 0.833619" quat="0.750166 -0.354645 -0.179559 0.528429" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0625374 0.0268612 0.001" pos="-0.0201905 -0.775206 0.856581" quat="0.703658 0.172421 -0.258888 -0.638838" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0887875 0.0277095 0.001" pos="-0.105753 -0.242538 0.581492" quat="0.728543 -0.283816 -0.118731 0.612027" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0597521 0.0222092 0.001" pos="-0.218038 -0.322928 0.513918" quat="0.399147 -0.240527 0.366515 0.805292" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.115386 0.0493153 0.001" pos="-0.115583 -0.744218 0.944281" quat="0.0696988 0.141868 0.129992 0.978835" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0553506 0.0203078 0.001" pos="0.239517 -0.597593 0.84886" quat="0.860749 -0.168942 -0.136997 -0.460219" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0763763 0.0338712 0.001" pos="0.401462 -0.515309 0.714857" quat="0.790314 -0.0358529 -0.125511 0.598636" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.099385 0.0306407 0.001" pos="-0.0841652 -0.222396 0.532526" quat="0.406432 -0.284556 -0.248604 0.831888" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0984205 0.0395729 0.001" pos="-0.260382 -0.367296 0.490291" quat="-0.0897948 0.339686 -0.349136 -0.868709" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0968372 0.0392813 0.001" pos="0.433379 -0.700872 0.706765" quat="0.847067 0.139654 -0.103927 -0.502169" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0569769 0.0174546 0.001" pos="0.0433032 -0.312174 0.553359" quat="0.909537 0.408425 0.0720259 0.0272787" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0836004 0.0307519 0.001" pos="0.297332 -0.557127 0.895477" quat="0.808591 0.221438 -0.249708 0.484553" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0422958 0.015 0.001" pos="-0.0312795 -0.307327 0.518156" quat="0.788209 0.0847265 0.389423 0.468932" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0462144 0.0204653 0.001" pos="-0.021961 -0.71592 0.914799" quat="0.371008 0.32402 0.145123 0.858081" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0927641 0.039672 0.001" pos="-0.101571 -0.621968 0.906375" quat="0.428186 -0.0795783 -0.381388 0.815394" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0637097 0.0276363 0.001" pos="-0.0335281 -0.353728 0.643652" quat="0.512102 -0.531344 -0.314299 -0.597195" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0753642 0.0331282 0.001" pos="-0.0408303 -0.330441 0.666774" quat="0.762135 0.0110323 -0.146064 0.63063" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0786088 0.0273822 0.001" pos="0.0434563 -0.679389 0.925144" quat="0.908807 -0.276013 -0.310193 0.0408316" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.12057 0.0452767 0.001" pos="0.447963 -0.500721 0.6962" quat="0.886287 0.0926021 0.0738956 0.447728" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0468635 0.0185943 0.001" pos="-0.00744795 -0.694943 0.89562" quat="0.551958 -0.180577 -0.135144 -0.802789" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124851 0.045179 0.001" pos="0.324609 -0.602717 0.878903" quat="0.914942 0.350919 -0.192968 -0.0500015" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0467883 0.0160206 0.001" pos="0.0716444 -0.625617 0.893452" quat="0.788517 0.609801 0.0327744 0.0728725" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0936643 0.0315789 0.001" pos="0.0504584 -0.282379 0.536666" quat="0.865441 -0.413141 0.0301003 0.281816" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0972403 0.039464 0.001" pos="0.42173 -0.504871 0.681058" quat="0.858926 -0.0237565 0.0288326 0.510735" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0922072 0.0391267 0.001" pos="0.0495086 -0.28095 0.501011" quat="0.862677 -0.354365 0.182949 0.311036" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0413045 0.0179036 0.001" pos="-0.0607754 -0.281678 0.543134" quat="0.485506 -0.0032463 0.243952 0.8395" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0688726 0.0227288 0.001" pos="0.229859 -0.360448 0.880361" quat="0.432533 0.027116 -0.0835017 0.897334" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.119442 0.0490897 0.001" pos="0.0812803 -0.794838 0.928039" quat="0.804992 0.518084 -0.287611 0.0292491" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0859546 0.0315222 0.001" pos="0.411093 -0.541804 0.625647" quat="0.826008 -0.42012 -0.00540635 0.375741" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0789897 0.031749 0.001" pos="-0.106138 -0.494059 0.656181" quat="0.413618 -0.226489 0.261277 -0.842234" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108753 0.0459752 0.001" pos="-0.0858798 -0.280496 0.642321" quat="0.438407 -0.0701483 -0.184929 0.876744" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0431574 0.015 0.001" pos="-0.0350736 -0.599543 0.848027" quat="0.406296 0.187124 0.0850836 0.89032" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106299 0.042157 0.001" pos="0.3318 -0.658979 0.790989" quat="0.578296 -0.11724 -0.615428 -0.522568" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0526091 0.0165656 0.001" pos="-0.0292027 -0.292974 0.517573" quat="0.53303 -0.574295 -0.147982 0.603462" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0829143 0.0280587 0.001" pos="0.44267 -0.55265 0.678626" quat="0.935377 -0.122102 0.0754507 0.323215" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.102991 0.0393489 0.001" pos="0.477456 -0.530409 0.677408" quat="0.879435 0.302377 0.267498 0.252205" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.115407 0.05 0.001" pos="-0.0527588 -0.667276 0.931113" quat="0.464309 0.311784 -0.0327578 0.828333" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0573538 0.0190751 0.001" pos="-0.0846481 -0.790494 0.899362" quat="0.0658502 0.0127535 -0.189606 -0.979567" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0457814 0.0192295 0.001" pos="0.0765413 -0.630831 0.900936" quat="0.76148 0.184626 0.0185782 0.621061" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0573912 0.0181115 0.001" pos="0.0475672 -0.676857 0.871538" quat="0.924153 0.108833 -0.21916 -0.293368" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119675 0.0486585 0.001" pos="-0.123702 -0.306184 0.627475" quat="0.38802 0.273114 0.504758 0.721157" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.066852 0.0284067 0.001" pos="-0.0589187 -0.768542 0.830587" quat="0.511378 -0.0190315 0.0256404 -0.858763" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0555657 0.020831 0.001" pos="0.398882 -0.666002 0.741189" quat="0.734802 -0.158768 -0.131462 -0.646202" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0744829 0.0236037 0.001" pos="0.236343 -0.702991 0.807894" quat="0.622847 0.171247 -0.0956822 -0.757351" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0756164 0.0298708 0.001" pos="0.45665 -0.674023 0.717411" quat="0.905308 0.165667 0.0476708 -0.388199" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.057362 0.0206894 0.001" pos="0.0543137 -0.689288 0.859489" quat="0.928513 0.00211517 -0.116314 -0.352604" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.114753 0.0455677 0.001" pos="-0.125463 -0.228021 0.54648" quat="0.698886 0.0441629 0.228518 0.676304" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124809 0.0483473 0.001" pos="0.0180666 -0.503882 0.853235" quat="0.726654 0.177115 0.102433 0.655829" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0558253 0.0216493 0.001" pos="-0.0552153 -0.800943 0.925035" quat="0.23437 0.0120407 -0.224346 -0.94583" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0420807 0.0166381 0.001" pos="-0.0343631 -0.671146 0.886567" quat="0.391917 -0.289285 0.0205218 -0.873095" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.113075 0.0428377 0.001" pos="0.334765 -0.65881 0.738072" quat="0.943906 -0.0760913 0.191916 -0.25772" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.077906 0.0325796 0.001" pos="0.16472 -0.461789 0.82024" quat="0.546519 0.0144261 -0.0608609 0.835107" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0643936 0.0287328 0.001" pos="-0.0362005 -0.720133 0.94498" quat="0.558472 0.204093 -0.23321 0.76946" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0927487 0.0286416 0.001" pos="0.35188 -0.563161 0.807836" quat="0.171294 0.533572 0.0711531 0.825164" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0858816 0.0344122 0.001" pos="-0.0342783 -0.536667 0.856277" quat="0.595726 0.00557328 -0.032924 0.802493" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.113812 0.0423845 0.001" pos="0.117654 -0.560322 0.899701" quat="0.894449 -0.331373 -0.107617 0.280305" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0834315 0.0257124 0.001" pos="0.348588 -0.415107 0.746174" quat="0.96674 0.000390641 0.021902 0.254821" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.118839 0.0448363 0.001" pos="0.0564069 -0.513572 0.900906" quat="0.492181 0.634094 0.435458 0.407503" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.111528 0.0481522 0.001" pos="-0.135449 -0.207983 0.487271" quat="0.766899 0.176364 0.357135 0.503205" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0534725 0.022577 0.001" pos="-0.0330022 -0.727571 0.936052" quat="0.43891 0.395964 0.0731296 0.803257" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0854916 0.0371042 0.001" pos="-0.0597103 -0.511 0.679585" quat="0.683287 -0.0987816 -0.15713 -0.706166" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.113997 0.0453287 0.001" pos="0.282148 -0.333961 0.763424" quat="0.627633 -0.326859 -0.42382 0.565346" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0839292 0.034713 0.001" pos="0.244027 -0.720283 0.818988" quat="0.651495 0.0912432 0.0148806 -0.752999" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0793775 0.0266209 0.001" pos="-0.132507 -0.241281 0.51437" quat="0.669847 -0.427396 -0.211865 0.568991" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0624694 0.0272718 0.001" pos="0.341943 -0.595808 0.784478" quat="0.0585169 0.498887 0.0947345 0.859484" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100272 0.0328866 0.001" pos="0.0669456 -0.693172 0.902451" quat="0.871874 -0.114347 -0.415089 0.233369" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113458 0.0456983 0.001" pos="0.143168 -0.643933 0.876431" quat="0.975029 0.221988 -0.000318356 -0.00623865" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.046368 0.0184518 0.001" pos="0.423777 -0.66293 0.727046" quat="0.877228 0.0116243 0.0468132 -0.477644" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0817862 0.0364028 0.001" pos="0.10572 -0.580941 0.798249" quat="0.0112739 -0.101233 0.682193 -0.724042" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0860417 0.0306237 0.001" pos="-0.110841 -0.244596 0.580098" quat="0.719078 -0.268516 -0.102127 0.632769" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0416663 0.0158856 0.001" pos="-0.184667 -0.302016 0.559448" quat="0.581693 -0.290593 -0.272594 0.709141" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117061 0.0445106 0.001" pos="-0.0922908 -0.562828 0.919749" quat="0.258813 0.231114 0.190536 0.918313" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0569354 0.020605 0.001" pos="0.338438 -0.466946 0.857851" quat="0.961002 0.0612677 -0.161973 -0.215608" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0867405 0.0272824 0.001" pos="0.00569518 -0.877841 0.883534" quat="0.690253 0.327164 -0.225573 -0.604674" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0593728 0.0196207 0.001" pos="0.00949572 -0.699551 0.935435" quat="0.665602 0.245308 -0.132803 0.692214" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0946402 0.0368212 0.001" pos="0.125458 -0.654318 0.845268" quat="0.421746 -0.0317744 -0.0490366 -0.90483" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.102038 0.0333613 0.001" pos="0.0904451 -0.552637 0.879806" quat="0.870814 0.251978 0.110574 0.407385" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0676532 0.0225033 0.001" pos="0.391106 -0.689958 0.724583" quat="0.777589 -0.0320988 -0.0881084 -0.621741" material="leaf"/>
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
    <body name="avocado" pos="0.0234625 -0.370507 0.569874" quat="0.999171 0.0325638 -0.0244175 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204732 0.0204732 0.0257022" pos="0 0 -0.000945868" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.01954 0.01954 0.0254042" pos="0 0 0.00124388" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0246481 -0.00138807 0.000509923 0.0575248" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00138807 0.000509923 0.0575248 -0.00555228 0.00203969 0.0904016" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00555228 0.00203969 0.0904016 -0.0124926 0.0045893 0.123278" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0617267 -0.0425175 0.57062" xyaxes="-0.996048 0.0888146 0 0.00118865 0.0133306 0.99991" fovy="69.4"/>
  </worldbody>
</mujoco>
