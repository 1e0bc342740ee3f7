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
        value: 103188302288.61691
        provenance: measured
        source: MatMul fp32 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79
          0.85 0.90 -> 0.92 0.88 0.91)
      int8:
        value: 426096241456.25946
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91)
    efficiency:
      conv:
        value: 1.032
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 53%
      depthwise_conv:
        value: 0.4271
        provenance: estimate
        source: int8/depthwise_conv x the median fp32/int8 ratio of conv, matmul, reduction (fp32 depthwise_conv not identified
          by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      matmul:
        value: 0.7739
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 91%
      grid_sample:
        value: 10.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8,
          ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      elementwise:
        value: 0.782
        provenance: estimate
        source: int8/elementwise x the median fp32/int8 ratio of conv, matmul, reduction (fp32 elementwise not identified
          by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      reduction:
        value: 0.2293
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 3%
      data_movement:
        value: 0.3275
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, matmul, reduction (fp32 data_movement not identified
          by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
    precision_efficiency:
      int8:
        conv:
          value: 1.333
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp32/conv x the
            fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this
            machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        depthwise_conv:
          value: 0.5496
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times
            on this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        matmul:
          value: 1.005
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
            (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
            0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
            to 27%
        elementwise:
          value: 1.006
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times
            on this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        reduction:
          value: 0.2951
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on
            this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        data_movement:
          value: 0.4214
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times
            on this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
    dispatch_overhead_us:
      value: 0.48
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
        (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
        0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up to
        85%
    inference_overhead_us:
      value: 17.11
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
        (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
        0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up to
        41%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 8.357
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
            (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
            0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
            to 20%
        dispatch_overhead_us:
          value: 0.5828
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
            (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
            0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
            to 14%
    memory_efficiency:
      fp32:
        value: 1.07
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 65%
      int8:
        value: 0.1346
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 94%
    weight_memory_efficiency:
      fp32:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8,
          ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      int8:
        value: 1.591
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 10%
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on
        this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit
    latency_error_band:
      low:
        value: 0.791
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 17:23
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 1.02 0.96 0.94
      high:
        value: 1.17
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 17:23
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 1.02 0.96 0.94
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load
        average 0.79 0.85 0.90 -> 0.92 0.88 0.91
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 0.001 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.2029, ''sequential 0.0001'': 0.161, ''sequential 0.001'': 0.1426,
        ''sequential 0.01'': 0.4698}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
      train_models:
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
      held_out_models:
      - small_i8/fp32/backbone
      - small_i8/fp32/classifier
      - small_i8/fp32/refiner
      - small_i8/int8/backbone
      - small_i8/int8/classifier
      - small_i8/int8/refiner
      not_identified:
      - fp32/data_movement
      - fp32/depthwise_conv
      - fp32/elementwise
      - fp32/grid_sample
      - weights fp32
      train_error:
        n: 12
        median_abs_error_pct: 4.436
        max_abs_error_pct: 21.45
        worst_factor: 1.273
        within_1_5x: 12
        within_25pct: 12
        band_low: 0.9
        band_high: 1.273
      held_out_error:
        n: 6
        median_abs_error_pct: 8.427
        max_abs_error_pct: 24.74
        worst_factor: 1.247
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.8017
        band_high: 1.1
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 6.945
        measured_ms: 5.62895500115701
        error_pct: 23.4
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 4.038
        measured_ms: 4.435348499100655
        error_pct: -9.0
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1937
        measured_ms: 0.18167949929193128
        error_pct: 6.6
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 10.07
        measured_ms: 9.991795999667374
        error_pct: 0.8
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.754
        measured_ms: 3.4788515004038345
        error_pct: 7.9
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1465
        measured_ms: 0.11746400195988826
        error_pct: 24.7
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 214588037350.1212
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79
          0.85 0.90 -> 0.92 0.88 0.91)
      int8:
        value: 895059782755.813
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79
          0.85 0.90 -> 0.92 0.88 0.91)
    efficiency:
      conv:
        value: 1.032
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 53%
      depthwise_conv:
        value: 0.4271
        provenance: estimate
        source: int8/depthwise_conv x the median fp32/int8 ratio of conv, matmul, reduction (fp32 depthwise_conv not identified
          by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      matmul:
        value: 0.7739
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 91%
      grid_sample:
        value: 10.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8,
          ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      elementwise:
        value: 0.782
        provenance: estimate
        source: int8/elementwise x the median fp32/int8 ratio of conv, matmul, reduction (fp32 elementwise not identified
          by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      reduction:
        value: 0.2293
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 3%
      data_movement:
        value: 0.3275
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, matmul, reduction (fp32 data_movement not identified
          by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0
          CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
    precision_efficiency:
      int8:
        conv:
          value: 1.333
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp32/conv x the
            fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this
            machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        depthwise_conv:
          value: 0.5496
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times
            on this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        matmul:
          value: 1.005
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
            (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
            0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
            to 27%
        elementwise:
          value: 1.006
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times
            on this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        reduction:
          value: 0.2951
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on
            this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        data_movement:
          value: 0.4214
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times
            on this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
            17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
    dispatch_overhead_us:
      value: 0.48
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
        (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
        0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up to
        85%
    inference_overhead_us:
      value: 17.11
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
        (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
        0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up to
        41%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 8.357
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
            (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
            0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
            to 20%
        dispatch_overhead_us:
          value: 0.5828
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
            (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
            0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
            to 14%
    memory_efficiency:
      fp32:
        value: 1.07
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 65%
      int8:
        value: 0.1346
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 94%
    weight_memory_efficiency:
      fp32:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8,
          ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91)
      int8:
        value: 1.591
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on this machine of 12 models
          (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average
          0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit; share of a prediction up
          to 10%
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 12 wall times on
        this machine of 12 models (host/cpu, graphs of paper_int8, tiny_int8, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        17:20 UTC, load average 0.79 0.85 0.90 -> 0.92 0.88 0.91; calibrate-host); 6 held-out models never in the fit
    latency_error_band:
      low:
        value: 0.802
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          8.4 %, worst x1.25; at least +-10%'
      high:
        value: 1.1
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          8.4 %, worst x1.25; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 23.514
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 17:20 UTC, load average 0.79
    0.85 0.90 -> 0.92 0.88 0.91)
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
