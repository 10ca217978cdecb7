<mujoco model="hard-v2-169">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.344469" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.344469 0.158891 -0.475903 0.579916" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.158891 -0.475903 0.579916 0.199389 -0.435063 0.761369" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.199389 -0.435063 0.761369 0.239994 -0.365202 0.839293" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.199389 -0.435063 0.761369 0.174964 -0.398495 0.869002" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.199389 -0.435063 0.761369 0.270641 -0.426382 0.87612" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.158891 -0.475903 0.579916 0.187268 -0.499203 0.757708" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.187268 -0.499203 0.757708 0.175879 -0.499639 0.872927" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.187268 -0.499203 0.757708 0.259539 -0.515818 0.850641" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.158891 -0.475903 0.579916 0.207348 -0.456719 0.747394" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.207348 -0.456719 0.747394 0.196075 -0.445796 0.863618" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.207348 -0.456719 0.747394 0.223376 -0.484692 0.858855" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.207348 -0.456719 0.747394 0.217395 -0.399487 0.866572" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.344469 -0.014261 -0.456276 0.530335" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.014261 -0.456276 0.530335 -0.0285741 -0.36486 0.605563" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0285741 -0.36486 0.605563 -0.0226735 -0.276986 0.622557" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0285741 -0.36486 0.605563 -0.0600406 -0.330332 0.681844" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.014261 -0.456276 0.530335 -0.0660212 -0.379783 0.608149" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.0660212 -0.379783 0.608149 -0.117749 -0.355892 0.672915" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.0660212 -0.379783 0.608149 -0.121202 -0.342451 0.668831" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0660212 -0.379783 0.608149 -0.123581 -0.347495 0.675673" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.014261 -0.456276 0.530335 -0.0975521 -0.427722 0.651093" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0975521 -0.427722 0.651093 -0.130749 -0.349927 0.72951" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0975521 -0.427722 0.651093 -0.130802 -0.437554 0.742805" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.344469 -0.0574009 -0.531718 0.573892" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0574009 -0.531718 0.573892 -0.0896985 -0.562872 0.720577" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0896985 -0.562872 0.720577 -0.142199 -0.553657 0.811298" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.0896985 -0.562872 0.720577 -0.146527 -0.609172 0.806427" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.0896985 -0.562872 0.720577 -0.0839378 -0.606912 0.819141" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0574009 -0.531718 0.573892 -0.0613913 -0.550661 0.763411" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0613913 -0.550661 0.763411 -0.025515 -0.552077 0.893263" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0613913 -0.550661 0.763411 -0.0692325 -0.513345 0.873867" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0574009 -0.531718 0.573892 -0.167449 -0.514027 0.68713" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.167449 -0.514027 0.68713 -0.259684 -0.52119 0.73034" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.167449 -0.514027 0.68713 -0.205567 -0.535245 0.776995" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.167449 -0.514027 0.68713 -0.187195 -0.500985 0.805845" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.344469 -0.0597642 -0.652183 0.542031" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="-0.0597642 -0.652183 0.542031 -0.179135 -0.658983 0.686363" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.179135 -0.658983 0.686363 -0.211954 -0.690322 0.824992" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.179135 -0.658983 0.686363 -0.227235 -0.697237 0.790799" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.0597642 -0.652183 0.542031 -0.0342466 -0.788362 0.672408" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0342466 -0.788362 0.672408 -0.0734409 -0.856425 0.757177" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0342466 -0.788362 0.672408 -0.0745536 -0.869598 0.763579" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0342466 -0.788362 0.672408 -0.0694122 -0.861334 0.786195" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.012" fromto="0.01 -0.5 0.344469 0.088344 -0.616538 0.563637" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.088344 -0.616538 0.563637 0.144573 -0.591227 0.707529" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.144573 -0.591227 0.707529 0.173011 -0.616807 0.821747" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.144573 -0.591227 0.707529 0.134924 -0.582576 0.800639" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.144573 -0.591227 0.707529 0.15816 -0.593771 0.802662" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00848528" fromto="0.088344 -0.616538 0.563637 0.198281 -0.607268 0.684859" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.198281 -0.607268 0.684859 0.281593 -0.565904 0.743328" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.00489898" fromto="0.198281 -0.607268 0.684859 0.28387 -0.634426 0.757827" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.00489898" fromto="0.198281 -0.607268 0.684859 0.257367 -0.651918 0.766701" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.003" fromto="0.199389 -0.435063 0.761369 0.0450297 -0.37201 0.690394" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0901629 0.0395894 0.001" pos="-0.204563 -0.628816 0.867374" quat="0.745126 0.229307 -0.32361 0.536173" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.041035 0.0182151 0.001" pos="-0.0936702 -0.311509 0.69175" quat="0.721745 0.392299 0.007614 0.5702" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.123147 0.0466218 0.001" pos="-0.101186 -0.630962 0.866572" quat="0.74704 0.558672 -0.121512 0.339194" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0873267 0.0312101 0.001" pos="0.00512431 -0.924822 0.762936" quat="0.88738 -0.253317 0.017254 -0.384823" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0750699 0.0292624 0.001" pos="0.287828 -0.598018 0.822308" quat="0.728469 0.215805 -0.649788 -0.0231742" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0649004 0.0232107 0.001" pos="0.17231 -0.33277 0.823124" quat="0.413443 -0.0427908 -0.291538 0.861533" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0844854 0.0318987 0.001" pos="-0.0774057 -0.382975 0.755836" quat="0.80257 0.174373 -0.569738 -0.0295611" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116735 0.035854 0.001" pos="0.245462 -0.39292 0.879906" quat="0.8557 0.139745 -0.0971781 0.488677" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.106176 0.0341704 0.001" pos="-0.197559 -0.601369 0.850273" quat="0.0538011 -0.177216 -0.280039 -0.941955" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124885 0.0412567 0.001" pos="0.248403 -0.788587 0.747001" quat="0.666697 0.184136 -0.113071 -0.71332" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0507333 0.0214138 0.001" pos="0.274483 -0.509301 0.82183" quat="0.935436 -0.231893 0.0672182 -0.2582" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0690989 0.0237661 0.001" pos="0.194958 -0.398396 0.83421" quat="0.565271 0.265696 -0.103801 0.774015" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0639917 0.0232806 0.001" pos="-0.145565 -0.55947 0.8364" quat="0.775469 -0.397482 -0.0307612 -0.489601" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0497271 0.0188512 0.001" pos="0.0214413 -0.542606 0.829314" quat="0.991921 0.106012 0.0218923 0.0661483" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0887293 0.029219 0.001" pos="0.00981737 -0.570454 0.812789" quat="0.952729 -0.236041 -0.1856 0.0463095" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0975946 0.0301047 0.001" pos="0.0118352 -0.920005 0.750417" quat="0.731036 -0.542875 0.173176 -0.375344" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0670985 0.0293207 0.001" pos="0.104914 -0.65009 0.82974" quat="0.361301 -0.212562 0.0758301 -0.904726" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0783426 0.0329622 0.001" pos="-0.284067 -0.74588 0.739508" quat="0.286868 0.22618 -0.224716 -0.903356" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0621215 0.0265784 0.001" pos="0.278673 -0.392234 0.769183" quat="0.938617 -0.158088 0.0816006 0.295548" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.106314 0.04573 0.001" pos="0.180703 -0.478715 0.744657" quat="0.795826 -0.101286 -0.216346 0.556414" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0922092 0.0281718 0.001" pos="-0.146553 -0.27641 0.658859" quat="0.547304 -0.308236 0.0270912 0.777634" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0988578 0.0323181 0.001" pos="0.0630603 -0.239588 0.676485" quat="0.92263 -0.168806 -0.298966 0.175719" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.058251 0.0189749 0.001" pos="-0.0974371 -0.373771 0.782288" quat="0.827657 -0.0104907 -0.554807 -0.0840403" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0874186 0.0365467 0.001" pos="-0.16427 -0.669172 0.724942" quat="0.487806 0.196375 0.0498175 -0.849117" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.055769 0.0191923 0.001" pos="-0.0673625 -0.377313 0.742692" quat="0.880577 0.239088 -0.364465 0.185974" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0762053 0.0260812 0.001" pos="-0.210721 -0.378291 0.746138" quat="0.0244952 -0.182415 0.374417 -0.908811" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10951 0.0457656 0.001" pos="-0.349294 -0.70615 0.767886" quat="0.0431221 0.0893589 0.0781839 -0.991989" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0838708 0.0352108 0.001" pos="0.364 -0.443763 0.848596" quat="0.981046 0.0983441 0.131576 -0.102788" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0637712 0.0235161 0.001" pos="0.122309 -0.657428 0.807806" quat="0.540197 -0.340826 0.17506 -0.749252" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.085214 0.0382122 0.001" pos="-0.10244 -0.413191 0.75115" quat="0.666122 -0.340682 -0.319895 -0.581278" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0828912 0.0249529 0.001" pos="-0.164592 -0.349316 0.742666" quat="0.499927 0.192979 0.102893 0.838001" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0598268 0.0223548 0.001" pos="-0.267863 -0.55861 0.669158" quat="0.374243 0.238015 0.230279 -0.866177" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0942862 0.034165 0.001" pos="0.140023 -0.716845 0.811023" quat="0.571487 -0.219957 0.198365 -0.765292" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0976663 0.0308002 0.001" pos="-0.162992 -0.452939 0.870589" quat="0.284433 -0.0393886 -0.151784 0.945784" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0470651 0.0182925 0.001" pos="0.26317 -0.685174 0.727449" quat="0.645572 0.418446 -0.320628 -0.552574" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0607476 0.0224867 0.001" pos="-0.084812 -0.487746 0.77475" quat="0.83624 0.315773 -0.365328 -0.259859" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.109965 0.0345706 0.001" pos="-0.18105 -0.551772 0.914321" quat="0.166276 -0.157977 -0.0498979 -0.972063" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110249 0.0383323 0.001" pos="-0.305956 -0.516284 0.704444" quat="-0.00676737 -0.0716386 -0.411568 0.908534" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0498159 0.022405 0.001" pos="-0.128228 -0.306923 0.615596" quat="0.456237 -0.266898 0.00239656 0.848886" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0769004 0.0258628 0.001" pos="-0.259318 -0.444147 0.809505" quat="0.326451 -0.0321464 -0.152798 0.932228" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0435713 0.0195429 0.001" pos="0.0136515 -0.576884 0.843356" quat="0.94582 -0.236985 0.0586811 -0.214054" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0655082 0.0269263 0.001" pos="-0.192416 -0.604724 0.794781" quat="0.611811 0.378741 0.0212207 0.694113" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0886341 0.0266057 0.001" pos="-0.139993 -0.665209 0.706827" quat="0.568107 -0.0697219 0.392003 -0.720227" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0603964 0.0228183 0.001" pos="-0.111902 -0.285288 0.65943" quat="0.613395 0.309036 0.33417 0.645425" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.10604 0.041963 0.001" pos="0.114625 -0.442459 0.870387" quat="0.0191489 0.278295 0.397094 0.874358" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0451304 0.0156145 0.001" pos="-0.126429 -0.504018 0.868274" quat="0.109498 0.0695119 0.0773808 0.988529" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.048284 0.0163525 0.001" pos="0.336593 -0.62775 0.724494" quat="0.940471 0.209135 0.267808 -0.00740297" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0841318 0.0274462 0.001" pos="-0.209888 -0.38235 0.648134" quat="0.198769 0.0178218 0.47525 -0.856919" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0612623 0.0188778 0.001" pos="0.180569 -0.326076 0.827907" quat="0.391893 0.170966 0.218519 0.877177" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0723654 0.0257496 0.001" pos="-0.244981 -0.461256 0.7609" quat="0.419941 -0.11224 -0.466454 0.770371" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.101965 0.0334052 0.001" pos="0.379086 -0.434478 0.836772" quat="0.982982 -0.102583 0.151348 -0.0177806" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0422066 0.0184516 0.001" pos="0.137638 -0.526263 0.807842" quat="0.722001 0.0311033 -0.0772455 0.686863" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0676766 0.0223949 0.001" pos="-0.193369 -0.323317 0.688344" quat="0.28546 -0.109358 0.294826 0.905335" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0430885 0.0181545 0.001" pos="0.181634 -0.359288 0.809331" quat="0.672202 0.0129082 0.0873487 0.735084" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0915923 0.0307098 0.001" pos="0.0545105 -0.593342 0.805353" quat="0.00420603 -0.199906 -0.00616139 -0.979787" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.11184 0.0434499 0.001" pos="-0.147959 -0.671928 0.886524" quat="0.837342 0.33371 -0.347901 0.257801" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.102535 0.044167 0.001" pos="-0.342301 -0.703588 0.76894" quat="0.0445015 0.0831046 0.183389 -0.97851" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.117421 0.0460814 0.001" pos="-0.142937 -0.442172 0.834154" quat="0.76714 0.314634 -0.221324 0.513339" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0834778 0.0363734 0.001" pos="0.0505435 -0.240548 0.574254" quat="0.934943 0.0275461 0.259739 0.240123" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0794421 0.0345943 0.001" pos="-0.0858276 -0.518557 0.717678" quat="0.682312 0.414806 -0.45258 -0.396935" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0628153 0.0266696 0.001" pos="-0.205578 -0.55366 0.770235" quat="-0.00374943 -0.13875 -0.119397 0.983097" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0912993 0.04096 0.001" pos="0.218257 -0.475596 0.940776" quat="0.69415 -0.149022 -0.374828 -0.596198" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0435747 0.0150161 0.001" pos="-0.126273 -0.851606 0.796353" quat="0.080945 0.0898636 0.0303178 0.992196" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.10819 0.0420545 0.001" pos="0.0585003 -0.393257 0.843432" quat="0.0572119 -0.00376551 -0.100786 0.993255" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104893 0.0332361 0.001" pos="-0.0677232 -0.398213 0.754288" quat="0.745872 -0.247289 -0.500895 -0.362806" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.119071 0.0411785 0.001" pos="0.323326 -0.333538 0.83065" quat="0.948433 -0.0620281 0.0169119 0.31039" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.104826 0.0408525 0.001" pos="0.232604 -0.769092 0.770626" quat="0.629166 0.0286575 -0.0613017 -0.774319" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114242 0.0460183 0.001" pos="0.221679 -0.486153 0.95169" quat="0.824611 -0.0272264 -0.373949 -0.423602" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101043 0.038179 0.001" pos="-0.159034 -0.578112 0.888038" quat="0.318318 -0.0468787 -0.49526 -0.806966" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0574074 0.0232967 0.001" pos="-0.107919 -0.379174 0.695242" quat="0.34455 -0.143684 -0.0948918 -0.922841" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.119367 0.0498002 0.001" pos="0.168938 -0.28706 0.821826" quat="0.562072 -0.108358 -0.0302162 0.819403" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.113298 0.0497263 0.001" pos="0.360413 -0.42903 0.785088" quat="0.98411 0.0916896 0.151792 -0.0089053" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.113342 0.0349042 0.001" pos="0.238419 -0.606265 0.891075" quat="0.856822 -0.0449225 -0.145036 -0.49275" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0691143 0.025459 0.001" pos="-0.200128 -0.343555 0.641029" quat="0.0203984 -0.2111 -0.0165267 0.977112" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0688839 0.0265526 0.001" pos="-0.156515 -0.882691 0.751434" quat="0.0683555 0.0823985 -0.129302 -0.985809" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.097958 0.0315027 0.001" pos="0.0195798 -0.639671 0.806036" quat="0.951843 0.239664 -0.077148 -0.174939" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0700094 0.0275743 0.001" pos="0.254772 -0.494991 0.923738" quat="0.509261 -0.383818 0.0301312 -0.769695" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0994561 0.0368227 0.001" pos="-0.261181 -0.606598 0.707466" quat="0.359765 0.194523 -0.222553 -0.884986" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0455524 0.015 0.001" pos="-0.0922089 -0.387227 0.711338" quat="0.756108 0.2098 -0.609138 -0.115049" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0843467 0.031682 0.001" pos="0.0434577 -0.233859 0.564922" quat="0.851534 -0.330302 0.197967 0.355808" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.116596 0.0354931 0.001" pos="0.0405373 -0.445867 0.881311" quat="0.956025 0.00247848 -0.0742705 0.283714" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0779146 0.0261923 0.001" pos="-0.207503 -0.503158 0.775049" quat="0.28225 -0.148696 -0.0923481 0.943237" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.099801 0.0309705 0.001" pos="-0.115982 -0.416858 0.837947" quat="0.877041 -0.202381 -0.242889 0.361727" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.103111 0.0451575 0.001" pos="-0.187545 -0.437996 0.703266" quat="0.439585 0.0440439 -0.435197 -0.784492" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0946677 0.0333004 0.001" pos="-0.150034 -0.585712 0.8636" quat="0.202316 -0.270344 0.227221 -0.913429" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0718966 0.024269 0.001" pos="0.239023 -0.622719 0.806562" quat="0.980642 -0.0846865 -0.0332044 -0.173398" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11488 0.0487216 0.001" pos="0.0727954 -0.216517 0.558542" quat="0.829608 -0.423412 0.122053 0.342893" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0934496 0.0290451 0.001" pos="0.128378 -0.45301 0.889086" quat="0.0938718 0.258661 0.12639 0.953052" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.054264 0.0185878 0.001" pos="0.185169 -0.330157 0.840114" quat="0.398211 0.0363213 -0.201566 0.894137" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.112187 0.0486539 0.001" pos="-0.169289 -0.547918 0.892704" quat="0.2437 0.324154 0.0285804 0.913629" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0402601 0.015 0.001" pos="0.155938 -0.629254 0.821454" quat="0.830354 0.0255244 -0.242226 -0.501186" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0836852 0.0301093 0.001" pos="0.256868 -0.745922 0.743919" quat="0.719424 -0.0299167 0.148215 -0.677914" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0472101 0.0212235 0.001" pos="-0.223883 -0.740547 0.737061" quat="0.547203 0.262179 -0.208233 -0.767117" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.123106 0.0375707 0.001" pos="0.247611 -0.503611 0.945309" quat="0.767369 -0.157517 -0.329356 -0.527122" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.101518 0.0354482 0.001" pos="-0.187271 -0.448281 0.802757" quat="0.442865 0.3102 0.5007 0.675978" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0793792 0.0317451 0.001" pos="0.223255 -0.578532 0.833636" quat="0.961041 0.210608 -0.168899 0.0593091" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0557642 0.0219755 0.001" pos="-0.169857 -0.569371 0.79529" quat="0.758865 0.0407516 -0.289245 -0.582066" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110945 0.0370797 0.001" pos="0.2708 -0.749492 0.8073" quat="0.661442 -0.103508 -0.184472 -0.719549" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.12289 0.05 0.001" pos="-0.0928092 -0.587173 0.844831" quat="0.865081 -0.283274 -0.129444 -0.393237" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0908857 0.0278852 0.001" pos="-0.111999 -0.243129 0.651716" quat="0.4883 -0.127328 0.0669111 0.86074" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0788772 0.0272726 0.001" pos="0.275403 -0.428974 0.862157" quat="0.810891 0.0675485 -0.151978 0.561067" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0708354 0.028679 0.001" pos="-0.0850162 -0.543366 0.872889" quat="0.858556 -0.292242 -0.415514 -0.0694544" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0450752 0.0191947 0.001" pos="0.274559 -0.407674 0.869684" quat="0.947686 -0.29309 -0.112746 -0.0572467" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.105366 0.0375651 0.001" pos="0.280927 -0.537302 0.921716" quat="0.67972 -0.284091 0.00396944 -0.676208" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.101293 0.0396265 0.001" pos="0.361062 -0.543333 0.664782" quat="0.824579 0.435232 0.357349 -0.0542656" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0678111 0.0222811 0.001" pos="0.349856 -0.652589 0.711204" quat="0.92901 -0.188015 0.314039 -0.0544925" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0637003 0.0250628 0.001" pos="-0.0619832 -0.386012 0.737429" quat="0.665599 -0.211272 -0.32874 -0.635824" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.089671 0.0316617 0.001" pos="0.152394 -0.492145 0.792145" quat="0.679553 -0.194006 -0.375215 0.599819" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0835187 0.0316223 0.001" pos="-0.140309 -0.636864 0.855259" quat="0.912281 0.0192238 -0.306118 0.271415" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0632826 0.0223592 0.001" pos="-0.0313649 -0.627342 0.904489" quat="0.692076 -0.0275342 -0.165052 -0.702162" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0751787 0.0228243 0.001" pos="-0.283148 -0.742954 0.813815" quat="0.308205 0.0686771 -0.0856039 -0.944968" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.107883 0.0349749 0.001" pos="-0.0862992 -0.637267 0.871537" quat="0.607158 -0.557359 -0.0212622 -0.565914" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.10013 0.0366294 0.001" pos="-0.281639 -0.431605 0.785328" quat="0.469578 0.333002 -0.0017859 0.817681" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0714771 0.0316208 0.001" pos="-0.192843 -0.774013 0.795397" quat="0.806828 -0.15956 0.0191405 -0.56851" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0420299 0.0187373 0.001" pos="-0.0770452 -0.440916 0.753941" quat="0.947544 -0.0345922 -0.311023 -0.0650199" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0596392 0.0207474 0.001" pos="0.114079 -0.653164 0.849607" quat="0.289898 -0.145536 -0.177331 -0.929157" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0834526 0.0302289 0.001" pos="-0.256424 -0.616468 0.758654" quat="0.405544 0.263966 -0.339395 -0.80664" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0823954 0.0268488 0.001" pos="-0.217228 -0.627895 0.858456" quat="0.740588 0.0539178 -0.431709 0.512103" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0555625 0.0249168 0.001" pos="-0.0214996 -0.853683 0.796838" quat="0.847656 0.295191 -0.425788 0.114224" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0886921 -0.33256 0.3" quat="0.944623 0 0 -0.328158" material="board"/>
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
    <body name="avocado" pos="0.0213079 -0.37256 0.587227" quat="0.993359 0.0383613 0.108472 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199009 0.0199009 0.0203879" pos="0 0 -0.00375013" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159302 0.0159302 0.0192064" pos="0 0 0.00493167" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0221381 0.000103909 0.000956507 0.0499274" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000103909 0.000956507 0.0499274 0.000415638 0.00382603 0.0777167" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000415638 0.00382603 0.0777167 0.000935185 0.00860856 0.105506" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0361687 -0.0428812 0.58166" xyaxes="-0.999764 0.0217404 0 0.00210597 0.0968464 0.995297" fovy="69.4"/>
  </worldbody>
</mujoco>
