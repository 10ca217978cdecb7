<mujoco model="hard-v1-141">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.28651" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.28651 0.0401207 -0.584946 0.498938" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0401207 -0.584946 0.498938 0.135375 -0.703317 0.594938" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.135375 -0.703317 0.594938 0.229325 -0.793262 0.619687" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.135375 -0.703317 0.594938 0.171555 -0.808445 0.648651" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.135375 -0.703317 0.594938 0.169419 -0.772358 0.714329" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0401207 -0.584946 0.498938 0.121236 -0.581262 0.6495" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.121236 -0.581262 0.6495 0.199101 -0.591621 0.717687" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.121236 -0.581262 0.6495 0.176424 -0.52223 0.756833" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.121236 -0.581262 0.6495 0.15997 -0.643687 0.763849" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0401207 -0.584946 0.498938 0.130865 -0.598192 0.647417" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.130865 -0.598192 0.647417 0.182167 -0.557097 0.734203" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.130865 -0.598192 0.647417 0.146429 -0.642652 0.747264" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.28651 0.0814082 -0.475061 0.42239" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0814082 -0.475061 0.42239 0.145058 -0.407497 0.458066" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.145058 -0.407497 0.458066 0.158396 -0.344274 0.497248" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.145058 -0.407497 0.458066 0.203577 -0.355894 0.456071" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0814082 -0.475061 0.42239 0.165689 -0.481665 0.463201" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="0.165689 -0.481665 0.463201 0.230681 -0.453953 0.477202" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.165689 -0.481665 0.463201 0.211146 -0.455308 0.509388" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.28651 -0.013159 -0.43729 0.502808" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="-0.013159 -0.43729 0.502808 -0.00452523 -0.326888 0.612862" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="-0.00452523 -0.326888 0.612862 0.0402543 -0.289175 0.69686" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.00452523 -0.326888 0.612862 -0.00514069 -0.228564 0.64627" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="-0.013159 -0.43729 0.502808 -0.000962315 -0.445748 0.64643" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.000962315 -0.445748 0.64643 -0.0106051 -0.489554 0.73787" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.000962315 -0.445748 0.64643 0.0348715 -0.412921 0.735314" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.000962315 -0.445748 0.64643 0.0290569 -0.484076 0.743555" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.012" fromto="0.01 -0.5 0.28651 -0.0895362 -0.542605 0.489942" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00848528" fromto="-0.0895362 -0.542605 0.489942 -0.224427 -0.573863 0.553325" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.224427 -0.573863 0.553325 -0.310055 -0.566399 0.633105" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.224427 -0.573863 0.553325 -0.315782 -0.62918 0.579466" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.224427 -0.573863 0.553325 -0.342276 -0.554047 0.571242" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0895362 -0.542605 0.489942 -0.211682 -0.540921 0.566439" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.211682 -0.540921 0.566439 -0.276435 -0.490763 0.615905" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.211682 -0.540921 0.566439 -0.311481 -0.539813 0.591924" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="0.000474014 -0.444432 0.649992 -0.00831771 -0.355326 0.620628" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.10206 0.0326816 0.001" pos="0.000787334 -0.406977 0.81985" quat="0.716553 0.18716 -0.339658 0.579789" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0831676 0.0252708 0.001" pos="0.154955 -0.569138 0.791271" quat="0.428645 0.458014 -0.406198 0.664447" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0512897 0.0207303 0.001" pos="-0.300538 -0.528261 0.657823" quat="0.385395 -0.320839 -0.267794 -0.82269" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.111939 0.05 0.001" pos="0.263673 -0.645683 0.722224" quat="0.921271 0.22956 -0.16323 -0.268174" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0772773 0.0305705 0.001" pos="-0.385288 -0.587037 0.58593" quat="0.0964224 0.256963 -0.0695154 -0.959083" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0791306 0.0318456 0.001" pos="0.112936 -0.879803 0.63042" quat="0.432294 0.0418643 0.137806 -0.890157" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.109606 0.0358015 0.001" pos="0.145296 -0.439954 0.738882" quat="0.576551 0.177471 0.172343 0.778711" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0601798 0.0182978 0.001" pos="-0.304405 -0.625806 0.672734" quat="0.256159 -0.648187 0.356734 -0.622075" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0783031 0.0307419 0.001" pos="0.239464 -0.372074 0.4754" quat="0.99327 -0.032545 -0.0428666 0.102554" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0753196 0.0232535 0.001" pos="0.136218 -0.442013 0.767139" quat="0.522957 -0.0627312 -0.207971 0.824214" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0454095 0.0157959 0.001" pos="0.108529 -0.312824 0.510421" quat="0.137967 0.261192 0.606794 0.737932" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.118341 0.0465979 0.001" pos="0.101543 -0.462491 0.765903" quat="0.480665 -0.0456697 -0.443776 0.754943" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0471472 0.0203711 0.001" pos="0.144313 -0.744287 0.763766" quat="0.273771 0.472295 -0.00746461 0.837813" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0914619 0.0322317 0.001" pos="0.0977974 -0.747939 0.787132" quat="0.123475 0.391692 -0.0206546 0.91154" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.108135 0.0400829 0.001" pos="-0.260184 -0.499122 0.710055" quat="0.4555 0.634622 -0.00494448 0.6243" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.117024 0.05 0.001" pos="-0.374588 -0.54289 0.560085" quat="0.146165 0.128863 0.115622 -0.973993" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.112771 0.0497819 0.001" pos="-0.338627 -0.623541 0.664888" quat="0.412826 -0.340892 -0.0623764 -0.842304" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0655967 0.0232484 0.001" pos="-0.0581259 -0.53784 0.697351" quat="0.386471 0.194275 -0.231511 -0.871378" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0704722 0.0303575 0.001" pos="-0.257613 -0.462034 0.694173" quat="0.779427 0.0509759 -0.570883 0.252957" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.121054 0.0423657 0.001" pos="0.241318 -0.406775 0.360525" quat="0.824608 0.104285 0.508717 0.224394" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0953877 0.0375127 0.001" pos="0.0443495 -0.393943 0.74888" quat="0.77118 0.351462 -0.222101 0.482106" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0807904 0.0266037 0.001" pos="0.193161 -0.869783 0.640583" quat="0.60241 0.145546 -0.378954 -0.68725" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0787706 0.0240087 0.001" pos="0.10897 -0.448959 0.69036" quat="0.991849 0.0682112 0.00090635 -0.107619" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0459148 0.0198731 0.001" pos="-0.267946 -0.559717 0.668163" quat="0.804401 -0.0245244 -0.589237 0.0716727" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.103478 0.0365083 0.001" pos="-0.0293343 -0.583219 0.738769" quat="0.488574 0.185836 -0.379262 -0.763492" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.119583 0.0411285 0.001" pos="0.0314812 -0.197343 0.765689" quat="0.772927 0.195983 -0.507455 0.326594" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0916384 0.0332695 0.001" pos="-0.307904 -0.415768 0.550009" quat="0.572846 0.0485068 0.560562 0.596041" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0575056 0.0212647 0.001" pos="-0.288266 -0.545702 0.698383" quat="0.748161 0.287894 -0.468124 0.371796" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0708412 0.0215616 0.001" pos="0.0617854 -0.519466 0.69728" quat="0.877999 -0.348586 0.0796013 -0.318229" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0676582 0.0293491 0.001" pos="-0.0770802 -0.218004 0.661053" quat="0.211746 0.138312 -0.0136082 0.967392" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0922334 0.034615 0.001" pos="0.203247 -0.895456 0.639061" quat="0.581031 -0.202019 0.115688 -0.779877" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0712932 0.0316235 0.001" pos="0.230597 -0.392437 0.524932" quat="0.702651 -0.305771 -0.558606 0.317405" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0568124 0.0220422 0.001" pos="0.0781485 -0.346492 0.691646" quat="0.923327 -0.0728861 -0.123542 -0.356219" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0610119 0.0263246 0.001" pos="0.194212 -0.497487 0.560837" quat="0.696903 -0.124213 -0.57702 -0.407364" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0530373 0.0168949 0.001" pos="0.113059 -0.821218 0.659015" quat="0.304054 -0.217879 0.0713116 -0.924659" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108545 0.0347639 0.001" pos="0.208698 -0.739429 0.709734" quat="0.825888 -0.190702 0.291572 -0.443313" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.101161 0.0414674 0.001" pos="0.0705966 -0.268842 0.487515" quat="0.340332 -0.0790723 -0.0935065 0.932297" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0430856 0.0191491 0.001" pos="0.122997 -0.626639 0.802786" quat="0.230188 0.378095 -0.204015 0.873176" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0456869 0.01744 0.001" pos="-0.00737353 -0.190498 0.599058" quat="0.693951 -0.00598504 0.556586 0.456737" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0824235 0.0257989 0.001" pos="-0.339207 -0.515257 0.489865" quat="0.436136 -0.304435 0.332925 0.778631" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.101927 0.0351037 0.001" pos="0.283832 -0.417236 0.379741" quat="0.843635 -0.124764 0.456497 0.253623" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0447339 0.015 0.001" pos="0.222721 -0.50284 0.728031" quat="0.916072 0.293264 0.230392 0.147403" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0909471 0.0312929 0.001" pos="0.0138224 -0.586478 0.710053" quat="0.771779 0.120538 0.00982368 -0.624284" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0614555 0.0214046 0.001" pos="-0.0852485 -0.499796 0.743806" quat="0.067801 -0.0709106 0.145819 -0.984435" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0400636 0.0166717 0.001" pos="0.135905 -0.581997 0.738702" quat="0.673299 0.128126 -0.389744 0.615103" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0903247 0.036101 0.001" pos="0.136978 -0.308644 0.669954" quat="0.927819 0.360739 0.0398271 -0.0862178" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0618607 0.0230685 0.001" pos="0.186892 -0.58967 0.808919" quat="0.827149 -0.0160011 -0.39536 0.399073" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0774562 0.0256313 0.001" pos="0.29474 -0.493501 0.530872" quat="0.820181 -0.416812 -0.17593 -0.35017" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0421654 0.0184725 0.001" pos="-0.322553 -0.566391 0.547367" quat="0.352144 0.306069 0.229872 -0.854093" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0785337 0.0254157 0.001" pos="-0.304767 -0.654038 0.633235" quat="0.540046 0.262786 -0.565446 -0.565301" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102443 0.034639 0.001" pos="0.280527 -0.397699 0.39115" quat="0.932921 0.168439 0.267824 -0.171922" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.100875 0.0440577 0.001" pos="0.126262 -0.736107 0.684067" quat="0.46479 0.477158 -0.448927 -0.595613" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.107401 0.037966 0.001" pos="9.27537e-05 -0.295859 0.743625" quat="0.580124 0.146242 0.140348 0.788905" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0461509 0.019779 0.001" pos="0.167037 -0.580349 0.736196" quat="0.852541 0.0161662 -0.326966 0.407437" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.106798 0.0352526 0.001" pos="0.168223 -0.688711 0.767451" quat="0.611052 -0.299618 -0.10783 -0.724718" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.109932 0.0408727 0.001" pos="0.160189 -0.530277 0.784236" quat="0.715792 0.265125 -0.230326 0.603573" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.104215 0.0464647 0.001" pos="0.26318 -0.544317 0.674782" quat="0.947026 0.301131 0.111446 0.00643698" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0430414 0.01518 0.001" pos="-0.369435 -0.563924 0.617971" quat="0.286817 -0.375456 -0.394576 -0.788085" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0522542 0.0233674 0.001" pos="0.0855716 -0.334001 0.718311" quat="0.774059 -0.487589 0.0466492 -0.40114" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0793326 0.0331874 0.001" pos="-0.333616 -0.555508 0.643026" quat="0.249981 0.424592 -0.363642 0.790567" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0798676 0.0257721 0.001" pos="-0.0387106 -0.463008 0.806512" quat="0.133071 0.353728 -0.0341461 0.925204" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0763372 0.0258574 0.001" pos="0.0265019 -0.565 0.707584" quat="0.699413 0.193873 -0.0958031 -0.681217" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0841859 0.0257624 0.001" pos="-0.101969 -0.46178 0.710691" quat="0.0199591 0.112979 0.00754806 0.993368" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.106981 0.0371381 0.001" pos="0.342541 -0.763424 0.585467" quat="0.955575 0.225728 0.167668 0.0883845" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0790459 0.0310202 0.001" pos="0.248289 -0.800247 0.60765" quat="0.967818 -0.170853 0.15434 -0.101569" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.109087 0.0407766 0.001" pos="0.208202 -0.900995 0.677523" quat="0.643567 -0.0266379 -0.333621 -0.688338" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0472142 0.0205415 0.001" pos="-0.308518 -0.476383 0.568067" quat="0.204966 -0.347281 0.0296091 0.914608" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.124512 0.0414143 0.001" pos="0.244726 -0.85611 0.735169" quat="0.619665 -0.449002 -0.251421 -0.592621" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0593243 0.0197287 0.001" pos="0.11243 -0.284163 0.679842" quat="0.988109 0.0958566 0.118061 0.0226746" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.112299 0.0410244 0.001" pos="-0.370773 -0.555748 0.507117" quat="0.155836 -0.254746 -0.0877496 0.950326" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0980526 0.0341227 0.001" pos="-0.357241 -0.559237 0.625555" quat="0.240862 -0.144087 0.183848 -0.942032" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0761507 0.0248209 0.001" pos="0.225647 -0.409185 0.539377" quat="0.787098 0.0506932 -0.447115 0.421894" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0901337 0.0331965 0.001" pos="-0.00709734 -0.408225 0.798315" quat="0.489344 0.342034 -0.172249 0.783509" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.108035 0.041215 0.001" pos="-0.10706 -0.186061 0.695109" quat="0.291274 0.0292487 -0.630487 0.718882" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0508183 0.0165929 0.001" pos="-0.306001 -0.656468 0.626767" quat="0.640536 -0.151024 -0.489098 -0.572441" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0524647 0.0179866 0.001" pos="0.0915924 -0.460925 0.753793" quat="0.955457 0.224878 -0.0351921 0.187865" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.10743 0.0434208 0.001" pos="0.089408 -0.567993 0.821609" quat="0.350665 0.386752 -0.0246253 0.852555" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0760982 0.0258308 0.001" pos="0.129955 -0.868586 0.600935" quat="0.532243 0.100426 0.282126 -0.791857" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0966955 0.0295088 0.001" pos="-0.260299 -0.388469 0.585394" quat="0.693317 -0.232423 -0.071751 0.678338" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0818777 0.0325509 0.001" pos="0.216669 -0.367949 0.474789" quat="0.720829 -0.181005 -0.181682 0.64392" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0691248 0.0218979 0.001" pos="-0.312408 -0.605957 0.503156" quat="0.270382 0.364101 0.0319502 -0.890676" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0874393 0.0380646 0.001" pos="0.213845 -0.334374 0.3626" quat="0.756004 -0.209693 0.507672 0.356029" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0932193 0.0303009 0.001" pos="0.17801 -0.639714 0.678177" quat="0.82596 -0.0292962 -0.419839 0.375055" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0849389 0.0366842 0.001" pos="-0.372607 -0.529188 0.570386" quat="0.255293 -0.19778 0.212627 0.922225" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.121024 0.05 0.001" pos="0.103805 -0.55378 0.841006" quat="0.52439 0.261412 -0.277572 0.761336" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0584648 0.0227078 0.001" pos="-0.30739 -0.560597 0.622847" quat="0.209321 0.445194 -0.29769 0.818149" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.105574 0.0471174 0.001" pos="0.237052 -0.345349 0.437821" quat="0.754283 0.0648485 0.254878 0.601573" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0451487 0.0199812 0.001" pos="0.201857 -0.664971 0.744039" quat="0.980421 -0.0320946 0.0238732 -0.192808" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.103453 0.0429985 0.001" pos="0.259855 -0.636032 0.735184" quat="0.995834 0.0656663 -0.0608583 -0.0173153" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.120905 0.03636 0.001" pos="0.0609589 -0.567419 0.798438" quat="0.218157 -0.393676 -0.37332 -0.811208" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118163 0.0435067 0.001" pos="0.000456257 -0.362995 0.795221" quat="0.357832 -0.492409 -0.0467709 -0.792024" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.114721 0.0463056 0.001" pos="0.0998894 -0.423758 0.788393" quat="0.42014 0.18475 0.0736537 0.885395" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.110985 0.0408446 0.001" pos="-0.327022 -0.713078 0.672777" quat="0.624769 -0.255059 -0.321575 -0.664228" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.119229 0.0434529 0.001" pos="0.327845 -0.538571 0.4955" quat="0.927252 0.176085 -0.137294 -0.30058" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0551377 0.0200945 0.001" pos="-0.336601 -0.598164 0.612764" quat="0.503685 -0.138779 -0.0855163 -0.848369" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.084052 0.0334393 0.001" pos="0.213507 -0.356829 0.499013" quat="0.613146 -0.368739 -0.295339 0.633134" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0830319 0.0280978 0.001" pos="0.245751 -0.306926 0.473073" quat="0.968497 -0.0869393 0.108783 0.20645" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0916693 0.0364966 0.001" pos="0.324653 -0.771999 0.576807" quat="0.972159 -0.0418213 0.201969 0.111209" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0538996 0.0191544 0.001" pos="-0.0285647 -0.472544 0.711553" quat="0.229029 -0.454572 0.0776961 -0.857248" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0531104 0.023569 0.001" pos="0.205537 -0.634874 0.698113" quat="0.951024 -0.253222 0.124796 -0.125931" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0823684 0.0266273 0.001" pos="0.115093 -0.452117 0.703922" quat="0.987038 -0.0779541 0.00256788 -0.140258" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0706684 0.0254442 0.001" pos="-0.252471 -0.516438 0.680617" quat="0.379117 -0.580897 -0.360595 -0.623538" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0868375 0.0383708 0.001" pos="0.20379 -0.275973 0.505603" quat="0.676244 0.303403 -0.0570911 0.668866" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0432395 0.0176832 0.001" pos="0.123027 -0.79167 0.663399" quat="0.462688 0.110465 -0.203459 -0.855758" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0867416 0.0343812 0.001" pos="0.278099 -0.472342 0.557676" quat="0.883232 0.0552155 -0.46307 -0.0491754" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.102577 0.0331931 0.001" pos="0.261121 -0.333391 0.538215" quat="0.905942 -0.0218032 -0.386817 0.170782" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.04991 0.0203442 0.001" pos="-0.333541 -0.504324 0.541533" quat="0.55791 0.0841343 0.447026 0.694137" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.10347 0.046473 0.001" pos="0.109792 -0.435202 0.724792" quat="0.462187 0.30174 0.406511 0.72807" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0745534 0.0298502 0.001" pos="0.182921 -0.57888 0.796894" quat="0.747748 0.383431 -0.120151 0.528599" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0434959 0.0156657 0.001" pos="0.208089 -0.508347 0.714883" quat="0.846467 -0.071153 0.152634 0.505107" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0964575 0.0322743 0.001" pos="-0.0699832 -0.498644 0.78068" quat="0.0941362 -0.274176 0.0419905 -0.95614" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.101125 0.0404605 0.001" pos="0.302606 -0.533466 0.479161" quat="0.918758 -0.224051 0.0493331 -0.321327" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0528465 0.0209298 0.001" pos="0.245001 -0.823538 0.678346" quat="0.778067 -0.100692 -0.509939 -0.352753" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0958783 0.0368722 0.001" pos="0.207359 -0.372889 0.579987" quat="0.861255 -0.0248894 -0.505506 -0.0456534" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0556564 0.0218803 0.001" pos="0.157881 -0.824732 0.582568" quat="0.398962 0.575286 -0.155966 -0.696814" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.107352 0.0426398 0.001" pos="0.0961871 -0.541126 0.739686" quat="0.960715 -0.077256 -0.0606173 -0.259585" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.102597 0.0416025 0.001" pos="0.102643 -0.272001 0.431612" quat="0.503278 -0.161021 0.195199 0.826245" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0578504 0.0241882 0.001" pos="-0.249405 -0.430152 0.641647" quat="0.816194 0.00522614 -0.23116 0.529496" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0807824 0.0359157 0.001" pos="0.171565 -0.484684 0.642876" quat="0.823639 -0.115979 0.133505 0.538836" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0541138 0.019886 0.001" pos="0.225207 -0.741895 0.557669" quat="0.896017 -0.241706 0.360382 0.0941138" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0990003 0.0335972 0.001" pos="0.252898 -0.52207 0.655672" quat="0.945406 -0.100479 0.16911 0.259834" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0894374 0.0397712 0.001" pos="0.0941313 -0.370183 0.657628" quat="0.917388 0.204056 0.198216 0.278335" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.094363 0.0399146 0.001" pos="0.290087 -0.516256 0.479948" quat="0.823572 -0.510147 0.175921 -0.174732" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.122165 0.05 0.001" pos="0.29925 -0.785965 0.724042" quat="0.896286 0.0593683 -0.439472 0.00328689" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0472128 0.0193679 0.001" pos="0.22117 -0.838348 0.658042" quat="0.596906 -0.321233 -0.138931 -0.721949" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.121028 0.05 0.001" pos="0.163499 -0.701077 0.769504" quat="0.636341 -0.249622 -0.154487 -0.713367" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0734956 0.0316257 0.001" pos="0.0531537 -0.186015 0.59994" quat="0.908867 0.0552326 0.289582 0.295048" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0556445 0.0246182 0.001" pos="-0.363342 -0.617069 0.53096" quat="0.119919 -0.348165 0.119681 0.921996" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0868613 0.0318206 0.001" pos="0.145694 -0.672805 0.730477" quat="0.404614 0.556401 0.0236657 0.725358" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.104928 0.0428667 0.001" pos="-0.311849 -0.397925 0.54875" quat="0.546076 -0.232713 0.178278 0.784769" material="leaf"/>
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
    <body name="avocado" pos="-0.00764412 -0.345703 0.53764" quat="0.999953 0.00955572 -0.00162134 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0204649 0.0204649 0.0204148" pos="0 0 -0.00635096" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0142287 0.0142287 0.0184138" pos="0 0 0.00835194" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247658 -4.49107e-05 -0.000892785 0.04423" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-4.49107e-05 -0.000892785 0.04423 -0.000179643 -0.00357114 0.0636943" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.000179643 -0.00357114 0.0636943 -0.000404196 -0.00803507 0.0831586" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00590757 0.0304999 0.564159" xyaxes="-0.999989 0.00461594 0 -0.000324575 -0.0703153 0.997525" fovy="69.4"/>
  </worldbody>
</mujoco>
