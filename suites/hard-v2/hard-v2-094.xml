<mujoco model="hard-v2-094">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.315905" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.315905 0.137604 -0.571909 0.560799" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.137604 -0.571909 0.560799 0.192286 -0.575669 0.729013" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.192286 -0.575669 0.729013 0.264921 -0.524857 0.823721" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.192286 -0.575669 0.729013 0.198751 -0.6267 0.85066" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.137604 -0.571909 0.560799 0.277109 -0.54631 0.692196" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.277109 -0.54631 0.692196 0.336955 -0.498298 0.788555" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.277109 -0.54631 0.692196 0.391346 -0.519293 0.751346" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.137604 -0.571909 0.560799 0.240179 -0.674826 0.699901" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.240179 -0.674826 0.699901 0.337124 -0.747955 0.763789" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.240179 -0.674826 0.699901 0.290424 -0.712267 0.836123" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.240179 -0.674826 0.699901 0.300033 -0.787104 0.765098" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.315905 0.0224293 -0.426894 0.501205" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0224293 -0.426894 0.501205 0.00818414 -0.399659 0.627623" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.00818414 -0.399659 0.627623 -0.029261 -0.400406 0.698605" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.00818414 -0.399659 0.627623 -0.0264922 -0.362227 0.707881" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.00818414 -0.399659 0.627623 -0.0336366 -0.391397 0.715671" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0224293 -0.426894 0.501205 -0.020961 -0.323626 0.594973" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.020961 -0.323626 0.594973 -0.0868225 -0.261561 0.637824" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.020961 -0.323626 0.594973 -0.0592825 -0.228089 0.626368" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0224293 -0.426894 0.501205 0.0112394 -0.398113 0.648472" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0112394 -0.398113 0.648472 0.045165 -0.385342 0.752117" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0112394 -0.398113 0.648472 0.00692611 -0.333809 0.718049" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.315905 -0.109218 -0.489596 0.589125" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.109218 -0.489596 0.589125 -0.244142 -0.53652 0.756764" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.244142 -0.53652 0.756764 -0.283448 -0.578682 0.909476" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.244142 -0.53652 0.756764 -0.289963 -0.595278 0.903763" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.244142 -0.53652 0.756764 -0.269591 -0.580867 0.881448" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.109218 -0.489596 0.589125 -0.109227 -0.484853 0.791624" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.109227 -0.484853 0.791624 -0.0723937 -0.443546 0.900159" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.109227 -0.484853 0.791624 -0.110934 -0.400954 0.922688" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.109227 -0.484853 0.791624 -0.111115 -0.542798 0.939236" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.109218 -0.489596 0.589125 -0.132478 -0.501783 0.788432" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.132478 -0.501783 0.788432 -0.118008 -0.519469 0.921442" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.132478 -0.501783 0.788432 -0.117601 -0.437172 0.930319" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.132478 -0.501783 0.788432 -0.131905 -0.442774 0.900022" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.315905 0.0180566 -0.603128 0.586857" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0180566 -0.603128 0.586857 -0.000985405 -0.739968 0.713445" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.000985405 -0.739968 0.713445 -0.0429646 -0.839614 0.768082" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="-0.000985405 -0.739968 0.713445 -0.0344681 -0.842228 0.763343" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0180566 -0.603128 0.586857 -0.0674326 -0.713914 0.769461" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.0674326 -0.713914 0.769461 -0.0716578 -0.78999 0.848032" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.0674326 -0.713914 0.769461 -0.113632 -0.734408 0.900274" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.00967772 -0.37483 0.673663 0.00278826 -0.345372 0.646011" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0928524 0.0358059 0.001" pos="0.172085 -0.478528 0.832238" quat="0.355235 0.342862 0.0850162 0.865463" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103454 0.0331357 0.001" pos="-0.214842 -0.344089 0.923623" quat="0.236716 0.0732498 0.271133 0.930101" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0434869 0.015 0.001" pos="-0.219853 -0.591253 0.851772" quat="0.865831 -0.354074 -0.0434854 -0.350823" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0412289 0.017867 0.001" pos="-0.0897916 -0.419972 0.862965" quat="0.89198 -0.0805804 0.0451812 0.442534" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0637633 0.0196381 0.001" pos="-0.345371 -0.585856 0.871683" quat="0.0538372 -0.0264561 0.232171 -0.970823" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0902451 0.0324662 0.001" pos="-0.346035 -0.661795 0.895634" quat="0.440286 -0.0859779 0.301186 -0.841453" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.11703 0.05 0.001" pos="0.23034 -0.825036 0.843762" quat="0.51686 -0.177668 0.0924614 -0.832311" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.090351 0.0298848 0.001" pos="-0.0441928 -0.449483 0.942652" quat="0.922854 0.0449892 -0.124847 0.361567" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0772113 0.0235708 0.001" pos="-0.0559831 -0.329273 0.905024" quat="0.760633 -0.468356 -0.141126 0.426807" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.111759 0.049028 0.001" pos="0.271227 -0.529244 0.867148" quat="0.85943 -0.241141 -0.381441 0.240281" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.111583 0.0455286 0.001" pos="-0.152853 -0.804484 0.769501" quat="0.0175965 -0.0809126 -0.194137 -0.977473" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0927029 0.0395346 0.001" pos="-0.112833 -0.351108 0.853622" quat="0.733268 -0.226644 -0.0396523 0.639827" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0564256 0.0238636 0.001" pos="-0.0010556 -0.444373 0.896723" quat="0.959735 0.279816 0.0214775 -0.0122945" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0536483 0.0163178 0.001" pos="-0.0587665 -0.748592 0.93902" quat="0.9483 -0.0183841 -0.295367 -0.114664" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.113545 0.038913 0.001" pos="0.144595 -0.307231 0.736515" quat="0.864566 0.381603 0.170829 0.278786" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0588465 0.0258017 0.001" pos="-0.128147 -0.240773 0.582948" quat="0.317448 -0.293767 0.323876 0.841446" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.100687 0.033828 0.001" pos="-0.122295 -0.838555 0.834074" quat="0.0636201 -0.330203 -0.15911 -0.928225" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0944403 0.0318972 0.001" pos="-0.0804269 -0.835085 0.919876" quat="0.725666 0.338617 -0.380162 -0.462843" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.052021 0.018783 0.001" pos="0.303864 -0.655213 0.86862" quat="0.478065 0.609689 0.239242 0.585232" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.124545 0.05 0.001" pos="-0.133276 -0.593955 0.872159" quat="0.970297 -0.0108376 -0.200669 -0.134679" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.120169 0.0480111 0.001" pos="-0.136034 -0.172633 0.529908" quat="0.3764 -0.272789 0.362557 0.807751" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.04091 0.015 0.001" pos="0.357054 -0.718416 0.800071" quat="0.87036 -0.000521001 -0.432978 0.234528" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0445081 0.015 0.001" pos="0.261202 -0.761359 0.831182" quat="0.552304 0.0159393 -0.197679 -0.809709" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0471268 0.0211916 0.001" pos="0.0345711 -0.796354 0.744562" quat="0.685802 -0.610772 0.0872026 -0.386043" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0996139 0.0379098 0.001" pos="0.233196 -0.416018 0.84057" quat="0.588414 0.123967 0.0431707 0.797833" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0532326 0.0201676 0.001" pos="-0.150643 -0.787269 0.884454" quat="0.444931 0.0613749 -0.0347519 -0.892783" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0571235 0.0216987 0.001" pos="-0.0772358 -0.461786 0.903326" quat="0.890156 -0.139121 -0.217815 0.375266" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0634588 0.0274151 0.001" pos="-0.351078 -0.551921 0.927022" quat="0.321208 0.0857617 -0.216381 0.91796" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.123242 0.0386376 0.001" pos="-0.243138 -0.37415 0.872012" quat="0.313105 -0.0114946 -0.00859598 0.94961" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.111779 0.0352034 0.001" pos="0.240841 -0.82634 0.860657" quat="0.550503 0.0374091 -0.230232 -0.801586" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0732382 0.0286949 0.001" pos="-0.0949157 -0.391841 0.780818" quat="0.693129 -0.319124 -0.0771853 0.641697" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0945515 0.0390776 0.001" pos="-0.124532 -0.532825 0.970662" quat="0.686612 -0.11589 -0.396342 -0.598369" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.103431 0.0315045 0.001" pos="-0.0302235 -0.497309 0.97798" quat="0.923669 -0.137881 -0.208331 -0.290554" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0709228 0.0280696 0.001" pos="-0.156884 -0.808507 0.895659" quat="0.485032 0.114244 -0.145926 -0.854633" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.102692 0.0446589 0.001" pos="0.00972665 -0.744391 0.903131" quat="0.838054 0.369612 -0.328861 0.230006" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0913565 0.0294707 0.001" pos="-0.107796 -0.398092 0.644069" quat="0.0466923 0.0327542 0.0483211 -0.997202" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.059736 0.0223343 0.001" pos="-0.060361 -0.455183 0.880673" quat="0.924802 -0.35315 -0.141454 0.00418943" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0474328 0.020575 0.001" pos="0.28746 -0.661317 0.872084" quat="0.68875 -0.043473 -0.453726 0.563797" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.119763 0.0396221 0.001" pos="-0.190605 -0.825223 0.815261" quat="0.230999 -0.0126352 0.16355 -0.959026" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11274 0.0480955 0.001" pos="0.0519873 -0.241399 0.649879" quat="0.799016 -0.183408 0.118259 0.560312" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.120022 0.0380266 0.001" pos="0.333688 -0.815884 0.764166" quat="0.810346 0.274159 -0.0836658 -0.511054" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.103069 0.0332256 0.001" pos="-0.0722783 -0.635742 0.88049" quat="0.727759 0.363796 -0.198407 -0.546492" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0644788 0.0262158 0.001" pos="0.368787 -0.567964 0.783164" quat="0.855205 -0.311232 -0.0516588 -0.411206" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0601757 0.026744 0.001" pos="-0.0471213 -0.522886 0.833712" quat="0.927426 -0.0935683 -0.127207 -0.339034" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0469009 0.0203671 0.001" pos="0.303611 -0.690382 0.672103" quat="0.901039 -0.293836 0.313653 0.0583992" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0888404 0.0393615 0.001" pos="0.36038 -0.564737 0.81477" quat="0.979498 -0.0149826 0.0469903 -0.195325" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0709 0.0220185 0.001" pos="0.380956 -0.687034 0.733596" quat="0.961381 -0.172629 0.00798577 0.214202" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119034 0.0433894 0.001" pos="0.437097 -0.706203 0.697683" quat="0.599631 0.767909 0.203448 -0.0967886" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0442157 0.0167815 0.001" pos="-0.349156 -0.595716 0.902168" quat="0.004547 0.0132073 0.0629805 -0.997917" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.048455 0.0151167 0.001" pos="-0.0203636 -0.458869 0.864512" quat="0.995961 0.085555 0.0159785 -0.0220708" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0813118 0.0274958 0.001" pos="-0.111609 -0.359846 0.674686" quat="0.187848 -0.143718 -0.228479 0.944381" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0717229 0.0230128 0.001" pos="0.0356142 -0.308074 0.717942" quat="0.883017 -0.196317 -0.247256 0.347282" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0652609 0.0196805 0.001" pos="-0.347632 -0.599578 0.880303" quat="0.11735 -0.00762655 0.124784 -0.98519" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109997 0.045218 0.001" pos="-0.0055346 -0.937442 0.687703" quat="0.709949 0.334231 0.14212 -0.603378" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.10036 0.0342129 0.001" pos="-0.0342336 -0.378782 0.813737" quat="0.464774 -0.323441 -0.44195 -0.695737" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.100217 0.0395658 0.001" pos="0.0590717 -0.389783 0.79205" quat="0.840955 -0.11274 -0.472144 -0.23909" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0818568 0.0338089 0.001" pos="0.108255 -0.625868 0.88517" quat="-0.000228253 0.181203 0.0249534 0.983129" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0685817 0.0271062 0.001" pos="-0.184615 -0.582091 0.945539" quat="0.24553 0.00510023 -0.173373 -0.953745" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0711428 0.0222781 0.001" pos="-0.126532 -0.282171 0.710936" quat="0.296025 -0.422806 -0.288626 -0.806412" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110375 0.0359441 0.001" pos="-0.205487 -0.604032 0.934158" quat="0.343376 -0.200905 0.186802 -0.89824" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0482 0.0174762 0.001" pos="-0.0962838 -0.522438 0.861206" quat="0.424963 -0.585141 0.175173 -0.66808" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0894095 0.0373601 0.001" pos="0.299867 -0.838522 0.778987" quat="0.550655 -0.261733 0.175245 -0.773022" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0675011 0.0301696 0.001" pos="0.240759 -0.772751 0.858436" quat="0.37203 -0.263644 0.188058 -0.869896" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.059372 0.025014 0.001" pos="0.2713 -0.634439 0.864518" quat="0.984068 -0.139596 -0.0878219 -0.0664051" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.098548 0.0438542 0.001" pos="0.241608 -0.875163 0.734749" quat="0.501777 0.106429 0.0402203 -0.857482" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109506 0.0475255 0.001" pos="-0.256432 -0.69854 0.846567" quat="0.734531 0.183341 -0.116395 -0.642886" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.122056 0.05 0.001" pos="-0.0268495 -0.159361 0.592942" quat="0.775474 -0.0533833 0.0719873 0.624986" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.116387 0.0458345 0.001" pos="-0.104255 -0.398327 0.970413" quat="0.730876 -0.134759 -0.359075 0.564559" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.062049 0.0269752 0.001" pos="-0.107742 -0.217596 0.685344" quat="0.236315 0.36012 -0.355308 0.829593" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0678816 0.0270103 0.001" pos="-0.234803 -0.628182 0.803072" quat="0.78651 0.0415929 -0.0714615 -0.612018" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0803756 0.0312559 0.001" pos="-0.359541 -0.554811 0.899518" quat="0.154321 0.0680274 -0.187284 0.96772" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.111662 0.0385002 0.001" pos="0.209455 -0.761374 0.827143" quat="0.367095 -0.405353 -0.249484 -0.79918" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0450023 0.0166392 0.001" pos="-0.309329 -0.537201 0.871447" quat="0.321649 0.118256 -0.185635 0.920922" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0475475 0.015 0.001" pos="0.372941 -0.518121 0.733224" quat="0.941819 0.310885 0.120947 -0.0412179" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109323 0.0478692 0.001" pos="-0.060128 -0.358097 0.804701" quat="0.0337715 0.307484 0.279982 0.908803" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0864973 0.0274317 0.001" pos="0.384571 -0.710034 0.845106" quat="0.752505 0.409232 -0.306646 0.41501" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0609826 0.0219309 0.001" pos="0.403619 -0.570639 0.697976" quat="0.923605 -0.129319 0.254105 -0.256244" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.124578 0.0415345 0.001" pos="0.341568 -0.801605 0.636942" quat="0.791218 0.366564 0.225225 -0.434601" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0545979 0.0210684 0.001" pos="-0.155233 -0.448034 0.938526" quat="0.29022 -0.307842 -0.178589 -0.88832" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121999 0.0413 0.001" pos="-0.239989 -0.780455 0.879038" quat="0.177336 0.0531386 0.070441 -0.980187" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0446 0.0155147 0.001" pos="0.236227 -0.743365 0.780563" quat="0.484293 -0.166669 0.0429124 -0.857811" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0899656 0.0390436 0.001" pos="-0.148212 -0.325645 0.865106" quat="0.557323 -0.100248 0.101085 0.818" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0605339 0.0260779 0.001" pos="-0.0418018 -0.847605 0.812785" quat="0.773158 0.313035 0.0339214 -0.550532" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.091789 0.0329804 0.001" pos="0.326327 -0.584907 0.756822" quat="0.955521 0.238187 0.0367528 -0.169989" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0546967 0.0231499 0.001" pos="0.254136 -0.768626 0.855215" quat="0.485568 -0.0624377 -0.172155 -0.854803" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0526521 0.0188579 0.001" pos="-0.298857 -0.5215 0.88207" quat="0.464368 0.14919 -0.222008 0.844285" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0574762 0.0195999 0.001" pos="-0.155525 -0.576039 0.877592" quat="0.523399 -0.0983847 -0.00838923 -0.846347" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0598599 0.0191666 0.001" pos="0.377172 -0.71634 0.818567" quat="0.732674 0.480286 -0.217134 0.430543" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124057 0.046181 0.001" pos="-0.0167491 -0.125459 0.542734" quat="0.763312 -0.265122 0.201715 0.553512" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0965267 0.030055 0.001" pos="-0.033606 -0.294573 0.732514" quat="0.680663 0.122207 -0.101297 0.715194" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0454731 0.0200241 0.001" pos="-0.331793 -0.592967 0.874854" quat="0.193888 0.000439878 0.21818 -0.956454" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0723867 0.0291805 0.001" pos="0.00954393 -0.895499 0.717451" quat="0.846678 0.089005 0.212093 -0.479824" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0458459 0.0205094 0.001" pos="-0.0934092 -0.818005 0.771525" quat="-0.00594996 0.121448 0.12872 0.984198" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0836578 0.0254998 0.001" pos="0.321143 -0.772903 0.662727" quat="0.839385 0.271512 0.271315 -0.38484" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0571463 0.0217077 0.001" pos="0.223033 -0.729474 0.843067" quat="0.10874 -0.314502 0.248967 -0.909549" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.061255 0.0223085 0.001" pos="-0.063361 -0.684191 0.91789" quat="0.828003 0.281171 -0.213821 0.435469" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0844497 0.03498 0.001" pos="-0.117411 -0.61417 0.857267" quat="0.669429 -0.125714 0.231295 -0.694669" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.123903 0.0371918 0.001" pos="-0.184115 -0.329812 0.589182" quat="0.121931 0.107655 -0.0896297 -0.982603" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0415652 0.015 0.001" pos="0.298155 -0.566281 0.816619" quat="0.942501 -0.10067 -0.0444995 -0.315557" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0421157 0.0154218 0.001" pos="-0.212207 -0.564342 0.870412" quat="0.959554 -0.101782 -0.2624 -0.0064534" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0892772 0.0291718 0.001" pos="0.0388581 -0.267723 0.649217" quat="0.746902 0.295844 0.435793 0.40583" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0571079 0.0182079 0.001" pos="-0.259048 -0.660225 0.908822" quat="0.830002 -0.159576 0.0598424 -0.531085" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0466283 0.0175738 0.001" pos="-0.306011 -0.516133 0.843703" quat="0.340186 0.16685 0.0418979 0.924489" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.121311 0.05 0.001" pos="0.441237 -0.633441 0.773669" quat="0.822992 0.312654 -0.297678 -0.369215" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.110573 0.0346965 0.001" pos="-0.100104 -0.22888 0.729006" quat="0.2671 0.472433 -0.235902 0.806111" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0885894 0.0289121 0.001" pos="-0.0437402 -0.82797 0.860275" quat="0.337242 -0.585516 -0.318093 -0.665023" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0978112 0.0410446 0.001" pos="0.0600311 -0.380662 0.767214" quat="0.888395 -0.222979 -0.378642 -0.132911" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0921554 0.0336251 0.001" pos="-0.348687 -0.517699 0.9082" quat="0.30421 0.170114 -0.0387748 0.93649" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.111094 0.0364379 0.001" pos="-0.154467 -0.354059 0.634194" quat="0.192346 -0.123603 0.0905454 -0.969292" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0485851 0.0208776 0.001" pos="-0.103463 -0.252939 0.593766" quat="0.0876001 -0.168934 -0.0523225 0.980332" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0599046 0.0201343 0.001" pos="-0.23081 -0.550253 0.954551" quat="0.839298 -0.383337 -0.38206 0.0515989" material="leaf"/>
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
    <body name="avocado" pos="0.0231465 -0.354141 0.555246" quat="0.998872 -0.0443946 -0.0168244 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220187 0.0220187 0.0280716" pos="0 0 -0.0101916" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144869 0.0144869 0.0248606" pos="0 0 0.0134027" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0362633 -0.00192032 7.26877e-05 0.0547814" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00192032 7.26877e-05 0.0547814 -0.00768129 0.000290751 0.0732996" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00768129 0.000290751 0.0732996 -0.0172829 0.000654189 0.0918177" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0404669 -0.0337996 0.517694" xyaxes="-0.9979 0.0647687 0 0.00318812 0.0491198 0.998788" fovy="69.4"/>
  </worldbody>
</mujoco>
