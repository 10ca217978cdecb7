<mujoco model="hard-v2-290">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.322205" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.322205 -0.0356751 -0.498259 0.470114" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0356751 -0.498259 0.470114 -0.0250901 -0.456334 0.566166" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0250901 -0.456334 0.566166 -0.0415668 -0.432383 0.624768" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0250901 -0.456334 0.566166 0.00829167 -0.430097 0.628961" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0356751 -0.498259 0.470114 -0.0633823 -0.430686 0.533384" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.0633823 -0.430686 0.533384 -0.0717675 -0.403863 0.585809" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0633823 -0.430686 0.533384 -0.0809655 -0.407295 0.584139" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0633823 -0.430686 0.533384 -0.104816 -0.398284 0.574478" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0356751 -0.498259 0.470114 -0.0482963 -0.437957 0.548206" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0482963 -0.437957 0.548206 -0.0730634 -0.373531 0.576483" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0482963 -0.437957 0.548206 -0.0699472 -0.387515 0.57414" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.322205 0.00843165 -0.647234 0.575079" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.00843165 -0.647234 0.575079 0.0901445 -0.768604 0.712913" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0901445 -0.768604 0.712913 0.0860387 -0.845554 0.829109" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.0901445 -0.768604 0.712913 0.180107 -0.790346 0.812223" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0901445 -0.768604 0.712913 0.166089 -0.808881 0.81595" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00843165 -0.647234 0.575079 0.0943959 -0.699811 0.786203" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0943959 -0.699811 0.786203 0.0816714 -0.687385 0.955716" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0943959 -0.699811 0.786203 0.107839 -0.768271 0.951818" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.00843165 -0.647234 0.575079 0.000315546 -0.801103 0.69851" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.000315546 -0.801103 0.69851 0.0397429 -0.901752 0.751997" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.000315546 -0.801103 0.69851 0.0582773 -0.897808 0.762365" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.322205 0.100197 -0.51184 0.545979" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.100197 -0.51184 0.545979 0.201128 -0.431435 0.66998" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.201128 -0.431435 0.66998 0.307625 -0.414297 0.758662" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.201128 -0.431435 0.66998 0.249028 -0.408853 0.777155" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.201128 -0.431435 0.66998 0.25942 -0.345127 0.710835" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.100197 -0.51184 0.545979 0.202482 -0.417838 0.652516" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.202482 -0.417838 0.652516 0.238099 -0.379015 0.757043" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.202482 -0.417838 0.652516 0.254241 -0.339538 0.690988" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.202482 -0.417838 0.652516 0.243403 -0.336962 0.690638" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.100197 -0.51184 0.545979 0.205198 -0.558931 0.644704" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.205198 -0.558931 0.644704 0.288695 -0.590207 0.68449" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.205198 -0.558931 0.644704 0.26739 -0.531401 0.736979" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.205198 -0.558931 0.644704 0.253274 -0.605594 0.706399" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.0943959 -0.699811 0.786203 -0.00337544 -0.368431 0.692326" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0454359 0.0176021 0.001" pos="0.0495999 -0.7732 0.926291" quat="0.151747 -0.145742 0.193822 -0.958209" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0895562 0.0313296 0.001" pos="-0.036226 -0.965785 0.774813" quat="0.369041 -0.102861 -0.0760651 -0.920566" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.115092 0.0471219 0.001" pos="0.225468 -0.249957 0.749546" quat="0.593095 0.317222 0.382694 0.633367" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0441274 0.0150017 0.001" pos="0.267462 -0.353721 0.77078" quat="0.792565 0.193077 0.175332 0.551198" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0650212 0.0284128 0.001" pos="0.0110407 -0.818135 0.79133" quat="0.0263867 -0.134609 0.291977 -0.946538" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.124932 0.0391897 0.001" pos="-0.00334217 -0.952794 0.875328" quat="0.494444 -0.188012 -0.581207 -0.618365" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.101196 0.0324169 0.001" pos="0.366504 -0.323786 0.719509" quat="0.85145 -0.208751 0.0661874 0.476523" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.100203 0.0442314 0.001" pos="0.221131 -0.23953 0.644363" quat="0.496324 -0.3316 -0.122076 0.79297" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0579854 0.0253321 0.001" pos="0.062361 -0.818338 0.930944" quat="0.441176 0.0702213 -0.127357 -0.885558" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0692428 0.0224053 0.001" pos="0.329999 -0.375245 0.705493" quat="0.861087 0.503685 -0.0521392 -0.0459558" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0998731 0.0334528 0.001" pos="0.323783 -0.495035 0.668288" quat="0.915266 -0.182991 0.213695 -0.288334" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0491454 0.0178052 0.001" pos="0.212625 -0.836554 0.784203" quat="0.916284 0.227585 0.155491 -0.290605" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0798718 0.0316905 0.001" pos="-0.0496668 -0.50488 0.685425" quat="0.674758 -0.0448573 -0.434204 -0.59511" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0701378 0.0295681 0.001" pos="0.305576 -0.421886 0.733578" quat="0.938931 0.285737 -0.110248 -0.156872" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0516096 0.0203417 0.001" pos="-0.139243 -0.366132 0.574932" quat="0.0432378 -0.0368965 -0.478569 0.876208" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0907868 0.0379665 0.001" pos="0.323999 -0.344206 0.758776" quat="0.936498 0.0624903 -0.344792 -0.0135541" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.114982 0.0426475 0.001" pos="0.312091 -0.524099 0.782348" quat="0.826114 0.257482 -0.253918 0.432162" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0512825 0.0183218 0.001" pos="-0.0844509 -0.388018 0.636713" quat="0.696255 0.410912 -0.451408 0.377638" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0674706 0.027986 0.001" pos="-0.135564 -0.355316 0.515721" quat="0.487271 0.0190901 0.601603 0.632674" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0852006 0.0293081 0.001" pos="0.312013 -0.615228 0.760832" quat="0.851062 -0.144005 -0.0949496 -0.495924" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0507743 0.0210361 0.001" pos="0.130671 -0.646393 0.943683" quat="0.915998 0.130791 -0.0847164 0.369681" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0877606 0.0317859 0.001" pos="0.290982 -0.686062 0.666029" quat="0.676187 -0.344529 0.362738 -0.540825" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0604413 0.0220166 0.001" pos="0.323624 -0.549855 0.737811" quat="0.677492 0.52202 -0.13645 0.499881" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0767567 0.0283315 0.001" pos="0.0224843 -0.87 0.826438" quat="0.421275 -0.506648 -0.402164 -0.635688" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0881683 0.0350021 0.001" pos="0.12088 -0.823215 0.827672" quat="0.714255 -0.308956 0.339409 -0.528381" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0516016 0.019796 0.001" pos="0.0104811 -0.927558 0.785428" quat="0.445848 -0.0354057 -0.473519 -0.758779" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0912673 0.0349477 0.001" pos="-0.0812177 -0.477792 0.661535" quat="0.369186 -0.564981 0.142358 -0.724039" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.117103 0.0496035 0.001" pos="0.0945543 -0.90005 0.866638" quat="0.328111 -0.406098 0.246639 -0.816454" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0981004 0.03825 0.001" pos="0.143379 -0.33888 0.794296" quat="0.252128 0.197861 -0.172008 0.931502" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0808906 0.0252303 0.001" pos="0.190124 -0.808607 0.935456" quat="0.966733 0.0359369 -0.00790513 -0.253128" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.124681 0.0452292 0.001" pos="0.342654 -0.674804 0.628231" quat="0.914814 -0.0147906 0.286385 -0.284394" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0556966 0.0167825 0.001" pos="0.194221 -0.839861 0.764779" quat="0.844139 0.250255 0.0278441 -0.473315" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.047446 0.0169719 0.001" pos="0.0529153 -0.944007 0.707946" quat="0.777663 -0.0266673 0.467923 -0.419019" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0956807 0.02891 0.001" pos="0.259382 -0.805781 0.7631" quat="0.959743 -0.216685 0.176406 0.0286638" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.105814 0.0334595 0.001" pos="0.365686 -0.533673 0.620539" quat="0.902935 -0.281003 0.166234 0.279485" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0566058 0.0189995 0.001" pos="0.291227 -0.590099 0.643554" quat="0.972112 -0.0918002 0.208089 -0.0571783" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0416927 0.0181905 0.001" pos="0.135229 -0.671275 0.936477" quat="0.9284 -0.294447 -0.19455 0.116294" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.122421 0.05 0.001" pos="0.0977229 -0.968164 0.774341" quat="0.677805 0.28588 -0.048025 -0.675683" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0924895 0.0326955 0.001" pos="0.245579 -0.26195 0.614981" quat="0.690846 -0.195933 0.327849 0.613887" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101258 0.0454215 0.001" pos="0.35971 -0.382376 0.753397" quat="0.943915 -0.291621 0.0647935 0.140654" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0975312 0.0339471 0.001" pos="0.168858 -0.347834 0.817086" quat="0.333752 0.256304 -0.0596649 0.905184" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0772572 0.0341187 0.001" pos="0.173212 -0.722271 0.826716" quat="0.823605 0.0280931 -0.285621 0.489188" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0950157 0.0343986 0.001" pos="0.200747 -0.261528 0.74717" quat="0.506639 -0.0140988 -0.523047 0.68523" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.116623 0.04746 0.001" pos="0.089068 -0.943773 0.649951" quat="0.789351 0.275656 0.257198 -0.484549" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.100759 0.0322667 0.001" pos="0.273456 -0.322483 0.80386" quat="0.70301 0.29795 -0.550243 0.337986" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0479557 0.015 0.001" pos="0.0537108 -0.821497 0.771909" quat="0.871073 -0.0940434 -0.478048 0.0621211" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.104523 0.0387333 0.001" pos="-0.0592727 -0.299579 0.536834" quat="0.700911 -0.211979 -0.0562064 0.678697" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.074674 0.0276629 0.001" pos="0.328767 -0.372607 0.757938" quat="0.918505 -0.317734 0.0362084 0.232555" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109485 0.0348892 0.001" pos="-0.202923 -0.387074 0.569515" quat="0.0860768 -0.0523504 0.0792245 0.991753" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0609091 0.0264257 0.001" pos="0.315561 -0.586977 0.736273" quat="0.911767 0.149546 -0.114002 -0.36513" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0442049 0.0153979 0.001" pos="0.0439179 -0.657355 0.863795" quat="0.279644 0.199161 0.374173 0.861469" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.103732 0.042324 0.001" pos="0.263281 -0.543648 0.801319" quat="0.753236 -0.0600988 -0.600646 0.261243" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0915287 0.0276034 0.001" pos="-0.167184 -0.398726 0.605388" quat="-0.0675097 -0.154125 0.485824 -0.857708" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0723635 0.0274153 0.001" pos="0.275079 -0.538248 0.735752" quat="0.822573 0.0993992 -0.473793 0.298353" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0429876 0.015 0.001" pos="0.304985 -0.389806 0.695381" quat="0.878763 -0.272538 0.1601 0.357585" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0817093 0.0312243 0.001" pos="0.08385 -0.82976 0.860052" quat="0.588806 0.250166 -0.205636 -0.740566" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.113137 0.0380312 0.001" pos="0.232821 -0.556923 0.815748" quat="0.581637 0.344122 -0.486716 0.553521" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109283 0.0337099 0.001" pos="0.00595621 -0.82264 0.910193" quat="0.321835 -0.061141 0.0413385 -0.943915" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0575443 0.0240057 0.001" pos="0.299756 -0.501132 0.67814" quat="0.929775 -0.110826 0.153271 0.315823" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119546 0.039056 0.001" pos="0.114309 -0.965968 0.66564" quat="0.840433 0.157026 0.321872 -0.406711" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0786659 0.0281441 0.001" pos="0.371682 -0.447696 0.704743" quat="0.952401 -0.0644823 0.252353 -0.158403" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0614599 0.0258586 0.001" pos="0.00705891 -0.691475 0.959869" quat="0.0195621 -0.0858662 0.0355256 -0.995481" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.065775 0.0198292 0.001" pos="0.26889 -0.316392 0.72133" quat="0.852229 0.066649 0.159773 0.493697" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.117701 0.0372662 0.001" pos="0.366509 -0.374128 0.7358" quat="0.957061 0.285097 0.0484789 0.0200769" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0984035 0.0356344 0.001" pos="0.180697 -0.854368 0.940017" quat="0.885259 -0.193779 0.145659 -0.396926" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0931711 0.0298352 0.001" pos="-0.00478661 -0.292823 0.559441" quat="0.890469 0.13552 0.145258 0.409388" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0841372 0.0277859 0.001" pos="0.126974 -0.681031 0.9828" quat="0.754987 0.197631 -0.263434 0.567044" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0771109 0.0273282 0.001" pos="0.00199912 -0.962715 0.795596" quat="0.415355 -0.148286 -0.11659 -0.889887" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0624529 0.0237253 0.001" pos="0.239922 -0.334542 0.774357" quat="0.442464 0.50445 -0.252588 0.697105" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0547856 0.0192786 0.001" pos="-0.13073 -0.447409 0.607409" quat="0.392534 -0.292708 -0.148864 -0.859115" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.11542 0.0350871 0.001" pos="-0.0969943 -0.317404 0.47318" quat="0.58998 -0.156087 0.431892 0.664101" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.081582 0.0333621 0.001" pos="0.317941 -0.328405 0.737243" quat="0.954634 0.0448514 0.120001 0.268817" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.118098 0.038132 0.001" pos="0.261979 -0.70754 0.698961" quat="0.717557 0.0846614 -0.233815 -0.650596" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0908419 0.0361113 0.001" pos="0.157558 -0.682396 0.748938" quat="0.864605 0.0188077 -0.0960143 0.492834" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0617662 0.0194856 0.001" pos="0.323071 -0.601513 0.679049" quat="0.988543 -0.00271812 0.15083 0.00509418" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0976797 0.0395704 0.001" pos="0.204103 -0.301002 0.782026" quat="0.47433 0.309874 -0.251608 0.784654" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0694151 0.0295702 0.001" pos="0.352389 -0.449445 0.701132" quat="0.928953 -0.212525 0.270114 -0.13754" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0888151 0.0313323 0.001" pos="0.289355 -0.671665 0.640521" quat="0.817473 0.241062 0.158569 -0.49848" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0403334 0.015 0.001" pos="0.315242 -0.362287 0.753835" quat="0.791275 -0.101647 -0.0925756 0.595803" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100547 0.0395643 0.001" pos="0.229448 -0.315186 0.582101" quat="0.71911 -0.198392 0.325692 0.580901" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0570039 0.0237145 0.001" pos="0.0563518 -0.933446 0.693632" quat="0.681775 0.435143 0.155153 -0.567239" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.102208 0.0310871 0.001" pos="0.250242 -0.268902 0.600626" quat="0.744669 0.0398483 0.505182 0.434364" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.091022 0.0274644 0.001" pos="0.359594 -0.515513 0.709686" quat="0.8642 -0.295839 -0.24797 0.322721" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0527997 0.0208061 0.001" pos="0.298202 -0.598444 0.619773" quat="0.69288 0.573198 0.205166 -0.386353" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0529468 0.0201886 0.001" pos="-0.0669126 -0.353733 0.515366" quat="0.684215 -0.0413177 0.499488 0.529768" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0874761 0.0288266 0.001" pos="0.117892 -0.703907 0.819706" quat="0.691524 0.0803291 -0.447696 0.561169" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0651874 0.0200978 0.001" pos="0.149819 -0.833101 0.935614" quat="0.844353 -0.227528 0.196342 -0.443564" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.121737 0.0450038 0.001" pos="0.38542 -0.361748 0.722542" quat="0.982826 -0.117177 -0.106038 -0.0952792" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.114655 0.0388412 0.001" pos="0.311234 -0.291777 0.784288" quat="0.445811 0.59642 0.40865 0.527769" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.105816 0.043081 0.001" pos="-0.00502162 -0.794483 0.929207" quat="0.21878 0.0313588 -0.581197 -0.783174" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0719412 0.0269846 0.001" pos="0.0431175 -0.895148 0.840811" quat="0.440597 -0.508528 -0.424235 -0.606052" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0978862 0.0363268 0.001" pos="0.195007 -0.684917 0.811521" quat="0.818015 -0.17656 -0.279114 0.470929" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.089143 0.0307495 0.001" pos="0.0910357 -0.862533 0.918997" quat="0.584054 0.292524 -0.244424 -0.716636" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0664941 0.0263237 0.001" pos="0.235325 -0.841829 0.781534" quat="0.832948 -0.380766 0.330364 -0.228197" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0973781 0.0344069 0.001" pos="0.191308 -0.288603 0.771236" quat="0.362836 0.393675 -0.130156 0.834523" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0747976 0.0280823 0.001" pos="0.278661 -0.521641 0.708321" quat="0.721389 -0.551946 -0.408918 0.0879726" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.118545 0.0438019 0.001" pos="0.280455 -0.298255 0.713424" quat="0.802607 0.24291 0.210921 0.502324" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0821438 0.0258472 0.001" pos="0.345956 -0.576811 0.702082" quat="0.978766 0.138015 0.0431876 0.14527" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0647433 0.0229283 0.001" pos="0.171222 -0.863739 0.842115" quat="0.658036 0.10621 -0.387605 -0.636766" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0551278 0.023196 0.001" pos="0.32643 -0.477382 0.759089" quat="0.834971 -0.190242 0.0149264 -0.516148" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.11385 0.0410318 0.001" pos="0.00254728 -0.926654 0.865915" quat="0.242102 -0.505058 -0.0749003 -0.825041" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0951811 0.0296525 0.001" pos="0.238764 -0.818208 0.725958" quat="0.932391 0.212396 0.194561 -0.218362" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0986712 0.0356395 0.001" pos="-0.117302 -0.304591 0.556368" quat="0.48998 -0.24115 -0.15933 0.822424" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0942378 0.0381754 0.001" pos="0.178399 -0.440122 0.8544" quat="0.197536 -0.371078 -0.0946786 -0.902395" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.113996 0.0344449 0.001" pos="0.161474 -0.692973 0.849931" quat="0.779983 -0.0208554 -0.402059 0.479104" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0716358 0.0322262 0.001" pos="0.116615 -0.8106 0.882993" quat="0.11928 -0.481619 -0.156003 -0.854095" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0989633 0.0350711 0.001" pos="0.258202 -0.716388 0.785637" quat="0.929063 0.133259 0.126134 0.321207" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0532685 0.018658 0.001" pos="0.258137 -0.328821 0.756799" quat="0.779394 0.0213598 -0.619155 0.0934636" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0688521 0.027693 0.001" pos="0.0778915 -0.898669 0.679223" quat="0.904399 0.0853433 0.306353 -0.284477" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.124081 0.05 0.001" pos="0.280908 -0.520627 0.821392" quat="0.710649 -0.204715 -0.313263 -0.595765" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0419678 0.0177191 0.001" pos="0.074454 -0.871948 0.771714" quat="0.530492 -0.323568 0.603392 -0.4998" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0402315 0.015 0.001" pos="0.191255 -0.408099 0.775648" quat="-0.133908 0.332542 0.541533 0.760413" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.102538 0.0333736 0.001" pos="0.176319 -0.712104 0.869443" quat="0.768421 0.110959 -0.322597 0.541432" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0501205 0.0180941 0.001" pos="0.28365 -0.358968 0.761541" quat="0.852481 -0.149102 -0.490712 -0.101222" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.108952 0.0441677 0.001" pos="-0.186028 -0.355133 0.53778" quat="0.0221952 -0.1787 -0.481955 0.857492" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0553716 0.0229656 0.001" pos="0.166348 -0.807319 0.949802" quat="0.956929 -0.00169733 0.0154828 -0.289903" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0865365 0.0318217 0.001" pos="0.271784 -0.36023 0.77414" quat="0.813533 -0.0801537 -0.575202 -0.0296799" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0920471 0.0319682 0.001" pos="0.25977 -0.521481 0.755393" quat="0.78147 -0.21312 -0.552772 0.195775" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.114058 0.0426602 0.001" pos="0.161181 -0.884256 0.932898" quat="0.600574 -0.588195 0.436318 -0.320882" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0843155 0.0334384 0.001" pos="0.139903 -0.871628 0.727638" quat="0.948704 0.304487 0.0795049 -0.0304659" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0436966 0.0185077 0.001" pos="0.324795 -0.608156 0.64183" quat="0.887788 -0.139082 0.42586 -0.105511" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0603255 0.0257111 0.001" pos="0.174673 -0.354447 0.783314" quat="0.255854 0.184991 -0.258977 0.912824" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.109378 0.0348646 0.001" pos="0.170372 -0.933621 0.809345" quat="0.885527 -0.233369 0.172557 -0.362774" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.082242 0.0348982 0.001" pos="0.0542365 -0.779042 0.926695" quat="0.574382 -0.0830676 -0.137151 -0.802729" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0713459 0.0252714 0.001" pos="0.320069 -0.480524 0.81265" quat="0.756012 0.0224319 -0.428198 -0.494559" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.083222 0.0341385 0.001" pos="0.202613 -0.790253 0.959873" quat="0.991291 -0.0268213 -0.0496552 -0.118986" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.100101 0.0419688 0.001" pos="0.34671 -0.396653 0.684414" quat="0.828972 -0.556055 0.0552192 -0.0236371" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0793991 0.0322978 0.001" pos="0.311432 -0.459036 0.721389" quat="0.938324 -0.27243 0.0764696 -0.198703" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0684716 0.0212498 0.001" pos="0.156608 -0.68444 0.901881" quat="0.891587 0.203411 -0.193851 0.355132" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.113484 0.037377 0.001" pos="-0.0332414 -0.738478 0.982036" quat="0.184374 -0.137184 0.158881 -0.960179" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.092246 0.0350236 0.001" pos="0.176694 -0.691542 0.829335" quat="0.779407 -0.110066 -0.364534 0.497519" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0570068 0.0216472 0.001" pos="0.329584 -0.348019 0.69491" quat="0.988816 0.0972042 0.108781 -0.0310052" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0680527 0.022795 0.001" pos="0.206003 -0.649946 0.758322" quat="0.431025 -0.172129 -0.412107 -0.784065" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0933546 0.0320804 0.001" pos="0.10119 -0.86959 0.868994" quat="0.455339 -0.192578 -0.327873 -0.805034" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0684961 0.0251294 0.001" pos="0.299799 -0.54777 0.743435" quat="0.810701 0.185806 -0.427966 0.353673" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.104452 0.0454359 0.001" pos="0.0109677 -0.778979 0.963594" quat="0.436364 -0.0805305 -0.130266 -0.886641" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.120913 0.0447756 0.001" pos="0.309058 -0.310391 0.659771" quat="0.867595 -0.304272 -0.0104474 0.393178" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.112553 0.0459276 0.001" pos="0.306778 -0.664348 0.612975" quat="0.879008 -0.143166 0.343405 -0.298197" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0600517 0.0237724 0.001" pos="0.23289 -0.344957 0.609083" quat="0.688673 -0.377764 0.218307 0.579108" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0751205 0.0300812 0.001" pos="-0.128539 -0.352546 0.514859" quat="0.0590303 -0.394136 -0.391524 0.829386" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.107117 0.041568 0.001" pos="0.0178543 -0.59603 0.879624" quat="0.429507 0.160526 0.168747 0.872513" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.100038 0.0431596 0.001" pos="0.275923 -0.352386 0.84399" quat="0.570063 0.281556 -0.380227 0.671701" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0445969 0.015695 0.001" pos="0.253913 -0.351581 0.770015" quat="0.590644 0.471701 0.400167 0.518173" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.118753 0.0498746 0.001" pos="0.291419 -0.778199 0.781989" quat="0.967586 0.186671 0.14483 0.0891978" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0528551 0.0231679 0.001" pos="0.25168 -0.317789 0.630463" quat="0.746872 -0.192164 0.346693 0.533909" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.100449 0.0391652 0.001" pos="0.34974 -0.353916 0.741721" quat="0.991558 -0.0179342 0.0649172 0.110804" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.112109 0.0452299 0.001" pos="0.0489429 -0.394011 0.596112" quat="0.930786 -0.292952 -0.212232 0.0526672" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.122316 0.05 0.001" pos="0.107737 -0.851282 0.899502" quat="0.413201 -0.367164 -0.246192 -0.796144" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0736572 0.0314071 0.001" pos="0.127279 -0.751613 0.859869" quat="0.578861 0.269776 -0.426409 0.64056" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.102751 0.044671 0.001" pos="0.342418 -0.65541 0.647773" quat="0.937284 0.00490501 0.264412 -0.227071" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.118747 0.0397023 0.001" pos="0.261196 -0.667403 0.772219" quat="0.667218 -0.23735 -0.347382 -0.614664" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.122575 -0.341409 0.3" quat="0.923187 0 0 -0.384352" material="board"/>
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
    <body name="avocado" pos="-0.0125751 -0.381409 0.600126" quat="0.999287 0.0112419 0.0360455 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183878 0.0183878 0.0181257" pos="0 0 -0.00654822" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0121208 0.0121208 0.0160626" pos="0 0 0.00861135" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.022674 0.000282694 0.00167253 0.0458853" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000282694 0.00167253 0.0458853 0.00113078 0.00669011 0.0690966" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00113078 0.00669011 0.0690966 0.00254425 0.0150527 0.0923079" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0183847 -0.0836122 0.591761" xyaxes="-0.987698 0.156371 0 0.0106691 0.0673899 0.99767" fovy="69.4"/>
  </worldbody>
</mujoco>
