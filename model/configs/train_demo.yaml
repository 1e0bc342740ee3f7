# The demo model: config `small` on the default synthetic dataset, on a 2-core CPU.
# Steps replace the paper's epochs (a CPU budget); losses, weights, Adam, the joint
# stage's step decay and gradient clipping 5.0 are the paper's.
model: small
split: heter
batch_size: 8
clip_frames: 24
stages:
  pose_2d: {steps: 3000, lr: 1.0e-3}
  bev: {steps: 1500, lr: 5.0e-4}
  classifier: {steps: 1500, lr: 5.0e-4}
  joint: {steps: 1000, lr: 5.0e-5, decay_every: 400, decay: 0.1}
