# Raspberry Pi 5: device profile (see device_profiles/schema.py for the layout).
# Units cpu, cpu_1t fitted by `python -m device_profiles fit` to device_profiles/measurements/ncnn_benchmark.csv.
name: raspberry_pi_5
display_name: Raspberry Pi 5
kind: sbc
process_node_nm:
  value: 16
  provenance: official
  source: BCM2712 on 16 nm (vendor)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 153600000000.0
        provenance: estimate
        source: '4 x A76 @2.4 GHz (vendor) x 16 FLOP/cycle (2x128-bit FMA): arithmetic'
      fp16:
        value: 307200000000.0
        provenance: estimate
        source: fp32 x 2 (Armv8.2 fp16 NEON)
      int8:
        value: 614400000000.0
        provenance: estimate
        source: fp32 x 4 (SDOT)
    efficiency:
      conv:
        value: 0.5756
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 98%
      depthwise_conv:
        value: 0.03164
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 55%
      matmul:
        value: 0.714
        provenance: estimate
        source: int8/matmul x the median fp16/int8 ratio of conv (fp16 matmul not identified by the measurements); as used
          by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5)
      grid_sample:
        value: 0.05
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn,
          precisions fp16, int8, devices Raspberry Pi 5)
      elementwise:
        value: 0.6088
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv (fp16 elementwise not identified by the measurements);
          as used by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5)
      reduction:
        value: 0.3894
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv (fp16 reduction not identified by the measurements); as
          used by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5)
      data_movement:
        value: 0.649
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv (fp16 data_movement not identified by the measurements);
          as used by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5)
    dispatch_overhead_us:
      value: 2.835
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
        runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4 held-out
        models never in the fit; share of a prediction up to 12%
    inference_overhead_us:
      value: 161.6
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
        runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4 held-out
        models never in the fit; share of a prediction up to 5%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 132.7
          provenance: measured
          source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
            runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit; share of a prediction up to 3%
        dispatch_overhead_us:
          value: 2.527
          provenance: measured
          source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
            runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit; share of a prediction up to 2%
    precision_efficiency:
      int8:
        conv:
          value: 0.3479
          provenance: measured
          source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
            runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit; share of a prediction up to 98%
        data_movement:
          value: 0.3995
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        depthwise_conv:
          value: 0.01912
          provenance: estimate
          source: fp16/depthwise_conv x the median int8/fp16 ratio of conv (int8 depthwise_conv not identified by the measurements);
            as used by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5)
        elementwise:
          value: 0.3748
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        grid_sample:
          value: 0.05
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu, runtime ncnn,
            precisions fp16, int8, devices Raspberry Pi 5)
        matmul:
          value: 0.4394
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7
            models (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        reduction:
          value: 0.2397
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 4.169
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 8%
      int8:
        value: 2.26
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 3%
    weight_memory_efficiency:
      fp16:
        value: 1.485
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 5%
      int8:
        value: 1.368
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 4%
    latency_error_band:
      low:
        value: 0.699
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 30.4 %, worst x1.70; at least +-10%'
      high:
        value: 1.7
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 30.4 %, worst x1.70; at least +-10%'
    fit:
      date: '2026-12-17'
      files:
      - device_profiles/measurements/ncnn_benchmark.csv
      selection: raspberry_pi_5/cpu, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5
      method: 'Huber IRLS Gauss-Newton on log latency, huber 0.1, prior weight 0.001 (chosen by leave-one-model-out over the
        training models: {''1e-05'': 0.3605, ''0.0001'': 0.3601, ''0.001'': 0.3137, ''0.01'': 0.3707}), tie weight 1.0; parameters
        under 2% of every prediction kept at the prior'
      train_models:
      - ncnn_efficientnet_b0
      - ncnn_mobilenet_v2
      - ncnn_resnet18
      - ncnn_resnet50
      - ncnn_shufflenet_v2
      - ncnn_squeezenet
      - ncnn_vgg16
      held_out_models:
      - ncnn_alexnet
      - ncnn_googlenet
      - ncnn_mnasnet
      - ncnn_mobilenet
      not_identified:
      - fp16/data_movement
      - fp16/elementwise
      - fp16/matmul
      - fp16/reduction
      train_error:
        n: 11
        median_abs_error_pct: 8.719
        max_abs_error_pct: 44.0
        worst_factor: 1.735
        within_1_5x: 10
        within_25pct: 7
        band_low: 0.6944
        band_high: 1.735
      held_out_error:
        n: 6
        median_abs_error_pct: 30.38
        max_abs_error_pct: 43.03
        worst_factor: 1.699
        within_1_5x: 4
        within_25pct: 2
        band_low: 0.6991
        band_high: 1.699
      held_out:
      - model: ncnn_mobilenet
        precision: fp16
        runtime: ncnn
        predicted_ms: 10.37
        measured_ms: 9.0
        error_pct: 15.3
      - model: ncnn_mobilenet
        precision: int8
        runtime: ncnn
        predicted_ms: 8.564
        measured_ms: 8.68
        error_pct: -1.3
      - model: ncnn_mnasnet
        precision: fp16
        runtime: ncnn
        predicted_ms: 9.769
        measured_ms: 6.83
        error_pct: 43.0
      - model: ncnn_googlenet
        precision: fp16
        runtime: ncnn
        predicted_ms: 18.75
        measured_ms: 25.13
        error_pct: -25.4
      - model: ncnn_googlenet
        precision: int8
        runtime: ncnn
        predicted_ms: 15.51
        measured_ms: 24.0
        error_pct: -35.4
      - model: ncnn_alexnet
        precision: fp16
        runtime: ncnn
        predicted_ms: 12.48
        measured_ms: 21.21
        error_pct: -41.1
  cpu_1t:
    peak_ops_per_s:
      fp32:
        value: 38400000000.0
        provenance: estimate
        source: 'one of the 4 cores: 4 x A76 @2.4 GHz (vendor) x 16 FLOP/cycle (2x128-bit FMA): arithmetic / 4'
      fp16:
        value: 76800000000.0
        provenance: estimate
        source: 'one of the 4 cores: fp32 x 2 (Armv8.2 fp16 NEON) / 4'
      int8:
        value: 153600000000.0
        provenance: estimate
        source: 'one of the 4 cores: fp32 x 4 (SDOT) / 4'
    efficiency:
      conv:
        value: 0.9292
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 99%
      depthwise_conv:
        value: 0.0839
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 48%
      matmul:
        value: 0.6484
        provenance: estimate
        source: int8/matmul x the median fp16/int8 ratio of conv, elementwise (fp16 matmul not identified by the measurements);
          as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi
          5)
      grid_sample:
        value: 0.05
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn,
          precisions fp16, int8, devices Raspberry Pi 5)
      elementwise:
        value: 0.5597
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 2%
      reduction:
        value: 0.3509
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, elementwise (fp16 reduction not identified by the measurements);
          as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi
          5)
      data_movement:
        value: 0.5895
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, elementwise (fp16 data_movement not identified by
          the measurements); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices
          Raspberry Pi 5)
    dispatch_overhead_us:
      value: 2.11
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
        runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4 held-out
        models never in the fit; share of a prediction up to 5%
    inference_overhead_us:
      value: 100.0
      provenance: estimate
      source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn,
        precisions fp16, int8, devices Raspberry Pi 5)
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 100.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn,
            precisions fp16, int8, devices Raspberry Pi 5)
        dispatch_overhead_us:
          value: 2.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn,
            precisions fp16, int8, devices Raspberry Pi 5)
    precision_efficiency:
      int8:
        conv:
          value: 0.6605
          provenance: measured
          source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
            runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit; share of a prediction up to 99%
        data_movement:
          value: 0.456
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        depthwise_conv:
          value: 0.0623
          provenance: estimate
          source: fp16/depthwise_conv x the median int8/fp16 ratio of conv, elementwise (int8 depthwise_conv not identified
            by the measurements); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8,
            devices Raspberry Pi 5)
        elementwise:
          value: 0.435
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        grid_sample:
          value: 0.05
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn,
            precisions fp16, int8, devices Raspberry Pi 5)
        matmul:
          value: 0.5016
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7
            models (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        reduction:
          value: 0.2714
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 3.233
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 4%
      int8:
        value: 3.333
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (raspberry_pi_5/cpu_1t, runtime ncnn,
          precisions fp16, int8, devices Raspberry Pi 5)
    weight_memory_efficiency:
      fp16:
        value: 1.007
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 3%
      int8:
        value: 1.021
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (raspberry_pi_5/cpu_1t,
          runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5; device_profiles/measurements/ncnn_benchmark.csv); 4
          held-out models never in the fit; share of a prediction up to 2%
    latency_error_band:
      low:
        value: 0.732
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 16.3 %, worst x1.52; at least +-10%'
      high:
        value: 1.52
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 16.3 %, worst x1.52; at least +-10%'
    fit:
      date: '2026-12-17'
      files:
      - device_profiles/measurements/ncnn_benchmark.csv
      selection: raspberry_pi_5/cpu_1t, runtime ncnn, precisions fp16, int8, devices Raspberry Pi 5
      method: 'Huber IRLS Gauss-Newton on log latency, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out over the
        training models: {''1e-05'': 0.274, ''0.0001'': 0.3531, ''0.001'': 0.3199, ''0.01'': 0.2706}), tie weight 1.0; parameters
        under 2% of every prediction kept at the prior'
      train_models:
      - ncnn_efficientnet_b0
      - ncnn_mobilenet_v2
      - ncnn_resnet18
      - ncnn_resnet50
      - ncnn_shufflenet_v2
      - ncnn_squeezenet
      - ncnn_vgg16
      held_out_models:
      - ncnn_alexnet
      - ncnn_googlenet
      - ncnn_mnasnet
      - ncnn_mobilenet
      not_identified:
      - call fp16
      - call int8
      - dispatch int8
      - fp16/data_movement
      - fp16/matmul
      - fp16/reduction
      - memory int8
      train_error:
        n: 11
        median_abs_error_pct: 13.97
        max_abs_error_pct: 135.9
        worst_factor: 2.359
        within_1_5x: 9
        within_25pct: 8
        band_low: 0.4239
        band_high: 1.454
      held_out_error:
        n: 6
        median_abs_error_pct: 16.3
        max_abs_error_pct: 36.57
        worst_factor: 1.518
        within_1_5x: 5
        within_25pct: 3
        band_low: 0.7322
        band_high: 1.518
      held_out:
      - model: ncnn_mobilenet
        precision: fp16
        runtime: ncnn
        predicted_ms: 21.57
        measured_ms: 20.24
        error_pct: 6.6
      - model: ncnn_mobilenet
        precision: int8
        runtime: ncnn
        predicted_ms: 15.01
        measured_ms: 14.38
        error_pct: 4.4
      - model: ncnn_mnasnet
        precision: fp16
        runtime: ncnn
        predicted_ms: 17.66
        measured_ms: 12.93
        error_pct: 36.6
      - model: ncnn_googlenet
        precision: fp16
        runtime: ncnn
        predicted_ms: 46.01
        measured_ms: 48.62
        error_pct: -5.4
      - model: ncnn_googlenet
        precision: int8
        runtime: ncnn
        predicted_ms: 32.32
        measured_ms: 49.07
        error_pct: -34.1
      - model: ncnn_alexnet
        precision: fp16
        runtime: ncnn
        predicted_ms: 26.06
        measured_ms: 35.24
        error_pct: -26.0
