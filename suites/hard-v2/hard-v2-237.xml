<mujoco model="hard-v2-237">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304418" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304418 0.122789 -0.454713 0.534637" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.122789 -0.454713 0.534637 0.268351 -0.349167 0.633854" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.268351 -0.349167 0.633854 0.34471 -0.281238 0.654717" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.268351 -0.349167 0.633854 0.346717 -0.280341 0.647187" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.122789 -0.454713 0.534637 0.191754 -0.482677 0.692236" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.191754 -0.482677 0.692236 0.205732 -0.467466 0.805661" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.191754 -0.482677 0.692236 0.246712 -0.524266 0.778303" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.191754 -0.482677 0.692236 0.223075 -0.453922 0.821766" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.122789 -0.454713 0.534637 0.248977 -0.325917 0.634875" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.248977 -0.325917 0.634875 0.291586 -0.2608 0.652777" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.248977 -0.325917 0.634875 0.301047 -0.288058 0.728523" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.248977 -0.325917 0.634875 0.273913 -0.266093 0.694067" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.304418 -0.0155394 -0.39 0.59208" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0155394 -0.39 0.59208 -0.122448 -0.313143 0.730063" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.122448 -0.313143 0.730063 -0.170269 -0.270192 0.762041" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.122448 -0.313143 0.730063 -0.197495 -0.319167 0.831316" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.122448 -0.313143 0.730063 -0.126833 -0.275621 0.789644" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0155394 -0.39 0.59208 0.074917 -0.279519 0.763267" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.074917 -0.279519 0.763267 0.0865175 -0.261727 0.777764" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.074917 -0.279519 0.763267 0.0844535 -0.261435 0.777544" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.304418 -0.126506 -0.52363 0.523956" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.126506 -0.52363 0.523956 -0.261403 -0.457114 0.612402" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.261403 -0.457114 0.612402 -0.314658 -0.402882 0.702986" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.261403 -0.457114 0.612402 -0.376028 -0.44382 0.639997" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.126506 -0.52363 0.523956 -0.21899 -0.57915 0.680137" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.21899 -0.57915 0.680137 -0.341545 -0.593988 0.741148" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.21899 -0.57915 0.680137 -0.286933 -0.564027 0.775666" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.21899 -0.57915 0.680137 -0.269674 -0.567712 0.790642" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.304418 -0.0562686 -0.640103 0.542134" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0562686 -0.640103 0.542134 -0.0428574 -0.676622 0.713817" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0428574 -0.676622 0.713817 -0.0368522 -0.748897 0.827826" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0428574 -0.676622 0.713817 -0.0813643 -0.681473 0.829872" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0428574 -0.676622 0.713817 -0.0539705 -0.671834 0.821822" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="-0.0562686 -0.640103 0.542134 -0.0567803 -0.802769 0.673637" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.0567803 -0.802769 0.673637 -0.0991359 -0.85262 0.808592" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.0567803 -0.802769 0.673637 -0.11717 -0.867671 0.776021" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.304418 0.0597185 -0.552665 0.479923" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0597185 -0.552665 0.479923 0.0656537 -0.54345 0.609566" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0656537 -0.54345 0.609566 0.118151 -0.540023 0.681264" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0656537 -0.54345 0.609566 0.109883 -0.541144 0.677134" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.0069282" fromto="0.0597185 -0.552665 0.479923 0.0623955 -0.598402 0.587259" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="0.0623955 -0.598402 0.587259 0.0515377 -0.649141 0.662858" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.0623955 -0.598402 0.587259 0.0557378 -0.592903 0.679617" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0623955 -0.598402 0.587259 0.0767673 -0.600545 0.670504" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0597185 -0.552665 0.479923 0.139711 -0.633618 0.536604" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.139711 -0.633618 0.536604 0.210813 -0.658158 0.552542" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="0.139711 -0.633618 0.536604 0.178085 -0.705542 0.591378" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.139711 -0.633618 0.536604 0.20705 -0.648797 0.592444" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.074917 -0.279519 0.763267 0.00742815 -0.309342 0.710904" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0907066 0.0273004 0.001" pos="-0.100292 -0.205816 0.76846" quat="0.712993 0.401369 0.122166 0.561801" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0520472 0.0206292 0.001" pos="0.24694 -0.414713 0.809452" quat="0.8611 -0.256541 -0.155167 0.410629" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.117594 0.05 0.001" pos="-0.206932 -0.946913 0.719059" quat="0.169438 0.364427 -0.448883 -0.798115" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0708395 0.0307148 0.001" pos="-0.180739 -0.84378 0.794311" quat="0.0239825 0.000989942 0.305929 0.951752" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.110548 0.042843 0.001" pos="-0.342608 -0.298165 0.646497" quat="0.597756 -0.048041 0.232092 0.765842" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0404592 0.015 0.001" pos="0.320316 -0.309122 0.590719" quat="0.836489 -0.106766 0.4887 0.223739" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.119844 0.0419525 0.001" pos="-0.132007 -0.787197 0.880893" quat="0.463345 0.471357 -0.114485 0.741638" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0448656 0.015 0.001" pos="-0.281633 -0.516575 0.760741" quat="0.531812 -0.0677498 -0.0992613 0.838292" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0452716 0.015 0.001" pos="-0.135028 -0.658682 0.820798" quat="0.190332 0.0205995 0.211507 0.958444" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0960625 0.0302175 0.001" pos="-0.0329234 -0.655207 0.703954" quat="0.284708 -0.140681 0.081959 -0.944687" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.062619 0.0188193 0.001" pos="0.160311 -0.766395 0.55097" quat="0.564442 0.301039 -0.00872664 -0.768573" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.110792 0.0406411 0.001" pos="-0.378971 -0.556553 0.737269" quat="0.0409518 -0.105126 -0.152915 0.981778" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0412071 0.016405 0.001" pos="-0.0345619 -0.70937 0.863714" quat="0.693007 0.210381 -0.404751 0.558263" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0678352 0.0265475 0.001" pos="0.334904 -0.325862 0.707864" quat="0.840296 0.270949 -0.43447 0.178113" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0530504 0.0164226 0.001" pos="-0.0500989 -0.886709 0.732545" quat="0.540622 0.619662 -0.450107 -0.348066" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0417115 0.0167317 0.001" pos="0.219065 -0.516975 0.787163" quat="0.717152 0.278315 -0.473925 -0.428518" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.045065 0.01764 0.001" pos="0.264484 -0.462358 0.806518" quat="0.997318 -0.0109055 -0.0539514 0.0482485" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.105246 0.0388904 0.001" pos="-0.376683 -0.522298 0.660432" quat="0.295052 -0.261151 -0.0110594 0.919033" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0860439 0.0323931 0.001" pos="-0.173881 -0.79191 0.839205" quat="0.278792 0.228931 0.203956 0.910092" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0992977 0.0392994 0.001" pos="-0.111769 -0.697007 0.888449" quat="0.151986 0.390858 0.120172 0.899827" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.104773 0.0422573 0.001" pos="0.11248 -0.4913 0.689897" quat="0.792794 -0.321389 -0.310658 0.414342" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0471916 0.0155671 0.001" pos="-0.145251 -0.37054 0.799366" quat="0.738888 0.127726 -0.397088 -0.529199" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118349 0.05 0.001" pos="-0.295858 -0.310801 0.743061" quat="0.134245 0.105233 -0.222347 -0.95993" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.100293 0.0364762 0.001" pos="0.317744 -0.237629 0.752878" quat="0.783046 0.194232 -0.494121 0.323972" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0428157 0.0158867 0.001" pos="-0.407549 -0.431434 0.59314" quat="-0.0162426 -0.476583 -0.253441 0.841648" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0461619 0.0197105 0.001" pos="-0.14304 -0.32947 0.851367" quat="0.751328 0.439596 -0.470856 0.143372" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0700939 0.0211786 0.001" pos="-0.059626 -0.910368 0.820769" quat="0.871495 -0.272004 -0.199629 -0.35589" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0438625 0.015 0.001" pos="-0.0180106 -0.713666 0.842358" quat="0.768588 -0.463389 0.0379746 -0.439432" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0621904 0.0267616 0.001" pos="0.0879754 -0.675375 0.685772" quat="0.725486 0.215105 -0.307401 -0.576979" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0981215 0.0355876 0.001" pos="-0.320036 -0.549541 0.82422" quat="0.289209 0.570342 -0.0826489 0.764354" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.071499 0.029221 0.001" pos="0.21547 -0.202376 0.696654" quat="0.390495 -0.0984468 -0.25958 0.877747" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0787917 0.028556 0.001" pos="-0.134537 -0.937952 0.721933" quat="0.565759 0.17004 0.0937391 -0.801384" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.071606 0.0315498 0.001" pos="-0.311599 -0.629049 0.798625" quat="0.457041 -0.493063 -0.196744 -0.713649" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.121363 0.0405184 0.001" pos="-0.160398 -0.591322 0.823315" quat="0.318089 0.0497589 -0.0559211 0.945101" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0411788 0.0181024 0.001" pos="-0.130206 -0.679796 0.803718" quat="-0.00245528 -0.0417763 -0.222844 0.973955" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.122358 0.0474196 0.001" pos="-0.409037 -0.538004 0.721429" quat="0.0950934 -0.188432 -0.0225205 0.977212" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.115839 0.0462396 0.001" pos="-0.333005 -0.681112 0.809959" quat="0.555717 0.109807 -0.38729 -0.727412" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.11243 0.0411196 0.001" pos="0.354739 -0.26681 0.530443" quat="0.725712 -0.3832 0.366367 0.438492" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0663604 0.0244192 0.001" pos="0.337614 -0.234103 0.587261" quat="0.704359 0.155879 0.586052 0.36895" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.102738 0.0448294 0.001" pos="-0.210525 -0.831852 0.793615" quat="0.060399 0.0136662 0.0584197 0.99637" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0440567 0.0158768 0.001" pos="-0.228024 -0.369466 0.826246" quat="0.490955 -0.0220747 0.12618 -0.861716" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0756698 0.0316384 0.001" pos="0.143142 -0.543675 0.659835" quat="0.940081 -0.0563976 -0.0857645 0.325134" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0904654 0.0326729 0.001" pos="0.00647079 -0.879432 0.767369" quat="0.939219 0.0180294 -0.198318 -0.279666" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0908407 0.0318925 0.001" pos="0.42438 -0.296057 0.579615" quat="0.933362 0.104945 0.327744 -0.102004" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0931719 0.0361759 0.001" pos="-0.0598484 -0.864943 0.867716" quat="0.870155 0.0882307 -0.480674 0.0632291" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0438475 0.0163572 0.001" pos="-0.310708 -0.369378 0.650028" quat="0.516085 -0.321972 -0.153084 0.778817" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0536455 0.0166168 0.001" pos="0.23341 -0.417056 0.7478" quat="0.846332 -0.202365 -0.147797 0.470028" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.114954 0.0423952 0.001" pos="-0.251394 -0.69121 0.797793" quat="0.681358 -0.160687 -0.131687 -0.701847" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0836556 0.0296611 0.001" pos="0.272827 -0.656418 0.524463" quat="0.87519 -0.378901 0.294005 0.0635368" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.088494 0.0290549 0.001" pos="-0.0880488 -0.667328 0.85448" quat="0.370413 0.357975 -0.190584 0.835659" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0594287 0.0223157 0.001" pos="0.304385 -0.293825 0.756051" quat="0.73335 -0.40854 -0.325318 -0.435272" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0486906 0.0210102 0.001" pos="-0.238282 -0.521391 0.821061" quat="0.863632 -0.0240694 -0.288026 0.413039" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0575227 0.0185264 0.001" pos="-0.0155765 -0.587132 0.69147" quat="0.037329 0.0832926 0.0316856 0.995322" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0517092 0.0183621 0.001" pos="-0.0906174 -0.91081 0.780628" quat="0.685061 0.204646 -0.143381 -0.68429" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0962612 0.0316718 0.001" pos="0.346048 -0.524654 0.73502" quat="0.866887 0.47558 0.116708 -0.0933254" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.05181 0.0166069 0.001" pos="0.0795443 -0.619524 0.715793" quat="0.704834 0.46131 -0.249406 0.477701" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.109386 0.0458288 0.001" pos="0.182759 -0.630233 0.71091" quat="0.411465 0.496937 -0.396771 0.652934" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0538406 0.0239473 0.001" pos="-0.0704512 -0.91233 0.786567" quat="0.890388 0.00925573 -0.178813 -0.418508" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0636863 0.0232391 0.001" pos="0.249745 -0.198704 0.655853" quat="0.482038 -0.1762 -0.35216 0.782672" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0541916 0.0171888 0.001" pos="0.25596 -0.510512 0.839676" quat="0.846136 0.177314 -0.287053 -0.412569" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0991739 0.0342725 0.001" pos="-0.353442 -0.656281 0.783378" quat="0.433965 0.137176 -0.342765 -0.821808" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0508399 0.0205563 0.001" pos="0.023003 -0.776308 0.828765" quat="0.976999 0.00491708 -0.00837071 -0.213023" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0938911 0.0385866 0.001" pos="-0.237951 -0.341838 0.738927" quat="0.899733 -0.0940609 -0.280934 0.320484" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0708816 0.0247415 0.001" pos="0.198469 -0.525962 0.854863" quat="0.316636 -0.524405 0.33516 -0.715827" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0448626 0.0154025 0.001" pos="-0.13636 -0.861157 0.702108" quat="0.22967 0.199356 0.0367787 -0.951922" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0414383 0.015 0.001" pos="0.323371 -0.302428 0.640997" quat="0.9991 0.0147986 0.0127173 -0.0376514" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0415721 0.015 0.001" pos="-0.397587 -0.433556 0.690527" quat="0.296896 0.460123 -0.303568 0.779734" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0828852 0.033402 0.001" pos="0.280106 -0.632222 0.534034" quat="0.959385 -0.0395728 0.26518 0.0877158" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120509 0.0361879 0.001" pos="0.284709 -0.670296 0.666435" quat="0.931551 -0.164603 -0.313886 0.0812022" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105248 0.0336277 0.001" pos="-0.387765 -0.575239 0.769252" quat="0.0319435 0.0891624 0.00565161 -0.995489" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.113035 0.0445892 0.001" pos="-0.268692 -0.684 0.844207" quat="0.709808 0.00295625 -0.297362 -0.638545" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0466982 0.016224 0.001" pos="-0.0149431 -0.625922 0.807655" quat="0.883666 0.0973655 -0.106199 0.445395" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0709252 0.0298478 0.001" pos="0.280269 -0.436514 0.781834" quat="0.934209 -0.287265 -0.096497 0.188205" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0829253 0.0360611 0.001" pos="0.210668 -0.733019 0.598556" quat="0.756133 -0.167055 -0.208494 -0.597399" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0601972 0.018295 0.001" pos="0.0463067 -0.665386 0.69336" quat="0.52334 -0.153549 -0.0448329 -0.836976" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0591479 0.022982 0.001" pos="0.277455 -0.482464 0.817009" quat="0.985777 -0.109053 -0.065476 -0.109839" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.114988 0.0459283 0.001" pos="0.0688739 -0.465967 0.704345" quat="0.674086 0.310059 0.158526 0.651415" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.102322 0.0421531 0.001" pos="0.179584 -0.53757 0.573265" quat="0.944303 -0.269902 0.172896 0.0745022" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.1002 0.0421704 0.001" pos="-0.265359 -0.320643 0.80307" quat="0.295289 0.0091364 -0.62541 -0.722207" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0958079 0.0350234 0.001" pos="-0.0928219 -0.825472 0.875544" quat="0.601079 0.498567 -0.286947 0.554794" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0495191 0.0192767 0.001" pos="-0.154895 -0.819333 0.751015" quat="0.219988 -0.0400192 -0.48756 0.843972" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0965449 0.0405124 0.001" pos="0.133175 -0.645282 0.671333" quat="0.816539 0.0702107 -0.14173 -0.5552" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0807644 0.0335124 0.001" pos="-0.216785 -0.619968 0.849296" quat="0.840238 -0.249627 -0.265511 -0.401485" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.122278 0.0413091 0.001" pos="0.151672 -0.586261 0.828305" quat="0.502748 -0.257351 0.00197521 -0.825234" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0774216 0.0324007 0.001" pos="0.240568 -0.307999 0.788557" quat="0.222609 -0.410367 -0.273327 -0.841033" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.102846 0.0447553 0.001" pos="0.258448 -0.351387 0.78472" quat="0.817391 0.120378 0.10908 0.552704" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0527042 0.0189825 0.001" pos="0.349444 -0.2323 0.608171" quat="0.674843 -0.282043 0.243087 0.63714" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0943519 0.0313532 0.001" pos="0.362984 -0.292232 0.54788" quat="0.856679 -0.107195 0.474641 0.171248" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0589141 0.0264927 0.001" pos="0.278988 -0.495026 0.792279" quat="0.918213 -0.317945 0.00188413 -0.236205" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0758696 0.0283686 0.001" pos="-0.335338 -0.488807 0.759656" quat="0.465393 0.130644 0.406878 0.775108" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106055 0.0414797 0.001" pos="0.342893 -0.444303 0.8176" quat="0.997587 0.054567 0.00604553 0.0424987" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0917957 0.0376375 0.001" pos="-0.120985 -0.784994 0.829715" quat="0.430332 0.465807 -0.065302 0.770438" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0677705 0.0222046 0.001" pos="0.282297 -0.470811 0.769729" quat="0.889022 0.453893 -0.0439183 0.041143" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.109054 0.0377566 0.001" pos="-0.171524 -0.761813 0.839299" quat="0.319897 0.292469 0.211206 0.876082" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0457963 0.0194905 0.001" pos="0.213492 -0.394078 0.82657" quat="0.632131 -0.146966 -0.231028 0.72487" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.100386 0.0420839 0.001" pos="-0.0243421 -0.857875 0.792045" quat="0.711788 0.218106 0.0132087 -0.667542" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0847022 0.0378117 0.001" pos="-0.435597 -0.475228 0.566475" quat="0.220898 0.39047 0.0990972 -0.88821" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11096 0.0352374 0.001" pos="-0.287153 -0.573288 0.830181" quat="0.164296 0.638561 -0.115761 0.742863" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.100944 0.0408264 0.001" pos="0.326707 -0.187184 0.588928" quat="0.637942 -0.205028 0.150819 0.726806" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0753447 0.0286213 0.001" pos="0.0512516 -0.583441 0.721369" quat="0.364204 -0.356556 -0.208432 -0.834733" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.108428 0.0475437 0.001" pos="0.282033 -0.198061 0.554311" quat="0.66121 0.266454 0.664176 0.225111" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0669808 0.0212737 0.001" pos="-0.324121 -0.523647 0.689917" quat="0.351735 -0.259814 -0.319945 0.840484" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0993601 0.0336765 0.001" pos="0.186126 -0.258887 0.73112" quat="0.984085 0.0128678 0.16603 0.0620109" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.122067 0.05 0.001" pos="-0.0740892 -0.624256 0.707142" quat="0.0795175 0.182014 0.0120612 0.980001" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0449471 0.0185557 0.001" pos="0.209776 -0.404171 0.778954" quat="0.677308 0.148416 0.12289 0.710017" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0411271 0.015 0.001" pos="-0.405755 -0.425802 0.59593" quat="0.31732 -0.36673 0.279383 0.828711" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0829219 0.0304792 0.001" pos="0.380635 -0.253997 0.687543" quat="0.961836 0.0792509 0.185962 0.184414" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0820591 0.0287681 0.001" pos="-0.203002 -0.530354 0.850472" quat="0.914931 0.0797861 -0.316122 0.237914" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.115155 0.0388274 0.001" pos="0.0227417 -0.572773 0.851969" quat="0.88962 0.0322061 -0.138886 0.433878" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.119214 0.0424037 0.001" pos="-0.0598849 -0.875206 0.788724" quat="0.467784 0.44201 -0.337633 -0.686884" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.115812 0.05 0.001" pos="0.427218 -0.264509 0.749072" quat="0.889602 -0.127689 -0.438495 0.0050863" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0795065 0.0275574 0.001" pos="-0.145316 -0.680441 0.816661" quat="0.0345949 -0.0740613 0.0929345 -0.992311" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0791253 0.0292842 0.001" pos="-0.350046 -0.491389 0.682035" quat="0.163494 -0.335517 0.494583 -0.784911" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.106996 0.0479262 0.001" pos="-0.435063 -0.457259 0.538599" quat="-0.0139906 0.457399 -0.134973 -0.878847" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0662678 0.0291803 0.001" pos="-0.247481 -0.504235 0.803515" quat="0.568237 0.59095 0.108467 0.562245" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0784034 0.0243122 0.001" pos="0.265218 -0.229777 0.576092" quat="0.636269 -0.266225 0.290489 0.663251" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.110573 0.0372396 0.001" pos="-0.290299 -0.614014 0.831426" quat="0.562081 -0.368026 -0.5143 -0.533027" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0695097 0.0295725 0.001" pos="0.166525 -0.260729 0.755144" quat="0.991064 0.0525964 0.121325 0.0174889" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.056145 0.0184768 0.001" pos="-0.1305 -0.823983 0.829755" quat="0.583814 0.245488 -0.378026 0.675273" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0607555 0.0195869 0.001" pos="-0.176589 -0.856528 0.73428" quat="0.0014233 0.121599 -0.20608 -0.970949" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0489332 0.0188062 0.001" pos="-0.0882429 -0.233459 0.766363" quat="0.890731 0.0214117 0.0939767 0.444194" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0708259 0.0247775 0.001" pos="-0.136979 -0.787184 0.849237" quat="0.48973 0.199251 -0.143119 0.836648" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0632305 0.028234 0.001" pos="-0.0636489 -0.596235 0.824549" quat="0.650051 0.0888167 -0.038758 0.753686" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0689082 0.0284014 0.001" pos="0.116407 -0.724013 0.631858" quat="0.24647 -0.361816 -0.00163249 -0.899077" material="leaf"/>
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
    <body name="avocado" pos="-0.0138602 -0.335034 0.606316" quat="0.998621 -0.049337 0.0179409 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0209767 0.0209767 0.0252077" pos="0 0 -0.00861939" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141124 0.0141124 0.022492" pos="0 0 0.0113351" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0318271 0.0019424 0.00169145 0.0569868" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0019424 0.00169145 0.0569868 0.00776958 0.00676579 0.0821465" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00776958 0.00676579 0.0821465 0.0174816 0.015223 0.107306" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0351013 0.017928 0.574321" xyaxes="-0.997006 -0.0773184 0 -0.0112766 0.14541 0.989307" fovy="69.4"/>
  </worldbody>
</mujoco>
