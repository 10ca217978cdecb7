<mujoco model="hard-v1-163">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.260535" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.260535 0.000873525 -0.411745 0.455819" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.000873525 -0.411745 0.455819 0.0901688 -0.319264 0.5677" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.0901688 -0.319264 0.5677 0.127624 -0.287814 0.592411" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.0901688 -0.319264 0.5677 0.0999299 -0.290032 0.622165" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.0901688 -0.319264 0.5677 0.0974713 -0.287888 0.612254" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.000873525 -0.411745 0.455819 0.0134646 -0.386756 0.598829" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.0134646 -0.386756 0.598829 -0.0127271 -0.330432 0.671588" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.0134646 -0.386756 0.598829 -0.0100946 -0.336202 0.676046" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0134646 -0.386756 0.598829 -0.0240004 -0.328714 0.670936" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.000873525 -0.411745 0.455819 -0.00768402 -0.285521 0.543263" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00768402 -0.285521 0.543263 -0.00552708 -0.276019 0.546979" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00768402 -0.285521 0.543263 -0.0120584 -0.276461 0.55155" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.260535 -0.0783068 -0.51211 0.443216" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0783068 -0.51211 0.443216 -0.0798081 -0.451307 0.569381" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.0798081 -0.451307 0.569381 -0.101989 -0.453643 0.676645" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0798081 -0.451307 0.569381 -0.0689952 -0.451004 0.660226" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0783068 -0.51211 0.443216 -0.09943 -0.470275 0.578616" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.09943 -0.470275 0.578616 -0.134967 -0.420679 0.644105" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.09943 -0.470275 0.578616 -0.0890924 -0.478581 0.690572" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.260535 -0.0469071 -0.589471 0.439646" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.0469071 -0.589471 0.439646 -0.0968405 -0.559434 0.562647" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0968405 -0.559434 0.562647 -0.131354 -0.504452 0.645049" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.0968405 -0.559434 0.562647 -0.135389 -0.49506 0.635744" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0968405 -0.559434 0.562647 -0.123181 -0.503225 0.616668" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0469071 -0.589471 0.439646 -0.067867 -0.602824 0.571958" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.067867 -0.602824 0.571958 -0.0765991 -0.627831 0.649097" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.067867 -0.602824 0.571958 -0.110716 -0.572403 0.648974" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.067867 -0.602824 0.571958 -0.0723642 -0.578254 0.653863" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.260535 0.0670999 -0.596282 0.459821" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.0670999 -0.596282 0.459821 0.207864 -0.631961 0.553221" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.207864 -0.631961 0.553221 0.336081 -0.634016 0.570494" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.207864 -0.631961 0.553221 0.30268 -0.582834 0.624248" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0670999 -0.596282 0.459821 0.155682 -0.677003 0.549689" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.155682 -0.677003 0.549689 0.206154 -0.756963 0.60046" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.155682 -0.677003 0.549689 0.232406 -0.69263 0.594318" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.155682 -0.677003 0.549689 0.184054 -0.750292 0.606589" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.0670999 -0.596282 0.459821 0.0691407 -0.663992 0.594607" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0691407 -0.663992 0.594607 0.088844 -0.655964 0.70796" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0691407 -0.663992 0.594607 0.0582968 -0.664607 0.703246" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.260535 0.0614869 -0.513192 0.422178" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.0614869 -0.513192 0.422178 0.148721 -0.44168 0.485968" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="0.148721 -0.44168 0.485968 0.163928 -0.362148 0.540225" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.148721 -0.44168 0.485968 0.190232 -0.415479 0.557831" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.148721 -0.44168 0.485968 0.182073 -0.401222 0.548473" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="0.0614869 -0.513192 0.422178 0.0863518 -0.4374 0.520936" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="0.0863518 -0.4374 0.520936 0.0830966 -0.348288 0.569187" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="0.0863518 -0.4374 0.520936 0.0949229 -0.405535 0.610068" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.0909127 -0.477118 0.670858 -0.0296099 -0.386553 0.671917" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.108293 0.0439221 0.001" pos="0.0941822 -0.777746 0.66541" quat="0.634256 -0.418522 0.178449 -0.625071" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.11065 0.0425755 0.001" pos="-0.017507 -0.505721 0.658561" quat="0.613547 0.68622 -0.102613 0.377005" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0589717 0.0201657 0.001" pos="0.116359 -0.587808 0.716297" quat="0.783524 0.268468 0.115937 0.548247" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0766863 0.0317867 0.001" pos="0.0814858 -0.482054 0.65256" quat="0.482752 -0.447895 0.0660919 -0.749648" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0783839 0.0351272 0.001" pos="0.149777 -0.22627 0.529179" quat="0.771135 -0.234476 0.249258 0.536882" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0405505 0.015 0.001" pos="-0.139315 -0.458242 0.689566" quat="0.116573 0.227779 0.266295 0.929308" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0851408 0.0286276 0.001" pos="0.386854 -0.569716 0.512911" quat="0.809863 -0.312457 0.175883 0.464282" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0436783 0.0163709 0.001" pos="-0.0806793 -0.578818 0.679913" quat="0.659621 0.167246 -0.252631 0.687827" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.121644 0.0373795 0.001" pos="-0.146797 -0.585672 0.72001" quat="0.546689 -0.303443 -0.43956 -0.644857" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0791847 0.0317527 0.001" pos="-0.0736695 -0.374266 0.728468" quat="0.266926 -0.324384 -0.029001 -0.90702" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.056172 0.0214526 0.001" pos="-0.0615447 -0.506076 0.702733" quat="0.82542 -0.32064 -0.0423009 -0.46269" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0704167 0.0221373 0.001" pos="0.0361055 -0.369508 0.734443" quat="0.78594 -0.365977 -0.346568 -0.358119" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0935453 0.0285981 0.001" pos="-0.0077002 -0.404095 0.676918" quat="0.917206 -0.218233 -0.282881 0.176315" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0749954 0.0245711 0.001" pos="0.376371 -0.634314 0.619925" quat="0.906999 0.294563 -0.068685 -0.293033" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0776435 0.031791 0.001" pos="0.382837 -0.597913 0.580314" quat="0.965503 -0.0204064 0.247257 -0.0790629" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0793912 0.0239414 0.001" pos="-0.00265904 -0.506262 0.676817" quat="0.981809 0.0807569 -0.0776542 -0.153293" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0759585 0.0261136 0.001" pos="-0.0236616 -0.420538 0.698541" quat="0.95295 0.0303242 -0.229342 0.195882" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0618477 0.0213226 0.001" pos="-0.164473 -0.622801 0.646225" quat="0.300686 -0.10297 0.0885385 -0.944005" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115233 0.0388707 0.001" pos="0.110758 -0.365681 0.653522" quat="-0.145422 0.530488 0.258165 0.79422" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0529754 0.0184575 0.001" pos="0.164382 -0.279224 0.619271" quat="0.726715 0.681565 0.00524911 0.0856002" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119284 0.0499666 0.001" pos="0.165581 -0.591588 0.71116" quat="0.940482 0.0361737 -0.165465 0.294631" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.12399 0.05 0.001" pos="0.295174 -0.445917 0.621734" quat="0.695568 0.057053 0.0564109 0.713967" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0947015 0.0340583 0.001" pos="0.224895 -0.324753 0.464313" quat="0.888191 -0.121714 0.234292 0.376044" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.112091 0.0388597 0.001" pos="-0.16518 -0.389156 0.573423" quat="0.312297 -0.53078 -0.395012 0.681695" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.114281 0.0358681 0.001" pos="0.026732 -0.210714 0.656241" quat="0.806434 -0.214183 -0.0745637 0.546105" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0528284 0.0230933 0.001" pos="0.359847 -0.633339 0.510395" quat="0.851032 -0.160822 0.490355 0.0971189" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.12425 0.05 0.001" pos="0.117395 -0.85937 0.559105" quat="0.514334 0.0808283 0.159036 -0.838829" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122633 0.0479592 0.001" pos="-0.123484 -0.606922 0.672724" quat="0.595518 -0.187817 0.0836296 -0.776588" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0871253 0.0320827 0.001" pos="-0.182776 -0.520506 0.61812" quat="0.267917 -0.125383 -0.0975505 -0.950255" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.117227 0.05 0.001" pos="0.141522 -0.51171 0.664441" quat="0.826007 0.0173344 -0.338661 -0.450245" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.114954 0.0451978 0.001" pos="0.143918 -0.822062 0.694145" quat="0.413354 -0.299471 -0.283969 -0.811676" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0490172 0.0204894 0.001" pos="-0.175862 -0.540705 0.600001" quat="0.04397 0.0042157 -0.258317 -0.96505" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0475731 0.0199147 0.001" pos="0.156743 -0.294451 0.630727" quat="0.96412 0.211151 -0.159981 -0.0171529" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0872081 0.0375244 0.001" pos="0.346829 -0.609618 0.479942" quat="0.84326 -0.201345 0.435778 0.241807" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0868968 0.027022 0.001" pos="0.0268488 -0.225364 0.585667" quat="0.398222 0.101168 0.310148 0.857317" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.056718 0.0249719 0.001" pos="0.153444 -0.766151 0.63318" quat="0.330102 -0.382063 -0.068174 -0.860472" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0457981 0.0172937 0.001" pos="0.228048 -0.737336 0.646503" quat="0.850282 0.372588 -0.277796 0.247039" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.106258 0.0446099 0.001" pos="0.269509 -0.718248 0.521621" quat="0.963803 0.173821 0.110879 -0.169041" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.073825 0.0275589 0.001" pos="0.156011 -0.814305 0.646149" quat="0.326807 -0.333075 0.107744 -0.877867" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0793315 0.0348665 0.001" pos="0.00491145 -0.215482 0.475392" quat="0.722518 -0.182473 0.388244 0.54216" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105491 0.0328413 0.001" pos="0.172617 -0.286638 0.51677" quat="0.663158 0.170343 0.341113 0.644085" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0438914 0.0184198 0.001" pos="0.272188 -0.538636 0.604531" quat="0.689332 0.0755955 0.0610139 0.717902" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.107121 0.0332183 0.001" pos="0.00506498 -0.201802 0.452607" quat="0.615006 -0.411548 0.183352 0.647131" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.11798 0.05 0.001" pos="0.241619 -0.476476 0.612485" quat="0.652954 -0.129616 -0.268635 0.696194" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0639782 0.0215163 0.001" pos="-0.147613 -0.590675 0.646145" quat="0.0674968 -0.099983 -0.338569 -0.933177" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0519275 0.0197646 0.001" pos="0.232468 -0.739763 0.550467" quat="0.823627 0.229082 0.0930972 -0.510385" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0881372 0.0345933 0.001" pos="-0.0327991 -0.710416 0.717985" quat="0.156435 -0.183504 0.5025 -0.83027" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0924181 0.0326111 0.001" pos="0.129057 -0.220254 0.537935" quat="0.796755 -0.199697 0.0807236 0.564611" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.102993 0.0424172 0.001" pos="0.255887 -0.773882 0.52284" quat="0.922047 -0.107782 0.287601 -0.235581" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0866394 0.0268187 0.001" pos="0.247902 -0.315001 0.507727" quat="0.942181 0.159348 0.205433 0.211423" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0934838 0.0337581 0.001" pos="-0.187947 -0.567727 0.712594" quat="0.487298 -0.0413082 -0.583925 -0.64797" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.10241 0.0452966 0.001" pos="0.29274 -0.466571 0.637252" quat="0.633273 0.237984 0.180831 0.713883" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.113635 0.0386108 0.001" pos="-0.222755 -0.47339 0.650766" quat="0.0730326 -0.0351673 0.251688 -0.964408" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0673022 0.029735 0.001" pos="-0.19664 -0.519738 0.597706" quat="0.0136109 -0.00603567 -0.0404483 0.999071" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.109531 0.0371627 0.001" pos="0.0304293 -0.492481 0.677987" quat="0.989501 -0.108775 -0.0620015 -0.0721961" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.104124 0.0336382 0.001" pos="0.0736154 -0.261293 0.645922" quat="0.89468 0.132886 0.045855 0.424012" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.093579 0.0405573 0.001" pos="0.164287 -0.472496 0.66001" quat="0.858648 -0.286607 -0.133138 -0.403553" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0493099 0.0184511 0.001" pos="-0.0102774 -0.586596 0.649448" quat="0.980746 0.0993633 -0.16769 0.0120264" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0538385 0.0211931 0.001" pos="0.327995 -0.553258 0.571414" quat="0.78778 -0.413169 0.160695 0.427635" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.071472 0.0263994 0.001" pos="0.0277708 -0.352136 0.620865" quat="0.322681 0.0871108 0.0604475 0.94055" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.074539 0.0312792 0.001" pos="0.225601 -0.727845 0.673019" quat="0.53088 -0.458517 -0.304063 -0.644573" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0627715 0.0238652 0.001" pos="0.268142 -0.57621 0.682904" quat="0.352204 0.53898 -0.259939 0.719642" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0428225 0.017569 0.001" pos="0.0487683 -0.43891 0.612067" quat="0.188236 -0.298241 0.0868641 -0.931705" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0485629 0.019539 0.001" pos="0.230634 -0.370746 0.537661" quat="0.876668 -0.221963 0.0745723 0.420267" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0779508 0.0318634 0.001" pos="0.283857 -0.637933 0.548096" quat="0.912269 -0.191434 0.144105 0.332193" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0775866 0.033131 0.001" pos="-0.0137476 -0.24841 0.646866" quat="0.677124 0.147567 0.367846 0.620013" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0773965 0.0334984 0.001" pos="0.241344 -0.484296 0.526869" quat="0.929273 -0.195867 0.0127957 -0.312929" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0587923 0.0242643 0.001" pos="-0.0940558 -0.489817 0.696649" quat="0.881697 -0.0517449 -0.468796 0.0127798" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0779981 0.0316737 0.001" pos="0.0807447 -0.350444 0.688" quat="0.0551654 -0.630989 0.438406 -0.637659" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104681 0.039218 0.001" pos="0.127248 -0.760299 0.667398" quat="0.461242 -0.285528 -0.429707 -0.72186" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0820842 0.0355383 0.001" pos="0.283951 -0.644803 0.473683" quat="0.856157 0.126321 0.479498 -0.145323" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0636367 0.0197116 0.001" pos="0.248717 -0.736062 0.649014" quat="0.942369 -0.151966 -0.294085 0.0485925" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.124183 0.05 0.001" pos="0.301841 -0.600443 0.76231" quat="0.297156 -0.639285 -0.215177 -0.675805" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0527756 0.0190354 0.001" pos="0.195004 -0.81057 0.563314" quat="0.493301 0.439608 -0.14009 -0.73741" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0660005 0.0251774 0.001" pos="0.340575 -0.703755 0.572305" quat="0.862993 0.0162739 -0.056332 -0.501802" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0416443 0.015 0.001" pos="0.15563 -0.2904 0.627101" quat="0.993257 0.09513 -0.0645891 0.0147924" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.086814 0.0380096 0.001" pos="0.0838713 -0.759329 0.730445" quat="0.764119 0.204246 -0.31502 -0.524565" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.100165 0.0369304 0.001" pos="0.135281 -0.551311 0.720373" quat="0.833005 -0.0878423 -0.120871 0.532708" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0736154 0.0233476 0.001" pos="-0.180768 -0.35676 0.603248" quat="0.485449 0.0768877 0.578047 0.651375" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0657258 0.0270895 0.001" pos="0.158673 -0.789496 0.545763" quat="0.512087 0.308501 -0.114031 -0.793468" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110215 0.0393843 0.001" pos="0.108431 -0.391035 0.649427" quat="0.0155239 0.416072 0.20152 0.886585" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0488032 0.019118 0.001" pos="0.208588 -0.735222 0.622303" quat="0.651091 -0.289713 -0.213198 -0.668351" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104279 0.0355528 0.001" pos="0.211974 -0.299633 0.457431" quat="0.828705 -0.173787 0.253782 0.46759" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0709207 0.0258518 0.001" pos="0.281137 -0.519284 0.677911" quat="0.445938 0.419255 0.0421445 0.789676" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0786264 0.0274546 0.001" pos="0.177191 -0.312777 0.654577" quat="0.951352 -0.143748 -0.211635 -0.171688" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0969286 0.0341702 0.001" pos="0.0834326 -0.328302 0.729541" quat="0.928529 -0.201254 -0.311934 0.0053632" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0430944 0.0167253 0.001" pos="0.226123 -0.747305 0.652275" quat="0.808874 0.177983 -0.526811 0.191089" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0825613 0.0337209 0.001" pos="0.108256 -0.195958 0.597689" quat="0.667051 -0.312596 -0.123535 0.66488" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0956721 0.0287174 0.001" pos="-0.198455 -0.576894 0.679584" quat="0.345668 -0.194481 -0.223516 -0.890355" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0489727 0.0197252 0.001" pos="-0.1525 -0.490423 0.672858" quat="0.30431 0.0174031 -0.152054 -0.940198" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0831191 0.0299678 0.001" pos="0.0902661 -0.206133 0.622073" quat="0.542166 0.21448 0.00570869 0.812417" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.109064 0.0383963 0.001" pos="-0.131231 -0.357362 0.629972" quat="0.00886876 0.0387024 -0.102886 -0.9939" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.10556 0.0403164 0.001" pos="0.14052 -0.85776 0.608633" quat="0.477221 -0.00736012 -0.0575022 -0.876869" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0768973 0.0280248 0.001" pos="-0.130545 -0.428811 0.598758" quat="0.676178 -0.0956112 0.136677 0.717608" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0823767 0.0321009 0.001" pos="0.224413 -0.758226 0.659866" quat="0.666242 -0.240384 -0.314411 -0.632047" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0804518 0.0358628 0.001" pos="-0.223759 -0.48721 0.628462" quat="0.0961066 -0.0820064 0.0591617 0.990221" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0601341 0.024646 0.001" pos="0.357102 -0.604717 0.624114" quat="0.857999 0.182862 -0.371463 0.303996" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.107991 0.0465659 0.001" pos="0.0265675 -0.447859 0.690065" quat="0.958285 -0.244827 -0.113065 0.0946926" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0511839 0.0217778 0.001" pos="0.369126 -0.637325 0.513246" quat="0.865466 0.0248674 0.49848 -0.0432094" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116126 0.0457086 0.001" pos="0.20244 -0.712483 0.696418" quat="0.922625 0.315622 -0.125221 -0.182935" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.069565 0.0279164 0.001" pos="-0.18925 -0.467684 0.600668" quat="0.318502 -0.141137 0.140949 0.926699" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0419718 0.015 0.001" pos="0.104166 -0.702629 0.642621" quat="0.906309 -0.111327 -0.125468 -0.387901" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0646421 0.0287683 0.001" pos="0.282865 -0.750321 0.587918" quat="0.861356 0.503427 0.0662069 -0.0156119" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.098558 0.0357085 0.001" pos="0.389267 -0.691966 0.489909" quat="0.815901 0.28125 0.290711 -0.413147" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.114597 0.0417604 0.001" pos="0.21788 -0.412985 0.579991" quat="0.996252 0.0153894 -0.0746717 0.0408616" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.113281 0.0414223 0.001" pos="0.114292 -0.296106 0.55283" quat="0.365842 -0.347498 -0.665304 0.550251" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.112893 0.0455098 0.001" pos="0.157346 -0.28033 0.522072" quat="0.612341 -0.197212 -0.107766 0.757979" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0601181 0.0270074 0.001" pos="0.138743 -0.328699 0.481551" quat="0.591413 -0.127421 0.298367 0.738222" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0656805 0.0230406 0.001" pos="-0.0864097 -0.498953 0.649039" quat="0.636006 0.0919358 0.155458 0.750251" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0440627 0.0171741 0.001" pos="-0.120154 -0.548438 0.675541" quat="0.481088 -0.54124 -0.122547 -0.678672" material="leaf"/>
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
    <body name="avocado" pos="-0.0148887 -0.350991 0.549924" quat="0.996599 0.0799693 0.0199045 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200391 0.0200391 0.0282215" pos="0 0 -0.00642853" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0152645 0.0152645 0.0261961" pos="0 0 0.00845395" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.03265 -0.00218474 -0.00174546 0.0635734" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00218474 -0.00174546 0.0635734 -0.00873897 -0.00698185 0.0944967" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00873897 -0.00698185 0.0944967 -0.0196627 -0.0157092 0.12542" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0393823 -0.0553694 0.577022" xyaxes="-0.996585 -0.0825717 0 0.00751179 -0.0906623 0.995853" fovy="69.4"/>
  </worldbody>
</mujoco>
