<mujoco model="hard-v2-259">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.299899" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.299899 -0.0569163 -0.57896 0.532894" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="-0.0569163 -0.57896 0.532894 -0.149733 -0.538812 0.666913" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="-0.149733 -0.538812 0.666913 -0.173155 -0.502673 0.760146" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="-0.149733 -0.538812 0.666913 -0.194067 -0.478305 0.761523" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="-0.0569163 -0.57896 0.532894 -0.0938611 -0.554091 0.700163" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.006" fromto="-0.0938611 -0.554091 0.700163 -0.0928022 -0.555562 0.827126" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0938611 -0.554091 0.700163 -0.177059 -0.539491 0.791024" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.012" fromto="0.01 -0.5 0.299899 0.0601583 -0.669295 0.555257" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00848528" fromto="0.0601583 -0.669295 0.555257 0.0366781 -0.703947 0.773981" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.0366781 -0.703947 0.773981 0.0300941 -0.791938 0.885017" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.0366781 -0.703947 0.773981 0.0909553 -0.720377 0.923854" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.0366781 -0.703947 0.773981 -0.0208465 -0.717743 0.91243" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0601583 -0.669295 0.555257 0.0487123 -0.715006 0.766439" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0487123 -0.715006 0.766439 0.0432396 -0.799747 0.899556" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0487123 -0.715006 0.766439 0.110576 -0.728095 0.907324" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0487123 -0.715006 0.766439 0.00543208 -0.701571 0.91401" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.012" fromto="0.01 -0.5 0.299899 0.141902 -0.619066 0.549174" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="0.141902 -0.619066 0.549174 0.298994 -0.598858 0.65568" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.298994 -0.598858 0.65568 0.414978 -0.633286 0.702651" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.298994 -0.598858 0.65568 0.378859 -0.536816 0.724529" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00848528" fromto="0.141902 -0.619066 0.549174 0.263275 -0.736436 0.653296" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.006" fromto="0.263275 -0.736436 0.653296 0.355618 -0.752373 0.730391" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.263275 -0.736436 0.653296 0.320078 -0.752681 0.769084" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.299899 0.0468683 -0.459899 0.472351" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.0468683 -0.459899 0.472351 0.0865024 -0.451768 0.598017" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="0.0865024 -0.451768 0.598017 0.0847555 -0.421111 0.689102" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="0.0865024 -0.451768 0.598017 0.144078 -0.442894 0.668793" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0468683 -0.459899 0.472351 0.0368146 -0.37 0.56361" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.0368146 -0.37 0.56361 0.0702892 -0.312802 0.611179" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.0368146 -0.37 0.56361 0.0178964 -0.335336 0.634025" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.299899 -0.0767423 -0.430956 0.513865" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0767423 -0.430956 0.513865 -0.205981 -0.377294 0.635736" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.205981 -0.377294 0.635736 -0.282163 -0.316305 0.676917" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.205981 -0.377294 0.635736 -0.241548 -0.326493 0.737137" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0767423 -0.430956 0.513865 -0.180358 -0.452887 0.672064" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.180358 -0.452887 0.672064 -0.189216 -0.479883 0.799221" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="-0.180358 -0.452887 0.672064 -0.251791 -0.522143 0.780205" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="-0.180358 -0.452887 0.672064 -0.254851 -0.507171 0.783494" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0767423 -0.430956 0.513865 -0.197204 -0.390505 0.623341" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.197204 -0.390505 0.623341 -0.293541 -0.374252 0.673146" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.197204 -0.390505 0.623341 -0.300869 -0.410873 0.693036" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="0.0849036 -0.423709 0.681383 -0.00226538 -0.365167 0.660008" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0775049 0.03484 0.001" pos="-0.203525 -0.585128 0.731709" quat="0.738208 0.25549 -0.162494 -0.602802" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.114672 0.05 0.001" pos="-0.247866 -0.195803 0.671691" quat="0.765273 -0.123743 -0.0967114 0.624253" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0867352 0.0315594 0.001" pos="0.098995 -0.637536 0.950813" quat="0.647214 0.168734 -0.155779 0.726895" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0660714 0.0213315 0.001" pos="0.374171 -0.699622 0.668167" quat="0.906244 -0.248579 0.0851324 0.331184" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.113114 0.0409555 0.001" pos="-0.245998 -0.210173 0.6926" quat="0.678147 -0.0121198 0.148429 0.719679" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0683073 0.0256576 0.001" pos="0.413543 -0.618815 0.617648" quat="0.913532 0.0128007 0.405962 -0.0221667" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0694 0.0233659 0.001" pos="-0.0547825 -0.628328 0.840492" quat="0.842757 0.123631 -0.205778 -0.4818" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.118315 0.0458123 0.001" pos="-0.0247078 -0.844623 0.889577" quat="0.64918 -0.0557461 -0.0289422 -0.758037" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0801625 0.0286221 0.001" pos="-0.311191 -0.253042 0.612024" quat="0.265547 -0.526274 -0.242856 0.770416" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0718305 0.026502 0.001" pos="0.440195 -0.590603 0.731415" quat="0.955343 0.0584602 -0.114547 -0.266048" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0535406 0.0184756 0.001" pos="-0.0431006 -0.598239 0.754441" quat="0.928008 0.082128 -0.152036 -0.330064" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0674297 0.0218916 0.001" pos="0.178668 -0.515828 0.677028" quat="0.846486 -0.10266 -0.0207691 -0.522006" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0436549 0.015 0.001" pos="0.0411192 -0.845173 0.862998" quat="0.769458 0.0437844 0.209698 -0.601701" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0446601 0.015 0.001" pos="0.136319 -0.6875 0.909456" quat="0.941021 -0.201262 -0.062877 0.264612" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0444458 0.015 0.001" pos="-0.00880185 -0.6457 0.909638" quat="0.597106 0.020148 -0.0446686 0.800664" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0489844 0.0181022 0.001" pos="-0.245005 -0.391704 0.720227" quat="0.609422 0.380281 -0.535362 0.444274" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0638114 0.0231924 0.001" pos="-0.0125814 -0.737454 0.911496" quat="0.355739 0.301473 -0.340732 0.816374" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.111146 0.0386178 0.001" pos="-0.179401 -0.642137 0.857204" quat="0.304354 -0.253232 0.321186 -0.86028" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121308 0.0497069 0.001" pos="0.179203 -0.375957 0.596241" quat="0.853795 -0.509331 -0.0206317 -0.105783" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.1226 0.05 0.001" pos="-0.0090967 -0.727836 1.00027" quat="0.26516 0.53598 0.0383245 0.800592" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0734047 0.0237188 0.001" pos="-0.174077 -0.538214 0.813443" quat="0.541033 -0.507006 -0.18907 -0.643802" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.049988 0.0210511 0.001" pos="0.365935 -0.595849 0.73281" quat="0.817954 -0.0126642 -0.556518 0.145185" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0791754 0.0278794 0.001" pos="0.417757 -0.610578 0.743903" quat="0.916891 -0.0756884 -0.216767 -0.326488" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0992547 0.0344154 0.001" pos="0.130567 -0.50901 0.739042" quat="0.828771 0.111699 -0.387731 -0.387719" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0613871 0.0250489 0.001" pos="-0.0978304 -0.507915 0.792434" quat="0.730224 0.375898 -0.26795 0.503663" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0885388 0.0308436 0.001" pos="-0.33054 -0.463744 0.813499" quat="0.277715 0.206369 0.113173 0.931385" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.10827 0.0449972 0.001" pos="-0.251055 -0.554605 0.839793" quat="0.491997 -0.163676 -0.392561 -0.759635" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.074242 0.0233776 0.001" pos="0.154175 -0.79268 0.867412" quat="0.849254 0.320128 -0.10313 -0.407001" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.120388 0.0421412 0.001" pos="-0.205871 -0.622468 0.795505" quat="0.269886 -0.10761 -0.071279 -0.954202" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.113957 0.0376996 0.001" pos="-0.223749 -0.361606 0.715637" quat="0.619621 0.0215214 0.310357 0.720614" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0502951 0.0213838 0.001" pos="0.398905 -0.704212 0.722006" quat="0.905411 -0.108162 0.0219478 0.409938" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.114581 0.038009 0.001" pos="-0.174409 -0.366442 0.860074" quat="0.730392 0.153824 -0.186973 0.638676" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0598936 0.0215367 0.001" pos="0.0241249 -0.279831 0.660074" quat="0.233277 0.370652 0.028359 0.898551" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.067848 0.022172 0.001" pos="-0.266008 -0.23508 0.674596" quat="0.770795 0.0580677 0.0657127 0.63102" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.11881 0.05 0.001" pos="0.161001 -0.854982 0.894176" quat="0.920111 -0.302166 0.0461614 -0.24487" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0648671 0.0240978 0.001" pos="0.0580239 -0.699367 0.960105" quat="0.32239 0.259543 -0.350747 0.840047" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0882872 0.0391738 0.001" pos="-0.101577 -0.549195 0.81024" quat="0.907967 -0.0264831 -0.354409 -0.222011" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0487435 0.0192372 0.001" pos="0.0319786 -0.679913 0.91303" quat="0.836047 0.296882 -0.229872 0.400057" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.104223 0.0378943 0.001" pos="-0.167705 -0.59328 0.837441" quat="0.717373 -0.0907314 -0.378823 -0.577612" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0815242 0.0302978 0.001" pos="-0.112635 -0.689576 0.90251" quat="0.15481 0.0237791 0.465717 0.870963" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0691363 0.0220258 0.001" pos="-0.270803 -0.560859 0.721765" quat="0.48235 0.212909 -0.00900904 -0.849663" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0502142 0.0212202 0.001" pos="-0.191033 -0.570748 0.721953" quat="0.102017 0.242647 -0.380995 -0.886317" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0968398 0.0356728 0.001" pos="0.428752 -0.587427 0.788111" quat="0.826723 -0.0524147 -0.533938 0.169386" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0893653 0.0367796 0.001" pos="0.0408555 -0.742341 0.976211" quat="0.581346 0.462161 -0.261395 0.616536" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0559667 0.0169823 0.001" pos="-0.188883 -0.413716 0.816712" quat="0.697933 -0.0877776 -0.404928 0.584139" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.117675 0.0382356 0.001" pos="-0.127321 -0.638586 0.912128" quat="0.314231 0.000150027 0.0040772 0.949338" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.114357 0.05 0.001" pos="0.249588 -0.46854 0.605517" quat="0.920085 0.328299 0.149045 -0.153129" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0685976 0.02418 0.001" pos="-0.0492399 -0.6421 0.915763" quat="0.540956 -0.049952 -0.26631 0.79621" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100406 0.0425224 0.001" pos="-0.326624 -0.271885 0.643783" quat="0.544638 -0.120347 0.00694538 0.829963" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0744963 0.0287517 0.001" pos="-0.139339 -0.419825 0.761676" quat="0.82726 -0.0675714 -0.0556636 0.554957" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0868537 0.0368727 0.001" pos="-0.339192 -0.308224 0.719796" quat="0.061435 -0.103413 -0.417766 0.900557" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0901722 0.0375207 0.001" pos="0.398054 -0.842504 0.703102" quat="0.839957 0.14077 0.0434694 -0.52227" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0432652 0.0186772 0.001" pos="-0.260036 -0.394824 0.684791" quat="0.234525 -0.255893 0.224123 -0.910651" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.11153 0.045385 0.001" pos="-0.309664 -0.457182 0.797816" quat="0.0347636 0.122239 0.26557 0.955679" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.067344 0.0239575 0.001" pos="0.261579 -0.809228 0.765867" quat="0.504434 0.111262 -0.591098 -0.619492" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.122828 0.0368681 0.001" pos="-0.314347 -0.424759 0.789354" quat="0.42773 -0.178813 -0.224364 -0.857166" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0722503 0.0238998 0.001" pos="-0.0521968 -0.789869 0.90259" quat="0.00485433 -0.158869 0.161239 -0.974032" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.114634 0.0381461 0.001" pos="-0.0157964 -0.728208 0.992503" quat="-0.109041 -0.297856 0.424423 -0.84809" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0660933 0.0259517 0.001" pos="0.343592 -0.826794 0.733838" quat="0.701918 -0.244684 0.0514994 -0.666925" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0809526 0.0343727 0.001" pos="-0.070656 -0.645889 0.818245" quat="0.784946 0.0245186 -0.164288 -0.596882" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0514978 0.0207721 0.001" pos="0.171101 -0.701265 0.901097" quat="0.873044 -0.439187 -0.0499695 0.205941" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.103601 0.0340443 0.001" pos="-0.360058 -0.330704 0.735148" quat="0.0132535 0.0144913 -0.379024 -0.925178" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0833122 0.0346382 0.001" pos="-0.336084 -0.350919 0.748606" quat="0.138418 -0.00670884 -0.377036 -0.915773" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.104003 0.0464614 0.001" pos="0.0737577 -0.829511 0.863602" quat="0.731675 0.0908061 -0.172293 -0.653238" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0614607 0.0249369 0.001" pos="0.103063 -0.405814 0.715166" quat="0.526491 0.128612 -0.569672 0.617852" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0456371 0.0155912 0.001" pos="-0.0502333 -0.595656 0.800668" quat="0.794224 -0.472219 0.0790169 -0.37413" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0546522 0.0209304 0.001" pos="-0.234143 -0.533058 0.801557" quat="0.420976 0.0163561 -0.0749581 -0.903821" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.100454 0.0425577 0.001" pos="-0.182578 -0.366402 0.735536" quat="0.739256 -0.0570522 0.101043 0.663352" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.112415 0.0421015 0.001" pos="-0.344436 -0.258894 0.70439" quat="0.183674 -0.249774 -0.444914 0.840195" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0921413 0.0377716 0.001" pos="0.138236 -0.341324 0.687928" quat="0.529589 0.48216 0.30816 0.626174" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0455616 0.0182827 0.001" pos="0.0531524 -0.381269 0.652738" quat="0.465109 -0.131973 -0.19522 0.853315" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0934854 0.0332378 0.001" pos="-0.243719 -0.322061 0.71582" quat="0.551688 0.297897 -0.241709 0.740591" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0763275 0.0337631 0.001" pos="0.355833 -0.705987 0.658418" quat="0.980832 -0.024141 0.0585726 0.184268" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.121361 0.04121 0.001" pos="-0.253355 -0.622655 0.721465" quat="0.633174 0.152198 -0.0155061 -0.75874" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0612695 0.0253029 0.001" pos="0.363547 -0.681675 0.720668" quat="0.856183 -0.0512242 -0.134362 0.49626" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0737047 0.0258321 0.001" pos="0.388355 -0.696832 0.672654" quat="0.934519 -0.0990889 0.137632 0.312912" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0893109 0.037552 0.001" pos="-0.056526 -0.62378 0.908867" quat="0.36845 0.381617 0.467744 0.706985" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0817499 0.027371 0.001" pos="0.395109 -0.833964 0.702879" quat="0.821028 0.241457 -0.00772274 -0.517255" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0531242 0.0178341 0.001" pos="0.383914 -0.697809 0.711334" quat="0.869897 -0.252682 -0.0689629 0.417941" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105081 0.0426828 0.001" pos="0.450992 -0.620537 0.733845" quat="0.745962 0.587415 -0.280198 -0.141328" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.051104 0.0199518 0.001" pos="0.105641 -0.809203 0.895484" quat="0.971004 0.154805 -0.119904 -0.137147" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0571822 0.0206398 0.001" pos="-0.189314 -0.554173 0.774658" quat="0.879551 -0.099048 -0.164349 -0.435396" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0739209 0.0331509 0.001" pos="0.119689 -0.81059 0.881877" quat="0.793003 -0.0501774 -0.0112697 -0.607044" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.100085 0.0383852 0.001" pos="-0.376703 -0.325487 0.678783" quat="0.409665 0.0520155 0.261906 0.872281" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109566 0.0445348 0.001" pos="-0.0626636 -0.438846 0.858188" quat="0.784333 0.0762112 -0.101753 0.607174" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.119148 0.05 0.001" pos="0.0801925 -0.905412 0.837167" quat="0.772656 -0.298148 0.373699 -0.417684" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0979496 0.0380342 0.001" pos="-0.00360742 -0.723303 0.956884" quat="0.291401 0.450675 0.0482222 0.842408" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.11908 0.0444607 0.001" pos="-0.367048 -0.435008 0.796971" quat="0.283747 -0.0330422 -0.283716 0.915369" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124058 0.0450044 0.001" pos="-0.299197 -0.360148 0.818174" quat="0.650508 0.239538 -0.543858 0.472948" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0905263 0.0403231 0.001" pos="0.021665 -0.844623 0.788234" quat="0.66089 0.0888349 0.204726 -0.716533" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0539574 0.020235 0.001" pos="0.304577 -0.691225 0.786393" quat="0.57311 0.35 0.00817076 0.74093" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.122234 0.0474511 0.001" pos="-0.377997 -0.340796 0.74035" quat="0.0524686 0.0103924 -0.404009 -0.91319" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0607154 0.0248648 0.001" pos="0.414935 -0.673833 0.760733" quat="0.685128 -0.296559 -0.348604 -0.566681" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0525575 0.0207823 0.001" pos="-0.01851 -0.302602 0.586664" quat="0.401676 -0.0894518 0.103835 0.905468" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.117506 0.0367075 0.001" pos="-0.0476798 -0.594569 0.953245" quat="0.631061 0.0225494 -0.217454 0.74429" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0595763 0.025272 0.001" pos="0.0231004 -0.755754 0.949851" quat="0.397388 0.543316 -0.0903313 0.733982" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0967215 0.0331671 0.001" pos="-0.0607964 -0.769995 0.945674" quat="0.125611 0.278007 -0.083157 0.948693" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.060363 0.0250188 0.001" pos="-0.0110213 -0.772468 0.944179" quat="0.312197 0.206244 -0.393577 0.839698" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.12122 0.05 0.001" pos="0.151817 -0.303565 0.681927" quat="0.671401 0.543293 0.330969 0.38015" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.101792 0.0316037 0.001" pos="0.384341 -0.733252 0.689516" quat="0.75827 -0.0959999 0.0406218 -0.643553" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0745057 0.0330562 0.001" pos="0.0154612 -0.815994 0.779158" quat="0.597501 0.19439 0.0756043 -0.774267" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0519281 0.0195228 0.001" pos="-0.170096 -0.536553 0.764658" quat="0.729485 0.301386 -0.265571 -0.553615" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0681358 0.0244173 0.001" pos="-0.292974 -0.30321 0.7583" quat="0.493203 0.437874 -0.475692 0.582009" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0420134 0.015 0.001" pos="0.394287 -0.778748 0.69939" quat="0.923244 -0.0942529 0.29735 -0.224321" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.111668 0.0365075 0.001" pos="0.427677 -0.743608 0.763583" quat="0.663379 -0.331751 -0.0274175 -0.670163" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0734237 0.024694 0.001" pos="0.178045 -0.674332 0.898162" quat="0.792312 -0.521535 -0.164947 0.270251" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0474561 0.0164524 0.001" pos="0.420966 -0.68391 0.738737" quat="0.729502 -0.125575 -0.291729 -0.605765" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.122586 0.0462972 0.001" pos="-0.0929639 -0.824992 0.852118" quat="0.210108 0.0442255 -0.170793 -0.961628" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0458161 0.0198287 0.001" pos="-0.12571 -0.56664 0.808829" quat="0.79674 -0.123823 -0.510071 -0.299501" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.059302 0.026399 0.001" pos="0.0131326 -0.77033 0.936764" quat="0.609837 0.40964 -0.56802 -0.371007" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.11115 0.0464911 0.001" pos="0.122288 -0.279043 0.677006" quat="0.633378 -0.715954 -0.292906 0.0211747" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0779593 0.0254255 0.001" pos="0.0783408 -0.654127 0.948588" quat="0.52112 0.273906 -0.0910251 0.803196" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0484277 0.0205387 0.001" pos="-0.0395425 -0.761568 0.856328" quat="0.422013 0.077964 -0.0789372 -0.899775" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.115103 0.0350811 0.001" pos="0.0146931 -0.62193 0.83243" quat="0.932569 0.210272 -0.175624 -0.235069" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0559751 0.0189702 0.001" pos="-0.248861 -0.542086 0.694963" quat="0.323564 0.403945 -0.318312 -0.794237" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0630454 0.024331 0.001" pos="0.398394 -0.812224 0.704332" quat="0.877351 0.0655793 0.156742 -0.448762" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0778724 0.0332255 0.001" pos="0.120823 -0.833069 0.868372" quat="0.79037 -0.534968 0.169185 -0.245968" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0910702 0.03067 0.001" pos="0.0479894 -0.626945 0.931225" quat="0.572384 0.21388 -0.135442 0.779928" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.115316 0.0428521 0.001" pos="-0.0139797 -0.783385 0.949049" quat="0.382449 -0.0827806 -0.486053 -0.78143" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.118335 0.0462537 0.001" pos="0.363761 -0.632519 0.806915" quat="0.800104 0.153764 -0.0666179 0.57598" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.113872 0.0474894 0.001" pos="-0.0201678 -0.453932 0.84782" quat="0.865278 0.182935 -0.0447294 0.464574" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0494023 0.0205938 0.001" pos="0.0342917 -0.750202 0.94389" quat="0.828903 -0.182609 -0.185752 -0.495046" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.122793 0.0394609 0.001" pos="0.068786 -0.918532 0.842496" quat="0.620505 0.452987 -0.205849 -0.606137" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0731909 0.0262591 0.001" pos="0.153927 -0.670049 0.842061" quat="0.866412 0.390158 0.13955 0.278625" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.103431 0.0403602 0.001" pos="-0.302775 -0.45944 0.825911" quat="0.0515809 0.133827 0.278963 0.949531" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0803088 0.0344732 0.001" pos="-0.00210318 -0.876058 0.869333" quat="0.490559 -0.142103 0.468326 -0.720992" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.100172 0.0446081 0.001" pos="-0.2974 -0.601012 0.715773" quat="0.503299 0.0929646 0.285673 -0.810209" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.103682 0.0445834 0.001" pos="-0.214274 -0.457663 0.878148" quat="0.793451 0.11578 -0.509856 0.311572" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0462361 0.0172342 0.001" pos="-0.276585 -0.462348 0.819108" quat="0.556612 0.112798 -0.373829 0.733288" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0855814 0.0341921 0.001" pos="-0.0956402 -0.666718 0.874717" quat="0.237682 -0.0648642 -0.155723 0.956583" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0679065 0.0208311 0.001" pos="-0.280143 -0.484376 0.677624" quat="0.621331 -0.127316 0.0664236 -0.770277" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0642349 0.0217422 0.001" pos="-0.00185438 -0.791236 0.927015" quat="0.766651 -0.10447 -0.101326 -0.625352" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.063846 0.0271118 0.001" pos="-0.107323 -0.46766 0.7804" quat="0.94244 0.140954 -0.135475 0.271268" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0805359 0.0359105 0.001" pos="-0.321089 -0.548334 0.733098" quat="0.316537 0.122137 0.309912 -0.888168" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0771528 0.0282768 0.001" pos="0.0601996 -0.746263 0.972659" quat="0.768514 -0.0375071 -0.533271 0.351569" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0593534 0.0199755 0.001" pos="-0.0042599 -0.818939 0.832089" quat="0.38574 0.129713 -0.0735021 -0.910482" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.062165 0.0196575 0.001" pos="-0.34045 -0.43534 0.668419" quat="0.420722 -0.137991 0.344332 -0.827881" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.114988 0.0434091 0.001" pos="-0.178528 -0.542327 0.885667" quat="0.869211 -0.162104 -0.434913 -0.170428" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0777689 0.0331324 0.001" pos="0.129872 -0.827782 0.917303" quat="0.981931 0.0523062 -0.105309 -0.148274" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.102515 0.0452764 0.001" pos="-0.152431 -0.351248 0.799983" quat="0.907213 -0.162721 -0.363806 -0.134656" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0421079 0.0176591 0.001" pos="-0.221587 -0.561404 0.752002" quat="0.752938 -0.227758 0.210655 -0.580375" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0899797 0.0271312 0.001" pos="-0.292205 -0.553518 0.695869" quat="0.414959 0.0825954 0.321358 -0.847181" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0807008 0.0296588 0.001" pos="0.00187159 -0.379551 0.681484" quat="0.249898 0.0546127 0.0506629 0.965402" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0454052 0.015 0.001" pos="0.41089 -0.577149 0.747355" quat="0.871442 -0.267978 -0.166732 -0.375469" material="leaf"/>
    <geom name="leaf_144" type="ellipsoid" size="0.102902 0.0321456 0.001" pos="0.433176 -0.628535 0.740008" quat="0.925882 0.111641 -0.233821 -0.274967" material="leaf"/>
    <geom name="leaf_145" type="ellipsoid" size="0.0738888 0.0304472 0.001" pos="-0.0505822 -0.829235 0.883805" quat="0.214822 0.00685598 0.000554712 -0.976629" material="leaf"/>
    <geom name="leaf_146" type="ellipsoid" size="0.064926 0.0270619 0.001" pos="0.0395553 -0.738722 0.935617" quat="0.741368 0.0492473 -0.565502 0.357987" material="leaf"/>
    <geom name="leaf_147" type="ellipsoid" size="0.0682896 0.0215664 0.001" pos="-0.0487087 -0.642984 0.900939" quat="0.510631 -0.0768858 -0.2973 0.803092" material="leaf"/>
    <geom name="leaf_148" type="ellipsoid" size="0.0705003 0.0228328 0.001" pos="-0.311222 -0.272331 0.612358" quat="0.427872 -0.340714 0.195018 0.81413" material="leaf"/>
    <geom name="leaf_149" type="ellipsoid" size="0.100876 0.0376649 0.001" pos="-0.0231277 -0.4412 0.725911" quat="0.0760331 -0.169321 0.0677688 -0.980284" material="leaf"/>
    <geom name="leaf_150" type="ellipsoid" size="0.0959685 0.0384884 0.001" pos="-0.331585 -0.328466 0.760709" quat="0.564499 0.207221 -0.263232 0.754393" material="leaf"/>
    <geom name="leaf_151" type="ellipsoid" size="0.0491456 0.0180378 0.001" pos="0.390705 -0.736499 0.682196" quat="0.871847 -0.39894 0.198085 0.203698" material="leaf"/>
    <geom name="leaf_152" type="ellipsoid" size="0.0550354 0.0168703 0.001" pos="-0.0261704 -0.657801 0.850784" quat="0.361659 -0.121561 -0.264033 0.88584" material="leaf"/>
    <geom name="leaf_153" type="ellipsoid" size="0.117953 0.041934 0.001" pos="-0.250446 -0.423102 0.823571" quat="0.665124 -0.114046 -0.434141 -0.596763" material="leaf"/>
    <geom name="leaf_154" type="ellipsoid" size="0.0478853 0.0178977 0.001" pos="0.0711672 -0.313281 0.659131" quat="0.873196 -0.401353 -0.264945 0.0790506" material="leaf"/>
    <geom name="leaf_155" type="ellipsoid" size="0.0572602 0.024711 0.001" pos="-0.0210677 -0.840335 0.868839" quat="0.374683 0.0748482 0.115601 -0.916868" material="leaf"/>
    <geom name="leaf_156" type="ellipsoid" size="0.0701452 0.0217668 0.001" pos="0.208794 -0.49614 0.653747" quat="0.873854 -0.341193 0.208962 -0.276225" material="leaf"/>
    <geom name="leaf_157" type="ellipsoid" size="0.110349 0.0452476 0.001" pos="0.114272 -0.342444 0.737595" quat="0.613081 -0.0723834 -0.517591 0.592446" material="leaf"/>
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
    <body name="avocado" pos="0.00399031 -0.383712 0.577027" quat="0.997839 -0.0524869 -0.0395377 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197478 0.0197478 0.0237219" pos="0 0 -0.00858936" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.013006 0.013006 0.0210157" pos="0 0 0.0112956" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0303113 4.3158e-05 0.00108044 0.0484411" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="4.3158e-05 0.00108044 0.0484411 0.000172632 0.00432175 0.0665709" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.000172632 0.00432175 0.0665709 0.000388422 0.00972393 0.0847007" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00970766 -0.00145952 0.632275" xyaxes="-0.998949 -0.045826 0 0.00661213 -0.144136 0.989536" fovy="69.4"/>
  </worldbody>
</mujoco>
