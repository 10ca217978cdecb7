<mujoco model="hard-v2-152">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.245863" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.245863 -0.0475439 -0.402541 0.482317" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0475439 -0.402541 0.482317 -0.1219 -0.240068 0.567316" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.1219 -0.240068 0.567316 -0.136338 -0.228351 0.584614" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.1219 -0.240068 0.567316 -0.121911 -0.225496 0.577066" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0475439 -0.402541 0.482317 -0.0400294 -0.261768 0.579455" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0400294 -0.261768 0.579455 -0.0593474 -0.221346 0.594114" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0400294 -0.261768 0.579455 -0.0340722 -0.230915 0.655588" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0400294 -0.261768 0.579455 -0.0438677 -0.228105 0.640311" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0475439 -0.402541 0.482317 -0.143505 -0.339828 0.607352" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.143505 -0.339828 0.607352 -0.200295 -0.254245 0.660357" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.143505 -0.339828 0.607352 -0.244165 -0.350314 0.695977" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.143505 -0.339828 0.607352 -0.196382 -0.335016 0.698319" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.245863 -0.0851333 -0.580486 0.500347" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0851333 -0.580486 0.500347 -0.215398 -0.685168 0.634464" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.215398 -0.685168 0.634464 -0.315454 -0.753096 0.689342" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.215398 -0.685168 0.634464 -0.298891 -0.714374 0.775051" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.215398 -0.685168 0.634464 -0.259869 -0.720691 0.790245" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0851333 -0.580486 0.500347 -0.193365 -0.702052 0.639621" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.193365 -0.702052 0.639621 -0.262311 -0.724418 0.753802" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.193365 -0.702052 0.639621 -0.292515 -0.741216 0.740206" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.193365 -0.702052 0.639621 -0.312631 -0.736291 0.732188" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0851333 -0.580486 0.500347 -0.10659 -0.6093 0.688577" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.10659 -0.6093 0.688577 -0.125161 -0.583198 0.828171" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.10659 -0.6093 0.688577 -0.0657998 -0.61565 0.813574" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.245863 0.0116594 -0.637342 0.46645" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0116594 -0.637342 0.46645 -0.0066064 -0.699895 0.649961" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0066064 -0.699895 0.649961 0.0154813 -0.707033 0.778069" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0066064 -0.699895 0.649961 -0.0290932 -0.796057 0.741387" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0066064 -0.699895 0.649961 0.0155093 -0.793053 0.750936" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0116594 -0.637342 0.46645 -0.0324148 -0.717784 0.60407" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.0324148 -0.717784 0.60407 -0.0681939 -0.738842 0.694948" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0324148 -0.717784 0.60407 -0.00462199 -0.791249 0.680109" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.245863 0.0956938 -0.5556 0.468489" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0956938 -0.5556 0.468489 0.210693 -0.562271 0.569244" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.210693 -0.562271 0.569244 0.25765 -0.542029 0.662871" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.210693 -0.562271 0.569244 0.300668 -0.534698 0.606508" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.210693 -0.562271 0.569244 0.260473 -0.589831 0.676422" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0956938 -0.5556 0.468489 0.116517 -0.533677 0.642175" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.116517 -0.533677 0.642175 0.152289 -0.56718 0.758056" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.116517 -0.533677 0.642175 0.186876 -0.506041 0.733444" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.116517 -0.533677 0.642175 0.191796 -0.534367 0.757715" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.245863 0.0544364 -0.441118 0.388558" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0544364 -0.441118 0.388558 0.0441208 -0.345595 0.46274" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="0.0441208 -0.345595 0.46274 0.0561639 -0.254809 0.468277" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="0.0441208 -0.345595 0.46274 0.0676191 -0.290374 0.522418" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00848528" fromto="0.0544364 -0.441118 0.388558 0.0831792 -0.337885 0.424303" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="0.0831792 -0.337885 0.424303 0.112002 -0.279464 0.482256" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="0.0831792 -0.337885 0.424303 0.0898321 -0.270362 0.409838" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="-0.143505 -0.339828 0.607352 0.0186162 -0.374018 0.590832" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0600357 0.0213252 0.001" pos="0.150892 -0.558921 0.815631" quat="0.419983 -0.225934 -0.550116 -0.685522" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.123244 0.0375497 0.001" pos="-0.377642 -0.830668 0.678051" quat="0.340899 0.275503 -0.0650576 -0.896467" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0638376 0.0207982 0.001" pos="-0.136656 -0.506889 0.823119" quat="0.623437 -0.178253 -0.235693 0.723879" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0611685 0.0228417 0.001" pos="-0.0140612 -0.183387 0.631122" quat="0.6808 0.543229 -0.00796539 0.491273" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0807037 0.036161 0.001" pos="0.354619 -0.580122 0.662232" quat="0.739919 -0.666622 0.0212112 0.0876676" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.102239 0.0443532 0.001" pos="-0.084153 -0.850811 0.772763" quat="0.248108 -0.115776 0.0723449 -0.959065" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.113794 0.0464728 0.001" pos="0.205378 -0.378633 0.729844" quat="0.701471 0.28243 0.261439 0.599851" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0760699 0.024091 0.001" pos="-0.265403 -0.292083 0.695893" quat="0.194755 -0.213928 -0.277458 -0.916145" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0691726 0.0218621 0.001" pos="0.249819 -0.610077 0.711791" quat="0.605431 -0.294849 -0.125146 -0.728599" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.108491 0.043892 0.001" pos="-0.242757 -0.548163 0.832874" quat="0.13856 0.055191 0.163032 0.975282" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0598916 0.0258005 0.001" pos="-0.291762 -0.722965 0.796147" quat="0.503474 0.548716 -0.383423 0.54627" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0413659 0.015 0.001" pos="-0.196386 -0.398199 0.660395" quat="0.643775 -0.0818449 -0.101338 -0.754047" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.122479 0.0436601 0.001" pos="-0.389888 -0.748489 0.76736" quat="0.117005 0.018669 0.163187 -0.979455" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.100083 0.0414394 0.001" pos="0.0771247 -0.232577 0.65456" quat="0.896484 0.432339 -0.0687635 0.068352" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0838918 0.0365755 0.001" pos="-0.0901579 -0.286918 0.71473" quat="0.323166 -0.334653 -0.0086681 -0.885153" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0710114 0.0294781 0.001" pos="0.0478017 -0.232612 0.515138" quat="0.338512 0.110466 -0.273038 0.893676" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0426318 0.0161189 0.001" pos="0.204696 -0.55769 0.730013" quat="0.878015 0.000804726 -0.138361 -0.458198" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108268 0.0471574 0.001" pos="-0.231123 -0.638758 0.835693" quat="0.17912 -0.166476 0.261233 -0.933787" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0573212 0.0216516 0.001" pos="-0.270864 -0.654032 0.792802" quat="0.759109 0.00686036 -0.41773 0.499208" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0865701 0.0343555 0.001" pos="-0.248197 -0.783472 0.829568" quat="0.861829 -0.0824836 -0.271136 -0.420634" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0601892 0.019325 0.001" pos="-0.319588 -0.727081 0.748258" quat="0.199613 0.545605 -0.143968 0.801089" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0782579 0.0273706 0.001" pos="-0.298361 -0.277886 0.680471" quat="0.387268 -0.198181 -0.270672 0.858769" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0826004 0.0288047 0.001" pos="-0.0786254 -0.851436 0.685659" quat="0.353166 -0.0712655 0.0384804 -0.932049" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.113005 0.0466562 0.001" pos="0.247804 -0.646176 0.749229" quat="0.860071 -0.057257 0.0289906 -0.506121" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0630553 0.023228 0.001" pos="0.247651 -0.526301 0.705762" quat="0.97408 -0.151123 0.15052 0.0753213" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0524456 0.0193255 0.001" pos="-0.140277 -0.632881 0.783838" quat="0.249479 -0.213891 -0.321881 -0.887921" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0589153 0.0245905 0.001" pos="0.164531 -0.536618 0.796783" quat="0.383832 -0.450269 -0.206097 -0.779394" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0990822 0.0373717 0.001" pos="-0.30166 -0.617267 0.776499" quat="0.501593 0.0307415 -0.278771 0.81838" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0804056 0.025419 0.001" pos="-0.25016 -0.43834 0.679056" quat="0.583907 -0.0498095 0.0322292 -0.80965" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.113861 0.0410899 0.001" pos="-0.35512 -0.603685 0.805833" quat="0.52074 0.0643742 -0.146746 0.838541" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0896998 0.0332141 0.001" pos="-0.349932 -0.665615 0.648936" quat="0.232086 -0.0596265 -0.0740723 0.968036" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0898256 0.037517 0.001" pos="-0.405267 -0.733713 0.638882" quat="0.103906 -0.246593 0.0308709 0.963038" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0988371 0.0350442 0.001" pos="-0.336646 -0.845431 0.719026" quat="0.616239 -0.0329876 0.118227 -0.777936" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0644619 0.0275715 0.001" pos="0.199134 -0.620715 0.709706" quat="0.217164 -0.319283 0.0427217 -0.921452" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0692801 0.0284982 0.001" pos="-0.340504 -0.777719 0.744509" quat="0.430584 0.148139 -0.063713 -0.888027" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.115727 0.0394661 0.001" pos="0.0188024 -0.659055 0.735183" quat="0.868966 0.0785035 -0.355767 0.334912" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0659769 0.0252208 0.001" pos="0.163703 -0.337409 0.484082" quat="0.908294 0.314401 -0.267482 -0.0678859" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0649648 0.0222303 0.001" pos="-0.347373 -0.690572 0.70113" quat="0.238155 0.238841 0.186122 0.922819" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0843092 0.0316485 0.001" pos="0.12307 -0.457565 0.751234" quat="0.602372 -0.0195735 -0.499229 0.622523" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102288 0.0398723 0.001" pos="-0.0679305 -0.637447 0.750726" quat="0.669753 -0.20951 -0.535026 0.470408" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0454201 0.0164669 0.001" pos="-0.214286 -0.753038 0.812412" quat="0.925998 -0.131605 -0.162605 -0.314274" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0553252 0.0234302 0.001" pos="-0.195359 -0.70681 0.729954" quat="0.804519 -0.0486187 -0.591928 0.00259171" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.109189 0.0372982 0.001" pos="-0.326831 -0.63059 0.706598" quat="0.400567 0.0870728 0.0450031 0.91101" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0523458 0.0229657 0.001" pos="-0.0292903 -0.707797 0.740099" quat="0.69236 0.55518 -0.13552 0.440508" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0928849 0.029725 0.001" pos="0.0745829 -0.536307 0.825927" quat="0.223526 0.301236 -0.19938 0.905285" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0861448 0.0284836 0.001" pos="-0.0325967 -0.772062 0.837397" quat="-0.0413628 0.510374 0.269419 0.815611" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.09574 0.0324895 0.001" pos="0.379242 -0.548687 0.529738" quat="0.920515 0.0861509 0.36692 -0.102954" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0689846 0.0250083 0.001" pos="-0.154993 -0.644931 0.7782" quat="0.177977 -0.302638 0.108429 -0.930042" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0591546 0.0249987 0.001" pos="-0.273548 -0.787714 0.767645" quat="0.536252 0.286529 -0.346403 -0.71438" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.096042 0.0344706 0.001" pos="0.0398647 -0.794048 0.828399" quat="0.879419 0.192681 -0.422962 0.102954" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.064617 0.0285677 0.001" pos="0.258173 -0.566734 0.731508" quat="0.956143 -0.149355 0.169656 -0.186279" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0532539 0.0218938 0.001" pos="-0.287275 -0.769144 0.779436" quat="0.775207 0.0135458 -0.537008 -0.332406" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.116309 0.0366728 0.001" pos="-0.27854 -0.195157 0.573017" quat="0.374164 -0.249111 0.33846 0.826674" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0925479 0.0292629 0.001" pos="0.0352147 -0.1932 0.446301" quat="0.474927 0.157613 -0.0503254 0.864332" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0420806 0.0152863 0.001" pos="-0.244362 -0.750756 0.739331" quat="0.80214 0.175691 -0.346101 -0.453782" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.106005 0.0394753 0.001" pos="-0.237167 -0.603051 0.791363" quat="0.665902 0.280166 -0.09707 0.684587" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0572519 0.0254497 0.001" pos="0.238912 -0.474809 0.669584" quat="0.607833 0.176496 0.0485857 0.772676" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0838846 0.0282272 0.001" pos="-0.219933 -0.428968 0.618527" quat="0.5071 0.0926456 -0.00374755 -0.856885" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0837645 0.0266577 0.001" pos="-0.325873 -0.662016 0.71972" quat="0.294709 -0.0751422 -0.136555 0.94279" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0575983 0.0251185 0.001" pos="0.189544 -0.434386 0.733919" quat="0.719364 0.117884 0.0833422 0.679465" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.119494 0.05 0.001" pos="0.149617 -0.703509 0.787225" quat="0.972655 0.229368 -0.0301417 0.0205803" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0547775 0.0186562 0.001" pos="0.161143 -0.493815 0.732582" quat="0.827298 -0.0461249 -0.288155 0.480018" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0648147 0.0226283 0.001" pos="-0.255097 -0.366144 0.658357" quat="0.187446 0.118045 -0.0407607 -0.974304" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0558069 0.0193823 0.001" pos="-0.149987 -0.21448 0.667625" quat="0.705203 -0.530124 -0.381725 0.275576" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0869989 0.0284876 0.001" pos="0.108415 -0.675265 0.764791" quat="0.885304 -0.437118 -0.109448 0.114829" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0827588 0.0297547 0.001" pos="-0.163908 -0.685218 0.78019" quat="0.859158 -0.393396 -0.325947 -0.0290853" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0524497 0.0168452 0.001" pos="0.195461 -0.522294 0.67176" quat="0.188119 0.354305 0.0766031 0.912804" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0667374 0.0245417 0.001" pos="0.124443 -0.451013 0.720072" quat="0.569086 0.142617 -0.173431 0.791026" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.089779 0.0295549 0.001" pos="0.0547794 -0.19214 0.473376" quat="0.472665 -0.0593712 -0.0207594 0.878995" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111566 0.0451277 0.001" pos="0.198769 -0.20926 0.422576" quat="0.650454 0.647831 0.395156 0.0328188" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.107311 0.0440439 0.001" pos="-0.293701 -0.299356 0.70765" quat="0.150926 -0.227221 -0.113196 -0.955395" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0931959 0.037615 0.001" pos="0.040008 -0.748765 0.768938" quat="0.839861 -0.0336143 -0.498113 0.213043" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.108896 0.0382345 0.001" pos="0.113681 -0.833953 0.698135" quat="0.956261 0.0405691 0.116591 -0.265189" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.114515 0.0426261 0.001" pos="0.0375889 -0.768807 0.755853" quat="0.938704 -0.0763389 -0.295288 -0.160661" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123335 0.05 0.001" pos="-0.0122829 -0.177333 0.402454" quat="0.359695 -0.0391584 -0.0272471 0.93185" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0949111 0.032017 0.001" pos="-0.251008 -0.451272 0.738883" quat="0.640817 -0.241295 -0.0304086 -0.728152" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114636 0.0371631 0.001" pos="-0.245362 -0.609252 0.850322" quat="0.701098 0.235626 -0.154812 0.654962" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.123777 0.0381834 0.001" pos="0.204413 -0.666735 0.760457" quat="0.764893 0.146121 -0.24552 -0.577327" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0503618 0.0188309 0.001" pos="-0.296633 -0.661015 0.812732" quat="0.718168 0.0388218 -0.369566 0.588344" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0794267 0.0276645 0.001" pos="0.0899596 -0.24646 0.318486" quat="0.414518 -0.573455 0.255509 0.658817" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.105784 0.0376163 0.001" pos="0.068133 -0.603062 0.758317" quat="0.679625 0.536907 0.205475 0.455655" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0686728 0.0209657 0.001" pos="-0.314033 -0.358706 0.650853" quat="-0.16033 0.235673 -0.675788 -0.679752" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0434772 0.0162907 0.001" pos="-0.240961 -0.765959 0.735686" quat="0.7197 -0.0602491 0.0242678 -0.69124" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0726107 0.0280099 0.001" pos="0.26473 -0.618632 0.702775" quat="0.732543 0.109558 -0.412561 -0.530256" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0479982 0.0168439 0.001" pos="-0.28314 -0.779102 0.786319" quat="0.560883 -0.0267105 0.0946965 -0.822028" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0832546 0.0372967 0.001" pos="-0.132587 -0.811273 0.678783" quat="0.414624 -0.0200891 0.240902 -0.877297" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0587341 0.0233275 0.001" pos="-0.0148212 -0.645936 0.806098" quat="0.540768 -0.0456614 -0.413224 0.731253" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.113445 0.0457904 0.001" pos="-0.282705 -0.824982 0.634312" quat="0.537654 -0.0159613 0.320283 -0.779802" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.111484 0.0431079 0.001" pos="-0.333829 -0.799862 0.688931" quat="0.342278 0.155239 -0.038583 -0.925882" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.102478 0.0445884 0.001" pos="0.23842 -0.48925 0.719602" quat="0.623604 0.266527 -0.175352 0.713676" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.062329 0.0245339 0.001" pos="-0.0411547 -0.810652 0.599246" quat="0.582929 0.215588 0.0325046 -0.782725" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.102634 0.0360028 0.001" pos="0.0739938 -0.1847 0.660445" quat="0.903196 0.378907 0.0581491 0.193095" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0911039 0.0389972 0.001" pos="-0.0786794 -0.841299 0.683019" quat="0.611684 -0.235931 0.276659 -0.702594" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0473093 0.015 0.001" pos="-0.310703 -0.731726 0.673396" quat="-0.0145292 0.252924 -0.205912 -0.945208" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0513535 0.0175378 0.001" pos="-0.323897 -0.716765 0.780932" quat="0.014572 -0.0118395 -0.118425 0.992786" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0711252 0.024357 0.001" pos="0.035172 -0.757785 0.748768" quat="0.853484 0.0508829 -0.451851 0.25457" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0994961 0.0336419 0.001" pos="-0.380612 -0.76458 0.650545" quat="0.206301 0.284737 0.154903 -0.923239" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.105648 0.0420718 0.001" pos="0.0717822 -0.745378 0.758953" quat="0.902013 0.0872265 -0.353795 0.231503" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.101332 0.0343881 0.001" pos="0.018962 -0.72309 0.768662" quat="0.911706 0.194128 -0.333277 0.14154" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0545547 0.0243688 0.001" pos="-0.254558 -0.724557 0.827671" quat="0.827567 -0.365813 -0.349655 -0.243012" material="leaf"/>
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
    <body name="avocado" pos="0.0378575 -0.349429 0.513876" quat="0.992296 0.116373 -0.0424975 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0176883 0.0176883 0.0206051" pos="0 0 -0.0084266" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0110948 0.0110948 0.0179501" pos="0 0 0.0110816" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0270317 -0.00138201 -0.0006622 0.0453196" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00138201 -0.0006622 0.0453196 -0.00552804 -0.0026488 0.0636076" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00552804 -0.0026488 0.0636076 -0.0124381 -0.0059598 0.0818955" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0361854 -0.0685274 0.536921" xyaxes="-0.996417 -0.0845801 0 0.00705031 -0.0830579 0.99652" fovy="69.4"/>
  </worldbody>
</mujoco>
