<mujoco model="hard-v1-158">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.329964" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.329964 0.0526536 -0.406931 0.529479" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0526536 -0.406931 0.529479 0.0844344 -0.265507 0.591492" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="0.0526536 -0.406931 0.529479 0.14145 -0.343643 0.658532" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.14145 -0.343643 0.658532 0.197121 -0.327782 0.752653" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.006" fromto="0.14145 -0.343643 0.658532 0.211101 -0.320569 0.762161" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.329964 -0.0819565 -0.545216 0.468581" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00848528" fromto="-0.0819565 -0.545216 0.468581 -0.196997 -0.549353 0.498088" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.196997 -0.549353 0.498088 -0.265593 -0.554193 0.475592" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.006" fromto="-0.196997 -0.549353 0.498088 -0.252333 -0.571358 0.540848" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0819565 -0.545216 0.468581 -0.168903 -0.504508 0.516943" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.168903 -0.504508 0.516943 -0.202623 -0.44347 0.560191" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.168903 -0.504508 0.516943 -0.203345 -0.446631 0.532643" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.168903 -0.504508 0.516943 -0.211028 -0.474293 0.574076" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.329964 0.0519056 -0.588499 0.489502" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0519056 -0.588499 0.489502 0.0690568 -0.578953 0.604333" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0690568 -0.578953 0.604333 0.122717 -0.577246 0.663753" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0690568 -0.578953 0.604333 0.0544135 -0.5459 0.674726" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0690568 -0.578953 0.604333 0.0637912 -0.540297 0.677335" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0519056 -0.588499 0.489502 0.121697 -0.707627 0.536685" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.121697 -0.707627 0.536685 0.217723 -0.755788 0.567556" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.121697 -0.707627 0.536685 0.186781 -0.763886 0.606614" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.121697 -0.707627 0.536685 0.152701 -0.774655 0.599375" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.003" fromto="0.0637912 -0.540297 0.677335 0.0258647 -0.379714 0.67832" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0637094 0.0203752 0.001" pos="0.0604581 -0.599391 0.724491" quat="0.627809 -0.282777 -0.280087 -0.668913" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.109542 0.0433724 0.001" pos="0.256962 -0.83777 0.482409" quat="0.799369 0.136168 0.347418 -0.470923" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11315 0.0353786 0.001" pos="0.0856423 -0.644314 0.766163" quat="0.348915 -0.484999 -0.0368474 -0.801047" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0412309 0.0183481 0.001" pos="0.185773 -0.775294 0.54368" quat="0.770312 0.402424 0.105351 -0.483296" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.120693 0.0489849 0.001" pos="-0.324313 -0.428304 0.51522" quat="0.163338 -0.236407 -0.0561832 0.956178" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.122222 0.0440243 0.001" pos="0.307569 -0.686139 0.638178" quat="0.883593 -0.259229 -0.349472 0.173014" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.058951 0.020761 0.001" pos="0.230818 -0.80855 0.520742" quat="0.783298 0.115621 0.310706 -0.525869" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.11676 0.0417689 0.001" pos="0.159421 -0.854154 0.580452" quat="0.626665 0.330497 -0.470162 -0.526318" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0677681 0.0257766 0.001" pos="0.208808 -0.706255 0.650569" quat="0.701626 0.474664 -0.166457 0.504685" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0914249 0.0345129 0.001" pos="0.268154 -0.675774 0.56422" quat="0.854674 0.41657 0.0986528 0.293715" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.110319 0.046491 0.001" pos="0.243236 -0.803449 0.462806" quat="0.827822 -0.152209 0.500624 -0.202284" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.116595 0.0418654 0.001" pos="-0.117688 -0.36401 0.621307" quat="0.902323 0.0882178 -0.223418 0.357933" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0498973 0.0204831 0.001" pos="0.170394 -0.745181 0.492084" quat="0.651076 0.548682 0.190028 -0.488812" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0709303 0.0237004 0.001" pos="0.267222 -0.305103 0.713516" quat="0.951262 0.223419 0.181852 0.110068" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0759849 0.0235285 0.001" pos="-0.248117 -0.553063 0.563327" quat="0.245521 -0.298087 0.423324 -0.819549" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0488161 0.0172308 0.001" pos="0.143319 -0.831583 0.572103" quat="0.642336 0.117871 0.198544 -0.730815" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.040411 0.015 0.001" pos="0.151395 -0.535555 0.646239" quat="0.891762 0.129792 0.169105 0.399147" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.10089 0.0442025 0.001" pos="-0.000845482 -0.612857 0.731865" quat="0.401282 -0.23462 -0.267443 -0.844038" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0546337 0.0167827 0.001" pos="0.0601413 -0.47667 0.653292" quat="0.56864 -0.383033 -0.248218 0.68434" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0615744 0.0267582 0.001" pos="0.197824 -0.248905 0.756148" quat="0.668019 0.213172 0.109026 0.704572" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.100717 0.0376237 0.001" pos="0.260722 -0.81855 0.481033" quat="0.753881 0.350356 0.267138 -0.487392" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.117927 0.0411761 0.001" pos="0.138133 -0.615271 0.749929" quat="0.874401 -0.102962 -0.344611 -0.325677" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0911597 0.0282253 0.001" pos="-0.293936 -0.41482 0.514245" quat="0.108139 -0.241318 -0.131027 0.95546" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.107681 0.0450538 0.001" pos="0.177164 -0.209676 0.786895" quat="0.626113 0.08108 -0.150178 0.760826" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0720189 0.0294671 0.001" pos="0.238443 -0.701496 0.604286" quat="0.916928 -0.270011 -0.188639 0.225282" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.100239 0.0374868 0.001" pos="-0.216861 -0.627237 0.629257" quat="0.669606 -0.409922 -0.277023 -0.553941" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.120202 0.0488013 0.001" pos="-0.0463414 -0.4625 0.667425" quat="0.303943 0.0181718 0.176534 0.936015" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0684448 0.0274999 0.001" pos="0.280288 -0.736371 0.515868" quat="0.933567 0.057804 0.338172 0.103689" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0863828 0.034454 0.001" pos="-0.260112 -0.4292 0.484092" quat="0.323372 -0.188408 0.359477 0.854815" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.116264 0.0492068 0.001" pos="0.216238 -0.873213 0.523945" quat="0.661121 0.335162 -0.11112 -0.661995" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0812808 0.0265827 0.001" pos="0.266237 -0.343874 0.679934" quat="0.971745 0.172482 0.136967 -0.084864" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0742585 0.0249557 0.001" pos="0.0619274 -0.475417 0.614972" quat="0.684372 -0.0686621 0.104531 0.718327" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.1042 0.0358649 0.001" pos="-0.311308 -0.465542 0.511612" quat="0.0228042 0.06576 0.212371 -0.974707" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0573266 0.0254893 0.001" pos="-0.245535 -0.527291 0.606577" quat="0.395698 -0.30179 0.0455161 -0.866184" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0766539 0.0253544 0.001" pos="0.239274 -0.818552 0.555137" quat="0.886944 0.0102195 0.312201 -0.340228" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.10252 0.0404514 0.001" pos="0.192325 -0.8237 0.504834" quat="0.851442 -0.0939168 0.35853 -0.371056" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0833775 0.0340759 0.001" pos="0.166921 -0.236641 0.553322" quat="0.937112 -0.224471 0.131912 0.232452" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110628 0.0353229 0.001" pos="0.170788 -0.461324 0.669564" quat="0.795813 -0.240834 -0.18735 0.523049" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0826652 0.035047 0.001" pos="0.112453 -0.241259 0.50698" quat="0.79927 -0.210228 0.323486 0.460791" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.10642 0.0458214 0.001" pos="0.102461 -0.83183 0.633694" quat="0.50624 -0.0844797 -0.322369 -0.795401" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0998075 0.044868 0.001" pos="-0.274992 -0.548393 0.366242" quat="0.170093 -0.618859 0.17008 0.747766" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.117819 0.0442538 0.001" pos="0.212907 -0.450617 0.782691" quat="0.645557 -0.435489 0.117562 -0.616266" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.121696 0.0409666 0.001" pos="0.281306 -0.206887 0.733657" quat="0.803174 0.335094 0.293707 0.395424" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0977257 0.0390908 0.001" pos="0.137492 -0.455278 0.670466" quat="0.902952 -0.107616 -0.0158108 0.415748" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0644523 0.0288827 0.001" pos="0.237126 -0.28836 0.684183" quat="0.91516 -0.215439 0.10175 0.325138" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110699 0.0375397 0.001" pos="0.244429 -0.207832 0.73087" quat="0.819844 0.0798203 0.122339 0.553641" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.081068 0.0320585 0.001" pos="0.00116478 -0.250634 0.603717" quat="0.332806 0.0216174 -0.397226 0.854976" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.12119 0.0487244 0.001" pos="0.19023 -0.20127 0.716072" quat="0.75526 0.0681841 0.0119912 0.651759" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0765412 0.0286805 0.001" pos="0.244499 -0.25057 0.739491" quat="0.870029 0.0428204 0.10623 0.479512" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0665044 0.0211685 0.001" pos="-0.295587 -0.60885 0.486694" quat="0.313294 0.285476 0.104993 -0.899626" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.103575 0.033121 0.001" pos="0.150876 -0.585941 0.738352" quat="0.868484 -0.331898 -0.23138 -0.286429" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0904145 0.0314506 0.001" pos="0.302697 -0.283837 0.725103" quat="0.963857 -0.0737137 0.167556 0.193572" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0768242 0.0262757 0.001" pos="-0.234697 -0.645232 0.592454" quat="0.731006 -0.248325 -0.177046 -0.610426" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.114001 0.041612 0.001" pos="0.203866 -0.229154 0.565674" quat="0.937722 0.294485 0.138408 0.121656" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100027 0.0334549 0.001" pos="-0.191421 -0.395268 0.438307" quat="0.683597 -0.163176 0.425093 0.570408" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0562201 0.0174789 0.001" pos="0.170159 -0.297736 0.815777" quat="0.269841 0.373836 -0.195916 0.865476" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0760814 0.033637 0.001" pos="0.107254 -0.724694 0.647957" quat="0.0807036 0.589245 -0.0232807 0.803577" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0584188 0.0262252 0.001" pos="0.0917361 -0.582444 0.726319" quat="0.789299 -0.362194 -0.248198 -0.42921" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0494199 0.0214167 0.001" pos="0.122006 -0.776998 0.655963" quat="-0.178039 -0.479648 0.332053 -0.792453" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.102255 0.0416238 0.001" pos="-0.00845317 -0.214911 0.626886" quat="0.301528 0.157576 -0.0878952 0.936229" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0963703 0.0428074 0.001" pos="0.199338 -0.406421 0.829018" quat="0.631858 -0.250329 -0.234317 -0.695116" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0606327 0.0200663 0.001" pos="0.27811 -0.726458 0.532719" quat="0.940817 -0.118622 0.215377 0.233249" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.041243 0.015 0.001" pos="0.238535 -0.332093 0.706045" quat="0.980639 -0.112527 0.160053 -0.00826189" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.114637 0.0476133 0.001" pos="0.197928 -0.441464 0.809821" quat="0.719714 0.0355332 -0.37312 -0.584407" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.105715 0.036491 0.001" pos="-0.285737 -0.574615 0.358334" quat="0.406546 0.501283 0.372212 -0.667003" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.120892 0.0438345 0.001" pos="0.279899 -0.677189 0.607857" quat="0.789143 0.548769 0.0692441 0.267042" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0468818 0.015 0.001" pos="0.11149 -0.57023 0.675775" quat="0.93789 -0.152248 -0.28931 -0.116115" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118259 0.0368637 0.001" pos="-0.0040279 -0.228201 0.669496" quat="0.0991658 0.41776 0.306791 0.849424" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.088379 0.0288723 0.001" pos="0.165143 -0.637609 0.592508" quat="0.918559 -0.195294 0.218515 -0.265254" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0848007 0.0324968 0.001" pos="-0.287371 -0.416158 0.515669" quat="0.163504 -0.216987 0.0788029 0.959152" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.100614 0.0416286 0.001" pos="0.25331 -0.698306 0.538516" quat="0.924305 0.349614 0.129791 0.0811414" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.117512 0.038186 0.001" pos="0.0141742 -0.316264 0.66713" quat="0.209437 0.518427 -0.036742 0.828263" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.105035 0.0356208 0.001" pos="0.106467 -0.190358 0.501815" quat="0.497155 -0.589225 -0.0134194 0.636765" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.053366 0.0218475 0.001" pos="0.0190478 -0.599879 0.685522" quat="0.412201 -0.185995 -0.232765 -0.860997" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104916 0.0449287 0.001" pos="0.0854416 -0.788974 0.697614" quat="-0.044211 -0.466475 0.209331 -0.858269" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.08701 0.0336653 0.001" pos="0.293536 -0.324925 0.708182" quat="0.984608 -0.0600451 0.163736 0.0115168" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0576129 0.024946 0.001" pos="-0.265284 -0.45944 0.593225" quat="-0.0476603 -0.257409 0.571228 -0.777925" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.109907 0.0335808 0.001" pos="-0.118361 -0.360299 0.558932" quat="0.812356 -0.377364 -0.226691 0.382473" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0592815 0.0260882 0.001" pos="0.111271 -0.322903 0.623628" quat="0.869318 0.156112 -0.446054 0.144746" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0754559 0.0303457 0.001" pos="0.20294 -0.832709 0.55542" quat="0.79005 0.110966 0.214901 -0.563317" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0727723 0.0266714 0.001" pos="0.102515 -0.632087 0.729238" quat="0.553551 -0.280175 -0.309071 -0.720804" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0876826 0.0285784 0.001" pos="0.0214024 -0.222904 0.660454" quat="0.260862 0.353588 -0.0737814 0.895255" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0740865 0.0262349 0.001" pos="0.191309 -0.838624 0.550859" quat="0.821715 0.203639 0.21019 -0.489015" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0655122 0.0261915 0.001" pos="0.0820079 -0.463706 0.660474" quat="0.749833 0.225567 0.303039 0.543174" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0535611 0.0204186 0.001" pos="0.268595 -0.342159 0.736629" quat="0.981812 0.0108129 0.120172 -0.146583" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0736164 0.0232305 0.001" pos="0.207719 -0.722272 0.681499" quat="0.768531 0.175197 -0.461441 0.40711" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100418 0.0352947 0.001" pos="0.122394 -0.601684 0.754897" quat="0.807391 -0.318759 -0.254458 -0.426338" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.103815 0.0356006 0.001" pos="0.110689 -0.362016 0.814262" quat="0.161465 -0.434717 -0.0488072 -0.884629" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0883566 0.0373835 0.001" pos="-0.14356 -0.359369 0.557505" quat="0.884697 -0.00526057 0.00755259 0.466075" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0915736 0.0383955 0.001" pos="0.147391 -0.856326 0.593263" quat="0.605209 -0.0814278 0.106619 -0.784681" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100725 0.0312673 0.001" pos="0.179783 -0.251249 0.655505" quat="0.871588 0.390253 -0.237964 0.17723" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0453629 0.0163014 0.001" pos="0.143047 -0.52069 0.669398" quat="0.80325 -0.152282 -0.162917 0.552321" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0905889 0.0340618 0.001" pos="0.186748 -0.243749 0.605894" quat="0.744071 0.656392 0.0171523 0.123341" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0999278 0.033522 0.001" pos="-0.285668 -0.422669 0.456112" quat="0.286245 -0.24477 0.492 0.784912" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115975 0.0430812 0.001" pos="0.124055 -0.451325 0.605117" quat="0.843021 0.0716795 0.136701 0.515258" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0906331 0.0395078 0.001" pos="0.147298 -0.675845 0.670314" quat="0.80385 -0.130965 -0.00882178 -0.580169" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0992924 0.0427594 0.001" pos="0.186146 -0.236644 0.55865" quat="0.970738 0.108699 0.146985 0.155718" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0564543 0.0252545 0.001" pos="0.115477 -0.566915 0.695713" quat="0.918226 -0.231217 -0.281418 -0.155574" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0751262 0.0327543 0.001" pos="0.162091 -0.278863 0.608819" quat="0.881218 -0.43471 -0.185691 -0.000459394" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0437767 0.0160779 0.001" pos="0.208645 -0.327776 0.65783" quat="0.898527 -0.388509 0.124186 0.162137" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0421536 0.015456 0.001" pos="-0.257346 -0.43664 0.54518" quat="0.076132 -0.124388 0.120583 0.981932" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.059214 0.0206061 0.001" pos="0.178133 -0.836553 0.594266" quat="0.660318 -0.0756242 0.208165 -0.717585" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0594296 0.0238941 0.001" pos="0.0799756 -0.498727 0.604243" quat="0.626408 -0.434595 -0.240717 0.600663" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0628713 0.0263816 0.001" pos="0.102937 -0.263225 0.661789" quat="0.781506 0.145212 -0.573044 0.199457" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0801433 0.0306153 0.001" pos="0.0739603 -0.641791 0.699054" quat="0.545868 -0.318755 -0.222496 -0.742239" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0849868 0.0297361 0.001" pos="0.00627599 -0.251535 0.629306" quat="0.266882 0.274883 -0.0328682 0.92311" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0472408 0.0182921 0.001" pos="0.00939812 -0.556382 0.702958" quat="0.188254 -0.166144 -0.274115 -0.928341" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0501419 0.0221074 0.001" pos="0.103188 -0.503276 0.64039" quat="0.884413 0.0586912 0.0881183 0.454537" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0648062 0.0288587 0.001" pos="0.185856 -0.746885 0.666447" quat="0.840449 -0.0369149 -0.508104 0.184699" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.107513 0.0344916 0.001" pos="0.17982 -0.343905 0.55617" quat="0.925765 -0.358865 -0.0814288 0.0868567" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.124732 0.0388995 0.001" pos="0.170379 -0.479759 0.580373" quat="0.910417 0.05971 0.155657 0.378611" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.124837 0.0447533 0.001" pos="0.184836 -0.725563 0.741083" quat="0.627537 0.315027 -0.524411 0.481611" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.124232 0.0492187 0.001" pos="0.301174 -0.22272 0.722221" quat="0.891653 -0.176879 0.0747436 0.409978" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0888257 0.0394278 0.001" pos="0.214575 -0.22562 0.758812" quat="0.752903 -0.131124 -0.148692 0.627563" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0700856 0.0234222 0.001" pos="-0.299981 -0.504531 0.502574" quat="0.254683 -0.171599 -0.752732 0.58231" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.104531 0.0434217 0.001" pos="0.199153 -0.685334 0.680008" quat="0.804305 -0.0184959 -0.516041 0.29403" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.11467 0.0430873 0.001" pos="0.181757 -0.864336 0.516364" quat="0.782008 -0.155047 0.43204 -0.421622" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0408194 0.0152777 0.001" pos="0.0499442 -0.226092 0.572189" quat="0.371675 -0.230028 -0.0887096 0.895028" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0597452 0.0198141 0.001" pos="0.246364 -0.723423 0.616625" quat="0.951601 0.132753 -0.0604042 0.270526" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0411063 0.0155239 0.001" pos="-0.265074 -0.608047 0.504209" quat="0.515083 0.0110223 0.436549 -0.737559" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0646684 0.0263912 0.001" pos="0.164994 -0.516033 0.642119" quat="0.732217 -0.518466 -0.164659 0.409803" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0989443 0.0380406 0.001" pos="0.200958 -0.847538 0.537998" quat="0.732413 0.305247 0.0598102 -0.605655" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0465001 0.0206437 0.001" pos="0.000918034 -0.516543 0.667064" quat="0.225695 -0.118911 -0.220053 0.94154" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.117622 0.05 0.001" pos="0.153532 -0.454226 0.655328" quat="0.821884 -0.0507312 -0.07942 0.561806" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0504392 0.0180546 0.001" pos="0.267134 -0.719356 0.590218" quat="0.924113 0.153448 -0.133675 0.323419" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0824302 0.0365277 0.001" pos="0.159008 -0.666932 0.675244" quat="0.81857 0.12721 -0.155664 -0.538079" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0467146 0.0205704 0.001" pos="0.0545663 -0.48275 0.659368" quat="0.408755 -0.50641 -0.455302 0.607593" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.103636 0.0328309 0.001" pos="0.281368 -0.722243 0.659856" quat="0.687691 0.55276 -0.249807 0.398915" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.112298 0.05 0.001" pos="-0.26749 -0.402511 0.466222" quat="0.311852 -0.311035 0.0811249 0.894105" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0415922 0.0185406 0.001" pos="0.0403898 -0.237246 0.609962" quat="0.251345 0.228183 0.158461 0.927172" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0719132 0.0260509 0.001" pos="0.202956 -0.724586 0.68131" quat="0.76595 0.117895 -0.515243 0.365986" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.115759 0.0401236 0.001" pos="0.0648911 -0.182164 0.496727" quat="0.545519 -0.368172 0.136377 0.740445" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.104951 0.0434187 0.001" pos="-0.351372 -0.471484 0.476905" quat="0.291027 -0.229929 -0.583872 0.72217" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0970386 0.0369494 0.001" pos="0.0863265 -0.857277 0.57755" quat="0.467416 -0.0778246 0.258766 -0.841728" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0809197 0.0351709 0.001" pos="0.188079 -0.619862 0.614125" quat="0.948103 0.11008 0.161632 -0.250714" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.057685 0.024623 0.001" pos="0.125343 -0.821442 0.555873" quat="0.584383 0.167937 0.0848725 -0.789361" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0516006 0.0206102 0.001" pos="0.101206 -0.801906 0.627508" quat="0.081398 -0.345934 0.483804 -0.799773" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.104374 0.0370495 0.001" pos="0.219785 -0.632602 0.621754" quat="0.882991 -0.35622 0.262442 -0.156709" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0976301 0.0320478 0.001" pos="-0.281402 -0.513158 0.377394" quat="0.351893 -0.507802 0.17861 0.765772" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.056902 0.0242117 0.001" pos="0.0223075 -0.249409 0.597335" quat="0.282602 0.165197 0.132598 0.935555" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0607302 0.022642 0.001" pos="0.279954 -0.712997 0.56195" quat="0.900104 -0.317303 -0.0618472 0.292074" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0891284 0.0323479 0.001" pos="-0.285339 -0.538755 0.374525" quat="0.115983 -0.625885 0.0244028 0.770857" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0406099 0.015 0.001" pos="0.174677 -0.720496 0.631531" quat="0.770044 0.0251252 -0.563668 0.29779" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0441582 0.0177616 0.001" pos="0.16119 -0.294084 0.772048" quat="0.435904 0.224263 -0.330179 0.806645" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0675778 0.0303194 0.001" pos="0.266126 -0.345197 0.71627" quat="0.968635 0.197687 0.100713 -0.111909" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0428939 0.0173843 0.001" pos="0.136582 -0.245752 0.575933" quat="0.96412 0.14437 0.162243 0.152669" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.105431 0.034947 0.001" pos="0.155316 -0.462029 0.678345" quat="0.930083 0.122211 0.0406954 0.344026" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0845567 0.0372349 0.001" pos="-0.148209 -0.370203 0.521319" quat="0.822156 -0.269247 -0.107079 0.489999" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.074363 0.0226112 0.001" pos="-0.140291 -0.387244 0.559375" quat="0.81359 0.379319 0.133679 0.419903" material="leaf"/>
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
    <body name="avocado" pos="-0.014287 -0.384905 0.578802" quat="0.989543 -0.0738576 0.123891 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208251 0.0208251 0.0306065" pos="0 0 -0.0066113" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0160743 0.0160743 0.0285235" pos="0 0 0.00869431" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0352178 0.00160261 -0.00112742 0.0588052" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00160261 -0.00112742 0.0588052 0.00641045 -0.00450966 0.0823927" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00641045 -0.00450966 0.0823927 0.0144235 -0.0101467 0.10598" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.041073 0.00611475 0.555572" xyaxes="-0.997662 -0.0683428 0 -0.00404361 0.0590283 0.998248" fovy="69.4"/>
  </worldbody>
</mujoco>
