<mujoco model="hard-v2-279">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.306706" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.306706 -0.0242707 -0.481703 0.564569" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0242707 -0.481703 0.564569 -0.0965086 -0.3613 0.688335" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0965086 -0.3613 0.688335 -0.100924 -0.342522 0.699458" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0965086 -0.3613 0.688335 -0.096767 -0.344549 0.707792" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0965086 -0.3613 0.688335 -0.118824 -0.345174 0.701582" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0242707 -0.481703 0.564569 0.0154577 -0.374912 0.73465" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0154577 -0.374912 0.73465 0.0182731 -0.354241 0.75115" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0154577 -0.374912 0.73465 0.0368745 -0.359703 0.763559" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.0154577 -0.374912 0.73465 0.0124561 -0.353583 0.749566" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.306706 -0.0430647 -0.55742 0.483727" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="-0.0430647 -0.55742 0.483727 -0.0216836 -0.545384 0.618648" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.0216836 -0.545384 0.618648 -0.0569484 -0.528563 0.713061" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="-0.0216836 -0.545384 0.618648 0.0190052 -0.509201 0.706417" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0430647 -0.55742 0.483727 -0.00741614 -0.554118 0.610097" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.00741614 -0.554118 0.610097 -0.01622 -0.504161 0.693243" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.00741614 -0.554118 0.610097 0.00272344 -0.501242 0.684744" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.00741614 -0.554118 0.610097 -0.00371804 -0.502722 0.685002" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.306706 0.0275079 -0.621891 0.480656" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0275079 -0.621891 0.480656 0.0766796 -0.747353 0.546073" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0766796 -0.747353 0.546073 0.1273 -0.843969 0.560215" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0766796 -0.747353 0.546073 0.0604179 -0.824993 0.595091" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0766796 -0.747353 0.546073 0.0903914 -0.829391 0.628661" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.0275079 -0.621891 0.480656 0.122721 -0.611822 0.608329" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.122721 -0.611822 0.608329 0.192772 -0.559883 0.69215" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.122721 -0.611822 0.608329 0.145774 -0.569147 0.722968" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.122721 -0.611822 0.608329 0.218009 -0.629349 0.674194" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.306706 0.0802052 -0.502914 0.500504" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0802052 -0.502914 0.500504 0.207592 -0.441663 0.579914" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.207592 -0.441663 0.579914 0.325551 -0.405608 0.610428" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.207592 -0.441663 0.579914 0.239577 -0.390851 0.674049" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.207592 -0.441663 0.579914 0.274324 -0.352297 0.614104" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0802052 -0.502914 0.500504 0.153333 -0.525475 0.606825" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.153333 -0.525475 0.606825 0.172443 -0.52644 0.695618" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="0.153333 -0.525475 0.606825 0.204693 -0.562792 0.68746" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.153333 -0.525475 0.606825 0.16754 -0.500082 0.704426" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.0069282" fromto="0.0802052 -0.502914 0.500504 0.103495 -0.41639 0.622932" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.103495 -0.41639 0.622932 0.110495 -0.334673 0.672994" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.103495 -0.41639 0.622932 0.126451 -0.335243 0.668463" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.103495 -0.41639 0.622932 0.110154 -0.331354 0.657719" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="-0.0017062 -0.421049 0.66117 0.0332006 -0.39782 0.63843" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0917906 0.0301998 0.001" pos="-0.11335 -0.496327 0.655345" quat="0.137781 0.0748368 0.369822 0.915777" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.102179 0.0425444 0.001" pos="-0.209877 -0.408832 0.729732" quat="0.288025 -0.0962681 -0.141804 -0.94216" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0992541 0.0389313 0.001" pos="0.208118 -0.311134 0.635814" quat="0.919896 -0.302451 0.0135521 0.249261" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.118558 0.0498606 0.001" pos="-0.0398972 -0.317667 0.815628" quat="0.853301 0.0185641 -0.507064 0.120082" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0681354 0.0261844 0.001" pos="0.364996 -0.417759 0.682594" quat="0.855139 -0.0772932 -0.495774 -0.130272" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.107394 0.0373697 0.001" pos="0.120616 -0.603717 0.75902" quat="0.318515 -0.293589 -0.282195 -0.85599" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.118941 0.0455724 0.001" pos="0.209609 -0.61181 0.806083" quat="0.396174 0.561765 -0.338044 0.6428" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0880445 0.0390741 0.001" pos="0.237253 -0.274178 0.568011" quat="0.583825 -0.149028 0.145077 0.784788" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0670433 0.0232218 0.001" pos="0.00302487 -0.481056 0.731691" quat="0.804756 0.421541 -0.057909 0.413905" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0911262 0.0279344 0.001" pos="0.0929022 -0.896155 0.5289" quat="0.795962 -0.0865421 0.395298 -0.450216" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0718262 0.0298762 0.001" pos="0.149366 -0.276137 0.609132" quat="0.79294 -0.0565849 0.398223 0.457671" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.109864 0.0469134 0.001" pos="-0.105799 -0.222216 0.68467" quat="0.683575 -0.290481 -0.175909 0.646067" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0493715 0.0216029 0.001" pos="-0.0975441 -0.508132 0.659329" quat="0.238683 -0.0169747 0.252694 0.93749" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.111152 0.0480959 0.001" pos="0.0953317 -0.505956 0.751676" quat="0.938032 -0.248971 -0.231404 -0.0675403" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0808196 0.0354435 0.001" pos="0.144882 -0.601242 0.75169" quat="0.266096 -0.342182 -0.109266 -0.894519" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.120603 0.0483565 0.001" pos="0.0375512 -0.301477 0.556753" quat="0.37407 -0.330611 -0.00706887 0.86644" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0422234 0.015 0.001" pos="0.225034 -0.515223 0.703311" quat="0.743613 0.431436 -0.0196813 0.510407" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0782431 0.0266393 0.001" pos="-0.0109259 -0.777772 0.607426" quat="-0.0677038 -0.236494 0.338385 -0.908285" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0842089 0.02594 0.001" pos="0.155193 -0.640339 0.72459" quat="0.495728 -0.0691365 -0.262428 -0.824988" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0836654 0.0333625 0.001" pos="0.211608 -0.438252 0.703134" quat="0.837718 -0.0824845 -0.152495 0.517851" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0470285 0.0198278 0.001" pos="0.367991 -0.428032 0.57114" quat="0.856017 0.330665 0.250947 -0.308092" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0987854 0.0342924 0.001" pos="0.0161893 -0.803822 0.701337" quat="0.263397 0.33989 -0.463052 0.775035" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0729805 0.0292882 0.001" pos="0.183823 -0.577013 0.720958" quat="0.634244 0.372935 -0.327147 0.592983" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0594704 0.0237017 0.001" pos="0.120467 -0.298125 0.608651" quat="0.637284 -0.29852 0.200653 0.681538" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0962165 0.0367346 0.001" pos="0.108811 -0.251683 0.599773" quat="0.688214 -0.139179 0.346482 0.622045" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0931561 0.0355224 0.001" pos="0.0227464 -0.786075 0.673319" quat="-0.145704 0.523155 0.281956 0.790936" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123592 0.05 0.001" pos="0.062088 -0.569344 0.754234" quat="0.927481 -0.0680127 -0.335628 -0.15002" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0617525 0.0261565 0.001" pos="0.227833 -0.702815 0.694124" quat="0.749164 0.0524606 -0.216971 -0.623638" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0939385 0.0356513 0.001" pos="0.162 -0.843975 0.543452" quat="0.91496 0.174986 0.103308 -0.348648" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0876198 0.03025 0.001" pos="0.186576 -0.719036 0.644667" quat="0.660117 -0.419672 0.290724 -0.550999" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0631646 0.0245341 0.001" pos="-0.0916862 -0.595091 0.734903" quat="0.505046 -0.150731 -0.0231028 -0.849515" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0837135 0.0307999 0.001" pos="0.361026 -0.357502 0.535155" quat="0.83778 0.120419 0.477626 0.235577" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0966381 0.042096 0.001" pos="0.260539 -0.73051 0.653682" quat="0.828301 0.0663235 0.0666873 -0.552332" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0441826 0.0192361 0.001" pos="0.182308 -0.400289 0.678998" quat="0.0681614 0.314405 -0.0175691 0.946676" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0990233 0.0424409 0.001" pos="0.116073 -0.255813 0.572514" quat="0.40302 -0.602934 -0.093437 0.68214" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0697177 0.0221519 0.001" pos="0.347586 -0.356997 0.67622" quat="0.752291 0.253194 -0.348345 0.498605" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11559 0.0490194 0.001" pos="0.169644 -0.445311 0.696689" quat="0.681534 -0.364599 -0.215606 0.596735" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.114279 0.0468571 0.001" pos="0.128637 -0.443947 0.798135" quat="0.764268 -0.52038 0.0787802 -0.372683" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0767769 0.0326949 0.001" pos="0.211484 -0.842228 0.533466" quat="0.981078 -0.128732 0.144184 -0.0111919" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0552759 0.0201553 0.001" pos="0.19576 -0.533007 0.693259" quat="0.936593 0.0903891 0.0990437 0.323751" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0542072 0.0228445 0.001" pos="0.0840549 -0.886866 0.543502" quat="0.44448 0.213291 -0.172435 -0.852767" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.110318 0.0456341 0.001" pos="0.302751 -0.68261 0.600087" quat="0.90188 0.182657 0.262384 -0.290523" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.103871 0.0431783 0.001" pos="0.0504305 -0.251143 0.63816" quat="0.426414 -0.0534384 0.167032 0.887365" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0419748 0.0184328 0.001" pos="0.13281 -0.80884 0.573087" quat="0.830088 0.500739 -0.0476645 -0.240713" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0686661 0.0249332 0.001" pos="0.0982206 -0.494565 0.68595" quat="0.989323 -0.00481709 0.111442 0.0937902" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0807443 0.0308388 0.001" pos="0.0816041 -0.317144 0.747347" quat="0.356375 0.383584 -0.383523 0.760769" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0546989 0.0186301 0.001" pos="0.198797 -0.586564 0.672539" quat="0.859724 0.00930662 -0.0839645 -0.503724" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0532745 0.0175919 0.001" pos="0.176167 -0.445119 0.657204" quat="0.776746 -0.0849957 -0.0419572 0.62264" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0876459 0.0330222 0.001" pos="0.148846 -0.284568 0.598324" quat="0.829446 -0.0886894 0.311997 0.454766" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.113665 0.0423143 0.001" pos="0.309348 -0.547075 0.639228" quat="0.975678 -0.0327608 0.208836 0.0580245" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124251 0.05 0.001" pos="0.387032 -0.340722 0.534502" quat="0.953299 -0.016851 0.296503 0.0549759" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0475155 0.020256 0.001" pos="0.308262 -0.350337 0.666569" quat="0.845657 -0.237276 -0.464811 -0.111875" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.103498 0.0335014 0.001" pos="-0.0563745 -0.397898 0.659517" quat="0.495924 -0.290909 -0.181087 0.797896" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.124536 0.05 0.001" pos="0.265497 -0.513832 0.690525" quat="0.971575 -0.00949619 0.0403564 0.233072" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0569393 0.0174919 0.001" pos="0.0741837 -0.302211 0.705235" quat="0.282835 0.238179 -0.12876 0.920161" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0464783 0.0159428 0.001" pos="0.138617 -0.446154 0.710332" quat="0.510682 -0.0630321 -0.197067 0.834503" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0608362 0.0221035 0.001" pos="0.356843 -0.421934 0.548577" quat="0.904031 0.0220903 0.416959 -0.0915749" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116416 0.0391704 0.001" pos="0.234149 -0.296572 0.681913" quat="0.978782 0.117207 -0.0241451 0.166329" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.115145 0.0346587 0.001" pos="-0.0798134 -0.64728 0.753832" quat="0.628584 -0.0554473 -0.243696 -0.736492" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119537 0.0376755 0.001" pos="0.0450524 -0.908612 0.605327" quat="0.490406 -0.2026 -0.0418079 -0.846586" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0454537 0.0188539 0.001" pos="0.187233 -0.846689 0.552778" quat="0.99488 0.076851 0.0597259 -0.0272196" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.092389 0.0316692 0.001" pos="0.184187 -0.538894 0.700019" quat="0.758728 0.215972 -0.254083 0.55958" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0610761 0.0192481 0.001" pos="0.11835 -0.637459 0.734753" quat="0.354627 -0.493754 0.164747 -0.776727" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.105407 0.0324637 0.001" pos="0.160217 -0.289211 0.569517" quat="0.821338 -0.0584853 0.378897 0.422398" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0537157 0.0216617 0.001" pos="0.32315 -0.366603 0.560238" quat="0.815463 -0.127241 0.311322 0.471072" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0408744 0.0179313 0.001" pos="0.231869 -0.424456 0.718018" quat="0.566452 -0.331909 -0.285509 -0.698179" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.113835 0.0455279 0.001" pos="0.278984 -0.644093 0.734873" quat="0.912371 -0.091766 -0.152873 -0.368495" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0503181 0.0197462 0.001" pos="0.25466 -0.674105 0.644404" quat="0.876241 -0.133396 0.308809 -0.345029" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.062038 0.0216084 0.001" pos="0.0401825 -0.453916 0.659443" quat="0.835454 -0.141465 0.0677683 0.526699" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0994824 0.0308551 0.001" pos="0.147925 -0.252857 0.602204" quat="0.676277 -0.454007 0.0706225 0.575794" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0843585 0.0365885 0.001" pos="0.0178637 -0.556274 0.767883" quat="0.916834 0.136481 -0.364548 -0.0888483" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0651316 0.0216221 0.001" pos="-0.0737525 -0.474206 0.634845" quat="0.433545 0.203937 0.455933 0.750049" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0583026 0.0220816 0.001" pos="-0.00659379 -0.839398 0.579929" quat="0.168889 0.042195 0.143999 -0.974146" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0703956 0.029154 0.001" pos="0.0978087 -0.323639 0.745675" quat="0.942253 0.279014 0.0830512 0.165569" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.11327 0.0373336 0.001" pos="0.180019 -0.890941 0.570122" quat="0.922092 0.101469 0.136185 -0.347713" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0898856 0.0272488 0.001" pos="-0.201289 -0.38212 0.658219" quat="0.0694683 0.215554 -0.336079 -0.9142" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.112572 0.0394123 0.001" pos="0.37026 -0.337951 0.516011" quat="0.812765 -0.219314 0.329248 0.42768" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0893916 0.0370051 0.001" pos="0.213125 -0.821043 0.529736" quat="0.6729 0.728226 0.065642 -0.112175" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.124748 0.0441074 0.001" pos="0.216594 -0.751494 0.626166" quat="0.696357 0.425803 -0.243587 -0.523875" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0751965 0.0330425 0.001" pos="0.0855399 -0.888894 0.607028" quat="0.562064 -0.149338 -0.29491 -0.758162" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110927 0.045684 0.001" pos="0.276996 -0.398999 0.704406" quat="0.833184 0.0607428 -0.536924 0.117592" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0608285 0.0217402 0.001" pos="0.196975 -0.597389 0.75792" quat="0.642931 -0.338169 -0.369872 -0.579203" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0452981 0.0167219 0.001" pos="0.177258 -0.502801 0.692617" quat="0.606229 -0.149367 -0.226981 0.747433" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0866366 0.0311181 0.001" pos="0.202348 -0.329394 0.652564" quat="0.892968 -0.409783 -0.0736347 0.171067" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.113826 0.0423631 0.001" pos="0.120907 -0.519395 0.784835" quat="0.362634 0.344448 -0.32586 0.802288" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.115278 0.0478165 0.001" pos="-0.0434398 -0.40694 0.616285" quat="0.606943 -0.106535 0.103706 0.780715" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.11809 0.0478667 0.001" pos="-0.044791 -0.595984 0.769529" quat="0.505005 -0.2765 -0.375882 -0.726107" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.118411 0.0393475 0.001" pos="0.0554544 -0.630069 0.794253" quat="0.276719 -0.30581 -0.122273 -0.902749" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0861691 0.0310106 0.001" pos="-0.115181 -0.487655 0.706263" quat="0.100694 0.0278372 -0.385568 0.916746" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0852813 0.027429 0.001" pos="0.139911 -0.493388 0.647538" quat="0.605264 -0.409672 -0.310878 0.607601" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0932005 0.0299764 0.001" pos="0.268684 -0.477348 0.70154" quat="0.931975 0.275961 0.0392711 0.231788" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0982151 0.0408114 0.001" pos="0.0691006 -0.419617 0.660333" quat="0.859594 -0.287562 -0.0144721 0.422133" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.115445 0.036062 0.001" pos="-0.115407 -0.412235 0.704919" quat="0.519063 -0.0806123 -0.0715605 0.847912" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0568575 0.0229092 0.001" pos="-0.01623 -0.471854 0.703192" quat="0.836174 0.0622672 -0.135563 0.527787" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.073307 0.0299982 0.001" pos="0.0190633 -0.42511 0.675807" quat="0.835491 -0.0416126 0.0912586 0.540273" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.053716 0.0170041 0.001" pos="0.213901 -0.621848 0.742376" quat="0.383186 0.568576 -0.338362 0.644516" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0622737 0.0212031 0.001" pos="0.305281 -0.332633 0.550167" quat="0.833488 0.232442 0.492546 0.0931021" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.115118 0.0354102 0.001" pos="0.131669 -0.3016 0.539684" quat="0.731167 -0.253916 0.31174 0.551126" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0435515 0.0186864 0.001" pos="-0.0403312 -0.474501 0.713057" quat="0.755687 0.18587 0.0257984 0.627475" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0541529 0.0206326 0.001" pos="0.219198 -0.325115 0.667292" quat="0.491399 -0.333443 -0.381315 0.708478" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.10816 0.033126 0.001" pos="-0.0229517 -0.818991 0.684777" quat="-0.294554 0.271889 0.706486 0.58326" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0943546 0.0332195 0.001" pos="0.16302 -0.631631 0.7146" quat="0.674409 -0.107434 -0.0781171 -0.726312" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0831245 0.0350857 0.001" pos="0.0332543 -0.441033 0.639542" quat="0.855426 0.0221813 0.113782 0.504785" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.102047 0.0330268 0.001" pos="0.165384 -0.261161 0.582071" quat="0.793785 -0.325326 0.216007 0.466272" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.102361 0.0440291 0.001" pos="0.11968 -0.478983 0.642759" quat="0.539216 0.397856 0.489883 0.557648" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0884462 0.0370596 0.001" pos="0.125269 -0.900502 0.641656" quat="0.563758 -0.433329 -0.184316 -0.67855" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0806266 0.029693 0.001" pos="0.0821068 -0.306658 0.588326" quat="0.468188 -0.390143 -0.0180791 0.79263" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0449968 0.0163854 0.001" pos="0.144268 -0.57487 0.717072" quat="0.498952 -0.127437 -0.142442 -0.845291" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.113767 0.0495176 0.001" pos="0.29599 -0.627664 0.680837" quat="0.806176 0.541252 -0.138668 -0.194671" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0660624 0.0247135 0.001" pos="0.0786187 -0.529236 0.730459" quat="0.285153 0.141961 0.0359857 0.947228" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.112227 0.0408553 0.001" pos="0.251182 -0.62926 0.669394" quat="0.982461 -0.101212 -0.0818166 -0.133538" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.100815 -0.34204 0.3" quat="0.957162 0 0 -0.289552" material="board"/>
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
    <body name="avocado" pos="0.00918544 -0.38204 0.553724" quat="0.999067 0.0313068 0.0297361 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201766 0.0201766 0.0254965" pos="0 0 -0.00522945" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157665 0.0157665 0.0238488" pos="0 0 0.00687708" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0287259 0.00210115 -0.00115611 0.0480854" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00210115 -0.00115611 0.0480854 0.00840459 -0.00462445 0.067445" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00840459 -0.00462445 0.067445 0.0189103 -0.010405 0.0868045" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0340645 -0.0520067 0.537243" xyaxes="-0.996461 0.0840512 0 0.00644358 0.0763913 0.997057" fovy="69.4"/>
  </worldbody>
</mujoco>
