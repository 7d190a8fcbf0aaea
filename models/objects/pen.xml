<!-- Pen lying along y: r 5 mm, 140 mm long, 12 g.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="pen">
  <body name="pen" pos="1.05 -0.45 0.66">
    <freejoint name="pen_free"/>
    <geom name="pen" type="capsule" fromto="0 -0.065 0.005 0 0.065 0.005" size="0.005" mass="0.012"
          friction="0.7 0.01 0.0001" rgba="0.1 0.2 0.7 1"/>
  </body>
</mujoco>
