<!-- Work table in front of the robot: top at z = 0.660 m, centre (0.80, -0.35), top
     0.70 x 0.90 m, 4 cm thick, on four legs. Worldbody content. The robot's start pose
     holds the palm level 9 cm above the top, fingertip sites about 2.6 cm above it (the flexed distal capsules about 1 cm). -->
<mujoco model="table">
  <body name="table" pos="0.80 -0.35 0">
    <geom name="table_top" type="box" pos="0 0 0.64" size="0.35 0.45 0.02"
          contype="1" conaffinity="1" friction="0.5 0.005 0.0001" rgba="0.62 0.5 0.36 1"/>
    <geom name="table_leg0" type="box" pos="0.32 0.42 0.31" size="0.02 0.02 0.31"
          contype="1" conaffinity="1" rgba="0.4 0.3 0.2 1"/>
    <geom name="table_leg1" type="box" pos="-0.32 0.42 0.31" size="0.02 0.02 0.31"
          contype="1" conaffinity="1" rgba="0.4 0.3 0.2 1"/>
    <geom name="table_leg2" type="box" pos="0.32 -0.42 0.31" size="0.02 0.02 0.31"
          contype="1" conaffinity="1" rgba="0.4 0.3 0.2 1"/>
    <geom name="table_leg3" type="box" pos="-0.32 -0.42 0.31" size="0.02 0.02 0.31"
          contype="1" conaffinity="1" rgba="0.4 0.3 0.2 1"/>
    <site name="table_center" pos="0 0 0.66" size="0.005" group="3"/>
  </body>
</mujoco>
