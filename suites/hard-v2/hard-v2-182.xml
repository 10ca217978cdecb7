<mujoco model="hard-v2-182">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255574" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255574 0.15507 -0.575953 0.497487" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.15507 -0.575953 0.497487 0.289293 -0.692012 0.638603" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.289293 -0.692012 0.638603 0.349879 -0.806972 0.705018" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.289293 -0.692012 0.638603 0.365655 -0.742433 0.792474" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.15507 -0.575953 0.497487 0.315608 -0.576075 0.610011" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.315608 -0.576075 0.610011 0.409719 -0.624491 0.680314" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.315608 -0.576075 0.610011 0.424278 -0.535088 0.665446" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.315608 -0.576075 0.610011 0.417078 -0.540801 0.668198" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.255574 0.0101556 -0.427294 0.503877" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0101556 -0.427294 0.503877 -0.00061028 -0.429532 0.671068" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.00061028 -0.429532 0.671068 0.0267869 -0.399378 0.763547" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00061028 -0.429532 0.671068 0.030015 -0.427563 0.799174" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.00061028 -0.429532 0.671068 0.0380962 -0.456693 0.776452" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0101556 -0.427294 0.503877 -0.0341907 -0.402075 0.684896" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0341907 -0.402075 0.684896 -0.0316145 -0.396968 0.804971" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0341907 -0.402075 0.684896 -0.129148 -0.366113 0.781983" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0341907 -0.402075 0.684896 -0.0208463 -0.400631 0.798225" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0101556 -0.427294 0.503877 -0.0138289 -0.314681 0.610408" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0138289 -0.314681 0.610408 -0.0511705 -0.243453 0.660159" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0138289 -0.314681 0.610408 -0.0532989 -0.284314 0.691751" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0138289 -0.314681 0.610408 -0.0290773 -0.269419 0.704238" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.255574 -0.119045 -0.548963 0.535131" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.119045 -0.548963 0.535131 -0.157318 -0.480844 0.709281" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.157318 -0.480844 0.709281 -0.130074 -0.394587 0.821485" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.157318 -0.480844 0.709281 -0.218797 -0.472337 0.808488" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.157318 -0.480844 0.709281 -0.212437 -0.40451 0.785193" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.119045 -0.548963 0.535131 -0.1809 -0.465513 0.719101" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.1809 -0.465513 0.719101 -0.177333 -0.42066 0.85545" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.1809 -0.465513 0.719101 -0.165556 -0.360089 0.843737" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.255574 0.0121311 -0.633353 0.431437" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0121311 -0.633353 0.431437 -0.0347953 -0.674074 0.579088" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0347953 -0.674074 0.579088 -0.0137147 -0.716268 0.665419" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.0347953 -0.674074 0.579088 -0.0547731 -0.656252 0.675854" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0121311 -0.633353 0.431437 0.013022 -0.800272 0.478732" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.013022 -0.800272 0.478732 -0.0295694 -0.894702 0.496838" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.013022 -0.800272 0.478732 0.0419497 -0.909341 0.479827" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.0330375 -0.402731 0.680189 0.00341173 -0.372108 0.684852" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0853146 0.0269325 0.001" pos="-0.0503333 -0.346664 0.800109" quat="0.27722 0.196868 0.0104288 0.940363" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.109528 0.0475474 0.001" pos="0.0537191 -0.307799 0.822277" quat="0.768356 0.0765243 -0.0634816 0.632253" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0454885 0.0190987 0.001" pos="0.0459069 -0.375516 0.75413" quat="0.842848 0.157357 0.0226375 0.514134" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0826196 0.0269929 0.001" pos="0.395606 -0.658099 0.820509" quat="0.78525 0.271853 -0.0879331 0.549314" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.115447 0.0389988 0.001" pos="-0.120225 -0.305036 0.843776" quat="0.84809 -0.00737942 0.0294183 0.528984" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0696685 0.0253995 0.001" pos="0.387686 -0.748321 0.734746" quat="0.9161 -0.163847 -0.365553 0.0168843" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0583966 0.0188442 0.001" pos="0.426649 -0.468039 0.667158" quat="0.740542 0.129611 0.12296 0.647827" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.112978 0.0421409 0.001" pos="-0.14514 -0.911158 0.549287" quat="-0.0620074 -0.211254 0.542324 -0.810809" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0955182 0.0370536 0.001" pos="-0.0663947 -0.37156 0.891167" quat="0.962371 -0.149878 -0.209493 -0.0865523" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.06848 0.0255588 0.001" pos="-0.220698 -0.426805 0.853659" quat="-0.0572294 -0.455044 0.366745 -0.809418" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0761902 0.0242366 0.001" pos="-0.0795056 -0.737209 0.707613" quat="0.598941 0.0476411 -0.374347 -0.706303" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0557421 0.02259 0.001" pos="-0.27475 -0.41601 0.762513" quat="-0.0237413 0.0872818 -0.36749 -0.925618" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.050082 0.0222931 0.001" pos="0.416233 -0.533263 0.594105" quat="0.766039 -0.477015 0.243736 0.355293" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0968291 0.0339452 0.001" pos="-0.0748165 -0.393846 0.82909" quat="0.979757 0.0557794 -0.0514349 0.185255" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.116173 0.0431432 0.001" pos="0.481474 -0.702185 0.602717" quat="0.870191 -0.12759 0.381599 -0.284378" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.113489 0.0355925 0.001" pos="-0.243029 -0.350098 0.848642" quat="0.226246 0.142967 -0.0630344 0.961457" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0431531 0.0163442 0.001" pos="0.0227276 -0.412249 0.807855" quat="0.943832 -0.279972 -0.0767187 -0.157832" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0929715 0.027969 0.001" pos="-0.0864298 -0.308332 0.860628" quat="0.80928 0.177164 -0.373109 0.417694" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0696706 0.0264809 0.001" pos="0.0416234 -0.777247 0.64571" quat="0.904706 0.0910582 0.0876924 -0.406848" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.06756 0.0295486 0.001" pos="0.456058 -0.563403 0.674138" quat="0.91985 -0.197691 -0.112917 0.319444" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0859676 0.0266981 0.001" pos="0.0542135 -0.949239 0.387892" quat="0.568967 0.486834 0.290417 -0.595757" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.116559 0.0400851 0.001" pos="-0.24218 -0.532071 0.864184" quat="0.50944 0.0145012 -0.548772 -0.662653" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.106689 0.0337025 0.001" pos="-0.226753 -0.490967 0.850309" quat="0.0724928 -0.566536 0.245796 -0.783176" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0817586 0.0322351 0.001" pos="0.128783 -0.423038 0.778779" quat="0.973165 -0.146886 -0.0384499 0.172904" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0858724 0.0362338 0.001" pos="-0.00128215 -0.574992 0.665605" quat="0.840351 0.167121 -0.0158586 0.515392" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.103788 0.0418275 0.001" pos="-0.107718 -0.204244 0.650365" quat="0.381263 -0.0245998 0.164552 0.909371" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0440256 0.015 0.001" pos="-0.0854832 -0.416528 0.803247" quat="0.147464 -0.158883 0.100368 -0.971049" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0997307 0.034719 0.001" pos="0.314951 -0.808825 0.800583" quat="0.270553 -0.574505 -0.158764 -0.756002" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120275 0.0362473 0.001" pos="-0.0947434 -0.389881 0.813128" quat="0.0945055 0.272374 0.196642 0.93713" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0905057 0.0313781 0.001" pos="-0.195602 -0.379901 0.853753" quat="0.775649 -0.0910622 -0.338205 0.525066" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0711933 0.0214245 0.001" pos="-0.0134414 -0.800755 0.648355" quat="0.705173 -0.0656949 0.203354 -0.676064" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0622594 0.0200785 0.001" pos="0.42231 -0.469611 0.706409" quat="0.678186 -0.16529 -0.512724 0.499857" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0778143 0.0256826 0.001" pos="0.0566947 -0.378511 0.807983" quat="0.884769 -0.441402 -0.142344 0.0456707" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.10274 0.0425523 0.001" pos="-0.0345353 -0.761733 0.714567" quat="0.710013 -0.258605 -0.097623 -0.647669" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0976359 0.0386605 0.001" pos="0.431633 -0.432125 0.653919" quat="0.690337 0.330916 0.336772 0.548192" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0657056 0.0238522 0.001" pos="-0.131404 -0.283653 0.6744" quat="0.0052021 -0.0929156 -0.0501359 0.994397" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0628324 0.0232527 0.001" pos="0.422738 -0.488951 0.728112" quat="0.509806 0.479793 -0.1286 0.702395" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0999752 0.0420451 0.001" pos="-0.128501 -0.442019 0.768345" quat="0.176393 -0.193237 0.030324 -0.964689" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104816 0.0437818 0.001" pos="-0.259924 -0.48001 0.848013" quat="0.267646 -0.39763 -0.0485596 -0.876298" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0835494 0.0293637 0.001" pos="-0.0178136 -0.937464 0.414752" quat="0.71136 0.13095 0.470653 -0.505276" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.103469 0.0313448 0.001" pos="-0.115647 -0.851039 0.450735" quat="0.10599 0.122191 0.313832 -0.935599" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0870951 0.0299631 0.001" pos="-0.210906 -0.387687 0.730623" quat="0.0752561 0.212672 -0.0661356 -0.971974" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0625016 0.0218776 0.001" pos="-0.203859 -0.296162 0.822457" quat="0.502849 -0.0058371 0.263466 0.823222" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106131 0.0451102 0.001" pos="-0.203237 -0.311399 0.785568" quat="0.377698 0.275391 0.624956 0.625247" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0728468 0.0252412 0.001" pos="0.103393 -0.919399 0.425477" quat="0.932105 0.0343446 0.325329 -0.155441" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124564 0.0410543 0.001" pos="-0.175251 -0.585912 0.671916" quat="0.241394 -0.100534 -0.320705 0.910368" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0989609 0.0413499 0.001" pos="0.0606334 -0.202023 0.715586" quat="0.941317 0.0673057 -0.0490808 0.327082" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0770205 0.0289279 0.001" pos="-0.133348 -0.335693 0.752339" quat="0.598481 -0.410372 -0.139583 0.673745" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0611766 0.025262 0.001" pos="0.100758 -0.45575 0.801125" quat="0.980902 0.0465373 -0.021956 -0.187575" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0601059 0.0256326 0.001" pos="-0.28364 -0.440631 0.787729" quat="0.259605 -0.0303907 0.431243 0.863546" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114327 0.0440881 0.001" pos="0.453653 -0.553195 0.778865" quat="0.805734 0.143694 -0.399174 0.413286" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.092753 0.0293027 0.001" pos="0.0751245 -0.447265 0.813245" quat="0.932173 -0.276371 -0.00545918 -0.233757" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0417222 0.0159936 0.001" pos="-0.0109364 -0.475777 0.789448" quat="0.263116 -0.219656 -0.17986 -0.922047" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.044333 0.0150465 0.001" pos="-0.181164 -0.371292 0.815716" quat="0.274366 0.153789 0.248509 0.916142" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0457536 0.0202831 0.001" pos="-0.135222 -0.318732 0.814594" quat="0.868532 0.0470842 0.235027 0.433818" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0786802 0.0345267 0.001" pos="0.110761 -0.369265 0.742224" quat="0.931408 0.309398 0.117869 0.151189" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0428833 0.0169143 0.001" pos="-0.0251226 -0.226567 0.709014" quat="0.842432 -0.123742 -0.515264 0.0974604" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.120339 0.0368838 0.001" pos="-0.137194 -0.342332 0.812735" quat="0.248432 0.150241 -0.125019 0.948725" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.12397 0.0464741 0.001" pos="-0.0878885 -0.395986 0.841974" quat="0.140858 0.259938 -0.418421 0.858787" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0540675 0.0186029 0.001" pos="-0.0326473 -0.419287 0.820764" quat="0.0478272 0.254233 0.0594834 0.964127" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0711325 0.0235678 0.001" pos="-0.136794 -0.240721 0.651221" quat="0.0384169 -0.0384247 0.46877 0.881647" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.107469 0.0376223 0.001" pos="-0.00610815 -0.150964 0.684057" quat="0.748029 0.184143 0.251732 0.585811" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.066268 0.0259473 0.001" pos="0.0703278 -0.385982 0.783289" quat="0.815701 0.281171 -0.0315851 0.504556" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0520874 0.0223357 0.001" pos="0.419439 -0.544648 0.596476" quat="0.886515 -0.261855 0.327053 0.196365" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.101407 0.0391121 0.001" pos="-0.0627484 -0.165455 0.669897" quat="0.590715 -0.0274896 0.153768 0.791615" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113867 0.0410168 0.001" pos="-0.0371453 -0.27686 0.820623" quat="0.65579 -0.105398 -0.299675 0.684855" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0799206 0.0241951 0.001" pos="-0.178978 -0.331414 0.744151" quat="0.705315 -0.345684 -0.107929 0.609413" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110401 0.0474712 0.001" pos="-0.0130518 -1.00071 0.541422" quat="0.45813 -0.273021 -0.0326332 -0.845288" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0486928 0.0163464 0.001" pos="-0.118732 -0.411236 0.828372" quat="0.95704 0.226668 -0.0259022 0.178958" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0957818 0.0294302 0.001" pos="0.137499 -0.456048 0.735443" quat="0.945148 0.320271 0.0438794 -0.0468601" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119203 0.0411543 0.001" pos="-0.313688 -0.348199 0.717459" quat="0.284329 -0.204767 0.234523 0.906767" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106143 0.0415259 0.001" pos="-0.124301 -0.431219 0.883949" quat="0.491313 -0.527418 -0.125792 -0.681629" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.115747 0.0480517 0.001" pos="0.112354 -0.695617 0.671328" quat="0.894066 -0.439319 -0.0840479 0.0240936" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0999885 0.0312284 0.001" pos="-0.212515 -0.445295 0.783572" quat="0.36791 -0.0462434 0.0973133 -0.923598" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0858236 0.0377101 0.001" pos="-0.165128 -0.44489 0.730515" quat="0.309455 -0.119777 0.447556 -0.830413" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0670094 0.0264895 0.001" pos="0.410755 -0.464022 0.668771" quat="0.706921 0.203757 0.122339 0.666167" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0578649 0.0208182 0.001" pos="-0.214032 -0.326508 0.803966" quat="0.431338 -0.0546088 0.111328 0.893628" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.053657 0.0181704 0.001" pos="0.426236 -0.765444 0.771633" quat="0.96164 0.156028 0.109236 -0.197413" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0667836 0.0249796 0.001" pos="0.396425 -0.670509 0.739156" quat="0.809906 0.479938 0.100234 0.32197" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.056103 0.0230156 0.001" pos="-0.0991787 -0.336947 0.686714" quat="0.430702 -0.23426 -0.0347939 0.870866" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0542321 0.0242185 0.001" pos="0.312629 -0.842877 0.751022" quat="0.382251 -0.291307 -0.222805 -0.848164" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0815518 0.0331757 0.001" pos="-0.125121 -0.412462 0.763934" quat="0.119279 -0.0949335 -0.429296 -0.890205" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0898373 0.0307091 0.001" pos="-0.0374113 -0.448341 0.827928" quat="0.176503 -0.412068 0.171907 -0.877209" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.112855 0.0413182 0.001" pos="0.472361 -0.699797 0.747108" quat="0.926752 -0.351099 -0.0001867 0.133644" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0573729 0.0208575 0.001" pos="-0.191353 -0.45269 0.832755" quat="0.0611162 -0.61806 0.250677 -0.742582" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0790647 0.0237979 0.001" pos="-0.141433 -0.627207 0.664341" quat="0.167052 -0.000198313 0.0331015 0.985392" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0443797 0.0187576 0.001" pos="-0.0676803 -0.35356 0.744842" quat="0.417777 0.187096 0.129793 0.879552" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0634741 0.0231777 0.001" pos="-0.0676109 -0.380914 0.779575" quat="0.967263 0.0616288 0.113669 0.218366" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0661085 0.0247268 0.001" pos="0.406873 -0.705526 0.682269" quat="0.651434 0.241012 -0.265825 -0.668494" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.059335 0.0253385 0.001" pos="-0.191343 -0.318353 0.788755" quat="0.554597 -0.206063 0.0233976 0.805861" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0557763 0.0218576 0.001" pos="-0.171816 -0.348282 0.751958" quat="0.71365 -0.0164936 0.281433 0.64127" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101472 0.0414607 0.001" pos="0.134189 -0.900706 0.506442" quat="0.971718 -0.0925969 -0.101489 -0.192066" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0781196 0.0270056 0.001" pos="-0.0880393 -0.921396 0.429459" quat="0.289898 0.319388 0.317666 -0.844416" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0640526 0.0254043 0.001" pos="0.0246921 -0.533108 0.776724" quat="0.591596 -0.281981 0.267979 -0.706178" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0843874 0.0289993 0.001" pos="0.0392669 -0.681036 0.680402" quat="0.960857 -0.0607305 -0.250033 -0.102708" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0828312 0.0334397 0.001" pos="0.445038 -0.613995 0.694321" quat="0.882841 0.0611697 -0.294457 -0.360757" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110462 0.0451179 0.001" pos="0.416852 -0.85187 0.762802" quat="0.807795 0.243108 -0.0338555 -0.535929" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0878785 0.03126 0.001" pos="-0.0972873 -0.288943 0.842097" quat="0.778284 0.221627 -0.2203 0.544632" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0558022 0.0183414 0.001" pos="-0.101378 -0.238238 0.669222" quat="0.390963 -0.03642 0.292549 0.871916" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.083573 0.0370474 0.001" pos="0.130525 -0.487058 0.760593" quat="0.983003 -0.0503812 0.0896321 -0.152093" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0559096 0.0234069 0.001" pos="-0.2351 -0.349778 0.746219" quat="0.411701 -0.413161 -0.136126 0.800793" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.122753 0.0495008 0.001" pos="0.363946 -0.80198 0.835436" quat="0.651839 -0.381546 -0.552691 -0.352223" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0439783 0.0195753 0.001" pos="0.443514 -0.557325 0.716573" quat="0.764448 0.280526 -0.579457 -0.0339686" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0791888 0.0241729 0.001" pos="0.0934752 -0.386374 0.748503" quat="0.923992 -0.163189 -0.149159 0.312026" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0490309 0.0207617 0.001" pos="-0.10049 -0.323454 0.813868" quat="0.814456 0.00315751 -0.379866 0.438582" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0532944 0.0232064 0.001" pos="-0.0188977 -0.864135 0.426928" quat="0.426437 0.436962 0.2143 -0.762425" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0683212 0.0300367 0.001" pos="-0.0869073 -0.474005 0.811863" quat="0.892228 -0.222896 -0.262607 -0.292034" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0866536 0.0299925 0.001" pos="0.0665437 -0.532869 0.712773" quat="0.854047 -0.0403502 0.100359 -0.508825" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0689316 0.0301936 0.001" pos="0.0563472 -0.386882 0.766683" quat="0.982034 -0.157026 -0.0730556 0.0749353" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.111883 0.0462537 0.001" pos="-0.12783 -0.321327 0.796864" quat="0.772236 -0.322402 -0.175795 0.518463" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.041205 0.0177549 0.001" pos="0.0216401 -0.265253 0.726485" quat="0.963452 0.140866 -0.21363 0.0792458" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.116001 0.0367535 0.001" pos="-0.283679 -0.332549 0.893234" quat="0.0764693 0.208102 0.15111 0.963334" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0422655 0.0155082 0.001" pos="-0.206416 -0.354128 0.787983" quat="0.400365 -0.17542 -0.143456 0.887894" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0752754 0.0246756 0.001" pos="-0.058907 -0.658356 0.708676" quat="0.486935 0.209763 -0.445385 0.721475" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0417171 0.0167416 0.001" pos="-0.177195 -0.327922 0.7986" quat="0.573703 -0.304638 -0.0565057 0.7582" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0809588 0.0291861 0.001" pos="-0.124617 -0.268275 0.632126" quat="0.131892 -0.156166 -0.144146 0.968214" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.052295 0.0167573 0.001" pos="0.410375 -0.479303 0.687824" quat="0.692147 0.120627 -0.192245 0.685145" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.105442 0.0369177 0.001" pos="-0.165533 -0.25085 0.793011" quat="0.641311 -0.298019 -0.000202849 0.70704" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0679068 0.0298197 0.001" pos="0.470952 -0.590688 0.705493" quat="0.874127 -0.131841 -0.213577 -0.415818" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.068108 0.0263526 0.001" pos="-0.0965294 -0.414372 0.873839" quat="0.977282 -0.176231 -0.116401 0.0177197" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0941125 0.0348904 0.001" pos="-0.305646 -0.405312 0.738035" quat="0.0418789 -0.162049 -0.107478 0.980018" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.114412 0.0391747 0.001" pos="-0.00460602 -0.369616 0.771552" quat="0.688348 -0.323657 -0.236299 -0.604636" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0683791 0.0303057 0.001" pos="-0.181004 -0.32998 0.731783" quat="0.178186 -0.320849 -0.240432 0.898609" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0995443 0.034358 0.001" pos="-0.112935 -0.257868 0.813784" quat="0.752147 0.0150937 -0.178382 0.634214" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0409363 0.015 0.001" pos="0.0580688 -0.885748 0.433594" quat="0.81571 -0.275288 0.508416 -0.0186183" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0635103 0.0225788 0.001" pos="0.31542 -0.793563 0.818535" quat="0.427954 -0.144115 -0.207883 -0.867681" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0693514 0.0309001 0.001" pos="-0.280405 -0.431387 0.773482" quat="0.282416 -0.0817443 0.187036 0.937324" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0541337 0.0237432 0.001" pos="-0.108352 -0.28533 0.652131" quat="-0.00702521 -0.12449 -0.521892 0.843849" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.108152 0.0417463 0.001" pos="-0.163912 -0.270493 0.722194" quat="0.526384 -0.0412058 0.241895 0.814069" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0527265 0.0203722 0.001" pos="-0.124917 -0.366601 0.765396" quat="0.866123 -0.322724 0.016497 0.381325" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.119902 0.0421601 0.001" pos="0.458833 -0.472171 0.568652" quat="0.874689 -0.0393932 0.332696 0.350258" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.102535 0.0447056 0.001" pos="-0.0370669 -0.143923 0.599254" quat="0.710029 -0.236339 0.149813 0.646188" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0946062 0.0359793 0.001" pos="-0.21434 -0.417615 0.911493" quat="0.237827 -0.484689 -0.0690373 -0.838897" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0572791 0.0215593 0.001" pos="-0.06461 -0.91416 0.439083" quat="0.188838 0.453727 -0.0127889 -0.870809" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.117547 0.0467256 0.001" pos="-0.168171 -0.267378 0.755346" quat="0.575571 -0.417037 -0.133699 0.690596" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.123006 0.0417842 0.001" pos="-0.304154 -0.333381 0.71053" quat="0.380247 -0.152057 0.379665 0.829545" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.115366 0.0496195 0.001" pos="-0.0811849 -0.159443 0.669018" quat="0.622515 -0.0538527 0.0640662 0.77812" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0599739 0.0205721 0.001" pos="-0.0993134 -0.333029 0.791727" quat="0.819448 0.183435 0.337421 0.425445" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.117244 0.048944 0.001" pos="-0.118788 -0.24878 0.789778" quat="0.740539 -0.358368 0.000386829 0.568485" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.101387 0.0425434 0.001" pos="0.442177 -0.78908 0.773625" quat="0.864137 0.387015 -0.250911 0.20132" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0518114 0.0158747 0.001" pos="-0.112441 -0.397132 0.833848" quat="0.703406 -0.265424 -0.460743 -0.471684" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0469852 0.0206816 0.001" pos="-0.113791 -0.348786 0.7864" quat="0.791874 0.154784 0.348335 0.477116" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0604653 0.0216438 0.001" pos="0.472945 -0.596735 0.652832" quat="0.829525 -0.4992 0.0560785 0.244016" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0596961 0.024121 0.001" pos="-0.217256 -0.338525 0.750518" quat="0.683749 0.0151671 0.353614 0.638133" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0547977 0.0195087 0.001" pos="0.406818 -0.827164 0.670062" quat="0.912425 0.274534 0.207921 -0.221087" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0627231 0.0241097 0.001" pos="-0.0535295 -0.39052 0.825626" quat="0.955415 -0.289358 -0.0532226 0.0249379" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.11454 0.0389206 0.001" pos="-0.122036 -0.387639 0.681227" quat="0.367029 -0.133107 -0.0174025 -0.920472" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0885181 0.038431 0.001" pos="0.496506 -0.603837 0.647374" quat="0.930684 0.132173 0.0603979 -0.335723" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0401079 0.0180352 0.001" pos="-0.204132 -0.359435 0.781787" quat="0.453202 -0.0203484 0.200957 0.868222" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.106069 0.0470944 0.001" pos="-0.00336644 -0.74659 0.737935" quat="0.69123 -0.484257 0.0048379 -0.536351" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.112352 0.0446842 0.001" pos="0.451219 -0.554929 0.788325" quat="0.738189 0.246673 -0.619615 0.101522" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.108355 0.0433305 0.001" pos="0.458859 -0.607008 0.575796" quat="0.946364 -0.0513039 0.255242 -0.191349" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0602088 0.0188374 0.001" pos="-0.160155 -0.491213 0.864668" quat="0.784292 0.0690655 -0.396609 -0.472036" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0912174 0.0352551 0.001" pos="0.433365 -0.724082 0.69773" quat="0.986306 0.124693 0.100771 -0.0387024" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.104175 0.0326261 0.001" pos="-0.117098 -0.555184 0.67172" quat="0.486794 -0.0148311 -0.0041897 0.873381" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0835293 0.0317784 0.001" pos="-0.295537 -0.532988 0.796642" quat="0.265673 0.199968 -0.412188 -0.848252" material="leaf"/>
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
    <body name="avocado" pos="-0.0287765 -0.367719 0.601772" quat="0.995381 -0.0452154 0.0846849 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194821 0.0194821 0.0278403" pos="0 0 -0.00689403" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145162 0.0145162 0.0256682" pos="0 0 0.00906612" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0327343 0.00197267 -0.00134392 0.0506828" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00197267 -0.00134392 0.0506828 0.00789067 -0.0053757 0.0686313" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00789067 -0.0053757 0.0686313 0.017754 -0.0120953 0.0865798" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0681191 -0.0244807 0.591842" xyaxes="-0.988219 -0.153047 0 0.000412767 -0.00266523 0.999996" fovy="69.4"/>
  </worldbody>
</mujoco>
