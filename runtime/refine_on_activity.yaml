# Pose and frames/s before gestures: a REFINE once the events near the hands since the last
# one add up (`scheduler.refine_activity` in runtime/default.yaml), at least every second,
# instead of every 100 ms. REFINEs go where the hands move, so fewer run while they are still.
# Chosen on 48 HETER train sequences (runtime sweep, docs/runtime.md "Choosing the
# scheduler"); on the unseen seed it is better than the defaults on frames/s and MPJPE and
# worse on Top-1 (docs/runtime.md "On the unseen seed").
#   python -m runtime run --config runtime/refine_on_activity.yaml ...
scheduler:
  refine_activity: 8.5
  max_refine_interval_ms: 1000.0
