"""The whole toolchain on the embedded default in one command, ending in `report.md`."""
from .report import budget_figure, device_rows, hand_speed_mm_s, skeleton_figure, timeline_figure, variant_rows
from .steps import Plan, Step, StepError, build_plan, profile_steps, run_step, run_steps

__all__ = ["Plan", "Step", "StepError", "budget_figure", "build_plan", "device_rows", "hand_speed_mm_s",
           "profile_steps", "run_step", "run_steps", "skeleton_figure", "timeline_figure", "variant_rows"]
