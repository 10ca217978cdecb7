<mujoco model="hard-v1-041">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.283164" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.283164 0.0361707 -0.646206 0.528922" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0361707 -0.646206 0.528922 0.158002 -0.700746 0.706" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.158002 -0.700746 0.706 0.193697 -0.712189 0.837888" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.158002 -0.700746 0.706 0.266967 -0.684453 0.806427" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0361707 -0.646206 0.528922 0.0219955 -0.698577 0.74695" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.0219955 -0.698577 0.74695 -0.0423156 -0.738225 0.898075" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0219955 -0.698577 0.74695 -0.0488681 -0.714035 0.887641" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0219955 -0.698577 0.74695 -0.0291065 -0.76405 0.857253" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.283164 0.0698888 -0.543358 0.482056" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0698888 -0.543358 0.482056 0.065131 -0.544102 0.634645" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.065131 -0.544102 0.634645 0.0623261 -0.505337 0.743855" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.065131 -0.544102 0.634645 0.0412284 -0.529172 0.723017" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.065131 -0.544102 0.634645 0.0284307 -0.544659 0.742105" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0698888 -0.543358 0.482056 0.176649 -0.50749 0.607013" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.176649 -0.50749 0.607013 0.270476 -0.465665 0.669127" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.176649 -0.50749 0.607013 0.207781 -0.465667 0.701622" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0698888 -0.543358 0.482056 0.0790061 -0.573855 0.646603" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0790061 -0.573855 0.646603 0.0685944 -0.633966 0.744364" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0790061 -0.573855 0.646603 0.0622345 -0.54491 0.764467" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.283164 0.0269848 -0.424318 0.477525" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.0269848 -0.424318 0.477525 0.0957045 -0.328268 0.574536" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.0957045 -0.328268 0.574536 0.178179 -0.284206 0.63963" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.0957045 -0.328268 0.574536 0.0940456 -0.275168 0.665101" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.0269848 -0.424318 0.477525 0.0700656 -0.314742 0.569467" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.006" fromto="0.0700656 -0.314742 0.569467 0.122179 -0.253256 0.623794" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0700656 -0.314742 0.569467 0.128454 -0.264878 0.625233" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.283164 -0.0681764 -0.522574 0.444236" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0681764 -0.522574 0.444236 -0.15347 -0.466223 0.505174" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.15347 -0.466223 0.505174 -0.214399 -0.425699 0.505552" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.15347 -0.466223 0.505174 -0.223857 -0.452905 0.530663" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.15347 -0.466223 0.505174 -0.236363 -0.449667 0.518225" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="-0.0681764 -0.522574 0.444236 -0.140101 -0.440401 0.530753" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="-0.140101 -0.440401 0.530753 -0.228402 -0.423633 0.594674" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.140101 -0.440401 0.530753 -0.172417 -0.410718 0.609984" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.003" fromto="0.062901 -0.513283 0.721469 0.0252898 -0.319021 0.651547" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0646981 0.0233947 0.001" pos="0.0716158 -0.232602 0.670335" quat="0.361773 0.367475 -0.200532 0.832988" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0695376 0.0223453 0.001" pos="-0.102462 -0.696974 0.851549" quat="0.176485 -0.0200364 -0.0531097 0.982665" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0852769 0.0329836 0.001" pos="-0.0116409 -0.45393 0.690325" quat="0.442763 0.0547678 0.165126 0.879599" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0576941 0.0208313 0.001" pos="0.110575 -0.549029 0.725414" quat="0.883141 -0.35647 -0.231428 -0.198576" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113663 0.05 0.001" pos="0.244669 -0.761174 0.899629" quat="0.507115 -0.44929 -0.161512 -0.717556" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0595504 0.0243045 0.001" pos="0.0283192 -0.614838 0.727966" quat="0.288972 -0.357317 0.359372 -0.812201" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0547056 0.0169363 0.001" pos="0.166998 -0.224412 0.58357" quat="0.880572 -0.0326628 0.326702 0.341749" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0902197 0.0355186 0.001" pos="0.000184553 -0.864685 0.847987" quat="0.741009 -0.30016 0.275607 -0.533714" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108659 0.0360351 0.001" pos="0.0702341 -0.376623 0.717149" quat="0.632899 -0.00971753 -0.589191 -0.502192" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.106793 0.0467165 0.001" pos="-0.307368 -0.503235 0.556117" quat="0.357341 0.105448 0.0956149 -0.923063" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.080092 0.0269873 0.001" pos="0.183951 -0.315566 0.622164" quat="0.87459 0.430638 -0.1939 -0.109757" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.116204 0.0377994 0.001" pos="0.31478 -0.525564 0.660389" quat="0.953148 0.264479 -0.0922048 -0.114272" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0467499 0.0180081 0.001" pos="0.15913 -0.758198 0.86028" quat="0.462704 0.0775369 -0.512383 -0.719275" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0945719 0.0371261 0.001" pos="0.142731 -0.616196 0.769865" quat="0.896039 0.176735 -0.333888 -0.233232" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0783082 0.0317251 0.001" pos="0.185968 -0.32698 0.644702" quat="0.939772 0.00108009 -0.187547 -0.285751" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.119957 0.042913 0.001" pos="0.093798 -0.404337 0.701553" quat="0.225352 0.280467 0.369625 0.856698" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0663306 0.0251418 0.001" pos="0.0793495 -0.58514 0.80825" quat="0.701994 0.270171 -0.348751 0.559093" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0972119 0.0295528 0.001" pos="0.238578 -0.359452 0.696914" quat="0.80221 -0.354386 -0.111738 -0.467316" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0911247 0.0347605 0.001" pos="0.186878 -0.371236 0.667357" quat="0.644373 0.149605 0.244937 0.708807" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.112986 0.0420974 0.001" pos="0.0408168 -0.727827 0.977902" quat="0.901918 0.192125 -0.386166 0.0225188" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0590207 0.0246068 0.001" pos="-0.180822 -0.411219 0.44561" quat="0.56839 -0.340126 0.297872 0.6874" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0577583 0.0244966 0.001" pos="-0.0972015 -0.729372 0.847072" quat="0.00754714 0.0764211 -0.0488432 -0.99585" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0882448 0.0335725 0.001" pos="0.236566 -0.592398 0.806832" quat="0.692995 0.217154 -0.0197445 0.687177" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.112019 0.0445959 0.001" pos="0.224127 -0.270082 0.55048" quat="0.755992 0.608099 0.209158 -0.122248" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0608796 0.0259517 0.001" pos="0.131406 -0.54535 0.795657" quat="0.970844 0.115149 -0.20911 0.0218113" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0643545 0.0233075 0.001" pos="-0.227177 -0.395958 0.435461" quat="0.33533 -0.526506 0.0998906 0.774834" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0815752 0.0362626 0.001" pos="0.314996 -0.477806 0.58905" quat="0.614081 0.720401 0.2178 -0.237677" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.11766 0.0485031 0.001" pos="0.34864 -0.764582 0.750652" quat="0.915184 0.206854 0.0806345 -0.336373" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.048506 0.0154539 0.001" pos="-0.0468689 -0.655744 0.907735" quat="0.696366 0.0646554 -0.240626 0.673048" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.078397 0.0249698 0.001" pos="0.102872 -0.461758 0.77058" quat="0.816211 -0.222015 -0.193072 0.497224" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.123731 0.05 0.001" pos="0.0470616 -0.164165 0.696927" quat="0.442995 0.195693 -0.23512 0.842721" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0653832 0.0226772 0.001" pos="0.07044 -0.613258 0.728666" quat="0.811677 0.0779189 -0.292761 -0.4994" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.085987 0.0296785 0.001" pos="-0.207899 -0.487306 0.655058" quat="0.562545 -0.369119 -0.271359 -0.688229" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0975663 0.0385626 0.001" pos="0.108153 -0.252091 0.735477" quat="0.0308453 0.660868 -0.0271494 0.749376" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0903894 0.0273181 0.001" pos="0.239629 -0.619231 0.690843" quat="0.876536 -0.157719 0.101177 0.443364" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0503033 0.0222971 0.001" pos="-0.160178 -0.455176 0.656224" quat="0.706828 -0.306765 -0.245613 -0.588187" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0825032 0.0359181 0.001" pos="-0.217335 -0.432732 0.690004" quat="0.645482 -0.361381 -0.55511 -0.380274" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0439527 0.0174581 0.001" pos="0.0188423 -0.483607 0.691626" quat="0.474216 -0.134147 -0.202348 0.846274" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.120744 0.04172 0.001" pos="0.147196 -0.169233 0.594323" quat="0.671757 -0.265011 -0.174929 0.669262" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0550431 0.0223845 0.001" pos="0.126004 -0.53356 0.733896" quat="0.95083 -0.208918 -0.172268 -0.150328" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.118442 0.0391512 0.001" pos="-0.233301 -0.305939 0.562442" quat="0.491357 0.0777651 0.365351 0.786791" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.117713 0.0371142 0.001" pos="0.279887 -0.559061 0.798599" quat="0.786063 0.0641683 0.00171971 0.614804" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.121861 0.0454179 0.001" pos="0.028831 -0.676557 0.767555" quat="0.688183 -0.120361 -0.0674499 -0.712297" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0895789 0.0302257 0.001" pos="0.111832 -0.726849 0.723388" quat="0.840473 0.0180741 0.107908 -0.530692" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.096279 0.0356216 0.001" pos="0.0542556 -0.829142 0.852342" quat="0.894334 -0.104444 -0.0794102 -0.427729" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0533029 0.0208505 0.001" pos="-0.106856 -0.401001 0.615982" quat="0.909722 -0.239186 -0.327783 0.0880554" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0995452 0.0369148 0.001" pos="0.276758 -0.365435 0.626837" quat="0.775416 -0.00682088 0.169631 0.608202" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0966892 0.0358968 0.001" pos="0.287453 -0.659901 0.821998" quat="0.939769 -0.249573 -0.0834194 0.218149" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.102873 0.0340785 0.001" pos="0.28378 -0.545811 0.72689" quat="0.868804 -0.307346 -0.0833368 -0.379175" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0487924 0.0181065 0.001" pos="0.098292 -0.219132 0.576595" quat="0.68618 0.0408671 0.334836 0.644493" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.045192 0.015 0.001" pos="0.247844 -0.737026 0.833509" quat="0.643821 0.734753 -0.146845 -0.155143" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.121796 0.0463432 0.001" pos="-0.216654 -0.300113 0.629197" quat="0.628777 0.271233 0.0282284 0.7282" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.109947 0.035514 0.001" pos="-0.198614 -0.312565 0.519148" quat="0.698807 0.0911818 0.0141056 0.709335" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.12488 0.05 0.001" pos="-0.147489 -0.825455 0.868148" quat="0.328626 0.126734 -0.0351563 -0.935258" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0892444 0.0391663 0.001" pos="0.060726 -0.636856 0.770462" quat="0.797792 -0.0246631 -0.21854 -0.561391" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.119953 0.0456566 0.001" pos="0.191043 -0.682097 0.772896" quat="0.893072 -0.394607 -0.0276444 -0.214342" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0837272 0.0290271 0.001" pos="-0.0158335 -0.591839 0.749079" quat="0.0555868 0.225046 0.235632 0.943791" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.118537 0.05 0.001" pos="0.300229 -0.347506 0.619573" quat="0.611788 -0.505578 -0.193395 0.576806" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0683428 0.0242942 0.001" pos="-0.0189414 -0.530811 0.765897" quat="0.0884306 0.0403155 0.0729992 0.992585" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0620583 0.0259064 0.001" pos="-0.011415 -0.728051 0.923048" quat="0.686252 0.379276 -0.33244 0.524109" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0435548 0.0188219 0.001" pos="0.00814143 -0.518913 0.753689" quat="0.0841649 -0.168005 0.0331516 -0.981627" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0991609 0.0304426 0.001" pos="-0.00127672 -0.656164 0.958713" quat="0.465241 0.659678 0.109513 0.579985" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.107796 0.0407022 0.001" pos="0.142133 -0.700748 0.671412" quat="0.878945 0.0520863 0.0517796 -0.471234" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0994033 0.037916 0.001" pos="0.0272203 -0.184652 0.64438" quat="0.452086 -0.059646 0.0834094 0.88606" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.116633 0.05 0.001" pos="0.181709 -0.549522 0.819529" quat="0.976591 0.00934402 -0.214314 -0.0158869" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106372 0.0473162 0.001" pos="0.142931 -0.185209 0.607154" quat="0.662578 -0.509964 -0.217922 0.503426" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0845779 0.0365381 0.001" pos="-0.00910608 -0.435965 0.743005" quat="0.282419 0.248122 0.620082 0.688602" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0715514 0.0298389 0.001" pos="0.020888 -0.680923 0.861307" quat="0.757607 -0.16876 -0.602956 0.184377" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0484777 0.0194389 0.001" pos="0.0334876 -0.272204 0.683899" quat="-0.080468 0.128539 0.648539 0.745922" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0734379 0.0316111 0.001" pos="0.138164 -0.261054 0.70453" quat="0.247371 0.560882 -0.0178252 0.789874" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0683852 0.0214129 0.001" pos="-0.0281399 -0.791079 0.861866" quat="0.683442 -0.170542 0.0309236 -0.70913" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0696112 0.0296404 0.001" pos="0.250308 -0.606954 0.79292" quat="0.742388 -0.179352 -0.26078 0.590497" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.077451 0.034511 0.001" pos="0.280607 -0.458101 0.573811" quat="0.909322 -0.108177 0.333684 0.223798" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.084783 0.0312902 0.001" pos="-0.0861874 -0.65372 0.852642" quat="0.340546 0.169535 0.184952 0.906134" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0837333 0.0343185 0.001" pos="-0.288003 -0.449607 0.434073" quat="-0.129206 -0.470949 -0.231481 0.841385" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.10136 0.0361485 0.001" pos="-0.279466 -0.529991 0.597783" quat="0.366632 -0.355853 0.0464696 -0.858365" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0686562 0.030445 0.001" pos="0.186676 -0.314945 0.715789" quat="0.682217 -0.308918 -0.465118 -0.472032" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0651356 0.025389 0.001" pos="-0.243302 -0.377329 0.548884" quat="0.615359 -0.00339451 -0.188973 0.765252" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.108741 0.0359375 0.001" pos="-0.140087 -0.732598 0.829523" quat="0.0650211 -0.0197286 -0.135137 0.988494" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0746481 0.0244786 0.001" pos="0.15401 -0.214274 0.690248" quat="0.33714 0.501534 0.275023 0.747771" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0985536 0.0319623 0.001" pos="-0.107149 -0.773588 0.799275" quat="0.223964 0.160273 -0.18738 -0.94289" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0844833 0.0314684 0.001" pos="0.186524 -0.250833 0.544309" quat="0.790473 -0.393384 0.146869 0.445904" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.117157 0.0368088 0.001" pos="0.0591394 -0.746492 0.979818" quat="0.919892 -0.172851 -0.336776 -0.102486" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0585045 0.0186185 0.001" pos="0.174328 -0.2965 0.618031" quat="0.892712 0.411888 -0.140597 -0.116813" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111342 0.0419233 0.001" pos="0.115819 -0.273102 0.742877" quat="0.423012 -0.566713 -0.365702 -0.605111" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0752057 0.0278432 0.001" pos="0.0905605 -0.459456 0.77015" quat="0.776406 0.23281 0.130618 0.570904" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.117171 0.04097 0.001" pos="0.0591406 -0.156554 0.623536" quat="0.567463 -0.213232 -0.0662904 0.792543" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0722848 0.0218904 0.001" pos="0.275174 -0.383338 0.650269" quat="0.748167 0.0755011 0.174437 0.635702" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0460638 0.0203813 0.001" pos="-0.0176291 -0.707556 0.872856" quat="0.591419 0.345968 -0.276183 0.673983" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0846598 0.0337793 0.001" pos="0.251614 -0.500683 0.746256" quat="0.60055 -0.438894 -0.439245 -0.503761" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0995508 0.0330845 0.001" pos="-0.0853765 -0.365662 0.669278" quat="0.930395 0.119523 -0.246946 0.2431" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0622624 0.0276943 0.001" pos="0.241345 -0.455666 0.729331" quat="0.316381 0.591339 -0.172327 0.721474" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.121495 0.05 0.001" pos="-0.129114 -0.638326 0.911922" quat="0.399739 -0.0239267 -0.30605 0.863696" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.112874 0.041606 0.001" pos="0.289584 -0.340405 0.611657" quat="0.950669 -0.178412 0.153043 -0.202425" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0619284 0.0201091 0.001" pos="0.282571 -0.391359 0.653304" quat="0.735763 0.193032 0.291895 0.579818" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0732406 0.0302489 0.001" pos="0.2529 -0.647912 0.850126" quat="0.882666 0.237412 0.0302374 0.404502" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0809184 0.0286445 0.001" pos="-0.0773263 -0.657241 0.935708" quat="0.42685 0.367827 0.225336 0.794812" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100107 0.0428662 0.001" pos="-0.307013 -0.506503 0.447318" quat="0.252412 0.359722 -0.0572993 -0.89644" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.114 0.0403308 0.001" pos="0.250207 -0.359716 0.739874" quat="0.472707 0.444956 0.126002 0.750123" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.123119 0.0372989 0.001" pos="-0.0717351 -0.498745 0.77643" quat="-0.0244051 0.118725 0.388729 0.913345" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0716485 0.025701 0.001" pos="0.0919881 -0.583881 0.754412" quat="0.811417 0.0828239 -0.400996 -0.417066" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0871124 0.0356031 0.001" pos="-0.285391 -0.416828 0.575116" quat="-0.097687 0.358302 0.379146 0.847541" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.069494 0.0219544 0.001" pos="-0.0603595 -0.655582 0.807184" quat="0.338318 -0.125728 -0.52349 0.771811" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0814816 0.0319358 0.001" pos="0.0809212 -0.606928 0.754634" quat="0.799516 -0.19988 -0.194604 -0.531932" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0672778 0.0298454 0.001" pos="-0.0470999 -0.668776 0.941536" quat="0.641554 0.240231 -0.150744 0.712723" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.116385 0.0409026 0.001" pos="0.172645 -0.605268 0.781366" quat="0.901506 0.285908 -0.306246 -0.108427" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0637914 0.0191529 0.001" pos="0.0275092 -0.57307 0.761685" quat="0.34793 0.309031 -0.155152 0.87142" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0669503 0.0238952 0.001" pos="-0.174745 -0.410759 0.439433" quat="0.615813 -0.246857 0.398086 0.633533" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119441 0.0374131 0.001" pos="0.33997 -0.463037 0.688971" quat="0.923809 -0.381551 0.0152427 0.027618" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.115177 0.0446722 0.001" pos="0.29089 -0.38169 0.654588" quat="0.879158 0.254028 0.236761 0.326337" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.105099 0.033334 0.001" pos="0.266283 -0.396567 0.57466" quat="0.836184 0.0240663 0.311329 0.450878" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.102755 0.032986 0.001" pos="-0.222624 -0.318102 0.63499" quat="0.669811 0.178304 -0.113755 0.711773" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0980413 0.039545 0.001" pos="0.295563 -0.516159 0.764777" quat="0.754816 -0.23609 -0.440298 -0.425031" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.114499 0.0466945 0.001" pos="0.0465197 -0.861475 0.844785" quat="0.844313 0.18999 -0.159854 -0.474853" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0447184 0.0155479 0.001" pos="0.00572392 -0.519722 0.725229" quat="-0.0472466 -0.128098 0.460074 -0.87732" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.105736 0.0353578 0.001" pos="-0.235316 -0.522087 0.64545" quat="0.580274 -0.173248 -0.26934 -0.748814" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.10095 0.0321731 0.001" pos="0.102821 -0.674779 0.899423" quat="0.300503 0.133513 -0.538257 0.775985" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0796316 0.0353522 0.001" pos="0.218552 -0.697542 0.875687" quat="0.23317 -0.559377 -0.227042 -0.762352" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0409484 0.0181268 0.001" pos="-0.216029 -0.477751 0.587643" quat="0.532172 -0.0986732 -0.160959 -0.825317" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0779383 0.0273869 0.001" pos="0.152167 -0.791151 0.850049" quat="0.541931 -0.0794744 -0.160035 -0.821208" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.118352 0.0469214 0.001" pos="0.33 -0.425709 0.673304" quat="0.875306 -0.447476 -0.000663062 0.183317" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.118876 0.0392177 0.001" pos="-0.057678 -0.887596 0.814325" quat="0.624913 -0.0526699 0.316545 -0.711694" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.095584 0.031483 0.001" pos="0.0642309 -0.222754 0.691105" quat="0.533032 0.0610868 -0.635289 0.555475" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0909449 0.0319333 0.001" pos="0.031457 -0.848616 0.870301" quat="0.879448 0.0746612 -0.125233 -0.453115" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0886407 -0.290394 0.3" quat="0.970397 0 0 -0.241517" material="board"/>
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
    <body name="avocado" pos="0.0213593 -0.330394 0.54313" quat="0.99263 -0.0641688 0.1028 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0201621 0.0201621 0.0306976" pos="0 0 -0.000366457" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0198566 0.0198566 0.0305822" pos="0 0 0.000481916" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0290641 -0.00204766 -0.000287063 0.0552039" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00204766 -0.000287063 0.0552039 -0.00819062 -0.00114825 0.0813436" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00819062 -0.00114825 0.0813436 -0.0184289 -0.00258357 0.107483" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00773618 -0.0610422 0.579026" xyaxes="-0.994216 -0.107395 0 0.0141063 -0.130589 0.991336" fovy="69.4"/>
  </worldbody>
</mujoco>
