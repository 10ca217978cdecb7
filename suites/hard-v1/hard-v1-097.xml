<mujoco model="hard-v1-097">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.349444" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.349444 0.0981798 -0.521923 0.639535" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0981798 -0.521923 0.639535 0.10898 -0.466905 0.819528" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.10898 -0.466905 0.819528 0.171733 -0.420298 0.93963" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.10898 -0.466905 0.819528 0.0791662 -0.408438 0.919637" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0981798 -0.521923 0.639535 0.136747 -0.568399 0.847631" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.136747 -0.568399 0.847631 0.231946 -0.5484 0.965613" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.136747 -0.568399 0.847631 0.164071 -0.516567 0.964528" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.136747 -0.568399 0.847631 0.229221 -0.549392 0.986771" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0981798 -0.521923 0.639535 0.173953 -0.408453 0.833874" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.173953 -0.408453 0.833874 0.175185 -0.377045 0.889788" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.173953 -0.408453 0.833874 0.167477 -0.369231 0.881308" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.349444 0.0758852 -0.396106 0.620734" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0758852 -0.396106 0.620734 0.0610377 -0.284202 0.713544" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0758852 -0.396106 0.620734 0.103038 -0.281244 0.682225" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.0758852 -0.396106 0.620734 0.0546996 -0.286184 0.723429" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.349444 -0.0868994 -0.487223 0.514403" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0868994 -0.487223 0.514403 -0.138525 -0.397438 0.614084" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.138525 -0.397438 0.614084 -0.187635 -0.318172 0.63491" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.138525 -0.397438 0.614084 -0.166255 -0.36956 0.700546" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0868994 -0.487223 0.514403 -0.200857 -0.438601 0.556619" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.200857 -0.438601 0.556619 -0.256639 -0.397545 0.620265" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.200857 -0.438601 0.556619 -0.287531 -0.395752 0.536288" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.200857 -0.438601 0.556619 -0.282383 -0.42609 0.564415" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.349444 -0.0574598 -0.618034 0.551431" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0574598 -0.618034 0.551431 -0.0999438 -0.704433 0.664941" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0999438 -0.704433 0.664941 -0.14267 -0.709623 0.768424" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0999438 -0.704433 0.664941 -0.162609 -0.741869 0.720475" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0999438 -0.704433 0.664941 -0.171336 -0.754271 0.706645" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0574598 -0.618034 0.551431 -0.0953524 -0.703957 0.673563" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.0953524 -0.703957 0.673563 -0.0809066 -0.744985 0.773958" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.0953524 -0.703957 0.673563 -0.150582 -0.727648 0.762965" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0953524 -0.703957 0.673563 -0.106705 -0.719012 0.786078" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.349444 0.0574262 -0.639231 0.61798" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.0574262 -0.639231 0.61798 0.0228189 -0.656495 0.805252" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="0.0228189 -0.656495 0.805252 -0.0218902 -0.62485 0.927155" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.0228189 -0.656495 0.805252 0.0454192 -0.638783 0.926269" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.0228189 -0.656495 0.805252 0.0621957 -0.670597 0.934079" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0574262 -0.639231 0.61798 0.181257 -0.679499 0.790094" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.181257 -0.679499 0.790094 0.278834 -0.626733 0.914754" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.181257 -0.679499 0.790094 0.230539 -0.740598 0.911218" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.181257 -0.679499 0.790094 0.293917 -0.648566 0.872397" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0574262 -0.639231 0.61798 0.200035 -0.710235 0.751763" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.200035 -0.710235 0.751763 0.235342 -0.738253 0.899955" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.200035 -0.710235 0.751763 0.321603 -0.770933 0.795423" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.003" fromto="0.100502 -0.510096 0.678227 -0.0468951 -0.397773 0.652739" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.103576 0.0392632 0.001" pos="0.0361884 -0.526721 0.898783" quat="0.701664 -0.0139446 -0.0888786 0.706805" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.122091 0.05 0.001" pos="-0.0537466 -0.381595 0.905095" quat="0.105937 -0.0387594 0.0580014 0.991923" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.118381 0.0493297 0.001" pos="0.375955 -0.753005 0.884755" quat="0.687264 -0.578966 0.241267 -0.36641" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.102727 0.0461903 0.001" pos="-0.309771 -0.374379 0.470095" quat="0.239161 -0.488076 -0.0677604 0.836655" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0570443 0.0215743 0.001" pos="-0.20942 -0.692495 0.738141" quat="0.370174 0.120342 -0.0897021 0.916756" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.106041 0.0357833 0.001" pos="-0.237112 -0.66851 0.674204" quat="0.239157 -0.0357004 0.160674 0.956929" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.106441 0.0358879 0.001" pos="0.0173974 -0.778613 0.94818" quat="0.579224 -0.0645608 -0.147362 -0.799134" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.124079 0.0495207 0.001" pos="0.19188 -0.394322 0.9138" quat="0.785663 -0.0358318 0.1032 0.608934" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0452311 0.015 0.001" pos="0.27501 -0.783461 0.89671" quat="0.903698 0.112365 -0.0214931 -0.412603" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0640059 0.0200425 0.001" pos="0.0471375 -0.309834 0.798432" quat="0.672134 0.0194605 -0.712057 -0.202069" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0866414 0.0285157 0.001" pos="-0.0442655 -0.831787 0.743105" quat="0.829699 0.0406182 0.0737878 -0.551819" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0826307 0.0253517 0.001" pos="-0.0288488 -0.679016 0.822444" quat="0.834908 0.266432 -0.165129 0.45241" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0517049 0.0209889 0.001" pos="0.0355598 -0.424342 0.846313" quat="0.117053 -0.133797 -0.394935 0.901345" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0455995 0.0175227 0.001" pos="0.251095 -0.629316 0.799624" quat="0.906063 0.158308 0.284956 0.269794" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124629 0.05 0.001" pos="-0.150116 -0.67709 0.927353" quat="0.186094 0.018078 -0.183634 -0.96505" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.122586 0.0388199 0.001" pos="-0.11098 -0.855788 0.800362" quat="0.695643 -0.02334 -0.0505866 -0.716224" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0445948 0.01661 0.001" pos="0.0168328 -0.648463 0.963565" quat="0.283248 0.224148 -0.303421 0.881739" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106333 0.0426192 0.001" pos="0.309138 -0.640317 0.985762" quat="0.911913 0.00284824 -0.000451651 -0.410372" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.108799 0.0392575 0.001" pos="-0.172723 -0.619354 0.810178" quat="0.602477 -0.142393 -0.527431 0.581861" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.103297 0.0411343 0.001" pos="0.138223 -0.707107 0.93299" quat="0.927987 0.207477 -0.158982 -0.265553" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.112576 0.0435348 0.001" pos="-0.0251367 -0.201762 0.670755" quat="0.378649 -0.20911 0.048002 0.90033" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0991356 0.0309519 0.001" pos="0.37814 -0.722894 0.85218" quat="0.795303 -0.486265 0.263271 -0.248451" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0552612 0.0191169 0.001" pos="0.297603 -0.694463 0.797328" quat="0.915985 -0.149269 -0.265916 0.260726" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118099 0.047506 0.001" pos="0.28273 -0.461889 0.904014" quat="0.912528 -0.00537432 0.121191 0.390611" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0920439 0.0352584 0.001" pos="0.0225866 -0.585547 0.983999" quat="0.276028 0.492647 0.398669 0.722614" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.102212 0.0320341 0.001" pos="0.0358011 -0.50469 0.953003" quat="0.429473 -0.282701 -0.174643 -0.839722" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0787988 0.0276107 0.001" pos="0.167582 -0.698657 0.951324" quat="0.241302 0.283852 -0.0444004 0.926947" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119713 0.05 0.001" pos="-0.300338 -0.266745 0.499674" quat="0.60082 -0.302456 -0.139622 0.726665" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0864003 0.0275522 0.001" pos="0.0970716 -0.583164 0.854021" quat="0.764276 0.481836 0.151527 0.400942" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0598054 0.0263464 0.001" pos="0.0166718 -0.572049 0.927203" quat="0.566821 0.0522201 -0.0883828 0.81742" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0860561 0.0371533 0.001" pos="-0.154097 -0.613797 0.79841" quat="0.584444 0.319199 0.145739 0.73164" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.113757 0.0416732 0.001" pos="0.173221 -0.291879 0.930425" quat="0.673469 -0.228506 -0.177707 0.680179" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0464313 0.0198198 0.001" pos="0.214695 -0.351334 0.845829" quat="0.907243 -0.0694994 0.0456335 0.412309" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.091823 0.0394838 0.001" pos="0.119025 -0.24544 0.588371" quat="0.764015 0.179662 0.528891 0.32292" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.113505 0.0491012 0.001" pos="-0.0530551 -0.349226 0.713568" quat="0.00312327 -0.186959 0.0252349 -0.982038" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.124894 0.0389546 0.001" pos="0.271709 -0.630725 0.97508" quat="0.805138 0.173125 -0.271225 0.498214" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0414984 0.015 0.001" pos="0.129824 -0.247096 0.646051" quat="0.722294 -0.46404 0.123463 0.497709" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0414481 0.0151393 0.001" pos="0.222929 -0.68878 0.892158" quat="0.503582 -0.473291 -0.134562 -0.710137" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0785047 0.0282927 0.001" pos="0.211541 -0.625252 1.03217" quat="0.532203 -0.397385 0.00114404 -0.747559" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0916815 0.0347266 0.001" pos="-0.22994 -0.693441 0.759803" quat="0.262307 0.315366 0.0193168 0.911793" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.110434 0.0375948 0.001" pos="-0.173257 -0.824304 0.791638" quat="0.480444 -0.0504501 0.0181387 -0.875385" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0815688 0.0266078 0.001" pos="-0.12536 -0.786561 0.794552" quat="0.820385 0.00166075 -0.489532 -0.295506" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0893909 0.033832 0.001" pos="0.300775 -0.535117 0.877872" quat="0.793395 0.134527 0.245865 0.540349" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0597029 0.0196388 0.001" pos="0.0274431 -0.572772 0.929658" quat="0.84443 0.257618 -0.0410324 0.467854" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0689891 0.0275409 0.001" pos="-0.150458 -0.788234 0.782778" quat="0.299557 -0.0430823 -0.17128 -0.937589" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.124598 0.0395969 0.001" pos="0.137976 -0.836559 0.902913" quat="0.424092 -0.189009 0.183273 -0.866506" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0431761 0.0170147 0.001" pos="0.0797511 -0.292403 0.768014" quat="0.799789 0.145505 -0.582108 0.0177729" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123167 0.0373183 0.001" pos="0.363189 -0.544456 0.81364" quat="0.865504 0.0398417 0.265149 0.423098" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0740233 0.0235658 0.001" pos="0.0128678 -0.232598 0.670928" quat="0.471753 -0.173127 0.186519 0.844208" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0404483 0.015 0.001" pos="-0.230783 -0.385297 0.666671" quat="0.81357 -0.243102 -0.528094 -0.0110516" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0827116 0.0354181 0.001" pos="0.0698269 -0.474135 0.988574" quat="0.507224 -0.432307 -0.121835 -0.735521" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.115703 0.0477167 0.001" pos="-0.296819 -0.36975 0.694532" quat="0.00642228 0.0221079 0.248342 -0.968399" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0560149 0.0238905 0.001" pos="0.257282 -0.532016 0.893368" quat="0.954678 -0.118711 0.187332 0.198503" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.104591 0.0355303 0.001" pos="-0.269156 -0.698227 0.682721" quat="0.225949 -0.00865185 0.304105 0.925415" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0884454 0.0346378 0.001" pos="-0.258859 -0.296163 0.599829" quat="0.695678 -0.0728157 0.0675236 0.711456" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.113869 0.0483623 0.001" pos="-0.161849 -0.802313 0.825847" quat="0.563106 -0.468746 -0.322385 -0.59938" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0657748 0.0246161 0.001" pos="-0.0865404 -0.770706 0.772579" quat="0.851246 0.195455 -0.390718 -0.290718" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.101129 0.0410152 0.001" pos="-0.170268 -0.689791 0.80911" quat="0.275776 0.243259 -0.266417 0.890952" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0478232 0.0214587 0.001" pos="-0.170739 -0.698772 0.757355" quat="0.55093 0.192193 -0.44931 0.676505" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0872644 0.0333402 0.001" pos="-0.0902162 -0.389309 0.766014" quat="0.801905 0.478251 -0.347411 0.0867784" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112008 0.0422584 0.001" pos="-0.373116 -0.463738 0.481961" quat="0.229562 0.275511 -0.140681 -0.922824" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0923335 0.0299042 0.001" pos="0.118958 -0.233704 0.593578" quat="0.751495 0.196533 0.544319 0.316775" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.063318 0.0235444 0.001" pos="0.227872 -0.597904 0.959047" quat="0.45412 0.184223 -0.524616 0.696143" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119066 0.0448257 0.001" pos="0.232684 -0.694381 1.00898" quat="0.27206 -0.568139 0.00657887 -0.776632" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0826696 0.0340017 0.001" pos="-0.0955595 -0.68389 0.923209" quat="0.287453 -0.0911602 0.0690218 -0.950945" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.053327 0.0218934 0.001" pos="-0.127999 -0.745278 0.770506" quat="0.795289 0.0353374 -0.597761 -0.0945976" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0483553 0.015 0.001" pos="-0.205571 -0.325877 0.681166" quat="0.396729 -0.113225 -0.0276396 0.910506" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0852064 0.0382453 0.001" pos="-0.0997782 -0.777337 0.774001" quat="0.821616 0.00306103 -0.475562 -0.31429" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.107795 0.0340854 0.001" pos="0.132382 -0.470908 1.00439" quat="0.78787 -0.281574 -0.362212 -0.410829" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0675085 0.0289213 0.001" pos="-0.0716499 -0.650192 0.807259" quat="0.683614 0.48697 0.0798467 0.537733" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.090597 0.033936 0.001" pos="0.300245 -0.597361 0.929965" quat="0.946684 0.215758 0.0622673 -0.231001" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0676049 0.0211624 0.001" pos="0.167935 -0.490318 0.973416" quat="0.722827 -0.135153 -0.342328 -0.584864" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.112525 0.0413337 0.001" pos="-0.256954 -0.304345 0.540489" quat="0.617858 0.00557264 0.29678 0.728108" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0442318 0.0193167 0.001" pos="0.258525 -0.502368 0.944328" quat="0.880702 -0.0492287 0.102755 0.459762" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0765621 0.0311137 0.001" pos="0.141111 -0.428775 0.955139" quat="0.612949 -0.0217837 0.0447206 0.788555" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0419875 0.0157626 0.001" pos="0.197214 -0.710107 0.93954" quat="0.385753 0.347393 -0.327422 0.789498" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0595806 0.0205939 0.001" pos="-0.179633 -0.440617 0.704943" quat="0.58447 -0.0194174 -0.391362 -0.710531" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.10425 0.0429257 0.001" pos="0.298909 -0.641969 0.89249" quat="0.74449 0.501414 0.108962 0.427136" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0454045 0.0201301 0.001" pos="0.196766 -0.697473 0.914474" quat="0.367163 0.287082 -0.054577 0.883061" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0926889 0.0320759 0.001" pos="0.0833514 -0.207891 0.661539" quat="0.742133 -0.263624 0.0870865 0.610046" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0509039 0.0212769 0.001" pos="-0.192251 -0.309854 0.690406" quat="0.542308 0.093142 0.277137 0.787668" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124209 0.0406783 0.001" pos="0.0972302 -0.723655 0.896115" quat="0.0445209 0.25429 -0.156407 0.953358" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0997048 0.0320489 0.001" pos="0.196062 -0.549298 0.849548" quat="0.645927 -0.0119733 -0.124099 0.753149" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0412352 0.0164384 0.001" pos="0.193537 -0.773913 0.887044" quat="0.433842 -0.03223 -0.261116 -0.861719" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0494282 0.0187378 0.001" pos="0.0696915 -0.581727 0.916902" quat="0.818389 0.187582 0.102602 0.533409" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.10396 0.0355686 0.001" pos="0.163383 -0.224286 0.722864" quat="0.951627 -0.156766 -0.0825191 0.251039" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0956783 0.0426136 0.001" pos="-0.241321 -0.443608 0.734185" quat="0.401044 -0.00687711 -0.364526 -0.840379" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0656771 0.0232745 0.001" pos="0.0791934 -0.7112 0.875027" quat="0.868044 -0.199205 -0.0476981 -0.452263" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.106226 0.0448416 0.001" pos="0.316598 -0.84349 0.882719" quat="0.694094 -0.222038 -0.358939 -0.583176" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.056683 0.0235712 0.001" pos="-0.153199 -0.257819 0.651908" quat="0.823434 -0.247187 -0.273933 0.431064" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0879601 0.0358362 0.001" pos="-0.175262 -0.699333 0.81338" quat="0.420173 0.511865 -0.191161 0.724504" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0552069 0.0171507 0.001" pos="-0.30117 -0.384086 0.571468" quat="0.105266 -0.29306 -0.209882 0.926814" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.071946 0.0226639 0.001" pos="-0.328579 -0.452457 0.542853" quat="0.222848 0.0456859 -0.14352 -0.963148" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.122795 0.0371219 0.001" pos="-0.178282 -0.834375 0.785785" quat="0.450165 -0.18422 0.262198 -0.833467" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0418356 0.0186818 0.001" pos="-0.158936 -0.778356 0.678647" quat="0.562499 -0.182776 0.556307 -0.583704" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.117824 0.0377405 0.001" pos="-0.137953 -0.467044 0.786208" quat="0.765918 -0.141102 -0.32183 -0.53841" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.108521 0.0386558 0.001" pos="-0.140356 -0.248853 0.704614" quat="0.747229 0.215604 0.153829 0.609509" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0761367 0.0276191 0.001" pos="0.0269607 -0.55493 0.87649" quat="0.696289 0.393157 0.212653 0.561594" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.104017 0.0368298 0.001" pos="-0.050267 -0.284619 0.733175" quat="0.0963193 0.119715 -0.233545 0.960129" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.093197 0.0340659 0.001" pos="0.164701 -0.313499 0.932673" quat="0.670612 -0.158747 -0.141462 0.710681" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.045297 0.0203072 0.001" pos="-0.16485 -0.733501 0.792775" quat="0.0628476 -0.117845 0.598107 -0.790209" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.11637 0.0479306 0.001" pos="0.324356 -0.499026 0.893721" quat="0.915641 0.273295 0.25822 0.142243" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.096362 0.0376602 0.001" pos="0.279504 -0.583375 0.774385" quat="0.859692 -0.0998178 0.191519 0.46291" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0658284 0.027157 0.001" pos="-0.138742 -0.293936 0.708119" quat="0.812255 0.102169 0.0145373 0.574102" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0941451 0.028516 0.001" pos="-0.119618 -0.608193 0.740535" quat="0.63312 0.0260263 -0.256079 0.730004" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0455872 0.0198399 0.001" pos="0.175917 -0.363522 0.924442" quat="0.73041 -0.1776 -0.0678723 0.656012" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0646907 0.0274855 0.001" pos="0.130379 -0.450665 0.94308" quat="0.544072 -0.139055 -0.169939 0.809796" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0477334 0.0150915 0.001" pos="0.256497 -0.490999 0.959456" quat="0.826418 0.112738 0.132436 0.535522" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.118413 0.0492601 0.001" pos="-0.232782 -0.752433 0.78386" quat="0.120377 -0.0819477 0.209945 -0.966808" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0772983 0.0274929 0.001" pos="0.196422 -0.492872 0.991034" quat="0.746125 -0.277561 -0.155658 -0.584832" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0987112 0.0333089 0.001" pos="-0.318474 -0.475914 0.668832" quat="0.33875 -0.305267 0.0987192 -0.884486" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.043765 0.0178796 0.001" pos="0.0039742 -0.270712 0.704904" quat="0.200252 -0.116375 -0.13041 0.964028" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0649621 0.0274685 0.001" pos="0.0545709 -0.336688 0.89432" quat="0.517997 -0.279079 -0.124795 0.798887" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0506673 0.0166122 0.001" pos="0.269228 -0.501892 0.96888" quat="0.891627 -0.169408 0.0411862 0.417858" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.123703 0.0471363 0.001" pos="-0.0213268 -0.311682 0.818373" quat="-0.0430873 -0.446042 0.26598 -0.85349" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0574901 0.0210516 0.001" pos="0.200795 -0.578133 1.02009" quat="0.22324 -0.524461 0.0255405 -0.82125" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0946604 0.039454 0.001" pos="0.104825 -0.270195 0.570779" quat="0.75075 -0.124786 0.374479 0.529687" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.12065 0.0466524 0.001" pos="0.269422 -0.851421 0.829987" quat="0.7882 0.252789 -0.162161 -0.537161" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0661092 0.0242711 0.001" pos="0.0539623 -0.357741 0.745233" quat="0.586312 -0.259209 -0.613926 -0.460591" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0512155 0.0207528 0.001" pos="-0.336702 -0.369232 0.571831" quat="0.120284 0.337982 0.27505 0.891991" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0982484 0.029962 0.001" pos="-0.342534 -0.38745 0.553736" quat="-0.0568813 -0.246402 -0.536455 0.80515" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0628397 0.0253282 0.001" pos="0.0836166 -0.284916 0.74952" quat="0.197045 0.599393 -0.129527 0.764934" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.123914 0.04484 0.001" pos="-0.206383 -0.497272 0.709004" quat="0.45952 -0.288057 0.0428958 -0.839061" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0588935 0.0201513 0.001" pos="-0.172454 -0.824416 0.683434" quat="0.635136 0.298393 -0.0850289 -0.707343" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0553063 0.0233774 0.001" pos="-0.199524 -0.771152 0.648609" quat="0.344386 0.291795 0.335351 -0.826918" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0491524 0.017076 0.001" pos="0.177213 -0.368648 0.904265" quat="0.727322 0.325682 0.354851 0.488891" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0443253 0.0169106 0.001" pos="-0.169843 -0.676987 0.787088" quat="0.500176 0.295799 0.0728734 0.810566" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0554911 0.0185518 0.001" pos="-0.0493394 -0.570071 0.896126" quat="0.425247 0.263595 0.569364 0.652309" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.12399 0.0426379 0.001" pos="-0.00416939 -0.784081 0.973968" quat="0.347292 -0.384096 0.373308 -0.76974" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0610755 0.0217216 0.001" pos="0.0798595 -0.221697 0.691871" quat="0.801364 0.152242 0.346788 0.463009" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0855863 0.0288843 0.001" pos="0.0197778 -0.757956 0.934334" quat="0.574705 -0.0361016 -0.193922 -0.794233" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.103725 0.0379898 0.001" pos="0.147591 -0.350342 0.746677" quat="0.895502 0.155936 -0.408655 0.0822254" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0893463 0.0272492 0.001" pos="-0.285956 -0.33295 0.6315" quat="0.0249366 0.00602656 -0.0657565 -0.997506" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.122397 0.05 0.001" pos="0.134491 -0.781313 0.912615" quat="0.821733 0.331324 -0.166706 -0.432653" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0949526 0.0286952 0.001" pos="-0.155385 -0.837364 0.76836" quat="0.657804 -0.2132 0.188701 -0.697303" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0580144 0.025186 0.001" pos="0.0966267 -0.53675 0.973156" quat="0.0769675 -0.291599 -0.119242 -0.945953" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0948055 0.030713 0.001" pos="0.0210523 -0.301008 0.579423" quat="0.482122 -0.165002 0.227386 0.829836" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0453177 0.0188164 0.001" pos="-0.298607 -0.415778 0.584513" quat="0.045553 0.162925 -0.0955448 -0.980944" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0907235 0.0314394 0.001" pos="0.244016 -0.36321 0.893462" quat="0.662769 -0.658267 -0.0997211 0.34275" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0582783 0.0218308 0.001" pos="-0.137323 -0.781084 0.767959" quat="0.50711 -0.133264 0.148214 -0.838518" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.10136 0.0400372 0.001" pos="-0.251823 -0.669519 0.739078" quat="0.338207 0.047584 -0.104951 0.93399" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0425856 0.0181438 0.001" pos="-0.190013 -0.737442 0.75554" quat="0.250915 0.0703865 -0.0278101 -0.965046" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0507845 0.0170845 0.001" pos="0.22468 -0.33914 0.886515" quat="0.852604 -0.453024 -0.172516 0.195126" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0768836 0.0255795 0.001" pos="0.286684 -0.732282 0.809115" quat="0.844868 -0.376394 0.207961 -0.318241" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.109365 0.0374137 0.001" pos="-0.0439051 -0.319641 0.741928" quat="0.124427 0.207966 -0.486053 0.839655" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0605761 0.0184542 0.001" pos="-0.209813 -0.732645 0.748098" quat="0.160826 0.06732 0.0418868 -0.983793" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0977399 0.032277 0.001" pos="-0.150591 -0.690303 0.843702" quat="0.229822 0.371659 0.0997393 0.893926" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0497347 0.0198912 0.001" pos="0.285805 -0.549207 0.932908" quat="0.971535 -0.1189 0.203037 0.027522" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0611163 0.0229517 0.001" pos="0.0637571 -0.465389 0.961352" quat="0.534119 -0.297178 -0.25434 -0.749475" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.073581 0.0317356 0.001" pos="0.110616 -0.360864 0.931204" quat="0.454639 0.224466 0.0977633 0.856365" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.106148 0.0429788 0.001" pos="-0.20747 -0.29388 0.65377" quat="0.830955 -0.0288319 -0.200336 0.518217" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0845611 0.0377887 0.001" pos="-0.0894036 -0.694351 0.950047" quat="0.400875 0.0156188 -0.320219 -0.858205" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0848392 0.0258291 0.001" pos="0.146951 -0.336168 0.931892" quat="0.912375 0.0839244 -0.0305219 0.399496" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.0624652 0.0261103 0.001" pos="-0.133343 -0.756463 0.785968" quat="0.80093 -0.0384643 -0.570005 -0.179236" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0734372 0.0225322 0.001" pos="0.0330228 -0.228093 0.691915" quat="0.322717 0.00201576 -0.163939 0.932188" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0402862 0.015 0.001" pos="0.308011 -0.794635 0.833142" quat="0.517082 -0.523928 -0.0951821 -0.670124" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0991681 0.0422586 0.001" pos="0.0988503 -0.268589 0.566316" quat="0.497815 -0.552335 -0.04459 0.667172" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.0585056 0.0250967 0.001" pos="-0.172 -0.306556 0.665766" quat="0.60217 -0.199522 -0.160607 0.756167" material="leaf"/>
    <geom name="leaf_158" type="ellipsoid" size="0.0440218 0.0196922 0.001" pos="0.301366 -0.662311 0.860994" quat="0.951879 0.239557 0.0676102 -0.178793" material="leaf"/>
    <geom name="leaf_159" type="ellipsoid" size="0.0666371 0.023959 0.001" pos="0.0949635 -0.295962 0.79377" quat="0.835449 -0.220518 -0.464392 -0.194261" material="leaf"/>
    <geom name="leaf_160" type="ellipsoid" size="0.0425597 0.015 0.001" pos="-0.158177 -0.678627 0.790288" quat="0.546501 0.348958 0.0114754 0.761205" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.132814 -0.338875 0.3" quat="0.951755 0 0 -0.306859" material="board"/>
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
    <body name="avocado" pos="-0.0228144 -0.378875 0.563686" quat="0.998121 0.00689694 -0.0608783 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0202411 0.0202411 0.0287379" pos="0 0 -0.00289095" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0178651 0.0178651 0.027827" pos="0 0 0.0038018" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0296288 -0.00145155 -0.00196114 0.0502762" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00145155 -0.00196114 0.0502762 -0.0058062 -0.00784457 0.0709235" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0058062 -0.00784457 0.0709235 -0.013064 -0.0176503 0.0915708" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0185133 0.00970434 0.518993" xyaxes="-0.999939 0.0110682 0 0.0012646 0.114248 0.993451" fovy="69.4"/>
  </worldbody>
</mujoco>
