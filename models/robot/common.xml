<!-- Shared settings of every sticky robot scene: compiler, physics options, default
     classes of the SDA10 arm and the Shadow Hand. Include paths in all model files are
     relative to models/ (MuJoCo resolves nested includes against the main file's
     directory; the C++ composer inlines them the same way). -->
<mujoco model="sticky_common">
  <compiler angle="radian" autolimits="true"/>
  <!-- 2 ms step (10 physics steps per 50 Hz control step); elliptic cones with a raised
       impratio and a few noslip iterations for objects held by friction. -->
  <option timestep="0.002" cone="elliptic" impratio="10" noslip_iterations="3"
          iterations="50"/>
  <!-- Constraint capacity: scenarios stay under 20 contacts and 90 constraint rows,
       but the IK's collision check can see a hand pushed into the table or folded on
       itself with over 100 contacts at once, so the contact buffer is sized for that.
       MuJoCo 2.2.2 sizes its stack from njmax squared (5 njmax^2 numbers): njmax 3000
       gave 370 MB per mjData, whose clearing took over half of a scenario's time;
       njmax 1000 gives 41 MB. -->
  <size njmax="1000" nconmax="500"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <default>
    <default class="sda10">
      <!-- Arm: stiff position servos; armature stands for the reflected motor inertia.
           Gravity is compensated in code (MuJoCo 2.2.2 has no gravcomp). -->
      <joint damping="150" armature="0.5"/>
      <geom type="capsule" contype="1" conaffinity="1" rgba="0.85 0.85 0.88 1"
            friction="0.6 0.005 0.0001"/>
      <position kp="5000" forcerange="-600 600"/>
      <default class="sda10_wrist">
        <joint damping="60"/>
        <position kp="2000" forcerange="-300 300"/>
      </default>
      <default class="sda10_flange">
        <joint damping="20"/>
        <position kp="500" forcerange="-100 100"/>
      </default>
    </default>
    <default class="rh">
      <!-- Hand: compliant position servos with the menagerie gains and force ranges. -->
      <joint damping="0.05" armature="0.0002" frictionloss="0.01"/>
      <geom contype="1" conaffinity="1" rgba="0.2 0.2 0.22 1" friction="0.8 0.005 0.0001"/>
      <site group="3" size="0.002" rgba="1 0 0 1"/>
      <position kp="1" forcerange="-1 1"/>
      <default class="rh_tip">
        <!-- Fingertips: condim 4 adds torsional friction (pen twisting); high sliding
             friction for grasping. -->
        <geom condim="4" friction="1.2 0.02 0.0001" rgba="0.35 0.35 0.4 1"
              solref="0.004 1" solimp="0.95 0.99 0.001"/>
      </default>
    </default>
  </default>
</mujoco>
