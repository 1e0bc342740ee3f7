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
        value: 0.5974
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 8%
      depthwise_conv:
        value: 0.01613
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 65%
      matmul:
        value: 0.158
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
        value: 0.2438
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 elementwise not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
      reduction:
        value: 0.1643
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 reduction not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
      data_movement:
        value: 0.2464
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not identified
          by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices
          QCS8450 (Proxy))
    dispatch_overhead_us:
      value: 1.91
      provenance: measured
      source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 46%
    inference_overhead_us:
      value: 53.48
      provenance: measured
      source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        10 held-out models never in the fit; share of a prediction up to 47%
    precision_overheads:
      int8:
        dispatch_overhead_us:
          value: 1.927
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 50%
    precision_efficiency:
      int8:
        conv:
          value: 0.863
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 8%
        data_movement:
          value: 0.3588
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements
            of 21 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit'
        depthwise_conv:
          value: 0.02624
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 44%
        elementwise:
          value: 0.3551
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
          value: 0.2309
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
        value: 1.384
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 44%
      int8:
        value: 1.342
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 53%
    weight_memory_efficiency:
      fp16:
        value: 0.4642
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 78%
      int8:
        value: 0.9131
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
        value: 1.27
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
        over the training models: {''sequential 1e-05'': 0.2183, ''sequential 0.0001'': 0.2172, ''sequential 0.001'': 0.2033,
        ''sequential 0.01'': 0.1814, ''critical_path 1e-05'': 0.1748, ''critical_path 0.0001'': 0.1676, ''critical_path 0.001'':
        0.1591, ''critical_path 0.01'': 0.1324}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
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
        - 0.26
        - 0.192
        - 0.176
        - 0.176
        - 0.136
        - 0.124
        - 0.0951
        - 0.227
        - 0.176
        - 0.139
        - 0.146
        - 0.139
        - 0.159
        - 0.139
        - 0.166
        - 0.175
        - 0.11
        - 0.146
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
        - 1.38
        - 1.41
        - 1.24
        - 1.33
        correlation:
        - - 1.0
          - -0.344
          - -0.597
          - 0.015
          - -0.034
          - 0.003
          - -0.005
          - 0.054
          - 0.015
          - 0.0
          - -0.03
          - 0.0
          - 0.002
          - 0.0
          - 0.02
          - 0.033
          - -0.111
          - -0.165
        - - -0.344
          - 1.0
          - 0.211
          - -0.005
          - -0.113
          - -0.005
          - -0.128
          - -0.024
          - 0.007
          - 0.015
          - -0.052
          - 0.015
          - 0.011
          - 0.015
          - -0.192
          - -0.002
          - -0.075
          - 0.053
        - - -0.597
          - 0.211
          - 1.0
          - 0.003
          - -0.023
          - 0.001
          - -0.0
          - -0.244
          - -0.007
          - -0.014
          - -0.071
          - -0.014
          - -0.011
          - -0.014
          - 0.003
          - -0.183
          - 0.064
          - 0.011
        - - 0.015
          - -0.005
          - 0.003
          - 1.0
          - 0.074
          - 0.048
          - -0.006
          - -0.018
          - 0.621
          - -0.134
          - -0.067
          - -0.134
          - -0.09
          - -0.134
          - -0.04
          - 0.004
          - -0.055
          - -0.035
        - - -0.034
          - -0.113
          - -0.023
          - 0.074
          - 1.0
          - 0.079
          - 0.069
          - 0.042
          - -0.053
          - -0.137
          - 0.487
          - -0.137
          - -0.075
          - -0.137
          - -0.344
          - -0.078
          - 0.048
          - 0.032
        - - 0.003
          - -0.005
          - 0.001
          - 0.048
          - 0.079
          - 1.0
          - 0.001
          - -0.002
          - -0.044
          - -0.1
          - -0.037
          - -0.1
          - 0.485
          - -0.1
          - -0.107
          - 0.007
          - 0.036
          - -0.0
        - - -0.005
          - -0.128
          - -0.0
          - -0.006
          - 0.069
          - 0.001
          - 1.0
          - 0.003
          - -0.011
          - -0.008
          - 0.035
          - -0.008
          - -0.006
          - -0.008
          - -0.186
          - -0.006
          - -0.3
          - 0.003
        - - 0.054
          - -0.024
          - -0.244
          - -0.018
          - 0.042
          - -0.002
          - 0.003
          - 1.0
          - -0.013
          - 0.012
          - 0.085
          - 0.011
          - 0.009
          - 0.012
          - -0.013
          - -0.376
          - -0.003
          - -0.184
        - - 0.015
          - 0.007
          - -0.007
          - 0.621
          - -0.053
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
          - -0.042
          - -0.046
        - - 0.0
          - 0.015
          - -0.014
          - -0.134
          - -0.137
          - -0.1
          - -0.008
          - 0.012
          - 0.133
          - 1.0
          - 0.163
          - 0.291
          - 0.198
          - 0.291
          - 0.055
          - -0.028
          - -0.002
          - 0.001
        - - -0.03
          - -0.052
          - -0.071
          - -0.067
          - 0.487
          - -0.037
          - 0.035
          - 0.085
          - 0.081
          - 0.163
          - 1.0
          - 0.162
          - 0.122
          - 0.163
          - -0.16
          - -0.161
          - 0.028
          - 0.049
        - - 0.0
          - 0.015
          - -0.014
          - -0.134
          - -0.137
          - -0.1
          - -0.008
          - 0.011
          - 0.133
          - 0.291
          - 0.162
          - 1.0
          - 0.198
          - 0.291
          - 0.056
          - -0.028
          - -0.002
          - 0.001
        - - 0.002
          - 0.011
          - -0.011
          - -0.09
          - -0.075
          - 0.485
          - -0.006
          - 0.009
          - 0.091
          - 0.198
          - 0.122
          - 0.198
          - 1.0
          - 0.198
          - -0.012
          - -0.021
          - 0.019
          - 0.001
        - - 0.0
          - 0.015
          - -0.014
          - -0.134
          - -0.137
          - -0.1
          - -0.008
          - 0.012
          - 0.133
          - 0.291
          - 0.163
          - 0.291
          - 0.198
          - 1.0
          - 0.055
          - -0.028
          - -0.002
          - 0.001
        - - 0.02
          - -0.192
          - 0.003
          - -0.04
          - -0.344
          - -0.107
          - -0.186
          - -0.013
          - 0.015
          - 0.055
          - -0.16
          - 0.056
          - -0.012
          - 0.055
          - 1.0
          - 0.026
          - -0.304
          - -0.012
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
        - - -0.111
          - -0.075
          - 0.064
          - -0.055
          - 0.048
          - 0.036
          - -0.3
          - -0.003
          - -0.042
          - -0.002
          - 0.028
          - -0.002
          - 0.019
          - -0.002
          - -0.304
          - -0.007
          - 1.0
          - 0.022
        - - -0.165
          - 0.053
          - 0.011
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
          - -0.012
          - -0.256
          - 0.022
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
        median_abs_error_pct: 6.718
        max_abs_error_pct: 58.69
        worst_factor: 1.587
        within_1_5x: 35
        within_25pct: 33
        band_low: 0.6302
        band_high: 1.511
      held_out_error:
        n: 16
        median_abs_error_pct: 12.13
        max_abs_error_pct: 42.32
        worst_factor: 1.423
        within_1_5x: 16
        within_25pct: 15
        band_low: 0.7026
        band_high: 1.275
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.231
        measured_ms: 2.432
        error_pct: -8.3
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6447
        measured_ms: 0.743
        error_pct: -13.2
      - model: resnext50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.837
        measured_ms: 3.963
        error_pct: -3.2
      - model: resnext50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 1.283
        measured_ms: 1.442
        error_pct: -11.0
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 10.38
        measured_ms: 9.874
        error_pct: 5.1
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.288
        measured_ms: 3.877
        error_pct: -15.2
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.894
        measured_ms: 9.191
        error_pct: -14.1
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.347
        measured_ms: 2.537
        error_pct: -7.5
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 2.835
        measured_ms: 3.601
        error_pct: -21.3
      - model: efficientnet_b4
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 6.124
        measured_ms: 7.805
        error_pct: -21.5
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.717
        measured_ms: 1.766
        error_pct: -2.7
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5906
        measured_ms: 0.415
        error_pct: 42.3
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 7.989
        measured_ms: 9.628
        error_pct: -17.0
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 20.49
        measured_ms: 20.603
        error_pct: -0.5
      - model: mediapipe_hand_landmarks
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 0.7843
        measured_ms: 0.966
        error_pct: -18.8
      - model: mediapipe_hand_landmarks
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.3678
        measured_ms: 0.398
        error_pct: -7.6
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.181, critical_path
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
            value: 0.6639
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 6%
          depthwise_conv:
            value: 0.01813
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 61%
          matmul:
            value: 0.2134
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 70%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.3057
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
            value: 0.3087
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, depthwise_conv, matmul (fp16 data_movement not
              identified by the measurements); as used by the fit 2026-12-25 (xr2_gen2/npu, runtime tflite, precisions fp16,
              int8, devices QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.055
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 54%
        inference_overhead_us:
          value: 39.11
          provenance: measured
          source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            10 held-out models never in the fit; share of a prediction up to 36%
        precision_overheads:
          int8:
            dispatch_overhead_us:
              value: 2.295
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 61%
        precision_efficiency:
          int8:
            conv:
              value: 0.7275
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
              value: 0.02298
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
              value: 0.2203
              provenance: measured
              source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit; share of a prediction up to 76%
            reduction:
              value: 0.2269
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements
                of 21 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                10 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.29
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 46%
          int8:
            value: 1.651
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 46%
        weight_memory_efficiency:
          fp16:
            value: 0.4886
            provenance: measured
            source: fitted 2026-12-25 by `python -m device_profiles fit` to 38 published measurements of 21 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              10 held-out models never in the fit; share of a prediction up to 78%
          int8:
            value: 0.8461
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
              |error| 10.8 %, worst x1.33; at least +-10%'
          high:
            value: 1.33
            provenance: measured
            source: 'measured / predicted latency of the 16 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              efficientnet_b4, googlenet, mediapipe_hand_landmarks, resnet18, resnext101, resnext50, wideresnet50): median
              |error| 10.8 %, worst x1.33; at least +-10%'
        fit:
          date: '2026-12-25'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.2754, ''sequential 0.0001'': 0.2692, ''sequential
            0.001'': 0.2412, ''sequential 0.01'': 0.1906, ''critical_path 1e-05'': 0.2504, ''critical_path 0.0001'': 0.2434,
            ''critical_path 0.001'': 0.2051, ''critical_path 0.01'': 0.1587}), tie weight 1.0; parameters under 2% of every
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
            - 0.369
            - 0.199
            - 0.172
            - 0.191
            - 0.153
            - 0.14
            - 0.102
            - 0.464
            - 0.19
            - 0.151
            - 0.156
            - 0.151
            - 0.152
            - 0.151
            - 0.171
            - 0.203
            - 0.122
            - 0.15
            x95:
            - 2.06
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
              - -0.525
              - -0.611
              - 0.013
              - -0.005
              - 0.005
              - 0.036
              - 0.129
              - 0.013
              - 0.0
              - -0.008
              - 0.0
              - 0.008
              - 0.0
              - 0.067
              - 0.052
              - -0.107
              - -0.162
            - - -0.525
              - 1.0
              - 0.326
              - -0.005
              - -0.092
              - -0.001
              - -0.111
              - -0.071
              - 0.003
              - 0.011
              - -0.044
              - 0.011
              - 0.006
              - 0.011
              - -0.207
              - -0.022
              - -0.059
              - 0.083
            - - -0.611
              - 0.326
              - 1.0
              - 0.007
              - -0.046
              - -0.002
              - -0.025
              - -0.361
              - -0.002
              - -0.014
              - -0.094
              - -0.014
              - -0.019
              - -0.014
              - -0.025
              - -0.166
              - 0.062
              - 0.01
            - - 0.013
              - -0.005
              - 0.007
              - 1.0
              - 0.079
              - 0.066
              - -0.003
              - -0.018
              - 0.619
              - -0.13
              - -0.059
              - -0.13
              - -0.072
              - -0.13
              - -0.045
              - -0.003
              - -0.041
              - -0.044
            - - -0.005
              - -0.092
              - -0.046
              - 0.079
              - 1.0
              - 0.113
              - 0.068
              - 0.03
              - -0.056
              - -0.144
              - 0.49
              - -0.144
              - -0.055
              - -0.144
              - -0.339
              - -0.055
              - 0.055
              - 0.023
            - - 0.005
              - -0.001
              - -0.002
              - 0.066
              - 0.113
              - 1.0
              - 0.009
              - 0.005
              - -0.06
              - -0.136
              - -0.042
              - -0.136
              - 0.453
              - -0.136
              - -0.15
              - -0.015
              - 0.05
              - 0.01
            - - 0.036
              - -0.111
              - -0.025
              - -0.003
              - 0.068
              - 0.009
              - 1.0
              - 0.007
              - -0.009
              - -0.009
              - 0.034
              - -0.009
              - -0.002
              - -0.009
              - -0.199
              - -0.002
              - -0.292
              - -0.004
            - - 0.129
              - -0.071
              - -0.361
              - -0.018
              - 0.03
              - 0.005
              - 0.007
              - 1.0
              - -0.018
              - 0.007
              - 0.058
              - 0.006
              - 0.016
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
              - -0.06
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
            - - 0.0
              - 0.011
              - -0.014
              - -0.13
              - -0.144
              - -0.136
              - -0.009
              - 0.007
              - 0.128
              - 1.0
              - 0.147
              - 0.281
              - 0.161
              - 0.281
              - 0.064
              - -0.029
              - -0.008
              - 0.001
            - - -0.008
              - -0.044
              - -0.094
              - -0.059
              - 0.49
              - -0.042
              - 0.034
              - 0.058
              - 0.076
              - 0.147
              - 1.0
              - 0.146
              - 0.106
              - 0.147
              - -0.154
              - -0.127
              - 0.027
              - 0.039
            - - 0.0
              - 0.011
              - -0.014
              - -0.13
              - -0.144
              - -0.136
              - -0.009
              - 0.006
              - 0.128
              - 0.281
              - 0.146
              - 1.0
              - 0.16
              - 0.281
              - 0.064
              - -0.029
              - -0.008
              - 0.0
            - - 0.008
              - 0.006
              - -0.019
              - -0.072
              - -0.055
              - 0.453
              - -0.002
              - 0.016
              - 0.076
              - 0.161
              - 0.106
              - 0.16
              - 1.0
              - 0.161
              - -0.032
              - -0.063
              - 0.021
              - 0.016
            - - 0.0
              - 0.011
              - -0.014
              - -0.13
              - -0.144
              - -0.136
              - -0.009
              - 0.007
              - 0.128
              - 0.281
              - 0.147
              - 0.281
              - 0.161
              - 1.0
              - 0.064
              - -0.029
              - -0.008
              - 0.001
            - - 0.067
              - -0.207
              - -0.025
              - -0.045
              - -0.339
              - -0.15
              - -0.199
              - -0.002
              - 0.018
              - 0.064
              - -0.154
              - 0.064
              - -0.032
              - 0.064
              - 1.0
              - 0.023
              - -0.315
              - -0.019
            - - 0.052
              - -0.022
              - -0.166
              - -0.003
              - -0.055
              - -0.015
              - -0.002
              - -0.299
              - -0.036
              - -0.029
              - -0.127
              - -0.029
              - -0.063
              - -0.029
              - 0.023
              - 1.0
              - -0.009
              - -0.247
            - - -0.107
              - -0.059
              - 0.062
              - -0.041
              - 0.055
              - 0.05
              - -0.292
              - -0.011
              - -0.036
              - -0.008
              - 0.027
              - -0.008
              - 0.021
              - -0.008
              - -0.315
              - -0.009
              - 1.0
              - 0.021
            - - -0.162
              - 0.083
              - 0.01
              - -0.044
              - 0.023
              - 0.01
              - -0.004
              - -0.223
              - -0.06
              - 0.001
              - 0.039
              - 0.0
              - 0.016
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
            median_abs_error_pct: 8.854
            max_abs_error_pct: 56.31
            worst_factor: 1.609
            within_1_5x: 36
            within_25pct: 32
            band_low: 0.6398
            band_high: 1.609
          held_out_error:
            n: 16
            median_abs_error_pct: 10.77
            max_abs_error_pct: 24.61
            worst_factor: 1.326
            within_1_5x: 16
            within_25pct: 16
            band_low: 0.8681
            band_high: 1.326
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.179
            measured_ms: 2.478
            error_pct: -12.1
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.5656
            measured_ms: 0.609
            error_pct: -7.1
          - model: resnext50
            precision: fp16
            runtime: tflite
            predicted_ms: 3.815
            measured_ms: 4.056
            error_pct: -6.0
          - model: resnext50
            precision: int8
            runtime: tflite
            predicted_ms: 1.153
            measured_ms: 1.276
            error_pct: -9.6
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 10.14
            measured_ms: 9.84
            error_pct: 3.1
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 3.21
            measured_ms: 3.873
            error_pct: -17.1
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 7.616
            measured_ms: 8.173
            error_pct: -6.8
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.347
            measured_ms: 2.398
            error_pct: -2.1
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 2.869
            measured_ms: 3.616
            error_pct: -20.7
          - model: efficientnet_b4
            precision: fp16
            runtime: tflite
            predicted_ms: 6.152
            measured_ms: 7.901
            error_pct: -22.1
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.704
            measured_ms: 1.766
            error_pct: -3.5
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4907
            measured_ms: 0.426
            error_pct: 15.2
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 7.174
            measured_ms: 8.877
            error_pct: -19.2
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 17.38
            measured_ms: 19.73
            error_pct: -11.9
          - model: mediapipe_hand_landmarks
            precision: fp16
            runtime: tflite
            predicted_ms: 0.7494
            measured_ms: 0.994
            error_pct: -24.6
          - model: mediapipe_hand_landmarks
            precision: int8
            runtime: tflite
            predicted_ms: 0.3706
            measured_ms: 0.403
            error_pct: -8.0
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
            value: 1.586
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
        value: 1.558
        provenance: measured
        source: fitted 2026-12-25 by `python -m device_profiles fit` to 37 published measurements of 21 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          10 held-out models never in the fit; share of a prediction up to 73%
      int8:
        value: 0.3353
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
