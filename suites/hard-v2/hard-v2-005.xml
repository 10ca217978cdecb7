<mujoco model="hard-v2-005">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304526" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304526 0.0688774 -0.60597 0.435189" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0688774 -0.60597 0.435189 0.181002 -0.594396 0.494978" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.181002 -0.594396 0.494978 0.253738 -0.553207 0.505191" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.181002 -0.594396 0.494978 0.241722 -0.593709 0.553532" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.181002 -0.594396 0.494978 0.256925 -0.538538 0.506135" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0688774 -0.60597 0.435189 0.128109 -0.595085 0.528298" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.128109 -0.595085 0.528298 0.184868 -0.571666 0.559045" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.128109 -0.595085 0.528298 0.189735 -0.576026 0.563655" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.128109 -0.595085 0.528298 0.186163 -0.58563 0.566508" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.304526 0.0750104 -0.510542 0.509272" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0750104 -0.510542 0.509272 0.172906 -0.412078 0.601509" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.172906 -0.412078 0.601509 0.215779 -0.371515 0.684269" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.172906 -0.412078 0.601509 0.195475 -0.365631 0.676638" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.172906 -0.412078 0.601509 0.257459 -0.370826 0.631503" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0750104 -0.510542 0.509272 0.186552 -0.506718 0.591956" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.186552 -0.506718 0.591956 0.25025 -0.540597 0.673693" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.186552 -0.506718 0.591956 0.242569 -0.46514 0.669044" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.186552 -0.506718 0.591956 0.216511 -0.501638 0.669782" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0750104 -0.510542 0.509272 0.0931856 -0.430502 0.64607" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0931856 -0.430502 0.64607 0.151622 -0.407263 0.734717" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0931856 -0.430502 0.64607 0.133256 -0.362073 0.701054" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0931856 -0.430502 0.64607 0.0791435 -0.360181 0.712791" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.304526 -0.078363 -0.453298 0.490461" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.078363 -0.453298 0.490461 -0.186489 -0.396627 0.569032" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.186489 -0.396627 0.569032 -0.220218 -0.36616 0.62833" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.186489 -0.396627 0.569032 -0.213612 -0.365948 0.637209" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.186489 -0.396627 0.569032 -0.229415 -0.363865 0.580891" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.078363 -0.453298 0.490461 -0.0876571 -0.346896 0.586814" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.304526 -0.0698433 -0.623756 0.57128" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0698433 -0.623756 0.57128 -0.0311399 -0.64643 0.775697" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0311399 -0.64643 0.775697 -0.0293227 -0.586454 0.9175" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0311399 -0.64643 0.775697 0.038139 -0.67794 0.889612" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0698433 -0.623756 0.57128 -0.174081 -0.591814 0.732122" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.174081 -0.591814 0.732122 -0.222233 -0.611108 0.844948" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.174081 -0.591814 0.732122 -0.175927 -0.541937 0.863113" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0698433 -0.623756 0.57128 -0.195945 -0.713729 0.723342" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.195945 -0.713729 0.723342 -0.321035 -0.743773 0.808479" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.195945 -0.713729 0.723342 -0.238898 -0.746979 0.884319" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0852357 -0.39069 0.683844 -0.0136385 -0.400061 0.672912" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114009 0.0379216 0.001" pos="0.224558 -0.637876 0.671382" quat="0.552181 -0.574508 -0.146197 -0.586228" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0417602 0.0155023 0.001" pos="0.239233 -0.515454 0.473526" quat="0.694839 -0.240687 0.137526 0.663592" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0977519 0.0417383 0.001" pos="-0.0386067 -0.677127 0.965844" quat="-0.114275 -0.426363 0.259308 -0.85902" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0452069 0.0196247 0.001" pos="0.274564 -0.383943 0.680434" quat="0.98429 0.139165 0.0171883 -0.107288" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0489767 0.0191949 0.001" pos="0.0333632 -0.359511 0.665016" quat="0.242547 -0.182815 -0.148655 0.941091" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.073797 0.0274169 0.001" pos="-0.145989 -0.325592 0.678238" quat="0.910782 0.226392 -0.180487 0.29436" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109873 0.0425066 0.001" pos="0.206437 -0.3813 0.701568" quat="0.677982 -0.00123442 -0.189022 0.710359" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0458668 0.0158335 0.001" pos="0.040265 -0.721275 0.839603" quat="0.693986 0.478472 -0.207714 -0.496289" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0904406 0.0330502 0.001" pos="-0.169753 -0.286455 0.559889" quat="0.317223 -0.10036 0.106033 0.937046" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0400765 0.0178023 0.001" pos="-0.00365186 -0.561623 0.856624" quat="0.62257 -0.593138 -0.301722 0.411773" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.117039 0.043749 0.001" pos="-0.405951 -0.80424 0.729062" quat="0.263104 0.314385 0.0267447 -0.911714" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0534029 0.0172841 0.001" pos="0.181818 -0.39774 0.733717" quat="0.351512 -0.397507 -0.292281 -0.795613" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0697454 0.0227354 0.001" pos="-0.289116 -0.697808 0.857776" quat="0.605141 0.299425 -0.454695 0.580863" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0533646 0.0195968 0.001" pos="-0.0964702 -0.289389 0.550911" quat="0.612793 -0.245007 0.13285 0.739464" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0495653 0.0204914 0.001" pos="-0.151814 -0.587996 0.901399" quat="0.817321 0.136824 -0.42393 -0.365443" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0800048 0.028662 0.001" pos="0.142378 -0.355062 0.734703" quat="0.0783879 0.379785 0.131065 0.912382" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0536975 0.0171578 0.001" pos="-0.1959 -0.502102 0.789414" quat="0.57973 0.108483 0.240004 0.771066" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0571837 0.0213535 0.001" pos="0.289612 -0.445528 0.621654" quat="0.951272 -0.00824711 0.228818 0.206532" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0459254 0.0201724 0.001" pos="-0.107463 -0.328815 0.529789" quat="0.527475 -0.194002 0.164705 0.810559" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0856551 0.034235 0.001" pos="0.133988 -0.385236 0.79323" quat="0.722685 -0.0884133 -0.662068 -0.177695" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0699524 0.0224881 0.001" pos="0.220142 -0.387834 0.656587" quat="0.645048 0.0620199 0.0757455 0.757845" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.105975 0.0391661 0.001" pos="-0.124825 -0.389792 0.687132" quat="0.127626 -0.571065 0.0498422 -0.80939" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.087471 0.0289687 0.001" pos="0.0580921 -0.662309 0.847565" quat="0.965713 0.0310112 -0.218936 -0.136031" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.121483 0.042694 0.001" pos="0.0189772 -0.476233 0.861403" quat="0.815841 0.114507 0.159504 0.54392" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.123629 0.05 0.001" pos="-0.129384 -0.353174 0.72914" quat="0.903387 0.0253429 -0.421538 0.074538" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0931271 0.0349538 0.001" pos="0.163988 -0.302233 0.726186" quat="0.724906 -0.228578 -0.185009 0.622925" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0786414 0.0303741 0.001" pos="-0.286031 -0.329822 0.577791" quat="0.202665 -0.244954 -0.200636 0.926644" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.077968 0.0285545 0.001" pos="-0.151914 -0.788481 0.83324" quat="0.916044 0.100435 -0.220354 -0.319718" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112319 0.0433716 0.001" pos="0.326046 -0.438214 0.656011" quat="0.942771 0.203329 0.109258 0.24063" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0939502 0.03929 0.001" pos="0.230741 -0.281416 0.59822" quat="0.640841 0.358472 0.438609 0.518114" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0789503 0.0298009 0.001" pos="0.0537387 -0.764591 0.866932" quat="0.79087 -0.0394392 0.0912306 -0.60386" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0728837 0.0274441 0.001" pos="-0.0981681 -0.445118 0.602515" quat="0.382454 -0.507068 -0.273787 -0.722255" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0573565 0.018631 0.001" pos="-0.187273 -0.698735 0.891497" quat="0.828849 0.325244 -0.186033 0.415473" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121284 0.0470237 0.001" pos="-0.152965 -0.25188 0.614603" quat="0.810549 0.15435 0.0795549 0.559336" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.122814 0.05 0.001" pos="0.309947 -0.48164 0.52402" quat="0.865719 -0.176364 -0.00854496 0.468352" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.11335 0.0408387 0.001" pos="0.344239 -0.610911 0.48685" quat="0.958584 0.192656 0.0186166 -0.208936" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0402382 0.015 0.001" pos="0.236238 -0.400369 0.671522" quat="0.825449 0.502685 -0.247663 -0.0678586" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0533977 0.0188839 0.001" pos="0.275454 -0.37593 0.569961" quat="0.883054 0.187504 0.428989 -0.0320234" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0452255 0.0178564 0.001" pos="-0.0583785 -0.624753 0.953778" quat="0.40074 -0.313342 -0.08141 -0.857086" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0744789 0.0312258 0.001" pos="-0.0169222 -0.304331 0.56383" quat="0.83519 0.437827 0.213027 0.255705" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0775174 0.0313468 0.001" pos="0.222729 -0.306861 0.663561" quat="0.654827 0.270809 -0.0773682 0.70134" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0647462 0.0230858 0.001" pos="0.281047 -0.524552 0.548025" quat="0.788609 -0.353069 -0.168585 0.474359" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.060592 0.0263672 0.001" pos="-0.151477 -0.349381 0.627249" quat="-0.0918544 -0.263493 0.371114 -0.885669" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120329 0.0373876 0.001" pos="0.0998553 -0.29703 0.793735" quat="0.495487 0.25146 -0.0182295 0.831221" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0665404 0.0267392 0.001" pos="-0.23828 -0.658929 0.838277" quat="0.549277 -0.269962 -0.613088 0.499539" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.10074 0.0448636 0.001" pos="0.363009 -0.582975 0.519081" quat="0.977615 -0.0505003 -0.0469396 -0.198787" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0403503 0.0165902 0.001" pos="0.264984 -0.321569 0.608772" quat="0.757338 0.0792733 0.324317 0.561225" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0852152 0.0287766 0.001" pos="-0.100124 -0.477337 0.863295" quat="0.913561 -0.208413 -0.0913478 0.337084" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0813183 0.031263 0.001" pos="0.174018 -0.41727 0.75299" quat="0.882491 -0.107299 -0.400989 -0.221143" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0703644 0.0287618 0.001" pos="0.283965 -0.531557 0.430529" quat="0.74885 0.415042 0.495442 -0.146633" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.109678 0.0387067 0.001" pos="-0.143569 -0.642334 0.921254" quat="0.761257 -0.221952 -0.234969 -0.562152" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0822291 0.0349258 0.001" pos="-0.115073 -0.558033 0.884722" quat="0.244145 0.0464445 -6.69133e-05 0.968626" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.119037 0.0486999 0.001" pos="-0.209298 -0.655162 0.913153" quat="0.589124 -0.163828 -0.308181 -0.728779" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110286 0.0411209 0.001" pos="0.332645 -0.480064 0.607568" quat="0.979262 0.0229519 0.102343 0.173335" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0526861 0.0202884 0.001" pos="-0.238702 -0.552615 0.886063" quat="0.102885 -0.160292 -0.132233 -0.972746" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0606823 0.02325 0.001" pos="0.311503 -0.497326 0.67144" quat="0.94344 -0.152712 -0.0432194 0.291089" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0786222 0.032306 0.001" pos="0.0969352 -0.372584 0.802333" quat="0.19845 0.410559 0.0210374 0.889728" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0776875 0.0282849 0.001" pos="0.282373 -0.42964 0.704747" quat="0.881483 -0.313764 -0.0358813 -0.351074" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0854207 0.0305893 0.001" pos="-0.185728 -0.828163 0.884944" quat="0.850901 0.108723 -0.191797 -0.476823" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.118172 0.0396807 0.001" pos="0.0808864 -0.31163 0.779703" quat="0.526549 0.0849188 -0.34003 0.774542" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.040985 0.015 0.001" pos="0.125606 -0.369966 0.732551" quat="0.898762 0.280294 -0.299136 0.155499" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0763202 0.0310233 0.001" pos="-0.0888698 -0.553932 0.866407" quat="0.98666 0.0348024 -0.158852 -0.00753968" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109753 0.0416283 0.001" pos="0.163377 -0.616234 0.695022" quat="0.481909 -0.223194 -0.136888 -0.836188" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0687806 0.0304216 0.001" pos="0.18152 -0.574883 0.635593" quat="0.56929 0.479545 -0.50078 0.441775" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.113862 0.0363421 0.001" pos="0.0882074 -0.614998 0.950948" quat="0.971109 -0.116901 -0.17545 -0.111794" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0595928 0.0186854 0.001" pos="0.274326 -0.547535 0.666846" quat="0.88793 -0.326694 0.111722 -0.303925" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0625461 0.0206991 0.001" pos="0.234306 -0.414383 0.719512" quat="0.848875 -0.199416 -0.268663 -0.409224" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0810479 0.0246716 0.001" pos="0.294478 -0.327 0.557008" quat="0.847926 -0.042592 0.430192 0.306826" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0982734 0.0420706 0.001" pos="-0.326801 -0.649072 0.823615" quat="0.173619 0.0910053 0.0285985 -0.980182" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0688229 0.0277038 0.001" pos="-0.14565 -0.612908 0.885125" quat="0.815818 -0.112669 -0.298328 -0.482438" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0633917 0.0196414 0.001" pos="-0.165923 -0.333309 0.672322" quat="0.898712 0.168343 -0.277004 0.295375" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0911504 0.0400127 0.001" pos="-0.266029 -0.695708 0.805661" quat="0.403771 -0.269941 0.567401 -0.664948" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120041 0.0395557 0.001" pos="-0.158603 -0.565592 0.9365" quat="0.0570108 0.1364 0.299863 0.942458" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0559594 0.0215926 0.001" pos="0.084573 -0.315911 0.714151" quat="0.395035 0.152346 0.0380036 0.905148" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0800723 0.025251 0.001" pos="-0.243733 -0.302823 0.574201" quat="0.514357 -0.00918066 0.253622 0.819163" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.115272 0.0486507 0.001" pos="-0.0447298 -0.347776 0.704668" quat="0.077694 0.0804053 0.532279 0.839153" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0654543 0.0268782 0.001" pos="-0.361741 -0.804015 0.774028" quat="0.396191 0.300099 -0.111426 -0.860556" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0699947 0.023719 0.001" pos="0.227079 -0.382107 0.70476" quat="0.937828 0.253718 0.214878 0.0996637" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0489681 0.0164862 0.001" pos="-0.244138 -0.333304 0.591208" quat="0.39708 -0.133854 0.0568696 0.906188" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.043893 0.0167281 0.001" pos="0.02008 -0.644722 0.934765" quat="0.512992 0.288996 -0.332163 0.736877" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0539368 0.0190785 0.001" pos="0.0623063 -0.62192 0.841624" quat="0.863237 -0.386906 -0.145038 0.289983" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0631401 0.0262962 0.001" pos="0.128107 -0.367884 0.770271" quat="0.894987 0.083307 -0.437963 0.0156972" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0691955 0.0230999 0.001" pos="0.203046 -0.457289 0.693683" quat="0.954957 0.140485 0.0161776 -0.260883" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0737727 0.0307125 0.001" pos="-0.32368 -0.664483 0.823604" quat="0.49944 0.207963 -0.08436 0.836776" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114215 0.0392958 0.001" pos="0.142837 -0.272383 0.676092" quat="0.52551 0.0321307 -0.106568 0.843475" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106527 0.0437073 0.001" pos="-0.146297 -0.555431 0.917162" quat="0.823526 0.342765 -0.252319 0.375037" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0785977 0.0258651 0.001" pos="0.218707 -0.626627 0.636871" quat="0.699863 -0.406158 -0.250386 -0.53154" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0919654 0.0409632 0.001" pos="0.135183 -0.2828 0.671606" quat="0.848597 -0.18365 0.0753491 0.490386" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.113781 0.0385394 0.001" pos="0.204999 -0.631255 0.671118" quat="0.36995 -0.469637 -0.280995 -0.750747" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0486561 0.0174129 0.001" pos="0.205268 -0.557834 0.707591" quat="0.331645 -0.358808 -0.256905 -0.833827" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0435346 0.015 0.001" pos="-0.346497 -0.698004 0.792268" quat="0.337043 0.21186 0.597797 0.695814" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0758351 0.0273988 0.001" pos="0.30104 -0.523549 0.428159" quat="0.861303 -0.0314055 0.494184 0.113815" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0565112 0.0239088 0.001" pos="-0.029528 -0.555901 0.81142" quat="0.709847 -0.0562318 0.0572018 0.699774" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.07694 0.0260669 0.001" pos="0.126699 -0.307693 0.690191" quat="0.359943 -0.0352649 -0.334653 0.870175" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0609767 0.0263313 0.001" pos="0.261571 -0.615031 0.663503" quat="0.694373 -0.303887 0.340159 -0.556589" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.12177 0.05 0.001" pos="-0.238109 -0.234471 0.608581" quat="0.636689 -0.0712373 0.0789239 0.763756" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0504084 0.0220037 0.001" pos="-0.00809461 -0.666143 0.87878" quat="0.813902 0.0873 -0.424211 -0.387282" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0732696 0.0272015 0.001" pos="0.165688 -0.443648 0.712743" quat="0.454449 0.0747795 -0.405574 0.789553" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.121736 0.042308 0.001" pos="-0.351837 -0.848706 0.739286" quat="0.482968 0.207078 0.00234826 -0.850797" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0951011 0.0293345 0.001" pos="0.181516 -0.325725 0.615039" quat="0.84052 0.284245 0.418852 0.193115" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0727985 0.0246174 0.001" pos="-0.166708 -0.342885 0.560127" quat="0.187099 0.0249265 0.155216 0.969681" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.086111 0.0376285 0.001" pos="-0.35729 -0.657922 0.831099" quat="0.503099 0.0715692 -0.187277 0.840652" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0816869 0.0349323 0.001" pos="0.276968 -0.288519 0.58467" quat="0.678525 0.374829 0.538985 0.329549" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0459719 0.0151879 0.001" pos="-0.179173 -0.752407 0.885244" quat="0.859261 -0.434337 -0.181557 -0.20015" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.131917 -0.348844 0.3" quat="0.940153 0 0 -0.340751" material="board"/>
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
    <body name="avocado" pos="-0.021917 -0.388844 0.557216" quat="0.991259 0.123117 -0.0474137 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221899 0.0221899 0.0266275" pos="0 0 -0.00222645" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0199909 0.0199909 0.025926" pos="0 0 0.00292794" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0268539 0.0021386 0.00191841 0.0557786" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0021386 0.00191841 0.0557786 0.0085544 0.00767366 0.0847033" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0085544 0.00767366 0.0847033 0.0192474 0.0172657 0.113628" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0402385 -0.0923791 0.533365" xyaxes="-0.996051 -0.0887837 0 -0.00115923 0.0130052 0.999915" fovy="69.4"/>
  </worldbody>
</mujoco>
