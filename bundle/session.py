"""The one ONNX Runtime session factory: every stage that runs a graph opens it here, so
conformance, the quantization gate, export parity and the runtime run it the same way.

Execution providers are asked for by short name (`cpu`, `qnn`, `coreml`, `nnapi`, `cuda`,
`tensorrt`, `xnnpack`, or ONNX Runtime's full name); one this ONNX Runtime build lacks is
dropped with a logged reason, and the CPU provider always closes the list.
"""
from __future__ import annotations

import logging

import onnxruntime as ort

from .manifest import BundleError

log = logging.getLogger(__name__)

PROVIDERS = {"cpu": "CPUExecutionProvider", "qnn": "QNNExecutionProvider", "coreml": "CoreMLExecutionProvider",
             "nnapi": "NnapiExecutionProvider", "cuda": "CUDAExecutionProvider",
             "tensorrt": "TensorrtExecutionProvider", "xnnpack": "XnnpackExecutionProvider"}
# The target unit a provider runs on: the manifest's choice for that unit is what `auto` runs.
PROVIDER_UNIT = {"CPUExecutionProvider": "cpu", "XnnpackExecutionProvider": "cpu", "QNNExecutionProvider": "npu",
                 "NnapiExecutionProvider": "npu", "CoreMLExecutionProvider": "npu", "CUDAExecutionProvider": "gpu",
                 "TensorrtExecutionProvider": "gpu"}


def resolve_providers(names=("cpu",)) -> list[str]:
    """Full provider names this build has, in the asked order, CPU last; the rest logged."""
    available = set(ort.get_available_providers())
    out = []
    for name in names:
        full = PROVIDERS.get(name.lower(), name)
        if full not in PROVIDER_UNIT and full not in available:
            raise BundleError(f"execution provider {name!r}: unknown (known: {', '.join(PROVIDERS)})")
        if full not in available:
            log.warning("execution provider %s: not in this ONNX Runtime build (has %s); falling back to CPU",
                        full, ", ".join(sorted(available)))
        elif full not in out:
            out.append(full)
    if "CPUExecutionProvider" not in out:
        out.append("CPUExecutionProvider")
    return out


def provider_unit(providers: list[str]) -> str:
    """The unit ("cpu", "npu", "gpu") of the first provider."""
    return PROVIDER_UNIT.get(providers[0], "cpu")


def make_session(graph, threads: int = 1, providers=("cpu",), optimize: bool = True,
                 optimized_path: str | None = None) -> ort.InferenceSession:
    """A session on a graph (path, or serialized ModelProto bytes): `threads` intra-op
    threads, one inter-op thread, denormals flushed (saturated sigmoids reach denormal
    floats, which are slow on CPUs and differ between flush settings). optimize=False keeps
    every tensor of the graph (for per-layer diagnosis); optimized_path: where to save the
    graph as ONNX Runtime runs it after its optimisations (for this machine's CPU)."""
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    options.log_severity_level = 3
    options.add_session_config_entry("session.set_denormal_as_zero", "1")
    if not optimize:
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_DISABLE_ALL
    if optimized_path:
        options.optimized_model_filepath = str(optimized_path)
    source = graph if isinstance(graph, bytes) else str(graph)
    try:
        return ort.InferenceSession(source, options, providers=resolve_providers(providers))
    except BundleError:
        raise
    except Exception as err:  # onnxruntime raises its own exception types
        name = "graph bytes" if isinstance(graph, bytes) else graph
        raise BundleError(f"{name}: cannot load the graph ({type(err).__name__}: {err})") from None
