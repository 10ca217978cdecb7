<mujoco model="hard-v1-042">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.294342" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.294342 0.00950673 -0.615964 0.546207" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.00950673 -0.615964 0.546207 0.0120709 -0.6374 0.715138" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0120709 -0.6374 0.715138 0.0491627 -0.649678 0.819319" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0120709 -0.6374 0.715138 -0.0037198 -0.695928 0.828426" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0120709 -0.6374 0.715138 -0.0154205 -0.69597 0.829925" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.00950673 -0.615964 0.546207 0.0689679 -0.6445 0.705624" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0689679 -0.6445 0.705624 0.133781 -0.635932 0.806996" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0689679 -0.6445 0.705624 0.0950147 -0.624972 0.805928" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.00950673 -0.615964 0.546207 0.111712 -0.677923 0.720581" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.111712 -0.677923 0.720581 0.128922 -0.755915 0.827246" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.111712 -0.677923 0.720581 0.215421 -0.72701 0.787795" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.294342 0.0842731 -0.527741 0.521452" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0842731 -0.527741 0.521452 0.148757 -0.589236 0.670966" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.148757 -0.589236 0.670966 0.190773 -0.663771 0.751244" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.148757 -0.589236 0.670966 0.141531 -0.623908 0.80135" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.148757 -0.589236 0.670966 0.1466 -0.648503 0.786502" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0842731 -0.527741 0.521452 0.168559 -0.583258 0.67021" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.168559 -0.583258 0.67021 0.264286 -0.634034 0.727056" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.168559 -0.583258 0.67021 0.190225 -0.573221 0.799197" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.168559 -0.583258 0.67021 0.243583 -0.627598 0.741433" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.294342 -0.000941505 -0.413402 0.4794" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.000941505 -0.413402 0.4794 0.0348481 -0.39679 0.621269" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0348481 -0.39679 0.621269 0.0406995 -0.401677 0.729253" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0348481 -0.39679 0.621269 0.0665349 -0.347176 0.701168" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.000941505 -0.413402 0.4794 0.0463897 -0.314207 0.576574" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0463897 -0.314207 0.576574 0.036455 -0.268475 0.645987" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0463897 -0.314207 0.576574 0.0348085 -0.261343 0.607022" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0463897 -0.314207 0.576574 0.0622487 -0.282748 0.675066" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.294342 -0.0650913 -0.512437 0.486839" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0650913 -0.512437 0.486839 -0.0853864 -0.440403 0.6309" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0853864 -0.440403 0.6309 -0.132902 -0.341317 0.699959" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0853864 -0.440403 0.6309 -0.124198 -0.356212 0.699517" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0650913 -0.512437 0.486839 -0.125832 -0.561074 0.624333" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.125832 -0.561074 0.624333 -0.187355 -0.63572 0.689469" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.125832 -0.561074 0.624333 -0.189228 -0.53496 0.703349" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0650913 -0.512437 0.486839 -0.172269 -0.495569 0.550641" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.172269 -0.495569 0.550641 -0.252677 -0.527437 0.588626" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.172269 -0.495569 0.550641 -0.262845 -0.504027 0.564394" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.172269 -0.495569 0.550641 -0.228818 -0.505262 0.60765" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0423611 -0.385027 0.640213 0.026003 -0.340703 0.619177" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0639339 0.0222609 0.001" pos="0.120811 -0.56634 0.751275" quat="0.861963 -0.0632561 -0.00866115 0.502934" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0701997 0.0292769 0.001" pos="-0.276992 -0.517588 0.541472" quat="0.0919226 0.257829 -0.0324991 -0.961259" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.100181 0.0418461 0.001" pos="0.0099199 -0.246877 0.702405" quat="0.500014 0.0649719 0.100713 0.857684" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0934217 0.0355644 0.001" pos="0.0841745 -0.4985 0.739154" quat="0.838048 0.0216936 -0.119019 -0.532014" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0781003 0.0347405 0.001" pos="0.211603 -0.682378 0.787727" quat="0.893148 -0.354097 0.187757 -0.204081" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.103634 0.0351521 0.001" pos="0.257451 -0.6204 0.779499" quat="0.979646 0.124856 -0.154242 -0.03024" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.054845 0.0238076 0.001" pos="0.186115 -0.645412 0.737585" quat="0.516578 -0.393528 -0.128203 -0.749565" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109997 0.0423848 0.001" pos="-0.14814 -0.424076 0.707788" quat="0.719516 0.250585 0.0548138 0.645367" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0412001 0.015 0.001" pos="-0.272147 -0.471027 0.595604" quat="0.41005 0.223138 -0.297827 0.832686" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0980209 0.0426845 0.001" pos="0.149942 -0.640741 0.775956" quat="0.994872 0.086348 0.0493538 0.0183629" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0495657 0.0218717 0.001" pos="-0.0848387 -0.356003 0.729253" quat="0.81113 0.298265 -0.385217 0.323595" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0822963 0.0256875 0.001" pos="0.102813 -0.556168 0.838375" quat="0.0313153 0.223191 0.260928 0.938681" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0572843 0.0205757 0.001" pos="-0.00465343 -0.627769 0.845146" quat="0.671333 0.0946245 -0.452955 0.578956" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.110013 0.0422455 0.001" pos="-0.225613 -0.720012 0.608884" quat="0.572627 -0.034703 0.565702 -0.592347" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0856675 0.0378334 0.001" pos="0.244905 -0.640098 0.761011" quat="0.936306 0.0878716 0.00927664 0.339886" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.106334 0.0448846 0.001" pos="0.052356 -0.69829 0.887313" quat="0.356429 0.280308 -0.462939 0.761626" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0526162 0.0192017 0.001" pos="0.0380096 -0.467793 0.740295" quat="0.477729 -0.502825 0.413366 -0.589974" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0443724 0.015 0.001" pos="0.308953 -0.596674 0.738642" quat="0.934675 0.050378 -0.0859899 0.341249" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0907207 0.0377865 0.001" pos="-0.225369 -0.338276 0.676581" quat="0.0807282 -0.113238 -0.0876846 0.986393" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.11586 0.0480183 0.001" pos="0.256339 -0.712897 0.77633" quat="0.928949 -0.235277 0.0552273 -0.280443" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.102304 0.03086 0.001" pos="0.142592 -0.521853 0.832853" quat="0.717387 0.15137 -0.01016 0.679956" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.054732 0.023913 0.001" pos="0.125478 -0.274426 0.649741" quat="0.926099 0.356479 0.031714 0.119404" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112988 0.0373348 0.001" pos="0.326955 -0.708188 0.643661" quat="0.855183 -0.116131 0.419232 -0.281817" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111789 0.0336972 0.001" pos="0.0743542 -0.681861 0.90121" quat="0.43725 0.336354 -0.367818 0.748591" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0724336 0.0261343 0.001" pos="0.153688 -0.65863 0.830256" quat="-0.117842 0.523485 0.238384 0.809475" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0644811 0.0231765 0.001" pos="0.0847529 -0.207483 0.665611" quat="0.788436 0.146437 0.169959 0.572747" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123476 0.0403076 0.001" pos="0.149739 -0.254076 0.645273" quat="0.76314 0.475826 0.376007 0.223216" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0670433 0.0255558 0.001" pos="0.0544106 -0.201248 0.556402" quat="0.783931 -0.0298921 0.360809 0.504356" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0946317 0.0303271 0.001" pos="0.0762685 -0.284279 0.689134" quat="0.744505 0.31263 -0.507908 0.300007" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112455 0.0382559 0.001" pos="-0.106283 -0.681439 0.759747" quat="0.81231 -0.304111 -0.268066 -0.419296" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.113284 0.0417674 0.001" pos="0.267295 -0.623135 0.788353" quat="0.930975 0.317065 -0.167212 0.0692557" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0607853 0.0219487 0.001" pos="-0.296143 -0.560553 0.602336" quat="0.520796 -0.0953405 -0.338231 -0.777998" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0861736 0.0261498 0.001" pos="0.231871 -0.600568 0.840466" quat="0.940285 0.249644 -0.161627 0.165584" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.106023 0.0355437 0.001" pos="0.268617 -0.481423 0.807836" quat="0.890955 -0.173403 -0.11842 0.402624" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.042702 0.0181247 0.001" pos="0.131949 -0.610964 0.728937" quat="0.298873 -0.210323 -0.0692186 -0.92825" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0480852 0.0171089 0.001" pos="0.0800868 -0.224397 0.66375" quat="0.790915 -0.148843 -0.0475703 0.591638" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.072694 0.02274 0.001" pos="0.0277868 -0.485587 0.721585" quat="0.65721 0.0485351 -0.20879 -0.722583" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116445 0.0479334 0.001" pos="-0.130831 -0.436716 0.757868" quat="0.826365 -0.0441165 -0.331424 0.453136" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0959276 0.0358727 0.001" pos="0.0796336 -0.737965 0.868088" quat="0.959751 0.0812997 -0.197782 -0.182072" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.085427 0.0324762 0.001" pos="0.196935 -0.474528 0.812059" quat="0.727607 0.0801895 -0.0329243 0.680495" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0603361 0.0266582 0.001" pos="0.291999 -0.674565 0.673536" quat="0.834973 0.204139 0.282191 -0.426047" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0823483 0.0336146 0.001" pos="-0.018996 -0.774197 0.777274" quat="0.620015 -0.132013 0.343425 -0.692974" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.123817 0.05 0.001" pos="0.355008 -0.556773 0.715626" quat="0.963592 0.100346 0.0840513 0.233145" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106162 0.040506 0.001" pos="0.105376 -0.736719 0.861811" quat="0.962082 -0.156854 -0.111706 -0.193177" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.044312 0.0194264 0.001" pos="-0.23039 -0.449384 0.551922" quat="0.456598 -0.0587111 -0.0702987 0.884946" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124473 0.0382198 0.001" pos="0.102178 -0.758789 0.725268" quat="0.433777 0.194854 -0.342039 -0.81048" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.124202 0.0443856 0.001" pos="0.00634354 -0.649218 0.822822" quat="0.112103 -0.0430567 -0.328109 -0.936976" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0481759 0.015688 0.001" pos="0.146617 -0.703658 0.744958" quat="0.409833 -0.164595 0.258836 -0.85904" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0507982 0.0209888 0.001" pos="0.171078 -0.728283 0.86954" quat="0.90529 -0.0280877 -0.361864 0.220717" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0845969 0.0331539 0.001" pos="-0.149322 -0.46246 0.758764" quat="0.804029 0.232119 -0.198749 0.510056" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.07859 0.029346 0.001" pos="0.236318 -0.718494 0.694887" quat="0.859186 0.175289 0.204757 -0.434912" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0807113 0.0242574 0.001" pos="-0.0193224 -0.304213 0.716396" quat="0.0621293 -0.275072 0.152948 -0.947144" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0795328 0.0260533 0.001" pos="-0.20626 -0.573734 0.667543" quat="0.750732 -0.218726 -0.26866 -0.562478" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0431375 0.0154772 0.001" pos="0.284123 -0.589175 0.744293" quat="0.894928 -0.121705 -0.303253 0.303857" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0675678 0.0236805 0.001" pos="-0.236795 -0.583372 0.710642" quat="0.19829 0.253974 0.0476029 0.945469" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0756954 0.0322139 0.001" pos="0.154079 -0.573512 0.827523" quat="0.644148 0.35186 -0.205438 0.64735" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.072469 0.0217937 0.001" pos="0.228463 -0.67572 0.800937" quat="0.983525 0.0252601 -0.0879021 -0.155931" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0943513 0.0284517 0.001" pos="-0.22648 -0.535193 0.676585" quat="0.491793 -0.448972 -0.431761 -0.608397" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0501605 0.0224275 0.001" pos="0.0744825 -0.298873 0.661181" quat="0.776516 -0.112081 0.130501 0.60616" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.100291 0.0407245 0.001" pos="-0.0312156 -0.307685 0.672088" quat="0.907842 0.0366584 -0.00347478 0.417692" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.103483 0.033409 0.001" pos="0.118533 -0.317026 0.753758" quat="0.886146 0.210027 -0.0381517 0.411314" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121361 0.05 0.001" pos="-0.224593 -0.2844 0.620396" quat="0.242225 -0.307259 -0.0267348 0.919893" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0895438 0.0329202 0.001" pos="0.213585 -0.764635 0.763376" quat="0.915534 0.325975 -0.0177442 -0.234993" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.100811 0.0374686 0.001" pos="0.118142 -0.749173 0.744523" quat="0.571953 -0.220554 0.441842 -0.654982" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.11614 0.05 0.001" pos="0.332767 -0.6918 0.634218" quat="0.862292 0.197975 0.317172 -0.341555" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0539998 0.0194146 0.001" pos="-0.251591 -0.511188 0.49872" quat="0.410199 0.287999 0.600341 -0.623204" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0967705 0.0377477 0.001" pos="-0.272692 -0.530586 0.698344" quat="-0.284954 -0.572641 0.362769 -0.677704" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.08756 0.0320722 0.001" pos="-0.255362 -0.443233 0.489302" quat="0.327894 -0.338075 0.0635949 0.879856" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.072735 0.0325526 0.001" pos="0.0715386 -0.73532 0.830206" quat="0.860881 -0.42195 0.0446838 -0.280795" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0773939 0.0254662 0.001" pos="-0.142595 -0.677231 0.616242" quat="0.736316 0.0817673 0.188551 -0.644671" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0629428 0.0259666 0.001" pos="-0.0571211 -0.33087 0.704408" quat="0.925583 -0.0769924 -0.18963 0.318447" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0877303 0.0318416 0.001" pos="0.243778 -0.728875 0.739348" quat="0.672699 0.00335425 -0.138771 -0.726779" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0912057 0.0393091 0.001" pos="-0.220166 -0.376745 0.728557" quat="0.0736023 -0.203523 0.0328861 -0.975746" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0819845 0.025064 0.001" pos="0.0582753 -0.604256 0.757075" quat="0.0343954 0.192876 0.116807 0.973639" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.103475 0.0383149 0.001" pos="0.179278 -0.824192 0.748932" quat="0.725273 0.0704584 -0.00438293 -0.684832" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106695 0.0422044 0.001" pos="-0.117224 -0.726657 0.709576" quat="0.86557 0.0772825 -0.177007 -0.462043" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0556922 0.0179789 0.001" pos="-0.114259 -0.639972 0.68956" quat="0.87742 0.0242626 -0.308369 -0.36668" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108557 0.0478979 0.001" pos="-0.191367 -0.721229 0.608059" quat="0.637667 -0.142866 0.541047 -0.529376" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0773286 0.024192 0.001" pos="0.208164 -0.683546 0.794479" quat="0.866039 0.32524 -0.186315 -0.33088" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.114352 0.0387596 0.001" pos="-0.231156 -0.519389 0.695587" quat="-0.164148 -0.624689 0.245471 -0.722885" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.081849 0.0253382 0.001" pos="0.155324 -0.27333 0.664764" quat="0.996671 -0.0159272 -0.029383 0.074366" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124265 0.0494512 0.001" pos="0.102563 -0.150374 0.617344" quat="0.760217 0.397299 0.327779 0.395961" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0516821 0.0212767 0.001" pos="0.00692068 -0.24969 0.678566" quat="0.304521 0.081867 -0.124891 0.940727" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0431361 0.015 0.001" pos="0.163312 -0.663067 0.80248" quat="0.140465 0.494054 -0.223286 0.828446" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.103821 0.0384315 0.001" pos="-0.00812486 -0.262782 0.717807" quat="0.289372 -0.485387 -0.413237 -0.714072" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0810385 0.0303897 0.001" pos="0.198223 -0.757396 0.688701" quat="0.819662 0.271934 0.212601 -0.457173" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0915882 0.0397622 0.001" pos="-0.280425 -0.420463 0.585207" quat="0.4205 -0.0720186 -0.0858229 0.900349" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0676049 0.0262378 0.001" pos="0.0352111 -0.64805 0.879752" quat="0.844793 0.12554 -0.365492 0.370109" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0502174 0.0217896 0.001" pos="0.239208 -0.672258 0.781208" quat="0.931082 0.0140471 -0.0689566 0.357958" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0666664 0.0275549 0.001" pos="0.0829243 -0.576776 0.833181" quat="0.179061 0.330333 0.428005 0.821967" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.110353 0.0470268 0.001" pos="0.0419148 -0.705735 0.764356" quat="0.282485 0.0321264 -0.101314 -0.953365" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.10752 0.0477249 0.001" pos="-0.0241531 -0.733695 0.866941" quat="0.4531 -0.0458718 -0.388775 -0.800906" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0402796 0.0152043 0.001" pos="0.224039 -0.633898 0.790664" quat="-0.0311309 -0.591567 0.165481 -0.788476" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116269 0.0491885 0.001" pos="-0.313436 -0.631874 0.653131" quat="0.0130324 -0.139976 -0.0124902 0.98999" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.119214 0.0448874 0.001" pos="0.196658 -0.753522 0.822242" quat="0.803028 -0.298975 0.116257 -0.502239" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0452906 0.016862 0.001" pos="-0.0398721 -0.739413 0.811145" quat="0.437329 -0.0548348 0.334998 -0.832774" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.119898 0.0406362 0.001" pos="0.0336363 -0.835302 0.789816" quat="0.393665 -0.0892158 0.295071 -0.866026" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0414554 0.015 0.001" pos="0.080318 -0.571911 0.806423" quat="0.581199 0.219991 0.173315 0.764051" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0438017 0.0164257 0.001" pos="0.247794 -0.688361 0.818057" quat="0.872982 0.114777 -0.241105 0.408162" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0658416 0.0207419 0.001" pos="-0.0371674 -0.617704 0.82171" quat="0.309327 0.386702 0.101786 0.862796" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.110044 -0.294148 0.3" quat="0.977201 0 0 -0.212315" material="board"/>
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
    <body name="avocado" pos="-4.4019e-05 -0.334148 0.529533" quat="0.99605 0.0537965 0.0706418 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212276 0.0212276 0.0294046" pos="0 0 -0.00717255" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158818 0.0158818 0.0271447" pos="0 0 0.0094324" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0345771 0.00145799 0.000365411 0.0539177" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00145799 0.000365411 0.0539177 0.00583196 0.00146164 0.0732583" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00583196 0.00146164 0.0732583 0.0131219 0.0032887 0.092599" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0530197 0.0303739 0.54914" xyaxes="-0.98957 0.144052 0 -0.00765676 -0.0525983 0.998586" fovy="69.4"/>
  </worldbody>
</mujoco>
