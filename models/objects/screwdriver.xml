<!-- Screwdriver lying on its side along x: a hexagonal handle (as many handles are, so
     it does not roll off the bench) 30 mm across corners, 26 mm across flats, 100 mm
     long, 50 g, made of three boxes turned 0, 60 and 120 degrees about its axis (their
     union is the hexagonal prism; it rests on a flat, axis 13 mm above the table), and a
     steel shaft r 3 mm x 100 mm, 20 g, along +x, held clear of the table by the handle.
     Centre of mass 28.6 mm from the handle's centre towards the shaft, inside the handle.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="screwdriver">
  <body name="screwdriver" pos="0.70 -0.55 0.66">
    <freejoint name="screwdriver_free"/>
    <geom name="screwdriver_handle" type="box" pos="0 0 0.013" size="0.05 0.0075 0.013"
          mass="0.0167" friction="0.9 0.01 0.0001" rgba="0.9 0.2 0.1 1"/>
    <geom name="screwdriver_handle60" type="box" pos="0 0 0.013" quat="0.866025 0.5 0 0"
          size="0.05 0.0075 0.013" mass="0.0167" friction="0.9 0.01 0.0001" rgba="0.9 0.2 0.1 1"/>
    <geom name="screwdriver_handle120" type="box" pos="0 0 0.013" quat="0.5 0.866025 0 0"
          size="0.05 0.0075 0.013" mass="0.0166" friction="0.9 0.01 0.0001" rgba="0.9 0.2 0.1 1"/>
    <geom name="screwdriver_shaft" type="cylinder" fromto="0.05 0 0.013 0.15 0 0.013" size="0.003"
          mass="0.020" friction="0.5 0.005 0.0001" rgba="0.75 0.75 0.78 1"/>
  </body>
</mujoco>
