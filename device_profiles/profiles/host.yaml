# The development host, from `python -m device_profiles calibrate-host` (measured).
name: host
display_name: development host (Intel(R) Xeon(R) Processor, ONNX Runtime CPU)
kind: host
process_node_nm:
  value: 10.0
  provenance: estimate
  source: Intel 7 (10 nm class) assumed for this Xeon
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 160287420170.63065
        provenance: measured
        source: MatMul fp32 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24
          1.11 1.42 -> 1.13 1.10 1.40)
      int8:
        value: 1918378650105.0056
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average
          1.24 1.11 1.42 -> 1.13 1.10 1.40)
    efficiency:
      conv:
        value: 0.6199
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      depthwise_conv:
        value: 1.2246
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      matmul:
        value: 0.9592
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      grid_sample:
        value: 10.0
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      elementwise:
        value: 3.1827
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      reduction:
        value: 1.0442
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      data_movement:
        value: 1.0363
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
    precision_efficiency:
      int8:
        conv:
          value: 0.2198
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        depthwise_conv:
          value: 0.9621
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        matmul:
          value: 2.7507
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        elementwise:
          value: 0.4688
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        reduction:
          value: 0.235
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        data_movement:
          value: 0.4354
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
    dispatch_overhead_us:
      value: 0.565
      provenance: measured
      source: fitted with the efficiencies; a chain of 400 tiny Adds gave 0.25 us per node (ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10 1.40)
    inference_overhead_us:
      value: 6.34
      provenance: measured
      source: session.run of a one-Add graph, median of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load
        average 1.24 1.11 1.42 -> 1.13 1.10 1.40)
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 332346165173.74945
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24
          1.11 1.42 -> 1.13 1.10 1.40)
      int8:
        value: 3853812519192.4404
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24
          1.11 1.42 -> 1.13 1.10 1.40)
    efficiency:
      conv:
        value: 0.6199
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      depthwise_conv:
        value: 1.2246
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      matmul:
        value: 0.9592
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      grid_sample:
        value: 10.0
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      elementwise:
        value: 3.1827
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      reduction:
        value: 1.0442
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
      data_movement:
        value: 1.0363
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
          tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
          1.40)
    precision_efficiency:
      int8:
        conv:
          value: 0.2198
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        depthwise_conv:
          value: 0.9621
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        matmul:
          value: 2.7507
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        elementwise:
          value: 0.4688
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        reduction:
          value: 0.235
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
        data_movement:
          value: 0.4354
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, small_int8/fp32, small_int8/int8, tiny_int8/fp32,
            tiny_int8/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10
            1.40)
    dispatch_overhead_us:
      value: 0.565
      provenance: measured
      source: fitted with the efficiencies; a chain of 400 tiny Adds gave 0.25 us per node (ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-14 07:28 UTC, load average 1.24 1.11 1.42 -> 1.13 1.10 1.40)
    inference_overhead_us:
      value: 6.34
      provenance: measured
      source: session.run of a one-Add graph, median of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load
        average 1.24 1.11 1.42 -> 1.13 1.10 1.40)
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 14.058
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 07:28 UTC, load average 1.24
    1.11 1.42 -> 1.13 1.10 1.40)
ram_for_model_mb:
  value: 1024.0
  provenance: estimate
  source: what a tracking service may take on a workstation
power_budget_w:
  value: 15.0
  provenance: estimate
  source: one server core's share of the package power
target_pose_rate_hz:
  value: 30.0
  provenance: estimate
  source: the dataset's 30 Hz label rate
latency_budget_ms:
  value: 33.3
  provenance: estimate
  source: one frame at 30 Hz
sustained_thermal_factor:
  value: 1.0
  provenance: estimate
  source: 'server cooling: no throttling assumed'
energy:
  scaling: Horowitz ISSCC 2014 45 nm figures x node / 45 = x 0.222 at 10 nm (estimate)
  per_op_pj:
    fp32:
      value: 0.5111111111111111
      provenance: estimate
      source: Horowitz 45 nm fp32 2.3 pJ/op x 0.222
    fp16:
      value: 0.16666666666666666
      provenance: estimate
      source: Horowitz 45 nm fp16 0.75 pJ/op x 0.222
    int8:
      value: 0.025555555555555554
      provenance: estimate
      source: Horowitz 45 nm int8 0.115 pJ/op x 0.222
  per_byte_pj:
    value: 54.166666666666664
    provenance: estimate
    source: Horowitz 45 nm DRAM 244 pJ/B x 0.222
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
