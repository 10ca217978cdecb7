<mujoco model="hard-v2-065">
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
    <geom name="trunk" type="capsule" size="0.012" fromto="0.01 -0.5 0.03 0.01 -0.5 0.290226" material="bark"/>
    <geom name="branch_0" type="capsule" size="0.012" fromto="0.01 -0.5 0.290226 -0.0671588 -0.544835 0.438543" material="bark"/>
    <geom name="branch_1" type="capsule" size="0.0069282" fromto="-0.0671588 -0.544835 0.438543 -0.160106 -0.507442 0.496732" material="bark"/>
    <geom name="branch_2" type="capsule" size="0.004" fromto="-0.160106 -0.507442 0.496732 -0.206681 -0.451782 0.506822" material="bark"/>
    <geom name="branch_3" type="capsule" size="0.004" fromto="-0.160106 -0.507442 0.496732 -0.211449 -0.451921 0.532116" material="bark"/>
    <geom name="branch_4" type="capsule" size="0.004" fromto="-0.160106 -0.507442 0.496732 -0.234862 -0.489477 0.510263" material="bark"/>
    <geom name="branch_5" type="capsule" size="0.0069282" fromto="-0.0671588 -0.544835 0.438543 -0.159415 -0.590078 0.483893" material="bark"/>
    <geom name="branch_6" type="capsule" size="0.00489898" fromto="-0.159415 -0.590078 0.483893 -0.230356 -0.588815 0.485977" material="bark"/>
    <geom name="branch_7" type="capsule" size="0.00489898" fromto="-0.159415 -0.590078 0.483893 -0.201462 -0.625293 0.524864" material="bark"/>
    <geom name="branch_8" type="capsule" size="0.0069282" fromto="-0.0671588 -0.544835 0.438543 -0.0780704 -0.55834 0.548568" material="bark"/>
    <geom name="branch_9" type="capsule" size="0.00489898" fromto="-0.0780704 -0.55834 0.548568 -0.102881 -0.586501 0.627713" material="bark"/>
    <geom name="branch_10" type="capsule" size="0.00489898" fromto="-0.0780704 -0.55834 0.548568 -0.103967 -0.529493 0.606871" material="bark"/>
    <geom name="branch_11" type="capsule" size="0.012" fromto="0.01 -0.5 0.290226 0.0173261 -0.672896 0.498385" material="bark"/>
    <geom name="branch_12" type="capsule" size="0.0069282" fromto="0.0173261 -0.672896 0.498385 -0.0274751 -0.839825 0.583745" material="bark"/>
    <geom name="branch_13" type="capsule" size="0.004" fromto="-0.0274751 -0.839825 0.583745 -0.0471558 -0.960012 0.601077" material="bark"/>
    <geom name="branch_14" type="capsule" size="0.004" fromto="-0.0274751 -0.839825 0.583745 -0.0810552 -0.966899 0.607932" material="bark"/>
    <geom name="branch_15" type="capsule" size="0.004" fromto="-0.0274751 -0.839825 0.583745 -0.0123901 -0.944206 0.636218" material="bark"/>
    <geom name="branch_16" type="capsule" size="0.0069282" fromto="0.0173261 -0.672896 0.498385 -0.00208585 -0.736619 0.66022" material="bark"/>
    <geom name="branch_17" type="capsule" size="0.00489898" fromto="-0.00208585 -0.736619 0.66022 0.0402197 -0.758214 0.773623" material="bark"/>
    <geom name="branch_18" type="capsule" size="0.00489898" fromto="-0.00208585 -0.736619 0.66022 -0.0572804 -0.764043 0.760697" material="bark"/>
    <geom name="branch_19" type="capsule" size="0.0069282" fromto="0.0173261 -0.672896 0.498385 -0.0144848 -0.83826 0.550635" material="bark"/>
    <geom name="branch_20" type="capsule" size="0.00489898" fromto="-0.0144848 -0.83826 0.550635 -0.0120196 -0.947099 0.550168" material="bark"/>
    <geom name="branch_21" type="capsule" size="0.00489898" fromto="-0.0144848 -0.83826 0.550635 -0.0611269 -0.940048 0.572849" material="bark"/>
    <geom name="branch_22" type="capsule" size="0.012" fromto="0.01 -0.5 0.290226 0.126464 -0.522064 0.526256" material="bark"/>
    <geom name="branch_23" type="capsule" size="0.00848528" fromto="0.126464 -0.522064 0.526256 0.155369 -0.522869 0.712993" material="bark"/>
    <geom name="branch_24" type="capsule" size="0.00489898" fromto="0.155369 -0.522869 0.712993 0.216959 -0.517 0.816988" material="bark"/>
    <geom name="branch_25" type="capsule" size="0.00489898" fromto="0.155369 -0.522869 0.712993 0.180976 -0.46271 0.824341" material="bark"/>
    <geom name="branch_26" type="capsule" size="0.00489898" fromto="0.155369 -0.522869 0.712993 0.227641 -0.504858 0.835127" material="bark"/>
    <geom name="branch_27" type="capsule" size="0.00848528" fromto="0.126464 -0.522064 0.526256 0.209056 -0.599588 0.662162" material="bark"/>
    <geom name="branch_28" type="capsule" size="0.006" fromto="0.209056 -0.599588 0.662162 0.275274 -0.586299 0.74886" material="bark"/>
    <geom name="branch_29" type="capsule" size="0.006" fromto="0.209056 -0.599588 0.662162 0.264172 -0.677215 0.745852" material="bark"/>
    <geom name="branch_30" type="capsule" size="0.012" fromto="0.01 -0.5 0.290226 0.00872883 -0.427231 0.442739" material="bark"/>
    <geom name="branch_31" type="capsule" size="0.00848528" fromto="0.00872883 -0.427231 0.442739 0.0728547 -0.362462 0.530672" material="bark"/>
    <geom name="branch_32" type="capsule" size="0.006" fromto="0.0728547 -0.362462 0.530672 0.0984814 -0.304168 0.549019" material="bark"/>
    <geom name="branch_33" type="capsule" size="0.006" fromto="0.0728547 -0.362462 0.530672 0.0867783 -0.30358 0.557805" material="bark"/>
    <geom name="branch_34" type="capsule" size="0.00848528" fromto="0.00872883 -0.427231 0.442739 -0.0500819 -0.346292 0.500604" material="bark"/>
    <geom name="branch_35" type="capsule" size="0.00489898" fromto="-0.0500819 -0.346292 0.500604 -0.10507 -0.306662 0.557528" material="bark"/>
    <geom name="branch_36" type="capsule" size="0.00489898" fromto="-0.0500819 -0.346292 0.500604 -0.0435796 -0.302025 0.53259" material="bark"/>
    <geom name="branch_37" type="capsule" size="0.00489898" fromto="-0.0500819 -0.346292 0.500604 -0.102779 -0.306763 0.510829" material="bark"/>
    <geom name="branch_38" type="capsule" size="0.003" fromto="0.155369 -0.522869 0.712993 3.61709e-05 -0.369439 0.662153" material="bark"/>
    <geom name="leaf_0" type="ellipsoid" size="0.0598707 0.0205929 0.001" pos="-0.067823 -0.265337 0.604307" quat="0.843727 -0.115067 -0.438454 0.287476" material="leaf"/>
    <geom name="leaf_1" type="ellipsoid" size="0.100222 0.0361613 0.001" pos="-0.10018 -0.21488 0.444726" quat="0.541185 -0.448234 -0.0631738 0.70867" material="leaf"/>
    <geom name="leaf_2" type="ellipsoid" size="0.0981464 0.0297592 0.001" pos="0.085302 -0.474737 0.874731" quat="0.253333 -0.168361 -0.760736 -0.573374" material="leaf"/>
    <geom name="leaf_3" type="ellipsoid" size="0.103586 0.0445389 0.001" pos="-0.0294614 -0.842328 0.819798" quat="0.443062 -0.0994818 -0.24723 -0.855965" material="leaf"/>
    <geom name="leaf_4" type="ellipsoid" size="0.0538188 0.0166167 0.001" pos="-0.0489127 -0.981555 0.650697" quat="0.755993 -0.263998 -0.281471 -0.528728" material="leaf"/>
    <geom name="leaf_5" type="ellipsoid" size="0.0728899 0.0327801 0.001" pos="-0.138 -0.906312 0.603869" quat="0.059175 -0.052575 -0.0190196 -0.996681" material="leaf"/>
    <geom name="leaf_6" type="ellipsoid" size="0.0684837 0.0300404 0.001" pos="-0.00727171 -0.96732 0.621559" quat="0.803863 0.367459 -0.339049 -0.322215" material="leaf"/>
    <geom name="leaf_7" type="ellipsoid" size="0.0619759 0.0195315 0.001" pos="0.195758 -0.539395 0.828777" quat="0.783971 0.226851 -0.506043 -0.279014" material="leaf"/>
    <geom name="leaf_8" type="ellipsoid" size="0.0916234 0.0291039 0.001" pos="-0.117563 -0.689021 0.608764" quat="0.585524 -0.283107 0.414933 -0.636272" material="leaf"/>
    <geom name="leaf_9" type="ellipsoid" size="0.0574133 0.0173075 0.001" pos="-0.0519772 -0.825139 0.720396" quat="0.57186 0.272437 -0.286721 -0.718711" material="leaf"/>
    <geom name="leaf_10" type="ellipsoid" size="0.0534679 0.0192944 0.001" pos="0.164037 -0.303533 0.541911" quat="0.995225 0.0771903 0.0426637 0.0418101" material="leaf"/>
    <geom name="leaf_11" type="ellipsoid" size="0.068835 0.0211036 0.001" pos="-0.232131 -0.440959 0.433013" quat="0.262137 -0.460962 0.159729 0.832638" material="leaf"/>
    <geom name="leaf_12" type="ellipsoid" size="0.0983148 0.0332909 0.001" pos="-0.140075 -0.997281 0.519732" quat="0.363149 0.305887 0.389256 -0.789326" material="leaf"/>
    <geom name="leaf_13" type="ellipsoid" size="0.0907021 0.0324578 0.001" pos="-0.0183837 -0.954313 0.739592" quat="0.528988 -0.440128 -0.49699 -0.52864" material="leaf"/>
    <geom name="leaf_14" type="ellipsoid" size="0.0926336 0.0330583 0.001" pos="0.126087 -0.522697 0.886483" quat="0.255127 -0.44714 0.0292467 -0.856809" material="leaf"/>
    <geom name="leaf_15" type="ellipsoid" size="0.0812782 0.0250094 0.001" pos="0.0052716 -0.764001 0.833887" quat="0.880581 0.222322 -0.405717 0.10268" material="leaf"/>
    <geom name="leaf_16" type="ellipsoid" size="0.123916 0.05 0.001" pos="0.254289 -0.634858 0.837704" quat="0.605594 -0.55228 0.245244 -0.517783" material="leaf"/>
    <geom name="leaf_17" type="ellipsoid" size="0.1025 0.0332505 0.001" pos="-0.0319058 -0.837684 0.821462" quat="0.434217 -0.0673622 -0.339828 -0.831526" material="leaf"/>
    <geom name="leaf_18" type="ellipsoid" size="0.0766106 0.0252053 0.001" pos="-0.00148734 -0.974066 0.531889" quat="0.539689 0.65054 -0.00117776 -0.534353" material="leaf"/>
    <geom name="leaf_19" type="ellipsoid" size="0.0908939 0.0377657 0.001" pos="-0.0800221 -1.00234 0.588088" quat="0.396356 0.182347 0.0758518 -0.896603" material="leaf"/>
    <geom name="leaf_20" type="ellipsoid" size="0.0752795 0.028616 0.001" pos="-0.276735 -0.558801 0.522306" quat="0.402457 -0.014979 -0.179954 -0.897452" material="leaf"/>
    <geom name="leaf_21" type="ellipsoid" size="0.0939877 0.0349593 0.001" pos="-0.00136052 -0.597945 0.64817" quat="0.89251 0.343771 -0.291753 -0.0112962" material="leaf"/>
    <geom name="leaf_22" type="ellipsoid" size="0.1103 0.0430428 0.001" pos="-0.194482 -0.252315 0.488594" quat="0.204206 -0.318602 -0.0902386 0.921222" material="leaf"/>
    <geom name="leaf_23" type="ellipsoid" size="0.118529 0.0358872 0.001" pos="0.0223082 -0.197806 0.522286" quat="0.43637 -0.156044 -0.0859841 0.881951" material="leaf"/>
    <geom name="leaf_24" type="ellipsoid" size="0.102039 0.0447311 0.001" pos="0.308599 -0.502709 0.67572" quat="0.864184 -0.219278 0.015629 0.452614" material="leaf"/>
    <geom name="leaf_25" type="ellipsoid" size="0.0622264 0.0257312 0.001" pos="-0.131536 -0.639678 0.579764" quat="0.486315 0.103685 0.0124588 -0.867521" material="leaf"/>
    <geom name="leaf_26" type="ellipsoid" size="0.0915034 0.0399383 0.001" pos="-0.27568 -0.57288 0.390925" quat="0.293637 -0.448328 0.339434 0.773022" material="leaf"/>
    <geom name="leaf_27" type="ellipsoid" size="0.0861055 0.0341204 0.001" pos="0.0980042 -0.47441 0.875674" quat="-0.00783927 -0.315765 0.131484 -0.939651" material="leaf"/>
    <geom name="leaf_28" type="ellipsoid" size="0.0489447 0.0200554 0.001" pos="0.0895348 -0.744743 0.730264" quat="0.996245 -0.0557434 0.0414335 0.0516862" material="leaf"/>
    <geom name="leaf_29" type="ellipsoid" size="0.054406 0.0163621 0.001" pos="0.308754 -0.645246 0.788367" quat="0.698025 0.57787 -0.0982822 0.411301" material="leaf"/>
    <geom name="leaf_30" type="ellipsoid" size="0.0582478 0.0185317 0.001" pos="-0.159684 -0.544609 0.647304" quat="0.288965 0.169582 0.0877475 0.938105" material="leaf"/>
    <geom name="leaf_31" type="ellipsoid" size="0.0966313 0.0421502 0.001" pos="-0.238212 -0.690591 0.448214" quat="0.509164 0.118889 0.377096 -0.764471" material="leaf"/>
    <geom name="leaf_32" type="ellipsoid" size="0.0539109 0.0205895 0.001" pos="-0.0206798 -0.96538 0.621904" quat="0.846767 0.236943 -0.309042 -0.362405" material="leaf"/>
    <geom name="leaf_33" type="ellipsoid" size="0.120516 0.037095 0.001" pos="0.0530784 -1.02674 0.551382" quat="0.853786 0.11392 0.311544 -0.401264" material="leaf"/>
    <geom name="leaf_34" type="ellipsoid" size="0.0976819 0.0295998 0.001" pos="0.313471 -0.566619 0.807097" quat="0.954503 -0.0981143 0.0872671 -0.267736" material="leaf"/>
    <geom name="leaf_35" type="ellipsoid" size="0.107474 0.0380355 0.001" pos="0.028417 -1.02463 0.553355" quat="0.512037 0.635935 -0.0533861 -0.574939" material="leaf"/>
    <geom name="leaf_36" type="ellipsoid" size="0.0645511 0.0238727 0.001" pos="-0.0788187 -0.911165 0.49965" quat="0.228314 0.419032 0.0715205 -0.875882" material="leaf"/>
    <geom name="leaf_37" type="ellipsoid" size="0.0952062 0.0359161 0.001" pos="-0.211668 -0.584526 0.623119" quat="0.334039 0.56658 -0.141003 0.739948" material="leaf"/>
    <geom name="leaf_38" type="ellipsoid" size="0.0781011 0.0299466 0.001" pos="0.181718 -0.288669 0.511897" quat="0.965406 0.13592 0.213005 0.0643826" material="leaf"/>
    <geom name="leaf_39" type="ellipsoid" size="0.120002 0.0416799 0.001" pos="0.0158122 -0.723581 0.866744" quat="0.509007 0.715276 -0.120319 0.463481" material="leaf"/>
    <geom name="leaf_40" type="ellipsoid" size="0.0674717 0.0259287 0.001" pos="0.224307 -0.686869 0.8174" quat="0.291249 -0.416514 -0.394714 -0.765435" material="leaf"/>
    <geom name="leaf_41" type="ellipsoid" size="0.112172 0.0442077 0.001" pos="0.242841 -0.63655 0.851781" quat="0.738488 -0.237472 0.0176104 -0.630819" material="leaf"/>
    <geom name="leaf_42" type="ellipsoid" size="0.0450822 0.0150519 0.001" pos="0.223564 -0.501852 0.825763" quat="0.947881 -0.0171591 -0.211663 -0.237539" material="leaf"/>
    <geom name="leaf_43" type="ellipsoid" size="0.116194 0.05 0.001" pos="-0.326182 -0.485869 0.50651" quat="0.0860776 0.00229152 -0.106047 -0.990626" material="leaf"/>
    <geom name="leaf_44" type="ellipsoid" size="0.107992 0.0479032 0.001" pos="-0.316196 -0.46495 0.453395" quat="-0.0114299 0.228181 -0.267882 -0.935971" material="leaf"/>
    <geom name="leaf_45" type="ellipsoid" size="0.0462703 0.015 0.001" pos="0.0833473 -0.718983 0.76307" quat="0.9197 -0.234995 -0.123458 0.289289" material="leaf"/>
    <geom name="leaf_46" type="ellipsoid" size="0.0737258 0.0329562 0.001" pos="-0.230156 -0.48502 0.426217" quat="0.20421 -0.457242 0.178418 0.846991" material="leaf"/>
    <geom name="leaf_47" type="ellipsoid" size="0.097723 0.0375991 0.001" pos="-0.152331 -0.999798 0.593216" quat="0.168852 0.0704989 -0.19574 -0.963434" material="leaf"/>
    <geom name="leaf_48" type="ellipsoid" size="0.120519 0.0396073 0.001" pos="0.0419834 -0.995515 0.545297" quat="0.887026 -0.0490254 0.0905038 -0.4501" material="leaf"/>
    <geom name="leaf_49" type="ellipsoid" size="0.121928 0.05 0.001" pos="0.00788652 -0.214697 0.575949" quat="0.408818 0.154263 0.0600369 0.897478" material="leaf"/>
    <geom name="leaf_50" type="ellipsoid" size="0.0619495 0.0267662 0.001" pos="-0.06863 -0.939823 0.653617" quat="0.481009 -0.263133 -0.425479 -0.719971" material="leaf"/>
    <geom name="leaf_51" type="ellipsoid" size="0.0662163 0.020422 0.001" pos="-0.238564 -0.628278 0.534301" quat="0.172936 -0.392173 0.221137 -0.876009" material="leaf"/>
    <geom name="leaf_52" type="ellipsoid" size="0.124575 0.0420276 0.001" pos="0.00929696 -0.584559 0.710468" quat="0.948597 -0.0384995 -0.314078 -0.00605693" material="leaf"/>
    <geom name="leaf_53" type="ellipsoid" size="0.102669 0.0343172 0.001" pos="-0.267841 -0.415742 0.43043" quat="0.315765 -0.461075 -0.145161 0.816475" material="leaf"/>
    <geom name="leaf_54" type="ellipsoid" size="0.118351 0.0479512 0.001" pos="-0.181302 -0.380255 0.407712" quat="0.726268 0.00696527 0.496059 0.475827" material="leaf"/>
    <geom name="leaf_55" type="ellipsoid" size="0.0982261 0.0325368 0.001" pos="-0.1637 -0.357436 0.570266" quat="0.694161 0.474089 0.114642 0.529374" material="leaf"/>
    <geom name="leaf_56" type="ellipsoid" size="0.0909533 0.0313926 0.001" pos="-0.00180631 -0.663955 0.782997" quat="0.603001 0.159439 -0.267488 0.734451" material="leaf"/>
    <geom name="leaf_57" type="ellipsoid" size="0.0734724 0.0280508 0.001" pos="-0.0951945 -0.984855 0.660806" quat="0.104016 -0.452728 0.289535 -0.836892" material="leaf"/>
    <geom name="leaf_58" type="ellipsoid" size="0.106855 0.0478798 0.001" pos="-0.00841967 -1.05934 0.6343" quat="0.873612 -0.17502 -0.0353329 -0.452682" material="leaf"/>
    <geom name="leaf_59" type="ellipsoid" size="0.0528265 0.0170207 0.001" pos="-0.226109 -0.431341 0.51335" quat="0.592237 0.108961 0.0465065 0.797007" material="leaf"/>
    <geom name="leaf_60" type="ellipsoid" size="0.0977884 0.0296002 0.001" pos="-0.112548 -1.01761 0.51244" quat="0.514931 0.307307 0.411951 -0.686079" material="leaf"/>
    <geom name="leaf_61" type="ellipsoid" size="0.100184 0.0433403 0.001" pos="-0.0484008 -0.821564 0.791556" quat="0.346823 -0.220205 -0.0600861 -0.909733" material="leaf"/>
    <geom name="leaf_62" type="ellipsoid" size="0.0854899 0.0334741 0.001" pos="0.0056959 -0.985602 0.552435" quat="0.574594 0.528506 0.0335677 -0.624016" material="leaf"/>
    <geom name="leaf_63" type="ellipsoid" size="0.0553563 0.0211537 0.001" pos="0.269854 -0.557861 0.827565" quat="0.859684 -0.316955 0.125124 -0.380561" material="leaf"/>
    <geom name="leaf_64" type="ellipsoid" size="0.0532901 0.0174113 0.001" pos="-0.0286343 -0.97654 0.582658" quat="0.581932 0.246359 0.254776 -0.731951" material="leaf"/>
    <geom name="leaf_65" type="ellipsoid" size="0.10082 0.0373689 0.001" pos="0.103389 -0.381509 0.816726" quat="0.417041 0.0674109 0.0848307 0.902406" material="leaf"/>
    <geom name="leaf_66" type="ellipsoid" size="0.0834881 0.0283096 0.001" pos="-0.176119 -0.358517 0.504427" quat="0.196856 -0.0478062 0.305643 -0.930347" material="leaf"/>
    <geom name="leaf_67" type="ellipsoid" size="0.12163 0.0409425 0.001" pos="-0.169162 -0.353238 0.592955" quat="0.012595 -0.357102 0.172103 -0.917987" material="leaf"/>
    <geom name="leaf_68" type="ellipsoid" size="0.0856526 0.0383149 0.001" pos="0.282322 -0.555479 0.75864" quat="0.906952 0.352864 0.00253232 -0.23004" material="leaf"/>
    <geom name="leaf_69" type="ellipsoid" size="0.0716862 0.0252642 0.001" pos="0.0604002 -0.974112 0.557166" quat="0.907091 0.31215 -0.1302 -0.25059" material="leaf"/>
    <geom name="leaf_70" type="ellipsoid" size="0.0803599 0.0249746 0.001" pos="0.0064747 -0.96392 0.465006" quat="0.771504 -0.0655839 0.597204 -0.209353" material="leaf"/>
    <geom name="leaf_71" type="ellipsoid" size="0.0546609 0.0165247 0.001" pos="0.249745 -0.468093 0.83406" quat="0.981864 -0.171884 -0.0622474 -0.0502505" material="leaf"/>
    <geom name="leaf_72" type="ellipsoid" size="0.0679101 0.0220024 0.001" pos="0.0641495 -0.270142 0.607033" quat="0.369674 0.436385 -0.0456683 0.819038" material="leaf"/>
    <geom name="leaf_73" type="ellipsoid" size="0.0807581 0.0355831 0.001" pos="-0.117368 -0.270994 0.466991" quat="0.393903 -0.282223 0.0460709 0.873538" material="leaf"/>
    <geom name="leaf_74" type="ellipsoid" size="0.0953617 0.0371746 0.001" pos="-0.136174 -0.998727 0.550751" quat="0.134441 0.277246 -0.222852 -0.924877" material="leaf"/>
    <geom name="leaf_75" type="ellipsoid" size="0.0550348 0.0235969 0.001" pos="-0.126406 -0.346353 0.61114" quat="0.40839 -0.425312 -0.102946 -0.80108" material="leaf"/>
    <geom name="leaf_76" type="ellipsoid" size="0.0593777 0.0252428 0.001" pos="0.209702 -0.438003 0.862341" quat="0.569455 0.234792 0.00354684 0.78777" material="leaf"/>
    <geom name="leaf_77" type="ellipsoid" size="0.11401 0.0370788 0.001" pos="0.0670242 -1.0005 0.46401" quat="0.896707 -0.0485518 0.38403 -0.214662" material="leaf"/>
    <geom name="leaf_78" type="ellipsoid" size="0.0633929 0.0225014 0.001" pos="0.159755 -0.328977 0.565559" quat="0.983195 0.0716336 -0.16348 0.0383539" material="leaf"/>
    <geom name="leaf_79" type="ellipsoid" size="0.0737096 0.0314759 0.001" pos="-0.0526289 -0.546351 0.688804" quat="0.88413 0.0394352 -0.377288 0.272787" material="leaf"/>
    <geom name="leaf_80" type="ellipsoid" size="0.0414477 0.015 0.001" pos="-0.235868 -0.439246 0.46016" quat="0.182621 -0.456207 0.102794 0.864846" material="leaf"/>
    <geom name="leaf_81" type="ellipsoid" size="0.0475226 0.0171345 0.001" pos="-0.124844 -0.981654 0.65005" quat="0.268303 -0.278977 -0.383477 -0.838529" material="leaf"/>
    <geom name="leaf_82" type="ellipsoid" size="0.0706428 0.0277125 0.001" pos="-0.274456 -0.499811 0.43844" quat="-0.144155 0.444192 -0.369134 -0.803525" material="leaf"/>
    <geom name="leaf_83" type="ellipsoid" size="0.0639554 0.0270896 0.001" pos="-0.11976 -0.98068 0.545427" quat="0.316465 0.348706 0.282665 -0.835676" material="leaf"/>
    <geom name="leaf_84" type="ellipsoid" size="0.0588567 0.0187598 0.001" pos="-0.0308579 -0.692498 0.758528" quat="0.634471 0.318958 -0.129915 0.691979" material="leaf"/>
    <geom name="leaf_85" type="ellipsoid" size="0.113917 0.0391542 0.001" pos="0.303475 -0.423824 0.81426" quat="0.877002 -0.453843 -0.0350277 0.153839" material="leaf"/>
    <geom name="leaf_86" type="ellipsoid" size="0.0499037 0.0154152 0.001" pos="0.329818 -0.560827 0.724599" quat="0.957336 -0.0608313 0.181477 0.216504" material="leaf"/>
    <geom name="leaf_87" type="ellipsoid" size="0.0991446 0.0389299 0.001" pos="-0.012912 -0.47494 0.629957" quat="0.915025 -0.127739 -0.260967 0.279835" material="leaf"/>
    <geom name="leaf_88" type="ellipsoid" size="0.0406109 0.0172656 0.001" pos="-0.0271156 -0.734693 0.79213" quat="0.841398 -0.0846363 -0.480617 0.23215" material="leaf"/>
    <geom name="leaf_89" type="ellipsoid" size="0.090993 0.0332854 0.001" pos="-0.107311 -0.95818 0.637531" quat="0.280917 -0.00545124 -0.335405 -0.899199" material="leaf"/>
    <geom name="leaf_90" type="ellipsoid" size="0.106903 0.0451164 0.001" pos="-0.209771 -0.738213 0.480895" quat="0.678889 0.038015 0.221357 -0.699046" material="leaf"/>
    <geom name="leaf_91" type="ellipsoid" size="0.107299 0.0382428 0.001" pos="0.14965 -0.445022 0.899928" quat="0.400703 0.236447 -0.324087 0.82371" material="leaf"/>
    <geom name="leaf_92" type="ellipsoid" size="0.114128 0.0454282 0.001" pos="0.116988 -0.526277 0.912431" quat="0.435012 -0.265942 -0.393802 -0.764827" material="leaf"/>
    <geom name="leaf_93" type="ellipsoid" size="0.0538788 0.0205406 0.001" pos="-0.162479 -0.580804 0.59493" quat="0.0353491 0.0263395 0.08631 -0.995293" material="leaf"/>
    <geom name="leaf_94" type="ellipsoid" size="0.0952422 0.0338104 0.001" pos="-0.181925 -0.36806 0.523241" quat="0.207832 0.0375177 0.0398457 -0.976632" material="leaf"/>
    <geom name="leaf_95" type="ellipsoid" size="0.0453567 0.016312 0.001" pos="-0.0205691 -0.933394 0.603716" quat="0.489181 -0.648118 0.0725937 -0.579116" material="leaf"/>
    <geom name="leaf_96" type="ellipsoid" size="0.114555 0.0392744 0.001" pos="-0.191222 -0.65419 0.56878" quat="0.300249 0.166871 -0.189947 -0.919742" material="leaf"/>
    <geom name="leaf_97" type="ellipsoid" size="0.08602 0.0354761 0.001" pos="0.00906103 -0.247048 0.545298" quat="0.228646 -0.274325 -0.644429 0.67615" material="leaf"/>
    <geom name="leaf_98" type="ellipsoid" size="0.116019 0.040646 0.001" pos="-0.253944 -0.461622 0.395804" quat="0.162066 -0.433835 0.124679 0.877484" material="leaf"/>
    <geom name="leaf_99" type="ellipsoid" size="0.0530792 0.0223278 0.001" pos="0.114897 -0.452506 0.807894" quat="0.184167 0.206825 0.237557 0.93106" material="leaf"/>
    <geom name="leaf_100" type="ellipsoid" size="0.0410962 0.015 0.001" pos="0.030584 -0.700982 0.760314" quat="0.735381 0.0363967 -0.274643 0.618435" material="leaf"/>
    <geom name="leaf_101" type="ellipsoid" size="0.0494047 0.0213748 0.001" pos="-0.0752757 -0.989745 0.650808" quat="0.355557 -0.394047 -0.16442 -0.831428" material="leaf"/>
    <geom name="leaf_102" type="ellipsoid" size="0.0844963 0.0259339 0.001" pos="-0.119465 -0.24607 0.586922" quat="0.626816 0.13597 -0.482054 0.596857" material="leaf"/>
    <geom name="leaf_103" type="ellipsoid" size="0.124958 0.0434709 0.001" pos="-0.172338 -0.9932 0.624191" quat="0.180549 -0.100431 0.037219 -0.977717" material="leaf"/>
    <geom name="leaf_104" type="ellipsoid" size="0.118326 0.05 0.001" pos="-0.167836 -0.335306 0.457051" quat="0.797794 -0.067898 0.184194 0.570076" material="leaf"/>
    <geom name="leaf_105" type="ellipsoid" size="0.0529742 0.0193495 0.001" pos="0.0355024 -0.96467 0.598685" quat="0.924043 -0.116348 0.272338 -0.241743" material="leaf"/>
    <geom name="leaf_106" type="ellipsoid" size="0.0677469 0.0213666 0.001" pos="-0.169724 -0.541968 0.558596" quat="0.0259222 -0.0781899 -0.0723233 0.993974" material="leaf"/>
    <geom name="leaf_107" type="ellipsoid" size="0.087719 0.0378538 0.001" pos="0.0564821 -0.982989 0.578204" quat="0.915175 -0.0939702 0.292995 -0.260344" material="leaf"/>
    <geom name="leaf_108" type="ellipsoid" size="0.11658 0.05 0.001" pos="-0.0336071 -1.05676 0.691525" quat="0.824577 -0.0193323 -0.375315 -0.422892" material="leaf"/>
    <geom name="leaf_109" type="ellipsoid" size="0.122132 0.042314 0.001" pos="0.312098 -0.423702 0.814817" quat="0.909976 -0.387335 -0.0240148 0.146076" material="leaf"/>
    <geom name="leaf_110" type="ellipsoid" size="0.0513044 0.0229397 0.001" pos="-0.0466786 -0.288203 0.572503" quat="0.850843 0.0343498 -0.379987 0.361243" material="leaf"/>
    <geom name="leaf_111" type="ellipsoid" size="0.0735418 0.0254647 0.001" pos="-0.0844118 -0.955453 0.524271" quat="0.240101 0.195597 -0.15184 -0.938636" material="leaf"/>
    <geom name="leaf_112" type="ellipsoid" size="0.11039 0.0358572 0.001" pos="-0.1592 -0.314055 0.407033" quat="0.0264203 -0.446917 -0.00727086 0.894156" material="leaf"/>
    <geom name="leaf_113" type="ellipsoid" size="0.0668616 0.0242964 0.001" pos="0.0479569 -0.984633 0.599424" quat="0.906337 0.219432 0.16652 -0.320429" material="leaf"/>
    <geom name="leaf_114" type="ellipsoid" size="0.0737634 0.0249908 0.001" pos="-0.160768 -0.351765 0.510521" quat="0.0732203 0.166116 -0.487997 -0.853759" material="leaf"/>
    <geom name="leaf_115" type="ellipsoid" size="0.0897899 0.0387861 0.001" pos="0.234727 -0.401442 0.850481" quat="0.640474 0.351573 0.237089 0.640295" material="leaf"/>
    <geom name="leaf_116" type="ellipsoid" size="0.119527 0.0437431 0.001" pos="-0.330267 -0.49416 0.507088" quat="0.127729 0.0275484 0.301681 -0.944412" material="leaf"/>
    <geom name="leaf_117" type="ellipsoid" size="0.114733 0.039938 0.001" pos="-0.00746403 -1.05155 0.657263" quat="0.867217 -0.103582 -0.175829 -0.454191" material="leaf"/>
    <geom name="leaf_118" type="ellipsoid" size="0.117482 0.0370869 0.001" pos="0.298114 -0.419624 0.792028" quat="0.900689 -0.380623 -0.0204073 0.208493" material="leaf"/>
    <geom name="leaf_119" type="ellipsoid" size="0.0699579 0.0234919 0.001" pos="-0.0521383 -0.962197 0.708352" quat="0.21453 -0.470113 -0.14566 -0.843655" material="leaf"/>
    <geom name="leaf_120" type="ellipsoid" size="0.0959278 0.0302452 0.001" pos="0.149416 -0.768499 0.758655" quat="0.994471 -0.0689209 0.0666912 -0.0427785" material="leaf"/>
    <geom name="leaf_121" type="ellipsoid" size="0.088241 0.0312466 0.001" pos="-0.213908 -0.591709 0.621573" quat="0.405297 0.524157 -0.239568 0.709649" material="leaf"/>
    <geom name="leaf_122" type="ellipsoid" size="0.11735 0.0360285 0.001" pos="-0.131502 -0.362084 0.527223" quat="0.824055 -0.115373 -0.144252 0.53555" material="leaf"/>
    <geom name="leaf_123" type="ellipsoid" size="0.0619397 0.0194406 0.001" pos="-0.00914771 -0.756765 0.820279" quat="0.745246 0.50735 -0.325499 0.285053" material="leaf"/>
    <geom name="leaf_124" type="ellipsoid" size="0.124291 0.0390574 0.001" pos="-0.0857029 -1.00561 0.482075" quat="0.473957 0.354895 0.330382 -0.735025" material="leaf"/>
    <geom name="leaf_125" type="ellipsoid" size="0.100803 0.0421541 0.001" pos="-0.298735 -0.565709 0.555987" quat="0.415253 -0.025062 -0.450031 -0.790195" material="leaf"/>
    <geom name="leaf_126" type="ellipsoid" size="0.110148 0.0488811 0.001" pos="-0.230703 -0.385512 0.542004" quat="0.56283 0.203037 0.0126848 0.801147" material="leaf"/>
    <geom name="leaf_127" type="ellipsoid" size="0.0502514 0.0166742 0.001" pos="-0.267129 -0.539119 0.506854" quat="0.35545 0.303112 0.268373 0.842469" material="leaf"/>
    <geom name="leaf_128" type="ellipsoid" size="0.120905 0.05 0.001" pos="-0.1357 -0.969939 0.678512" quat="0.122787 -0.450117 0.041896 -0.883495" material="leaf"/>
    <geom name="leaf_129" type="ellipsoid" size="0.0634946 0.0241003 0.001" pos="-0.264826 -0.485709 0.487851" quat="0.106776 0.0674816 0.304443 -0.944118" material="leaf"/>
    <geom name="leaf_130" type="ellipsoid" size="0.107127 0.0387137 0.001" pos="-0.0869841 -1.02183 0.50333" quat="0.648969 0.190963 0.483958 -0.555118" material="leaf"/>
    <geom name="leaf_131" type="ellipsoid" size="0.100878 0.0353 0.001" pos="0.0383838 -1.0168 0.56164" quat="0.847975 -0.0122615 0.384238 -0.364896" material="leaf"/>
    <geom name="leaf_132" type="ellipsoid" size="0.0978769 0.0320545 0.001" pos="-0.217083 -0.696555 0.445588" quat="0.575973 0.0642687 0.367952 -0.727142" material="leaf"/>
    <geom name="leaf_133" type="ellipsoid" size="0.0587974 0.0248572 0.001" pos="-0.251973 -0.454303 0.475641" quat="0.0635244 -0.3407 -0.113336 0.931151" material="leaf"/>
    <geom name="leaf_134" type="ellipsoid" size="0.0462309 0.0175916 0.001" pos="-0.137197 -0.345771 0.591989" quat="0.451846 -0.183005 -0.289105 -0.82387" material="leaf"/>
    <geom name="leaf_135" type="ellipsoid" size="0.0459955 0.0160554 0.001" pos="0.177248 -0.529449 0.852868" quat="0.0160134 -0.478743 0.319505 -0.817597" material="leaf"/>
    <geom name="leaf_136" type="ellipsoid" size="0.083046 0.0283153 0.001" pos="0.225561 -0.661388 0.827958" quat="-0.268775 0.515756 0.422712 0.695033" material="leaf"/>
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
    <body name="avocado" pos="-0.00542912 -0.356371 0.53351" quat="0.999994 -0.000917469 -0.00339906 0">
      <geom name="avocado_body" type="ellipsoid" size="0.0196745 0.0196745 0.029977" pos="0 0 -0.000719396" material="avocado"/>
      <geom name="avocado_neck" type="ellipsoid" size="0.0190824 0.0190824 0.0297504" pos="0 0 0.000946055" material="avocado"/>
      <geom name="peduncle_0" type="capsule" size="0.0015" fromto="0 0 0.0286964 0.000704402 -0.00147818 0.0619907" material="peduncle"/>
      <geom name="peduncle_1" type="capsule" size="0.0015" fromto="0.000704402 -0.00147818 0.0619907 0.00281761 -0.00591273 0.095285" material="peduncle"/>
      <geom name="peduncle_2" type="capsule" size="0.0015" fromto="0.00281761 -0.00591273 0.095285 0.00633962 -0.0133036 0.128579" material="peduncle"/>
    </body>
    <site name="map_box" type="box" pos="0 -0.385 0.65" size="0.21 0.225 0.42" rgba="0 0 1 0.05"/>
    <site name="canopy_box" type="box" pos="0.01 -0.5 0.45" size="0.11 0.215 0.21" rgba="1 0 0 0.05"/>
    <camera name="initial" pos="-0.000171068 -0.0603231 0.523161" xyaxes="-0.999346 -0.0361534 0 -0.00265828 0.0734798 0.997293" fovy="69.4"/>
  </worldbody>
</mujoco>
