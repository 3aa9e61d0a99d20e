<?xml version="1.0"?>
<!-- arm7: a 7-DoF arm with a parallel gripper. -->
<!-- Joint origins, axes and limits: the Franka Emika Panda as published in
     franka_description (Franka Emika GmbH, Apache-2.0). Collision geometry: capsules,
     a cylinder and boxes written for leadplan (approximate, no meshes). The fingers are
     fixed half open (0.04 m each): grasps in leadplan are kinematic, the gripper is not
     planned. `tcp` is the tool centre point between the finger tips. -->
<robot name="arm7">
  <link name="link0">
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.14"/></geometry></collision>
  </link>
  <link name="link1">
    <collision><origin xyz="0 0 -0.11" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.16"/></geometry></collision>
  </link>
  <link name="link2">
    <collision><origin xyz="0 -0.075 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.07" length="0.15"/></geometry></collision>
  </link>
  <link name="link3">
    <collision><origin xyz="0 0 -0.07" rpy="0 0 0"/><geometry><capsule radius="0.065" length="0.14"/></geometry></collision>
    <collision><origin xyz="0.04125 0 0" rpy="0 1.5707963268 0"/><geometry><capsule radius="0.06" length="0.0825"/></geometry></collision>
  </link>
  <link name="link4">
    <collision><origin xyz="0 0.05 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.065" length="0.1"/></geometry></collision>
  </link>
  <link name="link5">
    <collision><origin xyz="0 0 -0.195" rpy="0 0 0"/><geometry><capsule radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <link name="link6">
    <collision><origin xyz="0.044 0 0" rpy="0 1.5707963268 0"/><geometry><capsule radius="0.06" length="0.088"/></geometry></collision>
  </link>
  <link name="link7">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><capsule radius="0.05" length="0.06"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/><child link="link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="joint7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link7"/><child link="flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.2 0.06"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="flange"/><child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981634"/>
  </joint>
  <link name="left_finger">
    <collision><origin xyz="0 0.0075 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.05"/></geometry></collision>
  </link>
  <link name="right_finger">
    <collision><origin xyz="0 0.0075 0.025" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.05"/></geometry></collision>
  </link>
  <joint name="left_finger_joint" type="fixed">
    <parent link="hand"/><child link="left_finger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="right_finger_joint" type="fixed">
    <parent link="hand"/><child link="right_finger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 3.1415926536"/>
  </joint>
  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="hand"/><child link="tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
