<mujoco model="hard-v2-282">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.340081" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.340081 0.0056131 -0.390032 0.557843" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0056131 -0.390032 0.557843 -0.0465703 -0.27342 0.669184" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0465703 -0.27342 0.669184 -0.0472308 -0.247091 0.679047" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0465703 -0.27342 0.669184 -0.0383336 -0.252551 0.704483" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0056131 -0.390032 0.557843 -0.0303192 -0.271085 0.643232" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0303192 -0.271085 0.643232 -0.0271764 -0.248675 0.690872" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0303192 -0.271085 0.643232 -0.0412265 -0.242199 0.653661" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.340081 -0.0497295 -0.590765 0.586983" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.0497295 -0.590765 0.586983 -0.0925607 -0.695644 0.731947" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.006" fromto="-0.0925607 -0.695644 0.731947 -0.139001 -0.717409 0.831072" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0925607 -0.695644 0.731947 -0.151027 -0.722935 0.844515" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00848528" fromto="-0.0497295 -0.590765 0.586983 -0.0723935 -0.680263 0.732003" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0723935 -0.680263 0.732003 -0.077626 -0.781708 0.811355" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0723935 -0.680263 0.732003 -0.140569 -0.701244 0.82241" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0723935 -0.680263 0.732003 -0.126232 -0.728573 0.817868" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.340081 0.127445 -0.563684 0.539412" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.127445 -0.563684 0.539412 0.268382 -0.539034 0.63863" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.268382 -0.539034 0.63863 0.394608 -0.49426 0.665871" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.268382 -0.539034 0.63863 0.377553 -0.542818 0.668162" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.268382 -0.539034 0.63863 0.350517 -0.578396 0.739669" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.127445 -0.563684 0.539412 0.191908 -0.554255 0.71989" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.191908 -0.554255 0.71989 0.271741 -0.500898 0.816001" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.191908 -0.554255 0.71989 0.220095 -0.507431 0.834224" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.191908 -0.554255 0.71989 0.276009 -0.584715 0.807628" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.127445 -0.563684 0.539412 0.18766 -0.548711 0.684371" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.18766 -0.548711 0.684371 0.24459 -0.512099 0.752279" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.18766 -0.548711 0.684371 0.236387 -0.484887 0.762584" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.203965 -0.527353 0.710543 -0.0288805 -0.315948 0.683096" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108557 0.039231 0.001" pos="-0.0878351 -0.823724 0.831563" quat="0.770915 0.24933 -0.335338 -0.4807" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0991261 0.0437093 0.001" pos="-0.0471443 -0.755692 0.888463" quat="0.838462 0.33483 -0.429951 -0.00356923" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.114914 0.04422 0.001" pos="-0.078452 -0.67238 0.915792" quat="0.799424 -0.0404569 -0.567359 0.193358" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0724236 0.0238574 0.001" pos="0.304523 -0.604609 0.807158" quat="0.259236 -0.430215 -0.147819 -0.851975" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.104683 0.0383388 0.001" pos="-0.0100857 -0.858298 0.755654" quat="0.831392 0.297825 0.0727983 -0.463452" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0889341 0.0375675 0.001" pos="-0.0839825 -0.668192 0.894678" quat="0.830809 0.133189 -0.481748 0.244817" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0676311 0.0278435 0.001" pos="0.260758 -0.477754 0.750925" quat="0.852831 0.346013 0.23691 0.311172" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0925983 0.0396309 0.001" pos="-0.0747902 -0.755612 0.910391" quat="0.909409 -0.12524 -0.330991 -0.218485" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0749129 0.0258272 0.001" pos="-0.102449 -0.281464 0.716162" quat="-0.0138765 -0.297768 0.472722 -0.829262" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0979888 0.0403083 0.001" pos="0.0236762 -0.830996 0.820018" quat="0.971418 0.0680572 -0.0549263 -0.220678" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0504323 0.0192775 0.001" pos="-0.164588 -0.782994 0.829279" quat="0.591126 -0.0863243 0.182375 -0.780934" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.111962 0.0385691 0.001" pos="0.450656 -0.59169 0.670016" quat="0.928303 0.103944 -0.0915198 -0.34507" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0674343 0.0238572 0.001" pos="0.281729 -0.481558 0.688101" quat="0.901579 -0.188208 0.199143 0.334778" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0795705 0.028742 0.001" pos="0.327651 -0.504058 0.758657" quat="0.986221 0.139148 -0.0069614 -0.0892018" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.100938 0.0414066 0.001" pos="-0.186651 -0.804302 0.829958" quat="0.137038 -0.0971423 -0.0652411 -0.98363" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0631031 0.0265969 0.001" pos="0.25387 -0.521667 0.88914" quat="0.572599 -0.240252 -0.61246 -0.489185" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0948222 0.0286886 0.001" pos="-0.24078 -0.677306 0.823047" quat="0.187728 -0.01931 0.0825154 0.978558" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.123924 0.0386125 0.001" pos="0.3242 -0.472522 0.873888" quat="0.392853 0.720492 0.292888 0.490688" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0897433 0.028861 0.001" pos="0.317301 -0.57451 0.874965" quat="0.830929 0.164432 -0.406505 -0.342451" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0469454 0.0173175 0.001" pos="0.28886 -0.511979 0.767921" quat="0.978964 -0.0138171 -0.0989109 -0.177922" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0619533 0.0194062 0.001" pos="-0.187936 -0.74837 0.7805" quat="0.21819 0.132434 0.308509 -0.916339" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0579692 0.0211366 0.001" pos="0.317196 -0.551255 0.842881" quat="0.896731 0.0856803 -0.239975 -0.361863" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.051256 0.0216111 0.001" pos="0.41574 -0.462452 0.720015" quat="0.806082 -0.0984993 -0.535286 0.232376" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111567 0.0447904 0.001" pos="0.41706 -0.632465 0.740051" quat="0.799429 -0.232165 -0.220059 -0.508513" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0963089 0.0374974 0.001" pos="0.453951 -0.571503 0.699129" quat="0.981923 0.0213324 0.186055 0.0274913" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119782 0.05 0.001" pos="0.484845 -0.58639 0.653039" quat="0.821365 -0.448962 0.203822 -0.28679" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0817786 0.0282415 0.001" pos="0.17343 -0.54991 0.795547" quat="-0.143337 -0.563381 0.304081 -0.754713" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.113888 0.0462004 0.001" pos="0.123071 -0.577113 0.866433" quat="0.311456 -0.278032 -0.293851 -0.859852" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0528987 0.022711 0.001" pos="0.401287 -0.514949 0.722723" quat="0.825859 -0.141663 -0.522508 0.157717" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.085701 0.0323017 0.001" pos="-0.0682005 -0.691209 0.879995" quat="0.79496 -0.339984 -0.468693 -0.181044" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0818239 0.0358699 0.001" pos="0.2416 -0.650331 0.868638" quat="0.478535 -0.317847 -0.13947 -0.806552" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.111792 0.0440233 0.001" pos="0.21993 -0.664552 0.878966" quat="0.494308 -0.286755 -0.209535 -0.793427" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0946776 0.0420009 0.001" pos="-0.130876 -0.827717 0.850648" quat="0.751996 -0.0303551 -0.075925 -0.654077" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124003 0.0475617 0.001" pos="0.374273 -0.58123 0.792185" quat="0.952243 -0.172714 0.0490597 -0.246975" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0688648 0.0246266 0.001" pos="-0.106146 -0.233918 0.678678" quat="0.182354 0.0859698 -0.0941767 0.974929" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0549474 0.0171634 0.001" pos="0.270542 -0.512877 0.763637" quat="0.987366 0.00407238 0.042059 0.152715" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114801 0.0351765 0.001" pos="-0.0418819 -0.733254 0.899025" quat="0.919778 0.0103934 -0.384753 -0.0765891" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.081378 0.0272124 0.001" pos="0.164572 -0.434418 0.786318" quat="0.357089 0.216588 -0.0049512 0.908599" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.113483 0.0499788 0.001" pos="0.241079 -0.41852 0.734373" quat="0.684115 -0.431169 -0.20742 0.550506" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.104613 0.0325732 0.001" pos="-0.175434 -0.837031 0.780079" quat="0.2959 0.0425507 0.217065 -0.929255" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0473463 0.0153367 0.001" pos="-0.0317164 -0.293094 0.750665" quat="0.745106 0.0203573 -0.52291 -0.413483" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107885 0.0440771 0.001" pos="-0.249924 -0.674614 0.777787" quat="0.131386 -0.138742 0.174829 0.96588" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0586971 0.0180191 0.001" pos="0.377262 -0.44084 0.629127" quat="0.771808 0.132087 0.346818 0.516316" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0728624 0.0253187 0.001" pos="-0.155338 -0.810607 0.848374" quat="0.688619 0.0356046 -0.0691712 -0.720938" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0526839 0.0180539 0.001" pos="-0.11023 -0.677812 0.87782" quat="0.794356 0.285545 -0.267771 0.4645" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0938215 0.0286533 0.001" pos="0.316319 -0.431087 0.712001" quat="0.816188 -0.448439 0.0909083 0.352812" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0848721 0.0365239 0.001" pos="-0.0618426 -0.780911 0.871769" quat="0.890393 -0.152003 -0.255823 -0.344456" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.104125 0.036753 0.001" pos="0.232668 -0.393279 0.694326" quat="0.734776 -0.0250426 0.245757 0.631728" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0524718 0.0173356 0.001" pos="0.432006 -0.489798 0.609889" quat="0.792322 -0.386472 0.406515 0.240022" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0635772 0.0258327 0.001" pos="0.249957 -0.507551 0.687595" quat="0.912246 0.0801613 0.290252 0.277731" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.114821 0.05 0.001" pos="0.371347 -0.677992 0.666539" quat="0.801573 -0.228527 0.306661 -0.459582" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.11398 0.0425808 0.001" pos="0.378795 -0.4891 0.760355" quat="0.806648 0.226279 -0.407072 0.363881" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.122261 0.0426148 0.001" pos="0.263362 -0.494378 0.791061" quat="0.382976 0.492459 -0.17245 0.762283" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0518271 0.0202618 0.001" pos="-0.100336 -0.767544 0.828308" quat="0.662874 -0.528745 0.12774 -0.514499" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0449076 0.0199659 0.001" pos="-0.114436 -0.744496 0.851114" quat="0.687553 -0.464984 -0.0279869 -0.557025" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.103464 0.0359848 0.001" pos="0.385411 -0.389518 0.681283" quat="0.761984 0.0319874 -0.0926109 0.640141" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0536691 0.0199639 0.001" pos="0.206967 -0.499585 0.818134" quat="0.0453543 -0.56632 0.0375807 -0.822078" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.113937 0.0462966 0.001" pos="0.258861 -0.557226 0.929799" quat="0.613295 -0.284999 -0.470476 -0.566831" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0705883 0.0313714 0.001" pos="-0.148145 -0.787531 0.76765" quat="0.198068 0.193738 -0.419317 -0.864527" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0576038 0.021021 0.001" pos="0.315816 -0.637627 0.737336" quat="0.620136 0.00570687 -0.226134 -0.751174" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.108101 0.033703 0.001" pos="-0.189647 -0.831972 0.813533" quat="0.499282 -0.246505 0.464443 -0.688655" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0637595 0.0240457 0.001" pos="0.42105 -0.579815 0.61392" quat="0.851602 0.225632 0.309558 -0.357823" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0722937 0.0242331 0.001" pos="-0.0506714 -0.187478 0.586307" quat="0.666931 -0.0332266 0.553668 0.497545" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0638966 0.0255508 0.001" pos="0.0109322 -0.21166 0.646034" quat="0.835745 0.410689 0.314579 0.184136" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12496 0.0474695 0.001" pos="0.366796 -0.465452 0.727191" quat="0.933922 0.181485 0.280085 0.128083" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.107811 0.0451771 0.001" pos="-0.0598999 -0.662141 0.897466" quat="0.882197 0.0444641 -0.3948 0.252754" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.104075 0.0441319 0.001" pos="-0.15848 -0.830188 0.769914" quat="0.587023 -0.0315261 0.331043 -0.73812" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0592122 0.0215509 0.001" pos="0.00739382 -0.190024 0.666834" quat="0.837162 -0.192789 -0.0165667 0.511584" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0667707 0.0283319 0.001" pos="0.378938 -0.513904 0.781135" quat="0.791449 0.217703 -0.170412 0.545136" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103166 0.0398548 0.001" pos="-0.027543 -0.872876 0.755289" quat="0.786369 -0.305845 0.427768 -0.324186" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0500876 0.0201463 0.001" pos="-0.0283728 -0.77883 0.848604" quat="0.803354 -0.479781 -0.283853 -0.209428" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.110268 0.0433288 0.001" pos="-0.190486 -0.790529 0.736168" quat="0.393199 0.128751 0.249174 -0.875631" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119558 0.04384 0.001" pos="-0.073387 -0.612278 0.856598" quat="0.775471 -0.181204 -0.515095 0.316997" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.115158 0.0391719 0.001" pos="0.390454 -0.686044 0.687594" quat="0.835634 0.031396 0.152101 -0.526874" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0485016 0.0151293 0.001" pos="0.301234 -0.545238 0.775445" quat="0.958997 0.18932 0.0110849 -0.21062" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0761885 0.0235254 0.001" pos="0.348052 -0.550481 0.821801" quat="0.953957 -0.0915756 -0.00592046 -0.285561" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0403001 0.0180606 0.001" pos="-0.119685 -0.76626 0.762704" quat="0.310989 0.0407096 0.253542 -0.915065" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.124383 0.0416898 0.001" pos="0.247565 -0.652076 0.772041" quat="0.492619 -0.188588 -0.299886 -0.794877" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0979351 0.0309988 0.001" pos="0.355124 -0.451832 0.569591" quat="0.799401 -0.183448 0.332589 0.465498" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0679243 0.0298501 0.001" pos="0.277926 -0.666636 0.812138" quat="0.70684 -0.151861 0.092209 -0.684699" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0907813 0.0347459 0.001" pos="0.321565 -0.4193 0.770734" quat="0.845966 0.140871 0.31997 0.402637" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108676 0.0414596 0.001" pos="0.197719 -0.612392 0.88173" quat="0.66674 -0.0298342 -0.48098 -0.56853" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.10409 0.0324214 0.001" pos="0.163338 -0.396639 0.773292" quat="0.468315 0.00320826 -0.17928 0.865176" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0418354 0.015 0.001" pos="-0.0680226 -0.204839 0.699366" quat="0.479401 0.108466 0.257332 0.831979" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.105233 0.0395902 0.001" pos="0.155666 -0.409614 0.804594" quat="0.416675 0.0461962 -0.371498 0.828394" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0722049 0.0270203 0.001" pos="0.267266 -0.541623 0.882936" quat="0.54249 0.39443 -0.304057 0.67652" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0740576 0.0235519 0.001" pos="-0.0605156 -0.179284 0.650767" quat="0.550693 -0.140538 -0.0806347 0.818831" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.098145 0.0340089 0.001" pos="0.343815 -0.654808 0.753659" quat="0.88754 0.178537 0.166666 -0.390665" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0720644 0.031316 0.001" pos="-0.156391 -0.620451 0.790682" quat="0.322135 0.334349 0.515947 0.719888" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0955423 0.0294918 0.001" pos="-0.20226 -0.630719 0.877544" quat="0.515872 -0.0462742 -0.359239 0.776326" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.082577 0.0343549 0.001" pos="0.415114 -0.416149 0.720637" quat="0.685489 0.36767 -0.074712 0.623973" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101696 0.0316763 0.001" pos="0.255081 -0.579922 0.885773" quat="0.59696 -0.414155 -0.259621 -0.63617" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0581191 0.0189306 0.001" pos="-0.189027 -0.724333 0.773407" quat="0.134548 0.0818301 0.235784 -0.958961" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0549354 0.016818 0.001" pos="-0.202059 -0.767459 0.82707" quat="0.265896 0.253865 -0.352555 -0.860556" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115686 0.0411455 0.001" pos="-0.0272823 -0.759102 0.925147" quat="0.788234 0.264148 -0.501249 0.240132" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0722676 0.02755 0.001" pos="0.250978 -0.422574 0.797743" quat="0.640429 0.209747 0.253228 0.694069" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0488659 0.0176458 0.001" pos="0.277492 -0.524352 0.816985" quat="0.99584 -0.0517015 -0.0447192 -0.0602468" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0507901 0.0158621 0.001" pos="0.443153 -0.530941 0.640846" quat="0.89566 0.258326 0.113157 -0.343886" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0746234 0.0284102 0.001" pos="0.221853 -0.643355 0.830617" quat="0.58293 -0.0922948 -0.376197 -0.714248" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0500062 0.0199907 0.001" pos="0.0194918 -0.20727 0.678357" quat="0.834813 0.406524 0.206905 0.308247" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0578513 0.0206327 0.001" pos="-0.175749 -0.721283 0.759777" quat="0.196695 0.207302 -0.0169242 -0.958149" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0615618 0.0250667 0.001" pos="0.362302 -0.653574 0.731235" quat="0.753691 0.0944301 -0.00840655 -0.650356" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0443485 0.0176523 0.001" pos="0.235435 -0.558518 0.852953" quat="0.798498 -0.151339 -0.257376 -0.522738" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.122603 0.0481925 0.001" pos="0.372441 -0.538965 0.53311" quat="0.829907 -0.329913 0.42875 0.136327" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0495645 0.0154 0.001" pos="-0.0448061 -0.194258 0.681424" quat="0.675785 -0.0731995 0.108502 0.725385" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.112229 0.0365329 0.001" pos="0.24948 -0.698459 0.856238" quat="0.604783 -0.188041 -0.086021 -0.769077" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0459457 0.0192573 0.001" pos="0.353048 -0.639284 0.738869" quat="0.715466 0.0941826 -0.0813212 -0.687477" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.108875 0.038841 0.001" pos="-0.0397634 -0.797716 0.857937" quat="0.856736 -0.261968 -0.146935 -0.419269" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.055677 0.0180402 0.001" pos="0.398005 -0.453947 0.713291" quat="0.712253 0.351406 -0.224834 0.564499" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0623927 0.0219795 0.001" pos="-0.061835 -0.296621 0.739451" quat="0.448834 -0.275181 -0.23519 -0.817012" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0875686 0.0310461 0.001" pos="-0.228605 -0.673975 0.806226" quat="0.191871 -0.0871152 -0.234905 0.948902" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.064065 0.0207661 0.001" pos="0.00910292 -0.228222 0.72461" quat="0.878597 -0.288116 -0.373907 0.0724571" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0753657 0.0293369 0.001" pos="0.286349 -0.516901 0.70008" quat="0.937224 0.205026 0.267631 0.0891549" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0427465 0.0187109 0.001" pos="0.175986 -0.47309 0.84659" quat="0.337432 0.0886854 -0.116772 0.929859" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.104083 0.0438305 0.001" pos="-0.113309 -0.168384 0.686552" quat="0.318842 0.195006 0.479067 0.794234" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0613984 0.0226053 0.001" pos="-0.0808632 -0.75823 0.878618" quat="0.461122 0.512634 -0.381929 0.615389" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0509123 0.0227093 0.001" pos="-0.0908993 -0.247613 0.681209" quat="0.0364342 0.170337 0.432999 0.884404" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.106134 0.0449369 0.001" pos="0.270126 -0.448577 0.648129" quat="0.786589 -0.39988 0.080562 0.463555" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0908687 0.0360083 0.001" pos="0.0208674 -0.320432 0.747866" quat="0.798116 -0.303996 -0.202164 -0.479299" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0523137 0.0181279 0.001" pos="-0.106646 -0.660432 0.823575" quat="0.386781 0.531626 0.0448903 0.752169" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.10165 0.0351172 0.001" pos="0.123021 -0.452588 0.79657" quat="0.371466 0.0989501 -0.0170782 0.923001" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0611097 0.0257926 0.001" pos="0.310641 -0.559195 0.833274" quat="0.898964 0.0690108 -0.231095 -0.365646" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0967228 0.0429254 0.001" pos="-0.181384 -0.789909 0.802667" quat="0.162504 -0.0541626 -0.020829 -0.985" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.113277 0.0446482 0.001" pos="0.439394 -0.565922 0.735532" quat="0.871451 0.258889 -0.391499 -0.142399" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0917423 0.0411653 0.001" pos="-0.195613 -0.612344 0.843878" quat="0.489571 -0.0498288 -0.288987 0.821172" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.07402 0.0255335 0.001" pos="0.0016882 -0.177855 0.677218" quat="0.837467 -0.153102 0.0883246 0.517115" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0726134 0.0229855 0.001" pos="-0.0937341 -0.852007 0.761608" quat="0.471613 0.430876 -0.0954993 -0.763418" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0775807 0.0338323 0.001" pos="-0.159566 -0.615768 0.826545" quat="0.527507 0.142821 -0.0644969 0.834972" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.101217 0.0409557 0.001" pos="-0.180681 -0.634593 0.831158" quat="0.271268 0.319901 0.279623 0.863648" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.100194 0.0409424 0.001" pos="0.369487 -0.691189 0.725972" quat="0.68064 -0.345067 0.359588 -0.536986" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.112584 0.0400553 0.001" pos="0.356581 -0.506026 0.761734" quat="0.871543 0.38794 0.194894 0.227883" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0509595 0.0207229 0.001" pos="0.181986 -0.550256 0.859331" quat="0.34105 -0.364432 -0.0891202 -0.861935" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.106657 0.0403819 0.001" pos="0.46313 -0.489432 0.565463" quat="0.803063 0.369743 0.433378 -0.174825" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0434946 0.0159242 0.001" pos="-0.187228 -0.728652 0.800199" quat="0.25104 0.195298 0.0188405 -0.947883" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0760135 0.0321196 0.001" pos="0.301419 -0.486733 0.724837" quat="0.924532 0.148742 0.294046 0.19145" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0578805 0.0259247 0.001" pos="0.418 -0.559435 0.719719" quat="0.959246 -0.206928 0.108388 0.158995" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.10226 0.0332305 0.001" pos="-0.00463508 -0.739103 0.87392" quat="0.892547 -0.077172 -0.443733 -0.0224708" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0815975 0.0283385 0.001" pos="0.287039 -0.566626 0.867163" quat="0.803613 -0.454579 -0.0252594 -0.383309" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.074355 0.0223203 0.001" pos="0.231223 -0.516218 0.846107" quat="0.519201 -0.448926 -0.348014 -0.638578" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.113902 0.05 0.001" pos="0.457081 -0.622387 0.682009" quat="0.953941 0.0578778 0.222786 -0.19239" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0833362 0.0358583 0.001" pos="0.391873 -0.46444 0.627482" quat="0.876061 -0.0528539 0.147619 0.455997" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.106279 0.0406446 0.001" pos="-0.0861352 -0.325742 0.757336" quat="0.356022 -0.365599 -0.0356428 -0.859253" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.118532 0.039909 0.001" pos="0.394728 -0.451149 0.587945" quat="0.85397 -0.226784 0.167001 0.437509" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.07713 0.0310319 0.001" pos="-0.127874 -0.244248 0.663974" quat="3.27811e-05 0.0899304 0.514171 0.85296" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0994783 0.0399441 0.001" pos="0.152871 -0.424 0.805217" quat="0.467414 -0.164002 -0.346735 0.796494" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.103402 0.033508 0.001" pos="0.267551 -0.595831 0.826197" quat="0.789759 0.0697419 -0.47655 -0.379891" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0981212 0.0320348 0.001" pos="0.395107 -0.636552 0.629114" quat="0.799279 0.316242 -0.0402053 -0.509438" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.118815 0.036736 0.001" pos="-0.207665 -0.607998 0.852369" quat="0.428187 0.231764 0.164991 0.857741" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0878978 0.0298308 0.001" pos="0.0156126 -0.758453 0.817817" quat="0.811045 -0.532645 -0.115206 -0.212657" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.117186 0.038261 0.001" pos="0.419985 -0.380804 0.728774" quat="0.68366 0.358608 -0.01471 0.635447" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0469964 0.015 0.001" pos="0.277669 -0.484835 0.717812" quat="0.863079 0.443104 0.238667 0.0423241" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.067696 0.0304494 0.001" pos="0.224255 -0.406066 0.740704" quat="0.640794 -0.126609 0.057267 0.755032" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0715534 0.0218408 0.001" pos="-0.204662 -0.78199 0.816058" quat="0.406617 0.00516823 0.275802 -0.870959" material="leaf"/>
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
    <body name="avocado" pos="-0.0266386 -0.345564 0.560195" quat="0.990139 -0.135674 0.0348859 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202017 0.0202017 0.0260638" pos="0 0 -0.00292315" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0175854 0.0175854 0.0251428" pos="0 0 0.00384414" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0269869 -0.00122303 -0.000497008 0.059951" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00122303 -0.000497008 0.059951 -0.0048921 -0.00198803 0.092915" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0048921 -0.00198803 0.092915 -0.0110072 -0.00447307 0.125879" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0150341 0.0344819 0.527457" xyaxes="-0.988325 0.152358 0 0.0188377 0.122198 0.992327" fovy="69.4"/>
  </worldbody>
</mujoco>
