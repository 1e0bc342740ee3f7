# Snapdragon XR2 Gen 2 (Meta Quest 3): device profile (see device_profiles/schema.py for the layout)
name: xr2_gen2
display_name: Snapdragon XR2 Gen 2 (Meta Quest 3)
kind: headset
process_node_nm:
  value: 4
  provenance: press
  source: TSMC/Samsung 4 nm class per press coverage of the XR2 Gen 2 launch
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 140800000000.0
        provenance: estimate
        source: 6 cores as 2 big @2.4 GHz x 16 FLOP/cycle (2x128-bit FMA) + 4 little @2.0 GHz x 8 (arithmetic; core mix from
          press)
      int8:
        value: 563200000000.0
        provenance: estimate
        source: fp32 x 4 (NEON SDOT int8 dot products)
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
        value: 2995000000000.0
        provenance: estimate
        source: 'Adreno 740: ~3.4 TFLOPS at 680 MHz in Snapdragon 8 Gen 2 (press) scaled to ~599 MHz in Quest 3 (press)'
      fp16:
        value: 5990000000000.0
        provenance: estimate
        source: fp32 x 2 (packed half precision)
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
  npu:
    peak_ops_per_s:
      int8:
        value: 29600000000000.0
        provenance: estimate
        source: Qualcomm claims '8x the AI performance of XR2 Gen 1' (press, no TOPS published); 8 x ~3.7 TOPS estimated for
          XR2 Gen 1's Hexagon tensor accelerator
      fp16:
        value: 14800000000000.0
        provenance: estimate
        source: int8 / 2 (Hexagon fp16 at half the int8 MAC rate)
    efficiency:
      conv:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for conv on a mobile NPU (same table for every profile of this unit
          kind; replace with measurements)
      depthwise_conv:
        value: 0.15
        provenance: estimate
        source: typical achieved fraction of the roofline for depthwise_conv on a mobile NPU (same table for every profile
          of this unit kind; replace with measurements)
      matmul:
        value: 0.4
        provenance: estimate
        source: typical achieved fraction of the roofline for matmul on a mobile NPU (same table for every profile of this
          unit kind; replace with measurements)
      grid_sample:
        value: 0.02
        provenance: estimate
        source: typical achieved fraction of the roofline for grid_sample on a mobile NPU (same table for every profile of
          this unit kind; replace with measurements)
      elementwise:
        value: 0.3
        provenance: estimate
        source: typical achieved fraction of the roofline for elementwise on a mobile NPU (same table for every profile of
          this unit kind; replace with measurements)
      reduction:
        value: 0.2
        provenance: estimate
        source: typical achieved fraction of the roofline for reduction on a mobile NPU (same table for every profile of this
          unit kind; replace with measurements)
      data_movement:
        value: 0.3
        provenance: estimate
        source: typical achieved fraction of the roofline for data_movement on a mobile NPU (same table for every profile
          of this unit kind; replace with measurements)
    dispatch_overhead_us:
      value: 1.0
      provenance: estimate
      source: per-layer cost inside a compiled NPU graph
default_unit:
  fp32: gpu
  fp16: npu
  int8: npu
memory_bandwidth_gb_s:
  value: 51.2
  provenance: estimate
  source: 8 GB LPDDR5 (press) at 6400 MT/s x 64 bit = 51.2 GB/s (arithmetic; speed grade assumed)
ram_for_model_mb:
  value: 256
  provenance: estimate
  source: share of the 8 GB (press) reserved for the hand-tracking service
power_budget_w:
  value: 0.4
  provenance: estimate
  source: hand-tracking slice of a ~8-10 W sustained SoC envelope shared with rendering and other trackers
target_pose_rate_hz:
  value: 90
  provenance: press
  source: Quest 3 displays at 90-120 Hz (press); pose at the 90 Hz base rate
latency_budget_ms:
  value: 11.0
  provenance: estimate
  source: one frame at 90 Hz
sustained_thermal_factor:
  value: 0.7
  provenance: estimate
  source: sustained clocks of a fanned headset over peak; no published figure
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.089 at 4 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.20444
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.089
    fp16:
      value: 0.06667
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.089
    int8:
      value: 0.01022
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.089
  per_byte_pj:
    value: 21.667
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.089; every byte a node reads or writes counted as DRAM traffic (upper bound:
      caches keep some on chip)'
