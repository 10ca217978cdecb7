<mujoco model="hard-v1-133">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.309003" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.309003 -0.0592892 -0.567747 0.439896" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0592892 -0.567747 0.439896 -0.158372 -0.527688 0.499577" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.158372 -0.527688 0.499577 -0.236381 -0.520497 0.530852" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.158372 -0.527688 0.499577 -0.195168 -0.487435 0.569651" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.158372 -0.527688 0.499577 -0.229806 -0.462009 0.506172" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0592892 -0.567747 0.439896 -0.0384985 -0.607279 0.558044" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0384985 -0.607279 0.558044 -0.0658361 -0.580102 0.636033" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0384985 -0.607279 0.558044 -0.0543136 -0.65785 0.629947" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.309003 0.00225726 -0.638995 0.516196" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.00225726 -0.638995 0.516196 -0.0231307 -0.61277 0.680988" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0231307 -0.61277 0.680988 -0.0706147 -0.557129 0.765394" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0231307 -0.61277 0.680988 0.00117559 -0.591348 0.802404" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0231307 -0.61277 0.680988 -0.0564396 -0.62277 0.782346" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.00225726 -0.638995 0.516196 -0.0718356 -0.630348 0.696739" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0718356 -0.630348 0.696739 -0.0796616 -0.591309 0.840477" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0718356 -0.630348 0.696739 -0.148314 -0.630914 0.798716" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00225726 -0.638995 0.516196 -0.0822435 -0.630131 0.641538" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0822435 -0.630131 0.641538 -0.116142 -0.595232 0.744183" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0822435 -0.630131 0.641538 -0.114551 -0.661602 0.74882" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0822435 -0.630131 0.641538 -0.0952969 -0.645821 0.755791" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.309003 0.0879786 -0.556846 0.434878" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0879786 -0.556846 0.434878 0.163595 -0.615368 0.46494" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.163595 -0.615368 0.46494 0.222752 -0.630523 0.451571" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.163595 -0.615368 0.46494 0.202957 -0.664679 0.48019" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0879786 -0.556846 0.434878 0.166274 -0.504356 0.500741" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.166274 -0.504356 0.500741 0.205117 -0.444253 0.520197" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.166274 -0.504356 0.500741 0.239383 -0.498869 0.556219" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.166274 -0.504356 0.500741 0.215614 -0.439895 0.521988" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.309003 0.0552213 -0.458749 0.446025" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0552213 -0.458749 0.446025 0.0552014 -0.394502 0.513591" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0552014 -0.394502 0.513591 0.0581398 -0.36444 0.565575" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0552014 -0.394502 0.513591 0.0534233 -0.340986 0.521322" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0552014 -0.394502 0.513591 0.0724475 -0.362793 0.570128" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0552213 -0.458749 0.446025 0.0369083 -0.382711 0.536606" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0369083 -0.382711 0.536606 0.029853 -0.339261 0.555526" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0369083 -0.382711 0.536606 0.0389547 -0.33949 0.554761" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0369083 -0.382711 0.536606 0.0230364 -0.339147 0.555148" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0552213 -0.458749 0.446025 0.0907526 -0.459303 0.553193" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0907526 -0.459303 0.553193 0.09762 -0.41099 0.614791" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0907526 -0.459303 0.553193 0.11825 -0.4885 0.627873" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.309003 -0.0702325 -0.423278 0.52391" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0702325 -0.423278 0.52391 -0.150369 -0.352906 0.577108" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.0702325 -0.423278 0.52391 -0.154671 -0.415691 0.647461" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.154671 -0.415691 0.647461 -0.185642 -0.378223 0.702385" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.154671 -0.415691 0.647461 -0.218988 -0.430192 0.723846" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="-0.0702325 -0.423278 0.52391 -0.129621 -0.349251 0.562377" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.0597728 -0.569833 0.746122 -0.0189489 -0.404058 0.659809" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0453193 0.0174565 0.001" pos="-0.0633522 -0.65572 0.776084" quat="0.763413 0.56701 -0.228823 0.208181" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.115187 0.0404758 0.001" pos="-0.147693 -0.70675 0.792773" quat="0.56906 -0.179361 -0.204832 -0.775915" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0785333 0.0254221 0.001" pos="-0.0082212 -0.653301 0.789113" quat="0.896883 -0.401347 -0.148852 -0.111193" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0886944 0.0379529 0.001" pos="0.0844692 -0.530225 0.798603" quat="0.949437 0.0383879 0.025161 0.310586" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.122043 0.0464373 0.001" pos="-0.0883567 -0.229094 0.517434" quat="0.7965 0.0528906 0.231933 0.555875" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0571699 0.0215188 0.001" pos="-0.0703825 -0.52772 0.808933" quat="0.734448 -0.116363 -0.09079 0.662422" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102386 0.0428567 0.001" pos="-0.307185 -0.47128 0.451204" quat="0.33987 -0.287921 0.276922 0.851413" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0847915 0.0314838 0.001" pos="0.0774797 -0.282472 0.494929" quat="0.696596 -0.492775 0.0268171 0.520775" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.110879 0.0477311 0.001" pos="-0.0112268 -0.733981 0.813937" quat="0.802128 -0.164831 -0.0736393 -0.569208" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0934211 0.028221 0.001" pos="-0.0446054 -0.675141 0.850054" quat="0.527094 -0.13136 -0.278345 -0.792111" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0590352 0.0241477 0.001" pos="0.13089 -0.532349 0.558262" quat="0.83454 0.144305 0.0423811 -0.530022" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0463867 0.0169152 0.001" pos="0.274941 -0.635715 0.483473" quat="0.866394 -0.417663 -0.224264 -0.156922" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0577147 0.018823 0.001" pos="0.00706827 -0.666192 0.668027" quat="0.952268 0.12353 -0.278107 -0.0241589" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0882278 0.0396054 0.001" pos="-0.143563 -0.697665 0.604604" quat="0.242784 -0.0110662 0.384358 -0.890619" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.105252 0.0319856 0.001" pos="-0.126349 -0.511237 0.65965" quat="0.869604 -0.0793873 -0.470479 -0.12703" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0969675 0.0406209 0.001" pos="-0.203537 -0.659718 0.768712" quat="0.279321 -0.169088 0.139879 -0.934785" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0486254 0.0187357 0.001" pos="-0.16107 -0.703837 0.738798" quat="0.347053 0.118257 -0.0886411 -0.926128" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0881986 0.0297861 0.001" pos="-0.20278 -0.414645 0.518611" quat="0.155855 0.100825 0.315025 -0.930754" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0939367 0.0375828 0.001" pos="0.0120515 -0.474843 0.638181" quat="-0.063946 -0.323792 0.299217 -0.895287" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0640657 0.0251468 0.001" pos="0.258275 -0.438951 0.466807" quat="0.93396 0.0429689 0.344955 0.0829331" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.073854 0.0325666 0.001" pos="-0.296103 -0.49279 0.466477" quat="0.0978532 0.235824 -0.0944915 -0.962228" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0573957 0.0243047 0.001" pos="-0.0681961 -0.487077 0.747284" quat="0.715977 -0.0638843 0.113499 0.685867" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11114 0.0351003 0.001" pos="0.0288142 -0.514498 0.687499" quat="0.870467 0.342733 -0.10107 0.338534" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.11575 0.0494477 0.001" pos="-0.0954265 -0.24435 0.600101" quat="0.806635 -0.105015 -0.219002 0.538842" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0705478 0.0303331 0.001" pos="-0.118231 -0.726526 0.753669" quat="0.569446 -0.189633 0.192265 -0.776405" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.043159 0.0172762 0.001" pos="0.0562364 -0.480659 0.618968" quat="0.0246919 -0.320763 0.17046 -0.931367" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0903464 0.0387301 0.001" pos="-0.0909144 -0.286156 0.607969" quat="0.817655 -0.0419217 -0.295214 0.492476" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.115859 0.0376084 0.001" pos="0.0207613 -0.470572 0.709496" quat="0.111477 0.354086 -0.127017 0.919817" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0633592 0.0241198 0.001" pos="-0.172314 -0.65051 0.759979" quat="0.0434269 -0.0538536 -0.154804 -0.98552" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0642567 0.0242255 0.001" pos="-0.0623399 -0.631305 0.783237" quat="0.825648 -0.35487 -0.264673 -0.349744" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0561059 0.0204288 0.001" pos="-0.0982013 -0.566267 0.793272" quat="0.454014 -0.0145959 -0.197143 0.868788" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.07162 0.0215136 0.001" pos="-0.129168 -0.633781 0.627839" quat="0.281614 -0.0671138 -0.118442 -0.949821" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0799373 0.0285484 0.001" pos="0.27676 -0.568845 0.514047" quat="0.889709 0.182545 0.0553183 -0.414771" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0786852 0.0323155 0.001" pos="0.168434 -0.439683 0.666936" quat="0.842219 0.412609 -0.347011 0.00190786" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0641533 0.0205234 0.001" pos="0.17083 -0.418504 0.640176" quat="0.975844 0.11206 -0.187273 -0.0100454" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0413158 0.0176991 0.001" pos="0.230029 -0.425675 0.573211" quat="0.799218 0.0014395 -0.574509 0.176602" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100365 0.0442727 0.001" pos="0.30469 -0.56621 0.471799" quat="0.943358 0.171542 -0.0261244 0.282784" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0585962 0.0216997 0.001" pos="0.057283 -0.297379 0.505731" quat="0.785155 -0.242856 0.232783 0.519967" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.110987 0.0486773 0.001" pos="-0.283737 -0.563333 0.61364" quat="0.296687 -0.231266 0.085836 -0.922564" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101238 0.0371418 0.001" pos="0.12209 -0.283332 0.598835" quat="0.90333 -0.284169 -0.263895 0.18331" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0402362 0.0179585 0.001" pos="-0.0649342 -0.68943 0.745728" quat="0.674243 0.546783 -0.390035 -0.30708" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0668824 0.0256679 0.001" pos="-0.0757829 -0.546056 0.767618" quat="0.549529 0.103692 -0.0632795 0.826596" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0934963 0.0343857 0.001" pos="0.0880347 -0.533758 0.783874" quat="0.810186 -0.508644 -0.144782 0.252821" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0872854 0.036751 0.001" pos="-0.0137673 -0.739467 0.59149" quat="0.783572 0.260014 -0.0431628 -0.562623" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0581869 0.0199044 0.001" pos="-0.104784 -0.57495 0.753419" quat="0.633467 0.105238 -0.165479 0.748506" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0571383 0.0217633 0.001" pos="0.180918 -0.458734 0.621997" quat="0.96057 -0.210918 -0.0854729 0.15973" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0834303 0.0287857 0.001" pos="-0.27839 -0.604944 0.546955" quat="0.491969 -0.118052 0.0157113 -0.862429" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0978076 0.0298826 0.001" pos="-0.199862 -0.318476 0.487811" quat="0.227785 -0.40253 -0.0231103 0.886312" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0909928 0.0389796 0.001" pos="-0.159798 -0.311279 0.474216" quat="0.400093 -0.365012 0.187735 0.819419" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0945271 0.0385418 0.001" pos="0.169024 -0.33393 0.583817" quat="0.847401 -0.328447 0.00518092 0.417142" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0739853 0.0279696 0.001" pos="0.0870898 -0.295215 0.523062" quat="0.813319 0.0860503 0.214782 0.533832" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0769573 0.0283686 0.001" pos="-0.15903 -0.631758 0.839348" quat="0.181297 -0.163069 -0.00448235 -0.969804" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0654993 0.0241671 0.001" pos="-0.0490553 -0.511235 0.694691" quat="0.686005 0.000145439 0.217155 0.694435" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.116985 0.0428181 0.001" pos="0.237403 -0.690917 0.339483" quat="0.535623 0.54768 0.173012 -0.619049" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0658828 0.0224679 0.001" pos="0.00927132 -0.70028 0.617579" quat="0.931215 -0.0567983 -0.00668335 -0.359956" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0845207 0.0305573 0.001" pos="0.198177 -0.372354 0.451737" quat="0.53412 -0.424085 0.0656084 0.728398" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0713439 0.0276481 0.001" pos="-0.135762 -0.651181 0.769321" quat="0.157165 0.0802794 -0.196907 -0.964408" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117216 0.0460293 0.001" pos="-0.151879 -0.739103 0.593685" quat="0.33338 0.139482 0.0152957 -0.932292" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0573747 0.0228253 0.001" pos="0.140972 -0.549801 0.601811" quat="0.818645 -0.119176 0.205138 -0.523006" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0998794 0.0423652 0.001" pos="0.0263005 -0.565237 0.828005" quat="0.894282 -0.17837 -0.359056 0.198806" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0883063 0.0317737 0.001" pos="-0.0880924 -0.716005 0.763964" quat="0.534025 -0.158941 0.199359 -0.806109" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0483309 0.0205861 0.001" pos="0.176095 -0.484453 0.575222" quat="0.62943 0.170295 -0.640995 0.404899" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0589551 0.0194874 0.001" pos="-0.103359 -0.664141 0.825699" quat="0.460205 -0.330783 0.0658245 -0.821256" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0486125 0.0213489 0.001" pos="0.0727481 -0.44214 0.660425" quat="0.307413 -0.465485 -0.117475 -0.821596" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0607804 0.0211068 0.001" pos="-0.0530175 -0.690271 0.782502" quat="0.92992 -0.203094 -0.185697 -0.243965" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0917775 0.0355514 0.001" pos="0.252998 -0.676621 0.570906" quat="0.854614 -0.125815 -0.479844 -0.153479" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0449434 0.015 0.001" pos="-0.23769 -0.517612 0.537476" quat="0.100682 0.0350865 -0.206992 -0.972515" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0998258 0.0340212 0.001" pos="-0.218704 -0.383163 0.428017" quat="0.67715 -0.251039 0.261527 0.640352" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0675317 0.0230976 0.001" pos="-0.130837 -0.593434 0.771308" quat="0.174596 -0.0140197 -0.0202219 0.984333" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0900045 0.0403257 0.001" pos="0.174249 -0.371433 0.458129" quat="0.617359 -0.0782652 0.363028 0.693508" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.111102 0.0367211 0.001" pos="-0.236646 -0.514107 0.642412" quat="0.107756 0.614565 -0.0786534 0.777504" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.123793 0.0494069 0.001" pos="0.0952951 -0.531892 0.6954" quat="0.940259 0.172835 0.0646862 0.286108" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.109353 0.0350775 0.001" pos="-0.12831 -0.476921 0.836963" quat="0.546065 0.0787895 0.144398 0.821434" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0966644 0.0329618 0.001" pos="-0.14168 -0.692181 0.782249" quat="0.575031 -0.163246 -0.227409 -0.768749" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0798591 0.0304203 0.001" pos="-0.22622 -0.523213 0.736969" quat="0.670228 -0.0752832 -0.0327733 -0.7376" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.119106 0.0390188 0.001" pos="0.134702 -0.257883 0.538204" quat="0.864408 0.19572 0.210413 0.412576" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0981592 0.0343164 0.001" pos="-0.180597 -0.359112 0.660946" quat="0.0960065 -0.507238 -0.095475 -0.851103" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.106062 0.0356588 0.001" pos="0.184971 -0.410778 0.594565" quat="0.606709 0.3553 -0.125082 0.700015" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0689046 0.0276286 0.001" pos="-0.210158 -0.570512 0.570605" quat="0.407087 -0.311373 -0.0506859 -0.85718" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.118794 0.0433132 0.001" pos="0.0553464 -0.60454 0.64339" quat="0.513916 0.0702901 -0.24662 -0.818613" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115643 0.0453988 0.001" pos="0.200201 -0.381869 0.628113" quat="0.547534 0.420096 -0.247873 0.679916" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.086906 0.0278001 0.001" pos="-0.0403789 -0.613249 0.809413" quat="0.856842 -0.368824 -0.282871 -0.223102" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.118746 0.0411921 0.001" pos="-0.12295 -0.69095 0.666091" quat="0.421914 -0.272803 0.0610948 -0.862459" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0674253 0.0237932 0.001" pos="-0.151412 -0.519561 0.624143" quat="0.825943 0.174061 -0.533547 -0.0533723" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0491592 0.0197002 0.001" pos="-0.125139 -0.303809 0.554887" quat="0.762529 0.00285855 0.129214 0.633913" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0960015 0.0385378 0.001" pos="0.0138185 -0.544663 0.802013" quat="0.840244 0.226415 -0.198296 0.451004" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102587 0.035401 0.001" pos="0.157083 -0.585208 0.581382" quat="0.828693 -0.106236 0.196527 -0.513185" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106218 0.0365039 0.001" pos="-0.210523 -0.587542 0.700304" quat="0.181925 -0.171913 -0.0083527 0.968132" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105519 0.0337163 0.001" pos="-0.261713 -0.40955 0.538074" quat="0.568425 -0.0756018 -0.204818 0.793238" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0509562 0.0209367 0.001" pos="0.101833 -0.307439 0.549572" quat="0.849986 -0.0170922 0.173338 0.497178" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0785226 0.0298644 0.001" pos="0.0786616 -0.287409 0.51111" quat="0.857551 -0.17266 0.130429 0.466672" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.115609 0.0492757 0.001" pos="-0.071921 -0.654249 0.895" quat="0.851449 -0.16476 -0.458536 -0.193996" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0892948 0.0333517 0.001" pos="-0.212958 -0.389008 0.510572" quat="-0.0116398 0.233164 -0.241534 -0.941892" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0792993 0.0250046 0.001" pos="0.248525 -0.693036 0.403906" quat="0.853996 -0.147541 0.487596 -0.105703" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0862614 0.0303411 0.001" pos="-0.220892 -0.528802 0.746786" quat="0.695618 0.0819559 -0.241944 -0.671463" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104712 0.0462842 0.001" pos="-0.230529 -0.563795 0.72811" quat="0.140133 -0.0510304 0.121719 0.981297" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0706447 0.0292668 0.001" pos="-0.107115 -0.558886 0.766381" quat="0.394204 -0.0152103 -0.172934 0.902478" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0856498 0.0269471 0.001" pos="-0.156534 -0.559345 0.749317" quat="0.291532 -0.0846947 -0.340435 0.88991" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.112604 0.0493384 0.001" pos="-0.00170758 -0.436797 0.681487" quat="0.0389433 -0.33966 0.0641112 -0.937552" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.102853 0.0436588 0.001" pos="-0.0475514 -0.749024 0.698736" quat="0.827171 0.124383 -0.161364 -0.523716" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.054394 0.0204041 0.001" pos="-0.0308332 -0.533578 0.782173" quat="0.557527 0.0684742 -0.0506582 0.825778" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0897423 0.0361373 0.001" pos="-0.0956805 -0.487861 0.836901" quat="0.646051 -0.0784249 -0.0653979 0.756433" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0809257 0.0344437 0.001" pos="-0.0102733 -0.614315 0.697812" quat="0.829552 0.170875 -0.428442 0.314774" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.121182 0.0425576 0.001" pos="0.0176714 -0.762316 0.593183" quat="0.827459 -0.257627 0.228492 -0.443544" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120354 0.05 0.001" pos="-0.0228004 -0.606057 0.826997" quat="0.9084 -0.0616451 -0.367142 0.190304" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0782252 0.0345278 0.001" pos="-0.225806 -0.411643 0.4328" quat="0.5929 -0.351376 0.254419 0.678436" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.104927 0.0395205 0.001" pos="0.0329678 -0.464983 0.706194" quat="0.11737 0.372232 -0.0490085 0.919383" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.110841 0.0372534 0.001" pos="-0.171078 -0.569911 0.571534" quat="0.0976152 -0.0817258 -0.117498 0.984879" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0957415 0.0309167 0.001" pos="0.0322493 -0.444603 0.695691" quat="0.126225 -0.436476 0.0650916 -0.888436" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.104212 0.0356781 0.001" pos="-0.233151 -0.711207 0.774901" quat="0.373626 0.0676597 0.10081 -0.919599" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0443787 0.0160023 0.001" pos="-0.0954588 -0.704877 0.761975" quat="0.670764 0.220708 -0.290156 -0.645889" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.104467 0.0325931 0.001" pos="-0.209329 -0.6797 0.766798" quat="0.0955596 -0.116675 0.533815 -0.832044" material="leaf"/>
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
    <body name="avocado" pos="0.00505117 -0.385333 0.572932" quat="0.997427 0.0433229 -0.0571238 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0195716 0.0195716 0.0312198" pos="0 0 -0.00148684" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018429 0.018429 0.0307513" pos="0 0 0.00195529" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0307066 -0.00153898 -0.00122528 0.0505834" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00153898 -0.00122528 0.0505834 -0.00615592 -0.00490111 0.0704601" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00615592 -0.00490111 0.0704601 -0.0138508 -0.0110275 0.0903369" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0453054 -0.0489459 0.568641" xyaxes="-0.992916 0.118819 0 0.0015049 0.0125758 0.99992" fovy="69.4"/>
  </worldbody>
</mujoco>
