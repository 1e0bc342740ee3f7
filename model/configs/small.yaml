# CPU-trainable demo variant at 320 x 180 input (the synthetic data's CPU resolution).
name: small
input: {height: 180, width: 320, channels: 2}
backbone:
  stem_channels: 16
  stage_channels: [24, 48, 64, 96]
  stage_blocks: [2, 2, 3, 3]
  ssm_layers: 1
  decoder_channels: [64, 48, 32]
  seg_channels: [16, 16, 8]
  feature_channels: 32
refiner:
  dim: 128
  decoder_layers: 2
  heads: 4
  ffn_dim: 256
  memory_pool: [9, 16]
  spatial_hidden: 64
classifier:
  dim: 128
  layers: 2
  heads: 4
  ffn_dim: 256
  head_hidden: 128
