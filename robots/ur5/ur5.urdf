<?xml version="1.0"?>
<!-- UR5 built from its published DH parameters (Universal Robots):
       d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 (metres),
       alpha1 = +pi/2, alpha4 = +pi/2, alpha5 = -pi/2.
     Each link frame is the DH frame of the joint that drives it, so the URDF chain equals the DH
     product T1(q1)...T6(q6) exactly: joint i+1's origin is Tz(d_i) Tx(a_i) Rx(alpha_i) in link i.
     Geometry: project-made primitives; the physical shoulder (0.13585 m) and elbow (-0.1197 m)
     offsets along the parallel joint axes are kept in the geometry, not in the kinematics.
     Masses: the published UR5 link masses; inertias of solid cylinders of the drawn size.
     Limits: +-2 pi for every joint, pi rad/s, 150 N m (joints 1-3) and 28 N m (wrist). -->
<robot name="ur5">
  <material name="ur_grey"><color rgba="0.75 0.77 0.80 1"/></material>
  <material name="ur_blue"><color rgba="0.30 0.55 0.80 1"/></material>
  <material name="ur_dark"><color rgba="0.20 0.20 0.22 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="4.0"/>
      <inertia ixx="0.00809" ixy="0" ixz="0" iyy="0.00809" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.075" length="0.05"/></geometry>
      <material name="ur_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.075" length="0.05"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="150" velocity="3.14159"/>
  </joint>

  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.089"/>
      <mass value="3.7"/>
      <inertia ixx="0.00578" ixy="0" ixz="0" iyy="0.00578" iyz="0" izz="0.00666"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0895"/>
      <geometry><cylinder radius="0.06" length="0.075"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0895"/>
      <geometry><cylinder radius="0.06" length="0.075"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="150" velocity="3.14159"/>
  </joint>

  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.13585"/>
      <mass value="8.393"/>
      <inertia ixx="0.012237" ixy="0" ixz="0" iyy="0.132451" iyz="0" izz="0.132451"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.13"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="-0.2125 0 0.13585" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.054" length="0.305"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0 0.13585" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.054" length="0.305"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.14159"/>
  </joint>

  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.196125 0 0.01615"/>
      <mass value="2.275"/>
      <inertia ixx="0.002103" ixy="0" ixz="0" iyy="0.030221" iyz="0" izz="0.030221"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.13"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="-0.196125 0 0.01615" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.043" length="0.29"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.196125 0 0.01615" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.043" length="0.29"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="28" velocity="3.14159"/>
  </joint>

  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0 0.06"/>
      <mass value="1.219"/>
      <inertia ixx="0.001698" ixy="0" ixz="0" iyy="0.001698" iyz="0" izz="0.000975"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="28" velocity="3.14159"/>
  </joint>

  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 0.045"/>
      <mass value="1.219"/>
      <inertia ixx="0.001398" ixy="0" ixz="0" iyy="0.001398" iyz="0" izz="0.000975"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045"/>
      <geometry><cylinder radius="0.04" length="0.07"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045"/>
      <geometry><cylinder radius="0.04" length="0.07"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="28" velocity="3.14159"/>
  </joint>

  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.06"/>
      <mass value="0.1879"/>
      <inertia ixx="0.000172" ixy="0" ixz="0" iyy="0.000172" iyz="0" izz="0.000132"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06"/>
      <geometry><cylinder radius="0.0375" length="0.044"/></geometry>
      <material name="ur_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.06"/>
      <geometry><cylinder radius="0.0375" length="0.044"/></geometry>
    </collision>
  </link>

  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>

  <link name="tool0"/>
</robot>
