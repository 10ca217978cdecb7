<mujoco model="hard-v2-074">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.35669" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.35669 0.0842771 -0.55496 0.534866" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0842771 -0.55496 0.534866 0.165779 -0.627384 0.612894" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.165779 -0.627384 0.612894 0.199655 -0.686634 0.656511" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.165779 -0.627384 0.612894 0.195489 -0.648784 0.692215" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0842771 -0.55496 0.534866 0.221781 -0.522129 0.608976" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.221781 -0.522129 0.608976 0.305564 -0.471725 0.63865" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.221781 -0.522129 0.608976 0.284111 -0.481462 0.704683" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0842771 -0.55496 0.534866 0.160655 -0.501828 0.645815" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.160655 -0.501828 0.645815 0.210387 -0.49289 0.728796" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.160655 -0.501828 0.645815 0.208132 -0.490311 0.746337" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.35669 -0.029185 -0.450484 0.631718" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.029185 -0.450484 0.631718 0.0368372 -0.323115 0.797419" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.029185 -0.450484 0.631718 -0.0272773 -0.318452 0.788411" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.35669 -0.089115 -0.676228 0.578262" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.089115 -0.676228 0.578262 -0.259866 -0.789028 0.673949" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.259866 -0.789028 0.673949 -0.3751 -0.808759 0.774542" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.259866 -0.789028 0.673949 -0.392744 -0.823857 0.693538" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.259866 -0.789028 0.673949 -0.314403 -0.859506 0.777531" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="-0.089115 -0.676228 0.578262 -0.259298 -0.724357 0.709304" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.259298 -0.724357 0.709304 -0.344307 -0.696942 0.841933" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.259298 -0.724357 0.709304 -0.361048 -0.805699 0.755366" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.259298 -0.724357 0.709304 -0.327295 -0.828714 0.806889" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.003" fromto="-0.00244796 -0.398903 0.698822 0.048945 -0.400153 0.679306" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0754255 0.030368 0.001" pos="0.276142 -0.674682 0.666848" quat="0.902747 -0.3895 0.143098 -0.113405" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0504292 0.0204705 0.001" pos="-0.0299694 -0.285459 0.729643" quat="0.608213 0.335274 0.580423 0.425178" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0669665 0.0235948 0.001" pos="0.358542 -0.514272 0.604408" quat="0.961867 0.0145536 0.176364 -0.208556" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0637305 0.0211329 0.001" pos="0.2871 -0.532851 0.675143" quat="0.855843 -0.251848 -0.362375 -0.269796" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.115598 0.0494501 0.001" pos="0.305348 -0.377336 0.728907" quat="0.702604 0.0742985 -0.432592 0.560082" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0994529 0.0375495 0.001" pos="0.307711 -0.509488 0.527091" quat="0.801004 -0.435619 0.344623 0.223301" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0414492 0.0170185 0.001" pos="-0.412289 -0.778567 0.748915" quat="0.189692 -0.264919 -0.334703 0.884199" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0651517 0.0217109 0.001" pos="-0.331338 -0.656316 0.726429" quat="0.395668 -0.195318 -0.139408 0.886489" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102442 0.0372942 0.001" pos="0.385297 -0.441644 0.660314" quat="0.957028 -0.122022 0.171996 0.199062" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0773756 0.0312205 0.001" pos="-0.436864 -0.741136 0.762474" quat="0.4051 -0.039819 0.071741 0.910583" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.062649 0.0212766 0.001" pos="0.212812 -0.705601 0.636716" quat="0.846551 0.0565111 0.045415 -0.527347" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0966987 0.0387251 0.001" pos="0.134982 -0.777602 0.660844" quat="0.448849 -0.0950816 0.142574 -0.877022" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0628106 0.0275495 0.001" pos="0.163969 -0.6648 0.709448" quat="0.0996518 -0.609534 -0.0407238 -0.785417" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0783418 0.0269603 0.001" pos="-0.406982 -0.831505 0.608595" quat="0.242848 0.449172 0.257241 -0.820424" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.113892 0.0435167 0.001" pos="-0.37951 -0.81472 0.838977" quat="0.523928 0.0268831 -0.282016 -0.803271" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0781052 0.0275972 0.001" pos="0.168337 -0.54973 0.784768" quat="0.516406 -0.188908 -0.406136 -0.729857" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0743141 0.0247961 0.001" pos="-0.350379 -0.73812 0.811604" quat="0.274779 0.303071 -0.169557 0.896602" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108376 0.0361419 0.001" pos="0.0849115 -0.27029 0.789325" quat="0.899382 0.382024 0.0661757 0.201966" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0595098 0.0218323 0.001" pos="0.217734 -0.561526 0.719513" quat="0.79926 -0.248974 0.0340136 -0.545929" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120324 0.05 0.001" pos="0.245442 -0.780141 0.570068" quat="0.817954 -0.0112485 0.396212 -0.416942" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.100412 0.0340957 0.001" pos="0.263218 -0.378857 0.620287" quat="0.423949 0.54537 0.590428 0.417413" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114177 0.0400815 0.001" pos="-0.0672128 -0.284144 0.64559" quat="0.283608 -0.519013 -0.491074 0.639561" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0705557 0.0307046 0.001" pos="0.149851 -0.714428 0.588146" quat="0.600494 0.0896763 0.208427 -0.766761" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0647465 0.0250714 0.001" pos="-0.339516 -0.879079 0.665052" quat="0.484064 0.362258 -0.31962 -0.729585" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.047328 0.0155398 0.001" pos="-0.00368845 -0.288717 0.766183" quat="0.499666 0.0875955 0.232866 0.829719" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0854588 0.0377143 0.001" pos="0.256848 -0.526961 0.789997" quat="0.352167 -0.490188 -0.105765 -0.790258" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107259 0.0438402 0.001" pos="0.312453 -0.357994 0.594322" quat="0.715679 0.126413 0.356969 0.586853" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124143 0.05 0.001" pos="-0.24168 -0.876999 0.689515" quat="0.63425 -0.467538 0.503556 -0.354354" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11576 0.0365844 0.001" pos="-0.0786302 -0.280328 0.804058" quat="0.296716 0.162726 -0.0441062 0.939965" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0565548 0.0211121 0.001" pos="0.26259 -0.445337 0.734857" quat="0.861431 0.372113 0.211285 0.273544" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121839 0.0388075 0.001" pos="-0.346092 -0.925236 0.819351" quat="0.684234 -0.233065 -0.11364 -0.681609" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0470019 0.0195251 0.001" pos="-0.287848 -0.872895 0.825225" quat="0.904458 0.00820638 -0.167046 -0.392407" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.056337 0.0223016 0.001" pos="-0.228011 -0.83735 0.753302" quat="0.870222 0.309088 -0.378535 -0.0623684" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.051291 0.0221757 0.001" pos="-0.366497 -0.891354 0.751716" quat="0.269716 0.185294 0.0747763 -0.941981" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0845164 0.0318393 0.001" pos="-0.38811 -0.873977 0.717459" quat="0.118445 0.210227 -0.257968 -0.935536" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0633664 0.0255993 0.001" pos="-0.016751 -0.295657 0.699355" quat="0.740387 -0.152889 0.149076 0.63736" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0533335 0.0207427 0.001" pos="0.254995 -0.663833 0.682045" quat="0.918714 0.296512 -0.180445 0.188376" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0639965 0.0237721 0.001" pos="-0.314917 -0.627301 0.834209" quat="0.728091 0.20415 0.00585703 0.654348" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104385 0.0415656 0.001" pos="-0.422241 -0.850607 0.663217" quat="0.347754 0.350401 0.28027 -0.823247" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100499 0.0331237 0.001" pos="-0.0934843 -0.359699 0.869307" quat="0.128653 -0.444073 0.0895417 -0.882173" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124026 0.05 0.001" pos="-0.397452 -0.944059 0.797406" quat="0.63211 -0.141591 0.0403245 -0.760765" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0869567 0.0365579 0.001" pos="-0.280299 -0.888073 0.743213" quat="0.764379 0.18981 0.0491609 -0.614232" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111231 0.0479129 0.001" pos="-0.0655476 -0.341859 0.850695" quat="-0.0857577 0.38159 0.297012 0.871102" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.122236 0.05 0.001" pos="0.305557 -0.419761 0.521109" quat="0.642537 -0.508502 0.130206 0.558228" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0675147 0.0287829 0.001" pos="-0.417552 -0.746713 0.751386" quat="0.388696 0.107404 0.407415 0.819385" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.118846 0.05 0.001" pos="-0.231552 -0.946074 0.725382" quat="0.81945 0.190678 -0.120464 -0.526908" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0912946 0.0290953 0.001" pos="-0.387638 -0.922468 0.733137" quat="0.388632 0.066885 0.3945 -0.829977" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0672051 0.0213088 0.001" pos="-0.300809 -0.629574 0.787104" quat="0.706975 0.051768 -0.0551619 0.703181" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0574597 0.0242793 0.001" pos="-0.393043 -0.777582 0.642841" quat="0.393407 -0.157888 0.455887 0.782604" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0769795 0.0309228 0.001" pos="0.253879 -0.452483 0.692571" quat="0.674751 0.277017 -0.35983 0.581803" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0626132 0.0281734 0.001" pos="-0.384267 -0.787872 0.822621" quat="0.155407 0.21248 0.0749229 0.961815" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0936068 0.0333815 0.001" pos="0.310507 -0.527318 0.704585" quat="0.901268 -0.385543 0.168137 -0.103936" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0482325 0.0198216 0.001" pos="0.0485884 -0.296352 0.737957" quat="0.786233 -0.275702 0.0830825 0.546738" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0909155 0.0353018 0.001" pos="-0.117669 -0.272007 0.773388" quat="0.267619 0.0475823 0.246709 0.930189" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0919185 0.0359931 0.001" pos="-0.270498 -0.919243 0.810085" quat="0.858309 -0.170034 0.0772699 -0.477937" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0665524 0.0218972 0.001" pos="-0.406922 -0.769899 0.707087" quat="0.188331 -0.170771 0.404814 0.878348" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0489908 0.0169684 0.001" pos="-0.0223553 -0.305905 0.777707" quat="0.37273 0.0218584 -0.220158 0.90118" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.124043 0.0457533 0.001" pos="-0.0337437 -0.192466 0.729943" quat="0.687445 -0.0645466 0.241834 0.68174" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0497115 0.0201394 0.001" pos="-0.278583 -0.851459 0.762796" quat="0.810663 -0.196793 0.22318 -0.504271" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0722206 0.0318339 0.001" pos="-0.434731 -0.754987 0.746106" quat="0.34553 -0.0772885 0.183812 0.916978" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0607214 0.0198175 0.001" pos="0.265277 -0.425286 0.600539" quat="0.6557 -0.292804 -0.0772171 0.691637" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0487836 0.0167695 0.001" pos="-0.0872925 -0.300577 0.800536" quat="0.146475 0.0899203 -0.0447391 0.984102" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109571 0.0485903 0.001" pos="-0.418585 -0.925024 0.76408" quat="0.550245 0.150638 -0.144997 -0.808403" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.101476 0.0337248 0.001" pos="-0.421513 -0.671765 0.760663" quat="0.175808 -0.143846 0.160385 0.960561" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.124816 0.0494281 0.001" pos="0.311787 -0.563331 0.698492" quat="0.878146 -0.403284 0.141439 -0.214979" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0601182 0.0222293 0.001" pos="-0.0322603 -0.304381 0.795934" quat="0.324615 0.0864242 -0.293931 0.894852" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121622 0.0418727 0.001" pos="-0.457189 -0.794402 0.582375" quat="0.244965 -0.39337 0.282019 0.84007" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0569996 0.0197787 0.001" pos="0.173277 -0.445519 0.76432" quat="0.475155 0.209444 -0.255789 0.815434" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.115086 0.0409927 0.001" pos="-0.478051 -0.729869 0.696818" quat="0.383279 0.0370025 0.0469154 0.921698" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0607048 0.0213922 0.001" pos="-0.0344048 -0.305298 0.768118" quat="0.368642 0.0888926 -0.0303746 0.924813" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112461 0.0499357 0.001" pos="-0.458435 -0.820428 0.685618" quat="-0.0841599 0.27854 -0.470418 -0.83309" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0579084 0.024185 0.001" pos="0.155458 -0.605859 0.730425" quat="0.363116 0.349677 -0.107091 0.856974" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0418904 0.015 0.001" pos="-0.0403099 -0.358866 0.69695" quat="0.427137 0.0584791 0.0523886 0.900772" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.100661 0.0446931 0.001" pos="0.193893 -0.753699 0.651415" quat="0.742016 -0.052012 0.0677334 -0.66492" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.100803 0.0399628 0.001" pos="-0.42547 -0.832855 0.776106" quat="0.103404 -0.0098656 -0.210648 0.972028" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0830315 0.0314531 0.001" pos="-0.0727872 -0.353551 0.867829" quat="0.362046 -0.369871 -0.300272 -0.801221" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0800242 0.0284429 0.001" pos="-0.112557 -0.328979 0.816076" quat="-0.0449559 0.224021 0.230983 0.945749" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0582313 0.0245326 0.001" pos="-0.388569 -0.853938 0.743146" quat="0.410464 -0.360642 -0.191379 -0.815371" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124594 0.0494005 0.001" pos="0.362406 -0.440648 0.521657" quat="0.869648 -0.0926567 0.433829 0.21661" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0567063 0.0199326 0.001" pos="0.264332 -0.647274 0.6782" quat="0.97629 -0.210214 0.0508681 0.00897257" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110183 0.0331476 0.001" pos="-0.324908 -0.911821 0.722187" quat="0.750929 -0.0541447 0.175482 -0.634334" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.04517 0.0183051 0.001" pos="-0.357555 -0.858389 0.736073" quat="0.567316 0.0673432 -0.0253862 -0.820349" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.117612 0.0461627 0.001" pos="-0.33926 -0.935709 0.740914" quat="0.698717 0.3065 -0.19268 -0.61703" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0918188 0.0344052 0.001" pos="-0.051763 -0.307155 0.646124" quat="0.595525 -0.19078 0.0893726 0.77522" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.124349 0.05 0.001" pos="-0.338236 -0.9322 0.786434" quat="0.635208 -0.280831 0.0442873 -0.718111" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0676556 0.0286568 0.001" pos="-0.0155736 -0.436856 0.764206" quat="0.728583 -0.217089 -0.474285 -0.443951" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.120831 0.05 0.001" pos="0.235719 -0.548916 0.803977" quat="0.484155 -0.355646 -0.351134 -0.718203" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0730326 0.0253888 0.001" pos="-0.0711314 -0.259099 0.746338" quat="0.500712 0.0341603 0.373306 0.780233" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0673051 0.0238183 0.001" pos="-0.402595 -0.706311 0.785827" quat="0.032244 0.148591 0.0969042 -0.983611" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.105598 0.0416573 0.001" pos="-0.0304414 -0.28348 0.671432" quat="0.613721 -0.0427271 0.153522 0.773273" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0626294 0.0201591 0.001" pos="0.331861 -0.537619 0.729025" quat="0.898267 0.0258342 -0.185971 -0.397321" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0834746 0.031915 0.001" pos="0.0332845 -0.265768 0.738014" quat="0.881926 -0.176562 0.0669829 0.431909" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0856835 0.0287306 0.001" pos="-0.43584 -0.740265 0.742636" quat="0.372335 -0.041713 0.187881 0.907925" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.120674 0.0370142 0.001" pos="0.020412 -0.281125 0.644173" quat="0.807393 -0.167467 0.118429 0.553214" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0576223 0.0174114 0.001" pos="-0.0833457 -0.399617 0.752506" quat="0.00494702 -0.347544 0.233166 -0.908197" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0773673 0.0312617 0.001" pos="-0.392883 -0.898712 0.785679" quat="0.610169 -0.177295 0.122716 -0.762366" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.042862 0.015 0.001" pos="-0.0608099 -0.28828 0.755215" quat="0.441805 0.129695 0.528463 0.713242" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0678939 0.0265472 0.001" pos="-0.034369 -0.307679 0.825095" quat="0.0489298 0.326032 0.381988 0.863362" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0517292 0.0191993 0.001" pos="-0.381943 -0.833235 0.705192" quat="0.217495 0.295493 -0.124066 -0.921948" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101147 0.0433099 0.001" pos="0.241268 -0.38052 0.744657" quat="0.805163 -0.0756714 -0.0757346 0.583311" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.102623 0.0419128 0.001" pos="0.322721 -0.478922 0.722358" quat="0.965152 0.23576 0.111223 0.02299" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0903867 0.0305616 0.001" pos="-0.414855 -0.790307 0.847446" quat="0.2437 0.130022 -0.363683 0.889629" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.105307 0.0321597 0.001" pos="0.316583 -0.693714 0.631134" quat="0.988105 -0.108995 0.106209 -0.0220922" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.100608 0.0436146 0.001" pos="-0.404917 -0.758562 0.757611" quat="0.241824 0.343213 -0.0234844 0.90729" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0696161 0.0279684 0.001" pos="0.279326 -0.695629 0.631722" quat="0.972611 -0.173329 0.15032 -0.0372759" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0454399 0.0192452 0.001" pos="-0.384296 -0.760628 0.809358" quat="0.411917 0.49911 0.185779 0.739392" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11277 0.0394547 0.001" pos="0.290335 -0.577241 0.652852" quat="0.696977 0.676416 0.13496 0.196138" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.101187 0.0432693 0.001" pos="0.3611 -0.427442 0.546704" quat="0.858538 -0.0436851 0.448424 0.244786" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.110604 0.0481101 0.001" pos="0.290767 -0.589381 0.731039" quat="0.89981 -0.101555 0.0377749 -0.422613" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0587018 0.0211407 0.001" pos="-0.387778 -0.79705 0.797902" quat="0.0884894 0.0630108 0.127999 0.985807" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0678959 0.02927 0.001" pos="-0.429817 -0.777341 0.726218" quat="0.227128 -0.183165 0.203593 0.934566" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0633497 0.0217275 0.001" pos="0.275034 -0.673629 0.663771" quat="0.924556 -0.370708 -0.0802826 0.0364184" material="leaf"/>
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
    <geom name="spare_170" type="sphere" size="0.001" pos="220 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_171" type="sphere" size="0.001" pos="221 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0444814 -0.365663 0.604917" quat="0.990121 0.13644 -0.0323166 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205675 0.0205675 0.0220035" pos="0 0 -0.00494314" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157221 0.0157221 0.020446" pos="0 0 0.00650056" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0249466 0.00105767 -0.00146077 0.0434634" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00105767 -0.00146077 0.0434634 0.00423066 -0.00584308 0.0619803" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00423066 -0.00584308 0.0619803 0.00951899 -0.0131469 0.0804971" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0736639 -0.0486569 0.57542" xyaxes="-0.987994 0.154491 0 0.00846134 0.0541117 0.998499" fovy="69.4"/>
  </worldbody>
</mujoco>
