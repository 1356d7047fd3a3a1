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

// The finger: j1 (hinge, tilted, ref 0.2) and j2 (slide) in one body, j3 a hinge coupled to j1
// by q3 = 0.1 + 0.5 (q1 - 0.2), j4 held to j3 by a tendon 2 q3 + q4 = const.
inline const char* const kTiltedFingerMjcf = R"(<mujoco model="finger">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="arm_base" pos="0.3 -0.1 0.2" quat="0.9 0.1 0.3 0.2">
      <body name="palm" pos="0.01 0.02 0.03" euler="0.2 0.1 -0.3">
        <geom name="palm" type="box" size="0.03 0.02 0.01"/>
        <body name="a" pos="0.03 0.01 -0.02" euler="0.3 -0.2 0.5">
          <joint name="j1" type="hinge" axis="0 1 1" pos="0.005 0 0.002" ref="0.2" range="-1 1.5"/>
          <joint name="j2" type="slide" axis="1 0.2 0" range="0 0.02"/>
          <geom type="box" size="0.015 0.004 0.003" pos="0.02 0 0" euler="0 0 0.3"/>
          <body name="b" pos="0.04 0 0.005" euler="0 0.4 0">
            <joint name="j3" type="hinge" axis="1 0 0" pos="0 0.003 0" range="-2 2"/>
            <geom type="box" size="0.005 0.01 0.005" pos="0.01 0.01 0"/>
            <body name="c" pos="0.02 0.01 0">
              <joint name="j4" type="hinge" axis="0 0 1" range="-3 3"/>
              <geom type="capsule" size="0.004 0.01" pos="0.01 0 0" euler="0 1.5707963 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon><fixed name="t"><joint joint="j3" coef="2"/><joint joint="j4" coef="1"/></fixed></tendon>
  <equality>
    <joint joint1="j3" joint2="j1" polycoef="0.1 0.5 0 0 0"/>
    <tendon tendon1="t" polycoef="0.3 0 0 0 0"/>
  </equality>
</mujoco>
)";

}  // namespace evograsp::test
