# Pose before frames/s: a REFINE every 100 ms on a clock, and every 33 ms (the backbone's
# trained cadence) while the hands move faster than 600 mm/s, by the event-based speed
# estimate (see `motion` in runtime/default.yaml), so a held pose never spans a fast movement. On 48 HETER train
# sequences (runtime sweep, docs/runtime.md "Choosing the scheduler"): at 60 Hz MPJPE
# x1.111 of ALWAYS-FULL's at x3.91 its frames/s; at 30 Hz x1.096 at x2.12.
#   python -m runtime run --config runtime/refine_on_speed.yaml ...
scheduler:
  refine_speed_mm_s: 600.0
  refine_activity: null
  max_refine_interval_ms: 100.0
motion:
  activity_finger_gain: null
