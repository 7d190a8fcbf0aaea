<!-- Cup: hollow, open top, outer r 40 mm, 94 mm tall, 4 mm walls (16 boxes in a ring)
     on an 8 mm base, 160 g. A hand can reach into the opening for a power grasp.
     Body origin at the centre of the object's footprint on the table top; the pos below
     is its home spot on the table (the scene composer replaces it). Worldbody content. -->
<mujoco model="cup">
  <body name="cup" pos="0.60 -0.60 0.66">
    <freejoint name="cup_free"/>
    <geom name="cup_base" type="cylinder" pos="0 0 0.004" size="0.040 0.004" mass="0.032"
          friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall0" type="box" pos="0.03800 0.00000 0.0490" quat="1.00000 0 0 0.00000" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall1" type="box" pos="0.03511 0.01454 0.0490" quat="0.98079 0 0 0.19509" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall2" type="box" pos="0.02687 0.02687 0.0490" quat="0.92388 0 0 0.38268" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall3" type="box" pos="0.01454 0.03511 0.0490" quat="0.83147 0 0 0.55557" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall4" type="box" pos="0.00000 0.03800 0.0490" quat="0.70711 0 0 0.70711" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall5" type="box" pos="-0.01454 0.03511 0.0490" quat="0.55557 0 0 0.83147" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall6" type="box" pos="-0.02687 0.02687 0.0490" quat="0.38268 0 0 0.92388" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall7" type="box" pos="-0.03511 0.01454 0.0490" quat="0.19509 0 0 0.98079" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall8" type="box" pos="-0.03800 0.00000 0.0490" quat="0.00000 0 0 1.00000" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall9" type="box" pos="-0.03511 -0.01454 0.0490" quat="-0.19509 0 0 0.98079" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall10" type="box" pos="-0.02687 -0.02687 0.0490" quat="-0.38268 0 0 0.92388" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall11" type="box" pos="-0.01454 -0.03511 0.0490" quat="-0.55557 0 0 0.83147" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall12" type="box" pos="-0.00000 -0.03800 0.0490" quat="-0.70711 0 0 0.70711" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall13" type="box" pos="0.01454 -0.03511 0.0490" quat="-0.83147 0 0 0.55557" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall14" type="box" pos="0.02687 -0.02687 0.0490" quat="-0.92388 0 0 0.38268" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
    <geom name="cup_wall15" type="box" pos="0.03511 -0.01454 0.0490" quat="-0.98079 0 0 0.19509" size="0.002 0.00846 0.0450" mass="0.008" friction="0.8 0.01 0.0001" rgba="0.95 0.95 0.9 1"/>
  </body>
</mujoco>
