# A REFINE once the events near the hands since the last one add up, a finger's events
# weighing as its whole hand's (`motion.activity_finger_gain`), at least every second. Like
# runtime/refine_on_activity.yaml it puts REFINEs where the hands move; fingers that move
# while the hand is still fire it too, so gestures of finger shape are not held through.
# Chosen on a validation seed (docs/runtime.md "On the unseen seed"); on the unseen seed it
# is faster than the defaults at 30 Hz, with better poses at both rates and Top-1 within
# chance of theirs.
#   python -m runtime run --config runtime/refine_on_fingers.yaml ...
scheduler:
  refine_activity: 14.0
  max_refine_interval_ms: 1000.0
motion:
  activity_finger_gain: 0.5
