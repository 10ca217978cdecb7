<!--
  Kinova Jaco2 j2n6s300 (6 DoF, spherical-offset wrist), built from the URDF joint table of
  SPEC.md §7. Each body is the frame of one URDF joint: pos = joint origin xyz, euler = its
  rpy. URDF rpy is fixed-axis roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll), which is
  MuJoCo's eulerseq="XYZ" (upper case = fixed axes, applied x, then y, then z).
  tests/test_arm.py checks these frames against a plain numpy composition of the table.

  Every joint turns about its body's local z. Limits of joints 2 and 3 are the URDF's,
  in the joint's own angle convention (47..313 deg, 19..341 deg), so q = 0 is outside them.

  Collision shapes are capsules from each joint origin to the next (the capsule is the link);
  they carry contype=conaffinity=0 because the arm's keep-out test is done in
  gsnbv_jax/arm.py against the canopy box and obstacle geoms, never by MuJoCo contacts.

  The site "camera" sits at the end effector. Its frame is the computer-vision camera frame
  (x right, y down, z forward): z is the end effector's approach axis (its local +z), which
  points from the wrist (joint 6) out through the fingertips, away from the arm.
-->
<mujoco model="j2n6s300">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <option gravity="0 0 -9.81"/>

  <asset>
    <material name="arm_grey" rgba="0.25 0.25 0.28 1"/>
    <material name="camera_black" rgba="0.05 0.05 0.05 1"/>
  </asset>

  <default>
    <geom type="capsule" contype="0" conaffinity="0" material="arm_grey" group="3"/>
    <joint type="hinge" axis="0 0 1" pos="0 0 0" damping="0"/>
  </default>

  <worldbody>
    <body name="base_link" pos="0 0 0">
      <geom name="base" fromto="0 0 0 0 0 0.15675" size="0.045"/>
      <body name="link_1" pos="0 0 0.15675" euler="0 3.141592653589793 0">
        <joint name="joint_1" limited="false" range="-6.283185307179586 6.283185307179586"/>
        <geom name="link_1" fromto="0 0 0 0 0.0016 -0.11875" size="0.045"/>
        <body name="link_2" pos="0 0.0016 -0.11875"
              euler="-1.5707963267948966 0 3.141592653589793">
          <!-- [47 deg, 313 deg] -->
          <joint name="joint_2" limited="true" range="0.8203047484373349 5.462880558742252"/>
          <geom name="link_2" fromto="0 0 0 0 -0.410 0" size="0.04"/>
          <body name="link_3" pos="0 -0.410 0" euler="0 3.141592653589793 0">
            <!-- [19 deg, 341 deg] -->
            <joint name="joint_3" limited="true" range="0.3316125578789226 5.951572749300664"/>
            <geom name="link_3" fromto="0 0 0 0 0.2073 -0.0114" size="0.035"/>
            <body name="link_4" pos="0 0.2073 -0.0114"
                  euler="-1.5707963267948966 0 3.141592653589793">
              <joint name="joint_4" limited="false"
                     range="-6.283185307179586 6.283185307179586"/>
              <geom name="link_4" fromto="0 0 0 0 -0.03703 -0.06414" size="0.03"/>
              <body name="link_5" pos="0 -0.03703 -0.06414"
                    euler="1.0471975511965976 0 3.141592653589793">
                <joint name="joint_5" limited="false"
                       range="-6.283185307179586 6.283185307179586"/>
                <geom name="link_5" fromto="0 0 0 0 -0.03703 -0.06414" size="0.03"/>
                <body name="link_6" pos="0 -0.03703 -0.06414"
                      euler="1.0471975511965976 0 3.141592653589793">
                  <joint name="joint_6" limited="false"
                         range="-6.283185307179586 6.283185307179586"/>
                  <!-- hand and fingers, joint 6 to the end effector -->
                  <geom name="hand" fromto="0 0 0 0 0 -0.16" size="0.04"/>
                  <body name="end_effector" pos="0 0 -0.16"
                        euler="3.141592653589793 0 1.5707963267948966">
                    <site name="camera" type="box" size="0.045 0.0125 0.0125"
                          material="camera_black" group="3"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
