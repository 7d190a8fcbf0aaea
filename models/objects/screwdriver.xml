<!-- Screwdriver lying on its side along x: handle r 14 mm x 100 mm, shaft r 3 mm x 100 mm, 70 g.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="screwdriver">
  <body name="screwdriver" pos="0.70 -0.55 0.66">
    <freejoint name="screwdriver_free"/>
    <geom name="screwdriver_handle" type="capsule" fromto="-0.036 0 0.014 0.036 0 0.014" size="0.014"
          mass="0.050" friction="0.9 0.01 0.0001" rgba="0.9 0.2 0.1 1"/>
    <geom name="screwdriver_shaft" type="cylinder" fromto="0.05 0 0.014 0.15 0 0.014" size="0.003"
          mass="0.020" friction="0.5 0.005 0.0001" rgba="0.75 0.75 0.78 1"/>
  </body>
</mujoco>
