<?xml version="1.0"?>
<!-- monkey3d: a free-flying body (floating joint: 3 + 4 coordinates) with two 4-DoF arms
     (shoulder yaw, continuous; shoulder pitch; elbow; wrist roll), 15 coordinates in all.
     `left_grip` and `right_grip` are the points that grasp bars. Written for leadplan. -->
<robot name="monkey3d">
  <link name="world"/>
  <link name="body">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.15"/></geometry></collision>
    <collision><origin xyz="0 0 -0.2" rpy="0 0 0"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <joint name="base" type="floating">
    <parent link="world"/><child link="body"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_shoulder"/>
  <link name="left_upper_arm">
    <collision><origin xyz="0 0.175 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.04" length="0.2"/></geometry></collision>
  </link>
  <link name="left_forearm">
    <collision><origin xyz="0 0.175 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.035" length="0.25"/></geometry></collision>
  </link>
  <link name="left_hand">
    <collision><origin xyz="0 0.05 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="left_grip"/>
  <joint name="left_shoulder_yaw" type="continuous">
    <parent link="body"/><child link="left_shoulder"/>
    <origin xyz="0 0.18 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="left_shoulder"/><child link="left_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm"/><child link="left_forearm"/>
    <origin xyz="0 0.35 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="2"/>
  </joint>
  <joint name="left_wrist" type="revolute">
    <parent link="left_forearm"/><child link="left_hand"/>
    <origin xyz="0 0.35 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2"/>
  </joint>
  <joint name="left_grip_joint" type="fixed">
    <parent link="left_hand"/><child link="left_grip"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
  </joint>
  <link name="right_shoulder"/>
  <link name="right_upper_arm">
    <collision><origin xyz="0 -0.175 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.04" length="0.2"/></geometry></collision>
  </link>
  <link name="right_forearm">
    <collision><origin xyz="0 -0.175 0" rpy="1.5707963268 0 0"/><geometry><capsule radius="0.035" length="0.25"/></geometry></collision>
  </link>
  <link name="right_hand">
    <collision><origin xyz="0 -0.05 0" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="right_grip"/>
  <joint name="right_shoulder_yaw" type="continuous">
    <parent link="body"/><child link="right_shoulder"/>
    <origin xyz="0 -0.18 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="right_shoulder"/><child link="right_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm"/><child link="right_forearm"/>
    <origin xyz="0 -0.35 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="2"/>
  </joint>
  <joint name="right_wrist" type="revolute">
    <parent link="right_forearm"/><child link="right_hand"/>
    <origin xyz="0 -0.35 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2"/>
  </joint>
  <joint name="right_grip_joint" type="fixed">
    <parent link="right_hand"/><child link="right_grip"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
  </joint>
</robot>
