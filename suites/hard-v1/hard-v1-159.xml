<mujoco model="hard-v1-159">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.270597" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.270597 -0.0776769 -0.527453 0.508491" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0776769 -0.527453 0.508491 -0.157467 -0.592032 0.640355" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.157467 -0.592032 0.640355 -0.189282 -0.66295 0.736418" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.157467 -0.592032 0.640355 -0.250902 -0.616683 0.705793" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0776769 -0.527453 0.508491 -0.229112 -0.46029 0.614571" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.229112 -0.46029 0.614571 -0.363963 -0.432948 0.6417" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.229112 -0.46029 0.614571 -0.283647 -0.387151 0.694253" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.229112 -0.46029 0.614571 -0.317079 -0.378585 0.668707" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0776769 -0.527453 0.508491 -0.225688 -0.561897 0.602653" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.225688 -0.561897 0.602653 -0.302676 -0.614954 0.710534" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.225688 -0.561897 0.602653 -0.300125 -0.547113 0.697219" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.270597 0.00926756 -0.644136 0.50643" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.00926756 -0.644136 0.50643 -0.0770023 -0.726568 0.634482" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0770023 -0.726568 0.634482 -0.155534 -0.728167 0.716863" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0770023 -0.726568 0.634482 -0.111352 -0.754417 0.748372" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0770023 -0.726568 0.634482 -0.155395 -0.797003 0.698829" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.00926756 -0.644136 0.50643 -0.0447817 -0.791007 0.633604" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0447817 -0.791007 0.633604 -0.0831659 -0.841007 0.75515" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0447817 -0.791007 0.633604 -0.135098 -0.863187 0.710235" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.270597 0.0754582 -0.513091 0.417319" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0754582 -0.513091 0.417319 0.173172 -0.470466 0.46048" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.173172 -0.470466 0.46048 0.243757 -0.464518 0.478395" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.173172 -0.470466 0.46048 0.217466 -0.449753 0.510225" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.173172 -0.470466 0.46048 0.235442 -0.421174 0.459856" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0754582 -0.513091 0.417319 0.0867337 -0.488979 0.540728" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0867337 -0.488979 0.540728 0.0764899 -0.456105 0.623754" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0867337 -0.488979 0.540728 0.122569 -0.496155 0.629812" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0867337 -0.488979 0.540728 0.0643984 -0.4463 0.627495" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0754582 -0.513091 0.417319 0.123126 -0.574808 0.515816" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.123126 -0.574808 0.515816 0.175253 -0.64638 0.556485" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.123126 -0.574808 0.515816 0.160686 -0.633359 0.546444" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.123126 -0.574808 0.515816 0.173266 -0.576714 0.57438" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.270597 -0.00887591 -0.461241 0.44976" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.00887591 -0.461241 0.44976 -0.0754997 -0.389905 0.541391" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0754997 -0.389905 0.541391 -0.0898576 -0.313946 0.593262" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0754997 -0.389905 0.541391 -0.081795 -0.347253 0.627201" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0754997 -0.389905 0.541391 -0.0989672 -0.357106 0.637004" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.00887591 -0.461241 0.44976 -0.0303884 -0.347201 0.529338" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0303884 -0.347201 0.529338 -0.0456842 -0.294656 0.603163" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0303884 -0.347201 0.529338 -0.039706 -0.265427 0.549067" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0303884 -0.347201 0.529338 -0.0589076 -0.300577 0.608521" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.00887591 -0.461241 0.44976 -0.0531424 -0.376055 0.512817" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.0531424 -0.376055 0.512817 -0.106887 -0.336983 0.547768" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="-0.0531424 -0.376055 0.512817 -0.0889026 -0.31386 0.516301" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.0531424 -0.376055 0.512817 -0.10658 -0.347109 0.549998" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.01 -0.5 0.270597 0.021186 -0.356607 0.68357" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0527485 0.0189379 0.001" pos="0.121139 -0.40659 0.622915" quat="0.872162 -0.254432 -0.145447 0.391718" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0761221 0.0342301 0.001" pos="-0.0832029 -0.217827 0.579101" quat="0.543538 -0.266935 -0.091249 0.79056" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0826529 0.0251257 0.001" pos="-0.189057 -0.700027 0.7487" quat="0.264095 -0.100803 -0.577699 0.765739" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0974389 0.0298666 0.001" pos="-0.00476361 -0.352992 0.683134" quat="0.613837 -0.540405 -0.211418 -0.535229" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.111841 0.0486145 0.001" pos="0.0279069 -0.423466 0.655773" quat="0.214467 0.4013 0.211757 0.86494" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0692345 0.0273155 0.001" pos="-0.34694 -0.561593 0.654299" quat="0.181968 -0.047812 0.0219311 0.981896" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0786014 0.0325898 0.001" pos="-0.365475 -0.411201 0.736384" quat="0.322972 -0.325495 -0.360009 -0.812487" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.107852 0.0430241 0.001" pos="0.270188 -0.648531 0.492853" quat="0.892182 0.386876 0.180515 -0.147487" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0944016 0.0317256 0.001" pos="-0.120511 -0.900111 0.709802" quat="0.766104 0.269292 -0.250699 -0.526988" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0634784 0.0263458 0.001" pos="-0.140311 -0.387646 0.65182" quat="0.119202 -0.326183 0.331735 -0.877124" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.101726 0.038588 0.001" pos="-0.171853 -0.929935 0.628114" quat="0.368037 0.381474 -0.0626805 -0.845635" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.112974 0.0376972 0.001" pos="-0.0488353 -0.192393 0.549575" quat="0.649566 -0.283041 -0.108713 0.697233" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0960773 0.0414582 0.001" pos="-0.188487 -0.330136 0.516609" quat="0.0131695 0.011381 0.329906 0.943853" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.114565 0.0409767 0.001" pos="-0.199927 -0.40502 0.606944" quat="0.300818 -0.224642 -0.0689194 -0.924281" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0865894 0.0334445 0.001" pos="0.131779 -0.73681 0.545302" quat="0.535799 0.05683 0.00714365 -0.842401" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.048596 0.0171551 0.001" pos="-0.325027 -0.443178 0.672136" quat="0.217668 -0.237846 -0.0332201 -0.946016" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0945543 0.0370876 0.001" pos="-0.0767545 -0.857197 0.763912" quat="0.589405 -0.557228 0.333762 -0.480314" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0473984 0.0210398 0.001" pos="-0.335862 -0.569625 0.737692" quat="0.357233 0.326299 0.174206 0.857651" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0467886 0.0201837 0.001" pos="0.165301 -0.69986 0.527182" quat="0.575001 0.298064 0.0175328 -0.761725" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.11484 0.047918 0.001" pos="0.0270159 -0.413971 0.645042" quat="0.252931 0.403955 0.200342 0.855984" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.111306 0.0400371 0.001" pos="0.0597228 -0.211381 0.586462" quat="0.931997 0.135527 -0.128702 0.310563" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0830694 0.0339397 0.001" pos="-0.274981 -0.628009 0.721942" quat="0.0480827 0.0929131 0.158678 0.981772" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0609017 0.026854 0.001" pos="0.223262 -0.672108 0.504623" quat="0.904476 -0.0765112 0.385185 -0.16644" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.104674 0.0380216 0.001" pos="-0.12444 -0.869136 0.730666" quat="0.578273 -0.30371 0.368303 -0.661599" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0601376 0.0184606 0.001" pos="-0.140329 -0.65695 0.793104" quat="0.893163 0.167379 -0.399912 0.119642" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0858234 0.0379991 0.001" pos="0.145677 -0.39339 0.64928" quat="0.923864 -0.208525 -0.199234 0.251592" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0893143 0.0270896 0.001" pos="-0.275807 -0.5573 0.785083" quat="0.57995 0.488684 -0.232703 0.608848" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.104512 0.0334021 0.001" pos="-0.142973 -0.907919 0.661057" quat="0.663475 0.312916 -0.0962628 -0.672769" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0684861 0.024348 0.001" pos="-0.27966 -0.54487 0.715109" quat="0.453153 0.168193 0.0556545 0.873651" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112135 0.0364154 0.001" pos="-0.332045 -0.436638 0.656785" quat="0.52633 0.117689 0.27809 0.794854" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0478882 0.0182879 0.001" pos="-0.0178083 -0.258007 0.597111" quat="0.841648 0.271529 0.107022 0.454365" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0811143 0.0336971 0.001" pos="-0.307054 -0.553462 0.671258" quat="0.281478 -0.212098 -0.249568 0.901942" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.123174 0.048517 0.001" pos="0.233733 -0.527448 0.557569" quat="0.93212 0.329626 0.0276527 -0.147426" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.107166 0.034234 0.001" pos="-0.0690731 -0.329928 0.652183" quat="0.692181 0.28902 -0.530876 0.394364" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0882553 0.0296544 0.001" pos="-0.125725 -0.282426 0.4251" quat="0.234009 -0.516657 0.0767837 0.820006" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.070588 0.0255468 0.001" pos="-0.406948 -0.482511 0.68954" quat="0.146779 -0.426164 0.379365 -0.808036" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0647358 0.0250443 0.001" pos="-0.294481 -0.324063 0.650243" quat="0.586094 -0.252491 0.0791209 0.765821" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.114949 0.0439968 0.001" pos="0.00949339 -0.346387 0.707475" quat="0.715305 -0.445738 -0.293014 -0.45144" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.041846 0.015 0.001" pos="-0.133167 -0.833403 0.73641" quat="0.740346 -0.383931 -0.175121 -0.523275" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0756136 0.0305405 0.001" pos="-0.0110114 -0.285261 0.610947" quat="0.927343 -0.249662 -0.205649 0.188182" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0436602 0.015 0.001" pos="-0.288163 -0.49277 0.69326" quat="0.531021 0.45064 0.32626 0.639136" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0423965 0.0184008 0.001" pos="-0.268646 -0.665045 0.68477" quat="0.498377 0.230511 -0.0790662 -0.832006" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0551334 0.0211074 0.001" pos="0.0789343 -0.495442 0.671619" quat="0.76723 0.0150077 -0.492787 -0.410236" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0589368 0.0241728 0.001" pos="-0.0222469 -0.221644 0.492103" quat="0.784791 -0.046594 0.466815 0.404988" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.108305 0.0389795 0.001" pos="-0.13701 -0.750717 0.675384" quat="0.71302 0.396352 -0.158836 -0.556129" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0590742 0.0179762 0.001" pos="-0.219843 -0.712593 0.683565" quat="0.137178 -0.21702 0.121637 0.958796" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.092232 0.0363844 0.001" pos="-0.138349 -0.422968 0.665549" quat="0.192149 -0.436459 0.308692 -0.822977" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0402035 0.015 0.001" pos="-0.116253 -0.809401 0.747989" quat="0.673639 -0.0426467 0.0517515 -0.736012" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.114546 0.0493158 0.001" pos="-0.0711492 -0.964575 0.721176" quat="0.800755 0.144538 -0.238213 -0.530241" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0845638 0.0295828 0.001" pos="-0.289543 -0.698935 0.668859" quat="0.531801 0.0606971 0.230403 -0.812661" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0496001 0.0191111 0.001" pos="-0.337046 -0.578187 0.66299" quat="0.162711 -0.0207959 0.360943 0.918049" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0669548 0.0284436 0.001" pos="-0.308879 -0.430131 0.754462" quat="0.56274 -0.0404965 -0.692439 -0.44968" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.115489 0.0441072 0.001" pos="0.198188 -0.433192 0.65334" quat="0.864561 -0.461175 -0.198776 0.0184194" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105452 0.0333593 0.001" pos="0.210761 -0.567942 0.60045" quat="0.930733 0.165832 -0.00104566 -0.325936" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.061993 0.0270625 0.001" pos="-0.292724 -0.66341 0.663225" quat="0.383028 0.244176 0.118495 -0.882964" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.052952 0.0221186 0.001" pos="-0.0627384 -0.273341 0.549656" quat="0.725961 0.315383 -0.0839516 0.605364" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0613865 0.0214021 0.001" pos="-0.118843 -0.292913 0.503203" quat="0.575467 -0.0361962 0.381322 0.72258" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116211 0.0473287 0.001" pos="-0.336373 -0.66493 0.742182" quat="0.592932 -0.101504 -0.154814 -0.783685" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.122784 0.0469422 0.001" pos="0.321387 -0.576332 0.457049" quat="0.881553 -0.0676252 0.122458 -0.450883" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0574023 0.0182699 0.001" pos="0.286785 -0.502602 0.434346" quat="0.892726 0.0138115 0.336106 -0.299805" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.109666 0.0383335 0.001" pos="0.158257 -0.675607 0.672271" quat="0.587024 -0.322066 -0.524427 -0.525978" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0410569 0.015 0.001" pos="-0.238348 -0.686281 0.722617" quat="0.155734 0.195184 -0.343987 -0.905165" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0450333 0.0196755 0.001" pos="-0.160909 -0.773074 0.671419" quat="0.433857 -0.0449638 0.318905 -0.841455" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0878112 0.0350746 0.001" pos="-0.01899 -0.204801 0.468659" quat="0.762565 -0.13872 0.428301 0.464553" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.095705 0.0320587 0.001" pos="-0.366962 -0.337306 0.611883" quat="0.572193 -0.110317 0.0271264 0.812213" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107186 0.0397917 0.001" pos="-0.0375714 -0.501869 0.651775" quat="0.198218 -0.171325 0.0554642 -0.963473" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113748 0.0445181 0.001" pos="-0.279486 -0.742479 0.690846" quat="0.25308 0.291683 -0.309022 -0.869124" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111038 0.0383513 0.001" pos="-0.423152 -0.607228 0.674318" quat="0.115836 -0.0930019 0.624991 0.766368" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0989711 0.032588 0.001" pos="-0.402669 -0.581991 0.677038" quat="0.0892179 -0.124127 -0.271237 0.950296" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0468377 0.0200041 0.001" pos="-0.0348091 -0.827132 0.7866" quat="0.921724 0.133081 -0.33758 0.136943" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0821641 0.0299821 0.001" pos="0.255703 -0.622557 0.54006" quat="0.938209 -0.342506 0.00981785 0.0485495" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.116635 0.0434975 0.001" pos="0.261724 -0.487037 0.542142" quat="0.899507 -0.205517 0.0283453 0.384508" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0485834 0.0165114 0.001" pos="-0.0572967 -0.383362 0.677217" quat="0.889473 -0.191106 -0.292156 -0.294893" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0640486 0.0243958 0.001" pos="-0.146862 -0.824626 0.740735" quat="0.52282 -0.0452577 0.164689 -0.835158" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0592508 0.0208565 0.001" pos="-0.355155 -0.596203 0.688556" quat="0.308647 -0.184846 0.611206 -0.704979" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0959458 0.0426446 0.001" pos="-0.0750202 -0.271787 0.421598" quat="0.511764 -0.506236 0.156584 0.676243" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.112426 0.0346556 0.001" pos="0.267363 -0.597956 0.499894" quat="0.957172 -0.258491 0.117794 0.0559333" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.047668 0.0150898 0.001" pos="-0.0455232 -0.307093 0.476688" quat="0.762521 0.293754 0.501309 0.284534" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118319 0.0474735 0.001" pos="-0.374508 -0.443817 0.74933" quat="0.255933 -0.354141 -0.190267 -0.879137" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0639396 0.0239855 0.001" pos="0.24062 -0.520862 0.501648" quat="0.874444 0.20124 -0.22836 -0.37776" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0856427 0.0317837 0.001" pos="-0.0839531 -0.931882 0.719791" quat="0.67538 -0.089308 0.203176 -0.703282" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0979481 0.034192 0.001" pos="-0.226802 -0.578103 0.796256" quat="0.668651 0.215603 -0.588255 0.400471" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0697948 0.0226366 0.001" pos="0.0225473 -0.294348 0.653507" quat="0.889885 -0.332322 -0.293432 -0.107541" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.101202 0.0382859 0.001" pos="-0.0429844 -0.771438 0.839106" quat="0.620428 0.536622 -0.0943601 0.564094" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120308 0.05 0.001" pos="-0.00317191 -0.77736 0.836585" quat="0.871457 -0.134783 -0.437808 0.175272" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.110392 0.0344333 0.001" pos="-0.297023 -0.728435 0.672511" quat="0.54778 0.126612 0.0514966 -0.825381" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117503 0.0427595 0.001" pos="0.207736 -0.734779 0.463278" quat="0.765362 -0.191828 0.535161 -0.301706" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.115536 0.0471867 0.001" pos="0.111014 -0.60743 0.680379" quat="0.415556 -0.339801 -0.490397 -0.686556" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.109005 0.0490057 0.001" pos="0.00656648 -0.259741 0.556433" quat="0.923976 0.117109 0.120786 0.34346" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.062438 0.0203859 0.001" pos="-0.326859 -0.450189 0.671984" quat="0.198884 -0.0657405 -0.267294 -0.940573" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0467863 0.0193214 0.001" pos="-0.0936993 -0.390312 0.669884" quat="0.449143 -0.449373 0.00358929 -0.772219" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0668415 0.0270476 0.001" pos="-0.172825 -0.606681 0.783926" quat="0.584808 0.457526 -0.271237 0.612454" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.119364 0.05 0.001" pos="-0.207067 -0.666671 0.748018" quat="0.287799 0.176329 0.220729 0.915073" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0999964 0.0448969 0.001" pos="-0.387008 -0.401851 0.589903" quat="-0.0366838 -0.280575 -0.147002 0.947799" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0504493 0.0155483 0.001" pos="-0.133032 -0.325779 0.497764" quat="0.246576 -0.359676 0.00158748 0.899906" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0935083 0.0393618 0.001" pos="0.277585 -0.405463 0.437211" quat="0.84715 -0.384346 0.123221 0.345588" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0564103 0.021312 0.001" pos="0.136526 -0.667874 0.604101" quat="0.449785 -0.358506 -0.286973 -0.766038" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.101122 0.0321931 0.001" pos="0.301825 -0.550932 0.529824" quat="0.756612 -0.421391 -0.0143428 -0.499763" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0949707 0.0295984 0.001" pos="0.154493 -0.667197 0.654666" quat="-0.120206 -0.654101 0.343561 -0.663075" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0444615 0.015 0.001" pos="-0.0914868 -0.309812 0.592518" quat="0.604379 0.498943 -0.100149 0.612986" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.057676 0.0188009 0.001" pos="-0.171494 -0.350543 0.517372" quat="0.100216 0.213239 0.019169 -0.971658" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.101271 0.0364936 0.001" pos="-0.39635 -0.457302 0.541465" quat="0.212575 0.406529 0.261404 -0.849243" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0801194 0.0315753 0.001" pos="-0.339425 -0.398938 0.61585" quat="0.184472 -0.165175 0.241692 0.938228" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0604266 0.0247978 0.001" pos="-0.220041 -0.76538 0.690167" quat="0.177715 0.0197498 0.24656 0.952489" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0633913 0.0244426 0.001" pos="-0.332435 -0.45266 0.677161" quat="0.211111 -0.247825 -0.00858078 -0.945485" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0894338 0.0358881 0.001" pos="0.00534052 -0.320312 0.688453" quat="0.869369 -0.227596 -0.385333 -0.209563" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0530505 0.0172611 0.001" pos="-0.0824482 -0.775335 0.698763" quat="0.714385 -0.273836 -0.249516 -0.59364" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0762359 0.0232143 0.001" pos="-0.0715084 -0.243087 0.568964" quat="0.752203 0.153999 -0.265016 0.583302" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0905031 0.0342465 0.001" pos="-0.220745 -0.754221 0.693867" quat="0.58539 0.0905918 0.224753 -0.773691" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.113387 0.05 0.001" pos="-0.120311 -0.267096 0.4011" quat="0.464169 -0.401859 0.356845 0.704073" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.052343 0.0168936 0.001" pos="-0.0186871 -0.321715 0.654797" quat="0.873626 0.13161 -0.462227 -0.0761775" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0944568 0.0368743 0.001" pos="-0.325085 -0.391538 0.581895" quat="0.134706 -0.330646 -0.325991 0.875361" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0618233 0.0215921 0.001" pos="-0.244907 -0.662212 0.665986" quat="0.774502 -0.160556 0.0478448 -0.609982" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0486792 0.0156713 0.001" pos="-0.305441 -0.557862 0.72755" quat="0.591827 -0.00705025 -0.535962 0.602026" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.101313 0.0310584 0.001" pos="0.113955 -0.73637 0.591375" quat="0.496835 -0.0102268 -0.301546 -0.813708" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0937797 0.0341805 0.001" pos="-0.354616 -0.366096 0.620844" quat="0.0735192 -0.310144 -0.423193 0.848124" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0818913 0.0363485 0.001" pos="-0.103259 -0.951677 0.733554" quat="0.782759 -0.227128 0.0143376 -0.579219" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0916578 0.0398291 0.001" pos="0.124695 -0.711991 0.619693" quat="0.291282 -0.437206 0.192088 -0.82892" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0995201 0.0385903 0.001" pos="0.240188 -0.595018 0.615314" quat="0.887239 -0.28178 -0.365157 0.00820796" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.107006 0.0399892 0.001" pos="0.288437 -0.369928 0.541179" quat="0.81677 0.126471 -0.235875 0.511131" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0526436 0.0235205 0.001" pos="-0.199896 -0.626959 0.7927" quat="0.341887 0.551959 0.0109298 0.760484" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0534646 0.0205153 0.001" pos="-0.092536 -0.260299 0.55081" quat="0.691026 -0.054055 0.401842 0.598401" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.108996 0.0386112 0.001" pos="-0.263085 -0.451716 0.767236" quat="0.805593 0.0194978 -0.338713 0.48571" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.102866 0.0403389 0.001" pos="-0.388973 -0.578806 0.63377" quat="0.0585162 0.204185 -0.317762 -0.924073" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0770739 0.0249009 0.001" pos="-0.371589 -0.53204 0.646143" quat="0.120554 -0.1935 0.117627 0.966534" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.074242 0.0273476 0.001" pos="-0.126035 -0.775418 0.783069" quat="0.698269 -0.385722 -0.279478 -0.534352" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0477467 0.0160877 0.001" pos="-0.208032 -0.767219 0.701452" quat="0.218581 0.00188187 -0.210491 0.952844" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0590703 0.0217868 0.001" pos="-0.0389296 -0.2652 0.574597" quat="0.765808 -0.503553 -0.106659 0.385482" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0518012 0.0206277 0.001" pos="-0.113062 -0.688918 0.748956" quat="0.488601 0.423254 0.16576 0.744747" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0852234 0.0289626 0.001" pos="-0.223888 -0.334657 0.629885" quat="0.75295 0.276342 0.312767 0.5088" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0885518 0.035479 0.001" pos="-0.233224 -0.784262 0.678996" quat="0.32114 0.124023 0.193785 -0.918659" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0896812 -0.31457 0.3" quat="0.946065 0 0 -0.323977" material="board"/>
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
    <body name="avocado" pos="0.0203188 -0.35457 0.584765" quat="0.999661 -0.0235293 -0.0111222 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202438 0.0202438 0.0193163" pos="0 0 -0.00635263" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138097 0.0138097 0.0173148" pos="0 0 0.00835415" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0236689 0.000340327 -0.000742577 0.0486313" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000340327 -0.000742577 0.0486313 0.00136131 -0.00297031 0.0735937" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00136131 -0.00297031 0.0735937 0.00306294 -0.00668319 0.0985561" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0172127 -0.0124012 0.591432" xyaxes="-0.994038 -0.109033 0 0.0021115 -0.0192502 0.999812" fovy="69.4"/>
  </worldbody>
</mujoco>
