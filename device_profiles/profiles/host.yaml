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
        value: 101416266701.28128
        provenance: measured
        source: MatMul fp32 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84
          0.80 0.88 -> 0.96 0.85 0.89)
      int8:
        value: 390965572546.4636
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average
          0.84 0.80 0.88 -> 0.96 0.85 0.89)
    efficiency:
      conv:
        value: 0.8401
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 99%
      depthwise_conv:
        value: 0.7836
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 6%
      matmul:
        value: 0.7858
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 93%
      grid_sample:
        value: 10.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85
          0.89)
      elementwise:
        value: 0.3914
        provenance: estimate
        source: int8/elementwise x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 elementwise
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89)
      reduction:
        value: 0.23
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 3%
      data_movement:
        value: 0.161
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 data_movement
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89)
    precision_efficiency:
      int8:
        conv:
          value: 1.007
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 0.9401
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 0.9491
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 64%
        elementwise:
          value: 0.4693
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.2757
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1931
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88
            -> 0.96 0.85 0.89)
    dispatch_overhead_us:
      value: 0.4797
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC,
        load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 85%
    inference_overhead_us:
      value: 18.94
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC,
        load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 44%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 3.319
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 8%
        dispatch_overhead_us:
          value: 2.414
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 56%
    memory_efficiency:
      fp32:
        value: 1.466
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 60%
      int8:
        value: 0.1842
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 91%
    weight_memory_efficiency:
      fp32:
        value: 8.336
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 5%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85
          0.89)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.764
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 18:34
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 0.97 0.89 0.91
      high:
        value: 1.31
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          11.9 %, worst x1.31; at least +-10%'
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 1e-05 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1338, ''sequential 0.0001'': 0.1394, ''sequential 0.001'': 0.2144,
        ''sequential 0.01'': 0.3058}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
      - fp32/elementwise
      - fp32/grid_sample
      - weights int8
      train_error:
        n: 22
        median_abs_error_pct: 5.068
        max_abs_error_pct: 36.97
        worst_factor: 1.37
        within_1_5x: 22
        within_25pct: 21
        band_low: 0.7301
        band_high: 1.111
      held_out_error:
        n: 6
        median_abs_error_pct: 11.9
        max_abs_error_pct: 23.91
        worst_factor: 1.314
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.8372
        band_high: 1.314
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 6.891
        measured_ms: 5.7688730012159795
        error_pct: 19.5
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.967
        measured_ms: 4.735256999992998
        error_pct: -16.2
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1906
        measured_ms: 0.1848540014179889
        error_pct: 3.1
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 9.299
        measured_ms: 10.061459001008188
        error_pct: -7.6
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 3.36
        measured_ms: 4.416510000737617
        error_pct: -23.9
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1173
        measured_ms: 0.12182100181235
        error_pct: -3.7
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 197857922665.85077
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84
          0.80 0.88 -> 0.96 0.85 0.89)
      int8:
        value: 782380868694.537
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84
          0.80 0.88 -> 0.96 0.85 0.89)
    efficiency:
      conv:
        value: 0.8401
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 99%
      depthwise_conv:
        value: 0.7836
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 6%
      matmul:
        value: 0.7858
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 93%
      grid_sample:
        value: 10.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85
          0.89)
      elementwise:
        value: 0.3914
        provenance: estimate
        source: int8/elementwise x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 elementwise
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89)
      reduction:
        value: 0.23
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 3%
      data_movement:
        value: 0.161
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 data_movement
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89)
    precision_efficiency:
      int8:
        conv:
          value: 1.007
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 0.9401
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 0.9491
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 64%
        elementwise:
          value: 0.4693
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.2757
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1931
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88
            -> 0.96 0.85 0.89)
    dispatch_overhead_us:
      value: 0.4797
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC,
        load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 85%
    inference_overhead_us:
      value: 18.94
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC,
        load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 44%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 3.319
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 8%
        dispatch_overhead_us:
          value: 2.414
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
            UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 56%
    memory_efficiency:
      fp32:
        value: 1.466
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 60%
      int8:
        value: 0.1842
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 91%
    weight_memory_efficiency:
      fp32:
        value: 8.336
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32
          UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 5%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85
          0.89)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 18:32 UTC, load average 0.84 0.80 0.88 -> 0.96 0.85 0.89; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.837
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          11.9 %, worst x1.31; at least +-10%'
      high:
        value: 1.31
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          11.9 %, worst x1.31; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 19.323
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:32 UTC, load average 0.84
    0.80 0.88 -> 0.96 0.85 0.89)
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
