# Scheduler settings compared by `python -m runtime sweep --grid runtime/sweep.yaml` (KEYFRAME
# under each, against one ALWAYS-FULL run of runtime/default.yaml on the same sequences).
# Each entry overrides default.yaml's keys; `defaults` is default.yaml itself (the activity
# trigger with its finger term). Rows on a clock say the trigger is off, the activity rows
# without fingers say the finger term is. The `previous_*` rows start from the thresholds
# default.yaml had before the current checkpoint.
defaults: {}
refine_every_100ms:       # runtime/refine_every_100ms.yaml
  scheduler: {refine_activity: null, max_refine_interval_ms: 100.0}
previous: &previous
  scheduler: {refine_speed_mm_s: 300.0, refine_displacement_mm: 15.0, max_refine_interval_ms: 200.0,
              max_keyframe_interval_ms: 200.0, refresh_gate: false, refine_activity: null}
previous_model_frames:
  <<: *previous
  classifier: {frames: model}
previous_extrapolate:
  <<: *previous
  tracker: {method: extrapolate}
previous_keyframes_15hz:
  scheduler: {refine_speed_mm_s: 300.0, refine_displacement_mm: 15.0, max_refine_interval_ms: 200.0,
              max_keyframe_interval_ms: 66.0, refresh_gate: false, refine_activity: null}
refine_on_speed:          # runtime/refine_on_speed.yaml
  scheduler: {refine_speed_mm_s: 600.0, refine_activity: null, max_refine_interval_ms: 100.0}
refine_on_speed_900:
  scheduler: {refine_speed_mm_s: 900.0, refine_activity: null, max_refine_interval_ms: 100.0}
no_refresh_gate:
  scheduler: {refresh_gate: false, refine_activity: null, max_refine_interval_ms: 100.0}
refine_every_133ms:
  scheduler: {max_refine_interval_ms: 133.0, refine_activity: null}
refine_every_67ms:
  scheduler: {max_refine_interval_ms: 67.0, refine_activity: null}
# Gesture-aware: REFINE also while the classifier's top-2 margin is under the threshold.
gesture_margin_02:
  scheduler: {refine_gesture_margin: 0.2, refine_activity: null, max_refine_interval_ms: 100.0}
gesture_margin_04:
  scheduler: {refine_gesture_margin: 0.4, refine_activity: null, max_refine_interval_ms: 100.0}
every_133ms_gesture_margin_03:
  scheduler: {max_refine_interval_ms: 133.0, refine_gesture_margin: 0.3, refine_activity: null}
# Fewer model frames while the hands are still, every model frame while they move.
speed_600_every_200ms:
  scheduler: {refine_speed_mm_s: 600.0, max_refine_interval_ms: 200.0, refine_activity: null}
speed_400_every_200ms:
  scheduler: {refine_speed_mm_s: 400.0, max_refine_interval_ms: 200.0, refine_activity: null}
speed_600_every_133ms:
  scheduler: {refine_speed_mm_s: 600.0, max_refine_interval_ms: 133.0, refine_activity: null}
speed_900_every_133ms:
  scheduler: {refine_speed_mm_s: 900.0, max_refine_interval_ms: 133.0, refine_activity: null}
every_133ms_gesture_margin_05:
  scheduler: {max_refine_interval_ms: 133.0, refine_gesture_margin: 0.5, refine_activity: null}
refine_on_speed_1200:
  scheduler: {refine_speed_mm_s: 1200.0, refine_activity: null, max_refine_interval_ms: 100.0}
refine_on_speed_1500:
  scheduler: {refine_speed_mm_s: 1500.0, refine_activity: null, max_refine_interval_ms: 100.0}
refine_on_speed_2000:
  scheduler: {refine_speed_mm_s: 2000.0, refine_activity: null, max_refine_interval_ms: 100.0}
# REFINE once the estimated hand travel since the last one passes a threshold (the speed
# estimate integrated), with a longer clock behind it.
travel_10_every_200ms:
  scheduler: {refine_displacement_mm: 10.0, max_refine_interval_ms: 200.0, refine_activity: null}
travel_20_every_200ms:
  scheduler: {refine_displacement_mm: 20.0, max_refine_interval_ms: 200.0, refine_activity: null}
travel_30_every_200ms:
  scheduler: {refine_displacement_mm: 30.0, max_refine_interval_ms: 200.0, refine_activity: null}
travel_20_every_133ms:
  scheduler: {refine_displacement_mm: 20.0, max_refine_interval_ms: 133.0, refine_activity: null}
travel_40_every_300ms:
  scheduler: {refine_displacement_mm: 40.0, max_refine_interval_ms: 300.0, refine_activity: null}
# The same with a wider box for the speed estimate: between model frames the box sits on
# the held keypoints, and a hand that moves leaves it.
travel_40_margin_60:
  scheduler: {refine_displacement_mm: 40.0, max_refine_interval_ms: 1000.0, refine_activity: null}
  motion: {margin_px: 60}
travel_50_margin_100:
  scheduler: {refine_displacement_mm: 50.0, max_refine_interval_ms: 1000.0, refine_activity: null}
  motion: {margin_px: 100}
# REFINE once the events near the hands since the last one add up (runtime/refine_on_activity.yaml),
# with a REFINE at least every second behind it.
activity_7:
  scheduler: {refine_activity: 7.0, max_refine_interval_ms: 1000.0}
  motion: {activity_finger_gain: null}
activity_8:
  scheduler: {refine_activity: 8.0, max_refine_interval_ms: 1000.0}
  motion: {activity_finger_gain: null}
refine_on_activity:       # runtime/refine_on_activity.yaml
  scheduler: {refine_activity: 8.5, max_refine_interval_ms: 1000.0}
  motion: {activity_finger_gain: null}
activity_8_every_300ms:
  scheduler: {refine_activity: 8.0, max_refine_interval_ms: 300.0}
  motion: {activity_finger_gain: null}
activity_8_margin_20:
  scheduler: {refine_activity: 8.0, max_refine_interval_ms: 1000.0}
  motion: {activity_margin_px: 20, activity_finger_gain: null}
activity_8_margin_50:
  scheduler: {refine_activity: 8.0, max_refine_interval_ms: 1000.0}
  motion: {activity_margin_px: 50, activity_finger_gain: null}
# The same, with a finger's events weighing as its hand's (`motion.activity_finger_gain`): a
# finger that moves while the hand is still can fire it too (`defaults`: gain 0.5, 14).
finger_0.5_activity_11:
  scheduler: {refine_activity: 11.0, max_refine_interval_ms: 1000.0}
  motion: {activity_finger_gain: 0.5}
finger_1_activity_14:
  scheduler: {refine_activity: 14.0, max_refine_interval_ms: 1000.0}
  motion: {activity_finger_gain: 1.0}
finger_1_activity_18:
  scheduler: {refine_activity: 18.0, max_refine_interval_ms: 1000.0}
  motion: {activity_finger_gain: 1.0}
# Gesture-aware settings on top of the defaults (the activity trigger with its finger term).
defaults_gesture_margin_02:
  scheduler: {refine_gesture_margin: 0.2}
defaults_gesture_margin_04:
  scheduler: {refine_gesture_margin: 0.4}
defaults_gesture_margin_06:
  scheduler: {refine_gesture_margin: 0.6}
defaults_model_frames:
  classifier: {frames: model}
