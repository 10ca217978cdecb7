<mujoco model="hard-v2-225">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.30954" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.30954 0.138836 -0.478199 0.538895" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.138836 -0.478199 0.538895 0.156884 -0.373877 0.716935" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.156884 -0.373877 0.716935 0.191491 -0.33982 0.778016" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.156884 -0.373877 0.716935 0.155271 -0.325644 0.754457" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.138836 -0.478199 0.538895 0.296786 -0.43908 0.638722" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.296786 -0.43908 0.638722 0.378276 -0.368298 0.70368" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.296786 -0.43908 0.638722 0.372476 -0.38131 0.749843" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.296786 -0.43908 0.638722 0.375047 -0.366337 0.701252" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.138836 -0.478199 0.538895 0.165808 -0.475397 0.717454" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.165808 -0.475397 0.717454 0.167877 -0.411763 0.808547" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.165808 -0.475397 0.717454 0.181201 -0.497225 0.852783" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.30954 -0.0271595 -0.44838 0.50065" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0271595 -0.44838 0.50065 -0.0188971 -0.328608 0.581048" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0188971 -0.328608 0.581048 0.000626211 -0.287808 0.591657" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0188971 -0.328608 0.581048 -0.0377017 -0.292229 0.638544" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0188971 -0.328608 0.581048 -0.0190431 -0.287942 0.586012" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.0271595 -0.44838 0.50065 0.0114447 -0.36578 0.594696" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0114447 -0.36578 0.594696 0.0116588 -0.289683 0.622638" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0114447 -0.36578 0.594696 0.0567715 -0.342484 0.656074" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0271595 -0.44838 0.50065 -0.0893946 -0.32546 0.573725" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0893946 -0.32546 0.573725 -0.0903449 -0.292089 0.592913" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0893946 -0.32546 0.573725 -0.108112 -0.293392 0.581158" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0893946 -0.32546 0.573725 -0.0890539 -0.292016 0.593847" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.30954 -0.0779192 -0.557913 0.462086" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0779192 -0.557913 0.462086 -0.200168 -0.614409 0.499976" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.200168 -0.614409 0.499976 -0.292746 -0.605326 0.49068" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.200168 -0.614409 0.499976 -0.300545 -0.6405 0.47514" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.200168 -0.614409 0.499976 -0.251866 -0.679002 0.54794" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0779192 -0.557913 0.462086 -0.0978438 -0.520713 0.586888" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0978438 -0.520713 0.586888 -0.119858 -0.455069 0.661568" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0978438 -0.520713 0.586888 -0.125274 -0.451942 0.648303" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0978438 -0.520713 0.586888 -0.0978937 -0.444781 0.656611" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0779192 -0.557913 0.462086 -0.118796 -0.525447 0.574994" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.118796 -0.525447 0.574994 -0.175757 -0.517985 0.645298" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.118796 -0.525447 0.574994 -0.15713 -0.463377 0.618365" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.118796 -0.525447 0.574994 -0.146259 -0.522455 0.663624" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.012" fromto="0.01 -0.5 0.30954 0.0414454 -0.63227 0.506542" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0414454 -0.63227 0.506542 0.0158974 -0.656699 0.687051" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0158974 -0.656699 0.687051 0.0607214 -0.682474 0.817705" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0158974 -0.656699 0.687051 -0.0288681 -0.626757 0.801937" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.0158974 -0.656699 0.687051 -0.0501847 -0.634095 0.804612" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0414454 -0.63227 0.506542 0.101205 -0.774587 0.579652" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.101205 -0.774587 0.579652 0.168712 -0.854969 0.609539" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.101205 -0.774587 0.579652 0.0827629 -0.861304 0.637747" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.101205 -0.774587 0.579652 0.181381 -0.868494 0.619266" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.0069282" fromto="0.0414454 -0.63227 0.506542 0.0547155 -0.674055 0.657942" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.0547155 -0.674055 0.657942 0.0257485 -0.741421 0.756134" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="0.0547155 -0.674055 0.657942 0.0429912 -0.648761 0.776239" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.003" fromto="0.156884 -0.373877 0.716935 0.0279886 -0.408647 0.693479" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0693649 0.0214263 0.001" pos="0.129035 -0.685128 0.765449" quat="0.996312 0.00562501 0.0536058 -0.0667633" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.112019 0.0409436 0.001" pos="0.182691 -0.294404 0.763386" quat="0.686581 -0.295025 -0.033879 0.66364" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0525861 0.0225687 0.001" pos="0.374738 -0.430487 0.790401" quat="0.398535 -0.638707 0.104298 -0.649882" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0664544 0.0258096 0.001" pos="0.0468381 -0.281956 0.651599" quat="0.894799 0.094798 -0.411682 0.144449" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0706012 0.0214794 0.001" pos="0.11985 -0.32525 0.810149" quat="0.386891 0.111331 -0.674451 0.618899" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0684764 0.0274671 0.001" pos="0.117374 -0.824533 0.690476" quat="0.778387 -0.225999 -0.55645 -0.182762" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.115556 0.0406109 0.001" pos="0.411502 -0.285017 0.61504" quat="0.781223 -0.24875 0.22043 0.528417" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0537833 0.0228057 0.001" pos="0.432781 -0.376574 0.667289" quat="0.753105 0.615885 0.167867 -0.159186" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0971098 0.0343026 0.001" pos="0.0772795 -0.514346 0.891199" quat="0.0681567 -0.178529 0.0535416 -0.98011" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.058823 0.0196044 0.001" pos="0.0390822 -0.270789 0.534568" quat="0.736827 -0.493959 0.241541 0.39338" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121974 0.0480675 0.001" pos="0.142325 -0.710662 0.800499" quat="0.856487 -0.377585 -0.320897 -0.144514" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0746112 0.0320521 0.001" pos="0.217225 -0.340432 0.786035" quat="0.878375 0.0617083 0.173976 0.440888" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0800593 0.0283608 0.001" pos="-0.181584 -0.695654 0.590314" quat="0.85156 -0.00548159 -0.417113 -0.31754" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0694492 0.030932 0.001" pos="-0.224102 -0.586813 0.644178" quat="0.448845 0.0897097 -0.171294 -0.872438" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.092222 0.0397071 0.001" pos="-0.309126 -0.690124 0.464524" quat="0.259773 0.267616 0.238317 -0.896719" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0998898 0.0447954 0.001" pos="-0.14897 -0.213196 0.535562" quat="0.426409 -0.239627 0.10852 0.865435" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0517447 0.0169263 0.001" pos="-0.14434 -0.439456 0.58244" quat="0.20536 -0.463793 -0.404836 0.760809" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0592148 0.0231224 0.001" pos="-0.142999 -0.426764 0.595028" quat="0.525922 -0.0360112 0.373114 0.763475" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.103049 0.0355044 0.001" pos="0.223132 -0.893037 0.518914" quat="0.79838 0.336332 0.328149 -0.376549" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.097832 0.0327891 0.001" pos="-0.0659763 -0.769879 0.70514" quat="0.222462 0.092604 0.0724545 -0.967825" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0434211 0.0189033 0.001" pos="0.0292999 -0.641154 0.83812" quat="0.485748 0.197287 -0.298619 0.797467" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0829187 0.029325 0.001" pos="-0.23541 -0.498442 0.587074" quat="0.0498101 0.0212479 0.68795 -0.723735" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0886759 0.0341544 0.001" pos="-0.124086 -0.564116 0.713491" quat="0.822188 -0.057429 -0.484445 -0.293293" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.060044 0.0267909 0.001" pos="0.036964 -0.904277 0.597863" quat="0.424695 0.10946 0.399665 -0.804935" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0428095 0.0188864 0.001" pos="-0.235537 -0.639918 0.579928" quat="0.0824971 0.636442 -0.0185209 0.766677" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0860823 0.0326485 0.001" pos="0.116715 -0.5723 0.873348" quat="0.417066 -0.0841142 -0.0618071 -0.902862" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0724754 0.0250292 0.001" pos="0.0456589 -0.248409 0.545733" quat="0.927821 0.0943357 0.269635 0.239889" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0432709 0.0167713 0.001" pos="-0.0787715 -0.321768 0.667462" quat="0.335723 -0.186778 -0.243649 -0.890528" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0777525 0.0282567 0.001" pos="-0.316712 -0.720844 0.474544" quat="0.551602 -0.0564426 0.1371 -0.820824" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0807345 0.0263385 0.001" pos="0.15151 -0.899921 0.594057" quat="0.866949 0.27199 0.0106072 -0.417502" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0519161 0.0181609 0.001" pos="-0.0665204 -0.610632 0.735794" quat="0.240215 0.0766241 0.633789 0.731257" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.086876 0.0382268 0.001" pos="0.0262896 -0.698961 0.820956" quat="0.748198 -0.392515 -0.24045 -0.477824" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0738144 0.0254547 0.001" pos="0.0280127 -0.292495 0.69829" quat="0.777015 -0.515948 -0.29953 -0.200819" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0435638 0.015 0.001" pos="0.1671 -0.446467 0.878367" quat="0.396455 0.47163 0.310286 0.723955" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0756053 0.0287539 0.001" pos="0.133663 -0.933804 0.601616" quat="0.552237 0.148131 -0.12198 -0.811303" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0758991 0.0253791 0.001" pos="0.0404216 -0.696503 0.833786" quat="0.683991 0.335958 -0.360153 0.538125" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0704713 0.0278839 0.001" pos="0.163524 -0.933408 0.572375" quat="0.489018 0.441461 -0.144459 -0.738312" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0515335 0.0169257 0.001" pos="0.134045 -0.876504 0.563116" quat="0.668623 -0.0391572 0.441193 -0.597293" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0816715 0.0305791 0.001" pos="-0.2063 -0.475216 0.69987" quat="0.107403 -0.203392 -0.00155287 -0.973187" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0429952 0.015 0.001" pos="-0.0368077 -0.580986 0.790989" quat="0.686174 0.193159 0.0891002 0.695641" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0675732 0.0207783 0.001" pos="-0.285931 -0.661883 0.406147" quat="0.57435 0.291559 0.515108 -0.56549" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0559683 0.0182015 0.001" pos="-0.0503442 -0.240933 0.594278" quat="0.603537 0.0332069 0.325885 0.726938" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0720373 0.0255871 0.001" pos="0.332982 -0.303431 0.688874" quat="0.548326 0.253069 0.31204 0.733435" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.110199 0.049195 0.001" pos="0.392498 -0.289657 0.615394" quat="0.642617 -0.47478 0.00319276 0.601346" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.113886 0.0376345 0.001" pos="0.305155 -0.281377 0.722925" quat="0.546231 0.230026 0.215736 0.776001" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0667262 0.0218075 0.001" pos="0.141902 -0.687718 0.809868" quat="0.997267 -0.0460374 0.049459 -0.0298885" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.07228 0.029332 0.001" pos="0.37676 -0.32837 0.626185" quat="0.808709 -0.0868005 0.330456 0.478804" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.120125 0.05 0.001" pos="0.336328 -0.432474 0.868557" quat="0.466562 -0.391106 -0.364865 -0.704435" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0990888 0.0355044 0.001" pos="0.0482382 -0.221986 0.540262" quat="0.785505 -0.208183 0.323071 0.485042" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0666402 0.0236155 0.001" pos="0.164678 -0.940901 0.585451" quat="0.626875 0.0687672 0.249754 -0.734794" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0647188 0.0222154 0.001" pos="0.0510006 -0.629888 0.805659" quat="0.939818 -0.0819668 -0.330404 0.0292599" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0778297 0.0257748 0.001" pos="-0.132249 -0.447586 0.671663" quat="0.766123 0.181471 -0.23473 0.570111" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0575253 0.0231009 0.001" pos="0.382818 -0.311432 0.657932" quat="0.752042 0.151161 0.451684 0.455594" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0442214 0.0177206 0.001" pos="-0.295691 -0.610033 0.433008" quat="0.512552 -0.195017 0.581239 0.601182" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0839451 0.034342 0.001" pos="0.423094 -0.336146 0.682275" quat="0.893494 -0.210909 0.152796 0.36584" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0600895 0.0220128 0.001" pos="-0.0427488 -0.699583 0.833431" quat="0.564341 -0.432963 0.0598914 -0.700339" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0504096 0.0197104 0.001" pos="-0.33324 -0.577042 0.527967" quat="0.35981 0.142864 -0.464598 0.796414" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0655429 0.0228036 0.001" pos="0.425602 -0.436571 0.75327" quat="0.941385 0.00368686 -0.111833 -0.318236" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0788721 0.0289106 0.001" pos="0.211892 -0.414381 0.878377" quat="0.794611 0.193215 -0.0916698 0.568207" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0581903 0.0255041 0.001" pos="0.443218 -0.399237 0.702918" quat="0.909894 -0.362193 0.0680153 -0.190481" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0845349 0.0328147 0.001" pos="-0.173844 -0.538002 0.665229" quat="0.160564 -0.476286 -0.0592185 -0.862475" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0541493 0.0192597 0.001" pos="-0.168098 -0.571945 0.686724" quat="0.678193 -0.293902 -0.176461 -0.650029" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0778318 0.0287668 0.001" pos="-0.0342257 -0.346446 0.712811" quat="0.510929 -0.504358 -0.127004 -0.68443" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0447376 0.0199459 0.001" pos="-0.16877 -0.446112 0.611376" quat="0.245467 -0.125432 0.236058 0.93182" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.108671 0.036292 0.001" pos="0.0157875 -0.766627 0.77745" quat="0.597695 -0.108694 -0.223454 -0.762243" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0444729 0.0189113 0.001" pos="0.141039 -0.90277 0.602295" quat="0.538145 0.175787 -0.192379 -0.801554" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.09898 0.0314524 0.001" pos="0.310703 -0.371073 0.845083" quat="0.076437 0.472414 -0.046813 0.876807" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0559745 0.0186144 0.001" pos="0.201827 -0.841195 0.553938" quat="0.919392 0.152382 0.340056 -0.125937" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.08712 0.02749 0.001" pos="-0.148564 -0.628923 0.777717" quat="-0.03295 -0.131269 -0.418382 0.898131" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.062937 0.0224128 0.001" pos="-0.0200558 -0.284185 0.580162" quat="0.945867 0.226491 0.0353465 0.229755" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0720673 0.0300225 0.001" pos="-0.0735063 -0.525739 0.710519" quat="0.934519 -0.204229 -0.279992 -0.081047" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0680526 0.02759 0.001" pos="0.0489925 -0.908893 0.58241" quat="0.44285 0.298737 0.105886 -0.838706" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104641 0.0435388 0.001" pos="0.1755 -0.388789 0.903014" quat="0.661002 0.198115 -0.102862 0.716412" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0541377 0.0193057 0.001" pos="-0.132643 -0.522952 0.692836" quat="0.788112 -0.333192 -0.464316 -0.228634" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.087367 0.0377501 0.001" pos="-0.308543 -0.728428 0.449733" quat="0.598402 0.0325303 0.20744 -0.773192" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0665478 0.0265871 0.001" pos="0.0153188 -0.230959 0.645219" quat="0.787522 0.451096 0.163982 0.386564" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0884185 0.0299724 0.001" pos="0.127063 -0.947449 0.61874" quat="0.55261 -0.0602954 0.0018846 -0.831254" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0650765 0.0281462 0.001" pos="-0.106842 -0.690505 0.809098" quat="0.374418 -0.0777268 0.115497 -0.91675" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0582361 0.0181297 0.001" pos="0.250474 -0.520198 0.858876" quat="0.97149 0.170718 -0.0690523 -0.149311" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.115714 0.0387102 0.001" pos="-0.205237 -0.272131 0.497243" quat="-0.0969924 -0.340716 -0.481853 0.80145" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.050954 0.0178627 0.001" pos="0.0539234 -0.747631 0.825339" quat="0.661511 -0.104244 0.029454 -0.74207" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0631891 0.0239864 0.001" pos="-0.342403 -0.555341 0.524114" quat="0.350698 0.239809 0.00990713 0.90521" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0519826 0.0159954 0.001" pos="-0.00521639 -0.604009 0.840236" quat="0.731951 0.520288 -0.137196 0.418002" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0668214 0.0202638 0.001" pos="-0.201136 -0.461785 0.665176" quat="0.405617 0.0112782 0.00202745 0.913971" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.114487 0.0401679 0.001" pos="-0.187274 -0.400812 0.680586" quat="0.508673 0.287883 0.298293 0.754583" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.107737 0.036715 0.001" pos="-0.111702 -0.350454 0.602774" quat="0.639393 -0.339083 -0.0407201 0.68887" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11152 0.0393835 0.001" pos="0.0384615 -0.639008 0.888803" quat="0.882362 -0.210263 -0.406823 -0.108265" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0657699 0.0292818 0.001" pos="-0.334863 -0.668086 0.469985" quat="0.424757 -0.171952 0.580889 -0.672742" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0939137 0.0328323 0.001" pos="0.113776 -0.286015 0.824616" quat="0.365341 0.184898 -0.261227 0.874128" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.045154 0.0199943 0.001" pos="0.0107838 -0.692748 0.847659" quat="0.125061 -0.282039 -0.0958977 -0.946371" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0856465 0.0339132 0.001" pos="-0.114202 -0.229896 0.52175" quat="0.507916 -0.349253 0.0981447 0.781288" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0674146 0.0231817 0.001" pos="-0.101861 -0.697441 0.813924" quat="0.408364 -0.135237 0.150201 -0.890162" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0402365 0.0168978 0.001" pos="-0.313434 -0.646096 0.50098" quat="0.373346 -0.125134 0.098995 -0.913868" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.110724 0.0386005 0.001" pos="-0.215134 -0.406285 0.581245" quat="0.254997 -0.229919 -0.0181174 0.939034" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.107584 0.0414275 0.001" pos="0.12326 -0.582287 0.839884" quat="0.809539 -0.337034 -0.313399 0.364465" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.124703 0.05 0.001" pos="-0.168043 -0.532373 0.756736" quat="0.42564 -0.356235 -0.309054 -0.772278" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.1122 0.0447661 0.001" pos="0.235202 -0.309022 0.775506" quat="0.834133 0.26242 0.280281 0.395981" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0426347 0.017226 0.001" pos="0.0111375 -0.673955 0.840214" quat="0.153995 0.289759 -0.296655 0.89684" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.119061 0.05 0.001" pos="0.0294855 -0.283972 0.7748" quat="0.14218 0.1032 0.170156 0.96963" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.107526 0.0476822 0.001" pos="-0.0552158 -0.385424 0.58907" quat="0.833787 -0.134613 0.0636578 0.531626" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0708862 0.0277357 0.001" pos="0.247428 -0.830208 0.631881" quat="0.850758 -0.497048 -0.164075 0.0472599" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.100331 0.0400304 0.001" pos="-0.0280652 -0.892644 0.631736" quat="0.137862 0.0227057 0.0260187 -0.989849" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0915976 0.0380113 0.001" pos="0.128559 -0.587919 0.867243" quat="0.498983 -0.0761172 -0.0342353 -0.862583" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0578768 0.018875 0.001" pos="0.0715868 -0.28681 0.586465" quat="0.85137 0.522843 0.0411263 0.0106283" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0580068 0.0193514 0.001" pos="0.151776 -0.362709 0.75861" quat="0.583357 -0.231232 -0.0270188 0.778137" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0641269 0.0239721 0.001" pos="0.218178 -0.566969 0.855577" quat="0.849472 0.111695 -0.0918587 -0.507429" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0578661 0.0218643 0.001" pos="0.167491 -0.868705 0.542186" quat="0.767307 0.225579 0.380393 -0.464387" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0492526 0.0175612 0.001" pos="0.402341 -0.341602 0.712688" quat="0.871356 -0.172357 0.150673 0.43397" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.104179 0.0387729 0.001" pos="-0.143812 -0.360894 0.559005" quat="0.620105 -0.413938 -0.0423528 0.66508" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.074669 0.0244539 0.001" pos="-0.303943 -0.640852 0.602422" quat="0.154435 0.384545 0.0655214 0.907735" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0961279 0.0370195 0.001" pos="0.265953 -0.285312 0.721732" quat="0.929108 -0.0613989 0.191285 0.31048" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0570281 0.0253513 0.001" pos="-0.0667256 -0.454203 0.707721" quat="0.928229 -0.0159893 -0.370986 0.022449" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0845741 0.0262971 0.001" pos="-0.202863 -0.48201 0.709518" quat="0.0336846 -0.286464 0.368332 -0.883819" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0855693 0.0353882 0.001" pos="0.0266049 -0.836602 0.723669" quat="0.700871 -0.114185 0.331498 -0.621169" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0443938 0.0188326 0.001" pos="-0.350359 -0.608793 0.481535" quat="0.275293 -0.0697338 -0.414548 0.864581" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0687154 0.0276532 0.001" pos="-0.264548 -0.60348 0.414483" quat="0.102361 -0.570386 -0.0691162 0.812038" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.117231 0.0429881 0.001" pos="-0.124169 -0.699194 0.745461" quat="0.214697 -0.0432398 0.0943802 -0.971148" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.084985 0.0266408 0.001" pos="-0.0972686 -0.600134 0.694681" quat="0.810368 -0.257429 -0.116281 -0.513334" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.048501 0.0206889 0.001" pos="0.115461 -0.375985 0.806311" quat="0.292295 -0.0430356 -0.0799443 0.952009" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.090429 0.0328657 0.001" pos="0.183917 -0.904836 0.527442" quat="0.78437 -0.0726269 0.517762 -0.333783" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.115351 0.0417291 0.001" pos="0.0657987 -0.553104 0.80196" quat="0.77254 -0.110827 -0.335652 0.527482" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0769424 0.0306394 0.001" pos="0.454402 -0.364572 0.654252" quat="0.937288 -0.219716 0.254086 0.0930385" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0441178 0.015887 0.001" pos="-0.301238 -0.686049 0.517931" quat="-0.0103481 0.261985 -0.32863 -0.907336" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0967383 0.0412647 0.001" pos="0.176077 -0.904049 0.674489" quat="0.912618 -0.281373 -0.114885 -0.27342" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0458561 0.01562 0.001" pos="-0.0626067 -0.266839 0.583706" quat="0.80867 0.314097 0.103518 0.486497" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.105776 0.0344736 0.001" pos="0.116049 -0.727575 0.828316" quat="0.860641 -0.244081 -0.157334 -0.418291" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0547745 0.0213697 0.001" pos="-0.310413 -0.545171 0.481443" quat="0.520566 -0.0720427 0.0282372 0.850308" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0497281 0.0153543 0.001" pos="0.102613 -0.912816 0.603952" quat="0.751586 0.297409 0.119179 -0.576596" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.100882 0.0439345 0.001" pos="0.20844 -0.343344 0.724484" quat="0.785483 -0.250476 0.0177678 0.565652" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0496982 0.0191868 0.001" pos="0.0229638 -0.371643 0.69558" quat="0.287165 -0.505504 -0.112884 -0.805766" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0609736 0.0243661 0.001" pos="0.151693 -0.918793 0.660087" quat="0.458826 -0.365995 0.0172478 -0.809462" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0585618 0.0247634 0.001" pos="-0.0985933 -0.563816 0.70142" quat="0.907606 -0.0153067 -0.277753 -0.314437" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0650339 0.0228059 0.001" pos="-0.0176429 -0.277038 0.599789" quat="0.973009 -0.0684651 -0.114673 0.188189" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0693211 0.0212867 0.001" pos="0.363688 -0.375132 0.778627" quat="0.463104 0.517593 -0.458672 0.554303" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.104603 0.0335411 0.001" pos="0.113428 -0.243986 0.61875" quat="0.849928 -0.120311 0.112742 0.500437" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0821511 0.0277325 0.001" pos="0.196213 -0.870079 0.52768" quat="0.791021 0.338003 0.326191 -0.39197" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0727747 0.0221705 0.001" pos="0.135294 -0.933605 0.629635" quat="0.551056 -0.0772717 -0.0919382 -0.82578" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.094196 0.0411226 0.001" pos="0.450693 -0.421748 0.654397" quat="0.984951 -0.0202784 0.119204 -0.123497" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0497047 0.0197346 0.001" pos="0.415125 -0.382486 0.702089" quat="0.955607 -0.210602 0.161294 0.128245" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0479509 0.0164691 0.001" pos="0.240265 -0.501741 0.834068" quat="0.936627 0.339077 -0.0750136 -0.0461407" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.121282 0.0450355 0.001" pos="0.155888 -0.630342 0.867331" quat="0.619143 -0.154241 0.103859 -0.762945" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.109851 0.0376106 0.001" pos="0.387114 -0.269993 0.634058" quat="0.701699 -0.287366 0.0878481 0.646005" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0881029 0.0359965 0.001" pos="0.35196 -0.331557 0.79635" quat="0.281978 0.54117 -0.0813704 0.788037" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.116032 0.0495858 0.001" pos="0.142947 -0.933316 0.71272" quat="0.618432 -0.150775 -0.468742 -0.612446" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.11205 0.0421407 0.001" pos="-0.0607312 -0.589936 0.742633" quat="0.233667 0.14773 0.441566 0.853578" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.107755 0.03866 0.001" pos="0.190037 -0.910298 0.507849" quat="0.787558 -0.102346 0.537992 -0.282564" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0894497 0.0282605 0.001" pos="0.119579 -0.268456 0.617541" quat="0.879437 0.16508 0.275667 0.351207" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.074053 -0.348564 0.3" quat="0.976391 0 0 -0.216012" material="board"/>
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
    <body name="avocado" pos="0.035947 -0.388564 0.568854" quat="0.99772 0.0214996 -0.063972 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0222453 0.0222453 0.030131" pos="0 0 -0.00199917" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0204677 0.0204677 0.0295011" pos="0 0 0.00262905" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0301302 0.00089674 -0.00163291 0.0618759" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00089674 -0.00163291 0.0618759 0.00358696 -0.00653163 0.0936217" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00358696 -0.00653163 0.0936217 0.00807066 -0.0146962 0.125367" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0234494 -0.081924 0.61171" xyaxes="-0.999956 0.00935525 0 -0.0016433 -0.175648 0.984452" fovy="69.4"/>
  </worldbody>
</mujoco>
