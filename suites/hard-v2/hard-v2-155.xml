<mujoco model="hard-v2-155">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.252695" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.252695 -0.114703 -0.57428 0.445973" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.114703 -0.57428 0.445973 -0.197246 -0.551592 0.579177" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.197246 -0.551592 0.579177 -0.212269 -0.518955 0.685261" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.197246 -0.551592 0.579177 -0.202893 -0.523679 0.696037" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.197246 -0.551592 0.579177 -0.234058 -0.491456 0.67293" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.114703 -0.57428 0.445973 -0.222078 -0.52352 0.532736" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.222078 -0.52352 0.532736 -0.313009 -0.50154 0.561181" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.222078 -0.52352 0.532736 -0.326854 -0.534724 0.584712" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.114703 -0.57428 0.445973 -0.255265 -0.628107 0.497089" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.255265 -0.628107 0.497089 -0.344066 -0.703505 0.531673" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.255265 -0.628107 0.497089 -0.344527 -0.702559 0.514209" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.255265 -0.628107 0.497089 -0.372767 -0.64963 0.481174" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.252695 -0.00793026 -0.60386 0.434637" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.00793026 -0.60386 0.434637 -0.10781 -0.715266 0.477593" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.10781 -0.715266 0.477593 -0.166302 -0.813606 0.4907" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.10781 -0.715266 0.477593 -0.192643 -0.767521 0.475616" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.10781 -0.715266 0.477593 -0.197257 -0.777989 0.45963" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.00793026 -0.60386 0.434637 -0.102551 -0.615016 0.55038" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.102551 -0.615016 0.55038 -0.193533 -0.604817 0.616268" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.102551 -0.615016 0.55038 -0.132331 -0.620333 0.661638" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.102551 -0.615016 0.55038 -0.180605 -0.597202 0.597294" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.00793026 -0.60386 0.434637 -0.00949961 -0.544409 0.585461" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.00949961 -0.544409 0.585461 0.0215725 -0.486215 0.677563" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.00949961 -0.544409 0.585461 -0.0699083 -0.518279 0.684774" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.252695 0.114207 -0.592405 0.426048" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.114207 -0.592405 0.426048 0.221497 -0.688258 0.501189" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.221497 -0.688258 0.501189 0.308519 -0.701728 0.587441" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.221497 -0.688258 0.501189 0.298938 -0.766929 0.524857" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.114207 -0.592405 0.426048 0.240138 -0.696838 0.488891" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.240138 -0.696838 0.488891 0.337878 -0.721426 0.525349" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.240138 -0.696838 0.488891 0.319327 -0.726918 0.564848" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.114207 -0.592405 0.426048 0.195309 -0.571009 0.574136" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.195309 -0.571009 0.574136 0.278329 -0.535433 0.635341" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.195309 -0.571009 0.574136 0.272982 -0.507973 0.639435" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.195309 -0.571009 0.574136 0.270739 -0.614384 0.662026" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.252695 0.087751 -0.410158 0.489156" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.087751 -0.410158 0.489156 0.0393871 -0.341454 0.680208" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0393871 -0.341454 0.680208 0.0344427 -0.339336 0.782372" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0393871 -0.341454 0.680208 0.0533331 -0.319696 0.745207" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.087751 -0.410158 0.489156 0.14326 -0.280096 0.59714" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.087751 -0.410158 0.489156 0.135869 -0.277883 0.58473" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.252695 -0.00891842 -0.459505 0.495264" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.00891842 -0.459505 0.495264 -0.104005 -0.353528 0.613221" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.104005 -0.353528 0.613221 -0.128359 -0.320877 0.728633" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="-0.104005 -0.353528 0.613221 -0.171874 -0.301659 0.658711" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="-0.00891842 -0.459505 0.495264 -0.0944617 -0.370113 0.631303" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="-0.0944617 -0.370113 0.631303 -0.187736 -0.324043 0.682323" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="-0.0944617 -0.370113 0.631303 -0.137629 -0.362539 0.756204" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.0393871 -0.341454 0.680208 0.056244 -0.388091 0.631104" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0417468 0.015 0.001" pos="-0.0768876 -0.300398 0.651573" quat="0.826719 0.329846 0.0762171 0.449365" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0960834 0.0303212 0.001" pos="-0.01581 -0.557845 0.742111" quat="0.309384 -0.52899 -0.00776571 -0.790184" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0409136 0.015 0.001" pos="-0.210676 -0.286139 0.648215" quat="0.32118 -0.437835 -0.171064 0.82212" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0542572 0.0192658 0.001" pos="-0.190158 -0.810282 0.498434" quat="0.496997 -0.254801 -0.0422578 -0.828423" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.104105 0.0334549 0.001" pos="0.297704 -0.805963 0.642788" quat="0.676139 0.047549 -0.394346 -0.620537" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0410946 0.0171137 0.001" pos="-0.239588 -0.743167 0.456919" quat="0.225509 -0.175197 -0.00552902 0.958343" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0730847 0.0257953 0.001" pos="-0.220273 -0.624724 0.659224" quat="0.0268054 0.009542 0.159879 -0.986727" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.080379 0.0264142 0.001" pos="0.126289 -0.340991 0.796185" quat="0.857077 0.493248 -0.132366 0.0678587" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0519201 0.0223663 0.001" pos="-0.336315 -0.523395 0.649984" quat="0.456757 0.469771 -0.42624 0.623705" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0500205 0.0187805 0.001" pos="-0.222644 -0.297315 0.619218" quat="0.0872704 -0.30406 0.135702 0.938891" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0827228 0.0343531 0.001" pos="-0.183631 -0.857 0.409966" quat="0.668883 0.304153 0.0827121 -0.673235" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0872627 0.0281467 0.001" pos="-0.0379639 -0.633334 0.685821" quat="0.697609 -0.662188 -0.141137 -0.23437" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.053229 0.0202836 0.001" pos="0.107772 -0.330087 0.615917" quat="0.210202 -0.619562 -0.22209 -0.722935" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0450046 0.0171016 0.001" pos="-0.207882 -0.339232 0.638715" quat="0.196302 0.0656768 -0.0149519 -0.978227" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.100227 0.0385923 0.001" pos="-0.289132 -0.597985 0.697416" quat="0.301474 -0.238086 0.106701 -0.917084" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0585705 0.0198703 0.001" pos="0.174867 -0.378286 0.522374" quat="0.982448 0.181461 -0.0429892 0.00440941" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0540453 0.0239493 0.001" pos="-0.163814 -0.56153 0.656554" quat="0.479429 0.105474 0.0264897 0.870817" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.119844 0.0421619 0.001" pos="-0.259821 -0.737066 0.369256" quat="0.0557445 -0.450592 -0.0796445 0.887421" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115095 0.0411929 0.001" pos="0.350454 -0.473589 0.547149" quat="0.892771 -0.232268 0.277291 0.268555" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106249 0.0364111 0.001" pos="0.203977 -0.475638 0.715383" quat="0.35045 0.458496 -0.11864 0.808016" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0930282 0.0364671 0.001" pos="0.244395 -0.45176 0.681498" quat="0.600228 0.221505 -0.160071 0.751691" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0687063 0.0252634 0.001" pos="-0.179351 -0.718375 0.403087" quat="0.0137894 -0.483491 -0.171027 0.858368" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0777226 0.0284119 0.001" pos="0.355609 -0.810834 0.542358" quat="0.747384 -0.192432 0.0406771 -0.634612" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0552918 0.0226724 0.001" pos="-0.204357 -0.428819 0.666176" quat="0.793634 -0.27573 -0.138891 0.52424" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.065491 0.0243191 0.001" pos="-0.147698 -0.233265 0.69359" quat="0.803451 0.0681441 -0.223211 0.547722" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.117279 0.0365482 0.001" pos="-0.214592 -0.652864 0.700314" quat="0.651138 -0.144686 -0.2114 -0.71442" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.112739 0.0381123 0.001" pos="-0.223483 -0.428868 0.708145" quat="0.288577 -0.297666 0.207081 -0.886135" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.101669 0.04091 0.001" pos="0.225901 -0.296556 0.656543" quat="0.938695 -0.0685298 -0.319936 -0.108613" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0932903 0.0370472 0.001" pos="-0.256577 -0.701469 0.448961" quat="0.14689 -0.22039 -0.433302 0.861453" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0616673 0.02119 0.001" pos="-0.178766 -0.658239 0.657228" quat="0.651821 -0.168921 -0.408966 -0.615908" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0870043 0.0351037 0.001" pos="-0.388938 -0.628474 0.492795" quat="0.163979 -0.0972755 0.00104143 0.981655" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101693 0.0456227 0.001" pos="0.342624 -0.59646 0.587676" quat="0.822042 -0.224403 -0.226455 0.471813" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0817783 0.03174 0.001" pos="0.184685 -0.64682 0.679616" quat="0.261332 -0.442613 0.151353 -0.844329" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0993297 0.0391837 0.001" pos="0.363226 -0.567282 0.629007" quat="0.913002 0.345126 -0.0799439 -0.202296" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0519054 0.0231606 0.001" pos="-0.244955 -0.734062 0.461563" quat="0.176078 -0.185102 -0.346593 0.902556" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104353 0.0422635 0.001" pos="0.0982211 -0.310535 0.689604" quat="0.217403 -0.557959 -0.264474 -0.755957" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.123971 0.05 0.001" pos="-0.409026 -0.424933 0.562205" quat="0.385406 -0.236255 -0.303958 0.838603" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0449624 0.0170493 0.001" pos="-0.385952 -0.688107 0.477405" quat="0.0177771 -0.325617 -0.19607 0.924778" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108437 0.0400526 0.001" pos="0.0811116 -0.22907 0.801623" quat="0.821961 -0.106378 -0.214633 0.516717" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0614301 0.0232657 0.001" pos="0.28679 -0.44246 0.602963" quat="0.614413 -0.464083 -0.0920581 0.631387" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.102567 0.0405504 0.001" pos="0.318812 -0.428791 0.567316" quat="0.8305 -0.123946 0.290534 0.4588" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.045588 0.015 0.001" pos="0.0776807 -0.503581 0.692436" quat="0.957353 0.215652 -0.154106 -0.114983" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.113479 0.0403218 0.001" pos="0.281281 -0.515126 0.728016" quat="0.529628 0.579656 0.0262028 0.618713" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0418633 0.016782 0.001" pos="-0.216772 -0.760146 0.491786" quat="0.13448 -0.19564 -0.426721 -0.872668" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0581085 0.0222104 0.001" pos="0.0888865 -0.23547 0.617064" quat="0.353069 0.0589537 -0.235043 0.903671" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0853982 0.0366236 0.001" pos="0.349143 -0.812919 0.557402" quat="0.764129 -0.00703627 -0.2169 -0.607463" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0422426 0.0187646 0.001" pos="-0.216541 -0.80333 0.513342" quat="0.489572 -0.227098 -0.31003 -0.782705" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0802828 0.0324683 0.001" pos="-0.215772 -0.308385 0.749893" quat="0.178814 -0.240758 -0.694859 0.653629" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.120901 0.0388792 0.001" pos="0.31495 -0.830953 0.629019" quat="0.723292 -0.0225698 -0.190797 -0.663277" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0973942 0.0331039 0.001" pos="-0.425247 -0.703867 0.455551" quat="-0.0695394 0.351895 -0.208944 -0.909767" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0966572 0.036939 0.001" pos="0.326639 -0.626468 0.644687" quat="0.87799 0.228964 -0.229351 -0.352288" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0627398 0.0270364 0.001" pos="-0.20198 -0.812098 0.41283" quat="0.387502 0.536201 0.00460963 -0.749873" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.097631 0.0355502 0.001" pos="0.0551077 -0.44566 0.813258" quat="0.609111 -0.469809 0.233607 -0.594719" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.112578 0.0381318 0.001" pos="-0.232262 -0.832038 0.388341" quat="0.251606 0.39123 0.252942 -0.848324" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0500888 0.0218405 0.001" pos="-0.0263563 -0.320856 0.787236" quat="0.172207 0.0236936 -0.422878 0.889358" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.06158 0.0251969 0.001" pos="0.131736 -0.311003 0.656849" quat="0.262686 -0.63959 -0.168359 -0.702549" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0924823 0.0410271 0.001" pos="-0.221235 -0.296058 0.7486" quat="0.326535 -0.0429313 -0.0387662 0.943413" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106964 0.0480875 0.001" pos="-0.133325 -0.456285 0.722813" quat="0.879526 -0.346806 -0.31722 0.0743772" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0674948 0.0219761 0.001" pos="0.109896 -0.362921 0.61098" quat="0.627027 -0.346194 -0.576577 -0.393123" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.124611 0.05 0.001" pos="-0.244752 -0.3592 0.629511" quat="0.632275 -0.248858 -0.0423565 0.732465" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114353 0.0380691 0.001" pos="0.386839 -0.567 0.634796" quat="0.954638 -0.214473 0.0550831 0.199082" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.112248 0.0340018 0.001" pos="-0.0926932 -0.630188 0.731047" quat="0.506661 -0.351426 0.0857446 -0.782587" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0690821 0.0269338 0.001" pos="0.180128 -0.331645 0.638041" quat="0.889226 0.00254653 -0.430358 -0.15512" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0574984 0.0207331 0.001" pos="0.308487 -0.677014 0.492392" quat="0.955605 -0.146893 0.213191 0.14068" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0491725 0.0201624 0.001" pos="0.148011 -0.248677 0.54403" quat="0.741305 -0.227532 0.20636 0.59675" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.079481 0.0267325 0.001" pos="0.0938705 -0.2406 0.720323" quat="0.846805 0.104585 0.143198 0.501476" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0723607 0.0237765 0.001" pos="-0.332724 -0.608081 0.621862" quat="0.589314 -0.24 -0.101113 -0.764778" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.105746 0.0381244 0.001" pos="0.372467 -0.673395 0.428319" quat="0.921724 0.0421163 0.358207 0.142615" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0879883 0.0387692 0.001" pos="-0.158186 -0.267625 0.754945" quat="0.395692 0.640221 -0.139614 0.64347" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.089885 0.0368801 0.001" pos="-0.239864 -0.749421 0.542361" quat="0.0107018 -0.333687 0.0128725 -0.942535" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0496085 0.0160315 0.001" pos="-0.187008 -0.267355 0.659191" quat="0.612419 -0.236593 -0.0646471 0.751523" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0928396 0.0279313 0.001" pos="0.299793 -0.644009 0.613556" quat="0.735762 0.149835 -0.401373 0.524503" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.108106 0.0427859 0.001" pos="0.396852 -0.62011 0.5625" quat="0.903791 0.211264 0.184658 0.323157" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0531926 0.0160407 0.001" pos="0.266674 -0.671838 0.573174" quat="0.556154 0.432592 -0.254113 0.662558" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0881488 0.028778 0.001" pos="-0.234585 -0.839123 0.56368" quat="0.123664 -0.392069 0.0280985 -0.911153" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.106106 0.0319572 0.001" pos="-0.402145 -0.747885 0.435113" quat="0.117912 0.496296 -0.168818 -0.843378" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0645183 0.0219871 0.001" pos="-0.405933 -0.68321 0.471021" quat="0.188301 -0.232481 0.29829 0.906377" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.111337 0.0344023 0.001" pos="-0.352801 -0.667145 0.370523" quat="0.482161 0.357763 0.516818 -0.610267" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0866865 0.0288301 0.001" pos="-0.387306 -0.705105 0.427839" quat="0.0651065 0.469893 -0.0193895 -0.880106" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0786438 0.0298304 0.001" pos="-0.0836216 -0.552589 0.703941" quat="0.662283 0.56655 0.0712102 0.48511" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0731721 0.0255688 0.001" pos="-0.00036783 -0.415307 0.635917" quat="0.61119 -0.208858 -0.0749327 0.759744" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.106471 0.0389413 0.001" pos="0.243918 -0.253587 0.544056" quat="0.897671 0.365416 0.227562 0.0942025" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0957915 0.0336234 0.001" pos="-0.12859 -0.600064 0.707464" quat="0.904656 -0.0919813 -0.214421 -0.356596" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0528804 0.0189799 0.001" pos="0.172459 -0.334594 0.614899" quat="0.852347 0.319566 -0.413968 -0.00365864" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0633299 0.0284717 0.001" pos="0.322898 -0.560063 0.664246" quat="0.924653 -0.150085 -0.124566 0.327068" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0683955 0.0274914 0.001" pos="0.372847 -0.738263 0.531201" quat="0.982051 0.119677 -0.0324968 0.142115" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103155 0.0455351 0.001" pos="-0.332597 -0.389641 0.555444" quat="0.611794 -0.0110036 0.00362853 0.790932" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0801886 0.0261679 0.001" pos="-0.236815 -0.374946 0.628058" quat="0.0559345 0.27729 -0.511729 -0.811243" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0854771 0.0332221 0.001" pos="-0.182174 -0.515377 0.582783" quat="0.570701 -0.0697365 -0.0940759 0.812765" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0518112 0.0175427 0.001" pos="-0.386495 -0.701127 0.463443" quat="0.018674 0.414076 0.0384685 -0.909238" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.11799 0.05 0.001" pos="-0.159864 -0.848493 0.592963" quat="0.656064 -0.0458297 -0.584119 -0.475694" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.120166 0.05 0.001" pos="-0.340441 -0.803776 0.448451" quat="0.436686 0.531817 -0.185038 -0.701596" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0911741 0.0278647 0.001" pos="0.236361 -0.456143 0.724555" quat="0.365087 0.44074 -0.118359 0.81145" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0970809 0.0302996 0.001" pos="-0.379742 -0.627312 0.550179" quat="0.425786 0.287701 -0.201607 -0.83384" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0594522 0.0223923 0.001" pos="-0.259324 -0.56924 0.693899" quat="0.245877 -0.226468 0.135803 -0.932638" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120912 0.0375798 0.001" pos="0.273156 -0.802305 0.668081" quat="0.388282 -0.423536 -0.0908628 -0.813387" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.101458 0.03093 0.001" pos="0.315269 -0.526696 0.720797" quat="0.731618 0.412199 -0.0633313 0.539275" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.102522 0.0459735 0.001" pos="0.0404138 -0.233716 0.551775" quat="0.397746 0.00103277 0.0336887 0.916876" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0426439 0.0163888 0.001" pos="0.228118 -0.480019 0.646298" quat="0.528981 0.169723 -0.165397 0.814872" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0863913 0.0266099 0.001" pos="-0.15139 -0.467416 0.652309" quat="0.197895 -0.242941 -0.297943 0.901691" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.113662 0.0416054 0.001" pos="0.35528 -0.627206 0.615843" quat="0.728145 0.594496 -0.204507 -0.27305" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0742566 0.0275431 0.001" pos="-0.0480754 -0.436357 0.695289" quat="0.197544 0.28435 0.494421 0.797289" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0747471 0.0271768 0.001" pos="0.0893878 -0.394108 0.769828" quat="0.76609 -0.367156 -0.0542921 -0.524742" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0558115 0.0203347 0.001" pos="-0.208032 -0.745679 0.417139" quat="0.157926 -0.451757 0.180327 0.859335" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0912294 0.0301852 0.001" pos="0.0781255 -0.245915 0.514515" quat="0.556018 -0.00972327 0.280521 0.782341" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0940017 0.0368619 0.001" pos="-0.216177 -0.300249 0.722008" quat="0.31033 -0.00112585 0.097527 0.945612" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0725646 0.0240786 0.001" pos="0.34073 -0.794565 0.520479" quat="0.785669 -0.309206 0.365846 -0.391501" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122454 0.044925 0.001" pos="-0.34862 -0.761041 0.467784" quat="0.557382 -0.0469652 0.221509 -0.798782" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0611832 0.0200422 0.001" pos="0.162293 -0.224165 0.537612" quat="0.786451 -0.234342 0.238462 0.51934" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0855766 0.0371136 0.001" pos="-0.245184 -0.749758 0.381341" quat="0.421043 -0.201559 0.667662 0.579935" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.116501 0.049706 0.001" pos="0.222023 -0.474284 0.720471" quat="0.493278 0.38464 -0.233049 0.744591" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0418785 0.0178084 0.001" pos="0.270748 -0.483262 0.656693" quat="0.653235 -0.0815019 -0.369177 0.656011" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0603316 0.0251507 0.001" pos="-0.348701 -0.664517 0.418368" quat="0.288563 0.531247 0.138628 -0.784405" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0678771 0.0213926 0.001" pos="-0.0956725 -0.440105 0.67509" quat="0.554962 -0.191263 -0.167699 0.792031" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0714608 0.0223236 0.001" pos="-0.11392 -0.238363 0.718358" quat="0.688588 -0.309873 -0.27354 0.59582" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0584134 0.0234619 0.001" pos="-0.211751 -0.266732 0.64323" quat="0.519058 -0.258874 0.110436 0.807073" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0584196 0.0239054 0.001" pos="0.301414 -0.655961 0.644409" quat="0.610262 0.281415 -0.330028 0.662923" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.100782 0.0336992 0.001" pos="0.338883 -0.555506 0.544683" quat="0.890801 0.348059 0.263296 -0.126504" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0400812 0.0158253 0.001" pos="0.111401 -0.235666 0.590437" quat="0.419921 0.185657 0.476421 0.749814" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0667932 0.0261675 0.001" pos="-0.0390526 -0.316054 0.735818" quat="0.152101 0.0963056 0.00577903 0.983645" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0544001 0.0194 0.001" pos="0.175897 -0.236969 0.545485" quat="0.886087 -0.0568761 0.296524 0.351695" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0901061 0.0329227 0.001" pos="0.304647 -0.521266 0.662712" quat="0.868458 -0.217593 -0.278955 0.347301" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.117512 0.05 0.001" pos="0.131926 -0.421655 0.801744" quat="0.929632 -0.00016544 -0.158866 -0.332484" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0699974 0.027175 0.001" pos="0.173072 -0.221974 0.544721" quat="0.790108 -0.244395 0.207417 0.522473" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0661925 0.0208156 0.001" pos="0.308344 -0.595243 0.593575" quat="0.949516 0.0878844 0.0694721 -0.293033" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.118857 0.0429985 0.001" pos="-0.238223 -0.279563 0.667511" quat="0.188925 -0.10871 -0.367966 0.903931" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0619368 0.0210094 0.001" pos="0.30969 -0.81524 0.465953" quat="0.734703 0.173441 0.397977 -0.52129" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.055528 0.0180571 0.001" pos="0.205184 -0.285624 0.573535" quat="0.991567 -0.0754445 0.0645521 0.0832855" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0925134 0.0327883 0.001" pos="-0.304924 -0.509435 0.677237" quat="0.0830694 0.103044 0.253144 0.958332" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0794514 0.033383 0.001" pos="-0.229478 -0.52995 0.580264" quat="0.474065 -0.129014 0.0612143 0.868833" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0550706 0.018885 0.001" pos="-0.187405 -0.456021 0.694491" quat="0.780496 -0.0184034 -0.0272634 0.624294" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0714086 -0.341715 0.3" quat="0.950663 0 0 -0.310226" material="board"/>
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
    <body name="avocado" pos="0.0385914 -0.381715 0.548109" quat="0.998877 -0.0302741 0.036437 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183597 0.0183597 0.0245032" pos="0 0 -0.00582278" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138325 0.0138325 0.0226686" pos="0 0 0.00765736" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.028326 0.00128649 -0.00126917 0.0467244" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00128649 -0.00126917 0.0467244 0.00514597 -0.00507669 0.0651229" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00514597 -0.00507669 0.0651229 0.0115784 -0.0114226 0.0835214" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0023074 -0.0664739 0.518731" xyaxes="-0.985788 -0.167997 0 -0.0143807 0.0843843 0.99633" fovy="69.4"/>
  </worldbody>
</mujoco>
