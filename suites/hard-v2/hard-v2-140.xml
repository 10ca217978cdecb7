<mujoco model="hard-v2-140">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.335154" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.335154 0.0257764 -0.42773 0.478657" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="0.0257764 -0.42773 0.478657 -0.0218087 -0.358813 0.549648" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0218087 -0.358813 0.549648 -0.0602528 -0.300014 0.5638" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0218087 -0.358813 0.549648 -0.0435201 -0.276699 0.564755" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0218087 -0.358813 0.549648 -0.0434238 -0.335448 0.613026" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="0.0257764 -0.42773 0.478657 0.098408 -0.393833 0.55355" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="0.098408 -0.393833 0.55355 0.158745 -0.370728 0.573067" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="0.098408 -0.393833 0.55355 0.125738 -0.384269 0.620285" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="0.098408 -0.393833 0.55355 0.136196 -0.339978 0.568976" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.0257764 -0.42773 0.478657 0.0730516 -0.389763 0.577648" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.0730516 -0.389763 0.577648 0.0902485 -0.370508 0.658989" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.0730516 -0.389763 0.577648 0.0760681 -0.34853 0.64566" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.0730516 -0.389763 0.577648 0.119076 -0.324544 0.61029" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.335154 -0.0962805 -0.509404 0.58262" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0962805 -0.509404 0.58262 -0.0871898 -0.479054 0.759235" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0871898 -0.479054 0.759235 -0.0703835 -0.41533 0.846121" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0871898 -0.479054 0.759235 -0.0716339 -0.426098 0.857312" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0962805 -0.509404 0.58262 -0.187688 -0.411852 0.731349" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.187688 -0.411852 0.731349 -0.292283 -0.389867 0.811485" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="-0.187688 -0.411852 0.731349 -0.193779 -0.354279 0.838272" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.187688 -0.411852 0.731349 -0.192106 -0.326636 0.85829" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.012" fromto="0.01 -0.5 0.335154 0.00481902 -0.591724 0.481352" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00848528" fromto="0.00481902 -0.591724 0.481352 -0.01442 -0.619915 0.590466" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="-0.01442 -0.619915 0.590466 -0.0424645 -0.682794 0.650372" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.01442 -0.619915 0.590466 -0.054499 -0.671633 0.645698" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.01442 -0.619915 0.590466 -9.63545e-05 -0.641819 0.6585" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00848528" fromto="0.00481902 -0.591724 0.481352 -0.0178974 -0.714558 0.52137" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.006" fromto="-0.0178974 -0.714558 0.52137 -0.0102508 -0.785772 0.575944" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="-0.0178974 -0.714558 0.52137 -0.0529261 -0.786325 0.58245" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.335154 0.0731521 -0.551703 0.466505" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0731521 -0.551703 0.466505 0.131447 -0.506803 0.551747" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.006" fromto="0.131447 -0.506803 0.551747 0.153391 -0.442702 0.587831" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.131447 -0.506803 0.551747 0.183147 -0.454074 0.584212" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00848528" fromto="0.0731521 -0.551703 0.466505 0.126431 -0.624929 0.521201" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.126431 -0.624929 0.521201 0.198471 -0.641245 0.550103" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.126431 -0.624929 0.521201 0.138602 -0.689122 0.536556" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.126431 -0.624929 0.521201 0.188109 -0.677391 0.514908" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.003" fromto="0.0756034 -0.354883 0.635181 0.00975026 -0.344628 0.631885" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0885515 0.0276291 0.001" pos="0.222623 -0.443233 0.591438" quat="0.926368 -0.0463948 -0.0957744 -0.361272" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.103319 0.0443558 0.001" pos="-0.013682 -0.753991 0.635935" quat="0.631422 0.243775 -0.235119 -0.697567" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0955173 0.034742 0.001" pos="0.0717026 -0.849628 0.538259" quat="0.904503 0.229448 0.100971 -0.345012" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.106224 0.0347091 0.001" pos="-0.0864542 -0.226719 0.585639" quat="0.562207 0.0105345 0.18303 0.806419" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0909868 0.0357432 0.001" pos="0.255254 -0.440067 0.616194" quat="0.972056 0.190628 -0.130868 0.0405174" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.104749 0.0334707 0.001" pos="0.0110632 -0.286028 0.659364" quat="0.423844 -0.112573 -0.46416 0.769571" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0874653 0.027303 0.001" pos="-0.290717 -0.307855 0.878839" quat="0.082303 0.109696 0.0957341 0.985915" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0521172 0.0206946 0.001" pos="0.124116 -0.302667 0.636033" quat="0.917195 0.129209 0.128121 0.354462" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.08029 0.0328979 0.001" pos="-0.0558174 -0.467328 0.923802" quat="0.745341 -0.149704 -0.466571 -0.452069" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0731278 0.0281118 0.001" pos="-0.245872 -0.397246 0.864603" quat="0.186941 -0.386951 0.0889999 -0.898555" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0686383 0.0279199 0.001" pos="-0.126626 -0.78769 0.552519" quat="0.13612 0.0441954 0.54827 -0.823965" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.096386 0.0349774 0.001" pos="-0.276409 -0.400781 0.920234" quat="0.656843 -0.364334 -0.543972 -0.37405" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.110528 0.0449804 0.001" pos="0.0904704 -0.720036 0.630525" quat="0.785561 -0.505009 0.242102 -0.263146" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.117861 0.0496613 0.001" pos="0.218694 -0.30772 0.469953" quat="0.875239 -0.210771 0.370869 0.22801" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0660586 0.022272 0.001" pos="-0.229804 -0.374707 0.905328" quat="0.397253 -0.327083 -0.248027 -0.820786" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0622368 0.0187093 0.001" pos="-0.0264518 -0.232081 0.549373" quat="0.678749 0.50805 0.399015 0.349246" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.107725 0.0484496 0.001" pos="0.0255815 -0.872367 0.565507" quat="0.889727 0.0471102 0.00254672 -0.454049" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0758619 0.0327346 0.001" pos="-0.105931 -0.840445 0.532276" quat="0.391063 0.235354 0.181841 -0.870983" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0757501 0.0316675 0.001" pos="-0.266217 -0.38596 0.882821" quat="0.164181 -0.271912 0.0710024 -0.945551" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.113012 0.0360069 0.001" pos="-0.343027 -0.496909 0.79077" quat="0.44041 -0.00767153 0.0118587 -0.897686" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0533831 0.0221618 0.001" pos="-0.0755996 -0.709761 0.596677" quat="0.377772 0.375566 -0.11129 -0.83896" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0738591 0.0222544 0.001" pos="-0.071324 -0.688359 0.684124" quat="0.297442 -0.103626 -0.158738 -0.935731" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.116932 0.0475446 0.001" pos="-0.368237 -0.497352 0.820652" quat="0.447682 -0.108287 0.134612 -0.877345" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.068227 0.0207527 0.001" pos="0.210818 -0.688387 0.617571" quat="0.666914 -0.35972 -0.293361 -0.582895" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.12495 0.0496575 0.001" pos="0.177281 -0.344794 0.503773" quat="0.714132 0.00793425 0.381682 0.586746" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.10361 0.0339992 0.001" pos="0.184841 -0.712855 0.438962" quat="0.57636 0.62412 0.092831 -0.519294" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0838272 0.0345665 0.001" pos="0.181756 -0.315972 0.582682" quat="0.901688 0.15577 0.130954 0.381505" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0747613 0.0263287 0.001" pos="0.081163 -0.282745 0.6721" quat="0.571093 0.025626 -0.626276 0.53007" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0615645 0.023289 0.001" pos="-0.256738 -0.38217 0.82855" quat="0.177703 -0.177668 -0.430672 -0.86682" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.11321 0.0350283 0.001" pos="-0.0809164 -0.595441 0.716093" quat="0.260388 0.458188 -0.0905361 0.845024" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0702395 0.0296545 0.001" pos="-0.0652632 -0.842624 0.547493" quat="0.359488 0.223704 -0.132532 -0.896192" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0968851 0.0398188 0.001" pos="0.0918432 -0.240908 0.542654" quat="0.54851 -0.0453461 0.145657 0.82211" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0509798 0.0227681 0.001" pos="-0.0814239 -0.625368 0.673078" quat="0.45119 0.0623488 -0.645454 0.613131" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.108764 0.0423487 0.001" pos="0.166813 -0.262336 0.528704" quat="0.772599 -0.0593319 0.156545 0.612425" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.073345 0.0269859 0.001" pos="0.00773141 -0.217499 0.524482" quat="0.751595 -0.473465 0.0131312 0.45909" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.102794 0.0453135 0.001" pos="-0.170537 -0.782612 0.587865" quat="0.024185 0.0138733 -0.433823 0.900567" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0764787 0.0239902 0.001" pos="-0.0917217 -0.822115 0.591295" quat="0.230312 0.0538798 -0.584517 -0.77614" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.108873 0.0336477 0.001" pos="0.236425 -0.325252 0.570628" quat="0.985707 0.0452882 0.161939 -0.0103388" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.124419 0.0492277 0.001" pos="-0.0735397 -0.259158 0.8502" quat="0.953409 0.122642 0.0298938 0.274" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.121171 0.05 0.001" pos="-0.320503 -0.314479 0.838739" quat="0.126632 0.0878325 0.155036 0.975814" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0508947 0.0221318 0.001" pos="0.251804 -0.664295 0.525567" quat="0.930097 -0.343838 -0.111252 0.0657113" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0864373 0.0373659 0.001" pos="-0.119033 -0.369444 0.903826" quat="0.89375 -0.241213 -0.28846 -0.244578" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.115917 0.0382841 0.001" pos="-0.0299606 -0.219803 0.67329" quat="0.684076 0.267558 -0.405639 0.543976" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0830026 0.0268435 0.001" pos="-0.0812353 -0.464136 0.930411" quat="0.5831 -0.323465 -0.382812 -0.63939" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0867911 0.032106 0.001" pos="0.0722617 -0.785136 0.635548" quat="0.92493 -0.223178 -0.299897 -0.0689831" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0495132 0.0155454 0.001" pos="0.148392 -0.407576 0.59449" quat="0.553254 0.0857199 -0.110736 0.821158" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0854741 0.0361438 0.001" pos="0.222724 -0.408709 0.610719" quat="0.904635 0.405309 -0.00633945 -0.131603" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0932998 0.0286995 0.001" pos="-0.310955 -0.286807 0.803918" quat="0.595647 -0.141133 -0.174368 0.771286" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0869885 0.0265661 0.001" pos="-0.0587817 -0.74224 0.574255" quat="0.515862 0.323477 0.0222105 -0.792941" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0981113 0.0437993 0.001" pos="-0.129027 -0.51479 0.885971" quat="0.258305 -0.46659 0.0968505 -0.840353" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.100543 0.0449281 0.001" pos="0.0288784 -0.862638 0.611341" quat="0.870249 0.310912 -0.247627 -0.291001" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.124299 0.05 0.001" pos="0.193783 -0.404047 0.669758" quat="0.963512 -0.0245355 -0.237172 -0.121621" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0559729 0.0225286 0.001" pos="0.178297 -0.366076 0.509691" quat="0.888102 -0.0282931 0.443742 0.116483" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0944867 0.0288644 0.001" pos="-0.0992921 -0.669736 0.682513" quat="0.211678 -0.138753 -0.297505 -0.92056" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0826874 0.0334815 0.001" pos="0.0101798 -0.248437 0.620221" quat="0.846997 -0.11407 -0.413904 0.313476" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0761904 0.032782 0.001" pos="-0.265948 -0.315523 0.839209" quat="0.463091 0.552295 0.240464 0.650149" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0439654 0.0168144 0.001" pos="0.170961 -0.413947 0.542521" quat="0.704727 -0.42288 0.154357 0.548367" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0497954 0.0171071 0.001" pos="-0.253544 -0.309889 0.863278" quat="0.158065 0.0121184 -0.313013 0.936425" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0655269 0.0284015 0.001" pos="0.000956409 -0.336585 0.627599" quat="0.192883 0.0680611 -0.0333932 0.978289" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0839336 0.0287978 0.001" pos="0.13059 -0.284752 0.59939" quat="0.881916 -0.0584354 0.0904933 0.458935" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.111095 0.0458999 0.001" pos="-0.155371 -0.71791 0.585837" quat="0.200545 0.244535 0.0272985 -0.948282" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0786533 0.0318536 0.001" pos="-0.0036538 -0.451869 0.900738" quat="0.92371 -0.0549543 -0.302042 -0.229154" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0749331 0.0237651 0.001" pos="-0.147208 -0.372722 0.859703" quat="0.240562 0.134592 0.1506 0.949386" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0964096 0.0331539 0.001" pos="-0.119538 -0.500804 0.913962" quat="0.373128 -0.405166 -0.0909341 -0.829667" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.100843 0.0447209 0.001" pos="-0.0827309 -0.333584 0.869684" quat="0.983373 -0.0299028 -0.173122 0.0459478" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.10042 0.04343 0.001" pos="0.106703 -0.274106 0.625746" quat="0.657772 -0.121837 -0.275128 0.690504" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0483718 0.0200851 0.001" pos="-0.112962 -0.655673 0.637905" quat="0.0880566 -0.0082288 0.122145 0.988564" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0865725 0.0343174 0.001" pos="-0.00197741 -0.554406 0.703336" quat="0.70157 0.11287 -0.309035 0.632106" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0548378 0.0222438 0.001" pos="-0.120362 -0.367994 0.842042" quat="0.381901 0.000985678 0.0292238 0.923741" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.117316 0.0403379 0.001" pos="-0.0370222 -0.202797 0.455193" quat="0.573695 -0.442073 0.217451 0.65434" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.12452 0.05 0.001" pos="0.290379 -0.645592 0.425761" quat="0.929692 -0.056596 0.335104 0.142039" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.101516 0.0311642 0.001" pos="-0.132739 -0.655965 0.564269" quat="0.053931 0.200452 -0.186184 -0.960337" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.120355 0.05 0.001" pos="0.0136602 -0.893266 0.49724" quat="0.69787 0.318285 0.130041 -0.628301" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.101406 0.045496 0.001" pos="0.154041 -0.73397 0.432772" quat="0.684522 0.00562622 0.528398 -0.502189" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0800244 0.0316778 0.001" pos="-0.26424 -0.355231 0.913141" quat="0.134356 -0.31999 0.0777959 -0.934614" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0636038 0.0272731 0.001" pos="0.169161 -0.334437 0.670058" quat="0.824835 0.371808 -0.411663 0.109269" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0980093 0.0434026 0.001" pos="0.236645 -0.497631 0.660796" quat="0.837291 -0.315036 -0.345961 -0.282858" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0628544 0.0214756 0.001" pos="0.00584137 -0.826648 0.606615" quat="0.862797 0.341087 -0.300826 -0.220781" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.102701 0.036236 0.001" pos="0.185777 -0.377511 0.677061" quat="0.815775 -0.139894 -0.552725 -0.0971399" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0779226 0.0294485 0.001" pos="0.144523 -0.317579 0.699389" quat="0.785815 0.139366 -0.58329 0.151142" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.102114 0.0389814 0.001" pos="0.00123109 -0.758672 0.6508" quat="0.637371 0.315317 -0.269648 -0.649325" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.10648 0.0471793 0.001" pos="0.265396 -0.422402 0.500903" quat="0.91554 -0.0438955 0.365663 0.161709" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.116643 0.0482142 0.001" pos="0.0797508 -0.744148 0.442994" quat="0.510166 0.19115 0.363064 -0.755895" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0730652 0.0231132 0.001" pos="-0.0846798 -0.81902 0.55889" quat="0.277754 0.100951 -0.242104 -0.924147" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.102771 0.0348882 0.001" pos="0.0402113 -0.392148 0.829632" quat="0.965023 -0.221083 -0.0163848 0.139942" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.115712 0.0416114 0.001" pos="0.138776 -0.735832 0.652463" quat="0.708862 -0.0698618 -0.601788 -0.361226" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.100713 0.045149 0.001" pos="-0.10012 -0.472961 0.938502" quat="0.331984 -0.516507 -0.0637922 -0.786726" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0552922 0.0180655 0.001" pos="-0.0121428 -0.692514 0.694892" quat="0.874204 0.138732 -0.448197 -0.12506" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0547635 0.0181825 0.001" pos="0.0906042 -0.684097 0.568516" quat="0.410134 -0.217009 -0.299899 -0.833521" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0466469 0.0203007 0.001" pos="0.00158685 -0.246708 0.547383" quat="0.870172 -0.284762 0.0083109 0.402047" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0658786 0.0238564 0.001" pos="0.190509 -0.743354 0.549799" quat="0.747141 -0.0709384 -0.223027 -0.622098" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0712339 0.0284705 0.001" pos="0.19427 -0.417791 0.519453" quat="0.829187 0.434067 0.139248 -0.323487" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0601218 0.0243818 0.001" pos="0.162392 -0.66576 0.596089" quat="0.653095 -0.390199 -0.331052 -0.558226" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.11099 0.0372772 0.001" pos="0.0623026 -0.375465 0.642242" quat="0.372143 -0.0313339 -0.640954 0.670602" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0732034 0.024973 0.001" pos="-0.106691 -0.811861 0.522886" quat="0.152184 0.348883 -0.33448 -0.862116" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0819019 0.0296482 0.001" pos="0.0350819 -0.77214 0.660496" quat="0.856577 0.0136335 -0.507891 0.0902014" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.103696 0.0402098 0.001" pos="-0.262785 -0.286382 0.772371" quat="0.440447 -0.0660907 0.05977 0.893345" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0927625 0.0346597 0.001" pos="-0.156687 -0.369362 0.809875" quat="0.354165 -0.0859385 -0.229506 0.902501" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0581604 0.0229839 0.001" pos="-0.124411 -0.344673 0.830584" quat="0.978874 0.0831375 -0.0935545 0.161685" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0822048 0.0325611 0.001" pos="0.110234 -0.736115 0.461408" quat="0.541076 0.27177 0.318919 -0.729156" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0776075 0.0266713 0.001" pos="0.186604 -0.739327 0.562495" quat="0.697103 -0.333852 -0.0502005 -0.632511" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0695401 0.024365 0.001" pos="-0.124806 -0.306091 0.840124" quat="0.950919 0.0569434 -0.00139583 0.304152" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0856553 0.0308717 0.001" pos="-0.106284 -0.456539 0.930646" quat="-0.0496472 -0.564978 0.424344 -0.70588" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.113001 0.0434974 0.001" pos="0.0190368 -0.500405 0.890879" quat="0.895147 -0.265603 -0.17877 -0.310176" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0839993 0.0268276 0.001" pos="0.0738264 -0.753416 0.498198" quat="0.352401 0.220599 -0.0194595 -0.909269" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.10725 0.0356865 0.001" pos="0.188069 -0.716956 0.406198" quat="0.716757 -0.206076 0.658094 -0.103457" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.1177 0.0436801 0.001" pos="-0.085013 -0.404529 0.87814" quat="0.908171 0.279929 -0.308111 -0.0439676" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0829277 0.0347764 0.001" pos="0.228874 -0.410028 0.519335" quat="0.760946 0.542683 0.113647 -0.336959" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0690787 0.0295516 0.001" pos="0.21844 -0.425668 0.595143" quat="0.92408 0.0327032 -0.154387 -0.348096" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0637621 0.0215741 0.001" pos="0.219674 -0.466925 0.652798" quat="0.853694 -0.0555909 -0.50167 -0.12823" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0930221 0.0371604 0.001" pos="0.178745 -0.308924 0.65232" quat="0.919798 0.252177 0.110243 0.279687" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0742123 0.0301722 0.001" pos="0.0863263 -0.68767 0.467629" quat="0.421818 0.301843 0.125113 -0.845758" material="leaf"/>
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
    <body name="avocado" pos="0.0354675 -0.346623 0.546454" quat="0.994313 0.0585924 -0.0889357 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0203296 0.0203296 0.0178074" pos="0 0 -0.00724206" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0127814 0.0127814 0.0155256" pos="0 0 0.0095238" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0230494 -0.00113575 0.00135597 0.0446362" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00113575 0.00135597 0.0446362 -0.00454299 0.00542387 0.066223" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00454299 0.00542387 0.066223 -0.0102217 0.0122037 0.0878098" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.0374194 0.0418772 0.538209" xyaxes="-0.999614 -0.0277731 0 -0.000382626 0.0137715 0.999905" fovy="69.4"/>
  </worldbody>
</mujoco>
