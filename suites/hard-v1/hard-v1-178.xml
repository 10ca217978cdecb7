<mujoco model="hard-v1-178">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.310971" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.310971 -0.0353151 -0.597624 0.527843" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0353151 -0.597624 0.527843 -0.116086 -0.733443 0.594203" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.116086 -0.733443 0.594203 -0.202234 -0.779595 0.64749" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.116086 -0.733443 0.594203 -0.216126 -0.788467 0.616765" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.116086 -0.733443 0.594203 -0.200647 -0.78241 0.644785" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0353151 -0.597624 0.527843 -0.0474065 -0.638586 0.701613" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0474065 -0.638586 0.701613 -0.109635 -0.63909 0.802228" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0474065 -0.638586 0.701613 -0.0577745 -0.612195 0.836118" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0474065 -0.638586 0.701613 0.000103408 -0.69508 0.811695" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0353151 -0.597624 0.527843 -0.156978 -0.593218 0.66041" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.156978 -0.593218 0.66041 -0.261791 -0.586628 0.705396" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.156978 -0.593218 0.66041 -0.233394 -0.633702 0.758724" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.310971 0.0241113 -0.579563 0.455653" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0241113 -0.579563 0.455653 -0.0270121 -0.57442 0.567822" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0270121 -0.57442 0.567822 -0.0971048 -0.569116 0.625286" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0270121 -0.57442 0.567822 -0.0325361 -0.564625 0.652193" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0241113 -0.579563 0.455653 0.106722 -0.612354 0.511738" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.106722 -0.612354 0.511738 0.16438 -0.606147 0.544784" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.106722 -0.612354 0.511738 0.174335 -0.60388 0.536957" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.310971 0.0801872 -0.501762 0.447984" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0801872 -0.501762 0.447984 0.164504 -0.521929 0.503822" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.164504 -0.521929 0.503822 0.229249 -0.523412 0.501742" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.164504 -0.521929 0.503822 0.219935 -0.571469 0.533751" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0801872 -0.501762 0.447984 0.183912 -0.478556 0.478348" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.183912 -0.478556 0.478348 0.255845 -0.453166 0.452685" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.183912 -0.478556 0.478348 0.251139 -0.435324 0.476759" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0801872 -0.501762 0.447984 0.173705 -0.502225 0.486856" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.173705 -0.502225 0.486856 0.237707 -0.500801 0.486445" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.173705 -0.502225 0.486856 0.242173 -0.536798 0.502162" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.310971 0.0445857 -0.413216 0.493185" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0445857 -0.413216 0.493185 0.108927 -0.305774 0.535669" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.108927 -0.305774 0.535669 0.166443 -0.245689 0.541699" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.108927 -0.305774 0.535669 0.133719 -0.24102 0.539612" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.108927 -0.305774 0.535669 0.109899 -0.240121 0.584296" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0445857 -0.413216 0.493185 0.000251267 -0.314425 0.591205" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.000251267 -0.314425 0.591205 -0.0500149 -0.237202 0.629107" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.000251267 -0.314425 0.591205 -0.0451683 -0.284811 0.692329" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.310971 -0.103012 -0.502105 0.553509" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.103012 -0.502105 0.553509 -0.237195 -0.504464 0.654089" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.237195 -0.504464 0.654089 -0.280499 -0.488696 0.759403" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.237195 -0.504464 0.654089 -0.327928 -0.455705 0.722975" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.103012 -0.502105 0.553509 -0.218614 -0.570574 0.687602" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.218614 -0.570574 0.687602 -0.324598 -0.625829 0.744875" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.218614 -0.570574 0.687602 -0.323862 -0.557214 0.748209" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.218614 -0.570574 0.687602 -0.321528 -0.554703 0.744827" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.103012 -0.502105 0.553509 -0.14036 -0.428431 0.696039" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.14036 -0.428431 0.696039 -0.170036 -0.339353 0.769003" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.14036 -0.428431 0.696039 -0.143808 -0.402317 0.795603" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.14036 -0.428431 0.696039 -0.204572 -0.415772 0.798464" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="-0.1404 -0.428128 0.697195 0.0584868 -0.356021 0.685169" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.048553 0.0161719 0.001" pos="-0.338549 -0.594756 0.702398" quat="0.345083 0.156679 0.198508 -0.903861" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0496978 0.0182045 0.001" pos="-0.277491 -0.672366 0.731406" quat="0.377314 0.129775 0.256789 -0.880257" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0555315 0.0219332 0.001" pos="0.173979 -0.543487 0.514559" quat="0.82037 -0.145414 0.00610075 0.553002" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.11094 0.0374086 0.001" pos="0.290953 -0.630194 0.500828" quat="0.807716 -0.334578 0.190262 -0.446601" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0941863 0.0308258 0.001" pos="-0.336378 -0.730446 0.715923" quat="0.610509 0.270805 -0.10939 -0.736191" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0437604 0.0164339 0.001" pos="-0.0532156 -0.338157 0.707437" quat="0.59291 0.169706 -0.565702 -0.547393" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0917258 0.0318986 0.001" pos="-0.0786699 -0.749594 0.858741" quat="0.129796 -0.337798 0.440329 -0.821679" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0477645 0.0174122 0.001" pos="-0.0585077 -0.669272 0.815955" quat="0.864576 -0.0855339 -0.380272 -0.317152" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0642904 0.0240084 0.001" pos="-0.0972731 -0.325758 0.748843" quat="0.918296 -0.196513 -0.135212 0.315963" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.082338 0.030544 0.001" pos="-0.27025 -0.557081 0.698291" quat="0.281367 -0.035685 -0.0707629 0.956322" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0476508 0.0203931 0.001" pos="-0.294297 -0.538833 0.681228" quat="0.487089 -0.0576428 0.299115 0.818506" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103472 0.0356504 0.001" pos="0.0609915 -0.151513 0.523402" quat="0.440165 -0.316074 -0.0262078 0.840038" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0964048 0.0341628 0.001" pos="-0.0446305 -0.375031 0.756653" quat="0.561412 -0.428671 0.0124021 -0.707746" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0895288 0.0391985 0.001" pos="-0.0280249 -0.512311 0.844148" quat="0.664518 0.448017 0.29352 0.521097" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0640838 0.025386 0.001" pos="-0.349242 -0.435026 0.651852" quat="0.15196 -0.398953 -0.242343 0.871214" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0894961 0.0358054 0.001" pos="0.259492 -0.264652 0.49809" quat="0.941844 -0.241156 0.231065 -0.0371736" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.100155 0.0432002 0.001" pos="-0.086421 -0.533095 0.817539" quat="0.716516 0.085979 -0.193565 0.664639" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0643107 0.0206024 0.001" pos="-0.347125 -0.598019 0.811887" quat="0.411413 0.393653 -0.367731 0.735221" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0596161 0.0191348 0.001" pos="0.260494 -0.365488 0.501313" quat="0.678964 0.318892 0.0666723 0.657929" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0778466 0.0338236 0.001" pos="-0.110784 -0.680447 0.870062" quat="0.451674 0.102585 -0.560605 -0.686432" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0558789 0.0236896 0.001" pos="-0.237112 -0.819022 0.677179" quat="0.326589 -0.49528 -0.0921479 -0.799716" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0511359 0.016846 0.001" pos="-0.240349 -0.587588 0.805619" quat="0.59218 0.311038 -0.226879 0.707887" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0982045 0.0412338 0.001" pos="0.235748 -0.674012 0.494042" quat="0.858813 0.328459 0.0948747 -0.381516" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117234 0.0425214 0.001" pos="-0.234183 -0.802184 0.725871" quat="0.334747 -0.435165 -0.312448 -0.775211" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106486 0.0339674 0.001" pos="-0.302558 -0.765594 0.580424" quat="-0.0150028 -0.294741 -0.242551 0.92416" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0768241 0.0265844 0.001" pos="0.080389 -0.701639 0.774731" quat="0.984328 0.116021 0.0861945 -0.101037" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0646278 0.0267328 0.001" pos="-0.328263 -0.386235 0.692668" quat="0.65091 0.0309551 0.241128 0.719177" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124716 0.05 0.001" pos="0.219423 -0.490875 0.481218" quat="0.834601 -0.157112 0.115247 0.515243" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0773756 0.0343876 0.001" pos="-0.210478 -0.503572 0.754345" quat="0.517488 -0.0234303 -0.115693 -0.847509" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0518693 0.0215323 0.001" pos="0.165896 -0.20223 0.490881" quat="0.47065 -0.523827 0.0173837 0.709783" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.042784 0.0178115 0.001" pos="0.252674 -0.481992 0.411448" quat="0.801871 -0.196785 0.558169 -0.0820138" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0444792 0.017743 0.001" pos="-0.0809231 -0.607678 0.843782" quat="0.854988 0.101757 -0.366607 0.352477" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0903644 0.0271752 0.001" pos="-0.219226 -0.329352 0.798006" quat="0.369597 -0.072306 -0.228062 0.897863" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.075791 0.0247605 0.001" pos="-0.20822 -0.289349 0.708326" quat="0.253423 -0.450101 -0.316628 0.795571" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0936442 0.0393998 0.001" pos="-0.389265 -0.588375 0.675122" quat="0.157414 -0.249743 0.145565 0.944278" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.101249 0.0394896 0.001" pos="-0.110815 -0.195393 0.662237" quat="0.395716 -0.225694 -0.221591 0.862188" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.102022 0.0324493 0.001" pos="0.0456736 -0.226002 0.719244" quat="0.865261 0.290206 -0.147144 0.381383" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0704067 0.0233457 0.001" pos="-0.330213 -0.373334 0.706872" quat="0.625476 -0.276101 -0.184241 0.706119" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102124 0.0403471 0.001" pos="0.310635 -0.569632 0.543453" quat="0.902762 -0.0921106 -0.233875 -0.349054" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0691361 0.0309884 0.001" pos="0.18368 -0.22059 0.466434" quat="0.797578 0.0315315 0.564551 0.210136" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0690851 0.0301324 0.001" pos="0.330935 -0.437337 0.487055" quat="0.945865 0.22771 -0.181588 0.143227" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0616584 0.0267952 0.001" pos="-0.0426177 -0.755037 0.80764" quat="0.469832 0.190146 -0.422988 -0.751121" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0976726 0.0366164 0.001" pos="-0.0729631 -0.774695 0.8436" quat="0.314558 -0.277147 0.303709 -0.855572" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0731285 0.0297687 0.001" pos="-0.265924 -0.407993 0.74321" quat="0.61306 0.502627 0.0351015 0.608516" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.102278 0.0402606 0.001" pos="0.0903717 -0.18153 0.546343" quat="0.612541 -0.0246896 -0.0981777 0.783929" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.113126 0.0363185 0.001" pos="-0.199633 -0.904607 0.631865" quat="0.680896 0.16917 -0.101942 -0.705244" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108619 0.0341806 0.001" pos="0.31811 -0.531597 0.397873" quat="0.893013 -0.156112 0.3236 -0.270997" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.114299 0.05 0.001" pos="-0.156155 -0.481506 0.561194" quat="0.429365 -0.00208965 0.406637 0.806404" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0470054 0.0195453 0.001" pos="0.215353 -0.63331 0.500956" quat="0.818881 0.400243 0.171822 -0.373787" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0673311 0.0277683 0.001" pos="-0.227088 -0.795161 0.541278" quat="0.471064 0.206286 0.6445 -0.565831" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.108373 0.0482734 0.001" pos="0.0144126 -0.695726 0.890504" quat="0.623691 -0.634991 0.0934968 -0.446156" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0953895 0.0418624 0.001" pos="-0.312447 -0.536885 0.627409" quat="0.240975 -0.365841 -0.0377791 0.898145" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.079713 0.026455 0.001" pos="-0.184602 -0.263134 0.714699" quat="0.626559 -0.174717 0.258375 0.714241" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.114872 0.0416535 0.001" pos="-0.24327 -0.523203 0.72628" quat="0.404624 -0.0986281 0.202833 -0.886234" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.049517 0.0188632 0.001" pos="-0.362063 -0.526843 0.7038" quat="0.392602 -0.146875 0.516046 0.746986" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0739302 0.0273282 0.001" pos="-0.235268 -0.568214 0.813046" quat="0.605581 0.288521 -0.256735 0.695784" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.111704 0.0496302 0.001" pos="0.253958 -0.219835 0.505738" quat="0.98158 -0.104843 0.125654 0.098589" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.111332 0.0439541 0.001" pos="-0.072499 -0.261433 0.788362" quat="0.927997 -0.157655 -0.135121 0.309368" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0789858 0.0246098 0.001" pos="-0.0713076 -0.721098 0.866984" quat="0.0487937 -0.343097 0.275926 -0.896531" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0508019 0.0181862 0.001" pos="-0.334599 -0.492373 0.761382" quat="0.504999 0.381647 0.292577 0.716743" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0568168 0.0253191 0.001" pos="-0.25365 -0.782382 0.598139" quat="0.179173 0.277883 0.479631 -0.812793" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.050957 0.021193 0.001" pos="-0.365828 -0.531188 0.701993" quat="0.165394 -0.369884 -0.0744963 0.911197" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.040642 0.0160219 0.001" pos="0.205464 -0.250283 0.503661" quat="0.890659 0.268663 0.342162 -0.132181" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0482257 0.015 0.001" pos="-0.317535 -0.538161 0.763076" quat="0.43469 0.000886692 -0.170194 -0.884352" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0504376 0.021178 0.001" pos="-0.308271 -0.545588 0.768859" quat="0.460861 0.238925 -0.579261 -0.628474" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0940387 0.0305793 0.001" pos="-0.136421 -0.275378 0.596449" quat="-0.0211044 0.078093 -0.552811 -0.829371" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0852163 0.0301166 0.001" pos="-0.197775 -0.318136 0.79508" quat="0.479055 -0.0330441 -0.0645013 0.874788" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0555919 0.0192472 0.001" pos="-0.250294 -0.523996 0.690809" quat="0.548372 -0.0774473 -0.142478 0.82036" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.106164 0.0361646 0.001" pos="0.359578 -0.464816 0.522056" quat="0.967801 -0.104159 -0.177556 -0.144863" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0406893 0.015 0.001" pos="-0.150162 -0.44106 0.80046" quat="0.864326 -0.0908349 -0.42441 -0.254096" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0572058 0.0249228 0.001" pos="-0.218845 -0.40784 0.693231" quat="0.149518 -0.138993 0.137565 0.969227" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0554278 0.0198613 0.001" pos="0.28079 -0.511438 0.454825" quat="0.928936 0.000467202 0.340495 0.145399" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0601839 0.0185125 0.001" pos="0.0379451 -0.575368 0.672663" quat="0.964824 -0.189466 -0.15214 -0.100352" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0690312 0.0218905 0.001" pos="-0.234713 -0.428567 0.71644" quat="0.751606 0.252211 -0.183685 0.581152" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0713529 0.0311725 0.001" pos="0.279329 -0.427013 0.483935" quat="0.863419 -0.114778 -0.0480296 0.488904" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106959 0.0408376 0.001" pos="-0.311713 -0.719929 0.626669" quat="0.279685 -0.0145732 -0.217827 0.934941" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0620625 0.0201393 0.001" pos="-0.388692 -0.583963 0.736056" quat="0.280954 -0.0721633 -0.0419055 0.956086" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0979021 0.0369251 0.001" pos="-0.186089 -0.591801 0.738525" quat="0.117516 -0.219988 -0.507856 0.824547" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.069789 0.0277148 0.001" pos="0.206635 -0.679266 0.552354" quat="0.851068 -0.157677 0.040036 -0.499217" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0546616 0.0206396 0.001" pos="0.144656 -0.580039 0.596174" quat="0.604134 0.382422 -0.386891 0.582315" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119482 0.0414312 0.001" pos="-0.268567 -0.724349 0.52517" quat="0.0204182 -0.353013 -0.344556 0.869624" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0689867 0.0253574 0.001" pos="-0.144927 -0.687158 0.735117" quat="0.28482 0.146827 -0.142769 -0.936449" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0948178 0.0299716 0.001" pos="-0.320502 -0.628551 0.809263" quat="0.531023 -0.30264 -0.264631 -0.745918" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.071401 0.0234063 0.001" pos="-0.360786 -0.55646 0.738828" quat="0.330813 0.0375773 -0.0811091 0.939453" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0533411 0.0204644 0.001" pos="-0.0140838 -0.192893 0.662525" quat="0.852956 -0.133046 -0.357774 0.356037" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.108932 0.0384583 0.001" pos="-0.23543 -0.862592 0.568505" quat="0.359811 0.424576 -0.170683 -0.813104" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0489465 0.015 0.001" pos="-0.0889847 -0.329181 0.702631" quat="0.359871 -0.137772 0.0731953 -0.919866" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0753426 0.0264579 0.001" pos="-0.257907 -0.721622 0.616313" quat="0.278659 0.0170891 -0.0868109 0.956306" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0649056 0.0273907 0.001" pos="-0.380504 -0.590889 0.707212" quat="0.242154 -0.135259 0.299964 0.912737" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0446587 0.0162452 0.001" pos="-0.238041 -0.802633 0.565403" quat="-0.130988 0.503078 -0.471807 -0.712146" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.109193 0.0407016 0.001" pos="-0.32091 -0.658363 0.632503" quat="0.314373 0.2829 0.00456834 -0.906155" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0723505 0.0271243 0.001" pos="-0.26584 -0.370754 0.761098" quat="0.311261 -0.0518796 0.281284 0.906258" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0673085 0.0258702 0.001" pos="0.237754 -0.609965 0.476541" quat="0.732512 -0.0570577 0.241504 -0.633914" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.123185 0.05 0.001" pos="0.225711 -0.31419 0.448933" quat="0.572511 -0.399207 -0.280373 0.65898" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0962053 0.032817 0.001" pos="0.287428 -0.568412 0.40794" quat="0.84267 -0.127321 0.512532 -0.104915" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0784706 0.0318644 0.001" pos="-0.190476 -0.862838 0.63781" quat="0.642806 -0.278889 0.081094 -0.708834" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0847675 0.0377796 0.001" pos="-0.286286 -0.741233 0.660674" quat="0.310361 0.12276 -0.3979 0.854565" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0531175 0.0197724 0.001" pos="-0.174931 -0.368709 0.837788" quat="0.732387 0.425661 -0.0896835 0.523811" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0448458 0.016801 0.001" pos="-0.0389533 -0.187231 0.598091" quat="0.748185 -0.180655 0.199957 0.6063" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.050963 0.022141 0.001" pos="0.180428 -0.656916 0.506176" quat="0.857754 0.270678 0.0199571 -0.43657" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0507722 0.0200772 0.001" pos="-0.153666 -0.470843 0.779816" quat="0.617507 -0.175825 -0.194379 -0.741611" material="leaf"/>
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
    <geom name="spare_168" type="sphere" size="0.001" pos="218 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_169" type="sphere" size="0.001" pos="219 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0278258 -0.355469 0.583324" quat="0.985024 -0.0903111 0.14687 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200908 0.0200908 0.0222289" pos="0 0 -0.00644075" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142944 0.0142944 0.0201997" pos="0 0 0.00847002" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0266697 -1.27848e-05 -0.00216401 0.0526342" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-1.27848e-05 -0.00216401 0.0526342 -5.1139e-05 -0.00865603 0.0785987" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-5.1139e-05 -0.00865603 0.0785987 -0.000115063 -0.0194761 0.104563" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0441069 -0.0286773 0.625224" xyaxes="-0.998761 0.0497593 0 -0.00632036 -0.126861 0.9919" fovy="69.4"/>
  </worldbody>
</mujoco>
