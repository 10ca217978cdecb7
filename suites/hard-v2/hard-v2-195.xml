<mujoco model="hard-v2-195">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.27002" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.27002 0.111493 -0.474645 0.509924" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.111493 -0.474645 0.509924 0.278724 -0.461544 0.632459" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.006" fromto="0.278724 -0.461544 0.632459 0.381781 -0.379616 0.687475" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.006" fromto="0.278724 -0.461544 0.632459 0.37916 -0.509028 0.714082" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00848528" fromto="0.111493 -0.474645 0.509924 0.196912 -0.496798 0.693899" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00489898" fromto="0.196912 -0.496798 0.693899 0.305272 -0.506357 0.773679" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="0.196912 -0.496798 0.693899 0.265868 -0.457791 0.79759" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="0.196912 -0.496798 0.693899 0.289727 -0.551412 0.802129" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.27002 -0.0211525 -0.454588 0.451057" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.0211525 -0.454588 0.451057 -0.0873131 -0.462758 0.572563" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0873131 -0.462758 0.572563 -0.135394 -0.422265 0.637159" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="-0.0873131 -0.462758 0.572563 -0.12351 -0.493125 0.671525" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="-0.0211525 -0.454588 0.451057 0.034121 -0.374313 0.550648" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.034121 -0.374313 0.550648 0.0718838 -0.346374 0.634028" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.034121 -0.374313 0.550648 0.0967515 -0.31155 0.597523" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="-0.0211525 -0.454588 0.451057 -0.0750029 -0.378002 0.515807" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="-0.0750029 -0.378002 0.515807 -0.0721564 -0.317506 0.559911" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.0750029 -0.378002 0.515807 -0.119761 -0.344417 0.558321" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.012" fromto="0.01 -0.5 0.27002 -0.0787515 -0.575784 0.487912" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="-0.0787515 -0.575784 0.487912 -0.21619 -0.597316 0.587817" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.21619 -0.597316 0.587817 -0.267052 -0.622792 0.709461" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.21619 -0.597316 0.587817 -0.317764 -0.574519 0.616826" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.004" fromto="-0.21619 -0.597316 0.587817 -0.281023 -0.590747 0.707949" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="-0.0787515 -0.575784 0.487912 -0.182546 -0.506595 0.630192" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="-0.182546 -0.506595 0.630192 -0.204481 -0.426672 0.742214" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="-0.182546 -0.506595 0.630192 -0.24451 -0.506102 0.735358" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="-0.0787515 -0.575784 0.487912 -0.103374 -0.645197 0.66823" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.103374 -0.645197 0.66823 -0.154024 -0.627679 0.796525" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.103374 -0.645197 0.66823 -0.0570502 -0.678883 0.804477" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.27002 0.0742482 -0.65862 0.482511" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.00848528" fromto="0.0742482 -0.65862 0.482511 0.171859 -0.797878 0.528909" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.171859 -0.797878 0.528909 0.184861 -0.905547 0.580883" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.171859 -0.797878 0.528909 0.23407 -0.857377 0.635302" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.00489898" fromto="0.171859 -0.797878 0.528909 0.185161 -0.904706 0.590702" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.0742482 -0.65862 0.482511 0.0480915 -0.740972 0.662893" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="0.0480915 -0.740972 0.662893 0.0199741 -0.828967 0.742822" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="0.0480915 -0.740972 0.662893 -0.0182968 -0.808364 0.784397" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="0.0480915 -0.740972 0.662893 0.0226044 -0.736886 0.807071" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.196912 -0.496798 0.693899 0.0549836 -0.385846 0.686474" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0505632 0.0153125 0.001" pos="0.287914 -0.834755 0.611898" quat="0.973782 0.199441 0.0653334 0.0877669" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0785624 0.0255462 0.001" pos="0.331599 -0.478315 0.833259" quat="0.86759 0.107475 -0.19088 0.446431" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0674862 0.025374 0.001" pos="-0.181916 -0.36925 0.690391" quat="0.562833 -0.536432 -0.273909 0.566068" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0707167 0.0314153 0.001" pos="-0.297378 -0.548345 0.739213" quat="0.501948 0.266738 0.0888971 0.817922" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0695602 0.0283504 0.001" pos="-0.270022 -0.384119 0.715535" quat="0.258975 -0.191726 -0.239184 0.91595" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.117569 0.04814 0.001" pos="0.35699 -0.387726 0.802429" quat="0.807252 0.208336 0.00817574 0.552153" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0483492 0.0196395 0.001" pos="-0.0386123 -0.744571 0.802487" quat="0.0421047 -0.0528614 0.373178 -0.925295" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0534874 0.0229883 0.001" pos="-0.227675 -0.539489 0.68823" quat="0.823075 -0.00473726 -0.305111 0.478992" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.108241 0.0465005 0.001" pos="-0.26867 -0.730595 0.647809" quat="0.606684 0.154871 -0.180999 -0.758412" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0974048 0.0321517 0.001" pos="0.08691 -0.920192 0.601438" quat="0.288086 0.00460248 -0.589211 -0.754862" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.114251 0.0436217 0.001" pos="0.298084 -0.624402 0.792983" quat="0.765062 -0.00700074 -0.20092 -0.61177" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0511657 0.0168277 0.001" pos="-0.11894 -0.711229 0.760226" quat="0.380159 -0.236898 0.12869 -0.884759" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0990123 0.0352311 0.001" pos="0.0566133 -0.68003 0.795641" quat="0.99844 0.039842 0.0385515 -0.0065754" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0816682 0.0284462 0.001" pos="0.262719 -0.867847 0.608764" quat="0.918583 0.298679 -0.2585 0.0131402" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0573565 0.0214696 0.001" pos="-0.326365 -0.534939 0.669545" quat="0.343681 0.49931 0.0336917 0.79463" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0667864 0.0287788 0.001" pos="-0.0950561 -0.824397 0.761161" quat="0.087669 0.151813 -0.0789677 -0.981342" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.116934 0.0412327 0.001" pos="-0.314623 -0.478235 0.650913" quat="0.504662 0.0639629 0.118243 0.852786" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0452149 0.0194846 0.001" pos="-0.152606 -0.574142 0.762469" quat="0.623128 -0.0336828 -0.085536 0.776699" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0578543 0.0221112 0.001" pos="-0.178193 -0.532322 0.648307" quat="0.308351 -0.0898097 0.550085 -0.770883" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0740834 0.0261801 0.001" pos="0.46209 -0.417874 0.692235" quat="0.909781 -0.350784 0.0536588 -0.215335" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0989208 0.0309487 0.001" pos="-0.0650849 -0.343066 0.60568" quat="0.813718 -0.0494172 -0.102585 0.569997" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.12016 0.05 0.001" pos="0.368386 -0.623586 0.750394" quat="0.838873 -0.172544 0.200534 -0.475717" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.109701 0.0375585 0.001" pos="0.0702599 -0.897124 0.587924" quat="0.176154 -0.198099 0.282862 -0.9218" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.044415 0.018469 0.001" pos="0.144588 -0.910323 0.628336" quat="0.0737581 -0.401719 0.116608 -0.905309" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0855411 0.0322693 0.001" pos="0.336232 -0.300642 0.694174" quat="0.587826 0.183557 0.0916407 0.78254" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0427979 0.015 0.001" pos="0.105355 -0.304222 0.615748" quat="0.881912 -0.165775 0.0577699 0.437507" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0886257 0.0300252 0.001" pos="0.272916 -0.924721 0.63204" quat="0.943227 0.187593 -0.270499 -0.0442883" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0519028 0.0205165 0.001" pos="-0.332529 -0.633014 0.701905" quat="0.33898 0.0124297 0.0989515 -0.935493" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0842019 0.0280882 0.001" pos="-0.149971 -0.538108 0.74702" quat="0.638865 -0.00754022 -0.0634371 0.766662" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.115593 0.0472632 0.001" pos="-0.37506 -0.54667 0.508263" quat="0.113911 -0.459376 -0.0415762 0.879926" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0556573 0.0192644 0.001" pos="-0.205901 -0.360633 0.717213" quat="0.695613 -0.0771128 0.176667 0.692073" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0750117 0.0324599 0.001" pos="0.366067 -0.557512 0.731381" quat="0.862038 0.307573 0.137452 -0.378677" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0400622 0.0176538 0.001" pos="0.103807 -0.314543 0.605244" quat="0.917593 -0.0869643 0.105922 0.373149" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0533409 0.0188164 0.001" pos="-0.313247 -0.649272 0.706825" quat="0.481146 -0.0939873 0.0943003 -0.866471" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0501738 0.0221459 0.001" pos="0.385022 -0.401848 0.619657" quat="0.917902 0.080722 0.383655 0.0612247" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0470143 0.0165314 0.001" pos="-0.167469 -0.380028 0.559526" quat="0.207113 -0.173613 0.46551 -0.842771" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0640086 0.0192657 0.001" pos="0.237599 -0.934417 0.618134" quat="0.707397 -0.148081 0.285357 -0.62947" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.12279 0.0418666 0.001" pos="0.276249 -0.980114 0.589015" quat="0.572677 0.570173 -0.241561 -0.537208" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.12414 0.0451496 0.001" pos="-0.363482 -0.537026 0.668115" quat="0.279028 -0.0573998 -0.276271 0.917891" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0567273 0.0191802 0.001" pos="-0.0733051 -0.659104 0.766332" quat="0.87795 -0.284376 -0.285253 -0.258777" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0947187 0.0300604 0.001" pos="-0.033754 -0.727852 0.849532" quat="0.464922 0.423992 -0.0645016 0.774544" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0422883 0.0154665 0.001" pos="-0.105091 -0.385531 0.599388" quat="0.738435 -0.117477 -0.0327525 0.663204" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0503315 0.0214774 0.001" pos="0.125088 -0.336988 0.543852" quat="0.958684 0.118253 0.258575 -0.00898476" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.104037 0.0334069 0.001" pos="0.117891 -0.923275 0.669049" quat="0.132534 -0.455895 0.0293669 -0.87962" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.100094 0.0300464 0.001" pos="-0.317233 -0.403753 0.745119" quat="0.0899987 0.0455689 0.334236 0.937075" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0700137 0.0221739 0.001" pos="-0.315443 -0.505109 0.646331" quat="0.560728 0.260475 -0.0113256 0.785881" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0852139 0.0325887 0.001" pos="0.205869 -0.611112 0.765779" quat="0.574435 -0.156227 -0.0195488 -0.803265" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.11932 0.0431437 0.001" pos="0.469292 -0.346758 0.591017" quat="0.760002 -0.498146 0.256681 0.329182" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0939017 0.0306178 0.001" pos="0.161295 -0.340246 0.576981" quat="0.984973 0.11078 0.112534 0.0699393" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0502692 0.0165176 0.001" pos="-0.324092 -0.62758 0.682254" quat="0.0540978 0.0907871 -0.100626 -0.989295" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.124494 0.046465 0.001" pos="-0.148518 -0.47391 0.823066" quat="0.898057 0.0218179 -0.416789 0.138942" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.104932 0.034084 0.001" pos="0.351121 -0.269918 0.725023" quat="0.609346 0.0295535 -0.21998 0.761205" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.115815 0.0455716 0.001" pos="0.0532842 -0.188224 0.601275" quat="0.531615 -0.226374 -0.342452 0.740856" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0935579 0.0331495 0.001" pos="-0.0588986 -0.733924 0.852184" quat="0.514754 0.219141 -0.273425 0.78246" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.120841 0.0427493 0.001" pos="0.0708803 -0.964094 0.565461" quat="0.29729 -0.0160247 0.131986 -0.945485" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0700724 0.0247623 0.001" pos="0.227786 -0.89348 0.655798" quat="0.868054 0.0809011 -0.488702 0.033281" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0790919 0.0252586 0.001" pos="0.236535 -0.515353 0.8584" quat="0.30833 0.517858 -0.247454 0.758632" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.047738 0.021153 0.001" pos="-0.339403 -0.578743 0.673499" quat="-0.0338456 -0.549383 0.102285 -0.828596" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0546196 0.0240877 0.001" pos="-0.110577 -0.669261 0.847943" quat="0.253348 0.226706 -0.548699 0.763773" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0525233 0.0166107 0.001" pos="0.318654 -0.599926 0.768373" quat="0.865398 -0.00584912 0.244967 -0.437086" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0797881 0.0290782 0.001" pos="-0.172281 -0.56636 0.685739" quat="0.873057 -0.204871 -0.423155 0.12938" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0555361 0.0202421 0.001" pos="-0.119625 -0.569376 0.800445" quat="0.822317 -0.115134 -0.269588 0.48771" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0996885 0.0405688 0.001" pos="-0.213376 -0.430637 0.655593" quat="0.175188 0.175786 0.500841 0.829196" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0824222 0.0286376 0.001" pos="-0.129363 -0.733158 0.832972" quat="0.1748 -0.341971 0.438978 -0.81228" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.123274 0.05 0.001" pos="-0.0652359 -0.346811 0.688422" quat="0.395328 -0.608855 -0.297217 -0.620221" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0741647 0.0295015 0.001" pos="-0.0542026 -0.751219 0.743046" quat="0.761209 0.209501 -0.127504 -0.600344" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.119086 0.05 0.001" pos="0.271573 -0.916683 0.488191" quat="0.921711 0.0306752 0.247393 -0.297162" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0871998 0.036858 0.001" pos="0.127257 -0.263843 0.610211" quat="0.87801 -0.00204013 0.131643 0.460178" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.121021 0.047061 0.001" pos="-0.337253 -0.431345 0.771396" quat="0.0338164 -0.103926 -0.154245 -0.98197" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0959981 0.042918 0.001" pos="-0.309143 -0.725138 0.700843" quat="0.556962 0.0138393 0.0491029 -0.82897" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.042949 0.015 0.001" pos="-0.0341872 -0.845171 0.731979" quat="0.129692 0.115585 -0.193927 -0.965511" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0721953 0.0298044 0.001" pos="-0.257985 -0.428108 0.697897" quat="0.52172 0.0903409 0.0945523 0.843034" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0856679 0.0304647 0.001" pos="0.30745 -0.600017 0.782536" quat="0.778239 0.0588964 -0.194493 -0.594178" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.107691 0.0416179 0.001" pos="0.0867309 -0.906036 0.640157" quat="0.234194 -0.248758 -0.253591 -0.904966" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0992677 0.0300851 0.001" pos="0.440374 -0.42696 0.764824" quat="0.868761 0.114485 -0.197673 0.4394" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.116332 0.039238 0.001" pos="0.162388 -0.981706 0.482627" quat="0.649947 0.00608884 0.521006 -0.55325" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0540436 0.0199989 0.001" pos="-0.338284 -0.5097 0.604807" quat="0.592456 -0.0197458 0.120376 0.796314" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.101453 0.0359956 0.001" pos="0.380446 -0.574954 0.738131" quat="0.940254 -0.202439 0.263855 -0.0729417" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0507026 0.0165792 0.001" pos="0.240298 -0.875903 0.577403" quat="0.932024 0.308513 -0.175672 -0.07273" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.108261 0.0367612 0.001" pos="-0.379874 -0.56741 0.64439" quat="0.130052 -0.0963918 0.234615 0.958515" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0580035 0.0204115 0.001" pos="0.348638 -0.344202 0.728536" quat="0.563372 0.287869 -0.244252 0.734905" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0433426 0.0176025 0.001" pos="-0.268569 -0.677497 0.695741" quat="0.655001 0.0686864 -0.0932476 -0.7467" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.124615 0.0380786 0.001" pos="0.266355 -0.616959 0.821517" quat="0.502615 -0.51352 0.129245 -0.683353" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0560474 0.0240795 0.001" pos="-0.0852417 -0.548751 0.655186" quat="0.76853 -0.326294 0.120704 -0.536959" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0496976 0.0202091 0.001" pos="0.159754 -0.952565 0.555351" quat="0.451959 0.315236 0.0226548 -0.834174" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0785454 0.0237776 0.001" pos="-0.0978063 -0.770356 0.768297" quat="0.148525 0.0354547 0.174486 0.972748" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.112676 0.0413757 0.001" pos="0.232881 -0.975401 0.501918" quat="0.695704 0.458932 0.0881931 -0.545526" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.102956 0.0461062 0.001" pos="-0.300901 -0.36337 0.717522" quat="0.244919 -0.176927 -0.239231 0.922757" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.04822 0.0202621 0.001" pos="-0.22764 -0.597163 0.750653" quat="0.82257 0.35764 -0.26214 0.356028" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0742623 0.0311583 0.001" pos="-0.186013 -0.535758 0.790868" quat="0.854056 -0.252429 -0.345161 -0.296197" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0779395 0.0317996 0.001" pos="-0.231838 -0.529315 0.751731" quat="0.857902 0.0125359 -0.330256 0.393418" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0807904 0.0261554 0.001" pos="-0.331178 -0.506991 0.560252" quat="0.493281 -0.249432 0.108825 0.826205" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.103949 0.0345306 0.001" pos="0.429623 -0.593001 0.650491" quat="0.846523 -0.140663 0.35423 -0.371664" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0636046 0.0217577 0.001" pos="0.447766 -0.495392 0.678221" quat="0.959794 -0.123272 0.222386 0.118932" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0829114 0.035542 0.001" pos="-0.0140014 -0.598181 0.839414" quat="0.588743 0.610915 0.203845 0.488479" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0527084 0.0211192 0.001" pos="-0.212484 -0.658703 0.789678" quat="0.23011 -0.0103393 0.095426 -0.96842" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0509259 0.0221132 0.001" pos="0.202232 -0.933803 0.537936" quat="0.799582 0.0799162 0.358608 -0.47506" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.117059 0.05 0.001" pos="0.319215 -0.636441 0.711342" quat="0.82213 -0.239404 0.354951 -0.375231" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.10199 0.0332293 0.001" pos="-0.247568 -0.73626 0.724468" quat="0.738965 -0.177553 0.0505185 -0.647961" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.100355 0.0374373 0.001" pos="-0.291914 -0.728804 0.683895" quat="0.552674 0.223038 -0.265614 -0.757796" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.116796 0.0434458 0.001" pos="-0.0833937 -0.356683 0.675641" quat="0.639709 0.423488 -0.541562 0.343715" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0977147 0.0354021 0.001" pos="0.151765 -0.280209 0.595484" quat="0.885909 0.295804 0.237355 0.267073" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0540275 0.0238777 0.001" pos="-0.197578 -0.678084 0.790898" quat="0.370591 -0.108689 0.135809 -0.912362" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.109808 0.0381806 0.001" pos="-0.169792 -0.604695 0.748276" quat="0.903728 -0.127118 -0.395144 -0.104773" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0732597 0.026043 0.001" pos="0.0152145 -0.634895 0.793217" quat="0.855402 0.46241 0.0705423 0.222459" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.066481 0.0214099 0.001" pos="-0.18363 -0.389644 0.556777" quat="0.256109 0.0035458 -0.133764 -0.957342" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.108111 0.0343832 0.001" pos="0.290039 -0.496564 0.895451" quat="-0.0907337 0.65567 0.161938 0.731874" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.0492224 0.0191018 0.001" pos="0.249069 -0.916605 0.615514" quat="0.783151 -0.0587823 0.239567 -0.570812" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0723787 0.0259144 0.001" pos="-0.235749 -0.599907 0.782925" quat="0.129556 -0.124787 -0.301288 0.936413" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.0791703 0.0278422 0.001" pos="0.232358 -0.877755 0.639722" quat="0.881437 0.0131025 -0.468326 -0.0597341" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.108749 0.0475646 0.001" pos="-0.233171 -0.354197 0.509778" quat="0.0486062 0.198529 0.0404157 -0.978054" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.114918 0.0372884 0.001" pos="0.224313 -0.947948 0.541515" quat="0.765713 -0.0617656 0.23428 -0.595804" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0509942 0.0212814 0.001" pos="0.245683 -0.912477 0.57827" quat="0.983872 0.0741559 -0.0432697 -0.156921" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.108187 0.0424051 0.001" pos="0.287466 -0.399068 0.675783" quat="0.872071 0.203042 0.278661 0.347295" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.065506 0.0262419 0.001" pos="-0.0623924 -0.270557 0.499665" quat="0.747147 0.0856277 0.453596 0.478216" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.123808 0.0399805 0.001" pos="0.369228 -0.827791 0.624134" quat="0.985716 -0.123352 0.0268601 0.111478" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.103918 0.0415149 0.001" pos="-0.148308 -0.506211 0.708574" quat="0.497952 -0.37041 -0.20296 -0.757396" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0436156 0.0157371 0.001" pos="0.340385 -0.550079 0.708383" quat="0.460002 -0.45614 0.339504 -0.681962" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.108773 0.0437089 0.001" pos="-0.319986 -0.450472 0.744501" quat="0.0111743 -0.114598 0.102284 -0.988069" material="leaf"/>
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
    <body name="avocado" pos="0.0316331 -0.387186 0.600757" quat="0.987588 0.0847618 0.132232 -0">
      <geom name="avocado_body" type="ellipsoid" size="0.0211401 0.0211401 0.0263888" pos="0 0 -0.00964457" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0138735 0.0138735 0.0233501" pos="0 0 0.0126833" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0340334 1.95743e-05 0.00179939 0.0518098" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="1.95743e-05 0.00179939 0.0518098 7.82972e-05 0.00719756 0.0695862" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="7.82972e-05 0.00719756 0.0695862 0.000176169 0.0161945 0.0873625" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.016087 -0.0360848 0.594138" xyaxes="-0.998046 -0.062487 0 -0.00631545 0.100871 0.994879" fovy="69.4"/>
  </worldbody>
</mujoco>
