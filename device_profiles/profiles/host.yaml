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
        value: 105823521321.29503
        provenance: measured
        source: MatMul fp32 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58
          1.10 0.96 -> 1.21 1.09 0.97)
      int8:
        value: 412830840402.71027
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, fastest of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average
          1.58 1.10 0.96 -> 1.21 1.09 0.97)
    efficiency:
      conv:
        value: 0.8918
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.7957
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 13%
      matmul:
        value: 0.9905
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
      grid_sample:
        value: 0.01458
        provenance: measured
        source: 24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97)
      elementwise:
        value: 0.1514
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 17%
      reduction:
        value: 0.03534
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 33%
      data_movement:
        value: 0.1488
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96
          -> 1.21 1.09 0.97)
    precision_efficiency:
      int8:
        conv:
          value: 1.106
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 0.9868
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 1.228
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 51%
        elementwise:
          value: 0.1877
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.04382
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1845
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96
            -> 1.21 1.09 0.97)
    dispatch_overhead_us:
      value: 0.4143
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC,
        load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 80%
    inference_overhead_us:
      value: 19.62
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC,
        load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 47%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 3.177
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 8%
        dispatch_overhead_us:
          value: 2.312
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 55%
    memory_efficiency:
      fp32:
        value: 1.227
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 28%
      int8:
        value: 0.2187
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 90%
    weight_memory_efficiency:
      fp32:
        value: 3.71
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 5%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09
          0.97)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          5.8 %, worst x1.08; at least +-10%'
      high:
        value: 1.208
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 19:35
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 1.03 1.05 0.98
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 1e-05 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1711, ''sequential 0.0001'': 0.1729, ''sequential 0.001'': 0.3081,
        ''sequential 0.01'': 0.2546}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
        median_abs_error_pct: 0.8797
        max_abs_error_pct: 33.21
        worst_factor: 1.332
        within_1_5x: 22
        within_25pct: 21
        band_low: 0.7507
        band_high: 1.179
      held_out_error:
        n: 6
        median_abs_error_pct: 5.793
        max_abs_error_pct: 7.667
        worst_factor: 1.077
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.9
        band_high: 1.1
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 5.333
        measured_ms: 4.952873998263385
        error_pct: 7.7
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.768
        measured_ms: 3.517469001963036
        error_pct: 7.1
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1692
        measured_ms: 0.17916499928105623
        error_pct: -5.6
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 8.939
        measured_ms: 9.017414002300939
        error_pct: -0.9
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.326
        measured_ms: 3.1378759995277505
        error_pct: 6.0
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1198
        measured_ms: 0.11780400018324144
        error_pct: 1.7
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 208423313131.05533
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58
          1.10 0.96 -> 1.21 1.09 0.97)
      int8:
        value: 801137602885.709
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58
          1.10 0.96 -> 1.21 1.09 0.97)
    efficiency:
      conv:
        value: 0.8918
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.7957
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 13%
      matmul:
        value: 0.9905
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 87%
      grid_sample:
        value: 0.01458
        provenance: measured
        source: 24 bilinear GridSamples of 42 points from a 32 x 48 x 80 map less one (ONNX Runtime 1.32.0 CPU, 1 thread,
          2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97)
      elementwise:
        value: 0.1514
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 17%
      reduction:
        value: 0.03534
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 33%
      data_movement:
        value: 0.1488
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, elementwise, reduction (fp32
          data_movement not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
          tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96
          -> 1.21 1.09 0.97)
    precision_efficiency:
      int8:
        conv:
          value: 1.106
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 0.9868
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 1.228
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 51%
        elementwise:
          value: 0.1877
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.04382
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1845
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96
            -> 1.21 1.09 0.97)
    dispatch_overhead_us:
      value: 0.4143
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC,
        load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 80%
    inference_overhead_us:
      value: 19.62
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC,
        load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 47%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 3.177
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 8%
        dispatch_overhead_us:
          value: 2.312
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
            UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 55%
    memory_efficiency:
      fp32:
        value: 1.227
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 28%
      int8:
        value: 0.2187
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 90%
    weight_memory_efficiency:
      fp32:
        value: 3.71
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33
          UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 5%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09
          0.97)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 19:33 UTC, load average 1.58 1.10 0.96 -> 1.21 1.09 0.97; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          5.8 %, worst x1.08; at least +-10%'
      high:
        value: 1.1
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          5.8 %, worst x1.08; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 17.26
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average 1.58
    1.10 0.96 -> 1.21 1.09 0.97)
cache_bandwidth:
  provenance: measured
  precisions:
  - fp32
  points:
  - bytes: 196608
    gb_s: 46.051
  - bytes: 786432
    gb_s: 45.96
  - bytes: 3145728
    gb_s: 47.656
  - bytes: 12582912
    gb_s: 37.554
  - bytes: 50331648
    gb_s: 21.55
  - bytes: 201326592
    gb_s: 17.26
  source: chains of fp32 Adds of 64, 256, 1024, 4096, 16384 KiB arrays and one of 64 MiB (working set 3 arrays), per-node
    and per-call overheads taken off, fastest of 9 runs (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 19:33 UTC, load average
    1.58 1.10 0.96 -> 1.21 1.09 0.97)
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
