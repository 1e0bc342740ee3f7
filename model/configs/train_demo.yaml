# The demo model: config `small` on the default synthetic dataset (`make data`), on a
# 2-core CPU in about 35 minutes. Steps replace the paper's epochs (a CPU budget); the
# losses, loss weights, Adam, the joint stage's step decay and gradient clipping 5.0
# are the paper's. Learning rates of the from-scratch stages are raised for the budget.
model: small
split: heter
batch_size: 8
workers: 1
clip_frames: 24
clip_stride: 2
save_every: 250
stages:
  pose_2d: {steps: 4000, lr: 1.0e-3}
  bev: {steps: 2500, lr: 5.0e-4}
  classifier: {steps: 2000, lr: 5.0e-4}
  joint: {steps: 600, lr: 5.0e-5, decay_every: 240, decay: 0.1}
