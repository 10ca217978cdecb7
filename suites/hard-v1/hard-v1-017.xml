<mujoco model="hard-v1-017">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.286396" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.286396 0.0332354 -0.429267 0.49795" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0332354 -0.429267 0.49795 0.131679 -0.352264 0.626447" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.131679 -0.352264 0.626447 0.13741 -0.334654 0.642509" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.131679 -0.352264 0.626447 0.161549 -0.340776 0.652085" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.131679 -0.352264 0.626447 0.149941 -0.334825 0.63786" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0332354 -0.429267 0.49795 -0.0356943 -0.363652 0.612348" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0356943 -0.363652 0.612348 -0.0415134 -0.338091 0.671635" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0356943 -0.363652 0.612348 -0.085938 -0.331883 0.643988" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0332354 -0.429267 0.49795 -0.0128712 -0.407881 0.624476" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0128712 -0.407881 0.624476 -0.0777353 -0.382226 0.691672" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0128712 -0.407881 0.624476 -0.0241495 -0.341801 0.683133" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.286396 -0.0801788 -0.579978 0.429177" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0801788 -0.579978 0.429177 -0.0891656 -0.635226 0.565483" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0891656 -0.635226 0.565483 -0.0615044 -0.673306 0.653441" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0891656 -0.635226 0.565483 -0.0759206 -0.676915 0.642708" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0891656 -0.635226 0.565483 -0.0875158 -0.696781 0.646274" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0801788 -0.579978 0.429177 -0.20257 -0.54413 0.497828" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.20257 -0.54413 0.497828 -0.260456 -0.510755 0.573877" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.20257 -0.54413 0.497828 -0.251567 -0.531101 0.57137" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.286396 0.0687762 -0.621345 0.500793" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0687762 -0.621345 0.500793 0.180237 -0.634968 0.662891" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.180237 -0.634968 0.662891 0.240966 -0.593019 0.783388" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.180237 -0.634968 0.662891 0.275702 -0.583244 0.76681" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.180237 -0.634968 0.662891 0.18934 -0.634335 0.795765" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0687762 -0.621345 0.500793 0.0758282 -0.662512 0.671078" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0758282 -0.662512 0.671078 0.120036 -0.635169 0.799771" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0758282 -0.662512 0.671078 0.0341105 -0.685943 0.775799" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0758282 -0.662512 0.671078 0.083421 -0.644296 0.803117" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="-0.0201288 -0.365358 0.662222 0.00187003 -0.355788 0.65567" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0653233 0.0221645 0.001" pos="-0.000492097 -0.673836 0.593402" quat="0.967853 0.199259 0.0379831 -0.148706" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122357 0.0493533 0.001" pos="0.138204 -0.764986 0.812671" quat="0.837612 -0.0766399 -0.161408 -0.516217" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.118213 0.0486343 0.001" pos="-0.0494032 -0.767521 0.547278" quat="0.787066 -0.136913 0.262621 -0.541121" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0990838 0.0429874 0.001" pos="0.0897971 -0.532817 0.800883" quat="0.644927 0.339667 0.25848 0.633943" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0539467 0.0169678 0.001" pos="-0.0634439 -0.319959 0.717601" quat="0.755776 0.180123 -0.100682 0.621468" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0982613 0.0436964 0.001" pos="-0.113604 -0.356261 0.751079" quat="0.55431 -0.265717 -0.61784 -0.490314" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.123859 0.0432649 0.001" pos="0.13066 -0.343034 0.785512" quat="-0.0808379 -0.627027 0.105226 -0.767613" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0899321 0.0375577 0.001" pos="-0.00600263 -0.686846 0.830356" quat="0.275976 -0.0255731 -0.583491 -0.763362" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0434252 0.0171715 0.001" pos="0.131357 -0.582841 0.780912" quat="0.799118 0.0835895 0.0862187 0.589058" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0702754 0.0255567 0.001" pos="0.0135061 -0.609671 0.801716" quat="0.55613 0.22556 -0.0350275 0.799134" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.119124 0.0443902 0.001" pos="-0.366432 -0.59329 0.544948" quat="0.225565 0.118258 -0.112956 -0.960404" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.10488 0.044365 0.001" pos="-0.0611878 -0.791597 0.611485" quat="0.7299 0.170252 0.0217467 -0.661655" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0737963 0.0315236 0.001" pos="0.322064 -0.601327 0.75525" quat="0.995686 0.00267191 0.089817 -0.0231174" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0684475 0.0276889 0.001" pos="0.257872 -0.644657 0.807965" quat="0.402187 -0.615055 0.0257342 -0.67771" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0847291 0.0286597 0.001" pos="-0.105087 -0.398119 0.715562" quat="0.36418 -0.213085 -0.1748 -0.889614" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111661 0.045061 0.001" pos="0.17807 -0.512057 0.821" quat="0.667047 0.110195 -0.0626678 0.734152" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0824385 0.0286135 0.001" pos="-0.198578 -0.44196 0.574169" quat="0.635561 0.529298 0.16841 0.536231" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0403391 0.015 0.001" pos="0.134371 -0.621096 0.752506" quat="0.175602 0.0996718 -0.370872 0.906467" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0507106 0.0226832 0.001" pos="0.233507 -0.646626 0.814419" quat="0.691301 -0.113797 -0.378627 -0.60481" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0480993 0.0197041 0.001" pos="0.074328 -0.663004 0.81867" quat="0.546352 -0.721237 -0.38684 -0.177963" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.104634 0.0411359 0.001" pos="-0.0422442 -0.799897 0.605903" quat="0.819259 0.134255 0.116614 -0.545153" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.113079 0.0375349 0.001" pos="0.0288691 -0.745347 0.644675" quat="0.927836 -0.306492 0.0502752 -0.206531" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.054819 0.0185266 0.001" pos="0.332248 -0.572694 0.729618" quat="0.951068 0.159612 0.259773 0.0501171" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0819883 0.0288404 0.001" pos="0.0642032 -0.562877 0.832378" quat="0.375745 0.266426 0.170304 0.871108" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0976584 0.0399906 0.001" pos="-0.329261 -0.593314 0.607668" quat="0.427756 -0.107969 -0.126342 -0.888485" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0627025 0.023678 0.001" pos="0.0306474 -0.589119 0.817545" quat="0.387866 0.0998642 -0.00345329 0.916284" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.101787 0.043062 0.001" pos="0.291872 -0.686087 0.816929" quat="0.968184 -0.0398983 -0.084015 -0.232313" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123094 0.0408638 0.001" pos="0.278314 -0.403623 0.613533" quat="0.741 0.611303 -0.038653 -0.275196" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0769645 0.0231068 0.001" pos="-0.0594814 -0.75741 0.586855" quat="0.786113 0.193484 0.0816137 -0.581317" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117955 0.0428328 0.001" pos="0.229534 -0.378223 0.720239" quat="0.800117 -0.466663 -0.232839 -0.296353" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.106524 0.0348977 0.001" pos="-0.360704 -0.497423 0.52986" quat="0.161203 -0.158055 0.110476 0.967898" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0758412 0.0319027 0.001" pos="0.0566827 -0.324275 0.656867" quat="0.950892 -0.0964836 -0.0491502 0.289964" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.118569 0.0413602 0.001" pos="0.334463 -0.683579 0.813354" quat="0.408816 -0.826355 0.27562 -0.272104" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121468 0.05 0.001" pos="-0.152645 -0.346842 0.690677" quat="0.109091 0.0548064 -0.506571 0.853511" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.110022 0.0414437 0.001" pos="-0.100611 -0.422166 0.742487" quat="0.50932 -0.0632929 -0.472036 -0.716777" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112654 0.0358445 0.001" pos="-0.0841577 -0.632 0.756217" quat="0.518399 0.494384 -0.190576 0.671214" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0974739 0.0407184 0.001" pos="-0.0611433 -0.740581 0.753324" quat="0.267391 0.0486999 0.176166 -0.946095" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0557343 0.0247334 0.001" pos="0.0283906 -0.299453 0.669411" quat="0.863673 -0.345473 -0.0686973 0.360552" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0774295 0.0238954 0.001" pos="0.115651 -0.25381 0.631216" quat="0.597626 0.0120328 0.0315174 0.801065" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0515926 0.0166195 0.001" pos="-0.0933087 -0.758169 0.621123" quat="0.662119 -0.134551 0.409749 -0.612863" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0845664 0.0372765 0.001" pos="0.307422 -0.53992 0.737564" quat="0.920564 -0.16751 0.0982685 0.338888" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0491056 0.0150514 0.001" pos="-0.0649977 -0.336515 0.631437" quat="0.333779 -0.162902 0.079458 0.925062" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.122854 0.05 0.001" pos="-0.178444 -0.796757 0.619057" quat="0.375794 0.170241 -0.14474 -0.899359" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0404485 0.015 0.001" pos="0.186505 -0.355834 0.671707" quat="0.905661 -0.162909 -0.304519 -0.245983" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0618146 0.0230025 0.001" pos="0.0429382 -0.759792 0.770897" quat="0.713389 -0.13712 0.071478 -0.683495" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0460576 0.0190345 0.001" pos="0.0467554 -0.596666 0.812679" quat="0.447122 0.0146165 -0.161356 0.879678" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.113549 0.0483747 0.001" pos="0.292334 -0.567274 0.759839" quat="0.903468 -0.316342 -0.178964 0.227255" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0569965 0.0223745 0.001" pos="-0.0502688 -0.616703 0.66275" quat="0.837087 0.094623 -0.338443 0.419272" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.102432 0.0368191 0.001" pos="0.217425 -0.370751 0.72489" quat="0.883958 -0.1214 -0.395492 -0.217869" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.124519 0.0490211 0.001" pos="0.0736172 -0.681447 0.633658" quat="0.980201 0.18996 0.0213274 -0.0516454" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0886435 0.035518 0.001" pos="-0.0649506 -0.23669 0.630746" quat="0.729593 0.0899712 0.117375 0.6677" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0866113 0.0338291 0.001" pos="-0.140154 -0.362327 0.619104" quat="0.106374 -0.280839 -0.135628 0.94415" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.114451 0.0479102 0.001" pos="0.187337 -0.759868 0.795329" quat="0.70451 -0.067595 -0.109675 -0.697903" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.108371 0.0462568 0.001" pos="0.262666 -0.729596 0.805658" quat="0.87444 0.191701 -0.203199 -0.39663" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.087752 0.0302833 0.001" pos="0.123297 -0.670315 0.812443" quat="0.933283 0.0529111 -0.349212 0.0650685" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0906916 0.0370366 0.001" pos="0.168947 -0.589504 0.860664" quat="-0.101057 0.386113 0.272221 0.875557" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0787328 0.0353985 0.001" pos="0.126607 -0.565989 0.751667" quat="0.424148 0.10667 -0.11285 0.89218" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0812249 0.0316226 0.001" pos="0.0655574 -0.31357 0.701758" quat="0.0402971 0.35675 0.224168 0.90601" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.10413 0.0394819 0.001" pos="0.00185513 -0.566057 0.754897" quat="0.132465 0.396134 0.768869 0.484119" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.112963 0.0387665 0.001" pos="0.381423 -0.634215 0.726732" quat="0.94925 0.230032 0.0688415 -0.203151" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.107523 0.0454417 0.001" pos="0.140137 -0.533501 0.730329" quat="0.809034 0.124919 0.11995 0.561668" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.086235 0.0362971 0.001" pos="-0.0770837 -0.424921 0.695761" quat="0.505177 -0.226986 -0.231267 -0.799868" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0626305 0.0214482 0.001" pos="0.00976373 -0.663241 0.795623" quat="-0.0119288 -0.194559 0.524992 -0.828486" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0476479 0.01811 0.001" pos="-0.138574 -0.687661 0.681411" quat="0.186991 0.239855 -0.378165 0.874354" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.09289 0.0364963 0.001" pos="0.0317759 -0.685292 0.606872" quat="0.953936 -0.266252 0.0928602 -0.102436" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0965594 0.0328255 0.001" pos="0.20065 -0.246321 0.611153" quat="0.809535 0.190446 0.316591 0.456239" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0966343 0.0414375 0.001" pos="0.0448012 -0.669433 0.633164" quat="0.999735 -0.00620937 0.0165878 -0.0147326" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0861739 0.0300497 0.001" pos="0.103899 -0.545647 0.812353" quat="0.750202 -0.195958 -0.215862 0.593466" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0480015 0.0204385 0.001" pos="-0.246115 -0.555907 0.607489" quat="0.67074 -0.250226 -0.376867 -0.587764" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0615059 0.0230109 0.001" pos="-0.00028557 -0.676919 0.654218" quat="0.974312 0.212192 -0.0737178 0.0160269" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0520761 0.0231573 0.001" pos="0.180974 -0.39979 0.655002" quat="0.879848 0.100516 -0.20818 -0.415242" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0409377 0.0164431 0.001" pos="-0.122334 -0.363486 0.663586" quat="0.25947 -0.184476 0.33781 0.885736" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0947299 0.0401918 0.001" pos="0.104588 -0.571352 0.812361" quat="0.314942 0.140156 -0.0555266 0.937062" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.093891 0.0404152 0.001" pos="-0.0125336 -0.767034 0.627479" quat="0.806421 0.273033 -0.029482 -0.523707" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104001 0.0465397 0.001" pos="-0.259247 -0.600631 0.64045" quat="0.651662 -0.138805 -0.421488 -0.615156" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0712449 0.0309184 0.001" pos="0.0598572 -0.574041 0.715432" quat="0.627809 0.0430567 -0.0402688 0.776132" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.053855 0.0172068 0.001" pos="0.141699 -0.586009 0.7715" quat="0.410478 0.086652 -0.162881 0.893011" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114633 0.041689 0.001" pos="0.168198 -0.550803 0.698605" quat="0.892886 -0.050076 0.0403733 0.445665" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.11341 0.0343089 0.001" pos="-0.131792 -0.324132 0.596036" quat="0.357396 -0.174911 0.226591 0.889006" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0417793 0.0150294 0.001" pos="0.0485533 -0.739854 0.786236" quat="0.782738 0.120439 -0.20587 -0.574833" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0441338 0.0192259 0.001" pos="0.206877 -0.553638 0.729035" quat="0.652607 -0.154128 -0.188509 0.717505" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0849221 0.0350409 0.001" pos="0.304329 -0.67435 0.742888" quat="0.849177 0.35431 -0.246673 -0.304162" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0762501 0.0288192 0.001" pos="0.210993 -0.636527 0.792589" quat="0.925755 0.375994 0.0336901 -0.0217217" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0912324 0.0367998 0.001" pos="-0.173091 -0.680041 0.706954" quat="0.1343 0.281411 -0.16645 0.93545" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0990407 0.0349349 0.001" pos="0.18513 -0.722698 0.776854" quat="0.901176 -0.199762 -0.0185539 -0.38423" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0528252 0.0178639 0.001" pos="0.18276 -0.699565 0.81314" quat="0.642394 0.197047 -0.392116 -0.62829" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0576555 0.0242295 0.001" pos="0.251726 -0.63696 0.798894" quat="0.679631 -0.237177 -0.427316 -0.547037" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.123506 0.05 0.001" pos="0.132637 -0.208456 0.587157" quat="0.662014 -0.0873692 0.173041 0.723989" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0581388 0.0199341 0.001" pos="-0.214463 -0.549767 0.631571" quat="0.85198 -0.166692 -0.437022 -0.235277" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.069837 0.0241082 0.001" pos="0.200273 -0.410406 0.660309" quat="0.806619 0.390008 -0.298426 -0.328939" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.119082 0.0490469 0.001" pos="-0.0306867 -0.581487 0.820552" quat="0.21092 0.181313 0.251432 0.927049" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0877092 0.0387648 0.001" pos="-0.0796775 -0.307668 0.607514" quat="0.432612 -0.115853 0.272977 0.851416" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0564136 0.0190932 0.001" pos="0.124854 -0.608973 0.796015" quat="0.155927 0.18605 0.155864 0.957486" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0545052 0.0203508 0.001" pos="-0.211069 -0.517593 0.626219" quat="0.806473 0.375412 -0.356014 0.286219" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0654933 0.0238381 0.001" pos="-0.293102 -0.454257 0.53166" quat="0.434813 -0.225704 -0.0221421 0.871496" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0814478 0.0313833 0.001" pos="-0.297405 -0.485119 0.484064" quat="0.244292 -0.246847 -0.0504263 0.9364" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0848125 0.0313373 0.001" pos="0.0277671 -0.667762 0.615847" quat="0.92798 -0.369214 0.0418228 -0.0280079" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.12098 0.05 0.001" pos="0.0957028 -0.779197 0.780919" quat="0.746322 -0.0613827 -0.202311 -0.631115" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0972118 0.0321412 0.001" pos="-0.123744 -0.471845 0.7411" quat="0.519212 -0.159405 -0.171862 -0.821871" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101024 0.034769 0.001" pos="-0.049076 -0.223997 0.651965" quat="0.678577 0.0833203 0.21071 0.698708" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0807193 0.0242399 0.001" pos="0.146058 -0.543111 0.796569" quat="0.733801 0.312196 0.255379 0.546673" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.10437 0.0423476 0.001" pos="0.244737 -0.353319 0.687971" quat="0.973992 0.0667646 -0.209507 -0.0546703" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0599629 0.0268679 0.001" pos="-0.0123989 -0.696092 0.612721" quat="0.843119 0.489582 -0.0708813 -0.210796" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113996 0.0420992 0.001" pos="-0.354455 -0.531655 0.494552" quat="0.043003 0.16622 0.133444 -0.976071" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0896377 0.0383311 0.001" pos="0.213462 -0.539844 0.827541" quat="0.44965 0.276763 -0.354968 0.771502" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.119027 0.0417527 0.001" pos="0.216567 -0.502052 0.65451" quat="0.72323 -0.302082 -0.150252 0.602586" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0833953 0.0298923 0.001" pos="0.167738 -0.604135 0.840404" quat="0.104625 -0.400411 -0.16757 -0.894788" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.106066 0.0436361 0.001" pos="-0.159622 -0.34248 0.69532" quat="-0.0146626 -0.106075 0.272106 -0.95629" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0595551 0.0246259 0.001" pos="0.0322044 -0.758362 0.769444" quat="0.665802 -0.145164 0.134698 -0.719369" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.117284 0.05 0.001" pos="-0.00721159 -0.726089 0.854055" quat="0.332444 -0.216593 0.0187696 -0.917723" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0691372 0.0219283 0.001" pos="0.10084 -0.568503 0.769874" quat="0.782773 -0.0688293 -0.111208 0.608409" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.099523 0.0339491 0.001" pos="-0.139499 -0.771978 0.636677" quat="0.471498 0.0104828 0.0362503 -0.881059" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0916841 0.0293921 0.001" pos="-0.144187 -0.404187 0.67762" quat="0.307809 -0.232145 0.0232459 -0.9224" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.121812 0.0456065 0.001" pos="0.213369 -0.671241 0.802661" quat="0.966325 0.217703 -0.124146 -0.0583892" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0897986 0.0387968 0.001" pos="0.0221557 -0.599041 0.794537" quat="0.129699 0.325345 0.354667 0.866914" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.104395 0.0386744 0.001" pos="0.269598 -0.474979 0.731836" quat="0.728382 0.132104 0.207158 0.639605" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.117661 0.0493116 0.001" pos="-0.00369607 -0.730581 0.852161" quat="0.360426 -0.205585 -0.0189325 -0.909654" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.104491 0.040214 0.001" pos="-0.183844 -0.44299 0.619786" quat="0.569878 0.650592 0.0640359 0.497864" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0731366 0.029423 0.001" pos="0.217561 -0.297879 0.601244" quat="0.912294 -0.0613953 0.279203 0.293251" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0559059 0.0225072 0.001" pos="0.0883097 -0.707366 0.816187" quat="0.939005 -0.02148 -0.299458 -0.167731" material="leaf"/>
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
    <body name="avocado" pos="-0.0116139 -0.378659 0.532721" quat="0.998968 -0.0424945 -0.0160259 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0178163 0.0178163 0.0254347" pos="0 0 -0.00280215" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0155457 0.0155457 0.0245519" pos="0 0 0.00368501" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0262369 0.00193832 0.0013743 0.0588085" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00193832 0.0013743 0.0588085 0.00775328 0.00549719 0.0913801" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00775328 0.00549719 0.0913801 0.0174449 0.0123687 0.123952" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0314501 0.0130936 0.581896" xyaxes="-0.998721 -0.0505696 0 0.00629036 -0.124231 0.992233" fovy="69.4"/>
  </worldbody>
</mujoco>
