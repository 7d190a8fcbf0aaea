<!-- 3.5 inch floppy disk: 90 x 94 x 3.3 mm, 20 g, smooth plastic.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="floppy_disk">
  <body name="floppy_disk" pos="0.80 -0.10 0.66">
    <freejoint name="floppy_disk_free"/>
    <geom name="floppy_disk" type="box" pos="0 0 0.00165" size="0.045 0.047 0.00165" mass="0.020"
          friction="0.4 0.005 0.0001" rgba="0.1 0.1 0.12 1"/>
  </body>
</mujoco>
