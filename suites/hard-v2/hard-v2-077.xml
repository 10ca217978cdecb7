<mujoco model="hard-v2-077">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299518" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299518 0.102622 -0.670211 0.53773" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.102622 -0.670211 0.53773 0.270945 -0.680891 0.707122" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.270945 -0.680891 0.707122 0.350751 -0.612234 0.866383" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.270945 -0.680891 0.707122 0.373524 -0.619606 0.794573" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.102622 -0.670211 0.53773 0.129298 -0.717208 0.765046" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.129298 -0.717208 0.765046 0.218535 -0.735993 0.92667" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.129298 -0.717208 0.765046 0.160964 -0.672402 0.930414" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.129298 -0.717208 0.765046 0.17079 -0.671027 0.931331" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.102622 -0.670211 0.53773 0.114381 -0.764 0.742274" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.114381 -0.764 0.742274 0.200829 -0.824296 0.861717" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.114381 -0.764 0.742274 0.0794766 -0.829537 0.887795" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.299518 0.0634706 -0.50073 0.537058" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0634706 -0.50073 0.537058 0.184145 -0.487243 0.672394" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.184145 -0.487243 0.672394 0.205441 -0.447058 0.806577" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.184145 -0.487243 0.672394 0.245853 -0.417342 0.747652" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.184145 -0.487243 0.672394 0.225006 -0.430967 0.783641" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0634706 -0.50073 0.537058 0.0453353 -0.457603 0.678168" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0453353 -0.457603 0.678168 0.006622 -0.385461 0.75553" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0453353 -0.457603 0.678168 0.0467317 -0.373401 0.757078" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0453353 -0.457603 0.678168 0.0169808 -0.370221 0.750185" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.299518 -0.0371072 -0.454564 0.453351" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0371072 -0.454564 0.453351 -0.0384921 -0.426033 0.558296" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0384921 -0.426033 0.558296 -0.0521478 -0.367474 0.607488" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0384921 -0.426033 0.558296 -0.0676827 -0.414068 0.620893" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0371072 -0.454564 0.453351 -0.0662899 -0.352737 0.512306" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0662899 -0.352737 0.512306 -0.0785381 -0.312447 0.514282" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0662899 -0.352737 0.512306 -0.0630091 -0.310853 0.517559" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.299518 -0.0708065 -0.60882 0.567013" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0708065 -0.60882 0.567013 -0.17814 -0.551405 0.729797" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.17814 -0.551405 0.729797 -0.237169 -0.584233 0.857558" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.17814 -0.551405 0.729797 -0.313479 -0.517352 0.799343" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.17814 -0.551405 0.729797 -0.280443 -0.57864 0.845221" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0708065 -0.60882 0.567013 -0.0352983 -0.696359 0.782234" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0352983 -0.696359 0.782234 -0.0910548 -0.767675 0.900396" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0352983 -0.696359 0.782234 -0.0576158 -0.799622 0.931325" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0352983 -0.696359 0.782234 0.0276122 -0.715854 0.953245" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0708065 -0.60882 0.567013 -0.174782 -0.71322 0.706892" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.174782 -0.71322 0.706892 -0.29064 -0.779569 0.788332" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.174782 -0.71322 0.706892 -0.230144 -0.719044 0.835" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.174782 -0.71322 0.706892 -0.216811 -0.741802 0.82827" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.0187872 -0.375788 0.745597 0.00370071 -0.365929 0.727695" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.112551 0.0479065 0.001" pos="0.253178 -0.622445 0.879182" quat="0.866453 0.139355 0.0110749 0.479289" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0968432 0.0431996 0.001" pos="-0.162846 -0.758365 0.803862" quat="0.165144 0.105586 0.193955 -0.961229" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.124945 0.0415209 0.001" pos="-0.191283 -0.699587 0.815789" quat="0.0626134 -0.0290206 -0.260264 0.963068" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0834784 0.0288302 0.001" pos="-0.147533 -0.799542 0.827584" quat="0.351905 0.0184231 0.471823 -0.808212" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0875731 0.031619 0.001" pos="0.235584 -0.737829 0.870615" quat="0.958206 -0.148923 -0.0772207 -0.231734" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.113182 0.0439037 0.001" pos="0.0132077 -0.290645 0.677308" quat="0.695448 0.00617931 0.323747 0.641484" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.11911 0.0463924 0.001" pos="-0.188825 -0.626079 0.876568" quat="0.730742 0.188117 -0.22602 0.61607" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0672469 0.0217741 0.001" pos="0.233037 -0.758958 0.802353" quat="0.968171 -0.104614 -0.0121146 0.227054" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0493479 0.0204037 0.001" pos="0.366177 -0.690686 0.780483" quat="0.901492 0.0107731 -0.232718 -0.364745" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0961752 0.0423399 0.001" pos="0.361641 -0.523005 0.806006" quat="0.749449 -0.258904 -0.0594822 0.60643" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0484061 0.0152848 0.001" pos="-0.250778 -0.777467 0.833563" quat="0.561347 -0.0169745 -0.0450795 -0.826177" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0441503 0.016113 0.001" pos="-0.317856 -0.746055 0.828265" quat="0.305039 0.41503 0.0471531 0.855849" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.107182 0.034304 0.001" pos="0.27363 -0.531213 0.914477" quat="0.386578 0.19315 -0.0720938 0.898918" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0536652 0.0225157 0.001" pos="-0.0819765 -0.782519 0.802628" quat="0.501324 0.254643 -0.0555697 -0.825072" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0459101 0.0150814 0.001" pos="0.112473 -0.721206 0.89092" quat="0.282649 -0.31593 -0.0626427 -0.903534" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0990824 0.033144 0.001" pos="-0.0229167 -0.281106 0.60184" quat="0.620225 0.548713 -0.141675 0.542368" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123675 0.05 0.001" pos="-0.166881 -0.867335 0.890437" quat="0.310762 -0.0348362 0.393921 -0.864315" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0818033 0.0360378 0.001" pos="-0.0843346 -0.281103 0.426894" quat="0.597549 -0.3109 0.443221 0.591465" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.106968 0.0364459 0.001" pos="0.242705 -0.319941 0.743105" quat="0.752295 -0.147989 0.0394911 0.640774" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.111939 0.0391884 0.001" pos="-0.00831635 -0.289498 0.662056" quat="0.580183 -0.201 0.235076 0.753476" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.102511 0.0366733 0.001" pos="0.0960116 -0.285526 0.737521" quat="0.878809 -0.246659 -0.061077 0.403885" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.101455 0.0339522 0.001" pos="-0.0307404 -0.808844 0.879341" quat="0.0300636 0.065813 0.300772 0.950947" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0495808 0.0221698 0.001" pos="-0.0223524 -0.330701 0.717601" quat="0.437649 -0.0627365 0.466608 0.766031" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.11501 0.0460259 0.001" pos="-0.157686 -0.258631 0.459652" quat="0.307406 -0.217427 0.0391259 0.925579" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0846148 0.0268849 0.001" pos="0.318923 -0.403683 0.687692" quat="0.960318 0.00755638 0.243972 0.134947" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0529414 0.0237343 0.001" pos="-0.0538692 -0.467048 0.661122" quat="0.755644 -0.1751 -0.258348 -0.575846" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122433 0.05 0.001" pos="-0.141319 -0.853443 0.811695" quat="0.455394 0.217534 0.00574055 -0.863286" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0863382 0.0267855 0.001" pos="0.0660017 -0.642096 0.911363" quat="0.269801 0.0870592 -0.305027 0.909168" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0900265 0.0354693 0.001" pos="0.296313 -0.377475 0.670269" quat="0.820609 -0.372956 0.158366 0.403021" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0488967 0.0160566 0.001" pos="0.405191 -0.625093 0.840303" quat="0.996607 -0.00370282 0.070296 -0.0426634" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0811504 0.0290893 0.001" pos="-0.0830491 -0.757723 0.868346" quat="0.351833 -0.225954 -0.0991305 -0.902957" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0691881 0.0296795 0.001" pos="-0.293677 -0.614095 0.803687" quat="0.265284 0.038068 0.320428 -0.908571" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.10286 0.0442953 0.001" pos="-0.0717475 -0.885518 0.856944" quat="0.635833 0.122121 0.133066 -0.750397" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121933 0.05 0.001" pos="0.446171 -0.524689 0.821867" quat="0.900352 -0.194375 0.0992611 0.376472" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0458882 0.0152268 0.001" pos="-0.0930893 -0.782807 0.821675" quat="0.393115 0.336182 -0.224795 -0.825778" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0749438 0.0268403 0.001" pos="-0.249072 -0.805904 0.848671" quat="0.608255 -0.157489 0.0755305 -0.774286" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0415993 0.015949 0.001" pos="-0.219122 -0.770993 0.854344" quat="0.764035 -0.112324 -0.135462 -0.620713" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.044292 0.0153728 0.001" pos="0.317724 -0.635911 0.815401" quat="-0.0880066 0.616537 0.230996 0.747515" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0820038 0.0262285 0.001" pos="0.0752143 -0.633508 0.972294" quat="0.863268 0.0114562 -0.107196 0.493099" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0923198 0.0400216 0.001" pos="-0.181533 -0.813539 0.865358" quat="0.0906907 0.265026 -0.533069 -0.798357" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.122446 0.0446468 0.001" pos="0.294987 -0.739433 0.883495" quat="0.588612 -0.32722 -0.249072 -0.696008" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123665 0.0398624 0.001" pos="0.0353105 -0.620161 0.892285" quat="0.269422 0.167777 0.0565629 0.946606" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0463138 0.0173 0.001" pos="-0.321752 -0.770117 0.739621" quat="0.134839 0.271621 0.389999 -0.869449" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0937049 0.0325035 0.001" pos="0.207162 -0.839401 0.918852" quat="0.566397 -0.445607 0.318668 -0.615694" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.1228 0.05 0.001" pos="0.0633801 -0.454158 0.75229" quat="0.00791465 0.213736 0.386618 0.897096" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0482886 0.016478 0.001" pos="0.229293 -0.693466 0.940237" quat="0.977811 -0.0779641 -0.0571407 -0.185855" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0766113 0.0295983 0.001" pos="-0.08554 -0.324221 0.622002" quat="0.608643 0.17914 0.209078 0.744143" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0802684 0.0335232 0.001" pos="0.0836172 -0.30389 0.743407" quat="0.858682 -0.329347 -0.114278 0.375682" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.120122 0.0433541 0.001" pos="0.150206 -0.473455 0.887841" quat="0.232149 -0.411486 -0.111188 -0.874313" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104877 0.0398353 0.001" pos="-0.110247 -0.717325 0.862331" quat="0.939569 -0.0523883 -0.335002 0.0473196" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124439 0.0405053 0.001" pos="0.163712 -0.789858 0.999017" quat="0.69384 -0.0363895 -0.364163 -0.620199" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0650643 0.0237831 0.001" pos="0.0975106 -0.881386 0.814973" quat="0.69564 -0.19601 0.289484 -0.627585" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112312 0.0396331 0.001" pos="-0.256393 -0.482437 0.910326" quat="0.701326 0.131807 -0.392643 0.580172" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.104159 0.0369777 0.001" pos="0.190487 -0.552687 0.84762" quat="0.672723 0.0462416 -0.459124 -0.578369" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0665828 0.0293924 0.001" pos="0.209922 -0.762651 0.907265" quat="0.688896 0.362054 -0.190961 0.598225" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0881371 0.0276298 0.001" pos="0.152075 -0.750122 0.890122" quat="0.876048 -0.0559221 -0.41533 0.238568" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.054443 0.0171053 0.001" pos="0.0834603 -0.368653 0.719204" quat="0.893558 -0.278692 -0.142257 0.321944" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0671984 0.0278098 0.001" pos="0.419341 -0.674163 0.763249" quat="0.868202 -0.427184 0.160594 -0.194804" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0541449 0.01718 0.001" pos="-0.295497 -0.536937 0.776159" quat="0.237525 -0.120165 0.0959104 0.959137" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0698003 0.0268354 0.001" pos="0.270632 -0.712248 0.856127" quat="0.738174 -0.657139 0.0120769 0.152056" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0585448 0.0176136 0.001" pos="-0.301616 -0.84832 0.764635" quat="0.59736 0.261798 -0.0614243 -0.755546" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10779 0.042273 0.001" pos="0.273319 -0.705638 0.85912" quat="0.99788 0.0299167 -0.0248266 -0.0521935" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.055019 0.0229614 0.001" pos="0.135849 -0.607262 0.935765" quat="0.538657 -0.174656 -0.317565 0.760589" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0935143 0.0319537 0.001" pos="-0.0210891 -0.823958 0.858066" quat="0.0408097 0.00271566 -0.277984 -0.959715" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121338 0.05 0.001" pos="-0.228384 -0.697548 0.804766" quat="0.673583 0.166513 -0.293215 -0.657712" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0849579 0.0352033 0.001" pos="-0.257929 -0.813398 0.772354" quat="0.446696 0.141377 -0.133831 -0.87325" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0771183 0.0237064 0.001" pos="0.26309 -0.393644 0.758535" quat="0.88196 0.265448 0.150781 0.359095" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0754687 0.0337413 0.001" pos="0.151796 -0.404902 0.828257" quat="0.22358 0.224115 -0.242427 0.917068" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0621661 0.0259758 0.001" pos="0.270497 -0.692245 0.895095" quat="0.944953 0.164502 0.10272 0.263537" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0823358 0.0258028 0.001" pos="-0.0397498 -0.702458 0.94851" quat="0.733467 0.0662298 -0.532787 0.416867" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124604 0.05 0.001" pos="-0.167353 -0.488256 0.915441" quat="0.824273 -0.0746631 -0.452402 0.332163" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0873048 0.0275694 0.001" pos="0.307544 -0.397769 0.740159" quat="0.794822 0.553517 0.223893 0.108397" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0621062 0.0206261 0.001" pos="-0.0341666 -0.344228 0.708702" quat="0.36725 -0.267235 0.0197548 0.890686" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.106413 0.0396845 0.001" pos="-0.107731 -0.76842 0.857667" quat="0.576373 0.753329 -0.289101 0.129269" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0427587 0.015 0.001" pos="-0.239621 -0.775129 0.845036" quat="0.646235 -0.018602 -0.112728 -0.754538" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0661763 0.0276556 0.001" pos="-0.14134 -0.385072 0.602912" quat="0.200616 -0.0778666 0.179492 0.959934" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.046326 0.0186133 0.001" pos="0.165348 -0.72541 0.959606" quat="0.727958 -0.0973747 -0.269945 -0.622676" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0695576 0.0259285 0.001" pos="-0.132302 -0.347666 0.598386" quat="0.144251 0.0131021 0.331441 0.932291" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0725064 0.028241 0.001" pos="0.264586 -0.776762 0.836132" quat="0.976361 0.0127291 0.0263698 0.214155" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.048188 0.01547 0.001" pos="-0.237965 -0.771179 0.780939" quat="0.487601 -0.106754 0.16672 -0.850325" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0806856 0.0288324 0.001" pos="-0.318408 -0.598442 0.755056" quat="0.108236 0.268931 -0.225841 -0.930031" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0734224 0.0307755 0.001" pos="0.054253 -0.386981 0.82757" quat="0.854786 0.169297 -0.478863 0.106626" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0662979 0.0210504 0.001" pos="0.0853248 -0.320875 0.713417" quat="0.808833 -0.290171 0.0768363 0.505653" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.102233 0.0328372 0.001" pos="-0.0796704 -0.424997 0.680175" quat="0.0490018 -0.0843786 -0.132927 0.986311" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0683782 0.0229913 0.001" pos="0.0381206 -0.413299 0.806178" quat="0.683876 -0.313246 -0.553987 -0.356776" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.102418 0.0458866 0.001" pos="-0.383214 -0.462546 0.7224" quat="0.220852 -0.392774 -0.0950722 0.887645" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.122216 0.0428766 0.001" pos="0.0658938 -0.796132 0.974541" quat="0.967144 -0.0525678 -0.242102 -0.0570674" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0522823 0.0218885 0.001" pos="0.102531 -0.699837 0.912141" quat="0.142749 -0.280107 -0.136005 -0.939503" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0467958 0.0155477 0.001" pos="0.0306378 -0.373483 0.670857" quat="0.609859 -0.309617 0.090614 0.723877" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0853484 0.0364247 0.001" pos="0.0724243 -0.387796 0.822442" quat="0.890751 -0.0228053 -0.451549 0.0463213" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0955535 0.0427094 0.001" pos="0.279717 -0.774111 0.809938" quat="0.955039 0.245119 0.110357 0.125055" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0440837 0.0168448 0.001" pos="-0.26828 -0.816126 0.822817" quat="0.789547 -0.00128999 -0.427508 -0.440285" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0809159 0.0326964 0.001" pos="0.325919 -0.545539 0.787575" quat="0.663882 -0.31413 -0.1962 0.649683" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117165 0.0479873 0.001" pos="-0.352267 -0.556737 0.808854" quat="0.0804164 -0.0581109 0.103213 0.989699" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0658606 0.0270621 0.001" pos="-0.159113 -0.695249 0.850568" quat="0.890115 0.00115732 -0.3637 0.274618" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0696224 0.0259949 0.001" pos="-0.240707 -0.629471 0.893033" quat="0.779496 -0.269458 -0.26955 -0.497112" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.121288 0.0374131 0.001" pos="0.16511 -0.383734 0.808492" quat="0.967103 -0.00171695 -0.253378 0.02256" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0590428 0.021094 0.001" pos="-0.0390822 -0.815165 0.91227" quat="0.849573 -0.319706 -0.00380156 -0.419523" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0602283 0.0183286 0.001" pos="0.272898 -0.815657 0.84195" quat="0.981684 0.123683 0.138997 0.0409787" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0552681 0.0244148 0.001" pos="0.0356771 -0.331574 0.727675" quat="0.816361 0.0451278 0.179372 0.547124" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0609649 0.0242402 0.001" pos="0.0157921 -0.788481 0.957569" quat="0.61805 0.26044 -0.423971 -0.608633" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0604342 0.0202939 0.001" pos="0.206524 -0.898199 0.848533" quat="0.596852 -0.428251 0.483564 -0.475957" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.065508 0.0241445 0.001" pos="0.286195 -0.775194 0.907518" quat="0.955416 -0.0859773 0.146247 -0.241661" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.122301 0.05 0.001" pos="-0.360862 -0.725587 0.690984" quat="-0.0171098 -0.255505 -0.426942 0.867263" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0564467 0.0205212 0.001" pos="0.106096 -0.392133 0.778902" quat="0.955694 0.0652486 -0.28642 0.018861" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0534848 0.0238565 0.001" pos="0.365138 -0.555728 0.835041" quat="0.550124 -0.596145 -0.312146 0.49451" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0578942 0.0248904 0.001" pos="-0.26169 -0.64425 0.854002" quat="0.736125 -0.0340374 -0.182915 -0.650772" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0690332 0.0246877 0.001" pos="0.221314 -0.751214 0.881782" quat="0.616195 0.586464 0.0735259 0.520536" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0766168 0.0260994 0.001" pos="-0.0769777 -0.712183 0.966334" quat="0.729406 0.127322 -0.497514 0.451925" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0409067 0.0181289 0.001" pos="0.398758 -0.579333 0.765129" quat="0.838917 -0.147972 0.230974 0.470079" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.116783 0.0375284 0.001" pos="0.321558 -0.497904 0.786635" quat="0.967977 -0.178826 -0.0774647 -0.158244" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.106999 0.0447526 0.001" pos="-0.247039 -0.674627 0.912706" quat="0.797452 0.0312175 -0.365587 -0.479002" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0685381 0.0241231 0.001" pos="-0.0712145 -0.397916 0.743343" quat="0.0112155 0.00509675 -0.00368837 -0.999917" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0829419 0.0363171 0.001" pos="-0.141758 -0.372047 0.645391" quat="-0.000743243 -0.203124 0.0916018 -0.974859" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0934467 0.0357327 0.001" pos="-0.354848 -0.553775 0.712386" quat="0.0800427 0.34121 -0.137353 -0.926447" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0423133 0.017444 0.001" pos="0.00399057 -0.34035 0.723221" quat="0.561732 -0.369131 -0.0722395 0.736872" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0586792 0.0252393 0.001" pos="0.081988 -0.353973 0.724542" quat="0.916225 -0.165222 -0.0804779 0.35603" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0514013 0.0175661 0.001" pos="0.199185 -0.50305 0.839285" quat="0.663861 -0.133403 -0.288255 -0.677053" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0627635 0.0190763 0.001" pos="-0.372108 -0.535706 0.751668" quat="0.170288 0.30664 0.130167 -0.927378" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0826435 0.0370154 0.001" pos="0.0928375 -0.658294 0.907713" quat="0.956425 0.0878795 0.0178512 0.277868" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.103992 0.033244 0.001" pos="-0.138095 -0.749934 1.00353" quat="0.27514 0.293479 -0.137192 0.905177" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0712788 0.0286838 0.001" pos="-0.0738753 -0.751188 1.00085" quat="0.634267 -0.0589849 -0.670593 0.380174" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0837692 0.0299145 0.001" pos="-0.296728 -0.530245 0.730301" quat="0.111896 -0.205486 -0.204625 0.950465" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.104599 0.0366321 0.001" pos="0.356016 -0.493774 0.850778" quat="0.721462 0.0388032 0.126979 0.679605" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0485352 0.015087 0.001" pos="0.280937 -0.457265 0.798367" quat="0.916467 -0.316619 -0.0432767 -0.240764" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0432437 0.0184804 0.001" pos="-0.256514 -0.605051 0.891288" quat="0.833902 0.100127 -0.499682 -0.211895" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.101856 0.0368367 0.001" pos="0.204109 -0.56938 0.906653" quat="0.740863 0.38461 0.293209 0.466075" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0938021 0.0409539 0.001" pos="0.251073 -0.354484 0.663789" quat="0.740941 -0.285464 0.114874 0.596926" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0452918 0.0153949 0.001" pos="-0.198737 -0.782312 0.746509" quat="0.638341 0.105491 -0.10885 -0.754681" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0548417 0.0175449 0.001" pos="-0.328603 -0.578894 0.796085" quat="0.442741 -0.0558913 -0.058121 -0.893017" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.114454 0.0428716 0.001" pos="0.293532 -0.538273 0.77221" quat="0.924001 -0.0188611 -0.209293 -0.319474" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0922469 0.0369654 0.001" pos="-0.0114037 -0.88059 0.886299" quat="0.642942 0.536603 -0.232941 -0.49439" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0822111 0.0321137 0.001" pos="-0.361702 -0.595131 0.797047" quat="0.237229 0.0857306 0.72545 -0.640386" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0545239 0.0194421 0.001" pos="-0.263126 -0.538004 0.894749" quat="0.436278 0.624521 -0.00340619 0.647783" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.123443 0.0494786 0.001" pos="-0.308474 -0.472786 0.83896" quat="0.405579 0.0518071 -0.120659 0.904579" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0994091 0.0384041 0.001" pos="-0.0350434 -0.278687 0.5418" quat="0.737434 -0.150489 0.222286 0.619785" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0673824 0.0273667 0.001" pos="0.131105 -0.426355 0.834914" quat="0.120232 0.187059 0.0521556 0.973567" material="leaf"/>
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
    <body name="avocado" pos="0.0363459 -0.363031 0.604412" quat="0.988697 0.0566613 -0.138807 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021624 0.021624 0.0278445" pos="0 0 -0.00726951" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158748 0.0158748 0.0255541" pos="0 0 0.00955991" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.033114 0.000277391 0.00127183 0.0644177" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000277391 0.00127183 0.0644177 0.00110956 0.00508733 0.0957213" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00110956 0.00508733 0.0957213 0.00249652 0.0114465 0.127025" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00688742 -0.0613665 0.616508" xyaxes="-0.999564 -0.029541 0 0.00276978 -0.0937198 0.995595" fovy="69.4"/>
  </worldbody>
</mujoco>
