<mujoco model="hard-v2-018">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.321183" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.321183 -0.0673523 -0.516205 0.494386" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0673523 -0.516205 0.494386 -0.16901 -0.461322 0.570539" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.16901 -0.461322 0.570539 -0.212358 -0.420163 0.641706" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.16901 -0.461322 0.570539 -0.203077 -0.437033 0.645169" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.16901 -0.461322 0.570539 -0.209988 -0.376224 0.614526" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0673523 -0.516205 0.494386 -0.0582227 -0.509474 0.635504" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0582227 -0.509474 0.635504 -0.0835422 -0.46123 0.705405" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0582227 -0.509474 0.635504 -0.0700383 -0.448362 0.715961" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.321183 0.00529434 -0.583595 0.478588" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.00529434 -0.583595 0.478588 0.00426176 -0.705191 0.506601" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.00426176 -0.705191 0.506601 0.0202115 -0.776536 0.546648" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.00426176 -0.705191 0.506601 0.00177452 -0.770047 0.561446" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.00426176 -0.705191 0.506601 0.0283824 -0.772595 0.551524" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.00529434 -0.583595 0.478588 -0.0337452 -0.682523 0.494447" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0337452 -0.682523 0.494447 -0.0589781 -0.74916 0.539246" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0337452 -0.682523 0.494447 -0.0533039 -0.7493 0.464344" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.00529434 -0.583595 0.478588 0.0142185 -0.717648 0.497996" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0142185 -0.717648 0.497996 0.0170976 -0.806764 0.546892" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0142185 -0.717648 0.497996 0.0585542 -0.78722 0.498973" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0142185 -0.717648 0.497996 -0.00392828 -0.804213 0.534647" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.321183 0.103339 -0.623292 0.540011" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.103339 -0.623292 0.540011 0.220278 -0.656511 0.653653" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.220278 -0.656511 0.653653 0.279072 -0.721673 0.753587" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.220278 -0.656511 0.653653 0.268451 -0.63083 0.738725" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.220278 -0.656511 0.653653 0.302226 -0.63375 0.734932" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.103339 -0.623292 0.540011 0.209626 -0.775762 0.624899" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.209626 -0.775762 0.624899 0.238189 -0.859487 0.731644" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.209626 -0.775762 0.624899 0.249841 -0.874705 0.64585" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.321183 0.061329 -0.478055 0.506788" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.061329 -0.478055 0.506788 0.0407071 -0.423064 0.628066" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0407071 -0.423064 0.628066 0.037128 -0.407668 0.716738" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.0407071 -0.423064 0.628066 -0.00402509 -0.379733 0.6902" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="0.061329 -0.478055 0.506788 0.0916213 -0.399664 0.595851" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.0916213 -0.399664 0.595851 0.12708 -0.319951 0.638593" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.0916213 -0.399664 0.595851 0.127324 -0.376271 0.6653" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.061329 -0.478055 0.506788 0.0949988 -0.366254 0.606023" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0949988 -0.366254 0.606023 0.102809 -0.258971 0.629375" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0949988 -0.366254 0.606023 0.0871691 -0.273149 0.641494" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.321183 -0.00994856 -0.409829 0.575815" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.00994856 -0.409829 0.575815 -0.0740369 -0.275841 0.674632" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0740369 -0.275841 0.674632 -0.0787714 -0.23407 0.685152" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0740369 -0.275841 0.674632 -0.0721673 -0.23775 0.705577" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.0069282" fromto="-0.00994856 -0.409829 0.575815 0.0262442 -0.263335 0.702333" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0262442 -0.263335 0.702333 0.0532426 -0.241807 0.731043" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0262442 -0.263335 0.702333 0.0316933 -0.236516 0.712609" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="0.0262442 -0.263335 0.702333 0.0245617 -0.247399 0.752847" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.0069282" fromto="-0.00994856 -0.409829 0.575815 0.0432784 -0.392661 0.766496" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.004" fromto="0.0432784 -0.392661 0.766496 0.0451573 -0.411464 0.911735" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="0.0432784 -0.392661 0.766496 0.103432 -0.405179 0.898933" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="0.0432784 -0.392661 0.766496 0.0248172 -0.410423 0.89228" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.00402509 -0.379733 0.6902 -0.0128225 -0.331762 0.687529" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.123258 0.0427009 0.001" pos="-0.0280016 -0.520996 0.747107" quat="0.445 -0.25136 0.05633 -0.857683" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0796918 0.0257836 0.001" pos="0.252386 -0.943886 0.691971" quat="0.688851 0.319345 -0.00588393 -0.650744" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.053428 0.0168164 0.001" pos="0.244228 -0.570303 0.732228" quat="0.572139 -0.265222 -0.442961 0.63726" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0977527 0.0384505 0.001" pos="0.197209 -0.723539 0.819237" quat="0.0646841 -0.43657 0.0328234 -0.896742" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0871129 0.0297131 0.001" pos="0.0486942 -0.511021 0.908183" quat="0.719785 -0.0123708 -0.0632278 -0.691201" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.111841 0.0467633 0.001" pos="0.0536465 -0.298124 0.939544" quat="0.691624 0.362501 0.019533 0.624394" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0459042 0.0178308 0.001" pos="0.186221 -0.370249 0.651011" quat="0.831451 -0.540566 0.072006 0.106267" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0543351 0.0219993 0.001" pos="0.292739 -0.896992 0.596147" quat="0.871548 0.223056 0.341679 -0.271856" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0980999 0.0391225 0.001" pos="-0.0352865 -0.761291 0.626304" quat="0.271237 -0.46655 -0.259308 -0.80095" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.119037 0.0465261 0.001" pos="0.255761 -0.575638 0.846422" quat="0.344477 0.456081 -0.135904 0.809232" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0678216 0.0245437 0.001" pos="0.285692 -0.905505 0.686775" quat="0.896116 0.0852537 0.165899 -0.402722" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0803906 0.0318129 0.001" pos="-0.262129 -0.404932 0.558716" quat="0.245876 -0.187441 0.0890171 0.94683" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0578617 0.0174028 0.001" pos="-0.259474 -0.381999 0.667693" quat="0.184718 -0.355379 -0.33232 -0.853902" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.115797 0.0463218 0.001" pos="-0.0738554 -0.861585 0.522671" quat="0.379474 0.00362767 0.209062 -0.901265" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.105311 0.0434985 0.001" pos="0.0168925 -0.811905 0.640869" quat="0.752916 0.0242124 -0.642032 -0.142575" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0458646 0.0200001 0.001" pos="0.0796258 -0.343966 0.867217" quat="0.715409 0.0122232 -0.263404 0.647039" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0791871 0.0355012 0.001" pos="0.123747 -0.211749 0.67814" quat="0.939704 0.0624513 0.295224 0.16093" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0852055 0.0379432 0.001" pos="0.0190707 -0.210088 0.694769" quat="0.964876 -0.165242 -0.0307715 0.201896" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0683792 0.0290917 0.001" pos="-0.0121952 -0.803993 0.478414" quat="0.54294 0.244311 0.175095 -0.784136" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0957442 0.0405923 0.001" pos="0.337144 -0.594976 0.660869" quat="0.928525 0.241286 0.216072 0.181481" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0535474 0.0238209 0.001" pos="-0.134312 -0.231356 0.688072" quat="0.219598 0.0859941 0.274397 0.932249" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0414162 0.0160263 0.001" pos="-0.237327 -0.374649 0.619621" quat="0.472755 -0.234953 -0.00802933 0.849256" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0584241 0.0212732 0.001" pos="-0.142223 -0.215834 0.707677" quat="0.242538 0.0576 -0.486403 0.837419" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0875995 0.0302331 0.001" pos="0.197256 -0.365164 0.887865" quat="0.852183 0.480644 0.145936 0.146519" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112246 0.0473789 0.001" pos="0.0207927 -0.812632 0.382551" quat="0.844159 0.28027 0.254773 -0.379388" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0464641 0.0158948 0.001" pos="0.083384 -0.39553 0.890941" quat="0.953042 -0.188035 -0.232454 0.048156" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107966 0.0441987 0.001" pos="-0.128542 -0.50852 0.803297" quat="0.321072 -0.395619 -0.107434 -0.853731" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0786209 0.0273417 0.001" pos="-0.0103577 -0.409417 0.717693" quat="0.858598 0.367139 0.0157291 0.35745" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0594858 0.0197189 0.001" pos="0.300037 -0.676204 0.808734" quat="0.800444 0.00430963 -0.460408 0.383791" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0419769 0.015 0.001" pos="0.247026 -0.76649 0.768107" quat="0.443285 -0.149259 0.0101456 -0.883808" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0589865 0.0245284 0.001" pos="0.0254345 -0.410163 0.896058" quat="0.00276628 -0.364484 0.176798 -0.914268" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0970366 0.0301817 0.001" pos="0.035744 -0.225923 0.557527" quat="0.399572 -0.226177 0.243122 0.854446" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0763635 0.0334476 0.001" pos="0.205144 -0.423801 0.670974" quat="0.95332 -0.130628 0.00472666 -0.272205" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0587222 0.0198263 0.001" pos="-0.00451265 -0.791091 0.445819" quat="0.847783 -0.299885 0.300895 -0.317484" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0654687 0.027277 0.001" pos="0.204416 -0.934488 0.674794" quat="0.462588 -0.0613072 -0.277483 -0.839796" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0979086 0.0353653 0.001" pos="-0.0627439 -0.732924 0.363744" quat="0.0436692 0.652005 -0.00133863 -0.756955" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0987526 0.0378411 0.001" pos="0.229842 -0.719434 0.784407" quat="0.342451 -0.547527 0.159878 -0.746579" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.110104 0.0437834 0.001" pos="0.329047 -0.643397 0.83741" quat="0.819845 0.166093 -0.318263 0.446067" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.101174 0.0398608 0.001" pos="-0.0873739 -0.838593 0.532283" quat="0.33738 0.0499025 0.237494 -0.90955" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120627 0.0496436 0.001" pos="-0.335768 -0.426737 0.619616" quat="-0.00230545 -0.100957 -0.401151 0.910428" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0407415 0.0180844 0.001" pos="0.214444 -0.908477 0.719677" quat="0.53457 0.0352976 0.14588 -0.83169" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.121071 0.0467091 0.001" pos="0.0946572 -0.80598 0.649069" quat="0.331101 -0.822906 -0.115454 -0.447066" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.112241 0.0368333 0.001" pos="-0.121394 -0.82079 0.570282" quat="0.118021 -0.136826 -0.160047 -0.97043" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0697911 0.0306901 0.001" pos="0.0522944 -0.489419 0.906213" quat="0.618208 0.529006 -0.448949 -0.369345" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.11816 0.0366361 0.001" pos="0.171413 -0.495755 0.832214" quat="0.860372 -0.322253 0.19292 -0.344522" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.123952 0.0404035 0.001" pos="0.220192 -0.265239 0.553577" quat="0.756123 -0.5192 0.138035 0.373705" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.09498 0.0396114 0.001" pos="-0.153304 -0.779953 0.430345" quat="0.177416 0.117877 0.242371 -0.946512" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0458274 0.0164608 0.001" pos="-0.00132194 -0.371814 0.89007" quat="0.336188 0.0969792 -0.240706 0.905336" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0622801 0.027612 0.001" pos="-0.0135991 -0.809222 0.523873" quat="0.816646 -0.352353 0.274102 -0.365793" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0843475 0.0364336 0.001" pos="-0.0913695 -0.355404 0.649592" quat="0.167878 -0.179517 0.204099 0.947594" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0720724 0.02771 0.001" pos="-0.0674273 -0.773144 0.506923" quat="0.292643 0.0846824 0.0556755 -0.950836" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0626458 0.0273902 0.001" pos="0.170157 -0.236883 0.647509" quat="0.89015 -0.381754 -0.205909 0.139634" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0735995 0.0280891 0.001" pos="0.256994 -0.693717 0.800076" quat="0.623474 -0.215918 -0.31983 -0.679977" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0942914 0.0320478 0.001" pos="0.395957 -0.620585 0.680292" quat="0.961897 0.0597573 0.262756 0.0462944" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0933359 0.0351912 0.001" pos="-0.07108 -0.829021 0.600075" quat="0.0937526 -0.291807 0.14578 -0.940642" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122549 0.0424926 0.001" pos="-0.0418577 -0.792059 0.661384" quat="0.237088 -0.449113 -0.202134 -0.837394" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.110937 0.0392628 0.001" pos="0.392594 -0.743557 0.708533" quat="0.875825 0.443684 0.095379 -0.164249" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.121274 0.0423964 0.001" pos="-0.186035 -0.383691 0.660091" quat="0.306743 -0.172781 0.0148727 0.93586" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0597552 0.018855 0.001" pos="-0.109057 -0.787077 0.498716" quat="0.321238 0.248705 0.145469 -0.902103" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.12494 0.05 0.001" pos="0.252937 -0.583377 0.855831" quat="0.405855 0.398966 -0.319576 0.757614" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0648277 0.0225773 0.001" pos="-0.149503 -0.391443 0.682903" quat="0.881535 -0.241772 -0.331979 0.232877" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.113589 0.0447578 0.001" pos="0.0604322 -0.125028 0.683996" quat="0.732709 0.111164 0.309226 0.595952" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0613812 0.0206041 0.001" pos="0.200298 -0.610111 0.755345" quat="0.232518 0.348033 -0.0308478 0.907666" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.113634 0.0381073 0.001" pos="0.123835 -0.315206 0.73028" quat="0.88063 -0.246405 -0.18342 0.36074" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.103101 0.0326776 0.001" pos="0.153753 -0.451714 0.930083" quat="0.955934 0.214831 -0.13149 -0.150825" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0496398 0.0215752 0.001" pos="-0.00464139 -0.82254 0.525023" quat="0.66322 0.100775 0.31069 -0.67339" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0938753 0.0378969 0.001" pos="0.142314 -0.210872 0.575597" quat="0.834225 0.232888 0.421175 0.269152" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0468264 0.015 0.001" pos="-0.0627424 -0.814011 0.537766" quat="0.113496 -0.0566997 0.122395 -0.984339" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0526809 0.0161558 0.001" pos="0.121572 -0.343953 0.87624" quat="0.84824 0.158994 0.00480689 0.505159" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0637603 0.0251193 0.001" pos="0.0762183 -0.22281 0.581918" quat="0.62792 -0.190254 0.41044 0.633292" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0834902 0.0375214 0.001" pos="0.00982082 -0.829684 0.479665" quat="0.377234 0.552144 -0.258001 -0.697328" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.115735 0.0388991 0.001" pos="-0.0101356 -0.876545 0.468105" quat="0.514568 0.34519 0.0587063 -0.782699" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0603177 0.0222589 0.001" pos="0.0366168 -0.182834 0.71724" quat="0.698879 -0.291074 -0.214071 0.617266" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0711091 0.0292065 0.001" pos="0.0991371 -0.221674 0.763785" quat="0.939558 -0.0958027 -0.323099 0.0604977" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104075 0.0372865 0.001" pos="-0.0256454 -0.735829 0.641463" quat="0.753662 -0.197927 -0.595031 -0.196868" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0939743 0.0391285 0.001" pos="0.100767 -0.169723 0.758725" quat="0.91168 -0.135973 -0.0859754 0.3781" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.110178 0.0341865 0.001" pos="0.214897 -0.227239 0.634417" quat="0.976501 -0.00228849 -0.0390229 0.211939" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0898717 0.0366493 0.001" pos="-0.298182 -0.481119 0.64825" quat="0.210262 -0.0485213 0.152681 -0.964429" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.098078 0.0320701 0.001" pos="0.120179 -0.806415 0.537353" quat="0.976549 0.0899829 -0.0768236 -0.179869" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0407389 0.015 0.001" pos="0.0865784 -0.393595 0.837701" quat="0.945962 0.238303 -0.193662 0.104223" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.065732 0.0238185 0.001" pos="-0.166714 -0.439204 0.698888" quat="0.82618 0.222262 -0.514882 0.0540641" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.119491 0.05 0.001" pos="-0.189709 -0.537082 0.734046" quat="0.537275 -0.510913 0.0227573 -0.67066" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0432515 0.0174498 0.001" pos="-0.0718103 -0.223549 0.73428" quat="0.723481 0.151087 -0.540306 0.402267" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0498715 0.0189132 0.001" pos="-0.0691653 -0.202363 0.631898" quat="0.624124 -0.422766 0.216976 0.620209" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0758699 0.0335527 0.001" pos="0.0904558 -0.219832 0.552541" quat="0.587233 -0.303314 0.353492 0.661968" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.100049 0.0310131 0.001" pos="0.335493 -0.84687 0.683163" quat="0.959782 -0.172708 -0.191847 -0.11039" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0952335 0.0359087 0.001" pos="-0.02641 -0.189531 0.765758" quat="0.817156 0.25683 -0.334151 0.39324" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0559289 0.0203837 0.001" pos="0.0142176 -0.828964 0.486687" quat="0.525633 0.0713522 0.0459234 -0.846469" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0700188 0.0218656 0.001" pos="-0.0561235 -0.410371 0.875096" quat="0.0401345 -0.0295637 -0.49122 -0.869608" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.085887 0.036489 0.001" pos="-0.136572 -0.499109 0.761596" quat="0.13706 -0.37232 0.164556 -0.903058" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.105983 0.0325009 0.001" pos="-0.0247664 -0.51369 0.865159" quat="0.523271 -0.0365803 0.0142161 -0.851262" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117474 0.05 0.001" pos="0.0273973 -0.339328 0.985141" quat="-0.0994801 0.450693 0.677795 0.57234" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115608 0.0467853 0.001" pos="0.0202236 -0.836421 0.657897" quat="0.764235 -0.0846656 -0.59463 -0.234928" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0961524 0.0322118 0.001" pos="0.148661 -0.235517 0.726095" quat="0.871022 -0.133904 -0.45602 0.124242" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0636651 0.0229441 0.001" pos="0.0816254 -0.344326 0.720951" quat="0.874475 -0.129288 -0.136587 0.447128" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119151 0.0410237 0.001" pos="-0.330301 -0.464248 0.61348" quat="0.118546 0.0479113 -0.120561 -0.984437" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109257 0.0337196 0.001" pos="-0.0714858 -0.882566 0.503919" quat="0.337099 0.172948 0.0385784 -0.924643" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0487519 0.020475 0.001" pos="0.000295152 -0.455586 0.921977" quat="0.381343 -0.0522252 -0.0847922 -0.919054" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.117593 0.0483456 0.001" pos="-0.179206 -0.735321 0.589155" quat="0.0898528 0.184078 -0.245958 0.947389" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.107575 0.0419393 0.001" pos="0.126992 -0.293198 0.829304" quat="0.862042 -0.116743 -0.144646 0.471521" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0715793 0.0294278 0.001" pos="-0.0632242 -0.349391 0.639293" quat="0.282079 -0.188784 0.218625 0.914874" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0403858 0.0157184 0.001" pos="0.131387 -0.256193 0.622172" quat="0.934753 -0.117324 0.0895907 0.323181" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0859147 0.0348717 0.001" pos="-0.222812 -0.524575 0.68246" quat="0.52189 -0.314146 -0.00747027 -0.793024" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0401001 0.015 0.001" pos="-0.0654601 -0.777389 0.495462" quat="0.598426 0.200367 0.296596 -0.716778" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.10023 0.0391161 0.001" pos="-0.0001566 -0.781159 0.662835" quat="0.313278 -0.527278 -0.350159 -0.707971" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0502365 0.0194689 0.001" pos="-0.0605042 -0.401509 0.674744" quat="0.121796 0.040463 0.0662456 -0.989515" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0403709 0.015 0.001" pos="0.0192174 -0.814828 0.491425" quat="0.635626 0.352929 0.165894 -0.666258" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.100023 0.0338733 0.001" pos="0.306499 -0.524169 0.719749" quat="0.816388 0.0226014 0.113219 0.565845" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0471222 0.018552 0.001" pos="-0.0206448 -0.80184 0.458682" quat="0.857148 0.167806 -0.0418097 -0.48517" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0752964 0.0226256 0.001" pos="0.139996 -0.35779 0.703444" quat="0.783412 0.226707 -0.555556 0.161948" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.100893 0.0319349 0.001" pos="0.08932 -0.515329 0.906664" quat="0.811945 -0.179715 0.0521668 -0.552925" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0996616 0.0426564 0.001" pos="0.0505805 -0.236145 0.654449" quat="0.40539 0.0490396 -0.0613853 0.910761" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.121996 0.045626 0.001" pos="0.0284859 -0.901951 0.562997" quat="0.570822 -0.267428 -0.0465897 -0.774903" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0875708 0.0319965 0.001" pos="-0.128536 -0.453539 0.707985" quat="0.907962 -0.111399 -0.38718 -0.115266" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0981193 0.0398742 0.001" pos="0.0126536 -0.289577 0.632494" quat="0.653089 -0.249743 -0.0622034 0.712203" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0799424 0.0267055 0.001" pos="0.00866068 -0.298942 0.650458" quat="0.707348 0.077931 0.249641 0.656708" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.10397 0.0345361 0.001" pos="0.09709 -0.157257 0.741261" quat="0.806333 -0.390708 -0.204709 0.394041" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0831028 0.034611 0.001" pos="-0.080545 -0.167562 0.642046" quat="0.628605 -0.25471 0.152198 0.718898" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0488085 0.0200293 0.001" pos="0.0134945 -0.318402 0.688447" quat="0.748574 -0.277344 -0.193012 0.570495" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0692144 0.029569 0.001" pos="0.347672 -0.75718 0.720041" quat="0.891219 0.336189 0.117525 -0.280879" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.118782 0.05 0.001" pos="0.0506975 -0.408821 0.757878" quat="0.954599 -0.199954 -0.188278 0.115372" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0873656 0.0283606 0.001" pos="0.0537457 -0.405759 0.719845" quat="0.055147 -0.448268 0.119911 -0.884102" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0829145 0.0289998 0.001" pos="0.268262 -0.807541 0.715879" quat="0.697577 -0.00123474 0.175373 -0.694715" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.108864 0.0435688 0.001" pos="0.373723 -0.569862 0.663407" quat="0.891151 0.236283 0.315327 0.22492" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.105229 0.0466627 0.001" pos="-0.00678405 -0.871966 0.493701" quat="0.494232 0.330888 -0.0505831 -0.802303" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0756112 0.0294894 0.001" pos="0.0673201 -0.49765 0.913277" quat="0.775464 -0.146796 0.0453651 -0.612412" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0612443 0.0233529 0.001" pos="0.120321 -0.249378 0.705907" quat="0.844991 0.0582796 -0.484876 0.217922" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0801618 0.0275137 0.001" pos="-0.134738 -0.452143 0.705045" quat="0.898729 0.168824 -0.404661 0.00580372" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0554122 0.0211217 0.001" pos="0.104083 -0.774875 0.531217" quat="0.909812 -0.32687 -0.194856 -0.165621" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.106887 0.0329074 0.001" pos="0.343333 -0.848032 0.59433" quat="0.978612 -0.0689104 0.179162 -0.0739649" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0525298 0.0164556 0.001" pos="-0.0464386 -0.803044 0.501728" quat="0.547577 0.53658 -0.126103 -0.629555" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0531533 0.0221085 0.001" pos="0.0648957 -0.782027 0.569501" quat="0.967463 0.156472 -0.142982 -0.138156" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0556818 0.0199512 0.001" pos="0.10281 -0.286381 0.742321" quat="0.94532 -0.0231344 -0.126022 -0.299921" material="leaf"/>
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
    <body name="avocado" pos="-0.0107547 -0.342358 0.581715" quat="0.997573 -0.0329225 0.0613508 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216841 0.0216841 0.0269422" pos="0 0 -0.00917658" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0146089 0.0146089 0.0240509" pos="0 0 0.0120678" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0341188 -0.00167191 0.000403413 0.057823" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00167191 0.000403413 0.057823 -0.00668763 0.00161365 0.0815272" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00668763 0.00161365 0.0815272 -0.0150472 0.00363072 0.105231" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00203719 -0.0583495 0.612074" xyaxes="-0.998631 0.0522998 0 -0.00928359 -0.177264 0.98412" fovy="69.4"/>
  </worldbody>
</mujoco>
