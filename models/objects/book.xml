<!-- Paperback book lying flat: 200 x 150 x 30 mm, 500 g.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="book">
  <body name="book" pos="1.00 -0.15 0.66">
    <freejoint name="book_free"/>
    <geom name="book" type="box" pos="0 0 0.015" size="0.10 0.075 0.015" mass="0.5"
          friction="0.6 0.005 0.0001" rgba="0.2 0.4 0.8 1"/>
  </body>
</mujoco>
