<mujoco model="hard-v2-173">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.320087" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.320087 0.0184355 -0.641698 0.56259" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0184355 -0.641698 0.56259 0.0758156 -0.71938 0.744465" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.0758156 -0.71938 0.744465 0.100765 -0.811383 0.827952" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.0758156 -0.71938 0.744465 0.0839809 -0.832704 0.831527" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.0758156 -0.71938 0.744465 0.157825 -0.81071 0.839443" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0184355 -0.641698 0.56259 -0.019818 -0.795773 0.655862" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.019818 -0.795773 0.655862 -0.0815542 -0.868668 0.689743" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.019818 -0.795773 0.655862 0.00442057 -0.861015 0.751871" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.320087 0.0902728 -0.509918 0.516196" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0902728 -0.509918 0.516196 0.148458 -0.569648 0.640195" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.148458 -0.569648 0.640195 0.19441 -0.629721 0.699374" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.148458 -0.569648 0.640195 0.153775 -0.594932 0.73031" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.148458 -0.569648 0.640195 0.189489 -0.63648 0.722532" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0902728 -0.509918 0.516196 0.119624 -0.457343 0.638585" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.119624 -0.457343 0.638585 0.114707 -0.434955 0.721933" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.119624 -0.457343 0.638585 0.173478 -0.457619 0.713723" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.119624 -0.457343 0.638585 0.107138 -0.424551 0.723741" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.320087 0.031064 -0.437594 0.462784" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00848528" fromto="0.031064 -0.437594 0.462784 0.0253917 -0.411802 0.578895" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.0253917 -0.411802 0.578895 0.0022505 -0.404103 0.662613" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="0.0253917 -0.411802 0.578895 0.0622928 -0.38311 0.657683" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="0.0253917 -0.411802 0.578895 0.0458527 -0.398212 0.653438" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.031064 -0.437594 0.462784 0.0171014 -0.338758 0.514993" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0171014 -0.338758 0.514993 -0.0266677 -0.285387 0.569649" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0171014 -0.338758 0.514993 0.0442261 -0.27872 0.532358" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.0171014 -0.338758 0.514993 -0.0274016 -0.277828 0.553635" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.320087 -0.0513516 -0.478958 0.485454" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="-0.0513516 -0.478958 0.485454 -0.137979 -0.497605 0.552239" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.004" fromto="-0.137979 -0.497605 0.552239 -0.191296 -0.47185 0.585768" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.004" fromto="-0.137979 -0.497605 0.552239 -0.188764 -0.510025 0.620875" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.137979 -0.497605 0.552239 -0.188137 -0.469831 0.594243" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.0069282" fromto="-0.0513516 -0.478958 0.485454 -0.0914866 -0.387653 0.54578" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0914866 -0.387653 0.54578 -0.0766602 -0.319344 0.588617" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="-0.0914866 -0.387653 0.54578 -0.153908 -0.34462 0.587307" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0513516 -0.478958 0.485454 -0.082377 -0.511952 0.615554" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.082377 -0.511952 0.615554 -0.103644 -0.490507 0.693001" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.082377 -0.511952 0.615554 -0.128802 -0.492873 0.694822" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.012" fromto="0.01 -0.5 0.320087 -0.0367659 -0.561213 0.451424" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0367659 -0.561213 0.451424 -0.115194 -0.534454 0.520132" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.115194 -0.534454 0.520132 -0.180157 -0.540823 0.536778" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.115194 -0.534454 0.520132 -0.154063 -0.48581 0.54448" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="-0.0367659 -0.561213 0.451424 -0.114597 -0.563378 0.510518" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.114597 -0.563378 0.510518 -0.155447 -0.591462 0.568084" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.114597 -0.563378 0.510518 -0.154936 -0.563164 0.565204" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="-0.0367659 -0.561213 0.451424 -0.0947502 -0.631733 0.483272" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="-0.0947502 -0.631733 0.483272 -0.148631 -0.655692 0.499047" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="-0.0947502 -0.631733 0.483272 -0.117383 -0.678788 0.517918" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="0.0584894 -0.386068 0.649563 0.0321065 -0.353116 0.649919" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0514584 0.0217316 0.001" pos="0.102315 -0.82787 0.857637" quat="0.351144 -0.319344 -0.0627163 -0.877943" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.121148 0.0409129 0.001" pos="0.194042 -0.835406 0.737462" quat="0.942216 -0.0355277 0.197763 -0.268062" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.100588 0.0304047 0.001" pos="-0.279346 -0.480452 0.562804" quat="0.149077 -0.127059 0.242397 0.950198" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.121068 0.041501 0.001" pos="0.121257 -0.753333 0.716767" quat="0.460831 -0.199195 0.371484 -0.780996" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0701609 0.0315028 0.001" pos="0.0368855 -0.461417 0.726028" quat="0.171332 -0.0831562 -0.374622 -0.907408" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.095377 0.0328898 0.001" pos="-0.163744 -0.606799 0.667693" quat="0.628837 -0.466798 0.116199 -0.610869" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0526789 0.0185075 0.001" pos="-0.158334 -0.34432 0.654841" quat="-0.152946 0.666265 0.16645 0.710629" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.120174 0.046881 0.001" pos="-0.0324157 -0.380526 0.694622" quat="0.860905 -0.00884703 -0.10613 0.497494" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.062005 0.0211443 0.001" pos="0.019276 -0.846916 0.870783" quat="0.116334 -0.257549 -0.0737001 -0.956401" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0588289 0.0208494 0.001" pos="0.163452 -0.621371 0.789945" quat="0.322783 0.468485 -0.30719 0.762868" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0672268 0.0201939 0.001" pos="0.137008 -0.390561 0.631142" quat="0.996716 -0.0190119 0.0776023 -0.0131791" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0486939 0.0165564 0.001" pos="-0.0881228 -0.305201 0.526509" quat="0.685303 0.0230169 0.476323 0.550406" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.113047 0.0499992 0.001" pos="-0.14021 -0.320665 0.563016" quat="0.086343 -0.101464 0.274847 -0.952213" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0956332 0.0413415 0.001" pos="-0.148494 -0.458587 0.670175" quat="0.612496 0.40229 -0.445815 0.514064" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.109411 0.0452219 0.001" pos="0.109363 -0.925263 0.842121" quat="0.49874 -0.237683 0.340909 -0.760622" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0462932 0.0207888 0.001" pos="0.0970096 -0.266683 0.50362" quat="0.925206 -0.273086 0.204264 0.166418" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.112015 0.0342059 0.001" pos="-0.153657 -0.780135 0.514157" quat="0.641319 -0.239422 0.16687 -0.709607" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0978275 0.0416284 0.001" pos="0.0681113 -0.242675 0.434842" quat="0.636065 -0.493278 0.205341 0.556717" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0474973 0.0175379 0.001" pos="-0.0166561 -0.30232 0.584667" quat="0.976595 -0.16222 0.00894504 0.140948" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0958517 0.033021 0.001" pos="0.151182 -0.332013 0.69126" quat="0.717138 -0.407283 -0.257548 0.503491" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0815537 0.0339376 0.001" pos="0.0835537 -0.309352 0.651161" quat="0.753428 -0.357183 -0.223633 0.504732" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.103985 0.039167 0.001" pos="-0.27915 -0.570319 0.575445" quat="0.266721 0.190869 -0.0239227 -0.944382" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0827122 0.0256097 0.001" pos="-0.205094 -0.61971 0.578603" quat="0.515221 -0.238355 -0.0605023 -0.82102" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0749507 0.0234224 0.001" pos="0.208774 -0.375196 0.720918" quat="0.745146 -0.375437 -0.289874 0.468804" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.086679 0.0302451 0.001" pos="-0.103248 -0.403601 0.651548" quat="0.679169 0.140298 0.0969971 0.713889" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0570436 0.0228215 0.001" pos="-0.045983 -0.45793 0.721358" quat="0.890802 0.326582 -0.112731 0.295141" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0568351 0.0223192 0.001" pos="0.0186039 -0.851871 0.843719" quat="0.117042 -0.185633 0.396526 -0.891408" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0790887 0.0352258 0.001" pos="-0.0132051 -0.323325 0.657973" quat="0.90177 -0.154981 -0.393073 -0.0910185" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0684297 0.027569 0.001" pos="0.19574 -0.532985 0.764975" quat="0.865428 -0.0619603 -0.294277 0.400745" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.112898 0.0400547 0.001" pos="0.145022 -0.92532 0.767855" quat="0.801099 0.311243 0.117401 -0.49758" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0420103 0.0163567 0.001" pos="0.0161494 -0.434831 0.685484" quat="0.46135 -0.163242 -0.322498 -0.810249" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.102424 0.0412442 0.001" pos="0.0249246 -0.899258 0.810216" quat="0.415967 -0.0635283 0.311669 -0.851938" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0864338 0.0361137 0.001" pos="0.179692 -0.358422 0.726327" quat="0.901049 -0.0851878 -0.0856373 0.416557" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.124684 0.05 0.001" pos="0.106837 -0.747671 0.731136" quat="0.437603 -0.127616 0.167863 -0.874094" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0787006 0.030571 0.001" pos="0.019535 -0.885623 0.796507" quat="0.395774 0.0581396 0.236774 -0.885393" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0500952 0.0168116 0.001" pos="-0.180927 -0.518291 0.478359" quat="0.060953 -0.443648 -0.205686 0.870146" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0812217 0.0303872 0.001" pos="-0.223074 -0.398142 0.627433" quat="0.352885 -0.126737 -0.272646 -0.886044" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0561507 0.0188188 0.001" pos="-0.161115 -0.41558 0.566219" quat="0.687474 -0.151785 -0.151346 0.693856" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.101253 0.0416887 0.001" pos="0.260946 -0.672033 0.620332" quat="0.907042 -0.115059 0.333291 -0.230118" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0625707 0.0232322 0.001" pos="-0.00490309 -0.301412 0.574703" quat="0.976482 0.132218 0.0866252 0.146617" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.108987 0.0489402 0.001" pos="-0.221914 -0.318783 0.493285" quat="0.113763 -0.384857 -0.118129 0.908289" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0546008 0.020732 0.001" pos="-0.193381 -0.39229 0.603386" quat="0.176018 -0.306064 0.436155 -0.827715" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111096 0.0472519 0.001" pos="-0.187572 -0.423369 0.631262" quat="0.307013 -0.15403 -0.241773 0.907504" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0492821 0.0220778 0.001" pos="0.158018 -0.493269 0.685243" quat="0.888753 -0.12552 -0.220975 -0.381488" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0488601 0.0153518 0.001" pos="-0.108002 -0.530439 0.74209" quat="0.809142 -0.0902338 -0.411726 -0.409426" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0850131 0.0377552 0.001" pos="0.116211 -0.46639 0.673538" quat="0.866203 -0.31849 0.0252608 -0.38421" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.119812 0.0479223 0.001" pos="0.219027 -0.360232 0.693501" quat="0.931814 0.0932508 -0.0326263 0.349231" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.118371 0.0407384 0.001" pos="0.201885 -0.821954 0.778368" quat="0.979353 0.000647157 0.0169945 -0.201442" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.080212 0.0281555 0.001" pos="-0.213874 -0.498317 0.608327" quat="0.378331 0.360712 -0.249622 0.815132" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0726606 0.0289987 0.001" pos="0.236224 -0.788006 0.819009" quat="0.983315 -0.145211 0.0565926 0.0938187" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0667267 0.0282506 0.001" pos="0.102931 -0.861071 0.818055" quat="0.538586 -0.085799 0.089139 -0.833437" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0729275 0.0271159 0.001" pos="-0.149085 -0.574345 0.65732" quat="0.811522 -0.125549 -0.262413 -0.506763" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0751426 0.0267254 0.001" pos="-0.190096 -0.648416 0.578755" quat="0.317275 0.411504 -0.458021 0.721261" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.109651 0.0487641 0.001" pos="0.123336 -0.86604 0.734974" quat="0.996845 -0.0384941 -0.00159876 -0.069394" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0882882 0.0349192 0.001" pos="-0.199791 -0.521634 0.691462" quat="0.144808 0.000982706 -0.296968 -0.943843" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0945862 0.0386304 0.001" pos="-0.0291513 -0.323271 0.65086" quat="0.447628 -0.0516638 -0.432198 0.781131" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0868103 0.0328145 0.001" pos="-0.248748 -0.439126 0.523362" quat="0.167159 -0.340004 -0.0862517 0.92142" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.10663 0.0470104 0.001" pos="0.121485 -0.866059 0.730269" quat="0.678306 -0.293802 0.515203 -0.43376" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.120164 0.0361483 0.001" pos="0.255109 -0.381378 0.645974" quat="0.895089 -0.306676 0.0240195 0.322781" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.105373 0.0359589 0.001" pos="-0.143662 -0.389168 0.475648" quat="0.636791 -0.358835 0.0569724 0.680066" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.115834 0.0499653 0.001" pos="-0.0350301 -0.386592 0.738714" quat="0.0415709 0.38568 -0.0882148 0.917464" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.12384 0.0461405 0.001" pos="-0.164477 -0.29947 0.549313" quat="0.0759202 0.0243482 -0.112618 -0.990435" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.059027 0.0196544 0.001" pos="0.114605 -0.887866 0.792806" quat="0.753292 0.373353 0.0819194 -0.535209" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0447078 0.0151977 0.001" pos="-0.195339 -0.62825 0.473943" quat="0.229546 -0.236996 -0.0570061 0.94228" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0915535 0.0350915 0.001" pos="-0.275992 -0.519896 0.548531" quat="0.224131 0.160206 0.0177845 -0.961136" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0667532 0.0210127 0.001" pos="-0.0219622 -0.372787 0.691363" quat="0.216277 0.19614 -0.230692 0.928189" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0638693 0.0222594 0.001" pos="-0.0986975 -0.323993 0.659039" quat="0.281847 0.541675 -0.323675 0.722762" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0924427 0.0297571 0.001" pos="0.216282 -0.547762 0.687299" quat="0.792239 -0.377953 0.230109 -0.420188" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0861845 0.0319832 0.001" pos="-0.242956 -0.540766 0.571308" quat="0.235999 0.109001 0.348423 0.900569" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0621368 0.0274612 0.001" pos="0.0866097 -0.629881 0.743126" quat="0.223379 -0.123544 0.118988 -0.959521" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.114418 0.0344792 0.001" pos="0.216062 -0.845966 0.792864" quat="0.977471 0.04472 0.0890796 -0.186053" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0865718 0.0290067 0.001" pos="0.0858301 -0.869955 0.850291" quat="0.482435 -0.0720833 -0.205598 -0.848405" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.107575 0.0421808 0.001" pos="-0.252754 -0.404186 0.563865" quat="0.22805 -0.00595482 0.312836 -0.922004" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0596965 0.0209693 0.001" pos="-0.164975 -0.415895 0.640438" quat="0.808871 0.0277242 -0.366555 0.458908" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0517089 0.0174931 0.001" pos="0.186751 -0.394181 0.729521" quat="0.670768 0.386723 0.174238 0.608405" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.104865 0.0468399 0.001" pos="0.148107 -0.739793 0.688986" quat="0.535929 -0.140114 0.285336 -0.782133" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.122638 0.0373921 0.001" pos="-0.00725881 -0.155683 0.527881" quat="0.750539 -0.0848424 0.129542 0.642427" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0402512 0.016434 0.001" pos="-0.0640516 -0.907961 0.72442" quat="0.811406 0.00341114 -0.388583 -0.436591" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0710784 0.0298988 0.001" pos="-0.252686 -0.444555 0.543213" quat="0.0857653 -0.34308 -0.199506 0.913859" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0919694 0.0397718 0.001" pos="-0.273265 -0.445852 0.607315" quat="0.324056 -0.00289718 0.187297 0.927308" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0647725 0.0235519 0.001" pos="0.0764702 -0.44648 0.704019" quat="0.766429 0.0380665 -0.403672 -0.498184" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113161 0.05 0.001" pos="-0.024535 -0.877341 0.801772" quat="0.277358 0.0833017 -0.143438 -0.94634" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0953116 0.0311929 0.001" pos="-0.156584 -0.461456 0.607882" quat="0.650723 0.262856 -0.00954334 0.712303" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0469988 0.0174446 0.001" pos="-0.203136 -0.594485 0.532241" quat="0.00305882 0.204032 -0.354371 -0.912569" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0518527 0.0193037 0.001" pos="-0.0458905 -0.323536 0.647819" quat="0.827815 0.211786 -0.511117 0.0928898" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0469274 0.0157096 0.001" pos="-0.120139 -0.604376 0.586631" quat="0.745423 -0.321548 -0.220559 -0.540652" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.089006 0.0292066 0.001" pos="0.145694 -0.372512 0.757972" quat="0.640099 0.00716376 -0.419617 0.64354" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.114442 0.0394338 0.001" pos="-0.141547 -0.320983 0.563375" quat="0.111474 -0.0737516 -0.00290459 -0.991023" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.102861 0.031223 0.001" pos="-0.223787 -0.510506 0.637242" quat="0.355039 0.399191 -0.363738 0.763078" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0967445 0.036848 0.001" pos="-0.180401 -0.3029 0.493332" quat="0.465279 -0.184992 0.414686 0.759822" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.116654 0.05 0.001" pos="0.234027 -0.407766 0.711546" quat="0.940748 -0.258251 -0.196663 0.0980938" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117942 0.05 0.001" pos="0.0435509 -0.31592 0.690464" quat="0.487507 0.124599 0.351379 0.789522" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.086088 0.0367087 0.001" pos="0.065453 -0.282336 0.650387" quat="0.694459 -0.182639 -0.127946 0.684105" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0415483 0.0153351 0.001" pos="-0.153232 -0.554169 0.561341" quat="0.584576 -0.252409 0.26774 -0.723101" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0548956 0.0173275 0.001" pos="-0.129485 -0.575529 0.630992" quat="0.816869 -0.135814 -0.558663 0.0466471" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0987454 0.035937 0.001" pos="-0.105736 -0.252269 0.5783" quat="0.684562 0.347886 0.240832 0.593592" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.060585 0.0244606 0.001" pos="0.0350289 -0.247821 0.552664" quat="0.832376 0.259131 0.00064528 0.489899" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0991535 0.0320554 0.001" pos="-0.24888 -0.531066 0.544493" quat="0.107101 -0.0529551 0.077025 -0.989845" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0889739 0.0290312 0.001" pos="0.0555864 -0.819885 0.930673" quat="0.035304 0.60186 0.0550784 0.795917" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0637802 0.02564 0.001" pos="0.228022 -0.608226 0.717787" quat="0.97587 0.165637 -0.0858821 -0.113429" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.05985 0.0208406 0.001" pos="0.163469 -0.699053 0.697602" quat="0.585043 -0.118253 0.329377 -0.731609" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0876902 0.0383034 0.001" pos="-0.141998 -0.470201 0.594917" quat="0.559641 0.447853 0.164514 0.677617" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0400991 0.0167112 0.001" pos="0.0225886 -0.909057 0.731927" quat="0.773219 0.258841 0.0407552 -0.577471" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0932539 0.0372196 0.001" pos="-0.244376 -0.504281 0.499305" quat="-0.00681102 0.181913 -0.163172 -0.969658" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0590994 0.0182404 0.001" pos="0.0363191 -0.257702 0.56378" quat="0.871813 -0.00513605 -0.250197 0.421091" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.110425 0.0337733 0.001" pos="-0.0186712 -0.80806 0.874272" quat="0.160428 -0.277216 -0.2861 -0.903084" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0513675 0.0164666 0.001" pos="-0.16572 -0.640366 0.552092" quat="-0.31515 0.398543 0.628893 0.588504" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0549907 0.0183717 0.001" pos="-0.146708 -0.690612 0.444202" quat="0.460272 0.353198 0.120428 -0.805542" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.122526 0.05 0.001" pos="0.181069 -0.406629 0.643989" quat="0.930201 -0.366109 0.0151783 -0.0214245" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0592933 0.0257978 0.001" pos="-0.228692 -0.522124 0.624385" quat="0.381045 -0.249519 0.00747182 -0.890218" material="leaf"/>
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
    <body name="avocado" pos="0.0169955 -0.354647 0.553286" quat="0.999943 -0.0106208 -0.000448575 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0200825 0.0200825 0.0207243" pos="0 0 -0.00578878" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0144514 0.0144514 0.0189004" pos="0 0 0.00761264" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0245131 0.00168864 -5.79712e-05 0.0485523" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00168864 -5.79712e-05 0.0485523 0.00675454 -0.000231885 0.0725915" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00675454 -0.000231885 0.0725915 0.0151977 -0.000521741 0.0966306" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0201234 0.00495219 0.522186" xyaxes="-0.988177 -0.153317 0 -0.0167471 0.107941 0.994016" fovy="69.4"/>
  </worldbody>
</mujoco>
