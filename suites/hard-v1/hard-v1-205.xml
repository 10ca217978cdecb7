<mujoco model="hard-v1-205">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278059" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278059 -0.0598891 -0.50847 0.520385" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0598891 -0.50847 0.520385 -0.0646062 -0.430711 0.65179" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0646062 -0.430711 0.65179 -0.0239205 -0.368771 0.728974" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0646062 -0.430711 0.65179 -0.076486 -0.331928 0.721341" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0598891 -0.50847 0.520385 -0.21183 -0.517327 0.639147" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.21183 -0.517327 0.639147 -0.273384 -0.554349 0.765748" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.21183 -0.517327 0.639147 -0.320208 -0.502874 0.683135" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.278059 0.00917671 -0.577543 0.445896" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.00917671 -0.577543 0.445896 -0.0482993 -0.6766 0.490708" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0482993 -0.6766 0.490708 -0.081096 -0.755672 0.49082" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0482993 -0.6766 0.490708 -0.0628746 -0.752924 0.497202" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0482993 -0.6766 0.490708 -0.0486576 -0.74722 0.533161" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.00917671 -0.577543 0.445896 0.0631277 -0.701781 0.485591" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0631277 -0.701781 0.485591 0.0774841 -0.792462 0.547728" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0631277 -0.701781 0.485591 0.0730038 -0.790124 0.479416" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0631277 -0.701781 0.485591 0.10087 -0.76804 0.562304" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.278059 0.0703688 -0.51616 0.447521" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0703688 -0.51616 0.447521 0.0762708 -0.482196 0.578911" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0762708 -0.482196 0.578911 0.113523 -0.465005 0.651988" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0762708 -0.482196 0.578911 0.109847 -0.434453 0.65001" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0762708 -0.482196 0.578911 0.0591788 -0.492686 0.678455" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.0703688 -0.51616 0.447521 0.0783802 -0.557433 0.550335" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0783802 -0.557433 0.550335 0.110195 -0.554909 0.6259" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0783802 -0.557433 0.550335 0.121035 -0.553808 0.614431" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0703688 -0.51616 0.447521 0.149467 -0.5767 0.551075" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.149467 -0.5767 0.551075 0.206905 -0.637531 0.604787" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.149467 -0.5767 0.551075 0.231845 -0.582838 0.596993" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.278059 0.0152615 -0.43131 0.4554" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="0.0152615 -0.43131 0.4554 0.0660582 -0.374184 0.557058" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.0660582 -0.374184 0.557058 0.0560614 -0.344117 0.63743" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0660582 -0.374184 0.557058 0.0810037 -0.342257 0.651853" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0660582 -0.374184 0.557058 0.0688239 -0.300226 0.607914" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.0152615 -0.43131 0.4554 -0.0607274 -0.374866 0.565525" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0607274 -0.374866 0.565525 -0.0600567 -0.315504 0.631605" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.0607274 -0.374866 0.565525 -0.0882068 -0.284925 0.627526" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0152615 -0.43131 0.4554 -0.0244205 -0.369763 0.547018" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0244205 -0.369763 0.547018 -0.0556671 -0.314625 0.581896" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0244205 -0.369763 0.547018 -0.0454867 -0.299808 0.584526" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="-0.0244205 -0.369763 0.547018 -0.0271344 -0.345218 0.622953" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0261855 -0.372219 0.724677 -0.0115789 -0.368725 0.714175" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105585 0.0468912 0.001" pos="0.0928862 -0.377875 0.664782" quat="0.546768 0.545182 0.230052 0.592366" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.1249 0.0459752 0.001" pos="-0.0793637 -0.852333 0.587508" quat="0.654428 -0.267073 -0.259515 -0.658064" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.120274 0.0422997 0.001" pos="-0.0448402 -0.342043 0.851215" quat="0.772942 -0.136408 -0.602489 -0.144776" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0870527 0.0346028 0.001" pos="0.0618427 -0.781025 0.644361" quat="0.285042 0.58898 -0.293422 0.696963" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.10379 0.0346192 0.001" pos="0.0888821 -0.352705 0.567543" quat="0.649117 -0.290061 -0.0830654 0.698292" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0950351 0.0286357 0.001" pos="0.119598 -0.359274 0.667107" quat="0.803176 0.307933 -0.484866 0.158082" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0994086 0.0314108 0.001" pos="-0.172335 -0.334671 0.776498" quat="-0.00523044 0.277316 0.100061 0.95554" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0631255 0.0221819 0.001" pos="0.25295 -0.65046 0.576343" quat="0.801127 -0.286398 0.26537 -0.453596" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.116751 0.05 0.001" pos="-0.177863 -0.234827 0.553196" quat="0.262734 -0.267728 -0.0338505 0.926362" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0733189 0.0271176 0.001" pos="0.106984 -0.638659 0.64531" quat="0.705237 -0.0850276 -0.149574 -0.687778" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0579413 0.0175317 0.001" pos="-0.281018 -0.493188 0.803198" quat="0.652639 0.117289 -0.294836 0.688024" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0854144 0.0317739 0.001" pos="0.121537 -0.830721 0.537002" quat="0.848518 -0.188979 -0.230175 -0.437405" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0644185 0.0230395 0.001" pos="0.0746969 -0.518004 0.688246" quat="0.550127 -0.128814 -0.485834 -0.666883" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0745277 0.0227049 0.001" pos="-0.0966702 -0.267688 0.519546" quat="0.263289 -0.436232 -0.133967 0.849961" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.056383 0.019763 0.001" pos="-0.0893503 -0.747423 0.426525" quat="0.176891 0.566252 -0.0309283 -0.804432" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0611212 0.0256276 0.001" pos="0.162714 -0.660942 0.651876" quat="0.225037 -0.490686 0.106751 -0.834979" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0687636 0.0293044 0.001" pos="0.0179881 -0.305257 0.620671" quat="0.869383 0.459633 0.0307805 0.178784" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0671743 0.0295951 0.001" pos="0.00140728 -0.287967 0.641667" quat="0.815913 0.303922 -0.361262 0.333777" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0900538 0.0344858 0.001" pos="0.0691599 -0.35609 0.690064" quat="0.983234 0.0662864 0.140508 0.0954657" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0644882 0.02028 0.001" pos="0.242493 -0.651273 0.571193" quat="0.84053 -0.120399 0.162923 -0.502464" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0844744 0.0347296 0.001" pos="0.195392 -0.414683 0.62629" quat="0.925143 0.235839 0.19654 0.2233" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0862878 0.0308023 0.001" pos="0.0948109 -0.862866 0.546441" quat="0.706688 -0.329001 -0.190365 -0.596751" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114205 0.0421535 0.001" pos="-0.0247667 -0.45151 0.696374" quat="0.694345 -0.164463 -0.254599 -0.6527" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0814155 0.0354285 0.001" pos="0.0364832 -0.786789 0.631578" quat="-0.00259769 -0.407544 0.244191 -0.879927" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.107058 0.0457283 0.001" pos="0.268007 -0.590207 0.69926" quat="0.865962 0.0202215 -0.441434 0.234175" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0824331 0.0339351 0.001" pos="0.242484 -0.672298 0.611867" quat="0.797783 0.0151089 -0.164018 -0.58001" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.105556 0.0407333 0.001" pos="0.0327847 -0.280127 0.657762" quat="0.638225 0.62116 -0.143745 0.431471" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0487314 0.0209077 0.001" pos="0.158401 -0.558093 0.580984" quat="0.996776 0.00254574 0.078568 -0.0160795" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0578056 0.0254472 0.001" pos="-0.0514144 -0.776757 0.433678" quat="0.658447 0.358923 0.343247 -0.565511" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0533805 0.0240075 0.001" pos="0.140098 -0.818194 0.538073" quat="0.959081 -0.194938 0.108982 -0.174029" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121874 0.0405088 0.001" pos="-0.397538 -0.573892 0.60318" quat="0.279639 0.291329 0.0124645 -0.914753" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0975704 0.0419208 0.001" pos="-0.13198 -0.265846 0.654373" quat="0.393704 -0.304415 -0.00202726 0.867366" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0948801 0.0341516 0.001" pos="-0.332925 -0.44392 0.769659" quat="0.397952 0.497946 -0.065237 0.767742" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.052168 0.0156633 0.001" pos="-0.0563793 -0.781397 0.479686" quat="0.569112 -0.343539 0.710823 -0.229834" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.05717 0.0222481 0.001" pos="-0.325002 -0.505477 0.778223" quat="0.367 -0.0877519 -0.431424 0.819441" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104333 0.0313434 0.001" pos="0.122714 -0.589239 0.642516" quat="0.848474 -0.000181421 -0.14023 -0.510321" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.103916 0.0462288 0.001" pos="-0.17013 -0.31843 0.693069" quat="0.0558513 -0.357118 0.0205833 -0.932161" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0837353 0.0361094 0.001" pos="-0.0119098 -0.236728 0.596606" quat="0.861982 0.0283738 0.220614 0.455534" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0920493 0.0409189 0.001" pos="0.00441241 -0.825246 0.519727" quat="0.348357 -0.283424 0.206378 -0.869325" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0898193 0.0312634 0.001" pos="-0.0210014 -0.277294 0.656829" quat="0.137385 0.229453 -0.0972548 0.958654" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.111753 0.0401272 0.001" pos="-0.0431217 -0.267215 0.657358" quat="0.147245 0.191645 -0.0644186 0.968215" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0497115 0.0188646 0.001" pos="0.121453 -0.277243 0.586009" quat="0.946386 0.119366 0.148518 0.260858" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.066438 0.0243732 0.001" pos="-0.281612 -0.578397 0.681738" quat="0.460495 -0.22713 0.0245161 -0.857762" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0539337 0.0231178 0.001" pos="0.00734629 -0.271767 0.610849" quat="0.837715 -0.405916 -0.334525 0.146833" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0847685 0.032225 0.001" pos="0.236192 -0.496487 0.558" quat="0.85965 -0.190502 -0.0416902 0.4722" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0565177 0.0230434 0.001" pos="-0.0459774 -0.295622 0.672512" quat="0.792458 -0.263228 0.135321 0.5333" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.094476 0.0381463 0.001" pos="0.187937 -0.502094 0.549019" quat="0.9558 -0.0177816 0.137458 0.259299" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0742551 0.0306532 0.001" pos="0.100554 -0.637131 0.657856" quat="0.6699 0.036952 -0.318829 -0.66949" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0879244 0.0347767 0.001" pos="0.137053 -0.846398 0.528273" quat="0.902339 -0.0303654 -0.248457 -0.350901" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0791862 0.0246194 0.001" pos="-0.0105422 -0.255087 0.594317" quat="0.272537 -0.0731605 -0.0566148 0.957688" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0738133 0.0271617 0.001" pos="-0.306423 -0.476927 0.594003" quat="0.156513 -0.419127 -0.13869 0.883516" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.099898 0.0311837 0.001" pos="0.030682 -0.779261 0.652578" quat="0.0923446 -0.431321 -0.0781998 -0.894047" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.113502 0.038478 0.001" pos="-0.0146238 -0.846334 0.412287" quat="0.0935485 0.393444 -0.472126 -0.783293" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0722492 0.029863 0.001" pos="0.177085 -0.482454 0.641029" quat="0.964291 0.168616 -0.133837 -0.154268" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.116181 0.0374586 0.001" pos="-0.313548 -0.407713 0.750543" quat="0.570053 0.269673 -0.185075 0.7537" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0552813 0.0193499 0.001" pos="-0.0116218 -0.77398 0.466642" quat="0.813059 -0.415496 0.35395 -0.202527" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0635542 0.0258666 0.001" pos="0.0172071 -0.835101 0.49491" quat="0.389241 0.00264177 -0.248675 -0.88693" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0417108 0.015 0.001" pos="0.0698721 -0.54666 0.676887" quat="0.759635 -0.00601813 -0.108573 -0.641194" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124661 0.0472331 0.001" pos="0.0104493 -0.800666 0.669975" quat="-0.0958566 -0.50082 0.217924 -0.832166" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110426 0.0366923 0.001" pos="-0.339551 -0.657065 0.738377" quat="0.462952 -0.142934 0.459035 -0.74467" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.114273 0.044562 0.001" pos="0.229893 -0.526665 0.594567" quat="0.694857 -0.706105 -0.0248613 0.134057" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.071117 0.0223161 0.001" pos="-0.0622718 -0.811557 0.477559" quat="0.627747 0.163979 0.335908 -0.682796" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.112072 0.0495535 0.001" pos="0.172096 -0.353956 0.632646" quat="0.842497 -0.144762 0.000514416 0.518886" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0853573 0.0259224 0.001" pos="0.13151 -0.422303 0.666605" quat="0.893605 -0.115933 -0.291073 0.321413" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0646777 0.0205694 0.001" pos="-0.039676 -0.776993 0.436131" quat="0.80359 0.199629 0.310819 -0.466672" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.119442 0.0397242 0.001" pos="0.0726431 -0.306963 0.630364" quat="0.602059 -0.00849192 0.106991 0.791205" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0598981 0.0239247 0.001" pos="0.0200934 -0.841616 0.492017" quat="0.361395 -0.127195 0.0907732 -0.919226" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0481352 0.0155548 0.001" pos="-0.034825 -0.340266 0.658135" quat="0.845101 -0.252426 0.0939974 0.461791" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0959709 0.0384534 0.001" pos="0.213793 -0.427267 0.62307" quat="0.975578 -0.00594647 0.132488 0.1751" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121116 0.0390037 0.001" pos="-0.162615 -0.391154 0.783371" quat="0.188839 -0.352651 -0.384881 -0.831772" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0459716 0.0156055 0.001" pos="0.234692 -0.673089 0.564759" quat="0.856754 0.0679579 0.341168 -0.380734" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0749725 0.0312436 0.001" pos="-0.0775287 -0.365448 0.799248" quat="0.101932 0.44731 -0.130451 0.878923" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0411051 0.0171055 0.001" pos="-0.0110055 -0.299666 0.617328" quat="0.966811 0.0594331 0.0328336 0.246306" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0661819 0.0223549 0.001" pos="0.113355 -0.476241 0.644282" quat="0.653098 0.309779 0.136882 0.677321" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113083 0.0497387 0.001" pos="-0.0395611 -0.277423 0.668904" quat="0.151624 0.233215 -0.176689 0.944141" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0501876 0.0157005 0.001" pos="-0.352157 -0.551149 0.660885" quat="0.413185 -0.116981 0.547172 -0.718468" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0569206 0.0240305 0.001" pos="-0.352268 -0.547471 0.643736" quat="0.31978 0.257694 -0.01575 -0.91164" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.10394 0.0427461 0.001" pos="-0.0399846 -0.554684 0.673379" quat="0.272442 -0.0455119 0.0918882 -0.956692" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0928604 0.03672 0.001" pos="0.0434732 -0.351706 0.648918" quat="0.949078 0.0578812 0.220981 0.21695" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.111413 0.0406419 0.001" pos="0.0565426 -0.36142 0.689909" quat="0.45874 -0.281316 -0.688803 0.485766" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0933016 0.0294875 0.001" pos="-0.0377808 -0.294802 0.626712" quat="0.237317 -0.0769811 -0.24792 0.936104" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.117156 0.0453314 0.001" pos="-0.391978 -0.462177 0.58399" quat="0.187734 -0.395618 0.0248811 0.898678" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0562036 0.0176361 0.001" pos="-0.323703 -0.484325 0.745834" quat="0.577687 0.26195 -0.583621 0.506998" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.055729 0.0236433 0.001" pos="0.253415 -0.649172 0.608704" quat="0.776319 0.223174 -0.258896 -0.529617" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0637572 0.028247 0.001" pos="0.0357973 -0.537215 0.636732" quat="-0.0318692 0.361607 0.407344 0.83803" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0449858 0.015 0.001" pos="0.0981467 -0.791139 0.43105" quat="0.848 0.0889075 0.462854 -0.242402" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121412 0.05 0.001" pos="0.231799 -0.739076 0.58734" quat="0.975303 -0.169374 -0.109685 0.0898038" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0937241 0.04144 0.001" pos="-0.00903776 -0.283505 0.669066" quat="0.745767 0.208554 0.421877 0.471546" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0883515 0.0298906 0.001" pos="0.113091 -0.867232 0.485897" quat="0.814954 0.0900619 0.314163 -0.478582" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0600193 0.0188327 0.001" pos="0.23171 -0.641096 0.554288" quat="0.858841 0.121013 0.0983535 -0.487928" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0600702 0.0220428 0.001" pos="0.0631267 -0.84203 0.497105" quat="0.633533 0.117081 0.331765 -0.689101" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0513304 0.0211676 0.001" pos="0.0461528 -0.840888 0.516683" quat="0.504836 0.108127 0.265807 -0.814123" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0483372 0.0216835 0.001" pos="0.228641 -0.650987 0.549346" quat="0.888466 0.10738 0.318762 -0.312232" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0826867 0.0252641 0.001" pos="0.199025 -0.464815 0.647687" quat="0.924421 0.359914 -0.0862819 -0.0919918" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.104697 0.0433389 0.001" pos="-0.384258 -0.57733 0.731602" quat="0.0970139 0.126504 -0.0574406 -0.985538" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.049866 0.0151497 0.001" pos="-0.135942 -0.746453 0.493993" quat="0.0903465 -0.0336859 0.0960437 -0.990696" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.117602 0.0465246 0.001" pos="-0.392716 -0.61327 0.694909" quat="0.319257 -0.35309 0.586094 -0.655665" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0695108 0.0285819 0.001" pos="-0.0385667 -0.792975 0.429043" quat="0.793097 0.0974663 0.457538 -0.390072" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.110046 0.0406298 0.001" pos="0.158332 -0.864984 0.531872" quat="0.885283 -0.239709 -0.13544 -0.374792" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.111144 0.0367224 0.001" pos="0.171215 -0.416355 0.699641" quat="0.880079 -0.288159 -0.095702 -0.365058" material="leaf"/>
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
    <body name="avocado" pos="0.00932415 -0.384491 0.599835" quat="0.999153 -0.0113599 -0.0395533 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202747 0.0202747 0.0321052" pos="0 0 -0.00296065" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0180763 0.0180763 0.0311724" pos="0 0 0.00389346" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0330658 -0.00130958 0.00146083 0.0606979" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00130958 0.00146083 0.0606979 -0.00523832 0.00584332 0.0883299" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00523832 0.00584332 0.0883299 -0.0117862 0.0131475 0.115962" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0547659 -0.0146194 0.635392" xyaxes="-0.992537 0.121941 0 -0.0115824 -0.0942744 0.995479" fovy="69.4"/>
  </worldbody>
</mujoco>
