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
        value: 98194543348.96086
        provenance: measured
        source: MatMul fp32 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60
          0.76 0.87 -> 0.88 0.82 0.89)
      int8:
        value: 365685027797.04675
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average
          0.60 0.76 0.87 -> 0.88 0.82 0.89)
    efficiency:
      conv:
        value: 0.9509
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.933
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 13%
      matmul:
        value: 1.064
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
      grid_sample:
        value: 0.02268
        provenance: measured
        source: 24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89)
      elementwise:
        value: 0.1309
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 22%
      reduction:
        value: 0.0322
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 38%
      data_movement:
        value: 0.148
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87
          -> 0.88 0.82 0.89)
    precision_efficiency:
      int8:
        conv:
          value: 1.188
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 1.163
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 1.332
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 52%
        elementwise:
          value: 0.164
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.04035
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1851
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87
            -> 0.88 0.82 0.89)
    dispatch_overhead_us:
      value: 0.4334
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC,
        load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 82%
    inference_overhead_us:
      value: 17.59
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC,
        load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 43%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 11.24
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 28%
        dispatch_overhead_us:
          value: 1.32
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 32%
    memory_efficiency:
      fp32:
        value: 2.373
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 18%
      int8:
        value: 0.2748
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 89%
    weight_memory_efficiency:
      fp32:
        value: 1.563
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 13%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82
          0.89)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          4.4 %, worst x1.10; at least +-10%'
      high:
        value: 1.238
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 19:44
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 0.93 0.87 0.90
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 0.001 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1953, ''sequential 0.0001'': 0.1801, ''sequential 0.001'': 0.1167,
        ''sequential 0.01'': 0.2352}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
        median_abs_error_pct: 3.152
        max_abs_error_pct: 32.11
        worst_factor: 1.321
        within_1_5x: 22
        within_25pct: 21
        band_low: 0.757
        band_high: 1.242
      held_out_error:
        n: 6
        median_abs_error_pct: 4.384
        max_abs_error_pct: 9.858
        worst_factor: 1.099
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.9
        band_high: 1.1
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 4.794
        measured_ms: 4.94775699917227
        error_pct: -3.1
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.899
        measured_ms: 3.5489850015437696
        error_pct: 9.9
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1701
        measured_ms: 0.18035699758911505
        error_pct: -5.7
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 8.916
        measured_ms: 8.942142001615139
        error_pct: -0.3
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.43
        measured_ms: 3.1270209983631503
        error_pct: 9.7
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1152
        measured_ms: 0.11779399937950075
        error_pct: -2.2
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 196680517347.46786
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60
          0.76 0.87 -> 0.88 0.82 0.89)
      int8:
        value: 789958012003.235
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60
          0.76 0.87 -> 0.88 0.82 0.89)
    efficiency:
      conv:
        value: 0.9509
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.933
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 13%
      matmul:
        value: 1.064
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
      grid_sample:
        value: 0.02268
        provenance: measured
        source: 24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89)
      elementwise:
        value: 0.1309
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 22%
      reduction:
        value: 0.0322
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 38%
      data_movement:
        value: 0.148
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87
          -> 0.88 0.82 0.89)
    precision_efficiency:
      int8:
        conv:
          value: 1.188
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 1.163
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 1.332
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 52%
        elementwise:
          value: 0.164
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.04035
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1851
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87
            -> 0.88 0.82 0.89)
    dispatch_overhead_us:
      value: 0.4334
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC,
        load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 82%
    inference_overhead_us:
      value: 17.59
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC,
        load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 43%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 11.24
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 28%
        dispatch_overhead_us:
          value: 1.32
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
            UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 32%
    memory_efficiency:
      fp32:
        value: 2.373
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 18%
      int8:
        value: 0.2748
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 89%
    weight_memory_efficiency:
      fp32:
        value: 1.563
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39
          UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 13%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82
          0.89)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 19:39 UTC, load average 0.60 0.76 0.87 -> 0.88 0.82 0.89; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          4.4 %, worst x1.10; at least +-10%'
      high:
        value: 1.1
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          4.4 %, worst x1.10; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 13.647
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average 0.60
    0.76 0.87 -> 0.88 0.82 0.89)
cache_bandwidth:
  provenance: measured
  precisions:
  - fp32
  points:
  - bytes: 196608
    gb_s: 46.536
  - bytes: 786432
    gb_s: 46.236
  - bytes: 3145728
    gb_s: 47.777
  - bytes: 12582912
    gb_s: 25.932
  - bytes: 50331648
    gb_s: 20.085
  - bytes: 201326592
    gb_s: 13.647
  source: chains of fp32 Adds of 64, 256, 1024, 4096, 16384 KiB arrays and one of 64 MiB (working set 3 arrays), per-node
    and per-call overheads taken off, fastest of 9 runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:39 UTC, load average
    0.60 0.76 0.87 -> 0.88 0.82 0.89)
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
