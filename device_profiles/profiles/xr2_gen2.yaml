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
        value: 0.6189
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 8%
      depthwise_conv:
        value: 0.01617
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 62%
      matmul:
        value: 0.1679
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 72%
      grid_sample:
        value: 0.02
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
          fp16, int8, devices QCS8450 (Proxy))
      elementwise:
        value: 0.2541
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 elementwise not identified
          by the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
      reduction:
        value: 0.1712
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 reduction not identified
          by the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
      data_movement:
        value: 0.2568
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not identified
          by the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
    dispatch_overhead_us:
      value: 1.943
      provenance: measured
      source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 73%
    inference_overhead_us:
      value: 16.92
      provenance: measured
      source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 16%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 31.85
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 28%
        dispatch_overhead_us:
          value: 2.001
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 69%
    precision_efficiency:
      int8:
        conv:
          value: 0.8282
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 9%
        data_movement:
          value: 0.3469
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        depthwise_conv:
          value: 0.02874
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 38%
        elementwise:
          value: 0.3433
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
          value: 0.2257
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        reduction:
          value: 0.2312
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.481
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 48%
      int8:
        value: 1.359
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 70%
    weight_memory_efficiency:
      fp16:
        value: 0.496
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 59%
      int8:
        value: 1.05
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 43%
    latency_error_band:
      low:
        value: 0.72
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          13.3 %, worst x1.39; at least +-10%'
      high:
        value: 1.27
        provenance: measured
        source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median |error|
          13.3 %, worst x1.39; at least +-10%'
    fit:
      date: '2026-12-24'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.2669, ''sequential 0.0001'': 0.2559, ''sequential 0.001'': 0.2332,
        ''sequential 0.01'': 0.2036, ''critical_path 1e-05'': 0.2577, ''critical_path 0.0001'': 0.2154, ''critical_path 0.001'':
        0.2096, ''critical_path 0.01'': 0.1819}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
        - call fp16
        - call int8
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
        - 1.52
        - 0.738
        - 0.258
        - 0.23
        - 0.211
        - 0.172
        - 0.158
        - 0.118
        - 0.258
        - 0.211
        - 0.168
        - 0.184
        - 0.168
        - 0.193
        - 0.168
        - 0.187
        - 0.184
        - 0.164
        - 0.198
        x95:
        - 19.8
        - 4.25
        - 1.66
        - 1.57
        - 1.51
        - 1.4
        - 1.36
        - 1.26
        - 1.66
        - 1.51
        - 1.39
        - 1.44
        - 1.39
        - 1.46
        - 1.39
        - 1.44
        - 1.43
        - 1.38
        - 1.47
        correlation:
        - - 1.0
          - 0.0
          - -0.759
          - 0.0
          - 0.009
          - -0.002
          - 0.003
          - 0.023
          - -0.0
          - 0.006
          - -0.001
          - -0.002
          - -0.001
          - 0.001
          - -0.001
          - 0.1
          - 0.0
          - -0.065
          - -0.0
        - - 0.0
          - 1.0
          - 0.0
          - -0.735
          - 0.008
          - -0.008
          - -0.0
          - -0.0
          - -0.045
          - 0.011
          - -0.001
          - -0.013
          - -0.001
          - -0.001
          - -0.001
          - 0.002
          - 0.046
          - -0.001
          - -0.112
        - - -0.759
          - 0.0
          - 1.0
          - 0.0
          - -0.004
          - -0.048
          - 0.0
          - -0.083
          - -0.002
          - 0.002
          - 0.006
          - -0.025
          - 0.006
          - 0.005
          - 0.006
          - -0.175
          - 0.003
          - -0.024
          - -0.001
        - - 0.0
          - -0.735
          - 0.0
          - 1.0
          - -0.002
          - -0.006
          - 0.001
          - -0.0
          - -0.146
          - -0.005
          - -0.002
          - -0.011
          - -0.002
          - -0.002
          - -0.002
          - 0.002
          - -0.211
          - -0.0
          - 0.068
        - - 0.009
          - 0.008
          - -0.004
          - -0.002
          - 1.0
          - 0.076
          - 0.052
          - 0.007
          - -0.014
          - 0.619
          - -0.136
          - -0.066
          - -0.136
          - -0.087
          - -0.136
          - -0.039
          - 0.001
          - -0.068
          - -0.034
        - - -0.002
          - -0.008
          - -0.048
          - -0.006
          - 0.076
          - 1.0
          - 0.096
          - 0.05
          - 0.037
          - -0.053
          - -0.137
          - 0.515
          - -0.137
          - -0.062
          - -0.137
          - -0.343
          - -0.064
          - 0.035
          - 0.013
        - - 0.003
          - -0.0
          - 0.0
          - 0.001
          - 0.052
          - 0.096
          - 1.0
          - 0.01
          - -0.001
          - -0.048
          - -0.108
          - -0.031
          - -0.108
          - 0.503
          - -0.108
          - -0.154
          - 0.005
          - 0.05
          - 0.002
        - - 0.023
          - -0.0
          - -0.083
          - -0.0
          - 0.007
          - 0.05
          - 0.01
          - 1.0
          - 0.002
          - -0.001
          - -0.008
          - 0.025
          - -0.008
          - -0.001
          - -0.008
          - -0.181
          - -0.003
          - -0.389
          - 0.001
        - - -0.0
          - -0.045
          - -0.002
          - -0.146
          - -0.014
          - 0.037
          - -0.001
          - 0.002
          - 1.0
          - -0.009
          - 0.009
          - 0.07
          - 0.009
          - 0.007
          - 0.009
          - -0.012
          - -0.341
          - 0.002
          - -0.336
        - - 0.006
          - 0.011
          - 0.002
          - -0.005
          - 0.619
          - -0.053
          - -0.048
          - -0.001
          - -0.009
          - 1.0
          - 0.134
          - 0.08
          - 0.134
          - 0.088
          - 0.134
          - 0.019
          - -0.022
          - -0.05
          - -0.052
        - - -0.001
          - -0.001
          - 0.006
          - -0.002
          - -0.136
          - -0.137
          - -0.108
          - -0.008
          - 0.009
          - 0.134
          - 1.0
          - 0.161
          - 0.294
          - 0.191
          - 0.294
          - 0.06
          - -0.022
          - -0.0
          - -0.004
        - - -0.002
          - -0.013
          - -0.025
          - -0.011
          - -0.066
          - 0.515
          - -0.031
          - 0.025
          - 0.07
          - 0.08
          - 0.161
          - 1.0
          - 0.161
          - 0.122
          - 0.161
          - -0.166
          - -0.127
          - 0.022
          - 0.016
        - - -0.001
          - -0.001
          - 0.006
          - -0.002
          - -0.136
          - -0.137
          - -0.108
          - -0.008
          - 0.009
          - 0.134
          - 0.294
          - 0.161
          - 1.0
          - 0.191
          - 0.294
          - 0.06
          - -0.023
          - -0.0
          - -0.004
        - - 0.001
          - -0.001
          - 0.005
          - -0.002
          - -0.087
          - -0.062
          - 0.503
          - -0.001
          - 0.007
          - 0.088
          - 0.191
          - 0.122
          - 0.191
          - 1.0
          - 0.191
          - -0.04
          - -0.017
          - 0.03
          - -0.002
        - - -0.001
          - -0.001
          - 0.006
          - -0.002
          - -0.136
          - -0.137
          - -0.108
          - -0.008
          - 0.009
          - 0.134
          - 0.294
          - 0.161
          - 0.294
          - 0.191
          - 1.0
          - 0.06
          - -0.022
          - -0.0
          - -0.004
        - - 0.1
          - 0.002
          - -0.175
          - 0.002
          - -0.039
          - -0.343
          - -0.154
          - -0.181
          - -0.012
          - 0.019
          - 0.06
          - -0.166
          - 0.06
          - -0.04
          - 0.06
          - 1.0
          - 0.021
          - -0.31
          - -0.004
        - - 0.0
          - 0.046
          - 0.003
          - -0.211
          - 0.001
          - -0.064
          - 0.005
          - -0.003
          - -0.341
          - -0.022
          - -0.022
          - -0.127
          - -0.023
          - -0.017
          - -0.022
          - 0.021
          - 1.0
          - -0.002
          - -0.182
        - - -0.065
          - -0.001
          - -0.024
          - -0.0
          - -0.068
          - 0.035
          - 0.05
          - -0.389
          - 0.002
          - -0.05
          - -0.0
          - 0.022
          - -0.0
          - 0.03
          - -0.0
          - -0.31
          - -0.002
          - 1.0
          - 0.003
        - - -0.0
          - -0.112
          - -0.001
          - 0.068
          - -0.034
          - 0.013
          - 0.002
          - 0.001
          - -0.336
          - -0.052
          - -0.004
          - 0.016
          - -0.004
          - -0.002
          - -0.004
          - -0.004
          - -0.182
          - 0.003
          - 1.0
      train_error:
        n: 37
        median_abs_error_pct: 8.51
        max_abs_error_pct: 85.4
        worst_factor: 1.854
        within_1_5x: 36
        within_25pct: 31
        band_low: 0.5394
        band_high: 1.452
      held_out_error:
        n: 16
        median_abs_error_pct: 13.26
        max_abs_error_pct: 38.9
        worst_factor: 1.389
        within_1_5x: 16
        within_25pct: 15
        band_low: 0.7199
        band_high: 1.274
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.134
        measured_ms: 2.432
        error_pct: -12.3
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6116
        measured_ms: 0.743
        error_pct: -17.7
      - model: resnext50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.637
        measured_ms: 3.963
        error_pct: -8.2
      - model: resnext50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 1.214
        measured_ms: 1.442
        error_pct: -15.8
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 9.776
        measured_ms: 9.874
        error_pct: -1.0
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.042
        measured_ms: 3.877
        error_pct: -21.5
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.455
        measured_ms: 9.191
        error_pct: -18.9
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.175
        measured_ms: 2.537
        error_pct: -14.3
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.307
        measured_ms: 3.601
        error_pct: -8.2
      - model: efficientnet_b4
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.254
        measured_ms: 7.805
        error_pct: -7.1
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.735
        measured_ms: 1.766
        error_pct: -1.7
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5765
        measured_ms: 0.415
        error_pct: 38.9
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 9.759
        measured_ms: 9.628
        error_pct: 1.4
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 24.09
        measured_ms: 20.603
        error_pct: 16.9
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 0.7851
        measured_ms: 0.966
        error_pct: -18.7
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.3761
        measured_ms: 0.398
        error_pct: -5.5
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.204, critical_path
        0.182); fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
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
            value: 0.6847
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 7%
          depthwise_conv:
            value: 0.01797
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 59%
          matmul:
            value: 0.221
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 63%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.31
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 elementwise not identified
              by the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          reduction:
            value: 0.2087
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 reduction not identified
              by the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          data_movement:
            value: 0.3129
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not
              identified by the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16,
              int8, devices QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.024
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 75%
        inference_overhead_us:
          value: 14.34
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 14%
        precision_overheads:
          int8:
            inference_overhead_us:
              value: 21.48
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 19%
            dispatch_overhead_us:
              value: 2.238
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 78%
        precision_efficiency:
          int8:
            conv:
              value: 0.7223
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 12%
            data_movement:
              value: 0.3327
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
            depthwise_conv:
              value: 0.02661
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 45%
            elementwise:
              value: 0.3296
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
              value: 0.2215
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 65%
            reduction:
              value: 0.2218
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.474
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 49%
          int8:
            value: 1.623
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 47%
        weight_memory_efficiency:
          fp16:
            value: 0.4929
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 59%
          int8:
            value: 0.9351
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 49%
        latency_error_band:
          low:
            value: 0.873
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 9.5 %, worst x1.30; at least +-10%'
          high:
            value: 1.3
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 9.5 %, worst x1.30; at least +-10%'
        fit:
          date: '2026-12-24'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.2903, ''sequential 0.0001'': 0.2851, ''sequential
            0.001'': 0.2479, ''sequential 0.01'': 0.2085, ''critical_path 1e-05'': 0.2571, ''critical_path 0.0001'': 0.2523,
            ''critical_path 0.001'': 0.2295, ''critical_path 0.01'': 0.1851}), tie weight 1.0; parameters under 2% of every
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
            - call fp16
            - call int8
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
            - 1.84
            - 1.14
            - 0.257
            - 0.218
            - 0.211
            - 0.175
            - 0.171
            - 0.119
            - 0.447
            - 0.211
            - 0.168
            - 0.18
            - 0.168
            - 0.165
            - 0.168
            - 0.179
            - 0.203
            - 0.164
            - 0.188
            x95:
            - 36.8
            - 9.35
            - 1.65
            - 1.53
            - 1.51
            - 1.41
            - 1.4
            - 1.26
            - 2.4
            - 1.51
            - 1.39
            - 1.42
            - 1.39
            - 1.38
            - 1.39
            - 1.42
            - 1.49
            - 1.38
            - 1.44
            correlation:
            - - 1.0
              - 0.0
              - -0.769
              - 0.0
              - 0.008
              - -0.002
              - 0.002
              - 0.032
              - -0.0
              - 0.005
              - -0.001
              - -0.002
              - -0.001
              - 0.0
              - -0.001
              - 0.098
              - 0.0
              - -0.061
              - -0.0
            - - 0.0
              - 1.0
              - 0.001
              - -0.747
              - 0.01
              - -0.015
              - 0.008
              - -0.001
              - 0.012
              - 0.014
              - 0.0
              - -0.024
              - 0.0
              - 0.014
              - 0.0
              - 0.004
              - 0.106
              - -0.001
              - -0.17
            - - -0.769
              - 0.001
              - 1.0
              - 0.001
              - -0.004
              - -0.045
              - 0.0
              - -0.085
              - -0.002
              - 0.002
              - 0.006
              - -0.024
              - 0.006
              - 0.004
              - 0.006
              - -0.187
              - 0.003
              - -0.027
              - -0.001
            - - 0.0
              - -0.747
              - 0.001
              - 1.0
              - -0.001
              - -0.015
              - -0.002
              - -0.001
              - -0.243
              - -0.008
              - -0.006
              - -0.032
              - -0.006
              - -0.012
              - -0.006
              - 0.005
              - -0.217
              - -0.001
              - 0.122
            - - 0.008
              - 0.01
              - -0.004
              - -0.001
              - 1.0
              - 0.076
              - 0.076
              - 0.006
              - -0.014
              - 0.617
              - -0.132
              - -0.061
              - -0.132
              - -0.062
              - -0.132
              - -0.038
              - 0.005
              - -0.053
              - -0.043
            - - -0.002
              - -0.015
              - -0.045
              - -0.015
              - 0.076
              - 1.0
              - 0.122
              - 0.057
              - 0.047
              - -0.056
              - -0.142
              - 0.508
              - -0.142
              - -0.034
              - -0.142
              - -0.36
              - -0.074
              - 0.04
              - 0.014
            - - 0.002
              - 0.008
              - 0.0
              - -0.002
              - 0.076
              - 0.122
              - 1.0
              - 0.009
              - 0.014
              - -0.069
              - -0.157
              - -0.047
              - -0.157
              - 0.474
              - -0.157
              - -0.139
              - -0.057
              - 0.041
              - 0.018
            - - 0.032
              - -0.001
              - -0.085
              - -0.001
              - 0.006
              - 0.057
              - 0.009
              - 1.0
              - 0.003
              - -0.002
              - -0.009
              - 0.029
              - -0.009
              - -0.001
              - -0.009
              - -0.16
              - -0.004
              - -0.393
              - 0.001
            - - -0.0
              - 0.012
              - -0.002
              - -0.243
              - -0.014
              - 0.047
              - 0.014
              - 0.003
              - 1.0
              - 0.0
              - 0.018
              - 0.097
              - 0.017
              - 0.047
              - 0.018
              - -0.018
              - -0.299
              - 0.003
              - -0.381
            - - 0.005
              - 0.014
              - 0.002
              - -0.008
              - 0.617
              - -0.056
              - -0.069
              - -0.002
              - 0.0
              - 1.0
              - 0.13
              - 0.077
              - 0.13
              - 0.069
              - 0.13
              - 0.024
              - -0.044
              - -0.042
              - -0.061
            - - -0.001
              - 0.0
              - 0.006
              - -0.006
              - -0.132
              - -0.142
              - -0.157
              - -0.009
              - 0.018
              - 0.13
              - 1.0
              - 0.15
              - 0.284
              - 0.141
              - 0.284
              - 0.065
              - -0.047
              - -0.004
              - -0.001
            - - -0.002
              - -0.024
              - -0.024
              - -0.032
              - -0.061
              - 0.508
              - -0.047
              - 0.029
              - 0.097
              - 0.077
              - 0.15
              - 1.0
              - 0.149
              - 0.11
              - 0.15
              - -0.172
              - -0.175
              - 0.022
              - 0.021
            - - -0.001
              - 0.0
              - 0.006
              - -0.006
              - -0.132
              - -0.142
              - -0.157
              - -0.009
              - 0.017
              - 0.13
              - 0.284
              - 0.149
              - 1.0
              - 0.141
              - 0.284
              - 0.065
              - -0.048
              - -0.004
              - -0.001
            - - 0.0
              - 0.014
              - 0.004
              - -0.012
              - -0.062
              - -0.034
              - 0.474
              - -0.001
              - 0.047
              - 0.069
              - 0.141
              - 0.11
              - 0.141
              - 1.0
              - 0.141
              - -0.033
              - -0.158
              - 0.021
              - 0.029
            - - -0.001
              - 0.0
              - 0.006
              - -0.006
              - -0.132
              - -0.142
              - -0.157
              - -0.009
              - 0.018
              - 0.13
              - 0.284
              - 0.15
              - 0.284
              - 0.141
              - 1.0
              - 0.065
              - -0.047
              - -0.004
              - -0.001
            - - 0.098
              - 0.004
              - -0.187
              - 0.005
              - -0.038
              - -0.36
              - -0.139
              - -0.16
              - -0.018
              - 0.024
              - 0.065
              - -0.172
              - 0.065
              - -0.033
              - 0.065
              - 1.0
              - 0.031
              - -0.314
              - -0.006
            - - 0.0
              - 0.106
              - 0.003
              - -0.217
              - 0.005
              - -0.074
              - -0.057
              - -0.004
              - -0.299
              - -0.044
              - -0.047
              - -0.175
              - -0.048
              - -0.158
              - -0.047
              - 0.031
              - 1.0
              - -0.006
              - -0.184
            - - -0.061
              - -0.001
              - -0.027
              - -0.001
              - -0.053
              - 0.04
              - 0.041
              - -0.393
              - 0.003
              - -0.042
              - -0.004
              - 0.022
              - -0.004
              - 0.021
              - -0.004
              - -0.314
              - -0.006
              - 1.0
              - 0.004
            - - -0.0
              - -0.17
              - -0.001
              - 0.122
              - -0.043
              - 0.014
              - 0.018
              - 0.001
              - -0.381
              - -0.061
              - -0.001
              - 0.021
              - -0.001
              - 0.029
              - -0.001
              - -0.006
              - -0.184
              - 0.004
              - 1.0
          train_error:
            n: 38
            median_abs_error_pct: 8.758
            max_abs_error_pct: 67.95
            worst_factor: 1.68
            within_1_5x: 35
            within_25pct: 31
            band_low: 0.5954
            band_high: 1.54
          held_out_error:
            n: 16
            median_abs_error_pct: 9.54
            max_abs_error_pct: 23.35
            worst_factor: 1.305
            within_1_5x: 16
            within_25pct: 16
            band_low: 0.8726
            band_high: 1.305
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.123
            measured_ms: 2.478
            error_pct: -14.3
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5488
            measured_ms: 0.609
            error_pct: -9.9
          - model: resnext50
            precision: fp16
            runtime: tflite
            predicted_ms: 3.651
            measured_ms: 4.056
            error_pct: -10.0
          - model: resnext50
            precision: int8
            runtime: tflite
            predicted_ms: 1.115
            measured_ms: 1.276
            error_pct: -12.6
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 9.802
            measured_ms: 9.84
            error_pct: -0.4
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 3.039
            measured_ms: 3.873
            error_pct: -21.5
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 7.421
            measured_ms: 8.173
            error_pct: -9.2
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.22
            measured_ms: 2.398
            error_pct: -7.4
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 3.305
            measured_ms: 3.616
            error_pct: -8.6
          - model: efficientnet_b4
            precision: fp16
            runtime: tflite
            predicted_ms: 7.227
            measured_ms: 7.901
            error_pct: -8.5
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.728
            measured_ms: 1.766
            error_pct: -2.2
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4882
            measured_ms: 0.426
            error_pct: 14.6
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 9.044
            measured_ms: 8.877
            error_pct: 1.9
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 21.36
            measured_ms: 19.73
            error_pct: 8.3
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 0.7619
            measured_ms: 0.994
            error_pct: -23.4
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.3617
            measured_ms: 0.403
            error_pct: -10.3
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.208, critical_path
            0.185); fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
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
            value: 1.561
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 70%
          int8:
            value: 0.212
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 36%
    input_ns_per_byte:
      fp16:
        value: 1.558
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 70%
      int8:
        value: 0.3522
        provenance: measured
        source: fitted 2026-12-24 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 46%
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
