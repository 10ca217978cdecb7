<mujoco model="hard-v1-064">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.270583" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.270583 -0.0996925 -0.540699 0.524969" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0996925 -0.540699 0.524969 -0.143592 -0.627404 0.682062" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.143592 -0.627404 0.682062 -0.164721 -0.720654 0.773379" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.143592 -0.627404 0.682062 -0.207743 -0.709794 0.769178" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.143592 -0.627404 0.682062 -0.163049 -0.639148 0.814797" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0996925 -0.540699 0.524969 -0.111126 -0.508324 0.700987" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.111126 -0.508324 0.700987 -0.0866906 -0.492512 0.81898" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.111126 -0.508324 0.700987 -0.107571 -0.449558 0.815414" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0996925 -0.540699 0.524969 -0.199524 -0.631761 0.668968" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.199524 -0.631761 0.668968 -0.235532 -0.639368 0.797125" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.199524 -0.631761 0.668968 -0.281722 -0.637753 0.763872" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.270583 0.0511226 -0.596329 0.428652" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0511226 -0.596329 0.428652 0.0799206 -0.70126 0.527092" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.0799206 -0.70126 0.527092 0.0748424 -0.768667 0.616636" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.0799206 -0.70126 0.527092 0.155425 -0.743841 0.603309" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0511226 -0.596329 0.428652 0.150638 -0.57703 0.524842" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="0.150638 -0.57703 0.524842 0.200079 -0.550405 0.617893" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.150638 -0.57703 0.524842 0.214493 -0.600254 0.591381" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.270583 0.040534 -0.478641 0.454604" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="0.040534 -0.478641 0.454604 0.123175 -0.487135 0.568304" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.006" fromto="0.123175 -0.487135 0.568304 0.196884 -0.45621 0.626782" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.123175 -0.487135 0.568304 0.153557 -0.51278 0.654243" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.040534 -0.478641 0.454604 0.0386634 -0.407247 0.543101" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0386634 -0.407247 0.543101 0.0686501 -0.359971 0.585037" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0386634 -0.407247 0.543101 0.0212415 -0.375459 0.602407" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0386634 -0.407247 0.543101 0.0126872 -0.328191 0.576365" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.003" fromto="0.0212415 -0.375459 0.602407 -0.00499649 -0.351516 0.600833" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0693604 0.0297794 0.001" pos="-0.088239 -0.720015 0.790115" quat="0.960446 0.0047106 -0.242661 -0.136516" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.107215 0.0379078 0.001" pos="0.101304 -0.248239 0.576443" quat="0.889284 0.251505 0.0922909 0.370678" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0934062 0.0315243 0.001" pos="0.269203 -0.471631 0.590171" quat="0.771965 -0.472111 -0.0889381 0.416259" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.12482 0.0428591 0.001" pos="0.290809 -0.412938 0.536825" quat="0.894019 -0.255133 0.260147 0.260695" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0982654 0.0320297 0.001" pos="-0.207057 -0.745192 0.787725" quat="0.758555 -0.0538118 -0.122451 -0.637734" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.067907 0.0302987 0.001" pos="-0.28122 -0.718937 0.735761" quat="0.146983 0.132132 0.403395 -0.893426" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0589132 0.0247436 0.001" pos="-0.301434 -0.569191 0.783204" quat="0.579662 -0.175052 -0.428188 0.670823" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.106611 0.0363125 0.001" pos="0.204804 -0.827948 0.536711" quat="0.807625 0.304147 0.100396 -0.495133" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.106778 0.0443564 0.001" pos="-0.196385 -0.534266 0.838402" quat="0.789786 0.161652 -0.146066 0.573385" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0610109 0.0217966 0.001" pos="-0.100395 -0.751999 0.764973" quat="0.907408 -0.282564 0.0611071 -0.305013" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0566979 0.0202029 0.001" pos="0.0327267 -0.706733 0.61875" quat="0.20729 0.380301 -0.00826319 0.901296" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0914699 0.0377574 0.001" pos="0.262044 -0.490007 0.556814" quat="0.93366 -0.245051 0.257127 -0.0459918" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0443759 0.015 0.001" pos="0.178543 -0.500517 0.590798" quat="0.677397 -0.0483922 -0.11109 0.725569" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0470872 0.0157613 0.001" pos="-0.229413 -0.671576 0.699075" quat="0.0710378 0.170412 0.0195129 -0.982615" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117718 0.0358472 0.001" pos="-0.00140276 -0.393056 0.769091" quat="0.948558 -0.0710792 -0.00337488 0.308502" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0697747 0.029058 0.001" pos="-0.319535 -0.636662 0.791732" quat="0.0154164 -0.017264 0.0172132 0.999584" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.118098 0.05 0.001" pos="-0.00241419 -0.845212 0.548283" quat="0.431968 0.127779 0.0511193 -0.891326" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0588873 0.0208342 0.001" pos="0.22281 -0.535738 0.64257" quat="0.971385 0.158277 0.0538259 -0.168707" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0478802 0.0209429 0.001" pos="0.270326 -0.579968 0.570764" quat="0.875097 -0.422098 0.079852 0.222849" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0551111 0.0219262 0.001" pos="0.221066 -0.500194 0.647798" quat="0.992998 -0.0862184 0.00501079 0.0805935" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0460386 0.0187653 0.001" pos="-0.0950804 -0.672422 0.710061" quat="0.765932 0.583106 -0.235722 -0.133303" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.100672 0.0399453 0.001" pos="0.0862258 -0.600902 0.68712" quat="0.422871 -0.173598 0.0288565 -0.888938" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.12394 0.0386367 0.001" pos="0.0139464 -0.519771 0.787941" quat="0.958668 -0.166166 -0.187553 -0.134792" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0845452 0.0345958 0.001" pos="0.0186394 -0.284186 0.557834" quat="0.531589 0.0939637 0.284937 0.792082" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0779265 0.0326922 0.001" pos="-0.329204 -0.629915 0.682132" quat="-0.0304894 -0.219295 -0.258075 0.940413" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0776656 0.0297283 0.001" pos="-0.301707 -0.575094 0.805882" quat="0.31382 0.210838 0.407821 0.831111" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0419136 0.0166547 0.001" pos="-0.241274 -0.705806 0.723751" quat="0.136265 0.228518 -0.0288086 -0.963526" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0437439 0.0152988 0.001" pos="0.0536426 -0.799983 0.571249" quat="0.52163 -0.187785 0.552426 -0.622466" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.117349 0.0472384 0.001" pos="0.112736 -0.253252 0.574496" quat="0.911557 0.157607 0.0418261 0.377457" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.100667 0.0341004 0.001" pos="0.146717 -0.457032 0.66047" quat="0.514022 -0.0714855 -0.4584 0.721485" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0479392 0.0167498 0.001" pos="0.124414 -0.360697 0.562" quat="0.989052 -0.0354545 0.131397 0.0570399" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.069146 0.0241355 0.001" pos="0.0353187 -0.318058 0.647393" quat="0.775937 -0.0162066 -0.600951 0.191096" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0556785 0.020216 0.001" pos="-0.127777 -0.691535 0.817023" quat="0.771732 -0.369068 -0.498461 -0.140557" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0641136 0.0208672 0.001" pos="-0.0120878 -0.486623 0.801274" quat="0.986001 -0.157425 -0.0195415 0.0513555" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0974445 0.0423257 0.001" pos="-0.254298 -0.717967 0.837747" quat="0.787715 0.038055 -0.437875 -0.431652" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0763891 0.0259908 0.001" pos="0.171403 -0.42879 0.707298" quat="0.258381 0.56357 -0.0742114 0.781102" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0580608 0.0242391 0.001" pos="0.212206 -0.427205 0.562817" quat="0.783191 -0.43592 0.120267 0.426756" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0928445 0.0297748 0.001" pos="-0.00797496 -0.696671 0.613107" quat="0.158064 0.272779 -0.130741 0.939954" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0696907 0.0227034 0.001" pos="0.260786 -0.434401 0.575908" quat="0.855182 -0.384952 0.233525 0.256793" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0497676 0.01803 0.001" pos="-0.156745 -0.578968 0.837894" quat="0.677632 0.29914 0.0330777 0.670996" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.110254 0.0453146 0.001" pos="0.122115 -0.398466 0.687014" quat="0.586487 0.173608 -0.451009 0.649988" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.123876 0.0372608 0.001" pos="-0.393805 -0.677951 0.697631" quat="0.125909 0.230804 -0.112964 -0.958184" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0418238 0.015 0.001" pos="0.214248 -0.655326 0.589667" quat="0.730817 -0.0338529 -0.00109688 -0.681733" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0547592 0.0181278 0.001" pos="0.206967 -0.716535 0.571334" quat="0.973277 -0.0977933 0.128402 0.163344" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0686698 0.021845 0.001" pos="-0.238207 -0.77129 0.722374" quat="0.50997 0.22732 0.169962 -0.812015" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.117722 0.0371527 0.001" pos="-0.150984 -0.560309 0.860075" quat="0.818845 0.37989 -0.113028 0.415212" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0980975 0.0295614 0.001" pos="-0.0689292 -0.522831 0.892205" quat="0.436695 -0.692954 0.111555 -0.562732" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.056645 0.0215577 0.001" pos="0.180364 -0.44192 0.693913" quat="0.227872 0.586988 -0.119662 0.767594" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0627262 0.0235361 0.001" pos="-0.185487 -0.654316 0.808823" quat="0.435462 0.538152 -0.269706 0.669345" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0806014 0.0272541 0.001" pos="0.206733 -0.696766 0.538904" quat="0.931408 -0.299752 0.098353 0.181533" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0597863 0.0207358 0.001" pos="-0.0483356 -0.455681 0.720863" quat="0.835567 0.466006 0.151466 0.248444" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.119704 0.0394216 0.001" pos="0.120632 -0.867896 0.642613" quat="0.584945 -0.169384 -0.0197959 -0.792941" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0745752 0.0313683 0.001" pos="0.177444 -0.598549 0.644404" quat="0.775647 0.178062 -0.0673394 -0.601774" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.103049 0.0419057 0.001" pos="-0.0234568 -0.464323 0.655142" quat="0.330563 -0.420453 0.1322 -0.834548" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0878015 0.0309424 0.001" pos="-0.122934 -0.729363 0.7778" quat="0.806778 0.0485108 -0.164989 -0.565274" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0936634 0.0397586 0.001" pos="-0.379758 -0.634705 0.717103" quat="-0.00710683 -0.221016 -0.0946798 0.970638" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.123249 0.0385088 0.001" pos="0.290782 -0.514796 0.641054" quat="0.991465 -0.122885 0.043397 -0.0035133" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0951928 0.0418635 0.001" pos="0.0658475 -0.547805 0.711012" quat="0.121365 -0.295448 0.153814 -0.935052" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0632542 0.026158 0.001" pos="0.240196 -0.514751 0.654994" quat="0.882176 0.0204618 -0.215757 -0.418087" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0644782 0.0252401 0.001" pos="-0.202945 -0.691546 0.834019" quat="0.440608 0.244713 -0.550061 0.665893" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.073018 0.0223716 0.001" pos="-0.154094 -0.753782 0.823344" quat="0.854152 -0.274202 -0.241441 -0.37006" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0633382 0.0194235 0.001" pos="-0.147982 -0.751207 0.699263" quat="0.696616 0.257667 0.0914089 -0.663308" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0995695 0.0315036 0.001" pos="-0.110104 -0.601212 0.823921" quat="0.618088 -0.234429 -0.0571227 -0.748162" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0757961 0.0323341 0.001" pos="0.206717 -0.575476 0.622032" quat="0.87261 0.247434 -0.0130789 -0.420901" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0901971 0.0294764 0.001" pos="0.306623 -0.608812 0.541328" quat="0.951669 0.179493 0.233611 -0.0868052" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0786113 0.0241285 0.001" pos="-0.192669 -0.458074 0.853479" quat="-0.0274115 -0.211474 0.334101 -0.918098" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0940958 0.0283653 0.001" pos="0.28685 -0.450831 0.565307" quat="0.799652 0.52238 0.261068 -0.139714" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0864644 0.0366382 0.001" pos="0.238105 -0.562511 0.631942" quat="0.952059 0.12829 0.0603716 -0.271074" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.113766 0.0414565 0.001" pos="-0.15736 -0.333007 0.792664" quat="0.550511 0.0600373 0.247182 0.795131" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0618807 0.019463 0.001" pos="0.00285873 -0.755656 0.615189" quat="0.0629925 -0.138009 -0.204836 -0.966968" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0579617 0.0223568 0.001" pos="-0.270327 -0.70775 0.738034" quat="0.0525417 0.151211 0.0487865 -0.985898" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0901386 0.035251 0.001" pos="-0.19925 -0.735511 0.754094" quat="0.759905 -0.0420559 -0.132645 -0.634965" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0605198 0.0238388 0.001" pos="0.123814 -0.801481 0.634724" quat="0.462354 -0.332871 0.0659835 -0.81919" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0940232 0.0366249 0.001" pos="0.025673 -0.266391 0.493143" quat="0.725839 0.0998524 0.542286 0.411233" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.10769 0.0417629 0.001" pos="0.122788 -0.295934 0.501342" quat="0.863733 0.0930733 0.374639 0.323957" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0709798 0.0271048 0.001" pos="-0.0619698 -0.571929 0.820053" quat="0.721017 0.393547 -0.424217 -0.381177" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0879617 0.0333903 0.001" pos="0.125617 -0.516058 0.675136" quat="0.323837 0.237847 -0.380581 0.832896" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0419899 0.015 0.001" pos="0.0738886 -0.378373 0.614586" quat="0.905583 -0.30395 -0.294579 -0.0275059" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.116857 0.0411076 0.001" pos="-0.106357 -0.344979 0.589147" quat="0.12154 -0.0370911 0.112964 0.98544" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0492534 0.0183202 0.001" pos="-0.260068 -0.673068 0.812989" quat="0.753944 -0.316333 -0.301032 -0.490797" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0620137 0.0231891 0.001" pos="-0.182657 -0.679214 0.825387" quat="0.629178 0.42011 -0.475875 0.448537" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0412554 0.0153962 0.001" pos="0.0984987 -0.725046 0.636541" quat="0.834314 0.0345998 -0.474887 0.27786" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.122851 0.0387546 0.001" pos="-0.164318 -0.524179 0.795553" quat="0.832865 0.0338479 -0.244336 0.49547" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0649323 0.0195414 0.001" pos="0.0320393 -0.28938 0.576929" quat="0.506724 -0.119246 -0.09947 0.848007" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0724551 0.0224166 0.001" pos="0.0326396 -0.722444 0.671795" quat="0.359099 0.355256 -0.229909 0.831855" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0602673 0.0217343 0.001" pos="0.148571 -0.538251 0.671414" quat="-0.133631 0.374139 0.492392 0.774411" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0780798 0.0309196 0.001" pos="0.16685 -0.603059 0.686715" quat="0.310609 -0.476455 0.0564709 -0.820563" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0412705 0.015 0.001" pos="-0.0622553 -0.478364 0.821503" quat="0.834292 0.460842 -0.301494 -0.0261486" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0916468 0.0375479 0.001" pos="0.135403 -0.642878 0.621571" quat="0.648325 0.487125 -0.0891093 0.578311" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.056435 0.0210054 0.001" pos="0.0667239 -0.292727 0.594091" quat="0.914503 0.139778 -0.111518 0.362918" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0880833 0.0308617 0.001" pos="0.199887 -0.447653 0.620071" quat="0.703113 -0.0851069 -0.106301 0.697918" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0530338 0.0218606 0.001" pos="0.0556134 -0.425407 0.625565" quat="0.758594 -0.335076 -0.310118 -0.464851" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11253 0.0394123 0.001" pos="0.110604 -0.506501 0.694068" quat="0.219127 0.336679 -0.0638482 0.913539" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.103784 0.0424512 0.001" pos="-0.132796 -0.687426 0.813393" quat="0.836549 -0.429915 -0.122432 -0.316811" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.114326 0.038594 0.001" pos="0.25942 -0.551345 0.688133" quat="0.51951 -0.686939 0.174495 -0.477259" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0886365 0.0318076 0.001" pos="0.0682934 -0.509379 0.707597" quat="0.075787 0.317978 -0.216024 0.920043" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0421894 0.0164798 0.001" pos="-0.210441 -0.735538 0.718407" quat="0.547162 0.212024 0.177298 -0.79008" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0475652 0.0201347 0.001" pos="-0.149708 -0.698689 0.819553" quat="0.745726 -0.205205 0.0461325 -0.632184" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.099846 0.0342781 0.001" pos="-0.113261 -0.63518 0.769577" quat="0.961075 0.025841 -0.275062 0.00262778" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0507798 0.0219193 0.001" pos="-0.138409 -0.452801 0.798379" quat="0.407693 0.0717282 -0.2244 0.882205" material="leaf"/>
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
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_193" type="sphere" size="0.001" pos="243 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0016027 -0.354894 0.518001" quat="0.992783 -0.0466138 -0.110498 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0212578 0.0212578 0.0232884" pos="0 0 -0.00567694" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0159072 0.0159072 0.0214998" pos="0 0 0.00746557" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0269653 0.0013078 -0.000485686 0.0453802" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0013078 -0.000485686 0.0453802 0.00523119 -0.00194274 0.0637951" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00523119 -0.00194274 0.0637951 0.0117702 -0.00437117 0.08221" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0189012 0.0370583 0.562876" xyaxes="-0.998635 -0.0522407 0 0.0059342 -0.113438 0.993527" fovy="69.4"/>
  </worldbody>
</mujoco>
