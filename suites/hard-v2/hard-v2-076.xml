<mujoco model="hard-v2-076">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300565" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300565 0.0721071 -0.582466 0.451689" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0721071 -0.582466 0.451689 0.112019 -0.557254 0.555993" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.112019 -0.557254 0.555993 0.141664 -0.581425 0.618353" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.112019 -0.557254 0.555993 0.131028 -0.568235 0.627288" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.112019 -0.557254 0.555993 0.128254 -0.507975 0.631152" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0721071 -0.582466 0.451689 0.0961327 -0.632818 0.554271" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0961327 -0.632818 0.554271 0.0937591 -0.691046 0.609424" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0961327 -0.632818 0.554271 0.146036 -0.665423 0.600586" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.300565 -0.00625319 -0.446237 0.516385" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.00625319 -0.446237 0.516385 -0.0975442 -0.3587 0.633972" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0975442 -0.3587 0.633972 -0.116869 -0.27141 0.690797" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0975442 -0.3587 0.633972 -0.165818 -0.273983 0.660865" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.00625319 -0.446237 0.516385 -0.0554171 -0.358797 0.619421" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0554171 -0.358797 0.619421 -0.0456857 -0.302219 0.691049" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0554171 -0.358797 0.619421 -0.105432 -0.275132 0.651373" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0554171 -0.358797 0.619421 -0.0546675 -0.305625 0.689001" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.00625319 -0.446237 0.516385 0.0366624 -0.439467 0.660989" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0366624 -0.439467 0.660989 0.0606834 -0.374987 0.746879" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0366624 -0.439467 0.660989 0.00805556 -0.403942 0.765278" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0366624 -0.439467 0.660989 0.0902559 -0.405862 0.749827" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.300565 -0.0706061 -0.549868 0.455713" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0706061 -0.549868 0.455713 -0.137344 -0.498221 0.573859" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.137344 -0.498221 0.573859 -0.168357 -0.416941 0.630397" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.137344 -0.498221 0.573859 -0.198986 -0.506091 0.654585" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.137344 -0.498221 0.573859 -0.151688 -0.474069 0.670633" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0706061 -0.549868 0.455713 -0.0868845 -0.548493 0.588074" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.0868845 -0.548493 0.588074 -0.0680078 -0.531945 0.678292" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0868845 -0.548493 0.588074 -0.100384 -0.506099 0.682473" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.0140915 -0.411438 0.743273 -0.0347485 -0.371078 0.716128" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0474884 0.0185472 0.001" pos="-0.013649 -0.265637 0.668732" quat="0.868377 -0.273319 -0.00465569 0.413759" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0500135 0.0187278 0.001" pos="0.0344888 -0.696736 0.635528" quat="-0.0567323 -0.202362 0.458363 -0.863559" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0471249 0.0166777 0.001" pos="0.180921 -0.598954 0.612327" quat="0.96119 0.0381534 0.0216161 -0.272379" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0460045 0.015 0.001" pos="-0.20615 -0.288452 0.624366" quat="-0.0338386 -0.269605 -0.119981 0.954868" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.107494 0.0433747 0.001" pos="-0.109312 -0.18411 0.69995" quat="0.721484 0.398219 0.0615518 0.563111" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0410945 0.0172043 0.001" pos="-0.146012 -0.286209 0.681288" quat="0.0143474 -0.309865 0.0475667 -0.949482" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0737593 0.0224957 0.001" pos="-0.198804 -0.242422 0.674556" quat="0.163632 -0.103173 -0.0759632 0.978166" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0652517 0.0229918 0.001" pos="-0.0639552 -0.604076 0.713234" quat="0.56192 -0.457706 0.158712 -0.670493" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0642781 0.0229429 0.001" pos="-0.146547 -0.57071 0.677904" quat="0.350927 -0.21583 -0.144122 -0.89972" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0788269 0.0336688 0.001" pos="-0.0163578 -0.242823 0.628593" quat="0.785162 -0.242269 0.072416 0.565316" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0785766 0.0297047 0.001" pos="-0.062138 -0.510348 0.650974" quat="0.956932 -0.112033 -0.227775 -0.140883" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0860105 0.0314718 0.001" pos="0.149483 -0.40645 0.773159" quat="0.890188 -0.399668 -0.11261 -0.187485" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0425086 0.0168049 0.001" pos="-0.152109 -0.269229 0.620543" quat="0.114247 -0.256471 0.12377 0.951762" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0633364 0.0259111 0.001" pos="0.0604382 -0.494725 0.668058" quat="0.224385 0.129612 -0.623911 0.737284" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.113192 0.0464455 0.001" pos="-0.0690585 -0.622229 0.712522" quat="0.401809 -0.65434 0.154078 -0.62181" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0989108 0.0337348 0.001" pos="0.172081 -0.379937 0.75345" quat="0.957482 -0.282839 -0.0542773 -0.0168568" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0886381 0.0339265 0.001" pos="-0.0236284 -0.24261 0.610053" quat="0.7755 -0.176358 0.121206 0.593975" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0417021 0.015 0.001" pos="0.135567 -0.51295 0.62392" quat="0.743338 0.211027 -0.0687969 0.631017" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117951 0.0422991 0.001" pos="-0.175593 -0.579535 0.732884" quat="0.21791 -0.242558 -0.141348 -0.93472" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100276 0.0448464 0.001" pos="0.023455 -0.496547 0.662301" quat="0.101034 0.231747 0.0342662 0.966908" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0781792 0.0328699 0.001" pos="-0.130029 -0.322145 0.706159" quat="-0.0112904 0.266321 0.154953 0.951281" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121969 0.05 0.001" pos="-0.0599109 -0.549457 0.734819" quat="0.897671 -0.15869 -0.231258 -0.339888" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0638609 0.0250841 0.001" pos="0.022056 -0.269152 0.674794" quat="0.961784 0.096998 0.0934327 0.238398" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100818 0.0430851 0.001" pos="-0.0942578 -0.358028 0.771957" quat="0.316239 -0.446898 -0.164042 -0.820589" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0806147 0.0348358 0.001" pos="-0.0989648 -0.252356 0.62531" quat="0.473646 -0.214418 -0.0665866 0.851616" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.103215 0.0338278 0.001" pos="0.0716959 -0.664954 0.660454" quat="0.491349 -0.0873257 -0.133309 -0.856259" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0919564 0.0388961 0.001" pos="-0.00297557 -0.480084 0.718172" quat="0.969539 -0.123937 -0.185139 0.101769" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0644776 0.0196183 0.001" pos="-0.0289576 -0.597285 0.691747" quat="0.81226 -0.316778 0.00179278 -0.489777" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0823588 0.0290589 0.001" pos="-0.0187827 -0.456285 0.70087" quat="0.924536 -0.253594 -0.16563 0.231278" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0921331 0.0352983 0.001" pos="0.0343399 -0.255939 0.669083" quat="0.936664 0.196653 0.0964787 0.273275" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123283 0.040536 0.001" pos="-0.167783 -0.328831 0.784658" quat="0.15704 -0.504736 -0.173693 -0.83091" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.107617 0.0454057 0.001" pos="0.047929 -0.326876 0.748604" quat="0.850979 -0.440935 -0.210955 -0.192115" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.047285 0.0198234 0.001" pos="0.111225 -0.666289 0.65937" quat="0.714946 0.355614 -0.442045 0.40864" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.1079 0.047216 0.001" pos="0.0510528 -0.56025 0.689595" quat="0.863198 0.489151 -0.0975482 -0.0781301" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0983021 0.0365854 0.001" pos="0.07439 -0.435234 0.565178" quat="0.552286 0.0102518 0.183281 0.813193" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0410885 0.0175325 0.001" pos="-0.148473 -0.506727 0.644877" quat="0.148564 -0.0188661 -0.16872 0.974221" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0488795 0.0163284 0.001" pos="-0.126453 -0.314621 0.727061" quat="0.412839 -0.43418 -0.501474 -0.624161" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116114 0.0440278 0.001" pos="0.0662557 -0.743124 0.6446" quat="0.469842 -0.302222 -0.054681 -0.827599" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.050519 0.0195284 0.001" pos="0.0505432 -0.643512 0.620472" quat="0.0018583 0.398048 0.182484 0.89903" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.123423 0.05 0.001" pos="0.128419 -0.455665 0.826963" quat="0.816077 -0.30797 -0.27185 -0.406536" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0440031 0.0159167 0.001" pos="-0.177314 -0.24009 0.613957" quat="0.634085 -0.0227326 0.609879 0.474833" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.117126 0.0388673 0.001" pos="0.0986596 -0.274381 0.739857" quat="0.72827 0.0377518 0.0869866 0.678698" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0494048 0.0198938 0.001" pos="0.144015 -0.642959 0.605185" quat="0.653533 0.335401 -0.238338 -0.635292" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0655803 0.0232911 0.001" pos="-0.0556055 -0.45586 0.664535" quat="0.682071 -0.363841 -0.313637 0.55139" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0455606 0.0189318 0.001" pos="0.0796201 -0.581045 0.656626" quat="0.166878 -0.218439 -0.229155 -0.933769" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0515979 0.0201961 0.001" pos="-0.0933016 -0.574637 0.683903" quat="0.665351 -0.251868 -0.264045 -0.651269" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.117624 0.0393387 0.001" pos="0.186383 -0.766618 0.563158" quat="0.91628 0.0864349 0.100034 -0.378091" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0539335 0.0189458 0.001" pos="-0.131772 -0.402241 0.568694" quat="0.793119 -0.13072 0.197749 0.561043" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0733307 0.0274271 0.001" pos="0.0583595 -0.531828 0.669358" quat="0.125638 -0.336172 -0.162519 -0.919125" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.12215 0.05 0.001" pos="-0.141155 -0.418858 0.729929" quat="0.780953 -0.173906 -0.532007 0.277194" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.100786 0.0305423 0.001" pos="0.097356 -0.425908 0.835629" quat="0.878214 0.338183 -0.337477 0.021947" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101854 0.0433029 0.001" pos="-0.00611395 -0.498821 0.832002" quat="0.40427 -0.525297 0.222671 -0.714875" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0982045 0.0327052 0.001" pos="-0.0502378 -0.436536 0.692538" quat="0.945847 0.211277 -0.116731 0.217047" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0922125 0.0297434 0.001" pos="-0.157365 -0.564503 0.721865" quat="0.192143 -0.239096 -0.158766 -0.93846" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0668008 0.0254923 0.001" pos="-0.249054 -0.455994 0.620265" quat="0.318914 -0.0830941 0.0617992 0.942109" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0899783 0.0379591 0.001" pos="-0.0315651 -0.337407 0.748432" quat="0.273796 0.130441 0.0175015 0.952741" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0507621 0.0167452 0.001" pos="0.134267 -0.451359 0.750251" quat="0.911301 -0.217584 0.0013699 -0.349551" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0900502 0.0282046 0.001" pos="-0.132113 -0.564696 0.69581" quat="0.833022 -0.0752194 -0.38713 -0.388003" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0888631 0.0307538 0.001" pos="-0.253977 -0.457414 0.677508" quat="0.0870389 -0.00239466 -0.405312 0.910023" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0876852 0.0368539 0.001" pos="0.0342486 -0.539462 0.683892" quat="0.972842 0.226916 -0.0349053 -0.0294812" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0591969 0.0224998 0.001" pos="-0.0334129 -0.371778 0.71091" quat="0.75856 -0.214811 -0.428415 -0.441478" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102597 0.0364548 0.001" pos="-0.188451 -0.265268 0.576465" quat="0.0214781 -0.330606 -0.256377 0.908025" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.105624 0.03639 0.001" pos="-0.140539 -0.240911 0.548561" quat="0.261771 -0.477286 -0.0415092 0.837825" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120444 0.0389922 0.001" pos="-0.0204478 -0.378953 0.792096" quat="0.757778 -0.229158 -0.418782 -0.444837" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.119006 0.0419124 0.001" pos="0.0835373 -0.267999 0.696785" quat="0.991122 -0.010245 -0.0249855 0.130184" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0798829 0.0348828 0.001" pos="0.150773 -0.676764 0.68391" quat="0.879931 -0.161756 -0.446704 0.00341287" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0759397 0.0333577 0.001" pos="-0.181192 -0.388126 0.666991" quat="0.580657 0.0248926 0.0692385 0.810817" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.10714 0.036642 0.001" pos="-0.0741346 -0.212854 0.618684" quat="0.642805 0.09056 0.382814 0.657308" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101738 0.0377906 0.001" pos="0.0660578 -0.304532 0.718468" quat="0.96388 -0.22818 -0.134696 -0.0269664" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.119426 0.0470284 0.001" pos="0.191709 -0.377906 0.747463" quat="0.929572 0.36598 -0.0310874 0.0314313" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0473847 0.0191849 0.001" pos="-0.0379471 -0.535909 0.65635" quat="0.928832 -0.270335 -0.230218 -0.105781" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.102105 0.0389874 0.001" pos="-0.247564 -0.534141 0.642728" quat="0.136446 -0.192666 0.398568 -0.886231" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.06082 0.0197275 0.001" pos="-0.184158 -0.282866 0.705963" quat="-0.0270241 0.17625 0.339778 0.923448" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100683 0.0358884 0.001" pos="-0.206929 -0.261172 0.59765" quat="-0.0542062 -0.241616 -0.443024 0.861634" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109986 0.0423375 0.001" pos="-0.0430346 -0.235975 0.582186" quat="0.741006 8.71523e-05 0.256848 0.620434" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0489938 0.0185432 0.001" pos="0.0414772 -0.715694 0.58941" quat="0.263465 0.13735 -0.18004 -0.937713" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0500724 0.0176431 0.001" pos="0.116372 -0.432224 0.67278" quat="0.991297 0.0402511 0.12173 -0.0298775" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0827216 0.0347163 0.001" pos="0.153092 -0.354163 0.731837" quat="0.987304 -0.0781877 0.0382097 0.132882" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.050838 0.0187602 0.001" pos="-0.0682781 -0.279952 0.586972" quat="0.684612 -0.264949 0.241827 0.63453" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0550109 0.0206686 0.001" pos="-0.256712 -0.518689 0.620453" quat="0.128111 0.178346 0.158705 -0.962597" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0422259 0.0177601 0.001" pos="-0.146273 -0.529843 0.673599" quat="0.716346 0.0180032 -0.369747 -0.591448" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0712559 0.0252028 0.001" pos="-0.0318082 -0.455269 0.694868" quat="0.815309 0.48248 0.093125 0.306288" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0863386 0.0313999 0.001" pos="0.169258 -0.50169 0.674482" quat="0.666616 0.437915 -0.0193835 0.602891" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.11919 0.0383059 0.001" pos="0.00482205 -0.486837 0.656064" quat="0.216771 0.120922 -0.3944 0.884781" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0757102 0.0329507 0.001" pos="-0.0427961 -0.382484 0.724238" quat="0.674584 -0.307977 -0.394154 -0.54289" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0517768 0.022149 0.001" pos="-0.0448621 -0.256382 0.648398" quat="0.746745 -0.130529 0.140891 0.636777" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0453708 0.0201363 0.001" pos="-0.0859172 -0.550345 0.718052" quat="0.599083 -0.503682 -0.0549129 -0.619991" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0548324 0.0186415 0.001" pos="0.0754954 -0.537662 0.656411" quat="0.138177 -0.374259 -0.0690299 -0.91437" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103804 0.0417525 0.001" pos="-0.254268 -0.526028 0.676637" quat="0.229869 -0.0449999 -0.324256 -0.916512" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0851847 0.0380481 0.001" pos="-0.0400255 -0.213993 0.651236" quat="0.752882 -0.0790176 0.184554 0.626789" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0842498 0.0358751 0.001" pos="0.00157955 -0.705499 0.599378" quat="0.173158 0.0408613 -0.4467 -0.876816" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.105183 0.0427555 0.001" pos="-0.178169 -0.44319 0.618701" quat="0.383751 -0.0387665 0.09532 0.917685" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.112527 0.0490367 0.001" pos="0.259007 -0.664972 0.54142" quat="0.960606 -0.141995 0.236059 0.0367331" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0792902 0.0246839 0.001" pos="0.0780409 -0.441876 0.800603" quat="0.754738 -0.236922 -0.388997 -0.472143" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0534641 0.0204237 0.001" pos="-0.182656 -0.425179 0.696843" quat="0.221421 -0.588683 -0.182087 -0.755824" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0945142 0.0297086 0.001" pos="0.169669 -0.745157 0.536437" quat="0.671651 0.472774 -0.0557429 -0.567681" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.102088 0.0459372 0.001" pos="-0.159224 -0.253081 0.69309" quat="0.228674 0.0349655 0.0719812 0.970208" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0963283 0.0359197 0.001" pos="0.0343817 -0.455338 0.640018" quat="0.269685 0.129992 0.116062 0.947049" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0505912 0.0199924 0.001" pos="0.15948 -0.619405 0.563571" quat="0.822014 0.306128 -0.0126506 -0.480019" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0775084 0.0282026 0.001" pos="0.121458 -0.32131 0.728966" quat="0.805868 -0.138645 0.0411326 0.574163" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0883759 0.0394048 0.001" pos="-0.0553568 -0.469095 0.699808" quat="0.954683 0.214618 -0.188944 0.0825766" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0517921 0.018892 0.001" pos="0.197259 -0.559604 0.627668" quat="0.808099 -0.585471 -0.040289 0.0507594" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124137 0.0403381 0.001" pos="0.253002 -0.604571 0.551639" quat="0.958551 -0.19569 0.0735682 0.193581" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.10759 0.0395135 0.001" pos="0.160376 -0.421293 0.793846" quat="0.810936 -0.50798 -0.107012 -0.269975" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0898194 0.0328659 0.001" pos="0.0991454 -0.420385 0.803685" quat="0.883882 0.35217 -0.299335 0.0716091" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0742585 0.0295839 0.001" pos="-0.0145744 -0.338412 0.777954" quat="0.173419 0.219896 0.189542 0.941088" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0585778 0.0237832 0.001" pos="-0.112691 -0.350584 0.69212" quat="0.214651 -0.250172 -0.365763 -0.870377" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124061 0.0422961 0.001" pos="-0.00486398 -0.406154 0.688053" quat="0.845453 -0.356874 -0.183263 0.352511" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0627146 0.026924 0.001" pos="-0.0328562 -0.366943 0.722627" quat="0.775567 -0.103759 -0.493235 -0.380065" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.083689 0.0305667 0.001" pos="-0.200385 -0.282377 0.730704" quat="-0.0686856 0.241467 0.291497 0.923041" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.111054 0.040586 0.001" pos="-0.203086 -0.395654 0.714401" quat="0.580824 0.378891 0.0538201 0.718462" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0448247 0.0169621 0.001" pos="0.0161975 -0.340153 0.737717" quat="0.391902 -0.0229943 -0.0947471 0.914826" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0564174 0.0186997 0.001" pos="0.144755 -0.393574 0.709155" quat="0.972473 -0.085568 0.15792 0.148443" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0882424 0.0381091 0.001" pos="-0.154113 -0.362597 0.549552" quat="0.602773 -0.38931 0.0367516 0.695523" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0627866 0.0222684 0.001" pos="-0.116497 -0.288199 0.715086" quat="0.0346778 0.218072 0.374653 0.900487" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0913563 0.0304296 0.001" pos="0.222233 -0.467279 0.609804" quat="0.948747 0.218828 0.120236 0.193745" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.08517 0.0312484 0.001" pos="-0.0607579 -0.475287 0.712635" quat="0.973859 -0.0740303 -0.213573 -0.0224798" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0891949 0.0363206 0.001" pos="0.14331 -0.332183 0.704618" quat="0.887861 -0.0323419 0.163849 0.428732" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.100971 0.0423458 0.001" pos="-0.280406 -0.446036 0.60674" quat="0.263374 -0.126029 0.00874483 0.956386" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.102778 0.0412427 0.001" pos="-0.132331 -0.226892 0.656319" quat="0.413128 0.00371614 0.255643 0.874047" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0831508 0.0270035 0.001" pos="-0.249158 -0.466288 0.679158" quat="0.0389952 0.0441429 0.0161989 0.998132" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.10822 0.0353959 0.001" pos="-0.0300405 -0.186364 0.670517" quat="0.770042 -0.509278 -0.131855 0.360951" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.101531 0.0308232 0.001" pos="0.193752 -0.394068 0.703794" quat="0.985561 -0.0107737 0.153596 0.0704428" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0813702 0.0296854 0.001" pos="-0.229867 -0.285121 0.598198" quat="0.132681 -0.286423 0.320642 0.893054" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0732121 0.0311157 0.001" pos="0.0852186 -0.662807 0.691685" quat="0.397724 0.541371 -0.235107 0.702466" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0413465 0.015 0.001" pos="0.183108 -0.691787 0.567631" quat="0.898437 0.159207 0.266821 -0.310276" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0442316 0.015 0.001" pos="-0.132907 -0.241661 0.682502" quat="0.675622 -0.455676 -0.515399 0.265062" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0612113 0.0196785 0.001" pos="0.0276401 -0.706835 0.584452" quat="0.175253 0.173511 -0.561878 -0.789603" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.121951 0.0390672 0.001" pos="-0.281728 -0.384979 0.570759" quat="0.11689 -0.22844 -0.267879 0.928651" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0425898 0.0180545 0.001" pos="0.181093 -0.51311 0.614372" quat="0.936812 -0.342797 -0.0440649 0.0541456" material="leaf"/>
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
    <body name="avocado" pos="0.000554167 -0.362535 0.606946" quat="0.987752 0.069103 -0.139896 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205501 0.0205501 0.0325736" pos="0 0 -0.00229212" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0188151 0.0188151 0.0318515" pos="0 0 0.0030143" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0328658 -0.000397965 0.000791843 0.0601732" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000397965 0.000791843 0.0601732 -0.00159186 0.00316737 0.0874807" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00159186 0.00316737 0.0874807 -0.00358168 0.00712658 0.114788" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0412049 -0.0333624 0.598903" xyaxes="-0.997525 0.0703093 0 0.00374481 0.0531302 0.998581" fovy="69.4"/>
  </worldbody>
</mujoco>
