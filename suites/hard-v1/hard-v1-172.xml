<mujoco model="hard-v1-172">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.338315" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.338315 -0.0534914 -0.490037 0.47177" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0534914 -0.490037 0.47177 -0.132061 -0.510643 0.548491" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.132061 -0.510643 0.548491 -0.206165 -0.518381 0.577078" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.132061 -0.510643 0.548491 -0.188335 -0.489549 0.58177" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0534914 -0.490037 0.47177 -0.0634414 -0.423766 0.559842" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0634414 -0.423766 0.559842 -0.048377 -0.355795 0.606471" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0634414 -0.423766 0.559842 -0.0872469 -0.368957 0.588859" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.338315 0.00280608 -0.647531 0.510022" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.00280608 -0.647531 0.510022 0.0251045 -0.718199 0.631976" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0251045 -0.718199 0.631976 0.0506746 -0.791494 0.684911" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0251045 -0.718199 0.631976 0.0772002 -0.743199 0.726704" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0251045 -0.718199 0.631976 -0.00261698 -0.792827 0.697623" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.00280608 -0.647531 0.510022 -0.0163826 -0.72603 0.644801" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.0163826 -0.72603 0.644801 -0.0172473 -0.728566 0.75537" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0163826 -0.72603 0.644801 -0.0725905 -0.800278 0.721269" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.338315 0.110492 -0.569859 0.542426" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.110492 -0.569859 0.542426 0.138129 -0.563224 0.691388" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.138129 -0.563224 0.691388 0.127685 -0.526203 0.780509" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.138129 -0.563224 0.691388 0.163201 -0.520069 0.772947" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.138129 -0.563224 0.691388 0.148941 -0.51509 0.784085" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.110492 -0.569859 0.542426 0.217751 -0.638829 0.628908" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.217751 -0.638829 0.628908 0.294503 -0.646581 0.711228" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.217751 -0.638829 0.628908 0.298367 -0.71214 0.674422" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.217751 -0.638829 0.628908 0.319371 -0.700947 0.657842" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.338315 0.0203675 -0.479462 0.483917" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0203675 -0.479462 0.483917 0.0795055 -0.473381 0.585568" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0795055 -0.473381 0.585568 0.105339 -0.496458 0.65766" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0795055 -0.473381 0.585568 0.113718 -0.49971 0.655976" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0795055 -0.473381 0.585568 0.136942 -0.467861 0.63519" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0203675 -0.479462 0.483917 -0.0149058 -0.450078 0.567136" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0149058 -0.450078 0.567136 -0.0717665 -0.43422 0.613786" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0149058 -0.450078 0.567136 -0.0175902 -0.437768 0.64061" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0203675 -0.479462 0.483917 0.0594868 -0.414418 0.558335" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0594868 -0.414418 0.558335 0.0669813 -0.369906 0.629453" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0594868 -0.414418 0.558335 0.0719255 -0.338904 0.588729" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0594868 -0.414418 0.558335 0.0612697 -0.352776 0.604555" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="0.128116 -0.527733 0.776824 0.0219444 -0.375524 0.701153" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114324 0.0474653 0.001" pos="0.245569 -0.810064 0.723592" quat="0.575286 0.114587 -0.504036 -0.633927" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0855091 0.0293024 0.001" pos="0.0835072 -0.276599 0.544656" quat="0.593217 -0.509089 -0.0509336 0.621553" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0733099 0.0296761 0.001" pos="0.301582 -0.779176 0.67349" quat="0.685605 0.0388299 -0.198838 -0.699215" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0428489 0.015 0.001" pos="0.098305 -0.305799 0.549299" quat="0.834021 -0.180035 0.319665 0.412081" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0590663 0.020403 0.001" pos="0.0588798 -0.519052 0.700126" quat="0.178197 -0.327984 -0.0816394 -0.924125" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0862182 0.0371085 0.001" pos="-0.0725043 -0.647879 0.781473" quat="0.455581 0.139592 -0.0136834 0.879075" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106091 0.0345535 0.001" pos="0.233775 -0.684309 0.799516" quat="0.28773 -0.482062 -0.148902 -0.814037" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0633163 0.0255644 0.001" pos="0.13387 -0.323938 0.61012" quat="0.978963 -0.0716907 -0.0497976 0.184423" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0590392 0.0257207 0.001" pos="0.176414 -0.481661 0.651777" quat="0.880725 0.465028 0.0475203 0.0762546" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0932119 0.0347909 0.001" pos="-0.0147544 -0.865033 0.651462" quat="0.466334 -0.00664074 0.255459 -0.846894" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0697822 0.0298586 0.001" pos="-0.0396333 -0.300744 0.572492" quat="0.840832 -0.271664 -0.036023 0.466801" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122791 0.0491339 0.001" pos="-0.238848 -0.378573 0.518592" quat="0.499508 -0.251071 0.0377198 0.828271" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0549617 0.0177623 0.001" pos="-0.12105 -0.756772 0.721341" quat="0.1505 0.175554 0.201123 0.951882" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0892085 0.0390565 0.001" pos="0.301161 -0.801817 0.621417" quat="0.674498 0.241786 0.131482 -0.685058" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.100143 0.0429292 0.001" pos="0.0537931 -0.451685 0.797674" quat="0.294569 0.00751448 -0.176363 0.939185" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0437927 0.0184593 0.001" pos="-0.229256 -0.521872 0.559867" quat="0.312255 0.0337971 0.402477 -0.859864" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0506468 0.0215857 0.001" pos="-0.225292 -0.478378 0.62201" quat="0.563748 0.0342229 -0.596629 0.570132" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.04722 0.0163006 0.001" pos="-0.100341 -0.340847 0.628684" quat="0.225266 0.218088 -0.0962028 0.944689" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0551281 0.0240989 0.001" pos="-0.216061 -0.582571 0.579096" quat="0.565984 -0.106008 0.060584 -0.815325" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.087879 0.0347823 0.001" pos="-0.0960505 -0.280043 0.559457" quat="0.510334 -0.114835 0.230825 0.820422" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0527569 0.0199806 0.001" pos="-0.0372992 -0.762998 0.740977" quat="0.407565 0.224537 -0.573576 0.674155" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.098426 0.0308627 0.001" pos="-0.166568 -0.445979 0.553385" quat="-0.0853388 0.264776 -0.462184 -0.84202" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0969407 0.0376978 0.001" pos="0.376153 -0.655349 0.638077" quat="0.905378 -0.38812 0.0299693 0.169574" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0792993 0.0327435 0.001" pos="-0.0532272 -0.310932 0.530275" quat="0.798964 -0.000665931 0.324231 0.506488" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0615193 0.0202604 0.001" pos="0.108584 -0.776692 0.658117" quat="0.873424 -0.334191 0.254517 -0.246308" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0421513 0.0154019 0.001" pos="0.106354 -0.80249 0.678189" quat="0.980933 0.157773 0.0430682 -0.104995" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.119825 0.0432455 0.001" pos="-0.0390025 -0.472795 0.728526" quat="0.417007 -0.616012 -0.224692 -0.629402" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0668277 0.0238508 0.001" pos="0.0745775 -0.581047 0.797938" quat="0.267113 -0.298416 0.132128 -0.90672" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.10227 0.0398494 0.001" pos="0.262326 -0.497039 0.78486" quat="0.984671 0.13657 -0.0306458 0.104077" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0400385 0.015 0.001" pos="0.113542 -0.484323 0.754507" quat="0.450722 -0.0558465 -0.0440256 0.889827" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123678 0.0425175 0.001" pos="-0.152544 -0.419625 0.666877" quat="0.0536137 0.10273 0.122315 0.985703" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.105157 0.0438209 0.001" pos="-0.0855002 -0.368321 0.700651" quat="0.365942 0.590005 -0.302135 0.653219" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117031 0.05 0.001" pos="0.219079 -0.563901 0.612604" quat="0.936518 0.174895 0.10297 -0.285907" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0774698 0.0337621 0.001" pos="0.125366 -0.804581 0.682784" quat="0.898592 0.11987 0.0848938 -0.413469" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0955953 0.0418633 0.001" pos="0.110265 -0.466656 0.742513" quat="-0.116163 0.604896 0.157249 0.771932" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0834219 0.0336856 0.001" pos="-0.146901 -0.355898 0.519111" quat="0.19858 -0.316727 -0.044389 0.926434" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113801 0.0364217 0.001" pos="0.0832539 -0.888703 0.692751" quat="0.905501 0.115818 -0.0311731 -0.407041" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0478825 0.0161829 0.001" pos="-0.051762 -0.759603 0.696757" quat="0.0803864 0.166566 -0.0984426 0.977805" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.124406 0.0485325 0.001" pos="0.435375 -0.633011 0.694744" quat="0.786642 -0.545215 -0.258676 0.130465" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0446491 0.015 0.001" pos="0.0121464 -0.360338 0.650891" quat="0.0767894 0.185626 0.0269825 0.979244" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0456948 0.0179427 0.001" pos="-0.105118 -0.783091 0.667821" quat="0.0528192 0.215077 -0.233039 -0.946913" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0582419 0.0179397 0.001" pos="0.347957 -0.721051 0.59604" quat="0.763643 0.389986 0.34055 -0.385728" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0991836 0.0339448 0.001" pos="0.0866952 -0.471041 0.656414" quat="0.972971 0.0799803 -0.181746 -0.117897" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0670513 0.0202476 0.001" pos="0.0191384 -0.364937 0.649497" quat="0.757847 0.38663 0.180367 0.493612" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.043001 0.018296 0.001" pos="0.171019 -0.565342 0.795297" quat="0.837748 0.120817 -0.428134 -0.316673" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0482698 0.0173115 0.001" pos="-0.236459 -0.518478 0.555396" quat="0.264752 0.155615 0.181469 -0.934216" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.118004 0.0452563 0.001" pos="0.150781 -0.362804 0.697271" quat="0.900416 0.162899 -0.398815 0.0605142" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0658244 0.0210436 0.001" pos="-0.114928 -0.763875 0.779707" quat="0.129233 0.470521 0.248825 0.836657" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0509234 0.0212674 0.001" pos="0.100431 -0.822451 0.654714" quat="0.697338 -0.625378 0.349394 -0.0233676" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0471745 0.015 0.001" pos="0.166601 -0.564144 0.814619" quat="0.723438 -0.117287 -0.420499 -0.534847" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0989458 0.0335098 0.001" pos="-0.0647253 -0.821617 0.611032" quat="0.357949 0.198401 0.167606 -0.896894" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0986811 0.0404248 0.001" pos="0.0143059 -0.819019 0.783441" quat="0.456818 -0.121208 -0.329391 -0.817391" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0687181 0.0260752 0.001" pos="0.166121 -0.534786 0.619525" quat="0.944321 0.131054 0.0646306 -0.294796" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0693527 0.0298765 0.001" pos="0.375247 -0.67835 0.716856" quat="0.858932 -0.305677 -0.410733 0.00977257" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0869796 0.0278047 0.001" pos="0.13138 -0.302676 0.594812" quat="0.899879 -0.10987 0.0735516 0.415616" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0760011 0.0237041 0.001" pos="0.0248993 -0.49911 0.68979" quat="-0.107638 -0.29922 0.472932 -0.821716" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.107541 0.0461594 0.001" pos="0.247119 -0.578473 0.794751" quat="0.900201 0.331053 -0.267089 -0.0933038" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0934394 0.0330821 0.001" pos="-0.0693915 -0.33022 0.628319" quat="0.687967 -0.0297618 -0.171728 0.704503" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117963 0.0356889 0.001" pos="0.0992639 -0.878339 0.599597" quat="0.826676 0.0795775 0.327138 -0.450839" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0957393 0.0343373 0.001" pos="0.224627 -0.480099 0.786979" quat="0.888557 0.374439 0.00233255 0.265058" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.042743 0.0175734 0.001" pos="0.303103 -0.597474 0.680697" quat="0.794515 -0.404207 -0.176763 0.417275" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0667293 0.0239016 0.001" pos="0.144879 -0.307948 0.568747" quat="0.947389 0.220827 0.166575 0.161068" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0881334 0.0322405 0.001" pos="-0.24491 -0.452057 0.6459" quat="0.526623 0.186627 -0.370646 0.74193" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.10205 0.0450015 0.001" pos="0.212324 -0.724297 0.729149" quat="0.217167 -0.583492 0.349709 -0.700056" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0453105 0.0182653 0.001" pos="-0.22321 -0.502214 0.525321" quat="0.406458 -0.0426985 0.835077 0.368258" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0885408 0.0337579 0.001" pos="0.137087 -0.285558 0.528489" quat="0.882691 -0.188475 0.255592 0.346419" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0780473 0.0252937 0.001" pos="0.30994 -0.563254 0.749649" quat="0.717747 -0.260368 -0.454185 0.45909" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0642273 0.027015 0.001" pos="0.21794 -0.484057 0.769596" quat="0.965204 -0.107404 -0.000252994 0.238421" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0455643 0.015 0.001" pos="0.0134588 -0.717559 0.723113" quat="0.266414 0.36628 -0.328167 0.828957" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0574976 0.0209899 0.001" pos="-0.0279372 -0.770089 0.759757" quat="0.753989 0.291126 -0.547594 0.216534" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0688047 0.0306158 0.001" pos="-0.220105 -0.422198 0.543329" quat="0.547596 -0.102905 0.271351 0.784804" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0858542 0.0323365 0.001" pos="0.202654 -0.459331 0.645497" quat="0.981844 0.0466577 0.00864339 0.18366" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.072141 0.0225272 0.001" pos="0.0490092 -0.557961 0.670939" quat="0.447873 0.00555219 -0.328916 -0.83138" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0977095 0.0365901 0.001" pos="0.344087 -0.636616 0.605525" quat="0.900699 -0.364781 0.209413 0.108734" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10101 0.0315909 0.001" pos="-0.0892261 -0.282836 0.511158" quat="0.642517 -0.280431 0.226016 0.676348" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.11587 0.0440686 0.001" pos="0.240013 -0.434083 0.718697" quat="0.833066 -0.345319 -0.00754212 0.432086" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.1224 0.0412445 0.001" pos="-0.238436 -0.632792 0.642179" quat="0.594763 0.125865 -0.531553 -0.589802" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.112902 0.0366428 0.001" pos="-0.24968 -0.438653 0.50002" quat="0.386472 -0.169734 0.244645 0.872914" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0759568 0.0229675 0.001" pos="0.0159857 -0.302686 0.650633" quat="0.263635 0.350698 -0.103344 0.892652" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0946321 0.0394414 0.001" pos="0.0876993 -0.745599 0.762271" quat="0.970022 0.192273 -0.138118 -0.0548814" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0894418 0.0324596 0.001" pos="-0.15648 -0.420269 0.554313" quat="0.0693223 -0.299397 -0.00275519 0.951603" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.103607 0.0412797 0.001" pos="0.216726 -0.509123 0.564794" quat="0.923224 -0.238537 0.281167 -0.108175" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0921806 0.0305636 0.001" pos="-0.0701049 -0.818695 0.773396" quat="0.487867 -0.123331 -0.0046068 -0.86415" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.117698 0.0383488 0.001" pos="0.248002 -0.488681 0.565912" quat="0.939662 -0.192562 0.2816 -0.0256187" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0940145 0.0394023 0.001" pos="0.204878 -0.41649 0.573131" quat="0.86015 -0.361012 0.131225 0.335548" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0765532 0.0240714 0.001" pos="0.130252 -0.59554 0.840239" quat="0.709272 -0.104663 -0.373009 -0.588934" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0714796 0.0240527 0.001" pos="-0.225714 -0.53992 0.658519" quat="-0.0610767 -0.619066 0.273538 -0.733624" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0409783 0.0183535 0.001" pos="0.0323756 -0.418236 0.619983" quat="0.808331 0.531425 0.0376595 0.250539" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122464 0.0400178 0.001" pos="0.0169286 -0.441217 0.718233" quat="0.330871 0.344507 -0.339741 0.810195" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0743021 0.027806 0.001" pos="0.0984309 -0.32859 0.669251" quat="0.768809 0.251985 -0.510582 0.291106" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.108797 0.0394275 0.001" pos="-0.0176057 -0.609251 0.788377" quat="0.584085 0.396733 0.227294 0.67066" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0529419 0.0222306 0.001" pos="-0.0704378 -0.394227 0.647468" quat="0.0377152 -0.629989 -0.0318933 -0.775032" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122018 0.0440055 0.001" pos="0.39542 -0.737908 0.581197" quat="0.897971 0.218652 0.333568 -0.185937" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.107977 0.0424149 0.001" pos="0.389391 -0.642695 0.7216" quat="0.929172 0.0676057 -0.288406 0.221114" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0550587 0.0210885 0.001" pos="0.156558 -0.400959 0.642082" quat="0.779111 0.1816 0.0756067 0.595223" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0925624 0.0302806 0.001" pos="0.385667 -0.679485 0.739781" quat="0.895962 -0.0736534 -0.431355 0.0758896" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0945566 0.0403941 0.001" pos="0.238367 -0.465209 0.755915" quat="0.956859 -0.0474424 0.0332947 0.284713" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0553341 0.0247691 0.001" pos="0.343134 -0.597319 0.698768" quat="0.917391 -0.0640677 0.0695589 0.386589" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0712345 0.0310565 0.001" pos="-0.142679 -0.472636 0.583256" quat="0.174241 0.241826 -0.259122 -0.918703" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0688455 0.0220264 0.001" pos="0.000818802 -0.351851 0.660431" quat="0.117642 0.355209 -0.232828 0.897651" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0444484 0.0171381 0.001" pos="-0.0534021 -0.351461 0.540684" quat="0.666789 -0.302486 0.166406 0.660457" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.117936 0.0368482 0.001" pos="0.0647139 -0.76921 0.796649" quat="0.844892 -0.0855864 -0.525643 -0.0503183" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.115771 0.05 0.001" pos="0.237127 -0.71685 0.79435" quat="0.348712 -0.473739 -0.0140956 -0.808562" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.040454 0.015 0.001" pos="0.114246 -0.550709 0.65167" quat="0.762974 0.000957868 0.0633454 -0.643317" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.123791 0.0488189 0.001" pos="0.244983 -0.47386 0.630608" quat="0.907793 -0.408008 0.0176658 0.0955444" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.109079 0.0360421 0.001" pos="0.319786 -0.682166 0.537661" quat="0.83686 -0.276627 0.470244 0.0448684" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.055138 0.0220609 0.001" pos="0.138245 -0.440223 0.67475" quat="0.825104 -0.193323 -0.361383 0.388884" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0751447 0.0255813 0.001" pos="0.377565 -0.70368 0.632205" quat="0.954549 0.167681 0.246343 0.00588601" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0408444 0.016516 0.001" pos="-0.0644012 -0.391837 0.577513" quat="0.554434 0.0920699 0.340864 0.753616" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0618588 0.0194583 0.001" pos="0.0702237 -0.324539 0.534602" quat="0.714323 -0.232924 0.205344 0.627155" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.115389 0.0422687 0.001" pos="0.17681 -0.787973 0.70045" quat="0.994298 -0.0690727 -0.0787674 -0.0198924" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0776315 0.0323866 0.001" pos="-0.157518 -0.816038 0.68781" quat="0.0845816 0.185551 -0.0122177 -0.978911" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0475188 0.0171185 0.001" pos="0.0541341 -0.798305 0.737256" quat="0.488447 -0.326327 0.234685 -0.774502" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0873946 0.0385866 0.001" pos="-0.114568 -0.458293 0.666275" quat="0.0543245 -0.153298 0.323467 -0.932158" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.068383 0.0230196 0.001" pos="0.081325 -0.287196 0.557123" quat="0.786557 -0.0398501 0.335416 0.516948" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0972387 0.0413348 0.001" pos="0.0909019 -0.357921 0.679024" quat="0.58603 0.520996 -0.369775 0.498396" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0798516 0.0261933 0.001" pos="0.157404 -0.325228 0.569976" quat="0.893054 -0.411189 -0.0169308 0.181909" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.121461 0.05 0.001" pos="0.060983 -0.253692 0.485718" quat="0.57089 -0.371644 0.181811 0.709162" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.113713 0.0454707 0.001" pos="0.371269 -0.55649 0.672882" quat="0.916068 -0.103261 0.0589775 0.382986" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.112253 0.038264 0.001" pos="0.0895274 -0.824142 0.776751" quat="0.89648 0.231426 -0.373786 -0.0552204" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.110298 0.0384284 0.001" pos="0.279156 -0.558477 0.798274" quat="0.453212 0.486728 0.0266677 0.746313" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.109459 0.0385685 0.001" pos="0.0407899 -0.854468 0.697789" quat="0.671074 0.0309766 -0.124988 -0.730122" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.120611 0.0451066 0.001" pos="0.400384 -0.669582 0.635892" quat="0.871775 0.41815 0.174622 -0.186188" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0752687 0.0239696 0.001" pos="0.235239 -0.56337 0.805871" quat="0.781414 -0.537039 -0.0152389 -0.31741" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0735373 0.0238078 0.001" pos="0.276015 -0.701799 0.717081" quat="0.773155 -0.104368 -0.514929 -0.355227" material="leaf"/>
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
    <body name="avocado" pos="0.0129316 -0.35243 0.583429" quat="0.992734 0.119693 -0.01234 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188617 0.0188617 0.0182738" pos="0 0 -0.00633731" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0126243 0.0126243 0.0162771" pos="0 0 0.008334" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0226111 0.00132918 0.000613116 0.0549349" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00132918 0.000613116 0.0549349 0.00531672 0.00245247 0.0872587" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00531672 0.00245247 0.0872587 0.0119626 0.00551805 0.119582" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0227544 0.0139247 0.605751" xyaxes="-0.999641 0.0268025 0 -0.00162945 -0.0607727 0.99815" fovy="69.4"/>
  </worldbody>
</mujoco>
