<mujoco model="hard-v2-136">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314176" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314176 0.0144827 -0.454266 0.488961" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0144827 -0.454266 0.488961 0.0270964 -0.355929 0.557129" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0270964 -0.355929 0.557129 0.00844956 -0.293101 0.582049" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0270964 -0.355929 0.557129 0.0060676 -0.293737 0.60315" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0270964 -0.355929 0.557129 0.0258453 -0.293114 0.573702" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0144827 -0.454266 0.488961 -0.0213477 -0.374305 0.564315" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0213477 -0.374305 0.564315 -0.0484875 -0.33651 0.626046" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0213477 -0.374305 0.564315 -0.0141049 -0.309281 0.588363" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.314176 -0.0831755 -0.533937 0.57544" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0831755 -0.533937 0.57544 -0.101957 -0.482371 0.752905" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.101957 -0.482371 0.752905 -0.161118 -0.417069 0.843156" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.101957 -0.482371 0.752905 -0.0870457 -0.430511 0.861536" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.101957 -0.482371 0.752905 -0.11667 -0.501387 0.873231" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0831755 -0.533937 0.57544 -0.15428 -0.467147 0.733747" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.15428 -0.467147 0.733747 -0.228394 -0.448782 0.827172" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.15428 -0.467147 0.733747 -0.238089 -0.477738 0.835076" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.15428 -0.467147 0.733747 -0.163921 -0.419428 0.837523" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0831755 -0.533937 0.57544 -0.221455 -0.565748 0.671986" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.221455 -0.565748 0.671986 -0.344779 -0.575892 0.697467" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.221455 -0.565748 0.671986 -0.319151 -0.603071 0.705068" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.314176 0.0109368 -0.571442 0.467741" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0109368 -0.571442 0.467741 0.0651024 -0.569545 0.577081" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0651024 -0.569545 0.577081 0.134215 -0.581075 0.644953" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0651024 -0.569545 0.577081 0.0840077 -0.57756 0.652455" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0651024 -0.569545 0.577081 0.100881 -0.594898 0.642617" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0109368 -0.571442 0.467741 0.0806012 -0.648377 0.509773" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0806012 -0.648377 0.509773 0.132932 -0.71267 0.494083" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0806012 -0.648377 0.509773 0.141962 -0.699926 0.505204" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0806012 -0.648377 0.509773 0.156086 -0.682853 0.520424" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0109368 -0.571442 0.467741 -0.0719132 -0.598108 0.545338" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0719132 -0.598108 0.545338 -0.153343 -0.586776 0.578437" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0719132 -0.598108 0.545338 -0.0922563 -0.615828 0.610908" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0719132 -0.598108 0.545338 -0.103173 -0.643012 0.602695" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.314176 0.126595 -0.529736 0.525145" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.126595 -0.529736 0.525145 0.219288 -0.591755 0.622634" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.219288 -0.591755 0.622634 0.300331 -0.626027 0.661066" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.219288 -0.591755 0.622634 0.250482 -0.646172 0.714514" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.219288 -0.591755 0.622634 0.242505 -0.620596 0.723985" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.126595 -0.529736 0.525145 0.25488 -0.598926 0.607627" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.25488 -0.598926 0.607627 0.337284 -0.578561 0.709816" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.25488 -0.598926 0.607627 0.362509 -0.612015 0.627935" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.25488 -0.598926 0.607627 0.307257 -0.634733 0.702045" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.126595 -0.529736 0.525145 0.259411 -0.562749 0.603593" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.259411 -0.562749 0.603593 0.354642 -0.552714 0.63605" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.259411 -0.562749 0.603593 0.33433 -0.621921 0.641991" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="-0.0333192 -0.357634 0.591545 -0.0179084 -0.347422 0.592068" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0558413 0.0225703 0.001" pos="0.287433 -0.664193 0.619413" quat="0.624573 0.15193 -0.128912 -0.755121" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118492 0.0417688 0.001" pos="0.270233 -0.723691 0.726345" quat="0.605317 -0.342944 -0.0749827 -0.714394" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.123911 0.0410804 0.001" pos="0.214712 -0.679208 0.400798" quat="0.873 0.0679302 0.480214 -0.0514914" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.101171 0.0439881 0.001" pos="-0.0848492 -0.238938 0.53192" quat="0.443723 -0.0239725 0.492471 0.748337" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0921167 0.0352534 0.001" pos="-0.1797 -0.488266 0.609446" quat="0.555135 -0.252623 -0.53176 0.58757" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0990974 0.0317563 0.001" pos="0.345825 -0.594194 0.702444" quat="0.984568 -0.0291713 -0.107076 0.135316" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0476023 0.0158704 0.001" pos="0.350636 -0.517416 0.711235" quat="0.760002 0.17042 0.122997 0.615" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0573929 0.0253417 0.001" pos="-0.268817 -0.541663 0.825962" quat="0.517628 -0.0734441 0.205277 -0.827362" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0518962 0.0159543 0.001" pos="0.138768 -0.615951 0.650865" quat="0.941473 -0.151404 0.060086 -0.295119" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0736321 0.0328149 0.001" pos="-0.162902 -0.660375 0.602936" quat="0.407381 -0.321204 0.148076 -0.841987" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0400986 0.015 0.001" pos="-0.288521 -0.614402 0.660731" quat="0.515022 0.115732 0.166512 -0.832846" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0499104 0.0189365 0.001" pos="0.351068 -0.6086 0.610723" quat="0.887734 0.0598114 0.0667991 -0.45154" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0529972 0.0195171 0.001" pos="-0.11598 -0.701113 0.571457" quat="0.54599 0.313815 -0.0556683 -0.774801" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0752427 0.0315264 0.001" pos="-0.0600194 -0.307166 0.621493" quat="-0.00265823 0.28676 0.188159 0.939339" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.067235 0.0239167 0.001" pos="-0.173395 -0.354099 0.796711" quat="0.612434 -0.0117114 0.322402 0.721696" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0639762 0.0276057 0.001" pos="-0.0383581 -0.258887 0.548504" quat="0.194541 -0.234654 -0.308812 0.900959" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0580009 0.0237305 0.001" pos="0.322119 -0.582355 0.705318" quat="0.862782 0.0574719 -0.383833 0.324001" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105251 0.0383491 0.001" pos="-0.120795 -0.576019 0.695325" quat="0.541159 0.336096 -0.358958 0.682155" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115487 0.0456556 0.001" pos="-0.341057 -0.505066 0.766289" quat="0.15531 0.185006 0.199104 -0.949742" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104767 0.0395774 0.001" pos="0.418526 -0.483538 0.562038" quat="0.665398 -0.569162 0.0537699 0.480009" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116003 0.0351407 0.001" pos="-0.256371 -0.320838 0.830236" quat="0.620946 -0.0874571 -0.127072 0.768525" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121483 0.05 0.001" pos="-0.0355946 -0.605956 0.870049" quat="0.885109 -0.019307 -0.0991398 -0.454292" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0829914 0.0274604 0.001" pos="-0.0614504 -0.248936 0.579186" quat="0.220559 -0.0769987 -0.431118 0.871529" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.042257 0.015 0.001" pos="-0.343797 -0.624769 0.682616" quat="0.477704 0.244575 -0.238342 -0.809429" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0492444 0.0153302 0.001" pos="-0.0991541 -0.370142 0.636713" quat="0.143807 -0.237568 0.407923 -0.869759" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.107573 0.0422662 0.001" pos="0.143762 -0.690375 0.586901" quat="0.739379 0.423154 -0.111371 -0.511719" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0936359 0.0317731 0.001" pos="0.0854602 -0.227513 0.558979" quat="0.904491 0.138647 0.149522 0.374587" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.118907 0.0467243 0.001" pos="-0.0238702 -0.242837 0.47932" quat="0.607731 -0.320654 0.2662 0.676005" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0545623 0.020528 0.001" pos="0.29189 -0.645576 0.676009" quat="0.466747 -0.439205 -0.0394684 -0.766608" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0938724 0.0388626 0.001" pos="-0.0789916 -0.722916 0.611205" quat="0.715534 -0.208514 0.162014 -0.646749" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.072125 0.0221447 0.001" pos="-0.300624 -0.44871 0.782924" quat="-0.0820695 -0.184875 -0.448461 0.870614" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0421323 0.0184313 0.001" pos="0.308377 -0.585943 0.688661" quat="0.846955 0.203865 -0.296447 0.39144" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0467738 0.0184416 0.001" pos="-0.09156 -0.407598 0.792798" quat="0.850022 0.144715 -0.00771145 0.506419" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0805402 0.0242222 0.001" pos="-0.385054 -0.499941 0.670176" quat="0.425531 -0.188064 -0.0889279 0.880708" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.090466 0.0345496 0.001" pos="0.241799 -0.622288 0.510016" quat="0.951959 0.0112663 0.0553985 0.300962" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.114708 0.0424181 0.001" pos="0.423304 -0.576803 0.703244" quat="0.957186 -0.176442 -0.0462611 0.224772" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0447559 0.0186274 0.001" pos="0.0565608 -0.271748 0.610864" quat="0.940633 0.0671266 -0.123824 0.308823" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.114471 0.0400457 0.001" pos="0.406439 -0.705339 0.557162" quat="0.76414 0.361338 0.0982422 -0.525237" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0733282 0.0249725 0.001" pos="0.242645 -0.546598 0.772215" quat="0.508276 0.492389 0.134753 0.693578" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0576711 0.0202486 0.001" pos="-0.0404012 -0.281509 0.58193" quat="0.690287 -0.075668 0.120036 0.709486" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0971105 0.0348705 0.001" pos="0.110739 -0.792353 0.469344" quat="0.607528 0.236164 -0.0235506 -0.758012" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0600851 0.0197621 0.001" pos="-0.356914 -0.533955 0.743208" quat="0.332328 0.369556 -0.0610441 0.865598" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0783195 0.0333486 0.001" pos="-0.250292 -0.444441 0.809072" quat="0.0334247 -0.107724 -0.18478 -0.976286" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0863662 0.0368379 0.001" pos="-0.380764 -0.660821 0.664368" quat="0.529563 0.0337504 0.240536 -0.812752" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0634886 0.0256962 0.001" pos="-0.178723 -0.477838 0.876581" quat="0.851934 0.0651543 -0.519302 0.0169918" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.109243 0.0357014 0.001" pos="0.1095 -0.684307 0.700429" quat="0.315164 -0.583101 0.372499 -0.649546" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0949329 0.0320056 0.001" pos="0.428783 -0.582463 0.61096" quat="0.972744 0.104606 0.146303 0.146366" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0977536 0.0391754 0.001" pos="0.390784 -0.568316 0.684343" quat="0.903418 -0.337055 -0.119775 0.236397" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11256 0.039298 0.001" pos="-0.022287 -0.423498 0.888257" quat="0.887104 0.251052 -0.149427 0.357339" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0406262 0.0167112 0.001" pos="0.0471193 -0.264193 0.589774" quat="0.904596 0.124315 0.101897 0.394802" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0507861 0.0173245 0.001" pos="-0.370064 -0.592754 0.642381" quat="0.25942 0.413124 0.208221 -0.847746" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.088069 0.0307216 0.001" pos="-0.206317 -0.650149 0.525435" quat="0.406888 0.0436779 0.472665 -0.780463" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0689887 0.0293824 0.001" pos="0.406148 -0.58609 0.69485" quat="0.797509 -0.351808 -0.489598 -0.0224528" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0582115 0.0182808 0.001" pos="0.0532743 -0.598794 0.6981" quat="0.0347176 -0.416727 -0.0118153 -0.908292" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0872714 0.0369988 0.001" pos="0.428786 -0.611903 0.67859" quat="0.907616 0.351547 0.0857709 -0.212818" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.089164 0.0308682 0.001" pos="0.237167 -0.724613 0.722529" quat="0.683173 0.0874876 -0.0820224 -0.720343" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0731718 0.0299076 0.001" pos="-0.312075 -0.668379 0.657225" quat="0.420194 0.445154 -0.273598 -0.741903" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.040851 0.0182441 0.001" pos="-0.132914 -0.608478 0.547427" quat="-0.00851613 0.0793175 -0.321499 -0.943544" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0581058 0.0254603 0.001" pos="-0.101183 -0.553472 0.648011" quat="0.654773 0.101085 -0.280313 0.694607" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.117845 0.043019 0.001" pos="-0.265644 -0.360109 0.784183" quat="0.205057 -0.254048 -0.0839674 0.941467" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.105806 0.0379778 0.001" pos="0.127098 -0.256346 0.543063" quat="0.528804 -0.798335 -0.16713 0.234724" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.110726 0.0387596 0.001" pos="-0.184828 -0.590997 0.780124" quat="0.662324 0.0525374 -0.220262 -0.714179" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0562579 0.0191106 0.001" pos="-0.251794 -0.534256 0.795214" quat="0.457717 0.163716 -0.139979 -0.862611" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0920559 0.0413088 0.001" pos="-0.23804 -0.419986 0.773443" quat="0.178058 -0.0969952 0.524616 0.82684" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0878908 0.037215 0.001" pos="-0.0617376 -0.251339 0.52078" quat="0.349357 -0.184156 0.406653 0.823814" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109038 0.0373591 0.001" pos="0.288274 -0.734485 0.642272" quat="0.780227 0.292383 0.00786185 -0.552898" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100412 0.0368858 0.001" pos="0.245012 -0.725519 0.696605" quat="0.555384 -0.00237448 -0.207691 -0.805238" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0565145 0.0209066 0.001" pos="-0.222177 -0.454796 0.844805" quat="0.119792 -0.253562 0.265099 -0.922539" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0943098 0.0391161 0.001" pos="0.188672 -0.608933 0.649343" quat="0.974428 -0.171003 0.039244 -0.140383" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.106333 0.0447694 0.001" pos="0.310747 -0.692039 0.732872" quat="0.612996 -0.226585 -0.391911 -0.647534" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0497531 0.0204039 0.001" pos="0.291439 -0.59045 0.66791" quat="0.950114 -0.292564 -0.0755951 0.0772956" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100486 0.0388477 0.001" pos="-0.202959 -0.680346 0.559987" quat="0.207964 0.142307 0.202059 -0.946399" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0429988 0.0174477 0.001" pos="0.330934 -0.637772 0.615618" quat="0.869122 0.247291 0.353025 -0.242586" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0764117 0.0325741 0.001" pos="-0.0180904 -0.262288 0.5059" quat="0.550749 -0.132147 0.5203 0.63914" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104746 0.0465956 0.001" pos="0.120424 -0.768738 0.389017" quat="0.297395 0.599439 -0.0220411 -0.742794" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0551006 0.0184088 0.001" pos="-0.119252 -0.398691 0.896293" quat="0.616741 -0.646716 -0.398852 -0.205685" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.119521 0.05 0.001" pos="0.0904506 -0.26037 0.702457" quat="0.886268 0.167846 -0.376477 0.21124" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0447995 0.0172903 0.001" pos="0.172804 -0.717472 0.47462" quat="0.600793 0.528046 0.120737 -0.58791" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.111112 0.043835 0.001" pos="-0.356546 -0.600548 0.592954" quat="0.0508621 0.434887 -0.0124388 -0.898961" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.092099 0.0409549 0.001" pos="-0.275117 -0.541065 0.833164" quat="0.484548 0.0835632 -0.302856 -0.8164" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.106189 0.0349967 0.001" pos="0.432712 -0.600369 0.556546" quat="0.876312 0.232759 0.29398 -0.302451" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0595682 0.0250811 0.001" pos="0.362226 -0.509555 0.700849" quat="0.763871 -0.305885 -0.156039 0.546431" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0409902 0.0161975 0.001" pos="-0.115984 -0.448081 0.882007" quat="0.690974 0.115027 -0.181447 0.690217" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0866391 0.0381681 0.001" pos="-0.0382215 -0.446259 0.893619" quat="0.931644 -0.0571889 -0.252238 0.255234" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0995791 0.0416585 0.001" pos="0.303121 -0.573393 0.784654" quat="0.765435 0.382208 -0.163294 0.491285" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0956041 0.0314823 0.001" pos="-0.0157643 -0.232171 0.49567" quat="0.487174 -0.380515 0.181015 0.76492" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0943977 0.0315123 0.001" pos="0.161176 -0.660869 0.416337" quat="0.872047 -0.100162 0.471835 0.082905" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0522257 0.0182104 0.001" pos="0.184186 -0.596779 0.738143" quat="0.247393 0.212863 -0.398817 0.85699" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0670896 0.0236094 0.001" pos="0.254295 -0.68122 0.742022" quat="0.350665 -0.253318 -0.0968472 -0.896373" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0872469 0.0303089 0.001" pos="-0.26863 -0.370154 0.783882" quat="0.475528 -0.04736 0.160689 0.863602" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.117549 0.0386257 0.001" pos="-0.215896 -0.322464 0.847463" quat="0.686801 -0.201595 -0.352317 0.602941" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0774518 0.023537 0.001" pos="-0.0936491 -0.281044 0.598572" quat="0.27964 0.0566864 -0.143134 0.947682" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0636399 0.0221229 0.001" pos="0.399935 -0.523425 0.578947" quat="0.868214 -0.189021 0.354052 0.291759" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11196 0.0420083 0.001" pos="0.197912 -0.596968 0.564858" quat="0.985925 0.060172 0.13173 -0.0835359" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0961182 0.0366209 0.001" pos="0.00300079 -0.368514 0.718511" quat="0.840104 0.153443 -0.515063 -0.0734234" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.103599 0.0457212 0.001" pos="-0.0723742 -0.397834 0.904703" quat="0.870361 0.220542 -0.349374 0.267901" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0410039 0.015 0.001" pos="0.154559 -0.536168 0.624238" quat="0.849201 -0.323284 -0.102827 0.404686" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0572785 0.0232888 0.001" pos="-0.264545 -0.544993 0.834055" quat="0.544036 -0.144962 0.22489 -0.795258" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0593484 0.0255776 0.001" pos="0.270084 -0.69522 0.705654" quat="0.528549 -0.156666 0.0174993 -0.834137" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0410751 0.0164506 0.001" pos="-0.0882939 -0.387414 0.825514" quat="0.713924 -0.0968103 0.0480182 0.691834" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0915864 0.0388962 0.001" pos="0.173795 -0.63705 0.786051" quat="0.0427863 0.379016 -0.0154841 0.924271" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0706263 0.0276601 0.001" pos="0.300648 -0.558727 0.728342" quat="0.63148 0.393281 -0.0938259 0.661635" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0853415 0.0308536 0.001" pos="0.379515 -0.598442 0.605954" quat="0.931649 -0.163116 0.260935 0.193227" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.123019 0.05 0.001" pos="0.265573 -0.604283 0.541079" quat="0.939703 -0.155821 -0.127101 0.27663" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0510782 0.0184578 0.001" pos="-0.137036 -0.653205 0.583956" quat="0.314015 0.150423 -0.199169 -0.916024" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0917304 0.0278514 0.001" pos="0.339236 -0.57975 0.741662" quat="0.976768 -0.00902766 -0.0910396 0.193791" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.113947 0.0455577 0.001" pos="0.00687133 -0.206777 0.486272" quat="0.582774 -0.392753 0.172037 0.690306" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0756829 0.0326451 0.001" pos="0.0138536 -0.621494 0.687649" quat="0.257104 -0.225735 0.0102073 -0.939594" material="leaf"/>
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
    <body name="avocado" pos="0.00460107 -0.342026 0.509536" quat="0.999614 -0.019466 -0.0198019 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189015 0.0189015 0.0220191" pos="0 0 -0.00867306" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.012042 0.012042 0.0192865" pos="0 0 0.0114057" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286921 -0.00213651 -0.000957931 0.0468237" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00213651 -0.000957931 0.0468237 -0.00854604 -0.00383172 0.0649553" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00854604 -0.00383172 0.0649553 -0.0192286 -0.00862138 0.0830868" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0342179 -0.016994 0.491155" xyaxes="-0.999432 0.0336954 0 0.00180117 0.0534241 0.99857" fovy="69.4"/>
  </worldbody>
</mujoco>
