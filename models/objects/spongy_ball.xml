<!-- Small spongy ball: r 35 mm, 25 g; soft contact (long solref time constant, wide solimp) so it squashes a few millimetres under a grasp.
     Body origin at the ball's centre, 35 mm above the table top (not at a footprint, as
     the other objects: a ball rolls, and a point on its surface would circle its centre,
     so positions, rises and goal distances of the body would swing by up to a radius);
     the pos below is its home spot (the scene composer replaces it).
     condim 6: the geom's torsional (0.02 m) and rolling (0.001 m) friction take effect
     (with MuJoCo's default condim 3 they were declared but ignored, and a released ball
     rolled on until the table's edge). Rolling friction 0.001 m is a rolling-resistance
     coefficient of 0.001 / 0.035 = 0.03, a soft rubber ball's on a hard floor.
     Worldbody content. -->
<mujoco model="spongy_ball">
  <body name="spongy_ball" pos="0.65 -0.15 0.695">
    <freejoint name="spongy_ball_free"/>
    <geom name="spongy_ball" type="sphere" size="0.035" condim="6" mass="0.025"
          friction="1.0 0.02 0.001" solref="0.03 0.8" solimp="0.5 0.95 0.01"
          rgba="0.9 0.9 0.2 1"/>
  </body>
</mujoco>
