<?xml version="1.0"?>
<robot name="test_gripper">
  <link name="base">
    <collision><geometry><box size="0.16 0.03 0.02"/></geometry></collision>
  </link>
  <link name="left_finger">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.01 0.03 0.08"/></geometry></collision>
  </link>
  <link name="right_finger">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.01 0.03 0.08"/></geometry></collision>
  </link>
  <joint name="left" type="prismatic">
    <parent link="base"/><child link="left_finger"/>
    <origin xyz="-0.065 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
  </joint>
  <joint name="right" type="prismatic">
    <parent link="base"/><child link="right_finger"/>
    <origin xyz="0.065 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
    <mimic joint="left" multiplier="1" offset="0"/>
  </joint>
</robot>
