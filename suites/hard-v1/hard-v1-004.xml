<mujoco model="hard-v1-004">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.293698" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.293698 0.033511 -0.578812 0.43756" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.033511 -0.578812 0.43756 0.124339 -0.611588 0.508578" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.124339 -0.611588 0.508578 0.187647 -0.586617 0.556837" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.124339 -0.611588 0.508578 0.174935 -0.601645 0.569967" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.124339 -0.611588 0.508578 0.201657 -0.590703 0.554292" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.033511 -0.578812 0.43756 0.0545077 -0.532273 0.525868" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0545077 -0.532273 0.525868 0.0358452 -0.501101 0.597725" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0545077 -0.532273 0.525868 0.0909708 -0.487135 0.570648" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0545077 -0.532273 0.525868 0.0806969 -0.4824 0.552121" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.293698 0.0564051 -0.506384 0.478837" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0564051 -0.506384 0.478837 0.0953814 -0.422859 0.587863" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.0953814 -0.422859 0.587863 0.0718088 -0.367326 0.667096" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.0953814 -0.422859 0.587863 0.0896805 -0.377968 0.66721" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0564051 -0.506384 0.478837 0.120019 -0.554487 0.586859" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.120019 -0.554487 0.586859 0.13218 -0.554825 0.669309" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.120019 -0.554487 0.586859 0.155468 -0.540754 0.682693" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.293698 -0.0385113 -0.440742 0.535118" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0385113 -0.440742 0.535118 -0.00963063 -0.365338 0.666905" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.00963063 -0.365338 0.666905 -0.0140887 -0.353395 0.76772" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.00963063 -0.365338 0.666905 0.0277778 -0.313616 0.713809" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.00963063 -0.365338 0.666905 0.044715 -0.325171 0.73817" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0385113 -0.440742 0.535118 -0.127482 -0.372697 0.660534" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.127482 -0.372697 0.660534 -0.141251 -0.321531 0.696595" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.127482 -0.372697 0.660534 -0.145087 -0.321022 0.693219" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0385113 -0.440742 0.535118 -0.0682298 -0.311756 0.668972" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0682298 -0.311756 0.668972 -0.066107 -0.302924 0.675031" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0682298 -0.311756 0.668972 -0.0717031 -0.306285 0.683552" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.293698 -0.0770462 -0.575973 0.52005" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0770462 -0.575973 0.52005 -0.10178 -0.622157 0.714893" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.10178 -0.622157 0.714893 -0.0683828 -0.625659 0.839554" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.10178 -0.622157 0.714893 -0.139883 -0.581694 0.853426" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0770462 -0.575973 0.52005 -0.110229 -0.637806 0.699141" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.110229 -0.637806 0.699141 -0.194708 -0.679657 0.797601" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.110229 -0.637806 0.699141 -0.147676 -0.625245 0.828768" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="-0.0101605 -0.366722 0.664487 -0.00650101 -0.372664 0.667085" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0980658 0.0301541 0.001" pos="0.0315657 -0.636327 0.790025" quat="0.99151 -0.117932 0.0198894 -0.0510322" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100549 0.0436579 0.001" pos="-0.0494681 -0.293951 0.748642" quat="0.912939 -0.216799 -0.323553 0.121875" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0762794 0.0279884 0.001" pos="-0.0849135 -0.711886 0.855314" quat="0.612296 0.221366 -0.450085 -0.611158" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.105462 0.0321316 0.001" pos="0.193168 -0.466442 0.56305" quat="0.719609 -0.0712671 -0.10347 0.682919" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.087796 0.0292786 0.001" pos="0.151557 -0.516297 0.622134" quat="0.620973 -0.036267 -0.447382 0.642594" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0920912 0.0339663 0.001" pos="0.175649 -0.317012 0.663952" quat="0.935065 0.158132 0.0392937 0.314808" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.123105 0.0499127 0.001" pos="0.0245515 -0.475468 0.819469" quat="0.798618 -0.0458666 -0.202147 -0.565015" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0619021 0.02095 0.001" pos="-0.103678 -0.6289 0.902158" quat="0.837039 -0.186435 -0.282825 -0.429672" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0985924 0.0308201 0.001" pos="-0.0129461 -0.714313 0.796824" quat="0.819459 -0.362637 0.146203 -0.419053" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0856734 0.0279192 0.001" pos="0.0781296 -0.379294 0.793243" quat="0.961878 0.176784 -0.185615 -0.0953105" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0662438 0.0244519 0.001" pos="-0.0286693 -0.696103 0.847365" quat="0.655071 -0.561509 0.284717 -0.417764" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0857415 0.0313566 0.001" pos="0.247103 -0.663379 0.515455" quat="0.888206 -0.276913 0.216126 -0.296139" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0959836 0.0302659 0.001" pos="0.179618 -0.313071 0.67135" quat="0.918055 0.249713 0.0617426 0.301672" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0931972 0.0315015 0.001" pos="-0.229751 -0.754242 0.734218" quat="0.490474 0.0909028 0.23029 -0.835547" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.114379 0.0471023 0.001" pos="-0.0400041 -0.513634 0.899588" quat="0.7074 0.62095 0.0419052 0.335039" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0837166 0.0311799 0.001" pos="-0.0742125 -0.621868 0.91522" quat="0.907451 0.0956739 -0.364494 -0.185806" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0523256 0.0165661 0.001" pos="-0.00427986 -0.415101 0.792797" quat="0.713596 -0.252245 -0.0301954 -0.652872" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.120722 0.0410649 0.001" pos="0.00716419 -0.300023 0.599268" quat="0.417069 -0.103183 -0.00426966 0.902989" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121663 0.0486912 0.001" pos="-0.0461089 -0.660653 0.897797" quat="0.888069 -0.109805 -0.317416 -0.313885" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0876668 0.0309185 0.001" pos="0.114679 -0.652791 0.667748" quat="0.651787 -0.103254 -0.0856308 -0.746445" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0479234 0.0204007 0.001" pos="-0.117692 -0.65026 0.869932" quat="0.243219 -0.22142 -0.142586 -0.933535" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.112612 0.0338137 0.001" pos="0.162153 -0.434155 0.686994" quat="0.738271 -0.279232 -0.338764 0.512078" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.10977 0.0403199 0.001" pos="-0.08175 -0.527913 0.86423" quat="0.845028 0.201852 -0.0902692 0.486862" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0943235 0.0366099 0.001" pos="0.235099 -0.589303 0.678057" quat="0.982269 -0.0843928 -0.0354234 -0.163615" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.097642 0.0383024 0.001" pos="0.262049 -0.655682 0.5306" quat="0.952809 0.121531 0.104778 -0.257694" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0755384 0.0291324 0.001" pos="0.00519943 -0.312855 0.63893" quat="0.303872 -0.199526 -0.0965213 0.926572" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0787491 0.0271835 0.001" pos="0.0466288 -0.354009 0.78864" quat="0.781691 -0.179837 -0.506504 -0.31634" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118654 0.0477662 0.001" pos="-0.0259864 -0.638572 0.86688" quat="0.932231 0.220857 -0.285319 0.0275754" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0761181 0.0297083 0.001" pos="-0.153819 -0.340072 0.700027" quat="0.0736732 -0.200394 0.61663 -0.757748" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0738692 0.0267112 0.001" pos="0.00635758 -0.351654 0.666832" quat="0.167654 0.0299325 0.00588102 0.985374" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.110263 0.0345543 0.001" pos="-0.0140272 -0.224665 0.780051" quat="0.423 0.311247 0.184251 0.830812" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0552164 0.019338 0.001" pos="0.1497 -0.556192 0.617164" quat="0.440757 0.355013 -0.103735 0.817886" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0560048 0.0195284 0.001" pos="-0.107401 -0.678106 0.865695" quat="0.402345 -0.260243 0.0679973 -0.875082" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0830961 0.0372015 0.001" pos="-0.124243 -0.533131 0.853035" quat="0.755284 0.221323 0.016938 0.616665" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0908639 0.040604 0.001" pos="-0.249178 -0.595831 0.822491" quat="0.141987 0.0210308 0.346123 0.927144" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0834781 0.0283639 0.001" pos="-0.145994 -0.253516 0.62527" quat="0.611738 -0.32661 0.142934 0.706167" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0926222 0.0370132 0.001" pos="-0.119552 -0.351839 0.78911" quat="0.0130413 0.0992892 -0.0576594 0.993301" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0891936 0.0322484 0.001" pos="0.236699 -0.52751 0.49152" quat="0.788757 -0.406306 0.117511 0.446059" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0408078 0.015 0.001" pos="0.0115836 -0.40204 0.76273" quat="0.846023 -0.0633371 -0.183712 -0.496471" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0446297 0.0175424 0.001" pos="0.100211 -0.601109 0.689094" quat="0.394393 -0.276388 0.180383 -0.857628" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.112145 0.0439919 0.001" pos="0.193876 -0.476319 0.593352" quat="0.670761 0.26876 0.00147209 0.691264" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.083775 0.0253251 0.001" pos="-0.143341 -0.676062 0.871965" quat="0.324981 -0.181042 -0.205331 -0.905235" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0505716 0.0169695 0.001" pos="0.0708772 -0.435553 0.542019" quat="0.528159 -0.361407 -0.23357 0.732037" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.046 0.0202188 0.001" pos="0.171253 -0.544166 0.590058" quat="0.675761 0.114741 -0.121803 0.717876" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.079125 0.0316788 0.001" pos="-0.262155 -0.651097 0.744529" quat="0.0761728 -0.175991 -0.146643 0.970423" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0713259 0.0288123 0.001" pos="0.0883239 -0.455998 0.474799" quat="0.732437 -0.310365 0.257783 0.548414" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119115 0.0452741 0.001" pos="-0.0242932 -0.314829 0.649738" quat="0.238318 -0.124376 -0.358277 0.894076" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.114802 0.05 0.001" pos="0.0907529 -0.454077 0.749071" quat="0.676138 -0.287129 -0.400213 -0.547926" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.047899 0.0177637 0.001" pos="0.0295954 -0.561275 0.607105" quat="0.440704 -0.441461 0.07531 -0.777959" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.10816 0.0326864 0.001" pos="-0.0804694 -0.486205 0.573932" quat="0.0498448 -0.0813188 -0.684734 0.722525" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.111492 0.0412794 0.001" pos="0.0907417 -0.441747 0.707991" quat="0.575396 0.0715549 -0.166558 0.797532" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0532695 0.0237772 0.001" pos="0.140612 -0.343192 0.643022" quat="0.927178 -0.0436472 0.0015867 0.372066" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.121241 0.0484749 0.001" pos="-0.27196 -0.57487 0.814488" quat="0.180665 -0.0679862 -0.198378 0.960929" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0515957 0.0183526 0.001" pos="0.159968 -0.546245 0.603758" quat="0.620548 -0.0504465 -0.460285 0.632861" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114896 0.0458818 0.001" pos="-0.211245 -0.477827 0.828887" quat="0.462147 -0.0684369 0.018048 0.883975" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0830519 0.0347916 0.001" pos="0.0397739 -0.544844 0.688346" quat="0.154626 0.140625 -0.538556 0.816256" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.103382 0.0399126 0.001" pos="-0.0124979 -0.590524 0.652672" quat="0.532822 -0.0382201 -0.460262 -0.709083" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.086633 0.0288468 0.001" pos="-0.106969 -0.535256 0.843514" quat="0.487032 0.34383 0.167511 0.785188" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0496631 0.0175397 0.001" pos="-0.159808 -0.635327 0.883556" quat="0.58813 0.005665 -0.40288 -0.701255" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100566 0.0393272 0.001" pos="0.115482 -0.561271 0.64271" quat="0.826608 -0.350019 -0.267768 -0.350009" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.082011 0.0279618 0.001" pos="-0.122243 -0.662499 0.897569" quat="0.748236 0.110564 -0.463768 -0.461344" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.123924 0.0418341 0.001" pos="-0.263631 -0.655385 0.753127" quat="0.072696 0.0422579 -0.388193 -0.917734" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0889052 0.0278992 0.001" pos="0.125329 -0.282071 0.689399" quat="0.932484 -0.146219 0.207146 0.257263" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0521048 0.0215434 0.001" pos="0.0873191 -0.536805 0.613632" quat="0.903002 0.105623 -0.390943 -0.143513" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0665536 0.0236121 0.001" pos="0.0908005 -0.428626 0.707442" quat="0.481729 -0.574582 -0.114615 -0.651657" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.118913 0.0478945 0.001" pos="0.0175691 -0.475369 0.80327" quat="0.77453 -0.126099 -0.143388 -0.603027" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105328 0.0374317 0.001" pos="-0.062219 -0.235939 0.67177" quat="0.904241 -0.0862954 0.0650809 0.413117" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0600491 0.0193069 0.001" pos="0.0528874 -0.324975 0.765867" quat="0.945266 0.216558 -0.0720225 0.233212" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0634418 0.0263275 0.001" pos="-0.0674149 -0.594893 0.790256" quat="0.924028 0.144032 -0.202351 0.290658" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103307 0.0439835 0.001" pos="0.0786927 -0.502445 0.687317" quat="0.372842 -0.555966 -0.329975 -0.665588" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.075274 0.0328375 0.001" pos="-0.0654227 -0.655254 0.838448" quat="0.902517 0.277545 -0.323619 -0.0608526" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0780753 0.0284021 0.001" pos="-0.00908825 -0.443456 0.77144" quat="0.671588 -0.261838 -0.00442086 -0.693102" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.080432 0.0266061 0.001" pos="-0.230799 -0.567481 0.837494" quat="0.0836819 -0.0458305 -0.171799 0.980501" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0837431 0.0374852 0.001" pos="0.149407 -0.628404 0.727759" quat="0.505611 -0.462243 0.1913 -0.702918" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0600682 0.020175 0.001" pos="0.242246 -0.631722 0.51326" quat="0.728088 0.597533 0.004847 -0.335883" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.101725 0.0414767 0.001" pos="-0.134247 -0.731644 0.872892" quat="0.617578 -0.415508 0.116849 -0.657493" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.104992 0.0377176 0.001" pos="-0.0872727 -0.259362 0.781863" quat="0.382269 0.221168 0.328802 0.834772" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.116008 0.0439626 0.001" pos="0.204316 -0.466252 0.512228" quat="0.861088 -0.450757 0.144577 0.185588" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116738 0.0378246 0.001" pos="0.247733 -0.496218 0.593706" quat="0.887836 -0.401727 -0.0234021 0.223194" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0473927 0.0190137 0.001" pos="0.208038 -0.636942 0.585292" quat="0.744306 0.353716 -0.530207 -0.199433" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.10135 0.0335858 0.001" pos="-0.147653 -0.699737 0.869331" quat="0.378631 -0.198655 -0.0979376 -0.898656" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.114714 0.045233 0.001" pos="-0.042902 -0.282378 0.742476" quat="0.912197 0.176303 -0.212051 0.303065" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0714738 0.0264463 0.001" pos="0.0892876 -0.312693 0.665167" quat="0.912921 0.270544 0.282806 0.115768" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0692496 0.0257929 0.001" pos="0.0678363 -0.361463 0.756361" quat="0.985315 -0.0759383 -0.149104 -0.0340065" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.105827 0.0353863 0.001" pos="-0.0184335 -0.438458 0.672427" quat="0.16629 -0.215373 0.0502348 -0.960957" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0813997 0.0335438 0.001" pos="0.016843 -0.415809 0.717293" quat="0.212265 -0.277304 -0.0166636 -0.936893" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0793985 0.0295497 0.001" pos="0.0336607 -0.447331 0.685976" quat="0.410294 -0.24867 -0.298917 -0.824907" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121829 0.0491549 0.001" pos="-0.0116225 -0.616008 0.636453" quat="0.5165 -0.158386 -0.290362 -0.78983" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0501615 0.0182175 0.001" pos="-0.213795 -0.735898 0.774606" quat="0.549678 0.149499 0.0360931 -0.821098" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.102617 0.0341965 0.001" pos="0.0150761 -0.340204 0.754577" quat="0.916604 -0.165301 -0.298283 -0.208664" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0429832 0.0182534 0.001" pos="0.015276 -0.364597 0.66313" quat="0.0473314 -0.00588785 -0.127374 0.990707" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0976794 0.0435867 0.001" pos="0.076436 -0.260761 0.630776" quat="0.708628 0.135571 0.342557 0.601765" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.117107 0.0497086 0.001" pos="-0.231716 -0.499561 0.815838" quat="0.352348 -0.0923587 -0.0438539 0.930267" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11941 0.05 0.001" pos="-0.237125 -0.342591 0.783745" quat="0.0883873 -0.360045 -0.0707285 -0.926041" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0726949 0.0323771 0.001" pos="-0.0696144 -0.594087 0.904408" quat="0.948537 -0.0302957 -0.30376 -0.0841949" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.111393 0.0485937 0.001" pos="-0.0490826 -0.389328 0.686673" quat="0.0622547 -0.106619 0.0954768 -0.987745" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0787639 0.0347373 0.001" pos="-0.214092 -0.634195 0.861841" quat="0.295617 0.0139006 -0.39794 -0.868367" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0681008 0.0256384 0.001" pos="0.0515863 -0.339567 0.789078" quat="0.752573 -0.27728 -0.462543 -0.377893" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0929581 0.0339871 0.001" pos="-0.0146832 -0.35478 0.67952" quat="0.0972871 0.0825637 0.188125 0.973821" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.046022 0.0175163 0.001" pos="0.0519317 -0.44782 0.555818" quat="0.525538 0.0896203 0.130511 0.83591" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0590312 0.019722 0.001" pos="-0.0626568 -0.603655 0.768462" quat="0.94219 0.0224855 -0.245598 0.226835" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102074 0.0323221 0.001" pos="-0.152999 -0.511502 0.827267" quat="0.512461 0.439003 0.397232 0.621986" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.109147 0.0480013 0.001" pos="0.171699 -0.483038 0.606497" quat="0.686926 0.122877 -0.0869987 0.710961" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0828328 0.0266633 0.001" pos="0.00664737 -0.23881 0.749806" quat="0.576715 -0.00418006 -0.170693 0.798903" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0532366 0.0220574 0.001" pos="-0.138263 -0.266643 0.652568" quat="0.733241 0.11119 0.477659 0.470995" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.104353 0.0421761 0.001" pos="0.118724 -0.401513 0.4972" quat="0.619774 -0.509652 -0.0474067 0.594885" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.109144 0.0394163 0.001" pos="0.124747 -0.317921 0.646894" quat="0.938783 -0.27766 0.158484 0.128348" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0808745 0.0283234 0.001" pos="-0.0461458 -0.453848 0.582345" quat="0.237365 -0.126737 -0.168408 0.94828" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.10653 0.0351462 0.001" pos="0.142099 -0.34721 0.728089" quat="0.858641 -0.491376 0.00282955 -0.145869" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0403591 0.015 0.001" pos="-0.100037 -0.66732 0.797983" quat="0.861258 0.183579 -0.364018 -0.303355" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.11099 0.0426172 0.001" pos="0.0273728 -0.235806 0.785811" quat="0.809637 0.0950268 -0.0207394 0.578815" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.073264 0.0258806 0.001" pos="0.162313 -0.594369 0.632629" quat="0.147289 -0.650696 -0.151325 -0.729384" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0571629 0.0197136 0.001" pos="0.110968 -0.518272 0.581709" quat="0.933896 0.226807 -0.254537 0.10774" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0613289 0.0226687 0.001" pos="0.00699697 -0.362696 0.631522" quat="0.15771 0.0414409 0.634821 0.755257" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0693757 0.0235981 0.001" pos="-0.00672204 -0.24958 0.680642" quat="0.586904 -0.109272 0.0559054 0.800299" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.08717 0.0278694 0.001" pos="-0.147011 -0.723829 0.83261" quat="0.585815 -0.340196 0.126689 -0.724595" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0802905 0.0338703 0.001" pos="-0.120965 -0.726327 0.818386" quat="0.844233 0.0614663 -0.390794 -0.361625" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.107967 0.0352397 0.001" pos="-0.138942 -0.751112 0.880699" quat="0.44909 -0.724618 0.0808981 -0.516432" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0566593 0.0210861 0.001" pos="-0.215843 -0.643312 0.823779" quat="0.118965 0.0352283 -0.252585 -0.959587" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.118733 0.0411312 0.001" pos="-0.102947 -0.302875 0.818835" quat="0.672515 0.453077 -0.433586 0.392999" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0924984 0.036567 0.001" pos="-0.110224 -0.311951 0.766482" quat="0.216408 0.0489469 -0.133736 0.96586" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0410618 0.015 0.001" pos="-0.194488 -0.324283 0.719522" quat="0.152774 -0.189916 -0.510304 -0.824731" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0609184 0.0272429 0.001" pos="0.169149 -0.531166 0.565574" quat="0.717174 -0.00437188 -0.295798 0.630988" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.094623 0.0333335 0.001" pos="0.142723 -0.660436 0.660229" quat="0.749274 0.0958922 -0.227137 -0.614656" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.100354 0.0406199 0.001" pos="0.168148 -0.35355 0.722966" quat="0.952159 0.0189503 -0.289927 0.0947479" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0947953 0.0407529 0.001" pos="-0.00318557 -0.417681 0.696731" quat="0.138454 -0.227559 -0.00423415 -0.963862" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0704972 0.0239946 0.001" pos="-0.140118 -0.519107 0.776363" quat="0.621471 0.0178497 0.0918299 0.777832" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0528356 0.0199927 0.001" pos="-0.102084 -0.679476 0.859014" quat="0.511155 0.0513979 -0.444424 -0.73387" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0430589 0.0173914 0.001" pos="-0.129536 -0.537829 0.802805" quat="0.688027 -0.040241 -0.0117071 0.724474" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0884832 0.0275427 0.001" pos="0.0769452 -0.378141 0.760614" quat="0.839952 0.338194 -0.419082 -0.0669071" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0767287 0.0321669 0.001" pos="-0.237552 -0.71835 0.729956" quat="0.198479 0.328824 -0.291889 -0.875946" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.138042 -0.315561 0.3" quat="0.969448 0 0 -0.245299" material="board"/>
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
    <body name="avocado" pos="-0.0280418 -0.355561 0.57405" quat="0.988951 0.0184322 0.147092 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.017721 0.017721 0.0177227" pos="0 0 -0.00589004" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0120441 0.0120441 0.0158669" pos="0 0 0.00774581" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0216127 -0.000727906 -0.00150916 0.046354" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000727906 -0.00150916 0.046354 -0.00291162 -0.00603664 0.0710953" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00291162 -0.00603664 0.0710953 -0.00655116 -0.0135824 0.0958365" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0145849 -0.0491403 0.558495" xyaxes="-0.990462 0.137785 0 0.00691914 0.049738 0.998738" fovy="69.4"/>
  </worldbody>
</mujoco>
