<mujoco model="hard-v1-108">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.279361" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.279361 -0.0689855 -0.454178 0.460604" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0689855 -0.454178 0.460604 -0.126672 -0.344692 0.535082" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.126672 -0.344692 0.535082 -0.133688 -0.282446 0.582202" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.126672 -0.344692 0.535082 -0.172686 -0.299425 0.615206" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.126672 -0.344692 0.535082 -0.128809 -0.280098 0.555637" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0689855 -0.454178 0.460604 -0.106358 -0.338549 0.548507" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.106358 -0.338549 0.548507 -0.0988933 -0.279417 0.590275" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.106358 -0.338549 0.548507 -0.170052 -0.290553 0.591616" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.279361 -0.10881 -0.600263 0.525375" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.10881 -0.600263 0.525375 -0.117228 -0.643692 0.706356" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.117228 -0.643692 0.706356 -0.16786 -0.724792 0.809968" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.117228 -0.643692 0.706356 -0.0944227 -0.640196 0.846606" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.10881 -0.600263 0.525375 -0.157384 -0.60831 0.707266" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.157384 -0.60831 0.707266 -0.214 -0.645973 0.812701" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.157384 -0.60831 0.707266 -0.235564 -0.607542 0.792232" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.157384 -0.60831 0.707266 -0.147084 -0.568304 0.839196" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.10881 -0.600263 0.525375 -0.135273 -0.670424 0.692302" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.135273 -0.670424 0.692302 -0.129072 -0.726136 0.807463" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.135273 -0.670424 0.692302 -0.201074 -0.719787 0.776933" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.135273 -0.670424 0.692302 -0.194342 -0.743119 0.788399" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.279361 0.0456254 -0.670883 0.481058" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0456254 -0.670883 0.481058 0.0688188 -0.749512 0.647621" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0688188 -0.749512 0.647621 0.0503711 -0.786639 0.761932" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0688188 -0.749512 0.647621 0.114191 -0.774788 0.760106" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0688188 -0.749512 0.647621 0.0584412 -0.861175 0.736273" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="0.0456254 -0.670883 0.481058 0.132053 -0.740684 0.624121" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.132053 -0.740684 0.624121 0.130964 -0.805697 0.722374" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.132053 -0.740684 0.624121 0.181885 -0.753303 0.750888" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0456254 -0.670883 0.481058 0.15752 -0.777761 0.537239" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.15752 -0.777761 0.537239 0.215302 -0.879815 0.56241" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.15752 -0.777761 0.537239 0.249206 -0.799483 0.583695" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.279361 0.0863652 -0.568199 0.465006" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.0863652 -0.568199 0.465006 0.142772 -0.638144 0.584656" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.142772 -0.638144 0.584656 0.163023 -0.63712 0.69194" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.142772 -0.638144 0.584656 0.174467 -0.622367 0.673664" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="0.0863652 -0.568199 0.465006 0.194939 -0.607207 0.537382" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="0.194939 -0.607207 0.537382 0.243454 -0.646711 0.595787" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.194939 -0.607207 0.537382 0.243987 -0.590188 0.61886" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.279361 0.0574244 -0.469728 0.559451" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="0.0574244 -0.469728 0.559451 0.127122 -0.330051 0.711736" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.127122 -0.330051 0.711736 0.132096 -0.310952 0.722907" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.127122 -0.330051 0.711736 0.138498 -0.311994 0.723671" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="0.0574244 -0.469728 0.559451 0.181353 -0.488488 0.726064" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.181353 -0.488488 0.726064 0.295059 -0.532404 0.809944" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.181353 -0.488488 0.726064 0.235768 -0.555356 0.834072" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.181353 -0.488488 0.726064 0.293006 -0.464847 0.807582" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="0.0574244 -0.469728 0.559451 0.1566 -0.350349 0.690489" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.1566 -0.350349 0.690489 0.206317 -0.332194 0.746937" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.1566 -0.350349 0.690489 0.195793 -0.332457 0.752116" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.1566 -0.350349 0.690489 0.163382 -0.314271 0.720743" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="0.127122 -0.330051 0.711736 -0.0196439 -0.367547 0.686297" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0570637 0.017813 0.001" pos="-0.0788401 -0.272032 0.62777" quat="0.923037 0.168978 -0.317551 0.136416" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0856502 0.030154 0.001" pos="-0.236567 -0.527617 0.860826" quat="0.229912 0.0511457 -0.258984 0.936724" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.100465 0.0326678 0.001" pos="-0.0430637 -0.538714 0.806751" quat="0.923466 -0.333907 -0.0982332 0.161453" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.119027 0.0431074 0.001" pos="0.256114 -0.899883 0.672213" quat="0.721242 -0.0747287 -0.399755 -0.560733" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0665827 0.0244223 0.001" pos="0.316598 -0.55484 0.823025" quat="0.928152 0.365948 0.0642956 -0.0219411" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.120257 0.0407354 0.001" pos="-0.0383274 -0.818611 0.799439" quat="0.0451026 0.358208 -0.0365169 0.931837" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0950367 0.0340453 0.001" pos="-0.274578 -0.574366 0.68618" quat="0.0535672 -0.265325 -0.400684 0.87532" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0776405 0.0286917 0.001" pos="0.0915681 -0.696656 0.719121" quat="0.398123 0.203756 -0.344937 0.825227" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0585813 0.0205904 0.001" pos="0.100952 -0.63156 0.675931" quat="-0.0402946 -0.318759 0.15359 -0.93444" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.097925 0.041122 0.001" pos="-0.0977532 -0.664094 0.854749" quat="0.816708 -0.254563 -0.138841 -0.498908" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0400298 0.015 0.001" pos="-0.194536 -0.5425 0.849719" quat="0.261987 0.0145435 -0.314301 0.912341" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0745502 0.0257901 0.001" pos="0.171023 -0.665392 0.630043" quat="0.158812 -0.463214 0.186667 -0.851685" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0724447 0.0271974 0.001" pos="-0.25113 -0.695494 0.834804" quat="0.406618 0.0997469 -0.460553 0.78269" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.08205 0.0344414 0.001" pos="0.174146 -0.241935 0.749695" quat="0.600112 0.288016 0.219932 0.713121" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108013 0.0410692 0.001" pos="-0.2124 -0.314112 0.657878" quat="0.0589785 -0.408374 -0.0296507 -0.910424" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.105749 0.0472441 0.001" pos="0.131824 -0.903908 0.655833" quat="0.854923 -0.235079 0.307594 -0.345297" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0749978 0.0266225 0.001" pos="0.140746 -0.679054 0.766853" quat="0.0680606 0.578084 0.622464 0.523187" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108409 0.0409179 0.001" pos="0.282667 -0.901937 0.661159" quat="0.882215 0.024805 -0.459289 -0.100667" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0427986 0.015 0.001" pos="0.185942 -0.778439 0.662935" quat="0.938524 -0.297025 -0.0267725 -0.173876" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0429938 0.015 0.001" pos="-0.0741325 -0.74057 0.808706" quat="0.882039 -0.444852 0.0189032 -0.154131" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.113395 0.0458559 0.001" pos="0.353239 -0.61514 0.565046" quat="0.898714 0.413502 0.0780082 -0.123468" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.11241 0.0391844 0.001" pos="-0.0739972 -0.790583 0.865599" quat="0.682415 -0.634552 0.0171038 -0.362437" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0598137 0.0263686 0.001" pos="0.162511 -0.691327 0.788046" quat="0.581253 0.180735 -0.187541 0.770914" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0475913 0.0150927 0.001" pos="-0.114699 -0.269563 0.540412" quat="0.721225 0.054162 0.222942 0.653604" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0468517 0.0188401 0.001" pos="-0.197216 -0.731912 0.697591" quat="0.422011 0.184836 0.165978 -0.871891" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.046766 0.0190928 0.001" pos="0.2518 -0.838884 0.631191" quat="0.536871 -0.482462 -0.100843 -0.684712" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0584687 0.022407 0.001" pos="-0.174844 -0.247318 0.53751" quat="0.452453 -0.0672253 0.395409 0.796504" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.065368 0.0219109 0.001" pos="0.135199 -0.698065 0.722883" quat="0.863611 -0.174318 -0.232707 0.41187" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.113652 0.0349173 0.001" pos="0.277063 -0.32088 0.778521" quat="0.926674 0.290649 -0.232332 0.053109" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0517832 0.0158244 0.001" pos="0.0189692 -0.844308 0.781833" quat="0.00266396 0.445251 0.127984 0.886208" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105479 0.0325977 0.001" pos="0.321469 -0.48116 0.849492" quat="0.935393 -0.168421 -0.210711 0.22864" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0521527 0.0176845 0.001" pos="0.106703 -0.865264 0.703068" quat="0.414374 0.384254 -0.347131 -0.748427" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0741802 0.027244 0.001" pos="-0.186682 -0.279074 0.50555" quat="0.402623 -0.0872726 0.330088 0.849306" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.116706 0.0469317 0.001" pos="-0.092971 -0.238655 0.659403" quat="0.794845 -0.0623545 -0.485543 0.358583" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.12366 0.0450078 0.001" pos="0.32024 -0.820988 0.568512" quat="0.996875 -0.0298034 -0.0730096 0.00464793" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.109973 0.040747 0.001" pos="-0.221408 -0.309871 0.653271" quat="-0.00154708 -0.374041 0.0804166 -0.923918" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0885717 0.03673 0.001" pos="-0.17155 -0.677814 0.902199" quat="0.545935 0.429116 -0.30229 0.65302" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.058071 0.0229384 0.001" pos="-0.218361 -0.767384 0.778745" quat="0.360647 0.156117 0.204305 -0.896561" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0840093 0.032775 0.001" pos="-0.0147192 -0.275212 0.642236" quat="0.948855 -0.15734 -0.272756 -0.0228465" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.124044 0.0446491 0.001" pos="-0.264816 -0.251639 0.581087" quat="0.153616 -0.0192576 -0.288997 0.944729" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0954968 0.0367755 0.001" pos="-0.239112 -0.656718 0.841971" quat="0.205865 0.294804 0.138075 0.922846" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.117102 0.0353805 0.001" pos="-0.265886 -0.592958 0.887852" quat="0.148259 -0.172899 -0.291489 -0.929064" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111623 0.0390333 0.001" pos="0.071639 -0.754077 0.80043" quat="0.0250616 -0.332553 -0.0263751 -0.942382" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.106389 0.0377082 0.001" pos="0.31572 -0.88667 0.630266" quat="0.941465 0.165121 -0.293121 0.0214193" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.117692 0.0446149 0.001" pos="0.0877205 -0.902632 0.775411" quat="0.638001 -0.0108038 -0.104311 -0.762861" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0743274 0.0306578 0.001" pos="-0.24873 -0.653816 0.706402" quat="0.242596 0.101742 0.246742 -0.932692" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0672226 0.0273044 0.001" pos="0.319138 -0.568677 0.593364" quat="0.977616 -0.0356199 0.153516 0.139396" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.071383 0.028259 0.001" pos="0.225329 -0.694011 0.689723" quat="0.913226 0.246128 0.074254 0.31611" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0564155 0.0184615 0.001" pos="0.339788 -0.426634 0.769486" quat="0.909682 -0.00415675 0.291851 0.295439" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0984489 0.0340525 0.001" pos="-0.0330631 -0.236267 0.599049" quat="0.805474 -0.541355 -0.198129 0.137447" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0847246 0.0319487 0.001" pos="-0.0931528 -0.731422 0.866432" quat="0.850626 -0.339357 -0.324816 -0.236151" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0671784 0.0229636 0.001" pos="-0.0884992 -0.516257 0.823414" quat="0.897169 -0.2417 -0.0879928 0.359062" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.124081 0.0435917 0.001" pos="0.022197 -0.271097 0.658183" quat="0.921964 -0.29207 -0.249985 -0.0467491" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.040344 0.015 0.001" pos="-0.198956 -0.750461 0.775097" quat="0.401201 0.104143 0.323408 -0.850647" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0832897 0.0255632 0.001" pos="0.0401031 -0.818154 0.803379" quat="0.281516 -0.243643 -0.122182 -0.920032" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.08574 0.0310689 0.001" pos="0.116312 -0.867974 0.730921" quat="0.752766 -0.0503921 0.0430514 -0.654943" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0996488 0.0368829 0.001" pos="-0.189005 -0.6541 0.902646" quat="0.538625 -0.16449 -0.275869 -0.778924" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0938628 0.0295902 0.001" pos="0.304316 -0.561353 0.745627" quat="0.835552 0.489728 0.0507403 -0.243814" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0744967 0.0245976 0.001" pos="0.10527 -0.708578 0.758172" quat="0.167756 0.387439 0.191846 0.88597" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0948431 0.0383229 0.001" pos="0.306637 -0.635561 0.786488" quat="0.770107 0.00925002 0.0923207 -0.631132" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.100587 0.034689 0.001" pos="-0.0678645 -0.646704 0.846418" quat="0.920952 -0.0884724 -0.18714 -0.330148" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0542953 0.0191095 0.001" pos="0.298723 -0.605716 0.583071" quat="0.859932 0.488636 0.0638346 -0.132952" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0733295 0.0249518 0.001" pos="0.172562 -0.250866 0.663833" quat="0.749251 -0.0153895 0.361092 0.554976" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0567558 0.0250159 0.001" pos="-0.211072 -0.55151 0.818801" quat="0.722024 0.197425 -0.255191 0.612031" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121078 0.0443871 0.001" pos="-0.303483 -0.69902 0.728682" quat="0.351789 0.164018 -0.0728412 -0.918715" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0750719 0.0225526 0.001" pos="-0.178748 -0.23893 0.523302" quat="0.380328 -0.305579 -0.0496284 0.871498" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.110396 0.037328 0.001" pos="0.312586 -0.394548 0.723632" quat="0.723396 -0.632796 0.243092 -0.131048" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0457235 0.015 0.001" pos="0.265565 -0.643678 0.609008" quat="0.86123 -0.194445 0.0037554 -0.469531" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0743837 0.0304137 0.001" pos="-0.24604 -0.68884 0.831198" quat="0.291161 0.320806 0.040624 0.900366" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0811815 0.0304226 0.001" pos="-0.235464 -0.551047 0.779844" quat="0.429225 0.163391 -0.0342484 0.887635" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0549805 0.0200764 0.001" pos="0.155474 -0.765234 0.771142" quat="0.821394 0.000425343 -0.471655 0.320706" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101591 0.0366947 0.001" pos="-0.225008 -0.8099 0.702787" quat="0.50094 0.189511 0.153664 -0.830381" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0852741 0.0311516 0.001" pos="0.281032 -0.804847 0.493715" quat="0.895482 0.210519 0.356549 -0.163299" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0947457 0.0398553 0.001" pos="0.286251 -0.898941 0.555766" quat="0.719647 0.388443 -0.126266 -0.561495" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0818003 0.0294784 0.001" pos="-0.138828 -0.656346 0.867541" quat="0.678562 -0.303168 -0.103786 -0.660963" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0504076 0.0152101 0.001" pos="-0.255307 -0.65273 0.759425" quat="0.160152 0.137383 0.0829032 -0.973963" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0764172 0.033565 0.001" pos="0.24471 -0.674229 0.689777" quat="0.972087 -0.103933 -0.0142954 -0.209859" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0885046 0.0353142 0.001" pos="-0.232865 -0.557677 0.854024" quat="0.560316 0.240833 -0.143996 0.779301" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0664112 0.0259374 0.001" pos="0.22005 -0.421933 0.818653" quat="0.359515 0.563037 0.151158 0.728622" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.043688 0.015 0.001" pos="0.206335 -0.619897 0.629022" quat="0.960819 -0.228689 -0.0632621 0.143268" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.094437 0.0355184 0.001" pos="-0.276478 -0.680886 0.785735" quat="0.221457 0.0535271 -0.252741 0.940326" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0459288 0.0186919 0.001" pos="0.0781813 -0.832642 0.716784" quat="0.25765 0.000532044 0.0129288 -0.966152" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0632804 0.0203053 0.001" pos="0.212874 -0.493815 0.867082" quat="0.600267 0.318411 -0.373056 0.631762" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0782839 0.0332127 0.001" pos="-0.168582 -0.253805 0.633143" quat="0.331729 0.419627 -0.252161 0.806402" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.056644 0.0229823 0.001" pos="-0.213282 -0.573389 0.851137" quat="0.808292 0.0466313 -0.489958 0.323156" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0874545 0.0374927 0.001" pos="-0.00923437 -0.69287 0.845489" quat="0.725523 0.632113 -0.21936 -0.161031" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0787614 0.0252339 0.001" pos="-0.154879 -0.202116 0.574219" quat="0.644954 -0.372602 -0.242641 0.621553" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.043281 0.0168954 0.001" pos="-0.196945 -0.673966 0.805634" quat="0.31679 0.135615 -0.362882 0.865776" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0527232 0.0159906 0.001" pos="0.115572 -0.267508 0.710075" quat="0.365187 -0.116847 -0.0787676 0.920207" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0779704 0.0310599 0.001" pos="0.328536 -0.566409 0.589159" quat="0.955467 0.211315 0.183079 0.0943935" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.121166 0.05 0.001" pos="0.398658 -0.472651 0.753413" quat="0.958884 0.0284193 0.191964 0.207081" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0808814 0.0301663 0.001" pos="0.290876 -0.874998 0.54181" quat="0.716077 -0.452259 0.466333 -0.255401" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.083945 0.0327247 0.001" pos="-0.068273 -0.619536 0.857058" quat="0.900927 -0.305787 -0.099674 -0.29136" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0699329 0.0236786 0.001" pos="0.0501431 -0.792048 0.699506" quat="0.00721205 -0.146188 0.54669 -0.824443" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102413 0.0342506 0.001" pos="-0.254686 -0.531316 0.868173" quat="0.161891 0.124792 -0.00768559 0.978856" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0674207 0.0209873 0.001" pos="-0.0425623 -0.239246 0.550595" quat="0.871176 -0.298716 0.106359 0.374845" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0655523 0.0208078 0.001" pos="0.265855 -0.741411 0.625535" quat="0.599713 0.58457 0.0165394 0.546213" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0439024 0.0196211 0.001" pos="-0.0745085 -0.716188 0.825163" quat="0.931533 -0.310608 -0.188304 0.0176403" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0786159 0.0273555 0.001" pos="0.311044 -0.544603 0.769211" quat="0.895917 -0.152342 0.110135 -0.402485" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101875 0.0357603 0.001" pos="0.145293 -0.615019 0.857629" quat="0.386244 -0.0962487 -0.276835 -0.874594" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0486971 0.0170002 0.001" pos="-0.278103 -0.608197 0.747805" quat="0.0330919 0.232316 0.119974 -0.964645" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106695 0.0379838 0.001" pos="-0.116124 -0.679082 0.899447" quat="0.79953 0.175352 -0.511351 0.261768" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0516349 0.0222764 0.001" pos="-0.219054 -0.322132 0.569219" quat="0.151123 0.136531 -0.166364 -0.964803" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.114528 0.039249 0.001" pos="-0.188854 -0.681074 0.896647" quat="0.532365 0.465559 -0.282325 0.648178" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0644355 0.0253192 0.001" pos="-0.0858625 -0.716718 0.840451" quat="0.715891 -0.260543 0.0611463 -0.644886" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.10927 0.0390691 0.001" pos="-0.189521 -0.682608 0.84833" quat="0.589977 -0.00607335 -0.464802 -0.660189" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0415077 0.0153512 0.001" pos="-0.212918 -0.688057 0.771212" quat="0.591617 0.100852 0.0139373 -0.799765" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0605305 0.0201997 0.001" pos="0.261771 -0.444835 0.863783" quat="0.435105 0.484448 -0.296753 0.698521" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0536768 0.016182 0.001" pos="0.197522 -0.683966 0.682041" quat="0.640598 -0.538279 0.193753 -0.512201" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0530458 0.0175473 0.001" pos="-0.111955 -0.576694 0.848734" quat="0.620653 -0.0701122 -0.294706 0.723203" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0482275 0.0190418 0.001" pos="0.251735 -0.527514 0.621968" quat="0.597402 -0.452086 -0.425372 0.507727" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0558277 0.0204173 0.001" pos="-0.187041 -0.278631 0.537445" quat="0.170436 -0.260528 -0.459489 0.831833" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.098136 0.0345652 0.001" pos="0.210963 -0.86229 0.759602" quat="0.747009 -0.265493 0.157692 -0.588749" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0858079 0.0322302 0.001" pos="-0.0524984 -0.228052 0.568179" quat="0.878794 -0.356976 -0.0691981 0.309033" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0620209 0.0271635 0.001" pos="0.247401 -0.576047 0.736775" quat="0.797964 0.0760067 0.121727 -0.585371" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0792226 0.0296167 0.001" pos="0.062323 -0.938707 0.682873" quat="0.591409 0.413321 -0.00473099 -0.692372" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.114863 0.0484786 0.001" pos="0.155555 -0.943759 0.711513" quat="0.824521 0.440539 -0.0703435 -0.348056" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0455254 0.015 0.001" pos="0.257322 -0.848931 0.567838" quat="0.891893 -0.439361 -0.0984386 -0.0424142" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.117214 0.040482 0.001" pos="-0.0763364 -0.296997 0.693271" quat="0.896802 0.0903431 -0.419052 0.109449" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0589766 0.0193513 0.001" pos="0.100691 -0.277685 0.726391" quat="0.268304 0.0878132 0.112589 0.952694" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.118888 0.0380368 0.001" pos="-0.106182 -0.455445 0.786908" quat="0.676081 0.456436 0.356332 0.45564" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0462483 0.0172648 0.001" pos="0.160842 -0.696329 0.695501" quat="0.637811 -0.307795 0.128735 -0.694181" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0814568 0.0301538 0.001" pos="0.363286 -0.526562 0.784006" quat="0.81682 -0.443973 0.279829 -0.239558" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0706479 0.0315254 0.001" pos="-0.180556 -0.658566 0.814613" quat="0.212391 0.41121 0.189565 0.865946" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.10357 0.0367793 0.001" pos="-0.0740471 -0.829092 0.786702" quat="0.808084 -0.281136 0.263382 -0.445637" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0698249 0.029085 0.001" pos="0.311748 -0.535637 0.840613" quat="0.742273 0.346745 -0.473271 -0.323747" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.107626 0.0389089 0.001" pos="-0.326754 -0.676274 0.77634" quat="0.131046 0.143275 0.0228214 -0.980703" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0465792 0.0165592 0.001" pos="-0.153472 -0.613994 0.812993" quat="0.187397 0.246643 0.203824 0.928712" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0861175 0.0340565 0.001" pos="0.0108808 -0.934851 0.685929" quat="0.510225 0.06706 0.387371 -0.76493" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0573598 0.0206379 0.001" pos="-0.20302 -0.602814 0.86357" quat="0.263318 -0.223211 -0.127328 -0.929854" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0896723 0.0301907 0.001" pos="0.228099 -0.808535 0.679281" quat="0.906811 -0.372571 0.0208637 -0.196088" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.122869 0.05 0.001" pos="0.305685 -0.483453 0.938392" quat="0.250987 0.689597 0.0102199 0.679232" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0590327 0.0208957 0.001" pos="-0.15774 -0.671384 0.857944" quat="0.15534 -0.262324 0.246113 -0.920046" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0988817 0.0339459 0.001" pos="-0.150683 -0.283346 0.688545" quat="0.0616568 0.521086 -0.0919357 0.846295" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0486092 0.0202128 0.001" pos="0.134336 -0.8151 0.706538" quat="0.819053 0.35622 -0.0986493 -0.43878" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.102979 0.0461018 0.001" pos="0.304757 -0.297007 0.692252" quat="0.9577 -0.00188336 0.241688 0.156184" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0536247 0.0163617 0.001" pos="0.0644132 -0.810724 0.773469" quat="0.574924 0.432617 -0.470848 0.510496" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0642393 0.0205122 0.001" pos="-0.199722 -0.723642 0.819229" quat="0.737092 -0.216301 0.128191 -0.627277" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.119439 0.0390884 0.001" pos="0.0420326 -0.763952 0.742891" quat="0.0629913 -0.329125 0.042085 -0.941242" material="leaf"/>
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
    <body name="avocado" pos="-0.0242995 -0.343253 0.581459" quat="0.998115 0.0579385 0.0202211 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193179 0.0193179 0.0272625" pos="0 0 -0.00497787" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154874 0.0154874 0.0256941" pos="0 0 0.00654624" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0302403 4.03375e-05 -0.00133277 0.0558422" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="4.03375e-05 -0.00133277 0.0558422 0.00016135 -0.00533109 0.0814441" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00016135 -0.00533109 0.0814441 0.000363038 -0.011995 0.107046" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0180296 -0.0246217 0.534943" xyaxes="-0.991291 0.13169 0 0.0188615 0.141979 0.98969" fovy="69.4"/>
  </worldbody>
</mujoco>
