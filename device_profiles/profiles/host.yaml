# The development host, from `python -m device_profiles calibrate-host` (measured).
name: host
display_name: development host (AMD EPYC, ONNX Runtime CPU)
kind: host
process_node_nm:
  value: 10.0
  provenance: estimate
  source: Intel 7 (10 nm class) assumed for this Xeon
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 94421785195.52821
        provenance: measured
        source: MatMul fp32 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67
          0.87 0.96 -> 0.83 0.89 0.97)
      int8:
        value: 182701254648.65067
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average
          0.67 0.87 0.96 -> 0.83 0.89 0.97)
    efficiency:
      conv:
        value: 0.7984
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      depthwise_conv:
        value: 1.0304
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      matmul:
        value: 0.6763
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      grid_sample:
        value: 10.0
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      elementwise:
        value: 1.6582
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      reduction:
        value: 0.7281
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      data_movement:
        value: 0.4593
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    precision_efficiency:
      int8:
        conv:
          value: 0.4599
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        depthwise_conv:
          value: 0.2389
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        matmul:
          value: 1.1111
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        elementwise:
          value: 0.4231
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        reduction:
          value: 0.0959
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        data_movement:
          value: 0.3142
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    dispatch_overhead_us:
      value: 0.689
      provenance: measured
      source: fitted with the efficiencies; a chain of 400 tiny Adds gave 0.39 us per node (ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    inference_overhead_us:
      value: 10.45
      provenance: measured
      source: session.run of a one-Add graph, median of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load
        average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    latency_error_band:
      low:
        value: 0.789
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-17 18:40
          UTC, AMD EPYC, load average 0.83 -> 0.93, right after calibrate-host
      high:
        value: 3.445
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-17 19:39
          UTC, AMD EPYC, load average 1.10 -> 1.03, a slow spell of the shared host (the same graphs 1.3-3x slower than an hour
          before)
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 165514904521.76178
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67
          0.87 0.96 -> 0.83 0.89 0.97)
      int8:
        value: 286443546447.7151
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67
          0.87 0.96 -> 0.83 0.89 0.97)
    efficiency:
      conv:
        value: 0.7984
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      depthwise_conv:
        value: 1.0304
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      matmul:
        value: 0.6763
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      grid_sample:
        value: 10.0
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      elementwise:
        value: 1.6582
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      reduction:
        value: 0.7281
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
      data_movement:
        value: 0.4593
        provenance: measured
        source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    precision_efficiency:
      int8:
        conv:
          value: 0.4599
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        depthwise_conv:
          value: 0.2389
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        matmul:
          value: 1.1111
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        elementwise:
          value: 0.4231
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        reduction:
          value: 0.0959
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
        data_movement:
          value: 0.3142
          provenance: measured
          source: fitted to per-node ORT profiles of paper_int8/fp32, paper_int8/int8, tiny_int8/fp32, tiny_int8/int8 (ONNX
            Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    dispatch_overhead_us:
      value: 0.689
      provenance: measured
      source: fitted with the efficiencies; a chain of 400 tiny Adds gave 0.39 us per node (ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-17 18:35 UTC, load average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
    inference_overhead_us:
      value: 10.45
      provenance: measured
      source: session.run of a one-Add graph, median of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load
        average 0.67 0.87 0.96 -> 0.83 0.89 0.97)
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 18.633
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-17 18:35 UTC, load average 0.67
    0.87 0.96 -> 0.83 0.89 0.97)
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
