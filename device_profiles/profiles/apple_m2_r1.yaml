# Apple M2 + R1 (Vision Pro): device profile (see device_profiles/schema.py for the layout)
name: apple_m2_r1
display_name: Apple M2 + R1 (Vision Pro)
kind: headset
process_node_nm:
  value: 5
  provenance: press
  source: TSMC N5P (press)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 600000000000.0
        provenance: estimate
        source: 4 P cores @3.5 GHz x 32 FLOP/cycle + 4 E cores @2.4 GHz x 16 (arithmetic; 8 cores vendor via press)
      int8:
        value: 2400000000000.0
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
  gpu:
    peak_ops_per_s:
      fp32:
        value: 3600000000000.0
        provenance: press
        source: 10-core M2 GPU 3.6 TFLOPS (press)
      fp16:
        value: 3600000000000.0
        provenance: estimate
        source: same rate as fp32 on M2 (estimate)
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
    operators: coreml_mlprogram
    peak_ops_per_s:
      fp16:
        value: 15800000000000.0
        provenance: press
        source: 16-core Neural Engine 15.8 TOPS (vendor via press)
      int8:
        value: 15800000000000.0
        provenance: estimate
        source: M2 Neural Engine runs int8 at the fp16 rate (estimate)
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
  value: 100
  provenance: press
  source: 100 GB/s unified memory (vendor via press)
ram_for_model_mb:
  value: 512
  provenance: estimate
  source: slice of 16 GB
power_budget_w:
  value: 1.0
  provenance: estimate
  source: hand tracking within a ~10 W headset envelope
target_pose_rate_hz:
  value: 90
  provenance: press
  source: 90/96/100 Hz display modes (press)
latency_budget_ms:
  value: 12.0
  provenance: press
  source: R1 12 ms photon-to-photon (vendor via press)
sustained_thermal_factor:
  value: 0.8
  provenance: estimate
  source: fanned headset
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.111 at 5 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.25556
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.111
    fp16:
      value: 0.08333
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.111
    int8:
      value: 0.01278
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.111
  per_byte_pj:
    value: 27.083
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.111; every byte a node reads or writes counted as DRAM traffic (upper bound:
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
