<mujoco model="hard-v2-219">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.262431" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.262431 -0.0634858 -0.645401 0.470221" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0634858 -0.645401 0.470221 -0.100057 -0.694655 0.66227" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.100057 -0.694655 0.66227 -0.189562 -0.728521 0.782514" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.100057 -0.694655 0.66227 -0.148187 -0.772755 0.762056" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0634858 -0.645401 0.470221 -0.110643 -0.674838 0.635538" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.110643 -0.674838 0.635538 -0.108553 -0.693242 0.761161" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.110643 -0.674838 0.635538 -0.138646 -0.733809 0.742401" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0634858 -0.645401 0.470221 -0.214933 -0.713246 0.5766" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.214933 -0.713246 0.5766 -0.261845 -0.749754 0.6958" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.214933 -0.713246 0.5766 -0.268406 -0.716694 0.688942" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.262431 0.0728346 -0.548892 0.390767" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.0069282" fromto="0.0728346 -0.548892 0.390767 0.0962597 -0.541337 0.486782" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.0962597 -0.541337 0.486782 0.127332 -0.546548 0.543439" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0962597 -0.541337 0.486782 0.150429 -0.536269 0.538471" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0728346 -0.548892 0.390767 0.158584 -0.544191 0.443226" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.158584 -0.544191 0.443226 0.194867 -0.5409 0.504379" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.158584 -0.544191 0.443226 0.233703 -0.538358 0.451109" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0728346 -0.548892 0.390767 0.081649 -0.632902 0.474805" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.081649 -0.632902 0.474805 0.0901584 -0.64325 0.5597" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.081649 -0.632902 0.474805 0.0920951 -0.652447 0.562393" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.081649 -0.632902 0.474805 0.0691284 -0.661597 0.547363" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.262431 0.0467784 -0.476096 0.414461" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0467784 -0.476096 0.414461 0.125852 -0.490581 0.510865" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.125852 -0.490581 0.510865 0.189724 -0.461264 0.559864" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.125852 -0.490581 0.510865 0.152325 -0.473704 0.583788" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.125852 -0.490581 0.510865 0.152386 -0.456359 0.595437" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0467784 -0.476096 0.414461 0.0305712 -0.469281 0.523851" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0305712 -0.469281 0.523851 0.0370448 -0.419924 0.570055" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0305712 -0.469281 0.523851 -0.016459 -0.449212 0.588557" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0305712 -0.469281 0.523851 0.0408809 -0.43209 0.582899" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.262431 -0.0719531 -0.467984 0.437255" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0719531 -0.467984 0.437255 -0.134074 -0.364492 0.525936" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.134074 -0.364492 0.525936 -0.14126 -0.307589 0.561052" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.134074 -0.364492 0.525936 -0.167332 -0.309918 0.538399" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0719531 -0.467984 0.437255 -0.120463 -0.363717 0.537925" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.120463 -0.363717 0.537925 -0.106884 -0.305143 0.57779" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.120463 -0.363717 0.537925 -0.177321 -0.340697 0.612146" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.120463 -0.363717 0.537925 -0.124867 -0.311896 0.61112" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.01 -0.5 0.262431 0.00888229 -0.404925 0.720796" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0957254 0.0378655 0.001" pos="-0.0668545 -0.838613 0.789955" quat="0.910444 0.160355 -0.221806 -0.310128" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0466526 0.0183346 0.001" pos="-0.181832 -0.688255 0.678404" quat="0.117073 -0.150717 -0.0859341 0.977851" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0642247 0.0262718 0.001" pos="-0.072025 -0.279237 0.578033" quat="0.958977 -0.112893 -0.159238 0.205577" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.121042 0.05 0.001" pos="-0.245847 -0.670129 0.793857" quat="0.282575 0.151425 -0.218929 0.92157" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0694652 0.0263723 0.001" pos="0.0128009 -0.488019 0.655021" quat="0.776441 -0.223043 -0.426307 -0.407006" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0628415 0.0266725 0.001" pos="-0.00341603 -0.684333 0.539512" quat="0.149055 0.0696727 -0.361073 -0.917908" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106207 0.035686 0.001" pos="0.249116 -0.640417 0.425325" quat="0.882474 0.0613933 0.0623392 -0.462152" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0430173 0.0153993 0.001" pos="-0.192428 -0.671633 0.743493" quat="0.409329 0.105686 0.0812256 0.902598" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0474086 0.0159717 0.001" pos="-0.104813 -0.772796 0.704822" quat="0.828125 -0.132974 0.136727 -0.527099" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0535649 0.0180629 0.001" pos="-0.0439753 -0.697762 0.708837" quat="0.977062 -0.155824 -0.0829512 -0.119115" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.109307 0.0396667 0.001" pos="0.146877 -0.424256 0.628111" quat="0.842571 -0.481509 -0.20001 -0.134978" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0728362 0.0286905 0.001" pos="0.242942 -0.479256 0.471283" quat="0.768398 -0.501862 -0.146454 0.36912" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0600311 0.0194429 0.001" pos="-0.101426 -0.311217 0.652376" quat="0.653064 -0.331482 -0.580146 -0.356452" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.100507 0.0438182 0.001" pos="-0.235026 -0.755939 0.688997" quat="0.195398 0.0497631 0.112322 -0.972999" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.115339 0.0385984 0.001" pos="0.0697154 -0.386015 0.633534" quat="0.418304 0.0901145 -0.27041 0.862426" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.045062 0.0171366 0.001" pos="0.103661 -0.468965 0.61749" quat="0.0178224 0.318143 0.0844371 0.944107" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119347 0.0382183 0.001" pos="0.179325 -0.549555 0.596029" quat="0.90821 -0.0837042 -0.182703 0.367108" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0911664 0.0326485 0.001" pos="-0.153876 -0.225915 0.561854" quat="0.548844 -0.241727 -0.0418471 0.799117" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0958916 0.0344601 0.001" pos="-0.310192 -0.658189 0.725481" quat="0.473654 0.189484 -0.055899 0.858267" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0852722 0.0372745 0.001" pos="0.178174 -0.448591 0.512431" quat="0.843482 -0.104458 -0.00636439 0.526864" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.112643 0.0388383 0.001" pos="-0.259359 -0.598052 0.730082" quat="0.720527 0.0713727 -0.190605 0.662885" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.119186 0.0399912 0.001" pos="-0.268455 -0.744694 0.727995" quat="0.0661256 -0.00491042 0.196808 -0.978197" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0727814 0.0287561 0.001" pos="0.201487 -0.622677 0.535592" quat="0.568348 -0.463343 0.213467 -0.645543" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0870764 0.0356031 0.001" pos="-0.214915 -0.67225 0.742314" quat="0.134269 0.24767 0.328804 0.901399" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0726745 0.0320001 0.001" pos="-0.067229 -0.248194 0.596208" quat="0.779745 0.469239 0.281238 0.304497" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0474813 0.015 0.001" pos="-0.239178 -0.690683 0.779271" quat="0.315041 -0.0608486 -0.0995436 0.94188" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.114117 0.0442867 0.001" pos="-0.281417 -0.593614 0.720441" quat="0.603516 0.276353 0.105569 0.740441" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.083267 0.0347249 0.001" pos="-0.258763 -0.332404 0.562798" quat="0.107195 -0.181209 0.236077 0.948652" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0929765 0.041561 0.001" pos="0.05548 -0.466259 0.627661" quat="0.00303193 0.312004 0.0343808 0.949454" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.04231 0.0155558 0.001" pos="-0.0986072 -0.279833 0.541703" quat="0.81692 -0.44089 -0.0539912 0.367889" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.063475 0.0254444 0.001" pos="0.133568 -0.580849 0.560466" quat="0.879338 -0.131473 -0.223405 0.399462" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0759429 0.0273621 0.001" pos="-0.184828 -0.410462 0.669394" quat="0.576728 -0.350162 -0.110587 -0.729755" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.101183 0.0411505 0.001" pos="-0.115862 -0.312436 0.705734" quat="0.871118 0.0293676 -0.464208 0.15749" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0783791 0.0245944 0.001" pos="0.241417 -0.460229 0.50062" quat="0.849437 0.171529 0.118206 0.484831" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0535833 0.0232933 0.001" pos="0.0585182 -0.702675 0.57129" quat="0.495155 -0.158055 0.08403 -0.850164" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.101284 0.0340781 0.001" pos="0.188751 -0.435884 0.508931" quat="0.820218 0.245514 0.215953 0.469393" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0459997 0.0155677 0.001" pos="-0.0492334 -0.698065 0.774536" quat="0.984958 0.126837 -0.11457 -0.0253809" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0486016 0.0166536 0.001" pos="-0.072572 -0.701521 0.722872" quat="0.913336 -0.258347 -0.304066 -0.0813482" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0559212 0.0228772 0.001" pos="-0.164343 -0.26554 0.582429" quat="0.30784 -0.0614168 -0.319255 0.894169" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0884668 0.0287164 0.001" pos="-0.168568 -0.245807 0.457197" quat="0.634041 -0.303348 0.313381 0.638565" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0677641 0.0236972 0.001" pos="-0.0636391 -0.503196 0.551232" quat="0.280834 -0.0363575 0.262041 -0.922575" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0860801 0.0290608 0.001" pos="0.165569 -0.629657 0.55266" quat="0.771774 -0.235018 -0.00495411 -0.590852" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.123034 0.05 0.001" pos="0.00719738 -0.760654 0.754429" quat="0.925357 -0.254294 -0.00487238 -0.281114" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0428102 0.015 0.001" pos="-0.293899 -0.732197 0.624405" quat="0.00592174 0.0646674 -0.192138 -0.979217" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0621335 0.0232643 0.001" pos="-0.0781012 -0.778199 0.759662" quat="0.92686 -0.181372 -0.0595455 -0.323248" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0401981 0.0166345 0.001" pos="-0.183693 -0.707647 0.715511" quat="0.0727146 0.0627584 -0.14129 0.985297" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0570007 0.019149 0.001" pos="0.108778 -0.426896 0.570685" quat="0.884896 -0.454295 -0.06219 0.081899" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0412464 0.015 0.001" pos="-0.055234 -0.681681 0.688498" quat="0.981154 0.154813 -0.115247 0.00938075" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.103921 0.0460261 0.001" pos="-0.260696 -0.301118 0.611529" quat="0.134178 0.299085 -0.280948 0.902005" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0936346 0.0367056 0.001" pos="-0.149712 -0.652501 0.805978" quat="0.65356 0.0535463 -0.513696 0.55327" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.122916 0.0384152 0.001" pos="-0.235771 -0.241955 0.544919" quat="0.442333 -0.162952 0.0318805 0.881347" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.075492 0.0304504 0.001" pos="0.115744 -0.574615 0.602038" quat="0.723837 0.326695 -0.0286352 0.60705" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0802983 0.0354253 0.001" pos="-0.148063 -0.80839 0.787692" quat="0.736646 -0.26964 0.00343026 -0.620189" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0494177 0.0150112 0.001" pos="0.0485071 -0.475972 0.595584" quat="0.754536 -0.396369 -0.405039 -0.330925" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.09227 0.0395984 0.001" pos="0.235679 -0.638075 0.513848" quat="0.830145 0.12054 -0.156168 -0.52148" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0864291 0.0352112 0.001" pos="-0.228164 -0.836391 0.658225" quat="0.762395 0.028804 -0.0611675 -0.643571" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.101101 0.0347541 0.001" pos="-0.220706 -0.681656 0.716939" quat="0.087501 0.171819 0.407269 0.892723" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0445733 0.016811 0.001" pos="-0.192589 -0.287738 0.489214" quat="0.372923 -0.385936 0.285051 0.794184" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0810867 0.0266729 0.001" pos="0.114512 -0.388658 0.590164" quat="0.564893 0.0947458 -0.0425819 0.8186" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0563999 0.0192948 0.001" pos="-0.265921 -0.648712 0.6464" quat="0.568877 -0.107276 -0.292948 0.760955" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.053935 0.0229773 0.001" pos="-0.102414 -0.345434 0.667005" quat="0.807577 -0.103324 -0.455924 -0.359551" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0985804 0.0394941 0.001" pos="0.250423 -0.458077 0.54142" quat="0.996489 0.00808423 0.0425648 0.0716384" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0988133 0.0366999 0.001" pos="-0.117098 -0.777269 0.844851" quat="0.84732 -0.194832 -0.339701 -0.358737" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.073847 0.0307049 0.001" pos="-0.123665 -0.609647 0.773433" quat="0.640059 0.0861852 -0.210653 0.73384" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0468501 0.0164031 0.001" pos="-0.320888 -0.718736 0.659578" quat="0.073412 0.0728288 0.550685 -0.828283" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0665978 0.0289786 0.001" pos="0.11573 -0.407914 0.588018" quat="0.99099 -0.00942632 -0.111763 0.0731998" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110277 0.0431878 0.001" pos="0.110177 -0.540168 0.608371" quat="0.712309 0.264743 -0.0803242 0.645038" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0678494 0.0210016 0.001" pos="-0.333083 -0.665305 0.682619" quat="0.331108 -0.0059956 0.0982445 0.938445" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0997365 0.0397585 0.001" pos="0.260488 -0.487067 0.596507" quat="0.977243 0.170024 -0.0654912 -0.108619" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.116476 0.0402421 0.001" pos="-0.270147 -0.686607 0.686609" quat="0.0405101 -0.177325 -0.346278 0.920329" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.114427 0.0423541 0.001" pos="-0.24186 -0.284057 0.641005" quat="0.0187789 0.460143 0.181666 0.868857" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.098529 0.0417753 0.001" pos="-0.199046 -0.443302 0.633005" quat="0.328324 -0.456166 0.385397 -0.731837" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0599643 0.0265121 0.001" pos="0.00714502 -0.484368 0.615676" quat="0.474973 -0.283025 -0.392766 -0.734868" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118291 0.0360112 0.001" pos="-0.0609507 -0.209999 0.562696" quat="0.800098 0.310116 0.313359 0.40679" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0660476 0.0253325 0.001" pos="0.228767 -0.525646 0.565727" quat="0.816719 0.411569 -0.280749 -0.291139" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0727363 0.0255226 0.001" pos="-0.100139 -0.781615 0.66277" quat="0.781752 -0.103206 0.181339 -0.587647" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0629997 0.0238187 0.001" pos="-0.196552 -0.285659 0.562984" quat="0.491752 0.0649667 0.396046 0.772727" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0611551 0.0213859 0.001" pos="0.14046 -0.689496 0.497837" quat="0.772193 -0.521537 0.201705 -0.301715" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0955594 0.0353114 0.001" pos="0.0391318 -0.358881 0.562672" quat="0.726851 0.236911 0.0543707 0.642343" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0641684 0.0268856 0.001" pos="0.240874 -0.560802 0.508022" quat="0.890753 -0.0212645 -0.429289 -0.147709" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0690464 0.022872 0.001" pos="0.177845 -0.465526 0.532632" quat="0.53984 0.356761 0.123508 0.752356" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0431679 0.015 0.001" pos="-0.289392 -0.664653 0.685055" quat="0.527117 -0.00303481 -0.10787 0.842913" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.108473 0.0328254 0.001" pos="0.124796 -0.612159 0.625378" quat="0.660334 -0.0547027 -0.553003 -0.505129" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0534225 0.0233086 0.001" pos="0.261015 -0.595272 0.450418" quat="0.872242 0.163259 -0.0894375 -0.452263" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0731 0.0295225 0.001" pos="-0.15438 -0.418651 0.632293" quat="0.643652 -0.229239 -0.26689 -0.679655" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0840976 0.0273355 0.001" pos="0.155962 -0.442409 0.550424" quat="0.694035 -0.322205 -0.400201 0.504319" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111857 0.0464316 0.001" pos="0.148245 -0.382124 0.538453" quat="0.971289 -0.0597489 0.0506367 0.224643" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0627633 0.0240465 0.001" pos="0.112132 -0.401656 0.57625" quat="0.978831 0.00393306 0.0444826 0.19974" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0767724 0.0239963 0.001" pos="-0.233546 -0.685543 0.752039" quat="0.734972 0.318759 -0.217971 0.557402" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0691931 0.0218089 0.001" pos="0.0810956 -0.438665 0.633576" quat="0.122294 0.265084 -0.00300557 0.956434" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0453505 0.0153569 0.001" pos="-0.0886041 -0.637167 0.755937" quat="0.817467 0.0301445 -0.212889 0.534339" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0549048 0.017693 0.001" pos="-0.275452 -0.811322 0.671081" quat="0.593671 -0.0738144 0.20257 -0.775288" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0871904 0.0381214 0.001" pos="-0.2124 -0.261857 0.564893" quat="0.448143 -0.237162 -0.141665 0.850208" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0639474 0.0254745 0.001" pos="-0.2852 -0.644389 0.666219" quat="0.510928 -0.184049 -0.391784 0.742687" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0936352 0.0358956 0.001" pos="0.195428 -0.630421 0.564888" quat="0.973738 -0.191436 -0.104113 0.0659331" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0981191 0.0314245 0.001" pos="0.103883 -0.567515 0.609118" quat="0.39528 -0.446088 0.127994 -0.792702" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.062115 0.021267 0.001" pos="0.161145 -0.481744 0.530435" quat="0.849691 -0.251422 -0.169891 0.431218" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107928 0.0365982 0.001" pos="-0.0388561 -0.225367 0.596083" quat="0.914708 -0.114684 0.0183369 0.387067" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.103284 0.0387459 0.001" pos="-0.218313 -0.727781 0.773203" quat="0.154504 -0.114541 0.0250285 -0.981011" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0693058 0.0215183 0.001" pos="0.0969421 -0.448652 0.611666" quat="0.905091 -0.218339 -0.32369 -0.168416" material="leaf"/>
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
    <body name="avocado" pos="0.00019731 -0.389906 0.605218" quat="0.998537 0.051016 -0.0179047 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197019 0.0197019 0.0211285" pos="0 0 -0.00392806" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157353 0.0157353 0.0198909" pos="0 0 0.00516567" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0230566 0.00142662 -0.000353408 0.0540785" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00142662 -0.000353408 0.0540785 0.00570649 -0.00141363 0.0851004" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00570649 -0.00141363 0.0851004 0.0128396 -0.00318068 0.116122" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0383736 -0.0867415 0.576714" xyaxes="-0.998149 0.0608214 0 0.00469375 0.0770298 0.997018" fovy="69.4"/>
  </worldbody>
</mujoco>
