<mujoco model="hard-v2-239">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306339" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306339 0.0437921 -0.427562 0.45052" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0437921 -0.427562 0.45052 0.0235664 -0.390809 0.558968" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0235664 -0.390809 0.558968 0.0276873 -0.378495 0.631596" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0235664 -0.390809 0.558968 0.0553998 -0.368976 0.632292" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0235664 -0.390809 0.558968 -0.0165236 -0.373308 0.622852" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0437921 -0.427562 0.45052 0.0223719 -0.344851 0.526598" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0223719 -0.344851 0.526598 -0.0216395 -0.306452 0.58154" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0223719 -0.344851 0.526598 -0.015641 -0.278594 0.560801" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0437921 -0.427562 0.45052 0.101568 -0.396731 0.563587" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.101568 -0.396731 0.563587 0.1104 -0.328389 0.627824" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.101568 -0.396731 0.563587 0.153238 -0.348274 0.615795" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.306339 -0.0499356 -0.486478 0.521045" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0499356 -0.486478 0.521045 -0.175243 -0.449987 0.629015" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.175243 -0.449987 0.629015 -0.275344 -0.4078 0.676218" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.175243 -0.449987 0.629015 -0.259507 -0.377797 0.678657" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.175243 -0.449987 0.629015 -0.255756 -0.477238 0.709287" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0499356 -0.486478 0.521045 -0.0997475 -0.534992 0.639141" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0997475 -0.534992 0.639141 -0.168384 -0.561962 0.707063" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0997475 -0.534992 0.639141 -0.115537 -0.510848 0.743831" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0499356 -0.486478 0.521045 -0.0600124 -0.468478 0.660183" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0600124 -0.468478 0.660183 -0.091729 -0.414791 0.737614" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0600124 -0.468478 0.660183 -0.0561921 -0.429091 0.736035" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0600124 -0.468478 0.660183 -0.100523 -0.431423 0.748154" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.306339 -0.0342999 -0.578269 0.490153" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0342999 -0.578269 0.490153 -0.121803 -0.699033 0.541823" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.121803 -0.699033 0.541823 -0.221992 -0.751524 0.577541" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.121803 -0.699033 0.541823 -0.139712 -0.773131 0.61322" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.121803 -0.699033 0.541823 -0.160874 -0.764892 0.612521" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0342999 -0.578269 0.490153 -0.0928402 -0.698938 0.539578" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0928402 -0.698938 0.539578 -0.109216 -0.807636 0.553115" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0928402 -0.698938 0.539578 -0.105188 -0.767418 0.625268" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0928402 -0.698938 0.539578 -0.125622 -0.802705 0.525384" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0342999 -0.578269 0.490153 -0.134875 -0.602987 0.615134" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.134875 -0.602987 0.615134 -0.170889 -0.649055 0.697093" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.134875 -0.602987 0.615134 -0.196331 -0.680216 0.692831" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.134875 -0.602987 0.615134 -0.233212 -0.589349 0.677006" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.306339 0.109139 -0.547004 0.490524" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.109139 -0.547004 0.490524 0.209515 -0.528151 0.578653" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.209515 -0.528151 0.578653 0.283644 -0.558782 0.616307" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.209515 -0.528151 0.578653 0.255029 -0.502486 0.660474" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.109139 -0.547004 0.490524 0.123998 -0.580072 0.628728" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.123998 -0.580072 0.628728 0.112733 -0.607779 0.71998" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.123998 -0.580072 0.628728 0.157504 -0.570539 0.716099" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="0.109139 -0.547004 0.490524 0.233602 -0.542253 0.5334" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.233602 -0.542253 0.5334 0.310656 -0.588995 0.575212" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.233602 -0.542253 0.5334 0.312914 -0.555235 0.599849" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.233602 -0.542253 0.5334 0.336313 -0.552236 0.541843" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0536879 -0.37015 0.628349 0.023698 -0.320072 0.626458" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0505573 0.0156984 0.001" pos="-0.204008 -0.77786 0.625108" quat="0.0801805 -0.0564407 -0.54436 -0.833101" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101468 0.0401513 0.001" pos="-0.211717 -0.847622 0.633308" quat="0.665452 -0.254898 -0.114069 -0.692234" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113909 0.0402201 0.001" pos="-0.177355 -0.312632 0.720225" quat="0.786154 0.171359 -0.212558 0.554452" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0488698 0.015748 0.001" pos="-0.272082 -0.734016 0.541991" quat="0.101787 -0.312267 -0.134169 0.934948" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0614553 0.0201646 0.001" pos="-0.26111 -0.424432 0.762721" quat="0.603535 0.29586 -0.261171 0.692821" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.067525 0.026451 0.001" pos="0.360799 -0.606512 0.584739" quat="0.860219 -0.106495 -0.259227 -0.426008" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0972159 0.0306114 0.001" pos="-0.136764 -0.845736 0.600058" quat="0.507327 -0.365686 -0.0436924 -0.779092" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106446 0.0349203 0.001" pos="0.375071 -0.460428 0.573956" quat="0.901499 0.0923431 0.0996314 0.410908" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0587825 0.0223329 0.001" pos="0.174695 -0.587115 0.752737" quat="0.957982 -0.00362127 -0.250484 0.139697" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0945743 0.036705 0.001" pos="-0.286394 -0.631679 0.721392" quat="0.20039 0.1641 0.00213324 0.965873" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0581652 0.0209272 0.001" pos="-0.274914 -0.59512 0.621289" quat="-0.125377 0.314642 -0.417197 -0.843343" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0474314 0.015 0.001" pos="0.355343 -0.597219 0.532397" quat="0.922606 0.0817794 0.362482 -0.103522" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0615473 0.0238813 0.001" pos="-0.0372795 -0.795497 0.625364" quat="0.961782 -0.0923577 -0.0486378 -0.253141" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0887248 0.0314815 0.001" pos="-0.198547 -0.811132 0.529592" quat="0.129652 0.165671 -0.416066 -0.884665" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0614206 0.0211886 0.001" pos="0.360037 -0.583386 0.595219" quat="0.712323 -0.515844 -0.186978 -0.437653" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0555063 0.0220145 0.001" pos="0.340632 -0.631532 0.527639" quat="0.779528 0.323903 0.231945 -0.483346" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0582478 0.0207051 0.001" pos="-0.087862 -0.847561 0.548893" quat="0.645614 -0.55079 0.195847 -0.491382" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0873372 0.034932 0.001" pos="0.258229 -0.570333 0.701187" quat="0.885299 0.460768 0.0566114 -0.0270641" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115236 0.0435217 0.001" pos="-0.0834538 -0.852169 0.571914" quat="0.853157 0.088957 -0.00117291 -0.514012" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0965689 0.0362541 0.001" pos="-0.23802 -0.851268 0.530192" quat="0.652258 -0.0522103 0.377757 -0.655082" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0532675 0.0195486 0.001" pos="-0.179844 -0.693817 0.646245" quat="0.584225 0.0310965 0.237312 -0.775498" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.062497 0.0189505 0.001" pos="-0.225663 -0.698896 0.615834" quat="0.326147 0.299252 -0.283429 0.850732" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.067102 0.0203185 0.001" pos="-0.121049 -0.828719 0.560607" quat="0.645883 0.415492 -0.0612831 -0.637531" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0714255 0.0221778 0.001" pos="0.0315487 -0.316199 0.661179" quat="0.848593 -0.177136 -0.378912 0.323941" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.110796 0.0339403 0.001" pos="-0.0281522 -0.192448 0.471792" quat="0.534693 -0.396198 0.10123 0.739515" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0723279 0.0239354 0.001" pos="-0.207842 -0.725248 0.673726" quat="0.303639 0.368408 -0.116203 0.870963" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0504964 0.0174999 0.001" pos="-0.259177 -0.337386 0.631943" quat="0.532499 -0.354809 0.0560462 0.76643" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0779662 0.0264963 0.001" pos="0.380896 -0.480097 0.513954" quat="0.81076 -0.357999 -0.0238643 0.462531" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0431932 0.015 0.001" pos="0.343341 -0.549056 0.488774" quat="0.840748 0.165041 0.508207 -0.0873478" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109019 0.0390183 0.001" pos="0.150766 -0.306905 0.590136" quat="0.941834 -0.140187 0.0823285 0.29414" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.103773 0.0331861 0.001" pos="0.0779107 -0.506521 0.776711" quat="0.373776 0.158832 -0.31871 0.856439" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0950237 0.0385351 0.001" pos="0.15305 -0.703539 0.695355" quat="0.817809 0.000257029 -0.00606804 -0.575458" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0819251 0.0357543 0.001" pos="-0.029727 -0.480183 0.781877" quat="0.849366 0.206348 -0.480672 -0.0703695" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0788292 0.0264316 0.001" pos="-0.144282 -0.644417 0.737412" quat="0.772303 -0.0422514 -0.215498 -0.596091" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0756728 0.0255292 0.001" pos="0.0495254 -0.353353 0.679015" quat="0.140651 -0.39763 -0.228377 -0.877469" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0629431 0.0260983 0.001" pos="0.0747278 -0.601387 0.695038" quat="0.119491 -0.357154 0.108584 -0.919985" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0739153 0.0249723 0.001" pos="-0.0420131 -0.539664 0.78215" quat="0.938275 0.171371 -0.277152 -0.116016" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0404876 0.0181637 0.001" pos="0.130562 -0.309428 0.587553" quat="0.647078 -0.139559 0.00909969 0.749487" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106564 0.0433726 0.001" pos="-0.132558 -0.535934 0.815337" quat="0.474419 0.624434 -0.272465 0.557469" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0897205 0.0378405 0.001" pos="-0.209063 -0.755061 0.662159" quat="0.0825024 -0.607072 0.0818465 -0.786103" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0524245 0.0198887 0.001" pos="-0.0597017 -0.802708 0.594984" quat="0.854625 -0.292645 0.216668 -0.370175" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.114346 0.0420971 0.001" pos="0.231283 -0.675038 0.735259" quat="0.754204 -0.465162 0.168165 -0.431882" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0727357 0.0219908 0.001" pos="-0.235379 -0.645578 0.736287" quat="0.621155 -0.174198 -0.441368 -0.623711" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.119955 0.05 0.001" pos="-0.0502653 -0.476527 0.843723" quat="0.767803 -0.212232 -0.466256 -0.384763" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0434706 0.0182071 0.001" pos="0.16589 -0.62666 0.704195" quat="0.807295 0.0986033 -0.229089 -0.534856" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0755118 0.0280936 0.001" pos="0.0450789 -0.29865 0.563091" quat="0.728976 -0.243823 -0.150744 0.621627" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.110305 0.0379047 0.001" pos="0.244579 -0.413466 0.671546" quat="0.917579 0.150082 -0.281288 -0.237489" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106637 0.0457784 0.001" pos="0.00315293 -0.346139 0.656676" quat="0.118844 0.253336 -0.148003 0.948574" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0994874 0.0420389 0.001" pos="0.0515642 -0.260538 0.609803" quat="0.695491 -0.192959 -0.169773 0.670996" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0936383 0.0344959 0.001" pos="-0.101456 -0.795706 0.450553" quat="0.484255 0.505634 0.173922 -0.692519" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124131 0.048608 0.001" pos="0.419042 -0.461976 0.603183" quat="0.887166 0.153803 -0.181143 0.395561" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0650746 0.0197057 0.001" pos="-0.269192 -0.326221 0.622624" quat="0.593981 -0.180467 0.31757 0.716776" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0715202 0.0266082 0.001" pos="-0.140149 -0.822724 0.573357" quat="0.449562 0.282583 -0.108012 -0.840461" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0809617 0.0345536 0.001" pos="-0.105087 -0.33821 0.686895" quat="0.574333 -0.262611 -0.0283942 0.774836" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.110686 0.0471266 0.001" pos="-0.190524 -0.861648 0.596103" quat="0.333817 -0.325767 0.0504929 -0.883115" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0825641 0.026264 0.001" pos="0.252079 -0.581422 0.712204" quat="0.713502 -0.0519517 -0.397485 -0.574649" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0555352 0.0210772 0.001" pos="0.36596 -0.615547 0.532459" quat="0.840857 0.0558388 0.0434707 -0.536611" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0923785 0.0391107 0.001" pos="-0.248703 -0.319118 0.70582" quat="0.657125 0.277496 0.00349875 0.700836" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0480405 0.015 0.001" pos="-0.187844 -0.720978 0.570269" quat="0.0459582 -0.0874661 -0.117006 -0.988204" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0820749 0.0306494 0.001" pos="0.31037 -0.427816 0.63367" quat="0.885593 0.0644848 0.179837 0.423351" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0984929 0.0390217 0.001" pos="0.00293414 -0.635555 0.727288" quat="0.127548 0.00268667 -0.272521 -0.953654" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0833808 0.0309691 0.001" pos="-0.102945 -0.385768 0.583982" quat="0.0168256 0.140751 -0.208036 -0.967795" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0519079 0.0230314 0.001" pos="-0.0680452 -0.784889 0.50081" quat="0.662597 0.547834 0.0885719 -0.502989" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110337 0.0415253 0.001" pos="-0.352736 -0.446014 0.695929" quat="0.231592 -0.0907587 -0.0879492 -0.964569" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0830113 0.0273528 0.001" pos="-0.0902666 -0.513604 0.788776" quat="0.623772 -0.315202 -0.208964 -0.684025" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0713678 0.0261869 0.001" pos="0.0280495 -0.618152 0.724577" quat="0.0609929 -0.0568841 0.11529 -0.989824" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.122611 0.0413118 0.001" pos="0.195892 -0.562263 0.769407" quat="0.201864 -0.49435 0.0963541 -0.839991" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0766278 0.034477 0.001" pos="-0.0767387 -0.246485 0.501485" quat="0.0645712 -0.397147 -0.322515 0.85679" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0688017 0.0260992 0.001" pos="-0.150185 -0.822051 0.488481" quat="0.0677564 0.482105 -0.319383 -0.813006" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.115956 0.0412801 0.001" pos="-0.0989271 -0.868637 0.440059" quat="0.677499 0.277587 0.410498 -0.543536" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.09203 0.0344694 0.001" pos="-0.0236641 -0.830746 0.518183" quat="0.895402 0.260674 0.0505323 -0.357422" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0836566 0.0308073 0.001" pos="-0.164886 -0.466493 0.769517" quat="0.0951833 -0.315107 0.472428 -0.817594" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0852452 0.0362378 0.001" pos="0.0756782 -0.523789 0.750204" quat="0.327861 0.443225 0.309779 0.774658" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.104799 0.0349225 0.001" pos="0.163195 -0.248147 0.556341" quat="0.577723 -0.484716 -0.15368 0.638489" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0744743 0.0305189 0.001" pos="-0.0517641 -0.229077 0.495746" quat="0.395749 -0.375223 0.132166 0.827721" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0847718 0.0304891 0.001" pos="-0.25313 -0.494342 0.700058" quat="0.613206 0.155431 0.00790599 0.77444" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0642145 0.0275998 0.001" pos="-0.0842687 -0.491517 0.789581" quat="0.718264 -0.194455 -0.359387 -0.563139" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0886832 0.0276604 0.001" pos="-0.0273762 -0.334247 0.748641" quat="0.829989 0.3485 0.112579 0.420704" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.109317 0.0361142 0.001" pos="-0.315849 -0.670677 0.635724" quat="0.293553 0.261714 -0.250799 -0.884552" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0929657 0.0304028 0.001" pos="-0.015194 -0.501112 0.775119" quat="0.946182 0.248992 -0.177299 0.106336" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0405431 0.015 0.001" pos="-0.0936219 -0.555542 0.764072" quat="0.827882 -0.0072333 -0.310846 -0.466834" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0514396 0.0186207 0.001" pos="-0.247039 -0.341187 0.732681" quat="0.761431 0.118548 -0.466303 0.434432" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.082463 0.0363023 0.001" pos="-0.0536365 -0.838622 0.590744" quat="0.867173 0.0616655 0.1004 -0.483868" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0815076 0.0265861 0.001" pos="0.0271221 -0.627711 0.681845" quat="0.172331 -0.00812229 -0.0617957 -0.983065" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.104501 0.03519 0.001" pos="0.062355 -0.374284 0.715661" quat="0.153771 -0.535548 -0.0454112 -0.829145" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119964 0.0370697 0.001" pos="-0.146002 -0.688834 0.733262" quat="0.743429 -0.0465862 -0.126865 -0.655018" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0993501 0.0408392 0.001" pos="-0.177202 -0.312678 0.669552" quat="0.792133 -0.121963 -0.198386 0.564175" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0947621 0.0364898 0.001" pos="0.302116 -0.547658 0.437627" quat="0.769945 -0.372277 0.474789 0.207773" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0474282 0.015 0.001" pos="-0.298397 -0.445164 0.682508" quat="0.125083 -0.244231 -0.523412 0.806688" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0604723 0.0208866 0.001" pos="-0.133232 -0.672375 0.721955" quat="0.814629 0.297921 -0.497521 -0.00981586" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0462398 0.0203563 0.001" pos="-0.208858 -0.635014 0.721785" quat="0.408608 0.328849 -0.324411 0.787182" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.050557 0.0217613 0.001" pos="-0.125776 -0.731295 0.672342" quat="0.333444 0.473833 -0.0748632 0.811599" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0560295 0.0202889 0.001" pos="-0.302523 -0.422772 0.692808" quat="0.208667 -0.197085 0.0984628 -0.952849" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0993056 0.0331397 0.001" pos="-0.0535101 -0.889081 0.505263" quat="0.903 -0.00521066 0.0998809 -0.417837" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0999584 0.0428108 0.001" pos="-0.228094 -0.469958 0.713449" quat="0.381563 0.194655 0.22616 0.874855" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0842481 0.0360948 0.001" pos="0.0839334 -0.296993 0.638232" quat="0.875121 -0.132381 -0.106733 0.453042" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0417739 0.015 0.001" pos="0.101009 -0.279795 0.600191" quat="0.463771 -0.449969 -0.195254 0.737781" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0670657 0.0214956 0.001" pos="-0.295266 -0.58139 0.623896" quat="0.000268578 -0.349173 -0.138155 0.926818" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0442777 0.0152737 0.001" pos="-0.250208 -0.348231 0.729187" quat="0.757705 0.0657088 -0.52997 0.375096" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0750986 0.0320883 0.001" pos="0.190217 -0.452197 0.684093" quat="0.407899 0.204829 -0.183901 0.870543" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0993272 0.0428204 0.001" pos="0.048765 -0.251497 0.644933" quat="0.774519 0.417378 -0.174148 0.442253" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0617896 0.0211659 0.001" pos="-0.241335 -0.535214 0.65549" quat="0.532755 0.236104 -0.170584 -0.794561" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11929 0.05 0.001" pos="-0.181342 -0.85738 0.524762" quat="0.611393 -0.0831321 0.490602 -0.615303" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0573595 0.025532 0.001" pos="-0.226262 -0.822005 0.561726" quat="0.682194 0.0714172 0.084528 -0.722748" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0626952 0.0274295 0.001" pos="0.319445 -0.568111 0.596933" quat="0.809999 0.357732 -0.463611 0.0315124" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0700554 0.0246413 0.001" pos="-0.318462 -0.435283 0.614815" quat="0.136128 0.305968 0.0749532 -0.939274" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0828634 0.0352407 0.001" pos="-0.304438 -0.429451 0.640555" quat="0.229632 -0.104082 0.296771 0.921066" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0972397 0.0327484 0.001" pos="-0.141879 -0.777799 0.703329" quat="0.826785 0.24289 -0.194262 -0.468715" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.117749 0.05 0.001" pos="-0.0939048 -0.336976 0.664971" quat="0.152011 0.137534 0.0570968 0.977096" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0628739 0.0223225 0.001" pos="0.0927538 -0.560044 0.753195" quat="0.0386062 0.327816 0.116674 0.936714" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.115104 0.0425954 0.001" pos="0.0178961 -0.527622 0.737472" quat="0.257988 0.235144 0.152482 0.924607" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.122206 0.0499118 0.001" pos="-0.0696163 -0.279967 0.686937" quat="-0.279533 -0.474517 0.431461 -0.714518" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.113655 0.0459731 0.001" pos="-0.284698 -0.618744 0.758644" quat="0.169156 0.340239 0.209141 0.901046" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0833845 0.0329375 0.001" pos="0.123 -0.254671 0.617685" quat="0.585753 0.0567665 0.061725 0.80614" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0900116 0.0329944 0.001" pos="-0.21941 -0.844739 0.546936" quat="0.190834 -0.130476 0.122193 -0.965208" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0751315 0.0280386 0.001" pos="-0.17155 -0.833638 0.558902" quat="0.337406 0.443237 -0.285787 -0.779759" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.046502 0.0155257 0.001" pos="0.0224359 -0.334078 0.641013" quat="0.848523 -0.164494 -0.370749 0.339845" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0660889 0.0249195 0.001" pos="0.366369 -0.487804 0.555289" quat="0.876546 0.189765 -0.0100149 0.442218" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0471872 0.017571 0.001" pos="0.0797006 -0.35549 0.599418" quat="0.965116 -0.0677344 -0.0746331 0.241645" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0529173 0.0219541 0.001" pos="0.150782 -0.305932 0.56634" quat="0.775115 0.0489043 0.344878 0.527129" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0669357 0.0266763 0.001" pos="0.134962 -0.302454 0.551079" quat="0.802612 -0.191383 0.175143 0.537132" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0463552 0.019765 0.001" pos="-0.0405015 -0.486657 0.745983" quat="0.77217 -0.212182 -0.308503 -0.513379" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0865483 0.0356653 0.001" pos="-0.189349 -0.849584 0.599278" quat="0.297041 -0.131175 -0.383374 -0.86463" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.102155 0.0348157 0.001" pos="-0.199802 -0.461986 0.740485" quat="0.533435 0.0602525 -0.32359 0.77917" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0522802 0.0209409 0.001" pos="-0.225265 -0.614994 0.694758" quat="0.213971 0.0404176 -0.256726 0.941634" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.122007 0.0391514 0.001" pos="-0.101032 -0.832179 0.402711" quat="0.741596 -0.119511 0.642783 -0.150275" material="leaf"/>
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
    <body name="avocado" pos="-0.0103402 -0.334447 0.515721" quat="0.994239 -0.0839584 0.0666353 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215331 0.0215331 0.0217668" pos="0 0 -0.00545122" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159946 0.0159946 0.0200493" pos="0 0 0.00716873" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.025218 0.00210022 -0.000521867 0.0551797" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00210022 -0.000521867 0.0551797 0.00840087 -0.00208747 0.0851414" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00840087 -0.00208747 0.0851414 0.018902 -0.00469681 0.115103" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0551428 0.00707463 0.531164" xyaxes="-0.98278 -0.18478 0 0.00648679 -0.0345009 0.999384" fovy="69.4"/>
  </worldbody>
</mujoco>
