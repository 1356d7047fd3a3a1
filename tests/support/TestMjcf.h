#pragma once

// The parallel gripper of TestUrdf.h written as MJCF: a 160 mm palm with two box fingers 130 mm
// apart at its ends, each sliding 50 mm toward the middle, the right one coupled to the left by
// a joint equality.
namespace evograsp::test {

inline const char* const kParallelGripperMjcf = R"(<mujoco model="test_gripper">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="base">
      <geom type="box" size="0.08 0.015 0.01"/>
      <body name="left_finger" pos="-0.065 0 0">
        <joint name="left" type="slide" axis="1 0 0" range="0 0.05"/>
        <geom type="box" size="0.005 0.015 0.04" pos="0 0 0.05"/>
      </body>
      <body name="right_finger" pos="0.065 0 0">
        <joint name="right" type="slide" axis="-1 0 0" range="0 0.05"/>
        <geom type="box" size="0.005 0.015 0.04" pos="0 0 0.05"/>
      </body>
    </body>
  </worldbody>
  <equality><joint joint1="right" joint2="left" polycoef="0 1 0 0 0"/></equality>
</mujoco>
)";

}  // namespace evograsp::test
