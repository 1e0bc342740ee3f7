# Runtime settings (python -m runtime run --config FILE overrides any of these keys).
#
# Output rate and model cadence. The backbone's gate (its memory of the previous frame)
# was trained on frames 33 ms apart; every backbone call is given the LNES of the window
# one LNES length before (`scheduler.refresh_gate`), so ALWAYS-FULL is as accurate at 60 Hz
# as at 30 Hz (456 HETER test sequences of seed 3, demo checkpoint: 47.11 and 47.12 mm).
# The model tiers run at most every `model_interval_ms`; the frames in between are TRACK
# frames. `python -m runtime bench` prints both 30 and 60 Hz.
rate_hz: 60.0              # output frames per second
dt_us: null                # LNES window; null = the bundle's manifest (input.lnes.dt_us): windows overlap at 60 Hz
threads: 1                 # ONNX Runtime intra-op threads per session
mode: keyframe             # keyframe | full (every tier every frame, for comparison)
scheduler:
  # Between model frames the hands' centroids move under a pixel: what a held pose misses is
  # the fingers, which only the network sees, so where REFINEs go sets both cost and
  # accuracy. Default: a REFINE once the events near the hands since the last one add up
  # (`refine_activity`, a finger's events weighing as its hand's), at least every second;
  # chosen on a validation seed (docs/runtime.md "Choosing the scheduler"). A REFINE every
  # 100 ms instead (runtime/refine_every_100ms.yaml) is as fast at 60 Hz, slower at 30 Hz,
  # with worse poses. `runtime headroom` says how far any placement of REFINEs could go.
  # KEYFRAME (backbone, triangulation plus the last REFINE's correction) does not pay with
  # this model: its triangulation is 3x worse.
  model_interval_ms: 33.0      # no KEYFRAME / REFINE sooner than this after the last (the gate's trained cadence)
  min_history_ms: 25.0         # no model tier until events span this long (the first 60 Hz frame has 17 ms: empty frame)
  track_confidence_min: 0.35   # mean tracking confidence below this -> KEYFRAME
  max_keyframe_interval_ms: 1000.0 # a KEYFRAME at least this often
  refine_speed_mm_s: null      # smoothed hand-speed estimate (see `motion`) above this -> REFINE (null: off)
  refine_displacement_mm: null # estimated hand travel since the last REFINE above this -> REFINE (null: off)
  # With both null the speed is not estimated (reported as null); the interval bounds staleness.
  # Event activity near the hands since the last REFINE above this -> REFINE (null: off):
  # sqrt(events/s) x s of the events in each hand's box (`motion.activity_margin_px`) less
  # the background, the busier hand's, summed frame by frame.
  refine_activity: 14.0
  refine_confidence_min: 0.25  # mean 2D confidence of a KEYFRAME below this -> REFINE
  max_refine_interval_ms: 1000.0   # a REFINE at least this often (while still, the pose is refreshed this often)
  # The classifier's last top-1 minus top-2 probability below this -> REFINE: an unsure
  # gesture gets fresh keypoints rather than held ones (null: off).
  refine_gesture_margin: null
  speed_smoothing_ms: 50.0     # time constant of the speed estimate's exponential smoothing
  # The backbone's gate was trained with the previous frame's LNES (one LNES window, 33 ms,
  # earlier). true: unless the last backbone call was that window, feed it the LNES of the
  # window before this one (one more LNES: after TRACK frames, and every frame of
  # ALWAYS-FULL at 60 Hz); false: the last backbone call's, however old or new.
  refresh_gate: true
motion:
  # Hand speed from the events alone (no model, no LK): a moving edge sweeps pixels, a
  # still hand makes almost none. Per hand and view, the event pixels in the box around
  # the hand's keypoints, less the image's background (noise) density, over the box
  # perimeter, give the px swept per LNES window; times depth / focal length -> mm/s.
  margin_px: 10            # box around the hand's keypoints, model px
  gain: 2.85               # swept px -> hand travel: median GT speed / estimate over moving frames of 48 HETER train sequences (label boxes)
  activity_margin_px: 30   # box around the hand's keypoints for `scheduler.refine_activity`, model px
  # A finger's events per px (less the background) x its hand's box area x this, where it
  # is more than the hand's own count: fingers that move while the hand is still (null: off).
  activity_finger_gain: 0.5
  activity_finger_margin_px: 6  # box around each finger's four keypoints, model px
tracker:
  # extrapolate: each hand moves on from the last model frame at its centroid's smoothed
  # velocity; hold: TRACK keeps the last model pose; lk: pyramidal LK + delta
  # triangulation (measured no better than holding, and ~10 ms a frame).
  method: hold
  velocity_smoothing_ms: 50.0   # time constant of the hand velocity over model frames (extrapolate)
  max_extrapolate_ms: 100.0     # no extrapolation further than this past a model frame (then held)
  window_px: 15            # LK search window side, model px
  levels: 2                # pyramid levels above the base image
  max_error: 1.0           # forward-backward LK error (px) at which a point's fit reaches 0
  max_step_px: 8.0         # a larger LK step per frame is rejected
  density_radius_px: 3     # events counted in this neighbourhood
  density_events: 4        # events in the neighbourhood for full density confidence
  decay: 0.92              # confidence carried per tracked frame
classifier:
  window: null             # T: frames of the window, sampled at `sample_hz`; null = the bundle's (export --frames)
  every: 8                 # S: run every S output frames
  sample_hz: 30.0          # the label rate the classifier was trained at
  enter: 0.6               # probability to start a gesture event (hysteresis high)
  exit: 0.4                # probability below which it ends (hysteresis low)
  hold: 2                  # consecutive runs above `enter` before a gesture starts
  frames: all              # model: only model-tier frames, resampled to sample_hz; all: every output frame
load:
  max_events_per_view: 200000   # per window; beyond it the oldest events of the window are dropped
  silent_us: 100000              # no events in a view for this long -> degraded (monocular)
live:                            # live inputs (fifo:, tcp://, follow:; see runtime/live.py)
  stall_ms: 50.0                 # a view with no bytes this long (wall clock) is not waited for
  degrade_after_ms: 8.0          # a frame that waited longer since its data arrived takes the cheapest tier
  drop_after_ms: 20.0            # ... longer than this, and a newer frame is ready: it is dropped
  max_held_events: 1000000       # per view; beyond it the oldest held events go (counted)
  max_leap_ms: 1000.0            # events further ahead of the view's clock are set aside (a corrupt time word)
  leap_confirm_ms: 250.0         # ... unless the leap lasts this long (wall clock): then it is the new time
  idle_timeout_s: 10.0           # a TCP / followed input with no bytes this long has ended
