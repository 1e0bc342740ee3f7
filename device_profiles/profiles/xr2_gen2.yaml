# Snapdragon XR2 Gen 2 (Meta Quest 3): device profile (see device_profiles/schema.py for the layout).
# Units npu fitted by `python -m device_profiles fit` to device_profiles/measurements/aihub_v0.46.1.csv.
name: xr2_gen2
display_name: Snapdragon XR2 Gen 2 (Meta Quest 3)
kind: headset
process_node_nm:
  value: 4
  provenance: press
  source: TSMC/Samsung 4 nm class per press coverage of the XR2 Gen 2 launch
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 140800000000.0
        provenance: estimate
        source: 6 cores as 2 big @2.4 GHz x 16 FLOP/cycle (2x128-bit FMA) + 4 little @2.0 GHz x 8 (arithmetic; core mix from
          press)
      int8:
        value: 563200000000.0
        provenance: estimate
        source: fp32 x 4 (NEON SDOT int8 dot products)
    efficiency:
      conv:
        value: 0.45
        provenance: estimate
        source: typical achieved fraction of the roofline for conv on a mobile CPU (same table for every profile of this unit
          kind; replace with measurements)
      depthwise_conv:
        value: 0.15
        provenance: estimate
        source: typical achieved fraction of the roofline for depthwise_conv on a mobile CPU (same table for every profile
          of this unit kind; replace with measurements)
      matmul:
        value: 0.55
        provenance: estimate
        source: typical achieved fraction of the roofline for matmul on a mobile CPU (same table for every profile of this
          unit kind; replace with measurements)
      grid_sample:
        value: 0.05
        provenance: estimate
        source: typical achieved fraction of the roofline for grid_sample on a mobile CPU (same table for every profile of
          this unit kind; replace with measurements)
      elementwise:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for elementwise on a mobile CPU (same table for every profile of
          this unit kind; replace with measurements)
      reduction:
        value: 0.3
        provenance: estimate
        source: typical achieved fraction of the roofline for reduction on a mobile CPU (same table for every profile of this
          unit kind; replace with measurements)
      data_movement:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for data_movement on a mobile CPU (same table for every profile
          of this unit kind; replace with measurements)
    dispatch_overhead_us:
      value: 2.0
      provenance: estimate
      source: per-kernel dispatch of an interpreter runtime (ONNX Runtime-like)
  gpu:
    peak_ops_per_s:
      fp32:
        value: 2995000000000.0
        provenance: estimate
        source: 'Adreno 740: ~3.4 TFLOPS at 680 MHz in Snapdragon 8 Gen 2 (press) scaled to ~599 MHz in Quest 3 (press)'
      fp16:
        value: 5990000000000.0
        provenance: estimate
        source: fp32 x 2 (packed half precision)
    efficiency:
      conv:
        value: 0.35
        provenance: estimate
        source: typical achieved fraction of the roofline for conv on a mobile GPU (same table for every profile of this unit
          kind; replace with measurements)
      depthwise_conv:
        value: 0.1
        provenance: estimate
        source: typical achieved fraction of the roofline for depthwise_conv on a mobile GPU (same table for every profile
          of this unit kind; replace with measurements)
      matmul:
        value: 0.45
        provenance: estimate
        source: typical achieved fraction of the roofline for matmul on a mobile GPU (same table for every profile of this
          unit kind; replace with measurements)
      grid_sample:
        value: 0.1
        provenance: estimate
        source: typical achieved fraction of the roofline for grid_sample on a mobile GPU (same table for every profile of
          this unit kind; replace with measurements)
      elementwise:
        value: 0.6
        provenance: estimate
        source: typical achieved fraction of the roofline for elementwise on a mobile GPU (same table for every profile of
          this unit kind; replace with measurements)
      reduction:
        value: 0.3
        provenance: estimate
        source: typical achieved fraction of the roofline for reduction on a mobile GPU (same table for every profile of this
          unit kind; replace with measurements)
      data_movement:
        value: 0.5
        provenance: estimate
        source: typical achieved fraction of the roofline for data_movement on a mobile GPU (same table for every profile
          of this unit kind; replace with measurements)
    dispatch_overhead_us:
      value: 8.0
      provenance: estimate
      source: per-kernel launch and synchronisation on a mobile GPU
  npu:
    runtime: qnn_dlc
    operators: qnn_ep
    peak_ops_per_s:
      int8:
        value: 29600000000000.0
        provenance: estimate
        source: Qualcomm claims '8x the AI performance of XR2 Gen 1' (press, no TOPS published); 8 x ~3.7 TOPS estimated for
          XR2 Gen 1's Hexagon tensor accelerator
      fp16:
        value: 14800000000000.0
        provenance: estimate
        source: int8 / 2 (Hexagon fp16 at half the int8 MAC rate)
    efficiency:
      conv:
        value: 0.6824
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 8%
      depthwise_conv:
        value: 0.1373
        provenance: estimate
        source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by the
          measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
      matmul:
        value: 0.1761
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 71%
      grid_sample:
        value: 0.02
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
          fp16, int8, devices QCS8450 (Proxy))
      elementwise:
        value: 0.272
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the measurements);
          as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      reduction:
        value: 0.1831
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
          as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      data_movement:
        value: 0.2747
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by the
          measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
    dispatch_overhead_us:
      value: 1.969
      provenance: measured
      source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        8 held-out models never in the fit; share of a prediction up to 90%
    inference_overhead_us:
      value: 0.001
      provenance: estimate
      source: fitted, under 2% of every prediction (not identified); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime
        qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 12.88
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 12%
        dispatch_overhead_us:
          value: 2.091
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 86%
    precision_efficiency:
      int8:
        conv:
          value: 0.7917
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 13%
        data_movement:
          value: 0.3192
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements
            of 18 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        depthwise_conv:
          value: 0.1596
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements
            of 18 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        elementwise:
          value: 0.3161
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements
            of 18 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        grid_sample:
          value: 0.02
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions
            fp16, int8, devices QCS8450 (Proxy))
        matmul:
          value: 0.2052
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        reduction:
          value: 0.2128
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements
            of 18 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.434
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 55%
      int8:
        value: 1.503
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 50%
    weight_memory_efficiency:
      fp16:
        value: 0.6516
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 41%
      int8:
        value: 1.371
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 29%
    latency_error_band:
      low:
        value: 0.597
        provenance: measured
        source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 14.1 %, worst x1.68; at
          least +-10%'
      high:
        value: 1.32
        provenance: measured
        source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 14.1 %, worst x1.68; at
          least +-10%'
    fit:
      date: '2026-12-24'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.191, ''sequential 0.0001'': 0.1465, ''sequential 0.001'': 0.1492,
        ''sequential 0.01'': 0.1448, ''critical_path 1e-05'': 0.1866, ''critical_path 0.0001'': 0.1497, ''critical_path 0.001'':
        0.1253, ''critical_path 0.01'': 0.1075}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
      train_models:
      - densenet121
      - efficientnet_b4
      - efficientnet_v2_s
      - facemap_3dmm
      - inception_v3
      - mediapipe_gesture_mlp
      - mnasnet05
      - mobilenet_v2
      - mobilenet_v3_large
      - mobilenet_v3_small
      - regnet
      - regnet_y_800mf
      - resnet101
      - resnet50
      - resnext50
      - shufflenet_v2
      - squeezenet1_1
      - vit
      held_out_models:
      - convnext_base
      - convnext_tiny
      - efficientnet_b0
      - googlenet
      - mediapipe_hand_landmarks
      - resnet18
      - resnext101
      - wideresnet50
      not_identified:
      - call fp16
      - fp16/data_movement
      - fp16/depthwise_conv
      - fp16/elementwise
      - fp16/reduction
      uncertainty:
        terms:
        - call int8
        - dispatch fp16
        - dispatch int8
        - fp16/conv
        - fp16/matmul
        - input fp16
        - input int8
        - int8/conv
        - int8/data_movement
        - int8/depthwise_conv
        - int8/elementwise
        - int8/matmul
        - int8/reduction
        - memory fp16
        - memory int8
        - weights fp16
        - weights int8
        sd_log:
        - 1.9
        - 0.13
        - 0.208
        - 0.193
        - 0.14
        - 0.0973
        - 0.23
        - 0.192
        - 0.148
        - 0.148
        - 0.148
        - 0.174
        - 0.148
        - 0.157
        - 0.168
        - 0.177
        - 0.216
        x95:
        - 41.7
        - 1.29
        - 1.5
        - 1.46
        - 1.32
        - 1.21
        - 1.57
        - 1.46
        - 1.34
        - 1.34
        - 1.34
        - 1.41
        - 1.34
        - 1.36
        - 1.39
        - 1.42
        - 1.53
        correlation:
        - - 1.0
          - 0.0
          - -0.791
          - 0.007
          - -0.0
          - 0.0
          - -0.09
          - 0.01
          - 0.001
          - 0.001
          - 0.002
          - 0.001
          - 0.001
          - -0.0
          - 0.18
          - -0.0
          - -0.092
        - - 0.0
          - 1.0
          - -0.0
          - 0.004
          - -0.007
          - -0.155
          - 0.0
          - 0.003
          - 0.0
          - 0.0
          - 0.0
          - -0.004
          - 0.0
          - -0.049
          - -0.0
          - -0.098
          - -0.0
        - - -0.791
          - -0.0
          - 1.0
          - -0.005
          - 0.0
          - -0.0
          - -0.169
          - -0.007
          - -0.001
          - -0.001
          - -0.001
          - -0.001
          - -0.001
          - 0.0
          - -0.172
          - 0.0
          - 0.025
        - - 0.007
          - 0.004
          - -0.005
          - 1.0
          - 0.049
          - 0.005
          - 0.004
          - 0.653
          - -0.146
          - -0.146
          - -0.146
          - -0.094
          - -0.146
          - -0.024
          - -0.044
          - -0.055
          - -0.026
        - - -0.0
          - -0.007
          - 0.0
          - 0.049
          - 1.0
          - 0.032
          - -0.0
          - -0.043
          - -0.106
          - -0.106
          - -0.106
          - 0.529
          - -0.106
          - -0.154
          - 0.003
          - 0.078
          - 0.002
        - - 0.0
          - -0.155
          - -0.0
          - 0.005
          - 0.032
          - 1.0
          - 0.0
          - 0.001
          - -0.004
          - -0.004
          - -0.004
          - 0.017
          - -0.004
          - -0.327
          - -0.0
          - -0.269
          - -0.0
        - - -0.09
          - 0.0
          - -0.169
          - 0.004
          - -0.0
          - 0.0
          - 1.0
          - 0.005
          - 0.0
          - 0.0
          - -0.0
          - 0.0
          - 0.0
          - -0.0
          - -0.48
          - -0.0
          - -0.168
        - - 0.01
          - 0.003
          - -0.007
          - 0.653
          - -0.043
          - 0.001
          - 0.005
          - 1.0
          - 0.143
          - 0.143
          - 0.143
          - 0.095
          - 0.143
          - -0.004
          - -0.067
          - -0.042
          - -0.04
        - - 0.001
          - 0.0
          - -0.001
          - -0.146
          - -0.106
          - -0.004
          - 0.0
          - 0.143
          - 1.0
          - 0.334
          - 0.334
          - 0.219
          - 0.334
          - 0.019
          - -0.01
          - 0.0
          - -0.006
        - - 0.001
          - 0.0
          - -0.001
          - -0.146
          - -0.106
          - -0.004
          - 0.0
          - 0.143
          - 0.334
          - 1.0
          - 0.334
          - 0.219
          - 0.334
          - 0.019
          - -0.01
          - 0.0
          - -0.006
        - - 0.002
          - 0.0
          - -0.001
          - -0.146
          - -0.106
          - -0.004
          - -0.0
          - 0.143
          - 0.334
          - 0.334
          - 1.0
          - 0.219
          - 0.334
          - 0.019
          - -0.01
          - 0.0
          - -0.006
        - - 0.001
          - -0.004
          - -0.001
          - -0.094
          - 0.529
          - 0.017
          - 0.0
          - 0.095
          - 0.219
          - 0.219
          - 0.219
          - 1.0
          - 0.219
          - -0.08
          - -0.007
          - 0.048
          - -0.004
        - - 0.001
          - 0.0
          - -0.001
          - -0.146
          - -0.106
          - -0.004
          - 0.0
          - 0.143
          - 0.334
          - 0.334
          - 0.334
          - 0.219
          - 1.0
          - 0.019
          - -0.01
          - 0.0
          - -0.006
        - - -0.0
          - -0.049
          - 0.0
          - -0.024
          - -0.154
          - -0.327
          - -0.0
          - -0.004
          - 0.019
          - 0.019
          - 0.019
          - -0.08
          - 0.019
          - 1.0
          - 0.0
          - -0.46
          - 0.0
        - - 0.18
          - -0.0
          - -0.172
          - -0.044
          - 0.003
          - -0.0
          - -0.48
          - -0.067
          - -0.01
          - -0.01
          - -0.01
          - -0.007
          - -0.01
          - 0.0
          - 1.0
          - 0.003
          - -0.26
        - - -0.0
          - -0.098
          - 0.0
          - -0.055
          - 0.078
          - -0.269
          - -0.0
          - -0.042
          - 0.0
          - 0.0
          - 0.0
          - 0.048
          - 0.0
          - -0.46
          - 0.003
          - 1.0
          - 0.002
        - - -0.092
          - -0.0
          - 0.025
          - -0.026
          - 0.002
          - -0.0
          - -0.168
          - -0.04
          - -0.006
          - -0.006
          - -0.006
          - -0.004
          - -0.006
          - 0.0
          - -0.26
          - 0.002
          - 1.0
      train_error:
        n: 30
        median_abs_error_pct: 5.642
        max_abs_error_pct: 38.57
        worst_factor: 1.386
        within_1_5x: 30
        within_25pct: 27
        band_low: 0.7217
        band_high: 1.374
      held_out_error:
        n: 13
        median_abs_error_pct: 14.08
        max_abs_error_pct: 67.58
        worst_factor: 1.676
        within_1_5x: 12
        within_25pct: 10
        band_low: 0.5967
        band_high: 1.319
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.09
        measured_ms: 2.432
        error_pct: -14.1
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6281
        measured_ms: 0.743
        error_pct: -15.5
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 9.406
        measured_ms: 9.874
        error_pct: -4.7
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.217
        measured_ms: 3.877
        error_pct: -17.0
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 6.969
        measured_ms: 9.191
        error_pct: -24.2
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.255
        measured_ms: 2.537
        error_pct: -11.1
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.19
        measured_ms: 3.601
        error_pct: -11.4
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.692
        measured_ms: 1.766
        error_pct: -4.2
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5336
        measured_ms: 0.415
        error_pct: 28.6
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 8.727
        measured_ms: 9.628
        error_pct: -9.4
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 21.7
        measured_ms: 20.603
        error_pct: 5.3
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.619
        measured_ms: 0.966
        error_pct: 67.6
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.551
        measured_ms: 0.398
        error_pct: 38.4
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.145, critical_path
        0.107); fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        8 held-out models never in the fit'
    runtimes:
      tflite:
        operators: qnn_ep
        peak_ops_per_s:
          int8:
            value: 29600000000000.0
            provenance: estimate
            source: Qualcomm claims '8x the AI performance of XR2 Gen 1' (press, no TOPS published); 8 x ~3.7 TOPS estimated
              for XR2 Gen 1's Hexagon tensor accelerator
          fp16:
            value: 14800000000000.0
            provenance: estimate
            source: int8 / 2 (Hexagon fp16 at half the int8 MAC rate)
        efficiency:
          conv:
            value: 0.7399
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 7%
          depthwise_conv:
            value: 0.1599
            provenance: estimate
            source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          matmul:
            value: 0.2273
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 62%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.317
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the
              measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450
              (Proxy))
          reduction:
            value: 0.2132
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
              as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy))
          data_movement:
            value: 0.3198
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 1.982
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 90%
        inference_overhead_us:
          value: 0.001
          provenance: estimate
          source: fitted, under 2% of every prediction (not identified); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime
            tflite, precisions fp16, int8, devices QCS8450 (Proxy))
        precision_overheads:
          int8:
            inference_overhead_us:
              value: 0.001
              provenance: estimate
              source: fitted, under 2% of every prediction (not identified); as used by the fit 2026-12-24 (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy))
            dispatch_overhead_us:
              value: 2.366
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 98%
        precision_efficiency:
          int8:
            conv:
              value: 0.721
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 16%
            data_movement:
              value: 0.309
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements
                of 18 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
            depthwise_conv:
              value: 0.1545
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements
                of 18 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
            elementwise:
              value: 0.3063
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements
                of 18 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
            grid_sample:
              value: 0.02
              provenance: estimate
              source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite,
                precisions fp16, int8, devices QCS8450 (Proxy))
            matmul:
              value: 0.2071
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 71%
            reduction:
              value: 0.206
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements
                of 18 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.419
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 55%
          int8:
            value: 1.848
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 44%
        weight_memory_efficiency:
          fp16:
            value: 0.6744
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 41%
          int8:
            value: 1.199
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 36%
        latency_error_band:
          low:
            value: 0.612
            provenance: measured
            source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 8.3 %, worst x1.63;
              at least +-10%'
          high:
            value: 1.24
            provenance: measured
            source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 8.3 %, worst x1.63;
              at least +-10%'
        fit:
          date: '2026-12-24'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.2674, ''sequential 0.0001'': 0.1853, ''sequential
            0.001'': 0.1942, ''sequential 0.01'': 0.1876, ''critical_path 1e-05'': 0.2371, ''critical_path 0.0001'': 0.1768,
            ''critical_path 0.001'': 0.1508, ''critical_path 0.01'': 0.1359}), tie weight 1.0; parameters under 2% of every
            prediction kept at the prior'
          train_models:
          - densenet121
          - efficientnet_b4
          - efficientnet_v2_s
          - facemap_3dmm
          - inception_v3
          - mediapipe_gesture_mlp
          - mnasnet05
          - mobilenet_v2
          - mobilenet_v3_large
          - mobilenet_v3_small
          - regnet
          - regnet_y_800mf
          - resnet101
          - resnet50
          - resnext50
          - shufflenet_v2
          - squeezenet1_1
          - vit
          held_out_models:
          - convnext_base
          - convnext_tiny
          - efficientnet_b0
          - googlenet
          - mediapipe_hand_landmarks
          - resnet18
          - resnext101
          - wideresnet50
          not_identified:
          - call fp16
          - call int8
          - fp16/data_movement
          - fp16/depthwise_conv
          - fp16/elementwise
          - fp16/reduction
          uncertainty:
            terms:
            - dispatch fp16
            - dispatch int8
            - fp16/conv
            - fp16/matmul
            - input fp16
            - input int8
            - int8/conv
            - int8/data_movement
            - int8/depthwise_conv
            - int8/elementwise
            - int8/matmul
            - int8/reduction
            - memory fp16
            - memory int8
            - weights fp16
            - weights int8
            sd_log:
            - 0.137
            - 0.121
            - 0.202
            - 0.155
            - 0.103
            - 0.402
            - 0.2
            - 0.155
            - 0.155
            - 0.155
            - 0.142
            - 0.155
            - 0.164
            - 0.189
            - 0.19
            - 0.211
            x95:
            - 1.31
            - 1.27
            - 1.48
            - 1.36
            - 1.22
            - 2.2
            - 1.48
            - 1.36
            - 1.36
            - 1.36
            - 1.32
            - 1.36
            - 1.38
            - 1.45
            - 1.45
            - 1.51
            correlation:
            - - 1.0
              - 0.0
              - 0.003
              - -0.004
              - -0.156
              - -0.0
              - 0.002
              - 0.0
              - 0.0
              - 0.0
              - -0.002
              - 0.0
              - -0.051
              - 0.0
              - -0.094
              - -0.0
            - - 0.0
              - 1.0
              - 0.004
              - -0.013
              - -0.0
              - -0.444
              - 0.002
              - -0.003
              - -0.003
              - -0.003
              - -0.026
              - -0.003
              - 0.002
              - -0.048
              - -0.001
              - -0.101
            - - 0.003
              - 0.004
              - 1.0
              - 0.089
              - 0.004
              - 0.01
              - 0.65
              - -0.14
              - -0.14
              - -0.14
              - -0.051
              - -0.14
              - -0.026
              - -0.059
              - -0.042
              - -0.056
            - - -0.004
              - -0.013
              - 0.089
              - 1.0
              - 0.03
              - 0.029
              - -0.069
              - -0.183
              - -0.183
              - -0.183
              - 0.466
              - -0.183
              - -0.129
              - -0.061
              - 0.061
              - 0.028
            - - -0.156
              - -0.0
              - 0.004
              - 0.03
              - 1.0
              - 0.001
              - -0.001
              - -0.006
              - -0.006
              - -0.006
              - 0.014
              - -0.006
              - -0.337
              - -0.002
              - -0.259
              - 0.001
            - - -0.0
              - -0.444
              - 0.01
              - 0.029
              - 0.001
              - 1.0
              - 0.026
              - 0.012
              - 0.012
              - 0.011
              - 0.066
              - 0.012
              - -0.004
              - -0.429
              - 0.001
              - -0.206
            - - 0.002
              - 0.002
              - 0.65
              - -0.069
              - -0.001
              - 0.026
              - 1.0
              - 0.137
              - 0.137
              - 0.138
              - 0.078
              - 0.137
              - -0.001
              - -0.114
              - -0.035
              - -0.079
            - - 0.0
              - -0.003
              - -0.14
              - -0.183
              - -0.006
              - 0.012
              - 0.137
              - 1.0
              - 0.318
              - 0.318
              - 0.144
              - 0.318
              - 0.025
              - -0.036
              - -0.005
              - -0.005
            - - 0.0
              - -0.003
              - -0.14
              - -0.183
              - -0.006
              - 0.012
              - 0.137
              - 0.318
              - 1.0
              - 0.318
              - 0.144
              - 0.318
              - 0.025
              - -0.036
              - -0.005
              - -0.005
            - - 0.0
              - -0.003
              - -0.14
              - -0.183
              - -0.006
              - 0.011
              - 0.138
              - 0.318
              - 0.318
              - 1.0
              - 0.144
              - 0.318
              - 0.025
              - -0.036
              - -0.005
              - -0.005
            - - -0.002
              - -0.026
              - -0.051
              - 0.466
              - 0.014
              - 0.066
              - 0.078
              - 0.144
              - 0.144
              - 0.144
              - 1.0
              - 0.144
              - -0.059
              - -0.155
              - 0.033
              - 0.041
            - - 0.0
              - -0.003
              - -0.14
              - -0.183
              - -0.006
              - 0.012
              - 0.137
              - 0.318
              - 0.318
              - 0.318
              - 0.144
              - 1.0
              - 0.025
              - -0.036
              - -0.005
              - -0.005
            - - -0.051
              - 0.002
              - -0.026
              - -0.129
              - -0.337
              - -0.004
              - -0.001
              - 0.025
              - 0.025
              - 0.025
              - -0.059
              - 0.025
              - 1.0
              - 0.009
              - -0.456
              - -0.003
            - - 0.0
              - -0.048
              - -0.059
              - -0.061
              - -0.002
              - -0.429
              - -0.114
              - -0.036
              - -0.036
              - -0.036
              - -0.155
              - -0.036
              - 0.009
              - 1.0
              - -0.001
              - -0.236
            - - -0.094
              - -0.001
              - -0.042
              - 0.061
              - -0.259
              - 0.001
              - -0.035
              - -0.005
              - -0.005
              - -0.005
              - 0.033
              - -0.005
              - -0.456
              - -0.001
              - 1.0
              - 0.004
            - - -0.0
              - -0.101
              - -0.056
              - 0.028
              - 0.001
              - -0.206
              - -0.079
              - -0.005
              - -0.005
              - -0.005
              - 0.041
              - -0.005
              - -0.003
              - -0.236
              - 0.004
              - 1.0
          train_error:
            n: 31
            median_abs_error_pct: 7.755
            max_abs_error_pct: 55.99
            worst_factor: 1.56
            within_1_5x: 30
            within_25pct: 27
            band_low: 0.6411
            band_high: 1.437
          held_out_error:
            n: 13
            median_abs_error_pct: 8.29
            max_abs_error_pct: 63.49
            worst_factor: 1.635
            within_1_5x: 12
            within_25pct: 12
            band_low: 0.6117
            band_high: 1.242
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.065
            measured_ms: 2.478
            error_pct: -16.7
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5436
            measured_ms: 0.609
            error_pct: -10.7
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 9.239
            measured_ms: 9.84
            error_pct: -6.1
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 3.119
            measured_ms: 3.873
            error_pct: -19.5
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 6.811
            measured_ms: 8.173
            error_pct: -16.7
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.216
            measured_ms: 2.398
            error_pct: -7.6
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 3.205
            measured_ms: 3.616
            error_pct: -11.4
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.684
            measured_ms: 1.766
            error_pct: -4.6
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4299
            measured_ms: 0.426
            error_pct: 0.9
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 8.141
            measured_ms: 8.877
            error_pct: -8.3
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 19.39
            measured_ms: 19.73
            error_pct: -1.7
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 1.625
            measured_ms: 0.994
            error_pct: 63.5
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.4332
            measured_ms: 0.403
            error_pct: 7.5
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.185, critical_path
            0.136); fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        input_ns_per_byte:
          fp16:
            value: 1.67
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 73%
          int8:
            value: 0.1954
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 31 published measurements of 18 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 38%
    input_ns_per_byte:
      fp16:
        value: 1.657
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 73%
      int8:
        value: 0.3539
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 30 published measurements of 18 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 50%
default_unit:
  fp32: gpu
  fp16: npu
  int8: npu
