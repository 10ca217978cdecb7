<mujoco model="hard-v2-294">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.335071" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.335071 -0.0367894 -0.599958 0.499809" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0367894 -0.599958 0.499809 -0.0795903 -0.632051 0.608394" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0795903 -0.632051 0.608394 -0.132045 -0.678398 0.671231" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0795903 -0.632051 0.608394 -0.141863 -0.656516 0.675211" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0795903 -0.632051 0.608394 -0.112545 -0.619185 0.67231" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0367894 -0.599958 0.499809 -0.0527854 -0.706576 0.562069" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0527854 -0.706576 0.562069 -0.0707389 -0.753399 0.623395" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0527854 -0.706576 0.562069 -0.0669282 -0.749459 0.629084" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0527854 -0.706576 0.562069 -0.0889647 -0.758808 0.624012" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0367894 -0.599958 0.499809 -0.095813 -0.641081 0.626537" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.095813 -0.641081 0.626537 -0.161722 -0.707962 0.695541" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.095813 -0.641081 0.626537 -0.168508 -0.688147 0.676882" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.335071 0.09325 -0.526801 0.556877" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.09325 -0.526801 0.556877 0.137224 -0.634638 0.696687" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.137224 -0.634638 0.696687 0.144242 -0.678634 0.818185" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.137224 -0.634638 0.696687 0.190508 -0.727948 0.76363" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.09325 -0.526801 0.556877 0.110306 -0.529625 0.742656" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.110306 -0.529625 0.742656 0.168994 -0.565568 0.842524" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.110306 -0.529625 0.742656 0.158553 -0.487635 0.852442" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.110306 -0.529625 0.742656 0.17247 -0.529259 0.855819" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.335071 0.111932 -0.396563 0.569578" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.111932 -0.396563 0.569578 0.117102 -0.363986 0.763323" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.117102 -0.363986 0.763323 0.162866 -0.330909 0.864073" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.117102 -0.363986 0.763323 0.152549 -0.305903 0.833535" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.111932 -0.396563 0.569578 0.212496 -0.386155 0.712448" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.212496 -0.386155 0.712448 0.237538 -0.322723 0.804842" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.212496 -0.386155 0.712448 0.291639 -0.431595 0.793658" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.111932 -0.396563 0.569578 0.158816 -0.240178 0.670233" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.335071 -0.0451793 -0.384313 0.587318" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0451793 -0.384313 0.587318 -0.0102276 -0.332192 0.798004" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0102276 -0.332192 0.798004 -0.0314964 -0.322706 0.871484" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0102276 -0.332192 0.798004 0.0127943 -0.340428 0.892451" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0102276 -0.332192 0.798004 0.00700781 -0.300179 0.84291" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0451793 -0.384313 0.587318 0.00830944 -0.29042 0.776034" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.00830944 -0.29042 0.776034 0.0222633 -0.284969 0.818536" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.00830944 -0.29042 0.776034 0.00843735 -0.271115 0.792774" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.00830944 -0.29042 0.776034 0.00205782 -0.272052 0.794603" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.335071 -0.0678627 -0.516152 0.606132" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00848528" fromto="-0.0678627 -0.516152 0.606132 -0.140118 -0.575959 0.753343" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.140118 -0.575959 0.753343 -0.214032 -0.596906 0.833983" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.140118 -0.575959 0.753343 -0.13149 -0.616904 0.86496" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.140118 -0.575959 0.753343 -0.170387 -0.580983 0.877611" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.0678627 -0.516152 0.606132 -0.0643734 -0.482928 0.782884" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0643734 -0.482928 0.782884 -0.0665102 -0.400801 0.885776" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0643734 -0.482928 0.782884 -0.102229 -0.442287 0.883677" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0643734 -0.482928 0.782884 -0.0348023 -0.512827 0.918918" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.0297676 -0.361331 0.680219 -0.0292769 -0.379249 0.68457" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0966346 0.0386189 0.001" pos="0.120483 -0.369787 0.890571" quat="0.880257 0.455492 -0.053428 -0.121735" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0586891 0.0260476 0.001" pos="-0.0944651 -0.728626 0.691011" quat="0.34094 0.58859 -0.0744658 0.72923" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0775131 0.0272732 0.001" pos="0.232542 -0.69137 0.811099" quat="0.979289 -0.156235 -0.0513965 -0.11808" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0492722 0.0163784 0.001" pos="-0.206444 -0.715112 0.633262" quat="0.100938 0.430725 -0.302981 -0.844091" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0585378 0.0215447 0.001" pos="0.0184643 -0.212492 0.83039" quat="0.688597 -0.00184632 -0.118968 0.715316" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0944997 0.0408094 0.001" pos="-0.117122 -0.389826 0.883865" quat="0.318757 -0.0860694 0.0766818 -0.940801" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.052248 0.0209538 0.001" pos="-0.0482161 -0.456975 0.953889" quat="0.440204 0.454408 0.185472 0.751887" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0522999 0.0174572 0.001" pos="0.122085 -0.734655 0.791951" quat="0.557002 0.185291 -0.197318 -0.785164" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.111954 0.0436208 0.001" pos="0.124547 -0.354593 0.941253" quat="0.374437 -0.520326 -0.226104 -0.73344" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0530527 0.0182595 0.001" pos="0.0366 -0.279105 0.909883" quat="0.81433 -0.108505 -0.226974 0.523046" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.106077 0.0329052 0.001" pos="-0.109444 -0.412893 0.8927" quat="0.361704 -0.217434 0.276749 -0.863309" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0686953 0.023081 0.001" pos="0.168325 -0.290928 0.768344" quat="0.368744 -0.131737 -0.377043 0.839352" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0580941 0.0221217 0.001" pos="-0.119918 -0.717031 0.667596" quat="0.300515 0.217282 -0.225208 0.900977" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0772338 0.0235626 0.001" pos="0.0279744 -0.252831 0.899338" quat="0.780388 -0.00395239 -0.191372 0.595278" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0616089 0.0235237 0.001" pos="0.204675 -0.34597 0.866822" quat="0.928274 -0.0214811 -0.275086 -0.249348" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0939667 0.0380801 0.001" pos="0.330045 -0.323634 0.750115" quat="0.920776 0.362313 0.0962743 0.107852" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.078361 0.0301743 0.001" pos="-0.150965 -0.730016 0.596052" quat="0.0386885 -0.0427861 -0.0327074 -0.997799" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0611166 0.0189127 0.001" pos="0.20478 -0.255037 0.793041" quat="0.5232 -0.105258 -0.0219133 0.845401" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0443742 0.0179512 0.001" pos="0.165435 -0.517839 0.872366" quat="0.55766 0.455049 -0.031267 0.693519" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.076977 0.0318588 0.001" pos="0.286388 -0.523419 0.792977" quat="0.63374 0.264251 -0.274807 -0.673072" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0623931 0.0197324 0.001" pos="-0.149439 -0.691714 0.857965" quat="0.603089 0.143568 -0.11589 -0.776042" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0875198 0.0359887 0.001" pos="0.240421 -0.771575 0.69057" quat="0.876685 0.0978923 0.317867 -0.347565" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.122076 0.0416378 0.001" pos="-0.183057 -0.416345 0.956239" quat="0.0879958 -0.259113 -0.10584 -0.955989" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0951142 0.0285986 0.001" pos="-0.0143649 -0.315971 0.844164" quat="0.827586 0.226183 0.300288 0.416857" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.119252 0.0490336 0.001" pos="0.0578513 -0.207851 0.737217" quat="0.271659 0.267729 -0.198488 0.902843" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.112332 0.0495418 0.001" pos="0.2809 -0.566211 0.790157" quat="0.988686 0.0535326 0.135611 -0.0352583" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0547754 0.0195282 0.001" pos="-0.0666649 -0.272839 0.80598" quat="0.019955 -0.0811538 -0.191293 -0.977969" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0695969 0.0303853 0.001" pos="-0.0915858 -0.743954 0.647204" quat="0.675419 -0.447457 0.339453 -0.477874" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.110865 0.0458656 0.001" pos="0.193114 -0.379702 0.806712" quat="0.780456 -0.248427 -0.0470232 0.571805" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0527435 0.0199092 0.001" pos="0.206459 -0.281878 0.847196" quat="0.902874 -0.0810373 0.101171 0.409897" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0625546 0.0203342 0.001" pos="-0.177198 -0.726507 0.63047" quat="0.422029 0.175462 0.270381 -0.847348" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0649117 0.0261696 0.001" pos="0.0048121 -0.445166 0.902234" quat="0.885516 0.139606 -0.1039 0.430785" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.107694 0.0426081 0.001" pos="0.153518 -0.788931 0.773664" quat="0.735147 -0.0677205 0.137501 -0.660354" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0782905 0.0321285 0.001" pos="0.174149 -0.397443 0.836676" quat="0.763889 0.0588841 0.148665 0.625224" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0670451 0.0263874 0.001" pos="0.103567 -0.707096 0.765183" quat="0.271482 -0.349154 0.0716348 -0.894012" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.113675 0.0480885 0.001" pos="0.224778 -0.417054 0.877084" quat="0.685761 -0.13393 -0.515851 -0.495673" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0431359 0.015 0.001" pos="0.309484 -0.392826 0.742761" quat="0.9634 -0.16905 0.0993144 0.182808" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.116927 0.0381355 0.001" pos="-0.0889419 -0.63461 0.774986" quat="0.767749 0.0174031 -0.623753 0.145573" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10646 0.0370257 0.001" pos="0.296581 -0.74429 0.713472" quat="0.966228 0.1439 0.171807 -0.127198" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0809148 0.034304 0.001" pos="-0.230953 -0.660507 0.74196" quat="0.173695 0.330046 0.284811 0.883053" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0913144 0.0283447 0.001" pos="0.133434 -0.812453 0.746465" quat="0.49164 0.0881369 -0.0367017 -0.865549" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0560318 0.0186282 0.001" pos="-0.213384 -0.669 0.630785" quat="-0.107983 -0.236163 -0.597655 0.758535" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0968678 0.0413674 0.001" pos="-0.162135 -0.807629 0.560574" quat="0.259241 0.27463 -0.0835223 -0.922169" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0412456 0.0155125 0.001" pos="-0.0635452 -0.67169 0.663841" quat="0.874258 0.0206943 -0.402856 -0.270096" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.102879 0.0449525 0.001" pos="0.0970232 -0.239883 0.884523" quat="0.460457 0.190608 0.0380391 0.866142" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0639476 0.0262506 0.001" pos="-0.0787963 -0.552274 0.836721" quat="0.884426 0.28675 -0.136021 0.342145" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0647297 0.0197596 0.001" pos="0.156968 -0.598474 0.89223" quat="0.612784 -0.165153 -0.169414 -0.754002" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0673654 0.024729 0.001" pos="0.196215 -0.550861 0.889429" quat="0.742469 -0.421147 -0.00694934 -0.52089" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0850197 0.0324468 0.001" pos="-0.137181 -0.706683 0.827952" quat="0.62251 0.306793 -0.245948 -0.67666" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0788569 0.0259025 0.001" pos="-0.0592828 -0.548085 0.683746" quat="0.843348 -0.0377021 -0.256751 0.470554" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0697634 0.0286812 0.001" pos="0.224904 -0.676298 0.795806" quat="0.994145 -0.00601762 -0.085473 -0.0658317" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0631252 0.0234712 0.001" pos="-0.188742 -0.569263 0.876642" quat="0.368537 0.112596 -0.486599 0.784043" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0595875 0.0264234 0.001" pos="0.0965224 -0.44698 0.818606" quat="0.472611 0.126385 -0.0340728 0.871496" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.072495 0.0267804 0.001" pos="-0.225909 -0.703419 0.642668" quat="-0.0118868 0.231838 -0.282853 -0.930647" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0478023 0.0202285 0.001" pos="-0.0471071 -0.367241 0.835616" quat="0.716784 -0.369015 -0.0503783 0.5895" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0824361 0.0358537 0.001" pos="-0.139175 -0.796045 0.669351" quat="0.719739 0.262437 -0.0873536 -0.636767" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.072318 0.0265489 0.001" pos="-0.0596086 -0.367971 0.891004" quat="0.804421 -0.294552 -0.25097 0.450733" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.099859 0.0409916 0.001" pos="-0.215867 -0.612268 0.713577" quat="0.361516 -0.0664369 -0.634809 0.67964" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.084154 0.0252474 0.001" pos="-0.0747011 -0.257315 0.866799" quat="0.31183 0.113691 -0.239062 0.912516" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0578153 0.019982 0.001" pos="0.0993289 -0.275265 0.872664" quat="0.208839 0.301565 0.0544902 0.928696" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112898 0.043777 0.001" pos="-0.16366 -0.68244 0.680314" quat="0.378247 0.1628 -0.404292 0.816684" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0503742 0.0162737 0.001" pos="0.226441 -0.274583 0.764719" quat="0.62708 -0.252561 -0.0530918 0.734959" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.118059 0.0412461 0.001" pos="0.108221 -0.592008 0.901472" quat="0.624227 -0.0325202 -0.557789 -0.546035" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0844196 0.0283218 0.001" pos="-0.0797119 -0.542673 0.877308" quat="0.868937 0.375635 -0.160265 0.279576" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0774952 0.0316876 0.001" pos="-0.170523 -0.59416 0.910521" quat="0.828965 0.0603955 -0.554355 0.0431314" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112358 0.0368941 0.001" pos="0.00146719 -0.401147 0.938951" quat="0.944626 -0.0341735 -0.274501 0.176531" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0460261 0.0164194 0.001" pos="-0.123529 -0.723336 0.732347" quat="0.839122 -0.152256 -0.406777 -0.327452" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0433865 0.0191122 0.001" pos="-0.111876 -0.369524 0.871893" quat="0.310888 -0.117816 -0.122198 0.935166" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0453782 0.0163133 0.001" pos="-0.116839 -0.784408 0.602223" quat="0.322768 0.0825505 0.232816 -0.913675" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0469867 0.0199831 0.001" pos="0.20795 -0.223226 0.641392" quat="0.88448 0.365384 0.264759 0.118709" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.112073 0.0481999 0.001" pos="0.175054 -0.25762 0.789098" quat="0.68253 -0.331668 -0.568219 -0.318241" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0530628 0.0187054 0.001" pos="-0.136107 -0.594779 0.689682" quat="0.595352 0.128498 -0.331856 0.720358" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119507 0.0390192 0.001" pos="-0.214739 -0.497729 0.848653" quat="0.11985 -0.0835308 0.380324 -0.913243" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.122293 0.0426272 0.001" pos="0.113965 -0.788092 0.859947" quat="0.400244 -0.249417 -0.385961 -0.792862" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.114558 0.0378022 0.001" pos="0.220045 -0.418788 0.875034" quat="0.356814 -0.58829 0.0139845 -0.725536" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0449919 0.0171182 0.001" pos="-0.170911 -0.715414 0.633017" quat="0.428406 0.16482 0.389291 -0.798596" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0825748 0.0276872 0.001" pos="0.256411 -0.442909 0.882871" quat="0.311896 -0.479437 -0.351928 -0.74095" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0979315 0.0298645 0.001" pos="-0.219958 -0.684082 0.763358" quat="0.462358 0.270027 -0.238341 -0.810249" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0769001 0.0241874 0.001" pos="-0.0837988 -0.317998 0.849855" quat="0.637073 -0.00873371 0.297018 0.711226" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105729 0.0447685 0.001" pos="0.263145 -0.451004 0.84066" quat="0.895032 0.272849 0.165181 0.311748" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0960134 0.0398513 0.001" pos="0.0750604 -0.628251 0.816339" quat="0.508007 0.0302936 -0.422426 -0.750045" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0831077 0.0317647 0.001" pos="-0.239477 -0.728219 0.641977" quat="-0.0241499 0.294879 -0.473756 -0.829468" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0864978 0.0359261 0.001" pos="0.21709 -0.622148 0.776746" quat="0.881199 -0.235197 0.267446 -0.310876" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.119324 0.0429396 0.001" pos="0.218906 -0.232376 0.708177" quat="0.694543 -0.0489617 0.181496 0.694458" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.112172 0.041766 0.001" pos="0.278576 -0.21956 0.64792" quat="0.88309 0.449333 0.11161 0.0761315" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.12106 0.0375516 0.001" pos="0.234076 -0.406704 0.904875" quat="0.610179 -0.35879 -0.313526 -0.632971" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0750037 0.0266181 0.001" pos="0.227138 -0.281915 0.79482" quat="0.858788 -0.448132 0.0709916 0.237953" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.104828 0.0362785 0.001" pos="0.0626926 -0.265379 0.896555" quat="0.315913 0.194119 -0.39328 0.841337" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122622 0.0391115 0.001" pos="0.254912 -0.354934 0.88388" quat="0.63035 0.305036 -0.455633 0.549555" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.115334 0.0442385 0.001" pos="0.22756 -0.535064 0.774304" quat="0.636522 -0.0335925 -0.088171 -0.765466" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0778567 0.0348365 0.001" pos="-0.209132 -0.592567 0.677986" quat="0.332403 -0.165186 -0.448889 0.812847" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0673291 0.022801 0.001" pos="-0.161946 -0.784388 0.66493" quat="0.681853 -0.183624 0.425138 -0.566229" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0457936 0.0203958 0.001" pos="0.178174 -0.729227 0.693651" quat="0.768397 -0.124009 0.476195 -0.409178" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.121694 0.05 0.001" pos="-0.170618 -0.747467 0.854905" quat="0.593366 0.069447 -0.0323655 -0.801278" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.110858 0.0378009 0.001" pos="0.233876 -0.220006 0.73976" quat="0.596146 0.393797 0.55785 0.4223" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.120054 0.0412713 0.001" pos="0.272637 -0.610518 0.776217" quat="0.930344 -0.25153 0.221568 -0.148661" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0616244 0.0227936 0.001" pos="-0.235757 -0.692533 0.683209" quat="0.119125 -0.0520208 0.257363 0.957532" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0757089 0.0312441 0.001" pos="0.150973 -0.722861 0.654241" quat="0.663803 0.297141 0.14042 -0.671829" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0514063 0.0173473 0.001" pos="-0.153805 -0.762822 0.664367" quat="0.710976 -0.036386 0.285234 -0.64174" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0667125 0.0200576 0.001" pos="0.0185749 -0.455525 0.942247" quat="0.908769 0.0274646 -0.145291 0.390224" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0940212 0.0399881 0.001" pos="0.302424 -0.345017 0.842135" quat="0.743179 0.329081 -0.212406 0.542471" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0602916 0.0219251 0.001" pos="0.154478 -0.618505 0.861822" quat="0.753188 0.0324614 -0.36984 0.543022" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.081686 0.0305968 0.001" pos="-0.0416565 -0.27524 0.938644" quat="0.459723 -0.0840788 -0.632574 0.617605" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.134846 -0.308942 0.3" quat="0.976212 0 0 -0.216818" material="board"/>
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
    <body name="avocado" pos="-0.0248457 -0.348942 0.590219" quat="0.989423 0.124551 0.0743532 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207503 0.0207503 0.0248323" pos="0 0 -9.07526e-05" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0206533 0.0206533 0.0248037" pos="0 0 0.000119346" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022923 -0.00209174 -0.000688256 0.0476813" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00209174 -0.000688256 0.0476813 -0.00836698 -0.00275303 0.0724397" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00836698 -0.00275303 0.0724397 -0.0188257 -0.00619431 0.097198" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0228742 0.0349095 0.551942" xyaxes="-0.99949 0.0319262 0 0.00218785 0.0684934 0.997649" fovy="69.4"/>
  </worldbody>
</mujoco>
