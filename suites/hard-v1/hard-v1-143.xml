<mujoco model="hard-v1-143">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304787" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304787 0.141754 -0.586759 0.552285" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.141754 -0.586759 0.552285 0.311118 -0.665149 0.661765" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.311118 -0.665149 0.661765 0.438019 -0.717106 0.676357" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.311118 -0.665149 0.661765 0.406176 -0.639471 0.76831" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.311118 -0.665149 0.661765 0.446103 -0.747397 0.693052" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.141754 -0.586759 0.552285 0.212883 -0.683163 0.728787" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.212883 -0.683163 0.728787 0.295982 -0.769814 0.796663" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.212883 -0.683163 0.728787 0.336544 -0.764371 0.80956" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.212883 -0.683163 0.728787 0.29185 -0.699754 0.830706" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.141754 -0.586759 0.552285 0.211419 -0.69863 0.74396" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.211419 -0.69863 0.74396 0.316058 -0.726131 0.884936" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.211419 -0.69863 0.74396 0.247647 -0.807884 0.855959" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.211419 -0.69863 0.74396 0.301366 -0.789249 0.835241" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.304787 0.00981675 -0.472125 0.48108" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.00981675 -0.472125 0.48108 -0.0374808 -0.405344 0.567081" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0374808 -0.405344 0.567081 -0.0358614 -0.336464 0.602624" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0374808 -0.405344 0.567081 -0.0496361 -0.337175 0.605138" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.00981675 -0.472125 0.48108 0.0715958 -0.406906 0.58563" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0715958 -0.406906 0.58563 0.149315 -0.369288 0.626407" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.0715958 -0.406906 0.58563 0.151428 -0.390175 0.652003" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.304787 -0.13648 -0.58423 0.548261" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.13648 -0.58423 0.548261 -0.317162 -0.660886 0.623093" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.317162 -0.660886 0.623093 -0.38681 -0.69342 0.735401" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.317162 -0.660886 0.623093 -0.408914 -0.644505 0.708886" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.317162 -0.660886 0.623093 -0.437153 -0.659913 0.729319" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.13648 -0.58423 0.548261 -0.149928 -0.642547 0.723682" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.149928 -0.642547 0.723682 -0.199451 -0.62758 0.843677" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.149928 -0.642547 0.723682 -0.244686 -0.692327 0.824533" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.13648 -0.58423 0.548261 -0.282631 -0.710867 0.653502" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.282631 -0.710867 0.653502 -0.379375 -0.712336 0.757636" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.282631 -0.710867 0.653502 -0.399846 -0.708042 0.756397" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.282631 -0.710867 0.653502 -0.368791 -0.828678 0.707946" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.003" fromto="-0.149928 -0.642547 0.723682 0.0401995 -0.374335 0.625761" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.114284 0.0396942 0.001" pos="-0.121823 -0.2877 0.518937" quat="0.351661 -0.281754 0.0772488 0.889372" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0905274 0.0290438 0.001" pos="0.479847 -0.801186 0.608766" quat="0.786289 0.204028 0.397062 -0.427157" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.091908 0.0279023 0.001" pos="-0.479634 -0.732177 0.699193" quat="0.176585 0.186252 -0.058547 -0.964728" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.102978 0.0387714 0.001" pos="0.330136 -0.788214 0.924926" quat="0.247371 -0.6416 -0.118671 -0.716292" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.112381 0.0452951 0.001" pos="-0.428302 -0.692258 0.620295" quat="0.184815 -0.218376 0.413868 0.864216" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0570707 0.0211384 0.001" pos="0.407755 -0.791446 0.711004" quat="0.703364 0.00169285 -0.264596 -0.659746" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0405052 0.0150901 0.001" pos="0.237115 -0.857489 0.833392" quat="0.63516 0.0411537 0.273327 -0.721228" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0502971 0.0181103 0.001" pos="0.441127 -0.780713 0.738261" quat="0.74462 -0.146678 -0.399058 -0.514567" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0698723 0.0228174 0.001" pos="-0.384164 -0.773464 0.719628" quat="0.673219 0.0720363 -0.0772419 -0.731861" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0786005 0.0253303 0.001" pos="0.360815 -0.715779 0.811754" quat="0.963687 -0.0685511 -0.171183 0.193142" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0917347 0.0316275 0.001" pos="-0.130806 -0.292082 0.602328" quat="0.229888 -0.0536778 -0.260344 0.936211" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.101245 0.0399237 0.001" pos="0.530677 -0.646911 0.676221" quat="0.854305 0.410743 0.138571 0.286793" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0420079 0.0185996 0.001" pos="-0.404293 -0.677055 0.755459" quat="0.722436 -0.136434 -0.473883 -0.484673" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0816502 0.0330609 0.001" pos="-0.377732 -0.623265 0.722295" quat="0.506227 -0.2149 -0.390403 0.738335" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.121692 0.0451296 0.001" pos="0.449471 -0.818714 0.595628" quat="0.638162 0.439813 0.0167789 -0.631689" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.059694 0.0227812 0.001" pos="-0.361663 -0.593975 0.687839" quat="0.666445 -0.000796652 -0.329621 0.66873" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.122876 0.05 0.001" pos="-0.382533 -0.568969 0.772853" quat="0.602744 0.255359 -0.143646 0.742198" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0967375 0.0393323 0.001" pos="-0.476453 -0.637359 0.624183" quat="0.138164 -0.255465 0.111342 0.950395" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0800379 0.0339775 0.001" pos="-0.063155 -0.351815 0.679778" quat="0.283076 0.528673 -0.29252 0.744852" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0682858 0.0265375 0.001" pos="-0.289183 -0.651605 0.767195" quat="0.0499356 -0.201283 -0.512319 0.833379" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.122154 0.0380777 0.001" pos="0.230922 -0.823535 0.902836" quat="0.553628 -0.168408 -0.233601 -0.781387" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0932569 0.0382721 0.001" pos="0.273041 -0.777704 0.894025" quat="0.081661 -0.659963 0.0390457 -0.745826" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0402515 0.0165492 0.001" pos="0.321263 -0.782466 0.75243" quat="0.869354 0.244101 0.290083 -0.317002" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0694074 0.0220657 0.001" pos="0.517601 -0.711907 0.665607" quat="0.819741 -0.501546 0.0301327 0.274896" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0756841 0.0286535 0.001" pos="0.387446 -0.802292 0.698689" quat="0.694094 -0.0300851 -0.116228 -0.709802" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.123426 0.0417202 0.001" pos="0.207084 -0.659025 0.918161" quat="0.0951108 0.524435 0.0918139 0.841126" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0646045 0.0266389 0.001" pos="-0.339369 -0.766533 0.787412" quat="0.755601 -0.169735 -0.344136 -0.530875" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.049799 0.0171006 0.001" pos="0.361069 -0.709993 0.805875" quat="0.897048 -0.305879 -0.204084 0.245138" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0763454 0.0277149 0.001" pos="0.260734 -0.639575 0.884112" quat="0.570404 0.256021 -0.33456 0.705098" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0690715 0.0228499 0.001" pos="-0.431172 -0.578395 0.66935" quat="0.419382 -0.270931 -0.240859 0.832287" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0751569 0.0299785 0.001" pos="0.369928 -0.741429 0.765883" quat="0.963384 -0.226125 0.0926742 0.110315" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0468555 0.020861 0.001" pos="0.24773 -0.779769 0.735223" quat="0.679461 0.093483 0.201417 -0.699303" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117898 0.0481746 0.001" pos="0.379623 -0.832693 0.74371" quat="0.912521 -0.103182 0.344926 -0.194123" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0717859 0.023427 0.001" pos="0.246534 -0.7154 0.901805" quat="0.270501 -0.419075 -0.303885 -0.811701" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0997423 0.0318863 0.001" pos="0.371172 -0.775021 0.79594" quat="0.908747 -0.140829 0.21742 -0.327223" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0737217 0.0249913 0.001" pos="0.285114 -0.616711 0.840417" quat="0.746799 0.174505 -0.145179 0.62511" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.106854 0.0419128 0.001" pos="-0.406632 -0.678873 0.845755" quat="0.623641 -0.486116 -0.416062 -0.44906" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0576704 0.0202869 0.001" pos="-0.430989 -0.637712 0.750431" quat="0.408733 0.170212 0.117194 0.888949" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0937005 0.0386867 0.001" pos="0.260822 -0.798367 0.802672" quat="0.668828 -0.288465 0.147073 -0.669198" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.109817 0.0461516 0.001" pos="0.535336 -0.712417 0.617433" quat="0.906729 -0.244893 0.270763 0.211087" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.055752 0.0233204 0.001" pos="0.232903 -0.786509 0.851709" quat="0.468416 -0.228821 -0.447148 -0.726833" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.106266 0.0326055 0.001" pos="-0.243443 -0.62384 0.920155" quat="0.647517 0.246755 -0.429128 0.579382" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0826596 0.0351699 0.001" pos="0.164186 -0.82602 0.891181" quat="0.163696 -0.259093 0.00406319 -0.951871" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0762611 0.029273 0.001" pos="0.450292 -0.702832 0.594331" quat="0.822121 -0.289499 0.462605 0.162185" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0790089 0.0273981 0.001" pos="0.399952 -0.721 0.766362" quat="0.963707 0.135574 0.183453 0.138689" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0531142 0.0187268 0.001" pos="-0.449709 -0.719267 0.706888" quat="0.502903 0.0354452 -0.00395028 -0.863607" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0655881 0.0219049 0.001" pos="-0.320073 -0.652735 0.754072" quat="0.775654 0.360008 -0.353352 0.379338" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0825824 0.0325402 0.001" pos="-0.428162 -0.67756 0.681851" quat="0.158007 -0.231268 -0.107455 0.95394" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0509425 0.0220987 0.001" pos="-0.4131 -0.793467 0.720394" quat="0.0915759 0.180796 0.0514833 0.977894" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.119018 0.0375449 0.001" pos="-0.338147 -0.776119 0.868057" quat="0.766456 -0.257604 -0.389179 -0.441277" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0853998 0.0269205 0.001" pos="-0.478538 -0.572655 0.715365" quat="0.492094 0.116966 0.26767 0.82007" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0780878 0.0280394 0.001" pos="0.182994 -0.404781 0.704113" quat="0.78503 -0.274364 -0.406555 -0.378373" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0561422 0.0190701 0.001" pos="0.312909 -0.752084 0.790003" quat="0.839708 0.28097 -0.0237192 -0.464095" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0783396 0.0299427 0.001" pos="0.298768 -0.789101 0.825468" quat="0.748109 -0.176686 0.0940667 -0.632667" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0914641 0.0305766 0.001" pos="-0.367252 -0.672186 0.793947" quat="0.700699 -0.357068 -0.467253 -0.403976" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0952226 0.0357607 0.001" pos="0.410205 -0.696254 0.788655" quat="0.924243 0.287595 0.101444 0.229725" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0927081 0.0288988 0.001" pos="-0.310576 -0.665076 0.747353" quat="0.0411266 -0.203534 -0.0342467 0.977604" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.062384 0.0279365 0.001" pos="0.35125 -0.826023 0.788899" quat="0.851498 0.311865 0.219948 -0.359602" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0654373 0.0249636 0.001" pos="-0.374152 -0.842815 0.632717" quat="0.439339 0.369557 0.199161 -0.794193" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107546 0.0464858 0.001" pos="0.429372 -0.816643 0.625293" quat="0.604112 0.463831 -0.159337 -0.628109" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122528 0.0382052 0.001" pos="0.408164 -0.838273 0.615453" quat="0.556814 0.474952 -0.135274 -0.667892" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0576455 0.0219001 0.001" pos="0.399271 -0.754203 0.774357" quat="0.959441 0.105871 0.257451 0.0445338" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0554363 0.0185117 0.001" pos="0.418852 -0.793739 0.717673" quat="0.67824 -0.207917 -0.111572 -0.695926" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.116863 0.0481874 0.001" pos="-0.130667 -0.26011 0.554499" quat="0.323563 -0.189856 0.00498252 0.92695" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0978615 0.0344275 0.001" pos="-0.331688 -0.73859 0.852823" quat="0.815783 -0.141506 -0.510701 -0.231643" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0680043 0.0274373 0.001" pos="-0.319165 -0.660072 0.807148" quat="0.1281 -0.186942 -0.446036 0.865849" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0719689 0.024235 0.001" pos="-0.372811 -0.606656 0.730889" quat="0.532881 0.345299 0.0127151 0.772427" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.110899 0.0427689 0.001" pos="0.39345 -0.752041 0.769098" quat="0.884668 0.438437 0.154851 -0.0340204" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.104977 0.0368864 0.001" pos="0.344476 -0.851926 0.808865" quat="0.952213 -0.108825 0.182434 -0.219468" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.121498 0.0477686 0.001" pos="-0.320737 -0.622935 0.790329" quat="0.0389924 -0.0744651 0.0935191 0.992063" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0704863 0.022439 0.001" pos="0.253922 -0.803363 0.778066" quat="0.547391 -0.332559 0.297203 -0.708123" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120505 0.05 0.001" pos="0.257619 -0.364742 0.573454" quat="0.898322 -0.308275 0.247417 0.191751" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0756955 0.0308795 0.001" pos="0.381992 -0.699439 0.832425" quat="0.832583 -0.407456 -0.326836 0.184291" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0636865 0.0197765 0.001" pos="0.324976 -0.759998 0.904368" quat="0.805548 0.0334562 -0.53478 0.25295" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0747222 0.0292409 0.001" pos="0.361654 -0.831525 0.757406" quat="0.786889 -0.186661 0.448045 -0.381075" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0595105 0.0205605 0.001" pos="0.454259 -0.682974 0.738516" quat="0.881714 0.362529 -0.00690907 -0.301837" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0474581 0.0198248 0.001" pos="-0.410976 -0.646203 0.778666" quat="0.758096 0.218981 -0.535774 0.300473" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0648267 0.0245809 0.001" pos="0.182259 -0.318001 0.63742" quat="0.758662 -0.342847 -0.123636 0.540001" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.102889 0.0335617 0.001" pos="0.324323 -0.83568 0.859206" quat="0.784924 0.0283978 -0.023846 -0.618482" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0624789 0.0254223 0.001" pos="0.321829 -0.828112 0.846429" quat="0.984517 0.097223 0.0488968 -0.137415" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.064974 0.0279707 0.001" pos="-0.346001 -0.761917 0.801873" quat="0.781837 -0.0906288 -0.424643 -0.447432" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0809437 0.0264833 0.001" pos="0.447505 -0.650527 0.683614" quat="0.958756 -0.116091 -0.081369 0.246351" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0738823 0.0290536 0.001" pos="0.378303 -0.763009 0.810586" quat="0.984901 0.110841 0.0997043 0.0880003" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0666829 0.0252912 0.001" pos="0.212367 -0.399907 0.588272" quat="0.936572 -0.195165 0.260077 -0.130778" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0513343 0.01944 0.001" pos="-0.078986 -0.327076 0.649577" quat="0.149766 0.391337 -0.0962318 0.902865" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0837464 0.0279095 0.001" pos="-0.39293 -0.818845 0.615021" quat="-0.118188 0.441334 -0.589314 -0.666307" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0669532 0.0209779 0.001" pos="-0.453606 -0.635603 0.644177" quat="0.173462 -0.250286 0.0564424 0.950832" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0489855 0.0157837 0.001" pos="-0.0797624 -0.307054 0.56103" quat="0.491634 -0.0973045 0.472125 0.725208" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.117967 0.05 0.001" pos="0.224276 -0.879625 0.876397" quat="0.363278 -0.353962 0.246843 -0.825717" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0833895 0.027159 0.001" pos="-0.481593 -0.689815 0.704768" quat="-0.0233635 -0.289871 -0.389977 0.873697" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.110834 0.0372478 0.001" pos="-0.493038 -0.80882 0.709496" quat="0.0735978 -0.0297916 -0.444821 0.892093" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.119413 0.05 0.001" pos="-0.329518 -0.615313 0.817801" quat="0.679993 0.341096 -0.186184 0.621771" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0681593 0.0299429 0.001" pos="0.197937 -0.724057 0.864214" quat="0.20197 0.541374 -0.110248 0.808683" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0693392 0.0245335 0.001" pos="-0.357634 -0.89847 0.661927" quat="0.752282 0.0145807 0.351864 -0.556822" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0718455 0.0308142 0.001" pos="-0.158551 -0.683417 0.896132" quat="0.855184 0.064317 -0.379268 -0.347389" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.119279 0.0472401 0.001" pos="0.26098 -0.886105 0.752587" quat="0.637758 0.0396678 0.161069 -0.752162" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0538506 0.0179864 0.001" pos="-0.232126 -0.602823 0.767824" quat="0.242938 0.0932634 0.609972 0.748477" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.100254 0.0316712 0.001" pos="-0.430035 -0.738388 0.695861" quat="0.0665033 0.109035 0.27797 0.952062" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0859015 0.0361976 0.001" pos="0.437986 -0.544271 0.758004" quat="0.806111 0.0883972 0.126011 0.571395" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.080981 0.0271596 0.001" pos="-0.0648264 -0.348557 0.681733" quat="0.278147 0.523995 -0.289548 0.751149" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0615697 0.0212122 0.001" pos="0.389202 -0.768082 0.673307" quat="0.73775 0.173245 -0.181442 -0.62673" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.117117 0.03628 0.001" pos="0.251174 -0.819205 0.814912" quat="0.659744 -0.239707 0.0614967 -0.709575" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.049343 0.0163064 0.001" pos="-0.457645 -0.675937 0.667793" quat="0.0878032 0.280682 -0.140539 -0.945387" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0808983 0.0284834 0.001" pos="-0.458584 -0.701789 0.708067" quat="0.0291093 -0.238886 -0.11086 0.964259" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.043149 0.0150658 0.001" pos="0.338921 -0.814683 0.78434" quat="0.736028 0.131995 0.144038 -0.648146" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0744427 0.0322858 0.001" pos="0.324928 -0.650348 0.931607" quat="0.740846 -0.0270323 -0.372534 0.558243" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0403479 0.0175857 0.001" pos="0.304627 -0.726188 0.782826" quat="0.934701 0.255636 0.152031 -0.194605" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0762513 0.0245452 0.001" pos="-0.43961 -0.698706 0.655357" quat="0.0792049 0.184194 -0.175135 -0.963912" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0779963 0.0244831 0.001" pos="0.232522 -0.808589 0.732608" quat="0.546529 0.336801 -0.203933 -0.739109" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0663098 0.0238298 0.001" pos="-0.323435 -0.681283 0.775342" quat="0.887401 0.0508351 -0.45454 0.0576901" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0784636 0.0349509 0.001" pos="-0.399923 -0.747433 0.684663" quat="0.52622 -0.243921 0.208686 -0.787429" material="leaf"/>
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
    <body name="avocado" pos="0.0356774 -0.389757 0.525171" quat="0.997009 0.0013279 0.0772798 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189107 0.0189107 0.0275122" pos="0 0 -0.00529285" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149923 0.0149923 0.0258446" pos="0 0 0.00696046" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0308051 -0.00122548 0.00174327 0.0538847" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00122548 0.00174327 0.0538847 -0.00490194 0.00697308 0.0769643" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00490194 0.00697308 0.0769643 -0.0110294 0.0156894 0.100044" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0310228 -0.0533549 0.493751" xyaxes="-0.999904 -0.0138352 0 -0.0012865 0.0929791 0.995667" fovy="69.4"/>
  </worldbody>
</mujoco>
