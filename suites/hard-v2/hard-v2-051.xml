<mujoco model="hard-v2-051">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.33174" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.33174 -0.0436846 -0.586057 0.50992" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0436846 -0.586057 0.50992 -0.0729577 -0.571878 0.630854" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0729577 -0.571878 0.630854 -0.120038 -0.544164 0.696088" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0729577 -0.571878 0.630854 -0.0628701 -0.561642 0.724587" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0729577 -0.571878 0.630854 -0.112399 -0.553161 0.692347" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0436846 -0.586057 0.50992 -0.0564785 -0.589684 0.666538" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0564785 -0.589684 0.666538 -0.0630212 -0.54887 0.776797" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0564785 -0.589684 0.666538 -0.109051 -0.623129 0.747961" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.0564785 -0.589684 0.666538 -0.0988269 -0.634604 0.767249" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.33174 0.116958 -0.503137 0.544178" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.116958 -0.503137 0.544178 0.254769 -0.486933 0.649961" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.254769 -0.486933 0.649961 0.299301 -0.433686 0.747511" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.254769 -0.486933 0.649961 0.344336 -0.445441 0.68865" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.116958 -0.503137 0.544178 0.257468 -0.521561 0.654326" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.257468 -0.521561 0.654326 0.35459 -0.564559 0.684475" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.257468 -0.521561 0.654326 0.36355 -0.565183 0.730426" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.116958 -0.503137 0.544178 0.22975 -0.547128 0.625214" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.22975 -0.547128 0.625214 0.299747 -0.511283 0.701012" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.22975 -0.547128 0.625214 0.290963 -0.593368 0.711925" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.33174 -0.0190056 -0.460259 0.508313" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0190056 -0.460259 0.508313 -0.0238023 -0.369892 0.595089" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0238023 -0.369892 0.595089 -0.0454926 -0.336535 0.68078" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0238023 -0.369892 0.595089 -0.0156357 -0.341604 0.684618" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0238023 -0.369892 0.595089 -0.0330885 -0.33114 0.671204" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0190056 -0.460259 0.508313 -0.0649868 -0.456942 0.617691" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0649868 -0.456942 0.617691 -0.0667117 -0.451243 0.709031" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0649868 -0.456942 0.617691 -0.0909991 -0.410099 0.668059" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0190056 -0.460259 0.508313 -0.0396799 -0.353243 0.579361" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0396799 -0.353243 0.579361 -0.0571161 -0.272445 0.590931" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0396799 -0.353243 0.579361 -0.026562 -0.273275 0.625722" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0193533 -0.354481 0.643863 0.0248198 -0.317754 0.628229" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0489574 0.0174418 0.001" pos="0.0230409 -0.241598 0.600688" quat="0.937636 0.0928446 0.232593 0.24108" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0477146 0.0176654 0.001" pos="-0.0391099 -0.619338 0.695473" quat="0.837678 -0.169112 -0.0724633 -0.514242" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0414936 0.016537 0.001" pos="0.372557 -0.620296 0.721885" quat="0.737639 0.188693 -0.0625845 -0.645265" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0473005 0.0175436 0.001" pos="0.355297 -0.52876 0.680788" quat="0.914415 0.34917 0.0934138 -0.182205" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0854755 0.0305205 0.001" pos="0.27812 -0.493 0.821333" quat="0.55252 -0.330734 -0.331778 -0.68939" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0632488 0.0265836 0.001" pos="-0.00610697 -0.494925 0.732307" quat="0.891403 -0.304397 -0.0536662 -0.331457" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0889348 0.0282754 0.001" pos="0.398955 -0.511594 0.64577" quat="0.903712 -0.30199 0.226419 -0.202091" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.082131 0.0339523 0.001" pos="0.351801 -0.623538 0.750668" quat="0.65842 -0.357342 -0.212664 -0.627347" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0426196 0.0156743 0.001" pos="-0.137811 -0.649172 0.727353" quat="0.240904 0.117743 0.0812738 -0.959946" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0437188 0.0172017 0.001" pos="0.306206 -0.478553 0.779664" quat="0.766748 -0.0934965 -0.405609 -0.48871" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0891237 0.0301672 0.001" pos="0.00604635 -0.615367 0.803956" quat="0.844699 -0.331194 -0.172785 -0.383327" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0633158 0.0222585 0.001" pos="-0.0520576 -0.249522 0.55801" quat="0.605067 -0.0924952 0.390708 0.687522" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0690482 0.021066 0.001" pos="0.379311 -0.54297 0.751663" quat="0.529834 0.678938 -0.22729 0.454597" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.064503 0.0211024 0.001" pos="-0.0446173 -0.397404 0.731917" quat="0.6951 0.149469 -0.555412 -0.431292" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0844207 0.0372133 0.001" pos="0.264311 -0.475035 0.83088" quat="0.189595 -0.536736 0.0991348 -0.816174" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.056443 0.0245321 0.001" pos="-0.00844211 -0.283717 0.639432" quat="0.748336 -0.124981 -0.0561759 0.649012" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0850666 0.0267833 0.001" pos="0.0062345 -0.214909 0.633273" quat="0.872326 0.216081 -0.146945 0.413236" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0700622 0.0272036 0.001" pos="-0.0169808 -0.515782 0.726685" quat="0.868127 -0.194269 -0.0758452 -0.450403" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0652843 0.0261368 0.001" pos="0.352415 -0.482971 0.782086" quat="0.902168 0.12992 -0.28183 -0.299642" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0760021 0.028245 0.001" pos="0.353427 -0.642891 0.650397" quat="0.698257 0.297855 -0.0455923 -0.649339" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.097071 0.031025 0.001" pos="0.0176644 -0.221006 0.538942" quat="0.895317 -0.109664 0.197194 0.384052" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0736583 0.0241054 0.001" pos="-0.131735 -0.249385 0.554333" quat="0.151296 -0.222158 -0.076104 0.960189" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.107176 0.043601 0.001" pos="-0.189696 -0.537597 0.75338" quat="0.356434 0.0429073 -0.129456 0.924313" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0740518 0.0276444 0.001" pos="-0.145381 -0.413384 0.726584" quat="0.132906 0.201574 0.510315 0.825399" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.101683 0.0437964 0.001" pos="0.304602 -0.653349 0.743079" quat="0.646312 -0.152601 -0.124728 -0.737182" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0785826 0.0264486 0.001" pos="-0.189168 -0.497826 0.654813" quat="0.342664 -0.0709653 0.439068 0.827505" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.108529 0.0330489 0.001" pos="-0.0923776 -0.258 0.4832" quat="0.155689 -0.546276 -0.171263 0.804992" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0609802 0.023358 0.001" pos="0.236308 -0.641194 0.707393" quat="0.524178 0.0173961 -0.333212 -0.78352" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0526064 0.0227556 0.001" pos="0.366273 -0.549339 0.796093" quat="0.580202 0.428377 -0.445233 0.530685" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0801558 0.0275237 0.001" pos="-0.0152733 -0.479964 0.731521" quat="0.864529 0.0599567 -0.0172859 0.498695" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0870035 0.0274559 0.001" pos="0.37969 -0.488496 0.77073" quat="0.768615 -0.562379 0.0363881 -0.302714" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0496966 0.0185541 0.001" pos="-0.109089 -0.583498 0.805923" quat="0.347086 -0.152677 -0.268198 -0.885602" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.12469 0.0495987 0.001" pos="0.382954 -0.49973 0.758964" quat="0.854847 -0.316103 -0.302469 0.278978" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.120154 0.05 0.001" pos="-0.160089 -0.242554 0.519119" quat="0.213968 -0.245946 0.124832 0.937094" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0959854 0.0355838 0.001" pos="0.228993 -0.446758 0.737273" quat="0.508249 0.209054 -0.25097 0.796865" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0822313 0.0334735 0.001" pos="0.347799 -0.356564 0.713539" quat="0.865651 -0.00666419 0.198271 0.459666" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.077433 0.0300884 0.001" pos="-0.0968752 -0.333022 0.620661" quat="0.563421 -0.370105 -0.0750253 0.734813" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0961224 0.0311823 0.001" pos="-0.0286893 -0.714361 0.799925" quat="0.885034 -0.179728 -0.0804657 -0.421827" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.106803 0.047754 0.001" pos="0.314326 -0.708429 0.679504" quat="0.739407 -0.221765 0.340914 -0.536541" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0520769 0.0168105 0.001" pos="0.338134 -0.621154 0.71759" quat="0.627911 -0.335447 0.273683 -0.646761" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.119924 0.0482064 0.001" pos="0.351789 -0.527166 0.827872" quat="0.817106 -0.175329 -0.272591 -0.476752" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0437722 0.0156924 0.001" pos="-0.129025 -0.66689 0.730395" quat="0.411028 0.0670371 0.215757 -0.883182" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0526988 0.018412 0.001" pos="-0.174027 -0.579727 0.683433" quat="0.205928 0.0493567 0.0863729 -0.973497" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.113783 0.0404358 0.001" pos="-0.0944646 -0.255511 0.688852" quat="0.231633 0.51515 0.0818865 0.821134" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0509478 0.0207303 0.001" pos="-0.125642 -0.382675 0.622651" quat="0.267692 -0.335811 -0.201141 0.880406" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0563381 0.0246716 0.001" pos="-0.0855741 -0.324131 0.598724" quat="0.274653 -0.134125 -0.170812 0.936696" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0716545 0.0215689 0.001" pos="0.308288 -0.674965 0.688455" quat="0.560528 0.534575 -0.292982 -0.560535" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.091792 0.0412046 0.001" pos="-0.145925 -0.636183 0.726814" quat="0.53064 -0.145898 -0.25037 -0.796524" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.116215 0.0400975 0.001" pos="-0.175997 -0.610993 0.757022" quat="0.197739 -0.193908 -0.0494629 -0.95961" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0744897 0.0272242 0.001" pos="-0.0504122 -0.425242 0.685773" quat="0.528589 -0.35368 -0.045706 -0.770334" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113477 0.0367667 0.001" pos="0.00312947 -0.349005 0.730619" quat="0.92547 0.0991456 -0.232877 0.281859" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123284 0.0390203 0.001" pos="-0.18277 -0.507112 0.766692" quat="0.201013 0.161444 0.0184999 0.966016" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.070669 0.0215866 0.001" pos="-0.0701792 -0.254207 0.514295" quat="0.460571 -0.428804 0.244236 0.737801" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0930377 0.0293483 0.001" pos="-0.127246 -0.32438 0.613191" quat="0.568991 -0.0921902 0.324795 0.749839" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0957369 0.0323618 0.001" pos="0.288543 -0.401711 0.71246" quat="0.615088 -0.266604 -0.364243 0.646465" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.109001 0.0479394 0.001" pos="-0.17597 -0.340685 0.610286" quat="0.378121 -0.120007 0.346284 0.850124" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117271 0.0448804 0.001" pos="-0.19521 -0.554073 0.807395" quat="0.299756 0.209536 0.123489 0.922492" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0962184 0.0350497 0.001" pos="-0.0412606 -0.635935 0.840096" quat="0.766104 -0.0982042 -0.329766 -0.542858" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0948874 0.0414997 0.001" pos="0.293087 -0.404981 0.691795" quat="0.706995 0.0399879 0.0505275 0.704277" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0823003 0.0283914 0.001" pos="-0.201736 -0.577995 0.664476" quat="0.162129 0.0665097 0.182321 -0.967497" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.123568 0.0468432 0.001" pos="0.366829 -0.702116 0.673109" quat="0.735199 0.0603696 0.000344236 -0.675157" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0693779 0.0292195 0.001" pos="0.0568912 -0.374789 0.712154" quat="0.942438 0.203925 -0.208522 -0.163536" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.115298 0.0383354 0.001" pos="-0.223329 -0.573903 0.722301" quat="0.169604 -0.0679666 -0.0689942 0.980742" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0640391 0.0219401 0.001" pos="-0.0837426 -0.555037 0.764486" quat="0.670561 -0.521682 -0.365608 -0.380167" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.105124 0.0457884 0.001" pos="0.0239523 -0.213679 0.538618" quat="0.845527 -0.324754 0.0846413 0.415277" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0481986 0.0171855 0.001" pos="0.0248361 -0.264375 0.597777" quat="0.918607 -0.293956 0.0681952 0.255147" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.124333 0.040712 0.001" pos="0.310496 -0.306705 0.699502" quat="0.715631 -0.218763 -0.0225624 0.662952" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0806586 0.036229 0.001" pos="0.00209946 -0.402606 0.72103" quat="0.791483 0.298182 -0.501312 -0.182563" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0963094 0.0330176 0.001" pos="-0.0298182 -0.240148 0.611987" quat="0.598735 -0.370621 -0.229637 0.671881" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0700274 0.0229961 0.001" pos="-0.149032 -0.457586 0.71333" quat="0.088863 -0.0796564 -0.534635 -0.836614" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.053459 0.0229594 0.001" pos="-0.0860111 -0.268515 0.641418" quat="0.185245 0.242062 0.101501 0.946989" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.046327 0.020096 0.001" pos="-0.0815441 -0.42737 0.725324" quat="0.729719 -0.198339 -0.563233 -0.333077" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0625042 0.024486 0.001" pos="-0.160239 -0.515234 0.648831" quat="0.342784 -0.0627051 0.341176 0.873021" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0969044 0.0433726 0.001" pos="0.0236265 -0.598026 0.821006" quat="0.869418 0.357998 -0.32675 -0.095835" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0837858 0.0313578 0.001" pos="-0.0880915 -0.554883 0.81418" quat="0.539387 0.461838 -0.0606617 0.70149" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0480348 0.016462 0.001" pos="0.334369 -0.556118 0.63815" quat="0.913797 0.126901 0.312122 -0.226827" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.120651 0.05 0.001" pos="-0.0537377 -0.263527 0.758265" quat="-0.104199 0.623679 0.183359 0.752693" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.07403 0.0272996 0.001" pos="-0.194265 -0.578176 0.669353" quat="0.153611 0.103584 -0.120436 -0.975279" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0510655 0.0181226 0.001" pos="0.337674 -0.387515 0.713819" quat="0.695788 -0.0433998 -0.33589 0.633382" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0508256 0.0177709 0.001" pos="-0.114448 -0.358535 0.634528" quat="0.51501 -0.238014 0.117892 0.814994" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.112069 0.05 0.001" pos="-0.161244 -0.435344 0.651506" quat="0.559491 -0.0430166 0.194794 0.804472" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113679 0.0490448 0.001" pos="-0.0830648 -0.42271 0.761292" quat="0.644161 -0.0847064 -0.00643199 0.760158" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.108597 0.0351948 0.001" pos="0.193574 -0.557043 0.764317" quat="-0.125562 0.503206 0.251313 0.817227" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0803508 0.0256372 0.001" pos="0.0139817 -0.614006 0.745648" quat="0.873888 0.373249 -0.220378 -0.220087" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0710418 0.0265824 0.001" pos="0.276365 -0.546865 0.769332" quat="0.369124 -0.536283 -0.179154 -0.737599" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.109646 0.0412336 0.001" pos="-0.00292414 -0.650643 0.84252" quat="0.890844 -0.288683 -0.301581 -0.17919" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0474816 0.0165824 0.001" pos="0.316948 -0.453554 0.684415" quat="0.679939 0.418729 0.444983 0.405387" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0502113 0.0186577 0.001" pos="-0.0913297 -0.320171 0.63128" quat="0.260498 0.0496178 0.434532 0.860733" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.11334 0.05 0.001" pos="0.398827 -0.540717 0.721907" quat="0.918795 -0.0322567 -0.191449 -0.34369" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0814238 0.0268259 0.001" pos="-0.104689 -0.640216 0.759493" quat="0.531145 -0.0537644 -0.292955 -0.793204" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0981271 0.0384537 0.001" pos="0.358163 -0.670424 0.663506" quat="0.857662 -0.24784 0.336195 -0.299942" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0828509 0.0326558 0.001" pos="0.06105 -0.340272 0.671305" quat="0.83423 0.511199 -0.142175 0.150076" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0532117 0.022286 0.001" pos="0.346599 -0.612465 0.721481" quat="0.629624 -0.381916 -0.0725369 -0.672646" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0729905 0.023959 0.001" pos="-0.0367298 -0.255041 0.656701" quat="0.714928 0.129808 0.190644 0.660063" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0583528 0.0191343 0.001" pos="-0.179979 -0.527886 0.660393" quat="0.202016 -0.140539 0.369346 0.896115" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0764082 0.0330538 0.001" pos="0.0249566 -0.554571 0.778009" quat="0.983616 0.0667942 -0.163034 0.0381814" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0577486 0.0182909 0.001" pos="0.0297004 -0.337912 0.707315" quat="0.950812 0.165846 -0.261613 -0.00332217" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.124353 0.0444343 0.001" pos="0.382737 -0.384242 0.650367" quat="0.933151 -0.103996 0.145782 0.311709" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.050668 0.0170121 0.001" pos="0.00782928 -0.366771 0.695822" quat="0.907168 0.176733 -0.370141 -0.0938415" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0631372 0.0263822 0.001" pos="0.00474848 -0.575537 0.795066" quat="0.926325 -0.263079 -0.186872 -0.194396" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0528728 0.0199196 0.001" pos="0.358032 -0.54526 0.693589" quat="0.962713 0.0505554 0.043024 -0.262252" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0717083 0.023988 0.001" pos="-0.179705 -0.58166 0.649337" quat="0.155774 0.0774508 0.127324 -0.976486" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.122009 0.0424263 0.001" pos="-0.0631216 -0.214288 0.678599" quat="0.570846 -0.0473469 -0.0562452 0.817759" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.117883 0.05 0.001" pos="-0.162534 -0.664143 0.744212" quat="0.4573 -0.314638 0.12773 -0.821927" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0893278 0.0294755 0.001" pos="-0.135845 -0.605858 0.825102" quat="0.324442 -0.213832 -0.110657 -0.91475" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0607073 0.0197972 0.001" pos="-0.057871 -0.411878 0.679444" quat="0.49155 -0.322598 -0.0348249 -0.808144" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0411049 0.0158994 0.001" pos="0.018817 -0.340026 0.631524" quat="0.956405 0.0402694 -0.179113 0.227125" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0602882 0.0261134 0.001" pos="-0.00120448 -0.247553 0.563838" quat="0.829816 -0.0818099 0.337723 0.436642" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.10766 0.036578 0.001" pos="0.00378123 -0.220873 0.674994" quat="0.751356 -0.120887 -0.0518291 0.646656" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.091667 0.0376915 0.001" pos="-0.115586 -0.332366 0.720266" quat="0.119435 0.132078 -0.455128 0.872439" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0739734 -0.307667 0.3" quat="0.973028 0 0 -0.230687" material="board"/>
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
    <body name="avocado" pos="0.0360266 -0.347667 0.533725" quat="0.994165 -0.103457 0.0305506 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212204 0.0212204 0.0251126" pos="0 0 -0.00578853" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0161154 0.0161154 0.0232889" pos="0 0 0.00761232" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0289012 -0.00190173 0.00110037 0.05186" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00190173 0.00110037 0.05186 -0.00760693 0.00440146 0.0748188" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00760693 0.00440146 0.0748188 -0.0171156 0.00990329 0.0977776" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0198522 0.00612829 0.575995" xyaxes="-0.998192 -0.0601006 0 0.00894203 -0.148515 0.98887" fovy="69.4"/>
  </worldbody>
</mujoco>
