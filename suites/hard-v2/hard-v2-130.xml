<mujoco model="hard-v2-130">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.308011" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.308011 0.00223321 -0.472453 0.494451" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00223321 -0.472453 0.494451 -0.048052 -0.387321 0.571091" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.048052 -0.387321 0.571091 -0.104054 -0.34627 0.607748" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.048052 -0.387321 0.571091 -0.057509 -0.321651 0.602998" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.00223321 -0.472453 0.494451 0.060056 -0.4501 0.597855" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.060056 -0.4501 0.597855 0.0582046 -0.441334 0.673494" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.060056 -0.4501 0.597855 0.0875464 -0.387882 0.649665" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.308011 -0.0615767 -0.540974 0.518812" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0615767 -0.540974 0.518812 -0.0695658 -0.617178 0.671611" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0695658 -0.617178 0.671611 -0.118879 -0.683123 0.757321" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0695658 -0.617178 0.671611 -0.0950822 -0.705196 0.767633" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0695658 -0.617178 0.671611 -0.131407 -0.666371 0.75273" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0615767 -0.540974 0.518812 -0.146656 -0.483947 0.616107" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.146656 -0.483947 0.616107 -0.165811 -0.445361 0.718518" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.146656 -0.483947 0.616107 -0.21668 -0.445578 0.648144" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.308011 0.0345529 -0.622143 0.451386" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0345529 -0.622143 0.451386 0.0389413 -0.736448 0.459366" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.0389413 -0.736448 0.459366 0.0575313 -0.812965 0.489835" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0389413 -0.736448 0.459366 0.0365922 -0.807009 0.511896" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.0345529 -0.622143 0.451386 -0.0309272 -0.69384 0.514594" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0309272 -0.69384 0.514594 -0.0959697 -0.720986 0.54786" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0309272 -0.69384 0.514594 -0.0703068 -0.725309 0.569078" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0309272 -0.69384 0.514594 -0.0377345 -0.777172 0.543266" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.308011 0.129304 -0.528907 0.524007" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.129304 -0.528907 0.524007 0.198798 -0.58502 0.678355" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.198798 -0.58502 0.678355 0.289841 -0.555751 0.778441" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.198798 -0.58502 0.678355 0.296305 -0.625779 0.750479" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.198798 -0.58502 0.678355 0.208578 -0.640313 0.802287" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.129304 -0.528907 0.524007 0.15816 -0.494802 0.671897" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.15816 -0.494802 0.671897 0.225254 -0.457946 0.763481" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.15816 -0.494802 0.671897 0.164954 -0.420489 0.760155" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.129304 -0.528907 0.524007 0.21675 -0.460591 0.639208" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.21675 -0.460591 0.639208 0.243489 -0.358159 0.710799" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.21675 -0.460591 0.639208 0.290343 -0.403911 0.680954" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.164638 -0.423945 0.75605 -0.0168722 -0.384284 0.736628" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.124833 0.0439023 0.001" pos="-0.0602661 -0.505077 0.703036" quat="0.172818 -0.213701 0.312371 -0.909335" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.112319 0.0353654 0.001" pos="-0.145553 -0.811055 0.594659" quat="0.0801204 -0.261081 0.325586 -0.905213" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0483313 0.0201981 0.001" pos="0.26162 -0.662112 0.693301" quat="0.773436 0.192085 0.0429192 -0.602544" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0517454 0.0166725 0.001" pos="0.0609931 -0.357975 0.596767" quat="0.618948 -0.110478 0.220219 0.745789" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.118331 0.0390043 0.001" pos="0.17018 -0.74476 0.73194" quat="0.609308 -0.00388157 0.120451 -0.783722" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.121502 0.05 0.001" pos="0.157964 -0.865288 0.510505" quat="0.938283 -0.252313 0.0544313 -0.230217" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0601901 0.0223283 0.001" pos="0.0964986 -0.400185 0.754375" quat="0.228031 -0.00943521 -0.28605 0.930639" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.103583 0.0448842 0.001" pos="0.312839 -0.440587 0.770163" quat="0.776417 -0.0464811 -0.00402455 0.62849" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.1004 0.0436379 0.001" pos="0.144313 -0.368795 0.680895" quat="0.922572 -0.143029 -0.151162 0.324891" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0656799 0.02328 0.001" pos="-0.0218989 -0.847496 0.480045" quat="0.322578 0.178015 -0.0233294 -0.92936" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0825089 0.0369391 0.001" pos="0.278007 -0.418929 0.761113" quat="0.758206 -0.0727728 -0.64769 -0.0180424" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0585941 0.0242255 0.001" pos="0.185216 -0.362944 0.722609" quat="0.698067 -0.392808 -0.0437435 0.597069" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.105754 0.0433688 0.001" pos="-0.00577801 -0.876793 0.4197" quat="0.49422 0.129102 0.300731 -0.805382" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0902782 0.0395729 0.001" pos="0.239189 -0.561175 0.864034" quat="0.0752324 -0.552072 -0.0954475 -0.824891" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0739029 0.0241038 0.001" pos="-0.0122263 -0.8673 0.469975" quat="0.394876 0.262945 -0.0101288 -0.880244" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0686513 0.0286004 0.001" pos="0.165511 -0.344614 0.724938" quat="0.705784 0.0720917 0.360133 0.605786" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0777451 0.0280204 0.001" pos="-0.117516 -0.757936 0.747768" quat="0.733731 -0.19112 0.198254 -0.621134" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0581964 0.022943 0.001" pos="0.0238926 -0.8651 0.469214" quat="0.446598 0.462386 -0.128916 -0.75507" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117885 0.0405801 0.001" pos="-0.104834 -0.774248 0.636234" quat="0.0399946 -0.483475 0.215533 -0.847466" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0579917 0.0175717 0.001" pos="-0.200384 -0.666633 0.728859" quat="0.0527835 0.157199 0.303645 -0.938244" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.055231 0.0218787 0.001" pos="0.301733 -0.695764 0.748242" quat="0.717346 0.155127 -0.12228 -0.66813" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0622035 0.0218581 0.001" pos="0.212473 -0.563715 0.810155" quat="0.621226 0.401878 -0.10513 0.66447" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0511917 0.0227517 0.001" pos="0.213971 -0.672797 0.719207" quat="0.757086 -0.0992101 0.201529 -0.613485" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114318 0.037519 0.001" pos="0.0648466 -0.90845 0.43772" quat="0.655607 -0.423366 0.580761 -0.231639" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0431541 0.0172159 0.001" pos="0.0101555 -0.83867 0.492272" quat="0.330816 -0.0763788 0.0416153 -0.939678" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0996525 0.0354755 0.001" pos="0.107081 -0.295926 0.584032" quat="0.740712 -0.191147 0.231303 0.601088" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0896179 0.030925 0.001" pos="-0.15602 -0.301407 0.618883" quat="0.149601 0.0498911 -0.290103 0.943913" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0769379 0.0338364 0.001" pos="0.302807 -0.536563 0.725088" quat="0.871884 0.27803 0.0302556 0.401997" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.116215 0.0486367 0.001" pos="-0.0978371 -0.394376 0.709633" quat="0.408217 -0.46635 -0.411334 -0.668343" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0642216 0.0216384 0.001" pos="0.181195 -0.309661 0.717389" quat="0.325884 -0.0251829 -0.199021 0.923881" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0934621 0.0327844 0.001" pos="-0.0455336 -0.709569 0.782584" quat="0.879799 -0.0415387 -0.31896 -0.34999" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0752749 0.0306334 0.001" pos="0.171071 -0.306123 0.724846" quat="0.309183 0.0574831 -0.0757119 0.946239" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0861601 0.0361274 0.001" pos="0.208783 -0.538527 0.809981" quat="0.404492 0.600661 0.166714 0.669178" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0874849 0.0332598 0.001" pos="0.242993 -0.473869 0.794837" quat="0.58889 0.217426 -0.0788323 0.774416" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10794 0.0413722 0.001" pos="0.141118 -0.387719 0.798323" quat="0.442241 0.243058 -0.152267 0.8498" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0819646 0.0266528 0.001" pos="-0.0595813 -0.780458 0.724347" quat="0.793081 0.196833 0.0665392 -0.572584" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114335 0.0485414 0.001" pos="-0.0726237 -0.358699 0.736774" quat="0.831876 0.407652 0.0820321 0.367522" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.101244 0.0407316 0.001" pos="0.377517 -0.424314 0.61431" quat="0.952637 -0.134155 0.272615 -0.0128627" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0684511 0.029746 0.001" pos="-0.132852 -0.700871 0.481134" quat="-0.04666 -0.338599 -0.279653 0.8972" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0745961 0.0273938 0.001" pos="-0.113196 -0.660157 0.606744" quat="0.481946 -0.0136695 -0.536731 0.692432" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100321 0.0416343 0.001" pos="-0.111478 -0.774801 0.732942" quat="0.736811 0.111204 -0.0394851 -0.665721" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0720204 0.0272943 0.001" pos="-0.141309 -0.315907 0.539779" quat="0.437932 -0.158929 0.532256 0.706867" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.045583 0.015 0.001" pos="-0.220175 -0.453481 0.690618" quat="0.0327836 0.0322595 -0.0192935 0.998755" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0466583 0.0202955 0.001" pos="0.198462 -0.466929 0.818283" quat="0.421691 -0.323903 -0.579349 -0.617753" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11921 0.0364019 0.001" pos="0.171335 -0.507035 0.869314" quat="0.477881 -0.325838 -0.473097 -0.664559" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0666307 0.0264975 0.001" pos="0.214528 -0.377436 0.771654" quat="0.563977 0.340927 0.322099 0.67967" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.113834 0.0393557 0.001" pos="0.279308 -0.358468 0.709083" quat="0.861336 0.0332062 0.210236 0.4613" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.107881 0.0387769 0.001" pos="0.193592 -0.342571 0.791513" quat="0.546703 0.268852 0.172041 0.774103" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0879014 0.028434 0.001" pos="-0.259014 -0.480433 0.734855" quat="0.158784 -0.120959 0.00132981 -0.979875" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0606324 0.0255434 0.001" pos="-0.258634 -0.482566 0.605491" quat="0.276549 0.0761691 0.576715 -0.764931" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0850769 0.0337758 0.001" pos="-0.138274 -0.733159 0.463954" quat="0.063096 0.406242 -0.132533 -0.901899" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0657325 0.0291239 0.001" pos="0.258519 -0.487586 0.788104" quat="0.48616 0.425948 0.254426 0.719363" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.062679 0.0231532 0.001" pos="0.150038 -0.360191 0.615411" quat="0.697825 -0.651378 0.0138473 0.297581" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.124911 0.038001 0.001" pos="0.332853 -0.364476 0.60229" quat="0.940823 0.053788 0.230585 0.242466" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0738618 0.0306905 0.001" pos="-0.161972 -0.661716 0.55308" quat="0.358489 0.0105165 -0.054581 0.931878" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0726893 0.0267675 0.001" pos="0.272487 -0.369978 0.792657" quat="0.64998 -0.492936 -0.406594 -0.411366" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0617959 0.0191197 0.001" pos="0.0891856 -0.852772 0.433742" quat="0.832106 0.136068 0.364813 -0.394964" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0968713 0.0350396 0.001" pos="-0.229394 -0.341705 0.608878" quat="0.648082 -0.149016 0.0999323 0.740133" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0839875 0.0357782 0.001" pos="0.302624 -0.638911 0.699853" quat="0.933298 -0.111231 0.0890404 -0.329627" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0904152 0.0335395 0.001" pos="-0.115849 -0.807932 0.607018" quat="0.0180552 -0.359397 0.362774 -0.859595" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0799604 0.0334284 0.001" pos="-0.0348366 -0.65353 0.768658" quat="0.85857 0.161607 -0.483149 -0.0575044" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.113875 0.05 0.001" pos="0.137169 -0.342853 0.758593" quat="0.274359 0.208729 -0.30664 0.887204" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0919997 0.0392961 0.001" pos="-0.165676 -0.299659 0.533757" quat="0.076731 -0.453802 -0.341778 0.819368" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.069577 0.0285309 0.001" pos="0.233985 -0.542448 0.694611" quat="0.856766 0.387006 -0.183741 -0.287084" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0603163 0.0187496 0.001" pos="0.334011 -0.566555 0.747068" quat="0.845121 0.372179 0.100269 0.370406" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0583239 0.0203206 0.001" pos="-0.166331 -0.502759 0.764142" quat="0.683997 -0.169119 -0.295306 -0.645245" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0775122 0.026597 0.001" pos="-0.00022525 -0.277928 0.553914" quat="0.819111 -0.351017 0.0680208 0.448572" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0946125 0.031036 0.001" pos="-0.212773 -0.362155 0.671023" quat="0.500163 -0.0991274 -0.0130113 0.86014" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0822884 0.0295363 0.001" pos="-0.269128 -0.414351 0.573846" quat="-0.011747 -0.464123 -0.383579 0.798323" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.093976 0.0294158 0.001" pos="0.131204 -0.519835 0.661301" quat="0.90734 -0.0776819 -0.159314 -0.381207" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0768027 0.0256971 0.001" pos="0.241378 -0.712439 0.761039" quat="0.755842 0.343892 -0.132058 -0.541297" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0993892 0.0383283 0.001" pos="-0.0910469 -0.796082 0.704149" quat="0.640059 0.305446 0.0109154 -0.704917" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0769237 0.0251125 0.001" pos="-0.199259 -0.610101 0.776969" quat="0.25912 0.243584 0.300552 0.884981" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0888333 0.0310967 0.001" pos="-0.0343695 -0.730342 0.767055" quat="0.743066 0.527791 -0.369688 -0.18061" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.097623 0.0385474 0.001" pos="-0.0694498 -0.259185 0.667019" quat="0.791193 0.124147 -0.257899 0.540452" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.04945 0.016493 0.001" pos="0.217179 -0.566483 0.784339" quat="0.751138 0.197866 -0.284664 0.561789" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0837187 0.0342147 0.001" pos="0.338088 -0.437682 0.607744" quat="0.913533 -0.291269 0.279228 0.0514882" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.121507 0.0491792 0.001" pos="0.377952 -0.338965 0.724419" quat="0.996141 0.0147141 -0.049027 0.071299" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0627481 0.0199896 0.001" pos="-0.0953105 -0.772798 0.516629" quat="0.493043 0.0847632 0.294611 -0.814204" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0647597 0.020806 0.001" pos="0.0770793 -0.847032 0.461588" quat="0.819989 -0.278429 0.386099 -0.317841" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.114726 0.05 0.001" pos="-0.0518062 -0.375839 0.694396" quat="0.271435 0.0480769 -0.128046 0.952689" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0852958 0.0304288 0.001" pos="0.214742 -0.738766 0.784172" quat="0.722011 -0.0970885 0.212643 -0.651196" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0701159 0.0298843 0.001" pos="-0.0569401 -0.288538 0.62489" quat="0.791261 0.109711 -0.161603 0.579443" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.088766 0.0327219 0.001" pos="0.368043 -0.664733 0.68642" quat="0.913578 -0.105124 0.356785 -0.164402" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0470686 0.015 0.001" pos="0.19148 -0.427767 0.80592" quat="0.386417 0.28037 -0.280553 0.832685" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0679302 0.028428 0.001" pos="-0.0190606 -0.712197 0.780998" quat="0.948508 -0.155337 -0.189091 -0.201115" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0988889 0.0419279 0.001" pos="-0.0548383 -0.677317 0.671197" quat="0.713133 0.243623 -0.472586 0.456894" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0667969 0.0201225 0.001" pos="-0.237781 -0.42201 0.694764" quat="0.180083 -0.0708429 -0.239558 0.951401" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0960094 0.0326753 0.001" pos="0.338376 -0.449244 0.596735" quat="0.842457 0.462584 0.216404 -0.171617" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0983541 0.031031 0.001" pos="-0.00481383 -0.806447 0.598934" quat="0.830165 0.240931 -0.336491 -0.373567" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0494778 0.0150626 0.001" pos="0.243064 -0.510315 0.79253" quat="0.767301 -0.279041 -0.140637 -0.560006" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0709661 0.023773 0.001" pos="-0.17943 -0.436278 0.708094" quat="0.442233 0.523483 -0.223606 0.693106" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0484869 0.0216278 0.001" pos="0.201614 -0.403768 0.786644" quat="0.560188 0.00210092 -0.322781 0.762887" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119904 0.0460828 0.001" pos="-0.278662 -0.481999 0.543907" quat="0.142045 0.308424 0.254657 -0.905454" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.106002 0.0362259 0.001" pos="0.340927 -0.623318 0.640153" quat="0.940057 -0.0771583 0.327828 -0.0535506" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0419544 0.015 0.001" pos="0.117474 -0.428425 0.785568" quat="0.165901 -0.245354 -0.477976 -0.826932" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0844195 0.0310758 0.001" pos="-0.0373769 -0.692003 0.798326" quat="0.910375 -0.0469556 -0.367678 -0.183915" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0871587 0.0377808 0.001" pos="0.263084 -0.409192 0.778328" quat="0.939379 0.315484 -0.0823266 0.106109" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.115957 0.0395043 0.001" pos="-0.0360037 -0.353948 0.680682" quat="0.349986 0.129389 0.135276 0.917861" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0480715 0.0185676 0.001" pos="0.268881 -0.348803 0.689437" quat="0.607603 0.106833 -0.0197193 0.786776" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.047262 0.020851 0.001" pos="0.2859 -0.678951 0.781156" quat="0.544955 -0.345648 0.0320244 -0.763234" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0673245 0.0259503 0.001" pos="0.103114 -0.323636 0.60132" quat="0.715234 -0.293156 0.150095 0.616418" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0448552 0.0195468 0.001" pos="-0.121241 -0.737564 0.734044" quat="0.687072 -0.0153759 0.277875 -0.67118" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0504292 0.0180479 0.001" pos="0.282847 -0.329743 0.670927" quat="0.891125 -0.158645 0.221754 0.362703" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0625156 0.0250218 0.001" pos="0.031049 -0.759393 0.561071" quat="0.456987 0.497539 -0.416308 0.608527" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.106242 0.0353876 0.001" pos="-0.0454286 -0.775563 0.784885" quat="0.874488 -0.195388 -0.0310386 -0.442867" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101404 0.0361316 0.001" pos="0.312618 -0.471373 0.693957" quat="0.974908 -0.142829 0.169622 0.0195476" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.117948 0.05 0.001" pos="0.337746 -0.666038 0.817315" quat="0.982361 0.145462 -0.076056 -0.0895709" material="leaf"/>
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
    <body name="avocado" pos="-0.00582237 -0.378133 0.604201" quat="0.999979 -0.00235988 0.00605291 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216688 0.0216688 0.032792" pos="0 0 -0.00214343" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0199614 0.0199614 0.0321166" pos="0 0 0.00281875" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0329354 -0.00140577 -0.000752881 0.0660413" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00140577 -0.000752881 0.0660413 -0.00562307 -0.00301152 0.0991473" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00562307 -0.00301152 0.0991473 -0.0126519 -0.00677593 0.132253" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00379816 -0.00131899 0.591837" xyaxes="-1 0.000926799 0 0.000104178 0.112406 0.993662" fovy="69.4"/>
  </worldbody>
</mujoco>
