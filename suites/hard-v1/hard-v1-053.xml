<mujoco model="hard-v1-053">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.313374" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.313374 0.0878377 -0.387714 0.551769" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0878377 -0.387714 0.551769 0.151494 -0.244901 0.630799" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00848528" fromto="0.0878377 -0.387714 0.551769 0.135165 -0.391465 0.76617" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.135165 -0.391465 0.76617 0.231583 -0.399327 0.907268" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.006" fromto="0.135165 -0.391465 0.76617 0.176259 -0.433029 0.911296" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.012" fromto="0.01 -0.5 0.313374 -0.0606185 -0.529627 0.541979" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00848528" fromto="-0.0606185 -0.529627 0.541979 -0.182266 -0.513914 0.664508" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="-0.182266 -0.513914 0.664508 -0.214732 -0.516055 0.792013" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.006" fromto="-0.182266 -0.513914 0.664508 -0.258229 -0.550726 0.748479" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="-0.0606185 -0.529627 0.541979 -0.169913 -0.490771 0.646596" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.006" fromto="-0.169913 -0.490771 0.646596 -0.211697 -0.503666 0.755166" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.006" fromto="-0.169913 -0.490771 0.646596 -0.211575 -0.480193 0.743377" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.012" fromto="0.01 -0.5 0.313374 0.0631084 -0.543728 0.444301" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0631084 -0.543728 0.444301 0.156208 -0.583136 0.486848" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.006" fromto="0.156208 -0.583136 0.486848 0.220961 -0.631535 0.477207" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="0.156208 -0.583136 0.486848 0.196809 -0.625098 0.534286" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00848528" fromto="0.0631084 -0.543728 0.444301 0.127255 -0.598451 0.485653" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.127255 -0.598451 0.485653 0.196941 -0.610769 0.492951" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="0.127255 -0.598451 0.485653 0.176789 -0.614013 0.519224" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.00489898" fromto="0.127255 -0.598451 0.485653 0.196502 -0.618176 0.493371" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.003" fromto="0.135165 -0.391465 0.76617 -0.0222588 -0.354181 0.681401" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0677835 0.0216324 0.001" pos="0.222769 -0.500564 0.899941" quat="0.86805 0.165535 -0.0102314 -0.467956" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0727379 0.0237851 0.001" pos="-0.224629 -0.615083 0.797746" quat="0.826458 -0.0918931 -0.286831 -0.475658" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0832401 0.0311225 0.001" pos="0.257582 -0.480649 0.862849" quat="0.868281 -0.0883839 0.0910909 -0.479562" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.123222 0.0497471 0.001" pos="0.290282 -0.283283 0.88035" quat="0.883159 0.000352474 -0.00162634 0.469071" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0497304 0.0158721 0.001" pos="0.143017 -0.395738 0.952459" quat="0.360958 0.33607 -0.0738501 0.866783" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0941134 0.0412285 0.001" pos="0.156765 -0.472476 0.923042" quat="0.444928 -0.348632 -0.0513054 -0.823324" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.044544 0.015 0.001" pos="0.149483 -0.237199 0.689808" quat="0.250108 0.648508 -0.169705 0.698629" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0778427 0.0262776 0.001" pos="0.208521 -0.692081 0.471261" quat="0.818806 0.0446804 0.0978048 -0.563911" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0991076 0.0388086 0.001" pos="0.182607 -0.303202 0.923882" quat="0.632443 -0.156213 -0.562481 0.509145" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.100896 0.0422966 0.001" pos="0.256389 -0.555309 0.467818" quat="0.909291 -0.274621 0.11187 0.291989" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0540838 0.016654 0.001" pos="0.205649 -0.611878 0.459256" quat="0.934088 0.125003 0.32294 -0.0869688" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.124574 0.05 0.001" pos="-0.341211 -0.445356 0.781175" quat="0.419906 0.125864 -0.037598 0.898011" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0472492 0.0166532 0.001" pos="-0.196631 -0.46087 0.814416" quat="0.715169 0.365961 0.0519386 0.593219" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0805688 0.0361498 0.001" pos="0.279821 -0.644369 0.49103" quat="0.952106 -0.166737 0.248608 -0.0623528" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.094709 0.0310394 0.001" pos="0.21679 -0.722163 0.486799" quat="0.77283 -0.167735 0.162097 -0.590189" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0675313 0.0291553 0.001" pos="0.282942 -0.341187 0.887385" quat="0.881872 0.275217 0.172988 0.341515" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0564273 0.0218188 0.001" pos="0.15276 -0.438984 0.883735" quat="0.210892 -0.495647 0.277901 -0.79538" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0595288 0.0182874 0.001" pos="-0.268847 -0.467267 0.788542" quat="0.330969 0.114453 0.215689 0.911503" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0663777 0.0273251 0.001" pos="0.138509 -0.214788 0.560102" quat="0.708531 -0.0628799 0.412287 0.569254" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0535305 0.023134 0.001" pos="-0.212965 -0.580907 0.780193" quat="0.846489 -0.0173636 -0.414599 -0.333562" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0416668 0.015 0.001" pos="0.078963 -0.306974 0.618261" quat="0.404601 0.223164 -0.365566 0.807996" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.047988 0.0186065 0.001" pos="0.236661 -0.415894 0.916336" quat="0.937719 0.316481 0.00564977 0.143143" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.101878 0.0393675 0.001" pos="-0.210796 -0.587855 0.783445" quat="0.687582 -0.131696 -0.160696 -0.695747" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.114884 0.0445535 0.001" pos="0.298825 -0.292383 0.895499" quat="0.86148 -0.211821 -0.105708 0.449233" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0466698 0.0186601 0.001" pos="0.220258 -0.658238 0.424095" quat="0.60799 0.400265 0.316558 -0.608216" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.109978 0.0344589 0.001" pos="0.226148 -0.185949 0.550589" quat="0.803516 -0.394378 0.199853 0.398607" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0851296 0.0337352 0.001" pos="0.284929 -0.319192 0.892998" quat="0.896127 -0.0149797 0.0118684 0.443387" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0529094 0.0177001 0.001" pos="0.267189 -0.614346 0.505124" quat="0.887051 0.418724 -0.15732 0.114287" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.112716 0.0341977 0.001" pos="-0.227384 -0.66807 0.788356" quat="0.769254 0.170313 -0.319504 -0.526459" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0943977 0.0417091 0.001" pos="0.218488 -0.701945 0.465666" quat="0.547674 0.591373 -0.152734 -0.571841" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.114323 0.0426005 0.001" pos="-0.261446 -0.392808 0.705005" quat="0.426132 0.152447 0.142993 0.880184" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.112311 0.0384016 0.001" pos="0.125905 -0.458661 0.934174" quat="0.156696 -0.485771 0.243101 -0.824849" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0913929 0.0409942 0.001" pos="0.216478 -0.253929 0.714554" quat="0.890815 0.108844 -0.441092 0.00627035" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.113243 0.0382224 0.001" pos="0.0599017 -0.180076 0.676507" quat="0.386756 0.136934 -0.22999 0.882481" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0964953 0.0376064 0.001" pos="0.131558 -0.34867 0.959239" quat="0.396631 0.411781 0.0636917 0.817963" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0890037 0.034769 0.001" pos="-0.177707 -0.597542 0.714251" quat="0.729494 -0.126099 -0.0250875 -0.671795" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.112902 0.0395844 0.001" pos="0.0918824 -0.331053 0.908837" quat="0.262572 0.440179 0.194042 0.836449" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.124276 0.0408213 0.001" pos="-0.158465 -0.400831 0.846375" quat="0.835632 0.060962 -0.196389 0.509346" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.062747 0.027312 0.001" pos="-0.158065 -0.504829 0.793135" quat="0.914281 0.05302 -0.372455 -0.150187" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0827639 0.0328467 0.001" pos="-0.326803 -0.602358 0.701686" quat="0.304712 0.237565 0.0682562 -0.919812" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.114597 0.0462093 0.001" pos="-0.207681 -0.513988 0.852048" quat="0.743086 -0.282473 -0.601488 -0.079021" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0449706 0.0159072 0.001" pos="0.204914 -0.573536 0.522365" quat="0.885252 0.203869 -0.226757 0.351209" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0495805 0.0212935 0.001" pos="-0.282737 -0.606862 0.728015" quat="0.541973 0.128515 0.0967391 -0.824858" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0617505 0.0208023 0.001" pos="0.160257 -0.689929 0.553036" quat="0.511025 -0.0270331 -0.194769 -0.836772" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.123569 0.0407521 0.001" pos="0.0474497 -0.173674 0.657732" quat="0.381532 0.124441 -0.0756951 0.912808" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0545493 0.0170237 0.001" pos="0.118517 -0.218069 0.685284" quat="0.257345 0.446069 -0.0497721 0.855756" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.08222 0.0369342 0.001" pos="0.0707494 -0.437663 0.870475" quat="0.106487 -0.265502 0.186974 -0.939793" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0934509 0.038585 0.001" pos="0.119875 -0.364102 0.967014" quat="0.242557 0.445397 0.220812 0.833084" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0477722 0.019173 0.001" pos="0.180577 -0.685377 0.527698" quat="0.606926 -0.0484727 0.148692 -0.779219" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0819538 0.0337083 0.001" pos="-0.305499 -0.463194 0.726366" quat="0.0715902 -0.102466 -0.17295 0.976967" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0777475 0.0309765 0.001" pos="0.187112 -0.244897 0.546886" quat="0.882962 -0.14267 0.308153 0.324136" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.073362 0.0324477 0.001" pos="0.186223 -0.697139 0.46463" quat="0.673958 0.0859132 0.0471985 -0.732238" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.111453 0.0379103 0.001" pos="-0.204515 -0.652481 0.781675" quat="0.803264 0.0652292 -0.2918 -0.515136" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0872682 0.0382793 0.001" pos="-0.291774 -0.452356 0.727056" quat="0.24307 -0.00170748 0.0304046 0.969531" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0472448 0.0210304 0.001" pos="-0.2509 -0.461029 0.736951" quat="0.312261 -0.144432 -0.4642 0.816181" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0446374 0.0162849 0.001" pos="-0.23031 -0.556837 0.74233" quat="0.498261 0.230686 -0.355665 -0.756321" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0747107 0.0330741 0.001" pos="-0.225226 -0.430239 0.772664" quat="0.582552 0.216875 0.102671 0.776568" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.106995 0.0437204 0.001" pos="0.0773118 -0.237299 0.517874" quat="0.571005 -0.195625 0.178262 0.777115" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.124909 0.0433651 0.001" pos="0.230933 -0.189492 0.535521" quat="0.874213 -0.196341 0.286438 0.339346" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.112756 0.0393515 0.001" pos="0.270317 -0.492099 0.824674" quat="0.762456 0.487914 -0.152062 -0.396834" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0540381 0.0214424 0.001" pos="0.222596 -0.386036 0.929986" quat="0.902707 -0.154857 -0.220293 0.335575" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0824088 0.033908 0.001" pos="0.166124 -0.47315 0.904119" quat="0.58913 -0.122305 -0.31182 -0.735347" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0637614 0.0194791 0.001" pos="0.215927 -0.67355 0.414146" quat="0.654662 0.272045 0.369813 -0.60054" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0944811 0.0394611 0.001" pos="-0.303402 -0.627689 0.69156" quat="0.452759 0.189225 0.0824638 -0.867412" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.104009 0.0359114 0.001" pos="0.245143 -0.706703 0.544296" quat="0.783115 -0.298735 -0.0690779 -0.541033" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.112413 0.0353689 0.001" pos="-0.346071 -0.467129 0.732444" quat="0.294079 -0.122651 -0.354717 0.879005" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.120128 0.0372901 0.001" pos="0.148937 -0.141674 0.543637" quat="0.679285 -0.170615 0.313758 0.641108" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0544497 0.0187555 0.001" pos="0.0703893 -0.274306 0.584418" quat="0.427407 0.00155476 0.0101733 0.904001" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0986856 0.0345129 0.001" pos="0.236431 -0.708711 0.450853" quat="0.817319 0.0753034 0.176474 -0.543302" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0693075 0.0227287 0.001" pos="0.196552 -0.210611 0.57191" quat="0.886395 -0.0473378 0.348948 0.300496" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.106664 0.039545 0.001" pos="0.237861 -0.649693 0.427008" quat="0.919672 -0.0259115 0.346849 -0.182286" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0753522 0.025029 0.001" pos="-0.286201 -0.458127 0.702403" quat="0.144296 -0.0808365 0.0592479 0.984446" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0779138 0.0342856 0.001" pos="0.182627 -0.704258 0.519196" quat="0.747758 0.062093 -0.0828811 -0.655845" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.117526 0.0473007 0.001" pos="0.17214 -0.729481 0.46796" quat="0.695093 -0.0260496 0.255896 -0.67133" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0995854 0.041543 0.001" pos="-0.258706 -0.38062 0.725463" quat="0.512179 -0.0605285 -0.0768119 0.853293" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0878167 0.0369786 0.001" pos="-0.262555 -0.4171 0.766244" quat="0.381812 0.304866 0.38795 0.781518" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.118659 0.0489983 0.001" pos="0.234358 -0.663184 0.416817" quat="0.855188 0.3118 0.233605 -0.341851" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0783142 0.0267666 0.001" pos="-0.282514 -0.557627 0.73443" quat="0.317716 0.00146875 0.185118 -0.929939" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0488091 0.0152636 0.001" pos="0.213 -0.670435 0.495506" quat="0.812275 -0.069166 0.358595 -0.454791" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.118388 0.0442297 0.001" pos="0.193448 -0.549838 0.855912" quat="0.780261 0.0537967 0.00917276 -0.623068" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.113558 0.0367864 0.001" pos="0.0327434 -0.244667 0.551624" quat="0.413028 0.217195 0.56392 0.681343" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0408427 0.015 0.001" pos="0.242734 -0.593565 0.456707" quat="0.94558 0.145484 0.251383 0.146695" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.104481 0.0413339 0.001" pos="0.281462 -0.507898 0.907726" quat="0.841852 -0.00410776 0.000356955 -0.539692" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0913015 0.0349433 0.001" pos="0.117567 -0.507481 0.829421" quat="0.55515 0.193977 -0.338353 -0.734641" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0914541 0.0361012 0.001" pos="-0.154614 -0.599982 0.794484" quat="0.745606 -0.425457 0.0370755 -0.51155" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.124578 0.05 0.001" pos="-0.106811 -0.478768 0.835596" quat="0.935419 0.0167479 -0.352949 0.0117755" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0724256 0.029155 0.001" pos="0.262533 -0.430233 0.906274" quat="0.990852 0.13449 0.0071322 0.00857795" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0786088 0.0283902 0.001" pos="0.250955 -0.552961 0.468171" quat="0.838765 -0.386013 -0.0241043 0.383258" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0816977 0.0300866 0.001" pos="0.188544 -0.701094 0.472468" quat="0.777808 0.139371 0.00542733 -0.61283" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.113217 0.0488948 0.001" pos="0.16177 -0.182311 0.526901" quat="0.533658 -0.549771 -0.011956 0.642509" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0622786 0.0192366 0.001" pos="0.207705 -0.503034 0.902215" quat="0.7915 0.277467 -0.112543 -0.532798" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.103228 0.0394211 0.001" pos="0.110404 -0.356828 0.962949" quat="0.430852 0.252959 -0.250752 0.829157" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0861454 0.0358505 0.001" pos="0.22635 -0.477919 0.815172" quat="0.519785 0.769237 -0.258036 -0.267426" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0635677 0.027341 0.001" pos="0.218146 -0.222036 0.596049" quat="0.872885 -0.402794 0.145452 0.23382" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.115757 0.05 0.001" pos="-0.276439 -0.679194 0.7323" quat="0.654236 -0.0484124 0.149309 -0.739823" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0527444 0.0175079 0.001" pos="0.11983 -0.468778 0.877993" quat="0.423032 -0.0998021 -0.0874222 -0.896349" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0667574 0.028046 0.001" pos="-0.30476 -0.522194 0.688208" quat="0.0341587 -0.197721 -0.291611 0.935255" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.111625 0.0345697 0.001" pos="0.108485 -0.330069 0.901705" quat="0.311781 0.433659 -0.0278736 0.844959" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0626109 0.0201768 0.001" pos="0.173065 -0.685496 0.506613" quat="0.747647 -0.14686 0.1382 -0.632738" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0980024 0.0381581 0.001" pos="0.240473 -0.677181 0.412552" quat="0.830839 -0.0481806 0.447172 -0.327752" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0887755 0.0354937 0.001" pos="0.259913 -0.53303 0.507122" quat="0.761002 -0.499514 -0.288228 0.29713" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0408925 0.015661 0.001" pos="0.219704 -0.683351 0.48727" quat="0.700108 -0.191903 0.0671694 -0.684478" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0673773 0.0232234 0.001" pos="0.246778 -0.322206 0.903293" quat="0.80137 -0.165812 -0.221114 0.530491" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.114526 0.05 0.001" pos="-0.173716 -0.592055 0.781452" quat="0.683424 -0.366561 -0.0287771 -0.630664" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.122129 0.05 0.001" pos="-0.264055 -0.395087 0.759612" quat="0.505651 0.122744 0.0567211 0.852076" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0905586 0.0297593 0.001" pos="-0.301031 -0.523478 0.716321" quat="0.0329679 0.0255426 -0.468592 -0.88243" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.121456 -0.32352 0.3" quat="0.958368 0 0 -0.285535" material="board"/>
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
    <geom name="spare_177" type="sphere" size="0.001" pos="227 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_178" type="sphere" size="0.001" pos="228 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_179" type="sphere" size="0.001" pos="229 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_180" type="sphere" size="0.001" pos="230 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_181" type="sphere" size="0.001" pos="231 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_182" type="sphere" size="0.001" pos="232 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_183" type="sphere" size="0.001" pos="233 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_184" type="sphere" size="0.001" pos="234 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_185" type="sphere" size="0.001" pos="235 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_186" type="sphere" size="0.001" pos="236 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_187" type="sphere" size="0.001" pos="237 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_188" type="sphere" size="0.001" pos="238 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_189" type="sphere" size="0.001" pos="239 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_190" type="sphere" size="0.001" pos="240 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_191" type="sphere" size="0.001" pos="241 50 -50" rgba="0 0 0 0"/>
    <geom name="spare_192" type="sphere" size="0.001" pos="242 50 -50" rgba="0 0 0 0"/>
    <body name="avocado" pos="-0.0114556 -0.36352 0.593635" quat="0.996604 -0.0821571 0.00552288 0">
      <geom name="avocado_body" type="ellipsoid" size="0.021737 0.021737 0.0267085" pos="0 0 -0.00729931" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0157453 0.0157453 0.0244088" pos="0 0 0.00959909" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0320079 -0.00130857 -0.000572125 0.0506675" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00130857 -0.000572125 0.0506675 -0.00523428 -0.0022885 0.0693272" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00523428 -0.0022885 0.0693272 -0.0117771 -0.00514913 0.0879869" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00125653 -0.0623273 0.571917" xyaxes="-0.999427 0.0338429 0 0.00243258 0.0718375 0.997413" fovy="69.4"/>
  </worldbody>
</mujoco>
