<mujoco model="hard-v2-101">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.333687" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.333687 -0.0795797 -0.604927 0.507298" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0795797 -0.604927 0.507298 -0.181633 -0.608201 0.62304" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.181633 -0.608201 0.62304 -0.268436 -0.577972 0.681648" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.181633 -0.608201 0.62304 -0.239876 -0.580391 0.716276" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.181633 -0.608201 0.62304 -0.276868 -0.618359 0.65761" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0795797 -0.604927 0.507298 -0.186618 -0.697814 0.533513" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.186618 -0.697814 0.533513 -0.296842 -0.721274 0.531933" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.186618 -0.697814 0.533513 -0.265578 -0.721295 0.575126" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.333687 0.0840848 -0.637548 0.519618" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0840848 -0.637548 0.519618 0.208138 -0.693917 0.580621" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.208138 -0.693917 0.580621 0.288951 -0.688525 0.632729" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.208138 -0.693917 0.580621 0.310654 -0.701425 0.619495" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0840848 -0.637548 0.519618 0.105541 -0.691163 0.691969" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.105541 -0.691163 0.691969 0.150767 -0.752589 0.770784" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.105541 -0.691163 0.691969 0.147341 -0.761475 0.785244" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.105541 -0.691163 0.691969 0.155633 -0.696897 0.800533" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.333687 0.126389 -0.515246 0.611892" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.126389 -0.515246 0.611892 0.235487 -0.597016 0.801553" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.235487 -0.597016 0.801553 0.28431 -0.687414 0.937331" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.235487 -0.597016 0.801553 0.358183 -0.620817 0.894569" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.235487 -0.597016 0.801553 0.370073 -0.622785 0.911894" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.126389 -0.515246 0.611892 0.265963 -0.451921 0.723388" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.265963 -0.451921 0.723388 0.376711 -0.381306 0.747852" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.265963 -0.451921 0.723388 0.356843 -0.457858 0.810788" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.333687 0.0489579 -0.370033 0.607205" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0489579 -0.370033 0.607205 0.132389 -0.274164 0.702378" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0489579 -0.370033 0.607205 0.0278523 -0.260516 0.678232" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0489579 -0.370033 0.607205 0.101133 -0.327458 0.779008" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.101133 -0.327458 0.779008 0.11056 -0.310112 0.797255" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.101133 -0.327458 0.779008 0.116761 -0.31108 0.797645" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.101133 -0.327458 0.779008 0.116322 -0.312096 0.799589" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.333687 -0.120215 -0.471208 0.561857" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.120215 -0.471208 0.561857 -0.151255 -0.434642 0.735818" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.151255 -0.434642 0.735818 -0.135666 -0.41309 0.861603" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.151255 -0.434642 0.735818 -0.195608 -0.457916 0.849124" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.151255 -0.434642 0.735818 -0.197822 -0.377079 0.818857" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.120215 -0.471208 0.561857 -0.266227 -0.475607 0.706206" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.266227 -0.475607 0.706206 -0.41359 -0.460658 0.748975" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.266227 -0.475607 0.706206 -0.353168 -0.521123 0.807108" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.266227 -0.475607 0.706206 -0.399704 -0.476199 0.778191" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.101133 -0.327458 0.779008 -0.00740757 -0.392859 0.685174" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0439453 0.015 0.001" pos="-0.0837386 -0.422514 0.815981" quat="0.988391 0.138589 -0.0620045 0.00565804" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0833286 0.0296084 0.001" pos="0.228273 -0.634726 0.787584" quat="0.930006 0.153083 0.079998 0.324431" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0850523 0.0345952 0.001" pos="0.395954 -0.313776 0.676578" quat="0.760454 -0.133704 0.378651 0.510349" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108532 0.0433437 0.001" pos="-0.28248 -0.661906 0.670803" quat="0.522921 0.289099 -0.448058 0.664996" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0816368 0.0276788 0.001" pos="-0.307086 -0.599413 0.789536" quat="0.765069 -0.0215082 -0.0948087 -0.636567" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0599703 0.0202706 0.001" pos="0.366317 -0.394169 0.803777" quat="0.845929 -0.0755281 -0.523134 0.0709298" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0998018 0.0433054 0.001" pos="-0.075672 -0.272217 0.699384" quat="0.0101632 0.170265 0.254122 0.952013" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100363 0.0443366 0.001" pos="-0.19948 -0.493146 0.914776" quat="0.413391 -0.229184 -0.0704828 -0.878416" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.106432 0.0411601 0.001" pos="-0.35463 -0.551355 0.592985" quat="0.41921 0.0514925 0.703701 0.571328" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.102982 0.0344639 0.001" pos="0.315365 -0.578232 0.640039" quat="0.789567 0.185948 0.0601511 0.581712" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.101898 0.0381337 0.001" pos="0.426416 -0.563828 0.834673" quat="0.912731 0.262936 0.264917 0.166148" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0552149 0.0242313 0.001" pos="-0.387967 -0.532447 0.747648" quat="0.182657 0.241819 0.0386056 -0.952192" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0645906 0.0237416 0.001" pos="0.420839 -0.56789 0.891544" quat="0.923439 -0.0502514 0.086003 0.370591" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0886508 0.0310551 0.001" pos="0.113884 -0.213255 0.62436" quat="0.681988 -0.274698 0.0628336 0.674896" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0898626 0.032739 0.001" pos="0.164444 -0.693097 0.850173" quat="0.655511 0.402346 -0.301772 0.563345" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0919809 0.0294414 0.001" pos="0.370718 -0.356321 0.830504" quat="0.699079 0.390651 -0.324961 0.503071" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.075897 0.0324894 0.001" pos="0.396985 -0.669845 0.834492" quat="0.813374 0.401159 0.103185 -0.408469" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.114694 0.0446409 0.001" pos="0.343875 -0.791616 0.888193" quat="0.815184 0.255173 0.0711564 -0.515071" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.123152 0.0375633 0.001" pos="0.252086 -0.268669 0.641109" quat="0.976864 0.0673077 0.199649 0.036698" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10678 0.0430593 0.001" pos="-0.189977 -0.480426 0.764728" quat="0.819115 0.184179 -0.123934 0.528932" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119971 0.0462273 0.001" pos="-0.45503 -0.393335 0.649644" quat="0.340843 -0.347822 0.101206 0.867527" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0753257 0.0285458 0.001" pos="-0.295864 -0.520788 0.682022" quat="0.404331 -0.0664154 0.236419 0.881029" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0801582 0.0247217 0.001" pos="0.374225 -0.535718 0.87243" quat="0.792615 0.404397 0.193279 0.413361" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0852735 0.0295832 0.001" pos="-0.334947 -0.73307 0.439935" quat="0.125893 0.54235 0.0833879 -0.826471" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0991322 0.0431316 0.001" pos="0.33336 -0.775081 0.887254" quat="0.83712 0.157684 0.130824 -0.507199" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.110435 0.0334353 0.001" pos="0.409045 -0.741721 0.903577" quat="0.749377 0.306239 -0.183633 -0.557611" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123582 0.0470961 0.001" pos="0.132356 -0.884873 0.733811" quat="0.652957 -0.0849779 0.294438 -0.692627" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0966686 0.0327236 0.001" pos="0.366023 -0.523133 0.924416" quat="0.812271 0.0573635 -0.246862 0.525343" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0728632 0.0301684 0.001" pos="0.257295 -0.7586 0.90045" quat="0.550227 0.284935 -0.201772 -0.758519" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0831568 0.0297797 0.001" pos="-0.279278 -0.481673 0.676875" quat="0.656277 0.0321904 0.0604938 0.751402" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107771 0.0412873 0.001" pos="0.373258 -0.265836 0.789416" quat="0.600599 0.353864 0.133234 0.704492" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0930209 0.0351392 0.001" pos="0.0495126 -0.187009 0.607111" quat="0.744898 -0.187087 0.246572 0.59104" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0582311 0.0216774 0.001" pos="-0.440452 -0.430368 0.741758" quat="0.2131 -0.37167 -0.368427 0.825052" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0954818 0.029905 0.001" pos="-0.431693 -0.522368 0.735482" quat="0.0510462 0.22511 -0.0168668 -0.972849" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0607085 0.0201763 0.001" pos="0.3925 -0.37223 0.810871" quat="0.704131 0.457846 -0.356974 0.408835" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0687605 0.0246301 0.001" pos="-0.374531 -0.529149 0.692129" quat="0.295495 0.335449 -0.322578 -0.834326" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0516107 0.0176676 0.001" pos="0.154379 -0.633915 0.746781" quat="0.822783 0.183109 0.0306579 0.537177" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0564127 0.0176759 0.001" pos="0.173332 -0.306791 0.750896" quat="0.850133 0.25344 -0.440791 -0.13691" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0497808 0.017177 0.001" pos="-0.240002 -0.462188 0.792654" quat="0.0996734 0.0894502 -0.0864893 -0.98721" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.123542 0.0432245 0.001" pos="0.216194 -0.663129 0.832461" quat="0.863675 0.245945 -0.242421 0.367163" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112564 0.0432845 0.001" pos="0.458928 -0.609144 0.828133" quat="0.955634 0.0717813 0.284941 0.0204984" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0968254 0.0406745 0.001" pos="-0.230955 -0.494788 0.727043" quat="0.732396 0.135675 -0.267894 0.611082" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0875075 0.0347122 0.001" pos="-0.334974 -0.613955 0.576461" quat="-0.0422384 -0.419018 -0.131746 0.897375" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0703655 0.0294969 0.001" pos="0.348725 -0.630241 0.647256" quat="0.840967 -0.125564 -0.261542 0.456732" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.113659 0.0403215 0.001" pos="-0.255407 -0.46939 0.749424" quat="0.600178 0.43637 0.0473178 0.668676" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0702314 0.0247313 0.001" pos="0.424363 -0.5573 0.906539" quat="0.81245 0.398012 0.217988 0.366051" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0854199 0.0358526 0.001" pos="0.272129 -0.59851 0.971618" quat="0.604048 0.401576 -0.257886 0.638245" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0774436 0.0243909 0.001" pos="0.418863 -0.409803 0.809713" quat="0.746167 -0.530185 -0.266384 -0.301956" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.120154 0.0436989 0.001" pos="-0.378065 -0.642917 0.636592" quat="0.279403 0.127913 0.167739 -0.936716" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118643 0.0495834 0.001" pos="-0.154583 -0.58109 0.865721" quat="0.751753 0.268196 -0.320432 -0.510159" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0954269 0.0341239 0.001" pos="-0.449602 -0.412093 0.84138" quat="0.415452 0.405389 -0.251319 0.774531" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0564036 0.0246463 0.001" pos="0.0945757 -0.325766 0.86444" quat="0.573126 -0.25095 -0.632089 -0.457182" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0650255 0.0274805 0.001" pos="-0.418731 -0.521711 0.765423" quat="-0.0357584 0.214109 -0.279116 -0.9354" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0564409 0.0190685 0.001" pos="0.284907 -0.639768 0.985251" quat="0.463568 0.562516 -0.0586394 0.682086" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0592469 0.018994 0.001" pos="0.288141 -0.677227 0.845063" quat="0.762961 0.0243366 -0.112185 -0.636171" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0571175 0.0252136 0.001" pos="-0.188872 -0.52516 0.830877" quat="0.679557 -0.151336 0.111012 -0.709208" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.078466 0.0253176 0.001" pos="-0.467568 -0.535463 0.733929" quat="0.458973 -0.0241362 0.220613 -0.860285" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0782516 0.0274779 0.001" pos="0.381653 -0.546732 0.824269" quat="0.795276 0.0237287 -0.108667 -0.595957" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124228 0.0420411 0.001" pos="-0.259899 -0.452407 0.679993" quat="0.557997 -0.262466 -0.254206 0.745071" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.070996 0.0223591 0.001" pos="-0.222471 -0.379431 0.846217" quat="0.50178 0.162175 -0.0264878 0.849244" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0488589 0.0191265 0.001" pos="-0.300626 -0.619682 0.652876" quat="0.320039 0.0272844 0.322547 -0.89039" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0650037 0.0236089 0.001" pos="0.298206 -0.614532 0.646471" quat="0.785645 0.0841627 -0.0990831 0.604865" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0942449 0.0306416 0.001" pos="0.263113 -0.768835 0.872217" quat="0.673458 0.0820684 0.117544 -0.725192" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0873726 0.0262652 0.001" pos="-0.324031 -0.538715 0.62754" quat="0.446272 -0.0413497 0.192253 0.873024" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0646253 0.0214142 0.001" pos="-0.257851 -0.519552 0.734708" quat="0.744705 0.108986 -0.367445 0.54637" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0490828 0.015 0.001" pos="0.341669 -0.752932 0.597319" quat="0.819572 -0.265133 0.334715 -0.382063" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0932003 0.039339 0.001" pos="0.374755 -0.621852 0.583908" quat="0.87672 -0.166063 0.104388 0.43919" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.067596 0.0263505 0.001" pos="-0.196229 -0.636969 0.747271" quat="0.798639 -0.0311433 -0.471833 -0.372263" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.081222 0.0345972 0.001" pos="-0.0608981 -0.36731 0.822584" quat="0.928687 0.231918 0.0486432 0.285285" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0465781 0.0189439 0.001" pos="-0.35571 -0.489135 0.689842" quat="0.0990969 0.363034 -0.0454758 -0.925375" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104198 0.0349713 0.001" pos="0.0633121 -0.781418 0.8674" quat="0.170203 -0.344321 -0.202345 -0.90085" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0825485 0.0326009 0.001" pos="0.294756 -0.778696 0.904555" quat="0.623328 0.406211 -0.15417 -0.650143" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119389 0.05 0.001" pos="-0.316196 -0.401076 0.845839" quat="0.20021 -0.0737089 -0.349302 0.912399" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0760067 0.0333883 0.001" pos="0.440972 -0.403546 0.690278" quat="0.75691 0.550875 0.201285 -0.288287" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0807503 0.0267172 0.001" pos="-0.179706 -0.54511 0.816321" quat="0.707645 0.00448764 -0.0593723 -0.704055" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0720602 0.0322315 0.001" pos="0.205799 -0.70791 0.804912" quat="0.908768 0.246343 -0.170275 0.290625" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0508416 0.0209243 0.001" pos="0.323995 -0.67219 0.851985" quat="0.8095 -0.0595545 0.0892132 -0.577238" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0725184 0.0278374 0.001" pos="0.113118 -0.637449 0.845327" quat="0.375757 0.363148 0.0495027 0.851164" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.113454 0.0446374 0.001" pos="-0.0854401 -0.412331 0.881417" quat="0.877493 -0.278618 -0.389195 0.0300753" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113882 0.0427632 0.001" pos="0.413968 -0.544453 0.821471" quat="0.943534 -0.0172155 0.175281 0.280579" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0689775 0.0248722 0.001" pos="0.291692 -0.76631 0.909527" quat="0.603628 0.423781 -0.182262 -0.650249" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0874758 0.0292161 0.001" pos="0.0543908 -0.274324 0.868988" quat="0.186693 0.420239 0.0783921 0.884534" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0479318 0.017833 0.001" pos="0.185081 -0.769723 0.722699" quat="0.908849 -0.195469 0.292848 -0.223665" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.120849 0.0409545 0.001" pos="-0.0928272 -0.284275 0.86676" quat="0.810873 0.0124582 -0.0144179 0.584912" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.093674 0.0325473 0.001" pos="-0.30313 -0.446336 0.838394" quat="0.0554868 -0.0471702 0.0426119 0.996434" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106504 0.0360929 0.001" pos="0.328641 -0.780277 0.700746" quat="0.599268 -0.518277 -0.0674887 -0.606393" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0735506 0.0287952 0.001" pos="-0.432381 -0.412006 0.736104" quat="0.381982 0.241809 0.760417 0.466245" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0765374 0.0300734 0.001" pos="0.383257 -0.304073 0.699156" quat="0.7319 -0.00893553 0.356336 0.580747" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0404577 0.0166069 0.001" pos="0.106425 -0.294475 0.738581" quat="-0.180041 -0.61515 0.240355 -0.728976" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0424161 0.015 0.001" pos="-0.331392 -0.428925 0.712194" quat="0.480529 0.0373665 0.292167 0.826035" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.088269 0.0381565 0.001" pos="0.358792 -0.696987 0.833074" quat="0.806612 -0.298936 0.320625 -0.396503" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0485601 0.0186275 0.001" pos="-0.0923202 -0.45689 0.858856" quat="0.926215 0.0545776 -0.16935 -0.332367" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0476723 0.0184107 0.001" pos="-0.350372 -0.432906 0.771812" quat="0.338626 0.47404 0.0291203 0.812262" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117262 0.0497005 0.001" pos="-0.161323 -0.536559 0.880988" quat="0.613011 -0.21348 -0.0983646 -0.7543" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.12441 0.05 0.001" pos="0.0333199 -0.823829 0.741197" quat="0.408616 -0.143968 0.17069 -0.88497" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.082962 0.026988 0.001" pos="0.383315 -0.533568 0.905904" quat="0.817584 0.238733 -0.00786731 0.523929" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110231 0.0358153 0.001" pos="-0.443285 -0.571395 0.740279" quat="0.0955571 0.326859 -0.40479 -0.848633" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11164 0.0419635 0.001" pos="-0.321541 -0.465041 0.908974" quat="0.722337 0.247119 -0.474348 0.438356" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0854228 0.0289215 0.001" pos="-0.229248 -0.385264 0.856894" quat="0.197172 0.132239 -0.150142 0.959736" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.064934 0.0248226 0.001" pos="0.336067 -0.749102 0.612875" quat="0.895238 -0.0615332 0.159426 -0.411518" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0411297 0.0179284 0.001" pos="-0.246211 -0.401539 0.831778" quat="0.237643 -0.0889124 -0.161885 -0.953632" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0747794 0.0280318 0.001" pos="-0.0272966 -0.260098 0.607406" quat="0.375308 -0.0244593 0.540973 0.752259" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0555231 0.0225326 0.001" pos="0.34448 -0.581012 0.951724" quat="0.627706 0.314417 -0.374022 0.605999" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0475943 0.0201542 0.001" pos="-0.31404 -0.569906 0.643876" quat="0.447721 0.051188 0.339431 0.825659" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0615928 0.0244906 0.001" pos="-0.454001 -0.442972 0.687883" quat="0.246428 -0.390135 0.237876 0.854683" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0490554 0.0174399 0.001" pos="-0.43578 -0.50424 0.783861" quat="0.43209 -0.282855 -0.115092 -0.848555" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0665387 0.0210974 0.001" pos="-0.233582 -0.665332 0.692362" quat="0.460549 -0.404074 -0.0803271 -0.786236" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0983401 0.0426651 0.001" pos="-0.306748 -0.667298 0.723269" quat="0.318819 0.26439 -0.723115 -0.552772" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0633021 0.0247736 0.001" pos="0.393586 -0.396927 0.787396" quat="0.893459 0.112752 0.137059 0.412593" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0787679 0.033951 0.001" pos="0.11686 -0.185289 0.676835" quat="0.644221 -0.0466298 0.157353 0.747024" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0909122 0.0297718 0.001" pos="-0.2896 -0.79862 0.56658" quat="0.429004 -0.309077 0.2182 -0.820253" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0942983 0.0379135 0.001" pos="0.31257 -0.702966 0.812292" quat="0.79751 0.237944 -0.0615203 -0.550977" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0543558 0.0223879 0.001" pos="0.355487 -0.66194 0.833889" quat="0.884733 -0.0376597 0.250938 -0.390972" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0457858 0.0190295 0.001" pos="-0.399299 -0.506887 0.722923" quat="0.297318 0.28044 0.0600584 -0.910686" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0543532 0.0195913 0.001" pos="-0.267747 -0.623898 0.585574" quat="0.0621187 0.428697 -0.0568794 -0.899514" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.047367 0.0152837 0.001" pos="-0.187198 -0.381361 0.849206" quat="0.29807 0.160938 0.0845418 0.937073" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.10534 0.0379311 0.001" pos="0.445555 -0.523966 0.763443" quat="0.929036 0.074028 0.186998 -0.310555" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0516297 0.0217578 0.001" pos="0.30359 -0.626921 0.652903" quat="0.775681 0.104318 -0.115161 0.611699" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0546484 0.0204598 0.001" pos="0.227467 -0.718678 0.957384" quat="0.226352 -0.2312 0.159873 -0.932605" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.114581 0.0465898 0.001" pos="-0.427165 -0.593296 0.804058" quat="0.478426 -0.322339 0.246929 -0.778609" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0844899 0.0294362 0.001" pos="0.0973988 -0.229378 0.61487" quat="0.573799 -0.437089 -0.140168 0.678278" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0616511 0.0187863 0.001" pos="-0.223571 -0.75339 0.615513" quat="0.693652 -0.142858 -0.480216 -0.517525" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0611065 0.021803 0.001" pos="0.119845 -0.254315 0.750387" quat="0.739381 -0.214734 0.153314 0.619435" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.116888 0.05 0.001" pos="-0.250559 -0.362004 0.901407" quat="0.208822 0.144301 -0.0553206 0.965666" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0615365 0.0187469 0.001" pos="0.0915312 -0.270639 0.702103" quat="0.913544 0.199764 -0.274813 0.223629" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0456516 0.015 0.001" pos="-0.283112 -0.586868 0.675009" quat="-0.0220386 -0.14459 -0.1824 0.972285" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.11571 0.0490055 0.001" pos="0.367368 -0.592425 0.661831" quat="0.847569 -0.0652575 -0.230091 0.473737" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.115896 0.0477101 0.001" pos="-0.333541 -0.466407 0.924389" quat="0.5803 0.488082 -0.274721 0.591232" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0917549 0.0370779 0.001" pos="-0.265379 -0.505232 0.783256" quat="0.276539 0.0993326 -0.03017 -0.955379" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0882737 0.0315123 0.001" pos="0.36274 -0.633194 0.569454" quat="0.892621 -0.103653 0.202727 0.389082" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0928057 0.0284205 0.001" pos="0.309953 -0.608769 0.572383" quat="0.815598 -0.336285 0.00602718 0.470825" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.119583 -0.312028 0.3" quat="0.979228 0 0 -0.202762" material="board"/>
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
    <body name="avocado" pos="-0.00958292 -0.352028 0.594765" quat="0.989328 0.138652 -0.0447861 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221866 0.0221866 0.0284119" pos="0 0 -0.00226852" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0200798 0.0200798 0.0276971" pos="0 0 0.00298326" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286804 0.00118727 -0.00160944 0.0516466" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00118727 -0.00160944 0.0516466 0.00474908 -0.00643775 0.0746129" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00474908 -0.00643775 0.0746129 0.0106854 -0.0144849 0.0975791" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0312171 -0.0592169 0.626073" xyaxes="-0.991503 0.130087 0 -0.0151846 -0.115734 0.993164" fovy="69.4"/>
  </worldbody>
</mujoco>
