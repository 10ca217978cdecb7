<mujoco model="hard-v1-129">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.263715" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.263715 -0.0979338 -0.449495 0.491676" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0979338 -0.449495 0.491676 -0.104418 -0.404344 0.668307" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.104418 -0.404344 0.668307 -0.16031 -0.382261 0.784192" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.104418 -0.404344 0.668307 -0.070181 -0.353201 0.762882" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0979338 -0.449495 0.491676 -0.133906 -0.451962 0.666389" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.133906 -0.451962 0.666389 -0.208508 -0.441897 0.754096" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.133906 -0.451962 0.666389 -0.126461 -0.397857 0.798175" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.133906 -0.451962 0.666389 -0.225386 -0.425397 0.768854" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0979338 -0.449495 0.491676 -0.134186 -0.474872 0.664417" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.134186 -0.474872 0.664417 -0.132102 -0.510572 0.775425" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.134186 -0.474872 0.664417 -0.113225 -0.504556 0.795816" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.263715 -0.0708878 -0.56634 0.409621" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0708878 -0.56634 0.409621 -0.101715 -0.524853 0.540271" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.101715 -0.524853 0.540271 -0.0978753 -0.491698 0.633741" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.101715 -0.524853 0.540271 -0.144236 -0.45231 0.611733" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0708878 -0.56634 0.409621 -0.151311 -0.652334 0.49086" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.151311 -0.652334 0.49086 -0.182629 -0.718868 0.561878" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.151311 -0.652334 0.49086 -0.193158 -0.676942 0.582028" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.151311 -0.652334 0.49086 -0.180847 -0.689248 0.566623" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0708878 -0.56634 0.409621 -0.086096 -0.603477 0.51486" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.086096 -0.603477 0.51486 -0.127914 -0.641743 0.567307" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.086096 -0.603477 0.51486 -0.0926198 -0.645678 0.578448" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.086096 -0.603477 0.51486 -0.0938833 -0.59424 0.602255" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.263715 0.0440477 -0.636012 0.520146" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0440477 -0.636012 0.520146 0.0334424 -0.662475 0.702739" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0334424 -0.662475 0.702739 0.0165504 -0.635157 0.828701" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0334424 -0.662475 0.702739 0.00941755 -0.633721 0.841127" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0334424 -0.662475 0.702739 0.0610336 -0.6526 0.825824" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0440477 -0.636012 0.520146 -0.00753417 -0.695257 0.721361" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="-0.00753417 -0.695257 0.721361 -0.0785877 -0.762972 0.814553" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.00753417 -0.695257 0.721361 -0.0881604 -0.695333 0.843761" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.263715 0.0728274 -0.555405 0.409501" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0728274 -0.555405 0.409501 0.117925 -0.654907 0.48427" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.117925 -0.654907 0.48427 0.144698 -0.740976 0.537228" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.117925 -0.654907 0.48427 0.165577 -0.686678 0.564364" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.117925 -0.654907 0.48427 0.117269 -0.702481 0.559896" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0728274 -0.555405 0.409501 0.0612659 -0.568012 0.542121" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0612659 -0.568012 0.542121 0.0836547 -0.583165 0.62064" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0612659 -0.568012 0.542121 0.047328 -0.60323 0.614666" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0612659 -0.568012 0.542121 0.0889397 -0.541158 0.626808" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0728274 -0.555405 0.409501 0.178662 -0.56082 0.477312" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.178662 -0.56082 0.477312 0.233061 -0.576658 0.527363" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.178662 -0.56082 0.477312 0.220629 -0.534729 0.534522" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.263715 0.0346912 -0.446842 0.443508" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0346912 -0.446842 0.443508 0.080354 -0.450433 0.563003" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.080354 -0.450433 0.563003 0.129262 -0.396936 0.61707" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.080354 -0.450433 0.563003 0.0702658 -0.430201 0.642318" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0346912 -0.446842 0.443508 0.0965725 -0.404905 0.567901" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0965725 -0.404905 0.567901 0.175874 -0.361675 0.616966" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.0965725 -0.404905 0.567901 0.160982 -0.383791 0.628536" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.0069282" fromto="0.0346912 -0.446842 0.443508 0.02323 -0.3342 0.538303" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.02323 -0.3342 0.538303 -0.00252117 -0.288559 0.574099" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="0.02323 -0.3342 0.538303 -0.0161367 -0.291311 0.592047" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="-0.0844216 -0.374473 0.723544 0.0179743 -0.35101 0.673788" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121958 0.0451463 0.001" pos="0.150098 -0.450182 0.735049" quat="0.696546 -0.343489 -0.438171 -0.452598" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.110668 0.0383924 0.001" pos="-0.0321709 -0.576574 0.841297" quat="0.376394 0.124559 -0.199126 0.896193" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0634845 0.0253248 0.001" pos="0.110157 -0.322001 0.603815" quat="0.615094 -0.0139118 0.119214 0.779265" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0659728 0.0233913 0.001" pos="0.00762586 -0.708107 0.86614" quat="0.654522 -0.218173 -0.111425 -0.715252" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.121626 0.0391378 0.001" pos="-0.0524581 -0.284046 0.782769" quat="0.817567 0.320009 0.232713 0.418359" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0841963 0.0308113 0.001" pos="0.196844 -0.61807 0.606051" quat="0.316563 -0.496323 -0.0756838 -0.804812" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0673739 0.0286867 0.001" pos="-0.161934 -0.45367 0.825223" quat="0.43279 -0.550301 0.266737 -0.662354" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0452981 0.015 0.001" pos="0.0331289 -0.574959 0.650318" quat="-0.0150796 0.301245 0.249607 0.920174" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0807486 0.0339472 0.001" pos="-0.260034 -0.643035 0.562451" quat="0.212286 0.00608506 -0.371483 0.903824" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0683243 0.0251833 0.001" pos="-0.273054 -0.487882 0.731032" quat="0.317571 0.0138646 0.354329 -0.879436" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0758917 0.0325057 0.001" pos="0.0577612 -0.228337 0.605731" quat="0.862932 0.294897 -0.0630849 0.405467" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0787101 0.0330123 0.001" pos="0.255186 -0.504244 0.582574" quat="0.752893 0.226279 -0.217398 0.578523" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0963148 0.0309334 0.001" pos="0.072664 -0.713294 0.884709" quat="0.749482 -0.436264 -0.047116 -0.495712" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.122227 0.0490941 0.001" pos="0.0106788 -0.501803 0.694731" quat="0.485069 0.353318 -0.0905209 0.794783" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0662383 0.0278628 0.001" pos="-0.218665 -0.460669 0.591638" quat="-0.0157812 -0.0591374 -0.466416 0.882445" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0747854 0.0261247 0.001" pos="0.176962 -0.534146 0.616096" quat="0.988152 0.140858 0.0469895 0.0388145" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0495831 0.0201691 0.001" pos="-0.149132 -0.624528 0.61644" quat="0.268362 0.0158616 -0.459266 -0.846644" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.116443 0.0355336 0.001" pos="-0.148431 -0.74099 0.491895" quat="0.505509 0.328606 -0.0926 -0.792404" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0488149 0.0212458 0.001" pos="-0.19046 -0.767901 0.524854" quat="0.588198 0.266539 0.0650797 -0.760752" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10093 0.0431645 0.001" pos="-0.00280469 -0.42541 0.636465" quat="0.72294 0.622407 0.186201 0.235152" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0724599 0.0269544 0.001" pos="-0.171813 -0.755447 0.556955" quat="0.710916 -0.185606 0.123924 -0.666927" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0439795 0.0176804 0.001" pos="-0.194765 -0.426946 0.815062" quat="0.816012 0.185643 -0.532674 0.126173" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112622 0.0479303 0.001" pos="-0.174066 -0.414423 0.862493" quat="0.349099 0.374033 0.154781 0.845146" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118609 0.0484551 0.001" pos="0.0879631 -0.682829 0.620766" quat="0.253999 -0.554934 -0.245669 -0.753114" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0844535 0.0349273 0.001" pos="0.162184 -0.310715 0.562725" quat="0.829517 -0.131952 0.0872905 0.535603" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0971819 0.0302382 0.001" pos="-0.164486 -0.810304 0.50607" quat="0.725124 -0.179931 0.403213 -0.528431" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.055526 0.0212374 0.001" pos="0.0216117 -0.54544 0.617004" quat="0.247557 0.299533 -0.0716235 0.918622" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.108358 0.0446137 0.001" pos="0.13575 -0.40987 0.746436" quat="0.107869 -0.621363 0.0355337 -0.775248" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0437922 0.015 0.001" pos="0.18369 -0.562893 0.56321" quat="0.181899 -0.550928 -0.00428414 -0.814477" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0722746 0.0251657 0.001" pos="0.131281 -0.615192 0.605941" quat="0.932633 -0.264777 -0.113912 -0.217055" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0947735 0.0319997 0.001" pos="-0.0792896 -0.597025 0.640611" quat="0.761475 -0.161766 -0.627668 -0.00460661" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119947 0.0432349 0.001" pos="0.310664 -0.471826 0.46253" quat="0.926465 -0.113599 0.195625 0.300814" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0547578 0.0204843 0.001" pos="-0.22675 -0.505416 0.776427" quat="0.606839 0.0315353 -0.301934 -0.734567" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.116446 0.0372381 0.001" pos="-0.156467 -0.793282 0.801422" quat="0.336039 0.242045 -0.414595 -0.81031" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.074597 0.0310996 0.001" pos="0.215714 -0.697217 0.504213" quat="0.995544 -0.0597296 -0.00601872 -0.0727229" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124257 0.0452949 0.001" pos="-0.211213 -0.747704 0.804929" quat="0.114531 0.212285 -0.411618 -0.878856" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.104688 0.040527 0.001" pos="0.0293627 -0.517796 0.839752" quat="0.65151 0.389447 0.292852 0.581467" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0705291 0.0260923 0.001" pos="0.123722 -0.619764 0.648522" quat="0.956413 -0.175128 -0.188077 -0.138677" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0743503 0.0280386 0.001" pos="0.00908388 -0.546131 0.830123" quat="0.670435 0.0934581 0.0899701 0.730539" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0933646 0.0287101 0.001" pos="0.0183765 -0.204145 0.549029" quat="0.743697 0.178751 0.271113 0.584346" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0556468 0.024583 0.001" pos="-0.0966517 -0.430303 0.656732" quat="0.904618 0.0869759 -0.3505 0.226389" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.111476 0.048955 0.001" pos="-0.223375 -0.308357 0.741222" quat="0.638511 0.0292268 0.0318925 0.768396" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0593117 0.0249503 0.001" pos="-0.0528785 -0.628398 0.807963" quat="0.0860357 0.0372707 -0.0326488 0.995059" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.077315 0.0289378 0.001" pos="-0.168702 -0.530776 0.678222" quat="0.184821 -0.286754 0.138906 -0.929687" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0962577 0.0420753 0.001" pos="0.255819 -0.492723 0.596721" quat="0.775506 0.0321517 -0.381317 0.50215" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0930231 0.0311363 0.001" pos="-0.0544876 -0.206254 0.538427" quat="0.563953 -0.0315675 0.391063 0.726657" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0413269 0.0174595 0.001" pos="-0.0734545 -0.379488 0.803238" quat="0.98124 0.0876955 -0.0307014 0.168923" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0500947 0.0155601 0.001" pos="-0.0542269 -0.270864 0.541425" quat="0.176715 -0.235832 0.0193379 0.955396" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0778851 0.029412 0.001" pos="-0.0807382 -0.593552 0.654404" quat="0.702909 0.264344 -0.378092 0.541376" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0812364 0.0298106 0.001" pos="-0.12391 -0.299601 0.817417" quat="0.819617 -0.131699 -0.287384 0.4778" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0959629 0.0409259 0.001" pos="0.0547334 -0.321951 0.63357" quat="0.609956 0.233775 0.289989 0.699435" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123521 0.0452061 0.001" pos="-0.0340743 -0.282829 0.638245" quat="0.851496 0.103007 0.24156 0.453864" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0637131 0.0194606 0.001" pos="0.0270561 -0.562177 0.818384" quat="0.720119 -0.249049 -0.256572 0.594621" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0720673 0.0232516 0.001" pos="0.158934 -0.793597 0.473217" quat="0.774155 0.024495 0.413276 -0.478839" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0455321 0.0170393 0.001" pos="0.155344 -0.727029 0.589176" quat="0.745343 0.246989 -0.577823 0.22267" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0551503 0.0178874 0.001" pos="0.212519 -0.388346 0.568423" quat="0.903563 0.327283 0.204228 -0.186414" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0995716 0.0392907 0.001" pos="-0.0261423 -0.734919 0.556742" quat="0.887079 -0.0373069 0.105705 -0.4478" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109451 0.0382782 0.001" pos="0.0869925 -0.54652 0.749441" quat="0.851848 0.0798576 -0.0240609 0.517107" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115596 0.0494799 0.001" pos="-0.109932 -0.813639 0.524836" quat="0.751821 -0.426804 0.316832 -0.390153" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.111549 0.0482117 0.001" pos="-0.0984951 -0.765055 0.536863" quat="0.574458 0.383124 -0.181047 -0.700311" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0926325 0.0307434 0.001" pos="-0.135984 -0.836324 0.760608" quat="0.477883 0.0706766 0.409961 -0.773669" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0519722 0.0211514 0.001" pos="0.18398 -0.386487 0.582464" quat="0.947981 -0.175778 0.220633 0.147497" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100531 0.0311916 0.001" pos="0.144307 -0.582383 0.665747" quat="0.929241 -0.210558 -0.30358 -0.00402434" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0869601 0.0311777 0.001" pos="0.0801963 -0.643586 0.632132" quat="0.462102 0.323226 -0.265758 0.781895" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0681127 0.028518 0.001" pos="-0.0521085 -0.577886 0.838971" quat="0.360135 0.0129058 0.0693366 0.93023" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0618246 0.0239196 0.001" pos="-0.120541 -0.382164 0.591236" quat="0.807796 -0.0409583 0.136132 0.572062" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0884036 0.030525 0.001" pos="-0.260433 -0.632338 0.600084" quat="0.110174 0.320984 0.612175 0.714194" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0629721 0.0242204 0.001" pos="0.204595 -0.56906 0.602668" quat="0.0992199 -0.622364 0.235806 -0.739739" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0536032 0.0162925 0.001" pos="-0.0723143 -0.488505 0.80082" quat="0.96678 -0.0329282 -0.196883 0.159652" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0421486 0.0179699 0.001" pos="-0.164059 -0.436296 0.710987" quat="0.337272 -0.156998 0.288381 -0.88229" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0424644 0.015 0.001" pos="-0.0352364 -0.597577 0.839793" quat="0.333068 0.0230176 0.0996267 0.937342" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.109328 0.0421943 0.001" pos="0.0874841 -0.470366 0.666143" quat="0.470566 0.553238 0.266056 0.633805" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0564304 0.0244868 0.001" pos="0.201788 -0.309065 0.576478" quat="0.773963 -0.291785 0.160974 0.538452" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0625617 0.0278969 0.001" pos="0.276157 -0.633457 0.496826" quat="0.868187 -0.155142 0.292757 -0.369426" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115937 0.038107 0.001" pos="-0.2152 -0.316335 0.790618" quat="0.660813 0.194347 0.00216449 0.724949" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0913747 0.0386819 0.001" pos="-0.00940017 -0.575599 0.811783" quat="0.469807 -0.00408357 -0.358392 0.806734" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0523473 0.0192783 0.001" pos="-0.0101594 -0.23887 0.531486" quat="0.571896 -0.315753 0.0985493 0.750681" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0746479 0.024713 0.001" pos="-0.00378407 -0.726577 0.794283" quat="0.57112 0.0829365 -0.460739 -0.674288" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104593 0.0386764 0.001" pos="0.207073 -0.554571 0.622693" quat="0.99175 -0.116479 0.0134407 -0.0517981" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0521937 0.0218898 0.001" pos="-0.253392 -0.418024 0.704909" quat="0.167285 -0.210314 0.187695 0.944751" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0436954 0.015 0.001" pos="0.0233518 -0.571364 0.598876" quat="0.128426 -0.326502 -0.117682 -0.929007" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.115406 0.0359856 0.001" pos="-0.0513451 -0.463857 0.638278" quat="0.0192835 -0.138765 0.618828 -0.772932" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0756433 0.0310936 0.001" pos="-0.124861 -0.755586 0.733154" quat="0.131968 0.225323 -0.000611087 -0.965305" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0549954 0.0167685 0.001" pos="-0.126676 -0.453011 0.81488" quat="0.715898 -0.16202 -0.498152 0.46161" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0673898 0.0292539 0.001" pos="-0.152724 -0.601712 0.600832" quat="0.213997 0.274053 -0.09354 0.932926" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0426934 0.0176139 0.001" pos="-0.0761332 -0.458386 0.575314" quat="0.839043 -0.0586735 0.0141532 0.540706" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121386 0.0380928 0.001" pos="0.00268432 -0.831544 0.896678" quat="0.885828 0.0535256 -0.371732 -0.272504" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.100511 0.0334218 0.001" pos="-0.0686936 -0.380552 0.621991" quat="0.790409 0.0396095 0.0946144 0.603931" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0962016 0.0343032 0.001" pos="-0.31179 -0.493914 0.75452" quat="0.291949 0.162061 -0.279025 -0.900359" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.107494 0.0385076 0.001" pos="-0.217408 -0.598359 0.780035" quat="0.387784 0.0376729 -0.136995 -0.910734" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0841944 0.0272516 0.001" pos="-0.229651 -0.509302 0.81072" quat="0.632759 -0.124136 -0.307195 -0.699883" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0735845 0.0321688 0.001" pos="-0.106006 -0.72731 0.547808" quat="0.581743 0.292033 -0.0931993 -0.753396" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0786618 0.023621 0.001" pos="-0.253849 -0.734665 0.546209" quat="0.374301 -0.034108 0.385417 -0.842727" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0558483 0.0243564 0.001" pos="-0.171455 -0.480339 0.825122" quat="0.0443456 0.305 0.407815 0.859474" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.108488 0.0426018 0.001" pos="0.20604 -0.769479 0.441149" quat="0.867005 -0.217067 0.38936 -0.222673" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.107127 0.0416217 0.001" pos="0.0540008 -0.338104 0.681357" quat="0.301365 0.379986 0.0670977 0.871945" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118214 0.045886 0.001" pos="-0.139126 -0.473706 0.588326" quat="0.53404 0.18849 0.182696 0.803676" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0679825 0.0227891 0.001" pos="-0.179975 -0.450232 0.824085" quat="0.358926 -0.236838 -0.220307 -0.875525" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0952202 0.0327709 0.001" pos="-0.0856409 -0.735113 0.589368" quat="0.905013 -0.251387 -0.206267 -0.274244" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0876235 0.0306546 0.001" pos="-0.250623 -0.345991 0.75556" quat="0.161855 -0.149879 -0.172093 0.960064" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.123804 0.05 0.001" pos="0.221253 -0.582101 0.635951" quat="0.92965 0.335213 -0.0819759 -0.129086" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0425737 0.0159952 0.001" pos="0.226063 -0.477963 0.526595" quat="0.688076 0.27155 0.331217 0.585753" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.112801 0.0389539 0.001" pos="0.0245526 -0.433554 0.651482" quat="0.498038 -0.00739885 -0.206338 0.842216" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0744486 0.0321023 0.001" pos="0.00679213 -0.391533 0.769305" quat="0.927748 -0.308185 -0.0462017 -0.205357" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120164 0.0483923 0.001" pos="0.0637316 -0.746756 0.627894" quat="0.0785961 -0.477984 0.132273 -0.864788" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.048409 0.0203175 0.001" pos="0.198683 -0.348552 0.594215" quat="0.868845 -0.275398 0.154356 0.381364" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0528162 0.0229561 0.001" pos="-0.0997923 -0.440317 0.657096" quat="0.896129 -0.0102676 -0.420829 0.140537" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0676261 0.0211007 0.001" pos="-0.112803 -0.81818 0.767092" quat="0.510672 -0.0232936 0.512641 -0.689834" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0891426 0.0299239 0.001" pos="0.186809 -0.734153 0.437197" quat="0.869799 0.205376 0.24364 -0.37671" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0543299 0.0210168 0.001" pos="-0.183891 -0.472483 0.793466" quat="0.355547 0.0444507 -0.554525 0.751074" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0443195 0.0196673 0.001" pos="-0.170234 -0.435032 0.792595" quat="0.774203 0.351188 -0.438744 0.29117" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0841213 0.0355259 0.001" pos="-0.234121 -0.444573 0.777479" quat="0.22571 -0.230528 0.642901 -0.694687" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0971257 0.0405801 0.001" pos="-0.056768 -0.3192 0.667322" quat="0.163268 -0.481084 -0.00828478 -0.861297" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.10203 0.0344085 0.001" pos="-0.236716 -0.495249 0.667306" quat="0.196117 -0.250047 -0.0360906 -0.947477" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.05537 0.0176141 0.001" pos="-0.191669 -0.400986 0.824444" quat="-0.0146256 -0.190951 0.190181 -0.962889" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0528434 0.019258 0.001" pos="-0.248944 -0.483325 0.79516" quat="0.392615 -0.415004 0.309642 -0.760097" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.104101 0.0359387 0.001" pos="0.259678 -0.743658 0.549573" quat="0.955581 0.28234 -0.0816899 -0.0217985" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0875092 0.0392383 0.001" pos="-0.00226446 -0.359267 0.635922" quat="0.318446 -0.206049 -0.474364 0.794428" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0629394 0.02231 0.001" pos="-0.210065 -0.50294 0.695018" quat="0.363048 0.184892 -0.43731 -0.80173" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0602115 0.0199339 0.001" pos="0.0138474 -0.560032 0.838191" quat="0.72238 0.00702113 -0.0266063 0.690949" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.094783 0.0398597 0.001" pos="0.100597 -0.695312 0.850556" quat="0.896078 0.246337 -0.320726 -0.183021" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.1032 0.0434199 0.001" pos="-0.0747745 -0.702402 0.859936" quat="0.276282 -0.189984 0.129453 -0.933175" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.113929 0.0381538 0.001" pos="-0.0440132 -0.693118 0.888642" quat="0.271357 -0.137773 -0.480021 -0.822778" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0778068 0.0279634 0.001" pos="-0.272514 -0.508113 0.742615" quat="0.389593 0.0581636 0.0215811 -0.918895" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0838447 0.0277009 0.001" pos="0.00266509 -0.500331 0.628868" quat="0.346917 0.061904 -0.414907 0.838849" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0617723 0.022602 0.001" pos="-0.204957 -0.482055 0.806057" quat="0.58252 -0.42408 -0.140556 -0.679021" material="leaf"/>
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
    <body name="avocado" pos="0.0471909 -0.364664 0.568983" quat="0.997335 -0.0320997 -0.0655168 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0192126 0.0192126 0.023078" pos="0 0 -0.00256397" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0167454 0.0167454 0.0222701" pos="0 0 0.0033718" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0236419 -0.00169022 0.000754713 0.0518885" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00169022 0.000754713 0.0518885 -0.00676088 0.00301885 0.0801351" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00676088 0.00301885 0.0801351 -0.015212 0.00679242 0.108382" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0762991 -0.0855062 0.590558" xyaxes="-0.994608 0.103709 0 -0.00794857 -0.0762297 0.997059" fovy="69.4"/>
  </worldbody>
</mujoco>
