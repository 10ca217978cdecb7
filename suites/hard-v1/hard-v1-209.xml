<mujoco model="hard-v1-209">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.284244" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.284244 0.16151 -0.515302 0.522038" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.16151 -0.515302 0.522038 0.302184 -0.406657 0.611151" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.302184 -0.406657 0.611151 0.380224 -0.392113 0.723137" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.302184 -0.406657 0.611151 0.431891 -0.373858 0.663021" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.16151 -0.515302 0.522038 0.240468 -0.608907 0.696063" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.240468 -0.608907 0.696063 0.260511 -0.605366 0.832242" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.240468 -0.608907 0.696063 0.315885 -0.579178 0.833595" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.16151 -0.515302 0.522038 0.216068 -0.580756 0.71405" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.216068 -0.580756 0.71405 0.226191 -0.660497 0.812643" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.216068 -0.580756 0.71405 0.247952 -0.545013 0.867218" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.284244 0.0222525 -0.37488 0.546668" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0222525 -0.37488 0.546668 0.00248955 -0.258456 0.623147" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0222525 -0.37488 0.546668 0.00360482 -0.259962 0.634676" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0222525 -0.37488 0.546668 0.0367134 -0.360738 0.749915" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0367134 -0.360738 0.749915 0.0528429 -0.318631 0.817936" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0367134 -0.360738 0.749915 0.110096 -0.349223 0.861203" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0367134 -0.360738 0.749915 0.0956265 -0.332842 0.837836" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.284244 -0.0564501 -0.55446 0.451903" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.0564501 -0.55446 0.451903 -0.158344 -0.569368 0.504118" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.158344 -0.569368 0.504118 -0.226932 -0.611475 0.537634" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.158344 -0.569368 0.504118 -0.210913 -0.577988 0.568297" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0564501 -0.55446 0.451903 -0.0465189 -0.526683 0.568735" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0465189 -0.526683 0.568735 -0.0707405 -0.515592 0.640709" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0465189 -0.526683 0.568735 -0.0634039 -0.525631 0.647999" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0465189 -0.526683 0.568735 -0.0547862 -0.465241 0.625407" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.284244 0.0286201 -0.652166 0.447851" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0286201 -0.652166 0.447851 0.112264 -0.738904 0.571603" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.112264 -0.738904 0.571603 0.171077 -0.845896 0.632804" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.112264 -0.738904 0.571603 0.146691 -0.822857 0.633243" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.112264 -0.738904 0.571603 0.112948 -0.820203 0.643829" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0286201 -0.652166 0.447851 0.00992837 -0.800731 0.481785" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.00992837 -0.800731 0.481785 -0.0201184 -0.877028 0.558224" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.00992837 -0.800731 0.481785 0.0384514 -0.890856 0.543388" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.0279663 -0.369292 0.626976 0.0193122 -0.335247 0.625223" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0746146 0.0315852 0.001" pos="-0.0753448 -0.911776 0.502298" quat="0.282081 0.273443 -0.116495 -0.912189" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0418383 0.0180808 0.001" pos="-0.0472534 -0.258597 0.660017" quat="-0.0186839 0.228597 0.131361 0.964437" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0960106 0.032193 0.001" pos="0.216861 -0.847913 0.671356" quat="0.94651 0.268604 -0.155856 -0.0876338" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.056432 0.019928 0.001" pos="0.193414 -0.618706 0.84133" quat="0.0764992 -0.210839 0.0735778 -0.971741" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0455488 0.0151277 0.001" pos="0.121425 -0.866522 0.61225" quat="0.473604 0.0353875 -0.00525065 -0.880011" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.121902 0.0464265 0.001" pos="0.375167 -0.460452 0.807684" quat="0.8524 0.0506118 0.114136 0.507766" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0635298 0.0212504 0.001" pos="0.133317 -0.881332 0.601071" quat="0.793293 0.0236849 0.302239 -0.527993" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0806342 0.0312321 0.001" pos="-0.0844671 -0.222152 0.606825" quat="0.205216 -0.0570528 0.147321 0.965882" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.11629 0.0389939 0.001" pos="0.502745 -0.339439 0.561465" quat="0.856885 0.258301 0.445251 0.0279446" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0779504 0.0335652 0.001" pos="0.465971 -0.415297 0.695754" quat="0.942112 0.271428 0.109155 -0.163819" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.107339 0.0446536 0.001" pos="0.0150989 -0.392689 0.910055" quat="0.245127 -0.428255 -0.12605 -0.860594" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.111676 0.0361912 0.001" pos="0.0331634 -0.483683 0.701898" quat="0.949115 0.0071148 -0.282368 0.139279" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0707354 0.0285394 0.001" pos="0.0453854 -0.301957 0.900065" quat="0.254844 0.3769 -0.118839 0.882541" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110464 0.0452523 0.001" pos="-0.0148261 -0.362448 0.914072" quat="-0.0859646 -0.47216 0.500963 -0.720216" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.067793 0.0276632 0.001" pos="0.220896 -0.471963 0.845579" quat="0.60664 -0.0685402 -0.158176 0.776061" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0971028 0.0400404 0.001" pos="0.226582 -0.705992 0.867097" quat="0.584972 -0.0858133 -0.160103 -0.79045" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0942709 0.0415611 0.001" pos="-0.0940572 -0.214999 0.615167" quat="0.223475 -0.0563824 0.157182 0.960299" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0504677 0.0176951 0.001" pos="-0.0781116 -0.901212 0.539842" quat="0.238718 -0.00993662 0.619238 -0.74797" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0551048 0.0179724 0.001" pos="0.144935 -0.365784 0.804582" quat="0.97877 0.000600103 0.0800985 -0.188661" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.12104 0.0388084 0.001" pos="0.0219662 -0.156902 0.55222" quat="0.74781 0.0562647 0.412015 0.51755" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.044078 0.0156354 0.001" pos="0.016235 -0.275763 0.808178" quat="0.440929 0.107606 0.245042 0.856713" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0407899 0.015 0.001" pos="0.253091 -0.593815 0.893759" quat="0.678576 -0.292561 -0.0612582 -0.670962" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107073 0.0455782 0.001" pos="0.15791 -0.419317 0.754528" quat="0.953936 0.107468 0.0686226 -0.271564" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0595919 0.0202335 0.001" pos="0.243834 -0.482285 0.817539" quat="0.686848 -0.264616 -0.243734 0.631516" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0825279 0.0271741 0.001" pos="0.319076 -0.670226 0.80915" quat="0.835203 -0.535191 0.0112848 -0.126014" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.116615 0.0367763 0.001" pos="-0.112796 -0.227473 0.585283" quat="0.199885 -0.0950167 0.00331978 0.975196" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0816958 0.0277047 0.001" pos="0.0489647 -0.900725 0.441871" quat="0.797628 -0.122307 0.453925 -0.377865" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0865047 0.038007 0.001" pos="0.0623728 -0.861859 0.645793" quat="0.350254 0.0902424 -0.596975 -0.7161" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109652 0.042565 0.001" pos="0.307574 -0.494686 0.818203" quat="0.822948 -0.177294 -0.203549 0.499891" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.118661 0.0392183 0.001" pos="0.306863 -0.395826 0.834805" quat="-0.0780954 -0.468476 0.173471 -0.862751" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0852593 0.0362593 0.001" pos="-0.0186611 -0.284881 0.707743" quat="0.180262 -0.588295 -0.171333 -0.769454" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0618431 0.0266388 0.001" pos="0.088439 -0.28582 0.898831" quat="0.572284 0.177698 -0.186048 0.778653" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0740388 0.0326594 0.001" pos="0.107508 -0.888939 0.602271" quat="0.490525 0.0486813 0.0512942 -0.868553" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0424078 0.0174381 0.001" pos="0.05782 -0.921857 0.50206" quat="0.821524 -0.128142 0.432968 -0.348162" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0802155 0.0282984 0.001" pos="-0.142913 -0.576348 0.650681" quat="0.261337 0.0989366 -0.453254 -0.846448" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0883803 0.0312807 0.001" pos="0.0681206 -0.870676 0.6032" quat="0.4234 -0.0631503 0.20688 -0.879741" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0904059 0.0379426 0.001" pos="0.0308631 -0.548861 0.679853" quat="0.925607 -0.271328 -0.19693 -0.175644" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0501223 0.0173732 0.001" pos="0.0567094 -0.233497 0.649189" quat="0.938392 -0.188979 -0.244291 0.155014" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0437686 0.0173871 0.001" pos="0.106885 -0.275415 0.832443" quat="0.764621 0.105557 0.145448 0.618916" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0415317 0.0157833 0.001" pos="0.310411 -0.579358 0.837664" quat="0.967139 0.0773822 -0.0303619 0.240276" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0432775 0.0168006 0.001" pos="0.0770774 -0.859501 0.621921" quat="0.360684 0.249583 -0.135809 -0.888353" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0922755 0.0410486 0.001" pos="0.175051 -0.65608 0.869961" quat="0.251925 -0.202476 -0.0123671 -0.946248" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0438869 0.015 0.001" pos="0.119562 -0.863109 0.623009" quat="0.445431 -0.0328666 -0.0672507 -0.892182" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0810369 0.0308251 0.001" pos="0.0982039 -0.239305 0.82974" quat="0.73028 -0.0670725 -0.0543591 0.67767" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0558554 0.0170467 0.001" pos="-0.00248294 -0.905941 0.491987" quat="0.721305 0.0961266 0.226946 -0.647283" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0593363 0.0178185 0.001" pos="0.014904 -0.951796 0.508013" quat="0.548662 0.202032 0.138411 -0.799372" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0455124 0.0202033 0.001" pos="0.105041 -0.860455 0.621477" quat="0.43228 0.0298564 0.0305785 -0.900726" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0404532 0.0167537 0.001" pos="0.262472 -0.491523 0.865466" quat="0.679633 -0.411117 -0.297259 0.52983" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100967 0.0434046 0.001" pos="0.370412 -0.588572 0.813474" quat="0.96337 0.25334 -0.0235916 0.084743" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.11019 0.037587 0.001" pos="0.108343 -0.225661 0.667034" quat="0.93091 0.216581 -0.171167 0.239167" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0877269 0.0288605 0.001" pos="0.102368 -0.882284 0.682914" quat="0.452603 -0.140529 -0.437267 -0.764329" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0645453 0.0225449 0.001" pos="0.393503 -0.46669 0.718492" quat="0.826636 0.0371436 -0.164548 -0.536859" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.122696 0.0447333 0.001" pos="0.09188 -0.859672 0.613381" quat="0.859348 -0.331652 -0.319707 -0.222073" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.100249 0.031985 0.001" pos="0.322841 -0.4216 0.818636" quat="0.309485 -0.394038 -0.309969 -0.808006" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0635156 0.0227299 0.001" pos="0.0997527 -0.361029 0.864483" quat="0.785721 -0.425877 -0.147626 -0.423648" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0866042 0.0303916 0.001" pos="-0.00401075 -0.18015 0.558732" quat="0.663893 -0.165098 0.313729 0.658455" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0682427 0.0296399 0.001" pos="0.0821781 -0.273691 0.850291" quat="0.557696 0.404874 0.228796 0.687536" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0860313 0.0345085 0.001" pos="-0.0362029 -0.958811 0.547415" quat="0.361181 -0.00935481 -0.0310424 -0.931932" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0875095 0.0340816 0.001" pos="0.428755 -0.31754 0.680072" quat="0.860359 -0.266075 -0.0141489 0.434495" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0901867 0.0298731 0.001" pos="-0.0765301 -0.202777 0.597628" quat="0.327316 -0.1093 0.234562 0.90879" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0531514 0.0197345 0.001" pos="0.427601 -0.37374 0.680753" quat="0.959113 -0.153327 0.151534 0.183385" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0824642 0.0344935 0.001" pos="0.155175 -0.60954 0.841176" quat="0.302216 0.255538 -0.518959 0.757659" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116726 0.0438533 0.001" pos="0.461044 -0.482322 0.685576" quat="0.933767 0.0197484 0.0444724 -0.354559" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0869809 0.0374878 0.001" pos="-0.0962092 -0.237226 0.637568" quat="0.126696 0.00633582 -0.515675 0.847341" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.106356 0.039716 0.001" pos="-0.131186 -0.408524 0.558735" quat="0.40657 -0.0851519 0.280728 0.865241" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0543779 0.0223841 0.001" pos="0.0231988 -0.874673 0.608641" quat="0.886455 -0.10661 -0.443697 -0.0772306" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.118382 0.044783 0.001" pos="0.101235 -0.646636 0.822861" quat="0.132049 -0.175123 -0.262221 -0.939753" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.10753 0.0458692 0.001" pos="0.347647 -0.4958 0.823077" quat="0.840985 0.481847 0.142757 0.20047" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.098032 0.0315706 0.001" pos="0.181781 -0.681374 0.837507" quat="0.385819 -0.163797 -0.098985 -0.902506" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0897099 0.0351687 0.001" pos="-0.0896303 -0.387684 0.567717" quat="0.550075 -0.165075 0.216729 0.789428" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.070356 0.0275393 0.001" pos="0.118761 -0.278651 0.78753" quat="0.924087 -0.219351 0.0466575 0.309468" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0406004 0.0157341 0.001" pos="0.307154 -0.582466 0.813898" quat="0.969749 -0.10115 -0.0704434 0.210699" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0476207 0.0200141 0.001" pos="0.140349 -0.799335 0.691341" quat="0.8463 -0.0557724 -0.522982 0.0845885" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0869559 0.0326095 0.001" pos="0.228012 -0.532529 0.842135" quat="0.22577 0.391129 0.222032 0.864146" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0536787 0.0198309 0.001" pos="-0.0358618 -0.234924 0.575946" quat="0.39951 -0.195755 0.212389 0.870036" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0415874 0.0166184 0.001" pos="0.119552 -0.863087 0.609141" quat="0.518913 0.134309 0.099919 -0.838276" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0636614 0.0255989 0.001" pos="-0.242643 -0.508223 0.575837" quat="0.510355 0.11831 0.0462023 0.850533" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0600856 0.0243335 0.001" pos="0.315171 -0.553188 0.833119" quat="0.870852 -0.491032 -0.0211328 -0.00764665" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0543688 0.0199579 0.001" pos="0.215749 -0.828898 0.630688" quat="0.941501 -0.333669 0.0319434 -0.0349281" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121884 0.0403235 0.001" pos="0.236976 -0.87126 0.640153" quat="0.943768 -0.250092 0.0471285 -0.211032" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0596084 0.0209646 0.001" pos="-0.0306642 -0.486699 0.689422" quat="0.767324 -0.260755 -0.497579 -0.309249" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0829719 0.0362369 0.001" pos="-0.0184062 -0.436081 0.624787" quat="0.832273 -0.0135367 -0.175922 0.525537" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0586822 0.0197615 0.001" pos="-0.00981192 -0.225828 0.562013" quat="0.54135 -0.312953 0.140047 0.767716" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.073086 0.0309335 0.001" pos="0.466894 -0.304726 0.621131" quat="0.829587 -0.102324 0.224857 0.500754" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124208 0.0412213 0.001" pos="0.0139825 -0.638173 0.639682" quat="0.817154 -0.252618 -0.0713235 -0.513182" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110646 0.0417957 0.001" pos="0.0275619 -0.375953 0.595026" quat="0.903207 -0.106486 0.0814055 0.407739" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.07902 0.0255702 0.001" pos="0.0453519 -0.185913 0.594505" quat="0.774552 -0.349402 0.0386087 0.52583" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0752893 0.0301643 0.001" pos="-0.139821 -0.593137 0.610265" quat="0.774013 -0.366205 -0.397135 -0.330275" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.086857 0.029397 0.001" pos="-0.0224044 -0.181196 0.575563" quat="0.565864 -0.228305 0.203923 0.765565" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0935485 0.0287815 0.001" pos="0.190962 -0.630452 0.887359" quat="0.469129 -0.236317 -0.171536 -0.833455" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.094967 0.0301469 0.001" pos="-0.0319171 -0.937821 0.471352" quat="0.620549 -0.0791151 0.488538 -0.608268" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0755207 0.0232748 0.001" pos="0.432569 -0.292305 0.645359" quat="0.736648 0.288802 0.279306 0.543996" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0743336 0.0233325 0.001" pos="0.192947 -0.628629 0.833348" quat="0.307999 -0.440819 0.252916 -0.804269" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0519253 0.0178313 0.001" pos="-0.0447705 -0.24246 0.597276" quat="0.241697 -0.240128 -0.196821 0.919338" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0833489 0.0272233 0.001" pos="0.40438 -0.480918 0.697988" quat="0.867243 0.0298747 -0.0848686 -0.489689" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.1053 0.043 0.001" pos="0.276069 -0.731024 0.734111" quat="0.845255 0.0867546 0.165691 -0.500563" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104495 0.0389706 0.001" pos="0.487409 -0.332713 0.570563" quat="0.880308 0.107532 0.434161 0.158108" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0626222 0.0221726 0.001" pos="0.369841 -0.584139 0.775591" quat="0.955646 -0.264869 0.1165 0.0548916" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0854302 0.0300328 0.001" pos="0.0674769 -0.187547 0.60706" quat="0.888263 -0.17024 0.0742669 0.42011" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0666262 0.0293546 0.001" pos="-0.22549 -0.622929 0.611674" quat="0.381874 -0.546886 -0.281606 -0.689772" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.121456 0.05 0.001" pos="0.11605 -0.222853 0.702494" quat="0.858135 0.419074 -0.171337 0.242126" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0465744 0.0190897 0.001" pos="-0.0596009 -0.915053 0.530178" quat="0.323323 0.273593 -0.060457 -0.903855" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.106396 0.0365101 0.001" pos="0.457386 -0.355109 0.780219" quat="0.645035 0.434665 -0.459172 0.429134" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.100465 0.044271 0.001" pos="-0.0592884 -0.283999 0.70629" quat="0.105932 -0.455778 -0.13514 -0.873374" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0619264 0.0268942 0.001" pos="0.257922 -0.606759 0.847263" quat="0.814162 0.246249 -0.369777 0.373854" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.11999 0.0463254 0.001" pos="0.100084 -0.682485 0.80816" quat="0.174944 -0.121557 0.0769229 -0.974013" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0874541 0.0346597 0.001" pos="0.0649421 -0.221989 0.786143" quat="0.684284 0.301333 0.444136 0.493656" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112518 0.0400938 0.001" pos="0.282697 -0.815372 0.668882" quat="0.978215 0.0900494 -0.16572 0.0867405" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0908117 0.0308638 0.001" pos="0.341797 -0.533097 0.821146" quat="0.992048 -0.0656125 -0.00561384 0.107253" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.050465 0.0220299 0.001" pos="0.193994 -0.510711 0.847057" quat="0.383228 0.0266772 -0.285288 0.878086" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0888466 0.0372014 0.001" pos="0.292553 -0.734349 0.78221" quat="0.902423 -0.0717468 0.192487 -0.378726" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.090756 0.039381 0.001" pos="0.140343 -0.24013 0.813564" quat="0.840014 -0.0760981 0.0886123 0.529843" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0780812 0.0307833 0.001" pos="0.199629 -0.841092 0.720103" quat="0.800121 -0.134309 -0.579634 -0.0760991" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0447777 0.0182588 0.001" pos="0.23309 -0.55441 0.833839" quat="0.536515 0.0483391 -0.198673 0.818745" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0409106 0.015 0.001" pos="0.310078 -0.580056 0.837582" quat="0.970977 -0.0217558 -0.0543779 0.23189" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.103875 0.0339945 0.001" pos="0.414666 -0.27837 0.725851" quat="0.786533 -0.161961 -0.134077 0.580653" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0807831 0.0350454 0.001" pos="-0.0883093 -0.233037 0.635778" quat="0.12253 -0.0719899 -0.535904 0.832233" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0654122 0.0228734 0.001" pos="0.0743548 -0.261706 0.814467" quat="0.624982 -0.310385 -0.359761 0.61938" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110124 0.0423556 0.001" pos="0.000126422 -0.494026 0.729418" quat="0.845662 0.0168689 -0.525746 -0.0903415" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0522042 0.0170057 0.001" pos="0.00473624 -0.436355 0.6372" quat="0.857192 -0.456146 -0.183742 0.152941" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.088667 0.0370828 0.001" pos="0.375291 -0.65834 0.821839" quat="0.893535 -0.214972 0.0392637 -0.392226" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0968439 0.037827 0.001" pos="0.0306319 -0.27126 0.742615" quat="0.678874 -0.399944 -0.495127 -0.366094" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0880517 0.0377306 0.001" pos="0.35443 -0.299164 0.742378" quat="0.57826 0.316834 0.0982577 0.745371" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0580545 0.0247638 0.001" pos="0.0464024 -0.206333 0.610439" quat="0.889152 0.0389183 0.200198 0.409651" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.123048 0.0472119 0.001" pos="0.177305 -0.902157 0.514795" quat="0.7752 0.0174708 0.43544 -0.457331" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0997735 0.0410486 0.001" pos="0.38365 -0.440293 0.72413" quat="0.826571 -0.0400153 -0.500888 -0.253556" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0975931 0.0374996 0.001" pos="0.0173048 -0.820731 0.697201" quat="0.0567042 -0.268876 -0.0869484 -0.957565" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.11433 0.0379397 0.001" pos="0.225595 -0.575288 0.921967" quat="-0.11111 0.395125 0.297915 0.861845" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.083027 0.0266871 0.001" pos="0.0741882 -0.879604 0.666896" quat="0.341502 -0.116482 -0.191283 -0.912809" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0634949 0.021301 0.001" pos="0.271594 -0.630899 0.869424" quat="0.883896 0.0890772 -0.383798 0.251977" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0530725 0.0225734 0.001" pos="0.175006 -0.840313 0.639517" quat="0.925089 -0.317018 0.050079 -0.202982" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0402241 0.0158304 0.001" pos="0.361012 -0.348921 0.606868" quat="0.813747 0.107066 0.288914 0.49283" material="leaf"/>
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
    <body name="avocado" pos="0.00146955 -0.332846 0.541439" quat="0.987435 -0.062944 0.144947 0">
      <geom name="avocado_body" type="ellipsoid" size="0.018321 0.018321 0.0256201" pos="0 0 -0.000910806" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175133 0.0175133 0.0253331" pos="0 0 0.00119777" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0245309 -0.000760745 -0.00145799 0.0444902" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000760745 -0.00145799 0.0444902 -0.00304298 -0.00583195 0.0644495" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00304298 -0.00583195 0.0644495 -0.0068467 -0.0131219 0.0844087" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0223861 -0.0641477 0.567033" xyaxes="-0.996082 -0.0884344 0 0.0083531 -0.0940852 0.995529" fovy="69.4"/>
  </worldbody>
</mujoco>
