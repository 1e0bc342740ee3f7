# For 30 Hz output: REFINE also every 33 ms (the backbone's trained cadence) while the
# hands move faster than 600 mm/s, by the event-based speed estimate (see `motion` in
# runtime/default.yaml), so a held pose never spans a fast movement. Figures in
# runtime/default.yaml's scheduler comment.
#   python -m runtime run --config runtime/refine_on_speed.yaml --rate 30 ...
scheduler:
  refine_speed_mm_s: 600.0
