<mujoco model="hard-v2-261">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.289567" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.289567 -0.0749304 -0.685083 0.516401" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0749304 -0.685083 0.516401 -0.178814 -0.722159 0.67145" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.178814 -0.722159 0.67145 -0.235241 -0.793637 0.758556" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.178814 -0.722159 0.67145 -0.21436 -0.752696 0.807899" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0749304 -0.685083 0.516401 -0.219931 -0.702235 0.65705" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.219931 -0.702235 0.65705 -0.283185 -0.732264 0.798491" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.219931 -0.702235 0.65705 -0.306964 -0.766112 0.75287" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.219931 -0.702235 0.65705 -0.285929 -0.762278 0.74538" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0749304 -0.685083 0.516401 -0.205402 -0.795451 0.584447" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.205402 -0.795451 0.584447 -0.25319 -0.895786 0.665741" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.205402 -0.795451 0.584447 -0.257967 -0.867902 0.687665" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.289567 0.0415247 -0.573042 0.439442" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0415247 -0.573042 0.439442 0.0284403 -0.615258 0.539404" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0284403 -0.615258 0.539404 0.0170087 -0.66163 0.611341" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0284403 -0.615258 0.539404 0.0634943 -0.629206 0.614601" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0415247 -0.573042 0.439442 0.114931 -0.546295 0.544349" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.114931 -0.546295 0.544349 0.164536 -0.483889 0.60937" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.114931 -0.546295 0.544349 0.143323 -0.498824 0.606209" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.114931 -0.546295 0.544349 0.192416 -0.505109 0.594032" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.289567 0.10343 -0.503935 0.562619" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.10343 -0.503935 0.562619 0.118293 -0.537946 0.763399" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.118293 -0.537946 0.763399 0.108426 -0.576918 0.892783" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.118293 -0.537946 0.763399 0.198689 -0.537115 0.891968" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.10343 -0.503935 0.562619 0.251074 -0.441194 0.668393" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.251074 -0.441194 0.668393 0.392005 -0.442433 0.729047" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.251074 -0.441194 0.668393 0.296713 -0.37557 0.70619" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.289567 0.0394196 -0.4385 0.535593" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0394196 -0.4385 0.535593 0.0407233 -0.320206 0.639666" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0394196 -0.4385 0.535593 0.0700588 -0.322665 0.646935" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.289567 -0.103772 -0.538438 0.530293" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.103772 -0.538438 0.530293 -0.155433 -0.460024 0.708901" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.155433 -0.460024 0.708901 -0.220653 -0.39233 0.781966" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.155433 -0.460024 0.708901 -0.135843 -0.408605 0.835595" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.103772 -0.538438 0.530293 -0.248034 -0.520391 0.644502" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.248034 -0.520391 0.644502 -0.353682 -0.496173 0.679821" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.248034 -0.520391 0.644502 -0.294249 -0.495321 0.761407" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.103772 -0.538438 0.530293 -0.216669 -0.429455 0.656605" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.216669 -0.429455 0.656605 -0.255196 -0.365879 0.695175" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.216669 -0.429455 0.656605 -0.254061 -0.364282 0.690874" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.14477 -0.47621 0.672035 0.0362954 -0.34863 0.668396" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0612953 0.0255317 0.001" pos="-0.210024 -0.873789 0.746722" quat="0.902119 -0.0193881 -0.427907 -0.0519649" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.101036 0.0400173 0.001" pos="-0.31233 -0.696684 0.837383" quat="0.611949 0.108419 -0.548785 0.559106" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.122194 0.0384148 0.001" pos="-0.386948 -0.900412 0.649009" quat="0.0456205 0.0359674 0.229626 -0.971544" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.106255 0.0340796 0.001" pos="-0.310908 -0.775551 0.725617" quat="0.303858 0.346062 0.0447818 0.886513" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0474185 0.015074 0.001" pos="-0.234133 -0.873496 0.712223" quat="0.762109 -0.0367657 -0.646342 0.00890062" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0965459 0.0385551 0.001" pos="-0.295127 -0.73466 0.859234" quat="0.673673 0.314992 -0.500452 0.443274" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.058835 0.0197955 0.001" pos="-0.235176 -0.785833 0.757609" quat="0.824646 -0.239134 -0.239858 -0.453036" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.10455 0.0439816 0.001" pos="0.225692 -0.438769 0.50776" quat="0.841439 -0.143668 0.28632 0.435156" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0601793 0.0243137 0.001" pos="0.439767 -0.47694 0.682357" quat="0.886589 0.177809 0.286797 -0.316372" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0792178 0.030882 0.001" pos="-0.202132 -0.473644 0.760674" quat="0.880696 0.320022 -0.213419 0.276429" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.113915 0.0344181 0.001" pos="-0.254154 -0.268319 0.605992" quat="0.621277 -0.330668 0.154488 0.693403" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0485972 0.018882 0.001" pos="-0.234246 -0.741029 0.836183" quat="0.884138 0.299502 -0.35682 0.0357578" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0404717 0.0166098 0.001" pos="-0.204993 -0.802571 0.804189" quat="0.864895 0.15684 -0.476774 -0.00664446" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0832947 0.0275661 0.001" pos="0.0119483 -0.32544 0.726164" quat="-0.121408 -0.435507 0.269453 -0.850287" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.068728 0.0291334 0.001" pos="-0.296269 -0.574739 0.772697" quat="0.640147 -0.126734 -0.206319 -0.729097" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0614718 0.0271363 0.001" pos="-0.329128 -0.362416 0.676404" quat="0.0114956 -0.0951452 -0.00792456 0.995365" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.108115 0.0376666 0.001" pos="-0.380043 -0.380416 0.712421" quat="0.613422 0.129048 -0.0522897 0.777384" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.101342 0.0387392 0.001" pos="-0.346987 -0.941779 0.614534" quat="0.242062 0.195693 0.150581 -0.938315" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.10497 0.0415126 0.001" pos="0.137464 -0.445951 0.921224" quat="0.490757 0.325877 -0.0457971 0.806762" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.123926 0.0396978 0.001" pos="-0.377179 -0.397458 0.747475" quat="0.123083 -0.190255 -0.112093 -0.967517" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0839293 0.0357921 0.001" pos="0.258425 -0.512876 0.620837" quat="0.979707 -0.12126 -0.0400321 -0.154493" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0419469 0.0171569 0.001" pos="-0.36029 -0.760481 0.733698" quat="0.0552847 -0.169517 0.0290756 0.983546" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0818466 0.0340875 0.001" pos="-0.216962 -0.324878 0.768304" quat="0.786832 0.24804 -0.392623 0.406471" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0851968 0.026058 0.001" pos="0.203094 -0.631388 0.92562" quat="0.722132 -0.0225854 -0.21197 -0.658091" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0455754 0.015619 0.001" pos="-0.226184 -0.313293 0.687273" quat="0.839333 -0.187041 -0.0357514 0.509173" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0879607 0.0366303 0.001" pos="0.0352793 -0.721559 0.577226" quat="0.682712 -0.115896 0.0220593 -0.7211" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107618 0.0345381 0.001" pos="0.0407567 -0.381391 0.731897" quat="0.630987 -0.321461 -0.526677 -0.470245" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11968 0.0374812 0.001" pos="-0.366629 -0.861869 0.682493" quat="0.507132 -0.0816567 0.584542 -0.62806" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0644726 0.0195075 0.001" pos="0.0372252 -0.545534 0.859044" quat="0.0645637 0.148052 0.222028 0.961569" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111279 0.0456981 0.001" pos="0.187286 -0.341942 0.65781" quat="0.749907 -0.650379 -0.0938892 -0.0763691" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0974248 0.0324029 0.001" pos="0.153173 -0.67928 0.576112" quat="0.942492 0.19979 0.059396 -0.261275" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0854117 0.0327642 0.001" pos="-0.379383 -0.51514 0.716181" quat="0.0608373 0.0481849 -0.000696923 -0.996984" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108553 0.0431727 0.001" pos="0.473342 -0.479812 0.643885" quat="0.910561 -0.00588246 0.379547 -0.163673" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.104797 0.0466464 0.001" pos="0.434698 -0.548218 0.765126" quat="0.628455 -0.533402 0.206819 -0.527022" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0514056 0.0223377 0.001" pos="-0.208796 -0.859882 0.723553" quat="0.895142 -0.0789082 -0.433543 -0.067343" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0947181 0.0368288 0.001" pos="-0.341286 -0.588114 0.796266" quat="0.493824 -0.204415 0.027989 -0.84473" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.121823 0.0468202 0.001" pos="0.0190579 -0.486772 0.932068" quat="0.312882 0.265346 0.0960136 0.906906" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116195 0.0441559 0.001" pos="-0.123385 -0.288958 0.793017" quat="0.748349 -0.0215823 0.0854445 0.657425" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.120871 0.0440742 0.001" pos="-0.204331 -0.982729 0.65496" quat="0.814177 -0.0198693 0.0796028 -0.574791" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.103311 0.034408 0.001" pos="-0.220673 -0.266788 0.635024" quat="0.712968 -0.355851 0.0217885 0.603798" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0452629 0.0187047 0.001" pos="0.0977279 -0.590958 0.576907" quat="0.962542 -0.0135519 0.0032175 0.270775" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0413233 0.015 0.001" pos="-0.332715 -0.513693 0.617921" quat="-0.202919 0.367459 -0.517069 -0.745947" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.047142 0.0169545 0.001" pos="0.0884576 -0.494217 0.624034" quat="0.176363 0.3132 -0.0296774 0.932696" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.102225 0.0315073 0.001" pos="-0.228335 -0.808611 0.775502" quat="0.446785 0.623414 -0.129101 0.628547" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0713773 0.0314501 0.001" pos="-0.243407 -0.534602 0.818945" quat="0.779142 0.431697 -0.452707 -0.0403925" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0401651 0.016337 0.001" pos="-0.199163 -0.900923 0.653426" quat="0.780152 -0.494763 0.0829841 -0.373745" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0702213 0.0292407 0.001" pos="-0.160175 -0.709814 0.857777" quat="0.824126 0.372454 -0.180294 0.386767" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0433792 0.015 0.001" pos="-0.191729 -0.398389 0.794976" quat="0.275936 0.12006 0.0532478 0.952161" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0519012 0.0205922 0.001" pos="-0.264019 -0.712191 0.796689" quat="0.283596 -0.0649083 -0.491078 0.821098" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.091862 0.0361647 0.001" pos="0.036019 -0.261514 0.554821" quat="0.537865 -0.436252 -0.0842552 0.71644" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114688 0.044502 0.001" pos="0.451941 -0.448673 0.621725" quat="0.809515 0.427055 0.342771 -0.211703" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0662474 0.0219832 0.001" pos="-0.0889886 -0.373425 0.767942" quat="0.855779 -0.331609 -0.0726754 0.390379" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0775949 0.0299519 0.001" pos="-0.0452128 -0.297311 0.665446" quat="0.16604 0.091583 -0.327952 0.925468" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109793 0.0359266 0.001" pos="0.284725 -0.585121 0.615113" quat="0.931799 -0.0893452 -0.0618334 -0.346329" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0482117 0.0178811 0.001" pos="0.165116 -0.510308 0.938336" quat="0.358001 0.326 -0.265228 0.833795" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0858504 0.0352073 0.001" pos="-0.278281 -0.368557 0.793312" quat="0.238271 -0.573389 -0.280943 -0.731794" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0658283 0.0224264 0.001" pos="-0.236346 -0.330252 0.62451" quat="0.662529 -0.265382 0.213832 0.667011" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.102275 0.0322185 0.001" pos="0.230537 -0.412635 0.543642" quat="0.883809 -0.0165884 0.310509 0.349557" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0543081 0.0165711 0.001" pos="-0.241801 -0.776611 0.767946" quat="0.852063 -0.108891 -0.384507 -0.338063" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0671733 0.0288623 0.001" pos="-0.212274 -0.355615 0.751974" quat="0.649093 0.511362 -0.259498 0.499849" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0631923 0.0272893 0.001" pos="-0.348042 -0.772673 0.781917" quat="0.27729 0.0915525 0.0672178 -0.954049" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100036 0.0443165 0.001" pos="0.191952 -0.645711 0.909082" quat="0.636797 -0.348565 0.113148 -0.678373" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.124511 0.05 0.001" pos="0.209909 -0.567313 0.695702" quat="0.805322 -0.271963 -0.348192 -0.39529" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.104131 0.0426622 0.001" pos="-0.401098 -0.745493 0.720583" quat="0.0734407 -0.101229 0.0323463 0.991621" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0802548 0.0265069 0.001" pos="0.0620049 -0.241425 0.590533" quat="0.728062 -0.285718 0.113809 0.612649" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.063483 0.0246452 0.001" pos="0.365943 -0.398928 0.6529" quat="0.820763 0.372296 0.407302 0.147814" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.11661 0.0393305 0.001" pos="-0.309284 -0.475467 0.794122" quat="0.25997 -0.10097 -0.179712 -0.943358" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.117881 0.0374545 0.001" pos="-0.277455 -0.990117 0.639282" quat="0.644775 0.104568 0.162409 -0.739563" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0449929 0.0172087 0.001" pos="0.0575851 -0.272578 0.608247" quat="0.798653 -0.0530296 0.279971 0.530054" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0651651 0.0223599 0.001" pos="-0.338602 -0.427801 0.660789" quat="0.59392 0.104664 0.205999 0.770629" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0962112 0.0408508 0.001" pos="-0.313473 -0.715618 0.787398" quat="0.14408 -0.00510032 -0.289127 0.946372" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0744741 0.0308981 0.001" pos="0.237194 -0.495911 0.52232" quat="0.800584 -0.466011 0.250293 0.281518" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.105251 0.0363064 0.001" pos="0.219638 -0.557214 0.921912" quat="0.962266 -0.175735 -0.206292 0.0245925" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.124625 0.05 0.001" pos="0.190907 -0.641507 0.568201" quat="0.978256 -0.171351 0.110538 -0.0379009" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0684314 0.0284746 0.001" pos="0.253535 -0.567643 0.838594" quat="0.950543 -0.208955 0.170902 -0.153616" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0695853 0.0296334 0.001" pos="-0.307619 -0.331437 0.639638" quat="0.0349282 -0.426371 -0.440337 0.789361" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0702711 0.0259384 0.001" pos="-0.207667 -0.447098 0.847997" quat="0.123523 -0.309382 0.0819832 -0.93931" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0497937 0.0196571 0.001" pos="-0.206458 -0.894402 0.708342" quat="0.901719 0.215519 -0.309934 -0.210702" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0700204 0.0217634 0.001" pos="0.173511 -0.463033 0.535432" quat="0.855922 -0.185758 0.15943 0.455492" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0548625 0.0246753 0.001" pos="0.0957305 -0.321284 0.682722" quat="0.943838 0.0534031 -0.325903 0.0102684" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0816046 0.0346745 0.001" pos="-0.348873 -0.701165 0.806941" quat="0.412049 0.306928 -0.095105 0.852623" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0931983 0.0406135 0.001" pos="0.151745 -0.405003 0.610368" quat="0.939592 -0.295412 -0.153069 -0.0804298" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0944116 0.0325682 0.001" pos="0.445617 -0.536254 0.71189" quat="0.787846 -0.352564 0.285815 -0.416302" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0502639 0.0215486 0.001" pos="0.139184 -0.507178 0.857424" quat="0.697243 0.455934 -0.0330464 0.552164" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.113873 0.0465691 0.001" pos="-0.357909 -0.417172 0.688098" quat="0.0390462 -0.0776481 0.136542 -0.986814" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110748 0.038967 0.001" pos="0.111774 -0.542306 0.975018" quat="0.140895 -0.419294 -0.241981 -0.863589" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.094289 0.0417944 0.001" pos="0.414657 -0.407017 0.829926" quat="0.683255 0.369861 -0.423122 0.46619" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.096301 0.043279 0.001" pos="0.324221 -0.350374 0.607276" quat="0.842808 -0.136482 0.363299 0.372909" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0703194 0.0286688 0.001" pos="0.112103 -0.327253 0.677287" quat="0.944287 -0.165159 -0.283011 -0.0308087" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0825728 0.0269012 0.001" pos="0.0684147 -0.543466 0.660913" quat="0.527433 0.49702 0.177463 0.665802" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0987755 0.0413812 0.001" pos="0.202091 -0.599721 0.629991" quat="0.739767 0.46813 -0.472379 -0.10226" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0794698 0.0340984 0.001" pos="-0.128687 -0.481313 0.895486" quat="0.451014 -0.578328 0.147963 -0.663499" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.106618 0.0479236 0.001" pos="-0.364705 -0.833027 0.685547" quat="0.21575 0.359981 -0.293148 -0.859028" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0559505 0.02384 0.001" pos="-0.377443 -0.433281 0.65715" quat="0.571278 0.0787105 0.379351 0.72356" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.100561 0.0303323 0.001" pos="-0.213073 -0.571325 0.781103" quat="0.734498 -0.463676 -0.151353 -0.471814" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.109817 0.0351143 0.001" pos="-0.258976 -0.635209 0.873147" quat="0.771776 -0.0366039 -0.410466 0.484293" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0477087 0.015 0.001" pos="-0.265117 -0.45247 0.672038" quat="0.655199 -0.129449 -0.161098 0.726639" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103334 0.0427194 0.001" pos="-0.148592 -0.759192 0.750078" quat="0.921799 -0.0359259 -0.296537 -0.247109" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0955854 0.0315603 0.001" pos="0.0917427 -0.45843 0.859725" quat="0.599867 0.182343 -0.210933 0.749945" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.122542 0.0407937 0.001" pos="-0.13743 -0.295974 0.764875" quat="0.835949 0.0570119 -0.0231364 0.545348" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0669252 0.0263336 0.001" pos="0.197603 -0.565509 0.632603" quat="0.554941 -0.645222 -0.0378057 -0.523736" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0811364 0.0255892 0.001" pos="-0.307781 -0.838081 0.71378" quat="0.249809 0.245598 0.0114382 -0.936561" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11946 0.0379753 0.001" pos="-0.160436 -0.656325 0.884609" quat="0.827624 -0.124733 -0.400818 0.372593" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0590228 0.0250388 0.001" pos="-0.226065 -0.828123 0.688979" quat="0.53961 0.330649 -0.0638139 -0.771635" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0770844 0.0235618 0.001" pos="-0.331095 -0.868878 0.697181" quat="0.177228 0.157243 -0.364363 0.900613" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0960877 0.0347303 0.001" pos="0.125813 -0.688354 0.544052" quat="0.933702 -0.101902 0.140622 -0.313117" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0700541 0.021266 0.001" pos="-0.319306 -0.868387 0.704953" quat="0.187591 0.238969 -0.220731 0.926812" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0740055 0.0229208 0.001" pos="-0.3116 -0.846663 0.721333" quat="0.644779 -0.162436 0.3821 -0.641774" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0978094 0.0388049 0.001" pos="0.0668028 -0.73607 0.594041" quat="0.75352 -0.0104511 -0.0215103 -0.65699" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0764399 0.0275807 0.001" pos="-0.293012 -0.776566 0.63318" quat="0.399321 0.240205 0.121619 -0.876386" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0909894 0.0368277 0.001" pos="-0.0977876 -0.317522 0.80446" quat="0.824408 -0.0977397 0.0363084 0.556309" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.060314 0.0181852 0.001" pos="-0.338257 -0.781479 0.783754" quat="0.343101 0.129095 -0.0640713 -0.928176" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0841765 0.0274766 0.001" pos="-0.263464 -0.737829 0.838833" quat="0.760957 0.184937 -0.547448 0.29503" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0423272 0.0170952 0.001" pos="-0.269454 -0.786565 0.810708" quat="0.766348 -0.180179 0.00592881 -0.616613" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0597515 0.0232493 0.001" pos="-0.240321 -0.939383 0.674746" quat="0.772699 0.144792 -0.0039804 -0.618026" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0986091 0.0353271 0.001" pos="0.398462 -0.454638 0.615886" quat="0.902563 -0.1483 0.404192 0.00389564" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.075278 0.0250921 0.001" pos="0.372372 -0.363165 0.660234" quat="0.94866 -0.163432 0.240044 0.12535" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.11862 0.0440207 0.001" pos="-0.0827689 -0.313471 0.614718" quat="0.196901 0.0304941 -0.105213 0.974284" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0500764 0.0171673 0.001" pos="0.115232 -0.521533 0.923561" quat="0.629263 0.391441 -0.0228151 0.67103" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.094683 0.0336255 0.001" pos="-0.299224 -0.684505 0.809015" quat="0.558317 0.237241 -0.398382 0.687961" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0519768 0.0211922 0.001" pos="-0.289225 -0.780101 0.726758" quat="0.024788 0.102863 0.162258 -0.981059" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0588011 0.0205628 0.001" pos="0.212142 -0.515939 0.60271" quat="0.944077 -0.320113 -0.0118853 -0.0781312" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0659727 0.0266032 0.001" pos="0.0204114 -0.690075 0.640188" quat="0.430362 -0.267119 0.0543473 -0.860513" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.100795 0.0311152 0.001" pos="-0.110142 -0.328616 0.746655" quat="0.77863 0.225989 0.260358 0.524289" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.105769 0.040406 0.001" pos="-0.0641584 -0.260712 0.63292" quat="0.249122 0.0609531 0.334023 0.907002" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0943764 0.0339138 0.001" pos="0.236248 -0.290228 0.704479" quat="0.478148 -0.163048 -0.312693 0.804371" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0637765 0.0225643 0.001" pos="-0.253794 -0.686829 0.791625" quat="0.394593 0.175543 0.0477422 0.900667" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.123336 0.0457683 0.001" pos="0.0858108 -0.497334 0.607036" quat="0.813896 -0.0831575 -0.252903 0.516429" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0775837 0.029859 0.001" pos="0.0409125 -0.714205 0.595783" quat="0.674657 -0.081736 -0.026992 -0.733095" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.113865 0.0382636 0.001" pos="0.0252434 -0.362849 0.752138" quat="0.305694 -0.49802 -0.272662 -0.764319" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.122589 0.0405211 0.001" pos="-0.272507 -0.649126 0.800521" quat="0.561045 0.303151 -0.373502 0.673665" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0877043 0.0344682 0.001" pos="0.13252 -0.324354 0.669439" quat="0.972511 -0.0446064 -0.222925 0.0503637" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.097231 0.0412215 0.001" pos="0.13226 -0.577338 0.969253" quat="0.3401 -0.329729 -0.30814 -0.825021" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.116666 0.0492984 0.001" pos="-0.0179919 -0.23813 0.612672" quat="0.396772 0.151548 0.484738 0.764614" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0714256 0.023021 0.001" pos="-0.151622 -0.426732 0.816759" quat="0.780453 0.221393 -0.541921 0.219546" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0414805 0.015 0.001" pos="-0.328905 -0.755518 0.696595" quat="0.0913861 0.239947 0.0252343 -0.966146" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.047897 0.0153183 0.001" pos="0.115136 -0.313592 0.606152" quat="0.861848 0.402995 0.257552 0.168759" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0441075 0.0174289 0.001" pos="0.294387 -0.327376 0.672049" quat="0.672754 -0.166515 0.263178 0.671127" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0486603 0.0200621 0.001" pos="-0.0114168 -0.284812 0.630651" quat="0.242163 -0.178435 -0.358708 0.883655" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0901208 0.0382862 0.001" pos="-0.181152 -0.502699 0.846052" quat="0.543858 -0.179051 -0.365311 -0.733967" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.123384 0.0433639 0.001" pos="0.043217 -0.698735 0.885141" quat="0.489988 -0.15589 0.310693 -0.799425" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0643112 -0.323808 0.3" quat="0.976341 0 0 -0.216235" material="board"/>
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
    <body name="avocado" pos="0.0456888 -0.363808 0.550508" quat="0.999983 0.00484174 -0.00325751 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0221393 0.0221393 0.0266153" pos="0 0 -0.00309784" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.019175 0.019175 0.0256393" pos="0 0 0.00407388" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0277132 -0.000958403 0.00181332 0.0577399" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000958403 0.00181332 0.0577399 -0.00383361 0.00725328 0.0877666" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00383361 0.00725328 0.0877666 -0.00862563 0.0163199 0.117793" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0873938 -0.0371624 0.55497" xyaxes="-0.996483 0.0837994 0 0.00319298 0.0379686 0.999274" fovy="69.4"/>
  </worldbody>
</mujoco>
