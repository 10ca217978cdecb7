<mujoco model="hard-v2-181">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.293713" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.293713 0.0669142 -0.607619 0.521271" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0669142 -0.607619 0.521271 0.0592364 -0.574747 0.684647" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0592364 -0.574747 0.684647 0.0971383 -0.568236 0.782286" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0592364 -0.574747 0.684647 0.0921691 -0.587754 0.801559" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0669142 -0.607619 0.521271 0.119373 -0.564788 0.664816" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.119373 -0.564788 0.664816 0.183831 -0.553988 0.743503" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.119373 -0.564788 0.664816 0.176455 -0.498838 0.744176" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.119373 -0.564788 0.664816 0.155404 -0.58173 0.751639" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0669142 -0.607619 0.521271 0.0830164 -0.588167 0.696823" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="0.0830164 -0.588167 0.696823 0.0602864 -0.58504 0.823092" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0830164 -0.588167 0.696823 0.0643184 -0.558697 0.799281" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0830164 -0.588167 0.696823 0.0617918 -0.617275 0.815694" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.293713 0.0316047 -0.484698 0.480935" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.0316047 -0.484698 0.480935 0.0120668 -0.406403 0.568248" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0120668 -0.406403 0.568248 0.021265 -0.329484 0.595762" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0120668 -0.406403 0.568248 0.0346265 -0.326318 0.606804" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0316047 -0.484698 0.480935 0.0457501 -0.380527 0.556072" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.0457501 -0.380527 0.556072 0.0187975 -0.317198 0.599934" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.0457501 -0.380527 0.556072 0.0243439 -0.296806 0.611642" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.0457501 -0.380527 0.556072 0.0767774 -0.299029 0.569211" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0316047 -0.484698 0.480935 0.0876309 -0.508105 0.587348" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0876309 -0.508105 0.587348 0.0785192 -0.502947 0.674715" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0876309 -0.508105 0.587348 0.0952472 -0.471964 0.655832" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.012" fromto="0.01 -0.5 0.293713 -0.0828798 -0.567569 0.511347" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0828798 -0.567569 0.511347 -0.181084 -0.64498 0.591661" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.006" fromto="-0.181084 -0.64498 0.591661 -0.257546 -0.701196 0.62579" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.006" fromto="-0.181084 -0.64498 0.591661 -0.205052 -0.687985 0.67508" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="-0.0828798 -0.567569 0.511347 -0.175214 -0.510094 0.666286" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.175214 -0.510094 0.666286 -0.274407 -0.502472 0.771662" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="-0.175214 -0.510094 0.666286 -0.258623 -0.436745 0.740298" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="-0.175214 -0.510094 0.666286 -0.250711 -0.426164 0.749757" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.003" fromto="0.0952472 -0.471964 0.655832 -0.0416737 -0.328346 0.619194" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.121253 0.0433488 0.001" pos="-0.274065 -0.598992 0.751776" quat="0.473148 0.151252 -0.339502 0.798744" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103361 0.0429926 0.001" pos="0.103316 -0.484822 0.778869" quat="0.519729 0.294569 -0.129422 0.791429" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0866841 0.0301665 0.001" pos="-0.286688 -0.708785 0.722913" quat="-0.0833564 -0.591401 0.173466 -0.783075" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.100219 0.0348416 0.001" pos="0.0199738 -0.452819 0.789349" quat="0.513849 -0.20862 -0.239645 0.796873" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0474122 0.0201669 0.001" pos="-0.249894 -0.368693 0.725434" quat="0.673694 -0.229514 0.0505424 0.700646" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.079982 0.035982 0.001" pos="-0.0645926 -0.299804 0.608604" quat="0.0683425 0.0584387 0.17124 0.981117" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.114199 0.0455039 0.001" pos="0.170883 -0.588386 0.866026" quat="0.885249 -0.358805 -0.205432 -0.213053" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0718475 0.0317796 0.001" pos="-0.212366 -0.397337 0.822153" quat="0.823801 0.205202 -0.429137 0.308358" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.100732 0.0382838 0.001" pos="0.168826 -0.570655 0.84526" quat="0.851169 -0.472685 -0.223202 -0.047542" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0702494 0.027046 0.001" pos="-0.0608238 -0.322915 0.587427" quat="0.0330049 -0.0312792 -0.225433 0.973197" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0944309 0.0301937 0.001" pos="0.232875 -0.506318 0.762577" quat="0.877339 -0.299178 -0.183084 0.327488" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.114764 0.05 0.001" pos="-4.88856e-05 -0.504727 0.820393" quat="0.251202 0.368462 0.218385 0.86801" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0516128 0.0228982 0.001" pos="0.120477 -0.648017 0.803625" quat="0.69859 0.473762 -0.315989 -0.433212" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0991562 0.0387363 0.001" pos="0.184805 -0.567562 0.725066" quat="0.962368 -0.266437 -0.00377675 0.0533428" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.113145 0.0401242 0.001" pos="-0.0477584 -0.645478 0.809261" quat="0.245411 -0.00655508 -0.165593 -0.955149" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.102756 0.0362499 0.001" pos="-0.349788 -0.445672 0.674483" quat="-0.0323751 -0.233176 -0.186658 0.953803" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.066209 0.0242484 0.001" pos="0.144469 -0.502259 0.780926" quat="0.889594 -0.00600561 0.00633545 0.45667" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.103878 0.0418663 0.001" pos="0.284317 -0.608444 0.710806" quat="0.677061 -0.681345 0.270058 -0.0665204" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0971427 0.0295505 0.001" pos="0.055541 -0.662466 0.82606" quat="0.505597 -0.423815 0.109433 -0.74349" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0905039 0.0394359 0.001" pos="0.0208601 -0.415706 0.688695" quat="0.447479 -0.162808 -0.427626 0.76837" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0409597 0.015 0.001" pos="0.130892 -0.501801 0.694395" quat="0.961405 0.208921 -0.172439 0.0481277" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.105162 0.0413042 0.001" pos="0.119112 -0.370505 0.65079" quat="0.945974 -0.125657 -0.298654 -0.0122114" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.119133 0.05 0.001" pos="0.208495 -0.561553 0.858333" quat="0.682637 -0.391717 -0.321118 -0.526734" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0811021 0.0359009 0.001" pos="-0.0356144 -0.587601 0.828758" quat="0.0234059 -0.0223564 -0.374402 -0.926701" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.112925 0.0364833 0.001" pos="-0.255858 -0.310576 0.695189" quat="0.691296 -0.0446371 0.265218 0.670654" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0986247 0.0418307 0.001" pos="0.19164 -0.582098 0.747559" quat="0.907583 -0.419502 0.0158237 0.00776746" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0544484 0.023704 0.001" pos="0.105556 -0.503774 0.809576" quat="0.768505 -0.454193 -0.296855 0.339096" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.112207 0.0470064 0.001" pos="-0.254789 -0.452104 0.874224" quat="0.373017 -0.58722 -0.253365 -0.672188" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0451851 0.0171087 0.001" pos="0.113575 -0.644241 0.809858" quat="0.932395 -0.164573 -0.0965776 -0.306967" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.094964 0.0368676 0.001" pos="0.135354 -0.56821 0.841175" quat="0.234246 -0.474033 -0.26245 -0.807181" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0783352 0.0281408 0.001" pos="-0.0497279 -0.27055 0.569438" quat="0.0518937 -0.28587 -0.616046 0.73217" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.083555 0.0266322 0.001" pos="0.0178598 -0.534982 0.834215" quat="0.485917 0.152212 -0.132558 0.850379" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.103627 0.0367534 0.001" pos="0.244841 -0.501013 0.660057" quat="0.881489 -0.342179 0.0876836 0.313374" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0885218 0.0329509 0.001" pos="-0.133884 -0.653812 0.735501" quat="0.904197 0.0877545 -0.376105 0.182406" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.111047 0.0436255 0.001" pos="-0.258554 -0.601578 0.840143" quat="0.702769 -0.177295 -0.285092 -0.62722" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0735774 0.0275164 0.001" pos="0.1441 -0.636387 0.737036" quat="0.918439 -0.214653 0.0978944 -0.317506" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0675347 0.0259782 0.001" pos="0.15206 -0.62728 0.750966" quat="0.588822 -0.395994 -0.00930218 -0.70455" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0553045 0.0171899 0.001" pos="-0.0222906 -0.297847 0.595633" quat="0.287121 0.227265 0.604963 0.707058" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0680783 0.0213221 0.001" pos="0.10759 -0.579889 0.657964" quat="0.711587 -0.374819 0.0734243 -0.589715" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0656414 0.0206338 0.001" pos="-0.00354491 -0.592154 0.759147" quat="0.118933 -0.0725776 -0.06042 -0.988401" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0403582 0.0172846 0.001" pos="0.0472351 -0.280805 0.575067" quat="0.832464 -0.157997 0.0945893 0.522583" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0978878 0.031011 0.001" pos="0.132949 -0.349948 0.617399" quat="0.968026 -0.209384 -0.13501 0.029267" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.100492 0.0424437 0.001" pos="-0.0823487 -0.294397 0.655794" quat="0.00821828 0.19501 0.0121416 0.980692" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108787 0.0485312 0.001" pos="-0.337161 -0.496702 0.781239" quat="0.236058 -0.195999 -0.0139612 -0.951665" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.107614 0.0448491 0.001" pos="-0.201323 -0.368838 0.818215" quat="0.81303 -0.213176 -0.484215 0.243051" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.115211 0.0497329 0.001" pos="-0.367942 -0.638492 0.645567" quat="0.21583 0.135 0.214614 0.942939" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0656157 0.02079 0.001" pos="-0.267513 -0.399359 0.67717" quat="0.500568 -0.0786047 0.479807 0.716267" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.118188 0.0476681 0.001" pos="-0.0329287 -0.620413 0.811262" quat="0.21793 -0.203786 -0.265203 -0.916867" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.100971 0.0316262 0.001" pos="0.154805 -0.514571 0.783477" quat="0.778962 0.486447 0.00921008 0.395604" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0816594 0.0307391 0.001" pos="0.246209 -0.467996 0.689546" quat="0.945117 0.0153922 0.254289 0.204585" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0974423 0.035911 0.001" pos="0.141393 -0.690037 0.750367" quat="0.680808 0.0498514 -0.144263 -0.716382" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0666445 0.021532 0.001" pos="0.00413803 -0.472621 0.678268" quat="0.193851 0.0543246 -0.0333823 0.978957" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.100402 0.0353272 0.001" pos="0.0403733 -0.607971 0.680803" quat="0.553614 0.131108 -0.408083 -0.713996" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.116335 0.0438379 0.001" pos="-0.267106 -0.341064 0.658959" quat="0.476228 -0.377481 -0.0603837 0.791877" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0931183 0.0376725 0.001" pos="0.20642 -0.550907 0.834067" quat="0.507911 -0.61693 -0.0980131 -0.593142" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0458775 0.015 0.001" pos="-0.258964 -0.383473 0.713818" quat="0.686998 0.0191209 0.30283 0.660275" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.117184 0.0357136 0.001" pos="0.0797312 -0.35011 0.614693" quat="0.63894 -0.195086 -0.053339 0.742194" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0540986 0.0228646 0.001" pos="-0.324471 -0.481332 0.732656" quat="0.200842 -0.199016 0.16299 0.945246" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0646196 0.0267066 0.001" pos="0.170785 -0.575194 0.800551" quat="0.97283 -0.217487 -0.01107 0.0786014" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.058303 0.0180974 0.001" pos="-0.299622 -0.666818 0.585184" quat="0.136874 -0.212781 0.0346819 0.966844" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.102262 0.0342607 0.001" pos="0.152693 -0.486759 0.826942" quat="0.898778 0.262725 -0.0289878 0.349763" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0508769 0.0209519 0.001" pos="0.0240987 -0.301993 0.676119" quat="0.55048 -0.43733 -0.534648 -0.468898" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.116584 0.0366737 0.001" pos="-0.310941 -0.767055 0.525882" quat="0.398607 0.365396 0.197617 -0.817646" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.062532 0.0206452 0.001" pos="0.0449518 -0.686291 0.789957" quat="0.571218 -0.19709 0.28922 -0.74244" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.12292 0.0374131 0.001" pos="0.0882059 -0.30176 0.722025" quat="0.840973 -0.0737911 -0.535676 0.0192425" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.124082 0.0422676 0.001" pos="0.00828538 -0.681545 0.803741" quat="0.43469 -0.271328 0.044756 -0.857568" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.118314 0.0385101 0.001" pos="-0.26067 -0.591559 0.7404" quat="0.364238 0.379492 0.0698419 0.847608" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.121524 0.05 0.001" pos="0.0378935 -0.327218 0.732142" quat="0.540346 0.490407 -0.437371 0.525579" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0937796 0.0285272 0.001" pos="-0.27038 -0.459334 0.851472" quat="0.200653 -0.607725 -0.00282384 -0.768376" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.104483 0.0462711 0.001" pos="0.00631245 -0.653653 0.851828" quat="0.288699 -0.240797 0.0360902 -0.925941" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0406007 0.0176654 0.001" pos="-0.1632 -0.676367 0.706777" quat="0.92756 0.035234 -0.35894 0.0977361" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0713111 0.0247181 0.001" pos="0.11801 -0.30841 0.59832" quat="0.975309 -0.184486 0.0239871 0.119004" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.047478 0.0174861 0.001" pos="0.163113 -0.497561 0.733472" quat="0.651681 0.293639 0.103788 0.691604" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0574499 0.0258406 0.001" pos="-0.331746 -0.531424 0.74074" quat="0.261207 0.116964 0.321868 -0.902492" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.041759 0.0184818 0.001" pos="0.0641529 -0.557147 0.799103" quat="0.671733 0.0124152 -0.349136 0.653242" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.117253 0.05 0.001" pos="0.165441 -0.523679 0.873427" quat="0.946164 0.0312134 -0.200732 0.252003" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0435008 0.015 0.001" pos="0.0914919 -0.564005 0.807719" quat="0.638956 0.533511 0.034307 0.553105" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.121713 0.0416841 0.001" pos="0.0183996 -0.364168 0.633852" quat="0.472348 -0.00563833 0.07978 0.877776" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.057261 0.0228341 0.001" pos="-0.281114 -0.398888 0.687039" quat="0.379041 -0.35992 -0.00385568 0.852509" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0781467 0.0296645 0.001" pos="-0.126271 -0.708578 0.719557" quat="0.958584 0.0493104 -0.260166 -0.104876" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0872021 0.0358799 0.001" pos="0.247085 -0.552633 0.69655" quat="0.994583 0.0140486 0.031802 -0.0979601" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0930991 0.0378882 0.001" pos="0.17646 -0.639818 0.77929" quat="0.92878 -0.115233 0.0334184 -0.350673" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.107409 0.0329071 0.001" pos="0.130692 -0.451201 0.794978" quat="0.70118 0.381316 0.229081 0.557195" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108318 0.0473855 0.001" pos="-0.0528177 -0.536527 0.830914" quat="0.198685 -0.0440122 -0.361206 0.91001" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.122568 0.05 0.001" pos="0.147333 -0.634759 0.878326" quat="0.866654 -0.225022 -0.232967 -0.379477" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.108276 0.0482936 0.001" pos="-0.257155 -0.405345 0.615258" quat="0.277639 -0.447535 -0.2252 0.819704" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0801226 0.0346586 0.001" pos="-0.264689 -0.75748 0.649348" quat="0.410636 0.133797 0.0357324 -0.901221" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0838591 0.0278314 0.001" pos="0.0242646 -0.235777 0.539122" quat="0.685211 -0.0977671 0.369024 0.620281" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.116682 0.0464435 0.001" pos="0.272268 -0.547426 0.674008" quat="0.992176 0.0760437 0.0879378 -0.0455062" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0653543 0.0197632 0.001" pos="0.122187 -0.398789 0.636429" quat="0.792415 0.199272 0.279208 0.504392" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0590925 0.0180057 0.001" pos="-0.137034 -0.700002 0.68905" quat="0.959115 -0.0422205 -0.226505 -0.164349" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0759879 0.0298932 0.001" pos="0.0223955 -0.420058 0.656923" quat="0.320691 -0.017944 -0.169017 0.931809" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0545445 0.0189021 0.001" pos="0.215811 -0.476916 0.694864" quat="0.917201 0.126341 0.304739 0.223414" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.122368 0.0402 0.001" pos="0.0726385 -0.438649 0.740906" quat="0.672341 -0.240911 -0.369329 0.594572" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.102227 0.037187 0.001" pos="0.126297 -0.468907 0.750095" quat="0.674514 0.170401 -0.202506 0.689192" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0575775 0.0219581 0.001" pos="0.0560817 -0.514748 0.823572" quat="0.638326 0.213118 0.082259 0.735088" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0754356 0.0230937 0.001" pos="0.256638 -0.576839 0.700128" quat="0.919257 0.325492 0.134179 -0.176117" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0459403 0.0181997 0.001" pos="0.107169 -0.620858 0.733162" quat="0.449739 -0.20625 -0.0175751 -0.868842" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0714284 0.027479 0.001" pos="-0.285573 -0.519001 0.717474" quat="0.257661 -0.0860261 -0.0987843 -0.957315" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0586335 0.0221864 0.001" pos="-0.275448 -0.693135 0.558059" quat="0.229681 0.352338 0.294257 -0.858206" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0712997 0.0262595 0.001" pos="0.0977277 -0.650043 0.801169" quat="0.722642 0.0642065 -0.28861 -0.624796" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0976665 0.0306027 0.001" pos="0.0556171 -0.262218 0.512163" quat="0.784428 -0.192672 0.357899 0.468463" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0927459 0.0295073 0.001" pos="-0.298138 -0.480027 0.830711" quat="0.349895 -0.440686 -0.184095 -0.805903" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0742923 0.0235091 0.001" pos="0.138005 -0.510443 0.802518" quat="0.519528 0.364231 -0.00651158 0.772906" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0589111 0.0256184 0.001" pos="0.110009 -0.637708 0.742128" quat="0.508241 -0.166961 -0.038387 -0.844004" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0443378 0.0170806 0.001" pos="0.0386024 -0.570163 0.811738" quat="0.21072 0.239339 -0.268508 0.908965" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0682645 0.0214452 0.001" pos="-0.18426 -0.767952 0.66479" quat="0.790228 -0.0198718 0.0934177 -0.605325" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.103745 0.0452086 0.001" pos="0.181356 -0.275316 0.518207" quat="0.910552 -0.333534 0.172541 0.172858" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0909128 0.0399963 0.001" pos="0.156204 -0.507125 0.802395" quat="0.805933 0.417738 0.109301 0.404995" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0454273 0.015 0.001" pos="0.129015 -0.632672 0.768164" quat="0.449513 -0.297215 0.191318 -0.820365" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.078697 0.0240682 0.001" pos="-0.0150099 -0.509113 0.794033" quat="0.264348 0.0824397 0.381037 0.88212" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0635813 0.0211363 0.001" pos="-0.275607 -0.653123 0.667475" quat="0.193151 0.384556 -0.039687 0.901795" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0627477 0.026363 0.001" pos="-0.244907 -0.509976 0.842723" quat="0.71156 -0.422646 -0.450459 -0.334872" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.066936 0.022684 0.001" pos="0.090717 -0.260097 0.59965" quat="0.783901 -0.5142 -0.186066 0.29407" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0924481 0.0410596 0.001" pos="0.180876 -0.496443 0.69369" quat="0.972939 -0.144025 -0.180429 0.00961134" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0779072 0.0244748 0.001" pos="0.0997499 -0.58799 0.705517" quat="0.783218 0.0287644 -0.232801 -0.5758" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.103265 0.0329462 0.001" pos="-0.0146786 -0.636261 0.840874" quat="0.400708 0.0738271 -0.57026 -0.713293" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0979741 0.0376882 0.001" pos="0.204626 -0.414034 0.680214" quat="0.8076 -0.0446281 0.270848 0.52195" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0912337 0.0386413 0.001" pos="0.238835 -0.475105 0.706264" quat="0.833263 0.329881 0.281316 0.343093" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0449554 0.0178296 0.001" pos="0.120571 -0.530546 0.742283" quat="0.45225 0.296821 -0.335639 0.771177" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.111153 0.0464875 0.001" pos="-0.0142081 -0.347001 0.710639" quat="0.0936928 -0.583414 -0.00777111 -0.806715" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.082844 0.0353176 0.001" pos="0.184563 -0.634474 0.799135" quat="0.649955 0.285131 -0.59961 -0.369767" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0880726 0.0281561 0.001" pos="0.254907 -0.556151 0.743351" quat="0.96218 -0.238532 0.00924878 0.131252" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0463301 0.0196252 0.001" pos="-0.198525 -0.414368 0.719063" quat="0.822058 -0.0625849 -0.165505 0.541213" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0859676 0.0285526 0.001" pos="0.15814 -0.542687 0.820242" quat="0.932954 -0.278312 -0.223537 0.046594" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0739871 0.0289702 0.001" pos="-0.303311 -0.460367 0.685766" quat="0.0229058 -0.164977 0.110186 0.979856" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0758983 0.028699 0.001" pos="0.118803 -0.528354 0.767594" quat="0.84698 0.00686824 -0.320157 0.424356" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.091028 0.036278 0.001" pos="0.0780533 -0.483898 0.824316" quat="0.745351 -0.0815322 -0.23625 0.618054" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0898139 0.0327626 0.001" pos="-0.328276 -0.667898 0.565936" quat="0.0860932 -0.261046 -0.0466492 0.960347" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0705571 0.0244587 0.001" pos="0.121776 -0.583026 0.783945" quat="0.303088 -0.457236 -0.222958 -0.80583" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0516848 0.0155922 0.001" pos="0.101703 -0.638134 0.726075" quat="0.819478 -0.249515 0.138792 -0.496926" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0966569 0.0390162 0.001" pos="-0.239838 -0.542978 0.869803" quat="0.773557 -0.237503 -0.453388 -0.373685" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.108723 0.0414561 0.001" pos="0.10774 -0.314664 0.670867" quat="0.923791 -0.0620744 -0.361182 0.110925" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0899148 0.0404139 0.001" pos="-0.307684 -0.413495 0.667643" quat="0.270853 -0.219296 0.284972 0.892939" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0459667 0.0176979 0.001" pos="0.0255019 -0.525913 0.653214" quat="0.154016 -0.120359 0.212897 -0.957323" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.122187 0.0399183 0.001" pos="0.157484 -0.576076 0.839204" quat="0.518087 -0.49785 -0.290425 -0.631969" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.100556 0.0333353 0.001" pos="0.137611 -0.461696 0.783058" quat="0.828247 0.0166196 -0.0274738 0.559443" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.0777067 0.028499 0.001" pos="-0.246192 -0.339939 0.716057" quat="0.717047 -0.100171 0.159444 0.671108" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0608774 0.0193953 0.001" pos="0.00593082 -0.533119 0.827638" quat="0.367267 0.0625154 0.0305421 0.92751" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.0959273 0.0379436 0.001" pos="-0.322406 -0.433015 0.70585" quat="0.390238 0.00713122 0.417696 0.820484" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.0929193 0.0417758 0.001" pos="-0.0290735 -0.542988 0.778654" quat="0.187762 0.0889899 0.274778 0.938788" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0819673 0.0268434 0.001" pos="0.260634 -0.500026 0.703603" quat="0.976869 0.141063 0.15969 0.0181088" material="leaf"/>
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
    <body name="avocado" pos="0.00856377 -0.335438 0.516419" quat="0.98757 -0.0554725 -0.147069 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0193076 0.0193076 0.0300401" pos="0 0 -0.00129615" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.018282 0.018282 0.0296317" pos="0 0 0.00170452" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0293362 -0.00201049 -0.00055911 0.0572464" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00201049 -0.00055911 0.0572464 -0.00804195 -0.00223644 0.0851565" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00804195 -0.00223644 0.0851565 -0.0180944 -0.00503199 0.113067" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0448704 0.0426147 0.55903" xyaxes="-0.993434 0.114404 0 -0.00784013 -0.0680799 0.997649" fovy="69.4"/>
  </worldbody>
</mujoco>
