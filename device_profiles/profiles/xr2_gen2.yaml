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
        value: 0.6748
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 6%
      depthwise_conv:
        value: 0.1385
        provenance: estimate
        source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by the
          measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
      matmul:
        value: 0.1779
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 69%
      grid_sample:
        value: 0.02
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
          fp16, int8, devices QCS8450 (Proxy))
      elementwise:
        value: 0.2742
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the measurements);
          as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      reduction:
        value: 0.1847
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
          as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      data_movement:
        value: 0.2771
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by the
          measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
    dispatch_overhead_us:
      value: 1.981
      provenance: measured
      source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 73%
    inference_overhead_us:
      value: 17.61
      provenance: measured
      source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 17%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 32.79
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 28%
        dispatch_overhead_us:
          value: 2.074
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 70%
    precision_efficiency:
      int8:
        conv:
          value: 0.7694
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 9%
        data_movement:
          value: 0.3186
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        depthwise_conv:
          value: 0.1593
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        elementwise:
          value: 0.3153
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        grid_sample:
          value: 0.02
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions
            fp16, int8, devices QCS8450 (Proxy))
        matmul:
          value: 0.2046
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        reduction:
          value: 0.2124
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.33
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 78%
      int8:
        value: 1.289
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 71%
    weight_memory_efficiency:
      fp16:
        value: 0.5404
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 55%
      int8:
        value: 1.172
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 39%
    latency_error_band:
      low:
        value: 0.714
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          11.9 %, worst x1.44; at least +-10%'
      high:
        value: 1.44
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          11.9 %, worst x1.44; at least +-10%'
    fit:
      date: '2026-12-24'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.2801, ''sequential 0.0001'': 0.2652, ''sequential 0.001'': 0.2469,
        ''sequential 0.01'': 0.2302, ''critical_path 1e-05'': 0.2351, ''critical_path 0.0001'': 0.2187, ''critical_path 0.001'':
        0.2216, ''critical_path 0.01'': 0.2088}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
      train_models:
      - densenet121
      - efficientnet_v2_s
      - facemap_3dmm
      - inception_v3
      - mediapipe_face_landmarks
      - mediapipe_gesture_mlp
      - mediapipe_hand_landmarks_256
      - mediapipe_palm_detector
      - mediapipe_pose_detector
      - mediapipe_pose_landmarks
      - mnasnet05
      - mobilenet_v2
      - mobilenet_v3_large
      - mobilenet_v3_small
      - regnet
      - regnet_y_800mf
      - resnet101
      - resnet50
      - shufflenet_v2
      - squeezenet1_1
      - vit
      held_out_models:
      - convnext_base
      - convnext_tiny
      - efficientnet_b0
      - efficientnet_b4
      - googlenet
      - mediapipe_hand_landmarks
      - resnet18
      - resnext101
      - resnext50
      - wideresnet50
      not_identified:
      - fp16/data_movement
      - fp16/depthwise_conv
      - fp16/elementwise
      - fp16/reduction
      uncertainty:
        terms:
        - call fp16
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
        - 1.59
        - 0.781
        - 0.276
        - 0.246
        - 0.226
        - 0.17
        - 0.122
        - 0.274
        - 0.225
        - 0.178
        - 0.178
        - 0.178
        - 0.207
        - 0.178
        - 0.127
        - 0.166
        - 0.181
        - 0.221
        x95:
        - 22.5
        - 4.62
        - 1.72
        - 1.62
        - 1.56
        - 1.4
        - 1.27
        - 1.71
        - 1.55
        - 1.42
        - 1.42
        - 1.42
        - 1.5
        - 1.42
        - 1.28
        - 1.38
        - 1.43
        - 1.54
        correlation:
        - - 1.0
          - 0.0
          - -0.761
          - -0.0
          - 0.008
          - 0.006
          - 0.026
          - -0.0
          - 0.005
          - -0.002
          - -0.002
          - -0.002
          - 0.002
          - -0.002
          - 0.109
          - -0.0
          - -0.059
          - -0.0
        - - 0.0
          - 1.0
          - -0.0
          - -0.74
          - 0.01
          - -0.001
          - 0.0
          - -0.05
          - 0.016
          - 0.002
          - 0.002
          - 0.002
          - 0.001
          - 0.002
          - 0.0
          - 0.035
          - -0.001
          - -0.103
        - - -0.761
          - -0.0
          - 1.0
          - 0.0
          - -0.002
          - 0.001
          - -0.086
          - 0.0
          - -0.001
          - 0.0
          - 0.0
          - 0.0
          - 0.001
          - 0.0
          - -0.241
          - 0.0
          - -0.019
          - 0.0
        - - -0.0
          - -0.74
          - 0.0
          - 1.0
          - -0.004
          - 0.0
          - -0.0
          - -0.133
          - -0.006
          - -0.001
          - -0.001
          - -0.001
          - -0.001
          - -0.001
          - -0.0
          - -0.243
          - 0.0
          - 0.061
        - - 0.008
          - 0.01
          - -0.002
          - -0.004
          - 1.0
          - 0.046
          - 0.0
          - -0.012
          - 0.623
          - -0.132
          - -0.132
          - -0.132
          - -0.086
          - -0.132
          - -0.006
          - -0.011
          - -0.057
          - -0.036
        - - 0.006
          - -0.001
          - 0.001
          - 0.0
          - 0.046
          - 1.0
          - -0.007
          - 0.001
          - -0.045
          - -0.1
          - -0.1
          - -0.1
          - 0.515
          - -0.1
          - -0.095
          - 0.001
          - 0.035
          - 0.003
        - - 0.026
          - 0.0
          - -0.086
          - -0.0
          - 0.0
          - -0.007
          - 1.0
          - -0.0
          - 0.001
          - 0.001
          - 0.001
          - 0.001
          - -0.004
          - 0.001
          - -0.114
          - -0.0
          - -0.415
          - -0.0
        - - -0.0
          - -0.05
          - 0.0
          - -0.133
          - -0.012
          - 0.001
          - -0.0
          - 1.0
          - -0.019
          - -0.003
          - -0.003
          - -0.003
          - -0.002
          - -0.003
          - -0.0
          - -0.284
          - 0.001
          - -0.353
        - - 0.005
          - 0.016
          - -0.001
          - -0.006
          - 0.623
          - -0.045
          - 0.001
          - -0.019
          - 1.0
          - 0.13
          - 0.13
          - 0.13
          - 0.085
          - 0.13
          - 0.004
          - -0.018
          - -0.038
          - -0.059
        - - -0.002
          - 0.002
          - 0.0
          - -0.001
          - -0.132
          - -0.1
          - 0.001
          - -0.003
          - 0.13
          - 1.0
          - 0.287
          - 0.287
          - 0.187
          - 0.287
          - 0.01
          - -0.003
          - 0.004
          - -0.008
        - - -0.002
          - 0.002
          - 0.0
          - -0.001
          - -0.132
          - -0.1
          - 0.001
          - -0.003
          - 0.13
          - 0.287
          - 1.0
          - 0.287
          - 0.187
          - 0.287
          - 0.01
          - -0.003
          - 0.004
          - -0.008
        - - -0.002
          - 0.002
          - 0.0
          - -0.001
          - -0.132
          - -0.1
          - 0.001
          - -0.003
          - 0.13
          - 0.287
          - 0.287
          - 1.0
          - 0.187
          - 0.287
          - 0.01
          - -0.004
          - 0.004
          - -0.008
        - - 0.002
          - 0.001
          - 0.001
          - -0.001
          - -0.086
          - 0.515
          - -0.004
          - -0.002
          - 0.085
          - 0.187
          - 0.187
          - 0.187
          - 1.0
          - 0.187
          - -0.049
          - -0.002
          - 0.024
          - -0.005
        - - -0.002
          - 0.002
          - 0.0
          - -0.001
          - -0.132
          - -0.1
          - 0.001
          - -0.003
          - 0.13
          - 0.287
          - 0.287
          - 0.287
          - 0.187
          - 1.0
          - 0.01
          - -0.003
          - 0.004
          - -0.008
        - - 0.109
          - 0.0
          - -0.241
          - -0.0
          - -0.006
          - -0.095
          - -0.114
          - -0.0
          - 0.004
          - 0.01
          - 0.01
          - 0.01
          - -0.049
          - 0.01
          - 1.0
          - -0.0
          - -0.297
          - -0.0
        - - -0.0
          - 0.035
          - 0.0
          - -0.243
          - -0.011
          - 0.001
          - -0.0
          - -0.284
          - -0.018
          - -0.003
          - -0.003
          - -0.004
          - -0.002
          - -0.003
          - -0.0
          - 1.0
          - 0.001
          - -0.149
        - - -0.059
          - -0.001
          - -0.019
          - 0.0
          - -0.057
          - 0.035
          - -0.415
          - 0.001
          - -0.038
          - 0.004
          - 0.004
          - 0.004
          - 0.024
          - 0.004
          - -0.297
          - 0.001
          - 1.0
          - 0.002
        - - -0.0
          - -0.103
          - 0.0
          - 0.061
          - -0.036
          - 0.003
          - -0.0
          - -0.353
          - -0.059
          - -0.008
          - -0.008
          - -0.008
          - -0.005
          - -0.008
          - -0.0
          - -0.149
          - 0.002
          - 1.0
      train_error:
        n: 37
        median_abs_error_pct: 8.781
        max_abs_error_pct: 93.48
        worst_factor: 2.419
        within_1_5x: 34
        within_25pct: 31
        band_low: 0.5168
        band_high: 2.419
      held_out_error:
        n: 16
        median_abs_error_pct: 11.86
        max_abs_error_pct: 40.01
        worst_factor: 1.444
        within_1_5x: 16
        within_25pct: 14
        band_low: 0.7142
        band_high: 1.444
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.084
        measured_ms: 2.432
        error_pct: -14.3
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5998
        measured_ms: 0.743
        error_pct: -19.3
      - model: resnext50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.609
        measured_ms: 3.963
        error_pct: -8.9
      - model: resnext50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 1.201
        measured_ms: 1.442
        error_pct: -16.7
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 9.417
        measured_ms: 9.874
        error_pct: -4.6
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.945
        measured_ms: 3.877
        error_pct: -24.0
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.089
        measured_ms: 9.191
        error_pct: -22.9
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.099
        measured_ms: 2.537
        error_pct: -17.3
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.321
        measured_ms: 3.601
        error_pct: -7.8
      - model: efficientnet_b4
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.113
        measured_ms: 7.805
        error_pct: -8.9
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.747
        measured_ms: 1.766
        error_pct: -1.1
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.581
        measured_ms: 0.415
        error_pct: 40.0
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 9.17
        measured_ms: 9.628
        error_pct: -4.8
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 22.54
        measured_ms: 20.603
        error_pct: 9.4
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 0.6688
        measured_ms: 0.966
        error_pct: -30.8
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.3656
        measured_ms: 0.398
        error_pct: -8.1
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.230, critical_path
        0.209); fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit'
    fusion:
      value: residual
      provenance: measured
      source: 'leave-one-family-out over the QCS8450 qnn_dlc rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv):
        MediaPipe''s BlazeBlock networks, an Add and a ReLU after every block, fit only when those are not charged as passes
        over memory of their own (docs/device-profiles.md, Predicted against measured)'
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
            value: 0.7476
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 4%
          depthwise_conv:
            value: 0.168
            provenance: estimate
            source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          matmul:
            value: 0.238
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 59%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.3328
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the
              measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450
              (Proxy))
          reduction:
            value: 0.224
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
              as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy))
          data_movement:
            value: 0.336
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.022
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 74%
        inference_overhead_us:
          value: 16.49
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 16%
        precision_overheads:
          int8:
            inference_overhead_us:
              value: 24.13
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 21%
            dispatch_overhead_us:
              value: 2.321
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 77%
        precision_efficiency:
          int8:
            conv:
              value: 0.6792
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 13%
            data_movement:
              value: 0.3058
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            depthwise_conv:
              value: 0.1529
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            elementwise:
              value: 0.3029
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            grid_sample:
              value: 0.02
              provenance: estimate
              source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite,
                precisions fp16, int8, devices QCS8450 (Proxy))
            matmul:
              value: 0.2069
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 68%
            reduction:
              value: 0.2039
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.323
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 78%
          int8:
            value: 1.588
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 65%
        weight_memory_efficiency:
          fp16:
            value: 0.5451
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 55%
          int8:
            value: 1.022
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 46%
        latency_error_band:
          low:
            value: 0.867
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 11.3 %, worst x1.48; at least +-10%'
          high:
            value: 1.48
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 11.3 %, worst x1.48; at least +-10%'
        fit:
          date: '2026-12-24'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.3293, ''sequential 0.0001'': 0.3087, ''sequential
            0.001'': 0.2633, ''sequential 0.01'': 0.2402, ''critical_path 1e-05'': 0.2873, ''critical_path 0.0001'': 0.3051,
            ''critical_path 0.001'': 0.2399, ''critical_path 0.01'': 0.2203}), tie weight 1.0; parameters under 2% of every
            prediction kept at the prior'
          train_models:
          - densenet121
          - efficientnet_v2_s
          - facemap_3dmm
          - inception_v3
          - mediapipe_face_landmarks
          - mediapipe_gesture_mlp
          - mediapipe_hand_landmarks_256
          - mediapipe_palm_detector
          - mediapipe_pose_detector
          - mediapipe_pose_landmarks
          - mnasnet05
          - mobilenet_v2
          - mobilenet_v3_large
          - mobilenet_v3_small
          - regnet
          - regnet_y_800mf
          - resnet101
          - resnet50
          - shufflenet_v2
          - squeezenet1_1
          - vit
          held_out_models:
          - convnext_base
          - convnext_tiny
          - efficientnet_b0
          - efficientnet_b4
          - googlenet
          - mediapipe_hand_landmarks
          - resnet18
          - resnext101
          - resnext50
          - wideresnet50
          not_identified:
          - fp16/data_movement
          - fp16/depthwise_conv
          - fp16/elementwise
          - fp16/reduction
          uncertainty:
            terms:
            - call fp16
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
            - 1.71
            - 1.11
            - 0.275
            - 0.231
            - 0.225
            - 0.18
            - 0.123
            - 0.477
            - 0.224
            - 0.178
            - 0.178
            - 0.178
            - 0.167
            - 0.178
            - 0.126
            - 0.191
            - 0.182
            - 0.209
            x95:
            - 28.7
            - 8.72
            - 1.71
            - 1.57
            - 1.56
            - 1.42
            - 1.27
            - 2.54
            - 1.55
            - 1.42
            - 1.42
            - 1.42
            - 1.39
            - 1.42
            - 1.28
            - 1.45
            - 1.43
            - 1.5
            correlation:
            - - 1.0
              - 0.0
              - -0.765
              - -0.0
              - 0.007
              - 0.005
              - 0.034
              - -0.0
              - 0.004
              - -0.002
              - -0.002
              - -0.002
              - 0.002
              - -0.002
              - 0.099
              - -0.0
              - -0.056
              - -0.0
            - - 0.0
              - 1.0
              - 0.0
              - -0.743
              - 0.011
              - 0.01
              - -0.0
              - 0.02
              - 0.021
              - 0.006
              - 0.006
              - 0.006
              - 0.026
              - 0.006
              - -0.001
              - 0.084
              - -0.0
              - -0.166
            - - -0.765
              - 0.0
              - 1.0
              - -0.0
              - -0.001
              - 0.003
              - -0.088
              - 0.0
              - -0.001
              - -0.0
              - -0.0
              - -0.0
              - 0.001
              - -0.0
              - -0.242
              - -0.0
              - -0.021
              - 0.0
            - - -0.0
              - -0.743
              - -0.0
              - 1.0
              - -0.003
              - -0.007
              - 0.0
              - -0.252
              - -0.007
              - -0.003
              - -0.003
              - -0.003
              - -0.016
              - -0.003
              - 0.001
              - -0.246
              - -0.0
              - 0.122
            - - 0.007
              - 0.011
              - -0.001
              - -0.003
              - 1.0
              - 0.075
              - 0.001
              - -0.01
              - 0.621
              - -0.127
              - -0.127
              - -0.127
              - -0.057
              - -0.127
              - -0.008
              - -0.009
              - -0.047
              - -0.047
            - - 0.005
              - 0.01
              - 0.003
              - -0.007
              - 0.075
              - 1.0
              - -0.004
              - 0.013
              - -0.069
              - -0.158
              - -0.158
              - -0.158
              - 0.462
              - -0.158
              - -0.083
              - -0.054
              - 0.028
              - 0.017
            - - 0.034
              - -0.0
              - -0.088
              - 0.0
              - 0.001
              - -0.004
              - 1.0
              - -0.0
              - 0.001
              - 0.001
              - 0.001
              - 0.001
              - -0.002
              - 0.001
              - -0.111
              - 0.0
              - -0.412
              - -0.0
            - - -0.0
              - 0.02
              - 0.0
              - -0.252
              - -0.01
              - 0.013
              - -0.0
              - 1.0
              - -0.012
              - 0.001
              - 0.001
              - 0.001
              - 0.025
              - 0.001
              - -0.001
              - -0.241
              - 0.001
              - -0.395
            - - 0.004
              - 0.021
              - -0.001
              - -0.007
              - 0.621
              - -0.069
              - 0.001
              - -0.012
              - 1.0
              - 0.125
              - 0.125
              - 0.125
              - 0.063
              - 0.125
              - 0.005
              - -0.034
              - -0.033
              - -0.072
            - - -0.002
              - 0.006
              - -0.0
              - -0.003
              - -0.127
              - -0.158
              - 0.001
              - 0.001
              - 0.125
              - 1.0
              - 0.276
              - 0.276
              - 0.129
              - 0.276
              - 0.013
              - -0.02
              - 0.001
              - -0.006
            - - -0.002
              - 0.006
              - -0.0
              - -0.003
              - -0.127
              - -0.158
              - 0.001
              - 0.001
              - 0.125
              - 0.276
              - 1.0
              - 0.276
              - 0.129
              - 0.276
              - 0.013
              - -0.02
              - 0.001
              - -0.006
            - - -0.002
              - 0.006
              - -0.0
              - -0.003
              - -0.127
              - -0.158
              - 0.001
              - 0.001
              - 0.125
              - 0.276
              - 0.276
              - 1.0
              - 0.13
              - 0.276
              - 0.013
              - -0.021
              - 0.001
              - -0.007
            - - 0.002
              - 0.026
              - 0.001
              - -0.016
              - -0.057
              - 0.462
              - -0.002
              - 0.025
              - 0.063
              - 0.129
              - 0.129
              - 0.13
              - 1.0
              - 0.129
              - -0.038
              - -0.124
              - 0.018
              - 0.02
            - - -0.002
              - 0.006
              - -0.0
              - -0.003
              - -0.127
              - -0.158
              - 0.001
              - 0.001
              - 0.125
              - 0.276
              - 0.276
              - 0.276
              - 0.129
              - 1.0
              - 0.013
              - -0.02
              - 0.001
              - -0.006
            - - 0.099
              - -0.001
              - -0.242
              - 0.001
              - -0.008
              - -0.083
              - -0.111
              - -0.001
              - 0.005
              - 0.013
              - 0.013
              - 0.013
              - -0.038
              - 0.013
              - 1.0
              - 0.005
              - -0.296
              - -0.001
            - - -0.0
              - 0.084
              - -0.0
              - -0.246
              - -0.009
              - -0.054
              - 0.0
              - -0.241
              - -0.034
              - -0.02
              - -0.02
              - -0.021
              - -0.124
              - -0.02
              - 0.005
              - 1.0
              - -0.001
              - -0.161
            - - -0.056
              - -0.0
              - -0.021
              - -0.0
              - -0.047
              - 0.028
              - -0.412
              - 0.001
              - -0.033
              - 0.001
              - 0.001
              - 0.001
              - 0.018
              - 0.001
              - -0.296
              - -0.001
              - 1.0
              - 0.003
            - - -0.0
              - -0.166
              - 0.0
              - 0.122
              - -0.047
              - 0.017
              - -0.0
              - -0.395
              - -0.072
              - -0.006
              - -0.006
              - -0.007
              - 0.02
              - -0.006
              - -0.001
              - -0.161
              - 0.003
              - 1.0
          train_error:
            n: 38
            median_abs_error_pct: 8.692
            max_abs_error_pct: 69.84
            worst_factor: 2.402
            within_1_5x: 34
            within_25pct: 31
            band_low: 0.5888
            band_high: 2.402
          held_out_error:
            n: 16
            median_abs_error_pct: 11.35
            max_abs_error_pct: 32.65
            worst_factor: 1.485
            within_1_5x: 16
            within_25pct: 15
            band_low: 0.8671
            band_high: 1.485
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.062
            measured_ms: 2.478
            error_pct: -16.8
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5393
            measured_ms: 0.609
            error_pct: -11.4
          - model: resnext50
            precision: fp16
            runtime: tflite
            predicted_ms: 3.6
            measured_ms: 4.056
            error_pct: -11.2
          - model: resnext50
            precision: int8
            runtime: tflite
            predicted_ms: 1.093
            measured_ms: 1.276
            error_pct: -14.3
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 9.366
            measured_ms: 9.84
            error_pct: -4.8
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 2.929
            measured_ms: 3.873
            error_pct: -24.4
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 6.991
            measured_ms: 8.173
            error_pct: -14.5
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.143
            measured_ms: 2.398
            error_pct: -10.6
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 3.333
            measured_ms: 3.616
            error_pct: -7.8
          - model: efficientnet_b4
            precision: fp16
            runtime: tflite
            predicted_ms: 7.138
            measured_ms: 7.901
            error_pct: -9.7
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.734
            measured_ms: 1.766
            error_pct: -1.8
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4913
            measured_ms: 0.426
            error_pct: 15.3
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 8.523
            measured_ms: 8.877
            error_pct: -4.0
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 19.98
            measured_ms: 19.73
            error_pct: 1.3
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 0.6694
            measured_ms: 0.994
            error_pct: -32.7
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.3405
            measured_ms: 0.403
            error_pct: -15.5
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.240, critical_path
            0.220); fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        fusion:
          value: residual
          provenance: measured
          source: 'leave-one-family-out over the QCS8450 qnn_dlc rows of device_profiles/measurements/aihub_v0.46.1.csv (fit
            --cv): MediaPipe''s BlazeBlock networks, an Add and a ReLU after every block, fit only when those are not charged
            as passes over memory of their own (docs/device-profiles.md, Predicted against measured)'
        input_ns_per_byte:
          fp16:
            value: 1.598
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 69%
          int8:
            value: 0.2105
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 35%
    input_ns_per_byte:
      fp16:
        value: 1.598
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 69%
      int8:
        value: 0.3499
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 45%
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
