# The long run's recipe (README "Training and evaluation"): the best-supported change of
# study_2d.yaml (soft-argmax regression alone) as the reference, then a schedule and a
# weight average on top of it, each a 2D stage from scratch scored on the same held-out
# frames. `python -m model study --spec recipe` runs it.
base:
  train: demo
  steps: 600
rows:
  - name: soft-argmax alone
    train: {heatmap_weight: 0.0}
  - name: soft-argmax alone, cosine schedule
    train: {heatmap_weight: 0.0, stages: {pose_2d: {schedule: cosine, decay: 0.02, warmup: 30}}}
  - name: soft-argmax alone, cosine schedule, weight average
    train: {heatmap_weight: 0.0, ema_decay: 0.99, stages: {pose_2d: {schedule: cosine, decay: 0.02, warmup: 30}}}
  - name: soft-argmax alone, weight average
    train: {heatmap_weight: 0.0, ema_decay: 0.99}
