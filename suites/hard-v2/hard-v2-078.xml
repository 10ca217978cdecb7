<mujoco model="hard-v2-078">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299998" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299998 0.0886032 -0.547708 0.472163" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0886032 -0.547708 0.472163 0.199971 -0.505685 0.569362" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.199971 -0.505685 0.569362 0.255462 -0.475928 0.673844" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.199971 -0.505685 0.569362 0.271786 -0.449441 0.611585" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.199971 -0.505685 0.569362 0.2374 -0.453833 0.645567" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0886032 -0.547708 0.472163 0.140178 -0.635057 0.574349" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.140178 -0.635057 0.574349 0.138786 -0.680032 0.677829" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.140178 -0.635057 0.574349 0.213496 -0.663194 0.619568" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.299998 0.0762282 -0.39252 0.560414" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0762282 -0.39252 0.560414 0.161295 -0.377962 0.757294" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.161295 -0.377962 0.757294 0.190936 -0.351708 0.796188" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.161295 -0.377962 0.757294 0.179365 -0.34985 0.797624" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0762282 -0.39252 0.560414 0.0676749 -0.295415 0.649223" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.299998 -0.0825502 -0.468952 0.564391" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0825502 -0.468952 0.564391 -0.064791 -0.366396 0.735193" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.064791 -0.366396 0.735193 -0.0749018 -0.359104 0.844071" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.064791 -0.366396 0.735193 -0.0558846 -0.344321 0.818039" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0825502 -0.468952 0.564391 -0.14191 -0.330376 0.685097" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.14191 -0.330376 0.685097 -0.146158 -0.313696 0.691382" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="-0.14191 -0.330376 0.685097 -0.159257 -0.317991 0.700372" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.299998 -0.0592884 -0.580641 0.563223" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0592884 -0.580641 0.563223 -0.220555 -0.573632 0.710915" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.220555 -0.573632 0.710915 -0.301401 -0.604768 0.832077" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.220555 -0.573632 0.710915 -0.313593 -0.612896 0.825786" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.220555 -0.573632 0.710915 -0.287684 -0.618647 0.835115" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0592884 -0.580641 0.563223 -0.0665745 -0.652523 0.758761" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0665745 -0.652523 0.758761 -0.127635 -0.713992 0.888583" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0665745 -0.652523 0.758761 -0.0941902 -0.738757 0.879462" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0592884 -0.580641 0.563223 -0.103232 -0.672304 0.70383" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.103232 -0.672304 0.70383 -0.172905 -0.76062 0.775917" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.103232 -0.672304 0.70383 -0.124332 -0.680287 0.820642" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.103232 -0.672304 0.70383 -0.170642 -0.686923 0.783715" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.299998 0.0462272 -0.663791 0.500043" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0462272 -0.663791 0.500043 0.14766 -0.775972 0.570803" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.14766 -0.775972 0.570803 0.211609 -0.887106 0.571679" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.14766 -0.775972 0.570803 0.189126 -0.882173 0.624093" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0462272 -0.663791 0.500043 0.140977 -0.818157 0.575594" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.140977 -0.818157 0.575594 0.197921 -0.899518 0.672238" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.140977 -0.818157 0.575594 0.157438 -0.912514 0.633187" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.140977 -0.818157 0.575594 0.229758 -0.883717 0.62085" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.0684802 -0.3877 0.699712 0.0313361 -0.351621 0.66767" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0735844 0.0265878 0.001" pos="-0.25226 -0.672965 0.743907" quat="0.683034 0.029304 -0.0393503 -0.728737" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0674447 0.0278614 0.001" pos="0.284194 -0.901305 0.561483" quat="0.891766 0.18679 0.362773 -0.195598" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.105303 0.0432365 0.001" pos="0.176034 -0.246446 0.667471" quat="0.966569 -0.126909 -0.104314 0.196868" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0588885 0.0177309 0.001" pos="-0.211901 -0.732921 0.748035" quat="0.375696 0.133468 0.124816 -0.908548" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0888861 0.0348453 0.001" pos="-0.00530221 -0.784638 0.90579" quat="0.940696 -0.203997 -0.084873 -0.257435" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0860003 0.0303682 0.001" pos="-0.361792 -0.529753 0.828604" quat="0.420894 0.128966 0.0433256 0.89685" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.042114 0.0167986 0.001" pos="0.247384 -0.403129 0.608595" quat="0.557262 -0.281641 -0.400997 0.670327" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0693626 0.0248094 0.001" pos="-0.175819 -0.658532 0.818141" quat="0.131285 0.00471231 0.0226751 0.991074" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0714795 0.0229471 0.001" pos="-0.16882 -0.704469 0.880892" quat="0.134839 0.127257 -0.278353 0.942414" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0464938 0.0197594 0.001" pos="-0.34262 -0.562999 0.846982" quat="0.387646 0.337225 0.265181 0.815897" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.103277 0.0389835 0.001" pos="-0.178058 -0.305464 0.849314" quat="0.241035 0.0455829 -0.0765092 0.966422" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0710523 0.0216527 0.001" pos="-0.0228365 -0.733644 0.920439" quat="0.936694 0.152727 -0.312963 0.0364982" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0598124 0.0247535 0.001" pos="-0.316247 -0.671199 0.793972" quat="0.482421 0.047113 0.202494 -0.850909" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0953196 0.037438 0.001" pos="0.327877 -0.854065 0.58006" quat="0.892352 0.385243 0.229432 0.0515551" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.083565 0.0294675 0.001" pos="0.118391 -0.924389 0.584676" quat="0.407332 0.21211 -0.181892 -0.869486" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105403 0.040685 0.001" pos="0.247821 -0.660512 0.725023" quat="0.842455 0.493012 -0.131343 0.173083" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.071433 0.0306802 0.001" pos="0.0758002 -0.340546 0.712411" quat="0.732089 -0.00699806 -0.65347 -0.192283" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.123737 0.05 0.001" pos="0.27574 -0.331908 0.591601" quat="0.79872 0.0148209 0.253625 0.545437" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.120499 0.0456447 0.001" pos="0.276585 -0.572598 0.698132" quat="0.852492 0.077831 -0.30175 0.419698" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.108052 0.0452983 0.001" pos="0.316582 -0.371309 0.527737" quat="0.819408 0.102921 0.457241 0.330013" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0942005 0.0357395 0.001" pos="0.271464 -0.303287 0.761927" quat="0.877353 -0.389807 0.0654179 0.272071" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0831415 0.0367991 0.001" pos="0.338446 -0.431882 0.645465" quat="0.948481 -0.152189 0.111598 0.254497" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0448803 0.0170726 0.001" pos="0.114464 -0.877281 0.652069" quat="0.0749261 -0.451096 0.0637725 -0.887035" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.090648 0.028738 0.001" pos="0.183367 -0.442895 0.743648" quat="0.218764 0.333076 -0.127198 0.908308" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0810892 0.0361323 0.001" pos="0.144936 -0.838246 0.714402" quat="0.430415 0.43327 -0.420809 0.670775" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0874761 0.0361234 0.001" pos="0.327354 -0.408385 0.64608" quat="0.82745 -0.407557 -0.0261216 0.385412" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0626392 0.0269592 0.001" pos="-0.0795835 -0.743145 0.766273" quat="0.784263 -0.292689 0.0329378 -0.546058" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.10974 0.0368986 0.001" pos="0.179055 -0.577131 0.721307" quat="0.769146 0.260493 -0.236464 0.533519" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0535265 0.0178125 0.001" pos="0.22547 -0.385936 0.833234" quat="0.896837 -0.179136 -0.222204 -0.337963" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0835713 0.0328243 0.001" pos="0.0713131 -0.211156 0.598199" quat="0.704926 -0.146746 0.230932 0.654382" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0988466 0.0334702 0.001" pos="-0.356284 -0.519909 0.875705" quat="0.557495 0.0412963 -0.337141 0.757516" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0479862 0.0197969 0.001" pos="-0.0918274 -0.705784 0.933076" quat="0.295189 0.656978 0.0893052 0.687945" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117419 0.05 0.001" pos="0.0329718 -0.428973 0.847427" quat="0.923048 -0.199132 -0.131141 -0.301879" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.075477 0.0264401 0.001" pos="0.303622 -0.50438 0.658715" quat="0.843235 -0.313095 -0.275897 -0.338833" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111537 0.0477422 0.001" pos="-0.0419628 -0.455328 0.871488" quat="0.716699 -0.213859 -0.159271 -0.644391" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0732598 0.0222906 0.001" pos="0.134013 -0.908402 0.676885" quat="0.23986 -0.404919 0.058709 -0.880375" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0583083 0.0217381 0.001" pos="-0.136941 -0.721885 0.785918" quat="0.295227 0.0324704 0.281186 -0.912535" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0871521 0.0268973 0.001" pos="-0.0997143 -0.804266 0.861498" quat="0.765032 -0.0451248 0.0737735 -0.63816" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.1156 0.0376133 0.001" pos="0.137748 -0.440768 0.717852" quat="-0.00808702 0.390542 0.267306 0.880886" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0961036 0.0414177 0.001" pos="-0.226874 -0.687749 0.742054" quat="0.706143 -0.145511 0.0464165 -0.6914" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0713466 0.029173 0.001" pos="0.118165 -0.294098 0.803086" quat="0.356849 0.216049 0.260829 0.870603" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0909377 0.0393686 0.001" pos="0.261905 -0.315841 0.747504" quat="0.955966 -0.093367 0.147315 0.23603" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0500948 0.0171656 0.001" pos="0.277745 -0.889203 0.57721" quat="0.913346 0.18546 0.343477 -0.115875" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0506931 0.0177801 0.001" pos="0.229901 -0.869807 0.614515" quat="0.907878 -0.0255311 -0.355721 -0.220383" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.068295 0.0232665 0.001" pos="-0.0332531 -0.731263 0.935752" quat="0.910436 -0.192084 -0.3653 -0.0276648" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0709423 0.0301748 0.001" pos="0.27837 -0.856053 0.686101" quat="0.853288 0.233914 -0.365701 0.288873" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.111906 0.0487657 0.001" pos="-0.236153 -0.51886 0.87815" quat="0.767652 0.0594701 -0.451548 0.450863" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0951217 0.0344834 0.001" pos="0.0461381 -0.315256 0.804366" quat="0.980082 -0.113549 -0.0516268 0.154534" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118002 0.0393613 0.001" pos="0.103919 -0.339056 0.762492" quat="0.713994 -0.34995 -0.462137 -0.392655" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0536939 0.0199409 0.001" pos="0.208227 -0.482735 0.720415" quat="0.111326 -0.407703 -0.151945 -0.893475" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0688892 0.0231637 0.001" pos="-0.279429 -0.672961 0.87335" quat="0.831415 0.111262 -0.391591 -0.378189" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.102125 0.0398958 0.001" pos="0.0326015 -0.723584 0.678396" quat="0.211743 -0.0358679 -0.0504419 -0.975364" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0643116 0.0195269 0.001" pos="0.115362 -0.898416 0.66716" quat="0.231221 -0.320203 0.106812 -0.912468" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.120646 0.0362093 0.001" pos="-0.138479 -0.664819 0.984207" quat="0.36583 0.450462 -0.0548681 0.812553" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0699528 0.027843 0.001" pos="0.311142 -0.466856 0.613492" quat="0.982666 0.174194 0.0634036 -0.00189562" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0761512 0.0229206 0.001" pos="0.0517461 -0.663803 0.660651" quat="0.0445109 -0.132114 -0.235384 -0.961852" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0755295 0.0306829 0.001" pos="0.149939 -0.313159 0.58674" quat="0.941641 -0.188274 -0.0438459 0.275578" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0936328 0.0372514 0.001" pos="-0.373591 -0.526899 0.854174" quat="0.471339 -0.041123 -0.347829 0.809422" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0794959 0.0297933 0.001" pos="0.126543 -0.772393 0.662046" quat="0.655237 0.076727 0.0395747 -0.750474" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.113051 0.0435683 0.001" pos="0.167336 -0.499492 0.755969" quat="0.0662869 -0.431326 0.0321875 -0.899182" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0934968 0.0371547 0.001" pos="-0.300942 -0.714133 0.808818" quat="0.687334 0.0906929 -0.11949 -0.710682" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.10888 0.0376012 0.001" pos="0.137411 -0.445508 0.703063" quat="0.11602 0.368825 0.000319349 0.92223" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.105977 0.042629 0.001" pos="-0.342626 -0.713226 0.790454" quat="0.419846 0.263794 -0.209201 -0.842838" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109334 0.0461928 0.001" pos="0.112791 -0.266306 0.81124" quat="0.498242 0.108381 -0.132122 0.85003" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0737239 0.0306125 0.001" pos="-0.159685 -0.754879 0.788805" quat="0.493074 0.128907 -0.306958 -0.803765" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0621989 0.0218172 0.001" pos="0.121317 -0.893297 0.592242" quat="0.363393 0.223626 -0.369182 -0.825616" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0610369 0.0209954 0.001" pos="0.226447 -0.923197 0.605923" quat="0.879841 0.159824 0.207377 -0.396649" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.109072 0.0476271 0.001" pos="0.261564 -0.35144 0.547041" quat="0.720439 0.087616 0.375714 0.576308" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0547292 0.0205986 0.001" pos="0.0965569 -0.326827 0.695818" quat="0.833172 0.0430519 -0.54371 -0.091379" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0963074 0.0327059 0.001" pos="-0.100506 -0.463389 0.856527" quat="0.597519 -0.14047 -0.0567367 -0.787414" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0758944 0.0309255 0.001" pos="-0.135691 -0.3631 0.857283" quat="0.175976 -0.173279 -0.329371 -0.91133" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0703707 0.0217187 0.001" pos="0.177506 -0.399292 0.641899" quat="0.443647 -0.0693654 -0.32244 0.833305" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.066663 0.0268421 0.001" pos="0.230007 -0.890358 0.69497" quat="0.704795 -0.265654 -0.563668 -0.339072" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0725096 0.0316645 0.001" pos="-0.171574 -0.805274 0.705022" quat="0.494547 0.393331 -0.0236901 -0.774696" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.122102 0.0419379 0.001" pos="-0.0875848 -0.489004 0.886046" quat="0.594576 0.316583 -0.531126 -0.513964" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0419747 0.015 0.001" pos="-0.207331 -0.648168 0.770093" quat="0.3587 0.0164704 0.212825 0.908718" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.11995 0.0370266 0.001" pos="0.230801 -0.956464 0.555051" quat="0.831363 -0.199649 0.383246 -0.349427" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115307 0.0409377 0.001" pos="0.320239 -0.58149 0.712517" quat="0.86583 -0.0473458 -0.152744 -0.474096" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0415712 0.015 0.001" pos="-0.0189825 -0.386221 0.810587" quat="0.914136 -0.130723 -0.147733 -0.354178" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0894639 0.0398375 0.001" pos="-0.188016 -0.778389 0.838669" quat="0.416939 0.0464598 0.299014 -0.857085" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.058204 0.021348 0.001" pos="0.0993414 -0.356189 0.67343" quat="0.751619 0.351833 -0.545019 0.119323" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0595418 0.0236934 0.001" pos="0.291806 -0.869089 0.58408" quat="0.724364 -0.636565 0.126442 0.232583" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0704299 0.030274 0.001" pos="-0.186991 -0.727057 0.78683" quat="0.291368 0.0890946 -0.358952 -0.882225" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0462312 0.0186973 0.001" pos="0.23694 -0.895708 0.518861" quat="0.828285 0.207154 0.458829 -0.245981" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0868917 0.0269047 0.001" pos="-0.179645 -0.767917 0.722401" quat="0.503201 0.138067 -0.0676636 -0.850381" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.121837 0.05 0.001" pos="-0.235175 -0.792627 0.735634" quat="0.467647 0.0442323 0.183658 -0.863493" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0914202 0.0379214 0.001" pos="0.0459269 -0.342425 0.732951" quat="0.102277 -0.616628 0.0984945 -0.774344" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0859963 0.0385403 0.001" pos="-0.138525 -0.433801 0.868001" quat="0.428086 -0.042019 -0.19012 -0.882514" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0717593 0.0239782 0.001" pos="0.114807 -0.337453 0.850939" quat="0.208362 0.311699 -0.295225 0.878789" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.123257 0.037478 0.001" pos="0.144899 -0.794311 0.604192" quat="0.599025 0.401033 -0.283159 -0.632584" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.053493 0.0170663 0.001" pos="-0.0266608 -0.409813 0.814488" quat="0.818088 -0.382247 -0.0195889 -0.429226" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.100642 0.0378622 0.001" pos="-0.131521 -0.263893 0.797424" quat="0.431595 -0.0503817 -0.236329 0.869101" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.089785 0.0377695 0.001" pos="-0.153481 -0.336878 0.855447" quat="0.0131485 0.184737 0.122852 0.974991" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.118674 0.05 0.001" pos="0.18223 -0.587062 0.76349" quat="0.775985 0.245657 -0.24635 0.526129" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115064 0.045535 0.001" pos="0.261782 -0.974662 0.586639" quat="0.76548 0.561396 0.00316573 -0.314428" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.082752 0.0337638 0.001" pos="-0.267933 -0.692637 0.762773" quat="0.531965 0.385537 -0.369752 -0.657007" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.120923 0.04755 0.001" pos="0.26493 -0.659808 0.711939" quat="0.976294 -0.100637 -0.18896 0.0318846" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0963583 0.033679 0.001" pos="0.194595 -0.39749 0.724275" quat="0.463105 0.110635 -0.290682 0.829938" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101968 0.0382069 0.001" pos="0.0330552 -0.322203 0.83501" quat="0.959723 -0.149553 -0.185346 0.149037" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.117283 0.0469357 0.001" pos="-0.0537944 -0.323447 0.641024" quat="0.0929348 0.127235 -0.117012 0.980552" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0799273 0.0347386 0.001" pos="0.180852 -0.909574 0.725135" quat="0.76992 0.174778 -0.593864 0.154924" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0960787 0.0313741 0.001" pos="-0.109436 -0.78751 0.793431" quat="0.552208 0.353894 -0.262254 -0.707847" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0469113 0.0173385 0.001" pos="-0.127238 -0.782468 0.798827" quat="0.874988 -0.011078 -0.328853 -0.355146" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124642 0.0442718 0.001" pos="-0.149539 -0.61136 0.895139" quat="0.324211 0.362287 -0.0835057 0.869863" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.114828 0.0446201 0.001" pos="0.131459 -0.390598 0.631586" quat="0.418009 0.0579514 -0.166987 0.891081" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0811871 0.0262709 0.001" pos="-0.144881 -0.286772 0.783715" quat="0.368189 0.60916 -0.180524 0.678802" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0431934 0.0151865 0.001" pos="-0.05859 -0.304555 0.856108" quat="0.799033 -0.0412012 -0.159258 0.578347" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0553671 0.0203475 0.001" pos="-0.0459849 -0.786143 0.869873" quat="0.883827 -0.221486 0.115302 -0.395599" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0580824 0.0245615 0.001" pos="0.299493 -0.463985 0.677629" quat="0.823857 -0.104022 -0.524835 -0.187047" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0631149 0.0202649 0.001" pos="0.208693 -0.636729 0.648828" quat="0.847717 0.472808 -0.133788 0.199824" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0637784 0.0254417 0.001" pos="-0.244305 -0.741623 0.760758" quat="0.0584112 -0.0708309 -0.212755 0.972783" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.112325 0.0349738 0.001" pos="0.238885 -0.871474 0.733013" quat="0.787758 0.0420391 -0.614416 0.0127474" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0689864 0.023423 0.001" pos="0.289531 -0.404006 0.605648" quat="0.846916 -0.329852 0.0836924 0.408567" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0661671 0.0291978 0.001" pos="0.159515 -0.285461 0.758152" quat="0.570313 -0.32489 -0.19637 0.728442" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116972 0.0464856 0.001" pos="-0.0743115 -0.487512 0.838862" quat="0.632478 -0.293007 0.0826875 -0.712237" material="leaf"/>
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
    <body name="avocado" pos="0.0478203 -0.347865 0.548324" quat="0.99999 -0.00441537 3.97716e-05 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0205675 0.0205675 0.0291829" pos="0 0 -0.00438775" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0171151 0.0171151 0.0278004" pos="0 0 0.00577019" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0315706 -0.00183263 -0.000534451 0.0608161" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00183263 -0.000534451 0.0608161 -0.00733051 -0.0021378 0.0900617" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00733051 -0.0021378 0.0900617 -0.0164936 -0.00481006 0.119307" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0346765 -0.0131512 0.595828" xyaxes="-0.999462 -0.0327862 0 0.0048586 -0.148111 0.988959" fovy="69.4"/>
  </worldbody>
</mujoco>
