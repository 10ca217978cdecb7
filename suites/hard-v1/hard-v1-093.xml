<mujoco model="hard-v1-093">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279057" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279057 0.0363839 -0.61704 0.450725" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0363839 -0.61704 0.450725 0.0444742 -0.670121 0.594475" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0444742 -0.670121 0.594475 0.0940446 -0.676613 0.681398" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0444742 -0.670121 0.594475 0.0114371 -0.697244 0.686073" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0363839 -0.61704 0.450725 0.0332999 -0.725076 0.554053" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0332999 -0.725076 0.554053 0.0202606 -0.815933 0.586692" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0332999 -0.725076 0.554053 0.0203267 -0.756493 0.638973" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0332999 -0.725076 0.554053 0.00825655 -0.766901 0.636003" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.279057 0.111275 -0.487957 0.44836" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.111275 -0.487957 0.44836 0.138446 -0.419814 0.543963" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.138446 -0.419814 0.543963 0.148403 -0.344956 0.591129" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.138446 -0.419814 0.543963 0.126206 -0.358734 0.606074" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.138446 -0.419814 0.543963 0.178489 -0.395221 0.606201" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.111275 -0.487957 0.44836 0.127778 -0.495666 0.5919" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.127778 -0.495666 0.5919 0.104739 -0.501881 0.682561" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.127778 -0.495666 0.5919 0.118963 -0.474938 0.696353" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.127778 -0.495666 0.5919 0.17635 -0.485628 0.669845" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.279057 -0.0441329 -0.396234 0.516476" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0441329 -0.396234 0.516476 -0.00710698 -0.327727 0.700661" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.00710698 -0.327727 0.700661 -0.0121939 -0.319575 0.714355" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.00710698 -0.327727 0.700661 -0.00712172 -0.317988 0.710937" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.00710698 -0.327727 0.700661 0.00237408 -0.320198 0.716342" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0441329 -0.396234 0.516476 -0.166243 -0.367374 0.663135" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.166243 -0.367374 0.663135 -0.217219 -0.343154 0.698278" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.166243 -0.367374 0.663135 -0.171422 -0.34566 0.728304" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0441329 -0.396234 0.516476 -0.15424 -0.371605 0.68395" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.15424 -0.371605 0.68395 -0.160443 -0.356814 0.752961" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.15424 -0.371605 0.68395 -0.234595 -0.38381 0.761565" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.15424 -0.371605 0.68395 -0.166997 -0.346454 0.731776" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.279057 -0.049978 -0.586579 0.456233" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.049978 -0.586579 0.456233 -0.178259 -0.651403 0.51108" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.178259 -0.651403 0.51108 -0.278522 -0.716996 0.510914" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.178259 -0.651403 0.51108 -0.270399 -0.648688 0.555016" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.049978 -0.586579 0.456233 -0.139095 -0.644974 0.523614" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.139095 -0.644974 0.523614 -0.185134 -0.654009 0.587485" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.139095 -0.644974 0.523614 -0.165825 -0.681337 0.612251" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.139095 -0.644974 0.523614 -0.164891 -0.707678 0.581528" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.049978 -0.586579 0.456233 -0.0613034 -0.597025 0.585971" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0613034 -0.597025 0.585971 -0.0449715 -0.613743 0.683956" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0613034 -0.597025 0.585971 -0.100539 -0.578543 0.672709" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0613034 -0.597025 0.585971 -0.0407788 -0.581152 0.682273" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0198079 -0.351227 0.637481 0.0389038 -0.360398 0.629089" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.055025 0.0172714 0.001" pos="0.0772157 -0.843486 0.606055" quat="0.9259 -0.201865 -0.107082 -0.30082" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0798575 0.0251652 0.001" pos="-0.017895 -0.666576 0.714649" quat="0.674988 -0.409826 0.0947594 -0.60618" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0648001 0.0279046 0.001" pos="-0.198766 -0.407422 0.770799" quat="0.500727 -0.279187 -0.0769213 -0.815727" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0484362 0.0206095 0.001" pos="0.0104467 -0.545456 0.676924" quat="0.804242 -0.512883 -0.149276 0.260505" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0567448 0.0243576 0.001" pos="-0.197527 -0.292277 0.740237" quat="0.730912 0.255665 -0.229287 0.589771" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0594078 0.0255119 0.001" pos="-0.28206 -0.709275 0.58668" quat="0.446887 -0.381438 0.124747 -0.799522" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0601775 0.0208694 0.001" pos="0.030969 -0.487415 0.683125" quat="0.0846957 0.0467452 0.446629 0.889474" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102195 0.045572 0.001" pos="0.0569171 -0.893867 0.507212" quat="0.396136 0.70673 -0.153353 -0.565767" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.114019 0.0449599 0.001" pos="-0.288668 -0.540622 0.507691" quat="0.502743 -0.0423997 0.12713 0.853985" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.116613 0.0414962 0.001" pos="0.137847 -0.794862 0.662549" quat="0.77583 0.325719 -0.210641 -0.49762" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0784695 0.0293907 0.001" pos="0.091214 -0.766438 0.686822" quat="0.69519 -0.219332 0.0561285 -0.682242" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0651184 0.0198473 0.001" pos="0.0879798 -0.387375 0.668994" quat="0.25287 -0.441608 -0.111956 -0.853525" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.104034 0.0331723 0.001" pos="0.15621 -0.279596 0.529066" quat="0.660981 -0.409569 -0.0624992 0.62566" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0685055 0.0207224 0.001" pos="-0.292146 -0.790763 0.547603" quat="0.581697 -0.28293 -0.0067396 -0.762584" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118737 0.0361936 0.001" pos="-0.112295 -0.729222 0.655263" quat="0.152641 -0.0174922 0.594399 -0.789357" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.100589 0.0307815 0.001" pos="0.0657745 -0.602737 0.669498" quat="0.98322 -0.174195 -0.0500083 0.0208052" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0959434 0.0364577 0.001" pos="0.112921 -0.737311 0.647094" quat="0.933904 -0.14153 -0.324706 -0.0485726" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110167 0.0410868 0.001" pos="0.108045 -0.826374 0.648749" quat="0.761569 -0.495426 -0.156425 -0.387423" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0954482 0.0290546 0.001" pos="0.0826696 -0.397231 0.699996" quat="0.157633 -0.527314 0.082125 -0.830871" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.100896 0.0399243 0.001" pos="0.208362 -0.286132 0.517966" quat="0.870826 0.0975414 0.349673 0.331476" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0544477 0.0198419 0.001" pos="-0.272025 -0.765936 0.467386" quat="0.690037 0.118312 0.347332 -0.623869" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0472204 0.017448 0.001" pos="0.124511 -0.439402 0.641121" quat="0.570401 0.19197 -0.113625 0.790493" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0603353 0.0193786 0.001" pos="-0.0140232 -0.634816 0.719687" quat="0.570342 -0.0756989 -0.479148 0.662871" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0892583 0.0399877 0.001" pos="0.213271 -0.49882 0.728116" quat="0.844173 -0.486034 -0.117011 -0.193522" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0479691 0.015676 0.001" pos="-0.0976635 -0.528544 0.622041" quat="0.592239 0.0453059 0.105632 0.797523" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0803539 0.0337292 0.001" pos="0.0349952 -0.566896 0.683645" quat="0.325741 -0.167872 0.412384 -0.834057" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0951605 0.0359291 0.001" pos="-0.154225 -0.778285 0.503719" quat="0.581834 0.403973 -0.0614079 -0.70321" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.120264 0.046358 0.001" pos="-0.301479 -0.660974 0.525377" quat="0.00331013 0.187615 -0.156438 -0.969699" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0682254 0.0264616 0.001" pos="-0.266499 -0.432271 0.705846" quat="0.377721 0.137656 0.184207 -0.896909" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0776207 0.0263688 0.001" pos="-0.258241 -0.473194 0.767032" quat="0.599262 -0.115048 0.101596 -0.785702" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0495276 0.0188975 0.001" pos="0.00978697 -0.348645 0.767052" quat="0.750458 -0.322681 -0.361744 -0.449256" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0976692 0.0301307 0.001" pos="-0.137024 -0.807472 0.537268" quat="0.764047 -0.199748 0.382465 -0.479639" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.100695 0.0423387 0.001" pos="0.0872715 -0.61359 0.685717" quat="0.631433 0.10612 -0.235109 -0.73127" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0459133 0.0162286 0.001" pos="0.17877 -0.543734 0.671059" quat="0.773537 -0.136959 -0.106725 -0.609502" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100946 0.0430141 0.001" pos="-0.267705 -0.705114 0.530974" quat="0.283352 0.0981838 0.279644 -0.91207" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0484916 0.0155198 0.001" pos="-0.0552333 -0.767028 0.63645" quat="0.000207888 -0.00365079 0.219273 -0.975657" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100026 0.0419207 0.001" pos="-0.181916 -0.372895 0.853616" quat="0.719678 0.365069 -0.505244 0.305806" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106861 0.0418792 0.001" pos="-0.0629525 -0.74052 0.620161" quat="0.902688 0.263555 -0.304368 -0.151836" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.117623 0.0386882 0.001" pos="0.26509 -0.582298 0.663995" quat="0.884632 -0.248659 0.113268 -0.377842" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11392 0.0429191 0.001" pos="0.109974 -0.687631 0.768647" quat="0.939234 -0.000397764 -0.34099 0.0395518" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0487861 0.0184732 0.001" pos="-0.203467 -0.345494 0.792415" quat="0.642536 0.391898 -0.27973 0.596083" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0442369 0.0159005 0.001" pos="-0.0438387 -0.676189 0.689276" quat="0.175876 0.0500158 0.123624 0.975337" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.056991 0.0212733 0.001" pos="0.0194641 -0.819269 0.607226" quat="0.658203 0.190303 -0.117129 -0.718912" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110126 0.0414529 0.001" pos="0.148163 -0.615439 0.649945" quat="0.779351 -0.0280105 -0.140798 -0.609921" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.121143 0.0366218 0.001" pos="0.0430103 -0.284285 0.549302" quat="0.290816 -0.202479 -0.295358 0.887238" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0780113 0.0234896 0.001" pos="-0.226835 -0.303836 0.792991" quat="0.555306 0.354179 -0.0120512 0.752361" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.105173 0.0443893 0.001" pos="0.212755 -0.404459 0.711595" quat="0.934048 0.121507 -0.0633819 0.329808" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123355 0.0430306 0.001" pos="-0.282787 -0.565081 0.559034" quat="0.341755 0.00870046 0.201547 0.917881" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.108591 0.0378484 0.001" pos="-0.236732 -0.499263 0.74476" quat="0.57861 0.213702 -0.331323 -0.71398" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0887026 0.0383767 0.001" pos="-0.254894 -0.296419 0.710649" quat="0.251036 -0.107135 -0.0301424 0.961558" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0402678 0.015 0.001" pos="-0.0942117 -0.637217 0.669121" quat="0.224521 -0.228284 0.245605 -0.914961" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0994003 0.0357111 0.001" pos="-0.20132 -0.567454 0.627492" quat="0.0490334 -0.111382 -0.195883 0.973047" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0906409 0.0374202 0.001" pos="-0.266136 -0.322782 0.713581" quat="0.133387 -0.0493102 -0.016755 0.989695" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0792902 0.0308898 0.001" pos="0.164423 -0.302265 0.613408" quat="0.636631 0.141809 0.107124 0.750411" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0986667 0.0370067 0.001" pos="0.0608127 -0.673942 0.700962" quat="0.804503 -0.155316 -0.459879 0.342289" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0469429 0.021073 0.001" pos="0.0629155 -0.855548 0.565523" quat="0.762316 0.513013 -0.0400092 -0.392545" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0508841 0.0196502 0.001" pos="-0.114355 -0.315072 0.740489" quat="0.878725 0.401157 0.0127163 0.25837" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0733397 0.0225253 0.001" pos="-0.0637098 -0.737411 0.658407" quat="0.0340486 0.152305 0.521594 0.838799" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0692056 0.0226854 0.001" pos="-0.224532 -0.295986 0.633154" quat="0.475353 -0.237994 0.143224 0.834796" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.11901 0.0456971 0.001" pos="-0.104329 -0.706416 0.701067" quat="0.83837 0.151969 -0.514081 0.0988023" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0522929 0.0193141 0.001" pos="-0.307657 -0.59854 0.530008" quat="0.457216 -0.118816 0.182309 0.862322" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0552963 0.0233903 0.001" pos="-0.0307442 -0.849198 0.551571" quat="0.29068 0.22961 0.13328 -0.91925" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0743952 0.0226421 0.001" pos="-0.061066 -0.793379 0.636495" quat="0.18868 0.0957048 -0.382696 -0.899324" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111905 0.0363659 0.001" pos="-0.358231 -0.681033 0.469319" quat="0.207385 0.333068 0.179137 -0.902201" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0463291 0.0156811 0.001" pos="0.00489454 -0.607695 0.626009" quat="0.94514 -0.294066 -0.00361251 -0.142203" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0909166 0.0314433 0.001" pos="-0.250173 -0.731703 0.559955" quat="0.407147 0.130707 -0.00546661 -0.903945" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0994537 0.0299987 0.001" pos="-0.274485 -0.824279 0.471244" quat="0.69033 0.202677 0.0476127 -0.692892" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0492436 0.0220742 0.001" pos="0.0585024 -0.48312 0.674187" quat="0.0329303 -0.0808281 -0.240834 -0.966634" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0508956 0.0209313 0.001" pos="-0.141336 -0.721029 0.543228" quat="0.686897 -0.266462 0.306075 -0.6029" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104426 0.0338791 0.001" pos="-0.258447 -0.72549 0.533964" quat="0.33657 0.149906 0.0155495 -0.92952" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.124835 0.0488358 0.001" pos="-0.0960106 -0.690056 0.653143" quat="0.22308 0.135648 -0.109115 0.959129" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101284 0.0407268 0.001" pos="0.0659809 -0.396618 0.667147" quat="0.517321 -0.147555 -0.415424 0.733505" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0809145 0.0244941 0.001" pos="-0.0423228 -0.622083 0.665988" quat="0.328545 0.177865 0.138637 0.917171" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0732864 0.0286779 0.001" pos="-0.177595 -0.411573 0.786165" quat="0.604231 -0.249276 -0.302699 -0.693642" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0519013 0.0188185 0.001" pos="-0.00176601 -0.63565 0.697272" quat="0.515598 0.287089 0.00184174 0.807301" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0990848 0.0367548 0.001" pos="-0.0590202 -0.478585 0.62683" quat="0.653649 -0.233917 -0.305887 0.651505" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0623867 0.0218139 0.001" pos="-0.00816643 -0.681812 0.684837" quat="0.854278 -0.0894873 0.0467554 -0.509916" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0957814 0.0398916 0.001" pos="-0.287321 -0.47898 0.740706" quat="0.486409 0.159483 -0.0866739 -0.854669" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.113764 0.0498573 0.001" pos="0.220095 -0.364529 0.668676" quat="0.806382 -0.140041 -0.0928451 0.567025" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0530889 0.0189858 0.001" pos="0.0422016 -0.73603 0.684636" quat="0.533341 0.676249 -0.0791944 0.501959" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.093756 0.0404522 0.001" pos="-0.122871 -0.645096 0.672396" quat="0.833171 -0.259668 -0.476788 -0.105218" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.106698 0.0410131 0.001" pos="0.122192 -0.402422 0.740229" quat="0.373564 0.371399 0.0682542 0.847263" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0941559 0.0342422 0.001" pos="-0.00777327 -0.858112 0.58496" quat="0.626916 -0.0373197 0.248991 -0.737283" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0457096 0.0152446 0.001" pos="0.00359317 -0.618276 0.665743" quat="0.952849 0.0684419 -0.109088 -0.274763" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0677813 0.023381 0.001" pos="0.0826961 -0.549679 0.678649" quat="0.503794 -0.0447378 -0.307371 -0.806048" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0655922 0.0229374 0.001" pos="0.25012 -0.41924 0.584958" quat="0.939237 -0.305672 0.120883 -0.0989186" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0920748 0.0360387 0.001" pos="-0.183267 -0.435117 0.782558" quat="0.664457 0.0276626 -0.451871 -0.594596" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.120529 0.0445518 0.001" pos="0.013567 -0.84256 0.461229" quat="0.664273 0.0561828 0.536647 -0.517296" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.100664 0.0415291 0.001" pos="-0.21502 -0.47231 0.833417" quat="0.763734 -0.0364859 -0.381888 -0.519173" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0732071 0.0238846 0.001" pos="0.243305 -0.542698 0.663465" quat="0.770507 0.534649 -0.164967 -0.305378" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0735465 0.0292618 0.001" pos="-0.124777 -0.630728 0.718353" quat="0.0786076 -0.207801 0.094459 -0.970421" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.10889 0.0401679 0.001" pos="0.276966 -0.444196 0.560523" quat="0.825411 0.538251 -0.0250283 -0.168392" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.124289 0.0389418 0.001" pos="-0.1967 -0.485141 0.640249" quat="0.37291 -0.082747 0.0549469 0.922536" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.092784 0.035862 0.001" pos="0.0636773 -0.853583 0.619432" quat="0.811561 -0.272639 0.162255 -0.490621" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114269 0.0480032 0.001" pos="-0.0157301 -0.493549 0.647442" quat="0.0184219 -0.0146884 -0.478034 0.878025" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0844661 0.0307449 0.001" pos="-0.158075 -0.447558 0.786302" quat="0.550172 -0.450861 0.139749 -0.688844" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.073997 0.0274303 0.001" pos="-0.171217 -0.631522 0.675317" quat="0.276186 -0.144588 0.361123 -0.878866" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.116568 0.0419886 0.001" pos="-0.312724 -0.560454 0.479741" quat="0.398249 -0.223842 0.063421 0.887283" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.118391 0.0448416 0.001" pos="-0.124705 -0.677431 0.700677" quat="0.42608 -0.209196 -0.177993 -0.861981" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0801376 0.0261727 0.001" pos="-0.106179 -0.557137 0.729068" quat="0.27279 0.324061 0.164716 0.890752" material="leaf"/>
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
    <body name="avocado" pos="0.0454661 -0.368555 0.516787" quat="0.999858 -0.0168535 -0.000674652 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186694 0.0186694 0.0274672" pos="0 0 -0.00361215" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158828 0.0158828 0.0263291" pos="0 0 0.00475023" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290793 -0.000712285 0.000485176 0.0568937" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000712285 0.000485176 0.0568937 -0.00284914 0.00194071 0.0847082" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00284914 0.00194071 0.0847082 -0.00641057 0.00436659 0.112523" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0774824 -0.101044 0.554689" xyaxes="-0.992914 0.118835 0 -0.0165549 -0.138324 0.990249" fovy="69.4"/>
  </worldbody>
</mujoco>
