<mujoco model="hard-v1-179">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.287996" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.287996 0.00269205 -0.462625 0.486334" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00269205 -0.462625 0.486334 -0.0417964 -0.472746 0.615989" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0417964 -0.472746 0.615989 -0.0416447 -0.486929 0.719643" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0417964 -0.472746 0.615989 -0.0304772 -0.483788 0.718694" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.00269205 -0.462625 0.486334 -0.037133 -0.471918 0.609203" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.037133 -0.471918 0.609203 -0.094054 -0.45002 0.662962" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.037133 -0.471918 0.609203 -0.0629584 -0.429859 0.679374" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.037133 -0.471918 0.609203 -0.0637442 -0.488684 0.682595" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00269205 -0.462625 0.486334 -0.0527466 -0.371663 0.603312" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0527466 -0.371663 0.603312 -0.0486492 -0.326409 0.698399" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0527466 -0.371663 0.603312 -0.0875291 -0.34636 0.717597" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.287996 -0.0537324 -0.538492 0.458605" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0537324 -0.538492 0.458605 -0.13759 -0.513512 0.532276" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.13759 -0.513512 0.532276 -0.208323 -0.508616 0.565681" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.13759 -0.513512 0.532276 -0.198427 -0.47153 0.561107" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.13759 -0.513512 0.532276 -0.210541 -0.477478 0.560846" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0537324 -0.538492 0.458605 -0.0572722 -0.525855 0.581552" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0572722 -0.525855 0.581552 -0.0365191 -0.515694 0.660734" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0572722 -0.525855 0.581552 -0.104528 -0.512157 0.652416" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0572722 -0.525855 0.581552 -0.0787305 -0.47479 0.646786" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0537324 -0.538492 0.458605 -0.174222 -0.532582 0.537431" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.174222 -0.532582 0.537431 -0.22562 -0.499657 0.602972" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.174222 -0.532582 0.537431 -0.25277 -0.497669 0.548769" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.174222 -0.532582 0.537431 -0.243871 -0.476786 0.593513" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.287996 0.144721 -0.563987 0.53687" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.144721 -0.563987 0.53687 0.314549 -0.589631 0.643031" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.314549 -0.589631 0.643031 0.380052 -0.645362 0.764994" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.314549 -0.589631 0.643031 0.423897 -0.6537 0.726864" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.144721 -0.563987 0.53687 0.293155 -0.603453 0.632144" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.293155 -0.603453 0.632144 0.361727 -0.609074 0.724406" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.293155 -0.603453 0.632144 0.40357 -0.581441 0.700604" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.144721 -0.563987 0.53687 0.213875 -0.658687 0.669519" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.213875 -0.658687 0.669519 0.265794 -0.661721 0.774756" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.213875 -0.658687 0.669519 0.319268 -0.673633 0.762712" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.213875 -0.658687 0.669519 0.21079 -0.717778 0.76975" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.01 -0.5 0.287996 0.0146375 -0.377312 0.689469" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0981512 0.0405861 0.001" pos="0.48731 -0.599547 0.629022" quat="0.941666 0.0507575 0.317932 -0.0980216" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107407 0.0403976 0.001" pos="-0.179625 -0.437899 0.598414" quat="0.347554 -0.146079 0.0249748 0.925874" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.117267 0.0441556 0.001" pos="0.373648 -0.586516 0.7604" quat="0.935373 -0.181087 -0.000794617 0.303784" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0844277 0.0355472 0.001" pos="-0.264795 -0.426395 0.516211" quat="0.481603 -0.24334 0.223828 0.811631" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0472746 0.0155462 0.001" pos="-0.122805 -0.483035 0.619027" quat="0.159036 0.19689 -0.177366 -0.951043" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.077229 0.0320894 0.001" pos="-0.0794124 -0.343804 0.650566" quat="0.61653 0.175182 0.433344 0.633573" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.104684 0.0454196 0.001" pos="-0.099319 -0.36853 0.596482" quat="0.544156 -0.341387 -0.0981212 0.76008" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0732505 0.0327412 0.001" pos="0.0358591 -0.430046 0.708048" quat="0.80191 0.501676 0.0607624 0.318699" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0408125 0.015 0.001" pos="0.431739 -0.548681 0.667773" quat="0.888412 -0.0777898 0.269243 0.363568" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0754908 0.0329066 0.001" pos="-0.118692 -0.482702 0.716882" quat="-0.0909064 -0.158637 0.555309 -0.811297" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0457714 0.0170783 0.001" pos="-0.0315469 -0.465493 0.68394" quat="0.941865 0.0331178 -0.321305 0.0925049" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0879906 0.0359414 0.001" pos="-0.0740436 -0.41884 0.640667" quat="0.693793 0.231049 0.0635735 0.679136" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0993518 0.037034 0.001" pos="-0.150477 -0.271373 0.661813" quat="0.372111 -0.171169 -0.25122 0.876996" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0876723 0.0339894 0.001" pos="-0.190086 -0.345882 0.712747" quat="0.00651713 -0.0228239 0.178815 0.983596" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.104712 0.0466645 0.001" pos="-0.248952 -0.431667 0.493942" quat="0.380003 -0.264835 0.0272523 0.885843" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0606239 0.0224676 0.001" pos="0.205716 -0.785107 0.739929" quat="0.633904 0.250746 -0.0665147 -0.728606" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.117658 0.0390968 0.001" pos="0.352544 -0.556137 0.84959" quat="0.651352 0.109142 -0.511282 0.549927" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0941672 0.0316139 0.001" pos="0.29324 -0.662662 0.868161" quat="-0.0116294 0.61697 0.0961672 0.781003" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11304 0.0355713 0.001" pos="-0.200497 -0.351607 0.51629" quat="0.480215 -0.511186 -0.315794 0.639028" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.111372 0.0478669 0.001" pos="0.372471 -0.489542 0.731264" quat="0.786362 -0.0534387 -0.208531 0.579046" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.10622 0.0400267 0.001" pos="-0.121033 -0.229954 0.712968" quat="0.598951 -0.0553556 -0.0418574 0.797773" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106364 0.0329167 0.001" pos="-0.3238 -0.513938 0.452698" quat="0.0317218 0.445769 -0.0793215 -0.891062" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0416682 0.015 0.001" pos="-0.062069 -0.365296 0.737373" quat="0.60375 -0.130687 -0.426578 -0.660635" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.106178 0.0379841 0.001" pos="-0.148885 -0.444025 0.756287" quat="0.232558 0.0585323 -0.431249 0.869779" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.118217 0.05 0.001" pos="0.0810109 -0.459307 0.645069" quat="0.817586 -0.530851 -0.100098 0.199328" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.121987 0.0499029 0.001" pos="-0.273569 -0.628019 0.574536" quat="0.497922 0.0940298 -0.226807 -0.83174" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0959899 0.0296008 0.001" pos="0.29664 -0.6433 0.765829" quat="0.847378 0.399056 -0.209346 0.280854" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.085881 0.0315834 0.001" pos="0.0575622 -0.534598 0.640824" quat="0.992491 -0.0918246 0.00244989 -0.0807742" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113742 0.0373482 0.001" pos="0.453211 -0.560138 0.589927" quat="0.835688 -0.403884 0.260938 0.265357" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.124751 0.0406461 0.001" pos="0.181044 -0.735639 0.853564" quat="0.429153 -0.161715 -0.427365 -0.779125" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0773258 0.0332096 0.001" pos="-0.112849 -0.461914 0.754196" quat="0.0951876 0.211765 0.125864 0.964496" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0956509 0.0391069 0.001" pos="-0.106953 -0.577929 0.718761" quat="0.296984 -0.307111 0.0410275 -0.903217" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0444652 0.0196131 0.001" pos="0.404006 -0.622147 0.735659" quat="0.690708 -0.376148 -0.214472 -0.57917" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0524089 0.0166505 0.001" pos="-0.263242 -0.518389 0.570483" quat="0.29142 0.155468 -0.623378 -0.708734" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.103598 0.0444852 0.001" pos="-0.216377 -0.422632 0.661905" quat="0.594843 0.314866 -0.402593 0.620435" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0836311 0.0259413 0.001" pos="0.435961 -0.667195 0.702433" quat="0.84272 -0.246344 0.0496964 -0.476096" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0436969 0.015 0.001" pos="0.448121 -0.608797 0.744025" quat="0.889864 -0.13115 -0.29965 0.318043" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0562713 0.0244919 0.001" pos="-0.0853496 -0.525201 0.73097" quat="0.345151 0.0373884 -0.480829 -0.805156" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.116807 0.0442457 0.001" pos="0.317143 -0.478225 0.684012" quat="0.731 -0.126458 -0.335162 0.580787" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0477708 0.0206931 0.001" pos="-0.0453375 -0.548668 0.721624" quat="0.665404 -0.166955 0.104468 -0.720035" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112656 0.0487096 0.001" pos="-0.146052 -0.625095 0.695039" quat="0.544825 -0.201306 -0.00565292 -0.814009" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0780164 0.0336758 0.001" pos="-0.280959 -0.503808 0.532847" quat="0.173071 0.16249 -0.0337442 -0.970827" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0755445 0.0275963 0.001" pos="0.247989 -0.577083 0.781599" quat="0.670865 0.158742 -0.109185 0.716115" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0604231 0.0217146 0.001" pos="-0.207994 -0.4951 0.483877" quat="0.191619 -0.371789 0.301536 0.856814" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.065848 0.0242826 0.001" pos="-0.175253 -0.399473 0.565425" quat="0.688803 -0.322332 -0.341827 0.552093" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0547065 0.0195787 0.001" pos="0.429733 -0.636709 0.71531" quat="0.985275 -0.111245 0.125761 -0.032286" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0589196 0.0206582 0.001" pos="-0.0582521 -0.410897 0.728231" quat="0.780855 -0.154916 -0.253674 -0.54947" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0639081 0.028501 0.001" pos="0.370104 -0.685008 0.737987" quat="0.620931 -0.430396 0.244358 -0.607859" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.113388 0.049631 0.001" pos="0.4224 -0.770248 0.686158" quat="0.540138 0.5027 -0.327262 -0.590291" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116372 0.043216 0.001" pos="-0.321152 -0.505586 0.652208" quat="-0.00885786 -0.44664 0.0452047 -0.893527" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0683895 0.0241538 0.001" pos="0.306449 -0.601912 0.733566" quat="0.922698 0.053044 0.0468885 0.378968" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0900728 0.040214 0.001" pos="0.324045 -0.706984 0.672831" quat="0.611848 -0.240748 0.195932 -0.727525" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0771554 0.0297529 0.001" pos="-0.155759 -0.51225 0.664303" quat="0.0450139 -0.228094 0.426202 -0.874242" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0768091 0.0269221 0.001" pos="-0.0533574 -0.600181 0.680918" quat="0.658505 -0.0486398 -0.275812 -0.698522" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.11505 0.036507 0.001" pos="0.0865226 -0.434434 0.728693" quat="0.942082 -0.261167 -0.140946 0.156231" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0856481 0.0312777 0.001" pos="0.332175 -0.586089 0.772906" quat="0.901404 -0.131305 -0.0494742 0.409613" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.112231 0.0413707 0.001" pos="-0.196195 -0.600386 0.651786" quat="0.333853 -0.168228 0.423277 -0.825274" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0747556 0.0258874 0.001" pos="-0.136333 -0.395304 0.646472" quat="0.25349 -0.0908789 0.183227 0.945469" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115834 0.0450807 0.001" pos="0.170033 -0.575457 0.785066" quat="0.436702 0.267756 -0.169848 0.841873" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0722678 0.0255406 0.001" pos="0.431691 -0.499564 0.689608" quat="0.811621 -0.0489034 0.0426445 0.58057" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0626764 0.0203565 0.001" pos="-0.0404472 -0.415268 0.749589" quat="0.66185 0.263936 -0.0114882 0.701541" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0893525 0.030667 0.001" pos="-0.18057 -0.442339 0.606974" quat="0.0295672 -0.26786 -0.0496812 0.961722" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0807092 0.0346621 0.001" pos="0.311308 -0.523876 0.714319" quat="0.659074 0.185761 -0.196439 0.701802" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0463178 0.0174913 0.001" pos="0.151826 -0.727401 0.777859" quat="0.120954 -0.0607135 -0.308352 -0.941596" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0935825 0.0282151 0.001" pos="0.00730172 -0.434732 0.736817" quat="0.893313 0.0270944 -0.35905 0.268963" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0432141 0.0185878 0.001" pos="-0.0349042 -0.32962 0.726388" quat="0.945783 0.0949896 -0.226912 0.212091" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.080961 0.0346547 0.001" pos="0.280441 -0.617064 0.763522" quat="0.110361 -0.476843 -0.085507 -0.867831" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0546268 0.0226103 0.001" pos="-0.272616 -0.501732 0.554369" quat="0.00168788 -0.213793 -0.272868 0.937994" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0599368 0.0246147 0.001" pos="0.264424 -0.64994 0.798925" quat="-0.049577 0.628136 0.250334 0.735065" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11332 0.036877 0.001" pos="0.400562 -0.682599 0.84969" quat="0.438365 -0.465734 -0.384665 -0.665553" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.12309 0.0464929 0.001" pos="0.0820052 -0.709379 0.818868" quat="-0.0478748 0.177194 0.412681 0.892191" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.113948 0.0376482 0.001" pos="0.277249 -0.538954 0.808273" quat="0.742762 0.0167486 -0.181073 0.644388" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107659 0.0452032 0.001" pos="-0.243882 -0.513718 0.659969" quat="0.395377 -0.353019 -0.480442 -0.698735" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0805671 0.0258562 0.001" pos="0.218028 -0.723964 0.829321" quat="0.429441 -0.25627 -0.156517 -0.851709" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0751958 0.0301216 0.001" pos="0.440728 -0.615136 0.684782" quat="0.944543 -0.26521 0.192951 0.0164658" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0901411 0.0362565 0.001" pos="0.0137326 -0.568843 0.685238" quat="0.829189 -0.275903 0.085079 -0.478628" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0452888 0.0159105 0.001" pos="0.316903 -0.661594 0.746088" quat="0.994117 -0.0129512 0.107526 -0.00133824" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0603077 0.0260815 0.001" pos="-0.0548041 -0.405878 0.62808" quat="0.729271 -0.3564 -0.110034 0.573616" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0612623 0.0245211 0.001" pos="-0.00556978 -0.522564 0.71644" quat="0.933393 -0.0530919 -0.244893 -0.256879" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0639054 0.0252655 0.001" pos="0.33349 -0.604166 0.735888" quat="0.818244 -0.335115 -0.176543 0.432444" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.104306 0.038088 0.001" pos="-0.147275 -0.365179 0.631159" quat="0.357109 -0.0543058 0.309096 0.879763" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0531807 0.0204682 0.001" pos="0.00575558 -0.536053 0.695989" quat="0.863823 0.206498 -0.153622 -0.433093" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0819754 0.0335453 0.001" pos="-0.042058 -0.396951 0.763824" quat="0.677239 -0.275101 -0.252553 -0.633943" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0473924 0.0150982 0.001" pos="0.00341469 -0.307962 0.669051" quat="0.962864 -0.0154342 -0.00389639 0.269516" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.085274 0.0276074 0.001" pos="-0.0457265 -0.410854 0.732656" quat="0.608274 0.548177 -0.193822 0.540313" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.120126 0.0386253 0.001" pos="0.0179162 -0.372284 0.798022" quat="0.815576 0.474352 -0.323773 0.0706942" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0615253 0.0212421 0.001" pos="0.331936 -0.725055 0.708213" quat="0.833692 -0.318532 0.321373 -0.316566" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.041395 0.015 0.001" pos="-0.279063 -0.509695 0.588022" quat="0.073116 0.144317 -0.120462 -0.979446" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0627578 0.0218236 0.001" pos="-0.241761 -0.445321 0.502441" quat="0.515287 -0.380343 -0.0332115 0.767278" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0796563 0.034889 0.001" pos="-0.263296 -0.521556 0.505651" quat="0.26371 0.170897 0.352238 -0.881578" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0973205 0.0397602 0.001" pos="0.216839 -0.752618 0.804554" quat="0.576323 -0.0366977 -0.364488 -0.730516" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0926955 0.0415234 0.001" pos="-0.173937 -0.593971 0.658508" quat="0.41569 0.0534728 -0.189809 -0.887871" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0945153 0.041312 0.001" pos="0.465495 -0.605433 0.714505" quat="0.957517 0.265948 0.0742913 0.0831445" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0654764 0.0238601 0.001" pos="0.334576 -0.710435 0.688769" quat="0.915177 0.139459 0.200048 -0.320909" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102462 0.0407315 0.001" pos="0.317562 -0.634338 0.77408" quat="0.488674 -0.405929 -0.447008 -0.629765" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119031 0.05 0.001" pos="-0.0610521 -0.386571 0.681303" quat="0.597488 -0.235479 -0.409183 0.648172" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.10126 0.0434794 0.001" pos="-0.140734 -0.422744 0.561689" quat="0.282225 -0.20078 0.314542 0.883798" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11257 0.0367394 0.001" pos="-0.26832 -0.60072 0.513542" quat="0.437342 0.042947 0.306905 -0.844214" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0672669 0.0245176 0.001" pos="-0.127249 -0.450232 0.586205" quat="0.104572 -0.267599 0.0680658 0.955417" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.121869 0.05 0.001" pos="-0.12212 -0.327986 0.619954" quat="0.530597 -0.263669 -0.177036 0.785877" material="leaf"/>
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
    <body name="avocado" pos="-0.0119489 -0.38428 0.569463" quat="0.990643 0.0394835 0.13064 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192252 0.0192252 0.0297029" pos="0 0 -0.00378689" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164334 0.0164334 0.0285098" pos="0 0 0.00498002" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0314898 -0.000590118 0.00184544 0.0616173" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000590118 0.00184544 0.0616173 -0.00236047 0.00738176 0.0917449" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00236047 0.00738176 0.0917449 -0.00531106 0.016609 0.121872" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0223562 -0.0259672 0.612203" xyaxes="-0.995448 0.0953045 0 -0.0112374 -0.117373 0.993024" fovy="69.4"/>
  </worldbody>
</mujoco>
