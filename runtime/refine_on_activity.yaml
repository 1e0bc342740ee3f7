# Frames/s before gestures: the defaults' activity trigger without its finger term (the
# hands' events alone, `motion.activity_finger_gain` off) at a lower threshold. Chosen on 48
# HETER train sequences (runtime sweep, docs/runtime.md "Choosing the scheduler"); on the
# unseen seed it is faster than the defaults and worse on Top-1 (docs/runtime.md "On the
# unseen seed").
#   python -m runtime run --config runtime/refine_on_activity.yaml ...
scheduler:
  refine_activity: 8.5
  max_refine_interval_ms: 1000.0
motion:
  activity_finger_gain: null
