<mujoco model="hard-v2-090">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.36032" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.36032 0.0148189 -0.463266 0.502931" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0148189 -0.463266 0.502931 -0.0294151 -0.38937 0.561585" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0294151 -0.38937 0.561585 -0.0782213 -0.341135 0.576846" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0294151 -0.38937 0.561585 -0.0760656 -0.326976 0.567362" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0148189 -0.463266 0.502931 0.0533962 -0.402855 0.582608" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0533962 -0.402855 0.582608 0.0872509 -0.342811 0.598732" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0533962 -0.402855 0.582608 0.0420232 -0.338959 0.620466" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0533962 -0.402855 0.582608 0.0449284 -0.330151 0.622698" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0148189 -0.463266 0.502931 0.0545264 -0.441476 0.579279" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0545264 -0.441476 0.579279 0.0901503 -0.440022 0.639408" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0545264 -0.441476 0.579279 0.0959339 -0.429884 0.622793" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0545264 -0.441476 0.579279 0.098392 -0.40264 0.619307" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.36032 -0.0852028 -0.564478 0.518222" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0852028 -0.564478 0.518222 -0.162472 -0.626051 0.600092" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.162472 -0.626051 0.600092 -0.254323 -0.635827 0.64144" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.162472 -0.626051 0.600092 -0.233518 -0.623785 0.663586" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.162472 -0.626051 0.600092 -0.222339 -0.696525 0.64049" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0852028 -0.564478 0.518222 -0.142679 -0.537438 0.619805" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.142679 -0.537438 0.619805 -0.174963 -0.481272 0.673002" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.142679 -0.537438 0.619805 -0.157888 -0.500085 0.680102" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0852028 -0.564478 0.518222 -0.21605 -0.568142 0.562468" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.21605 -0.568142 0.562468 -0.282882 -0.596978 0.633388" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.21605 -0.568142 0.562468 -0.309687 -0.57826 0.568561" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.36032 0.0590204 -0.627988 0.519401" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0590204 -0.627988 0.519401 0.144332 -0.618881 0.649741" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.144332 -0.618881 0.649741 0.217805 -0.637989 0.710724" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.144332 -0.618881 0.649741 0.226283 -0.609654 0.712075" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0590204 -0.627988 0.519401 0.0767518 -0.720155 0.609912" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0767518 -0.720155 0.609912 0.0610142 -0.788391 0.656661" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0767518 -0.720155 0.609912 0.115315 -0.754685 0.69063" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.156895 -0.502525 0.676163 0.0141537 -0.360822 0.631525" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.110135 0.0378435 0.001" pos="0.0722624 -0.4945 0.723602" quat="0.309185 -0.57576 0.0317818 -0.756237" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0592863 0.0230625 0.001" pos="-0.254786 -0.685928 0.687837" quat="0.517723 -0.380541 -0.119978 -0.756807" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0530722 0.0200247 0.001" pos="-0.286554 -0.577952 0.657108" quat="0.321913 0.399538 0.504439 0.694466" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0546338 0.0172932 0.001" pos="-0.222277 -0.509495 0.713076" quat="0.1471 -0.357579 0.139365 -0.911634" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.119625 0.036941 0.001" pos="-0.0179074 -0.219451 0.529229" quat="0.803689 -0.18954 0.038236 0.562758" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0416075 0.0174689 0.001" pos="-0.0973861 -0.381701 0.595257" quat="0.117577 -0.248906 -0.0266839 -0.960994" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.119011 0.0499826 0.001" pos="0.214721 -0.444387 0.595016" quat="0.966304 0.213978 0.135406 -0.0462159" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0446096 0.015 0.001" pos="-0.305649 -0.549284 0.658701" quat="0.536904 0.0687746 -0.327972 0.774234" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0408128 0.0151687 0.001" pos="-0.333399 -0.547508 0.531568" quat="0.412353 -0.257587 0.278101 0.828416" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0625367 0.0219526 0.001" pos="0.28943 -0.619473 0.668166" quat="0.902356 -0.304896 0.302914 0.0321785" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0898243 0.0369691 0.001" pos="0.143001 -0.825166 0.709968" quat="0.866016 -0.374646 -0.17428 -0.281573" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0565198 0.0198272 0.001" pos="0.0683618 -0.741689 0.740059" quat="0.224174 0.375479 -0.308785 0.844638" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.124161 0.0400746 0.001" pos="-0.21596 -0.814143 0.566387" quat="0.703248 0.168403 0.221972 -0.654073" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0999714 0.0416744 0.001" pos="-0.222505 -0.570876 0.714308" quat="0.805178 0.00167996 -0.587477 0.0809776" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0493871 0.0154228 0.001" pos="-0.298594 -0.608859 0.60325" quat="0.128346 -0.37382 -0.257498 0.881749" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0539558 0.0190312 0.001" pos="-0.290457 -0.650883 0.587938" quat="0.279394 0.30385 0.378717 -0.828364" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0926817 0.0332786 0.001" pos="-0.0745039 -0.263652 0.480282" quat="0.7119 -0.0212186 0.555172 0.429573" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.124967 0.0464312 0.001" pos="-0.345821 -0.677887 0.599932" quat="0.297965 0.1002 0.489648 -0.813278" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0959484 0.0304873 0.001" pos="0.0323745 -0.383165 0.715163" quat="0.249506 0.421158 0.0948733 0.866817" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0539314 0.0162734 0.001" pos="0.0993585 -0.307688 0.642519" quat="0.792601 -0.536349 -0.271264 0.102614" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0577725 0.0179378 0.001" pos="-0.327072 -0.619961 0.516882" quat="0.313812 0.447668 -0.0751304 -0.833949" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0695767 0.0250008 0.001" pos="-0.199644 -0.522031 0.735967" quat="0.402181 -0.396634 -0.318147 -0.76139" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0763677 0.0307072 0.001" pos="-0.124742 -0.416196 0.665543" quat="0.808822 0.164916 0.205683 0.525646" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.087693 0.0338263 0.001" pos="-0.291317 -0.57687 0.575064" quat="0.354493 -0.196187 0.223258 0.886567" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0487594 0.0201976 0.001" pos="0.149186 -0.429162 0.619611" quat="0.889595 -0.425735 0.0896224 0.139061" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0943974 0.0327364 0.001" pos="0.0397314 -0.376914 0.689565" quat="0.306068 0.474205 0.0224517 0.825196" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.086351 0.0353612 0.001" pos="0.0210976 -0.772509 0.707084" quat="0.270252 -0.251859 -0.250906 -0.89475" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0924138 0.0291775 0.001" pos="0.135942 -0.326197 0.654238" quat="0.944604 0.114003 -0.221819 0.213361" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0445345 0.0184748 0.001" pos="-0.203076 -0.470766 0.622526" quat="0.388541 -0.106811 0.439894 0.802571" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0608005 0.0271722 0.001" pos="-0.126 -0.458864 0.615498" quat="0.749095 -0.260286 -0.0723768 0.604871" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0883686 0.0357711 0.001" pos="-0.242508 -0.615006 0.726822" quat="0.798122 -0.241434 -0.48851 -0.257038" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0994398 0.0349511 0.001" pos="0.311499 -0.602642 0.639463" quat="0.945791 0.0927911 0.311189 0.00552732" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0920446 0.0363068 0.001" pos="0.139848 -0.315246 0.513677" quat="0.872514 -0.0845811 0.420174 0.234561" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0642853 0.0224141 0.001" pos="0.0968743 -0.515681 0.643221" quat="0.740338 -0.227359 0.0307373 -0.631873" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0626327 0.0233837 0.001" pos="-0.254363 -0.704946 0.625341" quat="0.561021 -0.0428757 0.100569 -0.82055" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0837907 0.0317932 0.001" pos="-0.288441 -0.57358 0.605125" quat="0.353147 -0.0404129 0.505763 0.786039" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113243 0.0394172 0.001" pos="-0.211241 -0.633866 0.721277" quat="0.832683 -0.112538 -0.467905 -0.273934" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0804793 0.0307592 0.001" pos="-0.190276 -0.569977 0.726927" quat="0.417595 -0.361289 -0.114642 -0.825798" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0525978 0.0224944 0.001" pos="0.138797 -0.482031 0.626392" quat="0.867372 -0.254379 0.0918253 -0.417763" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0828617 0.0258881 0.001" pos="0.0882265 -0.297909 0.516982" quat="0.675709 -0.294805 0.335005 0.586753" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.051067 0.0220867 0.001" pos="0.0734519 -0.325934 0.678893" quat="0.771399 0.340782 -0.450781 0.292588" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.119414 0.046962 0.001" pos="-0.266669 -0.727357 0.657265" quat="0.606712 0.430942 -0.484432 -0.459907" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.116402 0.0439044 0.001" pos="0.085574 -0.257828 0.498525" quat="0.679987 -0.17674 0.409479 0.581987" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.109389 0.0395982 0.001" pos="-0.0604036 -0.804752 0.678168" quat="0.0814013 -0.0729067 -0.187765 -0.976116" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0778089 0.030404 0.001" pos="0.244084 -0.694283 0.713506" quat="0.6107 -0.581745 0.28019 -0.45838" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0722134 0.0243299 0.001" pos="0.256202 -0.558344 0.653587" quat="0.904744 -0.0735726 0.213063 0.361428" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0729342 0.0319916 0.001" pos="-0.347193 -0.657789 0.569524" quat="0.520311 -0.126537 0.189621 -0.822987" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.068412 0.0270979 0.001" pos="-0.00611851 -0.363049 0.671198" quat="0.0564669 -0.427459 -0.115701 -0.89482" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0686175 0.0220686 0.001" pos="0.043115 -0.271792 0.598453" quat="0.483194 0.0510684 0.0952779 0.868814" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121223 0.047361 0.001" pos="0.143293 -0.272136 0.564718" quat="0.776989 -0.494109 -0.0522678 0.386539" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0887386 0.0294776 0.001" pos="-0.319477 -0.568095 0.599403" quat="0.335401 -0.252554 -0.0890282 0.903215" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0574219 0.022064 0.001" pos="-0.245815 -0.571016 0.680693" quat="0.78481 0.0707265 -0.580042 0.206451" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.108888 0.0420725 0.001" pos="0.165752 -0.325792 0.693052" quat="0.849547 0.308367 -0.369987 0.215149" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0801467 0.034496 0.001" pos="-0.309103 -0.66875 0.667938" quat="0.198795 0.0673085 -0.427932 0.879104" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0671814 0.0298636 0.001" pos="0.0355773 -0.292607 0.578164" quat="0.455225 -0.213279 -0.190382 0.84323" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0979684 0.0345055 0.001" pos="0.171216 -0.573042 0.772903" quat="0.690752 0.128194 -0.556039 0.444127" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0815859 0.0328508 0.001" pos="-0.0432841 -0.363889 0.607374" quat="0.0785875 0.10198 0.312664 0.941098" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0931283 0.0284744 0.001" pos="-0.374132 -0.492625 0.554238" quat="0.429043 -0.133857 -0.121741 0.884977" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.104196 0.0391148 0.001" pos="-0.319936 -0.679683 0.539227" quat="0.535473 0.100419 0.0533918 -0.83686" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0796302 0.0323576 0.001" pos="0.277554 -0.554536 0.660378" quat="0.910446 0.0430991 0.264899 0.314735" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0582763 0.0262 0.001" pos="-0.219078 -0.679669 0.699675" quat="0.635824 -0.322959 -0.168053 -0.680576" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.116994 0.05 0.001" pos="0.226872 -0.750901 0.657984" quat="0.685884 -0.444473 0.398958 -0.415738" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0750898 0.0244475 0.001" pos="0.295007 -0.601226 0.656364" quat="0.935304 -0.163463 0.296033 0.104165" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0439425 0.0173498 0.001" pos="0.24011 -0.665844 0.666771" quat="0.865447 0.289584 0.168398 -0.372539" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.107423 0.0401598 0.001" pos="-0.34559 -0.623153 0.654928" quat="0.277584 -0.374286 -0.120845 -0.876501" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0903455 0.0364035 0.001" pos="-0.138236 -0.297614 0.645322" quat="0.306071 0.32418 -0.330224 0.831973" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0638017 0.0271865 0.001" pos="0.233524 -0.712497 0.700076" quat="0.753396 0.251131 -0.141417 -0.591041" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.060881 0.0185826 0.001" pos="-0.229165 -0.556095 0.68636" quat="0.391817 0.548511 0.354633 0.647959" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0482509 0.0184023 0.001" pos="0.176266 -0.759967 0.676442" quat="0.750567 0.651382 0.0449772 -0.101622" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0954778 0.0323126 0.001" pos="0.0297674 -0.869136 0.588037" quat="0.477243 0.361693 0.0447449 -0.799634" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107448 0.0340673 0.001" pos="0.163505 -0.336059 0.582487" quat="0.847312 -0.240787 0.0608346 0.469449" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0897688 0.0372978 0.001" pos="-0.181798 -0.789993 0.628263" quat="0.818715 -0.0838111 0.114902 -0.556308" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.110198 0.0380827 0.001" pos="-0.134309 -0.313353 0.472383" quat="0.37285 -0.328794 0.430219 0.753517" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0888111 0.036289 0.001" pos="-0.28669 -0.534484 0.716194" quat="0.679654 0.140454 -0.475008 0.541028" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102946 0.0422079 0.001" pos="0.0191763 -0.25271 0.601272" quat="0.481565 -0.0528252 -0.140102 0.863525" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.122892 0.0471522 0.001" pos="-0.285771 -0.461304 0.604127" quat="0.19194 -0.142329 0.253059 0.937477" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0555445 0.0183487 0.001" pos="-0.0136929 -0.347852 0.653062" quat="0.0601524 0.292588 -0.105638 0.94848" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0721958 0.0261843 0.001" pos="-0.157982 -0.334769 0.538516" quat="0.0671199 0.160527 0.129777 -0.976158" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.112455 0.0365968 0.001" pos="0.0615311 -0.332544 0.697533" quat="0.558426 0.230651 -0.207252 0.76942" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.045761 0.019061 0.001" pos="0.146453 -0.764163 0.630679" quat="0.949667 -0.137504 0.18725 -0.21015" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0482133 0.0168978 0.001" pos="0.145352 -0.340275 0.575801" quat="0.9804 0.0698548 0.183215 0.0191737" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0631528 0.0248402 0.001" pos="0.233174 -0.538665 0.744028" quat="0.632069 0.380229 0.0799071 0.670469" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0592051 0.02001 0.001" pos="-0.332333 -0.639711 0.58796" quat="0.34938 -0.384104 0.425941 -0.740927" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0916412 0.0277967 0.001" pos="-0.111358 -0.290245 0.489184" quat="0.526675 -0.259322 0.448579 0.673901" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0709029 0.0312928 0.001" pos="-0.30766 -0.670396 0.602114" quat="0.542575 0.154251 0.0273473 -0.82527" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106182 0.041777 0.001" pos="0.228115 -0.503841 0.666723" quat="0.641522 -0.533524 -0.310638 0.455309" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0451744 0.0179877 0.001" pos="-0.29441 -0.647166 0.598019" quat="0.0944523 0.397482 -0.0201974 -0.912513" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0524748 0.0181573 0.001" pos="-0.014443 -0.339075 0.653147" quat="-0.0738325 0.264769 0.37179 0.886689" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0466708 0.0162097 0.001" pos="0.048838 -0.302425 0.574626" quat="0.72723 -0.106437 0.357819 0.575997" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.115601 0.0400372 0.001" pos="-0.291277 -0.511339 0.643698" quat="0.492969 -0.0982078 -0.0647981 0.862055" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106606 0.0356948 0.001" pos="-0.291173 -0.73776 0.551674" quat="0.341799 0.291583 0.330443 -0.830036" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0448989 0.0190016 0.001" pos="-0.212393 -0.517199 0.67664" quat="0.0259186 -0.113878 0.367511 -0.922657" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0772875 0.0253795 0.001" pos="0.0970206 -0.318849 0.691795" quat="0.811424 0.373576 -0.341963 0.291708" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0547208 0.0204507 0.001" pos="0.163415 -0.631491 0.745812" quat="0.0629327 -0.625137 -0.0343008 -0.777217" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109159 0.0480412 0.001" pos="-0.301728 -0.626927 0.534513" quat="-0.202492 -0.337209 -0.514934 0.761663" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0762054 0.0241898 0.001" pos="-0.24718 -0.728159 0.564071" quat="0.458382 0.276471 0.331683 -0.776811" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0451728 0.0164458 0.001" pos="-0.341564 -0.544894 0.529943" quat="0.276829 -0.398104 -0.0916287 0.869761" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.102499 0.0308621 0.001" pos="0.0209108 -0.816244 0.691966" quat="0.255234 -0.346945 0.37694 -0.820001" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0754383 0.0292663 0.001" pos="-0.256646 -0.55847 0.661943" quat="0.532496 0.0843978 -0.251586 0.80376" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.120137 0.0431896 0.001" pos="-0.0880334 -0.269328 0.449303" quat="0.520789 -0.406333 0.295711 0.690092" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.105943 -0.345071 0.3" quat="0.921571 0 0 -0.388209" material="board"/>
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
    <body name="avocado" pos="0.00405666 -0.385071 0.521853" quat="0.991308 -0.0384159 0.125831 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212859 0.0212859 0.0292337" pos="0 0 -0.00181116" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0196911 0.0196911 0.0286631" pos="0 0 0.00238179" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290449 -0.00197972 0.0017475 0.0561102" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00197972 0.0017475 0.0561102 -0.00791887 0.00698999 0.0831755" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00791887 0.00698999 0.0831755 -0.0178175 0.0157275 0.110241" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0483291 -0.0613011 0.548715" xyaxes="-0.993476 0.114042 0 -0.0160393 -0.139726 0.99006" fovy="69.4"/>
  </worldbody>
</mujoco>
