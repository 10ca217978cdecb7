<mujoco model="hard-v1-123">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313651" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313651 0.0413527 -0.48764 0.466358" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0413527 -0.48764 0.466358 0.120421 -0.48568 0.542904" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.120421 -0.48568 0.542904 0.154203 -0.479117 0.62351" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.120421 -0.48568 0.542904 0.183148 -0.455457 0.576745" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0413527 -0.48764 0.466358 0.0122127 -0.497577 0.560655" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0122127 -0.497577 0.560655 -0.0205693 -0.47618 0.614851" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0122127 -0.497577 0.560655 -0.00656305 -0.457541 0.603832" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0122127 -0.497577 0.560655 0.0192837 -0.514919 0.634989" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0413527 -0.48764 0.466358 0.119796 -0.462773 0.526346" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.119796 -0.462773 0.526346 0.142982 -0.445451 0.598383" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.119796 -0.462773 0.526346 0.179111 -0.449901 0.545522" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.313651 -0.0561753 -0.444392 0.528086" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0561753 -0.444392 0.528086 -0.0962438 -0.340614 0.606122" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0561753 -0.444392 0.528086 -0.167677 -0.364969 0.642755" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.167677 -0.364969 0.642755 -0.176704 -0.358728 0.665024" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.167677 -0.364969 0.642755 -0.186296 -0.359489 0.660474" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0561753 -0.444392 0.528086 -0.070736 -0.340029 0.62048" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.313651 -0.0795536 -0.580738 0.491355" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0795536 -0.580738 0.491355 -0.189241 -0.644607 0.53935" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.189241 -0.644607 0.53935 -0.242607 -0.695788 0.612177" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.189241 -0.644607 0.53935 -0.234285 -0.685586 0.593482" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0795536 -0.580738 0.491355 -0.114587 -0.547898 0.621614" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.114587 -0.547898 0.621614 -0.123955 -0.484815 0.684042" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.114587 -0.547898 0.621614 -0.166665 -0.523893 0.687698" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0795536 -0.580738 0.491355 -0.176357 -0.549166 0.578975" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.176357 -0.549166 0.578975 -0.245268 -0.555777 0.634809" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.176357 -0.549166 0.578975 -0.26742 -0.55622 0.609967" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.176357 -0.549166 0.578975 -0.243566 -0.503942 0.615222" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.313651 -0.00726003 -0.652192 0.506541" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.00726003 -0.652192 0.506541 -0.113581 -0.722491 0.616227" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.113581 -0.722491 0.616227 -0.201632 -0.71398 0.697012" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.113581 -0.722491 0.616227 -0.17181 -0.808825 0.67562" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.00726003 -0.652192 0.506541 -0.120894 -0.776176 0.574232" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.120894 -0.776176 0.574232 -0.178329 -0.895715 0.595171" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.120894 -0.776176 0.574232 -0.169803 -0.839255 0.676774" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.00726003 -0.652192 0.506541 -0.0908025 -0.77887 0.550332" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0908025 -0.77887 0.550332 -0.146818 -0.822332 0.626932" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0908025 -0.77887 0.550332 -0.170565 -0.8241 0.589106" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.313651 0.07494 -0.534541 0.454146" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.07494 -0.534541 0.454146 0.115307 -0.576757 0.547649" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.115307 -0.576757 0.547649 0.181839 -0.580048 0.594335" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.115307 -0.576757 0.547649 0.171223 -0.579447 0.588615" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.07494 -0.534541 0.454146 0.172202 -0.579712 0.497405" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.172202 -0.579712 0.497405 0.226362 -0.624206 0.516519" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.172202 -0.579712 0.497405 0.234607 -0.61658 0.550123" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.07494 -0.534541 0.454146 0.071988 -0.562597 0.546172" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.071988 -0.562597 0.546172 0.0550514 -0.550227 0.609658" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.071988 -0.562597 0.546172 0.0993173 -0.599998 0.59726" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.123955 -0.484815 0.684042 -0.00490523 -0.40118 0.642215" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10708 0.0355707 0.001" pos="0.206565 -0.694265 0.607882" quat="0.751569 -0.289099 0.115144 -0.581643" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.110644 0.0393673 0.001" pos="0.214902 -0.469436 0.643915" quat="0.784334 0.12803 -0.155798 0.586647" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.110956 0.0467662 0.001" pos="-0.290698 -0.529909 0.720956" quat="0.37458 0.447516 -0.379234 0.718053" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0744892 0.0292409 0.001" pos="0.0625678 -0.419326 0.645889" quat="0.941356 0.0100561 -0.247173 0.229463" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0525812 0.0159331 0.001" pos="-0.123905 -0.882762 0.621945" quat="0.754753 0.228391 -0.212207 -0.577195" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.121298 0.0388675 0.001" pos="0.143554 -0.694947 0.624927" quat="0.743067 0.0449791 -0.366539 -0.558102" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114119 0.0491614 0.001" pos="-0.276679 -0.670894 0.625968" quat="0.565061 0.0679132 -0.286745 -0.770631" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.089194 0.0296054 0.001" pos="-0.215697 -0.752376 0.653673" quat="0.385643 -0.0121057 -0.431393 0.815495" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.11954 0.05 0.001" pos="-0.331461 -0.45039 0.571699" quat="0.459201 -0.0421505 0.193642 0.865945" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0701877 0.0250123 0.001" pos="0.0259781 -0.472352 0.680072" quat="0.795249 -0.233107 -0.503013 -0.245395" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0581382 0.0233901 0.001" pos="-0.215522 -0.742315 0.559632" quat="0.636642 -0.325697 0.460696 -0.525707" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.11426 0.0491796 0.001" pos="0.281463 -0.469853 0.602834" quat="0.960141 -0.26531 0.0678067 0.0560595" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0950879 0.0416628 0.001" pos="0.218649 -0.51775 0.610395" quat="0.810051 0.309029 -0.462898 -0.184509" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0519328 0.0176196 0.001" pos="0.207062 -0.462223 0.587843" quat="0.982349 0.0883071 0.0940745 0.135431" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.040392 0.0168589 0.001" pos="0.224867 -0.590257 0.560979" quat="0.936159 0.109562 0.305913 -0.134242" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0471595 0.0204772 0.001" pos="0.0360866 -0.606584 0.616746" quat="0.529808 -0.187005 -0.0408448 -0.826235" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0413312 0.015 0.001" pos="0.215254 -0.587689 0.549418" quat="0.852722 -0.202384 -0.47389 -0.0856406" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0707705 0.0287196 0.001" pos="-0.261904 -0.634529 0.622684" quat="0.565772 -0.0337501 0.0568437 -0.821907" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0823431 0.0253934 0.001" pos="-0.151014 -0.757739 0.714509" quat="0.680754 0.172486 -0.466749 0.537558" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.041174 0.015 0.001" pos="-0.203585 -0.72609 0.630612" quat="0.828181 -0.318859 -0.12593 -0.443381" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0616404 0.0204112 0.001" pos="0.00610303 -0.498644 0.587438" quat="0.292725 0.258121 0.679777 0.620958" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.123323 0.0399493 0.001" pos="-0.133486 -0.923299 0.65953" quat="0.687735 -0.290782 -0.150242 -0.647992" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.119618 0.0496565 0.001" pos="-0.281539 -0.793115 0.519488" quat="0.129131 -0.266726 0.0306785 0.95459" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0620205 0.0201351 0.001" pos="0.147256 -0.525997 0.625059" quat="0.710205 0.136129 -0.410853 0.555228" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0576805 0.0197136 0.001" pos="-0.0732156 -0.434401 0.587917" quat="0.355157 -0.0890405 0.281885 0.886835" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0882899 0.0353632 0.001" pos="0.0207126 -0.520618 0.695407" quat="0.775697 -0.284413 -0.390581 -0.406017" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0821609 0.0263298 0.001" pos="-0.0837767 -0.423114 0.626911" quat="0.7664 -0.322864 0.0180503 0.555035" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0466016 0.0152051 0.001" pos="-0.184526 -0.696544 0.753564" quat="0.64984 0.465351 -0.36383 0.478314" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0809053 0.0259987 0.001" pos="0.08938 -0.513337 0.685354" quat="0.0872592 -0.392976 0.259027 -0.877987" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0836841 0.0296247 0.001" pos="-0.148134 -0.729286 0.723369" quat="0.289132 0.547389 -0.290399 0.729682" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.065677 0.0251853 0.001" pos="0.230537 -0.50742 0.550708" quat="0.760381 0.578693 -0.0869054 -0.281749" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0629088 0.0223986 0.001" pos="-0.163174 -0.696614 0.754157" quat="0.503171 0.622501 -0.246239 0.546515" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0860354 0.0351285 0.001" pos="0.11689 -0.523653 0.629521" quat="0.995758 -0.0124369 -0.063398 -0.0655197" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0912142 0.0392422 0.001" pos="-0.10233 -0.95043 0.588304" quat="0.885077 0.018904 -0.00390445 -0.465044" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0703474 0.0217911 0.001" pos="-0.239717 -0.429003 0.581628" quat="0.687694 -0.0754556 0.174869 0.700574" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0833229 0.0355657 0.001" pos="-0.232538 -0.749508 0.699224" quat="0.132345 0.249103 0.0372646 0.958668" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0974652 0.041521 0.001" pos="0.12626 -0.540324 0.632871" quat="0.962903 -0.232372 -0.0183711 -0.135953" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.053296 0.0195394 0.001" pos="-0.187727 -0.726422 0.559994" quat="0.77997 -0.158515 0.140074 -0.588981" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.100972 0.0356936 0.001" pos="-0.127523 -0.836128 0.772813" quat="0.768198 -0.273769 -0.450239 -0.363602" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0547829 0.0174898 0.001" pos="-0.149314 -0.878541 0.614397" quat="0.619447 -0.420682 0.0822529 -0.657683" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.069958 0.0298058 0.001" pos="-0.252283 -0.439705 0.565194" quat="0.458703 -0.437128 -0.138901 0.761064" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0605692 0.0244667 0.001" pos="0.196401 -0.52923 0.542046" quat="0.881037 0.245893 0.282036 0.289424" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0488509 0.0219041 0.001" pos="-0.215475 -0.780566 0.702748" quat="0.21415 0.237369 -0.242957 0.915843" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0994603 0.0344265 0.001" pos="-0.229846 -0.485298 0.727492" quat="0.0149387 -0.192894 -0.0648777 -0.978958" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.108052 0.0446789 0.001" pos="-0.186858 -0.329657 0.614589" quat="0.0819783 0.101971 0.501509 0.855202" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.091874 0.0310872 0.001" pos="0.0439904 -0.415461 0.674578" quat="0.791433 0.419131 -0.127283 0.426337" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0704117 0.0292967 0.001" pos="0.175818 -0.568052 0.617808" quat="0.958509 -0.170582 -0.155298 0.167466" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123319 0.0435521 0.001" pos="-0.0441611 -0.275801 0.500845" quat="0.783892 0.0124897 0.311108 0.537186" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.112993 0.038114 0.001" pos="-0.194025 -0.682233 0.714932" quat="0.741743 0.327245 -0.528892 0.250999" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0833425 0.0261653 0.001" pos="-0.182942 -0.949648 0.513066" quat="0.641814 0.254207 0.415942 -0.591986" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114894 0.0392065 0.001" pos="-0.195907 -0.321154 0.64961" quat="0.0667227 0.117176 0.0567533 0.989241" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0750095 0.02467 0.001" pos="-0.220228 -0.819945 0.606176" quat="0.145521 0.353348 -0.156434 -0.910767" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0977023 0.0420066 0.001" pos="-0.298639 -0.622413 0.569229" quat="0.304534 0.268592 -0.106733 -0.907593" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0444405 0.0155195 0.001" pos="-0.280743 -0.539518 0.558258" quat="0.229433 -0.358801 0.215004 0.878861" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0989141 0.0325411 0.001" pos="-0.130122 -0.79882 0.775601" quat="0.819851 -0.0448575 -0.539327 0.18697" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0860073 0.0308908 0.001" pos="-0.141456 -0.595847 0.741696" quat="0.699934 -0.195373 -0.401658 -0.557308" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.101701 0.0345042 0.001" pos="-0.21198 -0.625762 0.685221" quat="0.635172 0.347902 -0.424306 0.543585" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0918479 0.0291831 0.001" pos="0.224563 -0.422154 0.458029" quat="0.882319 0.0520604 0.447058 0.137631" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.091941 0.0293262 0.001" pos="-0.128309 -0.937202 0.673226" quat="0.831157 -0.00117856 0.0127292 -0.55589" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.065109 0.0253307 0.001" pos="0.0962999 -0.38397 0.59435" quat="0.469003 0.189595 0.0873919 0.858168" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0478664 0.018191 0.001" pos="0.186166 -0.424632 0.553529" quat="0.960053 0.11968 0.100926 0.231926" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.118294 0.0409168 0.001" pos="0.16624 -0.568915 0.622046" quat="0.769852 -0.187999 -0.134581 -0.594871" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0911978 0.0362098 0.001" pos="0.15127 -0.460852 0.660086" quat="0.722133 0.130892 -0.64665 0.207933" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0869325 0.0374791 0.001" pos="0.0657113 -0.395625 0.642392" quat="0.205846 0.280355 0.19909 0.916183" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0939965 0.0302769 0.001" pos="0.123937 -0.69398 0.549947" quat="0.542155 0.570707 -0.226586 -0.573603" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106144 0.0459612 0.001" pos="-0.177376 -0.36581 0.692485" quat="0.265665 -0.307508 -0.379782 -0.83104" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0994659 0.030149 0.001" pos="0.140851 -0.545506 0.648861" quat="0.588846 -0.395281 0.0333913 -0.7042" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0687923 0.0248485 0.001" pos="-0.0322399 -0.462803 0.675614" quat="0.435516 0.0536401 -0.461665 0.770917" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0826983 0.0359919 0.001" pos="-0.189278 -0.904523 0.505723" quat="0.47784 0.363483 0.345775 -0.721103" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103626 0.0314283 0.001" pos="-0.159527 -0.923597 0.575277" quat="0.609186 0.158139 0.0430272 -0.775908" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0571128 0.0173355 0.001" pos="-0.178893 -0.490818 0.617472" quat="0.410894 -0.124376 0.205711 0.87942" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117489 0.0495176 0.001" pos="-0.230427 -0.460836 0.732983" quat="0.653412 0.294949 -0.482336 0.503398" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0882658 0.0347987 0.001" pos="-0.240562 -0.88622 0.623926" quat="0.343294 0.0692106 0.358708 -0.865267" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.110046 0.0406855 0.001" pos="-0.115431 -0.995261 0.553089" quat="0.856542 -0.133543 0.26252 -0.423776" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0495249 0.0188394 0.001" pos="0.10055 -0.497235 0.647286" quat="0.16375 -0.34209 -0.0652525 -0.922986" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0983534 0.0417594 0.001" pos="0.254902 -0.526996 0.627563" quat="0.877 0.217666 -0.324886 -0.279181" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0497653 0.0170341 0.001" pos="-0.0664413 -0.336132 0.661258" quat="0.772172 -0.35211 -0.506311 -0.153028" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119137 0.0416014 0.001" pos="-0.222673 -0.307818 0.575582" quat="0.0479857 -0.162567 -0.501597 0.848333" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0546184 0.0232703 0.001" pos="-0.120169 -0.878904 0.705255" quat="0.91006 -0.168106 -0.161461 -0.342726" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.12484 0.0477146 0.001" pos="0.137086 -0.706664 0.522128" quat="0.793994 0.182582 0.141398 -0.562356" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0698553 0.026048 0.001" pos="0.160366 -0.38113 0.580644" quat="0.63819 -0.267488 -0.387014 0.609412" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0853513 0.0323841 0.001" pos="0.225223 -0.626928 0.52318" quat="0.919776 0.0957386 0.249498 -0.287397" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0715769 0.0278861 0.001" pos="0.0942265 -0.618978 0.634634" quat="0.830068 -0.0511996 -0.30129 -0.466466" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0445906 0.015 0.001" pos="0.114358 -0.566957 0.644262" quat="0.726353 0.316756 -0.321267 0.518522" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120547 0.0407786 0.001" pos="-0.0514435 -0.224866 0.551645" quat="0.747342 0.112453 0.415873 0.50585" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0905111 0.0334243 0.001" pos="0.00744797 -0.375742 0.63097" quat="0.794091 0.0467846 -0.060671 0.602951" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113507 0.0451153 0.001" pos="-0.074947 -0.890627 0.746611" quat="0.897024 -0.253806 -0.222093 -0.285667" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.105 0.0460146 0.001" pos="-0.213285 -0.345265 0.629502" quat="-0.0104606 -0.102012 0.242837 -0.964632" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.041423 0.015 0.001" pos="0.141027 -0.53023 0.635285" quat="0.560617 -0.343084 0.0657813 -0.750783" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124737 0.05 0.001" pos="-0.142402 -0.36064 0.790927" quat="0.785487 0.166177 -0.583358 0.122837" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124328 0.05 0.001" pos="-0.10978 -0.777208 0.751534" quat="0.568843 0.548585 -0.281208 0.544421" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.108341 0.0458074 0.001" pos="-0.233856 -0.614305 0.643858" quat="0.488534 0.0500862 0.284711 0.823265" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0458191 0.0170235 0.001" pos="-0.203765 -0.736724 0.622587" quat="0.862325 -0.128785 -0.122011 -0.474262" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.096194 0.0341332 0.001" pos="-0.168116 -0.447524 0.731019" quat="0.70132 -0.213451 -0.232889 -0.639024" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115299 0.0469333 0.001" pos="-0.217789 -0.793709 0.534316" quat="0.664837 -0.224487 0.410068 -0.582616" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.073701 0.0274555 0.001" pos="0.272661 -0.554238 0.592568" quat="0.851347 0.187472 -0.230965 0.432109" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0511258 0.0155321 0.001" pos="0.19773 -0.517481 0.592745" quat="0.958453 -0.00608192 0.0215861 -0.284367" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.102344 0.0327092 0.001" pos="-0.148764 -0.939852 0.629864" quat="0.729305 -0.112903 0.242177 -0.629854" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0577148 0.0186903 0.001" pos="-0.208935 -0.819759 0.594072" quat="0.0553253 0.158944 0.227667 -0.959085" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0699534 0.0217235 0.001" pos="-0.0887604 -0.414222 0.652498" quat="0.828492 0.144017 0.302135 0.44897" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0668573 0.0253626 0.001" pos="-0.000395144 -0.486042 0.679067" quat="0.391967 -0.615464 -0.158862 -0.665078" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0853839 0.0349622 0.001" pos="-0.154042 -0.4086 0.629608" quat="0.515372 -0.28291 0.024093 0.808562" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.122033 0.0387701 0.001" pos="-0.206907 -0.797671 0.53478" quat="0.533775 0.476849 -0.324809 -0.618222" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.118467 0.0393264 0.001" pos="-0.371881 -0.686226 0.58039" quat="0.051626 -0.114211 0.130913 0.983439" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.121226 0.0488073 0.001" pos="0.0331983 -0.490847 0.727327" quat="0.768738 -0.220857 -0.524176 -0.292411" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0442716 0.015 0.001" pos="-0.114946 -0.867282 0.61303" quat="0.745808 -0.296932 0.157976 -0.575017" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124962 0.0449502 0.001" pos="-0.155789 -0.957084 0.59408" quat="0.667649 -0.124289 0.287677 -0.675306" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0574191 0.0230458 0.001" pos="-0.131621 -0.867537 0.689116" quat="0.822185 0.318575 -0.264639 -0.390497" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.108913 0.046064 0.001" pos="0.256679 -0.44809 0.483222" quat="0.726126 -0.574619 0.252292 0.280895" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0537744 0.0211774 0.001" pos="0.277513 -0.646599 0.50696" quat="0.878785 -0.238184 0.382971 -0.156012" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0816752 0.0344945 0.001" pos="-0.0328946 -0.482814 0.681412" quat="0.97243 0.0395865 -0.141564 0.181034" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.10939 0.0440854 0.001" pos="-0.263288 -0.830517 0.584032" quat="0.000627405 0.178414 -0.181018 -0.967161" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0995713 0.0333693 0.001" pos="-0.0329651 -0.490294 0.744737" quat="0.891409 -0.308889 -0.320667 -0.0845594" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0671506 0.0210947 0.001" pos="0.0841491 -0.471607 0.660594" quat="0.945855 -0.0167785 -0.171074 0.275336" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0907306 0.0329657 0.001" pos="-0.118678 -0.30771 0.510481" quat="0.548989 -0.128373 0.382986 0.731747" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0983384 0.0382324 0.001" pos="-0.168905 -0.755755 0.647544" quat="0.825355 -0.291411 -0.160341 -0.456245" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0678989 0.0271495 0.001" pos="-0.284719 -0.472829 0.552513" quat="0.279517 -0.384033 0.101696 0.874098" material="leaf"/>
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
    <body name="avocado" pos="-0.0175651 -0.379118 0.554985" quat="0.987585 0.139376 0.0724613 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181313 0.0181313 0.0199297" pos="0 0 -0.00405546" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141942 0.0141942 0.018652" pos="0 0 0.00533321" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0219852 -4.48099e-05 0.000340552 0.0449267" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-4.48099e-05 0.000340552 0.0449267 -0.00017924 0.00136221 0.0678683" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00017924 0.00136221 0.0678683 -0.000403289 0.00306497 0.0908098" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0745532 0.00605786 0.591194" xyaxes="-0.989231 -0.14636 0 0.0135522 -0.0915976 0.995704" fovy="69.4"/>
  </worldbody>
</mujoco>
