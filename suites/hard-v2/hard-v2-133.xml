<mujoco model="hard-v2-133">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313568" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313568 -0.0164804 -0.452796 0.46854" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0164804 -0.452796 0.46854 -0.0584889 -0.445506 0.574835" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0584889 -0.445506 0.574835 -0.105913 -0.410868 0.616892" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0584889 -0.445506 0.574835 -0.0594686 -0.418834 0.647829" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0164804 -0.452796 0.46854 0.0114579 -0.36713 0.538514" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0114579 -0.36713 0.538514 0.0282427 -0.335387 0.550011" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0114579 -0.36713 0.538514 0.0227672 -0.335321 0.583659" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0164804 -0.452796 0.46854 -0.0386511 -0.453807 0.57284" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0386511 -0.453807 0.57284 -0.0614565 -0.406443 0.630988" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.0386511 -0.453807 0.57284 -0.0180373 -0.453129 0.63597" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0386511 -0.453807 0.57284 -0.0630985 -0.414368 0.625302" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.313568 -0.0780391 -0.542364 0.458093" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0780391 -0.542364 0.458093 -0.202428 -0.536441 0.508137" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.202428 -0.536441 0.508137 -0.285613 -0.485494 0.516316" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.202428 -0.536441 0.508137 -0.259267 -0.519406 0.575327" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.202428 -0.536441 0.508137 -0.288951 -0.513483 0.502817" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0780391 -0.542364 0.458093 -0.0992552 -0.585351 0.56528" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0992552 -0.585351 0.56528 -0.143473 -0.625317 0.624535" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0992552 -0.585351 0.56528 -0.147129 -0.61873 0.625714" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.0992552 -0.585351 0.56528 -0.150419 -0.582603 0.620861" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.313568 0.0290629 -0.610694 0.468576" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0290629 -0.610694 0.468576 0.102992 -0.741945 0.485151" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.102992 -0.741945 0.485151 0.151944 -0.818416 0.531593" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.102992 -0.741945 0.485151 0.125504 -0.839845 0.528018" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0290629 -0.610694 0.468576 0.0014684 -0.737089 0.499275" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0014684 -0.737089 0.499275 -0.0190611 -0.822123 0.554553" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0014684 -0.737089 0.499275 -0.0502203 -0.814167 0.483846" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.0014684 -0.737089 0.499275 -0.0159526 -0.812548 0.569747" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0290629 -0.610694 0.468576 0.0910332 -0.705779 0.50033" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0910332 -0.705779 0.50033 0.11004 -0.776882 0.500264" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0910332 -0.705779 0.50033 0.11779 -0.755503 0.558939" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.313568 0.156359 -0.478823 0.543545" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="0.156359 -0.478823 0.543545 0.30045 -0.420696 0.601133" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.30045 -0.420696 0.601133 0.32574 -0.392831 0.609413" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.30045 -0.420696 0.601133 0.342838 -0.398846 0.59443" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.30045 -0.420696 0.601133 0.321318 -0.391364 0.612579" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.156359 -0.478823 0.543545 0.191907 -0.470227 0.722662" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.191907 -0.470227 0.722662 0.188549 -0.460601 0.846349" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.191907 -0.470227 0.722662 0.209348 -0.416841 0.824551" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.191907 -0.470227 0.722662 0.234761 -0.416771 0.810009" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="0.196352 -0.45662 0.748632 0.0637941 -0.376429 0.729306" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.123186 0.0499407 0.001" pos="0.28927 -0.803058 0.532604" quat="0.987448 0.147768 0.00461331 0.0555894" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0664911 0.0236189 0.001" pos="0.135148 -0.885808 0.491287" quat="0.584257 0.257886 0.0671967 -0.766566" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.11928 0.05 0.001" pos="-0.131333 -0.779811 0.57611" quat="0.0220211 -0.197822 -0.0191737 -0.979803" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0829069 0.0289891 0.001" pos="0.376294 -0.421205 0.510568" quat="0.839413 0.150267 0.487059 -0.188625" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0730775 0.0282407 0.001" pos="0.224638 -0.340023 0.775012" quat="0.65808 -0.222986 -0.0654796 0.716185" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0814006 0.0260286 0.001" pos="0.348672 -0.332896 0.524361" quat="0.374208 -0.624682 -0.146495 0.669537" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0879842 0.0309542 0.001" pos="0.279261 -0.516422 0.761716" quat="0.928952 -0.210097 -0.101778 -0.287314" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0813891 0.035818 0.001" pos="-0.336684 -0.574431 0.560085" quat="0.304143 0.060696 0.0619828 -0.948668" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0414731 0.015 0.001" pos="-0.244782 -0.460086 0.531731" quat="0.554148 0.398967 0.19124 0.705105" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0748121 0.0266978 0.001" pos="0.18727 -0.460246 0.862423" quat="0.42078 -0.357846 -0.415613 -0.722604" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.122793 0.0442879 0.001" pos="-0.138393 -0.797181 0.628594" quat="0.062834 0.223576 -0.0578855 0.970935" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0810711 0.0328293 0.001" pos="0.0295146 -0.821036 0.628946" quat="0.835257 -0.192409 -0.477507 -0.193161" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.122048 0.0420719 0.001" pos="0.27421 -0.503318 0.908794" quat="0.840192 0.175256 -0.425616 -0.286729" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0829007 0.0311457 0.001" pos="0.21763 -0.833616 0.467016" quat="0.938146 0.0412575 0.297079 -0.172984" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0408363 0.0150189 0.001" pos="-0.0371171 -0.852029 0.513951" quat="0.5586 0.0865146 0.453577 -0.689021" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0513912 0.0209738 0.001" pos="-0.12493 -0.590373 0.681669" quat="0.81311 -0.175535 -0.523295 -0.18494" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0731097 0.031193 0.001" pos="0.278558 -0.364194 0.81035" quat="0.941751 -0.0765017 0.0594122 0.322061" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.116114 0.05 0.001" pos="-0.133401 -0.315218 0.629011" quat="0.466319 -0.000730866 0.0555184 0.882872" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0727518 0.0219132 0.001" pos="-0.221069 -0.53059 0.651621" quat="0.806668 -0.225391 -0.502887 -0.21352" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.112135 0.0492836 0.001" pos="-0.157511 -0.378057 0.511245" quat="0.267197 -0.313334 0.0660186 0.908883" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.101814 0.0456036 0.001" pos="0.069292 -0.871576 0.530326" quat="0.900722 -0.169611 0.146033 -0.372299" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0718885 0.0257281 0.001" pos="0.0486705 -0.846572 0.5289" quat="0.895336 -0.176468 0.160025 -0.37633" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115765 0.0407856 0.001" pos="0.0247517 -0.923186 0.529724" quat="0.305789 0.145777 -0.422182 -0.840836" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.082099 0.0325888 0.001" pos="0.0110614 -0.29788 0.633415" quat="0.278109 0.592314 0.0243824 0.755794" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.06238 0.0221931 0.001" pos="0.192569 -0.841167 0.474109" quat="0.891446 -0.114208 0.39337 -0.193752" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0407976 0.0168213 0.001" pos="-0.30657 -0.521254 0.548176" quat="0.0380989 0.207093 0.143884 -0.966932" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0515874 0.0196384 0.001" pos="-0.120411 -0.441003 0.624368" quat="0.148049 -0.0543982 -0.25052 -0.955177" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0578839 0.0202799 0.001" pos="-0.065677 -0.857316 0.540845" quat="0.398507 -0.00845401 0.513665 -0.759782" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.114069 0.05 0.001" pos="-0.256353 -0.627594 0.630943" quat="0.61265 -0.259738 -0.176299 -0.725338" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0760483 0.025832 0.001" pos="0.0946693 -0.871805 0.500124" quat="0.502814 0.166148 -0.113268 -0.84068" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0528476 0.0228626 0.001" pos="0.187229 -0.527904 0.827852" quat="0.544436 -0.431012 0.240036 -0.678381" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0467157 0.0172959 0.001" pos="0.19613 -0.35806 0.812384" quat="0.573194 -0.256173 -0.179376 0.757396" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0943391 0.037197 0.001" pos="-0.23556 -0.568367 0.559115" quat="0.0844199 -0.229268 0.0604825 0.967808" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0765097 0.027611 0.001" pos="0.0120081 -0.390768 0.676521" quat="0.844701 -0.411178 -0.342135 -0.0188899" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.088919 0.0338324 0.001" pos="0.0501719 -0.815466 0.515072" quat="0.497904 0.0633898 -0.0260865 -0.864519" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0615464 0.0210309 0.001" pos="0.109916 -0.866863 0.462813" quat="0.61083 0.25636 0.27871 -0.695332" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0509118 0.0187366 0.001" pos="-0.0103996 -0.835385 0.448065" quat="0.815054 -0.0986212 0.425921 -0.380201" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0508516 0.0160242 0.001" pos="-0.296909 -0.454604 0.489388" quat="0.598452 0.047249 0.23877 0.76329" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.107926 0.0353782 0.001" pos="-0.228555 -0.630329 0.54214" quat="0.0993117 0.217283 -0.0535648 -0.969565" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0429606 0.0178924 0.001" pos="0.232306 -0.493925 0.86463" quat="0.808669 -0.472789 0.00955959 -0.349907" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0990441 0.0392824 0.001" pos="-0.0541147 -0.871396 0.485281" quat="0.486805 0.257953 0.078056 -0.830896" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0723196 0.0257953 0.001" pos="-0.000436801 -0.291261 0.616455" quat="0.302769 0.506017 0.0621661 0.805241" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124519 0.0434238 0.001" pos="-0.324047 -0.431078 0.395844" quat="0.534033 -0.29838 0.31161 0.727102" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0643929 0.0218799 0.001" pos="0.0819423 -0.870503 0.586888" quat="0.290393 -0.375935 -0.15546 -0.866127" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.064774 0.0273369 0.001" pos="-0.207806 -0.582469 0.64426" quat="0.290496 -0.111299 -0.679983 0.663963" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0859104 0.0385476 0.001" pos="-0.024012 -0.84191 0.399251" quat="0.703081 0.268948 0.433503 -0.495398" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0438792 0.0178742 0.001" pos="-0.334561 -0.549926 0.510452" quat="0.326304 0.078752 -0.404082 -0.850906" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0885394 0.0305211 0.001" pos="0.141909 -0.84433 0.511522" quat="0.75256 0.22388 0.12375 -0.606809" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0740907 0.0234403 0.001" pos="0.107951 -0.43744 0.790419" quat="0.149767 0.118878 0.136635 0.971992" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0531841 0.0190574 0.001" pos="-0.0183844 -0.465774 0.642077" quat="0.727555 -0.38291 -0.408637 -0.396308" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.117739 0.05 0.001" pos="-0.374931 -0.490852 0.610821" quat="-0.00529146 -0.387796 0.0438484 -0.920686" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0748415 0.0309001 0.001" pos="-0.181034 -0.640739 0.559006" quat="0.357363 0.0680206 0.190007 -0.911901" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.114855 0.0409715 0.001" pos="0.229309 -0.711261 0.607645" quat="0.913202 0.311138 -0.130796 0.228357" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.104952 0.0362735 0.001" pos="-0.236446 -0.635783 0.563639" quat="0.152524 0.255388 -0.319547 -0.899669" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0429851 0.0185998 0.001" pos="0.116618 -0.823082 0.572029" quat="0.590061 -0.363977 -0.52062 -0.498301" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.10794 0.0396237 0.001" pos="0.285611 -0.277394 0.62276" quat="0.56855 0.116383 0.0706037 0.811308" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0670376 0.0258832 0.001" pos="-0.163048 -0.508384 0.599959" quat="0.531184 -0.139006 -0.219787 0.806359" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.102347 0.0437516 0.001" pos="-0.0837236 -0.297152 0.612544" quat="0.762192 -0.0447495 -0.0270789 0.645235" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.110439 0.0430892 0.001" pos="0.0888187 -0.872139 0.523003" quat="0.505697 -0.358871 0.622288 -0.477744" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110905 0.0424996 0.001" pos="-0.209851 -0.672064 0.56605" quat="0.325918 0.225912 -0.291301 -0.870566" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0665195 0.0290014 0.001" pos="0.294903 -0.382816 0.771211" quat="0.83835 0.441562 0.287324 0.140133" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0637607 0.0226642 0.001" pos="-0.194554 -0.524439 0.596981" quat="0.411173 -0.125246 0.0010019 0.902911" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0547302 0.0168106 0.001" pos="0.300594 -0.401882 0.792495" quat="0.937464 -0.305304 0.087583 0.142408" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0644918 0.0254298 0.001" pos="0.208061 -0.487099 0.852077" quat="0.711088 -0.137577 -0.403712 -0.558967" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121942 0.0480776 0.001" pos="-0.179695 -0.547374 0.66923" quat="0.671784 -0.495506 -0.384688 -0.393948" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0754511 0.0243232 0.001" pos="0.00770538 -0.411533 0.679323" quat="0.871545 -0.295744 -0.383168 -0.07828" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0941141 0.037123 0.001" pos="0.20585 -0.56303 0.872303" quat="0.756072 0.0800758 -0.278967 -0.586618" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.047686 0.0184788 0.001" pos="0.27226 -0.455141 0.84243" quat="0.891876 -0.0604581 -0.265468 -0.361149" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0646936 0.0239254 0.001" pos="-0.222601 -0.612276 0.600947" quat="0.0837964 -0.139514 0.278324 0.946599" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0713443 0.0223157 0.001" pos="0.165036 -0.881824 0.474466" quat="0.612214 0.448335 0.0658324 -0.647963" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0614211 0.0247748 0.001" pos="-0.025804 -0.859798 0.492608" quat="0.621389 0.196472 0.296483 -0.69812" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0728577 0.0232656 0.001" pos="0.0479561 -0.750305 0.599465" quat="0.22112 -0.335118 -0.327524 -0.855295" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0960212 0.0405744 0.001" pos="0.131968 -0.353488 0.781078" quat="0.423388 0.0771191 0.159308 0.888491" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0402932 0.015 0.001" pos="0.0156532 -0.28317 0.566718" quat="0.658982 0.0375814 0.272399 0.700092" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123399 0.05 0.001" pos="-0.163845 -0.727129 0.550868" quat="0.583119 0.129003 0.108341 -0.794728" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0830615 0.035465 0.001" pos="0.288962 -0.366203 0.80437" quat="0.920196 -0.254399 -0.00560115 0.297471" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.106911 0.0405973 0.001" pos="-0.0642245 -0.253444 0.580195" quat="0.38733 -0.0309305 -0.116311 0.914052" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0791717 0.0271044 0.001" pos="0.297323 -0.412999 0.802119" quat="0.994407 0.0448588 -0.0155389 0.0943442" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0640655 0.0238941 0.001" pos="-0.124487 -0.605477 0.698176" quat="0.714582 0.325106 -0.481354 0.389841" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0685188 0.0298723 0.001" pos="-0.327143 -0.458324 0.583491" quat="0.227566 0.446752 -0.0749771 0.861978" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.102468 0.0332352 0.001" pos="-0.258464 -0.608222 0.589754" quat="0.0944451 -0.131108 0.329079 0.930375" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0787737 0.0288043 0.001" pos="0.263667 -0.409919 0.82818" quat="0.883219 0.338881 4.03513e-05 0.324165" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115162 0.0367242 0.001" pos="0.27614 -0.824909 0.493182" quat="0.986901 0.0557519 0.147609 -0.0336119" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0637547 0.0223425 0.001" pos="0.348076 -0.370116 0.524471" quat="0.651449 -0.387079 0.374057 0.534664" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0670374 0.0295721 0.001" pos="0.0420996 -0.265228 0.548494" quat="0.790437 -0.00323241 0.23361 0.566237" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113785 0.0385965 0.001" pos="-0.170363 -0.380108 0.571345" quat="0.0737608 -0.228251 -0.497123 0.833864" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0673237 0.0250196 0.001" pos="0.2375 -0.399772 0.803547" quat="0.840734 0.284207 0.0394617 0.459169" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0862121 0.0363985 0.001" pos="-0.221354 -0.651253 0.598516" quat="0.352163 0.15986 -0.102572 -0.916463" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0603249 0.0198899 0.001" pos="0.1941 -0.354717 0.817986" quat="0.472419 -0.114811 -0.335263 0.806993" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0676497 0.025921 0.001" pos="0.0582311 -0.814341 0.517126" quat="0.905492 -0.234932 0.10959 -0.335978" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0452751 0.0173649 0.001" pos="-0.00538569 -0.870192 0.520856" quat="0.782746 0.0273989 0.338862 -0.521278" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0801439 0.0330019 0.001" pos="0.143003 -0.8326 0.511409" quat="0.798042 0.0591513 0.251012 -0.544631" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114603 0.0425058 0.001" pos="0.16163 -0.910499 0.444323" quat="0.603181 0.434012 0.0549881 -0.66692" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.098667 0.0378314 0.001" pos="0.0320645 -0.816599 0.601817" quat="0.278597 -0.212818 0.0378124 -0.935768" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.122989 0.0371258 0.001" pos="0.0001861 -0.238097 0.460361" quat="0.53597 -0.352428 0.0882007 0.76207" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.088994 0.0323147 0.001" pos="-0.0714422 -0.774832 0.643359" quat="0.0897042 0.464363 0.133386 0.870935" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.117368 0.0475124 0.001" pos="0.0777025 -0.925293 0.555819" quat="0.466743 -0.0413985 -0.118408 -0.875452" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0799512 0.0314337 0.001" pos="0.27918 -0.320492 0.611416" quat="0.580184 0.0051185 -0.0571785 0.81246" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.049072 0.0209617 0.001" pos="-0.0936926 -0.362697 0.599202" quat="0.409205 -0.264556 -0.0266717 0.87284" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0948336 0.0351839 0.001" pos="-0.339948 -0.592285 0.565827" quat="0.323717 0.144638 -0.289251 -0.889169" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.118589 0.0452256 0.001" pos="-0.272815 -0.601917 0.60068" quat="0.0591116 -0.111358 -0.281556 0.951226" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.115386 0.0481811 0.001" pos="-0.0987205 -0.297729 0.62801" quat="0.590468 0.0216476 0.112977 0.798821" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0624159 0.0262785 0.001" pos="0.131733 -0.508668 0.867673" quat="0.362378 -0.0415715 -0.27811 -0.888599" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.042625 0.0152597 0.001" pos="-0.104206 -0.382532 0.649025" quat="0.330427 0.0514208 0.114183 0.935487" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.100568 0.0378951 0.001" pos="0.160639 -0.318027 0.799672" quat="0.458093 -0.29655 -0.362777 0.755382" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.041918 0.0176476 0.001" pos="-0.0108939 -0.822569 0.452822" quat="0.741257 0.342163 0.187624 -0.546131" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0644066 0.0208079 0.001" pos="0.040004 -0.815004 0.624112" quat="0.918789 -0.0674398 -0.383959 -0.0620839" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0702064 0.0312477 0.001" pos="0.162873 -0.537379 0.872918" quat="0.562419 -0.181699 -0.0166753 -0.806469" material="leaf"/>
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
    <body name="avocado" pos="0.0395238 -0.379343 0.607736" quat="0.987349 -0.0459928 0.151748 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0188384 0.0188384 0.0304668" pos="0 0 -0.0024498" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0170378 0.0170378 0.0296949" pos="0 0 0.00322166" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0309166 -0.00147972 -0.000942042 0.0616093" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00147972 -0.000942042 0.0616093 -0.00591888 -0.00376817 0.0923019" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00591888 -0.00376817 0.0923019 -0.0133175 -0.00847838 0.122995" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0362303 -0.0411 0.604808" xyaxes="-0.999975 0.00705126 0 0.000565986 0.0802654 0.996773" fovy="69.4"/>
  </worldbody>
</mujoco>
