<mujoco model="hard-v1-018">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.264478" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.264478 0.0962823 -0.586776 0.490164" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.00848528" fromto="0.0962823 -0.586776 0.490164 0.231621 -0.573566 0.619423" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.00489898" fromto="0.231621 -0.573566 0.619423 0.332314 -0.522089 0.707362" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.00489898" fromto="0.231621 -0.573566 0.619423 0.336781 -0.591541 0.682075" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.00489898" fromto="0.231621 -0.573566 0.619423 0.335907 -0.591196 0.658232" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.00848528" fromto="0.0962823 -0.586776 0.490164 0.243151 -0.647031 0.604821" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.006" fromto="0.243151 -0.647031 0.604821 0.38699 -0.689764 0.640629" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.006" fromto="0.243151 -0.647031 0.604821 0.355283 -0.62278 0.685011" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.012" fromto="0.01 -0.5 0.264478 0.0827397 -0.469662 0.420923" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00848528" fromto="0.0827397 -0.469662 0.420923 0.151119 -0.369344 0.473687" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="0.151119 -0.369344 0.473687 0.171069 -0.28738 0.529966" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.00489898" fromto="0.151119 -0.369344 0.473687 0.186361 -0.276089 0.475536" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.00489898" fromto="0.151119 -0.369344 0.473687 0.221068 -0.317149 0.495793" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.00848528" fromto="0.0827397 -0.469662 0.420923 0.0872375 -0.371814 0.519448" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00489898" fromto="0.0872375 -0.371814 0.519448 0.0820364 -0.279466 0.552056" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.00489898" fromto="0.0872375 -0.371814 0.519448 0.149173 -0.304045 0.579947" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.00489898" fromto="0.0872375 -0.371814 0.519448 0.123036 -0.280278 0.56303" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.012" fromto="0.01 -0.5 0.264478 0.00227336 -0.426736 0.434064" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.0069282" fromto="0.00227336 -0.426736 0.434064 -0.0623126 -0.32712 0.507401" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.004" fromto="-0.0623126 -0.32712 0.507401 -0.125276 -0.277541 0.563152" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.004" fromto="-0.0623126 -0.32712 0.507401 -0.0572804 -0.235716 0.567538" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.004" fromto="-0.0623126 -0.32712 0.507401 -0.131407 -0.257014 0.524029" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.0069282" fromto="0.00227336 -0.426736 0.434064 0.0470603 -0.31946 0.515475" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.004" fromto="0.0470603 -0.31946 0.515475 0.0359409 -0.224553 0.537715" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.004" fromto="0.0470603 -0.31946 0.515475 0.0622677 -0.227995 0.522495" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.004" fromto="0.0470603 -0.31946 0.515475 0.104756 -0.282628 0.573125" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.0069282" fromto="0.00227336 -0.426736 0.434064 -0.0464374 -0.323017 0.495192" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="-0.0464374 -0.323017 0.495192 -0.0987707 -0.265571 0.517689" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.00489898" fromto="-0.0464374 -0.323017 0.495192 -0.106323 -0.241669 0.503504" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.012" fromto="0.01 -0.5 0.264478 -0.0395184 -0.510312 0.429962" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.0069282" fromto="-0.0395184 -0.510312 0.429962 -0.0611921 -0.530068 0.56505" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00489898" fromto="-0.0611921 -0.530068 0.56505 -0.118293 -0.575022 0.644811" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.00489898" fromto="-0.0611921 -0.530068 0.56505 -0.0471943 -0.527786 0.65694" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.0069282" fromto="-0.0395184 -0.510312 0.429962 -0.128891 -0.483693 0.490922" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00489898" fromto="-0.128891 -0.483693 0.490922 -0.197585 -0.460836 0.493524" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.128891 -0.483693 0.490922 -0.173703 -0.439946 0.539658" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.0069282" fromto="-0.0395184 -0.510312 0.429962 -0.0848328 -0.443408 0.498775" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0848328 -0.443408 0.498775 -0.0859855 -0.400757 0.553601" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.00489898" fromto="-0.0848328 -0.443408 0.498775 -0.156098 -0.410842 0.526694" material="bark"/>
    <geom name="branch_39" type="capsule" size="0.012" fromto="0.01 -0.5 0.264478 -0.0284937 -0.587187 0.470329" material="bark"/>
    <geom name="branch_40" type="capsule" size="0.00848528" fromto="-0.0284937 -0.587187 0.470329 -0.0307305 -0.637255 0.614017" material="bark"/>
    <geom name="branch_41" type="capsule" size="0.00489898" fromto="-0.0307305 -0.637255 0.614017 -0.0337234 -0.629725 0.709856" material="bark"/>
    <geom name="branch_42" type="capsule" size="0.00489898" fromto="-0.0307305 -0.637255 0.614017 -0.0430895 -0.629131 0.725712" material="bark"/>
    <geom name="branch_43" type="capsule" size="0.00489898" fromto="-0.0307305 -0.637255 0.614017 0.00322013 -0.70758 0.694355" material="bark"/>
    <geom name="branch_44" type="capsule" size="0.00848528" fromto="-0.0284937 -0.587187 0.470329 -0.0982901 -0.725243 0.55446" material="bark"/>
    <geom name="branch_45" type="capsule" size="0.006" fromto="-0.0982901 -0.725243 0.55446 -0.185112 -0.763771 0.623853" material="bark"/>
    <geom name="branch_46" type="capsule" size="0.006" fromto="-0.0982901 -0.725243 0.55446 -0.100459 -0.801143 0.645053" material="bark"/>
    <geom name="branch_47" type="capsule" size="0.003" fromto="-0.0332459 -0.630927 0.694566 0.00182495 -0.330716 0.672073" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.072831 0.030885 0.001" pos="0.0186119 -0.266908 0.502846" quat="0.29694 -0.200843 0.0950932 0.92868" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.105956 0.0342397 0.001" pos="0.0545047 -0.207508 0.604127" quat="0.979858 0.0443824 -0.148661 0.125733" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.123633 0.05 0.001" pos="0.317947 -0.716661 0.687534" quat="0.712141 -0.28865 0.0962811 -0.632666" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.0527039 0.0227763 0.001" pos="0.0461605 -0.225293 0.590957" quat="0.462911 0.578554 -0.143916 0.655955" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0826548 0.0346805 0.001" pos="0.263977 -0.257802 0.419164" quat="0.942058 0.0996147 0.31339 0.066252" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0443626 0.0164399 0.001" pos="-0.209093 -0.486984 0.447744" quat="0.000728814 0.462008 -0.338854 -0.819589" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0836879 0.0353694 0.001" pos="-0.151728 -0.204808 0.442783" quat="0.426669 -0.463681 0.133452 0.764947" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.108115 0.0443839 0.001" pos="0.148439 -0.214416 0.503738" quat="0.728404 -0.158144 0.208928 0.633061" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0464375 0.0199999 0.001" pos="0.0816598 -0.243871 0.58883" quat="0.389776 0.121488 -0.278403 0.869372" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0646925 0.0270484 0.001" pos="-0.207758 -0.71014 0.563651" quat="0.170696 -0.203548 -0.244656 0.93251" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0881683 0.0270864 0.001" pos="0.00892849 -0.635326 0.754186" quat="0.762111 0.102044 -0.529941 0.357683" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0929344 0.0326098 0.001" pos="-0.108018 -0.702284 0.734366" quat="0.345856 -0.188195 0.0951227 -0.914285" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.10133 0.0313527 0.001" pos="-0.153476 -0.534202 0.703798" quat="-0.0480856 -0.202178 0.353337 -0.912121" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0580125 0.0235579 0.001" pos="0.138841 -0.24393 0.495791" quat="0.494522 -0.00903061 -0.302803 0.814664" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0471398 0.0183335 0.001" pos="0.124634 -0.330658 0.620589" quat="0.230389 -0.652401 -0.211048 -0.690473" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.047388 0.0208133 0.001" pos="-0.0656716 -0.187334 0.529054" quat="0.657454 -0.0224645 0.448451 0.605096" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0529875 0.0176586 0.001" pos="0.217672 -0.256938 0.418307" quat="0.795911 -0.31112 0.398704 0.332814" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0912495 0.0351813 0.001" pos="0.283325 -0.353498 0.428615" quat="0.928809 -0.203341 0.30857 -0.0273872" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0677154 0.0259467 0.001" pos="-0.0432486 -0.709591 0.723018" quat="0.670567 -0.173169 -0.0512508 -0.719532" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0975095 0.0435954 0.001" pos="0.213213 -0.22309 0.45313" quat="0.759859 0.35246 0.499141 0.221914" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0819209 0.0354618 0.001" pos="-0.0316223 -0.328951 0.522645" quat="0.872718 -0.134888 0.0776879 0.462745" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0748119 0.023168 0.001" pos="-0.173299 -0.406419 0.453245" quat="0.549124 -0.0941033 0.368566 0.744155" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.112527 0.0358861 0.001" pos="0.0924071 -0.198035 0.454461" quat="0.35194 -0.6456 -0.132157 0.664736" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.083095 0.0297234 0.001" pos="-0.166116 -0.258704 0.556512" quat="0.120544 0.27879 -0.211394 0.929009" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.0517188 0.0168483 0.001" pos="-0.159914 -0.592805 0.59893" quat="0.270684 0.162298 0.26792 -0.910279" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0672227 0.0285387 0.001" pos="-0.0562785 -0.55383 0.685199" quat="0.61777 -0.0538448 -0.183496 0.762752" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0545268 0.0225171 0.001" pos="0.110523 -0.29637 0.598664" quat="0.821152 -0.121382 -0.545928 0.113749" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0567663 0.0209622 0.001" pos="-0.140262 -0.76894 0.668376" quat="0.769057 -0.140366 -0.564029 -0.265933" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0746203 0.0226315 0.001" pos="0.109519 -0.234499 0.493058" quat="0.663862 -0.167584 0.344887 0.642072" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0623981 0.0244859 0.001" pos="0.37255 -0.69197 0.675916" quat="0.882266 -0.00126134 -0.067976 -0.465816" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.116891 0.0448912 0.001" pos="-0.0528823 -0.17729 0.539089" quat="0.789786 -0.0749645 -0.178813 0.581932" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0889821 0.0326895 0.001" pos="0.0308236 -0.183275 0.63117" quat="0.378487 0.57501 -0.104894 0.717711" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.117565 0.0484593 0.001" pos="0.306672 -0.276214 0.465085" quat="0.952738 0.286151 0.0634068 0.0799222" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0955518 0.038219 0.001" pos="-0.0507685 -0.76698 0.617274" quat="0.585308 0.0633615 0.14248 -0.795675" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.10454 0.0459608 0.001" pos="0.347686 -0.606081 0.544428" quat="0.787227 -0.432996 0.427396 0.100598" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.0601926 0.0256933 0.001" pos="0.139366 -0.236833 0.495798" quat="0.481651 0.100897 -0.104642 0.864224" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0610927 0.0231244 0.001" pos="-0.136588 -0.627091 0.596466" quat="0.476651 0.256228 -0.0398405 -0.839979" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.102353 0.0397828 0.001" pos="-0.149749 -0.182782 0.502134" quat="0.496962 -0.359139 -0.0800439 0.785901" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0703839 0.0300961 0.001" pos="0.0928073 -0.18233 0.587047" quat="0.799987 0.199429 -0.365307 0.432204" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0875555 0.030798 0.001" pos="0.124044 -0.204676 0.491569" quat="0.462805 0.0586937 -0.059408 0.882517" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0742841 0.0273172 0.001" pos="-0.176601 -0.783886 0.679347" quat="0.110145 0.244876 -0.239928 0.932919" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.100817 0.0397149 0.001" pos="-0.208865 -0.377125 0.423486" quat="0.522164 -0.335744 0.0723459 0.780632" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0876855 0.0343508 0.001" pos="-0.000803799 -0.190672 0.501967" quat="0.883635 0.0218889 0.285421 0.370466" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.120779 0.0446682 0.001" pos="-0.089488 -0.176911 0.536077" quat="0.191241 0.00907429 0.0627567 0.979493" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.123058 0.0416931 0.001" pos="-0.0246218 -0.236669 0.628556" quat="0.10135 0.321631 0.191453 0.921752" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0855173 0.0309638 0.001" pos="-0.00891866 -0.24258 0.573742" quat="0.120808 0.181578 0.426466 0.877816" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0945444 0.0393261 0.001" pos="-0.253696 -0.695403 0.587533" quat="0.285395 -0.0684285 0.0699174 0.953404" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.113378 0.0455436 0.001" pos="-0.131672 -0.539975 0.724676" quat="0.383265 0.040672 -0.0437325 0.921706" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.105964 0.0396961 0.001" pos="0.202467 -0.270338 0.48272" quat="0.939754 0.00286313 0.282802 0.192033" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.102346 0.0378107 0.001" pos="0.293788 -0.374738 0.441494" quat="0.875861 0.411759 0.112594 -0.225042" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0731029 0.0317879 0.001" pos="0.350452 -0.548651 0.75781" quat="0.728544 0.216358 -0.450965 0.468021" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.101901 0.0414806 0.001" pos="-0.166856 -0.245163 0.580959" quat="0.0308544 0.389188 0.199855 0.898687" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.112414 0.0421584 0.001" pos="0.425743 -0.748309 0.746955" quat="0.79545 0.139037 -0.557974 -0.19129" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.0537169 0.0178732 0.001" pos="-0.175501 -0.292256 0.499451" quat="0.121136 0.137737 0.0724622 -0.980359" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0924211 0.0372204 0.001" pos="-0.114102 -0.565671 0.684862" quat="0.336277 0.0810469 -0.0203178 0.938049" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0561825 0.0229866 0.001" pos="-0.129644 -0.256542 0.456932" quat="0.476545 -0.311993 0.439257 0.694707" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.110389 0.0410379 0.001" pos="-0.127224 -0.34988 0.647536" quat="0.392238 -0.467269 -0.223151 -0.760271" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.112885 0.05 0.001" pos="-0.140003 -0.906069 0.588124" quat="0.578119 0.102488 0.197739 -0.784967" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.101897 0.0414731 0.001" pos="0.360723 -0.686022 0.721928" quat="0.772841 -0.0941375 -0.284376 -0.559451" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.107839 0.0451667 0.001" pos="0.385943 -0.787321 0.584367" quat="0.791656 -0.110833 0.315788 -0.51115" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.106486 0.0396821 0.001" pos="0.0679696 -0.548561 0.641134" quat="0.990675 0.0974549 -0.0543664 -0.0781712" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0475023 0.0152208 0.001" pos="-0.0879708 -0.190492 0.537216" quat="0.374511 -0.337976 -0.123497 0.854554" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.109405 0.0378991 0.001" pos="0.356874 -0.660926 0.567657" quat="0.858849 0.122985 0.293366 -0.401485" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.117543 0.0443588 0.001" pos="-0.25717 -0.464208 0.463372" quat="0.213833 0.236681 0.0377936 -0.947011" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0480411 0.0206225 0.001" pos="0.329825 -0.641373 0.647189" quat="0.816154 -0.196109 0.263631 -0.475323" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0900607 0.0277946 0.001" pos="0.214107 -0.254681 0.514149" quat="0.896179 0.0908903 0.369919 0.227514" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.109692 0.0401043 0.001" pos="0.40829 -0.59073 0.67232" quat="0.90742 -0.0864712 -0.23926 0.334463" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0989424 0.0439879 0.001" pos="0.364428 -0.591193 0.792074" quat="0.743649 -0.296491 -0.291036 -0.523811" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.053501 0.0221728 0.001" pos="-0.104233 -0.29007 0.618926" quat="0.715359 -0.200343 -0.64033 -0.195199" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0461461 0.0191001 0.001" pos="0.383433 -0.51597 0.674373" quat="0.942244 -0.173735 0.267405 0.102406" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0788219 0.0276704 0.001" pos="-0.111082 -0.880645 0.599862" quat="0.605359 0.275963 0.00391524 -0.746572" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.111029 0.0426712 0.001" pos="0.328965 -0.53866 0.765521" quat="0.647223 0.175016 -0.380948 0.636672" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0873926 0.0276239 0.001" pos="0.253284 -0.252383 0.533651" quat="0.825697 0.420474 -0.176649 0.331995" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.124483 0.0475743 0.001" pos="-0.00451102 -0.758098 0.755925" quat="0.712842 -0.310761 0.0418119 -0.627324" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.104904 0.0375258 0.001" pos="-0.206535 -0.276927 0.46636" quat="-0.0223341 0.223877 -0.303893 -0.925759" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0805712 0.0342759 0.001" pos="-0.182478 -0.849796 0.638753" quat="0.264053 0.0343626 -0.0006109 -0.963896" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.115514 0.0462948 0.001" pos="-0.207643 -0.621877 0.568937" quat="0.192416 0.267947 -0.14349 -0.933055" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.0520174 0.016661 0.001" pos="-0.07197 -0.184104 0.527399" quat="0.624172 0.0286217 0.506917 0.593823" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.105711 0.0435573 0.001" pos="0.329003 -0.698125 0.636838" quat="0.806632 0.0798892 -0.0336894 -0.58466" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.113494 0.0426317 0.001" pos="-0.0823106 -0.148444 0.418397" quat="0.715704 -0.284969 0.225204 0.596527" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.124249 0.05 0.001" pos="-0.13439 -0.338957 0.62464" quat="0.637133 0.255073 -0.366173 0.628424" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.113522 0.0412036 0.001" pos="-0.073547 -0.190528 0.642341" quat="0.748716 0.375062 -0.147874 0.5262" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0401381 0.0166809 0.001" pos="-0.146725 -0.291599 0.485122" quat="0.0410018 0.303573 -0.0112743 -0.951859" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0989982 0.0345802 0.001" pos="0.364808 -0.701057 0.685564" quat="0.793718 0.0429393 -0.0586376 -0.603929" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.109531 0.03823 0.001" pos="0.0411971 -0.199311 0.515049" quat="0.917553 0.245197 0.206238 0.235458" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.073818 0.0233896 0.001" pos="0.104548 -0.177553 0.566006" quat="0.939878 0.0403941 -0.159182 0.299431" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.121805 0.0463415 0.001" pos="-0.0637926 -0.161587 0.487338" quat="0.789461 0.0421064 0.164104 0.589956" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0892407 0.0315041 0.001" pos="0.269178 -0.290493 0.539318" quat="0.991146 -0.0744187 -0.09826 0.0493522" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.124024 0.0455921 0.001" pos="-0.114271 -0.413753 0.699405" quat="0.449044 0.239346 0.112364 0.853491" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.115452 0.0466085 0.001" pos="0.0732621 -0.186949 0.642749" quat="0.731113 0.31356 -0.37411 0.47665" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.112015 0.0346438 0.001" pos="-0.0790157 -0.51772 0.674168" quat="0.489405 0.274572 0.279373 0.77913" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.107266 0.0329956 0.001" pos="0.092064 -0.248324 0.441646" quat="0.559999 -0.46542 0.125423 0.673835" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.0450273 0.0171429 0.001" pos="-0.182174 -0.26428 0.492832" quat="0.0182445 0.277132 -0.155973 -0.947912" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0651477 0.0208725 0.001" pos="0.142296 -0.257925 0.519033" quat="0.739654 0.170159 0.462197 0.45862" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.108514 0.0444752 0.001" pos="0.344979 -0.682842 0.727475" quat="0.767338 -0.121445 -0.311062 -0.547434" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.055736 0.0199578 0.001" pos="0.36703 -0.642685 0.622142" quat="0.839498 -0.160558 0.369028 -0.36508" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0786642 0.028197 0.001" pos="-0.0972662 -0.17836 0.53964" quat="0.782173 0.133561 -0.0188672 0.608285" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0626548 0.022199 0.001" pos="0.00601963 -0.564678 0.724676" quat="0.854001 0.163026 -0.0174776 0.49376" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0872461 0.0381817 0.001" pos="-0.13842 -0.216719 0.488115" quat="0.54184 -0.182279 0.234767 0.786173" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0913685 0.0354028 0.001" pos="0.215584 -0.291688 0.532003" quat="0.93534 0.33453 0.105209 0.0464699" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.122184 0.0371345 0.001" pos="-0.287667 -0.417658 0.470247" quat="0.123637 -0.234828 0.0999239 0.95895" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.105017 0.0360828 0.001" pos="-0.217888 -0.255 0.529854" quat="-0.0106704 -0.116076 0.312074 -0.94288" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.124415 0.0476143 0.001" pos="0.391285 -0.725624 0.77198" quat="0.71699 -0.339176 -0.156618 -0.58852" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.0465893 0.0163416 0.001" pos="0.387291 -0.66171 0.655777" quat="0.885674 -0.303384 0.256227 -0.240597" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.119365 0.0442906 0.001" pos="0.278749 -0.319976 0.548165" quat="0.961427 0.240498 0.101253 -0.0869904" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0964241 0.0375399 0.001" pos="-0.143753 -0.23761 0.42496" quat="0.0986026 -0.491389 -0.190882 0.844025" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0479641 0.0172691 0.001" pos="0.309302 -0.468229 0.710907" quat="0.520218 0.384266 0.295627 0.703077" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.044808 0.015 0.001" pos="0.153073 -0.305527 0.55222" quat="0.949901 0.240501 0.0783578 -0.183598" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.0988586 0.0326796 0.001" pos="-0.216301 -0.258575 0.448171" quat="0.0338043 0.355039 0.0693943 -0.931659" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.088974 0.0279144 0.001" pos="0.389638 -0.572373 0.576721" quat="0.90236 0.140718 0.40673 0.0227087" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0648733 0.0269046 0.001" pos="0.102388 -0.27504 0.510171" quat="0.616752 -0.289528 -0.0420045 0.730771" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0847187 0.0303125 0.001" pos="-0.0343475 -0.430984 0.677141" quat="0.699973 0.272861 0.109028 0.650921" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.113628 0.0408714 0.001" pos="-0.217214 -0.233563 0.568178" quat="0.0717253 0.252593 -0.146098 0.953786" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0407126 0.0167894 0.001" pos="0.033805 -0.221303 0.485232" quat="0.416375 -0.527532 0.0555421 0.738415" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.093507 0.0286776 0.001" pos="0.127793 -0.227215 0.474809" quat="0.742771 -0.0899385 0.423367 0.510845" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0787345 0.033301 0.001" pos="-0.159093 -0.409438 0.434333" quat="0.255552 -0.380986 0.228232 0.858751" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.122884 0.0434451 0.001" pos="-0.2473 -0.527272 0.635377" quat="0.169549 -0.0586671 -0.135386 0.974414" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.0891495 0.0293242 0.001" pos="-0.204421 -0.250256 0.469588" quat="0.0119326 0.17004 -0.1744 -0.969809" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.1015 0.0404255 0.001" pos="0.426848 -0.775827 0.572978" quat="0.813405 -0.0971404 0.405402 -0.405691" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0404455 0.0153411 0.001" pos="0.284278 -0.619423 0.691971" quat="0.642083 -0.301127 -0.276988 -0.648328" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0507268 0.0167418 0.001" pos="-0.0165499 -0.573101 0.659633" quat="0.796586 -0.0176673 -0.142476 0.58723" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.0543996 0.0181286 0.001" pos="0.0237785 -0.186884 0.480822" quat="0.498981 -0.403962 0.22802 0.732011" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.116951 0.0490628 0.001" pos="0.434286 -0.782028 0.559011" quat="0.599181 0.565863 -0.0184398 -0.566075" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0794942 0.0257447 0.001" pos="0.34373 -0.567119 0.789239" quat="0.520168 -0.541087 -0.174996 -0.637202" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.0459791 0.0181423 0.001" pos="-0.0597243 -0.772301 0.671778" quat="0.90745 0.085521 -0.374002 0.1713" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.045225 0.0159228 0.001" pos="-0.0934134 -0.568694 0.699291" quat="0.827065 -0.150052 -0.540605 -0.0345546" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.0471482 0.0164437 0.001" pos="-0.0137211 -0.23366 0.611406" quat="0.831383 -0.399359 -0.357515 -0.146619" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0538594 0.0201197 0.001" pos="0.318244 -0.53417 0.611615" quat="0.873534 -0.256812 0.0730387 0.407003" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.0784632 0.030708 0.001" pos="0.246745 -0.320931 0.498937" quat="0.925958 0.325941 -0.0826789 0.171837" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0960723 0.038643 0.001" pos="-0.211966 -0.364293 0.449607" quat="0.618513 0.11336 0.435271 0.644306" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.0512213 0.0199387 0.001" pos="-0.135593 -0.218309 0.535396" quat="0.634856 -0.138066 0.16892 0.74119" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.0535293 0.0163224 0.001" pos="-0.0868781 -0.251106 0.46694" quat="0.486909 -0.518458 -0.0488958 0.701235" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0933344 0.0307195 0.001" pos="0.357567 -0.664674 0.784892" quat="0.671753 -0.243491 -0.514328 -0.474265" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0597036 0.0182356 0.001" pos="-0.0782109 -0.627744 0.679034" quat="0.873883 -0.0550357 -0.238157 -0.420215" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.108406 0.0362193 0.001" pos="-0.129751 -0.747453 0.752238" quat="0.0398785 0.616224 0.306119 0.724547" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.104738 0.0450113 0.001" pos="-0.198463 -0.286669 0.514176" quat="0.0264846 -0.0661084 0.1861 -0.979946" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.0946649 0.0353571 0.001" pos="0.164596 -0.202286 0.462525" quat="0.604425 -0.328519 0.105529 0.718059" material="leaf"/>
    <geom name="leaf_137" type="ellipsoid" size="0.110743 0.0355495 0.001" pos="-0.0164824 -0.747461 0.735247" quat="0.764852 0.0776963 -0.282317 -0.573813" material="leaf"/>
    <geom name="leaf_138" type="ellipsoid" size="0.0527131 0.0227687 0.001" pos="0.205936 -0.259181 0.474671" quat="0.533238 -0.416336 -0.280331 0.680982" material="leaf"/>
    <geom name="leaf_139" type="ellipsoid" size="0.102224 0.0459213 0.001" pos="0.122051 -0.195884 0.42201" quat="0.451751 -0.161283 0.199845 0.854383" material="leaf"/>
    <geom name="leaf_140" type="ellipsoid" size="0.122623 0.0453499 0.001" pos="0.143533 -0.189003 0.462685" quat="0.720935 -0.237376 0.315395 0.569588" material="leaf"/>
    <geom name="leaf_141" type="ellipsoid" size="0.0996768 0.0344367 0.001" pos="0.152531 -0.243261 0.472398" quat="0.651669 0.0865907 0.142817 0.739887" material="leaf"/>
    <geom name="leaf_142" type="ellipsoid" size="0.0792832 0.0315843 0.001" pos="-0.122284 -0.493712 0.677079" quat="0.547019 0.238472 -0.302176 0.743365" material="leaf"/>
    <geom name="leaf_143" type="ellipsoid" size="0.0434954 0.015 0.001" pos="-0.156878 -0.45919 0.585218" quat="0.695498 -0.255924 -0.589827 -0.320765" material="leaf"/>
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
    <body name="avocado" pos="0.00507902 -0.343932 0.586703" quat="0.997907 -0.0535 0.0363341 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0197862 0.0197862 0.0293504" pos="0 0 -0.00299155" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0174358 0.0174358 0.0284079" pos="0 0 0.00393409" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.030342 -0.00105418 0.000448547 0.0488384" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="-0.00105418 0.000448547 0.0488384 -0.0042167 0.00179419 0.0673348" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="-0.0042167 0.00179419 0.0673348 -0.00948758 0.00403692 0.0858312" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.00113008 0.00586847 0.559637" xyaxes="-0.999842 -0.0177476 0 -0.00136893 0.0771211 0.997021" fovy="69.4"/>
  </worldbody>
</mujoco>
