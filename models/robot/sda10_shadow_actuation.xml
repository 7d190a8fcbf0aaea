<!-- Actuation of the SDA10 right arm + Shadow Hand: contact exclusions, the J1/J2
     coupling, and 27 position actuators (7 arm + 20 hand, the real hand's set).
     Top-level content: include at the top level of a scene, after the worldbody.
     Adjacent-link contacts: MuJoCo already drops parent-child pairs; the pairs below
     are the further neighbours whose primitives touch or overlap within the joint
     ranges (checked by test_teleop). -->
<mujoco model="sda10_shadow_actuation">
  <contact>
    <exclude body1="torso_link_b1" body2="arm_right_link_1_s"/>
    <exclude body1="arm_right_link_6_b" body2="rh_forearm"/>
    <exclude body1="rh_forearm" body2="rh_palm"/>
    <exclude body1="rh_palm" body2="rh_ffproximal"/>
    <exclude body1="rh_ffproximal" body2="rh_ffdistal"/>
    <exclude body1="rh_palm" body2="rh_mfproximal"/>
    <exclude body1="rh_mfproximal" body2="rh_mfdistal"/>
    <exclude body1="rh_palm" body2="rh_rfproximal"/>
    <exclude body1="rh_rfproximal" body2="rh_rfdistal"/>
    <exclude body1="rh_palm" body2="rh_lfknuckle"/>
    <exclude body1="rh_palm" body2="rh_lfproximal"/>
    <exclude body1="rh_lfproximal" body2="rh_lfdistal"/>
    <exclude body1="rh_lfmetacarpal" body2="rh_lfproximal"/>
    <exclude body1="rh_lfmetacarpal" body2="rh_rfknuckle"/>
    <exclude body1="rh_lfmetacarpal" body2="rh_rfproximal"/>
    <exclude body1="rh_palm" body2="rh_thproximal"/>
    <exclude body1="rh_palm" body2="rh_thhub"/>
    <exclude body1="rh_thbase" body2="rh_thhub"/>
    <exclude body1="rh_thproximal" body2="rh_thmiddle"/>
    <exclude body1="rh_thhub" body2="rh_thdistal"/>
    <exclude body1="rh_wrist" body2="rh_thbase"/>
  </contact>
  <tendon>
    <fixed name="rh_FFJ0" class="rh">
      <joint joint="rh_FFJ2" coef="1"/>
      <joint joint="rh_FFJ1" coef="1"/>
    </fixed>
    <fixed name="rh_MFJ0" class="rh">
      <joint joint="rh_MFJ2" coef="1"/>
      <joint joint="rh_MFJ1" coef="1"/>
    </fixed>
    <fixed name="rh_RFJ0" class="rh">
      <joint joint="rh_RFJ2" coef="1"/>
      <joint joint="rh_RFJ1" coef="1"/>
    </fixed>
    <fixed name="rh_LFJ0" class="rh">
      <joint joint="rh_LFJ2" coef="1"/>
      <joint joint="rh_LFJ1" coef="1"/>
    </fixed>
  </tendon>
  <equality>
    <joint name="rh_FFJ1_eq_J2" joint1="rh_FFJ1" joint2="rh_FFJ2" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="rh_MFJ1_eq_J2" joint1="rh_MFJ1" joint2="rh_MFJ2" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="rh_RFJ1_eq_J2" joint1="rh_RFJ1" joint2="rh_RFJ2" polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="rh_LFJ1_eq_J2" joint1="rh_LFJ1" joint2="rh_LFJ2" polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>
  <actuator>
    <position name="arm_right_1_s" class="sda10" joint="arm_right_joint_1_s" ctrlrange="-3.1416 3.1416"/>
    <position name="arm_right_2_l" class="sda10" joint="arm_right_joint_2_l" ctrlrange="-1.9199 1.9199"/>
    <position name="arm_right_3_e" class="sda10" joint="arm_right_joint_3_e" ctrlrange="-2.9671 2.9671"/>
    <position name="arm_right_4_u" class="sda10" joint="arm_right_joint_4_u" ctrlrange="-2.3562 2.3562"/>
    <position name="arm_right_5_r" class="sda10_wrist" joint="arm_right_joint_5_r" ctrlrange="-3.1416 3.1416"/>
    <position name="arm_right_6_b" class="sda10_wrist" joint="arm_right_joint_6_b" ctrlrange="-1.9199 1.9199"/>
    <position name="arm_right_7_t" class="sda10_flange" joint="arm_right_joint_7_t" ctrlrange="-3.1416 3.1416"/>
    <position name="rh_A_WRJ2" class="rh" joint="rh_WRJ2" ctrlrange="-0.523599 0.174533" kp="10" forcerange="-10 10"/>
    <position name="rh_A_WRJ1" class="rh" joint="rh_WRJ1" ctrlrange="-0.698132 0.488692" kp="8" forcerange="-5 5"/>
    <position name="rh_A_THJ5" class="rh" joint="rh_THJ5" ctrlrange="-1.0472 1.0472" kp="0.4" forcerange="-3 3"/>
    <position name="rh_A_THJ4" class="rh" joint="rh_THJ4" ctrlrange="0 1.22173" kp="1" forcerange="-2 2"/>
    <position name="rh_A_THJ3" class="rh" joint="rh_THJ3" ctrlrange="-0.20944 0.20944" kp="0.5" forcerange="-1 1"/>
    <position name="rh_A_THJ2" class="rh" joint="rh_THJ2" ctrlrange="-0.698132 0.698132" kp="1.5" forcerange="-1 1"/>
    <position name="rh_A_THJ1" class="rh" joint="rh_THJ1" ctrlrange="-0.261799 1.5708" kp="1" forcerange="-1 1"/>
    <position name="rh_A_FFJ4" class="rh" joint="rh_FFJ4" ctrlrange="-0.349066 0.349066" kp="1" forcerange="-1 1"/>
    <position name="rh_A_FFJ3" class="rh" joint="rh_FFJ3" ctrlrange="-0.261799 1.5708" kp="1" forcerange="-1 1"/>
    <position name="rh_A_FFJ0" class="rh" tendon="rh_FFJ0" ctrlrange="0 3.1415" kp="0.5" forcerange="-1 1"/>
    <position name="rh_A_MFJ4" class="rh" joint="rh_MFJ4" ctrlrange="-0.349066 0.349066" kp="1" forcerange="-1 1"/>
    <position name="rh_A_MFJ3" class="rh" joint="rh_MFJ3" ctrlrange="-0.261799 1.5708" kp="1" forcerange="-1 1"/>
    <position name="rh_A_MFJ0" class="rh" tendon="rh_MFJ0" ctrlrange="0 3.1415" kp="0.5" forcerange="-1 1"/>
    <position name="rh_A_RFJ4" class="rh" joint="rh_RFJ4" ctrlrange="-0.349066 0.349066" kp="1" forcerange="-1 1"/>
    <position name="rh_A_RFJ3" class="rh" joint="rh_RFJ3" ctrlrange="-0.261799 1.5708" kp="1" forcerange="-1 1"/>
    <position name="rh_A_RFJ0" class="rh" tendon="rh_RFJ0" ctrlrange="0 3.1415" kp="0.5" forcerange="-1 1"/>
    <position name="rh_A_LFJ5" class="rh" joint="rh_LFJ5" ctrlrange="0 0.785398" kp="1" forcerange="-1 1"/>
    <position name="rh_A_LFJ4" class="rh" joint="rh_LFJ4" ctrlrange="-0.349066 0.349066" kp="1" forcerange="-1 1"/>
    <position name="rh_A_LFJ3" class="rh" joint="rh_LFJ3" ctrlrange="-0.261799 1.5708" kp="1" forcerange="-1 1"/>
    <position name="rh_A_LFJ0" class="rh" tendon="rh_LFJ0" ctrlrange="0 3.1415" kp="0.5" forcerange="-1 1"/>
  </actuator>
</mujoco>
