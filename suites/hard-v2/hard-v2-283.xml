<mujoco model="hard-v2-283">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307668" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307668 0.0399519 -0.49097 0.45305" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0399519 -0.49097 0.45305 0.0293092 -0.516156 0.562856" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0293092 -0.516156 0.562856 0.00595143 -0.476582 0.631247" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0293092 -0.516156 0.562856 0.00494313 -0.472892 0.630434" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0293092 -0.516156 0.562856 -0.0185768 -0.511589 0.63718" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0399519 -0.49097 0.45305 0.0440849 -0.415174 0.544038" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0440849 -0.415174 0.544038 0.0552165 -0.335733 0.580455" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0440849 -0.415174 0.544038 0.0325414 -0.331871 0.569429" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.307668 -0.0796535 -0.469963 0.465791" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0796535 -0.469963 0.465791 -0.123056 -0.389597 0.546246" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.123056 -0.389597 0.546246 -0.156226 -0.324057 0.563721" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.123056 -0.389597 0.546246 -0.161425 -0.319542 0.555621" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.123056 -0.389597 0.546246 -0.164138 -0.326115 0.5676" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0796535 -0.469963 0.465791 -0.112334 -0.46772 0.585975" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.112334 -0.46772 0.585975 -0.161396 -0.407022 0.645114" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.112334 -0.46772 0.585975 -0.117975 -0.474525 0.663336" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.307668 -0.0550477 -0.575519 0.53918" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0550477 -0.575519 0.53918 -0.131035 -0.666465 0.636652" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.131035 -0.666465 0.636652 -0.23757 -0.692883 0.688312" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.131035 -0.666465 0.636652 -0.184902 -0.670924 0.732284" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.131035 -0.666465 0.636652 -0.14714 -0.717416 0.715404" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0550477 -0.575519 0.53918 -0.108567 -0.538969 0.694427" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.108567 -0.538969 0.694427 -0.0972633 -0.517357 0.818204" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.108567 -0.538969 0.694427 -0.165004 -0.573575 0.800816" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.108567 -0.538969 0.694427 -0.115729 -0.467744 0.785132" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0550477 -0.575519 0.53918 -0.11127 -0.683131 0.646323" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="-0.11127 -0.683131 0.646323 -0.105685 -0.743677 0.737096" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="-0.11127 -0.683131 0.646323 -0.115218 -0.754458 0.713011" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.11127 -0.683131 0.646323 -0.197494 -0.729338 0.700285" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.307668 0.0613271 -0.579983 0.472403" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0613271 -0.579983 0.472403 0.164799 -0.622323 0.530863" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.164799 -0.622323 0.530863 0.212049 -0.649298 0.587631" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.164799 -0.622323 0.530863 0.230853 -0.67978 0.573624" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0613271 -0.579983 0.472403 0.0255659 -0.589394 0.609659" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0255659 -0.589394 0.609659 0.0477736 -0.595388 0.708162" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0255659 -0.589394 0.609659 0.012029 -0.622045 0.694875" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0255659 -0.589394 0.609659 -0.0195581 -0.580297 0.707754" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0613271 -0.579983 0.472403 0.0312926 -0.616854 0.584249" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="0.0312926 -0.616854 0.584249 0.0525458 -0.65074 0.647607" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0312926 -0.616854 0.584249 -0.00829626 -0.599017 0.66667" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.003" fromto="-0.112337 -0.501476 0.742175 -0.0401426 -0.404679 0.671867" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0958432 0.0381438 0.001" pos="0.0958819 -0.425566 0.664778" quat="0.941274 -0.0991796 -0.216496 0.239365" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0947026 0.0382033 0.001" pos="-0.257902 -0.31281 0.600342" quat="0.0675279 0.208228 -0.0601108 0.973893" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.109297 0.0406639 0.001" pos="-0.281523 -0.745935 0.710204" quat="0.312937 0.115766 -0.0641023 -0.94051" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0886323 0.0383483 0.001" pos="0.0995842 -0.60239 0.744192" quat="0.932698 0.221994 -0.241004 0.150698" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0757618 0.0323811 0.001" pos="-0.145355 -0.416151 0.732001" quat="0.759216 -0.0151416 -0.647886 -0.0600458" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0955545 0.0318702 0.001" pos="0.00689131 -0.546191 0.8415" quat="0.971283 -0.166326 -0.0830443 -0.148485" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0624421 0.0245258 0.001" pos="0.0761965 -0.453294 0.63201" quat="0.944327 0.0637532 -0.181371 0.266994" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120488 0.0438498 0.001" pos="-0.124149 -0.454555 0.609292" quat="0.111107 0.0117029 0.616283 0.77956" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0973477 0.03059 0.001" pos="-0.127405 -0.249664 0.641275" quat="0.748667 0.320899 -0.20543 0.542512" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0762057 0.0289882 0.001" pos="-0.185408 -0.762902 0.782811" quat="0.741005 0.0792499 -0.639825 -0.187764" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0527223 0.0229859 0.001" pos="-0.0487866 -0.755885 0.701868" quat="0.965913 -0.0384858 0.0373405 -0.253251" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.11605 0.0462158 0.001" pos="-0.218407 -0.460503 0.804144" quat="0.42768 0.195771 0.0431521 0.88142" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0928106 0.0294604 0.001" pos="-0.259713 -0.779573 0.627977" quat="0.338692 0.311014 0.19447 -0.866452" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0873692 0.0373191 0.001" pos="0.154242 -0.660274 0.640797" quat="0.997076 0.0505231 0.0309135 -0.0482732" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0668597 0.0242743 0.001" pos="0.0976908 -0.313543 0.520183" quat="0.852916 -0.230338 0.242484 0.400849" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0442083 0.0186043 0.001" pos="-0.201849 -0.304784 0.596286" quat="0.214454 0.33561 -0.200597 0.895062" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0772735 0.0315903 0.001" pos="-0.248979 -0.674368 0.773717" quat="0.187398 0.603919 -0.0884358 0.769639" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103817 0.0375864 0.001" pos="0.0487454 -0.51924 0.730687" quat="0.827173 -0.0105806 -0.506929 -0.242274" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0922845 0.0346012 0.001" pos="0.0688638 -0.603979 0.738909" quat="0.921024 -0.0424367 -0.385297 -0.0382043" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.10575 0.0368301 0.001" pos="0.130744 -0.26169 0.572835" quat="0.944888 -0.11756 -0.0523799 0.301035" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.116441 0.0475802 0.001" pos="-0.18637 -0.837306 0.64185" quat="0.598551 0.266792 -0.0813718 -0.750957" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.041012 0.016998 0.001" pos="0.0174522 -0.522339 0.654609" quat="0.678306 -0.277816 -0.351051 -0.582651" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.123486 0.0463177 0.001" pos="-0.0662724 -0.476814 0.64463" quat="0.516355 -0.120083 -0.0810306 0.844033" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0494289 0.0209537 0.001" pos="-0.142313 -0.356192 0.616743" quat="0.766147 -0.00144304 0.190079 0.613911" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.070537 0.0260903 0.001" pos="-0.0269681 -0.431146 0.623355" quat="0.564503 0.214717 0.199687 0.771594" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0522361 0.0207612 0.001" pos="0.0729831 -0.487867 0.627847" quat="0.944166 -0.0248925 -0.316545 0.0879225" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0748173 0.0299723 0.001" pos="0.21931 -0.73589 0.511501" quat="0.612363 0.428278 -0.029247 -0.663878" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.112851 0.0498528 0.001" pos="-0.24429 -0.625611 0.719043" quat="0.299692 0.25953 0.197821 0.896491" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0621873 0.0224495 0.001" pos="-0.182732 -0.350601 0.496191" quat="0.193685 -0.384107 0.0837321 0.898853" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.100716 0.0449128 0.001" pos="-0.292568 -0.611476 0.643431" quat="0.354461 -0.129424 0.0452562 0.924964" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0453013 0.0155343 0.001" pos="0.00727116 -0.64949 0.687418" quat="-0.0947231 0.340036 0.279225 0.892993" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.106763 0.036921 0.001" pos="0.115566 -0.446063 0.647683" quat="0.928029 0.200432 -0.178445 0.258352" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.108235 0.0484974 0.001" pos="-0.105671 -0.592872 0.614662" quat="0.326013 0.146492 -0.217781 -0.9082" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0787655 0.0300671 0.001" pos="-0.034863 -0.465 0.757109" quat="0.828281 -0.422952 -0.192211 0.313235" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.112447 0.0480938 0.001" pos="-0.142965 -0.598241 0.681012" quat="0.629083 -0.0788056 -0.0133982 -0.773217" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0461498 0.0150823 0.001" pos="-0.20865 -0.716987 0.759126" quat="0.267923 0.580512 -0.171924 0.749443" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0963109 0.0382556 0.001" pos="-0.131299 -0.269537 0.648632" quat="0.690369 0.373157 -0.24285 0.570235" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0568634 0.0228062 0.001" pos="-0.171492 -0.711055 0.71762" quat="0.0954924 0.290004 -0.213775 0.927944" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.080641 0.0301865 0.001" pos="-0.178306 -0.659273 0.76903" quat="0.501984 0.354954 -0.361629 -0.700888" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0402732 0.0169821 0.001" pos="-0.249352 -0.680705 0.740924" quat="0.206586 0.592232 -0.0840761 0.774283" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101017 0.0398544 0.001" pos="-0.202701 -0.482286 0.851565" quat="-0.0176883 0.212795 0.76119 0.612369" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0694379 0.0260134 0.001" pos="-0.0786959 -0.5769 0.631001" quat="0.159296 -0.113029 0.0428674 0.979802" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0938604 0.0412712 0.001" pos="-0.224772 -0.454849 0.71959" quat="0.380006 -0.253987 -0.355151 -0.815447" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.055695 0.0240364 0.001" pos="-0.19536 -0.360918 0.603657" quat="0.498483 -0.106321 0.429164 0.745673" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0916171 0.0403525 0.001" pos="-0.159265 -0.580377 0.775575" quat="0.685526 -0.351331 -0.539727 0.339581" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.11575 0.05 0.001" pos="-0.110362 -0.583672 0.588696" quat="0.272352 0.124264 -0.0910263 -0.949788" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0870824 0.0383844 0.001" pos="-0.0132807 -0.415757 0.671949" quat="0.71807 -0.101568 -0.323161 0.607969" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0833206 0.0255544 0.001" pos="-0.0314696 -0.548036 0.729111" quat="0.279435 0.21997 -0.119055 0.927014" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.094182 0.0379079 0.001" pos="-0.0831952 -0.513052 0.830908" quat="0.853202 -0.102605 -0.482673 0.168951" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0625878 0.0227631 0.001" pos="-0.100265 -0.658381 0.729318" quat="0.848541 -0.319586 -0.413606 -0.0822981" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.065507 0.0230822 0.001" pos="-0.178084 -0.787706 0.683486" quat="0.236179 0.222083 -0.363543 -0.873347" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.123451 0.05 0.001" pos="0.0326871 -0.564257 0.71784" quat="0.556495 -0.502538 -0.181979 -0.636123" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0601066 0.0199085 0.001" pos="-0.0422163 -0.490996 0.731036" quat="0.941661 -0.260405 -0.132505 0.167052" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0436993 0.0158376 0.001" pos="-0.0189277 -0.564681 0.662214" quat="0.559307 -0.42917 0.150534 -0.693057" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0514248 0.0180011 0.001" pos="-0.183014 -0.299984 0.512144" quat="0.158427 -0.550504 -0.213041 0.791492" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0684866 0.0303737 0.001" pos="0.101421 -0.683765 0.588383" quat="0.924011 0.102652 0.113871 -0.350285" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0628432 0.0248602 0.001" pos="-0.2048 -0.682328 0.749158" quat="0.00660318 0.556229 0.395798 0.730691" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.108529 0.0332662 0.001" pos="0.0953307 -0.279967 0.486914" quat="0.829046 -0.226977 0.238493 0.45198" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0787871 0.0278047 0.001" pos="0.278438 -0.69897 0.543801" quat="0.853081 0.355233 0.123273 -0.361754" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.116978 0.0411384 0.001" pos="-0.140619 -0.542905 0.598786" quat="0.1776 0.0627195 0.501984 -0.844119" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0400558 0.015 0.001" pos="0.204899 -0.723331 0.57618" quat="0.554188 -0.208394 0.154745 -0.790887" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0957974 0.0404044 0.001" pos="-0.236753 -0.693403 0.604933" quat="0.145799 -0.264375 0.346113 0.888287" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.049557 0.0207529 0.001" pos="-0.23266 -0.729405 0.735767" quat="0.633814 -0.265017 -0.368584 -0.626252" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.117086 0.0416994 0.001" pos="-0.00932946 -0.254238 0.504879" quat="0.364761 -0.358013 -0.103073 0.853318" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0563543 0.0233219 0.001" pos="-0.114478 -0.518981 0.806602" quat="0.674011 0.466919 -0.195834 0.537908" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.119899 0.0445278 0.001" pos="0.138163 -0.73346 0.651071" quat="0.21623 -0.473684 0.359224 -0.774484" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0858781 0.0378972 0.001" pos="-0.0957224 -0.478465 0.633869" quat="0.0259619 -0.0194918 0.0914044 -0.995285" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0470857 0.017183 0.001" pos="0.0887373 -0.599776 0.633235" quat="0.859372 -0.391672 -0.286938 0.160434" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.11803 0.0359668 0.001" pos="-0.264667 -0.361324 0.575605" quat="0.187225 -0.272164 0.00579327 0.943843" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.092759 0.0381257 0.001" pos="-0.265432 -0.338336 0.598979" quat="0.0130854 -0.157526 0.231094 -0.960005" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.103714 0.0369947 0.001" pos="-0.012478 -0.708726 0.801778" quat="0.942082 0.0710757 -0.27582 0.177068" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119505 0.05 0.001" pos="-0.157122 -0.801695 0.608143" quat="0.641386 0.0620885 0.186494 -0.741612" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104 0.0377293 0.001" pos="-0.247454 -0.755419 0.674637" quat="0.19002 0.149726 -0.331525 -0.911902" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0864234 0.029777 0.001" pos="-0.100933 -0.569434 0.640288" quat="0.170155 -0.0910857 0.173062 0.965816" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.073663 0.0292597 0.001" pos="-0.0749149 -0.76683 0.729648" quat="0.947888 0.0938567 -0.112746 -0.282821" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0952976 0.0361742 0.001" pos="0.0781702 -0.400354 0.607495" quat="0.857202 0.228018 0.0953612 0.451795" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0701105 0.0279993 0.001" pos="-0.0518576 -0.560713 0.598605" quat="0.313399 -0.0917978 0.0871719 0.941146" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0893096 0.0385292 0.001" pos="-0.0528055 -0.726523 0.747106" quat="0.743598 0.619961 -0.238396 0.0766713" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0727857 0.0230661 0.001" pos="-0.242941 -0.736457 0.764331" quat="0.615414 0.301117 -0.72686 -0.0476305" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.101381 0.0305223 0.001" pos="0.31439 -0.705385 0.496744" quat="0.922882 0.0847457 0.344049 -0.150791" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0471114 0.0202004 0.001" pos="-0.142673 -0.621721 0.757315" quat="0.687942 -0.152331 0.159853 -0.69136" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0610699 0.027464 0.001" pos="-0.192185 -0.698528 0.758389" quat="0.390832 0.488656 -0.31393 0.714082" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.103153 0.0427331 0.001" pos="-0.158867 -0.838219 0.647624" quat="0.478042 0.29021 -0.0140811 -0.828888" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0692459 0.0267676 0.001" pos="-0.187056 -0.810517 0.720243" quat="0.702018 -0.262902 0.07743 -0.657311" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0632622 0.0190827 0.001" pos="-0.165238 -0.540537 0.849303" quat="0.214548 -0.140339 -0.33234 -0.907647" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0874939 0.0389279 0.001" pos="0.203706 -0.592002 0.66865" quat="0.637536 0.27517 -0.406857 0.593546" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0571094 0.0231807 0.001" pos="-0.0398146 -0.757072 0.720371" quat="0.938589 -0.289969 0.0366606 -0.183373" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0664478 0.0225503 0.001" pos="-0.17561 -0.379488 0.570659" quat="0.452289 -0.267164 0.151386 0.837341" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0650763 0.0238703 0.001" pos="-0.213369 -0.553374 0.727596" quat="-0.00813819 -0.106309 -0.184835 0.976969" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.05926 0.0199757 0.001" pos="-0.124826 -0.70331 0.751902" quat="0.884823 0.0676518 -0.401394 -0.226704" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0983555 0.0322801 0.001" pos="-0.0246434 -0.74714 0.77344" quat="0.90282 -0.286786 -0.303003 -0.104206" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.110068 0.0332833 0.001" pos="-0.0711599 -0.635465 0.775474" quat="0.766726 0.254129 -0.348232 0.475693" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0576078 0.0212923 0.001" pos="-0.169417 -0.601476 0.723108" quat="0.683039 0.0724986 -0.183306 0.703279" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.113 0.0355202 0.001" pos="-0.0703221 -0.370492 0.723481" quat="0.796286 0.192977 0.321169 0.474909" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.122171 0.05 0.001" pos="0.201785 -0.813244 0.561046" quat="0.580599 -0.238634 0.362175 -0.689049" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119856 0.0387002 0.001" pos="-0.00568987 -0.499601 0.840963" quat="0.848227 -0.426141 -0.253755 -0.185805" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.106327 0.0349228 0.001" pos="-0.093656 -0.549889 0.896046" quat="0.841461 -0.293216 -0.451939 -0.0414769" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0927936 0.0414808 0.001" pos="0.31302 -0.63115 0.554543" quat="0.873264 0.453616 0.177838 0.00401826" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0773795 0.0337568 0.001" pos="-0.131161 -0.667283 0.791334" quat="0.676708 0.358538 -0.308313 0.564323" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0710535 0.0224857 0.001" pos="-0.216564 -0.626943 0.762477" quat="0.396168 -0.0402314 0.444643 -0.802325" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.114555 0.0437803 0.001" pos="-0.226026 -0.489153 0.849637" quat="0.230315 -0.145878 -0.609255 -0.744636" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0609913 0.0245991 0.001" pos="-0.15865 -0.409558 0.761749" quat="0.466444 0.00490579 0.338442 0.817229" material="leaf"/>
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
    <body name="avocado" pos="0.00986429 -0.386027 0.55504" quat="0.985085 0.112528 -0.130172 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215119 0.0215119 0.0256564" pos="0 0 -0.00550808" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166291 0.0166291 0.023921" pos="0 0 0.00724351" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0291645 -0.00197823 0.00102058 0.0617327" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00197823 0.00102058 0.0617327 -0.0079129 0.00408232 0.0943009" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0079129 0.00408232 0.0943009 -0.017804 0.00918522 0.126869" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00525682 -0.102068 0.550616" xyaxes="-0.999989 -0.00475292 0 -0.000240387 0.0505762 0.99872" fovy="69.4"/>
  </worldbody>
</mujoco>
