<mujoco model="hard-v1-144">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.247933" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.247933 0.0418626 -0.617521 0.494494" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0418626 -0.617521 0.494494 0.0746735 -0.546878 0.675744" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0746735 -0.546878 0.675744 0.045635 -0.488036 0.790255" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0746735 -0.546878 0.675744 0.144975 -0.548249 0.810818" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0418626 -0.617521 0.494494 0.00171669 -0.680776 0.698813" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.00171669 -0.680776 0.698813 -0.0870253 -0.684096 0.82647" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.00171669 -0.680776 0.698813 -0.068453 -0.701232 0.816075" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.00171669 -0.680776 0.698813 -0.0415073 -0.656823 0.839578" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.247933 0.0205759 -0.459727 0.462866" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0205759 -0.459727 0.462866 -0.0139599 -0.449848 0.615778" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0139599 -0.449848 0.615778 -0.0397926 -0.393404 0.70063" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0139599 -0.449848 0.615778 -0.0495273 -0.461799 0.716136" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0139599 -0.449848 0.615778 -0.0341845 -0.479144 0.721063" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0205759 -0.459727 0.462866 0.016687 -0.490377 0.618398" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="0.016687 -0.490377 0.618398 0.0314986 -0.523043 0.716266" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="0.016687 -0.490377 0.618398 0.0559752 -0.510635 0.717468" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="0.016687 -0.490377 0.618398 0.0402136 -0.516963 0.723774" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.0205759 -0.459727 0.462866 -0.00457748 -0.452439 0.600438" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.00457748 -0.452439 0.600438 0.0137325 -0.448676 0.698837" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.00457748 -0.452439 0.600438 -0.0248238 -0.47355 0.698395" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.247933 -0.0824449 -0.57875 0.387829" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0824449 -0.57875 0.387829 -0.197136 -0.560066 0.427747" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.197136 -0.560066 0.427747 -0.289428 -0.571124 0.459262" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.197136 -0.560066 0.427747 -0.275424 -0.548383 0.420406" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0824449 -0.57875 0.387829 -0.104057 -0.586288 0.507457" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.104057 -0.586288 0.507457 -0.156476 -0.562839 0.553513" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.104057 -0.586288 0.507457 -0.155901 -0.561488 0.563575" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.104057 -0.586288 0.507457 -0.148514 -0.606411 0.566449" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0824449 -0.57875 0.387829 -0.19838 -0.575913 0.409435" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.19838 -0.575913 0.409435 -0.282835 -0.559878 0.392705" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.19838 -0.575913 0.409435 -0.271122 -0.559592 0.457482" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.0121566 -0.449 0.690367 0.0271874 -0.409992 0.686079" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0631326 0.0281331 0.001" pos="0.114648 -0.606476 0.85318" quat="0.464697 -0.299973 -0.0464216 -0.831816" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0491517 0.017427 0.001" pos="-0.304271 -0.577485 0.371047" quat="0.459891 0.252311 0.434995 -0.73186" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0405791 0.015 0.001" pos="0.165624 -0.598511 0.80987" quat="0.836645 -0.0963905 0.0183023 -0.538887" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.102068 0.035373 0.001" pos="-0.361278 -0.557696 0.369249" quat="-0.00382819 -0.423874 -0.139585 0.894892" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.10382 0.031356 0.001" pos="-0.262454 -0.605659 0.535055" quat="0.227193 -0.00106915 0.532092 -0.815635" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0812439 0.033586 0.001" pos="-0.117398 -0.692795 0.786712" quat="0.139204 -0.0209117 0.11065 -0.98384" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.071342 0.0247714 0.001" pos="-0.270797 -0.609405 0.519647" quat="0.537255 -0.364335 -0.292983 -0.701982" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.092109 0.0360118 0.001" pos="-0.044866 -0.532293 0.826632" quat="0.189838 -0.203692 0.126998 -0.95202" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0783732 0.0276392 0.001" pos="0.0203183 -0.596717 0.875403" quat="0.744197 0.526534 0.0321317 0.409756" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0507832 0.0194351 0.001" pos="-0.0181698 -0.683035 0.834763" quat="0.878986 -0.0766867 -0.468751 -0.0421419" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0728848 0.0221585 0.001" pos="0.0525353 -0.471266 0.716976" quat="0.883109 0.407067 -0.221124 0.0742944" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0624842 0.022293 0.001" pos="0.116437 -0.615386 0.822993" quat="0.624042 0.0268654 -0.383949 -0.680024" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.113716 0.0457255 0.001" pos="-0.314138 -0.511856 0.50485" quat="0.183232 0.336222 0.00869344 0.923745" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0407564 0.0178864 0.001" pos="0.0189676 -0.493628 0.709462" quat="0.863832 0.422594 -0.248654 -0.115674" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0913866 0.0319126 0.001" pos="-0.0649182 -0.456307 0.782667" quat="0.510456 -0.348352 -0.245681 -0.746811" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0447275 0.0182252 0.001" pos="-0.0211947 -0.427316 0.7417" quat="0.744436 -0.277846 -0.397956 -0.458528" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0840832 0.0294116 0.001" pos="-0.305172 -0.498201 0.318445" quat="0.271929 -0.559766 -0.186736 0.760162" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0984536 0.0339243 0.001" pos="-0.13822 -0.451854 0.586802" quat="0.724529 0.230171 0.0641031 0.646505" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0480188 0.0175901 0.001" pos="0.127871 -0.493039 0.829182" quat="0.524526 0.359644 0.0997498 0.765231" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.124532 0.0448505 0.001" pos="-0.0983668 -0.476083 0.63353" quat="0.806347 0.0115191 -0.412634 0.423563" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0686126 0.0229759 0.001" pos="0.0387274 -0.522026 0.718396" quat="0.920941 -0.160211 -0.103505 -0.339832" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.060816 0.0256171 0.001" pos="-0.0193696 -0.694128 0.851561" quat="0.86446 -0.168351 -0.442111 -0.170013" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.115593 0.0435108 0.001" pos="-0.344267 -0.638566 0.396293" quat="0.347447 0.0438048 0.381419 -0.8555" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.109344 0.0468812 0.001" pos="-0.0402216 -0.356858 0.719757" quat="0.639556 0.0395984 -0.298428 0.707347" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0677104 0.0270469 0.001" pos="0.0857624 -0.41506 0.686477" quat="0.928235 -0.304449 -0.0920594 0.192914" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0418691 0.0172039 0.001" pos="-0.0298998 -0.533938 0.71307" quat="0.723797 0.040989 -0.0289805 -0.688185" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0828821 0.036782 0.001" pos="0.052876 -0.501561 0.759778" quat="0.963274 -0.129711 -0.185924 -0.143913" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.10446 0.0362518 0.001" pos="0.0295122 -0.389255 0.75223" quat="0.842128 0.163416 -0.258615 0.44411" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0473327 0.015 0.001" pos="-0.193233 -0.605091 0.535573" quat="0.302956 -0.0593316 0.331065 -0.89168" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0511695 0.0209042 0.001" pos="-0.00333097 -0.606004 0.845378" quat="0.864053 -0.0942542 -0.223247 0.441237" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0801171 0.0246628 0.001" pos="-0.100659 -0.593915 0.839584" quat="0.501934 0.373723 0.295022 0.722049" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0714475 0.0275197 0.001" pos="-0.16756 -0.694414 0.796791" quat="0.0135757 0.184425 -0.253696 -0.949443" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.104145 0.0361992 0.001" pos="0.0816695 -0.41734 0.774293" quat="0.820482 0.0279547 -0.24075 0.517752" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0916176 0.0380344 0.001" pos="0.210017 -0.604321 0.748191" quat="0.883315 0.368898 -0.0297681 -0.28772" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0802259 0.0283501 0.001" pos="0.0252264 -0.559204 0.845247" quat="0.361169 -0.499853 0.136542 -0.775281" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0785494 0.0306034 0.001" pos="0.020467 -0.538537 0.716272" quat="0.716005 -0.177879 -0.0249359 -0.674592" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.048815 0.0210552 0.001" pos="0.130036 -0.493958 0.840846" quat="0.529103 0.320943 0.0314343 0.784893" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0875984 0.0329141 0.001" pos="-0.341933 -0.48179 0.420848" quat="0.433528 0.137662 -0.0314153 0.890009" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0716218 0.0250754 0.001" pos="0.150273 -0.628905 0.777202" quat="0.813172 0.0531783 -0.113961 -0.568274" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0424785 0.0160164 0.001" pos="-0.00220522 -0.551203 0.681724" quat="0.481974 -0.0224142 -0.146927 -0.863488" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.100435 0.0359499 0.001" pos="-0.00681495 -0.582841 0.681648" quat="0.745497 0.0273544 -0.0664908 -0.66262" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0438769 0.015 0.001" pos="-0.0271461 -0.513405 0.72794" quat="0.743036 -0.346048 0.061172 -0.569566" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.094334 0.0389562 0.001" pos="0.00799196 -0.315993 0.645696" quat="0.817304 0.0326074 0.130884 0.560197" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0771421 0.0325565 0.001" pos="-0.00508266 -0.56434 0.715942" quat="0.802935 0.0553538 -0.0718068 -0.58913" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0538215 0.0197688 0.001" pos="-0.12272 -0.742855 0.82336" quat="0.486978 0.059352 -0.0595566 -0.869358" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0535276 0.0213367 0.001" pos="-0.0865933 -0.502108 0.694592" quat="0.203091 -0.0753639 0.408813 -0.886536" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100628 0.0366598 0.001" pos="0.114445 -0.448718 0.854006" quat="0.466646 0.416061 0.18221 0.758903" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.058585 0.017653 0.001" pos="-0.135614 -0.498731 0.538267" quat="0.694542 0.128433 0.0980588 0.701071" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0573952 0.0254798 0.001" pos="0.0305981 -0.488078 0.752119" quat="0.961444 -0.151817 -0.207776 -0.0969843" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.072784 0.0222246 0.001" pos="0.215338 -0.532072 0.76488" quat="0.98933 -0.0111539 0.111706 0.0928573" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0999595 0.0310997 0.001" pos="-0.312859 -0.534604 0.31259" quat="0.125088 -0.56704 0.0731851 0.810841" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.107561 0.0468511 0.001" pos="-0.0856127 -0.811614 0.777147" quat="0.584609 0.057177 -0.0502029 -0.807739" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.100174 0.0397446 0.001" pos="-0.14433 -0.453014 0.730216" quat="0.126875 0.00634258 -0.504038 0.854288" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0864479 0.0362688 0.001" pos="0.0300022 -0.350243 0.717217" quat="0.75332 0.112676 -0.0234033 0.647507" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.108487 0.0374546 0.001" pos="0.20969 -0.445835 0.803815" quat="0.797889 0.378408 0.195093 0.426755" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0644031 0.0242432 0.001" pos="0.076133 -0.588179 0.816402" quat="0.278439 -0.373506 0.0216019 -0.884589" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0831151 0.0275519 0.001" pos="-0.213776 -0.544102 0.481384" quat="0.214177 -0.256791 0.22409 0.915407" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0895672 0.0274069 0.001" pos="-0.010095 -0.576448 0.703609" quat="0.722042 -0.217025 0.144784 -0.640775" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0684427 0.0256999 0.001" pos="-0.0860519 -0.780428 0.808203" quat="0.604301 -0.0536882 0.0751308 -0.791387" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0886838 0.0388753 0.001" pos="-0.24494 -0.559839 0.499518" quat="0.0335371 -0.268834 0.065984 0.960338" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.118892 0.05 0.001" pos="0.0801479 -0.532266 0.766156" quat="0.899997 0.341996 -0.236683 -0.13048" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0493445 0.0220693 0.001" pos="0.0857403 -0.478483 0.67142" quat="0.97774 0.0735486 -0.0628791 0.186176" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0960864 0.0361452 0.001" pos="-0.0756128 -0.578677 0.776525" quat="0.561037 0.156274 0.0819232 0.808767" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.116552 0.047324 0.001" pos="-0.0333765 -0.584202 0.779998" quat="0.150664 -0.371071 0.423631 -0.812492" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0513417 0.0186128 0.001" pos="-0.0915555 -0.629938 0.806732" quat="0.244102 -0.050907 0.00337725 0.968406" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0579081 0.0238765 0.001" pos="-0.310938 -0.574652 0.528835" quat="0.380256 -0.455951 -0.483422 -0.643286" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.114128 0.044447 0.001" pos="-0.103552 -0.305641 0.637672" quat="0.350758 -0.331847 -0.277669 0.83051" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0404408 0.0174067 0.001" pos="0.0312261 -0.571373 0.725112" quat="0.643072 -0.0875573 0.0686519 -0.75768" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.122179 0.0390733 0.001" pos="0.0161966 -0.636189 0.705308" quat="0.627178 -0.111783 0.0036607 -0.770804" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.111515 0.0442961 0.001" pos="-0.34677 -0.481169 0.527279" quat="0.465889 0.237337 -0.149462 0.839214" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.04944 0.0170049 0.001" pos="-0.321036 -0.556371 0.416854" quat="-0.15699 -0.296751 -0.504912 0.795209" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.098701 0.0329047 0.001" pos="-0.0801398 -0.39941 0.732209" quat="0.281751 0.132731 -0.280105 0.908042" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0646196 0.0248736 0.001" pos="-0.105676 -0.614446 0.591048" quat="0.196661 -0.721453 0.112715 -0.654312" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0497828 0.0190809 0.001" pos="-0.112438 -0.520412 0.558171" quat="0.751376 0.228525 -0.124283 0.606435" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0599591 0.0217409 0.001" pos="-0.130942 -0.530052 0.614362" quat="0.803171 -0.105392 -0.548128 0.208241" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.112866 0.0447169 0.001" pos="-0.087417 -0.602098 0.678691" quat="0.839885 0.183041 -0.494703 0.127896" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0531576 0.0162705 0.001" pos="0.1305 -0.521893 0.715788" quat="0.893298 0.363763 -0.148238 0.218449" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0428761 0.015 0.001" pos="-0.201545 -0.597073 0.56361" quat="0.325055 0.00402486 -0.0126472 -0.945602" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0694765 0.0250237 0.001" pos="0.00879698 -0.550044 0.710824" quat="0.833264 0.0683146 -0.131948 -0.532536" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.123174 0.0396728 0.001" pos="0.0833472 -0.458289 0.790657" quat="0.958447 -0.0817541 -0.267522 0.0559187" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0927056 0.0380409 0.001" pos="-0.196347 -0.470966 0.51389" quat="0.538129 -0.159135 0.0988042 0.821785" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0616025 0.0216972 0.001" pos="-0.00357781 -0.59478 0.787723" quat="0.776055 -0.11687 -0.204437 0.585052" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0921785 0.0290773 0.001" pos="0.0326915 -0.440939 0.78165" quat="0.934829 -0.0982571 -0.334189 0.0689703" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.106308 0.0457776 0.001" pos="-0.35537 -0.637242 0.420242" quat="0.396845 -0.00863783 0.0247297 -0.917512" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0677079 0.0284973 0.001" pos="0.0206575 -0.700354 0.862214" quat="0.826742 0.37904 -0.403318 -0.100801" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0911836 0.0291672 0.001" pos="-0.122905 -0.427242 0.736091" quat="0.247842 0.106993 -0.0674422 0.960509" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0478218 0.0199519 0.001" pos="-0.10663 -0.749577 0.803752" quat="0.39577 0.198792 -0.192061 -0.875763" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0464622 0.0152262 0.001" pos="-0.0192799 -0.63916 0.779925" quat="0.736204 -0.0844237 -0.45381 0.494907" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.102865 0.0449471 0.001" pos="-0.256948 -0.559014 0.492007" quat="-0.0506489 -0.266869 -0.2378 0.932559" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0473199 0.0210946 0.001" pos="-0.0129402 -0.507447 0.753038" quat="0.118819 0.25565 -0.16671 0.944846" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0549345 0.0182351 0.001" pos="-0.00972623 -0.472649 0.751796" quat="0.21631 -0.0832205 -0.0232029 0.972495" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0716319 0.0282431 0.001" pos="0.00969658 -0.709718 0.880682" quat="0.846521 -0.250292 -0.220158 -0.415075" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0686638 0.0255535 0.001" pos="0.0430321 -0.429736 0.727395" quat="0.549778 -0.343937 -0.229128 0.725915" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0431405 0.0182978 0.001" pos="-0.189412 -0.589061 0.531558" quat="0.138214 -0.109653 0.303256 0.936434" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0846606 0.0288962 0.001" pos="-0.203928 -0.493955 0.512962" quat="0.443992 -0.15859 0.17342 0.864665" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121025 0.05 0.001" pos="-0.0911821 -0.480694 0.73464" quat="-0.0072787 0.276165 0.369279 0.887306" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.04408 0.0162334 0.001" pos="0.110242 -0.575704 0.849936" quat="0.433171 -0.135699 -0.542962 -0.706499" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.119252 0.0439428 0.001" pos="0.148158 -0.505067 0.875241" quat="0.937573 -0.0527956 -0.332725 -0.0863902" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0602641 0.0226291 0.001" pos="-0.335123 -0.612742 0.381042" quat="0.376114 0.10573 -0.0523384 -0.919032" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0706289 0.0265619 0.001" pos="-0.017953 -0.466554 0.752091" quat="0.433406 -0.00493826 -0.672623 0.599761" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0899896 0.0287988 0.001" pos="-0.133093 -0.36457 0.670823" quat="0.135164 -0.144957 -0.335598 0.920919" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0551072 0.0167405 0.001" pos="0.0992322 -0.496817 0.834586" quat="0.926527 0.15427 -0.342985 -0.0104835" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0410004 0.0183715 0.001" pos="0.0913797 -0.504595 0.70938" quat="0.996865 0.0112096 -0.0366671 0.0692161" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0529816 0.0199936 0.001" pos="0.00310284 -0.700018 0.858992" quat="0.866939 -0.176343 -0.256111 -0.389523" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0481378 0.0158473 0.001" pos="0.00818774 -0.425715 0.71874" quat="0.877286 0.193846 -0.438875 -0.013474" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0986427 0.0405504 0.001" pos="-0.312526 -0.597969 0.331297" quat="0.398773 0.348725 0.303899 -0.791844" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124843 0.0424092 0.001" pos="0.0725308 -0.396051 0.783535" quat="0.773673 0.142409 -0.186991 0.588374" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122467 0.0384124 0.001" pos="0.0520913 -0.543111 0.737946" quat="0.668829 -0.608588 0.0484296 -0.424196" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0633866 0.0251227 0.001" pos="0.110296 -0.512429 0.68868" quat="0.98499 0.169767 -0.0139879 -0.0278823" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0809872 0.0251307 0.001" pos="-0.115225 -0.433422 0.74463" quat="0.242689 0.137687 0.038526 0.95951" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.123166 0.0469273 0.001" pos="-0.226884 -0.666112 0.51763" quat="0.266987 -0.198597 0.590639 -0.735135" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0679413 0.0268005 0.001" pos="0.191348 -0.47949 0.811809" quat="0.880662 0.0631841 0.0268431 0.468745" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.107529 0.038195 0.001" pos="-0.261013 -0.593824 0.51589" quat="0.178658 0.103738 0.398165 -0.893747" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0694798 0.0271856 0.001" pos="-0.201992 -0.635779 0.512246" quat="0.310446 0.0331959 0.585756 -0.747938" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0549634 0.0199441 0.001" pos="0.0212787 -0.718914 0.786278" quat="0.817975 0.274223 -0.434778 -0.258237" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0709291 0.0245532 0.001" pos="-0.116253 -0.414025 0.701643" quat="0.277514 0.00626126 -0.0271043 0.960319" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0686866 0.0220953 0.001" pos="-0.0178878 -0.581537 0.682982" quat="0.484869 -0.0664819 0.0581171 -0.870117" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.118705 0.0422412 0.001" pos="-0.30755 -0.55508 0.265794" quat="0.313814 -0.520842 0.373762 0.70039" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0515364 0.0229924 0.001" pos="-0.0381237 -0.524704 0.6502" quat="0.227579 -0.141757 0.0209798 -0.963158" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0936283 0.0394392 0.001" pos="-0.0497558 -0.563413 0.763119" quat="0.241276 -0.166344 -0.0946645 -0.951396" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0473879 0.0173403 0.001" pos="-0.319084 -0.531766 0.460196" quat="0.211922 0.305643 -0.188728 0.908875" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0907093 0.037763 0.001" pos="-0.356897 -0.550354 0.38097" quat="0.0890982 -0.411315 -0.0414556 0.90618" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.121535 0.0368303 0.001" pos="0.170706 -0.573202 0.684932" quat="0.933341 0.246953 0.0267743 -0.259176" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.10018 0.0352032 0.001" pos="0.153748 -0.533186 0.667732" quat="0.978169 0.141537 0.0657478 -0.137223" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0516955 0.0175199 0.001" pos="0.0351493 -0.580223 0.710963" quat="0.694195 0.0518831 -0.0606903 -0.715345" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0785559 0.0278457 0.001" pos="-0.119633 -0.471328 0.685342" quat="-0.00643045 -0.0338075 0.704815 -0.708556" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0555492 0.0177608 0.001" pos="0.0226737 -0.3813 0.689425" quat="0.636437 0.432605 0.258329 0.584009" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0862011 0.0273028 0.001" pos="-0.0412043 -0.48791 0.729037" quat="0.0911947 0.34534 -0.0814164 0.930481" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0410778 0.015 0.001" pos="0.0553319 -0.47796 0.668395" quat="0.874075 -0.408373 0.0619111 -0.255717" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0870312 0.0337938 0.001" pos="-0.222106 -0.56747 0.48138" quat="0.0485842 -0.27027 0.0856874 0.957733" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0758295 0.0304901 0.001" pos="-0.023853 -0.333061 0.634022" quat="0.719717 0.0603252 0.261396 0.640345" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0901074 0.0373213 0.001" pos="-0.323507 -0.497744 0.405402" quat="0.297972 -0.311133 -0.226742 0.873497" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0822813 0.0261644 0.001" pos="-0.331257 -0.483249 0.415439" quat="0.457606 0.106238 -0.0374 0.881993" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0902941 0.0291411 0.001" pos="0.0300921 -0.424598 0.764572" quat="0.891239 -0.117016 -0.407446 -0.16121" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0449539 0.0180336 0.001" pos="0.010754 -0.505726 0.71703" quat="0.686986 0.0566526 -0.276091 -0.669787" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0419707 0.015 0.001" pos="-0.0380995 -0.521088 0.668584" quat="0.550861 0.16929 -0.218347 -0.787539" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0799248 0.0314914 0.001" pos="0.100156 -0.61472 0.857278" quat="0.460101 -0.269532 -0.127191 -0.836351" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.119064 0.0483452 0.001" pos="-0.291239 -0.541618 0.569234" quat="0.230328 0.53248 -0.172879 0.795944" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0423655 0.0187973 0.001" pos="-0.0848366 -0.477362 0.690471" quat="0.0515231 -0.0399111 0.400218 -0.914099" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0768935 0.0336381 0.001" pos="-0.138676 -0.720985 0.759627" quat="0.247141 0.0918003 0.256245 -0.929964" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.105521 0.0472119 0.001" pos="-0.25882 -0.57399 0.507299" quat="-0.0412225 0.206804 -0.365472 -0.906622" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0443121 0.015 0.001" pos="-0.127755 -0.557663 0.584762" quat="0.64626 0.310196 -0.258991 0.647341" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0881776 0.0313831 0.001" pos="-0.0405562 -0.434736 0.770869" quat="0.255269 -0.130972 -0.119629 0.950459" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0951422 0.0428122 0.001" pos="-0.0854367 -0.65388 0.638643" quat="0.872539 0.00322729 -0.414597 -0.258407" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0526988 0.021238 0.001" pos="0.044268 -0.453757 0.748991" quat="0.652082 0.0728714 -0.347892 0.669664" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0905696 0.0326452 0.001" pos="0.0734202 -0.533433 0.887011" quat="0.0111514 0.401222 0.14978 0.903583" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0652313 0.0218315 0.001" pos="-0.0165244 -0.533275 0.739507" quat="0.063509 -0.0923425 0.185966 -0.976144" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0708624 0.0293334 0.001" pos="-0.126502 -0.541768 0.607372" quat="0.510767 0.514132 -0.0417589 0.68778" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0654064 0.0212404 0.001" pos="-0.0571151 -0.736343 0.879769" quat="0.75856 -0.332537 -0.209003 -0.519927" material="leaf"/>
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
    <body name="avocado" pos="0.0310345 -0.372882 0.599326" quat="0.990666 0.122325 -0.0601478 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0220948 0.0220948 0.0276309" pos="0 0 -0.00922281" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149937 0.0149937 0.024725" pos="0 0 0.0121286" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0348537 0.000785041 -0.00165742 0.0542298" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000785041 -0.00165742 0.0542298 0.00314016 -0.00662968 0.0736058" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00314016 -0.00662968 0.0736058 0.00706537 -0.0149168 0.0929819" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0334961 0.0225755 0.626833" xyaxes="-0.999981 0.00622452 0 -0.000431914 -0.0693878 0.99759" fovy="69.4"/>
  </worldbody>
</mujoco>
