<mujoco model="hard-v2-229">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.255855" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.255855 0.118768 -0.541897 0.405537" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.118768 -0.541897 0.405537 0.236333 -0.574029 0.461681" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.236333 -0.574029 0.461681 0.335385 -0.601469 0.47477" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.236333 -0.574029 0.461681 0.301529 -0.600748 0.529136" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.118768 -0.541897 0.405537 0.193484 -0.610377 0.475792" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.193484 -0.610377 0.475792 0.218391 -0.649788 0.542163" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.193484 -0.610377 0.475792 0.228458 -0.619508 0.557121" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.255855 -0.0188761 -0.434023 0.409312" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0188761 -0.434023 0.409312 0.0326989 -0.380802 0.517353" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="0.0326989 -0.380802 0.517353 0.0940363 -0.347993 0.590049" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.0326989 -0.380802 0.517353 0.0645977 -0.305389 0.562954" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0188761 -0.434023 0.409312 -0.010265 -0.333952 0.45546" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.010265 -0.333952 0.45546 0.00653461 -0.303992 0.462876" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.010265 -0.333952 0.45546 -0.02109 -0.30296 0.489847" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.255855 -0.137832 -0.586584 0.491629" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="-0.137832 -0.586584 0.491629 -0.203608 -0.631907 0.69792" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.203608 -0.631907 0.69792 -0.21391 -0.62774 0.844963" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.203608 -0.631907 0.69792 -0.317841 -0.662773 0.829434" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.203608 -0.631907 0.69792 -0.241354 -0.728675 0.819179" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.137832 -0.586584 0.491629 -0.313442 -0.648035 0.565484" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="-0.313442 -0.648035 0.565484 -0.429824 -0.607732 0.659781" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.313442 -0.648035 0.565484 -0.406849 -0.737363 0.602202" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.255855 0.0186491 -0.638146 0.500701" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0186491 -0.638146 0.500701 -0.0573016 -0.73627 0.635099" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="-0.0573016 -0.73627 0.635099 -0.101693 -0.754468 0.746166" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.0573016 -0.73627 0.635099 -0.0823909 -0.764135 0.764495" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0186491 -0.638146 0.500701 -0.0050647 -0.647507 0.667702" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0050647 -0.647507 0.667702 -0.0809345 -0.657765 0.776867" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0050647 -0.647507 0.667702 -0.0690692 -0.674292 0.7586" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0050647 -0.647507 0.667702 0.0292478 -0.687442 0.769609" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="0.01 -0.5 0.255855 0.0543023 -0.383774 0.705111" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113359 0.0352189 0.001" pos="-0.260778 -0.760908 0.715043" quat="0.491222 0.347501 -0.418434 -0.680336" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107237 0.0440721 0.001" pos="0.320817 -0.715931 0.504098" quat="0.772645 0.102325 0.011353 -0.626434" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0859355 0.0320678 0.001" pos="-0.252771 -0.743122 0.761189" quat="0.666112 -0.15396 0.0621493 -0.727137" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118683 0.0417967 0.001" pos="0.350992 -0.714907 0.422862" quat="0.700312 0.378621 -0.0624314 -0.601924" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118138 0.0479624 0.001" pos="-0.089353 -0.64777 0.887295" quat="0.913522 -0.364938 -0.122683 -0.131324" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108775 0.0358825 0.001" pos="-0.215775 -0.789975 0.719674" quat="0.130143 0.111801 -0.194292 -0.965823" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0590024 0.023337 0.001" pos="-0.277128 -0.663057 0.855419" quat="0.261831 -0.0497138 -0.19083 -0.944752" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0498145 0.0182262 0.001" pos="0.108425 -0.342641 0.574716" quat="0.965541 0.0805375 -0.245568 -0.0306733" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0906397 0.035214 0.001" pos="0.138079 -0.325653 0.630203" quat="0.643684 0.669305 -0.300904 0.217161" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.105369 0.033997 0.001" pos="-0.186796 -0.683368 0.707578" quat="0.27755 -0.0208462 -0.116274 0.953421" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0459739 0.0160257 0.001" pos="0.0764833 -0.65289 0.786721" quat="0.885463 0.3214 -0.0374022 0.333555" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0833552 0.0322312 0.001" pos="-0.448583 -0.601555 0.556352" quat="0.103115 -0.324341 -0.108216 0.934055" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.101836 0.0440733 0.001" pos="-0.522442 -0.670029 0.628742" quat="0.289584 0.0979918 0.110175 -0.945727" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0620665 0.0230773 0.001" pos="-0.138221 -0.810972 0.712272" quat="0.443423 0.00513182 0.111176 -0.889376" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.110248 0.0441014 0.001" pos="-0.493231 -0.567535 0.566367" quat="0.313443 -0.207929 0.347511 0.858927" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0572776 0.0222813 0.001" pos="0.260859 -0.696265 0.510283" quat="0.862732 0.260949 0.0687796 -0.427631" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0593817 0.0221319 0.001" pos="-0.380283 -0.774862 0.550424" quat="0.714477 0.00909305 0.387289 -0.582621" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0741389 0.0317849 0.001" pos="0.11167 -0.717911 0.754647" quat="0.908247 0.370695 0.0133745 -0.193635" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108503 0.0423294 0.001" pos="-0.248543 -0.742146 0.876023" quat="0.591927 0.0970137 -0.331765 -0.728109" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0429892 0.015 0.001" pos="-0.28321 -0.685005 0.787844" quat="0.0606685 0.12211 0.0622902 0.9887" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0554097 0.0191983 0.001" pos="0.0639059 -0.298283 0.537968" quat="0.653957 -0.349836 -0.246637 0.623799" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.106008 0.0382001 0.001" pos="-0.246536 -0.610919 0.848168" quat="0.561063 0.265896 -0.438617 0.649709" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116207 0.05 0.001" pos="0.310054 -0.518714 0.631181" quat="0.605292 0.407565 -0.202762 0.652993" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0991781 0.0406546 0.001" pos="0.114482 -0.237545 0.569556" quat="0.481496 -0.598076 -0.417376 0.48607" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0661583 0.0237373 0.001" pos="-0.332067 -0.595312 0.872251" quat="0.345235 0.541448 0.324879 0.694335" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0595753 0.022542 0.001" pos="-0.140347 -0.811013 0.722819" quat="0.38074 0.233477 -0.362352 -0.818063" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0420323 0.016198 0.001" pos="-0.34061 -0.6257 0.790388" quat="0.237281 -0.183788 -0.283241 0.910876" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.064473 0.0206265 0.001" pos="-0.446694 -0.680018 0.607179" quat="0.12041 0.161016 0.303476 0.931385" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.088366 0.0283986 0.001" pos="-0.337256 -0.753578 0.797875" quat="0.0976092 0.131732 -0.439597 -0.883105" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.121628 0.0420886 0.001" pos="0.107218 -0.650893 0.593915" quat="0.119604 -0.342971 0.0684118 -0.929185" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.114536 0.0463811 0.001" pos="-0.157249 -0.646629 0.670081" quat="0.0582887 -0.152681 0.0412765 0.985691" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.060729 0.0216672 0.001" pos="-0.413788 -0.598549 0.732799" quat="0.684345 0.364975 -0.514778 0.365334" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0798241 0.0301186 0.001" pos="-0.0625206 -0.740457 0.819466" quat="0.692938 -0.341953 -0.0109648 -0.634653" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0552927 0.0246796 0.001" pos="-0.403105 -0.797102 0.565347" quat="0.654562 0.313333 0.0730145 -0.684135" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0743265 0.0266924 0.001" pos="0.0446285 -0.268886 0.390104" quat="0.844138 -0.025677 0.475023 0.247233" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0639635 0.0193916 0.001" pos="-0.120565 -0.695333 0.735563" quat="0.436936 -0.0431405 -0.431711 0.787941" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0947589 0.0402244 0.001" pos="-0.405091 -0.533667 0.736914" quat="0.743002 0.24621 -0.290538 0.550378" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.119056 0.05 0.001" pos="0.0660112 -0.224212 0.575326" quat="0.524709 0.433665 0.437099 0.587843" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0820636 0.0319237 0.001" pos="-0.468245 -0.755514 0.529247" quat="0.100839 0.416609 -0.00576258 -0.903457" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101994 0.0420076 0.001" pos="0.00871137 -0.213955 0.521452" quat="0.516875 -0.0576239 0.225525 0.823807" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0654407 0.0233016 0.001" pos="-0.167248 -0.56543 0.852974" quat="0.792237 0.395801 0.0635107 0.460075" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100092 0.0445709 0.001" pos="-0.00991375 -0.766957 0.754676" quat="0.782689 -0.139802 -0.0978333 -0.598567" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.100971 0.0351302 0.001" pos="-0.130429 -0.754813 0.708948" quat="0.363764 0.250848 -0.175182 -0.879808" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.116912 0.05 0.001" pos="-0.20102 -0.642734 0.894448" quat="0.772653 -0.0704406 -0.599027 0.198019" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.108633 0.0473199 0.001" pos="-0.285244 -0.831434 0.766273" quat="0.544646 0.160799 0.154143 -0.808544" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110356 0.0488616 0.001" pos="-0.195763 -0.663547 0.903557" quat="0.796708 0.115428 -0.516305 0.292167" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0725013 0.0286748 0.001" pos="-0.0330346 -0.647081 0.833551" quat="0.787643 0.292453 -0.413452 0.350924" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11392 0.0364108 0.001" pos="0.17403 -0.727618 0.588229" quat="0.504222 -0.250282 0.0414584 -0.82547" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0463786 0.0190632 0.001" pos="0.292859 -0.659436 0.540265" quat="0.665447 0.0616675 -0.22866 -0.707879" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0742708 0.029951 0.001" pos="-0.387234 -0.822489 0.583818" quat="0.774543 -0.0997126 0.208727 -0.588705" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0877908 0.0311623 0.001" pos="-0.481342 -0.695901 0.643158" quat="0.208885 0.180201 -0.275012 0.921012" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109592 0.0384313 0.001" pos="0.341666 -0.713572 0.485836" quat="0.793276 0.0369423 -0.101455 -0.599212" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.124156 0.0471516 0.001" pos="-0.195628 -0.759929 0.884411" quat="0.722123 -0.210302 -0.00435975 -0.659008" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.117516 0.0411114 0.001" pos="-0.367309 -0.512567 0.699909" quat="0.49039 0.588945 0.18473 0.615254" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0999138 0.0344641 0.001" pos="-0.0467398 -0.765972 0.680833" quat="0.46382 0.417836 -0.468675 -0.625002" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.107786 0.0340508 0.001" pos="-0.185088 -0.669374 0.718704" quat="0.00761877 -0.165822 -0.075602 0.983224" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0440972 0.0164202 0.001" pos="-0.220969 -0.571136 0.835267" quat="0.650073 -0.0693414 -0.233391 0.71981" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.103399 0.0328136 0.001" pos="-0.186226 -0.750822 0.648246" quat="0.0449856 0.0709286 0.0620237 -0.994534" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.101232 0.0361463 0.001" pos="-0.282219 -0.787242 0.729793" quat="0.248413 0.456357 -0.467419 -0.715226" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0955849 0.0386402 0.001" pos="0.242304 -0.515839 0.583117" quat="0.7465 0.165472 -0.0844852 0.63892" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112706 0.0388729 0.001" pos="-0.199952 -0.8013 0.7202" quat="0.765926 -0.0741675 0.268655 -0.57938" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0886691 0.0270737 0.001" pos="-0.160509 -0.633674 0.720837" quat="0.175897 -0.0766208 0.525894 0.828628" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0908863 0.0363118 0.001" pos="-0.36825 -0.828277 0.589239" quat="0.78631 0.0947005 -0.0231327 -0.610093" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0420121 0.015 0.001" pos="-0.0462014 -0.657112 0.819841" quat="0.859758 0.195652 -0.459452 0.106957" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0752334 0.0263898 0.001" pos="0.119094 -0.679116 0.76895" quat="0.997917 0.0448949 0.00572782 0.0459751" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0912748 0.0409003 0.001" pos="0.410748 -0.528272 0.458735" quat="0.845385 -0.374018 -0.0760926 0.373692" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0886282 0.0275504 0.001" pos="-0.216201 -0.727756 0.861402" quat="0.67817 0.158358 -0.34693 -0.628209" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0675049 0.0269652 0.001" pos="-0.135873 -0.614936 0.860387" quat="0.949413 -0.25925 -0.173477 0.0362049" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0882311 0.0391347 0.001" pos="-0.251724 -0.536564 0.813683" quat="0.507169 0.206112 0.150721 0.823153" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0665733 0.0290609 0.001" pos="-0.095325 -0.604978 0.78996" quat="0.568378 0.0627131 -0.283417 0.769862" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0861192 0.0339427 0.001" pos="0.366981 -0.525361 0.545198" quat="0.888444 0.185215 -0.00184137 0.419951" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0916734 0.0389776 0.001" pos="0.0148864 -0.278973 0.553566" quat="0.718462 0.269381 -0.451324 0.455579" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.117724 0.0467005 0.001" pos="-0.00725701 -0.81549 0.816691" quat="0.897205 -0.225353 -0.218011 -0.310983" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0519309 0.0222178 0.001" pos="0.0537423 -0.635919 0.804611" quat="0.743098 0.361649 -0.0806835 0.557231" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.110575 0.0337944 0.001" pos="0.178912 -0.586898 0.639812" quat="0.418338 0.422367 -0.214423 0.774998" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10706 0.0445964 0.001" pos="-0.378174 -0.8091 0.683828" quat="0.68867 -0.298342 -0.251759 -0.611018" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.080209 0.0280332 0.001" pos="0.140809 -0.298096 0.529038" quat="0.885247 -0.205683 0.165405 0.38298" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.105482 0.0393765 0.001" pos="-0.109598 -0.634703 0.711177" quat="0.585336 -0.0420486 -0.329992 0.739405" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0497987 0.0150068 0.001" pos="0.31692 -0.631216 0.424209" quat="0.809256 -0.117902 0.477964 -0.320555" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0935792 0.0414724 0.001" pos="0.188168 -0.355031 0.541351" quat="0.959519 0.203254 0.186339 -0.0573536" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0810961 0.0332623 0.001" pos="-0.0668066 -0.684725 0.769656" quat="0.0786202 -0.293787 0.0630584 -0.950543" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0823217 0.0348902 0.001" pos="0.264019 -0.674779 0.572006" quat="0.432459 -0.402158 0.131872 -0.796152" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.078957 0.0325804 0.001" pos="-0.141424 -0.696852 0.793063" quat="0.391736 0.179984 0.0263017 0.901918" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.076903 0.0323945 0.001" pos="-0.147422 -0.700766 0.73588" quat="0.129105 0.268726 -0.506827 -0.808854" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.115119 0.0366166 0.001" pos="-0.118058 -0.750149 0.801507" quat="0.938152 -0.167184 -0.101696 -0.285621" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109536 0.0492349 0.001" pos="-0.387423 -0.841596 0.543507" quat="0.708717 -0.223294 0.468677 -0.477704" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0950556 0.0306518 0.001" pos="0.163286 -0.688394 0.612973" quat="0.417277 -0.1726 -0.254345 -0.855218" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0817441 0.0348698 0.001" pos="-0.0542299 -0.668132 0.802454" quat="0.197432 0.284629 -0.435868 0.830678" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0931542 0.0323569 0.001" pos="-0.41637 -0.679595 0.501036" quat="-0.012517 0.370902 -0.131582 -0.919218" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0586591 0.0250157 0.001" pos="-0.0964283 -0.680083 0.727434" quat="0.634204 -0.0786355 -0.384461 0.666176" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0404119 0.015 0.001" pos="0.224646 -0.700191 0.522351" quat="0.727878 0.194391 0.0293393 -0.656921" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.066032 0.0257005 0.001" pos="0.363082 -0.540335 0.447531" quat="0.913866 -0.11589 0.110925 0.372981" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110873 0.0336893 0.001" pos="-0.354035 -0.760953 0.784291" quat="0.192028 0.0220074 0.365633 -0.910469" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.108631 0.0421057 0.001" pos="-0.319922 -0.543245 0.812961" quat="0.502591 0.217766 0.0554543 0.834809" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115301 0.0479353 0.001" pos="0.00178428 -0.662212 0.734016" quat="0.842228 -0.20748 -0.434271 0.242925" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.11427 0.0464287 0.001" pos="-0.529023 -0.68893 0.643135" quat="0.323587 0.107708 -0.111718 -0.933386" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0970934 0.0364636 0.001" pos="0.389576 -0.641 0.472634" quat="0.944833 -0.00515865 0.267779 -0.188567" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100748 0.0406227 0.001" pos="-0.526011 -0.621101 0.598346" quat="0.172491 0.212667 0.438309 -0.856099" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120687 0.0401317 0.001" pos="0.370043 -0.710014 0.538897" quat="0.799961 0.137524 -0.377206 -0.445943" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0597121 0.0266464 0.001" pos="-0.0528392 -0.800058 0.776791" quat="0.796482 -0.425697 -0.0661909 -0.424284" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0765843 -0.315413 0.3" quat="0.932809 0 0 -0.360371" material="board"/>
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
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0334157 -0.355413 0.588502" quat="0.990272 0.119527 0.0712332 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0198984 0.0198984 0.020181" pos="0 0 -0.00396136" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157053 0.0157053 0.0189329" pos="0 0 0.00520945" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221423 0.000415599 4.5625e-05 0.0553462" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000415599 4.5625e-05 0.0553462 0.0016624 0.0001825 0.0885501" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0016624 0.0001825 0.0885501 0.00374039 0.000410625 0.121754" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0716077 -3.16183e-05 0.541116" xyaxes="-0.99872 0.0505761 0 0.00541456 0.106921 0.994253" fovy="69.4"/>
  </worldbody>
</mujoco>
