"""The lean on-device pipeline. Never imports torch: numpy, onnxruntime, opencv, python-can only."""
from .conformance import ConformanceError, ConformanceRow, format_rows, run_conformance

__all__ = ["ConformanceError", "ConformanceRow", "format_rows", "run_conformance"]
