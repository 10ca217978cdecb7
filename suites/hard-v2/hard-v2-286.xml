<mujoco model="hard-v2-286">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264134" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264134 0.0799518 -0.6028 0.491104" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0799518 -0.6028 0.491104 0.0887993 -0.686133 0.646973" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0887993 -0.686133 0.646973 0.117717 -0.767739 0.714702" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0887993 -0.686133 0.646973 0.105214 -0.697906 0.752348" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0887993 -0.686133 0.646973 0.133372 -0.73503 0.732545" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0799518 -0.6028 0.491104 0.230755 -0.664079 0.611049" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.230755 -0.664079 0.611049 0.364756 -0.668625 0.670011" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.230755 -0.664079 0.611049 0.309926 -0.661903 0.737067" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.264134 0.0581053 -0.463586 0.440539" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0581053 -0.463586 0.440539 0.0498539 -0.409828 0.571788" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0498539 -0.409828 0.571788 0.0278334 -0.331566 0.645354" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0498539 -0.409828 0.571788 0.0747319 -0.341156 0.631118" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0498539 -0.409828 0.571788 0.0800301 -0.402988 0.655358" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0581053 -0.463586 0.440539 0.0767671 -0.362423 0.526664" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0767671 -0.362423 0.526664 0.0955401 -0.323168 0.616586" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0767671 -0.362423 0.526664 0.0809474 -0.263619 0.567064" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.264134 -0.08795 -0.486727 0.541273" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.08795 -0.486727 0.541273 -0.115033 -0.407891 0.74255" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.115033 -0.407891 0.74255 -0.10577 -0.335923 0.827191" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.115033 -0.407891 0.74255 -0.0917901 -0.342463 0.83987" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.115033 -0.407891 0.74255 -0.139131 -0.341075 0.826942" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.08795 -0.486727 0.541273 -0.0808277 -0.426757 0.74126" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0808277 -0.426757 0.74126 -0.139439 -0.369659 0.865519" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0808277 -0.426757 0.74126 -0.0926343 -0.348747 0.848661" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0808277 -0.426757 0.74126 -0.0923482 -0.341581 0.838472" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.264134 -0.0430283 -0.593498 0.431799" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0430283 -0.593498 0.431799 -0.0907602 -0.712985 0.496543" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0907602 -0.712985 0.496543 -0.115303 -0.755212 0.577482" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0907602 -0.712985 0.496543 -0.0843437 -0.800109 0.545349" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0907602 -0.712985 0.496543 -0.136476 -0.766498 0.576819" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0430283 -0.593498 0.431799 -0.0705787 -0.729545 0.478168" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0705787 -0.729545 0.478168 -0.106934 -0.820199 0.475472" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0705787 -0.729545 0.478168 -0.121989 -0.798004 0.529427" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0705787 -0.729545 0.478168 -0.109887 -0.83721 0.479548" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0430283 -0.593498 0.431799 -0.164225 -0.6872 0.469257" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.164225 -0.6872 0.469257 -0.220229 -0.786781 0.487519" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.164225 -0.6872 0.469257 -0.229021 -0.769576 0.470102" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.164225 -0.6872 0.469257 -0.242244 -0.713383 0.531865" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="-0.0835646 -0.449802 0.66441 -0.0395199 -0.405601 0.649587" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0871245 0.0359077 0.001" pos="-0.319306 -0.722206 0.468524" quat="0.011568 0.306562 -0.136671 -0.941917" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.053129 0.0177906 0.001" pos="0.120242 -0.360994 0.676043" quat="0.916278 0.00797501 -0.375695 -0.138655" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.124708 0.0460369 0.001" pos="-0.249724 -0.389313 0.897319" quat="0.258677 -0.192937 -0.306636 -0.895453" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0567884 0.0172594 0.001" pos="0.0719533 -0.251381 0.499533" quat="0.543505 -0.390468 0.156754 0.726337" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0931059 0.0347215 0.001" pos="0.33045 -0.764677 0.762458" quat="0.701124 0.325029 -0.400812 -0.492068" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0660324 0.0275702 0.001" pos="-0.216528 -0.819971 0.409532" quat="0.388795 0.643616 -0.113987 -0.649311" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0496446 0.015 0.001" pos="-0.0988766 -0.808587 0.549081" quat="0.671709 0.364666 -0.213778 -0.608379" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0709084 0.0293369 0.001" pos="0.390228 -0.596335 0.647366" quat="0.738415 -0.467785 -0.177065 0.452292" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102647 0.0449943 0.001" pos="0.223969 -0.771773 0.681189" quat="0.982552 -0.134947 0.0820581 -0.0982208" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0792704 0.0305894 0.001" pos="-0.185699 -0.807287 0.547288" quat="0.327698 -0.0918249 0.585989 -0.735391" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0704845 0.0252452 0.001" pos="-0.0876865 -0.279035 0.804304" quat="0.718173 0.0651281 0.30464 0.622238" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0497111 0.0173874 0.001" pos="0.13517 -0.322728 0.617147" quat="0.958879 0.21802 0.139151 0.116853" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104501 0.0318496 0.001" pos="0.0558251 -0.818389 0.743699" quat="0.46354 0.0148377 -0.291271 -0.836703" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0563116 0.0173076 0.001" pos="0.0429276 -0.290632 0.59795" quat="0.378958 -0.399911 -0.35187 0.756736" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.045812 0.0175069 0.001" pos="0.134737 -0.260945 0.554182" quat="0.923383 0.312738 0.0969452 0.200401" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0975858 0.0297775 0.001" pos="-0.142782 -0.860348 0.379683" quat="0.322274 0.47828 0.197358 -0.79274" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0950148 0.0421408 0.001" pos="-0.276326 -0.779257 0.37505" quat="0.126642 0.493441 0.0653964 -0.858021" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0924199 0.028839 0.001" pos="-0.216685 -0.863719 0.52034" quat="0.746546 -0.00942199 -0.305773 -0.590832" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0594125 0.0215669 0.001" pos="-0.170788 -0.829162 0.493482" quat="0.848539 -0.180303 0.0276963 -0.496694" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0852567 0.0362705 0.001" pos="0.043534 -0.34905 0.72607" quat="0.347786 -0.47271 -0.424152 -0.6897" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0947088 0.0341167 0.001" pos="-0.168849 -0.846726 0.448316" quat="0.417338 0.265182 0.258207 -0.829962" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.113836 0.0423664 0.001" pos="-0.201296 -0.841289 0.390636" quat="0.0557292 0.360584 -0.0883262 -0.926861" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.085336 0.0360988 0.001" pos="-0.175366 -0.458819 0.871404" quat="0.475526 -0.0484464 -0.394053 -0.785016" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.047951 0.0171068 0.001" pos="-0.229976 -0.799187 0.513781" quat="0.451284 -0.44883 -0.00419109 -0.771283" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.122717 0.0463708 0.001" pos="0.0184524 -0.228514 0.459004" quat="0.50336 -0.167452 0.365461 0.76487" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0553429 0.0222633 0.001" pos="-0.113007 -0.829395 0.531077" quat="0.346991 -0.477409 0.0406131 -0.806243" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0714151 0.0299197 0.001" pos="0.0769393 -0.790797 0.699278" quat="0.538565 0.0524422 -0.148559 -0.827724" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124432 0.0467345 0.001" pos="-0.0351758 -0.375826 0.721709" quat="-0.019833 0.324603 0.366513 0.871727" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.116902 0.0416582 0.001" pos="-0.120139 -0.491587 0.896042" quat="0.672378 -0.100398 -0.433732 -0.591358" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.108003 0.0333433 0.001" pos="-0.302045 -0.676356 0.435166" quat="0.065846 -0.264318 -0.099015 0.957077" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0631768 0.0217875 0.001" pos="-0.113136 -0.374265 0.891904" quat="0.565193 -0.370566 -0.381381 -0.630703" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100361 0.0321145 0.001" pos="-0.0879216 -0.911698 0.543109" quat="0.762715 -0.0258474 -0.366312 -0.532365" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0933045 0.0338281 0.001" pos="-0.109673 -0.400544 0.920009" quat="0.429278 -0.477267 -0.214885 -0.736044" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11191 0.0464047 0.001" pos="-0.010774 -0.363423 0.703487" quat="0.141411 0.44061 -0.159408 0.872041" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0696773 0.02209 0.001" pos="0.17093 -0.674208 0.772252" quat="0.849469 0.155985 -0.250259 0.437541" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.107986 0.0341057 0.001" pos="-0.163286 -0.848072 0.55536" quat="0.282856 -0.36581 0.0132991 -0.886566" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0450419 0.015 0.001" pos="-0.0977962 -0.825994 0.424983" quat="0.543648 0.438075 0.307572 -0.64648" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.113509 0.05 0.001" pos="-0.0664371 -0.226774 0.786872" quat="0.747984 -0.20331 0.0987879 0.62404" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0420172 0.015 0.001" pos="-0.278676 -0.768134 0.49192" quat="-0.0313324 -0.194064 0.257395 -0.9461" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0535181 0.0237605 0.001" pos="-0.0485146 -0.838605 0.473978" quat="0.898941 0.020332 0.0299015 -0.436575" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.064526 0.0193663 0.001" pos="-0.0732345 -0.724937 0.637798" quat="0.764638 0.424057 -0.273709 0.400733" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.106773 0.0445236 0.001" pos="0.141407 -0.240543 0.667163" quat="0.807175 0.312242 -0.403851 0.296441" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111752 0.0413883 0.001" pos="0.0400342 -0.852045 0.675329" quat="0.437421 0.162382 -0.100406 -0.878757" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0693405 0.031121 0.001" pos="-0.139015 -0.289106 0.846677" quat="0.695705 0.0402435 0.149681 0.701406" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.102218 0.0326413 0.001" pos="-0.00848861 -0.306144 0.665895" quat="0.00167885 0.242167 0.314133 0.917972" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0638614 0.0256061 0.001" pos="-0.0583378 -0.276684 0.811134" quat="0.746487 0.396183 0.402658 0.351657" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0917791 0.0412052 0.001" pos="-0.048741 -0.841613 0.403006" quat="0.799617 0.211737 0.321751 -0.460712" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0841599 0.0375719 0.001" pos="-0.200721 -0.440851 0.877009" quat="0.295169 -0.237544 0.191625 -0.905389" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0900251 0.0347986 0.001" pos="-0.054515 -0.270004 0.797405" quat="0.816513 0.0617687 0.216856 0.531475" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0603433 0.0204825 0.001" pos="-0.287733 -0.759149 0.492969" quat="0.309099 0.320284 -0.088276 -0.891114" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0704986 0.0288942 0.001" pos="0.00992321 -0.395943 0.701245" quat="0.164457 0.271143 -0.3691 0.873613" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0796307 0.0294314 0.001" pos="0.0663007 -0.773194 0.787316" quat="0.22947 -0.304891 -0.0338307 -0.92371" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0809174 0.0330669 0.001" pos="-0.112407 -0.880979 0.48403" quat="0.731646 0.0858403 0.239321 -0.632496" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0654729 0.0214957 0.001" pos="-0.0757399 -0.274133 0.804284" quat="0.544957 -0.55986 -0.259603 0.567613" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0966866 0.0361645 0.001" pos="0.378246 -0.696227 0.652752" quat="0.977707 0.0349126 0.134161 -0.157704" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0918708 0.0378423 0.001" pos="0.35945 -0.56874 0.732795" quat="0.812134 0.291213 0.170474 0.475995" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0880264 0.0306561 0.001" pos="-0.210012 -0.652237 0.591986" quat="0.443165 0.523939 -0.153794 0.710943" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.103503 0.0431758 0.001" pos="-0.0690898 -0.87485 0.382892" quat="0.384551 0.702452 -0.0676661 -0.595066" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0802374 0.0306506 0.001" pos="0.0627068 -0.711145 0.779897" quat="0.0140674 0.459578 0.0490029 0.886673" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0615992 0.0208751 0.001" pos="-0.07131 -0.899084 0.503021" quat="0.817633 0.288594 -0.321667 -0.380422" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0551335 0.022343 0.001" pos="-0.20862 -0.379926 0.860294" quat="0.0665681 0.0485826 -0.158433 -0.983925" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0455981 0.015 0.001" pos="-0.0994827 -0.369686 0.873016" quat="0.687599 -0.293706 -0.428676 -0.507131" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0578011 0.0231372 0.001" pos="0.0437821 -0.668425 0.769891" quat="0.186317 0.242405 0.0593724 0.950263" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0875517 0.0304426 0.001" pos="0.234304 -0.726855 0.751784" quat="0.440015 -0.31862 -0.158745 -0.82442" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.10948 0.0425402 0.001" pos="-0.0862613 -0.351088 0.675051" quat="0.0696261 -0.153811 -0.229334 -0.958593" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.089518 0.0363674 0.001" pos="0.409313 -0.656642 0.705152" quat="0.927894 0.338328 0.153964 -0.0290159" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0936305 0.0312474 0.001" pos="-0.222827 -0.76513 0.550017" quat="0.490657 -0.244221 -0.386534 -0.741757" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0455413 0.0162154 0.001" pos="-0.175109 -0.747575 0.582974" quat="0.0440037 0.0643115 0.339297 0.937446" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0692268 0.0286454 0.001" pos="-0.0968177 -0.438758 0.836852" quat="0.688992 -0.309167 -0.327846 -0.567646" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0550757 0.0236356 0.001" pos="0.0588998 -0.310637 0.579258" quat="0.765324 -0.236343 0.0835552 0.592824" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.121166 0.048054 0.001" pos="-0.215282 -0.859241 0.399643" quat="0.222985 0.239139 0.393324 -0.859294" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.113747 0.0348283 0.001" pos="-0.162097 -0.740698 0.621523" quat="0.178541 0.492743 -0.0445049 0.850498" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0740947 0.024459 0.001" pos="-0.192761 -0.82361 0.537986" quat="0.368956 0.219081 0.0553338 -0.901561" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0879316 0.0380371 0.001" pos="-0.294986 -0.793739 0.538465" quat="0.107639 -0.380663 0.12826 -0.909428" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.117705 0.040876 0.001" pos="-0.350828 -0.788851 0.510975" quat="-0.00113458 -0.0890702 0.100189 -0.990973" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0698376 0.0248697 0.001" pos="-0.20111 -0.318213 0.838182" quat="0.359679 -0.0846439 0.23647 0.898637" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0535742 0.0215201 0.001" pos="0.0215266 -0.313623 0.573722" quat="0.397892 -0.466864 -0.227418 0.756307" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103707 0.0432192 0.001" pos="0.296391 -0.555276 0.787454" quat="0.607759 0.271328 -0.0160853 0.746157" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0655836 0.0225069 0.001" pos="0.00789575 -0.293001 0.580136" quat="0.450328 -0.36091 -0.0740163 0.813308" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.116784 0.0395497 0.001" pos="-0.0503213 -0.369945 0.962602" quat="0.799157 0.446619 -0.351794 0.195245" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0612282 0.0266585 0.001" pos="0.131535 -0.801951 0.701947" quat="0.617665 -0.384163 0.493573 -0.476754" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0667026 0.0216867 0.001" pos="-0.0866689 -0.826416 0.601403" quat="0.894358 -0.0702159 -0.135195 -0.420613" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.066959 0.0285311 0.001" pos="-0.217037 -0.767002 0.561754" quat="-0.00930691 0.091882 -0.133452 -0.986743" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0590496 0.0183019 0.001" pos="-0.0487267 -0.851645 0.480176" quat="0.821886 -0.357794 0.168627 -0.40994" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.084749 0.0321982 0.001" pos="0.170733 -0.627583 0.73081" quat="0.846651 -0.380636 -0.249028 0.276195" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0646998 0.0229193 0.001" pos="-0.272167 -0.650408 0.502101" quat="0.307179 -0.188956 -0.389457 0.847502" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0406105 0.0160562 0.001" pos="-0.156263 -0.367997 0.789278" quat="0.138366 0.223867 0.275992 0.924428" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0740183 0.0279431 0.001" pos="-0.0946574 -0.26811 0.80759" quat="0.86148 0.0295761 0.115554 0.493584" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0920146 0.0326578 0.001" pos="-0.0738878 -0.838001 0.612421" quat="0.766415 -0.34821 -0.334382 -0.423729" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0658627 0.0289736 0.001" pos="-0.199727 -0.318332 0.783386" quat="0.285143 -0.0742465 0.230156 0.927475" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0785972 0.0301709 0.001" pos="-0.0208209 -0.324007 0.782802" quat="0.903859 -0.181923 -0.0263967 0.386323" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0809031 0.0244728 0.001" pos="-0.0198632 -0.3827 0.88891" quat="0.934088 0.0497759 -0.284872 -0.209404" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110863 0.0347907 0.001" pos="-0.2275 -0.779799 0.477168" quat="0.0291912 0.14897 0.159905 -0.97539" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0571317 0.0254211 0.001" pos="-0.156766 -0.396345 0.827511" quat="0.141168 -0.366477 -0.134978 -0.909696" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109152 0.0337864 0.001" pos="0.329135 -0.77904 0.638439" quat="0.83726 -0.0400697 -0.00390504 -0.545321" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0686053 0.0290533 0.001" pos="-0.166945 -0.3716 0.832453" quat="-0.0729068 0.155657 0.419788 0.891198" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0530077 0.0177386 0.001" pos="-0.157536 -0.374424 0.764072" quat="0.286651 -0.072498 0.305704 0.905053" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0667411 0.0213633 0.001" pos="-0.224376 -0.77793 0.549791" quat="0.34196 -0.46432 -0.162153 -0.800735" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0959907 0.0342742 0.001" pos="0.214512 -0.715663 0.759937" quat="0.967432 -0.237593 -0.0141797 -0.0861671" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0440372 0.016425 0.001" pos="-0.101721 -0.328337 0.878995" quat="0.826309 0.342773 -0.00188719 0.446897" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.139797 -0.341079 0.3" quat="0.932001 0 0 -0.362455" material="board"/>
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
    <body name="avocado" pos="-0.0297966 -0.381079 0.566901" quat="0.992363 0.119558 0.0303428 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.021289 0.021289 0.0343615" pos="0 0 -0.0029118" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0191532 0.0191532 0.0334441" pos="0 0 0.00382922" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0352733 -0.00165142 -0.000474589 0.051983" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00165142 -0.000474589 0.051983 -0.00660568 -0.00189836 0.0686927" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00660568 -0.00189836 0.0686927 -0.0148628 -0.0042713 0.0854024" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00249215 -0.103297 0.594916" xyaxes="-0.991527 0.129898 0 -0.0112189 -0.0856352 0.996263" fovy="69.4"/>
  </worldbody>
</mujoco>
