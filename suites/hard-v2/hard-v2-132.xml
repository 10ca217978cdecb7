<mujoco model="hard-v2-132">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285687" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285687 0.17168 -0.492658 0.543896" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.17168 -0.492658 0.543896 0.353919 -0.529802 0.647846" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.353919 -0.529802 0.647846 0.453979 -0.508238 0.764739" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.353919 -0.529802 0.647846 0.502034 -0.490456 0.70861" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.353919 -0.529802 0.647846 0.456559 -0.49251 0.743906" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.17168 -0.492658 0.543896 0.30828 -0.40594 0.643971" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.30828 -0.40594 0.643971 0.316947 -0.381865 0.679412" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.30828 -0.40594 0.643971 0.340366 -0.393825 0.691749" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.30828 -0.40594 0.643971 0.357686 -0.392634 0.666976" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.17168 -0.492658 0.543896 0.217867 -0.386611 0.694226" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.217867 -0.386611 0.694226 0.239211 -0.369906 0.709373" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.217867 -0.386611 0.694226 0.218762 -0.365719 0.710319" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.285687 -0.0354154 -0.483599 0.484029" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0354154 -0.483599 0.484029 -0.0116294 -0.399312 0.599194" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.0116294 -0.399312 0.599194 -0.0155587 -0.326962 0.636868" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.0116294 -0.399312 0.599194 -0.015614 -0.328791 0.64679" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0116294 -0.399312 0.599194 0.0295567 -0.33021 0.654481" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0354154 -0.483599 0.484029 -0.121075 -0.450449 0.601437" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.121075 -0.450449 0.601437 -0.194502 -0.398695 0.641953" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.121075 -0.450449 0.601437 -0.163886 -0.382399 0.642951" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.121075 -0.450449 0.601437 -0.200864 -0.459945 0.675854" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.285687 -0.00476354 -0.649956 0.427982" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.00476354 -0.649956 0.427982 -0.0047452 -0.814523 0.426691" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0047452 -0.814523 0.426691 -0.0574952 -0.920571 0.442648" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0047452 -0.814523 0.426691 0.021528 -0.925411 0.490551" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0047452 -0.814523 0.426691 0.00536932 -0.926164 0.468547" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.00476354 -0.649956 0.427982 -0.055615 -0.657795 0.553105" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.055615 -0.657795 0.553105 -0.0588643 -0.660715 0.641564" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.055615 -0.657795 0.553105 -0.105515 -0.632189 0.614452" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.00476354 -0.649956 0.427982 0.0278104 -0.718547 0.533206" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.0278104 -0.718547 0.533206 0.0602861 -0.781985 0.584317" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="0.0278104 -0.718547 0.533206 0.0280942 -0.751374 0.62012" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="0.0278104 -0.718547 0.533206 0.00704139 -0.756561 0.607875" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.003" fromto="0.217867 -0.386611 0.694226 -0.015534 -0.389309 0.673076" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0542781 0.0233808 0.001" pos="0.506462 -0.545579 0.743846" quat="0.868747 0.393415 -0.00395494 -0.300811" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.105976 0.0464051 0.001" pos="0.502924 -0.386491 0.708618" quat="0.824491 0.108837 0.242818 0.499408" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0599923 0.0183557 0.001" pos="0.049269 -0.843995 0.545997" quat="0.628776 0.206004 0.136628 -0.737248" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0432265 0.0164188 0.001" pos="0.482729 -0.549628 0.690815" quat="0.879853 0.222434 -0.153349 -0.390982" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0727046 0.0247872 0.001" pos="-0.219045 -0.511021 0.60483" quat="0.35304 0.19822 0.0196188 -0.914159" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0667033 0.0231705 0.001" pos="0.465741 -0.450307 0.672039" quat="0.887777 0.00799113 0.254261 0.383589" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.103999 0.0406337 0.001" pos="-0.0296958 -0.850147 0.598569" quat="0.437285 0.257187 -0.374716 -0.776032" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0733981 0.0258322 0.001" pos="0.409897 -0.348534 0.661281" quat="0.873112 0.361886 0.272225 0.180576" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108356 0.0461586 0.001" pos="0.0628263 -0.971778 0.391291" quat="0.815256 0.187415 0.290138 -0.464816" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0951904 0.034775 0.001" pos="0.0869433 -0.366681 0.738397" quat="0.771868 -0.417191 -0.31337 -0.363279" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0714149 0.0268094 0.001" pos="-0.0265736 -0.27992 0.695967" quat="0.380991 0.17985 -0.22308 0.879053" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124251 0.0490043 0.001" pos="0.1001 -0.289376 0.697549" quat="0.873245 0.389102 -0.152485 0.250583" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0632896 0.0257621 0.001" pos="0.0645119 -0.698208 0.664576" quat="0.783991 0.343427 -0.14467 0.496475" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119528 0.0425247 0.001" pos="0.584988 -0.531364 0.617334" quat="0.925452 0.0620084 0.332028 -0.171613" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.057455 0.0196104 0.001" pos="0.420714 -0.474835 0.635496" quat="0.81628 -0.370505 0.0876361 0.434434" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0630308 0.0200322 0.001" pos="0.537192 -0.437481 0.663373" quat="0.842333 -0.125531 0.277896 0.444399" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0407876 0.0161488 0.001" pos="-0.00695181 -0.646612 0.648919" quat="0.971074 -0.139277 -0.163699 0.104015" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0783363 0.0323734 0.001" pos="0.397529 -0.560271 0.805311" quat="0.602047 -0.0808343 -0.628341 -0.485997" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0764311 0.0289792 0.001" pos="0.0590757 -0.264377 0.598318" quat="0.809431 0.0790499 0.418883 0.403867" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107711 0.0338592 0.001" pos="-0.174967 -0.536503 0.768192" quat="0.772755 0.0914729 -0.527278 -0.341262" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0607954 0.0225932 0.001" pos="-0.00506432 -0.829038 0.589288" quat="0.645299 -0.0610875 0.257841 -0.716503" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.105124 0.0416345 0.001" pos="-0.0917911 -0.513695 0.627236" quat="0.732419 -0.139517 -0.196032 0.636922" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0834222 0.0345363 0.001" pos="0.231971 -0.352592 0.719525" quat="0.129578 0.226972 0.107575 0.959229" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.117035 0.0363 0.001" pos="-0.176213 -0.270746 0.627058" quat="0.720316 -0.190044 -0.106392 0.658565" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.104785 0.0316188 0.001" pos="0.416913 -0.407232 0.801235" quat="0.637906 0.0591355 -0.292285 0.710034" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0974954 0.039227 0.001" pos="-0.0113262 -0.313622 0.757262" quat="0.364007 0.433974 -0.416662 0.711026" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.118804 0.0432933 0.001" pos="0.411537 -0.376313 0.750218" quat="0.673018 0.0243137 -0.178481 0.717356" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0473292 0.0158845 0.001" pos="0.0571055 -0.947848 0.447529" quat="0.956718 0.0673995 0.137928 -0.247233" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0813246 0.0365022 0.001" pos="-0.185453 -0.420898 0.719602" quat="0.209679 -0.590403 -0.251185 -0.737811" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0537524 0.0162791 0.001" pos="-0.0276587 -0.812851 0.589054" quat="0.430324 0.249932 -0.175311 -0.849483" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0590614 0.0206827 0.001" pos="-0.0342923 -0.297785 0.575851" quat="0.601601 -0.05874 0.493756 0.625165" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.120454 0.05 0.001" pos="-0.179426 -0.583317 0.693396" quat="0.681583 0.0375804 -0.286913 -0.672096" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0973986 0.0402321 0.001" pos="-0.11794 -0.722137 0.669545" quat="0.122642 -0.609795 0.483652 -0.615784" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0927951 0.0396344 0.001" pos="-0.118215 -0.747594 0.650502" quat="0.470665 -0.0342157 -0.141066 -0.87029" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0759029 0.0329036 0.001" pos="0.0647778 -0.296727 0.632256" quat="0.933194 -0.25878 -0.0800437 0.236167" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.120213 0.0364771 0.001" pos="-0.261884 -0.572611 0.642147" quat="0.44642 0.21917 -0.192569 -0.845926" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0415183 0.015 0.001" pos="0.445256 -0.457355 0.78625" quat="0.655725 0.0553538 -0.248411 0.710812" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0960188 0.0329673 0.001" pos="-0.0640998 -0.264354 0.563915" quat="0.521274 -0.0839373 0.468181 0.708544" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0880558 0.0274589 0.001" pos="-0.0109008 -0.252653 0.565615" quat="0.605831 -0.394421 0.128658 0.678858" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0702573 0.0311626 0.001" pos="-0.0243773 -0.93821 0.539477" quat="0.408222 -0.4077 -0.361838 -0.732263" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0548519 0.0191885 0.001" pos="-0.252257 -0.435149 0.639279" quat="0.153866 -0.243566 -0.10329 0.952015" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0672932 0.0273266 0.001" pos="-0.0643882 -0.599397 0.677741" quat="0.760837 0.413528 -0.280282 0.414202" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0457008 0.015 0.001" pos="0.442608 -0.455766 0.793058" quat="0.629355 0.101233 -0.253615 0.72756" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0836064 0.0375324 0.001" pos="-0.0327261 -0.257253 0.677314" quat="0.393305 0.171743 0.0977293 0.897922" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.115071 0.0499088 0.001" pos="-0.0783144 -0.508714 0.628934" quat="0.724637 0.238901 0.0959395 0.639236" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0869691 0.0366591 0.001" pos="0.392782 -0.5344 0.830664" quat="0.196406 -0.519132 -0.109738 -0.824551" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0749301 0.0328868 0.001" pos="-0.256632 -0.39317 0.579845" quat="0.0138995 -0.358 -0.10137 0.928099" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.107905 0.0404667 0.001" pos="-0.234801 -0.350091 0.719283" quat="0.596135 0.0809899 -0.190994 0.775619" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.04931 0.0191198 0.001" pos="0.543175 -0.536839 0.69851" quat="0.920388 0.0144285 0.0670494 -0.384944" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.115303 0.0422157 0.001" pos="0.560257 -0.471348 0.600844" quat="0.882955 -0.187417 0.385101 0.192258" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113783 0.0497938 0.001" pos="-0.140159 -0.370182 0.76059" quat="0.700853 0.264531 -0.562351 0.350127" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0919221 0.0361918 0.001" pos="-0.0724798 -0.72802 0.620183" quat="-0.0138435 0.173293 0.345817 0.922057" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0548669 0.0167347 0.001" pos="0.442756 -0.431726 0.775467" quat="0.630273 0.0630731 -0.286431 0.718842" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.111973 0.0456886 0.001" pos="0.556622 -0.562489 0.719731" quat="0.958823 0.105171 0.127583 -0.230911" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0419859 0.0164018 0.001" pos="0.375546 -0.561753 0.703749" quat="0.742001 -0.120401 -0.42145 -0.507265" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0941628 0.0387754 0.001" pos="0.0302767 -0.954351 0.4449" quat="0.8782 -0.0206222 -0.0454788 -0.475679" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.106058 0.0320336 0.001" pos="-0.152335 -0.522094 0.756319" quat="0.774537 -0.149113 -0.440902 -0.428327" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114622 0.0432892 0.001" pos="0.457673 -0.382222 0.786105" quat="0.723006 0.0771821 -0.0643725 0.683492" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0968248 0.0347041 0.001" pos="0.00450646 -0.332124 0.737826" quat="0.765107 0.0175511 -0.638517 0.081236" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0779395 0.0344536 0.001" pos="-0.248341 -0.524097 0.634908" quat="0.393548 0.176474 0.0164762 -0.902056" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.117099 0.05 0.001" pos="-0.0513457 -0.959369 0.577179" quat="0.472909 -0.254501 -0.55419 -0.635971" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100876 0.0389461 0.001" pos="0.540652 -0.583544 0.74912" quat="0.905043 -0.234279 0.156893 -0.318426" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0814205 0.0335592 0.001" pos="-0.0997374 -0.953348 0.36241" quat="0.0684299 0.52561 -0.216641 -0.819828" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.106906 0.0324727 0.001" pos="-0.00768122 -0.99466 0.368518" quat="0.731698 0.372779 0.118782 -0.558161" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0636698 0.0198238 0.001" pos="-0.15864 -0.630255 0.559907" quat="0.00975297 -0.22771 -0.262634 0.937591" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0652935 0.0214218 0.001" pos="0.0543271 -0.923856 0.563824" quat="0.824469 0.156512 -0.532019 0.112739" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0897473 0.0326213 0.001" pos="-0.0385099 -0.606054 0.680524" quat="0.853586 0.142512 -0.42818 0.260276" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.102449 0.0395863 0.001" pos="0.488392 -0.612113 0.8074" quat="0.721572 0.35473 -0.445346 -0.393912" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.041249 0.015 0.001" pos="0.369261 -0.372992 0.667725" quat="0.876162 -0.463436 -0.0308777 0.128894" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0770938 0.0255983 0.001" pos="-0.0184638 -0.951108 0.388944" quat="0.577823 0.232904 0.338182 -0.705344" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0853296 0.0314444 0.001" pos="-0.190708 -0.541054 0.734029" quat="0.710019 -0.215605 -0.215573 -0.634757" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0687035 0.0296579 0.001" pos="0.331597 -0.462855 0.730264" quat="0.705296 -0.0642582 -0.386269 -0.590953" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0595116 0.0202987 0.001" pos="0.00222543 -0.953779 0.404117" quat="0.693224 0.104789 0.466756 -0.539072" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0606532 0.0241289 0.001" pos="-0.200705 -0.416057 0.687384" quat="0.283736 -0.312285 -0.418588 -0.804212" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0825056 0.0362928 0.001" pos="0.393627 -0.331115 0.651102" quat="0.947527 -0.0309135 0.119625 0.294834" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.110683 0.0412139 0.001" pos="-0.217059 -0.646173 0.563549" quat="0.0793018 0.165079 0.196329 -0.963284" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0903826 0.0378252 0.001" pos="0.409401 -0.513795 0.860067" quat="0.124579 -0.52247 -0.147565 -0.8305" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.110915 0.0377529 0.001" pos="0.427183 -0.4032 0.647452" quat="0.739642 -0.342363 -0.101672 0.570422" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0979069 0.0364084 0.001" pos="-0.0248786 -0.837951 0.617706" quat="0.384708 -0.0510837 -0.38681 -0.836522" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0868012 0.0324457 0.001" pos="-0.0303247 -0.968872 0.390409" quat="0.577335 0.0459115 0.539163 -0.611457" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0502882 0.0181306 0.001" pos="-0.148091 -0.36366 0.703464" quat="0.784819 0.0708984 -0.569333 0.234292" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.12108 0.05 0.001" pos="-0.0702302 -0.252415 0.663217" quat="0.430371 -0.0411765 -0.322226 0.842173" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0911975 0.0378228 0.001" pos="-0.186162 -0.384236 0.746769" quat="-0.016372 -0.628372 0.0340112 -0.776996" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.101916 0.0416392 0.001" pos="0.29928 -0.293969 0.667516" quat="0.919011 -0.0137375 0.185613 0.347531" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0996238 0.0341105 0.001" pos="-0.0491163 -0.690192 0.678719" quat="0.334617 0.226346 -0.153947 0.90172" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.059541 0.0187376 0.001" pos="0.388191 -0.45131 0.689164" quat="0.871376 -0.133113 -0.140622 -0.450789" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.112325 0.0452171 0.001" pos="-0.152473 -0.488485 0.783774" quat="0.792278 -0.142323 -0.540445 -0.244865" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0932548 0.030247 0.001" pos="-0.0508804 -0.987614 0.40401" quat="0.326456 0.370273 -0.109557 -0.862741" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0471025 0.015 0.001" pos="0.058291 -0.709511 0.654106" quat="0.690752 0.51576 -0.0298945 0.505924" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0511891 0.0202587 0.001" pos="0.262639 -0.380449 0.715214" quat="0.196251 0.237817 -0.53946 0.783525" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0760023 0.0269038 0.001" pos="-0.0517411 -0.975517 0.510613" quat="0.308404 -0.0481618 -0.212812 -0.925893" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.056647 0.02476 0.001" pos="-0.218305 -0.397864 0.686913" quat="0.275658 -0.210331 -0.514616 -0.784183" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.103533 0.0456923 0.001" pos="-0.0473013 -0.257533 0.707968" quat="0.404985 0.108542 -0.330481 0.84557" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0672891 0.0224338 0.001" pos="0.000542154 -0.952345 0.462443" quat="0.770062 -0.390957 0.056211 -0.500996" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.11909 0.0400484 0.001" pos="-0.135796 -0.276568 0.632285" quat="0.213085 -0.0726066 -0.140984 0.964078" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0771747 0.0235689 0.001" pos="0.0974571 -0.307388 0.601822" quat="0.945639 -0.072081 0.242323 0.204574" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.103478 0.0398559 0.001" pos="0.407447 -0.440557 0.831637" quat="0.301971 0.493449 -0.0237412 0.815327" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0550327 0.0245851 0.001" pos="-0.0763245 -0.873621 0.385835" quat="0.011 0.384289 -0.241485 -0.891003" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0795297 0.0310588 0.001" pos="0.418574 -0.453832 0.636447" quat="0.735801 -0.567485 0.326601 -0.172883" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.06339 0.0283839 0.001" pos="-0.0600702 -0.949057 0.448889" quat="0.260851 -0.164487 0.693206 -0.651434" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0739244 0.0273161 0.001" pos="-0.269868 -0.412245 0.646346" quat="0.231563 -0.24163 -0.23558 0.912412" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.107752 0.047497 0.001" pos="-0.154862 -0.733535 0.665014" quat="0.277607 -0.178643 0.242906 -0.91215" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.123913 0.0481855 0.001" pos="0.527561 -0.486506 0.841291" quat="0.783214 0.0151872 -0.62043 0.0375687" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.11194 0.0411958 0.001" pos="0.137005 -0.745485 0.678634" quat="0.889814 -0.10207 -0.430375 0.112208" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.111301 0.0378393 0.001" pos="0.143841 -0.365087 0.681487" quat="0.983994 0.0453544 -0.137801 -0.10349" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0552733 0.0242447 0.001" pos="-0.0593034 -0.747225 0.598073" quat="0.0206866 0.0244772 -0.136265 0.990154" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0720003 0.0307587 0.001" pos="-0.0418179 -0.800682 0.617686" quat="0.299973 -0.0913352 0.208905 -0.926301" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0647163 0.0289425 0.001" pos="0.0348989 -0.313406 0.694954" quat="0.902994 -0.00937277 -0.415187 0.110154" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0522103 0.0211165 0.001" pos="-0.077986 -0.910856 0.489949" quat="0.00254416 -0.47953 0.338044 -0.809797" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0938207 0.0395016 0.001" pos="0.156995 -0.792888 0.544999" quat="0.962357 -0.207767 0.161566 -0.0678138" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0726239 0.0261901 0.001" pos="0.0451414 -0.271613 0.595131" quat="0.745057 -0.249357 0.208527 0.582432" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0853715 0.0354634 0.001" pos="0.547348 -0.468211 0.627075" quat="0.852926 0.278285 0.441547 0.0105238" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0967753 0.0425029 0.001" pos="0.469117 -0.400139 0.764765" quat="0.704531 -0.315419 -0.298187 0.561454" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.122811 0.0387653 0.001" pos="-0.0834785 -0.315174 0.754358" quat="0.263079 0.428739 -0.359113 0.786136" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.103166 0.0445821 0.001" pos="0.412262 -0.513195 0.841702" quat="0.264358 -0.562888 -0.242148 -0.744739" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.113474 0.0449662 0.001" pos="-0.151491 -0.745162 0.650523" quat="0.355963 -0.102839 0.000261358 -0.928824" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0626219 0.0248878 0.001" pos="-0.00810248 -0.272145 0.628726" quat="0.546106 -0.0379264 0.142667 0.824607" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0777374 0.0306625 0.001" pos="-0.146702 -0.921916 0.452947" quat="0.0315246 -0.0623125 0.0697163 -0.99512" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0977435 0.0311149 0.001" pos="0.00359476 -0.981034 0.400948" quat="0.671116 0.0446291 0.436784 -0.597353" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0601016 0.0210852 0.001" pos="0.47741 -0.421776 0.729689" quat="0.785725 -0.14648 0.00843674 0.600924" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0937629 0.029756 0.001" pos="0.4505 -0.386566 0.767745" quat="0.669667 0.153917 0.00333099 0.726529" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.118147 0.0363753 0.001" pos="-0.305146 -0.410943 0.568905" quat="-0.0822899 0.278805 -0.418881 -0.860253" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0894038 0.0393773 0.001" pos="0.10239 -0.962438 0.481641" quat="0.938432 -0.289802 -0.00881781 -0.187837" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.110512 0.0374887 0.001" pos="-0.217088 -0.611597 0.56078" quat="0.0721029 -0.224341 -0.0537856 0.97035" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.102355 0.0427952 0.001" pos="0.084164 -0.91616 0.584926" quat="0.877913 0.0532449 -0.474044 0.0414307" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.106469 0.0377815 0.001" pos="-0.0774972 -0.271609 0.556442" quat="0.484319 -0.0740909 0.472751 0.732429" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.122454 0.0437014 0.001" pos="-0.0741047 -0.989059 0.324635" quat="0.545475 0.376881 0.319096 -0.677197" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0919355 0.0326855 0.001" pos="-0.00269897 -0.978769 0.407808" quat="0.600238 0.2417 0.221236 -0.729623" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0482166 0.0214083 0.001" pos="0.508506 -0.534178 0.746022" quat="0.964549 -0.0301927 0.159981 -0.2077" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.081693 0.0296879 0.001" pos="0.232557 -0.351612 0.711537" quat="0.12298 0.231409 0.239972 0.93474" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0945044 0.0357921 0.001" pos="0.430566 -0.374494 0.587285" quat="0.897492 0.165175 0.408574 0.0170968" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0671321 0.0263439 0.001" pos="-0.0698178 -0.298126 0.589732" quat="0.336328 -0.224088 0.0641657 0.912442" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0898968 0.033067 0.001" pos="0.402185 -0.472122 0.707416" quat="0.831127 -0.270915 -0.106663 -0.473768" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.106407 0.0358323 0.001" pos="0.114708 -0.909448 0.552938" quat="0.948839 0.0250968 -0.314758 0.00120606" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.107243 0.0439823 0.001" pos="-0.0801851 -0.982815 0.545382" quat="0.408896 -0.489896 -0.115657 -0.761203" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0867486 0.0383889 0.001" pos="0.335872 -0.292995 0.637314" quat="0.705983 -0.318903 -0.0334347 0.631483" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0528133 0.0210522 0.001" pos="-0.0543673 -0.753563 0.584627" quat="0.0529558 0.0275475 -0.232176 -0.97084" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.116102 0.0352473 0.001" pos="-0.043683 -0.837825 0.61382" quat="0.387962 -0.0110505 -0.458556 -0.799431" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0803441 0.0294234 0.001" pos="-0.204586 -0.338738 0.574991" quat="0.492196 -0.35152 0.0549197 0.794456" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0652078 0.0200317 0.001" pos="0.547975 -0.549227 0.738083" quat="0.841712 -0.279123 -0.0666148 -0.457355" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0431975 0.015 0.001" pos="0.46121 -0.451 0.772391" quat="0.734223 -0.151783 -0.218655 0.624554" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0465535 0.0173263 0.001" pos="0.506885 -0.432457 0.705349" quat="0.774858 0.0722579 0.0574465 0.625359" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0589693 0.0219321 0.001" pos="-0.0990329 -0.924921 0.492255" quat="0.157217 -0.379297 -0.031778 -0.911267" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0752992 0.025949 0.001" pos="-0.0159044 -0.258187 0.590496" quat="0.563049 -0.425872 0.0180894 0.708012" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.123782 0.0476168 0.001" pos="0.550049 -0.603131 0.736702" quat="0.837232 0.308454 -0.304168 -0.333736" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0714466 0.0237406 0.001" pos="0.0551464 -0.32974 0.589722" quat="0.944649 0.0089858 0.123987 0.303619" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.0576408 0.0206034 0.001" pos="0.493064 -0.550555 0.767882" quat="0.842183 -0.204938 -0.0760191 -0.492898" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.109132 0.0490129 0.001" pos="0.117115 -0.979107 0.435196" quat="0.909125 -0.248627 0.284412 -0.175461" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0515336 0.0196415 0.001" pos="0.346283 -0.449878 0.724794" quat="0.636481 -0.393926 -0.0168965 -0.662894" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.0901857 0.0324908 0.001" pos="0.54955 -0.517032 0.62592" quat="0.912059 0.150784 0.346891 -0.158367" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.106939 0.0352733 0.001" pos="0.445072 -0.392247 0.780416" quat="0.695383 -0.16251 -0.316468 0.624404" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0652408 0.0259932 0.001" pos="0.366359 -0.332964 0.651142" quat="0.848881 -0.186386 0.0258418 0.493958" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.128002 -0.321371 0.3" quat="0.946128 0 0 -0.323793" material="board"/>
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
    <body name="avocado" pos="-0.0180016 -0.361371 0.557758" quat="0.989759 0.129292 -0.0605015 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0215973 0.0215973 0.0250018" pos="0 0 -0.00629569" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016018 0.016018 0.0230182" pos="0 0 0.00827927" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0292975 0.00185529 0.000274524 0.0586895" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00185529 0.000274524 0.0586895 0.00742116 0.0010981 0.0880815" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00742116 0.0010981 0.0880815 0.0166976 0.00247072 0.117474" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0569478 -0.0743299 0.521164" xyaxes="-0.9758 -0.218664 0 -0.0245672 0.109632 0.993669" fovy="69.4"/>
  </worldbody>
</mujoco>
