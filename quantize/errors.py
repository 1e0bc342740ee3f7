"""Errors of the quantization stage; each message names the file, option or figure at fault."""
from __future__ import annotations


class QuantizeError(ValueError):
    """A bundle, dataset or option the quantizer cannot work with."""


class CalibrationDataError(QuantizeError):
    """The calibration data reader has nothing to feed (no sequences, no frames)."""


class GateError(QuantizeError):
    """One or more variants fail the accuracy gate; the message holds their figures."""

    def __init__(self, message: str, results: dict):
        super().__init__(message)
        self.results = results
