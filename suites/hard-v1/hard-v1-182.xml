<mujoco model="hard-v1-182">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.310807" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.310807 0.0134382 -0.623816 0.451907" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0134382 -0.623816 0.451907 -0.0533385 -0.717163 0.473027" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0533385 -0.717163 0.473027 -0.112441 -0.755552 0.501862" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0533385 -0.717163 0.473027 -0.057008 -0.791784 0.495874" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0134382 -0.623816 0.451907 -0.0942021 -0.701668 0.518174" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0942021 -0.701668 0.518174 -0.138977 -0.780165 0.586864" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0942021 -0.701668 0.518174 -0.136749 -0.785826 0.536986" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.310807 0.102183 -0.54154 0.521223" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.102183 -0.54154 0.521223 0.145212 -0.499574 0.653823" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.145212 -0.499574 0.653823 0.18044 -0.425538 0.711432" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.145212 -0.499574 0.653823 0.180639 -0.436044 0.721152" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.145212 -0.499574 0.653823 0.130992 -0.471833 0.74924" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.102183 -0.54154 0.521223 0.207101 -0.46898 0.649198" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.207101 -0.46898 0.649198 0.32031 -0.395735 0.699951" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.207101 -0.46898 0.649198 0.265398 -0.459345 0.742761" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.207101 -0.46898 0.649198 0.288472 -0.477873 0.731938" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.310807 0.00264607 -0.435459 0.469392" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.00264607 -0.435459 0.469392 -0.00207378 -0.323598 0.524819" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.00207378 -0.323598 0.524819 0.00498572 -0.265798 0.525621" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.00207378 -0.323598 0.524819 -0.037336 -0.266442 0.539004" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.00207378 -0.323598 0.524819 -0.0299418 -0.266096 0.575154" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.00264607 -0.435459 0.469392 0.00704799 -0.342463 0.531708" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.00704799 -0.342463 0.531708 -0.00461465 -0.293623 0.598073" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.00704799 -0.342463 0.531708 -0.00853801 -0.269972 0.540806" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.00704799 -0.342463 0.531708 -0.0140355 -0.295118 0.576948" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.00264607 -0.435459 0.469392 -0.0346527 -0.404021 0.578645" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0346527 -0.404021 0.578645 -0.077133 -0.411695 0.655188" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0346527 -0.404021 0.578645 -0.0265149 -0.375366 0.644698" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.310807 -0.0776953 -0.521736 0.514096" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0776953 -0.521736 0.514096 -0.196045 -0.527741 0.596343" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.196045 -0.527741 0.596343 -0.272854 -0.48216 0.625871" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.196045 -0.527741 0.596343 -0.265335 -0.58003 0.66651" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.196045 -0.527741 0.596343 -0.249767 -0.479084 0.674092" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0776953 -0.521736 0.514096 -0.0868832 -0.530625 0.685753" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0868832 -0.530625 0.685753 -0.131461 -0.547679 0.778255" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0868832 -0.530625 0.685753 -0.0481448 -0.503152 0.791486" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0868832 -0.530625 0.685753 -0.1678 -0.526112 0.787714" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="-0.0776953 -0.521736 0.514096 -0.18713 -0.50956 0.60125" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.18713 -0.50956 0.60125 -0.224547 -0.500526 0.680019" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.18713 -0.50956 0.60125 -0.240748 -0.451027 0.661326" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.18713 -0.50956 0.60125 -0.27359 -0.544161 0.662158" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0736182 -0.521218 0.721959 -0.0206038 -0.380421 0.665952" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0722059 0.0233888 0.001" pos="0.31632 -0.390202 0.729449" quat="0.889181 0.0705966 0.11396 0.437477" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122045 0.0470617 0.001" pos="0.0204432 -0.212763 0.401296" quat="0.56102 -0.492717 0.277225 0.604677" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0768064 0.0280994 0.001" pos="-0.12031 -0.466806 0.827181" quat="0.5659 0.580806 -0.00430842 0.585152" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.114443 0.0465302 0.001" pos="0.0110176 -0.253737 0.621179" quat="0.797994 -0.0904556 0.0465099 0.59402" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0591217 0.0200284 0.001" pos="0.310686 -0.450163 0.68145" quat="0.81953 -0.543912 0.08027 0.161514" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0984379 0.0342269 0.001" pos="-0.0131209 -0.206156 0.511857" quat="0.674383 -0.173406 0.186203 0.693157" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.107824 0.038332 0.001" pos="-0.310025 -0.424178 0.645096" quat="0.297784 -0.183854 -0.282866 0.893034" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0909066 0.03491 0.001" pos="-0.312084 -0.54727 0.725894" quat="0.414196 -0.185024 -0.202814 -0.867798" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0829121 0.0325576 0.001" pos="-0.193225 -0.412668 0.692986" quat="0.780078 0.0827337 -0.141145 0.603913" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.111936 0.0459302 0.001" pos="0.0157991 -0.394977 0.77354" quat="0.825185 0.266355 0.228532 0.442604" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0562708 0.0185874 0.001" pos="0.00704637 -0.231427 0.595139" quat="0.726004 0.274726 -0.326378 0.53937" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.100213 0.0327452 0.001" pos="-0.130597 -0.402632 0.668249" quat="0.0899408 -0.239142 -0.116092 -0.959815" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0557997 0.017046 0.001" pos="-0.288979 -0.538846 0.59058" quat="0.120386 0.317764 0.123917 -0.932297" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0890498 0.0376973 0.001" pos="0.321378 -0.380315 0.713599" quat="0.896877 -0.0593867 0.0578561 0.434439" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117169 0.0370799 0.001" pos="-0.14392 -0.535836 0.873977" quat="0.186216 -0.33165 -0.15415 -0.911905" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0717275 0.025138 0.001" pos="-0.244015 -0.488265 0.731915" quat="0.267158 -0.594609 -0.0809467 -0.753999" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0449678 0.015 0.001" pos="-0.28929 -0.59951 0.64524" quat="0.605207 -0.05315 0.297738 -0.736377" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0634189 0.0196601 0.001" pos="0.206224 -0.45014 0.785811" quat="0.153022 0.413296 -0.156642 0.883874" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0937346 0.0421283 0.001" pos="0.0261375 -0.773828 0.533303" quat="0.905212 0.219895 -0.328324 -0.156335" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.119362 0.0491505 0.001" pos="-0.172821 -0.330076 0.621563" quat="0.307038 0.0706751 0.348702 0.882689" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.090498 0.0320808 0.001" pos="-0.0764403 -0.853719 0.561354" quat="0.824818 0.263552 -0.0969021 -0.490739" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0821934 0.0360488 0.001" pos="-0.199128 -0.4115 0.698658" quat="0.633658 0.449469 0.185136 0.601814" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0612499 0.0198281 0.001" pos="-0.253696 -0.419212 0.602395" quat="0.703473 -0.0491988 0.0996123 0.701985" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0478601 0.015 0.001" pos="-0.290591 -0.579951 0.607912" quat="-0.0539661 0.31934 -0.582922 -0.745193" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0851623 0.0342424 0.001" pos="-0.18642 -0.697468 0.493904" quat="0.25437 0.0329916 0.155403 0.953969" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114906 0.0437101 0.001" pos="0.0746976 -0.466157 0.771072" quat="0.93438 -0.315826 0.0292427 0.162274" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.111281 0.0408444 0.001" pos="0.0824137 -0.316089 0.686776" quat="0.917884 0.0455127 -0.386489 -0.0777472" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117513 0.0378565 0.001" pos="-0.000732136 -0.468627 0.763312" quat="0.0369852 0.0400849 -0.497182 0.86593" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0929944 0.0340877 0.001" pos="-0.187982 -0.579817 0.743571" quat="0.815545 -0.0646064 -0.323096 -0.475732" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111835 0.043877 0.001" pos="-0.187273 -0.342038 0.648386" quat="0.7764 0.270013 0.200428 0.533033" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0901422 0.0323764 0.001" pos="-0.0382054 -0.362774 0.659971" quat="0.429674 -0.372637 -0.219985 -0.792546" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.101355 0.0348394 0.001" pos="-0.0753842 -0.211199 0.469605" quat="0.131624 -0.37743 -0.455917 0.795211" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117466 0.0448786 0.001" pos="-0.299656 -0.482415 0.776417" quat="0.61094 0.168425 -0.558324 0.535407" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.048462 0.019157 0.001" pos="-0.260121 -0.57827 0.71269" quat="0.658149 -0.399105 -0.268262 -0.579301" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.083539 0.0340882 0.001" pos="0.0222232 -0.568965 0.810444" quat="0.898148 -0.229348 -0.01815 -0.3747" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.084186 0.0325236 0.001" pos="0.216405 -0.42937 0.714964" quat="0.920339 -0.204472 -0.179028 0.281275" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0526565 0.0219053 0.001" pos="0.0413046 -0.224255 0.542574" quat="0.9225 -0.131699 -0.0651227 0.356943" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0748088 0.0335461 0.001" pos="-0.0982738 -0.857549 0.570049" quat="0.849276 0.00576963 0.0971133 -0.518909" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.069382 0.0293666 0.001" pos="0.336031 -0.515737 0.678229" quat="0.919047 0.205552 0.164391 -0.293389" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0655187 0.0275177 0.001" pos="-0.239626 -0.507278 0.756576" quat="0.0489816 -0.227113 -0.316634 0.919654" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0974541 0.034662 0.001" pos="0.0316879 -0.50679 0.692934" quat="0.0792092 -0.0582416 -0.269022 -0.958103" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.111306 0.039145 0.001" pos="0.0367186 -0.859221 0.448787" quat="0.80329 0.47432 0.0134854 -0.35995" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0727567 0.0258137 0.001" pos="-0.301688 -0.542727 0.650321" quat="0.216525 0.131866 -0.709824 -0.657175" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.078891 0.0283276 0.001" pos="0.0389562 -0.471672 0.776061" quat="0.911951 -0.363575 0.0144843 0.189603" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0750379 0.025207 0.001" pos="0.0538415 -0.511883 0.738937" quat="0.193547 -0.0892081 -0.167194 -0.962615" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0781734 0.0292406 0.001" pos="-0.246834 -0.450502 0.542683" quat="0.454812 -0.383015 0.0648353 0.8014" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.107448 0.0346817 0.001" pos="-0.181493 -0.597715 0.730897" quat="0.783053 0.165773 -0.444869 -0.401794" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0893 0.0325111 0.001" pos="0.325921 -0.310071 0.64631" quat="0.561374 -0.496996 -0.142215 0.646243" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118727 0.0481918 0.001" pos="0.246105 -0.459419 0.822891" quat="0.85226 0.13846 -0.499936 -0.0674201" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0716077 0.0262705 0.001" pos="0.0138692 -0.232247 0.589828" quat="0.660788 0.361771 -0.225548 0.617745" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.105217 0.0469223 0.001" pos="-0.109062 -0.582954 0.847345" quat="0.192189 -0.495248 0.313862 -0.786946" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.108389 0.0337397 0.001" pos="-0.101919 -0.501145 0.884077" quat="0.853442 -0.0941224 -0.508557 0.0644023" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.07582 0.0265454 0.001" pos="-0.089991 -0.261435 0.54603" quat="0.160538 0.0432452 -0.000533375 0.986082" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.053092 0.0161967 0.001" pos="0.297438 -0.346214 0.6688" quat="0.707751 0.0780008 0.283194 0.6425" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0450082 0.0166461 0.001" pos="0.12484 -0.526288 0.76704" quat="0.643274 -0.134645 -0.257632 -0.708304" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.047478 0.015 0.001" pos="-0.268908 -0.422865 0.613245" quat="0.6619 0.253485 0.366521 0.602741" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0880359 0.0332047 0.001" pos="-0.223249 -0.50127 0.772138" quat="0.206237 -0.109752 -0.34069 0.910687" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.120078 0.05 0.001" pos="-0.293367 -0.493478 0.753196" quat="0.0914891 0.570249 0.361428 0.731994" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0522408 0.0204719 0.001" pos="-0.121222 -0.486729 0.79502" quat="0.705762 0.119946 -0.253186 0.6507" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0843613 0.0272035 0.001" pos="-0.227897 -0.770995 0.556707" quat="0.0716061 0.0540731 0.528624 -0.844101" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0585708 0.0218962 0.001" pos="-0.0307486 -0.457726 0.679793" quat="0.827022 0.253862 -0.428045 -0.261468" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0996986 0.0404468 0.001" pos="-0.252685 -0.567022 0.768918" quat="0.751198 0.0367584 -0.649034 -0.114478" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.10359 0.045769 0.001" pos="0.374252 -0.502143 0.659894" quat="0.946353 0.172648 0.223975 -0.156347" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.085023 0.0303255 0.001" pos="-0.167108 -0.448294 0.712177" quat="0.82199 -0.225657 -0.519194 0.0620465" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0781529 0.0303894 0.001" pos="0.0438953 -0.456377 0.730834" quat="0.0923846 0.077757 0.492738 0.861759" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0766403 0.028833 0.001" pos="-0.125889 -0.823555 0.547007" quat="0.260715 -0.236908 -0.253215 -0.900991" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0492264 0.0152171 0.001" pos="-0.254647 -0.599859 0.653034" quat="0.690063 -0.101593 0.0439045 -0.715237" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0618911 0.0194298 0.001" pos="-0.109119 -0.506953 0.836251" quat="0.155365 -0.297021 -0.387203 -0.858903" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0577546 0.0220123 0.001" pos="-0.103624 -0.472734 0.827403" quat="0.19927 0.2811 0.080658 0.935291" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.100234 0.0432564 0.001" pos="-0.28614 -0.656707 0.648865" quat="0.65196 -0.0924272 0.179179 -0.730959" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112032 0.0392569 0.001" pos="0.0671685 -0.221496 0.631013" quat="0.800239 0.465152 -0.124492 0.357426" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0680996 0.0295732 0.001" pos="-0.0700881 -0.220984 0.521861" quat="0.475458 -0.0942982 0.43463 0.759041" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.103658 0.0459925 0.001" pos="-0.101099 -0.301082 0.681836" quat="0.615335 0.0354685 -0.194485 0.763073" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.119328 0.0440325 0.001" pos="0.18505 -0.371173 0.78601" quat="0.410214 0.339749 -0.0154433 0.846201" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0953978 0.0341301 0.001" pos="-0.325334 -0.436294 0.540257" quat="0.0842718 -0.505187 -0.27549 0.813504" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0958245 0.0310643 0.001" pos="-0.185494 -0.406409 0.723596" quat="0.803113 -0.17664 -0.344427 0.452966" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.109004 0.0487982 0.001" pos="-0.166227 -0.83922 0.530485" quat="0.21949 -0.106947 -0.170704 -0.954592" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.08717 0.031369 0.001" pos="0.0240333 -0.225187 0.433824" quat="0.768567 0.0501951 0.598844 0.21948" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0738336 0.0290113 0.001" pos="-0.301629 -0.583959 0.585136" quat="0.141112 0.304714 -0.0915471 -0.937473" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0997088 0.0425682 0.001" pos="-0.208821 -0.443095 0.771095" quat="0.7989 0.0184795 -0.598383 0.0579123" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.113716 0.0430654 0.001" pos="-0.202961 -0.446171 0.78168" quat="0.736871 0.303952 -0.542053 0.266106" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0751695 0.0310086 0.001" pos="-0.268368 -0.56466 0.679696" quat="0.475768 -0.0778897 -0.441631 -0.756664" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.11745 0.044576 0.001" pos="0.216191 -0.358912 0.813719" quat="0.54014 0.149981 -0.279469 0.77952" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.124873 0.0438229 0.001" pos="0.231261 -0.459412 0.836419" quat="0.826781 -0.0117698 -0.542304 -0.148998" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0422534 0.016575 0.001" pos="-0.248666 -0.448614 0.678862" quat="0.537364 -0.0246357 -0.0198244 0.842757" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0948602 0.0348956 0.001" pos="0.0580644 -0.220852 0.55395" quat="0.874589 -0.0206109 0.0886671 0.476244" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0828467 0.0368556 0.001" pos="-0.288531 -0.404753 0.627037" quat="0.527664 -0.06864 0.301283 0.791257" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0629019 0.0239555 0.001" pos="-0.104738 -0.846873 0.500693" quat="0.833564 -0.103101 0.332507 -0.428929" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.083736 0.0365097 0.001" pos="-0.329889 -0.618443 0.605688" quat="0.138134 0.357007 -0.257775 -0.88714" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0772074 0.0346554 0.001" pos="-0.231267 -0.587165 0.765445" quat="0.35651 0.100458 0.0110543 -0.928809" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0726642 0.0303334 0.001" pos="-0.19402 -0.401306 0.716366" quat="0.650007 0.586521 -0.0492154 0.480689" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0992716 0.03341 0.001" pos="0.294993 -0.581732 0.699906" quat="0.817723 0.0441925 -0.036247 -0.572768" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.04259 0.015 0.001" pos="0.218627 -0.476891 0.716032" quat="0.949719 -0.206527 -0.142155 -0.187543" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0816023 0.0258875 0.001" pos="0.0264827 -0.20917 0.530032" quat="0.857574 0.0929571 0.0680341 0.501296" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0958567 0.0424804 0.001" pos="0.00369208 -0.19598 0.530618" quat="0.710236 -0.274812 0.0440291 0.64661" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0798613 0.031818 0.001" pos="0.254039 -0.387359 0.751178" quat="0.685424 0.15263 -0.506462 0.500394" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0616561 0.0207186 0.001" pos="0.329595 -0.48069 0.711802" quat="0.939432 0.287741 0.0845487 -0.165903" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.093842 0.041088 0.001" pos="-0.270635 -0.373169 0.595347" quat="0.518487 -0.263151 0.123202 0.804204" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0521566 0.0234465 0.001" pos="0.281847 -0.534394 0.767597" quat="0.671316 0.00242957 -0.397743 -0.625403" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0794283 0.0323969 0.001" pos="0.189817 -0.363128 0.666534" quat="0.712885 0.2569 0.491917 0.428737" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.057784 0.0215495 0.001" pos="-0.115426 -0.609279 0.725444" quat="0.636957 -0.139614 0.13074 -0.746793" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.1231 0.05 0.001" pos="0.107277 -0.230991 0.450692" quat="0.896032 -0.273316 0.218482 0.273296" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.125944 -0.310709 0.3" quat="0.953075 0 0 -0.302734" material="board"/>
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
    <body name="avocado" pos="-0.0159439 -0.350709 0.561627" quat="0.997957 0.0638305 -0.00269906 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196933 0.0196933 0.0242863" pos="0 0 -0.00107659" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186197 0.0186197 0.0239471" pos="0 0 0.00141579" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0233629 -0.000454183 -0.00179754 0.0513365" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000454183 -0.00179754 0.0513365 -0.00181673 -0.00719016 0.07931" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00181673 -0.00719016 0.07931 -0.00408765 -0.0161779 0.107284" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.012195 -0.0369283 0.584196" xyaxes="-0.999929 0.0119465 0 -0.000856971 -0.0717287 0.997424" fovy="69.4"/>
  </worldbody>
</mujoco>
