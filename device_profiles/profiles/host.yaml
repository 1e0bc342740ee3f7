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
        value: 100269903719.69026
        provenance: measured
        source: MatMul fp32 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81
          0.94 0.99 -> 0.96 0.96 1.00)
      int8:
        value: 417331185815.4857
        provenance: measured
        source: MatMulInteger u8 x s8 768^3, median of 7 (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average
          0.81 0.94 0.99 -> 0.96 0.96 1.00)
    efficiency:
      conv:
        value: 0.7686
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.8787
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 4%
      matmul:
        value: 0.6848
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 92%
      grid_sample:
        value: 10.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96
          1.00)
      elementwise:
        value: 0.4061
        provenance: estimate
        source: int8/elementwise x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 elementwise
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00)
      reduction:
        value: 0.2182
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 2%
      data_movement:
        value: 0.168
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 data_movement
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00)
    precision_efficiency:
      int8:
        conv:
          value: 0.8482
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 0.9701
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 0.7554
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 62%
        elementwise:
          value: 0.4483
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.2408
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1855
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99
            -> 0.96 0.96 1.00)
    dispatch_overhead_us:
      value: 0.6784
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC,
        load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 88%
    inference_overhead_us:
      value: 15.59
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC,
        load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 33%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 10.25
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 15%
        dispatch_overhead_us:
          value: 3.793
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 55%
    memory_efficiency:
      fp32:
        value: 1.251
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 58%
      int8:
        value: 0.1566
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 91%
    weight_memory_efficiency:
      fp32:
        value: 1.53
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 20%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96
          1.00)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.797
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          11.5 %, worst x1.25; at least +-10%'
      high:
        value: 1.366
        provenance: measured
        source: measured / predicted latency of 18 graphs (paper_int8, small_i8, tiny_int8) by `host-report`, 2026-12-21 18:16
          UTC, AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16), load average 1.06 1.01 1.00
    fit:
      date: '2026-12-21'
      files:
      - calibrate-host
      selection: host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21
        18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00
      method: 'Huber IRLS Gauss-Newton on log latency, schedule sequential, huber 0.1, prior weight 0.0001 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1745, ''sequential 0.0001'': 0.1369, ''sequential 0.001'': 0.2319,
        ''sequential 0.01'': 0.3313}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
        median_abs_error_pct: 3.91
        max_abs_error_pct: 49.95
        worst_factor: 1.499
        within_1_5x: 22
        within_25pct: 19
        band_low: 0.6669
        band_high: 1.161
      held_out_error:
        n: 6
        median_abs_error_pct: 11.54
        max_abs_error_pct: 25.49
        worst_factor: 1.255
        within_1_5x: 6
        within_25pct: 5
        band_low: 0.7969
        band_high: 1.215
      held_out:
      - model: small_i8/fp32/backbone
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 7.854
        measured_ms: 7.146633000957081
        error_pct: 9.9
      - model: small_i8/fp32/refiner
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 4.86
        measured_ms: 5.907058002776466
        error_pct: -17.7
      - model: small_i8/fp32/classifier
        precision: fp32
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.2234
        measured_ms: 0.25733100119396113
        error_pct: -13.2
      - model: small_i8/int8/backbone
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 10.86
        measured_ms: 10.134486999959336
        error_pct: 7.2
      - model: small_i8/int8/refiner
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 4.178
        measured_ms: 4.179989999101963
        error_pct: -0.1
      - model: small_i8/int8/classifier
        precision: int8
        runtime: onnxruntime 1.32.0
        predicted_ms: 0.1643
        measured_ms: 0.13093400048092008
        error_pct: 25.5
  cpu_2t:
    peak_ops_per_s:
      fp32:
        value: 196875670606.73074
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81
          0.94 0.99 -> 0.96 0.96 1.00)
      int8:
        value: 782225499494.0353
        provenance: measured
        source: same micro-benchmark on 2 threads (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81
          0.94 0.99 -> 0.96 0.96 1.00)
    efficiency:
      conv:
        value: 0.7686
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 98%
      depthwise_conv:
        value: 0.8787
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 4%
      matmul:
        value: 0.6848
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 92%
      grid_sample:
        value: 10.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96
          1.00)
      elementwise:
        value: 0.4061
        provenance: estimate
        source: int8/elementwise x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 elementwise
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00)
      reduction:
        value: 0.2182
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 2%
      data_movement:
        value: 0.168
        provenance: estimate
        source: int8/data_movement x the median fp32/int8 ratio of conv, depthwise_conv, matmul, reduction (fp32 data_movement
          not identified by the measurements); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8 and
          10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00)
    precision_efficiency:
      int8:
        conv:
          value: 0.8482
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 4%
        depthwise_conv:
          value: 0.9701
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/depthwise_conv
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        matmul:
          value: 0.7554
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 62%
        elementwise:
          value: 0.4483
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/elementwise
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        reduction:
          value: 0.2408
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/reduction x
            the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
            this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        data_movement:
          value: 0.1855
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp32/data_movement
            x the fitted int8/fp32 ratio; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times
            on this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU,
            1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models
            never in the fit'
        grid_sample:
          value: 10.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8,
            tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99
            -> 0.96 0.96 1.00)
    dispatch_overhead_us:
      value: 0.6784
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC,
        load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 88%
    inference_overhead_us:
      value: 15.59
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
        (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC,
        load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of a prediction
        up to 33%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 10.25
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 15%
        dispatch_overhead_us:
          value: 3.793
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
            (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
            UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share
            of a prediction up to 55%
    memory_efficiency:
      fp32:
        value: 1.251
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 58%
      int8:
        value: 0.1566
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 91%
    weight_memory_efficiency:
      fp32:
        value: 1.53
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on this machine of 22 models
          (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12
          UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the fit; share of
          a prediction up to 20%
      int8:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (host/cpu, graphs of paper_int8, tiny_int8
          and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96
          1.00)
    schedule:
      value: sequential
      provenance: estimate
      source: the only schedule tried; fitted 2026-12-21 by `python -m device_profiles calibrate-host` to 22 wall times on
        this machine of 22 models (host/cpu, graphs of paper_int8, tiny_int8 and 10 zoo CNNs, ONNX Runtime 1.32.0 CPU, 1 thread,
        2026-12-21 18:12 UTC, load average 0.81 0.94 0.99 -> 0.96 0.96 1.00; calibrate-host); 6 held-out models never in the
        fit
    latency_error_band:
      low:
        value: 0.797
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          11.5 %, worst x1.25; at least +-10%'
      high:
        value: 1.22
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (small_i8/fp32/backbone, small_i8/fp32/classifier,
          small_i8/fp32/refiner, small_i8/int8/backbone, small_i8/int8/classifier, small_i8/int8/refiner): median |error|
          11.5 %, worst x1.25; at least +-10%'
default_unit:
  fp32: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 19.722
  provenance: measured
  source: 64 MiB fp32 Add, 3 x 4 B per element (ONNX Runtime 1.32.0 CPU, 1 thread, 2026-12-21 18:12 UTC, load average 0.81
    0.94 0.99 -> 0.96 0.96 1.00)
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
