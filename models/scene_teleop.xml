<!-- Robot, table and every object at its home spot: for viewing in mujoco-simulate.
     Task scenes are composed in code (teleop/scene.h) from only the pieces they need. -->
<mujoco model="sticky_teleop_all">
  <include file="robot/common.xml"/>
  <worldbody>
    <light pos="0.8 -0.4 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.8 0.8 0.8 1"/>
    <include file="table.xml"/>
    <include file="robot/sda10_right_arm.xml"/>
    <include file="objects/floppy_disk.xml"/>
    <include file="objects/screwdriver.xml"/>
    <include file="objects/pill_bottle.xml"/>
    <include file="objects/spongy_ball.xml"/>
    <include file="objects/book.xml"/>
    <include file="objects/pen.xml"/>
    <include file="objects/cup.xml"/>
  </worldbody>
  <include file="robot/sda10_shadow_actuation.xml"/>
</mujoco>
