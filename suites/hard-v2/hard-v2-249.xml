<mujoco model="hard-v2-249">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.293763" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.293763 0.0583262 -0.515282 0.460889" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0583262 -0.515282 0.460889 0.0571359 -0.439739 0.542182" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0571359 -0.439739 0.542182 0.0781589 -0.384397 0.57905" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0571359 -0.439739 0.542182 0.102072 -0.400114 0.601794" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0583262 -0.515282 0.460889 0.143201 -0.487079 0.526436" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.143201 -0.487079 0.526436 0.197109 -0.442316 0.540213" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.143201 -0.487079 0.526436 0.215943 -0.442272 0.542049" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.143201 -0.487079 0.526436 0.196241 -0.429856 0.556839" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0583262 -0.515282 0.460889 0.117287 -0.455121 0.523311" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.117287 -0.455121 0.523311 0.12468 -0.406329 0.581561" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.117287 -0.455121 0.523311 0.146751 -0.442383 0.587175" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.293763 -0.00335055 -0.480366 0.491945" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.00335055 -0.480366 0.491945 -0.0536273 -0.499332 0.607983" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0536273 -0.499332 0.607983 -0.0538138 -0.524726 0.703983" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0536273 -0.499332 0.607983 -0.052881 -0.497485 0.70201" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0536273 -0.499332 0.607983 -0.122223 -0.473106 0.678923" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.00335055 -0.480366 0.491945 -0.0416135 -0.40531 0.585459" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0416135 -0.40531 0.585459 -0.104243 -0.362413 0.625728" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0416135 -0.40531 0.585459 -0.0646885 -0.381505 0.664589" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.293763 -0.101449 -0.512666 0.554345" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.101449 -0.512666 0.554345 -0.281076 -0.504045 0.66772" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.281076 -0.504045 0.66772 -0.347254 -0.526739 0.808042" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.281076 -0.504045 0.66772 -0.36455 -0.430648 0.753085" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.281076 -0.504045 0.66772 -0.399094 -0.474808 0.70748" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.101449 -0.512666 0.554345 -0.102157 -0.522074 0.767182" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.102157 -0.522074 0.767182 -0.102391 -0.581283 0.896728" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.102157 -0.522074 0.767182 -0.154311 -0.46512 0.882968" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.102157 -0.522074 0.767182 -0.112268 -0.575966 0.893384" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.101449 -0.512666 0.554345 -0.20647 -0.428787 0.662974" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.20647 -0.428787 0.662974 -0.258239 -0.41296 0.771969" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.20647 -0.428787 0.662974 -0.229921 -0.38087 0.744715" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.20647 -0.428787 0.662974 -0.228666 -0.382496 0.748781" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.293763 -0.0291044 -0.591698 0.451422" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0291044 -0.591698 0.451422 -0.0424925 -0.670431 0.532042" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0424925 -0.670431 0.532042 -0.0487167 -0.685021 0.600465" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0424925 -0.670431 0.532042 -0.08526 -0.740249 0.560369" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0424925 -0.670431 0.532042 -0.0523709 -0.683625 0.618288" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0291044 -0.591698 0.451422 -0.0253602 -0.573218 0.564499" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0253602 -0.573218 0.564499 0.00651506 -0.559581 0.630821" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0253602 -0.573218 0.564499 -0.0689327 -0.576242 0.642785" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="-0.0291044 -0.591698 0.451422 -0.099321 -0.68353 0.506882" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.099321 -0.68353 0.506882 -0.157361 -0.762964 0.505012" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.099321 -0.68353 0.506882 -0.152133 -0.701283 0.575052" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.099321 -0.68353 0.506882 -0.173874 -0.721122 0.509509" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.293763 0.0631908 -0.587981 0.480256" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0631908 -0.587981 0.480256 0.172895 -0.633591 0.548798" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.172895 -0.633591 0.548798 0.249804 -0.619661 0.582193" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.172895 -0.633591 0.548798 0.259335 -0.623705 0.56993" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.172895 -0.633591 0.548798 0.232257 -0.613859 0.61022" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00848528" fromto="0.0631908 -0.587981 0.480256 0.0665706 -0.653875 0.635569" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="0.0665706 -0.653875 0.635569 0.040236 -0.715137 0.719391" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="0.0665706 -0.653875 0.635569 0.112454 -0.653454 0.738333" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="-0.0528842 -0.497492 0.701608 -0.0114122 -0.388721 0.699142" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0430516 0.015 0.001" pos="-0.00580895 -0.655897 0.626555" quat="0.853746 0.375077 -0.112426 0.343212" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.116197 0.037872 0.001" pos="0.298958 -0.476233 0.629323" quat="0.905704 -0.173157 -0.339931 -0.184834" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0406073 0.0166411 0.001" pos="0.0567725 -0.645434 0.741754" quat="0.189052 0.313872 -0.297352 0.881661" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0927841 0.0319308 0.001" pos="0.316661 -0.572519 0.557452" quat="0.944209 -0.00323116 0.25855 0.203986" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.105982 0.0361869 0.001" pos="-0.439718 -0.38622 0.640707" quat="0.544946 0.0600633 0.555786 0.624923" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124601 0.0494971 0.001" pos="0.193864 -0.493695 0.616009" quat="0.940077 0.0916581 -0.170941 -0.280418" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0523046 0.0176391 0.001" pos="-0.176261 -0.345481 0.741386" quat="0.870401 -0.314734 -0.198509 0.322394" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116774 0.0484853 0.001" pos="-0.0314077 -0.280197 0.666957" quat="0.793277 -0.00769032 -0.32138 0.517076" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0470208 0.0172364 0.001" pos="-0.130512 -0.499761 0.604093" quat="0.00433828 0.223698 -0.287759 -0.931201" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0887582 0.0322569 0.001" pos="0.109105 -0.779941 0.688807" quat="0.888007 -0.0567453 0.0512263 -0.45343" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0403087 0.0161175 0.001" pos="-0.0424009 -0.569673 0.668379" quat="0.765916 0.126243 -0.0920719 -0.623665" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0608744 0.02732 0.001" pos="-0.348685 -0.431056 0.653088" quat="0.218903 -0.43947 -0.316965 0.811468" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0532873 0.0194086 0.001" pos="0.282413 -0.660107 0.607271" quat="0.890059 -0.273923 0.129124 -0.340718" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0501231 0.0175562 0.001" pos="-0.237206 -0.460403 0.811166" quat="0.802791 -0.126819 -0.298246 -0.500493" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0772601 0.0234727 0.001" pos="0.0550053 -0.440392 0.618016" quat="-0.0303182 -0.373885 0.243093 -0.894537" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0469267 0.015 0.001" pos="-0.206424 -0.437178 0.864574" quat="0.280425 -0.0244316 0.456066 0.844256" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0640624 0.0252688 0.001" pos="0.18995 -0.384158 0.588486" quat="0.470303 0.51035 0.108582 0.711736" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0584899 0.0211787 0.001" pos="0.295695 -0.655835 0.541058" quat="0.922678 -0.0286322 0.292282 -0.249832" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0995429 0.0378636 0.001" pos="0.286037 -0.708391 0.646156" quat="0.813545 -0.270005 -0.0220476 -0.514545" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0608282 0.0184821 0.001" pos="0.255675 -0.563186 0.54029" quat="0.792845 0.295624 0.387723 0.365614" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0939405 0.0354751 0.001" pos="-0.256798 -0.708257 0.578979" quat="0.147101 0.31268 -0.238182 0.907668" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0574093 0.023808 0.001" pos="-0.0187117 -0.436375 0.688797" quat="0.690752 0.5103 0.191451 0.475186" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0832469 0.0307035 0.001" pos="-0.189002 -0.417573 0.632998" quat="0.334473 -0.219719 0.100387 0.910919" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0712553 0.0224402 0.001" pos="0.168772 -0.44894 0.626435" quat="0.753352 0.564892 -0.301688 -0.149474" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106473 0.0395096 0.001" pos="0.272224 -0.506973 0.617464" quat="0.756967 -0.173156 -0.321841 0.541697" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0476022 0.017396 0.001" pos="0.146471 -0.403649 0.56199" quat="0.556503 0.0338519 -0.240187 0.79465" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0591457 0.0244791 0.001" pos="-0.346221 -0.426793 0.824826" quat="0.63681 0.466983 -0.474566 0.388827" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0691312 0.0236788 0.001" pos="0.192867 -0.510324 0.60549" quat="0.875448 -0.0875121 -0.0774527 -0.46897" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0870124 0.0369728 0.001" pos="-0.357195 -0.400386 0.750612" quat="0.0486163 -0.112323 -0.122396 0.984906" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0458021 0.0154874 0.001" pos="-0.0999287 -0.635449 0.873328" quat="0.531186 0.487762 -0.365359 -0.588594" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105703 0.039601 0.001" pos="-0.316369 -0.326633 0.745317" quat="0.803926 -0.0143808 -0.0381144 0.593333" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.091826 0.032845 0.001" pos="0.16922 -0.361885 0.539395" quat="0.690383 0.0587875 0.0175818 0.720837" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0837776 0.0350975 0.001" pos="0.189912 -0.447602 0.635632" quat="0.880096 -0.251141 -0.301315 -0.267522" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0557088 0.0201713 0.001" pos="-0.108633 -0.537878 0.687227" quat="0.310212 -0.106758 -0.0979372 -0.939563" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.12153 0.0399992 0.001" pos="-0.109558 -0.357383 0.804382" quat="0.962586 -0.0418386 -0.247599 0.101847" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103589 0.0398422 0.001" pos="-0.0981738 -0.603154 0.704539" quat="0.535539 -0.152309 -0.011001 -0.83059" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0919876 0.0313478 0.001" pos="0.0648387 -0.493967 0.573882" quat="0.858702 -0.338322 -0.0332506 0.383488" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0694825 0.0290507 0.001" pos="0.264539 -0.592367 0.497599" quat="0.869858 0.0343852 0.437247 0.225787" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0471411 0.015 0.001" pos="0.132219 -0.376541 0.555516" quat="0.903178 -0.151694 0.213937 0.339836" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.115087 0.0424951 0.001" pos="-0.429928 -0.429949 0.809094" quat="0.321866 0.240789 0.44854 0.79827" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.1138 0.0455908 0.001" pos="0.0443795 -0.357115 0.727271" quat="0.953477 0.108855 -0.249071 0.130369" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0731004 0.0254108 0.001" pos="-0.326986 -0.609085 0.831916" quat="0.736808 0.268595 -0.366419 -0.500708" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0888582 0.0357761 0.001" pos="0.183083 -0.393033 0.613565" quat="0.502584 0.532526 -0.0346911 0.680163" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0949049 0.0352318 0.001" pos="0.0209719 -0.601917 0.698238" quat="0.904785 -0.14659 0.0338414 -0.39841" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.105937 0.0374687 0.001" pos="-0.155573 -0.285674 0.750708" quat="0.894181 -0.0884374 -0.0705486 0.433177" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0914845 0.0398031 0.001" pos="-0.0173708 -0.618603 0.905087" quat="0.893596 -0.379998 0.00263979 -0.238917" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.096684 0.0425032 0.001" pos="-0.155549 -0.570674 0.697586" quat="0.505284 -0.0782099 -0.219678 -0.830851" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11752 0.0393317 0.001" pos="0.134512 -0.780646 0.768281" quat="0.763648 0.00822943 -0.154723 -0.626765" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0664248 0.0232566 0.001" pos="-0.061188 -0.765475 0.601734" quat="0.478905 -0.440532 0.505191 -0.56689" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.10661 0.0328142 0.001" pos="-0.2597 -0.715843 0.592802" quat="0.0939202 0.357201 -0.193357 0.908955" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0612734 0.0242452 0.001" pos="0.117051 -0.72657 0.759559" quat="0.663422 -0.300017 0.0971161 -0.678549" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0686032 0.027128 0.001" pos="0.0033356 -0.348596 0.700355" quat="0.945461 0.113707 -0.198338 0.232024" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.108451 0.046522 0.001" pos="-0.166053 -0.641153 0.609933" quat="0.291292 0.0455986 0.188548 -0.93676" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0851764 0.0265066 0.001" pos="0.271856 -0.710452 0.57232" quat="0.880112 0.0839374 -0.117562 -0.452257" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108428 0.0348134 0.001" pos="-0.0661666 -0.370503 0.657091" quat="0.705752 0.204547 0.0471753 0.676646" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.111462 0.0473733 0.001" pos="0.263935 -0.602069 0.672053" quat="0.804775 -0.221107 -0.550513 -0.0196055" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0614074 0.0205664 0.001" pos="0.102183 -0.726814 0.726898" quat="0.711873 -0.147958 -0.0542464 -0.6844" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.120751 0.0368101 0.001" pos="0.158502 -0.297851 0.535678" quat="0.821027 -0.213515 0.145067 0.509197" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.103847 0.0429936 0.001" pos="-0.00789644 -0.792134 0.633158" quat="0.807554 -0.183449 0.0354351 -0.559417" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0970943 0.0410675 0.001" pos="-0.0744804 -0.67732 0.853827" quat="0.757743 0.223901 -0.0668849 -0.609279" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0695586 0.0273315 0.001" pos="0.214952 -0.401182 0.484744" quat="0.758331 -0.349709 0.277572 0.474965" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0782929 0.0259035 0.001" pos="-0.0589721 -0.815737 0.513881" quat="0.543161 0.582988 -0.170716 -0.579618" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.119598 0.0422953 0.001" pos="0.181445 -0.369233 0.676098" quat="0.375999 0.551056 -0.0954423 0.738819" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0522219 0.0159711 0.001" pos="0.215238 -0.379098 0.565015" quat="0.690158 -0.135783 -0.367244 0.608586" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0434779 0.015 0.001" pos="-0.0026913 -0.470862 0.705498" quat="0.94661 -0.183631 -0.160091 0.211138" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0704542 0.0304814 0.001" pos="-0.102713 -0.492965 0.898728" quat="0.50565 0.491777 0.0172813 0.708643" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0431793 0.0162017 0.001" pos="-0.0630273 -0.779345 0.528931" quat="0.77695 0.195149 0.160882 -0.576526" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0511203 0.0207495 0.001" pos="0.014534 -0.682757 0.609239" quat="0.924674 -0.33678 -0.164738 -0.0664721" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0773219 0.0254121 0.001" pos="-0.29825 -0.438552 0.741761" quat="0.170352 -0.202598 0.151302 -0.952388" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.113578 0.0352655 0.001" pos="-0.0519015 -0.629143 0.707012" quat="0.148824 0.210457 0.0758336 0.963228" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108384 0.0418139 0.001" pos="-0.343181 -0.413639 0.843482" quat="0.689973 -0.0318842 -0.358331 0.628108" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.12308 0.05 0.001" pos="0.194232 -0.489921 0.61503" quat="0.679784 0.0584481 -0.120727 0.721043" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.04597 0.0193577 0.001" pos="-0.418055 -0.423532 0.724731" quat="-0.00321132 -0.247406 -0.248043 0.936619" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.109298 0.0375193 0.001" pos="-0.0855393 -0.644894 0.702242" quat="0.601111 0.105105 -0.125128 -0.78228" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102735 0.0410868 0.001" pos="-0.239851 -0.730239 0.50843" quat="0.190306 0.175404 0.206709 -0.943551" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0605083 0.0265705 0.001" pos="0.294515 -0.633728 0.507157" quat="0.877023 0.152756 0.432413 -0.14323" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0651289 0.022378 0.001" pos="-0.129361 -0.679341 0.60782" quat="0.0332054 0.058169 -0.407153 0.910901" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.1161 0.0385623 0.001" pos="0.235589 -0.359409 0.543908" quat="0.946562 -0.190932 0.020845 0.259095" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0571541 0.020674 0.001" pos="-0.160278 -0.540282 0.897048" quat="0.108224 0.294491 0.258206 0.913725" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0503357 0.0222851 0.001" pos="0.130311 -0.408578 0.552569" quat="0.971109 0.226555 0.0497219 0.0561014" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.123823 0.05 0.001" pos="0.100765 -0.27054 0.55993" quat="0.638922 0.326547 0.461848 0.521384" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.063845 0.0212469 0.001" pos="-0.353306 -0.466006 0.813141" quat="0.272821 -0.632768 -0.0897557 -0.719109" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0759653 0.0270356 0.001" pos="-0.138779 -0.477555 0.720653" quat="0.150957 0.0723047 -0.379296 0.91001" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0884015 0.0285248 0.001" pos="0.197482 -0.353142 0.574749" quat="0.862281 -0.0421804 0.0450992 0.502652" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0930854 0.0386269 0.001" pos="-0.155693 -0.482814 0.911641" quat="0.483834 0.219842 -0.235434 0.813723" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0576172 0.0257395 0.001" pos="-0.413111 -0.404817 0.713788" quat="0.620602 -0.0679315 -0.161107 0.764384" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11668 0.0475343 0.001" pos="0.0757981 -0.309802 0.515127" quat="0.491993 -0.288223 -0.134063 0.810492" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0712973 0.0215064 0.001" pos="-0.106661 -0.783134 0.491221" quat="0.553613 0.221983 0.426927 -0.679683" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0481956 0.0159945 0.001" pos="-0.147247 -0.625695 0.893678" quat="0.247853 0.289266 -0.659242 -0.648301" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0809152 0.0352577 0.001" pos="-0.325 -0.475967 0.757487" quat="0.317611 0.110153 -0.326941 -0.883232" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0586237 0.0206366 0.001" pos="-0.414803 -0.471637 0.787942" quat="0.358449 -0.173881 -0.229669 -0.887993" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0724533 0.021786 0.001" pos="-0.0117368 -0.617812 0.64246" quat="0.835285 0.117156 -0.218624 0.49069" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.106246 0.0386415 0.001" pos="-0.284241 -0.282542 0.702044" quat="0.520927 -0.000863307 0.30553 0.797048" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.111398 0.0437015 0.001" pos="-0.146391 -0.348766 0.763223" quat="0.876375 0.174347 -0.229775 0.385711" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.119228 0.0447326 0.001" pos="-0.109898 -0.377475 0.770672" quat="0.705542 0.120696 0.22431 0.661308" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0662474 0.0234304 0.001" pos="-0.228623 -0.694078 0.455914" quat="0.160886 -0.370393 -0.0526032 0.913323" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0720557 0.0229977 0.001" pos="0.300756 -0.580869 0.523221" quat="0.871718 0.180969 0.423363 0.167694" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0594986 0.0202373 0.001" pos="0.0990343 -0.352626 0.541439" quat="0.4698 -0.345495 -0.208809 0.785061" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0834558 0.0272999 0.001" pos="0.165548 -0.363361 0.501677" quat="0.664289 0.0250459 0.361975 0.653503" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0606805 0.0269169 0.001" pos="-0.0763949 -0.651351 0.884802" quat="0.720219 0.391197 -0.1851 -0.542207" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.100989 0.0380256 0.001" pos="-0.116908 -0.287183 0.630716" quat="0.501038 -0.0472321 0.0621916 0.861894" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100505 0.0349037 0.001" pos="-0.258733 -0.301462 0.765643" quat="0.639336 0.221304 0.159517 0.718908" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.100197 0.0325344 0.001" pos="0.00735647 -0.608809 0.918368" quat="0.938106 0.310327 -0.12822 -0.0849376" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0544317 0.023055 0.001" pos="0.110477 -0.586685 0.729293" quat="0.741773 0.129223 -0.0429006 0.656683" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.116206 0.0370276 0.001" pos="0.170142 -0.309708 0.511968" quat="0.608998 -0.178133 0.0532966 0.771071" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0512999 0.0202081 0.001" pos="-0.05882 -0.626649 0.630237" quat="0.592041 0.270729 -0.0324498 0.75838" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0835218 0.030603 0.001" pos="0.275112 -0.443627 0.464376" quat="0.867372 -0.240822 0.419843 0.11577" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.086461 0.0267109 0.001" pos="-0.147644 -0.365861 0.539365" quat="0.15593 -0.327719 0.165455 0.917012" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0506388 0.0226603 0.001" pos="0.221746 -0.638023 0.626413" quat="0.782979 -0.0496507 -0.603872 -0.140771" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.107595 0.0436668 0.001" pos="-0.124898 -0.327632 0.753388" quat="0.946367 0.0325094 -0.118027 0.299001" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0773467 0.0292297 0.001" pos="0.200127 -0.420034 0.615131" quat="0.735265 0.29477 -0.408555 0.453409" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0680043 0.0207037 0.001" pos="-0.0718334 -0.734215 0.626771" quat="0.481719 -0.484263 -0.33519 -0.64891" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0971228 0.03119 0.001" pos="-0.14297 -0.337566 0.529716" quat="0.212523 -0.390907 -0.023329 0.895255" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0401249 0.015 0.001" pos="-0.0647171 -0.339627 0.620324" quat="0.628159 -0.0369067 0.0269014 0.776743" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0549784 0.0232361 0.001" pos="-0.00762005 -0.547847 0.719675" quat="0.885263 -0.199253 -0.0486183 -0.417426" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0992229 0.0423651 0.001" pos="0.050063 -0.583503 0.803611" quat="0.389137 0.274707 -0.119347 0.871129" material="leaf"/>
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
    <body name="avocado" pos="-0.0199549 -0.373799 0.57933" quat="0.999968 -0.00454697 0.0065689 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184544 0.0184544 0.0212447" pos="0 0 -0.00472252" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141442 0.0141442 0.0197568" pos="0 0 0.00621043" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239672 0.000774322 -0.00177905 0.0559026" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000774322 -0.00177905 0.0559026 0.00309729 -0.00711618 0.0878379" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00309729 -0.00711618 0.0878379 0.00696889 -0.0160114 0.119773" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0626281 0.0208984 0.54544" xyaxes="-0.999383 -0.0351254 0 -0.00225048 0.0640303 0.997945" fovy="69.4"/>
  </worldbody>
</mujoco>
