# Scheduler settings compared by `python -m runtime sweep --grid runtime/sweep.yaml` (KEYFRAME
# under each, against one ALWAYS-FULL run of runtime/default.yaml on the same sequences).
# Each entry overrides default.yaml's keys; `defaults` is default.yaml itself.
defaults: {}
refresh_gate:
  scheduler: {refresh_gate: true}
model_frames:
  classifier: {frames: model}
extrapolate:
  tracker: {method: extrapolate}
loose:
  scheduler: {refine_speed_mm_s: 450.0, refine_displacement_mm: 25.0, max_refine_interval_ms: 300.0,
              max_keyframe_interval_ms: 300.0}
loose_refresh:
  scheduler: {refine_speed_mm_s: 450.0, refine_displacement_mm: 25.0, max_refine_interval_ms: 300.0,
              max_keyframe_interval_ms: 300.0, refresh_gate: true}
keyframes_15hz:
  scheduler: {max_keyframe_interval_ms: 66.0}
model_10hz:
  scheduler: {model_interval_ms: 100.0, max_refine_interval_ms: 100.0, max_keyframe_interval_ms: 1000.0,
              refine_speed_mm_s: 1.0e+9, refine_displacement_mm: 1.0e+9, refresh_gate: true}
