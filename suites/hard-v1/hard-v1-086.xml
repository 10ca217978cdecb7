<mujoco model="hard-v1-086">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.30934" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.30934 0.00762686 -0.45464 0.529123" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00762686 -0.45464 0.529123 0.080781 -0.359198 0.625882" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.080781 -0.359198 0.625882 0.0971855 -0.342068 0.631539" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.080781 -0.359198 0.625882 0.0805094 -0.34279 0.648316" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.080781 -0.359198 0.625882 0.102548 -0.343099 0.635723" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.00762686 -0.45464 0.529123 0.0709952 -0.374281 0.674202" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0709952 -0.374281 0.674202 0.101561 -0.357588 0.71252" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0709952 -0.374281 0.674202 0.0990172 -0.35898 0.71875" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.30934 -0.0790486 -0.649216 0.486194" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0790486 -0.649216 0.486194 -0.249381 -0.656451 0.576349" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.249381 -0.656451 0.576349 -0.398043 -0.636821 0.584966" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.249381 -0.656451 0.576349 -0.35545 -0.693221 0.611751" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.249381 -0.656451 0.576349 -0.317612 -0.658832 0.671205" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0790486 -0.649216 0.486194 -0.218267 -0.731723 0.514242" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.218267 -0.731723 0.514242 -0.299316 -0.815243 0.53025" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.218267 -0.731723 0.514242 -0.286043 -0.796865 0.562914" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.30934 0.108713 -0.622864 0.485547" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.108713 -0.622864 0.485547 0.186302 -0.592887 0.600662" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.186302 -0.592887 0.600662 0.275556 -0.55014 0.655014" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.186302 -0.592887 0.600662 0.209675 -0.567122 0.681606" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.186302 -0.592887 0.600662 0.280086 -0.596872 0.663024" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.108713 -0.622864 0.485547 0.209925 -0.613873 0.621403" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.209925 -0.613873 0.621403 0.306177 -0.6323 0.677606" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.209925 -0.613873 0.621403 0.305231 -0.597288 0.678146" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.003" fromto="0.01 -0.5 0.30934 0.0132975 -0.386725 0.720022" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0551269 0.021305 0.001" pos="-0.369268 -0.684083 0.617672" quat="0.292051 -0.29002 0.000226198 -0.91137" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.046867 0.0209394 0.001" pos="0.346643 -0.658526 0.638847" quat="0.881341 -0.22423 0.391276 -0.140935" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0968351 0.0309466 0.001" pos="0.248618 -0.598941 0.732502" quat="0.652178 -0.411202 -0.443905 -0.456646" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0422245 0.0176663 0.001" pos="0.0799108 -0.28771 0.629359" quat="0.568225 -0.167511 -0.197842 0.780973" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.087675 0.0314855 0.001" pos="0.335849 -0.620915 0.691982" quat="0.871761 0.241002 -0.305791 -0.297393" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0929202 0.0387668 0.001" pos="-0.431812 -0.725214 0.582779" quat="0.425352 0.0671544 -0.138532 -0.891838" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.048394 0.0192279 0.001" pos="-0.375585 -0.658633 0.6277" quat="-0.0858647 -0.411034 0.425156 -0.801823" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0568435 0.0233003 0.001" pos="0.322821 -0.623614 0.615653" quat="0.771503 0.519364 0.140526 -0.339554" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104401 0.0437131 0.001" pos="0.268993 -0.43254 0.674608" quat="0.680522 -0.096992 -0.219253 0.692395" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0668137 0.0247848 0.001" pos="0.34204 -0.565807 0.709006" quat="0.81644 -0.229355 -0.347447 0.400128" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0971834 0.0405411 0.001" pos="-0.299782 -0.889383 0.500973" quat="0.66085 -0.0451832 0.458269 -0.592642" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0542386 0.016814 0.001" pos="0.344152 -0.565018 0.633497" quat="0.833145 -0.356841 0.198327 0.373095" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0994704 0.0441678 0.001" pos="0.29069 -0.500621 0.630075" quat="0.820818 0.0236821 0.0995179 0.561954" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0485622 0.0192814 0.001" pos="0.154756 -0.579221 0.704374" quat="0.0482267 -0.31589 0.0376713 -0.94682" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.12456 0.0420972 0.001" pos="0.339003 -0.568228 0.539699" quat="0.927375 0.166534 0.33177 -0.0465953" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.123157 0.05 0.001" pos="-0.339394 -0.791168 0.700913" quat="0.633348 0.120056 -0.314216 -0.69694" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.121283 0.0477252 0.001" pos="-0.26662 -0.916991 0.59603" quat="0.673391 -0.338646 -0.0438371 -0.655699" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0442753 0.0151422 0.001" pos="-0.348059 -0.649889 0.637819" quat="0.470569 0.0137134 -0.693054 0.545943" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0967561 0.036268 0.001" pos="0.355997 -0.600545 0.58473" quat="0.893817 0.2779 0.339476 -0.0928411" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110061 0.0390984 0.001" pos="-0.327997 -0.8805 0.633008" quat="0.611969 -0.104058 -0.582008 -0.525293" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0902917 0.0274898 0.001" pos="0.356771 -0.637368 0.603309" quat="0.929229 0.0261931 0.299094 -0.215383" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.104561 0.0348317 0.001" pos="-0.330631 -0.77132 0.670868" quat="0.202448 0.522062 -0.11363 0.820704" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.101325 0.0419783 0.001" pos="-0.421819 -0.62299 0.633956" quat="0.118348 -0.19513 -0.213383 0.94994" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0476187 0.0213073 0.001" pos="-0.25563 -0.625473 0.668143" quat="0.768145 -0.341474 -0.5329 0.0967758" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.104297 0.0315987 0.001" pos="0.365366 -0.506479 0.629471" quat="0.782347 0.374128 0.401572 0.29445" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.12342 0.05 0.001" pos="-0.452827 -0.701215 0.483474" quat="0.176565 0.45627 -0.159849 -0.857374" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0742554 0.0333794 0.001" pos="0.341584 -0.643181 0.617858" quat="0.868407 0.300621 0.167833 -0.356832" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0880661 0.026572 0.001" pos="0.325851 -0.521829 0.619959" quat="0.900344 -0.0552386 0.139288 0.408569" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0528101 0.0222118 0.001" pos="-0.42553 -0.611508 0.52838" quat="0.352424 -0.416082 0.233354 0.80512" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0912036 0.0402985 0.001" pos="-0.3883 -0.655084 0.593649" quat="0.0892844 -0.159215 0.417658 0.890079" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.070695 0.030905 0.001" pos="0.311068 -0.519954 0.66385" quat="0.840514 0.123182 0.0390475 0.526153" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.123124 0.0424175 0.001" pos="0.0930997 -0.517545 0.7281" quat="0.139444 0.266915 0.243021 0.922091" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0479468 0.0176697 0.001" pos="0.328312 -0.566313 0.624723" quat="0.941009 0.183173 0.220754 -0.179495" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0402582 0.017432 0.001" pos="0.108092 -0.297745 0.605277" quat="0.745502 -0.0337144 0.339557 0.572531" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0701132 0.0223588 0.001" pos="0.303406 -0.596274 0.581031" quat="0.923218 0.191266 0.324732 -0.0750644" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0635555 0.022138 0.001" pos="-0.348013 -0.762281 0.593983" quat="0.622101 0.151301 -0.0778125 -0.764228" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0420144 0.015 0.001" pos="-0.287746 -0.80248 0.504774" quat="0.485069 0.153239 0.493178 -0.705693" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0893261 0.0301841 0.001" pos="-0.302761 -0.866187 0.491669" quat="0.571946 0.228111 0.247536 -0.748044" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0657802 0.0218488 0.001" pos="0.338497 -0.663451 0.710417" quat="0.797887 -0.263205 -0.0730783 -0.537363" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0771 0.0305063 0.001" pos="0.311565 -0.56351 0.586313" quat="0.836385 -0.421567 0.1834 0.298506" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0888964 0.0314967 0.001" pos="-0.262196 -0.648949 0.758531" quat="0.867172 0.121235 -0.467818 0.12025" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121747 0.05 0.001" pos="0.182379 -0.272899 0.64664" quat="0.894573 -0.133169 0.180179 0.386704" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103739 0.0317143 0.001" pos="-0.372079 -0.83258 0.622468" quat="-0.0386751 -0.438303 0.242849 -0.864534" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0967752 0.0324507 0.001" pos="0.299581 -0.659524 0.782327" quat="0.640447 -0.29388 -0.548802 -0.449754" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.106645 0.0465211 0.001" pos="0.346919 -0.630745 0.709361" quat="0.873367 -0.19571 -0.168651 -0.412897" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.085301 0.0284069 0.001" pos="0.332974 -0.659363 0.61154" quat="0.898148 0.126571 0.189013 -0.376276" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0431732 0.015 0.001" pos="0.0308303 -0.354044 0.672712" quat="0.179455 -0.200769 -0.435128 -0.859157" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0549429 0.0227874 0.001" pos="0.268076 -0.580901 0.725221" quat="0.383885 0.574769 -0.257155 0.675385" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0837851 0.0349911 0.001" pos="-0.410162 -0.712929 0.532976" quat="0.0127633 0.459458 -0.20199 -0.864833" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0974392 0.0320552 0.001" pos="0.284203 -0.644048 0.706069" quat="0.870974 -0.293451 -0.0458843 -0.391389" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0508924 0.0217653 0.001" pos="-0.440141 -0.687042 0.591852" quat="0.395093 -0.15639 0.215733 -0.879149" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106619 0.0445515 0.001" pos="-0.21463 -0.827531 0.633679" quat="0.786862 -0.166353 -0.413432 -0.426907" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11297 0.0439127 0.001" pos="-0.42454 -0.597408 0.637003" quat="0.257907 -0.12529 0.0534634 0.956519" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0859704 0.0375019 0.001" pos="0.240382 -0.508859 0.670472" quat="0.780367 -0.0576549 -0.348603 0.515926" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0407224 0.0176106 0.001" pos="-0.278513 -0.860702 0.516081" quat="0.714759 0.340243 -0.123564 -0.598403" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0924741 0.0366231 0.001" pos="0.294424 -0.50548 0.661573" quat="0.937468 0.140551 0.127205 0.29192" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119207 0.0404591 0.001" pos="0.121684 -0.627693 0.757175" quat="0.399208 -0.159558 -0.519902 -0.738157" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0429466 0.0173953 0.001" pos="0.332343 -0.640217 0.629789" quat="0.927107 0.0093486 0.359682 -0.104949" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.103474 0.042348 0.001" pos="-0.335996 -0.794846 0.633164" quat="0.661229 -0.070938 -0.128332 -0.735714" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0718778 0.0233436 0.001" pos="0.123621 -0.278993 0.686925" quat="0.801162 -0.0524487 0.117988 0.584352" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0980082 0.0366181 0.001" pos="0.176642 -0.32311 0.552768" quat="0.853753 0.314532 0.412127 -0.0482423" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0429636 0.015 0.001" pos="0.317544 -0.541302 0.686734" quat="0.760383 -0.167425 -0.226295 0.585301" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.113006 0.0433328 0.001" pos="0.359116 -0.616862 0.570849" quat="0.838657 0.424562 0.255411 -0.226201" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.103857 0.0339344 0.001" pos="-0.29056 -0.795479 0.676898" quat="0.371325 -0.563727 -0.382657 -0.630796" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0555768 0.0189547 0.001" pos="-0.317461 -0.72436 0.697418" quat="0.707739 0.0130134 -0.274357 -0.650895" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0845888 0.0282406 0.001" pos="-0.262379 -0.88024 0.572195" quat="0.760828 -0.0119115 -0.295378 -0.577712" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0520925 0.0156291 0.001" pos="0.323943 -0.557373 0.632472" quat="0.813374 -0.352072 0.117676 0.447906" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.103026 0.0447921 0.001" pos="0.2853 -0.491768 0.657325" quat="0.46272 -0.639821 -0.522276 0.322097" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0456583 0.0171827 0.001" pos="-0.328454 -0.706933 0.631147" quat="0.450884 -0.0755594 0.253517 -0.852481" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0528906 0.0191316 0.001" pos="0.216687 -0.623076 0.71941" quat="0.696292 -0.258488 -0.158326 -0.65061" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0755301 0.0232447 0.001" pos="0.238271 -0.539236 0.722133" quat="0.216077 0.650513 -0.0197674 0.727841" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.106797 0.0372671 0.001" pos="-0.206939 -0.86755 0.588163" quat="0.823059 0.126346 -0.310879 -0.45822" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.115137 0.0437716 0.001" pos="0.326044 -0.618887 0.688614" quat="0.978738 0.0352542 -0.0769423 -0.186842" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0457978 0.017087 0.001" pos="0.233668 -0.581596 0.693208" quat="0.667512 0.178852 -0.639589 0.336697" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0560823 0.0174937 0.001" pos="0.262328 -0.55737 0.71559" quat="0.725964 0.00428144 -0.687592 0.0132216" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0853394 0.0297569 0.001" pos="0.194801 -0.359579 0.675704" quat="0.977934 -0.0952539 0.185747 0.00839781" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0661002 0.0251367 0.001" pos="-0.335355 -0.840754 0.598277" quat="0.347302 -0.396481 -0.299843 -0.795159" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0978035 0.0316646 0.001" pos="-0.4426 -0.710203 0.52294" quat="0.387529 0.265111 0.0967987 -0.877592" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0744649 0.0288404 0.001" pos="-0.350092 -0.77411 0.626876" quat="0.636537 -0.187861 0.0407181 -0.746907" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.114661 0.0411899 0.001" pos="0.369495 -0.675921 0.609831" quat="0.866939 0.334052 0.086026 -0.359758" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.103238 0.0330762 0.001" pos="-0.296776 -0.873412 0.434408" quat="0.233279 0.632282 -0.221117 -0.704917" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113658 0.0440138 0.001" pos="0.210162 -0.333752 0.664967" quat="0.9737 0.0949004 0.183034 0.0969601" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0783186 0.0235504 0.001" pos="-0.283867 -0.587639 0.711224" quat="0.72955 -0.289314 -0.538874 0.306056" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0824669 0.0303566 0.001" pos="0.0443986 -0.297584 0.75237" quat="0.449291 0.259182 -0.142477 0.843008" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0765807 0.023988 0.001" pos="0.33068 -0.555083 0.605204" quat="0.830049 -0.421332 0.135824 0.339191" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.117629 0.0391198 0.001" pos="0.327192 -0.610443 0.653201" quat="0.990098 -0.065604 -0.0292609 -0.120604" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0752663 0.0269329 0.001" pos="-0.355982 -0.771118 0.522023" quat="0.0786912 -0.16983 0.0536816 0.980859" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0611315 0.0229573 0.001" pos="-0.384698 -0.685691 0.681635" quat="-0.106752 0.544531 0.246588 0.794534" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0924312 0.0379418 0.001" pos="-0.278867 -0.829619 0.432686" quat="0.638461 0.0158911 0.642739 -0.423086" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.107067 0.0378701 0.001" pos="-0.416311 -0.593479 0.641408" quat="0.303636 0.0593421 0.553138 0.773513" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.11054 0.0461891 0.001" pos="-0.354253 -0.849713 0.42276" quat="0.117018 0.517211 -0.0743563 -0.844554" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0787453 0.023936 0.001" pos="-0.369363 -0.698411 0.604055" quat="0.180028 0.207576 -0.232842 -0.932891" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115309 0.034801 0.001" pos="0.225498 -0.497253 0.74397" quat="0.646872 0.133922 -0.540763 0.520765" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.124203 0.0431219 0.001" pos="-0.400483 -0.801158 0.486939" quat="0.0765495 0.264969 0.168493 -0.946331" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0500468 0.0190426 0.001" pos="0.121066 -0.299202 0.705654" quat="0.814939 -0.0732054 0.0722961 0.570341" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0688111 0.02441 0.001" pos="0.283047 -0.661318 0.710026" quat="0.60643 -0.512091 -0.0600273 -0.605312" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0907051 0.0366448 0.001" pos="0.293424 -0.519625 0.733937" quat="0.686427 0.303162 -0.21218 0.626011" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0448381 0.0182718 0.001" pos="0.269797 -0.493187 0.672329" quat="0.486641 0.464314 0.332693 0.660991" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100418 0.0435193 0.001" pos="-0.33303 -0.863247 0.43085" quat="0.223184 0.55149 -0.0524987 -0.802055" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.123223 0.0391706 0.001" pos="0.0363903 -0.247742 0.766699" quat="0.532936 0.0303149 -0.315068 0.784725" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0909982 -0.338885 0.3" quat="0.958667 0 0 -0.28453" material="board"/>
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
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_194" type="sphere" size="0.001" pos="244 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0190018 -0.378885 0.598769" quat="0.998282 -0.0326837 0.0486366 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196147 0.0196147 0.0249189" pos="0 0 -0.00828166" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0133312 0.0133312 0.0223096" pos="0 0 0.0108909" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0312005 -0.00193631 -0.00174643 0.0605851" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00193631 -0.00174643 0.0605851 -0.00774522 -0.00698571 0.0899696" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00774522 -0.00698571 0.0899696 -0.0174267 -0.0157179 0.119354" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0260078 0.00385499 0.557588" xyaxes="-0.993156 -0.116794 0 -0.0124099 0.105528 0.994339" fovy="69.4"/>
  </worldbody>
</mujoco>
