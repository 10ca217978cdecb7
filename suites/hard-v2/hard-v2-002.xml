<mujoco model="hard-v2-002">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314356" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314356 0.103539 -0.638946 0.495008" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.103539 -0.638946 0.495008 0.233796 -0.698646 0.536968" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.233796 -0.698646 0.536968 0.301703 -0.764157 0.547551" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.233796 -0.698646 0.536968 0.327106 -0.763062 0.539195" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.233796 -0.698646 0.536968 0.329213 -0.768954 0.530259" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.103539 -0.638946 0.495008 0.200703 -0.631325 0.626142" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.200703 -0.631325 0.626142 0.278499 -0.593643 0.690538" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.200703 -0.631325 0.626142 0.278177 -0.596502 0.689929" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.103539 -0.638946 0.495008 0.178767 -0.770553 0.538669" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.178767 -0.770553 0.538669 0.19396 -0.856696 0.598364" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.178767 -0.770553 0.538669 0.237878 -0.822021 0.634774" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.178767 -0.770553 0.538669 0.248393 -0.822901 0.621348" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.314356 0.0988546 -0.490336 0.584963" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0988546 -0.490336 0.584963 0.233495 -0.480845 0.695762" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.233495 -0.480845 0.695762 0.360977 -0.484551 0.737075" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.233495 -0.480845 0.695762 0.345359 -0.415129 0.73759" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.233495 -0.480845 0.695762 0.285593 -0.489917 0.798314" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0988546 -0.490336 0.584963 0.245404 -0.52868 0.73955" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.245404 -0.52868 0.73955 0.318031 -0.600686 0.844916" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.245404 -0.52868 0.73955 0.312876 -0.474781 0.838592" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.245404 -0.52868 0.73955 0.304713 -0.530944 0.886324" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0988546 -0.490336 0.584963 0.0678893 -0.430766 0.796939" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0678893 -0.430766 0.796939 0.0905206 -0.405464 0.848239" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0678893 -0.430766 0.796939 0.0555554 -0.396477 0.837513" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.314356 -0.0682329 -0.411747 0.563341" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.0682329 -0.411747 0.563341 -0.0601403 -0.330734 0.619927" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="-0.0682329 -0.411747 0.563341 -0.173841 -0.37876 0.688952" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.173841 -0.37876 0.688952 -0.192513 -0.363055 0.70381" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.173841 -0.37876 0.688952 -0.186153 -0.373597 0.742963" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.173841 -0.37876 0.688952 -0.235062 -0.389149 0.753012" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.314356 -0.0428375 -0.608363 0.494784" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0428375 -0.608363 0.494784 -0.0507177 -0.685936 0.60683" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0507177 -0.685936 0.60683 -0.0136061 -0.738394 0.690225" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0507177 -0.685936 0.60683 -0.0357121 -0.760867 0.667148" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0507177 -0.685936 0.60683 -0.0997492 -0.732964 0.66221" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="-0.0428375 -0.608363 0.494784 -0.0255005 -0.620347 0.647694" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0255005 -0.620347 0.647694 -0.0343342 -0.580842 0.756478" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0255005 -0.620347 0.647694 -0.0525354 -0.584882 0.743949" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0255005 -0.620347 0.647694 0.0135088 -0.601738 0.749037" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0428375 -0.608363 0.494784 -0.0930512 -0.577011 0.652444" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0930512 -0.577011 0.652444 -0.0852317 -0.55997 0.771081" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0930512 -0.577011 0.652444 -0.108149 -0.59013 0.758675" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.0869917 -0.467514 0.666171 -0.00403356 -0.394959 0.632485" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0543008 0.0238961 0.001" pos="-0.0287347 -0.299773 0.570808" quat="0.845839 -0.153852 0.232742 0.454661" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0921403 0.0408731 0.001" pos="0.206056 -0.444161 0.841468" quat="0.341834 0.29554 -0.295469 0.841726" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0517811 0.0189388 0.001" pos="0.383437 -0.426453 0.730328" quat="0.865435 -0.0230436 0.0145864 0.500278" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.110071 0.0466433 0.001" pos="-0.0932308 -0.673333 0.809886" quat="0.483306 -0.164358 -0.264088 -0.818327" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.069284 0.026451 0.001" pos="-0.30677 -0.363208 0.718393" quat="0.0683283 -0.248409 -0.36815 0.893359" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0671363 0.0285314 0.001" pos="0.281455 -0.569186 0.819425" quat="0.613048 -0.314611 0.153808 -0.708192" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102506 0.0316191 0.001" pos="-0.128823 -0.521505 0.732668" quat="0.300536 0.00126092 0.0289834 0.953329" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0734676 0.0299754 0.001" pos="0.322588 -0.828511 0.610104" quat="0.953646 0.263291 0.125985 -0.073244" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0809257 0.0363567 0.001" pos="0.204785 -0.842586 0.704489" quat="0.131914 -0.505267 -0.0195236 -0.852598" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0754047 0.0259098 0.001" pos="0.273751 -0.60851 0.914453" quat="0.50935 -0.299719 0.0679166 -0.803815" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0992596 0.0309087 0.001" pos="0.0524382 -0.507337 0.767561" quat="0.859665 -0.37509 -0.18454 0.293648" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0683532 0.0294412 0.001" pos="0.00685992 -0.619517 0.784519" quat="0.829051 -0.380314 -0.248422 -0.326072" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.124506 0.05 0.001" pos="-0.178736 -0.328183 0.852721" quat="0.533426 0.582787 -0.183171 0.585034" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.1146 0.0393292 0.001" pos="0.263291 -0.360258 0.837223" quat="0.549858 -0.214465 -0.375035 0.71485" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0577135 0.0185646 0.001" pos="0.402956 -0.437227 0.701222" quat="0.877465 0.136822 0.330751 0.319279" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0761038 0.0325866 0.001" pos="0.0423948 -0.801234 0.655368" quat="0.88576 -0.150918 0.27435 -0.342615" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.108604 0.0404432 0.001" pos="0.390939 -0.399439 0.781716" quat="0.907496 0.0395596 0.252935 0.33303" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.122568 0.05 0.001" pos="0.271143 -0.539915 0.942789" quat="0.375145 -0.503204 -0.168586 -0.76002" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0599367 0.0182048 0.001" pos="0.364327 -0.79603 0.595259" quat="0.854389 -0.135534 -0.387245 -0.31889" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0661163 0.0237676 0.001" pos="-0.0928946 -0.27187 0.57686" quat="0.478427 -0.266963 0.0591441 0.83447" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0592537 0.0224874 0.001" pos="0.328972 -0.589362 0.639954" quat="0.924397 0.219726 0.311698 0.007468" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.101177 0.0419954 0.001" pos="0.401954 -0.70319 0.565038" quat="0.961981 0.181639 -0.0838984 0.185908" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0906038 0.0274712 0.001" pos="0.0366757 -0.791205 0.604135" quat="0.863924 -0.35104 0.301261 -0.199116" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0919989 0.0409104 0.001" pos="0.316675 -0.518928 0.629955" quat="0.849639 -0.0808825 0.240447 0.462339" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0882157 0.0323146 0.001" pos="0.0178702 -0.831773 0.614662" quat="0.867309 -0.0856687 0.329057 -0.363533" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0823908 0.0271642 0.001" pos="0.293565 -0.580157 0.769533" quat="0.674715 -0.424573 0.279743 -0.535015" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10609 0.0422847 0.001" pos="0.286803 -0.816138 0.449321" quat="0.650971 0.337663 0.277322 -0.620736" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0842163 0.0283138 0.001" pos="0.42999 -0.457093 0.707251" quat="0.952285 0.140181 0.125155 -0.240496" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.092563 0.032031 0.001" pos="0.00314149 -0.64341 0.81264" quat="0.852764 -0.159421 -0.330855 -0.371367" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0799476 0.0312493 0.001" pos="0.266825 -0.616036 0.923385" quat="0.211755 -0.430706 -0.228726 -0.846957" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0690936 0.0300204 0.001" pos="0.281397 -0.817847 0.539029" quat="0.689594 0.0670379 -0.0769829 -0.716966" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0400798 0.015 0.001" pos="0.0386949 -0.731185 0.682019" quat="0.999191 -0.0124575 0.0207109 0.0321384" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.106252 0.0407914 0.001" pos="0.404484 -0.724573 0.461393" quat="0.89637 0.241978 0.368771 0.0444345" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0415495 0.015 0.001" pos="-0.0190414 -0.681696 0.698641" quat="0.727347 0.247315 -0.346403 0.538338" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0519435 0.0211264 0.001" pos="0.294695 -0.568773 0.77122" quat="0.909558 -0.0466648 -0.178539 -0.372357" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0699512 0.0237298 0.001" pos="0.360787 -0.723495 0.522151" quat="0.975998 -0.115722 0.117426 0.14229" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0879816 0.0367587 0.001" pos="-0.170487 -0.622762 0.731134" quat="0.330966 -0.0443354 -0.470623 -0.816707" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.120054 0.0465597 0.001" pos="-0.304463 -0.500526 0.722282" quat="0.476532 0.116523 0.0204518 -0.871161" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.069301 0.0258741 0.001" pos="0.277272 -0.648535 0.746518" quat="0.715895 -0.277678 -0.377231 -0.51777" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.108596 0.0416533 0.001" pos="0.326738 -0.839497 0.433069" quat="0.578835 0.427489 0.189187 -0.66814" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0906982 0.0280315 0.001" pos="0.237678 -0.665067 0.741338" quat="0.737122 -0.114695 -0.547245 -0.379498" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107712 0.0348461 0.001" pos="-0.137827 -0.632187 0.787468" quat="0.240305 -0.127179 -0.260008 -0.926539" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0722262 0.0237874 0.001" pos="0.302329 -0.645049 0.756856" quat="0.78422 -0.14696 -0.400278 -0.450754" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0939923 0.0407416 0.001" pos="0.0817771 -0.43396 0.936441" quat="0.784858 -0.0654985 -0.556078 -0.265491" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0721724 0.0238222 0.001" pos="0.311184 -0.447195 0.883932" quat="0.687546 -0.341166 -0.411205 0.491728" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0556192 0.0238681 0.001" pos="0.246028 -0.548372 0.719129" quat="0.570787 0.221263 -0.214908 0.760959" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116502 0.0402912 0.001" pos="-0.0126 -0.673783 0.771687" quat="0.897311 0.213796 -0.226982 -0.312415" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0450209 0.0202356 0.001" pos="-0.104776 -0.768032 0.616432" quat="0.454862 0.368551 -0.100008 -0.80453" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0624476 0.0218794 0.001" pos="0.330754 -0.667503 0.811323" quat="0.775267 0.0485082 0.202652 -0.596271" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0592624 0.0245382 0.001" pos="-0.151261 -0.584079 0.788428" quat="0.161502 -0.183191 -0.0187242 -0.96954" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.104971 0.0321816 0.001" pos="0.335333 -0.659085 0.609061" quat="0.966661 -0.0397776 0.18718 -0.170143" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109964 0.0427696 0.001" pos="-0.204015 -0.59867 0.738187" quat="0.0841069 -0.194601 0.152093 -0.965362" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109339 0.0369115 0.001" pos="-0.143493 -0.811038 0.688266" quat="0.231682 -0.140148 0.0960485 -0.95784" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.121198 0.0466945 0.001" pos="0.343347 -0.818306 0.421064" quat="0.750137 0.190745 0.468589 -0.425835" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.124039 0.03726 0.001" pos="0.406255 -0.403051 0.769561" quat="0.91792 -0.118858 0.195002 0.324453" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0534591 0.0216184 0.001" pos="0.38013 -0.730008 0.524305" quat="0.958272 0.16254 0.143633 0.186185" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.123995 0.0432431 0.001" pos="0.00757816 -0.840066 0.604633" quat="0.754576 0.254609 0.0315012 -0.603984" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0643311 0.019969 0.001" pos="0.0266861 -0.620837 0.777758" quat="0.883925 0.305183 -0.333859 -0.11865" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.050435 0.0178546 0.001" pos="0.249773 -0.559007 0.899154" quat="0.268891 -0.295637 -0.0937586 -0.911869" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.076739 0.0307023 0.001" pos="0.101594 -0.316676 0.827989" quat="0.748237 0.0222293 0.166573 0.641795" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0790263 0.0337232 0.001" pos="0.304831 -0.620926 0.8632" quat="0.690029 -0.337481 0.160693 -0.619794" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.120374 0.0403532 0.001" pos="0.388132 -0.650784 0.644215" quat="0.854514 0.454545 0.0370823 -0.248635" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0861367 0.0318695 0.001" pos="0.396473 -0.396279 0.751919" quat="0.848347 -0.098955 -0.16468 0.493351" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0946399 0.0361697 0.001" pos="0.37442 -0.452035 0.827999" quat="0.794022 0.189045 -0.493503 0.300409" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0873183 0.0335155 0.001" pos="0.312936 -0.676933 0.718778" quat="0.832556 -0.276409 -0.111411 -0.466944" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0941042 0.0420935 0.001" pos="-0.143351 -0.639883 0.667581" quat="0.333787 0.152254 -0.221975 0.9034" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0470997 0.0189732 0.001" pos="-0.129359 -0.645454 0.74705" quat="0.518268 -0.205474 0.245165 -0.793141" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0787365 0.0331822 0.001" pos="0.345193 -0.32668 0.711262" quat="0.5655 0.442285 0.56048 0.412863" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0426058 0.0160799 0.001" pos="0.332322 -0.506612 0.771196" quat="0.799908 -0.138033 -0.477306 -0.336562" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0529855 0.0185742 0.001" pos="0.361925 -0.741961 0.554795" quat="0.91652 0.373912 -0.0065155 0.141911" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.108286 0.0330698 0.001" pos="-0.00785968 -0.467195 0.768336" quat="0.882951 -0.194277 -0.137505 0.404655" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0991973 0.0433958 0.001" pos="-0.137459 -0.481707 0.738992" quat="0.576957 -0.0602889 -0.355959 0.732652" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0600315 0.0226674 0.001" pos="0.337476 -0.450801 0.767793" quat="0.899801 0.166469 0.292743 0.277395" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0445268 0.0194058 0.001" pos="0.270281 -0.596048 0.749446" quat="-0.00731833 -0.656447 0.0391698 -0.753319" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0623923 0.0187201 0.001" pos="0.275245 -0.469603 0.923183" quat="0.525115 0.184047 -0.168299 0.813668" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.120061 0.05 0.001" pos="-0.236653 -0.610978 0.74159" quat="0.0965871 0.0194254 -0.570424 -0.81542" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.124573 0.0484041 0.001" pos="-0.115445 -0.459464 0.800294" quat="0.666331 0.157679 -0.105988 0.721046" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0958764 0.0391821 0.001" pos="0.0648753 -0.615347 0.773752" quat="0.966409 0.0409419 -0.234604 -0.0966314" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0582113 0.0187486 0.001" pos="0.29227 -0.777727 0.637251" quat="0.930533 0.22184 -0.0252096 0.290275" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.121676 0.0488973 0.001" pos="-0.319453 -0.423223 0.657768" quat="0.104043 0.266916 -0.168828 -0.943095" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124805 0.05 0.001" pos="0.420095 -0.609058 0.874898" quat="0.907358 -0.298926 0.132129 -0.264361" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0492379 0.0205563 0.001" pos="0.161355 -0.814011 0.621267" quat="0.272261 -0.322213 -0.201252 -0.884054" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104796 0.0360895 0.001" pos="0.117566 -0.54733 0.727751" quat="0.953725 -0.166362 0.0420341 0.246913" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.101934 0.0351399 0.001" pos="-0.29663 -0.340728 0.669156" quat="0.142045 -0.227204 -0.198685 0.942722" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0456285 0.0203394 0.001" pos="-0.110613 -0.648499 0.751308" quat="0.672706 0.103591 -0.190377 -0.707454" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0539359 0.0165669 0.001" pos="0.0210294 -0.5877 0.722279" quat="0.954668 0.109322 -0.22858 0.156236" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0498447 0.0153138 0.001" pos="0.291203 -0.628887 0.776119" quat="0.726296 0.148214 0.0824196 -0.666134" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0696846 0.0284164 0.001" pos="0.347397 -0.83157 0.57705" quat="0.800227 0.00198298 -0.343552 -0.491533" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0921041 0.0364679 0.001" pos="0.101425 -0.893643 0.587958" quat="0.291667 0.0451325 -0.234016 -0.926353" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.067944 0.0284296 0.001" pos="0.267327 -0.887346 0.597211" quat="0.80091 0.253711 0.0543229 -0.539651" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100118 0.0420375 0.001" pos="0.305234 -0.379063 0.783654" quat="0.735713 0.106576 0.24335 0.623016" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.102194 0.0438793 0.001" pos="-0.192121 -0.520677 0.730172" quat="0.22237 0.119032 -0.0382216 0.966914" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.124226 0.0423769 0.001" pos="-0.0613393 -0.705113 0.800684" quat="0.59043 -0.305228 -0.124736 -0.736661" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.107941 0.0412487 0.001" pos="0.353618 -0.530058 0.619859" quat="0.703349 -0.562356 0.0555349 0.431244" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0409533 0.015 0.001" pos="0.391694 -0.493698 0.692645" quat="0.896747 -0.0400061 0.434684 -0.0727663" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0922407 0.0359131 0.001" pos="-0.037634 -0.66948 0.802794" quat="0.735648 0.118231 -0.511116 -0.42849" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0979981 0.0410938 0.001" pos="-0.25566 -0.287065 0.72068" quat="0.470123 0.118186 0.13458 0.864237" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107111 0.0448761 0.001" pos="0.217564 -0.490578 0.961734" quat="0.284615 0.249299 -0.326061 0.866331" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.108974 0.0396141 0.001" pos="0.341684 -0.82742 0.422598" quat="0.589272 0.457686 0.262331 -0.611934" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0872331 0.0333828 0.001" pos="0.264777 -0.673673 0.737685" quat="0.776762 -0.128367 -0.423054 -0.44854" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0888681 0.0344063 0.001" pos="0.0658343 -0.778411 0.680152" quat="0.961632 0.253154 -0.0824997 -0.0661088" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0647426 0.0218999 0.001" pos="0.00996852 -0.325798 0.594137" quat="0.976881 0.046052 0.0546269 0.201492" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.110837 0.0493942 0.001" pos="0.159041 -0.846689 0.729013" quat="0.0212669 -0.434689 0.187727 -0.880541" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.046422 0.015 0.001" pos="0.281517 -0.634869 0.799151" quat="0.594467 0.247491 -0.198072 -0.739002" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0413488 0.0153816 0.001" pos="0.224991 -0.636287 0.699825" quat="0.702058 -0.100646 -0.637606 -0.300737" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0679422 0.0267096 0.001" pos="0.262916 -0.764466 0.688996" quat="0.758351 0.275389 -0.234011 0.542497" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0981568 0.0378102 0.001" pos="0.421439 -0.621147 0.803774" quat="0.843416 0.495553 0.113408 -0.173827" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0562098 0.022114 0.001" pos="-0.00868375 -0.295961 0.589512" quat="0.80708 -0.462893 0.01695 0.366147" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.102819 0.0349815 0.001" pos="0.350834 -0.303144 0.701387" quat="0.722147 0.0417117 0.24993 0.643661" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.10959 0.0450949 0.001" pos="0.264304 -0.873282 0.502647" quat="0.814763 0.313065 0.11375 -0.474565" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0777216 0.0245409 0.001" pos="0.309322 -0.657685 0.752251" quat="0.783814 -0.231477 -0.280034 -0.503621" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.105021 0.0353736 0.001" pos="0.431188 -0.719724 0.505929" quat="0.975594 -0.0377834 0.0984797 0.192588" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0699933 0.0267983 0.001" pos="0.320205 -0.80295 0.625693" quat="0.79067 0.599295 0.111221 0.0575943" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.123434 0.05 0.001" pos="0.230182 -0.543055 0.80135" quat="0.480841 0.364024 -0.362489 0.71055" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0697709 0.0307048 0.001" pos="0.292617 -0.773802 0.588471" quat="0.986458 0.0541365 0.0327215 0.151326" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0864539 0.0342896 0.001" pos="0.290745 -0.886881 0.594565" quat="0.981001 0.120939 0.000386986 -0.15169" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.105496 0.043845 0.001" pos="-0.192782 -0.509236 0.782427" quat="0.367876 0.10427 -0.0564365 0.922285" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0418949 0.0163812 0.001" pos="-0.0340267 -0.553824 0.669611" quat="0.641702 -0.183392 -0.119787 0.735008" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0945463 0.040681 0.001" pos="0.396243 -0.538258 0.8258" quat="0.766205 -0.271836 -0.36863 -0.450719" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.101564 0.0389688 0.001" pos="0.127537 -0.624253 0.740208" quat="0.98418 0.143209 0.0236989 -0.10158" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.112476 0.0432302 0.001" pos="-0.0375162 -0.675054 0.796438" quat="0.382068 0.515752 -0.0975267 0.760601" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.110728 0.0346313 0.001" pos="-0.10102 -0.711598 0.748254" quat="0.716138 -0.0269629 -0.061102 -0.694756" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.080702 0.0253805 0.001" pos="-0.0966792 -0.684187 0.772116" quat="0.724123 -0.188604 0.0747042 -0.659161" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0437405 0.0177766 0.001" pos="0.307512 -0.698313 0.506666" quat="0.91872 -0.245052 0.200763 0.235791" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.090133 0.0351665 0.001" pos="0.0835144 -0.703292 0.709932" quat="0.979833 0.0426619 -0.0880673 0.174215" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0698318 0.0271083 0.001" pos="0.409526 -0.744983 0.543359" quat="0.985463 0.0472263 -0.0713163 0.146788" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0604395 0.0226532 0.001" pos="0.297756 -0.519245 0.848088" quat="0.784793 0.070899 -0.461977 0.407003" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0437354 0.0155221 0.001" pos="0.365776 -0.749882 0.571153" quat="0.926226 0.238537 -0.263671 0.125234" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.062621 0.0225226 0.001" pos="0.324926 -0.827143 0.570042" quat="0.558919 -0.48545 0.199445 -0.642005" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0648421 0.0237041 0.001" pos="-0.108543 -0.600164 0.768997" quat="0.079036 -0.154977 0.139014 -0.97489" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0973338 0.0392508 0.001" pos="0.313866 -0.856779 0.566721" quat="0.713348 -0.186963 -0.0397468 -0.67424" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.116622 0.036253 0.001" pos="0.0138248 -0.552579 0.76588" quat="0.952259 -0.174662 -0.236348 0.0826823" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0563875 0.0204875 0.001" pos="-0.250233 -0.398795 0.725883" quat="0.277978 -0.135855 -0.0936759 -0.946307" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.114608 0.0394549 0.001" pos="0.194251 -0.529744 0.876648" quat="0.251129 -0.319407 -0.208841 -0.88955" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.102055 0.0416776 0.001" pos="-0.0169253 -0.473391 0.745787" quat="0.771362 0.238975 0.165235 0.566205" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.112312 0.0369307 0.001" pos="0.39633 -0.485128 0.856213" quat="0.79112 -0.180364 -0.569055 -0.133322" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0860236 0.0339194 0.001" pos="0.314975 -0.433984 0.909034" quat="0.742386 -0.0798334 -0.24049 0.620205" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0729625 0.0238693 0.001" pos="0.329889 -0.523321 0.65182" quat="0.87921 0.130752 0.332201 -0.315493" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.108998 0.0437974 0.001" pos="0.225839 -0.745859 0.72584" quat="0.596857 0.349772 -0.305765 0.654162" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.052212 0.0182921 0.001" pos="0.318977 -0.592686 0.868978" quat="0.789513 0.241584 -0.230968 -0.514743" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0674957 0.0280974 0.001" pos="0.295879 -0.508302 0.912029" quat="0.422991 -0.466972 -0.235267 -0.740044" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0480402 0.0186543 0.001" pos="0.219186 -0.87129 0.649268" quat="0.516804 0.0354366 -0.477165 -0.709909" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0789349 0.0239554 0.001" pos="-0.117247 -0.796246 0.688584" quat="0.238763 -0.122584 -0.0868256 -0.959389" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0440359 0.018209 0.001" pos="0.253747 -0.493229 0.847573" quat="-0.136059 0.466004 0.308849 0.817888" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.10263 -0.342699 0.3" quat="0.931133 0 0 -0.364679" material="board"/>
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
    <body name="avocado" pos="0.00737049 -0.382699 0.553491" quat="0.993558 -0.0370904 -0.10708 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189346 0.0189346 0.0233967" pos="0 0 -0.000249991" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186775 0.0186775 0.0233179" pos="0 0 0.000328755" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0216467 0.000618702 -0.00201544 0.0405937" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000618702 -0.00201544 0.0405937 0.00247481 -0.00806178 0.0595406" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00247481 -0.00806178 0.0595406 0.00556832 -0.018139 0.0784876" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00676257 -0.0048394 0.517737" xyaxes="-0.99808 -0.0619343 0 -0.0109673 0.17674 0.984197" fovy="69.4"/>
  </worldbody>
</mujoco>
