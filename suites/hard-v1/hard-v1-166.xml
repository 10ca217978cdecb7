<mujoco model="hard-v1-166">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.327976" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.327976 -0.0606416 -0.408102 0.571103" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0606416 -0.408102 0.571103 -0.169502 -0.376773 0.690848" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.169502 -0.376773 0.690848 -0.209913 -0.32618 0.747957" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.169502 -0.376773 0.690848 -0.206737 -0.366144 0.795197" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0606416 -0.408102 0.571103 -0.0497402 -0.284828 0.659088" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0606416 -0.408102 0.571103 -0.0718594 -0.286 0.653506" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.012" fromto="0.01 -0.5 0.327976 -0.0370886 -0.578392 0.494626" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00848528" fromto="-0.0370886 -0.578392 0.494626 -0.133987 -0.536255 0.584746" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.133987 -0.536255 0.584746 -0.191283 -0.519204 0.677566" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.133987 -0.536255 0.584746 -0.171155 -0.472953 0.632676" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.133987 -0.536255 0.584746 -0.163271 -0.499534 0.672083" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0370886 -0.578392 0.494626 -0.04303 -0.62007 0.622189" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.04303 -0.62007 0.622189 -0.0429015 -0.616338 0.725302" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.04303 -0.62007 0.622189 -0.0694756 -0.68596 0.685672" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.04303 -0.62007 0.622189 -0.0643047 -0.66447 0.690111" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.327976 0.0897688 -0.556898 0.56745" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0897688 -0.556898 0.56745 0.216368 -0.573413 0.67084" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.216368 -0.573413 0.67084 0.27086 -0.570935 0.764486" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.216368 -0.573413 0.67084 0.279213 -0.609879 0.763287" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0897688 -0.556898 0.56745 0.174235 -0.649374 0.718954" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.174235 -0.649374 0.718954 0.295026 -0.683686 0.794019" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.174235 -0.649374 0.718954 0.260334 -0.746719 0.789963" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.174235 -0.649374 0.718954 0.19825 -0.752464 0.799" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0897688 -0.556898 0.56745 0.154991 -0.477188 0.714096" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.154991 -0.477188 0.714096 0.253197 -0.410449 0.77488" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.154991 -0.477188 0.714096 0.165003 -0.441068 0.81991" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.154991 -0.477188 0.714096 0.182589 -0.471983 0.826055" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="-0.169502 -0.376773 0.690848 -0.0106054 -0.318863 0.668642" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.091832 0.0334894 0.001" pos="0.216576 -0.653613 0.837966" quat="0.366574 -0.269198 -0.353037 -0.817631" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0450003 0.015 0.001" pos="-0.156664 -0.403833 0.789245" quat="0.654193 0.60662 -0.451634 -0.00836879" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0536595 0.0180758 0.001" pos="-0.0314318 -0.717287 0.667916" quat="0.837158 0.0827813 0.0187415 -0.540335" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0593957 0.0257069 0.001" pos="0.344735 -0.628336 0.794158" quat="0.753352 0.516282 0.229416 0.336573" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0924924 0.0311023 0.001" pos="-0.118952 -0.454953 0.717725" quat="0.787565 0.30722 -0.419395 0.330855" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0750631 0.029204 0.001" pos="0.309264 -0.384563 0.71085" quat="0.907246 0.056672 0.390629 0.145264" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0955692 0.0380026 0.001" pos="0.240921 -0.70851 0.795399" quat="0.501512 -0.274459 0.151711 -0.806314" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0637391 0.0198618 0.001" pos="0.245221 -0.369512 0.7118" quat="0.792911 -0.0935087 0.29655 0.52403" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0506461 0.0162323 0.001" pos="0.233111 -0.73898 0.838197" quat="0.412247 -0.515221 -0.338077 -0.671047" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0438553 0.0172886 0.001" pos="0.341463 -0.676183 0.758646" quat="0.938934 -0.113589 0.307342 0.105076" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0707457 0.0212359 0.001" pos="-0.138111 -0.556318 0.728049" quat="0.787444 -0.117961 -0.393862 -0.459226" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.121913 0.0416791 0.001" pos="0.0423244 -0.741667 0.694146" quat="0.928128 0.0755698 -0.120494 -0.344018" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0985678 0.0312267 0.001" pos="0.342775 -0.474339 0.786331" quat="0.94558 0.158507 -0.113278 -0.260618" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0592243 0.0229033 0.001" pos="0.332206 -0.734832 0.775736" quat="0.98954 0.0704396 0.102096 0.0736566" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0770703 0.028063 0.001" pos="0.166641 -0.542773 0.793849" quat="0.736966 -0.0801286 -0.327101 -0.586059" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.110234 0.0422262 0.001" pos="-0.296003 -0.509502 0.616985" quat="0.056547 -0.155296 0.00506471 0.986235" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0976418 0.0311189 0.001" pos="0.374218 -0.611111 0.709763" quat="0.977302 -0.123966 0.171313 -0.0128232" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103203 0.0345644 0.001" pos="0.253835 -0.296562 0.743235" quat="0.575948 -0.413501 -0.2429 0.662043" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0802801 0.031396 0.001" pos="0.00366333 -0.229602 0.639582" quat="0.928646 0.184217 0.136533 0.291614" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.116354 0.0374945 0.001" pos="0.106874 -0.804384 0.730348" quat="0.434833 0.0670845 0.146933 -0.885906" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0575435 0.0239356 0.001" pos="-0.171783 -0.567614 0.727953" quat="0.573767 -0.552441 -0.0235433 -0.60419" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0697543 0.0276595 0.001" pos="0.264488 -0.493752 0.827448" quat="0.970221 -0.20452 0.0186036 -0.128441" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0931218 0.0362921 0.001" pos="0.121462 -0.754507 0.699907" quat="0.373236 0.30738 -0.255534 -0.837206" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0608691 0.0229991 0.001" pos="0.246371 -0.471881 0.776654" quat="0.853872 -0.520236 -0.00519162 0.0151621" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0903331 0.0358087 0.001" pos="-0.123919 -0.724549 0.633488" quat="0.418845 0.102114 0.189107 -0.882259" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0843202 0.033514 0.001" pos="-0.173079 -0.248484 0.708904" quat="0.715149 -0.327229 -0.133276 0.603093" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.102619 0.0312827 0.001" pos="0.379548 -0.650849 0.717585" quat="0.951575 -0.145016 0.226789 -0.148466" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.116806 0.0372187 0.001" pos="0.153999 -0.860988 0.738691" quat="0.461014 0.345835 -0.111114 -0.809641" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0651404 0.0289208 0.001" pos="0.318767 -0.545948 0.782227" quat="0.845916 -0.252545 -0.303397 0.358604" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0676457 0.0303596 0.001" pos="-0.11961 -0.707881 0.651791" quat="0.37548 0.0297338 0.349342 -0.857957" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0712858 0.0239622 0.001" pos="0.308435 -0.774912 0.727743" quat="0.589116 0.683642 0.0685013 -0.425305" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0545328 0.019422 0.001" pos="-0.100578 -0.236417 0.614116" quat="0.428207 -0.331859 0.0101131 0.84048" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0409773 0.015 0.001" pos="0.254958 -0.458919 0.791631" quat="0.887609 -0.0833036 -0.334488 -0.305498" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0865649 0.0311559 0.001" pos="0.175449 -0.56764 0.859386" quat="0.618949 -0.286053 0.0708768 -0.728047" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0629487 0.0256004 0.001" pos="-0.269447 -0.379333 0.747996" quat="0.0541925 0.048974 -0.0896658 -0.99329" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.112978 0.0452216 0.001" pos="0.282705 -0.785347 0.86486" quat="0.69034 -0.0367559 -0.392058 -0.606935" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0443287 0.0199216 0.001" pos="-0.168635 -0.398135 0.825017" quat="0.897044 0.0398378 -0.338952 -0.280779" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0766269 0.032757 0.001" pos="-0.295988 -0.385833 0.788714" quat="0.092446 0.0664572 -0.298506 -0.947592" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0697503 0.026521 0.001" pos="-0.211861 -0.388983 0.791964" quat="0.590064 -0.142734 -0.601766 -0.518968" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0720301 0.0295921 0.001" pos="0.238285 -0.378709 0.851249" quat="0.535002 0.391758 -0.375127 0.647749" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0779286 0.0268571 0.001" pos="-0.00220478 -0.743139 0.675726" quat="0.770339 -0.493848 0.212475 -0.342851" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0693136 0.0286213 0.001" pos="0.258331 -0.505027 0.821211" quat="0.865856 -0.459206 0.0768415 -0.183082" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0979616 0.0369501 0.001" pos="0.266279 -0.398982 0.820374" quat="0.928352 -0.134157 -0.0632341 0.340833" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0888334 0.0305119 0.001" pos="-0.0933518 -0.602104 0.767882" quat="0.43129 0.417271 -0.10053 0.793579" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.101005 0.0429815 0.001" pos="0.252253 -0.635545 0.826353" quat="0.852487 0.18597 -0.413865 0.259608" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0411751 0.0178742 0.001" pos="0.00763193 -0.638362 0.675369" quat="0.949841 -0.219774 -0.0871113 -0.204729" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.087398 0.0285757 0.001" pos="-0.108403 -0.299548 0.731581" quat="0.119603 0.45473 -0.197037 0.860286" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0500031 0.0209644 0.001" pos="-0.121337 -0.289984 0.690602" quat="0.0696307 0.331775 -0.139956 0.930317" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0413055 0.0158744 0.001" pos="0.253102 -0.651562 0.725502" quat="0.658526 0.240958 -0.236081 -0.672718" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.110038 0.0449638 0.001" pos="0.189204 -0.554113 0.851277" quat="0.776715 -0.0896783 -0.296171 -0.548593" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0624647 0.0236315 0.001" pos="0.282172 -0.42446 0.707012" quat="0.926173 0.166829 0.337946 -0.0127954" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0481452 0.0182784 0.001" pos="0.269583 -0.794956 0.751189" quat="0.71807 0.257068 0.19734 -0.615913" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109409 0.0478383 0.001" pos="-0.13643 -0.325886 0.715488" quat="0.122165 0.393482 -0.175098 0.894197" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.101711 0.0379649 0.001" pos="-0.0804011 -0.768226 0.64362" quat="0.646814 0.0585767 0.195773 -0.73476" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108834 0.033531 0.001" pos="-0.119168 -0.388083 0.658678" quat="0.799569 -0.139869 -0.104435 0.574647" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100217 0.0342667 0.001" pos="-0.214318 -0.254075 0.796344" quat="0.662513 -0.0796402 -0.186558 0.721062" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104966 0.0453999 0.001" pos="-0.00312725 -0.20045 0.60504" quat="0.87193 -0.16187 0.150568 0.436881" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.100703 0.0347393 0.001" pos="-0.118989 -0.31531 0.845131" quat="0.915925 -0.156271 -0.316659 0.190757" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0733595 0.0262729 0.001" pos="-0.280313 -0.335571 0.76307" quat="0.197515 0.0178891 0.373655 0.906118" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0491717 0.018359 0.001" pos="0.217221 -0.576811 0.769801" quat="-0.0379987 0.526503 0.259365 0.808752" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0639762 0.0237514 0.001" pos="-0.142923 -0.666448 0.690659" quat="0.0107962 -0.0157041 0.429451 -0.902889" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0673475 0.0208062 0.001" pos="0.332475 -0.610178 0.700793" quat="0.979583 0.0183272 0.18074 -0.0861045" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109122 0.0410626 0.001" pos="-0.12098 -0.458137 0.759631" quat="0.849961 -0.246509 -0.436186 0.162915" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0710532 0.0230769 0.001" pos="0.242534 -0.727967 0.862987" quat="0.867767 0.127084 -0.44895 0.171098" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0944271 0.0304593 0.001" pos="0.264423 -0.402812 0.818388" quat="0.760757 0.55382 0.188897 0.280803" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0540468 0.0224293 0.001" pos="0.159167 -0.757674 0.855682" quat="0.146721 -0.442105 -0.200668 -0.861829" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0839622 0.0252556 0.001" pos="0.293775 -0.758605 0.808559" quat="0.89187 -0.441472 -0.0380423 -0.090678" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0679652 0.0302568 0.001" pos="-0.248115 -0.367064 0.809071" quat="0.459882 -0.239926 -0.412342 -0.748945" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118405 0.0366546 0.001" pos="0.0711874 -0.296586 0.677795" quat="0.827323 -0.529422 -0.187096 -0.0156017" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100105 0.041595 0.001" pos="-0.131487 -0.645714 0.773899" quat="0.239095 0.416493 -0.0815951 0.873332" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0455962 0.0204167 0.001" pos="-0.188962 -0.269938 0.741324" quat="0.759458 0.305776 0.271039 0.506224" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.118829 0.0473734 0.001" pos="0.360346 -0.55046 0.66387" quat="0.952191 0.259468 0.154924 0.0447921" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0659676 0.0280537 0.001" pos="-0.232541 -0.572927 0.630883" quat="0.292968 0.0780172 -0.11557 -0.9459" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.086626 0.0343545 0.001" pos="-0.0836729 -0.498904 0.735262" quat="0.939423 -0.0954337 -0.327837 -0.0300052" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0721415 0.0255919 0.001" pos="0.230347 -0.331041 0.794411" quat="0.558495 -0.283648 -0.521103 0.579724" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0775747 0.028881 0.001" pos="0.358448 -0.61637 0.789993" quat="0.868722 -0.296424 -0.105493 0.382526" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0531937 0.0196451 0.001" pos="-0.167799 -0.457167 0.607962" quat="0.585892 0.0438562 0.241241 0.772405" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.109034 0.0399163 0.001" pos="-0.303816 -0.537276 0.635075" quat="0.0861719 0.122118 0.151471 -0.977097" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116177 0.0432693 0.001" pos="0.260779 -0.612378 0.875776" quat="0.725064 0.243131 -0.464722 0.446322" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0724698 0.0307563 0.001" pos="0.228101 -0.401717 0.769658" quat="0.929936 0.14643 0.0706348 0.329829" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0888007 0.0362442 0.001" pos="-0.159343 -0.663453 0.660116" quat="0.0650034 0.0406336 -0.175226 -0.981539" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0603043 0.0207939 0.001" pos="-0.175669 -0.301083 0.803779" quat="0.817052 -0.0458621 -0.224969 0.528878" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0754136 0.0328906 0.001" pos="0.188923 -0.784544 0.746421" quat="0.5154 0.263591 -0.290553 -0.76188" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0816864 0.0251825 0.001" pos="-0.135961 -0.259539 0.685288" quat="0.225293 0.0811873 -0.39774 0.885694" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0431611 0.0190712 0.001" pos="-0.0453185 -0.314264 0.687182" quat="0.835326 0.0880917 -0.539217 0.0609531" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.11566 0.040096 0.001" pos="0.327412 -0.814796 0.700867" quat="0.869817 -0.0102663 0.395454 -0.294835" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.084902 0.0310412 0.001" pos="-0.221996 -0.435817 0.640205" quat="0.51894 0.0424165 0.193575 0.831523" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0986156 0.0442344 0.001" pos="0.00727068 -0.227204 0.608" quat="0.905334 -0.147593 0.103145 0.384639" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0679406 0.0291694 0.001" pos="0.133979 -0.769565 0.748583" quat="0.39733 0.125463 -0.0341824 -0.908416" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0467369 0.0153338 0.001" pos="0.329675 -0.562778 0.747583" quat="0.985476 0.0719036 0.143051 0.0566012" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113658 0.041124 0.001" pos="-0.193746 -0.254951 0.680575" quat="0.100884 0.127048 0.179256 0.970334" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0406691 0.015 0.001" pos="0.120094 -0.498593 0.765586" quat="0.316402 -0.261579 -0.111066 -0.905058" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0454864 0.0152803 0.001" pos="0.283833 -0.661554 0.73692" quat="0.696342 0.369683 -0.176042 -0.58945" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.101378 0.0349359 0.001" pos="0.22093 -0.308508 0.754827" quat="0.668307 -0.0142651 0.0339026 0.742976" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0899688 0.0379366 0.001" pos="-0.248449 -0.465492 0.628104" quat="0.232145 -0.0506959 0.209532 0.948491" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106464 0.0449397 0.001" pos="-0.0706094 -0.190885 0.577974" quat="0.517147 -0.487549 -0.0595844 0.700931" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0463578 0.0200077 0.001" pos="-0.185053 -0.414187 0.826605" quat="0.769369 -0.29116 -0.122536 -0.555232" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0460172 0.015 0.001" pos="0.308582 -0.740299 0.780843" quat="0.797804 0.0460629 0.0794828 -0.595877" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0782605 0.0332762 0.001" pos="0.0367633 -0.660713 0.679942" quat="0.925296 -0.267208 -0.0647254 -0.261222" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.108208 0.0420511 0.001" pos="-0.189697 -0.676115 0.710775" quat="-0.0233814 0.107583 0.551154 0.827109" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0909771 0.0346878 0.001" pos="0.358945 -0.645479 0.726139" quat="0.920374 -0.228215 0.227012 0.222024" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.041884 0.0172965 0.001" pos="-0.0759706 -0.617325 0.712029" quat="0.584113 0.0374761 -0.594317 0.551538" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0589803 0.0221893 0.001" pos="-0.224609 -0.309291 0.734959" quat="0.485181 0.0350492 0.0784129 0.870185" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.11375 0.0491242 0.001" pos="-0.290516 -0.518724 0.676215" quat="0.0764286 0.00197821 -0.235003 -0.968983" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0416913 0.015 0.001" pos="-0.116946 -0.29847 0.67455" quat="0.135119 0.266176 -0.326955 0.896657" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0783207 0.0239777 0.001" pos="-0.102528 -0.232727 0.58844" quat="0.511664 -0.257852 0.171256 0.801488" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.120124 0.0387512 0.001" pos="0.270277 -0.514283 0.85159" quat="0.583736 0.393968 -0.167221 0.689984" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.055762 0.0200592 0.001" pos="-0.210353 -0.29953 0.777213" quat="0.615243 0.178065 0.132925 0.756373" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0757058 0.0304864 0.001" pos="-0.166327 -0.246963 0.7552" quat="0.816023 0.272706 0.116858 0.496066" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0732691 0.0236763 0.001" pos="-0.223518 -0.438687 0.650653" quat="0.341286 -0.205555 -0.185338 0.898288" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.115047 0.0440739 0.001" pos="-0.126608 -0.256291 0.816677" quat="0.824429 0.365958 -0.152663 0.403838" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.061415 0.0202675 0.001" pos="-0.213858 -0.292736 0.789002" quat="0.645445 0.0479893 -0.0303702 0.761692" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.109045 0.0382058 0.001" pos="-0.240686 -0.434843 0.605457" quat="0.337449 -0.155046 -0.0718053 0.925707" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.110202 0.0380387 0.001" pos="-0.180378 -0.631275 0.723287" quat="0.184237 0.0501234 -0.487295 0.852108" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.076205 0.0296403 0.001" pos="-0.183966 -0.59246 0.731403" quat="0.724572 -0.122908 -0.30455 -0.60592" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0791522 0.0309516 0.001" pos="-0.035286 -0.250698 0.574704" quat="0.764733 -0.101229 0.320012 0.550026" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0561779 0.0177304 0.001" pos="0.187978 -0.78901 0.74199" quat="0.680166 0.0420401 0.370648 -0.631052" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0903382 0.0385985 0.001" pos="0.114224 -0.542067 0.853437" quat="0.345528 -0.283575 0.0703392 -0.891767" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0849067 0.0358428 0.001" pos="0.0335287 -0.676153 0.717962" quat="0.934822 0.093953 -0.171477 -0.29644" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.124941 -0.312995 0.3" quat="0.941904 0 0 -0.335881" material="board"/>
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
    <body name="avocado" pos="-0.0149411 -0.352995 0.594413" quat="0.990781 -0.13371 -0.021783 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204057 0.0204057 0.023864" pos="0 0 -0.00688917" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0145352 0.0145352 0.0216935" pos="0 0 0.00905973" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0287532 0.000859384 0.00147431 0.0459556" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000859384 0.00147431 0.0459556 0.00343753 0.00589722 0.0631581" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00343753 0.00589722 0.0631581 0.00773445 0.0132687 0.0803605" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0247291 0.0100628 0.627301" xyaxes="-0.994083 0.10862 0 -0.0097419 -0.0891569 0.99597" fovy="69.4"/>
  </worldbody>
</mujoco>
