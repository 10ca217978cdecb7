<mujoco model="hard-v1-194">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.304286" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.304286 -0.0711939 -0.540739 0.545988" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0711939 -0.540739 0.545988 -0.0928163 -0.557051 0.741172" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0928163 -0.557051 0.741172 -0.0431067 -0.575397 0.871897" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0928163 -0.557051 0.741172 -0.0627405 -0.584786 0.885095" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0928163 -0.557051 0.741172 -0.120817 -0.508334 0.888264" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0711939 -0.540739 0.545988 -0.153788 -0.616015 0.685189" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.153788 -0.616015 0.685189 -0.176689 -0.635612 0.793272" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.153788 -0.616015 0.685189 -0.240549 -0.693721 0.756491" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.153788 -0.616015 0.685189 -0.21393 -0.700876 0.7664" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0711939 -0.540739 0.545988 -0.19171 -0.545867 0.653593" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.19171 -0.545867 0.653593 -0.271082 -0.590603 0.694618" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.19171 -0.545867 0.653593 -0.300989 -0.564036 0.707399" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.19171 -0.545867 0.653593 -0.283383 -0.502883 0.69452" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.304286 0.0801885 -0.588809 0.50674" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0801885 -0.588809 0.50674 0.0849629 -0.630937 0.642128" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0849629 -0.630937 0.642128 0.0560855 -0.635449 0.726178" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0849629 -0.630937 0.642128 0.124345 -0.699555 0.722382" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0849629 -0.630937 0.642128 0.0690345 -0.648898 0.748531" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.0801885 -0.588809 0.50674 0.172498 -0.709266 0.597818" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.172498 -0.709266 0.597818 0.260807 -0.786685 0.627685" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.172498 -0.709266 0.597818 0.256826 -0.744235 0.679356" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.172498 -0.709266 0.597818 0.287362 -0.785494 0.623269" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.304286 0.0306722 -0.43961 0.489732" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0306722 -0.43961 0.489732 0.00890195 -0.31677 0.56826" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.00890195 -0.31677 0.56826 -0.0229684 -0.222956 0.595416" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.00890195 -0.31677 0.56826 0.0395764 -0.22455 0.621829" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.00890195 -0.31677 0.56826 -0.0193721 -0.225784 0.582213" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0306722 -0.43961 0.489732 -0.00912754 -0.357027 0.605557" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.00912754 -0.357027 0.605557 0.0140197 -0.275822 0.66833" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.00912754 -0.357027 0.605557 -0.0174209 -0.316303 0.704054" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.00912754 -0.357027 0.605557 -0.010432 -0.266701 0.658129" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="0.0306722 -0.43961 0.489732 -0.0129566 -0.415095 0.604008" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0129566 -0.415095 0.604008 -0.00796158 -0.389076 0.691334" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0129566 -0.415095 0.604008 -0.0404433 -0.354685 0.659759" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0129566 -0.415095 0.604008 -0.0123639 -0.373054 0.675947" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="-0.0123653 -0.373154 0.675775 0.0383888 -0.361288 0.668422" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.122168 0.0420711 0.001" pos="0.257344 -0.674506 0.797477" quat="0.638312 0.307316 -0.391975 0.586916" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0987107 0.0443669 0.001" pos="-0.0791657 -0.231015 0.709182" quat="0.291143 0.109888 -0.343965 0.885917" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0969743 0.0318869 0.001" pos="0.274032 -0.805534 0.520521" quat="0.736323 0.346028 0.332198 -0.477218" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0809242 0.0263427 0.001" pos="-0.00122998 -0.244827 0.635668" quat="0.748195 -0.0188369 0.0749884 0.658959" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.120866 0.038056 0.001" pos="-0.330396 -0.69171 0.663781" quat="0.0844838 0.281794 0.0492251 -0.95448" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.123249 0.044472 0.001" pos="-0.309439 -0.428847 0.590383" quat="0.5404 -0.0778709 0.51249 0.662765" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0729877 0.0300298 0.001" pos="0.00184456 -0.202563 0.545278" quat="0.378122 -0.483088 -0.23285 0.754606" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.116003 0.0390245 0.001" pos="-0.0600114 -0.173991 0.579972" quat="0.531106 -0.169402 0.316916 0.767329" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0748713 0.0238434 0.001" pos="0.0416318 -0.16664 0.601422" quat="0.891444 -0.220807 -0.144042 0.368543" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.102988 0.0383419 0.001" pos="-0.356418 -0.649858 0.65096" quat="0.495384 0.0733105 0.351507 -0.790988" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0553389 0.0187771 0.001" pos="-0.0946523 -0.643614 0.866858" quat="0.550791 0.115946 -0.305601 -0.767981" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0440683 0.0170967 0.001" pos="0.0253166 -0.585747 0.733271" quat="0.475055 -0.108699 -0.324474 0.810693" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0774723 0.0330313 0.001" pos="-0.0012542 -0.315629 0.720525" quat="0.680615 -0.287067 -0.62674 -0.248099" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.096188 0.0431601 0.001" pos="0.0224161 -0.737934 0.719203" quat="0.566909 -0.0259646 -0.0432381 -0.822235" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0450951 0.0184299 0.001" pos="0.0549261 -0.578476 0.743074" quat="0.593805 0.361333 0.155175 0.701965" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0583609 0.0213974 0.001" pos="0.217118 -0.801636 0.653522" quat="0.692388 0.0256203 -0.122091 -0.710659" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0481508 0.01838 0.001" pos="-0.12117 -0.606073 0.878228" quat="0.0399026 -0.292237 0.635893 -0.713194" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.115195 0.05 0.001" pos="-0.335498 -0.636624 0.614816" quat="0.287088 0.372473 -0.142442 -0.870951" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0909361 0.0377434 0.001" pos="0.0790306 -0.794317 0.708623" quat="0.485448 0.224643 -0.240969 -0.809821" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0408472 0.0156588 0.001" pos="-0.289412 -0.48619 0.644506" quat="0.349957 -0.358999 0.158597 0.850587" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0648588 0.0214484 0.001" pos="0.295262 -0.848366 0.574667" quat="0.679263 0.296759 0.163587 -0.65098" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.121665 0.0405347 0.001" pos="-0.0447676 -0.163601 0.480262" quat="0.523155 -0.355211 0.282283 0.721423" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.051285 0.0211274 0.001" pos="-0.0170415 -0.205959 0.652796" quat="0.655122 0.298588 -0.456877 0.522422" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0470158 0.0202509 0.001" pos="-0.161755 -0.723954 0.772206" quat="0.882573 0.181791 -0.286382 -0.325579" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109432 0.0364395 0.001" pos="0.107466 -0.763104 0.739745" quat="0.765453 -0.231402 0.0947763 -0.592918" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0777556 0.0329855 0.001" pos="0.0706026 -0.339956 0.695642" quat="0.881248 -0.383279 -0.13205 0.243027" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.1147 0.0396774 0.001" pos="-0.18677 -0.517837 0.843321" quat="0.588591 0.332429 0.0536921 0.734962" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.100936 0.0353652 0.001" pos="0.288237 -0.842144 0.634185" quat="0.822949 0.0594412 0.144019 -0.546333" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.12132 0.0477283 0.001" pos="0.137398 -0.800737 0.63971" quat="0.765279 0.0268517 0.273292 -0.582184" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0551883 0.0248124 0.001" pos="0.0331347 -0.191844 0.570698" quat="0.83011 0.382924 0.229987 0.333755" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.095974 0.0401903 0.001" pos="-0.109273 -0.682132 0.886081" quat="0.550157 -0.0632502 -0.0545902 -0.830871" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0491373 0.0177133 0.001" pos="0.0163063 -0.551343 0.869639" quat="0.944099 -0.268046 -0.0349302 0.188703" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0664744 0.0203745 0.001" pos="0.264507 -0.836916 0.567768" quat="0.634707 0.40666 0.144359 -0.641042" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0752411 0.0309295 0.001" pos="0.0176806 -0.165598 0.638321" quat="0.76939 0.336657 -0.17995 0.512172" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0712597 0.0294927 0.001" pos="-0.0148693 -0.668257 0.753645" quat="0.115183 -0.0197249 -0.087941 -0.989247" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0583487 0.0214253 0.001" pos="-0.268615 -0.455083 0.646641" quat="0.560159 -0.260128 0.0432575 0.785292" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0614111 0.0190009 0.001" pos="-0.322459 -0.631451 0.687044" quat="0.499859 -0.244627 0.530386 -0.639523" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.107368 0.045624 0.001" pos="-0.11733 -0.494872 0.945894" quat="0.44434 0.286706 -0.0410823 0.847746" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0875156 0.034987 0.001" pos="-0.048669 -0.443361 0.862054" quat="0.900807 -0.0519127 -0.102316 0.418788" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.100343 0.0312341 0.001" pos="-0.165445 -0.636733 0.844869" quat="0.351352 0.0305912 -0.51939 -0.778364" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0989485 0.0360836 0.001" pos="0.0572168 -0.477822 0.699703" quat="0.877359 -0.164468 -0.179773 -0.413367" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.1217 0.0407631 0.001" pos="-0.110803 -0.170992 0.504467" quat="0.409795 -0.103922 0.652208 0.6292" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0852534 0.0300664 0.001" pos="-0.363412 -0.508942 0.657001" quat="0.310279 -0.223134 0.0804421 0.92058" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.105414 0.0472073 0.001" pos="-0.167239 -0.425419 0.809109" quat="0.498168 -0.0923755 -0.0328658 0.861519" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0750796 0.024807 0.001" pos="-0.142432 -0.58438 0.926546" quat="-0.137133 0.199738 0.553552 0.796793" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.112329 0.0386519 0.001" pos="-0.0115907 -0.209343 0.639283" quat="0.641285 -0.310659 -0.2083 0.669967" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0633841 0.0251927 0.001" pos="0.338665 -0.751729 0.58354" quat="0.92503 -0.23677 0.196758 0.222589" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.121758 0.05 0.001" pos="-0.134144 -0.248815 0.595061" quat="0.117597 0.0725914 -0.0459296 0.989339" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.123004 0.0487333 0.001" pos="0.259876 -0.678255 0.737303" quat="0.99002 -0.104416 -0.0621347 0.0713988" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0905941 0.0357812 0.001" pos="0.0576466 -0.179802 0.549627" quat="0.888476 0.176072 0.220753 0.36177" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.11023 0.039772 0.001" pos="-0.124974 -0.356946 0.709247" quat="0.0904403 0.165244 0.360763 0.913436" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.109596 0.0457653 0.001" pos="-0.15932 -0.392089 0.870114" quat="0.560588 -0.169291 -0.135527 0.799196" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0747995 0.0286966 0.001" pos="-0.0698276 -0.263808 0.652747" quat="0.404837 -0.157921 -0.204698 0.877078" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.114401 0.0452469 0.001" pos="0.291608 -0.650647 0.761673" quat="0.782041 -0.151017 -0.47818 0.370066" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.11986 0.0472731 0.001" pos="0.0038545 -0.474213 0.899205" quat="0.875139 -0.413654 -0.237021 0.082724" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.102308 0.0385357 0.001" pos="0.00753341 -0.657458 0.823537" quat="0.797176 -0.463264 0.213305 -0.323107" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0754406 0.0244584 0.001" pos="-0.206941 -0.664045 0.839288" quat="0.26651 0.637557 -0.114279 0.713746" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.116609 0.0358796 0.001" pos="-0.248206 -0.443545 0.785246" quat="0.670416 0.212262 -0.42673 0.568672" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117507 0.0421123 0.001" pos="0.144368 -0.754477 0.775661" quat="0.873548 0.14552 -0.187948 -0.42475" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0502631 0.017864 0.001" pos="0.216522 -0.781388 0.703077" quat="0.520773 -0.257209 -0.235449 -0.779232" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0880055 0.0340176 0.001" pos="-0.263225 -0.69274 0.702123" quat="0.715269 -0.154356 0.0928302 -0.675239" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0734928 0.0247073 0.001" pos="-0.146599 -0.704371 0.808636" quat="0.866178 0.154565 -0.46146 -0.113577" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.088018 0.0377459 0.001" pos="0.262415 -0.748321 0.700389" quat="0.858112 0.104818 -0.501532 0.0335243" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.114863 0.0427243 0.001" pos="0.296629 -0.848876 0.522259" quat="0.635216 0.503806 0.189362 -0.553916" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0807722 0.0351892 0.001" pos="-0.0628843 -0.250842 0.652494" quat="0.397185 -0.296489 -0.404103 0.768791" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0438426 0.0183873 0.001" pos="-0.00259468 -0.265383 0.594752" quat="0.641967 -0.386351 0.120022 0.651311" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.116692 0.0457063 0.001" pos="-0.00599276 -0.462291 0.933408" quat="0.963904 -0.0827603 -0.191973 0.164881" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0606886 0.0227314 0.001" pos="-0.346724 -0.547089 0.653152" quat="0.172663 -0.327301 0.170667 0.9132" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.109152 0.0412454 0.001" pos="-0.162525 -0.627638 0.87056" quat="0.521951 0.0366829 -0.498251 -0.691352" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.109726 0.0402271 0.001" pos="0.0646009 -0.690961 0.831531" quat="-0.0477849 0.50815 0.14747 0.847203" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0482121 0.0206433 0.001" pos="0.213985 -0.790089 0.648418" quat="0.677193 0.1504 -0.246001 -0.676958" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0419557 0.015 0.001" pos="-0.306065 -0.615707 0.724015" quat="0.63715 -0.0468787 -0.211044 -0.739799" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107392 0.0398017 0.001" pos="0.00617317 -0.517554 0.846746" quat="0.972967 -0.0251638 -0.21381 0.0835919" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.103216 0.0426896 0.001" pos="-0.286908 -0.459625 0.800697" quat="0.578094 0.357582 -0.424776 0.59792" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0561816 0.0203959 0.001" pos="-0.0144744 -0.196835 0.650823" quat="0.307457 0.212274 -0.138571 0.917174" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.112659 0.0446722 0.001" pos="-0.316046 -0.642195 0.791851" quat="0.237867 0.0108537 -0.631465 0.737939" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0473985 0.0184762 0.001" pos="-0.333715 -0.524067 0.664328" quat="0.220488 0.219262 0.16674 -0.935685" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0786042 0.0288708 0.001" pos="0.199673 -0.822857 0.624169" quat="0.68236 0.0369863 -0.186683 -0.705809" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0794067 0.0353671 0.001" pos="-0.281329 -0.440694 0.764682" quat="0.655302 0.275983 -0.303546 0.634249" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.046181 0.0153312 0.001" pos="-0.224871 -0.600293 0.800668" quat="0.303212 0.0816992 -0.0627697 0.947337" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.080222 0.0302839 0.001" pos="-0.0101159 -0.196831 0.697159" quat="0.197989 0.449766 -0.0431453 0.869856" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108236 0.0390827 0.001" pos="0.227044 -0.66982 0.670411" quat="0.992744 0.109127 0.0438433 -0.0250607" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0529375 0.0167844 0.001" pos="0.0381205 -0.172694 0.577961" quat="0.571675 -0.403078 0.0628155 0.711878" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0406311 0.0169085 0.001" pos="0.0906355 -0.634681 0.720013" quat="0.45697 0.47772 -0.308915 0.683764" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0922213 0.0389612 0.001" pos="0.302862 -0.833172 0.64105" quat="0.615889 0.579101 -0.18212 -0.502151" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0416736 0.0174777 0.001" pos="-0.244392 -0.744622 0.73187" quat="0.665921 0.150479 0.165364 -0.71173" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0919808 0.0286876 0.001" pos="0.0292022 -0.542413 0.857691" quat="0.978141 -0.111613 -0.0801256 0.156083" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0668133 0.0259471 0.001" pos="-0.00547805 -0.319087 0.64798" quat="0.606506 -0.401115 -0.346208 0.592787" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0531589 0.021846 0.001" pos="-0.0159576 -0.307643 0.657129" quat="0.582531 -0.366464 -0.20149 0.696968" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.11826 0.0434503 0.001" pos="0.00193829 -0.478611 0.911503" quat="0.970403 0.0215256 -0.186315 0.152123" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0505177 0.0191462 0.001" pos="0.128788 -0.66567 0.763634" quat="0.840072 0.49102 -0.228493 -0.0311464" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.124514 0.0468358 0.001" pos="-0.148009 -0.789102 0.690513" quat="0.79425 -0.0110511 0.171516 -0.582775" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.062754 0.0239111 0.001" pos="-0.303798 -0.611097 0.76629" quat="0.604272 -0.29968 -0.31834 -0.666114" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0735497 0.0222622 0.001" pos="0.283626 -0.753266 0.539858" quat="0.884391 0.126643 0.438719 -0.0966459" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0681209 0.0302498 0.001" pos="-0.0824498 -0.353738 0.739816" quat="0.117315 -0.308328 0.406089 -0.85221" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0869207 0.0273714 0.001" pos="-0.0253399 -0.479763 0.885389" quat="0.530636 0.585719 0.286989 0.541291" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115792 0.0496577 0.001" pos="-0.0616281 -0.62454 0.85152" quat="0.910432 -0.326887 -0.249129 -0.0468306" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.11214 0.0393325 0.001" pos="-0.385247 -0.50209 0.639428" quat="0.176396 -0.332938 -0.245104 0.893287" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0672946 0.0269227 0.001" pos="-0.132085 -0.567935 0.925563" quat="0.0676504 0.274321 0.135155 0.949687" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0814508 0.0348233 0.001" pos="-0.0386987 -0.467695 0.918392" quat="0.890895 -0.36333 -0.232998 0.141454" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0757093 0.0245252 0.001" pos="0.320191 -0.815107 0.702475" quat="0.809797 -0.1587 -0.481152 -0.295865" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0802501 0.0348792 0.001" pos="0.259579 -0.839354 0.683522" quat="0.706556 0.123407 -0.149809 -0.680519" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0995645 0.038451 0.001" pos="-0.122399 -0.51537 0.917583" quat="0.297069 0.329591 -0.0592074 0.894212" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.109956 0.0461196 0.001" pos="-0.318078 -0.662459 0.67204" quat="0.0132022 -0.232671 0.0389489 0.971685" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0867722 0.0269943 0.001" pos="-0.0432508 -0.433838 0.751504" quat="0.310492 -0.501846 0.0993727 -0.801168" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0552944 0.019424 0.001" pos="-0.0402675 -0.276697 0.63521" quat="0.509979 -0.206121 -0.182599 0.814919" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0630445 0.0190749 0.001" pos="-0.119174 -0.442521 0.846006" quat="0.680053 0.0685872 0.135579 0.717246" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0985099 0.0439581 0.001" pos="0.0869873 -0.318551 0.748533" quat="0.973548 0.110058 -0.199845 0.0124186" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0590599 0.0261398 0.001" pos="0.332718 -0.781618 0.681688" quat="0.678376 0.58823 -0.312773 0.309782" material="leaf"/>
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
    <body name="avocado" pos="0.0285363 -0.361162 0.571887" quat="0.997582 0.0186051 0.0669569 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0190651 0.0190651 0.0249499" pos="0 0 -0.00120813" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0179342 0.0179342 0.0245693" pos="0 0 0.00158878" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0241581 -0.000348037 0.000386874 0.0484132" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000348037 0.000386874 0.0484132 -0.00139215 0.00154749 0.0726684" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00139215 0.00154749 0.0726684 -0.00313233 0.00348186 0.0969236" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0427928 -0.00270218 0.6167" xyaxes="-0.99921 0.0397401 0 -0.00492593 -0.123856 0.992288" fovy="69.4"/>
  </worldbody>
</mujoco>
