group_name: panda_arm
allowed_planning_time: 10
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.403973
      - joint_name: panda_joint2
        position: 0.291498
      - joint_name: panda_joint3
        position: 0.482006
      - joint_name: panda_joint4
        position: -2.017461
      - joint_name: panda_joint5
        position: 2.698951
      - joint_name: panda_joint6
        position: 2.053621
      - joint_name: panda_joint7
        position: -2.244509
