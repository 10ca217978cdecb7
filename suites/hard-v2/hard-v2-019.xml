<mujoco model="hard-v2-019">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.324034" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.324034 -0.00123628 -0.596952 0.453669" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00123628 -0.596952 0.453669 -0.0347076 -0.571733 0.567613" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0347076 -0.571733 0.567613 -0.0411794 -0.572005 0.65916" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0347076 -0.571733 0.567613 -0.0527877 -0.585022 0.649839" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.00123628 -0.596952 0.453669 -0.0289701 -0.703489 0.49799" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0289701 -0.703489 0.49799 -0.0108251 -0.776591 0.54045" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0289701 -0.703489 0.49799 -0.0212019 -0.780551 0.520865" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.00123628 -0.596952 0.453669 -0.0849395 -0.619691 0.530469" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0849395 -0.619691 0.530469 -0.115658 -0.609331 0.599428" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0849395 -0.619691 0.530469 -0.154381 -0.612792 0.569895" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0849395 -0.619691 0.530469 -0.147247 -0.654969 0.565888" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.324034 0.0839982 -0.556954 0.455987" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0839982 -0.556954 0.455987 0.121025 -0.506606 0.564147" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.121025 -0.506606 0.564147 0.122151 -0.461467 0.64091" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.121025 -0.506606 0.564147 0.180162 -0.494088 0.638012" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.121025 -0.506606 0.564147 0.141789 -0.503091 0.6364" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0839982 -0.556954 0.455987 0.188012 -0.535725 0.522801" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.188012 -0.535725 0.522801 0.256305 -0.483196 0.545311" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.188012 -0.535725 0.522801 0.245804 -0.491836 0.589007" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.324034 0.0533048 -0.476321 0.594978" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0533048 -0.476321 0.594978 0.0703296 -0.522431 0.807685" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0703296 -0.522431 0.807685 0.0510837 -0.488781 0.915551" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0703296 -0.522431 0.807685 0.0415736 -0.584651 0.929783" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0703296 -0.522431 0.807685 0.099885 -0.487069 0.910394" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0533048 -0.476321 0.594978 0.0704467 -0.502027 0.803692" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0704467 -0.502027 0.803692 0.116957 -0.486498 0.907804" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0704467 -0.502027 0.803692 0.0658396 -0.464789 0.902478" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0704467 -0.502027 0.803692 0.130134 -0.513489 0.916967" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0533048 -0.476321 0.594978 0.0988772 -0.342474 0.732736" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0988772 -0.342474 0.732736 0.103642 -0.320439 0.744832" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0988772 -0.342474 0.732736 0.118998 -0.328544 0.756176" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.324034 -0.0269843 -0.394302 0.586977" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0269843 -0.394302 0.586977 0.00706408 -0.295845 0.701173" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0269843 -0.394302 0.586977 -0.0216087 -0.289544 0.681136" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.324034 -0.0504244 -0.564782 0.520729" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0504244 -0.564782 0.520729 -0.139244 -0.615955 0.620541" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.139244 -0.615955 0.620541 -0.212506 -0.66208 0.650822" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.139244 -0.615955 0.620541 -0.164013 -0.617852 0.730155" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0504244 -0.564782 0.520729 -0.102668 -0.498479 0.668303" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.102668 -0.498479 0.668303 -0.13562 -0.489531 0.771113" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.102668 -0.498479 0.668303 -0.103084 -0.45718 0.789267" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.102668 -0.498479 0.668303 -0.115907 -0.497346 0.792287" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0504244 -0.564782 0.520729 -0.080166 -0.613946 0.646807" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.080166 -0.613946 0.646807 -0.0983365 -0.598302 0.754752" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.080166 -0.613946 0.646807 -0.118498 -0.660351 0.708102" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.0679709 -0.433247 0.639311 -0.0263916 -0.377524 0.616387" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0755208 0.0283649 0.001" pos="0.10669 -0.517849 0.71002" quat="0.513183 -0.388899 -0.180378 -0.743549" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0677331 0.0212291 0.001" pos="-0.0258937 -0.513938 0.932472" quat="0.177574 -0.0570264 -0.272797 -0.943821" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0583246 0.02258 0.001" pos="-0.124691 -0.561378 0.748496" quat="0.865249 0.0536959 -0.201114 0.456085" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0955173 0.0333856 0.001" pos="-0.119163 -0.238792 0.682616" quat="0.242761 -0.000107428 -0.0487262 0.968862" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.100178 0.0382587 0.001" pos="-0.0626605 -0.633886 0.779864" quat="0.944069 0.210451 -0.253246 -0.017632" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0707247 0.0287602 0.001" pos="0.243172 -0.445134 0.608323" quat="0.702057 0.173617 -0.438273 0.533751" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0690931 0.0207447 0.001" pos="-0.187393 -0.625396 0.687971" quat="0.112985 0.0234201 0.171731 0.978363" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0662385 0.0252742 0.001" pos="-0.13184 -0.711192 0.649688" quat="0.52743 0.236717 0.0628652 -0.81353" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.117243 0.0453789 0.001" pos="-0.115588 -0.84121 0.587191" quat="0.241135 -0.216402 0.100864 -0.940665" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0762233 0.0230295 0.001" pos="-0.0260049 -0.528904 0.931316" quat="0.177413 0.238382 0.214475 0.930429" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0999695 0.0307477 0.001" pos="0.255887 -0.490047 0.630976" quat="0.991165 0.117488 0.0301633 0.0536607" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123472 0.05 0.001" pos="0.212124 -0.402367 0.927166" quat="0.869972 -0.197988 -0.140041 0.429345" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0951194 0.029958 0.001" pos="-0.0394812 -0.334856 0.786178" quat="0.26543 -0.484767 -0.180293 -0.81366" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.041543 0.0173953 0.001" pos="-0.0191598 -0.280192 0.616717" quat="0.729162 0.0862257 0.424529 0.529776" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0689675 0.0231677 0.001" pos="-0.0357164 -0.56215 0.925014" quat="0.0958602 0.0630409 -0.249646 0.961516" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0637533 0.0197701 0.001" pos="-0.17878 -0.563345 0.520079" quat="0.449833 -0.0639883 0.416049 0.787692" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.113332 0.0408631 0.001" pos="0.217499 -0.605724 0.597474" quat="0.889477 -0.0528584 -0.00398316 -0.453896" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.111488 0.0401958 0.001" pos="-0.180696 -0.688872 0.78658" quat="0.39607 0.132531 -0.557685 -0.717322" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.090759 0.0321643 0.001" pos="0.0748611 -0.377657 0.843157" quat="0.71649 0.137695 0.207393 0.651668" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.119385 0.040933 0.001" pos="-0.0053438 -0.433273 0.658141" quat="0.158388 0.0325447 -0.442567 0.882037" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0991995 0.0338401 0.001" pos="0.00588062 -0.568431 0.776318" quat="0.938173 0.24604 -0.148824 0.192739" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0430287 0.0177685 0.001" pos="0.128624 -0.508512 0.667787" quat="0.671965 -0.326272 -0.275839 -0.604915" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0595516 0.0211013 0.001" pos="-0.27479 -0.623032 0.66323" quat="0.201272 0.204379 0.446949 0.847323" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0834295 0.0274849 0.001" pos="0.137124 -0.45158 0.938775" quat="0.96214 -0.0667231 -0.176462 0.196712" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109539 0.0469518 0.001" pos="-0.0677731 -0.641314 0.911275" quat="0.246187 0.0196517 0.226611 -0.942153" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0434808 0.015 0.001" pos="-0.00401698 -0.501395 0.912406" quat="0.0777758 -0.0720848 -0.00488745 -0.994349" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.069922 0.0295197 0.001" pos="0.0662306 -0.513621 0.665933" quat="0.0431867 -0.283927 0.0566067 -0.956199" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0577958 0.022478 0.001" pos="-0.18713 -0.485732 0.801861" quat="0.0982854 0.0338366 -0.348316 0.931596" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.066715 0.0299222 0.001" pos="-0.163427 -0.674413 0.612064" quat="0.41652 -0.184982 0.199612 -0.867437" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.098206 0.0326201 0.001" pos="0.122338 -0.662499 0.945027" quat="0.915054 0.139248 -0.127799 -0.356304" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11985 0.0432662 0.001" pos="-0.0752055 -0.64869 0.908658" quat="0.2519 -0.0595949 0.505646 -0.822993" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0482392 0.0175507 0.001" pos="0.101679 -0.454377 0.923149" quat="0.92046 -0.205929 -0.189489 0.272837" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0870094 0.0321881 0.001" pos="0.031426 -0.56228 0.920507" quat="0.336032 -0.366129 -0.0574873 -0.865868" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0992532 0.041475 0.001" pos="0.126025 -0.580296 0.969732" quat="0.719686 -0.314977 -0.107488 -0.609334" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104072 0.044954 0.001" pos="-0.149264 -0.607702 0.780998" quat="0.56127 0.167777 -0.404952 -0.702026" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0435037 0.0155221 0.001" pos="-0.0995263 -0.65514 0.755841" quat="0.597085 -0.319758 0.0675447 -0.732586" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0995447 0.0322394 0.001" pos="0.193121 -0.541643 0.665385" quat="0.770248 -0.468623 -0.171105 -0.397283" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0419463 0.0176434 0.001" pos="-0.189559 -0.635113 0.537606" quat="0.118556 -0.241622 -0.121388 0.955421" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0769677 0.0235141 0.001" pos="-0.134063 -0.694065 0.623022" quat="0.616795 0.0119174 -0.292549 -0.730641" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0401717 0.0151211 0.001" pos="-0.149098 -0.458444 0.75878" quat="0.350485 0.188109 0.246007 0.883887" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.117968 0.0447482 0.001" pos="-0.205654 -0.726784 0.615251" quat="0.496859 0.245617 -0.618578 -0.556924" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0954902 0.0424107 0.001" pos="0.041138 -0.297649 0.828461" quat="0.141778 0.451126 0.0180274 0.880943" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120047 0.05 0.001" pos="0.226837 -0.565008 0.908513" quat="0.767162 0.564164 -0.183061 -0.244275" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.121585 0.0379356 0.001" pos="-0.0840245 -0.469567 0.921223" quat="0.057212 0.046197 0.381205 0.921561" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0946323 0.0399611 0.001" pos="-0.158204 -0.376201 0.744605" quat="0.475022 0.149488 0.302552 0.812693" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0832736 0.0250137 0.001" pos="0.115537 -0.517963 0.69679" quat="-0.152532 -0.51103 0.411422 -0.739131" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0511572 0.0180747 0.001" pos="0.0176464 -0.594198 0.679745" quat="0.95385 -0.186443 -0.123998 -0.200085" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.10892 0.0375516 0.001" pos="0.0869383 -0.34341 0.889134" quat="0.756864 0.110848 0.162426 0.623288" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0602936 0.0262827 0.001" pos="-0.0299501 -0.605551 0.922623" quat="0.146586 0.033925 0.0262222 -0.988268" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.081874 0.0321285 0.001" pos="-0.143114 -0.60386 0.630746" quat="0.113097 -0.00828279 0.101947 -0.988305" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0736773 0.0254565 0.001" pos="0.116812 -0.565311 0.948451" quat="0.598251 -0.375865 0.0599302 -0.705145" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104112 0.0317374 0.001" pos="-0.190583 -0.524816 0.751599" quat="0.328093 -0.0380808 -0.134697 0.934217" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.117837 0.05 0.001" pos="0.137208 -0.238643 0.649588" quat="0.776368 -0.175506 0.322364 0.512378" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.052294 0.0195313 0.001" pos="-0.0848134 -0.634336 0.615802" quat="0.400993 0.2178 -0.408896 -0.790299" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0749643 0.0303862 0.001" pos="0.151554 -0.413923 0.873368" quat="0.870584 0.0326404 0.0665692 0.486402" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100971 0.0358547 0.001" pos="0.206927 -0.384279 0.626983" quat="0.924527 0.10422 0.0971989 0.353469" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.102796 0.0385951 0.001" pos="-0.232147 -0.508229 0.807957" quat="0.0178323 -0.07927 0.375011 -0.923453" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0743075 0.0311826 0.001" pos="-0.0508396 -0.692631 0.745793" quat="0.882979 0.224239 -0.372435 -0.177079" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0599176 0.0251939 0.001" pos="0.074255 -0.418245 0.914056" quat="0.803494 -0.076036 -0.0658578 0.586752" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0518139 0.0204565 0.001" pos="0.0688684 -0.420627 0.835585" quat="0.699944 0.110595 0.193954 0.678402" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.085163 0.0333145 0.001" pos="0.186527 -0.535183 0.651915" quat="0.834824 -0.358043 -0.221375 -0.354778" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0558578 0.0213362 0.001" pos="-0.177181 -0.527809 0.784709" quat="0.202745 -0.113785 0.173811 -0.956941" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0637381 0.0214822 0.001" pos="-0.0978095 -0.5239 0.67074" quat="0.462046 -0.0248449 -0.331467 0.822208" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.105727 0.0407039 0.001" pos="-0.0957033 -0.613886 0.742524" quat="0.640368 -0.370622 0.168728 -0.651229" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0575282 0.0240691 0.001" pos="0.0642179 -0.33497 0.656401" quat="0.982009 -0.182373 -0.0436265 0.0222679" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0470322 0.0157063 0.001" pos="0.120475 -0.441296 0.894661" quat="0.96589 0.0369567 -0.0600381 0.249169" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.116677 0.05 0.001" pos="-0.0128093 -0.483277 0.972629" quat="-0.05205 0.283564 0.266199 0.919794" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.051124 0.0212106 0.001" pos="0.10302 -0.550213 0.91981" quat="0.759233 -0.086202 -0.304573 -0.568655" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0757948 0.026345 0.001" pos="0.310256 -0.479871 0.53146" quat="0.951478 0.13423 0.262957 0.0867441" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.099991 0.0384797 0.001" pos="0.113813 -0.580129 0.976492" quat="0.719703 -0.206375 -0.220028 -0.62532" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0510222 0.0163119 0.001" pos="0.165502 -0.371682 0.768424" quat="0.929301 -0.0939254 -0.0902573 -0.345587" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0983016 0.0324093 0.001" pos="0.204802 -0.507797 0.822946" quat="0.772279 -0.623974 0.0958403 0.0711096" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0802235 0.0243977 0.001" pos="-0.238424 -0.573131 0.691009" quat="0.234057 0.0489512 0.0951551 0.966316" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0887341 0.0350589 0.001" pos="-0.0472375 -0.42405 0.795692" quat="0.878997 0.208395 -0.0776637 0.421786" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0433513 0.0152433 0.001" pos="-0.104762 -0.444335 0.786746" quat="0.81674 -0.282997 -0.353788 0.357326" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0477758 0.015 0.001" pos="0.0984989 -0.51094 0.950214" quat="0.917706 0.188336 -0.326563 -0.125307" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0522972 0.0218686 0.001" pos="0.114901 -0.563596 0.897599" quat="0.906717 0.333269 -0.258448 0.00120506" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.10689 0.0337183 0.001" pos="-0.055683 -0.738851 0.640761" quat="0.764314 0.211292 -0.0752846 -0.604576" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0806726 0.0268739 0.001" pos="-0.0215339 -0.652898 0.907133" quat="0.404066 0.0831914 0.106694 -0.904669" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.089894 0.0379709 0.001" pos="0.0913018 -0.561235 0.921775" quat="0.523525 -0.58075 0.0969861 -0.615828" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0628805 0.0192295 0.001" pos="0.0685873 -0.537705 0.958692" quat="0.545502 -0.0933471 -0.500495 -0.665747" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0725013 0.0222705 0.001" pos="-0.0351763 -0.61467 0.908063" quat="0.216381 0.0199327 0.206715 -0.953966" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0649382 0.022082 0.001" pos="-0.0212336 -0.813971 0.452722" quat="0.709044 0.0798627 0.508073 -0.482432" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0572266 0.0244961 0.001" pos="-0.00444004 -0.81115 0.461341" quat="0.722108 0.319837 0.303017 -0.533333" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.113208 0.0360307 0.001" pos="-0.0131243 -0.819689 0.639273" quat="0.651393 -0.330538 -0.463931 -0.501199" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.114441 0.0465079 0.001" pos="0.00463624 -0.353041 0.885855" quat="0.50208 -0.103833 -0.0796625 0.854862" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.118708 0.0383598 0.001" pos="-0.0383404 -0.710437 0.775875" quat="0.83148 -0.088549 -0.221279 -0.501832" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0551641 0.0237317 0.001" pos="0.0838679 -0.419811 0.600944" quat="0.467211 -0.108393 -0.00930299 0.877427" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0906638 0.0293966 0.001" pos="-0.202889 -0.702811 0.649513" quat="0.46583 -0.0312521 -0.053231 -0.882719" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.109003 0.0379864 0.001" pos="-0.0863824 -0.727171 0.619785" quat="0.689118 -0.327653 -0.151179 -0.628415" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.11401 0.0378713 0.001" pos="-0.172935 -0.5427 0.854888" quat="0.429522 -0.211581 -0.18687 -0.857802" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.043729 0.0192559 0.001" pos="-0.119795 -0.518729 0.775058" quat="0.372595 -0.466378 0.208361 -0.774758" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0969496 0.04307 0.001" pos="0.120026 -0.576528 0.921158" quat="0.871316 0.00878577 -0.345183 -0.348683" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0426603 0.015 0.001" pos="0.146916 -0.568403 0.919117" quat="0.653705 -0.470399 0.321095 -0.49829" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0610443 0.0255758 0.001" pos="0.16288 -0.317431 0.792419" quat="0.922834 -0.194605 -0.32895 -0.0479326" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0538894 0.0193766 0.001" pos="0.235077 -0.461678 0.611941" quat="0.695988 0.643564 0.315035 0.0466763" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0455892 0.0195049 0.001" pos="0.107159 -0.52368 0.643782" quat="0.503461 -0.357782 -0.212794 -0.757125" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117938 0.05 0.001" pos="0.138845 -0.356109 0.891714" quat="0.865086 0.15819 0.102374 0.464889" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0506408 0.0191116 0.001" pos="0.0997262 -0.515798 0.91724" quat="0.849081 -0.169985 -0.255649 -0.429895" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0774467 0.0301552 0.001" pos="0.183921 -0.430762 0.883151" quat="0.861934 -0.375789 -0.0492122 0.336795" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.078473 0.0274443 0.001" pos="0.283038 -0.550637 0.651403" quat="0.831778 -0.0855184 -0.358598 -0.415016" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.049447 0.0176572 0.001" pos="0.315181 -0.509403 0.544781" quat="0.960941 0.182659 -0.0346888 -0.204999" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.122035 0.0487227 0.001" pos="-0.0748601 -0.455974 0.667752" quat="0.603343 -0.169534 -0.481695 0.612539" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0850887 0.034038 0.001" pos="-0.187261 -0.641243 0.771068" quat="0.225626 -0.0697563 -0.0614414 -0.969769" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.1152 0.0485171 0.001" pos="-0.110305 -0.270386 0.724471" quat="0.146861 0.243989 0.215693 0.934011" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.102122 0.0345348 0.001" pos="0.224878 -0.449088 0.900525" quat="0.957215 -0.0131357 0.0456892 0.285448" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0623549 0.0256534 0.001" pos="-0.142586 -0.509718 0.829701" quat="0.255495 -0.42353 0.308436 -0.812535" material="leaf"/>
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
    <geom name="spare_163" type="sphere" size="0.001" pos="213 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_164" type="sphere" size="0.001" pos="214 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_165" type="sphere" size="0.001" pos="215 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_166" type="sphere" size="0.001" pos="216 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_167" type="sphere" size="0.001" pos="217 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.00574876 -0.370074 0.52199" quat="0.99186 -0.0188404 -0.125933 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189252 0.0189252 0.0243102" pos="0 0 -0.0016291" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0173988 0.0173988 0.023797" pos="0 0 0.00214238" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239393 0.000395377 -0.00123015 0.0480311" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000395377 -0.00123015 0.0480311 0.00158151 -0.00492059 0.0721229" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00158151 -0.00492059 0.0721229 0.0035584 -0.0110713 0.0962147" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0323782 0.02433 0.478081" xyaxes="-0.998766 -0.0496653 0 -0.00554855 0.111581 0.99374" fovy="69.4"/>
  </worldbody>
</mujoco>
