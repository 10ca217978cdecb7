<mujoco model="hard-v2-176">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.251614" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.251614 0.137847 -0.513605 0.508536" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.137847 -0.513605 0.508536 0.313557 -0.574533 0.626555" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.313557 -0.574533 0.626555 0.429788 -0.563409 0.728315" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.313557 -0.574533 0.626555 0.47516 -0.55669 0.684666" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.313557 -0.574533 0.626555 0.436527 -0.663011 0.708351" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.137847 -0.513605 0.508536 0.235229 -0.447915 0.667465" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.235229 -0.447915 0.667465 0.275083 -0.434316 0.790608" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.235229 -0.447915 0.667465 0.26209 -0.417223 0.80085" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.235229 -0.447915 0.667465 0.34043 -0.454148 0.77186" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.137847 -0.513605 0.508536 0.253156 -0.43188 0.659298" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.253156 -0.43188 0.659298 0.362639 -0.352714 0.739136" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.253156 -0.43188 0.659298 0.291902 -0.349604 0.748428" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.253156 -0.43188 0.659298 0.296495 -0.411858 0.796791" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.251614 0.0282565 -0.408134 0.406743" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0282565 -0.408134 0.406743 0.0754066 -0.280553 0.448732" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0754066 -0.280553 0.448732 0.117224 -0.207764 0.435551" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0754066 -0.280553 0.448732 0.134886 -0.209126 0.440627" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0754066 -0.280553 0.448732 0.112384 -0.2234 0.517202" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0282565 -0.408134 0.406743 0.097938 -0.345237 0.476425" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.097938 -0.345237 0.476425 0.108523 -0.285922 0.535664" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.097938 -0.345237 0.476425 0.115389 -0.297098 0.541248" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.097938 -0.345237 0.476425 0.133939 -0.273585 0.495651" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0282565 -0.408134 0.406743 0.121954 -0.337059 0.475211" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.121954 -0.337059 0.475211 0.184822 -0.255794 0.492402" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.121954 -0.337059 0.475211 0.184889 -0.276936 0.470505" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.121954 -0.337059 0.475211 0.14609 -0.285032 0.540976" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.251614 -0.0393565 -0.463603 0.47068" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0393565 -0.463603 0.47068 -0.0796361 -0.465347 0.641993" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0796361 -0.465347 0.641993 -0.153596 -0.441423 0.752027" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0796361 -0.465347 0.641993 -0.159565 -0.502128 0.744366" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0393565 -0.463603 0.47068 -0.163092 -0.443138 0.570294" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.163092 -0.443138 0.570294 -0.278528 -0.411902 0.608638" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.163092 -0.443138 0.570294 -0.213106 -0.395193 0.647588" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0393565 -0.463603 0.47068 -0.13142 -0.37988 0.583253" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.13142 -0.37988 0.583253 -0.222479 -0.365379 0.66376" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.13142 -0.37988 0.583253 -0.160476 -0.301231 0.669073" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.251614 -0.0565685 -0.53968 0.49186" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.0565685 -0.53968 0.49186 -0.0758735 -0.547499 0.686833" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.0758735 -0.547499 0.686833 -0.136684 -0.580711 0.787005" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.0758735 -0.547499 0.686833 -0.147657 -0.539641 0.814215" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0565685 -0.53968 0.49186 -0.206339 -0.580273 0.612747" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.206339 -0.580273 0.612747 -0.241894 -0.601133 0.733446" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.206339 -0.580273 0.612747 -0.332678 -0.630787 0.650752" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.206339 -0.580273 0.612747 -0.262665 -0.64399 0.698524" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.012" fromto="0.01 -0.5 0.251614 0.0348692 -0.553997 0.389389" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0348692 -0.553997 0.389389 0.0973402 -0.611569 0.427475" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0973402 -0.611569 0.427475 0.141527 -0.629545 0.461396" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0973402 -0.611569 0.427475 0.134839 -0.671642 0.425035" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.0973402 -0.611569 0.427475 0.138301 -0.658775 0.423779" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00848528" fromto="0.0348692 -0.553997 0.389389 0.0772819 -0.53983 0.476881" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.006" fromto="0.0772819 -0.53983 0.476881 0.102 -0.520032 0.545693" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.006" fromto="0.0772819 -0.53983 0.476881 0.108741 -0.512536 0.519003" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="-0.0758735 -0.547499 0.686833 -0.00660519 -0.328044 0.663538" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0787154 0.0318638 0.001" pos="0.441405 -0.350991 0.688387" quat="0.879832 0.382281 0.262689 -0.103687" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0566547 0.0211313 0.001" pos="0.148688 -0.260514 0.431746" quat="0.777333 -0.262162 0.382014 0.425546" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0619912 0.0231274 0.001" pos="0.163577 -0.350517 0.553861" quat="0.836088 0.407129 -0.36138 -0.0678854" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0830123 0.0249209 0.001" pos="0.224774 -0.616466 0.411345" quat="0.954673 0.115235 0.271932 0.0370635" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0526848 0.0217037 0.001" pos="0.237131 -0.376539 0.780107" quat="0.375989 0.154906 -0.179864 0.895704" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0834724 0.0292315 0.001" pos="0.258889 -0.327504 0.729622" quat="0.472295 0.468259 0.431298 0.609633" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105718 0.0435925 0.001" pos="-0.144313 -0.560426 0.781438" quat="0.903191 0.247717 -0.256112 0.23935" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0616479 0.0234489 0.001" pos="0.099176 -0.223776 0.455687" quat="0.46885 -0.295435 -0.00703367 0.832375" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.12487 0.0497995 0.001" pos="-0.114615 -0.456888 0.86885" quat="0.796432 0.162425 -0.496674 0.30435" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104253 0.0358439 0.001" pos="0.02271 -0.2245 0.556282" quat="0.322113 0.0966938 0.066822 0.939377" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0695587 0.0283929 0.001" pos="0.338143 -0.488359 0.667974" quat="0.943017 -0.0574767 0.237802 -0.225533" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.102021 0.0381838 0.001" pos="0.403896 -0.738991 0.633318" quat="0.655854 0.337818 -0.0444483 -0.673616" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0702031 0.0242305 0.001" pos="-0.244522 -0.349571 0.586199" quat="0.398345 -0.257017 -0.0163056 0.88034" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0905612 0.0359442 0.001" pos="-0.320143 -0.33511 0.549356" quat="0.541797 -0.0966708 0.386187 0.74025" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10145 0.0321662 0.001" pos="0.0732647 -0.156645 0.3498" quat="0.515431 -0.291239 0.320508 0.739449" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0794346 0.0320157 0.001" pos="0.170176 -0.201156 0.422714" quat="0.67526 -0.114183 0.42782 0.589878" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0733124 0.0242562 0.001" pos="0.193089 -0.266035 0.534191" quat="0.939876 -0.314386 -0.0525137 0.122623" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.051415 0.0176319 0.001" pos="0.20121 -0.399289 0.808889" quat="0.163901 0.201999 0.0324475 0.965028" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103668 0.034924 0.001" pos="0.193053 -0.36785 0.844789" quat="0.392333 -0.021138 -0.618527 0.680479" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0479298 0.0188838 0.001" pos="0.132238 -0.681073 0.36929" quat="0.666381 0.25157 0.455641 -0.533892" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0810729 0.0307461 0.001" pos="0.349984 -0.335472 0.783015" quat="0.889731 0.0379738 0.0475222 0.452414" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0929913 0.0361747 0.001" pos="-0.330309 -0.581924 0.753941" quat="0.398713 0.152777 -0.339559 0.838085" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.103968 0.031927 0.001" pos="0.186645 -0.172635 0.519777" quat="0.844026 0.285068 -0.254824 0.37606" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0974159 0.0433807 0.001" pos="0.25772 -0.238785 0.408534" quat="0.907696 0.0180154 0.41245 0.0751612" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.050957 0.0191331 0.001" pos="0.43572 -0.543254 0.655343" quat="0.943587 0.0222263 0.269821 0.190648" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0690677 0.0283763 0.001" pos="0.438108 -0.570307 0.665967" quat="0.96351 -0.0783574 -0.0522115 0.250564" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.059763 0.0203549 0.001" pos="-0.306357 -0.620729 0.705779" quat="0.157515 0.0439746 -0.0087727 -0.986498" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0518616 0.0209698 0.001" pos="0.0990763 -0.690579 0.394007" quat="0.520507 0.304474 -0.0116473 -0.797642" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.104188 0.0436809 0.001" pos="0.366352 -0.239409 0.70234" quat="0.595632 -0.401001 -0.191362 0.669179" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0547352 0.0176951 0.001" pos="0.239044 -0.254303 0.449376" quat="0.87331 0.362752 0.307011 -0.107166" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102571 0.0429965 0.001" pos="0.471682 -0.669662 0.756214" quat="0.823243 0.0208053 -0.157893 -0.544892" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.124423 0.0408612 0.001" pos="0.157802 -0.468697 0.845584" quat="0.20468 -0.261131 -0.275179 -0.902327" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108584 0.0368821 0.001" pos="0.224433 -0.260298 0.710407" quat="0.437824 -0.261894 -0.304485 0.80437" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.12113 0.0433105 0.001" pos="0.415819 -0.795687 0.697368" quat="0.633355 0.180905 -0.156921 -0.735874" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.118423 0.040863 0.001" pos="0.274405 -0.227593 0.697351" quat="0.427068 -0.502041 -0.340226 0.670682" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0505578 0.0191029 0.001" pos="0.225436 -0.292701 0.470793" quat="0.990527 0.0365402 0.116371 -0.0630721" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0505393 0.0197333 0.001" pos="0.297827 -0.372914 0.793434" quat="0.81008 -0.131463 -0.11736 0.55921" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0830254 0.0291704 0.001" pos="0.333767 -0.266041 0.774678" quat="0.588966 0.0765206 -0.206796 0.777495" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0845848 0.028621 0.001" pos="-0.190974 -0.353439 0.731348" quat="0.532129 -0.0904896 -0.00669054 0.841787" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0860205 0.0281458 0.001" pos="0.42421 -0.485638 0.725016" quat="0.902739 0.315806 0.175018 -0.233876" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0886248 0.0378964 0.001" pos="-0.282598 -0.590445 0.784975" quat="0.523778 0.359831 -0.310825 0.7068" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.120548 0.038213 0.001" pos="-0.251737 -0.362783 0.704927" quat="0.282446 -0.217932 -0.152468 0.921674" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115069 0.05 0.001" pos="0.493865 -0.438212 0.677179" quat="0.822419 -0.0401163 -0.0389999 0.566124" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0941487 0.0341222 0.001" pos="0.316718 -0.309139 0.780655" quat="0.779712 0.120477 0.0677958 0.610687" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0743372 0.0239895 0.001" pos="0.20963 -0.233643 0.414099" quat="0.81657 0.140266 0.543726 0.133794" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0601017 0.0202352 0.001" pos="-0.145745 -0.566317 0.711492" quat="0.665306 -0.0172451 0.0612412 -0.743855" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.109382 0.0410205 0.001" pos="-0.193817 -0.299717 0.765435" quat="0.602505 0.5022 -0.184813 0.592138" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0651863 0.0291095 0.001" pos="0.0961014 -0.187231 0.384443" quat="0.580936 -0.276041 0.306006 0.701908" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0736835 0.0271928 0.001" pos="-0.207159 -0.375892 0.727406" quat="0.409468 -0.153805 -0.0229765 0.898973" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0408213 0.015 0.001" pos="-0.225815 -0.429625 0.689647" quat="0.341756 -0.518997 0.0810978 -0.779274" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0985709 0.0328146 0.001" pos="0.205769 -0.197198 0.397396" quat="0.545867 -0.542447 0.149238 0.620893" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0665375 0.0238428 0.001" pos="0.324829 -0.351173 0.798338" quat="0.523714 0.390611 -0.473745 0.590518" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0751793 0.0250617 0.001" pos="0.465819 -0.722682 0.649706" quat="0.729138 0.389112 0.135506 -0.546432" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0435081 0.0170978 0.001" pos="-0.276839 -0.634056 0.697678" quat="0.336989 -0.102092 0.385878 -0.85271" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.100948 0.0339718 0.001" pos="0.551107 -0.587047 0.602481" quat="0.832438 -0.366811 0.414549 0.0254111" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0891278 0.0302305 0.001" pos="0.211119 -0.362504 0.82546" quat="0.356859 0.277118 0.119814 0.884026" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119444 0.0456006 0.001" pos="0.243788 -0.306118 0.531787" quat="0.991682 0.120102 -0.0373984 0.0272795" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.050806 0.0163793 0.001" pos="0.147147 -0.660635 0.367558" quat="0.840203 -0.037687 0.532794 -0.0936414" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0876824 0.0346582 0.001" pos="0.0794805 -0.41453 0.521818" quat="0.595288 0.0783272 0.0750171 0.796159" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.121736 0.0397643 0.001" pos="0.404288 -0.492739 0.801595" quat="0.95054 -0.000567798 -0.0495487 -0.306624" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0576168 0.0198305 0.001" pos="0.252984 -0.281043 0.495392" quat="0.866292 0.467339 -0.166856 0.0573735" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.075924 0.0294135 0.001" pos="0.0924113 -0.72224 0.373526" quat="0.542681 0.170815 0.286092 -0.77102" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0680961 0.0268537 0.001" pos="-0.251122 -0.405818 0.595468" quat="0.186623 0.238326 -0.123209 -0.945088" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0878595 0.03583 0.001" pos="0.455706 -0.394881 0.727283" quat="0.947944 0.231949 0.00742859 -0.218049" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103821 0.0335251 0.001" pos="0.0688849 -0.562271 0.60796" quat="0.0457201 -0.63192 0.181873 -0.752004" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124973 0.05 0.001" pos="-0.0988529 -0.319026 0.729079" quat="0.72743 0.172232 -0.00970732 0.664144" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0836726 0.0314736 0.001" pos="-0.296512 -0.344985 0.678888" quat="0.590163 0.246132 -0.309687 0.703719" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0413951 0.015 0.001" pos="-0.168289 -0.251994 0.642707" quat="0.655945 0.0215166 0.377789 0.653107" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0732191 0.0309244 0.001" pos="0.226097 -0.356577 0.795437" quat="0.236317 0.343603 -0.389993 0.820973" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.110129 0.0384246 0.001" pos="0.41817 -0.384848 0.785696" quat="0.984958 -0.126698 0.0304129 0.11349" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0724909 0.0247037 0.001" pos="0.22366 -0.319129 0.695893" quat="0.462892 -0.0943238 -0.0923634 0.876529" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.108532 0.0458476 0.001" pos="0.501149 -0.615152 0.622121" quat="0.917801 0.309388 0.248591 -0.0111245" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.074733 0.0277121 0.001" pos="0.214126 -0.440444 0.807326" quat="0.178099 -0.288685 -0.140557 -0.930154" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.082539 0.0289939 0.001" pos="0.116184 -0.422423 0.486581" quat="0.656285 0.350577 0.473499 0.471364" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0560435 0.0214657 0.001" pos="0.118111 -0.247368 0.483814" quat="0.601135 -0.187147 0.00446555 0.776912" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0539497 0.0194417 0.001" pos="0.179206 -0.307486 0.529001" quat="0.875424 0.481101 -0.0260119 0.0386943" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.121674 0.05 0.001" pos="-0.254039 -0.458881 0.661778" quat="0.123553 -0.133797 0.133939 0.974111" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0774635 0.0340339 0.001" pos="-0.254131 -0.460229 0.664302" quat="0.340198 -0.406535 -0.264834 -0.805517" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0728569 0.0298353 0.001" pos="0.0984615 -0.743004 0.388939" quat="0.541108 0.013211 0.361093 -0.759368" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0522766 0.0235139 0.001" pos="-0.215991 -0.32816 0.638386" quat="0.0365362 0.0180223 -0.207635 0.977358" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0990021 0.0347682 0.001" pos="-0.344456 -0.727265 0.710332" quat="0.576876 -0.339937 -0.0153927 -0.742577" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0480333 0.0213425 0.001" pos="0.139199 -0.559078 0.539849" quat="0.840986 0.302719 -0.375879 -0.244581" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.077844 0.0251483 0.001" pos="0.0467174 -0.186138 0.571234" quat="0.291346 0.247945 -0.239283 0.892404" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0513722 0.0195803 0.001" pos="-0.380868 -0.610674 0.609784" quat="0.104418 -0.355057 -0.157497 0.915547" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106304 0.0442409 0.001" pos="-0.244994 -0.526562 0.779831" quat="0.224925 -0.0544731 -0.102829 0.967402" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0931371 0.037514 0.001" pos="0.0873503 -0.751096 0.376123" quat="0.524492 0.155285 0.192298 -0.814749" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.105852 0.0386545 0.001" pos="0.323672 -0.247163 0.776243" quat="0.349419 0.483556 0.447145 0.666439" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0943421 0.0422455 0.001" pos="-0.186578 -0.587481 0.689238" quat="0.515767 0.148095 0.0267494 -0.843408" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0906732 0.0393663 0.001" pos="0.392942 -0.493455 0.692507" quat="0.95029 -0.0201624 0.237503 -0.200336" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.118292 0.05 0.001" pos="0.508415 -0.470053 0.780348" quat="0.788211 0.0588787 -0.422201 0.44385" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0735057 0.02614 0.001" pos="0.3214 -0.477492 0.826992" quat="0.911443 -0.0658016 -0.134366 -0.38326" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0984076 0.030002 0.001" pos="0.367241 -0.294928 0.689415" quat="0.918195 -0.0936983 0.200484 0.328549" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0430345 0.0176809 0.001" pos="-0.377521 -0.594334 0.645443" quat="0.327429 -0.0802262 -0.0899257 0.937159" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.10847 0.0375964 0.001" pos="0.37238 -0.502299 0.773694" quat="0.870125 0.40757 -0.13767 -0.24045" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0768043 0.0266813 0.001" pos="-0.224698 -0.585903 0.798007" quat="0.268765 0.0525989 0.105662 -0.955947" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.075084 0.0226701 0.001" pos="-0.395113 -0.577206 0.68744" quat="0.211812 0.329539 0.357561 0.847756" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0434055 0.0155203 0.001" pos="0.319235 -0.418841 0.798141" quat="0.999558 -0.0125972 -0.0267858 -0.00268388" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0401875 0.015 0.001" pos="0.422765 -0.684265 0.75455" quat="0.541779 -0.340351 -0.403462 -0.654107" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0465014 0.0156449 0.001" pos="0.493719 -0.500952 0.702867" quat="0.774757 0.225019 -0.0194727 0.590541" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0629119 0.0258222 0.001" pos="0.171164 -0.211601 0.488122" quat="0.900931 0.258935 -0.245167 0.247323" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.11898 -0.295912 0.3" quat="0.935458 0 0 -0.353437" material="board"/>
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
    <body name="avocado" pos="-0.00897966 -0.335912 0.571612" quat="0.999888 -0.00970182 -0.0114258 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202227 0.0202227 0.0204604" pos="0 0 -0.00387666" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0160858 0.0160858 0.019239" pos="0 0 0.00509808" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022337 0.000497333 0.000675926 0.0455522" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000497333 0.000675926 0.0455522 0.00198933 0.00270371 0.0687673" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00198933 0.00270371 0.0687673 0.004476 0.00608334 0.0919825" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0386731 -0.00385054 0.554543" xyaxes="-0.992959 -0.118463 0 -0.00881755 0.0739091 0.997226" fovy="69.4"/>
  </worldbody>
</mujoco>
