# Scheduler settings `python -m device_profiles plan` measures on every variant and rate
# (each overrides runtime/default.yaml's keys, as runtime/sweep.yaml's do): ALWAYS-FULL, and
# KEYFRAME under the defaults (the activity trigger) and under clocks that trade accuracy for
# duty cycle.
always_full:
  mode: full
keyframe: {}
refine_every_100ms:         # runtime/refine_every_100ms.yaml
  scheduler: {refine_activity: null, max_refine_interval_ms: 100.0}
refine_on_speed:            # runtime/refine_on_speed.yaml
  scheduler: {refine_speed_mm_s: 600.0, refine_activity: null, max_refine_interval_ms: 100.0}
refine_every_67ms:
  scheduler: {refine_activity: null, max_refine_interval_ms: 67.0}
refine_every_133ms:
  scheduler: {refine_activity: null, max_refine_interval_ms: 133.0}
