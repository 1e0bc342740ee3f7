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
        value: 0.5963
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 8%
      depthwise_conv:
        value: 0.01617
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 65%
      matmul:
        value: 0.1573
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 80%
      grid_sample:
        value: 0.02
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
          fp16, int8, devices QCS8450 (Proxy))
      elementwise:
        value: 0.2435
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 elementwise not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
      reduction:
        value: 0.1641
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 reduction not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
      data_movement:
        value: 0.2461
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
    dispatch_overhead_us:
      value: 1.927
      provenance: measured
      source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 46%
    inference_overhead_us:
      value: 53.4
      provenance: measured
      source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 47%
    precision_overheads:
      int8:
        dispatch_overhead_us:
          value: 1.928
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 50%
    precision_efficiency:
      int8:
        conv:
          value: 0.8625
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 8%
        data_movement:
          value: 0.3587
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        depthwise_conv:
          value: 0.02629
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 44%
        elementwise:
          value: 0.355
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        grid_sample:
          value: 0.02
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions
            fp16, int8, devices QCS8450 (Proxy))
        matmul:
          value: 0.2303
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        reduction:
          value: 0.2391
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.377
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 44%
      int8:
        value: 1.341
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 53%
    weight_memory_efficiency:
      fp16:
        value: 0.464
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 78%
      int8:
        value: 0.913
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 50%
    latency_error_band:
      low:
        value: 0.703
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          12.1 %, worst x1.42; at least +-10%'
      high:
        value: 1.32
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          12.1 %, worst x1.42; at least +-10%'
    fit:
      date: '2026-12-25'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.2192, ''sequential 0.0001'': 0.2173, ''sequential 0.001'': 0.2034,
        ''sequential 0.01'': 0.1817, ''critical_path 1e-05'': 0.1741, ''critical_path 0.0001'': 0.1683, ''critical_path 0.001'':
        0.1599, ''critical_path 0.01'': 0.1324}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
      - fp16/elementwise
      - fp16/reduction
      uncertainty:
        terms:
        - call
        - dispatch fp16
        - dispatch int8
        - fp16/conv
        - fp16/depthwise_conv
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
        - 0.262
        - 0.193
        - 0.176
        - 0.176
        - 0.137
        - 0.124
        - 0.0945
        - 0.228
        - 0.176
        - 0.14
        - 0.147
        - 0.14
        - 0.159
        - 0.14
        - 0.167
        - 0.175
        - 0.11
        - 0.147
        x95:
        - 1.67
        - 1.46
        - 1.41
        - 1.41
        - 1.31
        - 1.28
        - 1.2
        - 1.56
        - 1.41
        - 1.31
        - 1.33
        - 1.31
        - 1.36
        - 1.31
        - 1.39
        - 1.41
        - 1.24
        - 1.33
        correlation:
        - - 1.0
          - -0.344
          - -0.598
          - 0.015
          - -0.034
          - 0.002
          - -0.006
          - 0.054
          - 0.015
          - 0.0
          - -0.029
          - 0.0
          - 0.002
          - 0.0
          - 0.017
          - 0.033
          - -0.11
          - -0.166
        - - -0.344
          - 1.0
          - 0.211
          - -0.005
          - -0.115
          - -0.004
          - -0.124
          - -0.025
          - 0.007
          - 0.015
          - -0.053
          - 0.015
          - 0.012
          - 0.015
          - -0.19
          - -0.002
          - -0.077
          - 0.053
        - - -0.598
          - 0.211
          - 1.0
          - 0.003
          - -0.024
          - 0.002
          - 0.001
          - -0.244
          - -0.007
          - -0.014
          - -0.071
          - -0.014
          - -0.011
          - -0.014
          - 0.004
          - -0.183
          - 0.063
          - 0.012
        - - 0.015
          - -0.005
          - 0.003
          - 1.0
          - 0.074
          - 0.048
          - -0.007
          - -0.018
          - 0.621
          - -0.134
          - -0.067
          - -0.134
          - -0.091
          - -0.134
          - -0.039
          - 0.004
          - -0.056
          - -0.035
        - - -0.034
          - -0.115
          - -0.024
          - 0.074
          - 1.0
          - 0.078
          - 0.068
          - 0.043
          - -0.054
          - -0.137
          - 0.488
          - -0.137
          - -0.076
          - -0.137
          - -0.345
          - -0.078
          - 0.05
          - 0.032
        - - 0.002
          - -0.004
          - 0.002
          - 0.048
          - 0.078
          - 1.0
          - -0.0
          - -0.002
          - -0.044
          - -0.1
          - -0.037
          - -0.1
          - 0.483
          - -0.1
          - -0.104
          - 0.007
          - 0.035
          - -0.0
        - - -0.006
          - -0.124
          - 0.001
          - -0.007
          - 0.068
          - -0.0
          - 1.0
          - 0.003
          - -0.011
          - -0.007
          - 0.035
          - -0.007
          - -0.007
          - -0.007
          - -0.183
          - -0.006
          - -0.301
          - 0.003
        - - 0.054
          - -0.025
          - -0.244
          - -0.018
          - 0.043
          - -0.002
          - 0.003
          - 1.0
          - -0.013
          - 0.012
          - 0.085
          - 0.011
          - 0.009
          - 0.012
          - -0.014
          - -0.376
          - -0.003
          - -0.184
        - - 0.015
          - 0.007
          - -0.007
          - 0.621
          - -0.054
          - -0.044
          - -0.011
          - -0.013
          - 1.0
          - 0.133
          - 0.081
          - 0.133
          - 0.091
          - 0.133
          - 0.015
          - -0.024
          - -0.043
          - -0.046
        - - 0.0
          - 0.015
          - -0.014
          - -0.134
          - -0.137
          - -0.1
          - -0.007
          - 0.012
          - 0.133
          - 1.0
          - 0.163
          - 0.291
          - 0.199
          - 0.291
          - 0.055
          - -0.028
          - -0.002
          - 0.001
        - - -0.029
          - -0.053
          - -0.071
          - -0.067
          - 0.488
          - -0.037
          - 0.035
          - 0.085
          - 0.081
          - 0.163
          - 1.0
          - 0.162
          - 0.122
          - 0.163
          - -0.161
          - -0.161
          - 0.029
          - 0.049
        - - 0.0
          - 0.015
          - -0.014
          - -0.134
          - -0.137
          - -0.1
          - -0.007
          - 0.011
          - 0.133
          - 0.291
          - 0.162
          - 1.0
          - 0.199
          - 0.291
          - 0.055
          - -0.028
          - -0.002
          - 0.001
        - - 0.002
          - 0.012
          - -0.011
          - -0.091
          - -0.076
          - 0.483
          - -0.007
          - 0.009
          - 0.091
          - 0.199
          - 0.122
          - 0.199
          - 1.0
          - 0.199
          - -0.011
          - -0.021
          - 0.018
          - 0.001
        - - 0.0
          - 0.015
          - -0.014
          - -0.134
          - -0.137
          - -0.1
          - -0.007
          - 0.012
          - 0.133
          - 0.291
          - 0.163
          - 0.291
          - 0.199
          - 1.0
          - 0.055
          - -0.028
          - -0.002
          - 0.001
        - - 0.017
          - -0.19
          - 0.004
          - -0.039
          - -0.345
          - -0.104
          - -0.183
          - -0.014
          - 0.015
          - 0.055
          - -0.161
          - 0.055
          - -0.011
          - 0.055
          - 1.0
          - 0.026
          - -0.306
          - -0.011
        - - 0.033
          - -0.002
          - -0.183
          - 0.004
          - -0.078
          - 0.007
          - -0.006
          - -0.376
          - -0.024
          - -0.028
          - -0.161
          - -0.028
          - -0.021
          - -0.028
          - 0.026
          - 1.0
          - -0.007
          - -0.256
        - - -0.11
          - -0.077
          - 0.063
          - -0.056
          - 0.05
          - 0.035
          - -0.301
          - -0.003
          - -0.043
          - -0.002
          - 0.029
          - -0.002
          - 0.018
          - -0.002
          - -0.306
          - -0.007
          - 1.0
          - 0.021
        - - -0.166
          - 0.053
          - 0.012
          - -0.035
          - 0.032
          - -0.0
          - 0.003
          - -0.184
          - -0.046
          - 0.001
          - 0.049
          - 0.001
          - 0.001
          - 0.001
          - -0.011
          - -0.256
          - 0.021
          - 1.0
      priors:
        call: 16.92
        dispatch fp16: 1.943
        dispatch int8: 2.001
        fp16/conv: 0.6189
        fp16/data_movement: 0.2568
        fp16/depthwise_conv: 0.01617
        fp16/elementwise: 0.2541
        fp16/grid_sample: 0.02
        fp16/matmul: 0.1679
        fp16/reduction: 0.1712
        input fp16: 1.558
        input int8: 0.3522
        int8/conv: 0.8282
        int8/data_movement: 0.3469
        int8/depthwise_conv: 0.02874
        int8/elementwise: 0.3433
        int8/grid_sample: 0.02
        int8/matmul: 0.2257
        int8/reduction: 0.2312
        memory fp16: 1.481
        memory int8: 1.359
        weights fp16: 0.496
        weights int8: 1.05
      train_error:
        n: 37
        median_abs_error_pct: 6.707
        max_abs_error_pct: 58.64
        worst_factor: 1.586
        within_1_5x: 35
        within_25pct: 33
        band_low: 0.6304
        band_high: 1.511
      held_out_error:
        n: 16
        median_abs_error_pct: 12.13
        max_abs_error_pct: 42.32
        worst_factor: 1.423
        within_1_5x: 16
        within_25pct: 15
        band_low: 0.7026
        band_high: 1.324
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.238
        measured_ms: 2.432
        error_pct: -8.0
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6446
        measured_ms: 0.743
        error_pct: -13.2
      - model: resnext50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.849
        measured_ms: 3.963
        error_pct: -2.9
      - model: resnext50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 1.283
        measured_ms: 1.442
        error_pct: -11.0
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 10.4
        measured_ms: 9.874
        error_pct: 5.3
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.289
        measured_ms: 3.877
        error_pct: -15.2
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.907
        measured_ms: 9.191
        error_pct: -14.0
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.348
        measured_ms: 2.537
        error_pct: -7.5
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.751
        measured_ms: 3.601
        error_pct: -23.6
      - model: efficientnet_b4
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 5.894
        measured_ms: 7.805
        error_pct: -24.5
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.725
        measured_ms: 1.766
        error_pct: -2.3
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5906
        measured_ms: 0.415
        error_pct: 42.3
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.945
        measured_ms: 9.628
        error_pct: -17.5
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 20.39
        measured_ms: 20.603
        error_pct: -1.0
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 0.7853
        measured_ms: 0.966
        error_pct: -18.7
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.3677
        measured_ms: 0.398
        error_pct: -7.6
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.182, critical_path
        0.132); fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit'
    fusion:
      value:
      - residual
      - depthwise_pointwise
      - elementwise
      - concat
      - input_scale
      provenance: measured
      source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv): MediaPipe''s
        BlazeBlock networks fit only when a block''s residual Add and ReLU, and the tensor between its depthwise and pointwise
        convolutions, are not charged as passes over memory of their own; the gesture classifier only when its SiLU (Sigmoid,
        Mul) runs as one kernel; DenseNet only when a float Concat moves nothing; FaceMap 3DMM only when the scale of its
        image folds into its first convolution (docs/device-profiles.md, Predicted against measured)'
    call:
      value: shared
      provenance: measured
      source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv): one
        per-call time for fp16 and int8 graphs (the runtime hands the NPU a graph the same way at either precision); with
        one per precision only the few small graphs set each, and the gesture classifier''s with its family out came out at
        x1.6 (docs/device-profiles.md)'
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
            value: 0.6631
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 6%
          depthwise_conv:
            value: 0.01821
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 61%
          matmul:
            value: 0.2123
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 71%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.3058
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 elementwise not identified
              by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          reduction:
            value: 0.2059
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 reduction not identified
              by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          data_movement:
            value: 0.3088
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not
              identified by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16,
              int8, devices QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.07
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 54%
        inference_overhead_us:
          value: 38.78
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 36%
        precision_overheads:
          int8:
            dispatch_overhead_us:
              value: 2.299
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 61%
        precision_efficiency:
          int8:
            conv:
              value: 0.7267
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 12%
            data_movement:
              value: 0.3403
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            depthwise_conv:
              value: 0.02304
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 51%
            elementwise:
              value: 0.337
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
                x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            grid_sample:
              value: 0.02
              provenance: estimate
              source: the prior (no measurement exercised it); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite,
                precisions fp16, int8, devices QCS8450 (Proxy))
            matmul:
              value: 0.2192
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 77%
            reduction:
              value: 0.2269
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.28
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 46%
          int8:
            value: 1.653
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 46%
        weight_memory_efficiency:
          fp16:
            value: 0.4888
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 78%
          int8:
            value: 0.8453
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 54%
        latency_error_band:
          low:
            value: 0.868
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 10.7 %, worst x1.34; at least +-10%'
          high:
            value: 1.34
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 10.7 %, worst x1.34; at least +-10%'
        fit:
          date: '2026-12-25'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.2763, ''sequential 0.0001'': 0.2701, ''sequential
            0.001'': 0.2419, ''sequential 0.01'': 0.1907, ''critical_path 1e-05'': 0.2483, ''critical_path 0.0001'': 0.2385,
            ''critical_path 0.001'': 0.2049, ''critical_path 0.01'': 0.159}), tie weight 1.0; parameters under 2% of every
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
          - fp16/elementwise
          - fp16/reduction
          uncertainty:
            terms:
            - call
            - dispatch fp16
            - dispatch int8
            - fp16/conv
            - fp16/depthwise_conv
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
            - 0.373
            - 0.2
            - 0.172
            - 0.191
            - 0.154
            - 0.14
            - 0.101
            - 0.464
            - 0.19
            - 0.151
            - 0.156
            - 0.151
            - 0.152
            - 0.151
            - 0.171
            - 0.204
            - 0.122
            - 0.15
            x95:
            - 2.08
            - 1.48
            - 1.4
            - 1.45
            - 1.35
            - 1.32
            - 1.22
            - 2.48
            - 1.45
            - 1.35
            - 1.36
            - 1.35
            - 1.35
            - 1.35
            - 1.4
            - 1.49
            - 1.27
            - 1.34
            correlation:
            - - 1.0
              - -0.528
              - -0.613
              - 0.013
              - -0.004
              - 0.003
              - 0.034
              - 0.13
              - 0.013
              - -0.0
              - -0.007
              - -0.0
              - 0.006
              - -0.0
              - 0.066
              - 0.052
              - -0.105
              - -0.163
            - - -0.528
              - 1.0
              - 0.329
              - -0.005
              - -0.094
              - 0.001
              - -0.106
              - -0.072
              - 0.003
              - 0.011
              - -0.045
              - 0.011
              - 0.008
              - 0.011
              - -0.204
              - -0.022
              - -0.061
              - 0.083
            - - -0.613
              - 0.329
              - 1.0
              - 0.007
              - -0.048
              - -0.0
              - -0.024
              - -0.361
              - -0.002
              - -0.013
              - -0.095
              - -0.014
              - -0.016
              - -0.013
              - -0.024
              - -0.166
              - 0.061
              - 0.01
            - - 0.013
              - -0.005
              - 0.007
              - 1.0
              - 0.078
              - 0.066
              - -0.003
              - -0.018
              - 0.619
              - -0.13
              - -0.059
              - -0.13
              - -0.073
              - -0.13
              - -0.044
              - -0.004
              - -0.041
              - -0.044
            - - -0.004
              - -0.094
              - -0.048
              - 0.078
              - 1.0
              - 0.112
              - 0.067
              - 0.031
              - -0.056
              - -0.144
              - 0.491
              - -0.145
              - -0.056
              - -0.144
              - -0.34
              - -0.055
              - 0.056
              - 0.023
            - - 0.003
              - 0.001
              - -0.0
              - 0.066
              - 0.112
              - 1.0
              - 0.007
              - 0.003
              - -0.059
              - -0.135
              - -0.042
              - -0.135
              - 0.452
              - -0.135
              - -0.147
              - -0.014
              - 0.05
              - 0.009
            - - 0.034
              - -0.106
              - -0.024
              - -0.003
              - 0.067
              - 0.007
              - 1.0
              - 0.007
              - -0.009
              - -0.009
              - 0.033
              - -0.009
              - -0.003
              - -0.009
              - -0.197
              - -0.002
              - -0.293
              - -0.004
            - - 0.13
              - -0.072
              - -0.361
              - -0.018
              - 0.031
              - 0.003
              - 0.007
              - 1.0
              - -0.018
              - 0.007
              - 0.059
              - 0.006
              - 0.014
              - 0.007
              - -0.002
              - -0.299
              - -0.011
              - -0.223
            - - 0.013
              - 0.003
              - -0.002
              - 0.619
              - -0.056
              - -0.059
              - -0.009
              - -0.018
              - 1.0
              - 0.128
              - 0.076
              - 0.128
              - 0.076
              - 0.128
              - 0.018
              - -0.036
              - -0.036
              - -0.06
            - - -0.0
              - 0.011
              - -0.013
              - -0.13
              - -0.144
              - -0.135
              - -0.009
              - 0.007
              - 0.128
              - 1.0
              - 0.146
              - 0.281
              - 0.162
              - 0.281
              - 0.064
              - -0.028
              - -0.008
              - 0.001
            - - -0.007
              - -0.045
              - -0.095
              - -0.059
              - 0.491
              - -0.042
              - 0.033
              - 0.059
              - 0.076
              - 0.146
              - 1.0
              - 0.145
              - 0.105
              - 0.146
              - -0.155
              - -0.128
              - 0.028
              - 0.039
            - - -0.0
              - 0.011
              - -0.014
              - -0.13
              - -0.145
              - -0.135
              - -0.009
              - 0.006
              - 0.128
              - 0.281
              - 0.145
              - 1.0
              - 0.161
              - 0.281
              - 0.064
              - -0.029
              - -0.008
              - -0.0
            - - 0.006
              - 0.008
              - -0.016
              - -0.073
              - -0.056
              - 0.452
              - -0.003
              - 0.014
              - 0.076
              - 0.162
              - 0.105
              - 0.161
              - 1.0
              - 0.162
              - -0.03
              - -0.06
              - 0.021
              - 0.015
            - - -0.0
              - 0.011
              - -0.013
              - -0.13
              - -0.144
              - -0.135
              - -0.009
              - 0.007
              - 0.128
              - 0.281
              - 0.146
              - 0.281
              - 0.162
              - 1.0
              - 0.064
              - -0.028
              - -0.008
              - 0.001
            - - 0.066
              - -0.204
              - -0.024
              - -0.044
              - -0.34
              - -0.147
              - -0.197
              - -0.002
              - 0.018
              - 0.064
              - -0.155
              - 0.064
              - -0.03
              - 0.064
              - 1.0
              - 0.023
              - -0.317
              - -0.019
            - - 0.052
              - -0.022
              - -0.166
              - -0.004
              - -0.055
              - -0.014
              - -0.002
              - -0.299
              - -0.036
              - -0.028
              - -0.128
              - -0.029
              - -0.06
              - -0.028
              - 0.023
              - 1.0
              - -0.009
              - -0.247
            - - -0.105
              - -0.061
              - 0.061
              - -0.041
              - 0.056
              - 0.05
              - -0.293
              - -0.011
              - -0.036
              - -0.008
              - 0.028
              - -0.008
              - 0.021
              - -0.008
              - -0.317
              - -0.009
              - 1.0
              - 0.021
            - - -0.163
              - 0.083
              - 0.01
              - -0.044
              - 0.023
              - 0.009
              - -0.004
              - -0.223
              - -0.06
              - 0.001
              - 0.039
              - -0.0
              - 0.015
              - 0.001
              - -0.019
              - -0.247
              - 0.021
              - 1.0
          priors:
            call: 14.34
            dispatch fp16: 2.024
            dispatch int8: 2.238
            fp16/conv: 0.6847
            fp16/data_movement: 0.3129
            fp16/depthwise_conv: 0.01797
            fp16/elementwise: 0.31
            fp16/grid_sample: 0.02
            fp16/matmul: 0.221
            fp16/reduction: 0.2087
            input fp16: 1.561
            input int8: 0.212
            int8/conv: 0.7223
            int8/data_movement: 0.3327
            int8/depthwise_conv: 0.02661
            int8/elementwise: 0.3296
            int8/grid_sample: 0.02
            int8/matmul: 0.2215
            int8/reduction: 0.2218
            memory fp16: 1.474
            memory int8: 1.623
            weights fp16: 0.4929
            weights int8: 0.9351
          train_error:
            n: 38
            median_abs_error_pct: 8.695
            max_abs_error_pct: 56.15
            worst_factor: 1.61
            within_1_5x: 36
            within_25pct: 32
            band_low: 0.6404
            band_high: 1.61
          held_out_error:
            n: 16
            median_abs_error_pct: 10.72
            max_abs_error_pct: 25.25
            worst_factor: 1.338
            within_1_5x: 16
            within_25pct: 15
            band_low: 0.8683
            band_high: 1.338
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.186
            measured_ms: 2.478
            error_pct: -11.8
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5656
            measured_ms: 0.609
            error_pct: -7.1
          - model: resnext50
            precision: fp16
            runtime: tflite
            predicted_ms: 3.828
            measured_ms: 4.056
            error_pct: -5.6
          - model: resnext50
            precision: int8
            runtime: tflite
            predicted_ms: 1.153
            measured_ms: 1.276
            error_pct: -9.7
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 10.16
            measured_ms: 9.84
            error_pct: 3.3
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 3.211
            measured_ms: 3.873
            error_pct: -17.1
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 7.627
            measured_ms: 8.173
            error_pct: -6.7
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.348
            measured_ms: 2.398
            error_pct: -2.1
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 2.78
            measured_ms: 3.616
            error_pct: -23.1
          - model: efficientnet_b4
            precision: fp16
            runtime: tflite
            predicted_ms: 5.906
            measured_ms: 7.901
            error_pct: -25.3
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.711
            measured_ms: 1.766
            error_pct: -3.1
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4906
            measured_ms: 0.426
            error_pct: 15.2
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 7.124
            measured_ms: 8.877
            error_pct: -19.7
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 17.27
            measured_ms: 19.73
            error_pct: -12.5
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 0.75
            measured_ms: 0.994
            error_pct: -24.5
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.3702
            measured_ms: 0.403
            error_pct: -8.1
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.191, critical_path
            0.159); fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        fusion:
          value:
          - residual
          - depthwise_pointwise
          - elementwise
          - concat
          - input_scale
          provenance: measured
          source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv):
            MediaPipe''s BlazeBlock networks fit only when a block''s residual Add and ReLU, and the tensor between its depthwise
            and pointwise convolutions, are not charged as passes over memory of their own; the gesture classifier only when
            its SiLU (Sigmoid, Mul) runs as one kernel; DenseNet only when a float Concat moves nothing; FaceMap 3DMM only
            when the scale of its image folds into its first convolution (docs/device-profiles.md, Predicted against measured)'
        call:
          value: shared
          provenance: measured
          source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv):
            one per-call time for fp16 and int8 graphs (the runtime hands the NPU a graph the same way at either precision);
            with one per precision only the few small graphs set each, and the gesture classifier''s with its family out came
            out at x1.6 (docs/device-profiles.md)'
        input_ns_per_byte:
          fp16:
            value: 1.597
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 73%
          int8:
            value: 0.1806
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 31%
    input_ns_per_byte:
      fp16:
        value: 1.568
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 73%
      int8:
        value: 0.3352
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 43%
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
