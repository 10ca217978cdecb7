<mujoco model="hard-v1-187">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.30366" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.30366 0.018785 -0.674187 0.535765" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.018785 -0.674187 0.535765 0.0804019 -0.850372 0.63797" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0804019 -0.850372 0.63797 0.0770096 -0.861541 0.653609" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0804019 -0.850372 0.63797 0.0844221 -0.864391 0.638536" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.018785 -0.674187 0.535765 -0.0230317 -0.811703 0.653956" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0230317 -0.811703 0.653956 -0.0484542 -0.855978 0.676851" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0230317 -0.811703 0.653956 -0.0390747 -0.856823 0.675454" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0230317 -0.811703 0.653956 -0.0505173 -0.836312 0.732503" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.018785 -0.674187 0.535765 0.0939968 -0.833339 0.635788" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0939968 -0.833339 0.635788 0.115004 -0.860476 0.6457" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0939968 -0.833339 0.635788 0.115504 -0.854701 0.669036" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.30366 0.0550197 -0.531585 0.443367" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0550197 -0.531585 0.443367 0.111213 -0.484497 0.531099" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.111213 -0.484497 0.531099 0.121721 -0.436806 0.593789" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.111213 -0.484497 0.531099 0.14198 -0.485314 0.595214" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0550197 -0.531585 0.443367 0.130346 -0.585656 0.51225" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.130346 -0.585656 0.51225 0.158923 -0.620963 0.584876" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.130346 -0.585656 0.51225 0.174473 -0.579805 0.576315" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.130346 -0.585656 0.51225 0.17144 -0.597345 0.568282" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0550197 -0.531585 0.443367 0.0814072 -0.478265 0.532859" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0814072 -0.478265 0.532859 0.0909947 -0.419021 0.574902" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0814072 -0.478265 0.532859 0.0887411 -0.462031 0.600288" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0814072 -0.478265 0.532859 0.070362 -0.428932 0.580311" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.30366 0.0103451 -0.443956 0.501037" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0103451 -0.443956 0.501037 -0.0466832 -0.418585 0.63369" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0466832 -0.418585 0.63369 -0.039592 -0.395627 0.733722" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0466832 -0.418585 0.63369 -0.102901 -0.361457 0.686733" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0103451 -0.443956 0.501037 0.0307981 -0.43377 0.635338" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0307981 -0.43377 0.635338 0.0721081 -0.404462 0.717296" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0307981 -0.43377 0.635338 0.0376537 -0.448996 0.735332" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0103451 -0.443956 0.501037 0.0392817 -0.333958 0.588834" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0392817 -0.333958 0.588834 0.0285213 -0.262135 0.631601" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0392817 -0.333958 0.588834 0.105759 -0.281581 0.660213" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0392817 -0.333958 0.588834 0.0728305 -0.25907 0.602996" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.30366 -0.08116 -0.5281 0.544245" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.08116 -0.5281 0.544245 -0.250341 -0.562331 0.65641" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.250341 -0.562331 0.65641 -0.303068 -0.554341 0.779328" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.250341 -0.562331 0.65641 -0.345649 -0.511864 0.719289" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.08116 -0.5281 0.544245 -0.176193 -0.607514 0.695565" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.176193 -0.607514 0.695565 -0.203976 -0.613574 0.838553" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.176193 -0.607514 0.695565 -0.24193 -0.605187 0.821968" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.176193 -0.607514 0.695565 -0.298849 -0.64773 0.765356" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.074156 -0.390668 0.659611 -0.0461028 -0.362157 0.658637" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10946 0.0418781 0.001" pos="-0.0673969 -0.26879 0.699917" quat="-0.02652 0.325176 0.162448 0.931219" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117087 0.0413914 0.001" pos="0.215113 -0.374905 0.565144" quat="0.984131 0.036376 0.043748 0.168074" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0606583 0.0248039 0.001" pos="0.0704016 -0.460555 0.637986" quat="0.151638 -0.387211 -0.0905907 -0.904913" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0880955 0.0385302 0.001" pos="0.0960531 -0.267738 0.694138" quat="0.874856 -0.206826 -0.437806 0.0132209" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0940477 0.0325859 0.001" pos="0.185062 -0.886503 0.651102" quat="0.965093 -0.207277 -0.0277175 -0.157681" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0516246 0.0163493 0.001" pos="-0.124685 -0.588157 0.748564" quat="0.957299 -0.0631233 -0.242936 0.143442" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.099337 0.0404583 0.001" pos="0.191746 -0.709068 0.568404" quat="0.771799 -0.0165172 0.000281242 -0.635651" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0590866 0.0184774 0.001" pos="-0.140549 -0.361484 0.626" quat="0.143909 -0.300229 -0.00460014 0.942938" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0420605 0.018116 0.001" pos="-0.295964 -0.689252 0.804388" quat="0.683093 -0.242202 -0.277016 -0.63086" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104468 0.0351773 0.001" pos="-0.43613 -0.501579 0.643147" quat="0.157131 -0.297601 0.310422 0.889034" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0793508 0.0247158 0.001" pos="-0.351837 -0.698853 0.706357" quat="0.427963 0.189858 0.375782 -0.799743" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0619277 0.0266674 0.001" pos="-0.250075 -0.57884 0.829422" quat="0.915639 -0.0777047 -0.338394 -0.202626" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0448773 0.0189401 0.001" pos="0.0847743 -0.356324 0.6872" quat="0.804113 0.183113 0.24513 0.50969" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.123492 0.0494782 0.001" pos="-0.0838484 -0.860435 0.802369" quat="-0.0484018 -0.572689 0.130515 -0.807868" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0689115 0.0271186 0.001" pos="0.039522 -0.410923 0.71133" quat="0.993417 -0.0349028 -0.10114 -0.0409328" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101231 0.0305458 0.001" pos="0.0904109 -0.346941 0.595695" quat="0.709705 -0.0753617 -0.0743307 0.696501" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.124014 0.0455429 0.001" pos="0.21064 -0.419112 0.642334" quat="0.955276 -0.140411 -0.258961 -0.0258927" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.100593 0.0344825 0.001" pos="-0.160512 -0.692004 0.81352" quat="0.806064 -0.195439 -0.222185 -0.512541" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0986884 0.0432102 0.001" pos="0.113263 -0.592921 0.665857" quat="0.111308 0.481404 -0.157287 0.855057" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0836045 0.02538 0.001" pos="0.153045 -0.285139 0.614903" quat="0.926972 0.359298 -0.0707599 0.081373" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0724184 0.026669 0.001" pos="0.0451515 -0.459883 0.613493" quat="-0.0731994 0.293474 0.235752 0.923545" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.119067 0.0373385 0.001" pos="-0.0863076 -0.48543 0.761582" quat="0.18792 -0.0708285 -0.38674 -0.900056" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118352 0.0394331 0.001" pos="-0.127262 -0.299234 0.733813" quat="0.41733 0.0382458 -0.0646097 0.905648" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118321 0.0464269 0.001" pos="0.0778164 -0.216481 0.71371" quat="0.652128 0.363405 -0.344543 0.569172" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0850869 0.0339683 0.001" pos="0.0761382 -0.480959 0.781712" quat="0.667253 -0.273689 -0.211736 -0.659572" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.1191 0.045462 0.001" pos="0.151208 -0.361647 0.477843" quat="0.828446 -0.242233 0.191762 0.467148" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115823 0.0369025 0.001" pos="0.056896 -0.814658 0.768773" quat="0.146948 0.550494 -0.0289711 0.821294" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11789 0.05 0.001" pos="0.00618869 -0.879232 0.787296" quat="0.747536 0.295442 -0.594093 0.0309337" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.11124 0.0446655 0.001" pos="-0.295189 -0.676264 0.762338" quat="0.253738 -0.103254 0.273179 -0.922133" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117348 0.0362526 0.001" pos="-0.425389 -0.527208 0.623344" quat="-0.0474911 0.306436 -0.157199 -0.937619" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.122771 0.05 0.001" pos="0.0689177 -0.570067 0.64875" quat="0.0047811 0.467377 0.0954326 0.878879" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0699666 0.027519 0.001" pos="0.0450439 -0.423545 0.640387" quat="0.0697374 0.48356 -0.0642732 0.870158" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.121245 0.0427829 0.001" pos="0.153756 -0.3362 0.492202" quat="0.651662 -0.55867 -0.0172516 0.512764" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.11215 0.041709 0.001" pos="-0.0056238 -0.425511 0.815692" quat="0.181018 -0.401949 -0.189222 -0.87742" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0587347 0.0221761 0.001" pos="-0.0232034 -0.459057 0.767559" quat="0.779727 -0.056199 -0.253194 -0.569878" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0697913 0.0292341 0.001" pos="-0.213002 -0.526094 0.738159" quat="0.583698 -0.178169 -0.352063 0.709651" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0544048 0.0207166 0.001" pos="0.0952904 -0.375182 0.524836" quat="0.715517 -0.17751 0.274091 0.617575" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0964057 0.0404553 0.001" pos="0.218476 -0.874414 0.631362" quat="0.90735 -0.372648 0.193721 -0.017947" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.107241 0.0464224 0.001" pos="-0.010392 -0.276925 0.733759" quat="0.769737 0.164137 0.128464 0.603374" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0975775 0.0419782 0.001" pos="0.135844 -0.953615 0.62369" quat="0.396361 0.670598 -0.388648 -0.492087" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0442745 0.015 0.001" pos="0.0914379 -0.371852 0.539009" quat="0.706806 -0.0645274 0.373854 0.597071" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0595675 0.0184081 0.001" pos="0.131984 -0.392808 0.678487" quat="0.982494 0.02666 0.1379 0.122383" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0423469 0.0173972 0.001" pos="-0.144852 -0.355637 0.651368" quat="0.129606 -0.264585 0.0919617 0.951178" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0765849 0.0264137 0.001" pos="0.202414 -0.676009 0.529715" quat="0.882648 0.130892 0.106941 -0.438592" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0863378 0.0268711 0.001" pos="0.196722 -0.86909 0.586394" quat="0.929979 -0.195799 0.310508 0.0196749" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0743267 0.03148 0.001" pos="-0.333879 -0.425663 0.735076" quat="0.608614 0.430854 0.274082 0.607316" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0912146 0.0378897 0.001" pos="0.139696 -0.383417 0.599428" quat="0.710791 0.20257 -0.00308353 0.673596" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0505414 0.0226112 0.001" pos="-0.323725 -0.492198 0.770519" quat="0.468685 0.595081 -0.162679 0.632257" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0965968 0.040261 0.001" pos="0.12073 -0.57063 0.664035" quat="0.164281 0.49579 -0.0408144 0.851785" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0801888 0.0270108 0.001" pos="0.0386489 -0.225155 0.667303" quat="0.563837 0.258628 -0.318476 0.716779" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0814559 0.0281409 0.001" pos="0.0369767 -0.446428 0.754997" quat="0.928678 0.195319 -0.221804 -0.224078" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.120341 0.0444305 0.001" pos="-0.0361891 -0.927378 0.623173" quat="0.172146 0.223443 -0.482872 -0.82902" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.106089 0.0399023 0.001" pos="0.038571 -0.917921 0.737633" quat="0.403099 -0.144144 -0.420137 -0.800137" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110564 0.0402161 0.001" pos="0.163531 -0.422847 0.661161" quat="0.838999 0.404552 -0.307127 0.195169" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.07101 0.0269175 0.001" pos="0.165831 -0.900504 0.620631" quat="0.910085 0.00859226 0.245293 -0.333921" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0736258 0.0266975 0.001" pos="-0.0461642 -0.469032 0.724381" quat="0.192032 -0.0618059 -0.425056 -0.882401" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.044653 0.0163312 0.001" pos="0.131811 -0.253375 0.60988" quat="0.976569 -0.201678 -0.066349 0.0351745" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0426292 0.015 0.001" pos="-0.179398 -0.558994 0.803289" quat="0.734292 -0.284332 -0.413597 0.457064" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0632997 0.0192715 0.001" pos="-0.407331 -0.537058 0.682587" quat="0.21806 0.144524 0.369936 -0.891465" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0505861 0.0173199 0.001" pos="0.0792438 -0.26527 0.71794" quat="0.445816 0.314812 -0.527261 0.651258" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0784281 0.0302113 0.001" pos="-0.0397852 -0.764009 0.790563" quat="0.73431 0.133359 -0.318737 0.584304" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.102152 0.0379956 0.001" pos="-0.208586 -0.708389 0.850176" quat="0.763222 -0.0800992 -0.229404 -0.598707" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0952742 0.0343619 0.001" pos="0.0989584 -0.255609 0.705854" quat="0.899051 0.0137019 -0.4208 0.120199" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.10446 0.0326734 0.001" pos="0.202912 -0.864565 0.570345" quat="0.938231 -0.119227 0.324535 -0.0135617" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0451921 0.0166173 0.001" pos="-0.305436 -0.50238 0.732258" quat="0.542196 0.0910464 0.0948851 0.829898" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0929609 0.0279862 0.001" pos="-0.356566 -0.642722 0.764603" quat="0.45202 -0.0382418 -0.0132928 -0.891089" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.105347 0.0460275 0.001" pos="0.129524 -0.199419 0.583015" quat="0.782789 -0.254354 0.121483 0.554786" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0952198 0.0419913 0.001" pos="-0.190847 -0.518001 0.764358" quat="0.91157 0.137863 -0.294327 0.251806" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0551097 0.0205358 0.001" pos="-0.0240408 -0.897692 0.722058" quat="0.771229 -0.22698 0.111034 -0.584257" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0906307 0.0282792 0.001" pos="0.245887 -0.671811 0.554766" quat="0.956291 -0.0184638 0.145443 -0.253008" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0640929 0.0235064 0.001" pos="0.102022 -0.467766 0.754085" quat="0.802046 0.21408 -0.395009 -0.393522" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.103223 0.0316362 0.001" pos="-0.271173 -0.515777 0.791514" quat="0.607856 0.422189 -0.438341 0.510024" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.121293 0.0472365 0.001" pos="0.0444221 -0.163319 0.541627" quat="0.700827 -0.253825 0.228584 0.62623" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.118248 0.05 0.001" pos="0.19359 -0.230992 0.578752" quat="0.927239 0.0236603 0.299739 0.223213" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.100711 0.0386103 0.001" pos="-0.312867 -0.578869 0.839722" quat="0.143128 -0.0579777 -0.565553 0.810125" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.116624 0.0429835 0.001" pos="0.193367 -0.402767 0.675153" quat="0.978113 0.176897 0.109356 0.00665903" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0587987 0.0234901 0.001" pos="0.181291 -0.567696 0.630795" quat="0.798802 0.116009 -0.317168 0.497857" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0999435 0.0324346 0.001" pos="-0.0120755 -0.205003 0.547147" quat="0.510186 -0.222028 0.270506 0.785647" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124556 0.0395915 0.001" pos="0.0504755 -0.49992 0.815887" quat="0.439297 -0.482089 0.0145445 -0.75789" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.11315 0.0418865 0.001" pos="0.112794 -0.506988 0.65873" quat="0.287931 0.436346 0.0964473 0.846992" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.044805 0.016532 0.001" pos="0.0707793 -0.297203 0.697522" quat="-0.214624 -0.565202 0.292256 -0.740993" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0450983 0.0164234 0.001" pos="0.0810053 -0.267185 0.644036" quat="0.947276 0.0790482 -0.230622 0.207924" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.118483 0.0384695 0.001" pos="0.0641096 -0.213399 0.711012" quat="0.604469 0.380597 -0.301743 0.631438" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108801 0.0473594 0.001" pos="-0.165726 -0.791944 0.741738" quat="0.173357 0.0682102 0.165899 0.968386" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0891048 0.0365019 0.001" pos="0.151147 -0.241837 0.580482" quat="0.747406 -0.50975 0.0829914 0.417914" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119892 0.05 0.001" pos="-0.364908 -0.60451 0.791932" quat="0.419866 -0.330228 -0.22567 -0.814699" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0631445 0.0270264 0.001" pos="0.134464 -0.403258 0.584809" quat="0.866648 -0.226737 -0.104147 0.432047" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117938 0.0370785 0.001" pos="-0.13414 -0.473864 0.772844" quat="0.261081 -0.286103 0.132223 -0.912414" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0501143 0.0218417 0.001" pos="0.0024694 -0.901392 0.659265" quat="0.8604 0.254085 -0.00801193 -0.441687" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.105647 0.0337662 0.001" pos="-0.271857 -0.528197 0.794075" quat="0.604166 0.404377 -0.502853 0.467548" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0798803 0.0275439 0.001" pos="0.199911 -0.513997 0.603563" quat="0.806223 0.00644653 -0.226242 0.546605" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0483125 0.0158032 0.001" pos="0.151514 -0.650399 0.594072" quat="0.509024 -0.314898 0.0525217 -0.799359" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.116065 0.0498323 0.001" pos="-0.319051 -0.71116 0.822295" quat="0.434474 -0.130471 0.253676 -0.854317" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.122089 0.0387045 0.001" pos="0.197104 -0.900005 0.706644" quat="0.672747 -0.696321 -0.0350952 -0.247623" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0697913 0.0302753 0.001" pos="0.0298642 -0.198077 0.576065" quat="0.597815 -0.387989 0.0968958 0.694761" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.110483 0.0460566 0.001" pos="0.0521994 -0.923905 0.64734" quat="0.898976 0.131863 0.00649093 -0.417627" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0545091 0.0211374 0.001" pos="-0.0366359 -0.242938 0.626422" quat="0.155207 -0.0597625 -0.223124 0.960497" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.12402 0.05 0.001" pos="0.0919573 -0.524987 0.665964" quat="0.270646 0.409011 -0.0800863 0.867783" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0480742 0.0193361 0.001" pos="-0.271227 -0.694753 0.731388" quat="0.615762 -0.102255 0.255566 -0.738287" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0769481 0.0277504 0.001" pos="-0.156816 -0.42716 0.682838" quat="0.19761 -0.148133 0.130671 -0.960173" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0732958 0.0258727 0.001" pos="-0.0517179 -0.242129 0.615229" quat="0.178941 -0.0624652 -0.0398367 0.981066" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0460865 0.015 0.001" pos="0.0992662 -0.473838 0.637349" quat="0.00690877 0.387731 0.226341 0.893525" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.121414 -0.348586 0.3" quat="0.973504 0 0 -0.228671" material="board"/>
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
    <body name="avocado" pos="-0.0114142 -0.388586 0.54682" quat="0.986382 -0.0421406 -0.158982 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207175 0.0207175 0.0186796" pos="0 0 -0.00727662" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0132586 0.0132586 0.016387" pos="0 0 0.00956926" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239562 0.000276536 0.00184169 0.0555856" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000276536 0.00184169 0.0555856 0.00110615 0.00736678 0.0872151" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00110615 0.00736678 0.0872151 0.00248883 0.0165752 0.118844" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00110856 -0.0143725 0.515899" xyaxes="-0.999621 0.0275289 0 0.00226607 0.0822848 0.996606" fovy="69.4"/>
  </worldbody>
</mujoco>
