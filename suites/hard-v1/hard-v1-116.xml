<mujoco model="hard-v1-116">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.312569" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.312569 -0.0700559 -0.574027 0.453195" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0700559 -0.574027 0.453195 -0.116832 -0.535892 0.568142" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.116832 -0.535892 0.568142 -0.189475 -0.517118 0.623326" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.116832 -0.535892 0.568142 -0.127418 -0.498186 0.636545" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.116832 -0.535892 0.568142 -0.124813 -0.501611 0.643102" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0700559 -0.574027 0.453195 -0.10919 -0.644732 0.528385" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.10919 -0.644732 0.528385 -0.132967 -0.672819 0.59175" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.10919 -0.644732 0.528385 -0.166181 -0.671527 0.569374" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.10919 -0.644732 0.528385 -0.108929 -0.692754 0.593868" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.312569 0.0354699 -0.578782 0.483937" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0354699 -0.578782 0.483937 0.00427319 -0.611522 0.621272" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.00427319 -0.611522 0.621272 0.0362112 -0.622402 0.708288" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.00427319 -0.611522 0.621272 -0.0033609 -0.599624 0.733026" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0354699 -0.578782 0.483937 -0.0131686 -0.682207 0.583944" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0131686 -0.682207 0.583944 -0.0397055 -0.731662 0.686339" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0131686 -0.682207 0.583944 -0.0406609 -0.773346 0.609034" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0131686 -0.682207 0.583944 0.000405403 -0.742929 0.667239" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0354699 -0.578782 0.483937 0.0658436 -0.539418 0.625105" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0658436 -0.539418 0.625105 0.0711515 -0.458933 0.711562" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0658436 -0.539418 0.625105 0.068672 -0.484239 0.713694" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.312569 0.0674861 -0.473384 0.446016" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0674861 -0.473384 0.446016 0.0624448 -0.475495 0.547318" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0624448 -0.475495 0.547318 0.0359647 -0.445102 0.608232" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0624448 -0.475495 0.547318 0.0970408 -0.454437 0.604627" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0674861 -0.473384 0.446016 0.107852 -0.467379 0.551011" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.107852 -0.467379 0.551011 0.145971 -0.488536 0.629221" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.107852 -0.467379 0.551011 0.113279 -0.435878 0.628453" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.107852 -0.467379 0.551011 0.158171 -0.465372 0.597067" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0674861 -0.473384 0.446016 0.0804218 -0.452456 0.550803" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0804218 -0.452456 0.550803 0.101827 -0.400259 0.607739" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0804218 -0.452456 0.550803 0.0578527 -0.430634 0.625438" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.312569 -0.0425964 -0.467247 0.501283" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0425964 -0.467247 0.501283 -0.0438496 -0.453849 0.62597" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0438496 -0.453849 0.62597 -0.0475804 -0.401569 0.705823" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0438496 -0.453849 0.62597 -0.0874269 -0.438698 0.700163" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0438496 -0.453849 0.62597 -0.0143957 -0.453367 0.711471" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0425964 -0.467247 0.501283 -0.0495291 -0.378709 0.594178" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0495291 -0.378709 0.594178 -0.0393228 -0.308382 0.637489" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0495291 -0.378709 0.594178 -0.0290943 -0.307172 0.624574" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0425964 -0.467247 0.501283 -0.145441 -0.413785 0.581556" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.145441 -0.413785 0.581556 -0.188273 -0.345404 0.659714" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.145441 -0.413785 0.581556 -0.214217 -0.33946 0.615909" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.0475804 -0.401569 0.705823 0.00893202 -0.359039 0.681654" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0625027 0.0237144 0.001" pos="-0.063107 -0.325341 0.676394" quat="0.477182 0.363608 -0.437517 0.669825" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0657292 0.0220481 0.001" pos="-0.19058 -0.440298 0.646782" quat="0.698101 0.0274152 -0.186484 0.690744" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0452007 0.0191277 0.001" pos="0.0167874 -0.676535 0.726079" quat="0.581849 -0.0112386 -0.238939 -0.777325" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.124173 0.0431438 0.001" pos="-0.150921 -0.241279 0.58548" quat="0.686289 0.323264 0.453075 0.46822" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0724943 0.022673 0.001" pos="0.189304 -0.398059 0.559067" quat="0.890673 -0.00191242 0.124293 0.437321" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0653102 0.021396 0.001" pos="0.0969551 -0.659626 0.676084" quat="0.963711 0.0193195 0.0588606 -0.259661" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0766307 0.0250862 0.001" pos="-0.155123 -0.285198 0.594143" quat="0.488971 -0.648164 -0.436979 0.387092" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.102537 0.0345212 0.001" pos="0.157425 -0.522314 0.739151" quat="0.900545 0.261002 -0.347666 0.00505761" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0450257 0.017816 0.001" pos="-0.0403853 -0.263913 0.584519" quat="0.392854 -0.501612 -0.122364 0.760972" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0445921 0.015 0.001" pos="0.0577199 -0.437854 0.647255" quat="-0.0925063 -0.16504 0.503908 -0.842782" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122079 0.0414349 0.001" pos="-0.194669 -0.761518 0.479663" quat="0.356272 0.403945 -0.2182 -0.81381" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.123609 0.0377416 0.001" pos="-0.151032 -0.256928 0.596553" quat="0.31591 -0.124594 -0.144787 0.929362" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0406048 0.0166553 0.001" pos="-0.0205099 -0.777778 0.666322" quat="0.730743 0.323611 -0.185819 -0.57163" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0834055 0.0267729 0.001" pos="0.0829847 -0.518814 0.676433" quat="0.644474 -0.141818 -0.451672 -0.600444" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0779289 0.0287627 0.001" pos="-0.0298184 -0.789946 0.585447" quat="0.613456 0.0870995 0.142315 -0.771901" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.108539 0.0393274 0.001" pos="-0.206105 -0.410193 0.625892" quat="0.411371 0.0419641 0.25838 0.873071" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0601624 0.0242376 0.001" pos="0.134151 -0.352626 0.563224" quat="0.848201 -0.132894 0.206346 0.469378" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.11364 0.0366884 0.001" pos="0.188238 -0.439595 0.681952" quat="0.942804 -0.271579 -0.06103 0.183413" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0490314 0.0194218 0.001" pos="-0.158243 -0.541548 0.667205" quat="0.469944 -0.164941 -0.392729 -0.773118" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.121628 0.0371956 0.001" pos="-0.0272125 -0.511086 0.768808" quat="0.550913 -0.512775 -0.132545 -0.644971" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0652258 0.02329 0.001" pos="-0.178349 -0.661223 0.601805" quat="0.131355 0.225564 -0.303262 0.91646" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0520847 0.0202923 0.001" pos="-0.100498 -0.768887 0.615987" quat="0.124326 -0.027319 -0.507097 -0.852437" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.119033 0.0366575 0.001" pos="0.198312 -0.367507 0.528912" quat="0.934414 0.183247 0.222556 0.209191" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0518292 0.020834 0.001" pos="0.0188573 -0.75279 0.704528" quat="0.842702 0.462576 -0.265669 -0.0727753" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119848 0.0495465 0.001" pos="-0.113361 -0.699759 0.703304" quat="0.0101833 0.325862 0.0757036 0.942326" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.106355 0.0451126 0.001" pos="0.143876 -0.326288 0.595178" quat="0.788615 -0.0922709 0.0238438 0.607458" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0580681 0.0202969 0.001" pos="-0.0124056 -0.495641 0.601365" quat="0.300613 -0.0353449 -0.33078 -0.893849" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0414771 0.015 0.001" pos="0.0352553 -0.485854 0.737767" quat="0.120578 -0.420446 -0.0194603 -0.899059" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0658422 0.0229742 0.001" pos="-0.125857 -0.307766 0.684592" quat="0.920529 0.08758 -0.197619 0.325426" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0514332 0.0175677 0.001" pos="0.16317 -0.405726 0.62589" quat="0.693058 0.239362 -0.079784 0.675285" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0502396 0.0176867 0.001" pos="0.150511 -0.517248 0.629571" quat="0.63896 -0.309246 -0.146085 -0.689026" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.108692 0.03856 0.001" pos="-0.0359338 -0.341182 0.756188" quat="0.841275 0.0201768 -0.257812 0.474745" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0837704 0.0332635 0.001" pos="0.0414488 -0.383844 0.637787" quat="0.3432 0.358238 0.246854 0.832431" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0845975 0.0264161 0.001" pos="0.0273463 -0.532119 0.64206" quat="0.554025 -0.281303 -0.217745 -0.75267" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0680779 0.0302268 0.001" pos="0.0109966 -0.5307 0.719185" quat="0.794843 -0.181062 0.0304698 -0.578371" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0981106 0.0367569 0.001" pos="0.00862297 -0.848285 0.542938" quat="0.802156 0.262084 0.194342 -0.50009" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0868454 0.0276676 0.001" pos="-0.293296 -0.363076 0.675586" quat="0.236559 -0.236243 -0.37501 -0.864637" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0440326 0.017005 0.001" pos="0.0950176 -0.515673 0.756152" quat="0.823406 -0.212477 -0.331239 -0.408822" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0696317 0.0270409 0.001" pos="0.152111 -0.443954 0.731149" quat="0.937081 -0.316521 -0.139474 0.0473299" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0502304 0.0211689 0.001" pos="0.0335936 -0.430688 0.701174" quat="0.466741 -0.115205 -0.0107964 0.876792" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0585798 0.0227498 0.001" pos="0.101277 -0.653657 0.696792" quat="0.973259 0.00324923 0.0652498 -0.220224" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.120546 0.0380697 0.001" pos="-0.0858214 -0.65143 0.741515" quat="-0.0338333 -0.32918 0.47106 -0.817679" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0605006 0.0261118 0.001" pos="-0.023466 -0.568716 0.697336" quat="0.424965 0.241595 -0.207875 0.847246" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110734 0.0385922 0.001" pos="0.0820033 -0.511428 0.760296" quat="0.914622 -0.0541186 -0.140764 0.375131" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119798 0.0376698 0.001" pos="-0.206051 -0.22609 0.59956" quat="0.641468 -0.15025 0.176547 0.731283" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0587079 0.019378 0.001" pos="-0.0306271 -0.520313 0.735656" quat="0.627596 -0.0460423 -0.235302 -0.7407" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0765272 0.0307614 0.001" pos="0.145141 -0.400087 0.603469" quat="0.931317 0.122175 -0.167661 0.299353" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.102165 0.0446208 0.001" pos="-0.186195 -0.283702 0.56011" quat="0.516481 -0.369271 -0.0985216 0.766277" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0560052 0.02089 0.001" pos="-0.148406 -0.734193 0.558708" quat="0.640176 0.301482 -0.319338 -0.630323" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0645864 0.0221163 0.001" pos="0.0280305 -0.396868 0.692213" quat="0.951259 0.247994 -0.0590289 0.173555" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0817374 0.0316485 0.001" pos="-0.21153 -0.451468 0.626509" quat="0.251749 -0.0433491 0.0397153 0.966005" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0535459 0.0227413 0.001" pos="-0.150824 -0.621434 0.633454" quat="0.546464 0.266691 -0.179249 0.773384" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0449577 0.0150797 0.001" pos="0.040187 -0.482376 0.752434" quat="0.191347 -0.457642 -0.075934 -0.864977" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0583924 0.0216518 0.001" pos="-0.00049813 -0.668084 0.759321" quat="0.712521 0.108707 -0.343294 -0.602201" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0663503 0.0238613 0.001" pos="0.13653 -0.482415 0.673316" quat="0.362981 -0.487978 -0.324467 -0.724461" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.051732 0.020564 0.001" pos="-0.188453 -0.279842 0.618146" quat="0.819686 -0.0334669 -0.0558905 0.569097" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.121706 0.05 0.001" pos="0.108968 -0.414486 0.679498" quat="0.960933 -0.23261 0.00596932 0.149881" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0753087 0.0308154 0.001" pos="-0.0197265 -0.450658 0.775682" quat="0.716887 -0.374134 -0.278338 -0.51829" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0946871 0.0299111 0.001" pos="-0.0555727 -0.834915 0.646352" quat="0.493069 0.0413666 0.120907 -0.860554" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0657321 0.0281446 0.001" pos="0.0291146 -0.52787 0.765489" quat="0.282957 -0.419812 0.00209762 -0.862374" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0800452 0.0344199 0.001" pos="-0.169562 -0.511011 0.71296" quat="0.754697 0.0875794 -0.637874 0.126011" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0510827 0.0191203 0.001" pos="0.166847 -0.404977 0.618557" quat="0.792373 -0.603413 -0.0436655 -0.078301" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0688905 0.0302206 0.001" pos="-0.245332 -0.566411 0.591968" quat="0.215338 0.254929 -0.360049 -0.871209" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0596876 0.0258937 0.001" pos="-0.0365975 -0.462377 0.609993" quat="0.116445 0.000440593 -0.118175 -0.986141" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0453429 0.0174921 0.001" pos="0.0140725 -0.755443 0.620807" quat="0.901011 -0.0323569 -0.23775 -0.361395" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.103985 0.0354105 0.001" pos="-0.281931 -0.57151 0.57511" quat="0.289819 0.110351 0.317799 -0.896009" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0595624 0.0228207 0.001" pos="0.022111 -0.384571 0.707492" quat="0.965379 0.178221 -0.0583002 0.181332" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.111067 0.0460801 0.001" pos="-0.124208 -0.24783 0.579965" quat="0.409505 -0.105719 0.166157 0.890798" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0699928 0.0313091 0.001" pos="0.181184 -0.472089 0.664531" quat="0.94592 -0.0686076 -0.206952 -0.240208" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0422406 0.015 0.001" pos="0.0989847 -0.466177 0.636755" quat="0.829953 -0.319453 -0.242497 -0.387716" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0559902 0.0171049 0.001" pos="0.210421 -0.48068 0.554954" quat="0.855939 0.434101 0.180682 -0.215126" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0605609 0.0219648 0.001" pos="0.148634 -0.395081 0.59369" quat="0.767343 0.119267 -0.0717742 0.625946" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0951833 0.0364904 0.001" pos="0.14325 -0.597095 0.627395" quat="0.69563 -0.128301 0.103388 -0.699249" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.106437 0.043806 0.001" pos="-0.0403421 -0.83103 0.62163" quat="0.57669 0.351026 -0.240724 -0.697325" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0708266 0.0291689 0.001" pos="0.187807 -0.385346 0.602157" quat="0.674286 0.471598 0.291296 0.487934" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.115565 0.0370526 0.001" pos="-0.154811 -0.272539 0.6521" quat="0.266305 -0.0203323 -0.490083 0.829751" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0417363 0.015 0.001" pos="-0.187755 -0.315975 0.611071" quat="0.621053 -0.109063 0.246734 0.735881" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.120366 0.05 0.001" pos="-0.192861 -0.775542 0.497108" quat="0.533908 0.211498 0.0806966 -0.814677" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.104436 0.0340945 0.001" pos="-0.159572 -0.386072 0.761653" quat="0.693386 -0.337101 -0.479321 -0.419322" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0407075 0.0156867 0.001" pos="-0.0124917 -0.75884 0.555107" quat="0.729801 0.284755 0.270987 -0.559348" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0550545 0.0193832 0.001" pos="-0.225516 -0.57467 0.640545" quat="0.454855 -0.189403 0.0902044 -0.865504" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0994458 0.0395483 0.001" pos="-0.158057 -0.77724 0.546014" quat="0.647177 0.209188 -0.154917 -0.716521" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0576564 0.0206985 0.001" pos="-0.212857 -0.379327 0.719075" quat="0.439019 -0.371594 -0.279896 -0.76866" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0562476 0.020301 0.001" pos="-0.000656897 -0.56091 0.705565" quat="0.573436 0.125131 -0.292335 0.755019" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.117341 0.048872 0.001" pos="-0.0119445 -0.221352 0.525638" quat="0.653936 -0.37134 0.216385 0.622617" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0785304 0.03243 0.001" pos="-0.112548 -0.362158 0.697547" quat="0.89442 -0.0291588 -0.440577 0.071093" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0529757 0.0172888 0.001" pos="-0.0460214 -0.672173 0.710058" quat="0.609323 0.200971 -0.321899 0.696216" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0580989 0.0212134 0.001" pos="-0.0985484 -0.265671 0.634085" quat="0.276798 -0.135192 -0.3483 0.885321" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0615772 0.0239491 0.001" pos="-0.00975214 -0.255663 0.590487" quat="0.781986 -0.285649 0.204224 0.51497" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0650123 0.0219345 0.001" pos="-0.0567889 -0.526468 0.667887" quat="0.892112 0.343747 -0.293106 -0.00792593" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0966908 0.0312122 0.001" pos="0.142881 -0.392835 0.664933" quat="0.801099 0.427577 0.328583 0.259714" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0738791 0.0323221 0.001" pos="-0.0835134 -0.659736 0.698591" quat="0.390618 0.231131 -0.124026 0.882391" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0971933 0.0294741 0.001" pos="0.0206746 -0.518679 0.778341" quat="0.00905021 -0.531819 0.262634 -0.805053" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0456907 0.0154638 0.001" pos="0.0108051 -0.734185 0.71989" quat="0.791697 -0.53791 -0.226663 -0.180257" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0524574 0.0188798 0.001" pos="0.143264 -0.50144 0.618931" quat="0.791613 0.464716 -0.291747 -0.268833" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121936 0.0487779 0.001" pos="-0.0260064 -0.322119 0.724137" quat="0.610878 0.341882 0.159626 0.696035" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0712702 0.0231743 0.001" pos="0.172326 -0.415327 0.561708" quat="0.992608 0.0237396 0.0641916 0.10023" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0772942 0.0301162 0.001" pos="-0.0713056 -0.317129 0.677097" quat="0.568346 0.220119 0.509172 0.60768" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0971537 0.0383345 0.001" pos="-0.164677 -0.580767 0.710599" quat="0.523087 -0.21813 -0.27003 -0.778385" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0734766 0.0294908 0.001" pos="-0.051694 -0.789277 0.614199" quat="0.549045 0.238031 -0.121831 -0.791864" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0999507 0.0301553 0.001" pos="-0.105029 -0.465345 0.776263" quat="0.270048 -0.418225 0.0271601 -0.866848" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0861132 0.0272268 0.001" pos="0.176039 -0.371602 0.552312" quat="0.883433 -0.354405 0.0731813 0.297637" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.103573 0.0356743 0.001" pos="-0.110878 -0.797817 0.525366" quat="0.383129 0.171856 0.522216 -0.742272" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.096842 0.0396504 0.001" pos="-0.0905456 -0.58012 0.691561" quat="0.584391 -0.550316 -0.092558 -0.589128" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.120391 0.0402514 0.001" pos="0.0575511 -0.564911 0.708909" quat="0.878465 -0.0987141 0.0112635 -0.467364" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0983886 0.0301785 0.001" pos="0.131181 -0.559021 0.58943" quat="0.86501 -0.194334 -0.079568 -0.455698" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0944561 0.0374616 0.001" pos="0.0442318 -0.502999 0.752501" quat="0.80485 0.263858 0.0625338 0.527905" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.109993 0.0475999 0.001" pos="0.0555643 -0.534243 0.695317" quat="0.569179 -0.408512 0.0207952 -0.713247" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0653559 0.0288721 0.001" pos="-0.176414 -0.278878 0.637006" quat="0.809974 -0.147165 -0.286575 0.490061" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0675289 0.0240138 0.001" pos="-0.120863 -0.510313 0.698686" quat="0.326603 -0.357236 0.490707 -0.724513" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0950469 0.0290354 0.001" pos="-0.0672259 -0.821782 0.64133" quat="0.362274 0.263975 -0.397511 -0.800662" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0744656 0.0272764 0.001" pos="-0.192767 -0.439388 0.619917" quat="0.367053 -0.00747843 0.23484 0.900037" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0699448 0.0286068 0.001" pos="0.196387 -0.424977 0.642229" quat="0.980663 0.1658 -0.0696338 0.0772065" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0529047 0.0204219 0.001" pos="-0.0615736 -0.256703 0.592808" quat="0.494786 -0.126624 0.263274 0.818438" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.10132 0.0441164 0.001" pos="0.106881 -0.379258 0.681299" quat="0.805867 0.121728 0.251637 0.521958" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0761705 0.0287486 0.001" pos="-0.00258271 -0.785198 0.673093" quat="0.770802 -0.240421 -0.383234 -0.448547" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0721026 0.022801 0.001" pos="-0.156357 -0.577265 0.660553" quat="0.444813 -0.315158 -0.0941275 -0.833041" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.110437 0.0408503 0.001" pos="0.166824 -0.452244 0.634945" quat="0.903848 0.28809 0.136824 0.285206" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0581138 0.0211797 0.001" pos="-0.0819109 -0.678619 0.702243" quat="0.413446 0.0859335 -0.40272 0.812093" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0737691 0.0309556 0.001" pos="-0.134554 -0.366287 0.682117" quat="0.468153 0.0978582 0.363141 0.799616" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.120185 0.05 0.001" pos="-0.157502 -0.224019 0.612652" quat="0.783316 -0.23695 -0.175675 0.547183" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0866448 0.0301654 0.001" pos="0.0798836 -0.547895 0.675553" quat="0.420306 -0.0943561 -0.414252 -0.80177" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0688876 0.0227489 0.001" pos="0.177975 -0.545662 0.577931" quat="0.794353 0.396623 -0.0921825 -0.450772" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.124694 0.0433144 0.001" pos="-0.00897227 -0.780183 0.560866" quat="0.916144 0.136362 0.0337268 -0.37543" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0742119 0.0331643 0.001" pos="-0.182707 -0.437759 0.660485" quat="0.717264 0.0927103 -0.221562 0.6541" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0471334 0.0161981 0.001" pos="0.137895 -0.365339 0.574245" quat="0.872171 -0.218737 0.150219 0.410982" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.108419 0.0333866 0.001" pos="-0.0649211 -0.401152 0.559754" quat="0.182465 -0.182193 -0.183489 0.948601" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0742758 0.0273979 0.001" pos="-0.201205 -0.724424 0.567278" quat="0.338662 0.0305531 0.30718 -0.888828" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0572012 0.019368 0.001" pos="0.0839076 -0.416945 0.692423" quat="0.777462 -0.0325833 0.164059 0.60628" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0955845 0.03031 0.001" pos="0.150798 -0.481213 0.784972" quat="0.816728 -0.439401 -0.263708 -0.265219" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0584886 0.0194676 0.001" pos="-0.150486 -0.467697 0.681795" quat="0.181459 0.100581 -0.111868 -0.971824" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.100442 0.0330358 0.001" pos="0.152173 -0.603809 0.63006" quat="0.724712 0.0406647 -0.0435332 -0.686472" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.118052 0.0379072 0.001" pos="-0.154286 -0.37908 0.781175" quat="0.656514 -0.433546 -0.422203 -0.450302" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.124528 0.05 0.001" pos="0.215685 -0.347567 0.565775" quat="0.82334 -0.280099 -0.0850732 0.486229" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0419423 0.018511 0.001" pos="-0.183294 -0.487762 0.639959" quat="0.0906428 0.033877 0.0409561 0.994464" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0673404 0.0290403 0.001" pos="-0.0993437 -0.267817 0.608318" quat="0.378422 -0.0699681 0.159068 0.909175" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0572454 0.0205632 0.001" pos="-0.196654 -0.507474 0.654971" quat="0.13207 -0.0581904 -0.629014 -0.76388" material="leaf"/>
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
    <body name="avocado" pos="0.00232531 -0.331353 0.579858" quat="0.996199 0.0823733 -0.0283219 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0223414 0.0223414 0.0350318" pos="0 0 -0.00429418" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0192084 0.0192084 0.0336789" pos="0 0 0.00564714" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.037326 0.0013855 -0.00118152 0.0596915" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0013855 -0.00118152 0.0596915 0.00554201 -0.0047261 0.082057" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00554201 -0.0047261 0.082057 0.0124695 -0.0106337 0.104422" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0320703 -0.068938 0.578104" xyaxes="-0.993637 0.11263 0 0.000748182 0.00660059 0.999978" fovy="69.4"/>
  </worldbody>
</mujoco>
