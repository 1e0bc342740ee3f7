# Where the 2D error comes from (README "Where the 2D error comes from"): each row trains the
# backbone's 2D stage from scratch with one setting changed from the first row, which is
# the committed recipe (train_demo.yaml) cut to `steps`. `python -m model study` runs it.
base:
  train: demo
  steps: 600
rows:
  - name: demo recipe
  - name: demo recipe, another seed  # how far two runs of one recipe differ
    train: {seed: 1}
  - name: heatmap MSE alone
    train: {coord_2d: 0.0}
  - name: soft-argmax alone
    train: {heatmap_weight: 0.0}
  - name: heatmap sigma 1 px
    train: {heatmap_sigma: 1.0}
  - name: no polarity swap or window jitter
    train: {polarity_swap: 0.0, window_jitter: 0.0}
  - name: sensor augmentation
    train: {event_drop: 0.4, drop_pattern: 0.1, noise_hz: 2.0, hot_pixels: 1.0e-3}
  - name: LNES window 16.5 ms
    model: {input: {lnes_dt_us: 16500}}
  - name: LNES window 66 ms
    model: {input: {lnes_dt_us: 66000}}
  - name: backbone x0.5 wide
    model: {backbone: {stem_channels: 8, stage_channels: [12, 24, 32, 48], decoder_channels: [32, 24, 16]}}
  - name: backbone x1.5 wide
    model: {backbone: {stage_channels: [36, 72, 96, 144], decoder_channels: [96, 72, 48]}}
  - name: a quarter of the data
    data: 0.25
  - name: twice the steps
    steps: 1200
  # Whether the short rows' ranking holds four times longer (measured against each other).
  - name: demo recipe, 2400 steps
    steps: 2400
  - name: soft-argmax alone, 2400 steps
    steps: 2400
    train: {heatmap_weight: 0.0}
