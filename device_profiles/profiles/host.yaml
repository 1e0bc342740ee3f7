# The development host, from `python -m device_profiles calibrate-host` (measured).
name: host
display_name: development host (AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), ONNX Runtime
  CPU)
kind: host
host:
  cpu_model: AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16)
process_node_nm:
  value: 10.0
  provenance: estimate
  source: a 7-10 nm class server CPU assumed
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 112575441240.91025
        provenance: measured
        source: 'MatMul fp32 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16
          2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
      int8:
        value: 448337365769.36584
        provenance: measured
        source: 'MatMulInteger u8 x s8 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load
          average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after
          each round)'
    efficiency:
      conv:
        value: 0.7779
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 98%'
      depthwise_conv:
        value: 1.002
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 8%'
      matmul:
        value: 0.8389
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 87%'
      grid_sample:
        value: 0.02138
        provenance: measured
        source: '24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
          before the timing and after each round)'
      elementwise:
        value: 0.1296
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 18%'
      reduction:
        value: 0.02772
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 37%'
      data_movement:
        value: 0.1549
        provenance: estimate
        source: 'int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
          -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    precision_efficiency:
      int8:
        conv:
          value: 0.8743
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 2%): set by its tie to fp32/conv x the
            fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this
            machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of
            6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        depthwise_conv:
          value: 1.125
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times
            on this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime
            1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the
            fastest of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        matmul:
          value: 0.952
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 58%'
        elementwise:
          value: 0.1461
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times
            on this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime
            1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the
            fastest of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        reduction:
          value: 0.03113
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on
            this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0
            CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest
            of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        data_movement:
          value: 0.1741
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times
            on this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime
            1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the
            fastest of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        grid_sample:
          value: 0.01328
          provenance: estimate
          source: 'the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
            -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    memory_efficiency:
      fp32:
        value: 1.35
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 13%'
      int8:
        value: 0.2748
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 89%
    memory_class_efficiency:
      int8:
        conv:
          value: 0.09662
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 18%'
        data_movement:
          value: 0.2748
          provenance: estimate
          source: 'the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
            -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 0.1003
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 30%'
        elementwise:
          value: 0.852
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 57%'
        matmul:
          value: 0.2806
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 8%'
        reduction:
          value: 0.2515
          provenance: estimate
          source: 'the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
            -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    dispatch_overhead_us:
      value: 0.4313
      provenance: measured
      source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
        (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing
        and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 80%'
    inference_overhead_us:
      value: 4.711
      provenance: measured
      source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
        (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing
        and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 11%'
    class_dispatch_us:
      fp32:
        conv:
          value: 0.597
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 Convs (dense) of 16 x 4 x 4 tensors, per node less its FLOPs at the peak,
            fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21
            1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 0.466
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 Convs (depthwise) of 16 x 4 x 4 tensors, per node less its FLOPs at the peak,
            fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21
            1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
      int8:
        conv:
          value: 1.058
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 QLinearConvs (dense) of 16 x 4 x 4 tensors, per node less its FLOPs at the
            peak, fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11
            2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 1.058
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 QLinearConvs (depthwise) of 16 x 4 x 4 tensors, per node less its FLOPs at
            the peak, fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 ->
            1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    broadcast_restart_ns:
      fp32:
        value: 8.92
        provenance: measured
        source: '16 Adds and Muls of (R, 1) with (R, 32768 / R), R = 2048 against R = 64, fastest of 15 (ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest
          of 6 passes, before the timing and after each round)'
      int8:
        value: 16.31
        provenance: measured
        source: '16 QLinearAdds and QLinearMuls of (R, 1) with (R, 32768 / R), R = 2048 against R = 64, fastest of 15 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
          the fastest of 6 passes, before the timing and after each round)'
    pixel_floor_ns:
      fp32:
        conv:
          value: 10.75
          provenance: measured
          source: 'Convs 3 x 3 of 4 channels (dense), chains of 16 against 4, at 64 x 96 against 8 x 12, per output position
            (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
            the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 3.3
          provenance: measured
          source: 'Convs 3 x 3 of 16 channels (depthwise), chains of 16 against 4, at 64 x 96 against 8 x 12, per output position
            (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
            the fastest of 6 passes, before the timing and after each round)'
      int8:
        conv:
          value: 22.18
          provenance: measured
          source: 'QLinearConvs 3 x 3 of 4 channels (dense), chains of 16 against 4, at 64 x 96 against 8 x 12, per output
            position (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98;
            micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 12.68
          provenance: measured
          source: 'QLinearConvs 3 x 3 of 16 channels (depthwise), chains of 16 against 4, at 64 x 96 against 8 x 12, per output
            position (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98;
            micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    scale_run_ns:
      int8:
        value: 1.541
        provenance: measured
        source: '16 DequantizeLinears of a 64 x 512 int8 tensor, a scale per column against one for all, per element, fastest
          of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
          the fastest of 6 passes, before the timing and after each round)'
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 9.598
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 24%'
        dispatch_overhead_us:
          value: 0.2411
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 13%'
    weight_memory_efficiency:
      fp32:
        value: 1.435
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 7%'
      int8:
        value: 0.3255
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 25%'
    schedule:
      value: sequential
      provenance: estimate
      source: 'the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on
        this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0
        CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest
        of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
    latency_error_band:
      low:
        value: 0.846
        provenance: measured
        source: measured / predicted latency of 30 graphs (bundle, paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21
          23:58 UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 0.94 1.27
          1.38
      high:
        value: 1.144
        provenance: measured
        source: measured / predicted latency of 30 graphs (bundle, paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21
          23:58 UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 0.94 1.27
          1.38
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: 'host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing
        and after each round'
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 0.001 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1077, ''sequential 0.0001'': 0.0904, ''sequential 0.001'': 0.0769,
        ''sequential 0.01'': 0.0771}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
      train_models:
      - bundle/fp32/backbone
      - bundle/fp32/classifier
      - bundle/fp32/refiner
      - bundle/int8_dynamic/backbone
      - bundle/int8_dynamic/classifier
      - bundle/int8_dynamic/refiner
      - bundle/int8_static/backbone
      - bundle/int8_static/classifier
      - bundle/int8_static/refiner
      - bundle/npu_qdq/backbone
      - bundle/npu_qdq/classifier
      - bundle/npu_qdq/refiner
      - paper_int8/fp32/backbone
      - paper_int8/fp32/classifier
      - paper_int8/fp32/refiner
      - paper_int8/int8/backbone
      - paper_int8/int8/classifier
      - paper_int8/int8/refiner
      - tiny_int8/fp32/backbone
      - tiny_int8/fp32/classifier
      - tiny_int8/fp32/refiner
      - tiny_int8/int8/backbone
      - tiny_int8/int8/classifier
      - tiny_int8/int8/refiner
      - zoo/fp32/densenet121_64
      - zoo/fp32/efficientnet_b0_96
      - zoo/fp32/googlenet_96
      - zoo/fp32/mnasnet05_128
      - zoo/fp32/mobilenet_v2_128
      - zoo/fp32/mobilenet_v3_small_160
      - zoo/fp32/regnet_y_800mf_96
      - zoo/fp32/resnet18_96
      - zoo/fp32/shufflenet_v2_128
      - zoo/fp32/squeezenet1_1_128
      held_out_models:
      - small_i8/fp32/backbone
      - small_i8/fp32/classifier
      - small_i8/fp32/refiner
      - small_i8/int8/backbone
      - small_i8/int8/classifier
      - small_i8/int8/refiner
      not_identified:
      - fp32/data_movement
      - fp32/grid_sample
      - memory int8/data_movement
      - memory int8/reduction
      train_error:
        n: 34
        median_abs_error_pct: 4.187
        max_abs_error_pct: 37.62
        worst_factor: 1.376
        within_1_5x: 34
        within_25pct: 33
        band_low: 0.7266
        band_high: 1.171
      held_out_error:
        n: 6
        median_abs_error_pct: 7.455
        max_abs_error_pct: 11.09
        worst_factor: 1.111
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.9
        band_high: 1.1
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 5.338
        measured_ms: 5.235192998952698
        error_pct: 2.0
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 4.096
        measured_ms: 3.687030002765823
        error_pct: 11.1
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1911
        measured_ms: 0.18108800577465445
        error_pct: 5.5
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 10.33
        measured_ms: 9.482302004471421
        error_pct: 8.9
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.494
        measured_ms: 3.195281002263073
        error_pct: 9.4
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1118
        measured_ms: 0.1189559989143163
        error_pct: -6.0
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 222737452677.70593
        provenance: measured
        source: 'same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average
          2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
      int8:
        value: 843570735814.4993
        provenance: measured
        source: 'same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average
          2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    efficiency:
      conv:
        value: 0.7779
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 98%'
      depthwise_conv:
        value: 1.002
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 8%'
      matmul:
        value: 0.8389
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 87%'
      grid_sample:
        value: 0.02138
        provenance: measured
        source: '24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
          before the timing and after each round)'
      elementwise:
        value: 0.1296
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 18%'
      reduction:
        value: 0.02772
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 37%'
      data_movement:
        value: 0.1549
        provenance: estimate
        source: 'int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
          -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    precision_efficiency:
      int8:
        conv:
          value: 0.8743
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 2%): set by its tie to fp32/conv x the
            fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this
            machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of
            6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        depthwise_conv:
          value: 1.125
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times
            on this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime
            1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the
            fastest of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        matmul:
          value: 0.952
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 58%'
        elementwise:
          value: 0.1461
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times
            on this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime
            1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the
            fastest of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        reduction:
          value: 0.03113
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on
            this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0
            CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest
            of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        data_movement:
          value: 0.1741
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times
            on this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime
            1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the
            fastest of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
        grid_sample:
          value: 0.01328
          provenance: estimate
          source: 'the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
            -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    memory_efficiency:
      fp32:
        value: 1.35
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 13%'
      int8:
        value: 0.2748
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 89%
    memory_class_efficiency:
      int8:
        conv:
          value: 0.09662
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 18%'
        data_movement:
          value: 0.2748
          provenance: estimate
          source: 'the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
            -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 0.1003
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 30%'
        elementwise:
          value: 0.852
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 57%'
        matmul:
          value: 0.2806
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 8%'
        reduction:
          value: 0.2515
          provenance: estimate
          source: 'the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of bundle, paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14
            -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    dispatch_overhead_us:
      value: 0.4313
      provenance: measured
      source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
        (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing
        and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 80%'
    inference_overhead_us:
      value: 4.711
      provenance: measured
      source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
        (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing
        and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 11%'
    class_dispatch_us:
      fp32:
        conv:
          value: 0.597
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 Convs (dense) of 16 x 4 x 4 tensors, per node less its FLOPs at the peak,
            fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21
            1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 0.466
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 Convs (depthwise) of 16 x 4 x 4 tensors, per node less its FLOPs at the peak,
            fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21
            1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
      int8:
        conv:
          value: 1.058
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 QLinearConvs (dense) of 16 x 4 x 4 tensors, per node less its FLOPs at the
            peak, fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11
            2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 1.058
          provenance: measured
          source: 'chains of 64 against 16 3 x 3 QLinearConvs (depthwise) of 16 x 4 x 4 tensors, per node less its FLOPs at
            the peak, fastest runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 ->
            1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    broadcast_restart_ns:
      fp32:
        value: 8.92
        provenance: measured
        source: '16 Adds and Muls of (R, 1) with (R, 32768 / R), R = 2048 against R = 64, fastest of 15 (ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest
          of 6 passes, before the timing and after each round)'
      int8:
        value: 16.31
        provenance: measured
        source: '16 QLinearAdds and QLinearMuls of (R, 1) with (R, 32768 / R), R = 2048 against R = 64, fastest of 15 (ONNX
          Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
          the fastest of 6 passes, before the timing and after each round)'
    pixel_floor_ns:
      fp32:
        conv:
          value: 10.75
          provenance: measured
          source: 'Convs 3 x 3 of 4 channels (dense), chains of 16 against 4, at 64 x 96 against 8 x 12, per output position
            (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
            the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 3.3
          provenance: measured
          source: 'Convs 3 x 3 of 16 channels (depthwise), chains of 16 against 4, at 64 x 96 against 8 x 12, per output position
            (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
            the fastest of 6 passes, before the timing and after each round)'
      int8:
        conv:
          value: 22.18
          provenance: measured
          source: 'QLinearConvs 3 x 3 of 4 channels (dense), chains of 16 against 4, at 64 x 96 against 8 x 12, per output
            position (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98;
            micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
        depthwise_conv:
          value: 12.68
          provenance: measured
          source: 'QLinearConvs 3 x 3 of 16 channels (depthwise), chains of 16 against 4, at 64 x 96 against 8 x 12, per output
            position (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98;
            micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
    scale_run_ns:
      int8:
        value: 1.541
        provenance: measured
        source: '16 DequantizeLinears of a 64 x 512 int8 tensor, a scale per column against one for all, per element, fastest
          of 15 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks:
          the fastest of 6 passes, before the timing and after each round)'
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 9.598
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 24%'
        dispatch_overhead_us:
          value: 0.2411
          provenance: measured
          source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34
            models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
            2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes,
            before the timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction
            up to 13%'
    weight_memory_efficiency:
      fp32:
        value: 1.435
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 7%'
      int8:
        value: 0.3255
        provenance: measured
        source: 'fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on this machine of 34 models
          (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
          23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the
          timing and after each round; calibrate-host); 6 held-out models never in the fit; share of a prediction up to 25%'
    schedule:
      value: sequential
      provenance: estimate
      source: 'the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 34 wall times on
        this machine of 34 models (host/cpu, graphs of bundle, paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0
        CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest
        of 6 passes, before the timing and after each round; calibrate-host); 6 held-out models never in the fit'
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          7.5 %, worst x1.11; at least +-10%'
      high:
        value: 1.1
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          7.5 %, worst x1.11; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 21.46
  provenance: measured
  source: '64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average 2.16
    2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
cache_bandwidth:
  provenance: measured
  precisions:
  - fp32
  points:
  - bytes: 196608
    gb_s: 88.835
  - bytes: 786432
    gb_s: 84.096
  - bytes: 3145728
    gb_s: 85.58
  - bytes: 12582912
    gb_s: 72.918
  - bytes: 50331648
    gb_s: 39.387
  - bytes: 201326592
    gb_s: 21.46
  source: 'chains of fp32 Adds of 64, 256, 1024, 4096, 16384 KiB arrays and one of 64 MiB (working set 3 arrays), per-node
    and per-call overheads taken off, fastest of 9 runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 23:29 UTC, load average
    2.16 2.94 2.14 -> 1.11 2.21 1.98; micro-benchmarks: the fastest of 6 passes, before the timing and after each round)'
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
