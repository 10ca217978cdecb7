<mujoco model="hard-v1-067">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.278346" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.278346 0.0914801 -0.538913 0.486535" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0914801 -0.538913 0.486535 0.143633 -0.452927 0.629084" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.143633 -0.452927 0.629084 0.202652 -0.359615 0.709815" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.143633 -0.452927 0.629084 0.225504 -0.408574 0.701603" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.143633 -0.452927 0.629084 0.129424 -0.42336 0.747157" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0914801 -0.538913 0.486535 0.214597 -0.492255 0.563879" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.214597 -0.492255 0.563879 0.265567 -0.464864 0.668898" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.214597 -0.492255 0.563879 0.276205 -0.49454 0.65835" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.214597 -0.492255 0.563879 0.260187 -0.465105 0.642532" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0914801 -0.538913 0.486535 0.187224 -0.599385 0.591715" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.187224 -0.599385 0.591715 0.25946 -0.589949 0.679878" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.187224 -0.599385 0.591715 0.228527 -0.653774 0.672373" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.278346 -0.0101333 -0.422487 0.438369" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.0101333 -0.422487 0.438369 -0.0542344 -0.389829 0.547626" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0542344 -0.389829 0.547626 -0.112624 -0.365912 0.610381" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0542344 -0.389829 0.547626 -0.108949 -0.367332 0.597058" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.0542344 -0.389829 0.547626 -0.083331 -0.398009 0.617592" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.0101333 -0.422487 0.438369 0.0287847 -0.340489 0.528019" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0287847 -0.340489 0.528019 0.0735387 -0.275988 0.552076" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0287847 -0.340489 0.528019 0.0857543 -0.27714 0.550996" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="-0.0101333 -0.422487 0.438369 0.00202264 -0.310632 0.516824" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.00202264 -0.310632 0.516824 -0.0019978 -0.270215 0.575092" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.00202264 -0.310632 0.516824 0.0293724 -0.269351 0.551073" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.00202264 -0.310632 0.516824 0.0239371 -0.270447 0.578596" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.278346 -0.0821499 -0.606503 0.463709" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.0069282" fromto="-0.0821499 -0.606503 0.463709 -0.203015 -0.719836 0.533426" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.203015 -0.719836 0.533426 -0.243943 -0.7749 0.628125" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.203015 -0.719836 0.533426 -0.262278 -0.826082 0.601693" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.0069282" fromto="-0.0821499 -0.606503 0.463709 -0.116848 -0.605096 0.613131" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.116848 -0.605096 0.613131 -0.0946857 -0.626164 0.728502" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.116848 -0.605096 0.613131 -0.139186 -0.555888 0.709884" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.116848 -0.605096 0.613131 -0.147274 -0.561972 0.69978" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0821499 -0.606503 0.463709 -0.222938 -0.58861 0.578167" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.222938 -0.58861 0.578167 -0.288286 -0.517197 0.673433" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.222938 -0.58861 0.578167 -0.332482 -0.634458 0.652245" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.134376 -0.433665 0.706008 0.0313206 -0.401219 0.685481" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105466 0.0430847 0.001" pos="-0.315004 -0.690147 0.656099" quat="0.346974 0.1961 -0.129669 0.907932" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0700893 0.0291124 0.001" pos="0.0251991 -0.265159 0.478986" quat="0.65642 -0.106349 0.36329 0.65255" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0889324 0.030864 0.001" pos="0.29514 -0.594704 0.725995" quat="0.877109 0.226149 -0.197449 0.3749" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.112148 0.0483526 0.001" pos="0.203474 -0.609752 0.792306" quat="0.289181 -0.442961 -0.333606 -0.780299" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.115974 0.037854 0.001" pos="0.195125 -0.552183 0.721052" quat="0.475719 -0.285828 -0.281319 -0.78285" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.113039 0.0462089 0.001" pos="0.34276 -0.686695 0.670112" quat="0.903959 0.090281 0.000443274 -0.417981" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0695947 0.02246 0.001" pos="-0.234182 -0.899707 0.570933" quat="0.79844 0.168985 0.107538 -0.567779" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0473432 0.0197101 0.001" pos="-0.347462 -0.655089 0.597661" quat="0.375654 0.231093 0.314646 -0.840523" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.109565 0.0429562 0.001" pos="0.329396 -0.394567 0.58985" quat="0.903796 -0.189306 0.0514596 0.380351" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0854102 0.02965 0.001" pos="-0.0838464 -0.606805 0.770594" quat="0.850459 -0.195268 -0.349124 -0.341616" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0605959 0.0228797 0.001" pos="0.0661483 -0.21412 0.551024" quat="0.867469 -0.163362 0.124921 0.452996" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0952214 0.0305505 0.001" pos="0.00782024 -0.621654 0.694888" quat="0.993751 0.107979 -0.0267165 -0.00922404" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0864052 0.0387688 0.001" pos="0.351452 -0.44332 0.62597" quat="0.978008 0.104402 0.136504 0.118182" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119881 0.0368007 0.001" pos="-0.261951 -0.899221 0.58335" quat="0.550163 0.349624 -0.198465 -0.731912" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0674143 0.0299617 0.001" pos="0.0991012 -0.293889 0.574229" quat="0.888207 0.447076 -0.0963195 -0.0439672" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0556412 0.0201243 0.001" pos="0.3153 -0.493296 0.613737" quat="0.915183 -0.368097 0.113855 -0.118246" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.081238 0.0348185 0.001" pos="-0.343313 -0.705321 0.596227" quat="0.403446 0.401724 -0.256706 -0.780994" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0793855 0.0328144 0.001" pos="0.195642 -0.325787 0.693953" quat="0.651795 0.141245 0.0827004 0.740523" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0830638 0.032292 0.001" pos="0.242698 -0.425353 0.717688" quat="0.501715 0.292679 -0.162914 0.797546" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0982954 0.0371034 0.001" pos="-0.170539 -0.457262 0.625889" quat="0.450641 0.0114908 -0.271817 -0.850239" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0431252 0.0169915 0.001" pos="0.172715 -0.44027 0.7077" quat="0.753479 -0.184101 -0.553938 -0.30254" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0669869 0.0267911 0.001" pos="0.222907 -0.49948 0.729756" quat="0.343826 -0.348738 -0.22511 -0.842313" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.102862 0.0319071 0.001" pos="-0.36414 -0.793286 0.579939" quat="0.0208216 -0.0111374 0.182115 0.982994" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0581781 0.0230792 0.001" pos="0.0918284 -0.297108 0.561123" quat="0.957736 -0.225965 -0.0897983 -0.153683" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0946978 0.0381001 0.001" pos="-0.191267 -0.808213 0.663255" quat="0.80443 -0.207066 -0.459196 -0.314888" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120234 0.040254 0.001" pos="0.198576 -0.397581 0.830262" quat="0.673734 -0.255384 -0.596236 -0.354067" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.12421 0.0409212 0.001" pos="-0.0476784 -0.589685 0.786562" quat="0.84993 0.345855 -0.39156 0.0684406" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.112526 0.035206 0.001" pos="-0.362631 -0.861555 0.534422" quat="0.277128 0.145224 0.489148 -0.814153" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0910114 0.0372139 0.001" pos="0.12327 -0.297164 0.53139" quat="0.924845 0.376238 0.00462832 -0.0555448" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0538873 0.0217376 0.001" pos="0.165125 -0.343095 0.641641" quat="0.637148 -0.173183 0.128222 0.740006" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0873924 0.027268 0.001" pos="0.0468915 -0.375969 0.717144" quat="0.279726 -0.0227304 -0.0948335 0.955114" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0902226 0.029671 0.001" pos="0.178964 -0.413925 0.668196" quat="0.413071 0.172653 -0.304686 0.840672" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.107953 0.0425493 0.001" pos="0.297259 -0.735088 0.614527" quat="0.800144 -0.389169 0.384153 -0.246463" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.120597 0.0479325 0.001" pos="-0.17716 -0.661892 0.773395" quat="0.401515 -0.421917 0.045772 -0.811589" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.109515 0.0366136 0.001" pos="0.318595 -0.57767 0.668352" quat="0.747509 -0.614302 -0.239413 0.0809009" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0838109 0.0309669 0.001" pos="0.320029 -0.620341 0.688898" quat="0.95658 -0.219029 -0.121538 0.149028" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.100415 0.035683 0.001" pos="-0.153451 -0.808052 0.687449" quat="0.938631 -0.00810101 -0.299288 -0.171269" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.06885 0.0244682 0.001" pos="0.338808 -0.44035 0.645119" quat="0.815006 0.457241 0.242816 0.260262" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.10758 0.0430417 0.001" pos="0.346334 -0.548686 0.649646" quat="0.930258 -0.157178 0.00611843 -0.331478" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.104815 0.0326903 0.001" pos="0.219445 -0.353057 0.716019" quat="0.915332 0.109696 -0.0461732 0.384709" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0691346 0.0215917 0.001" pos="0.277697 -0.467342 0.731619" quat="0.899183 0.040529 -0.215446 -0.378695" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0991556 0.0432444 0.001" pos="-0.18828 -0.869543 0.616104" quat="0.823168 0.199134 -0.135069 -0.514293" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.122272 0.05 0.001" pos="-0.371661 -0.532697 0.716789" quat="0.219331 0.47298 0.34637 0.779879" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0779782 0.0334385 0.001" pos="-0.251501 -0.903867 0.55191" quat="0.735825 0.128518 0.256705 -0.613309" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.114611 0.0457693 0.001" pos="0.198985 -0.287438 0.700543" quat="0.628983 -0.233428 -0.31623 0.670739" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0711905 0.0308766 0.001" pos="0.264486 -0.366782 0.641841" quat="0.688919 -0.572777 0.0367674 0.44268" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.11587 0.0471923 0.001" pos="-0.31049 -0.696961 0.764465" quat="0.761839 -0.0152813 -0.559236 -0.326531" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.091947 0.0372321 0.001" pos="-0.192195 -0.382148 0.547407" quat="0.143177 0.163067 0.482703 -0.848474" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100303 0.0304972 0.001" pos="-0.379931 -0.623837 0.551989" quat="0.000368044 0.328796 -0.0958155 -0.939528" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104211 0.0425618 0.001" pos="-0.269285 -0.8853 0.590963" quat="0.625336 -0.0516168 0.308273 -0.715024" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.118464 0.0364141 0.001" pos="-0.341542 -0.767594 0.649958" quat="0.681225 -0.0446034 0.0602597 -0.728225" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0457143 0.0181292 0.001" pos="0.182213 -0.436796 0.77397" quat="0.919197 -0.299691 -0.181672 -0.179601" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0497447 0.0155886 0.001" pos="-0.380292 -0.647719 0.610649" quat="0.123993 0.339712 0.0385421 -0.931524" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0533809 0.0161451 0.001" pos="-0.385714 -0.640091 0.609694" quat="0.24117 0.229358 0.59211 -0.733919" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0639614 0.0255277 0.001" pos="0.230492 -0.606531 0.731829" quat="0.681574 0.264147 -0.401087 0.552098" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0926001 0.0278916 0.001" pos="-0.130181 -0.656089 0.736562" quat="0.568826 -0.404085 -0.137243 -0.703076" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.049594 0.0180047 0.001" pos="-0.309765 -0.791209 0.602911" quat="0.0963857 0.122641 -0.146736 0.9768" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0570418 0.0226001 0.001" pos="-0.295932 -0.755851 0.591513" quat="0.0906945 0.189746 0.00211245 0.977633" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0589356 0.0232405 0.001" pos="0.216491 -0.389592 0.616884" quat="0.825006 -0.315917 0.159151 0.440717" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0918463 0.0276518 0.001" pos="0.0418433 -0.225772 0.478415" quat="0.657093 -0.135026 0.280378 0.686575" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0564414 0.0199107 0.001" pos="0.0951439 -0.288622 0.571238" quat="0.979904 0.0102987 -0.145453 -0.136107" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0602082 0.024323 0.001" pos="-0.205533 -0.584071 0.712371" quat="0.118696 -0.141586 0.1202 -0.975406" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0626311 0.0204287 0.001" pos="0.232607 -0.519905 0.716575" quat="0.286316 -0.378657 -0.213572 -0.853832" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0436626 0.0152736 0.001" pos="0.240548 -0.550506 0.718967" quat="0.528595 0.243701 -0.277983 0.764148" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0903769 0.0282821 0.001" pos="0.250428 -0.45788 0.699331" quat="0.945825 0.165098 -0.251099 -0.122906" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.102807 0.0331182 0.001" pos="-0.14824 -0.304103 0.613091" quat="0.402054 0.174228 0.229689 0.869046" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0826601 0.0350398 0.001" pos="-0.132157 -0.461582 0.688233" quat="0.722125 -0.108152 0.0343502 0.682392" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124625 0.0444798 0.001" pos="-0.345234 -0.777924 0.68799" quat="0.172932 0.364565 -0.152231 0.902226" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0630735 0.0240432 0.001" pos="-0.279323 -0.671016 0.571777" quat="0.350523 0.474848 -0.416195 -0.69169" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0602007 0.0239726 0.001" pos="-0.38841 -0.584218 0.653998" quat="0.315521 0.169065 0.412039 0.837907" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0686631 0.0225208 0.001" pos="-0.171412 -0.383762 0.558584" quat="0.0748641 0.200879 0.0420441 -0.975846" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0409702 0.015 0.001" pos="-0.361918 -0.652584 0.611043" quat="0.28415 0.295062 0.208317 -0.888145" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0814736 0.031356 0.001" pos="-0.0216811 -0.197205 0.544625" quat="0.55309 0.00728476 0.113158 0.825369" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0539922 0.019174 0.001" pos="-0.143395 -0.396542 0.54636" quat="0.238454 0.0465697 0.680977 -0.690826" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.113513 0.05 0.001" pos="0.0256345 -0.629365 0.693803" quat="0.895648 -0.442427 1.303e-05 -0.0455267" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.116357 0.05 0.001" pos="-0.198576 -0.449081 0.587905" quat="0.178105 0.128333 -0.226647 -0.948915" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0534625 0.0213709 0.001" pos="0.217151 -0.431034 0.683448" quat="0.337708 0.267673 -0.184753 0.883272" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.111213 0.0424117 0.001" pos="0.332796 -0.593763 0.694655" quat="0.954061 0.157247 -0.0985634 0.235214" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.118719 0.0412497 0.001" pos="0.149356 -0.307878 0.595799" quat="0.93521 0.272071 -0.206187 -0.0940569" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0668573 0.0296735 0.001" pos="-0.262511 -0.559475 0.728638" quat="0.747574 -0.0895631 -0.593586 -0.284194" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.121766 0.05 0.001" pos="0.241009 -0.469712 0.822958" quat="0.593663 -0.451936 -0.291674 -0.598535" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.11857 0.05 0.001" pos="-0.182231 -0.460538 0.559668" quat="0.304604 0.0833049 -0.126898 -0.940305" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.112975 0.0393621 0.001" pos="0.338856 -0.37685 0.597598" quat="0.89234 0.152896 0.233737 0.354569" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.111153 0.0383112 0.001" pos="0.375912 -0.412798 0.636842" quat="0.912813 -0.322676 0.0526891 0.244696" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0592173 0.0179129 0.001" pos="0.0598346 -0.208108 0.557719" quat="0.566193 -0.0800981 -0.193902 0.797127" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.105795 0.0329649 0.001" pos="0.164794 -0.288281 0.485828" quat="0.966124 0.0483676 0.252616 0.0212209" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.078751 0.0304637 0.001" pos="-0.0700286 -0.543253 0.764656" quat="0.778379 0.16009 -0.12557 0.59391" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0684663 0.0238548 0.001" pos="0.235897 -0.652211 0.721731" quat="0.471625 -0.453502 0.0162085 -0.756071" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0882098 0.0308725 0.001" pos="0.237683 -0.493756 0.738581" quat="0.776606 -0.323227 -0.189335 -0.506517" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.121986 0.0488836 0.001" pos="-0.216291 -0.945326 0.552386" quat="0.808638 0.118147 0.14091 -0.558829" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.115058 0.047093 0.001" pos="-0.267897 -0.51992 0.675347" quat="0.0834515 -0.171203 -0.546926 0.815228" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0969048 0.0421043 0.001" pos="0.179495 -0.29851 0.608256" quat="0.898679 0.333495 -0.28488 -0.000528645" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0868682 0.0324195 0.001" pos="-0.151976 -0.312804 0.537252" quat="0.352744 -0.234173 0.0276875 0.905521" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.117523 0.0496329 0.001" pos="0.314613 -0.358564 0.616353" quat="0.822026 -0.252715 -0.0516276 0.507684" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0680528 0.027953 0.001" pos="0.0913931 -0.236615 0.506581" quat="0.843342 0.402685 0.349508 0.0668033" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0987938 0.0346009 0.001" pos="0.275802 -0.571255 0.721093" quat="0.8255 0.273001 -0.228672 0.43787" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0735047 0.0224349 0.001" pos="0.201784 -0.445701 0.767102" quat="0.546969 -0.43564 -0.408254 -0.586832" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0972474 0.0352904 0.001" pos="-0.00953716 -0.558658 0.726849" quat="0.945678 0.0799978 -0.0844298 0.303586" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0667478 0.0203337 0.001" pos="-0.134609 -0.298265 0.565873" quat="0.527966 -0.189887 0.0152607 0.827625" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0487045 0.0196497 0.001" pos="0.218151 -0.443487 0.647358" quat="0.942443 -0.326677 0.003064 -0.0712241" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.071659 0.0322188 0.001" pos="-0.121962 -0.549371 0.746047" quat="0.60672 0.0415001 -0.351636 0.711703" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0754745 0.0312809 0.001" pos="-0.160616 -0.475062 0.678467" quat="0.652737 -0.0142445 0.164311 0.739414" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0727728 0.022318 0.001" pos="0.238522 -0.396392 0.582873" quat="0.68735 -0.282055 -0.207052 0.636493" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0492018 0.0188837 0.001" pos="-0.0597043 -0.573757 0.690912" quat="0.914309 -0.128918 -0.183676 0.337169" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.107885 0.0485468 0.001" pos="0.337195 -0.604562 0.701872" quat="0.952632 -0.186136 -0.160919 0.178749" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0700599 0.026312 0.001" pos="0.23466 -0.63594 0.746998" quat="0.328707 -0.496157 0.0125488 -0.803506" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0858451 0.0285346 0.001" pos="0.249814 -0.369716 0.656853" quat="0.646588 0.227649 0.187124 0.703622" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0867372 0.0283522 0.001" pos="-0.0469014 -0.485963 0.653475" quat="0.820698 0.0741144 -0.26032 -0.503186" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0580718 0.0182163 0.001" pos="-0.281083 -0.446543 0.656241" quat="0.730231 0.126682 0.26789 0.615589" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.124281 0.0389068 0.001" pos="0.166396 -0.234893 0.662221" quat="0.610932 0.0369924 0.312976 0.72625" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0935369 0.0295234 0.001" pos="-0.306194 -0.575363 0.760562" quat="0.559696 -0.302421 -0.391068 -0.665092" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0546746 0.0164158 0.001" pos="0.253898 -0.546373 0.699219" quat="0.494676 -0.308568 -0.0891656 -0.807546" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.116198 0.05 0.001" pos="0.115964 -0.206501 0.475242" quat="0.785793 0.46135 0.406483 0.0667629" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0781192 0.0264184 0.001" pos="0.0657484 -0.358744 0.736251" quat="0.316864 0.227698 0.557827 0.732516" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.11303 0.05 0.001" pos="0.192032 -0.318024 0.514232" quat="0.986668 0.0611485 0.113967 -0.0987829" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.112635 0.0421971 0.001" pos="0.174744 -0.400033 0.703773" quat="0.228041 0.374147 0.188086 0.878997" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.118224 0.0466725 0.001" pos="0.165005 -0.389911 0.689328" quat="0.311946 0.320342 0.149042 0.881962" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0444154 0.0173377 0.001" pos="0.241949 -0.598041 0.680592" quat="0.860673 -0.002843 -0.371514 0.348153" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.122569 0.044454 0.001" pos="-0.319408 -0.878603 0.578363" quat="0.419414 0.223186 -0.0366215 -0.879169" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0712496 0.0214127 0.001" pos="0.271767 -0.508273 0.674256" quat="0.778383 0.155809 0.0705677 0.604039" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0459513 0.019836 0.001" pos="-0.0226379 -0.240823 0.52162" quat="0.463626 -0.310601 -0.196152 0.806289" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0979642 0.0349766 0.001" pos="-0.0724065 -0.302235 0.681147" quat="0.798868 0.140348 -0.394379 0.431946" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0991052 0.0304872 0.001" pos="-0.310597 -0.606548 0.723067" quat="0.390061 -0.388561 -0.102732 -0.828444" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0656853 0.0275126 0.001" pos="0.13971 -0.300797 0.573008" quat="0.919016 0.351558 -0.178193 -0.00796613" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0994074 0.0345838 0.001" pos="0.0742927 -0.200561 0.475078" quat="0.841151 -0.0892689 0.32108 0.425915" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.114566 0.05 0.001" pos="0.227745 -0.34304 0.649491" quat="0.629541 0.0414513 -0.0553856 0.773881" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0882452 0.0377481 0.001" pos="-0.182448 -0.871441 0.572207" quat="0.876118 0.0981705 -0.0335926 -0.470798" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.100931 0.0401222 0.001" pos="0.265622 -0.485518 0.775274" quat="0.796888 -0.231178 -0.274985 -0.485705" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0754196 0.0241675 0.001" pos="-0.089635 -0.480256 0.710311" quat="0.701199 0.531343 0.284972 0.380508" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.112922 0.0489218 0.001" pos="0.148466 -0.274214 0.448448" quat="0.878639 -0.224227 0.368517 0.204724" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0868153 0.0381464 0.001" pos="-0.220637 -0.493983 0.738301" quat="0.883355 0.120846 -0.390887 0.228664" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0849287 0.027128 0.001" pos="0.0660545 -0.198296 0.529053" quat="0.853999 0.0603636 0.248934 0.45285" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0920289 0.0300383 0.001" pos="-0.216885 -0.874584 0.608374" quat="0.778167 0.0900003 0.00874771 -0.621514" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0553443 0.0221591 0.001" pos="0.0416151 -0.238024 0.526245" quat="0.596161 -0.0184966 0.156015 0.787344" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0920598 0.0327636 0.001" pos="0.271928 -0.595526 0.68186" quat="0.713857 -0.0659352 -0.164077 -0.677598" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.115033 0.0407512 0.001" pos="0.362491 -0.663391 0.649887" quat="0.871171 -0.370449 0.228839 -0.22685" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0426385 0.0172805 0.001" pos="0.28615 -0.416219 0.650542" quat="0.839714 0.113412 0.161231 0.505987" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0721486 0.0309706 0.001" pos="0.173281 -0.351245 0.791436" quat="0.205921 0.537663 -0.213013 0.789392" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0638315 0.0215313 0.001" pos="0.0647991 -0.268989 0.475856" quat="0.762847 -0.113529 0.435213 0.464504" material="leaf"/>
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
    <body name="avocado" pos="0.0250615 -0.38065 0.551296" quat="0.99994 0.00596461 -0.00920597 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0216596 0.0216596 0.0348864" pos="0 0 -0.00360126" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0190569 0.0190569 0.0337518" pos="0 0 0.00473591" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0364877 0.000970081 -0.00210756 0.0690858" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000970081 -0.00210756 0.0690858 0.00388032 -0.00843023 0.101684" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00388032 -0.00843023 0.101684 0.00873073 -0.018968 0.134282" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.000496915 -0.0577252 0.59852" xyaxes="-0.997119 -0.0758499 0 0.0109444 -0.143875 0.989535" fovy="69.4"/>
  </worldbody>
</mujoco>
