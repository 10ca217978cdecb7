<mujoco model="hard-v2-110">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.312393" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.312393 0.0527763 -0.460971 0.466181" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0527763 -0.460971 0.466181 0.139528 -0.415446 0.53523" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.139528 -0.415446 0.53523 0.162909 -0.361554 0.587679" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.139528 -0.415446 0.53523 0.219233 -0.395938 0.577113" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.139528 -0.415446 0.53523 0.211162 -0.399847 0.565498" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0527763 -0.460971 0.466181 0.0296143 -0.390432 0.569227" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0296143 -0.390432 0.569227 0.0451089 -0.320115 0.620831" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0296143 -0.390432 0.569227 0.0524233 -0.340124 0.648096" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0527763 -0.460971 0.466181 0.114595 -0.386026 0.536571" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.114595 -0.386026 0.536571 0.174701 -0.332744 0.56082" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.114595 -0.386026 0.536571 0.157207 -0.317164 0.5525" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.312393 -0.0568575 -0.458421 0.501526" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0568575 -0.458421 0.501526 -0.148804 -0.421222 0.574902" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.148804 -0.421222 0.574902 -0.197897 -0.430336 0.634692" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.148804 -0.421222 0.574902 -0.171696 -0.371374 0.649588" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.148804 -0.421222 0.574902 -0.198227 -0.350213 0.604157" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0568575 -0.458421 0.501526 -0.0895283 -0.453144 0.646092" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0895283 -0.453144 0.646092 -0.0841501 -0.422257 0.757165" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0895283 -0.453144 0.646092 -0.156062 -0.454106 0.734306" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.312393 -0.0755088 -0.603345 0.507475" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0755088 -0.603345 0.507475 -0.0837143 -0.667669 0.644797" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.0837143 -0.667669 0.644797 -0.0957662 -0.739471 0.715429" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0837143 -0.667669 0.644797 -0.0667506 -0.690631 0.762829" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.0755088 -0.603345 0.507475 -0.112298 -0.690956 0.641563" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.112298 -0.690956 0.641563 -0.168373 -0.763236 0.682332" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.112298 -0.690956 0.641563 -0.0971527 -0.713918 0.751009" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.112298 -0.690956 0.641563 -0.177553 -0.69303 0.737189" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.312393 0.0153235 -0.607049 0.527445" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0153235 -0.607049 0.527445 -0.0225818 -0.613034 0.686934" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0225818 -0.613034 0.686934 -0.0555629 -0.583604 0.791697" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0225818 -0.613034 0.686934 -0.06074 -0.647065 0.786956" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0225818 -0.613034 0.686934 -0.0161258 -0.58626 0.794293" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0153235 -0.607049 0.527445 0.018928 -0.72011 0.661885" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.018928 -0.72011 0.661885 0.0281252 -0.821645 0.738454" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.018928 -0.72011 0.661885 -0.0284883 -0.79252 0.742354" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.018928 -0.72011 0.661885 -0.039935 -0.801651 0.746515" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.312393 0.0736417 -0.536979 0.481607" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="0.0736417 -0.536979 0.481607 0.171172 -0.600253 0.536393" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.171172 -0.600253 0.536393 0.223028 -0.642896 0.603848" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.006" fromto="0.171172 -0.600253 0.536393 0.240101 -0.653621 0.530741" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.0736417 -0.536979 0.481607 0.101855 -0.572266 0.58495" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.101855 -0.572266 0.58495 0.128552 -0.611799 0.642374" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.101855 -0.572266 0.58495 0.154727 -0.597325 0.645311" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.101855 -0.572266 0.58495 0.101884 -0.586747 0.651319" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="-0.0884303 -0.446837 0.66877 0.0090814 -0.346068 0.636026" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.109897 0.0440553 0.001" pos="-0.111994 -0.508246 0.812252" quat="0.295006 0.170829 0.276586 0.898493" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0415128 0.0180915 0.001" pos="-0.0641882 -0.716805 0.749249" quat="0.853642 -0.172932 -0.49122 -0.00960376" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.111053 0.0433387 0.001" pos="-0.063779 -0.309641 0.649872" quat="0.249354 0.153318 -0.0892111 0.952028" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.122215 0.05 0.001" pos="0.351432 -0.614511 0.571436" quat="0.990258 0.0099533 0.103366 0.0927684" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0639958 0.0206071 0.001" pos="-0.163647 -0.279655 0.596022" quat="0.792808 0.300542 0.243495 0.470998" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0517059 0.020061 0.001" pos="0.212648 -0.375723 0.5414" quat="0.962161 -0.207343 0.104701 -0.142451" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0896989 0.039472 0.001" pos="0.101596 -0.411426 0.696786" quat="0.860373 0.138259 -0.411702 -0.266728" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120538 0.0473416 0.001" pos="0.0686722 -0.83931 0.793216" quat="0.899271 0.0970079 -0.349872 -0.243906" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.055273 0.0240876 0.001" pos="-0.0170764 -0.697259 0.762113" quat="0.838569 -0.0924158 -0.0394467 -0.535448" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0635806 0.0265581 0.001" pos="-0.204623 -0.478154 0.679188" quat="0.184396 0.153153 0.144213 -0.960075" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0897277 0.038536 0.001" pos="-0.0386504 -0.789002 0.795432" quat="-0.0100087 -0.442838 0.0425379 -0.895536" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.120576 0.0486042 0.001" pos="-0.0234978 -0.761057 0.867907" quat="0.526945 0.506335 -0.372393 0.572082" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0494769 0.015 0.001" pos="-0.204709 -0.751465 0.739456" quat="0.525406 0.115574 -0.212872 -0.815645" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0624618 0.0238675 0.001" pos="0.0992646 -0.658314 0.626209" quat="0.68733 -0.103661 0.0922613 -0.712966" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0470433 0.0193449 0.001" pos="-0.0728166 -0.565579 0.808711" quat="0.107157 0.177913 0.398761 0.893227" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.087393 0.0270394 0.001" pos="0.210809 -0.313924 0.516331" quat="0.761726 -0.443272 0.0584246 0.468903" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0488698 0.0198205 0.001" pos="0.046327 -0.564056 0.673179" quat="0.163103 0.196145 0.106494 0.961032" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0915845 0.0352042 0.001" pos="0.00373724 -0.472095 0.779956" quat="0.954903 -0.0619285 -0.169896 -0.235502" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0976799 0.0393165 0.001" pos="0.227073 -0.307711 0.634241" quat="0.878817 -0.23759 -0.412756 -0.0293839" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0986193 0.0407017 0.001" pos="-0.288985 -0.41538 0.574809" quat="0.0930843 -0.185274 0.183783 0.96085" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0476346 0.0203309 0.001" pos="-0.047948 -0.680897 0.695765" quat="0.961596 0.205761 -0.0626028 0.170518" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0837392 0.0336223 0.001" pos="0.290069 -0.459697 0.551297" quat="0.846737 -0.376483 0.270461 -0.261052" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.101586 0.0392494 0.001" pos="-0.142934 -0.701474 0.731188" quat="0.279122 0.144542 -0.0898343 -0.945055" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.105235 0.0344576 0.001" pos="0.146737 -0.266948 0.584754" quat="0.93812 -0.206281 0.103115 0.258353" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.105476 0.034091 0.001" pos="-0.00855823 -0.703583 0.77277" quat="0.908536 0.120982 -0.39319 0.0729835" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0970895 0.036092 0.001" pos="-0.135819 -0.772063 0.737414" quat="0.0658605 -0.0034803 -0.15242 0.986113" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0561369 0.0199936 0.001" pos="0.132181 -0.33339 0.525472" quat="0.614149 -0.124406 0.160677 0.76258" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0742889 0.0269764 0.001" pos="0.103714 -0.776355 0.734714" quat="0.975175 -0.00139562 -0.214824 -0.0536818" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0429838 0.015 0.001" pos="-0.0137098 -0.643752 0.793826" quat="0.576355 -0.451397 0.0988909 -0.674001" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0485759 0.0209828 0.001" pos="-0.0272561 -0.707523 0.669928" quat="0.957081 0.0249788 -0.0148789 -0.288359" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105198 0.043007 0.001" pos="-0.281576 -0.730509 0.694103" quat="0.175291 0.144 0.0938748 -0.969394" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0986524 0.0322456 0.001" pos="0.285553 -0.419367 0.494474" quat="0.930459 -0.0995591 0.348846 -0.0513819" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0907926 0.0276443 0.001" pos="-0.190055 -0.78451 0.69954" quat="0.230901 0.0295759 0.198689 -0.952015" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.100499 0.044359 0.001" pos="0.293302 -0.606509 0.453973" quat="0.899219 -0.195038 0.336868 0.199713" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.106969 0.0444363 0.001" pos="-0.12345 -0.797082 0.780982" quat="0.498682 0.137403 -0.362792 -0.775125" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0606022 0.0249365 0.001" pos="0.167988 -0.308921 0.623364" quat="0.510805 0.521444 -0.205236 0.651961" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0985174 0.0432931 0.001" pos="-0.179912 -0.38509 0.624152" quat="0.3344 -0.0761714 0.139762 0.928892" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0473363 0.015 0.001" pos="0.166364 -0.654229 0.616767" quat="0.896124 0.0159601 0.222369 -0.383742" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0574325 0.0239821 0.001" pos="0.184191 -0.571819 0.631005" quat="0.835917 -0.516272 -0.166598 0.0833786" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0595734 0.0243261 0.001" pos="-0.115244 -0.611174 0.751716" quat="0.0667662 0.0841182 -0.84557 -0.52295" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.061736 0.0216033 0.001" pos="-0.110353 -0.482171 0.797316" quat="0.523302 -0.235422 -0.13666 -0.807499" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105917 0.0369698 0.001" pos="0.136998 -0.815503 0.768208" quat="0.767748 -0.607275 -0.112057 -0.170947" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0632479 0.0250885 0.001" pos="0.160585 -0.257584 0.544251" quat="0.541125 -0.34203 -0.261042 0.722535" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0697159 0.0269998 0.001" pos="-0.193788 -0.285568 0.549585" quat="0.721568 -0.0744301 0.387707 0.568755" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0776275 0.0316353 0.001" pos="0.247909 -0.451625 0.632941" quat="0.819518 -0.163538 -0.361769 -0.413242" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0961729 0.0427053 0.001" pos="0.0842285 -0.539478 0.80429" quat="0.944277 0.244304 0.00940262 0.220381" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0460401 0.0192303 0.001" pos="-0.0814708 -0.787496 0.704767" quat="0.0511053 0.161529 -0.09585 -0.980872" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11915 0.05 0.001" pos="-0.12924 -0.88078 0.636294" quat="0.709394 0.361776 -0.0761644 -0.600064" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0480317 0.021091 0.001" pos="0.239779 -0.432267 0.624347" quat="0.777084 -0.243152 -0.333468 -0.475201" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0888392 0.0359204 0.001" pos="-0.0547273 -0.837225 0.798051" quat="0.0120716 -0.318445 0.217924 -0.922473" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.051986 0.0204668 0.001" pos="0.0873286 -0.831278 0.719291" quat="0.900083 0.379249 -0.0414243 -0.210486" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0572326 0.0196461 0.001" pos="0.00532901 -0.272844 0.588981" quat="0.476805 -0.10313 0.184677 0.85318" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0795669 0.0264313 0.001" pos="0.224531 -0.31908 0.610182" quat="0.875919 0.344036 -0.297931 0.160134" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0514737 0.0157763 0.001" pos="-0.0368178 -0.697207 0.726815" quat="0.944464 0.311808 -0.0478638 0.0920477" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107235 0.0426808 0.001" pos="-0.304975 -0.340978 0.545328" quat="-0.0439929 -0.247816 -0.314886 0.915149" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.121826 0.0437689 0.001" pos="0.271451 -0.55313 0.59761" quat="0.977498 0.0401527 0.148545 0.144291" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0933569 0.0419976 0.001" pos="0.0170779 -0.511225 0.826707" quat="0.876291 -0.259433 -0.273248 0.300239" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0572742 0.0222695 0.001" pos="-0.0353132 -0.68107 0.753298" quat="0.962803 0.118849 -0.0883935 0.225992" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0926978 0.0308732 0.001" pos="-0.0706178 -0.667615 0.830119" quat="0.423375 -0.269306 -0.0298231 -0.864488" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0737173 0.0299171 0.001" pos="-0.21278 -0.521091 0.721387" quat="0.366385 -0.214723 0.597402 -0.68027" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0748877 0.0327235 0.001" pos="0.00643822 -0.662963 0.833024" quat="0.713498 0.343202 -0.501361 -0.348957" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121419 0.0424932 0.001" pos="0.121011 -0.43035 0.711652" quat="0.87476 0.0910265 -0.383058 -0.282445" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.103008 0.0345572 0.001" pos="-0.188671 -0.454042 0.797958" quat="0.125047 -0.206473 0.0336352 -0.969846" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.111919 0.0449831 0.001" pos="0.171743 -0.245696 0.448628" quat="0.615588 -0.422272 0.23869 0.6211" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.071757 0.0223349 0.001" pos="0.152885 -0.252101 0.584221" quat="0.598155 0.128371 -0.0561321 0.789038" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0532422 0.0195437 0.001" pos="-0.00280795 -0.702497 0.749978" quat="0.945783 0.303267 -0.0638734 -0.097174" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0808028 0.029846 0.001" pos="-0.00501991 -0.467067 0.776497" quat="0.951712 -0.104315 -0.15884 -0.241107" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0725552 0.025024 0.001" pos="0.0539668 -0.64146 0.74578" quat="0.955058 0.120015 -0.191319 -0.191984" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.108875 0.040518 0.001" pos="0.0464543 -0.80251 0.859462" quat="0.723568 0.224568 -0.585498 0.28846" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0539881 0.0233696 0.001" pos="0.202684 -0.63542 0.613557" quat="0.780198 -0.488738 0.37105 -0.121445" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0720883 0.0249399 0.001" pos="0.236085 -0.704793 0.549003" quat="0.751638 -0.314062 0.428752 -0.390612" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0557333 0.0201887 0.001" pos="0.036256 -0.291595 0.558333" quat="0.586576 -0.371783 0.0431625 0.718222" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.106627 0.0397004 0.001" pos="-0.23746 -0.626935 0.651955" quat="0.156847 -0.2612 -0.556506 0.772965" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0629487 0.0236943 0.001" pos="0.199508 -0.325459 0.533345" quat="0.840446 -0.267208 0.158831 0.443873" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.106932 0.0383024 0.001" pos="0.281506 -0.48119 0.532641" quat="0.926107 -0.0218497 0.146774 -0.346853" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0642944 0.0271171 0.001" pos="-0.0482018 -0.482151 0.794688" quat="0.82854 -0.200493 -0.165568 -0.495894" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0851711 0.0349441 0.001" pos="-0.139558 -0.69328 0.752348" quat="0.174729 0.227675 -0.465534 -0.837205" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0560102 0.025009 0.001" pos="-0.0361191 -0.644233 0.830095" quat="0.52735 -0.284824 -0.0464131 -0.799139" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0656911 0.027003 0.001" pos="-0.139478 -0.3641 0.763192" quat="0.391779 0.0624981 0.0385513 0.917124" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0678581 0.0270508 0.001" pos="0.130836 -0.273498 0.558184" quat="0.613356 0.0204434 -0.040746 0.78849" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.114234 0.0487854 0.001" pos="-0.0167835 -0.727495 0.817016" quat="0.764219 -0.470689 -0.399926 -0.185689" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.100004 0.0340361 0.001" pos="-0.0844477 -0.704092 0.824269" quat="0.67555 0.304699 -0.49672 0.45173" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0483314 0.0162236 0.001" pos="0.0102818 -0.768911 0.77755" quat="0.836772 -0.00838038 -0.546955 0.024133" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0892437 0.0339087 0.001" pos="-0.0798987 -0.586864 0.753052" quat="0.565507 0.395861 0.0978917 0.716877" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0509547 0.0208174 0.001" pos="-0.050556 -0.749716 0.743062" quat="0.798559 -0.0870392 0.0562235 -0.592931" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0503771 0.0206584 0.001" pos="-0.0364648 -0.693206 0.763743" quat="0.966681 -0.172237 -0.125941 0.141427" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0948201 0.0366426 0.001" pos="0.00240365 -0.762935 0.837845" quat="0.74406 0.249776 -0.536268 0.310489" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0570845 0.0182395 0.001" pos="-0.117747 -0.325318 0.662414" quat="0.870314 0.341704 0.0362953 0.35281" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0995372 0.0381458 0.001" pos="0.0214161 -0.453617 0.772855" quat="0.982031 -0.0110943 -0.145573 -0.119587" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0642934 0.0218313 0.001" pos="0.204135 -0.390443 0.648943" quat="0.844694 -0.215525 -0.377722 -0.312038" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0885744 0.0285851 0.001" pos="-0.00597702 -0.670932 0.767822" quat="0.944615 0.227746 -0.0616792 0.228101" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0728695 0.0224914 0.001" pos="0.278954 -0.458142 0.562709" quat="0.919613 -0.00283797 0.0869532 -0.38307" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0834904 0.0281799 0.001" pos="0.0867648 -0.313505 0.627537" quat="0.33051 0.0656257 -0.448547 0.827805" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11925 0.05 0.001" pos="-0.00289132 -0.519733 0.70186" quat="0.296041 0.14878 -0.169355 0.928194" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0580077 0.0245163 0.001" pos="0.132447 -0.652977 0.654422" quat="0.841901 -0.0227459 -0.0106742 -0.539047" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.061207 0.0253212 0.001" pos="-0.0985273 -0.484993 0.763789" quat="0.844385 -0.102717 -0.434879 -0.29554" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0548537 0.0234247 0.001" pos="-0.194714 -0.50337 0.70955" quat="0.396354 -0.0358705 0.308 -0.864149" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0925896 0.0368766 0.001" pos="-0.0639034 -0.836244 0.782895" quat="0.21342 -0.175627 -0.412354 -0.868085" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0626701 0.0223566 0.001" pos="0.115747 -0.577675 0.710765" quat="0.286274 0.580211 -0.000231065 0.762498" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0604678 0.0197093 0.001" pos="-0.13958 -0.396613 0.780331" quat="0.529151 0.57376 0.0938894 0.618049" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0567586 0.0178834 0.001" pos="0.246787 -0.39615 0.507104" quat="0.903936 -0.120334 0.397638 0.101509" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.102292 0.0338752 0.001" pos="0.0173644 -0.699581 0.760816" quat="0.959681 0.266531 -0.0525506 0.0721886" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0907605 0.0294633 0.001" pos="-0.0829416 -0.50777 0.789729" quat="0.427574 0.0735005 0.04553 0.899836" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0466647 0.016597 0.001" pos="-0.0417132 -0.765182 0.720308" quat="0.845194 -0.46761 0.0564033 -0.252601" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.124928 0.0480027 0.001" pos="0.0318007 -0.929465 0.652121" quat="0.703436 0.141374 0.291586 -0.632589" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113615 0.0381841 0.001" pos="0.0418818 -0.571426 0.804677" quat="0.874322 0.154866 -0.359283 0.287217" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0981049 0.0418815 0.001" pos="-0.233609 -0.288531 0.516202" quat="0.416427 -0.412525 0.143868 0.797317" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0498713 0.0220764 0.001" pos="-0.145385 -0.776658 0.696368" quat="0.301064 0.164064 -0.0237543 -0.939084" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0761834 0.0321081 0.001" pos="0.127364 -0.266987 0.55102" quat="0.617803 -0.000734234 -0.0061895 0.786308" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.109555 0.0434509 0.001" pos="-0.00838898 -0.786164 0.709012" quat="0.805032 0.481217 -0.177952 -0.297803" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.120086 0.041245 0.001" pos="0.0237263 -0.222324 0.536" quat="0.647194 -0.110882 0.314728 0.685414" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.121138 0.0441632 0.001" pos="-0.0703086 -0.852494 0.647786" quat="0.766438 0.0511834 0.258633 -0.585715" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0893593 0.0354941 0.001" pos="0.200225 -0.267784 0.483234" quat="0.788803 0.00891903 0.475652 0.389185" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.102928 0.0316699 0.001" pos="0.110853 -0.265282 0.600863" quat="0.603463 -0.157501 -0.536472 0.568528" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0476289 0.0171676 0.001" pos="0.00849365 -0.842424 0.750375" quat="0.891735 -0.00751109 -0.0680379 -0.447352" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0588328 0.0246709 0.001" pos="-0.240113 -0.346669 0.636934" quat="0.100118 -0.163261 -0.510788 0.838104" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.103466 0.0411903 0.001" pos="-0.0630226 -0.722556 0.820317" quat="0.383283 0.405366 -0.196084 0.806426" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0665114 0.026389 0.001" pos="-0.0847711 -0.494859 0.788217" quat="0.646342 -0.286274 -0.0968339 -0.700652" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0959349 0.0385152 0.001" pos="-0.186386 -0.454662 0.761478" quat="0.076347 -0.20379 0.124293 -0.968087" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.108514 0.0401657 0.001" pos="0.281218 -0.496863 0.55934" quat="0.855378 0.295129 -0.128285 -0.405919" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0510899 0.0210423 0.001" pos="0.254247 -0.448989 0.58957" quat="0.886168 0.0314922 -0.134745 -0.44222" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0737287 0.0317702 0.001" pos="-0.000513023 -0.518828 0.81712" quat="0.895677 0.0893147 -0.118136 0.41932" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0771455 0.0305656 0.001" pos="0.0353279 -0.838744 0.79012" quat="0.911569 -0.123779 -0.242497 -0.308083" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.101911 0.0410221 0.001" pos="-0.0747819 -0.580847 0.786512" quat="0.691554 0.0744159 -0.256694 0.671061" material="leaf"/>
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
    <body name="avocado" pos="0.0125719 -0.366418 0.550206" quat="0.993832 -0.0633024 0.0910588 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0184066 0.0184066 0.0229084" pos="0 0 -0.0019566" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0165465 0.0165465 0.0222919" pos="0 0 0.00257307" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022865 -0.00213336 0.00104764 0.0437894" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00213336 0.00104764 0.0437894 -0.00853344 0.00419056 0.0647139" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00853344 0.00419056 0.0647139 -0.0192002 0.00942875 0.0856384" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0514936 -0.0803366 0.531416" xyaxes="-0.983236 0.182337 0 0.014001 0.0754992 0.997048" fovy="69.4"/>
  </worldbody>
</mujoco>
