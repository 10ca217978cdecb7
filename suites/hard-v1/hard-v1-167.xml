<mujoco model="hard-v1-167">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.318587" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.318587 0.0922959 -0.541899 0.523355" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0922959 -0.541899 0.523355 0.115804 -0.479617 0.686728" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.115804 -0.479617 0.686728 0.109309 -0.485118 0.825148" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.115804 -0.479617 0.686728 0.195947 -0.451799 0.798807" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0922959 -0.541899 0.523355 0.191999 -0.478735 0.650552" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.191999 -0.478735 0.650552 0.230842 -0.389117 0.705172" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.191999 -0.478735 0.650552 0.268658 -0.472878 0.749274" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.191999 -0.478735 0.650552 0.219008 -0.462442 0.755724" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0922959 -0.541899 0.523355 0.20961 -0.550274 0.625766" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.20961 -0.550274 0.625766 0.272675 -0.502534 0.67883" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.20961 -0.550274 0.625766 0.265643 -0.60037 0.705046" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.318587 0.0433943 -0.41728 0.503095" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0433943 -0.41728 0.503095 0.0824177 -0.284812 0.567438" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0824177 -0.284812 0.567438 0.0863951 -0.274805 0.582225" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0824177 -0.284812 0.567438 0.0914709 -0.275001 0.57362" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0824177 -0.284812 0.567438 0.0899612 -0.27501 0.580729" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0433943 -0.41728 0.503095 0.0294551 -0.318366 0.58374" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0294551 -0.318366 0.58374 0.0487626 -0.280351 0.660588" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0294551 -0.318366 0.58374 0.0472152 -0.274392 0.611808" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0294551 -0.318366 0.58374 0.00314447 -0.275489 0.629809" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0433943 -0.41728 0.503095 0.0890858 -0.277989 0.562152" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.318587 -0.0689457 -0.482701 0.486403" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="-0.0689457 -0.482701 0.486403 -0.120563 -0.381515 0.552493" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.120563 -0.381515 0.552493 -0.179394 -0.296484 0.553064" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.120563 -0.381515 0.552493 -0.131095 -0.314192 0.621981" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.120563 -0.381515 0.552493 -0.172122 -0.315507 0.569535" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0689457 -0.482701 0.486403 -0.112692 -0.486584 0.596032" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.112692 -0.486584 0.596032 -0.168194 -0.488853 0.650355" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.112692 -0.486584 0.596032 -0.164228 -0.504171 0.661051" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.318587 -0.103629 -0.632741 0.516702" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="-0.103629 -0.632741 0.516702 -0.192744 -0.776655 0.566772" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.192744 -0.776655 0.566772 -0.294663 -0.825816 0.580324" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.192744 -0.776655 0.566772 -0.22759 -0.881783 0.584626" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.192744 -0.776655 0.566772 -0.238973 -0.855024 0.647889" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.103629 -0.632741 0.516702 -0.177614 -0.764125 0.566892" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.177614 -0.764125 0.566892 -0.243279 -0.853791 0.560115" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.177614 -0.764125 0.566892 -0.23381 -0.874878 0.551774" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.177614 -0.764125 0.566892 -0.265642 -0.832307 0.580131" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.318587 0.0150587 -0.618215 0.511202" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0150587 -0.618215 0.511202 -0.0264657 -0.606296 0.649815" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0264657 -0.606296 0.649815 -0.0882454 -0.601083 0.732032" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0264657 -0.606296 0.649815 -0.012349 -0.628648 0.749944" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0264657 -0.606296 0.649815 -0.0949332 -0.586935 0.741189" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="0.0150587 -0.618215 0.511202 -0.0469607 -0.628763 0.647374" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="-0.0469607 -0.628763 0.647374 -0.115686 -0.662092 0.714718" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.0469607 -0.628763 0.647374 -0.109684 -0.592514 0.732104" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="0.110242 -0.494354 0.648072 -0.0102385 -0.37497 0.619895" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0974101 0.0376507 0.001" pos="0.0126543 -0.730465 0.71876" quat="0.791689 0.057552 -0.0379749 -0.607021" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.11268 0.038711 0.001" pos="0.0578019 -0.373042 0.85331" quat="0.437212 0.325877 0.288358 0.787083" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0459175 0.015 0.001" pos="-0.100444 -0.644547 0.742278" quat="0.506442 -0.274981 0.0995295 -0.81117" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0703558 0.0302145 0.001" pos="-0.015567 -0.539384 0.729889" quat="0.828736 0.0942688 -0.301096 0.462224" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0800347 0.0256802 0.001" pos="0.0569464 -0.567627 0.738354" quat="0.902249 0.28058 -0.0536465 0.323023" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.108895 0.0335725 0.001" pos="0.0411761 -0.388195 0.705984" quat="0.70868 0.105322 -0.565908 -0.407956" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0607479 0.0242588 0.001" pos="-0.217385 -0.512321 0.611361" quat="0.0429094 0.226407 -0.201919 -0.951907" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.10342 0.0435681 0.001" pos="-0.0918352 -0.476377 0.741302" quat="0.754189 0.0463654 -0.0191428 0.654739" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.107902 0.047854 0.001" pos="-0.197201 -0.84485 0.763026" quat="0.773799 0.266786 -0.524543 0.234339" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0575469 0.0228684 0.001" pos="-0.134059 -0.538266 0.679194" quat="0.599756 -0.468874 -0.0827339 -0.643122" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.111776 0.0418627 0.001" pos="0.231675 -0.551786 0.841349" quat="0.47132 -0.363314 -0.164024 -0.786738" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113173 0.05 0.001" pos="-0.151361 -0.204783 0.559233" quat="0.648251 -0.00554655 0.364904 0.66827" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10665 0.0329064 0.001" pos="-0.0735061 -0.332102 0.701963" quat="0.258072 -0.330811 -0.0477039 -0.90647" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0764297 0.0298965 0.001" pos="-0.202389 -0.271772 0.469802" quat="0.515007 -0.310226 0.516726 0.609526" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0619186 0.0213625 0.001" pos="-0.035 -0.559364 0.763361" quat="0.343947 0.507665 0.327603 0.718785" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0408117 0.0181032 0.001" pos="-0.137064 -0.488224 0.690451" quat="0.744013 -0.330696 -0.530988 -0.234812" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0832808 0.0298052 0.001" pos="-0.0720019 -0.692403 0.740653" quat="0.67276 0.0941965 -0.391749 -0.620527" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0998313 0.0438288 0.001" pos="-0.297393 -0.852057 0.464539" quat="-0.0122248 0.480291 -0.101822 -0.871093" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0577404 0.0182458 0.001" pos="-0.231115 -0.840131 0.495054" quat="0.435155 0.461834 0.327778 -0.699936" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0444321 0.0192723 0.001" pos="-0.142679 -0.262114 0.555652" quat="0.764363 -0.323773 -0.242659 0.502033" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.107641 0.0393946 0.001" pos="-0.105242 -0.373697 0.715211" quat="0.752482 -0.162586 -0.545114 -0.331946" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0402217 0.0155674 0.001" pos="-0.190844 -0.512917 0.611487" quat="0.131246 0.228606 -0.077286 -0.96153" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0620094 0.0272614 0.001" pos="-0.35407 -0.784504 0.557676" quat="0.283409 -0.135786 0.0575792 0.94759" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.086985 0.0274953 0.001" pos="0.0641588 -0.178753 0.553838" quat="0.557709 0.234645 0.450188 0.656683" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.105715 0.042907 0.001" pos="0.207283 -0.422739 0.83474" quat="0.427229 0.309398 -0.374045 0.762783" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.117627 0.0414079 0.001" pos="0.205637 -0.581001 0.773978" quat="0.832581 0.139656 -0.261921 -0.467656" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.119341 0.0451557 0.001" pos="0.22892 -0.439542 0.865934" quat="0.786108 0.572025 -0.0235945 0.23295" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0844338 0.0294513 0.001" pos="-0.151749 -0.399226 0.659584" quat="0.321572 -0.504098 -0.144442 -0.788424" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.100216 0.0427516 0.001" pos="-0.217973 -0.592363 0.692759" quat="-0.0602113 -0.162582 -0.34558 0.922234" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0758296 0.0329473 0.001" pos="-0.20235 -0.920507 0.512703" quat="0.743473 -0.235158 0.583227 -0.227583" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0993738 0.0420065 0.001" pos="-0.118337 -0.77641 0.712357" quat="0.686932 0.128588 -0.117062 -0.70561" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0922646 0.030234 0.001" pos="-0.104117 -0.700899 0.7131" quat="0.551281 0.0436234 -0.194215 -0.810226" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0930827 0.037045 0.001" pos="0.249929 -0.361832 0.773516" quat="0.792772 -0.350429 -0.0732331 0.493304" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0949953 0.0324018 0.001" pos="-0.306203 -0.867843 0.484262" quat="0.203266 0.523741 0.0126098 -0.827175" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0566772 0.0208699 0.001" pos="0.169331 -0.518064 0.745017" quat="0.35081 -0.343056 0.0913966 -0.86654" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0764784 0.030893 0.001" pos="-0.0356776 -0.625625 0.796733" quat="0.840977 0.172294 -0.510475 -0.0498665" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0806672 0.0291738 0.001" pos="-0.258976 -0.315325 0.51787" quat="0.0739654 0.174042 0.240055 -0.952162" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0881313 0.0334366 0.001" pos="-0.204064 -0.946538 0.550285" quat="0.800445 0.197055 -0.0771562 -0.560806" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0695713 0.023252 0.001" pos="-0.0646656 -0.577514 0.791867" quat="0.424977 0.104158 -0.398307 0.806162" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.114251 0.0476582 0.001" pos="0.205267 -0.573444 0.809906" quat="0.787825 -0.175299 -0.131161 -0.575672" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.124784 0.0483503 0.001" pos="-0.224271 -0.296169 0.68667" quat="0.0992909 0.515865 0.0638134 0.8485" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.073394 0.027878 0.001" pos="0.0419484 -0.696722 0.743158" quat="0.870281 0.231709 -0.100635 -0.42284" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0686831 0.0266233 0.001" pos="0.164829 -0.285739 0.574593" quat="0.891029 -0.436019 -0.12617 -0.00598409" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105853 0.0428537 0.001" pos="-0.107615 -0.566172 0.747979" quat="0.85679 -0.0115589 -0.41564 -0.304993" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0819057 0.0283281 0.001" pos="0.250493 -0.547323 0.746803" quat="0.622802 -0.397529 -0.47417 -0.478802" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.120788 0.0429118 0.001" pos="-0.263329 -0.292775 0.644205" quat="0.0952762 0.0633175 -0.21422 0.970063" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0658576 0.0242167 0.001" pos="0.0467688 -0.203676 0.639329" quat="0.604055 -0.361727 -0.236452 0.669598" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.117594 0.0445797 0.001" pos="-0.0336352 -0.170609 0.595268" quat="0.363664 -0.250735 -0.38666 0.809552" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.05204 0.01948 0.001" pos="-0.217079 -0.876509 0.52093" quat="0.639976 0.260634 0.422741 -0.586337" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0472774 0.0166892 0.001" pos="-0.184935 -0.302797 0.599671" quat="0.221875 0.0129005 0.315368 0.922577" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.103863 0.0449169 0.001" pos="0.03877 -0.187817 0.503282" quat="0.525396 -0.110922 0.305311 0.78641" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.072549 0.0317128 0.001" pos="-0.242896 -0.921608 0.509315" quat="0.027371 0.637941 -0.350153 -0.685329" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.115212 0.0390376 0.001" pos="0.306216 -0.713272 0.654428" quat="0.801287 0.117198 0.160013 -0.564446" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0729746 0.0272986 0.001" pos="-0.12882 -0.518634 0.71569" quat="0.737545 -0.322752 -0.420968 -0.417905" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.054791 0.0237907 0.001" pos="0.225675 -0.495598 0.792327" quat="0.163652 -0.502276 0.0344237 -0.848382" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0943336 0.0336782 0.001" pos="-0.101139 -0.277804 0.607951" quat="0.009904 -0.0704009 -0.128045 0.989217" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0795073 0.0250415 0.001" pos="-0.20109 -0.643589 0.678727" quat="0.140197 -0.168835 0.211122 0.952506" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0467665 0.0178294 0.001" pos="-0.209012 -0.916468 0.573109" quat="0.799198 0.0540534 -0.233493 -0.551219" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0614234 0.0249901 0.001" pos="-0.0221495 -0.275813 0.676184" quat="0.210801 0.158874 -0.494926 0.827871" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105405 0.0414611 0.001" pos="-0.255029 -0.425822 0.655017" quat="0.346177 0.0169449 0.107747 0.931807" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0596983 0.0260661 0.001" pos="-0.13298 -0.660817 0.7288" quat="0.403826 0.193628 -0.342443 -0.825933" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0861354 0.0365312 0.001" pos="0.246113 -0.432744 0.616785" quat="0.59583 -0.42229 -0.183987 0.65788" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0415707 0.0181235 0.001" pos="0.26868 -0.526501 0.733974" quat="0.815888 0.0874307 -0.166118 -0.54689" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0901462 0.0296997 0.001" pos="-0.0354869 -0.728142 0.740975" quat="0.630578 -0.0490935 0.0147059 -0.774432" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0409604 0.0151295 0.001" pos="-0.32271 -0.802981 0.612477" quat="0.21793 0.287879 -0.182945 0.91442" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.079593 0.0260414 0.001" pos="-0.00523323 -0.209984 0.576502" quat="0.439644 0.23917 0.641249 0.581645" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0514873 0.0190163 0.001" pos="-0.262482 -0.794361 0.620771" quat="-0.180938 -0.348589 0.425559 -0.815259" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.043251 0.015 0.001" pos="0.211313 -0.526166 0.710959" quat="0.619978 -0.292586 -0.0885898 -0.722615" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0916752 0.0316862 0.001" pos="-0.22533 -0.563468 0.608405" quat="0.403498 0.102998 0.114492 -0.901927" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103229 0.0420905 0.001" pos="-0.281227 -0.865303 0.641036" quat="0.349963 -0.285504 -0.235968 -0.860426" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0944162 0.0348808 0.001" pos="-0.267721 -0.869049 0.457113" quat="0.131274 0.523194 0.0580126 -0.840041" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118528 0.0402798 0.001" pos="-0.229236 -0.907622 0.514304" quat="0.577886 0.331505 -0.067548 -0.742691" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0467698 0.0197142 0.001" pos="-0.0737652 -0.621132 0.765623" quat="0.733705 -0.350072 -0.413046 -0.410512" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0973962 0.0307783 0.001" pos="0.286025 -0.408957 0.623604" quat="0.746168 -0.184685 0.139225 0.624292" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0529727 0.0192792 0.001" pos="0.278563 -0.362718 0.666323" quat="0.907695 -0.188869 0.242065 0.286046" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.114676 0.0375879 0.001" pos="-0.287839 -0.307543 0.595065" quat="0.0681061 0.154148 -0.20166 0.964849" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120226 0.05 0.001" pos="-0.13689 -0.883307 0.716448" quat="0.908557 -0.102142 -0.333384 -0.230103" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0937587 0.0297704 0.001" pos="-0.212002 -0.935687 0.495431" quat="0.670724 0.32804 0.313612 -0.586657" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116151 0.0457085 0.001" pos="-0.231949 -0.571499 0.57765" quat="0.374063 0.0329579 0.438047 -0.816765" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.102142 0.0447423 0.001" pos="0.193123 -0.43123 0.689965" quat="0.570376 0.0315358 -0.285483 0.76953" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0947507 0.0316895 0.001" pos="-0.0945004 -0.48305 0.731219" quat="0.834757 0.144365 -0.506086 0.161914" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.118836 0.0379229 0.001" pos="-0.0745511 -0.647061 0.835806" quat="0.781145 0.110348 -0.599039 0.137071" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.113112 0.0468704 0.001" pos="-0.215695 -0.973685 0.595854" quat="0.635367 0.451624 -0.493619 -0.385597" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.087662 0.0297676 0.001" pos="-0.211699 -0.270451 0.584756" quat="0.256177 -0.180428 -0.186412 0.931166" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.098715 0.0362916 0.001" pos="-0.201149 -0.587498 0.722644" quat="0.351486 0.0260404 -0.029862 0.935354" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0593791 0.0232421 0.001" pos="-0.0767566 -0.579992 0.720906" quat="0.338949 0.119291 -0.432228 0.82708" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0598079 0.0193526 0.001" pos="0.336236 -0.591571 0.685387" quat="0.82795 -0.547019 0.0688685 0.102597" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0788253 0.0299263 0.001" pos="-0.227329 -0.875009 0.601334" quat="0.650682 0.109688 -0.368942 -0.654571" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0488609 0.016468 0.001" pos="-0.0946693 -0.623233 0.784394" quat="0.647009 -0.42699 -0.300873 -0.555458" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0923908 0.0337589 0.001" pos="-0.291159 -0.861864 0.511781" quat="0.0314493 0.353286 -0.327583 -0.875722" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0915921 0.0306474 0.001" pos="-0.327468 -0.86559 0.598328" quat="0.118511 0.165016 -0.0459867 -0.978065" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.04516 0.0153569 0.001" pos="-0.132344 -0.64414 0.73803" quat="0.462615 -0.0751855 -0.236797 -0.851035" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0455324 0.0165416 0.001" pos="0.0413572 -0.650436 0.739754" quat="0.914728 -0.347279 0.0606295 -0.197467" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0657895 0.0262068 0.001" pos="-0.32069 -0.833591 0.639249" quat="-0.0680039 -0.3933 0.175788 -0.899883" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0753215 0.0231471 0.001" pos="-0.131419 -0.270523 0.513349" quat="0.771515 -0.0727102 0.297108 0.557857" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0825494 0.032782 0.001" pos="-0.0881615 -0.497114 0.715541" quat="0.63794 -0.111892 -0.165417 0.743741" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0890865 0.0329365 0.001" pos="-0.20686 -0.939037 0.582393" quat="0.769404 -0.192677 0.0194932 -0.608698" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.090436 0.0368947 0.001" pos="-0.164536 -0.618761 0.666427" quat="0.117335 0.160907 0.226004 -0.953553" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0532762 0.0223459 0.001" pos="0.324938 -0.447935 0.72184" quat="0.878394 0.396788 0.247987 0.0973966" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0854684 0.0319968 0.001" pos="0.363965 -0.513915 0.638451" quat="0.939721 0.266922 0.182036 -0.111982" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0805259 0.0258844 0.001" pos="-0.134582 -0.348997 0.710622" quat="0.418845 -0.553175 -0.198451 -0.692231" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0937397 0.0410987 0.001" pos="-0.203534 -0.953786 0.544443" quat="0.814334 -0.140042 0.180263 -0.533624" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.121807 0.05 0.001" pos="0.172298 -0.641174 0.784614" quat="0.128841 -0.433918 0.17918 -0.873504" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.102117 0.032081 0.001" pos="0.0341372 -0.172302 0.626545" quat="0.672408 -0.000281308 0.129584 0.72875" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0419635 0.0155169 0.001" pos="-0.27442 -0.878725 0.512013" quat="0.0895958 0.368134 0.131242 -0.916093" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.106181 0.0460815 0.001" pos="-0.275073 -0.288821 0.611776" quat="0.0485884 0.261054 0.135641 0.954511" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0780024 0.033652 0.001" pos="0.110265 -0.220154 0.492466" quat="0.783476 -0.0052186 0.475518 0.400026" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0533686 0.0170267 0.001" pos="-0.187824 -0.894125 0.649787" quat="0.758571 -0.501571 0.133333 -0.393979" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0608838 0.0238748 0.001" pos="-0.232852 -0.330714 0.602424" quat="0.0188532 -0.241649 0.12181 -0.962503" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0998953 0.0312112 0.001" pos="0.0408608 -0.171136 0.56272" quat="0.549394 0.00329184 0.159419 0.820208" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0616753 0.0224416 0.001" pos="0.0408337 -0.516713 0.839001" quat="0.230289 -0.0209295 -0.308409 -0.922721" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0638995 0.0204413 0.001" pos="0.112404 -0.21378 0.539806" quat="0.811723 -0.0812364 0.21525 0.536819" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0562313 0.0200069 0.001" pos="-0.293287 -0.846841 0.606109" quat="0.1128 0.123811 0.114217 -0.979235" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0777018 0.0276052 0.001" pos="-0.258092 -0.893407 0.517404" quat="0.635524 0.277895 0.218051 -0.68654" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.102128 0.0407759 0.001" pos="0.171022 -0.389637 0.824789" quat="0.869523 0.0125672 -0.168305 0.464162" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0590944 0.0202181 0.001" pos="0.265645 -0.45489 0.773854" quat="0.973928 -0.147633 0.172183 0.00468696" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0888679 0.0369497 0.001" pos="-0.162328 -0.956209 0.6135" quat="0.855318 0.283641 -0.274954 -0.335231" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0472882 0.0193996 0.001" pos="0.10844 -0.424719 0.825412" quat="0.697436 -0.00720842 -0.210407 0.685025" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0463682 0.0183509 0.001" pos="-0.125517 -0.555514 0.700386" quat="0.263896 -0.247545 -0.200583 0.91041" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.110142 0.0436983 0.001" pos="-0.358783 -0.8231 0.663201" quat="-0.0531445 0.353602 0.239694 0.902601" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.080199 0.0343581 0.001" pos="0.349461 -0.529299 0.637747" quat="0.944616 0.262611 0.137688 -0.140636" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.109863 0.0405478 0.001" pos="0.364936 -0.531429 0.736331" quat="0.874037 0.365607 -0.00954215 0.319844" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0570908 0.023332 0.001" pos="0.132104 -0.550709 0.801384" quat="0.802985 -0.0213432 -0.120492 -0.583302" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.083881 0.0371966 0.001" pos="0.0224808 -0.195285 0.559776" quat="0.512244 -0.343402 -0.0303366 0.786614" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0914766 0.0279319 0.001" pos="-0.155116 -0.896716 0.68328" quat="0.921997 -0.0649312 -0.234178 -0.301441" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.113092 0.0375936 0.001" pos="0.142279 -0.36371 0.794798" quat="0.768925 0.157988 -0.0655371 0.616035" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0794464 0.0270412 0.001" pos="-0.273008 -0.298709 0.561589" quat="-0.0113428 -0.0445716 0.420677 -0.906044" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0869249 0.0324051 0.001" pos="-0.0819053 -0.231034 0.58952" quat="0.75557 0.412818 0.389478 0.327111" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.102429 0.0379311 0.001" pos="-0.339599 -0.876982 0.507261" quat="0.065983 0.187109 0.184151 -0.962666" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0755955 0.0312524 0.001" pos="-0.134653 -0.621521 0.651398" quat="0.067565 0.19372 -0.157465 -0.965977" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0832478 0.0329773 0.001" pos="-0.264138 -0.863691 0.501565" quat="0.0879515 0.465219 -0.223608 -0.85196" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0442756 0.0186445 0.001" pos="-0.21806 -0.902439 0.503389" quat="0.719578 0.320122 0.34462 -0.510849" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0637301 0.0196922 0.001" pos="-0.0404441 -0.576386 0.78904" quat="0.817504 -0.306062 -0.482855 -0.0697493" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0759126 0.0241247 0.001" pos="0.271894 -0.500665 0.788354" quat="0.956001 -0.0612729 0.0778318 -0.276134" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0731524 0.0291599 0.001" pos="-0.256561 -0.929045 0.603453" quat="0.617483 0.136429 0.244811 -0.734962" material="leaf"/>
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
    <body name="avocado" pos="0.00547296 -0.38508 0.538047" quat="0.999897 0.0138058 -0.00404283 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186283 0.0186283 0.0287729" pos="0 0 -0.000539563" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0181879 0.0181879 0.0286029" pos="0 0 0.000709562" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0273125 -0.00167226 0.00137419 0.0454292" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00167226 0.00137419 0.0454292 -0.00668905 0.00549677 0.0635459" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00668905 0.00549677 0.0635459 -0.0150504 0.0123677 0.0816626" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0081106 -0.108242 0.56308" xyaxes="-0.998798 -0.0490079 0 0.00440839 -0.0898445 0.995946" fovy="69.4"/>
  </worldbody>
</mujoco>
