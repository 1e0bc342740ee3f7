# NVIDIA Jetson Orin Nano 8 GB: device profile (see device_profiles/schema.py for the layout)
name: jetson_orin_nano_8gb
display_name: NVIDIA Jetson Orin Nano 8 GB
kind: devkit
process_node_nm:
  value: 8
  provenance: official
  source: Samsung 8 nm (vendor datasheet)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 144000000000.0
        provenance: estimate
        source: 6 x A78AE (vendor datasheet) @1.5 GHz x 16 FLOP/cycle (arithmetic)
      int8:
        value: 576000000000.0
        provenance: estimate
        source: fp32 x 4 (SDOT)
    efficiency:
      conv:
        value: 0.45
        provenance: estimate
        source: typical achieved fraction of the roofline for conv on a mobile CPU (same table for every profile of this unit
          kind; replace with measurements)
      depthwise_conv:
        value: 0.15
        provenance: estimate
        source: typical achieved fraction of the roofline for depthwise_conv on a mobile CPU (same table for every profile
          of this unit kind; replace with measurements)
      matmul:
        value: 0.55
        provenance: estimate
        source: typical achieved fraction of the roofline for matmul on a mobile CPU (same table for every profile of this
          unit kind; replace with measurements)
      grid_sample:
        value: 0.05
        provenance: estimate
        source: typical achieved fraction of the roofline for grid_sample on a mobile CPU (same table for every profile of
          this unit kind; replace with measurements)
      elementwise:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for elementwise on a mobile CPU (same table for every profile of
          this unit kind; replace with measurements)
      reduction:
        value: 0.3
        provenance: estimate
        source: typical achieved fraction of the roofline for reduction on a mobile CPU (same table for every profile of this
          unit kind; replace with measurements)
      data_movement:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for data_movement on a mobile CPU (same table for every profile
          of this unit kind; replace with measurements)
    dispatch_overhead_us:
      value: 2.0
      provenance: estimate
      source: per-kernel dispatch of an interpreter runtime (ONNX Runtime-like)
  gpu:
    peak_ops_per_s:
      fp32:
        value: 1280000000000.0
        provenance: estimate
        source: 1024 Ampere CUDA cores (datasheet) x 2 FLOP x 625 MHz
      fp16:
        value: 10000000000000.0
        provenance: estimate
        source: dense tensor-core fp16 = int8 / 2
      int8:
        value: 20000000000000.0
        provenance: estimate
        source: 40 TOPS sparse INT8 (vendor datasheet) / 2 for dense
    efficiency:
      conv:
        value: 0.35
        provenance: estimate
        source: typical achieved fraction of the roofline for conv on a mobile GPU (same table for every profile of this unit
          kind; replace with measurements)
      depthwise_conv:
        value: 0.1
        provenance: estimate
        source: typical achieved fraction of the roofline for depthwise_conv on a mobile GPU (same table for every profile
          of this unit kind; replace with measurements)
      matmul:
        value: 0.45
        provenance: estimate
        source: typical achieved fraction of the roofline for matmul on a mobile GPU (same table for every profile of this
          unit kind; replace with measurements)
      grid_sample:
        value: 0.1
        provenance: estimate
        source: typical achieved fraction of the roofline for grid_sample on a mobile GPU (same table for every profile of
          this unit kind; replace with measurements)
      elementwise:
        value: 0.6
        provenance: estimate
        source: typical achieved fraction of the roofline for elementwise on a mobile GPU (same table for every profile of
          this unit kind; replace with measurements)
      reduction:
        value: 0.3
        provenance: estimate
        source: typical achieved fraction of the roofline for reduction on a mobile GPU (same table for every profile of this
          unit kind; replace with measurements)
      data_movement:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for data_movement on a mobile GPU (same table for every profile
          of this unit kind; replace with measurements)
    dispatch_overhead_us:
      value: 8.0
      provenance: estimate
      source: per-kernel launch and synchronisation on a mobile GPU
default_unit:
  fp32: gpu
  fp16: gpu
  int8: gpu
memory_bandwidth_gb_s:
  value: 68
  provenance: official
  source: 68 GB/s LPDDR5 (vendor datasheet)
ram_for_model_mb:
  value: 2048
  provenance: estimate
  source: quarter of 8 GB
power_budget_w:
  value: 7.0
  provenance: official
  source: 'lowest power mode 7 W (vendor datasheet: 7-15 W)'
target_pose_rate_hz:
  value: 60
  provenance: estimate
  source: tethered development target
latency_budget_ms:
  value: 16.7
  provenance: estimate
  source: one frame at 60 Hz
sustained_thermal_factor:
  value: 0.85
  provenance: estimate
  source: fanned devkit
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.178 at 8 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.40889
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.178
    fp16:
      value: 0.13333
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.178
    int8:
      value: 0.02044
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.178
  per_byte_pj:
    value: 43.333
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.178; every byte a node reads or writes counted as DRAM traffic (upper bound:
      caches keep some on chip)'
