# The demo model: config `small` on the default synthetic dataset (`make data`). Steps
# replace the paper's epochs (a CPU budget); the losses' structure, Adam, the joint stage's
# step decay and gradient clipping 5.0 are the paper's. Departures, each measured by a
# study row (README "Where the 2D error comes from"):
# - the 2D stages learn from soft-argmax keypoint regression alone (coord_2d, no heatmap
#   MSE): the paper's heatmap loss alone was 18.8 px worse after 600 steps, the mix 2.0 px;
# - learning rates of the from-scratch stages are raised, and the 2D stage runs far longer:
#   every doubling of its steps still bought about 2 px;
# - the weights are averaged (ema_decay) and the average ships: -10 mm of triangulation
#   after 600 steps, M-2D unchanged; a cosine schedule lost 1.4 px there and is not used;
# - the gesture classifier: AdamW with weight decay and label smoothing on its cached-clip
#   stages, the `refit` stage, and the `deployed` stage on the runtime's own keypoints
#   (model/train.py).
model: small
split: heter
batch_size: 8
workers: 1
coord_2d: 1.0
heatmap_weight: 0.0
ema_decay: 0.999
clip_frames: 24
clip_stride: 2
save_every: 500
label_smoothing: 0.1
stages:
  pose_2d: {steps: 48000, lr: 1.0e-3, decay_every: 36000, decay: 0.2}
  bev: {steps: 8000, lr: 5.0e-4, decay_every: 6000, decay: 0.2}
  classifier: {steps: 6000, lr: 5.0e-4, batch_size: 32, weight_decay: 0.05, decay_every: 4000}
  joint: {steps: 1000, lr: 5.0e-5, decay_every: 400, decay: 0.1}
  # The classifier again, on keypoints of the jointly fine-tuned model (what it sees deployed).
  refit: {steps: 6000, lr: 2.5e-4, batch_size: 32, weight_decay: 0.05, decay_every: 4000}
  # The classifier again, on the refit clips and the runtime's KEYFRAME keypoints at 30 and
  # 60 Hz (model/deployed.py): held and tracked frames, as the deployed classifier sees them.
  # Its clips come from a REFINE every 100 ms: trained on the defaults' activity trigger
  # instead, KEYFRAME's Top-1 under the trigger stayed the same and ALWAYS-FULL's was lower,
  # within chance (docs/runtime.md "On the unseen seed").
  deployed: {steps: 3000, lr: 1.0e-4, batch_size: 32, weight_decay: 0.05, decay_every: 2000,
             feeds: [keyframe@30, keyframe@60], runtime_config: runtime/refine_every_100ms.yaml}
