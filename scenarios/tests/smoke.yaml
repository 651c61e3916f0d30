# A short, small run used by the end-to-end smoke test: every library on the path, in seconds.
extends: ../demo/approach_joint_pd.yaml

simulation:
  duration_s: 1.5

trajectory:
  start_s: 0
  duration_s: 1.5

render:
  width: 320
  height: 240
  fps: 10
  antialiasing: fxaa              # the default path (MSAA is covered by the golden images)
  panels:                         # the ImGui overlay on every frame (its blending must keep alpha opaque)
    - plot: joint_torques
      rect: [0.55, 0.05, 0.42, 0.4]

outputs:
  telemetry_every_ticks: 10
  snapshot_every_frames: 5
  video: true
  video_preset: ultrafast
