<mujoco model="hard-v1-171">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.317353" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.317353 -0.149017 -0.549194 0.561237" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.149017 -0.549194 0.561237 -0.277292 -0.611774 0.676619" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.277292 -0.611774 0.676619 -0.333674 -0.651474 0.805055" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.277292 -0.611774 0.676619 -0.320761 -0.695051 0.775527" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.277292 -0.611774 0.676619 -0.375594 -0.606993 0.738316" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.149017 -0.549194 0.561237 -0.21157 -0.531503 0.726445" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.21157 -0.531503 0.726445 -0.288314 -0.472732 0.818701" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.21157 -0.531503 0.726445 -0.245897 -0.47807 0.846466" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.21157 -0.531503 0.726445 -0.25252 -0.578235 0.851554" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.317353 -0.00226116 -0.584218 0.473037" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.00226116 -0.584218 0.473037 -0.0011087 -0.567599 0.597473" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0011087 -0.567599 0.597473 0.0023628 -0.525536 0.67491" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.0011087 -0.567599 0.597473 0.000250424 -0.585346 0.677477" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.00226116 -0.584218 0.473037 0.0576951 -0.667563 0.560343" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0576951 -0.667563 0.560343 0.0581903 -0.744534 0.62789" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0576951 -0.667563 0.560343 0.0650829 -0.722057 0.638302" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.317353 0.128631 -0.552271 0.540166" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.128631 -0.552271 0.540166 0.188561 -0.638566 0.685373" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.188561 -0.638566 0.685373 0.174169 -0.707308 0.79216" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.188561 -0.638566 0.685373 0.207617 -0.726384 0.77829" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.188561 -0.638566 0.685373 0.258138 -0.713118 0.758354" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.128631 -0.552271 0.540166 0.229841 -0.496012 0.650557" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.229841 -0.496012 0.650557 0.330366 -0.501436 0.728641" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.229841 -0.496012 0.650557 0.314038 -0.513457 0.727802" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.317353 0.00945482 -0.458449 0.464868" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.00945482 -0.458449 0.464868 -0.0447269 -0.412917 0.557091" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0447269 -0.412917 0.557091 -0.0651589 -0.389981 0.634686" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0447269 -0.412917 0.557091 -0.0456485 -0.354852 0.616135" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0447269 -0.412917 0.557091 -0.0855692 -0.346609 0.604428" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.00945482 -0.458449 0.464868 0.0430387 -0.425425 0.558918" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0430387 -0.425425 0.558918 0.0858369 -0.394034 0.607889" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0430387 -0.425425 0.558918 0.0446187 -0.380459 0.606556" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.00945482 -0.458449 0.464868 0.0581137 -0.399778 0.552102" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0581137 -0.399778 0.552102 0.0774577 -0.342224 0.586346" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0581137 -0.399778 0.552102 0.0578847 -0.334501 0.61607" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0581137 -0.399778 0.552102 0.107178 -0.378816 0.619763" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.0023628 -0.525536 0.67491 0.00260661 -0.365512 0.657855" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0840927 0.0340073 0.001" pos="-0.160944 -0.587375 0.873052" quat="0.948599 -0.104645 -0.26413 -0.139448" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0565981 0.0254373 0.001" pos="-0.132692 -0.412186 0.643198" quat="0.137585 -0.0972382 0.243115 -0.955254" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.060493 0.0235418 0.001" pos="-0.372938 -0.641854 0.739648" quat="0.094222 0.0704851 -0.137069 0.983548" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0455126 0.0194084 0.001" pos="-0.336014 -0.64693 0.799779" quat="0.358019 0.405571 -0.136295 0.829915" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0439385 0.0172444 0.001" pos="0.0628352 -0.333947 0.642839" quat="0.304584 0.532146 -0.288885 0.735252" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.102541 0.0436633 0.001" pos="0.0680276 -0.591396 0.743851" quat="0.740216 -0.482086 -0.133709 -0.449217" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0753837 0.0326817 0.001" pos="-0.40493 -0.702477 0.78291" quat="0.189097 0.264675 -0.486831 -0.81067" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0898165 0.0375457 0.001" pos="-0.381083 -0.567129 0.845064" quat="0.517099 -0.0757213 -0.475854 0.707416" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0759733 0.0230012 0.001" pos="0.0773816 -0.553267 0.718261" quat="0.942064 0.157569 -0.272357 -0.116229" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0493116 0.0154487 0.001" pos="-0.392725 -0.626028 0.806246" quat="0.161742 -0.121397 -0.62385 0.754926" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0811431 0.0325472 0.001" pos="0.154963 -0.710269 0.613434" quat="0.811004 -0.573816 -0.0151126 -0.113044" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0685092 0.0296151 0.001" pos="-0.372735 -0.670705 0.680043" quat="0.426849 0.0930895 0.14404 -0.887911" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.103382 0.0451356 0.001" pos="0.273369 -0.766853 0.794376" quat="0.731111 0.615804 -0.225035 -0.188738" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0890199 0.0320106 0.001" pos="0.35802 -0.605447 0.707223" quat="0.836835 -0.105434 0.181891 -0.505477" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0739747 0.0293316 0.001" pos="0.277416 -0.771003 0.698403" quat="0.783924 0.211415 0.215328 -0.542587" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0460252 0.015 0.001" pos="0.344506 -0.548271 0.691906" quat="0.902335 0.139223 0.184441 -0.363854" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.110235 0.0460265 0.001" pos="0.330611 -0.397005 0.783249" quat="0.730682 0.192858 -0.209107 0.620632" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106122 0.046566 0.001" pos="-0.153505 -0.493248 0.923303" quat="0.813681 -0.46832 -0.259527 -0.226376" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.112186 0.0363827 0.001" pos="0.139781 -0.400271 0.688579" quat="0.934598 0.0251921 -0.347014 -0.0739836" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0942873 0.0386061 0.001" pos="0.149691 -0.80209 0.733709" quat="0.448168 0.219091 -0.115738 -0.858923" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0933706 0.0299671 0.001" pos="0.151629 -0.284312 0.606029" quat="0.943641 -0.204932 -0.0254799 0.258639" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.042176 0.0189519 0.001" pos="0.274937 -0.756158 0.725349" quat="0.773695 0.234472 0.195781 -0.555058" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.111583 0.0409255 0.001" pos="0.176617 -0.308082 0.642428" quat="0.971597 0.157878 -0.102682 0.143284" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0923661 0.0354662 0.001" pos="-0.0537935 -0.435388 0.659183" quat="0.479751 0.0912222 0.307919 0.816519" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0482412 0.0213066 0.001" pos="-0.35908 -0.599682 0.830351" quat="0.39585 0.373912 0.239067 0.803952" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.122676 0.0398683 0.001" pos="-0.1379 -0.575789 0.920193" quat="0.945966 0.0682798 -0.316766 0.0120383" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105892 0.0391503 0.001" pos="0.125116 -0.638707 0.878099" quat="0.256254 0.480409 0.14316 0.826466" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.064962 0.0251769 0.001" pos="-0.372365 -0.673606 0.693438" quat="0.464394 0.0236689 0.148987 -0.872686" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0919979 0.0301422 0.001" pos="0.117086 -0.308692 0.556162" quat="0.758047 -0.314949 0.0402143 0.569697" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105863 0.0419633 0.001" pos="0.0662666 -0.66516 0.788221" quat="0.034752 0.169632 0.163397 0.971246" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.053054 0.0188875 0.001" pos="-0.294667 -0.517553 0.872809" quat="0.312565 -0.209731 0.00241957 -0.92645" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.043387 0.0172726 0.001" pos="-0.266063 -0.709067 0.756758" quat="0.914044 -0.137119 -0.0515155 -0.378243" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0946093 0.0340852 0.001" pos="-0.360394 -0.559155 0.855229" quat="0.0883809 -0.010382 -0.301207 0.949397" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0446027 0.0161464 0.001" pos="0.0278733 -0.767783 0.629522" quat="0.403803 0.15747 -0.163211 -0.886289" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0447129 0.0182147 0.001" pos="0.0132742 -0.744894 0.629999" quat="0.272194 -0.0423726 0.0289794 -0.960872" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0836896 0.0369724 0.001" pos="0.14704 -0.295896 0.589372" quat="0.836989 -0.153573 0.0515102 0.522696" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0890906 0.0388876 0.001" pos="0.0518106 -0.325424 0.637828" quat="0.957968 -0.224594 -0.135896 0.115701" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106196 0.0325948 0.001" pos="0.0535625 -0.843371 0.559988" quat="0.677716 0.147306 0.248162 -0.676327" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.069284 0.0253832 0.001" pos="-0.0193272 -0.343151 0.639329" quat="0.861359 0.147429 -0.358072 0.328802" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0569326 0.0250332 0.001" pos="-0.267956 -0.676076 0.808345" quat="0.895473 -0.230021 -0.202067 -0.323091" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0680254 0.0251577 0.001" pos="0.215952 -0.760322 0.74666" quat="0.737811 -0.427727 0.351027 -0.386606" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0475219 0.0160491 0.001" pos="-0.340249 -0.600187 0.840204" quat="0.660278 0.106982 -0.316756 0.672498" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0758877 0.0257982 0.001" pos="-0.017146 -0.745038 0.620128" quat="0.242715 -0.0590884 0.00564379 -0.96828" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0884483 0.0348322 0.001" pos="0.118861 -0.322388 0.571906" quat="0.912035 -0.169073 0.0639984 0.368117" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.080181 0.0302905 0.001" pos="0.34327 -0.675339 0.772908" quat="0.888864 -0.405508 -0.159317 0.141784" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0439113 0.0151893 0.001" pos="-0.318223 -0.672004 0.829683" quat="0.627657 0.357191 -0.419203 0.550209" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100174 0.0404008 0.001" pos="-0.420678 -0.70525 0.718448" quat="0.446299 -0.196139 0.432818 -0.758298" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0523267 0.0187017 0.001" pos="-0.414732 -0.596305 0.688184" quat="0.0086216 -0.351829 -0.215104 0.910973" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109913 0.0457307 0.001" pos="-0.22776 -0.771177 0.793091" quat="0.915972 0.134205 -0.164523 -0.340466" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0538667 0.020896 0.001" pos="0.0379859 -0.642863 0.680706" quat="0.860298 -0.184019 0.0732322 -0.469747" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.115915 0.0368529 0.001" pos="-0.171293 -0.457255 0.619654" quat="0.196673 -0.134142 0.20608 -0.949135" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0524082 0.0177483 0.001" pos="0.198454 -0.768319 0.776937" quat="0.797446 0.210276 -0.00752319 -0.565515" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0784033 0.0241508 0.001" pos="-0.132739 -0.347293 0.639547" quat="0.0583672 0.172669 0.113281 0.976702" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0763074 0.0231177 0.001" pos="0.303849 -0.584395 0.695364" quat="0.735097 -0.345203 0.185653 -0.553173" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.117112 0.0487105 0.001" pos="0.0733987 -0.355203 0.659457" quat="0.691829 0.68641 -0.121261 0.188441" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.092205 0.0284807 0.001" pos="-0.42069 -0.603934 0.774953" quat="0.158571 -0.088705 -0.474783 0.861143" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118534 0.05 0.001" pos="-0.403337 -0.510593 0.661073" quat="0.378441 -0.261959 -0.147374 0.875466" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.123495 0.0470037 0.001" pos="0.161605 -0.619396 0.838312" quat="0.607021 0.124395 -0.678134 0.395202" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.105739 0.0346506 0.001" pos="0.367208 -0.391895 0.763587" quat="0.75526 0.286616 0.0317494 0.588579" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105201 0.0469363 0.001" pos="0.195219 -0.333085 0.588432" quat="0.983724 -0.169096 -0.0295656 0.053091" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0671421 0.0219168 0.001" pos="0.293982 -0.502261 0.806668" quat="0.466396 0.400493 -0.520224 0.59283" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0898721 0.0331212 0.001" pos="-0.0392001 -0.747835 0.640011" quat="0.00291067 -0.190554 0.600033 -0.776944" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.121879 0.0381235 0.001" pos="-0.0420875 -0.337591 0.724559" quat="0.725986 0.315575 -0.508708 0.338485" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0863304 0.030279 0.001" pos="0.248243 -0.497003 0.78895" quat="-0.0262663 0.608705 0.100654 0.786547" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0807976 0.0314215 0.001" pos="-0.284522 -0.756871 0.71552" quat="0.779359 0.0875134 0.117159 -0.609274" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0841457 0.0262308 0.001" pos="0.0970177 -0.31132 0.56353" quat="0.86856 -0.105268 0.151539 0.459954" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.095453 0.0287841 0.001" pos="-0.36278 -0.688758 0.65086" quat="0.373966 0.208263 -0.0720567 -0.900879" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.06645 0.0233678 0.001" pos="-0.297007 -0.511982 0.837571" quat="0.379315 0.0480447 -0.313779 0.869111" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0535894 0.0193164 0.001" pos="-0.338939 -0.727111 0.718391" quat="0.292355 0.449313 -0.367222 -0.760128" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0946418 0.0341845 0.001" pos="0.215826 -0.798809 0.755871" quat="0.791186 0.238282 -0.0279316 -0.562553" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0891351 0.0301624 0.001" pos="-0.184847 -0.367001 0.62835" quat="0.0897715 -0.123549 0.0765571 -0.9853" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0578486 0.0186393 0.001" pos="-0.288529 -0.405271 0.796544" quat="0.620727 -0.290599 -0.144819 0.713637" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.112368 0.0461745 0.001" pos="0.228493 -0.596483 0.751433" quat="0.613138 -0.17743 -0.311547 -0.703931" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0798471 0.0311177 0.001" pos="-0.0387645 -0.26448 0.596672" quat="0.783749 0.363971 0.25394 0.434485" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0401022 0.0160279 0.001" pos="0.373538 -0.481068 0.701117" quat="0.85319 -0.404737 0.155067 0.290187" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.061939 0.0259537 0.001" pos="-0.0660466 -0.622456 0.689608" quat="0.233662 -0.120667 0.154448 -0.952359" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.104922 0.0452353 0.001" pos="-0.147135 -0.285824 0.524168" quat="0.438456 -0.195942 0.375438 0.792722" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102272 0.0327575 0.001" pos="0.0612182 -0.242263 0.548586" quat="0.708072 -0.112708 0.24603 0.652227" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0591792 0.0195386 0.001" pos="-0.314387 -0.483252 0.825965" quat="0.0242285 0.00442808 0.422365 0.906091" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.054389 0.023609 0.001" pos="-0.378304 -0.601577 0.823313" quat="0.407489 0.111178 -0.0764346 0.903189" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0955839 0.0404127 0.001" pos="0.419326 -0.474422 0.668764" quat="0.815349 -0.487272 0.178694 0.256594" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0604061 0.018168 0.001" pos="-0.391853 -0.682392 0.770342" quat="0.0347692 0.0237483 -0.0873103 0.995291" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0855964 0.0346223 0.001" pos="0.284206 -0.592753 0.769168" quat="0.653542 0.0493266 -0.468553 -0.592374" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0866562 0.0375991 0.001" pos="-0.343745 -0.703919 0.683618" quat="0.438979 0.203285 -0.160878 -0.860285" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0962028 0.0418461 0.001" pos="-0.297666 -0.667547 0.810668" quat="0.519227 0.0236908 0.157745 -0.839618" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0942581 0.0375212 0.001" pos="0.304739 -0.772811 0.759604" quat="0.969568 0.0663161 0.072867 -0.22412" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.12065 0.05 0.001" pos="-0.099089 -0.262002 0.50654" quat="0.585058 -0.257486 0.208583 0.740203" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.094895 0.0375337 0.001" pos="0.175766 -0.811684 0.757958" quat="0.704469 0.104381 0.117336 -0.692142" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.114264 0.035276 0.001" pos="0.156136 -0.828332 0.750481" quat="0.641454 0.137063 0.0912304 -0.749285" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0759251 0.0250851 0.001" pos="-0.142552 -0.304414 0.548111" quat="0.364196 -0.225734 0.315904 0.846528" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.10502 0.0436276 0.001" pos="-0.177632 -0.395746 0.643087" quat="0.0547402 -0.254328 0.295593 -0.919209" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0737212 0.0232882 0.001" pos="0.303597 -0.434666 0.747855" quat="0.779588 -0.00233984 -0.342602 0.524272" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0705225 0.0261629 0.001" pos="-0.307622 -0.438989 0.807062" quat="0.318754 -0.0296405 0.235355 0.917674" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0479444 0.0207669 0.001" pos="0.275475 -0.458641 0.730505" quat="0.695381 0.241634 -0.275557 0.618164" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0715652 0.0301414 0.001" pos="0.221707 -0.665241 0.845264" quat="0.874182 0.0373802 -0.416619 0.24665" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0717752 0.025652 0.001" pos="0.102669 -0.353578 0.664075" quat="0.807437 -0.0875776 -0.576335 -0.0906316" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0772322 0.0292193 0.001" pos="-0.424143 -0.642019 0.792692" quat="0.047828 -0.0594455 -0.0158194 0.99696" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.10674 0.0351448 0.001" pos="0.349377 -0.393617 0.772358" quat="0.781874 0.0429655 -0.232813 0.576736" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.117254 0.0491571 0.001" pos="0.383967 -0.621344 0.721553" quat="0.803117 0.253115 -0.137243 -0.521633" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100629 0.0401226 0.001" pos="-0.329138 -0.652816 0.814581" quat="0.384769 0.0589999 0.139616 -0.910483" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.11371 -0.30058 0.3" quat="0.960892 0 0 -0.276924" material="board"/>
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
    <body name="avocado" pos="-0.0037096 -0.34058 0.540936" quat="0.999694 0.0213249 -0.0125399 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0218403 0.0218403 0.031816" pos="0 0 -0.00712729" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016707 0.016707 0.0295704" pos="0 0 0.00937288" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0369433 0.00102878 -0.00221409 0.063856" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00102878 -0.00221409 0.063856 0.0041151 -0.00885635 0.0907686" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0041151 -0.00885635 0.0907686 0.00925898 -0.0199268 0.117681" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0196936 0.0237962 0.57078" xyaxes="-0.999039 -0.0438245 0 0.00357406 -0.0814755 0.996669" fovy="69.4"/>
  </worldbody>
</mujoco>
