# CI-sized variant: seconds per step on a laptop CPU; for tests, not for accuracy.
name: tiny
input: {height: 64, width: 96, channels: 2}
backbone:
  stem_channels: 8
  stage_channels: [8, 16, 24, 32]
  stage_blocks: [1, 1, 1, 1]
  kernel_size: 3
  ssm_layers: 1
  ssm_state: 4
  decoder_channels: [16, 16, 16]
  seg_channels: [8, 8, 8]
  feature_channels: 16
  gate_channels: 4
refiner:
  dim: 32
  decoder_layers: 1
  heads: 2
  ffn_dim: 64
  memory_pool: [4, 6]
  fourier_frequencies: 4
  spatial_hidden: 16
classifier:
  dim: 32
  layers: 1
  heads: 2
  ffn_dim: 64
  max_frames: 16
  head_hidden: 32
  dropout: 0.0
