<mujoco model="hard-v2-108">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.342843" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.342843 -0.102736 -0.563919 0.497772" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.102736 -0.563919 0.497772 -0.235599 -0.62989 0.559274" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.235599 -0.62989 0.559274 -0.315188 -0.616072 0.618541" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.235599 -0.62989 0.559274 -0.323134 -0.61165 0.599606" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.102736 -0.563919 0.497772 -0.220105 -0.518122 0.554104" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.220105 -0.518122 0.554104 -0.286523 -0.481035 0.626925" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.220105 -0.518122 0.554104 -0.30152 -0.454654 0.552173" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.220105 -0.518122 0.554104 -0.315598 -0.471444 0.566957" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.342843 0.016876 -0.608462 0.510863" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.016876 -0.608462 0.510863 0.00375659 -0.543849 0.64444" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.00375659 -0.543849 0.64444 0.0252427 -0.483546 0.714582" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.00375659 -0.543849 0.64444 0.0284736 -0.517701 0.75511" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.00375659 -0.543849 0.64444 0.0087761 -0.459038 0.724507" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.016876 -0.608462 0.510863 0.0499146 -0.549762 0.642822" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0499146 -0.549762 0.642822 0.0831182 -0.487242 0.69728" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0499146 -0.549762 0.642822 0.0861751 -0.560761 0.74488" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0499146 -0.549762 0.642822 0.0720912 -0.472558 0.717926" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.016876 -0.608462 0.510863 0.141135 -0.650277 0.594508" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.141135 -0.650277 0.594508 0.245077 -0.64565 0.641122" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.141135 -0.650277 0.594508 0.186846 -0.650406 0.67924" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.141135 -0.650277 0.594508 0.190193 -0.710804 0.657294" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.342843 0.12033 -0.570074 0.549206" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.12033 -0.570074 0.549206 0.183521 -0.525603 0.716212" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.183521 -0.525603 0.716212 0.244913 -0.537024 0.825661" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.183521 -0.525603 0.716212 0.258529 -0.544648 0.799996" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.183521 -0.525603 0.716212 0.261772 -0.470745 0.809569" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.12033 -0.570074 0.549206 0.267218 -0.569851 0.64027" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.267218 -0.569851 0.64027 0.356913 -0.513015 0.689138" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.267218 -0.569851 0.64027 0.322498 -0.517323 0.718405" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.267218 -0.569851 0.64027 0.393053 -0.553846 0.653399" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.12033 -0.570074 0.549206 0.218774 -0.492248 0.697246" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.218774 -0.492248 0.697246 0.275542 -0.40512 0.764722" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.218774 -0.492248 0.697246 0.338325 -0.443763 0.76147" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.342843 0.0795718 -0.460096 0.541826" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0795718 -0.460096 0.541826 0.196948 -0.437649 0.650746" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.196948 -0.437649 0.650746 0.295772 -0.450995 0.728788" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.196948 -0.437649 0.650746 0.30915 -0.424935 0.696352" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.196948 -0.437649 0.650746 0.279578 -0.369959 0.684554" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0795718 -0.460096 0.541826 0.183575 -0.354993 0.626655" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.183575 -0.354993 0.626655 0.201878 -0.320286 0.635982" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.183575 -0.354993 0.626655 0.208277 -0.321092 0.633599" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.342843 -0.0421431 -0.415735 0.552265" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0421431 -0.415735 0.552265 -0.12404 -0.375892 0.669635" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.12404 -0.375892 0.669635 -0.178948 -0.370321 0.767981" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.12404 -0.375892 0.669635 -0.124564 -0.340833 0.752251" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0421431 -0.415735 0.552265 -0.0331703 -0.305583 0.638201" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0421431 -0.415735 0.552265 -0.0228025 -0.3043 0.629878" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0087761 -0.459038 0.724507 0.0119564 -0.372104 0.708997" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0594633 0.0237466 0.001" pos="-0.259453 -0.520206 0.674546" quat="0.604785 -0.435749 -0.347524 -0.568846" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0819402 0.0261852 0.001" pos="0.104489 -0.518088 0.749532" quat="0.960219 -0.0364166 -0.231656 -0.15162" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.104151 0.0397109 0.001" pos="-0.0873177 -0.3898 0.711509" quat="0.300841 -0.0790597 -0.0678172 0.947969" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0878737 0.0308506 0.001" pos="0.275986 -0.430608 0.709578" quat="0.868516 0.154021 0.331826 0.334439" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109368 0.045428 0.001" pos="0.0765341 -0.260828 0.61559" quat="0.971359 0.0299139 0.0671641 0.225953" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0462348 0.02042 0.001" pos="0.0541666 -0.480151 0.750495" quat="0.93298 -0.0844428 -0.33826 -0.0894331" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.113875 0.0384229 0.001" pos="-0.00927677 -0.524219 0.823381" quat="0.0492737 0.356715 0.274272 0.891685" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0776075 0.0262737 0.001" pos="0.321043 -0.585239 0.804315" quat="0.920181 -0.253578 0.188868 -0.230856" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108398 0.0405246 0.001" pos="0.122417 -0.425517 0.714993" quat="0.978884 -0.0727637 -0.0242896 0.189476" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0873572 0.0371608 0.001" pos="0.124725 -0.542743 0.749371" quat="0.980965 -0.156279 -0.0291654 -0.111508" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.124493 0.0394974 0.001" pos="0.359447 -0.3917 0.796833" quat="0.757522 -0.460916 -0.342051 -0.310994" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122134 0.0490217 0.001" pos="0.295682 -0.568795 0.798996" quat="0.703778 -0.0660975 -0.303729 -0.638809" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.124929 0.05 0.001" pos="-0.279758 -0.364824 0.458366" quat="0.432656 -0.573192 -0.128046 0.684006" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.064609 0.0237612 0.001" pos="0.120903 -0.710702 0.65304" quat="0.48646 -0.291505 -0.0683418 -0.820799" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.122019 0.0483334 0.001" pos="0.337154 -0.334882 0.795752" quat="0.771911 0.0796619 -0.421482 0.469213" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124524 0.05 0.001" pos="0.0493807 -0.34406 0.656697" quat="0.66056 -0.457352 -0.0432661 0.593816" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.110949 0.0408347 0.001" pos="0.0913333 -0.373717 0.682463" quat="0.90648 -0.077679 0.151 0.386599" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0463019 0.0173121 0.001" pos="0.0478657 -0.467808 0.726321" quat="0.822288 -0.167102 -0.0739579 0.538934" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0449779 0.0164097 0.001" pos="-0.290622 -0.427162 0.606669" quat="0.640832 -0.00879787 0.158947 0.750995" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0605798 0.0210619 0.001" pos="0.0476713 -0.506991 0.776194" quat="0.439412 0.275811 -0.0908199 0.850057" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0846288 0.0336914 0.001" pos="0.185596 -0.744205 0.712798" quat="0.375999 -0.593589 0.437697 -0.56098" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0810194 0.0270124 0.001" pos="0.262397 -0.567507 0.68679" quat="0.794233 0.0235777 -0.307112 0.523756" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.104403 0.0453359 0.001" pos="0.180371 -0.472863 0.89629" quat="0.421278 0.289597 -0.276395 0.813796" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0719737 0.0316734 0.001" pos="0.232534 -0.407771 0.75591" quat="0.716381 -0.0643389 0.0596359 0.692172" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.110355 0.0445724 0.001" pos="0.262449 -0.783105 0.585589" quat="0.629768 0.628537 -0.008355 -0.456359" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0467646 0.0154329 0.001" pos="0.0323582 -0.538966 0.757983" quat="0.139348 0.339562 0.0762947 0.92707" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.043887 0.015 0.001" pos="0.341761 -0.43429 0.819488" quat="0.518905 0.509816 -0.405572 0.553478" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0936375 0.0340503 0.001" pos="-0.0846703 -0.333215 0.697321" quat="-0.102975 0.483779 0.251995 0.831777" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.123671 0.0428278 0.001" pos="0.081361 -0.233826 0.607167" quat="0.950633 -0.09622 0.0892488 0.281199" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0734457 0.0324206 0.001" pos="0.209231 -0.685384 0.54318" quat="0.757095 0.511139 0.160871 -0.373716" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107599 0.0379018 0.001" pos="-0.255382 -0.366685 0.646711" quat="0.771649 0.107621 -0.0457654 0.625205" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119636 0.05 0.001" pos="0.195181 -0.2336 0.535237" quat="0.662983 -0.159732 0.397205 0.614139" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.04323 0.0171266 0.001" pos="-0.284089 -0.424111 0.621756" quat="0.592424 0.388379 0.414242 0.571488" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.117813 0.0374647 0.001" pos="0.2143 -0.661571 0.755823" quat="0.737071 -0.00464487 -0.08811 -0.670031" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.123745 0.05 0.001" pos="0.365454 -0.565398 0.692642" quat="0.839296 0.216095 0.0269413 -0.498157" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0838729 0.0349799 0.001" pos="0.293423 -0.353914 0.593999" quat="0.850469 0.0509309 0.476457 0.217018" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10805 0.0325902 0.001" pos="-0.268201 -0.349369 0.549097" quat="0.671982 -0.306919 -0.261877 0.621016" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0426713 0.015 0.001" pos="0.204416 -0.282564 0.676338" quat="0.68222 -0.033174 -0.565607 0.46213" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0564165 0.0206938 0.001" pos="0.283494 -0.695912 0.611769" quat="0.765888 0.46315 -0.0199164 -0.445546" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111519 0.0482526 0.001" pos="0.0155249 -0.367782 0.66447" quat="0.653245 -0.186726 0.0952025 0.727558" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0649689 0.0206182 0.001" pos="-0.0527203 -0.265794 0.571129" quat="0.517157 -0.269443 0.0786426 0.808557" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113098 0.043085 0.001" pos="-0.331405 -0.410893 0.435551" quat="0.544891 -0.294012 0.516027 0.591918" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117108 0.05 0.001" pos="-0.369241 -0.392118 0.646808" quat="0.43492 0.233528 -0.412418 0.76565" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0866996 0.036875 0.001" pos="0.309879 -0.394746 0.832069" quat="0.53222 0.43708 -0.193552 0.698742" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0459576 0.015 0.001" pos="0.354655 -0.465936 0.656263" quat="0.571737 -0.494121 -0.162118 0.63457" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0711654 0.0279026 0.001" pos="0.0381325 -0.303915 0.68655" quat="0.92728 0.23218 -0.282252 0.0811099" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.042845 0.0150392 0.001" pos="0.0618673 -0.474143 0.719264" quat="0.981135 0.0921436 -0.143759 0.0906481" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0522671 0.0191771 0.001" pos="0.263716 -0.623226 0.584548" quat="0.907725 0.04161 0.378849 0.175434" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0652273 0.0292953 0.001" pos="0.191225 -0.5759 0.606088" quat="0.83305 -0.0663792 -0.0687858 0.544876" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0776032 0.0283644 0.001" pos="-0.358234 -0.539999 0.589944" quat="0.504108 -0.0686255 0.178733 0.842152" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109129 0.0398438 0.001" pos="0.357438 -0.476363 0.873626" quat="0.613411 -0.489191 -0.378925 -0.490749" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0512848 0.0171479 0.001" pos="-0.303048 -0.541057 0.59" quat="0.315866 -0.011426 -0.0400269 -0.94789" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0868476 0.0341923 0.001" pos="0.308463 -0.331882 0.648405" quat="0.985758 -0.141866 -0.0646604 -0.0630427" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110585 0.0425248 0.001" pos="-0.294262 -0.37584 0.569762" quat="0.559471 -0.26229 -0.128141 0.775742" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.117835 0.05 0.001" pos="0.091082 -0.392102 0.649118" quat="0.848378 0.193517 0.336504 0.359959" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.062281 0.0272839 0.001" pos="0.316275 -0.373974 0.752448" quat="0.857677 -0.0426214 -0.509394 -0.0555977" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.101147 0.0395891 0.001" pos="-0.0373514 -0.325153 0.752611" quat="0.450338 -0.52839 -0.367811 -0.618639" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0761609 0.0233091 0.001" pos="-0.0713896 -0.425221 0.715332" quat="0.245126 0.0608431 0.212964 0.943852" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0694522 0.0295032 0.001" pos="-0.319912 -0.687429 0.56432" quat="0.411804 0.077449 -0.0475582 -0.906729" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102128 0.0371518 0.001" pos="-0.331708 -0.410793 0.635613" quat="0.303647 0.420093 0.0178317 0.854987" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.077185 0.0284284 0.001" pos="0.219323 -0.339484 0.796807" quat="0.4068 0.172019 -0.0489828 0.895837" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0778818 0.0333534 0.001" pos="0.32862 -0.511338 0.767397" quat="0.9316 0.319537 0.045293 -0.167228" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116141 0.0449946 0.001" pos="0.0895999 -0.361015 0.651222" quat="0.516217 -0.547974 -0.179542 0.633253" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0650677 0.0228218 0.001" pos="-0.318212 -0.425232 0.583573" quat="0.344572 -0.364381 -0.250942 0.827964" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0551269 0.0176873 0.001" pos="-0.260207 -0.435595 0.535966" quat="0.674067 -0.00638634 0.233203 0.700863" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0947444 0.0342288 0.001" pos="0.383561 -0.421478 0.767691" quat="0.964729 0.25301 -0.0340443 -0.0642224" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105715 0.0442186 0.001" pos="0.3422 -0.594288 0.788757" quat="0.95761 -0.0680739 0.14198 -0.241227" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.102651 0.042122 0.001" pos="0.247914 -0.326182 0.680966" quat="0.755027 -0.282406 -0.32027 0.497602" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.114269 0.0455505 0.001" pos="0.301139 -0.631272 0.763021" quat="0.896529 0.102772 0.0283681 -0.429963" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0953008 0.0296763 0.001" pos="-0.0124448 -0.460167 0.783311" quat="0.199328 0.28951 -0.328377 0.87671" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0864179 0.0340527 0.001" pos="-0.347868 -0.653024 0.514717" quat="0.286443 0.234015 0.380594 -0.847547" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0530101 0.0184553 0.001" pos="0.0755233 -0.526992 0.750019" quat="0.630742 -0.440585 -0.367179 -0.522713" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.102311 0.0345665 0.001" pos="-0.140001 -0.329506 0.646155" quat="0.148021 0.202712 -0.096105 0.963204" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0779612 0.0345124 0.001" pos="-0.281546 -0.574537 0.655452" quat="0.608854 0.282324 -0.415428 0.614011" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0720348 0.0222043 0.001" pos="0.153543 -0.480827 0.745352" quat="0.90055 -0.399033 -0.137202 -0.104679" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.043357 0.0193545 0.001" pos="-0.0681773 -0.353674 0.720196" quat="0.984496 0.106559 -0.118587 0.073146" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.119719 0.0387655 0.001" pos="0.241813 -0.246389 0.685445" quat="0.588168 0.225477 0.25051 0.735163" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0954815 0.0365907 0.001" pos="0.316273 -0.415665 0.736772" quat="0.897522 -0.107747 0.230078 0.360428" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0613796 0.0243371 0.001" pos="0.422693 -0.487591 0.629618" quat="0.717362 -0.423586 -0.103803 0.543316" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0879033 0.0312231 0.001" pos="-0.220302 -0.526761 0.67829" quat="0.737272 0.271182 -0.61367 0.0793676" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.109914 0.04589 0.001" pos="-0.416527 -0.62057 0.545646" quat="0.0631944 0.300618 0.138056 -0.941581" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0683884 0.0303703 0.001" pos="-0.0702175 -0.268573 0.577159" quat="0.475198 -0.136669 0.177319 0.850921" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115315 0.0426568 0.001" pos="0.324269 -0.438516 0.790933" quat="0.877358 0.194966 0.0652762 0.433556" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0676101 0.0300366 0.001" pos="0.0856508 -0.539606 0.748493" quat="0.535403 -0.57021 -0.283629 -0.55476" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.119365 0.0424247 0.001" pos="0.282007 -0.426501 0.735869" quat="0.909735 0.0485278 0.0131308 0.412135" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0475355 0.0154616 0.001" pos="0.330342 -0.46898 0.691069" quat="0.93141 -0.110038 0.346495 0.0175618" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0777266 0.0242272 0.001" pos="0.277772 -0.395041 0.764926" quat="0.799585 0.0385649 0.246028 0.546486" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.050255 0.0180372 0.001" pos="0.135291 -0.456913 0.713536" quat="0.978199 -0.16546 0.0132766 0.124789" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0817273 0.0314364 0.001" pos="-0.159807 -0.281671 0.791296" quat="0.746618 0.0893818 -0.165424 0.638128" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0777486 0.0307292 0.001" pos="0.270201 -0.673824 0.686163" quat="0.893453 -0.364773 -0.227388 0.130294" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0542995 0.0197992 0.001" pos="-0.108955 -0.393151 0.793031" quat="0.727778 -0.287718 -0.210574 -0.585847" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122339 0.0493476 0.001" pos="0.299034 -0.423966 0.749827" quat="0.639243 0.00489583 -0.442562 0.628874" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0964293 0.037391 0.001" pos="0.136286 -0.520311 0.742404" quat="0.964918 0.262095 -0.0127072 0.00884499" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0883386 0.0275387 0.001" pos="0.262229 -0.623222 0.740529" quat="0.724755 0.240245 -0.553218 0.33311" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0426018 0.015 0.001" pos="0.310215 -0.420529 0.721474" quat="0.928889 0.293269 0.224246 0.0295282" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0914293 0.037566 0.001" pos="0.258113 -0.548502 0.868065" quat="0.636559 -0.422574 -0.217827 -0.607269" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0597378 0.0188746 0.001" pos="0.336059 -0.515165 0.762791" quat="0.870181 0.232308 -0.296441 -0.317711" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0726905 0.0326077 0.001" pos="0.44733 -0.622134 0.662365" quat="0.873915 -0.213893 0.0476936 -0.433874" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0929137 0.0301301 0.001" pos="-0.319729 -0.517766 0.662819" quat="0.678654 0.135611 -0.161722 0.703481" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0550308 0.016672 0.001" pos="0.291673 -0.368841 0.660975" quat="0.839347 0.0758083 0.184357 0.505729" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.091457 0.0404597 0.001" pos="0.0774428 -0.299193 0.62976" quat="0.986759 -0.107108 -0.0686762 0.100588" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0742614 0.0243675 0.001" pos="0.345174 -0.465746 0.840612" quat="0.764922 -0.142067 -0.583137 -0.233801" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.100417 0.0310626 0.001" pos="-0.0693929 -0.414658 0.821729" quat="0.765817 0.39055 -0.480925 -0.172356" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.061826 0.0214712 0.001" pos="0.266671 -0.294913 0.674371" quat="0.637414 -0.0985028 -0.0141035 0.764069" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0704669 0.0235489 0.001" pos="0.025804 -0.427408 0.700466" quat="0.42531 0.0372842 -0.0323861 0.903699" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0864418 0.0274844 0.001" pos="-0.37568 -0.502108 0.522256" quat="0.126943 0.196771 -0.270816 -0.933716" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0831147 0.0305402 0.001" pos="0.25913 -0.587076 0.664346" quat="0.925431 -0.144372 0.00955322 0.350205" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.102264 0.0442388 0.001" pos="0.453288 -0.644108 0.621997" quat="0.893186 0.0285236 0.131325 -0.429137" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0676768 0.0221771 0.001" pos="-0.0643022 -0.29895 0.701009" quat="0.0197875 0.498904 0.033665 0.865777" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0997103 0.0330535 0.001" pos="0.259226 -0.766202 0.58797" quat="0.89898 0.110546 0.268016 -0.3283" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.054604 0.0201148 0.001" pos="-0.319828 -0.548933 0.58913" quat="0.60704 0.0321104 0.0488322 0.792519" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.12027 0.0469324 0.001" pos="-0.261473 -0.263833 0.755832" quat="0.397438 -0.192361 -0.296824 0.846721" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0981596 0.0337282 0.001" pos="0.104641 -0.532307 0.77132" quat="0.929183 0.0155849 -0.317928 -0.187876" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0892344 0.0296912 0.001" pos="0.311849 -0.503068 0.742131" quat="0.810536 0.196614 -0.442472 -0.329534" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0985116 0.0314884 0.001" pos="0.274178 -0.26665 0.637833" quat="0.687643 -0.057977 0.241771 0.682153" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.122024 0.0445856 0.001" pos="-0.365747 -0.666786 0.503889" quat="0.256914 0.171551 0.42112 -0.852774" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0530822 0.0214943 0.001" pos="0.325285 -0.435637 0.735355" quat="0.978734 -0.194445 0.0643008 -0.0117016" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0808056 0.0347589 0.001" pos="0.258519 -0.474316 0.864593" quat="0.547612 0.450428 -0.0424261 0.703872" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.110285 0.0352335 0.001" pos="0.290304 -0.586012 0.817889" quat="0.868033 0.162954 -0.329327 -0.333928" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0981251 0.0433803 0.001" pos="-0.339577 -0.436177 0.448594" quat="0.138516 -0.549335 0.0434554 0.822895" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.105536 0.0319433 0.001" pos="0.323205 -0.417637 0.659598" quat="0.60534 -0.441931 -0.195976 0.63234" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0919109 0.0399864 0.001" pos="-0.402479 -0.489797 0.550669" quat="0.158143 -0.0531712 0.353904 -0.92028" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.106018 0.0337175 0.001" pos="0.33658 -0.405417 0.586525" quat="0.905332 -0.0224913 0.405261 0.125025" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0784307 0.0238113 0.001" pos="0.340722 -0.460171 0.619213" quat="0.779456 0.0614736 0.380645 0.49374" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.107938 0.0341692 0.001" pos="0.320091 -0.67557 0.552316" quat="0.916342 -0.0437684 0.381679 -0.112794" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.08313 0.0269514 0.001" pos="0.131015 -0.645635 0.736124" quat="0.837524 -0.204137 0.123838 -0.491474" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.111194 0.0440914 0.001" pos="0.271333 -0.328216 0.573478" quat="0.798913 -0.0349949 0.445054 0.403039" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0882914 0.0356443 0.001" pos="0.38709 -0.462772 0.679017" quat="0.93829 0.0442349 0.339223 -0.0508262" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.104392 0.0323857 0.001" pos="0.0792406 -0.269035 0.642914" quat="0.96108 -0.218976 -0.0645892 0.155571" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.108649 0.0457099 0.001" pos="0.258004 -0.363472 0.78624" quat="0.701556 0.189205 -0.380227 0.572231" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0604193 0.0196401 0.001" pos="-0.0536781 -0.361307 0.743444" quat="0.962381 -0.205712 -0.161056 -0.0746109" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.104422 0.0420164 0.001" pos="-0.352069 -0.496516 0.528798" quat="-0.103009 -0.205488 -0.554787 0.799609" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0734216 0.029924 0.001" pos="0.446615 -0.623074 0.640865" quat="0.867095 0.225879 -0.0335864 -0.442715" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0753589 0.0263323 0.001" pos="0.150935 -0.464996 0.647946" quat="0.935863 -0.183841 0.184902 0.237013" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0761719 0.0309755 0.001" pos="0.201228 -0.761781 0.586864" quat="0.801359 0.102826 0.267313 -0.525161" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.052663 0.0218392 0.001" pos="0.0862757 -0.446628 0.656314" quat="0.81462 0.0204209 0.324789 0.480092" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0731378 0.0256456 0.001" pos="0.327609 -0.473775 0.740486" quat="0.952092 -0.274694 -0.0528459 -0.12358" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0817059 0.036564 0.001" pos="0.27983 -0.520106 0.804423" quat="0.183733 -0.499773 -0.273557 -0.801022" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0438668 0.0193136 0.001" pos="0.123925 -0.448487 0.703815" quat="0.922379 0.299139 0.18262 0.162429" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.117633 0.0488652 0.001" pos="-0.0358887 -0.510978 0.827551" quat="0.307593 -0.491132 -0.23468 -0.780449" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0650893 0.023348 0.001" pos="-0.368327 -0.519199 0.583768" quat="0.236632 -0.177083 0.206958 -0.932639" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0553529 0.0216097 0.001" pos="0.086087 -0.55515 0.769242" quat="0.935883 0.186502 -0.162992 -0.250547" material="leaf"/>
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
    <body name="avocado" pos="0.032628 -0.352734 0.577679" quat="0.998589 0.0445367 -0.0289259 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216913 0.0216913 0.0341764" pos="0 0 -0.00256434" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019747 0.019747 0.0333685" pos="0 0 0.00337228" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0347408 -0.00144454 -0.000839941 0.0676585" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00144454 -0.000839941 0.0676585 -0.00577816 -0.00335977 0.100576" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00577816 -0.00335977 0.100576 -0.0130009 -0.00755947 0.133494" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0705036 0.0220707 0.617174" xyaxes="-0.999428 0.0338078 0 -0.0034816 -0.102923 0.994683" fovy="69.4"/>
  </worldbody>
</mujoco>
