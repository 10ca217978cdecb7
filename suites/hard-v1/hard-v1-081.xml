<mujoco model="hard-v1-081">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.349167" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.349167 0.00427198 -0.433349 0.520158" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00427198 -0.433349 0.520158 -0.0684777 -0.396012 0.62243" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0684777 -0.396012 0.62243 -0.0689591 -0.374514 0.707234" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0684777 -0.396012 0.62243 -0.108301 -0.334618 0.661075" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0684777 -0.396012 0.62243 -0.13105 -0.38132 0.676124" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00427198 -0.433349 0.520158 -0.0650975 -0.340605 0.609931" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0650975 -0.340605 0.609931 -0.0902038 -0.312493 0.701716" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0650975 -0.340605 0.609931 -0.079501 -0.29487 0.706154" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00427198 -0.433349 0.520158 0.0817852 -0.365427 0.61955" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0817852 -0.365427 0.61955 0.0979716 -0.300814 0.686876" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0817852 -0.365427 0.61955 0.147927 -0.3297 0.661605" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.349167 -0.090465 -0.519814 0.504945" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.090465 -0.519814 0.504945 -0.204105 -0.519129 0.539251" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.204105 -0.519129 0.539251 -0.269084 -0.538446 0.567563" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.204105 -0.519129 0.539251 -0.277015 -0.539813 0.5585" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.090465 -0.519814 0.504945 -0.167692 -0.575094 0.590819" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.167692 -0.575094 0.590819 -0.254262 -0.60463 0.623087" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.167692 -0.575094 0.590819 -0.225284 -0.627931 0.637294" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.349167 0.00228437 -0.63654 0.552828" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.00228437 -0.63654 0.552828 -0.0589079 -0.799859 0.630976" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0589079 -0.799859 0.630976 -0.117727 -0.900747 0.653739" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0589079 -0.799859 0.630976 -0.127856 -0.889426 0.728222" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.00228437 -0.63654 0.552828 -0.00598137 -0.810026 0.630614" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.00598137 -0.810026 0.630614 0.0104812 -0.907665 0.732304" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.00598137 -0.810026 0.630614 0.0422724 -0.906219 0.708202" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.00228437 -0.63654 0.552828 0.0669715 -0.690074 0.686773" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0669715 -0.690074 0.686773 0.114344 -0.689115 0.778511" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0669715 -0.690074 0.686773 0.0660498 -0.746919 0.763058" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0669715 -0.690074 0.686773 0.119573 -0.683441 0.76883" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.349167 0.139061 -0.536215 0.565981" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.139061 -0.536215 0.565981 0.245327 -0.456054 0.684659" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.245327 -0.456054 0.684659 0.336935 -0.382509 0.733401" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.245327 -0.456054 0.684659 0.298685 -0.370909 0.7709" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.139061 -0.536215 0.565981 0.224393 -0.475523 0.738512" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.224393 -0.475523 0.738512 0.298612 -0.407714 0.817339" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.224393 -0.475523 0.738512 0.288198 -0.499357 0.884079" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.139061 -0.536215 0.565981 0.213633 -0.613881 0.693531" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.213633 -0.613881 0.693531 0.298436 -0.649418 0.733757" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.213633 -0.613881 0.693531 0.281953 -0.667883 0.74894" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0687355 -0.384499 0.667847 0.0554972 -0.348751 0.659489" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0955476 0.0349027 0.001" pos="0.223092 -0.655759 0.823622" quat="0.263365 -0.587875 -0.182441 -0.742804" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118936 0.0491253 0.001" pos="0.0634654 -0.664834 0.860716" quat="0.69786 0.050877 -0.581653 0.414829" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0523002 0.0228338 0.001" pos="0.304492 -0.454605 0.778296" quat="0.714914 0.665364 0.165271 0.137384" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0923662 0.0278281 0.001" pos="0.0937243 -0.207715 0.635279" quat="0.661343 -0.213135 0.118503 0.709335" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0410051 0.0162549 0.001" pos="0.0887654 -0.31843 0.739236" quat="0.481584 -0.431146 -0.376519 -0.663644" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0477236 0.0210662 0.001" pos="-0.0921582 -0.320359 0.691419" quat="0.553323 -0.0904103 -0.137637 0.816527" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0551916 0.0221441 0.001" pos="0.300665 -0.395221 0.834491" quat="0.449624 -0.571111 -0.242401 -0.642582" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0928885 0.0313122 0.001" pos="-0.0604314 -0.258613 0.613812" quat="0.766756 0.271528 0.368771 0.44985" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104178 0.0437326 0.001" pos="0.0999519 -0.195533 0.631061" quat="0.704576 0.108997 0.419297 0.562034" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0960925 0.0288591 0.001" pos="-0.146617 -0.284795 0.637044" quat="0.542344 -0.167041 -0.0981907 0.817508" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0833325 0.0362065 0.001" pos="-0.0853618 -0.879978 0.652802" quat="0.223699 -0.180347 0.523437 -0.802152" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.04512 0.0191773 0.001" pos="-0.298935 -0.565424 0.614049" quat="0.346762 0.0906951 0.433065 0.827034" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0755849 0.0293355 0.001" pos="0.360263 -0.663729 0.705313" quat="0.906983 0.346011 0.229377 -0.0710238" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0978216 0.0313028 0.001" pos="0.362804 -0.477604 0.868486" quat="0.905346 -0.0387797 -0.27981 -0.317097" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0890275 0.0321807 0.001" pos="-0.156463 -0.254948 0.649271" quat="0.364253 -0.008787 0.18046 0.913607" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0783587 0.0316521 0.001" pos="0.177588 -0.633155 0.720999" quat="0.907292 -0.268233 0.0422873 0.321067" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.109083 0.0485672 0.001" pos="-0.170327 -0.834438 0.831028" quat="0.289518 0.495012 -0.0311783 0.81864" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0601671 0.0202448 0.001" pos="0.295725 -0.442389 0.876544" quat="0.623905 -0.402619 -0.409102 -0.530354" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0587547 0.0224004 0.001" pos="-0.185893 -0.659561 0.680999" quat="0.773145 -0.294351 -0.285215 -0.484" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.117867 0.05 0.001" pos="0.230133 -0.654418 0.708735" quat="0.963913 0.178122 0.178053 0.0862667" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0731556 0.0323191 0.001" pos="-0.122637 -0.294189 0.589227" quat="0.581591 -0.115385 0.457147 0.662914" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0739191 0.0330299 0.001" pos="-0.153537 -0.369136 0.727926" quat="0.379066 0.0133671 -0.417921 -0.825513" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0521958 0.0181674 0.001" pos="-0.0914162 -0.355803 0.723192" quat="0.592349 -0.173804 -0.348251 -0.705434" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0547506 0.0182038 0.001" pos="-0.270993 -0.558954 0.659204" quat="0.433057 0.199034 -0.361071 0.801545" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0624918 0.02127 0.001" pos="-0.114656 -0.330971 0.732703" quat="0.689474 0.36112 -0.221832 0.587374" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114607 0.0453986 0.001" pos="0.142133 -0.320653 0.786952" quat="0.439353 0.554061 -0.385336 0.592876" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0742469 0.0239537 0.001" pos="-0.143128 -0.415741 0.722718" quat="0.286234 -0.0445042 -0.5242 -0.800815" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0535766 0.0198684 0.001" pos="-0.157441 -0.326638 0.618651" quat="0.250967 -0.181591 0.449261 0.837977" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0559447 0.0239835 0.001" pos="0.0479314 -0.256504 0.672052" quat="0.394725 0.0649502 0.274752 0.874348" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0567108 0.0220044 0.001" pos="-0.0648976 -0.286815 0.686952" quat="0.878834 0.113408 -0.168842 0.431604" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0811615 0.0351827 0.001" pos="0.242266 -0.33917 0.8312" quat="0.520901 0.0949758 -0.135195 0.837475" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.115342 0.0424585 0.001" pos="0.42952 -0.422711 0.663929" quat="0.96779 -0.0578873 0.233235 -0.0750509" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0721716 0.0281827 0.001" pos="-0.132756 -0.904872 0.574143" quat="0.332326 0.446947 0.156043 -0.81575" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0532857 0.0166035 0.001" pos="0.319222 -0.634426 0.797051" quat="0.712958 -0.379329 -0.57047 -0.149547" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0435974 0.015 0.001" pos="0.346033 -0.347932 0.745135" quat="0.940719 -0.138068 0.19883 0.237594" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0500203 0.0220176 0.001" pos="0.17348 -0.665376 0.765587" quat="0.869524 0.445733 0.175737 0.11986" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0897776 0.0378564 0.001" pos="-0.297387 -0.645561 0.541234" quat="0.368005 0.325412 0.277875 -0.825509" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.122401 0.0432048 0.001" pos="0.369273 -0.35145 0.720997" quat="0.745487 0.510792 0.424397 0.0568097" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0849391 0.0332709 0.001" pos="-0.0174535 -0.975022 0.681858" quat="0.453097 0.185829 -0.19478 -0.849842" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0738722 0.0293751 0.001" pos="0.294968 -0.423804 0.830208" quat="0.66815 -0.340112 -0.456201 -0.479353" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0762962 0.0320884 0.001" pos="-0.0257509 -0.959006 0.717417" quat="0.356457 -0.177618 0.167295 -0.901888" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.117014 0.0433695 0.001" pos="0.336894 -0.593646 0.801268" quat="0.866241 0.213045 -0.0417983 -0.449991" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.113515 0.0392178 0.001" pos="-0.303631 -0.69558 0.546883" quat="0.548885 0.081561 0.43475 -0.709271" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.122982 0.0396998 0.001" pos="0.0498956 -1.01954 0.664175" quat="0.766275 0.240018 0.123753 -0.583009" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0630643 0.0190035 0.001" pos="-0.18037 -0.902526 0.611857" quat="0.0966493 0.257311 0.157219 -0.948542" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0891041 0.0395902 0.001" pos="-0.028322 -0.979269 0.715772" quat="0.383272 -0.159791 0.224485 -0.881576" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.122635 0.05 0.001" pos="-0.0558014 -0.887387 0.834346" quat="0.834304 0.148091 -0.529902 0.0347939" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.106351 0.0419534 0.001" pos="0.328476 -0.617413 0.849012" quat="0.817388 -0.153507 -0.533408 0.154236" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.107107 0.0420996 0.001" pos="-0.150172 -0.899355 0.545003" quat="0.306188 0.411482 0.20104 -0.834574" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0536436 0.0178682 0.001" pos="0.322956 -0.621999 0.764695" quat="0.839918 0.417925 -0.0444361 0.343369" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0654049 0.0244559 0.001" pos="-0.286448 -0.581095 0.69214" quat="0.310508 0.443697 -0.239207 0.805915" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.107392 0.047367 0.001" pos="0.412766 -0.358414 0.643271" quat="0.907889 -0.0783081 0.379736 0.159394" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.117196 0.0457683 0.001" pos="-0.132595 -0.806255 0.813057" quat="0.524256 0.344279 -0.419894 0.655985" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0528204 0.0186338 0.001" pos="0.388538 -0.377644 0.689662" quat="0.915155 0.207191 0.343618 -0.0386086" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.115874 0.0392312 0.001" pos="0.0692582 -0.878143 0.833149" quat="0.756807 0.174189 -0.568033 0.27247" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121585 0.0483442 0.001" pos="0.0458654 -0.288024 0.750031" quat="0.733197 0.643522 -0.128503 0.178294" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0701939 0.0214282 0.001" pos="0.0243818 -0.94666 0.637602" quat="0.526842 0.460095 -0.116894 -0.705044" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0866039 0.029062 0.001" pos="0.188364 -0.324762 0.709557" quat="0.959116 -0.205904 -0.173395 -0.0873683" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0458219 0.0202992 0.001" pos="0.344865 -0.332805 0.699255" quat="0.751181 -0.0302131 0.351236 0.558075" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0588125 0.0257995 0.001" pos="0.344039 -0.657082 0.678273" quat="0.902485 0.158073 0.376292 -0.137618" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0771298 0.0345099 0.001" pos="-0.20324 -0.882541 0.683794" quat="0.0173297 0.156734 -0.201868 -0.966635" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0891778 0.0362127 0.001" pos="-0.292812 -0.666835 0.552208" quat="0.118046 0.520201 -0.42838 -0.729347" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.117562 0.0474 0.001" pos="0.381702 -0.596458 0.655865" quat="0.94651 -0.0460673 0.259256 0.1865" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0707019 0.0305429 0.001" pos="-0.0564849 -0.287747 0.621473" quat="0.771354 0.309192 0.336522 0.442906" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0554347 0.0232085 0.001" pos="0.362622 -0.436687 0.822281" quat="0.893311 -0.395453 0.0523796 -0.207047" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.115931 0.0451081 0.001" pos="-0.0803178 -0.311585 0.762004" quat="0.71506 0.324059 -0.307987 0.537419" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0973331 0.0394622 0.001" pos="-0.202837 -0.330687 0.608791" quat="0.147524 -0.160181 0.403298 0.88878" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100361 0.0348389 0.001" pos="-0.114544 -0.468601 0.748136" quat="0.526644 -0.157238 -0.212039 -0.808061" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.124425 0.05 0.001" pos="-0.215668 -0.407022 0.575937" quat="-0.0747012 0.261958 -0.479997 -0.833907" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0709837 0.0257704 0.001" pos="-0.250899 -0.563233 0.680696" quat="-0.0440273 0.53277 0.365121 0.762171" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.070035 0.0307758 0.001" pos="0.0977746 -0.8716 0.75357" quat="0.778202 -0.503405 -0.370376 -0.0616959" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.124611 0.0443321 0.001" pos="-0.204871 -0.273753 0.626415" quat="0.426002 -0.232686 -0.0585632 0.872324" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0845194 0.0320252 0.001" pos="0.394687 -0.388597 0.771444" quat="0.85278 -0.517145 0.0165151 -0.0710937" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118818 0.0452138 0.001" pos="-0.199076 -0.757559 0.61687" quat="0.760709 0.138725 -0.0152831 -0.633911" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0786599 0.0293733 0.001" pos="-0.296343 -0.620264 0.602388" quat="0.629667 -0.0182678 -0.352003 -0.6923" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0986282 0.0388182 0.001" pos="0.107063 -0.345709 0.78895" quat="0.596477 -0.432973 -0.360872 -0.57142" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0599176 0.0233634 0.001" pos="0.355721 -0.528365 0.869528" quat="0.927731 -0.299943 0.155861 -0.158296" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.119165 0.0451534 0.001" pos="-0.0229773 -0.264534 0.692756" quat="0.224665 0.150433 0.101918 0.957344" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0659629 0.0264595 0.001" pos="-0.052608 -0.867491 0.752028" quat="-0.0320561 0.383381 0.141316 0.912152" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.056809 0.0244246 0.001" pos="-0.0302708 -0.876637 0.773447" quat="0.304677 0.379791 -0.385207 0.78393" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0883593 0.0352463 0.001" pos="0.357692 -0.424602 0.827536" quat="0.86303 0.268768 -0.412207 -0.114143" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0456775 0.0185253 0.001" pos="0.0914811 -0.629716 0.755101" quat="0.622003 0.257646 0.0246384 0.739002" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0437431 0.015 0.001" pos="0.298798 -0.318168 0.745034" quat="0.668422 -0.232746 0.0851933 0.701273" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0794007 0.0275751 0.001" pos="-0.307004 -0.475055 0.617897" quat="0.351444 0.352101 0.0452733 0.866292" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0781719 0.0234834 0.001" pos="-0.186039 -0.942519 0.678455" quat="0.432115 -0.0322388 0.663559 -0.609858" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.108324 0.0332005 0.001" pos="0.212966 -0.377654 0.577183" quat="0.954211 -0.12417 0.260736 -0.0779766" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.091868 0.0342391 0.001" pos="0.109748 -0.896465 0.715317" quat="0.952505 -0.284052 -0.0383756 -0.102841" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11303 0.0377283 0.001" pos="-0.184354 -0.255358 0.641985" quat="0.294313 -0.0231047 0.157656 0.942332" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0939171 0.0344247 0.001" pos="0.195039 -0.356887 0.571977" quat="0.951873 0.012655 0.305006 -0.0273793" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.110857 0.038182 0.001" pos="0.358685 -0.601582 0.82348" quat="0.807677 0.390509 -0.169375 0.408011" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0680736 0.0282967 0.001" pos="-0.0891712 -0.917985 0.644127" quat="0.712201 0.0490437 0.222955 -0.663819" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.065259 0.0288355 0.001" pos="0.0733799 -0.946897 0.706655" quat="0.940502 -0.112337 0.167639 -0.273373" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.059754 0.021439 0.001" pos="-0.0546439 -0.942541 0.74373" quat="0.237463 -0.0895266 0.042497 -0.966328" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0907579 0.0310921 0.001" pos="0.337984 -0.351808 0.636806" quat="0.828302 -0.0495353 0.410829 0.377732" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.103326 0.0462089 0.001" pos="0.160256 -0.910278 0.700175" quat="0.992223 0.118517 0.031668 -0.0210676" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0935531 0.0365256 0.001" pos="0.222686 -0.690109 0.73556" quat="0.980595 0.115665 0.150488 -0.0490735" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.110881 0.046781 0.001" pos="0.0701406 -0.985717 0.620734" quat="0.785539 -0.152239 0.457053 -0.3884" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0570048 0.0208181 0.001" pos="0.350991 -0.621468 0.696701" quat="0.946962 0.0547058 0.264374 0.174289" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0483244 0.0150101 0.001" pos="-0.176845 -0.423903 0.666147" quat="0.353385 -0.116317 0.483701 -0.792226" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0495506 0.0152305 0.001" pos="0.306121 -0.361318 0.77724" quat="0.752973 -0.241655 0.125436 0.599083" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.121539 0.0456784 0.001" pos="0.223889 -0.38226 0.895443" quat="0.510522 0.334258 -0.0456704 0.790919" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0753572 0.0259808 0.001" pos="0.336107 -0.711182 0.691001" quat="0.870987 0.202608 0.288499 -0.342199" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.106646 0.0465922 0.001" pos="-0.318626 -0.591972 0.527198" quat="0.0519665 -0.397439 0.0528848 0.914628" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113804 0.0495628 0.001" pos="0.263779 -0.281459 0.693789" quat="0.615099 -0.238177 0.0101876 0.751546" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.104541 0.034918 0.001" pos="0.354442 -0.387552 0.71784" quat="0.926774 -0.0560998 0.287511 0.235117" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0590119 0.0209025 0.001" pos="-0.294912 -0.62234 0.565022" quat="0.186896 0.41559 0.0955467 -0.885" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.107786 0.0336934 0.001" pos="-0.27583 -0.691937 0.55013" quat="0.320555 0.396616 -0.041649 -0.859189" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0722793 0.0256254 0.001" pos="-0.195722 -0.846329 0.750505" quat="0.264219 0.0908046 -0.353251 0.892836" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0948998 0.0380312 0.001" pos="-0.0884317 -0.938588 0.760373" quat="0.22484 -0.0608859 -0.452246 -0.860938" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0563637 0.0176825 0.001" pos="-0.016715 -0.911286 0.641184" quat="0.554182 0.268142 -0.00465938 -0.78801" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.070529 0.0264612 0.001" pos="0.0365396 -0.928567 0.644344" quat="0.799606 -0.244344 0.397539 -0.378007" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.104687 0.0327069 0.001" pos="-0.075699 -0.989513 0.718206" quat="0.369978 -0.0556073 0.291508 -0.880368" material="leaf"/>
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
    <body name="avocado" pos="0.0417121 -0.34868 0.582202" quat="0.997381 0.0277141 0.0668067 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194243 0.0194243 0.0189951" pos="0 0 -0.00460954" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145529 0.0145529 0.0175428" pos="0 0 0.00606187" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0216046 0.000373578 0.000472547 0.0405097" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000373578 0.000472547 0.0405097 0.00149431 0.00189019 0.0594147" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00149431 0.00189019 0.0594147 0.0033622 0.00425292 0.0783198" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0573864 0.0487234 0.604618" xyaxes="-0.999223 0.0394112 0 -0.00221775 -0.0562284 0.998415" fovy="69.4"/>
  </worldbody>
</mujoco>
