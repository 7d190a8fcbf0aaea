<!-- Small spongy ball: r 35 mm, 25 g; soft contact (long solref time constant, wide solimp) so it squashes a few millimetres under a grasp.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="spongy_ball">
  <body name="spongy_ball" pos="0.65 -0.15 0.66">
    <freejoint name="spongy_ball_free"/>
    <geom name="spongy_ball" type="sphere" pos="0 0 0.035" size="0.035" mass="0.025"
          friction="1.0 0.02 0.001" solref="0.03 0.8" solimp="0.5 0.95 0.01"
          rgba="0.9 0.9 0.2 1"/>
  </body>
</mujoco>
