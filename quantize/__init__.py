"""INT8 / FP16 variants of a bundle's graphs behind an accuracy gate on the task.

numpy, onnx, onnxruntime, events, hands and calibration only: never torch.
"""
from .core import quantize_bundle
from .errors import CalibrationDataError, GateError, QuantizeError
from .evaluation import task_metrics
from .gate import Gate
from .options import GRAPHS, PRECISIONS, RECIPES, Options
from .record import format_table

__all__ = ["GRAPHS", "PRECISIONS", "RECIPES", "CalibrationDataError", "Gate", "GateError", "Options",
           "QuantizeError", "format_table", "quantize_bundle", "task_metrics"]
