<!-- Motoman SDA10 right arm (SDA10F figures, ros-industrial motoman_sda10f_support,
     reference robot-kinematics.md section 2), torso fixed at angle 0, with the right
     Shadow Hand on its flange. World = base_link: z up, x forward.
     Authored in the flattened zero pose (reference 2.3): every arm body has identity
     orientation, so joint axes are written in world axes. At q = 0 the arm sticks out
     sideways (-y) at shoulder height 1.2 m.
     Masses are PLACEHOLDERS: no source gives arm masses or inertias; the figures below
     are round numbers of the right order for a 10 kg-payload arm. Inertias follow from
     the capsules. Collision primitives are sized from the collision meshes (2.4).
     Worldbody content: include inside <worldbody>. -->
<mujoco model="sda10_right_arm">
  <body name="base_link" pos="0 0 0">
    <!-- pedestal, x -0.343..0.157, y +-0.25, z 0..0.893 (measured) -->
    <geom name="pedestal" type="box" pos="-0.093 0 0.4465" size="0.25 0.25 0.4465"
          contype="1" conaffinity="1" rgba="0.3 0.35 0.5 1"/>
    <body name="torso_link_b1" pos="0 0 1.2">
      <!-- torso joint b1 held at 0 (fixed); torso mesh x -0.122..0.222, y +-0.129,
           z 0.880..1.339 -->
      <geom name="torso" type="box" pos="0.05 0 -0.0905" size="0.172 0.129 0.2295"
            contype="1" conaffinity="1" rgba="0.3 0.35 0.5 1"/>
      <body name="arm_right_link_1_s" pos="0.1 -0.265 0" childclass="sda10">
        <joint name="arm_right_joint_1_s" axis="0 1 0" range="-3.1416 3.1416"/>
        <geom name="arm_right_link_1_s" fromto="0 0.085 0 0 0.005 0" size="0.09" mass="12"/>
        <body name="arm_right_link_2_l" pos="0 0 0">
          <joint name="arm_right_joint_2_l" axis="0 0 1" range="-1.9199 1.9199"/>
          <geom name="arm_right_link_2_l" fromto="0 0 0 0 -0.126 0" size="0.09" mass="10"/>
          <body name="arm_right_link_3_e" pos="0 -0.36 0">
            <joint name="arm_right_joint_3_e" axis="0 1 0" range="-2.9671 2.9671"/>
            <geom name="arm_right_link_3_e" fromto="0 0.11 0 0 0 0" size="0.07" mass="7"/>
            <body name="arm_right_link_4_u" pos="0 0 0">
              <joint name="arm_right_joint_4_u" axis="0 0 -1" range="-2.3562 2.3562"/>
              <geom name="arm_right_link_4_u" fromto="0 0 0 0 -0.17 0" size="0.07" mass="6"/>
              <body name="arm_right_link_5_r" pos="0 -0.36 0">
                <joint name="arm_right_joint_5_r" axis="0 -1 0" range="-3.1416 3.1416"
                       class="sda10_wrist"/>
                <geom name="arm_right_link_5_r" fromto="0 0.092 0 0 -0.002 0" size="0.058"
                      mass="4"/>
                <body name="arm_right_link_6_b" pos="0 0 0">
                  <joint name="arm_right_joint_6_b" axis="0 0 -1" range="-1.9199 1.9199"
                         class="sda10_wrist"/>
                  <geom name="arm_right_link_6_b" fromto="0 0.003 0 0 -0.098 0"
                        size="0.057" mass="3"/>
                  <body name="arm_right_link_7_t" pos="0 -0.155 0">
                    <joint name="arm_right_joint_7_t" axis="0 -1 0" range="-3.1416 3.1416"
                           class="sda10_flange"/>
                    <!-- flange disc r 0.040, 13.7 mm thick, face at the body origin -->
                    <geom name="arm_right_flange" type="cylinder" fromto="0 0.014 0 0 0 0"
                          size="0.04" mass="0.8"/>
                    <site name="arm_right_tool0" quat="0.70711 0.70711 0 0" size="0.005"
                          group="3"/>
                    <include file="robot/shadow_hand_right_body.xml"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
