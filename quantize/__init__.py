"""INT8 / FP16 variants of a bundle's graphs behind an accuracy gate on the task.

numpy, onnx, onnxruntime, events, hands and calibration only: never torch.
"""
from .core import (
           GRAPHS,
           PRECISIONS,
           RECIPES,
           Options,
           format_table,
           quantize_bundle,
           task_metrics,
)
from .errors import CalibrationDataError, GateError, QuantizeError
from .gate import Gate

__all__ = ["GRAPHS", "PRECISIONS", "RECIPES", "CalibrationDataError", "Gate", "GateError", "Options",
           "QuantizeError", "format_table", "quantize_bundle", "task_metrics"]
