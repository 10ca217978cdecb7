<mujoco model="hard-v2-187">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.305597" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.305597 -0.0616483 -0.581517 0.449431" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0616483 -0.581517 0.449431 -0.135975 -0.560445 0.540735" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.135975 -0.560445 0.540735 -0.170612 -0.529118 0.619731" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.135975 -0.560445 0.540735 -0.201724 -0.54179 0.563859" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.135975 -0.560445 0.540735 -0.192244 -0.578815 0.588191" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0616483 -0.581517 0.449431 -0.0646877 -0.611414 0.586244" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.0646877 -0.611414 0.586244 -0.0930151 -0.581143 0.668622" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.0646877 -0.611414 0.586244 -0.0540532 -0.658149 0.669199" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0616483 -0.581517 0.449431 -0.133454 -0.565923 0.565996" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.133454 -0.565923 0.565996 -0.166004 -0.529672 0.647111" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.133454 -0.565923 0.565996 -0.157346 -0.572245 0.647991" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.305597 0.048093 -0.600597 0.457666" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.048093 -0.600597 0.457666 0.0876247 -0.588488 0.571247" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00489898" fromto="0.0876247 -0.588488 0.571247 0.15536 -0.603637 0.635289" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0876247 -0.588488 0.571247 0.14236 -0.579358 0.622613" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.0069282" fromto="0.048093 -0.600597 0.457666 0.156787 -0.617285 0.530337" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.156787 -0.617285 0.530337 0.255637 -0.606879 0.545118" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="0.156787 -0.617285 0.530337 0.20736 -0.603248 0.611051" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.048093 -0.600597 0.457666 0.00672123 -0.697511 0.55525" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="0.00672123 -0.697511 0.55525 -0.0453787 -0.732775 0.640792" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="0.00672123 -0.697511 0.55525 0.0404054 -0.763309 0.629099" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="0.00672123 -0.697511 0.55525 0.0137572 -0.744299 0.636128" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.305597 0.0515048 -0.511875 0.445823" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.0069282" fromto="0.0515048 -0.511875 0.445823 0.0848062 -0.436088 0.513412" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0848062 -0.436088 0.513412 0.0995758 -0.354795 0.523789" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0848062 -0.436088 0.513412 0.0882217 -0.390983 0.582371" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.004" fromto="0.0848062 -0.436088 0.513412 0.10315 -0.405667 0.582602" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.0069282" fromto="0.0515048 -0.511875 0.445823 0.0541841 -0.556292 0.543574" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="0.0541841 -0.556292 0.543574 0.086149 -0.535556 0.601494" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.00489898" fromto="0.0541841 -0.556292 0.543574 0.0426972 -0.600478 0.607979" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="0.0515048 -0.511875 0.445823 0.058475 -0.554719 0.530012" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="0.058475 -0.554719 0.530012 0.103067 -0.545338 0.582113" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="0.058475 -0.554719 0.530012 0.0930822 -0.578943 0.581729" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.012" fromto="0.01 -0.5 0.305597 -0.0328795 -0.496792 0.498257" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="-0.0328795 -0.496792 0.498257 -0.0516337 -0.540682 0.626512" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.006" fromto="-0.0516337 -0.540682 0.626512 -0.102295 -0.522444 0.711777" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.006" fromto="-0.0516337 -0.540682 0.626512 -0.0832703 -0.517346 0.707123" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00848528" fromto="-0.0328795 -0.496792 0.498257 -0.0161154 -0.42262 0.614802" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0161154 -0.42262 0.614802 0.000302419 -0.348521 0.651042" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.00489898" fromto="-0.0161154 -0.42262 0.614802 0.0109207 -0.339384 0.671431" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00489898" fromto="-0.0161154 -0.42262 0.614802 -0.012852 -0.343556 0.659705" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.003" fromto="-0.0687405 -0.528063 0.670101 0.0451503 -0.375618 0.670667" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.105421 0.044337 0.001" pos="0.103559 -0.336479 0.711823" quat="0.962995 0.0370314 -0.259686 0.0619081" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.0941916 0.0378798 0.001" pos="-0.26267 -0.596688 0.512387" quat="0.186761 0.25946 0.248051 -0.914479" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0523678 0.0228395 0.001" pos="-0.02941 -0.712879 0.673018" quat="0.4035 0.148291 -0.568543 0.701396" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.089793 0.0359027 0.001" pos="0.299268 -0.669402 0.481472" quat="0.828089 -0.311908 0.425012 -0.190648" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0436656 0.0175794 0.001" pos="-0.00428329 -0.789389 0.656747" quat="0.296802 -0.176159 -0.258417 -0.902273" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.103843 0.0405548 0.001" pos="0.00568866 -0.476087 0.66045" quat="0.342285 0.249442 -0.171108 0.889574" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.110886 0.0337928 0.001" pos="-0.0473527 -0.828848 0.574466" quat="0.482992 0.0307326 0.0178145 -0.874904" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0667733 0.0229145 0.001" pos="0.170166 -0.538259 0.682123" quat="0.506338 0.57806 0.145774 0.623073" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.103707 0.0328537 0.001" pos="-0.0447521 -0.838962 0.59881" quat="0.590607 0.298458 -0.239592 -0.710424" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.104006 0.0419204 0.001" pos="0.171342 -0.614692 0.616343" quat="0.927227 0.105834 -0.130902 -0.334537" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0943349 0.0355935 0.001" pos="0.197998 -0.451276 0.612232" quat="0.956873 0.134695 -0.168943 -0.194191" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0948498 0.0412622 0.001" pos="0.255315 -0.557844 0.514176" quat="0.892403 -0.325589 0.0524667 0.307987" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.109699 0.0451549 0.001" pos="-0.265749 -0.488179 0.565463" quat="0.361624 -0.0677885 -0.084609 0.925999" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0459133 0.015778 0.001" pos="0.127478 -0.562121 0.563123" quat="0.911068 -0.387114 0.10598 -0.0941613" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.117926 0.0497988 0.001" pos="-0.135087 -0.62934 0.716781" quat="0.574651 -0.491599 -0.094756 -0.647401" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0696537 0.0244107 0.001" pos="-0.0980518 -0.608479 0.684456" quat="0.572104 -0.0166077 -0.276492 -0.771993" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0762185 0.0323346 0.001" pos="-0.105003 -0.469987 0.614602" quat="0.746424 0.424176 0.185552 0.478014" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.106213 0.0472077 0.001" pos="-0.10042 -0.637501 0.685637" quat="0.359231 0.357122 0.234948 0.829588" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.113226 0.038541 0.001" pos="-0.0379655 -0.759916 0.59901" quat="0.749406 0.136996 0.063689 -0.644644" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.09441 0.0402494 0.001" pos="-0.0334045 -0.53539 0.793006" quat="0.891919 0.0652858 -0.446608 -0.0275682" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0892768 0.036715 0.001" pos="-0.166726 -0.492549 0.65427" quat="0.190684 -0.0345866 0.329196 0.924161" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.069165 0.0262322 0.001" pos="0.0943532 -0.624738 0.677181" quat="-0.0854549 -0.578935 0.399807 -0.705469" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0457953 0.0178412 0.001" pos="0.139056 -0.626984 0.654433" quat="0.692069 -0.240333 -0.244141 -0.635355" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.112443 0.0462226 0.001" pos="-0.236967 -0.625192 0.672903" quat="0.41908 -0.0825842 -0.306587 -0.850621" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.109248 0.0478466 0.001" pos="0.313948 -0.561198 0.445506" quat="0.856213 -0.0522291 0.453177 0.242491" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.120888 0.0447788 0.001" pos="0.145476 -0.304067 0.410128" quat="0.820842 -0.0315906 0.49345 0.28588" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.120842 0.0396453 0.001" pos="0.12649 -0.841602 0.562619" quat="0.893268 -0.166136 0.305606 -0.284737" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0968559 0.0411405 0.001" pos="-0.142212 -0.686624 0.622623" quat="0.18145 -0.062858 -0.16168 0.967979" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.118087 0.0408688 0.001" pos="0.332255 -0.636317 0.579118" quat="0.962957 -0.204791 0.145444 -0.0980868" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0617402 0.019166 0.001" pos="-0.189694 -0.505538 0.643817" quat="0.485314 -0.136669 -0.406273 0.762059" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.11905 0.0357342 0.001" pos="-0.0417538 -0.581801 0.815609" quat="0.851947 -0.00179494 -0.454039 -0.26083" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0599173 0.026889 0.001" pos="-0.0430514 -0.682166 0.695613" quat="0.643553 0.314434 -0.258139 0.648332" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0954669 0.034414 0.001" pos="-0.0875177 -0.491521 0.681744" quat="0.754579 -0.552961 -0.351948 -0.0312471" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0646105 0.0271703 0.001" pos="0.0475476 -0.829762 0.588678" quat="0.577028 0.474023 -0.142377 -0.649669" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0704095 0.0294978 0.001" pos="-0.149944 -0.511175 0.63421" quat="0.122545 -0.164884 -0.0648194 0.976522" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0823115 0.0275534 0.001" pos="-0.0145119 -0.550721 0.665935" quat="0.26927 0.359358 -0.00524433 0.893492" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0415766 0.0152292 0.001" pos="-0.0476652 -0.561122 0.695889" quat="0.887169 -0.337217 -0.303566 0.0840465" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0962777 0.041551 0.001" pos="-0.156394 -0.419413 0.635571" quat="0.587282 -0.445288 -0.350073 0.578159" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0833427 0.029815 0.001" pos="0.188007 -0.358587 0.566663" quat="0.929717 -0.258958 0.0143415 0.261461" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0712644 0.0229588 0.001" pos="0.10315 -0.652769 0.585989" quat="0.911501 -0.0382454 0.0455871 -0.40697" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0960714 0.0384909 0.001" pos="0.13514 -0.675599 0.546721" quat="0.781555 0.280181 0.00182386 -0.557375" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0838953 0.0267652 0.001" pos="-0.100639 -0.656663 0.647586" quat="0.398308 0.0633088 -0.18261 0.896658" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0866967 0.0343412 0.001" pos="0.292983 -0.676809 0.589627" quat="0.88357 -0.0979116 -0.221289 -0.400936" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.0586276 0.0208166 0.001" pos="0.0670805 -0.658447 0.574795" quat="0.744499 0.306836 -0.0692332 -0.58888" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0551936 0.0168471 0.001" pos="-0.228044 -0.501575 0.630121" quat="0.154255 -0.185153 -0.316614 0.917431" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.104469 0.0399858 0.001" pos="0.129405 -0.71654 0.693632" quat="0.932946 0.0457406 -0.27854 0.22346" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.1169 0.0399172 0.001" pos="0.264961 -0.574265 0.571518" quat="0.966173 -0.0140237 0.230722 0.114373" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0821135 0.0298988 0.001" pos="0.0506446 -0.826285 0.604031" quat="0.726306 -0.406788 0.395907 -0.387634" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.0975166 0.0414708 0.001" pos="0.0967115 -0.592665 0.716525" quat="0.254767 -0.545003 -0.263783 -0.753979" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.117583 0.0429133 0.001" pos="-0.0798972 -0.625122 0.787671" quat="0.711329 -0.244572 -0.234842 -0.615666" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0685261 0.0294796 0.001" pos="0.198479 -0.672038 0.654286" quat="0.570078 -0.375257 -0.0263054 -0.730412" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0692851 0.0286117 0.001" pos="-0.149586 -0.455665 0.591059" quat="0.725609 0.176653 0.179655 0.64032" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0885693 0.0397542 0.001" pos="0.0516136 -0.74496 0.662749" quat="0.830593 0.360368 -0.42449 -0.00766292" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.10939 0.0328639 0.001" pos="0.199325 -0.69524 0.57346" quat="0.873247 0.0864878 0.138084 -0.459231" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.117755 0.0358335 0.001" pos="-0.228417 -0.508071 0.672911" quat="0.0160911 -0.157237 -0.246422 0.956187" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0835524 0.033987 0.001" pos="-0.122389 -0.450809 0.645773" quat="0.350593 0.304843 0.716946 0.519754" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0550044 0.0247148 0.001" pos="-0.110361 -0.575102 0.73595" quat="0.514231 -0.205121 -0.0693591 -0.829868" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0618564 0.0210155 0.001" pos="-0.235186 -0.492527 0.515276" quat="0.476897 -0.234255 0.267992 0.803663" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0671736 0.0219163 0.001" pos="-0.0332814 -0.603304 0.586854" quat="0.109989 0.0287681 -0.338362 -0.934123" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.042433 0.0185702 0.001" pos="0.252447 -0.57748 0.589192" quat="0.923546 0.252381 0.216565 0.190963" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0597014 0.0180732 0.001" pos="0.0726034 -0.785434 0.621675" quat="0.900986 0.292443 -0.0395292 -0.318023" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.086175 0.0356292 0.001" pos="0.0343444 -0.721412 0.689592" quat="0.881439 0.134935 -0.449065 0.0565509" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.123554 0.0387442 0.001" pos="-0.0150373 -0.386035 0.651699" quat="0.172709 0.210648 -0.382132 0.883048" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.119088 0.05 0.001" pos="-0.227295 -0.684723 0.644801" quat="0.480608 0.020507 -0.067981 -0.874056" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0888714 0.039723 0.001" pos="0.0144963 -0.541931 0.689011" quat="0.515905 0.313197 -0.310132 0.734553" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.106614 0.03904 0.001" pos="-0.00646775 -0.724845 0.725581" quat="0.427158 0.393244 -0.468947 0.66557" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0601491 0.0266084 0.001" pos="-0.019764 -0.78106 0.662984" quat="0.134506 -0.330037 0.143459 -0.923257" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0455941 0.0200706 0.001" pos="-0.0602107 -0.538313 0.63238" quat="0.808447 0.0690985 0.0157971 0.584285" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.119449 0.0421253 0.001" pos="0.0796157 -0.668542 0.725571" quat="0.860324 0.0690072 -0.358062 0.356191" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0675631 0.0298948 0.001" pos="0.179598 -0.378516 0.570823" quat="0.867748 0.462092 0.133455 0.125199" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0498815 0.0194062 0.001" pos="0.179131 -0.636084 0.586617" quat="0.918025 0.0388888 0.229058 -0.321327" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.103486 0.0331951 0.001" pos="0.183937 -0.476954 0.631903" quat="0.903995 -0.15397 -0.168572 -0.361483" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.109239 0.0415313 0.001" pos="0.0818439 -0.542297 0.710535" quat="0.775031 0.238481 -0.401559 0.425681" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0527214 0.021484 0.001" pos="0.00953188 -0.650374 0.654671" quat="0.979052 0.184569 -0.080537 -0.0300877" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0521013 0.0230063 0.001" pos="-0.0377806 -0.552417 0.734403" quat="0.883257 0.0276067 -0.404966 -0.234728" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0461527 0.0206129 0.001" pos="-0.101936 -0.695967 0.673285" quat="0.325883 -0.0479486 0.0363125 -0.943495" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0679574 0.0264746 0.001" pos="0.0621756 -0.798491 0.557555" quat="0.69673 0.480826 -0.01705 -0.532055" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0927938 0.0369262 0.001" pos="-0.170831 -0.676955 0.602091" quat="0.718943 -0.0370561 -0.149846 -0.677712" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0670873 0.0273978 0.001" pos="0.000929056 -0.648546 0.560269" quat="0.440869 0.165277 0.0245446 -0.881882" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0677 0.0236854 0.001" pos="-0.215396 -0.629418 0.642093" quat="0.340331 0.158318 -0.372226 -0.848857" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.103244 0.0397914 0.001" pos="0.241559 -0.529294 0.608452" quat="0.79646 0.493707 0.266307 0.225799" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113225 0.0418721 0.001" pos="0.226877 -0.391468 0.566365" quat="0.957983 -0.276203 -0.00171205 0.0773163" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0559095 0.0249834 0.001" pos="0.0727833 -0.466245 0.608238" quat="0.600287 -0.213097 -0.32703 0.698066" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0605428 0.0189888 0.001" pos="-0.162334 -0.554114 0.655541" quat="0.110396 -0.170321 -0.507612 0.837337" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.100814 0.0439892 0.001" pos="0.0079979 -0.855755 0.605189" quat="0.688907 -0.0232898 0.217254 -0.691133" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0813546 0.0257892 0.001" pos="0.191481 -0.375559 0.565433" quat="0.957177 0.224635 0.0967685 0.154878" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.044423 0.0165867 0.001" pos="-0.105571 -0.654999 0.698239" quat="-0.00720221 0.258985 0.118646 0.958539" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.120009 0.0441072 0.001" pos="0.0205281 -0.240619 0.58302" quat="0.724641 0.133316 0.511995 0.44157" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0939919 0.0324219 0.001" pos="-0.0711069 -0.522903 0.686819" quat="0.760182 -0.5546 -0.317352 -0.1176" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0920567 0.0403589 0.001" pos="0.138318 -0.6212 0.648793" quat="0.963111 -0.129197 -0.193197 -0.135647" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0810907 0.0316988 0.001" pos="-0.107362 -0.784298 0.593599" quat="0.354523 0.116273 0.219804 -0.901377" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0682812 0.0270553 0.001" pos="0.163255 -0.358487 0.578111" quat="0.965263 0.142038 0.0286492 0.217422" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114954 0.0459461 0.001" pos="0.0707032 -0.685172 0.66748" quat="0.985894 0.110297 -0.0394903 -0.119534" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0508252 0.016719 0.001" pos="-0.229706 -0.506994 0.517173" quat="0.508499 -0.055309 0.614161 0.600979" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.119035 0.05 0.001" pos="-0.125275 -0.662463 0.645968" quat="0.627701 -0.467051 -0.0677011 -0.619089" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.102553 0.0329148 0.001" pos="-0.233893 -0.565686 0.460734" quat="0.140989 0.382313 0.208338 -0.889131" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.121834 0.05 0.001" pos="-0.294913 -0.605704 0.490555" quat="0.209312 0.309017 -0.11357 -0.92076" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0941339 0.0336211 0.001" pos="0.0848333 -0.290273 0.543459" quat="0.683993 -0.132494 0.0956404 0.710952" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.120237 0.0377934 0.001" pos="-0.0486055 -0.628649 0.718355" quat="0.6709 -0.0681354 -0.558083 0.483523" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0618751 0.0192443 0.001" pos="-0.227314 -0.570904 0.647659" quat="0.249042 -0.0538721 -0.171774 -0.951614" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0883864 0.0325307 0.001" pos="-0.191282 -0.478227 0.646313" quat="0.548104 -0.0333482 -0.248803 0.797851" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.042696 0.015 0.001" pos="-0.109445 -0.528608 0.613507" quat="0.931367 -0.0957867 -0.33019 0.119815" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.047978 0.0188373 0.001" pos="0.0932849 -0.58707 0.636859" quat="0.929159 0.152718 -0.319815 0.105157" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0676284 0.0260726 0.001" pos="-0.136122 -0.512677 0.617565" quat="0.164605 -0.14402 0.082336 0.972309" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.0828715 0.0256031 0.001" pos="-0.0512495 -0.627856 0.606155" quat="0.13781 0.0325443 -0.162961 -0.976418" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0659995 0.0267433 0.001" pos="-0.0399684 -0.699364 0.666843" quat="0.143738 0.40006 0.168526 0.88932" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0424721 0.0174193 0.001" pos="-0.213428 -0.503206 0.527632" quat="0.493032 -0.243236 0.167038 0.818446" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.12046 0.0476095 0.001" pos="0.192146 -0.486338 0.683885" quat="0.80692 -0.101101 -0.313657 0.490182" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0445854 0.015 0.001" pos="0.0609433 -0.317838 0.49748" quat="0.386986 -0.161446 0.201135 0.885281" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.086375 0.0384983 0.001" pos="0.0618413 -0.341964 0.731335" quat="0.862692 0.243483 -0.41538 0.154721" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0464523 0.0208086 0.001" pos="0.0971686 -0.780644 0.613167" quat="0.965019 -0.174888 0.155698 -0.117943" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0766998 0.0238145 0.001" pos="-0.149759 -0.515943 0.620675" quat="0.0714599 -0.176693 -0.23226 0.953797" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.0785023 0.0344611 0.001" pos="-0.166462 -0.550922 0.693461" quat="0.158808 0.0175815 -0.123444 -0.979404" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0902899 0.0316773 0.001" pos="-0.0490968 -0.825773 0.600705" quat="0.54689 -0.342979 0.508468 -0.569857" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0767605 0.0253269 0.001" pos="-0.055619 -0.55402 0.784195" quat="0.868041 0.029014 -0.460696 -0.182816" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0926659 0.0342175 0.001" pos="0.284122 -0.548934 0.565104" quat="0.905198 -0.28183 0.064078 0.311581" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.0856635 0.0258783 0.001" pos="0.0777603 -0.301553 0.542213" quat="0.669682 -0.0410262 0.190032 0.71675" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0872282 0.0282145 0.001" pos="-0.0166631 -0.735716 0.62016" quat="0.834164 -0.0307028 0.176775 -0.521515" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.116452 0.0498637 0.001" pos="-0.142703 -0.451136 0.693969" quat="0.711097 -0.213302 -0.423566 0.519071" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0420328 0.015 0.001" pos="0.100219 -0.589571 0.616192" quat="0.570495 -0.409822 -0.0514134 -0.709886" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0657412 0.0205233 0.001" pos="-0.089229 -0.570221 0.656309" quat="0.409734 0.415775 -0.103231 0.805352" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.083891 0.0294658 0.001" pos="-0.0886988 -0.653877 0.67428" quat="0.353277 0.361593 0.248346 0.826299" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.0737501 0.0266761 0.001" pos="-0.142139 -0.446663 0.620527" quat="0.801288 0.0707686 0.00888578 0.594012" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0400213 0.0169846 0.001" pos="-0.0193281 -0.295984 0.656308" quat="0.365047 -0.30308 -0.308134 0.824582" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0934123 0.0308165 0.001" pos="0.184902 -0.527806 0.563552" quat="0.983376 0.113086 0.137261 0.0366371" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.0737331 0.0307757 0.001" pos="-0.0418657 -0.284281 0.607482" quat="0.452825 -0.242144 0.0788231 0.854461" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0612093 0.0187816 0.001" pos="-0.254209 -0.597041 0.563188" quat="0.390548 -0.0558973 0.141237 -0.907965" material="leaf"/>
    <geom name="obstacle_board" type="box" size="0.005 0.065 0.3" pos="-0.0735555 -0.327593 0.3" quat="0.930373 0 0 -0.366614" material="board"/>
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
    <body name="avocado" pos="0.0364445 -0.367593 0.592611" quat="0.991126 -0.0290891 0.129707 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0194657 0.0194657 0.0224623" pos="0 0 -0.00410829" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0156004 0.0156004 0.0211679" pos="0 0 0.00540269" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0245706 -0.00128844 -0.00139754 0.0420716" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00128844 -0.00139754 0.0420716 -0.00515376 -0.00559016 0.0595726" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.00515376 -0.00559016 0.0595726 -0.011596 -0.0125779 0.0770736" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="0.00733609 -0.059394 0.620465" xyaxes="-0.998211 -0.0597966 0 0.00609259 -0.101706 0.994796" fovy="69.4"/>
  </worldbody>
</mujoco>
