<mujoco model="hard-v2-001">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.274416" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.274416 -0.0193775 -0.553982 0.417089" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0193775 -0.553982 0.417089 -0.0371932 -0.663822 0.464672" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0371932 -0.663822 0.464672 -0.0904282 -0.713218 0.506593" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0371932 -0.663822 0.464672 -0.0692322 -0.746105 0.465601" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0371932 -0.663822 0.464672 -0.0105221 -0.735972 0.517915" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0193775 -0.553982 0.417089 -0.0632792 -0.637451 0.480725" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0632792 -0.637451 0.480725 -0.106902 -0.668934 0.550566" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0632792 -0.637451 0.480725 -0.128571 -0.68607 0.489224" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.274416 0.0722581 -0.563905 0.487966" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0722581 -0.563905 0.487966 0.059829 -0.561888 0.662801" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.059829 -0.561888 0.662801 0.0450407 -0.517939 0.769375" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.059829 -0.561888 0.662801 0.120076 -0.556136 0.766937" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.059829 -0.561888 0.662801 0.0414123 -0.523672 0.781718" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0722581 -0.563905 0.487966 0.12912 -0.659259 0.626285" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.12912 -0.659259 0.626285 0.121542 -0.713013 0.755788" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.12912 -0.659259 0.626285 0.185646 -0.750658 0.69417" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.12912 -0.659259 0.626285 0.236497 -0.694145 0.706085" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0722581 -0.563905 0.487966 0.190061 -0.630701 0.573195" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.190061 -0.630701 0.573195 0.24465 -0.71944 0.631648" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.190061 -0.630701 0.573195 0.254731 -0.622683 0.669247" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.274416 0.045424 -0.413712 0.451595" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.045424 -0.413712 0.451595 0.00698256 -0.354345 0.571227" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.00698256 -0.354345 0.571227 0.0291556 -0.307116 0.657882" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.00698256 -0.354345 0.571227 0.0352974 -0.287317 0.643018" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.045424 -0.413712 0.451595 0.00539729 -0.34369 0.572167" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.00539729 -0.34369 0.572167 -0.00154075 -0.326883 0.660296" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.00539729 -0.34369 0.572167 -0.0247025 -0.270502 0.609446" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.045424 -0.413712 0.451595 0.0109396 -0.296776 0.535192" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.0109396 -0.296776 0.535192 -0.0104377 -0.253025 0.547348" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0109396 -0.296776 0.535192 0.0246176 -0.253095 0.55164" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0109396 -0.296776 0.535192 -0.0127555 -0.25298 0.544565" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.274416 -0.035843 -0.477879 0.4993" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.035843 -0.477879 0.4993 -0.03161 -0.380026 0.625738" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.03161 -0.380026 0.625738 -0.0569908 -0.342859 0.731156" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.03161 -0.380026 0.625738 -0.0123036 -0.29089 0.69207" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.035843 -0.477879 0.4993 -0.00464658 -0.431849 0.664317" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.00464658 -0.431849 0.664317 0.0557998 -0.374769 0.757985" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.00464658 -0.431849 0.664317 0.0597575 -0.429338 0.768095" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.035843 -0.477879 0.4993 -0.081707 -0.364204 0.611958" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.081707 -0.364204 0.611958 -0.0802982 -0.309418 0.730282" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.081707 -0.364204 0.611958 -0.0724108 -0.308446 0.704865" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.0358195 -0.393637 0.727024 0.0392487 -0.38543 0.71981" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118364 0.0374152 0.001" pos="-0.000234463 -0.635594 0.831006" quat="0.548954 -0.17867 -0.20381 -0.790689" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0596226 0.0251532 0.001" pos="-0.135249 -0.317039 0.744185" quat="-0.0423136 -0.277796 0.343744 -0.896035" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.12411 0.05 0.001" pos="-0.0134103 -0.365427 0.867661" quat="0.349471 0.338948 -0.199157 0.850483" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0972546 0.0340957 0.001" pos="0.143853 -0.487895 0.775693" quat="0.963923 -0.0378927 -0.152779 0.214651" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.101983 0.0390858 0.001" pos="0.0222648 -0.165923 0.476433" quat="0.721878 -0.34448 0.141543 0.583259" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.118651 0.0394529 0.001" pos="-0.140368 -0.558274 0.602547" quat="0.424046 0.378604 0.077679 0.81903" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.101904 0.0319162 0.001" pos="0.208479 -0.798588 0.563465" quat="0.609849 0.179677 0.151788 -0.75681" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.108854 0.0383289 0.001" pos="-0.0146134 -0.422009 0.727695" quat="0.49682 -0.00816619 0.146519 0.855357" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0572882 0.0249103 0.001" pos="-0.0438431 -0.360776 0.758253" quat="0.867014 -0.042261 -0.335869 -0.365641" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0433663 0.0189906 0.001" pos="-0.122461 -0.743157 0.478715" quat="0.684772 -0.288832 0.367338 -0.55922" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0446051 0.015 0.001" pos="0.0236983 -0.217731 0.560306" quat="0.647508 0.571424 0.176286 0.472368" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0417461 0.015 0.001" pos="-0.123927 -0.676525 0.484607" quat="0.177758 0.274779 -0.302171 -0.895316" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0622378 0.0215307 0.001" pos="-0.141144 -0.315586 0.733664" quat="0.0262493 -0.243817 -0.0397081 -0.968652" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0931833 0.0370937 0.001" pos="-0.0505898 -0.826371 0.5338" quat="0.444136 -0.621086 0.163647 -0.624672" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118099 0.0414658 0.001" pos="-0.199652 -0.772463 0.468951" quat="0.0910162 0.0421938 -0.528938 -0.84271" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0685296 0.0224764 0.001" pos="0.257605 -0.687122 0.695534" quat="0.811977 -0.00911198 -0.579656 0.0678926" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0603112 0.0232039 0.001" pos="0.0305781 -0.360693 0.70744" quat="0.648958 -0.315917 -0.26504 -0.639378" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.118538 0.0426836 0.001" pos="-0.144941 -0.26082 0.567243" quat="0.138338 -0.0831563 0.382946 0.90956" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0863212 0.0279845 0.001" pos="0.217016 -0.769483 0.641074" quat="0.806664 0.100698 0.0891074 -0.575511" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0575927 0.0198457 0.001" pos="0.022263 -0.302511 0.754837" quat="0.829958 -0.221937 -0.462074 -0.220003" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0521621 0.0165792 0.001" pos="-0.144478 -0.296335 0.745131" quat="0.0287532 0.146199 0.498227 0.854148" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0635353 0.023418 0.001" pos="0.0641005 -0.243104 0.490463" quat="0.889187 -0.106734 0.334242 0.293661" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0542228 0.0232726 0.001" pos="0.171712 -0.601767 0.760357" quat="0.842119 -0.404729 0.198655 -0.295916" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0529183 0.0197368 0.001" pos="-0.0161198 -0.299585 0.683128" quat="0.827894 0.152994 0.0641948 0.535783" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0591746 0.0225015 0.001" pos="-0.0455975 -0.239662 0.4882" quat="0.368533 -0.290499 0.39219 0.79119" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0733719 0.0231837 0.001" pos="0.0852319 -0.218553 0.498372" quat="0.803619 -0.447042 0.175445 0.351524" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0797886 0.0283984 0.001" pos="0.180584 -0.696298 0.767758" quat="0.4786 -0.440164 -0.465952 -0.600072" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0845879 0.0325289 0.001" pos="0.0659558 -0.500828 0.827218" quat="0.400949 0.282577 -0.21235 0.845161" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0882318 0.0266419 0.001" pos="-0.0584236 -0.808552 0.499093" quat="0.783857 0.139547 -0.0815931 -0.599531" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0586526 0.0228242 0.001" pos="0.0980728 -0.614996 0.801277" quat="0.479401 -0.382686 0.0504088 -0.788153" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102591 0.039869 0.001" pos="0.0487929 -0.205648 0.674407" quat="0.565888 0.701624 0.0457503 0.430583" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0658065 0.0226257 0.001" pos="0.174015 -0.724333 0.652683" quat="0.451205 -0.132035 -0.439668 -0.765293" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0881878 0.0389321 0.001" pos="0.0466457 -0.212673 0.578271" quat="0.670542 -0.366631 0.00539112 0.644924" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0916328 0.034971 0.001" pos="-0.171617 -0.28514 0.698067" quat="0.216917 0.0320506 -0.328085 0.918847" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0964825 0.0326833 0.001" pos="0.327945 -0.542017 0.647127" quat="0.911553 -0.023683 0.0933658 0.399741" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0514761 0.0202049 0.001" pos="-0.115261 -0.606742 0.559546" quat="0.539314 0.143324 -0.292054 0.776726" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0547078 0.0200361 0.001" pos="0.134672 -0.776896 0.653912" quat="0.49226 0.224406 -0.174639 -0.822693" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0808668 0.0338258 0.001" pos="0.286129 -0.762439 0.660665" quat="0.776631 -0.394593 0.427652 -0.241359" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10839 0.0452061 0.001" pos="0.307255 -0.748372 0.675896" quat="0.940626 0.331709 0.069713 -0.0182198" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0614293 0.0189157 0.001" pos="0.282268 -0.678682 0.66979" quat="0.880606 -0.251888 -0.401006 0.0167467" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0734802 0.023316 0.001" pos="0.0768709 -0.788593 0.744794" quat="0.495682 -0.0431515 0.198846 -0.844333" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.105044 0.0375452 0.001" pos="-0.0822644 -0.217327 0.638672" quat="0.466363 -0.0890607 0.188799 0.85961" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0819396 0.0355645 0.001" pos="-0.0314413 -0.209993 0.46181" quat="0.53619 -0.321488 0.376844 0.683472" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0530332 0.0186967 0.001" pos="-0.11822 -0.676841 0.548584" quat="0.35616 0.311235 -0.302667 0.827451" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0767345 0.0267559 0.001" pos="0.236039 -0.719036 0.718097" quat="0.434171 -0.538177 -0.408838 -0.595578" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0859284 0.0320204 0.001" pos="0.250455 -0.527291 0.652064" quat="0.740769 0.198243 0.0667566 0.638361" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0952346 0.0316389 0.001" pos="-0.140862 -0.408244 0.713426" quat="0.247464 -0.0970661 -0.120922 -0.956409" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0974563 0.0303443 0.001" pos="-0.11148 -0.263819 0.669489" quat="0.282481 0.12992 0.310819 0.898174" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.102674 0.0311626 0.001" pos="0.0861128 -0.596623 0.846303" quat="0.666066 -0.480092 -0.0884058 -0.563961" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0893601 0.0332344 0.001" pos="0.117929 -0.254835 0.581045" quat="0.950701 -0.253284 -0.178378 0.0139905" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0570163 0.0232771 0.001" pos="0.272785 -0.665213 0.592746" quat="0.949697 -0.117269 0.136834 -0.256126" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101012 0.0440607 0.001" pos="0.175651 -0.755167 0.703647" quat="0.415279 -0.284928 -0.331363 -0.797846" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0671817 0.0297136 0.001" pos="0.0297539 -0.393 0.697752" quat="0.816764 -0.152628 -0.180669 -0.526269" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0537108 0.0201021 0.001" pos="0.2395 -0.642951 0.64551" quat="0.94103 -0.140357 0.123582 0.281938" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0718309 0.0252793 0.001" pos="0.170737 -0.769546 0.711779" quat="0.875903 0.0523897 0.000577419 -0.479635" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0889363 0.0357719 0.001" pos="0.114428 -0.278215 0.612871" quat="0.970755 -0.0518088 0.0708812 0.223443" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0572031 0.0245146 0.001" pos="-0.0300668 -0.230112 0.521894" quat="0.387631 -0.191313 -0.11344 0.89458" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106721 0.0477309 0.001" pos="-0.103943 -0.801694 0.557444" quat="0.308263 -0.154155 -0.0752749 -0.935705" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0425912 0.015079 0.001" pos="0.0352887 -0.264169 0.673693" quat="0.929843 -0.220416 0.106462 0.274727" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0633321 0.0224664 0.001" pos="0.26217 -0.753446 0.67767" quat="0.907875 0.405242 0.0894353 -0.059528" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0983803 0.0358088 0.001" pos="0.153148 -0.705671 0.765831" quat="0.256219 -0.588681 -0.0906114 -0.761312" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.106831 0.0404055 0.001" pos="0.104175 -0.214014 0.579055" quat="0.785135 -0.423269 0.050422 0.449294" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0510626 0.0209896 0.001" pos="0.17075 -0.753936 0.756363" quat="0.0997159 -0.62578 -0.0464863 -0.772202" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.109894 0.0412045 0.001" pos="-0.120223 -0.787724 0.547259" quat="0.640625 -0.281452 -0.0587678 -0.711991" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.122745 0.05 0.001" pos="0.294275 -0.694005 0.731301" quat="0.971051 -0.0193597 -0.20192 0.126148" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0889995 0.0300353 0.001" pos="-0.180428 -0.688528 0.48436" quat="0.222359 0.106921 0.387852 -0.888085" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0852273 0.0348706 0.001" pos="0.33576 -0.697972 0.667477" quat="0.901698 0.376106 -0.126647 0.171598" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0599444 0.0223765 0.001" pos="0.0255794 -0.313419 0.737121" quat="0.538852 0.296412 0.401909 0.678415" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.101856 0.0359574 0.001" pos="-0.121619 -0.304857 0.577526" quat="0.0584194 -0.0218775 0.249806 0.966284" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.11717 0.0477706 0.001" pos="0.0809873 -0.197801 0.563585" quat="0.715049 -0.427823 0.0133729 0.552714" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0668948 0.0269829 0.001" pos="0.316212 -0.587087 0.633502" quat="0.927765 -0.247237 0.0902893 0.264525" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0708077 0.0257395 0.001" pos="0.329081 -0.589119 0.642631" quat="0.966041 0.00192119 0.160945 0.202133" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0998187 0.0407215 0.001" pos="-0.152606 -0.576691 0.589651" quat="0.440464 0.261584 -0.0165586 0.858656" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.112313 0.046228 0.001" pos="-0.0754941 -0.228052 0.689217" quat="0.554445 -0.30941 -0.28488 0.718123" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0795218 0.0323848 0.001" pos="-0.173991 -0.606673 0.574167" quat="0.369977 0.0907249 -0.112385 0.917745" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10992 0.046959 0.001" pos="0.181216 -0.461731 0.723115" quat="0.895996 -0.110173 0.00739518 0.430115" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0776095 0.0306396 0.001" pos="0.00173631 -0.458708 0.711681" quat="0.478695 -0.0684564 0.0384196 0.874465" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.107299 0.0407988 0.001" pos="0.14017 -0.223983 0.524123" quat="0.940133 -0.297602 0.0723384 0.149497" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0726198 0.0273885 0.001" pos="-0.0351793 -0.271364 0.684814" quat="0.184136 0.291132 -0.107712 0.932595" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0989405 0.036237 0.001" pos="0.200736 -0.737819 0.806375" quat="0.703141 0.267979 -0.584785 0.302997" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.115865 0.043834 0.001" pos="-0.204544 -0.698596 0.449966" quat="0.0763437 -0.193294 0.189853 0.959565" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0933249 0.0350333 0.001" pos="-0.0527428 -0.80457 0.480519" quat="0.680058 0.380303 -0.227125 -0.584213" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0650674 0.0291307 0.001" pos="0.061926 -0.263557 0.679673" quat="0.928006 -0.319921 0.0178891 0.190093" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0514283 0.0193784 0.001" pos="0.0498922 -0.288397 0.715268" quat="0.971612 0.155282 -0.172232 0.0468399" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.1222 0.0477287 0.001" pos="0.152067 -0.832787 0.59878" quat="0.475417 0.482983 -0.195288 -0.708921" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0536407 0.024119 0.001" pos="-0.0630926 -0.300831 0.656641" quat="0.19997 0.0765239 0.135337 0.967388" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0526258 0.0195782 0.001" pos="-0.0884249 -0.283974 0.720305" quat="0.491807 -0.160352 -0.113443 0.848259" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0716028 0.0292807 0.001" pos="-0.0986358 -0.398642 0.7065" quat="0.422351 -0.456274 -0.0791787 -0.779207" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.114966 0.0419873 0.001" pos="0.180093 -0.765593 0.554664" quat="0.811077 0.0415554 0.370722 -0.450547" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0900191 0.0377851 0.001" pos="0.264651 -0.712588 0.646249" quat="0.995925 0.0101098 0.0893472 -0.00696167" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0842003 0.0266664 0.001" pos="-0.130807 -0.228152 0.711229" quat="0.493967 0.0429842 0.194478 0.846361" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0842805 0.0369095 0.001" pos="-0.135862 -0.766698 0.394939" quat="0.0558551 0.401644 -0.132439 -0.904446" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0912394 0.0362803 0.001" pos="-0.0386765 -0.229033 0.518959" quat="0.613227 -0.0630092 0.524638 0.587143" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0909729 0.0274926 0.001" pos="-0.0358425 -0.759591 0.570867" quat="0.824318 0.00757232 -0.445596 -0.349122" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0662951 0.0283604 0.001" pos="-0.0725111 -0.781617 0.544045" quat="0.185454 -0.290426 0.435644 -0.831549" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.122524 0.0402637 0.001" pos="-0.145912 -0.298901 0.631798" quat="-0.0539123 -0.122445 0.416695 -0.899147" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0991092 0.034987 0.001" pos="0.0262918 -0.339516 0.830006" quat="0.593979 0.023458 -0.429879 0.679591" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0564684 0.0238766 0.001" pos="-0.152758 -0.664472 0.432323" quat="-0.0447272 -0.41496 -0.179172 0.890901" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.10723 0.0324463 0.001" pos="0.05291 -0.25504 0.733554" quat="0.6986 -0.0116944 0.131284 0.703268" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0749577 0.0332254 0.001" pos="-0.00193898 -0.270193 0.724847" quat="0.729107 0.63607 0.146386 0.205886" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.113255 0.04347 0.001" pos="-0.0473598 -0.61888 0.719213" quat="0.265867 -0.145513 -0.0706692 -0.95034" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.121818 0.0373885 0.001" pos="0.101976 -0.724156 0.454929" quat="0.956956 0.238301 0.0756923 -0.147374" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0918843 0.035688 0.001" pos="0.1203 -0.560205 0.832414" quat="0.813002 -0.437134 -0.179939 -0.339946" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0472853 0.0211278 0.001" pos="-0.0911438 -0.769869 0.480716" quat="0.649308 0.269545 0.0248887 -0.710721" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0517523 0.0218853 0.001" pos="0.229675 -0.756773 0.709456" quat="0.721338 -0.0473267 -0.065776 -0.687826" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0426132 0.0183076 0.001" pos="-0.027539 -0.297972 0.616045" quat="0.208212 0.253085 0.337148 0.882568" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.122357 0.0391101 0.001" pos="0.339854 -0.671 0.703844" quat="0.935666 -0.0779039 -0.329254 0.100262" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0971666 0.0408984 0.001" pos="0.0148126 -0.216148 0.667486" quat="0.702492 -0.281785 -0.282093 0.589513" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0758057 0.0292491 0.001" pos="0.286089 -0.710564 0.636782" quat="0.751493 0.558372 0.182248 -0.300441" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0862606 0.0276204 0.001" pos="-0.033285 -0.376802 0.785135" quat="0.694585 -0.500187 -0.0822012 -0.510498" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.10114 0.0403966 0.001" pos="0.0514684 -0.591021 0.853911" quat="0.162623 -0.422126 0.0122414 -0.891748" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0635738 0.0224647 0.001" pos="-0.00528403 -0.323593 0.715071" quat="0.913691 -0.381202 -0.136116 -0.0364054" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0479415 0.0191453 0.001" pos="0.23999 -0.732348 0.716695" quat="0.836811 -0.493253 -0.237333 0.011023" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.106451 0.0384551 0.001" pos="-0.0509384 -0.823236 0.494711" quat="0.792949 -0.0520958 0.070427 -0.602957" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0641611 0.0270364 0.001" pos="0.0514473 -0.452709 0.753069" quat="0.679007 -0.280155 -0.22448 0.640368" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.104936 0.0373932 0.001" pos="0.0795389 -0.313951 0.794157" quat="0.763191 0.00241305 -0.14037 0.630738" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0943242 0.0385439 0.001" pos="0.294195 -0.691045 0.618926" quat="0.949493 -0.00823106 0.31229 -0.0294869" material="leaf"/>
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
    <body name="avocado" pos="0.024834 -0.38476 0.600982" quat="0.99971 -0.0120056 -0.0208803 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212992 0.0212992 0.0315322" pos="0 0 -0.00010512" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0212083 0.0212083 0.0314991" pos="0 0 0.00013824" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296373 0.00215141 -0.000390567 0.0591155" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00215141 -0.000390567 0.0591155 0.00860565 -0.00156227 0.0885937" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00860565 -0.00156227 0.0885937 0.0193627 -0.0035151 0.118072" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0352981 -0.0647652 0.567112" xyaxes="-0.997555 0.0698864 0 0.00686183 0.0979453 0.995168" fovy="69.4"/>
  </worldbody>
</mujoco>
