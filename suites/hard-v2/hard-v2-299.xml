<mujoco model="hard-v2-299">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.327867" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.327867 -0.137899 -0.468644 0.557785" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.137899 -0.468644 0.557785 -0.186339 -0.388079 0.708554" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.186339 -0.388079 0.708554 -0.209162 -0.378363 0.83621" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.186339 -0.388079 0.708554 -0.186027 -0.337752 0.758868" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.137899 -0.468644 0.557785 -0.178969 -0.411339 0.718935" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.178969 -0.411339 0.718935 -0.179291 -0.354884 0.803795" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.178969 -0.411339 0.718935 -0.177437 -0.345058 0.782138" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.137899 -0.468644 0.557785 -0.167504 -0.433472 0.763963" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.167504 -0.433472 0.763963 -0.159428 -0.421391 0.892601" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.167504 -0.433472 0.763963 -0.162555 -0.436251 0.890694" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.327867 -0.0279099 -0.576867 0.444283" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="-0.0279099 -0.576867 0.444283 -0.0566307 -0.680332 0.468944" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0566307 -0.680332 0.468944 -0.114446 -0.721113 0.475704" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0566307 -0.680332 0.468944 -0.115336 -0.72454 0.490903" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0279099 -0.576867 0.444283 -0.0271201 -0.618963 0.531716" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0271201 -0.618963 0.531716 -0.059289 -0.645497 0.575883" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0271201 -0.618963 0.531716 -0.0450703 -0.631633 0.604381" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0279099 -0.576867 0.444283 -0.0261675 -0.64223 0.524029" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0261675 -0.64223 0.524029 -0.0150124 -0.681583 0.594844" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0261675 -0.64223 0.524029 -0.02342 -0.71104 0.540884" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.327867 0.0593452 -0.640153 0.566787" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0593452 -0.640153 0.566787 0.0528121 -0.679325 0.734967" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0528121 -0.679325 0.734967 0.0605173 -0.75465 0.833135" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0528121 -0.679325 0.734967 0.080296 -0.661226 0.838215" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0528121 -0.679325 0.734967 0.0835109 -0.685917 0.857951" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0593452 -0.640153 0.566787 0.165698 -0.669403 0.698772" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.165698 -0.669403 0.698772 0.195257 -0.650785 0.812153" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.165698 -0.669403 0.698772 0.227293 -0.656155 0.793993" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.165698 -0.669403 0.698772 0.260709 -0.700876 0.758335" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0593452 -0.640153 0.566787 0.197432 -0.690974 0.711368" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.197432 -0.690974 0.711368 0.296925 -0.790426 0.777802" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.197432 -0.690974 0.711368 0.300679 -0.756635 0.788362" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.327867 0.0853011 -0.510867 0.586976" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0853011 -0.510867 0.586976 0.205596 -0.410475 0.725148" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.205596 -0.410475 0.725148 0.323723 -0.392998 0.811958" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.205596 -0.410475 0.725148 0.221055 -0.371204 0.827014" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.205596 -0.410475 0.725148 0.280033 -0.35156 0.751453" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0853011 -0.510867 0.586976 0.243917 -0.501659 0.711336" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.243917 -0.501659 0.711336 0.341671 -0.550142 0.773746" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.243917 -0.501659 0.711336 0.388648 -0.512455 0.764241" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.243917 -0.501659 0.711336 0.317084 -0.447135 0.820358" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0853011 -0.510867 0.586976 0.218829 -0.466929 0.747663" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.218829 -0.466929 0.747663 0.344238 -0.422215 0.811892" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.218829 -0.466929 0.747663 0.302909 -0.392331 0.823487" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.218829 -0.466929 0.747663 0.321553 -0.40971 0.825744" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.012" fromto="0.01 -0.5 0.327867 0.033019 -0.460237 0.455223" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.033019 -0.460237 0.455223 0.00774479 -0.392283 0.532011" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.00774479 -0.392283 0.532011 0.0194753 -0.318093 0.553537" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.00774479 -0.392283 0.532011 -0.00601072 -0.365407 0.599818" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.00774479 -0.392283 0.532011 -0.0174776 -0.371208 0.598908" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="0.033019 -0.460237 0.455223 0.0910142 -0.426366 0.50629" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.0910142 -0.426366 0.50629 0.109109 -0.380834 0.552214" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.0910142 -0.426366 0.50629 0.151668 -0.414534 0.524608" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.004" fromto="0.0910142 -0.426366 0.50629 0.123774 -0.373377 0.521658" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.0069282" fromto="0.033019 -0.460237 0.455223 0.0209369 -0.452033 0.546373" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.00489898" fromto="0.0209369 -0.452033 0.546373 0.00207441 -0.415576 0.594909" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.00489898" fromto="0.0209369 -0.452033 0.546373 -0.00420245 -0.462647 0.614945" material="bark"/>
    <geom name="branch_57" type="capsule" size="0.003" fromto="-0.186254 -0.374319 0.72231 -0.0355529 -0.333353 0.680399" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0570237 0.0214296 0.001" pos="0.267845 -0.661844 0.812001" quat="0.788012 -0.00771197 -0.532673 0.308606" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103828 0.0386987 0.001" pos="0.205076 -0.283295 0.735146" quat="0.681865 -0.132449 -0.0529169 0.717438" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0785136 0.0307617 0.001" pos="-0.0746195 -0.461248 0.903096" quat="0.958398 -0.230015 -0.065342 -0.155875" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0630174 0.0205414 0.001" pos="0.101981 -0.310803 0.480472" quat="0.568423 -0.192934 0.201664 0.773953" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0851731 0.0369099 0.001" pos="0.0468089 -0.697193 0.908424" quat="0.225849 0.620456 0.123286 0.740829" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0402519 0.0160716 0.001" pos="-0.0502522 -0.39266 0.618599" quat="0.31488 -0.0221245 -0.482339 -0.817135" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0800179 0.0277356 0.001" pos="-0.0922884 -0.346331 0.815109" quat="0.870963 -0.436498 -0.216215 -0.0643715" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0964663 0.0377941 0.001" pos="-0.148059 -0.291038 0.866994" quat="0.643966 0.598069 0.180768 0.441525" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0494367 0.0154811 0.001" pos="0.260477 -0.800616 0.787616" quat="0.618301 -0.0367451 -0.181143 -0.763898" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.119599 0.0428456 0.001" pos="0.339531 -0.391822 0.935602" quat="0.725389 -0.0296892 -0.671123 0.150075" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103222 0.0321062 0.001" pos="0.122613 -0.717681 0.877148" quat="0.232242 -0.3726 0.21569 -0.872187" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0607417 0.0262873 0.001" pos="-0.0188034 -0.637027 0.633711" quat="0.822709 0.201893 -0.511595 0.143733" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0488074 0.0163159 0.001" pos="-0.0777745 -0.684067 0.571723" quat="0.193903 -0.140076 0.0303256 -0.970495" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0937125 0.0362984 0.001" pos="0.258046 -0.736197 0.702532" quat="0.935678 -0.0988152 0.0814659 -0.328795" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.114103 0.0414978 0.001" pos="0.435883 -0.465447 0.784355" quat="0.89636 0.277714 0.0489485 0.342079" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102145 0.0398754 0.001" pos="-0.198251 -0.728753 0.408257" quat="-0.00108426 0.382228 -0.0496608 -0.922732" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123219 0.0464185 0.001" pos="0.315192 -0.593846 0.786797" quat="0.741287 0.632756 0.167535 0.148475" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.121236 0.043263 0.001" pos="0.0114585 -0.549282 0.874133" quat="0.496151 -0.0345412 -0.321784 0.805665" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.063292 0.0216762 0.001" pos="-0.159462 -0.512267 0.893853" quat="0.722732 0.0297052 -0.17828 -0.667077" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0425391 0.0161785 0.001" pos="0.055192 -0.711494 0.842022" quat="0.580608 -0.0709713 -0.358113 -0.727745" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0985894 0.0307634 0.001" pos="0.262472 -0.346582 0.91927" quat="0.0247692 0.566913 0.322114 0.757786" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0924152 0.0377218 0.001" pos="0.201926 -0.346418 0.516307" quat="0.958951 -0.150291 0.114342 0.211547" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0978083 0.0328046 0.001" pos="0.400136 -0.613577 0.777174" quat="0.700604 -0.428094 0.184091 -0.540371" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0456663 0.0205415 0.001" pos="-0.180025 -0.379227 0.865883" quat="0.603895 -0.0686401 -0.311684 0.730378" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0935759 0.0396754 0.001" pos="-0.099013 -0.811097 0.427656" quat="0.603076 0.394466 -0.0925784 -0.687113" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.12229 0.0443977 0.001" pos="0.384111 -0.30031 0.762924" quat="0.761021 -0.257023 0.0334899 0.594697" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10086 0.0393059 0.001" pos="-0.129163 -0.445181 0.886798" quat="0.909658 -0.133271 -0.189486 -0.344756" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.07849 0.0285934 0.001" pos="-0.203235 -0.288669 0.821265" quat="0.64575 -0.291352 -0.397609 0.583119" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0985505 0.0412813 0.001" pos="0.224671 -0.473034 0.863649" quat="0.593147 -0.431769 -0.0256898 -0.679038" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0689609 0.0234845 0.001" pos="-0.235818 -0.392008 0.873092" quat="0.207386 0.133104 -0.0192943 0.96897" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111078 0.0459314 0.001" pos="0.257072 -0.727618 0.858676" quat="0.767164 -0.0883877 -0.630349 -0.079417" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101087 0.0446113 0.001" pos="-0.12293 -0.688332 0.62065" quat="0.105721 -0.195663 -0.117068 -0.967902" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0428926 0.0164358 0.001" pos="0.280139 -0.429 0.859123" quat="0.241824 0.374157 -0.119862 0.887221" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0568017 0.0253026 0.001" pos="-0.191556 -0.373674 0.909228" quat="0.456768 0.299766 0.222442 0.807479" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0405193 0.0160322 0.001" pos="0.348793 -0.41318 0.866481" quat="0.576797 0.456432 -0.455487 0.501504" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0809314 0.0318041 0.001" pos="-0.0916554 -0.490054 0.593216" quat="0.136552 0.0964271 -0.179702 -0.969414" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.111248 0.0427738 0.001" pos="-0.00280773 -0.765998 0.893396" quat="0.41441 0.0412914 -0.55818 -0.717631" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0938515 0.0348221 0.001" pos="-0.118473 -0.332537 0.870419" quat="0.851743 0.430491 -0.0765362 0.288709" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0449523 0.019879 0.001" pos="-0.140768 -0.479407 0.85146" quat="0.828237 0.0304411 -0.20634 -0.520117" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0856688 0.0320206 0.001" pos="-0.0830915 -0.311993 0.793962" quat="0.94982 0.257752 -0.0138859 0.176672" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0553142 0.0212085 0.001" pos="-0.0360369 -0.746089 0.48342" quat="0.335951 0.546776 -0.0566917 -0.764826" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0457202 0.0204636 0.001" pos="0.0823669 -0.725991 0.882005" quat="0.824516 0.00968067 -0.484632 0.29191" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0862595 0.0295346 0.001" pos="-0.00317319 -0.797981 0.765975" quat="0.394473 0.218646 -0.217443 -0.865623" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.1054 0.0417001 0.001" pos="-0.161997 -0.253584 0.747979" quat="0.672665 -0.345064 -0.0936821 0.647824" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114886 0.0380819 0.001" pos="0.422699 -0.519922 0.83512" quat="0.954573 -0.0207255 -0.0611252 -0.290904" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0943302 0.0391934 0.001" pos="-0.0824929 -0.3004 0.76571" quat="0.966825 0.0190872 0.0440237 0.250894" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0882522 0.0327343 0.001" pos="0.296807 -0.374981 0.918334" quat="0.0961694 0.616995 0.162304 0.76402" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0505116 0.0202685 0.001" pos="-0.0271812 -0.732471 0.599007" quat="0.617687 -0.302482 -0.460753 -0.560958" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0505999 0.0196011 0.001" pos="0.346288 -0.545502 0.839018" quat="0.711744 0.169134 -0.650456 0.204259" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0524081 0.0211299 0.001" pos="-0.114471 -0.331571 0.781721" quat="0.972294 -0.152258 -0.0844661 0.155972" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0807172 0.0286168 0.001" pos="-0.186187 -0.712915 0.538332" quat="-0.0762933 0.34426 0.317589 0.880228" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0715676 0.0300943 0.001" pos="0.362699 -0.318199 0.792465" quat="0.815961 -0.243574 -0.0184244 0.523965" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0956352 0.032448 0.001" pos="0.291871 -0.600493 0.727827" quat="0.57323 -0.751985 -0.139671 0.293969" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0556029 0.0230271 0.001" pos="0.353368 -0.440267 0.875201" quat="0.623215 -0.475872 -0.395404 -0.478336" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122343 0.0443662 0.001" pos="0.283514 -0.489818 0.896007" quat="0.639328 -0.475716 -0.323322 -0.510311" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.046246 0.0193352 0.001" pos="0.389492 -0.518867 0.756728" quat="0.960624 -0.00613646 0.121472 0.249816" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0518078 0.022002 0.001" pos="-0.0373478 -0.406812 0.628437" quat="0.475474 0.144621 0.0231114 0.867454" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106152 0.0452387 0.001" pos="0.392819 -0.330882 0.748837" quat="0.834824 0.0597309 0.342273 0.427025" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0900187 0.0384742 0.001" pos="-0.0360531 -0.771661 0.870735" quat="-0.0843845 -0.18194 0.741885 -0.639831" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0543393 0.02351 0.001" pos="-0.105545 -0.388481 0.848097" quat="0.954624 -0.0401688 -0.0825113 0.283323" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0516908 0.015858 0.001" pos="0.348312 -0.729336 0.757395" quat="0.963213 -0.147348 0.143007 0.173374" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0745319 0.0277679 0.001" pos="0.393159 -0.484225 0.7846" quat="0.92082 0.185614 0.0360558 -0.341083" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0931298 0.0343213 0.001" pos="0.169908 -0.610944 0.814465" quat="0.800897 0.540998 0.172753 0.189846" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0880444 0.0357356 0.001" pos="0.406633 -0.495882 0.847923" quat="0.87488 -0.193243 -0.104494 -0.431652" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.110937 0.0381381 0.001" pos="-0.034573 -0.755666 0.61203" quat="0.722267 -0.122079 0.04417 -0.67932" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.110261 0.0336971 0.001" pos="0.407781 -0.448016 0.744424" quat="0.916912 0.224616 0.182006 -0.275124" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110547 0.0412258 0.001" pos="0.43487 -0.416839 0.825717" quat="0.825 0.158525 -0.210289 0.500023" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.112579 0.0456153 0.001" pos="0.266708 -0.427707 0.920346" quat="0.625194 0.245865 -0.676636 0.301407" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0947583 0.0403851 0.001" pos="0.27934 -0.332083 0.874907" quat="0.561384 0.363897 -0.254088 0.698474" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11897 0.05 0.001" pos="0.459391 -0.487868 0.659133" quat="0.893208 0.163806 0.418219 0.0209733" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.123556 0.05 0.001" pos="0.339665 -0.292245 0.764405" quat="0.782936 0.0127744 0.245646 0.571407" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0835293 0.0271662 0.001" pos="-0.241352 -0.467724 0.86241" quat="0.566009 -0.127602 -0.0516499 -0.812825" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.043064 0.0170776 0.001" pos="0.0324732 -0.803105 0.817737" quat="0.479515 0.169033 -0.0268801 -0.86068" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0812971 0.0330052 0.001" pos="0.0980837 -0.278728 0.514241" quat="0.95285 0.0152389 0.21751 0.211031" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115417 0.0368322 0.001" pos="0.374896 -0.370273 0.739151" quat="0.881121 -0.137334 0.163106 0.422092" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.103328 0.033026 0.001" pos="0.383064 -0.402209 0.770438" quat="0.973144 -0.0421887 -0.0781015 -0.212393" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0569384 0.0182836 0.001" pos="0.149223 -0.391149 0.809465" quat="-0.0318899 -0.228755 0.155681 -0.960426" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0521941 0.0196615 0.001" pos="-0.221934 -0.41024 0.89877" quat="0.229403 0.0939785 -0.246941 0.936783" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0503931 0.0195679 0.001" pos="0.293986 -0.77448 0.720702" quat="0.77782 0.363783 0.160923 -0.486582" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115805 0.0361779 0.001" pos="0.0924634 -0.730347 0.537552" quat="0.936878 0.266516 -0.0842068 -0.210092" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0658748 0.0208355 0.001" pos="0.305821 -0.471242 0.791333" quat="0.706569 -0.468066 0.171095 -0.502396" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0574754 0.0178081 0.001" pos="0.372842 -0.558006 0.80189" quat="0.718968 -0.342336 -0.215825 -0.565075" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0803412 0.0257161 0.001" pos="-0.143167 -0.346175 0.915197" quat="0.775089 0.0302951 -0.141752 0.615001" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117936 0.0395226 0.001" pos="0.449074 -0.486058 0.760849" quat="0.871325 0.367564 0.0883576 -0.312861" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0658669 0.0288206 0.001" pos="0.156204 -0.674917 0.82741" quat="0.995945 -0.0687939 -0.00415909 0.0578316" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.040744 0.015 0.001" pos="-0.0963434 -0.725984 0.425123" quat="0.513273 0.342475 0.349232 -0.705194" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0858443 0.0264569 0.001" pos="0.0825601 -0.590408 0.890303" quat="0.668133 0.221097 -0.00499381 0.710415" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0835901 0.0252305 0.001" pos="0.159039 -0.704307 0.774873" quat="0.975349 -0.187422 0.0289938 -0.112813" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.118802 0.0492981 0.001" pos="-0.0335222 -0.456695 0.905503" quat="0.948022 -0.291804 -0.0727395 -0.103989" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0750575 0.0242251 0.001" pos="-0.015369 -0.378451 0.633836" quat="0.638666 -0.0174955 -0.310787 0.703712" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10173 0.0333794 0.001" pos="-0.0909876 -0.291709 0.723113" quat="0.892761 0.332546 0.171103 0.251226" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0898071 0.0346549 0.001" pos="0.00346577 -0.780774 0.566485" quat="0.766482 -0.0256589 0.196959 -0.610782" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116563 0.0409353 0.001" pos="0.46167 -0.589563 0.686581" quat="0.880988 -0.0371415 0.348416 -0.317942" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.087272 0.037476 0.001" pos="0.294912 -0.45555 0.871475" quat="0.68152 -0.245354 -0.404406 -0.55838" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0749997 0.0302648 0.001" pos="0.327612 -0.701537 0.844535" quat="0.805683 0.267382 -0.311265 0.427196" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.111806 0.0341313 0.001" pos="-0.0759975 -0.398291 0.810978" quat="0.920397 0.239175 -0.304246 0.0556762" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.107584 0.0348421 0.001" pos="0.0432203 -0.577088 0.667462" quat="0.789694 -0.482072 -0.376373 0.0482978" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0876562 0.0304235 0.001" pos="0.320894 -0.384313 0.843611" quat="0.975701 0.189508 -0.101879 -0.0414173" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.113612 0.03737 0.001" pos="0.106286 -0.810853 0.878284" quat="0.754705 -0.137703 0.0122754 -0.641333" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0774809 0.0250967 0.001" pos="0.196884 -0.391887 0.550965" quat="0.860068 -0.507596 -0.0429095 -0.0280621" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.13196 -0.298724 0.3" quat="0.961473 0 0 -0.274899" material="board"/>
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
    <body name="avocado" pos="-0.0219601 -0.338724 0.572466" quat="0.999484 0.0213466 -0.0240137 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188333 0.0188333 0.0302568" pos="0 0 -0.00157139" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0176392 0.0176392 0.0297617" pos="0 0 0.00206649" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298282 -0.000933513 0.0011095 0.0559298" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000933513 0.0011095 0.0559298 -0.00373405 0.00443799 0.0820314" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00373405 0.00443799 0.0820314 -0.00840162 0.00998548 0.108133" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00287359 0.0253928 0.559193" xyaxes="-0.99672 0.0809328 0 -0.00278422 -0.0342888 0.999408" fovy="69.4"/>
  </worldbody>
</mujoco>
