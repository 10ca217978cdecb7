<mujoco model="hard-v2-035">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300092" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300092 -0.0783256 -0.559392 0.527339" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0783256 -0.559392 0.527339 -0.0844447 -0.589467 0.6957" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0844447 -0.589467 0.6957 -0.101776 -0.570108 0.810269" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0844447 -0.589467 0.6957 -0.0419899 -0.604455 0.80775" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0783256 -0.559392 0.527339 -0.180076 -0.495874 0.649118" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.180076 -0.495874 0.649118 -0.2813 -0.490368 0.728087" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.180076 -0.495874 0.649118 -0.264367 -0.508823 0.711979" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.180076 -0.495874 0.649118 -0.195757 -0.448925 0.754224" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0783256 -0.559392 0.527339 -0.227871 -0.594607 0.62616" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.227871 -0.594607 0.62616 -0.308437 -0.577658 0.719234" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.227871 -0.594607 0.62616 -0.343415 -0.649399 0.673741" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.300092 0.0226459 -0.630136 0.548638" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0226459 -0.630136 0.548638 0.102542 -0.731023 0.683373" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.102542 -0.731023 0.683373 0.182228 -0.820456 0.740124" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.102542 -0.731023 0.683373 0.184753 -0.78248 0.75554" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0226459 -0.630136 0.548638 0.0251558 -0.804844 0.682748" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.0251558 -0.804844 0.682748 0.0605217 -0.874868 0.714844" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0251558 -0.804844 0.682748 0.0544634 -0.857207 0.755045" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.300092 0.113142 -0.574709 0.510592" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.113142 -0.574709 0.510592 0.134493 -0.677029 0.673838" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.134493 -0.677029 0.673838 0.127817 -0.687332 0.816177" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.134493 -0.677029 0.673838 0.215546 -0.771231 0.755703" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.113142 -0.574709 0.510592 0.21953 -0.556823 0.643672" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.21953 -0.556823 0.643672 0.308109 -0.6057 0.725227" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.21953 -0.556823 0.643672 0.288107 -0.490611 0.723807" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.300092 0.0716167 -0.424066 0.576959" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0716167 -0.424066 0.576959 0.177707 -0.41373 0.756874" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.177707 -0.41373 0.756874 0.185025 -0.394495 0.857934" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.177707 -0.41373 0.756874 0.190932 -0.436764 0.887705" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.177707 -0.41373 0.756874 0.188475 -0.402176 0.863511" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0716167 -0.424066 0.576959 0.0499566 -0.317083 0.733563" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0499566 -0.317083 0.733563 0.0466934 -0.293776 0.751109" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0499566 -0.317083 0.733563 0.046216 -0.312189 0.784657" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0499566 -0.317083 0.733563 0.0379447 -0.303778 0.770793" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0716167 -0.424066 0.576959 0.0680494 -0.406202 0.775898" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0680494 -0.406202 0.775898 0.0626427 -0.359881 0.846818" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0680494 -0.406202 0.775898 0.0378183 -0.377825 0.866473" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0680494 -0.406202 0.775898 0.059719 -0.35534 0.842068" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.300092 -0.0488519 -0.42694 0.465812" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.0488519 -0.42694 0.465812 -0.102897 -0.302422 0.526582" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.102897 -0.302422 0.526582 -0.136903 -0.254004 0.530141" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.102897 -0.302422 0.526582 -0.103461 -0.249772 0.54596" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.0488519 -0.42694 0.465812 -0.0214121 -0.335103 0.578285" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0214121 -0.335103 0.578285 -0.0396192 -0.305875 0.689739" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0214121 -0.335103 0.578285 0.0185228 -0.285088 0.65524" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0214121 -0.335103 0.578285 -0.0195625 -0.248618 0.603705" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.0561163 -0.347507 0.689028 0.0642463 -0.32851 0.677175" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.109807 0.0447458 0.001" pos="0.242419 -0.648828 0.819803" quat="0.974834 -0.0463192 -0.167425 0.139724" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0510742 0.0228231 0.001" pos="-0.334594 -0.480858 0.690204" quat="-0.038305 -0.308622 -0.34319 0.886288" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.10201 0.032807 0.001" pos="0.125354 -0.866148 0.789526" quat="0.577041 0.0769855 -0.480261 -0.656084" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0647238 0.0286957 0.001" pos="0.18295 -0.830767 0.694524" quat="0.451412 0.679311 -0.267577 -0.512997" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0839315 0.0326261 0.001" pos="-0.309584 -0.444482 0.660909" quat="0.341564 -0.137312 0.0866776 0.925725" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0683758 0.0304156 0.001" pos="0.165126 -0.802872 0.803933" quat="0.334337 -0.384326 -0.0656539 -0.858022" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.105847 0.0317953 0.001" pos="0.17994 -0.876807 0.703705" quat="0.994469 0.0947015 0.0409614 -0.0196275" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0729575 0.0282473 0.001" pos="0.255726 -0.765501 0.711963" quat="0.953205 -0.204389 0.192698 0.111767" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.120892 0.0366415 0.001" pos="0.099597 -0.251008 0.773201" quat="0.742214 -0.290901 -0.0152537 0.603541" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0600829 0.0209486 0.001" pos="0.0277927 -0.604077 0.786127" quat="0.988721 -0.136531 0.0615666 -0.000203286" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0998015 0.0324733 0.001" pos="0.137075 -0.303189 0.864006" quat="0.517676 0.132876 0.0307024 0.844638" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0947413 0.0286396 0.001" pos="0.102778 -0.326772 0.8565" quat="0.296841 0.20996 0.318825 0.875301" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0699786 0.0213968 0.001" pos="0.00382609 -0.83714 0.814558" quat="0.0771605 0.470657 0.0103074 0.878876" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0647207 0.0276844 0.001" pos="0.18907 -0.641643 0.828748" quat="0.926049 -0.150418 -0.220233 0.267031" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0684068 0.0271285 0.001" pos="-0.245247 -0.500323 0.797418" quat="0.418809 -0.1671 -0.280138 -0.847467" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0768247 0.0332282 0.001" pos="0.0997582 -0.601296 0.789733" quat="0.397841 0.418562 0.38356 0.720701" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0858584 0.0322976 0.001" pos="0.12338 -0.807403 0.80929" quat="0.90825 -0.129344 -0.328139 0.225113" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0911925 0.0366926 0.001" pos="0.264245 -0.572916 0.772335" quat="0.538468 -0.53564 -0.229467 -0.608676" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115896 0.0499243 0.001" pos="0.178652 -0.838524 0.742202" quat="0.997299 0.0671818 -0.0101149 0.0279233" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114184 0.0434304 0.001" pos="0.39484 -0.597548 0.637621" quat="0.947294 -0.187415 0.25831 0.0280247" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0671212 0.0223665 0.001" pos="0.257251 -0.374483 0.814934" quat="0.959082 -0.206807 -0.0927239 0.169689" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0480973 0.021094 0.001" pos="0.176861 -0.647127 0.790241" quat="0.928946 -0.0914333 -0.205714 0.293905" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0806749 0.0272799 0.001" pos="-0.260606 -0.406328 0.678678" quat="0.528169 -0.129874 -0.174275 0.820853" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0911861 0.0342298 0.001" pos="-0.330116 -0.396745 0.71681" quat="0.498961 0.145531 0.335574 0.785652" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.110919 0.0355818 0.001" pos="-0.181318 -0.476552 0.798154" quat="0.414043 -0.0669683 -0.159853 0.893605" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.122231 0.0460781 0.001" pos="0.0483668 -0.796964 0.83452" quat="0.447518 0.0990111 -0.351315 -0.816396" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.117571 0.039319 0.001" pos="-0.248695 -0.467193 0.848893" quat="0.581402 0.498146 -0.404408 0.500277" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0748615 0.0327347 0.001" pos="-0.387394 -0.581303 0.671041" quat="0.331477 0.0227052 -0.0702652 0.940569" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.108768 0.0339407 0.001" pos="-0.0169153 -0.266751 0.803582" quat="0.26935 -0.342241 -0.441322 0.784574" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.109613 0.047848 0.001" pos="0.0696876 -0.198602 0.58806" quat="0.845203 -0.154581 0.154564 0.487695" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.110875 0.034353 0.001" pos="0.274621 -0.727033 0.70023" quat="0.952384 -0.218359 0.0971954 0.189309" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0890795 0.0293718 0.001" pos="0.180852 -0.854785 0.716173" quat="0.590159 0.212011 -0.0597586 -0.776655" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.100421 0.0432487 0.001" pos="0.262114 -0.732744 0.85405" quat="0.698939 0.46175 -0.314637 0.446402" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0664761 0.0204454 0.001" pos="-0.398002 -0.633004 0.619061" quat="-0.0528929 -0.346452 -0.364391 0.862782" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0609945 0.0207395 0.001" pos="0.129851 -0.362366 0.881572" quat="0.928157 -0.283422 -0.226448 -0.0831799" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0854865 0.0337943 0.001" pos="-0.335848 -0.569945 0.707474" quat="0.44952 -0.0514279 0.283477 -0.845534" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0525176 0.0193601 0.001" pos="0.324573 -0.528006 0.766592" quat="0.794437 -0.372709 -0.192844 -0.439055" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0517237 0.0173461 0.001" pos="0.0268178 -0.39245 0.89273" quat="0.358452 -0.321021 -0.194239 -0.854826" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0609754 0.0186496 0.001" pos="-0.266523 -0.467174 0.773651" quat="0.0625143 -0.170883 0.345417 -0.92064" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0756568 0.0296003 0.001" pos="-0.142624 -0.383534 0.729763" quat="0.794492 -0.377571 -0.198227 0.432352" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.064746 0.0226883 0.001" pos="-0.20922 -0.372509 0.737468" quat="0.603325 -0.224156 -0.121501 0.755639" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.110586 0.0460088 0.001" pos="0.38954 -0.596291 0.637394" quat="0.826485 0.499314 0.209771 -0.153634" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.102245 0.0446723 0.001" pos="0.26804 -0.63464 0.829514" quat="0.423313 -0.402597 -0.412026 -0.699254" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0944758 0.0333112 0.001" pos="0.2736 -0.393448 0.684735" quat="0.587731 0.356403 0.528676 0.498047" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0519142 0.0161591 0.001" pos="-0.270358 -0.462693 0.657569" quat="0.350205 -0.0949342 0.226873 0.90381" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.101391 0.0312223 0.001" pos="-0.0489881 -0.328761 0.857639" quat="0.141751 0.018914 -0.198548 0.969602" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0984766 0.0442681 0.001" pos="0.0499605 -0.547411 0.787262" quat="0.968428 -0.0331989 -0.00737329 0.246962" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.122943 0.0423398 0.001" pos="-0.217896 -0.316719 0.724913" quat="0.645483 0.0393264 0.193362 0.737846" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0566238 0.0186587 0.001" pos="-0.0790626 -0.358876 0.717399" quat="0.425883 -0.208021 -0.0234492 -0.880228" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.11424 0.0411957 0.001" pos="0.375583 -0.617535 0.621053" quat="0.85174 0.415889 0.205875 -0.243289" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0852199 0.0286072 0.001" pos="0.127032 -0.404558 0.901832" quat="0.860222 -0.275491 -0.303846 -0.302986" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0972133 0.0312536 0.001" pos="-0.127321 -0.502033 0.824612" quat="0.89538 -0.0453008 -0.345068 -0.277795" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0859666 0.0277106 0.001" pos="-0.254676 -0.699335 0.682206" quat="0.7112 -0.0801221 -0.232103 -0.658714" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.04322 0.0185126 0.001" pos="0.0128331 -0.292365 0.711088" quat="0.972459 0.0692193 -0.179145 0.13206" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.101933 0.044943 0.001" pos="-0.173529 -0.659514 0.745815" quat="0.359772 0.0539664 -0.472279 -0.802872" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0898786 0.0318708 0.001" pos="0.144103 -0.291648 0.816212" quat="0.93565 0.302039 -0.115012 0.141787" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0514964 0.0216083 0.001" pos="0.160447 -0.385908 0.917806" quat="0.4638 0.235927 -0.0545102 0.852207" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.122337 0.05 0.001" pos="-0.0335943 -0.261685 0.80488" quat="0.396981 -0.0517989 0.225144 0.888275" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.110921 0.0406942 0.001" pos="-0.236407 -0.274078 0.469021" quat="-0.0108051 0.245988 -0.110119 -0.962937" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0851644 0.0351471 0.001" pos="-0.245396 -0.597071 0.730543" quat="0.654951 -0.18502 -0.085668 -0.727645" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0990267 0.036995 0.001" pos="-0.147126 -0.276166 0.681276" quat="0.143254 0.0190212 0.0608902 0.987628" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0416248 0.0168192 0.001" pos="-0.334952 -0.672302 0.717296" quat="0.364814 -0.576888 -0.0219319 -0.7305" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.07484 0.0299784 0.001" pos="0.208623 -0.454257 0.718922" quat="0.441728 0.227652 0.00794186 0.867749" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119226 0.05 0.001" pos="0.137511 -0.519084 0.887974" quat="0.543963 -0.157116 -0.121846 -0.815213" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0994314 0.0361568 0.001" pos="-0.346994 -0.763771 0.674701" quat="0.695809 0.0145463 -0.0210388 -0.717771" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0791387 0.0326722 0.001" pos="0.124943 -0.860678 0.78428" quat="0.350148 -0.42902 0.115052 -0.824683" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.108204 0.0478367 0.001" pos="-0.0594889 -0.672182 0.860955" quat="0.797018 -0.179781 -0.167247 -0.551788" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.123271 0.0380943 0.001" pos="0.261708 -0.818447 0.653956" quat="0.925755 0.0584013 0.305311 -0.215297" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0642863 0.0267576 0.001" pos="0.22633 -0.715499 0.796911" quat="0.813605 -0.241294 -0.525718 0.0586945" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0983493 0.0317883 0.001" pos="-0.234022 -0.449963 0.808434" quat="0.7565 -0.0576189 -0.620668 0.197887" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0844227 0.0272061 0.001" pos="0.0590603 -0.243536 0.574874" quat="0.791276 -0.423915 0.0268396 0.439839" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.05478 0.0223364 0.001" pos="0.0782773 -0.252068 0.791434" quat="0.831362 0.187276 0.00201037 0.523222" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0791903 0.0270084 0.001" pos="-0.38478 -0.539253 0.679628" quat="0.219842 -0.215429 0.0243007 0.951141" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0442674 0.019604 0.001" pos="0.145789 -0.762619 0.787859" quat="-0.0627697 0.647696 0.0881038 0.75418" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0476214 0.0178048 0.001" pos="0.00681767 -0.863857 0.792343" quat="0.111039 -0.3472 -0.075428 -0.928134" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.052926 0.0195451 0.001" pos="-0.00740214 -0.868673 0.766165" quat="0.285153 -0.164797 -0.327722 -0.88551" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0738568 0.0299875 0.001" pos="0.0127378 -0.402169 0.906957" quat="0.197718 -0.424371 0.155457 -0.869856" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.118818 0.0471515 0.001" pos="-0.324625 -0.745674 0.750169" quat="0.545972 -0.455296 0.0144224 -0.703145" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.107263 0.039503 0.001" pos="-0.242447 -0.346194 0.715298" quat="0.547494 0.00982441 0.192579 0.814289" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0615635 0.0202431 0.001" pos="0.198558 -0.735468 0.72029" quat="0.962848 -0.175246 -0.150636 0.139716" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115814 0.0408657 0.001" pos="0.248084 -0.729668 0.781764" quat="0.972961 -0.02688 -0.129399 -0.18942" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0501117 0.0185431 0.001" pos="-0.340725 -0.522676 0.706043" quat="0.479885 -0.147525 -0.054264 0.863135" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0616839 0.0214771 0.001" pos="-0.156657 -0.619994 0.820102" quat="0.287159 -0.22412 0.257318 -0.89504" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0567269 0.0249289 0.001" pos="-0.0781037 -0.220963 0.582782" quat="0.251647 -0.173447 -0.150086 0.940247" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0855245 0.0322178 0.001" pos="0.26956 -0.784178 0.767606" quat="0.973198 0.0410406 -0.14363 0.174848" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119972 0.05 0.001" pos="0.281488 -0.792119 0.666951" quat="0.717409 0.662663 0.163572 -0.139447" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.113593 0.05 0.001" pos="0.243971 -0.730799 0.850161" quat="0.954707 -0.200427 -0.0969653 -0.197384" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.106331 0.0432625 0.001" pos="-0.361907 -0.514077 0.64001" quat="0.0316809 0.311511 0.0270472 -0.949329" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0930257 0.0326978 0.001" pos="-0.0571269 -0.299627 0.770646" quat="0.0579297 0.0889199 0.168664 0.979944" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0484046 0.0217103 0.001" pos="-0.0425581 -0.335708 0.649628" quat="0.324066 -0.400997 -0.392884 -0.761462" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.123944 0.0381575 0.001" pos="-0.405396 -0.535818 0.636529" quat="0.238854 -0.153365 0.325968 0.901761" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0606042 0.020453 0.001" pos="-0.274197 -0.572364 0.78546" quat="0.794704 -0.292178 -0.512765 -0.141951" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0769625 0.0243264 0.001" pos="0.273426 -0.466224 0.869577" quat="0.943164 0.27044 -0.0927659 -0.169405" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0998031 0.0382564 0.001" pos="0.33783 -0.414663 0.656868" quat="0.856275 -0.0501376 0.289444 0.424856" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0753304 0.029187 0.001" pos="-0.108857 -0.437549 0.744126" quat="0.968561 0.108785 -0.137488 0.176501" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0839994 0.0354338 0.001" pos="0.127317 -0.810982 0.803589" quat="0.920738 0.142101 -0.22186 0.287798" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0673606 0.0285629 0.001" pos="-0.222271 -0.46634 0.769109" quat="0.647132 0.400798 -0.409785 0.50265" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.116447 0.0406046 0.001" pos="-0.387697 -0.639665 0.558611" quat="0.122769 0.388474 0.176375 -0.896051" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0581143 0.0252455 0.001" pos="0.244581 -0.743288 0.75055" quat="0.961992 -0.0652876 -0.00127604 0.265154" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0867554 0.0383281 0.001" pos="0.138212 -0.591625 0.849134" quat="0.715059 0.19942 -0.039949 0.668825" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.10919 0.0372423 0.001" pos="0.316362 -0.720771 0.727783" quat="0.978324 -0.173053 0.0110772 0.113187" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105557 0.0415857 0.001" pos="0.142135 -0.890497 0.829683" quat="0.498274 -0.292304 -0.300151 -0.759072" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.114445 0.0484721 0.001" pos="0.0743101 -0.438417 0.912592" quat="0.146646 -0.193688 -0.0116568 -0.969971" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.109824 0.0463817 0.001" pos="0.262362 -0.334849 0.844643" quat="0.883087 0.199615 -0.0867199 0.415682" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.100962 0.0369984 0.001" pos="-0.0399397 -0.187684 0.475702" quat="0.861043 -0.179266 0.253675 0.402638" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0536551 0.0235088 0.001" pos="0.0990517 -0.346647 0.846178" quat="0.811757 0.426734 0.00449152 0.398658" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.110303 0.0446516 0.001" pos="0.200412 -0.69179 0.830975" quat="0.673576 0.396089 -0.445126 0.437346" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0665932 0.0238146 0.001" pos="0.00997273 -0.662164 0.789832" quat="0.914475 0.073313 0.0212115 -0.39738" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0522326 0.0170064 0.001" pos="0.0715501 -0.331836 0.804839" quat="0.750185 0.170881 0.119401 0.627507" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0793638 0.0327279 0.001" pos="0.104821 -0.429832 0.893106" quat="0.206225 -0.132472 -0.336334 -0.909286" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112668 0.0387573 0.001" pos="0.331868 -0.781116 0.704024" quat="0.974966 0.0707451 0.203638 -0.0544826" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0964822 0.0378536 0.001" pos="0.125479 -0.794072 0.791616" quat="0.663759 0.199719 -0.319267 -0.646223" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.124139 0.05 0.001" pos="0.2413 -0.566359 0.892992" quat="0.788264 -0.244206 0.145011 -0.545871" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0598391 0.0220746 0.001" pos="0.296769 -0.677992 0.728016" quat="0.668059 0.0284434 -0.0908413 -0.737995" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0900481 0.0327028 0.001" pos="-0.114442 -0.47432 0.77183" quat="0.594647 0.23402 0.246045 0.728761" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0588985 0.0261639 0.001" pos="-0.243721 -0.499597 0.776152" quat="0.732625 0.151361 -0.632986 0.199197" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0902024 0.0357969 0.001" pos="-0.0153611 -0.390743 0.906545" quat="0.0683579 -0.371973 0.288639 -0.879574" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0552545 0.0177707 0.001" pos="0.0957125 -0.396696 0.893278" quat="0.85435 -0.0427937 -0.427841 -0.291901" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0524188 0.0212782 0.001" pos="0.0282074 -0.304814 0.828731" quat="0.461273 -0.17845 -0.0449784 0.867963" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0690364 -0.290704 0.3" quat="0.934317 0 0 -0.356443" material="board"/>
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
    <body name="avocado" pos="0.0409636 -0.330704 0.587652" quat="0.998385 -0.0350775 0.0446814 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223034 0.0223034 0.0295014" pos="0 0 -0.0069799" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0168232 0.0168232 0.0273023" pos="0 0 0.00917905" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0344813 0.00168843 -0.00046159 0.0533794" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00168843 -0.00046159 0.0533794 0.00675371 -0.00184636 0.0722775" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00675371 -0.00184636 0.0722775 0.0151958 -0.00415431 0.0911756" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00423195 -0.051525 0.570435" xyaxes="-0.988142 -0.153544 0 -0.000807525 0.00519687 0.999986" fovy="69.4"/>
  </worldbody>
</mujoco>
