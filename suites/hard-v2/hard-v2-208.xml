<mujoco model="hard-v2-208">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.295239" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.295239 0.0963121 -0.503832 0.489695" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0963121 -0.503832 0.489695 0.116974 -0.531378 0.635559" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.116974 -0.531378 0.635559 0.0831055 -0.550429 0.745084" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.116974 -0.531378 0.635559 0.109353 -0.573801 0.740781" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.116974 -0.531378 0.635559 0.178088 -0.54678 0.703746" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0963121 -0.503832 0.489695 0.238884 -0.527974 0.577457" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.238884 -0.527974 0.577457 0.352551 -0.489824 0.615647" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.238884 -0.527974 0.577457 0.325527 -0.574765 0.612457" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.238884 -0.527974 0.577457 0.32028 -0.49707 0.639129" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.295239 -0.0546276 -0.460485 0.435667" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0546276 -0.460485 0.435667 -0.0710296 -0.471285 0.548017" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0710296 -0.471285 0.548017 -0.0762883 -0.426535 0.624037" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0710296 -0.471285 0.548017 -0.0947342 -0.431192 0.607724" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0710296 -0.471285 0.548017 -0.122333 -0.464259 0.620201" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0546276 -0.460485 0.435667 -0.109604 -0.381773 0.476377" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.109604 -0.381773 0.476377 -0.18083 -0.341255 0.487512" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.109604 -0.381773 0.476377 -0.173186 -0.332246 0.49379" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.295239 -0.0297609 -0.604695 0.457752" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0297609 -0.604695 0.457752 -0.128316 -0.602382 0.552493" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.128316 -0.602382 0.552493 -0.160304 -0.577935 0.625159" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.128316 -0.602382 0.552493 -0.200439 -0.56958 0.579865" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0297609 -0.604695 0.457752 -0.095591 -0.713588 0.50289" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.095591 -0.713588 0.50289 -0.172372 -0.758854 0.511556" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.095591 -0.713588 0.50289 -0.150684 -0.787513 0.504103" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0297609 -0.604695 0.457752 -0.0744788 -0.716878 0.500877" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0744788 -0.716878 0.500877 -0.077678 -0.799116 0.51584" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0744788 -0.716878 0.500877 -0.0756432 -0.794879 0.521585" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0744788 -0.716878 0.500877 -0.139141 -0.777762 0.523843" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.103398 -0.539014 0.679459 0.00125521 -0.394178 0.673067" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0739937 0.0255782 0.001" pos="-0.182934 -0.525615 0.605457" quat="0.372908 -0.0151296 0.182713 -0.909575" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0672739 0.0299095 0.001" pos="-0.237874 -0.726689 0.473557" quat="0.267345 -0.174504 0.271042 0.908081" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.04866 0.015 0.001" pos="-0.16974 -0.322031 0.432688" quat="0.477856 -0.375149 0.233839 0.759102" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.089742 0.0388055 0.001" pos="-0.0202448 -0.56533 0.736864" quat="0.0741072 0.0339322 0.0743719 -0.993894" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122228 0.0373568 0.001" pos="0.0389955 -0.845159 0.496251" quat="0.958227 -0.0563645 0.072207 -0.270942" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0480486 0.0154713 0.001" pos="-0.0523215 -0.461903 0.669805" quat="0.730284 -0.395124 -0.236389 -0.50466" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0445279 0.0183752 0.001" pos="-0.16193 -0.508576 0.616786" quat="0.321759 0.252754 -0.506856 -0.758738" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121057 0.05 0.001" pos="0.413464 -0.56479 0.699502" quat="0.875599 0.106385 -0.402484 -0.244981" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0671744 0.0294727 0.001" pos="-0.147025 -0.315268 0.536963" quat="0.515318 0.350424 -0.159515 0.765641" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0454121 0.0163843 0.001" pos="0.369348 -0.504551 0.666495" quat="0.840593 0.0339038 -0.531994 -0.0961028" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0402397 0.015 0.001" pos="0.300555 -0.498847 0.684428" quat="-0.232162 0.616041 0.302616 0.689215" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0620429 0.0255358 0.001" pos="0.184144 -0.577057 0.708765" quat="0.87121 0.450437 -0.176666 -0.0829973" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0794372 0.0354588 0.001" pos="-0.258744 -0.569074 0.507959" quat="0.154925 -0.375091 0.314965 0.857964" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0687476 0.0234053 0.001" pos="0.40239 -0.476364 0.549703" quat="0.872379 -0.191076 0.411388 0.182222" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.111806 0.0349042 0.001" pos="0.300181 -0.388403 0.700111" quat="0.594529 0.267523 -0.07017 0.755012" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0498266 0.0188714 0.001" pos="0.144229 -0.565356 0.749857" quat="0.951574 0.0119577 -0.264294 -0.156568" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0660149 0.0255773 0.001" pos="-0.164853 -0.79339 0.430585" quat="0.203938 0.543355 0.051283 -0.812739" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0472784 0.0205683 0.001" pos="0.367021 -0.468774 0.672445" quat="0.687687 0.378499 -0.40511 0.468732" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0964592 0.0338291 0.001" pos="-0.253892 -0.776468 0.525375" quat="0.0170925 0.0958012 -0.0460378 0.994188" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.116331 0.0387653 0.001" pos="-0.279842 -0.388523 0.417291" quat="0.316304 0.120445 0.550381 -0.763234" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0933193 0.0381643 0.001" pos="0.0182927 -0.519024 0.730245" quat="0.220859 0.118781 -0.341808 0.905693" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0575447 0.0236001 0.001" pos="-0.105738 -0.503916 0.614465" quat="0.389707 -0.389038 -0.0705587 -0.831744" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0405674 0.01775 0.001" pos="-0.125343 -0.450283 0.618274" quat="0.151616 -0.138166 -0.433733 -0.877382" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.106996 0.0405962 0.001" pos="-0.211797 -0.472756 0.59557" quat="0.514837 -0.124493 -0.00661024 0.848175" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0852129 0.0330167 0.001" pos="0.400511 -0.507543 0.535879" quat="0.905955 -0.127422 0.403718 -0.00460289" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0864161 0.0338096 0.001" pos="-0.179478 -0.780329 0.415837" quat="0.230443 0.461607 0.222664 -0.827186" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.119394 0.0468659 0.001" pos="0.427026 -0.452143 0.510312" quat="0.863124 0.17915 0.4676 0.0653671" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0549935 0.0202969 0.001" pos="-0.138681 -0.815961 0.504979" quat="0.244768 0.00607338 0.211756 -0.946156" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0556476 0.0233568 0.001" pos="0.380342 -0.519017 0.609096" quat="0.961173 0.0349924 0.214978 -0.16943" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0882379 0.0265535 0.001" pos="-0.00152678 -0.492429 0.756549" quat="0.299446 -0.0210259 -0.250074 0.920518" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0955251 0.0408298 0.001" pos="0.389113 -0.462542 0.564365" quat="0.855841 0.353744 0.374256 0.0483172" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0695243 0.0220286 0.001" pos="0.351635 -0.504376 0.589778" quat="0.957482 0.00863828 0.0319967 0.286584" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0548053 0.0167116 0.001" pos="0.325453 -0.548053 0.543088" quat="0.880968 -0.277411 0.365502 0.115527" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0701572 0.025505 0.001" pos="-0.059253 -0.801403 0.438096" quat="0.748072 0.196565 0.424391 -0.47079" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0794904 0.0251698 0.001" pos="0.358257 -0.475188 0.526757" quat="0.844145 0.240794 0.476223 0.0514704" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0652583 0.0242821 0.001" pos="0.411929 -0.526303 0.575835" quat="0.930572 0.0629075 0.248877 -0.261033" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0539848 0.0232537 0.001" pos="0.016723 -0.568098 0.738753" quat="0.109839 0.0824405 -0.292531 -0.946343" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0556932 0.0189191 0.001" pos="-0.198337 -0.63191 0.650299" quat="0.473217 0.0817723 -0.501873 -0.719377" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0774599 0.0240452 0.001" pos="0.155044 -0.6212 0.75354" quat="0.601625 -0.115886 -0.307319 -0.72813" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0507877 0.0217952 0.001" pos="-0.0566658 -0.833084 0.471502" quat="0.787912 0.153057 0.396543 -0.445558" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0863558 0.0323062 0.001" pos="-0.217057 -0.719866 0.439781" quat="0.226966 -0.317657 0.261261 0.882793" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0878164 0.0354608 0.001" pos="-0.237457 -0.373529 0.415733" quat="0.206808 0.325643 0.219554 -0.896093" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103333 0.0357377 0.001" pos="-0.172804 -0.386459 0.575427" quat="0.280247 0.0431361 0.266609 0.921152" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0850125 0.0299828 0.001" pos="-0.260466 -0.379466 0.532758" quat="0.279827 -0.133178 -0.401435 -0.861864" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0796752 0.0277261 0.001" pos="0.136924 -0.484341 0.775879" quat="0.857883 -0.0988327 -0.3737 0.338552" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.053282 0.0186168 0.001" pos="0.293256 -0.579971 0.658578" quat="0.669712 -0.329391 -0.432294 -0.506072" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.114925 0.0423921 0.001" pos="0.363773 -0.668426 0.530938" quat="0.717715 0.363418 0.145503 -0.575884" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123157 0.05 0.001" pos="-0.201377 -0.253147 0.386264" quat="0.555012 -0.276451 0.34302 0.705602" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122839 0.05 0.001" pos="0.444217 -0.500363 0.513247" quat="0.85421 0.320685 0.366403 -0.182305" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0779063 0.0239561 0.001" pos="-0.160071 -0.265581 0.508448" quat="0.549639 0.423042 0.271427 0.667278" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0545795 0.0214542 0.001" pos="-0.109172 -0.573581 0.672147" quat="0.895131 0.257245 -0.339158 0.132427" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0571015 0.0212601 0.001" pos="0.283801 -0.624206 0.591085" quat="0.654585 0.267064 -0.225517 -0.670326" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0600698 0.0261109 0.001" pos="-0.0353114 -0.809475 0.46684" quat="0.87397 0.0451549 0.343299 -0.341004" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113036 0.0476326 0.001" pos="0.194594 -0.540035 0.796943" quat="0.941685 0.151692 -0.290934 0.074677" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0806263 0.0273724 0.001" pos="-0.234238 -0.63598 0.642737" quat="0.233852 -0.242353 0.458998 -0.822131" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0868625 0.0284938 0.001" pos="-0.166501 -0.835125 0.499704" quat="0.226416 0.103137 -0.130743 -0.95969" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.100315 0.0444959 0.001" pos="0.110169 -0.620094 0.741823" quat="0.578041 -0.0905839 -0.443318 -0.679067" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106238 0.0401847 0.001" pos="-0.166528 -0.349754 0.556909" quat="0.407092 -0.1752 0.0843357 0.892451" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0411704 0.015 0.001" pos="0.364228 -0.538154 0.604269" quat="0.896894 -0.242896 0.111171 -0.352454" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0433583 0.015 0.001" pos="-0.078791 -0.404775 0.546329" quat="0.591197 -0.374212 -0.175179 0.69265" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0877848 0.026499 0.001" pos="-0.0944822 -0.359074 0.537425" quat="0.498447 -0.43068 -0.263031 0.704897" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0942795 0.0285555 0.001" pos="0.374188 -0.510687 0.7084" quat="0.827181 -0.0996957 -0.534685 -0.141229" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0467095 0.0193692 0.001" pos="-0.221278 -0.565489 0.525901" quat="0.145409 -0.419134 0.0846725 0.892196" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109209 0.0473519 0.001" pos="0.293176 -0.448257 0.749314" quat="0.569514 0.266551 -0.510165 0.586802" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0594683 0.0240347 0.001" pos="-0.163321 -0.263331 0.520227" quat="0.752323 0.0157901 -0.222931 0.619728" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0510483 0.0215317 0.001" pos="0.0664809 -0.533157 0.765733" quat="0.350956 0.219202 -0.143241 0.899034" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0469237 0.0204992 0.001" pos="-0.205689 -0.556552 0.59171" quat="0.262965 -0.0171305 0.416656 0.870031" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0908499 0.0351348 0.001" pos="0.414589 -0.550127 0.676631" quat="0.857053 -0.241886 -0.22444 -0.3957" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108239 0.0348718 0.001" pos="0.395958 -0.493373 0.730934" quat="0.656742 -0.494771 -0.443804 -0.356271" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.078576 0.0305171 0.001" pos="-0.0625765 -0.346161 0.590893" quat="0.791978 0.193075 0.220817 0.535474" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0729782 0.0264976 0.001" pos="-0.187693 -0.273225 0.43018" quat="0.630036 -0.143554 0.430157 0.630406" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0454421 0.015 0.001" pos="-0.0224039 -0.782414 0.519061" quat="0.949611 0.18328 -0.116438 -0.226028" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0906089 0.0331348 0.001" pos="-0.24399 -0.374671 0.441059" quat="-0.0222479 0.267417 -0.546847 -0.793065" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.103273 0.0313205 0.001" pos="-0.209795 -0.278116 0.578079" quat="0.52981 0.26902 -0.36628 0.716078" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.102921 0.0311167 0.001" pos="0.179903 -0.459404 0.782914" quat="0.545976 0.457824 -0.0268978 0.70113" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0609802 0.0216525 0.001" pos="-0.191644 -0.288216 0.434683" quat="0.612562 -0.0574461 0.585469 0.527914" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114232 0.0416332 0.001" pos="0.0210182 -0.345 0.613688" quat="0.935173 -0.011343 0.010674 0.353848" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.110068 0.0442541 0.001" pos="-0.226653 -0.675195 0.462085" quat="0.276729 -0.0958178 0.322585 0.900099" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.096046 0.0394916 0.001" pos="-0.106592 -0.4851 0.653626" quat="0.858696 0.0632704 -0.114022 0.495617" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.120755 0.05 0.001" pos="0.410743 -0.521165 0.734225" quat="0.839909 -0.0942412 -0.498288 -0.19334" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0852979 0.0318088 0.001" pos="0.156006 -0.491977 0.762304" quat="0.835216 -0.142489 -0.4255 0.317901" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0898635 0.0392958 0.001" pos="-0.27783 -0.587153 0.511322" quat="0.107875 0.345474 0.0481538 -0.930963" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0773315 0.0239561 0.001" pos="-0.180894 -0.488777 0.612837" quat="0.616969 -0.0885966 -0.00413371 0.781974" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.104539 0.0381803 0.001" pos="-0.0548264 -0.850736 0.41524" quat="0.759021 0.131976 0.466098 -0.434997" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0473218 0.01984 0.001" pos="-0.19328 -0.753876 0.518612" quat="0.147798 0.0548198 0.501468 0.850694" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.101814 0.0336548 0.001" pos="0.245443 -0.452051 0.715378" quat="0.884396 -0.0783733 -0.0961701 0.449948" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0645798 0.0290438 0.001" pos="-0.0972097 -0.53045 0.644428" quat="0.663651 -0.344867 -0.0969086 -0.65669" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0542358 0.0240375 0.001" pos="-0.225955 -0.381371 0.467095" quat="0.224321 0.171134 -0.133352 -0.950058" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105311 0.0320999 0.001" pos="-0.13372 -0.347228 0.645093" quat="0.671922 -0.0153681 -0.172442 0.720103" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0447199 0.0181753 0.001" pos="-0.0214713 -0.427625 0.644467" quat="0.976079 0.063197 -0.206703 0.02344" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0653176 0.0253981 0.001" pos="-0.239338 -0.721146 0.527088" quat="0.248476 0.0442316 -0.230685 0.939728" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0895239 0.0287825 0.001" pos="-0.213369 -0.721505 0.513536" quat="0.158336 -0.00575427 0.00674423 0.987345" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0945697 0.0352221 0.001" pos="-0.229909 -0.768175 0.463223" quat="0.0549825 -0.287705 0.0305731 0.955651" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0673179 0.0298242 0.001" pos="-0.00312654 -0.390292 0.634527" quat="0.866587 -0.439786 -0.160985 0.172333" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0763891 0.0277084 0.001" pos="-0.126631 -0.84639 0.582883" quat="0.597128 -0.460306 -0.0352715 -0.655982" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0990877 0.0331713 0.001" pos="-0.0260631 -0.563126 0.724617" quat="0.0661846 0.0359398 0.0379872 -0.996436" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.077518 0.0348506 0.001" pos="0.127284 -0.479058 0.773422" quat="0.823534 -0.147585 -0.404405 0.369415" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0750357 0.0266837 0.001" pos="0.365035 -0.620712 0.545866" quat="0.844704 0.0766773 0.407016 -0.339018" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.102058 0.0359593 0.001" pos="-0.0512235 -0.482709 0.697476" quat="0.780911 -0.237258 -0.441237 -0.373091" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.062895 0.0202833 0.001" pos="-0.216312 -0.321727 0.43083" quat="-0.099152 -0.448728 -0.351505 0.815632" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.085913 0.0295211 0.001" pos="-0.166169 -0.81417 0.515297" quat="0.225237 -0.0696955 0.183536 -0.954319" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100946 0.0451556 0.001" pos="-0.108167 -0.890926 0.473421" quat="0.826648 0.00040745 0.159792 -0.539555" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0596772 0.019492 0.001" pos="-0.162433 -0.258781 0.485793" quat="0.739947 0.156459 0.203808 0.621661" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.127694 -0.346229 0.3" quat="0.921354 0 0 -0.388724" material="board"/>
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
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0176936 -0.386229 0.576281" quat="0.998369 -0.0562414 0.00979809 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179781 0.0179781 0.0210767" pos="0 0 -0.00305972" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150513 0.0150513 0.0201127" pos="0 0 0.00402374" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221364 0.0018956 -0.00208762 0.0466353" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0018956 -0.00208762 0.0466353 0.0075824 -0.00835047 0.0711342" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0075824 -0.00835047 0.0711342 0.0170604 -0.0187886 0.095633" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0615171 -0.023508 0.580194" xyaxes="-0.985966 -0.166947 0 -0.0100466 0.0593343 0.998188" fovy="69.4"/>
  </worldbody>
</mujoco>
