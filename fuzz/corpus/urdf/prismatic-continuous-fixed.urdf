<?xml version="1.0"?>
<robot name="mixed">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="tool"/>
  <joint name="j" type="continuous">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 0.2 0" rpy="0 0 0.25"/>
    <axis xyz="3 4 0"/>
  </joint>
  <joint name="p" type="prismatic">
    <parent link="b"/><child link="c"/>
    <axis xyz="0 0 -2"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="r" type="revolute">
    <parent link="c"/><child link="d"/>
    <origin xyz="0.1 0 0.3" rpy="1.5708 0 -0.785398"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="f" type="fixed">
    <parent link="d"/><child link="tool"/>
    <origin xyz="0 0 0.05"/>
  </joint>
</robot>
