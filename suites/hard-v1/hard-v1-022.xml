<mujoco model="hard-v1-022">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.301294" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.301294 -0.077678 -0.532933 0.430803" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.077678 -0.532933 0.430803 -0.135578 -0.489147 0.504724" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.135578 -0.489147 0.504724 -0.153448 -0.429376 0.53485" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.135578 -0.489147 0.504724 -0.156686 -0.432288 0.545599" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.077678 -0.532933 0.430803 -0.140658 -0.572847 0.495889" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.140658 -0.572847 0.495889 -0.16851 -0.595066 0.547705" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.140658 -0.572847 0.495889 -0.188298 -0.564442 0.558528" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.077678 -0.532933 0.430803 -0.180982 -0.516322 0.476144" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.180982 -0.516322 0.476144 -0.251166 -0.468715 0.499472" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.180982 -0.516322 0.476144 -0.2235 -0.485804 0.538537" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.301294 0.00921314 -0.657674 0.502669" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.00921314 -0.657674 0.502669 -0.038134 -0.683881 0.688783" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.038134 -0.683881 0.688783 -0.0383077 -0.664095 0.842094" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.038134 -0.683881 0.688783 -0.0152567 -0.701224 0.809526" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.00921314 -0.657674 0.502669 -0.035807 -0.770986 0.628999" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.035807 -0.770986 0.628999 -0.0785394 -0.858015 0.674984" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.035807 -0.770986 0.628999 0.00116599 -0.830555 0.742419" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.035807 -0.770986 0.628999 -0.0994455 -0.835545 0.694617" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.00921314 -0.657674 0.502669 0.0767809 -0.687673 0.690365" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0767809 -0.687673 0.690365 0.166987 -0.741099 0.801675" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0767809 -0.687673 0.690365 0.105172 -0.747622 0.8141" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0767809 -0.687673 0.690365 0.128889 -0.757658 0.777204" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.301294 0.154408 -0.589477 0.513367" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.154408 -0.589477 0.513367 0.24415 -0.690387 0.645936" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.24415 -0.690387 0.645936 0.327106 -0.676443 0.739882" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.24415 -0.690387 0.645936 0.292946 -0.78045 0.72142" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.154408 -0.589477 0.513367 0.313212 -0.558921 0.581407" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.313212 -0.558921 0.581407 0.41079 -0.498047 0.617912" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.313212 -0.558921 0.581407 0.386648 -0.492355 0.643122" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.154408 -0.589477 0.513367 0.296976 -0.682483 0.619681" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.296976 -0.682483 0.619681 0.435122 -0.723237 0.633731" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.296976 -0.682483 0.619681 0.436623 -0.726885 0.65248" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.301294 0.0769461 -0.397147 0.568221" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0769461 -0.397147 0.568221 0.152262 -0.37611 0.70343" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0769461 -0.397147 0.568221 0.0695006 -0.347187 0.630561" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0769461 -0.397147 0.568221 0.102111 -0.389181 0.750416" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0381378 -0.683448 0.692134 0.00413486 -0.370659 0.651814" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.11791 0.0472992 0.001" pos="0.115357 -0.86815 0.714015" quat="0.651786 0.254371 -0.0174362 -0.714259" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0806563 0.0303836 0.001" pos="0.291216 -0.696121 0.826339" quat="0.0810336 -0.553024 0.0648588 -0.826675" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0622852 0.0245615 0.001" pos="0.375314 -0.760417 0.681117" quat="0.781948 0.0503015 -0.419771 -0.458061" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0586533 0.0184503 0.001" pos="-0.169675 -0.445629 0.55457" quat="0.873682 0.0922401 -0.238004 0.414157" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.124727 0.05 0.001" pos="-0.0957524 -0.809753 0.835656" quat="0.463862 0.0555183 -0.369374 -0.803314" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.112001 0.0394523 0.001" pos="0.451363 -0.83255 0.670386" quat="0.7963 -0.0988696 -0.118823 -0.584818" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0975126 0.0302332 0.001" pos="-0.00038363 -0.761523 0.883671" quat="0.804038 0.148509 -0.318397 -0.479677" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115092 0.0417793 0.001" pos="-0.0512666 -0.360442 0.552756" quat="0.813714 0.46486 0.0794962 0.339786" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.050804 0.0198902 0.001" pos="0.0655926 -0.819004 0.749198" quat="0.991281 0.0830391 -0.0442354 0.0922467" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0822157 0.0349022 0.001" pos="-0.117526 -0.62499 0.74551" quat="0.268046 0.141627 0.178337 0.936103" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0892867 0.0377625 0.001" pos="0.10396 -0.780732 0.86688" quat="0.428711 -0.247226 -0.428994 -0.755679" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0419412 0.015 0.001" pos="-0.0217762 -0.613638 0.820427" quat="0.792396 -0.130347 -0.166913 0.572065" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0671665 0.0205712 0.001" pos="0.0214129 -0.368854 0.72416" quat="0.197347 0.132456 -0.31928 0.917371" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.10365 0.0331266 0.001" pos="-0.182279 -0.873179 0.622161" quat="0.10412 0.344505 -0.251891 -0.898346" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0613094 0.0190914 0.001" pos="0.385277 -0.63689 0.710304" quat="0.912213 0.221407 0.26575 0.219598" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105812 0.0395696 0.001" pos="0.0309901 -0.29686 0.761919" quat="0.460809 -0.0849282 -0.460675 0.753804" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0561017 0.0196007 0.001" pos="-0.137717 -0.877254 0.64076" quat="0.188019 0.218672 0.183069 -0.93985" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0651832 0.0232832 0.001" pos="-0.27181 -0.544354 0.550059" quat="0.381725 -0.0865381 -0.157774 -0.90659" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0765555 0.0259354 0.001" pos="-0.072924 -0.792384 0.768811" quat="0.0470716 0.404031 0.131188 0.904065" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0952221 0.0333627 0.001" pos="0.460814 -0.828228 0.614389" quat="0.778117 0.121832 0.0158241 -0.615987" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0873914 0.030661 0.001" pos="0.433633 -0.808329 0.606184" quat="0.751787 0.251665 0.0527355 -0.607206" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0689597 0.0239563 0.001" pos="0.0106719 -0.37214 0.660547" quat="0.0737236 0.222487 0.29023 0.92781" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.120274 0.0423356 0.001" pos="-0.142808 -0.678148 0.826198" quat="0.10104 0.224368 -0.158597 0.956189" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0819057 0.0281288 0.001" pos="0.235899 -0.792465 0.756915" quat="0.83456 0.398839 0.101724 -0.366182" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0480578 0.019699 0.001" pos="-0.276263 -0.439706 0.449422" quat="0.477592 -0.270014 0.423342 0.720957" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0415037 0.0168932 0.001" pos="-0.134425 -0.86158 0.667454" quat="0.0448031 0.0588026 0.206905 -0.975564" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123816 0.0385402 0.001" pos="0.451946 -0.759879 0.51159" quat="0.833252 0.0518223 0.496556 -0.237567" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119314 0.0476073 0.001" pos="-0.348168 -0.517876 0.432442" quat="0.117382 0.25632 -0.12087 -0.951794" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.117208 0.0384533 0.001" pos="0.216181 -0.678972 0.819728" quat="0.775273 0.52074 -0.0613737 0.352157" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.118303 0.0488532 0.001" pos="-0.189924 -0.751899 0.68207" quat="0.20151 0.0751452 0.0124524 0.97652" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0762707 0.0298755 0.001" pos="0.0590383 -0.719355 0.744305" quat="0.953515 -0.259061 0.0320296 -0.150565" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0630903 0.0250821 0.001" pos="0.361143 -0.617678 0.707847" quat="0.840944 -0.287011 -0.00908858 0.458646" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0436119 0.0181071 0.001" pos="0.124706 -0.345824 0.605646" quat="0.949051 0.193129 -0.0161491 0.24848" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0780648 0.0299586 0.001" pos="-0.112929 -0.71211 0.8645" quat="0.311345 -0.0459361 -0.381919 -0.86896" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0423878 0.015 0.001" pos="0.0626452 -0.765452 0.745018" quat="0.514118 -0.021703 0.0598012 -0.855357" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.106808 0.0405083 0.001" pos="-0.260627 -0.37686 0.500379" quat="0.559544 -0.173284 0.0172353 0.8103" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0471174 0.015804 0.001" pos="0.102621 -0.449042 0.758302" quat="0.710987 -0.0992972 -0.107829 -0.687758" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.111312 0.048536 0.001" pos="0.496699 -0.700271 0.529151" quat="0.868155 -0.137027 0.447346 0.165563" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0966082 0.0347347 0.001" pos="0.0209581 -0.726256 0.884156" quat="0.131529 0.324693 -0.0831178 0.932934" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0803244 0.0263351 0.001" pos="0.065838 -0.765525 0.84104" quat="-0.00256026 -0.452174 0.200696 -0.869053" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123486 0.05 0.001" pos="0.499881 -0.485428 0.568092" quat="0.833904 -0.482508 0.206604 0.170604" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.101229 0.0368245 0.001" pos="-0.17585 -0.877627 0.621561" quat="0.158838 0.350481 -0.172941 -0.906656" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.123027 0.0403809 0.001" pos="0.252989 -0.763919 0.727864" quat="0.956839 -0.251557 0.142962 -0.0272061" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0981894 0.0422302 0.001" pos="0.138461 -0.861381 0.732913" quat="0.69896 0.231808 0.0563145 -0.674202" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.118305 0.0470753 0.001" pos="-0.135705 -0.707985 0.863677" quat="0.0880684 -0.208329 -0.263983 -0.937633" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124736 0.05 0.001" pos="0.471382 -0.787442 0.766671" quat="0.798742 -0.140756 -0.457036 -0.365126" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0400086 0.0170574 0.001" pos="-0.000268748 -0.775456 0.748449" quat="0.713411 0.273981 -0.269088 0.586149" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0970879 0.0369007 0.001" pos="0.435002 -0.584632 0.597061" quat="0.981086 -0.035923 0.00385014 -0.190173" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0955527 0.0332511 0.001" pos="0.110214 -0.831286 0.700533" quat="0.716803 0.0130193 0.243026 -0.653423" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.053669 0.0174362 0.001" pos="0.375188 -0.724775 0.731669" quat="0.921972 -0.00853503 0.0683854 -0.381074" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0473052 0.015 0.001" pos="0.425605 -0.776167 0.632829" quat="0.777138 0.143674 -0.127771 -0.599241" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115173 0.05 0.001" pos="-0.14043 -0.751458 0.766008" quat="0.21678 0.452844 0.0991768 0.859129" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0912386 0.0396599 0.001" pos="-0.202875 -0.662662 0.580928" quat="0.611648 0.0731855 -0.36736 -0.696834" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0986136 0.0375565 0.001" pos="0.389968 -0.509107 0.7517" quat="0.67364 -0.286547 -0.594046 -0.333479" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0664212 0.0264821 0.001" pos="0.451844 -0.55116 0.642979" quat="0.887159 -0.315849 -0.118171 -0.314998" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0905536 0.0332273 0.001" pos="0.374728 -0.794103 0.594639" quat="0.790109 0.0124328 0.213589 -0.574415" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.06411 0.0233244 0.001" pos="0.386668 -0.473315 0.563944" quat="0.845623 0.0670735 0.401116 0.345729" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.104971 0.0327346 0.001" pos="0.485666 -0.660407 0.55697" quat="0.857626 0.288813 0.404581 0.131831" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0619312 0.0202848 0.001" pos="-0.214039 -0.435201 0.496689" quat="0.162272 -0.150391 0.0302821 0.974748" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0491935 0.0175388 0.001" pos="0.045142 -0.371469 0.774115" quat="0.128307 0.199524 0.0682664 0.969055" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0430047 0.015 0.001" pos="0.061182 -0.352659 0.769271" quat="0.383471 0.0119546 -0.397851 0.83338" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0616477 0.0217011 0.001" pos="0.35199 -0.732445 0.692305" quat="0.768498 0.524959 -0.130099 -0.341911" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0591411 0.020428 0.001" pos="-0.135909 -0.858143 0.63823" quat="0.226306 0.34898 -0.0852995 -0.905385" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.105495 0.0443221 0.001" pos="0.219662 -0.805621 0.72074" quat="0.797076 0.419377 0.0509091 -0.43151" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0704854 0.0276828 0.001" pos="0.402418 -0.421451 0.591048" quat="0.702205 -0.101776 0.0946249 0.698281" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0422924 0.0165246 0.001" pos="0.00581854 -0.761648 0.720348" quat="0.821031 -0.170071 -0.439082 0.322786" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0821916 0.031398 0.001" pos="0.39773 -0.741561 0.725113" quat="0.900148 -0.230341 0.168596 -0.329017" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.101576 0.0331039 0.001" pos="0.0193258 -0.76608 0.809105" quat="0.819168 -0.275305 -0.0511081 -0.500559" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.124351 0.0479957 0.001" pos="-0.244487 -0.456764 0.501809" quat="0.465702 -0.00773959 0.192675 0.863677" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0832685 0.0273638 0.001" pos="0.140982 -0.711292 0.891079" quat="0.350536 0.498518 -0.233046 0.757822" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0517009 0.0210797 0.001" pos="0.342598 -0.758345 0.630345" quat="0.766468 -0.0895763 0.0453677 -0.634385" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0426882 0.015 0.001" pos="0.00434687 -0.646302 0.755749" quat="0.787629 0.403725 0.0676417 0.460512" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.100516 0.0431812 0.001" pos="-0.0637618 -0.855957 0.80257" quat="0.808755 -0.0192199 -0.57484 -0.122904" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0720644 0.0312174 0.001" pos="0.444344 -0.78728 0.58381" quat="0.796999 0.0350076 0.326807 -0.506719" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0713956 0.0230616 0.001" pos="0.0560053 -0.798261 0.752348" quat="0.508019 0.182948 -0.239898 -0.806781" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0589981 0.0180338 0.001" pos="0.480357 -0.723763 0.593035" quat="0.845762 -0.287196 0.417914 0.165992" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0557513 0.0216824 0.001" pos="0.0619255 -0.7162 0.857348" quat="0.136964 0.43103 0.188371 0.871763" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0922099 0.0377 0.001" pos="0.496816 -0.734879 0.564123" quat="0.881407 0.0620113 0.462253 -0.0748226" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.119433 0.0397362 0.001" pos="0.428866 -0.725547 0.675529" quat="0.965687 0.050823 0.171502 -0.188286" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0637827 0.0204947 0.001" pos="-0.249843 -0.611875 0.545526" quat="0.312815 0.107471 -0.0597722 -0.94182" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0710098 0.0262526 0.001" pos="-0.224888 -0.422034 0.502413" quat="0.206265 -0.140617 0.181916 0.951098" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0525072 0.0200506 0.001" pos="-0.0555637 -0.869642 0.722425" quat="0.857474 -0.12559 -0.267464 -0.421222" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0726925 0.0307192 0.001" pos="0.0922562 -0.304207 0.76971" quat="0.414993 0.521145 0.466061 0.582216" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0858175 0.037146 0.001" pos="-0.0977919 -0.738765 0.867369" quat="0.437788 -0.115224 -0.168163 -0.875663" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0857398 0.0339507 0.001" pos="0.0378178 -0.821801 0.824565" quat="0.404783 0.043049 -0.222531 -0.885877" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0766984 0.0333633 0.001" pos="0.235875 -0.829015 0.675716" quat="0.516647 0.125776 -0.00507491 -0.846895" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0934732 0.0371925 0.001" pos="-0.159811 -0.887546 0.624363" quat="0.432831 0.106831 0.512196 -0.734097" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0611415 0.0229016 0.001" pos="-0.220143 -0.59582 0.487753" quat="0.195847 0.119402 0.191615 -0.954291" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0855765 0.0278604 0.001" pos="0.162397 -0.323751 0.641758" quat="0.883205 0.416841 -0.0392494 0.211311" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.124038 0.05 0.001" pos="0.0980803 -0.249589 0.54244" quat="0.763445 0.0655764 0.29282 0.571933" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0617171 0.0204696 0.001" pos="0.462298 -0.543437 0.637224" quat="0.936306 0.164 -0.202743 -0.235224" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101565 0.0411476 0.001" pos="-0.00481719 -0.808359 0.766522" quat="0.753563 0.136492 -0.160135 -0.622791" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.118342 0.05 0.001" pos="0.2479 -0.707843 0.810895" quat="0.957134 0.173652 -0.0935069 0.212123" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0482316 0.0184794 0.001" pos="-0.101754 -0.406204 0.547026" quat="0.927971 -0.122143 -0.201217 0.288899" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0580156 0.0258275 0.001" pos="0.046062 -0.426395 0.778786" quat="0.199883 -0.276102 0.271372 -0.900096" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.112773 0.0381166 0.001" pos="0.157306 -0.868498 0.803024" quat="0.660584 0.160451 -0.180645 -0.710811" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.113736 0.0434701 0.001" pos="-0.271777 -0.392168 0.500401" quat="0.184241 -0.0804612 0.322213 0.925073" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101485 0.0317726 0.001" pos="0.182247 -0.664475 0.811418" quat="0.76357 0.545214 -0.0206217 0.345366" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0967222 0.0337009 0.001" pos="-0.257219 -0.393127 0.492322" quat="0.550003 0.125657 0.451762 0.691099" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0945714 0.0316588 0.001" pos="-0.287564 -0.594813 0.52346" quat="0.051508 0.210649 -0.445529 -0.868607" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.105972 -0.345203 0.3" quat="0.969932 0 0 -0.243377" material="board"/>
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
    <body name="avocado" pos="0.00402767 -0.385203 0.545631" quat="0.999916 -0.00876544 -0.00950945 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218241 0.0218241 0.0307297" pos="0 0 -0.00107331" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0208782 0.0208782 0.0303916" pos="0 0 0.00141148" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298031 0.000236545 0.00140897 0.0553354" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000236545 0.00140897 0.0553354 0.000946181 0.0056359 0.0808678" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000946181 0.0056359 0.0808678 0.00212891 0.0126808 0.1064" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0420408 -0.0693794 0.521091" xyaxes="-0.992834 0.119499 0 0.00919164 0.0763668 0.997037" fovy="69.4"/>
  </worldbody>
</mujoco>
