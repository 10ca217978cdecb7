<mujoco model="hard-v2-277">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.302875" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.302875 -0.0696338 -0.533309 0.462281" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0696338 -0.533309 0.462281 -0.0896498 -0.58295 0.584354" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0896498 -0.58295 0.584354 -0.0788714 -0.585088 0.67191" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0896498 -0.58295 0.584354 -0.0980532 -0.623083 0.673581" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0696338 -0.533309 0.462281 -0.121448 -0.459029 0.550543" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.121448 -0.459029 0.550543 -0.124207 -0.418503 0.630322" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.121448 -0.459029 0.550543 -0.134855 -0.41946 0.621362" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.121448 -0.459029 0.550543 -0.126424 -0.389257 0.618838" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.302875 0.0594624 -0.660397 0.496822" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0594624 -0.660397 0.496822 0.0630897 -0.722992 0.679273" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0630897 -0.722992 0.679273 0.0976764 -0.807113 0.781371" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0630897 -0.722992 0.679273 0.115398 -0.740648 0.804964" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0594624 -0.660397 0.496822 0.190346 -0.673966 0.609479" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.190346 -0.673966 0.609479 0.291051 -0.670363 0.65649" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.190346 -0.673966 0.609479 0.257862 -0.714411 0.680218" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0594624 -0.660397 0.496822 0.165141 -0.773648 0.569497" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.165141 -0.773648 0.569497 0.271969 -0.789486 0.620229" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.165141 -0.773648 0.569497 0.214599 -0.879913 0.602167" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.165141 -0.773648 0.569497 0.257465 -0.860321 0.580483" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.302875 0.0425404 -0.477235 0.48496" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0425404 -0.477235 0.48496 0.0678567 -0.501263 0.596011" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0678567 -0.501263 0.596011 0.114459 -0.510256 0.658464" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0678567 -0.501263 0.596011 0.0766225 -0.470578 0.679691" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0678567 -0.501263 0.596011 0.0710612 -0.522907 0.675117" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0425404 -0.477235 0.48496 0.0851454 -0.361745 0.563135" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0851454 -0.361745 0.563135 0.0770966 -0.296903 0.613699" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0851454 -0.361745 0.563135 0.084456 -0.306937 0.650329" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0851454 -0.361745 0.563135 0.129806 -0.322367 0.630397" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0425404 -0.477235 0.48496 0.0589592 -0.381074 0.585662" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0589592 -0.381074 0.585662 0.0844411 -0.310426 0.624501" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0589592 -0.381074 0.585662 0.0537432 -0.335352 0.683234" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0589592 -0.381074 0.585662 0.0848318 -0.307194 0.623837" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="0.01 -0.5 0.302875 0.0618 -0.347911 0.717211" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121885 0.05 0.001" pos="0.0198841 -0.212987 0.528938" quat="0.443907 -0.294282 0.0325685 0.845744" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0778819 0.0249974 0.001" pos="0.0199712 -0.262683 0.603894" quat="0.382564 0.0713056 0.341115 0.855687" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0501342 0.0186795 0.001" pos="0.313572 -0.846692 0.550338" quat="0.899869 0.347766 0.26283 0.0146901" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.108034 0.0376784 0.001" pos="0.0732297 -0.215845 0.527604" quat="0.648426 -0.232831 0.195817 0.697846" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0401265 0.015 0.001" pos="-0.088283 -0.452252 0.647966" quat="0.885469 -0.191735 -0.274752 -0.322014" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0806861 0.0260229 0.001" pos="0.30791 -0.781883 0.634409" quat="0.864637 -0.118016 0.326423 -0.363212" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0498056 0.0198359 0.001" pos="0.0543881 -0.258724 0.599531" quat="0.465691 -0.226409 -0.00223453 0.855492" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0865817 0.0358379 0.001" pos="0.00594772 -0.398073 0.687869" quat="0.380193 -0.0870756 -0.304875 0.868863" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0703283 0.0245773 0.001" pos="0.0730649 -0.496415 0.731785" quat="0.0770761 0.501498 0.0293628 0.861218" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0553664 0.0210955 0.001" pos="0.0522689 -0.72887 0.825101" quat="0.110465 0.342645 -0.130587 0.923763" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.112308 0.0416902 0.001" pos="0.338829 -0.779947 0.637013" quat="0.858306 -0.133423 0.127213 -0.478881" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0456024 0.0197201 0.001" pos="0.251644 -0.901185 0.55918" quat="0.882283 -0.164966 0.424339 -0.119579" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0981191 0.0377217 0.001" pos="0.0512436 -0.320083 0.713858" quat="0.325255 0.549286 -0.24487 0.729749" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0492134 0.0162557 0.001" pos="-0.147563 -0.594014 0.701943" quat="0.297799 0.159364 -0.274465 0.900326" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0505112 0.0154301 0.001" pos="0.222146 -0.761771 0.694041" quat="0.564682 -0.0770321 -0.261252 -0.779069" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0707772 0.0309369 0.001" pos="0.194908 -0.740489 0.779286" quat="0.83632 -0.542818 0.069179 0.0336512" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0547854 0.0210685 0.001" pos="-0.118021 -0.461929 0.67304" quat="0.700497 -0.35638 -0.266709 -0.55782" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.115601 0.0425432 0.001" pos="0.288489 -0.898288 0.686045" quat="0.726129 -0.231488 -0.158402 -0.627741" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0943659 0.0357524 0.001" pos="0.330553 -0.815491 0.616931" quat="0.970398 -0.125168 -0.195442 0.0668138" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0839205 0.0307145 0.001" pos="0.164125 -0.721657 0.706968" quat="0.451745 -0.289538 -0.447894 -0.715182" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0626722 0.0251558 0.001" pos="0.312596 -0.744798 0.636204" quat="0.871607 0.333676 0.18469 -0.307979" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0545392 0.0236811 0.001" pos="-0.121293 -0.687363 0.660788" quat="0.569289 0.0938536 0.0269963 -0.816316" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.117958 0.0429613 0.001" pos="-0.140621 -0.523839 0.7452" quat="0.483644 0.319185 -0.115065 0.806827" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0748221 0.0252808 0.001" pos="0.0188264 -0.251703 0.634392" quat="0.333973 0.168368 0.260431 0.890107" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.106067 0.0409586 0.001" pos="0.0387989 -0.608288 0.682644" quat="0.993681 0.00620934 -0.057214 -0.0963617" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0556027 0.0199164 0.001" pos="0.122905 -0.57078 0.677392" quat="0.930726 -0.0299837 -0.00556528 -0.364444" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0802967 0.0349544 0.001" pos="0.2904 -0.902341 0.549128" quat="0.897066 0.305868 0.237039 -0.213378" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0917929 0.0368531 0.001" pos="0.145751 -0.40116 0.690708" quat="0.789134 0.057161 -0.482991 -0.375127" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0788085 0.0281271 0.001" pos="0.0698473 -0.615538 0.668148" quat="0.691525 0.127328 -0.107471 -0.702873" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0825214 0.0276552 0.001" pos="0.0937451 -0.56056 0.699801" quat="0.73246 -0.266258 -0.177828 -0.600822" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0831116 0.0313129 0.001" pos="0.000501849 -0.401193 0.724418" quat="0.237706 -0.409513 0.230339 -0.85014" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0687932 0.0233851 0.001" pos="0.263133 -0.911904 0.514692" quat="0.686117 0.251131 0.359772 -0.580294" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.091613 0.0371974 0.001" pos="0.0135492 -0.252006 0.680753" quat="0.35993 0.190118 -0.282864 0.868501" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.110945 0.0425306 0.001" pos="-0.166226 -0.305723 0.598449" quat="0.569789 0.0878281 0.298195 0.760728" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0564942 0.0222689 0.001" pos="0.270279 -0.782412 0.661965" quat="0.737353 0.207728 -0.00794569 -0.642726" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0803951 0.0351915 0.001" pos="0.0921148 -0.400478 0.736566" quat="0.835597 0.00862847 -0.40157 -0.374759" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113531 0.0399321 0.001" pos="0.16847 -0.213569 0.578016" quat="0.801503 -0.147497 0.124224 0.566044" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0530285 0.0194 0.001" pos="-0.0507533 -0.585961 0.697845" quat="0.711419 0.574664 -0.103263 0.391128" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0710256 0.0291708 0.001" pos="0.190744 -0.478331 0.634761" quat="0.640721 -0.729972 -0.0500133 0.23263" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.105618 0.0322013 0.001" pos="-0.179243 -0.711042 0.658742" quat="0.392863 -0.0954084 0.360695 -0.840509" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0649622 0.0252139 0.001" pos="0.253898 -0.808721 0.53321" quat="0.826646 0.365959 0.261274 -0.33833" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0963886 0.0306248 0.001" pos="0.0592672 -0.497228 0.754337" quat="-0.0124529 0.502096 0.137651 0.853696" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0863423 0.0261893 0.001" pos="0.00421436 -0.270588 0.649913" quat="0.375745 0.0313662 -0.430695 0.81996" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0501414 0.0211097 0.001" pos="0.271715 -0.798132 0.562936" quat="0.984268 0.0579538 0.100814 0.133022" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.090737 0.040171 0.001" pos="0.170933 -0.402992 0.673064" quat="0.832951 0.224449 -0.411382 -0.294245" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.108833 0.0456505 0.001" pos="0.127137 -0.270138 0.521072" quat="0.801658 -0.278521 0.268268 0.455855" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.113995 0.0351651 0.001" pos="0.188447 -0.408541 0.674308" quat="0.9622 -0.0963273 -0.0202367 0.253934" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.105094 0.0378438 0.001" pos="0.314265 -0.693376 0.583305" quat="0.618099 -0.656251 -0.239182 0.360666" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0711551 0.0217498 0.001" pos="0.337478 -0.693159 0.655073" quat="0.98042 0.0287685 0.152405 0.121329" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118603 0.0490632 0.001" pos="-0.0484953 -0.455969 0.717876" quat="0.0175249 0.18548 0.261042 0.947179" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0734837 0.0231218 0.001" pos="-0.193357 -0.459652 0.656472" quat="0.21182 -0.246786 -0.0739301 -0.942743" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0768835 0.0250333 0.001" pos="-0.0181368 -0.652828 0.684764" quat="0.880825 0.233763 -0.17794 -0.371268" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0968419 0.0317856 0.001" pos="0.0589326 -0.30117 0.722866" quat="0.455109 0.450817 -0.422174 0.641412" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0669644 0.0232927 0.001" pos="-0.0523008 -0.440847 0.652874" quat="0.951118 -0.175703 -0.21542 -0.134524" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0641664 0.0213252 0.001" pos="0.308771 -0.756823 0.564046" quat="0.92533 -0.0188328 0.315487 0.209469" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0593145 0.0188092 0.001" pos="0.130088 -0.471052 0.625937" quat="0.909195 0.301826 -0.106756 0.26621" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0898547 0.0317714 0.001" pos="0.323644 -0.855582 0.649656" quat="0.930967 -0.0484472 -0.358636 -0.0483102" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114406 0.040031 0.001" pos="0.310959 -0.62501 0.776042" quat="0.743113 0.157182 -0.547248 0.351563" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0832617 0.0262149 0.001" pos="-0.166983 -0.561769 0.708625" quat="0.109546 0.199118 0.0612096 0.971908" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0843764 0.0269377 0.001" pos="0.263053 -0.862875 0.668962" quat="0.87214 -0.232381 -0.390932 -0.180396" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0452323 0.0177909 0.001" pos="0.114474 -0.25646 0.63695" quat="0.861071 0.0879717 0.176852 0.468553" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0590588 0.0214217 0.001" pos="0.167442 -0.860185 0.584453" quat="0.625602 -0.129881 0.0186633 -0.769029" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109781 0.0436084 0.001" pos="0.310849 -0.776345 0.696613" quat="0.753686 -0.326203 -0.0255361 -0.569997" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.108544 0.0385416 0.001" pos="-0.136186 -0.511123 0.704924" quat="0.635118 -0.215099 -0.336929 -0.660935" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0560469 0.0238441 0.001" pos="0.0195957 -0.268474 0.589453" quat="0.225719 -0.194346 -0.226516 0.927346" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0787979 0.0250111 0.001" pos="0.169907 -0.323714 0.671095" quat="0.977097 0.00592819 -0.210709 -0.0291264" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0704218 0.0261481 0.001" pos="-0.0761961 -0.700289 0.650942" quat="0.775667 -0.143067 0.198624 -0.581739" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0879474 0.0269709 0.001" pos="0.146311 -0.590906 0.671553" quat="0.929568 -0.0522548 0.00328293 -0.364913" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0899291 0.0374284 0.001" pos="0.0785727 -0.370537 0.733579" quat="0.648001 -0.228166 -0.398146 -0.607877" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.119509 0.0453066 0.001" pos="0.0273187 -0.646492 0.71632" quat="0.916737 0.35444 -0.182689 -0.0242869" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.058999 0.0180489 0.001" pos="0.134565 -0.437619 0.65142" quat="0.953367 0.0268782 0.0273245 0.29937" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0871175 0.0322067 0.001" pos="-0.041674 -0.384357 0.675596" quat="0.838812 -0.459733 -0.266832 -0.117643" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0972432 0.042385 0.001" pos="0.0573545 -0.870877 0.697109" quat="0.62269 0.0751423 0.164828 -0.761211" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0911776 0.0396346 0.001" pos="0.296843 -0.747328 0.71445" quat="0.755943 0.213732 -0.474741 0.396849" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.058486 0.018432 0.001" pos="0.283162 -0.849132 0.66167" quat="0.730013 -0.207935 -0.210798 -0.615962" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0576518 0.0246326 0.001" pos="0.246199 -0.857289 0.647373" quat="0.892989 -0.150026 -0.400755 -0.139495" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0511237 0.0219711 0.001" pos="0.137239 -0.483286 0.64551" quat="0.91152 0.403182 -0.0591922 0.0554316" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.085931 0.03173 0.001" pos="0.0906422 -0.619121 0.661991" quat="0.572848 0.520384 -0.409478 -0.483088" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0409534 0.016814 0.001" pos="-0.0430041 -0.543491 0.6804" quat="0.868875 0.259571 0.0215087 0.42097" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0781764 0.0259827 0.001" pos="-0.1203 -0.554122 0.730561" quat="0.525675 0.32051 -0.140379 0.775392" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0913536 0.0287366 0.001" pos="-0.134411 -0.314172 0.54959" quat="0.654856 -0.167331 0.198052 0.709887" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0800613 0.0249955 0.001" pos="0.126333 -0.232111 0.606935" quat="0.702288 0.0812435 0.214905 0.673801" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0927922 0.0298708 0.001" pos="-0.0736764 -0.52894 0.707081" quat="0.755735 -0.156537 -0.524906 0.358935" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0746196 0.0316411 0.001" pos="0.0441831 -0.282164 0.699415" quat="0.215107 0.478669 -0.0523933 0.849623" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0965618 0.0296915 0.001" pos="0.00853365 -0.627208 0.682802" quat="0.923334 0.336879 -0.18382 -0.0133166" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100851 0.0311589 0.001" pos="-0.168147 -0.295205 0.565595" quat="0.440066 -0.355342 -0.13477 0.813579" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103192 0.0401567 0.001" pos="0.209254 -0.797336 0.748994" quat="0.411705 -0.353366 0.0141939 -0.839899" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0987429 0.0326089 0.001" pos="-0.0487764 -0.716627 0.641895" quat="0.80814 -0.234454 0.204983 -0.499922" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122977 0.05 0.001" pos="0.186925 -0.950556 0.717411" quat="0.600064 -0.19909 -0.499442 -0.592322" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.047946 0.0164178 0.001" pos="-0.171925 -0.371136 0.605461" quat="0.40505 -0.203668 -0.131438 0.881577" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0749721 0.0267938 0.001" pos="0.189314 -0.768122 0.677493" quat="0.567727 -0.0685196 -0.263316 -0.776953" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0731073 0.0220377 0.001" pos="0.022547 -0.24781 0.627856" quat="0.382235 -0.051516 -0.171979 0.906458" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0845969 0.0380322 0.001" pos="0.249579 -0.73133 0.677976" quat="0.592127 0.534304 -0.165428 0.58012" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0522148 0.0183242 0.001" pos="-0.0750963 -0.406336 0.649191" quat="0.890598 0.389066 -0.154983 0.177324" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0682677 0.029431 0.001" pos="0.00123315 -0.496362 0.688925" quat="0.114808 -0.229043 -0.086795 -0.962718" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0693029 0.0287634 0.001" pos="0.0237306 -0.82955 0.800871" quat="0.187772 -0.235333 0.111729 -0.947036" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.114316 0.038984 0.001" pos="0.288222 -0.762442 0.724319" quat="0.729809 -0.31872 -0.203453 -0.569565" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.054331 0.0205181 0.001" pos="0.096305 -0.256755 0.564609" quat="0.722331 -0.319602 0.094897 0.605877" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.123146 0.05 0.001" pos="0.389345 -0.826281 0.603577" quat="0.985712 -0.0754405 -0.0938142 0.117811" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0560781 0.0168498 0.001" pos="0.125126 -0.314691 0.677504" quat="0.893196 0.0359209 -0.448141 0.00898384" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118118 0.0423463 0.001" pos="0.0256056 -0.29185 0.73094" quat="0.387188 0.392913 -0.377131 0.74396" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.106152 0.0406609 0.001" pos="-0.221506 -0.330775 0.582148" quat="0.323084 0.00177005 0.337531 0.88413" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0407457 0.015 0.001" pos="0.0852494 -0.846519 0.746853" quat="0.656117 0.0558225 0.207558 -0.723405" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.120777 0.0487236 0.001" pos="0.38329 -0.691841 0.633381" quat="0.969856 0.145844 0.186507 0.0576514" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0524576 0.0194093 0.001" pos="-0.147687 -0.358041 0.614136" quat="0.504919 -0.265336 -0.214564 0.792853" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0415569 0.017727 0.001" pos="0.310742 -0.618709 0.668442" quat="0.820511 0.0291174 -0.108888 0.560409" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0875553 0.0353141 0.001" pos="0.12363 -0.260347 0.680471" quat="0.824188 0.401801 0.187974 0.352046" material="leaf"/>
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
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0222547 -0.343223 0.598999" quat="0.985129 -0.0495683 0.164513 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183711 0.0183711 0.0238415" pos="0 0 -0.00424903" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0148024 0.0148024 0.0225028" pos="0 0 0.00558776" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0260905 -9.28226e-05 -0.00187277 0.0585913" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-9.28226e-05 -0.00187277 0.0585913 -0.00037129 -0.00749109 0.0910921" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00037129 -0.00749109 0.0910921 -0.000835404 -0.0168549 0.123593" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0106884 -0.0744768 0.606629" xyaxes="-0.998008 -0.0630884 0 -0.00186026 0.0294278 0.999565" fovy="69.4"/>
  </worldbody>
</mujoco>
