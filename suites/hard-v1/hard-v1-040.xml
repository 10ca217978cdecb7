<mujoco model="hard-v1-040">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.289187" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.289187 0.0221944 -0.564943 0.438982" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0221944 -0.564943 0.438982 0.0361175 -0.679057 0.466457" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0361175 -0.679057 0.466457 0.013391 -0.76329 0.450019" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0361175 -0.679057 0.466457 0.0739905 -0.729765 0.501093" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0221944 -0.564943 0.438982 0.0977071 -0.645452 0.470722" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0977071 -0.645452 0.470722 0.143434 -0.71307 0.454888" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0977071 -0.645452 0.470722 0.164369 -0.681217 0.466795" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="0.0221944 -0.564943 0.438982 0.0538987 -0.531862 0.552304" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.0538987 -0.531862 0.552304 0.0855706 -0.551722 0.642467" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0538987 -0.531862 0.552304 0.0910656 -0.536061 0.619951" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0538987 -0.531862 0.552304 0.0713257 -0.536672 0.633271" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.289187 0.0616925 -0.517003 0.452746" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0616925 -0.517003 0.452746 0.170936 -0.496559 0.512123" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.170936 -0.496559 0.512123 0.260223 -0.493915 0.530599" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.170936 -0.496559 0.512123 0.262692 -0.502025 0.545328" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0616925 -0.517003 0.452746 0.169586 -0.511506 0.51249" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.169586 -0.511506 0.51249 0.233279 -0.541294 0.536594" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.169586 -0.511506 0.51249 0.218318 -0.488354 0.582407" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.289187 -0.0103006 -0.45113 0.526235" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0103006 -0.45113 0.526235 -0.0277182 -0.333635 0.618967" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0277182 -0.333635 0.618967 -0.0484726 -0.270188 0.643302" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0277182 -0.333635 0.618967 -0.0719057 -0.274572 0.663348" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.0277182 -0.333635 0.618967 -0.0580714 -0.279833 0.695107" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0103006 -0.45113 0.526235 0.0313293 -0.384858 0.66911" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0313293 -0.384858 0.66911 0.0442789 -0.388088 0.766018" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0313293 -0.384858 0.66911 0.0911987 -0.328419 0.760713" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0313293 -0.384858 0.66911 0.0940514 -0.308982 0.754064" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0103006 -0.45113 0.526235 -0.0556236 -0.442822 0.697604" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.0556236 -0.442822 0.697604 -0.0664024 -0.457447 0.814019" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.0556236 -0.442822 0.697604 -0.0434236 -0.463497 0.820039" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0556236 -0.442822 0.697604 -0.123614 -0.442121 0.793065" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.289187 -0.0917589 -0.546367 0.466793" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0917589 -0.546367 0.466793 -0.233692 -0.53356 0.526388" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.233692 -0.53356 0.526388 -0.302421 -0.483772 0.612113" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.233692 -0.53356 0.526388 -0.314173 -0.567955 0.562285" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.233692 -0.53356 0.526388 -0.346388 -0.513134 0.532219" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0917589 -0.546367 0.466793 -0.123038 -0.626406 0.600893" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.123038 -0.626406 0.600893 -0.156721 -0.632532 0.692877" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.123038 -0.626406 0.600893 -0.212576 -0.672628 0.673628" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0917589 -0.546367 0.466793 -0.103307 -0.579649 0.594568" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.103307 -0.579649 0.594568 -0.159709 -0.574684 0.673401" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.103307 -0.579649 0.594568 -0.0904995 -0.581645 0.697337" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="-0.103307 -0.579649 0.594568 -0.11734 -0.558246 0.693854" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.003" fromto="0.0294779 -0.387805 0.662756 0.0227711 -0.357799 0.650792" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0577054 0.0232848 0.001" pos="0.105801 -0.46775 0.640017" quat="0.598783 -0.49274 -0.522347 0.35471" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0733441 0.0249784 0.001" pos="0.249176 -0.574025 0.568256" quat="0.688123 -0.43247 0.0514967 -0.580348" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.110569 0.0376639 0.001" pos="-0.0336842 -0.490634 0.674863" quat="0.147491 0.274077 0.148615 0.938638" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0970702 0.0348812 0.001" pos="0.0184967 -0.493613 0.75949" quat="0.62584 0.115472 -0.322341 -0.700776" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0994889 0.0308173 0.001" pos="0.308501 -0.462762 0.522925" quat="0.967243 0.082176 0.207025 0.121771" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0621346 0.0269353 0.001" pos="-0.105273 -0.505511 0.823987" quat="0.291399 -0.152531 0.090817 -0.939986" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0593146 0.0197776 0.001" pos="0.0496004 -0.460403 0.774473" quat="0.703431 0.216399 -0.325597 -0.593585" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0751787 0.0295136 0.001" pos="-0.384901 -0.512723 0.553387" quat="0.325631 0.0425354 0.269749 0.905202" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0893924 0.0341437 0.001" pos="0.0858542 -0.636128 0.620539" quat="0.76164 -0.136719 0.0155978 -0.633221" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0687501 0.0217304 0.001" pos="0.00624364 -0.319264 0.794839" quat="0.466409 0.235344 0.0602633 0.850555" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0945171 0.0319956 0.001" pos="0.0390443 -0.533074 0.818062" quat="0.937132 -0.0433225 -0.0127838 -0.346038" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0681533 0.0263151 0.001" pos="-0.186594 -0.643374 0.639138" quat="0.44476 0.0625759 -0.0911387 -0.888801" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0939879 0.0336839 0.001" pos="0.0415042 -0.339205 0.856268" quat="0.168676 -0.497761 -0.189586 -0.829361" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0406958 0.0166067 0.001" pos="0.032062 -0.303318 0.731837" quat="0.385863 0.248621 0.144049 0.876668" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0506415 0.02227 0.001" pos="-0.0885823 -0.2597 0.597821" quat="0.332383 -0.209723 0.369942 0.841832" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0818025 0.0250792 0.001" pos="-0.252701 -0.625187 0.682648" quat="0.0334741 -0.055931 -0.0832218 0.994397" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0658295 0.0290884 0.001" pos="-0.388248 -0.468128 0.584712" quat="0.39883 0.286344 -0.206544 0.846334" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0705614 0.0232267 0.001" pos="0.0395319 -0.62002 0.623655" quat="0.553736 -0.0508411 -0.128356 -0.821167" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0796286 0.0241356 0.001" pos="0.143179 -0.67946 0.483598" quat="0.960039 0.260374 0.00605396 0.102441" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.059966 0.0241232 0.001" pos="0.299007 -0.557523 0.522247" quat="0.793607 0.358976 -0.142464 -0.470137" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0415178 0.0155584 0.001" pos="0.0537907 -0.441772 0.758665" quat="0.771086 -0.102563 -0.0354496 -0.627416" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.114862 0.046475 0.001" pos="-0.249036 -0.371839 0.620448" quat="0.805196 0.0976266 -0.0429769 0.583337" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0476618 0.0183447 0.001" pos="0.134784 -0.293082 0.732818" quat="0.877965 -0.277418 0.138241 0.364837" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0761842 0.0286845 0.001" pos="-0.220525 -0.676086 0.645062" quat="0.223771 0.146053 -0.369932 -0.889801" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.124716 0.05 0.001" pos="-0.180781 -0.273956 0.586895" quat="0.0636249 -0.230304 -0.0509252 0.9697" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.045324 0.015517 0.001" pos="0.145963 -0.513942 0.608288" quat="0.950324 0.227827 0.139933 0.159366" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0698231 0.0217991 0.001" pos="-0.0788867 -0.493679 0.834237" quat="0.745609 -0.361057 -0.222202 -0.514132" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0680202 0.0220228 0.001" pos="0.161223 -0.709766 0.510803" quat="0.890001 -0.146187 -0.239012 -0.359723" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0761974 0.0257761 0.001" pos="-0.105145 -0.210987 0.658211" quat="0.369009 -0.325188 -0.198817 0.847677" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.10183 0.0337327 0.001" pos="0.0249078 -0.239449 0.693382" quat="0.573771 -0.13828 -0.0814518 0.803139" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0502299 0.0169483 0.001" pos="-0.103675 -0.45745 0.84429" quat="0.135715 0.140513 -0.490406 0.849317" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0416067 0.0164911 0.001" pos="0.115991 -0.355521 0.699948" quat="0.993097 -0.0750287 0.0781756 -0.0449209" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0701655 0.0294507 0.001" pos="-0.0497594 -0.767062 0.4023" quat="0.00925222 0.329424 -0.274102 -0.903472" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.089929 0.0283626 0.001" pos="0.0253209 -0.853764 0.50181" quat="0.587388 -0.460242 0.0959989 -0.658739" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0607239 0.0257329 0.001" pos="-0.0534589 -0.236302 0.580067" quat="0.562138 -0.347559 0.239972 0.711068" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0816315 0.0263782 0.001" pos="-0.0696673 -0.768036 0.427295" quat="0.174591 0.0968529 0.278042 -0.93959" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0809583 0.0272357 0.001" pos="0.122741 -0.441147 0.771335" quat="0.834843 0.464176 -0.191032 -0.226018" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0767915 0.0321202 0.001" pos="-0.236049 -0.591655 0.680726" quat="0.22194 0.0454074 0.284891 0.931406" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0684702 0.0236594 0.001" pos="0.162257 -0.348794 0.760109" quat="0.97698 0.0199795 -0.105065 -0.184586" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.111645 0.0445518 0.001" pos="-0.232643 -0.670072 0.647544" quat="0.396699 -0.110761 0.343555 -0.843997" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0822949 0.0284052 0.001" pos="0.17021 -0.576913 0.608793" quat="0.985019 0.02895 0.0666492 -0.156389" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0775583 0.0283882 0.001" pos="-0.202558 -0.618075 0.597248" quat="0.261695 0.035391 0.390988 -0.881698" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.112075 0.046363 0.001" pos="-0.0953169 -0.578251 0.836973" quat="0.521302 -0.155118 0.119344 -0.830626" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0533064 0.0218514 0.001" pos="-0.122726 -0.273524 0.680375" quat="0.0668645 -0.0757407 -0.125065 0.986991" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0842509 0.0319128 0.001" pos="-0.0298642 -0.594486 0.70786" quat="0.924982 -0.249808 -0.192544 -0.211972" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0923246 0.0414847 0.001" pos="-0.255865 -0.572979 0.629391" quat="-0.00527643 -0.181711 -0.0813583 0.979966" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0756583 0.0237095 0.001" pos="0.134207 -0.382006 0.775755" quat="0.966684 -0.247984 -0.0604754 0.0191839" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0789445 0.0267323 0.001" pos="-0.331335 -0.551523 0.646606" quat="-0.10721 0.584339 0.249239 0.76481" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.109317 0.0446569 0.001" pos="-0.269814 -0.682386 0.679496" quat="0.209032 0.0380036 0.0804101 -0.973856" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.056409 0.0174097 0.001" pos="-0.143433 -0.515862 0.710219" quat="0.73363 0.272261 -0.128381 0.609245" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0932517 0.0400039 0.001" pos="-0.189398 -0.692332 0.777273" quat="0.73421 0.257581 -0.621263 0.0928475" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0487412 0.0183339 0.001" pos="0.0796169 -0.316812 0.815654" quat="0.244666 -0.571762 -0.214819 -0.753047" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0964195 0.0329888 0.001" pos="-0.0806251 -0.791329 0.466847" quat="0.231102 -0.00136422 -0.243937 -0.941852" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0572862 0.0174296 0.001" pos="-0.222652 -0.613672 0.676612" quat="0.132775 -0.0132844 0.2126 0.967985" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.111471 0.0450706 0.001" pos="0.0892131 -0.417675 0.836712" quat="0.549124 -0.507778 -0.133132 -0.650308" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0933173 0.0356431 0.001" pos="-0.14467 -0.334303 0.70137" quat="0.167616 -0.15679 0.0256143 -0.972967" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0790747 0.0340492 0.001" pos="-0.0869553 -0.240849 0.568495" quat="0.282497 -0.428555 -0.0267038 0.857801" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0560542 0.0170688 0.001" pos="0.274164 -0.559418 0.481379" quat="0.883493 0.0845238 0.422099 -0.18474" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0416457 0.017795 0.001" pos="0.290659 -0.533603 0.504004" quat="0.87532 0.049652 0.244696 -0.414093" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.111644 0.0483658 0.001" pos="0.117131 -0.830561 0.482112" quat="0.626791 0.119917 -0.30093 -0.708656" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.116941 0.0412683 0.001" pos="0.00615048 -0.585158 0.823659" quat="0.811986 -0.171447 0.0888894 -0.550803" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0808642 0.0351957 0.001" pos="0.172147 -0.354978 0.764619" quat="0.974208 -0.00169571 -0.11423 -0.194593" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0974187 0.0346428 0.001" pos="0.0287829 -0.28082 0.756931" quat="0.847108 0.374647 -0.321677 0.196398" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110764 0.041475 0.001" pos="0.0395606 -0.210934 0.71987" quat="0.933129 -0.0230395 -0.158859 0.321718" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0665539 0.0258173 0.001" pos="0.30073 -0.499933 0.4776" quat="0.851779 0.308355 0.401037 -0.136235" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109016 0.0431893 0.001" pos="0.125092 -0.76418 0.345386" quat="0.543865 0.373159 0.367665 -0.655581" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.089533 0.0304837 0.001" pos="0.0159105 -0.771493 0.353427" quat="0.519439 0.464869 0.3839 -0.605558" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0881286 0.0387942 0.001" pos="-0.033594 -0.499586 0.690336" quat="0.854192 -0.249068 -0.224418 0.397438" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.10064 0.0311052 0.001" pos="-0.0422019 -0.559641 0.738631" quat="0.753542 -0.0245048 -0.0651626 -0.653703" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.063076 0.0195874 0.001" pos="-0.0900815 -0.52375 0.824187" quat="0.42715 -0.157177 0.12232 -0.881973" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.104313 0.0442757 0.001" pos="-0.178798 -0.267042 0.614546" quat="0.0508093 -0.196923 0.0197476 0.978902" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0742735 0.0326346 0.001" pos="0.00945994 -0.295159 0.741023" quat="0.90068 -0.142563 -0.404836 -0.0675203" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0988504 0.0315228 0.001" pos="0.0175979 -0.345807 0.813798" quat="0.193204 0.524595 -0.256692 0.788404" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0537652 0.0175355 0.001" pos="-0.0688145 -0.457708 0.823145" quat="0.868899 -0.079044 -0.457942 -0.170459" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0780126 0.0345548 0.001" pos="-0.387112 -0.507143 0.44881" quat="0.112192 -0.518167 0.119601 0.839412" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.11877 0.0365524 0.001" pos="0.078191 -0.515293 0.789754" quat="0.763552 -0.209148 0.050577 -0.60884" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.054219 0.0221108 0.001" pos="-0.314124 -0.551366 0.608666" quat="0.461665 -0.0349519 -0.430755 -0.774657" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0677154 0.0227198 0.001" pos="-0.0417189 -0.322901 0.759485" quat="0.651619 -0.392528 -0.342806 -0.551179" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118575 0.0465834 0.001" pos="0.184079 -0.349601 0.668618" quat="0.981409 -0.110724 0.14551 0.0583403" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0404997 0.015 0.001" pos="0.0306177 -0.369868 0.742822" quat="-0.216976 -0.555866 0.340058 -0.726839" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.047185 0.0181201 0.001" pos="-0.00553066 -0.42146 0.770966" quat="0.292127 -0.177656 -0.0103423 -0.939677" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.043129 0.0169896 0.001" pos="0.0784469 -0.34296 0.655452" quat="0.900764 0.157447 0.29607 0.276002" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.117955 0.0467003 0.001" pos="-0.15762 -0.560885 0.76121" quat="0.459552 -0.250519 0.377255 -0.764023" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.075112 0.0312148 0.001" pos="-0.0425719 -0.586369 0.735305" quat="0.878864 -0.377003 -0.159121 -0.245248" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0401211 0.018048 0.001" pos="-0.139697 -0.528016 0.684826" quat="0.686781 0.338191 -0.0287015 0.642755" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0886972 0.0384737 0.001" pos="-0.0176269 -0.512879 0.687064" quat="0.856494 0.36615 0.0588294 0.359014" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.103055 0.0343732 0.001" pos="-0.243411 -0.575718 0.602665" quat="0.265746 -0.0829868 -0.0606293 0.958549" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.117176 0.0393963 0.001" pos="0.133768 -0.294345 0.620544" quat="0.879285 -0.23216 0.206818 0.360814" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0686002 0.0262057 0.001" pos="-0.164184 -0.652845 0.642681" quat="0.486213 -0.2437 0.266614 -0.795691" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0726955 0.0226742 0.001" pos="0.148313 -0.495084 0.636333" quat="0.941717 -0.0846143 -0.100315 0.309754" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0429893 0.0177771 0.001" pos="-0.113142 -0.654343 0.723307" quat="0.890361 -0.277906 -0.224244 -0.282382" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0433624 0.019384 0.001" pos="0.240267 -0.593556 0.514316" quat="0.75812 -0.0868547 0.305783 -0.569391" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.103359 0.04467 0.001" pos="-0.0188958 -0.594385 0.748733" quat="0.945649 -0.147024 -0.214862 -0.194847" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0718589 0.0303867 0.001" pos="0.0386641 -0.322849 0.807111" quat="-0.0677437 0.532423 0.197335 0.820363" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.12316 0.0468463 0.001" pos="-0.11707 -0.569492 0.834641" quat="0.691564 -0.119088 -0.16151 -0.693881" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0519656 0.0184074 0.001" pos="0.0844309 -0.265634 0.743717" quat="0.621684 -0.294009 -0.18556 0.70188" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0493496 0.0153676 0.001" pos="-0.192336 -0.679909 0.672938" quat="0.404319 0.0943716 -0.16915 -0.893873" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0829541 0.0332047 0.001" pos="0.0332124 -0.37473 0.792188" quat="0.288918 -0.565759 -0.239548 -0.734207" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.117509 0.05 0.001" pos="-0.0275731 -0.179106 0.622207" quat="0.63196 -0.401562 -0.185278 0.636433" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0996196 0.0307714 0.001" pos="-0.163673 -0.510852 0.80316" quat="0.250816 -0.0625322 0.0479124 -0.964824" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.1081 -0.31716 0.3" quat="0.959349 0 0 -0.282222" material="board"/>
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
    <body name="avocado" pos="0.00190011 -0.35716 0.558641" quat="0.994542 -0.0261755 0.101 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213282 0.0213282 0.0363843" pos="0 0 -0.00148843" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0202517 0.0202517 0.0359154" pos="0 0 0.00195738" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0358728 0.000215086 -0.00061619 0.0553498" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000215086 -0.00061619 0.0553498 0.000860345 -0.00246476 0.0748268" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000860345 -0.00246476 0.0748268 0.00193578 -0.00554571 0.0943038" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.032919 -0.0376988 0.55821" xyaxes="-0.994113 -0.108351 0 -0.000145555 0.00133545 0.999999" fovy="69.4"/>
  </worldbody>
</mujoco>
