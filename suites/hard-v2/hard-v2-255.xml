<mujoco model="hard-v2-255">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.347901" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.347901 -0.077744 -0.521553 0.57581" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.077744 -0.521553 0.57581 -0.0986096 -0.44722 0.7482" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0986096 -0.44722 0.7482 -0.0952794 -0.349338 0.840956" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0986096 -0.44722 0.7482 -0.165985 -0.442667 0.865675" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0986096 -0.44722 0.7482 -0.170514 -0.380587 0.845896" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.077744 -0.521553 0.57581 -0.115295 -0.452903 0.737661" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.115295 -0.452903 0.737661 -0.144056 -0.465893 0.866228" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.115295 -0.452903 0.737661 -0.191747 -0.434854 0.854862" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.115295 -0.452903 0.737661 -0.152146 -0.448247 0.871201" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.077744 -0.521553 0.57581 -0.154589 -0.577977 0.731425" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.154589 -0.577977 0.731425 -0.252462 -0.636401 0.796382" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.154589 -0.577977 0.731425 -0.151098 -0.588663 0.852319" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.347901 0.0465455 -0.596953 0.613286" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0465455 -0.596953 0.613286 0.0379244 -0.731331 0.744884" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0379244 -0.731331 0.744884 -0.0227537 -0.782545 0.856172" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.0379244 -0.731331 0.744884 0.0257749 -0.778265 0.873364" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0465455 -0.596953 0.613286 0.125721 -0.587512 0.821514" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.125721 -0.587512 0.821514 0.233832 -0.580866 0.91671" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.125721 -0.587512 0.821514 0.211151 -0.629814 0.92317" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.125721 -0.587512 0.821514 0.226932 -0.57666 0.962503" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.347901 0.124332 -0.52769 0.536775" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.124332 -0.52769 0.536775 0.224583 -0.605447 0.631051" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.224583 -0.605447 0.631051 0.280982 -0.674178 0.670708" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.224583 -0.605447 0.631051 0.266389 -0.642186 0.741283" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.124332 -0.52769 0.536775 0.258763 -0.509665 0.612293" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.258763 -0.509665 0.612293 0.320521 -0.529353 0.710817" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.258763 -0.509665 0.612293 0.331413 -0.510437 0.700452" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.258763 -0.509665 0.612293 0.328388 -0.460484 0.693114" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.347901 -0.0535377 -0.407381 0.586499" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0535377 -0.407381 0.586499 -0.164324 -0.380648 0.741001" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.164324 -0.380648 0.741001 -0.236879 -0.416615 0.854692" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.164324 -0.380648 0.741001 -0.270596 -0.363292 0.802746" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.164324 -0.380648 0.741001 -0.253304 -0.325985 0.800214" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0535377 -0.407381 0.586499 -0.0125959 -0.294946 0.740129" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0125959 -0.294946 0.740129 -0.0219974 -0.28248 0.793109" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0125959 -0.294946 0.740129 0.000173749 -0.269229 0.762562" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0535377 -0.407381 0.586499 -0.0490394 -0.251272 0.697286" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="-0.0282646 -0.337975 0.681334 -0.00301557 -0.33269 0.670737" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.104914 0.0327368 0.001" pos="-0.072906 -0.554203 0.905193" quat="0.850286 0.271453 -0.298869 -0.337645" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0502197 0.0222258 0.001" pos="-0.240954 -0.698434 0.797103" quat="0.595113 0.446457 -0.431073 -0.51058" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0863107 0.0293577 0.001" pos="-0.270445 -0.612882 0.892293" quat="-0.244833 0.586983 0.451816 0.625596" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0437657 0.0156619 0.001" pos="-0.0251177 -0.754477 0.880648" quat="0.193927 0.1406 -0.148026 0.959538" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0662521 0.0297102 0.001" pos="0.29372 -0.547825 0.874976" quat="0.942187 -0.0276298 0.247356 0.224354" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106347 0.0351952 0.001" pos="-0.179159 -0.279968 0.797317" quat="0.379926 -0.108878 0.0776188 0.915302" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0495752 0.0187134 0.001" pos="-0.227834 -0.375153 0.819322" quat="0.00494132 -0.193446 -0.283264 0.939316" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.103936 0.0446852 0.001" pos="0.0288985 -0.18581 0.687146" quat="0.582553 -0.546675 -0.0691252 0.597495" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.110907 0.0399727 0.001" pos="-0.0464301 -0.21934 0.572518" quat="0.686306 -0.217063 0.236713 0.65256" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124517 0.0399934 0.001" pos="0.0111943 -0.91106 0.834214" quat="0.763204 0.0288977 -0.0134781 -0.645371" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0872909 0.0278099 0.001" pos="0.179411 -0.652508 0.785392" quat="0.0645527 -0.319206 0.0530791 -0.943993" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.116536 0.0392704 0.001" pos="-0.363576 -0.34021 0.713657" quat="0.239088 -0.285903 0.392077 0.841054" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0516294 0.017887 0.001" pos="-0.00330167 -0.722088 0.883992" quat="0.514302 0.00954926 -0.495875 0.699651" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0514301 0.0188399 0.001" pos="-0.272113 -0.347405 0.860218" quat="0.309491 -0.512492 -0.159449 -0.784948" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.106838 0.0330668 0.001" pos="-0.042823 -0.412904 0.894445" quat="0.949233 0.0698539 -0.250551 0.176921" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0862324 0.0267382 0.001" pos="-0.238794 -0.395909 0.870211" quat="0.263171 -0.052705 -0.17128 0.947959" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.12152 0.042472 0.001" pos="-0.244171 -0.499291 0.895721" quat="0.392283 0.0734963 -0.254636 0.880836" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0619594 0.023993 0.001" pos="-0.224905 -0.345508 0.8061" quat="0.237506 -0.277313 -0.071356 0.928222" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0907249 0.0293935 0.001" pos="0.269447 -0.54866 0.957715" quat="0.837697 -0.271956 -0.310986 0.3572" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0703305 0.027177 0.001" pos="-0.0273375 -0.290336 0.757376" quat="0.794095 -0.0418968 -0.599091 -0.0935243" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.117082 0.0431537 0.001" pos="0.0142105 -0.361038 0.906377" quat="0.952293 0.0932469 -0.29019 0.0152769" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100009 0.0373659 0.001" pos="0.263415 -0.685395 0.954465" quat="0.737553 0.29091 -0.402894 -0.457234" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0834118 0.0355166 0.001" pos="0.307622 -0.404931 0.604431" quat="0.74491 -0.275769 0.0115577 0.607394" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0526506 0.0191705 0.001" pos="-0.0836055 -0.306954 0.793014" quat="0.765794 -0.0600121 0.280824 0.57541" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.052139 0.0180517 0.001" pos="0.190763 -0.576748 1.01907" quat="-0.0135445 -0.48006 0.0261043 -0.876743" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0765066 0.023163 0.001" pos="0.279198 -0.567205 0.884818" quat="0.894634 -0.400988 0.138035 0.140659" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105013 0.0408996 0.001" pos="0.221423 -0.651214 1.01315" quat="0.595985 -0.305126 -0.334664 -0.663098" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0757184 0.0253569 0.001" pos="0.34248 -0.596564 0.745576" quat="0.962749 0.0904838 -0.0439711 0.250986" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0493769 0.016206 0.001" pos="0.164145 -0.525021 0.861468" quat="0.766256 -0.0907036 -0.24131 0.588553" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0626579 0.0254562 0.001" pos="0.264571 -0.674231 0.888469" quat="0.877746 -0.271122 0.324245 -0.225655" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0980502 0.0333771 0.001" pos="-0.170457 -0.550869 0.856388" quat="0.621898 -0.0344668 -0.150108 -0.767804" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0508451 0.0174276 0.001" pos="-0.0620207 -0.337408 0.779082" quat="0.745924 0.453727 0.418836 0.249611" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0692134 0.0226183 0.001" pos="-0.217088 -0.424885 0.874982" quat="0.250459 0.0605148 0.0258638 0.965888" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0886376 0.0395314 0.001" pos="-0.103237 -0.373438 0.847908" quat="0.710322 0.460743 -0.0636854 0.528301" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0926066 0.038922 0.001" pos="0.408926 -0.516526 0.65736" quat="0.915176 -0.375145 0.11702 0.0895808" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0916281 0.0362775 0.001" pos="-0.248746 -0.397044 0.859583" quat="0.394513 -0.398576 -0.260678 -0.785839" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0570379 0.0191186 0.001" pos="0.160921 -0.675779 0.92927" quat="0.501397 -0.250609 -0.0579946 -0.826095" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.047863 0.0154553 0.001" pos="-0.210992 -0.582086 0.870241" quat="0.0487842 0.145724 0.0283218 0.987716" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0703979 0.0286049 0.001" pos="-0.270077 -0.582113 0.722282" quat="0.14375 -0.206209 0.0959232 0.963126" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.118325 0.0497398 0.001" pos="0.234492 -0.6968 1.01982" quat="0.509753 -0.518174 0.234499 -0.64549" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.087137 0.0343681 0.001" pos="0.284468 -0.472369 0.78753" quat="0.406441 0.397884 -0.128722 0.812357" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0782999 0.0280321 0.001" pos="-0.209901 -0.520798 0.881477" quat="0.408713 -0.153119 0.194365 -0.878482" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0531919 0.0200583 0.001" pos="0.234134 -0.618551 0.880433" quat="0.939466 -0.157293 0.158365 -0.259966" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0956125 0.0414882 0.001" pos="-0.264483 -0.324079 0.905683" quat="0.600323 0.0648663 -0.333458 0.724024" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0872762 0.0277177 0.001" pos="0.243813 -0.566377 0.8024" quat="0.54128 0.332059 -0.153924 0.757008" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0764101 0.023311 0.001" pos="-0.040978 -0.270374 0.839669" quat="0.0700268 0.537124 -0.0516822 0.839001" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.106199 0.0353354 0.001" pos="0.199153 -0.749655 0.936709" quat="0.670787 -0.0233813 -0.0575037 -0.739048" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0925747 0.0297367 0.001" pos="0.0934632 -0.631316 0.932443" quat="0.313805 -0.402508 -0.246645 -0.82382" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.103144 0.0351394 0.001" pos="-0.314085 -0.548751 0.776847" quat="0.291178 0.0312102 0.0365945 0.955459" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0982403 0.038964 0.001" pos="0.267749 -0.380203 0.732237" quat="0.385316 0.360144 0.187813 0.828586" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0800646 0.0351383 0.001" pos="0.101404 -0.741543 0.912344" quat="0.944568 0.0295218 -0.263579 0.193511" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.073547 0.0296423 0.001" pos="-0.0796164 -0.638562 0.865055" quat="0.923176 0.227374 -0.155834 -0.267885" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112129 0.0408117 0.001" pos="0.0487793 -0.179072 0.814538" quat="0.862808 0.184193 0.00282146 0.470773" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109037 0.0446351 0.001" pos="0.343472 -0.415635 0.639298" quat="0.759611 0.480971 0.179184 0.399439" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0916682 0.0280588 0.001" pos="-0.171299 -0.326788 0.767724" quat="0.357952 -0.152882 -0.0438101 0.920097" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0634438 0.0270385 0.001" pos="-0.276041 -0.378733 0.879462" quat="0.570692 -0.373641 -0.520714 -0.51338" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0445438 0.0187638 0.001" pos="0.188634 -0.531431 0.962827" quat="0.588211 0.155682 -0.260514 0.749602" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106554 0.0477525 0.001" pos="0.428143 -0.424045 0.633982" quat="0.921388 0.247737 0.28698 0.0855123" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.042708 0.0156496 0.001" pos="-0.218773 -0.289318 0.81239" quat="0.767246 0.166661 -0.166418 0.596542" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0720865 0.0242952 0.001" pos="-0.213519 -0.472568 0.786454" quat="0.109538 0.0583591 -0.413048 -0.902212" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0623035 0.0249986 0.001" pos="-0.0680831 -0.463553 0.867415" quat="0.940892 -0.233982 -0.235515 -0.0671392" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0721427 0.022472 0.001" pos="-0.228951 -0.4364 0.8344" quat="0.065574 -0.0403931 -0.313134 0.946581" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0627223 0.027516 0.001" pos="-0.147946 -0.514237 0.873337" quat="0.710329 -0.144424 -0.155373 -0.671143" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.054044 0.0175962 0.001" pos="-0.322127 -0.36184 0.756816" quat="-0.0130567 -0.355892 -0.0637305 0.93226" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0651327 0.0240764 0.001" pos="0.176394 -0.594899 0.977688" quat="0.349772 0.50659 -0.191444 0.764445" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0542103 0.0166034 0.001" pos="-0.212858 -0.378896 0.792562" quat="0.227068 -0.121165 0.486277 0.835041" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0585014 0.0231165 0.001" pos="0.176962 -0.676398 0.96719" quat="0.485059 -0.205075 -0.306395 -0.792959" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0401141 0.015 0.001" pos="-0.107148 -0.414042 0.846472" quat="0.333686 -0.544106 -0.192285 -0.745405" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0700422 0.0260518 0.001" pos="0.226624 -0.651596 1.00223" quat="0.707205 -0.0201177 -0.316978 -0.63165" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104461 0.0413556 0.001" pos="0.156703 -0.574718 0.990903" quat="0.195733 0.577354 -0.195182 0.76828" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124108 0.05 0.001" pos="0.349237 -0.566627 0.841205" quat="0.951759 -0.116238 0.270296 0.0870809" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0853364 0.0272392 0.001" pos="0.275985 -0.467445 0.762272" quat="0.259201 0.48957 -0.0049795 0.832533" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0788478 0.0265855 0.001" pos="-0.288601 -0.342729 0.880637" quat="0.470183 0.0580111 -0.187834 0.860396" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0403085 0.0166033 0.001" pos="-0.125255 -0.404815 0.892403" quat="0.854665 -0.112483 -0.279886 0.422563" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0784409 0.0341169 0.001" pos="-0.166308 -0.29304 0.821636" quat="0.344899 -0.0363364 0.174454 0.921569" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0743727 0.027617 0.001" pos="0.201074 -0.507736 1.01318" quat="0.590581 0.0809198 -0.383413 0.70545" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0755376 0.0314111 0.001" pos="0.285821 -0.580917 0.914318" quat="0.901468 0.331143 0.131421 0.245821" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0861391 0.0377926 0.001" pos="-0.182073 -0.479732 0.911628" quat="0.845086 -0.238275 -0.2121 -0.429031" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0689303 0.025385 0.001" pos="-0.32837 -0.369936 0.744754" quat="0.10383 0.334341 0.183136 -0.918638" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0456136 0.0201369 0.001" pos="-0.272497 -0.348429 0.740939" quat="0.283644 -0.280726 0.261977 0.878697" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121204 0.044997 0.001" pos="0.250188 -0.704241 0.986313" quat="0.782202 -0.103255 -0.0977955 -0.606576" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.103618 0.0402735 0.001" pos="0.198427 -0.730531 0.701824" quat="0.507167 -0.141952 -0.201251 -0.825911" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.088018 0.0320901 0.001" pos="-0.116246 -0.684437 0.867335" quat="0.800366 -0.169013 0.0302351 -0.574399" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.105282 0.042825 0.001" pos="-0.325444 -0.668068 0.710308" quat="0.165516 0.365394 -0.00366294 -0.916012" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0716912 0.0241603 0.001" pos="0.270632 -0.594989 0.875987" quat="0.966765 -0.161151 0.109184 0.165757" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0462293 0.0202892 0.001" pos="-0.107354 -0.398959 0.818411" quat="0.828152 0.110299 -0.142903 0.530638" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0993231 0.0435852 0.001" pos="0.286477 -0.359534 0.726615" quat="0.464739 0.317356 0.227424 0.794721" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0534418 0.0186327 0.001" pos="-0.146447 -0.524102 0.872812" quat="0.729349 -0.0501487 -0.27149 0.625962" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.123821 0.0405103 0.001" pos="0.199191 -0.453093 0.881207" quat="0.701723 0.363354 0.173805 0.587665" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0530886 0.0227079 0.001" pos="-0.108641 -0.405063 0.900839" quat="0.905245 0.00324641 -0.239169 0.351167" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0750108 0.027029 0.001" pos="0.217756 -0.540126 0.860193" quat="0.931721 0.0415894 -0.0339663 0.359184" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.107548 0.0419197 0.001" pos="0.0530809 -0.651274 0.860545" quat="0.759694 -0.016485 -0.415326 0.500098" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0861455 0.0332958 0.001" pos="0.290676 -0.472128 0.784733" quat="0.214108 0.502768 0.0201137 0.837244" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0469488 0.0159649 0.001" pos="0.0905773 -0.764861 0.813085" quat="0.936149 -0.295236 -0.101277 -0.161874" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0774316 0.0276263 0.001" pos="-0.226366 -0.503159 0.875644" quat="0.292455 -0.113966 0.272261 -0.909591" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0613378 0.0253535 0.001" pos="-0.224492 -0.575734 0.840905" quat="0.0523743 0.15115 0.0919096 0.982834" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.060988 0.0246516 0.001" pos="0.216703 -0.705467 0.918711" quat="0.662739 0.311946 -0.253181 -0.631954" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0602879 0.0234143 0.001" pos="-0.0546444 -0.259232 0.771942" quat="0.461623 -0.49968 -0.43749 -0.588069" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0609749 0.0246769 0.001" pos="-0.214469 -0.479731 0.814553" quat="0.690664 -0.0274771 0.0261628 -0.72218" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.092141 0.0356705 0.001" pos="-0.0324571 -0.176209 0.791214" quat="0.641803 -0.195213 -0.212576 0.710487" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0678953 0.0275346 0.001" pos="0.256228 -0.563222 0.753002" quat="0.724124 -0.0270149 -0.432169 0.536792" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0743067 0.0232102 0.001" pos="-0.259465 -0.388587 0.823188" quat="0.31055 -0.072436 0.264022 0.910277" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0918903 0.0346908 0.001" pos="0.29174 -0.63867 0.911238" quat="0.940572 0.130539 0.0664546 -0.306378" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124748 0.0394983 0.001" pos="-0.370252 -0.599131 0.735268" quat="-0.00786778 -0.249814 -0.521037 0.81612" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0939905 0.0337111 0.001" pos="-0.213278 -0.550044 0.868665" quat="0.421769 0.0674863 -0.168639 -0.888323" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0612129 0.0224748 0.001" pos="0.334114 -0.570137 0.638196" quat="0.891613 0.0692386 0.0396094 -0.445716" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0951327 0.0402667 0.001" pos="0.375622 -0.640561 0.729983" quat="0.9618 0.269746 0.0461368 -0.00701422" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0749792 0.0313422 0.001" pos="-0.0776259 -0.426905 0.91689" quat="0.945288 -0.143284 -0.281138 0.0828412" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0990102 0.0433253 0.001" pos="-0.0526377 -0.390362 0.932024" quat="0.811087 -0.175293 -0.488341 -0.270062" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0774077 0.0244517 0.001" pos="-0.113349 -0.769268 0.843704" quat="0.0715488 -0.0684795 -0.00941676 0.995039" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0790099 0.0271198 0.001" pos="-0.104506 -0.268552 0.793771" quat="0.671326 0.0158331 0.388704 0.630857" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.093185 0.0369037 0.001" pos="0.162339 -0.565775 1.04428" quat="-0.125847 0.462422 0.335996 0.810823" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0735039 0.0295562 0.001" pos="0.239849 -0.572485 0.84251" quat="0.93213 -0.291678 0.0511182 0.208434" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0740312 0.030724 0.001" pos="-0.152357 -0.361686 0.8854" quat="0.67727 -0.17687 -0.330384 0.633142" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.045082 0.0165286 0.001" pos="-0.207053 -0.419675 0.830076" quat="0.214419 -0.103688 0.0885399 0.967178" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0584786 0.0189581 0.001" pos="0.385193 -0.554965 0.68714" quat="0.888329 -0.388523 0.224273 -0.0981004" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.069466 0.0222445 0.001" pos="0.252083 -0.590368 0.854714" quat="0.927517 0.320033 0.179069 0.0722916" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.123197 -0.309963 0.3" quat="0.962897 0 0 -0.26987" material="board"/>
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
    <body name="avocado" pos="-0.0131972 -0.349963 0.589326" quat="0.998065 -0.0483842 0.0390535 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193207 0.0193207 0.0277463" pos="0 0 -0.00442467" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159081 0.0159081 0.0263522" pos="0 0 0.00581875" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.030171 0.000415426 0.00103235 0.0478618" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000415426 0.00103235 0.0478618 0.0016617 0.00412941 0.0655526" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0016617 0.00412941 0.0655526 0.00373883 0.00929117 0.0832435" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00217838 -0.0845575 0.558594" xyaxes="-0.994513 0.104612 0 0.0190068 0.180691 0.983356" fovy="69.4"/>
  </worldbody>
</mujoco>
