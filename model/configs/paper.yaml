# The paper's sizes (EgoBlaze ~1.40 M, KeypointBEV ~4.48 M parameters) at the EVK4's
# full 1280 x 720 resolution. Keys left out take the defaults in model/config.py.
name: paper
input: {height: 720, width: 1280, channels: 2}
