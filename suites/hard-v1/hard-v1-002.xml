<mujoco model="hard-v1-002">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.242731" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.242731 -0.0805416 -0.472561 0.499944" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0805416 -0.472561 0.499944 -0.0824702 -0.411662 0.666417" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0824702 -0.411662 0.666417 -0.0608495 -0.350211 0.764287" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0824702 -0.411662 0.666417 -0.102631 -0.322677 0.763151" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="-0.0805416 -0.472561 0.499944 -0.125876 -0.356219 0.635537" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="-0.125876 -0.356219 0.635537 -0.214399 -0.310134 0.730392" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.125876 -0.356219 0.635537 -0.203959 -0.28574 0.703116" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.0069282" fromto="-0.0805416 -0.472561 0.499944 -0.245395 -0.47618 0.63705" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.245395 -0.47618 0.63705 -0.376925 -0.53066 0.709262" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.245395 -0.47618 0.63705 -0.388284 -0.426551 0.674563" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.245395 -0.47618 0.63705 -0.300118 -0.479807 0.765913" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.242731 -0.0267499 -0.61526 0.449417" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0267499 -0.61526 0.449417 -0.0839449 -0.758785 0.510517" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.0839449 -0.758785 0.510517 -0.165448 -0.858899 0.514506" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0839449 -0.758785 0.510517 -0.131727 -0.863834 0.512796" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0267499 -0.61526 0.449417 -0.136957 -0.628495 0.591115" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.136957 -0.628495 0.591115 -0.194654 -0.699589 0.686673" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.136957 -0.628495 0.591115 -0.223673 -0.617559 0.663237" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.136957 -0.628495 0.591115 -0.244149 -0.663895 0.676527" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0267499 -0.61526 0.449417 -0.149552 -0.67455 0.556894" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.149552 -0.67455 0.556894 -0.206247 -0.731937 0.666032" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.149552 -0.67455 0.556894 -0.176272 -0.72838 0.660982" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.149552 -0.67455 0.556894 -0.258395 -0.717436 0.601554" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.242731 0.123629 -0.572642 0.473674" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.123629 -0.572642 0.473674 0.264022 -0.637159 0.575368" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.264022 -0.637159 0.575368 0.366273 -0.718287 0.596058" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.264022 -0.637159 0.575368 0.305452 -0.683018 0.689324" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.123629 -0.572642 0.473674 0.30568 -0.560861 0.560708" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.30568 -0.560861 0.560708 0.395368 -0.505142 0.660857" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.30568 -0.560861 0.560708 0.432246 -0.539776 0.575573" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.123629 -0.572642 0.473674 0.269941 -0.544547 0.577849" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.269941 -0.544547 0.577849 0.39888 -0.548355 0.60678" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.269941 -0.544547 0.577849 0.311298 -0.501134 0.675843" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.269941 -0.544547 0.577849 0.330948 -0.479749 0.684643" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.012" fromto="0.01 -0.5 0.242731 0.0509655 -0.473701 0.447648" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0509655 -0.473701 0.447648 0.0669474 -0.363486 0.537694" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0669474 -0.363486 0.537694 0.0359512 -0.298594 0.616794" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0669474 -0.363486 0.537694 0.0913167 -0.271124 0.564598" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="0.0509655 -0.473701 0.447648 0.0931868 -0.505011 0.582708" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="0.0931868 -0.505011 0.582708 0.0735126 -0.521256 0.685838" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="0.0931868 -0.505011 0.582708 0.143756 -0.5373 0.652" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0509655 -0.473701 0.447648 0.144287 -0.411818 0.52554" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.144287 -0.411818 0.52554 0.216561 -0.353086 0.543718" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.144287 -0.411818 0.52554 0.212048 -0.391253 0.599484" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="-0.0764901 -0.394665 0.693487 -0.0142231 -0.358375 0.656946" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0747451 0.0275349 0.001" pos="-0.111733 -0.699156 0.709674" quat="0.840435 0.367048 -0.288376 0.27529" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.117547 0.0451159 0.001" pos="0.388077 -0.372918 0.655169" quat="0.663098 0.181102 0.221287 0.691762" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.124162 0.0464817 0.001" pos="-0.309962 -0.264086 0.619933" quat="0.164753 -0.265095 0.208595 0.92686" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0557492 0.0207115 0.001" pos="-0.164201 -0.795688 0.521886" quat="0.0986423 -0.0582348 -0.201363 -0.972796" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0921706 0.0293532 0.001" pos="-0.130741 -0.777827 0.726683" quat="0.891449 -0.239975 -0.235686 -0.303615" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0672819 0.0236734 0.001" pos="0.441627 -0.469143 0.590891" quat="0.823588 0.0933534 -0.0686223 0.555229" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.10056 0.0324435 0.001" pos="-0.121143 -0.922675 0.413903" quat="0.73599 0.0641391 0.547074 -0.393592" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.112222 0.0391061 0.001" pos="-0.085722 -0.322396 0.641754" quat="0.058693 -0.125166 0.253339 -0.957449" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0902965 0.0335911 0.001" pos="-0.432637 -0.545016 0.626635" quat="0.0585361 0.391161 -0.121716 -0.910358" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.103991 0.0376524 0.001" pos="-0.0741495 -0.764143 0.710486" quat="0.895615 0.356365 -0.258153 -0.0650737" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0472547 0.0180525 0.001" pos="-0.237435 -0.781031 0.643836" quat="0.383924 0.319553 -0.230684 -0.835029" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0830227 0.0364389 0.001" pos="-0.325932 -0.573287 0.780186" quat="0.531866 -0.292316 0.273296 -0.74631" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0704358 0.0307777 0.001" pos="0.139799 -0.622585 0.648825" quat="0.667934 0.175233 -0.157391 -0.705964" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.122767 0.0456842 0.001" pos="-0.117053 -0.720736 0.764757" quat="0.896389 -0.0180027 -0.44268 0.0140157" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109868 0.0346088 0.001" pos="0.400824 -0.610553 0.724608" quat="0.918638 -0.194925 -0.211307 0.271031" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.112227 0.0466295 0.001" pos="0.245653 -0.394685 0.699209" quat="0.465137 0.160203 0.100436 0.864809" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.107387 0.0325959 0.001" pos="0.022023 -0.416575 0.714744" quat="0.476075 -0.23539 -0.618133 0.57953" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0658762 0.020422 0.001" pos="0.100679 -0.259624 0.641211" quat="0.936866 0.118623 -0.146659 0.29445" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0654893 0.0275865 0.001" pos="-0.22477 -0.69724 0.746666" quat="0.778943 -0.0949281 -0.523651 -0.331702" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0936153 0.039538 0.001" pos="0.315595 -0.392143 0.565261" quat="0.943427 0.256593 -0.146138 -0.15083" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0463327 0.0153591 0.001" pos="-0.361347 -0.530582 0.637114" quat="0.331657 0.282424 0.339831 -0.83352" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0757513 0.0271977 0.001" pos="-0.330747 -0.362212 0.654343" quat="0.642127 -0.0737627 -0.0769382 0.759152" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0498343 0.0157954 0.001" pos="0.0600992 -0.236736 0.609835" quat="0.358866 0.361202 -0.113436 0.853159" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.105391 0.0406696 0.001" pos="-0.0807036 -0.304082 0.608294" quat="0.00900227 0.00499055 0.103764 0.994549" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0550257 0.0217992 0.001" pos="-0.149136 -0.359701 0.73867" quat="0.711623 -0.279932 -0.494615 -0.413022" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0464132 0.0157483 0.001" pos="0.0141002 -0.522555 0.678933" quat="0.0235588 -0.0230624 -0.0179425 -0.999295" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.104791 0.0320756 0.001" pos="-0.21093 -0.463232 0.844147" quat="0.932754 0.0472889 -0.345438 0.0916836" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.115635 0.05 0.001" pos="-0.44535 -0.493853 0.59201" quat="0.314561 0.207004 0.314355 -0.871425" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0558036 0.0222031 0.001" pos="-0.202911 -0.781296 0.626303" quat="0.529298 0.062051 0.160119 -0.830876" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0548481 0.0228402 0.001" pos="0.330389 -0.73183 0.648009" quat="0.859481 0.0641553 0.101171 -0.496932" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0510822 0.0172301 0.001" pos="-0.29135 -0.416198 0.758477" quat="0.651759 0.229291 0.0190857 0.722684" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0931177 0.0385879 0.001" pos="-0.0985644 -0.931209 0.435013" quat="0.80801 0.0220259 0.434351 -0.39746" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.100534 0.0428578 0.001" pos="0.395056 -0.726464 0.492677" quat="0.817779 0.253247 0.432832 -0.282417" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0513464 0.0222401 0.001" pos="-0.0513076 -0.303257 0.720279" quat="0.756526 0.192198 0.34693 0.519969" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0765275 0.0284435 0.001" pos="-0.273296 -0.559201 0.618603" quat="0.37863 -0.186438 0.0881015 0.902285" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0508733 0.0206612 0.001" pos="-0.0361975 -0.389611 0.810969" quat="0.550221 -0.619979 -0.0138939 -0.559187" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114756 0.0432988 0.001" pos="-0.160386 -0.872779 0.39648" quat="0.528937 0.350466 0.418441 -0.649851" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0860103 0.0352655 0.001" pos="0.236198 -0.50178 0.636201" quat="0.972875 -0.135187 0.0449519 0.182259" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0837719 0.0254849 0.001" pos="0.487695 -0.604029 0.528767" quat="0.814133 0.374098 0.0878041 -0.435349" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0864465 0.032118 0.001" pos="0.254703 -0.603765 0.716359" quat="0.201573 0.542511 0.259123 0.773244" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0782535 0.0330079 0.001" pos="0.184845 -0.426945 0.678294" quat="0.583331 -0.194152 -0.597681 -0.514594" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107246 0.0413315 0.001" pos="-0.254226 -0.77286 0.638205" quat="0.605628 0.0550709 0.0698561 -0.790761" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0565591 0.0247217 0.001" pos="-0.262563 -0.68841 0.674798" quat="0.0707152 -0.0177482 0.481201 0.873573" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.115462 0.0361026 0.001" pos="-0.187027 -0.235592 0.715049" quat="0.368176 -0.20247 0.00169475 0.907441" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0462802 0.015 0.001" pos="0.366542 -0.43688 0.659137" quat="0.863068 -0.213381 0.132816 0.438112" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0938948 0.035783 0.001" pos="-0.0245421 -0.484398 0.672166" quat="0.12317 0.107208 0.334161 0.928263" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0868818 0.0278751 0.001" pos="0.478923 -0.475652 0.610569" quat="0.951947 0.0620851 0.268029 0.134549" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0855397 0.0284859 0.001" pos="-0.271342 -0.728263 0.695417" quat="-0.0575353 -0.625408 0.181638 -0.756679" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0486249 0.0187608 0.001" pos="0.309106 -0.48944 0.583175" quat="0.641536 -0.018693 -0.0972014 0.76068" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0592749 0.0225421 0.001" pos="0.167488 -0.407923 0.647441" quat="-0.103222 -0.564954 0.270098 -0.772799" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.110022 0.0420037 0.001" pos="-0.188218 -0.846852 0.626727" quat="0.638238 0.201319 -0.0458294 -0.741635" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121328 0.0402406 0.001" pos="0.504669 -0.578246 0.46733" quat="0.809491 0.339447 0.354682 -0.322027" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0972274 0.0403374 0.001" pos="-0.0912048 -0.937312 0.438271" quat="0.697274 0.440847 0.128127 -0.550496" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0965982 0.0342543 0.001" pos="0.478077 -0.456144 0.604178" quat="0.785743 0.503166 0.356081 0.0513684" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0431856 0.0154885 0.001" pos="-0.37833 -0.376841 0.662106" quat="0.639777 -0.0296269 0.0599025 0.76565" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0665903 0.0267899 0.001" pos="-0.2151 -0.770205 0.553138" quat="0.596946 0.208626 -0.0247628 -0.774285" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.11253 0.0497037 0.001" pos="-0.199502 -0.419356 0.799116" quat="0.864526 0.268542 -0.24751 0.345281" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.124272 0.042467 0.001" pos="-0.366803 -0.651797 0.544633" quat="0.172839 -0.279382 -0.281703 0.901507" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106558 0.0425466 0.001" pos="0.315364 -0.417731 0.579454" quat="0.79339 -0.0741889 0.0907169 0.597326" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.113635 0.0413253 0.001" pos="-0.450152 -0.519042 0.707331" quat="0.320631 -0.21814 0.133857 -0.911972" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0706285 0.0254698 0.001" pos="-0.0302629 -0.27881 0.776225" quat="0.957214 0.0794309 -0.0571552 0.272334" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.06141 0.021008 0.001" pos="-0.0619251 -0.260661 0.744831" quat="0.858869 0.169429 0.224066 0.42829" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0503354 0.0215032 0.001" pos="-0.250351 -0.515891 0.7785" quat="0.816118 -0.368561 -0.157984 -0.416119" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0956745 0.0325026 0.001" pos="-0.332841 -0.645124 0.616326" quat="-0.106749 -0.253837 -0.61445 0.73934" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0639268 0.0220316 0.001" pos="0.352017 -0.584988 0.663204" quat="0.751197 -0.0778887 -0.487143 -0.438552" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.101488 0.0436402 0.001" pos="0.304999 -0.793461 0.558425" quat="0.557616 0.354267 -0.23555 -0.712795" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0812431 0.0289064 0.001" pos="-0.419431 -0.356341 0.61657" quat="0.495131 -0.305014 0.112128 0.805754" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0666627 0.0292132 0.001" pos="0.130632 -0.259117 0.500559" quat="0.814363 -0.342297 0.265366 0.386299" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.115128 0.05 0.001" pos="-0.300816 -0.352185 0.672049" quat="0.16427 0.0547816 -0.115061 -0.978149" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0853215 0.0362578 0.001" pos="-0.191111 -0.822118 0.63187" quat="0.61407 0.209226 -0.0552486 -0.759006" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0617536 0.0268096 0.001" pos="0.380199 -0.728885 0.526807" quat="0.667946 0.507328 0.292303 -0.459375" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0542641 0.0175418 0.001" pos="-0.137906 -0.83872 0.561422" quat="0.470291 -0.195599 -0.465127 -0.724033" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.116858 0.0440748 0.001" pos="0.453488 -0.628509 0.524629" quat="0.781936 0.383146 0.155067 -0.466615" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0409267 0.015 0.001" pos="-0.135522 -0.763391 0.657368" quat="0.907868 -0.127342 -0.0108797 -0.399301" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.112353 0.0471018 0.001" pos="-0.28939 -0.6638 0.580371" quat="0.104929 -0.0195905 0.0444147 0.993294" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0615922 0.0261002 0.001" pos="0.431239 -0.494533 0.522399" quat="0.831145 0.0468855 0.410444 0.372204" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0511252 0.017979 0.001" pos="-0.255368 -0.280665 0.690739" quat="0.289589 -0.246874 0.0821436 0.92111" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0773416 0.0234009 0.001" pos="0.444965 -0.572213 0.49813" quat="0.79863 -0.364665 0.477082 0.0400372" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.103408 0.0430391 0.001" pos="0.454976 -0.42279 0.602647" quat="0.842217 -0.234517 0.146219 0.462917" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112679 0.0476153 0.001" pos="0.25912 -0.37971 0.714082" quat="0.44769 0.155359 0.0250944 0.880232" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0483255 0.021083 0.001" pos="-0.212529 -0.753879 0.659411" quat="0.527239 0.284394 -0.0234454 -0.800368" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0979946 0.0319115 0.001" pos="0.0996691 -0.63469 0.688324" quat="0.43447 -0.341756 0.252655 -0.794105" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.115857 0.0453223 0.001" pos="-0.209646 -0.273254 0.71774" quat="0.232144 -0.157207 -0.152559 0.947692" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.10951 0.0447659 0.001" pos="0.0312278 -0.356112 0.725598" quat="0.427178 -0.542731 -0.147115 -0.70804" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0895379 0.0392106 0.001" pos="0.306692 -0.379844 0.672451" quat="0.597605 -0.186042 -0.162606 0.762768" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.118072 0.0446879 0.001" pos="-0.292403 -0.660331 0.492314" quat="0.223026 -0.273624 0.29587 0.887609" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0898941 0.0362248 0.001" pos="-0.176391 -0.267233 0.799197" quat="0.780085 -0.0488584 -0.615984 0.0982094" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0520772 0.0181531 0.001" pos="0.276826 -0.376335 0.561799" quat="0.968581 -0.105237 -0.118309 -0.191777" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.070318 0.0212838 0.001" pos="0.387041 -0.669162 0.679674" quat="0.99744 -0.0360883 0.0047198 0.0615607" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0470772 0.0208357 0.001" pos="-0.15595 -0.281972 0.731601" quat="0.813102 -0.11731 -0.535749 0.195129" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0497307 0.0152518 0.001" pos="-0.0502634 -0.284878 0.767513" quat="0.946087 0.0970528 -0.00391898 0.309005" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.116208 0.0487062 0.001" pos="-0.0798632 -0.973121 0.563608" quat="0.804921 -0.223031 -0.0902653 -0.542412" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0552028 0.0227993 0.001" pos="-0.237472 -0.652023 0.645778" quat="0.115436 -0.0139685 -0.198885 0.9731" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0595079 0.0188955 0.001" pos="0.430323 -0.69746 0.627922" quat="0.964263 0.00360543 -0.22121 0.145772" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0594086 0.0187879 0.001" pos="0.211869 -0.536954 0.624365" quat="0.980513 0.0987492 0.16822 -0.0233418" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.110526 0.0408272 0.001" pos="0.503449 -0.540112 0.678951" quat="0.861948 0.201645 -0.453284 0.104489" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0405064 0.015 0.001" pos="0.40217 -0.517655 0.640908" quat="0.807871 0.277165 -0.287287 0.433579" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.111819 0.0393984 0.001" pos="-0.279225 -0.671197 0.708036" quat="0.284048 0.115819 -0.282514 0.908894" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0965614 0.0311579 0.001" pos="-0.190144 -0.268423 0.726372" quat="0.211409 -0.238697 -0.352381 0.879862" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0540341 0.0173092 0.001" pos="-0.153723 -0.710946 0.741092" quat="0.798379 0.398803 -0.436283 0.114907" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0813603 0.034638 0.001" pos="-0.185819 -0.269881 0.796415" quat="0.765191 0.0927989 -0.610651 0.181594" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0898595 0.0289167 0.001" pos="-0.215755 -0.612092 0.74875" quat="0.635421 0.297792 -0.470522 0.534947" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0411681 0.0183607 0.001" pos="-0.268556 -0.719689 0.654566" quat="0.0332741 -0.615148 0.00922684 -0.787655" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0560351 0.0191757 0.001" pos="-0.380339 -0.393932 0.723322" quat="0.40819 0.462823 -0.0641921 0.784255" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0951592 0.0425618 0.001" pos="0.186252 -0.25692 0.564015" quat="0.594241 0.254823 0.142774 0.749372" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0616455 0.0196956 0.001" pos="0.366183 -0.441853 0.692753" quat="0.55094 -0.0779636 -0.47422 0.682278" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0926808 0.0351351 0.001" pos="-0.298297 -0.671016 0.692743" quat="0.133503 -0.0304266 -0.415992 0.899001" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0603588 0.0229081 0.001" pos="0.405132 -0.490761 0.67726" quat="0.961701 -0.259485 0.0665902 -0.0580029" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.10817 0.0345442 0.001" pos="0.318426 -0.791817 0.648683" quat="0.686208 0.0706963 -0.422079 -0.588192" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0421214 0.015 0.001" pos="-0.121821 -0.896137 0.550203" quat="0.586597 -0.448764 -0.0470399 -0.672534" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.105198 0.0432644 0.001" pos="-0.315154 -0.739315 0.615555" quat="0.448339 0.0602109 0.463381 -0.762001" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0426027 0.0169637 0.001" pos="0.406289 -0.714793 0.554892" quat="0.887162 0.248547 0.381682 -0.0740722" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0654056 0.0252874 0.001" pos="0.318967 -0.761114 0.675779" quat="0.760937 0.070798 0.0508689 -0.642942" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0845344 0.0353192 0.001" pos="-0.162821 -0.204124 0.742532" quat="0.76312 0.352561 -0.00927056 0.541536" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.100737 0.0424688 0.001" pos="0.422511 -0.525424 0.661936" quat="0.853525 -0.189281 -0.484815 0.0249286" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0541761 0.0193386 0.001" pos="-0.166155 -0.89776 0.562283" quat="0.291466 -0.40768 -0.0170559 -0.86519" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0469627 0.0204006 0.001" pos="0.310915 -0.516839 0.723213" quat="0.493656 -0.409762 -0.306581 -0.703141" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0467863 0.015082 0.001" pos="-0.0271888 -0.312585 0.732261" quat="0.85103 0.269403 0.285089 0.349133" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0913922 0.0293316 0.001" pos="0.188066 -0.294857 0.62103" quat="0.661137 0.0723724 -0.164276 0.728474" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0416209 0.015064 0.001" pos="-0.143912 -0.793589 0.467185" quat="0.0710102 0.434032 0.0694144 -0.895408" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0729649 0.0220906 0.001" pos="0.21279 -0.682079 0.675161" quat="0.264041 -0.173957 -0.472917 -0.822418" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.112368 0.0461 0.001" pos="-0.230494 -0.808836 0.631871" quat="0.597506 -0.0478615 0.414881 -0.684521" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0682707 0.0221838 0.001" pos="0.3661 -0.700561 0.517467" quat="0.846844 0.19004 0.448626 -0.213249" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0482985 0.0194544 0.001" pos="-0.245564 -0.560118 0.654547" quat="0.522819 0.170904 0.341407 0.762164" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0661858 0.0229487 0.001" pos="-0.306931 -0.614251 0.662927" quat="0.293361 -0.165168 -0.228744 0.913419" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.117595 0.0433344 0.001" pos="-0.293889 -0.840384 0.523399" quat="0.0589274 0.0287778 -0.0933362 0.993473" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.113438 0.038192 0.001" pos="-0.292888 -0.842915 0.514528" quat="0.0505918 -0.0364394 -0.584416 0.809055" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0752132 0.0234009 0.001" pos="-0.20385 -0.610385 0.750952" quat="0.750593 -0.215583 -0.612394 -0.122917" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0859385 0.0315682 0.001" pos="-0.00726258 -0.223371 0.567636" quat="0.477459 -0.225195 0.0720751 0.846242" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.120939 0.0390126 0.001" pos="-0.10465 -0.843919 0.661567" quat="0.850996 0.198095 -0.112667 -0.473149" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0936399 0.0414343 0.001" pos="0.41008 -0.502529 0.613648" quat="0.992505 0.0378871 0.114287 0.0208957" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.122218 0.0442073 0.001" pos="-0.319396 -0.287012 0.65128" quat="0.137387 -0.241217 0.107389 0.954676" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0580936 0.0253682 0.001" pos="0.000643386 -0.37573 0.794455" quat="0.940341 0.190799 -0.246954 -0.135532" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.10051 0.0374754 0.001" pos="-0.199427 -0.176533 0.665754" quat="0.697137 0.183357 0.383784 0.57714" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.107665 0.0333118 0.001" pos="-0.267666 -0.697773 0.58742" quat="0.340687 0.130778 0.0937734 -0.926302" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0565828 0.018705 0.001" pos="-0.237893 -0.283376 0.643264" quat="0.14193 -0.322906 -0.0273424 0.935329" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.121091 0.0397708 0.001" pos="0.130369 -0.201744 0.455761" quat="0.68593 -0.419814 0.246769 0.540704" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0561414 0.0218524 0.001" pos="-0.409838 -0.484698 0.678359" quat="0.338253 -0.155725 0.177635 -0.910923" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0666422 0.0234121 0.001" pos="0.379506 -0.462168 0.653602" quat="0.931015 0.225702 0.196869 0.208597" material="leaf"/>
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
    <body name="avocado" pos="0.0117872 -0.356329 0.569374" quat="0.991201 -0.0458898 -0.124157 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196868 0.0196868 0.0316304" pos="0 0 -0.000176403" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0195466 0.0195466 0.0315748" pos="0 0 0.000231982" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298068 -0.000408617 -0.00114447 0.050111" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000408617 -0.00114447 0.050111 -0.00163447 -0.00457787 0.0704152" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00163447 -0.00457787 0.0704152 -0.00367755 -0.0103002 0.0907194" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0343281 0.0115624 0.586454" xyaxes="-0.992235 -0.124377 0 0.00572376 -0.0456621 0.998941" fovy="69.4"/>
  </worldbody>
</mujoco>
