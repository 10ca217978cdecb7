<mujoco model="hard-v1-188">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307308" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307308 -0.00941146 -0.407503 0.599891" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00941146 -0.407503 0.599891 0.0224188 -0.261918 0.707209" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="-0.00941146 -0.407503 0.599891 -0.10339 -0.308371 0.762525" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.10339 -0.308371 0.762525 -0.103394 -0.293304 0.777315" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.10339 -0.308371 0.762525 -0.118001 -0.305054 0.798031" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.10339 -0.308371 0.762525 -0.101914 -0.295066 0.781604" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.012" fromto="0.01 -0.5 0.307308 -0.0505541 -0.562515 0.47396" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00848528" fromto="-0.0505541 -0.562515 0.47396 -0.148355 -0.523082 0.566615" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.148355 -0.523082 0.566615 -0.233672 -0.501065 0.605376" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.148355 -0.523082 0.566615 -0.182292 -0.477705 0.636165" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.148355 -0.523082 0.566615 -0.251839 -0.494315 0.599362" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0505541 -0.562515 0.47396 -0.177273 -0.594306 0.547162" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.177273 -0.594306 0.547162 -0.267805 -0.626304 0.569751" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.177273 -0.594306 0.547162 -0.234587 -0.636245 0.636132" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.177273 -0.594306 0.547162 -0.225986 -0.605738 0.633812" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.307308 0.0427551 -0.602633 0.526785" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0427551 -0.602633 0.526785 0.0785622 -0.728543 0.666278" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0785622 -0.728543 0.666278 0.158143 -0.783605 0.747186" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0785622 -0.728543 0.666278 0.0933659 -0.825377 0.73369" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0785622 -0.728543 0.666278 0.157729 -0.779834 0.777104" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0427551 -0.602633 0.526785 0.0100276 -0.633633 0.676797" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0100276 -0.633633 0.676797 0.0289085 -0.638398 0.774224" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0100276 -0.633633 0.676797 -0.0371074 -0.608216 0.785219" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0100276 -0.633633 0.676797 -0.0217713 -0.608645 0.794751" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.307308 0.112676 -0.52908 0.455826" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.112676 -0.52908 0.455826 0.162284 -0.557523 0.582093" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.162284 -0.557523 0.582093 0.221819 -0.536992 0.64089" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.162284 -0.557523 0.582093 0.244317 -0.57968 0.644861" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.112676 -0.52908 0.455826 0.200626 -0.478955 0.518988" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.200626 -0.478955 0.518988 0.232621 -0.437923 0.570226" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.200626 -0.478955 0.518988 0.237142 -0.413169 0.534932" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.200626 -0.478955 0.518988 0.256458 -0.476521 0.578152" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.112676 -0.52908 0.455826 0.145441 -0.489117 0.555879" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.145441 -0.489117 0.555879 0.154178 -0.464156 0.629485" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.145441 -0.489117 0.555879 0.143785 -0.453534 0.637592" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.145441 -0.489117 0.555879 0.169573 -0.422871 0.601847" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.003" fromto="-0.10339 -0.308371 0.762525 0.0143661 -0.353623 0.705485" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.097654 0.0348667 0.001" pos="0.304705 -0.593732 0.599591" quat="0.900845 0.334784 0.0407872 -0.273376" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122026 0.05 0.001" pos="-0.00168053 -0.848719 0.829593" quat="0.0598795 -0.386776 0.0782722 -0.916893" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.064188 0.0241124 0.001" pos="0.22533 -0.490348 0.652334" quat="0.846245 -0.482837 -0.0444912 -0.220815" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.115247 0.0374746 0.001" pos="0.207073 -0.493648 0.696461" quat="0.160527 -0.538995 -0.122056 -0.817813" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0630983 0.026544 0.001" pos="-0.268638 -0.554697 0.592776" quat="0.285796 0.132295 0.498115 0.807899" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0866808 0.0388841 0.001" pos="-0.248429 -0.402991 0.625532" quat="0.647171 0.0619813 -0.084171 0.755144" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0879108 0.0301806 0.001" pos="0.221849 -0.706045 0.772995" quat="0.802865 0.487263 0.101176 0.328248" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0956145 0.0295479 0.001" pos="-0.0606641 -0.198901 0.74574" quat="0.766181 -0.315314 -0.0187255 0.559637" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.117573 0.05 0.001" pos="0.10175 -0.329451 0.617291" quat="0.584251 -0.010802 0.116194 0.803139" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.067103 0.0282836 0.001" pos="0.243332 -0.532599 0.636666" quat="0.549537 -0.343613 -0.186825 -0.738266" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0947667 0.0398826 0.001" pos="-0.00104489 -0.869553 0.768096" quat="0.153916 -0.215076 0.273891 -0.924681" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0786151 0.0329078 0.001" pos="-0.0928701 -0.680265 0.806742" quat="0.436876 0.106347 -0.450831 -0.771091" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.105418 0.0334584 0.001" pos="0.138364 -0.232817 0.702052" quat="0.882575 0.451765 0.0732735 0.107709" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.092055 0.0276609 0.001" pos="-0.311293 -0.541457 0.62664" quat="0.287891 0.136713 0.499022 0.805857" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.10379 0.0325451 0.001" pos="0.260945 -0.579321 0.637508" quat="0.695505 -0.18751 -0.178511 -0.670259" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0724216 0.0219677 0.001" pos="-0.268374 -0.60197 0.634927" quat="0.0391135 0.504168 0.040221 0.861781" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0975287 0.0429429 0.001" pos="-0.269236 -0.449682 0.519325" quat="0.448273 -0.161877 0.467782 0.74433" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118821 0.0472857 0.001" pos="-0.286432 -0.752058 0.593619" quat="0.551675 -0.0441041 0.348411 -0.756518" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0859799 0.0335319 0.001" pos="-0.306868 -0.694061 0.595763" quat="0.208358 0.314149 -0.339789 -0.86165" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0862886 0.0360059 0.001" pos="-0.291864 -0.542337 0.528977" quat="0.216267 0.321027 0.0147808 -0.921928" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0729866 0.0328343 0.001" pos="-0.194716 -0.678021 0.673042" quat="0.801791 -0.186633 -0.150635 -0.547366" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.122784 0.0421582 0.001" pos="0.148807 -0.259966 0.762042" quat="0.963289 -0.175271 -0.201241 -0.0292609" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0464105 0.0191348 0.001" pos="-0.260057 -0.536891 0.569221" quat="0.341451 0.119454 0.355246 -0.861941" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0554963 0.0187732 0.001" pos="-0.100723 -0.627259 0.768435" quat="0.112359 0.0571943 -0.115738 -0.985246" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0548709 0.0218301 0.001" pos="-0.276851 -0.684933 0.609203" quat="0.315238 0.313344 -0.245112 -0.861604" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.101618 0.044895 0.001" pos="0.0316734 -0.865382 0.647515" quat="0.456548 0.243703 0.030313 -0.855134" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0948524 0.0345859 0.001" pos="0.246621 -0.685045 0.675854" quat="0.612321 -0.36817 0.176668 -0.676981" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0622838 0.0209748 0.001" pos="-0.0409205 -0.685911 0.769783" quat="0.571354 -0.140748 -0.149096 -0.794679" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0759768 0.0294324 0.001" pos="-0.040242 -0.203345 0.684837" quat="0.395829 -0.0805297 0.0606804 0.912772" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0465892 0.0181368 0.001" pos="-0.230874 -0.50968 0.648019" quat="0.279745 -0.0302729 -0.445616 -0.849854" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0874901 0.0283501 0.001" pos="-0.13065 -0.57231 0.763662" quat="0.200196 -0.0597626 0.242515 0.947384" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0925524 0.0353359 0.001" pos="-0.158509 -0.67261 0.694047" quat="0.874368 -0.213625 -0.310526 -0.305644" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0498492 0.0207394 0.001" pos="-0.291411 -0.489798 0.548185" quat="0.121503 -0.424418 0.170161 0.880994" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0883765 0.0334599 0.001" pos="-0.264506 -0.718879 0.589539" quat="0.646089 -0.0865129 -0.0823496 -0.753859" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.104987 0.0337716 0.001" pos="-0.285978 -0.709016 0.622344" quat="0.475546 0.154473 -0.175018 -0.848152" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0470697 0.0164816 0.001" pos="0.14588 -0.835754 0.761291" quat="0.652772 -0.231264 0.271043 -0.668537" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.124719 0.0402313 0.001" pos="-0.349599 -0.558444 0.597558" quat="0.159987 -0.107266 -0.0734351 0.978522" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0796927 0.0256476 0.001" pos="0.302149 -0.509955 0.631082" quat="0.90977 0.143235 0.103104 0.375729" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.123527 0.05 0.001" pos="0.121232 -0.906222 0.760946" quat="0.652739 -0.0251025 -0.00684527 -0.757136" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0511174 0.0168081 0.001" pos="0.203809 -0.435949 0.622669" quat="0.974666 0.0208946 -0.0574939 0.215136" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0859597 0.0269912 0.001" pos="0.215107 -0.705931 0.815039" quat="0.803128 -0.373019 -0.366521 0.285489" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0574833 0.0249763 0.001" pos="-0.242808 -0.506316 0.673864" quat="-0.140535 -0.616732 0.212991 -0.744665" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0529741 0.0173162 0.001" pos="-0.0110374 -0.552396 0.742207" quat="0.677204 0.109553 0.0939639 0.721501" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100717 0.0334078 0.001" pos="0.0430369 -0.550662 0.845675" quat="0.895786 0.209429 -0.214959 0.327871" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0565196 0.0235991 0.001" pos="0.277826 -0.401858 0.530945" quat="0.915259 -0.00866272 0.259082 0.308387" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0770961 0.0233018 0.001" pos="0.0569524 -0.599943 0.841746" quat="0.955547 -0.11971 -0.268984 0.0157449" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.10607 0.0437376 0.001" pos="-0.205788 -0.556379 0.719909" quat="0.463929 -0.412272 -0.138084 -0.771839" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0935056 0.0388558 0.001" pos="-0.322472 -0.611475 0.482449" quat="0.184709 -0.390876 0.284805 0.855561" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0510741 0.0202686 0.001" pos="-0.209535 -0.423597 0.609785" quat="0.541293 -0.0291114 0.327173 0.774023" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0750489 0.0264111 0.001" pos="-0.270499 -0.483424 0.62541" quat="0.0249036 0.0416688 0.085246 -0.995177" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.107247 0.0472059 0.001" pos="0.104855 -0.324329 0.569511" quat="0.461663 -0.148894 0.00445198 0.874459" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0403437 0.0179259 0.001" pos="-0.0764757 -0.633668 0.753416" quat="0.161478 -0.0603341 0.470115 -0.865608" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0496678 0.0190142 0.001" pos="0.122672 -0.750848 0.735732" quat="0.896941 -0.0674785 -0.436895 0.00817368" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0616054 0.0229278 0.001" pos="-0.0648663 -0.676572 0.780498" quat="0.471586 -0.14784 -0.0259697 -0.868951" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0818538 0.0336182 0.001" pos="0.038064 -0.896659 0.698461" quat="0.341117 0.313285 -0.248228 -0.850808" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.11143 0.0391983 0.001" pos="0.00347074 -0.70492 0.84665" quat="0.686813 -0.396044 -0.115546 -0.598403" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0455176 0.0169496 0.001" pos="0.201844 -0.499466 0.683961" quat="0.499686 0.292022 -0.260565 0.772751" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0963268 0.0314605 0.001" pos="-0.267218 -0.387854 0.612255" quat="0.618416 0.143204 0.0702322 0.769495" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0547066 0.0171512 0.001" pos="-0.290311 -0.576202 0.593221" quat="0.263076 0.29757 0.201358 0.895376" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110391 0.0401505 0.001" pos="-0.0947079 -0.254698 0.683815" quat="0.277682 0.0883522 0.00940517 0.956555" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0887602 0.0274437 0.001" pos="-0.300282 -0.556893 0.65825" quat="0.203816 -0.424052 0.279151 -0.837086" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0821648 0.0333575 0.001" pos="0.185659 -0.83868 0.736542" quat="0.825292 0.549256 -0.109367 -0.0724553" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0803703 0.0254525 0.001" pos="-0.27851 -0.687018 0.505194" quat="0.559289 0.159867 0.347907 -0.735254" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0726906 0.0229736 0.001" pos="0.106988 -0.390329 0.633006" quat="0.454643 0.155654 0.244215 0.842277" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0928629 0.0313444 0.001" pos="0.268875 -0.625018 0.681775" quat="0.847021 0.0261135 -0.238379 -0.474394" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0412675 0.0160983 0.001" pos="0.12981 -0.780059 0.825956" quat="-0.0482766 -0.499574 0.0871673 -0.860522" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0611922 0.022073 0.001" pos="0.0341416 -0.570609 0.759198" quat="0.878915 -0.164858 -0.306317 0.326342" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.105617 0.0434293 0.001" pos="0.0873761 -0.800506 0.869641" quat="0.149859 -0.449275 -0.078864 -0.877197" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0909504 0.0294169 0.001" pos="-0.246502 -0.55455 0.642493" quat="0.283735 -0.18991 -0.0581661 -0.938107" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0402184 0.015 0.001" pos="0.269867 -0.527999 0.585408" quat="0.772769 0.239638 -0.289181 -0.51164" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0453145 0.015 0.001" pos="0.0357247 -0.695896 0.763843" quat="0.751626 -0.155961 0.0224844 -0.640491" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.046181 0.0172518 0.001" pos="0.0877365 -0.804225 0.703767" quat="0.59968 -0.0631286 -0.068869 -0.794768" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.069424 0.0250659 0.001" pos="-0.291997 -0.561002 0.593896" quat="0.367941 -0.138162 0.479321 -0.784718" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0933109 0.0413723 0.001" pos="0.190108 -0.456906 0.705952" quat="0.556805 0.215785 -0.249242 0.762419" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.11431 0.05 0.001" pos="-0.302801 -0.603492 0.609393" quat="0.423318 -0.0358179 -0.0161527 -0.905129" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.124613 0.0408065 0.001" pos="0.264771 -0.366689 0.657702" quat="0.780175 0.0749892 -0.543225 0.301016" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0467819 0.0195012 0.001" pos="-0.0786224 -0.246198 0.755173" quat="0.725277 -0.40813 -0.0863274 0.547678" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0481595 0.0180954 0.001" pos="-0.222906 -0.646663 0.60058" quat="0.557724 -0.275018 -0.288234 -0.728169" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0995455 0.0402515 0.001" pos="0.0546126 -0.761329 0.813819" quat="0.0224005 -0.487664 0.0446687 -0.8716" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0509623 0.015671 0.001" pos="0.229144 -0.528428 0.5965" quat="0.648552 -0.195499 -0.280481 -0.680066" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0493525 0.0179508 0.001" pos="0.293305 -0.518398 0.551475" quat="0.708876 0.597769 -0.117339 -0.355526" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.118364 0.0469946 0.001" pos="0.247555 -0.369412 0.619981" quat="0.822832 0.415971 0.208305 0.326383" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0887902 0.0300331 0.001" pos="0.151577 -0.439348 0.694204" quat="0.0244737 -0.663123 -0.0197695 -0.747849" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0564571 0.0245595 0.001" pos="0.115237 -0.393749 0.574958" quat="0.429468 0.026643 0.202803 0.879612" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103251 0.0315467 0.001" pos="0.0576189 -0.643771 0.833299" quat="0.899419 -0.164325 -0.355839 -0.193447" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.122645 0.05 0.001" pos="-0.303961 -0.568595 0.664387" quat="0.187088 0.426723 -0.0220879 0.884544" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0602919 0.0189182 0.001" pos="0.0400478 -0.839071 0.785057" quat="0.0420795 -0.379675 0.138247 -0.913764" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123908 0.05 0.001" pos="-0.0416819 -0.729066 0.84852" quat="0.601184 -0.331257 -0.0259312 -0.726756" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122347 0.0491291 0.001" pos="-0.00815282 -0.734005 0.833898" quat="0.57626 -0.435144 0.0894842 -0.685978" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0770285 0.026138 0.001" pos="0.122808 -0.860442 0.804527" quat="0.532352 0.163912 -0.487007 -0.672724" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0681382 0.0229684 0.001" pos="0.243547 -0.657856 0.673143" quat="0.69882 -0.0837897 -0.160421 -0.692023" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0945706 0.0337285 0.001" pos="0.310768 -0.506599 0.584586" quat="0.919287 -0.246592 0.222975 0.210679" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0525866 0.0235717 0.001" pos="-0.181602 -0.426041 0.596168" quat="0.662964 0.0277373 0.275061 0.695738" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117971 0.0440827 0.001" pos="-0.0449132 -0.165941 0.650935" quat="0.482957 -0.142788 0.13842 0.852763" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110969 0.045361 0.001" pos="0.0264914 -0.46964 0.680617" quat="0.0779803 -0.168393 -0.0741171 -0.979831" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0585333 0.0244167 0.001" pos="0.311679 -0.517764 0.553877" quat="0.910623 0.232758 0.0876946 -0.33" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0491812 0.0196214 0.001" pos="-0.137021 -0.450193 0.5799" quat="0.747072 -0.319691 -0.178406 0.554845" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.112316 0.0427679 0.001" pos="0.0694933 -0.369844 0.641451" quat="0.391219 0.119878 0.155389 0.899128" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100699 0.0396915 0.001" pos="-0.208566 -0.741008 0.610915" quat="0.736345 0.0982498 -0.0685995 -0.665911" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0487435 0.02001 0.001" pos="-0.231637 -0.544379 0.615289" quat="0.526099 -0.177321 -0.456659 0.695154" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0854723 0.0308345 0.001" pos="-0.062448 -0.670972 0.781877" quat="0.0704956 -0.270597 0.402598 -0.871621" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0720692 0.0229453 0.001" pos="-0.331294 -0.584212 0.527578" quat="0.264429 -0.25591 0.016114 0.929692" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.106794 0.044048 0.001" pos="0.0438092 -0.539645 0.845089" quat="0.908002 -0.0878553 -0.297894 0.281201" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0979152 0.0404962 0.001" pos="-0.286235 -0.552641 0.691746" quat="0.489967 -0.176724 -0.685902 0.508172" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0699034 0.0289241 0.001" pos="-0.192639 -0.704118 0.620957" quat="0.745039 -0.302082 0.144086 -0.576977" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.121584 0.05 0.001" pos="-0.187071 -0.761641 0.662076" quat="0.813578 -0.109707 -0.0399267 -0.569615" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.065518 0.0256093 0.001" pos="-0.01768 -0.263865 0.618136" quat="0.51734 -0.273781 0.0437371 0.809624" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0970726 0.0291768 0.001" pos="0.150547 -0.715783 0.86879" quat="0.643412 0.23233 -0.420542 0.595977" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119704 0.05 0.001" pos="-0.235016 -0.376209 0.595556" quat="0.629281 0.00395702 -0.00866324 0.77712" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0570699 0.022913 0.001" pos="0.0192865 -0.650394 0.836767" quat="0.884653 0.047283 -0.346015 -0.308911" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0559215 0.0235637 0.001" pos="0.0925641 -0.492937 0.658512" quat="0.358947 -0.0888442 -0.516156 -0.772559" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.045238 0.015233 0.001" pos="0.239525 -0.393963 0.481926" quat="0.648415 -0.400583 0.275418 0.585863" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0404119 0.015 0.001" pos="0.109112 -0.866618 0.700199" quat="0.791421 -0.125446 0.445195 -0.399647" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0746968 0.0275142 0.001" pos="0.218361 -0.494629 0.650048" quat="0.89 -0.346769 -0.169919 -0.242442" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.101648 0.0329046 0.001" pos="0.0642574 -0.649229 0.86227" quat="0.924964 -0.114869 -0.285137 -0.223482" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0537115 0.018343 0.001" pos="-0.242894 -0.550446 0.554334" quat="0.217238 0.309048 -0.334979 -0.863184" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122174 0.0494059 0.001" pos="0.285689 -0.744008 0.71587" quat="0.875116 -0.446183 0.0367837 0.183683" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0648139 0.020235 0.001" pos="0.0362088 -0.87207 0.710812" quat="0.318328 0.218083 -0.256424 -0.886202" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0472977 0.0164029 0.001" pos="0.00104914 -0.58832 0.798658" quat="0.521728 -0.0648232 -0.464429 0.712674" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.10038 0.0346965 0.001" pos="0.19362 -0.860675 0.709687" quat="0.85386 0.0845393 0.161591 -0.487509" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0998514 0.0407295 0.001" pos="-0.224407 -0.346498 0.787577" quat="0.181188 0.0518476 -0.0462726 -0.98099" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.10192 0.0414288 0.001" pos="-0.029323 -0.709657 0.834701" quat="0.622942 -0.345183 -0.0479155 -0.700354" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0905883 0.0274242 0.001" pos="0.160481 -0.420497 0.637045" quat="0.0896642 0.431837 0.113532 0.890274" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0981839 0.0392429 0.001" pos="0.216728 -0.545419 0.670156" quat="0.879582 0.0939714 -0.301421 -0.355879" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0459774 0.015 0.001" pos="-0.284711 -0.675025 0.537382" quat="0.515038 0.307224 0.0376903 -0.79933" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0911301 0.0348824 0.001" pos="0.245574 -0.444812 0.653428" quat="0.976433 -0.158141 -0.140111 0.0440265" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0926129 0.0294066 0.001" pos="-0.32899 -0.586478 0.609322" quat="0.123146 -0.0790481 0.324033 0.93466" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0696216 0.0269466 0.001" pos="-0.271803 -0.665029 0.600796" quat="0.329479 0.246322 -0.358608 -0.837955" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0974096 -0.3076 0.3" quat="0.941966 0 0 -0.335709" material="board"/>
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
    <body name="avocado" pos="0.0125904 -0.3476 0.600043" quat="0.998568 0.0190835 -0.0499776 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0182468 0.0182468 0.0259816" pos="0 0 -0.00327147" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0156262 0.0156262 0.0249508" pos="0 0 0.00430221" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027253 0.00136696 -0.000222507 0.0531322" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00136696 -0.000222507 0.0531322 0.00546784 -0.000890026 0.0790114" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00546784 -0.000890026 0.0790114 0.0123026 -0.00200256 0.104891" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0134576 0.0464693 0.621106" xyaxes="-0.997823 -0.0659562 0 0.00351272 -0.0531423 0.998581" fovy="69.4"/>
  </worldbody>
</mujoco>
