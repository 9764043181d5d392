<?xml version="1.0"?>
<!-- A 6-joint anthropomorphic (humanoid) arm: shoulder pitch, roll and yaw about one point,
     an elbow 0.3 m below it, a wrist yaw along the forearm 0.25 m further and a wrist pitch;
     lengths in metres, the arm hanging along -z at q = 0. -->
<robot name="humanoid-arm6">
  <link name="torso"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <link name="l6"/>
  <link name="hand"/>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="shoulder_roll" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="shoulder_yaw" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="elbow_pitch" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="wrist_yaw" type="revolute">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="wrist_pitch" type="revolute">
    <parent link="l5"/><child link="l6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="palm" type="fixed">
    <parent link="l6"/><child link="hand"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
</robot>
