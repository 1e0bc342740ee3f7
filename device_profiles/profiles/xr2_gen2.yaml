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
        value: 0.5928
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 9%
      depthwise_conv:
        value: 0.01609
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 65%
      matmul:
        value: 0.1575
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
        value: 0.2462
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
    dispatch_overhead_us:
      value: 1.928
      provenance: measured
      source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 50%
    inference_overhead_us:
      value: 43.6
      provenance: measured
      source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 41%
    precision_overheads:
      int8:
        dispatch_overhead_us:
          value: 2.05
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 56%
    precision_efficiency:
      int8:
        conv:
          value: 0.8569
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 6%
        data_movement:
          value: 0.3588
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        depthwise_conv:
          value: 0.02621
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 43%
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
          value: 0.2306
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        reduction:
          value: 0.2392
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.345
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 45%
      int8:
        value: 1.272
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 54%
    weight_memory_efficiency:
      fp16:
        value: 0.473
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 59%
      int8:
        value: 1.015
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 43%
    latency_error_band:
      low:
        value: 0.716
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          14.0 %, worst x1.40; at least +-10%'
      high:
        value: 1.32
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          14.0 %, worst x1.40; at least +-10%'
    fit:
      date: '2026-12-25'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.2377, ''sequential 0.0001'': 0.2262, ''sequential 0.001'': 0.207,
        ''sequential 0.01'': 0.1724, ''critical_path 1e-05'': 0.2177, ''critical_path 0.0001'': 0.2026, ''critical_path 0.001'':
        0.1813, ''critical_path 0.01'': 0.1451}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
        - 0.323
        - 0.204
        - 0.181
        - 0.191
        - 0.148
        - 0.135
        - 0.105
        - 0.251
        - 0.192
        - 0.152
        - 0.16
        - 0.152
        - 0.172
        - 0.152
        - 0.181
        - 0.183
        - 0.146
        - 0.181
        x95:
        - 1.88
        - 1.49
        - 1.43
        - 1.45
        - 1.34
        - 1.3
        - 1.23
        - 1.64
        - 1.46
        - 1.35
        - 1.37
        - 1.35
        - 1.4
        - 1.35
        - 1.43
        - 1.43
        - 1.33
        - 1.42
        correlation:
        - - 1.0
          - -0.488
          - -0.585
          - 0.01
          - -0.009
          - 0.003
          - 0.003
          - -0.015
          - 0.007
          - -0.003
          - -0.016
          - -0.003
          - -0.001
          - -0.003
          - 0.049
          - 0.055
          - -0.048
          - -0.068
        - - -0.488
          - 1.0
          - 0.29
          - -0.003
          - -0.1
          - -0.004
          - -0.099
          - 0.003
          - 0.007
          - 0.014
          - -0.045
          - 0.014
          - 0.01
          - 0.014
          - -0.168
          - -0.019
          - -0.074
          - 0.031
        - - -0.585
          - 0.29
          - 1.0
          - 0.004
          - -0.038
          - 0.001
          - -0.004
          - -0.224
          - -0.005
          - -0.012
          - -0.077
          - -0.012
          - -0.01
          - -0.012
          - -0.014
          - -0.214
          - 0.025
          - 0.017
        - - 0.01
          - -0.003
          - 0.004
          - 1.0
          - 0.075
          - 0.047
          - 0.005
          - -0.01
          - 0.622
          - -0.133
          - -0.066
          - -0.133
          - -0.091
          - -0.133
          - -0.033
          - -0.0
          - -0.069
          - -0.03
        - - -0.009
          - -0.1
          - -0.038
          - 0.075
          - 1.0
          - 0.079
          - 0.064
          - 0.044
          - -0.052
          - -0.136
          - 0.489
          - -0.136
          - -0.075
          - -0.136
          - -0.352
          - -0.076
          - 0.039
          - 0.02
        - - 0.003
          - -0.004
          - 0.001
          - 0.047
          - 0.079
          - 1.0
          - -0.004
          - -0.003
          - -0.045
          - -0.1
          - -0.037
          - -0.1
          - 0.484
          - -0.1
          - -0.107
          - 0.007
          - 0.04
          - 0.001
        - - 0.003
          - -0.099
          - -0.004
          - 0.005
          - 0.064
          - -0.004
          - 1.0
          - 0.003
          - -0.002
          - -0.008
          - 0.032
          - -0.008
          - -0.009
          - -0.008
          - -0.142
          - -0.005
          - -0.392
          - 0.001
        - - -0.015
          - 0.003
          - -0.224
          - -0.01
          - 0.044
          - -0.003
          - 0.003
          - 1.0
          - 0.001
          - 0.014
          - 0.089
          - 0.013
          - 0.01
          - 0.014
          - -0.016
          - -0.348
          - 0.003
          - -0.296
        - - 0.007
          - 0.007
          - -0.005
          - 0.622
          - -0.052
          - -0.045
          - -0.002
          - 0.001
          - 1.0
          - 0.133
          - 0.084
          - 0.133
          - 0.091
          - 0.133
          - 0.019
          - -0.031
          - -0.05
          - -0.042
        - - -0.003
          - 0.014
          - -0.012
          - -0.133
          - -0.136
          - -0.1
          - -0.008
          - 0.014
          - 0.133
          - 1.0
          - 0.164
          - 0.291
          - 0.199
          - 0.291
          - 0.055
          - -0.029
          - 0.0
          - -0.0
        - - -0.016
          - -0.045
          - -0.077
          - -0.066
          - 0.489
          - -0.037
          - 0.032
          - 0.089
          - 0.084
          - 0.164
          - 1.0
          - 0.163
          - 0.123
          - 0.164
          - -0.166
          - -0.16
          - 0.024
          - 0.033
        - - -0.003
          - 0.014
          - -0.012
          - -0.133
          - -0.136
          - -0.1
          - -0.008
          - 0.013
          - 0.133
          - 0.291
          - 0.163
          - 1.0
          - 0.199
          - 0.291
          - 0.055
          - -0.029
          - 0.0
          - -0.0
        - - -0.001
          - 0.01
          - -0.01
          - -0.091
          - -0.075
          - 0.484
          - -0.009
          - 0.01
          - 0.091
          - 0.199
          - 0.123
          - 0.199
          - 1.0
          - 0.199
          - -0.013
          - -0.021
          - 0.023
          - 0.0
        - - -0.003
          - 0.014
          - -0.012
          - -0.133
          - -0.136
          - -0.1
          - -0.008
          - 0.014
          - 0.133
          - 0.291
          - 0.164
          - 0.291
          - 0.199
          - 1.0
          - 0.055
          - -0.029
          - 0.0
          - -0.0
        - - 0.049
          - -0.168
          - -0.014
          - -0.033
          - -0.352
          - -0.107
          - -0.142
          - -0.016
          - 0.019
          - 0.055
          - -0.166
          - 0.055
          - -0.013
          - 0.055
          - 1.0
          - 0.028
          - -0.344
          - -0.01
        - - 0.055
          - -0.019
          - -0.214
          - -0.0
          - -0.076
          - 0.007
          - -0.005
          - -0.348
          - -0.031
          - -0.029
          - -0.16
          - -0.029
          - -0.021
          - -0.029
          - 0.028
          - 1.0
          - -0.005
          - -0.235
        - - -0.048
          - -0.074
          - 0.025
          - -0.069
          - 0.039
          - 0.04
          - -0.392
          - 0.003
          - -0.05
          - 0.0
          - 0.024
          - 0.0
          - 0.023
          - 0.0
          - -0.344
          - -0.005
          - 1.0
          - 0.006
        - - -0.068
          - 0.031
          - 0.017
          - -0.03
          - 0.02
          - 0.001
          - 0.001
          - -0.296
          - -0.042
          - -0.0
          - 0.033
          - -0.0
          - 0.0
          - -0.0
          - -0.01
          - -0.235
          - 0.006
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
        median_abs_error_pct: 8.116
        max_abs_error_pct: 61.49
        worst_factor: 1.615
        within_1_5x: 34
        within_25pct: 31
        band_low: 0.6192
        band_high: 1.51
      held_out_error:
        n: 16
        median_abs_error_pct: 14.01
        max_abs_error_pct: 39.7
        worst_factor: 1.397
        within_1_5x: 16
        within_25pct: 15
        band_low: 0.7158
        band_high: 1.322
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.214
        measured_ms: 2.432
        error_pct: -9.0
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6146
        measured_ms: 0.743
        error_pct: -17.3
      - model: resnext50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.824
        measured_ms: 3.963
        error_pct: -3.5
      - model: resnext50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 1.253
        measured_ms: 1.442
        error_pct: -13.1
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 10.3
        measured_ms: 9.874
        error_pct: 4.3
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.158
        measured_ms: 3.877
        error_pct: -18.5
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.818
        measured_ms: 9.191
        error_pct: -14.9
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.228
        measured_ms: 2.537
        error_pct: -12.2
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.752
        measured_ms: 3.601
        error_pct: -23.6
      - model: efficientnet_b4
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 5.903
        measured_ms: 7.805
        error_pct: -24.4
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.712
        measured_ms: 1.766
        error_pct: -3.1
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5797
        measured_ms: 0.415
        error_pct: 39.7
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.94
        measured_ms: 9.628
        error_pct: -17.5
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 20.4
        measured_ms: 20.603
        error_pct: -1.0
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 0.7768
        measured_ms: 0.966
        error_pct: -19.6
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.3635
        measured_ms: 0.398
        error_pct: -8.7
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.172, critical_path
        0.145); fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit'
    fusion:
      value:
      - residual
      - depthwise_pointwise
      - elementwise
      - concat
      provenance: measured
      source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv): MediaPipe''s
        BlazeBlock networks fit only when a block''s residual Add and ReLU, and the tensor between its depthwise and pointwise
        convolutions, are not charged as passes over memory of their own; the gesture classifier only when its SiLU (Sigmoid,
        Mul) runs as one kernel; DenseNet only when a float Concat moves nothing (docs/device-profiles.md, Predicted against
        measured)'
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
            value: 0.6625
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 6%
          depthwise_conv:
            value: 0.01825
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 61%
          matmul:
            value: 0.2125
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
            value: 0.3065
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 elementwise not identified
              by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          reduction:
            value: 0.2064
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 reduction not identified
              by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          data_movement:
            value: 0.3095
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not
              identified by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16,
              int8, devices QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.121
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 56%
        inference_overhead_us:
          value: 35.73
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 34%
        precision_overheads:
          int8:
            dispatch_overhead_us:
              value: 2.303
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 63%
        precision_efficiency:
          int8:
            conv:
              value: 0.7238
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 12%
            data_movement:
              value: 0.3405
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            depthwise_conv:
              value: 0.02305
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 51%
            elementwise:
              value: 0.3372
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
              value: 0.2197
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 74%
            reduction:
              value: 0.227
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.291
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 45%
          int8:
            value: 1.602
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 47%
        weight_memory_efficiency:
          fp16:
            value: 0.4695
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 59%
          int8:
            value: 0.9191
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 49%
        latency_error_band:
          low:
            value: 0.873
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 11.6 %, worst x1.33; at least +-10%'
          high:
            value: 1.33
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 11.6 %, worst x1.33; at least +-10%'
        fit:
          date: '2026-12-25'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.2974, ''sequential 0.0001'': 0.2563, ''sequential
            0.001'': 0.2324, ''sequential 0.01'': 0.1876, ''critical_path 1e-05'': 0.2644, ''critical_path 0.0001'': 0.2616,
            ''critical_path 0.001'': 0.2123, ''critical_path 0.01'': 0.1621}), tie weight 1.0; parameters under 2% of every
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
            - 0.421
            - 0.206
            - 0.178
            - 0.199
            - 0.16
            - 0.146
            - 0.111
            - 0.466
            - 0.198
            - 0.158
            - 0.163
            - 0.158
            - 0.16
            - 0.158
            - 0.182
            - 0.206
            - 0.153
            - 0.176
            x95:
            - 2.28
            - 1.5
            - 1.42
            - 1.48
            - 1.37
            - 1.33
            - 1.24
            - 2.49
            - 1.48
            - 1.36
            - 1.38
            - 1.36
            - 1.37
            - 1.36
            - 1.43
            - 1.5
            - 1.35
            - 1.41
            correlation:
            - - 1.0
              - -0.536
              - -0.595
              - 0.011
              - -0.003
              - 0.004
              - 0.016
              - 0.035
              - 0.011
              - -0.001
              - -0.01
              - -0.001
              - 0.004
              - -0.001
              - 0.058
              - 0.082
              - -0.045
              - -0.113
            - - -0.536
              - 1.0
              - 0.324
              - -0.004
              - -0.094
              - -0.0
              - -0.093
              - -0.022
              - 0.004
              - 0.012
              - -0.044
              - 0.012
              - 0.008
              - 0.012
              - -0.195
              - -0.039
              - -0.076
              - 0.059
            - - -0.595
              - 0.324
              - 1.0
              - 0.005
              - -0.048
              - 0.001
              - -0.013
              - -0.334
              - -0.005
              - -0.013
              - -0.094
              - -0.013
              - -0.013
              - -0.013
              - -0.019
              - -0.198
              - 0.024
              - 0.055
            - - 0.011
              - -0.004
              - 0.005
              - 1.0
              - 0.079
              - 0.064
              - 0.007
              - -0.01
              - 0.619
              - -0.13
              - -0.058
              - -0.13
              - -0.074
              - -0.13
              - -0.037
              - -0.007
              - -0.053
              - -0.042
            - - -0.003
              - -0.094
              - -0.048
              - 0.079
              - 1.0
              - 0.111
              - 0.063
              - 0.031
              - -0.056
              - -0.144
              - 0.49
              - -0.145
              - -0.056
              - -0.144
              - -0.332
              - -0.054
              - 0.046
              - 0.016
            - - 0.004
              - -0.0
              - 0.001
              - 0.064
              - 0.111
              - 1.0
              - -0.001
              - 0.003
              - -0.059
              - -0.133
              - -0.04
              - -0.133
              - 0.456
              - -0.133
              - -0.15
              - -0.019
              - 0.057
              - 0.01
            - - 0.016
              - -0.093
              - -0.013
              - 0.007
              - 0.063
              - -0.001
              - 1.0
              - 0.002
              - -0.002
              - -0.008
              - 0.031
              - -0.008
              - -0.007
              - -0.008
              - -0.137
              - -0.002
              - -0.388
              - -0.001
            - - 0.035
              - -0.022
              - -0.334
              - -0.01
              - 0.031
              - 0.003
              - 0.002
              - 1.0
              - -0.003
              - 0.009
              - 0.063
              - 0.009
              - 0.016
              - 0.009
              - -0.008
              - -0.254
              - 0.001
              - -0.368
            - - 0.011
              - 0.004
              - -0.005
              - 0.619
              - -0.056
              - -0.059
              - -0.002
              - -0.003
              - 1.0
              - 0.129
              - 0.077
              - 0.129
              - 0.077
              - 0.129
              - 0.022
              - -0.044
              - -0.043
              - -0.059
            - - -0.001
              - 0.012
              - -0.013
              - -0.13
              - -0.144
              - -0.133
              - -0.008
              - 0.009
              - 0.129
              - 1.0
              - 0.147
              - 0.281
              - 0.164
              - 0.281
              - 0.062
              - -0.031
              - -0.006
              - -0.001
            - - -0.01
              - -0.044
              - -0.094
              - -0.058
              - 0.49
              - -0.04
              - 0.031
              - 0.063
              - 0.077
              - 0.147
              - 1.0
              - 0.146
              - 0.107
              - 0.147
              - -0.152
              - -0.13
              - 0.023
              - 0.026
            - - -0.001
              - 0.012
              - -0.013
              - -0.13
              - -0.145
              - -0.133
              - -0.008
              - 0.009
              - 0.129
              - 0.281
              - 0.146
              - 1.0
              - 0.163
              - 0.281
              - 0.062
              - -0.032
              - -0.006
              - -0.001
            - - 0.004
              - 0.008
              - -0.013
              - -0.074
              - -0.056
              - 0.456
              - -0.007
              - 0.016
              - 0.077
              - 0.164
              - 0.107
              - 0.163
              - 1.0
              - 0.164
              - -0.033
              - -0.073
              - 0.027
              - 0.016
            - - -0.001
              - 0.012
              - -0.013
              - -0.13
              - -0.144
              - -0.133
              - -0.008
              - 0.009
              - 0.129
              - 0.281
              - 0.147
              - 0.281
              - 0.164
              - 1.0
              - 0.062
              - -0.031
              - -0.006
              - -0.001
            - - 0.058
              - -0.195
              - -0.019
              - -0.037
              - -0.332
              - -0.15
              - -0.137
              - -0.008
              - 0.022
              - 0.062
              - -0.152
              - 0.062
              - -0.033
              - 0.062
              - 1.0
              - 0.024
              - -0.355
              - -0.013
            - - 0.082
              - -0.039
              - -0.198
              - -0.007
              - -0.054
              - -0.019
              - -0.002
              - -0.254
              - -0.044
              - -0.031
              - -0.13
              - -0.032
              - -0.073
              - -0.031
              - 0.024
              - 1.0
              - -0.007
              - -0.218
            - - -0.045
              - -0.076
              - 0.024
              - -0.053
              - 0.046
              - 0.057
              - -0.388
              - 0.001
              - -0.043
              - -0.006
              - 0.023
              - -0.006
              - 0.027
              - -0.006
              - -0.355
              - -0.007
              - 1.0
              - 0.009
            - - -0.113
              - 0.059
              - 0.055
              - -0.042
              - 0.016
              - 0.01
              - -0.001
              - -0.368
              - -0.059
              - -0.001
              - 0.026
              - -0.001
              - 0.016
              - -0.001
              - -0.013
              - -0.218
              - 0.009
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
            median_abs_error_pct: 8.193
            max_abs_error_pct: 77.77
            worst_factor: 1.778
            within_1_5x: 35
            within_25pct: 31
            band_low: 0.5625
            band_high: 1.612
          held_out_error:
            n: 16
            median_abs_error_pct: 11.6
            max_abs_error_pct: 24.87
            worst_factor: 1.331
            within_1_5x: 16
            within_25pct: 16
            band_low: 0.8726
            band_high: 1.331
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.195
            measured_ms: 2.478
            error_pct: -11.4
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5493
            measured_ms: 0.609
            error_pct: -9.8
          - model: resnext50
            precision: fp16
            runtime: tflite
            predicted_ms: 3.868
            measured_ms: 4.056
            error_pct: -4.6
          - model: resnext50
            precision: int8
            runtime: tflite
            predicted_ms: 1.126
            measured_ms: 1.276
            error_pct: -11.8
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 10.4
            measured_ms: 9.84
            error_pct: 5.7
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 3.081
            measured_ms: 3.873
            error_pct: -20.5
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 7.804
            measured_ms: 8.173
            error_pct: -4.5
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.244
            measured_ms: 2.398
            error_pct: -6.4
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 2.769
            measured_ms: 3.616
            error_pct: -23.4
          - model: efficientnet_b4
            precision: fp16
            runtime: tflite
            predicted_ms: 5.936
            measured_ms: 7.901
            error_pct: -24.9
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.698
            measured_ms: 1.766
            error_pct: -3.8
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4882
            measured_ms: 0.426
            error_pct: 14.6
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 7.143
            measured_ms: 8.877
            error_pct: -19.5
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 17.32
            measured_ms: 19.73
            error_pct: -12.2
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 0.7556
            measured_ms: 0.994
            error_pct: -24.0
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.3651
            measured_ms: 0.403
            error_pct: -9.4
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.188, critical_path
            0.162); fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        fusion:
          value:
          - residual
          - depthwise_pointwise
          - elementwise
          - concat
          provenance: measured
          source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv):
            MediaPipe''s BlazeBlock networks fit only when a block''s residual Add and ReLU, and the tensor between its depthwise
            and pointwise convolutions, are not charged as passes over memory of their own; the gesture classifier only when
            its SiLU (Sigmoid, Mul) runs as one kernel; DenseNet only when a float Concat moves nothing (docs/device-profiles.md,
            Predicted against measured)'
        call:
          value: shared
          provenance: measured
          source: 'leave-one-family-out over the QCS8450 rows of device_profiles/measurements/aihub_v0.46.1.csv (fit --cv):
            one per-call time for fp16 and int8 graphs (the runtime hands the NPU a graph the same way at either precision);
            with one per precision only the few small graphs set each, and the gesture classifier''s with its family out came
            out at x1.6 (docs/device-profiles.md)'
        input_ns_per_byte:
          fp16:
            value: 1.556
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 73%
          int8:
            value: 0.1893
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 32%
    input_ns_per_byte:
      fp16:
        value: 1.566
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 73%
      int8:
        value: 0.3299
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
