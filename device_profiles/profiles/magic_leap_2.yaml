# Magic Leap 2: device profile (see device_profiles/schema.py for the layout)
name: magic_leap_2
display_name: Magic Leap 2
kind: headset
process_node_nm:
  value: 7
  provenance: press
  source: AMD custom SoC on 7 nm (press)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 256000000000.0
        provenance: estimate
        source: 4 x86 Zen 2 cores (vendor forum) @~2.0 GHz x 32 FLOP/cycle (2x256-bit FMA)
      int8:
        value: 1024000000000.0
        provenance: estimate
        source: fp32 x 4 (VNNI-less int8 via AVX2, optimistic)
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
        value: 1638400000000.0
        provenance: estimate
        source: RDNA2 8 CUs (vendor forum) x 64 lanes x 2 FLOP x ~1.6 GHz
      fp16:
        value: 3276800000000.0
        provenance: estimate
        source: fp32 x 2 (packed fp16)
      int8:
        value: 6553600000000.0
        provenance: estimate
        source: fp32 x 4 (dot4 int8)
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
  value: 51.2
  provenance: estimate
  source: 16 GB LPDDR4X (press) ~ 4266 MT/s x 96-128 bit; 51.2 GB/s assumed
ram_for_model_mb:
  value: 512
  provenance: estimate
  source: slice of 16 GB
power_budget_w:
  value: 1.0
  provenance: estimate
  source: compute-pack tracking slice
target_pose_rate_hz:
  value: 60
  provenance: estimate
  source: hand tracking at 60 Hz on a 120 Hz display (display rate press)
latency_budget_ms:
  value: 12.0
  provenance: press
  source: application GPU frame budget of 12 ms (vendor forum)
sustained_thermal_factor:
  value: 0.75
  provenance: estimate
  source: fanned compute pack
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.156 at 7 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.35778
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.156
    fp16:
      value: 0.11667
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.156
    int8:
      value: 0.01789
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.156
  per_byte_pj:
    value: 37.917
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.156; every byte a node reads or writes counted as DRAM traffic (upper bound:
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
