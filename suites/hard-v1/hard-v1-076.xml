<mujoco model="hard-v1-076">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.300679" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.300679 0.0421174 -0.480249 0.47757" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0421174 -0.480249 0.47757 0.0490203 -0.496317 0.609239" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0490203 -0.496317 0.609239 0.0482476 -0.536635 0.688997" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0490203 -0.496317 0.609239 0.0852813 -0.482606 0.67942" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.0069282" fromto="0.0421174 -0.480249 0.47757 0.109044 -0.38425 0.556267" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.004" fromto="0.109044 -0.38425 0.556267 0.126191 -0.293307 0.590954" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.109044 -0.38425 0.556267 0.163363 -0.353627 0.636998" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.109044 -0.38425 0.556267 0.123098 -0.300302 0.614588" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="0.0421174 -0.480249 0.47757 -0.00443234 -0.424215 0.59194" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.004" fromto="-0.00443234 -0.424215 0.59194 -0.0583915 -0.368362 0.654023" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.00443234 -0.424215 0.59194 -0.0258859 -0.420548 0.692248" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00443234 -0.424215 0.59194 -0.0310142 -0.354145 0.643774" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.300679 -0.0564458 -0.516633 0.534348" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="-0.0564458 -0.516633 0.534348 -0.120721 -0.431156 0.682966" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.120721 -0.431156 0.682966 -0.175052 -0.350236 0.753495" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.120721 -0.431156 0.682966 -0.150608 -0.339121 0.737479" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="-0.0564458 -0.516633 0.534348 -0.0572942 -0.473887 0.715296" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.006" fromto="-0.0572942 -0.473887 0.715296 -0.0576355 -0.48328 0.846941" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="-0.0572942 -0.473887 0.715296 -0.0888163 -0.485136 0.852249" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.012" fromto="0.01 -0.5 0.300679 0.0746057 -0.598523 0.442839" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.0069282" fromto="0.0746057 -0.598523 0.442839 0.159847 -0.671372 0.445647" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.159847 -0.671372 0.445647 0.184954 -0.746423 0.444659" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="0.159847 -0.671372 0.445647 0.213122 -0.730913 0.425674" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.159847 -0.671372 0.445647 0.218587 -0.707163 0.422316" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.0069282" fromto="0.0746057 -0.598523 0.442839 0.158712 -0.615308 0.517335" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.158712 -0.615308 0.517335 0.233886 -0.594341 0.548295" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.158712 -0.615308 0.517335 0.225727 -0.58827 0.544871" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0746057 -0.598523 0.442839 0.0954236 -0.642705 0.551369" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0954236 -0.642705 0.551369 0.132004 -0.643667 0.616162" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0954236 -0.642705 0.551369 0.0863504 -0.682117 0.630365" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.003" fromto="-0.0572942 -0.473887 0.715296 0.050592 -0.389079 0.698711" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0633231 0.0248568 0.001" pos="0.129727 -0.308049 0.692245" quat="0.736065 -0.0228693 -0.670773 -0.0880325" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0710863 0.0299985 0.001" pos="-0.000799304 -0.319983 0.610458" quat="0.800386 -0.0652213 -0.00501656 0.595905" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.115012 0.0412308 0.001" pos="0.0424126 -0.209789 0.57154" quat="0.415274 -0.139612 0.0750641 0.89578" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0793858 0.0294132 0.001" pos="-0.122419 -0.323275 0.601333" quat="0.196246 -0.349723 -0.178794 0.898451" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0753344 0.0329308 0.001" pos="0.199135 -0.668157 0.564153" quat="0.975403 -0.114431 0.141017 -0.124933" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0479513 0.0199319 0.001" pos="0.0913997 -0.296106 0.668814" quat="-0.0609759 0.49448 0.172189 0.849778" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0909213 0.0344241 0.001" pos="0.0415253 -0.295423 0.668504" quat="0.186054 0.308757 -0.185818 0.914071" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.105109 0.035862 0.001" pos="-0.0187025 -0.374543 0.863118" quat="0.653657 0.484328 0.171473 0.555659" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.122417 0.0485246 0.001" pos="-0.0142683 -0.611489 0.870713" quat="0.763712 0.273018 -0.294044 -0.505711" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0657317 0.0277976 0.001" pos="0.110441 -0.579233 0.668813" quat="0.922497 -0.181977 0.0807862 -0.330693" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0870371 0.0343231 0.001" pos="0.18495 -0.686636 0.621239" quat="0.979837 0.0191428 -0.158471 -0.120167" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0494237 0.0165691 0.001" pos="-0.00180187 -0.45465 0.839187" quat="0.940126 0.221306 -0.0911154 0.24266" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.045303 0.0171309 0.001" pos="-0.116066 -0.53432 0.834187" quat="0.479991 -0.0561238 0.0474317 -0.874191" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0483419 0.0193389 0.001" pos="-0.147484 -0.312075 0.71513" quat="0.766532 -0.157443 0.090302 0.616025" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0690441 0.0230366 0.001" pos="-0.135938 -0.504933 0.831764" quat="0.151206 -0.103824 -0.0514916 -0.981685" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0479029 0.0168545 0.001" pos="0.0914859 -0.736464 0.603092" quat="0.707252 0.166302 -0.0145317 -0.686969" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.04281 0.0186944 0.001" pos="0.109365 -0.254245 0.552168" quat="0.457418 -0.38253 0.0590629 0.800595" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0774003 0.0307644 0.001" pos="0.167546 -0.791119 0.366015" quat="0.508387 0.385375 0.299334 -0.709527" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0915055 0.0304675 0.001" pos="-0.118952 -0.402008 0.874488" quat="0.439264 0.138338 -0.0641359 0.885323" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107651 0.0332308 0.001" pos="-0.02095 -0.537787 0.720469" quat="0.67186 -0.247264 0.0326414 -0.697423" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0520805 0.017099 0.001" pos="-0.062232 -0.54406 0.862473" quat="0.718139 -0.410403 0.122631 -0.548459" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.108286 0.0444774 0.001" pos="0.137346 -0.233118 0.518983" quat="0.698179 -0.298668 0.175102 0.626644" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0676545 0.026145 0.001" pos="-0.153428 -0.466808 0.780198" quat="0.0722698 0.0215396 0.106761 0.991421" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0881313 0.0311924 0.001" pos="0.215579 -0.831202 0.449592" quat="0.715476 -0.00147089 -0.160675 -0.679908" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.107328 0.0367854 0.001" pos="-0.0604136 -0.376104 0.897737" quat="0.780733 -0.0597935 -0.296567 0.546744" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.100052 0.0381015 0.001" pos="0.117465 -0.751069 0.639312" quat="0.59902 -0.346483 0.119484 -0.711933" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.062575 0.0214727 0.001" pos="-0.0262358 -0.538423 0.687291" quat="0.0860784 -0.106361 -0.098519 -0.985683" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0925324 0.0290309 0.001" pos="-0.162303 -0.259873 0.665742" quat="0.557935 -0.366513 0.11456 0.735699" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0942336 0.0414046 0.001" pos="0.00924458 -0.26201 0.601085" quat="0.825805 -0.0482162 0.206096 0.522729" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0730822 0.0326166 0.001" pos="-0.00556018 -0.601091 0.669574" quat="0.347229 0.271136 -0.436615 -0.7844" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.106331 0.0330159 0.001" pos="0.22557 -0.554312 0.65081" quat="0.472506 0.58877 -0.212012 0.620595" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0711398 0.0248374 0.001" pos="-0.0137412 -0.281398 0.601" quat="0.770939 -0.0769004 0.26478 0.574134" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0988938 0.0305898 0.001" pos="-0.11805 -0.485835 0.699473" quat="0.303642 0.0165316 -0.200152 -0.931379" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0562142 0.0177216 0.001" pos="0.0213648 -0.321569 0.679365" quat="0.892056 0.268315 -0.186164 0.312388" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0640985 0.0241973 0.001" pos="-0.125106 -0.444905 0.81863" quat="0.218831 0.157455 0.0614257 0.961014" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.116067 0.0358788 0.001" pos="-0.0977317 -0.276386 0.564428" quat="0.385705 -0.301466 0.0763685 0.86863" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0886049 0.0336259 0.001" pos="-0.127741 -0.296403 0.680753" quat="0.761839 0.125443 0.325435 0.545854" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.120824 0.0375367 0.001" pos="0.307788 -0.555581 0.441695" quat="0.873768 0.196512 0.443244 0.0380354" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0909748 0.035777 0.001" pos="0.0870642 -0.322077 0.701212" quat="-0.278519 -0.518227 0.392215 -0.707132" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0549344 0.0237123 0.001" pos="-0.0681252 -0.549555 0.869939" quat="0.773017 -0.224447 0.00864799 -0.59329" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108433 0.0405205 0.001" pos="-0.0161427 -0.64023 0.670088" quat="0.487325 0.0410166 0.0841041 -0.868192" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.063898 0.0251972 0.001" pos="-0.0898335 -0.29379 0.753737" quat="0.882177 0.317898 -0.00370562 0.347407" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0574621 0.0220451 0.001" pos="0.199849 -0.540937 0.499304" quat="0.777203 -0.116673 0.158212 0.597756" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0401354 0.015 0.001" pos="0.252191 -0.709391 0.406443" quat="0.967773 0.0900658 0.222347 0.0765886" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0942503 0.0333367 0.001" pos="-0.056704 -0.545049 0.718152" quat="0.0265207 -0.137732 0.0897404 -0.986039" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0874515 0.0335998 0.001" pos="0.250838 -0.565188 0.645037" quat="0.559535 0.519282 -0.326555 0.557341" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.116609 0.0421649 0.001" pos="0.162751 -0.509252 0.74782" quat="0.952263 -0.167956 -0.246285 0.0658055" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.119259 0.0428502 0.001" pos="0.246097 -0.270112 0.557948" quat="0.97018 0.143775 0.117705 0.155644" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0749484 0.0323467 0.001" pos="0.207223 -0.2946 0.638785" quat="0.981007 -0.0990966 -0.16087 0.0438835" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.101745 0.0394487 0.001" pos="0.000334324 -0.404705 0.672889" quat="0.509594 0.0686611 -0.32514 0.793652" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.11662 0.0403875 0.001" pos="0.314231 -0.692246 0.584112" quat="0.715071 -0.542116 0.129571 -0.421894" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.12387 0.0379083 0.001" pos="-0.0462728 -0.719929 0.633084" quat="0.138424 0.0442054 -0.440152 -0.886087" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.111501 0.0408029 0.001" pos="0.184246 -0.260151 0.492801" quat="0.862505 -0.107334 0.344766 0.354543" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.122311 0.0478672 0.001" pos="0.29807 -0.793267 0.499832" quat="0.855123 -0.43178 -0.098624 -0.26945" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0693474 0.0275882 0.001" pos="-0.0751147 -0.405676 0.863401" quat="0.677419 0.308002 0.029718 0.66735" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.065966 0.0294609 0.001" pos="0.0923688 -0.581311 0.633222" quat="0.819445 0.313537 -0.0961607 -0.470061" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.106534 0.0463228 0.001" pos="0.133235 -0.371462 0.668563" quat="0.823441 0.138668 0.143681 0.531104" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.101817 0.0367386 0.001" pos="0.287931 -0.519222 0.477004" quat="0.682195 -0.515689 0.0579186 0.515093" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0464812 0.0205458 0.001" pos="-0.104394 -0.447473 0.864588" quat="0.311654 0.150348 -0.00789558 0.938193" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0955279 0.0332833 0.001" pos="-0.0576322 -0.587541 0.879432" quat="0.795328 0.0904823 -0.219878 -0.557601" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0655029 0.0246354 0.001" pos="-0.10074 -0.419415 0.865363" quat="0.443926 0.187386 0.0277762 0.875811" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0429363 0.0161581 0.001" pos="0.23476 -0.540839 0.559485" quat="0.754402 0.0444339 -0.124837 0.642899" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0706831 0.0212964 0.001" pos="0.151323 -0.237787 0.563238" quat="0.815075 -0.0189627 0.357033 0.455873" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0447671 0.0184917 0.001" pos="0.121135 -0.444475 0.654599" quat="0.905523 -0.17877 0.0427027 0.382421" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0635675 0.0228084 0.001" pos="0.067593 -0.611064 0.672906" quat="0.785839 0.074639 0.0724102 -0.609626" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0970869 0.0326713 0.001" pos="-0.0624462 -0.279157 0.747682" quat="0.908452 0.225418 0.00275188 0.351986" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.10631 0.0361775 0.001" pos="0.198738 -0.67202 0.657986" quat="0.957805 -0.1852 -0.213982 -0.050231" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0661676 0.0275311 0.001" pos="0.249655 -0.651501 0.40022" quat="0.929442 -0.172381 0.182728 0.270245" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0876593 0.0357639 0.001" pos="-0.159378 -0.368 0.822042" quat="-0.412137 -0.493243 0.496813 -0.583121" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0885287 0.0336616 0.001" pos="0.141614 -0.521855 0.730752" quat="0.964853 -0.141259 -0.217841 0.0406245" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.109035 0.0422051 0.001" pos="-0.077243 -0.466193 0.706133" quat="0.308295 -0.429719 -0.0381291 -0.847846" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0744528 0.0298267 0.001" pos="-0.0373081 -0.523833 0.673914" quat="-0.0506587 -0.130794 0.599615 -0.787901" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0569829 0.0223438 0.001" pos="0.107144 -0.503139 0.70093" quat="0.950905 -0.0572204 -0.269808 0.140389" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0736907 0.024526 0.001" pos="-0.00776798 -0.553202 0.840279" quat="0.879599 0.084277 -0.146856 -0.444564" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.048187 0.0153376 0.001" pos="-0.11367 -0.317791 0.784097" quat="0.885502 0.0904478 -0.393016 0.230745" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0401623 0.015 0.001" pos="0.1574 -0.329177 0.568294" quat="0.848315 -0.196528 0.0743267 0.486018" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0605809 0.0226812 0.001" pos="-0.216259 -0.350832 0.761156" quat="0.105563 -0.17517 -0.488442 -0.84829" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0807978 0.0301072 0.001" pos="0.218142 -0.647948 0.579969" quat="0.986881 -0.0881001 0.134805 -0.0114635" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0969327 0.0360106 0.001" pos="0.119129 -0.213997 0.544871" quat="0.661476 -0.216026 0.237199 0.677878" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0680025 0.0231222 0.001" pos="0.173592 -0.335947 0.655099" quat="0.910253 -0.0773874 -0.400583 -0.0706042" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124599 0.05 0.001" pos="0.188485 -0.289654 0.472811" quat="0.875868 -0.0570716 0.352783 0.324256" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0409584 0.015 0.001" pos="0.0730804 -0.305528 0.575191" quat="0.294339 0.129249 0.332487 0.886629" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0573127 0.0216223 0.001" pos="0.138428 -0.655128 0.67056" quat="0.925797 0.00358322 -0.327429 0.188884" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.107944 0.0457477 0.001" pos="0.169829 -0.784394 0.336879" quat="0.55865 0.288977 0.330513 -0.703678" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0583989 0.0223183 0.001" pos="0.272347 -0.673394 0.421685" quat="0.973413 0.146421 0.0706134 0.161376" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.123651 0.042791 0.001" pos="0.176982 -0.85389 0.424885" quat="0.642694 -0.00695043 0.0380357 -0.765146" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0478582 0.0192854 0.001" pos="-0.150295 -0.472228 0.85445" quat="0.0965008 0.0407025 0.226944 0.96826" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0622492 0.0227218 0.001" pos="-0.0495867 -0.548729 0.852997" quat="0.848229 -0.038015 -0.151941 -0.50594" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.101718 0.0306352 0.001" pos="0.0569714 -0.572637 0.655222" quat="0.39977 0.326441 -0.114463 0.848833" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0540833 0.016919 0.001" pos="-0.037968 -0.548429 0.858832" quat="0.797405 0.0805681 -0.165984 -0.574546" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.118176 0.0442742 0.001" pos="0.109307 -0.604505 0.712274" quat="0.697423 0.373164 -0.478948 -0.380736" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.076852 0.0256148 0.001" pos="0.297854 -0.714734 0.39412" quat="0.819207 -0.538645 0.0970307 0.171311" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0528762 0.0190798 0.001" pos="-0.0115872 -0.558501 0.673402" quat="0.235132 -0.0508704 0.0999118 -0.965475" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0557447 0.0186317 0.001" pos="-0.00994756 -0.563298 0.662659" quat="0.294208 -0.0187234 0.0663663 -0.953251" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0558726 0.0247147 0.001" pos="0.276242 -0.573104 0.49559" quat="0.873105 0.191081 0.442242 0.0748161" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0735338 0.0297376 0.001" pos="-0.0153559 -0.3355 0.724068" quat="0.834119 0.217467 -0.389751 0.324111" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0825205 0.0263291 0.001" pos="-0.0105103 -0.370588 0.730245" quat="0.758169 0.0682512 -0.647462 0.0362625" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.049042 0.0153425 0.001" pos="-0.071268 -0.313426 0.623731" quat="0.617851 -0.13315 0.222833 0.742211" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0768283 0.0264282 0.001" pos="0.1735 -0.695988 0.606516" quat="0.970992 -0.0644051 -0.099548 -0.207644" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0461283 0.015 0.001" pos="-0.00519188 -0.473418 0.714901" quat="0.807105 -0.133599 -0.137128 -0.558506" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0863213 0.0280142 0.001" pos="0.179317 -0.291265 0.666649" quat="0.856244 -0.211311 -0.471313 -0.00766326" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0549408 0.0181138 0.001" pos="-0.135082 -0.332602 0.804085" quat="0.776517 -0.0575664 -0.626634 0.0322011" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0408735 0.018338 0.001" pos="-0.0381258 -0.470126 0.622251" quat="0.484461 -0.0611198 -0.0645048 -0.870288" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0623629 0.0271828 0.001" pos="0.276885 -0.670109 0.398534" quat="0.958412 -0.00209039 0.177199 0.223701" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0444943 0.0164306 0.001" pos="0.191028 -0.752761 0.382023" quat="0.358453 0.524678 -0.0130699 -0.772045" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.061613 0.0253106 0.001" pos="0.186313 -0.263789 0.591345" quat="0.919293 0.259724 0.220638 0.196881" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.110819 0.0483606 0.001" pos="0.100546 -0.459451 0.773484" quat="0.773289 0.331447 -0.223168 0.492303" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0800645 0.0314343 0.001" pos="-0.175542 -0.514905 0.838069" quat="0.160957 -0.0353781 0.223775 -0.960607" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0729717 0.0305479 0.001" pos="-0.0981168 -0.271723 0.716474" quat="0.879902 0.155293 0.206096 0.398976" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0414744 0.0170425 0.001" pos="0.206863 -0.754674 0.375328" quat="0.460565 0.487963 0.223303 -0.707041" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.105785 0.0368528 0.001" pos="0.091235 -0.386334 0.717279" quat="0.177184 -0.487277 -0.108543 -0.848166" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.043508 0.0154225 0.001" pos="-0.162071 -0.351922 0.809399" quat="0.762692 -0.142028 -0.620094 -0.11667" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.089881 0.0276149 0.001" pos="-0.157133 -0.506671 0.87046" quat="0.115339 -0.111183 -0.020826 -0.986864" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0531987 0.0196716 0.001" pos="0.275997 -0.613543 0.50823" quat="0.915505 0.223456 0.224019 -0.248464" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.123157 0.0401885 0.001" pos="0.273115 -0.649156 0.661008" quat="0.739875 -0.37064 -0.358875 -0.431763" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0404226 0.0154927 0.001" pos="0.0779673 -0.292295 0.599043" quat="0.336598 -0.0167169 -0.547111 0.766219" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.1047 0.0397771 0.001" pos="0.057238 -0.469335 0.877564" quat="0.98874 -0.0472241 -0.131889 0.0526137" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0493573 0.0160582 0.001" pos="-0.0530646 -0.535358 0.861989" quat="0.803932 0.334773 -0.344758 -0.350374" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.0753773 0.0309584 0.001" pos="-0.0846338 -0.398388 0.86074" quat="0.70281 -0.0241875 -0.266404 0.659168" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0973224 0.0360642 0.001" pos="0.193734 -0.23641 0.521551" quat="0.894784 0.0055 0.347005 0.280926" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.112037 0.0473401 0.001" pos="0.253423 -0.440592 0.658553" quat="0.923451 -0.0412506 -0.0751642 -0.374014" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0717673 0.0229859 0.001" pos="-0.0984613 -0.353639 0.779143" quat="0.88357 0.0635992 -0.378011 0.269012" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0824717 0.0275934 0.001" pos="0.126401 -0.278924 0.681116" quat="0.561738 0.442445 -0.420057 0.55879" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0596111 0.0231826 0.001" pos="0.016925 -0.365722 0.719233" quat="0.886965 -0.0136999 -0.210229 0.410986" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0665715 0.0246128 0.001" pos="0.217704 -0.806451 0.449814" quat="0.576762 -0.456315 0.250017 -0.629773" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0678049 0.0290235 0.001" pos="0.144554 -0.253494 0.554257" quat="0.802503 0.0152209 0.386614 0.454188" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0761358 0.0310479 0.001" pos="0.157659 -0.295536 0.665153" quat="0.802964 0.221505 -0.488744 0.25945" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0427856 0.0180011 0.001" pos="0.234084 -0.63191 0.567121" quat="0.816669 -0.356653 -0.162332 -0.423674" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0632675 0.0264871 0.001" pos="0.251038 -0.518158 0.543024" quat="0.708285 0.328498 0.301391 0.547344" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.118471 0.0402986 0.001" pos="-0.156928 -0.36842 0.671502" quat="0.046151 -0.12104 -0.181004 -0.974914" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0680798 0.0251758 0.001" pos="-0.0729954 -0.301593 0.595008" quat="0.359399 -0.343768 -0.0131213 0.867458" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0874775 0.0341331 0.001" pos="0.298912 -0.74179 0.466054" quat="0.906632 -0.309658 -0.13828 -0.251018" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.114361 0.0463171 0.001" pos="0.235523 -0.66766 0.549153" quat="0.985562 0.0504629 0.124985 -0.102464" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.117987 0.0358509 0.001" pos="-0.0652291 -0.288808 0.554081" quat="0.400158 -0.453989 -0.234709 0.76071" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0475329 0.0198453 0.001" pos="0.109845 -0.302898 0.675646" quat="0.365561 -0.510291 -0.426043 -0.651503" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0655761 0.0245451 0.001" pos="0.0294892 -0.325268 0.682977" quat="0.890705 -0.261644 -0.344199 0.140405" material="leaf"/>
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
    <body name="avocado" pos="0.0476331 -0.384955 0.578439" quat="0.999559 -0.0198609 0.0220633 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021343 0.021343 0.0222943" pos="0 0 -0.00682059" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0149219 0.0149219 0.0201453" pos="0 0 0.00896954" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0271149 -0.000260571 -0.000988709 0.0580854" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.000260571 -0.000988709 0.0580854 -0.00104229 -0.00395484 0.089056" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00104229 -0.00395484 0.089056 -0.00234514 -0.00889838 0.120027" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0379508 -0.0704384 0.556923" xyaxes="-0.999526 -0.0307701 0 -0.00209911 0.068187 0.99767" fovy="69.4"/>
  </worldbody>
</mujoco>
