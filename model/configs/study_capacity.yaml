# Where the long run's 2D curve flattens (README "Training and evaluation"): whether capacity
# or input resolution, not steps, bounds M-2D. Each row trains the 2D stage of the demo
# recipe from scratch with one change, scored against the first on the same held-out
# frames. `python -m model study --spec capacity` runs it. The model's input must divide the
# sensor, so the input row runs on data drawn at 640 x 360 (`sim generate --resolution
# 640x360`, training and held-out alike) with `--rows "input 640 x 360"`, into its own
# --out; it needs more than 24 GiB of memory.
base:
  train: demo
  steps: 2400
rows:
  - name: demo recipe
  - name: backbone x1.5 wide
    model: {backbone: {stage_channels: [36, 72, 96, 144], decoder_channels: [96, 72, 48]}}
  - name: backbone x2 wide
    model: {backbone: {stem_channels: 32, stage_channels: [48, 96, 128, 192], decoder_channels: [128, 96, 64]}}
  - name: input 640 x 360
    model: {input: {height: 360, width: 640}}
