<mujoco model="hard-v2-243">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.250665" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.250665 -0.0466118 -0.558804 0.431175" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0466118 -0.558804 0.431175 -0.0632375 -0.501891 0.564345" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.0632375 -0.501891 0.564345 -0.0867826 -0.422986 0.638175" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.0632375 -0.501891 0.564345 -0.0345594 -0.475844 0.646283" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0466118 -0.558804 0.431175 -0.0793398 -0.48999 0.56105" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0793398 -0.48999 0.56105 -0.134598 -0.427442 0.61441" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0793398 -0.48999 0.56105 -0.066152 -0.459285 0.645661" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.250665 0.0275803 -0.58704 0.4573" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0275803 -0.58704 0.4573 -0.00449198 -0.635035 0.588821" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.00449198 -0.635035 0.588821 -0.0173242 -0.704798 0.676474" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.00449198 -0.635035 0.588821 -0.0630748 -0.634601 0.676358" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.00449198 -0.635035 0.588821 0.0237411 -0.682547 0.680685" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0275803 -0.58704 0.4573 0.137337 -0.605276 0.548451" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.137337 -0.605276 0.548451 0.222786 -0.623458 0.58993" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.137337 -0.605276 0.548451 0.202506 -0.647217 0.59606" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.137337 -0.605276 0.548451 0.186094 -0.590427 0.644698" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.250665 0.106041 -0.465317 0.427873" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="0.106041 -0.465317 0.427873 0.127284 -0.38629 0.53097" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.127284 -0.38629 0.53097 0.19369 -0.345777 0.597947" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.127284 -0.38629 0.53097 0.171609 -0.369955 0.619713" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.127284 -0.38629 0.53097 0.127734 -0.35557 0.610711" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.0069282" fromto="0.106041 -0.465317 0.427873 0.161696 -0.373076 0.48848" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.161696 -0.373076 0.48848 0.18764 -0.330354 0.544584" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.161696 -0.373076 0.48848 0.225204 -0.345781 0.548754" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.106041 -0.465317 0.427873 0.139039 -0.400317 0.573535" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.139039 -0.400317 0.573535 0.151534 -0.309199 0.640537" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.139039 -0.400317 0.573535 0.17865 -0.319598 0.62803" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.004" fromto="0.139039 -0.400317 0.573535 0.192873 -0.360052 0.646894" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.250665 -0.0590782 -0.415246 0.508408" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00848528" fromto="-0.0590782 -0.415246 0.508408 -0.0280006 -0.384231 0.68331" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.006" fromto="-0.0280006 -0.384231 0.68331 -0.00222311 -0.315142 0.752546" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="-0.0280006 -0.384231 0.68331 0.0175837 -0.379769 0.817262" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00848528" fromto="-0.0590782 -0.415246 0.508408 -0.101498 -0.408948 0.677392" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="-0.101498 -0.408948 0.677392 -0.179847 -0.40993 0.791636" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.006" fromto="-0.101498 -0.408948 0.677392 -0.0897376 -0.429103 0.802383" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.003" fromto="-0.0198773 -0.362459 0.705129 0.00204449 -0.363616 0.698122" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0535065 0.0166311 0.001" pos="0.208482 -0.275754 0.622331" quat="0.952004 -0.0965957 0.112405 0.267812" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0659971 0.0275503 0.001" pos="0.185974 -0.690065 0.584003" quat="0.699165 -0.314844 0.117653 -0.63103" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0966253 0.040025 0.001" pos="0.219291 -0.311491 0.52535" quat="0.883837 -0.113521 0.302587 0.33821" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.112006 0.0484652 0.001" pos="0.245602 -0.319739 0.607827" quat="0.718629 0.669365 0.0681324 0.175727" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0721378 0.0268068 0.001" pos="-0.214093 -0.450379 0.711311" quat="0.202178 0.196718 -0.239264 -0.929074" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0943416 0.0400714 0.001" pos="0.0547806 -0.286853 0.668371" quat="0.0912289 0.243172 0.384539 0.885818" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0640192 0.0214336 0.001" pos="0.058567 -0.700239 0.630975" quat="0.902744 -0.337797 0.0308492 -0.264568" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.109577 0.0449054 0.001" pos="0.168708 -0.264798 0.522202" quat="0.686388 -0.268977 0.198623 0.645812" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0783572 0.0333597 0.001" pos="0.0152345 -0.426668 0.623048" quat="0.941908 0.254988 0.0731716 0.206003" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0683107 0.0299905 0.001" pos="-0.0174189 -0.388449 0.667449" quat="0.930662 -0.220172 -0.235428 0.173109" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.121026 0.0401063 0.001" pos="0.0945561 -0.226671 0.59731" quat="0.463922 -0.104184 -0.0580772 0.877809" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.113798 0.0393999 0.001" pos="0.252633 -0.248367 0.595186" quat="0.946387 0.0178573 0.171362 0.273254" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0840902 0.0261959 0.001" pos="0.268029 -0.363568 0.597772" quat="0.971345 -0.207394 0.10223 0.0550064" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.11869 0.044902 0.001" pos="-0.144478 -0.47066 0.717134" quat="0.051421 0.313867 -0.0578095 0.946309" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0921134 0.0364623 0.001" pos="0.250685 -0.577058 0.534925" quat="0.973468 -0.0371369 0.11761 0.192741" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.101669 0.0370193 0.001" pos="0.0996318 -0.290859 0.693372" quat="0.18372 0.416126 0.130107 0.880998" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0577452 0.0183656 0.001" pos="-0.021598 -0.408588 0.817251" quat="0.925818 0.333662 -0.0504554 0.170251" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0485187 0.0201509 0.001" pos="0.236707 -0.605337 0.649196" quat="0.747045 0.226959 -0.518615 0.3485" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.09147 0.0325932 0.001" pos="-0.219472 -0.484431 0.72505" quat="0.391757 -0.0145434 0.234825 -0.889479" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0787708 0.0307954 0.001" pos="0.0882006 -0.306397 0.741759" quat="0.996251 0.0285924 0.0297758 0.0760289" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.120742 0.0372834 0.001" pos="0.18423 -0.442181 0.746629" quat="0.400881 -0.586773 -0.0119992 -0.703455" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0752927 0.0288888 0.001" pos="-0.139752 -0.457389 0.857155" quat="0.839162 -0.133541 -0.373071 -0.372548" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0527586 0.0227909 0.001" pos="-0.087638 -0.674257 0.619308" quat="0.286952 0.157715 -0.147382 -0.933308" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0689749 0.0248827 0.001" pos="0.0910218 -0.41435 0.804291" quat="0.836483 0.506164 -0.0884204 -0.190464" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.100665 0.0302988 0.001" pos="-0.132803 -0.445689 0.722845" quat="0.10946 -0.682666 -0.0493503 -0.720798" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0927492 0.040591 0.001" pos="-0.121558 -0.716023 0.680568" quat="0.0816 -0.062165 0.0396678 -0.993933" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.064855 0.0202305 0.001" pos="0.056051 -0.448961 0.827728" quat="0.857684 -0.0723589 -0.0335569 -0.507953" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0852384 0.0310963 0.001" pos="0.0196959 -0.287219 0.753961" quat="0.714107 -0.362846 -0.345575 0.488848" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0740683 0.0297348 0.001" pos="0.106921 -0.685936 0.65898" quat="0.979472 -0.187862 0.0435979 -0.0586722" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.107283 0.0371353 0.001" pos="0.051105 -0.556835 0.660026" quat="0.892681 0.275435 -0.221224 -0.279851" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0403964 0.015 0.001" pos="0.189634 -0.313613 0.565642" quat="0.553951 0.190999 -0.296826 0.754024" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0711658 0.0275902 0.001" pos="0.201816 -0.446884 0.624702" quat="0.797752 -0.296639 0.0352 -0.523791" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0471711 0.0158869 0.001" pos="0.0366749 -0.286964 0.716889" quat="0.901438 0.162935 0.289835 0.27723" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.112517 0.0443286 0.001" pos="0.264096 -0.458536 0.544288" quat="0.895951 0.0180491 -0.14836 -0.418253" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0990836 0.0411314 0.001" pos="0.263712 -0.681104 0.511581" quat="0.89623 0.163207 0.314241 -0.267184" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.076399 0.0305576 0.001" pos="-0.0922464 -0.449307 0.677608" quat="0.742549 0.173609 -0.611585 0.210819" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.103497 0.0355016 0.001" pos="0.223642 -0.337651 0.736113" quat="0.82085 0.127191 -0.556767 -0.00621856" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0848268 0.0272006 0.001" pos="-0.124111 -0.434638 0.708799" quat="0.583273 -0.42986 -0.550805 -0.414278" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.11364 0.0389648 0.001" pos="0.137583 -0.646348 0.644438" quat="0.997433 0.037797 -0.03237 0.0514839" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0824628 0.0304771 0.001" pos="-0.0661509 -0.521736 0.798647" quat="0.781983 0.118687 -0.128537 -0.598243" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0504264 0.0211312 0.001" pos="0.203693 -0.419233 0.588268" quat="0.930326 0.105023 -0.063378 -0.345612" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0546468 0.0165209 0.001" pos="0.0360327 -0.444774 0.820133" quat="0.786991 0.197927 -0.25573 -0.525426" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0794718 0.0245487 0.001" pos="0.197786 -0.301918 0.585987" quat="0.93188 0.0556379 0.0205825 0.357884" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0678533 0.0246112 0.001" pos="0.0345124 -0.624955 0.738961" quat="0.645001 0.387304 -0.167927 0.637001" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.116229 0.0417603 0.001" pos="0.0756067 -0.323327 0.688761" quat="0.0773004 0.39305 0.306809 0.863368" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0704851 0.0218436 0.001" pos="0.123624 -0.280196 0.550857" quat="0.39372 0.0668336 -0.125262 0.9082" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0764878 0.0326634 0.001" pos="-0.183805 -0.493571 0.626856" quat="0.153665 -0.258959 0.233262 -0.924617" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.100619 0.0390863 0.001" pos="0.0666819 -0.233621 0.619186" quat="0.359561 -0.061401 0.098693 0.925854" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.043516 0.015 0.001" pos="0.00168766 -0.73666 0.677594" quat="0.516362 0.211969 -0.270802 -0.784287" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.124308 0.05 0.001" pos="-0.0769312 -0.664362 0.775243" quat="0.0444038 0.369729 0.0653507 0.925774" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0988361 0.0390377 0.001" pos="-0.115599 -0.406319 0.679283" quat="0.359188 0.162902 -0.0798313 0.915464" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.118088 0.05 0.001" pos="0.256184 -0.247561 0.593332" quat="0.831447 0.453705 0.276349 0.162722" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0728013 0.0260422 0.001" pos="-0.103439 -0.499592 0.704823" quat="0.661565 -0.20132 0.151526 -0.706288" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0481542 0.0167315 0.001" pos="0.25049 -0.336374 0.546043" quat="0.930662 0.36257 -0.0280978 -0.0402664" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.120521 0.05 0.001" pos="-0.153659 -0.314901 0.541355" quat="0.631626 -0.175281 0.226834 0.720328" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0528386 0.0195524 0.001" pos="0.22737 -0.290432 0.590912" quat="0.873139 0.310993 0.355872 0.119446" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.115645 0.0423623 0.001" pos="-0.100941 -0.333757 0.638773" quat="0.586689 -0.152053 -0.162016 0.778734" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.120179 0.0478606 0.001" pos="0.110254 -0.215769 0.587127" quat="0.438878 -0.272668 -0.230139 0.824666" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0576909 0.0203685 0.001" pos="-0.0931586 -0.575524 0.654018" quat="0.441519 -0.12759 -0.180281 0.869644" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0471752 0.0171377 0.001" pos="-0.0124639 -0.662274 0.726988" quat="0.334416 0.311469 -0.353099 0.816379" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0744509 0.0326978 0.001" pos="0.104366 -0.666438 0.653531" quat="0.971149 -0.238216 -0.0098293 0.00503156" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.118412 0.0439157 0.001" pos="0.172266 -0.252676 0.57839" quat="0.709468 0.18553 0.300488 0.60987" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.101111 0.0402834 0.001" pos="0.30834 -0.587795 0.519999" quat="0.880109 -0.306307 0.251026 0.261857" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0957149 0.0320136 0.001" pos="0.056333 -0.26206 0.636545" quat="0.277642 0.017653 -0.0156621 0.960395" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0739533 0.0271709 0.001" pos="-0.191352 -0.459401 0.558325" quat="-0.0577101 0.1617 -0.37541 -0.910818" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0875446 0.0392576 0.001" pos="-0.211936 -0.505183 0.795294" quat="0.561482 0.0828969 -0.205074 -0.797377" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0831097 0.0305398 0.001" pos="-0.103084 -0.68651 0.719326" quat="0.185803 0.165902 -0.435977 0.864799" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.105486 0.0438259 0.001" pos="-0.131378 -0.339364 0.876418" quat="0.746213 0.379874 -0.215796 0.502289" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.120208 0.0405761 0.001" pos="0.184957 -0.238072 0.616359" quat="0.748521 -0.0893069 -0.111245 0.647584" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.119951 0.05 0.001" pos="0.226279 -0.229407 0.539663" quat="0.822209 0.0210093 0.408321 0.395987" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.102994 0.0375632 0.001" pos="-0.0152395 -0.520383 0.808744" quat="0.882754 -0.190871 0.0613412 -0.424912" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0762867 0.0287224 0.001" pos="0.2762 -0.595068 0.609584" quat="0.94979 -0.0392416 -0.0902611 0.297004" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.119045 0.0409903 0.001" pos="0.0367698 -0.244481 0.645075" quat="0.266314 0.0605212 0.100161 0.956756" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0895374 0.0346648 0.001" pos="0.0756827 -0.768108 0.650528" quat="0.85913 -0.101644 0.221152 -0.450174" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.120363 0.0440619 0.001" pos="-0.139745 -0.665736 0.675387" quat="0.0490562 0.149217 -0.194298 0.968285" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0468265 0.0176087 0.001" pos="-0.0317978 -0.412472 0.808871" quat="0.984053 0.0688089 -0.0927594 0.135277" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.100316 0.0369253 0.001" pos="0.138564 -0.265091 0.65449" quat="0.597076 -0.0148436 -0.271313 0.754764" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0644639 0.0244479 0.001" pos="-0.0159185 -0.650081 0.74141" quat="0.163918 0.472849 0.135607 0.855076" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0863687 0.030401 0.001" pos="0.255867 -0.567501 0.667712" quat="0.553488 0.597347 -0.0715946 0.575935" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.106273 0.0391721 0.001" pos="0.302507 -0.346263 0.544417" quat="0.969861 -0.0895525 0.225826 0.0187856" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0755945 0.0250687 0.001" pos="0.243045 -0.535791 0.606161" quat="0.910478 -0.207524 0.0271703 0.356687" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.122614 0.05 0.001" pos="-0.018035 -0.572522 0.73562" quat="0.439453 0.460893 -0.0737343 0.767478" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0834434 0.026925 0.001" pos="0.2897 -0.619852 0.560905" quat="0.940797 0.252205 0.208784 0.0877703" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0987303 0.0439248 0.001" pos="0.206812 -0.243975 0.479504" quat="0.774725 0.139011 0.36074 0.500344" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.107812 0.0420448 0.001" pos="0.0316878 -0.497451 0.810569" quat="0.722558 -0.29055 0.0878372 -0.621109" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0590128 0.0181861 0.001" pos="-0.116861 -0.620859 0.630328" quat="0.0332543 -0.185829 -0.338628 0.921788" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0651831 0.0250676 0.001" pos="0.191051 -0.310833 0.563855" quat="0.76655 -0.41778 -0.163969 0.45932" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0462721 0.0180464 0.001" pos="-0.177772 -0.352895 0.808084" quat="0.690642 0.0804962 -0.184028 0.694743" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124489 0.0430294 0.001" pos="0.0649813 -0.76596 0.577265" quat="0.802084 -0.340914 0.304656 -0.384218" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0995828 0.0310766 0.001" pos="-0.185939 -0.477388 0.696912" quat="0.305955 -0.389854 -0.193617 -0.84671" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0764478 0.0269644 0.001" pos="0.131869 -0.651255 0.674564" quat="0.504366 -0.190751 -0.381245 -0.75092" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0725705 0.0224649 0.001" pos="0.160631 -0.393625 0.672252" quat="0.778402 0.0480139 -0.62363 -0.0535714" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.12257 0.0455205 0.001" pos="0.109461 -0.734235 0.695618" quat="0.973903 -0.0411871 -0.138529 -0.175002" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0578752 0.0188 0.001" pos="0.124241 -0.326515 0.647969" quat="0.344521 0.301122 0.0146429 0.889053" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0848032 0.0324239 0.001" pos="-0.127299 -0.709667 0.664576" quat="0.349022 0.230478 -0.387534 -0.821511" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0910974 0.040274 0.001" pos="0.250628 -0.636835 0.562713" quat="0.977864 0.095969 0.0519773 -0.17852" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0990608 0.0335598 0.001" pos="0.29085 -0.580735 0.597376" quat="0.954609 0.0895147 -0.00390866 0.284065" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0749304 0.030364 0.001" pos="0.0917403 -0.395727 0.76804" quat="0.987646 -0.127769 0.0504054 -0.075435" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0540439 0.0189052 0.001" pos="0.248342 -0.619386 0.637377" quat="0.952145 -0.210254 0.0994636 -0.198293" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.114161 0.05 0.001" pos="-0.00542261 -0.718787 0.747248" quat="0.825506 0.0611139 -0.428037 -0.362751" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0601077 0.0251368 0.001" pos="-0.100628 -0.595856 0.622249" quat="0.279337 -0.108536 0.0627143 0.951976" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.103761 0.0395131 0.001" pos="0.13092 -0.341623 0.746526" quat="-0.0246124 0.488431 0.201615 0.848634" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.111366 0.0346247 0.001" pos="0.0561569 -0.43887 0.641411" quat="0.972448 0.211154 -0.00280078 0.0987491" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.118889 0.0384952 0.001" pos="0.159291 -0.747217 0.668857" quat="0.504506 -0.319432 -0.0583017 -0.800024" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118841 0.0456681 0.001" pos="0.311544 -0.32168 0.62687" quat="0.97419 -0.22573 -0.000386086 -0.000677184" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0551145 0.0208905 0.001" pos="-0.0614192 -0.376097 0.792788" quat="-0.0435948 0.304432 0.267558 0.913145" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.102285 0.0374214 0.001" pos="-0.0333502 -0.523952 0.772068" quat="0.868127 0.0363504 -0.0502426 -0.492453" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.111791 0.0423159 0.001" pos="0.223774 -0.219398 0.558814" quat="0.702692 0.0242606 -0.0319261 0.710364" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0715107 0.0255977 0.001" pos="0.223815 -0.695409 0.630247" quat="0.737908 -0.095837 -0.267693 -0.612085" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0437541 0.0189098 0.001" pos="0.180916 -0.627517 0.623558" quat="0.593288 -0.44349 -0.424444 -0.520744" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.122388 0.05 0.001" pos="0.0850188 -0.776635 0.60903" quat="0.865801 -0.0962329 0.215468 -0.441249" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.120127 0.0362953 0.001" pos="0.135332 -0.228355 0.576266" quat="0.726876 0.0109048 0.0987986 0.679537" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.121047 0.0478109 0.001" pos="0.179682 -0.255019 0.638574" quat="0.294335 0.499093 0.205895 0.788594" material="leaf"/>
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
    <body name="avocado" pos="0.0170181 -0.338167 0.58693" quat="0.991955 0.120109 -0.04 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0183326 0.0183326 0.020714" pos="0 0 -0.00520043" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0136079 0.0136079 0.0190755" pos="0 0 0.00683893" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0239145 -0.000650812 0.000213823 0.0542367" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000650812 0.000213823 0.0542367 -0.00260325 0.000855294 0.0845588" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00260325 0.000855294 0.0845588 -0.00585731 0.00192441 0.114881" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0210163 0.0151869 0.636942" xyaxes="-0.996936 -0.0782192 0 0.0117936 -0.150314 0.988568" fovy="69.4"/>
  </worldbody>
</mujoco>
