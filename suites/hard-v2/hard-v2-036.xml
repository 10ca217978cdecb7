<mujoco model="hard-v2-036">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.364785" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.364785 0.139264 -0.543817 0.613422" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.139264 -0.543817 0.613422 0.24574 -0.660124 0.762777" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.24574 -0.660124 0.762777 0.310863 -0.683081 0.902498" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.24574 -0.660124 0.762777 0.303159 -0.763428 0.869842" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.24574 -0.660124 0.762777 0.36286 -0.742537 0.834269" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.139264 -0.543817 0.613422 0.21702 -0.601359 0.80865" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.21702 -0.601359 0.80865 0.292037 -0.549113 0.933679" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.21702 -0.601359 0.80865 0.232183 -0.632878 0.956089" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.139264 -0.543817 0.613422 0.183055 -0.470806 0.792446" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.183055 -0.470806 0.792446 0.154599 -0.442086 0.912405" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.183055 -0.470806 0.792446 0.175566 -0.446107 0.921742" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.364785 0.0335736 -0.406201 0.615613" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0335736 -0.406201 0.615613 -0.0426059 -0.342026 0.792727" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0426059 -0.342026 0.792727 -0.0422543 -0.334422 0.80276" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0426059 -0.342026 0.792727 -0.0542376 -0.336746 0.805894" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0426059 -0.342026 0.792727 -0.0442973 -0.343195 0.818749" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0335736 -0.406201 0.615613 0.112186 -0.373814 0.795407" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.112186 -0.373814 0.795407 0.123838 -0.352452 0.825668" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.112186 -0.373814 0.795407 0.113724 -0.354979 0.831647" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.112186 -0.373814 0.795407 0.154708 -0.384901 0.865673" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0335736 -0.406201 0.615613 0.0787111 -0.293891 0.682751" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.364785 -0.0415181 -0.511253 0.515794" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0415181 -0.511253 0.515794 -0.0548803 -0.547068 0.628025" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0548803 -0.547068 0.628025 -0.0494396 -0.571196 0.696855" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0548803 -0.547068 0.628025 -0.10766 -0.542674 0.70201" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0415181 -0.511253 0.515794 -0.034386 -0.484953 0.634676" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.034386 -0.484953 0.634676 -0.0251368 -0.428448 0.683746" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.034386 -0.484953 0.634676 -0.00562721 -0.440111 0.690283" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.034386 -0.484953 0.634676 -0.0098222 -0.486065 0.716177" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0415181 -0.511253 0.515794 -0.102834 -0.435615 0.591053" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.102834 -0.435615 0.591053 -0.148523 -0.368393 0.613783" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.102834 -0.435615 0.591053 -0.155268 -0.372103 0.605112" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.102834 -0.435615 0.591053 -0.128771 -0.366258 0.60148" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.364785 -0.0245241 -0.581584 0.517576" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0245241 -0.581584 0.517576 -0.0709843 -0.654733 0.594948" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0709843 -0.654733 0.594948 -0.0908608 -0.716515 0.65909" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0709843 -0.654733 0.594948 -0.118983 -0.704981 0.611007" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0245241 -0.581584 0.517576 -0.102208 -0.555884 0.587919" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.102208 -0.555884 0.587919 -0.171625 -0.55878 0.635003" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.102208 -0.555884 0.587919 -0.143338 -0.569776 0.64716" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.102208 -0.555884 0.587919 -0.152537 -0.515069 0.602625" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0245241 -0.581584 0.517576 -0.000221074 -0.593018 0.640626" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.000221074 -0.593018 0.640626 0.0176229 -0.637353 0.716594" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.000221074 -0.593018 0.640626 -0.0153687 -0.57403 0.713599" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.364785 0.0612385 -0.590783 0.51696" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0612385 -0.590783 0.51696 0.16004 -0.588784 0.593643" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.16004 -0.588784 0.593643 0.232917 -0.607915 0.628984" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.16004 -0.588784 0.593643 0.20551 -0.560058 0.653304" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.16004 -0.588784 0.593643 0.239553 -0.550593 0.616744" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.0069282" fromto="0.0612385 -0.590783 0.51696 0.122262 -0.560202 0.633453" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="0.122262 -0.560202 0.633453 0.166747 -0.508604 0.690098" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.122262 -0.560202 0.633453 0.121866 -0.544874 0.724967" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.0069282" fromto="0.0612385 -0.590783 0.51696 0.13035 -0.707904 0.563423" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="0.13035 -0.707904 0.563423 0.193336 -0.768176 0.559028" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.00489898" fromto="0.13035 -0.707904 0.563423 0.146516 -0.782379 0.630826" material="bark"/>
    <geom name="branch_55" type="capsule" size="0.003" fromto="0.0460348 -0.375195 0.634148 0.0668788 -0.374243 0.618542" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0857921 0.0262385 0.001" pos="-0.0283625 -0.693861 0.724844" quat="0.882681 -0.0694776 -0.464807 -0.00111358" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.051886 0.0230046 0.001" pos="0.0377878 -0.594256 0.7634" quat="0.788328 0.172932 -0.341563 0.48163" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0506745 0.0225404 0.001" pos="0.144173 -0.398934 0.865249" quat="0.808779 -0.28396 -0.242494 -0.454357" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0646231 0.0233849 0.001" pos="-0.179712 -0.362209 0.547807" quat="0.151195 -0.342503 0.0230919 0.926984" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.083203 0.034191 0.001" pos="0.306676 -0.455007 0.913901" quat="0.763244 -0.033015 0.084398 0.639723" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0697353 0.0267798 0.001" pos="0.247867 -0.799359 0.615897" quat="0.906439 0.0119524 -0.372816 -0.198074" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.086616 0.0265145 0.001" pos="0.091845 -0.451568 0.712347" quat="0.563827 0.184241 0.187358 0.782976" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0842182 0.0314809 0.001" pos="0.0189092 -0.356341 0.838496" quat="0.0910946 0.137591 -0.235553 0.95775" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.10334 0.0321815 0.001" pos="0.0716398 -0.387782 0.924167" quat="0.373979 -0.379991 -0.376125 -0.75781" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0690461 0.0242078 0.001" pos="0.0995705 -0.771991 0.695914" quat="0.00302755 0.477812 0.0505434 0.877002" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0893164 0.0362857 0.001" pos="-0.185432 -0.349931 0.522226" quat="0.16058 -0.416911 -0.0281247 0.894208" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0522567 0.0194199 0.001" pos="0.179698 -0.415834 0.802399" quat="0.916355 0.224369 0.0653775 -0.325081" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0441815 0.0171808 0.001" pos="-0.215952 -0.569576 0.597976" quat="0.167287 0.295343 0.209169 -0.91708" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117985 0.0458039 0.001" pos="0.122092 -0.229145 0.778932" quat="0.60782 -0.35915 -0.142208 0.693789" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0850831 0.0320383 0.001" pos="-0.147806 -0.358401 0.511228" quat="0.388092 -0.436572 0.215552 0.782513" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0810434 0.0309228 0.001" pos="0.150438 -0.569992 0.723202" quat="-0.10453 -0.5157 0.190392 -0.828781" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0427663 0.0152046 0.001" pos="0.220505 -0.528333 0.697701" quat="0.981779 -0.0376237 -0.0602767 -0.176243" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0723789 0.0259549 0.001" pos="0.0841618 -0.617973 0.745666" quat="0.333483 -0.415561 0.359602 -0.766018" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.10312 0.0336113 0.001" pos="-0.18923 -0.365562 0.51128" quat="0.36717 -0.297138 0.407546 0.781538" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0688026 0.0301795 0.001" pos="0.281228 -0.609307 0.634664" quat="0.938608 0.0509666 -0.171693 -0.294853" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0828789 0.0314659 0.001" pos="0.280866 -0.556851 0.534595" quat="0.852685 0.291588 0.415741 -0.122737" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0669564 0.0223525 0.001" pos="0.237333 -0.650782 0.698696" quat="0.547729 -0.476372 -0.205658 -0.656329" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0822452 0.0364743 0.001" pos="0.0210383 -0.344364 0.842888" quat="0.12463 0.105033 -0.249242 0.954628" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0783173 0.0235224 0.001" pos="0.155789 -0.530447 0.949023" quat="0.573347 -0.247979 -0.0322943 -0.780216" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0469756 0.0207678 0.001" pos="-0.0974423 -0.759416 0.600653" quat="0.744563 -0.292605 0.300991 -0.51905" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0922676 0.0328129 0.001" pos="0.312815 -0.599422 0.678019" quat="0.912773 0.0913169 -0.334511 -0.215891" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0405296 0.0178639 0.001" pos="-0.101622 -0.757094 0.60864" quat="0.800004 -0.0947475 0.0928736 -0.585142" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0619224 0.0219385 0.001" pos="0.0687169 -0.72669 0.60769" quat="0.0133292 -0.309919 0.308427 -0.899247" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0951437 0.0404842 0.001" pos="0.174695 -0.547205 0.921614" quat="0.65841 -0.3252 -0.0623715 -0.675908" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114335 0.0442448 0.001" pos="0.210453 -0.431599 0.639106" quat="0.717521 0.0653707 0.138405 0.67951" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0784639 0.0307816 0.001" pos="0.00831415 -0.644385 0.690264" quat="0.890959 -0.123108 0.0984182 -0.425853" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0643911 0.0258161 0.001" pos="0.155591 -0.816649 0.577569" quat="0.668983 -0.066707 -0.0813898 -0.73579" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0467093 0.0188741 0.001" pos="0.191286 -0.507392 0.630885" quat="0.933512 0.0239876 0.283318 0.218429" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0689549 0.0265618 0.001" pos="-0.0711079 -0.7759 0.608296" quat="0.725176 -0.248087 0.44211 -0.465952" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.092611 0.0379306 0.001" pos="0.218354 -0.631797 0.9181" quat="0.377491 0.239005 -0.431629 0.783628" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0680012 0.0204751 0.001" pos="-0.208937 -0.356331 0.606203" quat="0.0900609 -0.00165174 -0.372889 0.923494" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0547768 0.0175612 0.001" pos="0.136717 -0.400195 0.87956" quat="0.75781 -0.300807 -0.24478 -0.524711" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.078657 0.0348723 0.001" pos="0.253965 -0.525589 0.697942" quat="0.790465 0.119895 -0.527787 0.286759" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0693831 0.026949 0.001" pos="0.204304 -0.741583 0.487887" quat="0.855562 -0.123607 0.499974 0.0525415" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0823371 0.0273903 0.001" pos="-0.109678 -0.562556 0.705082" quat="0.0711517 0.0129373 0.0963896 0.992713" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.109708 0.0435365 0.001" pos="-0.0119423 -0.807019 0.636959" quat="0.871621 0.219698 -0.0393838 -0.436416" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0547456 0.0178696 0.001" pos="0.181523 -0.382133 0.893907" quat="0.805178 0.0241087 -0.048609 0.590545" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0696256 0.0281727 0.001" pos="-0.110659 -0.294415 0.602047" quat="0.825618 -0.192017 -0.0421558 0.528874" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0516779 0.0212846 0.001" pos="0.0460688 -0.286801 0.618181" quat="0.597638 -0.199356 0.207954 0.748226" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11166 0.0477701 0.001" pos="0.313385 -0.75664 0.596793" quat="0.97312 -0.168123 -0.156301 0.0184938" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.122582 0.05 0.001" pos="-0.111636 -0.427669 0.787959" quat="0.241154 0.268015 -0.0463985 0.93159" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0568847 0.0215676 0.001" pos="0.163197 -0.506839 0.651754" quat="0.566495 0.0586711 -0.172599 0.803648" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0731484 0.0282846 0.001" pos="0.0600789 -0.417107 0.699054" quat="0.98565 -0.116354 -0.104616 0.0633287" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0713641 0.026228 0.001" pos="0.123758 -0.507588 0.953283" quat="0.431691 -0.117059 -0.185758 -0.874891" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0988834 0.0371925 0.001" pos="-0.081873 -0.678574 0.685224" quat="0.589329 -0.109394 0.194848 -0.776375" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0431339 0.0186641 0.001" pos="0.175178 -0.332962 0.881884" quat="0.817927 0.0840147 -0.113172 0.55779" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0770166 0.023936 0.001" pos="0.307835 -0.626505 0.970665" quat="0.787211 0.137636 -0.438906 -0.410751" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0927239 0.031908 0.001" pos="0.0952853 -0.639457 0.769149" quat="0.613579 -0.0120887 -0.319997 -0.721787" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.121584 0.0477074 0.001" pos="0.429356 -0.692967 0.733783" quat="0.898594 -0.34419 0.229156 0.146795" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0762773 0.0245546 0.001" pos="0.0656932 -0.321848 0.754364" quat="0.58063 0.404387 -0.558142 0.433379" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0689152 0.0221201 0.001" pos="0.366877 -0.552888 0.901703" quat="0.680476 -0.721241 0.0862551 0.0965565" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0769283 0.0232652 0.001" pos="-0.086003 -0.508821 0.758979" quat="0.239418 -0.196636 -0.411689 -0.857045" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0798149 0.0321199 0.001" pos="0.0719925 -0.439325 0.642948" quat="0.924374 -0.343482 0.0850271 0.142557" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.114051 0.0499844 0.001" pos="-0.0594051 -0.462519 0.676745" quat="0.55268 -0.0410078 0.00267811 0.83238" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.121971 0.0433111 0.001" pos="0.434281 -0.78761 0.838484" quat="0.985423 0.0871218 0.107401 -0.0990757" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106711 0.0331433 0.001" pos="0.205066 -0.818492 0.841146" quat="0.404478 0.149253 -0.413993 -0.801705" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.117806 0.0497119 0.001" pos="0.129926 -0.577522 0.709417" quat="0.976952 0.0894396 -0.132046 0.141877" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.072975 0.0237894 0.001" pos="-0.119617 -0.742904 0.576811" quat="0.345446 0.381609 -0.228172 -0.826426" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0601808 0.0242992 0.001" pos="0.428122 -0.705446 0.838423" quat="0.943225 0.210616 0.0277238 0.25534" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0892443 0.0393731 0.001" pos="0.0569046 -0.827278 0.659475" quat="0.23676 -0.118874 -0.098798 -0.959194" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.123898 0.0456514 0.001" pos="0.171103 -0.756819 0.970255" quat="0.518038 -0.108468 0.0784572 -0.844817" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109394 0.0481481 0.001" pos="-0.0908161 -0.805136 0.551367" quat="0.73736 0.19024 0.147131 -0.631238" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.113615 0.0353921 0.001" pos="-0.238903 -0.493499 0.62154" quat="0.300396 -0.025454 0.0707146 0.950849" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0812158 0.0365012 0.001" pos="0.236551 -0.828914 0.885921" quat="0.401702 0.0256243 -0.30104 -0.864496" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.115765 0.0422623 0.001" pos="0.292617 -0.727629 0.496626" quat="0.949249 -0.147038 0.230427 0.155595" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0726309 0.0247061 0.001" pos="0.17591 -0.79474 0.485776" quat="0.717479 0.0235474 0.581113 -0.383377" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0977373 0.0342429 0.001" pos="-0.192212 -0.696953 0.704421" quat="0.0906277 0.205629 -0.00753316 0.974396" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107072 0.039764 0.001" pos="-0.252171 -0.358373 0.55021" quat="-0.0274026 -0.272609 -0.24616 0.929698" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0945865 0.0388828 0.001" pos="0.0554368 -0.384833 0.623977" quat="0.67597 -0.600058 -0.0403213 0.425875" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0459533 0.0170314 0.001" pos="0.260207 -0.720309 0.887272" quat="0.0223714 0.565321 0.0443542 0.823374" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.060636 0.0272626 0.001" pos="-0.101514 -0.471306 0.711857" quat="0.642139 0.261176 0.0596221 0.718255" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.107885 0.0438896 0.001" pos="0.213181 -0.519597 1.02318" quat="-0.0613341 0.418787 0.40544 0.810231" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0919117 0.0397096 0.001" pos="0.0137565 -0.324136 0.851491" quat="0.161274 0.0821342 -0.119072 0.976251" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0556257 0.0224755 0.001" pos="0.172084 -0.453339 0.867223" quat="0.758161 -0.219572 0.157396 -0.59347" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.10389 0.0444327 0.001" pos="0.218862 -0.790383 0.449092" quat="0.621945 0.501452 0.356002 -0.484761" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0463745 0.0170455 0.001" pos="-0.181803 -0.57995 0.601024" quat="0.0876878 0.211971 -0.211574 -0.950061" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122735 0.0453518 0.001" pos="-0.186801 -0.654655 0.697504" quat="0.456193 -0.0218446 0.0656808 -0.887185" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.123559 0.0422817 0.001" pos="-0.278185 -0.520663 0.55506" quat="0.253281 -0.226542 0.362904 0.867657" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0811471 0.0323095 0.001" pos="0.383803 -0.766857 0.826366" quat="0.927902 0.329958 0.0892473 -0.148864" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.123787 0.0486124 0.001" pos="0.237034 -0.806263 0.656849" quat="0.874502 0.0596647 -0.411213 -0.250181" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0996775 0.0441072 0.001" pos="0.184969 -0.281411 0.904723" quat="0.756067 -0.245567 -0.379046 0.473691" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0928784 0.0343482 0.001" pos="-0.115513 -0.577896 0.681273" quat="0.0257089 0.0181928 0.0041823 0.999495" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104498 0.0427972 0.001" pos="0.135723 -0.630162 0.733336" quat="0.953748 0.290722 -0.0584023 0.0493511" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.105789 0.0319047 0.001" pos="0.344261 -0.693662 0.921673" quat="0.766302 0.177907 -0.577495 0.218244" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.115754 0.0479012 0.001" pos="0.245257 -0.388757 0.850337" quat="0.98299 -0.0663991 -0.103597 -0.136343" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0488685 0.0195736 0.001" pos="0.386758 -0.702997 0.8676" quat="0.88701 -0.103025 -0.395131 0.215573" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0893304 0.0347926 0.001" pos="-0.0140559 -0.35064 0.619284" quat="0.664582 -0.343985 0.0683398 0.659799" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116749 0.0401621 0.001" pos="0.0330551 -0.408764 0.887503" quat="0.145566 -0.0208776 0.0120144 0.989055" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0698034 0.0282749 0.001" pos="0.16662 -0.559481 0.728662" quat="-0.0181395 0.519977 0.0363093 0.853215" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0440107 0.0181416 0.001" pos="-0.11856 -0.486233 0.705319" quat="0.449117 0.421711 0.454164 0.643575" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.124577 0.05 0.001" pos="0.138577 -0.518425 0.900902" quat="0.66194 -0.0866695 -0.102738 -0.737407" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0431017 0.015 0.001" pos="0.181258 -0.620727 0.653466" quat="0.555218 -0.470253 -0.253558 -0.637419" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0686405 0.0235364 0.001" pos="0.11402 -0.381282 0.87454" quat="0.409889 -0.213492 -0.32776 0.824006" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0982749 0.0386093 0.001" pos="0.288625 -0.51668 0.6322" quat="0.903473 0.000215393 -0.0533828 0.425308" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0796246 0.0326941 0.001" pos="0.291571 -0.567083 0.98884" quat="0.901348 -0.0406672 -0.211911 0.375516" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.083923 0.034465 0.001" pos="0.263151 -0.621458 0.959136" quat="0.528055 -0.00883554 -0.633169 0.565842" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0860263 0.0260522 0.001" pos="0.331582 -0.6261 0.972828" quat="0.982612 -0.162543 -0.0875579 0.0196539" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.115961 0.036097 0.001" pos="0.153285 -0.311144 0.914225" quat="0.654198 -0.258858 -0.270624 0.657099" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113196 0.0396994 0.001" pos="-0.231372 -0.477021 0.567503" quat="0.383112 -0.123863 0.213788 0.890044" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110603 0.0331937 0.001" pos="-0.0908509 -0.409958 0.777482" quat="0.0450089 0.398391 0.200301 0.893945" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0821047 0.0334347 0.001" pos="0.044581 -0.402118 0.620549" quat="0.880263 -0.229087 0.156578 0.384888" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0427681 0.0167332 0.001" pos="0.277007 -0.664071 0.942938" quat="0.949224 0.0174867 -0.0227792 -0.313288" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.077408 0.0270222 0.001" pos="0.229681 -0.791044 0.605009" quat="0.986039 -0.0348482 0.0477991 -0.155655" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.123748 0.0401034 0.001" pos="0.247627 -0.862513 0.579778" quat="0.862522 -0.347025 0.299505 -0.214304" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0836495 0.0334602 0.001" pos="-0.0903154 -0.755292 0.674171" quat="0.743362 -0.00537188 -0.468941 -0.476947" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0589681 0.0240873 0.001" pos="0.196299 -0.340222 0.823418" quat="0.953323 -0.103765 0.0289233 0.282085" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.099841 0.0352249 0.001" pos="0.0336284 -0.382712 0.719832" quat="0.827357 -0.149014 -0.181501 0.510228" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0590222 0.019496 0.001" pos="0.112424 -0.300832 0.747863" quat="0.817946 0.245586 -0.510371 0.100859" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0782193 0.0236783 0.001" pos="0.322692 -0.622237 0.963459" quat="0.988341 0.115943 -0.0804957 0.0570993" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.105209 0.0373364 0.001" pos="0.338764 -0.79944 0.902603" quat="0.762813 -0.19495 0.141975 -0.599961" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0663346 0.0240659 0.001" pos="0.0147524 -0.562533 0.728986" quat="0.766475 0.252165 -0.274764 -0.522908" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0598128 0.0188197 0.001" pos="-0.176635 -0.348339 0.651487" quat="0.160177 0.376038 0.0226349 0.912374" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0913414 0.0274067 0.001" pos="0.268492 -0.578075 0.525644" quat="0.910733 -0.0632367 0.408016 -0.00945892" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0517232 0.0198651 0.001" pos="0.0371908 -0.414631 0.676204" quat="0.974553 -0.160117 -0.0130429 0.156326" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0733234 0.0251374 0.001" pos="-0.0865834 -0.334797 0.599787" quat="0.750665 -0.338486 -0.262045 0.503251" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0863419 0.0328376 0.001" pos="-0.187619 -0.381099 0.681279" quat="0.0528483 0.471552 0.103927 0.874097" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.118173 0.0451005 0.001" pos="-0.170823 -0.616567 0.727558" quat="0.19405 -0.0812986 -0.192484 -0.95848" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0823875 0.0260393 0.001" pos="0.263779 -0.550397 0.997114" quat="0.748169 0.320095 -0.0332771 0.580237" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0670728 0.0211735 0.001" pos="0.20742 -0.828898 0.601457" quat="0.926209 0.114785 0.152906 -0.324933" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0564257 0.0181744 0.001" pos="-0.120095 -0.608865 0.689458" quat="0.549392 0.0132572 -0.142989 -0.823132" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0736284 0.030057 0.001" pos="0.083376 -0.491128 0.92817" quat="0.29674 -0.0794615 -0.100632 -0.946311" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0589889 0.0236372 0.001" pos="-0.129221 -0.314108 0.571262" quat="0.460432 -0.626806 -0.21006 0.592446" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.123541 0.0415576 0.001" pos="0.157782 -0.308058 0.895592" quat="0.69722 0.0964455 0.0873901 0.704943" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0611958 0.0239794 0.001" pos="-0.101953 -0.296316 0.835602" quat="0.346625 -0.038926 -0.413498 0.841044" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.065897 0.022483 0.001" pos="0.101673 -0.269094 0.613521" quat="0.773997 -0.325694 0.222992 0.495103" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0807798 0.0293381 0.001" pos="-0.0377259 -0.660695 0.703293" quat="0.839229 -0.0810144 -0.535454 0.0491936" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0972463 0.0302566 0.001" pos="0.0833492 -0.42743 0.70734" quat="0.958764 0.0863104 0.0250272 0.269621" material="leaf"/>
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
    <body name="avocado" pos="0.0349196 -0.387224 0.519756" quat="0.998014 -0.000211458 0.0629974 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0179115 0.0179115 0.0244673" pos="0 0 -0.000793169" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0171892 0.0171892 0.0242174" pos="0 0 0.00104307" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0232605 0.00214261 0.00143762 0.0495155" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00214261 0.00143762 0.0495155 0.00857045 0.00575048 0.0757704" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00857045 0.00575048 0.0757704 0.0192835 0.0129386 0.102025" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00711545 -0.108135 0.556575" xyaxes="-0.998312 -0.0580769 0 0.009471 -0.162802 0.986613" fovy="69.4"/>
  </worldbody>
</mujoco>
