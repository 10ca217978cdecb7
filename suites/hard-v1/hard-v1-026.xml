<mujoco model="hard-v1-026">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.323846" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.323846 -0.0916079 -0.56148 0.52697" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0916079 -0.56148 0.52697 -0.242704 -0.55403 0.634824" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.242704 -0.55403 0.634824 -0.34205 -0.473317 0.699315" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.242704 -0.55403 0.634824 -0.301027 -0.526544 0.733467" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0916079 -0.56148 0.52697 -0.110588 -0.623917 0.671229" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.110588 -0.623917 0.671229 -0.164171 -0.62035 0.776992" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.110588 -0.623917 0.671229 -0.14018 -0.686698 0.756861" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.110588 -0.623917 0.671229 -0.122011 -0.600595 0.791238" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.323846 0.00260398 -0.634112 0.481395" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.00260398 -0.634112 0.481395 -0.0160065 -0.652354 0.632203" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0160065 -0.652354 0.632203 0.025978 -0.656522 0.746926" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0160065 -0.652354 0.632203 -0.00712466 -0.707657 0.731974" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.00260398 -0.634112 0.481395 -0.061927 -0.737096 0.530169" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.061927 -0.737096 0.530169 -0.0923337 -0.802002 0.602243" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.061927 -0.737096 0.530169 -0.121936 -0.780318 0.574641" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.323846 0.124092 -0.529235 0.552057" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.124092 -0.529235 0.552057 0.131835 -0.506848 0.740984" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.131835 -0.506848 0.740984 0.190204 -0.483689 0.858622" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.131835 -0.506848 0.740984 0.152744 -0.442525 0.845401" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.124092 -0.529235 0.552057 0.251453 -0.569698 0.6537" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.251453 -0.569698 0.6537 0.295847 -0.553714 0.759301" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.251453 -0.569698 0.6537 0.310522 -0.589723 0.751586" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.124092 -0.529235 0.552057 0.12118 -0.54617 0.75014" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.12118 -0.54617 0.75014 0.166263 -0.503181 0.875014" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.12118 -0.54617 0.75014 0.0697057 -0.569769 0.866127" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.12118 -0.54617 0.75014 0.169235 -0.530978 0.870763" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.323846 0.0151156 -0.422881 0.534904" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0151156 -0.422881 0.534904 0.0806389 -0.394941 0.656838" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0806389 -0.394941 0.656838 0.106008 -0.320715 0.722053" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0806389 -0.394941 0.656838 0.126923 -0.396234 0.729646" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0151156 -0.422881 0.534904 0.0809717 -0.339575 0.619225" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0809717 -0.339575 0.619225 0.0961792 -0.287515 0.636021" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0809717 -0.339575 0.619225 0.0863648 -0.289102 0.657892" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.0809717 -0.339575 0.619225 0.142263 -0.293815 0.64189" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0151156 -0.422881 0.534904 0.0460466 -0.412919 0.709084" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0460466 -0.412919 0.709084 0.0329919 -0.359047 0.801452" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0460466 -0.412919 0.709084 0.112847 -0.388733 0.803824" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0460466 -0.412919 0.709084 0.029743 -0.347807 0.806224" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.0328667 -0.417164 0.634865 0.0346335 -0.396644 0.633377" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121296 0.0453392 0.001" pos="-0.289847 -0.575707 0.748895" quat="0.141603 -0.137516 -0.203414 0.958989" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0704584 0.0266464 0.001" pos="0.170655 -0.467652 0.721461" quat="0.780077 -0.405638 0.240542 -0.411191" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0778823 0.0342699 0.001" pos="0.19566 -0.388918 0.76568" quat="0.917621 0.357115 0.165238 -0.0560112" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0798154 0.0251107 0.001" pos="0.152477 -0.457849 0.745439" quat="0.942427 0.121368 -0.00524443 -0.311567" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0560221 0.0246269 0.001" pos="0.175347 -0.393796 0.801775" quat="0.830025 0.0126395 0.197623 0.521386" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0667038 0.0298568 0.001" pos="0.249223 -0.433827 0.835905" quat="0.935892 -0.00802597 0.113855 0.333286" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.123546 0.0440284 0.001" pos="-0.385564 -0.439225 0.675264" quat="0.371634 -0.136204 0.0551663 0.916675" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0689784 0.0253896 0.001" pos="0.344514 -0.620679 0.773427" quat="0.874513 -0.158076 -0.0133222 -0.458325" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.102073 0.0351047 0.001" pos="0.24882 -0.662358 0.81958" quat="0.486292 -0.00124805 -0.595514 -0.639439" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.114857 0.0437224 0.001" pos="-0.00788188 -0.668296 0.839009" quat="0.435214 0.0305688 0.120797 -0.891663" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121509 0.0432518 0.001" pos="0.115454 -0.51297 0.836921" quat="0.769879 -0.0793261 -0.262903 -0.576087" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0574526 0.0254054 0.001" pos="0.151223 -0.368132 0.738021" quat="0.910077 -0.238459 -0.275894 -0.196927" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.055207 0.0185411 0.001" pos="0.142233 -0.430455 0.799934" quat="0.576904 0.291141 0.191701 0.738695" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.104309 0.035415 0.001" pos="-0.164476 -0.622124 0.854198" quat="0.491053 0.396291 -0.233729 0.739723" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0583431 0.0234097 0.001" pos="0.36083 -0.526676 0.742235" quat="0.974159 -0.0741554 0.0762366 0.199254" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.116522 0.0433695 0.001" pos="-0.223158 -0.502893 0.781762" quat="0.490325 -0.18798 -0.336634 0.781615" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.109002 0.0391249 0.001" pos="0.278538 -0.400551 0.832902" quat="0.853205 0.358083 0.24355 0.290692" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.104728 0.0443008 0.001" pos="-0.00596127 -0.609738 0.788035" quat="0.654101 0.299106 -0.281317 0.635254" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.117318 0.045806 0.001" pos="-0.108923 -0.899044 0.530986" quat="0.702653 0.0890489 0.096016 -0.699378" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0966688 0.0339594 0.001" pos="-0.016213 -0.606419 0.810374" quat="0.22559 -0.0137166 0.515414 -0.826601" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0663384 0.0288901 0.001" pos="-0.0470932 -0.356013 0.815348" quat="0.0454089 0.075113 -0.321649 0.942782" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.115538 0.0400713 0.001" pos="0.0375112 -0.294431 0.828035" quat="0.506069 0.240601 -0.0786505 0.824512" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0753179 0.0322161 0.001" pos="-0.416668 -0.471049 0.64848" quat="-0.0151014 -0.294421 -0.091446 0.951171" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.109575 0.0491622 0.001" pos="0.0739631 -0.540781 0.949936" quat="0.0818378 -0.335342 -0.111545 -0.931883" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0965026 0.0434097 0.001" pos="0.173776 -0.298014 0.724991" quat="0.852797 0.0991343 0.0341558 0.511609" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.11797 0.0410035 0.001" pos="-0.138534 -0.767867 0.650997" quat="0.658672 -0.0199557 0.309075 -0.68573" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0916273 0.0276939 0.001" pos="0.0787525 -0.270455 0.633372" quat="0.658913 -0.0743297 0.289917 0.690113" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0960054 0.0339344 0.001" pos="-0.0156244 -0.803673 0.683952" quat="0.67858 -0.0969492 0.27979 -0.672196" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.103266 0.0384097 0.001" pos="0.23116 -0.594503 0.834552" quat="-0.0711041 -0.427653 0.211503 -0.87597" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0783515 0.023587 0.001" pos="0.259317 -0.525717 0.852067" quat="0.94126 0.328388 0.078422 0.00638102" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0443437 0.0173436 0.001" pos="0.199123 -0.516005 0.800864" quat="0.977623 -0.00513639 0.0777401 0.195408" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0908018 0.0293536 0.001" pos="0.360077 -0.633821 0.756538" quat="0.86302 0.298119 -0.192196 -0.359696" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0561423 0.0220656 0.001" pos="0.191639 -0.45032 0.837485" quat="0.839792 -0.181416 0.00625251 0.511663" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0418799 0.0161458 0.001" pos="-0.0918835 -0.552966 0.798929" quat="0.87442 0.0150726 -0.0690425 0.479996" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0569697 0.0226429 0.001" pos="0.0843454 -0.621324 0.731108" quat="0.949439 0.189285 0.0721513 0.239855" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0738314 0.0241821 0.001" pos="0.212469 -0.327923 0.684303" quat="0.945426 0.0365101 -0.259958 -0.193024" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.122751 0.0409298 0.001" pos="0.1267 -0.26692 0.753572" quat="0.80136 -0.0463572 0.0267092 0.595785" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.10471 0.0338559 0.001" pos="0.202631 -0.41853 0.864311" quat="0.808684 0.0439762 0.0142557 0.586424" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.108843 0.0402641 0.001" pos="0.0407012 -0.456424 0.864798" quat="0.706528 0.115975 -0.604501 -0.349208" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.10912 0.0455637 0.001" pos="0.176388 -0.421269 0.688961" quat="0.969798 -0.177395 0.165641 -0.0242021" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.104873 0.0418262 0.001" pos="-0.433061 -0.539384 0.700168" quat="0.203617 -0.113596 0.289898 -0.928222" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.124687 0.0413663 0.001" pos="0.274475 -0.456562 0.807087" quat="0.908047 0.339412 0.172978 0.174154" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0635621 0.0281981 0.001" pos="-0.12808 -0.745561 0.635556" quat="0.441717 0.415214 -0.375209 0.701215" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0659725 0.0285953 0.001" pos="0.296506 -0.50926 0.741597" quat="0.728208 0.23655 -0.102217 0.635066" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.1199 0.0446531 0.001" pos="0.148774 -0.402509 0.866636" quat="0.681476 0.0584768 -0.076141 0.725516" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.110272 0.0494986 0.001" pos="0.0235363 -0.801666 0.623436" quat="0.902866 0.259717 -0.329912 -0.0924048" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0486181 0.0169781 0.001" pos="0.0199034 -0.604984 0.850534" quat="0.313174 -0.0316319 0.409423 -0.856326" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.102023 0.0434494 0.001" pos="-0.134625 -0.705188 0.842185" quat="0.650061 0.153389 -0.470858 -0.576355" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.119163 0.05 0.001" pos="0.00207401 -0.562453 0.792784" quat="0.968961 0.103997 -0.12403 0.186857" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.100583 0.0388649 0.001" pos="-0.0783597 -0.365131 0.843279" quat="0.13532 -0.118518 -0.395841 -0.900529" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0740707 0.0332569 0.001" pos="-0.0797204 -0.688361 0.778458" quat="0.175458 0.250512 -0.239349 0.921504" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0731036 0.0312037 0.001" pos="0.192801 -0.30622 0.717681" quat="0.955647 -0.281604 0.000549457 0.0862397" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.122374 0.0431335 0.001" pos="0.209328 -0.379619 0.841676" quat="0.817517 -0.0432749 0.072656 0.569662" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.118425 0.0364199 0.001" pos="0.169137 -0.200113 0.550786" quat="0.741535 -0.22546 0.289654 0.5616" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0981036 0.0362819 0.001" pos="0.0258578 -0.240913 0.722279" quat="0.378949 -0.0455402 -0.112882 0.917377" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.119084 0.0422133 0.001" pos="0.422265 -0.640024 0.702329" quat="0.915291 0.310901 0.0867327 -0.240956" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.106282 0.043485 0.001" pos="0.221916 -0.636124 0.87972" quat="0.826026 0.245522 -0.252694 -0.439938" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107465 0.0407144 0.001" pos="-0.106846 -0.519094 0.791676" quat="0.770706 -0.233641 -0.422686 0.415645" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117479 0.0444331 0.001" pos="-0.282584 -0.396998 0.754156" quat="0.750092 0.0834891 -0.0311607 0.655302" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0990037 0.0364872 0.001" pos="-0.252087 -0.589488 0.715774" quat="0.157195 -0.085999 0.141867 0.973534" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0533746 0.0183121 0.001" pos="-0.0833907 -0.715479 0.776258" quat="0.950116 -0.0112307 -0.184184 -0.251454" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.097076 0.0316784 0.001" pos="-0.289967 -0.476493 0.778367" quat="0.696423 0.234062 -0.55459 0.390692" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0789735 0.0301682 0.001" pos="-0.00824144 -0.798532 0.708066" quat="0.699573 -0.0682275 0.246887 -0.667075" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120943 0.0387756 0.001" pos="0.178586 -0.20488 0.604204" quat="0.871699 0.281653 0.309085 0.255496" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104797 0.0357461 0.001" pos="-0.0821253 -0.370377 0.817873" quat="0.0304315 -0.111292 -0.0765586 -0.990367" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0804577 0.0348806 0.001" pos="-0.265239 -0.596895 0.775837" quat="0.777584 -0.0277496 -0.448165 -0.440161" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0516288 0.0169531 0.001" pos="-0.287888 -0.587189 0.747019" quat="0.57886 -0.38288 -0.0419152 -0.718726" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0729871 0.0249623 0.001" pos="-0.0899134 -0.722681 0.721368" quat="0.195179 -0.0783777 -0.149129 -0.96619" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0893316 0.030404 0.001" pos="0.343124 -0.681287 0.723994" quat="0.836506 -0.0387372 0.0938635 -0.538467" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.109488 0.0345664 0.001" pos="0.245302 -0.667694 0.823448" quat="0.259053 -0.413447 0.229818 -0.842103" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.115112 0.05 0.001" pos="0.0700488 -0.349013 0.825302" quat="0.345079 0.27318 0.591993 0.675157" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0723327 0.0273566 0.001" pos="0.125856 -0.4699 0.812451" quat="0.79002 0.222013 -0.363951 -0.440589" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0950091 0.0358094 0.001" pos="-0.122482 -0.532003 0.82219" quat="0.67406 0.465426 0.036328 0.572452" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.11286 0.043449 0.001" pos="0.141538 -0.297659 0.808168" quat="0.938619 0.193522 -0.0145136 0.28519" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.118564 0.0418099 0.001" pos="0.0402049 -0.333057 0.901101" quat="0.388835 0.277254 -0.367486 0.798055" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.04747 0.015 0.001" pos="-0.113102 -0.841519 0.561874" quat="0.521582 -0.166913 0.638576 -0.54066" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115749 0.047882 0.001" pos="0.28286 -0.395472 0.831646" quat="0.85742 0.345198 0.239842 0.296892" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.071747 0.0277751 0.001" pos="-0.293445 -0.41138 0.697868" quat="0.773919 -0.194816 -0.247661 0.549327" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.120814 0.0388634 0.001" pos="-0.00548937 -0.906353 0.606018" quat="0.884796 -0.191975 0.0749716 -0.417925" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0900372 0.0280775 0.001" pos="-0.0698699 -0.591624 0.801194" quat="0.807403 0.425667 -0.259371 0.315649" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.109494 0.0435985 0.001" pos="-0.250622 -0.585565 0.829993" quat="0.726377 -0.413742 -0.270028 -0.477785" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.100851 0.0409231 0.001" pos="-0.258376 -0.590813 0.816874" quat="0.811075 0.106937 -0.509777 -0.266175" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.118853 0.0464644 0.001" pos="0.0426737 -0.279778 0.786063" quat="0.542392 0.315534 0.158233 0.762372" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.111306 0.0341017 0.001" pos="0.0612228 -0.556452 0.917179" quat="0.0451328 -0.355229 0.116516 -0.926391" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117179 0.041656 0.001" pos="0.144925 -0.289586 0.834766" quat="0.943689 0.212503 -0.0588728 0.246632" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0822141 0.0315304 0.001" pos="0.0146383 -0.43078 0.856876" quat="0.62162 -0.0852731 -0.51401 -0.584902" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0626879 0.021535 0.001" pos="0.0994489 -0.487192 0.846614" quat="0.446058 0.0787103 -0.37737 0.80773" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11194 0.0419372 0.001" pos="0.123127 -0.325031 0.811733" quat="0.61919 -0.056888 0.116472 0.774469" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0446278 0.0174504 0.001" pos="-0.031367 -0.616653 0.713896" quat="0.398678 0.244357 -0.137535 0.873172" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0935596 0.030537 0.001" pos="-0.248405 -0.69485 0.754407" quat="0.0378309 0.0104104 0.0238174 -0.998946" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0419475 0.015 0.001" pos="0.0758864 -0.276402 0.705872" quat="0.491886 -0.0323606 0.193979 0.848159" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110723 0.0338089 0.001" pos="-0.203923 -0.737498 0.799403" quat="0.57195 -0.121583 0.0165801 -0.811059" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0439124 0.0187367 0.001" pos="0.141414 -0.288981 0.689749" quat="0.879418 0.198776 0.336858 0.271365" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117978 0.0473675 0.001" pos="-0.155215 -0.867845 0.487204" quat="0.557366 0.110241 0.375837 -0.732077" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0645043 0.0214681 0.001" pos="-0.264253 -0.556586 0.797232" quat="0.854534 -0.0323296 -0.46026 -0.238508" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0480249 0.017261 0.001" pos="0.13497 -0.449862 0.887259" quat="0.455456 -0.210465 -0.52941 0.684097" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109857 0.0461187 0.001" pos="-0.0505378 -0.444935 0.813868" quat="0.159514 -0.331721 0.230282 -0.900826" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.120323 0.0420223 0.001" pos="0.0390126 -0.235222 0.754095" quat="0.717668 0.0374312 0.221046 0.659311" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0819201 0.0345412 0.001" pos="-0.0387867 -0.66889 0.738758" quat="0.95154 0.0148482 -0.261477 -0.161186" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0634091 0.0282505 0.001" pos="0.104716 -0.400441 0.796661" quat="0.453759 -0.198438 -0.246605 0.833013" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0583055 0.0205753 0.001" pos="0.277814 -0.485334 0.76274" quat="0.64185 0.045687 -0.120073 0.755992" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0844245 0.0360186 0.001" pos="0.104121 -0.480901 0.77227" quat="0.633821 -0.0409686 -0.338169 -0.69443" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.042655 0.0185987 0.001" pos="0.0950955 -0.614497 0.807637" quat="0.68403 -0.106979 0.0606165 -0.719016" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.104479 0.0467668 0.001" pos="0.0344084 -0.219896 0.583603" quat="0.52375 -0.138214 0.231887 0.807968" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.107975 0.0471549 0.001" pos="0.139078 -0.257663 0.745445" quat="0.715964 0.232529 -0.484457 0.445676" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0631507 0.0230383 0.001" pos="0.0205978 -0.765008 0.690471" quat="0.580921 0.593761 -0.279687 -0.481408" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.101894 0.0320814 0.001" pos="-0.212049 -0.518814 0.76118" quat="0.479417 -0.164516 -0.294629 0.810116" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0816235 0.0293582 0.001" pos="0.132953 -0.379377 0.771858" quat="0.641891 0.187117 0.392307 0.63171" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0967189 -0.313599 0.3" quat="0.97607 0 0 -0.217457" material="board"/>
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
    <body name="avocado" pos="0.0132811 -0.353599 0.543415" quat="0.988538 0.131932 0.0733896 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0186603 0.0186603 0.028977" pos="0 0 -0.000912556" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179287 0.0179287 0.0286895" pos="0 0 0.00120007" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0278896 0.000803953 -0.00196305 0.0519888" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000803953 -0.00196305 0.0519888 0.00321581 -0.00785219 0.0760881" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00321581 -0.00785219 0.0760881 0.00723557 -0.0176674 0.100187" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0541984 -0.0167883 0.585113" xyaxes="-0.992701 0.120598 0 -0.0147106 -0.12109 0.992532" fovy="69.4"/>
  </worldbody>
</mujoco>
