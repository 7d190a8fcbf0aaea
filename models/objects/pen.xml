<!-- Pen lying along x: a thick ballpoint (grip-barrel pens are 14-15 mm across), r 7 mm,
     140 mm long, 20 g. condim 6: rolling friction (0.1 mm) stops a pen rolling on the
     table within ~2 cm, as a real one does, instead of rolling on for ever.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="pen">
  <body name="pen" pos="1.05 -0.45 0.66">
    <freejoint name="pen_free"/>
    <geom name="pen" type="capsule" fromto="-0.063 0 0.007 0.063 0 0.007" size="0.007" mass="0.020"
          condim="6" friction="0.7 0.01 0.0001" rgba="0.1 0.2 0.7 1"/>
  </body>
</mujoco>
