<mujoco model="hard-v2-097">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304593" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304593 -0.0468238 -0.485134 0.486232" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0468238 -0.485134 0.486232 -0.0932413 -0.386364 0.555605" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0932413 -0.386364 0.555605 -0.0872229 -0.30846 0.610281" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0932413 -0.386364 0.555605 -0.103499 -0.331932 0.624187" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0468238 -0.485134 0.486232 -0.0517389 -0.370333 0.580853" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0517389 -0.370333 0.580853 -0.0424349 -0.317221 0.657009" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0517389 -0.370333 0.580853 -0.0849957 -0.319305 0.672211" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.304593 -0.103414 -0.627104 0.528795" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="-0.103414 -0.627104 0.528795 -0.244217 -0.745068 0.622254" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.244217 -0.745068 0.622254 -0.349806 -0.774109 0.745027" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.244217 -0.745068 0.622254 -0.314041 -0.798158 0.751084" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.244217 -0.745068 0.622254 -0.306321 -0.803442 0.750258" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.103414 -0.627104 0.528795 -0.115093 -0.695017 0.686106" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="-0.115093 -0.695017 0.686106 -0.187994 -0.769 0.774502" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.115093 -0.695017 0.686106 -0.118689 -0.6846 0.799696" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.115093 -0.695017 0.686106 -0.189925 -0.730297 0.776344" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.304593 -0.00421183 -0.638723 0.49361" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.00421183 -0.638723 0.49361 0.0772639 -0.757628 0.587294" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0772639 -0.757628 0.587294 0.148644 -0.785833 0.662268" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0772639 -0.757628 0.587294 0.157556 -0.79256 0.680603" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0772639 -0.757628 0.587294 0.164999 -0.854901 0.62283" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.00421183 -0.638723 0.49361 -0.114009 -0.671074 0.607869" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.114009 -0.671074 0.607869 -0.2185 -0.698776 0.657476" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.114009 -0.671074 0.607869 -0.211155 -0.715942 0.640914" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.114009 -0.671074 0.607869 -0.165792 -0.719043 0.67482" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.012" fromto="0.01 -0.5 0.304593 0.0950886 -0.550915 0.475923" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.0950886 -0.550915 0.475923 0.153519 -0.62442 0.554134" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.153519 -0.62442 0.554134 0.214106 -0.620703 0.61799" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.153519 -0.62442 0.554134 0.198734 -0.693236 0.575089" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="0.0950886 -0.550915 0.475923 0.184287 -0.505033 0.56781" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.184287 -0.505033 0.56781 0.244688 -0.504954 0.634005" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.184287 -0.505033 0.56781 0.263759 -0.498026 0.639705" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.012" fromto="0.01 -0.5 0.304593 0.0621206 -0.489717 0.547785" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0621206 -0.489717 0.547785 0.0351087 -0.387241 0.694004" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="0.0351087 -0.387241 0.694004 0.0544843 -0.327905 0.74376" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="0.0351087 -0.387241 0.694004 0.0125261 -0.326752 0.743621" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0621206 -0.489717 0.547785 0.030503 -0.416545 0.693723" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.030503 -0.416545 0.693723 0.0646777 -0.375448 0.805323" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.030503 -0.416545 0.693723 0.0115518 -0.405113 0.81075" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.003" fromto="0.0261417 -0.363222 0.713706 -0.00104112 -0.338784 0.67154" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0642729 0.0245656 0.001" pos="0.192972 -0.843307 0.630393" quat="0.872594 0.134795 0.162351 -0.440514" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103272 0.0375038 0.001" pos="-0.128049 -0.690364 0.776821" quat="0.755939 -0.231583 -0.608492 -0.0682879" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0790962 0.035049 0.001" pos="-0.26833 -0.823766 0.751084" quat="0.823998 -0.0331988 -0.378963 -0.419896" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0949277 0.0327377 0.001" pos="-0.410293 -0.838079 0.716072" quat="0.142854 0.204436 -0.231054 -0.940432" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0655632 0.0285073 0.001" pos="-0.0289489 -0.273979 0.699065" quat="0.429736 -0.240667 0.164923 0.854521" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.11473 0.0415525 0.001" pos="0.321335 -0.577852 0.559898" quat="0.949696 -0.126589 0.203734 0.20136" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.104889 0.0362208 0.001" pos="0.146672 -0.905345 0.663916" quat="0.712994 0.114563 -0.12084 -0.681111" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0458938 0.015 0.001" pos="-0.264821 -0.805935 0.794751" quat="0.916595 -0.0247135 -0.397682 -0.0330622" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0712157 0.0271646 0.001" pos="0.228123 -0.829031 0.581487" quat="0.973361 -0.0753465 0.204628 0.0708471" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0428442 0.015 0.001" pos="-0.365419 -0.817581 0.732945" quat="0.228639 0.0601549 0.460677 -0.855501" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0609338 0.0202696 0.001" pos="0.0320703 -0.334634 0.804409" quat="0.777591 0.0902396 -0.0515676 0.620121" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.086293 0.0349258 0.001" pos="-0.155639 -0.25298 0.588016" quat="0.467725 -0.154462 0.0960935 0.864951" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.044601 0.0154521 0.001" pos="-0.252472 -0.670053 0.622623" quat="0.22347 -0.27438 -0.0301045 0.934811" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.101682 0.0413501 0.001" pos="-0.275746 -0.656052 0.711134" quat="0.551786 0.371557 -0.0241501 0.746254" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0437611 0.015 0.001" pos="-0.122942 -0.267308 0.588293" quat="0.438231 0.0633784 0.53139 0.722193" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0577833 0.0231595 0.001" pos="-0.309558 -0.847771 0.690128" quat="0.599765 0.058609 0.105169 -0.791066" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0741907 0.0278994 0.001" pos="-0.102778 -0.598646 0.80526" quat="0.725193 -0.248642 -0.30129 0.567006" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0484803 0.0154046 0.001" pos="-0.22391 -0.791899 0.730881" quat="0.327298 0.219816 0.22244 -0.891671" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0531044 0.0198892 0.001" pos="-0.0256783 -0.298494 0.637688" quat="0.956185 0.193776 -0.187239 0.114463" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.124464 0.0492607 0.001" pos="-0.318537 -0.692621 0.737746" quat="0.173628 -0.0936021 0.292571 0.935679" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0633045 0.0196195 0.001" pos="-0.261292 -0.729474 0.750285" quat="0.767268 -0.0894187 -0.54987 0.317721" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.042102 0.016753 0.001" pos="-0.243993 -0.818287 0.714024" quat="0.865033 0.243431 -0.292763 -0.326724" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118676 0.0491366 0.001" pos="-0.033851 -0.211061 0.535905" quat="0.718658 -0.427982 0.0627952 0.544443" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0595021 0.02297 0.001" pos="-0.159408 -0.701392 0.831586" quat="0.769852 0.209742 -0.494332 0.344924" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0496759 0.0209952 0.001" pos="-0.30529 -0.827664 0.666091" quat="0.439081 0.270034 -0.171622 -0.839545" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0574717 0.0213239 0.001" pos="0.162682 -0.894917 0.567119" quat="0.710646 0.202143 0.340123 -0.581753" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.123242 0.05 0.001" pos="-0.298226 -0.681381 0.662421" quat="0.136865 -0.047698 -0.0171249 0.989292" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0699383 0.0214854 0.001" pos="0.14531 -0.396893 0.805764" quat="0.761704 -0.636664 0.0436294 -0.112084" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120534 0.05 0.001" pos="-0.096235 -0.354154 0.81971" quat="0.0731833 -0.305633 0.104828 -0.943527" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.120473 0.05 0.001" pos="-0.201036 -0.841114 0.669018" quat="0.577023 -0.393002 0.248193 -0.671561" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0917309 0.0331902 0.001" pos="0.106876 -0.367835 0.823271" quat="0.786423 0.555064 -0.0427812 0.267604" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.121503 0.0468514 0.001" pos="0.135531 -0.91674 0.650201" quat="0.674827 0.257782 -0.256784 -0.642043" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0760849 0.0333782 0.001" pos="0.0171481 -0.300671 0.80547" quat="0.485824 0.147699 0.131165 0.851443" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0899488 0.037974 0.001" pos="-0.226855 -0.646037 0.733551" quat="0.420276 0.403607 -0.258888 0.770355" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.065589 0.0268316 0.001" pos="-0.159215 -0.711877 0.846187" quat="0.818249 0.000940948 -0.560384 0.128207" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.041624 0.015 0.001" pos="-0.0449546 -0.309746 0.646124" quat="0.930451 -0.0952446 -0.352833 -0.0264073" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0899106 0.0293426 0.001" pos="-0.217611 -0.708295 0.795425" quat="0.0933279 -0.124511 0.0675427 -0.985507" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0860623 0.0343053 0.001" pos="-0.266319 -0.766188 0.834235" quat="0.846924 0.137193 -0.443841 0.258657" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0726094 0.0325952 0.001" pos="0.0461833 -0.290475 0.6713" quat="0.760784 -0.172244 0.164319 0.603771" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.060236 0.0215855 0.001" pos="-0.248371 -0.795256 0.777739" quat="0.901501 0.141638 -0.408939 -0.00178306" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0546121 0.0191987 0.001" pos="0.145028 -0.919876 0.60782" quat="0.57445 -0.16298 0.387012 -0.702613" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0610531 0.019682 0.001" pos="-0.227565 -0.711848 0.731847" quat="0.437416 -0.499074 -0.388235 -0.639426" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0856194 0.031171 0.001" pos="-0.238125 -0.733386 0.771196" quat="0.7649 0.351492 -0.347662 0.412932" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0925724 0.0373333 0.001" pos="-0.377218 -0.878169 0.716751" quat="0.355439 0.282871 -0.234922 -0.859336" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0720696 0.0257653 0.001" pos="-0.333545 -0.871349 0.714396" quat="0.567083 0.130299 0.0238916 -0.812938" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.041461 0.0157906 0.001" pos="0.254307 -0.525982 0.565957" quat="0.925353 0.218703 0.167273 -0.260595" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0883038 0.0322315 0.001" pos="0.245775 -0.597155 0.584491" quat="0.851647 0.0274638 -0.0195985 -0.523029" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.123542 0.05 0.001" pos="-0.225785 -0.740531 0.825873" quat="0.861276 0.014267 -0.474295 0.181782" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.101024 0.0367148 0.001" pos="-0.0330165 -0.254873 0.74556" quat="0.351686 0.0761648 0.130094 0.9239" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0808424 0.0264872 0.001" pos="0.11234 -0.794574 0.761625" quat="0.0404144 -0.537608 -0.0222664 -0.841932" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0792136 0.0353362 0.001" pos="-0.27517 -0.734035 0.781842" quat="0.186721 0.0497988 0.0526737 0.979735" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0878918 0.0290732 0.001" pos="-0.269154 -0.753868 0.829146" quat="0.828134 -0.12408 -0.520701 0.166337" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0855523 0.037215 0.001" pos="0.150402 -0.735711 0.763233" quat="0.530424 0.427878 -0.208831 0.701399" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.121573 0.0488892 0.001" pos="-0.319867 -0.633284 0.63961" quat="0.29244 -0.128376 -0.367168 0.873605" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114397 0.0381839 0.001" pos="-0.195992 -0.844214 0.78348" quat="0.926038 0.0145101 -0.29491 -0.235099" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.091894 0.0313431 0.001" pos="0.194776 -0.889286 0.654431" quat="0.747563 -0.339482 0.363614 -0.440098" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.1177 0.0475346 0.001" pos="-0.234169 -0.614238 0.788292" quat="0.483634 0.0277919 -0.291574 0.824809" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.107177 0.0390445 0.001" pos="0.058267 -0.342322 0.848058" quat="0.816873 -0.00645022 -0.576518 -0.0174047" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.080282 0.0285952 0.001" pos="0.111647 -0.804637 0.748037" quat="0.469295 -0.292599 -0.596194 -0.58198" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0837889 0.0302045 0.001" pos="-0.251579 -0.673918 0.730583" quat="0.243656 -0.0328811 0.191322 0.950235" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0412808 0.015 0.001" pos="0.242081 -0.662119 0.597883" quat="0.817734 0.403875 -0.086852 -0.400815" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0989825 0.0322276 0.001" pos="0.296616 -0.692866 0.587728" quat="0.642714 0.67209 -0.149456 -0.335972" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.11607 0.0409776 0.001" pos="0.17812 -0.313254 0.721475" quat="0.986009 -0.122077 0.0324373 0.108773" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0402121 0.0166443 0.001" pos="-0.117642 -0.768087 0.748255" quat="0.798376 0.361505 -0.390404 -0.281948" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0791554 0.0348549 0.001" pos="0.108934 -0.41889 0.775019" quat="0.935256 0.278674 -0.216449 0.0280471" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0661653 0.0206515 0.001" pos="0.20717 -0.721237 0.647859" quat="0.538981 -0.525905 -0.251429 -0.608035" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0437712 0.0193362 0.001" pos="-0.318572 -0.826802 0.68623" quat="0.3219 0.325363 -0.333603 -0.824153" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0889844 0.0296998 0.001" pos="0.246656 -0.569982 0.704269" quat="0.682314 -0.113678 -0.4401 -0.57257" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0401647 0.0161317 0.001" pos="0.150355 -0.833548 0.640207" quat="0.790551 0.0432064 0.0718568 -0.60663" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0592371 0.0231381 0.001" pos="0.0295134 -0.299708 0.662291" quat="0.973841 -0.190312 -0.0579882 0.109786" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0605223 0.0246833 0.001" pos="-0.213339 -0.665614 0.580669" quat="0.0827675 -0.350134 -0.101354 0.927514" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.119349 0.0465133 0.001" pos="0.189677 -0.757662 0.466284" quat="0.552545 0.466213 0.110069 -0.682073" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.109845 0.0479484 0.001" pos="0.144892 -0.797441 0.539883" quat="0.528364 0.13321 0.0447511 -0.837307" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0797357 0.0260656 0.001" pos="0.220163 -0.5328 0.652794" quat="0.728726 0.0304198 -0.225099 0.646036" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.108881 0.0415051 0.001" pos="0.332052 -0.398704 0.61111" quat="0.868137 -0.148249 0.0525548 0.470743" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0507371 0.0175932 0.001" pos="-0.283767 -0.766042 0.795332" quat="0.81482 0.163527 -0.432521 0.349648" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.122237 0.05 0.001" pos="-0.0625387 -0.208806 0.579508" quat="0.726878 0.347679 0.42248 0.415065" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0737368 0.0229169 0.001" pos="0.127349 -0.433468 0.792567" quat="0.888627 0.350013 -0.216002 -0.20292" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0514253 0.0181303 0.001" pos="0.184946 -0.790547 0.614906" quat="0.968312 -0.026275 0.234325 -0.0823014" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0864331 0.0301034 0.001" pos="0.292259 -0.548115 0.551298" quat="0.936029 0.149451 0.17356 -0.267192" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.108083 0.0397063 0.001" pos="0.256657 -0.609689 0.568334" quat="0.863713 0.121898 -0.0293215 -0.488141" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0446767 0.0186692 0.001" pos="0.240309 -0.450385 0.647613" quat="0.692974 0.244698 -0.0470493 0.676533" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116855 0.05 0.001" pos="-0.205673 -0.821862 0.826039" quat="0.925654 0.0270075 -0.366705 -0.0892298" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0523611 0.0177925 0.001" pos="-0.139676 -0.74633 0.802397" quat="0.518876 -0.265541 0.101304 -0.806222" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0609093 0.0273446 0.001" pos="-0.00738819 -0.29121 0.743335" quat="0.33176 -0.0803127 -0.385327 0.857326" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0488608 0.0171197 0.001" pos="-0.33328 -0.753546 0.774301" quat="0.438488 0.262944 -0.0439191 0.858289" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0736142 0.0275431 0.001" pos="-0.324592 -0.694239 0.758622" quat="0.526871 0.417078 0.019548 0.740318" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0557729 0.0207262 0.001" pos="0.288776 -0.470484 0.579535" quat="0.818031 -0.46572 0.105647 0.320575" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103645 0.0408619 0.001" pos="-0.00334916 -0.237339 0.565743" quat="0.918556 -0.0985949 0.167383 0.344264" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0862214 0.0335322 0.001" pos="-0.13318 -0.832738 0.719188" quat="0.776996 -0.024579 0.111504 -0.619063" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0922193 0.0358602 0.001" pos="-0.295687 -0.785986 0.832411" quat="0.846375 0.0688528 -0.527104 -0.0327244" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0777526 0.0311551 0.001" pos="-0.0124853 -0.350741 0.850472" quat="0.161187 0.24095 -0.0849539 0.953281" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11238 0.035268 0.001" pos="-0.16328 -0.879997 0.729319" quat="0.73865 0.0743715 0.0980725 -0.662757" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.094112 0.0291156 0.001" pos="0.129321 -0.886387 0.529831" quat="0.702004 0.190078 0.333636 -0.59979" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0775894 0.0298332 0.001" pos="0.223205 -0.748522 0.628376" quat="0.926321 -0.289668 0.0821673 0.226429" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0995475 0.0393687 0.001" pos="0.171078 -0.675562 0.701191" quat="0.482474 -0.3649 -0.31803 -0.730017" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0526753 0.0213216 0.001" pos="-0.143639 -0.622427 0.809286" quat="0.560338 -0.0410884 -0.185563 0.806163" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0977199 0.0410823 0.001" pos="0.303723 -0.402512 0.608633" quat="0.846329 -0.16609 -0.00763681 0.506047" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0416618 0.0183421 0.001" pos="-0.215458 -0.762866 0.614145" quat="0.575301 0.272086 0.0121119 -0.771266" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0731644 0.0221292 0.001" pos="0.328944 -0.453028 0.600988" quat="0.919652 0.15466 0.277571 0.230813" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0730548 0.0302699 0.001" pos="-0.155247 -0.805183 0.787935" quat="0.784695 -0.0932134 -0.123952 -0.600168" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0715424 0.0246658 0.001" pos="-0.186777 -0.332898 0.635008" quat="0.0251464 0.108054 0.039003 0.993061" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.123822 0.0385249 0.001" pos="-0.143341 -0.34692 0.714467" quat="0.0131299 -0.554215 0.00952018 -0.832216" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.112581 0.0468285 0.001" pos="-0.129399 -0.230103 0.63572" quat="0.404533 -0.0034889 0.107756 0.908146" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0606549 0.0227756 0.001" pos="-0.213272 -0.66516 0.738643" quat="0.310074 0.154171 0.356874 0.867598" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.111961 0.0439437 0.001" pos="0.112726 -0.274014 0.793427" quat="0.939973 -0.0373258 -0.240755 0.238944" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124416 0.0473741 0.001" pos="-0.399383 -0.898732 0.705935" quat="0.273945 0.344799 -0.41257 -0.797404" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0684132 0.027414 0.001" pos="-0.217768 -0.667135 0.711187" quat="0.225372 0.352924 0.299889 0.857157" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0467601 0.0155401 0.001" pos="-0.374805 -0.82955 0.734275" quat="0.535959 -0.101776 0.310248 -0.778547" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0597294 0.0183376 0.001" pos="-0.127462 -0.758869 0.774645" quat="0.656262 -0.00626959 -0.247267 -0.712839" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.120652 0.05 0.001" pos="0.0911528 -0.951577 0.613334" quat="0.574541 0.0247079 -0.0467459 -0.816766" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0807016 0.0362825 0.001" pos="-0.15987 -0.370312 0.691329" quat="0.208935 -0.40228 0.03588 -0.890634" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.109395 0.0415747 0.001" pos="0.205377 -0.875879 0.515093" quat="0.849881 -0.146759 0.491521 -0.12071" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.113464 0.0379219 0.001" pos="-0.292575 -0.600316 0.69383" quat="0.366411 0.27827 0.25884 0.8493" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.044236 0.0157831 0.001" pos="0.225062 -0.479696 0.683863" quat="0.256605 0.518169 0.00743615 0.815843" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0746933 0.0259194 0.001" pos="-0.114173 -0.270063 0.645443" quat="0.311718 -0.106568 -0.318438 0.88886" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0902987 0.029914 0.001" pos="-0.0248486 -0.369616 0.732228" quat="0.818048 -0.272866 -0.376201 -0.338843" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0450005 0.015 0.001" pos="-0.353952 -0.836654 0.729429" quat="0.381569 0.119818 0.153086 -0.903667" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0909191 0.039918 0.001" pos="-0.0233132 -0.71723 0.832217" quat="0.967661 -0.117739 -0.137248 -0.175878" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0907747 0.0314754 0.001" pos="0.0137463 -0.300601 0.826898" quat="0.631037 0.334911 0.229811 0.660918" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.063483 0.0243169 0.001" pos="-0.338464 -0.744569 0.655353" quat="0.0791205 -0.0798199 -0.552773 0.825718" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0478141 0.0174614 0.001" pos="-0.353836 -0.753924 0.771215" quat="0.39863 0.155957 -0.0489298 0.902429" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0910338 0.0293409 0.001" pos="-0.162003 -0.261749 0.562299" quat="0.380568 0.105354 0.586186 0.707428" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.110884 0.0484112 0.001" pos="0.15604 -0.873417 0.726734" quat="0.748621 -0.104781 -0.562224 -0.335398" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0636245 0.0199045 0.001" pos="-0.171728 -0.357042 0.63894" quat="0.172865 -0.140103 -0.512264 -0.829502" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0942778 0.031481 0.001" pos="0.231389 -0.740941 0.484523" quat="0.75021 0.316048 0.348388 -0.464677" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0411313 0.0156739 0.001" pos="0.151542 -0.906099 0.604165" quat="0.586391 0.190475 0.0279521 -0.786819" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0998213 0.0379305 0.001" pos="-0.27321 -0.903673 0.770665" quat="0.639366 -0.518664 0.271162 -0.498667" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0811681 0.0269442 0.001" pos="0.13345 -0.435567 0.831135" quat="0.918291 -0.14568 -0.115286 -0.349612" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0905016 0.0390604 0.001" pos="-0.16462 -0.312186 0.601808" quat="0.146942 -0.130076 -0.158674 0.967631" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.114358 0.0459543 0.001" pos="-0.0952835 -0.226974 0.584002" quat="0.620983 0.0653006 0.313083 0.715608" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0814172 0.0323978 0.001" pos="-0.215585 -0.780238 0.709584" quat="0.525534 -0.427017 -0.0968888 -0.72944" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0451085 0.0201289 0.001" pos="0.249648 -0.668819 0.612104" quat="0.861766 -0.230227 0.168842 -0.419342" material="leaf"/>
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
    <body name="avocado" pos="-0.00873667 -0.352013 0.581719" quat="0.996506 0.0297744 0.0780346 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197769 0.0197769 0.0266208" pos="0 0 -0.00374724" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0166429 0.0166429 0.0254402" pos="0 0 0.00492788" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0283681 -0.000700672 0.00206354 0.048572" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000700672 0.00206354 0.048572 -0.00280269 0.00825415 0.0687759" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00280269 0.00825415 0.0687759 -0.00630605 0.0185718 0.0889799" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0132385 -0.0242688 0.539174" xyaxes="-0.999982 -0.00605999 0 -0.00122986 0.202944 0.97919" fovy="69.4"/>
  </worldbody>
</mujoco>
