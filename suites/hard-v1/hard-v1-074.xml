<mujoco model="hard-v1-074">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.296788" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.296788 0.0865588 -0.460123 0.506532" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0865588 -0.460123 0.506532 0.152022 -0.469787 0.637148" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.152022 -0.469787 0.637148 0.231525 -0.473652 0.688477" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.152022 -0.469787 0.637148 0.18925 -0.504688 0.739824" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.152022 -0.469787 0.637148 0.185468 -0.496081 0.717436" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0865588 -0.460123 0.506532 0.186994 -0.4841 0.638485" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.186994 -0.4841 0.638485 0.260873 -0.521754 0.697142" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.186994 -0.4841 0.638485 0.226139 -0.495561 0.754061" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.296788 -0.051431 -0.423768 0.493022" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.051431 -0.423768 0.493022 -0.0254967 -0.321805 0.606917" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.0254967 -0.321805 0.606917 -0.0248305 -0.278107 0.619764" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.0254967 -0.321805 0.606917 -0.0330687 -0.279165 0.62544" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.0254967 -0.321805 0.606917 -0.0207187 -0.278856 0.626094" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="-0.051431 -0.423768 0.493022 -0.114001 -0.398776 0.620833" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="-0.114001 -0.398776 0.620833 -0.184056 -0.40794 0.689349" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="-0.114001 -0.398776 0.620833 -0.184183 -0.405667 0.687028" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.051431 -0.423768 0.493022 -0.11163 -0.297104 0.585597" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="-0.11163 -0.297104 0.585597 -0.130839 -0.28506 0.609154" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="-0.11163 -0.297104 0.585597 -0.133142 -0.284982 0.605878" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.11163 -0.297104 0.585597 -0.131955 -0.284532 0.603119" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.296788 -0.0362428 -0.53841 0.458433" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="-0.0362428 -0.53841 0.458433 -0.0293173 -0.519555 0.587176" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="-0.0293173 -0.519555 0.587176 -0.0717944 -0.479492 0.665368" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="-0.0293173 -0.519555 0.587176 -0.0598865 -0.518772 0.677784" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="-0.0362428 -0.53841 0.458433 -0.0424209 -0.473485 0.545793" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0424209 -0.473485 0.545793 -0.0714473 -0.418217 0.585483" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="-0.0424209 -0.473485 0.545793 -0.0347199 -0.409625 0.579235" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0424209 -0.473485 0.545793 -0.0564748 -0.456724 0.614038" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.012" fromto="0.01 -0.5 0.296788 0.00664556 -0.618193 0.446586" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.0069282" fromto="0.00664556 -0.618193 0.446586 -0.0624421 -0.691814 0.546724" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.004" fromto="-0.0624421 -0.691814 0.546724 -0.0978738 -0.708358 0.636228" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0624421 -0.691814 0.546724 -0.126358 -0.73633 0.586938" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0624421 -0.691814 0.546724 -0.0640869 -0.736501 0.622149" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="0.00664556 -0.618193 0.446586 -0.061333 -0.703457 0.511484" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.061333 -0.703457 0.511484 -0.0837306 -0.758756 0.580152" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.061333 -0.703457 0.511484 -0.126677 -0.751978 0.532304" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="0.00664556 -0.618193 0.446586 0.0418507 -0.719174 0.489175" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.0418507 -0.719174 0.489175 0.0764358 -0.768537 0.548066" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.004" fromto="0.0418507 -0.719174 0.489175 0.0772273 -0.775458 0.546915" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="0.0418507 -0.719174 0.489175 0.094525 -0.777348 0.526459" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.012" fromto="0.01 -0.5 0.296788 0.0722707 -0.580076 0.460302" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.0069282" fromto="0.0722707 -0.580076 0.460302 0.188014 -0.593753 0.513005" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="0.188014 -0.593753 0.513005 0.281799 -0.629421 0.524025" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="0.188014 -0.593753 0.513005 0.279633 -0.592437 0.512735" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.0069282" fromto="0.0722707 -0.580076 0.460302 0.190493 -0.656072 0.519205" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.00489898" fromto="0.190493 -0.656072 0.519205 0.230613 -0.726971 0.580306" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00489898" fromto="0.190493 -0.656072 0.519205 0.250159 -0.684758 0.609385" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.0069282" fromto="0.0722707 -0.580076 0.460302 0.120495 -0.532544 0.572753" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="0.120495 -0.532544 0.572753 0.186007 -0.494282 0.635181" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="0.120495 -0.532544 0.572753 0.144437 -0.535544 0.660301" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0700449 -0.481142 0.662147 -0.00694412 -0.362864 0.635824" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0744623 0.0309199 0.001" pos="0.164674 -0.7705 0.533449" quat="0.981002 -0.175482 0.0826299 0.00359695" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0785423 0.0308456 0.001" pos="-0.0833038 -0.26104 0.68494" quat="0.847628 0.168322 -0.439947 0.244217" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0954911 0.0287857 0.001" pos="-0.265353 -0.39541 0.621485" quat="-0.0479787 -0.249502 -0.364149 0.896015" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0957677 0.0406615 0.001" pos="0.136546 -0.521658 0.716065" quat="0.388724 -0.505483 -0.408047 -0.653359" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0675395 0.0250957 0.001" pos="-0.022937 -0.384416 0.606819" quat="0.801573 0.201059 0.0721552 0.558434" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0847567 0.0345743 0.001" pos="0.0586798 -0.387216 0.603252" quat="0.879505 -0.442222 -0.16786 0.0522843" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0690937 0.0238223 0.001" pos="0.241871 -0.767842 0.619384" quat="0.669633 0.0481019 -0.141049 -0.727587" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.112748 0.0355093 0.001" pos="0.106702 -0.774611 0.646985" quat="0.74093 -0.17081 -0.625428 -0.175178" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.104164 0.0348766 0.001" pos="0.328409 -0.668885 0.421701" quat="0.787742 0.27392 0.421027 -0.356606" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0535391 0.0236578 0.001" pos="-0.213192 -0.347167 0.698257" quat="0.525314 0.0509203 -0.0581452 0.847391" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0421797 0.0172915 0.001" pos="-0.0155048 -0.711895 0.628645" quat="0.954842 -0.0941125 -0.270805 0.0780087" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0854639 0.033563 0.001" pos="0.302606 -0.439071 0.732833" quat="0.959672 -0.00939253 -0.0172198 0.280438" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.085724 0.0336712 0.001" pos="0.161125 -0.499706 0.730675" quat="0.344496 -0.521506 -0.405039 -0.667306" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0711794 0.0238644 0.001" pos="-0.158866 -0.734192 0.614476" quat="0.0911068 0.236165 0.242126 0.936643" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0817899 0.033075 0.001" pos="-0.148618 -0.440385 0.639534" quat="0.191447 -0.254359 -0.24003 -0.91708" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0636938 0.0251561 0.001" pos="-0.077178 -0.284139 0.663714" quat="0.2508 0.317614 -0.17711 0.897136" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.108654 0.04312 0.001" pos="-0.00301927 -0.758652 0.691102" quat="0.929557 -0.0376107 -0.2781 -0.239103" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0709255 0.0251999 0.001" pos="0.12407 -0.824652 0.497024" quat="0.774965 0.433197 0.0893059 -0.451436" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0867925 0.0265954 0.001" pos="0.184545 -0.425201 0.80248" quat="0.337023 0.604775 0.268579 0.669722" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.114163 0.040417 0.001" pos="-0.262368 -0.481492 0.625082" quat="0.19498 0.332687 -0.413118 -0.825006" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0864676 0.0345838 0.001" pos="0.262603 -0.433382 0.737802" quat="0.916489 -0.200356 -0.174849 0.298887" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0638023 0.0245443 0.001" pos="-0.179239 -0.342616 0.623779" quat="0.371348 -0.178156 0.0348139 -0.910576" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.118745 0.0488416 0.001" pos="0.10676 -0.88327 0.48658" quat="0.728701 0.287856 0.0703777 -0.617399" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.10082 0.0393395 0.001" pos="-0.220727 -0.354892 0.610492" quat="0.310674 0.00844057 -0.183779 -0.932543" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.113331 0.0348923 0.001" pos="-0.137062 -0.388138 0.798898" quat="0.763513 0.243003 -0.540706 0.256193" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.066287 0.0265139 0.001" pos="-0.241944 -0.407603 0.636627" quat="-0.0150999 0.256281 -0.0884378 -0.96243" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0580512 0.0218983 0.001" pos="0.257482 -0.43151 0.769924" quat="0.656255 -0.532778 -0.426607 0.321688" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.097997 0.0351715 0.001" pos="-0.180136 -0.774147 0.603558" quat="0.322989 0.0781492 0.0194419 -0.94297" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.078873 0.0305438 0.001" pos="-0.120027 -0.546044 0.708655" quat="0.399385 -0.276581 -0.00468877 -0.874055" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0839262 0.0265977 0.001" pos="-0.140778 -0.500507 0.600658" quat="0.168432 -0.119865 0.186356 -0.960487" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0467126 0.0187272 0.001" pos="0.198373 -0.739775 0.630424" quat="0.00974901 -0.494133 0.212895 -0.84286" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.118411 0.0434643 0.001" pos="-0.0914943 -0.840271 0.662043" quat="0.701744 -0.367672 -0.0874113 -0.603931" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0588048 0.0254252 0.001" pos="0.100567 -0.806691 0.486953" quat="0.81528 0.277674 0.167348 -0.479803" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0469006 0.015 0.001" pos="0.246282 -0.520074 0.65622" quat="0.857522 0.214292 0.0661326 -0.462992" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.109146 0.0429384 0.001" pos="-0.0727911 -0.196577 0.550928" quat="0.499934 -0.204326 0.268225 0.79773" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0456483 0.0185035 0.001" pos="0.0744956 -0.827976 0.50694" quat="0.508555 0.349927 -0.259037 -0.742848" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112312 0.0439252 0.001" pos="0.0438017 -0.388237 0.648379" quat="0.943454 0.0153129 -0.156136 0.292031" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.058004 0.0178474 0.001" pos="0.158746 -0.466193 0.678059" quat="0.736097 0.236981 0.038518 0.632864" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0630166 0.0199356 0.001" pos="0.310745 -0.65594 0.489824" quat="0.831623 0.245241 0.0300826 -0.497348" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.10962 0.0490195 0.001" pos="-0.0981059 -0.634437 0.686724" quat="0.568552 0.0902517 -0.265411 -0.773408" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0943191 0.0306128 0.001" pos="0.158209 -0.801045 0.572798" quat="0.451981 0.033708 -0.113233 -0.884169" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.102368 0.0313991 0.001" pos="-0.275087 -0.343076 0.647103" quat="0.169773 -0.289684 -0.429014 0.838575" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.111467 0.0350531 0.001" pos="-0.194607 -0.505108 0.653799" quat="0.0881081 0.0605941 -0.211916 -0.97142" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0555805 0.0208327 0.001" pos="-0.0545095 -0.692468 0.676472" quat="0.626543 0.418678 -0.194613 0.627916" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0418318 0.015 0.001" pos="0.145306 -0.529003 0.766424" quat="0.0927074 -0.323719 0.419402 -0.843038" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0560486 0.0171379 0.001" pos="0.15633 -0.602383 0.646302" quat="0.781322 -0.144925 0.015101 -0.606881" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0569397 0.0210637 0.001" pos="0.328343 -0.587393 0.494907" quat="0.92856 0.0757764 0.234945 0.277192" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0880489 0.0380461 0.001" pos="0.272707 -0.549936 0.632993" quat="0.957857 -0.0564281 0.0275926 -0.280295" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0430446 0.0178419 0.001" pos="0.0875263 -0.820027 0.491947" quat="0.653358 0.259475 0.117401 -0.701436" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.109461 0.0331352 0.001" pos="0.293443 -0.440256 0.761795" quat="0.788755 0.544468 0.0776347 0.274579" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0518513 0.0228403 0.001" pos="-0.0873801 -0.38052 0.560257" quat="0.297482 -0.16851 -0.19992 0.918227" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.103755 0.0465344 0.001" pos="0.299107 -0.710294 0.481699" quat="0.947637 0.153137 0.191108 -0.204964" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0880626 0.0346136 0.001" pos="-0.156481 -0.634669 0.588654" quat="0.327177 0.024409 -0.0583052 0.942847" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0825857 0.0250366 0.001" pos="0.321167 -0.534891 0.445755" quat="0.808319 0.243783 0.490008 0.216986" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.114693 0.0494968 0.001" pos="-0.18885 -0.486034 0.620547" quat="-0.0391859 -0.0965418 -0.465458 0.878916" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.123887 0.0467997 0.001" pos="0.260035 -0.62094 0.712174" quat="0.859724 0.125324 0.0438876 -0.493196" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.119177 0.05 0.001" pos="-0.0981233 -0.880123 0.524806" quat="0.625062 0.235848 0.0496246 -0.742436" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0904823 0.0395789 0.001" pos="0.14794 -0.541613 0.807824" quat="0.287571 -0.215929 -0.202213 -0.910927" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0731647 0.0233909 0.001" pos="0.20094 -0.7748 0.515729" quat="0.61229 0.235406 0.0637328 -0.752079" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0529716 0.0201679 0.001" pos="-0.12464 -0.515614 0.663251" quat="0.0330068 -0.0379219 0.220777 0.974028" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0549256 0.0220035 0.001" pos="0.203579 -0.716213 0.645065" quat="0.30427 -0.349487 -0.0604015 -0.884098" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.115843 0.05 0.001" pos="0.262724 -0.699361 0.599055" quat="0.755209 -0.297229 -0.199584 -0.549072" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0895157 0.0395817 0.001" pos="-0.0367571 -0.825595 0.519508" quat="0.788905 -0.219767 0.294845 -0.492339" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0782883 0.0294133 0.001" pos="-0.125686 -0.543126 0.707191" quat="0.307832 -0.341171 0.224271 -0.859386" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0899888 0.0356549 0.001" pos="0.174596 -0.756157 0.594768" quat="0.555446 -0.0569711 -0.26092 -0.787499" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.100939 0.0434893 0.001" pos="0.339867 -0.701947 0.604457" quat="0.982131 -0.112213 -0.12505 0.0847901" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0800421 0.025409 0.001" pos="0.0530022 -0.403622 0.586119" quat="0.931006 0.327 -0.0407147 0.156977" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.093355 0.0306055 0.001" pos="0.279704 -0.716276 0.562356" quat="0.772807 0.128374 -0.334638 -0.523743" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0918759 0.0287104 0.001" pos="0.21106 -0.454514 0.661656" quat="0.713964 0.560439 0.212847 0.361747" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0899124 0.0380992 0.001" pos="0.162972 -0.720692 0.558873" quat="0.952943 0.0904357 -0.210137 0.198906" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0537261 0.0210917 0.001" pos="0.273321 -0.764852 0.542039" quat="0.90002 -0.0259698 0.317898 -0.297036" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0761868 0.027213 0.001" pos="-0.102998 -0.813417 0.629682" quat="0.705539 -0.360976 -0.0203466 -0.609505" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0830752 0.0270303 0.001" pos="-0.151435 -0.772568 0.611887" quat="0.230676 -0.000179379 -0.0655472 -0.97082" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0928306 0.0412466 0.001" pos="0.18923 -0.593078 0.742505" quat="0.545131 -0.306313 0.187404 -0.757551" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.123326 0.05 0.001" pos="-0.194772 -0.28002 0.706499" quat="0.461161 0.376453 0.259636 0.760396" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.079764 0.0313551 0.001" pos="0.287286 -0.399842 0.667909" quat="0.881693 -0.129719 0.0568733 0.450062" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0738236 0.0293577 0.001" pos="-0.20574 -0.697561 0.577711" quat="0.162319 -0.163717 -0.513606 0.826474" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0945513 0.0358712 0.001" pos="0.315032 -0.446321 0.623047" quat="0.889818 -0.298926 0.259254 0.227278" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0626992 0.0265845 0.001" pos="0.297326 -0.635187 0.576642" quat="0.96239 0.0146176 0.0300475 0.269609" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0996136 0.0324445 0.001" pos="0.192754 -0.769866 0.652113" quat="0.453597 -0.268541 -0.00212644 -0.849783" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0495871 0.0160375 0.001" pos="0.126771 -0.783987 0.475058" quat="0.91499 -0.0531151 0.373293 -0.14361" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0567563 0.0212819 0.001" pos="0.229598 -0.789217 0.544621" quat="0.701089 -0.037347 0.386528 -0.598059" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.117554 0.0442133 0.001" pos="0.0678704 -0.809918 0.643953" quat="0.405458 -0.520346 -0.24244 -0.711383" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.094078 0.0318179 0.001" pos="-0.182924 -0.660408 0.615129" quat="0.351081 0.0805442 -0.370508 0.856142" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0701414 0.0312072 0.001" pos="0.242168 -0.397834 0.709673" quat="0.80031 0.100317 -0.155071 0.570433" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0924393 0.0330126 0.001" pos="-0.0231271 -0.40154 0.685674" quat="0.516722 0.535733 -0.425378 0.514823" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0904113 0.0287296 0.001" pos="0.28397 -0.409197 0.771624" quat="0.867466 0.14768 -0.0151984 0.474828" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0527338 0.0185116 0.001" pos="-0.20602 -0.344055 0.702383" quat="0.5705 -0.0635843 -0.299 0.76229" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.115721 0.0366045 0.001" pos="-0.128634 -0.291195 0.691864" quat="0.035225 0.334005 0.129197 0.93301" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0973984 0.0307704 0.001" pos="-0.172769 -0.759146 0.493729" quat="0.26276 0.34234 0.165805 -0.886718" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.069312 0.0232408 0.001" pos="-0.0579269 -0.266258 0.704963" quat="0.158687 0.572189 -0.0880343 0.799792" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0579707 0.0206363 0.001" pos="0.297421 -0.533277 0.48824" quat="0.858111 0.0197965 0.206824 0.469551" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.11857 0.0400262 0.001" pos="0.354623 -0.69423 0.546518" quat="0.79892 0.400108 -0.317336 -0.317707" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0823298 0.0331704 0.001" pos="-0.138663 -0.792587 0.61856" quat="0.509266 0.103295 -0.0953693 -0.849048" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.1046 0.0411832 0.001" pos="0.176444 -0.424181 0.660928" quat="0.812451 -0.0316931 -0.147933 0.563059" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.103999 0.0390474 0.001" pos="0.299511 -0.696557 0.434683" quat="0.796497 0.088265 0.413389 -0.432331" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0461538 0.0206876 0.001" pos="0.287679 -0.643005 0.51764" quat="0.858395 -0.214788 0.0692946 -0.460675" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0425203 0.0188062 0.001" pos="-0.0973694 -0.475177 0.67955" quat="0.399684 0.120121 0.226132 0.880164" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0508744 0.0156053 0.001" pos="-0.0226379 -0.439956 0.644712" quat="0.814601 -0.267035 -0.26467 0.441664" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0585214 0.0225944 0.001" pos="-0.108263 -0.796395 0.484565" quat="0.685279 -0.044635 0.440021 -0.578603" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0681987 0.0220408 0.001" pos="0.282432 -0.443003 0.634805" quat="0.929269 0.0993566 0.317411 0.160744" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0977516 0.0294394 0.001" pos="-0.225767 -0.683202 0.584063" quat="0.2231 0.0969407 0.434067 0.867419" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0699665 0.0246836 0.001" pos="-0.110167 -0.387764 0.721689" quat="0.773575 0.22331 -0.533493 0.259035" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0413726 0.015 0.001" pos="0.195282 -0.523677 0.643335" quat="0.994837 0.00608555 0.00940281 0.100864" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0681606 0.0236329 0.001" pos="0.183779 -0.425559 0.596224" quat="0.673154 -0.367666 -0.138245 0.626557" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0416841 0.0184492 0.001" pos="0.282761 -0.612117 0.465099" quat="0.825705 0.165475 0.449966 -0.297255" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.122252 -0.321362 0.3" quat="0.975723 0 0 -0.21901" material="board"/>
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
    <body name="avocado" pos="-0.0122517 -0.361362 0.550839" quat="0.993982 -0.0909134 -0.0611114 0">
      <geom name="avocado_body" type="ellipsoid" size="0.017767 0.017767 0.0160723" pos="0 0 -0.0058066" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0117114 0.0117114 0.0142428" pos="0 0 0.00763608" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0198789 0.00173064 -0.00186415 0.0405955" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00173064 -0.00186415 0.0405955 0.00692256 -0.00745659 0.0613122" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00692256 -0.00745659 0.0613122 0.0155758 -0.0167773 0.0820288" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0463597 0.032325 0.595568" xyaxes="-0.996268 -0.0863141 0 0.00970798 -0.112053 0.993655" fovy="69.4"/>
  </worldbody>
</mujoco>
