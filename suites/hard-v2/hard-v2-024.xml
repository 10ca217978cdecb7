<mujoco model="hard-v2-024">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.257164" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.257164 -0.138671 -0.584961 0.488726" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.138671 -0.584961 0.488726 -0.179359 -0.57678 0.664932" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.179359 -0.57678 0.664932 -0.187037 -0.594013 0.77732" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.179359 -0.57678 0.664932 -0.220012 -0.626894 0.759851" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.179359 -0.57678 0.664932 -0.226317 -0.618485 0.764567" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.138671 -0.584961 0.488726 -0.234986 -0.690992 0.621522" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.234986 -0.690992 0.621522 -0.320357 -0.791803 0.68873" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.234986 -0.690992 0.621522 -0.260759 -0.738684 0.730023" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.234986 -0.690992 0.621522 -0.283251 -0.778651 0.692724" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.138671 -0.584961 0.488726 -0.21364 -0.666209 0.644102" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.21364 -0.666209 0.644102 -0.222329 -0.714569 0.778886" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.21364 -0.666209 0.644102 -0.308402 -0.751477 0.717344" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.257164 0.0681879 -0.565119 0.442683" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0681879 -0.565119 0.442683 0.18736 -0.610487 0.531126" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.18736 -0.610487 0.531126 0.248547 -0.610821 0.623576" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.18736 -0.610487 0.531126 0.243565 -0.613494 0.62637" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0681879 -0.565119 0.442683 0.168031 -0.596862 0.519664" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.168031 -0.596862 0.519664 0.23525 -0.581257 0.586218" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.168031 -0.596862 0.519664 0.247848 -0.594573 0.555631" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0681879 -0.565119 0.442683 0.0728083 -0.602364 0.563614" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0728083 -0.602364 0.563614 0.108482 -0.587472 0.651249" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0728083 -0.602364 0.563614 0.124112 -0.638085 0.638334" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.257164 0.0470084 -0.396346 0.51827" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0470084 -0.396346 0.51827 0.0868004 -0.383179 0.692028" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0868004 -0.383179 0.692028 0.0975931 -0.318993 0.780057" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0868004 -0.383179 0.692028 0.0910925 -0.314862 0.774251" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0470084 -0.396346 0.51827 0.0248989 -0.335392 0.693953" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0248989 -0.335392 0.693953 -0.0155599 -0.313704 0.778644" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0248989 -0.335392 0.693953 0.0456176 -0.296737 0.746333" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0248989 -0.335392 0.693953 0.0478603 -0.314133 0.77854" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0470084 -0.396346 0.51827 0.0926799 -0.254172 0.604209" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.0283484 -0.344902 0.666543 0.028999 -0.327344 0.660533" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0568253 0.0201719 0.001" pos="0.0634778 -0.386752 0.787786" quat="0.148402 -0.532917 0.17259 -0.814978" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.1003 0.0361207 0.001" pos="0.196386 -0.570524 0.694239" quat="-0.103014 0.56644 0.225118 0.786038" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0966315 0.0308096 0.001" pos="-0.263867 -0.673173 0.780334" quat="0.39032 -0.0410072 -0.00713547 -0.919738" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0628711 0.0210717 0.001" pos="-0.268682 -0.729329 0.721021" quat="0.623578 -0.272747 -0.649606 -0.338778" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0439272 0.0171053 0.001" pos="-0.196464 -0.648864 0.76269" quat="0.622665 -0.145798 0.117618 -0.759735" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0582286 0.0229562 0.001" pos="-0.166036 -0.677348 0.798287" quat="0.875892 0.330859 -0.172046 0.30618" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0847099 0.030575 0.001" pos="0.141499 -0.281466 0.769595" quat="0.96513 0.196994 0.0753519 0.155047" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0468048 0.017624 0.001" pos="-0.336903 -0.72449 0.662912" quat="0.133146 0.079073 0.127419 0.979686" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0912734 0.029518 0.001" pos="-0.270785 -0.876864 0.728745" quat="0.851517 -0.0902636 -0.169372 -0.487938" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0947133 0.0352535 0.001" pos="-0.0881583 -0.385443 0.748569" quat="0.299625 0.00364426 -0.10849 -0.947862" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0795569 0.0267355 0.001" pos="-0.373466 -0.749846 0.742899" quat="0.0486086 0.396444 0.274753 0.874631" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0409605 0.0163663 0.001" pos="0.139407 -0.341441 0.805394" quat="0.931057 0.116628 -0.319732 -0.13154" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108467 0.0346739 0.001" pos="-0.132213 -0.577517 0.818485" quat="0.894807 0.0268153 -0.429414 0.119183" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0711572 0.0234135 0.001" pos="0.0103448 -0.218949 0.735026" quat="0.51986 -0.158258 -0.126412 0.829892" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0739974 0.02296 0.001" pos="0.0729694 -0.189121 0.549924" quat="0.598771 -0.203232 0.224464 0.741476" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0506389 0.0172114 0.001" pos="0.213425 -0.589314 0.674688" quat="0.152767 0.457302 0.0664242 0.87357" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0524785 0.0218241 0.001" pos="-0.318918 -0.722002 0.694809" quat="0.00505885 -0.0264344 -0.0830349 -0.996183" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0598496 0.0188768 0.001" pos="-0.263967 -0.672314 0.733032" quat="0.425029 0.194645 -0.0578996 -0.882106" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0482756 0.015 0.001" pos="0.153533 -0.239865 0.594407" quat="0.870039 -0.473166 0.0141654 0.137642" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0608707 0.0208378 0.001" pos="-0.272281 -0.845452 0.658465" quat="0.748826 -0.107483 0.378093 -0.533622" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.108797 0.0431576 0.001" pos="0.159253 -0.281695 0.711394" quat="0.961279 -0.240819 0.0555288 0.121926" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0729221 0.0319569 0.001" pos="0.274298 -0.673192 0.563502" quat="0.800103 -0.273874 0.0877864 -0.526424" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0717695 0.0248413 0.001" pos="-0.356773 -0.842074 0.628102" quat="0.425897 0.329805 0.183536 -0.822286" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0959812 0.029194 0.001" pos="-0.138843 -0.693941 0.73882" quat="0.753074 -0.468321 0.151605 -0.436545" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0656204 0.0254464 0.001" pos="0.0449888 -0.615784 0.68358" quat="0.226008 -0.330586 -0.154685 -0.903165" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114671 0.0410503 0.001" pos="0.185266 -0.542275 0.700745" quat="0.857666 0.0144994 -0.273229 0.435366" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0494201 0.0183212 0.001" pos="0.0826522 -0.682881 0.638696" quat="0.522461 -0.113907 -0.123444 -0.835956" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0801172 0.0310425 0.001" pos="0.123529 -0.27266 0.704542" quat="0.963088 -0.123375 0.11399 0.210348" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0568282 0.0251076 0.001" pos="0.0910773 -0.34765 0.838159" quat="0.602258 -0.370377 -0.366864 -0.604579" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0701134 0.02402 0.001" pos="0.322421 -0.589512 0.605135" quat="0.958127 0.212683 0.155187 0.112587" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0707489 0.0262069 0.001" pos="-0.146426 -0.655307 0.778983" quat="0.936071 0.00593877 -0.252466 -0.244942" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.123307 0.0489733 0.001" pos="-0.199331 -0.530172 0.845704" quat="0.596158 0.428523 -0.192561 0.651064" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.114533 0.0353447 0.001" pos="-0.309341 -0.56248 0.80606" quat="0.10602 0.129076 0.141532 0.97574" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0586689 0.0191638 0.001" pos="0.0981495 -0.307669 0.67549" quat="0.746273 -0.105833 0.157232 0.638086" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0878441 0.0309381 0.001" pos="0.176456 -0.556436 0.615442" quat="0.9279 -0.164974 -0.143646 0.301913" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.116947 0.0366544 0.001" pos="0.13007 -0.217721 0.751585" quat="0.895082 0.150436 0.130644 0.398911" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0839583 0.0372376 0.001" pos="0.0364369 -0.516178 0.604477" quat="0.470151 0.277391 0.143225 0.825529" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0498204 0.0189629 0.001" pos="-0.285339 -0.711912 0.793862" quat="-0.026597 0.115125 0.389134 0.913572" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0438517 0.0168952 0.001" pos="0.259929 -0.561276 0.610352" quat="0.738974 0.438529 0.227999 0.457849" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120472 0.0429794 0.001" pos="-0.251551 -0.749152 0.73923" quat="0.564281 -0.297409 0.482216 -0.600501" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0861776 0.0296565 0.001" pos="-0.295095 -0.653098 0.702068" quat="0.199891 0.163271 -0.0856825 -0.962312" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0576199 0.0242831 0.001" pos="-0.275467 -0.761749 0.771207" quat="0.359405 0.0512051 -0.0860602 -0.927793" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0783025 0.0307827 0.001" pos="-0.0315945 -0.295109 0.8236" quat="0.137369 0.235241 -0.123812 0.954181" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0651075 0.028359 0.001" pos="0.203115 -0.573275 0.682615" quat="0.438556 0.234935 -0.383731 0.777962" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.064071 0.0272854 0.001" pos="0.0260757 -0.270014 0.770548" quat="0.243065 -0.172599 -0.486742 0.821103" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0647369 0.0288151 0.001" pos="-0.267583 -0.68499 0.733021" quat="0.425092 0.144904 0.0928505 -0.888638" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0521129 0.0187111 0.001" pos="-0.337439 -0.759964 0.727632" quat="-0.103994 0.292363 0.703588 0.639275" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0978862 0.0363818 0.001" pos="-0.328913 -0.747575 0.791175" quat="0.270862 0.473693 -0.177707 0.818944" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.124971 0.0413007 0.001" pos="0.276566 -0.478119 0.635765" quat="0.753395 0.252325 0.0812154 0.601774" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0415063 0.0166032 0.001" pos="0.235708 -0.52677 0.599941" quat="0.658106 0.27696 0.0985471 0.693165" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0900364 0.0323462 0.001" pos="0.188486 -0.652462 0.649282" quat="0.941426 0.102754 -0.0661154 -0.314305" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0612815 0.0239323 0.001" pos="-0.215652 -0.799866 0.736425" quat="0.884099 -0.118448 0.0130689 -0.451851" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0623813 0.0273658 0.001" pos="-0.27317 -0.577622 0.776313" quat="0.355345 -0.00354752 -0.505884 0.786002" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10477 0.0453821 0.001" pos="0.126117 -0.17619 0.521788" quat="0.763757 -0.248787 0.262471 0.534687" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122694 0.045688 0.001" pos="-0.33611 -0.794398 0.824486" quat="0.329741 -0.574584 -0.354294 -0.66" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0588739 0.0182348 0.001" pos="0.211744 -0.515686 0.569117" quat="0.714288 0.182417 0.0532551 0.673558" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0441516 0.015 0.001" pos="-0.175886 -0.579114 0.76691" quat="0.864529 0.0326043 -0.451043 0.219288" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0582989 0.0232573 0.001" pos="0.0701615 -0.264067 0.744901" quat="0.566835 0.0605499 0.329504 0.752635" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0441695 0.015 0.001" pos="-0.00334714 -0.269506 0.746874" quat="0.327511 0.158988 0.079095 0.92801" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0421244 0.015 0.001" pos="-0.242426 -0.569583 0.731386" quat="0.348253 0.0380963 -0.406303 0.843911" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0402819 0.015 0.001" pos="0.155672 -0.6094 0.638356" quat="0.977033 0.10196 0.003825 -0.187073" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106508 0.0394942 0.001" pos="-0.37928 -0.764963 0.724887" quat="0.0992545 0.0493991 -0.263949 -0.958143" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0825615 0.0281946 0.001" pos="-0.390528 -0.71555 0.6924" quat="0.106723 -0.126566 -0.293237 0.941596" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0695609 0.0247384 0.001" pos="-0.349818 -0.768341 0.650522" quat="0.124878 0.388752 -0.173189 -0.896261" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.124065 0.0496019 0.001" pos="0.0996714 -0.432869 0.818418" quat="0.774677 0.317253 -0.404709 -0.368017" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.117107 0.0351666 0.001" pos="0.0988637 -0.537717 0.703239" quat="0.624922 0.33877 -0.277869 0.64614" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.065491 0.0274297 0.001" pos="-0.31944 -0.829831 0.643063" quat="0.134305 0.502693 -0.45557 -0.722301" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0789653 0.0249449 0.001" pos="-0.124245 -0.534202 0.81011" quat="0.911698 -0.031619 -0.234022 0.336216" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0884565 0.0289879 0.001" pos="0.117561 -0.210582 0.519647" quat="0.75417 -0.303594 0.223997 0.537479" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0888575 0.0303655 0.001" pos="0.191436 -0.25544 0.626905" quat="0.916408 0.379398 -0.108729 0.0665709" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0796854 0.0347036 0.001" pos="0.271816 -0.51652 0.52238" quat="0.86553 0.0394569 0.159806 0.473035" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0516568 0.0215344 0.001" pos="-0.263466 -0.585516 0.788881" quat="0.367958 0.196611 -0.109751 0.902167" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.114427 0.0357597 0.001" pos="0.0757132 -0.605009 0.753724" quat="0.104345 0.549671 0.0757797 0.825367" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0478609 0.015 0.001" pos="0.103193 -0.642289 0.680032" quat="0.483269 -0.48183 0.19034 -0.705735" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0915352 0.0311109 0.001" pos="-0.179406 -0.800739 0.739681" quat="0.788378 0.263993 -0.147066 -0.535854" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0946133 0.0392114 0.001" pos="-0.356014 -0.731974 0.673546" quat="0.0777499 0.0170052 -0.106752 -0.991095" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0673786 0.0260142 0.001" pos="0.280959 -0.667328 0.575546" quat="0.817388 -0.18123 -0.0267791 -0.546182" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0771896 0.0322115 0.001" pos="-0.301239 -0.734955 0.798281" quat="0.408088 0.543833 -0.415366 0.604303" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0467878 0.0186222 0.001" pos="-0.268098 -0.62524 0.72137" quat="0.0372333 0.13629 -0.488928 -0.860806" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0749009 0.0254852 0.001" pos="-0.246941 -0.65263 0.747698" quat="0.384925 0.0680764 -0.261573 -0.882484" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0437479 0.015 0.001" pos="-0.332941 -0.788693 0.67908" quat="0.50734 0.183722 0.367605 -0.757442" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0434487 0.0187432 0.001" pos="0.0895489 -0.676657 0.660549" quat="0.486678 0.00900749 -0.501309 -0.715369" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0975689 0.0318169 0.001" pos="0.279725 -0.710271 0.59401" quat="0.836565 -0.182093 0.0967561 -0.507581" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0831154 0.0371149 0.001" pos="0.0359588 -0.259122 0.721177" quat="0.370699 -0.297676 -0.296777 0.828188" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106136 0.0419627 0.001" pos="0.276711 -0.506944 0.63413" quat="0.645634 0.449766 -0.0751256 0.612555" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.124529 0.05 0.001" pos="-0.203921 -0.640476 0.798477" quat="0.755437 0.326819 -0.250031 0.509892" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.10341 0.0388242 0.001" pos="0.0210102 -0.518996 0.673497" quat="0.376487 0.213505 -0.112162 0.894479" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.09077 0.0377222 0.001" pos="-0.222363 -0.811591 0.651415" quat="0.726112 -0.278685 0.283043 -0.561233" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0656343 0.0226536 0.001" pos="0.297286 -0.554115 0.61982" quat="0.780291 -0.477354 -0.177775 0.36287" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0612562 0.0267163 0.001" pos="0.055308 -0.218116 0.554145" quat="0.512001 -0.213613 0.102542 0.825657" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.090347 0.029453 0.001" pos="-0.38339 -0.759158 0.718992" quat="0.0789616 0.135939 0.110555 0.981358" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0985087 0.0363669 0.001" pos="0.234591 -0.472535 0.618827" quat="0.704482 -0.0283295 -0.230857 0.670528" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0882223 0.0357654 0.001" pos="-0.138292 -0.681691 0.759915" quat="0.909558 -0.0762345 -0.128897 -0.387657" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0558776 0.0233099 0.001" pos="0.29541 -0.593196 0.585007" quat="0.979043 -0.0738023 0.116719 0.149683" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0861134 0.0361899 0.001" pos="-0.308032 -0.708986 0.74435" quat="0.380217 0.349802 -0.407544 0.752982" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0764462 0.0331157 0.001" pos="-0.234169 -0.680093 0.795003" quat="0.779269 0.195252 -0.332078 0.494308" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0670496 0.0240095 0.001" pos="-0.302723 -0.721397 0.793793" quat="0.00898474 -0.100026 0.331695 -0.938026" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0603804 0.0234463 0.001" pos="-0.284372 -0.669368 0.736802" quat="0.536163 -0.0221201 -0.545517 0.643779" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0732442 0.0270901 0.001" pos="0.0417051 -0.186038 0.580833" quat="0.2206 -0.403123 -0.598603 0.656126" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0432533 0.0160503 0.001" pos="-0.296543 -0.844622 0.689185" quat="0.833172 0.0793208 -0.0601931 -0.543975" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.102942 0.0418735 0.001" pos="0.0225215 -0.413861 0.827511" quat="0.636389 -0.0861312 -0.348621 -0.682681" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0409131 0.015 0.001" pos="-0.290716 -0.757426 0.764094" quat="0.611163 -0.455204 -0.406634 -0.503903" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.118327 0.0495407 0.001" pos="0.140761 -0.221085 0.701396" quat="0.789159 -0.260594 0.0562752 0.55331" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.105287 0.0408441 0.001" pos="0.0599783 -0.157761 0.540143" quat="0.602218 -0.0374327 0.399295 0.690287" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0827509 0.0321623 0.001" pos="-0.281166 -0.556024 0.757435" quat="0.314266 0.114953 -0.181249 0.924755" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.117291 0.0487825 0.001" pos="0.131652 -0.266792 0.726311" quat="0.808622 -0.0232033 -0.585874 -0.0484176" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0507285 0.019587 0.001" pos="0.046079 -0.272191 0.7573" quat="0.382427 0.114753 0.479567 0.781407" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0401718 0.0151261 0.001" pos="-0.238212 -0.787657 0.724563" quat="0.789216 0.269699 -0.163912 -0.526815" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.062235 0.0235289 0.001" pos="0.116434 -0.285195 0.764164" quat="0.976599 0.0506978 0.0589808 0.200513" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0944604 0.03837 0.001" pos="-0.282965 -0.893808 0.675376" quat="0.818415 0.031629 0.0524493 -0.571354" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.118972 0.05 0.001" pos="0.229979 -0.698314 0.582536" quat="0.943653 0.0679992 0.20246 -0.252793" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0686001 0.0227086 0.001" pos="-0.298946 -0.647455 0.74153" quat="0.0696315 0.151849 -0.395732 -0.903045" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.103257 0.0425054 0.001" pos="0.263019 -0.48939 0.534171" quat="0.821416 0.20963 0.155135 0.507213" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0520665 0.0169951 0.001" pos="0.0381411 -0.238605 0.717832" quat="0.668075 -0.13787 0.0885304 0.72583" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0894292 0.0392837 0.001" pos="-0.357914 -0.77676 0.634952" quat="0.187001 0.380413 -0.0713157 -0.902901" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0744954 0.025536 0.001" pos="0.0452712 -0.356629 0.803902" quat="0.525891 -0.513105 -0.172241 -0.656121" material="leaf"/>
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
    <body name="avocado" pos="0.00270113 -0.336226 0.571449" quat="0.995186 0.0377133 0.0904615 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207906 0.0207906 0.024894" pos="0 0 -0.0015833" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019194 0.019194 0.0243951" pos="0 0 0.00208215" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0244773 0.00109871 0.00174696 0.0467985" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00109871 0.00174696 0.0467985 0.00439483 0.00698785 0.0691197" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00439483 0.00698785 0.0691197 0.00988836 0.0157227 0.0914409" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0401589 0.00709642 0.597602" xyaxes="-0.991773 0.128006 0 -0.00321368 -0.0248992 0.999685" fovy="69.4"/>
  </worldbody>
</mujoco>
