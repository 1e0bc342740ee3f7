# Seconds-long run of every stage on the tiny model and tiny dataset: for tests.
model: tiny
split: heter
batch_size: 2
workers: 0
clip_frames: 8
clip_stride: 4
save_every: 2
stages:
  pose_2d: {steps: 4, lr: 1.0e-3}
  bev: {steps: 3, lr: 1.0e-3}
  classifier: {steps: 3, lr: 1.0e-3}
  joint: {steps: 2, lr: 5.0e-5, decay_every: 1, decay: 0.1}
  refit: {steps: 2, lr: 1.0e-3, batch_size: 4, weight_decay: 0.05}
  deployed: {steps: 2, lr: 1.0e-3, batch_size: 4, feeds: [keyframe@60]}
