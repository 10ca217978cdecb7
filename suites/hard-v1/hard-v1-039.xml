<mujoco model="hard-v1-039">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.327272" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.327272 -0.0456017 -0.681244 0.542506" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0456017 -0.681244 0.542506 -0.0881846 -0.742913 0.731065" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0881846 -0.742913 0.731065 -0.138319 -0.843624 0.831782" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0881846 -0.742913 0.731065 -0.0739639 -0.750172 0.889809" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0881846 -0.742913 0.731065 -0.0551282 -0.806594 0.862859" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0456017 -0.681244 0.542506 -0.137313 -0.726451 0.707968" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.137313 -0.726451 0.707968 -0.177895 -0.805712 0.800082" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.137313 -0.726451 0.707968 -0.180788 -0.728651 0.842307" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.137313 -0.726451 0.707968 -0.174198 -0.804643 0.821485" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0456017 -0.681244 0.542506 -0.137567 -0.733599 0.735036" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.137567 -0.733599 0.735036 -0.263946 -0.762047 0.827862" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.137567 -0.733599 0.735036 -0.250303 -0.820195 0.821497" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.137567 -0.733599 0.735036 -0.238372 -0.770702 0.823748" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.327272 0.0460354 -0.594716 0.505053" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0460354 -0.594716 0.505053 0.0266556 -0.665532 0.605964" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0266556 -0.665532 0.605964 0.0563539 -0.738243 0.667166" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0266556 -0.665532 0.605964 0.0412528 -0.690364 0.685284" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0460354 -0.594716 0.505053 0.0192941 -0.682872 0.615227" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0192941 -0.682872 0.615227 0.0320432 -0.702726 0.72033" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0192941 -0.682872 0.615227 0.0292976 -0.707827 0.700086" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0460354 -0.594716 0.505053 0.0965523 -0.574751 0.620015" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0965523 -0.574751 0.620015 0.100011 -0.546538 0.711505" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0965523 -0.574751 0.620015 0.122369 -0.541618 0.684495" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0965523 -0.574751 0.620015 0.116765 -0.594013 0.710257" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.327272 0.15602 -0.464839 0.557046" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.15602 -0.464839 0.557046 0.339513 -0.494604 0.657055" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.339513 -0.494604 0.657055 0.428529 -0.445015 0.749055" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.339513 -0.494604 0.657055 0.461632 -0.431981 0.736884" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.15602 -0.464839 0.557046 0.341389 -0.403922 0.637223" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.341389 -0.403922 0.637223 0.420779 -0.343589 0.65473" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.341389 -0.403922 0.637223 0.422429 -0.345284 0.656479" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.341389 -0.403922 0.637223 0.400998 -0.333333 0.670061" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.15602 -0.464839 0.557046 0.31346 -0.447642 0.616053" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.31346 -0.447642 0.616053 0.39041 -0.456183 0.695013" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.31346 -0.447642 0.616053 0.402833 -0.39316 0.685706" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.31346 -0.447642 0.616053 0.438892 -0.446124 0.621243" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.327272 0.0289919 -0.432267 0.542493" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0289919 -0.432267 0.542493 -0.00285967 -0.355137 0.653306" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.00285967 -0.355137 0.653306 -0.0273501 -0.272783 0.700404" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.00285967 -0.355137 0.653306 -0.0195873 -0.343147 0.737661" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.00285967 -0.355137 0.653306 0.00486329 -0.264196 0.716433" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0289919 -0.432267 0.542493 0.043613 -0.299734 0.641493" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.043613 -0.299734 0.641493 0.0460457 -0.251969 0.729762" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.043613 -0.299734 0.641493 0.0750854 -0.223139 0.6602" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.043613 -0.299734 0.641493 0.0823889 -0.236078 0.713072" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0289919 -0.432267 0.542493 0.0924391 -0.437437 0.69874" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.0924391 -0.437437 0.69874 0.131088 -0.375732 0.787879" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0924391 -0.437437 0.69874 0.111169 -0.460907 0.797894" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.0924391 -0.437437 0.69874 0.139291 -0.479746 0.792013" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.012" fromto="0.01 -0.5 0.327272 -0.0677816 -0.51247 0.490626" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00848528" fromto="-0.0677816 -0.51247 0.490626 -0.138057 -0.456127 0.55971" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="-0.138057 -0.456127 0.55971 -0.176891 -0.435581 0.624242" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.006" fromto="-0.138057 -0.456127 0.55971 -0.162758 -0.428224 0.618545" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00848528" fromto="-0.0677816 -0.51247 0.490626 -0.151497 -0.428418 0.570168" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.006" fromto="-0.151497 -0.428418 0.570168 -0.193172 -0.342305 0.616383" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.006" fromto="-0.151497 -0.428418 0.570168 -0.184348 -0.366334 0.655397" material="bark"/>
    <geom name="branch_56" type="capsule" size="0.003" fromto="-0.0125825 -0.348168 0.702337 -0.0443545 -0.352135 0.696601" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.100534 0.0390009 0.001" pos="-0.200107 -0.869594 0.728959" quat="0.565408 -0.000785797 0.338118 -0.752322" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.124859 0.0432948 0.001" pos="-0.0645798 -0.883469 0.857964" quat="0.910796 -0.249679 -0.0542894 -0.32429" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0572659 0.0221744 0.001" pos="0.368472 -0.496435 0.749883" quat="0.488375 -0.345204 -0.261814 -0.757481" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.115164 0.0432628 0.001" pos="0.399203 -0.40371 0.815391" quat="0.155916 -0.679516 -0.103142 -0.709443" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.111826 0.0461313 0.001" pos="0.398372 -0.342121 0.734291" quat="0.752457 0.149739 -0.16024 0.621055" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0619819 0.0272599 0.001" pos="-0.146565 -0.800009 0.8858" quat="0.226098 0.586219 0.00612216 0.777939" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0794298 0.0320848 0.001" pos="-0.156647 -0.642722 0.86276" quat="0.744086 0.223935 -0.0566271 0.626883" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0416596 0.015 0.001" pos="0.141167 -0.523548 0.757306" quat="0.745164 0.239759 -0.0456693 -0.620613" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0668565 0.0221838 0.001" pos="0.0864295 -0.622362 0.670177" quat="0.909497 -0.0191861 -0.214346 0.355673" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0521549 0.0181904 0.001" pos="0.408823 -0.341743 0.590625" quat="0.640143 -0.510545 0.240476 0.521279" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0792679 0.0250768 0.001" pos="-0.329076 -0.826368 0.770085" quat="-0.0893069 0.272417 -0.404828 -0.86829" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0916586 0.0293127 0.001" pos="0.159993 -0.632097 0.714106" quat="0.880503 -0.119913 -0.213274 -0.406016" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0514508 0.0191693 0.001" pos="-0.135632 -0.323783 0.670623" quat="0.730601 -0.576872 -0.309727 0.193673" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0644173 0.0239338 0.001" pos="0.490137 -0.490704 0.740483" quat="0.779951 -0.558998 0.18038 -0.216009" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0559616 0.0178715 0.001" pos="0.435116 -0.394535 0.645792" quat="0.881125 0.0866279 -0.168284 0.433353" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0684605 0.0275526 0.001" pos="0.0428677 -0.291333 0.731537" quat="0.871198 -0.27915 -0.269789 0.300506" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0755084 0.0245378 0.001" pos="0.0895481 -0.194934 0.580927" quat="0.752108 -0.23289 0.407358 0.462769" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.071574 0.0229988 0.001" pos="-0.271728 -0.329612 0.58559" quat="0.0741372 -0.180486 -0.0996854 0.9757" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.122823 0.0430692 0.001" pos="0.395177 -0.256048 0.676331" quat="0.632445 0.271162 0.329383 0.646522" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.120092 0.0487114 0.001" pos="0.083188 -0.284276 0.839271" quat="0.598201 -0.380937 -0.420423 -0.565939" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0599999 0.0239402 0.001" pos="0.447565 -0.470468 0.557494" quat="0.80349 0.276979 0.403714 -0.338677" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0469861 0.0187625 0.001" pos="0.0675272 -0.524764 0.697007" quat="0.203804 0.267622 0.0585022 0.939904" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0851322 0.0276023 0.001" pos="0.146314 -0.28154 0.775307" quat="0.905026 0.0115321 -0.346516 -0.246419" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.103159 0.0347073 0.001" pos="-0.271919 -0.886175 0.73321" quat="0.478543 0.287844 0.133271 -0.818768" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0992203 0.035553 0.001" pos="-0.0348825 -0.188424 0.623768" quat="0.588907 -0.346721 0.148868 0.714711" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0996527 0.038914 0.001" pos="-0.253152 -0.814975 0.935995" quat="0.392534 0.57749 -0.375028 0.609735" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0429356 0.015 0.001" pos="-0.151055 -0.317842 0.592967" quat="0.873624 -0.0505155 0.079689 0.477367" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0925858 0.0367349 0.001" pos="0.182965 -0.386687 0.813458" quat="0.85426 0.343879 -0.0167745 0.389494" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.093009 0.0406334 0.001" pos="0.474938 -0.353708 0.609625" quat="0.855958 0.13946 0.136715 0.478743" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0522916 0.0195847 0.001" pos="-0.222928 -0.823897 0.785863" quat="0.61612 -0.0693549 0.212891 -0.755158" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0829481 0.0276412 0.001" pos="-0.160935 -0.28208 0.618377" quat="0.72838 0.257484 0.36286 0.521053" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0432886 0.0193456 0.001" pos="-0.155344 -0.301701 0.634213" quat="0.838183 0.349197 -0.00797133 0.418864" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0536547 0.0205935 0.001" pos="0.438066 -0.499383 0.671011" quat="0.918083 0.0647582 0.165403 -0.354362" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.116693 0.046834 0.001" pos="0.0292988 -0.3094 0.831159" quat="0.33375 0.116664 -0.257217 0.899355" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104055 0.0381012 0.001" pos="-0.0786699 -0.864405 0.807767" quat="0.92303 -0.0837108 -0.0444741 -0.372868" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0950598 0.0338241 0.001" pos="0.139596 -0.287592 0.791728" quat="0.858529 -0.151052 -0.357199 -0.335439" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10163 0.0404697 0.001" pos="0.190934 -0.209814 0.658149" quat="0.922587 -0.381419 -0.0137222 0.0562462" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0703351 0.0293521 0.001" pos="-0.00207635 -0.749797 0.888863" quat="0.859974 0.302242 -0.133484 0.388943" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0953185 0.040408 0.001" pos="0.141446 -0.635795 0.72387" quat="0.56431 -0.571331 0.0279502 -0.595275" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0638362 0.0232216 0.001" pos="0.0729125 -0.482933 0.697088" quat="0.423773 0.122953 0.0224967 0.897102" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0640609 0.0275055 0.001" pos="0.433835 -0.348188 0.632455" quat="0.865375 -0.0319933 0.326677 0.378662" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0732003 0.0321869 0.001" pos="0.443921 -0.413571 0.645168" quat="0.919412 0.250217 0.240851 0.184563" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0726167 0.0233657 0.001" pos="0.204197 -0.412575 0.819094" quat="0.933461 -0.214151 -0.132203 -0.255564" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0989333 0.0444441 0.001" pos="0.216852 -0.59695 0.715993" quat="0.956351 -0.00584486 -0.142986 -0.254782" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114881 0.0390901 0.001" pos="-0.0884946 -0.951119 0.787654" quat="0.820323 -0.0387244 0.189927 -0.53805" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11214 0.0409628 0.001" pos="0.0714157 -0.80013 0.873317" quat="0.852517 -0.520453 -0.0484037 0.000267221" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.065337 0.0255008 0.001" pos="0.0723818 -0.511291 0.809263" quat="0.262428 -0.294917 0.0719705 -0.915956" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0984901 0.0352475 0.001" pos="0.0128596 -0.275189 0.794674" quat="0.805456 -0.00871918 -0.58431 0.098725" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0541704 0.0190535 0.001" pos="-0.0210965 -0.667379 0.740789" quat="0.248013 0.253201 0.0338611 0.934469" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0987135 0.0375346 0.001" pos="-0.247595 -0.892652 0.741634" quat="0.553014 0.284252 0.0598569 -0.780892" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0747613 0.0335182 0.001" pos="-0.131676 -0.349456 0.600636" quat="0.723219 -0.335516 -0.242152 0.552944" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0916415 0.0337725 0.001" pos="-0.160074 -0.776748 0.856899" quat="-0.0227827 -0.290322 0.10261 -0.951139" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0742215 0.0230438 0.001" pos="0.490407 -0.486551 0.671391" quat="0.929926 0.256594 0.144579 -0.220215" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0976981 0.0308072 0.001" pos="-0.0766005 -0.711206 0.724693" quat="0.153772 -0.115761 -0.522207 -0.830815" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0979333 0.0344044 0.001" pos="-0.170498 -0.887751 0.782613" quat="0.757501 -0.183039 0.126488 -0.613751" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.118818 0.0405067 0.001" pos="0.0670181 -0.180247 0.63804" quat="0.689306 -0.510183 0.00640466 0.514325" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0565452 0.0174297 0.001" pos="0.147103 -0.238817 0.690737" quat="0.94516 0.312112 0.0950109 0.0152071" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.119869 0.0487298 0.001" pos="-0.202521 -0.877 0.926614" quat="0.779953 -0.184284 -0.437581 -0.40772" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0530797 0.0192111 0.001" pos="0.478504 -0.364642 0.684046" quat="0.892695 -0.356438 -0.148374 -0.23245" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0819651 0.033085 0.001" pos="-0.228381 -0.363655 0.588415" quat="0.380022 -0.128364 0.0966345 0.910916" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0638309 0.0232842 0.001" pos="-0.14949 -0.748513 0.901531" quat="-0.0169048 0.170714 0.132963 0.976162" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102237 0.0350177 0.001" pos="0.419692 -0.429485 0.795891" quat="0.705192 -0.273139 -0.505458 -0.415465" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.114583 0.04514 0.001" pos="0.155222 -0.694043 0.712137" quat="0.985446 -0.139804 -0.0923087 0.0288053" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0872587 0.0269175 0.001" pos="0.504707 -0.51364 0.749303" quat="0.722672 -0.567722 0.0953362 -0.382553" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0491362 0.0219721 0.001" pos="0.0509985 -0.655108 0.726865" quat="0.717815 0.397542 -0.0232283 0.571106" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124977 0.0447007 0.001" pos="0.0491833 -0.85814 0.595284" quat="0.687534 0.0410356 0.335083 -0.64291" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.112086 0.0353233 0.001" pos="0.00313809 -0.896301 0.801528" quat="0.82713 0.272867 -0.0118413 -0.491181" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.123966 0.0430294 0.001" pos="0.478474 -0.299144 0.538993" quat="0.764855 -0.351372 0.36983 0.393396" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108202 0.0354295 0.001" pos="-0.232647 -0.864482 0.712323" quat="0.472016 -0.00445082 0.497047 -0.728097" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0738857 0.0253959 0.001" pos="0.0610917 -0.333766 0.769529" quat="0.971079 0.0560486 -0.22039 0.0727488" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.120013 0.043496 0.001" pos="0.0164027 -0.158427 0.747078" quat="0.529359 0.183406 -0.389526 0.731034" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.109135 0.0386985 0.001" pos="0.481804 -0.470327 0.649563" quat="0.810523 0.528121 -0.0882986 -0.237368" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0451058 0.0150525 0.001" pos="0.374946 -0.431361 0.747524" quat="0.538144 0.28594 -0.474025 0.635562" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0696809 0.027952 0.001" pos="-0.174098 -0.648704 0.86941" quat="0.535266 0.502984 0.281325 0.617538" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0597426 0.0187635 0.001" pos="0.190111 -0.405551 0.751618" quat="0.991435 0.126233 -0.00161713 -0.0334586" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.093078 0.0376009 0.001" pos="-0.156322 -0.831056 0.861694" quat="0.24436 -0.132967 -0.211117 -0.937037" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0414754 0.015 0.001" pos="-0.126519 -0.827373 0.835443" quat="0.843472 -0.4413 -0.046202 -0.302777" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0945447 0.0332485 0.001" pos="-0.161117 -0.876778 0.722302" quat="0.595551 0.391351 -0.120087 -0.691189" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0549656 0.01846 0.001" pos="0.10072 -0.726935 0.680652" quat="0.959833 -0.060792 0.0515216 -0.269018" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.114819 0.0432111 0.001" pos="0.0455005 -0.718512 0.795016" quat="0.202955 0.645761 -0.111008 0.727653" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.109166 0.0441712 0.001" pos="0.440669 -0.492404 0.611069" quat="0.958092 -0.150296 0.113174 -0.216015" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0693983 0.0293408 0.001" pos="0.435688 -0.351389 0.578049" quat="0.873978 -0.0138323 0.473745 0.107406" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104073 0.046708 0.001" pos="0.0237725 -0.215583 0.614" quat="0.618643 -0.460488 0.0185982 0.636306" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119393 0.0377215 0.001" pos="0.0154938 -0.234559 0.829623" quat="0.0826586 0.494256 -0.131609 0.855312" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0705654 0.0269764 0.001" pos="0.0896956 -0.316154 0.747259" quat="0.573409 0.0570472 0.195537 0.793544" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113827 0.036726 0.001" pos="0.225565 -0.474118 0.6472" quat="0.948055 0.0413798 0.164424 0.269156" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0433343 0.015 0.001" pos="-0.0535651 -0.697079 0.822111" quat="0.784687 0.349154 0.0717802 0.507155" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0417699 0.015 0.001" pos="-0.16689 -0.329419 0.616251" quat="0.753506 0.0850286 0.254123 0.60035" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.050833 0.017381 0.001" pos="0.481958 -0.456725 0.716642" quat="0.977656 0.0391623 0.194526 -0.0693849" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0694904 0.0252019 0.001" pos="-0.235073 -0.465533 0.61567" quat="0.164803 0.108719 -0.772722 -0.603259" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.124332 0.0472605 0.001" pos="0.530273 -0.37518 0.734895" quat="0.944271 0.0357334 -0.308758 -0.108375" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.076356 0.024161 0.001" pos="0.00304201 -0.80024 0.637164" quat="0.486223 0.04875 0.121514 -0.86397" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0421399 0.015 0.001" pos="-0.183365 -0.400958 0.696948" quat="0.66307 -0.208221 -0.480492 -0.534893" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0772422 0.0242598 0.001" pos="-0.187617 -0.756925 0.810544" quat="0.143206 0.222939 0.0239444 0.963959" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0719471 0.0254851 0.001" pos="0.450323 -0.448904 0.729933" quat="0.88702 0.00794304 -0.301954 -0.349222" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0771664 0.0258556 0.001" pos="-0.0790006 -0.839231 0.881909" quat="0.63092 -0.295661 0.168234 -0.697296" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0864101 0.0316236 0.001" pos="0.0689995 -0.355992 0.785321" quat="0.963704 -0.0897219 -0.235673 -0.087655" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105061 0.0402281 0.001" pos="-0.289887 -0.722883 0.800804" quat="0.00678197 -0.0429922 -0.360183 0.931866" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.124505 0.0391276 0.001" pos="0.53395 -0.350553 0.631472" quat="0.973957 -0.167088 0.148504 -0.037894" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0427848 0.015 0.001" pos="-0.0099792 -0.748422 0.700839" quat="0.396945 -0.095369 0.063177 -0.910686" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0839016 0.0315447 0.001" pos="-0.220995 -0.720558 0.891164" quat="0.461354 0.544586 -0.253758 0.652828" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0702494 0.0255819 0.001" pos="-0.238849 -0.460286 0.615513" quat="0.150858 -0.0720086 0.174184 -0.970421" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0631758 0.0271262 0.001" pos="0.344352 -0.345871 0.649264" quat="0.615176 0.257197 0.266242 0.696077" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0822209 0.0346079 0.001" pos="0.0317267 -0.781642 0.832478" quat="0.935835 -0.348201 -0.0526846 0.0138889" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.121281 0.0475054 0.001" pos="0.398066 -0.288928 0.546282" quat="0.715967 -0.270033 0.289823 0.57487" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0903192 0.0306451 0.001" pos="-0.113161 -0.892998 0.861768" quat="0.457354 0.143539 -0.29426 -0.826822" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.12472 0.0452797 0.001" pos="0.215111 -0.221181 0.678924" quat="0.887982 -0.442093 0.0647017 0.108882" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.11631 0.05 0.001" pos="0.14402 -0.764731 0.687973" quat="0.95819 0.157511 -0.0444413 -0.234708" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0745694 0.0240179 0.001" pos="0.206269 -0.592268 0.713204" quat="0.976661 0.213932 -0.0139862 0.013036" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0646651 0.0237499 0.001" pos="0.380507 -0.400203 0.748534" quat="0.643623 0.205765 -0.343228 0.652384" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.089196 0.0395513 0.001" pos="-0.128088 -0.86863 0.716301" quat="0.630348 0.0601179 0.340702 -0.69496" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0407538 0.015 0.001" pos="0.0968468 -0.277657 0.711275" quat="0.973657 0.130597 -0.185783 -0.0204968" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.106233 0.0466269 0.001" pos="0.495287 -0.335423 0.560084" quat="0.890929 0.0820511 0.446645 0.00451322" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.108763 0.0486556 0.001" pos="0.0350507 -0.69679 0.906738" quat="0.933972 -0.264764 -0.150071 0.187281" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.107781 0.0349552 0.001" pos="0.171719 -0.740765 0.643928" quat="0.930313 0.357421 0.0190693 -0.0800283" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0981181 0.0317992 0.001" pos="0.373704 -0.263577 0.754825" quat="0.52194 0.327008 -0.249712 0.747187" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0994679 0.03957 0.001" pos="-0.0885644 -0.922744 0.775399" quat="0.812491 0.0720047 0.124462 -0.564963" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0702835 0.0215162 0.001" pos="-0.0575508 -0.736697 0.903193" quat="0.709524 0.108369 -0.412665 0.560838" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0816836 0.033787 0.001" pos="0.354111 -0.411531 0.765082" quat="0.380971 0.483223 -0.14781 0.77428" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.103266 0.0447368 0.001" pos="-0.237435 -0.793191 0.934034" quat="0.717695 0.251101 -0.648678 0.0328458" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0431391 0.016981 0.001" pos="0.0816937 -0.692986 0.614973" quat="0.95122 -0.224809 0.068455 -0.199888" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.098674 0.042603 0.001" pos="0.0643637 -0.259755 0.741097" quat="0.914023 -0.136886 -0.328556 0.194617" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0670121 0.0263359 0.001" pos="0.459259 -0.461363 0.652672" quat="0.962763 -0.101694 0.250351 -0.00837847" material="leaf"/>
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
    <body name="avocado" pos="-0.00719757 -0.330327 0.595517" quat="0.991043 0.0289345 -0.130367 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211769 0.0211769 0.0283648" pos="0 0 -0.00715496" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0156986 0.0156986 0.0261105" pos="0 0 0.00940927" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0335197 -0.00106772 -0.00174379 0.0584566" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00106772 -0.00174379 0.0584566 -0.00427087 -0.00697515 0.0833934" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00427087 -0.00697515 0.0833934 -0.00960946 -0.0156941 0.10833" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.031365 0.00414912 0.585446" xyaxes="-0.9974 -0.0720667 0 -0.00216347 0.0299423 0.999549" fovy="69.4"/>
  </worldbody>
</mujoco>
