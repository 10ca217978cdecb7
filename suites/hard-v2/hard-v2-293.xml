<mujoco model="hard-v2-293">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304208" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304208 -0.0855168 -0.515423 0.460099" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0855168 -0.515423 0.460099 -0.111494 -0.542147 0.576082" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.111494 -0.542147 0.576082 -0.116737 -0.521298 0.651222" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.111494 -0.542147 0.576082 -0.154128 -0.573749 0.629409" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.111494 -0.542147 0.576082 -0.165257 -0.569005 0.646666" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0855168 -0.515423 0.460099 -0.119611 -0.529432 0.574615" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.119611 -0.529432 0.574615 -0.146976 -0.555817 0.643709" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.119611 -0.529432 0.574615 -0.162936 -0.548764 0.631923" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.119611 -0.529432 0.574615 -0.143831 -0.50078 0.637991" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.304208 0.0293657 -0.589809 0.519949" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="0.0293657 -0.589809 0.519949 0.0430983 -0.595661 0.700735" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0430983 -0.595661 0.700735 0.107933 -0.628139 0.814956" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0430983 -0.595661 0.700735 0.103913 -0.57407 0.818282" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0430983 -0.595661 0.700735 -0.00294834 -0.603074 0.811754" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0293657 -0.589809 0.519949 0.0497118 -0.593143 0.670001" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.0497118 -0.593143 0.670001 0.0985142 -0.636633 0.768521" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.0497118 -0.593143 0.670001 0.0339422 -0.634811 0.764045" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0497118 -0.593143 0.670001 0.09388 -0.593515 0.750147" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.0293657 -0.589809 0.519949 0.0438889 -0.698051 0.625554" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0438889 -0.698051 0.625554 0.0937299 -0.743378 0.691049" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.0438889 -0.698051 0.625554 0.0818064 -0.746642 0.7162" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0438889 -0.698051 0.625554 0.0392563 -0.812775 0.663817" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.304208 0.145351 -0.509149 0.545654" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.145351 -0.509149 0.545654 0.285002 -0.535334 0.659281" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.285002 -0.535334 0.659281 0.353594 -0.588145 0.745781" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.285002 -0.535334 0.659281 0.393147 -0.482249 0.74024" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.285002 -0.535334 0.659281 0.39851 -0.599593 0.707737" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.145351 -0.509149 0.545654 0.22192 -0.392507 0.68996" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.22192 -0.392507 0.68996 0.25587 -0.367107 0.804151" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.22192 -0.392507 0.68996 0.29602 -0.325778 0.746824" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.22192 -0.392507 0.68996 0.285639 -0.387305 0.807175" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.145351 -0.509149 0.545654 0.206785 -0.435177 0.695246" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.206785 -0.435177 0.695246 0.283768 -0.384255 0.767317" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.206785 -0.435177 0.695246 0.287773 -0.416626 0.782571" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.206785 -0.435177 0.695246 0.210326 -0.386896 0.795988" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.304208 0.00510823 -0.445301 0.436736" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.00510823 -0.445301 0.436736 -0.040829 -0.398061 0.515874" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.040829 -0.398061 0.515874 -0.0439558 -0.361843 0.573376" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.040829 -0.398061 0.515874 -0.0485559 -0.338382 0.563758" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.040829 -0.398061 0.515874 -0.0993307 -0.35725 0.552531" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="0.00510823 -0.445301 0.436736 0.0203774 -0.359091 0.492641" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.0203774 -0.359091 0.492641 0.00574436 -0.285808 0.49714" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.006" fromto="0.0203774 -0.359091 0.492641 0.0444755 -0.300518 0.507257" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="0.206787 -0.435146 0.695311 -0.0194501 -0.346579 0.660817" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.119698 0.0370843 0.001" pos="-0.0358386 -0.477017 0.845979" quat="0.611515 0.0629342 -0.127647 0.778329" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0596274 0.0197204 0.001" pos="0.18809 -0.350108 0.819526" quat="0.179271 0.234796 -0.107835 0.949265" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0498995 0.0172125 0.001" pos="0.0976308 -0.653743 0.723638" quat="0.784541 -0.241097 0.0984969 -0.56273" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0805923 0.0258438 0.001" pos="-0.233528 -0.537801 0.617065" quat="0.0570255 -0.0176564 0.205489 0.976837" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113417 0.0381666 0.001" pos="0.32248 -0.426968 0.831061" quat="0.937159 0.246614 -0.236928 -0.0691414" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11111 0.0390736 0.001" pos="-0.00883218 -0.481258 0.796318" quat="0.554002 0.297208 0.163945 0.760178" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.102594 0.0444899 0.001" pos="0.172948 -0.290551 0.747558" quat="0.549119 0.209326 0.41763 0.692991" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.121663 0.0394758 0.001" pos="0.447962 -0.50097 0.792384" quat="0.905371 -0.159882 -0.242959 0.309374" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.124472 0.0378331 0.001" pos="0.20928 -0.285094 0.803261" quat="0.528697 0.212402 -0.0773586 0.818157" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0935669 0.0339413 0.001" pos="0.209156 -0.324244 0.682865" quat="0.559348 -0.443258 -0.314138 0.626075" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0599884 0.018782 0.001" pos="0.289735 -0.317529 0.78247" quat="0.783727 0.179454 0.0658942 0.590954" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.057141 0.0231319 0.001" pos="-0.224357 -0.527647 0.645671" quat="0.290889 -0.0759482 -0.218668 0.928332" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.11599 0.05 0.001" pos="0.213619 -0.550909 0.819906" quat="0.884117 0.348925 0.0953637 0.295793" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0723736 0.0292367 0.001" pos="-0.220529 -0.60654 0.58493" quat="0.298129 0.135677 0.413795 -0.849403" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0516178 0.0192632 0.001" pos="0.292537 -0.311849 0.797815" quat="0.85952 -0.19086 -0.0493784 0.471551" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0538642 0.0164378 0.001" pos="0.146218 -0.617513 0.716088" quat="0.965114 -0.153624 0.140443 -0.15884" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0457455 0.0202867 0.001" pos="0.00621582 -0.660774 0.818289" quat="0.684213 0.273108 -0.408819 -0.538638" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0749286 0.0228753 0.001" pos="0.273873 -0.238751 0.74202" quat="0.612919 -0.0345496 -0.000914243 0.78939" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0533381 0.0226696 0.001" pos="0.268777 -0.355511 0.762515" quat="0.73742 -0.11915 -0.191866 0.636555" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0685767 0.0238729 0.001" pos="0.254419 -0.397688 0.856827" quat="0.476315 0.271266 -0.601954 0.580681" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.12499 0.0499037 0.001" pos="0.01548 -0.498334 0.799452" quat="0.378369 0.380898 0.0547087 0.841879" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0864129 0.0265538 0.001" pos="0.148044 -0.679057 0.749746" quat="0.762806 0.432047 -0.237829 -0.41821" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0766023 0.0335656 0.001" pos="0.0807357 -0.868948 0.604529" quat="0.837833 -0.156352 0.43925 -0.283987" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.116854 0.0371886 0.001" pos="-0.255101 -0.494328 0.652914" quat="0.319349 -0.0822744 -0.515566 0.790847" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.120986 0.0407415 0.001" pos="0.104289 -0.672847 0.837598" quat="0.861634 -0.27774 -0.198345 -0.375643" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0507402 0.016428 0.001" pos="0.403693 -0.583675 0.707721" quat="0.981075 -0.0279707 0.190029 -0.0244801" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0870134 0.0304038 0.001" pos="0.227625 -0.425874 0.853259" quat="0.364846 -0.4251 -0.511274 -0.651749" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0733566 0.0316759 0.001" pos="0.0479925 -0.641315 0.828077" quat="0.260219 -0.510234 0.246544 -0.781769" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.109349 0.0360995 0.001" pos="0.472198 -0.559731 0.721523" quat="0.988048 -0.0256872 0.0956464 0.118119" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.11735 0.0474293 0.001" pos="-0.151101 -0.282116 0.512671" quat="0.32446 0.00307947 0.462948 0.824861" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.100443 0.0371938 0.001" pos="-0.0185442 -0.211087 0.47041" quat="0.431121 0.202947 0.649241 0.592818" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0824421 0.0280493 0.001" pos="0.459223 -0.582715 0.639385" quat="0.937928 -0.0126883 0.342091 0.0557183" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0895393 0.0352512 0.001" pos="0.203217 -0.468366 0.854642" quat="0.648521 -0.21866 -0.315991 -0.657083" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0527892 0.0163919 0.001" pos="0.162552 -0.588075 0.817595" quat="0.946127 0.0877929 0.00833142 0.311555" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.109727 0.0444997 0.001" pos="-0.0295894 -0.212477 0.550242" quat="0.283917 0.357795 0.389287 0.799894" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0689254 0.0267584 0.001" pos="0.271632 -0.45869 0.853378" quat="0.306555 -0.556649 0.0252022 -0.771706" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.061294 0.021216 0.001" pos="0.0846063 -0.697882 0.822779" quat="0.61163 -0.0707103 -0.0853356 -0.783343" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0709752 0.0239255 0.001" pos="0.202445 -0.419256 0.811628" quat="0.3985 -0.19687 -0.554869 -0.70325" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0963392 0.0410216 0.001" pos="0.0343926 -0.861705 0.570057" quat="0.657366 0.205762 0.406195 -0.600449" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.11943 0.047716 0.001" pos="0.142262 -0.512499 0.868588" quat="0.775453 0.203436 -0.138864 0.581381" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0615177 0.0271736 0.001" pos="-0.066568 -0.336297 0.606344" quat="0.739845 0.1779 -0.486432 0.429376" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0553377 0.022598 0.001" pos="0.386807 -0.413139 0.751689" quat="0.643554 -0.201921 -0.333176 0.658832" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0902297 0.0300396 0.001" pos="0.07764 -0.553188 0.801749" quat="0.70185 0.432794 -0.155387 0.544014" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.109826 0.0382371 0.001" pos="0.182904 -0.666972 0.717744" quat="0.88097 0.335456 -0.0422344 0.331025" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0699656 0.0265635 0.001" pos="0.0914715 -0.835342 0.609156" quat="0.893798 -0.0418302 0.313342 -0.318107" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0523235 0.0161707 0.001" pos="0.0741323 -0.836512 0.716283" quat="0.784714 -0.378474 -0.31494 -0.376557" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0905852 0.0354871 0.001" pos="-0.0703304 -0.522051 0.818331" quat="0.421117 0.0597714 0.0542681 0.903406" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.10534 0.0400986 0.001" pos="0.110338 -0.520362 0.852207" quat="0.654227 0.382296 -0.0284131 0.651943" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0781379 0.0254169 0.001" pos="0.254381 -0.42627 0.868981" quat="-0.0746815 -0.561394 0.19862 -0.799881" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.120181 0.0474193 0.001" pos="0.178698 -0.432056 0.84511" quat="0.188739 -0.525193 -0.267355 -0.785539" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0893624 0.0319331 0.001" pos="0.446506 -0.606478 0.701931" quat="0.711105 0.662926 0.0964547 -0.213437" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121497 0.0455033 0.001" pos="0.401951 -0.480697 0.743975" quat="0.934414 -0.212405 0.19816 -0.206124" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0510763 0.0210655 0.001" pos="0.0746432 -0.583812 0.77181" quat="0.807682 0.330724 -0.240321 0.424874" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0681116 0.0246055 0.001" pos="0.0619222 -0.712757 0.757041" quat="0.789982 0.210371 -0.0978011 -0.567545" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.107392 0.0358785 0.001" pos="0.382686 -0.451863 0.765707" quat="0.957398 0.0953168 -0.0410737 -0.269474" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0769151 0.0269201 0.001" pos="-0.231246 -0.487476 0.637019" quat="0.357788 0.0199128 -0.0255395 0.933241" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0851041 0.0332205 0.001" pos="0.0665272 -0.714115 0.826189" quat="0.394173 -0.42986 0.411521 -0.700356" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0730481 0.0314036 0.001" pos="0.0427461 -0.807934 0.707009" quat="0.506212 -0.0427855 -0.232522 -0.829369" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115437 0.0388282 0.001" pos="-0.235235 -0.469205 0.685212" quat="0.378498 0.135717 -0.0937475 0.910786" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0793449 0.0251369 0.001" pos="-0.230018 -0.59436 0.621685" quat="0.229219 0.0773033 0.171901 -0.954952" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0775365 0.0307236 0.001" pos="0.151618 -0.653983 0.718181" quat="0.922236 -0.149566 0.121772 -0.335085" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0644164 0.0219458 0.001" pos="0.420353 -0.658611 0.659295" quat="0.789281 -0.120671 0.447918 -0.402296" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0439828 0.0169044 0.001" pos="0.284834 -0.373084 0.736938" quat="0.838747 -0.175388 0.0203147 0.515102" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.120631 0.0406197 0.001" pos="0.104384 -0.557754 0.846166" quat="0.868376 0.0052848 -0.385018 0.312501" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0796947 0.0311292 0.001" pos="0.290789 -0.476174 0.838134" quat="0.727912 -0.0357959 -0.202365 -0.65415" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.113636 0.0441769 0.001" pos="0.393142 -0.321274 0.782068" quat="0.897938 0.33401 0.18887 0.215573" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.117641 0.0370897 0.001" pos="-0.149833 -0.410642 0.656887" quat="0.155493 -0.50679 0.099384 -0.842086" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.116797 0.0424802 0.001" pos="-0.0586929 -0.530053 0.738116" quat="0.836992 -0.366561 -0.401952 -0.0592601" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.059315 0.021973 0.001" pos="0.106889 -0.501532 0.817496" quat="0.699366 0.233592 0.161298 0.655977" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0401906 0.0163169 0.001" pos="-0.00885612 -0.550806 0.825183" quat="0.640537 -0.152638 -0.391618 0.64269" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0997479 0.0360824 0.001" pos="0.322997 -0.455081 0.810363" quat="0.9064 -0.0168676 -0.131306 -0.401139" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0506762 0.0165307 0.001" pos="0.335671 -0.651028 0.751935" quat="0.592377 0.112416 -0.224374 -0.765577" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0570505 0.0243264 0.001" pos="0.375576 -0.564496 0.709648" quat="0.832652 -0.378676 0.0260097 -0.403261" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.120011 0.0390583 0.001" pos="0.308099 -0.515313 0.830835" quat="0.666458 -0.400203 0.17326 -0.604692" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0848792 0.0329959 0.001" pos="0.435903 -0.587378 0.622449" quat="0.87593 -0.282565 0.380701 0.089276" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0942335 0.0290585 0.001" pos="-0.258229 -0.558363 0.600112" quat="0.0548105 -0.143149 -0.11624 0.981322" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0428115 0.015 0.001" pos="0.0987132 -0.517501 0.829008" quat="0.605736 0.296839 0.195675 0.711816" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0914058 0.027628 0.001" pos="0.488205 -0.54385 0.697059" quat="0.94496 -0.175929 0.000646702 0.275861" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0407524 0.015 0.001" pos="-0.0399073 -0.568985 0.790642" quat="0.306734 -0.0416051 -0.0828497 0.947269" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.117782 0.05 0.001" pos="0.386095 -0.348646 0.691698" quat="0.923449 -0.195764 0.259207 0.204281" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.051316 0.0220263 0.001" pos="0.34704 -0.442322 0.69213" quat="0.729966 0.104659 0.18848 0.648592" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124119 0.0481309 0.001" pos="-0.123527 -0.23821 0.484722" quat="0.610044 0.2022 0.569394 0.512593" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0456426 0.0184823 0.001" pos="-0.125981 -0.379319 0.602333" quat="0.18105 -0.497485 0.0577348 -0.846402" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0538104 0.0172908 0.001" pos="-0.186805 -0.507663 0.648354" quat="0.45163 0.162714 -0.039855 0.876337" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0494615 0.0218112 0.001" pos="0.161504 -0.640968 0.755532" quat="0.964107 0.243078 0.0899872 -0.0575656" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0524698 0.020349 0.001" pos="-0.0287196 -0.622145 0.749035" quat="0.0448409 0.0561818 -0.465904 0.88191" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.12115 0.0472993 0.001" pos="0.0669866 -0.468053 0.771571" quat="0.664564 0.148548 -0.127792 0.721081" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0553255 0.0169419 0.001" pos="-0.0198164 -0.846483 0.645931" quat="0.175681 0.22168 -0.384791 -0.878596" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0604487 0.0206545 0.001" pos="-0.0472707 -0.658992 0.794915" quat="0.398741 0.113109 -0.181626 -0.891753" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.101826 0.0437161 0.001" pos="0.322017 -0.391031 0.827655" quat="0.98857 0.0329212 -0.146883 -0.00845432" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.116383 0.05 0.001" pos="-0.0560043 -0.7046 0.747076" quat="0.447837 0.0468432 -0.0568293 -0.891077" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110101 0.0374009 0.001" pos="0.321317 -0.290965 0.698867" quat="0.82612 -0.0684119 0.247609 0.501533" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0740641 0.0327917 0.001" pos="0.0122877 -0.866448 0.598057" quat="0.479156 0.344977 0.20925 -0.779496" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0758106 0.0287 0.001" pos="-0.113088 -0.361659 0.642185" quat="0.305028 -0.57551 -0.32198 -0.687077" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0542568 0.0177097 0.001" pos="-0.139027 -0.609734 0.625405" quat="0.728551 -0.192862 0.0481503 -0.655514" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0427184 0.0159847 0.001" pos="0.398639 -0.607611 0.75893" quat="0.615552 -0.453038 -0.414339 -0.494141" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0553188 0.016805 0.001" pos="0.335613 -0.397581 0.726867" quat="0.904887 -0.365543 0.213813 0.042924" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117395 0.0394655 0.001" pos="0.0216281 -0.239664 0.380449" quat="0.548026 -0.496745 0.220598 0.635805" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.041072 0.0161737 0.001" pos="0.0579868 -0.833868 0.61926" quat="0.81028 0.074154 0.401196 -0.4207" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0596014 0.0196354 0.001" pos="0.326552 -0.384476 0.798002" quat="0.966811 0.232374 -0.0337355 -0.100698" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0829288 0.0351281 0.001" pos="0.097524 -0.716236 0.715207" quat="0.74143 0.178357 -0.0241182 -0.646443" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0602139 0.0228341 0.001" pos="-0.00627741 -0.762277 0.691191" quat="0.111146 -0.406153 0.147509 -0.894945" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.113499 0.0411389 0.001" pos="0.0958329 -0.197003 0.519717" quat="0.920243 -0.0607765 -0.119742 0.367589" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0482787 0.0183604 0.001" pos="-0.197119 -0.5192 0.669215" quat="0.497735 0.022342 -0.321818 0.805105" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0871651 0.0382311 0.001" pos="-0.109974 -0.64197 0.677552" quat="0.679495 -0.493721 0.0447683 -0.540854" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0899353 0.0332254 0.001" pos="0.152408 -0.785985 0.654052" quat="0.868374 -0.376671 0.259928 -0.191006" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.072441 0.0247212 0.001" pos="0.283921 -0.248681 0.714129" quat="0.674022 -0.107864 0.122072 0.720526" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0742816 0.0331577 0.001" pos="-0.122787 -0.352371 0.530808" quat="0.210372 -0.0304457 -0.17232 0.961833" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.106216 0.0352713 0.001" pos="0.0572472 -0.702175 0.822689" quat="0.826554 -0.015346 -0.2343 -0.511544" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.11384 -0.317149 0.3" quat="0.972558 0 0 -0.232659" material="board"/>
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
    <body name="avocado" pos="-0.00383955 -0.357149 0.564434" quat="0.998929 -0.0425383 0.0182213 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202556 0.0202556 0.0258367" pos="0 0 -0.00863421" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0137399 0.0137399 0.0231164" pos="0 0 0.0113546" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0324709 -0.00212503 0.000262694 0.0537474" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00212503 0.000262694 0.0537474 -0.00850011 0.00105078 0.075024" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00850011 0.00105078 0.075024 -0.0191252 0.00236425 0.0963005" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00505714 -0.048394 0.547382" xyaxes="-0.997468 0.0711176 0 0.00289652 0.0406255 0.99917" fovy="69.4"/>
  </worldbody>
</mujoco>
