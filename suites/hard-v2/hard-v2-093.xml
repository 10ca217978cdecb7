<mujoco model="hard-v2-093">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.285899" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.285899 -0.047775 -0.445435 0.534586" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.047775 -0.445435 0.534586 -0.0736344 -0.427399 0.735796" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0736344 -0.427399 0.735796 -0.0743926 -0.450752 0.885707" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0736344 -0.427399 0.735796 -0.124076 -0.40593 0.8134" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0736344 -0.427399 0.735796 -0.0930462 -0.438224 0.8679" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.047775 -0.445435 0.534586 -0.0244909 -0.387513 0.698846" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0244909 -0.387513 0.698846 -0.0310446 -0.375685 0.777015" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0244909 -0.387513 0.698846 -0.0348509 -0.360578 0.740469" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.047775 -0.445435 0.534586 -0.0447952 -0.344178 0.667028" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.285899 -0.117323 -0.554422 0.517311" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.117323 -0.554422 0.517311 -0.200721 -0.625285 0.673549" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.200721 -0.625285 0.673549 -0.230583 -0.708129 0.792502" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.200721 -0.625285 0.673549 -0.234223 -0.717745 0.777654" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.200721 -0.625285 0.673549 -0.263401 -0.698938 0.743155" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.117323 -0.554422 0.517311 -0.269693 -0.594803 0.584949" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.269693 -0.594803 0.584949 -0.357917 -0.654113 0.654412" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.269693 -0.594803 0.584949 -0.359377 -0.639864 0.674711" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.0069282" fromto="-0.117323 -0.554422 0.517311 -0.14711 -0.531912 0.706306" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.14711 -0.531912 0.706306 -0.155642 -0.561035 0.850896" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.14711 -0.531912 0.706306 -0.13043 -0.481218 0.831672" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.285899 -0.020896 -0.68122 0.482969" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.020896 -0.68122 0.482969 -0.163513 -0.743548 0.571574" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="-0.163513 -0.743548 0.571574 -0.278616 -0.728007 0.644019" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.163513 -0.743548 0.571574 -0.239269 -0.816794 0.638331" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.163513 -0.743548 0.571574 -0.287598 -0.802842 0.600774" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="-0.020896 -0.68122 0.482969 0.0130686 -0.828602 0.580263" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0130686 -0.828602 0.580263 0.0457987 -0.89276 0.670617" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.0130686 -0.828602 0.580263 0.0015727 -0.897163 0.67353" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0130686 -0.828602 0.580263 0.0585081 -0.891388 0.669061" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.285899 0.0765706 -0.579385 0.433823" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0765706 -0.579385 0.433823 0.132416 -0.691463 0.483079" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.132416 -0.691463 0.483079 0.206357 -0.712065 0.510013" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.132416 -0.691463 0.483079 0.156827 -0.743425 0.546817" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.132416 -0.691463 0.483079 0.16492 -0.782539 0.473682" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0765706 -0.579385 0.433823 0.0936919 -0.572016 0.547439" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0936919 -0.572016 0.547439 0.140203 -0.574091 0.609233" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0936919 -0.572016 0.547439 0.0914487 -0.568173 0.635604" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0936919 -0.572016 0.547439 0.108274 -0.525308 0.598279" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.012" fromto="0.01 -0.5 0.285899 0.0646386 -0.485331 0.456271" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0646386 -0.485331 0.456271 0.149768 -0.399973 0.523789" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.149768 -0.399973 0.523789 0.179022 -0.343386 0.601894" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.149768 -0.399973 0.523789 0.212331 -0.347309 0.531241" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00848528" fromto="0.0646386 -0.485331 0.456271 0.0461745 -0.455228 0.573718" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.0461745 -0.455228 0.573718 0.00742495 -0.427558 0.641003" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00489898" fromto="0.0461745 -0.455228 0.573718 0.0212003 -0.396306 0.629851" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.0461745 -0.455228 0.573718 0.0658645 -0.44492 0.657518" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.003" fromto="-0.0251573 -0.38631 0.706794 0.0411988 -0.368277 0.709628" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.113933 0.0365242 0.001" pos="0.0579289 -0.845689 0.777314" quat="0.847608 0.00100899 -0.475591 0.235313" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0912836 0.0404524 0.001" pos="-0.135106 -0.385993 0.796018" quat="0.0477978 -0.0903753 0.0104865 -0.994705" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.115196 0.0362685 0.001" pos="-0.298916 -0.806774 0.479427" quat="0.23023 0.442979 0.18252 -0.847024" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0831685 0.0363524 0.001" pos="-0.283679 -0.64876 0.701502" quat="0.674096 0.135963 -0.302433 0.660033" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.053932 0.0220776 0.001" pos="-0.285714 -0.864586 0.621999" quat="0.594871 -0.334709 0.127219 -0.719663" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0496592 0.021382 0.001" pos="-0.191543 -0.752837 0.774087" quat="0.881582 0.0166355 0.0422738 -0.469839" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0724665 0.0241544 0.001" pos="0.0878501 -0.653529 0.621791" quat="0.682819 0.0867517 -0.294426 -0.662982" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0875648 0.0390593 0.001" pos="-0.301011 -0.817835 0.50746" quat="0.242403 0.457276 0.115351 -0.847841" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0506445 0.0177258 0.001" pos="-0.0860806 -0.376616 0.885724" quat="0.706096 0.220795 -0.0374625 0.67177" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0558977 0.0222015 0.001" pos="0.132569 -0.824166 0.426278" quat="0.417221 0.312691 0.175413 -0.835093" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.067208 0.0284428 0.001" pos="-0.270764 -0.652936 0.828517" quat="0.403865 0.254037 -0.298279 0.826673" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.105059 0.0426165 0.001" pos="-0.237398 -0.488851 0.884356" quat="0.00334481 -0.235698 0.107642 -0.965841" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110184 0.0423389 0.001" pos="-0.114191 -0.245067 0.634899" quat="0.435284 -0.18263 -0.0737655 0.878483" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.103558 0.0416629 0.001" pos="-0.152892 -0.340222 0.715562" quat="-0.0277365 0.208209 0.207403 0.955439" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.118592 0.0357458 0.001" pos="-0.451948 -0.659193 0.587533" quat="0.0961451 0.275386 -0.0541855 -0.954978" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.119258 0.0475082 0.001" pos="-0.255185 -0.477267 0.852182" quat="0.322305 -0.126278 -0.738717 0.578334" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0467302 0.0184218 0.001" pos="0.175558 -0.760024 0.508471" quat="0.724038 -0.241878 0.0648218 -0.642699" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.120717 0.0382125 0.001" pos="-0.274701 -0.794375 0.75242" quat="0.579701 -0.341648 -0.382776 -0.633014" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0818515 0.0305087 0.001" pos="-0.158556 -0.495874 0.901854" quat="0.254433 0.0276966 -0.422295 -0.869577" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.042816 0.0191844 0.001" pos="-0.0991894 -0.356342 0.630799" quat="0.165312 0.103401 0.226419 0.954314" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.103321 0.0347363 0.001" pos="-0.342281 -0.810374 0.585517" quat="0.0248108 -0.208238 0.0820008 0.974319" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0960716 0.029619 0.001" pos="-0.137931 -0.394424 0.78855" quat="0.0890375 -0.0856246 -0.115233 -0.985628" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.084216 0.0322794 0.001" pos="-0.134296 -0.395915 0.648277" quat="0.00770662 -0.237071 0.02146 -0.971225" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0771962 0.0252708 0.001" pos="0.0487374 -0.458964 0.716177" quat="0.819381 0.215792 -0.52725 -0.0636949" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0713469 0.0265494 0.001" pos="-0.217386 -0.785839 0.70256" quat="0.297876 0.628371 -0.253709 0.672347" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0835601 0.0292118 0.001" pos="-0.448369 -0.608943 0.645756" quat="0.170107 -0.140005 0.0623273 0.973436" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.107858 0.0394784 0.001" pos="-0.0319551 -0.247498 0.599119" quat="0.732076 0.1351 0.363619 0.559995" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0793941 0.0288056 0.001" pos="-0.323662 -0.727675 0.762043" quat="0.0760103 0.0685913 -0.384493 -0.917433" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0739947 0.0312192 0.001" pos="-0.0589701 -0.459752 0.776819" quat="0.967987 -0.0527994 0.00758738 0.245267" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0966409 0.0405326 0.001" pos="-0.252896 -0.894171 0.602373" quat="0.680991 0.0908861 -0.168239 -0.706885" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.102843 0.0346198 0.001" pos="0.103445 -0.885507 0.720526" quat="0.958308 0.0763889 -0.27434 0.0233975" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0472405 0.0167229 0.001" pos="-0.24829 -0.624924 0.7427" quat="0.259418 0.34733 -0.103455 0.895188" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.110831 0.0439857 0.001" pos="-0.430496 -0.545187 0.710275" quat="0.438969 0.0878369 -0.185645 0.874715" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0810592 0.0309958 0.001" pos="-0.286121 -0.646548 0.694372" quat="0.552987 0.39388 0.0478884 0.732646" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.117027 0.0474093 0.001" pos="-0.332551 -0.727409 0.529409" quat="-0.0346783 -0.343386 -0.169277 0.923162" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0577089 0.0186558 0.001" pos="-0.0714349 -0.504834 0.853005" quat="0.76187 0.195121 -0.275912 -0.552589" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0916995 0.0276203 0.001" pos="-0.357793 -0.591888 0.770003" quat="0.552556 0.449559 -0.287084 0.640438" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0547018 0.0195175 0.001" pos="-0.14087 -0.438071 0.879505" quat="0.0372041 0.144386 0.188219 0.970743" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0413668 0.0153784 0.001" pos="0.0673061 -0.519408 0.627878" quat="0.507035 0.156845 0.0739609 0.844302" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0706292 0.0218477 0.001" pos="-0.171382 -0.775568 0.783972" quat="0.901064 0.234557 -0.129699 -0.340947" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105178 0.044975 0.001" pos="-0.307131 -0.785799 0.491347" quat="0.0451261 0.455742 0.0244413 -0.888631" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102311 0.0434828 0.001" pos="0.0861659 -0.948968 0.614352" quat="0.862232 0.304557 -0.0769642 -0.397339" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.123574 0.037897 0.001" pos="-0.268479 -0.746629 0.775525" quat="0.575076 -0.414237 -0.516338 -0.480719" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0479839 0.0196967 0.001" pos="-0.171661 -0.516086 0.858831" quat="0.384791 -0.190637 -0.384403 -0.817207" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.110056 0.0410336 0.001" pos="-0.371624 -0.666877 0.706215" quat="0.0674542 -0.0824463 0.0549269 0.992792" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0507301 0.0212145 0.001" pos="-0.40883 -0.60168 0.663305" quat="0.282358 0.0300163 0.25253 0.924987" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.100432 0.0367554 0.001" pos="0.154505 -0.68455 0.630028" quat="0.669128 -0.366096 0.167771 -0.624575" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0691969 0.0228436 0.001" pos="-0.425867 -0.606405 0.668408" quat="0.30515 -0.0579887 -0.433153 0.846108" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0988859 0.0418038 0.001" pos="-0.0881581 -0.304287 0.843103" quat="0.709017 0.371364 0.0894928 0.592769" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0896497 0.0322996 0.001" pos="0.192463 -0.47701 0.563277" quat="0.950293 0.0691418 0.173562 0.249076" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.102758 0.032732 0.001" pos="-0.0597919 -0.261799 0.785402" quat="0.614728 0.00698138 -0.0489873 0.787186" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104706 0.0449888 0.001" pos="-0.232691 -0.507447 0.882017" quat="0.19777 -0.198431 -0.402568 -0.871465" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0944948 0.0350691 0.001" pos="0.0646997 -0.40359 0.730071" quat="0.828145 0.113195 -0.547867 0.0347185" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0488898 0.0172984 0.001" pos="-0.0651493 -0.308613 0.718939" quat="0.415932 -0.29981 -0.197212 0.835597" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0571856 0.0250451 0.001" pos="-0.0216372 -0.397512 0.842693" quat="0.914617 -0.162755 -0.243148 0.279045" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.071714 0.0216302 0.001" pos="-0.304563 -0.748243 0.743558" quat="0.258262 0.0988785 0.184361 -0.943152" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0447658 0.0193315 0.001" pos="-0.220786 -0.677953 0.842833" quat="0.550655 0.52679 -0.178029 0.622557" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0957742 0.0293858 0.001" pos="0.0290745 -0.479745 0.645801" quat="0.455767 0.0974353 -0.0192544 0.884541" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0961252 0.0367821 0.001" pos="-0.189996 -0.663219 0.851037" quat="0.687536 0.431644 -0.385637 0.438477" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0840041 0.0295273 0.001" pos="-0.161309 -0.482643 0.827944" quat="0.224959 -0.092364 0.0179424 -0.969815" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0405569 0.0182405 0.001" pos="-0.375729 -0.601487 0.711404" quat="0.504585 0.313415 -0.165463 0.787265" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.062643 0.0190068 0.001" pos="0.0919118 -0.822118 0.667441" quat="0.918554 -0.0444873 -0.279859 0.275605" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0913317 0.0357491 0.001" pos="-0.0086318 -0.540038 0.654173" quat="0.134294 0.104764 0.00597045 0.98537" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.067071 0.026974 0.001" pos="0.241254 -0.670153 0.56818" quat="0.854519 -0.0835069 -0.449297 0.246893" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0731556 0.0256102 0.001" pos="0.283204 -0.383616 0.50863" quat="0.97673 0.066359 0.112875 -0.169868" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0749753 0.0282385 0.001" pos="-0.2831 -0.756237 0.670102" quat="0.178168 0.344208 0.2154 0.896315" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.064571 0.0209297 0.001" pos="-0.313782 -0.671033 0.606268" quat="0.454953 -0.137683 0.187849 0.85952" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.114108 0.0487184 0.001" pos="0.0109642 -0.82494 0.776154" quat="0.607316 0.40482 -0.290963 0.61857" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.080696 0.0245205 0.001" pos="-0.251188 -0.84431 0.525622" quat="0.586417 0.188474 0.312428 -0.723174" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.105901 0.0408314 0.001" pos="0.0340313 -0.834331 0.775806" quat="0.447341 0.501219 -0.162825 0.722602" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0633897 0.0197943 0.001" pos="0.237787 -0.378457 0.640125" quat="0.764041 -0.539509 -0.0750212 -0.345751" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0749663 0.0266537 0.001" pos="0.127359 -0.842564 0.682732" quat="0.937966 0.209621 -0.10995 0.253359" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0706615 0.0313185 0.001" pos="0.100084 -0.541082 0.675711" quat="0.25233 0.463701 -0.0471683 0.84799" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.122376 0.0414842 0.001" pos="-0.140948 -0.269947 0.810687" quat="0.614068 0.243424 0.285655 0.69431" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0918382 0.0285881 0.001" pos="0.198237 -0.249246 0.491249" quat="0.60247 -0.266589 -0.0220928 0.751979" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0458574 0.015 0.001" pos="-0.273124 -0.85057 0.577691" quat="0.655465 0.131859 0.0788736 -0.739431" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0676783 0.0274891 0.001" pos="-0.403796 -0.698148 0.636429" quat="0.42828 0.218971 0.0949543 -0.871557" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.054999 0.024174 0.001" pos="0.117316 -0.701885 0.578269" quat="0.0532326 0.546547 0.136333 0.82454" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.117183 0.0353729 0.001" pos="-0.149887 -0.290267 0.620346" quat="0.32353 -0.0271423 0.0637403 0.943678" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0995077 0.0343398 0.001" pos="0.262411 -0.65844 0.435757" quat="0.920429 0.112134 0.328632 0.179547" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0535223 0.0178002 0.001" pos="0.0787362 -0.821699 0.64065" quat="0.947619 -0.026655 -0.236538 0.21297" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0735077 0.0328703 0.001" pos="0.147827 -0.471576 0.651109" quat="0.9376 0.315072 -0.0737729 -0.127255" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0585731 0.0252402 0.001" pos="0.215924 -0.782766 0.518659" quat="0.758404 -0.119208 0.0115235 -0.640687" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.101023 0.0412129 0.001" pos="0.251476 -0.657313 0.428414" quat="0.819266 0.433035 0.374312 0.0342881" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100444 0.0402154 0.001" pos="0.276461 -0.625699 0.503276" quat="0.908287 -0.136538 -0.0430046 0.393093" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.112561 0.0461187 0.001" pos="-0.320331 -0.721598 0.659386" quat="0.343601 0.165628 -0.428796 0.818926" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0947852 0.0399444 0.001" pos="0.0212226 -0.347661 0.531307" quat="0.641737 -0.0714869 0.331454 0.687896" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0432904 0.0162649 0.001" pos="0.0237333 -0.929381 0.645299" quat="0.449634 0.306108 -0.441668 -0.713482" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0684166 0.027262 0.001" pos="-0.388493 -0.709662 0.641937" quat="0.477512 0.288073 -0.11487 -0.822071" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113416 0.05 0.001" pos="0.277123 -0.808088 0.499929" quat="0.977408 -0.0771248 -0.0832691 -0.178301" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.113018 0.0492579 0.001" pos="0.262173 -0.290083 0.634341" quat="0.65192 0.519296 -0.210815 0.510774" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0701219 0.0306544 0.001" pos="-0.30814 -0.648336 0.638857" quat="0.56636 0.0762606 0.161865 0.8045" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0828238 0.033683 0.001" pos="-0.198219 -0.761839 0.737173" quat="0.828915 -0.225777 0.0482745 -0.509503" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0625299 0.0210954 0.001" pos="0.233435 -0.653205 0.53581" quat="0.755138 -0.472232 -0.40581 0.205139" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0955637 0.031741 0.001" pos="0.093304 -0.330546 0.666471" quat="0.105136 0.333387 -0.0635097 0.934755" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0802577 0.0280035 0.001" pos="-0.304583 -0.731997 0.669008" quat="0.441007 -0.0919029 0.772165 -0.448138" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.123998 0.0481161 0.001" pos="0.00717071 -0.324052 0.693105" quat="0.520055 0.135687 -0.0262373 0.842878" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0795649 0.0321398 0.001" pos="-0.109365 -0.395249 0.805104" quat="0.786234 0.0346705 0.12889 0.603341" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0948067 0.0285152 0.001" pos="-0.204679 -0.746663 0.819251" quat="0.771683 -0.39725 -0.24765 -0.430542" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0937284 0.0364586 0.001" pos="0.0286898 -0.377678 0.739826" quat="0.909502 -0.10361 -0.344315 -0.20861" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.101115 0.0381888 0.001" pos="-0.263735 -0.531242 0.815655" quat="0.09119 0.102786 -0.141726 0.980323" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0966334 0.0302908 0.001" pos="-0.333881 -0.761741 0.671745" quat="0.732934 0.265453 -0.304225 -0.547531" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0796156 0.027411 0.001" pos="-0.14876 -0.743557 0.774681" quat="0.907475 0.258636 -0.162719 -0.288303" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.101631 0.0430092 0.001" pos="-0.183129 -0.386994 0.798117" quat="0.504111 0.190343 0.334549 0.773123" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.101936 0.0436711 0.001" pos="0.0977506 -0.870403 0.486284" quat="0.416461 0.231869 -0.515741 -0.711905" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0727204 0.0297698 0.001" pos="-0.290167 -0.683712 0.836022" quat="0.0135352 0.425367 0.430713 0.795843" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0945341 0.0351576 0.001" pos="-0.130043 -0.537767 0.85515" quat="0.428659 0.247494 -0.521665 -0.694884" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0400991 0.015 0.001" pos="-0.0346377 -0.310653 0.624902" quat="0.676453 -0.372801 -0.0714957 0.631125" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.119804 0.0466782 0.001" pos="0.0852311 -0.876297 0.490181" quat="0.469683 -0.0918591 0.0562301 -0.876241" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0734272 0.0240691 0.001" pos="-0.119114 -0.471566 0.872447" quat="0.705134 -0.17563 -0.3224 -0.606629" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0799536 0.0256435 0.001" pos="0.115051 -0.914443 0.61341" quat="0.89012 0.360337 0.0489222 -0.27468" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0706972 0.0226408 0.001" pos="-0.254493 -0.674424 0.693013" quat="0.529062 0.469485 -0.0845767 0.7018" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0538082 0.0175446 0.001" pos="0.0252927 -0.956841 0.656486" quat="0.585375 -0.0936364 0.293317 -0.750022" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.052476 0.0188784 0.001" pos="-0.190549 -0.825929 0.671598" quat="0.802732 -0.20807 -0.394879 -0.395473" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.106506 0.0453512 0.001" pos="-0.153218 -0.593458 0.857789" quat="0.61175 -0.24714 -0.246242 -0.709964" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0493375 0.0206227 0.001" pos="0.244777 -0.344358 0.477329" quat="0.812919 0.335974 0.455343 -0.137649" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0806622 0.0255516 0.001" pos="-0.00550699 -0.434377 0.906284" quat="0.950055 0.234389 -0.194132 0.0690613" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.117044 0.0483363 0.001" pos="0.242905 -0.600338 0.512605" quat="0.905843 0.0754788 -0.0519152 0.41359" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.043452 0.015 0.001" pos="-0.313744 -0.724465 0.600427" quat="0.0310876 -0.346247 -0.0340408 0.93701" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0988752 0.0381822 0.001" pos="-0.276438 -0.666886 0.869496" quat="0.292017 0.476958 -0.0493363 0.827528" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0587668 0.0194279 0.001" pos="-0.0681634 -0.510925 0.857788" quat="0.957651 0.0703663 -0.199215 -0.195619" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0760073 0.0235679 0.001" pos="-0.348925 -0.748116 0.589847" quat="0.113467 0.317558 -0.0115494 -0.941355" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.068907 0.0254728 0.001" pos="-0.0473584 -0.293614 0.783218" quat="0.611589 0.169543 0.149737 0.758151" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0859199 0.0351463 0.001" pos="-0.318243 -0.808922 0.583374" quat="0.114473 0.198953 0.426929 -0.874669" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0596819 0.0205151 0.001" pos="0.161621 -0.583013 0.656412" quat="0.984761 0.00755954 -0.142228 -0.0998011" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.115722 0.0456652 0.001" pos="0.00546609 -1.01442 0.644936" quat="0.458842 0.36769 -0.364547 -0.722062" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0838177 0.0281524 0.001" pos="-0.130997 -0.372592 0.687451" quat="0.116451 -0.231361 -0.315927 -0.912744" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0819181 0.0281084 0.001" pos="-0.208749 -0.905655 0.627778" quat="0.796576 -0.0202053 0.058695 -0.601343" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.104034 0.037069 0.001" pos="-0.334875 -0.799072 0.579579" quat="0.0483547 -0.194396 0.147865 0.968508" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.107052 0.0407513 0.001" pos="0.0373025 -0.279559 0.61324" quat="0.91135 -0.0912763 0.0771516 0.393901" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0723604 0.0283048 0.001" pos="-0.34457 -0.775712 0.661189" quat="0.178031 0.377135 -0.0172481 0.908723" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.105525 0.0374729 0.001" pos="-0.0988075 -0.318853 0.830802" quat="0.652803 0.0659176 -0.165283 0.736332" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.117833 0.0489129 0.001" pos="-0.340863 -0.645668 0.790714" quat="0.0830734 0.187663 0.195978 0.958892" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.121301 0.05 0.001" pos="-0.391936 -0.527722 0.723692" quat="0.481602 0.244569 -0.13588 0.830531" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.102816 0.0329686 0.001" pos="0.0922603 -0.275444 0.579925" quat="0.390772 0.167339 0.273833 0.862734" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.109509 0.0330638 0.001" pos="0.203231 -0.250309 0.529714" quat="0.743601 0.279679 0.429438 0.429441" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0734665 0.0272647 0.001" pos="0.221958 -0.579464 0.575862" quat="0.963437 -0.184002 0.194682 0.00566375" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.055302 0.0223707 0.001" pos="0.0465545 -0.515758 0.649004" quat="0.419936 0.0660168 -0.0852737 0.901123" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0968129 0.0385814 0.001" pos="0.297251 -0.365093 0.460711" quat="0.936541 0.0513041 0.331117 -0.103053" material="leaf"/>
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
    <body name="avocado" pos="0.0387259 -0.375827 0.607054" quat="0.993515 -0.0945923 0.0630915 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0199314 0.0199314 0.0306194" pos="0 0 -0.00102168" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0191049 0.0191049 0.0302975" pos="0 0 0.00134358" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.029641 -0.00116622 -0.00132153 0.0536443" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00116622 -0.00132153 0.0536443 -0.00466489 -0.00528613 0.0776476" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00466489 -0.00528613 0.0776476 -0.010496 -0.0118938 0.101651" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00796959 -0.00440286 0.589989" xyaxes="-0.990102 -0.140352 0 0.000898005 -0.00633492 0.99998" fovy="69.4"/>
  </worldbody>
</mujoco>
