<mujoco model="hard-v2-215">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.338888" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.338888 0.0294934 -0.402662 0.606683" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0294934 -0.402662 0.606683 -0.0554163 -0.324089 0.786323" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="-0.0554163 -0.324089 0.786323 -0.052817 -0.310094 0.811167" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="-0.0554163 -0.324089 0.786323 -0.0562329 -0.313118 0.816699" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="-0.0554163 -0.324089 0.786323 -0.0568168 -0.30812 0.806235" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0294934 -0.402662 0.606683 -0.0055559 -0.370909 0.776638" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="-0.0055559 -0.370909 0.776638 -0.00840562 -0.317197 0.83027" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.0055559 -0.370909 0.776638 -0.037817 -0.374853 0.896575" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.338888 -0.0612971 -0.529242 0.544278" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0612971 -0.529242 0.544278 -0.162298 -0.452922 0.642695" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.162298 -0.452922 0.642695 -0.204362 -0.366826 0.687877" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.162298 -0.452922 0.642695 -0.215153 -0.425783 0.749776" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00848528" fromto="-0.0612971 -0.529242 0.544278 -0.142922 -0.568494 0.664738" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.006" fromto="-0.142922 -0.568494 0.664738 -0.171272 -0.577963 0.760551" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="-0.142922 -0.568494 0.664738 -0.177199 -0.556237 0.747757" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.012" fromto="0.01 -0.5 0.338888 -0.00685549 -0.582293 0.504131" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="-0.00685549 -0.582293 0.504131 -0.0820233 -0.65839 0.586621" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0820233 -0.65839 0.586621 -0.119719 -0.751714 0.623941" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.0820233 -0.65839 0.586621 -0.115377 -0.68204 0.658597" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.00685549 -0.582293 0.504131 -0.107431 -0.587136 0.609622" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.107431 -0.587136 0.609622 -0.159177 -0.556008 0.706161" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.107431 -0.587136 0.609622 -0.144535 -0.620208 0.708469" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.107431 -0.587136 0.609622 -0.204113 -0.560842 0.663197" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.00685549 -0.582293 0.504131 -0.0876198 -0.634949 0.577102" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.0876198 -0.634949 0.577102 -0.159563 -0.669983 0.605681" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.0876198 -0.634949 0.577102 -0.147694 -0.701656 0.602406" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.012" fromto="0.01 -0.5 0.338888 0.0638288 -0.642396 0.613018" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.0638288 -0.642396 0.613018 0.0217797 -0.74015 0.829117" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0217797 -0.74015 0.829117 -0.0472571 -0.735998 0.964056" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0217797 -0.74015 0.829117 -0.0295081 -0.836301 0.940514" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00489898" fromto="0.0217797 -0.74015 0.829117 0.0101983 -0.735756 0.987271" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.0638288 -0.642396 0.613018 0.192173 -0.736342 0.766229" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.192173 -0.736342 0.766229 0.306347 -0.754466 0.85281" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.192173 -0.736342 0.766229 0.279649 -0.7203 0.903979" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="0.192173 -0.736342 0.766229 0.235517 -0.734321 0.919609" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.012" fromto="0.01 -0.5 0.338888 0.0752112 -0.522517 0.511857" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00848528" fromto="0.0752112 -0.522517 0.511857 0.133043 -0.422409 0.603767" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.006" fromto="0.133043 -0.422409 0.603767 0.201156 -0.349054 0.629522" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.006" fromto="0.133043 -0.422409 0.603767 0.185411 -0.318617 0.623751" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00848528" fromto="0.0752112 -0.522517 0.511857 0.125057 -0.432997 0.606741" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.006" fromto="0.125057 -0.432997 0.606741 0.151084 -0.409369 0.696499" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.006" fromto="0.125057 -0.432997 0.606741 0.191588 -0.372503 0.648985" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.003" fromto="0.0109191 -0.385835 0.696751 0.0260726 -0.391797 0.70099" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0879772 0.0301557 0.001" pos="0.272287 -0.305809 0.677536" quat="0.958236 -0.0600352 -0.275517 0.0476369" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.112181 0.0491574 0.001" pos="-0.284106 -0.490528 0.727061" quat="0.251473 -0.128321 -0.159182 0.946021" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.101784 0.0346419 0.001" pos="0.217429 -0.621631 0.882284" quat="0.639386 -0.0521467 -0.348659 0.683303" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.113102 0.0365365 0.001" pos="-0.186097 -0.451362 0.704328" quat="0.416263 0.551998 0.338123 0.638511" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.120728 0.0369451 0.001" pos="-0.0305611 -0.838177 0.672933" quat="0.894449 -0.149341 -0.142286 -0.396753" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0403556 0.0159525 0.001" pos="-0.19243 -0.514776 0.641672" quat="0.589173 -0.162187 -0.104294 0.784661" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0898789 0.0367108 0.001" pos="0.0648913 -0.426316 0.749364" quat="0.0173283 -0.317307 0.169625 -0.932868" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.104267 0.03846 0.001" pos="-0.318779 -0.4392 0.700542" quat="0.042844 0.0871168 0.167745 -0.981039" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0711445 0.0273742 0.001" pos="-0.163853 -0.698622 0.685379" quat="0.601445 0.0531856 0.0492232 -0.795621" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.1094 0.0400986 0.001" pos="-0.300404 -0.514176 0.769627" quat="0.39586 0.0253846 -0.258051 -0.880943" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0845517 0.0273526 0.001" pos="-0.0508177 -0.810342 0.652749" quat="0.87488 0.24876 -0.275165 -0.311428" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0409878 0.0154831 0.001" pos="0.245379 -0.754384 0.924994" quat="0.491994 -0.250488 -0.351261 -0.756184" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0657798 0.0289489 0.001" pos="0.246239 -0.392618 0.600518" quat="0.935661 -0.253898 0.243044 0.0316719" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0930869 0.0348563 0.001" pos="0.137339 -0.234969 0.672484" quat="0.522437 -0.0684063 -0.519573 0.672625" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.115651 0.0351664 0.001" pos="-0.0793051 -0.548307 0.790821" quat="0.764882 0.386363 -0.233172 0.459685" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.116693 0.0382842 0.001" pos="0.0538314 -0.714552 1.03616" quat="0.884538 0.245164 -0.347729 0.191237" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0441278 0.0159032 0.001" pos="0.271526 -0.750625 0.84351" quat="0.900945 0.413585 -0.042839 -0.124137" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0755478 0.029445 0.001" pos="-0.274361 -0.593059 0.616015" quat="0.141624 0.303376 -0.152312 -0.929896" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.121782 0.0453654 0.001" pos="0.372766 -0.689747 0.760706" quat="0.901229 0.287275 0.291273 0.142896" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0708862 0.0248605 0.001" pos="-0.105599 -0.496638 0.724273" quat="0.865566 -0.107667 -0.281721 0.399795" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.119139 0.0401674 0.001" pos="-0.101914 -0.82773 0.604099" quat="0.813093 -0.0975955 0.0607356 -0.570672" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.120878 0.05 0.001" pos="0.0958291 -0.263768 0.56033" quat="0.433003 -0.286315 -0.108933 0.847742" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0605717 0.0182062 0.001" pos="0.0129971 -0.808759 0.994624" quat="0.670215 0.250623 -0.415403 -0.561641" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0405923 0.0154422 0.001" pos="0.210701 -0.308157 0.667447" quat="0.868418 -0.0297158 -0.469982 0.155187" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0662274 0.0211129 0.001" pos="-0.22482 -0.627472 0.698494" quat="0.0567981 0.0507677 0.209784 -0.974775" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0761937 0.0327482 0.001" pos="0.0924287 -0.449742 0.753472" quat="0.165643 -0.388543 0.192064 -0.885837" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0956905 0.0397817 0.001" pos="-0.0221245 -0.638836 1.01075" quat="0.78126 0.0562087 -0.228379 0.578201" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.123513 0.0400874 0.001" pos="-0.102143 -0.809919 0.987411" quat="0.292582 0.0420515 -0.454031 -0.840525" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0752133 0.0316095 0.001" pos="-0.0520693 -0.22303 0.787552" quat="0.689866 -0.168016 0.018285 0.703933" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0630477 0.0275083 0.001" pos="-0.0942563 -0.357826 0.820188" quat="0.0689828 0.063789 0.732623 0.674118" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.103209 0.0310067 0.001" pos="0.308273 -0.761541 0.714048" quat="0.934507 -0.142158 0.322716 -0.0483941" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.123167 0.0377574 0.001" pos="-0.127921 -0.70419 0.762351" quat="0.759163 -0.213172 0.00781229 -0.614953" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0464037 0.0197737 0.001" pos="-0.075277 -0.628513 0.675587" quat="0.933968 0.0689987 -0.263513 -0.231307" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.070217 0.0293739 0.001" pos="0.194704 -0.799705 0.955959" quat="0.4961 -0.1201 -0.229265 -0.828793" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0414953 0.0163615 0.001" pos="0.225691 -0.332925 0.582885" quat="0.846656 -0.158694 0.423975 0.279705" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0870016 0.0339811 0.001" pos="0.137511 -0.739863 0.932412" quat="0.0264939 -0.275789 -0.0034687 -0.960847" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0853844 0.0311535 0.001" pos="0.29273 -0.362709 0.59073" quat="0.87868 -0.428997 0.208084 0.0241897" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0515788 0.0199478 0.001" pos="-0.0888379 -0.815119 0.93817" quat="0.102716 0.0384385 -0.382066 0.917604" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0475293 0.0159903 0.001" pos="-0.131735 -0.735283 0.634894" quat="0.563286 0.0714501 0.0529758 -0.82146" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0657909 0.0211653 0.001" pos="0.23091 -0.708467 0.967317" quat="0.156215 0.417089 -0.154706 0.881873" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.113544 0.041946 0.001" pos="0.216941 -0.643584 0.985573" quat="0.507194 0.00231085 -0.626679 0.591627" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.107428 0.0397928 0.001" pos="-0.17434 -0.671485 0.769715" quat="0.388868 -0.558271 0.372013 -0.631444" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0890492 0.0333952 0.001" pos="-0.0269026 -0.830201 0.991355" quat="0.726598 -0.172504 -0.133776 -0.651461" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.108856 0.0363201 0.001" pos="0.0922525 -0.30437 0.701442" quat="0.487085 0.211243 0.180906 0.827888" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0960283 0.0411461 0.001" pos="0.170204 -0.646383 0.849947" quat="0.508829 0.257718 -0.0931915 0.816082" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0456343 0.0185497 0.001" pos="-0.037258 -0.680947 0.987422" quat="0.643652 0.410082 0.106688 0.637309" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0994691 0.0399862 0.001" pos="-0.25839 -0.598623 0.577479" quat="0.0167149 0.336085 -0.325968 -0.883466" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0886946 0.0385973 0.001" pos="-0.108408 -0.794842 0.993509" quat="0.279849 0.203077 -0.25857 0.90199" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.114205 0.0419616 0.001" pos="0.285382 -0.840252 0.815615" quat="0.863204 -0.154248 0.031756 -0.479665" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0508199 0.016639 0.001" pos="0.22199 -0.671464 0.899938" quat="0.5419 0.428524 0.280127 0.666513" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0923748 0.0394048 0.001" pos="0.278937 -0.701961 0.929386" quat="0.6019 0.357799 -0.382777 0.602643" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0664813 0.0285914 0.001" pos="-0.0824338 -0.75259 0.650668" quat="0.647971 0.475622 -0.420521 -0.420808" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0686184 0.0270886 0.001" pos="-0.162408 -0.752696 0.598348" quat="0.664915 -0.185501 0.251366 -0.678449" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0654018 0.0280039 0.001" pos="-0.219177 -0.514813 0.773343" quat="0.445931 -0.0494308 -0.278534 0.849188" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.122401 0.0436424 0.001" pos="-0.170965 -0.779959 0.494957" quat="0.571379 0.267978 0.346199 -0.694161" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.082027 0.025627 0.001" pos="0.215214 -0.823548 0.948499" quat="0.570267 -0.276314 0.0737205 -0.770072" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.113079 0.0405658 0.001" pos="-0.0114745 -0.612205 1.01315" quat="0.638591 0.0871431 -0.0541175 0.762679" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0867931 0.0336974 0.001" pos="0.162665 -0.797183 0.937838" quat="0.291805 -0.313694 0.149174 -0.891175" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.118365 0.0360947 0.001" pos="-0.055782 -0.607235 0.992047" quat="0.668419 0.1126 -0.0586205 0.732871" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.119219 0.05 0.001" pos="0.111772 -0.788205 0.913346" quat="0.322692 -0.116238 -0.504447 -0.792396" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0933265 0.0408458 0.001" pos="-0.205605 -0.31496 0.599444" quat="0.618759 -0.236047 0.301302 0.686029" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0568973 0.019452 0.001" pos="-0.165734 -0.723412 0.578178" quat="0.0876002 0.214406 -0.148211 -0.961452" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.101561 0.0440364 0.001" pos="-0.208754 -0.675377 0.625015" quat="0.326757 0.157483 -0.108387 -0.925571" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0883394 0.0381976 0.001" pos="0.0231148 -0.835095 0.988415" quat="0.732712 0.125406 -0.294868 -0.600383" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.119856 0.0386618 0.001" pos="-0.173172 -0.77475 0.936524" quat="0.166164 0.0605253 0.245026 -0.953252" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.059973 0.0192133 0.001" pos="-0.169045 -0.487903 0.714778" quat="0.642154 0.180302 0.135197 0.732701" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0458684 0.0180053 0.001" pos="-0.203946 -0.625034 0.698994" quat="0.0445464 0.0621953 -0.0109543 -0.997009" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0584816 0.0216045 0.001" pos="0.168887 -0.303293 0.658691" quat="0.580151 -0.094659 -0.239894 0.772603" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0700411 0.0212999 0.001" pos="0.225463 -0.806692 0.851053" quat="0.659532 -0.296039 -0.033087 -0.690133" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.103944 0.0317494 0.001" pos="0.344062 -0.638878 0.854697" quat="0.711266 -0.575843 -0.157044 0.371271" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0886968 0.0340367 0.001" pos="0.0272163 -0.636743 0.977258" quat="0.615527 0.437435 0.247376 0.607109" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0735867 0.0320582 0.001" pos="-0.204362 -0.683591 0.534126" quat="0.0983639 0.431297 -0.0317731 -0.896269" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.102089 0.0427352 0.001" pos="-0.16998 -0.689054 0.732265" quat="0.640544 -0.199104 0.122688 -0.731443" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0895178 0.0397034 0.001" pos="0.264382 -0.331987 0.549932" quat="0.900803 0.0645429 0.422612 0.0760733" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0686549 0.025649 0.001" pos="0.0933955 -0.7255 0.949291" quat="0.978407 -0.108823 -0.166892 0.0549998" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.059115 0.0225095 0.001" pos="-0.0851996 -0.679269 0.942144" quat="0.421958 -0.0774668 -0.0924849 0.898553" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0876036 0.0375198 0.001" pos="-0.183382 -0.454477 0.759342" quat="0.668882 0.149896 0.0778243 0.723928" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.108953 0.0403633 0.001" pos="-0.0420793 -0.664768 0.750414" quat="0.898601 -0.278491 -0.183708 -0.284976" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0837864 0.0297541 0.001" pos="-0.108938 -0.794841 0.97274" quat="0.199088 0.196902 -0.0871832 0.95603" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.105455 0.0345543 0.001" pos="-0.223795 -0.7552 0.684485" quat="-0.0565436 -0.254543 0.263181 -0.928842" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0808384 0.0264074 0.001" pos="0.220474 -0.33218 0.690648" quat="0.885446 0.040908 -0.430596 0.17" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.105042 0.033145 0.001" pos="-0.0619822 -0.570419 0.76989" quat="0.892863 0.0991012 -0.370135 0.236588" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0893281 0.0354798 0.001" pos="0.0813536 -0.451851 0.76144" quat="0.373136 -0.16304 -0.500193 -0.764195" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0662131 0.0296897 0.001" pos="-0.15307 -0.724782 0.530277" quat="0.552144 0.22262 0.450123 -0.665558" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0755103 0.033852 0.001" pos="-0.0830553 -0.791809 0.559188" quat="0.798712 -0.027961 0.384915 -0.461646" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.112131 0.0381185 0.001" pos="0.280006 -0.293199 0.542707" quat="0.789268 0.499089 0.345706 -0.0919462" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.124416 0.0450116 0.001" pos="-0.28398 -0.656952 0.74789" quat="0.207972 0.216537 -0.624289 -0.721195" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.084971 0.036813 0.001" pos="-0.0701473 -0.282621 0.91336" quat="0.448838 0.363856 0.367025 0.729003" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.08486 0.0363507 0.001" pos="-0.142821 -0.536608 0.756546" quat="0.573098 0.396251 -0.0320637 0.7166" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0878852 0.0274967 0.001" pos="-0.0990855 -0.528839 0.807865" quat="0.87306 -0.337247 -0.351713 0.018141" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0624701 0.0224723 0.001" pos="-0.186813 -0.619908 0.560564" quat="0.155421 -0.261411 -0.259942 0.916482" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.117483 0.0356131 0.001" pos="0.127886 -0.219118 0.561367" quat="0.536972 -0.040088 0.3772 0.753508" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.113292 0.0373093 0.001" pos="-0.0611632 -0.566499 0.77633" quat="0.90697 -0.0478823 -0.417441 -0.0292431" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0665484 0.0223326 0.001" pos="0.196339 -0.302632 0.568111" quat="0.678573 -0.270962 0.268976 0.627511" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0618125 0.0203993 0.001" pos="-0.180015 -0.754456 0.67145" quat="-0.0176988 -0.32742 0.10526 -0.938831" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0638731 0.0205075 0.001" pos="-0.170704 -0.655332 0.768942" quat="0.703115 -0.0287209 -0.0872615 -0.705117" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.107881 0.0366013 0.001" pos="-0.111279 -0.64504 0.921678" quat="0.412921 0.00910404 0.111332 0.903891" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0577557 0.0244126 0.001" pos="-0.171226 -0.64642 0.738073" quat="0.590018 0.296546 -0.419348 -0.622966" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.109407 0.0343771 0.001" pos="-0.209868 -0.660251 0.632702" quat="0.326292 -0.0441448 -0.0416281 -0.943319" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0622403 0.0251723 0.001" pos="-0.00336458 -0.252649 0.790008" quat="0.717335 0.130712 0.434104 0.529054" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0973945 -0.344279 0.3" quat="0.969491 0 0 -0.245128" material="board"/>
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
    <geom name="spare_172" type="sphere" size="0.001" pos="222 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_173" type="sphere" size="0.001" pos="223 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_174" type="sphere" size="0.001" pos="224 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_175" type="sphere" size="0.001" pos="225 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_176" type="sphere" size="0.001" pos="226 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="0.0126055 -0.384279 0.60312" quat="0.986685 0.0300649 0.159842 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0224646 0.0224646 0.039977" pos="0 0 -0.00018503" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0223317 0.0223317 0.0399187" pos="0 0 0.000243327" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0381621 -0.00201821 -0.000174274 0.0579032" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00201821 -0.000174274 0.0579032 -0.00807283 -0.000697097 0.0776442" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00807283 -0.000697097 0.0776442 -0.0181639 -0.00156847 0.0973853" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0253759 -0.0740799 0.603098" xyaxes="-0.997149 -0.0754517 0 0.00286635 -0.0378809 0.999278" fovy="69.4"/>
  </worldbody>
</mujoco>
