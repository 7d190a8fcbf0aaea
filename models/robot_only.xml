<!-- The SDA10 right arm with the Shadow Hand, nothing else. Opens in mujoco-simulate. -->
<mujoco model="sda10_shadow">
  <include file="robot/common.xml"/>
  <worldbody>
    <light pos="0.5 -0.5 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.8 0.8 0.8 1"/>
    <include file="robot/sda10_right_arm.xml"/>
  </worldbody>
  <include file="robot/sda10_shadow_actuation.xml"/>
</mujoco>
