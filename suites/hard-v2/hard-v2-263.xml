<mujoco model="hard-v2-263">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.315763" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.315763 -0.0781431 -0.460824 0.520772" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0781431 -0.460824 0.520772 -0.141679 -0.334236 0.612349" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.141679 -0.334236 0.612349 -0.18008 -0.305895 0.626504" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.141679 -0.334236 0.612349 -0.138298 -0.296975 0.625954" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0781431 -0.460824 0.520772 -0.181053 -0.443669 0.632243" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.181053 -0.443669 0.632243 -0.246832 -0.467651 0.695767" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.181053 -0.443669 0.632243 -0.222072 -0.386259 0.697519" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.181053 -0.443669 0.632243 -0.248763 -0.466566 0.720768" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.315763 -0.0867391 -0.662217 0.540058" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0867391 -0.662217 0.540058 -0.187847 -0.644633 0.722437" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.187847 -0.644633 0.722437 -0.197568 -0.620325 0.876441" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.187847 -0.644633 0.722437 -0.190607 -0.636182 0.852827" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.187847 -0.644633 0.722437 -0.249597 -0.701877 0.826657" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0867391 -0.662217 0.540058 -0.261827 -0.721622 0.682836" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.261827 -0.721622 0.682836 -0.388986 -0.804763 0.760951" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.261827 -0.721622 0.682836 -0.318915 -0.733189 0.846719" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.261827 -0.721622 0.682836 -0.343789 -0.838915 0.76715" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0867391 -0.662217 0.540058 -0.157808 -0.662919 0.706262" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.157808 -0.662919 0.706262 -0.17449 -0.688047 0.836868" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.157808 -0.662919 0.706262 -0.263423 -0.641816 0.794951" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.315763 0.0844563 -0.606134 0.491981" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0844563 -0.606134 0.491981 0.172341 -0.572275 0.588635" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.172341 -0.572275 0.588635 0.216817 -0.571219 0.669382" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.172341 -0.572275 0.588635 0.262902 -0.561576 0.642264" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0844563 -0.606134 0.491981 0.211778 -0.59478 0.560937" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.211778 -0.59478 0.560937 0.321814 -0.593642 0.575811" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.211778 -0.59478 0.560937 0.278804 -0.563823 0.646959" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.315763 0.0861865 -0.405094 0.590475" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0861865 -0.405094 0.590475 0.105016 -0.295318 0.656817" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0861865 -0.405094 0.590475 0.0818864 -0.306804 0.704205" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.157808 -0.662919 0.706262 -0.0290012 -0.397016 0.652327" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0955848 0.0311564 0.001" pos="-0.273982 -0.915272 0.765832" quat="0.826121 -0.280042 0.101233 -0.478386" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103034 0.0363659 0.001" pos="0.310991 -0.45707 0.615527" quat="0.804333 0.10802 0.203555 0.547673" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0670738 0.0282903 0.001" pos="-0.317625 -0.473171 0.65461" quat="0.096814 0.243614 0.234023 -0.936222" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0625903 0.0259104 0.001" pos="0.0639223 -0.38611 0.717431" quat="0.532319 -0.295988 -0.459885 -0.646169" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.105534 0.0432958 0.001" pos="0.0509256 -0.231557 0.62011" quat="0.354666 -0.490295 -0.383185 0.697848" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0805877 0.0354657 0.001" pos="-0.151615 -0.550834 0.871057" quat="0.785484 0.294916 0.0806278 0.538089" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0686611 0.025793 0.001" pos="-0.250276 -0.660968 0.875322" quat="0.716883 -0.254262 -0.544864 -0.35292" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120226 0.05 0.001" pos="-0.494052 -0.776885 0.687864" quat="0.057597 -0.260606 -0.0822668 0.960208" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.123938 0.0428824 0.001" pos="0.243891 -0.623192 0.767625" quat="0.135091 -0.596748 0.183876 -0.769306" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.103849 0.0391322 0.001" pos="-0.222734 -0.732963 0.880004" quat="0.520493 -0.334514 0.125261 -0.775563" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113812 0.0367659 0.001" pos="-0.191768 -0.268334 0.660992" quat="0.768324 0.13136 0.261074 0.569442" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.11983 0.0431891 0.001" pos="-0.0781039 -0.569953 0.833883" quat="0.955675 -0.000340465 -0.118758 0.269408" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11404 0.0488784 0.001" pos="-0.151121 -0.574702 0.889793" quat="0.717382 0.269013 -0.0857142 0.636906" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0954985 0.0356193 0.001" pos="-0.232722 -0.357996 0.688587" quat="0.545413 0.038001 -0.356744 0.757505" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0551358 0.0201119 0.001" pos="0.278365 -0.61095 0.599202" quat="0.880652 -0.252184 0.277573 -0.289498" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0796192 0.0271405 0.001" pos="-0.220819 -0.725082 0.814282" quat="0.524828 -0.239641 0.0859281 -0.812246" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.096993 0.0357613 0.001" pos="-0.2269 -0.425123 0.794037" quat="0.72493 0.200184 -0.52709 0.3957" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0592449 0.0180394 0.001" pos="0.257242 -0.496901 0.642163" quat="0.657409 0.0917539 -0.0140238 0.747795" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0884144 0.0382684 0.001" pos="-0.280424 -0.680158 0.814772" quat="0.262268 -0.0575549 -0.312297 -0.911248" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.119284 0.0410319 0.001" pos="-0.226229 -0.496347 0.845914" quat="0.617002 -0.0566914 -0.127763 0.774449" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0984625 0.040444 0.001" pos="0.116314 -0.587059 0.70632" quat="-0.0676269 -0.409185 0.30558 -0.857097" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100186 0.035288 0.001" pos="0.155947 -0.334 0.788129" quat="0.892913 0.155531 -0.418324 -0.0593447" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107338 0.0481539 0.001" pos="-0.223933 -0.581166 0.709101" quat="0.728669 -0.0469821 -0.111405 -0.674109" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.098681 0.0435779 0.001" pos="-0.302174 -0.863971 0.772974" quat="0.60542 -0.49736 0.138438 -0.605751" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.120868 0.048582 0.001" pos="-0.13949 -0.806819 0.773942" quat="0.770754 0.000401166 -0.0527374 -0.634946" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0596776 0.0189246 0.001" pos="0.149304 -0.276196 0.708498" quat="0.938695 -0.264409 -0.0960357 0.199293" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0955346 0.0298437 0.001" pos="0.291308 -0.504904 0.597357" quat="0.819179 0.28312 -0.0108494 0.49867" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0782397 0.0323582 0.001" pos="-0.00334844 -0.300417 0.676165" quat="0.188968 -0.0245511 -0.253284 0.948439" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0572324 0.0242613 0.001" pos="0.128426 -0.269932 0.668074" quat="0.882272 0.197106 0.218741 0.367283" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0633669 0.0282613 0.001" pos="-0.168219 -0.235471 0.658772" quat="0.658732 0.37649 0.0582771 0.648792" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102283 0.0405721 0.001" pos="-0.26411 -0.618554 0.841395" quat="0.20277 0.249841 0.404099 0.856252" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.115935 0.0424797 0.001" pos="-0.218317 -0.668373 0.883857" quat="0.86941 0.278634 -0.220258 0.343476" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0401657 0.015 0.001" pos="-0.216214 -0.707172 0.870255" quat="0.893509 -0.0648833 -0.436054 -0.0853713" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124838 0.05 0.001" pos="-0.251277 -0.618973 0.939256" quat="0.631983 0.307557 -0.330515 0.629894" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0640205 0.02333 0.001" pos="0.246088 -0.62977 0.667133" quat="0.698524 0.00201942 -0.542277 -0.4669" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0447471 0.015 0.001" pos="-0.329906 -0.826895 0.717218" quat="0.719908 -0.0666466 0.167907 -0.670148" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0579636 0.0207256 0.001" pos="-0.114592 -0.651762 0.845308" quat="0.864722 -0.375296 -0.314006 0.113176" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0945877 0.0317182 0.001" pos="-0.284451 -0.631422 0.842987" quat="0.751775 0.119881 -0.174502 0.62451" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11618 0.043696 0.001" pos="-0.297639 -0.351961 0.738235" quat="0.512271 -0.0220792 -0.294379 0.806494" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0502522 0.0194274 0.001" pos="-0.246913 -0.520122 0.682856" quat="0.51075 0.280424 -0.294279 -0.75756" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113388 0.0342134 0.001" pos="-0.344412 -0.419149 0.658486" quat="0.0302348 -0.2086 -0.643983 0.73543" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0904232 0.0329361 0.001" pos="0.285137 -0.65125 0.693849" quat="0.550945 -0.539169 0.0667314 -0.633485" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0564285 0.0218861 0.001" pos="-0.245404 -0.642149 0.855562" quat="0.623434 0.197296 -0.396012 0.644653" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0970898 0.0383231 0.001" pos="-0.42788 -0.756745 0.835064" quat="0.108138 0.0473721 0.0462219 -0.99193" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0862355 0.0282243 0.001" pos="0.137404 -0.509283 0.676315" quat="0.443156 0.252595 -0.229118 0.829044" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.112353 0.0392355 0.001" pos="-0.22301 -0.304621 0.740349" quat="0.361301 0.413329 -0.511823 0.660801" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0531286 0.020941 0.001" pos="-0.365341 -0.765367 0.806637" quat="0.260794 0.0575828 -0.0525815 -0.96224" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0989869 0.0444253 0.001" pos="0.209553 -0.505139 0.704721" quat="0.40155 0.308548 -0.174567 0.844441" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0486991 0.016458 0.001" pos="-0.261449 -0.583658 0.819169" quat="0.633901 0.320923 0.0416061 0.702458" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0563772 0.0190396 0.001" pos="-0.193474 -0.69105 0.869932" quat="0.69836 0.158611 -0.420074 -0.557381" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0708418 0.02612 0.001" pos="0.0490093 -0.255981 0.613853" quat="0.382919 -0.221596 -0.0660264 0.894376" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0466313 0.015 0.001" pos="-0.381786 -0.852445 0.729077" quat="0.668977 0.00590564 0.278677 -0.689038" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.054282 0.0176408 0.001" pos="0.35595 -0.558372 0.526916" quat="0.854677 -0.126005 0.361116 0.351062" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120125 0.05 0.001" pos="-0.0969422 -0.263131 0.750063" quat="0.601965 0.539135 -0.319939 0.494582" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0684061 0.030303 0.001" pos="-0.249923 -0.690366 0.871956" quat="0.336517 -0.175243 0.0745058 -0.922223" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0738595 0.0287692 0.001" pos="0.295829 -0.598264 0.573183" quat="0.927461 0.111883 0.271519 -0.231464" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0675268 0.0287372 0.001" pos="-0.0680831 -0.266949 0.602045" quat="0.959809 -0.0879808 0.113875 0.240952" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106666 0.0397073 0.001" pos="-0.426189 -0.803099 0.849187" quat="0.204855 0.345545 -0.112814 0.908794" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0829003 0.0353888 0.001" pos="0.273557 -0.54792 0.54238" quat="0.922035 -0.110467 0.33687 0.155457" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.047591 0.0199505 0.001" pos="-0.277274 -0.658576 0.862387" quat="0.38513 0.36136 0.0540324 0.847452" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0969744 0.0373691 0.001" pos="-0.183761 -0.528074 0.842708" quat="0.725432 0.0386712 -0.0851991 0.681904" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0977673 0.0355331 0.001" pos="-0.431066 -0.72777 0.836269" quat="0.0146395 -0.0501742 -0.193027 0.9798" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.105596 0.0392461 0.001" pos="0.296539 -0.661168 0.661613" quat="0.909863 -0.0621614 0.0607584 -0.405701" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.12016 0.0460935 0.001" pos="0.361859 -0.623239 0.573901" quat="0.740735 0.563369 0.067912 -0.359604" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103941 0.0418331 0.001" pos="-0.23579 -0.677282 0.906254" quat="0.912625 0.058706 -0.297857 0.27377" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.116907 0.0365275 0.001" pos="0.213993 -0.607737 0.733615" quat="0.641063 -0.350453 -0.473865 -0.491603" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0837081 0.0341473 0.001" pos="-0.408483 -0.750938 0.817144" quat="0.110076 -0.0104493 0.550945 -0.827184" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.120882 0.0383833 0.001" pos="-0.328707 -0.36221 0.721116" quat="0.40685 0.182211 0.164778 0.879841" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0714243 0.022164 0.001" pos="-0.287421 -0.395805 0.703066" quat="0.409862 0.037232 -0.00859201 0.911347" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0469604 0.015 0.001" pos="-0.228986 -0.681727 0.867504" quat="0.434688 0.0295792 -0.378987 -0.816419" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0748577 0.0267473 0.001" pos="-0.178415 -0.725374 0.864787" quat="0.863895 -0.290498 -0.268488 -0.311784" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100913 0.038221 0.001" pos="-0.25492 -0.797022 0.768521" quat="0.601577 -0.220699 0.456825 -0.617016" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0770313 0.0317843 0.001" pos="0.296254 -0.603697 0.641553" quat="0.775699 0.59476 -0.0219306 -0.209928" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0868849 0.0305475 0.001" pos="-0.311892 -0.720536 0.749232" quat="0.234529 0.160348 0.155999 -0.946017" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0824319 0.0352457 0.001" pos="-0.0819022 -0.712186 0.818077" quat="0.968912 -0.0649415 -0.14753 -0.187691" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0481114 0.02055 0.001" pos="-0.318529 -0.819625 0.702076" quat="0.65267 0.265448 -0.0998171 -0.702564" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124502 0.0495995 0.001" pos="-0.31187 -0.577964 0.674004" quat="0.40139 0.286568 -0.271973 -0.826314" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0763355 0.0324802 0.001" pos="-0.298822 -0.423004 0.730706" quat="0.187331 -0.211549 0.106708 -0.953293" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0800682 0.0317091 0.001" pos="-0.261044 -0.691789 0.875791" quat="0.670674 -0.250414 -0.427958 -0.551671" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0553552 0.0237587 0.001" pos="-0.368612 -0.862246 0.790932" quat="0.719252 -0.312372 -0.053245 -0.618276" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115111 0.0404459 0.001" pos="-0.130339 -0.323676 0.757959" quat="0.913789 0.0116588 -0.280687 0.293375" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122783 0.0402812 0.001" pos="0.144317 -0.239129 0.545135" quat="0.798136 -0.173632 0.291055 0.498115" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0429264 0.015 0.001" pos="0.102586 -0.257184 0.682645" quat="0.820412 0.074823 0.272187 0.497232" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0624326 0.027188 0.001" pos="-0.203175 -0.467865 0.778703" quat="0.787558 0.359724 -0.465736 0.182867" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0606114 0.0235913 0.001" pos="-0.286411 -0.447367 0.651696" quat="0.0961123 -0.157004 0.242231 0.952594" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0618384 0.0253133 0.001" pos="0.0384562 -0.317454 0.594413" quat="0.370216 -0.111441 0.0333925 0.921632" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0771628 0.0342002 0.001" pos="-0.101541 -0.634258 0.867062" quat="0.969721 0.204156 -0.127503 0.0412764" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.124227 0.0455565 0.001" pos="0.125812 -0.231406 0.542675" quat="0.77193 0.0429671 0.450715 0.446245" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0458225 0.015 0.001" pos="-0.293065 -0.473513 0.682797" quat="0.0274222 0.221402 -0.273468 -0.935652" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0731661 0.0278472 0.001" pos="-0.203183 -0.719148 0.879878" quat="0.642572 -0.125622 -0.0920754 -0.750228" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0544648 0.0188355 0.001" pos="-0.253261 -0.616032 0.811817" quat="0.193027 0.0583851 -0.227348 0.952704" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0961823 0.0380197 0.001" pos="-0.0965122 -0.628106 0.888179" quat="0.909478 0.151654 -0.203295 0.329426" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0798268 0.0331986 0.001" pos="-0.36161 -0.741259 0.811324" quat="0.115836 0.570066 0.071829 0.810214" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0491102 0.016701 0.001" pos="-0.385131 -0.801675 0.819172" quat="0.220077 -0.64066 -0.207386 -0.70577" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.124418 0.0394834 0.001" pos="0.396938 -0.619178 0.690449" quat="0.877082 0.0121247 -0.470098 -0.0979151" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0799958 0.0348678 0.001" pos="-0.437692 -0.830993 0.755165" quat="0.0700353 -0.0290925 0.557231 0.826887" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0858563 0.0297274 0.001" pos="0.27731 -0.508727 0.560525" quat="0.878813 -0.194301 0.216699 0.378122" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.106242 0.0331915 0.001" pos="-0.399433 -0.763937 0.860604" quat="0.311081 0.515768 -0.250105 0.758063" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0666472 0.0260433 0.001" pos="-0.259501 -0.704391 0.894749" quat="0.926333 -0.0758661 -0.330896 0.163279" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.106899 0.0472763 0.001" pos="0.145334 -0.242536 0.561867" quat="0.699503 -0.444389 0.098985 0.550832" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0482757 0.0169173 0.001" pos="-0.262393 -0.493473 0.656251" quat="0.329159 0.182559 0.0399952 -0.925595" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.109975 0.0447073 0.001" pos="-0.496647 -0.783769 0.701059" quat="0.110842 -0.238713 0.093965 0.960157" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0441218 0.0182937 0.001" pos="0.249138 -0.542884 0.689744" quat="0.609653 0.356188 -0.451626 0.545424" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0575936 0.0220388 0.001" pos="-0.232401 -0.73179 0.838525" quat="0.317959 0.00549528 -0.0522553 -0.946647" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110414 0.0478942 0.001" pos="0.101621 -0.363917 0.811133" quat="0.639511 -0.410992 -0.345796 -0.550033" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0888408 0.0392078 0.001" pos="-0.310864 -0.553292 0.768574" quat="0.505281 0.127501 0.436439 0.733455" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0711388 0.0302357 0.001" pos="-0.306356 -0.434988 0.64912" quat="0.122119 -0.211762 -0.183095 0.952218" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.105549 0.0335799 0.001" pos="-0.299631 -0.678071 0.882681" quat="0.212874 -0.0498854 -0.37011 -0.902892" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119733 0.0412843 0.001" pos="0.339286 -0.472632 0.576785" quat="0.882018 0.098149 0.246706 0.38929" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0842141 0.0335387 0.001" pos="-0.240798 -0.736955 0.789586" quat="0.55455 -0.164073 -0.136638 -0.804292" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112414 0.0338432 0.001" pos="-0.269666 -0.730302 0.870871" quat="0.390755 -0.188665 0.0740503 -0.897905" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.114232 0.05 0.001" pos="0.362969 -0.4815 0.566985" quat="0.853866 -0.129666 -0.049902 0.501607" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0790924 0.0277017 0.001" pos="-0.222229 -0.428974 0.775796" quat="0.470264 -0.498206 -0.267647 -0.677501" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.116726 0.0374048 0.001" pos="0.310805 -0.67649 0.638942" quat="0.854697 -0.165072 0.0565734 -0.488922" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0720827 0.0267724 0.001" pos="0.328945 -0.522007 0.593173" quat="0.723184 0.476787 0.13938 0.479845" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.074949 0.0287189 0.001" pos="-0.281332 -0.572558 0.747722" quat="0.478264 -0.170544 -0.00868996 0.861454" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122287 0.0485635 0.001" pos="-0.447118 -0.779872 0.814048" quat="0.0468176 0.270969 0.38777 0.879783" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0691182 0.0230921 0.001" pos="-0.410001 -0.813613 0.812444" quat="0.119649 0.303508 0.126219 0.936822" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.102093 0.0323586 0.001" pos="-0.0492927 -0.245862 0.574544" quat="0.816145 0.465106 0.322995 0.115148" material="leaf"/>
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
    <body name="avocado" pos="-0.011597 -0.381336 0.570416" quat="0.99183 0.127554 -0.00191417 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0214696 0.0214696 0.0271634" pos="0 0 -0.00608921" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164205 0.0164205 0.0252449" pos="0 0 0.00800773" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0312526 -0.00189838 0.00061825 0.0485945" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00189838 0.00061825 0.0485945 -0.00759351 0.002473 0.0659363" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00759351 0.002473 0.0659363 -0.0170854 0.00556425 0.0832782" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00466952 -0.0720475 0.594474" xyaxes="-0.998961 0.0455719 0 -0.00286477 -0.0627975 0.998022" fovy="69.4"/>
  </worldbody>
</mujoco>
