# Demo: the chaser's arm moves its end effector from (0.55, 0.41) m towards the target's face under the
# baseline joint_pd law (quintic joint path, reaction wheel holding the attitude). The joint goal is the
# IK of the EE 2 cm short of the face with the base at rest; the base recoils, so the EE ends a little off.
# No contact: the contact-phase laws (MBPD, impedance, CCC) come with scenarios/paper/fig*.yaml.
extends: ../paper/system.yaml

simulation:
  step_s: 1.0e-4
  duration_s: 12
  seed: 1

controller:
  law: joint_pd
  manipulator_rate_hz: 1000
  spacecraft_rate_hz: 1000
  joint_pd: {natural_frequency_radps: 4.0, damping_ratio: 1.0}
  attitude: {natural_frequency_radps: 0.6, damping_ratio: 1.0}

trajectory:
  start_s: 0.5
  duration_s: 8
  # Inverse kinematics of the EE at (0, 0.88) m, 90 deg, same elbow branch as the start.
  joint_goal_deg: [39.588, -95.12, 55.532]

render:
  width: 1280
  height: 720
  fps: 30
  camera: {preset: top_down}

outputs:
  telemetry_every_ticks: 10
  snapshot_every_frames: 60
  video: true
