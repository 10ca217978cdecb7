<mujoco model="hard-v1-037">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313974" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313974 0.0302947 -0.58999 0.489091" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0302947 -0.58999 0.489091 0.0745888 -0.665167 0.569983" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.0745888 -0.665167 0.569983 0.125741 -0.719834 0.597224" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.0745888 -0.665167 0.569983 0.0843051 -0.678184 0.650269" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.0302947 -0.58999 0.489091 0.0940102 -0.554114 0.607723" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="0.0940102 -0.554114 0.607723 0.172402 -0.535637 0.674642" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0940102 -0.554114 0.607723 0.152763 -0.553647 0.688532" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.313974 0.086343 -0.460136 0.471011" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.086343 -0.460136 0.471011 0.139029 -0.36157 0.516669" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.139029 -0.36157 0.516669 0.130678 -0.286629 0.539758" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.139029 -0.36157 0.516669 0.180147 -0.279091 0.512641" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.139029 -0.36157 0.516669 0.151904 -0.286345 0.514873" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.086343 -0.460136 0.471011 0.150655 -0.358524 0.530761" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.150655 -0.358524 0.530761 0.215857 -0.311219 0.572106" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.150655 -0.358524 0.530761 0.168918 -0.276028 0.557227" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.313974 -0.0589896 -0.520806 0.566211" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0589896 -0.520806 0.566211 -0.049095 -0.472501 0.746598" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.049095 -0.472501 0.746598 -0.0480077 -0.376868 0.849652" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.049095 -0.472501 0.746598 0.00815187 -0.400348 0.846745" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00848528" fromto="-0.0589896 -0.520806 0.566211 -0.151195 -0.577452 0.723462" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.151195 -0.577452 0.723462 -0.174137 -0.588429 0.844256" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.151195 -0.577452 0.723462 -0.25077 -0.575004 0.794477" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.151195 -0.577452 0.723462 -0.227306 -0.622658 0.806569" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.003" fromto="-0.0534215 -0.493622 0.667723 0.00876185 -0.380603 0.634047" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.116253 0.0363188 0.001" pos="0.0646436 -0.218085 0.553045" quat="0.303996 0.304032 0.358368 0.828688" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.118122 0.0427684 0.001" pos="0.156356 -0.573688 0.68088" quat="0.863365 0.174888 -0.0904069 0.464587" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0899252 0.0309642 0.001" pos="0.241888 -0.609171 0.655917" quat="0.871587 -0.310117 0.194249 -0.326238" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.117477 0.0365564 0.001" pos="0.28722 -0.254968 0.602618" quat="0.928437 -0.30186 -0.210857 0.0492447" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0850543 0.0259075 0.001" pos="-0.0606153 -0.357454 0.905414" quat="0.202749 0.339475 0.0852175 0.914542" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.121024 0.0441054 0.001" pos="-0.171763 -0.732404 0.855984" quat="0.694184 -0.445469 0.0615175 -0.562033" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.123231 0.05 0.001" pos="0.0831994 -0.850675 0.583859" quat="0.588218 0.0110267 0.067078 -0.80584" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0450301 0.0168585 0.001" pos="0.150078 -0.262277 0.459909" quat="0.441284 -0.538579 0.194009 0.691058" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.103192 0.0380525 0.001" pos="0.109087 -0.232199 0.442408" quat="0.579652 -0.256025 0.378531 0.674663" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0967308 0.0318788 0.001" pos="0.0770753 -0.790657 0.653025" quat="0.308382 -0.49782 0.300644 -0.752787" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.101312 0.0345047 0.001" pos="0.30826 -0.373153 0.603577" quat="0.946984 -0.0746785 -0.123668 -0.286968" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0779747 0.0276201 0.001" pos="0.135359 -0.254427 0.626852" quat="0.606335 0.396903 -0.409875 0.553921" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0898464 0.0397762 0.001" pos="0.260088 -0.284667 0.574195" quat="0.953787 0.243627 -0.0999661 0.144716" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0775733 0.0348373 0.001" pos="0.00778834 -0.401393 0.918216" quat="0.882105 -0.152788 -0.393435 -0.209178" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0875555 0.0366551 0.001" pos="0.0988361 -0.539129 0.774548" quat="0.213276 0.43772 -0.246574 0.837924" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.076603 0.0267638 0.001" pos="0.239147 -0.252687 0.50973" quat="0.641444 0.508567 0.565965 0.0979419" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.100869 0.0427073 0.001" pos="0.133371 -0.202119 0.592257" quat="0.510769 0.398925 -0.0608795 0.759123" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0556082 0.0198847 0.001" pos="-0.0320319 -0.453328 0.858932" quat="0.766193 -0.173566 -0.505615 -0.356617" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.115537 0.0496688 0.001" pos="0.101073 -0.798737 0.507445" quat="0.687618 -0.171552 0.538818 -0.455442" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.050642 0.0155886 0.001" pos="0.0931888 -0.764594 0.619735" quat="0.497768 -0.277097 0.0350448 -0.821107" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0557864 0.0170434 0.001" pos="-0.24758 -0.517139 0.826832" quat="0.529231 0.411197 0.0449016 0.740821" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.103425 0.0370004 0.001" pos="0.190394 -0.632544 0.663823" quat="0.962896 -0.161313 -0.133235 0.170463" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0828369 0.0260102 0.001" pos="0.230065 -0.227623 0.577971" quat="0.74302 -0.453702 -0.48787 0.0637055" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0590341 0.0247844 0.001" pos="-0.201051 -0.522321 0.860711" quat="0.559707 0.0259691 -0.201598 0.803376" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0874645 0.0308056 0.001" pos="0.104913 -0.779557 0.67669" quat="0.52475 -0.358017 -0.244368 -0.732629" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0494057 0.0221041 0.001" pos="0.121966 -0.274088 0.51569" quat="0.392912 -0.231711 0.028522 0.889447" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0463671 0.0157249 0.001" pos="0.138521 -0.277351 0.597565" quat="0.338747 0.434695 -0.132882 0.823792" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.105371 0.0338972 0.001" pos="-0.317632 -0.636843 0.72399" quat="0.189489 0.319979 -0.270436 -0.888016" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0710492 0.0264558 0.001" pos="0.200015 -0.694359 0.63242" quat="0.859641 -0.438861 -0.258452 0.0402526" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.100774 0.0445456 0.001" pos="0.0529136 -0.331889 0.832295" quat="0.963765 -0.0869822 0.000525398 0.252171" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.105412 0.0350104 0.001" pos="0.0944209 -0.5672 0.690299" quat="0.666531 0.319473 0.0197479 0.673264" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.067848 0.0245039 0.001" pos="0.158701 -0.71286 0.652003" quat="0.967378 0.125135 -0.0595247 -0.212079" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117075 0.0361385 0.001" pos="0.200863 -0.731155 0.497028" quat="0.905236 0.153734 0.35446 -0.176838" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0434396 0.0188396 0.001" pos="0.151584 -0.234333 0.488226" quat="0.491825 -0.117158 0.226408 0.832539" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.075137 0.0265636 0.001" pos="0.186616 -0.534833 0.573982" quat="0.951233 -0.0527592 0.286288 0.102035" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.100018 0.0384324 0.001" pos="-0.119127 -0.494931 0.867838" quat="0.819436 0.216209 -0.123253 0.516321" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0980476 0.0413321 0.001" pos="-0.170841 -0.610227 0.851709" quat="0.732709 -0.0669882 -0.625613 -0.259342" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0694923 0.0269455 0.001" pos="-0.0924712 -0.580972 0.849341" quat="0.972496 0.0288591 -0.228594 0.0341087" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0491812 0.0191141 0.001" pos="0.117116 -0.559326 0.698435" quat="0.431843 -0.480266 -0.381219 -0.661459" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.123394 0.0432483 0.001" pos="0.0665863 -0.561828 0.788135" quat="0.19196 -0.444228 -0.290923 -0.825334" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0609402 0.022587 0.001" pos="0.070267 -0.433236 0.830078" quat="0.976752 -0.174644 -0.000768378 -0.124318" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0755619 0.0325173 0.001" pos="0.00378334 -0.708367 0.678672" quat="0.18179 -0.149615 -0.0644999 -0.969746" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.120919 0.05 0.001" pos="-0.21379 -0.584746 0.91353" quat="0.704754 -0.241274 -0.615019 -0.258573" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.100269 0.0375946 0.001" pos="-0.112787 -0.320874 0.777916" quat="0.461245 -0.0885753 0.183746 0.863507" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.116719 0.0453269 0.001" pos="-0.215297 -0.550819 0.907059" quat="0.524405 0.468422 -0.23428 0.671337" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0796028 0.0333247 0.001" pos="-0.176554 -0.666007 0.867216" quat="0.831559 -0.186302 -0.35442 -0.38495" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0602278 0.0255762 0.001" pos="0.24118 -0.253714 0.54856" quat="0.777487 0.54879 -0.102743 0.28946" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0691288 0.0210412 0.001" pos="-0.236987 -0.613574 0.76862" quat="0.180524 -0.0761196 0.312871 -0.92937" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.082892 0.0252465 0.001" pos="0.180706 -0.707948 0.677352" quat="0.813645 -0.344565 -0.453305 -0.117353" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.118858 0.05 0.001" pos="0.267302 -0.225631 0.545121" quat="0.957388 -0.120243 -0.145471 0.218606" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.122237 0.05 0.001" pos="-0.0654209 -0.440687 0.963023" quat="0.647133 -0.135087 -0.618791 -0.424343" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.048549 0.0154989 0.001" pos="0.108282 -0.597545 0.695905" quat="0.57565 -0.126264 -0.420888 -0.689593" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0545418 0.0183285 0.001" pos="0.271234 -0.348833 0.573722" quat="0.961825 -0.100836 -0.00990099 -0.254219" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0711978 0.0234245 0.001" pos="-0.0451445 -0.337892 0.844476" quat="0.426147 -0.233945 -0.535109 0.690889" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114322 0.0361525 0.001" pos="-0.0189897 -0.432378 0.958173" quat="0.740652 -0.252885 -0.467473 -0.411039" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0691791 0.0275539 0.001" pos="0.113341 -0.500115 0.709735" quat="0.502191 0.359332 -0.285096 0.733079" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0643328 0.0243221 0.001" pos="-0.00986025 -0.425981 0.91963" quat="0.561908 -0.265964 -0.556699 -0.551007" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.105596 0.0380781 0.001" pos="-0.240662 -0.609983 0.909446" quat="0.73601 -0.0140568 -0.643637 -0.209337" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.122928 0.0372043 0.001" pos="-0.0689619 -0.394077 0.96093" quat="0.0666885 0.464768 -0.077288 0.879528" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.111851 0.0479604 0.001" pos="0.264911 -0.238488 0.529269" quat="0.953647 0.199911 -0.0118329 0.224619" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.112398 0.05 0.001" pos="0.0720876 -0.358216 0.85454" quat="0.974107 0.152308 -0.0679122 0.152663" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0707674 0.0258689 0.001" pos="0.248827 -0.262581 0.548123" quat="0.957438 -0.250015 -0.00243082 0.144218" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0990245 0.0417298 0.001" pos="0.162563 -0.580919 0.778826" quat="0.353361 -0.576186 -0.102933 -0.729761" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0659604 0.0231428 0.001" pos="0.195717 -0.718074 0.556579" quat="0.93987 0.221349 0.255472 -0.048814" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0693013 0.0218476 0.001" pos="0.0315289 -0.362113 0.870358" quat="0.984142 0.0575993 -0.129499 0.10666" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0875303 0.028323 0.001" pos="0.213428 -0.330823 0.438382" quat="0.902493 0.0803546 0.421647 0.0355494" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0752907 0.0230609 0.001" pos="-0.103157 -0.397965 0.917959" quat="-0.0489337 -0.438413 0.358322 -0.822803" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.086049 0.0337702 0.001" pos="0.266197 -0.289572 0.492747" quat="0.905946 0.0532361 0.390414 0.154937" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0849568 0.0294494 0.001" pos="0.0836785 -0.804548 0.590913" quat="0.558693 0.149613 -0.198222 -0.79132" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0434857 0.015 0.001" pos="0.17619 -0.478757 0.687712" quat="0.714856 0.146171 -0.016527 0.683624" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0898211 0.0303122 0.001" pos="0.0901585 -0.628694 0.710482" quat="0.446111 -0.398929 -0.00167138 -0.801148" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0865391 0.0295653 0.001" pos="0.137594 -0.208433 0.453422" quat="0.527656 -0.109719 0.398313 0.742218" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.073259 0.032254 0.001" pos="0.205448 -0.26493 0.553683" quat="0.931272 0.20204 -0.0665504 0.295776" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0945016 0.0373441 0.001" pos="0.137699 -0.783487 0.514219" quat="0.772212 -0.0441775 0.484109 -0.409115" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0887384 0.0335024 0.001" pos="-0.171115 -0.684367 0.858261" quat="0.792864 -0.298372 -0.202613 -0.491212" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0671761 0.0291775 0.001" pos="-0.250555 -0.576779 0.822728" quat="0.0372472 0.0526883 0.427585 0.90167" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0825588 0.0253751 0.001" pos="-0.225868 -0.662903 0.813099" quat="0.395456 -0.207446 0.361175 -0.818617" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0699022 0.0295651 0.001" pos="0.164323 -0.614386 0.616044" quat="0.814891 0.407736 -0.161901 -0.378803" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0838087 0.033433 0.001" pos="-0.261269 -0.553406 0.86707" quat="0.502456 0.263164 -0.205557 0.797514" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0407124 0.0162217 0.001" pos="0.177005 -0.278462 0.503046" quat="0.798164 -0.0514422 0.462688 0.382372" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0813276 0.0324722 0.001" pos="-0.267682 -0.577832 0.839023" quat="0.058566 -0.00213009 -0.556128 0.829028" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0453522 0.0185689 0.001" pos="-0.124059 -0.618065 0.848432" quat="0.901714 -0.271468 -0.106366 -0.319223" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.105074 0.0406702 0.001" pos="-0.0819633 -0.438696 0.900196" quat="0.0129295 -0.492165 0.000321822 -0.870406" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0437659 0.0186048 0.001" pos="0.171466 -0.480624 0.695285" quat="0.653528 0.254817 0.00911444 0.712661" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0509201 0.0160765 0.001" pos="-0.250597 -0.662471 0.763248" quat="0.445248 0.190199 0.151828 -0.8617" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0716539 0.0256041 0.001" pos="-0.269445 -0.654113 0.790384" quat="0.539528 0.0676914 -0.186546 -0.818247" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0662131 0.0245183 0.001" pos="0.116819 -0.235831 0.518666" quat="0.393177 -0.213814 0.0404015 0.893344" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.090862 0.0292502 0.001" pos="0.050397 -0.58967 0.697411" quat="0.518714 0.266052 -0.0125622 0.8124" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0533546 0.0169023 0.001" pos="0.215686 -0.245992 0.551668" quat="0.701861 0.0783893 0.285373 0.647927" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0918337 0.0284671 0.001" pos="-0.146645 -0.36493 0.828176" quat="0.15567 0.125144 0.423619 0.883546" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0432989 0.0182444 0.001" pos="0.129839 -0.299612 0.476616" quat="0.384448 -0.413121 -0.0195113 0.825318" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.120788 0.0480383 0.001" pos="0.0655679 -0.200291 0.592692" quat="0.278665 0.215399 0.21204 0.911585" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0473162 0.0192865 0.001" pos="0.00556143 -0.373354 0.816284" quat="0.938538 -0.226892 -0.0312162 0.258249" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.113898 0.0350692 0.001" pos="-0.267183 -0.506066 0.787819" quat="0.372514 0.142616 0.000489308 0.917003" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0889491 0.0321652 0.001" pos="-0.0743677 -0.348355 0.80975" quat="0.47746 0.109485 0.0704465 0.868955" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0600095 0.0227542 0.001" pos="0.0393253 -0.355875 0.79901" quat="0.858948 0.14748 0.327695 0.364793" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.07502 0.0327761 0.001" pos="0.20732 -0.265149 0.552121" quat="0.944043 -0.135702 -0.156663 0.256561" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.103387 0.0438126 0.001" pos="0.276559 -0.290926 0.462602" quat="0.973822 0.0380585 0.222386 0.0277006" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0665471 0.0291982 0.001" pos="0.0563558 -0.254799 0.529127" quat="0.197239 -0.0734701 -0.0334501 0.977026" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0718907 0.0304033 0.001" pos="-0.250629 -0.701838 0.779429" quat="0.602086 0.057317 0.185662 -0.774427" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.105614 0.0366512 0.001" pos="-0.0764095 -0.401504 0.92072" quat="-0.0251323 0.447033 0.182327 0.875378" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0602801 0.0198464 0.001" pos="-0.194496 -0.646388 0.870031" quat="0.823978 -0.19744 -0.440429 -0.296817" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0982457 0.029712 0.001" pos="-0.203159 -0.695728 0.845698" quat="0.59984 -0.056826 -0.0124726 -0.798002" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0451188 0.0160673 0.001" pos="-0.0207886 -0.355935 0.824203" quat="0.574319 -0.10315 -0.0662041 0.809404" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0533138 0.0224874 0.001" pos="0.240881 -0.274204 0.48175" quat="0.968959 -0.075114 0.229102 0.0546701" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.070207 0.0276084 0.001" pos="0.178532 -0.452604 0.692758" quat="0.635886 0.362795 0.203687 0.650032" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.124863 0.05 0.001" pos="0.157429 -0.301053 0.675272" quat="0.515971 0.435123 -0.387153 0.628135" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.109043 0.0338547 0.001" pos="0.228221 -0.226586 0.584099" quat="0.840826 0.430277 -0.0499088 0.324626" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.053075 0.0201356 0.001" pos="-0.237696 -0.569143 0.841124" quat="0.109194 0.0935113 0.387748 0.910485" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.072028 0.0311219 0.001" pos="0.0886173 -0.42917 0.853142" quat="0.986055 -0.027789 -0.0520128 -0.15562" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0451489 0.0155548 0.001" pos="-0.211409 -0.678744 0.821387" quat="0.663469 -0.438131 0.193848 -0.574693" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0507925 0.0192683 0.001" pos="0.225488 -0.271433 0.465585" quat="0.917622 0.0504189 0.392013 0.0418789" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.120117 0.0397558 0.001" pos="0.0992606 -0.827719 0.53001" quat="0.529243 0.401478 -0.128182 -0.736401" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.11981 0.0471759 0.001" pos="0.26259 -0.535623 0.620018" quat="0.966021 0.169783 0.191524 0.0359881" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0993723 0.0382371 0.001" pos="-0.175674 -0.674155 0.894678" quat="0.693014 -0.495432 -0.214134 -0.477938" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.048141 0.0209697 0.001" pos="0.0033046 -0.394294 0.872813" quat="0.910851 -0.278877 -0.274919 -0.130375" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0761228 0.0246065 0.001" pos="0.219225 -0.496359 0.612314" quat="0.904435 -0.194513 0.2179 0.310936" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0437909 0.015 0.001" pos="0.22984 -0.274865 0.530678" quat="0.88097 -0.431993 -0.188997 0.0394259" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.117279 0.0481353 0.001" pos="0.0989076 -0.237176 0.410789" quat="0.428435 -0.35416 0.27198 0.78552" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.102851 0.0359176 0.001" pos="0.243363 -0.237105 0.58819" quat="0.894211 0.0294612 -0.345586 0.283002" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.112386 0.0354547 0.001" pos="-0.138817 -0.654009 0.874475" quat="0.716655 0.458167 -0.522426 0.0596707" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.11151 0.036699 0.001" pos="-0.209834 -0.530283 0.890666" quat="0.597451 0.431818 -0.368019 0.566699" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.109375 0.0423837 0.001" pos="0.264506 -0.578414 0.642163" quat="0.973249 0.103264 0.166568 -0.119905" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.112179 0.0417468 0.001" pos="0.134483 -0.436579 0.711609" quat="0.680276 0.200998 -0.0781159 0.700515" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.071649 0.0273171 0.001" pos="-0.28968 -0.647261 0.755442" quat="0.164899 0.272374 -0.0320418 -0.947414" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0868635 0.0388521 0.001" pos="-0.139107 -0.413391 0.851752" quat="0.119519 0.202088 -0.412 0.880415" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.111709 0.0375694 0.001" pos="0.273123 -0.243576 0.503181" quat="0.94785 -0.156266 0.171129 0.218806" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0824513 0.0259172 0.001" pos="-0.0955218 -0.306591 0.80682" quat="0.445392 -0.241397 -0.064193 0.859786" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0403156 0.0180604 0.001" pos="0.00139117 -0.379601 0.869641" quat="0.720428 0.654182 -0.15966 0.165944" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0660213 0.0227354 0.001" pos="-0.136402 -0.52574 0.87905" quat="0.850982 -0.0932788 -0.298564 0.421886" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0519068 0.0201283 0.001" pos="-0.190403 -0.666975 0.759486" quat="0.63585 -0.301247 0.361208 -0.611943" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0561547 0.0220986 0.001" pos="-0.264835 -0.640301 0.805861" quat="0.447286 -0.374175 0.340672 -0.737476" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0647903 0.0261018 0.001" pos="-0.181344 -0.68236 0.794313" quat="0.710473 -0.340427 0.138451 -0.60014" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.078917 0.0328264 0.001" pos="0.172557 -0.641573 0.686193" quat="0.725941 0.369537 -0.334341 -0.473992" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.108284 0.0471707 0.001" pos="0.225395 -0.306486 0.414666" quat="0.876046 -0.10877 0.445931 0.147844" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.10863 0.0469923 0.001" pos="0.0550569 -0.471721 0.936132" quat="0.790154 -0.255647 -0.307173 -0.4647" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.106845 0.0456568 0.001" pos="0.13037 -0.442553 0.710234" quat="0.584871 0.386507 0.116631 0.703517" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0955161 0.0301152 0.001" pos="0.0555087 -0.580836 0.723317" quat="0.40547 -0.285589 -0.539969 -0.680049" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.117972 0.0447647 0.001" pos="0.275591 -0.234332 0.585236" quat="0.844443 0.398585 -0.174205 0.312569" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0448053 0.0197744 0.001" pos="-0.0399806 -0.375968 0.803762" quat="0.502372 -0.216174 -0.319413 0.773865" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.124287 0.0393903 0.001" pos="0.135762 -0.366673 0.802217" quat="0.937623 -0.280969 0.120979 0.165177" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.103341 0.0385887 0.001" pos="0.292765 -0.276195 0.501203" quat="0.988889 0.130388 0.0565154 0.0436298" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.118414 0.0410112 0.001" pos="0.119353 -0.226226 0.421159" quat="0.475896 -0.323228 0.192609 0.794952" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.112365 0.0424308 0.001" pos="-0.164882 -0.360996 0.821092" quat="0.200282 0.0512624 0.0732114 0.975653" material="leaf"/>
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
    <body name="avocado" pos="0.0315857 -0.376477 0.525219" quat="0.999625 0.014535 -0.0232136 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0180934 0.0180934 0.0287091" pos="0 0 -0.00317896" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157769 0.0157769 0.0277075" pos="0 0 0.00418055" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0298881 -0.00197175 -0.000105082 0.05654" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00197175 -0.000105082 0.05654 -0.00788699 -0.000420328 0.083192" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00788699 -0.000420328 0.083192 -0.0177457 -0.000945739 0.109844" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0260299 -0.0100922 0.549155" xyaxes="-0.999885 -0.0151619 0 0.000988298 -0.0651755 0.997873" fovy="69.4"/>
  </worldbody>
</mujoco>
