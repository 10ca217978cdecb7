<mujoco model="hard-v1-160">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.24868" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.24868 -0.0346235 -0.469452 0.404363" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0346235 -0.469452 0.404363 -0.0223051 -0.454222 0.5235" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0223051 -0.454222 0.5235 0.00828679 -0.404849 0.584505" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0223051 -0.454222 0.5235 -0.0229082 -0.458905 0.619719" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0223051 -0.454222 0.5235 0.00284864 -0.446049 0.60488" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0346235 -0.469452 0.404363 -0.0288186 -0.400944 0.503151" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0288186 -0.400944 0.503151 -0.0354589 -0.32689 0.538721" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0288186 -0.400944 0.503151 -0.0360469 -0.319389 0.543279" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0346235 -0.469452 0.404363 -0.0770699 -0.469426 0.502439" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0770699 -0.469426 0.502439 -0.0920638 -0.487039 0.570499" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0770699 -0.469426 0.502439 -0.105656 -0.490633 0.575471" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0770699 -0.469426 0.502439 -0.10243 -0.485097 0.574589" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.24868 -0.0445601 -0.620282 0.467229" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0445601 -0.620282 0.467229 -0.0402681 -0.719735 0.620384" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0402681 -0.719735 0.620384 0.0171213 -0.765059 0.734699" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0402681 -0.719735 0.620384 -0.0039744 -0.794347 0.732033" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0402681 -0.719735 0.620384 -0.0447559 -0.735333 0.736578" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0445601 -0.620282 0.467229 -0.0497831 -0.633401 0.625611" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0497831 -0.633401 0.625611 -0.0966862 -0.626876 0.72385" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0497831 -0.633401 0.625611 -0.08124 -0.658079 0.720915" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0497831 -0.633401 0.625611 -0.0458539 -0.693341 0.728538" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.24868 0.0667851 -0.557076 0.41694" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0667851 -0.557076 0.41694 0.0339175 -0.549007 0.531564" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.0339175 -0.549007 0.531564 0.00571388 -0.556603 0.618301" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.0339175 -0.549007 0.531564 0.0259572 -0.555484 0.607416" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0667851 -0.557076 0.41694 0.168644 -0.539841 0.51051" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.168644 -0.539841 0.51051 0.264443 -0.502588 0.534879" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.168644 -0.539841 0.51051 0.204573 -0.528876 0.586558" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.168644 -0.539841 0.51051 0.193653 -0.527067 0.599718" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.003" fromto="-0.0679657 -0.630872 0.663695 -0.0207729 -0.353273 0.667789" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0726142 0.0249134 0.001" pos="0.0337891 -0.275742 0.522447" quat="0.78898 0.522205 0.252129 0.203085" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0725988 0.0256478 0.001" pos="0.26812 -0.481316 0.5938" quat="0.910102 0.311067 0.121046 0.245561" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.104012 0.0319463 0.001" pos="-0.191373 -0.693359 0.699332" quat="0.152354 0.0767199 -0.0631255 -0.98332" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0870162 0.0269997 0.001" pos="-0.0294488 -0.835438 0.747201" quat="0.757769 0.0255884 -0.0957702 -0.64495" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0788888 0.0246348 0.001" pos="0.011759 -0.64315 0.777544" quat="0.747467 0.500145 -0.144436 0.412657" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.10987 0.0445561 0.001" pos="-0.110394 -0.270015 0.464216" quat="0.268021 -0.349892 -0.154825 0.884177" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0822095 0.0308714 0.001" pos="0.0185927 -0.651008 0.618264" quat="0.644544 -0.211587 0.122923 -0.72435" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0456015 0.0154885 0.001" pos="-0.0444443 -0.703973 0.630327" quat="0.699347 -0.219532 0.375822 -0.566989" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.123111 0.0396706 0.001" pos="0.244738 -0.443475 0.420611" quat="0.770413 -0.286211 0.268889 0.502241" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0444016 0.016528 0.001" pos="-0.0398724 -0.70214 0.703729" quat="0.40448 0.429151 -0.121194 0.79846" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121587 0.0379702 0.001" pos="-0.208499 -0.554877 0.556187" quat="0.264014 0.018047 0.0684071 -0.961921" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.103102 0.0437065 0.001" pos="0.0250547 -0.82454 0.714946" quat="0.873864 -0.159238 -0.00577133 -0.459316" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0700498 0.0272726 0.001" pos="0.0432274 -0.842506 0.713582" quat="0.808487 -0.0798963 0.1918 -0.550616" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.082252 0.030961 0.001" pos="0.0192919 -0.463462 0.63451" quat="0.650582 0.199806 -0.0266105 0.732197" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0516748 0.0210905 0.001" pos="0.01056 -0.80148 0.658767" quat="0.742316 -0.355975 0.366119 -0.433826" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0651887 0.0254484 0.001" pos="-0.159309 -0.660073 0.709325" quat="0.00808946 0.0428334 -0.318638 -0.946874" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.121945 0.0478776 0.001" pos="0.127603 -0.412829 0.613581" quat="0.527884 0.0642512 -0.15637 0.832322" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110403 0.0487519 0.001" pos="-0.144596 -0.4615 0.626442" quat="-0.0267722 -0.116308 0.341543 -0.932257" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0428409 0.015 0.001" pos="-0.0546366 -0.768819 0.701002" quat="0.378819 -0.121351 -0.437263 -0.80658" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0498134 0.0220995 0.001" pos="-0.0681982 -0.462137 0.619091" quat="0.849168 -0.249318 -0.44931 0.121962" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0949 0.0387279 0.001" pos="-0.147599 -0.70863 0.695548" quat="0.0460895 0.13524 0.273715 0.951139" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0679726 0.0236278 0.001" pos="0.0341793 -0.700132 0.749347" quat="0.910209 0.392183 -0.132535 0.0121475" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0629193 0.0206926 0.001" pos="0.26294 -0.580438 0.588997" quat="0.83813 0.414823 -0.171942 -0.309671" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0785668 0.0255437 0.001" pos="-0.00778999 -0.303996 0.631139" quat="0.775748 0.221843 -0.531441 0.258015" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0718859 0.0217117 0.001" pos="0.142342 -0.496175 0.63465" quat="0.263147 0.295903 -0.153736 0.905295" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.114953 0.04603 0.001" pos="-0.148374 -0.447179 0.592839" quat="0.0508465 0.11523 -0.136507 0.9826" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.101754 0.0360809 0.001" pos="-0.0542308 -0.844537 0.781269" quat="0.413155 0.158481 -0.702952 -0.556817" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0566079 0.023628 0.001" pos="-0.162444 -0.483648 0.568729" quat="0.000964101 0.0273007 0.500143 0.865512" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.107044 0.0419175 0.001" pos="-0.0466738 -0.696365 0.800219" quat="0.381347 0.39802 -0.198713 0.81035" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.114266 0.0423794 0.001" pos="0.312282 -0.589276 0.471093" quat="0.912603 0.214122 0.141725 -0.318153" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0593173 0.0197815 0.001" pos="-0.0636516 -0.829637 0.712499" quat="0.348908 -0.192622 0.31929 -0.859775" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.096457 0.0391031 0.001" pos="-0.0105389 -0.631894 0.735127" quat="0.80341 -0.0166961 -0.252912 0.538784" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0520774 0.0167096 0.001" pos="0.00441354 -0.749106 0.776254" quat="0.702448 0.301511 -0.32607 0.556181" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0480118 0.0166489 0.001" pos="-0.0442262 -0.524638 0.555959" quat="0.899461 0.139304 -0.187124 -0.369525" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.071043 0.0284742 0.001" pos="0.142287 -0.519269 0.645138" quat="-0.0573727 0.3671 0.289909 0.881986" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0923487 0.0307751 0.001" pos="-0.0881647 -0.317614 0.630341" quat="0.233946 0.444984 -0.2944 0.812765" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.070101 0.0255649 0.001" pos="-0.127071 -0.549386 0.719501" quat="0.548293 0.00467641 -0.0258407 0.835874" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0749982 0.0267334 0.001" pos="-0.0884047 -0.572361 0.578022" quat="0.749036 -0.0646682 -0.0167293 -0.659153" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0521902 0.0170984 0.001" pos="0.068419 -0.393196 0.56139" quat="0.860801 -0.475715 0.0595616 0.170792" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102322 0.0442326 0.001" pos="-0.125577 -0.409226 0.60204" quat="0.176114 0.17364 0.200462 0.947971" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0834117 0.0288321 0.001" pos="-0.152413 -0.54775 0.525049" quat="0.380905 0.0855308 -0.0879248 -0.916442" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0815388 0.0286042 0.001" pos="0.104239 -0.508915 0.630213" quat="0.919908 -0.227007 -0.255403 0.192373" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0695093 0.0243637 0.001" pos="0.0181223 -0.637742 0.638408" quat="0.751258 -0.0950024 -0.0763227 -0.64866" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0627929 0.0206942 0.001" pos="-0.16601 -0.66085 0.714271" quat="0.201935 0.116859 -0.240394 -0.942219" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.098075 0.0381883 0.001" pos="-0.163923 -0.585493 0.555658" quat="0.460086 0.175149 -0.136824 -0.859606" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0553948 0.0210748 0.001" pos="0.161355 -0.483746 0.613849" quat="0.291388 0.368601 0.215984 0.855908" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0605659 0.0235749 0.001" pos="0.0606856 -0.475886 0.561517" quat="0.812518 0.557167 -0.0948762 -0.142755" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0981157 0.0321191 0.001" pos="0.0770234 -0.529424 0.615444" quat="0.911115 -0.0589517 -0.0453871 -0.405381" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.124553 0.0495086 0.001" pos="-0.0546556 -0.618085 0.600568" quat="0.770732 -0.297829 0.0976935 -0.554731" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.123068 0.0419691 0.001" pos="0.111692 -0.817956 0.655861" quat="0.813732 0.496366 0.00469487 -0.302389" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.069079 0.0274229 0.001" pos="-0.165141 -0.655102 0.71633" quat="0.0115851 -0.0303925 -0.210136 0.977131" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.124659 0.0407503 0.001" pos="0.319209 -0.478992 0.574727" quat="0.85822 0.478206 0.118959 0.143618" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.11343 0.0441456 0.001" pos="0.0991967 -0.484105 0.644879" quat="0.965118 -0.209248 -0.097128 -0.123808" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.105584 0.0327081 0.001" pos="0.0499508 -0.841212 0.644891" quat="0.854411 0.151512 0.0763436 -0.491119" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0414732 0.0163126 0.001" pos="-0.0585003 -0.303399 0.496518" quat="0.513401 -0.149998 0.408181 0.739803" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0630344 0.0253566 0.001" pos="-0.0388388 -0.719396 0.702569" quat="0.823093 -0.156047 -0.0107856 -0.54594" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.118019 0.0444664 0.001" pos="-0.165199 -0.383042 0.626194" quat="0.524092 0.03892 -0.304807 0.794296" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0407911 0.0174776 0.001" pos="0.00284308 -0.846339 0.712982" quat="0.74464 0.081298 0.159073 -0.643115" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.100833 0.044319 0.001" pos="-0.0254813 -0.541551 0.734821" quat="0.438147 0.722698 0.237101 0.479081" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110654 0.0355587 0.001" pos="0.0138753 -0.737096 0.670453" quat="0.870665 0.103188 -0.203029 -0.435975" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.119814 0.0401059 0.001" pos="0.0773424 -0.465419 0.599851" quat="0.104979 0.34129 0.519199 0.776488" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0479147 0.0153365 0.001" pos="-0.0816765 -0.474989 0.612615" quat="0.104202 -0.145061 0.254807 -0.950354" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0939038 0.0413504 0.001" pos="-0.14856 -0.745729 0.708409" quat="0.0469841 -0.112368 0.293644 -0.948124" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0829584 0.0297919 0.001" pos="-0.167864 -0.549645 0.548116" quat="0.365 -0.10172 0.424443 -0.82236" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104077 0.038821 0.001" pos="-0.072204 -0.60442 0.792049" quat="0.511497 0.363366 -0.209135 0.750065" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0560531 0.0217688 0.001" pos="0.065585 -0.723764 0.702858" quat="0.978812 0.0356057 -0.00450336 0.20159" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.118379 0.0406646 0.001" pos="-0.111403 -0.862099 0.726136" quat="0.34239 -0.126959 0.0842706 -0.927119" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.119997 0.0375878 0.001" pos="-0.0451634 -0.880158 0.767819" quat="0.435611 -0.282053 0.248054 -0.818021" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123879 0.0399623 0.001" pos="0.0168803 -0.741785 0.769348" quat="0.911173 0.135838 -0.250881 -0.297272" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0547788 0.0185608 0.001" pos="-0.0428899 -0.838168 0.695873" quat="0.50274 -0.183797 0.389375 -0.749572" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.074456 0.0245468 0.001" pos="0.0749367 -0.627289 0.627913" quat="0.863961 -0.164218 -0.0466095 -0.473742" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0543403 0.0233601 0.001" pos="-0.11229 -0.741163 0.745411" quat="0.0547738 -0.093463 -0.082728 -0.990667" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107538 0.0372478 0.001" pos="-0.136137 -0.495977 0.629236" quat="0.149341 -0.123422 0.0697669 -0.978569" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0433227 0.015 0.001" pos="-0.0106824 -0.727335 0.699621" quat="0.895067 -0.0803153 0.136699 -0.416795" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0985247 0.0390138 0.001" pos="0.0192424 -0.866786 0.694102" quat="0.687695 0.301063 -0.175836 -0.636803" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0972395 0.0382909 0.001" pos="0.0645683 -0.307721 0.549239" quat="0.947976 0.185234 -0.0685028 0.249674" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0489005 0.0164568 0.001" pos="0.059874 -0.734095 0.692641" quat="0.990153 0.0504989 0.0401071 0.124253" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.115672 0.0375959 0.001" pos="0.0976238 -0.785971 0.643736" quat="0.95983 0.227764 0.0440574 -0.157826" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.060889 0.0212218 0.001" pos="-0.0769211 -0.287637 0.49198" quat="0.440707 -0.169731 0.339378 0.813505" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.122004 0.0414355 0.001" pos="0.142531 -0.392176 0.561739" quat="0.993177 0.0683927 0.0842894 0.0426284" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.105389 0.0351199 0.001" pos="-0.14469 -0.519185 0.716569" quat="0.510435 -0.146322 -0.249528 0.809804" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.110559 0.0362722 0.001" pos="0.0111436 -0.890596 0.659641" quat="0.740092 0.220404 0.0508124 -0.633328" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.085033 0.0336521 0.001" pos="-0.0706228 -0.774668 0.799435" quat="0.0954179 0.41353 -0.0367406 0.904731" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0809478 0.0340405 0.001" pos="-0.103551 -0.543179 0.66223" quat="0.491286 -0.246192 -0.404472 0.731047" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0737899 0.0239879 0.001" pos="-0.18276 -0.462326 0.550263" quat="0.106336 0.0628385 0.591308 0.796931" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0807072 0.0324575 0.001" pos="0.268535 -0.501809 0.517283" quat="0.838731 0.501396 0.187067 0.100689" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108577 0.0358207 0.001" pos="0.29539 -0.59465 0.607332" quat="0.862101 -0.41731 0.0748909 -0.277535" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0424547 0.0151796 0.001" pos="0.25697 -0.551807 0.581111" quat="0.886459 0.412533 -0.0421628 -0.205499" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0921517 0.0402215 0.001" pos="-0.0438519 -0.439453 0.64262" quat="0.869457 -0.133129 -0.433604 0.195728" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.123038 0.0388123 0.001" pos="-0.176416 -0.709632 0.76913" quat="0.131055 0.0769912 -0.358624 0.921024" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118949 0.0465432 0.001" pos="0.13845 -0.431851 0.600966" quat="0.989316 -0.084383 -0.053035 -0.106401" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0616404 0.0262856 0.001" pos="0.0551565 -0.459585 0.590813" quat="0.936577 -0.135663 -0.198182 -0.255232" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0430729 0.015 0.001" pos="-0.141899 -0.629648 0.687795" quat="0.0512993 0.0867618 0.419619 -0.902087" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0504746 0.0207878 0.001" pos="0.0768006 -0.740325 0.732009" quat="0.9763 0.114414 0.020988 0.182501" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0634109 0.0197899 0.001" pos="-0.164974 -0.439074 0.583437" quat="0.304883 -0.078259 -0.422808 0.849797" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121079 0.05 0.001" pos="-0.0942163 -0.825278 0.759871" quat="0.389173 -0.126692 -0.356268 -0.83998" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0644627 0.0279541 0.001" pos="-0.102626 -0.665511 0.776671" quat="0.165196 0.339836 0.0663838 0.92348" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0450431 0.015 0.001" pos="-0.0858921 -0.606756 0.751728" quat="0.668586 0.119386 -0.261299 0.685902" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0943599 0.0410213 0.001" pos="-0.0665541 -0.832572 0.681536" quat="0.598136 -0.175926 0.143785 -0.768511" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0730999 0.0322368 0.001" pos="0.154589 -0.580985 0.630064" quat="0.390586 -0.322723 -0.149448 -0.849093" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0998301 0.0443177 0.001" pos="-0.195724 -0.650966 0.715552" quat="0.0316494 -0.022479 0.0284043 0.998842" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121292 0.0473841 0.001" pos="0.330412 -0.511419 0.422526" quat="0.894786 0.0655237 0.439748 -0.0410628" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0840042 0.0352413 0.001" pos="-0.0371912 -0.365304 0.648644" quat="0.623092 0.199055 0.00718689 0.756361" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.120367 0.0448177 0.001" pos="0.121134 -0.645176 0.628694" quat="0.880449 0.265919 -0.243404 -0.307979" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0866367 0.0299915 0.001" pos="0.00779229 -0.770962 0.697375" quat="0.859971 -0.161988 0.203732 -0.43898" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0941567 0.0369388 0.001" pos="-0.00370106 -0.717774 0.799851" quat="0.585997 0.436003 -0.217669 0.647402" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0818298 0.0269886 0.001" pos="-0.0221173 -0.445437 0.620171" quat="0.510874 0.770755 0.0172909 0.380322" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0661794 0.0225848 0.001" pos="0.211073 -0.603098 0.606263" quat="0.787728 0.14623 -0.3036 -0.515683" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0773648 0.0267571 0.001" pos="-0.0512185 -0.378946 0.632413" quat="0.329393 0.334748 0.271297 0.840144" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0909416 0.0313199 0.001" pos="-0.161599 -0.578602 0.556617" quat="0.485658 -0.010525 0.201648 -0.850508" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.122916 -0.335361 0.3" quat="0.922573 0 0 -0.385823" material="board"/>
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
    <body name="avocado" pos="-0.0129163 -0.375361 0.563839" quat="0.987601 -0.151839 -0.0398614 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191338 0.0191338 0.021779" pos="0 0 -0.00165262" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174007 0.0174007 0.0212583" pos="0 0 0.0021733" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0214316 6.89157e-05 -0.00113341 0.0496442" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="6.89157e-05 -0.00113341 0.0496442 0.000275663 -0.00453365 0.0778568" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000275663 -0.00453365 0.0778568 0.000620241 -0.0102007 0.106069" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0655858 0.00717138 0.520546" xyaxes="-0.990654 -0.136399 0 -0.0151974 0.110377 0.993774" fovy="69.4"/>
  </worldbody>
</mujoco>
