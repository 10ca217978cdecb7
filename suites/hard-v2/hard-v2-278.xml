<mujoco model="hard-v2-278">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.272689" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.272689 -0.0212215 -0.424083 0.456992" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0212215 -0.424083 0.456992 -0.0359047 -0.380725 0.61158" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0359047 -0.380725 0.61158 -0.00889635 -0.364768 0.714415" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0359047 -0.380725 0.61158 -0.0868798 -0.335615 0.699278" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0212215 -0.424083 0.456992 0.0457315 -0.340749 0.571195" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.0457315 -0.340749 0.571195 0.0429983 -0.241283 0.645745" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0457315 -0.340749 0.571195 0.131291 -0.299626 0.63687" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0457315 -0.340749 0.571195 0.102248 -0.32637 0.665774" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0212215 -0.424083 0.456992 -0.120191 -0.384352 0.550824" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.120191 -0.384352 0.550824 -0.145274 -0.317967 0.616122" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.120191 -0.384352 0.550824 -0.188097 -0.390226 0.614461" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.272689 -0.112353 -0.467083 0.483298" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.112353 -0.467083 0.483298 -0.21809 -0.486998 0.586366" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.21809 -0.486998 0.586366 -0.276637 -0.465606 0.656434" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.21809 -0.486998 0.586366 -0.292393 -0.461695 0.633642" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.21809 -0.486998 0.586366 -0.276336 -0.44822 0.644058" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.112353 -0.467083 0.483298 -0.171064 -0.451234 0.650873" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.171064 -0.451234 0.650873 -0.262772 -0.464216 0.743636" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.171064 -0.451234 0.650873 -0.252598 -0.463434 0.722372" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.171064 -0.451234 0.650873 -0.202405 -0.499744 0.766099" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.272689 -0.0138175 -0.59744 0.548058" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0138175 -0.59744 0.548058 -0.069899 -0.750493 0.681335" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.069899 -0.750493 0.681335 -0.0961902 -0.794016 0.77798" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.069899 -0.750493 0.681335 -0.056081 -0.805292 0.757876" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0138175 -0.59744 0.548058 -0.0683999 -0.761748 0.684985" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0683999 -0.761748 0.684985 -0.0582498 -0.8127 0.73541" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0683999 -0.761748 0.684985 -0.0747023 -0.798577 0.771948" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0683999 -0.761748 0.684985 -0.0539586 -0.817311 0.721001" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.272689 0.062749 -0.55332 0.457152" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.062749 -0.55332 0.457152 0.053827 -0.614349 0.584521" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.053827 -0.614349 0.584521 0.0836177 -0.675248 0.666471" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.053827 -0.614349 0.584521 0.083119 -0.62402 0.666188" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.053827 -0.614349 0.584521 0.0704737 -0.682957 0.657162" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.062749 -0.55332 0.457152 0.137779 -0.667545 0.51676" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.137779 -0.667545 0.51676 0.229127 -0.731972 0.55287" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.137779 -0.667545 0.51676 0.215094 -0.753812 0.531475" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.137779 -0.667545 0.51676 0.167736 -0.766168 0.519231" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.062749 -0.55332 0.457152 0.168619 -0.61836 0.515626" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.168619 -0.61836 0.515626 0.250432 -0.631318 0.532489" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.168619 -0.61836 0.515626 0.245578 -0.612958 0.576911" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.272689 0.0865489 -0.499923 0.508764" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0865489 -0.499923 0.508764 0.153669 -0.578027 0.629978" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.153669 -0.578027 0.629978 0.255526 -0.599075 0.690817" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.153669 -0.578027 0.629978 0.224022 -0.585844 0.69434" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0865489 -0.499923 0.508764 0.0852446 -0.503686 0.667148" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0852446 -0.503686 0.667148 0.0775295 -0.552525 0.777337" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0852446 -0.503686 0.667148 0.100521 -0.536203 0.764574" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0865489 -0.499923 0.508764 0.239019 -0.479075 0.599233" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.239019 -0.479075 0.599233 0.30643 -0.480213 0.686784" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.239019 -0.479075 0.599233 0.286683 -0.469887 0.702444" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="0.239019 -0.479075 0.599233 0.317334 -0.417523 0.657849" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="-0.00892289 -0.364784 0.714314 0.0100518 -0.316286 0.701805" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0933485 0.0374717 0.001" pos="0.0650658 -0.761499 0.588717" quat="0.676918 0.191599 0.141289 -0.696498" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0768641 0.0295744 0.001" pos="0.0221601 -0.336606 0.698908" quat="-0.15477 -0.408259 0.368707 -0.820626" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.113171 0.0486954 0.001" pos="0.151125 -0.727118 0.645387" quat="0.882891 -0.0836349 0.0682686 -0.456999" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.089473 0.0291987 0.001" pos="0.329323 -0.645983 0.523894" quat="0.906535 0.281054 0.206037 -0.238226" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0500354 0.0207411 0.001" pos="0.086451 -0.71325 0.602308" quat="0.813633 -0.0594968 0.32432 -0.478831" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0822096 0.0290076 0.001" pos="0.0205708 -0.61944 0.743097" quat="0.422732 -0.142849 0.416557 -0.792069" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.041821 0.015 0.001" pos="-0.267067 -0.518452 0.745017" quat="0.589597 0.237289 -0.388989 -0.666901" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0593372 0.0205679 0.001" pos="-0.0496792 -0.419681 0.734681" quat="0.382971 -0.335702 0.0617309 -0.858386" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.105969 0.0407279 0.001" pos="0.169533 -0.486443 0.72053" quat="0.00967977 -0.374528 0.0947563 -0.92231" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.116917 0.05 0.001" pos="0.102577 -0.433578 0.729938" quat="0.945538 -0.168731 -0.0126022 -0.27808" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0598214 0.0213449 0.001" pos="-0.0519492 -0.764684 0.830711" quat="0.884353 0.116465 -0.362977 0.269451" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0978563 0.032097 0.001" pos="0.117868 -0.295294 0.748842" quat="0.383657 0.541604 -0.408442 0.626616" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11647 0.036201 0.001" pos="0.0297914 -0.806461 0.785348" quat="0.953233 0.130618 -0.250189 -0.108129" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.121208 0.0483056 0.001" pos="0.0788002 -0.831188 0.736953" quat="0.957469 -0.272603 -0.0475902 -0.0817026" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0761315 0.0278095 0.001" pos="-0.119386 -0.722432 0.781508" quat="0.262741 0.411525 0.24716 0.836975" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0476181 0.0189421 0.001" pos="0.0495768 -0.671696 0.685265" quat="0.47959 -0.129442 -0.172903 -0.850495" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0750351 0.0244331 0.001" pos="-0.320377 -0.538863 0.639821" quat="0.432756 -0.111263 -0.0629535 -0.892401" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0898922 0.0301276 0.001" pos="-0.306595 -0.370934 0.763138" quat="0.529916 0.101452 -0.0142585 0.841839" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0686186 0.024412 0.001" pos="-0.306515 -0.490662 0.668967" quat="0.10153 0.314193 -0.257377 -0.908147" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0505787 0.0195285 0.001" pos="0.366549 -0.454892 0.669685" quat="0.881054 0.370333 -0.217956 -0.197716" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0517697 0.0182878 0.001" pos="0.0755695 -0.393391 0.644162" quat="0.679095 0.271392 -0.517398 -0.444382" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.08331 0.0361732 0.001" pos="-0.205932 -0.303414 0.657011" quat="0.637324 0.0557983 -0.276781 0.717005" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108096 0.0327417 0.001" pos="0.0802067 -0.510853 0.709938" quat="0.702402 0.064466 -0.228538 0.671004" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0507655 0.0219705 0.001" pos="-0.245699 -0.44289 0.709837" quat="0.848075 0.126419 -0.438643 0.269035" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.094218 0.0402595 0.001" pos="0.228704 -0.626535 0.780771" quat="0.661656 -0.221492 -0.581178 -0.418789" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0529323 0.0180607 0.001" pos="-0.115927 -0.852009 0.764183" quat="0.434427 0.0885863 -0.0509345 -0.894892" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0517076 0.0182778 0.001" pos="0.0583558 -0.222722 0.582162" quat="0.770078 -0.122348 0.277474 0.561265" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0633057 0.0208499 0.001" pos="0.307198 -0.394591 0.70888" quat="0.791806 0.0635104 -0.00317664 0.607453" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0779007 0.0254297 0.001" pos="0.20606 -0.634321 0.744327" quat="0.675623 -0.166439 -0.527584 -0.487327" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0580582 0.0260664 0.001" pos="-0.127108 -0.818119 0.723449" quat="0.213638 -0.143793 0.15175 -0.954282" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0514975 0.0199334 0.001" pos="0.0574297 -0.741917 0.629545" quat="0.587504 0.239151 0.0358948 -0.772242" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0508524 0.0221237 0.001" pos="0.0843227 -0.715503 0.614533" quat="0.67216 0.354989 -0.0519292 -0.647678" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0666926 0.0246048 0.001" pos="-0.336396 -0.485503 0.609352" quat="-0.00449474 0.199861 -0.456466 -0.866992" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0460171 0.0185111 0.001" pos="-0.142193 -0.808136 0.739532" quat="0.174555 0.168862 -0.399182 -0.884121" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0760342 0.0339307 0.001" pos="-0.0270092 -0.448839 0.730714" quat="0.650001 -0.12068 -0.21856 -0.717751" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.103186 0.0385127 0.001" pos="0.383753 -0.560682 0.655083" quat="0.910653 0.147324 0.0513363 -0.382586" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0438759 0.0180893 0.001" pos="0.263836 -0.681862 0.513414" quat="0.75765 0.333176 -0.0513161 -0.558861" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.123894 0.0411341 0.001" pos="-0.170776 -0.419701 0.713528" quat="0.843828 0.138492 -0.402479 0.326779" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0489976 0.0156896 0.001" pos="-0.252371 -0.425314 0.653565" quat="0.24797 -0.201425 -0.0152521 0.947474" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0724127 0.0237871 0.001" pos="-0.239678 -0.356673 0.557431" quat="0.281128 -0.090756 0.50656 0.810017" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0701469 0.0250266 0.001" pos="0.370702 -0.424985 0.597768" quat="0.948582 0.122217 0.291983 0.00016559" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116872 0.05 0.001" pos="0.339652 -0.612394 0.595367" quat="0.931315 -0.0372053 0.35871 -0.0509392" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0929342 0.0346156 0.001" pos="-0.0876924 -0.293869 0.695228" quat="0.443275 0.0611526 -0.241157 0.861169" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0815438 0.0350877 0.001" pos="-0.022646 -0.29506 0.75886" quat="0.909825 0.0698908 -0.319542 0.255395" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.103944 0.0386504 0.001" pos="0.104599 -0.392884 0.709129" quat="0.949072 -0.293653 0.0186348 -0.112619" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0770846 0.034095 0.001" pos="-0.249053 -0.576526 0.745898" quat="0.496202 -0.0221885 0.258107 -0.828657" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.043209 0.0181981 0.001" pos="0.136179 -0.633895 0.649019" quat="0.978176 0.17423 0.0425457 -0.104903" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.113654 0.05 0.001" pos="0.113383 -0.358754 0.688301" quat="0.974566 -0.220617 0.00454366 0.0390905" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0424552 0.015 0.001" pos="-0.0568893 -0.827758 0.748308" quat="0.826187 0.284139 -0.191409 -0.447261" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0655403 0.0272349 0.001" pos="0.157397 -0.357604 0.678198" quat="0.815765 0.236037 -0.45005 -0.276168" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.106562 0.0473819 0.001" pos="0.29326 -0.748497 0.61127" quat="0.811269 0.458166 -0.330898 0.149778" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0701723 0.0271033 0.001" pos="0.141592 -0.685608 0.659703" quat="0.917377 0.0410316 0.0238234 -0.395181" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0605263 0.0216714 0.001" pos="-0.0741827 -0.319714 0.6231" quat="0.934691 -0.147749 -0.283361 0.155658" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0775949 0.0303899 0.001" pos="-0.347171 -0.488276 0.610367" quat="0.18075 0.0830247 0.133446 -0.970891" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0902804 0.0343484 0.001" pos="-0.00637117 -0.80352 0.82935" quat="0.943709 0.174679 -0.280841 -0.00544479" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.110898 0.0382601 0.001" pos="-0.0883327 -0.523735 0.796766" quat="0.829394 -0.487285 -0.127678 -0.241573" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.114513 0.0470799 0.001" pos="-0.10729 -0.455612 0.720298" quat="0.450269 -0.313223 -0.0599112 -0.834002" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0411809 0.0163825 0.001" pos="0.0325065 -0.529607 0.801518" quat="0.151994 0.275424 0.223564 0.922528" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117804 0.042818 0.001" pos="0.098136 -0.230989 0.74562" quat="0.437193 0.428991 -0.181643 0.769308" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0813113 0.0307007 0.001" pos="-0.276251 -0.448067 0.710089" quat="0.106965 0.0855514 0.139058 0.980766" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.115268 0.05 0.001" pos="0.199491 -0.560823 0.822352" quat="0.982621 0.0507143 -0.177038 -0.0232764" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0913629 0.0278833 0.001" pos="0.163439 -0.621189 0.753099" quat="0.823575 0.342774 -0.116261 -0.436708" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.119291 0.0497761 0.001" pos="0.174676 -0.644674 0.764443" quat="0.447843 -0.532356 -0.159657 -0.700388" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.11881 0.0456488 0.001" pos="0.19169 -0.24256 0.539424" quat="0.866263 -0.243418 0.244368 0.361415" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.118834 0.05 0.001" pos="-0.165953 -0.859609 0.679988" quat="0.412273 0.0278756 0.216347 -0.884561" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109156 0.0417711 0.001" pos="0.324628 -0.73112 0.48306" quat="0.976866 -0.0326127 0.194031 0.0837896" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0548837 0.0239535 0.001" pos="0.138814 -0.685719 0.671505" quat="0.909046 0.403228 -0.10238 0.0236772" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.058321 0.0196303 0.001" pos="0.0245676 -0.634971 0.708941" quat="0.150396 -0.279465 -0.228117 -0.920458" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109555 0.0419683 0.001" pos="-0.341963 -0.558583 0.680127" quat="0.43412 -0.242492 -0.0241872 -0.867267" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0506129 0.019604 0.001" pos="-0.239711 -0.43888 0.689979" quat="0.802234 0.198156 -0.483879 0.288124" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0532257 0.0187771 0.001" pos="0.346597 -0.399897 0.602667" quat="0.89904 -0.0688138 0.348145 0.256489" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0486248 0.0182582 0.001" pos="-0.0638951 -0.747125 0.802957" quat="0.707962 0.278462 -0.225204 0.608714" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119478 0.0496542 0.001" pos="0.275261 -0.601118 0.638427" quat="0.834139 0.226329 -0.448831 0.227021" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0985979 0.0419341 0.001" pos="0.295007 -0.383805 0.74577" quat="0.626758 0.238522 -0.136773 0.729092" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0769123 0.0272006 0.001" pos="-0.00249087 -0.607639 0.683708" quat="-0.000157896 0.331508 0.193937 0.923304" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0499097 0.0217028 0.001" pos="-0.0140204 -0.302937 0.70377" quat="0.689997 0.140809 0.0677561 0.706743" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.104859 0.0386597 0.001" pos="-0.183648 -0.833186 0.752481" quat="0.189968 0.0419909 -0.333929 -0.922302" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.062998 0.0211389 0.001" pos="0.149591 -0.801244 0.454331" quat="0.57198 0.257699 0.434895 -0.645986" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0481839 0.015 0.001" pos="-0.0861824 -0.395064 0.711849" quat="0.251801 -0.554179 0.299514 -0.734693" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0957783 0.0374686 0.001" pos="-0.10104 -0.324596 0.756691" quat="0.258601 0.159001 -0.300377 0.904222" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0482942 0.0179911 0.001" pos="-0.340765 -0.457205 0.593069" quat="0.0453291 -0.340334 0.0208295 0.93898" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.114432 0.034756 0.001" pos="0.319422 -0.360465 0.652831" quat="0.82443 -0.096903 -0.123613 0.543733" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0829996 0.0329045 0.001" pos="0.380861 -0.469873 0.679492" quat="0.992304 -0.0796716 0.0942995 0.00968442" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100183 0.0405868 0.001" pos="-0.330577 -0.551644 0.711606" quat="0.453499 -0.00179694 0.309908 -0.835639" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0790781 0.0339264 0.001" pos="0.243527 -0.53068 0.759824" quat="0.41384 -0.315238 -0.0899749 -0.849274" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.108914 0.043618 0.001" pos="0.238406 -0.335355 0.640277" quat="0.447902 0.407591 0.447557 0.657987" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0809941 0.0350475 0.001" pos="-0.34104 -0.497027 0.698775" quat="0.0518337 0.299409 -0.42302 -0.853652" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0776674 0.0312901 0.001" pos="0.116638 -0.826683 0.471125" quat="0.466823 0.0798099 0.424044 -0.771941" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.116731 0.05 0.001" pos="-0.368465 -0.436914 0.535482" quat="0.100994 -0.362768 -0.0672686 0.923945" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0726295 0.0293132 0.001" pos="0.170316 -0.348003 0.619414" quat="0.967269 -0.197425 0.139927 -0.0763784" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.103218 0.0331734 0.001" pos="0.252069 -0.627389 0.420562" quat="0.864819 -0.155318 0.474181 0.0558216" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0531112 0.0199618 0.001" pos="-0.334397 -0.437638 0.587385" quat="0.105977 -0.394719 -0.231632 0.882787" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0958094 0.0418864 0.001" pos="0.167599 -0.594983 0.777133" quat="-0.0957294 -0.590355 0.216125 -0.771755" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.103953 0.0413804 0.001" pos="0.0299423 -0.246223 0.698001" quat="0.47441 0.224783 -0.170979 0.833771" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0696585 0.0307163 0.001" pos="0.144248 -0.712552 0.635072" quat="0.917309 -0.320501 0.162058 -0.17193" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0821711 0.0366372 0.001" pos="-0.348186 -0.529578 0.607705" quat="0.345278 0.0514547 0.0796027 -0.933702" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.120659 0.0469605 0.001" pos="0.00373625 -0.628091 0.780534" quat="0.382122 -0.0106196 -0.176307 -0.907076" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0494289 0.0171572 0.001" pos="-0.00593727 -0.831834 0.732615" quat="0.937258 0.166277 0.0554574 -0.301369" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0718013 0.0320671 0.001" pos="0.067857 -0.626876 0.738518" quat="0.568132 0.334893 -0.257858 -0.706104" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0706874 0.0304028 0.001" pos="0.252774 -0.637091 0.76756" quat="0.459286 -0.522489 -0.18549 -0.694014" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0681733 0.0295823 0.001" pos="-0.0321202 -0.233646 0.626292" quat="0.203058 0.0530335 0.235863 0.948854" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0778026 0.0259759 0.001" pos="0.013818 -0.789497 0.784141" quat="0.856444 -0.401014 -0.322587 -0.0403734" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.101285 0.0339354 0.001" pos="0.198404 -0.845872 0.462421" quat="0.64353 0.118774 0.336405 -0.677195" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.107244 0.0416187 0.001" pos="0.394071 -0.532079 0.626867" quat="0.900156 0.334358 0.0812778 -0.267053" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0810466 0.0336132 0.001" pos="-0.174038 -0.367027 0.686187" quat="0.123098 0.0762231 -0.368652 -0.918222" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0864943 0.0282795 0.001" pos="0.151326 -0.238275 0.654301" quat="0.74763 -0.427586 -0.193204 0.469991" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0707608 0.0212361 0.001" pos="-0.0584179 -0.886494 0.692521" quat="0.697588 -0.116805 0.441912 -0.551761" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0968887 0.0417561 0.001" pos="0.266816 -0.37687 0.674172" quat="0.717806 0.0630442 -0.218767 0.657967" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.101736 0.0409176 0.001" pos="0.315749 -0.527429 0.6519" quat="0.862161 -0.38673 0.0671544 0.320326" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.118373 0.048982 0.001" pos="-0.140064 -0.430778 0.776113" quat="0.545551 0.0547001 -0.587652 -0.595018" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0711316 0.0230788 0.001" pos="-0.183476 -0.424535 0.792975" quat="0.695098 0.274335 -0.254376 0.613899" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0981182 0.0307719 0.001" pos="-0.225856 -0.495031 0.610286" quat="0.484605 0.284239 -0.41533 -0.715449" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.112685 0.0388091 0.001" pos="0.0018296 -0.562422 0.743007" quat="0.287148 0.315001 -0.0572257 0.902799" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0495044 0.0175697 0.001" pos="0.232977 -0.53979 0.638857" quat="0.915865 -0.0510206 0.0813946 0.389825" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0649644 0.0241633 0.001" pos="0.30904 -0.554307 0.716742" quat="0.686925 -0.210841 -0.0600296 -0.692876" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0784546 0.0286233 0.001" pos="0.130844 -0.206186 0.638453" quat="0.705133 -0.019902 -0.0319913 0.708074" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.117743 0.0394091 0.001" pos="0.302846 -0.485562 0.712661" quat="0.712007 -0.496108 -0.391539 0.305974" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0988859 0.0323085 0.001" pos="0.298047 -0.501151 0.676524" quat="0.870014 -0.260902 -0.0351052 0.416862" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0541935 0.0173595 0.001" pos="0.0650406 -0.348953 0.719564" quat="0.261605 -0.403361 -0.15516 -0.863011" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0522704 0.0165328 0.001" pos="0.0441613 -0.595991 0.738533" quat="0.485757 0.0295073 0.0954497 -0.868366" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0766431 0.0297537 0.001" pos="0.306224 -0.688208 0.573543" quat="0.953309 -0.131766 -0.151759 0.225409" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0582497 0.0189376 0.001" pos="-0.304922 -0.526911 0.684169" quat="0.350971 -0.424828 0.360433 -0.752614" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0526936 0.0197237 0.001" pos="0.0503407 -0.594723 0.658722" quat="0.514684 0.413636 -0.31103 0.683568" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.114487 0.0360912 0.001" pos="0.12187 -0.368015 0.73" quat="0.75777 -0.0617526 -0.564222 -0.321906" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.11248 0.0359316 0.001" pos="0.312045 -0.739605 0.458686" quat="0.910138 -0.113862 0.398327 0.00446373" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.117298 0.0356798 0.001" pos="-0.0536724 -0.226868 0.639913" quat="0.724631 0.0704536 0.148086 0.66934" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0466456 0.0151596 0.001" pos="-0.0574545 -0.38227 0.748119" quat="0.229732 -0.231029 -0.282679 -0.902187" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0647475 0.0270308 0.001" pos="0.167764 -0.785425 0.578449" quat="0.575486 -0.480133 -0.109214 -0.652963" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.100205 0.0426684 0.001" pos="0.179735 -0.458563 0.729921" quat="0.0562557 0.364149 0.0444112 0.928579" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.112321 0.0422536 0.001" pos="0.302806 -0.539841 0.498643" quat="0.903491 -0.160365 0.173343 0.357686" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.111475 0.0466073 0.001" pos="-0.228361 -0.40096 0.837397" quat="0.614722 0.114553 -0.368502 0.687896" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.11533 0.0393619 0.001" pos="0.275695 -0.79169 0.44998" quat="0.837508 0.0348708 0.446986 -0.312358" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.118092 0.0478687 0.001" pos="0.0691296 -0.756005 0.547983" quat="0.731419 0.0124574 0.310738 -0.606888" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.110545 0.0399368 0.001" pos="0.161807 -0.218695 0.647157" quat="0.862343 -0.0511755 0.0386075 0.50225" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.114271 0.048323 0.001" pos="-0.13817 -0.893147 0.72448" quat="0.437015 0.070414 -0.0193321 -0.896486" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0456449 0.0183124 0.001" pos="-0.0992128 -0.835743 0.731317" quat="0.415108 0.0665805 -0.0495816 -0.905977" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0888608 0.0372487 0.001" pos="0.117099 -0.708914 0.616973" quat="0.84245 -0.188393 0.120693 -0.490122" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0499753 0.0212578 0.001" pos="0.0910382 -0.25357 0.635797" quat="0.623729 0.172063 -0.058115 0.76025" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0936741 0.0341488 0.001" pos="0.287336 -0.733016 0.542771" quat="0.818306 0.0130341 -0.0668965 -0.570727" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.111937 0.0445233 0.001" pos="0.0430549 -0.474275 0.750161" quat="0.830223 -0.132637 -0.0946513 -0.533084" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.112003 0.0416561 0.001" pos="0.308714 -0.585778 0.436319" quat="0.8931 -0.0178374 0.404196 0.196672" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0957147 0.0294961 0.001" pos="-0.150584 -0.465084 0.674236" quat="0.71778 -0.258419 -0.280507 -0.582517" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.111006 0.0415261 0.001" pos="-0.0016973 -0.648685 0.74424" quat="0.36249 0.244916 -0.683758 0.584031" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.099353 0.0337929 0.001" pos="-0.173656 -0.315344 0.69637" quat="0.706437 0.209871 -0.364432 0.56929" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.102779 -0.294488 0.3" quat="0.972238 0 0 -0.233995" material="board"/>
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
    <body name="avocado" pos="0.007221 -0.334488 0.607798" quat="0.999884 -0.0151806 -0.00149546 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183104 0.0183104 0.0197495" pos="0 0 -0.00715833" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0120547 0.0120547 0.0174941" pos="0 0 0.00941369" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0249078 0.000345862 0.0017044 0.0481077" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000345862 0.0017044 0.0481077 0.00138345 0.00681761 0.0713076" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00138345 0.00681761 0.0713076 0.00311276 0.0153396 0.0945075" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0590785 0.0395763 0.570021" xyaxes="-0.990121 0.140217 0 0.0184076 0.129983 0.991345" fovy="69.4"/>
  </worldbody>
</mujoco>
