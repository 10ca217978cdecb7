<mujoco model="hard-v2-075">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.316303" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.316303 0.092355 -0.453453 0.493304" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.092355 -0.453453 0.493304 0.168528 -0.452703 0.600068" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.168528 -0.452703 0.600068 0.220781 -0.413266 0.644463" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.168528 -0.452703 0.600068 0.194066 -0.466668 0.67428" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.168528 -0.452703 0.600068 0.227964 -0.416736 0.641275" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.092355 -0.453453 0.493304 0.179967 -0.47012 0.591683" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.179967 -0.47012 0.591683 0.20397 -0.45175 0.674495" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.179967 -0.47012 0.591683 0.223869 -0.505595 0.653745" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.316303 -0.00432729 -0.424749 0.508958" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.00432729 -0.424749 0.508958 -0.0816782 -0.397284 0.62731" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.0816782 -0.397284 0.62731 -0.157237 -0.385996 0.676938" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0816782 -0.397284 0.62731 -0.0915278 -0.349796 0.720585" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.00432729 -0.424749 0.508958 0.0253487 -0.3103 0.618287" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0253487 -0.3103 0.618287 0.0509288 -0.275368 0.722772" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0253487 -0.3103 0.618287 0.0525498 -0.256296 0.650742" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.316303 -0.0426041 -0.524197 0.502263" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0426041 -0.524197 0.502263 -0.071672 -0.482799 0.648351" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.071672 -0.482799 0.648351 -0.0772968 -0.422474 0.727856" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.071672 -0.482799 0.648351 -0.123472 -0.501739 0.748077" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0426041 -0.524197 0.502263 -0.0499538 -0.462983 0.608814" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0499538 -0.462983 0.608814 -0.100315 -0.442241 0.683074" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0499538 -0.462983 0.608814 -0.0468483 -0.404069 0.66127" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0499538 -0.462983 0.608814 -0.0855576 -0.437666 0.684077" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.316303 -0.0217419 -0.610669 0.526486" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0217419 -0.610669 0.526486 -0.138591 -0.696249 0.644034" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.138591 -0.696249 0.644034 -0.172105 -0.72356 0.779555" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.138591 -0.696249 0.644034 -0.171504 -0.747323 0.746455" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0217419 -0.610669 0.526486 -0.134448 -0.72511 0.628659" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.134448 -0.72511 0.628659 -0.149733 -0.787234 0.729073" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.134448 -0.72511 0.628659 -0.157308 -0.823051 0.73077" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0217419 -0.610669 0.526486 -0.116549 -0.733624 0.62874" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.116549 -0.733624 0.62874 -0.209667 -0.807045 0.677846" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.116549 -0.733624 0.62874 -0.217377 -0.764082 0.699418" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.316303 0.0686247 -0.582511 0.548408" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0686247 -0.582511 0.548408 0.109833 -0.581528 0.700296" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.109833 -0.581528 0.700296 0.171456 -0.550445 0.778879" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.109833 -0.581528 0.700296 0.172134 -0.617546 0.795702" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.109833 -0.581528 0.700296 0.117132 -0.616131 0.791893" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="0.0686247 -0.582511 0.548408 0.0655235 -0.608729 0.706779" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0655235 -0.608729 0.706779 0.0522785 -0.669377 0.815451" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0655235 -0.608729 0.706779 0.0651877 -0.671577 0.805448" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.0655235 -0.608729 0.706779 0.0584916 -0.659166 0.805573" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="-0.0772968 -0.422474 0.727856 -0.0168731 -0.350578 0.71461" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0669838 0.0239942 0.001" pos="0.296595 -0.430346 0.618348" quat="0.763905 0.61548 0.0598059 -0.184544" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0964288 0.0319238 0.001" pos="-0.145281 -0.832854 0.680529" quat="0.713697 0.197974 -0.0721551 -0.668009" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0686282 0.0284104 0.001" pos="-0.232856 -0.669339 0.792526" quat="0.359828 -0.00450101 -0.308429 0.880554" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0674529 0.0261024 0.001" pos="-0.140307 -0.289228 0.698429" quat="0.427571 -0.129791 -0.057262 0.892781" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0837976 0.0290532 0.001" pos="-0.256861 -0.779521 0.602348" quat="0.00603178 -0.31084 -0.0124191 0.950362" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11827 0.0385412 0.001" pos="-0.0539061 -0.780743 0.782007" quat="0.891648 -0.340913 -0.157403 -0.252915" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0726957 0.0245586 0.001" pos="0.113732 -0.742307 0.78725" quat="0.849611 0.234394 -0.0082045 -0.472391" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0637296 0.0248091 0.001" pos="-0.206409 -0.742795 0.748304" quat="0.282085 0.200209 -0.270371 0.898467" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0494187 0.0153898 0.001" pos="-0.203192 -0.826996 0.683408" quat="0.271555 0.132766 0.0243533 -0.95291" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.093735 0.0374834 0.001" pos="0.273661 -0.529878 0.663777" quat="0.927093 0.0751453 -0.140631 -0.339227" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0437905 0.0192958 0.001" pos="-0.114693 -0.405533 0.645067" quat="0.207186 -0.340052 -0.554068 0.731059" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0866252 0.0269117 0.001" pos="-0.053908 -0.550727 0.797388" quat="0.894016 0.121363 -0.363708 -0.231782" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0902718 0.0364687 0.001" pos="-0.141101 -0.424125 0.766881" quat="0.452685 -0.224145 -0.277326 -0.817267" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0573886 0.0231468 0.001" pos="0.181877 -0.546898 0.695826" quat="0.260762 -0.37677 0.150948 -0.875935" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0506266 0.021886 0.001" pos="0.0558122 -0.613703 0.811055" quat="-0.0590414 0.180387 0.321696 0.927624" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.093043 0.0369565 0.001" pos="-0.183303 -0.893588 0.735995" quat="0.769449 -0.162986 -0.230712 -0.572849" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.102186 0.0379658 0.001" pos="0.319865 -0.435997 0.667235" quat="0.993062 0.0912119 0.037097 0.0642736" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.115054 0.0422819 0.001" pos="-0.24151 -0.842922 0.606432" quat="0.488898 0.0439229 0.424467 -0.76084" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0906187 0.0399806 0.001" pos="0.00816621 -0.360571 0.755488" quat="0.557096 -0.166545 -0.356576 -0.731273" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0733568 0.0236978 0.001" pos="-0.247679 -0.755769 0.75452" quat="0.197492 0.0763433 -0.214458 -0.953507" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0683816 0.0270897 0.001" pos="0.13787 -0.609666 0.766961" quat="0.849403 -0.461266 -0.251482 -0.0500516" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.053292 0.0159907 0.001" pos="0.186347 -0.611474 0.791218" quat="0.83543 -0.118512 -0.194338 -0.500244" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0923933 0.0342376 0.001" pos="-0.154388 -0.8699 0.665327" quat="0.627829 0.249357 -0.0494373 -0.735669" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0781307 0.0260655 0.001" pos="0.123993 -0.555968 0.834675" quat="0.542662 0.281453 -0.406292 0.679138" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0950997 0.0291069 0.001" pos="-0.248237 -0.723594 0.707217" quat="0.229899 0.259037 0.0068217 0.938083" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0984406 0.0433217 0.001" pos="-0.106843 -0.610541 0.756609" quat="0.732843 -0.0935849 -0.0375784 -0.672883" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0500613 0.0220442 0.001" pos="0.21662 -0.51438 0.670007" quat="0.79985 -0.154547 -0.134413 -0.56417" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0435493 0.0157168 0.001" pos="-0.0417681 -0.448351 0.716603" quat="0.826147 0.383879 -0.396972 0.11194" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.071122 0.0318142 0.001" pos="0.18375 -0.644197 0.735641" quat="0.917939 0.263592 -0.0730286 -0.287358" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0664608 0.0210593 0.001" pos="-0.19264 -0.539625 0.727672" quat="0.274071 0.0184052 0.398204 -0.875203" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.110454 0.0355124 0.001" pos="0.120856 -0.272598 0.7547" quat="0.836297 -0.269899 -0.425987 -0.215169" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.113587 0.0448759 0.001" pos="0.0261187 -0.309579 0.753395" quat="0.962553 -0.175932 -0.156991 0.133768" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.105175 0.0371428 0.001" pos="0.229899 -0.300982 0.602999" quat="0.592108 -0.434129 -0.18847 0.652242" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.102425 0.0328687 0.001" pos="0.01268 -0.441873 0.80077" quat="0.87279 0.348374 -0.339421 0.0408356" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0795392 0.029768 0.001" pos="-0.218208 -0.887671 0.629225" quat="0.616128 0.274253 0.0912233 -0.7327" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.058084 0.0216433 0.001" pos="-0.156125 -0.417376 0.739804" quat="0.27208 -0.631203 0.01881 -0.726086" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112292 0.0337863 0.001" pos="0.149915 -0.595906 0.606102" quat="0.546532 0.257301 -0.387387 -0.696441" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.118825 0.0430228 0.001" pos="-0.150703 -0.382525 0.802442" quat="0.586236 0.23364 -0.0376931 0.774803" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.102914 0.0404272 0.001" pos="-0.255288 -0.78253 0.779601" quat="0.136225 0.516049 -0.0544632 0.843901" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0823797 0.0304232 0.001" pos="0.284264 -0.474662 0.623397" quat="0.973031 -0.0167726 0.00937191 -0.229872" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0991064 0.0328823 0.001" pos="-0.283007 -0.750049 0.775143" quat="0.104071 0.0566857 -0.325252 -0.938172" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.103451 0.040454 0.001" pos="0.316497 -0.464752 0.613488" quat="0.953015 -0.230972 0.122894 -0.152683" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0780679 0.0350308 0.001" pos="0.255111 -0.456223 0.719549" quat="0.802973 -0.19917 -0.406097 -0.388138" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0735454 0.0297584 0.001" pos="-0.109111 -0.464639 0.798921" quat="0.444825 -0.349977 -0.297096 -0.769013" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0623372 0.0234503 0.001" pos="-0.135725 -0.383691 0.702238" quat="0.341771 -0.00725223 0.242367 0.907964" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.058971 0.0257177 0.001" pos="0.0963625 -0.732352 0.780989" quat="0.83746 -0.0961831 0.208195 -0.496048" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0932962 0.029364 0.001" pos="-0.254832 -0.659916 0.770182" quat="0.292521 0.0302715 -0.191561 0.936387" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0592826 0.0262611 0.001" pos="0.225443 -0.427976 0.709923" quat="0.46211 -0.56535 -0.382567 -0.566106" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.053495 0.0194637 0.001" pos="0.148988 -0.49035 0.767573" quat="0.599677 0.292443 0.248049 0.702379" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118538 0.0464737 0.001" pos="0.301121 -0.507306 0.596834" quat="0.915259 0.309973 -0.0259949 -0.256013" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0748388 0.0329705 0.001" pos="0.102764 -0.245273 0.636171" quat="0.931458 0.148534 0.12294 0.308559" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.100752 0.035876 0.001" pos="0.150494 -0.657847 0.875611" quat="0.92141 -0.274324 -0.273852 -0.0274769" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112067 0.045644 0.001" pos="-0.15603 -0.866582 0.754343" quat="0.746757 -0.179611 -0.361505 -0.52859" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0419143 0.015 0.001" pos="-0.195291 -0.794676 0.734074" quat="0.23758 -0.718844 0.221555 -0.614599" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122927 0.0428275 0.001" pos="0.0725154 -0.802515 0.762723" quat="0.719366 0.0952686 0.125713 -0.676486" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0948615 0.0314256 0.001" pos="0.150759 -0.278671 0.683058" quat="0.964166 0.261507 0.0140289 0.0424357" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.098329 0.0344726 0.001" pos="0.229328 -0.667768 0.714447" quat="0.918258 0.147597 0.148517 -0.336096" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0407416 0.015 0.001" pos="0.241492 -0.460662 0.620856" quat="0.937205 0.255476 -0.0696789 -0.226988" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.121975 0.0398276 0.001" pos="-0.175867 -0.91479 0.686546" quat="0.634584 0.0436572 0.193231 -0.747033" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105094 0.0467916 0.001" pos="0.0949925 -0.704168 0.779008" quat="0.54564 -0.151961 -0.0418933 -0.823061" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0441292 0.015 0.001" pos="-0.115252 -0.417445 0.700869" quat="0.516763 -0.45347 -0.295455 -0.663345" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0801822 0.0351528 0.001" pos="0.134931 -0.612893 0.818831" quat="0.921376 -0.129048 -0.343761 0.127442" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0709845 0.0270252 0.001" pos="-0.161179 -0.802607 0.751631" quat="0.691431 -0.193607 0.144891 -0.680768" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0613871 0.0275719 0.001" pos="-0.123035 -0.793121 0.701665" quat="0.822565 -0.212175 0.126739 -0.512158" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0940243 0.040353 0.001" pos="0.0139198 -0.731983 0.728859" quat="0.513272 0.0253823 0.193134 -0.835827" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.123775 0.046856 0.001" pos="-0.300057 -0.776678 0.771479" quat="0.187152 -0.0630056 0.448881 -0.871499" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0709355 0.0314545 0.001" pos="-0.282572 -0.766693 0.694486" quat="0.256446 0.0270887 -0.299667 0.918532" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.11069 0.0370515 0.001" pos="0.130041 -0.371563 0.710074" quat="0.545592 0.00251122 -0.536976 0.643412" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0435095 0.0165225 0.001" pos="-0.14092 -0.797068 0.750126" quat="0.843994 -0.221439 0.0888598 -0.480357" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0684279 0.0285452 0.001" pos="0.00725074 -0.62212 0.867407" quat="0.368815 0.306782 -0.12147 0.868968" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0510003 0.0168337 0.001" pos="-0.264148 -0.803285 0.640783" quat="0.106532 -0.27553 0.252845 0.921305" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101398 0.0333126 0.001" pos="-0.176651 -0.606219 0.759227" quat="0.575108 0.276058 0.00456546 0.770079" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0406519 0.015 0.001" pos="-0.223459 -0.831354 0.632952" quat="0.520295 0.167526 0.47477 -0.689799" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0794999 0.0272881 0.001" pos="-0.0119595 -0.193848 0.668877" quat="0.214285 0.358519 0.602411 0.680182" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0647951 0.0222821 0.001" pos="0.125547 -0.690371 0.806762" quat="0.968419 -0.0539009 -0.0866841 -0.227477" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0899878 0.0330012 0.001" pos="0.268887 -0.485978 0.686309" quat="0.879058 0.195836 -0.360154 -0.243298" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0442241 0.0150578 0.001" pos="-0.187976 -0.755307 0.75717" quat="0.151585 0.382109 0.273774 0.869519" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0444203 0.0161391 0.001" pos="0.043774 -0.332563 0.729952" quat="0.484564 -0.512775 0.125062 -0.697581" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.099431 0.0439754 0.001" pos="-0.248162 -0.785195 0.775725" quat="0.110015 0.275019 -0.0185793 0.954943" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0583209 0.0202127 0.001" pos="-0.157519 -0.37799 0.687596" quat="0.0337723 -0.11334 -0.128325 -0.984655" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0964959 0.0309387 0.001" pos="0.263617 -0.371584 0.632054" quat="0.856467 0.273059 0.1852 0.396994" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0621501 0.0266198 0.001" pos="-0.0957367 -0.750538 0.736923" quat="0.889556 -0.300687 -0.0920346 -0.331372" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0955888 0.0315793 0.001" pos="0.127854 -0.455417 0.774514" quat="0.611216 0.162842 0.0355459 0.773715" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.124345 0.0493025 0.001" pos="0.00572773 -0.76476 0.726572" quat="0.528284 0.083841 0.107449 -0.838058" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.108275 0.0465143 0.001" pos="-0.194887 -0.554424 0.660522" quat="0.259781 0.148429 -0.0720415 -0.951469" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0410081 0.0159292 0.001" pos="0.214565 -0.616305 0.761781" quat="0.978787 0.116159 0.156941 -0.0620736" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0701224 0.0258634 0.001" pos="-0.181238 -0.450366 0.657948" quat="0.0742023 0.138429 0.176152 -0.971752" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0642736 0.0234664 0.001" pos="-0.241952 -0.78859 0.612188" quat="-0.11119 0.321563 -0.37849 -0.860801" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0595308 0.0228777 0.001" pos="-0.141594 -0.710605 0.804004" quat="0.818887 0.173446 -0.390246 0.383469" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0421328 0.015 0.001" pos="-0.205695 -0.711045 0.774367" quat="0.247705 0.373399 0.289078 0.845961" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.123562 0.0498737 0.001" pos="-0.161969 -0.90304 0.606771" quat="0.384996 0.608041 -0.419175 -0.553495" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0832202 0.0358658 0.001" pos="-0.249703 -0.842988 0.718174" quat="0.127245 0.0666551 -0.305815 -0.941192" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110181 0.0346212 0.001" pos="-0.252043 -0.806985 0.741318" quat="0.386477 -0.0474413 0.20109 -0.898859" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117518 0.0421235 0.001" pos="0.269286 -0.571532 0.653433" quat="0.881403 -0.13175 0.120266 -0.437385" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109677 0.0461461 0.001" pos="-0.139396 -0.625223 0.754595" quat="0.650829 -0.112072 0.0882455 -0.745704" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0418125 0.015 0.001" pos="-0.186025 -0.847369 0.699848" quat="0.786738 -0.0643052 -0.257536 -0.557301" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0917573 0.0375091 0.001" pos="-0.240651 -0.867771 0.689216" quat="0.623868 -0.0422322 0.128692 -0.769703" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0652967 0.0217841 0.001" pos="-0.118093 -0.698539 0.772045" quat="0.780788 -0.39036 -0.487816 0.00491219" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0956398 0.0356652 0.001" pos="-0.266848 -0.761515 0.751641" quat="0.312294 0.311764 -0.304205 0.844236" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0424277 0.015 0.001" pos="-0.0424572 -0.497154 0.708649" quat="0.916058 0.0791446 -0.387475 -0.0666123" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105557 0.0465082 0.001" pos="0.0944748 -0.383904 0.727814" quat="0.852576 0.0629641 -0.296687 -0.42559" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.053514 0.0162282 0.001" pos="-0.080076 -0.538257 0.784818" quat="0.893639 -0.08707 -0.290483 -0.33083" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.04211 0.0178444 0.001" pos="-0.0911398 -0.777018 0.695821" quat="0.97348 0.01377 -0.143004 -0.178036" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0794785 0.0292493 0.001" pos="-0.143903 -0.36744 0.659782" quat="0.414098 -0.140517 0.0053313 0.899305" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0661278 0.0283951 0.001" pos="0.24337 -0.460641 0.698176" quat="0.830141 -0.12331 -0.412864 -0.353842" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0560407 0.0221558 0.001" pos="0.082478 -0.221552 0.693017" quat="0.861545 -0.112016 0.0234626 0.494613" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0848404 0.034425 0.001" pos="-0.0559751 -0.803029 0.73401" quat="0.709634 0.66848 -0.222313 -0.0113907" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.111178 -0.32909 0.3" quat="0.92819 0 0 -0.372106" material="board"/>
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
    <body name="avocado" pos="-0.00117778 -0.36909 0.607732" quat="0.999161 -0.0408666 -0.00276029 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183002 0.0183002 0.0209174" pos="0 0 -0.00240635" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0158754 0.0158754 0.0201592" pos="0 0 0.00316452" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0213237 -0.00167793 0.00107986 0.050255" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00167793 0.00107986 0.050255 -0.00671174 0.00431945 0.0791863" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00671174 0.00431945 0.0791863 -0.0151014 0.00971875 0.108118" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00689805 -0.0130769 0.574063" xyaxes="-0.996994 0.0774732 0 0.00251486 0.0323635 0.999473" fovy="69.4"/>
  </worldbody>
</mujoco>
