<mujoco model="hard-v2-170">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.281893" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.281893 -0.0569568 -0.491682 0.430253" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0569568 -0.491682 0.430253 -0.134395 -0.502667 0.526025" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.134395 -0.502667 0.526025 -0.170135 -0.533383 0.585845" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.134395 -0.502667 0.526025 -0.20191 -0.518663 0.577751" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.134395 -0.502667 0.526025 -0.204086 -0.477019 0.564408" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.0569568 -0.491682 0.430253 -0.173287 -0.48141 0.483446" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.173287 -0.48141 0.483446 -0.248018 -0.442534 0.488451" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.173287 -0.48141 0.483446 -0.239488 -0.426505 0.492369" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.281893 -0.0729758 -0.638748 0.495673" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0729758 -0.638748 0.495673 -0.206029 -0.624559 0.652658" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.206029 -0.624559 0.652658 -0.339745 -0.600796 0.722768" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.206029 -0.624559 0.652658 -0.24707 -0.589579 0.776651" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.206029 -0.624559 0.652658 -0.301454 -0.569797 0.733174" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0729758 -0.638748 0.495673 -0.25791 -0.695699 0.585752" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.25791 -0.695699 0.585752 -0.381628 -0.684663 0.617023" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.25791 -0.695699 0.585752 -0.377819 -0.672013 0.652108" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.281893 0.0480833 -0.587334 0.457672" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.0480833 -0.587334 0.457672 0.104929 -0.66437 0.536755" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.104929 -0.66437 0.536755 0.170101 -0.672004 0.601042" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.104929 -0.66437 0.536755 0.178142 -0.695411 0.564964" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.104929 -0.66437 0.536755 0.166196 -0.67324 0.5884" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0480833 -0.587334 0.457672 0.104244 -0.675733 0.553425" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.104244 -0.675733 0.553425 0.123129 -0.698081 0.63584" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.104244 -0.675733 0.553425 0.176292 -0.705871 0.615485" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.104244 -0.675733 0.553425 0.106158 -0.707089 0.634181" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.281893 0.0740037 -0.429173 0.521715" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0740037 -0.429173 0.521715 0.08543 -0.330644 0.613232" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0740037 -0.429173 0.521715 0.152745 -0.33855 0.614621" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="-0.206029 -0.624559 0.652658 0.0422832 -0.403194 0.614991" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0663003 0.0271474 0.001" pos="-0.207339 -0.363273 0.497736" quat="0.748842 0.11181 0.030948 0.652515" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.119912 0.0433577 0.001" pos="0.0804397 -0.232979 0.657376" quat="0.461196 0.139018 -0.0805391 0.872631" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0420761 0.0153348 0.001" pos="-0.396405 -0.647156 0.607846" quat="0.359639 -0.250806 0.253876 0.86215" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0895207 0.0362214 0.001" pos="-0.228787 -0.333667 0.445675" quat="0.733351 -0.113822 0.205491 0.637977" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0995339 0.0349195 0.001" pos="0.0246035 -0.245179 0.570815" quat="0.337689 -0.349717 -0.332889 0.807991" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.122216 0.04264 0.001" pos="0.2193 -0.608905 0.700815" quat="0.759101 0.295624 -0.206363 0.54202" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.065694 0.0283109 0.001" pos="0.146841 -0.773198 0.630188" quat="0.604043 -0.233946 -0.00132596 -0.761839" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0686306 0.0283077 0.001" pos="-0.325432 -0.562767 0.765048" quat="0.171872 -0.044269 0.153214 0.972124" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0417912 0.0150092 0.001" pos="-0.286161 -0.696067 0.65518" quat="0.0901494 -0.671425 -0.0327431 -0.73484" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0944599 0.040855 0.001" pos="-0.317859 -0.679523 0.724882" quat="0.208592 0.655725 -0.185012 0.70163" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.107572 0.0371814 0.001" pos="-0.41621 -0.59947 0.631694" quat="0.160957 -0.336634 0.365809 0.852616" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0592079 0.0249593 0.001" pos="0.146989 -0.336491 0.654258" quat="0.862059 -0.414282 -0.242654 -0.162307" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0930282 0.0329548 0.001" pos="0.162288 -0.315188 0.538674" quat="0.926815 -0.149052 0.0991398 0.330104" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0518911 0.0174744 0.001" pos="0.191334 -0.729547 0.582568" quat="0.854693 0.00811184 0.0737674 -0.513802" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0474102 0.0192525 0.001" pos="0.214005 -0.650408 0.572016" quat="0.929494 0.0693674 -0.0679921 0.355817" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0957175 0.0365851 0.001" pos="-0.302462 -0.53571 0.782797" quat="0.428511 0.535077 0.0327592 0.727322" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0466 0.0207836 0.001" pos="0.205005 -0.32344 0.585722" quat="0.837414 -0.472152 0.149886 0.230964" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0715007 0.0244924 0.001" pos="0.157567 -0.378819 0.60638" quat="0.974232 0.0135013 -0.225118 0.00347954" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.070012 0.0284214 0.001" pos="-0.34527 -0.535205 0.677924" quat="0.506577 -0.16374 0.0571382 0.844573" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0571642 0.0198216 0.001" pos="-0.295396 -0.47615 0.451081" quat="0.261301 0.236333 0.142037 -0.925037" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0756332 0.0232141 0.001" pos="-0.385964 -0.682912 0.741714" quat="0.532803 -0.413745 -0.524115 -0.519846" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0981584 0.0313705 0.001" pos="-0.244671 -0.347329 0.41169" quat="0.587143 -0.363811 0.171938 0.702383" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.114411 0.039795 0.001" pos="0.231298 -0.599683 0.638472" quat="0.886892 0.0371607 -0.15524 0.433524" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0995687 0.0343931 0.001" pos="-0.3699 -0.653677 0.509746" quat="0.145336 -0.455636 -0.0809856 0.87448" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.049916 0.0178139 0.001" pos="-0.326432 -0.542953 0.683113" quat="0.267385 -0.3551 -0.0888968 0.891351" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.067042 0.0285509 0.001" pos="0.218423 -0.64084 0.598203" quat="0.887681 0.195376 -0.180487 0.375867" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118294 0.04312 0.001" pos="-0.322296 -0.458192 0.672527" quat="0.604082 0.0940104 0.414376 0.674196" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0699131 0.0255536 0.001" pos="-0.188434 -0.657324 0.772701" quat="0.710313 -0.473694 -0.125069 -0.505398" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0690915 0.02136 0.001" pos="-0.333798 -0.61592 0.586594" quat="0.530622 0.115596 0.280254 0.79154" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0674528 0.0280786 0.001" pos="-0.272925 -0.66135 0.726485" quat="0.468712 -0.214853 -0.274308 -0.811728" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.117119 0.0359575 0.001" pos="0.0764996 -0.254378 0.679572" quat="0.398992 0.242158 -0.101737 0.87853" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119983 0.0488264 0.001" pos="0.172248 -0.364919 0.705086" quat="0.866224 0.273142 -0.417973 0.0186877" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0931404 0.034551 0.001" pos="0.0595526 -0.289373 0.513274" quat="0.569001 -0.289903 0.0341182 0.768785" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.112817 0.0401114 0.001" pos="0.196739 -0.767056 0.516102" quat="0.862596 0.173308 0.0827268 -0.468026" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0866281 0.0310144 0.001" pos="-0.355648 -0.66896 0.738345" quat="0.35935 0.589245 -0.324472 0.64682" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0550233 0.0199531 0.001" pos="-0.242337 -0.404244 0.431076" quat="0.577544 -0.227485 0.496909 0.606445" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.114717 0.0470655 0.001" pos="0.124862 -0.221721 0.574372" quat="0.61953 -0.174172 -0.00595277 0.765383" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0451191 0.015 0.001" pos="0.203612 -0.626513 0.582831" quat="0.814687 0.384008 0.230486 0.368374" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0818362 0.0361664 0.001" pos="0.161941 -0.602133 0.646045" quat="0.71847 0.14025 -0.370535 0.571694" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0494626 0.0158186 0.001" pos="-0.408483 -0.712612 0.569925" quat="0.316791 0.317992 0.209106 -0.868792" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0876441 0.0337084 0.001" pos="-0.437896 -0.655417 0.536311" quat="0.294901 -0.372752 0.278164 0.834694" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0624707 0.0196644 0.001" pos="-0.380358 -0.68587 0.679694" quat="0.0545466 0.543643 -0.0637198 0.835115" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.124737 0.0451602 0.001" pos="-0.196709 -0.347037 0.603947" quat="0.697999 0.111277 -0.112503 0.698397" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.116076 0.0368773 0.001" pos="-0.289087 -0.566325 0.541729" quat="0.0564435 0.207517 -0.358458 -0.908437" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0608894 0.0204855 0.001" pos="-0.401836 -0.733288 0.659889" quat="0.45061 -0.238509 -0.251234 -0.822767" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.119971 0.0369354 0.001" pos="-0.168728 -0.372948 0.618671" quat="0.708687 0.13925 -0.241266 0.648199" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0767142 0.024017 0.001" pos="-0.0934744 -0.532943 0.623589" quat="0.877587 0.210414 -0.430749 0.00465678" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.102632 0.0409457 0.001" pos="0.211031 -0.674047 0.668836" quat="0.953548 -0.193502 -0.21344 0.088019" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0450035 0.0170267 0.001" pos="0.151766 -0.730407 0.660018" quat="0.479916 -0.348816 -0.346175 -0.726754" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0845377 0.0375918 0.001" pos="0.0272811 -0.299473 0.536639" quat="0.482192 0.0480564 0.426949 0.763476" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0402816 0.0181072 0.001" pos="0.149751 -0.741082 0.634582" quat="0.893579 0.309517 -0.110038 -0.305954" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.106303 0.0442596 0.001" pos="-0.382677 -0.568522 0.650221" quat="0.00637206 -0.291756 -0.154835 0.943856" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0826564 0.0354879 0.001" pos="-0.342088 -0.686168 0.68033" quat="0.428156 0.0241476 0.084347 -0.899436" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.111974 0.0482001 0.001" pos="-0.264313 -0.464782 0.794123" quat="0.785089 0.172881 -0.180944 0.566575" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0679662 0.0255117 0.001" pos="-0.295376 -0.439526 0.54294" quat="-0.181471 -0.278915 0.599158 -0.728206" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0427453 0.0177085 0.001" pos="-0.353367 -0.623524 0.64755" quat="0.646801 -0.0115707 -0.203015 0.735051" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.110478 0.0431154 0.001" pos="0.148431 -0.600127 0.699691" quat="0.413449 0.503459 -0.0550162 0.756679" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0502507 0.0197703 0.001" pos="-0.343055 -0.6303 0.674211" quat="0.637597 0.26911 -0.225728 0.685636" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0534699 0.0239734 0.001" pos="-0.272585 -0.467701 0.461106" quat="0.22474 0.119453 0.442795 -0.859742" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0784451 0.024416 0.001" pos="0.178038 -0.733624 0.642575" quat="0.730423 -0.167625 -0.502356 -0.431304" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0840828 0.0367255 0.001" pos="0.216334 -0.720644 0.621448" quat="0.927627 0.349766 -0.0286753 -0.127864" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0532742 0.0196743 0.001" pos="0.145492 -0.340863 0.634056" quat="0.93913 -0.257808 -0.218735 -0.061031" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.100402 0.0343305 0.001" pos="0.264289 -0.366615 0.610748" quat="0.992367 0.024099 0.0115016 -0.120392" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0461063 0.015 0.001" pos="-0.240209 -0.405382 0.520292" quat="0.482947 0.380408 0.0545045 0.786817" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.058981 0.0218846 0.001" pos="-0.235044 -0.386289 0.4542" quat="0.532976 -0.421092 -0.149273 0.718565" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0702685 0.0297161 0.001" pos="-0.431348 -0.632814 0.598547" quat="0.267491 -0.338469 0.0333733 0.90154" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.080401 0.0344723 0.001" pos="-0.34288 -0.541581 0.795894" quat="0.551045 0.4102 -0.183092 0.703252" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.121761 0.0467453 0.001" pos="-0.289397 -0.501209 0.481951" quat="0.0631783 -0.288514 0.063871 0.953251" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.118389 0.043533 0.001" pos="0.177212 -0.722515 0.680413" quat="0.764645 -0.0929291 -0.58344 -0.257448" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0613114 0.0274899 0.001" pos="0.151567 -0.623857 0.597633" quat="0.774271 0.430433 0.0260058 0.463202" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0575523 0.0188314 0.001" pos="-0.246272 -0.373676 0.480291" quat="0.58975 -0.350003 -0.302294 0.662051" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.120976 0.0443327 0.001" pos="-0.378489 -0.62428 0.780465" quat="0.125273 -0.0326496 0.143747 -0.98111" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.114143 0.0407234 0.001" pos="-0.285015 -0.502265 0.641848" quat="0.544451 0.132851 0.372785 0.739564" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0403489 0.0151041 0.001" pos="-0.380211 -0.720795 0.661433" quat="0.449687 -0.268869 0.0693505 -0.84893" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0864425 0.035335 0.001" pos="-0.407777 -0.571196 0.653586" quat="0.126271 -0.385659 -0.0802115 0.910433" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0630887 0.0249786 0.001" pos="-0.365057 -0.669325 0.540144" quat="-0.0977261 -0.463765 -0.445225 0.759701" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0938796 0.0292835 0.001" pos="-0.446367 -0.74822 0.556822" quat="0.358626 0.272201 0.0971777 -0.887609" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.107494 0.0405906 0.001" pos="-0.423597 -0.572191 0.638178" quat="0.122731 -0.377713 -0.0109327 0.917688" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.10243 0.0344351 0.001" pos="0.205689 -0.621834 0.66495" quat="0.9231 -0.0667721 -0.182119 0.332056" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.122585 0.05 0.001" pos="-0.134248 -0.539493 0.830181" quat="0.782501 -0.53315 -0.320312 0.0290199" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0653927 0.0237804 0.001" pos="-0.231674 -0.397924 0.424479" quat="0.397173 -0.51444 0.0370667 0.759099" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0439605 0.0161072 0.001" pos="-0.209833 -0.568567 0.561133" quat="0.369148 0.140991 0.191938 -0.898338" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0701697 0.0284914 0.001" pos="-0.420718 -0.618771 0.57982" quat="0.509446 -0.104801 0.26145 0.813096" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0932474 0.029948 0.001" pos="0.0807656 -0.268181 0.617938" quat="0.495275 0.0505869 -0.134802 0.856722" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0776704 0.0342412 0.001" pos="0.163054 -0.373825 0.695456" quat="0.762218 0.0171548 -0.616345 -0.197098" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.107564 0.0357086 0.001" pos="0.132501 -0.253915 0.536418" quat="0.7047 -0.128146 0.169538 0.67693" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.108106 0.0378448 0.001" pos="-0.239631 -0.41402 0.472936" quat="0.218951 -0.442322 -0.261031 0.829623" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0931113 0.0353956 0.001" pos="-0.141355 -0.600168 0.785133" quat="0.935704 -0.172348 -0.306102 -0.0325036" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0924142 0.0380474 0.001" pos="-0.256351 -0.448872 0.527727" quat="0.312651 -0.147651 -0.00960802 0.938273" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.103272 0.0458738 0.001" pos="-0.292986 -0.632354 0.708107" quat="0.552922 0.433504 -0.280853 0.653814" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0634283 0.0242627 0.001" pos="-0.393413 -0.707735 0.720048" quat="0.394887 -0.493508 -0.147679 -0.760727" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0618472 0.0212472 0.001" pos="-0.353765 -0.639708 0.784792" quat="0.548108 -0.285689 -0.413317 -0.668676" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.113376 0.0420188 0.001" pos="-0.375719 -0.711943 0.740436" quat="0.498663 0.00429822 -0.262042 -0.826227" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11315 0.04637 0.001" pos="0.21152 -0.762511 0.596932" quat="0.952573 -0.0866028 0.0104281 -0.291539" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0410236 0.0152729 0.001" pos="-0.224873 -0.385643 0.464099" quat="0.737145 -0.0329644 0.29951 0.604834" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0401538 0.015 0.001" pos="-0.27824 -0.54659 0.764729" quat="0.455737 0.00754222 0.187428 0.870125" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.121196 0.0422521 0.001" pos="0.0660921 -0.213816 0.545953" quat="0.652326 0.0589764 0.434524 0.618208" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.046697 0.016131 0.001" pos="-0.235637 -0.428602 0.434523" quat="0.340244 -0.5016 0.0706831 0.792234" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0967777 0.0371652 0.001" pos="-0.209023 -0.498062 0.714194" quat="0.71564 -0.241127 -0.237287 0.611074" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0585067 0.0242216 0.001" pos="-0.185193 -0.564904 0.801437" quat="0.931844 0.172356 -0.210641 0.23998" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.112376 0.0339036 0.001" pos="-0.166109 -0.497633 0.755745" quat="0.857507 0.13351 -0.0552326 0.493767" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0812355 0.0284181 0.001" pos="-0.409852 -0.603481 0.656896" quat="0.218378 0.296757 0.520048 -0.770582" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0932296 0.0375471 0.001" pos="0.226666 -0.756181 0.554081" quat="0.882658 0.0166015 0.171399 -0.437334" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0859697 0.0282563 0.001" pos="-0.369471 -0.504359 0.719442" quat="0.593414 0.0255599 0.0623027 0.802075" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0670754 0.0283414 0.001" pos="0.217395 -0.707044 0.497692" quat="0.829394 0.34006 0.35585 -0.264265" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0534908 0.0187821 0.001" pos="-0.387168 -0.587282 0.675234" quat="0.260358 -0.293283 0.399292 0.828713" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0876391 0.0319631 0.001" pos="0.200979 -0.80283 0.592589" quat="0.754257 0.226625 -0.0369418 -0.61512" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0730243 0.0252513 0.001" pos="0.240043 -0.658737 0.542743" quat="0.95553 -0.08018 0.262335 0.108229" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0976945 0.0299861 0.001" pos="-0.380088 -0.603946 0.551806" quat="0.256788 -0.450106 -0.416803 0.74682" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0409801 0.015 0.001" pos="0.206006 -0.673291 0.560851" quat="0.955555 -0.143882 0.256998 0.0128032" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.114093 0.036895 0.001" pos="0.0158382 -0.251772 0.548173" quat="0.488836 0.0373646 0.411997 0.76805" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0840517 0.0258803 0.001" pos="-0.332675 -0.68414 0.749976" quat="0.344071 -0.429636 0.243405 -0.798613" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0765139 0.0299364 0.001" pos="-0.215311 -0.349107 0.464538" quat="0.754704 -0.0371574 0.159286 0.63535" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0993024 0.0391198 0.001" pos="-0.463774 -0.686665 0.578202" quat="0.212325 0.280922 0.408365 -0.842163" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0408466 0.0175042 0.001" pos="-0.339519 -0.595367 0.663872" quat="0.00572102 -0.395232 -0.265727 0.879289" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0848555 0.0327554 0.001" pos="-0.387584 -0.639189 0.558747" quat="0.407915 -0.123993 0.566192 0.705448" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122298 0.0399864 0.001" pos="0.0023918 -0.235405 0.566643" quat="0.377966 -0.240433 -0.173989 0.876961" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0945877 0.0416234 0.001" pos="0.217456 -0.276763 0.551341" quat="0.888877 0.0717203 0.348136 0.289059" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.115612 0.0432578 0.001" pos="0.232122 -0.558208 0.609345" quat="0.850017 -0.145805 -0.128745 0.489527" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.106486 0.0396363 0.001" pos="0.180656 -0.653053 0.724801" quat="0.711696 0.107005 -0.573286 0.39164" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0776378 0.0335673 0.001" pos="-0.294195 -0.643904 0.77149" quat="0.546995 -0.192913 -0.451783 -0.677845" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.112158 0.0467205 0.001" pos="0.261326 -0.384383 0.590287" quat="0.989079 0.0923168 0.0147154 -0.11395" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0973331 0.0416186 0.001" pos="-0.325651 -0.578107 0.634376" quat="0.559054 0.31198 0.230972 0.732652" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0685863 0.0253533 0.001" pos="-0.414782 -0.607934 0.617304" quat="0.542444 -0.0862027 -0.134167 0.824817" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.114018 0.0361901 0.001" pos="0.0391618 -0.814122 0.618548" quat="0.461907 0.166518 -0.237326 -0.838206" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0947361 0.0321898 0.001" pos="0.159748 -0.768574 0.637726" quat="0.69696 -0.0741855 -0.277489 -0.657072" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0604233 -0.341254 0.3" quat="0.968481 0 0 -0.249086" material="board"/>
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
    <body name="avocado" pos="0.0495767 -0.381254 0.509777" quat="0.994446 0.0216764 -0.10299 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0189457 0.0189457 0.0252391" pos="0 0 -0.00206566" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.017105 0.017105 0.0245883" pos="0 0 0.00271649" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0253048 0.00161231 -0.00192785 0.0519775" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00161231 -0.00192785 0.0519775 0.00644925 -0.00771139 0.0786502" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00644925 -0.00771139 0.0786502 0.0145108 -0.0173506 0.105323" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0580442 -0.0737618 0.53049" xyaxes="-0.995605 0.0936525 0 -0.00356554 -0.0379047 0.999275" fovy="69.4"/>
  </worldbody>
</mujoco>
