<mujoco model="hard-v1-073">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307578" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307578 -0.0668214 -0.461867 0.572784" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0668214 -0.461867 0.572784 -0.0626236 -0.342808 0.727223" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.0069282" fromto="-0.0668214 -0.461867 0.572784 -0.149022 -0.461045 0.721651" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.149022 -0.461045 0.721651 -0.195164 -0.483237 0.823563" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.149022 -0.461045 0.721651 -0.150944 -0.441144 0.838241" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="-0.149022 -0.461045 0.721651 -0.162194 -0.431941 0.839773" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.0069282" fromto="-0.0668214 -0.461867 0.572784 -0.057874 -0.376706 0.719448" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.057874 -0.376706 0.719448 -0.0657326 -0.35043 0.743144" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.057874 -0.376706 0.719448 -0.0538221 -0.346887 0.737553" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.307578 -0.10931 -0.643591 0.497146" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.10931 -0.643591 0.497146 -0.17557 -0.800733 0.614716" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.17557 -0.800733 0.614716 -0.194172 -0.875744 0.736406" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.17557 -0.800733 0.614716 -0.198155 -0.869295 0.727549" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.10931 -0.643591 0.497146 -0.210932 -0.61703 0.643425" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.210932 -0.61703 0.643425 -0.23274 -0.579331 0.743582" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.210932 -0.61703 0.643425 -0.291391 -0.647723 0.753978" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.210932 -0.61703 0.643425 -0.28588 -0.646306 0.758829" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.307578 0.0425867 -0.603357 0.45874" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0425867 -0.603357 0.45874 -0.00117527 -0.608583 0.574006" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.00117527 -0.608583 0.574006 0.00840075 -0.596837 0.663094" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.00117527 -0.608583 0.574006 -0.0133602 -0.565823 0.639773" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.00117527 -0.608583 0.574006 0.00753133 -0.587868 0.652915" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0425867 -0.603357 0.45874 -0.0208191 -0.648924 0.568174" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.0208191 -0.648924 0.568174 -0.0389791 -0.690903 0.646101" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0208191 -0.648924 0.568174 -0.0358761 -0.65996 0.674011" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0208191 -0.648924 0.568174 -0.0571486 -0.629803 0.650941" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.307578 0.0976077 -0.505502 0.545563" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0976077 -0.505502 0.545563 0.127215 -0.388382 0.680833" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.127215 -0.388382 0.680833 0.121861 -0.344118 0.721702" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.127215 -0.388382 0.680833 0.158355 -0.35674 0.738431" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.127215 -0.388382 0.680833 0.119632 -0.34579 0.72613" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0976077 -0.505502 0.545563 0.178617 -0.392999 0.67024" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.178617 -0.392999 0.67024 0.180297 -0.365066 0.747416" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.178617 -0.392999 0.67024 0.189578 -0.344955 0.698569" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="-0.0638109 -0.376481 0.683544 0.00137239 -0.364137 0.672257" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.118223 0.05 0.001" pos="-0.224921 -0.593822 0.861981" quat="0.843575 0.0541267 -0.468424 0.256963" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.086545 0.0328081 0.001" pos="0.00687169 -0.749378 0.696111" quat="0.841941 -0.0402729 -0.103997 -0.527918" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0996238 0.032317 0.001" pos="-0.232985 -0.381002 0.84104" quat="0.504767 0.20469 0.0212132 0.838369" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0935326 0.04172 0.001" pos="-0.117322 -0.577948 0.650017" quat="0.0501928 -0.0916442 -0.298323 -0.948728" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0741828 0.0237268 0.001" pos="0.12511 -0.276821 0.73259" quat="0.581084 -0.0191747 -0.0481555 0.812191" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0727637 0.0263608 0.001" pos="-0.072059 -0.608291 0.696223" quat="0.0954771 -0.180265 -0.150379 -0.967355" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.104235 0.033362 0.001" pos="-0.14727 -0.817065 0.829001" quat="0.787934 0.275389 -0.341882 0.431783" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0949055 0.0291319 0.001" pos="-0.00175934 -0.384677 0.808597" quat="0.870722 -0.136883 -0.381348 -0.278711" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0569677 0.0178777 0.001" pos="-0.137827 -0.869315 0.625698" quat="0.884892 -0.0322554 0.0539569 -0.461535" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0514018 0.0182982 0.001" pos="-0.205772 -0.902928 0.662697" quat="0.588645 -0.0696991 0.347726 -0.726447" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0983279 0.0395756 0.001" pos="0.220565 -0.320591 0.77217" quat="0.932198 -0.257858 -0.250494 0.0420605" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0805663 0.0309472 0.001" pos="-0.0546663 -0.751889 0.675739" quat="0.591103 -0.213865 0.180534 -0.756483" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0591035 0.0245159 0.001" pos="-0.0586564 -0.593063 0.694394" quat="0.586482 -0.0114894 -0.275798 0.761474" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0643303 0.0271774 0.001" pos="0.158094 -0.307459 0.689081" quat="0.585645 -0.155258 -0.131399 0.784633" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.102895 0.0398496 0.001" pos="-0.0370873 -0.695396 0.704303" quat="0.476965 -0.288243 0.0656049 -0.827718" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0929469 0.0394634 0.001" pos="0.0224996 -0.302502 0.71477" quat="0.198915 -0.0142354 0.091602 0.975623" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0882905 0.0339264 0.001" pos="-0.168849 -0.626379 0.809713" quat="0.639838 -0.632365 -0.0751401 -0.430203" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0606921 0.0235058 0.001" pos="-0.123906 -0.463749 0.835786" quat="0.920565 0.013652 -0.381813 0.0811932" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0796151 0.0271293 0.001" pos="0.251666 -0.368118 0.727678" quat="0.995374 -0.0483581 0.0598824 -0.0574931" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0556808 0.0168962 0.001" pos="-0.23238 -0.695366 0.679346" quat="0.621637 -0.332249 0.270136 -0.6559" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0769045 0.0320869 0.001" pos="0.00437364 -0.344831 0.793723" quat="0.83643 -0.403935 -0.36465 -0.0652075" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.041438 0.0165401 0.001" pos="-0.0791568 -0.338266 0.647399" quat="0.606534 0.0051899 0.299804 0.736347" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0521101 0.0187972 0.001" pos="-0.0697888 -0.604778 0.687316" quat="0.492217 0.0174676 -0.239566 0.836675" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0637971 0.0251267 0.001" pos="-0.134055 -0.92654 0.740233" quat="0.912936 -0.219133 0.0549779 -0.339863" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112148 0.0412491 0.001" pos="-0.240225 -0.522013 0.868161" quat="0.331789 -0.194549 0.0086345 -0.923034" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0745459 0.0286304 0.001" pos="-0.271503 -0.879369 0.689373" quat="0.171922 -0.0334409 0.282843 -0.94304" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0418843 0.0152745 0.001" pos="0.0121203 -0.638843 0.673462" quat="0.66324 -0.329049 -0.046542 -0.670577" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0881664 0.0272837 0.001" pos="-0.127527 -0.676953 0.58849" quat="0.0807131 -0.00932762 0.157349 -0.984195" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0771098 0.0300018 0.001" pos="-0.216254 -0.932776 0.665171" quat="0.543539 0.264183 -0.0971209 -0.790784" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.110936 0.0395307 0.001" pos="0.144589 -0.234735 0.716816" quat="0.670433 -0.0646065 0.0339243 0.738373" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.118115 0.03563 0.001" pos="-0.0639355 -0.220022 0.675827" quat="0.654289 -0.258802 0.0140397 0.710444" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0834284 0.0310553 0.001" pos="-0.169381 -0.342041 0.806216" quat="0.6591 -0.104179 -0.105862 0.737243" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.10425 0.0438758 0.001" pos="-0.048605 -0.416045 0.811595" quat="0.718307 0.211829 -0.64399 -0.156335" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0949934 0.0286628 0.001" pos="-0.15507 -0.355014 0.78431" quat="0.0259772 -0.281572 0.0895904 -0.954995" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.100378 0.0429161 0.001" pos="-0.222368 -0.576271 0.810689" quat="0.777239 0.248757 -0.361189 0.451179" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0628816 0.0261903 0.001" pos="-0.0352259 -0.534895 0.666676" quat="0.47464 -0.0531407 -0.301382 0.825265" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0604189 0.0232414 0.001" pos="-0.347069 -0.602321 0.755782" quat="0.293012 0.0921094 0.347446 0.885969" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0628504 0.0225849 0.001" pos="-0.303544 -0.716527 0.738255" quat="0.520032 0.261455 -0.272502 -0.766127" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0486199 0.01507 0.001" pos="0.0615191 -0.341242 0.726377" quat="0.089454 0.0988031 0.00105102 0.991078" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120131 0.0418263 0.001" pos="0.230472 -0.268652 0.7311" quat="0.814033 0.497464 0.139557 0.265338" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0403563 0.015 0.001" pos="-0.149968 -0.876261 0.753889" quat="0.95298 -0.164545 -0.23135 -0.105975" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.116665 0.0382602 0.001" pos="0.17293 -0.37982 0.841614" quat="0.832294 -0.0984376 -0.501546 -0.214591" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124237 0.05 0.001" pos="-0.366078 -0.563496 0.724676" quat="0.0802099 -0.0175881 -0.194647 0.97743" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0889433 0.0316014 0.001" pos="-0.0177761 -0.274303 0.672465" quat="0.816845 0.078461 0.420476 0.38705" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115356 0.0358043 0.001" pos="-0.0258822 -0.283151 0.607997" quat="0.802575 -0.0656585 0.179341 0.565155" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0409968 0.0172375 0.001" pos="-0.0429193 -0.304375 0.694638" quat="0.798109 -0.20526 0.0741036 0.561604" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0902964 0.0281521 0.001" pos="-0.00876127 -0.401035 0.785909" quat="0.799837 -0.344596 -0.308826 -0.382284" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0878295 0.0393071 0.001" pos="-0.149871 -0.824917 0.806752" quat="0.789866 0.333005 -0.316196 0.406495" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0890007 0.0333211 0.001" pos="-0.105348 -0.869925 0.763993" quat="0.964799 -0.028265 -0.255307 -0.0564133" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0903663 0.0387696 0.001" pos="-0.355466 -0.692291 0.700205" quat="0.304894 0.0760333 0.331795 -0.889478" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0825386 0.0342797 0.001" pos="0.0662164 -0.670229 0.689465" quat="0.892246 0.0360827 -0.178965 -0.412997" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.100792 0.0323657 0.001" pos="-0.117313 -0.319234 0.596571" quat="0.489942 -0.187166 -0.0167009 0.851262" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102701 0.043455 0.001" pos="-0.175894 -0.328623 0.785856" quat="0.61151 -0.208234 -0.2323 0.727139" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0423273 0.0172236 0.001" pos="-0.10271 -0.336954 0.755833" quat="0.108178 0.272996 0.297518 0.908435" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0938568 0.0398853 0.001" pos="-0.0920626 -0.558576 0.685669" quat="0.0879945 0.186556 0.278809 0.937934" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0858557 0.0268121 0.001" pos="-0.0714899 -0.398569 0.868599" quat="0.974321 0.0193374 -0.143246 0.172644" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.094828 0.0378785 0.001" pos="0.0933266 -0.527642 0.670957" quat="0.880759 -0.333009 -0.153876 0.299484" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0611832 0.0194845 0.001" pos="-0.0502997 -0.545902 0.620221" quat="0.339618 0.192541 0.276619 0.878106" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.12379 0.0430187 0.001" pos="-0.0880474 -0.502579 0.692203" quat="0.177548 0.349798 0.640234 0.660469" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0714571 0.0239039 0.001" pos="0.0931253 -0.3835 0.784746" quat="0.218765 -0.524623 -0.0765624 -0.819177" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0727716 0.0222583 0.001" pos="-0.310602 -0.607706 0.719789" quat="0.10887 -0.0134042 -0.524948 -0.844037" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.115364 0.036332 0.001" pos="-0.321769 -0.873991 0.763068" quat="0.00989953 0.102553 -0.0304015 0.994214" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0950023 0.0323164 0.001" pos="-0.165446 -0.789631 0.785588" quat="0.775027 -0.0562134 -0.537892 0.326871" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.110696 0.0366444 0.001" pos="-0.269775 -0.486727 0.874764" quat="0.242921 -0.114239 -0.123721 -0.955318" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0636428 0.021735 0.001" pos="-0.179997 -0.504087 0.854111" quat="0.574474 -0.202901 -0.126034 -0.782896" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.060515 0.0226149 0.001" pos="0.0210609 -0.656742 0.671511" quat="0.770242 0.0979073 -0.379979 -0.50275" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.100433 0.040514 0.001" pos="-0.0418769 -0.457554 0.872299" quat="0.985022 -0.0464462 -0.146036 -0.0790485" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0560437 0.0219869 0.001" pos="-0.264008 -0.887465 0.742139" quat="0.0532852 -0.0752665 0.477254 -0.873913" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.119581 0.0473019 0.001" pos="0.30709 -0.301689 0.657365" quat="0.96943 0.0538797 0.151893 0.185014" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.1084 0.0394378 0.001" pos="-0.302194 -0.81016 0.707844" quat="0.115716 0.140221 -0.0827274 0.979849" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0632651 0.0273485 0.001" pos="0.0582095 -0.54583 0.624367" quat="0.944751 0.171093 -0.0481888 0.27541" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0687032 0.0267838 0.001" pos="-0.108555 -0.414481 0.738058" quat="0.339632 -0.344807 -0.282402 -0.828256" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0725307 0.0229419 0.001" pos="-0.184155 -0.959337 0.712458" quat="0.741051 -0.0898271 0.2589 -0.612981" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.124289 0.0454893 0.001" pos="-0.262948 -0.973866 0.669988" quat="0.449077 -0.233143 0.635929 -0.582725" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0829856 0.0338582 0.001" pos="-0.0950578 -0.599495 0.678895" quat="0.261741 -0.105223 -0.508547 -0.813511" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0406787 0.015 0.001" pos="-0.281043 -0.696207 0.729705" quat="0.657676 0.0471948 -0.0528238 -0.749963" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0689248 0.0277561 0.001" pos="-0.103156 -0.383955 0.782509" quat="0.379754 -0.340605 -0.314833 -0.800409" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0793024 0.0296938 0.001" pos="-0.300807 -0.740858 0.753081" quat="0.629925 -0.214015 0.23231 -0.709524" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0635112 0.0229092 0.001" pos="0.00698188 -0.411791 0.670057" quat="0.859054 -0.469701 -0.175975 -0.102177" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0624042 0.027571 0.001" pos="-0.270122 -0.584217 0.79388" quat="0.516815 0.517959 0.0456493 0.680101" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.123081 0.0472205 0.001" pos="-0.22063 -0.577389 0.849431" quat="0.825508 -0.0852601 -0.509569 0.227173" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0798042 0.0344404 0.001" pos="-0.275194 -0.734008 0.729947" quat="0.686419 0.0279543 -0.0719515 -0.723098" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116706 0.0392351 0.001" pos="0.0257406 -0.544182 0.701429" quat="0.86384 0.235838 -0.140406 0.42243" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.116011 0.0455982 0.001" pos="-0.200833 -0.320398 0.848005" quat="0.518586 -0.201662 -0.362584 0.747618" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0409748 0.015 0.001" pos="0.139195 -0.327498 0.748069" quat="0.360651 0.0548064 0.0962297 0.926103" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0887728 0.0325663 0.001" pos="-0.112954 -0.542909 0.795271" quat="0.691354 -0.445249 0.0647168 -0.565327" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0537648 0.023552 0.001" pos="-0.212966 -0.385565 0.839445" quat="0.361706 3.52699e-06 0.00659249 0.932269" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0649314 0.0204743 0.001" pos="-0.298736 -0.535336 0.733679" quat="0.264671 -0.130858 -0.22504 0.928538" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0947701 0.0405372 0.001" pos="0.0634597 -0.702088 0.658642" quat="0.94556 0.157355 -0.208296 -0.194343" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120689 0.0445675 0.001" pos="-0.260224 -0.973964 0.674378" quat="0.434238 0.27137 -0.178337 -0.840233" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0680493 0.0283906 0.001" pos="-0.34786 -0.664427 0.698977" quat="0.0871623 0.230655 -0.245888 -0.937411" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.101686 0.043213 0.001" pos="-0.113188 -0.520642 0.894589" quat="0.767418 -0.344078 -0.0988346 -0.531895" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.122098 0.05 0.001" pos="-0.170216 -0.652678 0.674983" quat="0.0296647 0.0478839 -0.161232 0.985308" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0978855 0.0343572 0.001" pos="-0.00311935 -0.561615 0.718715" quat="0.783056 0.178636 -0.119734 0.583589" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.12144 0.05 0.001" pos="-0.17111 -0.281335 0.761266" quat="0.234595 0.123082 0.130823 0.955354" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.070858 0.0276021 0.001" pos="-0.190382 -0.522904 0.676906" quat="0.813306 0.044371 0.0389759 0.578831" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0659479 0.0289156 0.001" pos="-0.175813 -0.618082 0.779076" quat="0.910135 -0.0491431 -0.333153 -0.241345" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0481581 0.0191332 0.001" pos="-0.0455163 -0.597832 0.652952" quat="0.501663 0.354499 0.218691 0.758181" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.112053 0.0395398 0.001" pos="0.243798 -0.261343 0.722668" quat="0.806993 -0.316268 -0.144151 0.477449" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.124468 0.05 0.001" pos="-0.0809037 -0.756422 0.68939" quat="0.612283 -0.0827943 -0.247333 -0.746379" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0740285 0.0258105 0.001" pos="-0.160284 -0.929138 0.674742" quat="0.81609 -0.0754776 0.16325 -0.549227" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0735467 0.0239155 0.001" pos="-0.046853 -0.619681 0.698864" quat="0.464871 -0.29953 -0.268143 -0.788845" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0764988 0.0229929 0.001" pos="-0.227213 -0.488418 0.734852" quat="0.705356 -0.180768 -0.105919 0.677184" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0528618 0.0219239 0.001" pos="-0.250873 -0.519088 0.808852" quat="0.236217 0.183689 -0.255947 -0.919212" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0846323 0.0342857 0.001" pos="0.0520598 -0.701009 0.669678" quat="0.920683 0.259067 -0.229646 -0.180249" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0950701 0.0324259 0.001" pos="-0.299603 -0.864094 0.752308" quat="0.0089085 0.119517 0.143121 0.982422" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.058421 0.0240339 0.001" pos="-0.0424372 -0.307676 0.680619" quat="0.706786 -0.302642 0.202901 0.606376" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.117933 0.0464353 0.001" pos="0.275657 -0.293876 0.619879" quat="0.916223 0.029424 0.285296 0.279777" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0475939 0.0152364 0.001" pos="-0.0435101 -0.573372 0.630493" quat="0.720624 -0.0006267 -0.0573522 0.69095" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0405689 0.0163974 0.001" pos="-0.183748 -0.482791 0.847003" quat="0.413245 -0.179668 -0.0646626 -0.890375" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0795367 0.0346177 0.001" pos="-0.224834 -0.566942 0.800244" quat="0.544056 -0.110901 0.247364 -0.79405" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0755047 0.0274454 0.001" pos="-0.0614759 -0.543819 0.629506" quat="0.364976 0.116313 -0.032823 0.92314" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0606509 0.0246047 0.001" pos="-0.223308 -0.424704 0.852948" quat="0.115543 0.0915222 -0.059234 0.987302" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0823939 0.0306088 0.001" pos="-0.181269 -0.522091 0.85698" quat="0.57936 -0.224045 -0.103131 -0.776859" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0812814 0.0277666 0.001" pos="0.228305 -0.312683 0.693653" quat="0.937154 -0.0994455 0.168337 0.288989" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0980888 0.0438587 0.001" pos="-0.313813 -0.543243 0.666587" quat="0.282542 -0.0234731 0.131638 0.94989" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.12388 0.0469582 0.001" pos="-0.0475781 -0.653822 0.736867" quat="0.538982 -0.283419 -0.328872 -0.721813" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0951496 0.0313951 0.001" pos="-0.164244 -0.321229 0.71137" quat="0.164031 0.123256 0.363254 0.908817" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0509682 0.0203109 0.001" pos="-0.343111 -0.680135 0.728951" quat="0.24567 0.218274 -0.0650174 -0.942218" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.111906 0.05 0.001" pos="0.127429 -0.429753 0.804936" quat="0.442129 -0.556391 -0.200473 -0.67436" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.119735 0.0439282 0.001" pos="-0.10926 -0.572455 0.86265" quat="0.865485 -0.190021 -0.157687 -0.435847" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0468875 0.0164226 0.001" pos="-0.330129 -0.676736 0.731358" quat="0.196484 0.26107 -0.32815 -0.886315" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0552905 0.0172534 0.001" pos="0.0730358 -0.562652 0.656665" quat="0.917093 0.353406 0.0403041 0.180057" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0624257 0.0201786 0.001" pos="-0.239194 -0.633886 0.801152" quat="0.78866 0.34826 -0.434907 0.259974" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.120644 0.0491302 0.001" pos="-0.20692 -0.985853 0.665869" quat="0.66047 0.0214683 0.20849 -0.721006" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0896797 0.0374983 0.001" pos="-0.0757232 -0.377952 0.863559" quat="0.866151 -0.403496 -0.221744 0.194427" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0903888 0.0273529 0.001" pos="-0.158658 -0.354626 0.752554" quat="0.0910473 0.196358 -0.351821 0.910701" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.044845 0.0192144 0.001" pos="0.172393 -0.412875 0.781652" quat="0.618857 -0.226473 -0.222567 -0.718464" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0437612 0.0191583 0.001" pos="-0.0702634 -0.295074 0.697021" quat="0.52379 -0.403094 -0.19649 0.724259" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0786233 0.0255961 0.001" pos="0.0469997 -0.503732 0.646907" quat="0.843465 0.0247249 0.0401602 0.535109" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0540885 0.0181428 0.001" pos="-0.251948 -0.507327 0.796982" quat="0.22743 -0.00475576 0.501068 -0.834975" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.113417 0.0342995 0.001" pos="0.0561521 -0.668258 0.729337" quat="0.932779 0.017979 -0.345489 0.101183" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0757911 0.029541 0.001" pos="0.0982658 -0.599222 0.675806" quat="0.993128 0.092719 -0.0711076 -0.00658185" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0772783 0.0295872 0.001" pos="-0.151542 -0.551484 0.773821" quat="0.965407 -0.0512838 -0.203288 0.155029" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0611842 0.0241061 0.001" pos="-0.0597796 -0.572403 0.686725" quat="0.107941 0.202185 0.298545 0.926467" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.108171 0.044451 0.001" pos="-0.163283 -0.807634 0.834273" quat="0.786748 0.0801333 -0.464354 0.398725" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0940238 0.0331222 0.001" pos="0.252629 -0.406511 0.746508" quat="0.932315 -0.280304 -0.00164087 -0.228507" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0536749 0.023072 0.001" pos="-0.340028 -0.61572 0.735925" quat="0.193102 -0.107318 -0.127971 0.96686" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0657735 0.0216586 0.001" pos="-0.229302 -0.431716 0.855429" quat="0.0239454 0.119899 0.297688 0.946801" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0459093 0.0160599 0.001" pos="-0.0244261 -0.650507 0.686099" quat="0.712183 0.314891 -0.295211 0.553615" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0696952 0.0298134 0.001" pos="0.0370822 -0.687966 0.672624" quat="0.768614 -0.577866 -0.192623 -0.195447" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0933232 0.0334442 0.001" pos="-0.108375 -0.269122 0.685658" quat="0.541504 -0.0997117 0.350504 0.757614" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.076083 0.0336633 0.001" pos="-0.033545 -0.519299 0.656932" quat="0.526672 0.0737986 -0.048543 0.845467" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.100546 0.0310451 0.001" pos="-0.000962556 -0.420824 0.76997" quat="0.847855 -0.230361 -0.351653 -0.323136" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.0760427 0.0277242 0.001" pos="-0.0605478 -0.746594 0.679735" quat="0.590357 0.114995 -0.234841 -0.763613" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0997356 0.0376916 0.001" pos="-0.258027 -0.368879 0.841705" quat="0.239821 -0.157683 -0.55054 0.783918" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0809062 0.0250151 0.001" pos="0.27012 -0.307863 0.664706" quat="0.940011 0.198205 0.216252 0.174151" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.10782 -0.337146 0.3" quat="0.930086 0 0 -0.367341" material="board"/>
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
    <body name="avocado" pos="0.00218041 -0.377146 0.582772" quat="0.996833 0.0207811 -0.0767657 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194869 0.0194869 0.0223591" pos="0 0 -0.00121869" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0181933 0.0181933 0.0219751" pos="0 0 0.00160266" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0215778 0.00142835 0.00185643 0.0436977" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00142835 0.00185643 0.0436977 0.00571342 0.00742573 0.0658176" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00571342 0.00742573 0.0658176 0.0128552 0.0167079 0.0879374" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0299413 0.0188822 0.540317" xyaxes="-0.996727 -0.080844 0 -0.00858939 0.105899 0.99434" fovy="69.4"/>
  </worldbody>
</mujoco>
