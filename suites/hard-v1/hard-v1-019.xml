<mujoco model="hard-v1-019">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264521" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264521 -0.0520552 -0.55638 0.425721" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0520552 -0.55638 0.425721 -0.0734832 -0.52809 0.544253" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0734832 -0.52809 0.544253 -0.0773029 -0.482021 0.609972" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0734832 -0.52809 0.544253 -0.118156 -0.518612 0.627573" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0734832 -0.52809 0.544253 -0.122172 -0.47467 0.61095" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0520552 -0.55638 0.425721 -0.0541973 -0.633154 0.529475" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0541973 -0.633154 0.529475 -0.039531 -0.640681 0.62544" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0541973 -0.633154 0.529475 -0.0938874 -0.66755 0.588459" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0520552 -0.55638 0.425721 -0.0758699 -0.637684 0.539716" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0758699 -0.637684 0.539716 -0.122624 -0.642514 0.619642" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0758699 -0.637684 0.539716 -0.0728833 -0.678025 0.640434" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0758699 -0.637684 0.539716 -0.13438 -0.645649 0.61745" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.264521 0.0305042 -0.679562 0.443932" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0305042 -0.679562 0.443932 0.0136592 -0.801697 0.591723" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0136592 -0.801697 0.591723 0.0145331 -0.913802 0.652568" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0136592 -0.801697 0.591723 -0.051997 -0.864361 0.692235" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0305042 -0.679562 0.443932 0.127774 -0.835664 0.499146" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.127774 -0.835664 0.499146 0.122963 -0.96743 0.571957" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.127774 -0.835664 0.499146 0.21761 -0.890552 0.568627" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.127774 -0.835664 0.499146 0.134689 -0.985749 0.522811" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0305042 -0.679562 0.443932 -0.0394067 -0.808314 0.56707" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0394067 -0.808314 0.56707 -0.126856 -0.88066 0.663833" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0394067 -0.808314 0.56707 -0.0348004 -0.864069 0.668201" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.264521 0.162315 -0.482685 0.49764" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.162315 -0.482685 0.49764 0.182677 -0.457906 0.703104" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.182677 -0.457906 0.703104 0.236595 -0.46878 0.854887" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.182677 -0.457906 0.703104 0.252889 -0.407403 0.804716" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.182677 -0.457906 0.703104 0.188192 -0.48533 0.858316" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.162315 -0.482685 0.49764 0.322692 -0.436724 0.604298" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.322692 -0.436724 0.604298 0.421841 -0.457777 0.672261" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.322692 -0.436724 0.604298 0.44476 -0.403135 0.617955" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.264521 -0.0582348 -0.414732 0.481927" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0582348 -0.414732 0.481927 -0.0867662 -0.291552 0.567514" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0582348 -0.414732 0.481927 -0.1708 -0.302447 0.561277" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.182677 -0.457906 0.703104 -0.000161023 -0.363342 0.66637" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.123934 0.05 0.001" pos="-0.256475 -0.831753 0.653362" quat="0.182919 -0.00789454 0.164171 0.969292" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101408 0.0448296 0.001" pos="0.113059 -0.97319 0.6878" quat="0.298522 -0.606915 -0.291874 -0.676276" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122704 0.0431579 0.001" pos="-0.0199169 -0.408266 0.649828" quat="0.881231 0.148721 -0.205754 0.398722" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0520986 0.0234388 0.001" pos="0.196522 -0.923894 0.621109" quat="0.555102 -0.227288 -0.460081 -0.65462" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0915613 0.0325294 0.001" pos="-0.0839479 -0.733916 0.651702" quat="0.43558 -0.319155 0.294751 -0.788373" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0468018 0.019411 0.001" pos="-0.0485487 -0.287949 0.611594" quat="0.856848 -0.250228 -0.44943 -0.0347878" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.111685 0.0484205 0.001" pos="0.270369 -0.588373 0.855703" quat="0.803336 -0.0577245 -0.0153321 -0.592523" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0676585 0.0296336 0.001" pos="-0.186202 -0.440727 0.571195" quat="0.214114 -0.258536 -0.0141525 0.941867" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0815607 0.0348326 0.001" pos="-0.190819 -0.582133 0.624568" quat="0.331402 0.117962 -0.271878 -0.895735" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0768586 0.0267443 0.001" pos="-0.166506 -0.305151 0.596738" quat="-0.00793192 0.218605 0.0545256 0.974256" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0875148 0.0367009 0.001" pos="-0.0935542 -0.863288 0.752189" quat="0.735199 0.270485 -0.56132 0.26691" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0415638 0.0154012 0.001" pos="-0.0199937 -0.90588 0.713481" quat="0.860384 0.206484 -0.303192 -0.353806" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11202 0.0409369 0.001" pos="0.333728 -0.497132 0.806252" quat="0.908928 -0.236156 -0.018945 -0.343105" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0656442 0.0202175 0.001" pos="-0.046669 -0.930594 0.702326" quat="0.163096 -0.3065 -0.152683 -0.925281" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0498226 0.019182 0.001" pos="-0.183055 -0.891923 0.633555" quat="0.145463 0.212975 0.232568 -0.93776" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0478559 0.0204494 0.001" pos="-0.0820749 -0.813671 0.697436" quat="0.22534 0.32649 0.346034 0.850227" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0553563 0.0166972 0.001" pos="0.411629 -0.458108 0.739113" quat="0.162007 -0.659706 -0.161291 -0.71591" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0906148 0.0365461 0.001" pos="0.215336 -0.991369 0.472305" quat="0.548801 0.768189 -0.0734601 -0.321413" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0467139 0.0207186 0.001" pos="0.245186 -0.506751 0.757271" quat="0.801388 0.448542 -0.173888 -0.355457" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10894 0.0339118 0.001" pos="-0.0460281 -0.796035 0.618969" quat="0.779301 0.0393595 0.0572018 -0.622791" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.045033 0.015 0.001" pos="0.161585 -0.9806 0.473433" quat="0.82676 0.231774 0.333488 -0.389274" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0797913 0.0323882 0.001" pos="0.178836 -0.376559 0.84118" quat="0.39256 0.225691 -0.378459 0.807298" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0711273 0.0229987 0.001" pos="0.041445 -0.656499 0.611201" quat="0.943578 0.312984 -0.0668432 -0.0850481" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.061134 0.0249971 0.001" pos="0.141292 -0.541455 0.84719" quat="0.397893 -0.19621 0.264387 -0.856319" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109598 0.0453486 0.001" pos="-0.0500401 -0.435114 0.682232" quat="0.833399 -0.226109 -0.406184 0.29889" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.121089 0.0476109 0.001" pos="0.0650024 -0.977209 0.694697" quat="-0.0741255 -0.530616 0.182868 -0.824325" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0849653 0.0294827 0.001" pos="-0.151783 -0.91401 0.572993" quat="0.262019 0.375775 -0.205087 -0.864916" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0898638 0.0275533 0.001" pos="-0.1238 -0.8166 0.677763" quat="0.0159711 0.291554 0.327881 0.898463" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0983892 0.0331217 0.001" pos="0.0250175 -0.996213 0.575396" quat="0.724145 0.147802 0.352807 -0.573843" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0733858 0.0280889 0.001" pos="0.148634 -1.03121 0.516411" quat="0.800623 0.0649775 0.353571 -0.479342" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.115035 0.0408783 0.001" pos="-0.156824 -0.408206 0.546643" quat="0.387967 -0.190919 -0.133287 0.891777" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0731859 0.0285864 0.001" pos="-0.124981 -0.820026 0.696466" quat="0.220474 0.0988951 0.129492 0.961687" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0512983 0.0202614 0.001" pos="0.0696644 -0.933244 0.631489" quat="0.949388 -0.123756 0.136741 -0.254263" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121469 0.05 0.001" pos="0.0816439 -0.925689 0.650064" quat="0.959681 0.0903873 -0.0135473 -0.265818" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.109565 0.0490972 0.001" pos="0.348442 -0.433669 0.824362" quat="0.987373 -0.0736086 0.024349 0.138146" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0806474 0.0296408 0.001" pos="-0.17578 -0.54835 0.600683" quat="0.16589 -0.226396 0.368676 -0.886173" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.088872 0.0322094 0.001" pos="0.261641 -0.538903 0.778728" quat="0.854413 -0.372633 0.095912 -0.349177" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0747094 0.026375 0.001" pos="0.0599079 -1.0338 0.534912" quat="0.281852 -0.0613451 -0.0310046 -0.956993" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.060726 0.0196422 0.001" pos="-0.161154 -0.922595 0.614709" quat="0.462627 0.0985027 0.416685 -0.776303" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0781617 0.0277746 0.001" pos="0.297957 -0.515574 0.799914" quat="0.954334 -0.0919016 0.0705858 -0.275353" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114285 0.0492963 0.001" pos="-0.119877 -0.373418 0.539593" quat="0.606447 -0.282937 -0.0292449 0.742505" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108418 0.0456038 0.001" pos="0.308202 -0.478255 0.886233" quat="0.948981 -0.292629 -0.11734 -0.00597685" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.121865 0.05 0.001" pos="-0.0170984 -0.92387 0.785347" quat="-0.0488364 -0.618108 0.120755 -0.775226" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101127 0.0443756 0.001" pos="-0.0314934 -0.200499 0.521258" quat="0.841185 0.174337 0.319628 0.399816" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.108749 0.0467886 0.001" pos="-0.0298121 -0.560057 0.69269" quat="0.761481 0.469997 -0.441158 0.068036" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0749646 0.02401 0.001" pos="-0.0444221 -0.725652 0.592321" quat="0.700371 0.151386 -0.256867 -0.648523" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0404227 0.0159573 0.001" pos="0.45712 -0.357536 0.640543" quat="0.812653 -0.00301154 -0.259424 0.521809" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0667878 0.0225937 0.001" pos="0.193929 -0.426928 0.847484" quat="0.0501756 -0.509334 -0.0230857 -0.858795" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0818359 0.0356832 0.001" pos="0.265876 -0.951848 0.511266" quat="0.76689 0.401368 0.133613 -0.482629" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.049796 0.0212556 0.001" pos="-0.0633178 -0.508395 0.652846" quat="0.769508 0.494154 -0.270978 0.3004" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0682302 0.024655 0.001" pos="0.0158105 -0.702238 0.630732" quat="0.912285 0.0364174 -0.0590685 -0.403634" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.116885 0.0439576 0.001" pos="0.460133 -0.283467 0.589996" quat="0.740622 -0.283243 -0.0975429 0.601447" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.09556 0.0380141 0.001" pos="-0.164049 -0.72815 0.614223" quat="0.284039 -0.107355 0.23274 -0.92392" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.119639 0.0489488 0.001" pos="-0.207732 -0.272788 0.531791" quat="0.157947 -0.0756363 -0.0134881 0.984454" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.101914 0.031795 0.001" pos="0.019427 -0.936577 0.750134" quat="0.884073 0.154498 -0.331024 -0.291495" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0847392 0.0354634 0.001" pos="0.18023 -0.407682 0.910004" quat="0.440904 0.151802 -0.346442 0.813964" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0653698 0.02468 0.001" pos="0.175595 -0.405969 0.849629" quat="0.630476 -0.183536 -0.504069 0.561007" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.123776 0.05 0.001" pos="0.222655 -0.601065 0.767398" quat="0.796329 0.0519951 -0.0757012 -0.597851" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.069825 0.0309073 0.001" pos="-0.11731 -0.646201 0.65809" quat="-0.0199731 -0.205313 0.252986 -0.945223" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0577393 0.0191657 0.001" pos="0.239034 -0.825639 0.545661" quat="0.946071 -0.107888 -0.0788696 0.295109" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.100645 0.0337921 0.001" pos="-0.104659 -0.779727 0.691066" quat="0.328093 0.317528 -0.157004 0.875717" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107483 0.0380799 0.001" pos="-0.172199 -0.381067 0.549813" quat="0.515835 -0.172318 0.212639 0.811791" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0920841 0.0292877 0.001" pos="-0.049928 -0.97287 0.596506" quat="0.373753 0.244301 0.0496435 -0.893399" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113393 0.0430451 0.001" pos="-0.170848 -0.825139 0.678529" quat="0.12953 -0.0527614 -0.191622 0.971452" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0669232 0.0207191 0.001" pos="0.0827263 -0.946269 0.631111" quat="0.891924 -0.348054 0.193737 -0.213998" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0835983 0.0252982 0.001" pos="-0.177504 -0.845602 0.582028" quat="-0.0355744 -0.185274 -0.216648 0.957847" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0866971 0.0285446 0.001" pos="-0.104282 -0.221042 0.499499" quat="0.631968 -0.082611 0.407198 0.654203" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.071654 0.0310812 0.001" pos="0.240657 -0.550704 0.832733" quat="0.760413 -0.120544 0.0126246 -0.638029" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0783587 0.0344441 0.001" pos="0.167502 -0.403606 0.898427" quat="0.617973 0.0854198 -0.245042 0.742137" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.107342 0.0363146 0.001" pos="-0.0190271 -0.980111 0.562275" quat="0.44664 0.405002 -0.00179377 -0.797799" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0480017 0.0164059 0.001" pos="0.2487 -0.476646 0.873569" quat="0.988995 -0.0457556 -0.125356 0.0638841" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0673611 0.0262251 0.001" pos="-0.229278 -0.349567 0.564528" quat="0.194346 -0.0839235 -0.0433129 -0.976376" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0801806 0.029935 0.001" pos="0.0993645 -0.956803 0.648847" quat="0.859041 -0.455721 0.126622 -0.195788" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0992571 0.0328928 0.001" pos="-0.13272 -0.812257 0.632811" quat="0.114807 -0.0175022 0.346179 0.930953" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0941986 0.0381227 0.001" pos="-0.173901 -0.542301 0.671681" quat="0.338192 -0.344041 -0.0561466 -0.874134" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0520457 0.0203897 0.001" pos="-0.133874 -0.688748 0.541998" quat="0.318569 0.115947 0.367158 -0.866179" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0616766 0.0242301 0.001" pos="0.130518 -0.527076 0.815741" quat="0.368418 -0.0274685 -0.138359 -0.918896" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0912656 0.033458 0.001" pos="-0.21582 -0.671179 0.560086" quat="0.0512938 0.227886 -0.361093 -0.902801" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.069691 0.0267127 0.001" pos="-0.00886713 -0.506868 0.644024" quat="0.894852 0.313279 -0.317535 0.0163598" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.095808 0.0415364 0.001" pos="-0.00757511 -0.840192 0.788017" quat="0.80574 -0.192012 -0.560077 -0.0151311" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0559497 0.0179323 0.001" pos="-0.150689 -0.831072 0.598425" quat="0.139187 -0.0673489 0.432244 0.888401" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0881784 0.0277945 0.001" pos="-0.10135 -0.942294 0.658316" quat="0.382163 0.177353 -0.275628 -0.864018" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0671709 0.0279271 0.001" pos="0.196512 -0.979209 0.586441" quat="0.94914 0.206867 -0.186618 -0.146672" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0815607 0.0335503 0.001" pos="0.045665 -0.67265 0.600617" quat="0.885127 -0.427181 0.0480334 -0.178211" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0519194 0.0195902 0.001" pos="0.183295 -0.981859 0.568947" quat="0.970773 -0.0651258 -0.0259426 -0.229531" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0836889 0.0307187 0.001" pos="-0.152326 -0.736242 0.628148" quat="0.58987 -0.0396401 -0.0188704 -0.806304" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0668955 0.0217074 0.001" pos="-0.0729083 -0.424612 0.65307" quat="0.885528 0.128896 -0.235182 0.379362" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0865078 0.0291068 0.001" pos="0.254029 -0.803648 0.563675" quat="0.795337 0.488882 0.0608742 0.353168" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0981734 0.0405436 0.001" pos="-0.209043 -0.512565 0.558158" quat="0.079703 0.0653652 0.347355 -0.932051" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0597132 0.0184532 0.001" pos="-0.129124 -0.31854 0.608338" quat="0.338672 0.654207 -0.14624 0.660248" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0982654 0.0354622 0.001" pos="0.459158 -0.563451 0.655845" quat="0.7446 0.332122 -0.151898 -0.558742" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0921267 0.029194 0.001" pos="-0.123546 -0.608444 0.704215" quat="0.466116 0.215119 -0.261419 0.817386" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.096445 0.0317549 0.001" pos="0.169751 -0.995041 0.478816" quat="0.832853 0.0889401 0.301175 -0.455784" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0759389 0.0302698 0.001" pos="-0.151053 -0.703963 0.591648" quat="0.281784 -0.00385796 -0.137549 -0.949559" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0889441 0.0335741 0.001" pos="0.0898571 -0.506816 0.884256" quat="0.0384763 -0.159687 0.433772 -0.885924" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104325 0.0458629 0.001" pos="-0.23081 -0.454049 0.566105" quat="0.044913 -0.206798 -0.210554 0.954403" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0978793 0.0394978 0.001" pos="0.0491515 -1.03431 0.564239" quat="0.351032 -0.0172193 -0.50766 -0.786614" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.111661 0.0362657 0.001" pos="-0.00372621 -0.488085 0.657559" quat="0.896947 -0.15783 -0.402529 0.0924485" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0997586 0.0397228 0.001" pos="0.467896 -0.421295 0.577694" quat="0.94577 -0.0837218 0.277042 0.147502" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0474433 0.0176502 0.001" pos="0.288822 -0.422491 0.751388" quat="0.981597 -0.105723 0.156028 0.0307436" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0938842 0.0350369 0.001" pos="0.511453 -0.446633 0.543687" quat="0.891429 -0.107749 0.403765 -0.175269" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0679913 0.0243994 0.001" pos="-0.0201446 -0.259059 0.604841" quat="0.940832 -0.127327 -0.262381 0.172565" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0720317 0.029739 0.001" pos="-0.0636954 -0.929266 0.641789" quat="0.21159 0.0826693 -0.394264 -0.890478" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.123443 0.0462354 0.001" pos="-0.100313 -0.34102 0.582208" quat="0.744661 -0.156294 0.00320926 0.648877" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0623071 0.0204403 0.001" pos="-0.139764 -0.362371 0.552074" quat="0.0843939 0.208903 -0.358309 0.906009" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0437887 0.0163497 0.001" pos="-0.00625707 -0.955125 0.616288" quat="0.539019 0.180659 0.318185 -0.75867" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.107015 0.0375877 0.001" pos="-0.186601 -0.418393 0.614959" quat="0.459639 -0.090843 -0.0617201 0.881289" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0428216 0.015 0.001" pos="0.0138664 -0.890833 0.659274" quat="0.88523 -0.374148 0.122827 -0.247579" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.048318 0.0165712 0.001" pos="0.0988138 -1.01117 0.533064" quat="0.552388 0.0645649 0.476399 -0.680987" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0683408 0.0305654 0.001" pos="-0.200416 -0.661756 0.596757" quat="0.140093 0.116878 0.172523 -0.967961" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0769565 0.0261726 0.001" pos="0.299463 -0.480543 0.809325" quat="0.914707 -0.046904 -0.143693 -0.374784" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0963613 0.037954 0.001" pos="-0.00170205 -0.927729 0.541268" quat="0.591803 0.281453 0.226322 -0.720647" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.118965 0.0486032 0.001" pos="0.189423 -1.03847 0.488608" quat="0.86321 0.00621192 0.30704 -0.400696" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0600382 0.019251 0.001" pos="-0.0960944 -0.599026 0.652735" quat="0.740712 0.320309 -0.278502 0.520753" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0959769 0.0426585 0.001" pos="0.0306644 -0.978684 0.525799" quat="0.154777 0.230254 -0.540314 -0.794411" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.110744 0.0365262 0.001" pos="-0.0987565 -0.970534 0.648542" quat="0.490118 0.0739917 0.0284412 -0.868044" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0897387 0.0299097 0.001" pos="0.417168 -0.504295 0.569583" quat="0.764614 0.473146 0.0780451 -0.430589" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0851434 0.0345692 0.001" pos="-0.059212 -0.635063 0.696793" quat="0.841491 0.329389 -0.38193 0.193713" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.085633 0.036983 0.001" pos="-0.000807641 -0.86505 0.778561" quat="0.864335 -0.0750683 -0.494889 -0.0487394" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0461004 0.0174711 0.001" pos="0.273661 -0.420666 0.861547" quat="0.866811 -0.227963 -0.170541 0.409375" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0635859 0.0215438 0.001" pos="0.116787 -0.508326 0.81633" quat="0.144221 -0.195009 0.44969 -0.859622" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0517909 0.018754 0.001" pos="0.270352 -0.466102 0.817834" quat="0.85125 0.101247 -0.338567 -0.387936" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0417377 0.0183839 0.001" pos="0.0179848 -0.843617 0.644068" quat="0.963343 -0.230248 -0.130606 -0.0435786" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0635905 0.0283423 0.001" pos="0.0684414 -1.02787 0.519113" quat="0.259235 0.106412 -0.285458 -0.916508" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0451556 0.0163273 0.001" pos="0.276687 -0.512405 0.849607" quat="0.883837 0.246362 -0.0860411 -0.388245" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0649461 0.0268929 0.001" pos="0.49568 -0.419094 0.677486" quat="0.821143 -0.379718 -0.327231 -0.272871" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0453658 0.0161495 0.001" pos="0.0142868 -0.6172 0.623211" quat="0.979103 -0.00340614 -0.0679495 0.191649" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0508497 0.0154655 0.001" pos="-0.107159 -0.456933 0.61291" quat="0.687473 0.0542666 -0.0740178 0.720387" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0789658 0.0344425 0.001" pos="-0.0611323 -0.943644 0.618632" quat="0.299842 0.0914501 0.10769 -0.943469" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0873398 0.0330337 0.001" pos="0.0491937 -0.977338 0.583955" quat="0.818297 -0.00672612 0.386376 -0.42551" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.078269 0.0334903 0.001" pos="0.47545 -0.519109 0.627" quat="0.822165 0.335485 0.11221 -0.445985" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0661648 0.0219989 0.001" pos="0.447614 -0.380824 0.546661" quat="0.749704 -0.369466 0.350584 0.422527" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0437853 0.0166469 0.001" pos="0.446524 -0.421936 0.566526" quat="0.864168 -0.166666 0.474677 -0.0108505" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.123257 0.05 0.001" pos="-0.0814347 -0.759747 0.731196" quat="0.422973 0.398272 -0.0985254 0.807939" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0808981 0.0288872 0.001" pos="-0.0521047 -0.944298 0.600268" quat="0.353882 0.168693 0.11288 -0.912999" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.113233 0.0387109 0.001" pos="0.524614 -0.440588 0.597523" quat="0.726146 -0.611098 0.189462 0.251742" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.074324 0.0277899 0.001" pos="-0.133748 -0.833104 0.686946" quat="0.161634 0.000188645 0.0302791 0.986386" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0538411 0.0216094 0.001" pos="-0.154339 -0.706554 0.601157" quat="0.535932 0.00374012 0.0468558 -0.842951" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0584893 0.0243102 0.001" pos="-0.12525 -0.790331 0.609242" quat="0.283043 0.0802351 -0.0767216 0.952661" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.071554 0.0220217 0.001" pos="0.0750608 -0.912675 0.704065" quat="0.921894 0.021679 -0.37797 -0.0823388" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0505867 0.0171753 0.001" pos="0.0848004 -0.992242 0.529948" quat="0.370925 0.258515 0.0530824 -0.890375" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.076716 0.0248501 0.001" pos="-0.0677953 -0.768558 0.6271" quat="0.669934 -0.281012 0.353561 -0.589249" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.072475 0.022233 0.001" pos="0.163152 -1.0197 0.518643" quat="0.818163 -0.241941 0.427681 -0.298601" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0639473 0.0251464 0.001" pos="-0.147142 -0.615094 0.587586" quat="0.295659 0.0652003 -0.130268 0.944121" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0986166 0.032869 0.001" pos="-0.136504 -0.798512 0.730068" quat="0.229602 0.27457 0.322689 0.876223" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.10119 0.0335775 0.001" pos="0.345853 -0.429776 0.848449" quat="0.957432 -0.231288 -0.0126755 0.172246" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0969358 0.0315395 0.001" pos="0.294815 -0.465531 0.870834" quat="0.9889 0.0266836 -0.121796 0.0808063" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.122741 0.0483961 0.001" pos="0.132948 -1.02203 0.453103" quat="0.714874 0.137964 0.360413 -0.583116" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0664737 0.0298123 0.001" pos="0.201461 -0.539428 0.85303" quat="0.582415 0.0905143 -0.394568 -0.704923" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.109508 0.0390774 0.001" pos="-0.110281 -0.221747 0.619219" quat="0.827025 -0.0870029 -0.36892 0.41516" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0686816 0.0223221 0.001" pos="0.393923 -0.513584 0.714612" quat="0.643608 -0.226211 -0.299543 -0.666987" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.100329 0.0307906 0.001" pos="0.266716 -0.484613 0.888382" quat="0.699667 -0.272724 -0.296668 -0.589979" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.122199 -0.343032 0.3" quat="0.922361 0 0 -0.386328" material="board"/>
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
    <body name="avocado" pos="-0.0121992 -0.383032 0.550316" quat="0.99143 -0.11828 0.0554661 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214844 0.0214844 0.0247236" pos="0 0 -0.0073811" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.015141 0.015141 0.022398" pos="0 0 0.00970665" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0301047 -0.000117558 -0.000915195 0.0594146" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000117558 -0.000915195 0.0594146 -0.000470231 -0.00366078 0.0887245" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000470231 -0.00366078 0.0887245 -0.00105802 -0.00823676 0.118034" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0262782 -0.0971032 0.518353" xyaxes="-0.99879 -0.0491799 0 -0.00545714 0.110828 0.993825" fovy="69.4"/>
  </worldbody>
</mujoco>
