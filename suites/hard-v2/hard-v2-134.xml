<mujoco model="hard-v2-134">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.311416" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.311416 -0.036138 -0.438894 0.598243" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.036138 -0.438894 0.598243 -0.037951 -0.333471 0.692028" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="-0.036138 -0.438894 0.598243 -0.0421723 -0.33737 0.708373" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.012" fromto="0.01 -0.5 0.311416 -0.054283 -0.520245 0.450402" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.054283 -0.520245 0.450402 -0.0890545 -0.447919 0.543495" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.0890545 -0.447919 0.543495 -0.131574 -0.433112 0.603384" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0890545 -0.447919 0.543495 -0.102215 -0.42012 0.618307" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.054283 -0.520245 0.450402 -0.0640381 -0.461396 0.55781" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0640381 -0.461396 0.55781 -0.0425242 -0.402687 0.627219" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0640381 -0.461396 0.55781 -0.0389741 -0.392005 0.615566" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.054283 -0.520245 0.450402 -0.0608857 -0.463962 0.530857" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0608857 -0.463962 0.530857 -0.0907891 -0.426473 0.569564" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0608857 -0.463962 0.530857 -0.0475346 -0.42916 0.592709" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0608857 -0.463962 0.530857 -0.0898788 -0.414883 0.550367" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.311416 -0.00334776 -0.58882 0.439982" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.00334776 -0.58882 0.439982 -0.00402329 -0.671018 0.48715" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.00402329 -0.671018 0.48715 0.0163684 -0.715184 0.532381" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.00402329 -0.671018 0.48715 -0.0337747 -0.715894 0.531314" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.00402329 -0.671018 0.48715 -0.0389891 -0.712689 0.533631" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.00334776 -0.58882 0.439982 -0.0369588 -0.693394 0.490806" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0369588 -0.693394 0.490806 -0.0646091 -0.742143 0.53821" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0369588 -0.693394 0.490806 -0.0498246 -0.783605 0.476909" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0369588 -0.693394 0.490806 -0.0871031 -0.750412 0.550029" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.311416 0.0641356 -0.599766 0.472527" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0641356 -0.599766 0.472527 0.0695519 -0.673075 0.568223" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0695519 -0.673075 0.568223 0.0697699 -0.744163 0.611753" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0695519 -0.673075 0.568223 0.110961 -0.693703 0.635728" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0641356 -0.599766 0.472527 0.0896018 -0.600778 0.624938" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0896018 -0.600778 0.624938 0.110589 -0.649632 0.730603" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0896018 -0.600778 0.624938 0.119825 -0.535684 0.718504" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.311416 0.117106 -0.511288 0.547622" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.117106 -0.511288 0.547622 0.118399 -0.468022 0.702324" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.118399 -0.468022 0.702324 0.155655 -0.416758 0.784984" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.118399 -0.468022 0.702324 0.087565 -0.429342 0.79525" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.118399 -0.468022 0.702324 0.160887 -0.422759 0.789426" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.117106 -0.511288 0.547622 0.23028 -0.572616 0.67109" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.23028 -0.572616 0.67109 0.265141 -0.552793 0.787639" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.23028 -0.572616 0.67109 0.316074 -0.637882 0.716668" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.23028 -0.572616 0.67109 0.296719 -0.642948 0.732362" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.117106 -0.511288 0.547622 0.125116 -0.504639 0.710114" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.125116 -0.504639 0.710114 0.0961061 -0.527163 0.823643" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.125116 -0.504639 0.710114 0.129893 -0.440371 0.797203" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.125116 -0.504639 0.710114 0.0934062 -0.522731 0.809044" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="-0.0372192 -0.376025 0.654172 0.035768 -0.378973 0.658897" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0526583 0.020122 0.001" pos="0.22135 -0.5869 0.825477" quat="0.210493 -0.368366 0.170448 -0.889352" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.12258 0.0470788 0.001" pos="0.102753 -0.846441 0.525849" quat="0.736699 0.27775 0.204486 -0.581648" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0481242 0.0211555 0.001" pos="0.329025 -0.676631 0.671485" quat="0.724657 0.350806 0.188135 -0.562506" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0455737 0.015 0.001" pos="0.0389854 -0.496668 0.811619" quat="0.188892 0.115244 0.399938 0.889431" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.108713 0.0391648 0.001" pos="0.0475835 -0.257121 0.68408" quat="0.85028 -0.373185 -0.0565983 0.366815" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0745252 0.0321153 0.001" pos="0.262186 -0.468996 0.76299" quat="0.706195 0.191346 0.130847 0.668995" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0571645 0.0251179 0.001" pos="-0.0579779 -0.423944 0.667496" quat="0.246945 -0.603219 -0.192846 -0.733454" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0739446 0.0304599 0.001" pos="-0.025997 -0.793439 0.399312" quat="0.528797 0.580995 0.226562 -0.575749" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0746435 0.0330411 0.001" pos="-0.195032 -0.398014 0.55571" quat="0.108704 -0.277203 -0.447686 0.84316" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.109848 0.0346135 0.001" pos="0.251095 -0.738571 0.681889" quat="0.6359 -0.0205065 0.214861 -0.740976" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0834204 0.0374658 0.001" pos="-0.0356612 -0.789261 0.388128" quat="0.586796 0.457235 0.368247 -0.557674" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0673888 0.0224004 0.001" pos="0.105478 -0.371247 0.726536" quat="0.573325 0.0911435 0.196626 0.790145" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.112002 0.0423501 0.001" pos="-0.0598635 -0.23263 0.643131" quat="0.633779 -0.164483 0.167305 0.737075" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0655664 0.029195 0.001" pos="0.16118 -0.730734 0.588811" quat="0.912732 -0.233997 0.242253 -0.231255" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116596 0.0417891 0.001" pos="0.233415 -0.350088 0.709638" quat="0.910233 0.108974 0.242918 0.31716" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0532507 0.0184782 0.001" pos="-0.0541237 -0.333121 0.584562" quat="0.568718 -0.256077 0.0480888 0.780175" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0790863 0.034809 0.001" pos="-0.0428176 -0.812926 0.387783" quat="0.614895 0.398925 0.426398 -0.530045" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0577707 0.0198769 0.001" pos="0.10105 -0.38391 0.820126" quat="0.312011 0.16573 -0.303903 0.884774" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0411911 0.015 0.001" pos="0.0408483 -0.413683 0.772064" quat="0.187423 -0.101309 -0.0523089 0.97564" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0445377 0.0171242 0.001" pos="0.137023 -0.363402 0.772182" quat="0.492121 -0.350569 -0.378273 0.701305" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0439207 0.015 0.001" pos="0.181269 -0.467329 0.793402" quat="0.863848 -0.45083 -0.172216 -0.144429" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.043886 0.0183033 0.001" pos="0.0772617 -0.787364 0.573068" quat="0.688817 0.29862 0.194164 -0.631393" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.070446 0.0294683 0.001" pos="0.164593 -0.538987 0.851679" quat="0.916396 0.266435 -0.297991 -0.0207627" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0677071 0.0292842 0.001" pos="0.108683 -0.475896 0.812257" quat="0.423414 -0.396203 -0.31715 -0.75044" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.122728 0.0449685 0.001" pos="0.212871 -0.504415 0.887442" quat="0.932178 0.212408 -0.257976 0.139194" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.102648 0.0398338 0.001" pos="-0.0759481 -0.457357 0.704176" quat="0.854567 0.0782481 -0.508043 -0.0740562" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0430151 0.015 0.001" pos="0.0171369 -0.751207 0.603935" quat="0.200069 0.0825574 -0.472482 -0.854352" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123543 0.0431417 0.001" pos="0.00801641 -0.46319 0.683699" quat="0.933169 0.138679 -0.315515 -0.102051" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0771485 0.0332754 0.001" pos="-0.0877251 -0.383681 0.736757" quat="0.076473 -0.469936 0.036271 -0.878633" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0952211 0.0298447 0.001" pos="-0.124614 -0.342511 0.664196" quat="0.241738 0.230375 -0.0143777 0.942488" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.045424 0.019774 0.001" pos="0.361799 -0.605504 0.73066" quat="0.874728 -0.390991 -0.231657 0.168262" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101792 0.0309822 0.001" pos="0.303868 -0.58414 0.796933" quat="0.792099 0.219573 -0.526362 0.217508" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0483923 0.0158169 0.001" pos="0.143581 -0.642457 0.645302" quat="0.887664 0.0109832 -0.136155 0.439766" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.103281 0.0416426 0.001" pos="-0.0238202 -0.466254 0.810128" quat="0.147124 -0.0866351 0.14631 -0.974393" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.12063 0.05 0.001" pos="0.187701 -0.445546 0.866578" quat="0.840505 0.314999 -0.187822 0.398811" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.106021 0.0347181 0.001" pos="0.0418898 -0.741551 0.727965" quat="-0.308499 0.538213 0.390443 0.680227" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0624255 0.0253567 0.001" pos="-0.0907511 -0.331607 0.62535" quat="0.358816 -0.15761 0.0122225 0.919924" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.109203 0.0352392 0.001" pos="0.101654 -0.56162 0.817783" quat="0.561006 0.386395 -0.129276 0.720596" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0400639 0.015 0.001" pos="-0.000927514 -0.759673 0.469892" quat="0.822575 0.439288 -0.0174603 -0.360682" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0712916 0.0302989 0.001" pos="0.0591501 -0.713678 0.715978" quat="0.462377 0.082588 -0.174585 -0.865394" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0452916 0.0160097 0.001" pos="-0.0425039 -0.297534 0.665867" quat="0.617715 -0.329985 -0.0111947 0.713732" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.122512 0.045464 0.001" pos="-0.120369 -0.299056 0.626045" quat="0.730097 -0.00215989 -0.129692 0.67092" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.048823 0.0180251 0.001" pos="-0.0876648 -0.357635 0.629675" quat="0.378949 0.0525219 0.0768367 0.920725" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0685878 0.0268641 0.001" pos="0.296155 -0.714731 0.742832" quat="0.61447 -0.0572296 -0.183426 -0.765184" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111375 0.0442147 0.001" pos="-0.0556401 -0.425174 0.782066" quat="0.573522 -0.329837 -0.449357 -0.600298" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.113964 0.0450807 0.001" pos="0.17387 -0.366554 0.701776" quat="0.804195 0.186401 0.319206 0.465438" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.120277 0.0492765 0.001" pos="0.0827548 -0.420211 0.646432" quat="0.702771 -0.690529 -0.08408 -0.149038" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0586782 0.0247535 0.001" pos="0.222967 -0.419329 0.762643" quat="0.844131 -0.530579 0.0404567 0.0655185" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0881747 0.0380844 0.001" pos="0.192447 -0.683882 0.578462" quat="0.964852 0.222889 0.136672 -0.0265039" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0523626 0.0229086 0.001" pos="0.142658 -0.573217 0.809261" quat="0.871017 0.160385 -0.22675 -0.405205" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0516766 0.01683 0.001" pos="0.271012 -0.70425 0.736862" quat="0.544564 -0.106165 0.0980956 -0.826169" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.108498 0.0347391 0.001" pos="0.269562 -0.73421 0.664846" quat="0.687488 -0.05356 0.333067 -0.643084" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0976728 0.0383566 0.001" pos="-0.0147079 -0.546991 0.819402" quat="0.0693981 0.0578457 -0.466955 -0.879654" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0810509 0.0325478 0.001" pos="-0.197674 -0.41159 0.624682" quat="0.0249298 0.0496097 0.44624 0.893189" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.092315 0.0304896 0.001" pos="-0.00780922 -0.379523 0.595061" quat="0.872349 0.198959 -0.169631 0.413096" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106756 0.043864 0.001" pos="-0.0849165 -0.813418 0.36553" quat="0.570327 0.170237 0.674859 -0.436247" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.048189 0.0178278 0.001" pos="0.073367 -0.583904 0.725336" quat="0.114877 -0.484005 0.0710855 -0.864575" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0797716 0.0298717 0.001" pos="-0.162186 -0.351273 0.575116" quat="0.510673 -0.18201 -0.126967 0.830641" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.103971 0.0402771 0.001" pos="0.330394 -0.715048 0.634239" quat="0.763623 0.191118 0.274012 -0.552513" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0854644 0.0368275 0.001" pos="-0.133017 -0.395037 0.651037" quat="0.0524631 0.293239 0.33384 0.89432" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0869267 0.0309538 0.001" pos="0.049141 -0.367693 0.603548" quat="0.9756 0.0450724 0.113673 0.182351" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0423899 0.0178327 0.001" pos="0.0718497 -0.599573 0.724495" quat="0.394838 0.29337 -0.261619 0.830417" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0705923 0.0223245 0.001" pos="-0.190189 -0.377172 0.575797" quat="0.382424 -0.106502 0.170232 0.901904" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0669126 0.0218164 0.001" pos="0.197513 -0.543334 0.708504" quat="0.893225 -0.449193 -0.0193599 -0.000745482" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.109847 0.0378371 0.001" pos="0.19893 -0.574222 0.876551" quat="0.937547 -0.181126 -0.180439 -0.235882" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0850644 0.0336723 0.001" pos="0.0468883 -0.425979 0.665634" quat="0.912927 0.336658 -0.226477 -0.0439701" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0434764 0.015 0.001" pos="0.0175952 -0.728944 0.522671" quat="0.842006 -0.279594 -0.0468014 -0.458981" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0781374 0.0251589 0.001" pos="-0.0489692 -0.357653 0.781294" quat="0.0231565 -0.663561 0.170228 -0.728129" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0656086 0.0197528 0.001" pos="-0.13014 -0.700618 0.493028" quat="0.0605536 -0.0913473 0.028906 0.993556" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0768813 0.0271411 0.001" pos="0.186094 -0.708216 0.59029" quat="0.739504 -0.643739 0.194873 0.0275393" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116019 0.0384685 0.001" pos="0.296101 -0.765125 0.699776" quat="0.56445 -0.33635 0.461779 -0.59584" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101815 0.0313524 0.001" pos="-0.237828 -0.411612 0.559942" quat="0.128642 -0.168512 0.185805 0.959443" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0917916 0.0307294 0.001" pos="0.0511012 -0.331296 0.760022" quat="0.967247 0.0337761 -0.248679 0.038083" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0753437 0.0261532 0.001" pos="0.243751 -0.39692 0.764369" quat="0.941595 0.268338 0.176245 0.101646" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.085729 0.0376561 0.001" pos="0.115825 -0.492573 0.868391" quat="0.755364 -0.264007 -0.298898 -0.519986" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.041607 0.0184891 0.001" pos="-0.120382 -0.713258 0.520577" quat="0.112766 0.0172282 0.422503 0.899154" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0427836 0.0161135 0.001" pos="0.160228 -0.548138 0.666" quat="0.959146 -0.222617 0.0476471 0.167959" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0860759 0.0304975 0.001" pos="0.080019 -0.358188 0.799671" quat="0.320139 0.237441 0.206899 0.89349" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0530784 0.0196638 0.001" pos="0.126941 -0.748714 0.603212" quat="0.837362 0.0269361 0.103371 -0.53611" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.118248 0.0378675 0.001" pos="-0.151449 -0.750133 0.473469" quat="0.23969 0.135971 0.447899 -0.850557" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0885872 0.0315171 0.001" pos="-0.0930519 -0.778389 0.473973" quat="0.437169 0.148176 0.354796 -0.813048" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.053564 0.0214613 0.001" pos="-0.161069 -0.449367 0.631176" quat="0.146333 -0.202131 0.299182 -0.920988" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0708971 0.0244763 0.001" pos="0.0536111 -0.795288 0.549119" quat="0.63398 -0.0651769 0.555346 -0.53424" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0511598 0.0229247 0.001" pos="-0.0845164 -0.459762 0.634879" quat="0.362245 -0.316879 -0.302253 -0.822806" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0770949 0.0268575 0.001" pos="0.175771 -0.510345 0.781577" quat="0.86393 0.0777017 -0.375688 -0.326261" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0777643 0.0257034 0.001" pos="0.332979 -0.614228 0.802772" quat="0.847841 -0.38316 0.0666801 -0.360427" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0786203 0.028213 0.001" pos="-0.0684212 -0.355217 0.543636" quat="0.575095 0.301938 0.491035 0.580503" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0904241 0.0354451 0.001" pos="0.183805 -0.348066 0.722572" quat="0.792223 0.240442 0.337603 0.447879" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0958197 0.0305633 0.001" pos="-0.0471095 -0.321979 0.56455" quat="0.708354 0.012367 0.191221 0.67935" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0941185 0.0376177 0.001" pos="0.364709 -0.597011 0.793786" quat="0.973078 -0.0967407 -0.00816387 -0.209029" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0952 0.0352222 0.001" pos="0.0238152 -0.629471 0.79547" quat="0.119965 0.303144 -0.0712906 0.942672" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0532785 0.0235021 0.001" pos="0.106591 -0.369254 0.775745" quat="0.759389 0.152963 0.155758 0.61292" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11583 0.040448 0.001" pos="0.348211 -0.48509 0.707772" quat="0.862521 0.388892 0.175388 0.272139" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124217 0.0467308 0.001" pos="0.0678045 -0.759614 0.660946" quat="0.618391 -0.0390783 0.147178 -0.770976" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0662626 0.0201969 0.001" pos="0.144352 -0.774508 0.622718" quat="0.959377 0.196201 -0.105702 -0.172999" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0861459 0.0285351 0.001" pos="-0.190761 -0.421049 0.554278" quat="0.0241332 -0.026869 0.270116 -0.96215" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0667535 0.0269352 0.001" pos="-0.0708246 -0.334938 0.572648" quat="0.470892 -0.335259 -0.154615 0.801222" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0779993 0.0316065 0.001" pos="0.0057637 -0.468708 0.806958" quat="0.223509 -0.0299865 -0.282587 -0.932357" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0596376 0.0265203 0.001" pos="0.0996577 -0.428367 0.822385" quat="0.232084 0.325862 -0.4531 0.796651" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.108448 0.037599 0.001" pos="0.00712736 -0.800071 0.530137" quat="0.4105 0.279524 0.0370054 -0.867171" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.110464 0.0371835 0.001" pos="-0.154457 -0.288225 0.702999" quat="0.188876 0.00506683 -0.205727 0.960196" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0860217 0.0315491 0.001" pos="0.363302 -0.576658 0.788222" quat="0.972058 -0.202346 0.0213967 -0.117056" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0423761 0.0177987 0.001" pos="0.118067 -0.399934 0.818091" quat="0.34853 0.129395 -0.491127 0.787768" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.111401 0.0368362 0.001" pos="0.101364 -0.531692 0.865109" quat="0.56946 -0.266866 -0.43809 -0.64232" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.108659 0.0467949 0.001" pos="0.0327503 -0.332988 0.74833" quat="0.497728 -0.0833855 0.0940271 0.85818" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0776403 0.0235449 0.001" pos="0.157795 -0.484666 0.855011" quat="0.69601 -0.121378 -0.461731 -0.536322" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.109156 0.0460303 0.001" pos="-0.00364845 -0.615624 0.745216" quat="0.0969354 0.270018 -0.194725 0.937964" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0500293 0.0177075 0.001" pos="-0.0345586 -0.278418 0.657583" quat="0.724408 0.0362871 0.393877 0.564603" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0418532 0.015 0.001" pos="-0.0571116 -0.756522 0.503101" quat="0.577452 0.0111631 0.435407 -0.69054" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0520976 0.0180649 0.001" pos="0.0180533 -0.354356 0.716799" quat="0.95235 -0.179736 -0.246167 -0.0112601" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0809863 0.0246813 0.001" pos="0.178287 -0.567152 0.83708" quat="0.930081 -0.174526 -0.159586 -0.281107" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0587847 0.0246563 0.001" pos="-0.174237 -0.490938 0.605397" quat="0.408233 0.122661 -0.380727 -0.820577" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0777078 0.0235005 0.001" pos="-0.0718149 -0.818383 0.535724" quat="0.340046 -0.487862 0.251089 -0.76375" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0966459 0.0316203 0.001" pos="0.0565602 -0.326074 0.751" quat="0.946581 0.165069 -0.264852 0.0811814" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0905416 0.0321398 0.001" pos="0.0506136 -0.428643 0.669535" quat="0.960009 -0.140072 -0.186171 -0.155251" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0572022 0.0191591 0.001" pos="-0.143082 -0.424401 0.524747" quat="0.065948 -0.236092 -0.209388 0.946609" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122832 0.05 0.001" pos="-0.204433 -0.320996 0.569931" quat="0.433908 -0.217762 -0.152358 0.860866" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.10894 0.0424557 0.001" pos="0.264346 -0.467132 0.800123" quat="0.966077 0.150623 -0.129188 -0.165284" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0867334 0.0383439 0.001" pos="-0.183629 -0.732643 0.53075" quat="0.0597716 -0.0873959 -0.138696 0.984659" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0944566 0.0405005 0.001" pos="-0.000413121 -0.339904 0.554818" quat="0.781107 -0.334146 -0.0420588 0.525784" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.063211 0.0265087 0.001" pos="0.0244033 -0.335961 0.749393" quat="0.948985 -0.158247 -0.270402 -0.0355988" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0623325 0.022006 0.001" pos="0.196308 -0.542369 0.727771" quat="0.921278 0.381784 -0.0720974 -0.0170421" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0731721 -0.346899 0.3" quat="0.960898 0 0 -0.276903" material="board"/>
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
    <body name="avocado" pos="0.0368279 -0.386899 0.536347" quat="0.996253 -0.0810417 -0.0302061 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223764 0.0223764 0.0277972" pos="0 0 -0.00171782" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0207039 0.0207039 0.027256" pos="0 0 0.00225906" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027515 0.00070629 -0.00133016 0.0590301" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00070629 -0.00133016 0.0590301 0.00282516 -0.00532065 0.0905452" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00282516 -0.00532065 0.0905452 0.00635661 -0.0119715 0.12206" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0751111 -0.100019 0.574476" xyaxes="-0.997425 0.0717235 0 -0.00977618 -0.135953 0.990667" fovy="69.4"/>
  </worldbody>
</mujoco>
