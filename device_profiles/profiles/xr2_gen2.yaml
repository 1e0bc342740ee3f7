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
        value: 0.6311
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          7 held-out models never in the fit; share of a prediction up to 8%
      depthwise_conv:
        value: 0.1358
        provenance: estimate
        source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by the
          measurements); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
      matmul:
        value: 0.2055
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          7 held-out models never in the fit; share of a prediction up to 61%
      grid_sample:
        value: 0.02
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
          fp16, int8, devices QCS8450 (Proxy))
      elementwise:
        value: 0.2695
        provenance: estimate
        source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the measurements);
          as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      reduction:
        value: 0.1811
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
          as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy))
      data_movement:
        value: 0.2716
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by the
          measurements); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450
          (Proxy))
    dispatch_overhead_us:
      value: 2.115
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        7 held-out models never in the fit; share of a prediction up to 19%
    inference_overhead_us:
      value: 986.8
      provenance: measured
      source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        7 held-out models never in the fit; share of a prediction up to 70%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 271.3
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit; share of a prediction up to 61%
        dispatch_overhead_us:
          value: 1.886
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit; share of a prediction up to 42%
    precision_efficiency:
      int8:
        conv:
          value: 0.7487
          provenance: measured
          source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
            runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit; share of a prediction up to 11%
        data_movement:
          value: 0.3243
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements
            of 16 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit'
        depthwise_conv:
          value: 0.1622
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
            x the fitted int8/fp16 ratio; fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements
            of 16 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit'
        elementwise:
          value: 0.3218
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements
            of 16 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit'
        grid_sample:
          value: 0.02
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc, precisions
            fp16, int8, devices QCS8450 (Proxy))
        matmul:
          value: 0.2488
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16
            models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit'
        reduction:
          value: 0.2162
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements
            of 16 models (xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 1.181
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          7 held-out models never in the fit; share of a prediction up to 61%
      int8:
        value: 1.867
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          7 held-out models never in the fit; share of a prediction up to 44%
    weight_memory_efficiency:
      fp16:
        value: 0.8519
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          7 held-out models never in the fit; share of a prediction up to 32%
      int8:
        value: 1.21
        provenance: measured
        source: fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
          runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
          7 held-out models never in the fit; share of a prediction up to 31%
    latency_error_band:
      low:
        value: 0.74
        provenance: measured
        source: 'measured / predicted latency of the 11 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          googlenet, resnet18, resnext101, wideresnet50): median |error| 9.6 %, worst x1.43; at least +-10%'
      high:
        value: 1.43
        provenance: measured
        source: 'measured / predicted latency of the 11 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
          googlenet, resnet18, resnext101, wideresnet50): median |error| 9.6 %, worst x1.43; at least +-10%'
    fit:
      date: '2026-12-21'
      files:
      - device_profiles/measurements/aihub_v0.46.1.csv
      selection: xr2_gen2/npu, runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy)
      method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out
        over the training models: {''sequential 1e-05'': 0.1261, ''sequential 0.0001'': 0.1402, ''sequential 0.001'': 0.1263,
        ''sequential 0.01'': 0.1259, ''critical_path 1e-05'': 0.1683, ''critical_path 0.0001'': 0.1501, ''critical_path 0.001'':
        0.1288, ''critical_path 0.01'': 0.1132}), tie weight 1.0; parameters under 2% of every prediction kept at the prior'
      train_models:
      - densenet121
      - efficientnet_b4
      - efficientnet_v2_s
      - inception_v3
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
      - resnet18
      - resnext101
      - wideresnet50
      not_identified:
      - fp16/data_movement
      - fp16/depthwise_conv
      - fp16/elementwise
      - fp16/reduction
      train_error:
        n: 26
        median_abs_error_pct: 6.65
        max_abs_error_pct: 50.41
        worst_factor: 1.52
        within_1_5x: 24
        within_25pct: 24
        band_low: 0.6649
        band_high: 1.52
      held_out_error:
        n: 11
        median_abs_error_pct: 9.617
        max_abs_error_pct: 35.17
        worst_factor: 1.431
        within_1_5x: 11
        within_25pct: 9
        band_low: 0.7398
        band_high: 1.431
      held_out:
      - model: resnet18
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.986
        measured_ms: 2.432
        error_pct: -18.3
      - model: resnet18
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.6725
        measured_ms: 0.743
        error_pct: -9.5
      - model: resnext101
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 8.841
        measured_ms: 9.874
        error_pct: -10.5
      - model: resnext101
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 3.157
        measured_ms: 3.877
        error_pct: -18.6
      - model: wideresnet50
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 6.424
        measured_ms: 9.191
        error_pct: -30.1
      - model: wideresnet50
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 2.293
        measured_ms: 2.537
        error_pct: -9.6
      - model: efficientnet_b0
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 3.444
        measured_ms: 3.601
        error_pct: -4.4
      - model: googlenet
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 1.685
        measured_ms: 1.766
        error_pct: -4.6
      - model: googlenet
        precision: int8
        runtime: qnn_dlc
        predicted_ms: 0.5609
        measured_ms: 0.415
        error_pct: 35.2
      - model: convnext_tiny
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 8.896
        measured_ms: 9.628
        error_pct: -7.6
      - model: convnext_base
        precision: fp16
        runtime: qnn_dlc
        predicted_ms: 21.47
        measured_ms: 20.603
        error_pct: 4.2
    schedule:
      value: critical_path
      provenance: measured
      source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.126, critical_path
        0.113); fitted 2026-12-21 by `python -m device_profiles fit` to 26 published measurements of 16 models (xr2_gen2/npu,
        runtime qnn_dlc, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
        7 held-out models never in the fit'
    runtimes:
      tflite:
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
            value: 0.6668
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              7 held-out models never in the fit; share of a prediction up to 8%
          depthwise_conv:
            value: 0.1431
            provenance: estimate
            source: int8/depthwise_conv x the median fp16/int8 ratio of conv, matmul (fp16 depthwise_conv not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
          matmul:
            value: 0.2162
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              7 held-out models never in the fit; share of a prediction up to 61%
          grid_sample:
            value: 0.02
            provenance: estimate
            source: the prior (no measurement exercised it); as used by the fit 2026-12-21 (xr2_gen2/npu, runtime qnn_dlc,
              precisions fp16, int8, devices QCS8450 (Proxy))
          elementwise:
            value: 0.284
            provenance: estimate
            source: int8/elementwise x the median fp16/int8 ratio of conv, matmul (fp16 elementwise not identified by the
              measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450
              (Proxy))
          reduction:
            value: 0.1908
            provenance: estimate
            source: int8/reduction x the median fp16/int8 ratio of conv, matmul (fp16 reduction not identified by the measurements);
              as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy))
          data_movement:
            value: 0.2862
            provenance: estimate
            source: int8/data_movement x the median fp16/int8 ratio of conv, matmul (fp16 data_movement not identified by
              the measurements); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices
              QCS8450 (Proxy))
        dispatch_overhead_us:
          value: 2.076
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit; share of a prediction up to 18%
        inference_overhead_us:
          value: 1005.0
          provenance: measured
          source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit; share of a prediction up to 72%
        precision_overheads:
          int8:
            inference_overhead_us:
              value: 219.2
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit; share of a prediction up to 57%
            dispatch_overhead_us:
              value: 1.807
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit; share of a prediction up to 45%
        precision_efficiency:
          int8:
            conv:
              value: 0.7472
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit; share of a prediction up to 16%
            data_movement:
              value: 0.319
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements
                of 16 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit'
            depthwise_conv:
              value: 0.1595
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/depthwise_conv
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements
                of 16 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit'
            elementwise:
              value: 0.3165
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/elementwise
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements
                of 16 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit'
            grid_sample:
              value: 0.02
              provenance: estimate
              source: the prior (no measurement exercised it); as used by the fit 2026-12-24 (xr2_gen2/npu, runtime tflite,
                precisions fp16, int8, devices QCS8450 (Proxy))
            matmul:
              value: 0.2288
              provenance: measured
              source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
                runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit; share of a prediction up to 70%
            reduction:
              value: 0.2127
              provenance: estimate
              source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/reduction
                x the fitted int8/fp16 ratio; fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements
                of 16 models (xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
                7 held-out models never in the fit'
        memory_efficiency:
          fp16:
            value: 1.293
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              7 held-out models never in the fit; share of a prediction up to 58%
          int8:
            value: 1.985
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              7 held-out models never in the fit; share of a prediction up to 44%
        weight_memory_efficiency:
          fp16:
            value: 0.7549
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              7 held-out models never in the fit; share of a prediction up to 36%
          int8:
            value: 1.265
            provenance: measured
            source: fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
              runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
              7 held-out models never in the fit; share of a prediction up to 29%
        latency_error_band:
          low:
            value: 0.855
            provenance: measured
            source: 'measured / predicted latency of the 11 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              googlenet, resnet18, resnext101, wideresnet50): median |error| 8.1 %, worst x1.30; at least +-10%'
          high:
            value: 1.3
            provenance: measured
            source: 'measured / predicted latency of the 11 held-out measurements (convnext_base, convnext_tiny, efficientnet_b0,
              googlenet, resnet18, resnext101, wideresnet50): median |error| 8.1 %, worst x1.30; at least +-10%'
        fit:
          date: '2026-12-24'
          files:
          - device_profiles/measurements/aihub_v0.46.1.csv
          selection: xr2_gen2/npu, runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy)
          method: 'Huber IRLS Gauss-Newton on log latency, schedule critical_path, huber 0.1, prior weight 0.01 (chosen by
            leave-one-model-out over the training models: {''sequential 1e-05'': 0.1419, ''sequential 0.0001'': 0.1728, ''sequential
            0.001'': 0.1563, ''sequential 0.01'': 0.1401, ''critical_path 1e-05'': 0.2378, ''critical_path 0.0001'': 0.1839,
            ''critical_path 0.001'': 0.1499, ''critical_path 0.01'': 0.1351}), tie weight 1.0; parameters under 2% of every
            prediction kept at the prior'
          train_models:
          - densenet121
          - efficientnet_b4
          - efficientnet_v2_s
          - inception_v3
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
          - resnet18
          - resnext101
          - wideresnet50
          not_identified:
          - fp16/data_movement
          - fp16/depthwise_conv
          - fp16/elementwise
          - fp16/reduction
          train_error:
            n: 27
            median_abs_error_pct: 8.686
            max_abs_error_pct: 45.79
            worst_factor: 1.461
            within_1_5x: 27
            within_25pct: 23
            band_low: 0.6859
            band_high: 1.461
          held_out_error:
            n: 11
            median_abs_error_pct: 8.107
            max_abs_error_pct: 23.06
            worst_factor: 1.3
            within_1_5x: 11
            within_25pct: 11
            band_low: 0.855
            band_high: 1.3
          held_out:
          - model: resnet18
            precision: fp16
            runtime: tflite
            predicted_ms: 2.037
            measured_ms: 2.478
            error_pct: -17.8
          - model: resnet18
            precision: int8
            runtime: tflite
            predicted_ms: 0.6072
            measured_ms: 0.609
            error_pct: -0.3
          - model: resnext101
            precision: fp16
            runtime: tflite
            predicted_ms: 9.042
            measured_ms: 9.84
            error_pct: -8.1
          - model: resnext101
            precision: int8
            runtime: tflite
            predicted_ms: 2.98
            measured_ms: 3.873
            error_pct: -23.1
          - model: wideresnet50
            precision: fp16
            runtime: tflite
            predicted_ms: 6.63
            measured_ms: 8.173
            error_pct: -18.9
          - model: wideresnet50
            precision: int8
            runtime: tflite
            predicted_ms: 2.175
            measured_ms: 2.398
            error_pct: -9.3
          - model: efficientnet_b0
            precision: fp16
            runtime: tflite
            predicted_ms: 3.334
            measured_ms: 3.616
            error_pct: -7.8
          - model: googlenet
            precision: fp16
            runtime: tflite
            predicted_ms: 1.695
            measured_ms: 1.766
            error_pct: -4.0
          - model: googlenet
            precision: int8
            runtime: tflite
            predicted_ms: 0.4983
            measured_ms: 0.426
            error_pct: 17.0
          - model: convnext_tiny
            precision: fp16
            runtime: tflite
            predicted_ms: 8.516
            measured_ms: 8.877
            error_pct: -4.1
          - model: convnext_base
            precision: fp16
            runtime: tflite
            predicted_ms: 20.41
            measured_ms: 19.73
            error_pct: 3.4
        schedule:
          value: critical_path
          provenance: measured
          source: 'chosen by leave-one-model-out over the training models (best mean |log error|: sequential 0.140, critical_path
            0.135); fitted 2026-12-24 by `python -m device_profiles fit` to 27 published measurements of 16 models (xr2_gen2/npu,
            runtime tflite, precisions fp16, int8, devices QCS8450 (Proxy); device_profiles/measurements/aihub_v0.46.1.csv);
            7 held-out models never in the fit'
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
