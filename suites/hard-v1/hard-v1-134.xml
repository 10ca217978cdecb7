<mujoco model="hard-v1-134">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.277196" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.277196 0.0343096 -0.588568 0.499266" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0343096 -0.588568 0.499266 0.114903 -0.663712 0.623178" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.114903 -0.663712 0.623178 0.201445 -0.697213 0.694584" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.114903 -0.663712 0.623178 0.186654 -0.751797 0.680507" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.114903 -0.663712 0.623178 0.19423 -0.690686 0.684517" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0343096 -0.588568 0.499266 0.0888372 -0.596032 0.6461" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0888372 -0.596032 0.6461 0.0778058 -0.604497 0.750935" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0888372 -0.596032 0.6461 0.0864069 -0.579119 0.74005" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.277196 0.147156 -0.459166 0.521216" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.147156 -0.459166 0.521216 0.284256 -0.360577 0.616676" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.284256 -0.360577 0.616676 0.310452 -0.293951 0.68595" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.284256 -0.360577 0.616676 0.320289 -0.285372 0.65837" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.147156 -0.459166 0.521216 0.234023 -0.334533 0.632634" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.234023 -0.334533 0.632634 0.280463 -0.315594 0.741488" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.234023 -0.334533 0.632634 0.247721 -0.271251 0.67705" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.234023 -0.334533 0.632634 0.284595 -0.274384 0.659585" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.147156 -0.459166 0.521216 0.284378 -0.408564 0.630048" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.284378 -0.408564 0.630048 0.408891 -0.339218 0.657205" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.284378 -0.408564 0.630048 0.330931 -0.333512 0.738837" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.277196 -0.0527153 -0.463632 0.462053" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0527153 -0.463632 0.462053 -0.0945997 -0.369504 0.52911" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0945997 -0.369504 0.52911 -0.116481 -0.341101 0.609955" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0945997 -0.369504 0.52911 -0.139861 -0.342492 0.590919" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0527153 -0.463632 0.462053 -0.0347768 -0.40365 0.583475" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0347768 -0.40365 0.583475 0.0148871 -0.360051 0.648897" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0347768 -0.40365 0.583475 -0.0196414 -0.327961 0.636216" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0347768 -0.40365 0.583475 -0.0259129 -0.323733 0.638471" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0527153 -0.463632 0.462053 -0.134694 -0.472127 0.589637" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.134694 -0.472127 0.589637 -0.189774 -0.433206 0.659024" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.134694 -0.472127 0.589637 -0.150577 -0.465785 0.689414" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.0864866 -0.579673 0.736972 -0.0212304 -0.328111 0.688897" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0443522 0.0154098 0.001" pos="0.102548 -0.52217 0.744402" quat="0.796828 -0.0323367 -0.0703314 0.599228" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0497228 0.0187616 0.001" pos="0.239672 -0.380424 0.677544" quat="0.260927 0.223147 -0.322714 0.882031" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.094923 0.0383665 0.001" pos="0.407398 -0.38583 0.654324" quat="0.987697 -0.153135 0.0299039 0.010455" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0423311 0.0182916 0.001" pos="0.377467 -0.30609 0.719619" quat="0.90382 -0.298258 0.0884849 0.293807" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.116989 0.0404577 0.001" pos="-0.0393715 -0.403312 0.696487" quat="0.938574 -0.127832 -0.220871 0.232281" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0405861 0.015 0.001" pos="-0.0167921 -0.341449 0.689605" quat="0.306953 0.360745 -0.235567 0.848617" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.111008 0.0342419 0.001" pos="0.0754351 -0.458294 0.67067" quat="0.896142 0.175094 -0.289851 -0.286805" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0731183 0.0319505 0.001" pos="0.168113 -0.270981 0.689479" quat="0.238571 0.184041 -0.14633 0.942232" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104969 0.0344641 0.001" pos="0.148719 -0.696646 0.763787" quat="0.87877 -0.126588 -0.0743372 -0.454106" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0613902 0.0272397 0.001" pos="-0.2084 -0.511879 0.683953" quat="0.318128 0.0475709 -0.374354 -0.869707" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.111339 0.0354852 0.001" pos="0.515168 -0.400388 0.626791" quat="0.959341 -0.0164146 0.129745 -0.250124" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0727534 0.0304974 0.001" pos="0.255537 -0.315748 0.767196" quat="0.211427 0.267276 -0.0861131 0.936187" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.108752 0.0400109 0.001" pos="-0.182502 -0.440352 0.613909" quat="0.384527 -0.195928 -0.0338607 -0.901446" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.120014 0.0397908 0.001" pos="0.427198 -0.265404 0.759881" quat="0.778226 0.0414609 -0.47811 0.405039" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0802118 0.0357781 0.001" pos="0.121968 -0.768162 0.592556" quat="0.55016 0.382581 -0.0920127 -0.736539" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0687802 0.0257359 0.001" pos="0.116013 -0.692139 0.719458" quat="0.227226 -0.573086 -0.0991564 -0.781094" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.111051 0.0470863 0.001" pos="0.423927 -0.306082 0.607922" quat="0.822277 0.552485 0.135861 -0.0127909" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110394 0.0350189 0.001" pos="0.252697 -0.206181 0.753608" quat="0.503998 0.376065 -0.208975 0.748926" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0881971 0.0346777 0.001" pos="-0.236664 -0.339614 0.555275" quat="0.0405416 -0.171277 0.148888 0.973064" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0683063 0.0221914 0.001" pos="-0.0449511 -0.344323 0.705961" quat="-0.364318 -0.48319 0.489321 -0.627984" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.11922 0.0359837 0.001" pos="0.263778 -0.590128 0.653223" quat="0.880989 -0.30155 -0.0839049 0.354805" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116433 0.0358255 0.001" pos="0.160168 -0.809437 0.659522" quat="0.713483 -0.13984 0.105241 -0.678462" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0960461 0.0398243 0.001" pos="-0.0710508 -0.26587 0.607897" quat="0.843982 0.0505756 -0.214939 0.488812" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0935713 0.0319268 0.001" pos="-0.0733597 -0.529145 0.728013" quat="0.914774 -0.119117 -0.181617 -0.34061" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.123966 0.0444418 0.001" pos="-0.0499935 -0.24325 0.669098" quat="0.45135 0.296011 0.285918 0.791778" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0684528 0.0209148 0.001" pos="0.0952444 -0.367407 0.627614" quat="0.794576 0.591695 0.076667 -0.112554" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.103444 0.0433402 0.001" pos="0.161023 -0.324991 0.748243" quat="0.0664314 0.346188 -0.140783 0.92516" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.106797 0.0349486 0.001" pos="-0.0858474 -0.223221 0.610413" quat="0.7903 -0.0344002 -0.0289795 0.611066" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0484359 0.0200582 0.001" pos="-0.16685 -0.394237 0.60691" quat="0.474551 -0.107425 -0.219619 -0.845594" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.104086 0.03654 0.001" pos="0.410753 -0.229784 0.616117" quat="0.714349 -0.128397 0.113762 0.678438" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.111932 0.0424212 0.001" pos="0.362311 -0.288581 0.757604" quat="0.900094 0.0218171 -0.432745 -0.0456761" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114409 0.0403867 0.001" pos="0.442966 -0.265543 0.622261" quat="0.982547 -0.0926886 0.133449 0.0905645" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0801267 0.0348676 0.001" pos="0.125312 -0.52995 0.785203" quat="0.865345 0.0132227 -0.208906 0.455369" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.084278 0.035994 0.001" pos="0.358259 -0.250953 0.615033" quat="0.878193 -0.128648 0.20472 0.412694" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0445569 0.0159489 0.001" pos="0.101786 -0.633397 0.750986" quat="0.744877 -0.266615 -0.0711455 -0.607464" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0435098 0.0185714 0.001" pos="0.216475 -0.658724 0.736011" quat="0.791472 0.0448242 -0.422393 0.439485" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0849845 0.0275851 0.001" pos="0.433138 -0.295904 0.574661" quat="0.602252 -0.554252 0.159933 0.551832" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0617488 0.0277579 0.001" pos="0.101157 -0.504501 0.742221" quat="0.755248 0.158715 0.0878519 0.629835" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0682478 0.0261128 0.001" pos="0.44599 -0.313976 0.587086" quat="0.828803 -0.189499 0.443146 0.28425" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0676711 0.0280159 0.001" pos="0.287295 -0.216125 0.627537" quat="0.504367 -0.214619 0.0138795 0.836277" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.123109 0.0443626 0.001" pos="0.00447387 -0.224329 0.625549" quat="0.635094 -0.24281 -0.141952 0.719409" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123945 0.0431278 0.001" pos="0.0624399 -0.739136 0.750979" quat="0.659248 -0.048286 -0.057384 -0.748176" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0539196 0.0214967 0.001" pos="-0.0159892 -0.301116 0.666875" quat="0.525006 -0.0191503 -0.277769 0.804268" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0710171 0.0287544 0.001" pos="0.0384054 -0.514977 0.711661" quat="0.464288 -0.0120967 -0.106016 0.879233" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.103375 0.0355499 0.001" pos="-0.0744981 -0.328582 0.743196" quat="0.002486 0.545105 -0.00232292 0.838361" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0714153 0.0305402 0.001" pos="-0.102649 -0.255841 0.607315" quat="0.628017 -0.430848 -0.349896 0.545471" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0901196 0.0362731 0.001" pos="0.276791 -0.640354 0.647565" quat="0.941859 0.159125 0.206272 0.21221" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.097498 0.0388187 0.001" pos="0.180588 -0.627911 0.764349" quat="0.736814 0.089759 -0.532065 0.407377" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.124417 0.0476412 0.001" pos="0.217062 -0.823976 0.663207" quat="0.692933 -0.351618 0.350985 -0.522511" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0478098 0.0212244 0.001" pos="0.267524 -0.322777 0.705903" quat="0.393263 -0.0368697 -0.367641 0.841917" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.103563 0.0456571 0.001" pos="0.0306969 -0.707819 0.730126" quat="0.529307 0.0746243 -0.228968 -0.813535" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0707457 0.0253026 0.001" pos="0.428383 -0.281403 0.596957" quat="0.748941 -0.229681 0.302577 0.542937" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0539146 0.0208525 0.001" pos="-0.183054 -0.343884 0.601566" quat="0.000888862 0.00248539 0.419315 0.907837" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0537026 0.017618 0.001" pos="0.0397521 -0.305693 0.647566" quat="0.954873 0.25712 -0.0301145 0.145604" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0789357 0.0265871 0.001" pos="-0.0693807 -0.502983 0.705021" quat="0.954897 -0.0101636 -0.218148 -0.201197" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0488863 0.0184585 0.001" pos="0.353045 -0.255341 0.658188" quat="0.882908 0.232728 0.313756 0.260516" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0615864 0.0213926 0.001" pos="-0.104201 -0.398445 0.659213" quat="0.756985 -0.0845367 -0.36504 -0.535326" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.121454 0.0485335 0.001" pos="0.312473 -0.700031 0.617337" quat="0.957661 0.0326598 0.284936 -0.0250878" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0692741 0.0208972 0.001" pos="0.0258364 -0.273351 0.597147" quat="0.854875 -0.279602 0.136819 0.41508" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0768438 0.0340866 0.001" pos="-0.16429 -0.553606 0.691819" quat="0.633518 -0.0592097 -0.153267 -0.756081" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0987572 0.0346824 0.001" pos="-0.0445127 -0.33242 0.741896" quat="-0.0133427 0.488611 0.271205 0.829174" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0571019 0.0254193 0.001" pos="0.0416999 -0.342474 0.656758" quat="0.9562 0.183711 -0.220932 0.0558615" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0811999 0.0289059 0.001" pos="0.334615 -0.236839 0.581861" quat="0.622161 -0.477749 0.0921737 0.613331" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0808591 0.0354466 0.001" pos="0.283178 -0.658311 0.663037" quat="0.927919 0.255512 0.220807 0.157875" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.115828 0.0403177 0.001" pos="0.151005 -0.473217 0.709465" quat="0.853767 0.116983 0.0127345 0.507182" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0948198 0.0312505 0.001" pos="0.360733 -0.413645 0.79559" quat="0.72999 -0.384152 -0.224238 -0.518902" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0881662 0.0320161 0.001" pos="0.259882 -0.262516 0.762391" quat="0.392815 0.0367942 -0.206758 0.895318" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0723232 0.0220221 0.001" pos="0.1545 -0.6308 0.736596" quat="0.939926 -0.0325017 -0.190173 -0.281631" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.100832 0.0371839 0.001" pos="0.458697 -0.327876 0.756965" quat="0.858823 -0.00965067 -0.50791 0.0660083" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105562 0.032199 0.001" pos="0.263474 -0.19911 0.752933" quat="0.667587 -0.00201838 -0.129971 0.733097" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.066623 0.028411 0.001" pos="-0.149671 -0.416957 0.728234" quat="0.813507 -0.289596 -0.501196 -0.056069" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0531549 0.0233328 0.001" pos="-0.197359 -0.356275 0.562137" quat="0.0920384 0.125564 0.165053 -0.97392" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.124518 0.0441054 0.001" pos="-0.248859 -0.316917 0.515355" quat="0.0934701 -0.224683 -0.142018 0.959485" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0410946 0.0150978 0.001" pos="0.454169 -0.365298 0.67761" quat="0.934407 -0.174556 -0.143181 -0.275524" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0646156 0.0249261 0.001" pos="0.224719 -0.332596 0.795729" quat="0.218621 -0.319561 -0.269163 -0.881837" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0573307 0.0196826 0.001" pos="0.355304 -0.289993 0.68945" quat="0.784881 -0.333938 0.0375692 0.52061" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0991071 0.0358559 0.001" pos="-0.242141 -0.394724 0.568254" quat="0.275489 -0.261462 -0.0115695 0.924992" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0821889 0.0356035 0.001" pos="-0.0651253 -0.503112 0.700632" quat="0.953087 -0.0832759 -0.202511 -0.208995" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0446369 0.015768 0.001" pos="0.202763 -0.636749 0.690121" quat="0.689954 -0.523397 -0.443404 0.231112" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0824386 0.0315713 0.001" pos="0.246101 -0.239084 0.675596" quat="0.404507 0.0883302 -0.172446 0.893775" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.071698 0.0317112 0.001" pos="0.312154 -0.283889 0.582244" quat="0.903206 -0.0525224 0.389652 0.172141" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0450262 0.0150309 0.001" pos="0.440725 -0.33022 0.607118" quat="0.870773 0.0832479 0.482941 0.0399073" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0582972 0.0242465 0.001" pos="0.27459 -0.306836 0.777392" quat="0.248004 0.232724 -0.197796 0.919353" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0495282 0.0182854 0.001" pos="0.256612 -0.228264 0.633842" quat="0.593118 -0.119765 0.102334 0.789554" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.1202 0.0390573 0.001" pos="0.493721 -0.401045 0.586118" quat="0.837354 0.440835 0.13901 -0.291855" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.115323 0.0389469 0.001" pos="-0.0492139 -0.397774 0.735064" quat="0.934432 0.125423 -0.147299 0.299014" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11771 0.0364261 0.001" pos="0.10729 -0.29673 0.580332" quat="0.874436 -0.307246 0.159584 0.339845" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.102946 0.0457024 0.001" pos="-0.217809 -0.383119 0.627372" quat="0.398706 0.0856465 0.0877639 0.908843" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.114128 0.0400147 0.001" pos="0.246688 -0.795865 0.633472" quat="0.839116 -0.0931122 0.277516 -0.458475" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0547574 0.0237096 0.001" pos="0.131807 -0.759543 0.708303" quat="0.467774 -0.283711 -0.275108 -0.790576" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0877269 0.035105 0.001" pos="0.229929 -0.374803 0.80852" quat="0.419118 -0.279958 -0.220689 -0.835021" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.071765 0.0260207 0.001" pos="0.37394 -0.383433 0.795285" quat="0.707495 -0.497287 -0.116449 -0.488463" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110418 0.0472149 0.001" pos="0.225992 -0.75451 0.586997" quat="0.873811 -0.169753 0.354003 -0.286915" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0987403 0.0297057 0.001" pos="0.170758 -0.511938 0.707618" quat="0.854065 0.368564 0.0716302 0.360004" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0999285 0.0401237 0.001" pos="0.370078 -0.256151 0.584961" quat="0.922007 -0.147643 0.329882 0.138859" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.105739 0.0430398 0.001" pos="-0.0995253 -0.257268 0.591935" quat="0.395873 -0.16258 -0.0306398 0.903279" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0635835 0.0248927 0.001" pos="-0.130977 -0.421662 0.595276" quat="0.526836 -0.193915 -0.174405 -0.808965" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0981262 0.0382358 0.001" pos="-0.0308265 -0.581397 0.760438" quat="0.108995 0.065125 -0.123525 0.984185" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121465 0.0380663 0.001" pos="-0.0381436 -0.339745 0.768476" quat="-0.145469 -0.643449 0.207263 -0.722395" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0768348 0.0267358 0.001" pos="0.422088 -0.265143 0.604553" quat="0.756119 -0.0118789 0.370659 0.539217" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.121509 0.0414672 0.001" pos="0.233498 -0.18555 0.739516" quat="0.291274 0.507498 0.271919 0.76398" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0913762 0.0299227 0.001" pos="0.052519 -0.372865 0.679316" quat="0.930974 -0.0933277 -0.346586 -0.0667443" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.135835 -0.295305 0.3" quat="0.964845 0 0 -0.262821" material="board"/>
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
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0258353 -0.335305 0.572033" quat="0.998014 -0.0500867 0.0382073 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0206198 0.0206198 0.0277006" pos="0 0 -0.00376405" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174519 0.0174519 0.0265146" pos="0 0 0.00494998" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294646 -0.000483161 -0.000504829 0.0586456" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000483161 -0.000504829 0.0586456 -0.00193264 -0.00201932 0.0878266" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00193264 -0.00201932 0.0878266 -0.00434845 -0.00454346 0.117008" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0686585 -0.00447392 0.616871" xyaxes="-0.991726 -0.12837 0 0.0171008 -0.132112 0.991087" fovy="69.4"/>
  </worldbody>
</mujoco>
