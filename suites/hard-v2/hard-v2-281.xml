<mujoco model="hard-v2-281">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.298515" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 0.099035 -0.570861 0.555117" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.099035 -0.570861 0.555117 0.130334 -0.657245 0.708677" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.130334 -0.657245 0.708677 0.196468 -0.666857 0.816953" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.130334 -0.657245 0.708677 0.165652 -0.665657 0.815172" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.130334 -0.657245 0.708677 0.102319 -0.709219 0.819954" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.099035 -0.570861 0.555117 0.120181 -0.670357 0.749087" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.120181 -0.670357 0.749087 0.114587 -0.678648 0.896494" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.120181 -0.670357 0.749087 0.191946 -0.678922 0.883985" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.120181 -0.670357 0.749087 0.174368 -0.771507 0.830487" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.099035 -0.570861 0.555117 0.127866 -0.710332 0.721545" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.127866 -0.710332 0.721545 0.0938435 -0.792332 0.816715" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.127866 -0.710332 0.721545 0.0933899 -0.770128 0.849948" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 -0.0123922 -0.424267 0.483496" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0123922 -0.424267 0.483496 -0.0638278 -0.305586 0.568928" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0638278 -0.305586 0.568928 -0.121001 -0.243425 0.619126" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0638278 -0.305586 0.568928 -0.0542948 -0.252777 0.647726" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0123922 -0.424267 0.483496 -0.0549517 -0.338089 0.556546" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0549517 -0.338089 0.556546 -0.0968066 -0.277671 0.575578" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0549517 -0.338089 0.556546 -0.040679 -0.27383 0.599164" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.298515 -0.0472654 -0.614604 0.543935" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0472654 -0.614604 0.543935 -0.0299808 -0.677586 0.749648" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0299808 -0.677586 0.749648 0.0124292 -0.65667 0.890718" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0299808 -0.677586 0.749648 -0.0203905 -0.6513 0.893169" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0472654 -0.614604 0.543935 -0.165191 -0.649627 0.726855" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.165191 -0.649627 0.726855 -0.211161 -0.628253 0.868683" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.165191 -0.649627 0.726855 -0.168977 -0.678192 0.887788" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0472654 -0.614604 0.543935 -0.170763 -0.677011 0.699492" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.170763 -0.677011 0.699492 -0.211912 -0.682139 0.818556" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.170763 -0.677011 0.699492 -0.184659 -0.747035 0.825267" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.165191 -0.649627 0.726855 -0.0443087 -0.388217 0.66435" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10122 0.0315925 0.001" pos="0.107095 -0.578956 0.85602" quat="0.385237 0.354228 0.117842 0.843936" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.06751 0.0258812 0.001" pos="-0.0774021 -0.265463 0.672576" quat="0.0789087 0.520804 -0.0313468 0.849443" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0934061 0.0355132 0.001" pos="0.164547 -0.849116 0.85708" quat="0.840936 0.335509 -0.221154 -0.362423" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114985 0.040987 0.001" pos="-0.0384265 -0.178002 0.625656" quat="0.785798 0.299493 -0.049833 0.538834" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0905322 0.0368532 0.001" pos="0.00288076 -0.829312 0.783405" quat="0.0958761 0.225343 -0.528546 -0.812814" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0546843 0.0168277 0.001" pos="0.132168 -0.771031 0.864366" quat="0.823137 0.256928 -0.449149 0.233878" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0574324 0.0184799 0.001" pos="0.164483 -0.72021 0.855469" quat="0.882583 0.387513 -0.26452 0.0301755" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0551961 0.0167483 0.001" pos="0.121176 -0.658191 0.81948" quat="0.00597028 0.439582 0.0523378 0.896656" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0620352 0.0258547 0.001" pos="0.206697 -0.595662 0.844541" quat="0.623317 0.421747 0.147033 0.641862" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0915181 0.0280699 0.001" pos="-0.103189 -0.813829 0.824547" quat="0.875022 0.338583 -0.140425 -0.316193" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.095894 0.0349732 0.001" pos="0.151233 -0.864608 0.85497" quat="0.842875 0.224421 -0.150744 -0.465266" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0761128 0.0337192 0.001" pos="0.132552 -0.794958 0.81393" quat="0.806264 -0.125901 0.128983 -0.563428" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0554425 0.0231509 0.001" pos="0.0183786 -0.243101 0.576141" quat="0.95032 0.126816 0.199046 0.202954" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0762385 0.0247921 0.001" pos="-0.142013 -0.599553 0.923392" quat="0.77453 0.217847 -0.110533 0.583462" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0961263 0.031237 0.001" pos="-0.180482 -0.577263 0.929548" quat="0.662931 -0.0905354 -0.404706 0.623329" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0999583 0.0361895 0.001" pos="-0.155441 -0.16067 0.547217" quat="0.529124 -0.264348 0.200295 0.781044" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0412045 0.0176009 0.001" pos="-0.201795 -0.632857 0.878167" quat="0.238873 0.380227 0.447476 0.77339" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.119417 0.0487561 0.001" pos="-0.0478929 -0.533403 0.824563" quat="0.645509 -0.02109 -0.0799002 0.759269" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117593 0.0478693 0.001" pos="-0.214538 -0.865265 0.779681" quat="0.482012 0.388159 -0.306898 -0.723057" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0596066 0.0254494 0.001" pos="-0.00145308 -0.724693 0.908828" quat="0.487819 -0.449121 0.193797 -0.723025" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0470827 0.018368 0.001" pos="-0.174018 -0.684357 0.831684" quat="0.74119 0.0148387 -0.501924 0.445522" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.053957 0.0192397 0.001" pos="0.151146 -0.777775 0.895113" quat="0.013515 -0.575704 0.0598147 -0.815356" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.108476 0.0448827 0.001" pos="0.299278 -0.675317 0.756308" quat="0.950736 -0.267415 0.15681 -0.00096195" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0793422 0.0352669 0.001" pos="-0.275238 -0.739571 0.833582" quat="0.0579331 0.095766 -0.49757 0.860172" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0514422 0.0197784 0.001" pos="-0.000748713 -0.287379 0.651189" quat="0.946879 0.175261 -0.255811 -0.0852274" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0721246 0.0221741 0.001" pos="-0.145545 -0.260239 0.531708" quat="0.179301 -0.314271 0.0486199 0.930979" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0548833 0.0201039 0.001" pos="0.0102186 -0.589878 0.890156" quat="0.815392 0.23889 0.122873 0.512805" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0651941 0.0238923 0.001" pos="0.0683995 -0.619319 0.846031" quat="0.900273 -0.330979 -0.0550741 0.277361" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.111312 0.0499968 0.001" pos="0.0749882 -0.833019 0.836351" quat="0.39427 0.103867 -0.489178 -0.771017" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.074312 0.0225052 0.001" pos="0.18016 -0.821677 0.761762" quat="0.753878 0.156502 0.269975 -0.578177" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0705111 0.024927 0.001" pos="0.19934 -0.755453 0.842725" quat="0.794301 0.23052 -0.183692 -0.531228" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0880808 0.0264615 0.001" pos="-0.0843955 -0.305114 0.731275" quat="0.370546 -0.4655 -0.0903762 -0.798647" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.111695 0.05 0.001" pos="0.189885 -0.787632 0.854657" quat="0.606472 0.325901 -0.518074 -0.507523" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0950244 0.0336525 0.001" pos="-0.111757 -0.161216 0.62791" quat="0.488654 0.0174009 0.210756 0.846461" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0620317 0.0263676 0.001" pos="-0.243757 -0.74717 0.751256" quat="0.259125 0.014954 0.0855508 -0.961931" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.111529 0.0405889 0.001" pos="-0.111028 -0.633354 0.865387" quat="0.924036 0.0975475 -0.286098 0.23407" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0545367 0.021338 0.001" pos="-0.0866601 -0.29442 0.686048" quat="0.46226 -0.259903 -0.437227 -0.72636" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0857883 0.0303273 0.001" pos="-0.0447599 -0.160059 0.611344" quat="0.665785 -0.324911 -0.0737714 0.667624" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0880046 0.0318539 0.001" pos="-0.121954 -0.68846 0.871423" quat="0.885106 -0.0885183 -0.407979 0.205681" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0913328 0.0354366 0.001" pos="-0.155301 -0.282609 0.641782" quat="0.108022 0.210514 -0.322532 0.916509" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0450258 0.015 0.001" pos="0.220007 -0.635898 0.757969" quat="0.940326 -0.22966 0.0426656 0.247433" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0515981 0.0216212 0.001" pos="0.215185 -0.671931 0.725365" quat="0.983753 0.0412983 0.14758 -0.0935171" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.112992 0.0494891 0.001" pos="-0.328712 -0.728266 0.801733" quat="0.189063 0.0157658 0.148402 -0.970558" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101453 0.0346457 0.001" pos="0.18263 -0.662653 0.881861" quat="0.853627 0.311401 -0.291558 0.298905" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.101468 0.0434577 0.001" pos="0.177503 -0.798849 0.894396" quat="0.911565 -0.147164 -0.368562 -0.107491" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0407522 0.015 0.001" pos="-0.169121 -0.708924 0.836548" quat="0.918923 0.0694829 -0.302663 -0.243204" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.044621 0.0194717 0.001" pos="0.130122 -0.649895 0.816561" quat="0.733981 -0.30845 -0.576211 0.184693" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119485 0.05 0.001" pos="-0.0272671 -0.301945 0.720093" quat="0.694777 -0.286619 -0.589327 -0.296358" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100262 0.0314542 0.001" pos="0.27919 -0.647218 0.807806" quat="0.953838 -0.287606 0.00752781 0.0861322" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.116477 0.0440348 0.001" pos="-0.338615 -0.714958 0.806088" quat="0.126852 0.0454311 0.0189719 -0.990699" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0803655 0.0271163 0.001" pos="0.0365359 -0.629098 0.874501" quat="0.280088 0.0583523 -0.234248 0.929125" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0947748 0.0387452 0.001" pos="0.258945 -0.754282 0.799982" quat="0.851035 0.264374 -0.0670054 -0.448726" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0760669 0.0286426 0.001" pos="0.252522 -0.677561 0.809764" quat="0.931018 0.343853 0.110587 -0.0523582" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0999675 0.0396985 0.001" pos="0.100949 -0.893311 0.765832" quat="0.717438 0.0918621 0.193359 -0.662915" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0866118 0.026765 0.001" pos="0.0387096 -0.583768 0.834793" quat="0.896423 0.0908387 0.0135668 0.433577" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.102612 0.0363683 0.001" pos="0.0985204 -0.608598 0.839661" quat="0.443468 0.235583 -0.446635 0.740509" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.109804 0.0449057 0.001" pos="0.0394237 -0.810752 0.716103" quat="0.402728 -0.0947154 0.472827 -0.777994" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0896572 0.0398676 0.001" pos="-0.0765877 -0.717011 0.859651" quat="0.96718 0.024134 -0.10285 -0.231088" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0794119 0.0318184 0.001" pos="-0.28725 -0.573146 0.859342" quat="0.285131 -0.125439 -0.231905 0.921513" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0753242 0.0268258 0.001" pos="-0.0084925 -0.570662 0.908702" quat="0.61954 -0.0188521 -0.1839 0.762886" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0449902 0.015 0.001" pos="0.205075 -0.710852 0.813722" quat="0.910262 -0.00207837 0.0142204 -0.413782" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0579961 0.0224784 0.001" pos="-0.0894487 -0.635044 0.879687" quat="0.149633 0.139482 0.0413985 0.977978" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0876991 0.0350628 0.001" pos="-0.292344 -0.714006 0.762817" quat="0.166073 0.0502756 -0.0282163 -0.984427" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0869603 0.0272645 0.001" pos="-0.151965 -0.186153 0.545383" quat="0.431872 -0.34495 0.0887904 0.828621" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0972833 0.0316025 0.001" pos="-0.0155625 -0.767866 0.839688" quat="0.0172609 -0.00150991 -0.408911 -0.91241" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0532286 0.0189562 0.001" pos="0.125351 -0.704751 0.883134" quat="0.380117 -0.219231 -0.417732 -0.795581" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0740872 0.0290743 0.001" pos="-0.13881 -0.243326 0.643477" quat="0.165356 0.131441 -0.0267112 0.977071" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.118165 0.0375801 0.001" pos="-0.288863 -0.729663 0.895615" quat="0.220333 -0.0147971 -0.282134 -0.933614" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0436826 0.0184203 0.001" pos="-0.174521 -0.673052 0.872059" quat="0.820971 -0.237972 -0.203106 -0.477624" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0684559 0.0222735 0.001" pos="-0.0839153 -0.649106 0.84113" quat="0.253842 0.154921 -0.506372 0.809414" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.116555 0.039488 0.001" pos="-0.0427691 -0.763552 0.929124" quat="0.529227 -0.210794 -0.171274 -0.803834" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0739666 0.0288609 0.001" pos="0.0353299 -0.236384 0.572043" quat="0.907324 0.322396 0.222334 0.152941" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0621484 0.0245294 0.001" pos="0.0417238 -0.725275 0.87595" quat="0.74316 -0.45046 0.126287 -0.478383" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0894069 0.0333728 0.001" pos="-0.035328 -0.734306 0.935903" quat="0.355445 -0.400743 0.175977 -0.825891" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0821474 0.0368365 0.001" pos="-0.118316 -0.235431 0.64316" quat="0.177904 0.262235 0.114928 0.941475" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10072 0.0329524 0.001" pos="-0.178584 -0.276604 0.657447" quat="0.0587345 0.378431 -0.129773 0.914604" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.101423 0.0341496 0.001" pos="0.0814954 -0.865771 0.731925" quat="0.628941 -0.0479297 0.410757 -0.658343" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0916913 0.03531 0.001" pos="-0.158529 -0.681618 0.905139" quat="0.78837 0.0258604 -0.464589 0.402444" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0855101 0.0346333 0.001" pos="-0.305915 -0.661776 0.868996" quat="0.164218 0.0408037 -0.246568 -0.954239" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113199 0.0473162 0.001" pos="0.17411 -0.788655 0.915569" quat="0.833612 -0.189917 -0.0081096 -0.518611" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0897317 0.0381524 0.001" pos="-0.0634466 -0.589287 0.891421" quat="0.401488 0.175368 -0.0656927 0.896514" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0971369 0.039665 0.001" pos="0.243918 -0.61664 0.736456" quat="0.853595 -0.482721 -0.0862594 0.175827" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0904219 0.0398662 0.001" pos="0.257781 -0.758017 0.777122" quat="0.969331 0.186171 0.118447 -0.108201" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0423758 0.0174369 0.001" pos="-0.0544907 -0.211044 0.610259" quat="0.687422 0.21257 0.413678 0.557795" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0895403 0.0345373 0.001" pos="0.167683 -0.768342 0.834679" quat="0.713943 -0.00175216 -0.128995 -0.688217" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0971727 0.0307453 0.001" pos="-0.0938717 -0.759395 0.896732" quat="0.904192 -0.128991 -0.0130745 -0.406973" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.076984 0.0310967 0.001" pos="0.161343 -0.80906 0.748156" quat="0.731164 -0.0777716 0.438106 -0.517121" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.111446 0.0362087 0.001" pos="-0.138476 -0.672779 0.920843" quat="0.126073 -0.146873 -0.304497 -0.932639" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0805688 0.0340111 0.001" pos="0.0617422 -0.776305 0.769892" quat="0.501444 0.0235753 0.199929 -0.841443" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.107303 0.0422827 0.001" pos="-0.157097 -0.524842 0.90531" quat="0.842087 0.109136 -0.110889 0.516412" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0907825 0.0408253 0.001" pos="0.144534 -0.832373 0.756788" quat="0.796166 -0.0309685 0.0763086 -0.599448" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0914587 0.0299826 0.001" pos="0.163239 -0.594518 0.942168" quat="0.601857 -0.0542382 -0.509265 0.612761" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0808135 0.0321407 0.001" pos="-0.233774 -0.747283 0.892365" quat="0.400642 0.0281556 -0.181601 -0.897616" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0902375 0.0285033 0.001" pos="0.00860724 -0.670314 0.836497" quat="0.206388 0.0357925 -0.438723 0.873868" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.105955 0.0473412 0.001" pos="-0.126462 -0.313681 0.711283" quat="0.150387 -0.438004 0.111181 -0.879304" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0985099 0.0343072 0.001" pos="0.00653309 -0.661428 0.869171" quat="0.0835464 0.0920027 -0.196986 0.972498" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0984804 0.0368337 0.001" pos="0.0256983 -0.629436 0.81179" quat="0.116764 0.305822 0.51082 0.794923" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0933692 0.0282229 0.001" pos="0.0101129 -0.66176 0.918525" quat="0.0515176 0.12295 0.227139 0.964695" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0952009 0.0299035 0.001" pos="0.105074 -0.688053 0.941527" quat="0.160976 -0.367023 -0.255235 -0.879907" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0507397 0.0211812 0.001" pos="-0.109675 -0.659866 0.909445" quat="0.963272 0.152151 -0.144543 0.167526" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.069432 0.0265356 0.001" pos="-0.201086 -0.250325 0.593287" quat="-0.0293645 0.157746 -0.424859 -0.890926" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0908066 0.0319026 0.001" pos="-0.0022253 -0.765531 0.843634" quat="0.133225 0.134814 -0.192459 0.962827" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11737 0.0360681 0.001" pos="-0.139202 -0.689358 0.926398" quat="0.157347 -0.17464 -0.11035 -0.965695" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0836498 0.0372736 0.001" pos="-0.219518 -0.777658 0.823018" quat="0.650812 -0.116086 -0.00947344 -0.750252" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0482729 0.0209614 0.001" pos="-0.199444 -0.568566 0.861988" quat="0.563677 0.482176 0.350904 0.571525" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0895875 0.0332469 0.001" pos="-0.130632 -0.717979 0.870803" quat="0.840889 -0.415155 -0.182645 -0.295284" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0844889 0.0301747 0.001" pos="-0.0536573 -0.188706 0.564552" quat="0.806455 -0.257848 -0.0984811 0.522921" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.119347 0.0432117 0.001" pos="0.151862 -0.540082 0.847305" quat="0.675289 0.125935 -0.147994 0.711493" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.11024 0.0483315 0.001" pos="0.260259 -0.580142 0.86666" quat="0.874861 0.219168 0.0970817 0.420903" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109919 0.0365416 0.001" pos="-0.290184 -0.672159 0.917407" quat="0.00962917 0.121516 0.12064 0.985184" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0804551 0.0321729 0.001" pos="0.0870609 -0.86487 0.760306" quat="0.661185 -0.0252394 0.359179 -0.65817" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0670158 0.0262073 0.001" pos="0.119424 -0.81398 0.874118" quat="0.267524 -0.305726 0.0485005 -0.912475" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0667122 0.0279463 0.001" pos="-0.107475 -0.23183 0.510228" quat="0.538056 -0.365486 0.244993 0.718954" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.116755 0.0407522 0.001" pos="0.0814359 -0.73455 0.912473" quat="0.100713 -0.433503 0.325484 -0.834262" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.112238 0.0356684 0.001" pos="-0.125667 -0.133364 0.556178" quat="0.688172 -0.0742654 0.284592 0.663259" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.049394 0.0199998 0.001" pos="-0.240094 -0.574602 0.854488" quat="0.492418 -0.0593058 -0.0643336 0.86595" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0514703 0.0213758 0.001" pos="-0.0763281 -0.209126 0.603602" quat="0.584106 -0.129638 0.0550955 0.799361" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.118425 0.0447615 0.001" pos="-0.188948 -0.302941 0.497806" quat="0.0605328 -0.256553 0.115569 0.957685" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0966454 0.0411074 0.001" pos="0.213337 -0.78645 0.892587" quat="0.779083 -0.0567772 -0.0387726 -0.623139" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0635177 0.0205259 0.001" pos="-0.289048 -0.668981 0.81209" quat="0.0900174 -0.0262801 0.171108 0.980779" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.112098 0.036434 0.001" pos="-0.266274 -0.833602 0.788954" quat="0.302617 0.286714 -0.436999 -0.797026" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0421267 0.0158177 0.001" pos="-0.212297 -0.625289 0.761304" quat="0.254655 0.161687 -0.0300019 0.952947" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0972334 0.0295822 0.001" pos="0.0308304 -0.75016 0.910197" quat="0.323068 -0.146628 0.14914 -0.922976" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.071883 0.0312852 0.001" pos="-0.143807 -0.603709 0.924767" quat="0.763873 0.24769 -0.0874458 0.589492" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0886472 0.0316317 0.001" pos="-0.0880798 -0.756795 0.85217" quat="0.969792 0.140883 -0.192908 -0.049423" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.118457 0.0397609 0.001" pos="0.306593 -0.758729 0.843292" quat="0.997516 0.0186378 -0.0471786 0.0488742" material="leaf"/>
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
    <body name="avocado" pos="-0.0113359 -0.350173 0.573914" quat="0.985083 0.15366 -0.0774632 0">
      <geom name="avocado_body" type="ellipsoid" size="0.019467 0.019467 0.0188412" pos="0 0 -0.00689858" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0127666 0.0127666 0.0166677" pos="0 0 0.0090721" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0237398 -0.00198551 -0.00089832 0.049703" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00198551 -0.00089832 0.049703 -0.00794205 -0.00359328 0.0756661" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00794205 -0.00359328 0.0756661 -0.0178696 -0.00808488 0.101629" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0165958 -0.000773127 0.542233" xyaxes="-0.99398 0.109564 0 0.0110247 0.100017 0.994925" fovy="69.4"/>
  </worldbody>
</mujoco>
