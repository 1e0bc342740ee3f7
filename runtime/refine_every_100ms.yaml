# A REFINE every 100 ms on a clock, whatever the hands do (the default before the activity
# trigger). On the unseen seed (docs/runtime.md "On the unseen seed") it is as fast as the
# defaults at 60 Hz and slower at 30 Hz, with worse poses; its gestures are within chance
# of theirs. Its REFINEs are evenly spaced, so a live stream on a host that falls behind it
# drops fewer frames (docs/runtime.md "Live inputs"); it needs no event count near the hands.
#   python -m runtime run --config runtime/refine_every_100ms.yaml ...
scheduler:
  refine_activity: null
  max_refine_interval_ms: 100.0
motion:
  activity_finger_gain: null
