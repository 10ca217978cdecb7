<mujoco model="hard-v2-172">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.331053" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.331053 -0.0239985 -0.39393 0.611644" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0239985 -0.39393 0.611644 -0.00528464 -0.295229 0.686064" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="-0.0239985 -0.39393 0.611644 0.0378285 -0.361384 0.783906" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0378285 -0.361384 0.783906 0.0324937 -0.353964 0.826981" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0378285 -0.361384 0.783906 0.0589791 -0.345233 0.810436" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0378285 -0.361384 0.783906 0.0421796 -0.36111 0.837401" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.0239985 -0.39393 0.611644 -0.134255 -0.344158 0.777303" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.331053 -0.0775072 -0.521508 0.589724" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0775072 -0.521508 0.589724 -0.153077 -0.424101 0.770334" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.153077 -0.424101 0.770334 -0.210644 -0.386096 0.824983" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.153077 -0.424101 0.770334 -0.215451 -0.414307 0.857867" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.153077 -0.424101 0.770334 -0.153462 -0.365903 0.818219" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0775072 -0.521508 0.589724 -0.176324 -0.443464 0.75091" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.176324 -0.443464 0.75091 -0.270894 -0.392658 0.801514" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.176324 -0.443464 0.75091 -0.19359 -0.440408 0.891395" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.331053 -0.0429497 -0.602805 0.459311" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0429497 -0.602805 0.459311 -0.114078 -0.591475 0.534872" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.114078 -0.591475 0.534872 -0.177689 -0.582278 0.56262" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.114078 -0.591475 0.534872 -0.165788 -0.556256 0.576693" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0429497 -0.602805 0.459311 -0.0596287 -0.705169 0.532648" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0596287 -0.705169 0.532648 -0.0492533 -0.782845 0.595486" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0596287 -0.705169 0.532648 -0.0368105 -0.783193 0.564657" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0596287 -0.705169 0.532648 -0.0394612 -0.759304 0.587954" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0429497 -0.602805 0.459311 -0.12704 -0.704484 0.454221" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.12704 -0.704484 0.454221 -0.17476 -0.767875 0.48983" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.12704 -0.704484 0.454221 -0.220369 -0.74034 0.468702" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.12704 -0.704484 0.454221 -0.161545 -0.765529 0.414176" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.331053 0.116317 -0.580219 0.5016" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.116317 -0.580219 0.5016 0.238554 -0.554055 0.593801" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.238554 -0.554055 0.593801 0.294134 -0.482977 0.667792" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.238554 -0.554055 0.593801 0.289836 -0.55634 0.703529" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.116317 -0.580219 0.5016 0.191029 -0.565768 0.628567" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.191029 -0.565768 0.628567 0.27894 -0.560536 0.693239" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.191029 -0.565768 0.628567 0.199444 -0.541746 0.726091" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.116317 -0.580219 0.5016 0.163883 -0.56821 0.648474" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.163883 -0.56821 0.648474 0.175781 -0.566981 0.76875" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.163883 -0.56821 0.648474 0.240261 -0.547353 0.717818" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.163883 -0.56821 0.648474 0.235683 -0.596141 0.722389" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.331053 0.077331 -0.480658 0.606942" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.077331 -0.480658 0.606942 0.197902 -0.427166 0.732242" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.197902 -0.427166 0.732242 0.263108 -0.365562 0.773854" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.197902 -0.427166 0.732242 0.232 -0.407092 0.851179" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.197902 -0.427166 0.732242 0.299758 -0.389502 0.779678" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.077331 -0.480658 0.606942 0.0212889 -0.450791 0.784404" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.0212889 -0.450791 0.784404 0.0368981 -0.434375 0.91482" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.0212889 -0.450791 0.784404 0.0235738 -0.474704 0.905884" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0067547 -0.377742 0.697329 0.0317615 -0.340412 0.681301" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0803186 0.0268515 0.001" pos="0.154644 -0.464697 0.698369" quat="0.525284 -0.0665632 -0.16728 0.831663" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0836662 0.0283781 0.001" pos="0.102281 -0.522796 0.870789" quat="0.873335 0.374917 -0.175698 -0.256619" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0639606 0.0263358 0.001" pos="-0.00291112 -0.548934 0.9107" quat="0.576299 -0.0130221 -0.0344673 -0.816408" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0970369 0.0436547 0.001" pos="0.0291272 -0.816132 0.526288" quat="0.908615 -0.0335262 0.252887 -0.330671" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0899995 0.0311859 0.001" pos="0.286975 -0.485779 0.725256" quat="0.949777 0.129542 0.0180421 0.284285" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0851886 0.0363004 0.001" pos="-0.224557 -0.384952 0.76299" quat="0.201071 0.0905907 -0.0876921 -0.971429" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0750163 0.032073 0.001" pos="0.240512 -0.637579 0.703068" quat="0.672514 -0.362654 -0.059947 -0.64235" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113967 0.0365772 0.001" pos="-0.291096 -0.735871 0.535372" quat="0.109961 0.192035 0.0900895 0.971038" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0503846 0.015129 0.001" pos="-0.0191216 -0.374392 0.847161" quat="0.0877439 -0.175387 0.0878992 -0.976634" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.094396 0.03483 0.001" pos="-0.141912 -0.346139 0.852315" quat="0.691467 0.467923 0.155335 0.528008" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0872831 0.0336811 0.001" pos="-0.172078 -0.28077 0.708775" quat="0.419834 0.132718 0.580563 0.684888" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0993444 0.0325379 0.001" pos="-0.134787 -0.232116 0.773058" quat="0.687483 -0.0653693 -0.0866586 0.718042" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.103974 0.0348416 0.001" pos="0.107727 -0.469357 0.741731" quat="0.32538 0.101723 0.0322604 0.939542" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0792117 0.0309595 0.001" pos="-0.088143 -0.283692 0.709722" quat="0.22158 0.180747 -0.185923 0.940035" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10142 0.0407083 0.001" pos="-0.11954 -0.472366 0.635305" quat="0.816607 0.0326997 -0.319468 0.479608" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10698 0.0426329 0.001" pos="-0.296236 -0.503699 0.847401" quat="0.37594 0.13493 -0.238393 -0.88523" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.112023 0.0410865 0.001" pos="-0.00837176 -0.249753 0.867004" quat="0.542868 0.0894223 -0.116655 0.826855" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0878931 0.0272947 0.001" pos="0.19553 -0.495989 0.785049" quat="0.272187 0.533984 0.101876 0.793975" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0714762 0.0320319 0.001" pos="0.3571 -0.455539 0.619042" quat="0.941349 -0.0611967 0.248637 0.219766" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.123755 0.039746 0.001" pos="0.423937 -0.580194 0.677058" quat="0.985456 -0.110039 0.105221 -0.0754768" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0527481 0.018986 0.001" pos="-0.23461 -0.492848 0.903932" quat="0.344653 -0.280125 0.387945 -0.807615" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0820068 0.036446 0.001" pos="0.349963 -0.455253 0.744279" quat="0.939989 -0.0622506 0.150215 -0.299969" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0503648 0.0219932 0.001" pos="-0.0067648 -0.399268 0.857918" quat="0.306306 -0.178276 0.0315485 -0.934558" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0912005 0.0359183 0.001" pos="0.0440035 -0.329035 0.926288" quat="0.619603 0.386711 0.296809 0.615184" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0917357 0.0330613 0.001" pos="-0.288149 -0.432644 0.699367" quat="0.116574 0.312657 0.266927 -0.904105" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.077513 0.0266755 0.001" pos="-0.11914 -0.392517 0.906247" quat="0.899359 -0.287276 -0.255332 0.208401" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0673092 0.0269425 0.001" pos="0.142361 -0.485696 0.723611" quat="0.398768 0.0362136 -0.0853826 0.91235" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.050352 0.0171467 0.001" pos="-0.206574 -0.741379 0.404268" quat="-0.0100072 0.209849 -0.104646 -0.972066" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0819617 0.0249168 0.001" pos="-0.198862 -0.279138 0.745683" quat="0.312899 -0.262554 -0.221839 0.885408" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0614461 0.0260367 0.001" pos="0.220294 -0.507372 0.683801" quat="0.390481 0.301644 -0.0877368 0.865354" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0567212 0.0221399 0.001" pos="0.0865684 -0.394668 0.852137" quat="0.775388 -0.326183 -0.186081 -0.507694" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0872437 0.0288363 0.001" pos="0.328334 -0.474856 0.750737" quat="0.929548 -0.0959592 0.0712612 -0.34879" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0447175 0.0184191 0.001" pos="0.259974 -0.341814 0.722038" quat="0.788808 -0.103319 0.357141 0.489446" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0776293 0.0267893 0.001" pos="0.168313 -0.457279 0.888521" quat="0.376171 -0.197808 -0.316124 -0.848194" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0488511 0.01808 0.001" pos="0.233678 -0.487302 0.723977" quat="0.714942 0.0518776 -0.100427 0.689986" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0813061 0.0365321 0.001" pos="0.311467 -0.647782 0.70179" quat="0.830227 -0.122844 -0.0044748 -0.543703" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0826989 0.0358191 0.001" pos="-0.104535 -0.848916 0.555115" quat="0.451273 0.136537 0.123748 -0.873153" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0964412 0.0307929 0.001" pos="-0.128903 -0.275772 0.757889" quat="0.761959 -0.17202 0.220219 0.584236" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0880394 0.0286323 0.001" pos="-0.206684 -0.308955 0.718611" quat="0.0616599 -0.276685 -0.554227 0.782609" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0542737 0.024371 0.001" pos="-0.0171668 -0.394606 0.914099" quat="0.290794 0.204325 0.186368 0.915946" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103574 0.0379735 0.001" pos="-0.0355469 -0.344474 0.941829" quat="0.43322 0.0826904 -0.0924961 0.892708" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.094648 0.0414751 0.001" pos="-0.242502 -0.298993 0.776619" quat="0.688732 0.151253 0.21077 0.677014" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109892 0.0475458 0.001" pos="-0.264998 -0.619749 0.481558" quat="0.257115 0.290436 0.264995 -0.882789" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101921 0.0332282 0.001" pos="0.135799 -0.461494 0.9306" quat="0.967312 -0.211331 -0.138179 0.0235317" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.106268 0.0353565 0.001" pos="0.216398 -0.261226 0.805065" quat="0.556659 0.124015 -0.0692775 0.818506" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.102457 0.0451724 0.001" pos="-0.23972 -0.502234 0.503127" quat="0.348397 -0.252785 0.275111 0.85967" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0865276 0.0308656 0.001" pos="-0.166099 -0.534439 0.900294" quat="0.758834 -0.215397 -0.0245127 -0.614145" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.094015 0.0352249 0.001" pos="0.252443 -0.301874 0.846645" quat="0.777049 -0.0211063 -0.0373729 0.627975" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0970156 0.0366402 0.001" pos="-0.0618584 -0.78485 0.65797" quat="0.588374 -0.286922 -0.552303 -0.516192" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0593595 0.0211928 0.001" pos="-0.0448417 -0.492535 0.869848" quat="0.136861 -0.166176 0.383486 -0.898105" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0896293 0.0355208 0.001" pos="0.246069 -0.320134 0.866554" quat="0.548101 0.34374 -0.401802 0.648061" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.100297 0.0326643 0.001" pos="0.214665 -0.298337 0.832056" quat="0.679244 0.0620354 -0.018575 0.73105" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0776131 0.0283522 0.001" pos="-0.252071 -0.666975 0.46966" quat="0.322052 0.0897615 0.13916 0.932127" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0455298 0.0166942 0.001" pos="0.108002 -0.375501 0.802635" quat="0.804949 0.551144 -0.119212 -0.184627" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108798 0.0475189 0.001" pos="0.3541 -0.427522 0.85103" quat="0.98612 0.143914 -0.0113605 -0.0820181" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0836007 0.0360769 0.001" pos="0.210127 -0.542005 0.809528" quat="0.246548 0.550347 -0.277578 0.747852" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0560085 0.0250066 0.001" pos="-0.206181 -0.724603 0.43677" quat="0.0054564 0.199767 -0.0360681 -0.979164" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0606431 0.0202277 0.001" pos="-0.263067 -0.467604 0.898064" quat="0.187419 -0.0536463 -0.0747004 -0.977965" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0942431 0.034517 0.001" pos="0.291192 -0.533698 0.7536" quat="0.665329 -0.322808 -0.484039 -0.467803" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.117566 0.0394032 0.001" pos="-0.177613 -0.512506 0.929256" quat="0.760993 0.148107 -0.504608 -0.3799" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0779802 0.0265935 0.001" pos="0.294509 -0.490505 0.671401" quat="0.901448 -0.073822 0.220465 0.365153" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.110924 0.0460679 0.001" pos="-0.232176 -0.861731 0.468615" quat="0.64453 0.0822572 -0.10303 -0.753127" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.117764 0.05 0.001" pos="0.248222 -0.418295 0.723513" quat="0.759661 -0.326524 -0.211253 0.521219" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0636252 0.0243022 0.001" pos="-0.165524 -0.788173 0.563221" quat="0.628599 -0.388688 -0.44417 -0.506456" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0444755 0.015 0.001" pos="0.184455 -0.381128 0.872942" quat="0.294058 0.155765 -0.266785 0.904485" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0884868 0.0355227 0.001" pos="0.13486 -0.418845 0.898061" quat="0.965756 -0.237294 -0.0708671 0.0773619" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109662 0.0439773 0.001" pos="-0.228168 -0.293038 0.83406" quat="0.730058 0.168502 -0.108635 0.653316" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.104192 0.0347404 0.001" pos="-0.0322267 -0.863028 0.476271" quat="0.715209 -0.0877744 0.567332 -0.398629" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.107008 0.040951 0.001" pos="0.0207925 -0.21275 0.605064" quat="0.779638 0.0903998 0.430799 0.445427" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0633483 0.0246062 0.001" pos="-0.147732 -0.332962 0.74835" quat="0.616563 -0.393791 0.0161055 0.681557" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0699112 0.0312108 0.001" pos="-0.1154 -0.79819 0.361912" quat="0.836814 0.173772 0.344315 -0.388578" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.102959 0.0414134 0.001" pos="-0.166619 -0.293404 0.88316" quat="0.773086 0.298241 -0.106994 0.549493" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0753919 0.0226372 0.001" pos="0.268432 -0.421036 0.613017" quat="0.651477 -0.174148 0.0705417 0.735034" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0893686 0.032299 0.001" pos="-0.081992 -0.370334 0.894148" quat="0.910655 -0.114463 -0.390343 -0.0723742" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109358 0.04729 0.001" pos="-0.0851839 -0.480167 0.93757" quat="0.961055 -0.110623 -0.171758 -0.186107" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0416239 0.015 0.001" pos="0.017855 -0.26083 0.65012" quat="0.752577 -0.384586 0.100915 0.524916" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.116872 0.0369944 0.001" pos="0.371639 -0.424445 0.806733" quat="0.935657 0.246583 -0.193014 -0.162753" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.103143 0.0438489 0.001" pos="0.235167 -0.269484 0.723881" quat="0.658574 -0.107771 0.139814 0.731517" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.047242 0.0150392 0.001" pos="0.223761 -0.48651 0.717697" quat="0.834267 -0.065923 -0.0318911 0.546476" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0754944 0.0228005 0.001" pos="-0.0429753 -0.730518 0.65599" quat="0.687642 0.29473 -0.54337 0.380831" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.101077 0.0396676 0.001" pos="-0.229337 -0.657356 0.502914" quat="0.291293 0.282464 -0.158935 -0.900057" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0548793 0.0172657 0.001" pos="0.216044 -0.533513 0.693449" quat="0.252875 0.313014 -0.222623 0.887984" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0979148 0.0437262 0.001" pos="0.333716 -0.34134 0.690594" quat="0.787935 -0.373206 0.231288 0.431719" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0533938 0.0166146 0.001" pos="-0.0937475 -0.295501 0.790159" quat="0.841915 0.0266345 -0.251098 0.476885" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0572875 0.0240568 0.001" pos="0.0847706 -0.512067 0.915072" quat="0.960807 0.011687 -0.0694055 -0.268133" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.12426 0.0486644 0.001" pos="-0.169602 -0.84763 0.601349" quat="0.201528 -0.173423 0.513709 -0.815729" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0801986 0.0248602 0.001" pos="0.0220358 -0.379426 0.881994" quat="0.208286 -0.581084 -0.0704671 -0.783576" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0805447 0.0335201 0.001" pos="-0.0293118 -0.846233 0.493254" quat="0.678581 0.280659 0.298516 -0.609628" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.096897 0.0366886 0.001" pos="0.099899 -0.287996 0.723548" quat="0.984862 -0.00696952 -0.170289 0.0316107" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0506293 0.021668 0.001" pos="0.2261 -0.548684 0.713242" quat="-0.10009 0.360863 0.380597 0.845521" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0973353 0.0433051 0.001" pos="-0.209265 -0.672353 0.604619" quat="0.429919 -0.305879 0.0843323 -0.845279" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.102672 0.0387662 0.001" pos="0.0637365 -0.569993 0.792339" quat="0.0348756 -0.17298 -0.127123 -0.976064" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0591004 0.0250483 0.001" pos="0.017929 -0.795719 0.52329" quat="0.94476 0.0793795 0.233487 -0.215895" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118706 0.0447393 0.001" pos="0.106506 -0.232861 0.647461" quat="0.946611 0.148245 0.186513 0.217174" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0520779 0.0220689 0.001" pos="0.202918 -0.650642 0.71744" quat="0.65567 -0.0167561 -0.198982 -0.728164" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.107016 0.0426473 0.001" pos="-0.142709 -0.809731 0.601409" quat="-0.0011943 -0.320702 0.862921 -0.390532" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0448543 0.0156154 0.001" pos="-0.153429 -0.400405 0.910616" quat="0.863133 0.300808 -0.0455702 0.403038" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103083 0.038698 0.001" pos="-0.355531 -0.465124 0.840614" quat="0.342409 -0.156132 -0.0620145 -0.92441" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.09017 0.0284359 0.001" pos="0.355626 -0.491089 0.583617" quat="0.963434 -0.020784 0.223899 0.145712" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0782389 0.0254699 0.001" pos="0.333044 -0.453091 0.592294" quat="0.774786 -0.452642 0.10645 0.428358" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.10968 0.0459555 0.001" pos="-0.0345913 -0.584386 0.914371" quat="0.499498 0.131607 -0.288648 -0.806141" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0521123 0.0159215 0.001" pos="-0.0441495 -0.268243 0.642029" quat="0.448237 -0.211942 0.00735736 0.868395" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.109362 0.0426371 0.001" pos="-0.243654 -0.286809 0.847066" quat="0.744821 0.0931915 -0.200211 0.629661" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113271 0.0444296 0.001" pos="0.07484 -0.769393 0.545763" quat="0.988849 -0.006474 0.0775257 -0.126989" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0525375 0.0166248 0.001" pos="-0.18943 -0.619427 0.611586" quat="0.22027 -0.541592 0.165803 -0.794147" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.106701 0.0445408 0.001" pos="-0.0597108 -0.198974 0.635232" quat="0.519024 0.0837166 0.511949 0.679348" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.110622 0.0397973 0.001" pos="-0.0314131 -0.858807 0.503813" quat="0.739966 -0.19221 0.491154 -0.417461" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0664013 0.0277719 0.001" pos="0.088729 -0.404593 0.848393" quat="0.835247 0.368456 -0.359199 -0.193852" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.079658 0.0330662 0.001" pos="-0.138752 -0.84154 0.453002" quat="0.774647 0.207057 0.0463665 -0.595735" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0822055 0.0320503 0.001" pos="-0.145166 -0.43139 0.673263" quat="0.304715 0.0113685 -0.00946831 -0.952329" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.115147 0.0427616 0.001" pos="0.357334 -0.568181 0.596761" quat="0.830089 -0.461314 0.284942 0.130189" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.121832 0.0450024 0.001" pos="-0.125063 -0.870851 0.520392" quat="0.435401 -0.0364509 0.395989 -0.807645" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.107612 0.0441163 0.001" pos="-0.107377 -0.490509 0.648373" quat="0.816296 0.0385396 -0.408622 0.406452" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0632387 0.025985 0.001" pos="-0.170794 -0.606569 0.624084" quat="0.458049 -0.351782 -0.322687 -0.749876" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.120057 0.05 0.001" pos="0.222824 -0.45677 0.774517" quat="0.0797486 0.497039 0.102334 0.857974" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.108259 0.0333712 0.001" pos="-0.0148407 -0.872968 0.522167" quat="0.731233 0.329083 0.114647 -0.586394" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0415009 0.015 0.001" pos="0.0662483 -0.506032 0.887779" quat="0.900792 -0.264956 0.0432182 -0.341328" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.082375 0.0355916 0.001" pos="-0.261061 -0.508599 0.908113" quat="0.318055 -0.228893 0.344138 -0.85324" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.108996 0.0340097 0.001" pos="0.074714 -0.735734 0.622193" quat="0.983119 0.0398119 -0.15862 0.082046" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0860028 0.0314778 0.001" pos="0.283507 -0.489655 0.878232" quat="0.833303 0.246143 -0.281072 -0.407454" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.108593 0.0424488 0.001" pos="-0.272319 -0.504339 0.80101" quat="0.342766 -0.150648 0.486698 -0.789267" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.102864 0.0328895 0.001" pos="-0.17227 -0.358449 0.932941" quat="0.81392 -0.0179983 -0.565593 0.13159" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.108992 0.0470195 0.001" pos="-0.125893 -0.237823 0.718032" quat="0.622682 -0.116895 -0.0799069 0.769557" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0897456 -0.294254 0.3" quat="0.978342 0 0 -0.206996" material="board"/>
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
    <body name="avocado" pos="0.0202544 -0.334254 0.594364" quat="0.998577 -0.02784 -0.0454806 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188298 0.0188298 0.0237972" pos="0 0 -0.00816479" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0126524 0.0126524 0.0212247" pos="0 0 0.0107373" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0299619 0.00214895 -0.00121702 0.0483263" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00214895 -0.00121702 0.0483263 0.0085958 -0.00486809 0.0666906" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0085958 -0.00486809 0.0666906 0.0193405 -0.0109532 0.0850549" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0586175 0.0313187 0.549897" xyaxes="-0.992785 0.119907 0 0.016151 0.133724 0.990887" fovy="69.4"/>
  </worldbody>
</mujoco>
