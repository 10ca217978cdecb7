<mujoco model="hard-v1-083">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278049" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278049 -0.0305344 -0.514791 0.418756" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0305344 -0.514791 0.418756 -0.0946177 -0.489347 0.476642" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0946177 -0.489347 0.476642 -0.134837 -0.444138 0.507016" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0946177 -0.489347 0.476642 -0.11916 -0.471458 0.534899" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0305344 -0.514791 0.418756 -0.112654 -0.575659 0.460684" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.112654 -0.575659 0.460684 -0.178321 -0.605993 0.451128" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.112654 -0.575659 0.460684 -0.193136 -0.579365 0.47799" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.278049 0.0724951 -0.540778 0.463059" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0724951 -0.540778 0.463059 0.137771 -0.516766 0.5611" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.137771 -0.516766 0.5611 0.164361 -0.534065 0.626153" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.137771 -0.516766 0.5611 0.144655 -0.510513 0.635679" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.137771 -0.516766 0.5611 0.157071 -0.504458 0.650109" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0724951 -0.540778 0.463059 0.107174 -0.620403 0.561691" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.107174 -0.620403 0.561691 0.162127 -0.660827 0.609498" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.107174 -0.620403 0.561691 0.118756 -0.643921 0.647191" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.107174 -0.620403 0.561691 0.106262 -0.697091 0.631857" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.278049 0.00158002 -0.459194 0.426909" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.00158002 -0.459194 0.426909 -0.0204518 -0.370655 0.473143" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0204518 -0.370655 0.473143 -0.0694073 -0.313741 0.494657" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0204518 -0.370655 0.473143 -0.0417844 -0.33496 0.519453" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.00158002 -0.459194 0.426909 -0.0756054 -0.404502 0.483948" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0756054 -0.404502 0.483948 -0.146629 -0.381617 0.519621" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0756054 -0.404502 0.483948 -0.138542 -0.386537 0.537427" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0756054 -0.404502 0.483948 -0.133502 -0.351067 0.493164" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.00158002 -0.459194 0.426909 0.032468 -0.46516 0.520979" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.032468 -0.46516 0.520979 0.0715949 -0.484001 0.584742" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.032468 -0.46516 0.520979 0.0160429 -0.456409 0.595917" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.032468 -0.46516 0.520979 0.0783354 -0.4516 0.5614" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="0.01 -0.5 0.278049 0.00280124 -0.322956 0.649117" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.120271 0.0388205 0.001" pos="-0.0107331 -0.704007 0.699404" quat="0.0581863 -0.253312 -0.119189 -0.958249" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103612 0.0383564 0.001" pos="-0.221137 -0.591828 0.343785" quat="0.31882 -0.445141 0.409127 0.729944" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0786188 0.0297129 0.001" pos="-0.189475 -0.528522 0.53325" quat="0.300395 -0.0442775 -0.0857508 -0.94892" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0978462 0.0363609 0.001" pos="0.135913 -0.617569 0.660021" quat="0.680581 -0.0615302 -0.185522 -0.70612" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0735332 0.0277115 0.001" pos="-0.240088 -0.508492 0.454599" quat="0.346318 -0.332139 -0.379869 0.790852" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11644 0.0437949 0.001" pos="0.261068 -0.583882 0.609782" quat="0.960751 0.0680606 -0.0286333 0.267405" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0734409 0.0232876 0.001" pos="-0.203129 -0.565547 0.386872" quat="0.439249 -0.178584 0.615948 0.629108" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120804 0.0448154 0.001" pos="0.272138 -0.59735 0.581745" quat="0.765631 -0.60846 -0.078624 0.193401" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.058672 0.0226131 0.001" pos="-0.183726 -0.367381 0.533206" quat="0.200531 -0.223829 -0.510767 -0.805484" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0868606 0.0323984 0.001" pos="0.0977125 -0.397786 0.629999" quat="0.795748 0.0585581 -0.256311 0.545582" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122458 0.05 0.001" pos="-0.133521 -0.260273 0.585382" quat="0.63008 0.258308 -0.261029 0.684208" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0746296 0.0255194 0.001" pos="0.148155 -0.595354 0.661756" quat="0.694092 0.198789 -0.398905 -0.565327" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.115687 0.05 0.001" pos="0.134765 -0.559034 0.609905" quat="0.844301 -0.0552401 -0.187151 -0.499078" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.106221 0.0349506 0.001" pos="-0.234343 -0.491259 0.420497" quat="0.445921 -0.163433 0.164575 0.864499" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0477504 0.0150213 0.001" pos="-0.133338 -0.300876 0.530827" quat="0.629129 0.324807 -0.117501 0.696341" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.122069 0.042605 0.001" pos="0.214219 -0.739088 0.571044" quat="0.933555 -0.143424 0.14238 -0.296027" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0860869 0.0380964 0.001" pos="0.245596 -0.477253 0.615257" quat="0.956515 -0.243901 -0.0357354 0.155929" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0836433 0.0326731 0.001" pos="-0.124814 -0.464706 0.578645" quat="0.478992 -0.424451 -0.0400422 -0.767336" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0468216 0.0201349 0.001" pos="-0.0892476 -0.452995 0.538297" quat="0.761694 0.205039 -0.469895 0.396207" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0974004 0.0339759 0.001" pos="-0.225205 -0.417876 0.47856" quat="0.167102 0.212039 0.148309 -0.951378" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0531751 0.0170248 0.001" pos="0.112772 -0.534831 0.565544" quat="0.890865 0.0913986 0.113923 -0.430147" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0495097 0.0160369 0.001" pos="0.118071 -0.513272 0.554505" quat="0.899583 0.303697 0.0836609 -0.302523" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.117091 0.05 0.001" pos="-0.220922 -0.685246 0.425587" quat="0.505699 0.093078 0.182549 -0.838022" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0749775 0.0258224 0.001" pos="0.187983 -0.720221 0.622309" quat="0.974326 0.0619457 -0.0358111 -0.213471" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.123024 0.05 0.001" pos="-0.176236 -0.500826 0.593375" quat="0.547066 -0.150931 -0.215522 -0.794663" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0451006 0.0175057 0.001" pos="0.0612914 -0.426307 0.613186" quat="0.164472 0.575459 0.140233 0.788752" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0656018 0.0232975 0.001" pos="-0.119197 -0.402432 0.610188" quat="0.7521 -0.116791 -0.613372 -0.210902" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0923998 0.0403329 0.001" pos="0.224574 -0.639809 0.657262" quat="0.979912 -0.187365 -0.0683129 0.00089105" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0645941 0.0196971 0.001" pos="0.223063 -0.579481 0.602115" quat="0.877677 -0.34296 0.217883 -0.254142" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.105877 0.0433868 0.001" pos="-0.251986 -0.648565 0.399764" quat="0.376558 0.322659 0.11576 -0.860636" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0705614 0.0288234 0.001" pos="0.0423921 -0.72712 0.590747" quat="0.346997 0.0690019 0.156396 -0.922156" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.104767 0.0395278 0.001" pos="0.259385 -0.475093 0.595873" quat="0.966786 -0.139256 -0.0445964 0.209629" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0848579 0.0311676 0.001" pos="0.134714 -0.557437 0.690796" quat="0.764212 -0.0184848 -0.341963 0.546534" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0772056 0.0330146 0.001" pos="0.235268 -0.566415 0.581727" quat="0.887504 -0.391494 0.185277 -0.157294" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0622123 0.0255761 0.001" pos="0.0969347 -0.537193 0.681963" quat="0.0913465 -0.335082 0.379778 -0.857406" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119608 0.0430533 0.001" pos="0.0531829 -0.389493 0.67756" quat="0.596524 0.283883 -0.255145 0.706024" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.060004 0.0188336 0.001" pos="-0.140904 -0.331203 0.50911" quat="0.12246 -0.0915735 -0.0487127 -0.987038" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.11046 0.0396354 0.001" pos="-0.0705567 -0.231715 0.404152" quat="0.389685 -0.564231 -0.137686 0.714725" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0844525 0.0279449 0.001" pos="0.251381 -0.62139 0.595461" quat="0.972407 0.108663 0.0858078 0.187759" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0716391 0.0287036 0.001" pos="0.142105 -0.656155 0.688087" quat="0.020993 -0.657326 -0.0112855 -0.753229" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0747338 0.027047 0.001" pos="-0.236966 -0.518711 0.527509" quat="0.438095 0.252686 -0.138714 0.851458" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0474601 0.0150442 0.001" pos="0.0868117 -0.746435 0.600095" quat="0.585875 0.0295786 0.375406 -0.717597" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124202 0.0461892 0.001" pos="0.0648768 -0.40993 0.693746" quat="0.397449 0.106187 -0.159181 0.897452" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0615868 0.0273033 0.001" pos="0.159492 -0.609938 0.627706" quat="0.681895 -0.0921596 0.0639336 -0.722799" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0485906 0.0156791 0.001" pos="0.0883866 -0.429018 0.607395" quat="0.777742 -0.231151 -0.408388 0.418217" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0534805 0.0215941 0.001" pos="0.0792031 -0.447866 0.613428" quat="0.955416 0.163324 -0.217666 0.11457" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108767 0.0433111 0.001" pos="-0.261373 -0.584155 0.374844" quat="-0.068042 0.468725 -0.166811 -0.864778" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.103846 0.0383547 0.001" pos="0.168435 -0.592862 0.691157" quat="0.696855 0.382021 -0.353642 0.493346" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0744375 0.023708 0.001" pos="-0.10086 -0.273341 0.42229" quat="0.311552 -0.467956 0.0469141 0.825683" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101848 0.0413747 0.001" pos="-0.193008 -0.291078 0.497747" quat="0.495498 -0.146351 0.0912259 0.851317" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.115062 0.0450356 0.001" pos="-0.249338 -0.688422 0.440758" quat="0.384368 0.345894 -0.342703 -0.78433" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109932 0.0403291 0.001" pos="-0.256336 -0.653383 0.399663" quat="0.403416 0.290378 0.163697 -0.852138" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0928511 0.0310734 0.001" pos="-0.211218 -0.413677 0.469294" quat="0.203656 0.17487 0.431858 -0.861071" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105839 0.0375002 0.001" pos="0.218127 -0.72647 0.632879" quat="0.945815 0.259973 -0.107067 -0.162434" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0661456 0.0244275 0.001" pos="0.178056 -0.582805 0.60719" quat="0.82327 -0.200414 -0.0465173 -0.529053" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.117187 0.05 0.001" pos="0.118714 -0.603261 0.557496" quat="0.803083 -0.204277 0.239848 -0.505768" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11117 0.0385211 0.001" pos="-0.197072 -0.451015 0.612132" quat="0.477447 -0.268591 -0.337122 -0.765671" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.105237 0.0437085 0.001" pos="-0.232588 -0.45946 0.49438" quat="0.350258 0.0680591 0.0973123 -0.929095" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0835365 0.030221 0.001" pos="-0.00799393 -0.36343 0.590244" quat="0.568511 0.200731 0.206129 0.770722" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0556631 0.0247076 0.001" pos="-0.189482 -0.675439 0.444346" quat="0.620068 0.191163 -0.15244 -0.745476" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.100771 0.0310753 0.001" pos="-0.251851 -0.483194 0.458279" quat="0.482499 0.0180418 0.202376 0.852005" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0648253 0.0205163 0.001" pos="-0.179584 -0.602716 0.53485" quat="0.443072 -0.294535 -0.492413 -0.688814" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0492045 0.016563 0.001" pos="0.163734 -0.598246 0.617111" quat="0.874273 0.136311 -0.278679 0.373368" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0941585 0.0307631 0.001" pos="-0.114832 -0.557467 0.601975" quat="0.566409 -0.446101 0.00331828 -0.692939" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0587527 0.0200139 0.001" pos="-0.16991 -0.43003 0.562714" quat="0.376413 -0.367036 -0.0351309 -0.84992" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0787788 0.0317063 0.001" pos="0.199476 -0.611069 0.592891" quat="0.710569 0.473857 -0.212429 -0.47479" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100615 0.0305938 0.001" pos="0.251086 -0.450765 0.619733" quat="0.926555 0.273594 0.0809087 0.245144" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0677904 0.0251381 0.001" pos="0.0663804 -0.521067 0.594767" quat="0.709414 -0.497248 0.0157595 -0.499227" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0572265 0.0184798 0.001" pos="0.212647 -0.61727 0.634542" quat="0.813876 0.445896 -0.021537 0.371912" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0418501 0.0153962 0.001" pos="0.0969429 -0.535046 0.649941" quat="0.125184 -0.264848 0.381628 -0.876667" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0822115 0.036789 0.001" pos="-0.112474 -0.38107 0.566196" quat="0.350875 -0.0978547 -0.486817 -0.793927" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0490755 0.0172273 0.001" pos="0.131504 -0.585321 0.646124" quat="0.493567 -0.00103783 -0.31404 -0.81103" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0563918 0.0186676 0.001" pos="-0.0880412 -0.374799 0.55053" quat="0.236019 -0.311733 0.0763287 -0.917219" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0473679 0.0176238 0.001" pos="-0.147 -0.451237 0.565189" quat="0.159812 -0.594469 -0.156451 -0.772392" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0807009 0.0257917 0.001" pos="-0.0354263 -0.224359 0.490801" quat="0.798523 0.199746 0.161412 0.544434" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.087739 0.0263878 0.001" pos="-0.253585 -0.581388 0.498403" quat="0.106501 0.21767 -0.0820147 0.966722" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0466009 0.015 0.001" pos="-0.00228179 -0.513373 0.589928" quat="0.553108 -0.0606544 -0.166439 -0.814058" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.10682 0.0328803 0.001" pos="0.161976 -0.454837 0.479612" quat="0.960666 -0.0376656 0.274273 0.0218516" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0405793 0.0173433 0.001" pos="0.179993 -0.55112 0.646745" quat="0.887486 0.180541 -0.214846 -0.365534" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0765208 0.0239598 0.001" pos="-0.246475 -0.630726 0.506979" quat="0.0743327 -0.349475 0.192247 -0.913993" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.104948 0.0375799 0.001" pos="-0.226492 -0.367264 0.432834" quat="0.0362462 -0.390682 -0.07896 0.916416" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0889595 0.0370483 0.001" pos="-0.0832655 -0.321035 0.580514" quat="0.320446 0.472592 -0.322217 0.755081" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0745158 0.0247463 0.001" pos="0.239924 -0.664006 0.565332" quat="0.966714 0.00263761 0.255136 -0.0190639" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0687784 0.0278476 0.001" pos="-0.17763 -0.408256 0.492367" quat="0.146365 -0.0193621 -0.0706643 -0.986513" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0806495 0.0354343 0.001" pos="0.19051 -0.666355 0.517316" quat="0.920372 -0.0886619 0.344047 -0.16336" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.10108 0.0340914 0.001" pos="-0.230604 -0.422639 0.454524" quat="0.241509 0.232957 0.225295 -0.914684" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0493682 0.0192085 0.001" pos="0.123418 -0.452661 0.616845" quat="0.579166 0.148009 0.0400318 0.800661" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.112328 0.0337939 0.001" pos="0.069713 -0.799913 0.567744" quat="0.474256 0.362573 -0.0940245 -0.796732" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0467106 0.0164989 0.001" pos="-0.122124 -0.378922 0.595389" quat="0.782655 -0.0838274 -0.616531 0.0176982" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0783929 0.0302574 0.001" pos="-0.0768961 -0.464952 0.599322" quat="0.0461543 -0.0173193 -0.0203101 -0.998578" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0621393 0.0242403 0.001" pos="-0.188562 -0.342031 0.499118" quat="0.311431 -0.280695 -0.0207167 0.90763" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122476 0.05 0.001" pos="-0.262597 -0.468115 0.5192" quat="0.454669 0.201613 0.0542939 0.865841" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.108757 0.0346976 0.001" pos="-0.215324 -0.477731 0.507522" quat="0.308266 0.390672 0.443866 0.745205" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0775842 0.0284073 0.001" pos="0.186168 -0.42971 0.637952" quat="0.783041 -0.339888 -0.27088 0.444912" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0826226 0.0254589 0.001" pos="0.237902 -0.580265 0.588048" quat="0.82791 0.477682 -0.0413633 -0.290989" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0456077 0.0186032 0.001" pos="0.168555 -0.560706 0.664173" quat="0.764801 -0.150316 -0.107429 -0.617206" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108529 0.0401766 0.001" pos="-0.21816 -0.314439 0.476418" quat="0.311952 -0.283582 -0.0321956 0.906218" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0598468 0.0217361 0.001" pos="0.0374371 -0.692797 0.608111" quat="0.173359 -0.0872617 0.255993 -0.946995" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.112269 0.039238 0.001" pos="-0.146803 -0.347954 0.521479" quat="0.592676 -0.200336 -0.168517 0.761711" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0839034 0.0260934 0.001" pos="-0.199236 -0.415887 0.450591" quat="0.127189 0.314556 -0.0491268 -0.939396" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0809958 0.0304079 0.001" pos="0.212204 -0.579435 0.673644" quat="0.874897 -0.147366 -0.0631342 -0.457003" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0846982 0.0326294 0.001" pos="0.0612235 -0.411054 0.65019" quat="0.368162 0.566813 0.172518 0.716531" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.116777 0.05 0.001" pos="0.121742 -0.619917 0.693531" quat="0.565567 0.243279 -0.611771 -0.496674" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0442991 0.015 0.001" pos="0.0461066 -0.421396 0.591948" quat="0.433139 0.424748 -0.10649 0.787807" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0486996 0.0214768 0.001" pos="-0.143502 -0.316057 0.440896" quat="0.571509 -0.30803 0.355448 0.672422" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0707449 0.0257526 0.001" pos="-0.15959 -0.310149 0.563175" quat="0.558773 0.178738 -0.53807 0.605232" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0979477 0.0401155 0.001" pos="-0.243308 -0.650964 0.41032" quat="0.411221 0.28424 0.121069 -0.857582" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.06051 0.0246435 0.001" pos="-0.208136 -0.460446 0.499076" quat="0.109955 0.0504922 0.0223924 -0.992401" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0632516 0.0274145 0.001" pos="0.132599 -0.50029 0.540421" quat="0.90798 -0.254758 0.184037 -0.277131" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0440326 0.015 0.001" pos="0.0787456 -0.542567 0.582793" quat="0.747971 -0.033226 0.0514362 -0.6609" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0970993 0.03029 0.001" pos="-0.144857 -0.329888 0.571031" quat="0.145489 -0.352248 -0.225953 -0.896493" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.123542 0.0378766 0.001" pos="0.178129 -0.661582 0.738391" quat="0.764477 0.417743 -0.370307 0.322395" material="leaf"/>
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
    <body name="avocado" pos="-0.0140168 -0.334174 0.538079" quat="0.999782 -0.00851928 0.0190699 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0175961 0.0175961 0.0183886" pos="0 0 -0.00493786" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0128125 0.0128125 0.0168328" pos="0 0 0.00649362" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0213264 0.00139646 0.00103553 0.0514754" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00139646 0.00103553 0.0514754 0.00558584 0.00414213 0.0816245" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00558584 0.00414213 0.0816245 0.0125681 0.00931979 0.111773" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0221093 -0.019439 0.569818" xyaxes="-0.99967 -0.0257035 0 0.00257806 -0.100267 0.994957" fovy="69.4"/>
  </worldbody>
</mujoco>
