<mujoco model="hard-v1-015">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.251933" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.251933 0.110385 -0.586583 0.428911" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.110385 -0.586583 0.428911 0.153373 -0.536479 0.567139" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.153373 -0.536479 0.567139 0.146596 -0.4694 0.639205" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.153373 -0.536479 0.567139 0.140328 -0.481964 0.65272" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.153373 -0.536479 0.567139 0.173075 -0.466612 0.634322" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.110385 -0.586583 0.428911 0.248955 -0.565754 0.485769" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.248955 -0.565754 0.485769 0.320517 -0.529806 0.554817" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.248955 -0.565754 0.485769 0.355257 -0.59222 0.529845" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.248955 -0.565754 0.485769 0.317446 -0.576736 0.550162" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.251933 0.0596224 -0.487445 0.47826" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00848528" fromto="0.0596224 -0.487445 0.47826 0.027374 -0.410714 0.640191" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.027374 -0.410714 0.640191 0.0295622 -0.363889 0.684266" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.027374 -0.410714 0.640191 -0.023941 -0.405801 0.751924" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.027374 -0.410714 0.640191 0.0292025 -0.363655 0.683597" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="0.0596224 -0.487445 0.47826 0.0691565 -0.368467 0.591843" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0691565 -0.368467 0.591843 0.0536239 -0.34572 0.613343" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0691565 -0.368467 0.591843 0.0706958 -0.351821 0.637227" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0691565 -0.368467 0.591843 0.0774674 -0.345306 0.604602" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.251933 -0.0313425 -0.477471 0.415829" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0313425 -0.477471 0.415829 -0.0252936 -0.460777 0.524154" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0252936 -0.460777 0.524154 -0.0578223 -0.409425 0.583277" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0252936 -0.460777 0.524154 -0.0493885 -0.415802 0.58371" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="-0.0313425 -0.477471 0.415829 -0.0796848 -0.48757 0.532739" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="-0.0796848 -0.48757 0.532739 -0.143903 -0.446925 0.587764" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="-0.0796848 -0.48757 0.532739 -0.0934645 -0.493552 0.625952" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="-0.0796848 -0.48757 0.532739 -0.157039 -0.471885 0.589101" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0313425 -0.477471 0.415829 -0.0690554 -0.387777 0.49368" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0690554 -0.387777 0.49368 -0.0949193 -0.338941 0.503248" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0690554 -0.387777 0.49368 -0.0618051 -0.336344 0.510753" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.251933 -0.0735896 -0.580292 0.513216" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0735896 -0.580292 0.513216 -0.184796 -0.521783 0.661713" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.184796 -0.521783 0.661713 -0.239219 -0.515055 0.800758" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.184796 -0.521783 0.661713 -0.204149 -0.460756 0.765449" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.184796 -0.521783 0.661713 -0.287708 -0.478611 0.717568" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0735896 -0.580292 0.513216 -0.0711858 -0.510627 0.71186" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0711858 -0.510627 0.71186 -0.0978451 -0.425045 0.796239" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.0711858 -0.510627 0.71186 -0.0171673 -0.490146 0.830138" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.0711858 -0.510627 0.71186 -0.13744 -0.495633 0.86351" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0735896 -0.580292 0.513216 -0.10501 -0.506251 0.705804" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.10501 -0.506251 0.705804 -0.176247 -0.501524 0.818247" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.10501 -0.506251 0.705804 -0.107339 -0.503887 0.868228" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.012" fromto="0.01 -0.5 0.251933 0.00399409 -0.631889 0.39368" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.00399409 -0.631889 0.39368 -0.0641538 -0.727808 0.425371" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0641538 -0.727808 0.425371 -0.117771 -0.775723 0.487012" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="-0.0641538 -0.727808 0.425371 -0.111731 -0.783244 0.401261" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0641538 -0.727808 0.425371 -0.0991837 -0.798662 0.402895" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="0.00399409 -0.631889 0.39368 0.0124395 -0.617968 0.525306" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.006" fromto="0.0124395 -0.617968 0.525306 0.00651171 -0.638769 0.620579" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.006" fromto="0.0124395 -0.617968 0.525306 0.0446587 -0.566349 0.591846" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.003" fromto="0.0173967 -0.409759 0.661916 0.0139859 -0.405427 0.660159" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0919858 0.0368876 0.001" pos="0.432918 -0.54371 0.474515" quat="0.928716 0.0209286 0.283794 0.237718" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.09148 0.0316162 0.001" pos="-0.262288 -0.506333 0.761546" quat="0.0457782 0.149399 0.178314 -0.971488" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0859223 0.0303177 0.001" pos="-0.00858155 -0.630168 0.637324" quat="0.138536 -0.573441 0.044256 -0.806235" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.1197 0.0406411 0.001" pos="0.270601 -0.560434 0.669682" quat="-0.390494 0.457827 0.58415 0.544681" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0715377 0.0288885 0.001" pos="0.35468 -0.668073 0.50563" quat="0.741909 -0.296633 0.314321 -0.512623" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0980215 0.0352586 0.001" pos="-0.121815 -0.578846 0.8683" quat="0.740676 -0.356598 -0.176985 -0.541215" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0885696 0.0266101 0.001" pos="-0.172702 -0.338267 0.443472" quat="0.095915 -0.281955 0.0725717 0.951859" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.072207 0.0236081 0.001" pos="-0.0367731 -0.407977 0.851795" quat="0.616301 0.0881103 -0.0903447 0.777333" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0471546 0.0161225 0.001" pos="-0.170123 -0.798733 0.415876" quat="0.134333 -0.110547 -0.0667164 -0.982488" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0813875 0.0275768 0.001" pos="-0.0751758 -0.859761 0.382547" quat="0.686468 0.399281 -0.156605 -0.587206" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0444763 0.019027 0.001" pos="0.200835 -0.455081 0.658967" quat="0.974174 -0.0833998 -0.179795 0.108177" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.122768 0.0447352 0.001" pos="-0.164087 -0.471421 0.627175" quat="0.050948 -0.264202 0.528773 -0.804985" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.113999 0.0410178 0.001" pos="-0.0878321 -0.293752 0.753863" quat="0.502143 -0.0145495 -0.0399996 0.863737" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.119636 0.0456744 0.001" pos="0.354503 -0.637249 0.644406" quat="0.686461 -0.322294 -0.441796 -0.479285" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.123955 0.0419965 0.001" pos="0.402289 -0.662624 0.487258" quat="0.912538 -0.0457754 0.234276 -0.332105" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.111781 0.0441772 0.001" pos="0.0655859 -0.452614 0.539887" quat="0.669179 -0.367059 -0.047239 0.644388" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0476855 0.0172173 0.001" pos="-0.182202 -0.524627 0.817134" quat="0.938853 0.0370005 -0.33728 -0.0585531" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.108331 0.0348208 0.001" pos="-0.187276 -0.564248 0.665032" quat="0.603759 -0.113541 -0.379797 -0.69162" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.120589 0.05 0.001" pos="0.303428 -0.463142 0.630579" quat="0.990697 0.115532 -0.0269582 0.0666701" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0696733 0.0309168 0.001" pos="-0.217426 -0.595235 0.793319" quat="0.728977 -0.084244 -0.180128 -0.655019" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.117942 0.05 0.001" pos="-0.10062 -0.491167 0.665885" quat="0.463876 -0.284657 -0.377968 -0.748952" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0995419 0.0332706 0.001" pos="0.161891 -0.38454 0.603831" quat="0.724335 -0.24066 -0.0244494 0.645618" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.11336 0.0341027 0.001" pos="0.0233914 -0.436089 0.65289" quat="0.119703 0.0758453 0.172338 0.974791" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.108464 0.041501 0.001" pos="-0.00435412 -0.44305 0.898829" quat="0.952401 -0.0999825 -0.15556 0.242355" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0513545 0.0187931 0.001" pos="0.353507 -0.569874 0.515049" quat="0.912372 -0.330798 0.181585 -0.158671" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.040817 0.0169073 0.001" pos="-0.0759677 -0.452438 0.832372" quat="0.806128 0.0353169 -0.582136 -0.100142" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0507668 0.0158348 0.001" pos="-0.269056 -0.524265 0.64288" quat="0.223818 0.219492 0.355405 -0.880577" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.103487 0.0343098 0.001" pos="0.10264 -0.515271 0.699034" quat="0.0470097 -0.496676 0.00208028 -0.86666" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0658294 0.0289387 0.001" pos="0.0144685 -0.709975 0.579584" quat="0.630664 -0.36725 0.328075 -0.599797" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.120315 0.05 0.001" pos="-0.0852688 -0.476069 0.812794" quat="0.893967 -0.350217 -0.259722 -0.103518" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0527215 0.0162074 0.001" pos="-0.146862 -0.453264 0.793588" quat="0.437588 -0.0849784 -0.407566 0.796985" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0552276 0.0205079 0.001" pos="-0.156802 -0.347314 0.518733" quat="-0.000640204 0.128921 0.169165 0.977119" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0562553 0.0200981 0.001" pos="0.0491196 -0.68847 0.587853" quat="0.827245 0.311736 -0.217668 -0.413652" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0808768 0.0347025 0.001" pos="-0.0446393 -0.313318 0.766443" quat="0.576513 0.244315 0.189209 0.756401" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0410448 0.015 0.001" pos="-0.297287 -0.436754 0.686022" quat="0.560679 -0.139149 0.229294 0.783391" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0718702 0.0315224 0.001" pos="-0.324993 -0.508059 0.788915" quat="0.0211771 -0.0765461 -0.259793 0.962393" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112846 0.0434251 0.001" pos="0.316049 -0.57974 0.672423" quat="0.422026 -0.551741 -0.178982 -0.696736" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.09624 0.0297764 0.001" pos="-0.312154 -0.516668 0.615077" quat="0.0886691 0.320471 0.0918779 -0.938613" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0813997 0.0327646 0.001" pos="-0.196428 -0.554329 0.612136" quat="0.445233 0.269505 -0.646587 -0.557728" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0704417 0.0315244 0.001" pos="-0.0113604 -0.380282 0.654477" quat="0.305394 -0.137691 -0.448573 -0.828588" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108297 0.0350344 0.001" pos="-0.0160258 -0.434393 0.879384" quat="0.895303 0.119955 -0.423064 0.0711317" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0783504 0.0242515 0.001" pos="-0.153196 -0.545977 0.811153" quat="0.926864 -0.0472139 -0.324928 -0.181976" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0699494 0.029134 0.001" pos="-0.308871 -0.470069 0.787884" quat="0.281963 0.00324358 0.184221 0.941567" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.118973 0.0386493 0.001" pos="0.102883 -0.493387 0.736095" quat="-0.0524958 -0.50079 0.178328 -0.845371" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0990631 0.0299894 0.001" pos="0.285998 -0.454391 0.644787" quat="0.905715 0.417949 -0.0192557 0.0680305" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.114841 0.0423947 0.001" pos="0.0703018 -0.416646 0.840576" quat="0.865574 0.337192 -0.35876 0.0915112" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.104122 0.0426291 0.001" pos="-0.15115 -0.545229 0.875079" quat="0.887445 0.286525 -0.360061 -0.0264647" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.114509 0.0344973 0.001" pos="-0.0263624 -0.288234 0.550176" quat="0.755085 -0.226507 -0.0152569 0.615068" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0898068 0.0399135 0.001" pos="-0.198341 -0.3354 0.48804" quat="0.0513473 -0.0543904 0.47962 0.874283" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0888556 0.0333835 0.001" pos="-0.143315 -0.303044 0.418659" quat="0.196864 -0.477753 -0.00896537 0.856105" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0752281 0.0290929 0.001" pos="-0.0174284 -0.398961 0.741987" quat="-0.0358639 -0.49438 0.242623 -0.833928" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0687697 0.023079 0.001" pos="-0.13681 -0.454902 0.670851" quat="0.73614 -0.0208037 -0.671317 -0.08365" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0810376 0.0281294 0.001" pos="-0.0935251 -0.412295 0.767029" quat="0.647406 0.230091 0.123302 0.716045" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0773702 0.0328241 0.001" pos="0.366675 -0.499814 0.550582" quat="0.871578 -0.141128 -0.0912922 0.460544" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0563927 0.0169835 0.001" pos="-0.154045 -0.457449 0.770292" quat="0.349996 -0.0585261 0.0231621 0.934634" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0507775 0.0179511 0.001" pos="0.0792752 -0.378548 0.716358" quat="0.885455 0.315464 -0.33273 0.0757736" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0610819 0.0201131 0.001" pos="-0.0330091 -0.506809 0.828285" quat="0.870546 0.474365 -0.120813 0.0503167" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.092092 0.0298702 0.001" pos="-0.21014 -0.539282 0.535138" quat="0.345465 0.0660937 0.288173 -0.890641" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0566918 0.0244183 0.001" pos="0.243624 -0.459641 0.638516" quat="0.994144 0.0814541 -0.0343614 0.0621486" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0964645 0.037332 0.001" pos="-0.0675112 -0.27638 0.582017" quat="0.653034 0.412772 -0.16899 0.612053" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0530431 0.0211823 0.001" pos="-0.232216 -0.466516 0.801763" quat="0.283551 -0.0911951 0.122717 0.946691" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.124408 0.0404445 0.001" pos="0.0101764 -0.505444 0.689803" quat="0.0594892 -0.162188 0.0725436 -0.98229" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.07652 0.0307749 0.001" pos="-0.179033 -0.498708 0.654549" quat="0.514649 -0.207869 -0.418631 -0.718801" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0572247 0.0201273 0.001" pos="-0.169025 -0.519984 0.641629" quat="0.545653 -0.345373 -0.200042 -0.736861" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0571385 0.0242373 0.001" pos="0.0748405 -0.342194 0.633909" quat="0.846377 0.326309 0.308525 0.286323" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0812475 0.0278876 0.001" pos="-0.157282 -0.386278 0.633088" quat="0.701846 0.0784207 -0.251643 0.661769" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0640766 0.0279587 0.001" pos="-0.241811 -0.461834 0.798774" quat="0.290897 0.028594 0.503217 0.813224" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0537931 0.0198039 0.001" pos="-0.174077 -0.503795 0.866373" quat="0.060825 0.097032 -0.508849 0.853205" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120081 0.049332 0.001" pos="-0.0397568 -0.464826 0.598126" quat="0.44335 -0.067477 -0.246429 0.859163" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.1214 0.05 0.001" pos="0.0964735 -0.4199 0.80264" quat="0.944019 0.159375 0.14859 0.247685" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0406031 0.015 0.001" pos="-0.0467528 -0.630328 0.623038" quat="0.00569992 0.124614 0.413895 0.901737" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.105355 0.0324569 0.001" pos="0.117972 -0.672218 0.599465" quat="0.972618 0.0661402 -0.13172 -0.179692" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0423022 0.0163132 0.001" pos="-0.0414874 -0.354383 0.741274" quat="0.530852 -0.101067 -0.205386 0.815965" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.072044 0.0248156 0.001" pos="0.386841 -0.656605 0.483899" quat="0.837798 -0.0935067 0.346485 -0.411461" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.109798 0.0341708 0.001" pos="-0.138233 -0.369146 0.644235" quat="0.629598 0.344491 -0.0402202 0.695208" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.06978 0.0235928 0.001" pos="0.0385146 -0.500932 0.543565" quat="0.683673 -0.214711 0.0476824 0.695857" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.109535 0.0346036 0.001" pos="-0.173611 -0.422998 0.588789" quat="0.0322454 -0.0145618 -0.189159 -0.981309" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0533959 0.0177849 0.001" pos="-0.0477451 -0.601879 0.629609" quat="0.289112 0.117693 -0.177769 0.933253" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0962954 0.0362774 0.001" pos="0.150705 -0.525099 0.727926" quat="0.470996 -0.539153 -0.222906 -0.661657" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0996897 0.0344931 0.001" pos="-0.220228 -0.411386 0.513554" quat="0.212912 -0.3052 0.0779081 0.924906" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.109931 0.0430447 0.001" pos="0.0160383 -0.455486 0.664822" quat="0.949142 0.173402 -0.181254 0.190283" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105466 0.0337497 0.001" pos="-0.0177038 -0.276489 0.545289" quat="0.448142 -0.0558496 0.541969 0.708745" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0443699 0.015 0.001" pos="0.359013 -0.565333 0.534274" quat="0.82398 -0.500058 0.196477 -0.179987" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.105238 0.0417453 0.001" pos="-0.0545208 -0.858059 0.309039" quat="0.740708 0.367662 0.289211 -0.482218" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0825116 0.0298032 0.001" pos="-0.0430234 -0.301442 0.66309" quat="0.316223 -0.172223 -0.167487 0.917764" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0807499 0.0249383 0.001" pos="0.0557303 -0.389537 0.771883" quat="0.656563 -0.455469 -0.377641 -0.467825" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0657733 0.0251589 0.001" pos="0.105262 -0.29778 0.652834" quat="0.867014 0.260644 -0.164214 0.391643" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0679224 0.0226246 0.001" pos="-0.0101764 -0.582651 0.642739" quat="-0.0055308 -0.470953 0.0405799 -0.881207" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0607947 0.0231387 0.001" pos="-0.109241 -0.430153 0.881466" quat="0.683254 0.142275 -0.0169751 0.715984" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.121715 0.04197 0.001" pos="-0.051561 -0.478138 0.632483" quat="0.309831 0.228265 0.186316 0.903983" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0920687 0.0338539 0.001" pos="0.00166235 -0.422253 0.665212" quat="0.268812 -0.331631 0.114053 -0.89708" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0673137 0.0290709 0.001" pos="-0.0709444 -0.537868 0.878106" quat="0.894415 -0.0345659 -0.351453 -0.274423" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0482163 0.015513 0.001" pos="-0.0599931 -0.380014 0.698549" quat="0.223163 -0.088763 -0.0277527 0.970334" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0904286 0.0338175 0.001" pos="-0.14835 -0.372148 0.544159" quat="0.15685 -0.214626 -0.125167 0.955859" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.113599 0.0405905 0.001" pos="0.0330037 -0.413794 0.633435" quat="0.257462 -0.128178 -0.177334 0.941189" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0861822 0.0305103 0.001" pos="-0.0453458 -0.851906 0.346002" quat="0.633631 0.578968 0.00457405 -0.513114" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0465716 0.015 0.001" pos="0.191625 -0.449639 0.657779" quat="0.946685 -0.132341 -0.101572 0.275601" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0961471 0.0330029 0.001" pos="-0.342513 -0.533561 0.773075" quat="0.0651523 0.0768354 -0.220239 -0.97023" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.102253 0.0347185 0.001" pos="0.099934 -0.545352 0.69928" quat="0.271677 -0.460541 -0.115347 -0.837131" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0924747 0.0351417 0.001" pos="0.0418276 -0.421938 0.776068" quat="0.814128 0.433425 0.257457 0.288191" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0726583 0.0225883 0.001" pos="-0.163817 -0.527971 0.83469" quat="0.938683 -0.0403595 -0.331308 -0.086493" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0400737 0.0171504 0.001" pos="-0.0363147 -0.53905 0.838033" quat="0.647167 0.0342687 -0.460351 -0.606693" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0588358 0.0245702 0.001" pos="-0.159644 -0.5311 0.621653" quat="0.592096 -0.147884 -0.327381 -0.72137" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0947203 -0.348916 0.3" quat="0.96629 0 0 -0.257457" material="board"/>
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
    <body name="avocado" pos="0.0152797 -0.388916 0.554018" quat="0.993931 0.0832923 -0.0718601 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0208225 0.0208225 0.0267745" pos="0 0 -0.00231266" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0186964 0.0186964 0.0260458" pos="0 0 0.0030413" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0270871 0.00156435 0.000145286 0.0535548" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00156435 0.000145286 0.0535548 0.00625742 0.000581144 0.0800225" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00625742 0.000581144 0.0800225 0.0140792 0.00130757 0.10649" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.048753 0.000112102 0.571432" xyaxes="-0.996319 0.0857266 0 -0.00381946 -0.04439 0.999007" fovy="69.4"/>
  </worldbody>
</mujoco>
