<mujoco model="hard-v2-242">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.272096" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.272096 0.00526647 -0.644607 0.479815" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.00526647 -0.644607 0.479815 0.083381 -0.722887 0.613391" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.083381 -0.722887 0.613391 0.17943 -0.761013 0.698077" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.083381 -0.722887 0.613391 0.0909218 -0.781492 0.728034" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.083381 -0.722887 0.613391 0.160848 -0.744666 0.721315" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.00526647 -0.644607 0.479815 0.0867945 -0.774 0.590399" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.0867945 -0.774 0.590399 0.10723 -0.83111 0.700071" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.0867945 -0.774 0.590399 0.180861 -0.830932 0.659311" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.272096 0.139774 -0.557 0.533853" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="0.139774 -0.557 0.533853 0.262241 -0.530858 0.66366" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="0.262241 -0.530858 0.66366 0.339845 -0.556988 0.738176" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="0.262241 -0.530858 0.66366 0.355094 -0.569092 0.730041" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="0.262241 -0.530858 0.66366 0.305445 -0.547004 0.797917" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.0069282" fromto="0.139774 -0.557 0.533853 0.233859 -0.657976 0.68437" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.233859 -0.657976 0.68437 0.24912 -0.724264 0.794512" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.233859 -0.657976 0.68437 0.315965 -0.67309 0.793076" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.139774 -0.557 0.533853 0.279838 -0.642443 0.628563" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.004" fromto="0.279838 -0.642443 0.628563 0.327002 -0.688192 0.722258" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.004" fromto="0.279838 -0.642443 0.628563 0.388758 -0.648703 0.700797" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.279838 -0.642443 0.628563 0.377067 -0.627236 0.700177" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.272096 0.0661231 -0.454176 0.524374" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.0661231 -0.454176 0.524374 0.0400951 -0.372135 0.673041" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.00489898" fromto="0.0400951 -0.372135 0.673041 0.0126476 -0.352939 0.772405" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00489898" fromto="0.0400951 -0.372135 0.673041 0.0338591 -0.374184 0.799702" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.0400951 -0.372135 0.673041 -0.0173117 -0.354892 0.779409" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00848528" fromto="0.0661231 -0.454176 0.524374 0.177898 -0.423871 0.653311" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.177898 -0.423871 0.653311 0.24462 -0.353842 0.71624" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.177898 -0.423871 0.653311 0.204479 -0.397135 0.755638" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.177898 -0.423871 0.653311 0.278129 -0.433913 0.743684" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.272096 -0.0382629 -0.459578 0.464033" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0382629 -0.459578 0.464033 -0.0450064 -0.440357 0.624" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.004" fromto="-0.0450064 -0.440357 0.624 -0.00338392 -0.406885 0.738209" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.004" fromto="-0.0450064 -0.440357 0.624 -0.0181719 -0.390887 0.723491" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.004" fromto="-0.0450064 -0.440357 0.624 -0.067764 -0.463826 0.73007" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.0069282" fromto="-0.0382629 -0.459578 0.464033 0.000772042 -0.422244 0.58771" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.004" fromto="0.000772042 -0.422244 0.58771 0.00816571 -0.42512 0.668685" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.004" fromto="0.000772042 -0.422244 0.58771 0.0266194 -0.355268 0.651668" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.004" fromto="0.000772042 -0.422244 0.58771 -0.00644496 -0.376828 0.663094" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.0069282" fromto="-0.0382629 -0.459578 0.464033 -0.0440624 -0.348061 0.567449" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.004" fromto="-0.0440624 -0.348061 0.567449 0.00283995 -0.258344 0.618543" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.004" fromto="-0.0440624 -0.348061 0.567449 -0.0770607 -0.315723 0.665331" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.004" fromto="-0.0440624 -0.348061 0.567449 -0.092063 -0.278971 0.625899" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.012" fromto="0.01 -0.5 0.272096 -0.0727724 -0.590693 0.547765" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00848528" fromto="-0.0727724 -0.590693 0.547765 -0.0986398 -0.704366 0.714797" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.006" fromto="-0.0986398 -0.704366 0.714797 -0.160661 -0.743828 0.822806" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.0986398 -0.704366 0.714797 -0.0763716 -0.783886 0.811171" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.00848528" fromto="-0.0727724 -0.590693 0.547765 -0.131876 -0.532215 0.749486" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.00489898" fromto="-0.131876 -0.532215 0.749486 -0.119162 -0.489825 0.89509" material="bark"/>
    <geom name="branch_48" type="capsule" size="0.00489898" fromto="-0.131876 -0.532215 0.749486 -0.20487 -0.447709 0.865708" material="bark"/>
    <geom name="branch_49" type="capsule" size="0.00489898" fromto="-0.131876 -0.532215 0.749486 -0.195106 -0.551916 0.878245" material="bark"/>
    <geom name="branch_50" type="capsule" size="0.003" fromto="-0.0222521 -0.398409 0.708363 -0.0367553 -0.353007 0.6897" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0851304 0.0349928 0.001" pos="0.17168 -0.786312 0.796368" quat="0.337307 -0.038974 0.0384312 -0.939802" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0891986 0.0391778 0.001" pos="0.274586 -0.642116 0.772276" quat="0.620124 -0.199866 0.0779301 -0.754604" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0668544 0.0276515 0.001" pos="0.167815 -0.771822 0.754378" quat="0.943063 0.283426 -0.139234 0.10448" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.101757 0.0340105 0.001" pos="0.226019 -0.733734 0.631567" quat="0.802454 -0.513995 -0.196053 0.23117" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.108923 0.0478821 0.001" pos="0.00267455 -0.475339 0.912497" quat="0.939922 -0.328825 -0.0859572 0.0321138" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0704502 0.0311182 0.001" pos="0.0901386 -0.347036 0.799112" quat="0.933873 0.231474 -0.245432 0.118589" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0679848 0.0240073 0.001" pos="0.232284 -0.705299 0.706033" quat="0.953347 0.14679 0.131772 0.228512" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.115519 0.0418596 0.001" pos="0.20701 -0.629926 0.763016" quat="0.763062 -0.307535 -0.379818 0.422962" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0960373 0.0328275 0.001" pos="0.0182924 -0.815877 0.76478" quat="0.00972207 0.315308 0.188874 0.929953" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0801371 0.031467 0.001" pos="0.0506767 -0.718015 0.779818" quat="0.516858 0.161902 -0.446578 0.712189" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.080216 0.0299042 0.001" pos="0.340014 -0.577007 0.72552" quat="0.447947 0.603834 0.110746 0.649971" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0665533 0.0286081 0.001" pos="0.39543 -0.575816 0.678022" quat="0.862384 0.0519117 0.0341253 0.502428" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0504453 0.0160143 0.001" pos="0.261735 -0.371728 0.776823" quat="0.794188 0.00525851 -0.583909 -0.168192" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0634781 0.0225132 0.001" pos="0.198639 -0.297486 0.714581" quat="0.537919 0.0644801 -0.0312648 0.839945" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0624044 0.0191147 0.001" pos="0.405637 -0.566302 0.698476" quat="0.947702 0.163856 0.252087 -0.107074" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.107147 0.0469208 0.001" pos="0.00781293 -0.364931 0.72949" quat="0.853545 -0.304305 -0.288939 -0.308826" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.120786 0.05 0.001" pos="-0.298375 -0.521119 0.796117" quat="0.111196 -0.0456868 0.422421 0.898392" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.109575 0.0486938 0.001" pos="0.346434 -0.775684 0.737637" quat="0.80132 -0.313154 0.255316 -0.441174" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0910049 0.0280861 0.001" pos="-0.168616 -0.804927 0.853378" quat="0.088001 -0.251991 0.151328 -0.951765" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.107095 0.0427748 0.001" pos="0.034203 -0.492423 0.784226" quat="0.701951 0.000326977 -0.160988 -0.693792" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.111548 0.0387216 0.001" pos="-0.318817 -0.554299 0.851712" quat="-0.05445 0.0907721 -0.585724 -0.803569" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.115299 0.0352391 0.001" pos="0.387309 -0.448659 0.809976" quat="0.899752 0.117489 -0.0285112 0.419321" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0674461 0.0272293 0.001" pos="0.32841 -0.742728 0.754373" quat="0.829009 -0.170169 0.162501 -0.507327" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.0608856 0.0264833 0.001" pos="0.351662 -0.614088 0.76972" quat="0.874749 -0.264669 -0.0948982 0.394662" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.046472 0.015 0.001" pos="0.162206 -0.747942 0.751186" quat="0.300075 0.576624 -0.234844 0.722709" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.061884 0.0208283 0.001" pos="-0.205521 -0.619389 0.844942" quat="0.572539 0.0550286 -0.0609097 -0.815758" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0938009 0.0380364 0.001" pos="0.225448 -0.758131 0.714458" quat="0.859325 0.17449 -0.26849 0.398782" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.119863 0.04882 0.001" pos="0.152339 -0.31488 0.767686" quat="0.882926 0.382831 -0.0521817 0.266756" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0484198 0.01997 0.001" pos="0.296285 -0.674355 0.769389" quat="0.961474 -0.0644263 -0.229099 0.137586" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0445846 0.0183356 0.001" pos="0.0106957 -0.393481 0.639786" quat="0.946156 -0.0928556 0.0797601 0.299676" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.121015 0.0451088 0.001" pos="-0.0196301 -0.158584 0.534785" quat="0.579221 -0.319634 0.0821403 0.745379" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0649836 0.0234526 0.001" pos="0.0409658 -0.84235 0.719354" quat="0.409795 0.144848 -0.220807 -0.873116" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0741731 0.0259062 0.001" pos="-0.0990953 -0.203629 0.578718" quat="0.674008 0.0792644 0.459851 0.572685" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0632293 0.0279516 0.001" pos="0.359287 -0.529688 0.646136" quat="0.935507 -0.214038 0.237676 0.150084" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0628088 0.0269298 0.001" pos="0.388087 -0.673099 0.763876" quat="0.857215 0.478161 0.166922 -0.0931773" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.108331 0.035523 0.001" pos="-0.13811 -0.370498 0.768624" quat="0.448202 0.11434 -0.133986 0.876407" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.119376 0.0405831 0.001" pos="0.313788 -0.313547 0.791614" quat="0.740923 0.289341 -0.00403425 0.606052" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0981606 0.031165 0.001" pos="0.129365 -0.317753 0.622664" quat="0.969477 -0.118734 0.109604 0.184402" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.117714 0.0407375 0.001" pos="0.219866 -0.64469 0.894324" quat="0.552074 0.295582 -0.335245 0.703887" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0524577 0.0179823 0.001" pos="-0.00253872 -0.292105 0.795912" quat="0.748386 0.194864 -0.0268504 0.633423" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0802734 0.0241385 0.001" pos="0.0974248 -0.442304 0.763415" quat="0.863088 -0.269789 -0.0199471 -0.426491" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.057333 0.0215026 0.001" pos="0.0442609 -0.827866 0.731859" quat="0.0706529 0.258706 -0.245437 0.931579" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0584727 0.0234692 0.001" pos="0.431591 -0.602215 0.657759" quat="0.928403 -0.0955012 0.289 0.213135" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.123009 0.0447081 0.001" pos="-0.243765 -0.674956 0.854234" quat="0.537856 -0.070897 0.159171 -0.824833" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0687736 0.0252326 0.001" pos="0.312709 -0.384394 0.68926" quat="0.936948 0.043459 0.193206 0.287943" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0513351 0.0225536 0.001" pos="-0.261375 -0.477267 0.86835" quat="0.175514 -0.100872 0.142961 -0.968804" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0887186 0.0272732 0.001" pos="-0.00698573 -0.739134 0.868259" quat="0.868947 -0.297046 -0.387784 0.0794874" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0758175 0.0321912 0.001" pos="0.407721 -0.620629 0.676918" quat="0.823031 -0.335203 0.425235 -0.171563" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.123858 0.0496351 0.001" pos="-0.128617 -0.316279 0.762444" quat="0.29706 0.118603 -0.0958279 0.942606" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.104948 0.035123 0.001" pos="0.0460253 -0.312991 0.665714" quat="0.831483 0.326273 0.289824 0.343778" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.113532 0.0394964 0.001" pos="-0.19576 -0.334035 0.602333" quat="0.0776503 -0.0419622 0.300864 -0.949574" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0596432 0.024555 0.001" pos="0.230372 -0.795279 0.624493" quat="0.972581 0.00583607 0.154755 0.1735" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0728139 0.0270234 0.001" pos="0.41072 -0.681432 0.70323" quat="0.97655 0.200974 0.0769343 0.00633669" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0499756 0.0200232 0.001" pos="0.178869 -0.752671 0.615217" quat="0.949885 -0.0453676 0.296194 -0.0890449" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0715518 0.0279788 0.001" pos="0.12279 -0.758183 0.68469" quat="0.77 -0.0715255 -0.616555 0.147796" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0878698 0.0354343 0.001" pos="-0.0577069 -0.228424 0.682946" quat="0.337312 0.373632 -0.136951 0.85315" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0679162 0.0270325 0.001" pos="0.115579 -0.902466 0.663904" quat="0.750489 0.0696118 0.103582 -0.648993" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0967568 0.0312773 0.001" pos="0.240304 -0.667537 0.715511" quat="0.742252 0.55929 0.234373 0.285175" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0925936 0.0307001 0.001" pos="-0.0155808 -0.497776 0.888122" quat="0.984824 0.148641 -0.0888164 0.0118381" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110623 0.0466186 0.001" pos="0.410005 -0.541935 0.754287" quat="0.773301 0.153929 -0.190752 0.584744" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.122895 0.0418549 0.001" pos="-0.0340208 -0.223166 0.765071" quat="0.631952 0.0260403 -0.00125635 0.774569" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0517462 0.0204166 0.001" pos="0.194524 -0.721044 0.636604" quat="0.757415 0.601323 0.25315 0.0254705" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0846071 0.0373864 0.001" pos="0.36888 -0.665605 0.713968" quat="0.760469 0.00297031 0.0950119 -0.642379" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0885909 0.0269246 0.001" pos="0.366744 -0.679736 0.781749" quat="0.680322 -0.211921 -0.482355 -0.509495" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.121203 0.0419463 0.001" pos="-0.0238292 -0.883997 0.741572" quat="0.790592 -0.280486 0.3963 -0.373147" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0485011 0.0158674 0.001" pos="0.0739782 -0.391408 0.655376" quat="0.945902 -0.223129 -0.183336 -0.147887" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.121603 0.05 0.001" pos="0.416128 -0.598587 0.774105" quat="0.908934 -0.00783387 -0.211877 0.359007" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0531607 0.0176117 0.001" pos="-0.0513272 -0.396703 0.672179" quat="0.205389 0.186573 0.0323311 0.960188" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0487228 0.0153488 0.001" pos="0.222768 -0.293986 0.71565" quat="0.443408 -0.363221 -0.51299 0.638985" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0603173 0.0233569 0.001" pos="-0.00507823 -0.802642 0.802844" quat="0.960824 0.234541 -0.00060776 -0.147675" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0872122 0.037918 0.001" pos="-0.0961842 -0.397785 0.865482" quat="0.752775 0.236263 0.219079 0.574034" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.104338 0.0341819 0.001" pos="0.171245 -0.943712 0.636182" quat="0.669311 -0.221554 0.314334 -0.635713" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0782879 0.0268797 0.001" pos="0.27207 -0.810294 0.766678" quat="0.764178 0.19758 0.0367584 -0.612897" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.105626 0.0429563 0.001" pos="0.0670029 -0.459357 0.771321" quat="0.838357 -0.393379 -0.0838991 -0.367928" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0594003 0.021174 0.001" pos="-0.028586 -0.263094 0.670346" quat="0.762115 0.462771 0.103579 0.440788" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0705115 0.021758 0.001" pos="-0.215185 -0.525411 0.887464" quat="0.431815 -0.333186 -0.188857 -0.816612" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0881075 0.0277054 0.001" pos="0.274614 -0.363864 0.819261" quat="0.606737 0.338859 -0.222094 0.6839" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0718006 0.0225207 0.001" pos="0.000763499 -0.471129 0.738862" quat="0.731183 -0.367734 -0.150406 -0.554546" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0912814 0.0312022 0.001" pos="0.222191 -0.343321 0.817494" quat="0.356004 0.528453 -0.347051 0.688153" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0641296 0.021676 0.001" pos="0.181448 -0.902308 0.632147" quat="0.72825 -0.132973 0.30088 -0.601199" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.107441 0.0411831 0.001" pos="-0.0106347 -0.462201 0.822521" quat="0.563019 -0.296537 0.042194 -0.770257" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0666577 0.0228356 0.001" pos="-0.0753865 -0.391883 0.767939" quat="0.66574 0.100581 -0.242792 0.698374" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.11668 0.0427217 0.001" pos="0.102737 -0.481187 0.833549" quat="0.848464 0.20407 -0.252068 -0.418242" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.108748 0.0409429 0.001" pos="0.0654723 -0.32345 0.865849" quat="0.908081 -0.0993713 -0.395186 0.0966548" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.111419 0.0373826 0.001" pos="-0.0896674 -0.197484 0.652379" quat="0.423402 0.0798459 -0.287311 0.855458" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0505577 0.0176919 0.001" pos="0.420548 -0.674915 0.688605" quat="0.910846 -0.0445273 0.116137 -0.393559" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.102294 0.0351451 0.001" pos="-0.0842404 -0.438016 0.717519" quat="0.313084 -0.253966 -0.214713 -0.889594" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.10052 0.032284 0.001" pos="0.313743 -0.381412 0.632999" quat="0.880416 -0.414836 0.18932 0.130144" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.121848 0.0496871 0.001" pos="0.417397 -0.754491 0.7505" quat="0.879905 0.310433 0.0511723 -0.356061" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0715904 0.0288466 0.001" pos="-0.0334688 -0.493708 0.728467" quat="0.473591 -0.482064 0.105818 -0.729471" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0702117 0.0263045 0.001" pos="0.171049 -0.915471 0.663535" quat="0.573308 -0.33726 0.346022 -0.661697" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0660382 0.0227023 0.001" pos="0.128878 -0.768335 0.739444" quat="0.746988 0.304414 -0.225377 0.546394" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.111954 0.0422418 0.001" pos="-0.0110983 -0.844458 0.723529" quat="0.108273 -0.204751 0.0109234 -0.972746" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.111567 0.0499866 0.001" pos="0.273044 -0.814079 0.582029" quat="0.946534 0.173892 0.271052 -0.0191023" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.059314 0.0260691 0.001" pos="0.210882 -0.677486 0.829502" quat="0.341581 0.381088 -0.150822 0.845782" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0712826 0.0268262 0.001" pos="-0.0190828 -0.410781 0.777373" quat="0.869872 -0.157641 -0.369971 0.285645" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0873641 0.0267313 0.001" pos="-0.0167288 -0.460118 0.806641" quat="0.434315 -0.24692 0.240596 -0.832175" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.108588 0.041564 0.001" pos="0.0199292 -0.325933 0.739262" quat="0.922007 -0.193006 -0.318427 -0.106098" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0711623 0.0299419 0.001" pos="0.271547 -0.623801 0.838016" quat="0.383595 0.439695 -0.0943205 0.806615" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0688137 0.0307897 0.001" pos="0.0474408 -0.282323 0.675999" quat="0.86689 0.238222 -0.435292 0.047672" material="leaf"/>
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
    <body name="avocado" pos="-0.0136337 -0.358111 0.566096" quat="0.988907 -0.0392996 -0.143239 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0217926 0.0217926 0.026009" pos="0 0 -0.00205734" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0197411 0.0197411 0.0253608" pos="0 0 0.00270554" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0260663 0.00143352 -0.000531146 0.0590765" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.00143352 -0.000531146 0.0590765 0.00573407 -0.00212458 0.0920866" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00573407 -0.00212458 0.0920866 0.0129016 -0.00478031 0.125097" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00222693 -0.0955323 0.588209" xyaxes="-0.99417 0.10782 0 -0.00374502 -0.0345315 0.999397" fovy="69.4"/>
  </worldbody>
</mujoco>
