<mujoco model="hard-v1-014">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.280152" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.280152 -0.104577 -0.563547 0.533501" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.104577 -0.563547 0.533501 -0.191108 -0.658949 0.705939" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.191108 -0.658949 0.705939 -0.245142 -0.768398 0.809418" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.191108 -0.658949 0.705939 -0.218571 -0.763554 0.827261" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.191108 -0.658949 0.705939 -0.286196 -0.685909 0.808585" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.104577 -0.563547 0.533501 -0.174207 -0.52664 0.721908" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.174207 -0.52664 0.721908 -0.276386 -0.504381 0.837051" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.174207 -0.52664 0.721908 -0.232901 -0.554271 0.863118" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.174207 -0.52664 0.721908 -0.187599 -0.47009 0.847179" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.104577 -0.563547 0.533501 -0.167057 -0.660317 0.667865" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.167057 -0.660317 0.667865 -0.246886 -0.706336 0.734949" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.167057 -0.660317 0.667865 -0.231094 -0.746005 0.72286" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.167057 -0.660317 0.667865 -0.248018 -0.692948 0.761958" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.280152 0.0414552 -0.623286 0.502894" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0414552 -0.623286 0.502894 0.0372695 -0.75362 0.640806" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0372695 -0.75362 0.640806 0.0587846 -0.802995 0.76405" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0372695 -0.75362 0.640806 -0.00724625 -0.822088 0.765085" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0414552 -0.623286 0.502894 0.0945894 -0.77328 0.618988" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0945894 -0.77328 0.618988 0.100451 -0.83752 0.750618" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0945894 -0.77328 0.618988 0.184096 -0.834946 0.687758" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0414552 -0.623286 0.502894 0.159667 -0.752683 0.605117" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.159667 -0.752683 0.605117 0.170651 -0.843002 0.690895" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.159667 -0.752683 0.605117 0.179427 -0.861338 0.661717" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.159667 -0.752683 0.605117 0.267845 -0.794174 0.698064" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.280152 0.0608925 -0.413319 0.530519" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0608925 -0.413319 0.530519 0.0314979 -0.386839 0.70955" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0314979 -0.386839 0.70955 0.0147041 -0.323717 0.771738" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0314979 -0.386839 0.70955 -0.0109673 -0.333549 0.790133" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0608925 -0.413319 0.530519 0.0372056 -0.280196 0.641633" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0608925 -0.413319 0.530519 0.0182798 -0.306395 0.660909" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0182798 -0.306395 0.660909 0.0133586 -0.295808 0.702725" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0182798 -0.306395 0.660909 0.0193544 -0.286596 0.670812" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0182798 -0.306395 0.660909 0.0254464 -0.289091 0.679903" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.0328696 -0.388074 0.701196 0.0268092 -0.381857 0.699281" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.111307 0.0456196 0.001" pos="0.20536 -0.891823 0.635151" quat="0.736166 0.0392975 -0.0371562 -0.674637" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.110552 0.0391085 0.001" pos="0.29842 -0.80046 0.648977" quat="0.929969 -0.300737 0.107114 0.182319" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0412883 0.0169942 0.001" pos="0.234053 -0.778658 0.732144" quat="0.451929 0.462464 -0.470079 0.60076" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0597368 0.0260111 0.001" pos="0.29035 -0.858009 0.670559" quat="0.795204 0.21965 0.0433004 -0.563498" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0984821 0.0393703 0.001" pos="0.359749 -0.740655 0.663267" quat="0.959266 0.0460772 0.155364 0.231403" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0838432 0.0339456 0.001" pos="-0.284791 -0.668484 0.711455" quat="0.166402 0.0431899 -0.452237 0.875173" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.100435 0.0451926 0.001" pos="0.13917 -0.356651 0.64101" quat="0.925882 -0.117313 -0.358216 0.0257029" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0599083 0.0247932 0.001" pos="-0.27826 -0.732142 0.859652" quat="0.400597 0.297607 -0.414612 0.760952" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0939725 0.0297069 0.001" pos="0.0976177 -0.253029 0.773607" quat="0.851564 -0.394045 -0.153456 0.309867" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0707396 0.0251435 0.001" pos="0.0593391 -0.787296 0.79546" quat="0.901208 -0.0736402 -0.421301 0.0700481" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0423049 0.015 0.001" pos="0.0442368 -0.82777 0.780851" quat="0.941291 0.122966 -0.300673 -0.0919041" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0679797 0.0286639 0.001" pos="-0.191699 -0.832812 0.7943" quat="0.759675 0.278097 0.00278542 -0.587834" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.116065 0.0396493 0.001" pos="-0.37222 -0.577239 0.795181" quat="0.283251 0.120414 0.00162285 -0.951455" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0488201 0.0212977 0.001" pos="0.0152483 -0.231225 0.607098" quat="0.534331 -0.20607 0.199742 0.795065" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0627364 0.0206092 0.001" pos="0.162959 -0.789307 0.738718" quat="0.94092 0.173708 -0.201021 0.209964" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0430369 0.015 0.001" pos="0.0165411 -0.836302 0.743168" quat="0.415231 -0.056162 0.0110384 -0.907913" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0661169 0.0235649 0.001" pos="0.26602 -0.754339 0.765403" quat="0.418166 0.587144 -0.0912883 0.68707" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.122667 0.0493879 0.001" pos="0.232211 -0.838792 0.734387" quat="0.968352 0.218059 -0.107473 -0.056519" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.066402 0.0211448 0.001" pos="0.0686953 -0.34192 0.67722" quat="0.759054 0.250228 -0.592563 0.100466" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.1072 0.0372312 0.001" pos="-0.0351813 -0.318984 0.721455" quat="0.114443 -0.422722 -0.0277329 -0.898577" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0583096 0.0196031 0.001" pos="-0.18086 -0.740198 0.703204" quat="0.719274 -0.148433 0.0206558 -0.67837" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0422 0.015 0.001" pos="-0.190011 -0.705468 0.768891" quat="0.852156 0.0292066 -0.461436 -0.245058" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.043507 0.0176174 0.001" pos="0.107931 -0.77779 0.783348" quat="0.948021 0.145813 -0.135802 0.248098" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0836657 0.030779 0.001" pos="-0.255509 -0.752793 0.677715" quat="0.469903 0.141551 0.100723 -0.865453" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0773268 0.0233073 0.001" pos="-0.221861 -0.664602 0.845842" quat="0.788986 0.138396 -0.52548 0.286737" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0550824 0.0166508 0.001" pos="-0.215447 -0.82783 0.790489" quat="0.809196 0.220742 -0.00137571 -0.544494" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.120938 0.0461033 0.001" pos="-0.339283 -0.602 0.776108" quat="0.331861 0.138189 -0.179306 -0.915763" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0463963 0.015 0.001" pos="0.169272 -0.857926 0.742728" quat="0.313529 -0.530071 -0.108516 -0.780351" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0853703 0.0342064 0.001" pos="-0.00118694 -0.749342 0.82008" quat="0.222389 0.398408 0.140413 0.878691" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110177 0.0479875 0.001" pos="-0.306555 -0.809368 0.812125" quat="0.602709 -0.235409 0.256922 -0.717855" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0768061 0.0300408 0.001" pos="0.18103 -0.809024 0.77396" quat="0.754502 -0.610622 -0.238057 -0.0345785" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0950678 0.0369811 0.001" pos="-0.135279 -0.802925 0.765866" quat="0.908552 0.0382934 0.039427 -0.414141" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0440633 0.018143 0.001" pos="0.0711656 -0.85773 0.749377" quat="0.78032 0.0574404 0.0593231 -0.619905" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0829256 0.0287482 0.001" pos="-0.019173 -0.777715 0.815699" quat="0.229501 0.22878 -0.348674 0.87944" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0763201 0.0287747 0.001" pos="-0.300739 -0.746269 0.858806" quat="0.0532271 0.206312 0.121638 0.969436" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0931911 0.0290875 0.001" pos="-0.197519 -0.647412 0.834196" quat="0.610688 0.509258 -0.299243 0.527419" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0845346 0.0339187 0.001" pos="-0.0528408 -0.36082 0.738756" quat="0.405071 -0.0580735 -0.324561 -0.852763" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0795118 0.0326121 0.001" pos="-0.179755 -0.652236 0.802765" quat="0.807697 -0.0319168 -0.571746 0.140407" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.112605 0.05 0.001" pos="-0.0116065 -0.184162 0.573415" quat="0.539019 -0.134241 0.30137 0.774992" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.063635 0.019555 0.001" pos="-0.0776435 -0.852355 0.747432" quat="0.177058 0.145016 -0.153383 -0.961298" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0898387 0.0281482 0.001" pos="0.147146 -0.838672 0.742031" quat="0.290142 -0.543546 -0.256668 -0.744646" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0907504 0.0357694 0.001" pos="-0.290024 -0.604247 0.870919" quat="0.577204 0.34927 -0.119891 0.728335" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0627366 0.0206171 0.001" pos="0.133914 -0.868027 0.715744" quat="0.149785 -0.448684 0.0038562 -0.881041" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120678 0.0435547 0.001" pos="-0.0560461 -0.767693 0.814791" quat="0.218292 0.209872 -0.428288 0.851394" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114145 0.0369393 0.001" pos="-0.261809 -0.821334 0.759643" quat="0.665546 0.0604655 -0.0539428 -0.741945" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.104858 0.0396766 0.001" pos="0.180213 -0.917759 0.72171" quat="0.908436 0.101834 0.015877 -0.405118" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.109493 0.0345133 0.001" pos="0.201381 -0.876269 0.574271" quat="0.869087 0.0306658 0.346885 -0.35131" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0908325 0.0286551 0.001" pos="-0.248015 -0.860599 0.757542" quat="0.688945 0.108548 0.249914 -0.671651" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0585038 0.0208458 0.001" pos="-0.0124479 -0.874931 0.715198" quat="0.619928 -0.10164 0.346488 -0.696638" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0840764 0.0297525 0.001" pos="0.147939 -0.918304 0.672127" quat="0.6245 -0.185159 0.211065 -0.728813" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0907707 0.0351671 0.001" pos="0.109277 -0.930184 0.627175" quat="0.406504 0.0816033 0.198624 -0.888056" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0849986 0.034926 0.001" pos="0.0501174 -0.901926 0.752336" quat="0.67501 -0.0320109 0.121251 -0.727073" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0585936 0.0176645 0.001" pos="0.0413393 -0.302931 0.831877" quat="0.922133 0.0710292 -0.288474 0.247807" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0612337 0.0234276 0.001" pos="-0.084219 -0.350056 0.787145" quat="0.0955453 -0.00414926 0.0414951 -0.994551" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0563749 0.0211712 0.001" pos="0.0919502 -0.881417 0.683394" quat="0.651069 0.181635 -0.0486181 -0.73536" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.059912 0.0214361 0.001" pos="0.101864 -0.831814 0.698611" quat="0.144505 -0.20367 -0.175053 -0.952362" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.112162 0.0372186 0.001" pos="-0.111257 -0.290169 0.706962" quat="0.0284875 0.0633464 0.078985 0.994453" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0955946 0.0382462 0.001" pos="-0.244556 -0.859189 0.778172" quat="0.542062 0.297807 -0.0221228 -0.785488" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0845818 0.0264529 0.001" pos="-0.318217 -0.680967 0.677761" quat="0.224817 -0.0644384 0.788334 0.569065" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0479051 0.0152899 0.001" pos="-0.225707 -0.717553 0.806449" quat="0.687191 -0.43598 -0.114084 -0.569802" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.057625 0.0179433 0.001" pos="-0.155857 -0.51409 0.895458" quat="0.842252 -0.0956305 -0.349299 -0.39932" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0497284 0.0197091 0.001" pos="-0.181308 -0.774482 0.777631" quat="0.857746 -0.31562 0.0804089 -0.397731" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115302 0.05 0.001" pos="0.292952 -0.786396 0.646436" quat="0.975395 -0.0650268 0.121206 0.172295" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0641033 0.0252702 0.001" pos="0.176063 -0.902324 0.655728" quat="0.706616 -0.160277 0.340093 -0.599451" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0487108 0.0178931 0.001" pos="-0.170885 -0.759126 0.866269" quat="0.928272 -0.0698972 -0.364644 -0.0214641" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.089231 0.0339308 0.001" pos="-0.358264 -0.674046 0.739765" quat="0.0405731 -0.223078 0.0525423 0.972538" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0477785 0.0196051 0.001" pos="-0.271108 -0.556964 0.863173" quat="0.675217 -0.0932478 -0.348476 -0.643391" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0790593 0.0249404 0.001" pos="0.320981 -0.856944 0.652417" quat="0.878919 0.0997918 0.23001 -0.405756" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0806931 0.0248728 0.001" pos="0.0309636 -0.737064 0.827582" quat="0.278263 0.526502 0.250977 0.763136" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111793 0.0387012 0.001" pos="0.129877 -0.202346 0.615926" quat="0.840475 0.391555 0.227318 0.29768" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0937069 0.0356331 0.001" pos="-0.0168155 -0.727064 0.802344" quat="0.494572 0.38262 -0.116373 0.771659" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.11647 0.0446879 0.001" pos="-0.383628 -0.57371 0.805793" quat="0.247648 0.175538 -0.182796 -0.935116" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0924267 0.0334703 0.001" pos="-0.291328 -0.443177 0.854683" quat="0.130805 0.00982175 -0.194009 0.97219" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0596008 0.0241824 0.001" pos="0.000466516 -0.295991 0.70461" quat="0.175526 -0.472179 -0.0949835 -0.858613" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0448789 0.0179909 0.001" pos="-0.039598 -0.768207 0.705702" quat="0.103719 0.117553 0.315813 0.935781" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0646534 0.0218002 0.001" pos="0.102629 -0.884319 0.694156" quat="0.260911 0.070278 -0.322781 -0.907082" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.113129 0.0401022 0.001" pos="-0.172575 -0.876439 0.787786" quat="0.771501 0.290301 -0.0133019 -0.565981" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0852664 0.0327148 0.001" pos="0.341051 -0.832931 0.641564" quat="0.826223 -0.427096 0.364521 -0.0454902" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.122951 0.0399588 0.001" pos="0.105622 -0.93252 0.618123" quat="0.498961 0.158429 0.107531 -0.845207" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.114351 0.05 0.001" pos="0.205942 -0.829693 0.791704" quat="0.538223 -0.26395 -0.540428 -0.59041" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0723308 0.0266612 0.001" pos="0.282309 -0.750839 0.607047" quat="0.811705 0.526075 0.252526 -0.0247067" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0420282 0.015 0.001" pos="-0.220776 -0.608224 0.864545" quat="0.731876 0.202756 -0.277287 -0.588523" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0454534 0.015 0.001" pos="-0.165708 -0.438679 0.780475" quat="0.733362 0.302521 0.309005 0.524574" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0679575 0.0229751 0.001" pos="-0.253539 -0.64663 0.865591" quat="0.632416 0.455331 -0.300014 0.550196" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0455292 0.0194117 0.001" pos="-0.212516 -0.526791 0.84442" quat="0.816822 -0.107116 -0.529269 -0.202982" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0883434 0.0265222 0.001" pos="0.241272 -0.885695 0.680678" quat="0.693407 -0.186953 0.126939 -0.684194" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.111232 0.0409837 0.001" pos="-0.184972 -0.763246 0.838466" quat="0.729269 -0.427345 -0.176113 -0.504507" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0953251 0.032845 0.001" pos="-0.0634549 -0.248212 0.743935" quat="0.45965 -0.225487 0.0344442 0.858307" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0899546 0.0290892 0.001" pos="-0.131407 -0.808249 0.808129" quat="0.935077 -0.120601 0.016003 -0.332912" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0746927 0.0264992 0.001" pos="-0.247219 -0.737222 0.806932" quat="0.00515931 0.623454 0.0261563 0.781406" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0790156 0.0330302 0.001" pos="0.0437298 -0.912105 0.742954" quat="0.396746 0.202322 -0.323084 -0.83503" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0577763 0.0237609 0.001" pos="-0.0196697 -0.288245 0.686319" quat="0.188735 -0.271338 -0.393056 -0.858057" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.101428 0.040341 0.001" pos="-0.215664 -0.812554 0.740791" quat="0.723711 -0.232548 0.106006 -0.641035" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.094277 0.0361874 0.001" pos="-0.201057 -0.838237 0.678978" quat="0.775995 0.116578 0.144185 -0.602869" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0600274 0.0219858 0.001" pos="-0.195806 -0.793059 0.76944" quat="0.836891 -0.186509 -0.273813 -0.435722" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0581495 0.017753 0.001" pos="0.0285834 -0.333567 0.680729" quat="0.412428 -0.476015 -0.355785 -0.690456" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0871256 0.0273607 0.001" pos="0.144144 -0.758429 0.79807" quat="0.945653 0.153796 -0.135034 0.252691" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.112026 0.0428181 0.001" pos="-0.044815 -0.224341 0.737669" quat="0.532747 -0.273959 -0.0514029 0.799053" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0492039 0.019191 0.001" pos="-0.024338 -0.274428 0.65899" quat="0.0616348 0.130073 -0.120071 0.982276" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0821613 0.0358737 0.001" pos="0.0795939 -0.848911 0.681611" quat="0.222505 -0.0407928 -0.309455 -0.923615" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.100117 0.037804 0.001" pos="-0.102026 -0.401334 0.828978" quat="0.881626 -0.288647 -0.141239 0.345645" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0614453 0.0214089 0.001" pos="-0.084609 -0.353464 0.795052" quat="0.120577 -0.0616296 0.226213 -0.964619" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0433983 0.0189357 0.001" pos="0.215648 -0.826756 0.71759" quat="0.929086 -0.176886 -0.324764 0.00619155" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0473539 0.015 0.001" pos="-0.213757 -0.733407 0.786128" quat="0.801739 -0.217702 -0.226203 -0.50858" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.106125 0.0349224 0.001" pos="-0.101795 -0.279328 0.686159" quat="0.106514 0.00751882 -0.349247 0.930927" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0720419 0.0222876 0.001" pos="0.0721579 -0.322158 0.837106" quat="0.858051 0.30624 -0.384864 0.147798" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0805398 0.0350485 0.001" pos="-0.052833 -0.282207 0.648399" quat="0.0529105 0.109999 0.141525 0.98238" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0656717 0.0257644 0.001" pos="-0.177399 -0.805845 0.773227" quat="0.786768 -0.302602 0.336584 -0.41969" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.110533 0.0433387 0.001" pos="0.294435 -0.82439 0.628829" quat="0.921301 -0.301136 0.216697 0.116469" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0603516 0.0193324 0.001" pos="0.0278118 -0.793518 0.825355" quat="0.769008 0.375841 -0.322533 0.404156" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0857679 0.0380578 0.001" pos="-0.106579 -0.80665 0.772076" quat="0.0817363 -0.02101 -0.624082 0.776788" material="leaf"/>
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
    <body name="avocado" pos="0.0104541 -0.386488 0.608609" quat="0.989111 -0.0618883 0.133523 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178222 0.0178222 0.0172746" pos="0 0 -0.00640894" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0116285 0.0116285 0.0152553" pos="0 0 0.00842819" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0216835 -0.00091718 -0.000752813 0.0449996" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00091718 -0.000752813 0.0449996 -0.00366872 -0.00301125 0.0683156" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00366872 -0.00301125 0.0683156 -0.00825462 -0.00677532 0.0916316" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0182171 -0.0905246 0.583822" xyaxes="-0.999656 0.0262207 0 0.00218754 0.0833993 0.996514" fovy="69.4"/>
  </worldbody>
</mujoco>
