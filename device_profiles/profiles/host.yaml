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
        value: 114341412940.35526
        provenance: measured
        source: MatMul fp32 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71
          0.84 0.89 -> 0.90 0.87 0.90)
      int8:
        value: 448944777503.95953
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average
          0.71 0.84 0.89 -> 0.90 0.87 0.90)
    efficiency:
      conv:
        value: 0.8027
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.9693
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 10%
      matmul:
        value: 0.8237
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
      grid_sample:
        value: 0.02091
        provenance: measured
        source: 24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90)
      elementwise:
        value: 0.01957
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 32%
      reduction:
        value: 0.04883
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 23%
      data_movement:
        value: 0.1349
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89
          -> 0.90 0.87 0.90)
    precision_efficiency:
      int8:
        conv:
          value: 1.21
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 2%
        depthwise_conv:
          value: 1.459
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 1.26
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 43%
        elementwise:
          value: 0.02954
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 6%
        reduction:
          value: 0.07399
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.2036
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89
            -> 0.90 0.87 0.90)
    dispatch_overhead_us:
      value: 0.3944
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC,
        load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 76%
    inference_overhead_us:
      value: 18.22
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC,
        load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 44%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 4.595
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 11%
        dispatch_overhead_us:
          value: 1.792
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 43%
    memory_efficiency:
      fp32:
        value: 1.285
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 10%
      int8:
        value: 0.1642
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
    weight_memory_efficiency:
      fp32:
        value: 2.367
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 4%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87
          0.90)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.826
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 19:26
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 1.02 0.93 0.92
      high:
        value: 1.1
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          7.2 %, worst x1.20; at least +-10%'
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 0.0001 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1852, ''sequential 0.0001'': 0.1426, ''sequential 0.001'': 0.2248,
        ''sequential 0.01'': 0.3393}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
      - weights int8
      train_error:
        n: 22
        median_abs_error_pct: 3.918
        max_abs_error_pct: 32.06
        worst_factor: 1.321
        within_1_5x: 22
        within_25pct: 21
        band_low: 0.7572
        band_high: 1.143
      held_out_error:
        n: 6
        median_abs_error_pct: 7.228
        max_abs_error_pct: 19.51
        worst_factor: 1.195
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.8367
        band_high: 1.1
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 5.966
        measured_ms: 5.308641000738135
        error_pct: 12.4
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.978
        measured_ms: 3.599719999328954
        error_pct: 10.5
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1864
        measured_ms: 0.17990700143855065
        error_pct: 3.6
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 9.158
        measured_ms: 9.215116002451396
        error_pct: -0.6
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.43
        measured_ms: 3.299385996797355
        error_pct: 4.0
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1406
        measured_ms: 0.11764400187530555
        error_pct: 19.5
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 228057862198.2327
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71
          0.84 0.89 -> 0.90 0.87 0.90)
      int8:
        value: 893715924715.9766
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71
          0.84 0.89 -> 0.90 0.87 0.90)
    efficiency:
      conv:
        value: 0.8027
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.9693
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 10%
      matmul:
        value: 0.8237
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
      grid_sample:
        value: 0.02091
        provenance: measured
        source: 24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90)
      elementwise:
        value: 0.01957
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 32%
      reduction:
        value: 0.04883
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 23%
      data_movement:
        value: 0.1349
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89
          -> 0.90 0.87 0.90)
    precision_efficiency:
      int8:
        conv:
          value: 1.21
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 2%
        depthwise_conv:
          value: 1.459
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 1.26
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 43%
        elementwise:
          value: 0.02954
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 6%
        reduction:
          value: 0.07399
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.2036
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89
            -> 0.90 0.87 0.90)
    dispatch_overhead_us:
      value: 0.3944
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC,
        load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 76%
    inference_overhead_us:
      value: 18.22
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC,
        load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 44%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 4.595
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 11%
        dispatch_overhead_us:
          value: 1.792
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
            UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 43%
    memory_efficiency:
      fp32:
        value: 1.285
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 10%
      int8:
        value: 0.1642
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
    weight_memory_efficiency:
      fp32:
        value: 2.367
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24
          UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 4%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87
          0.90)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 19:24 UTC, load average 0.71 0.84 0.89 -> 0.90 0.87 0.90; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.837
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          7.2 %, worst x1.20; at least +-10%'
      high:
        value: 1.1
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          7.2 %, worst x1.20; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 23.085
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average 0.71
    0.84 0.89 -> 0.90 0.87 0.90)
cache_bandwidth:
  provenance: measured
  precisions:
  - fp32
  points:
  - bytes: 196608
    gb_s: 83.695
  - bytes: 786432
    gb_s: 84.032
  - bytes: 3145728
    gb_s: 84.47
  - bytes: 12582912
    gb_s: 63.277
  - bytes: 50331648
    gb_s: 33.625
  - bytes: 201326592
    gb_s: 23.085
  source: chains of fp32 Adds of 64, 256, 1024, 4096, 16384 KiB arrays and one of 64 MiB (working set 3 arrays), per-node
    and per-call overheads taken off, fastest of 9 runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:24 UTC, load average
    0.71 0.84 0.89 -> 0.90 0.87 0.90)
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
