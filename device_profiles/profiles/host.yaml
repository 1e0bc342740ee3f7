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
        value: 26717561412.605682
        provenance: measured
        source: MatMul fp32 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
          3.70 2.44 -> 5.89 4.25 2.73)
      int8:
        value: 1831647856707.7874
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average
          5.58 3.70 2.44 -> 5.89 4.25 2.73)
    efficiency: &id001
      conv:
        value: 1.9923
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
      depthwise_conv:
        value: 2.6586
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
      matmul:
        value: 3.357
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
      grid_sample:
        value: 10.0
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
      elementwise:
        value: 10.0
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
      reduction:
        value: 2.7167
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
      data_movement:
        value: 3.3735
        provenance: measured
        source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
          bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58 3.70
          2.44 -> 5.89 4.25 2.73)
    precision_efficiency: &id002
      int8:
        conv:
          value: 0.4604
          provenance: measured
          source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
            bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
            3.70 2.44 -> 5.89 4.25 2.73)
        depthwise_conv:
          value: 0.862
          provenance: measured
          source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
            bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
            3.70 2.44 -> 5.89 4.25 2.73)
        matmul:
          value: 10.0
          provenance: measured
          source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
            bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
            3.70 2.44 -> 5.89 4.25 2.73)
        elementwise:
          value: 1.6233
          provenance: measured
          source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
            bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
            3.70 2.44 -> 5.89 4.25 2.73)
        reduction:
          value: 0.8546
          provenance: measured
          source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
            bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
            3.70 2.44 -> 5.89 4.25 2.73)
        data_movement:
          value: 1.0759
          provenance: measured
          source: fitted to per-node ORT profiles of bundle_paper/fp32, bundle_paper/int8, bundle_small/fp32, bundle_small/int8,
            bundle_tiny/fp32, bundle_tiny/int8 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
            3.70 2.44 -> 5.89 4.25 2.73)
    dispatch_overhead_us: &id003
      value: 0.476
      provenance: measured
      source: fitted with the efficiencies; a chain of 400 tiny Adds gave 0.26 us per node (ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-14 06:07 UTC, load average 5.58 3.70 2.44 -> 5.89 4.25 2.73)
    inference_overhead_us: &id004
      value: 5.96
      provenance: measured
      source: session.run of a one-Add graph, median of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load
        average 5.58 3.70 2.44 -> 5.89 4.25 2.73)
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 33274639118.041164
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
          3.70 2.44 -> 5.89 4.25 2.73)
      int8:
        value: 2975523912282.178
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
          3.70 2.44 -> 5.89 4.25 2.73)
    efficiency: *id001
    precision_efficiency: *id002
    dispatch_overhead_us: *id003
    inference_overhead_us: *id004
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 3.714
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-14 06:07 UTC, load average 5.58
    3.70 2.44 -> 5.89 4.25 2.73)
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
