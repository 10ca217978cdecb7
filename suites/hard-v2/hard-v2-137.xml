<mujoco model="hard-v2-137">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.28705" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.28705 -0.00667554 -0.397059 0.483164" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.00667554 -0.397059 0.483164 -0.0593497 -0.382916 0.630204" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.0593497 -0.382916 0.630204 -0.0406865 -0.360289 0.749744" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.0593497 -0.382916 0.630204 -0.0585857 -0.376832 0.728981" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.0593497 -0.382916 0.630204 -0.125555 -0.358095 0.710346" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.00667554 -0.397059 0.483164 -0.0739783 -0.302504 0.557225" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.004" fromto="-0.0739783 -0.302504 0.557225 -0.0911046 -0.27186 0.636719" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.004" fromto="-0.0739783 -0.302504 0.557225 -0.132567 -0.268245 0.599683" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.004" fromto="-0.0739783 -0.302504 0.557225 -0.0953012 -0.260191 0.569819" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.0069282" fromto="-0.00667554 -0.397059 0.483164 -0.00104928 -0.285259 0.559869" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.004" fromto="-0.00104928 -0.285259 0.559869 0.00415356 -0.255281 0.565543" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.004" fromto="-0.00104928 -0.285259 0.559869 0.00608434 -0.25982 0.599256" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.004" fromto="-0.00104928 -0.285259 0.559869 -0.0223933 -0.258031 0.584933" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.012" fromto="0.01 -0.5 0.28705 -0.0292364 -0.616388 0.543836" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.00848528" fromto="-0.0292364 -0.616388 0.543836 -0.0131211 -0.754076 0.659308" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.006" fromto="-0.0131211 -0.754076 0.659308 -0.0216063 -0.848772 0.699612" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.006" fromto="-0.0131211 -0.754076 0.659308 -0.0584076 -0.828177 0.740722" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00848528" fromto="-0.0292364 -0.616388 0.543836 0.0117694 -0.657772 0.713797" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.006" fromto="0.0117694 -0.657772 0.713797 0.0168859 -0.628777 0.820315" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.006" fromto="0.0117694 -0.657772 0.713797 0.0301098 -0.735233 0.822069" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.012" fromto="0.01 -0.5 0.28705 0.149394 -0.535022 0.540437" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00848528" fromto="0.149394 -0.535022 0.540437 0.23627 -0.613262 0.740095" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.006" fromto="0.23627 -0.613262 0.740095 0.35215 -0.64897 0.83972" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.006" fromto="0.23627 -0.613262 0.740095 0.301567 -0.699035 0.833145" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00848528" fromto="0.149394 -0.535022 0.540437 0.188284 -0.60458 0.755793" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.188284 -0.60458 0.755793 0.22193 -0.582377 0.897038" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.188284 -0.60458 0.755793 0.254969 -0.658486 0.869468" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00489898" fromto="0.188284 -0.60458 0.755793 0.1939 -0.673421 0.879092" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.003" fromto="-0.0454096 -0.366015 0.719493 0.0484781 -0.330752 0.69816" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0699839 0.0304917 0.001" pos="-0.0847576 -0.200817 0.509937" quat="0.713956 -0.228692 0.305405 0.587107" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.111602 0.0390959 0.001" pos="0.430514 -0.701323 0.760875" quat="0.925522 -0.0357855 0.300321 -0.227896" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0499798 0.0171415 0.001" pos="0.139673 -0.684136 0.828585" quat="0.316957 0.00934585 -0.0352375 -0.947739" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.079352 0.0327961 0.001" pos="-0.0207451 -0.292821 0.734868" quat="0.804094 0.233278 0.0458096 0.5449" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.124122 0.05 0.001" pos="-0.0811624 -0.508405 0.753667" quat="0.6357 0.123487 -0.371274 -0.665426" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0638431 0.026194 0.001" pos="-0.127262 -0.409326 0.743564" quat="0.239599 -0.086193 -0.243825 -0.935795" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0887989 0.0308306 0.001" pos="-0.0815157 -0.292853 0.778009" quat="0.831155 0.146006 -0.315974 0.433618" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0870569 0.0375603 0.001" pos="0.0658312 -0.900879 0.707042" quat="0.941393 -0.205314 0.0195461 -0.266912" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.119185 0.0485169 0.001" pos="0.42962 -0.542104 0.863884" quat="0.887841 -0.020196 -0.111557 0.445966" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0459004 0.0155902 0.001" pos="0.0620393 -0.236403 0.593825" quat="0.968437 0.146721 0.0744151 0.187255" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0774271 0.0251321 0.001" pos="0.166509 -0.751017 0.843304" quat="0.5581 -0.209933 0.450302 -0.664591" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.0648316 0.028583 0.001" pos="-0.106982 -0.213978 0.50578" quat="0.529838 -0.382247 0.238668 0.718468" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.124361 0.05 0.001" pos="0.309436 -0.632844 0.945624" quat="0.916658 -0.272504 -0.28264 0.0747956" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.118986 0.0439437 0.001" pos="0.167209 -0.718578 0.950951" quat="0.101668 -0.402701 0.344285 -0.842" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0730888 0.028147 0.001" pos="-0.0956843 -0.840672 0.72245" quat="0.0547414 -0.246159 0.333709 -0.908321" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0946231 0.0285436 0.001" pos="0.123408 -0.634011 0.842543" quat="0.983015 0.141891 -0.116328 -0.00406278" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.0507211 0.0203774 0.001" pos="-0.0572653 -0.217135 0.634317" quat="0.833755 0.22966 0.10402 0.491212" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.0533523 0.0229247 0.001" pos="0.133096 -0.666113 0.908921" quat="0.148448 0.182771 -0.430379 0.871396" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0424281 0.0174288 0.001" pos="0.346216 -0.66955 0.827139" quat="0.928725 0.333068 -0.0155396 0.162154" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0575715 0.017372 0.001" pos="-0.0872701 -0.854948 0.691884" quat="0.186643 -0.0110744 0.022034 -0.982118" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0785842 0.0317184 0.001" pos="-0.137444 -0.793098 0.772799" quat="0.143795 0.221548 0.17104 0.949202" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0520713 0.0221192 0.001" pos="-0.142607 -0.315887 0.661909" quat="0.43273 -0.165699 0.0532662 0.884563" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.0758971 0.0333933 0.001" pos="0.0474699 -0.34952 0.745094" quat="0.994739 -0.0669011 -0.0371849 0.0680873" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.111553 0.0407682 0.001" pos="-0.0784858 -0.793029 0.82979" quat="0.272592 -0.0610965 -0.0505421 -0.958857" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.11426 0.0371325 0.001" pos="-0.061808 -0.264594 0.7553" quat="0.805511 -0.15874 -0.40432 0.403087" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0844864 0.0354679 0.001" pos="0.338652 -0.736158 0.885694" quat="0.64737 -0.114342 -0.230176 -0.717535" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0578667 0.0234288 0.001" pos="-0.102384 -0.24709 0.503324" quat="0.496505 -0.345532 0.305518 0.735356" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.114235 0.035043 0.001" pos="0.461453 -0.599205 0.791992" quat="0.851334 -0.445102 0.0774838 0.266667" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0498714 0.0207945 0.001" pos="0.0665262 -0.665961 0.828349" quat="0.935718 -0.114393 -0.165291 -0.28987" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.0766879 0.0294546 0.001" pos="-0.0862895 -0.283576 0.750857" quat="0.492791 0.14246 0.0810488 0.854572" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.113188 0.0454762 0.001" pos="0.216626 -0.565504 0.929182" quat="0.640792 0.431142 -0.160465 0.614616" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0835636 0.0337839 0.001" pos="0.306102 -0.533668 0.888625" quat="0.962015 -0.082047 -0.00058128 0.260374" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0789494 0.0352566 0.001" pos="0.367584 -0.739588 0.830547" quat="0.749147 0.202269 -0.124716 -0.618314" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.0407713 0.0182381 0.001" pos="-0.020544 -0.288727 0.634993" quat="0.459269 -0.251656 -0.461292 -0.716206" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.108443 0.0379996 0.001" pos="-0.0341876 -0.930741 0.684924" quat="0.725777 0.20343 0.0535852 -0.654975" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.116369 0.0420044 0.001" pos="-0.0138549 -0.157316 0.509664" quat="0.691266 0.0893658 0.411109 0.587498" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0662645 0.0268891 0.001" pos="-0.170417 -0.218975 0.548781" quat="0.481288 -0.144182 0.398781 0.767168" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0614229 0.0231598 0.001" pos="0.299897 -0.713646 0.841553" quat="0.783778 0.423834 -0.0123557 -0.453766" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.115288 0.0383046 0.001" pos="0.0186903 -0.466781 0.795667" quat="0.850844 -0.0627053 -0.170801 -0.492909" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.0891413 0.0379478 0.001" pos="0.220129 -0.478795 0.907667" quat="0.676582 0.183282 0.115231 0.703822" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0871288 0.0321052 0.001" pos="0.188562 -0.491851 0.861189" quat="0.62709 0.0613614 -0.0484228 0.775015" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.0413663 0.015 0.001" pos="0.219765 -0.611299 0.877232" quat="0.57165 0.255717 -0.443227 0.641386" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.106353 0.0404823 0.001" pos="-0.0580225 -0.789002 0.759508" quat="0.353988 0.219673 -0.392511 -0.819982" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.083409 0.0257291 0.001" pos="0.0792803 -0.697547 0.839548" quat="0.640919 -0.641624 0.0840556 -0.412887" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.0955368 0.0420013 0.001" pos="0.0384996 -0.837966 0.782153" quat="0.509869 0.527248 -0.284392 -0.617385" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0772788 0.0246093 0.001" pos="-0.0550841 -0.191081 0.621933" quat="0.787401 0.242585 0.171878 0.54001" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0870189 0.0272029 0.001" pos="0.387756 -0.618835 0.744753" quat="0.90679 -0.327963 0.215499 0.154051" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.0987483 0.0345547 0.001" pos="-0.0677436 -0.910673 0.619822" quat="0.526678 0.128645 0.465731 -0.699397" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.11927 0.0396969 0.001" pos="-0.108975 -0.181978 0.462491" quat="0.483404 -0.46029 0.123226 0.734349" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.0619981 0.0188457 0.001" pos="-0.0375936 -0.855835 0.626107" quat="0.469546 0.388438 0.116626 -0.784246" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0898365 0.0394533 0.001" pos="-0.0946556 -0.186948 0.575134" quat="0.527734 -0.395873 -0.359363 0.66003" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0933502 0.0410807 0.001" pos="0.00273854 -0.269379 0.690821" quat="0.953263 -0.156026 -0.256987 -0.0300538" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.0422936 0.015 0.001" pos="-0.0761439 -0.408335 0.73764" quat="0.494021 -0.0394672 -0.440088 -0.748805" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.048621 0.015849 0.001" pos="-0.0288217 -0.263689 0.62827" quat="0.965905 0.0461959 -0.184147 0.176023" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.0800557 0.0249091 0.001" pos="0.0560308 -0.886147 0.676103" quat="0.862305 -0.395822 0.207795 -0.237859" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.107316 0.034033 0.001" pos="0.199324 -0.753141 0.817574" quat="0.152282 -0.432673 0.715223 -0.527314" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0522333 0.0180246 0.001" pos="-0.0999099 -0.233364 0.631295" quat="0.567001 0.379783 -0.39392 0.615712" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.11976 0.0387826 0.001" pos="0.370064 -0.590168 0.836117" quat="0.885136 0.336171 -0.129785 0.294413" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.0997912 0.0414562 0.001" pos="0.268374 -0.804465 0.807501" quat="0.60186 0.0461258 0.103835 -0.790478" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.110936 0.033332 0.001" pos="-0.172067 -0.462913 0.762401" quat="0.414922 -0.378382 0.22742 -0.79558" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0572935 0.0232213 0.001" pos="-0.126489 -0.32387 0.672345" quat="0.329242 -0.383239 0.222243 -0.833868" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.0437022 0.015 0.001" pos="0.0662618 -0.692885 0.831183" quat="0.914235 -0.0986717 -0.347699 0.183149" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0645826 0.0210445 0.001" pos="0.0990009 -0.773248 0.81014" quat="0.88848 -0.378722 0.168352 -0.197054" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0662012 0.0267044 0.001" pos="0.170288 -0.747934 0.859055" quat="0.593371 0.0552324 0.114274 -0.79486" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.124017 0.0409628 0.001" pos="-0.118029 -0.452879 0.808737" quat="0.678938 -0.229512 -0.339188 -0.609359" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.0659285 0.0214904 0.001" pos="0.00543408 -0.868613 0.773264" quat="0.778026 -0.248472 -0.485073 -0.312476" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0501464 0.0159949 0.001" pos="0.159836 -0.589521 0.905212" quat="-0.0137023 -0.260897 0.146893 -0.954027" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.0829973 0.0286185 0.001" pos="-0.131594 -0.335215 0.757485" quat="0.218066 0.0983832 -0.400599 0.884471" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.124144 0.05 0.001" pos="-0.175078 -0.852522 0.679056" quat="0.190326 0.112486 0.318321 -0.921843" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0895022 0.0323245 0.001" pos="0.42954 -0.602303 0.794375" quat="0.949925 -0.132828 0.149855 0.239878" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0958528 0.0322281 0.001" pos="-0.190911 -0.311938 0.662971" quat="0.220542 -0.0267407 -0.441407 -0.869371" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0436248 0.019383 0.001" pos="0.218077 -0.666038 0.9144" quat="-0.106394 -0.417181 0.364924 -0.825512" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0682888 0.0242632 0.001" pos="0.35331 -0.744463 0.787413" quat="0.843162 -0.325779 0.38596 -0.184338" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0450034 0.0175271 0.001" pos="0.191739 -0.62978 0.909956" quat="0.396903 -0.354783 0.109196 -0.839448" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0690537 0.0235271 0.001" pos="-0.118038 -0.378204 0.765564" quat="0.0774042 -0.232269 0.031102 -0.969068" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0871249 0.0365793 0.001" pos="0.318647 -0.597347 0.811602" quat="0.933236 0.313536 0.0699766 0.160837" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0494785 0.0179605 0.001" pos="-0.145539 -0.238154 0.62908" quat="0.260597 0.0998946 0.53339 0.798502" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.114494 0.0404152 0.001" pos="-0.164437 -0.363542 0.766163" quat="-0.0144026 0.210077 0.134497 0.968282" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.10547 0.0436405 0.001" pos="-0.0111564 -0.148667 0.560198" quat="0.649332 -0.102947 0.0990288 0.746969" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.112559 0.0345813 0.001" pos="0.305494 -0.673588 0.901099" quat="0.920369 -0.0329799 -0.0978071 -0.377183" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0605641 0.0200993 0.001" pos="-0.0333385 -0.7293 0.857474" quat="0.0951058 0.282093 -0.293643 0.908379" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.118686 0.049981 0.001" pos="-0.244626 -0.271508 0.526854" quat="0.017352 0.283873 0.0155923 -0.958578" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0754268 0.0276113 0.001" pos="0.280787 -0.677798 0.879981" quat="0.990912 0.0521286 -0.101668 -0.0709854" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0501506 0.0159196 0.001" pos="0.00740648 -0.228214 0.621928" quat="0.66374 0.299534 -0.414279 0.545987" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0548262 0.0203019 0.001" pos="0.0339734 -0.562877 0.81181" quat="0.702024 0.362839 0.299753 0.53447" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.0466389 0.0184882 0.001" pos="-0.178149 -0.253906 0.560747" quat="0.269149 -0.240421 0.437967 0.823372" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0857868 0.0316621 0.001" pos="0.15047 -0.517083 0.907101" quat="0.361317 0.203308 0.0658954 0.90762" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0816726 0.0315551 0.001" pos="0.415982 -0.611046 0.784871" quat="0.928768 -0.253005 0.155774 0.221615" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0706728 0.0241072 0.001" pos="-0.0971214 -0.449117 0.750052" quat="0.521825 -0.0549654 -0.203839 -0.826515" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.0655435 0.0231374 0.001" pos="0.405809 -0.588961 0.84235" quat="0.830498 0.378657 0.153045 0.378773" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.0793245 0.0297926 0.001" pos="0.286966 -0.720252 0.789022" quat="0.727342 -0.0802772 -0.00563862 -0.681541" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.0599017 0.0241633 0.001" pos="0.182951 -0.698796 0.776438" quat="0.57577 0.347642 -0.209065 -0.709877" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.101595 0.0366 0.001" pos="-0.0983981 -0.910575 0.638721" quat="0.32473 0.253963 0.0837219 -0.907218" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0407971 0.018204 0.001" pos="0.19964 -0.706823 0.828809" quat="0.748151 -0.0793683 0.239071 -0.613853" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0523549 0.0172673 0.001" pos="0.0526396 -0.221768 0.573615" quat="0.866565 0.32743 0.2471 0.284247" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.104061 0.0316314 0.001" pos="0.106447 -0.198871 0.579559" quat="0.959372 -0.0328943 0.0769826 0.269438" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.0436443 0.0157018 0.001" pos="-0.0884151 -0.330287 0.678363" quat="0.361829 0.269954 0.337974 0.825819" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.0690335 0.0217368 0.001" pos="-0.16414 -0.237904 0.620057" quat="0.233294 -0.00308568 0.193446 0.952965" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.0732626 0.0226492 0.001" pos="-0.0677893 -0.213188 0.527103" quat="0.417485 -0.209966 0.29715 0.83266" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0451494 0.0176071 0.001" pos="0.27696 -0.558202 0.894767" quat="0.957596 -0.20115 -0.0233386 0.204947" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.111481 0.0377823 0.001" pos="-0.176531 -0.342425 0.744586" quat="0.0823248 0.16549 0.394527 0.900102" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.111234 0.0461573 0.001" pos="0.275999 -0.760604 0.848438" quat="0.909301 -0.0195424 0.0933243 -0.405068" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0454795 0.0183225 0.001" pos="0.285815 -0.700011 0.84122" quat="0.886409 -0.00585931 0.207074 -0.413963" material="leaf"/>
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
    <body name="avocado" pos="0.0340318 -0.33835 0.608639" quat="0.999962 0.00582202 -0.00651269 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0210613 0.0210613 0.023797" pos="0 0 -0.0043354" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.016893 0.016893 0.022431" pos="0 0 0.00570135" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0261324 0.0017345 0.000959839 0.0471652" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.0017345 0.000959839 0.0471652 0.00693798 0.00383936 0.068198" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00693798 0.00383936 0.068198 0.0156105 0.00863855 0.0892308" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.0169534 0.0426779 0.562156" xyaxes="-0.996048 -0.0888111 0 -0.00654205 0.0733715 0.997283" fovy="69.4"/>
  </worldbody>
</mujoco>
