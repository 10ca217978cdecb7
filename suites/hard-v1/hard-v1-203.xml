<mujoco model="hard-v1-203">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.336586" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.336586 -0.154261 -0.494736 0.582094" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.154261 -0.494736 0.582094 -0.247262 -0.567456 0.764306" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.247262 -0.567456 0.764306 -0.295633 -0.639811 0.865655" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.247262 -0.567456 0.764306 -0.292479 -0.54556 0.916637" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.154261 -0.494736 0.582094 -0.338446 -0.413934 0.657301" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.336586 0.00238337 -0.597996 0.472769" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00848528" fromto="0.00238337 -0.597996 0.472769 0.0837464 -0.615782 0.558197" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0837464 -0.615782 0.558197 0.105242 -0.615607 0.628036" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.006" fromto="0.0837464 -0.615782 0.558197 0.163704 -0.586847 0.578735" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.00238337 -0.597996 0.472769 -0.0235252 -0.672771 0.535998" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0235252 -0.672771 0.535998 -0.0610857 -0.740125 0.559109" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0235252 -0.672771 0.535998 -0.0536776 -0.728693 0.557311" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="-0.0235252 -0.672771 0.535998 -0.0714781 -0.72698 0.554993" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.336586 0.14504 -0.63515 0.578185" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="0.14504 -0.63515 0.578185 0.2625 -0.759346 0.675148" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.2625 -0.759346 0.675148 0.372227 -0.832312 0.687509" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.2625 -0.759346 0.675148 0.308389 -0.789194 0.789345" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.14504 -0.63515 0.578185 0.353442 -0.654038 0.662335" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.353442 -0.654038 0.662335 0.463117 -0.672526 0.775585" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.353442 -0.654038 0.662335 0.448653 -0.624027 0.807694" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.353442 -0.654038 0.662335 0.49972 -0.662418 0.671725" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.14504 -0.63515 0.578185 0.327764 -0.601872 0.723668" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.327764 -0.601872 0.723668 0.425335 -0.641045 0.876065" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.327764 -0.601872 0.723668 0.388353 -0.596338 0.856584" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.012" fromto="0.01 -0.5 0.336586 0.0323468 -0.479003 0.506126" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0323468 -0.479003 0.506126 0.0384476 -0.402095 0.585502" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0384476 -0.402095 0.585502 0.00361367 -0.356359 0.644094" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="0.0384476 -0.402095 0.585502 0.0706293 -0.363799 0.641354" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="0.0323468 -0.479003 0.506126 0.106378 -0.416167 0.581373" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.106378 -0.416167 0.581373 0.134595 -0.377022 0.656656" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="0.106378 -0.416167 0.581373 0.122122 -0.355582 0.634236" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="-0.247262 -0.567456 0.764306 -0.0551971 -0.401612 0.669597" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113682 0.049022 0.001" pos="0.209588 -0.797673 0.871354" quat="0.0283537 -0.339557 0.0185294 -0.939975" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0603757 0.0228396 0.001" pos="0.380914 -0.643392 0.936915" quat="0.0392444 -0.451435 -0.0429199 -0.890407" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0924379 0.0412267 0.001" pos="0.395756 -0.73951 0.886273" quat="0.631968 0.0956092 -0.296653 -0.709558" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0796593 0.0283564 0.001" pos="0.488726 -0.703516 0.845686" quat="0.911456 0.105676 0.119967 -0.379062" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0668694 0.0215819 0.001" pos="-0.38722 -0.393369 0.594845" quat="0.203349 -0.400962 0.134598 0.883041" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0405031 0.0164983 0.001" pos="0.100926 -0.339076 0.604797" quat="0.914003 -0.0273653 0.230309 0.332878" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0825615 0.0289123 0.001" pos="0.365381 -0.598864 0.839114" quat="0.190865 0.415739 0.00509959 0.889216" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0654305 0.0258763 0.001" pos="-0.0856535 -0.718959 0.616679" quat="0.145391 -0.468657 -0.140074 -0.860001" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0852669 0.0287293 0.001" pos="0.174582 -0.500327 0.539056" quat="0.774407 -0.104111 0.155582 0.604358" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0481314 0.0163003 0.001" pos="0.451542 -0.683978 0.811442" quat="0.7925 0.0639756 -0.290903 -0.53219" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0954624 0.0380025 0.001" pos="0.542955 -0.654417 0.766416" quat="0.946523 0.268778 0.0864597 -0.156132" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0925242 0.0368856 0.001" pos="-0.105592 -0.754502 0.653521" quat="0.155275 -0.510727 -0.0961347 -0.840122" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110225 0.0340276 0.001" pos="-0.192719 -0.57124 0.98784" quat="0.929657 -0.184553 -0.273151 -0.164522" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0803455 0.0241847 0.001" pos="0.533973 -0.743294 0.645647" quat="0.84999 0.034832 0.136761 -0.507543" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.124528 0.05 0.001" pos="0.405987 -0.794935 0.757346" quat="0.692865 -0.172838 -0.0514249 -0.698155" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0977698 0.0348596 0.001" pos="-0.048701 -0.822216 0.482789" quat="0.729967 0.148524 0.347724 -0.569365" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0522501 0.020013 0.001" pos="0.0312109 -0.308033 0.610929" quat="0.709226 -0.335583 -0.149452 0.601703" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0595908 0.0196143 0.001" pos="0.492455 -0.661415 0.850691" quat="0.947065 0.230188 0.136491 -0.177347" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.105076 0.0351032 0.001" pos="0.039127 -0.375467 0.702605" quat="0.178426 0.391054 -0.301395 0.851118" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.121608 0.0420297 0.001" pos="0.528552 -0.789665 0.749925" quat="0.854477 0.0968036 0.0523979 -0.507693" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0434811 0.015 0.001" pos="-0.0276766 -0.315741 0.615967" quat="0.461119 -0.140871 0.266556 0.834549" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0996832 0.0351915 0.001" pos="0.531994 -0.621204 0.73268" quat="0.884128 -0.434005 0.129073 0.115315" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116247 0.0349525 0.001" pos="0.421091 -0.531668 0.665316" quat="0.785509 -0.300333 -0.118202 0.528019" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0650322 0.0204216 0.001" pos="0.367649 -0.62574 0.920926" quat="0.221611 0.418544 -0.292629 0.830709" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0743893 0.0238524 0.001" pos="0.0433318 -0.412561 0.701612" quat="0.189455 -0.615063 0.0795682 -0.761231" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.113647 0.0439767 0.001" pos="0.352933 -0.901734 0.593916" quat="0.663898 0.332555 0.207456 -0.636874" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0489626 0.015 0.001" pos="0.280339 -0.841271 0.757598" quat="0.631934 -0.0674493 -0.00990648 -0.772018" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0753904 0.0312553 0.001" pos="-0.110019 -0.732174 0.624385" quat="0.161588 -0.399929 -0.26448 -0.862552" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0663032 0.0218111 0.001" pos="-0.0363166 -0.8054 0.517445" quat="0.70484 0.394368 0.0341711 -0.588649" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0686356 0.0226408 0.001" pos="-0.00320137 -0.790213 0.573323" quat="0.88695 -0.0111407 -0.114226 -0.44738" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0686163 0.0289956 0.001" pos="0.301925 -0.868489 0.774876" quat="0.705497 -0.0559681 0.0392132 -0.70541" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.115309 0.0374897 0.001" pos="-0.00938054 -0.825755 0.642624" quat="0.784958 -0.286766 -0.225257 -0.500865" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.052202 0.0171546 0.001" pos="-0.270365 -0.378797 0.643748" quat="0.648904 0.263933 0.117145 0.703946" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0897389 0.0384963 0.001" pos="-0.398651 -0.426772 0.578308" quat="-0.00407081 0.378034 -0.0911892 -0.921281" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.101158 0.0331172 0.001" pos="-0.386123 -0.447959 0.565494" quat="0.13748 0.333028 0.157118 -0.919514" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.119005 0.0433733 0.001" pos="0.417314 -0.722415 0.885674" quat="0.558479 -0.32084 -0.180819 -0.743282" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.11007 0.0479795 0.001" pos="0.544067 -0.646877 0.83719" quat="0.977741 0.136686 0.152635 -0.0451816" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0608198 0.0261219 0.001" pos="0.36023 -0.532623 0.880498" quat="0.546995 0.20304 -0.0926187 0.806841" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0933094 0.034872 0.001" pos="-0.299962 -0.386793 0.548636" quat="0.503652 -0.185502 0.408187 0.738449" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0772261 0.032175 0.001" pos="0.0629892 -0.687426 0.667564" quat="0.517653 -0.0544177 -0.33125 -0.786986" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.048424 0.019683 0.001" pos="-0.251345 -0.618 0.897092" quat="0.811545 0.329305 -0.423107 0.232237" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0650729 0.0196752 0.001" pos="0.436866 -0.707347 0.766158" quat="0.829199 0.081015 -0.229329 -0.503263" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0672238 0.0238135 0.001" pos="0.461075 -0.604977 0.824789" quat="0.994322 0.0296693 0.0884852 -0.0511253" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.113369 0.0494878 0.001" pos="-0.396196 -0.61998 0.93016" quat="0.298422 -0.083443 0.0881965 -0.94668" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0823777 0.0311967 0.001" pos="0.506712 -0.737304 0.724364" quat="0.830027 0.35908 0.0153774 -0.426474" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0897701 0.0311172 0.001" pos="-0.241413 -0.729372 0.869612" quat="0.80349 -0.336396 0.169498 -0.46099" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0608756 0.0243747 0.001" pos="0.0763954 -0.550178 0.645089" quat="0.521563 0.248997 0.0237227 0.815727" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.111478 0.0336183 0.001" pos="-0.218857 -0.71339 0.794286" quat="0.822229 -0.119546 0.133321 -0.540254" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.118247 0.0473747 0.001" pos="0.421534 -0.468594 0.874896" quat="0.789684 0.0301809 -0.0637209 0.609449" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0499729 0.0158382 0.001" pos="0.252762 -0.788424 0.816377" quat="0.0859648 -0.331473 -0.168598 -0.924289" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.11435 0.0399237 0.001" pos="0.00351285 -0.83388 0.511932" quat="0.819852 -0.207289 0.317338 -0.429151" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0570991 0.0189323 0.001" pos="0.336053 -0.607686 0.856203" quat="0.358358 0.324794 -0.509444 0.711726" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0486665 0.0183279 0.001" pos="0.397256 -0.534896 0.862033" quat="0.74804 -0.173354 -0.251507 0.589176" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0573157 0.0183054 0.001" pos="0.404388 -0.779258 0.67687" quat="0.89684 0.379016 0.132226 0.185854" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0647907 0.0241913 0.001" pos="0.426512 -0.658015 0.827021" quat="0.881547 -0.222506 0.0947016 -0.405459" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0929825 0.0407616 0.001" pos="0.0694023 -0.405682 0.736117" quat="0.295854 -0.340924 -0.347031 -0.822077" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0816952 0.0279214 0.001" pos="0.267998 -0.873679 0.803006" quat="0.478718 -0.280549 0.233397 -0.798528" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0478476 0.0177127 0.001" pos="-0.343961 -0.661143 0.83548" quat="0.200483 0.210476 -0.122948 -0.948889" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.114136 0.0382163 0.001" pos="-0.0580316 -0.771854 0.444061" quat="0.580074 0.297922 0.295208 -0.69829" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0775162 0.0310586 0.001" pos="0.231733 -0.758437 0.81989" quat="0.145441 0.36966 -0.0379319 0.91693" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0508184 0.0178684 0.001" pos="0.438415 -0.554157 0.849752" quat="0.8998 0.265831 0.149809 0.311852" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0954595 0.0361998 0.001" pos="0.225238 -0.430549 0.690122" quat="0.940753 -0.159012 -0.11423 -0.276858" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0571083 0.0203995 0.001" pos="0.0870528 -0.406652 0.694642" quat="0.286011 -0.36728 -0.271626 -0.842332" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0801912 0.0338772 0.001" pos="0.524612 -0.726375 0.731187" quat="0.925356 0.0281033 0.204347 -0.318072" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0502044 0.0171837 0.001" pos="-0.266933 -0.601397 0.929027" quat="0.798268 -0.111228 -0.238916 -0.541587" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0852149 0.0348274 0.001" pos="0.479359 -0.587154 0.825492" quat="0.741147 0.178156 -0.187011 0.619668" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0995843 0.0378964 0.001" pos="-0.14832 -0.730397 0.475115" quat="-0.255984 0.260278 -0.744072 -0.55954" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114558 0.045852 0.001" pos="0.248908 -0.655857 0.647751" quat="0.778531 -0.471926 -0.0985462 -0.401826" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0842891 0.0296278 0.001" pos="0.382542 -0.725637 0.802544" quat="0.936878 -0.030913 -0.0960198 0.334789" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0471656 0.0159537 0.001" pos="0.170717 -0.536233 0.549046" quat="0.764229 -0.196242 0.136399 0.599031" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.105559 0.0322831 0.001" pos="-0.242795 -0.440709 0.886311" quat="0.797425 0.0234865 -0.118986 0.591104" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0801192 0.0348917 0.001" pos="0.201668 -0.373599 0.677692" quat="0.952637 -0.13493 -0.251737 -0.104424" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0729947 0.0304225 0.001" pos="0.521772 -0.635703 0.765697" quat="0.874124 0.459888 0.109242 -0.111696" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0913768 0.0328174 0.001" pos="0.154482 -0.52214 0.639874" quat="0.837551 -0.174209 -0.169755 0.489227" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0544679 0.0217592 0.001" pos="0.434041 -0.6742 0.797816" quat="0.863381 0.291499 0.0292765 -0.410786" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0596499 0.0240932 0.001" pos="0.427311 -0.692657 0.810765" quat="0.775084 0.359753 -0.108644 -0.507955" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0705108 0.0312645 0.001" pos="0.18369 -0.511409 0.543781" quat="0.783422 0.0557495 0.299436 0.541738" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0969951 0.038663 0.001" pos="-0.35738 -0.571269 0.922033" quat="0.360227 0.272794 -0.150001 0.879386" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.119237 0.0394325 0.001" pos="0.559618 -0.761211 0.727353" quat="0.804433 -0.339768 -0.0562866 -0.484022" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.090057 0.0356783 0.001" pos="0.356076 -0.712636 0.886644" quat="0.403302 -0.353498 0.149253 -0.830729" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124558 0.05 0.001" pos="0.573234 -0.764768 0.731697" quat="0.86917 0.089015 -0.2874 -0.392455" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.124526 0.0460512 0.001" pos="-0.342022 -0.379613 0.527357" quat="0.322071 -0.382701 0.12771 0.856446" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0427248 0.0160357 0.001" pos="0.00309457 -0.306091 0.618707" quat="0.67984 -0.104414 0.15921 0.708215" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0851871 0.0266861 0.001" pos="0.0708499 -0.342228 0.710781" quat="0.822719 0.362139 -0.338226 0.278553" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0434595 0.0165374 0.001" pos="0.379855 -0.637774 0.801482" quat="0.0769383 -0.457433 -0.100204 -0.880224" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.108188 0.0458079 0.001" pos="0.48202 -0.736625 0.799621" quat="0.714542 -0.472601 0.159806 -0.490449" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0849904 0.0326418 0.001" pos="0.513826 -0.586986 0.786049" quat="0.844458 0.20115 0.0555411 0.4933" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.084324 0.0302989 0.001" pos="-0.00539763 -0.760486 0.621624" quat="0.746103 -0.344973 -0.264576 -0.504305" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.122261 0.0378768 0.001" pos="0.523671 -0.58626 0.575137" quat="0.852549 -0.14483 0.337418 0.371931" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120099 0.05 0.001" pos="-0.328144 -0.290675 0.695243" quat="0.682873 0.173157 -0.0511512 0.707873" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118649 0.0430338 0.001" pos="-0.346041 -0.431683 0.885002" quat="0.5156 -0.025389 -0.0290745 0.855959" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0755077 0.0229494 0.001" pos="-0.147107 -0.710495 0.601315" quat="0.0326975 0.281325 0.206896 0.936473" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0718384 0.0286537 0.001" pos="0.13582 -0.409829 0.675591" quat="0.810883 0.466721 -0.323922 -0.140411" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0698004 0.030074 0.001" pos="-0.00975937 -0.397428 0.717071" quat="0.626906 -0.167746 -0.544057 -0.531838" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.109245 0.0455127 0.001" pos="0.445417 -0.487886 0.852984" quat="0.857559 -0.0792681 -0.0605631 0.504619" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.106884 0.0335181 0.001" pos="0.345092 -0.585031 0.934175" quat="0.175894 0.498791 0.0749086 0.845374" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.109291 0.0414592 0.001" pos="0.127665 -0.270887 0.550045" quat="0.649979 -0.346185 0.0586916 0.673972" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0511259 0.0208171 0.001" pos="-0.241073 -0.562942 0.954425" quat="0.894739 0.29688 -0.331578 -0.0368729" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0971274 0.0320393 0.001" pos="-0.368522 -0.558408 0.81914" quat="0.132436 0.119082 0.171129 0.969018" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0558538 0.0182971 0.001" pos="0.361479 -0.539512 0.889277" quat="0.554183 -0.0568748 -0.485452 0.673782" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0958707 0.0383892 0.001" pos="0.164931 -0.323202 0.599505" quat="0.929163 -0.248866 0.140283 0.23461" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.122645 0.0431029 0.001" pos="-0.219036 -0.434587 0.912362" quat="0.797908 -0.288439 -0.328663 0.414881" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0414178 0.0183715 0.001" pos="0.379112 -0.870508 0.646562" quat="0.747853 0.0416989 0.45857 -0.478215" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0685445 0.0251201 0.001" pos="0.524582 -0.634601 0.778224" quat="0.986633 -0.0429636 0.148691 -0.050999" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118199 0.0392546 0.001" pos="0.0938468 -0.404169 0.742578" quat="0.232877 -0.602221 -0.135002 -0.75158" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0705169 0.0261398 0.001" pos="0.387871 -0.709754 0.81704" quat="0.628646 0.356167 -0.378003 -0.578846" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0977821 0.0306571 0.001" pos="0.194533 -0.808215 0.782716" quat="0.148337 -0.31155 0.0841049 -0.934804" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.112428 0.046425 0.001" pos="0.522777 -0.592005 0.703458" quat="0.929088 -0.157125 0.0786387 0.325458" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0594803 0.0218348 0.001" pos="0.38151 -0.665734 0.813978" quat="0.418284 -0.331248 -0.350656 -0.769645" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.104098 0.035549 0.001" pos="0.484252 -0.566615 0.694327" quat="0.869391 -0.329573 0.0308017 0.366868" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0679393 0.0299997 0.001" pos="-0.369038 -0.609763 0.864711" quat="0.128389 0.0710827 0.00543953 0.989158" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0677224 0.028442 0.001" pos="0.394786 -0.814267 0.61721" quat="0.880653 0.117695 0.455882 -0.0526354" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.107636 0.0413553 0.001" pos="0.508429 -0.597213 0.798233" quat="0.855596 0.489029 0.160581 0.0549547" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0548157 0.0246541 0.001" pos="0.379019 -0.654651 0.923248" quat="0.341979 -0.282467 -0.508294 -0.738173" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0897608 0.0352082 0.001" pos="0.263709 -0.877077 0.755433" quat="0.53272 0.310569 -0.491454 -0.615003" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.055152 0.0245302 0.001" pos="0.379366 -0.678457 0.906331" quat="0.418549 -0.23296 -0.262151 -0.837749" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.108242 0.0415683 0.001" pos="0.480846 -0.537505 0.913301" quat="0.638811 0.563145 0.193124 0.487331" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0714744 0.0263275 0.001" pos="0.201396 -0.325025 0.61812" quat="0.902519 -0.379246 0.0178355 0.203258" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.109464 0.047021 0.001" pos="0.303506 -0.623234 0.900568" quat="-0.124723 -0.43738 0.259509 -0.851938" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0644661 0.0202037 0.001" pos="0.457 -0.743872 0.810042" quat="0.674747 0.0789467 -0.393761 -0.619222" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0420295 0.0162437 0.001" pos="0.370949 -0.596944 0.750604" quat="0.496576 0.244551 -0.0831848 0.828666" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0947871 0.0342041 0.001" pos="0.352612 -0.692946 0.782784" quat="0.869974 0.127057 -0.102497 0.465292" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.098934 0.035475 0.001" pos="0.309801 -0.627939 0.932821" quat="0.215719 -0.32976 -0.170276 -0.903177" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.062405 0.0207623 0.001" pos="0.457012 -0.613596 0.82057" quat="0.687851 0.165826 -0.332243 0.62368" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0987001 0.0339486 0.001" pos="0.186135 -0.606433 0.670777" quat="0.849544 -0.11529 -0.502547 -0.11149" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.118823 0.0445813 0.001" pos="0.522056 -0.566071 0.602941" quat="0.743439 -0.454426 0.0311701 0.489719" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0511031 0.0216832 0.001" pos="0.0507438 -0.300974 0.636136" quat="0.589595 -0.0443242 0.00632476 0.806457" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.114268 0.0388152 0.001" pos="0.320444 -0.680115 0.922597" quat="0.479817 -0.155332 -0.355161 -0.787089" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0559654 0.0232433 0.001" pos="0.0963274 -0.424086 0.685087" quat="0.445445 -0.32706 -0.340395 -0.760751" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0876843 0.0346888 0.001" pos="0.539899 -0.601447 0.605798" quat="0.81211 -0.302248 0.225128 0.445466" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0846862 0.0352809 0.001" pos="0.508397 -0.759824 0.759271" quat="0.833925 -0.178006 0.201041 -0.482147" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.116111 0.0433894 0.001" pos="0.515734 -0.733613 0.833793" quat="0.805255 -0.327695 0.0751519 -0.488398" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0577166 0.0253602 0.001" pos="0.384571 -0.682018 0.91901" quat="0.284379 -0.383051 0.0951238 -0.8737" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0490746 0.0217081 0.001" pos="0.43992 -0.586085 0.72715" quat="0.879024 0.0485355 0.143929 0.451935" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0424951 0.015 0.001" pos="0.488327 -0.723494 0.767071" quat="0.842803 -0.094441 0.144966 -0.509655" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0870198 0.0326305 0.001" pos="0.242378 -0.757076 0.86019" quat="0.235543 0.347849 -0.153148 0.894464" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0961506 0.0422721 0.001" pos="0.378274 -0.788061 0.761249" quat="0.914698 -0.053851 -0.399176 -0.0329702" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0907273 0.0385915 0.001" pos="0.366984 -0.937907 0.686759" quat="0.641877 -0.251397 0.268967 -0.672645" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0814336 0.0261964 0.001" pos="0.496473 -0.576093 0.88055" quat="0.930164 0.0603025 -0.00151786 0.362155" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0950933 0.039322 0.001" pos="0.324648 -0.629117 0.908912" quat="-0.0322739 -0.45281 0.0884031 -0.886626" material="leaf"/>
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
    <body name="avocado" pos="-0.012303 -0.387876 0.602431" quat="0.98614 0.0491647 -0.158466 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0181837 0.0181837 0.0210676" pos="0 0 -0.00825434" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0116098 0.0116098 0.0184669" pos="0 0 0.010855" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.027322 -0.0021704 -0.000720894 0.0442835" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.0021704 -0.000720894 0.0442835 -0.00868159 -0.00288358 0.061245" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00868159 -0.00288358 0.061245 -0.0195336 -0.00648805 0.0782066" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0425293 -0.0127124 0.637984" xyaxes="-0.99677 -0.0803082 0 0.00755234 -0.0937382 0.995568" fovy="69.4"/>
  </worldbody>
</mujoco>
