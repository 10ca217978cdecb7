<mujoco model="hard-v1-120">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.328776" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.328776 0.0342335 -0.611455 0.532914" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0342335 -0.611455 0.532914 0.129293 -0.574927 0.689054" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.129293 -0.574927 0.689054 0.196584 -0.611473 0.780145" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.129293 -0.574927 0.689054 0.213889 -0.535613 0.76052" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0342335 -0.611455 0.532914 0.0888121 -0.699433 0.633397" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0888121 -0.699433 0.633397 0.108473 -0.77215 0.691618" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0888121 -0.699433 0.633397 0.0916275 -0.774951 0.718219" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0888121 -0.699433 0.633397 0.131905 -0.777833 0.687904" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0342335 -0.611455 0.532914 0.050728 -0.714013 0.673106" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.050728 -0.714013 0.673106 0.10068 -0.800778 0.758211" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.050728 -0.714013 0.673106 0.112061 -0.753764 0.774997" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.050728 -0.714013 0.673106 0.101294 -0.750027 0.767648" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.328776 0.116103 -0.497631 0.488851" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.116103 -0.497631 0.488851 0.179589 -0.538339 0.595178" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.179589 -0.538339 0.595178 0.206259 -0.553933 0.690886" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.179589 -0.538339 0.595178 0.257887 -0.533229 0.651369" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.116103 -0.497631 0.488851 0.143317 -0.428096 0.586917" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.143317 -0.428096 0.586917 0.166436 -0.350933 0.635554" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.143317 -0.428096 0.586917 0.15814 -0.349322 0.634318" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.116103 -0.497631 0.488851 0.188525 -0.412083 0.549719" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.188525 -0.412083 0.549719 0.242237 -0.387528 0.63087" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.188525 -0.412083 0.549719 0.217204 -0.382077 0.615568" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.188525 -0.412083 0.549719 0.217107 -0.358744 0.617681" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.328776 -0.0442473 -0.502127 0.508394" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0442473 -0.502127 0.508394 -0.03949 -0.480265 0.638858" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.03949 -0.480265 0.638858 -0.0199894 -0.498305 0.740457" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.03949 -0.480265 0.638858 -0.020883 -0.487995 0.718622" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.03949 -0.480265 0.638858 -0.0170976 -0.474864 0.734182" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0442473 -0.502127 0.508394 -0.0693683 -0.42593 0.607631" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0693683 -0.42593 0.607631 -0.115272 -0.403489 0.672815" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0693683 -0.42593 0.607631 -0.0919423 -0.405571 0.68248" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0693683 -0.42593 0.607631 -0.121543 -0.391838 0.666627" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.032287 -0.478528 0.669521 -0.0171024 -0.360023 0.659238" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0471266 0.01871 0.001" pos="0.182879 -0.610548 0.733972" quat="0.869924 0.0739525 -0.285046 -0.395615" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0798483 0.0267104 0.001" pos="0.0612709 -0.819297 0.718286" quat="0.420844 -0.0297627 -0.477376 -0.77079" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0445884 0.0185804 0.001" pos="0.184987 -0.412412 0.639138" quat="0.205273 -0.459986 -0.157768 -0.849344" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.103966 0.0343812 0.001" pos="0.310164 -0.29849 0.574522" quat="0.93899 0.0969902 0.218701 0.247104" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.103577 0.0328304 0.001" pos="0.153215 -0.834521 0.709912" quat="0.878485 -0.0107218 0.169957 -0.44639" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108146 0.0455999 0.001" pos="0.0442317 -0.839027 0.64424" quat="0.476096 0.116883 -0.0961485 -0.866271" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0931428 0.0365381 0.001" pos="0.244968 -0.417205 0.701965" quat="0.77623 -0.183058 -0.42263 -0.430513" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0423367 0.015 0.001" pos="-0.0704477 -0.485048 0.759636" quat="0.0901507 0.256992 0.0619377 0.960204" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111741 0.0338519 0.001" pos="0.100864 -0.870256 0.615852" quat="0.6847 0.0964908 0.30933 -0.652832" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.118808 0.05 0.001" pos="0.282764 -0.268673 0.54904" quat="0.836015 -0.249162 0.121105 0.473636" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0614111 0.0241321 0.001" pos="0.188981 -0.736441 0.683344" quat="0.991285 -0.0109863 -0.110135 0.0714385" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0665278 0.0292732 0.001" pos="0.103067 -0.827762 0.636669" quat="0.697692 0.0193033 0.380066 -0.606963" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0428508 0.0153928 0.001" pos="0.00534009 -0.544008 0.717543" quat="0.839804 0.225471 -0.123277 -0.47822" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0414049 0.015 0.001" pos="0.109759 -0.361666 0.647336" quat="0.231643 0.264095 -0.170073 0.92069" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0940474 0.0325387 0.001" pos="-0.120479 -0.525329 0.720909" quat="0.0792555 -0.291213 0.423474 -0.854157" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0954566 0.0367461 0.001" pos="0.302827 -0.452488 0.601034" quat="0.88841 -0.049905 0.161129 0.426937" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123377 0.0387047 0.001" pos="-0.140884 -0.264137 0.623505" quat="0.565779 -0.303253 -0.162332 0.749387" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0573679 0.0203769 0.001" pos="0.0732466 -0.805697 0.807145" quat="0.416517 -0.24153 -0.0252436 -0.876093" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0410977 0.0155225 0.001" pos="-0.0743111 -0.39488 0.704026" quat="0.725641 0.505774 -0.291219 0.364456" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0534344 0.0178895 0.001" pos="0.259795 -0.328964 0.605961" quat="0.820961 -0.110187 0.0402498 0.558805" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.121921 0.043937 0.001" pos="-0.0958573 -0.403256 0.795903" quat="0.426279 0.225967 -0.136404 0.865228" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0933534 0.0392437 0.001" pos="0.158603 -0.273067 0.560024" quat="0.672751 0.233429 0.607943 0.351172" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0966919 0.0367919 0.001" pos="0.00844634 -0.786421 0.710097" quat="0.243356 -0.179317 -0.119547 -0.945691" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0515754 0.017892 0.001" pos="0.300691 -0.545039 0.605291" quat="0.806522 -0.497058 0.30827 0.086171" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0646463 0.0253514 0.001" pos="0.22111 -0.314082 0.653297" quat="0.512513 0.32358 0.2097 0.767237" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0702832 0.0248512 0.001" pos="-0.094393 -0.314278 0.674024" quat="0.784736 0.0951874 -0.0304866 0.611719" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.062064 0.0250944 0.001" pos="0.145689 -0.387037 0.687459" quat="-0.0261493 0.683154 0.0443727 0.728456" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.109486 0.0355615 0.001" pos="0.213249 -0.769663 0.723437" quat="0.981886 0.0867408 0.129536 -0.107688" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0774972 0.0317255 0.001" pos="-0.0978468 -0.477787 0.779202" quat="0.108556 -0.227421 -0.359404 -0.898512" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111421 0.0481766 0.001" pos="-0.194255 -0.308602 0.605251" quat="0.357418 -0.290988 -0.0425156 0.886437" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.096974 0.0308868 0.001" pos="0.193487 -0.271452 0.562035" quat="0.777706 0.230245 0.503284 0.298105" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.10946 0.0489821 0.001" pos="0.197646 -0.745427 0.769684" quat="0.920333 0.131729 -0.340333 0.140741" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0845911 0.0273809 0.001" pos="0.314592 -0.455401 0.6396" quat="0.855853 0.361635 -0.186201 -0.319476" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11778 0.0455706 0.001" pos="0.256474 -0.37005 0.704353" quat="0.933668 -0.122888 -0.334727 -0.0334702" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0968057 0.0303806 0.001" pos="0.145786 -0.345651 0.745379" quat="0.243625 0.620807 -0.249143 0.702263" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0839336 0.0355044 0.001" pos="0.103454 -0.336323 0.712003" quat="0.099474 0.467996 0.013827 0.878005" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100584 0.0393659 0.001" pos="-0.00841895 -0.7756 0.776098" quat="0.0658163 -0.250761 -0.234697 -0.936859" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.103777 0.0400917 0.001" pos="0.033464 -0.846251 0.650354" quat="0.383689 0.334403 -0.272229 -0.816608" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0822314 0.0356615 0.001" pos="0.114411 -0.275104 0.603974" quat="0.466296 -0.122626 0.120048 0.867824" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0549136 0.0165104 0.001" pos="-0.069146 -0.54429 0.752389" quat="0.386874 -0.0941687 -0.135657 -0.907225" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0818685 0.0265056 0.001" pos="0.313897 -0.356651 0.614394" quat="0.962611 -0.270139 0.0134202 0.0149867" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.108714 0.0366137 0.001" pos="0.183522 -0.247242 0.581538" quat="0.597303 -0.127966 0.0397955 0.790741" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.101693 0.0328746 0.001" pos="0.227704 -0.506344 0.751867" quat="0.516613 0.418752 -0.449522 0.596396" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108322 0.0440548 0.001" pos="-0.195371 -0.3486 0.655351" quat="0.26027 -0.0163863 0.202073 0.944011" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.121109 0.0408376 0.001" pos="0.225974 -0.446386 0.708253" quat="0.609035 -0.449524 -0.262412 -0.598452" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0825507 0.0319082 0.001" pos="-0.0844545 -0.566852 0.763196" quat="0.380927 -0.165606 0.0486001 -0.908354" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.101473 0.0451408 0.001" pos="-0.0151461 -0.819655 0.731141" quat="0.203497 -0.0150646 -0.201676 -0.957961" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.103519 0.0314643 0.001" pos="0.254588 -0.426406 0.702564" quat="0.755333 0.318663 -0.562746 -0.106033" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0856141 0.0343141 0.001" pos="0.241024 -0.462444 0.698021" quat="0.685735 0.154092 -0.579385 -0.412717" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0949515 0.0344343 0.001" pos="0.083016 -0.672963 0.838904" quat="0.634836 0.192237 -0.383902 0.642376" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0607653 0.0200471 0.001" pos="0.176422 -0.772751 0.743338" quat="0.954682 0.194251 0.140469 -0.176403" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.117793 0.0436307 0.001" pos="-0.104604 -0.554366 0.792732" quat="0.348054 -0.228556 -0.0733268 -0.906225" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0769828 0.0319424 0.001" pos="0.16902 -0.747473 0.745232" quat="0.986647 0.0518583 -0.103219 0.114819" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.118357 0.0479721 0.001" pos="0.219169 -0.49656 0.824677" quat="0.795557 0.164721 -0.226897 0.537099" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0579378 0.0193893 0.001" pos="-0.159524 -0.431949 0.688919" quat="0.187427 -0.02807 -0.10335 -0.976423" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0524516 0.0192541 0.001" pos="0.244015 -0.501374 0.67678" quat="0.914408 0.0173753 -0.100229 0.391803" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.121806 0.0448689 0.001" pos="0.106876 -0.538104 0.725005" quat="0.987417 0.00685256 -0.00390321 -0.157939" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0719219 0.0253879 0.001" pos="0.129182 -0.602416 0.823076" quat="-0.107037 -0.487182 0.228917 -0.835939" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0776749 0.0277123 0.001" pos="0.176073 -0.766642 0.79526" quat="0.922753 0.258287 -0.174229 0.226844" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.122816 0.05 0.001" pos="0.0602902 -0.28559 0.57827" quat="0.334524 -0.234938 -0.224648 0.884551" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.119121 0.0391444 0.001" pos="0.0369513 -0.85348 0.702496" quat="0.637916 -0.00513875 -0.0434068 -0.768865" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0667977 0.0219327 0.001" pos="0.0520712 -0.80389 0.804619" quat="0.405842 -0.185504 -0.15387 -0.881592" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.112444 0.0446774 0.001" pos="0.0811765 -0.875749 0.773237" quat="0.58774 -0.275018 0.291552 -0.702797" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0591389 0.0181815 0.001" pos="0.161258 -0.671116 0.792026" quat="0.432683 -0.374204 0.277478 -0.771856" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0472835 0.0183236 0.001" pos="0.102652 -0.70421 0.809816" quat="0.714175 -0.0292955 -0.494289 0.494747" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0582984 0.0249211 0.001" pos="-0.102764 -0.339898 0.617059" quat="0.654844 0.0709042 0.257478 0.707006" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0474753 0.0213581 0.001" pos="0.135001 -0.758593 0.758279" quat="0.817463 0.423747 -0.272532 0.279141" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0503203 0.0193925 0.001" pos="0.158753 -0.586969 0.819838" quat="0.204526 0.523061 -0.0726998 0.824191" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.112418 0.0423497 0.001" pos="0.197206 -0.815589 0.672922" quat="0.893132 -0.347368 0.155612 -0.239658" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0988499 0.0378173 0.001" pos="0.234745 -0.256505 0.570799" quat="0.758237 -0.0503822 0.231174 0.607533" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.105908 0.0345729 0.001" pos="0.124899 -0.869468 0.621775" quat="0.683939 0.316473 0.123564 -0.645604" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.122182 0.0490604 0.001" pos="0.0867092 -0.699943 0.822511" quat="0.662297 0.214293 -0.530476 0.483773" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0661852 0.0264823 0.001" pos="0.0984178 -0.704943 0.838412" quat="0.613068 0.2003 -0.430829 0.631201" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0951431 0.0324024 0.001" pos="0.0465191 -0.89166 0.738513" quat="0.441854 -0.272357 0.547858 -0.656078" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0864444 0.0344262 0.001" pos="0.172631 -0.424436 0.696252" quat="0.315859 -0.424906 -0.131625 -0.838071" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0477652 0.0204588 0.001" pos="-0.00105277 -0.553506 0.722073" quat="0.782424 0.260044 -0.183549 -0.535256" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0780987 0.0247608 0.001" pos="0.181392 -0.81342 0.720711" quat="0.918631 -0.342626 0.188607 -0.0561335" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0900919 0.0393548 0.001" pos="-0.1857 -0.465082 0.703268" quat="0.431286 0.00431451 -0.434991 -0.790416" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0748363 0.0289604 0.001" pos="0.0241887 -0.424984 0.762585" quat="0.778623 0.382253 0.0418333 0.495861" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0852031 0.0274507 0.001" pos="0.0651947 -0.884848 0.724179" quat="0.556184 -0.185211 0.463205 -0.664678" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.041706 0.0173779 0.001" pos="0.112274 -0.847682 0.728525" quat="0.727961 0.268877 0.131751 -0.616782" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.073573 0.0295157 0.001" pos="0.258029 -0.55113 0.78252" quat="0.876075 -0.330297 -0.175901 0.304065" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0589804 0.0177234 0.001" pos="0.134507 -0.691061 0.793318" quat="0.85534 0.10098 -0.184835 0.473321" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0741879 0.0247979 0.001" pos="0.252436 -0.604663 0.792284" quat="0.817199 0.308481 -0.380852 -0.303278" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103272 0.0411819 0.001" pos="0.205397 -0.264926 0.604403" quat="0.640619 -0.199236 -0.152051 0.725805" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.104945 0.0439322 0.001" pos="0.0270267 -0.601689 0.714095" quat="0.809571 -0.248264 0.156207 -0.508487" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102502 0.0335465 0.001" pos="-0.135539 -0.292925 0.613916" quat="0.540694 -0.29843 -0.136156 0.774629" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0521695 0.0226998 0.001" pos="0.0589244 -0.738441 0.755924" quat="0.193417 0.472712 -0.020935 0.859474" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109235 0.0329565 0.001" pos="-0.0206225 -0.46917 0.761871" quat="0.854431 0.238713 -0.424516 -0.18097" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0536038 0.0181712 0.001" pos="0.00563504 -0.435245 0.720704" quat="0.723716 0.470306 0.101465 0.494724" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0436542 0.0169293 0.001" pos="0.0435434 -0.754047 0.733834" quat="-0.0818054 0.297765 0.366531 0.877667" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0849648 0.031184 0.001" pos="0.185421 -0.266552 0.596149" quat="0.546651 -0.208355 -0.112278 0.803215" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0750165 0.0288981 0.001" pos="-0.143387 -0.349164 0.591558" quat="0.466404 0.0667487 0.605917 0.640996" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0942565 0.0283983 0.001" pos="0.156748 -0.743682 0.800186" quat="0.866197 0.218446 -0.367989 0.258006" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.119203 0.0384526 0.001" pos="-0.0512135 -0.615357 0.748108" quat="0.613905 0.100586 -0.297599 -0.724181" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0966469 0.0366373 0.001" pos="0.107146 -0.365813 0.711912" quat="0.249776 0.467949 -0.241702 0.812537" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0451074 0.015 0.001" pos="-0.0813129 -0.485648 0.714115" quat="-0.00958787 -0.249824 0.0673234 -0.9659" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0644286 0.0277643 0.001" pos="-0.0770865 -0.361119 0.719481" quat="0.663879 0.544927 -0.179133 0.479824" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0966068 0.0329568 0.001" pos="0.164038 -0.569406 0.878264" quat="0.328861 0.496029 -0.144202 0.790576" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0572522 0.021526 0.001" pos="-0.0229324 -0.425575 0.728861" quat="0.715299 0.15516 -0.152325 0.664131" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.050665 0.0211012 0.001" pos="0.200051 -0.311788 0.600458" quat="0.899676 -0.098558 0.24879 0.344925" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0987636 0.0370306 0.001" pos="0.15982 -0.285902 0.63556" quat="0.455186 0.201497 0.182312 0.847919" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.10216 0.0329539 0.001" pos="-0.176327 -0.302421 0.614381" quat="0.506054 -0.100532 0.279762 0.809652" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0880231 0.0296778 0.001" pos="0.208885 -0.775473 0.628603" quat="0.815607 0.527715 0.107211 -0.211678" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0482283 0.0215308 0.001" pos="0.107166 -0.8168 0.77548" quat="0.55902 0.385723 -0.421461 -0.600904" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.094676 0.0290853 0.001" pos="0.293483 -0.47775 0.664207" quat="0.83583 -0.201314 -0.0699419 -0.505933" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.113923 0.0360475 0.001" pos="0.0266944 -0.741072 0.862015" quat="-0.0794243 0.452487 0.200333 0.86534" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0529875 0.016487 0.001" pos="0.227341 -0.364685 0.636961" quat="0.975559 -0.193442 -0.102849 0.016956" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.089908 0.0352996 0.001" pos="-0.0544709 -0.336226 0.71508" quat="0.846611 0.155701 -0.236937 0.450409" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0759552 0.032587 0.001" pos="0.287868 -0.425967 0.583127" quat="0.865382 -0.477275 0.0513237 -0.143834" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0715399 0.0249421 0.001" pos="0.318569 -0.552412 0.596277" quat="0.928988 0.18094 0.274709 -0.169636" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0626057 0.0202835 0.001" pos="0.281322 -0.326768 0.59014" quat="0.945146 -0.162644 0.129192 0.252102" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0690568 0.0229949 0.001" pos="-0.0861791 -0.446763 0.743064" quat="0.315584 0.190193 -0.249286 0.895595" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0954938 0.0363221 0.001" pos="0.198336 -0.688371 0.777573" quat="0.953297 0.0280343 -0.0368333 0.298467" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.105178 0.0405471 0.001" pos="0.124057 -0.359219 0.684227" quat="0.0521788 0.347785 0.169029 0.920735" material="leaf"/>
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
    <body name="avocado" pos="0.00135236 -0.339423 0.561708" quat="0.991026 0.0194352 -0.132249 0">
      <geom name="avocado_body" type="ellipsoid" size="0.020966 0.020966 0.0235827" pos="0 0 -0.00668333" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0150203 0.0150203 0.021477" pos="0 0 0.00878904" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.028266 0.00087352 -0.00185913 0.0520694" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00087352 -0.00185913 0.0520694 0.00349408 -0.00743654 0.0758728" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00349408 -0.00743654 0.0758728 0.00786168 -0.0167322 0.0996762" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00804715 -0.0246134 0.590792" xyaxes="-0.999555 -0.0298444 0 0.00274434 -0.091914 0.995763" fovy="69.4"/>
  </worldbody>
</mujoco>
