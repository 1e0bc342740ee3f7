# NVIDIA Jetson Orin Nano 8 GB: device profile (see device_profiles/schema.py for the layout).
# Units cpu, gpu_vulkan fitted by `python -m device_profiles fit` to device_profiles/measurements/ncnn_benchmark.csv.
name: jetson_orin_nano_8gb
display_name: NVIDIA Jetson Orin Nano 8 GB
kind: devkit
process_node_nm:
  value: 8
  provenance: official
  source: Samsung 8 nm (vendor datasheet)
compute_units:
  cpu:
    peak_ops_per_s:
      fp32:
        value: 144000000000.0
        provenance: estimate
        source: 6 x A78AE (vendor datasheet) @1.5 GHz x 16 FLOP/cycle (arithmetic)
      fp16:
        value: 288000000000.0
        provenance: estimate
        source: fp32 x 2 (Armv8.2 fp16 NEON on the A78AE)
      int8:
        value: 576000000000.0
        provenance: estimate
        source: fp32 x 4 (SDOT)
    efficiency:
      conv:
        value: 1.512
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
          runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 90%
      depthwise_conv:
        value: 0.15
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
          ncnn, precisions fp16, int8, devices Jetson Orin Nano)
      matmul:
        value: 3.93
        provenance: estimate
        source: int8/matmul x the median fp16/int8 ratio of conv, elementwise (fp16 matmul not identified by the measurements);
          as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin
          Nano)
      grid_sample:
        value: 0.05
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
          ncnn, precisions fp16, int8, devices Jetson Orin Nano)
      elementwise:
        value: 0.1206
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
          runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 6%
      reduction:
        value: 0.4625
        provenance: estimate
        source: int8/reduction x the median fp16/int8 ratio of conv, elementwise (fp16 reduction not identified by the measurements);
          as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin
          Nano)
      data_movement:
        value: 0.7696
        provenance: estimate
        source: int8/data_movement x the median fp16/int8 ratio of conv, elementwise (fp16 data_movement not identified by
          the measurements); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8,
          devices Jetson Orin Nano)
    dispatch_overhead_us:
      value: 2.469
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
        runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv); 4
        held-out models never in the fit; share of a prediction up to 7%
    inference_overhead_us:
      value: 2790.0
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
        runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv); 4
        held-out models never in the fit; share of a prediction up to 62%
    precision_overheads:
      int8:
        inference_overhead_us:
          value: 100.0
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
            ncnn, precisions fp16, int8, devices Jetson Orin Nano)
        dispatch_overhead_us:
          value: 68.56
          provenance: measured
          source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
            runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit; share of a prediction up to 53%
    precision_efficiency:
      int8:
        conv:
          value: 0.626
          provenance: measured
          source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
            runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit; share of a prediction up to 87%
        data_movement:
          value: 0.3188
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/data_movement
            x the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        depthwise_conv:
          value: 0.15
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
            ncnn, precisions fp16, int8, devices Jetson Orin Nano)
        elementwise:
          value: 0.04995
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 2%): set by its tie to fp16/elementwise
            x the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        grid_sample:
          value: 0.05
          provenance: estimate
          source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
            ncnn, precisions fp16, int8, devices Jetson Orin Nano)
        matmul:
          value: 1.628
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 0%): set by its tie to fp16/matmul x the
            fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7
            models (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
        reduction:
          value: 0.1916
          provenance: estimate
          source: 'not identified by the measurements (share of a prediction up to 1%): set by its tie to fp16/reduction x
            the fitted int8/fp16 ratio; fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements
            of 7 models (jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
            4 held-out models never in the fit'
    memory_efficiency:
      fp16:
        value: 0.3147
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
          runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 39%
      int8:
        value: 3.333
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
          ncnn, precisions fp16, int8, devices Jetson Orin Nano)
    weight_memory_efficiency:
      fp16:
        value: 1.0
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/cpu, runtime
          ncnn, precisions fp16, int8, devices Jetson Orin Nano)
      int8:
        value: 0.1771
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 11 published measurements of 7 models (jetson_orin_nano_8gb/cpu,
          runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 11%
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 12.2 %, worst x1.74; at least +-10%'
      high:
        value: 1.74
        provenance: measured
        source: 'measured / predicted latency of the 6 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 12.2 %, worst x1.74; at least +-10%'
    fit:
      date: '2026-12-17'
      files:
      - device_profiles/measurements/ncnn_benchmark.csv
      selection: jetson_orin_nano_8gb/cpu, runtime ncnn, precisions fp16, int8, devices Jetson Orin Nano
      method: 'Huber IRLS Gauss-Newton on log latency, huber 0.1, prior weight 1e-05 (chosen by leave-one-model-out over the
        training models: {''1e-05'': 0.2874, ''0.0001'': 0.2927, ''0.001'': 0.3514, ''0.01'': 0.3675}), tie weight 1.0; parameters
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
      - call int8
      - fp16/data_movement
      - fp16/depthwise_conv
      - fp16/matmul
      - fp16/reduction
      - memory int8
      - weights fp16
      train_error:
        n: 11
        median_abs_error_pct: 1.489
        max_abs_error_pct: 39.01
        worst_factor: 1.64
        within_1_5x: 10
        within_25pct: 9
        band_low: 0.7607
        band_high: 1.64
      held_out_error:
        n: 6
        median_abs_error_pct: 12.17
        max_abs_error_pct: 42.48
        worst_factor: 1.738
        within_1_5x: 4
        within_25pct: 4
        band_low: 0.9
        band_high: 1.738
      held_out:
      - model: ncnn_mobilenet
        precision: fp16
        runtime: ncnn
        predicted_ms: 6.441
        measured_ms: 6.96
        error_pct: -7.5
      - model: ncnn_mobilenet
        precision: int8
        runtime: ncnn
        predicted_ms: 5.903
        measured_ms: 5.91
        error_pct: -0.1
      - model: ncnn_mnasnet
        precision: fp16
        runtime: ncnn
        predicted_ms: 5.965
        measured_ms: 5.43
        error_pct: 9.9
      - model: ncnn_googlenet
        precision: fp16
        runtime: ncnn
        predicted_ms: 11.19
        measured_ms: 19.45
        error_pct: -42.5
      - model: ncnn_googlenet
        precision: int8
        runtime: ncnn
        predicted_ms: 15.11
        measured_ms: 17.67
        error_pct: -14.5
      - model: ncnn_alexnet
        precision: fp16
        runtime: ncnn
        predicted_ms: 7.78
        measured_ms: 12.27
        error_pct: -36.6
  gpu:
    peak_ops_per_s:
      fp32:
        value: 1280000000000.0
        provenance: estimate
        source: 1024 Ampere CUDA cores (datasheet) x 2 FLOP x 625 MHz
      fp16:
        value: 10000000000000.0
        provenance: estimate
        source: dense tensor-core fp16 = int8 / 2
      int8:
        value: 20000000000000.0
        provenance: estimate
        source: 40 TOPS sparse INT8 (vendor datasheet) / 2 for dense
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
  gpu_vulkan:
    peak_ops_per_s:
      fp32:
        value: 1280000000000.0
        provenance: estimate
        source: 1024 Ampere CUDA cores (datasheet) x 2 FLOP x 625 MHz
      fp16:
        value: 2560000000000.0
        provenance: estimate
        source: 'CUDA-core fp16 (packed half) = fp32 x 2: what a Vulkan compute shader reaches without tensor-core extensions
          (ncnn)'
    efficiency:
      conv:
        value: 0.6082
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 7 published measurements of 7 models (jetson_orin_nano_8gb/gpu_vulkan,
          runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 82%
      depthwise_conv:
        value: 0.1016
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 7 published measurements of 7 models (jetson_orin_nano_8gb/gpu_vulkan,
          runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 5%
      matmul:
        value: 0.45
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/gpu_vulkan, runtime
          ncnn vulkan, precisions fp16, devices Jetson Orin Nano)
      grid_sample:
        value: 0.1
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/gpu_vulkan, runtime
          ncnn vulkan, precisions fp16, devices Jetson Orin Nano)
      elementwise:
        value: 0.6
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/gpu_vulkan, runtime
          ncnn vulkan, precisions fp16, devices Jetson Orin Nano)
      reduction:
        value: 0.3
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/gpu_vulkan, runtime
          ncnn vulkan, precisions fp16, devices Jetson Orin Nano)
      data_movement:
        value: 0.5
        provenance: estimate
        source: the prior (no measurement exercised it); as used by the fit 2026-12-17 (jetson_orin_nano_8gb/gpu_vulkan, runtime
          ncnn vulkan, precisions fp16, devices Jetson Orin Nano)
    dispatch_overhead_us:
      value: 45.05
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 7 published measurements of 7 models (jetson_orin_nano_8gb/gpu_vulkan,
        runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
        4 held-out models never in the fit; share of a prediction up to 94%
    inference_overhead_us:
      value: 109.8
      provenance: measured
      source: fitted 2026-12-17 by `python -m device_profiles fit` to 7 published measurements of 7 models (jetson_orin_nano_8gb/gpu_vulkan,
        runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
        4 held-out models never in the fit; share of a prediction up to 5%
    memory_efficiency:
      fp16:
        value: 3.323
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 7 published measurements of 7 models (jetson_orin_nano_8gb/gpu_vulkan,
          runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 3%
    weight_memory_efficiency:
      fp16:
        value: 1.196
        provenance: measured
        source: fitted 2026-12-17 by `python -m device_profiles fit` to 7 published measurements of 7 models (jetson_orin_nano_8gb/gpu_vulkan,
          runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano; device_profiles/measurements/ncnn_benchmark.csv);
          4 held-out models never in the fit; share of a prediction up to 13%
    latency_error_band:
      low:
        value: 0.9
        provenance: measured
        source: 'measured / predicted latency of the 4 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 18.6 %, worst x2.80; at least +-10%'
      high:
        value: 2.8
        provenance: measured
        source: 'measured / predicted latency of the 4 held-out measurements (ncnn_alexnet, ncnn_googlenet, ncnn_mnasnet,
          ncnn_mobilenet): median |error| 18.6 %, worst x2.80; at least +-10%'
    fit:
      date: '2026-12-17'
      files:
      - device_profiles/measurements/ncnn_benchmark.csv
      selection: jetson_orin_nano_8gb/gpu_vulkan, runtime ncnn vulkan, precisions fp16, devices Jetson Orin Nano
      method: 'Huber IRLS Gauss-Newton on log latency, huber 0.1, prior weight 0.01 (chosen by leave-one-model-out over the
        training models: {''1e-05'': 0.3268, ''0.0001'': 0.3098, ''0.001'': 0.3115, ''0.01'': 0.2589}), tie weight 1.0; parameters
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
        n: 7
        median_abs_error_pct: 6.814
        max_abs_error_pct: 52.21
        worst_factor: 2.093
        within_1_5x: 6
        within_25pct: 6
        band_low: 0.8037
        band_high: 2.093
      held_out_error:
        n: 4
        median_abs_error_pct: 18.57
        max_abs_error_pct: 64.29
        worst_factor: 2.801
        within_1_5x: 3
        within_25pct: 3
        band_low: 0.9
        band_high: 2.801
      held_out:
      - model: ncnn_mobilenet
        precision: fp16
        runtime: ncnn vulkan
        predicted_ms: 2.34
        measured_ms: 2.97
        error_pct: -21.2
      - model: ncnn_mnasnet
        precision: fp16
        runtime: ncnn vulkan
        predicted_ms: 3.629
        measured_ms: 3.7
        error_pct: -1.9
      - model: ncnn_googlenet
        precision: fp16
        runtime: ncnn vulkan
        predicted_ms: 6.036
        measured_ms: 7.18
        error_pct: -15.9
      - model: ncnn_alexnet
        precision: fp16
        runtime: ncnn vulkan
        predicted_ms: 3.056
        measured_ms: 8.56
        error_pct: -64.3
default_unit:
  fp32: gpu
  fp16: gpu
  int8: gpu
memory_bandwidth_gb_s:
  value: 68
  provenance: official
  source: 68 GB/s LPDDR5 (vendor datasheet)
ram_for_model_mb:
  value: 2048
  provenance: estimate
  source: quarter of 8 GB
power_budget_w:
  value: 7.0
  provenance: official
  source: 'lowest power mode 7 W (vendor datasheet: 7-15 W)'
target_pose_rate_hz:
  value: 60
  provenance: estimate
  source: tethered development target
latency_budget_ms:
  value: 16.7
  provenance: estimate
  source: one frame at 60 Hz
sustained_thermal_factor:
  value: 0.85
  provenance: estimate
  source: fanned devkit
energy:
  scaling: 'Horowitz ISSCC 2014 45 nm figures (1 MAC = mult + add = 2 ops; DRAM 1.3-2.6 nJ per 64-bit read, midpoint) scaled
    linearly with process node: E(node) = E(45 nm) x node / 45 = x 0.178 at 8 nm (estimate; dynamic energy ~ C V^2, C ~ feature
    size, V nearly flat below 28 nm)'
  per_op_pj:
    fp32:
      value: 0.40889
      provenance: estimate
      source: Horowitz 45 nm fp32 (2.300 pJ/op) x 0.178
    fp16:
      value: 0.13333
      provenance: estimate
      source: Horowitz 45 nm fp16 (0.750 pJ/op) x 0.178
    int8:
      value: 0.02044
      provenance: estimate
      source: Horowitz 45 nm int8 (0.115 pJ/op) x 0.178
  per_byte_pj:
    value: 43.333
    provenance: estimate
    source: 'Horowitz 45 nm DRAM 244 pJ/B x 0.178; every byte a node reads or writes counted as DRAM traffic (upper bound:
      caches keep some on chip)'
latency_error_band:
  low:
    value: 0.333
    provenance: estimate
    source: 'units without a measured band (gpu): not measured, x1/3-x3 assumed as for the unfitted profiles (DESIGN.md section
      9)'
  high:
    value: 3.0
    provenance: estimate
    source: 'units without a measured band (gpu): not measured, x1/3-x3 assumed as for the unfitted profiles (DESIGN.md section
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
