<mujoco model="hard-v2-088">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.263429" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.263429 -0.125833 -0.584696 0.480448" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.125833 -0.584696 0.480448 -0.215563 -0.573588 0.6487" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.215563 -0.573588 0.6487 -0.318264 -0.558987 0.723416" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.215563 -0.573588 0.6487 -0.304398 -0.547199 0.718858" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.215563 -0.573588 0.6487 -0.31323 -0.526286 0.741642" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="-0.125833 -0.584696 0.480448 -0.189273 -0.548164 0.670589" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.189273 -0.548164 0.670589 -0.282639 -0.491731 0.747792" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.189273 -0.548164 0.670589 -0.2804 -0.520553 0.76512" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="-0.189273 -0.548164 0.670589 -0.271976 -0.56641 0.760263" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.263429 0.0880698 -0.567656 0.527131" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0880698 -0.567656 0.527131 0.208249 -0.635728 0.651362" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="0.208249 -0.635728 0.651362 0.303334 -0.640492 0.734103" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.006" fromto="0.208249 -0.635728 0.651362 0.248073 -0.697248 0.756766" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0880698 -0.567656 0.527131 0.213971 -0.536248 0.686225" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.213971 -0.536248 0.686225 0.29908 -0.568259 0.77216" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.213971 -0.536248 0.686225 0.247869 -0.482525 0.835639" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.263429 -0.0183274 -0.446662 0.516494" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0183274 -0.446662 0.516494 0.062643 -0.35251 0.676016" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.062643 -0.35251 0.676016 0.0848392 -0.324857 0.814381" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.062643 -0.35251 0.676016 0.135662 -0.35328 0.798458" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.062643 -0.35251 0.676016 0.071939 -0.258914 0.763695" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="-0.0183274 -0.446662 0.516494 -0.096218 -0.338127 0.642843" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.096218 -0.338127 0.642843 -0.106551 -0.272402 0.768194" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.096218 -0.338127 0.642843 -0.0868776 -0.245986 0.724311" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="-0.0183274 -0.446662 0.516494 -0.072347 -0.455209 0.699406" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.072347 -0.455209 0.699406 -0.0660872 -0.469415 0.814944" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.072347 -0.455209 0.699406 -0.123587 -0.397101 0.789255" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.003" fromto="0.0659674 -0.319038 0.707372 0.0493163 -0.305789 0.694993" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.089937 0.0362657 0.001" pos="-0.0497917 -0.293047 0.799165" quat="0.824747 0.0831019 -0.55178 -0.0917868" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0686299 0.0297747 0.001" pos="-0.163144 -0.227043 0.740671" quat="0.186471 0.119546 -0.141723 0.964807" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.101508 0.0357287 0.001" pos="-0.170934 -0.260254 0.793725" quat="-0.212527 0.316827 0.51645 0.766637" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.100336 0.0414976 0.001" pos="-0.285567 -0.600045 0.848527" quat="0.672634 0.158635 -0.623702 -0.365232" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0673895 0.0249136 0.001" pos="-0.144929 -0.454429 0.811094" quat="-0.00503778 0.177424 0.410371 0.894478" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0587385 0.0184357 0.001" pos="-0.348704 -0.576841 0.660903" quat="0.0790014 0.301101 -0.0603742 -0.948394" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0608882 0.0264219 0.001" pos="-0.304925 -0.453612 0.690374" quat="0.42207 -0.252347 0.16728 0.854515" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.110143 0.038028 0.001" pos="0.17099 -0.408178 0.850386" quat="0.894511 -0.209905 -0.06965 -0.388508" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0789061 0.0322577 0.001" pos="-0.312807 -0.565602 0.679897" quat="0.165653 0.179893 0.0102753 -0.969583" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.123913 0.0383976 0.001" pos="-0.289767 -0.695727 0.735828" quat="0.587122 0.141029 -0.169102 -0.778976" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0783599 0.0306991 0.001" pos="-0.241453 -0.523722 0.832167" quat="0.670612 0.411016 -0.324778 0.525228" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0884388 0.031379 0.001" pos="-0.216225 -0.536838 0.830877" quat="0.744986 0.327383 -0.455944 0.360461" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0835269 0.0257756 0.001" pos="-0.245425 -0.52196 0.841734" quat="0.676037 -0.400035 -0.617682 -0.037604" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0765869 0.0257555 0.001" pos="0.079969 -0.314235 0.855064" quat="0.139668 0.455161 0.205207 0.855109" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124179 0.05 0.001" pos="-0.279256 -0.537337 0.855059" quat="0.664519 0.383201 -0.530826 0.360272" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124404 0.0384677 0.001" pos="0.190638 -0.18969 0.740195" quat="0.961627 0.0317561 0.0960741 0.255018" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0566922 0.0181558 0.001" pos="-0.0329279 -0.258239 0.76603" quat="0.934945 0.0748678 -0.345741 -0.0271175" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0540361 0.0187178 0.001" pos="-0.291836 -0.465774 0.729656" quat="0.516077 0.147412 0.443247 0.71796" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0649061 0.0255567 0.001" pos="0.310199 -0.434295 0.823894" quat="0.940548 -0.081518 0.0439221 0.326794" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.112677 0.0460646 0.001" pos="-0.289743 -0.670141 0.749167" quat="0.611393 -0.0634022 -0.371042 -0.696064" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.102406 0.0434734 0.001" pos="-0.0285636 -0.318631 0.820053" quat="-0.0217415 0.210812 0.38318 0.899032" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0881289 0.032653 0.001" pos="0.151846 -0.264392 0.688233" quat="0.947153 -0.136982 0.0619728 0.283365" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0504404 0.0195301 0.001" pos="-0.293229 -0.602903 0.753395" quat="0.491532 -0.469318 -0.113581 -0.724732" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.056786 0.0254449 0.001" pos="-0.31623 -0.586405 0.789728" quat="0.676193 -0.238599 -0.518804 -0.465484" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0682351 0.0214229 0.001" pos="0.0958962 -0.400836 0.854002" quat="0.426924 -0.280818 -0.238297 -0.825888" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0946319 0.0416362 0.001" pos="-0.0593247 -0.325151 0.779735" quat="0.672435 -0.444135 -0.389744 -0.44573" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.121557 0.05 0.001" pos="-0.233512 -0.304123 0.770296" quat="-0.00468729 -0.154036 0.31224 -0.93742" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0789307 0.0333432 0.001" pos="-0.311403 -0.412767 0.705837" quat="0.587552 0.0408817 0.427812 0.68563" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.12274 0.05 0.001" pos="-0.190733 -0.427314 0.839564" quat="0.0847064 0.211428 0.305835 0.924439" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.10154 0.0448601 0.001" pos="0.177831 -0.599134 0.799191" quat="0.554346 -0.0437566 -0.54035 -0.631513" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0447219 0.0183346 0.001" pos="-0.120241 -0.264907 0.763276" quat="0.065147 -0.476405 -0.00542365 -0.876792" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.107893 0.0394031 0.001" pos="0.255758 -0.575449 0.885651" quat="-0.20691 -0.5374 0.345268 -0.741066" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0719585 0.0235205 0.001" pos="-0.120754 -0.339147 0.815543" quat="0.64103 0.0230652 -0.573325 -0.509751" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0462786 0.0205847 0.001" pos="0.191434 -0.520142 0.821493" quat="0.0603747 -0.36174 0.284525 -0.885745" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0822238 0.0349402 0.001" pos="0.212634 -0.409406 0.780045" quat="0.910556 -0.262357 0.176801 -0.26608" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0807345 0.0301404 0.001" pos="-0.059878 -0.188714 0.657775" quat="0.765458 -0.255779 0.144943 0.572401" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.10439 0.0467984 0.001" pos="-0.274082 -0.53385 0.817819" quat="0.726087 0.203488 -0.569408 0.32736" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0558919 0.01895 0.001" pos="-0.153372 -0.277205 0.666399" quat="0.336364 -0.0431318 0.0386455 0.93995" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0988586 0.0388653 0.001" pos="0.183558 -0.658523 0.83633" quat="0.36424 0.321759 -0.427828 0.762079" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.108102 0.0418894 0.001" pos="-0.187868 -0.457886 0.768234" quat="-0.0103545 0.154312 0.0965708 0.983237" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0917118 0.0401875 0.001" pos="0.180084 -0.308138 0.768847" quat="0.932278 -0.338481 -0.0620012 0.111553" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0636939 0.0193178 0.001" pos="0.250427 -0.56815 0.71271" quat="0.754249 -0.104398 -0.373049 0.530136" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.102625 0.0335756 0.001" pos="0.00638229 -0.274921 0.860037" quat="0.183163 -0.433339 -0.205684 -0.858116" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0778936 0.0298801 0.001" pos="-0.191083 -0.297556 0.780435" quat="0.0496042 -0.184521 0.181387 -0.964671" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.111985 0.0376439 0.001" pos="0.0324229 -0.396754 0.836502" quat="0.845384 0.419651 0.000317954 0.330483" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.113987 0.0485564 0.001" pos="-0.0215631 -0.352141 0.813911" quat="0.798301 -0.211659 -0.334753 0.453714" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0401959 0.0179586 0.001" pos="-0.072355 -0.417082 0.823404" quat="0.645107 0.181998 -0.0842827 0.737299" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0650625 0.0198125 0.001" pos="-0.301052 -0.541918 0.796125" quat="0.752312 0.050563 -0.628393 0.19129" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.113572 0.0478314 0.001" pos="-0.0267536 -0.233271 0.596546" quat="0.863729 -0.139385 0.183389 0.448232" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0858959 0.0381484 0.001" pos="0.023749 -0.247167 0.834684" quat="0.346286 0.278115 0.366192 0.817705" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.121496 0.05 0.001" pos="0.0636607 -0.506007 0.836335" quat="0.877279 0.453501 -0.132812 -0.0841353" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0542466 0.0217233 0.001" pos="-0.169266 -0.437964 0.821485" quat="0.306665 -0.275917 0.0590054 -0.909035" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.115274 0.05 0.001" pos="0.0324896 -0.392452 0.84921" quat="0.928621 0.128549 -0.106034 0.331503" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.113639 0.0410908 0.001" pos="-0.218917 -0.209928 0.763848" quat="0.237784 0.0819143 0.377972 0.891003" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0829426 0.0361057 0.001" pos="-0.3366 -0.512921 0.717952" quat="0.273982 -0.122272 0.0462607 0.952808" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0767311 0.029404 0.001" pos="0.271507 -0.771867 0.714095" quat="0.747841 0.307028 -0.0217937 -0.588211" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0474417 0.0189648 0.001" pos="0.139896 -0.350046 0.813529" quat="0.954225 -0.214644 -0.0503013 -0.202118" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.113107 0.0462604 0.001" pos="0.171199 -0.474585 0.817495" quat="0.797086 0.0731205 -0.150637 -0.580185" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0911857 0.0307862 0.001" pos="-0.0053745 -0.188648 0.744702" quat="0.358344 -0.0868363 0.0244039 0.929222" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0447359 0.0193443 0.001" pos="0.274463 -0.638964 0.779667" quat="0.216022 0.574677 -0.267275 0.742728" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0686191 0.025275 0.001" pos="0.292371 -0.649511 0.790738" quat="0.538019 -0.412819 0.306167 -0.668115" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0819863 0.0328647 0.001" pos="0.302428 -0.637585 0.810543" quat="0.882661 0.0336597 -0.300373 0.359934" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0651286 0.026832 0.001" pos="0.0983985 -0.400685 0.851228" quat="0.24074 -0.457734 0.209844 -0.829753" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0777512 0.0305656 0.001" pos="0.168358 -0.695802 0.792147" quat="0.0914576 -0.330046 -0.0633063 -0.937389" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0527394 0.0160007 0.001" pos="0.272001 -0.75077 0.726361" quat="0.809034 -0.206632 0.323616 -0.445016" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0967925 0.0325547 0.001" pos="-0.349838 -0.604145 0.813024" quat="0.51562 -0.265341 -0.214764 -0.785879" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0455594 0.0189869 0.001" pos="0.278098 -0.574687 0.828604" quat="-0.184281 -0.541117 0.350703 -0.741782" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0651108 0.0216668 0.001" pos="-0.371989 -0.515737 0.682663" quat="0.231825 -0.333076 -0.187912 0.894431" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.099247 0.0320484 0.001" pos="-0.0189833 -0.321861 0.861966" quat="0.0409363 0.209635 -0.126607 0.968684" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0495853 0.0205119 0.001" pos="0.294141 -0.608221 0.789288" quat="0.544917 0.363169 -0.331302 0.679274" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.10523 0.0375946 0.001" pos="0.265174 -0.602968 0.834046" quat="0.279672 0.565386 -0.109033 0.768267" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.100543 0.0364887 0.001" pos="-0.234266 -0.416641 0.811373" quat="0.813355 0.0216511 -0.374541 0.444639" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.092862 0.0322422 0.001" pos="-0.383969 -0.618679 0.704954" quat="0.333637 0.140821 -0.191834 -0.912171" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0487971 0.0206186 0.001" pos="0.188393 -0.551868 0.774542" quat="0.307217 -0.348222 -0.0468595 -0.8844" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0485342 0.0178647 0.001" pos="0.105251 -0.379551 0.839452" quat="0.750454 -0.312184 -0.0207221 -0.582177" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.083372 0.0282986 0.001" pos="-0.303956 -0.479063 0.783953" quat="0.54272 0.12753 -0.0809388 0.82622" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0589892 0.0209397 0.001" pos="0.155168 -0.308625 0.808816" quat="0.991728 0.0329727 -0.0167617 0.122914" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0821902 0.0251112 0.001" pos="-0.302799 -0.53654 0.830219" quat="0.601126 -0.158956 -0.579382 -0.526969" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0793774 0.0285471 0.001" pos="0.296351 -0.450732 0.73368" quat="0.928565 -0.0217755 0.0707143 0.363721" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112551 0.0388589 0.001" pos="0.278554 -0.609665 0.82045" quat="0.819345 0.142043 -0.380569 -0.404556" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0883215 0.0274337 0.001" pos="-0.316824 -0.483507 0.64148" quat="0.421262 -0.248287 -0.00160563 0.87229" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0469274 0.0197895 0.001" pos="0.326384 -0.620109 0.752134" quat="0.844666 -0.0836231 0.238157 -0.472045" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.056802 0.0210747 0.001" pos="-0.0224603 -0.258728 0.69579" quat="0.982737 0.0888754 -0.00597024 0.162154" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.078903 0.0287183 0.001" pos="0.157494 -0.226432 0.754236" quat="0.972412 0.111877 0.0499072 0.198514" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109148 0.0372574 0.001" pos="0.0268546 -0.538041 0.764418" quat="0.934932 0.120438 -0.10519 -0.316752" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0953984 0.0344847 0.001" pos="0.105537 -0.430424 0.815693" quat="0.750205 -0.250781 -0.0702991 -0.60775" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0708279 0.0284511 0.001" pos="-0.129551 -0.523131 0.810205" quat="0.231813 -0.289049 0.520775 -0.769095" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0941375 0.0370872 0.001" pos="0.0187763 -0.35749 0.788624" quat="0.482847 -0.241189 -0.651226 -0.533471" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0833918 0.0254703 0.001" pos="-0.220728 -0.402221 0.774478" quat="0.0488347 0.0630172 0.319007 -0.944393" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0941591 0.034013 0.001" pos="-0.328921 -0.456411 0.719316" quat="0.603564 0.0792257 0.037961 0.79246" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0876404 0.0295755 0.001" pos="-0.137625 -0.406437 0.853039" quat="0.378882 0.0892187 -0.283414 0.87645" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0555148 0.018871 0.001" pos="-0.140471 -0.314858 0.813131" quat="0.493733 -0.12535 -0.460858 -0.726722" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.104927 0.0335627 0.001" pos="-0.360592 -0.532088 0.694632" quat="0.19458 -0.137795 0.355634 0.903701" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0890954 0.037671 0.001" pos="-0.196352 -0.280838 0.683963" quat="0.183587 -0.0153562 -0.171319 0.967838" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0426783 0.0152565 0.001" pos="-0.0200333 -0.489658 0.756466" quat="0.935474 -0.234875 -0.00438523 -0.264013" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0527487 0.0220246 0.001" pos="0.28403 -0.627409 0.801566" quat="0.605194 -0.150572 -0.168687 -0.763291" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0514572 0.0158891 0.001" pos="0.0950341 -0.339433 0.849194" quat="0.272446 0.346558 -0.34938 0.826804" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.088136 0.0339771 0.001" pos="0.0317925 -0.45759 0.777493" quat="0.940343 0.324716 -0.0859828 0.0540453" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0706418 0.0262618 0.001" pos="-0.0900998 -0.191998 0.746856" quat="0.491298 -0.5942 -0.392497 0.501497" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.116401 0.0390929 0.001" pos="-0.188163 -0.588213 0.843498" quat="0.750802 -0.37038 -0.418774 -0.351771" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0544896 0.0193019 0.001" pos="0.30006 -0.66104 0.785316" quat="0.934806 -0.0142586 -0.22395 0.275283" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0789946 0.030321 0.001" pos="-0.318553 -0.577834 0.817631" quat="0.611448 -0.282984 -0.401628 -0.62028" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0917413 0.0309311 0.001" pos="-0.200431 -0.457532 0.831183" quat="0.19015 -0.318855 0.372714 -0.850446" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0959398 0.031771 0.001" pos="0.0408104 -0.451489 0.838591" quat="0.963425 0.231503 -0.0855341 0.104411" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0488051 0.0199546 0.001" pos="-0.349457 -0.523034 0.685059" quat="0.405534 -0.104439 0.385606 0.822157" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0667581 0.02053 0.001" pos="-0.136289 -0.325061 0.823213" quat="0.314165 -0.468439 0.141906 -0.813466" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0994508 0.0359864 0.001" pos="0.179459 -0.449957 0.76846" quat="0.777155 0.402921 -0.217089 -0.431922" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0753133 0.0270238 0.001" pos="-0.379759 -0.512406 0.676459" quat="0.342053 -0.206254 0.223965 0.888987" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0487158 0.021083 0.001" pos="0.317803 -0.582821 0.757002" quat="0.776825 0.10043 -0.153437 0.602424" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0837287 0.0272819 0.001" pos="0.355726 -0.49149 0.77624" quat="0.88263 -0.217527 -0.163075 0.383476" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0966405 0.0370115 0.001" pos="-0.228289 -0.620166 0.846239" quat="0.682409 -0.469432 -0.227188 -0.512188" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0540445 0.0183786 0.001" pos="-0.336095 -0.49166 0.689672" quat="0.354141 -0.279417 0.00675716 0.892449" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.123759 0.05 0.001" pos="-0.267113 -0.49392 0.868448" quat="0.75578 -0.308176 -0.57234 -0.0790655" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0681105 0.0287861 0.001" pos="0.281496 -0.643303 0.810433" quat="0.766766 0.336374 -0.197402 0.509857" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0970539 0.0418628 0.001" pos="-0.336894 -0.602397 0.726338" quat="0.353753 0.0203262 0.0768055 -0.931958" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0707528 0.0311152 0.001" pos="-0.00728189 -0.244033 0.770983" quat="0.197912 0.0857172 -0.202833 0.955166" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.077884 0.0250151 0.001" pos="-0.26721 -0.653279 0.746913" quat="0.642957 0.0706292 -0.151244 -0.747491" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.074683 0.0267687 0.001" pos="-0.323167 -0.625685 0.775958" quat="0.623623 -0.170406 -0.348043 -0.678912" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0545466 0.0239469 0.001" pos="-0.310625 -0.521318 0.781376" quat="0.504806 0.547803 -0.111722 0.657724" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.112247 0.0460846 0.001" pos="-0.0801485 -0.166275 0.710983" quat="0.761801 0.116409 0.22904 0.594684" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0991658 0.0402068 0.001" pos="0.355921 -0.694136 0.653982" quat="0.899603 0.256854 0.159937 -0.314897" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0575454 0.0199808 0.001" pos="0.0823093 -0.319684 0.825183" quat="0.272302 0.400318 -0.0193012 0.874771" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0801619 0.0330897 0.001" pos="-0.324562 -0.556113 0.796991" quat="0.340777 -0.354812 0.0546235 -0.868905" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0424633 0.015 0.001" pos="-0.0505572 -0.282807 0.757381" quat="0.968716 0.16273 -0.168737 0.0814585" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0449592 0.0173287 0.001" pos="-0.128176 -0.430309 0.838967" quat="0.555751 -0.390993 -0.264463 -0.684343" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.107923 0.0399464 0.001" pos="-0.044138 -0.312192 0.814581" quat="0.881045 0.148701 -0.092138 0.439499" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0709795 0.0238379 0.001" pos="-0.17772 -0.347295 0.747625" quat="0.221209 -0.346727 -0.351193 0.841136" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0778984 0.0298498 0.001" pos="0.300969 -0.44475 0.7557" quat="0.904888 0.219198 0.159988 0.327924" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.100254 0.0381677 0.001" pos="0.0405941 -0.506534 0.821151" quat="0.968249 0.166986 -0.103656 -0.154485" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0712925 0.0224414 0.001" pos="-0.216091 -0.495218 0.766231" quat="0.657208 0.303152 -0.251054 0.642766" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0993342 0.0298657 0.001" pos="-0.226841 -0.6259 0.7572" quat="0.488008 -0.508255 -0.192784 -0.682905" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.113965 0.0375623 0.001" pos="0.353855 -0.578409 0.635958" quat="0.93958 0.0814594 0.245173 0.224598" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.044096 0.0178703 0.001" pos="-0.1053 -0.511231 0.813013" quat="0.416764 -0.0230787 -0.176857 -0.891346" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0743591 0.0311939 0.001" pos="-0.29754 -0.500339 0.77832" quat="0.62879 0.375187 -0.19082 0.653793" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0784494 0.0344611 0.001" pos="0.330618 -0.728899 0.747238" quat="0.765357 -0.245371 0.0964101 -0.587134" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.112978 0.0402473 0.001" pos="-0.285133 -0.458359 0.772206" quat="0.697176 0.121803 -0.295436 0.641738" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.098006 0.0397506 0.001" pos="-0.380244 -0.477135 0.670313" quat="0.304072 -0.248571 0.140875 0.908794" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0906019 0.0346842 0.001" pos="0.0798993 -0.303887 0.873308" quat="0.276161 0.399639 -0.0186905 0.873885" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.119449 0.0403201 0.001" pos="0.191166 -0.19865 0.74854" quat="0.825296 0.512131 0.170969 0.165463" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0810836 0.0295729 0.001" pos="0.272277 -0.558916 0.88856" quat="0.730981 -0.304434 -0.128042 -0.597153" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0681169 0.0303366 0.001" pos="-0.158411 -0.233306 0.688475" quat="0.289698 0.0837164 0.359487 0.883083" material="leaf"/>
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
    <body name="avocado" pos="0.0389115 -0.331764 0.608227" quat="0.997132 -0.0722278 -0.0225917 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0191152 0.0191152 0.0241309" pos="0 0 -0.00418675" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0154857 0.0154857 0.0228118" pos="0 0 0.00550587" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0263176 0.00159868 0.00147112 0.0472267" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00159868 0.00147112 0.0472267 0.0063947 0.00588447 0.0681358" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.0063947 0.00588447 0.0681358 0.0143881 0.01324 0.0890448" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00989251 0.0259981 0.566853" xyaxes="-0.996877 -0.0789639 0 -0.0148717 0.187747 0.982105" fovy="69.4"/>
  </worldbody>
</mujoco>
