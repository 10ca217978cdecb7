<mujoco model="hard-v1-145">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.272894" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.272894 0.036525 -0.638479 0.425358" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.036525 -0.638479 0.425358 0.0408568 -0.788044 0.481119" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0408568 -0.788044 0.481119 0.0366117 -0.862323 0.574047" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0408568 -0.788044 0.481119 0.101236 -0.881259 0.495009" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0408568 -0.788044 0.481119 0.0196367 -0.858226 0.555651" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.036525 -0.638479 0.425358 0.0643283 -0.626765 0.555876" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0643283 -0.626765 0.555876 0.0738074 -0.648809 0.649022" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0643283 -0.626765 0.555876 0.106385 -0.641006 0.626826" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0643283 -0.626765 0.555876 0.119699 -0.649271 0.643969" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.036525 -0.638479 0.425358 0.0284913 -0.712283 0.564469" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0284913 -0.712283 0.564469 -0.00870107 -0.789911 0.639796" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0284913 -0.712283 0.564469 0.0848337 -0.759229 0.651861" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0284913 -0.712283 0.564469 0.0565854 -0.71508 0.669339" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.272894 0.0830519 -0.543072 0.441" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0830519 -0.543072 0.441 0.103376 -0.51457 0.55435" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.103376 -0.51457 0.55435 0.113263 -0.461567 0.606863" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.103376 -0.51457 0.55435 0.10733 -0.464643 0.608651" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.103376 -0.51457 0.55435 0.0895091 -0.500817 0.63296" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0830519 -0.543072 0.441 0.105374 -0.499377 0.553947" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.105374 -0.499377 0.553947 0.0945685 -0.47417 0.647089" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.105374 -0.499377 0.553947 0.107408 -0.490755 0.633542" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0830519 -0.543072 0.441 0.177896 -0.488358 0.534425" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.177896 -0.488358 0.534425 0.212986 -0.414881 0.593933" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.177896 -0.488358 0.534425 0.197944 -0.430309 0.626019" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.177896 -0.488358 0.534425 0.213248 -0.407437 0.574692" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.272894 -0.0129083 -0.464363 0.442492" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0129083 -0.464363 0.442492 -0.0738753 -0.476883 0.567212" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0738753 -0.476883 0.567212 -0.127391 -0.516012 0.638426" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0738753 -0.476883 0.567212 -0.0922343 -0.500173 0.665558" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0738753 -0.476883 0.567212 -0.0720782 -0.498377 0.664768" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0129083 -0.464363 0.442492 0.0163699 -0.397599 0.518218" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0163699 -0.397599 0.518218 0.0560368 -0.351186 0.550185" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.0163699 -0.397599 0.518218 0.0455669 -0.37275 0.589329" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0129083 -0.464363 0.442492 0.00812171 -0.434769 0.544154" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.00812171 -0.434769 0.544154 0.00753929 -0.436503 0.617298" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.00812171 -0.434769 0.544154 0.00520916 -0.380405 0.600942" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.00812171 -0.434769 0.544154 -0.0133783 -0.427039 0.607251" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.272894 -0.141568 -0.574922 0.514323" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.141568 -0.574922 0.514323 -0.164645 -0.542748 0.70141" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.164645 -0.542748 0.70141 -0.188565 -0.467561 0.794829" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.164645 -0.542748 0.70141 -0.130008 -0.499988 0.807993" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.141568 -0.574922 0.514323 -0.312895 -0.562666 0.610085" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.312895 -0.562666 0.610085 -0.437802 -0.613851 0.656777" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.312895 -0.562666 0.610085 -0.436908 -0.594107 0.634228" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="-0.141568 -0.574922 0.514323 -0.316858 -0.649415 0.595339" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.316858 -0.649415 0.595339 -0.392355 -0.7322 0.694912" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.316858 -0.649415 0.595339 -0.439543 -0.630021 0.693307" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="-0.316858 -0.649415 0.595339 -0.426982 -0.630139 0.687562" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.145129 -0.518655 0.761465 0.0304864 -0.393633 0.654235" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0708943 0.0255561 0.001" pos="0.086408 -0.582007 0.64895" quat="0.626634 -0.262075 -0.0281295 -0.733386" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0702673 0.0304645 0.001" pos="0.143587 -0.761869 0.592438" quat="0.908521 0.360115 0.127746 -0.169079" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0737169 0.0270711 0.001" pos="-0.0568241 -0.889431 0.529394" quat="0.206356 0.130562 -0.0561756 -0.968099" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0679044 0.0228926 0.001" pos="-0.0555959 -0.57961 0.666401" quat="0.697815 -0.335351 0.26263 -0.575864" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0746513 0.0283557 0.001" pos="0.0958164 -0.830092 0.603784" quat="0.721033 0.338205 -0.0671212 -0.601019" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0993346 0.0329884 0.001" pos="-0.507902 -0.632826 0.568469" quat="0.156877 0.410896 0.136925 -0.887584" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0485339 0.015 0.001" pos="-0.459357 -0.607202 0.601571" quat="0.0956735 0.398963 0.179147 -0.894193" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118045 0.0498438 0.001" pos="0.0440447 -0.997194 0.463555" quat="0.528526 0.0756807 0.103495 -0.839179" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.113186 0.0424908 0.001" pos="0.0575292 -0.248716 0.476665" quat="0.709458 -0.132376 0.26806 0.638193" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0824405 0.0333928 0.001" pos="-0.434898 -0.562526 0.617145" quat="0.346737 -0.33709 -0.329181 0.811038" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0777919 0.0247555 0.001" pos="0.155512 -0.409189 0.557934" quat="0.869006 -0.10489 0.15575 0.457788" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.107009 0.0375288 0.001" pos="0.116807 -0.355743 0.612282" quat="0.350302 0.145482 -0.0145119 0.925156" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115467 0.0482388 0.001" pos="-0.45067 -0.748775 0.69984" quat="0.463642 -0.287627 0.201676 -0.813409" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0677347 0.0277306 0.001" pos="0.0309822 -0.484856 0.639692" quat="0.858715 -0.0540995 -0.297135 -0.413995" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.102252 0.034151 0.001" pos="-0.505658 -0.576898 0.540819" quat="0.233238 -0.390418 0.310667 0.834662" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0401125 0.015 0.001" pos="0.220541 -0.387523 0.549393" quat="0.629011 -0.485501 0.0044071 0.607136" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0606812 0.0232712 0.001" pos="0.0657763 -0.642443 0.673578" quat="0.742278 0.18646 -0.00188277 0.643625" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0956845 0.0428696 0.001" pos="0.245254 -0.348457 0.516839" quat="0.821303 0.00623871 0.367852 0.436014" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.124231 0.0376173 0.001" pos="-0.0618531 -0.321338 0.653451" quat="0.500414 0.0197012 -0.226563 0.835385" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0762071 0.0264091 0.001" pos="-0.437069 -0.670602 0.593621" quat="0.477675 0.334063 0.0283662 -0.812049" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119608 0.038325 0.001" pos="-0.515092 -0.517667 0.705488" quat="0.421478 0.0749297 -0.507198 0.747992" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0670262 0.028864 0.001" pos="-0.459104 -0.535035 0.595068" quat="0.356923 -0.181297 0.0942849 0.911508" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0624505 0.0188042 0.001" pos="0.209718 -0.390364 0.501503" quat="0.749638 -0.125533 0.390613 0.519332" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0689441 0.0308531 0.001" pos="-0.0847301 -0.559874 0.845545" quat="0.720794 0.500145 -0.44125 -0.188704" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0849785 0.0257983 0.001" pos="0.130722 -0.875665 0.587826" quat="0.982802 0.0431993 -0.139385 -0.11316" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0837806 0.0348095 0.001" pos="0.0451177 -0.920824 0.437535" quat="0.421579 0.406101 -0.147111 -0.797315" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.114875 0.0350689 0.001" pos="0.0593246 -0.594548 0.741271" quat="0.208647 0.492066 0.0555989 0.843354" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0842816 0.0355757 0.001" pos="0.183215 -0.510227 0.649604" quat="0.971723 -0.0580631 -0.225786 -0.037462" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0577928 0.0236987 0.001" pos="-0.157956 -0.495238 0.632759" quat="0.0283497 -0.0248116 -0.0922993 -0.995018" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0976553 0.0361046 0.001" pos="0.0548713 -0.462972 0.654947" quat="0.686075 -0.272564 -0.179252 -0.650292" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0660923 0.0264206 0.001" pos="-0.46502 -0.568527 0.602225" quat="0.319374 -0.109973 0.530123 0.777738" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.104581 0.031465 0.001" pos="0.16702 -0.79328 0.473769" quat="0.982791 0.179306 0.041191 0.0165357" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0723304 0.0300647 0.001" pos="9.86053e-05 -0.691029 0.669298" quat="0.237598 -0.146752 0.101192 -0.954867" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0499858 0.0191337 0.001" pos="-0.428265 -0.763315 0.653717" quat="0.348274 0.250101 0.115704 -0.895973" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0952683 0.0386172 0.001" pos="-0.459949 -0.552932 0.624192" quat="0.41773 -0.208381 -0.019004 0.884148" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0955595 0.0360635 0.001" pos="0.168095 -0.336523 0.583622" quat="0.604454 -0.126276 0.0297937 0.786004" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.109181 0.0337981 0.001" pos="-0.131112 -0.797211 0.62812" quat="0.0281946 0.0463965 -0.23124 -0.971381" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101341 0.0399701 0.001" pos="0.205769 -0.643741 0.569464" quat="0.697887 -0.699436 0.121888 0.0942723" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.121034 0.0435553 0.001" pos="0.153807 -0.831125 0.566333" quat="0.779413 0.462647 0.0174317 -0.422102" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100776 0.031418 0.001" pos="-0.0378371 -0.662405 0.695773" quat="0.288072 0.212394 -0.186649 0.914913" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0710827 0.0268602 0.001" pos="0.0521661 -0.677539 0.678071" quat="0.182888 -0.408842 0.0962832 -0.888892" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0839726 0.0335211 0.001" pos="0.118859 -0.571999 0.640555" quat="0.724353 -0.251131 -0.15437 -0.62323" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0544927 0.023947 0.001" pos="-0.413198 -0.698273 0.662135" quat="0.502679 0.120104 -0.373336 -0.770396" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124396 0.05 0.001" pos="-0.0489189 -0.391234 0.775922" quat="0.888624 -0.0347186 0.11213 0.443361" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0523154 0.0166535 0.001" pos="0.111766 -0.416767 0.560145" quat="0.653869 -0.283848 0.0716175 0.697679" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0619752 0.0246357 0.001" pos="0.149581 -0.426882 0.601838" quat="0.375304 0.324472 -0.230849 0.837003" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0961075 0.0300304 0.001" pos="0.0194215 -0.610982 0.643323" quat="0.626569 0.132939 -0.113747 0.759474" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0971294 0.0388489 0.001" pos="0.00275899 -0.814691 0.688011" quat="0.342007 -0.286124 -0.0166058 -0.894924" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0775771 0.0251794 0.001" pos="0.104102 -0.939529 0.56689" quat="0.696978 -0.172344 -0.419696 -0.555315" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0463217 0.0207491 0.001" pos="0.0954499 -0.431286 0.64125" quat="0.61783 -0.144712 -0.280351 0.720241" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0550746 0.0220339 0.001" pos="-0.496103 -0.620221 0.653116" quat="-0.0634768 -0.303975 -0.40921 0.857973" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0858806 0.0348814 0.001" pos="-0.075526 -0.851742 0.54635" quat="0.0527063 -0.0341144 -0.109218 -0.992033" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0766712 0.0256908 0.001" pos="-0.440233 -0.674467 0.652724" quat="0.570403 -0.210084 0.0758979 -0.790408" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0661994 0.0265657 0.001" pos="-0.469112 -0.562908 0.665965" quat="0.435074 0.270174 0.640337 0.572437" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118942 0.0439332 0.001" pos="-0.0454594 -0.397695 0.738022" quat="0.820716 0.0321577 -0.310853 0.478291" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.107788 0.0457949 0.001" pos="-0.131229 -0.377995 0.794092" quat="0.679337 -0.18311 -0.106069 0.702653" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.102499 0.0423761 0.001" pos="-0.324987 -0.753775 0.781916" quat="0.697042 -0.519677 -0.29249 -0.398144" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0596539 0.0254942 0.001" pos="0.0494536 -0.642207 0.643314" quat="0.703526 0.201154 0.00131826 0.681605" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0713584 0.0214786 0.001" pos="-0.480848 -0.620976 0.62532" quat="0.184332 -0.23904 0.380954 0.873931" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0782645 0.0295039 0.001" pos="0.0918088 -0.947337 0.560148" quat="0.534994 -0.404029 -0.0972351 -0.735586" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0879402 0.0357808 0.001" pos="-0.0168811 -0.899927 0.48884" quat="0.464539 0.111791 0.121641 -0.870006" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0943743 0.0304893 0.001" pos="-0.0276763 -0.673748 0.675484" quat="0.0120727 -0.197561 0.564655 -0.801242" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.110446 0.0416666 0.001" pos="-0.395655 -0.716399 0.663597" quat="0.677572 -0.113914 -0.026129 -0.726111" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0418253 0.0178544 0.001" pos="-0.166229 -0.458118 0.820801" quat="0.424383 0.0345302 -0.19363 0.883863" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0866029 0.0325142 0.001" pos="0.203518 -0.464002 0.652782" quat="0.981967 0.0933415 -0.0829263 0.141956" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0836543 0.0342501 0.001" pos="0.148255 -0.569968 0.661333" quat="0.782741 -0.408198 -0.0753418 -0.463697" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0650952 0.029249 0.001" pos="0.12135 -0.702362 0.613628" quat="0.990563 -0.117125 0.00114183 0.0711762" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0459703 0.015 0.001" pos="0.0251009 -0.783156 0.595845" quat="0.569004 0.125955 -0.261172 -0.769518" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.102315 0.0322296 0.001" pos="0.131585 -0.393807 0.623796" quat="0.830964 -0.387994 -0.251623 -0.309266" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0558046 0.022803 0.001" pos="0.0898389 -0.840232 0.608205" quat="0.847741 -0.391885 -0.353284 -0.054324" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.114841 0.0438122 0.001" pos="-0.46588 -0.802619 0.618668" quat="0.42202 0.131648 0.374479 -0.815067" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100654 0.0417859 0.001" pos="0.29273 -0.44654 0.671486" quat="0.917761 0.0496783 -0.372306 -0.12898" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120271 0.0481108 0.001" pos="-0.50727 -0.559479 0.759325" quat="0.29797 0.39299 -0.139634 0.858647" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118428 0.042139 0.001" pos="0.195866 -0.452099 0.708894" quat="0.455627 -0.516319 -0.411961 -0.596747" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0756995 0.0332899 0.001" pos="-0.43605 -0.69976 0.650442" quat="0.492885 -0.456593 0.517525 -0.529864" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0934344 0.0344269 0.001" pos="-0.0644078 -0.51341 0.619216" quat="0.331834 -0.239441 0.293814 -0.863844" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0945432 0.0320647 0.001" pos="-0.48465 -0.51027 0.609006" quat="0.390491 0.050278 0.341358 0.853501" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0709006 0.0248998 0.001" pos="0.0424072 -0.828946 0.678664" quat="0.496909 -0.0782939 -0.18081 -0.845138" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0678945 0.0301331 0.001" pos="0.0252031 -0.358092 0.622116" quat="0.833519 0.11504 -0.12197 0.526436" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0497525 0.0179714 0.001" pos="0.0917019 -0.431084 0.618195" quat="0.619045 -0.0180148 -0.135619 0.773348" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0958274 0.0341619 0.001" pos="-0.491113 -0.751434 0.64978" quat="0.0850263 0.206827 -0.0428119 -0.973735" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0702078 0.0299426 0.001" pos="-0.00606995 -0.657641 0.663749" quat="0.297925 0.337343 0.212405 0.867366" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.102781 0.0390955 0.001" pos="-0.0977529 -0.507523 0.616114" quat="0.308694 -0.204237 0.39016 -0.843072" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0821317 0.034425 0.001" pos="0.0764271 -0.454305 0.624698" quat="0.745113 -0.355985 -0.0513967 -0.56164" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0793959 0.0310826 0.001" pos="0.252676 -0.385637 0.517799" quat="0.841604 -0.267348 0.204919 0.422179" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0817582 0.0358028 0.001" pos="0.0443671 -0.627931 0.696608" quat="0.0767401 0.44088 -0.0183022 0.894092" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0483383 0.0181767 0.001" pos="-0.0970483 -0.520546 0.693838" quat="0.836511 0.199437 -0.504451 0.077481" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117745 0.05 0.001" pos="0.11798 -0.327124 0.571524" quat="0.417553 0.00558297 -0.0499172 0.907263" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0997475 0.0406849 0.001" pos="0.0343729 -0.875316 0.58593" quat="0.7559 0.281941 -0.0084941 -0.590807" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0993866 0.037462 0.001" pos="0.253911 -0.344087 0.490487" quat="0.80758 0.181643 0.501764 0.251105" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0770073 0.0297839 0.001" pos="-0.496453 -0.657416 0.637779" quat="0.238708 0.163359 0.402975 -0.868299" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0732569 0.0242295 0.001" pos="0.201498 -0.366795 0.502962" quat="0.678031 -0.185305 0.324503 0.632957" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.12196 0.043477 0.001" pos="-0.245623 -0.440256 0.823422" quat="0.301163 0.165913 -0.083547 0.935304" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0454281 0.0191615 0.001" pos="0.0998099 -0.353753 0.513346" quat="0.929468 0.254214 0.267042 -0.0123658" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0768837 0.0253959 0.001" pos="-0.0212632 -0.55251 0.691376" quat="0.922639 -0.186914 -0.0861979 -0.326143" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104649 0.0337706 0.001" pos="-0.487446 -0.600047 0.591194" quat="0.203035 -0.271639 0.127941 0.931998" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0948869 0.0292466 0.001" pos="-0.427249 -0.526575 0.709499" quat="0.674388 -0.0135022 -0.216539 0.705782" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.120172 0.0478708 0.001" pos="-0.237514 -0.446196 0.627683" quat="0.17667 0.161768 0.633169 0.736014" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0540184 0.0231912 0.001" pos="0.120864 -0.782895 0.59955" quat="0.902735 0.235705 0.145793 -0.329024" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.087435 0.0272035 0.001" pos="-0.0030191 -0.485865 0.59448" quat="0.110498 0.00739386 -0.0855759 0.990158" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0591487 0.0245379 0.001" pos="-0.19705 -0.482351 0.822012" quat="0.0757316 0.294551 0.364252 0.880241" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.123403 0.05 0.001" pos="-0.0364222 -0.627235 0.707849" quat="0.365896 0.234991 -0.0592429 0.898548" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.108555 0.0467126 0.001" pos="0.0160327 -0.793704 0.65071" quat="0.509031 0.452112 -0.322875 0.657445" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0986158 0.0436084 0.001" pos="-0.361662 -0.658541 0.75552" quat="0.618184 -0.439689 -0.459746 -0.461688" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.124619 0.0488492 0.001" pos="0.198605 -0.750798 0.596795" quat="0.897569 -0.00152966 0.148056 -0.415268" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.117202 0.0366267 0.001" pos="-0.405522 -0.852914 0.642641" quat="0.587359 0.324363 -0.0710118 -0.738075" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0735362 0.0284653 0.001" pos="0.0510549 -0.456288 0.660463" quat="0.920739 0.126962 -0.344566 -0.131885" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0686921 0.0242633 0.001" pos="-0.49172 -0.67187 0.64918" quat="0.298959 0.134546 0.256834 -0.909152" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0944368 0.0365956 0.001" pos="0.0229977 -0.311205 0.643538" quat="0.483983 0.358839 -0.386938 0.69805" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.114146 0.0468538 0.001" pos="-0.509642 -0.718246 0.652477" quat="0.377892 0.0350587 0.195913 -0.904205" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0654871 0.0227703 0.001" pos="0.149773 -0.723477 0.631244" quat="0.96013 -0.222209 -0.0152585 0.168938" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0406931 0.0171774 0.001" pos="-0.406937 -0.567836 0.667991" quat="0.208083 0.430757 -0.18509 0.858424" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0462547 0.0197487 0.001" pos="-0.168288 -0.435468 0.744186" quat="0.761495 0.150714 0.32683 0.539067" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0674163 0.0219833 0.001" pos="-0.471204 -0.598791 0.588768" quat="0.098195 -0.37884 0.150141 0.907907" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.116575 0.0466478 0.001" pos="0.24053 -0.658029 0.597094" quat="0.977077 0.13824 0.149826 -0.0613402" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0792761 0.0280752 0.001" pos="0.0448433 -0.840243 0.649134" quat="0.53924 -0.208289 0.199394 -0.791251" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.064739 0.0255345 0.001" pos="0.157873 -0.408242 0.640625" quat="0.0905084 0.441793 0.145889 0.880536" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0951092 0.0364944 0.001" pos="-0.478566 -0.66437 0.560393" quat="0.389554 0.39885 0.010788 -0.830091" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0549521 0.0187193 0.001" pos="-0.454452 -0.67493 0.627022" quat="0.583156 0.202295 0.0937314 -0.781166" material="leaf"/>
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
    <body name="avocado" pos="-0.00129048 -0.376413 0.566301" quat="0.996364 -0.0136537 0.0841024 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216407 0.0216407 0.0253701" pos="0 0 -0.0047898" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0172269 0.0172269 0.023861" pos="0 0 0.00629891" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0281599 0.00184775 -0.00218665 0.0492781" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00184775 -0.00218665 0.0492781 0.00739098 -0.00874658 0.0703964" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00739098 -0.00874658 0.0703964 0.0166297 -0.0196798 0.0915146" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0256081 -0.000241931 0.607936" xyaxes="-0.997917 -0.0645106 0 0.00708223 -0.109555 0.993955" fovy="69.4"/>
  </worldbody>
</mujoco>
