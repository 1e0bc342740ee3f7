# The demo model: config `small` on the default synthetic dataset (`make data`), on a
# 2-core CPU in about 75 minutes. Steps replace the paper's epochs (a CPU budget); the
# losses, loss weights, Adam, the joint stage's step decay and gradient clipping 5.0
# are the paper's. Two departures, both for the budget: learning rates of the
# from-scratch stages are raised, and a soft-argmax keypoint term (coord_2d) joins the
# heatmap loss - without it the 2D stage was still at a 37 px median error after 2,750
# steps; with it, 18 px after 600. The gesture classifier departs further: AdamW with weight
# decay and label smoothing on its cached-clip stages, and the `refit` stage (model/train.py).
model: small
split: heter
batch_size: 8
workers: 1
coord_2d: 1.0
clip_frames: 24
clip_stride: 2
save_every: 250
label_smoothing: 0.1
stages:
  pose_2d: {steps: 9000, lr: 1.0e-3, decay_every: 6000, decay: 0.2}
  bev: {steps: 3000, lr: 5.0e-4, decay_every: 2000, decay: 0.2}
  classifier: {steps: 6000, lr: 5.0e-4, batch_size: 32, weight_decay: 0.05, decay_every: 4000}
  joint: {steps: 500, lr: 5.0e-5, decay_every: 200, decay: 0.1}
  # The classifier again, on keypoints of the jointly fine-tuned model (what it sees deployed).
  refit: {steps: 6000, lr: 2.5e-4, batch_size: 32, weight_decay: 0.05, decay_every: 4000}
