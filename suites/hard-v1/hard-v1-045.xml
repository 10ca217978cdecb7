<mujoco model="hard-v1-045">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.296331" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.296331 -0.0256409 -0.475202 0.440834" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0256409 -0.475202 0.440834 -0.0908969 -0.393632 0.484612" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0908969 -0.393632 0.484612 -0.168059 -0.355689 0.48644" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0908969 -0.393632 0.484612 -0.124727 -0.323181 0.476814" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0908969 -0.393632 0.484612 -0.157338 -0.33558 0.479511" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0256409 -0.475202 0.440834 -0.0396269 -0.497963 0.532563" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0396269 -0.497963 0.532563 -0.0195057 -0.484124 0.603913" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0396269 -0.497963 0.532563 -0.0362251 -0.465097 0.592492" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0396269 -0.497963 0.532563 -0.056894 -0.523681 0.597896" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0256409 -0.475202 0.440834 -0.0948669 -0.435682 0.487112" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0948669 -0.435682 0.487112 -0.151234 -0.439301 0.517926" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0948669 -0.435682 0.487112 -0.126143 -0.420371 0.542685" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0948669 -0.435682 0.487112 -0.152915 -0.430913 0.510337" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.296331 -0.0247733 -0.54214 0.45339" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0247733 -0.54214 0.45339 -0.101798 -0.611173 0.524942" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.101798 -0.611173 0.524942 -0.187659 -0.637606 0.553149" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.101798 -0.611173 0.524942 -0.167008 -0.671841 0.530177" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0247733 -0.54214 0.45339 -0.131049 -0.545291 0.528751" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.131049 -0.545291 0.528751 -0.193761 -0.592792 0.582259" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.131049 -0.545291 0.528751 -0.184705 -0.528494 0.590592" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.131049 -0.545291 0.528751 -0.181773 -0.572251 0.591999" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.296331 0.0984026 -0.637516 0.531439" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0984026 -0.637516 0.531439 0.1628 -0.671514 0.703292" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.1628 -0.671514 0.703292 0.251526 -0.699115 0.784644" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.1628 -0.671514 0.703292 0.229286 -0.73209 0.784929" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.1628 -0.671514 0.703292 0.276387 -0.702417 0.78765" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0984026 -0.637516 0.531439 0.118539 -0.776501 0.706052" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.118539 -0.776501 0.706052 0.0939969 -0.813574 0.818916" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.118539 -0.776501 0.706052 0.103394 -0.829052 0.777011" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0984026 -0.637516 0.531439 0.242954 -0.739123 0.654162" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.242954 -0.739123 0.654162 0.289056 -0.816441 0.712992" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.242954 -0.739123 0.654162 0.368644 -0.796238 0.674671" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.296331 0.110679 -0.521947 0.493419" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.110679 -0.521947 0.493419 0.236113 -0.578205 0.600294" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.236113 -0.578205 0.600294 0.319594 -0.627014 0.641142" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.236113 -0.578205 0.600294 0.332815 -0.572616 0.671829" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.110679 -0.521947 0.493419 0.213925 -0.581617 0.610228" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.213925 -0.581617 0.610228 0.296876 -0.58246 0.676749" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.213925 -0.581617 0.610228 0.316399 -0.62526 0.640641" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.213925 -0.581617 0.610228 0.245365 -0.625114 0.704236" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.296331 0.0149326 -0.471001 0.436283" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00848528" fromto="0.0149326 -0.471001 0.436283 -0.0207921 -0.395718 0.506728" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0207921 -0.395718 0.506728 -0.00633229 -0.338343 0.535455" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0207921 -0.395718 0.506728 -0.0711908 -0.365031 0.539471" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0207921 -0.395718 0.506728 -0.0454411 -0.325371 0.512547" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0149326 -0.471001 0.436283 0.0107435 -0.398356 0.484226" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0107435 -0.398356 0.484226 0.0178824 -0.333736 0.488484" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0107435 -0.398356 0.484226 0.0293066 -0.346344 0.512521" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0107435 -0.398356 0.484226 -0.0211033 -0.342873 0.49479" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.1628 -0.671514 0.703292 -0.00162048 -0.378769 0.64021" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105022 0.0431397 0.001" pos="-0.135882 -0.399985 0.59482" quat="0.292421 0.0105579 -0.0458674 0.955131" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0653683 0.0225812 0.001" pos="-0.204209 -0.412421 0.451294" quat="0.27786 -0.321985 0.359475 0.830601" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0751248 0.0250865 0.001" pos="0.0593586 -0.451355 0.583089" quat="0.848786 -0.487433 -0.0617182 0.195352" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0510939 0.0211477 0.001" pos="-0.21657 -0.339965 0.506057" quat="0.00926554 -0.205854 0.077135 -0.975494" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0447429 0.015 0.001" pos="0.0889965 -0.758365 0.832965" quat="0.576743 0.301906 -0.0829615 0.754544" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0710861 0.0295864 0.001" pos="-0.155375 -0.754043 0.552946" quat="0.753367 -0.00168957 -0.174112 -0.634129" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0630939 0.0242807 0.001" pos="0.0472383 -0.337393 0.423286" quat="0.788955 -0.301504 0.357631 0.398429" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0661078 0.0206501 0.001" pos="-0.167171 -0.586047 0.649475" quat="0.755122 0.013743 -0.654891 -0.0268205" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0910545 0.0347683 0.001" pos="-0.24747 -0.458396 0.545796" quat="0.385674 -0.178792 0.0590036 0.903221" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124607 0.0418048 0.001" pos="-0.00094863 -0.260729 0.38858" quat="0.599522 -0.440024 0.144875 0.652659" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.106597 0.0379685 0.001" pos="-0.200306 -0.262361 0.55953" quat="0.484996 0.25541 -0.255376 0.796447" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0629815 0.020533 0.001" pos="0.317958 -0.697747 0.62366" quat="0.727209 -0.183996 0.279816 -0.599179" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0658953 0.021054 0.001" pos="0.292836 -0.629929 0.770275" quat="0.837254 -0.32532 -0.204816 0.388875" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0795515 0.0261942 0.001" pos="-0.0999051 -0.397724 0.622747" quat="0.22823 -0.539839 -0.0273301 -0.809777" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109021 0.0378416 0.001" pos="0.315274 -0.749459 0.627467" quat="0.686985 -0.128876 0.204552 -0.685274" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.10449 0.0453104 0.001" pos="0.0953018 -0.516884 0.60881" quat="0.989795 0.0266417 -0.0244153 -0.137839" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0958189 0.0336528 0.001" pos="-0.140057 -0.663568 0.638924" quat="0.788461 -0.257965 -0.0881216 -0.551379" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0598545 0.021402 0.001" pos="-0.145995 -0.269878 0.524873" quat="0.437107 0.408502 0.0143221 0.80116" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0673821 0.0298887 0.001" pos="0.356807 -0.504567 0.642504" quat="0.859145 -0.127237 0.0404008 0.494013" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107059 0.0410767 0.001" pos="-0.295999 -0.54619 0.55777" quat="0.106478 -0.144048 -0.0139815 0.983726" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.118566 0.05 0.001" pos="-0.175581 -0.419964 0.489037" quat="0.159857 0.180041 -0.112935 -0.96399" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.067843 0.0282464 0.001" pos="-0.0854492 -0.358017 0.579003" quat="0.851271 -0.144717 -0.323306 0.387128" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0742847 0.0329903 0.001" pos="0.342006 -0.815108 0.593919" quat="0.788793 0.208543 0.397041 -0.420327" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.115934 0.0414568 0.001" pos="-0.195118 -0.324977 0.557708" quat="0.489329 0.274544 0.128654 0.817699" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.104311 0.0443995 0.001" pos="-0.13388 -0.780313 0.522549" quat="0.775803 -0.0207799 0.0542543 -0.628295" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0626765 0.0199076 0.001" pos="-0.206695 -0.657985 0.471013" quat="-0.09576 -0.400614 -0.257675 0.874038" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0733775 0.0295937 0.001" pos="0.365239 -0.80928 0.74232" quat="0.787286 -0.294926 -0.393745 -0.371705" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.074719 0.0249455 0.001" pos="0.298696 -0.62599 0.801" quat="0.783686 -0.403342 -0.314201 0.352745" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0729889 0.0248813 0.001" pos="-0.0172117 -0.562976 0.640769" quat="0.697329 -0.179217 -0.153614 -0.676769" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114984 0.0453164 0.001" pos="0.231705 -0.813783 0.742313" quat="0.666503 -0.378794 0.331342 -0.550002" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0972845 0.0377854 0.001" pos="-0.243244 -0.342162 0.568732" quat="-0.054594 0.402767 0.26796 0.873496" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0566519 0.0254185 0.001" pos="0.248714 -0.793692 0.753918" quat="0.753703 -0.259808 0.432351 -0.421313" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0554242 0.0239308 0.001" pos="-0.187511 -0.379007 0.515083" quat="0.462001 0.170274 0.339127 0.801595" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0846257 0.0332119 0.001" pos="-0.200283 -0.661372 0.640824" quat="0.302845 -0.52725 -0.178963 -0.773476" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0634713 0.0197686 0.001" pos="-0.0401457 -0.347412 0.424576" quat="0.182671 -0.483495 -0.0187051 0.85587" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103789 0.0395441 0.001" pos="0.408159 -0.858583 0.767744" quat="0.813467 0.0677769 -0.504962 -0.280521" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.067108 0.0293213 0.001" pos="0.358359 -0.777939 0.596365" quat="0.873447 -0.0024317 0.485232 -0.0404357" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0625721 0.0236539 0.001" pos="0.322104 -0.56947 0.748594" quat="0.0310499 0.655737 -0.00479621 0.754335" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0554067 0.0204363 0.001" pos="-0.165223 -0.367487 0.520909" quat="0.446086 -0.0756205 0.126289 0.882802" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0737543 0.0262635 0.001" pos="0.04716 -0.478817 0.60363" quat="0.983112 0.0917606 -0.157801 -0.0130205" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0600722 0.0228536 0.001" pos="-0.195949 -0.654395 0.545014" quat="0.581412 0.302412 -0.0475208 -0.753823" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113576 0.0422992 0.001" pos="-0.0719544 -0.419169 0.665407" quat="0.592616 0.280777 -0.166987 0.736265" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0954626 0.037214 0.001" pos="0.357873 -0.867449 0.734034" quat="0.774542 -0.057746 -0.339381 -0.530633" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124791 0.040448 0.001" pos="0.120028 -0.645756 0.743347" quat="0.242745 -0.179173 -0.434208 -0.848785" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0706479 0.0251967 0.001" pos="0.292071 -0.648575 0.725955" quat="0.709568 -0.0766075 -0.38385 -0.585921" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0848141 0.0342554 0.001" pos="-0.0943985 -0.447992 0.65107" quat="0.272886 0.487505 0.359309 0.747508" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0631473 0.0192363 0.001" pos="-0.213911 -0.699978 0.514064" quat="0.447248 0.363323 -0.0998231 -0.811173" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.065141 0.023216 0.001" pos="0.369065 -0.575665 0.621945" quat="0.842311 -0.467991 -0.070704 0.25787" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0695254 0.0239856 0.001" pos="0.282552 -0.503879 0.668122" quat="0.777721 0.1861 -0.0219989 0.600027" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0403184 0.0175323 0.001" pos="0.262838 -0.741238 0.744605" quat="0.924115 0.216584 0.209623 -0.234864" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114716 0.0346797 0.001" pos="0.342886 -0.727693 0.73029" quat="0.969727 0.170232 0.169979 -0.0419261" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121866 0.0371193 0.001" pos="-0.184783 -0.251303 0.39994" quat="0.660669 0.0197315 0.495079 0.563936" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.103773 0.0331269 0.001" pos="-0.0813734 -0.281696 0.604316" quat="0.521348 0.227928 -0.451964 0.687004" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.11288 0.0498934 0.001" pos="-0.243513 -0.675035 0.449423" quat="0.125958 0.463399 -0.113266 -0.869809" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.105512 0.0393865 0.001" pos="-0.257105 -0.376874 0.55939" quat="0.142429 -0.299644 -0.180405 -0.925949" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0561646 0.0248766 0.001" pos="-0.0667377 -0.317814 0.545528" quat="0.26172 0.203382 0.187948 0.924562" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0553151 0.0196616 0.001" pos="-0.0907928 -0.30789 0.503486" quat="0.592317 -0.0988652 0.308904 0.73754" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0714553 0.0313985 0.001" pos="-0.206261 -0.631853 0.539123" quat="0.499199 0.0895081 0.210014 -0.835873" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.120922 0.0393335 0.001" pos="-0.158918 -0.480814 0.647125" quat="0.244613 -0.641794 -0.0386908 -0.725788" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0758064 0.0334377 0.001" pos="-0.231204 -0.503044 0.623823" quat="0.43025 0.206663 0.0147531 0.878611" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114035 0.0360265 0.001" pos="-0.133719 -0.791086 0.530917" quat="0.770428 -0.0727607 0.0527497 -0.631161" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0933078 0.0408134 0.001" pos="0.0966905 -0.305629 0.443421" quat="0.906243 -0.0876367 0.29378 0.291097" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.11724 0.05 0.001" pos="0.390468 -0.549149 0.578501" quat="0.938968 -0.221784 0.111065 0.23836" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0910457 0.040413 0.001" pos="0.130215 -0.752694 0.832706" quat="0.614708 0.460814 -0.267456 0.581595" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.111886 0.05 0.001" pos="-0.0686636 -0.578803 0.670662" quat="0.486012 -0.272211 -0.109398 -0.823241" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.119572 0.05 0.001" pos="0.0324644 -0.931603 0.800227" quat="0.517278 -0.0573124 0.22104 -0.824791" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0694139 0.0210719 0.001" pos="-0.178675 -0.3889 0.417679" quat="0.258905 0.386065 0.324461 -0.8238" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124761 0.0439738 0.001" pos="0.237007 -0.839212 0.837606" quat="0.166108 -0.543446 -0.072438 -0.819651" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.106566 0.0469718 0.001" pos="-0.24805 -0.395607 0.404061" quat="0.0629018 0.408708 -0.267774 -0.870229" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0580319 0.0249623 0.001" pos="0.386636 -0.541634 0.633397" quat="0.890103 -0.27603 0.202256 0.301025" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0443485 0.016257 0.001" pos="-0.16237 -0.524968 0.613821" quat="0.687613 0.151718 -0.450207 0.549075" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117803 0.0429136 0.001" pos="0.380027 -0.67933 0.626144" quat="0.883499 0.116897 0.0373381 -0.452074" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116512 0.0474634 0.001" pos="0.346969 -0.595676 0.816894" quat="0.850744 -0.215684 -0.23787 0.416092" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0460604 0.017783 0.001" pos="0.304447 -0.716121 0.738219" quat="0.776288 -0.517368 0.357403 0.0443922" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0896546 0.0379201 0.001" pos="-0.000308984 -0.838686 0.787284" quat="0.0454669 -0.0498072 0.0134089 -0.997633" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0913593 0.0362001 0.001" pos="-0.0753405 -0.29482 0.478803" quat="0.462009 -0.0592459 0.291388 0.835542" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106576 0.0349779 0.001" pos="0.302401 -0.532437 0.746056" quat="0.676045 0.551441 0.0262397 0.488044" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.123583 0.05 0.001" pos="-0.272131 -0.426861 0.434418" quat="0.286304 0.164701 0.115385 -0.936798" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.079782 0.034528 0.001" pos="0.199233 -0.72768 0.874712" quat="0.0356814 0.583256 -0.00975582 0.811445" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111727 0.0440806 0.001" pos="-0.0535824 -0.640868 0.560482" quat="0.680288 0.166306 -0.0821418 -0.709086" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0871957 0.0356742 0.001" pos="-0.27065 -0.579654 0.569614" quat="0.171257 0.224006 -0.484129 -0.828318" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0453156 0.015 0.001" pos="-0.148766 -0.33936 0.43641" quat="0.479305 -0.402276 0.225242 0.746798" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0585583 0.0209063 0.001" pos="0.320612 -0.687173 0.677604" quat="0.594832 -0.436018 0.0628422 -0.672394" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0658878 0.0219214 0.001" pos="-0.206943 -0.455185 0.571954" quat="0.571207 0.0537243 0.20884 0.791973" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0757372 0.0291239 0.001" pos="-0.0966628 -0.345905 0.452413" quat="-0.0348941 -0.230172 -0.290915 0.927993" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0840652 0.0360512 0.001" pos="-0.136062 -0.56318 0.642193" quat="0.670864 0.339503 -0.600701 0.27173" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121356 0.0407469 0.001" pos="0.367977 -0.759269 0.706039" quat="0.865599 0.313434 0.218537 -0.323634" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0784937 0.0342084 0.001" pos="0.311488 -0.711732 0.754059" quat="0.986912 -0.0890973 0.107318 0.0809321" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0522876 0.0190899 0.001" pos="-0.204994 -0.358871 0.533658" quat="-0.0266609 0.381153 0.104826 0.918163" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113044 0.0448285 0.001" pos="0.327966 -0.767585 0.698182" quat="0.731969 0.526228 0.0558444 -0.42917" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0668445 0.0261053 0.001" pos="0.0694586 -0.744735 0.849956" quat="0.575384 -0.0751895 -0.518514 0.628031" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0644731 0.0270645 0.001" pos="0.179515 -0.650925 0.737906" quat="0.271844 -0.138283 -0.426492 -0.851518" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115331 0.0383311 0.001" pos="0.325313 -0.547634 0.717289" quat="0.852221 -0.129243 -0.489632 0.131438" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0628586 0.0208289 0.001" pos="0.29423 -0.754416 0.748243" quat="0.897095 0.335081 0.178082 -0.226338" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113051 0.0442533 0.001" pos="0.400669 -0.624587 0.584615" quat="0.902221 0.266406 0.197661 -0.275599" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.110357 0.046563 0.001" pos="0.096244 -0.917859 0.746781" quat="0.58614 -0.335147 0.420813 -0.605833" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.106966 0.043848 0.001" pos="-0.0696481 -0.634483 0.557919" quat="0.651592 -0.0183736 0.14011 -0.745291" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0552053 0.0212312 0.001" pos="-0.217076 -0.572492 0.528824" quat="0.0591033 0.238329 -0.191426 -0.950296" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0753377 0.033871 0.001" pos="-0.136886 -0.415955 0.519706" quat="0.235516 0.0978893 -0.130513 -0.95808" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0531173 0.0173425 0.001" pos="-0.0994549 -0.292523 0.511636" quat="0.720533 0.256451 -0.0958235 0.63709" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0622097 0.0217273 0.001" pos="0.0797508 -0.878948 0.726369" quat="0.329662 0.457125 -0.412952 -0.715423" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0505947 0.0153072 0.001" pos="0.286938 -0.652838 0.662946" quat="0.93678 -0.0554543 0.150934 -0.310786" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0769106 0.0324995 0.001" pos="0.145886 -0.763785 0.876153" quat="0.882698 0.0559036 -0.331989 0.327874" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0904115 0.0339786 0.001" pos="-0.137254 -0.290971 0.37757" quat="0.295594 -0.592995 0.106445 0.741384" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0400292 0.0158189 0.001" pos="-0.18925 -0.429897 0.469022" quat="-0.0580553 -0.408026 -0.150484 0.898609" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113771 0.0435797 0.001" pos="0.352809 -0.893914 0.632272" quat="0.856659 0.116954 0.312109 -0.393759" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0587867 0.0183223 0.001" pos="-0.214033 -0.352403 0.435385" quat="0.186228 0.284843 0.200429 -0.918701" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.064408 0.0203757 0.001" pos="-0.128018 -0.494287 0.600784" quat="0.14069 0.117998 0.18447 0.965533" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.085892 0.032951 0.001" pos="-0.0601675 -0.394357 0.625538" quat="0.539189 -0.0881093 -0.32491 0.771975" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0579069 0.0240844 0.001" pos="0.278225 -0.731588 0.71594" quat="0.859821 -0.273564 0.377678 -0.207917" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0510596 0.0202003 0.001" pos="-0.248499 -0.562895 0.570219" quat="0.195158 -0.0623807 -0.0368131 0.978094" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0540864 0.017889 0.001" pos="-0.212228 -0.688423 0.513868" quat="0.529491 0.190017 0.250628 -0.787857" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.108772 0.0363182 0.001" pos="0.359247 -0.613844 0.670082" quat="0.982185 -0.186633 0.0212984 -0.00519975" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0750222 0.0325605 0.001" pos="-0.145104 -0.659441 0.567467" quat="0.781961 0.0993924 -0.13376 -0.600638" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0490129 0.0177404 0.001" pos="0.286077 -0.601576 0.736879" quat="0.431771 -0.478771 -0.315905 -0.696101" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0677985 0.0236101 0.001" pos="0.301957 -0.681185 0.682142" quat="0.882769 0.251744 0.0353969 -0.395084" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.051297 0.0187582 0.001" pos="0.259971 -0.65411 0.832587" quat="0.65464 0.367607 -0.198568 0.629985" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.114766 0.0491804 0.001" pos="-0.0148703 -0.265425 0.392286" quat="0.71665 -0.0679385 0.503088 0.478226" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.107821 0.0441212 0.001" pos="-0.270999 -0.581466 0.486365" quat="0.263562 -0.261979 0.0843472 0.924547" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.10828 0.0341744 0.001" pos="-0.124668 -0.232049 0.493552" quat="0.661558 0.329444 0.237803 0.630283" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.107794 0.0343306 0.001" pos="-0.123073 -0.670396 0.621848" quat="0.768255 -0.311221 -0.0986756 -0.550626" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0449816 0.018455 0.001" pos="-0.172862 -0.495142 0.521371" quat="0.537705 0.174887 -0.302926 -0.767153" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.101137 0.032675 0.001" pos="-0.246862 -0.689909 0.612546" quat="0.0407802 -0.39312 0.103187 -0.912768" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0653448 0.0237587 0.001" pos="0.289821 -0.691176 0.656464" quat="0.639618 -0.168595 -0.0457129 -0.748582" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0740607 0.0261518 0.001" pos="0.0693504 -0.483948 0.600705" quat="0.998017 0.0611853 0.0147841 0.000727101" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0785543 0.0299976 0.001" pos="0.245474 -0.656691 0.867807" quat="0.3906 0.561326 -0.0990851 0.72286" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0817071 0.0304491 0.001" pos="-0.239132 -0.601855 0.486343" quat="0.0213404 -0.382837 -0.365705 0.84808" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0512679 0.0156261 0.001" pos="0.281187 -0.674723 0.681818" quat="0.85672 0.219129 0.0375481 -0.465407" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0505643 0.0165554 0.001" pos="0.342523 -0.583539 0.66993" quat="0.584991 0.702554 0.0338459 0.403803" material="leaf"/>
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
    <body name="avocado" pos="0.00654332 -0.373363 0.548775" quat="0.999232 0.0252449 0.0299624 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.019638 0.019638 0.024742" pos="0 0 -0.00509584" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0153308 0.0153308 0.0231365" pos="0 0 0.00670138" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0278378 -0.00151471 -8.87632e-05 0.0488715" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00151471 -8.87632e-05 0.0488715 -0.00605883 -0.000355053 0.0699051" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00605883 -0.000355053 0.0699051 -0.0136324 -0.000798869 0.0909388" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0459048 -0.0444898 0.516601" xyaxes="-0.992914 0.118838 0 0.0114896 0.0959981 0.995315" fovy="69.4"/>
  </worldbody>
</mujoco>
