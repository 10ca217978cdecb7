<mujoco model="hard-v2-197">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264816" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264816 0.0444572 -0.62865 0.52357" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0444572 -0.62865 0.52357 0.0494833 -0.739606 0.673359" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0494833 -0.739606 0.673359 0.0387742 -0.752861 0.784464" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0494833 -0.739606 0.673359 0.0649317 -0.837974 0.737346" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0494833 -0.739606 0.673359 0.024317 -0.784248 0.780459" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0444572 -0.62865 0.52357 0.118282 -0.608374 0.706336" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.118282 -0.608374 0.706336 0.119784 -0.584076 0.851528" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.118282 -0.608374 0.706336 0.180631 -0.548531 0.81843" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.118282 -0.608374 0.706336 0.144787 -0.663669 0.846676" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0444572 -0.62865 0.52357 0.146002 -0.674903 0.697193" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.146002 -0.674903 0.697193 0.211808 -0.751396 0.793661" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.146002 -0.674903 0.697193 0.216533 -0.757634 0.78407" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.146002 -0.674903 0.697193 0.20153 -0.64348 0.822223" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.264816 0.0541943 -0.497479 0.43764" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0541943 -0.497479 0.43764 0.0757318 -0.399199 0.537179" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0757318 -0.399199 0.537179 0.108664 -0.315454 0.581201" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0757318 -0.399199 0.537179 0.0755671 -0.363726 0.620414" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0541943 -0.497479 0.43764 0.0390014 -0.439141 0.531232" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0390014 -0.439141 0.531232 0.0169966 -0.426945 0.600507" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0390014 -0.439141 0.531232 0.0380003 -0.379084 0.570248" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0390014 -0.439141 0.531232 0.0422549 -0.364574 0.569535" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0541943 -0.497479 0.43764 0.0367861 -0.461398 0.562054" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0367861 -0.461398 0.562054 0.0667765 -0.405307 0.622126" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0367861 -0.461398 0.562054 0.0200494 -0.410735 0.623461" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0367861 -0.461398 0.562054 0.0204728 -0.456817 0.641977" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.264816 -0.0401932 -0.492881 0.452851" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0401932 -0.492881 0.452851 -0.0665773 -0.400707 0.562747" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0665773 -0.400707 0.562747 -0.110365 -0.308508 0.619201" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0665773 -0.400707 0.562747 -0.11932 -0.37675 0.645783" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0665773 -0.400707 0.562747 -0.118219 -0.331685 0.613199" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0401932 -0.492881 0.452851 -0.137626 -0.461238 0.566795" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.137626 -0.461238 0.566795 -0.170795 -0.394709 0.641664" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.137626 -0.461238 0.566795 -0.203828 -0.400522 0.612461" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0401932 -0.492881 0.452851 -0.0716597 -0.403967 0.525238" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0716597 -0.403967 0.525238 -0.120419 -0.374314 0.582744" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0716597 -0.403967 0.525238 -0.084245 -0.325661 0.536714" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0716597 -0.403967 0.525238 -0.0898984 -0.369788 0.586637" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.264816 -0.0830759 -0.60737 0.424002" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0830759 -0.60737 0.424002 -0.205584 -0.659408 0.460239" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.205584 -0.659408 0.460239 -0.273328 -0.684673 0.524719" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.205584 -0.659408 0.460239 -0.27396 -0.655592 0.509754" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.205584 -0.659408 0.460239 -0.299631 -0.712138 0.463569" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0830759 -0.60737 0.424002 -0.19161 -0.719416 0.460403" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.19161 -0.719416 0.460403 -0.221242 -0.816999 0.511425" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.19161 -0.719416 0.460403 -0.305081 -0.763379 0.438274" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.19161 -0.719416 0.460403 -0.295197 -0.734628 0.491505" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.0830759 -0.60737 0.424002 -0.204895 -0.667828 0.473761" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.204895 -0.667828 0.473761 -0.279973 -0.732843 0.488738" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.204895 -0.667828 0.473761 -0.300742 -0.666092 0.479565" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.204895 -0.667828 0.473761 -0.312816 -0.668245 0.494661" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="0.129325 -0.597775 0.726188 -0.00663717 -0.364473 0.677262" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.076739 0.0296153 0.001" pos="0.165203 -0.7632 0.871793" quat="0.072441 -0.490655 0.00291052 -0.868332" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0499516 0.017803 0.001" pos="-0.356916 -0.683195 0.473543" quat="0.23373 0.0662499 -0.0539683 0.968539" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0829096 0.0262159 0.001" pos="0.134952 -0.351088 0.577419" quat="0.898228 -0.20333 0.175409 0.347959" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0456427 0.0199439 0.001" pos="-0.0718848 -0.29263 0.487381" quat="0.757743 -0.166537 0.436708 0.455386" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.110987 0.0416094 0.001" pos="-0.0821769 -0.215951 0.578858" quat="0.79939 -0.0633428 0.124185 0.584415" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0446245 0.015 0.001" pos="-0.290796 -0.59939 0.520383" quat="0.598046 0.0340463 -0.10385 0.793975" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0633688 0.028418 0.001" pos="0.106726 -0.610324 0.882981" quat="0.338017 0.401762 0.0356747 0.850329" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.122546 0.0471411 0.001" pos="-0.0921288 -0.472076 0.642342" quat="0.101515 -0.214588 0.0750809 -0.968509" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0965061 0.0348153 0.001" pos="-0.372488 -0.696518 0.404809" quat="0.191763 0.442329 0.09114 -0.871359" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106201 0.0322494 0.001" pos="0.167063 -0.637536 0.886784" quat="0.654468 -0.279806 -0.34004 -0.614616" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.07712 0.0331517 0.001" pos="-0.0532665 -0.811979 0.745817" quat="0.152163 0.15669 -0.499819 -0.838138" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0744862 0.0294283 0.001" pos="0.147372 -0.578578 0.895882" quat="0.450831 -0.333042 -0.443045 -0.699675" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.100663 0.043865 0.001" pos="0.0149362 -0.926206 0.681727" quat="0.473576 0.24413 0.0730912 -0.84308" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0673761 0.0284384 0.001" pos="-0.31276 -0.676671 0.514016" quat="0.1257 0.31638 -0.222046 0.913673" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0682602 0.0240764 0.001" pos="0.200151 -0.587803 0.820339" quat="0.971693 -0.203874 -0.119296 0.00401657" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.084336 0.0291515 0.001" pos="-0.310131 -0.600501 0.544648" quat="0.496644 -0.0121538 -0.351631 0.793444" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0868529 0.0326961 0.001" pos="-0.361651 -0.588393 0.534822" quat="0.500869 0.0969512 -0.233383 0.827806" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106833 0.0374854 0.001" pos="0.309172 -0.789394 0.716726" quat="0.902397 0.301489 0.191602 -0.240983" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0966094 0.0397976 0.001" pos="0.141173 -0.614826 0.887798" quat="0.591063 -0.196017 -0.531736 -0.574003" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0893428 0.0307491 0.001" pos="-0.272979 -0.729713 0.576823" quat="0.66255 0.151964 -0.62114 -0.390025" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.124426 0.0399998 0.001" pos="-0.0400797 -0.246675 0.68477" quat="0.742784 0.461448 -0.0675617 0.480388" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120153 0.0420921 0.001" pos="0.310887 -0.722051 0.833792" quat="0.922397 -0.231849 0.03086 -0.307373" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107123 0.0413527 0.001" pos="0.0756107 -0.522253 0.855531" quat="0.172302 0.358229 0.0972418 0.91243" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.044244 0.0198275 0.001" pos="-0.00743501 -0.437884 0.668376" quat="0.364797 -0.367375 -0.20186 -0.831391" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0548126 0.0216545 0.001" pos="-0.065614 -0.377443 0.616293" quat="0.850246 0.0104482 -0.516457 0.101218" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0508202 0.018382 0.001" pos="0.174011 -0.780976 0.724219" quat="0.435443 0.490097 -0.395226 -0.64342" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0702209 0.0315203 0.001" pos="-0.116073 -0.440542 0.702198" quat="0.600645 -0.397839 -0.096157 -0.686806" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0522798 0.0225834 0.001" pos="-0.216992 -0.422421 0.681968" quat="0.0196648 -0.395334 0.482058 -0.781629" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0485668 0.0182547 0.001" pos="-0.148272 -0.373154 0.595582" quat="0.702714 0.406189 0.226963 0.53823" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0623565 0.0249236 0.001" pos="-0.3133 -0.650888 0.430257" quat="0.242022 -0.206444 0.0361108 0.947366" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.053849 0.0209745 0.001" pos="0.276 -0.763401 0.753394" quat="0.918317 0.335367 0.161215 -0.135027" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0762251 0.0279085 0.001" pos="0.0359434 -0.553093 0.869773" quat="0.141262 0.143253 0.252014 0.94658" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0812685 0.0302339 0.001" pos="-0.185693 -0.320977 0.586338" quat="0.514202 -0.367121 -0.0934202 0.769475" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.114908 0.0402461 0.001" pos="-0.129986 -0.824013 0.578589" quat="0.890887 0.0744175 -0.406452 -0.188623" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10842 0.0379276 0.001" pos="0.149301 -0.730234 0.882205" quat="0.492505 -0.296194 -0.209038 -0.791209" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0978185 0.0297179 0.001" pos="0.325011 -0.757397 0.753079" quat="0.965843 0.218885 0.135494 -0.0296213" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.095992 0.041917 0.001" pos="0.147655 -0.476951 0.859695" quat="0.744644 -0.266571 -0.249441 0.55877" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0423655 0.015 0.001" pos="0.167847 -0.778743 0.790015" quat="0.404651 -0.221088 -0.0613249 -0.885221" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.123346 0.05 0.001" pos="0.187604 -0.889571 0.706912" quat="0.941235 0.245052 0.045999 -0.227838" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101083 0.0408837 0.001" pos="-0.271108 -0.80956 0.6104" quat="0.268804 -0.448981 -0.428819 -0.736393" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.107659 0.0325628 0.001" pos="0.0077857 -0.439753 0.685437" quat="0.273573 -0.385758 0.16171 -0.86614" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0484657 0.0179951 0.001" pos="-0.256103 -0.8457 0.469316" quat="0.224226 0.403334 -0.178744 -0.868962" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0701479 0.0261193 0.001" pos="0.149753 -0.787443 0.829134" quat="0.402099 -0.150917 -0.390561 -0.81425" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108262 0.0453556 0.001" pos="0.219345 -0.319546 0.635297" quat="0.968692 0.102977 -0.225798 0.00687184" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110928 0.0361237 0.001" pos="-0.245173 -0.836962 0.445398" quat="0.701511 0.288451 -0.0400201 -0.650443" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0628277 0.0235055 0.001" pos="-0.0578944 -0.256592 0.643873" quat="0.913841 -0.0446322 -0.190819 0.355655" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0584374 0.0257333 0.001" pos="0.203198 -0.606305 0.850034" quat="0.822512 -0.149839 -0.274106 -0.475277" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0996033 0.0301367 0.001" pos="0.203401 -0.582332 0.899761" quat="0.859371 0.142745 -0.21576 0.441081" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.061869 0.0213034 0.001" pos="-0.323209 -0.659878 0.410412" quat="0.250527 -0.461878 0.333914 0.782564" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.106086 0.0340341 0.001" pos="-0.0271427 -0.495654 0.679014" quat="0.477789 -0.191053 -0.516157 -0.684689" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102527 0.0339008 0.001" pos="0.00691809 -0.875415 0.709083" quat="0.437221 0.430648 -0.434949 -0.658938" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0613951 0.0237075 0.001" pos="-0.168777 -0.335273 0.541106" quat="0.324676 -0.225373 0.106918 0.912338" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110608 0.0398452 0.001" pos="0.00406141 -0.305396 0.590808" quat="0.64663 0.10567 0.0887627 0.750217" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0498926 0.0177813 0.001" pos="-0.291083 -0.697255 0.460332" quat="0.200734 0.280684 0.0014872 -0.938574" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.120666 0.0473583 0.001" pos="-0.236571 -0.315732 0.592784" quat="0.0352473 -0.0596627 -0.0256514 0.997266" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.115145 0.0450082 0.001" pos="-0.223011 -0.29457 0.539359" quat="0.577215 -0.30516 0.0888909 0.752196" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.109956 0.038215 0.001" pos="-0.36892 -0.629983 0.440975" quat="0.251012 -0.0953841 -0.0269821 0.962895" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.09484 0.0362334 0.001" pos="-0.18217 -0.285277 0.565777" quat="0.221199 0.0728588 -0.292609 0.927439" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0944573 0.0309319 0.001" pos="-0.158513 -0.900037 0.477503" quat="0.882799 0.0849148 0.132965 -0.442465" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.123964 0.0442464 0.001" pos="-0.369926 -0.688912 0.560373" quat="0.0419669 0.298437 0.149074 0.941781" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0981608 0.0295331 0.001" pos="-0.350079 -0.863951 0.464076" quat="0.521198 0.171837 -0.450838 -0.703967" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0769983 0.0242112 0.001" pos="0.164058 -0.350701 0.641939" quat="0.943783 0.300354 -0.0908824 0.103926" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.124827 0.0463283 0.001" pos="-0.170793 -0.487247 0.628362" quat="0.440606 -0.247432 -0.0594649 -0.860876" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0778522 0.0335572 0.001" pos="0.218521 -0.554648 0.810379" quat="0.760577 0.170847 0.17132 0.602481" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104194 0.041624 0.001" pos="0.144636 -0.346286 0.55892" quat="0.878472 -0.269236 0.14978 0.365192" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0593148 0.0243072 0.001" pos="0.136469 -0.327063 0.608951" quat="0.856576 -0.419342 -0.147068 0.262299" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0456179 0.0178877 0.001" pos="-0.0357985 -0.453422 0.596352" quat="0.209999 -0.0437232 0.0881998 -0.972733" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.106623 0.039394 0.001" pos="-0.217493 -0.375353 0.661046" quat="0.0370632 -0.272892 0.465033 -0.841368" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0690652 0.0237249 0.001" pos="-0.260473 -0.391669 0.555018" quat="0.13684 -0.318868 0.111718 0.931191" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0554469 0.023582 0.001" pos="0.270258 -0.784791 0.747481" quat="0.936514 0.0652828 0.26168 -0.224062" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0444534 0.0199525 0.001" pos="-0.169808 -0.307437 0.618791" quat="0.00924489 -0.00274105 0.0768032 0.997" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0637111 0.0275004 0.001" pos="-0.0128084 -0.387388 0.640816" quat="0.519772 -0.0804545 -0.225393 0.820099" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0576226 0.0198477 0.001" pos="0.0829442 -0.441346 0.613612" quat="0.738717 0.0659467 -0.483639 -0.464802" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0600497 0.0187984 0.001" pos="-0.142439 -0.432512 0.617962" quat="0.423877 -0.357268 0.0198091 -0.832043" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0797709 0.0357638 0.001" pos="-0.314746 -0.81258 0.454053" quat="0.384148 0.388734 -0.337813 -0.766289" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0853912 0.0305966 0.001" pos="-0.149777 -0.431135 0.728451" quat="0.567797 -0.515681 -0.322533 -0.554664" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0808677 0.0359773 0.001" pos="0.155724 -0.734867 0.858375" quat="-0.0490086 -0.531837 0.0853752 -0.841105" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0465173 0.0204266 0.001" pos="-0.158811 -0.348399 0.545372" quat="0.181466 -0.320925 -0.248428 0.895746" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0496988 0.0215449 0.001" pos="0.118604 -0.391492 0.590799" quat="0.888339 0.384269 0.232293 0.0960773" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0479904 0.015 0.001" pos="-0.165371 -0.353497 0.613203" quat="0.128732 -0.252245 -0.380086 0.880531" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0507755 0.0161679 0.001" pos="-0.292926 -0.672818 0.448602" quat="0.173015 0.273526 0.162139 -0.93218" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11327 0.0429458 0.001" pos="0.18795 -0.76584 0.789347" quat="0.763122 0.334663 -0.124511 -0.538648" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.094223 0.0294514 0.001" pos="0.145891 -0.286072 0.600781" quat="0.89709 -0.130529 -0.0294113 0.421102" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0765336 0.0268252 0.001" pos="-0.13912 -0.255834 0.553074" quat="0.490039 -0.293087 0.219563 0.791046" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0874935 0.0302538 0.001" pos="-0.386195 -0.706652 0.437015" quat="0.240018 0.138703 0.516191 0.81037" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0660186 0.0203193 0.001" pos="0.117877 -0.452977 0.649378" quat="0.92595 0.108949 -0.31838 -0.171409" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0513979 0.0217 0.001" pos="-0.27087 -0.73253 0.478854" quat="0.545085 0.109874 0.101838 -0.824887" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114486 0.0423232 0.001" pos="-0.372734 -0.719888 0.500486" quat="0.0758139 0.219346 0.104793 0.967036" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.044182 0.015 0.001" pos="-0.148992 -0.295051 0.580494" quat="0.130215 -0.340336 -0.24301 0.898978" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0451578 0.015 0.001" pos="0.0774097 -0.386819 0.562722" quat="0.795201 -0.274457 0.140168 0.522189" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0712952 0.0256975 0.001" pos="-0.347306 -0.737746 0.42279" quat="-0.0235871 0.444432 -0.0879467 -0.891173" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0917073 0.0347747 0.001" pos="-0.210279 -0.370268 0.636196" quat="0.192796 -0.0569699 -0.443858 -0.873255" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.100233 0.0434141 0.001" pos="-0.11891 -0.478758 0.683592" quat="0.655402 -0.00947731 -0.414466 -0.631328" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.100466 0.0301763 0.001" pos="-0.205836 -0.327474 0.523168" quat="0.222325 -0.259694 -0.00757713 0.93972" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0861226 0.0365304 0.001" pos="-0.00894252 -0.324188 0.587604" quat="0.260363 0.11829 0.330689 0.899368" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0610176 0.0268796 0.001" pos="-0.348661 -0.670592 0.561656" quat="0.156342 -0.489685 -0.232113 -0.825766" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.104985 0.0406501 0.001" pos="-0.318777 -0.861548 0.464802" quat="0.543898 0.148155 -0.360768 -0.743015" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0652267 0.0288845 0.001" pos="0.130505 -0.845687 0.700665" quat="0.96694 0.00327747 0.122978 -0.223365" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0510934 0.0187307 0.001" pos="0.0835011 -0.375659 0.616059" quat="0.877033 -0.273287 -0.389203 -0.0681855" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0719402 0.0247275 0.001" pos="0.102591 -0.592319 0.863426" quat="0.499217 0.229044 -0.306689 0.777344" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105875 0.0372464 0.001" pos="0.228977 -0.849195 0.730959" quat="0.691986 0.350299 -0.00938271 -0.631157" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0423515 0.015 0.001" pos="-0.320882 -0.664223 0.523691" quat="-0.153611 0.409343 0.355672 0.826038" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0648523 0.0219918 0.001" pos="0.260372 -0.68055 0.783419" quat="0.977811 0.107064 0.000501496 -0.180062" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.106345 0.036739 0.001" pos="0.0538962 -0.638814 0.808991" quat="0.735029 0.116004 -0.156174 0.649527" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0402761 0.0171287 0.001" pos="0.19357 -0.514003 0.778112" quat="0.84539 -0.0764162 0.165956 0.501931" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.121751 0.0460996 0.001" pos="-0.250198 -0.592777 0.62172" quat="0.697013 0.240358 -0.462485 0.492452" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0721611 0.023476 0.001" pos="-0.0350421 -0.298258 0.479438" quat="0.760298 0.426572 0.474284 0.122628" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.109236 0.0372425 0.001" pos="0.266161 -0.646048 0.866484" quat="0.645948 -0.7558 -0.106319 -0.0146102" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0488497 0.0198051 0.001" pos="-0.0676349 -0.264997 0.615189" quat="0.846475 -0.306074 -0.148207 0.409676" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0703731 0.0259191 0.001" pos="0.201907 -0.673457 0.753605" quat="0.962928 -0.034956 0.0590878 -0.260876" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0662491 0.0270077 0.001" pos="0.182835 -0.631384 0.852292" quat="0.933875 0.132626 -0.216932 -0.251452" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0523961 0.0159925 0.001" pos="-0.12754 -0.315939 0.549616" quat="0.458827 -0.278277 0.231724 0.811384" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.119949 0.0463422 0.001" pos="0.243533 -0.808277 0.664156" quat="0.845476 0.127901 0.267212 -0.444307" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.105508 0.0333329 0.001" pos="-0.291668 -0.730423 0.37738" quat="0.405118 0.342163 0.449507 -0.718852" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0832671 0.0251924 0.001" pos="-0.325574 -0.740619 0.406075" quat="0.121563 0.461227 0.069176 -0.876189" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.101933 0.0382356 0.001" pos="0.313727 -0.704727 0.810067" quat="0.872472 -0.41874 -0.217761 0.126606" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0776775 0.0243867 0.001" pos="0.0371513 -0.338051 0.614945" quat="0.750822 0.206097 0.0572008 0.624914" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0823699 0.033642 0.001" pos="0.123582 -0.435901 0.653738" quat="0.752441 -0.424429 -0.121667 -0.488764" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0906071 0.0366494 0.001" pos="0.273005 -0.710139 0.789426" quat="0.954369 -0.0973952 -0.00173146 -0.282295" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.106726 0.0431818 0.001" pos="-0.298624 -0.742509 0.355894" quat="0.475415 0.374583 0.361088 -0.709425" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.048226 0.018913 0.001" pos="0.145353 -0.613384 0.883143" quat="0.606497 0.376977 -0.0919032 0.693976" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.111765 0.0405032 0.001" pos="-0.343532 -0.745341 0.411842" quat="0.410388 0.268756 0.171229 -0.854419" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.083803 0.0334175 0.001" pos="0.0828966 -0.672537 0.856209" quat="0.4941 -0.266566 0.0337046 -0.826845" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.120904 0.0371781 0.001" pos="-0.272385 -0.561504 0.607809" quat="0.682767 0.199053 -0.350751 0.609246" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0625367 0.0231657 0.001" pos="0.178588 -0.824134 0.796312" quat="0.501709 -0.0599862 -0.0543732 -0.861239" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0828892 0.0302448 0.001" pos="0.200488 -0.737176 0.82057" quat="0.890372 -0.0394288 0.110931 -0.439747" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0819848 0.0281119 0.001" pos="-0.345906 -0.690677 0.456827" quat="0.0785146 0.32847 -0.338157 -0.878404" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0716996 0.0219718 0.001" pos="0.0836156 -0.308037 0.51845" quat="0.851691 0.114679 0.390382 0.330263" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0728226 0.024987 0.001" pos="-0.19081 -0.305681 0.593936" quat="0.0144772 -0.131444 -0.416149 0.899629" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0467891 0.0193873 0.001" pos="-0.268477 -0.774099 0.450034" quat="0.555651 0.454028 -0.032884 -0.695722" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0599144 0.0184932 0.001" pos="-0.329077 -0.725216 0.395937" quat="-0.0486601 0.548726 -0.230215 -0.802205" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.113837 0.0450546 0.001" pos="-0.358327 -0.637632 0.542248" quat="0.406918 0.266618 0.0729756 0.870636" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.042956 0.0156622 0.001" pos="0.0581574 -0.414148 0.633988" quat="0.881534 0.00668881 -0.185096 0.434272" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0793586 0.0298335 0.001" pos="-0.318671 -0.693468 0.541474" quat="-0.0407076 0.337504 0.266738 0.901823" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0721478 0.0313089 0.001" pos="-0.330808 -0.71645 0.484076" quat="0.356486 0.216236 -0.132213 -0.899266" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0471946 0.0167621 0.001" pos="-0.215025 -0.764513 0.542979" quat="-0.0469188 -0.640205 0.106001 -0.759408" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0985066 0.0418054 0.001" pos="-0.187493 -0.904823 0.447929" quat="0.805378 -0.00534517 0.350464 -0.478029" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0855859 0.0268422 0.001" pos="0.0603862 -0.878717 0.649541" quat="0.686025 0.189109 0.284081 -0.642577" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.121623 0.0375845 0.001" pos="-0.105118 -0.284135 0.482904" quat="0.513129 -0.360772 0.114535 0.77034" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0691757 0.028217 0.001" pos="-0.318306 -0.841314 0.409346" quat="0.647071 0.0523406 0.206333 -0.732111" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0727294 0.0277771 0.001" pos="0.14721 -0.801298 0.758974" quat="0.505841 -0.104052 0.0644195 -0.853901" material="leaf"/>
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
    <body name="avocado" pos="-0.0244548 -0.366552 0.547616" quat="0.997576 0.0640785 0.0271381 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208994 0.0208994 0.0309657" pos="0 0 -0.00225062" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0190808 0.0190808 0.0302566" pos="0 0 0.00295972" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0312163 0.00119766 0.00207768 0.0638407" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00119766 0.00207768 0.0638407 0.00479063 0.00831073 0.0964651" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00479063 0.00831073 0.0964651 0.0107789 0.0186991 0.12909" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0394582 -0.0623901 0.558238" xyaxes="-0.999901 0.014058 0 -6.81212e-05 -0.00484526 0.999988" fovy="69.4"/>
  </worldbody>
</mujoco>
