# Raspberry Pi 5: device profile (see device_profiles/schema.py for the layout)
name: raspberry_pi_5
display_name: Raspberry Pi 5
kind: sbc
process_node_nm:
  value: 16
  provenance: official
  source: BCM2712 on 16 nm (vendor)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 153600000000.0
        provenance: estimate
        source: '4 x A76 @2.4 GHz (vendor) x 16 FLOP/cycle (2x128-bit FMA): arithmetic'
      fp16:
        value: 307200000000.0
        provenance: estimate
        source: fp32 x 2 (Armv8.2 fp16 NEON)
      int8:
        value: 614400000000.0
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
default_unit:
  fp32: cpu
  fp16: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 17.0
  provenance: estimate
  source: LPDDR4X-4267 x 32 bit (vendor + arithmetic)
ram_for_model_mb:
  value: 1024
  provenance: estimate
  source: quarter of a 4 GB board
power_budget_w:
  value: 5.0
  provenance: estimate
  source: board under load, fan or heatsink
target_pose_rate_hz:
  value: 30
  provenance: estimate
  source: bench target
latency_budget_ms:
  value: 33.0
  provenance: estimate
  source: one frame at 30 Hz
sustained_thermal_factor:
  value: 0.8
  provenance: estimate
  source: with the active cooler
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.356 at 16 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.81778
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.356
    fp16:
      value: 0.26667
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.356
    int8:
      value: 0.04089
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.356
  per_byte_pj:
    value: 86.667
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.356; every byte a node reads or writes counted as DRAM traffic (upper bound:
      caches keep some on chip)'
