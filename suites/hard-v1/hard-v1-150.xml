<mujoco model="hard-v1-150">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.344342" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.344342 0.0184004 -0.455894 0.506569" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0184004 -0.455894 0.506569 -0.0364775 -0.401538 0.604039" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0364775 -0.401538 0.604039 -0.0413598 -0.330817 0.648343" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0364775 -0.401538 0.604039 -0.0434364 -0.339507 0.651887" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0184004 -0.455894 0.506569 0.0828083 -0.432179 0.612149" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0828083 -0.432179 0.612149 0.152108 -0.418173 0.657133" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0828083 -0.432179 0.612149 0.131659 -0.380417 0.644832" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0184004 -0.455894 0.506569 0.0619761 -0.350876 0.567417" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0619761 -0.350876 0.567417 0.0904989 -0.305557 0.629595" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0619761 -0.350876 0.567417 0.0622383 -0.298002 0.625889" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.012" fromto="0.01 -0.5 0.344342 -0.11859 -0.589976 0.604299" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.11859 -0.589976 0.604299 -0.267908 -0.530833 0.758691" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.267908 -0.530833 0.758691 -0.408002 -0.51097 0.822692" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.267908 -0.530833 0.758691 -0.39257 -0.537955 0.859828" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.11859 -0.589976 0.604299 -0.210013 -0.522527 0.758281" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.210013 -0.522527 0.758281 -0.27916 -0.541116 0.853765" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.210013 -0.522527 0.758281 -0.285857 -0.549655 0.882776" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.344342 0.119729 -0.61538 0.535501" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.119729 -0.61538 0.535501 0.196192 -0.5815 0.712735" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.196192 -0.5815 0.712735 0.200992 -0.530728 0.855024" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.196192 -0.5815 0.712735 0.203668 -0.56027 0.860278" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.196192 -0.5815 0.712735 0.243309 -0.619526 0.848852" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.119729 -0.61538 0.535501 0.24579 -0.624973 0.620673" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.24579 -0.624973 0.620673 0.327998 -0.594105 0.701933" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.24579 -0.624973 0.620673 0.299643 -0.673409 0.67988" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.003" fromto="-0.0413598 -0.330817 0.648343 0.0212698 -0.309254 0.635046" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.122215 0.05 0.001" pos="0.35926 -0.555057 0.83922" quat="0.953669 0.202137 -0.000264664 0.222836" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.104228 0.0456414 0.001" pos="-0.0187015 -0.250909 0.567552" quat="0.764859 -0.0824113 0.346962 0.536485" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0658806 0.0236883 0.001" pos="-0.340193 -0.490169 0.889891" quat="0.403494 0.0358709 -0.0277639 0.913857" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0587693 0.0250266 0.001" pos="-0.325942 -0.498144 0.850745" quat="0.309742 0.0878119 0.295339 0.899513" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.101104 0.0307165 0.001" pos="0.0662745 -0.315185 0.692929" quat="0.535774 0.147233 -0.284701 0.781162" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0576913 0.0225227 0.001" pos="-0.437488 -0.482657 0.84539" quat="0.408651 -0.155041 -0.0962624 0.89426" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0516283 0.0162244 0.001" pos="-0.417005 -0.559104 0.802518" quat="0.301634 0.138354 0.504867 -0.796859" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104491 0.0429524 0.001" pos="0.146228 -0.295486 0.565539" quat="0.672478 -0.359435 0.13483 0.632772" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0605289 0.0269111 0.001" pos="0.209214 -0.448738 0.619554" quat="0.829344 0.449198 0.123946 -0.308297" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0982416 0.0381222 0.001" pos="0.208518 -0.434164 0.799039" quat="0.684149 -0.267784 -0.178346 0.654542" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0943315 0.0306089 0.001" pos="-0.401715 -0.43766 0.876895" quat="0.599087 -0.0234652 -0.293143 0.744722" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0771201 0.0326609 0.001" pos="0.192199 -0.692183 0.858231" quat="0.492266 -0.0666244 -0.129138 -0.85823" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0715084 0.0296424 0.001" pos="-0.284588 -0.472974 0.913435" quat="0.675068 0.0389505 -0.346803 0.649996" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0713645 0.0311104 0.001" pos="0.271648 -0.547179 0.886557" quat="0.765614 0.279111 -0.0756281 0.574641" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0547228 0.0220409 0.001" pos="0.268134 -0.535225 0.855819" quat="0.961704 -0.245905 -0.119116 -0.0216276" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101708 0.0370282 0.001" pos="-0.363695 -0.485134 0.831076" quat="0.208027 -0.146629 -0.368393 0.894154" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.119162 0.0456923 0.001" pos="-0.3925 -0.475625 0.827164" quat="0.268058 -0.0306904 0.238254 0.932973" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.113545 0.0424853 0.001" pos="0.162995 -0.227706 0.598352" quat="0.90857 0.257967 0.165422 0.283883" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.11882 0.0372096 0.001" pos="0.216395 -0.333559 0.582574" quat="0.881797 -0.0972231 0.237855 0.395483" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.101561 0.040204 0.001" pos="0.196117 -0.346954 0.55804" quat="0.806577 -0.397921 0.262107 0.349847" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103231 0.0373901 0.001" pos="0.0969682 -0.217743 0.552928" quat="0.802451 -0.0582549 0.219711 0.551729" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108145 0.0430691 0.001" pos="0.100381 -0.431142 0.749202" quat="-0.0160964 -0.695271 0.0360538 -0.717662" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0919089 0.0314297 0.001" pos="-0.143775 -0.302638 0.650369" quat="0.175278 -0.00229051 0.0276505 0.984128" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.124314 0.0426075 0.001" pos="0.308755 -0.462047 0.714765" quat="0.681599 0.109247 -0.017728 0.723307" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.104415 0.0389233 0.001" pos="-0.250578 -0.655682 0.924891" quat="0.735942 0.325735 -0.423615 -0.415736" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.100094 0.0391982 0.001" pos="0.106983 -0.615376 0.866438" quat="0.274511 -0.11163 -0.291542 -0.909498" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0628908 0.0261777 0.001" pos="0.178727 -0.631872 0.862122" quat="0.439113 -0.395792 0.237381 -0.770829" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0907327 0.0396848 0.001" pos="-0.416649 -0.443931 0.899635" quat="0.655197 0.0346939 -0.547808 0.519056" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0946467 0.0346097 0.001" pos="-0.310788 -0.624162 0.852356" quat="0.695076 -0.0678413 -0.339061 -0.630321" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0807264 0.0288773 0.001" pos="-0.319251 -0.46615 0.915569" quat="0.536402 0.194543 -0.0215764 0.820951" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0660901 0.0198312 0.001" pos="-0.112016 -0.350929 0.681574" quat="-0.00210058 0.259572 0.0715236 0.963069" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.061409 0.0200424 0.001" pos="-0.0828843 -0.349917 0.716492" quat="0.299136 -0.390361 -0.412921 -0.766572" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0883361 0.0269208 0.001" pos="-0.460446 -0.489398 0.804844" quat="0.131939 -0.313976 -0.376057 0.861738" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0526755 0.0170652 0.001" pos="-0.246591 -0.59398 0.909033" quat="0.842398 -0.187811 -0.21664 -0.456246" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0983449 0.0441464 0.001" pos="0.139879 -0.355883 0.748143" quat="0.566793 0.379015 -0.277259 0.676921" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.118138 0.0452704 0.001" pos="0.0769956 -0.583312 0.866014" quat="0.0973589 -0.147891 -0.186778 -0.966314" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0975944 0.0346212 0.001" pos="0.335815 -0.557864 0.866684" quat="0.863848 0.405659 0.0468557 0.294978" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.117299 0.05 0.001" pos="-0.0541939 -0.297888 0.687561" quat="0.023174 0.243818 -0.0740265 0.966714" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.116859 0.05 0.001" pos="-0.414351 -0.625095 0.847783" quat="0.51773 -0.0706577 -0.251621 -0.814647" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.108855 0.0395844 0.001" pos="0.0550429 -0.376319 0.692661" quat="0.925539 -0.132055 -0.354555 0.0151402" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0440672 0.015 0.001" pos="0.380516 -0.599431 0.67543" quat="0.954605 -0.182466 0.235439 -0.00222572" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.054651 0.016777 0.001" pos="-0.405887 -0.475524 0.883654" quat="0.596282 0.159078 -0.111058 0.778978" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0892697 0.0352439 0.001" pos="0.196372 -0.393818 0.572526" quat="0.86482 -0.40664 0.243145 0.166165" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.103647 0.0315365 0.001" pos="0.272013 -0.609376 0.793593" quat="0.30509 -0.51384 -0.366244 -0.71327" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0433788 0.017965 0.001" pos="0.307127 -0.547002 0.721918" quat="0.582359 0.211138 -0.11861 0.776022" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0523848 0.0220113 0.001" pos="-0.401363 -0.600924 0.875406" quat="0.633315 0.0254827 -0.254204 -0.730508" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0456969 0.0195346 0.001" pos="0.136905 -0.339577 0.620422" quat="0.793402 -0.579849 0.00132341 -0.185166" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0809223 0.028438 0.001" pos="0.154615 -0.628338 0.870445" quat="0.111982 -0.287345 -0.0490594 -0.949993" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0880116 0.0342777 0.001" pos="-0.325676 -0.555185 0.921101" quat="0.723519 -0.274827 -0.536089 -0.337045" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0794611 0.0327795 0.001" pos="-0.248215 -0.502346 0.955357" quat="0.79754 0.251342 -0.348178 0.423708" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0922104 0.0369497 0.001" pos="0.268881 -0.603043 0.882303" quat="0.795007 -0.434228 -0.0812859 -0.415696" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0436317 0.019477 0.001" pos="0.0177851 -0.267155 0.608986" quat="0.318471 -0.140507 -0.13498 0.927693" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.110551 0.0436634 0.001" pos="-0.127543 -0.261162 0.601378" quat="0.254742 -0.316475 -0.287796 0.867251" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0539661 0.0192341 0.001" pos="0.310528 -0.605096 0.847676" quat="0.989885 0.0968603 0.01307 0.102837" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108707 0.0411129 0.001" pos="0.360319 -0.581306 0.708436" quat="0.86793 -0.303982 -0.333135 0.20812" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0527972 0.0164444 0.001" pos="-0.0368721 -0.285825 0.612034" quat="0.725005 0.146012 0.485455 0.466243" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0972515 0.0341964 0.001" pos="-0.078906 -0.253485 0.589097" quat="0.584745 -0.00906983 0.468026 0.662528" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.053652 0.0192349 0.001" pos="-0.425963 -0.540811 0.881853" quat="0.381711 -0.472742 -0.167192 -0.77644" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0599594 0.0227303 0.001" pos="0.136203 -0.551263 0.88664" quat="0.00366601 -0.260432 0.514439 -0.817015" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.1027 0.0425878 0.001" pos="0.386641 -0.635605 0.620264" quat="0.902591 0.403159 0.150938 0.00325689" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0728897 0.0245091 0.001" pos="-0.407512 -0.527034 0.732011" quat="0.100732 0.374088 0.134954 -0.911975" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0463951 0.0167887 0.001" pos="-0.343435 -0.559424 0.863836" quat="0.0219128 0.174956 -0.339014 -0.92411" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109723 0.0449043 0.001" pos="0.150565 -0.308578 0.617592" quat="0.808593 0.044637 0.0979227 0.578443" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.053175 0.0227765 0.001" pos="-0.305591 -0.534763 0.788385" quat="-0.0217798 0.144433 -0.216326 -0.965333" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0966799 0.0327356 0.001" pos="0.134881 -0.644316 0.86298" quat="0.42062 -0.156312 -0.13804 -0.882944" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0716633 0.0236389 0.001" pos="0.288195 -0.664574 0.72525" quat="0.624388 -0.375577 -0.242709 -0.640449" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0729026 0.0235448 0.001" pos="-0.255799 -0.626642 0.903647" quat="0.790054 0.12537 -0.297509 -0.521139" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0559486 0.0230258 0.001" pos="-0.28663 -0.479017 0.883985" quat="0.648277 0.0842493 -0.279729 0.703129" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0564358 0.0219425 0.001" pos="0.170332 -0.466319 0.851223" quat="0.50229 0.181946 0.334222 0.776464" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0794646 0.0266034 0.001" pos="0.28021 -0.610314 0.86272" quat="0.95406 -0.0371955 -0.137277 -0.263707" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0711879 0.0308182 0.001" pos="0.184566 -0.487081 0.697463" quat="0.769784 -0.309402 -0.081967 -0.552254" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0785998 0.0286631 0.001" pos="0.291761 -0.555305 0.816" quat="0.99344 0.00643978 -0.0868735 0.0740865" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0816623 0.0258557 0.001" pos="0.197422 -0.396123 0.58428" quat="0.890095 -0.37315 0.234671 0.115839" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0639694 0.0217019 0.001" pos="-0.353377 -0.590696 0.790912" quat="0.476834 -0.10023 0.0225382 -0.872969" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0730944 0.024981 0.001" pos="0.251234 -0.458546 0.849919" quat="0.834454 -0.298071 -0.124738 0.446408" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0745628 0.0239592 0.001" pos="-0.430313 -0.54612 0.90199" quat="0.421606 -0.444626 -0.264736 -0.744628" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0458009 0.0157594 0.001" pos="0.0769194 -0.280602 0.564394" quat="0.683184 -0.289019 -0.0155357 0.670438" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0996889 0.0427068 0.001" pos="0.05714 -0.34811 0.728156" quat="0.426653 -0.426268 -0.327128 -0.727495" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0651036 0.0234807 0.001" pos="0.103868 -0.31725 0.614835" quat="0.596141 -0.20337 -0.0294874 0.776136" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0854254 0.0316239 0.001" pos="0.257582 -0.748673 0.638553" quat="0.601413 0.235533 -0.179849 -0.741944" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0684665 0.0292293 0.001" pos="0.365221 -0.688035 0.63383" quat="0.802974 0.525626 0.148981 -0.238232" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122564 0.0471946 0.001" pos="0.243126 -0.794876 0.704235" quat="0.542572 -0.0925498 -0.0378482 -0.834037" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0649594 0.0235091 0.001" pos="0.284847 -0.678333 0.819764" quat="0.851296 0.264147 -0.0442066 -0.451183" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0580083 0.0246026 0.001" pos="-0.315341 -0.5219 0.785823" quat="0.0449854 -0.174776 -0.165564 0.969545" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0493886 0.0185857 0.001" pos="-0.435168 -0.560938 0.852877" quat="0.498752 -0.200726 -0.135 -0.832304" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.049049 0.0152203 0.001" pos="0.355642 -0.645962 0.677476" quat="0.770874 0.605941 0.114967 0.159287" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0422248 0.015 0.001" pos="-0.0849349 -0.335474 0.678149" quat="-0.112244 0.317449 0.435775 0.834702" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0687101 0.0284305 0.001" pos="0.158975 -0.318513 0.586952" quat="0.994242 -0.0539263 0.0723404 0.0578005" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101981 0.0428736 0.001" pos="-0.480296 -0.56157 0.789648" quat="0.172244 0.258282 0.219642 -0.924868" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0531274 0.0187918 0.001" pos="0.194123 -0.593202 0.882936" quat="0.0821492 0.400887 0.244523 0.879062" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.119905 0.0365372 0.001" pos="0.309246 -0.467343 0.744112" quat="0.624981 -0.199741 -0.444938 0.609534" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109353 0.0331579 0.001" pos="0.171307 -0.681074 0.836794" quat="0.612689 -0.097172 -0.207443 -0.756397" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116365 0.05 0.001" pos="-0.439445 -0.44678 0.787376" quat="0.328966 -0.230996 -0.185896 0.896585" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117354 0.0379336 0.001" pos="0.0129386 -0.365966 0.715964" quat="0.422865 -0.36789 -0.371892 -0.739959" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0656347 0.0231917 0.001" pos="0.240727 -0.49025 0.859964" quat="0.70772 0.480863 0.247413 0.454632" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0840506 0.0277887 0.001" pos="0.199896 -0.474067 0.783419" quat="0.708917 0.0210906 -0.0456405 0.703498" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.122853 0.0485946 0.001" pos="0.325255 -0.46264 0.687992" quat="0.58077 0.456883 0.411488 0.533518" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.112804 0.0347147 0.001" pos="0.320643 -0.49046 0.866036" quat="0.929457 -0.323699 -0.112188 0.136901" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.119111 0.05 0.001" pos="0.204339 -0.250343 0.585128" quat="0.852415 -0.444767 0.0538286 0.269582" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0843227 0.0356767 0.001" pos="0.112364 -0.529947 0.870591" quat="0.188646 0.0919722 -0.192779 0.958535" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0750476 0.0280052 0.001" pos="0.151064 -0.633472 0.845009" quat="0.407537 -0.236897 0.0279249 -0.881484" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0697689 0.024476 0.001" pos="0.382447 -0.582752 0.642439" quat="0.899626 -0.327687 0.214936 0.192603" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0713537 0.0266856 0.001" pos="0.127098 -0.35555 0.688293" quat="0.795037 -0.2923 -0.275848 -0.454297" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0921891 0.0310447 0.001" pos="-0.452312 -0.458817 0.827919" quat="0.419301 -0.0689696 0.128744 0.896022" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0663895 0.0214825 0.001" pos="0.248946 -0.721498 0.709973" quat="0.438045 -0.243465 -0.101524 -0.85938" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.121769 0.05 0.001" pos="-0.00320041 -0.211589 0.662705" quat="0.388956 0.07854 -0.127653 0.908983" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.108444 0.0451367 0.001" pos="-0.474676 -0.614061 0.835541" quat="0.463638 -0.122386 0.117309 -0.869655" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0953133 0.0426354 0.001" pos="-0.211093 -0.634624 0.824959" quat="0.767969 0.0856573 -0.240998 -0.587203" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0415306 0.0153637 0.001" pos="0.168031 -0.459437 0.69203" quat="0.709069 -0.37576 -0.129506 -0.582456" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0705412 0.0261937 0.001" pos="-0.353014 -0.501374 0.836927" quat="0.235904 -0.112527 -0.0427767 0.964291" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.111633 0.0369898 0.001" pos="0.202907 -0.307219 0.623937" quat="0.63089 0.551523 0.461158 0.291776" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0865239 0.026329 0.001" pos="0.107526 -0.573271 0.88098" quat="0.0196513 -0.170398 0.216312 -0.961139" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0637428 0.0233938 0.001" pos="-0.418774 -0.462253 0.88361" quat="0.506319 0.418614 -0.153744 0.738082" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.108182 0.045639 0.001" pos="-0.267781 -0.666746 0.882022" quat="0.705626 0.159567 -0.256893 -0.640809" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.123133 0.0381702 0.001" pos="-0.455699 -0.38996 0.786603" quat="0.545603 0.0220147 0.24729 0.800425" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0945636 0.0386538 0.001" pos="0.0964419 -0.532576 0.877419" quat="0.0239346 0.155164 -0.0853845 0.983901" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0964026 0.0359243 0.001" pos="0.0580018 -0.284681 0.668573" quat="0.938634 -0.254802 -0.145871 0.181009" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.106306 0.0419038 0.001" pos="-0.0125383 -0.35532 0.686562" quat="0.113176 -0.423714 0.0533134 -0.897115" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0447548 0.0150129 0.001" pos="-0.362943 -0.577754 0.882338" quat="0.490317 -0.544024 0.0209715 -0.680579" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.122772 0.0474042 0.001" pos="0.100222 -0.622245 0.833457" quat="-0.00219379 -0.308745 0.337889 -0.889102" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0749265 0.0238706 0.001" pos="-0.0286589 -0.379111 0.719534" quat="0.715611 0.231173 -0.650004 0.109338" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0672533 0.0293586 0.001" pos="-0.322082 -0.608367 0.843046" quat="0.448643 0.0159447 0.221214 -0.865754" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0700472 0.0242935 0.001" pos="0.0135002 -0.290356 0.619598" quat="0.869481 -0.268325 0.0375675 0.413029" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.108157 0.0329582 0.001" pos="0.33287 -0.562876 0.767487" quat="0.836903 -0.53003 -0.0812475 0.109822" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0606714 0.0197608 0.001" pos="-0.400645 -0.494325 0.744431" quat="0.225933 -0.360331 0.113118 0.897953" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.121344 0.05 0.001" pos="-0.389701 -0.664352 0.842017" quat="0.545812 -0.228962 0.208209 -0.778662" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0549779 0.0231548 0.001" pos="0.133784 -0.571397 0.794048" quat="0.0534967 -0.194602 0.086567 -0.975589" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0582014 0.0228145 0.001" pos="0.313013 -0.735975 0.646076" quat="0.682094 0.371463 -0.0234785 -0.629454" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0791337 0.0304225 0.001" pos="-0.322778 -0.468411 0.820475" quat="0.34441 -0.16667 -0.382444 0.841035" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.109519 0.0399444 0.001" pos="0.215619 -0.368106 0.569427" quat="0.868807 -0.285231 0.237013 0.328088" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.118067 0.0429457 0.001" pos="0.215964 -0.639411 0.926765" quat="0.717893 -0.204386 -0.234871 -0.622648" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0664216 0.0222349 0.001" pos="-0.256053 -0.620734 0.853842" quat="0.71897 -0.0933799 -0.0227855 -0.688362" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.118442 0.0377816 0.001" pos="-0.238798 -0.460069 0.947311" quat="0.756793 0.239174 -0.343297 0.502202" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0759939 0.027098 0.001" pos="0.0384765 -0.337174 0.701517" quat="0.247318 -0.555331 -0.0120527 -0.793912" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.103171 0.0327822 0.001" pos="-0.401466 -0.645772 0.898527" quat="0.656874 0.0108488 -0.298694 -0.692229" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0974096 0.041698 0.001" pos="0.120189 -0.322601 0.67396" quat="0.626216 0.378947 0.103764 0.673413" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0621415 0.0195777 0.001" pos="-0.394529 -0.567482 0.855758" quat="0.564892 -0.0833734 -0.493918 -0.655737" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0629327 0.0279305 0.001" pos="-0.427921 -0.593968 0.825558" quat="0.409682 0.163799 0.0224843 -0.89712" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0525382 0.016005 0.001" pos="0.337338 -0.677726 0.626642" quat="0.835273 0.454267 0.164671 -0.262383" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0804255 0.0315256 0.001" pos="0.152263 -0.3093 0.612799" quat="0.944407 0.283973 -0.0838717 0.142902" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0551792 0.0236982 0.001" pos="0.183469 -0.421916 0.597849" quat="0.928753 -0.158037 0.329344 0.0630378" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.118211 0.05 0.001" pos="0.112027 -0.653685 0.853495" quat="0.408785 -0.00126309 -0.470122 -0.782227" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0558928 0.0203775 0.001" pos="-0.383853 -0.493595 0.910461" quat="0.674113 0.254341 -0.356262 0.594945" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0432372 0.0175112 0.001" pos="0.197343 -0.41817 0.620454" quat="0.928981 0.159258 0.329313 -0.0564262" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.105067 0.0440483 0.001" pos="0.377495 -0.69494 0.723859" quat="0.859977 -0.154472 -0.0860445 -0.478722" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.106455 0.0467664 0.001" pos="-0.268733 -0.666661 0.910483" quat="0.730781 -0.190926 0.0150964 -0.655194" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.107305 0.0397224 0.001" pos="-0.32483 -0.643966 0.843296" quat="0.63365 -0.200282 -0.0881124 -0.742032" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0572686 0.0191808 0.001" pos="-0.409016 -0.468006 0.767865" quat="0.281028 -0.395117 -0.248437 0.838561" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.118683 0.041555 0.001" pos="0.372206 -0.591884 0.84086" quat="0.858678 -0.503218 -0.044323 0.0864794" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0947413 0.0393879 0.001" pos="0.111691 -0.506236 0.868021" quat="0.247769 0.152371 0.146729 0.945444" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.079062 0.0305385 0.001" pos="0.187754 -0.624658 0.856862" quat="0.643116 -0.160599 -0.293034 -0.689015" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0919609 0.0278815 0.001" pos="0.194481 -0.440279 0.684256" quat="0.931632 -0.167215 -0.230751 -0.225511" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0966257 0.0382861 0.001" pos="-0.361427 -0.566069 0.803149" quat="0.116621 0.162515 -0.0168095 -0.979646" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0546464 0.0200681 0.001" pos="0.167218 -0.357885 0.63442" quat="0.829622 0.0388067 0.157927 0.534117" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0701466 0.0212269 0.001" pos="-0.43845 -0.607317 0.841554" quat="0.479896 -0.0167441 0.252913 -0.839913" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0991448 0.0423074 0.001" pos="0.0614671 -0.200257 0.601588" quat="0.599786 0.145531 0.34653 0.706395" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.081189 0.0252623 0.001" pos="-0.333004 -0.61354 0.824951" quat="0.42915 0.131788 0.0148743 -0.893443" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.069941 0.0219299 0.001" pos="0.308776 -0.701004 0.597068" quat="0.852383 0.14508 0.247452 -0.437221" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0738027 0.0325014 0.001" pos="0.32272 -0.624755 0.815672" quat="0.929756 0.357799 0.0284941 -0.0819898" material="leaf"/>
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
    <body name="avocado" pos="0.0235426 -0.332912 0.559292" quat="0.994749 -0.102342 -0.000166188 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184483 0.0184483 0.0286715" pos="0 0 -0.00221388" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.01675 0.01675 0.027974" pos="0 0 0.00291141" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0288854 -0.000249657 0.00085983 0.0455854" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000249657 0.00085983 0.0455854 -0.00099863 0.00343932 0.0622853" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00099863 0.00343932 0.0622853 -0.00224692 0.00773847 0.0789852" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0135943 0.00230356 0.57349" xyaxes="-0.993919 -0.110111 0 0.00463129 -0.0418043 0.999115" fovy="69.4"/>
  </worldbody>
</mujoco>
