<mujoco model="hard-v2-043">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.29003" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.29003 -0.026346 -0.582156 0.417302" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.026346 -0.582156 0.417302 -0.116892 -0.644678 0.472664" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.116892 -0.644678 0.472664 -0.171995 -0.694339 0.475756" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.116892 -0.644678 0.472664 -0.204822 -0.659248 0.485183" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.026346 -0.582156 0.417302 0.0162335 -0.671413 0.484197" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0162335 -0.671413 0.484197 0.0774104 -0.719307 0.524016" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0162335 -0.671413 0.484197 0.0625237 -0.714913 0.552519" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0162335 -0.671413 0.484197 -0.00601196 -0.743053 0.531539" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.29003 0.0453477 -0.596951 0.540682" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0453477 -0.596951 0.540682 0.00480871 -0.677016 0.704189" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.00480871 -0.677016 0.704189 -0.0408239 -0.758826 0.776948" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.00480871 -0.677016 0.704189 -0.0579329 -0.744147 0.794487" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.00480871 -0.677016 0.704189 -0.0644522 -0.693766 0.818086" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0453477 -0.596951 0.540682 0.115153 -0.684319 0.661533" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.115153 -0.684319 0.661533 0.19227 -0.718755 0.75616" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.115153 -0.684319 0.661533 0.134941 -0.757346 0.728969" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0453477 -0.596951 0.540682 0.0550269 -0.718136 0.659697" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0550269 -0.718136 0.659697 0.109359 -0.780284 0.751368" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0550269 -0.718136 0.659697 0.0294704 -0.803623 0.73817" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.29003 0.0901035 -0.495816 0.474148" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0901035 -0.495816 0.474148 0.108078 -0.486774 0.623138" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.108078 -0.486774 0.623138 0.079104 -0.460871 0.718545" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.108078 -0.486774 0.623138 0.104047 -0.516199 0.737809" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0901035 -0.495816 0.474148 0.176826 -0.421829 0.544073" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.176826 -0.421829 0.544073 0.247326 -0.360427 0.566253" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.176826 -0.421829 0.544073 0.220915 -0.34551 0.590875" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.176826 -0.421829 0.544073 0.237352 -0.403552 0.614451" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0901035 -0.495816 0.474148 0.222203 -0.460287 0.536844" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.222203 -0.460287 0.536844 0.335583 -0.435664 0.545937" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.222203 -0.460287 0.536844 0.328457 -0.44343 0.537094" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.29003 -0.0192437 -0.423698 0.564393" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0192437 -0.423698 0.564393 -0.116582 -0.397533 0.742975" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.116582 -0.397533 0.742975 -0.177075 -0.339163 0.837802" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.116582 -0.397533 0.742975 -0.200375 -0.353957 0.822414" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.116582 -0.397533 0.742975 -0.110819 -0.34145 0.853979" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00848528" fromto="-0.0192437 -0.423698 0.564393 -0.0622777 -0.278645 0.6775" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0622777 -0.278645 0.6775 -0.0744682 -0.264574 0.687901" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="-0.0622777 -0.278645 0.6775 -0.0692062 -0.266667 0.698104" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.29003 -0.0409461 -0.486073 0.473049" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="-0.0409461 -0.486073 0.473049 -0.14797 -0.441496 0.562844" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="-0.14797 -0.441496 0.562844 -0.231658 -0.410533 0.574204" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="-0.14797 -0.441496 0.562844 -0.185488 -0.361736 0.636267" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="-0.0409461 -0.486073 0.473049 -0.0820943 -0.393214 0.555025" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.006" fromto="-0.0820943 -0.393214 0.555025 -0.0826906 -0.347071 0.628524" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="-0.0820943 -0.393214 0.555025 -0.0978661 -0.31047 0.579568" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="0.0861757 -0.467193 0.69526 0.0434909 -0.374565 0.657149" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.093578 0.031229 0.001" pos="-0.0293635 -0.272267 0.577516" quat="0.821385 -0.264392 -0.0255988 0.504745" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.054775 0.0184039 0.001" pos="0.329567 -0.502802 0.536754" quat="0.903873 -0.121501 0.0564639 -0.406279" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.120181 0.05 0.001" pos="0.0179775 -0.863955 0.795403" quat="0.388012 -0.176466 -0.0963255 -0.89946" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.123864 0.047775 0.001" pos="-0.0899418 -0.262449 0.65348" quat="0.91438 -0.0890772 -0.104874 0.380756" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0974201 0.0348849 0.001" pos="0.174973 -0.665937 0.540494" quat="0.913406 -0.315607 -0.151896 0.207387" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0638817 0.022505 0.001" pos="0.329209 -0.399069 0.484136" quat="0.823624 0.0128612 0.459487 0.332189" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0836642 0.0317177 0.001" pos="-0.117552 -0.387454 0.687514" quat="0.851702 0.186616 -0.463374 0.158314" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0695857 0.0232605 0.001" pos="0.234226 -0.29704 0.527014" quat="0.761086 -0.188437 0.312965 0.535997" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.094123 0.0416173 0.001" pos="0.04494 -0.807023 0.802801" quat="0.919854 0.00419817 -0.211442 -0.33037" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.109363 0.0422952 0.001" pos="-0.110557 -0.804974 0.799386" quat="0.412037 0.348318 -0.490175 -0.684564" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0601269 0.0196946 0.001" pos="-0.238932 -0.67278 0.490405" quat="0.131599 0.0806778 -0.15576 0.97566" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.119169 0.05 0.001" pos="-0.175485 -0.430101 0.657997" quat="0.118411 -0.372231 0.211122 -0.89602" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0503888 0.0218249 0.001" pos="0.0525306 -0.750389 0.539568" quat="0.854888 0.394612 -0.297131 -0.158622" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0923769 0.0358567 0.001" pos="-0.170684 -0.285747 0.623395" quat="0.28919 0.0814082 0.334078 0.893383" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118936 0.0399986 0.001" pos="0.29706 -0.511528 0.5818" quat="0.861438 0.309538 -0.148232 -0.37435" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.049174 0.01708 0.001" pos="0.0179814 -0.44697 0.708999" quat="0.117513 -0.0457919 0.0260194 0.991674" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0625423 0.0255257 0.001" pos="-0.213174 -0.409104 0.679665" quat="0.168407 -0.479906 0.0567469 -0.859133" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.12103 0.0451199 0.001" pos="-0.194532 -0.678171 0.781476" quat="0.0852459 -0.12085 0.207746 0.966938" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.101405 0.0391044 0.001" pos="-0.140388 -0.265623 0.595444" quat="0.807539 -0.166416 0.0676677 0.561789" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.053621 0.0218486 0.001" pos="-0.110127 -0.691025 0.765275" quat="-0.031207 0.145278 -0.306094 -0.940333" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0743416 0.029108 0.001" pos="0.235108 -0.289117 0.526359" quat="0.772469 -0.0743199 0.388264 0.49701" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0589139 0.0204819 0.001" pos="0.089719 -0.781047 0.485286" quat="0.752161 0.132354 0.243084 -0.598036" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0411163 0.015 0.001" pos="-0.079146 -0.27386 0.54138" quat="0.80483 0.138006 0.478203 0.323302" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111265 0.0422497 0.001" pos="-0.140679 -0.797652 0.422949" quat="0.708107 0.281753 0.0346365 -0.646529" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0991176 0.0368417 0.001" pos="-0.0756381 -0.756111 0.656055" quat="0.354293 0.245269 0.151071 -0.889661" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0442453 0.0168812 0.001" pos="0.362665 -0.448831 0.496566" quat="0.856556 -0.162311 0.488999 -0.029092" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123518 0.05 0.001" pos="-0.0624753 -0.846477 0.652824" quat="0.338831 0.131668 0.232733 -0.902049" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0999136 0.0358007 0.001" pos="-0.171586 -0.391735 0.741725" quat="0.516657 -0.527888 -0.36645 -0.565787" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0834775 0.0268934 0.001" pos="0.0531344 -0.807529 0.751039" quat="0.282133 -0.0710145 -0.159733 -0.943315" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.106879 0.039882 0.001" pos="0.0700134 -0.895511 0.745994" quat="0.5296 0.241058 -0.302068 -0.755096" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0831033 0.0299743 0.001" pos="0.0542474 -0.667611 0.635814" quat="0.599099 0.334307 -0.401865 0.606484" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0812567 0.0243791 0.001" pos="0.00794169 -0.708971 0.870746" quat="0.900933 0.00525838 -0.421653 -0.102474" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0745077 0.0325815 0.001" pos="0.181164 -0.73474 0.749048" quat="0.97618 -0.0413702 -0.0874713 0.194192" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0501516 0.0216738 0.001" pos="-0.229008 -0.688654 0.506771" quat="0.0568839 0.243351 -0.0467736 0.967138" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0816808 0.0312739 0.001" pos="-0.306369 -0.471354 0.582345" quat="0.335676 -0.0306777 -0.0394582 -0.94065" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0745637 0.0285019 0.001" pos="0.063607 -0.733933 0.60509" quat="0.42466 -0.540088 -0.298535 -0.662455" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.121278 0.049905 0.001" pos="-0.0919401 -0.258984 0.907766" quat="0.887936 -0.154685 -0.336593 0.272666" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.123616 0.0415847 0.001" pos="0.110384 -0.395651 0.803344" quat="0.658334 -0.298095 -0.565091 0.398005" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0487785 0.0215842 0.001" pos="0.204613 -0.336645 0.648313" quat="0.308677 0.548974 -0.21584 0.746163" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0580705 0.0199123 0.001" pos="-0.219489 -0.437351 0.621654" quat="0.166071 -0.247913 -0.0790505 -0.951163" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0546061 0.0239315 0.001" pos="-0.0739918 -0.746516 0.546091" quat="0.0309591 -0.103556 -0.0565326 -0.992533" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0532683 0.0227641 0.001" pos="-0.11111 -0.281906 0.824924" quat="0.67301 0.224074 0.3657 0.602587" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0752174 0.032666 0.001" pos="-0.0326524 -0.296409 0.853294" quat="0.955226 -0.144074 -0.0346508 0.256097" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.067724 0.0298205 0.001" pos="-0.240378 -0.698599 0.421696" quat="0.278113 0.45579 -0.00591298 -0.845502" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.045119 0.0178854 0.001" pos="0.205268 -0.293622 0.564853" quat="0.40873 -0.45034 -0.28626 0.740398" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0499102 0.0215009 0.001" pos="0.286257 -0.389593 0.53229" quat="0.913423 0.321028 0.176844 -0.176992" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0605457 0.0208936 0.001" pos="0.277011 -0.319085 0.547722" quat="0.921405 0.149274 0.332006 0.136022" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.118768 0.0370722 0.001" pos="-0.00686672 -0.856257 0.701752" quat="0.666466 0.368406 -0.0480679 -0.646366" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.108295 0.0392185 0.001" pos="0.37515 -0.352825 0.464852" quat="0.729722 -0.368393 0.172279 0.549648" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101497 0.0317993 0.001" pos="0.402776 -0.504834 0.484274" quat="0.878489 -0.192176 0.355237 -0.255211" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0796493 0.0344469 0.001" pos="0.38183 -0.514555 0.513639" quat="0.719302 0.542242 -0.138187 -0.411683" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0739755 0.0250051 0.001" pos="-0.197637 -0.342251 0.553738" quat="0.601409 -0.228026 -0.155655 0.749722" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.102581 0.0310894 0.001" pos="0.0518207 -0.621545 0.737429" quat="0.52308 -0.0655962 0.108779 -0.842764" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.110699 0.034924 0.001" pos="-0.081349 -0.85279 0.739176" quat="0.26247 0.571211 -0.507778 -0.589058" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.119121 0.0420637 0.001" pos="0.0140621 -0.39226 0.709471" quat="0.927674 0.0101684 -0.328511 -0.177195" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.075541 0.0235806 0.001" pos="-0.243116 -0.389873 0.813642" quat="0.187511 0.0204613 -0.226398 -0.955597" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0939159 0.0422436 0.001" pos="-0.26878 -0.342147 0.650413" quat="0.442309 0.365985 -0.120896 0.809816" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.109435 0.0372439 0.001" pos="0.280431 -0.703622 0.675776" quat="0.955084 -0.223191 0.186462 0.0568613" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.105624 0.0375864 0.001" pos="-0.120339 -0.82872 0.735301" quat="0.443912 0.210385 0.145674 -0.858755" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0600974 0.0198299 0.001" pos="-0.232726 -0.665849 0.419049" quat="0.0207969 0.503111 -0.0717446 -0.860988" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.120267 0.0496292 0.001" pos="0.116803 -0.626368 0.637185" quat="0.834661 0.101654 -0.334347 0.425699" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0595613 0.0192482 0.001" pos="-0.0405755 -0.35334 0.861355" quat="0.977845 -0.141625 -0.145488 -0.0509315" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0731072 0.0278524 0.001" pos="-0.0578031 -0.815018 0.742214" quat="0.0679967 -0.0103415 -0.188538 -0.979655" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0601973 0.0230464 0.001" pos="-0.0775102 -0.393378 0.891662" quat="0.844895 0.106492 -0.42059 -0.312915" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0548441 0.0214711 0.001" pos="0.0932982 -0.456558 0.77253" quat="0.504006 0.411135 0.118808 0.750221" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0773079 0.0295335 0.001" pos="0.292472 -0.332708 0.49066" quat="0.862533 0.0240951 0.479203 0.160689" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0646914 0.0240981 0.001" pos="0.13077 -0.676861 0.560185" quat="0.969571 -0.0190889 -0.0728285 0.232945" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0423871 0.0180928 0.001" pos="-0.212885 -0.70894 0.469232" quat="0.559733 -0.0954453 0.348166 -0.745902" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.123956 0.05 0.001" pos="0.261464 -0.798737 0.674062" quat="0.783239 -0.459938 0.371257 -0.192776" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0696349 0.0280492 0.001" pos="0.0506645 -0.838774 0.662285" quat="0.738358 0.109604 0.231677 -0.623812" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0996964 0.040052 0.001" pos="0.0720499 -0.626329 0.736112" quat="0.575177 0.172297 -0.217645 -0.76949" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0473254 0.0170023 0.001" pos="0.224965 -0.32942 0.522913" quat="0.706671 0.0530263 0.451829 0.541899" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.104082 0.0318962 0.001" pos="0.0238023 -0.826608 0.812812" quat="0.257944 -0.312008 -0.0468107 -0.913195" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.049779 0.0163474 0.001" pos="-0.140556 -0.289367 0.846919" quat="0.632206 0.591001 0.225406 0.447466" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0885564 0.0304226 0.001" pos="0.00840406 -0.705507 0.634816" quat="0.0056663 0.519704 0.0212452 0.854064" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0621892 0.0210897 0.001" pos="0.199898 -0.721244 0.713387" quat="0.992041 -0.0363827 -0.120182 -0.00937634" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0404437 0.015 0.001" pos="0.333615 -0.438568 0.494606" quat="0.852149 0.0631404 0.519441 -0.00604151" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.08156 0.0318143 0.001" pos="-0.123234 -0.26565 0.828492" quat="0.582017 -0.606135 -0.441063 0.315149" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0678222 0.0273254 0.001" pos="-0.17779 -0.382951 0.908099" quat="0.68165 -0.176174 -0.489647 -0.514355" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0486917 0.0218695 0.001" pos="-0.0294442 -0.282415 0.743892" quat="0.89731 0.00984609 -0.424702 -0.119855" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0925619 0.03614 0.001" pos="-0.150179 -0.781691 0.423825" quat="0.753028 0.067666 0.264566 -0.598644" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0556986 0.0228116 0.001" pos="-0.04911 -0.360628 0.880699" quat="0.954921 0.159578 -0.232024 -0.0939472" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0567239 0.0254466 0.001" pos="-0.0546632 -0.405504 0.650661" quat="0.832065 0.0356267 -0.462641 -0.303913" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.06568 0.0277184 0.001" pos="0.264932 -0.472461 0.646076" quat="0.800033 0.175691 -0.345536 -0.457914" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.120025 0.05 0.001" pos="0.0123552 -0.250485 0.580422" quat="0.927335 -0.177514 -0.0919765 0.316353" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0497956 0.0150938 0.001" pos="-0.194816 -0.641309 0.461843" quat="0.157933 -0.0710253 0.136721 0.975356" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.104164 0.0421876 0.001" pos="-0.221829 -0.269393 0.570298" quat="0.323732 -0.49266 -0.29144 0.753357" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0479675 0.0186911 0.001" pos="0.0223155 -0.728581 0.71712" quat="0.0634914 -0.453331 -0.0190153 -0.888875" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0954837 0.0358734 0.001" pos="-0.220132 -0.314439 0.732561" quat="0.304946 -0.218585 0.0535516 0.925397" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0683446 0.0273858 0.001" pos="0.0233076 -0.802672 0.782155" quat="0.912736 0.0185213 -0.131692 -0.3863" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.100184 0.0320614 0.001" pos="-0.27436 -0.657831 0.446554" quat="0.175733 -0.0805682 0.2851 0.9388" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.115782 0.0376319 0.001" pos="0.129204 -0.736794 0.441137" quat="0.935064 -0.141316 0.264047 -0.189641" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0561411 0.0244706 0.001" pos="-0.164338 -0.367631 0.703935" quat="0.774583 -0.220608 -0.55384 -0.211222" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0460672 0.0197862 0.001" pos="0.207797 -0.663683 0.761168" quat="0.720467 0.469593 0.0800353 0.503989" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0537047 0.0164554 0.001" pos="0.206576 -0.38101 0.671591" quat="0.338639 0.40168 -0.271445 0.806408" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.110466 0.0402598 0.001" pos="-0.270404 -0.3366 0.480533" quat="0.545744 -0.218529 0.403181 0.701323" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0785436 0.0329991 0.001" pos="-0.0514058 -0.827778 0.718708" quat="0.59414 0.258872 0.134495 -0.749596" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0726686 0.0292019 0.001" pos="0.0687743 -0.782949 0.503222" quat="0.771261 -0.114516 0.307176 -0.545605" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0771921 0.0260714 0.001" pos="-0.0183427 -0.74248 0.87722" quat="0.838494 0.0934527 -0.532709 0.0664413" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0731778 0.031296 0.001" pos="0.369463 -0.450394 0.469967" quat="0.864868 0.0646428 0.48372 -0.117643" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0586628 0.020574 0.001" pos="-0.0127847 -0.328788 0.642846" quat="0.960681 0.227137 -0.0669055 0.144999" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0962141 0.0306643 0.001" pos="-0.046639 -0.660148 0.850528" quat="0.575473 0.310377 -0.399561 0.642533" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0415564 0.015152 0.001" pos="0.354259 -0.399734 0.506884" quat="0.812528 -0.105793 0.366953 0.440398" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.103786 0.0328421 0.001" pos="0.0342248 -0.806816 0.839464" quat="0.248179 -0.349497 -0.288435 -0.856192" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0521596 0.0228345 0.001" pos="-0.0292777 -0.798185 0.776274" quat="0.792164 -0.122529 0.132718 -0.582966" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.063737 0.0280058 0.001" pos="0.229411 -0.328592 0.6372" quat="0.595269 0.308586 0.135458 0.729439" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.066881 0.0297053 0.001" pos="0.136685 -0.671303 0.524404" quat="0.830406 0.499968 0.076936 0.233537" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.114711 0.05 0.001" pos="-0.0742105 -0.291815 0.880186" quat="0.902104 0.0637221 -0.296091 0.307374" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0937487 0.040248 0.001" pos="-0.239037 -0.722776 0.556522" quat="0.302144 -0.316965 -0.368984 -0.819813" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0932209 0.0336505 0.001" pos="0.105381 -0.621621 0.725357" quat="0.699347 0.123756 -0.112357 -0.694964" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.08223 0.0314181 0.001" pos="0.208634 -0.739582 0.65993" quat="0.955958 -0.199707 0.139093 -0.164057" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0871396 0.0361856 0.001" pos="-0.269654 -0.372421 0.75606" quat="0.0560633 0.225943 0.0858436 -0.96873" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.122526 0.04034 0.001" pos="0.0302979 -0.840524 0.547696" quat="0.309524 -0.518319 0.573672 -0.553571" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.04678 0.015 0.001" pos="0.315979 -0.386279 0.532718" quat="0.809746 -0.0136616 0.0911853 0.579492" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0784383 0.024861 0.001" pos="0.161951 -0.303365 0.639587" quat="0.420248 0.208734 -0.297475 0.831463" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.105363 0.0342432 0.001" pos="-0.0573862 -0.64921 0.850509" quat="0.399497 0.470589 -0.10002 0.780349" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0683927 0.0257904 0.001" pos="0.36145 -0.362953 0.514339" quat="0.682556 -0.434977 -0.0920766 0.58003" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0963511 0.0418274 0.001" pos="-0.257158 -0.48998 0.517579" quat="0.294789 0.226317 0.036439 -0.92766" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0730664 0.0270364 0.001" pos="0.0543695 -0.79785 0.817875" quat="0.374063 -0.218791 -0.635943 -0.638579" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.101433 0.0389114 0.001" pos="0.341377 -0.441118 0.578062" quat="0.946679 0.224757 0.117963 -0.198414" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0616703 0.0241024 0.001" pos="0.155228 -0.734468 0.821423" quat="0.187632 -0.472466 -0.121677 -0.852505" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.100177 0.040267 0.001" pos="0.226175 -0.419641 0.658897" quat="0.778406 -0.274612 -0.510458 -0.24105" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0924196 0.0325603 0.001" pos="-0.132292 -0.728222 0.746764" quat="0.00888598 -0.0238128 -0.0685268 0.997325" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0882349 0.032641 0.001" pos="-0.285184 -0.430551 0.650939" quat="0.208448 -0.373992 -0.277021 -0.860197" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0440514 0.0162935 0.001" pos="0.0296781 -0.484445 0.699704" quat="0.144675 0.0492476 -0.509013 -0.847083" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.110167 0.0459212 0.001" pos="0.00375278 -0.552867 0.757605" quat="0.405249 -0.186466 0.0265994 -0.894593" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.085239 0.0373405 0.001" pos="-0.107052 -0.252673 0.814119" quat="0.686401 0.228391 0.359145 0.589666" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0676845 0.0274514 0.001" pos="-0.233322 -0.301168 0.772682" quat="0.387434 -0.298972 -0.0457467 0.870872" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.100377 0.0347431 0.001" pos="0.292037 -0.356994 0.664355" quat="0.742368 0.429175 -0.412617 0.30732" material="leaf"/>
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
    <body name="avocado" pos="0.013306 -0.38055 0.557358" quat="0.995509 0.0579706 0.0748471 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0213262 0.0213262 0.0327073" pos="0 0 -0.00102852" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0204912 0.0204912 0.0323832" pos="0 0 0.00135258" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0317358 0.00166974 0.00196938 0.0550936" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00166974 0.00196938 0.0550936 0.00667897 0.00787753 0.0784514" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00667897 0.00787753 0.0784514 0.0150277 0.0177244 0.101809" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0167434 -0.0247598 0.555202" xyaxes="-0.999267 -0.0382709 0 -0.00101131 0.0264056 0.999651" fovy="69.4"/>
  </worldbody>
</mujoco>
