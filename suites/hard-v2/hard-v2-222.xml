<mujoco model="hard-v2-222">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.290685" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.290685 0.00814073 -0.645948 0.450544" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00814073 -0.645948 0.450544 -0.0467149 -0.785176 0.475872" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0467149 -0.785176 0.475872 -0.0410571 -0.86913 0.529155" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0467149 -0.785176 0.475872 -0.100503 -0.88871 0.461652" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.00814073 -0.645948 0.450544 -0.0805927 -0.761113 0.50173" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0805927 -0.761113 0.50173 -0.159613 -0.814085 0.56943" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0805927 -0.761113 0.50173 -0.132948 -0.839075 0.501508" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.290685 0.101961 -0.56085 0.446165" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.101961 -0.56085 0.446165 0.143915 -0.559569 0.590343" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="0.143915 -0.559569 0.590343 0.146979 -0.562924 0.693555" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="0.143915 -0.559569 0.590343 0.181273 -0.591853 0.676622" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="0.101961 -0.56085 0.446165 0.130791 -0.595908 0.571646" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.130791 -0.595908 0.571646 0.192389 -0.622364 0.650686" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.130791 -0.595908 0.571646 0.12443 -0.567309 0.674147" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.012" fromto="0.01 -0.5 0.290685 0.003253 -0.424467 0.589895" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.003253 -0.424467 0.589895 0.0638822 -0.310838 0.721274" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.003253 -0.424467 0.589895 0.00823195 -0.302271 0.701798" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.003253 -0.424467 0.589895 0.0136113 -0.41575 0.802804" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0136113 -0.41575 0.802804 -0.0145053 -0.441916 0.909847" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0136113 -0.41575 0.802804 0.0211365 -0.381089 0.849316" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0136113 -0.41575 0.802804 -0.0270237 -0.406131 0.87658" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.290685 -0.121727 -0.570849 0.49878" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.121727 -0.570849 0.49878 -0.286681 -0.618042 0.596234" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.286681 -0.618042 0.596234 -0.414515 -0.695375 0.616091" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.286681 -0.618042 0.596234 -0.409568 -0.637471 0.611832" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.121727 -0.570849 0.49878 -0.288009 -0.542416 0.565086" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.288009 -0.542416 0.565086 -0.385882 -0.478962 0.568082" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.288009 -0.542416 0.565086 -0.428465 -0.530439 0.585718" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.288009 -0.542416 0.565086 -0.370601 -0.469073 0.615725" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.121727 -0.570849 0.49878 -0.222588 -0.510295 0.61104" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.222588 -0.510295 0.61104 -0.325617 -0.518934 0.675746" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.222588 -0.510295 0.61104 -0.264394 -0.443288 0.696567" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.222588 -0.510295 0.61104 -0.27696 -0.424609 0.67103" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.00907619 -0.419567 0.709587 0.0353317 -0.383908 0.70685" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113293 0.0368998 0.001" pos="-0.120789 -0.837867 0.684536" quat="0.783702 -0.10246 -0.573289 -0.21599" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0436438 0.0157363 0.001" pos="0.203822 -0.575788 0.683981" quat="0.763036 -0.137831 -0.457037 0.435769" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0604199 0.0235229 0.001" pos="-0.427004 -0.482618 0.504965" quat="0.184566 0.439676 0.292784 -0.828793" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0931104 0.0361145 0.001" pos="0.101045 -0.438713 0.678402" quat="0.917954 -0.196053 -0.221373 -0.264419" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.10065 0.0400234 0.001" pos="-0.238805 -0.334065 0.668452" quat="0.77754 0.0778418 0.214976 0.585796" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0999489 0.0359766 0.001" pos="-0.094452 -0.873202 0.359156" quat="0.56238 0.321808 0.52951 -0.547529" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.10342 0.0419964 0.001" pos="-0.241391 -0.361592 0.618537" quat="0.6891 -0.210674 0.0351869 0.692473" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0419905 0.017258 0.001" pos="-0.344739 -0.426315 0.633087" quat="0.77627 0.245028 -0.0647831 0.577208" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0924862 0.0397997 0.001" pos="-0.343057 -0.38253 0.600853" quat="0.196965 -0.36872 -0.126306 0.899609" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0823526 0.0320697 0.001" pos="-0.427177 -0.737553 0.690097" quat="0.402791 -0.431791 -0.12166 -0.797819" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0813604 0.0299946 0.001" pos="-0.241931 -0.438834 0.745489" quat="0.6902 -0.338224 -0.608497 -0.197382" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0496635 0.016396 0.001" pos="-0.337967 -0.554145 0.625169" quat="0.296423 0.302125 -0.0781241 -0.902635" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10036 0.0399531 0.001" pos="-0.231268 -0.819675 0.460744" quat="-0.0375643 -0.177429 -0.326511 0.927631" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0972866 0.0424266 0.001" pos="0.0395788 -0.549168 0.712332" quat="0.0730578 0.134402 -0.0924416 0.983897" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0799028 0.0274313 0.001" pos="0.161496 -0.653889 0.675789" quat="0.821691 -0.0653727 -0.28204 -0.490921" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0708201 0.027404 0.001" pos="-0.0606082 -0.269291 0.673016" quat="0.316986 -0.0514173 0.0783778 0.943787" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0905713 0.0375905 0.001" pos="-0.181977 -0.387915 0.683968" quat="0.889707 -0.168943 -0.168311 0.389296" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.109609 0.0425436 0.001" pos="0.207451 -0.637787 0.73471" quat="0.906505 0.106644 -0.300613 -0.276599" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0836891 0.0299214 0.001" pos="-0.380372 -0.735421 0.540333" quat="0.523821 0.386442 0.104069 -0.75196" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.112652 0.0460123 0.001" pos="-0.418286 -0.666424 0.49795" quat="0.263741 0.450951 0.169611 -0.835653" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.109488 0.0450752 0.001" pos="-0.0311083 -0.958583 0.403767" quat="0.767363 0.379682 0.065099 -0.512598" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0803481 0.0275225 0.001" pos="0.0391083 -0.514818 0.878752" quat="0.742273 0.406302 -0.339169 -0.410992" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.101224 0.041064 0.001" pos="-0.379628 -0.370486 0.554838" quat="0.62386 -0.268263 0.107632 0.726119" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.101659 0.0357775 0.001" pos="0.00799561 -0.231314 0.614817" quat="0.698927 -0.124443 0.255867 0.656162" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0576593 0.0203217 0.001" pos="-0.0820204 -0.453567 0.87444" quat="0.340066 -0.0768022 0.247467 -0.904" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0938801 0.0419552 0.001" pos="0.184133 -0.53446 0.701436" quat="0.729377 0.0933498 -0.386594 0.556632" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0978284 0.0351457 0.001" pos="-0.333109 -0.410061 0.580479" quat="0.286559 -0.27732 0.174208 0.900349" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113638 0.0345328 0.001" pos="-0.0890246 -0.221834 0.676921" quat="0.338451 0.086183 0.489205 0.799188" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0536006 0.0162337 0.001" pos="0.215869 -0.561923 0.651841" quat="0.874973 0.0710321 -0.117838 0.46421" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0712473 0.022458 0.001" pos="-0.268799 -0.450486 0.740944" quat="0.304817 -0.608348 -0.305543 -0.666065" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0580167 0.0238725 0.001" pos="-0.18244 -0.755367 0.522222" quat="0.221638 -0.0192192 0.239363 0.945099" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.120568 0.05 0.001" pos="-0.438784 -0.634924 0.700209" quat="-0.038636 0.384956 0.258164 0.88525" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0834423 0.0372927 0.001" pos="-0.189215 -0.400905 0.739298" quat="0.92942 -0.0784418 -0.278922 0.228534" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0926659 0.0415081 0.001" pos="0.139361 -0.249615 0.674944" quat="0.905988 -0.172371 0.171564 0.346468" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.114779 0.0452542 0.001" pos="-0.00806943 -0.443039 0.958358" quat="0.393003 -0.484138 -0.143759 -0.768435" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.101417 0.035594 0.001" pos="-0.328946 -0.456003 0.765903" quat="0.0311572 -0.509662 0.163481 -0.844126" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.046512 0.0193909 0.001" pos="-0.300649 -0.393616 0.626148" quat="0.495478 -0.174871 0.401765 0.750004" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.105384 0.0337098 0.001" pos="-0.217191 -0.331085 0.640577" quat="0.844334 0.0176244 0.114942 0.523047" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0481129 0.015 0.001" pos="-0.446089 -0.627313 0.662292" quat="0.106056 0.446568 -0.0306626 0.887913" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0582172 0.0197732 0.001" pos="0.168552 -0.685737 0.674973" quat="0.591301 -0.0657875 -0.231204 -0.769792" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105699 0.0417696 0.001" pos="-0.480576 -0.626187 0.551867" quat="0.253056 -0.390831 0.856873 -0.22132" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0552827 0.0209367 0.001" pos="-0.196002 -0.767433 0.602098" quat="0.223135 0.396082 0.309006 0.835371" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0626655 0.0274525 0.001" pos="-0.36946 -0.403767 0.576724" quat="0.689607 -0.101163 0.246133 0.673518" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.115329 0.0470384 0.001" pos="0.00297094 -0.865157 0.651757" quat="0.782108 0.239204 -0.544504 0.18602" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.108153 0.0386832 0.001" pos="-0.365586 -0.499262 0.717107" quat="0.194746 -0.135689 -0.0997309 -0.96629" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0439126 0.0159031 0.001" pos="-0.421737 -0.656042 0.561525" quat="0.398219 0.345742 0.370526 -0.764588" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.124759 0.05 0.001" pos="0.105422 -0.465476 0.977632" quat="0.901366 -0.341455 -0.204302 -0.170906" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.101093 0.0333308 0.001" pos="0.167549 -0.27196 0.686354" quat="0.960978 0.151655 0.179531 0.145912" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.111008 0.0495517 0.001" pos="-0.156809 -0.884462 0.386405" quat="0.530592 0.351841 0.441559 -0.632223" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0909527 0.0321819 0.001" pos="0.0448963 -0.345602 0.912055" quat="0.73892 0.473651 -0.0951503 0.469679" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0976496 0.0357963 0.001" pos="-0.256668 -0.77097 0.540236" quat="0.209572 -0.0120976 0.465869 0.859592" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0955238 0.0354841 0.001" pos="-0.0832897 -0.270041 0.661511" quat="0.29859 -0.0488512 0.0346591 0.9525" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.105888 0.0356039 0.001" pos="0.0101151 -0.340795 0.965394" quat="0.758061 -0.121955 -0.439808 0.465874" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.089685 0.0402223 0.001" pos="-0.177838 -0.850157 0.474231" quat="0.471898 0.0648719 0.529222 -0.70216" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0711859 0.0298774 0.001" pos="0.0413941 -0.233691 0.661486" quat="0.830372 0.053564 0.311256 0.459056" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.11487 0.0366568 0.001" pos="0.108987 -0.405566 0.778047" quat="0.798479 -0.324452 -0.293434 -0.413593" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.124953 0.05 0.001" pos="0.249506 -0.473892 0.718998" quat="0.872824 0.32459 -0.00302329 0.364431" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.108656 0.0365609 0.001" pos="0.0402104 -0.61703 0.71341" quat="0.240631 -0.108568 -0.097546 -0.95958" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.110551 0.0438382 0.001" pos="-0.489115 -0.576023 0.488883" quat="0.186166 0.44338 -0.0363742 -0.876032" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0625879 0.01943 0.001" pos="-0.342598 -0.419565 0.662666" quat="0.801114 0.0434639 -0.380812 0.459683" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0948596 0.0414343 0.001" pos="-0.397228 -0.539297 0.672717" quat="0.275857 -0.355782 -0.213543 -0.867018" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0820876 0.0262004 0.001" pos="-0.406412 -0.59466 0.674163" quat="0.372844 0.245329 -0.466363 0.763746" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.120846 0.0376399 0.001" pos="-0.431298 -0.753573 0.502617" quat="0.578495 0.174927 0.519808 -0.603775" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.086754 0.034219 0.001" pos="-0.388454 -0.709704 0.55684" quat="0.511069 0.228267 0.0885909 -0.823926" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0687834 0.0293252 0.001" pos="-0.413852 -0.493643 0.553778" quat="-0.0529835 0.276195 -0.187999 -0.941045" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0571492 0.0209631 0.001" pos="-0.401882 -0.476971 0.605155" quat="0.514543 0.124139 -0.17694 0.829775" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0605798 0.0272283 0.001" pos="-0.440284 -0.670601 0.552088" quat="0.279586 0.455092 0.0333692 -0.844754" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0547138 0.018199 0.001" pos="-0.291792 -0.423932 0.632932" quat="0.389409 -0.19322 0.12808 0.891416" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0568282 0.0251555 0.001" pos="-0.405924 -0.434222 0.563792" quat="0.359649 -0.353226 0.174423 0.845849" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0520256 0.0217801 0.001" pos="0.0591786 -0.571357 0.688923" quat="0.0385249 -0.108408 -0.073472 -0.990639" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0439337 0.0165384 0.001" pos="-0.42028 -0.689869 0.600529" quat="0.535571 -0.181572 0.402018 -0.720123" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0486558 0.0182075 0.001" pos="0.133133 -0.608625 0.714744" quat="-0.0691952 -0.342175 0.539888 -0.76593" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0952947 0.0400357 0.001" pos="-0.430462 -0.52921 0.671358" quat="0.161426 0.460931 -0.235489 0.840255" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0585006 0.020417 0.001" pos="0.0414056 -0.484694 0.832172" quat="0.815117 0.233526 -0.240868 -0.472264" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0835117 0.0375092 0.001" pos="0.0236723 -0.494597 0.868214" quat="0.761601 0.0151279 -0.376769 -0.527048" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0736729 0.0242739 0.001" pos="0.0298894 -0.916008 0.504016" quat="0.948638 0.0114674 0.146034 -0.280407" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.085029 0.0331851 0.001" pos="-0.464527 -0.641357 0.695303" quat="0.118749 -0.459434 -0.180374 -0.861559" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0754088 0.0332425 0.001" pos="-0.0401348 -0.3503 0.693829" quat="0.23154 0.275671 -0.169457 0.917431" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116424 0.05 0.001" pos="-0.113778 -0.879322 0.388068" quat="0.62031 0.349017 0.355254 -0.605968" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100919 0.0395499 0.001" pos="-0.486594 -0.528321 0.53879" quat="0.241881 0.0841865 0.192669 -0.947251" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.101509 0.0381373 0.001" pos="-0.400545 -0.52367 0.473115" quat="0.232254 -0.443183 0.290756 0.815542" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119784 0.0366569 0.001" pos="0.0521778 -0.358168 0.84693" quat="0.661079 -0.139838 -0.621147 -0.396983" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0644346 0.0196269 0.001" pos="0.178416 -0.56327 0.693221" quat="0.69807 0.053132 -0.487332 0.521903" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0738696 0.0226762 0.001" pos="0.253509 -0.546843 0.667531" quat="0.953813 0.195767 -0.000499578 0.227851" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0682116 0.0236803 0.001" pos="0.0311893 -0.881792 0.568452" quat="0.926232 -0.276058 -0.211652 -0.145225" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106802 0.0397812 0.001" pos="-0.485931 -0.556698 0.660639" quat="0.402414 0.1474 -0.174043 0.886592" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0543171 0.0181343 0.001" pos="-0.0320865 -0.411543 0.871288" quat="0.0397797 -0.380062 0.119224 -0.916382" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.10614 0.0400654 0.001" pos="-0.147548 -0.895889 0.503887" quat="0.263467 0.0283563 -0.0564804 -0.962596" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0787985 0.0297765 0.001" pos="-0.12222 -0.879542 0.516193" quat="0.698847 -0.0486329 0.198082 -0.685573" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0747949 0.0288079 0.001" pos="-0.37853 -0.637291 0.676715" quat="0.113927 -0.469015 -0.0659918 -0.873322" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0611277 0.0209814 0.001" pos="-0.173388 -0.854758 0.51053" quat="0.447132 0.282161 0.0830472 -0.844726" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0592766 0.0189324 0.001" pos="0.0709768 -0.244307 0.689021" quat="0.690081 -0.267481 0.0548258 0.670251" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0509696 0.017258 0.001" pos="-0.148986 -0.816292 0.634206" quat="0.758715 -0.0424834 -0.647166 -0.0610199" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0478728 0.0159033 0.001" pos="0.0294013 -0.280832 0.645174" quat="0.814965 0.116688 0.355755 0.442329" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0942553 0.0331096 0.001" pos="0.0424502 -0.24408 0.620847" quat="0.746437 -0.324224 0.0746034 0.57632" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.073548 0.0300305 0.001" pos="-0.343541 -0.386615 0.61774" quat="0.794647 -0.0658042 -0.0770026 0.598562" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0958745 0.0367631 0.001" pos="-0.182634 -0.85263 0.429501" quat="-0.085677 0.153699 -0.608364 -0.773905" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101385 0.0404426 0.001" pos="-0.413075 -0.63173 0.557546" quat="0.463111 -0.032275 0.210096 -0.860434" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0886957 0.0324509 0.001" pos="-0.384295 -0.780864 0.622718" quat="0.704491 -0.0955397 0.0190456 -0.702994" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0865466 0.0300245 0.001" pos="-0.0067636 -0.543094 0.913703" quat="0.727753 0.0921633 -0.111006 -0.670491" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0622541 0.0236351 0.001" pos="-0.130047 -0.844638 0.48994" quat="0.390739 0.453032 -0.283438 -0.749498" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.116135 0.05 0.001" pos="-0.40486 -0.47138 0.665593" quat="0.357395 0.299903 -0.393621 0.792079" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0552069 0.017158 0.001" pos="-0.00981062 -0.47434 0.868029" quat="0.675537 -0.115473 -0.201156 -0.699895" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0477669 0.0150475 0.001" pos="-0.233324 -0.466334 0.73945" quat="0.807746 0.205247 -0.552352 0.0180786" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.109259 0.0476196 0.001" pos="-0.384 -0.380829 0.534886" quat="0.581884 -0.266743 0.178129 0.747348" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0447915 0.015 0.001" pos="-0.416166 -0.587635 0.595203" quat="0.432786 -0.0320808 0.180648 0.882629" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.120218 0.0441361 0.001" pos="-0.20357 -0.874278 0.498276" quat="0.140274 -0.0911271 -0.162375 -0.972447" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.124492 0.05 0.001" pos="0.126735 -0.709739 0.735938" quat="0.357632 -0.376884 0.0266132 -0.854019" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.124138 0.0431161 0.001" pos="0.244289 -0.609758 0.727668" quat="0.906587 -0.328368 -0.150868 -0.217974" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0849172 0.0302039 0.001" pos="-0.0545711 -0.361268 0.737485" quat="0.224419 -0.38056 -0.327235 -0.835301" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.04603 0.01608 0.001" pos="-0.463768 -0.666312 0.599314" quat="0.156804 -0.221553 -0.389554 0.880099" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.100145 0.0342072 0.001" pos="-0.415516 -0.541083 0.476399" quat="-0.100522 0.483139 -0.21578 -0.842562" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0575416 0.0200561 0.001" pos="0.189645 -0.585474 0.694674" quat="0.930277 0.283899 -0.227255 -0.0483828" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.124663 0.0399403 0.001" pos="-0.121319 -0.509056 0.881118" quat="0.38992 -0.101886 0.192146 -0.894797" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0612472 0.0262856 0.001" pos="0.212041 -0.527989 0.680979" quat="0.938366 -0.228035 -0.170676 0.195803" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0501065 0.0217673 0.001" pos="-0.300883 -0.436862 0.729985" quat="0.350889 -0.436949 -0.382568 -0.734571" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0537177 0.0188177 0.001" pos="0.154178 -0.496137 0.675386" quat="0.732756 0.153041 -0.0480697 0.661314" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0564538 0.0247715 0.001" pos="-0.42324 -0.701878 0.614446" quat="0.558801 0.0703217 -0.154683 -0.811708" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.107542 0.0356449 0.001" pos="-0.0392592 -0.989075 0.427922" quat="0.83558 0.225612 0.0299506 -0.500008" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0602714 0.0199984 0.001" pos="0.0132342 -0.511063 0.920572" quat="0.796831 0.22209 -0.232048 -0.511753" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0824438 0.0330017 0.001" pos="-0.447289 -0.507373 0.500298" quat="0.0118021 -0.50653 -0.239052 0.828337" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0614219 0.0229018 0.001" pos="-0.0435329 -0.477207 0.88591" quat="0.587767 -0.0438136 -0.182959 -0.786853" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0900949 0.0389451 0.001" pos="0.0010115 -0.227958 0.633343" quat="0.602844 -0.324361 0.0373632 0.727993" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0452583 0.0152775 0.001" pos="-0.433751 -0.674729 0.571111" quat="0.322206 0.442187 -0.0929748 -0.831871" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0610565 0.0248467 0.001" pos="-0.134218 -0.899834 0.39439" quat="0.376603 0.369497 0.501177 -0.685904" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0903499 0.0335867 0.001" pos="-0.194905 -0.385781 0.642011" quat="0.844551 -0.0896371 -0.0122502 0.527778" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0702069 0.0261064 0.001" pos="-0.468773 -0.498618 0.517847" quat="0.421999 -0.289715 0.434505 0.741072" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.112274 0.0484251 0.001" pos="-0.188434 -0.830525 0.438147" quat="0.0244924 0.1319 -0.0764598 -0.988006" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0691197 0.0281279 0.001" pos="0.146915 -0.486252 0.673606" quat="0.721085 -0.337179 -0.252714 0.549984" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0937253 0.0420986 0.001" pos="-0.47411 -0.607543 0.69405" quat="0.140354 0.428359 0.0289737 0.892172" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0879213 0.0314261 0.001" pos="0.0259643 -0.326215 0.896785" quat="0.820954 0.114181 -0.202774 0.521421" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.090087 0.0363276 0.001" pos="0.114236 -0.350816 0.823342" quat="0.886902 -0.410801 -0.0428387 0.206909" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0463705 0.0162932 0.001" pos="-0.378573 -0.480455 0.511737" quat="0.0951035 -0.570001 -0.100125 0.809956" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.122204 0.0481176 0.001" pos="-0.236529 -0.524563 0.788239" quat="0.678091 -0.286536 -0.464615 -0.492161" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0913184 0.0329786 0.001" pos="-0.389018 -0.456528 0.624177" quat="0.362836 -0.137234 0.243275 0.889007" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0559412 0.0187386 0.001" pos="-0.234164 -0.392665 0.712233" quat="0.875417 0.0887614 -0.331769 0.34014" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0731325 0.0241182 0.001" pos="-0.100136 -0.883548 0.44165" quat="0.733944 0.291686 0.238457 -0.56514" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0765518 0.0266427 0.001" pos="-0.268536 -0.579806 0.70005" quat="0.328672 -0.604578 0.221092 -0.69107" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0950612 0.0372695 0.001" pos="-0.334156 -0.397768 0.587681" quat="0.118714 -0.40146 -0.305608 0.855184" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0756396 0.0336565 0.001" pos="-0.0844296 -0.906579 0.381594" quat="0.730693 0.0286788 0.612099 -0.300998" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.088856 0.0347311 0.001" pos="-0.00203177 -0.249512 0.677669" quat="0.49918 -0.0867174 -0.0503436 0.860677" material="leaf"/>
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
    <body name="avocado" pos="0.0172161 -0.378294 0.584811" quat="0.999992 -0.000721526 0.00385963 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222227 0.0222227 0.0298357" pos="0 0 -0.00864794" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158094 0.0158094 0.027111" pos="0 0 0.0113726" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0364836 0.00190812 -0.000643384 0.0650448" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00190812 -0.000643384 0.0650448 0.00763247 -0.00257354 0.093606" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00763247 -0.00257354 0.093606 0.0171731 -0.00579046 0.122167" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0121853 -0.0977437 0.625884" xyaxes="-0.996536 -0.0831662 0 0.0164994 -0.197704 0.980123" fovy="69.4"/>
  </worldbody>
</mujoco>
