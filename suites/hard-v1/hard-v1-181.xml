<mujoco model="hard-v1-181">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.2858" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.2858 -0.0426979 -0.445213 0.43942" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0426979 -0.445213 0.43942 -0.0608383 -0.356676 0.490612" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0608383 -0.356676 0.490612 -0.0826078 -0.29647 0.489519" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0608383 -0.356676 0.490612 -0.0975718 -0.296486 0.497741" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0426979 -0.445213 0.43942 -0.0728956 -0.356692 0.487533" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0728956 -0.356692 0.487533 -0.114178 -0.325873 0.540983" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0728956 -0.356692 0.487533 -0.0663911 -0.314793 0.53513" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0728956 -0.356692 0.487533 -0.0821004 -0.279379 0.500237" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.2858 -0.0261942 -0.608302 0.458033" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0261942 -0.608302 0.458033 -0.0885792 -0.730768 0.507698" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0885792 -0.730768 0.507698 -0.168939 -0.792484 0.557819" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0885792 -0.730768 0.507698 -0.127715 -0.825786 0.500315" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0261942 -0.608302 0.458033 -0.0188117 -0.679741 0.574872" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.0188117 -0.679741 0.574872 0.0169843 -0.715851 0.649122" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0188117 -0.679741 0.574872 -0.0214846 -0.684181 0.658147" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.2858 0.114057 -0.581936 0.525212" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.114057 -0.581936 0.525212 0.138068 -0.669978 0.671524" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.138068 -0.669978 0.671524 0.146212 -0.672669 0.788236" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.138068 -0.669978 0.671524 0.128737 -0.743849 0.745764" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.138068 -0.669978 0.671524 0.176224 -0.662254 0.785074" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.114057 -0.581936 0.525212 0.26904 -0.586542 0.637741" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.26904 -0.586542 0.637741 0.354619 -0.55498 0.755858" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.26904 -0.586542 0.637741 0.370333 -0.54116 0.737389" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.26904 -0.586542 0.637741 0.331843 -0.63477 0.746573" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.114057 -0.581936 0.525212 0.244651 -0.548378 0.684853" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.244651 -0.548378 0.684853 0.38393 -0.529181 0.740834" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.244651 -0.548378 0.684853 0.290689 -0.482976 0.824995" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.2858 0.0841111 -0.443553 0.443261" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0841111 -0.443553 0.443261 0.0987406 -0.33935 0.504105" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0987406 -0.33935 0.504105 0.134503 -0.271259 0.527735" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0987406 -0.33935 0.504105 0.139273 -0.290278 0.56889" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0987406 -0.33935 0.504105 0.114633 -0.298633 0.575836" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0841111 -0.443553 0.443261 0.111923 -0.412661 0.549677" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.111923 -0.412661 0.549677 0.129339 -0.406678 0.622939" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.111923 -0.412661 0.549677 0.163665 -0.403343 0.605082" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0841111 -0.443553 0.443261 0.117185 -0.34995 0.490161" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.117185 -0.34995 0.490161 0.112068 -0.293597 0.534101" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.117185 -0.34995 0.490161 0.105768 -0.294324 0.528638" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.117185 -0.34995 0.490161 0.17069 -0.295427 0.530068" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.24739 -0.544487 0.69319 0.0453101 -0.352278 0.669874" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.049215 0.0194696 0.001" pos="0.365785 -0.560816 0.646504" quat="0.938442 -0.220038 0.240182 0.114986" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.123419 0.0465883 0.001" pos="0.239289 -0.341178 0.637252" quat="0.863847 0.127526 -0.476191 -0.10367" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0597466 0.0211719 0.001" pos="0.0395709 -0.27686 0.507911" quat="0.183128 -0.101335 -0.0299968 0.977392" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.123106 0.0419983 0.001" pos="-0.0717423 -0.196849 0.554528" quat="0.774388 -0.208438 -0.22937 0.551604" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.110521 0.0352986 0.001" pos="0.396058 -0.467182 0.681848" quat="0.579353 0.665467 0.437605 0.173221" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0604551 0.0229751 0.001" pos="0.34523 -0.622917 0.77407" quat="0.746751 -0.000150028 -0.383031 -0.543738" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114753 0.0461955 0.001" pos="-0.0185561 -0.230621 0.584955" quat="0.833022 0.199839 -0.311476 0.411244" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0598504 0.0258921 0.001" pos="0.381272 -0.618764 0.784561" quat="0.640109 -0.517975 0.144484 -0.548713" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0520838 0.0197622 0.001" pos="0.396757 -0.59473 0.762399" quat="0.846339 0.127171 -0.322325 -0.40453" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124602 0.0493036 0.001" pos="-0.0679974 -0.190305 0.581168" quat="0.763689 0.136116 -0.292672 0.559102" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0995846 0.0346725 0.001" pos="0.0878404 -0.672192 0.688531" quat="0.986916 0.052553 -0.14013 0.0599914" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.115592 0.0406428 0.001" pos="0.0687091 -0.199493 0.457994" quat="0.564327 -0.115866 0.330949 0.747384" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.119147 0.0436582 0.001" pos="0.382525 -0.439314 0.821945" quat="0.767467 -0.0971665 -0.497858 0.392035" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.124916 0.05 0.001" pos="0.326096 -0.576121 0.855845" quat="0.553027 -0.305319 -0.588541 -0.50454" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0613566 0.0271359 0.001" pos="0.183557 -0.316699 0.552703" quat="0.972888 0.224702 -0.0536229 0.0110542" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10668 0.036183 0.001" pos="0.197746 -0.777733 0.780066" quat="0.751844 -0.267682 0.0492729 -0.600541" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0893503 0.029066 0.001" pos="0.314732 -0.592747 0.801545" quat="0.856337 -0.0775189 -0.270818 -0.432822" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.057455 0.020928 0.001" pos="0.15461 -0.272634 0.595067" quat="0.425615 0.47167 -0.283278 0.718423" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0989505 0.0317698 0.001" pos="0.240882 -0.259936 0.52718" quat="0.971562 -0.043749 0.181835 0.145224" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.115612 0.0376676 0.001" pos="0.457425 -0.537079 0.64734" quat="0.963149 0.0251661 0.262389 0.0535056" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0899549 0.0347207 0.001" pos="0.16714 -0.31072 0.597661" quat="0.805064 -0.342163 -0.466545 -0.130889" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.071715 0.0272636 0.001" pos="0.433915 -0.488315 0.682946" quat="0.876753 0.139715 0.413039 0.202936" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.10582 0.0357187 0.001" pos="0.179765 -0.253559 0.425562" quat="0.85476 0.160784 0.469698 0.151388" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.101457 0.0420978 0.001" pos="0.0459431 -0.775657 0.683598" quat="0.85995 0.223569 -0.230239 -0.396853" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0743306 0.0296611 0.001" pos="0.278807 -0.694065 0.787207" quat="0.349616 -0.284453 0.0733014 -0.889653" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111306 0.0490078 0.001" pos="-0.187874 -0.258144 0.538569" quat="0.247472 0.1141 -0.374074 0.886458" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118155 0.0463295 0.001" pos="0.146993 -0.531963 0.66444" quat="0.752405 -0.013336 -0.195977 -0.62873" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0841736 0.0272394 0.001" pos="-0.129898 -0.863075 0.408444" quat="0.625726 0.312188 0.472672 -0.536271" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.119327 0.0364515 0.001" pos="0.111807 -0.175045 0.517381" quat="0.626541 -0.219601 -0.0648427 0.744995" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0764503 0.030906 0.001" pos="0.0384148 -0.25558 0.570935" quat="0.322333 0.0636043 -0.0764593 0.941387" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0776737 0.0322092 0.001" pos="0.34001 -0.554767 0.81916" quat="0.0899656 -0.60781 -0.026247 -0.788533" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0721724 0.0267723 0.001" pos="-0.0395273 -0.225082 0.514952" quat="0.775601 0.381501 0.0576526 0.499576" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0670815 0.023822 0.001" pos="0.0505894 -0.247311 0.490136" quat="0.400378 0.0597837 0.677486 0.614114" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0411952 0.0156605 0.001" pos="0.301826 -0.429365 0.812359" quat="0.77314 0.0367335 0.174337 0.608697" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0694677 0.0272176 0.001" pos="0.357375 -0.435224 0.80481" quat="0.944836 -0.0450321 0.111947 0.304508" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119052 0.0404619 0.001" pos="0.140824 -0.752626 0.613329" quat="0.885522 -0.421617 0.183025 -0.0677589" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0990038 0.0408686 0.001" pos="0.206001 -0.341773 0.565988" quat="0.888214 -0.327279 -0.11328 0.30188" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119207 0.0445031 0.001" pos="0.407558 -0.440434 0.718603" quat="0.841149 -0.118304 0.0512678 0.525208" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0859409 0.0357695 0.001" pos="0.217821 -0.774705 0.730022" quat="0.876489 0.399865 -0.135809 -0.231153" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.096238 0.0418217 0.001" pos="0.211641 -0.34067 0.589952" quat="0.945487 0.248466 -0.186528 -0.097599" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122994 0.05 0.001" pos="-0.0389061 -0.175742 0.529701" quat="0.81 0.237626 0.0142626 0.535939" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116701 0.0398865 0.001" pos="0.439556 -0.624916 0.671267" quat="0.962054 -0.0358091 0.102525 -0.250318" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0665872 0.0252581 0.001" pos="0.102641 -0.802955 0.699804" quat="0.363223 0.449645 -0.296287 -0.76033" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110019 0.0427468 0.001" pos="0.299946 -0.677608 0.775753" quat="0.97793 -0.196128 0.0487525 -0.0530147" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0505397 0.0163074 0.001" pos="0.175166 -0.740226 0.79188" quat="0.909945 -0.161869 -0.380016 -0.0372277" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0802248 0.0356925 0.001" pos="0.325371 -0.712881 0.696514" quat="0.717184 0.22927 -0.0858831 -0.652462" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0892791 0.0342368 0.001" pos="0.362285 -0.553942 0.812308" quat="0.896944 -0.326929 -0.0567892 -0.292205" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0738821 0.0243014 0.001" pos="-0.144094 -0.400706 0.559957" quat="0.467535 0.097758 -0.640777 -0.601048" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.115296 0.0358745 0.001" pos="0.117321 -0.192672 0.506983" quat="0.710148 0.185878 0.343891 0.585558" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0989045 0.0408933 0.001" pos="0.0318956 -0.301142 0.614659" quat="0.0363306 -0.38308 -0.00108125 -0.923" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0504281 0.0168801 0.001" pos="0.222271 -0.61582 0.782997" quat="0.922845 -0.0157899 0.0106215 0.3847" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121845 0.0484586 0.001" pos="0.0633718 -0.184248 0.560343" quat="0.514071 0.0466069 0.00231626 0.856477" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0566324 0.0230385 0.001" pos="0.21626 -0.613988 0.75065" quat="0.897933 -0.219797 -0.073057 0.374257" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.072413 0.02608 0.001" pos="0.287128 -0.586806 0.79147" quat="0.226707 -0.47753 -0.143756 -0.836602" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0663022 0.0234526 0.001" pos="0.124903 -0.242926 0.502189" quat="0.722704 -0.172753 0.0986033 0.661916" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0415903 0.015 0.001" pos="0.167291 -0.608401 0.78079" quat="0.672771 0.139064 -0.0186865 0.726424" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0918625 0.0400472 0.001" pos="0.0598841 -0.616836 0.801484" quat="0.296492 0.122123 -0.149795 0.935275" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0482938 0.0198564 0.001" pos="0.229215 -0.679683 0.757064" quat="0.981146 -0.144057 0.0466346 -0.120107" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113241 0.0425109 0.001" pos="0.214858 -0.648834 0.779061" quat="0.287313 -0.293321 -0.322131 -0.853022" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.106892 0.0416988 0.001" pos="-0.0906679 -0.589101 0.683441" quat="0.390431 0.250581 0.208363 0.861021" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0987194 0.0321882 0.001" pos="0.0228159 -0.301959 0.606051" quat="0.305137 -0.205346 -0.716798 -0.59239" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0995987 0.0314617 0.001" pos="0.443699 -0.618863 0.727386" quat="0.976272 -0.186881 0.0695893 0.0844117" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.114366 0.043651 0.001" pos="0.226114 -0.8209 0.721769" quat="0.882342 0.306755 -0.0513678 -0.353178" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.076555 0.0341123 0.001" pos="0.165132 -0.574332 0.800093" quat="0.609011 0.285693 0.141991 0.726171" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.100648 0.0349392 0.001" pos="-0.027851 -0.634122 0.703742" quat="0.523623 0.336331 -0.311056 0.718293" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.105965 0.0352953 0.001" pos="0.0358689 -0.705577 0.825302" quat="0.0911399 -0.18867 0.266489 -0.940787" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0858859 0.0269082 0.001" pos="0.0477022 -0.729544 0.804131" quat="0.196428 0.244541 -0.40133 0.860552" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0923138 0.0283249 0.001" pos="0.230195 -0.424016 0.602712" quat="0.981415 -0.177413 0.00320922 -0.0730713" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0419504 0.0153271 0.001" pos="-0.0711415 -0.709595 0.665842" quat="0.243476 -0.0625512 -0.138984 -0.957857" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0893665 0.0297228 0.001" pos="0.0286836 -0.772852 0.752124" quat="0.131818 -0.0573314 0.191151 -0.970978" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0404841 0.0178168 0.001" pos="0.40396 -0.541294 0.734488" quat="0.966934 -0.0983764 0.184277 0.146295" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0975518 0.0308005 0.001" pos="0.106214 -0.653515 0.67776" quat="0.880081 0.349073 -0.0170695 0.321424" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0772237 0.0246734 0.001" pos="0.157378 -0.227138 0.494726" quat="0.765592 -0.436875 -0.0407258 0.470479" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.076409 0.0257848 0.001" pos="0.0534957 -0.639689 0.685606" quat="0.950241 0.0847276 -0.134162 0.268075" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0598235 0.0253584 0.001" pos="0.175945 -0.472657 0.596348" quat="0.823688 -0.211211 0.0223572 -0.525765" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.119558 0.0400957 0.001" pos="0.211082 -0.787719 0.806871" quat="0.714989 0.363153 -0.396634 -0.446757" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0753784 0.0237303 0.001" pos="-0.184513 -0.360425 0.504732" quat="0.104013 0.117072 -0.228383 -0.960894" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0630215 0.0240158 0.001" pos="0.307703 -0.611155 0.739921" quat="0.672455 -0.249943 -0.428629 -0.549191" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0414589 0.015 0.001" pos="-0.154124 -0.828074 0.454249" quat="0.222089 0.431572 0.217051 -0.846942" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0467096 0.0208058 0.001" pos="0.159544 -0.363812 0.58076" quat="0.808331 -0.419068 -0.202672 0.360426" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124731 0.05 0.001" pos="-0.215931 -0.294201 0.558411" quat="0.0234865 0.23116 0.0964383 0.967839" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0471583 0.0177924 0.001" pos="0.238087 -0.505831 0.841099" quat="0.0769886 -0.376332 0.0329327 -0.922693" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116635 0.0434552 0.001" pos="0.393024 -0.668474 0.688945" quat="0.920067 -0.0611947 -0.00463384 -0.386925" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0777187 0.0287783 0.001" pos="-0.16552 -0.244464 0.517305" quat="0.216961 0.0472157 -0.22305 0.949183" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0408467 0.0152648 0.001" pos="0.184283 -0.376736 0.560612" quat="0.824249 -0.435147 0.0547383 0.358139" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0879153 0.0357301 0.001" pos="0.0365031 -0.704488 0.725057" quat="0.00371031 -0.147738 0.292279 -0.944846" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.101427 0.0387649 0.001" pos="0.202559 -0.574797 0.785722" quat="0.836646 -0.225134 -0.251813 0.431195" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.100955 0.0446734 0.001" pos="0.23729 -0.675388 0.782302" quat="0.358879 -0.211669 -0.320112 -0.850841" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0992123 0.0352159 0.001" pos="-0.0859501 -0.216414 0.54526" quat="0.767454 -0.160812 -0.164513 0.598405" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0478007 0.0163241 0.001" pos="0.0558984 -0.674099 0.611762" quat="0.969163 -0.170131 -0.0614754 0.167329" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0916411 0.0314891 0.001" pos="0.407382 -0.52113 0.844552" quat="0.757476 -0.190234 -0.615678 -0.104792" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0866309 0.0340761 0.001" pos="-0.151357 -0.831066 0.465926" quat="0.470257 0.368309 0.0289861 -0.801478" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116199 0.0432586 0.001" pos="0.371678 -0.385859 0.790035" quat="0.893933 -0.097637 0.102595 0.425235" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0774478 0.0313064 0.001" pos="-0.0466586 -0.221365 0.529688" quat="0.8168 0.16513 -0.158939 0.529442" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115596 0.0389209 0.001" pos="-0.0100859 -0.281709 0.529208" quat="0.151858 -0.0238027 -0.501515 0.851384" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0448178 0.015 0.001" pos="0.398309 -0.588746 0.755036" quat="0.786821 -0.383772 0.0075898 -0.483294" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0623525 0.0230179 0.001" pos="0.410848 -0.456848 0.73566" quat="0.768145 -0.289741 -0.162884 0.54724" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0865557 0.0310967 0.001" pos="0.149064 -0.770341 0.754456" quat="0.691057 -0.235759 0.0761598 -0.679012" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124199 0.0401625 0.001" pos="-0.127517 -0.211731 0.47356" quat="0.532579 -0.0717687 0.189748 0.821708" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0965241 0.0356154 0.001" pos="0.325103 -0.497524 0.826942" quat="0.141133 0.54142 0.16259 0.812718" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0484879 0.0150253 0.001" pos="0.367444 -0.571508 0.792028" quat="0.495509 -0.493414 -0.211893 -0.682726" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0782853 0.0333512 0.001" pos="0.38812 -0.517799 0.670807" quat="0.93672 0.00528116 0.19668 0.289559" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0796923 0.0256178 0.001" pos="0.187932 -0.571912 0.77515" quat="0.596506 -0.495787 -0.465242 0.426528" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.069196 0.0226511 0.001" pos="0.377851 -0.686103 0.703003" quat="0.905194 -0.0213959 0.205373 -0.371467" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0888702 0.0291663 0.001" pos="0.448257 -0.55203 0.665401" quat="0.89162 0.212593 0.34555 -0.201029" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.119889 0.05 0.001" pos="-0.249943 -0.843484 0.462781" quat="0.194337 0.402457 -0.038155 -0.893759" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0795154 0.0255303 0.001" pos="0.228413 -0.591055 0.785422" quat="0.528604 -0.289804 -0.311944 -0.734358" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0805542 0.0361937 0.001" pos="0.335521 -0.460266 0.755091" quat="0.543772 0.3179 0.134145 0.765021" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.115674 0.05 0.001" pos="0.0155604 -0.391647 0.685422" quat="0.0343882 0.251921 0.0969445 0.962266" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0562524 0.0202988 0.001" pos="-0.128163 -0.248319 0.455623" quat="0.25106 -0.33724 0.0288199 0.906867" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0591661 0.0228093 0.001" pos="0.151392 -0.239883 0.507302" quat="0.731535 -0.521953 -0.106917 0.42543" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0408034 0.015 0.001" pos="0.377089 -0.575974 0.675563" quat="0.823796 0.519667 0.0738441 -0.214135" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0965678 0.0372766 0.001" pos="0.197968 -0.233694 0.506974" quat="0.840298 -0.418276 -0.0639836 0.338897" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.100511 0.0425939 0.001" pos="0.255279 -0.702454 0.79583" quat="0.987505 -0.0208166 -0.0812028 -0.133439" material="leaf"/>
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
    <body name="avocado" pos="0.0272808 -0.353857 0.546405" quat="0.99995 -0.00551077 0.00836068 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192045 0.0192045 0.0297947" pos="0 0 -0.000463613" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0188266 0.0188266 0.0296486" pos="0 0 0.000609683" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0282583 0.00177357 2.40417e-05 0.0600934" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00177357 2.40417e-05 0.0600934 0.00709427 9.61667e-05 0.0919285" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00709427 9.61667e-05 0.0919285 0.0159621 0.000216375 0.123764" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0353309 -0.0801937 0.557033" xyaxes="-0.999568 0.0294034 0 -0.00114059 -0.0387742 0.999247" fovy="69.4"/>
  </worldbody>
</mujoco>
