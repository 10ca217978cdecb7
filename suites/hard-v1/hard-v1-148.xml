<mujoco model="hard-v1-148">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.25803" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.25803 0.0717121 -0.537619 0.43804" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0717121 -0.537619 0.43804 0.178729 -0.588145 0.503321" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.178729 -0.588145 0.503321 0.21169 -0.637991 0.558148" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.178729 -0.588145 0.503321 0.277795 -0.586746 0.521669" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.178729 -0.588145 0.503321 0.255357 -0.567173 0.561706" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0717121 -0.537619 0.43804 0.0740194 -0.471186 0.552388" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0740194 -0.471186 0.552388 0.0573691 -0.398456 0.627076" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0740194 -0.471186 0.552388 0.0538056 -0.451425 0.645167" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.25803 0.0320772 -0.447228 0.446138" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0320772 -0.447228 0.446138 -0.00227263 -0.447613 0.574011" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00227263 -0.447613 0.574011 -0.0332356 -0.453259 0.648111" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00227263 -0.447613 0.574011 0.0306729 -0.427089 0.671387" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0320772 -0.447228 0.446138 0.0347419 -0.462511 0.58168" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0347419 -0.462511 0.58168 0.0725137 -0.472923 0.67134" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0347419 -0.462511 0.58168 0.00859977 -0.438509 0.664952" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.0320772 -0.447228 0.446138 0.0779859 -0.444571 0.555429" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0779859 -0.444571 0.555429 0.0685899 -0.410682 0.622459" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0779859 -0.444571 0.555429 0.071662 -0.428708 0.640397" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.25803 -0.0922226 -0.535029 0.501535" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0922226 -0.535029 0.501535 -0.197123 -0.612848 0.660299" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.197123 -0.612848 0.660299 -0.253104 -0.702129 0.753341" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.197123 -0.612848 0.660299 -0.293396 -0.599561 0.745338" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0922226 -0.535029 0.501535 -0.133057 -0.590001 0.695786" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.133057 -0.590001 0.695786 -0.202839 -0.646793 0.817714" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.133057 -0.590001 0.695786 -0.133946 -0.563419 0.834351" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.133057 -0.590001 0.695786 -0.10514 -0.610819 0.825978" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0922226 -0.535029 0.501535 -0.221677 -0.613988 0.617886" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.221677 -0.613988 0.617886 -0.330334 -0.671983 0.665574" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.221677 -0.613988 0.617886 -0.349904 -0.66035 0.659501" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.25803 0.00633234 -0.597918 0.441977" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.00633234 -0.597918 0.441977 -0.0315107 -0.71014 0.536721" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0315107 -0.71014 0.536721 -0.0758662 -0.742003 0.61747" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0315107 -0.71014 0.536721 -0.056307 -0.743203 0.640357" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0315107 -0.71014 0.536721 -0.0979671 -0.766815 0.617617" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.00633234 -0.597918 0.441977 0.0607993 -0.533882 0.571623" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0607993 -0.533882 0.571623 0.123639 -0.509866 0.656519" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0607993 -0.533882 0.571623 0.0642118 -0.483505 0.65144" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0607993 -0.533882 0.571623 0.0574196 -0.497809 0.667512" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="-0.133335 -0.581694 0.739091 0.0608595 -0.39563 0.704643" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0923156 0.0318342 0.001" pos="0.0818445 -0.483067 0.700569" quat="0.7493 -0.0174666 -0.474941 -0.461167" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0749164 0.0228462 0.001" pos="-0.0126914 -0.78784 0.655181" quat="0.89247 0.155298 -0.341205 -0.250914" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0685268 0.0252501 0.001" pos="-0.145922 -0.767623 0.583947" quat="0.195098 0.138373 0.127259 -0.962598" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.111099 0.0410907 0.001" pos="-0.330202 -0.777655 0.688129" quat="0.435512 0.0679905 0.474795 -0.761759" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0583732 0.0193022 0.001" pos="0.0844241 -0.457319 0.678684" quat="0.49169 0.256239 -0.0806278 0.8283" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.116656 0.0405404 0.001" pos="0.0335323 -0.83286 0.634705" quat="0.897874 0.0836073 -0.14446 -0.407385" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0788017 0.0313725 0.001" pos="0.321934 -0.516379 0.565247" quat="0.747881 0.419466 -0.0222915 0.514029" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0880243 0.0315748 0.001" pos="0.187296 -0.728244 0.521311" quat="0.631243 0.0545122 0.165702 -0.755714" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0757399 0.0264548 0.001" pos="0.294251 -0.571325 0.440514" quat="0.87191 -0.0689296 0.465017 0.13704" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.100119 0.0356762 0.001" pos="0.0649273 -0.455284 0.697446" quat="0.93344 -0.0962358 -0.341408 -0.0535644" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0935139 0.0317126 0.001" pos="-0.252992 -0.800155 0.706799" quat="0.681957 0.188282 0.122281 -0.696083" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0799798 0.0337471 0.001" pos="-0.0613619 -0.496554 0.651115" quat="0.28307 0.0377298 -0.42171 -0.860586" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0937589 0.0281826 0.001" pos="0.159677 -0.47694 0.677814" quat="0.940505 -0.133043 -0.180906 -0.254996" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.097534 0.0349682 0.001" pos="-0.387491 -0.587221 0.684858" quat="-0.110841 -0.263899 -0.540161 0.79139" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0904476 0.0349953 0.001" pos="-0.36181 -0.596798 0.706776" quat="0.298148 0.290338 -0.0317149 0.908739" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.064263 0.0288762 0.001" pos="-0.00496072 -0.422919 0.636348" quat="0.0599552 0.0738541 -0.0541644 0.993991" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.107217 0.0365245 0.001" pos="-0.393784 -0.575185 0.680031" quat="0.121062 -0.27322 0.0570909 0.952594" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0491148 0.0216115 0.001" pos="-0.377665 -0.695374 0.613531" quat="0.420488 0.326641 0.217029 -0.818165" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0799161 0.0301269 0.001" pos="-0.0228724 -0.813418 0.642619" quat="0.735731 -0.463921 0.0717494 -0.48819" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0564789 0.0246345 0.001" pos="0.121801 -0.471613 0.668143" quat="0.624235 -0.747141 -0.213998 0.0794704" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.115315 0.046046 0.001" pos="0.0474859 -0.693767 0.688389" quat="0.915239 -0.182677 -0.345291 0.0986925" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0944395 0.0332619 0.001" pos="-0.202582 -0.489318 0.790441" quat="0.429519 -0.0189642 -0.143277 0.891418" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123953 0.05 0.001" pos="0.0216449 -0.791926 0.698911" quat="0.67579 -0.6176 -0.115888 -0.385289" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0996137 0.0349128 0.001" pos="-0.0253086 -0.543882 0.809691" quat="0.805474 0.569019 -0.012602 0.165136" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0471489 0.0209402 0.001" pos="-0.345237 -0.605078 0.625272" quat="0.319221 -0.136326 0.0384758 0.937034" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123866 0.0409503 0.001" pos="0.342031 -0.599398 0.584512" quat="0.972565 0.158491 -0.0756452 0.152564" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.110806 0.033772 0.001" pos="0.064325 -0.614393 0.698282" quat="0.58811 -0.418378 -0.0310954 -0.691462" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0547737 0.019377 0.001" pos="-0.247916 -0.625988 0.762562" quat="-0.0340867 -0.102475 -0.438728 0.892107" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.122545 0.0414219 0.001" pos="0.127523 -0.549479 0.695308" quat="0.845653 -0.181454 -0.227693 -0.447328" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0716441 0.0313125 0.001" pos="0.127898 -0.422633 0.679642" quat="0.960813 -0.0663803 -0.217965 0.157869" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.107062 0.038589 0.001" pos="0.0910228 -0.399029 0.683347" quat="0.620477 0.106484 -0.110303 0.769092" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0872346 0.0329002 0.001" pos="0.0185203 -0.337306 0.664336" quat="0.722544 0.152488 0.129723 0.661702" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0442276 0.0161155 0.001" pos="0.268088 -0.636524 0.545321" quat="0.948569 -0.306062 0.0801074 0.011247" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0447325 0.015 0.001" pos="-0.000281347 -0.473835 0.647972" quat="0.151878 -0.121059 0.301355 -0.933522" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0446035 0.0169075 0.001" pos="-0.155184 -0.756265 0.604677" quat="0.0875842 -0.111112 -0.0163407 0.989806" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0710077 0.0301971 0.001" pos="-0.330409 -0.695157 0.58453" quat="0.356513 0.419588 -0.0411168 -0.833758" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.113009 0.0467541 0.001" pos="-0.321532 -0.658244 0.776476" quat="0.098054 0.112435 0.316799 -0.936687" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0994329 0.0407764 0.001" pos="0.09715 -0.592843 0.70412" quat="0.793868 0.196016 -0.462827 -0.342261" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0608659 0.027255 0.001" pos="0.109424 -0.402261 0.680379" quat="0.906431 -0.134126 -0.394442 -0.0693386" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0932777 0.0366284 0.001" pos="-0.19227 -0.733185 0.756261" quat="0.625743 0.220166 -0.110632 -0.74009" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0577597 0.0219831 0.001" pos="0.12301 -0.440276 0.648425" quat="0.739282 0.000537307 -0.0172141 0.673176" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.071328 0.0238305 0.001" pos="-0.0940019 -0.675973 0.679237" quat="0.477282 0.232117 -0.0606857 0.845364" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0575924 0.0219012 0.001" pos="0.315304 -0.642173 0.493552" quat="0.862808 -0.117967 0.279726 -0.404227" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0532814 0.0219671 0.001" pos="-0.101309 -0.51609 0.773457" quat="0.855078 -0.0687738 -0.0844168 0.506938" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11564 0.0474904 0.001" pos="-0.403446 -0.630883 0.682293" quat="0.148128 0.238458 0.0908148 -0.955483" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0785795 0.0333652 0.001" pos="-0.0320105 -0.365213 0.693771" quat="0.255071 0.348413 0.392639 0.812023" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0533835 0.0186563 0.001" pos="-0.0282286 -0.518759 0.64158" quat="0.61173 -0.319283 0.204011 -0.694423" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0698289 0.0232611 0.001" pos="-0.348037 -0.663552 0.734597" quat="0.419406 0.0450748 0.05368 -0.905089" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.122426 0.0477079 0.001" pos="-0.00897207 -0.378121 0.65514" quat="0.367554 -0.351213 -0.527747 0.680468" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0848604 0.034615 0.001" pos="-0.345549 -0.744675 0.622942" quat="0.613036 0.140431 0.0540825 -0.775591" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.10799 0.0412128 0.001" pos="-0.0916115 -0.84679 0.563899" quat="0.608879 0.0143097 0.144862 -0.779792" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.065186 0.0246211 0.001" pos="-0.323216 -0.740496 0.635639" quat="0.673351 -0.011178 0.229647 -0.702663" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0717103 0.0318612 0.001" pos="0.0431159 -0.478373 0.669108" quat="0.927226 -0.0637955 -0.314622 -0.192861" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.101405 0.0341144 0.001" pos="0.0099789 -0.628041 0.826983" quat="0.97039 0.229829 -0.0213118 -0.0711855" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107575 0.0371498 0.001" pos="0.13193 -0.58145 0.702203" quat="0.892218 0.0562121 -0.328082 -0.305203" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0872121 0.0386034 0.001" pos="-0.050319 -0.660953 0.700743" quat="0.691859 0.224995 -0.215086 0.651495" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0466814 0.015 0.001" pos="-0.283398 -0.744618 0.720454" quat="0.275606 0.422461 -0.283127 -0.815725" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.113663 0.0458175 0.001" pos="-0.0541472 -0.439248 0.665197" quat="0.0112763 -0.1047 0.288721 -0.951604" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0596455 0.0194507 0.001" pos="-0.358467 -0.635516 0.611955" quat="0.0507338 -0.305282 -0.27142 0.91135" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0492013 0.0203217 0.001" pos="-0.257028 -0.613389 0.826046" quat="0.276486 -0.0390912 -0.360534 0.889968" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0968918 0.0400264 0.001" pos="-0.0473216 -0.346997 0.663841" quat="0.624098 0.127781 -0.0753082 0.767139" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106548 0.0333657 0.001" pos="-0.419821 -0.596283 0.674486" quat="0.311935 -0.0353015 -0.267526 0.910978" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.11997 0.0488044 0.001" pos="-0.100046 -0.509758 0.654885" quat="0.249193 0.0333383 -0.406463 -0.878396" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.050854 0.0198307 0.001" pos="-0.107096 -0.536263 0.748563" quat="0.787753 0.167894 -0.0977236 0.584558" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.100141 0.0412589 0.001" pos="-0.0610347 -0.875293 0.628842" quat="0.811861 0.0355061 -0.0852533 -0.5765" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0967725 0.0435229 0.001" pos="-0.167528 -0.528819 0.8114" quat="0.649221 0.139176 -0.406193 0.627813" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0986107 0.038829 0.001" pos="0.00809009 -0.603021 0.83102" quat="0.97569 -0.215306 -0.0290906 0.0287526" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0674031 0.0223238 0.001" pos="-0.176604 -0.632609 0.86074" quat="0.176939 -0.187272 -0.189228 -0.947531" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101829 0.0327666 0.001" pos="0.297098 -0.686448 0.4989" quat="0.912034 0.220731 0.179119 -0.295613" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121829 0.05 0.001" pos="0.189014 -0.526313 0.632931" quat="0.928088 -0.297584 0.144239 -0.171149" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0650445 0.0276072 0.001" pos="0.18559 -0.623179 0.629492" quat="0.457653 0.379663 -0.540261 0.595422" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0598536 0.0180453 0.001" pos="-0.345924 -0.704996 0.60517" quat="0.499561 0.190482 0.434678 -0.724714" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.111131 0.0376739 0.001" pos="-0.264646 -0.508328 0.819059" quat="0.748057 0.0996853 -0.371039 0.541114" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.119581 0.0472828 0.001" pos="-0.124873 -0.526305 0.588612" quat="0.302801 0.0327001 0.0998641 -0.947243" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.115051 0.0345517 0.001" pos="-0.0643986 -0.86195 0.598255" quat="0.577447 0.326956 -0.311429 -0.680196" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0774752 0.0317694 0.001" pos="0.101157 -0.442107 0.575467" quat="0.701145 -0.4016 -0.217419 0.547578" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0407249 0.017785 0.001" pos="0.165235 -0.501395 0.623426" quat="0.955466 0.187159 0.218191 0.0666941" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0905851 0.0297128 0.001" pos="0.222629 -0.515349 0.620201" quat="0.834523 -0.521865 0.162142 0.0702781" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0603213 0.0203532 0.001" pos="-0.00960605 -0.521825 0.648482" quat="0.766756 -0.0775178 -0.136714 -0.622403" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0421733 0.015 0.001" pos="0.0634232 -0.518053 0.696989" quat="0.697774 -0.0788381 -0.515367 -0.491216" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0619742 0.0214289 0.001" pos="-0.306466 -0.691053 0.699729" quat="0.143213 0.134671 0.196964 -0.960499" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0682498 0.0272039 0.001" pos="0.318687 -0.519267 0.495117" quat="0.858797 0.0898195 0.232505 0.447594" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.105041 0.0362111 0.001" pos="0.149438 -0.414337 0.659467" quat="0.961194 0.266068 0.0621867 0.0380437" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.078975 0.0257334 0.001" pos="-0.264887 -0.709364 0.701805" quat="0.721375 -0.0739312 -0.406387 -0.555879" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0420628 0.0180745 0.001" pos="0.172515 -0.672087 0.581343" quat="0.393823 -0.0584638 -0.40111 -0.824982" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.059014 0.022879 0.001" pos="-0.139839 -0.757536 0.587755" quat="0.128781 0.151414 0.00613544 -0.980026" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0973533 0.0387266 0.001" pos="-0.275061 -0.676689 0.740211" quat="0.284748 0.0435099 0.499729 -0.816882" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114448 0.0389077 0.001" pos="0.189888 -0.398249 0.647145" quat="0.967679 0.141059 -0.171098 0.120106" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0763058 0.033304 0.001" pos="0.0860655 -0.404695 0.689124" quat="0.88568 0.335144 -0.138497 0.289943" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0785383 0.0264145 0.001" pos="-0.351098 -0.737309 0.60598" quat="0.518607 0.285806 0.144926 -0.79269" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113233 0.0382439 0.001" pos="0.208556 -0.536289 0.566338" quat="0.759528 0.626492 0.0967132 -0.145849" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0884411 0.0315247 0.001" pos="-0.183607 -0.667932 0.861772" quat="0.325406 -0.121788 -0.187868 -0.918686" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.117899 0.037348 0.001" pos="-0.133283 -0.434183 0.82218" quat="0.698693 0.117822 0.0849083 0.700526" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.115405 0.0499008 0.001" pos="-0.00752743 -0.571294 0.808235" quat="0.971577 0.198228 -0.12336 0.0390575" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0561206 0.0215965 0.001" pos="0.00377171 -0.365402 0.65035" quat="0.621346 -0.0268613 -0.156265 0.767326" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.118519 0.0451948 0.001" pos="-0.294389 -0.699996 0.743819" quat="0.249108 0.202191 -0.0376728 -0.946385" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0565937 0.0192413 0.001" pos="0.0355478 -0.490068 0.705084" quat="0.706789 -0.185727 -0.158493 -0.663953" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0459405 0.015 0.001" pos="0.102358 -0.424608 0.652252" quat="0.90493 0.104951 -0.0022018 0.412409" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0629762 0.0283176 0.001" pos="-0.284409 -0.528893 0.762854" quat="0.68418 -0.0917363 -0.353519 0.631274" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.068796 0.0296704 0.001" pos="0.0691276 -0.498143 0.66847" quat="0.879829 -0.0778653 -0.110226 -0.455729" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.1147 0.0418972 0.001" pos="-0.132673 -0.647445 0.666831" quat="0.416515 0.112252 -0.204045 0.878795" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.114497 0.0416738 0.001" pos="-0.158484 -0.435953 0.625528" quat="0.0589979 -0.0763587 -0.0924185 0.991034" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.105973 0.0328278 0.001" pos="0.0664166 -0.59274 0.741954" quat="0.699669 -0.218287 -0.241307 -0.63607" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0850972 0.0318627 0.001" pos="0.272891 -0.468636 0.563268" quat="0.665439 0.380493 0.309898 0.562476" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0997965 0.0336365 0.001" pos="-0.0347773 -0.444413 0.6341" quat="0.296712 0.0705806 0.194565 0.932268" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0788301 0.0239326 0.001" pos="-0.298216 -0.739416 0.70166" quat="0.695307 -0.231993 -0.138884 -0.665912" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0951402 0.0364657 0.001" pos="-0.0333485 -0.50046 0.690569" quat="-0.0204843 -0.242988 0.252672 -0.936319" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0688621 0.0258634 0.001" pos="-0.125619 -0.722155 0.58294" quat="0.0119459 0.0174168 -0.0849645 0.99616" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.051463 0.0175568 0.001" pos="-0.198003 -0.560108 0.820441" quat="0.0683657 0.109775 -0.015585 0.99148" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.050441 0.0212376 0.001" pos="0.101242 -0.482719 0.654172" quat="0.844907 -0.0570498 -0.233589 -0.477822" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.090159 0.0287915 0.001" pos="0.175969 -0.461024 0.656717" quat="0.992444 -0.0833949 0.0648094 0.0624509" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0756394 0.0272067 0.001" pos="-0.11172 -0.697144 0.810261" quat="0.695026 -0.0971391 0.0310123 -0.711717" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0899956 0.0355338 0.001" pos="-0.110808 -0.665312 0.826679" quat="0.771462 -0.115733 -0.194588 -0.594632" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0428203 0.015421 0.001" pos="0.0135216 -0.499922 0.664281" quat="0.0891968 -0.24367 -0.112235 -0.959204" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0820873 0.0261997 0.001" pos="0.189285 -0.446883 0.622611" quat="0.901076 -0.161675 0.12518 0.382431" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107966 0.0414493 0.001" pos="-0.328359 -0.664964 0.651017" quat="0.0929215 0.161423 -0.0737941 -0.979726" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0934193 0.0383416 0.001" pos="-0.256659 -0.796003 0.701609" quat="0.688884 0.0317944 0.296439 -0.66072" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0824959 0.0298617 0.001" pos="0.0609216 -0.547394 0.709219" quat="0.0570732 -0.54448 0.182692 -0.816644" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0600084 -0.343009 0.3" quat="0.966828 0 0 -0.255427" material="board"/>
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
    <body name="avocado" pos="0.0499916 -0.383009 0.602219" quat="0.994538 0.100107 0.0295467 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213183 0.0213183 0.0244653" pos="0 0 -0.00539501" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0163718 0.0163718 0.0227655" pos="0 0 0.00709481" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0278603 0.0005283 0.000899 0.0530217" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0005283 0.000899 0.0530217 0.0021132 0.003596 0.0781831" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0021132 0.003596 0.0781831 0.0047547 0.008091 0.103345" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0716289 -0.0745779 0.607224" xyaxes="-0.997548 0.0699807 0 -0.00113269 -0.0161461 0.999869" fovy="69.4"/>
  </worldbody>
</mujoco>
