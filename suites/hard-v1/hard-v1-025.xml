<mujoco model="hard-v1-025">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.251136" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.251136 0.0218898 -0.571298 0.393018" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0218898 -0.571298 0.393018 -0.0272276 -0.634632 0.468925" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0272276 -0.634632 0.468925 -0.0608206 -0.687027 0.492628" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0272276 -0.634632 0.468925 -0.0778607 -0.662503 0.505847" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0272276 -0.634632 0.468925 -0.0910402 -0.675613 0.50063" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0218898 -0.571298 0.393018 -0.0108833 -0.554838 0.482432" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0108833 -0.554838 0.482432 -0.0328286 -0.561761 0.538236" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0108833 -0.554838 0.482432 -0.0510303 -0.519391 0.51963" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0108833 -0.554838 0.482432 -0.0180139 -0.520621 0.536915" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.251136 0.0764215 -0.431193 0.473871" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0764215 -0.431193 0.473871 0.171015 -0.408728 0.628967" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.171015 -0.408728 0.628967 0.26597 -0.41027 0.705575" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.171015 -0.408728 0.628967 0.245366 -0.432442 0.744919" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.171015 -0.408728 0.628967 0.201232 -0.390992 0.76403" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0764215 -0.431193 0.473871 0.166916 -0.392111 0.586833" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.166916 -0.392111 0.586833 0.241742 -0.340634 0.635533" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.166916 -0.392111 0.586833 0.234563 -0.311767 0.641049" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.166916 -0.392111 0.586833 0.238091 -0.327738 0.617584" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.251136 -0.0878029 -0.535022 0.428342" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0878029 -0.535022 0.428342 -0.200573 -0.557535 0.488033" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.200573 -0.557535 0.488033 -0.266568 -0.609654 0.525492" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.200573 -0.557535 0.488033 -0.239058 -0.572573 0.555714" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0878029 -0.535022 0.428342 -0.157624 -0.582383 0.521976" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.157624 -0.582383 0.521976 -0.17039 -0.601369 0.603262" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.157624 -0.582383 0.521976 -0.221055 -0.566179 0.581282" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="0.01 -0.5 0.251136 0.00149962 -0.336006 0.69134" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0765156 0.0307455 0.001" pos="-0.118382 -0.594176 0.53542" quat="0.303255 0.320088 0.190529 0.877086" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0805913 0.0254757 0.001" pos="0.242089 -0.241944 0.579529" quat="0.749083 0.035337 0.428723 0.503809" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0738561 0.0222581 0.001" pos="-0.101635 -0.490586 0.535997" quat="0.147112 -0.0884107 -0.481434 0.859513" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0561902 0.0243599 0.001" pos="0.299664 -0.353923 0.603506" quat="0.923902 0.340647 0.0261087 -0.172289" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.107253 0.0325475 0.001" pos="0.0107143 -0.406152 0.505266" quat="0.763068 -0.187372 0.0166606 0.618337" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0855478 0.0271392 0.001" pos="0.219704 -0.486526 0.765405" quat="0.766609 0.199285 -0.346782 -0.502332" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0708964 0.021298 0.001" pos="-0.117751 -0.558044 0.526867" quat="0.0331594 -0.0578803 0.193618 0.978807" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0607448 0.0264192 0.001" pos="0.264084 -0.505816 0.743137" quat="0.778888 0.129974 -0.0862624 -0.607453" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0486942 0.0153794 0.001" pos="0.29549 -0.370115 0.625253" quat="0.948208 0.219635 0.0146103 -0.229017" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.107238 0.0466613 0.001" pos="0.13775 -0.254302 0.620514" quat="0.53065 -0.000149783 -0.110166 0.840401" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122842 0.0464169 0.001" pos="0.22773 -0.517468 0.81201" quat="0.765593 -0.0999193 -0.146622 -0.618373" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101947 0.0457414 0.001" pos="0.0900684 -0.403736 0.779691" quat="0.0238191 -0.252028 0.0331426 -0.966859" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0859912 0.0332759 0.001" pos="0.0430281 -0.448605 0.51115" quat="0.806648 0.3771 0.248127 0.381507" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0888438 0.0342263 0.001" pos="-0.125568 -0.537378 0.507153" quat="0.111426 -0.0322785 0.145548 0.982526" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118622 0.0456041 0.001" pos="0.324382 -0.36527 0.731654" quat="0.951174 -0.287398 -0.0300263 0.108482" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100362 0.042322 0.001" pos="0.107728 -0.462918 0.750624" quat="0.284069 -0.289127 0.0396713 -0.913311" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105357 0.03575 0.001" pos="-0.206498 -0.68271 0.591708" quat="0.779828 0.164725 -0.302202 -0.522885" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0801325 0.0352329 0.001" pos="-0.240207 -0.543052 0.628633" quat="0.278866 0.230322 0.219108 0.906188" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.052227 0.0172717 0.001" pos="0.168056 -0.338699 0.674879" quat="0.623311 0.177079 0.083986 0.757016" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.066962 0.0293618 0.001" pos="-0.293574 -0.582308 0.454099" quat="0.0555019 0.316494 0.113052 -0.940197" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.076468 0.0312117 0.001" pos="-0.302813 -0.550049 0.492389" quat="0.0569008 -0.119649 -0.123987 0.983399" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0421004 0.0171826 0.001" pos="-0.194627 -0.52355 0.597132" quat="0.734599 -0.220936 -0.494001 0.409286" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0942804 0.0295705 0.001" pos="0.267427 -0.36646 0.711479" quat="0.864625 0.11046 -0.483991 -0.0772989" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0915721 0.0321587 0.001" pos="0.223519 -0.261657 0.697339" quat="0.567598 0.348406 -0.233421 0.708492" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0797582 0.0270278 0.001" pos="0.124604 -0.335331 0.733155" quat="0.408431 0.045494 -0.306776 0.858489" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0400595 0.0173312 0.001" pos="0.289198 -0.399274 0.741737" quat="0.848474 -0.422064 -0.114258 0.29816" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115946 0.0438886 0.001" pos="0.191681 -0.478185 0.768342" quat="0.621072 -0.235792 -0.452225 -0.595117" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0794873 0.033965 0.001" pos="-0.170246 -0.695847 0.60453" quat="0.701888 0.0900656 -0.0993306 -0.699553" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109377 0.0467071 0.001" pos="-0.129663 -0.715252 0.595091" quat="0.788952 -0.173199 0.0788406 -0.584244" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109097 0.0362755 0.001" pos="-0.097641 -0.79187 0.457725" quat="0.610998 0.316364 -0.0899128 -0.720077" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0491302 0.015367 0.001" pos="-0.268928 -0.60381 0.458716" quat="0.300509 0.335852 0.248088 -0.857526" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.100726 0.0375521 0.001" pos="-0.11268 -0.676022 0.611073" quat="-0.180977 -0.595199 0.249631 -0.742071" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.098984 0.0409684 0.001" pos="0.213385 -0.23775 0.675574" quat="0.600705 -0.121517 -0.426905 0.664936" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0562999 0.0180718 0.001" pos="-0.310536 -0.606507 0.474113" quat="-0.138156 0.309893 -0.483575 -0.806867" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100259 0.0448834 0.001" pos="0.335244 -0.333995 0.602163" quat="0.972659 -0.18251 0.14215 -0.0204262" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.110383 0.0431043 0.001" pos="-0.217335 -0.469512 0.613144" quat="0.722538 -0.14732 -0.511288 0.441384" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0469097 0.0160438 0.001" pos="0.254588 -0.385053 0.729755" quat="0.772273 0.62963 0.0535017 0.0655553" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.115739 0.0460458 0.001" pos="0.0902134 -0.331321 0.772661" quat="0.28461 0.172611 -0.103107 0.937322" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0730411 0.0286972 0.001" pos="-0.166257 -0.687591 0.597431" quat="0.712497 0.0955169 -0.105478 -0.687095" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0413132 0.0155496 0.001" pos="0.22707 -0.292423 0.660666" quat="0.578623 0.186885 -0.132865 0.782698" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.068167 0.0216598 0.001" pos="-0.0517316 -0.719127 0.54188" quat="0.56024 -0.506016 0.00209864 -0.655801" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.124912 0.0383558 0.001" pos="-0.348994 -0.567953 0.432486" quat="-0.0560504 -0.266054 -0.357947 0.893279" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.12014 0.0369097 0.001" pos="0.108512 -0.512055 0.560442" quat="0.975188 0.0662905 -0.181785 0.107556" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124205 0.0440255 0.001" pos="-0.284593 -0.448367 0.575912" quat="0.519352 0.14821 -0.0515147 0.840032" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0582651 0.0251612 0.001" pos="0.263978 -0.36172 0.66205" quat="0.880551 -0.222008 -0.365901 -0.203615" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0737725 0.0259913 0.001" pos="-0.266805 -0.606233 0.519976" quat="0.14438 0.231261 -0.202759 -0.940511" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.101346 0.0373613 0.001" pos="-0.0201908 -0.533691 0.619971" quat="0.746754 0.0699705 -0.658482 0.0621623" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0885142 0.030072 0.001" pos="0.269643 -0.49332 0.767254" quat="0.716701 -0.0638614 -0.362935 -0.592063" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100397 0.0394335 0.001" pos="0.176671 -0.468369 0.830398" quat="0.288398 -0.345228 -0.262278 -0.85373" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0551589 0.017633 0.001" pos="0.238551 -0.309715 0.574833" quat="0.816562 -0.0909086 0.31957 0.472056" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124906 0.043197 0.001" pos="0.3366 -0.522811 0.67183" quat="0.85688 -0.212768 0.218438 -0.415657" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0698959 0.0211717 0.001" pos="-0.0984678 -0.753082 0.466708" quat="0.669987 0.0858657 0.207511 -0.707591" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0503629 0.015555 0.001" pos="0.145879 -0.370056 0.79178" quat="0.122099 0.248323 0.180894 0.943772" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.119868 0.0382265 0.001" pos="0.346348 -0.347417 0.593001" quat="0.99028 0.0272211 0.124122 -0.0565495" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.042791 0.015 0.001" pos="-0.0754044 -0.720239 0.505212" quat="0.547988 0.470065 -0.444698 -0.530087" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0699248 0.0271965 0.001" pos="0.274487 -0.40331 0.66252" quat="0.907862 0.111374 -0.30995 -0.259449" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.100273 0.0356795 0.001" pos="0.0977501 -0.401449 0.805989" quat="0.0338509 -0.252516 0.0180041 -0.966833" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.122676 0.0443042 0.001" pos="0.155662 -0.21131 0.64088" quat="0.531169 -0.020297 -0.135051 0.836187" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.119033 0.0416313 0.001" pos="-0.0423853 -0.436604 0.574661" quat="0.5077 0.432115 0.2349 0.707346" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.104484 0.0431972 0.001" pos="-0.066758 -0.413209 0.467147" quat="0.650446 0.105378 0.436853 0.612351" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0947544 0.0410153 0.001" pos="-0.0377691 -0.657978 0.593116" quat="0.606158 -0.426539 -0.504945 -0.442343" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0795001 0.0307287 0.001" pos="-0.186922 -0.6483 0.542339" quat="0.747651 -0.294767 0.0233483 -0.59463" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109466 0.0446394 0.001" pos="-0.0652571 -0.740232 0.5927" quat="0.248469 -0.694674 0.197594 -0.645482" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0735 0.0301452 0.001" pos="-0.307495 -0.607967 0.452762" quat="0.0327301 0.378954 -0.154723 -0.911802" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.068718 0.0292522 0.001" pos="-0.203264 -0.643377 0.565962" quat="0.758917 -0.28081 8.8651e-05 -0.58753" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0918313 0.0279874 0.001" pos="-0.00444058 -0.452631 0.588806" quat="0.654723 0.53795 -0.0611269 0.527457" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109464 0.0446342 0.001" pos="0.337745 -0.372418 0.574515" quat="0.925811 0.323372 0.099348 -0.168625" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114351 0.05 0.001" pos="0.339511 -0.309564 0.572568" quat="0.96649 -0.0459551 0.245802 0.058029" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0474578 0.017525 0.001" pos="0.246627 -0.326137 0.575675" quat="0.836612 -0.236037 0.291727 0.399077" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0998912 0.0307578 0.001" pos="-0.326421 -0.660587 0.441687" quat="0.265993 0.410817 0.0248425 -0.8717" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0427152 0.0185675 0.001" pos="-0.261029 -0.522302 0.569802" quat="0.39121 0.373657 0.344463 0.767255" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0785711 0.0294431 0.001" pos="0.324178 -0.384758 0.631943" quat="0.966641 0.0781343 0.000125584 -0.243925" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0477277 0.0191172 0.001" pos="0.257236 -0.284411 0.592459" quat="0.849128 -0.0911575 0.371118 0.364614" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0754932 0.0243991 0.001" pos="0.323126 -0.376786 0.619451" quat="0.972878 0.0563852 0.0791702 -0.209909" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0572366 0.0171872 0.001" pos="-0.154471 -0.648806 0.478814" quat="0.141016 -0.202643 -0.267545 0.931381" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110625 0.0386133 0.001" pos="0.162762 -0.378399 0.80832" quat="0.122551 0.502406 0.162055 0.840422" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113272 0.0473178 0.001" pos="-0.153885 -0.720619 0.411303" quat="0.0680892 0.362619 -0.195224 -0.908713" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0573199 0.0242979 0.001" pos="0.288693 -0.319066 0.566649" quat="0.899931 0.199927 0.387011 -0.019355" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0746596 0.0235588 0.001" pos="0.273597 -0.329328 0.719833" quat="0.831936 0.159879 -0.531109 -0.0156491" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0410198 0.015 0.001" pos="-0.0767187 -0.527026 0.54054" quat="0.314015 0.098267 0.221782 0.917906" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0915326 0.0391307 0.001" pos="-0.219587 -0.69578 0.599358" quat="0.516959 0.0430347 -0.035668 -0.854183" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0525477 0.0169465 0.001" pos="-0.101988 -0.714427 0.470755" quat="0.487346 0.277276 0.0523451 -0.826361" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0490544 0.0212351 0.001" pos="-0.202582 -0.524862 0.625261" quat="0.787022 -0.106357 -0.49907 0.346719" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117826 0.0448981 0.001" pos="-0.168201 -0.516547 0.458807" quat="-0.0371961 -0.227186 -0.225187 0.946728" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111702 0.0435084 0.001" pos="-0.141919 -0.726351 0.405051" quat="0.208982 0.360769 0.0683543 -0.906366" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.120051 0.0458193 0.001" pos="0.176274 -0.513095 0.806362" quat="0.542205 -0.355853 0.0989457 -0.754713" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110203 0.0428745 0.001" pos="-0.315366 -0.475344 0.575698" quat="0.435593 0.0743119 -0.0302662 0.896561" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.090838 0.0303641 0.001" pos="0.220029 -0.324942 0.728645" quat="0.31806 0.603306 -0.174352 0.710254" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.119101 0.0492884 0.001" pos="-0.160705 -0.530896 0.520254" quat="0.115362 -0.0413471 0.045317 0.991427" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103724 0.0351048 0.001" pos="-0.157542 -0.566666 0.667712" quat="0.779532 -0.196763 -0.584311 -0.110431" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0904299 0.0285309 0.001" pos="0.329812 -0.396614 0.650542" quat="0.954715 -0.0786919 -0.0512891 -0.282304" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.084595 0.0265381 0.001" pos="0.00101965 -0.481626 0.580868" quat="0.805502 0.0203602 -0.318372 0.499391" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0763614 0.0305864 0.001" pos="-0.0561607 -0.703762 0.583538" quat="0.547169 -0.559414 -0.174608 -0.597641" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0639289 0.0229211 0.001" pos="0.192375 -0.475754 0.774044" quat="0.24278 -0.42881 0.221874 -0.841399" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0786672 0.0330851 0.001" pos="-0.205024 -0.637641 0.569864" quat="0.674896 -0.385876 -0.198162 -0.596948" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0489779 0.0208321 0.001" pos="-0.248233 -0.633873 0.574626" quat="0.711002 -0.246133 -0.4285 -0.500281" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.10152 0.0422129 0.001" pos="0.264173 -0.302908 0.729724" quat="0.893928 0.0649082 0.0306254 0.442427" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.119369 0.0492784 0.001" pos="0.207961 -0.221993 0.554691" quat="0.491208 -0.461602 -0.238886 0.698979" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0959814 0.0381622 0.001" pos="0.325088 -0.481296 0.691661" quat="0.939808 -0.165154 0.2079 -0.215087" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0573129 0.0230286 0.001" pos="-0.111232 -0.638631 0.586695" quat="0.909129 0.214503 -0.199583 -0.296039" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0903951 0.0349739 0.001" pos="0.144149 -0.437347 0.768513" quat="0.116019 -0.430339 -0.0542851 -0.893533" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0406935 0.0157025 0.001" pos="0.28509 -0.329404 0.656468" quat="0.976498 0.00819643 -0.143104 -0.160953" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0949959 0.0424131 0.001" pos="0.255801 -0.349872 0.796941" quat="0.66047 0.132491 -0.524334 0.520864" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0794319 0.027274 0.001" pos="0.293493 -0.410437 0.769253" quat="0.986153 0.126512 -0.0407608 -0.0991704" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0755008 0.0249358 0.001" pos="0.131558 -0.34387 0.795956" quat="0.331317 0.0883688 -0.331941 0.878769" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0851019 0.0331828 0.001" pos="0.190234 -0.40496 0.820955" quat="0.10913 0.480491 0.0767664 0.866791" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.11048 0.0493901 0.001" pos="-0.152604 -0.636322 0.602667" quat="0.355393 0.358307 -0.347086 0.79047" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0790707 0.0267451 0.001" pos="-0.0194133 -0.528013 0.597602" quat="0.606319 0.465477 -0.488184 0.421172" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0856011 0.032559 0.001" pos="0.198462 -0.293951 0.754044" quat="0.713325 0.0393685 -0.0431975 0.698392" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0694873 0.0250098 0.001" pos="0.231324 -0.467866 0.734743" quat="0.839456 0.203744 -0.260811 -0.431021" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0884108 0.0384726 0.001" pos="0.192043 -0.22834 0.612466" quat="0.584636 -0.0758668 0.0589989 0.805583" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.113286 0.05 0.001" pos="0.27942 -0.294577 0.672623" quat="0.848539 -0.0389938 -0.0336387 0.526621" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.114728 0.0388009 0.001" pos="0.309485 -0.446514 0.588273" quat="0.84598 -0.427291 0.318854 -0.00850429" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0670424 0.0300618 0.001" pos="0.206109 -0.345298 0.705761" quat="0.643575 0.327099 -0.141373 0.677371" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0830493 0.0296118 0.001" pos="0.292655 -0.327267 0.674517" quat="0.868869 0.0934093 0.114609 0.472447" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.123043 0.05 0.001" pos="-0.0613474 -0.545119 0.659603" quat="0.942231 0.000586967 -0.264831 0.205098" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0934473 0.0347982 0.001" pos="-0.244418 -0.678179 0.593409" quat="0.345227 0.187216 -0.399806 -0.828205" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0713684 0.0255434 0.001" pos="0.0347565 -0.452765 0.52853" quat="0.888535 0.126495 0.115234 0.425705" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.043776 0.0179534 0.001" pos="0.244086 -0.428309 0.760088" quat="0.933386 0.136931 -0.130491 -0.304979" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.114502 0.0429867 0.001" pos="-0.321451 -0.643395 0.554279" quat="0.326074 -0.077806 0.508918 -0.792859" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0778826 0.0327994 0.001" pos="-0.0062515 -0.646502 0.564776" quat="0.79031 -0.130706 -0.0873147 -0.592201" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0724044 0.0256764 0.001" pos="0.24722 -0.25897 0.605099" quat="0.664492 -0.301274 -0.0482434 0.682171" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0954916 0.0381604 0.001" pos="-0.0437568 -0.762131 0.511858" quat="0.716917 -0.250892 0.0607854 -0.647602" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0682882 0.0238804 0.001" pos="-0.103067 -0.486679 0.465702" quat="0.345283 -0.217336 0.350089 0.843198" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.109484 0.0409477 0.001" pos="0.221323 -0.344774 0.829963" quat="0.543847 0.328117 -0.174091 0.752504" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.097716 0.035086 0.001" pos="-0.187541 -0.50301 0.655571" quat="0.64301 -0.102249 -0.457206 0.605843" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.09954 0.0365686 0.001" pos="0.188344 -0.26097 0.673026" quat="0.522849 0.349189 -0.0370631 0.776738" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0640867 0.021464 0.001" pos="-0.0608652 -0.448821 0.48531" quat="0.633436 0.19126 0.50882 0.550709" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0483316 0.0193348 0.001" pos="-0.0803559 -0.722469 0.490203" quat="0.620459 0.266925 -0.140667 -0.723875" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0489974 0.0189699 0.001" pos="0.283576 -0.481667 0.730339" quat="0.834847 0.318685 -0.0343905 -0.447536" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0437036 0.0159621 0.001" pos="0.27841 -0.336262 0.665198" quat="0.909986 0.28489 -0.286608 -0.0928373" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0923033 0.0308733 0.001" pos="0.183265 -0.262803 0.616487" quat="0.63939 -0.0780381 -0.143643 0.751304" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0542907 0.0183207 0.001" pos="0.301162 -0.462326 0.682051" quat="0.808139 0.385737 -0.0489737 -0.442402" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0616867 0.0274644 0.001" pos="0.287564 -0.380046 0.682248" quat="0.835322 -0.322481 -0.216835 -0.388877" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0583317 0.0229196 0.001" pos="-0.105066 -0.587622 0.628907" quat="0.967882 0.00657797 -0.236402 0.0852894" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0978636 -0.310006 0.3" quat="0.950162 0 0 -0.311756" material="board"/>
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
    <body name="avocado" pos="0.0121364 -0.350006 0.600892" quat="0.999935 -0.00709924 0.0089433 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175924 0.0175924 0.0212859" pos="0 0 -0.00185083" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157851 0.0157851 0.0207028" pos="0 0 0.00243396" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0211367 -0.00136162 0.00141281 0.0442356" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00136162 0.00141281 0.0442356 -0.00544647 0.00565122 0.0673344" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00544647 0.00565122 0.0673344 -0.0122546 0.0127152 0.0904332" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00966596 -0.0460082 0.615834" xyaxes="-0.999967 -0.00812625 0 0.000398943 -0.0490915 0.998794" fovy="69.4"/>
  </worldbody>
</mujoco>
