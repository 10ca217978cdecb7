<mujoco model="hard-v2-105">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336093" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336093 -0.0437136 -0.620432 0.589015" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0437136 -0.620432 0.589015 -0.0528721 -0.746458 0.759671" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0528721 -0.746458 0.759671 -0.0151037 -0.835614 0.845295" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0528721 -0.746458 0.759671 0.00245803 -0.790059 0.898093" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0437136 -0.620432 0.589015 -0.0903129 -0.746834 0.76074" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0903129 -0.746834 0.76074 -0.0830133 -0.770431 0.907494" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0903129 -0.746834 0.76074 -0.160291 -0.83411 0.834116" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.336093 0.0608824 -0.553483 0.454128" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0608824 -0.553483 0.454128 0.054366 -0.551572 0.54119" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.054366 -0.551572 0.54119 0.0261983 -0.531132 0.589505" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.054366 -0.551572 0.54119 0.051753 -0.563535 0.608615" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.054366 -0.551572 0.54119 0.0762803 -0.563307 0.590156" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0608824 -0.553483 0.454128 0.118416 -0.629806 0.496841" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.118416 -0.629806 0.496841 0.131432 -0.693294 0.526494" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.118416 -0.629806 0.496841 0.154581 -0.661986 0.556197" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.336093 0.110219 -0.465649 0.579881" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.110219 -0.465649 0.579881 0.279019 -0.402187 0.683378" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.279019 -0.402187 0.683378 0.294901 -0.384482 0.693394" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.279019 -0.402187 0.683378 0.315404 -0.40722 0.736619" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.279019 -0.402187 0.683378 0.331379 -0.398118 0.701354" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.110219 -0.465649 0.579881 0.229013 -0.452418 0.687074" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.229013 -0.452418 0.687074 0.291527 -0.396247 0.728139" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.229013 -0.452418 0.687074 0.322355 -0.456733 0.720307" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.229013 -0.452418 0.687074 0.273773 -0.405118 0.758148" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.110219 -0.465649 0.579881 0.169749 -0.360762 0.699514" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.336093 0.00267005 -0.433788 0.504111" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.00267005 -0.433788 0.504111 0.0433615 -0.366292 0.604888" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0433615 -0.366292 0.604888 0.0494685 -0.334458 0.622455" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0433615 -0.366292 0.604888 0.0355947 -0.338322 0.649792" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.00267005 -0.433788 0.504111 0.00739513 -0.434292 0.630278" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.00739513 -0.434292 0.630278 0.0557747 -0.413672 0.712933" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.00739513 -0.434292 0.630278 -0.0246165 -0.419533 0.70172" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.336093 -0.0845267 -0.52181 0.546385" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0845267 -0.52181 0.546385 -0.0779585 -0.491215 0.712918" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0779585 -0.491215 0.712918 -0.0561643 -0.494937 0.828024" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0779585 -0.491215 0.712918 -0.052871 -0.411771 0.814035" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0845267 -0.52181 0.546385 -0.217568 -0.527472 0.66755" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.217568 -0.527472 0.66755 -0.310109 -0.46825 0.729206" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.217568 -0.527472 0.66755 -0.329193 -0.5333 0.719815" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.217568 -0.527472 0.66755 -0.263684 -0.47729 0.781946" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="-0.0845267 -0.52181 0.546385 -0.0874557 -0.453648 0.678526" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0874557 -0.453648 0.678526 -0.13185 -0.38478 0.761787" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0874557 -0.453648 0.678526 -0.063668 -0.407893 0.755916" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0874557 -0.453648 0.678526 -0.140165 -0.404195 0.764959" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="0.0369154 -0.343079 0.642156 -0.0327384 -0.347843 0.633076" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113208 0.0349749 0.001" pos="-0.0123836 -0.333798 0.725898" quat="0.825303 -0.107017 0.179071 0.524744" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0969481 0.0427027 0.001" pos="0.126886 -0.350037 0.710612" quat="0.85286 0.42065 -0.293449 0.0978337" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0504972 0.0212009 0.001" pos="-0.287125 -0.428569 0.748649" quat="0.50553 -0.130533 0.0451556 0.851682" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0463002 0.0165797 0.001" pos="-0.286479 -0.425995 0.760615" quat="0.530299 -0.122668 0.0511382 0.837329" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0609708 0.0256547 0.001" pos="-0.010374 -0.598255 0.58278" quat="0.271602 -0.0924154 0.113175 -0.951253" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0755176 0.0326528 0.001" pos="0.361985 -0.427939 0.649903" quat="0.903814 -0.0322021 0.384706 0.184621" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0488251 0.0205254 0.001" pos="0.354127 -0.445465 0.669239" quat="0.8593 -0.285403 0.363243 0.219553" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102249 0.040798 0.001" pos="0.154369 -0.467333 0.690276" quat="0.941431 0.247345 -0.00660844 -0.229096" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0949136 0.0355616 0.001" pos="0.101305 -0.510859 0.663566" quat="0.867463 -0.269482 -0.418082 -0.00972309" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0951091 0.0374085 0.001" pos="0.0450448 -0.908927 0.789336" quat="0.866293 0.150559 0.219894 -0.422511" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0995447 0.0388549 0.001" pos="-0.17249 -0.419041 0.797012" quat="0.917146 0.0982681 -0.161952 0.350655" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0642701 0.0248749 0.001" pos="-0.117249 -0.361936 0.720912" quat="0.473839 0.0752102 0.135675 0.866841" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0544651 0.0176346 0.001" pos="0.365077 -0.476604 0.669264" quat="0.838972 0.321921 0.324692 -0.295074" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.11633 0.0429245 0.001" pos="-0.0094477 -0.67078 0.944401" quat="0.815813 0.341003 -0.020431 0.466635" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0645671 0.0196651 0.001" pos="-0.0182268 -0.531619 0.612682" quat="0.181444 0.150985 0.0235785 0.971455" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0877439 0.0321671 0.001" pos="-0.0824924 -0.41559 0.844673" quat="0.826348 -0.270643 -0.456396 -0.188692" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0771144 0.0237346 0.001" pos="-0.0474105 -0.495572 0.550809" quat="0.186321 -0.21376 -0.14474 0.947967" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0598549 0.018377 0.001" pos="-0.207714 -0.440444 0.815307" quat="0.862215 -0.361167 -0.321588 0.150744" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0757201 0.0270341 0.001" pos="0.291024 -0.357263 0.651029" quat="0.723198 -0.351002 0.176665 0.567953" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0515348 0.0184795 0.001" pos="0.00406945 -0.38066 0.799311" quat="0.898013 0.348531 0.194898 0.184701" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0472141 0.015303 0.001" pos="0.202056 -0.648593 0.520729" quat="0.953781 -0.278351 0.104055 0.0446755" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120437 0.0417489 0.001" pos="0.081492 -0.396609 0.821767" quat="0.986317 0.152362 -0.0197064 0.0597941" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0534084 0.0208593 0.001" pos="-0.0887537 -0.386024 0.810298" quat="0.878412 0.121195 -0.45077 0.102524" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100158 0.0402928 0.001" pos="-0.0742368 -0.51825 0.721144" quat="0.503717 0.0884064 -0.402609 -0.759183" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.10301 0.0444618 0.001" pos="0.0493739 -0.309746 0.661106" quat="0.74146 -0.205956 -0.151088 0.620477" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120035 0.043767 0.001" pos="0.0199056 -0.826578 0.788616" quat="0.725147 0.61629 -0.238583 -0.193461" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0445227 0.015432 0.001" pos="-0.102298 -0.845061 0.833019" quat="0.859846 0.182911 -0.324883 -0.348798" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106301 0.0362684 0.001" pos="0.00727599 -0.518085 0.755173" quat="0.771025 -0.0518106 -0.349431 -0.529843" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.106625 0.0341806 0.001" pos="0.388728 -0.395376 0.658341" quat="0.914759 0.282664 0.280973 -0.0661176" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0407137 0.015 0.001" pos="0.360507 -0.420167 0.709735" quat="0.857397 0.4681 0.0913906 -0.193392" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0611111 0.0255512 0.001" pos="-0.226848 -0.816288 0.812333" quat="0.00841794 -0.102854 -0.433063 0.895436" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0519947 0.0171071 0.001" pos="-0.0170671 -0.578027 0.609932" quat="0.346688 -0.238551 0.172993 -0.890491" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0956416 0.0381171 0.001" pos="0.289662 -0.292796 0.633354" quat="0.642606 -0.266202 0.121546 0.70811" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0831163 0.0346177 0.001" pos="-0.196608 -0.878728 0.759954" quat="0.404895 0.303421 0.143416 -0.850545" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.113405 0.0412781 0.001" pos="0.106871 -0.780129 0.572135" quat="0.445835 -0.339782 0.409406 -0.719837" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0494566 0.0172371 0.001" pos="0.289824 -0.373259 0.785065" quat="0.378293 0.398078 -0.123669 0.82652" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100578 0.0316525 0.001" pos="0.335381 -0.519488 0.75036" quat="0.704733 0.309808 -0.335841 -0.542753" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.11521 0.0426193 0.001" pos="0.181321 -0.463004 0.760556" quat="0.760525 -0.245247 -0.417324 -0.432778" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0563493 0.0185001 0.001" pos="0.0333922 -0.838058 0.794211" quat="0.957451 0.0569367 0.170804 -0.225548" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0477957 0.0208776 0.001" pos="-0.217985 -0.813807 0.84005" quat="0.155835 0.0236558 -0.264973 0.951286" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100718 0.0451037 0.001" pos="-0.243712 -0.390529 0.744316" quat="-0.00107758 0.0488379 -0.0771481 -0.995822" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0938657 0.0293001 0.001" pos="0.0148219 -0.575556 0.831424" quat="0.911413 -0.0330107 -0.0355796 -0.40862" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.107953 0.0469362 0.001" pos="0.166735 -0.77089 0.509101" quat="0.764507 0.0177303 0.160127 -0.624158" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.056519 0.024936 0.001" pos="-0.0604383 -0.817529 0.798092" quat="0.830683 -0.0871228 0.0151479 -0.549678" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0747196 0.0237543 0.001" pos="0.00547071 -0.615605 0.589435" quat="0.406654 -0.302156 0.0982552 -0.856551" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0903412 0.0393616 0.001" pos="0.0636081 -0.780174 0.784378" quat="0.986741 -0.158899 0.0101978 -0.0314411" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.114018 0.0490825 0.001" pos="-0.0314541 -0.479465 0.919326" quat="0.737667 -0.207198 -0.445374 -0.463204" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0905889 0.0292702 0.001" pos="0.0117128 -0.731379 0.894889" quat="0.969302 -0.135464 -0.151407 0.138489" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.106788 0.0434271 0.001" pos="0.168929 -0.575146 0.617697" quat="0.965504 -0.212412 -0.118325 -0.0931827" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0664573 0.0288607 0.001" pos="-0.220247 -0.439797 0.671581" quat="0.734502 -0.0875645 -0.0559387 0.670604" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0832589 0.0253658 0.001" pos="0.390169 -0.406673 0.684101" quat="0.876324 0.465657 -0.0113125 -0.122846" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101304 0.0342193 0.001" pos="-0.248275 -0.557333 0.86232" quat="0.744576 -0.0567696 -0.455881 -0.484311" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0832947 0.0274217 0.001" pos="0.118152 -0.341918 0.687987" quat="0.752846 -0.500518 -0.10664 0.413924" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0427003 0.0187413 0.001" pos="-0.295044 -0.583474 0.695558" quat="0.550199 0.0560899 -0.11906 -0.824596" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0932066 0.0281057 0.001" pos="0.0752402 -0.323155 0.700704" quat="0.367917 0.0641915 -0.276611 0.885439" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0973627 0.0332978 0.001" pos="0.152776 -0.761073 0.512669" quat="0.734488 0.0524159 0.103702 -0.6686" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0410324 0.015 0.001" pos="0.0216915 -0.518181 0.60975" quat="0.469481 0.0669815 -0.278955 0.835036" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0778251 0.024747 0.001" pos="0.0509153 -0.716338 0.848391" quat="0.946305 0.0755216 -0.0631161 0.307929" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0833792 0.0313806 0.001" pos="0.078451 -0.669807 0.606296" quat="-0.243615 -0.356503 0.690868 -0.579878" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116369 0.0441738 0.001" pos="0.367193 -0.394794 0.629514" quat="0.852458 -0.38805 0.26984 0.223425" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122359 0.0382029 0.001" pos="-0.238047 -0.319335 0.704284" quat="0.265762 -0.206887 0.0559123 0.939916" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0573063 0.0205993 0.001" pos="0.359659 -0.389867 0.663394" quat="0.946395 0.246843 0.192678 -0.0792527" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0937531 0.0394393 0.001" pos="-0.00953028 -0.399768 0.835478" quat="0.821215 0.227311 0.0279344 0.522642" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0639622 0.0209198 0.001" pos="0.343465 -0.39083 0.673169" quat="0.937379 0.0428219 0.338376 0.0706284" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.088429 0.0297779 0.001" pos="0.00697117 -0.895145 0.768894" quat="0.793523 0.149418 0.234094 -0.541476" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.108652 0.0445936 0.001" pos="-0.159177 -0.429851 0.823983" quat="0.251012 0.252723 0.0880987 0.930249" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0958663 0.0388805 0.001" pos="-0.245047 -0.389845 0.732017" quat="0.112224 -0.119983 0.330029 0.929565" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0813873 0.0305845 0.001" pos="0.206236 -0.34805 0.781368" quat="0.379792 0.230148 0.0267392 0.895587" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.117052 0.0388852 0.001" pos="-0.0158418 -0.297341 0.759516" quat="0.780161 -0.177639 0.131334 0.585273" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0442092 0.015 0.001" pos="0.34309 -0.357458 0.731054" quat="0.878566 -0.0892707 -0.0703451 0.463902" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0696027 0.0256994 0.001" pos="0.0227401 -0.510171 0.810317" quat="0.947316 0.305126 -0.0510965 -0.0829452" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.121661 0.0485123 0.001" pos="0.131796 -0.331398 0.731493" quat="0.895017 0.0124162 -0.445467 0.018688" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.044183 0.0152704 0.001" pos="0.340284 -0.358238 0.738163" quat="0.709006 -0.376324 -0.568214 0.181174" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120161 0.038379 0.001" pos="0.180009 -0.463714 0.694764" quat="0.977455 -0.0644997 0.0809066 -0.184052" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0424804 0.0163647 0.001" pos="-0.0669629 -0.78877 0.846279" quat="-0.0358061 -0.478976 0.110332 -0.87013" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0786777 0.0286854 0.001" pos="-0.196892 -0.826089 0.746255" quat="0.244756 0.262223 0.180993 -0.915737" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0920691 0.0385868 0.001" pos="0.0878865 -0.308337 0.663355" quat="0.450218 -0.0830717 -0.195129 0.867368" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0593286 0.0247351 0.001" pos="-0.0255073 -0.483513 0.739542" quat="0.679657 -0.179091 -0.194007 -0.684364" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.115618 0.0348785 0.001" pos="0.0967786 -0.712779 0.859677" quat="0.957493 -0.149183 -0.0862419 0.23133" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.103495 0.0381008 0.001" pos="0.168319 -0.2636 0.638098" quat="0.598111 -0.401309 -0.109694 0.684969" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.117063 0.037188 0.001" pos="0.0754911 -0.348747 0.730617" quat="0.884787 -0.184312 -0.335811 0.265354" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0870063 0.0307652 0.001" pos="-0.234324 -0.379606 0.782982" quat="0.757466 0.264868 0.190989 0.565344" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0757569 0.0244269 0.001" pos="0.389334 -0.424333 0.636618" quat="0.898811 0.106889 0.372422 -0.204977" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0426907 0.015522 0.001" pos="-0.0189483 -0.328178 0.642675" quat="0.117797 -0.0503738 -0.398148 0.908331" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0439044 0.016514 0.001" pos="-0.190506 -0.390099 0.760819" quat="0.0424028 0.0176731 -0.212999 -0.975972" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0566167 0.0225483 0.001" pos="-0.19996 -0.857493 0.783115" quat="0.300046 0.28812 0.150823 -0.896779" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0829844 0.0360597 0.001" pos="-0.36353 -0.449032 0.704437" quat="0.489637 0.0275157 0.128111 0.862024" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0683188 0.0265169 0.001" pos="-0.197753 -0.346879 0.727695" quat="0.280757 -0.160267 0.200805 0.924753" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0659058 0.0291763 0.001" pos="0.241943 -0.36713 0.673166" quat="0.91706 0.390418 0.0798908 0.0138833" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0623363 0.0199193 0.001" pos="0.371578 -0.457814 0.660668" quat="0.86308 -0.270801 0.409027 0.120238" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.099525 0.0441031 0.001" pos="0.0607461 -0.412981 0.776817" quat="0.877378 0.315032 -0.328244 0.152378" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0644707 0.0285104 0.001" pos="-0.0782944 -0.56797 0.850205" quat="0.4309 -0.418438 0.366266 -0.710693" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0685336 0.0277921 0.001" pos="0.37906 -0.376675 0.697492" quat="0.914488 0.336287 0.190653 0.119475" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0409402 0.0154751 0.001" pos="0.0483737 -0.482294 0.588024" quat="0.789591 -0.161141 -0.202745 0.556303" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0848773 0.0326007 0.001" pos="0.394534 -0.432029 0.632085" quat="0.656525 0.622696 0.148382 -0.399009" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0498435 0.0214354 0.001" pos="0.0906105 -0.348281 0.676407" quat="0.954226 0.00714455 -0.297792 -0.0268418" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.124486 0.0449072 0.001" pos="-0.218686 -0.771196 0.896753" quat="0.0186014 -0.149973 0.0938706 -0.984048" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0620318 0.0250631 0.001" pos="0.304955 -0.457018 0.660325" quat="0.950199 0.226112 0.183028 -0.111783" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0496422 0.020257 0.001" pos="-0.0355258 -0.551199 0.796943" quat="0.739844 -0.412813 0.187244 -0.497147" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0706203 0.0305124 0.001" pos="0.303379 -0.441923 0.785738" quat="0.693124 0.404693 -0.461886 0.377445" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0966442 0.0292473 0.001" pos="-0.056156 -0.716686 0.946546" quat="0.395086 0.369078 -0.118289 0.832884" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.112358 0.0397234 0.001" pos="0.363857 -0.410636 0.819929" quat="0.765546 -0.256975 -0.5378 -0.242227" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.101185 0.0322267 0.001" pos="0.189468 -0.414137 0.822939" quat="0.0144788 0.469905 0.0788348 0.87907" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.10743 0.0477869 0.001" pos="-0.0665159 -0.529619 0.671811" quat="0.472246 -0.0230582 -0.197214 -0.858812" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.113164 0.0427934 0.001" pos="-0.119136 -0.659731 0.961035" quat="0.573602 0.17337 -0.125156 0.790733" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0821292 0.0340974 0.001" pos="0.380786 -0.408601 0.660557" quat="0.899818 0.0254325 0.345546 0.265102" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0568748 0.0193099 0.001" pos="0.0836845 -0.474152 0.68275" quat="0.816754 0.425264 -0.228955 -0.315663" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0656317 0.0252769 0.001" pos="0.00861685 -0.386444 0.733982" quat="0.958167 -0.216222 0.0444905 0.182165" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.116452 0.05 0.001" pos="-0.0319048 -0.698014 0.983599" quat="0.527881 0.309781 -0.191035 0.767388" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0911935 0.0304029 0.001" pos="-0.102998 -0.879538 0.86672" quat="0.27878 -0.19014 0.0537846 -0.939806" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0436559 0.0154145 0.001" pos="0.185118 -0.614739 0.54413" quat="0.942564 0.080823 -0.0988688 0.308652" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.123136 0.05 0.001" pos="-0.194371 -0.534172 0.885324" quat="0.687902 -0.522272 -0.215876 -0.455435" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.121824 -0.337947 0.3" quat="0.941712 0 0 -0.336421" material="board"/>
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
    <body name="avocado" pos="-0.0118236 -0.377947 0.537756" quat="0.987504 -0.156119 -0.0214937 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021504 0.021504 0.0211515" pos="0 0 -0.00529429" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159753 0.0159753 0.0194834" pos="0 0 0.00696235" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0244458 -0.00184968 -9.93791e-05 0.0498824" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00184968 -9.93791e-05 0.0498824 -0.0073987 -0.000397516 0.075319" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0073987 -0.000397516 0.075319 -0.0166471 -0.000894412 0.100756" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0105855 0.0134719 0.498395" xyaxes="-0.998348 -0.057448 0 -0.00534056 0.0928098 0.99567" fovy="69.4"/>
  </worldbody>
</mujoco>
