<mujoco model="hard-v2-011">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.325926" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.325926 -0.00617492 -0.572448 0.466025" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.00617492 -0.572448 0.466025 -0.018089 -0.569818 0.561687" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.018089 -0.569818 0.561687 -0.0114819 -0.560284 0.632545" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.018089 -0.569818 0.561687 -0.0426419 -0.546696 0.612627" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.00617492 -0.572448 0.466025 -0.0161817 -0.573396 0.576331" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0161817 -0.573396 0.576331 -0.0313776 -0.546602 0.648744" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0161817 -0.573396 0.576331 -0.019107 -0.60551 0.648626" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.325926 0.109372 -0.559518 0.582186" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.109372 -0.559518 0.582186 0.261182 -0.64067 0.682935" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.261182 -0.64067 0.682935 0.33624 -0.725775 0.763611" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.261182 -0.64067 0.682935 0.304222 -0.718848 0.777528" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.261182 -0.64067 0.682935 0.367333 -0.734803 0.724687" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.109372 -0.559518 0.582186 0.213413 -0.542547 0.727527" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.213413 -0.542547 0.727527 0.309356 -0.510793 0.802513" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.213413 -0.542547 0.727527 0.256032 -0.493329 0.849665" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.325926 0.0774062 -0.402926 0.550614" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0774062 -0.402926 0.550614 0.200066 -0.327463 0.679958" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.200066 -0.327463 0.679958 0.222653 -0.264644 0.736319" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.200066 -0.327463 0.679958 0.230228 -0.266719 0.738057" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.200066 -0.327463 0.679958 0.216101 -0.265058 0.742133" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0774062 -0.402926 0.550614 0.03583 -0.297918 0.689129" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.03583 -0.297918 0.689129 -0.00214988 -0.242581 0.731068" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.03583 -0.297918 0.689129 0.0512762 -0.268351 0.805482" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.03583 -0.297918 0.689129 0.0512678 -0.271564 0.812962" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0774062 -0.402926 0.550614 0.17126 -0.294192 0.630413" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.17126 -0.294192 0.630413 0.234183 -0.263502 0.723625" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.17126 -0.294192 0.630413 0.206295 -0.243343 0.645603" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.17126 -0.294192 0.630413 0.239967 -0.253745 0.673103" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.325926 -0.0687406 -0.495367 0.580616" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0687406 -0.495367 0.580616 -0.104642 -0.402583 0.747265" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.104642 -0.402583 0.747265 -0.184828 -0.331222 0.857052" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.104642 -0.402583 0.747265 -0.0995206 -0.305421 0.853138" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0687406 -0.495367 0.580616 -0.0787394 -0.478343 0.740355" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0787394 -0.478343 0.740355 -0.117827 -0.507129 0.841938" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0787394 -0.478343 0.740355 -0.127826 -0.475574 0.848714" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0687406 -0.495367 0.580616 -0.111823 -0.549219 0.743615" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.111823 -0.549219 0.743615 -0.0916052 -0.616964 0.861438" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.111823 -0.549219 0.743615 -0.0897948 -0.595111 0.846201" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.111823 -0.549219 0.743615 -0.201327 -0.581806 0.847912" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.03583 -0.297918 0.689129 0.0690254 -0.34721 0.677561" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.124785 0.0386972 0.001" pos="0.0369447 -0.635779 0.826026" quat="0.959408 0.245491 -0.0297256 -0.135595" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.116419 0.0386451 0.001" pos="-0.154914 -0.632451 0.828159" quat="0.576373 -0.16337 0.301235 -0.741864" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0521675 0.02305 0.001" pos="0.214216 -0.202553 0.743566" quat="0.592784 0.00145102 -0.248614 0.766026" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0994565 0.0390996 0.001" pos="0.33875 -0.842404 0.751245" quat="0.592806 0.153995 -0.376299 -0.695173" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0935466 0.0416573 0.001" pos="-0.00394151 -0.51825 0.703379" quat="0.662305 0.357574 -0.161157 0.638374" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0693419 0.0225771 0.001" pos="-0.166941 -0.617852 0.893387" quat="0.0301004 -0.246795 0.0175538 -0.968441" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0406084 0.015 0.001" pos="0.0766887 -0.222941 0.809627" quat="0.802442 -0.296693 -0.176305 0.486803" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0858836 0.0311822 0.001" pos="0.200656 -0.176382 0.692691" quat="0.615705 -0.109018 0.218536 0.749176" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102498 0.041865 0.001" pos="0.060649 -0.546578 0.70721" quat="0.914821 -0.0335693 -0.318522 0.246009" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0528594 0.0210318 0.001" pos="0.314467 -0.472205 0.827362" quat="0.969334 -0.12544 0.0704786 0.19922" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0932961 0.0340332 0.001" pos="0.0955291 -0.554168 0.648013" quat="0.996978 -0.0100813 -0.0719118 0.0275983" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0764806 0.0258835 0.001" pos="-0.125338 -0.67965 0.803913" quat="0.58824 -0.0841435 0.271512 -0.757083" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0836958 0.0274512 0.001" pos="0.242108 -0.437555 0.782486" quat="0.688176 0.0757669 -0.138032 0.708252" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0524764 0.0215016 0.001" pos="0.286371 -0.27164 0.757394" quat="0.966842 -0.193298 -0.14501 -0.0826107" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124287 0.0437827 0.001" pos="0.250312 -0.149486 0.672323" quat="0.72962 0.300769 0.49393 0.365" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.110004 0.0330184 0.001" pos="0.304466 -0.551305 0.9189" quat="0.554979 -0.428372 -0.397372 -0.592108" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0472102 0.016383 0.001" pos="0.0389268 -0.622215 0.652725" quat="0.951413 -0.242478 -0.0517591 -0.182589" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0658269 0.0294727 0.001" pos="0.331845 -0.519848 0.858729" quat="0.983655 0.0374933 -0.0632666 -0.16436" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.107594 0.0388824 0.001" pos="0.0141225 -0.330446 0.807145" quat="0.965591 0.208913 -0.0414578 0.149231" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0832243 0.0342179 0.001" pos="0.103557 -0.192735 0.797657" quat="0.842068 -0.257762 -0.135511 0.454002" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0849212 0.0296088 0.001" pos="-0.109801 -0.27266 0.823259" quat="0.691599 0.465269 0.226022 0.504113" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0631783 0.0270948 0.001" pos="0.384845 -0.658887 0.719022" quat="0.970914 0.11332 -0.0790277 0.195549" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0465272 0.0168852 0.001" pos="0.227443 -0.201583 0.703234" quat="0.558355 0.294046 -0.0303275 0.775149" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0991775 0.0436723 0.001" pos="0.264242 -0.776988 0.686878" quat="0.622091 0.0420956 -0.00186526 -0.78181" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0555367 0.0247155 0.001" pos="0.0407242 -0.518167 0.617719" quat="0.89652 -0.282628 -0.142704 0.309853" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0986044 0.0351495 0.001" pos="-0.143143 -0.615847 0.827557" quat="0.602268 0.137188 -0.10285 -0.779663" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0540992 0.0216163 0.001" pos="-0.0357389 -0.601368 0.690544" quat="0.680282 -0.0731566 -0.379807 -0.622584" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117738 0.0490065 0.001" pos="-0.182858 -0.202735 0.826384" quat="0.638293 0.309334 0.439006 0.551515" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0976569 0.0321355 0.001" pos="0.001654 -0.374563 0.801867" quat="0.526867 -0.197954 -0.16516 -0.809906" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0544982 0.0187606 0.001" pos="0.208643 -0.203836 0.705723" quat="0.61371 0.150224 0.503015 0.589719" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0549072 0.0223899 0.001" pos="-0.235708 -0.529668 0.823239" quat="0.345658 0.0138367 0.094737 0.933463" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0451917 0.0172791 0.001" pos="-0.00870954 -0.262062 0.780046" quat="0.13624 0.190392 0.210959 0.949045" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0691596 0.0222176 0.001" pos="0.134436 -0.276535 0.824846" quat="0.963367 0.256967 -0.0760555 -0.0103693" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.102255 0.0434489 0.001" pos="0.299202 -0.813147 0.716905" quat="0.614347 -0.030524 -0.014941 -0.788304" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.118316 0.0390308 0.001" pos="0.13169 -0.195748 0.79307" quat="0.0260713 0.360214 0.693848 0.62301" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119356 0.0491858 0.001" pos="-0.120348 -0.584388 0.942097" quat="0.579748 -0.617343 -0.327937 -0.418613" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.117844 0.037043 0.001" pos="0.111805 -0.208185 0.729272" quat="0.347353 0.0187231 -0.148268 0.925749" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0951983 0.0292943 0.001" pos="0.135832 -0.231866 0.790109" quat="0.0586032 0.334704 0.371094 0.864192" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0702531 0.0228604 0.001" pos="-0.138235 -0.665155 0.850137" quat="0.428035 0.180799 -0.389768 -0.795097" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0636992 0.0207207 0.001" pos="-0.147196 -0.440134 0.864328" quat="0.522822 0.138416 -0.157236 0.826302" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0898956 0.0301859 0.001" pos="-0.184067 -0.631387 0.818965" quat="0.316756 0.0507172 -0.48852 -0.811444" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0572835 0.0236479 0.001" pos="0.293969 -0.241309 0.692238" quat="0.963287 0.0781511 0.206307 0.152994" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0656195 0.024885 0.001" pos="-0.0888458 -0.60423 0.642049" quat="0.420368 -0.16324 -0.141658 -0.881236" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.087686 0.0305366 0.001" pos="0.0018944 -0.625856 0.821817" quat="0.977627 -0.084999 0.0586615 -0.183245" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0549373 0.0226408 0.001" pos="0.323924 -0.479425 0.840254" quat="0.992484 0.0187644 0.0696633 0.0988448" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0827241 0.0310763 0.001" pos="0.243779 -0.227622 0.730431" quat="0.842088 0.0125977 -0.522412 0.133471" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0752048 0.0291117 0.001" pos="0.192918 -0.434042 0.85412" quat="0.428754 0.0178279 -0.248647 0.868347" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0448692 0.015 0.001" pos="-0.119331 -0.56044 0.81808" quat="0.598765 -0.253053 0.338657 -0.680262" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0465145 0.0206384 0.001" pos="0.249106 -0.309003 0.768809" quat="0.853301 0.0668352 -0.485531 -0.177963" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0675135 0.0267547 0.001" pos="0.283856 -0.303062 0.717921" quat="0.804528 -0.383754 -0.156771 -0.425312" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0614388 0.0244081 0.001" pos="-0.236173 -0.378365 0.888422" quat="0.345275 -0.211955 -0.0334365 -0.913642" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0608585 0.0252967 0.001" pos="0.290514 -0.222698 0.6944" quat="0.816543 -0.458798 0.0289203 0.349178" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.120348 0.0362756 0.001" pos="-0.170349 -0.533305 0.933241" quat="0.291154 0.348527 -0.106655 0.884524" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0478619 0.0194353 0.001" pos="-0.148974 -0.620966 0.880579" quat="0.127816 -0.196057 -0.259106 -0.937064" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0400268 0.0163473 0.001" pos="-0.071928 -0.510761 0.640175" quat="0.359795 -0.0176832 0.147626 0.921109" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0732868 0.0293463 0.001" pos="-0.0225916 -0.537237 0.701548" quat="0.643023 0.255723 -0.250331 0.677098" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.115525 0.0497183 0.001" pos="-0.169788 -0.230416 0.78119" quat="0.457008 -0.166074 0.0319246 0.873238" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.118397 0.0461751 0.001" pos="0.0439934 -0.208008 0.851361" quat="0.761516 0.305037 -0.451482 0.351013" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0872383 0.0330689 0.001" pos="0.146779 -0.23783 0.797856" quat="0.0827615 0.353626 0.180206 0.914125" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.106149 0.0418869 0.001" pos="0.269426 -0.814226 0.806766" quat="0.403003 -0.273141 0.111198 -0.866382" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.056998 0.0203606 0.001" pos="-0.165014 -0.55971 0.82807" quat="0.406025 0.0863006 0.0440604 -0.90871" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0635858 0.0225456 0.001" pos="-0.172963 -0.290575 0.864981" quat="0.13315 0.13137 0.0511165 0.98102" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0707763 0.0290446 0.001" pos="0.28778 -0.442559 0.841821" quat="0.645604 0.0932312 -0.317583 0.688218" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0597216 0.0200649 0.001" pos="-0.129474 -0.66693 0.823092" quat="0.505725 -0.153195 0.363782 -0.767096" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.111671 0.0457794 0.001" pos="0.342184 -0.830831 0.697915" quat="0.671555 0.304882 0.047538 -0.673648" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107415 0.0402524 0.001" pos="-0.0927418 -0.724637 0.810833" quat="0.666658 -0.25186 0.414521 -0.565956" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0826262 0.0255079 0.001" pos="-0.0595803 -0.29431 0.773821" quat="0.190708 -0.310083 -0.0617913 -0.929334" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0622956 0.0199632 0.001" pos="-0.146845 -0.401628 0.860748" quat="0.610488 -0.0654126 -0.209063 0.761129" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0773283 0.0269917 0.001" pos="-0.221897 -0.507745 0.899062" quat="0.589265 0.203399 -0.210106 0.753161" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0538573 0.0167109 0.001" pos="0.281883 -0.250573 0.710682" quat="0.950905 -0.22206 0.0883455 0.196631" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0916815 0.0287702 0.001" pos="0.348126 -0.555844 0.712882" quat="0.957496 0.0824929 0.227802 -0.156536" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0977241 0.0408841 0.001" pos="-0.112166 -0.505114 0.899656" quat="0.585292 0.287439 -0.247447 0.716647" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0410976 0.015 0.001" pos="0.240805 -0.229388 0.60386" quat="0.863979 0.251773 0.435565 0.0208288" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0712273 0.0295702 0.001" pos="-0.0650207 -0.2852 0.75294" quat="0.201942 -0.162579 -0.250045 -0.93288" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115442 0.037932 0.001" pos="-0.129272 -0.5717 0.945197" quat="0.74144 0.394043 -0.472257 0.268272" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0549448 0.018109 0.001" pos="0.285609 -0.476049 0.852956" quat="0.524433 0.339353 -0.314354 0.714837" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.105164 0.0327029 0.001" pos="0.248119 -0.380274 0.820945" quat="0.686114 -0.139176 -0.066301 0.710973" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.100244 0.0404718 0.001" pos="0.304694 -0.221531 0.669405" quat="0.886261 0.264439 0.324849 0.197702" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0727862 0.031205 0.001" pos="-0.172569 -0.659288 0.852665" quat="0.64206 -0.396127 0.176186 -0.632298" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0954626 0.0390314 0.001" pos="-0.216392 -0.251809 0.793478" quat="0.538861 -0.117434 0.224348 0.803434" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.119517 0.0415416 0.001" pos="0.149479 -0.161744 0.72973" quat="0.454047 0.0318777 0.0992412 0.884859" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0907241 0.0363061 0.001" pos="-0.196389 -0.292706 0.8891" quat="0.142423 0.149778 -0.35819 0.910485" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0717265 0.0290269 0.001" pos="0.440039 -0.725292 0.678373" quat="0.956543 0.0647184 0.281731 0.0382621" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0861452 0.0259283 0.001" pos="0.336657 -0.488775 0.707434" quat="0.814209 -0.444738 0.182848 0.325328" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117503 0.0444909 0.001" pos="-0.243695 -0.418199 0.935281" quat="0.31865 -0.40992 0.125505 -0.845385" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0401218 0.015 0.001" pos="0.10237 -0.272421 0.790945" quat="0.996782 0.0383641 -0.0513437 0.0481406" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.106394 0.0401702 0.001" pos="-0.124905 -0.53645 0.66015" quat="0.139989 0.131484 -0.22573 0.955071" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0745568 0.0267074 0.001" pos="-0.0521284 -0.66036 0.575679" quat="0.529429 0.148351 -0.0861056 -0.830832" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106726 0.0467619 0.001" pos="0.267376 -0.81723 0.762344" quat="0.52311 0.0585749 -0.205591 -0.825019" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.100737 0.0355574 0.001" pos="-0.118867 -0.236369 0.765808" quat="0.650432 -0.0308615 0.30576 0.69462" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.048995 0.0179933 0.001" pos="-0.17409 -0.61791 0.893189" quat="0.84196 0.0624768 -0.442585 -0.302188" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0843317 0.0323524 0.001" pos="0.10753 -0.191567 0.806211" quat="0.847057 0.263822 0.140068 0.439628" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0879779 0.0387387 0.001" pos="0.301469 -0.818435 0.745694" quat="0.590209 0.0565256 0.0332487 -0.804582" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.116916 0.048706 0.001" pos="0.266734 -0.367806 0.819587" quat="0.738258 -0.0948894 0.0163528 0.667611" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0568622 0.0197636 0.001" pos="-0.185483 -0.515395 0.838015" quat="0.257351 0.139917 -0.313592 -0.903246" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0943263 0.0378369 0.001" pos="0.286046 -0.47537 0.903281" quat="0.426528 0.459854 -0.3103 0.714368" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0911853 0.0374513 0.001" pos="0.266203 -0.358836 0.728694" quat="0.795617 0.336922 -0.358128 -0.353867" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.110624 0.0339139 0.001" pos="-0.0680042 -0.266987 0.835788" quat="-0.0609796 0.182439 0.493098 0.848441" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0761296 0.026353 0.001" pos="0.228289 -0.343237 0.753712" quat="0.749602 -0.00894455 -0.400332 -0.527021" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.103507 0.0428772 0.001" pos="0.325046 -0.427234 0.727789" quat="0.844848 -0.0902548 0.176015 0.497096" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0995887 0.0339868 0.001" pos="-0.228524 -0.486932 0.902076" quat="0.495331 0.345714 0.0396867 0.795961" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0405275 0.0155764 0.001" pos="0.0868658 -0.316639 0.747666" quat="0.952742 0.0526395 -0.154305 -0.256325" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.076789 0.0288609 0.001" pos="0.0785717 -0.185378 0.786411" quat="0.744478 -0.324964 -0.210777 0.543805" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0416248 0.0151441 0.001" pos="-0.0476318 -0.631572 0.83624" quat="0.913828 0.192926 0.0209453 -0.356735" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0697037 0.0224894 0.001" pos="0.0216169 -0.192375 0.794391" quat="0.57906 0.0434875 0.0144692 0.813996" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.105861 0.0382428 0.001" pos="0.242453 -0.163876 0.68151" quat="0.772098 0.113486 0.395959 0.483944" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0496234 0.0154802 0.001" pos="0.225301 -0.200203 0.733142" quat="0.656544 -0.0151279 -0.129273 0.742974" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122504 0.0447145 0.001" pos="-0.0766291 -0.275074 0.85652" quat="-0.0456208 -0.193301 0.249841 -0.947699" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0631975 0.0278825 0.001" pos="0.294609 -0.294588 0.764569" quat="0.874136 0.410809 -0.256802 -0.0342703" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0869972 0.033157 0.001" pos="0.397921 -0.665879 0.803043" quat="0.899362 -0.235062 -0.331085 0.162098" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.099279 0.0384481 0.001" pos="0.143843 -0.158166 0.6335" quat="0.383101 -0.362137 -0.539937 0.656169" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.112396 0.0456685 0.001" pos="0.0339467 -0.620018 0.728201" quat="0.862694 -0.0974982 -0.334632 -0.366435" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.109735 0.0486055 0.001" pos="0.327734 -0.841531 0.717927" quat="0.52938 0.430884 -0.221058 -0.696584" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.108105 0.0374257 0.001" pos="-0.159659 -0.431492 0.907202" quat="0.666748 0.0214816 -0.640571 -0.380334" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.117568 0.05 0.001" pos="-0.0367029 -0.516247 0.935778" quat="0.916042 -0.0621454 -0.347181 -0.190972" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.113496 0.0478709 0.001" pos="-0.151444 -0.596049 0.745826" quat="0.353489 0.362509 -0.495366 -0.705865" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0886895 0.0389577 0.001" pos="-0.253626 -0.299512 0.79198" quat="0.198234 -0.261424 -0.0773238 0.941479" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0607746 0.0212191 0.001" pos="0.228612 -0.19076 0.716716" quat="0.681463 -0.198517 -0.216536 0.670307" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0415669 0.015 0.001" pos="-0.136171 -0.546295 0.803526" quat="0.472777 0.127274 -0.0555524 -0.870171" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0857694 0.0323178 0.001" pos="0.0260682 -0.544869 0.685863" quat="0.91592 -0.0100865 -0.401165 0.00745515" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.123486 0.0464419 0.001" pos="-0.172323 -0.346336 0.858415" quat="0.563512 -0.113095 -0.253604 0.778042" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.116743 0.0356977 0.001" pos="0.224049 -0.27423 0.786274" quat="0.735088 -0.0923383 -0.663919 -0.101639" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0870146 0.0382427 0.001" pos="-0.159899 -0.357649 0.952379" quat="0.771597 -0.163774 -0.545326 -0.283613" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0482086 0.0160987 0.001" pos="0.0915362 -0.243728 0.741876" quat="0.934044 -0.107321 -0.0284589 0.339462" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0616033 0.0225631 0.001" pos="0.317891 -0.43471 0.805092" quat="0.745456 -0.00244572 -0.0247634 0.66609" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.110685 0.0443052 0.001" pos="0.412152 -0.637789 0.662163" quat="0.949437 0.24504 0.169989 0.0981293" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.104621 0.0457577 0.001" pos="0.417692 -0.692044 0.792162" quat="0.991935 0.00957864 -0.0823097 0.0959123" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0506404 0.0196441 0.001" pos="0.031133 -0.514181 0.621052" quat="0.911247 -0.0770215 -0.0751618 0.397552" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0489315 0.021801 0.001" pos="-0.102008 -0.417084 0.831705" quat="0.709509 0.24593 -0.0131214 0.66026" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.090712 0.0299573 0.001" pos="-0.200463 -0.443637 0.859689" quat="0.327414 -0.0440977 -0.373191 0.866939" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0660019 0.0248906 0.001" pos="0.352898 -0.626338 0.699373" quat="0.851208 -0.487599 -0.145111 0.128979" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0708386 0.0225285 0.001" pos="-0.161595 -0.248595 0.858219" quat="0.708872 -0.364459 -0.283676 0.533103" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.113761 0.0439138 0.001" pos="0.453714 -0.660081 0.733859" quat="0.977051 -0.0616046 -0.0972682 0.179208" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.121912 0.0438963 0.001" pos="0.480122 -0.683728 0.774693" quat="0.884328 0.384727 -0.109932 0.240549" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.10649 0.0375897 0.001" pos="-0.0702431 -0.731456 0.82687" quat="0.746113 0.176728 0.0389046 -0.640757" material="leaf"/>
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
    <body name="avocado" pos="0.0436704 -0.361029 0.570675" quat="0.99105 -0.121107 0.0561574 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217266 0.0217266 0.0292969" pos="0 0 -0.00137204" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0204784 0.0204784 0.0288646" pos="0 0 0.00180432" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286689 0.00145663 -0.00139872 0.055518" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00145663 -0.00139872 0.055518 0.00582651 -0.00559487 0.0823671" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00582651 -0.00559487 0.0823671 0.0131097 -0.0125885 0.109216" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0134633 0.0273244 0.557539" xyaxes="-0.9868 -0.161942 0 -0.00866857 0.0528223 0.998566" fovy="69.4"/>
  </worldbody>
</mujoco>
