<mujoco model="hard-v2-292">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.268086" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.268086 -0.0516179 -0.579709 0.515674" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0516179 -0.579709 0.515674 -0.187198 -0.587224 0.676029" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.187198 -0.587224 0.676029 -0.258295 -0.637626 0.773266" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.187198 -0.587224 0.676029 -0.273047 -0.653996 0.770705" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.187198 -0.587224 0.676029 -0.254557 -0.532766 0.809162" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0516179 -0.579709 0.515674 -0.0665694 -0.610378 0.721068" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0665694 -0.610378 0.721068 -0.0492235 -0.658431 0.840141" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0665694 -0.610378 0.721068 -0.126148 -0.62969 0.833524" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0516179 -0.579709 0.515674 -0.0891389 -0.566048 0.67894" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0891389 -0.566048 0.67894 -0.0893034 -0.511069 0.789574" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0891389 -0.566048 0.67894 -0.0750356 -0.527719 0.789559" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0891389 -0.566048 0.67894 -0.133974 -0.520159 0.769901" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.268086 0.0521985 -0.61174 0.429784" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0521985 -0.61174 0.429784 0.157443 -0.647253 0.514597" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.157443 -0.647253 0.514597 0.210545 -0.650443 0.584484" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.157443 -0.647253 0.514597 0.259983 -0.654956 0.551439" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0521985 -0.61174 0.429784 0.131172 -0.718281 0.469648" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.131172 -0.718281 0.469648 0.194553 -0.756885 0.513808" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.131172 -0.718281 0.469648 0.203773 -0.791183 0.455427" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.131172 -0.718281 0.469648 0.139622 -0.814441 0.518156" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.268086 0.0834589 -0.512685 0.397188" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0834589 -0.512685 0.397188 0.108088 -0.443912 0.483154" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.108088 -0.443912 0.483154 0.108269 -0.399608 0.560539" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.108088 -0.443912 0.483154 0.11372 -0.414286 0.556766" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0834589 -0.512685 0.397188 0.124052 -0.478022 0.485044" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.124052 -0.478022 0.485044 0.150094 -0.486505 0.544136" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.124052 -0.478022 0.485044 0.150483 -0.487405 0.557461" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.268086 0.0605089 -0.36526 0.523663" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0605089 -0.36526 0.523663 0.158409 -0.291719 0.65549" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.158409 -0.291719 0.65549 0.169793 -0.271419 0.669334" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.158409 -0.291719 0.65549 0.177787 -0.286628 0.711385" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.158409 -0.291719 0.65549 0.167985 -0.271805 0.671893" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0605089 -0.36526 0.523663 0.126143 -0.249433 0.594062" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.268086 -0.0280624 -0.47142 0.417818" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0280624 -0.47142 0.417818 -0.0386908 -0.369427 0.478965" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.0386908 -0.369427 0.478965 -0.0774154 -0.314974 0.528998" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0386908 -0.369427 0.478965 -0.010432 -0.315022 0.533252" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.0280624 -0.47142 0.417818 -0.0278028 -0.451964 0.527916" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.0278028 -0.451964 0.527916 0.00561424 -0.43943 0.608079" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="-0.0278028 -0.451964 0.527916 -0.0437019 -0.448363 0.611132" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.0893029 -0.511243 0.789223 -0.0606145 -0.35745 0.712838" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0833242 0.0348366 0.001" pos="0.191224 -0.300786 0.541678" quat="0.96704 0.23503 0.0979122 -0.00286036" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0781206 0.0253047 0.001" pos="-0.02628 -0.51873 0.632412" quat="0.459161 -0.421176 0.114482 -0.773741" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0518681 0.0178783 0.001" pos="0.212139 -0.491846 0.52432" quat="0.994476 -0.0200908 0.0918539 -0.0466457" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0834574 0.0310134 0.001" pos="-0.27992 -0.608851 0.866273" quat="0.608537 0.0296945 -0.506377 -0.610233" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.104727 0.0360403 0.001" pos="0.266354 -0.737883 0.42797" quat="0.956423 0.0296056 0.290479 0.000258617" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0801673 0.0247307 0.001" pos="-0.29575 -0.569436 0.691499" quat="0.173177 -0.0452136 0.0830445 0.980341" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0835133 0.0374395 0.001" pos="0.205237 -0.816096 0.583532" quat="0.91511 0.0289435 -0.397399 -0.0617332" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0871311 0.0285624 0.001" pos="0.125972 -0.583117 0.568464" quat="0.63431 0.0142855 -0.19915 -0.74685" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0548801 0.0194695 0.001" pos="0.139845 -0.233605 0.730484" quat="0.448087 0.221321 -0.013991 0.866048" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0449374 0.0185472 0.001" pos="-0.0529473 -0.309775 0.581258" quat="0.821657 -0.105949 -0.55994 0.0109846" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.105084 0.0414587 0.001" pos="-0.35191 -0.683311 0.716361" quat="0.292013 0.109679 0.433344 -0.845525" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0536871 0.0174039 0.001" pos="0.300041 -0.602927 0.531283" quat="0.85601 0.242581 0.274727 0.364592" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0503374 0.0215034 0.001" pos="0.269158 -0.666299 0.560358" quat="0.890754 0.393825 0.122999 -0.190603" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.100857 0.0333228 0.001" pos="0.167794 -0.890759 0.444513" quat="0.449547 -0.446539 0.606531 -0.48024" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0677235 0.023897 0.001" pos="0.300675 -0.71905 0.518588" quat="0.862154 -0.0514305 0.256203 -0.434057" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.110302 0.0410437 0.001" pos="0.04277 -0.485142 0.792661" quat="0.868107 0.46527 0.0704129 0.157974" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.105214 0.0341529 0.001" pos="0.0603506 -0.622237 0.868318" quat="0.94383 -0.260955 -0.17532 0.101736" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0629762 0.0244983 0.001" pos="-0.306592 -0.586093 0.828755" quat="0.333399 -0.214877 0.153088 -0.905117" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0760817 0.0240755 0.001" pos="0.177264 -0.790913 0.582657" quat="0.777921 -0.34249 -0.454936 -0.265656" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0815879 0.0299451 0.001" pos="-0.0455398 -0.432946 0.760751" quat="0.851961 0.0246688 0.109673 0.511396" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.113599 0.0407902 0.001" pos="0.226728 -0.46612 0.554401" quat="0.944272 0.247393 -0.199311 -0.0861581" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0997509 0.0362426 0.001" pos="0.274077 -0.756115 0.527548" quat="0.821163 0.183416 -0.0573688 -0.537363" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114274 0.0413844 0.001" pos="0.0873173 -0.230408 0.764038" quat="0.292168 0.320368 -0.281025 0.85617" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0899274 0.0381378 0.001" pos="-0.259086 -0.440833 0.766866" quat="0.647124 -0.0119857 0.11575 0.753451" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0611339 0.0242472 0.001" pos="0.194766 -0.827938 0.39225" quat="0.616665 0.296753 0.382967 -0.620482" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0835343 0.0337781 0.001" pos="0.181896 -0.344861 0.53482" quat="0.90451 0.23597 0.130393 0.330421" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.111904 0.0395833 0.001" pos="0.336812 -0.683637 0.455362" quat="0.875267 0.207509 0.377863 -0.219242" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.124949 0.03777 0.001" pos="-0.0305533 -0.462 0.839615" quat="0.873815 0.308418 -0.197191 0.320065" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0999694 0.0405382 0.001" pos="-0.179378 -0.535335 0.896107" quat="0.811635 -0.41012 -0.36558 -0.198497" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0744103 0.0241926 0.001" pos="0.292983 -0.600117 0.613872" quat="0.809093 -0.172954 -0.490142 0.274256" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102538 0.0370046 0.001" pos="0.101002 -0.238175 0.701117" quat="0.165265 0.626603 -0.0482999 0.760081" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0855527 0.0345457 0.001" pos="0.150489 -0.855343 0.451362" quat="0.547802 -0.320667 0.460253 -0.620687" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.051347 0.0190882 0.001" pos="-0.049234 -0.458728 0.782038" quat="0.866954 0.224407 0.171767 0.410521" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0942677 0.0286719 0.001" pos="0.102318 -0.187235 0.683671" quat="0.372822 0.233158 0.337605 0.832265" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0448151 0.0164041 0.001" pos="-0.0382536 -0.418363 0.642859" quat="0.189463 0.312103 -0.000911546 0.930964" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.106115 0.0462249 0.001" pos="0.214704 -0.538657 0.621722" quat="0.660901 0.329826 0.0464477 0.672508" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0648146 0.0262245 0.001" pos="-0.0651824 -0.621253 0.877762" quat="0.825541 0.386972 -0.353213 0.209704" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0529429 0.0208496 0.001" pos="-0.103548 -0.452455 0.762866" quat="0.59961 -0.188416 -0.0718613 0.77447" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.117449 0.0360838 0.001" pos="0.200593 -0.76948 0.641701" quat="0.6783 -0.0483738 -0.269821 -0.681737" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.103487 0.0333229 0.001" pos="0.210241 -0.539962 0.608805" quat="0.734644 -0.134914 -0.349601 0.565576" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0810167 0.030765 0.001" pos="0.029559 -0.611 0.847276" quat="0.915537 0.301644 -0.101589 0.245932" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0474869 0.0154856 0.001" pos="-0.127853 -0.558003 0.819018" quat="0.633936 -0.381416 -0.249165 -0.62495" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.110593 0.049024 0.001" pos="-0.296013 -0.749854 0.732395" quat="0.579361 0.107097 0.126939 -0.797971" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.124883 0.0386483 0.001" pos="-0.0350952 -0.795967 0.818889" quat="0.620676 0.406523 -0.277386 -0.610374" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.053122 0.0159512 0.001" pos="0.000109099 -0.259542 0.496587" quat="0.622372 -0.444612 -0.0500273 0.642239" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0463745 0.015 0.001" pos="0.0866862 -0.840495 0.535064" quat="0.209921 -0.157111 0.0644506 -0.962858" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119024 0.0431745 0.001" pos="-0.193671 -0.542726 0.850081" quat="0.0680961 -0.229724 -0.0437887 -0.969883" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.110549 0.0342424 0.001" pos="-0.279294 -0.414182 0.781081" quat="0.560146 0.281614 0.478884 0.614492" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0639328 0.027727 0.001" pos="-0.1042 -0.620489 0.743789" quat="0.510358 -0.361209 -0.0434672 -0.779213" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118557 0.0393957 0.001" pos="0.0693712 -0.715541 0.828745" quat="0.906771 0.353498 -0.0633595 -0.220889" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0747217 0.0331171 0.001" pos="-0.0661818 -0.571536 0.851695" quat="0.773659 0.174079 -0.519187 -0.318737" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.1075 0.0336233 0.001" pos="0.229658 -0.895242 0.514654" quat="0.610349 -0.482835 0.094983 -0.620744" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0849493 0.0378297 0.001" pos="0.239287 -0.773825 0.43162" quat="0.853964 -0.337087 0.395384 -0.0281073" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0575467 0.0184224 0.001" pos="0.175637 -0.83974 0.472055" quat="0.648249 -0.204912 0.100028 -0.726484" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.104046 0.0335163 0.001" pos="0.320427 -0.552904 0.561632" quat="0.751403 0.435043 0.204679 0.451926" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0853282 0.0367998 0.001" pos="-0.326379 -0.531166 0.737889" quat="0.0945843 -0.13594 -0.0553309 0.984638" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118333 0.05 0.001" pos="-0.168697 -0.572044 0.832042" quat="0.547287 0.603587 -0.263178 0.51662" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0873144 0.0386074 0.001" pos="0.0956418 -0.231508 0.727987" quat="0.174701 0.354604 0.167878 0.90308" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.113752 0.0349314 0.001" pos="0.146002 -0.365781 0.579734" quat="0.605838 0.396234 0.114741 0.680289" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0776947 0.0307679 0.001" pos="0.0420076 -0.653027 0.855633" quat="0.897289 0.432409 -0.0628731 0.0627863" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0467857 0.0173042 0.001" pos="0.155663 -0.448468 0.586596" quat="0.891714 0.210403 -0.325771 -0.233346" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.12246 0.04597 0.001" pos="0.119725 -0.390682 0.776977" quat="0.518832 -0.16131 -0.245883 -0.802704" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.071777 0.021675 0.001" pos="0.153515 -0.33366 0.508007" quat="0.981512 0.0726595 0.169244 0.0520691" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0710115 0.0288613 0.001" pos="-0.205548 -0.598806 0.8217" quat="0.184209 -0.0670971 0.0160263 0.980463" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0633367 0.0196921 0.001" pos="-0.077937 -0.484682 0.811589" quat="0.924591 0.0529425 -0.272862 0.260529" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0943673 0.0310824 0.001" pos="0.213766 -0.82379 0.593799" quat="0.907849 0.130625 -0.398004 -0.0184237" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0643616 0.0285894 0.001" pos="-0.310669 -0.696674 0.71939" quat="0.395557 0.233245 0.156437 -0.874448" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0673789 0.0290032 0.001" pos="0.0717308 -0.448926 0.61241" quat="0.403334 -0.340052 -0.168351 -0.832673" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0694412 0.0249941 0.001" pos="0.0785335 -0.448141 0.57097" quat="0.985285 0.153404 0.0647227 -0.0386193" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.102739 0.04465 0.001" pos="0.304494 -0.760348 0.409135" quat="0.971358 0.0147441 0.207363 0.115097" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102196 0.0368969 0.001" pos="-0.0504759 -0.621571 0.855313" quat="0.762104 0.154845 -0.456022 -0.43274" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.115218 0.0446023 0.001" pos="-0.204879 -0.493045 0.656221" quat="0.279623 -0.12695 0.167535 0.936817" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0880328 0.029432 0.001" pos="-0.0536823 -0.472505 0.800046" quat="0.918554 -0.0589711 -0.271041 0.281633" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0698114 0.028032 0.001" pos="0.105769 -0.829059 0.594532" quat="0.212102 -0.505409 -0.172911 -0.818338" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0919186 0.0292586 0.001" pos="0.0368913 -0.378778 0.588609" quat="0.897562 -0.13058 -0.24831 0.340107" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0693964 0.0287745 0.001" pos="-0.232405 -0.451582 0.815588" quat="0.767135 -0.206747 -0.203793 0.572039" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0443815 0.015 0.001" pos="0.195107 -0.815364 0.503507" quat="0.699605 -0.123357 0.24059 -0.661401" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0853801 0.036155 0.001" pos="-0.334439 -0.480921 0.777427" quat="0.319434 -0.00786401 0.474661 0.82012" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0869663 0.0299555 0.001" pos="0.289164 -0.593061 0.485799" quat="0.874558 -0.216318 0.204052 0.383038" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0477755 0.015 0.001" pos="0.0566242 -0.475968 0.610008" quat="0.951602 -0.0272486 -0.00738264 -0.306034" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0537151 0.0185042 0.001" pos="-0.329052 -0.616274 0.783443" quat="0.30316 0.0240323 -0.232513 0.923826" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0481216 0.017801 0.001" pos="-0.0370273 -0.489922 0.756634" quat="0.904513 0.102181 0.0952852 0.402909" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0467643 0.0195864 0.001" pos="-0.0282398 -0.491696 0.77753" quat="0.856259 0.392607 0.168927 0.290077" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108473 0.041534 0.001" pos="0.212135 -0.29828 0.527446" quat="0.983303 -0.124245 0.121138 0.0548066" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0825106 0.0276039 0.001" pos="0.25284 -0.565758 0.577992" quat="0.866663 -0.00801491 -0.0182784 0.498495" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0667344 0.0249112 0.001" pos="0.257604 -0.728084 0.477306" quat="0.970802 -0.0299075 0.18399 0.150987" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0993176 0.0299544 0.001" pos="0.0400634 -0.197877 0.619736" quat="0.36276 0.247106 0.0946405 0.893525" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.124857 0.05 0.001" pos="0.0104317 -0.566289 0.66283" quat="0.739239 -0.382871 0.0330924 -0.553028" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0698257 0.0248785 0.001" pos="0.166674 -0.256663 0.521984" quat="0.868058 0.33495 0.359717 0.0699056" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0640653 0.0228096 0.001" pos="-0.235139 -0.717875 0.781879" quat="0.805522 0.193416 -0.277698 -0.486425" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118442 0.045458 0.001" pos="-0.258748 -0.565827 0.776656" quat="0.159382 -0.0702162 0.23514 -0.95623" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.111519 0.0492761 0.001" pos="-0.298863 -0.631644 0.872686" quat="0.558357 -0.0907444 -0.34528 -0.748855" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0502644 0.0215489 0.001" pos="-0.0383695 -0.534186 0.823201" quat="0.921074 0.204533 -0.307243 -0.124058" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0811768 0.0348931 0.001" pos="0.080372 -0.462907 0.602439" quat="0.126813 0.372406 0.00127238 0.919364" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0646655 0.0257499 0.001" pos="-0.111281 -0.41864 0.584894" quat="0.195631 0.0418152 0.0914998 0.975504" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0461323 0.0193551 0.001" pos="-0.282833 -0.689012 0.751029" quat="0.507366 0.204656 0.0209126 -0.836814" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115667 0.0363543 0.001" pos="0.0684486 -0.36889 0.619577" quat="0.898997 -0.0088748 -0.379023 -0.219243" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0729954 0.031329 0.001" pos="-0.34237 -0.603829 0.791216" quat="0.321207 0.0540603 -0.207602 0.922391" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0625796 0.0241488 0.001" pos="0.201482 -0.723565 0.567407" quat="0.769535 -0.0785901 -0.0606684 -0.630839" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0995777 0.0381329 0.001" pos="0.151024 -0.383247 0.6052" quat="0.622799 0.338356 0.0478662 0.703807" material="leaf"/>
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
    <body name="avocado" pos="-0.0285443 -0.371628 0.593603" quat="0.989711 -0.101167 -0.101181 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209759 0.0209759 0.0235933" pos="0 0 -0.00643127" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0152057 0.0152057 0.021567" pos="0 0 0.00845756" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0280246 -0.000804757 -0.00118287 0.0598882" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000804757 -0.00118287 0.0598882 -0.00321903 -0.0047315 0.0917518" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00321903 -0.0047315 0.0917518 -0.00724281 -0.0106459 0.123615" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0386651 -0.0725176 0.611343" xyaxes="-0.999311 -0.0371083 0 0.000882228 -0.0237581 0.999717" fovy="69.4"/>
  </worldbody>
</mujoco>
