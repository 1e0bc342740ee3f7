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
        value: 0.672
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 8%
      depthwise_conv:
        value: 0.1374
        provenance: estimate
        source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by the
          measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
      matmul:
        value: 0.1771
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 71%
      grid_sample:
        value: 0.02
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
          fp16, int8, devices QCS8450 (Proxy))
      elementwise:
        value: 0.2722
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the measurements);
          as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      reduction:
        value: 0.1832
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
          as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      data_movement:
        value: 0.2748
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by the
          measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
    dispatch_overhead_us:
      value: 1.972
      provenance: measured
      source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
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
          value: 18.05
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 16%
        dispatch_overhead_us:
          value: 2.03
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 82%
    precision_efficiency:
      int8:
        conv:
          value: 0.775
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 13%
        data_movement:
          value: 0.3192
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements
            of 17 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        depthwise_conv:
          value: 0.1596
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements
            of 17 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        elementwise:
          value: 0.3161
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements
            of 17 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        grid_sample:
          value: 0.02
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions
            fp16, int8, devices QCS8450 (Proxy))
        matmul:
          value: 0.2067
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        reduction:
          value: 0.2128
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements
            of 17 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.465
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 54%
      int8:
        value: 1.559
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 49%
    weight_memory_efficiency:
      fp16:
        value: 0.6289
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 42%
      int8:
        value: 1.306
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 26%
    latency_error_band:
      low:
        value: 0.593
        provenance: measured
        source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 12.7 %, worst x1.69; at
          least +-10%'
      high:
        value: 1.29
        provenance: measured
        source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 12.7 %, worst x1.69; at
          least +-10%'
    fit:
      date: '2026-12-24'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.001 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.2702, ''sequential 0.0001'': 0.2125, ''sequential 0.001'': 0.1906,
        ''sequential 0.01'': 0.2478, ''critical_path 1e-05'': 0.2574, ''critical_path 0.0001'': 0.178, ''critical_path 0.001'':
        0.153, ''critical_path 0.01'': 0.1577}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
      train_models:
      - densenet121
      - efficientnet_b4
      - efficientnet_v2_s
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
        - 2.1
        - 0.15
        - 0.369
        - 0.546
        - 0.195
        - 0.101
        - 0.251
        - 0.539
        - 0.343
        - 0.343
        - 0.343
        - 0.379
        - 0.343
        - 0.244
        - 0.307
        - 0.285
        - 0.527
        x95:
        - 61.0
        - 1.34
        - 2.06
        - 2.92
        - 1.47
        - 1.22
        - 1.64
        - 2.88
        - 1.96
        - 1.96
        - 1.96
        - 2.1
        - 1.96
        - 1.61
        - 1.82
        - 1.75
        - 2.81
        correlation:
        - - 1.0
          - -0.0
          - -0.91
          - -0.005
          - 0.0
          - -0.0
          - 0.096
          - -0.007
          - -0.002
          - -0.002
          - -0.002
          - -0.002
          - -0.002
          - -0.0
          - 0.207
          - 0.001
          - -0.013
        - - -0.0
          - 1.0
          - 0.0
          - 0.032
          - -0.021
          - -0.145
          - 0.001
          - 0.027
          - -0.008
          - -0.008
          - -0.008
          - -0.017
          - -0.008
          - -0.004
          - -0.001
          - -0.136
          - -0.006
        - - -0.91
          - 0.0
          - 1.0
          - 0.011
          - -0.001
          - 0.0
          - -0.235
          - 0.015
          - 0.004
          - 0.004
          - 0.004
          - 0.003
          - 0.004
          - 0.001
          - -0.206
          - -0.002
          - -0.018
        - - -0.005
          - 0.032
          - 0.011
          - 1.0
          - 0.015
          - 0.025
          - 0.034
          - 0.797
          - -0.284
          - -0.284
          - -0.284
          - -0.25
          - -0.284
          - 0.031
          - -0.043
          - -0.205
          - -0.165
        - - 0.0
          - -0.021
          - -0.001
          - 0.015
          - 1.0
          - 0.057
          - -0.001
          - -0.035
          - -0.079
          - -0.079
          - -0.079
          - 0.429
          - -0.079
          - -0.311
          - 0.002
          - 0.228
          - 0.007
        - - -0.0
          - -0.145
          - 0.0
          - 0.025
          - 0.057
          - 1.0
          - 0.001
          - 0.017
          - -0.011
          - -0.011
          - -0.011
          - 0.018
          - -0.011
          - -0.261
          - -0.001
          - -0.192
          - -0.004
        - - 0.096
          - 0.001
          - -0.235
          - 0.034
          - -0.001
          - 0.001
          - 1.0
          - 0.042
          - 0.009
          - 0.009
          - 0.009
          - 0.008
          - 0.009
          - 0.002
          - -0.447
          - -0.007
          - 0.034
        - - -0.007
          - 0.027
          - 0.015
          - 0.797
          - -0.035
          - 0.017
          - 0.042
          - 1.0
          - 0.254
          - 0.254
          - 0.254
          - 0.213
          - 0.254
          - 0.039
          - -0.054
          - -0.174
          - -0.207
        - - -0.002
          - -0.008
          - 0.004
          - -0.284
          - -0.079
          - -0.011
          - 0.009
          - 0.254
          - 1.0
          - 0.844
          - 0.844
          - 0.725
          - 0.844
          - 0.015
          - -0.015
          - 0.041
          - -0.053
        - - -0.002
          - -0.008
          - 0.004
          - -0.284
          - -0.079
          - -0.011
          - 0.009
          - 0.254
          - 0.844
          - 1.0
          - 0.844
          - 0.725
          - 0.844
          - 0.015
          - -0.015
          - 0.041
          - -0.053
        - - -0.002
          - -0.008
          - 0.004
          - -0.284
          - -0.079
          - -0.011
          - 0.009
          - 0.254
          - 0.844
          - 0.844
          - 1.0
          - 0.725
          - 0.844
          - 0.015
          - -0.015
          - 0.041
          - -0.053
        - - -0.002
          - -0.017
          - 0.003
          - -0.25
          - 0.429
          - 0.018
          - 0.008
          - 0.213
          - 0.725
          - 0.725
          - 0.725
          - 1.0
          - 0.725
          - -0.143
          - -0.012
          - 0.151
          - -0.044
        - - -0.002
          - -0.008
          - 0.004
          - -0.284
          - -0.079
          - -0.011
          - 0.009
          - 0.254
          - 0.844
          - 0.844
          - 0.844
          - 0.725
          - 1.0
          - 0.015
          - -0.015
          - 0.041
          - -0.053
        - - -0.0
          - -0.004
          - 0.001
          - 0.031
          - -0.311
          - -0.261
          - 0.002
          - 0.039
          - 0.015
          - 0.015
          - 0.015
          - -0.143
          - 0.015
          - 1.0
          - -0.002
          - -0.708
          - -0.008
        - - 0.207
          - -0.001
          - -0.206
          - -0.043
          - 0.002
          - -0.001
          - -0.447
          - -0.054
          - -0.015
          - -0.015
          - -0.015
          - -0.012
          - -0.015
          - -0.002
          - 1.0
          - 0.009
          - -0.664
        - - 0.001
          - -0.136
          - -0.002
          - -0.205
          - 0.228
          - -0.192
          - -0.007
          - -0.174
          - 0.041
          - 0.041
          - 0.041
          - 0.151
          - 0.041
          - -0.708
          - 0.009
          - 1.0
          - 0.036
        - - -0.013
          - -0.006
          - -0.018
          - -0.165
          - 0.007
          - -0.004
          - 0.034
          - -0.207
          - -0.053
          - -0.053
          - -0.053
          - -0.044
          - -0.053
          - -0.008
          - -0.664
          - 0.036
          - 1.0
      train_error:
        n: 28
        median_abs_error_pct: 4.806
        max_abs_error_pct: 36.87
        worst_factor: 1.396
        within_1_5x: 28
        within_25pct: 26
        band_low: 0.7306
        band_high: 1.396
      held_out_error:
        n: 13
        median_abs_error_pct: 12.72
        max_abs_error_pct: 68.59
        worst_factor: 1.686
        within_1_5x: 12
        within_25pct: 10
        band_low: 0.5932
        band_high: 1.295
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.123
        measured_ms: 2.432
        error_pct: -12.7
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6464
        measured_ms: 0.743
        error_pct: -13.0
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 9.55
        measured_ms: 9.874
        error_pct: -3.3
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.24
        measured_ms: 3.877
        error_pct: -16.4
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.099
        measured_ms: 9.191
        error_pct: -22.8
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.289
        measured_ms: 2.537
        error_pct: -9.8
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.183
        measured_ms: 3.601
        error_pct: -11.6
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.709
        measured_ms: 1.766
        error_pct: -3.2
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5466
        measured_ms: 0.415
        error_pct: 31.7
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 8.685
        measured_ms: 9.628
        error_pct: -9.8
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 21.56
        measured_ms: 20.603
        error_pct: 4.7
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.629
        measured_ms: 0.966
        error_pct: 68.6
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5586
        measured_ms: 0.398
        error_pct: 40.4
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.191, critical_path
        0.153); fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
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
            value: 0.7037
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 7%
          depthwise_conv:
            value: 0.1514
            provenance: estimate
            source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          matmul:
            value: 0.2219
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 62%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.3004
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the
              measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450
              (Proxy))
          reduction:
            value: 0.2019
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
              as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy))
          data_movement:
            value: 0.3029
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.005
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit; share of a prediction up to 91%
        inference_overhead_us:
          value: 0.001
          provenance: estimate
          source: fitted, under 2% of every prediction (not identified); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime
            tflite, precisions fp16, int8, devices QCS8450 (Proxy))
        precision_overheads:
          int8:
            inference_overhead_us:
              value: 10.54
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 10%
            dispatch_overhead_us:
              value: 2.107
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 88%
        precision_efficiency:
          int8:
            conv:
              value: 0.7338
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 16%
            data_movement:
              value: 0.3136
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements
                of 17 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
            depthwise_conv:
              value: 0.1568
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements
                of 17 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
            elementwise:
              value: 0.311
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements
                of 17 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
            grid_sample:
              value: 0.02
              provenance: estimate
              source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite,
                precisions fp16, int8, devices QCS8450 (Proxy))
            matmul:
              value: 0.2165
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit; share of a prediction up to 71%
            reduction:
              value: 0.2091
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements
                of 17 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                8 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.392
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 56%
          int8:
            value: 1.881
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 45%
        weight_memory_efficiency:
          fp16:
            value: 0.6858
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 40%
          int8:
            value: 1.241
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 31%
        latency_error_band:
          low:
            value: 0.606
            provenance: measured
            source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 9.1 %, worst x1.65;
              at least +-10%'
          high:
            value: 1.27
            provenance: measured
            source: 'measured / predicted latency of the 13 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              googlenet, mediapipe_hand_landmarks, resnet18, resnext101, wideresnet50): median |error| 9.1 %, worst x1.65;
              at least +-10%'
        fit:
          date: '2026-12-24'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.3227, ''sequential 0.0001'': 0.261, ''sequential
            0.001'': 0.257, ''sequential 0.01'': 0.2333, ''critical_path 1e-05'': 0.2976, ''critical_path 0.0001'': 0.2221,
            ''critical_path 0.001'': 0.206, ''critical_path 0.01'': 0.2059}), tie weight 1.0; parameters under 2% of every
            prediction kept at the prior'
          train_models:
          - densenet121
          - efficientnet_b4
          - efficientnet_v2_s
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
            - 2.72
            - 0.146
            - 0.237
            - 0.22
            - 0.173
            - 0.109
            - 0.397
            - 0.219
            - 0.168
            - 0.168
            - 0.168
            - 0.164
            - 0.168
            - 0.176
            - 0.216
            - 0.213
            - 0.254
            x95:
            - 206.0
            - 1.33
            - 1.59
            - 1.54
            - 1.4
            - 1.24
            - 2.18
            - 1.53
            - 1.39
            - 1.39
            - 1.39
            - 1.38
            - 1.39
            - 1.41
            - 1.53
            - 1.52
            - 1.64
            correlation:
            - - 1.0
              - -0.0
              - -0.802
              - 0.0
              - 0.012
              - 0.0
              - 0.064
              - 0.004
              - 0.004
              - 0.004
              - 0.004
              - 0.024
              - 0.004
              - -0.001
              - 0.091
              - 0.001
              - 0.006
            - - -0.0
              - 1.0
              - 0.0
              - 0.003
              - -0.003
              - -0.157
              - -0.0
              - 0.003
              - 0.0
              - 0.0
              - 0.0
              - -0.002
              - 0.0
              - -0.051
              - 0.0
              - -0.093
              - -0.0
            - - -0.802
              - 0.0
              - 1.0
              - 0.001
              - -0.015
              - -0.0
              - -0.308
              - -0.003
              - -0.005
              - -0.005
              - -0.005
              - -0.031
              - -0.005
              - 0.002
              - -0.105
              - -0.001
              - -0.033
            - - 0.0
              - 0.003
              - 0.001
              - 1.0
              - 0.086
              - 0.004
              - 0.009
              - 0.658
              - -0.146
              - -0.146
              - -0.146
              - -0.057
              - -0.146
              - -0.023
              - -0.057
              - -0.047
              - -0.061
            - - 0.012
              - -0.003
              - -0.015
              - 0.086
              - 1.0
              - 0.029
              - 0.028
              - -0.068
              - -0.181
              - -0.181
              - -0.181
              - 0.498
              - -0.181
              - -0.121
              - -0.055
              - 0.059
              - 0.031
            - - 0.0
              - -0.157
              - -0.0
              - 0.004
              - 0.029
              - 1.0
              - 0.001
              - -0.001
              - -0.005
              - -0.005
              - -0.005
              - 0.014
              - -0.005
              - -0.342
              - -0.002
              - -0.235
              - 0.001
            - - 0.064
              - -0.0
              - -0.308
              - 0.009
              - 0.028
              - 0.001
              - 1.0
              - 0.023
              - 0.011
              - 0.011
              - 0.01
              - 0.06
              - 0.011
              - -0.003
              - -0.448
              - 0.001
              - -0.128
            - - 0.004
              - 0.003
              - -0.003
              - 0.658
              - -0.068
              - -0.001
              - 0.023
              - 1.0
              - 0.142
              - 0.142
              - 0.142
              - 0.079
              - 0.142
              - -0.0
              - -0.108
              - -0.039
              - -0.084
            - - 0.004
              - 0.0
              - -0.005
              - -0.146
              - -0.181
              - -0.005
              - 0.011
              - 0.142
              - 1.0
              - 0.335
              - 0.335
              - 0.155
              - 0.335
              - 0.024
              - -0.033
              - -0.004
              - -0.005
            - - 0.004
              - 0.0
              - -0.005
              - -0.146
              - -0.181
              - -0.005
              - 0.011
              - 0.142
              - 0.335
              - 1.0
              - 0.335
              - 0.155
              - 0.335
              - 0.024
              - -0.033
              - -0.004
              - -0.005
            - - 0.004
              - 0.0
              - -0.005
              - -0.146
              - -0.181
              - -0.005
              - 0.01
              - 0.142
              - 0.335
              - 0.335
              - 1.0
              - 0.155
              - 0.335
              - 0.024
              - -0.034
              - -0.004
              - -0.005
            - - 0.024
              - -0.002
              - -0.031
              - -0.057
              - 0.498
              - 0.014
              - 0.06
              - 0.079
              - 0.155
              - 0.155
              - 0.155
              - 1.0
              - 0.155
              - -0.059
              - -0.132
              - 0.035
              - 0.043
            - - 0.004
              - 0.0
              - -0.005
              - -0.146
              - -0.181
              - -0.005
              - 0.011
              - 0.142
              - 0.335
              - 0.335
              - 0.335
              - 0.155
              - 1.0
              - 0.024
              - -0.033
              - -0.004
              - -0.005
            - - -0.001
              - -0.051
              - 0.002
              - -0.023
              - -0.121
              - -0.342
              - -0.003
              - -0.0
              - 0.024
              - 0.024
              - 0.024
              - -0.059
              - 0.024
              - 1.0
              - 0.007
              - -0.48
              - -0.003
            - - 0.091
              - 0.0
              - -0.105
              - -0.057
              - -0.055
              - -0.002
              - -0.448
              - -0.108
              - -0.033
              - -0.033
              - -0.034
              - -0.132
              - -0.033
              - 0.007
              - 1.0
              - -0.001
              - -0.323
            - - 0.001
              - -0.093
              - -0.001
              - -0.047
              - 0.059
              - -0.235
              - 0.001
              - -0.039
              - -0.004
              - -0.004
              - -0.004
              - 0.035
              - -0.004
              - -0.48
              - -0.001
              - 1.0
              - 0.005
            - - 0.006
              - -0.0
              - -0.033
              - -0.061
              - 0.031
              - 0.001
              - -0.128
              - -0.084
              - -0.005
              - -0.005
              - -0.005
              - 0.043
              - -0.005
              - -0.003
              - -0.323
              - 0.005
              - 1.0
          train_error:
            n: 29
            median_abs_error_pct: 7.41
            max_abs_error_pct: 37.57
            worst_factor: 1.425
            within_1_5x: 29
            within_25pct: 25
            band_low: 0.7269
            band_high: 1.425
          held_out_error:
            n: 13
            median_abs_error_pct: 9.096
            max_abs_error_pct: 65.11
            worst_factor: 1.651
            within_1_5x: 12
            within_25pct: 12
            band_low: 0.6057
            band_high: 1.274
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.078
            measured_ms: 2.478
            error_pct: -16.2
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5576
            measured_ms: 0.609
            error_pct: -8.4
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 9.245
            measured_ms: 9.84
            error_pct: -6.0
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 3.039
            measured_ms: 3.873
            error_pct: -21.5
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 6.821
            measured_ms: 8.173
            error_pct: -16.5
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.18
            measured_ms: 2.398
            error_pct: -9.1
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 3.243
            measured_ms: 3.616
            error_pct: -10.3
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.701
            measured_ms: 1.766
            error_pct: -3.7
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4473
            measured_ms: 0.426
            error_pct: 5.0
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 8.261
            measured_ms: 8.877
            error_pct: -6.9
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 19.73
            measured_ms: 19.73
            error_pct: -0.0
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 1.641
            measured_ms: 0.994
            error_pct: 65.1
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.4467
            measured_ms: 0.403
            error_pct: 10.8
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.233, critical_path
            0.206); fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            8 held-out models never in the fit'
        input_ns_per_byte:
          fp16:
            value: 1.687
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 73%
          int8:
            value: 0.2316
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 29 published measurements of 17 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              8 held-out models never in the fit; share of a prediction up to 42%
    input_ns_per_byte:
      fp16:
        value: 1.675
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 73%
      int8:
        value: 0.3705
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 28 published measurements of 17 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          8 held-out models never in the fit; share of a prediction up to 51%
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
