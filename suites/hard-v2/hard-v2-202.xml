<mujoco model="hard-v2-202">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.314813" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.314813 0.120972 -0.460444 0.508966" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.120972 -0.460444 0.508966 0.218015 -0.344735 0.604402" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.218015 -0.344735 0.604402 0.291862 -0.290287 0.632129" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.218015 -0.344735 0.604402 0.306775 -0.314162 0.683713" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.218015 -0.344735 0.604402 0.247362 -0.278917 0.624297" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.120972 -0.460444 0.508966 0.26555 -0.473402 0.593198" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.26555 -0.473402 0.593198 0.360469 -0.412728 0.634235" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.26555 -0.473402 0.593198 0.363539 -0.42847 0.610265" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.00489898" fromto="0.26555 -0.473402 0.593198 0.353717 -0.427361 0.639618" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.012" fromto="0.01 -0.5 0.314813 -0.0214861 -0.437069 0.476837" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.0069282" fromto="-0.0214861 -0.437069 0.476837 0.0189621 -0.39664 0.596291" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0189621 -0.39664 0.596291 0.0118758 -0.356225 0.675472" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0189621 -0.39664 0.596291 0.0629232 -0.3379 0.656093" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="0.0189621 -0.39664 0.596291 0.00696504 -0.344591 0.668947" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.0069282" fromto="-0.0214861 -0.437069 0.476837 -0.046951 -0.426235 0.58478" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.046951 -0.426235 0.58478 -0.0466357 -0.422141 0.667736" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.004" fromto="-0.046951 -0.426235 0.58478 -0.0321396 -0.433181 0.66141" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.046951 -0.426235 0.58478 -0.0974215 -0.421894 0.64299" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="-0.0214861 -0.437069 0.476837 0.00306987 -0.424578 0.582393" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.00306987 -0.424578 0.582393 0.0415834 -0.404822 0.648403" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.00306987 -0.424578 0.582393 0.0423964 -0.405903 0.64783" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.00306987 -0.424578 0.582393 0.0301276 -0.374758 0.632742" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.314813 -0.0728193 -0.584449 0.516999" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0728193 -0.584449 0.516999 -0.152459 -0.704413 0.594766" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.152459 -0.704413 0.594766 -0.226253 -0.780226 0.623712" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.152459 -0.704413 0.594766 -0.198657 -0.754771 0.694267" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0728193 -0.584449 0.516999 -0.204889 -0.598881 0.612719" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.204889 -0.598881 0.612719 -0.273904 -0.6405 0.700169" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.204889 -0.598881 0.612719 -0.306404 -0.649697 0.676128" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="-0.0728193 -0.584449 0.516999 -0.0946559 -0.590844 0.684233" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0946559 -0.590844 0.684233 -0.165427 -0.604662 0.793791" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0946559 -0.590844 0.684233 -0.15283 -0.565548 0.801215" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0946559 -0.590844 0.684233 -0.155257 -0.631669 0.788265" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.314813 0.0543148 -0.642654 0.54506" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="0.0543148 -0.642654 0.54506 0.156055 -0.722131 0.680299" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.156055 -0.722131 0.680299 0.238334 -0.811035 0.722952" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.156055 -0.722131 0.680299 0.249862 -0.7311 0.790028" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.0069282" fromto="0.0543148 -0.642654 0.54506 0.0627007 -0.800246 0.640148" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0627007 -0.800246 0.640148 0.0533588 -0.855977 0.662415" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0627007 -0.800246 0.640148 0.0911817 -0.854989 0.657446" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="0.0627007 -0.800246 0.640148 0.0991155 -0.850312 0.677512" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0543148 -0.642654 0.54506 0.0488341 -0.797359 0.665781" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.004" fromto="0.0488341 -0.797359 0.665781 0.0326422 -0.840783 0.724369" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.004" fromto="0.0488341 -0.797359 0.665781 0.0226915 -0.842069 0.720758" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.004" fromto="0.0488341 -0.797359 0.665781 0.0237263 -0.83905 0.730143" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.003" fromto="-0.0946559 -0.590844 0.684233 0.0352361 -0.372433 0.685307" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0554145 0.021722 0.001" pos="0.285461 -0.267698 0.68151" quat="0.723485 0.500784 -0.325096 0.346552" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0632703 0.0191798 0.001" pos="-0.298464 -0.569146 0.675953" quat="0.335114 0.172884 0.171479 0.910167" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0414279 0.015 0.001" pos="-0.192577 -0.606475 0.735619" quat="0.0559554 0.165842 -0.0342403 -0.983968" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0885485 0.0269867 0.001" pos="0.0932277 -0.888776 0.751693" quat="0.680352 -0.478615 -0.313322 -0.458124" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.121512 0.0480336 0.001" pos="-0.0656818 -0.677156 0.880692" quat="0.839547 -0.351062 -0.272587 -0.312429" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0796301 0.0351802 0.001" pos="0.346845 -0.333253 0.681573" quat="0.659304 -0.0530892 -0.434794 0.611108" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0932723 0.036317 0.001" pos="0.240897 -0.830876 0.819476" quat="0.645813 -0.288051 0.0294542 -0.70646" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0743333 0.0329054 0.001" pos="0.10868 -0.352946 0.619858" quat="0.923288 0.136128 0.212283 0.289731" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0740798 0.031268 0.001" pos="0.273336 -0.750714 0.66478" quat="0.974103 -0.100987 0.18759 0.0757285" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.124579 0.0488913 0.001" pos="-0.33794 -0.751417 0.702314" quat="0.133284 0.286615 -0.0795727 0.945386" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.090245 0.0402371 0.001" pos="-0.0678864 -0.504761 0.796489" quat="0.865939 -0.159277 -0.333981 0.336508" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0689604 0.0304104 0.001" pos="0.260803 -0.811934 0.809916" quat="0.748569 -0.0692967 -0.0978457 -0.652127" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0901431 0.0289868 0.001" pos="0.0195661 -0.87255 0.758306" quat="0.369874 -0.44685 -0.381644 -0.719629" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0606711 0.0263756 0.001" pos="-0.0280466 -0.887524 0.687811" quat="0.320858 0.248588 -0.029212 -0.913456" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.100738 0.0391924 0.001" pos="0.43369 -0.465096 0.702423" quat="0.895468 0.183094 -0.371512 -0.163074" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0897765 0.0363911 0.001" pos="-0.216718 -0.556843 0.753187" quat="0.200349 0.210328 0.583522 0.75837" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0800188 0.0268826 0.001" pos="0.0914456 -0.329717 0.708259" quat="0.943 0.232038 -0.194845 0.137637" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0410846 0.015 0.001" pos="0.0857638 -0.371428 0.626496" quat="0.974096 0.217118 0.0609236 0.0168919" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0833709 0.0332008 0.001" pos="0.300687 -0.416061 0.703087" quat="0.63951 0.289226 -0.483874 0.522725" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0567518 0.0186544 0.001" pos="0.0254258 -0.799541 0.780085" quat="0.388189 0.538489 -0.0493416 0.74626" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0510175 0.0206677 0.001" pos="-0.0107903 -0.369614 0.65465" quat="0.877996 0.0368698 -0.0928341 0.46813" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0829269 0.034678 0.001" pos="-0.0273819 -0.900184 0.66479" quat="0.324802 0.334267 -0.185863 -0.865" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0625486 0.0199567 0.001" pos="0.0268122 -0.405796 0.667009" quat="0.983858 -0.0776758 -0.123782 0.103284" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0657574 0.0211658 0.001" pos="0.0342347 -0.475196 0.676596" quat="0.668316 0.286472 -0.596881 -0.339147" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0558688 0.021342 0.001" pos="0.00799579 -0.456917 0.673877" quat="0.431733 -0.430769 -0.0809831 -0.788344" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.111425 0.0355205 0.001" pos="0.138643 -0.896683 0.55356" quat="0.814737 0.22924 0.377125 -0.376071" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.115053 0.0470667 0.001" pos="-0.27354 -0.542005 0.764006" quat="0.108701 -0.109693 0.100946 0.982833" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.122323 0.05 0.001" pos="0.127249 -0.332985 0.730625" quat="0.952081 -0.17019 -0.253901 0.0105584" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0797546 0.0342214 0.001" pos="-0.138216 -0.560006 0.838505" quat="0.546138 0.481946 -0.0706581 0.681519" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.040537 0.015 0.001" pos="0.0443108 -0.784488 0.72864" quat="0.575585 0.424755 -0.341882 0.609427" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0782964 0.0247168 0.001" pos="0.0967634 -0.881719 0.769502" quat="0.92518 -0.188326 -0.170615 -0.281895" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0757265 0.0257087 0.001" pos="0.0649328 -0.848174 0.737873" quat="0.655522 -0.325512 -0.515118 -0.446079" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.121679 0.0490562 0.001" pos="0.383901 -0.349729 0.508194" quat="0.755703 -0.254539 0.304484 0.520972" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0504421 0.0185685 0.001" pos="0.379018 -0.380098 0.583641" quat="0.832967 0.00952644 0.440804 0.334318" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0777274 0.0290806 0.001" pos="-0.0548465 -0.824206 0.75024" quat="0.0230073 0.16649 0.413195 0.894998" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.104827 0.0453283 0.001" pos="0.384532 -0.501622 0.549786" quat="0.958658 0.0179422 0.228151 -0.169117" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0545933 0.0183624 0.001" pos="-0.025829 -0.409536 0.669783" quat="0.321346 -0.326578 -0.155922 -0.875084" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0918616 0.0321112 0.001" pos="-0.117887 -0.469026 0.813526" quat="0.717093 -0.33992 -0.394505 0.463248" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0937817 0.0300167 0.001" pos="-0.0912256 -0.37262 0.687772" quat="0.0763509 -0.170476 -0.0348953 -0.981779" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.101352 0.0321586 0.001" pos="0.282742 -0.856255 0.629351" quat="0.848604 -0.0356158 0.465745 -0.248365" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0724949 0.0233323 0.001" pos="-0.266254 -0.73132 0.642399" quat="-0.0251635 -0.0560111 -0.608561 0.791127" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.113139 0.05 0.001" pos="0.0524979 -0.34676 0.67041" quat="0.93005 -0.148935 -0.15929 0.295722" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.102691 0.0395928 0.001" pos="-0.0410943 -0.53489 0.694191" quat="0.637291 -0.342832 0.133485 -0.677132" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.101363 0.0368683 0.001" pos="0.142725 -0.871286 0.562653" quat="0.878878 -0.0875724 0.439289 -0.164103" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0729736 0.0257074 0.001" pos="0.229888 -0.241882 0.697624" quat="0.480773 0.430373 -0.239578 0.725423" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0867404 0.0376428 0.001" pos="0.191265 -0.824355 0.66308" quat="0.926565 0.368251 0.0528785 0.0554233" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.124377 0.0417845 0.001" pos="-0.248859 -0.652867 0.765714" quat="0.278515 0.105378 -0.359805 -0.884231" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0695225 0.0235206 0.001" pos="0.0385689 -0.918786 0.709129" quat="0.725569 0.236588 -0.0575503 -0.643633" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0476024 0.0183174 0.001" pos="0.00488335 -0.893778 0.691161" quat="0.469008 0.365126 -0.133459 -0.793034" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.081525 0.0279978 0.001" pos="0.0784881 -0.486344 0.679428" quat="0.832414 0.12088 -0.292778 -0.454705" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124343 0.05 0.001" pos="0.422174 -0.294287 0.608185" quat="0.453192 0.841843 0.200048 -0.214237" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0972491 0.0342871 0.001" pos="0.301451 -0.657622 0.727707" quat="0.909958 0.214256 0.190363 0.299721" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0648358 0.0237228 0.001" pos="-0.215218 -0.626505 0.737997" quat="0.00073855 0.142713 -0.259847 -0.955045" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0877098 0.0305519 0.001" pos="0.0435706 -0.305558 0.641825" quat="0.68405 -0.245399 -0.242396 0.642727" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0578338 0.0186029 0.001" pos="0.0727438 -0.315806 0.585531" quat="0.794074 -0.295156 0.164867 0.505121" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0734206 0.023315 0.001" pos="0.0189369 -0.280554 0.611777" quat="0.562134 -0.207558 -0.107989 0.793261" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0528138 0.016876 0.001" pos="-0.257274 -0.729091 0.682495" quat="0.13726 0.021743 0.0282756 0.989893" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0867865 0.033886 0.001" pos="0.0823206 -0.257289 0.599814" quat="0.745598 -0.230432 0.158819 0.604782" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0556083 0.0215616 0.001" pos="-0.199027 -0.514098 0.786922" quat="0.384577 -0.158016 -0.107866 0.903048" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.114133 0.042145 0.001" pos="0.134009 -0.879154 0.546826" quat="0.847384 -0.100219 0.48382 -0.194459" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.070796 0.0301004 0.001" pos="-0.235283 -0.774189 0.541863" quat="0.397524 0.304056 0.431605 -0.750495" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.121278 0.0400767 0.001" pos="0.430306 -0.485196 0.51866" quat="0.921853 0.0473061 0.334621 -0.189679" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0543402 0.0241854 0.001" pos="-0.00259423 -0.317985 0.627839" quat="0.46267 0.128785 0.0862088 0.87288" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0470703 0.016381 0.001" pos="-0.0249489 -0.814239 0.746646" quat="0.232529 0.229727 -0.0493772 0.943778" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0589407 0.0188357 0.001" pos="-0.153937 -0.454341 0.612075" quat="0.231689 0.165764 0.0343328 -0.957948" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0786394 0.0347725 0.001" pos="-0.100657 -0.627876 0.850042" quat="0.730181 -0.509628 -0.265789 -0.369421" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0566808 0.0217957 0.001" pos="-0.222598 -0.604181 0.7284" quat="0.806404 0.0284742 -0.562777 0.179398" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0662409 0.020075 0.001" pos="0.310999 -0.37546 0.592067" quat="0.733876 0.0859538 0.142107 0.658668" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.045431 0.019215 0.001" pos="0.082943 -0.865233 0.707445" quat="0.557373 -0.432038 -0.325237 -0.63" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0674953 0.0274692 0.001" pos="0.0271781 -0.875978 0.681689" quat="0.450391 -0.132269 -0.157247 -0.868865" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0817496 0.0331561 0.001" pos="-0.0281512 -0.3571 0.707923" quat="-0.103776 0.433644 0.401845 0.799815" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.112099 0.0431136 0.001" pos="-0.241149 -0.829633 0.601859" quat="0.49131 0.00372068 0.332977 -0.804815" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.115958 0.0447193 0.001" pos="-0.0415169 -0.759001 0.784057" quat="0.257154 0.38485 0.0523506 0.884885" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.121991 0.0463256 0.001" pos="-0.295625 -0.599437 0.75151" quat="0.0379289 -0.152824 0.118531 0.980386" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0886762 0.0268839 0.001" pos="0.2732 -0.245299 0.708964" quat="0.689181 0.183036 -0.448124 0.539178" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0475587 0.0207625 0.001" pos="0.233393 -0.261792 0.674912" quat="0.401508 0.521514 -0.11729 0.743678" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0753859 0.0289654 0.001" pos="-0.224367 -0.8297 0.656101" quat="0.573667 -0.0180539 0.28573 -0.767423" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.081805 0.0297434 0.001" pos="-0.0458313 -0.280394 0.658424" quat="0.447884 -0.0366321 0.124244 0.884659" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.072889 0.031735 0.001" pos="0.394595 -0.495555 0.64122" quat="0.92992 -0.133605 -0.0459717 -0.339536" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0827913 0.0369956 0.001" pos="-0.184887 -0.679756 0.744896" quat="0.686426 0.203166 -0.386895 0.581254" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0701194 0.030331 0.001" pos="0.387132 -0.359801 0.574181" quat="0.72596 0.374104 0.557187 0.15024" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.108682 0.044271 0.001" pos="-0.000500585 -0.239892 0.609979" quat="0.678068 -0.0234953 0.242777 0.693347" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0456786 0.0193714 0.001" pos="-0.29519 -0.656647 0.730085" quat="0.690159 -0.20572 -0.615609 -0.319978" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.112972 0.0433602 0.001" pos="0.0408346 -0.235708 0.647449" quat="0.781984 0.0209432 0.139016 0.607238" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.106772 0.0469681 0.001" pos="0.428176 -0.387345 0.551965" quat="0.893997 -0.0806152 0.382895 0.218317" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.106733 0.0380909 0.001" pos="0.212562 -0.81745 0.682936" quat="0.830779 -0.544394 -0.0954082 0.0658678" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0619067 0.0213548 0.001" pos="-0.212801 -0.55344 0.768887" quat="0.284856 0.190144 0.62854 0.698312" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.116388 0.036937 0.001" pos="0.0944663 -0.2487 0.655903" quat="0.89009 -0.197435 -0.0466501 0.408145" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0507739 0.0186645 0.001" pos="0.155841 -0.718541 0.772132" quat="0.159179 0.510117 -0.165269 0.828932" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0400848 0.0154341 0.001" pos="-0.031335 -0.837602 0.729439" quat="0.0100468 -0.0106208 -0.352756 0.935601" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.11594 0.0489114 0.001" pos="0.378435 -0.307293 0.54252" quat="0.911864 0.220514 0.328125 -0.110506" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0552013 0.0211934 0.001" pos="0.107191 -0.893568 0.601022" quat="0.760331 0.189524 0.412814 -0.464286" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.104966 0.0333298 0.001" pos="-0.373241 -0.641289 0.63987" quat="-0.0519774 0.192199 -0.403942 -0.892854" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.097071 0.0351368 0.001" pos="-0.241417 -0.502284 0.774571" quat="0.231657 -0.226074 -0.346191 0.880555" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0496386 0.0163875 0.001" pos="-0.0716384 -0.480265 0.655679" quat="0.553067 0.0402641 -0.31965 -0.768322" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.121383 0.0498532 0.001" pos="-0.275565 -0.600023 0.764025" quat="0.113365 0.0734629 -0.0032504 -0.990828" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.115868 0.0426611 0.001" pos="0.269173 -0.611041 0.756998" quat="0.775249 0.350498 0.162295 0.4998" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0872678 0.033168 0.001" pos="-0.231873 -0.664446 0.734834" quat="0.133581 0.234453 -0.316517 -0.909398" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0718024 0.0258972 0.001" pos="-0.0474892 -0.290397 0.633942" quat="0.369901 -0.200121 -0.097709 0.901985" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0840162 0.0370668 0.001" pos="0.335461 -0.354742 0.565761" quat="0.691437 0.310564 0.539306 0.366898" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.103643 0.043595 0.001" pos="-0.0294084 -0.424213 0.738959" quat="0.188837 -0.42099 -0.207505 -0.862583" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.110635 0.0478543 0.001" pos="-0.312675 -0.794526 0.659937" quat="0.154964 0.14706 -0.0522696 -0.975514" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.11197 0.0461463 0.001" pos="0.333835 -0.326103 0.72812" quat="0.814704 -0.323666 -0.414465 -0.244369" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.119817 0.05 0.001" pos="0.116275 -0.510519 0.650694" quat="0.879365 -0.23171 0.00256296 -0.415959" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0870833 0.0273577 0.001" pos="-0.152898 -0.482826 0.7298" quat="0.583568 0.0470756 0.123378 0.801255" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.102203 0.0408893 0.001" pos="-0.346635 -0.57349 0.742307" quat="0.44346 0.2445 -0.290294 0.811968" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.115992 0.0419739 0.001" pos="0.252018 -0.611487 0.825948" quat="0.750567 0.0568427 -0.226807 0.618042" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0766846 0.0273203 0.001" pos="0.293517 -0.75458 0.69283" quat="0.838998 0.527514 0.120227 0.0579348" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.107931 0.0388539 0.001" pos="0.0180163 -0.330548 0.770291" quat="-0.0576103 0.560384 0.137128 0.814768" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.11526 0.035122 0.001" pos="-0.170969 -0.483002 0.818328" quat="0.62581 -0.158478 -0.458468 0.610781" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0881127 0.0342335 0.001" pos="0.298551 -0.351659 0.638608" quat="0.644513 0.207338 0.0590606 0.733571" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.119146 0.05 0.001" pos="-0.0615965 -0.332946 0.720252" quat="0.0529324 0.396851 0.286708 0.870348" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0712127 0.0222194 0.001" pos="0.105934 -0.868509 0.733604" quat="0.787601 -0.0136883 -0.584359 -0.194992" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0654892 0.0254843 0.001" pos="0.200708 -0.219106 0.604211" quat="0.4318 -0.190105 -0.115363 0.874128" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.101098 0.0339911 0.001" pos="-0.0199116 -0.311367 0.689958" quat="0.764505 -0.174996 -0.254682 0.565725" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0856223 0.0288066 0.001" pos="0.218615 -0.879755 0.660861" quat="0.604056 -0.330297 0.63781 -0.345281" material="leaf"/>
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
    <body name="avocado" pos="0.0301266 -0.369348 0.570607" quat="0.999363 -0.0285026 0.0214807 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0207211 0.0207211 0.0258074" pos="0 0 -0.00843202" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0141677 0.0141677 0.0231508" pos="0 0 0.0110887" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0322394 2.04502e-05 -0.0010689 0.0596434" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="2.04502e-05 -0.0010689 0.0596434 8.18006e-05 -0.0042756 0.0870473" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="8.18006e-05 -0.0042756 0.0870473 0.000184051 -0.00962009 0.114451" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0707234 -0.0604885 0.598949" xyaxes="-0.981824 0.189795 0 -0.00917371 -0.0474563 0.998831" fovy="69.4"/>
  </worldbody>
</mujoco>
