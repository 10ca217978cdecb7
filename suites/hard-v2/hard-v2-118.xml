<mujoco model="hard-v2-118">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285533" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285533 0.0511239 -0.460193 0.49128" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0511239 -0.460193 0.49128 0.101038 -0.473127 0.623754" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.101038 -0.473127 0.623754 0.179349 -0.468361 0.692976" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.101038 -0.473127 0.623754 0.105393 -0.43755 0.730425" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0511239 -0.460193 0.49128 0.039988 -0.355703 0.619404" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.039988 -0.355703 0.619404 0.0177154 -0.332084 0.726841" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.039988 -0.355703 0.619404 0.0362031 -0.313958 0.635412" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.039988 -0.355703 0.619404 0.0433136 -0.314699 0.639688" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.285533 -0.0752393 -0.529047 0.445982" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0752393 -0.529047 0.445982 -0.10127 -0.5172 0.564907" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.10127 -0.5172 0.564907 -0.138537 -0.523991 0.649798" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.10127 -0.5172 0.564907 -0.138266 -0.528117 0.653263" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0752393 -0.529047 0.445982 -0.214009 -0.50349 0.485724" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.214009 -0.50349 0.485724 -0.296141 -0.420848 0.490801" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.214009 -0.50349 0.485724 -0.308887 -0.508452 0.505812" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.214009 -0.50349 0.485724 -0.27727 -0.447234 0.511864" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.285533 0.107763 -0.613667 0.486588" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.107763 -0.613667 0.486588 0.151665 -0.698951 0.615957" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.151665 -0.698951 0.615957 0.214002 -0.75843 0.674892" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.151665 -0.698951 0.615957 0.153196 -0.736877 0.708272" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.151665 -0.698951 0.615957 0.203335 -0.700759 0.711217" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.107763 -0.613667 0.486588 0.265536 -0.63253 0.588682" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.265536 -0.63253 0.588682 0.373409 -0.584433 0.635597" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.265536 -0.63253 0.588682 0.372599 -0.603454 0.646052" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.107763 -0.613667 0.486588 0.164266 -0.725136 0.604076" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.164266 -0.725136 0.604076 0.255587 -0.778451 0.664801" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.164266 -0.725136 0.604076 0.254493 -0.76966 0.6855" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.0367611 -0.352281 0.63497 0.0453276 -0.355665 0.63749" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0618123 0.0220151 0.001" pos="0.161531 -0.411503 0.733332" quat="0.444322 0.510938 0.0991374 0.729172" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0755369 0.0318163 0.001" pos="0.200674 -0.382282 0.711211" quat="0.766837 0.172434 0.00769093 0.618198" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.106113 0.0378431 0.001" pos="0.29195 -0.803236 0.576458" quat="0.877251 -0.272 0.36561 -0.150919" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0878795 0.0294941 0.001" pos="0.0882218 -0.280167 0.717488" quat="0.839354 0.219769 -0.396806 0.299551" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0677125 0.0291226 0.001" pos="-0.362601 -0.432752 0.443024" quat="0.190894 0.248608 0.379088 -0.870658" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0813152 0.034249 0.001" pos="-0.329167 -0.426009 0.558902" quat="0.0752939 0.416259 0.135225 0.895976" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.088173 0.0352331 0.001" pos="0.0999801 -0.382763 0.749094" quat="0.925302 -0.0951118 -0.264754 -0.254314" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0886654 0.0315462 0.001" pos="0.185496 -0.553275 0.750654" quat="0.73207 0.0383706 -0.41751 -0.536923" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0755073 0.0239831 0.001" pos="-0.0798529 -0.471912 0.685845" quat="0.875433 0.0939867 -0.317072 0.35249" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0956934 0.0416685 0.001" pos="-0.36713 -0.453486 0.447528" quat="0.0545155 0.301885 0.0777595 -0.948603" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0903477 0.0280723 0.001" pos="0.314122 -0.717604 0.727805" quat="0.860888 0.191543 -0.259844 0.393273" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.118329 0.0410378 0.001" pos="-0.200806 -0.413476 0.680149" quat="0.50311 -0.111133 -0.371061 0.772557" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0960748 0.0386488 0.001" pos="0.313948 -0.685456 0.716404" quat="0.823267 0.349219 -0.0144184 0.447291" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.115656 0.0474891 0.001" pos="0.456039 -0.654436 0.567583" quat="0.920088 -0.196571 0.314778 -0.125349" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0642892 0.0207707 0.001" pos="0.339029 -0.59164 0.702983" quat="0.3127 0.646422 -0.120797 0.685394" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102237 0.030882 0.001" pos="0.0142504 -0.323691 0.739586" quat="0.495169 0.374013 -0.547793 0.561111" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0774933 0.0264742 0.001" pos="-0.191932 -0.44989 0.653448" quat="0.448702 -0.00395823 -0.102619 0.887761" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0759507 0.0275994 0.001" pos="0.229694 -0.777425 0.692265" quat="0.950309 -0.138703 0.0203379 -0.277956" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108024 0.0451713 0.001" pos="0.281447 -0.797349 0.548296" quat="0.898635 0.0794519 0.350162 -0.25205" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120223 0.0468387 0.001" pos="0.361237 -0.539675 0.748287" quat="0.721391 0.146502 -0.549812 0.394766" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.123855 0.05 0.001" pos="0.345293 -0.508865 0.729133" quat="0.550727 0.451232 -0.131877 0.689708" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0687499 0.0259795 0.001" pos="0.25746 -0.770195 0.745259" quat="0.448826 0.579196 -0.378875 0.565279" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123631 0.0479528 0.001" pos="-0.225404 -0.629313 0.634558" quat="0.418613 -0.0587032 0.211282 -0.881293" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0464959 0.0191536 0.001" pos="-0.265499 -0.387936 0.5006" quat="0.683159 0.359164 0.395721 0.497694" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0424388 0.0189166 0.001" pos="-0.181428 -0.552627 0.628618" quat="0.27742 -0.0354897 0.379859 -0.881752" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.110624 0.0424208 0.001" pos="0.267528 -0.75642 0.784816" quat="0.746517 0.0907842 -0.633955 0.180476" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122959 0.05 0.001" pos="-0.390398 -0.462853 0.546295" quat="-0.0635122 -0.207539 0.457843 -0.862133" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0902878 0.0297752 0.001" pos="0.392459 -0.586892 0.546494" quat="0.895537 0.172867 0.401687 0.0823273" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0549638 0.0227852 0.001" pos="0.141108 -0.802784 0.692789" quat="0.59674 0.24121 -0.18243 -0.743262" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109044 0.0327221 0.001" pos="-0.30209 -0.601235 0.552002" quat="0.485332 -0.230737 -0.0890203 -0.838623" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0474399 0.0172834 0.001" pos="0.105063 -0.710837 0.737185" quat="0.283502 0.185585 -0.280771 0.897971" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0616751 0.024669 0.001" pos="-0.349683 -0.530776 0.44485" quat="0.103648 0.472468 -0.117861 -0.86726" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0568066 0.0172865 0.001" pos="-0.198635 -0.542945 0.621333" quat="0.116457 0.0928615 -0.0563673 -0.987237" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0473347 0.0182872 0.001" pos="0.361187 -0.554547 0.680217" quat="0.713278 0.0780094 -0.519907 0.463515" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0455884 0.016198 0.001" pos="0.252917 -0.78679 0.724754" quat="0.644595 -0.249924 -0.631252 -0.351505" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0759214 0.0320801 0.001" pos="0.156799 -0.478192 0.780507" quat="0.529877 -0.308585 -0.633984 -0.471243" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112786 0.0436574 0.001" pos="-0.0180898 -0.445983 0.724353" quat="-0.0214213 0.153318 0.296295 0.942467" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0781362 0.0309757 0.001" pos="0.0643017 -0.503177 0.782183" quat="0.464884 -0.25156 -0.145111 -0.836387" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0932195 0.0287722 0.001" pos="0.227083 -0.857321 0.605402" quat="0.742836 -0.061706 0.253006 -0.616746" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0948207 0.0331287 0.001" pos="-0.264668 -0.373351 0.592133" quat="0.745961 -0.0302763 -0.507375 0.430344" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114662 0.0388875 0.001" pos="-0.286004 -0.325965 0.562325" quat="0.663841 0.222861 -0.188886 0.688455" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.124248 0.046062 0.001" pos="0.411289 -0.507075 0.564157" quat="0.762641 -0.3834 0.0625699 0.517172" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0927765 0.0291551 0.001" pos="0.393344 -0.63034 0.540943" quat="0.921889 0.171916 0.312876 -0.150582" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.087004 0.0349278 0.001" pos="-0.295636 -0.43695 0.548962" quat="0.257919 0.431272 0.287088 0.815514" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0883926 0.0356729 0.001" pos="-0.252672 -0.360302 0.560423" quat="0.670015 0.405565 0.0222131 0.621372" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0819091 0.0338663 0.001" pos="0.226096 -0.422163 0.627142" quat="0.931821 -0.0753299 0.215779 0.281912" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0950502 0.0362212 0.001" pos="0.163866 -0.826522 0.745326" quat="0.482304 -0.198987 -0.340833 -0.782061" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.118043 0.0466304 0.001" pos="0.342924 -0.82013 0.603947" quat="0.912779 -0.162325 0.337795 -0.162419" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0607232 0.0193469 0.001" pos="0.225338 -0.831348 0.705627" quat="0.452476 -0.418473 0.251983 -0.74609" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0962834 0.0337825 0.001" pos="0.286222 -0.790804 0.561712" quat="0.850925 -0.327445 0.408706 -0.0408131" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0556133 0.0214914 0.001" pos="0.311012 -0.736056 0.675612" quat="0.87299 0.361036 0.0465619 0.324613" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0622293 0.0188131 0.001" pos="0.231445 -0.63625 0.68426" quat="0.793767 0.387174 0.199402 0.424581" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0518584 0.0177517 0.001" pos="0.273394 -0.826094 0.624578" quat="0.753114 0.328009 0.119862 -0.557551" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0403319 0.0170117 0.001" pos="-0.333742 -0.557128 0.497179" quat="0.511149 0.118841 -0.0450218 -0.850045" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0833741 0.031313 0.001" pos="0.269108 -0.865249 0.667431" quat="0.742418 0.151983 -0.00985485 -0.652395" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.057133 0.023198 0.001" pos="0.205562 -0.763243 0.654823" quat="0.835127 -0.195099 0.100105 -0.504458" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0943812 0.0423598 0.001" pos="0.00110239 -0.424063 0.76052" quat="0.00974567 0.152226 0.345729 0.925853" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0533771 0.0233569 0.001" pos="-0.27153 -0.427766 0.428379" quat="0.427605 -0.477279 0.201799 0.7407" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0402602 0.015 0.001" pos="-0.297882 -0.442366 0.562905" quat="0.0326558 0.558957 0.0304339 0.827995" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0574516 0.0187595 0.001" pos="0.0045413 -0.277711 0.584114" quat="0.0999578 -0.517147 -0.428485 0.734144" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.110001 0.0396898 0.001" pos="0.0724494 -0.803043 0.629815" quat="0.41768 0.0861726 -0.135608 -0.894275" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0658759 0.025575 0.001" pos="0.109751 -0.28519 0.61242" quat="0.9249 0.244968 0.20566 0.205562" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115353 0.0456298 0.001" pos="0.389623 -0.619332 0.77431" quat="0.718116 -0.222734 -0.600955 -0.271204" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0900105 0.0385123 0.001" pos="0.179723 -0.376177 0.739088" quat="0.671302 0.26495 -0.080834 0.687474" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.124132 0.0459673 0.001" pos="-0.390854 -0.458112 0.432994" quat="-0.0708023 0.289603 -0.343685 -0.890504" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106768 0.0462025 0.001" pos="0.218483 -0.398515 0.734578" quat="0.905911 0.381101 0.0166812 0.183871" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.101052 0.0396803 0.001" pos="0.0773755 -0.236595 0.726374" quat="0.855995 -0.077722 -0.145117 0.490074" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0486309 0.0187774 0.001" pos="0.147743 -0.404977 0.689248" quat="0.774309 0.496086 0.219239 0.326003" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.112092 0.0444429 0.001" pos="0.0253421 -0.33888 0.733348" quat="0.399144 -0.16047 -0.361389 0.827243" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0643372 0.0240886 0.001" pos="0.157135 -0.646466 0.735331" quat="0.38049 0.380679 0.0505404 0.841282" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0983103 0.0382759 0.001" pos="0.379732 -0.471304 0.634632" quat="0.72638 -0.0166059 -0.00984267 0.687023" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0669792 0.0264461 0.001" pos="0.103142 -0.298914 0.594409" quat="0.902204 0.253917 0.274878 0.214466" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.101635 0.0418426 0.001" pos="-0.230094 -0.476845 0.610706" quat="0.20401 -0.0422543 -0.0449476 0.977023" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0890589 0.0330568 0.001" pos="0.229124 -0.485325 0.60543" quat="0.95924 0.0385342 0.267014 -0.0841241" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0673263 0.0286 0.001" pos="-0.0373292 -0.27158 0.72082" quat="0.403392 -0.0363477 -0.0114162 0.914234" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.108379 0.0437169 0.001" pos="0.227214 -0.871737 0.740401" quat="0.520812 -0.337304 -0.0832309 -0.779778" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0569068 0.0196865 0.001" pos="0.272123 -0.691571 0.693118" quat="0.931085 0.337621 0.136881 0.0188853" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108136 0.0445151 0.001" pos="0.300495 -0.7975 0.557803" quat="0.887387 -0.213591 0.398428 -0.0904285" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0605372 0.0189624 0.001" pos="0.220361 -0.443973 0.638294" quat="0.948066 0.0181321 0.266047 0.173381" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.108139 0.034486 0.001" pos="0.139181 -0.246692 0.629582" quat="0.94962 0.127901 0.0625335 0.279199" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110473 0.0453897 0.001" pos="-0.149333 -0.405 0.672555" quat="0.563301 0.33182 0.15566 0.740511" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0969726 0.0372815 0.001" pos="-0.0628059 -0.3119 0.652582" quat="0.131098 0.165183 0.190435 0.958782" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115287 0.044412 0.001" pos="0.447742 -0.683792 0.590083" quat="0.933082 0.0645896 0.158663 -0.316248" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108238 0.0402479 0.001" pos="0.095729 -0.276662 0.734908" quat="0.857203 -0.0761664 -0.488282 0.144854" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0682637 0.0268003 0.001" pos="0.290945 -0.787346 0.594415" quat="0.914171 0.119112 0.337498 -0.190259" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121363 0.0386129 0.001" pos="0.460175 -0.696013 0.61105" quat="0.80585 -0.460741 0.275278 -0.250091" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0586853 0.0194887 0.001" pos="0.224376 -0.740673 0.71921" quat="0.955748 0.265118 -0.127053 -0.0107731" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0757078 0.0267166 0.001" pos="0.178191 -0.547694 0.724187" quat="0.735921 -0.171589 -0.179905 -0.629771" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0711834 0.0257512 0.001" pos="0.441854 -0.612938 0.591662" quat="0.930824 -0.175086 0.296759 -0.121842" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0583617 0.0192265 0.001" pos="0.215218 -0.74224 0.730362" quat="0.496493 0.433178 -0.470869 0.58663" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.059113 0.0181572 0.001" pos="0.314559 -0.782107 0.620061" quat="0.946355 0.0475671 0.316838 -0.0419862" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109973 0.0399493 0.001" pos="0.362168 -0.474877 0.598699" quat="0.744167 0.087285 0.209879 0.62813" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0484601 0.0172715 0.001" pos="0.41727 -0.59425 0.601928" quat="0.920346 0.0702132 0.38153 0.0496877" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0802084 0.0257289 0.001" pos="0.445546 -0.600196 0.575494" quat="0.937051 -0.0277644 0.339167 -0.0782898" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0753796 0.0271144 0.001" pos="-0.251227 -0.404083 0.44373" quat="0.668115 -0.145815 0.311008 0.660026" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.117071 0.05 0.001" pos="0.129999 -0.559069 0.757949" quat="0.6998 -0.332661 -0.105715 -0.62325" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0786944 0.0352413 0.001" pos="0.22902 -0.851275 0.719746" quat="0.542273 -0.29356 0.0609695 -0.784885" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.040842 0.015 0.001" pos="0.406084 -0.567389 0.593643" quat="0.884103 -0.10455 0.398903 0.219789" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0465841 0.0174552 0.001" pos="0.410535 -0.577462 0.60509" quat="0.880974 -0.178559 0.315977 0.303578" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0760486 0.0262393 0.001" pos="-0.248587 -0.374228 0.444132" quat="0.746277 -0.189586 0.173499 0.614024" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.073336 0.0266847 0.001" pos="-0.224863 -0.534272 0.634138" quat="0.0330532 0.101396 -0.261227 -0.959368" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0782406 0.0243564 0.001" pos="-0.349896 -0.479546 0.483333" quat="0.119854 -0.0123155 0.328691 -0.936721" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.10621 0.0370673 0.001" pos="0.405969 -0.664917 0.557315" quat="0.949834 0.0321881 0.209042 -0.230393" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0994368 0.0383918 0.001" pos="-0.035812 -0.426762 0.748672" quat="0.481037 -0.135725 -0.119801 -0.857805" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0419456 0.0159183 0.001" pos="0.282822 -0.728342 0.712576" quat="0.821479 0.271867 -0.129111 0.484347" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0625668 0.0271448 0.001" pos="0.0741051 -0.393548 0.708008" quat="0.880238 0.0818138 -0.341047 -0.319649" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0896014 0.0317861 0.001" pos="0.339034 -0.74079 0.637444" quat="0.970192 0.076542 0.204972 0.104189" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0833726 0.0264372 0.001" pos="0.140882 -0.653329 0.749397" quat="0.609497 0.260348 -0.220478 0.715627" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.108388 0.0449183 0.001" pos="-0.316885 -0.379343 0.416754" quat="0.550532 -0.190743 0.470456 0.662724" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0747857 0.0251175 0.001" pos="0.0280059 -0.258937 0.574355" quat="0.244766 -0.598795 -0.310255 0.696618" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0814643 0.0363258 0.001" pos="-0.290239 -0.376768 0.447276" quat="0.651241 -0.0930695 0.425231 0.621613" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0628643 0.0222313 0.001" pos="-0.329896 -0.455774 0.439952" quat="0.0514668 0.338043 -0.025355 -0.93938" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0419563 0.0168291 0.001" pos="0.255412 -0.795057 0.609415" quat="0.838349 0.217954 0.271065 -0.41975" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.111771 0.0352425 0.001" pos="-0.251281 -0.491989 0.619812" quat="0.137014 -0.0437402 0.0624414 0.987631" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0796988 0.0262791 0.001" pos="0.101141 -0.528689 0.743482" quat="0.695084 0.0582152 -0.461623 -0.548064" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.058151 0.0227109 0.001" pos="-0.279543 -0.354034 0.466076" quat="0.782697 0.0289365 0.237171 0.574715" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.12026 0.043916 0.001" pos="0.328876 -0.7372 0.581997" quat="0.961412 -0.128144 0.232932 0.0707697" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.048735 0.0170303 0.001" pos="0.138279 -0.798248 0.699715" quat="0.61774 0.0370915 0.0616605 -0.783083" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0826857 0.0333475 0.001" pos="0.33655 -0.769895 0.61152" quat="0.952304 -0.110383 0.274438 0.0749399" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.106219 0.0418927 0.001" pos="-0.373251 -0.488197 0.465585" quat="0.101319 0.114676 -0.171658 -0.9732" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.102966 0.0353851 0.001" pos="0.381718 -0.492658 0.685513" quat="0.71914 0.146596 -0.0954946 0.672479" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0860049 0.0294458 0.001" pos="0.153552 -0.620617 0.73068" quat="0.588511 0.00948683 -0.443772 0.675745" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0988157 0.0349882 0.001" pos="0.231961 -0.652599 0.681864" quat="0.848047 0.0373021 -0.30214 0.433746" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.06645 0.0224945 0.001" pos="-0.319449 -0.564139 0.457292" quat="0.504843 0.0469887 0.446684 -0.737156" material="leaf"/>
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
    <body name="avocado" pos="0.0214257 -0.382539 0.540088" quat="0.994375 -0.0931961 0.0503232 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0203252 0.0203252 0.0300854" pos="0 0 -0.00216383" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0185738 0.0185738 0.0294037" pos="0 0 0.00284558" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0302493 0.00153121 0.000903361 0.0543627" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00153121 0.000903361 0.0543627 0.00612482 0.00361345 0.0784761" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00612482 0.00361345 0.0784761 0.0137808 0.00813025 0.102589" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00954314 -0.0999167 0.577872" xyaxes="-0.99964 -0.0268354 0 0.00542449 -0.202066 0.979357" fovy="69.4"/>
  </worldbody>
</mujoco>