default_unit:
  fp32: cpu
  fp16: cpu
  int8: cpu
memory_bandwidth_gb_s:
  value: 17.0
  provenance: estimate
  source: LPDDR4X-4267 x 32 bit (vendor + arithmetic)
ram_for_model_mb:
  value: 1024
  provenance: estimate
  source: quarter of a 4 GB board
power_budget_w:
  value: 5.0
  provenance: estimate
  source: board under load, fan or heatsink
target_pose_rate_hz:
  value: 30
  provenance: estimate
  source: bench target
latency_budget_ms:
  value: 33.0
  provenance: estimate
  source: one frame at 30 Hz
sustained_thermal_factor:
  value: 0.8
  provenance: estimate
  source: with the active cooler
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.356 at 16 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.81778
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.356
    fp16:
      value: 0.26667
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.356
    int8:
      value: 0.04089
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.356
  per_byte_pj:
    value: 86.667
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.356; every byte a node reads or writes counted as DRAM traffic (upper bound:
      caches keep some on chip)'
latency_error_band:
  low:
    value: 0.333
    provenance: estimate
    source: 'units without a measured band (): not measured, x1/3-x3 assumed as for the unfitted profiles (DESIGN.md section
      9)'
  high:
    value: 3.0
    provenance: estimate
    source: 'units without a measured band (): not measured, x1/3-x3 assumed as for the unfitted profiles (DESIGN.md section
      9)'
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
