<!-- Pill bottle standing upright: body r 20 mm x 80 mm, cap r 21 mm x 16 mm, 60 g.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="pill_bottle">
  <body name="pill_bottle" pos="0.95 -0.55 0.66">
    <freejoint name="pill_bottle_free"/>
    <geom name="pill_bottle" type="cylinder" pos="0 0 0.04" size="0.020 0.040" mass="0.050"
          friction="0.7 0.01 0.0001" rgba="0.9 0.55 0.1 0.9"/>
    <geom name="pill_bottle_cap" type="cylinder" pos="0 0 0.088" size="0.021 0.008" mass="0.010"
          friction="0.9 0.01 0.0001" rgba="1 1 1 1"/>
  </body>
</mujoco>
