<mujoco model="hard-v1-180">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307397" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307397 0.0958186 -0.508405 0.496829" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0958186 -0.508405 0.496829 0.214522 -0.498298 0.584259" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.214522 -0.498298 0.584259 0.259241 -0.455308 0.682907" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.214522 -0.498298 0.584259 0.266676 -0.4834 0.677468" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0958186 -0.508405 0.496829 0.23716 -0.499649 0.569225" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.23716 -0.499649 0.569225 0.346766 -0.446844 0.584042" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.23716 -0.499649 0.569225 0.348047 -0.448232 0.583086" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.23716 -0.499649 0.569225 0.295051 -0.454291 0.672809" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0958186 -0.508405 0.496829 0.198826 -0.473685 0.585762" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.198826 -0.473685 0.585762 0.251264 -0.478709 0.657689" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.198826 -0.473685 0.585762 0.243333 -0.433553 0.671732" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.198826 -0.473685 0.585762 0.298097 -0.449777 0.604096" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.307397 -0.0236213 -0.498258 0.452672" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0236213 -0.498258 0.452672 -0.0579891 -0.507568 0.548145" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0579891 -0.507568 0.548145 -0.0638076 -0.514026 0.610876" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0579891 -0.507568 0.548145 -0.0843899 -0.468546 0.596905" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0579891 -0.507568 0.548145 -0.0834676 -0.52353 0.611448" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0236213 -0.498258 0.452672 -0.00725513 -0.466334 0.547589" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.00725513 -0.466334 0.547589 0.00473984 -0.416491 0.592037" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.00725513 -0.466334 0.547589 0.0168348 -0.458576 0.621568" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.00725513 -0.466334 0.547589 -0.00519621 -0.470775 0.608493" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0236213 -0.498258 0.452672 -0.0864721 -0.440968 0.532801" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0864721 -0.440968 0.532801 -0.151022 -0.386083 0.553457" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0864721 -0.440968 0.532801 -0.0992009 -0.415746 0.613632" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.307397 -0.0107675 -0.658327 0.505539" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0107675 -0.658327 0.505539 0.0131087 -0.804916 0.624241" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0131087 -0.804916 0.624241 -0.0390445 -0.88637 0.722322" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0131087 -0.804916 0.624241 -0.0278038 -0.91556 0.691235" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0107675 -0.658327 0.505539 0.00805238 -0.702431 0.658901" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.00805238 -0.702431 0.658901 -0.00701277 -0.710407 0.760325" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.00805238 -0.702431 0.658901 0.0583801 -0.748239 0.730894" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.01 -0.5 0.307397 0.00994543 -0.347179 0.679409" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0644609 0.020618 0.001" pos="-0.059591 -0.525008 0.596661" quat="0.366969 -0.170825 0.130792 -0.905012" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103408 0.0383585 0.001" pos="0.250163 -0.374798 0.714451" quat="0.696359 0.102139 -0.246476 0.666259" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0857755 0.0280592 0.001" pos="0.363615 -0.522428 0.681584" quat="0.882768 -0.313291 -0.000565163 -0.350099" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117308 0.05 0.001" pos="-0.131999 -0.465605 0.645905" quat="0.0839692 0.117272 -0.460513 0.875856" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0717858 0.0244972 0.001" pos="-0.119546 -0.331736 0.605877" quat="0.618616 0.00996046 0.0847991 0.78104" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0864586 0.0267636 0.001" pos="-0.108023 -0.708785 0.769713" quat="0.00512904 0.0467244 0.0615586 0.996996" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.103518 0.0316887 0.001" pos="-0.042314 -0.49016 0.705574" quat="0.7854 -0.246282 -0.498309 -0.27236" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0595631 0.0194047 0.001" pos="0.377224 -0.47069 0.526758" quat="0.792607 -0.440433 0.410141 0.0978628" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0895377 0.0343729 0.001" pos="0.359753 -0.419746 0.491547" quat="0.796562 -0.218613 0.437437 0.355452" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0895473 0.0359366 0.001" pos="0.394368 -0.439109 0.643899" quat="0.984522 0.0755191 0.145238 0.0626109" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.07994 0.0342783 0.001" pos="0.407903 -0.485537 0.63438" quat="0.722786 -0.598215 -0.104752 -0.329766" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0501433 0.0179788 0.001" pos="0.344787 -0.447272 0.523168" quat="0.816615 -0.22996 0.458973 0.263823" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0895153 0.0343436 0.001" pos="0.210027 -0.414246 0.701988" quat="0.330564 0.249332 -0.171207 0.894007" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0520717 0.0232605 0.001" pos="0.00883939 -0.914004 0.760296" quat="0.868013 -0.321735 -0.209395 -0.31495" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0697389 0.0299131 0.001" pos="0.256204 -0.527239 0.690035" quat="0.487668 -0.441682 -0.131718 -0.74145" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.114752 0.0491545 0.001" pos="0.0805356 -0.567801 0.633374" quat="0.834902 0.253398 -0.241519 -0.424731" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0803424 0.0320243 0.001" pos="-0.0777268 -0.935962 0.618658" quat="0.384161 0.18918 0.345978 -0.834824" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108545 0.0400184 0.001" pos="-0.131003 -0.619756 0.557292" quat="0.470703 0.165744 -0.14448 -0.854455" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0676751 0.0247223 0.001" pos="-0.057679 -0.652794 0.688938" quat="0.312965 0.134645 0.113738 0.933267" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0969658 0.0349789 0.001" pos="-0.0198706 -0.92276 0.802687" quat="0.650848 -0.3344 -0.584915 -0.349924" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0894923 0.0330857 0.001" pos="0.432642 -0.504621 0.569701" quat="0.953397 -0.0442081 0.0852396 -0.286031" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.118679 0.0442632 0.001" pos="-0.0263275 -0.459646 0.705216" quat="0.0510209 -0.629625 0.093474 -0.769566" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0667515 0.0202136 0.001" pos="0.415121 -0.494284 0.589375" quat="0.861639 0.411568 -0.163335 -0.248015" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0674025 0.0203977 0.001" pos="0.209006 -0.399894 0.637683" quat="0.561078 0.14262 0.14286 0.802772" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0707747 0.0255262 0.001" pos="-0.019466 -0.952134 0.618438" quat="0.694986 0.0554226 0.416748 -0.583304" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111088 0.0354743 0.001" pos="0.136944 -0.666735 0.677074" quat="0.900564 0.392522 0.0688081 0.173713" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.122905 0.0401208 0.001" pos="0.383028 -0.39657 0.690086" quat="0.822609 0.167511 -0.411086 0.355334" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.112612 0.0487636 0.001" pos="-0.0560724 -0.349041 0.564821" quat="0.714533 -0.311024 -0.102616 0.618204" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.107246 0.0412446 0.001" pos="0.365395 -0.513077 0.701296" quat="0.77592 -0.576307 0.083293 -0.242652" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0813138 0.0311105 0.001" pos="0.326529 -0.368243 0.646759" quat="0.77477 0.217558 -0.122777 0.580797" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0800812 0.0343314 0.001" pos="0.226533 -0.491245 0.743347" quat="0.613818 -0.213132 -0.428791 -0.627647" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.107657 0.0441446 0.001" pos="0.425858 -0.511453 0.528864" quat="0.87619 0.344043 0.123555 -0.3141" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0627968 0.0240152 0.001" pos="0.242593 -0.418088 0.583255" quat="0.767666 -0.205937 -0.0144371 0.606688" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0786856 0.0328853 0.001" pos="0.292597 -0.51681 0.742539" quat="0.626583 -0.307083 -0.268476 -0.664089" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0659946 0.0226866 0.001" pos="0.304572 -0.552966 0.692847" quat="0.832585 -0.209585 0.00818533 -0.51265" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0575347 0.0178932 0.001" pos="-0.0799059 -0.940288 0.650933" quat="0.345128 0.0740517 0.568391 -0.743192" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.124387 0.05 0.001" pos="0.102033 -0.920696 0.695806" quat="0.915273 0.166681 -0.246668 -0.271382" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0568398 0.0255626 0.001" pos="0.261274 -0.425277 0.567641" quat="0.782143 0.0357038 0.166838 0.599285" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0922053 0.0352509 0.001" pos="0.0862888 -0.823508 0.666092" quat="0.832247 0.0474045 0.223131 -0.505301" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.124257 0.0443258 0.001" pos="0.115217 -0.44327 0.66882" quat="0.922036 -0.22353 -0.275173 -0.155449" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.102553 0.044882 0.001" pos="0.0963543 -0.661544 0.764659" quat="0.952313 -0.0671252 -0.232244 0.186163" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0838668 0.0296001 0.001" pos="0.0190261 -0.738011 0.821012" quat="0.0863636 0.541771 -0.0376674 0.835228" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.105462 0.0382441 0.001" pos="-0.256229 -0.430855 0.52942" quat="0.158068 0.105133 -0.075146 -0.978936" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0457973 0.0187931 0.001" pos="-0.022015 -0.555611 0.613493" quat="0.894014 0.188239 -0.206467 -0.350251" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.119348 0.05 0.001" pos="-0.0697276 -0.361639 0.52612" quat="0.494635 -0.512288 -0.301364 0.634096" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124611 0.0401559 0.001" pos="0.042158 -0.994075 0.714327" quat="0.787975 -0.382878 0.194972 -0.441005" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0806609 0.032853 0.001" pos="-0.0770586 -0.851406 0.59981" quat="0.186993 0.160141 0.141001 -0.958909" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0684388 0.0239074 0.001" pos="0.317774 -0.416914 0.593631" quat="0.85356 0.277579 0.304385 0.318959" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0918762 0.0345039 0.001" pos="0.369588 -0.388789 0.500334" quat="0.79584 -0.0418602 0.467115 0.383" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0428546 0.0157239 0.001" pos="0.343268 -0.403673 0.610116" quat="0.730405 0.230396 -0.131614 0.629368" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0963121 0.0381676 0.001" pos="0.357755 -0.413864 0.486637" quat="0.780227 -0.252749 0.410205 0.398869" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0650658 0.0212732 0.001" pos="0.255545 -0.388773 0.695103" quat="0.505672 -0.0336015 -0.340483 0.791984" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0928338 0.0291274 0.001" pos="0.33602 -0.479868 0.66099" quat="0.982291 0.00665213 -0.0197196 -0.186203" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0710953 0.0286461 0.001" pos="-0.161245 -0.442918 0.568063" quat="0.157846 -0.167174 0.0213186 0.972976" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0660786 0.0253266 0.001" pos="-0.118295 -0.894534 0.707272" quat="0.0387777 0.0988543 -0.122254 -0.986802" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.110216 0.0418436 0.001" pos="0.203217 -0.393459 0.730048" quat="0.39186 0.340965 0.0970569 0.848981" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0907797 0.029826 0.001" pos="-0.129408 -0.282535 0.553467" quat="0.760145 -0.156016 -0.126872 0.617852" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0930234 0.036977 0.001" pos="-0.019797 -0.368342 0.627162" quat="0.630024 0.195023 -0.024121 0.751302" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0978941 0.0406165 0.001" pos="-0.00200636 -0.429254 0.658763" quat="0.922733 -0.0193647 -0.3273 0.202643" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.108666 0.0361705 0.001" pos="-0.127022 -0.867733 0.647564" quat="0.0622309 0.0220621 -0.00258202 -0.997815" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0531855 0.0205284 0.001" pos="-0.0384209 -0.424053 0.630036" quat="0.278291 0.270336 0.0557591 0.91998" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0730787 0.0303521 0.001" pos="-0.0691751 -0.651476 0.762271" quat="0.343988 -0.127872 -0.553534 0.74761" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.10047 0.035931 0.001" pos="-0.127692 -0.902358 0.741113" quat="0.0797243 0.22717 -0.19519 0.950757" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0679043 0.0226086 0.001" pos="0.307677 -0.417031 0.656211" quat="0.851461 -0.230338 -0.0409736 0.469339" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0673176 0.0276696 0.001" pos="-0.0212633 -0.921145 0.773102" quat="0.4476 -0.582565 -0.375767 -0.564864" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0596913 0.025393 0.001" pos="0.193514 -0.461706 0.711335" quat="0.362509 -0.332665 -0.450283 -0.745095" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0959177 0.0420921 0.001" pos="0.0917949 -0.749862 0.773664" quat="0.940383 -0.208491 -0.139131 -0.229902" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0456758 0.0167305 0.001" pos="0.362749 -0.426995 0.53151" quat="0.825812 0.0129811 0.519389 0.219322" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0996847 0.0433065 0.001" pos="0.368883 -0.451207 0.656664" quat="0.995876 0.0137314 0.0844205 0.030249" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0590733 0.0207188 0.001" pos="0.0395511 -0.913302 0.702459" quat="0.855492 0.348722 -0.347587 -0.160344" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0605718 0.0190105 0.001" pos="0.333754 -0.451835 0.67079" quat="0.99599 0.0316162 0.0811447 0.0204924" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0579697 0.0256926 0.001" pos="0.298639 -0.423097 0.528203" quat="0.649604 -0.416652 0.0974172 0.628431" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0677037 0.0217999 0.001" pos="-0.144096 -0.319646 0.508807" quat="0.698818 0.15569 0.484794 0.502384" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0810306 0.0273865 0.001" pos="-0.024052 -0.954955 0.608462" quat="0.434428 0.517819 -0.112354 -0.728363" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0535421 0.0215098 0.001" pos="-0.0364378 -0.56693 0.627754" quat="0.900125 0.0138284 -0.227986 -0.370952" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0854541 0.0343672 0.001" pos="0.0398409 -0.921661 0.648352" quat="0.806121 -0.261524 0.208229 -0.488277" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0644734 0.0198239 0.001" pos="0.204889 -0.4717 0.718536" quat="0.11589 0.474194 -0.124205 0.863876" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0528319 0.0192794 0.001" pos="-0.0772148 -0.894672 0.650782" quat="0.105524 0.148825 -0.137781 -0.973515" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0853552 0.0352541 0.001" pos="0.428322 -0.500967 0.561896" quat="0.931333 -0.197372 0.172104 -0.25307" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.100106 0.0369779 0.001" pos="0.0170199 -0.836937 0.677581" quat="0.627783 0.208314 -0.142433 -0.736347" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0486734 0.0150366 0.001" pos="-0.0405392 -0.458461 0.624837" quat="0.798172 0.195452 -0.100458 0.560917" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0492982 0.0217002 0.001" pos="-0.0778034 -0.360947 0.591376" quat="0.772778 -0.204655 -0.154333 0.580613" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.101269 0.0339658 0.001" pos="-0.0993678 -0.876326 0.599657" quat="0.187053 0.183738 0.0795744 -0.961727" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106846 0.0386943 0.001" pos="-0.249624 -0.423432 0.502257" quat="0.188953 0.14551 0.348717 -0.906377" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.097233 0.0417935 0.001" pos="0.0901139 -0.678927 0.806926" quat="0.888557 -0.378376 -0.254676 0.0493822" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.099135 0.0387091 0.001" pos="0.371496 -0.369016 0.504305" quat="0.665682 -0.406451 0.154442 0.606476" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117015 0.0441085 0.001" pos="0.364526 -0.444862 0.687045" quat="0.851309 -0.184585 -0.491005 0.0107499" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.101548 0.0321828 0.001" pos="0.0720175 -0.639272 0.807348" quat="0.907277 0.123263 -0.178597 0.360219" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0562273 0.022301 0.001" pos="-0.0534981 -0.396634 0.627918" quat="0.150279 0.261913 -0.0147307 0.953206" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0600007 0.0209253 0.001" pos="0.307648 -0.5103 0.720254" quat="0.766163 -0.0412586 -0.396734 -0.50388" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.119137 0.0487834 0.001" pos="0.422488 -0.464725 0.639484" quat="0.977139 -0.186109 0.102402 -0.00874293" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0994747 0.0317594 0.001" pos="0.0943214 -0.685849 0.807577" quat="0.915483 0.323258 -0.163663 0.174956" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0770338 0.0271205 0.001" pos="-0.172495 -0.453953 0.574661" quat="-0.018603 -0.144909 -0.643559 0.751324" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.109443 0.038156 0.001" pos="-0.217504 -0.354969 0.452968" quat="-0.217256 -0.430907 -0.607982 0.630458" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0407128 0.0151819 0.001" pos="0.295681 -0.45417 0.639637" quat="0.918034 0.202585 0.191575 0.281908" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.100105 0.036658 0.001" pos="-0.0151597 -1.00689 0.622333" quat="0.619037 0.414387 0.0376162 -0.666079" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0662483 0.0291958 0.001" pos="0.376657 -0.416435 0.51407" quat="0.761979 -0.310157 0.388233 0.415289" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.088562 0.0329064 0.001" pos="0.355412 -0.347344 0.557573" quat="0.735722 0.0519121 0.218376 0.639007" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.118913 0.0478295 0.001" pos="0.329917 -0.374203 0.642856" quat="0.861233 0.268486 0.157478 0.401739" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0728123 0.0305318 0.001" pos="0.23821 -0.408055 0.707084" quat="0.586099 0.297344 -0.116756 0.744609" material="leaf"/>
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
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0198143 -0.375739 0.574234" quat="0.994721 -0.0922257 0.0449952 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190638 0.0190638 0.0280591" pos="0 0 -0.00340127" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0164169 0.0164169 0.0269875" pos="0 0 0.00447291" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0294604 -0.00216452 0.000984351 0.0554126" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00216452 0.000984351 0.0554126 -0.00865809 0.00393741 0.0813647" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00865809 0.00393741 0.0813647 -0.0194807 0.00885916 0.107317" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00144596 0.0224527 0.577278" xyaxes="-0.998578 -0.0533159 0 0.000406993 -0.00762276 0.999971" fovy="69.4"/>
  </worldbody>
</mujoco>
