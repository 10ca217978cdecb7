<mujoco model="hard-v2-015">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.307991" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.307991 0.038819 -0.691403 0.53433" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.038819 -0.691403 0.53433 0.117267 -0.840522 0.615131" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="0.117267 -0.840522 0.615131 0.116654 -0.921192 0.699378" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="0.117267 -0.840522 0.615131 0.191025 -0.905139 0.690886" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="0.117267 -0.840522 0.615131 0.207103 -0.918713 0.674422" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.038819 -0.691403 0.53433 0.0817758 -0.848264 0.618142" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.0817758 -0.848264 0.618142 0.0631193 -0.941009 0.677556" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.0817758 -0.848264 0.618142 0.146525 -0.953265 0.653319" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.038819 -0.691403 0.53433 0.00696342 -0.755462 0.711621" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="0.00696342 -0.755462 0.711621 -0.0563049 -0.836189 0.822779" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.00696342 -0.755462 0.711621 0.0108407 -0.853444 0.797641" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.307991 0.0844919 -0.565544 0.465983" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="0.0844919 -0.565544 0.465983 0.186311 -0.526271 0.523901" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="0.186311 -0.526271 0.523901 0.255685 -0.47297 0.522359" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.186311 -0.526271 0.523901 0.233925 -0.481749 0.577384" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00848528" fromto="0.0844919 -0.565544 0.465983 0.0853095 -0.586419 0.587292" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0853095 -0.586419 0.587292 0.0726809 -0.589827 0.670149" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.0853095 -0.586419 0.587292 0.128255 -0.605881 0.668418" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.0853095 -0.586419 0.587292 0.104635 -0.537854 0.670156" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.307991 0.0578919 -0.456406 0.449527" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0578919 -0.456406 0.449527 0.0469436 -0.445243 0.56491" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.0469436 -0.445243 0.56491 0.018465 -0.435585 0.640855" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.0469436 -0.445243 0.56491 0.0470648 -0.454523 0.647309" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0469436 -0.445243 0.56491 0.0792321 -0.410005 0.633718" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0578919 -0.456406 0.449527 0.0347103 -0.439569 0.546417" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0347103 -0.439569 0.546417 0.0619395 -0.418485 0.601189" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.0347103 -0.439569 0.546417 -0.000983998 -0.398126 0.591781" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0578919 -0.456406 0.449527 0.087651 -0.373209 0.496922" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="0.087651 -0.373209 0.496922 0.0824331 -0.314386 0.535989" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="0.087651 -0.373209 0.496922 0.0847591 -0.326605 0.536829" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="0.087651 -0.373209 0.496922 0.126142 -0.337229 0.535886" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.012" fromto="0.01 -0.5 0.307991 -0.0410862 -0.478896 0.55723" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.0069282" fromto="-0.0410862 -0.478896 0.55723 -0.0976683 -0.489097 0.725707" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0976683 -0.489097 0.725707 -0.172837 -0.522816 0.814144" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.004" fromto="-0.0976683 -0.489097 0.725707 -0.173076 -0.526331 0.820179" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="-0.0976683 -0.489097 0.725707 -0.168709 -0.520717 0.816302" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0410862 -0.478896 0.55723 -0.0350456 -0.341758 0.70397" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0350456 -0.341758 0.70397 -0.0364299 -0.327876 0.709899" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0350456 -0.341758 0.70397 -0.025991 -0.32944 0.71861" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.0069282" fromto="-0.0410862 -0.478896 0.55723 -0.143847 -0.479851 0.675441" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.143847 -0.479851 0.675441 -0.172823 -0.507656 0.786232" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.143847 -0.479851 0.675441 -0.224557 -0.513055 0.75263" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.307991 -0.0952035 -0.573956 0.567622" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.0069282" fromto="-0.0952035 -0.573956 0.567622 -0.136523 -0.656244 0.717722" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="-0.136523 -0.656244 0.717722 -0.120387 -0.706277 0.820802" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.004" fromto="-0.136523 -0.656244 0.717722 -0.211294 -0.710017 0.802684" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.004" fromto="-0.136523 -0.656244 0.717722 -0.185872 -0.638072 0.822374" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="-0.0952035 -0.573956 0.567622 -0.120738 -0.539988 0.7395" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.004" fromto="-0.120738 -0.539988 0.7395 -0.0882676 -0.51866 0.851429" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.004" fromto="-0.120738 -0.539988 0.7395 -0.185289 -0.477931 0.834567" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.004" fromto="-0.120738 -0.539988 0.7395 -0.160382 -0.471327 0.854756" material="bark"/>
    <geom name="branch_51" type="capsule" size="0.0069282" fromto="-0.0952035 -0.573956 0.567622 -0.132268 -0.652205 0.73752" material="bark"/>
    <geom name="branch_52" type="capsule" size="0.00489898" fromto="-0.132268 -0.652205 0.73752 -0.110363 -0.660288 0.880737" material="bark"/>
    <geom name="branch_53" type="capsule" size="0.00489898" fromto="-0.132268 -0.652205 0.73752 -0.105837 -0.689974 0.853967" material="bark"/>
    <geom name="branch_54" type="capsule" size="0.003" fromto="-0.0350456 -0.341758 0.70397 0.0444118 -0.415582 0.656347" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.104255 0.0377168 0.001" pos="-0.0961695 -0.830521 0.814063" quat="0.119462 -0.209583 -0.175621 -0.954443" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0584339 0.0241609 0.001" pos="-0.0984824 -0.648331 0.853433" quat="0.782291 0.229184 -0.257404 0.518882" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0433567 0.015 0.001" pos="-0.24314 -0.637599 0.811164" quat="-0.0122591 -0.0958092 -0.1679 0.981061" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0802271 0.0325229 0.001" pos="0.0749143 -0.266795 0.56109" quat="0.522614 0.0272603 -0.294499 0.799626" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.104728 0.0329404 0.001" pos="0.32703 -0.545608 0.513955" quat="0.838294 -0.514517 0.125737 -0.129323" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0745618 0.0255196 0.001" pos="0.0765879 -0.338919 0.597859" quat="0.108808 0.571903 0.0177308 0.81288" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0941648 0.0360116 0.001" pos="-0.0820184 -0.858474 0.849527" quat="0.105695 -0.254009 -0.200285 -0.940316" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.123356 0.0486989 0.001" pos="-0.054981 -0.372274 0.691628" quat="0.345843 0.10776 -0.17803 0.914924" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.103863 0.0411971 0.001" pos="-0.279486 -0.427923 0.782082" quat="0.243621 -0.210733 0.0911315 0.942303" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.120169 0.0458565 0.001" pos="0.153537 -0.528501 0.61896" quat="0.884373 -0.334689 0.024819 -0.324426" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0686375 0.0250342 0.001" pos="-0.236678 -0.498606 0.87143" quat="0.126908 -0.149413 0.215583 -0.956606" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0750122 0.0330927 0.001" pos="-0.213738 -0.593318 0.787953" quat="0.304691 0.396273 -0.447551 -0.741504" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0548703 0.0168912 0.001" pos="0.0638789 -0.273525 0.498185" quat="0.551511 -0.212492 0.165674 0.789452" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0555623 0.0226421 0.001" pos="0.210292 -0.956091 0.619307" quat="0.78127 0.157866 0.29861 -0.524908" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.067278 0.0249471 0.001" pos="-0.11227 -0.782455 0.823156" quat="0.144321 0.235824 0.397694 0.87487" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.124111 0.05 0.001" pos="-0.296588 -0.558734 0.794104" quat="0.307584 -0.0863205 0.065039 0.945363" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.10828 0.0431669 0.001" pos="0.255704 -0.885159 0.568628" quat="0.944952 0.0979253 0.302683 -0.0765446" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.110225 0.0378993 0.001" pos="0.160863 -0.331513 0.584389" quat="0.910096 0.0969065 0.224581 0.334512" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0905008 0.0405901 0.001" pos="-0.0672046 -0.755608 0.894221" quat="0.83504 0.0851388 -0.130331 -0.527706" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.110175 0.0473028 0.001" pos="-0.09353 -0.44094 0.89695" quat="0.89627 -0.0579328 -0.389578 0.203893" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0786263 0.0263809 0.001" pos="0.135146 -1.00112 0.732986" quat="0.394851 -0.532282 -0.0727869 -0.745299" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108086 0.0407475 0.001" pos="-0.0552473 -0.96093 0.680973" quat="0.102244 -0.0536004 0.193056 -0.974373" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0746485 0.0261165 0.001" pos="-0.146468 -0.738878 0.903376" quat="0.544478 -0.0550547 -0.159088 -0.821708" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0995949 0.0427593 0.001" pos="-0.147924 -0.843417 0.762254" quat="0.0631976 0.183165 -0.285097 -0.93871" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109528 0.0483181 0.001" pos="-0.246583 -0.545394 0.890954" quat="0.145098 -0.328141 0.400732 -0.84302" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.101291 0.0311288 0.001" pos="0.136965 -0.495828 0.680354" quat="0.789957 -0.0143619 -0.282401 0.544069" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0523123 0.0181292 0.001" pos="0.247718 -0.423737 0.551114" quat="0.741121 -0.0416374 -0.318031 0.589799" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0607071 0.0262889 0.001" pos="-0.192874 -0.458295 0.827064" quat="0.504936 -0.00310549 -0.378345 0.775812" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0572683 0.0252084 0.001" pos="0.0701359 -0.834502 0.820909" quat="0.929778 -0.225909 -0.281846 -0.0709997" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0865447 0.0288835 0.001" pos="-0.237322 -0.446977 0.831935" quat="0.415712 -0.0753134 -0.371784 0.826613" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0982616 0.0311932 0.001" pos="0.219224 -0.381108 0.522162" quat="0.672076 0.0905418 0.103316 0.727628" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.119383 0.0394678 0.001" pos="-0.106503 -0.633438 0.9189" quat="0.653473 -0.0715833 -0.308865 -0.68735" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0694507 0.0219471 0.001" pos="-0.0786889 -0.493009 0.825116" quat="0.846615 -0.0849295 -0.524952 -0.0213477" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0638316 0.0260317 0.001" pos="-0.211693 -0.58299 0.78334" quat="0.483968 0.0780324 0.236257 -0.838968" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0534159 0.0229076 0.001" pos="0.235578 -0.930418 0.617413" quat="0.787796 -0.438765 0.431981 0.0159628" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0584983 0.0192361 0.001" pos="0.0414964 -0.649133 0.62659" quat="0.44592 0.18527 -0.451777 -0.750152" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0751005 0.027227 0.001" pos="-0.148017 -0.49527 0.896262" quat="0.676343 0.424615 -0.381507 0.465527" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.098609 0.0389465 0.001" pos="-0.205941 -0.620563 0.927576" quat="0.112761 0.258151 0.275818 0.919004" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0496929 0.0192106 0.001" pos="0.171555 -0.340408 0.494362" quat="0.965918 0.0799451 0.242921 0.0400027" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0409745 0.0161891 0.001" pos="-0.120283 -0.47603 0.81192" quat="0.468739 0.351472 0.350426 0.73072" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.105446 0.0465269 0.001" pos="-0.0913652 -0.589114 0.860601" quat="0.649172 -0.552803 -0.0235844 -0.521947" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.118025 0.0482017 0.001" pos="-0.225763 -0.415761 0.726017" quat="0.418025 -0.227953 0.0712081 0.876483" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.117233 0.0447773 0.001" pos="-0.299764 -0.622121 0.835759" quat="0.375577 -0.0459833 -0.496148 0.78145" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104341 0.0398334 0.001" pos="-0.124402 -0.490717 0.916931" quat="0.771822 0.264234 -0.474182 0.331094" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0467281 0.0155182 0.001" pos="-0.200958 -0.565724 0.750535" quat="0.743348 0.00574378 -0.160434 -0.649354" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.111223 0.0481008 0.001" pos="-0.287443 -0.463989 0.780327" quat="0.140385 0.0859497 0.238672 0.957048" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.108001 0.039729 0.001" pos="-0.0297057 -1.00346 0.626443" quat="0.287827 0.199553 0.0745321 -0.933691" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0881331 0.0368287 0.001" pos="-0.0704406 -0.605636 0.897574" quat="0.820295 0.0771337 -0.248675 0.509241" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0410343 0.015 0.001" pos="-0.0578349 -0.696773 0.825592" quat="0.937445 0.319295 -0.0229106 -0.136829" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0671424 0.0212426 0.001" pos="-0.125369 -0.753668 0.736048" quat="0.628246 0.37305 -0.21606 -0.647656" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0832999 0.0280103 0.001" pos="0.203474 -0.389474 0.541227" quat="0.961167 0.13639 -0.110212 -0.213095" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.108599 0.0488112 0.001" pos="0.1429 -1.01377 0.690535" quat="0.584279 0.053206 -0.138597 -0.797858" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.096337 0.0420331 0.001" pos="0.0745102 -0.605399 0.748404" quat="0.381856 -0.479297 -0.0520843 -0.788509" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.123767 0.0439243 0.001" pos="-0.0635822 -0.492609 0.946977" quat="0.907702 0.118141 -0.402483 -0.0112825" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0425586 0.015 0.001" pos="-0.21574 -0.567142 0.770232" quat="0.756943 0.0601971 -0.249782 -0.600851" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0816753 0.0333146 0.001" pos="-0.0133568 -0.717745 0.84924" quat="0.862757 -0.483686 0.092574 -0.114579" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0540511 0.0213745 0.001" pos="-0.14974 -0.583747 0.811414" quat="0.751184 -0.0604503 -0.0767047 -0.652829" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.119583 0.0430438 0.001" pos="0.151165 -0.71287 0.589613" quat="0.832338 0.105965 0.0126516 -0.543898" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.117984 0.0484446 0.001" pos="-0.180636 -0.649028 0.784673" quat="0.568624 -0.304486 0.445061 -0.621189" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0830435 0.0273041 0.001" pos="-0.034686 -0.240361 0.682251" quat="0.669006 -0.14132 0.0956311 0.723405" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0864007 0.0279645 0.001" pos="-0.202661 -0.694531 0.865238" quat="0.186873 -0.163122 -0.482969 -0.839768" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0662123 0.0222802 0.001" pos="0.134768 -0.380492 0.58638" quat="0.833823 0.45561 0.274505 0.147666" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116484 0.05 0.001" pos="-0.155955 -0.647795 0.81604" quat="0.712524 -0.0868577 0.0266735 -0.69574" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0516969 0.0170579 0.001" pos="-0.213783 -0.558646 0.781962" quat="0.307504 0.210906 0.0697772 -0.925252" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0480624 0.0189463 0.001" pos="0.0462596 -0.5148 0.63498" quat="0.663331 -0.232042 0.148671 -0.695733" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0430949 0.015 0.001" pos="-0.070459 -0.681505 0.784422" quat="0.982614 0.163231 -0.0818829 0.0334674" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0663873 0.0295568 0.001" pos="0.17532 -0.466249 0.618777" quat="0.427714 0.272759 -0.424529 0.749958" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.113481 0.0408114 0.001" pos="0.190483 -0.621918 0.691425" quat="0.914393 -0.185653 -0.201069 -0.298313" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.106509 0.0385068 0.001" pos="0.049373 -0.535326 0.702992" quat="0.766819 0.197921 -0.442131 -0.421114" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0419155 0.015 0.001" pos="0.101173 -0.954791 0.717573" quat="0.90971 0.0820096 -0.395226 -0.097463" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0419405 0.015 0.001" pos="0.258991 -0.43887 0.476879" quat="0.69286 -0.221296 0.39779 0.559229" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.070413 0.0271948 0.001" pos="-0.158846 -0.475519 0.853287" quat="0.374244 0.00498873 -0.509132 0.775049" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.058434 0.0201691 0.001" pos="0.184464 -0.931327 0.725677" quat="0.980011 -0.0358604 -0.179901 -0.0769966" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0709519 0.0277569 0.001" pos="-0.0490103 -0.672193 0.854436" quat="0.93869 0.184602 -0.160686 0.242825" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0901188 0.0322293 0.001" pos="-0.0294808 -0.432046 0.843579" quat="0.768231 -0.436174 -0.196527 0.425383" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0636547 0.0206224 0.001" pos="0.306054 -0.480088 0.547089" quat="0.809976 -0.554425 0.14852 0.120387" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.12372 0.05 0.001" pos="-0.0603531 -0.627538 0.681241" quat="0.123676 -0.0721006 0.236931 -0.960921" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114433 0.0445151 0.001" pos="0.236764 -0.9386 0.740601" quat="0.980032 0.0587297 -0.177285 -0.0682471" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.117439 0.05 0.001" pos="0.372601 -0.486607 0.583062" quat="0.867706 0.434144 -0.234978 0.0582325" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.110276 0.0359558 0.001" pos="0.116482 -0.408853 0.714149" quat="0.885844 -0.326323 -0.329837 -0.00106132" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.110555 0.0335682 0.001" pos="-0.210907 -0.742871 0.897846" quat="0.25683 -0.124981 -0.227476 -0.930953" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.107096 0.0323739 0.001" pos="-0.131419 -0.633386 0.805367" quat="0.678298 -0.323866 0.195175 -0.630024" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0439935 0.0190068 0.001" pos="0.265584 -0.447271 0.470188" quat="0.759831 -0.0809655 0.5452 0.344759" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0804111 0.0338845 0.001" pos="0.206521 -0.92158 0.695531" quat="0.951342 0.254823 -0.143716 -0.0967395" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0760509 0.0309918 0.001" pos="0.209684 -0.984353 0.650053" quat="0.769398 0.102422 0.212409 -0.593649" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0422523 0.0163492 0.001" pos="-0.00766959 -0.853074 0.836782" quat="0.885727 -0.245898 -0.202561 -0.337625" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0591584 0.0203962 0.001" pos="0.115272 -0.95997 0.704251" quat="0.628626 0.172693 -0.724792 -0.222896" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0466609 0.0201264 0.001" pos="0.19662 -0.438746 0.58651" quat="0.47892 0.199597 0.033314 0.854217" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0565203 0.0253363 0.001" pos="0.181771 -0.94678 0.634674" quat="0.681661 0.368781 -0.0144379 -0.631768" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0401956 0.015 0.001" pos="-0.20787 -0.515701 0.773658" quat="0.132185 -0.158621 0.620271 0.756723" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0446253 0.0197588 0.001" pos="0.111704 -0.356446 0.572133" quat="0.838766 -0.107927 -0.51011 -0.15688" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0685088 0.0290557 0.001" pos="-0.0927622 -0.619222 0.892797" quat="0.711309 0.284667 -0.128849 0.629605" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.111292 0.0448249 0.001" pos="0.158024 -1.01617 0.657661" quat="0.521125 0.392539 -0.360644 -0.666541" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0839538 0.0276085 0.001" pos="-0.0239709 -0.709212 0.820765" quat="0.89346 0.444118 -0.0657512 -0.0128325" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0802976 0.0311997 0.001" pos="-0.00232487 -0.316406 0.574165" quat="0.152627 0.140711 -0.519051 0.829151" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.123841 0.0485089 0.001" pos="-0.302084 -0.506262 0.774177" quat="0.0465515 -0.17306 -0.146541 0.972836" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.11395 0.0464856 0.001" pos="0.147978 -0.422541 0.634704" quat="0.427423 0.241706 -0.242229 0.836787" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.054846 0.0240727 0.001" pos="-0.212942 -0.702549 0.709104" quat="-0.00844854 0.353254 -0.605438 -0.713152" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.105965 0.0330881 0.001" pos="-0.290073 -0.517136 0.804312" quat="0.100869 0.0714654 -0.20204 -0.971544" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0765855 0.0268679 0.001" pos="0.0985148 -0.257202 0.513994" quat="0.596893 0.212063 0.355994 0.687034" material="leaf"/>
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
    <body name="avocado" pos="0.0336584 -0.387823 0.579908" quat="0.99265 0.118367 0.0251891 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0185423 0.0185423 0.0193687" pos="0 0 -0.00734946" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.011992 0.011992 0.0170531" pos="0 0 0.00966504" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0247181 0.000750179 -0.000994847 0.0435657" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000750179 -0.000994847 0.0435657 0.00300072 -0.00397939 0.0624133" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00300072 -0.00397939 0.0624133 0.00675161 -0.00895362 0.0812609" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0600377 -0.112654 0.542141" xyaxes="-0.999622 0.0274879 0 0.00222371 0.0808674 0.996722" fovy="69.4"/>
  </worldbody>
</mujoco>
