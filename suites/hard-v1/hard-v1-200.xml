<mujoco model="hard-v1-200">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.262909" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.262909 0.0701958 -0.538834 0.425535" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0701958 -0.538834 0.425535 0.0982553 -0.459208 0.535887" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0982553 -0.459208 0.535887 0.151826 -0.401171 0.571377" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0982553 -0.459208 0.535887 0.156311 -0.431363 0.592231" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0982553 -0.459208 0.535887 0.0931767 -0.384181 0.572136" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0701958 -0.538834 0.425535 0.157281 -0.568242 0.509595" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.157281 -0.568242 0.509595 0.24936 -0.584462 0.540542" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.157281 -0.568242 0.509595 0.195427 -0.568827 0.581781" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.157281 -0.568242 0.509595 0.216406 -0.527635 0.57235" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0701958 -0.538834 0.425535 0.15963 -0.554795 0.503018" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.15963 -0.554795 0.503018 0.214627 -0.583016 0.57364" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.15963 -0.554795 0.503018 0.237834 -0.553377 0.526787" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.262909 0.00910502 -0.481172 0.459697" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.00910502 -0.481172 0.459697 -0.0463972 -0.469187 0.603704" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0463972 -0.469187 0.603704 -0.0880631 -0.421064 0.675444" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0463972 -0.469187 0.603704 -0.107517 -0.437924 0.676299" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00910502 -0.481172 0.459697 -0.0107396 -0.396822 0.557611" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0107396 -0.396822 0.557611 -0.047226 -0.369693 0.627327" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0107396 -0.396822 0.557611 -0.0518056 -0.337539 0.607479" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.00910502 -0.481172 0.459697 -0.0358413 -0.419349 0.562315" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0358413 -0.419349 0.562315 -0.0277967 -0.361592 0.642158" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0358413 -0.419349 0.562315 -0.0653375 -0.343494 0.603885" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.262909 -0.112141 -0.516992 0.449052" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.112141 -0.516992 0.449052 -0.147773 -0.42412 0.565949" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.147773 -0.42412 0.565949 -0.153359 -0.34253 0.619063" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.147773 -0.42412 0.565949 -0.18156 -0.346047 0.612631" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.147773 -0.42412 0.565949 -0.140558 -0.366352 0.652652" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.112141 -0.516992 0.449052 -0.234322 -0.56531 0.552974" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.234322 -0.56531 0.552974 -0.288556 -0.564543 0.640416" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.234322 -0.56531 0.552974 -0.325507 -0.533635 0.63943" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.234322 -0.56531 0.552974 -0.304404 -0.539659 0.635834" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.112141 -0.516992 0.449052 -0.204932 -0.448857 0.525691" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.204932 -0.448857 0.525691 -0.261012 -0.437771 0.606392" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.204932 -0.448857 0.525691 -0.27897 -0.387789 0.530016" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.262909 -0.0301606 -0.651935 0.495262" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0301606 -0.651935 0.495262 -0.0133348 -0.703763 0.68177" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0133348 -0.703763 0.68177 -0.040882 -0.798165 0.799201" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0133348 -0.703763 0.68177 -0.0585742 -0.744352 0.793013" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0301606 -0.651935 0.495262 -0.00614961 -0.655087 0.703725" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.00614961 -0.655087 0.703725 0.0596054 -0.67987 0.81582" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.00614961 -0.655087 0.703725 -0.0328889 -0.680811 0.834846" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0301606 -0.651935 0.495262 -0.0225489 -0.717697 0.682972" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0225489 -0.717697 0.682972 -0.0152321 -0.813325 0.800733" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0225489 -0.717697 0.682972 -0.0318156 -0.68364 0.828868" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.262909 0.0939682 -0.679194 0.469099" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0939682 -0.679194 0.469099 0.152751 -0.725602 0.627214" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.152751 -0.725602 0.627214 0.160892 -0.736347 0.7538" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.152751 -0.725602 0.627214 0.23968 -0.754735 0.723461" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.152751 -0.725602 0.627214 0.23452 -0.747517 0.690338" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00848528" fromto="0.0939682 -0.679194 0.469099 0.184874 -0.737788 0.664489" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="0.184874 -0.737788 0.664489 0.290682 -0.781291 0.751353" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="0.184874 -0.737788 0.664489 0.307763 -0.805779 0.762306" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="-0.047226 -0.369693 0.627327 -0.0443225 -0.352157 0.622408" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0808138 0.0346492 0.001" pos="0.1428 -0.659005 0.780046" quat="0.905235 -0.399311 0.064552 0.130129" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.075308 0.0303428 0.001" pos="-0.100058 -0.37311 0.694165" quat="0.134926 -0.287113 -0.228424 -0.920426" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0429441 0.0177859 0.001" pos="-0.0466055 -0.407813 0.664816" quat="0.541027 -0.259247 -0.453045 -0.659417" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0962607 0.0401427 0.001" pos="0.134442 -0.326971 0.598047" quat="0.625414 0.241904 0.163682 0.723566" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0909792 0.0293075 0.001" pos="-0.187531 -0.446871 0.664053" quat="0.0944606 0.032719 -0.14958 -0.983683" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0456279 0.0189327 0.001" pos="0.181663 -0.481965 0.593968" quat="0.905519 0.017302 -0.142613 -0.399246" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0611839 0.0202217 0.001" pos="-0.205578 -0.393118 0.635069" quat="-0.0382246 0.362342 0.169133 0.915774" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113751 0.0453548 0.001" pos="-0.349588 -0.48205 0.518507" quat="0.215949 -0.347276 -0.275102 0.870106" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0723731 0.0278368 0.001" pos="-0.319463 -0.506126 0.575258" quat="0.352127 -0.119106 -0.100113 0.922929" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0748649 0.0282174 0.001" pos="0.301837 -0.690733 0.672459" quat="0.922491 0.153482 0.160382 0.315803" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0836585 0.0324435 0.001" pos="-0.259322 -0.475974 0.691001" quat="0.802868 0.232241 -0.251089 0.488285" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0469255 0.0189018 0.001" pos="-0.29935 -0.411593 0.483256" quat="0.0355117 0.404674 -0.0474927 -0.912536" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0543684 0.0170886 0.001" pos="-0.290047 -0.414315 0.472575" quat="0.143821 0.425725 0.262209 -0.854002" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0901331 0.0360818 0.001" pos="0.0425723 -0.602186 0.820438" quat="0.884439 0.0929365 -0.260097 0.376137" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.07637 0.027178 0.001" pos="-0.219053 -0.383107 0.687452" quat="0.106618 -0.25503 -0.21862 -0.935841" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124125 0.0471169 0.001" pos="-0.0979355 -0.873861 0.702644" quat="0.507209 0.0544973 0.305954 -0.803841" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.097469 0.040381 0.001" pos="-0.188352 -0.400134 0.633919" quat="0.128467 -0.149308 0.097431 0.975556" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0431967 0.0168402 0.001" pos="-0.0569892 -0.430019 0.604345" quat="0.404611 -0.232868 0.0599043 -0.882312" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.047651 0.015191 0.001" pos="-0.193525 -0.335462 0.65123" quat="0.276597 0.0614799 0.121824 0.951248" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0500144 0.0157168 0.001" pos="0.100258 -0.427344 0.617843" quat="0.341443 0.45193 -0.256089 0.783322" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.042992 0.015759 0.001" pos="0.248283 -0.596738 0.553684" quat="0.829809 -0.117618 -0.252033 -0.4838" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0512673 0.0168294 0.001" pos="0.0384369 -0.803388 0.741452" quat="0.939284 -0.218279 0.10503 -0.243038" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112047 0.039808 0.001" pos="0.064036 -0.632057 0.900949" quat="0.931952 0.113655 -0.250318 0.236408" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0585147 0.0222016 0.001" pos="-0.0564911 -0.299643 0.612007" quat="0.645735 -0.0650401 0.0381403 0.75983" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0687884 0.022378 0.001" pos="0.27906 -0.841936 0.828245" quat="0.502943 -0.329609 -0.370437 -0.707943" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0668786 0.0256033 0.001" pos="0.292883 -0.623097 0.482947" quat="0.805393 0.342233 0.264464 -0.405311" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0855061 0.0294915 0.001" pos="0.25879 -0.79013 0.833347" quat="0.183007 -0.633312 -0.178331 -0.730495" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0453996 0.0155214 0.001" pos="0.00674814 -0.727723 0.833165" quat="0.872166 0.214543 -0.336656 -0.282774" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0400823 0.016516 0.001" pos="-0.142384 -0.429112 0.671137" quat="0.0616875 0.0557458 -0.240213 -0.967153" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.066603 0.020773 0.001" pos="-0.292186 -0.35457 0.5901" quat="0.542465 0.172776 -0.475197 0.67087" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.091633 0.0390622 0.001" pos="-0.249589 -0.337469 0.595383" quat="0.190805 -0.0317411 -0.145903 0.970205" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0852508 0.0261136 0.001" pos="-0.0087355 -0.270171 0.6057" quat="0.712971 -0.294517 -0.00780868 0.636295" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0596134 0.0206247 0.001" pos="-0.37048 -0.541228 0.603009" quat="-0.0915528 0.187008 -0.453388 -0.866652" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0685806 0.0244142 0.001" pos="-0.292129 -0.6443 0.634676" quat="0.624961 0.00605139 -0.179465 -0.759723" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0605506 0.0266062 0.001" pos="0.0413713 -0.772094 0.815567" quat="0.938947 0.0727358 -0.30441 0.14291" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.068252 0.0265587 0.001" pos="0.0289756 -0.751516 0.838762" quat="0.582173 0.0154885 -0.324221 -0.745464" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11674 0.05 0.001" pos="-0.190766 -0.345099 0.644141" quat="-0.0614728 -0.14204 0.428222 -0.890321" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0648526 0.0209184 0.001" pos="-0.0844907 -0.361945 0.669445" quat="-0.146839 -0.560894 0.210706 -0.787044" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.113215 0.0383631 0.001" pos="0.214754 -0.870178 0.773367" quat="0.617215 -0.147778 -0.133054 -0.761251" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.118944 0.0392341 0.001" pos="-0.366901 -0.463204 0.524601" quat="0.16391 0.0187897 -0.0411592 -0.985437" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113207 0.0455303 0.001" pos="0.330786 -0.507279 0.481709" quat="0.894547 -0.180005 0.176573 0.369061" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.083569 0.0320802 0.001" pos="0.198453 -0.367831 0.535288" quat="0.832421 0.278671 0.378863 0.293054" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0959194 0.034999 0.001" pos="-0.0907215 -0.487393 0.774145" quat="0.657852 -0.378074 -0.357557 -0.544466" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110118 0.0486136 0.001" pos="0.244006 -0.415081 0.526825" quat="0.443223 -0.647347 -0.3498 0.511992" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0829669 0.0355063 0.001" pos="0.269289 -0.674613 0.564025" quat="0.730118 -0.311513 0.0800062 -0.602898" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0811304 0.0278462 0.001" pos="0.0655349 -0.590426 0.833184" quat="0.658737 0.415135 0.0612387 0.624483" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.115128 0.0453999 0.001" pos="0.206149 -0.886847 0.716429" quat="0.62108 -0.210318 0.125303 -0.74453" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0927881 0.039439 0.001" pos="-0.370719 -0.458492 0.583603" quat="0.457038 -0.146682 0.165933 0.861433" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0567922 0.0194488 0.001" pos="0.116216 -0.334077 0.526171" quat="0.811984 -0.0338029 0.375714 0.445398" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0451267 0.0156395 0.001" pos="0.227823 -0.719743 0.767428" quat="0.509799 0.428892 -0.206495 0.7166" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114907 0.0361589 0.001" pos="0.330755 -0.696426 0.62651" quat="0.954662 0.0350826 0.230026 0.18568" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0959427 0.0410925 0.001" pos="-0.166735 -0.378722 0.700367" quat="0.371553 0.59466 -0.345371 0.623737" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0853098 0.0271462 0.001" pos="-0.181332 -0.275938 0.552968" quat="0.541668 -0.254047 0.197991 0.776438" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0407318 0.015 0.001" pos="-0.291734 -0.391484 0.480417" quat="0.0580157 -0.514119 -0.0279881 0.855297" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115494 0.0380098 0.001" pos="0.308504 -0.730164 0.591336" quat="0.948852 -0.11703 0.285147 0.0683721" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0518863 0.0228785 0.001" pos="0.123622 -0.406728 0.614477" quat="0.826748 0.161983 -0.495321 0.211913" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0679715 0.0264432 0.001" pos="0.299405 -0.736091 0.818032" quat="0.536847 0.533305 -0.146136 0.637202" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0527249 0.0221104 0.001" pos="-0.174756 -0.313522 0.565462" quat="0.511153 -0.265408 0.166802 0.800286" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0942422 0.0320432 0.001" pos="-0.111943 -0.836395 0.768243" quat="0.50484 -0.0294694 0.272356 -0.81859" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.120332 0.0495736 0.001" pos="-0.0735897 -0.312459 0.714012" quat="0.734705 -0.292498 -0.380521 0.479434" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.11373 0.048649 0.001" pos="0.420485 -0.757716 0.724909" quat="0.967977 0.0781845 0.160022 0.176923" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0776545 0.0244579 0.001" pos="0.25376 -0.668962 0.682201" quat="0.90425 0.0507078 -0.0291286 0.422981" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0764441 0.0331292 0.001" pos="0.0590465 -0.809978 0.730115" quat="0.936848 0.222247 -0.0115092 -0.269796" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111927 0.0493402 0.001" pos="-0.304861 -0.321623 0.593012" quat="0.551247 0.0692621 0.14983 0.817851" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0875635 0.0299713 0.001" pos="0.184276 -0.475478 0.622779" quat="0.649954 -0.152315 -0.447039 0.595412" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0497189 0.0222851 0.001" pos="0.225562 -0.514006 0.575063" quat="0.837627 -0.254343 -0.152953 0.45858" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.107119 0.0338829 0.001" pos="0.261583 -0.898016 0.814503" quat="0.600847 -0.0594729 -0.356141 -0.713168" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0573174 0.0173804 0.001" pos="-0.35161 -0.468733 0.621096" quat="0.561958 0.0610332 0.308653 0.764992" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118106 0.0433455 0.001" pos="0.273231 -0.918371 0.824338" quat="0.541655 -0.277299 -0.024125 -0.793179" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.07843 0.0291487 0.001" pos="-0.137583 -0.382295 0.566737" quat="0.0730784 -0.0384261 0.147097 0.98567" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108664 0.0390762 0.001" pos="0.284491 -0.596172 0.428962" quat="0.894094 0.0208262 0.399909 -0.200586" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.112608 0.0413166 0.001" pos="-0.0332926 -0.258822 0.521383" quat="0.758052 -0.160799 0.257397 0.577275" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0601987 0.0238142 0.001" pos="-0.286678 -0.553257 0.690941" quat="0.749843 -0.224233 -0.559052 -0.273706" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0569403 0.019158 0.001" pos="0.0824783 -0.615177 0.803133" quat="0.877129 -0.0407485 -0.138508 0.458039" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0824502 0.0250019 0.001" pos="-0.303498 -0.578644 0.715338" quat="0.706626 -0.217496 -0.502007 -0.448736" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0936746 0.030358 0.001" pos="0.0332836 -0.597312 0.839804" quat="0.892843 -0.0484382 -0.0802545 0.440506" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0704811 0.0271769 0.001" pos="0.0794624 -0.346884 0.501582" quat="0.527965 -0.364036 0.147395 0.752997" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0422328 0.0163267 0.001" pos="0.0597973 -0.624259 0.751928" quat="0.919569 0.0730733 -0.00982372 0.38595" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.119686 0.0482461 0.001" pos="0.170762 -0.693627 0.804571" quat="0.19933 0.58177 0.0429423 0.78738" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0476178 0.0207943 0.001" pos="0.186809 -0.786404 0.727377" quat="0.584036 -0.111842 -0.52216 -0.611345" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0878579 0.0277739 0.001" pos="-0.316832 -0.476486 0.541077" quat="0.339455 -0.355999 -0.29074 0.820674" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0855433 0.0277817 0.001" pos="-0.0611867 -0.850679 0.715222" quat="0.585242 0.0873727 0.242769 -0.768714" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0930232 0.0376908 0.001" pos="0.0738649 -0.376698 0.637981" quat="0.991336 0.0423888 -0.119031 0.0358779" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0756314 0.0289894 0.001" pos="-0.122869 -0.371629 0.648576" quat="0.219663 -0.220013 -0.155436 -0.937647" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.085159 0.0283972 0.001" pos="0.219151 -0.372248 0.541355" quat="0.882201 -0.188211 0.207095 0.378695" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0557326 0.0222691 0.001" pos="-0.139868 -0.383498 0.645309" quat="0.286328 -0.227618 0.00410668 0.930693" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0938924 0.0412545 0.001" pos="-0.0616695 -0.246168 0.54907" quat="0.67348 0.0336455 0.428278 0.601556" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0405754 0.016076 0.001" pos="-0.0934045 -0.754542 0.745398" quat="0.0956933 0.223618 -0.592938 -0.767634" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.112816 0.0484804 0.001" pos="0.0883637 -0.729767 0.797257" quat="0.9647 0.140092 -0.207675 -0.081239" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0656342 0.0223392 0.001" pos="-0.215058 -0.342271 0.671931" quat="0.10756 0.162687 0.300628 0.933588" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0678185 0.022247 0.001" pos="0.231042 -0.465358 0.525403" quat="0.726941 -0.364491 -0.00837188 0.581922" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0846043 0.0336207 0.001" pos="0.179828 -0.342334 0.597854" quat="0.966879 -0.0111125 -0.136 0.215698" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0846248 0.0368336 0.001" pos="0.340931 -0.851411 0.702288" quat="0.810197 0.317137 0.111079 -0.480277" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0645833 0.0285972 0.001" pos="-0.143195 -0.470773 0.688972" quat="0.317403 -0.0662076 -0.347284 -0.879924" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0910001 0.0401866 0.001" pos="-0.103922 -0.317089 0.514864" quat="0.416951 -0.287946 0.22545 0.832113" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120096 0.0381346 0.001" pos="-0.0665589 -0.55187 0.820117" quat="0.568185 0.0571807 -0.250707 0.781692" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.122616 0.0411899 0.001" pos="-0.244654 -0.556465 0.754939" quat="0.785191 0.283899 -0.535888 0.125301" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0852587 0.0364379 0.001" pos="0.0176904 -0.753534 0.857443" quat="0.897504 0.273544 -0.341812 0.0531539" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.097271 0.0334694 0.001" pos="0.0349564 -0.351572 0.696828" quat="0.832416 -0.390885 -0.387097 -0.0667" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103357 0.0363032 0.001" pos="-0.303497 -0.406845 0.613947" quat="0.0159142 0.419566 0.207298 0.883594" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.122031 0.0400055 0.001" pos="-0.0928449 -0.269665 0.561173" quat="0.875902 -0.0297236 0.110727 0.468671" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105337 0.0448525 0.001" pos="0.0271451 -0.787871 0.779937" quat="0.650441 -0.258729 0.177097 -0.691826" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0864273 0.0279353 0.001" pos="0.351547 -0.828808 0.68886" quat="0.902824 -0.121607 0.344624 -0.226617" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0421694 0.0183958 0.001" pos="0.172083 -0.428102 0.607763" quat="0.858068 -0.228283 -0.393241 -0.238681" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.10892 0.033195 0.001" pos="-0.11947 -0.405229 0.700035" quat="0.140353 -0.346625 -0.0682659 -0.924928" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0447911 0.018139 0.001" pos="0.172199 -0.519101 0.602395" quat="0.276167 0.456321 -0.118436 0.837541" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.106794 0.0388854 0.001" pos="0.268167 -0.753187 0.570412" quat="0.94418 -0.0315176 0.316362 -0.0862887" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0425996 0.0186301 0.001" pos="-0.0708598 -0.370748 0.64181" quat="0.366595 -0.341049 -0.357326 -0.788424" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119828 0.0493023 0.001" pos="-0.119584 -0.40911 0.719232" quat="0.235513 -0.332292 -0.231384 -0.883503" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.102604 0.0379467 0.001" pos="-0.364753 -0.497833 0.547616" quat="0.159749 -0.293458 -0.280494 0.899825" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.111299 0.0462587 0.001" pos="0.0996386 -0.858158 0.791788" quat="0.757349 -0.619001 0.134368 -0.158763" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0885322 0.0301003 0.001" pos="0.287791 -0.832868 0.656426" quat="0.806786 -0.319397 0.408684 -0.282948" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0459755 0.0169421 0.001" pos="-0.110002 -0.316726 0.591252" quat="0.652082 0.65009 0.367585 0.13059" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0825842 0.034422 0.001" pos="-0.340944 -0.482248 0.578224" quat="0.227248 0.120058 -0.0296495 -0.965953" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0834394 0.037364 0.001" pos="-0.363289 -0.404556 0.573946" quat="0.0312588 -0.241348 0.186908 -0.951756" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.108865 0.0462025 0.001" pos="0.283028 -0.585455 0.656651" quat="0.775186 0.23321 -0.564793 0.160341" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.08284 0.0322502 0.001" pos="0.101816 -0.325782 0.565673" quat="0.563001 -0.0382921 -0.0911159 0.820525" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0734202 0.0220517 0.001" pos="0.164705 -0.346263 0.507229" quat="0.773571 0.112232 0.49186 0.383491" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0863441 0.0348927 0.001" pos="0.364104 -0.712486 0.751686" quat="0.719028 -0.594061 -0.236225 0.272558" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0763121 0.0325601 0.001" pos="0.327046 -0.743342 0.67561" quat="0.966241 0.0208166 0.232002 0.110092" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0861889 0.0383255 0.001" pos="0.280336 -0.511279 0.501168" quat="0.84389 -0.438348 0.172059 0.257092" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0828467 0.0327694 0.001" pos="0.168306 -0.354879 0.540061" quat="0.754338 -0.31395 -0.0231118 0.576086" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0458167 0.0185386 0.001" pos="0.109593 -0.684318 0.784983" quat="0.985029 -0.0664557 0.150552 -0.051346" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.121483 0.049085 0.001" pos="-0.0103582 -0.337824 0.653854" quat="0.989467 0.0359843 -0.0403705 0.134277" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.110715 0.0414615 0.001" pos="-0.208211 -0.452468 0.670936" quat="0.10204 0.0542448 -0.444704 -0.888191" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0920092 0.0360017 0.001" pos="0.287607 -0.561325 0.637767" quat="0.823446 -0.025469 -0.555218 0.114113" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0551272 0.0189858 0.001" pos="0.329142 -0.728245 0.776349" quat="0.807559 -0.349378 -0.356565 0.314077" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0461923 0.015 0.001" pos="-0.19413 -0.327319 0.58043" quat="0.267672 -0.288317 -0.213426 0.894245" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0648544 0.0225253 0.001" pos="0.258713 -0.686823 0.736247" quat="0.803819 0.0731934 -0.31197 0.50119" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.103945 0.0444706 0.001" pos="-0.277625 -0.544357 0.656505" quat="0.636682 -0.157481 -0.147766 -0.740271" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.11365 0.043116 0.001" pos="0.252336 -0.634773 0.649857" quat="0.802109 0.43685 0.16575 0.371901" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0870776 0.0384068 0.001" pos="0.24034 -0.677305 0.759317" quat="0.933807 -0.152393 -0.174472 0.272654" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.113266 0.046917 0.001" pos="-0.0573737 -0.860683 0.749981" quat="0.676676 -0.00593049 0.0844049 -0.731403" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0795957 0.0348323 0.001" pos="0.211356 -0.442287 0.519673" quat="0.967518 -0.0438923 0.247757 0.0244681" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0544864 0.0170297 0.001" pos="0.369288 -0.791331 0.733423" quat="0.912588 -0.331508 0.164632 0.173729" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.109614 0.0400426 0.001" pos="0.0565585 -0.793992 0.768835" quat="0.820789 -0.410661 -0.0426648 -0.39477" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0588854 0.0228179 0.001" pos="-0.147752 -0.408239 0.71309" quat="0.450809 -0.49808 -0.095714 -0.734525" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.121643 0.05 0.001" pos="-0.0467316 -0.296446 0.591533" quat="0.916769 0.115353 0.151205 0.351233" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.113522 0.0405456 0.001" pos="0.274797 -0.843516 0.618151" quat="0.775873 0.364747 0.114174 -0.501941" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0849837 0.0306973 0.001" pos="0.0153063 -0.724825 0.829147" quat="0.804768 -0.14847 -0.548029 0.173119" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0456114 0.0186854 0.001" pos="-0.0420775 -0.347267 0.65082" quat="0.599996 0.524343 -0.346479 0.494996" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0553016 0.0223499 0.001" pos="-0.260517 -0.515787 0.680956" quat="0.794609 0.23718 -0.235424 0.506871" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0995651 0.0369991 0.001" pos="0.213608 -0.569222 0.679063" quat="0.685591 -0.133225 -0.605028 -0.382305" material="leaf"/>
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
    <body name="avocado" pos="-0.019425 -0.365275 0.543354" quat="0.997901 0.00724117 -0.0643534 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181555 0.0181555 0.0199579" pos="0 0 -0.0049146" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0135484 0.0135484 0.0184095" pos="0 0 0.00646304" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0228725 -0.00161667 0.00158686 0.0423815" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00161667 0.00158686 0.0423815 -0.00646667 0.00634743 0.0618905" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00646667 0.00634743 0.0618905 -0.01455 0.0142817 0.0813995" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0246443 -0.0618309 0.500453" xyaxes="-0.989618 0.143723 0 0.0199146 0.137124 0.990354" fovy="69.4"/>
  </worldbody>
</mujoco>
