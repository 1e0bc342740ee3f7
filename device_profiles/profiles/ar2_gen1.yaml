# Snapdragon AR2 Gen 1: device profile (see device_profiles/schema.py for the layout)
name: ar2_gen1
display_name: Snapdragon AR2 Gen 1
kind: glasses
process_node_nm:
  value: 4
  provenance: press
  source: 4 nm AR processor (press)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 40000000000.0
        provenance: estimate
        source: AR processor CPU; no figures published
      int8:
        value: 160000000000.0
        provenance: estimate
        source: fp32 x 4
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
  npu:
    operators: qnn_ep
    peak_ops_per_s:
      int8:
        value: 4000000000000.0
        provenance: estimate
        source: Hexagon on the AR processor; Qualcomm's relative AI claims only (press); estimate
      fp16:
        value: 2000000000000.0
        provenance: estimate
        source: int8 / 2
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
  fp32: cpu
  fp16: npu
  int8: npu
memory_bandwidth_gb_s:
  value: 17.0
  provenance: estimate
  source: LPDDR4X-class x 32 bit (arithmetic)
ram_for_model_mb:
  value: 64
  provenance: estimate
  source: slice of the AR processor memory
power_budget_w:
  value: 0.15
  provenance: estimate
  source: glasses under 1 W across the 3-chip split (press); a sixth for hand tracking
target_pose_rate_hz:
  value: 60
  provenance: estimate
  source: see-through display glasses, pose at 60 Hz
latency_budget_ms:
  value: 16.7
  provenance: estimate
  source: one frame at 60 Hz
sustained_thermal_factor:
  value: 0.5
  provenance: estimate
  source: passively cooled glasses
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
latency_error_band:
  low:
    value: 0.333
    provenance: estimate
    source: 'no published latency measurement of this device in device_profiles/measurements/: the unfitted profiles were
      off by 1.6x-4.7x on public models (DESIGN.md section 9), so x1/3-x3 is assumed'
  high:
    value: 3.0
    provenance: estimate
    source: 'no published latency measurement of this device in device_profiles/measurements/: the unfitted profiles were
      off by 1.6x-4.7x on public models (DESIGN.md section 9), so x1/3-x3 is assumed'
power_error_band:
  low:
    value: 0.2
    provenance: estimate
    source: 'no published energy per inference for this device was found (Qualcomm AI Hub''s perf.yaml and the ncnn benchmark
      publish latency only): the power verdict is an estimate. It counts every byte a node moves as DRAM traffic (an upper
      bound: caches and on-chip memory keep most activations, up to ~5x less) and only the model''s dynamic energy (no leakage,
      clocks, sensors or display: measured SoC power can be several times more), so x0.2-x5 is assumed'
  high:
    value: 5.0
    provenance: estimate
    source: 'no published energy per inference for this device was found (Qualcomm AI Hub''s perf.yaml and the ncnn benchmark
      publish latency only): the power verdict is an estimate. It counts every byte a node moves as DRAM traffic (an upper
      bound: caches and on-chip memory keep most activations, up to ~5x less) and only the model''s dynamic energy (no leakage,
      clocks, sensors or display: measured SoC power can be several times more), so x0.2-x5 is assumed'
power_reference:
  energy_source: 'Horowitz ISSCC 2014 45 nm per-op and DRAM energies scaled by process node (the profile''s energy.scaling):
    an estimate'
  published: none found
  summary: 'estimate (no published measured energy per inference for this device): error up to x5 either way (band x0.2-x5)'