memory_bandwidth_gb_s:
  value: 51.2
  provenance: estimate
  source: 8 GB LPDDR5 (press) at 6400 MT/s x 64 bit = 51.2 GB/s (arithmetic; speed grade assumed)
ram_for_model_mb:
  value: 256
  provenance: estimate
  source: share of the 8 GB (press) reserved for the hand-tracking service
power_budget_w:
  value: 0.4
  provenance: estimate
  source: hand-tracking slice of a ~8-10 W sustained SoC envelope shared with rendering and other trackers
target_pose_rate_hz:
  value: 90
  provenance: press
  source: Quest 3 displays at 90-120 Hz (press); pose at the 90 Hz base rate
latency_budget_ms:
  value: 11.0
  provenance: estimate
  source: one frame at 90 Hz
sustained_thermal_factor:
  value: 0.7
  provenance: estimate
  source: sustained clocks of a fanned headset over peak; no published figure
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.089 at 4 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.20444
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.089
    fp16:
      value: 0.06667
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.089
    int8:
      value: 0.01022
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.089
  per_byte_pj:
    value: 21.667
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.089; every byte a node reads or writes counted as DRAM traffic (upper bound:
      caches keep some on chip)'
latency_error_band:
  low:
    value: 0.333
    provenance: estimate
    source: 'units without a measured band (cpu, gpu): not measured, x1/3-x3 assumed as for the unfitted profiles (DESIGN.md
      section 9)'
  high:
    value: 3.0
    provenance: estimate
    source: 'units without a measured band (cpu, gpu): not measured, x1/3-x3 assumed as for the unfitted profiles (DESIGN.md
      section 9)'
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
