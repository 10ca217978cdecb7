<mujoco model="hard-v2-106">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.319663" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.319663 0.0144018 -0.588407 0.487564" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0144018 -0.588407 0.487564 -0.0484423 -0.616918 0.596339" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0484423 -0.616918 0.596339 -0.0531001 -0.641076 0.669732" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0484423 -0.616918 0.596339 -0.114758 -0.617294 0.643421" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0144018 -0.588407 0.487564 -0.0960724 -0.593356 0.584299" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0960724 -0.593356 0.584299 -0.191008 -0.583317 0.608762" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0960724 -0.593356 0.584299 -0.169914 -0.557451 0.651196" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0960724 -0.593356 0.584299 -0.147039 -0.558014 0.682357" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0144018 -0.588407 0.487564 -0.00277008 -0.71453 0.512905" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.00277008 -0.71453 0.512905 -0.011025 -0.81292 0.489418" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00277008 -0.71453 0.512905 0.0147776 -0.788746 0.495644" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.319663 0.082342 -0.543188 0.46316" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.082342 -0.543188 0.46316 0.124051 -0.513218 0.549239" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.124051 -0.513218 0.549239 0.155429 -0.508496 0.620761" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.124051 -0.513218 0.549239 0.148432 -0.468013 0.591078" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.082342 -0.543188 0.46316 0.174274 -0.510293 0.496629" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.174274 -0.510293 0.496629 0.255004 -0.501281 0.482631" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.174274 -0.510293 0.496629 0.228357 -0.48038 0.483998" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.319663 0.0750372 -0.475837 0.49389" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0750372 -0.475837 0.49389 0.170198 -0.483839 0.583649" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.170198 -0.483839 0.583649 0.195431 -0.449026 0.660443" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.170198 -0.483839 0.583649 0.22194 -0.441048 0.64118" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.0750372 -0.475837 0.49389 0.0743054 -0.455467 0.625159" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0743054 -0.455467 0.625159 0.127882 -0.430434 0.702221" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0743054 -0.455467 0.625159 0.122769 -0.43848 0.697607" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0743054 -0.455467 0.625159 0.0508448 -0.459225 0.710614" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.0750372 -0.475837 0.49389 0.161021 -0.383927 0.558664" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.161021 -0.383927 0.558664 0.187831 -0.342211 0.641158" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.161021 -0.383927 0.558664 0.210745 -0.301164 0.572862" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.161021 -0.383927 0.558664 0.253659 -0.343542 0.587937" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.319663 -0.0430985 -0.392242 0.590988" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0430985 -0.392242 0.590988 -0.109272 -0.281631 0.696833" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0430985 -0.392242 0.590988 -0.145816 -0.326313 0.736562" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.145816 -0.326313 0.736562 -0.152097 -0.310255 0.77906" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.145816 -0.326313 0.736562 -0.173261 -0.306541 0.758168" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0430985 -0.392242 0.590988 -0.171705 -0.315189 0.741785" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.171705 -0.315189 0.741785 -0.198226 -0.32019 0.782956" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.171705 -0.315189 0.741785 -0.179307 -0.304765 0.74916" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.319663 -0.154483 -0.565853 0.549631" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.154483 -0.565853 0.549631 -0.339656 -0.601652 0.59949" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.339656 -0.601652 0.59949 -0.428246 -0.666983 0.679863" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.339656 -0.601652 0.59949 -0.462035 -0.609664 0.573943" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.339656 -0.601652 0.59949 -0.473213 -0.662762 0.612802" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.154483 -0.565853 0.549631 -0.332152 -0.61403 0.613776" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.332152 -0.61403 0.613776 -0.447934 -0.595131 0.640194" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.332152 -0.61403 0.613776 -0.405493 -0.6552 0.717669" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.332152 -0.61403 0.613776 -0.415937 -0.664711 0.713186" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="-0.154483 -0.565853 0.549631 -0.257663 -0.531282 0.713246" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.257663 -0.531282 0.713246 -0.310075 -0.469316 0.847483" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.257663 -0.531282 0.713246 -0.303755 -0.529765 0.857077" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="-0.257663 -0.531282 0.713246 -0.361663 -0.488151 0.766743" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.003" fromto="0.0744109 -0.458404 0.606234 -0.0165255 -0.430908 0.601461" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.054719 0.0192591 0.001" pos="-0.529503 -0.623673 0.599991" quat="0.264578 0.162183 0.724523 0.615435" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0844355 0.0286361 0.001" pos="-0.049499 -0.252355 0.770708" quat="0.849836 0.279895 -0.342866 0.286149" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0850739 0.037826 0.001" pos="-0.485152 -0.693282 0.6073" quat="0.291546 0.239204 0.294471 -0.878105" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118808 0.05 0.001" pos="-0.151807 -0.7412 0.666805" quat="0.545907 -0.208127 0.119668 -0.802713" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0974185 0.0417475 0.001" pos="0.300696 -0.588807 0.455645" quat="0.886709 0.10117 0.103496 -0.439091" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0703176 0.0215251 0.001" pos="0.0701497 -0.4059 0.753112" quat="0.137371 0.442378 0.107736 0.879673" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0758004 0.0274844 0.001" pos="0.214453 -0.273155 0.584451" quat="0.725252 0.075049 -0.0105589 0.6843" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.113754 0.0484662 0.001" pos="0.212863 -0.222555 0.604392" quat="0.773826 -0.0594249 0.116531 0.619744" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104816 0.0370121 0.001" pos="-0.49402 -0.73597 0.656785" quat="0.331223 0.253859 0.0141687 -0.908651" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.11584 0.0421995 0.001" pos="-0.417752 -0.411975 0.679699" quat="0.505958 -0.07571 0.532158 0.674598" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.101344 0.0442455 0.001" pos="-0.507677 -0.652231 0.638562" quat="0.271325 -0.17798 -0.277611 -0.904233" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.078622 0.0351366 0.001" pos="-0.194938 -0.48143 0.657749" quat="0.479066 -0.121183 0.0548543 0.867642" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0715859 0.0247079 0.001" pos="-0.461495 -0.714388 0.620086" quat="0.461849 0.181185 0.307305 -0.812054" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.112864 0.047988 0.001" pos="-0.447001 -0.69215 0.500288" quat="0.393 0.431768 -0.0421166 -0.810773" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0523781 0.0182424 0.001" pos="-0.242998 -0.450758 0.821642" quat="0.884038 -0.271485 -0.276356 0.261533" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0585276 0.0251901 0.001" pos="-0.196322 -0.494634 0.623574" quat="0.55759 -0.0975757 0.196789 0.800529" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0741086 0.0330371 0.001" pos="-0.113428 -0.507285 0.680986" quat="0.696732 0.416427 -0.101734 0.575156" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0554624 0.0214085 0.001" pos="-0.471877 -0.636439 0.70331" quat="0.159579 -0.0589625 0.290594 0.941601" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0798402 0.0271639 0.001" pos="-0.342523 -0.660584 0.780479" quat="0.823947 -0.307408 -0.416849 -0.229888" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.104937 0.0406174 0.001" pos="-0.423708 -0.784635 0.65701" quat="0.63037 0.348645 -0.213799 -0.659826" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0580356 0.0176606 0.001" pos="-0.150343 -0.345094 0.659397" quat="0.0895448 -0.0756232 0.0367858 -0.992426" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0889015 0.0370373 0.001" pos="-0.393097 -0.528932 0.804896" quat="-0.00473525 -0.0370973 -0.291035 0.955981" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0638483 0.0208585 0.001" pos="-0.397874 -0.530035 0.822881" quat="0.459832 -0.242754 -0.366973 -0.771334" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108778 0.0421252 0.001" pos="0.0729905 -0.345295 0.748867" quat="0.702771 0.29757 0.0172464 0.645962" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103647 0.0429377 0.001" pos="-0.0321733 -0.906782 0.550689" quat="0.480164 -0.422004 0.140033 -0.756139" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.102362 0.0337417 0.001" pos="-0.172301 -0.518802 0.623765" quat="0.486691 -0.0249492 0.10229 0.867206" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0605535 0.0196492 0.001" pos="-0.48104 -0.615735 0.501071" quat="0.26368 0.552 0.280538 -0.73964" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0894139 0.0349918 0.001" pos="-0.391202 -0.544621 0.800814" quat="0.049924 0.0586582 -0.389234 -0.917913" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.117098 0.0484299 0.001" pos="-0.485337 -0.736723 0.656804" quat="0.400501 0.102881 0.255987 -0.873776" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.074385 0.0270277 0.001" pos="-0.157551 -0.469737 0.673068" quat="0.632716 -0.202167 -0.151756 0.731962" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.046618 0.0160507 0.001" pos="-0.111954 -0.645367 0.660315" quat="0.0665259 -0.0917956 0.217923 -0.969359" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0669867 0.028874 0.001" pos="0.269121 -0.286795 0.628608" quat="0.925152 -0.0102483 -0.368474 0.0906381" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.103002 0.0381337 0.001" pos="-0.260754 -0.648391 0.540499" quat="0.407042 0.176649 0.347269 -0.826146" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.123568 0.0441852 0.001" pos="0.149661 -0.374531 0.645164" quat="0.697436 -0.0810056 -0.248812 0.667168" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0915103 0.0403867 0.001" pos="0.203307 -0.504063 0.685562" quat="0.947123 0.0405032 0.0135792 -0.318013" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0577449 0.0200394 0.001" pos="-0.175208 -0.50287 0.608597" quat="0.51076 -0.271729 -0.086844 0.811015" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119902 0.0402809 0.001" pos="0.305582 -0.26546 0.490954" quat="0.82529 -0.106498 0.383909 0.400211" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0809316 0.0349154 0.001" pos="-0.0996702 -0.491835 0.598935" quat="0.689684 0.220227 0.21808 0.654429" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0511424 0.017563 0.001" pos="-0.309017 -0.593457 0.874121" quat="0.668947 -0.112823 -0.069237 -0.731428" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0469851 0.015 0.001" pos="-0.112293 -0.586635 0.697236" quat="0.697157 0.184001 -0.49459 0.48528" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0957326 0.0425681 0.001" pos="0.229929 -0.335858 0.607522" quat="0.732065 -0.0124618 0.196503 0.65216" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0865475 0.0283397 0.001" pos="-0.518444 -0.706454 0.692534" quat="0.39166 -0.351984 -0.281428 -0.802189" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0611953 0.019996 0.001" pos="0.265841 -0.314303 0.531847" quat="0.938104 -0.229 0.242572 0.0931577" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110566 0.0450851 0.001" pos="-0.500466 -0.608256 0.659408" quat="0.122387 -0.119408 -0.129053 0.976785" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119999 0.05 0.001" pos="-0.101951 -0.897353 0.52596" quat="0.399628 0.029858 -0.382084 -0.832717" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0547212 0.0217432 0.001" pos="0.024843 -0.828797 0.522564" quat="0.854766 -0.0418704 -0.171473 -0.488077" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0871967 0.0300065 0.001" pos="-0.487557 -0.640318 0.565801" quat="0.188039 0.395921 -0.0864753 -0.894656" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0940883 0.0356159 0.001" pos="-0.129154 -0.527592 0.703729" quat="0.551019 0.360565 -0.00973365 0.752513" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0985402 0.0363487 0.001" pos="-0.509711 -0.621378 0.692505" quat="0.158879 -0.0735339 0.154731 0.972321" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0511885 0.0155259 0.001" pos="-0.263495 -0.570805 0.889876" quat="0.866505 0.230871 -0.355997 -0.262933" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.119937 0.0465067 0.001" pos="0.222236 -0.3788 0.628184" quat="0.928856 0.210179 0.247066 0.178912" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0874613 0.0305866 0.001" pos="-0.0499016 -0.868122 0.491864" quat="0.428959 -0.0191548 0.0831596 -0.899284" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0834581 0.0361068 0.001" pos="-0.479735 -0.511775 0.681843" quat="0.548862 0.193019 -0.101571 0.806956" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0872545 0.0263873 0.001" pos="-0.4551 -0.519874 0.584898" quat="0.43132 -0.338035 -0.110085 0.829203" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0689368 0.0261034 0.001" pos="-0.0805229 -0.826934 0.469153" quat="0.273767 -0.00537502 0.570821 -0.774071" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0899423 0.027755 0.001" pos="0.27967 -0.391318 0.636226" quat="0.920675 0.231765 0.188554 0.251176" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0881223 0.0310088 0.001" pos="-0.00827575 -0.81714 0.394026" quat="0.526796 0.477101 0.395118 -0.582016" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.118986 0.049529 0.001" pos="-0.457557 -0.781905 0.597609" quat="0.644304 0.181051 -0.134444 -0.730765" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0404256 0.0174783 0.001" pos="0.11371 -0.511846 0.656384" quat="0.0524105 -0.355763 -0.0546586 -0.931503" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0881803 0.0274676 0.001" pos="-0.275886 -0.621068 0.896236" quat="0.75583 0.252525 -0.401786 -0.451132" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0565811 0.0188606 0.001" pos="-0.113892 -0.497786 0.69306" quat="0.83842 0.055056 -0.112994 0.530334" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121323 0.0463407 0.001" pos="0.0402022 -0.417559 0.635037" quat="0.313582 0.217065 -0.110992 0.917731" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0668192 0.0243544 0.001" pos="-0.119563 -0.558111 0.699712" quat="0.444601 0.522462 0.0765325 0.723537" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0638648 0.0282543 0.001" pos="0.175738 -0.434489 0.528768" quat="0.857497 0.0738416 0.35663 0.363402" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.089205 0.0299944 0.001" pos="-0.444286 -0.585471 0.485909" quat="0.141804 -0.583404 0.0205519 0.799443" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0715748 0.0271328 0.001" pos="-0.530365 -0.598157 0.619973" quat="0.0572914 0.273171 0.0354515 0.959603" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0996958 0.0311151 0.001" pos="-0.0410927 -0.198087 0.678694" quat="0.854226 0.173408 0.118973 0.475471" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0854279 0.0304167 0.001" pos="-0.512314 -0.613725 0.693349" quat="0.271031 0.089405 0.0676417 0.95602" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118414 0.05 0.001" pos="-0.353634 -0.347935 0.813297" quat="0.493848 -0.30474 -0.223773 0.783054" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0858918 0.0343026 0.001" pos="-0.224595 -0.575373 0.571629" quat="0.00430903 0.253454 -0.0179057 -0.967172" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116799 0.0499516 0.001" pos="-0.460836 -0.600687 0.783995" quat="0.490537 0.334685 -0.357363 0.720868" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0707207 0.02303 0.001" pos="0.0770112 -0.451736 0.768329" quat="0.0340364 -0.485712 0.0954839 -0.868221" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0925705 0.0336244 0.001" pos="-0.030025 -0.261327 0.752884" quat="0.8591 -0.281614 -0.421441 0.0709138" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0444858 0.015 0.001" pos="-0.407719 -0.66944 0.639197" quat="0.355542 -0.167215 0.780974 -0.485498" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0832618 0.0351977 0.001" pos="-0.451531 -0.575477 0.738352" quat="0.464531 0.0838338 -0.202601 0.857984" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.104049 0.0341146 0.001" pos="-0.362265 -0.555263 0.911216" quat="0.523334 0.0832291 -0.605862 -0.593402" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0910432 0.0282659 0.001" pos="-0.507107 -0.600505 0.639647" quat="-0.00562771 0.278599 0.124935 0.95223" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0720417 0.0315173 0.001" pos="0.0875687 -0.382695 0.710398" quat="0.743504 0.3205 -0.0170312 0.586679" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0830496 0.0313401 0.001" pos="-0.167249 -0.259096 0.626298" quat="0.107728 -0.34809 -0.415995 0.833172" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0530831 0.0234176 0.001" pos="0.174557 -0.496644 0.643734" quat="0.828881 0.151828 -0.525654 -0.116591" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115654 0.0418923 0.001" pos="0.282497 -0.232214 0.52593" quat="0.718482 -0.306831 0.0651546 0.620801" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0732693 0.0309384 0.001" pos="-0.273164 -0.446604 0.813609" quat="0.651659 0.349611 0.127222 0.661005" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0582379 0.0220349 0.001" pos="0.188958 -0.452931 0.674441" quat="0.957702 -0.228266 0.143424 -0.100653" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0430838 0.015299 0.001" pos="-0.17014 -0.565247 0.606928" quat="0.13231 -0.132404 0.056576 0.980695" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.089498 0.0355074 0.001" pos="-0.254162 -0.647069 0.555216" quat="0.317637 0.311332 -0.0686893 -0.893007" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0685861 0.0230507 0.001" pos="-0.410516 -0.458091 0.706682" quat="0.428181 -0.126327 0.64632 0.618849" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.110283 0.0400163 0.001" pos="0.205496 -0.525261 0.725139" quat="0.817779 0.381467 -0.274699 -0.332056" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0898346 0.0315217 0.001" pos="0.168734 -0.349622 0.672039" quat="0.857162 0.0433288 0.136965 0.494608" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0448471 0.0190666 0.001" pos="-0.46482 -0.602432 0.602818" quat="0.296839 0.0478361 0.26744 0.915464" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.1131 0.0403547 0.001" pos="-0.296544 -0.446295 0.843647" quat="0.669631 0.252644 -0.425035 0.554176" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0559715 0.0182459 0.001" pos="0.0718074 -0.450195 0.738036" quat="0.285437 -0.385029 -0.432562 -0.763655" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0965593 0.039149 0.001" pos="0.165275 -0.209832 0.528582" quat="0.518781 -0.1699 0.10953 0.830664" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0455639 0.0184835 0.001" pos="0.226802 -0.299248 0.566017" quat="0.726482 -0.175555 -0.0331807 0.663554" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.085303 0.0319165 0.001" pos="-0.00671178 -0.271116 0.65397" quat="0.904111 -0.0434146 -0.122806 0.406961" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0737484 0.0280455 0.001" pos="0.132187 -0.367141 0.645925" quat="0.83577 -0.00845869 0.0826079 0.542763" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0417177 0.015 0.001" pos="-0.251849 -0.311682 0.766553" quat="0.0419098 -0.15976 -0.217078 0.96208" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.070413 0.022227 0.001" pos="0.109168 -0.349629 0.722611" quat="0.437291 0.446345 0.40706 0.666224" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.050478 0.0216385 0.001" pos="0.125967 -0.492017 0.735169" quat="0.720665 0.0711756 -0.449649 -0.522869" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100792 0.0307656 0.001" pos="-0.445707 -0.483008 0.687258" quat="0.154356 -0.336549 0.331933 0.8676" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0940918 0.0351233 0.001" pos="-0.183764 -0.205722 0.71838" quat="0.669581 0.0404347 0.310795 0.673374" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0557485 0.0213837 0.001" pos="0.217017 -0.47147 0.583517" quat="0.847362 0.530239 0.0255319 -0.013154" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0735503 0.031076 0.001" pos="-0.468622 -0.72335 0.67285" quat="0.441408 0.0875773 0.35324 -0.820189" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0453111 0.0176302 0.001" pos="-0.136899 -0.561778 0.651495" quat="0.561243 -0.0380797 -0.174102 0.808235" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0825675 0.026311 0.001" pos="-0.238348 -0.285972 0.692278" quat="0.169891 -0.316947 0.0812795 0.929556" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0744312 0.0332658 0.001" pos="-0.15169 -0.484022 0.635627" quat="0.60382 0.125304 0.286299 0.733303" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0933572 0.0349984 0.001" pos="-0.100947 -0.214732 0.779547" quat="0.857722 0.0184522 0.00843298 0.513714" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.10796 0.0334094 0.001" pos="-0.476553 -0.574716 0.771026" quat="0.501631 -0.043322 -0.527941 0.683936" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0538598 0.0241871 0.001" pos="-0.141922 -0.272698 0.802237" quat="0.784379 0.216786 -0.344063 0.468375" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.105858 0.0416846 0.001" pos="-0.241414 -0.644295 0.633352" quat="0.329665 -0.048341 0.105247 -0.936967" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.108241 0.0414143 0.001" pos="0.128216 -0.348072 0.667201" quat="0.485447 0.00116279 -0.106787 0.867719" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0549466 0.0206639 0.001" pos="0.166778 -0.485509 0.710177" quat="0.887345 -0.149584 -0.0423282 -0.434111" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.041044 0.0154986 0.001" pos="-0.00479956 -0.814987 0.438142" quat="0.731953 0.104988 0.622179 -0.257131" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.116635 0.0434331 0.001" pos="0.222816 -0.353075 0.653939" quat="0.799382 -0.470724 0.0096263 0.37325" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0628905 0.0281619 0.001" pos="0.177231 -0.48817 0.708433" quat="0.833078 0.381113 -0.235212 -0.324668" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0433802 0.015 0.001" pos="-0.134417 -0.343486 0.64763" quat="0.0578222 -0.0342356 0.124855 -0.989897" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0929327 0.0318912 0.001" pos="-0.0491755 -0.273023 0.779771" quat="0.858376 -0.13163 -0.495531 0.0177142" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.124108 0.0380085 0.001" pos="-0.426081 -0.500732 0.806109" quat="0.111825 -0.00608351 0.252756 0.961027" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.109529 0.0372493 0.001" pos="-0.188538 -0.539419 0.58693" quat="0.295026 -0.277235 -0.171178 0.89822" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0527389 0.0203359 0.001" pos="-0.167427 -0.547498 0.595692" quat="0.253997 -0.180023 -0.066658 0.947963" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0563459 0.0183434 0.001" pos="-0.168222 -0.588929 0.605641" quat="0.143191 -0.323757 -0.211016 0.911126" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.049573 0.0214852 0.001" pos="-0.47256 -0.644207 0.617622" quat="0.36168 0.233071 -0.166776 -0.887159" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0680974 0.0233259 0.001" pos="-0.394497 -0.44402 0.708125" quat="0.338631 -0.371715 0.017583 0.864203" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0994054 0.0442884 0.001" pos="-0.268485 -0.367019 0.76753" quat="0.270707 -0.0271474 -0.083536 -0.958646" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0890367 0.0305843 0.001" pos="-0.462484 -0.530873 0.570041" quat="0.322781 -0.422968 -0.151067 0.83312" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.114451 0.0474138 0.001" pos="-0.340713 -0.564771 0.92938" quat="0.6061 -0.119611 -0.386796 -0.684635" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0754337 0.0256447 0.001" pos="0.263888 -0.313976 0.510345" quat="0.749635 -0.560931 0.232543 0.2633" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0777917 0.0324839 0.001" pos="0.239267 -0.547116 0.61128" quat="0.936911 0.271944 -0.00916686 -0.219457" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0567268 0.0184743 0.001" pos="0.303888 -0.385175 0.5657" quat="0.94626 -0.0384002 0.15952 -0.278694" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0473426 0.0160119 0.001" pos="-0.162528 -0.560132 0.54871" quat="0.377291 -0.315098 0.246555 0.83521" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0789093 0.0335704 0.001" pos="-0.314412 -0.620169 0.878691" quat="0.622406 0.231556 -0.425019 -0.615103" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.124176 0.044691 0.001" pos="-0.516211 -0.707111 0.629788" quat="0.414887 0.134201 -0.227072 -0.870802" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0855674 0.02777 0.001" pos="0.217671 -0.27618 0.626085" quat="0.729367 -0.0424753 -0.385028 0.56389" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.10044 0.0450244 0.001" pos="0.287677 -0.275789 0.504884" quat="0.799721 -0.20615 0.315654 0.467237" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0447441 0.0200741 0.001" pos="0.136677 -0.341385 0.666384" quat="0.142705 0.28049 -0.285341 0.905285" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.115423 0.0409514 0.001" pos="-0.335406 -0.734774 0.772283" quat="0.853168 -0.100532 -0.31651 -0.402267" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0663144 0.0283013 0.001" pos="-0.25664 -0.412327 0.870044" quat="0.752762 0.511782 0.0904066 0.40405" material="leaf"/>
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
    <body name="avocado" pos="-0.00818826 -0.388868 0.529259" quat="0.98516 0.161772 0.0573513 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184732 0.0184732 0.0211708" pos="0 0 -0.00209337" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163384 0.0163384 0.0205112" pos="0 0 0.00275293" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0212641 -0.00191348 -0.00188673 0.040978" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00191348 -0.00188673 0.040978 -0.00765393 -0.00754693 0.0606919" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00765393 -0.00754693 0.0606919 -0.0172213 -0.0169806 0.0804057" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0624162 -0.0237969 0.515067" xyaxes="-0.991456 -0.130444 0 -0.0105518 0.0802005 0.996723" fovy="69.4"/>
  </worldbody>
</mujoco>
