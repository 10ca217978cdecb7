<mujoco model="hard-v2-063">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.322299" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.322299 0.0988822 -0.515197 0.558727" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0988822 -0.515197 0.558727 0.153774 -0.419293 0.685017" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.153774 -0.419293 0.685017 0.168355 -0.392479 0.815583" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.153774 -0.419293 0.685017 0.146153 -0.382061 0.789895" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.153774 -0.419293 0.685017 0.175946 -0.398678 0.815402" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0988822 -0.515197 0.558727 0.223022 -0.539643 0.657806" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.223022 -0.539643 0.657806 0.293857 -0.510263 0.736041" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.223022 -0.539643 0.657806 0.31866 -0.509408 0.697646" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0988822 -0.515197 0.558727 0.251384 -0.538151 0.665074" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.251384 -0.538151 0.665074 0.343035 -0.474421 0.749836" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.251384 -0.538151 0.665074 0.333346 -0.584576 0.757935" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.322299 -0.000456548 -0.44726 0.476259" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.000456548 -0.44726 0.476259 -0.0774881 -0.388452 0.562255" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0774881 -0.388452 0.562255 -0.113355 -0.299701 0.598489" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0774881 -0.388452 0.562255 -0.0955634 -0.354616 0.644101" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0774881 -0.388452 0.562255 -0.0862219 -0.336049 0.635431" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.000456548 -0.44726 0.476259 -0.00468626 -0.340038 0.525807" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.00468626 -0.340038 0.525807 0.000985162 -0.288241 0.578573" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.00468626 -0.340038 0.525807 -0.024925 -0.255764 0.539774" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.00468626 -0.340038 0.525807 -0.0191983 -0.268264 0.523884" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.000456548 -0.44726 0.476259 -0.0168397 -0.35789 0.533452" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0168397 -0.35789 0.533452 -0.0399944 -0.282025 0.55112" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0168397 -0.35789 0.533452 -0.0252266 -0.289346 0.53777" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0168397 -0.35789 0.533452 0.00498419 -0.298952 0.554029" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.322299 -0.0824148 -0.477143 0.608953" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0824148 -0.477143 0.608953 -0.22171 -0.511885 0.781014" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.22171 -0.511885 0.781014 -0.319319 -0.577572 0.898573" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.22171 -0.511885 0.781014 -0.352354 -0.508132 0.871519" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0824148 -0.477143 0.608953 -0.0696227 -0.367439 0.791805" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0696227 -0.367439 0.791805 -0.0407689 -0.322222 0.835153" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0696227 -0.367439 0.791805 -0.067496 -0.323297 0.833584" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0824148 -0.477143 0.608953 -0.156972 -0.372452 0.766886" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.156972 -0.372452 0.766886 -0.150441 -0.337703 0.834196" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.156972 -0.372452 0.766886 -0.180432 -0.321872 0.804672" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.322299 -0.0550839 -0.641141 0.54051" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0550839 -0.641141 0.54051 -0.0656606 -0.686853 0.717886" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0656606 -0.686853 0.717886 -0.0942611 -0.74848 0.810546" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.0656606 -0.686853 0.717886 -0.0341895 -0.707359 0.849803" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.0550839 -0.641141 0.54051 -0.178655 -0.712689 0.643621" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.178655 -0.712689 0.643621 -0.24939 -0.719399 0.730777" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.178655 -0.712689 0.643621 -0.232109 -0.723973 0.747593" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.322299 0.100558 -0.6436 0.520963" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.100558 -0.6436 0.520963 0.25168 -0.739298 0.588268" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.25168 -0.739298 0.588268 0.375378 -0.792054 0.581082" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.25168 -0.739298 0.588268 0.309691 -0.844762 0.654771" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.25168 -0.739298 0.588268 0.32922 -0.832588 0.680265" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.100558 -0.6436 0.520963 0.109687 -0.740125 0.677979" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.109687 -0.740125 0.677979 0.10746 -0.83854 0.753492" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.109687 -0.740125 0.677979 0.113353 -0.851114 0.774633" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="0.100558 -0.6436 0.520963 0.118781 -0.748984 0.676267" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.118781 -0.748984 0.676267 0.18424 -0.782808 0.80436" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.004" fromto="0.118781 -0.748984 0.676267 0.135189 -0.754467 0.803417" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.004" fromto="0.118781 -0.748984 0.676267 0.146488 -0.840569 0.749901" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.003" fromto="-0.0722514 -0.389983 0.75423 0.0202342 -0.306254 0.697526" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.124463 0.0474969 0.001" pos="0.428169 -0.399569 0.668598" quat="0.896096 0.0472408 0.339865 0.281554" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0886369 0.0292298 0.001" pos="0.0771112 -0.352917 0.844737" quat="0.0185878 0.243814 0.734602 0.632905" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0700552 0.0226773 0.001" pos="-0.123258 -0.262386 0.802148" quat="0.8611 0.280685 0.120151 0.406554" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0469818 0.015 0.001" pos="0.110565 -0.888535 0.735194" quat="0.454188 0.0744077 0.107389 -0.881274" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.109312 0.0385137 0.001" pos="0.365092 -0.695157 0.715979" quat="0.796889 -0.100844 0.254987 -0.538312" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.116744 0.0457289 0.001" pos="0.413289 -0.489261 0.801301" quat="0.725472 0.526396 0.088397 0.434491" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.121017 0.049404 0.001" pos="0.336418 -0.623996 0.784121" quat="0.595708 -0.586617 0.145408 -0.529027" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0997144 0.0429221 0.001" pos="0.409264 -0.87204 0.604763" quat="0.963567 0.0744241 0.215389 -0.140027" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0457621 0.0167014 0.001" pos="-0.0929734 -0.347539 0.83298" quat="0.991875 -0.0399262 -0.119249 -0.0192342" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0643521 0.0246886 0.001" pos="-0.0541802 -0.255615 0.557721" quat="0.373479 0.144933 0.200599 0.894018" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.064932 0.0267908 0.001" pos="0.296471 -0.64199 0.706957" quat="0.667424 0.263099 -0.201569 -0.666854" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0564634 0.0177629 0.001" pos="0.20953 -0.39965 0.81228" quat="0.951053 0.185955 -0.239343 -0.0602783" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.056968 0.0221478 0.001" pos="0.0147906 -0.255022 0.497874" quat="0.666387 -0.352219 0.268393 0.599863" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0965698 0.038819 0.001" pos="0.383646 -0.696462 0.593596" quat="0.942577 0.187394 0.0191573 0.275797" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0543362 0.0174165 0.001" pos="-0.302676 -0.713833 0.690592" quat="0.0337016 -0.204692 -0.00133128 0.978245" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0945481 0.0336756 0.001" pos="-0.0107329 -0.244031 0.786154" quat="0.861507 -0.132514 0.164874 0.461587" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0676692 0.0218913 0.001" pos="0.326459 -0.622402 0.671306" quat="0.849705 0.131275 0.167574 -0.482376" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0876462 0.026662 0.001" pos="0.322803 -0.599875 0.692002" quat="0.901333 0.218904 -0.116957 -0.354965" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105509 0.0368061 0.001" pos="-0.101745 -0.255284 0.459193" quat="0.241193 -0.398418 0.0357375 0.884201" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0790247 0.028736 0.001" pos="0.387404 -0.618715 0.693944" quat="0.91938 -0.157877 0.301951 -0.196574" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0739517 0.030361 0.001" pos="-0.0862283 -0.776084 0.823079" quat="0.519166 0.0505168 -0.309569 -0.795035" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.118973 0.0367536 0.001" pos="0.214708 -0.892739 0.740771" quat="0.833397 -0.0524656 0.122254 -0.536423" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0410949 0.0165626 0.001" pos="0.18848 -0.830456 0.785693" quat="0.931383 -0.0825616 -0.348376 0.0659031" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0500782 0.0167502 0.001" pos="0.0553786 -0.835406 0.782751" quat="0.13974 -0.203361 -0.290238 -0.924596" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.124649 0.0440511 0.001" pos="-0.114404 -0.234871 0.445133" quat="0.190616 -0.379966 -0.0602486 0.90314" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0895595 0.0390366 0.001" pos="-0.0417349 -0.417395 0.701857" quat="0.79598 -0.331044 -0.24297 -0.444737" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0785346 0.0344271 0.001" pos="-0.0663182 -0.68138 0.858249" quat="0.674343 0.377352 -0.323567 0.546051" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117007 0.0374959 0.001" pos="0.386333 -0.750105 0.747104" quat="0.862026 0.216123 -0.31016 0.337642" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0938444 0.0383303 0.001" pos="0.0691971 -0.355633 0.79957" quat="0.204299 0.161377 0.0982043 0.960508" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.100536 0.0353707 0.001" pos="0.451582 -0.739852 0.51168" quat="0.910147 -0.0376259 0.31919 0.261409" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122086 0.0427467 0.001" pos="0.0316768 -0.412216 0.780674" quat="0.103164 -0.161372 -0.496317 -0.84675" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.124159 0.05 0.001" pos="0.0813805 -0.815409 0.856351" quat="0.0112138 -0.541633 -0.0169274 -0.84037" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0954955 0.0413742 0.001" pos="-0.0633307 -0.265973 0.588065" quat="0.766261 0.110527 0.145098 0.616096" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0911843 0.0379571 0.001" pos="0.331681 -0.385766 0.703461" quat="0.706245 0.194122 0.351674 0.582975" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0991585 0.0371173 0.001" pos="0.255053 -0.704757 0.768749" quat="0.673069 0.671497 0.197446 0.238923" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0879442 0.0333811 0.001" pos="0.105807 -0.819743 0.850999" quat="0.287806 -0.278128 -0.203252 -0.893589" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0853233 0.0344027 0.001" pos="0.176644 -0.888324 0.672161" quat="0.749554 0.355919 0.122888 -0.544416" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0711393 0.029225 0.001" pos="0.135892 -0.842034 0.844042" quat="0.365071 -0.293395 0.0764702 -0.880224" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0502183 0.0175943 0.001" pos="0.150006 -0.860511 0.716707" quat="0.753345 0.472094 -0.0258035 -0.457091" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0960399 0.038654 0.001" pos="0.389269 -0.391632 0.692057" quat="0.825889 -0.161526 0.218384 0.494089" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0934964 0.0418162 0.001" pos="0.316496 -0.46304 0.854419" quat="0.200332 0.581001 -0.174958 0.769217" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112145 0.0433305 0.001" pos="0.271573 -0.857055 0.786757" quat="0.122461 -0.524407 0.0251144 -0.842241" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0627815 0.0196292 0.001" pos="-0.0275065 -0.774133 0.834461" quat="0.942191 0.165534 -0.240232 -0.164816" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124536 0.05 0.001" pos="0.388793 -0.360232 0.683975" quat="0.809516 0.0929933 0.34504 0.465815" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111704 0.0343536 0.001" pos="0.0192638 -0.208573 0.418948" quat="0.682143 -0.431811 0.27733 0.520872" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0581409 0.0254266 0.001" pos="0.361305 -0.466245 0.677023" quat="0.919762 0.0278619 0.324734 0.218653" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0494492 0.0156591 0.001" pos="-0.058315 -0.261703 0.607111" quat="0.465062 0.36573 -0.393527 0.70363" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.051739 0.0162533 0.001" pos="0.119295 -0.835006 0.671481" quat="0.759186 0.0506895 0.33769 -0.554106" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0784114 0.0348137 0.001" pos="0.443582 -0.741032 0.596551" quat="0.960094 0.077907 -0.0612246 0.261536" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0645501 0.0281649 0.001" pos="-0.123709 -0.79489 0.755342" quat="0.471783 0.203421 0.01572 -0.857784" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0880451 0.0277825 0.001" pos="0.362468 -0.793677 0.769701" quat="0.7568 0.297618 -0.411651 0.411364" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0753191 0.0249482 0.001" pos="0.301934 -0.580437 0.842515" quat="0.256684 0.510119 -0.33271 0.750464" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.116681 0.0482259 0.001" pos="0.432681 -0.502356 0.758849" quat="0.935752 0.15351 0.0215964 0.316759" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10295 0.0314862 0.001" pos="0.0945039 -0.930201 0.682414" quat="0.664281 -0.0588403 0.485944 -0.564913" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0859238 0.0290212 0.001" pos="-0.393021 -0.433535 0.827059" quat="0.36914 -0.261085 -0.195424 0.870276" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.112384 0.0464797 0.001" pos="0.432116 -0.819391 0.617806" quat="0.978004 0.119933 0.163328 -0.04948" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0449678 0.0183893 0.001" pos="0.162716 -0.788887 0.72796" quat="0.936049 0.269507 -0.219239 -0.0557839" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0484378 0.0191942 0.001" pos="-0.400885 -0.491583 0.834166" quat="0.0972606 -0.328681 -0.121181 0.931571" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.118939 0.0395949 0.001" pos="-0.356063 -0.762167 0.715195" quat="0.176584 0.0657055 0.319823 -0.928555" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0589285 0.0202678 0.001" pos="0.2033 -0.845799 0.776422" quat="0.710518 -0.429684 0.357608 -0.427378" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0480225 0.0209577 0.001" pos="-0.040726 -0.289088 0.482056" quat="0.150226 -0.573628 -0.158957 0.789377" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0919986 0.0341997 0.001" pos="-0.000767835 -0.379757 0.904962" quat="0.837956 -0.177401 -0.405458 -0.319315" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0648901 0.0198264 0.001" pos="0.405668 -0.492165 0.709752" quat="0.940998 0.269143 0.168222 -0.117418" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.115088 0.0476745 0.001" pos="-0.116307 -0.242918 0.585968" quat="0.226067 0.0496078 -0.0937304 0.968322" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0655343 0.0236653 0.001" pos="0.155057 -0.854253 0.826485" quat="0.527133 -0.208207 0.0551746 -0.822032" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0540196 0.018488 0.001" pos="0.0199193 -0.209719 0.564924" quat="0.904072 -0.0867166 -0.234761 0.346441" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0894416 0.0384355 0.001" pos="0.407361 -0.859409 0.621201" quat="0.983956 0.0128943 0.161466 -0.0747822" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0698785 0.0209936 0.001" pos="0.0937234 -0.359801 0.839386" quat="0.170059 0.177319 0.170435 0.954248" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0474169 0.0204124 0.001" pos="-0.296355 -0.632292 0.917918" quat="0.814796 -0.141642 -0.0938294 -0.554293" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100705 0.0350527 0.001" pos="0.285861 -0.396239 0.753995" quat="0.679638 0.0594826 -0.0503138 0.729399" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0530795 0.0176336 0.001" pos="-0.308421 -0.493842 0.91122" quat="0.401226 0.618281 -0.22972 0.635591" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0454685 0.016951 0.001" pos="0.0159255 -0.715825 0.812035" quat="0.990161 0.0750225 0.00309989 -0.118083" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103198 0.0446007 0.001" pos="-0.160681 -0.815574 0.742531" quat="0.823887 -0.0332677 -0.241987 -0.511416" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0826072 0.0363082 0.001" pos="0.422966 -0.810821 0.673235" quat="0.96314 0.247818 0.0501378 0.0918378" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0534598 0.0228265 0.001" pos="-0.0508053 -0.266086 0.799894" quat="0.754732 0.22865 0.452238 0.416628" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.112628 0.0452297 0.001" pos="-0.148821 -0.725519 0.893988" quat="-0.00538077 -0.255612 0.334254 -0.907143" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.116955 0.0448725 0.001" pos="0.263459 -0.479979 0.79572" quat="0.670608 0.200268 -0.487919 0.521643" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.111277 0.0454097 0.001" pos="0.119012 -0.274671 0.563221" quat="0.947192 0.283155 0.0106618 0.150123" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0428865 0.015 0.001" pos="0.18201 -0.336233 0.816421" quat="0.740466 -0.263921 -0.216171 0.579073" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.049699 0.0175414 0.001" pos="0.191004 -0.717043 0.774985" quat="0.80789 -0.304932 -0.331033 0.380457" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0639343 0.0281467 0.001" pos="-0.0769665 -0.355406 0.838091" quat="0.87727 -0.455134 -0.102943 -0.112483" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.120318 0.0435728 0.001" pos="0.204945 -0.525016 0.831536" quat="0.761408 -0.219984 -0.0652115 -0.60631" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0812678 0.0268969 0.001" pos="0.357781 -0.82992 0.736835" quat="0.865875 0.00559566 -0.491657 0.0922048" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116745 0.0494981 0.001" pos="0.458446 -0.815156 0.661706" quat="0.993375 0.0620072 0.0745165 0.0617074" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0916842 0.0279422 0.001" pos="0.419111 -0.432865 0.68765" quat="0.921208 0.089016 0.333689 0.179175" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.122766 0.0369386 0.001" pos="-0.140576 -0.231283 0.770159" quat="0.456626 -0.169342 0.0775055 0.869948" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0789399 0.0318471 0.001" pos="-0.280456 -0.559986 0.976393" quat="0.707319 -0.401243 -0.539901 -0.21728" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0870201 0.0375704 0.001" pos="0.0215439 -0.895281 0.779972" quat="0.215151 -0.0612756 0.152566 -0.962642" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0899026 0.0396239 0.001" pos="0.0375269 -0.186488 0.491763" quat="0.715323 0.534771 0.426582 0.142694" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.04747 0.0172015 0.001" pos="0.214428 -0.44343 0.745335" quat="0.88305 -0.374012 0.011443 -0.283207" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.082533 0.0352598 0.001" pos="-0.274962 -0.484243 0.91718" quat="0.68058 0.279531 -0.535342 0.414828" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0936719 0.0349672 0.001" pos="0.0733548 -0.906471 0.717895" quat="0.399855 0.164214 -0.151868 -0.888868" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.112654 0.0434505 0.001" pos="-0.401823 -0.392125 0.868287" quat="0.530916 0.101822 0.163837 0.825178" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0803143 0.0355629 0.001" pos="0.18306 -0.874245 0.791699" quat="0.68232 -0.256199 0.231989 -0.644191" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0461231 0.015 0.001" pos="-0.259937 -0.735589 0.67706" quat="0.159672 0.102872 0.106392 -0.976014" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119183 0.0490671 0.001" pos="0.0365202 -0.90445 0.748327" quat="0.322543 -0.0915684 0.101271 -0.936656" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0894186 0.0381637 0.001" pos="-0.025231 -0.246725 0.444397" quat="0.570462 -0.414484 0.322442 0.631512" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0758233 0.0323959 0.001" pos="0.0914461 -0.382598 0.83302" quat="0.177755 0.140952 -0.388413 0.893124" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0493888 0.0172158 0.001" pos="0.187101 -0.417118 0.825111" quat="0.904058 -0.0256408 -0.29371 -0.309445" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0889011 0.0310423 0.001" pos="-0.0635393 -0.221043 0.548537" quat="0.411955 0.0232179 0.115081 0.903609" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.104084 0.0398657 0.001" pos="-0.273988 -0.83437 0.749688" quat="0.626317 -0.0666846 -0.0442123 -0.775452" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102522 0.0374151 0.001" pos="-0.0838461 -0.260405 0.701486" quat="0.7079 0.339333 -0.409428 0.464865" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.117618 0.05 0.001" pos="-0.31641 -0.815821 0.680398" quat="0.424617 0.035426 0.182563 -0.886068" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0965461 0.0428283 0.001" pos="-0.0901872 -0.431255 0.680255" quat="0.634761 -0.231209 -0.44302 -0.589368" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0695287 0.030279 0.001" pos="0.135932 -0.855994 0.658531" quat="0.722152 0.111686 0.298646 -0.613868" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0956867 0.036674 0.001" pos="0.223935 -0.872891 0.68606" quat="0.933288 -0.102022 0.245443 -0.2415" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.100792 0.0341547 0.001" pos="0.0438528 -0.209318 0.548652" quat="0.883422 0.260768 0.110487 0.373307" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.071583 0.0221743 0.001" pos="-0.0143269 -0.207264 0.468837" quat="0.733425 -0.152611 0.459196 0.477428" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0411177 0.0173291 0.001" pos="-0.0720356 -0.683985 0.805321" quat="0.727722 0.15459 -0.481033 0.463821" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.114307 0.0403691 0.001" pos="-0.362339 -0.552699 0.737903" quat="0.277676 0.202457 0.377114 -0.860054" material="leaf"/>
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
    <body name="avocado" pos="0.0461649 -0.338653 0.58755" quat="0.987734 -0.0565717 -0.145536 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198529 0.0198529 0.0278115" pos="0 0 -0.00394979" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166822 0.0166822 0.0265671" pos="0 0 0.00519425" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0297613 0.000813291 0.00216372 0.0584039" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000813291 0.00216372 0.0584039 0.00325317 0.00865489 0.0870465" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00325317 0.00865489 0.0870465 0.00731962 0.0194735 0.115689" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.07263 0.00867353 0.566167" xyaxes="-0.996569 0.0827713 0 0.0121272 0.146011 0.989209" fovy="69.4"/>
  </worldbody>
</mujoco>
