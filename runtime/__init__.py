"""The lean on-device pipeline. Never imports torch: numpy, onnxruntime, opencv, python-can only."""
from bundle import Bundle, BundleError, open_bundle

from .config import ConfigError, RuntimeConfig, load_config
from .conformance import ConformanceRow, format_rows, run_conformance
from .gestures import GestureEvent, Hysteresis
from .pipeline import KEYFRAME, REFINE, TIERS, TRACK, FrameResult, Pipeline
from .replay import ReplayRow, format_replay, replay_recording
from .runner import run_stream
from .sinks import CanSink, CsvSink, JsonlSink, Sink, SinkSet, frame_record, make_sink
from .sources import ArraySource, FileSource, Source, StereoWindow

__all__ = ["ConformanceRow", "format_rows", "run_conformance",
           "Bundle", "BundleError", "open_bundle", "ConfigError", "RuntimeConfig", "load_config",
           "GestureEvent", "Hysteresis", "TRACK", "KEYFRAME", "REFINE", "TIERS",
           "FrameResult", "Pipeline", "ReplayRow", "format_replay", "replay_recording", "run_stream",
           "Sink", "SinkSet", "JsonlSink", "CsvSink", "CanSink", "make_sink", "frame_record",
           "Source", "FileSource", "ArraySource", "StereoWindow"]
