<?xml version="1.0"?>
<!-- Two-finger parallel-jaw gripper modelled on the Robotiq 2F-85.
     Frame G (gripper_base): origin on the flange, Z along the approach direction (out of the
     flange), Y the closing direction of the fingers, X = Y x Z.
     Stroke 85 mm: each finger joint runs 0 (pads touching) .. 0.0425 m (fully open).
     The right finger mimics the left one (multiplier 1): one actuator, symmetric fingers.
     Tool centre point (TCP): the point midway between the two pads, 15 mm above the fingertips,
     at z = 0.130 m in G; the fixed link `tcp` marks it.
     Pad friction and the grip-force limit are simulation settings (sim/gripper_config.h), not here.
     Masses: 0.9 kg body, 0.15 kg per finger; inertias of solid boxes of the drawn size. -->
<robot name="parallel_gripper">
  <material name="grip_dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="grip_pad"><color rgba="0.85 0.45 0.15 1"/></material>

  <link name="gripper_base">
    <inertial>
      <origin xyz="0 0 0.045"/>
      <mass value="0.9"/>
      <inertia ixx="0.001875" ixy="0" ixz="0" iyy="0.000878" iyz="0" izz="0.001538"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045"/>
      <geometry><box size="0.06 0.13 0.09"/></geometry>
      <material name="grip_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045"/>
      <geometry><box size="0.06 0.13 0.09"/></geometry>
    </collision>
  </link>

  <joint name="left_finger_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
  </joint>

  <link name="left_finger">
    <inertial>
      <origin xyz="0 0.006 0.0275"/>
      <mass value="0.15"/>
      <inertia ixx="0.0000396" ixy="0" ixz="0" iyy="0.0000439" iyz="0" izz="0.0000079"/>
    </inertial>
    <visual>
      <origin xyz="0 0.006 0.0275"/>
      <geometry><box size="0.022 0.012 0.055"/></geometry>
      <material name="grip_pad"/>
    </visual>
    <collision>
      <origin xyz="0 0.006 0.0275"/>
      <geometry><box size="0.022 0.012 0.055"/></geometry>
    </collision>
  </link>

  <joint name="right_finger_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.0425" effort="235" velocity="0.15"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>

  <link name="right_finger">
    <inertial>
      <origin xyz="0 -0.006 0.0275"/>
      <mass value="0.15"/>
      <inertia ixx="0.0000396" ixy="0" ixz="0" iyy="0.0000439" iyz="0" izz="0.0000079"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.006 0.0275"/>
      <geometry><box size="0.022 0.012 0.055"/></geometry>
      <material name="grip_pad"/>
    </visual>
    <collision>
      <origin xyz="0 -0.006 0.0275"/>
      <geometry><box size="0.022 0.012 0.055"/></geometry>
    </collision>
  </link>

  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
  </joint>

  <link name="tcp"/>
</robot>
