<!-- Shadow Dexterous Hand E3M5, right, with its forearm (reference robot-kinematics.md
     section 1; menagerie right_hand.xml figures for everything from the wrist on).
     FOREARM FRAME CONVENTION: sr_description. The wrist sits at (0, -0.010, 0.21301) in
     the forearm with no rotation, so at WRJ = 0 the forearm axes are parallel to the
     palm axes and the palmar side is forearm -y. (Menagerie's forearm frame is this one
     turned 90 deg about z.) Palm frame: +z wrist -> fingers, +x towards index and
     thumb, -y palmar.
     Mounting: forearm +z = tool0 +z (out of the flange), forearm origin on the flange
     face, no adapter plate, no roll: at arm q = 0 the palm faces down (world -z).
     J1/J2 of FF, MF, RF, LF: a fixed tendon J1 + J2 driven by one position actuator
     (as on the real hand's J0) plus a joint equality J1 = J2 (shadow_hand_right.xml),
     so the IK's one variable per pair is what the hand executes.
     Masses and COMs from menagerie (reference 1.6); inertias are ours (solid primitives).
     Body-tree content: included inside the arm's flange body. -->
<mujoco model="shadow_hand_right_body">
  <body name="rh_forearm" pos="0 0 0" quat="0.70711 0.70711 0 0" childclass="rh">
    <inertial pos="0 0 0.09" mass="3.0" diaginertia="0.0134 0.0134 0.0068"/>
    <geom name="rh_forearm" type="cylinder" fromto="0 0 0 0 0 0.17" size="0.0675"
          rgba="0.6 0.6 0.62 1"/>
    <geom name="rh_forearm_wrist" type="box" pos="0 0 0.181" quat="0.92388 0 0 0.382683"
          size="0.035 0.035 0.035" rgba="0.6 0.6 0.62 1"/>
    <body name="rh_wrist" pos="0 -0.010 0.21301">
      <inertial pos="0 0 0.029" mass="0.1" diaginertia="6.4e-5 6.4e-5 2.0e-5"/>
      <joint name="rh_WRJ2" axis="0 1 0" range="-0.523599 0.174533"/>
      <geom name="rh_wrist" type="cylinder" fromto="0 -0.015 0 0 0.015 0" size="0.0135"/>
      <body name="rh_palm" pos="0 0 0.034">
        <inertial pos="0 0 0.035" mass="0.3" diaginertia="3.1e-4 3.6e-4 1.2e-4"/>
        <joint name="rh_WRJ1" axis="1 0 0" range="-0.698132 0.488692"/>
        <geom name="rh_palm" type="box" pos="0.010 0 0.040" size="0.032 0.012 0.050"/>
        <site name="rh_palm" pos="0 0 0" size="0.004"/>
        <body name="rh_ffknuckle" pos="0.033 0 0.095">
          <inertial pos="0 0 0" mass="0.008" diaginertia="3.2e-7 2.6e-7 2.6e-7"/>
          <joint name="rh_FFJ4" axis="0 -1 0" range="-0.349066 0.349066"/>
          <geom name="rh_ffknuckle" type="cylinder" fromto="-0.009 0 0 0.009 0 0" size="0.009"/>
          <body name="rh_ffproximal" pos="0 0 0">
            <inertial pos="0 0 0.0225" mass="0.030" diaginertia="9.0e-6 9.0e-6 1.2e-6"/>
            <joint name="rh_FFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
            <geom name="rh_ffproximal" type="capsule" fromto="0 0 0.005 0 0 0.045" size="0.009"/>
            <body name="rh_ffmiddle" pos="0 0 0.045">
              <inertial pos="0 0 0.0125" mass="0.017" diaginertia="1.9e-6 1.9e-6 6.9e-7"/>
              <joint name="rh_FFJ2" axis="1 0 0" range="0 1.5708"/>
              <geom name="rh_ffmiddle" type="capsule" fromto="0 0 0 0 0 0.025" size="0.009"/>
              <body name="rh_ffdistal" pos="0 0 0.025">
                <inertial pos="0 0 0.0131" mass="0.013" diaginertia="1.3e-6 1.3e-6 4.2e-7"/>
                <joint name="rh_FFJ1" axis="1 0 0" range="0 1.5708"/>
                <geom name="rh_ffdistal" class="rh_tip" type="capsule" fromto="0 0 0.006 0 0 0.024" size="0.008"/>
                <!-- contact point (thesis 3.5.2 "middle of the roundest part"): on the rounded
                     end, 45 deg between pad and tip, on our capsule's surface (reference 1.4 alt.
                     point (0, -0.0045, 0.0295) is on the mesh). Palm down with the fingers curled
                     this is the point that meets the table; the pad centre (rh_ffpad) meets it only
                     when the distal phalanx lies flat. -->
                <site name="rh_fftip" pos="0 -0.005657 0.029657"/>
                <site name="rh_ffpad" pos="0 -0.0070 0.0170"/>
                <!-- sr_description tip frame (reference 1.2 notes), for checks -->
                <site name="rh_fftip_frame" pos="0 0 0.026"/>
              </body>
            </body>
          </body>
        </body>
        <body name="rh_mfknuckle" pos="0.011 0 0.099">
          <inertial pos="0 0 0" mass="0.008" diaginertia="3.2e-7 2.6e-7 2.6e-7"/>
          <joint name="rh_MFJ4" axis="0 -1 0" range="-0.349066 0.349066"/>
          <geom name="rh_mfknuckle" type="cylinder" fromto="-0.009 0 0 0.009 0 0" size="0.009"/>
          <body name="rh_mfproximal" pos="0 0 0">
            <inertial pos="0 0 0.0225" mass="0.030" diaginertia="9.0e-6 9.0e-6 1.2e-6"/>
            <joint name="rh_MFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
            <geom name="rh_mfproximal" type="capsule" fromto="0 0 0.005 0 0 0.045" size="0.009"/>
            <body name="rh_mfmiddle" pos="0 0 0.045">
              <inertial pos="0 0 0.0125" mass="0.017" diaginertia="1.9e-6 1.9e-6 6.9e-7"/>
              <joint name="rh_MFJ2" axis="1 0 0" range="0 1.5708"/>
              <geom name="rh_mfmiddle" type="capsule" fromto="0 0 0 0 0 0.025" size="0.009"/>
              <body name="rh_mfdistal" pos="0 0 0.025">
                <inertial pos="0 0 0.0131" mass="0.013" diaginertia="1.3e-6 1.3e-6 4.2e-7"/>
                <joint name="rh_MFJ1" axis="1 0 0" range="0 1.5708"/>
                <geom name="rh_mfdistal" class="rh_tip" type="capsule" fromto="0 0 0.006 0 0 0.024" size="0.008"/>
                <!-- contact point (thesis 3.5.2 "middle of the roundest part"): on the rounded
                     end, 45 deg between pad and tip, on our capsule's surface (reference 1.4 alt.
                     point (0, -0.0045, 0.0295) is on the mesh). Palm down with the fingers curled
                     this is the point that meets the table; the pad centre (rh_mfpad) meets it only
                     when the distal phalanx lies flat. -->
                <site name="rh_mftip" pos="0 -0.005657 0.029657"/>
                <site name="rh_mfpad" pos="0 -0.0070 0.0170"/>
                <!-- sr_description tip frame (reference 1.2 notes), for checks -->
                <site name="rh_mftip_frame" pos="0 0 0.026"/>
              </body>
            </body>
          </body>
        </body>
        <body name="rh_rfknuckle" pos="-0.011 0 0.095">
          <inertial pos="0 0 0" mass="0.008" diaginertia="3.2e-7 2.6e-7 2.6e-7"/>
          <joint name="rh_RFJ4" axis="0 1 0" range="-0.349066 0.349066"/>
          <geom name="rh_rfknuckle" type="cylinder" fromto="-0.009 0 0 0.009 0 0" size="0.009"/>
          <body name="rh_rfproximal" pos="0 0 0">
            <inertial pos="0 0 0.0225" mass="0.030" diaginertia="9.0e-6 9.0e-6 1.2e-6"/>
            <joint name="rh_RFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
            <geom name="rh_rfproximal" type="capsule" fromto="0 0 0.005 0 0 0.045" size="0.009"/>
            <body name="rh_rfmiddle" pos="0 0 0.045">
              <inertial pos="0 0 0.0125" mass="0.017" diaginertia="1.9e-6 1.9e-6 6.9e-7"/>
              <joint name="rh_RFJ2" axis="1 0 0" range="0 1.5708"/>
              <geom name="rh_rfmiddle" type="capsule" fromto="0 0 0 0 0 0.025" size="0.009"/>
              <body name="rh_rfdistal" pos="0 0 0.025">
                <inertial pos="0 0 0.0131" mass="0.013" diaginertia="1.3e-6 1.3e-6 4.2e-7"/>
                <joint name="rh_RFJ1" axis="1 0 0" range="0 1.5708"/>
                <geom name="rh_rfdistal" class="rh_tip" type="capsule" fromto="0 0 0.006 0 0 0.024" size="0.008"/>
                <!-- contact point (thesis 3.5.2 "middle of the roundest part"): on the rounded
                     end, 45 deg between pad and tip, on our capsule's surface (reference 1.4 alt.
                     point (0, -0.0045, 0.0295) is on the mesh). Palm down with the fingers curled
                     this is the point that meets the table; the pad centre (rh_rfpad) meets it only
                     when the distal phalanx lies flat. -->
                <site name="rh_rftip" pos="0 -0.005657 0.029657"/>
                <site name="rh_rfpad" pos="0 -0.0070 0.0170"/>
                <!-- sr_description tip frame (reference 1.2 notes), for checks -->
                <site name="rh_rftip_frame" pos="0 0 0.026"/>
              </body>
            </body>
          </body>
        </body>
        <body name="rh_lfmetacarpal" pos="-0.033 0 0.02071">
          <inertial pos="0 0 0.04" mass="0.030" diaginertia="7.5e-6 7.5e-6 2.5e-6"/>
          <joint name="rh_LFJ5" axis="0.573576 0 0.819152" range="0 0.785398"/>
          <geom name="rh_lfmetacarpal" type="box" pos="0.002 0 0.033" size="0.011 0.012 0.025"/>
          <body name="rh_lfknuckle" pos="0 0 0.06579">
            <inertial pos="0 0 0" mass="0.008" diaginertia="3.2e-7 2.6e-7 2.6e-7"/>
            <joint name="rh_LFJ4" axis="0 1 0" range="-0.349066 0.349066"/>
            <geom name="rh_lfknuckle" type="cylinder" fromto="-0.009 0 0 0.009 0 0" size="0.009"/>
            <body name="rh_lfproximal" pos="0 0 0">
              <inertial pos="0 0 0.0225" mass="0.030" diaginertia="9.0e-6 9.0e-6 1.2e-6"/>
              <joint name="rh_LFJ3" axis="1 0 0" range="-0.261799 1.5708"/>
              <geom name="rh_lfproximal" type="capsule" fromto="0 0 0.005 0 0 0.045" size="0.009"/>
              <body name="rh_lfmiddle" pos="0 0 0.045">
                <inertial pos="0 0 0.0125" mass="0.017" diaginertia="1.9e-6 1.9e-6 6.9e-7"/>
                <joint name="rh_LFJ2" axis="1 0 0" range="0 1.5708"/>
                <geom name="rh_lfmiddle" type="capsule" fromto="0 0 0 0 0 0.025" size="0.009"/>
                <body name="rh_lfdistal" pos="0 0 0.025">
                  <inertial pos="0 0 0.0131" mass="0.013" diaginertia="1.3e-6 1.3e-6 4.2e-7"/>
                  <joint name="rh_LFJ1" axis="1 0 0" range="0 1.5708"/>
                  <geom name="rh_lfdistal" class="rh_tip" type="capsule" fromto="0 0 0.006 0 0 0.024" size="0.008"/>
                  <!-- contact point (thesis 3.5.2 "middle of the roundest part"): on the rounded
                       end, 45 deg between pad and tip, on our capsule's surface (reference 1.4 alt.
                       point (0, -0.0045, 0.0295) is on the mesh). Palm down with the fingers curled
                       this is the point that meets the table; the pad centre (rh_lfpad) meets it only
                       when the distal phalanx lies flat. -->
                  <site name="rh_lftip" pos="0 -0.005657 0.029657"/>
                  <site name="rh_lfpad" pos="0 -0.0070 0.0170"/>
                  <!-- sr_description tip frame (reference 1.2 notes), for checks -->
                  <site name="rh_lftip_frame" pos="0 0 0.026"/>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="rh_thbase" pos="0.034 -0.00858 0.029" quat="0.92388 0 0.382683 0">
          <inertial pos="0 0 0" mass="0.010" diaginertia="6.8e-7 6.8e-7 6.8e-7"/>
          <joint name="rh_THJ5" axis="0 0 -1" range="-1.0472 1.0472"/>
          <geom name="rh_thbase" type="sphere" size="0.013"/>
          <body name="rh_thproximal" pos="0 0 0">
            <inertial pos="0 0 0.019" mass="0.040" diaginertia="5.5e-6 5.5e-6 2.2e-6"/>
            <joint name="rh_THJ4" axis="1 0 0" range="0 1.22173"/>
            <geom name="rh_thproximal" type="capsule" fromto="0 0 0.011 0 0 0.029" size="0.0105"/>
            <body name="rh_thhub" pos="0 0 0.038">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2.4e-7 2.4e-7 2.4e-7"/>
              <joint name="rh_THJ3" axis="1 0 0" range="-0.20944 0.20944"/>
              <geom name="rh_thhub" type="sphere" size="0.011"/>
              <body name="rh_thmiddle" pos="0 0 0">
                <inertial pos="0 0 0.016" mass="0.020" diaginertia="2.2e-6 2.2e-6 8.1e-7"/>
                <joint name="rh_THJ2" axis="0 -1 0" range="-0.698132 0.698132"/>
                <geom name="rh_thmiddle" type="capsule" fromto="0 0 0.003 0 0 0.021" size="0.009"/>
                <geom name="rh_thmiddle_end" type="sphere" pos="0 0 0.030" size="0.010"/>
                <body name="rh_thdistal" pos="0 0 0.032" quat="0.70711 0 0 -0.70711">
                  <inertial pos="0 0 0.0146" mass="0.017" diaginertia="1.6e-6 1.6e-6 6.1e-7"/>
                  <joint name="rh_THJ1" axis="1 0 0" range="-0.261799 1.5708"/>
                  <geom name="rh_thdistal" class="rh_tip" type="capsule" fromto="0 0 0.006 0 0 0.0255" size="0.0095"/>
                  <!-- contact point: the thumb's outer side (thesis 3.5.2), reference 1.4 "+x side":
                       at THJ1..5 = 0 it faces palmar, so palm-down it meets the table. The sign is
                       our reading of the thesis (its figure is missing). -->
                  <site name="rh_thtip" pos="0.0103 0 0.0160"/>
                  <site name="rh_thpad" pos="0 -0.0085 0.0170"/>
                  <site name="rh_thtip_frame" pos="0 0 0.0275"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
