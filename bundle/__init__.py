"""The deployment bundle's format, owned here: the versioned manifest (read, write,
verify), variants and the choice per target unit, the ONNX Runtime session factory,
conformance vectors and the tolerance rule, and the engine that runs a bundle's graphs.

numpy, onnx, onnxruntime and the project's torch-free events, hands and calibration
packages only: never torch, model, export or sim.
"""
from .engine import (BACKBONE_OUTPUTS, REFINER_OUTPUTS, Bundle, Engine, Preprocessing, SequenceRun, clip_windows,
                     open_bundle, run_full, sequence_logits)
from .manifest import (FP32, GRAPHS, MANIFEST, PLAN_CONFIG, SCHEMA_VERSION, UNITS, BundleError, bundle_files,
                       classifier_frames, graph_entry, is_bundle, planned_config, read_manifest, record_plan,
                       resolve_variant, unit_kind, validate, verify, verify_unless, write_manifest)
from .session import PROVIDERS, make_session, provider_unit, resolve_providers
from .vectors import (MM_TOLERANCE, NORMALIZED_TOLERANCE, PERTURB_CONF, PERTURB_PX, SENSITIVITY_SAFETY,
                      TOLERANCE_RULE, Agreement, agreement, check_graph_vectors, feeds, output_tolerance, read_vectors, write_vectors)

__all__ = ["BACKBONE_OUTPUTS", "REFINER_OUTPUTS", "Bundle", "Engine", "Preprocessing", "SequenceRun", "clip_windows",
           "open_bundle", "run_full", "sequence_logits", "FP32", "GRAPHS", "MANIFEST", "SCHEMA_VERSION", "UNITS",
           "BundleError", "bundle_files", "classifier_frames", "graph_entry", "is_bundle", "PLAN_CONFIG", "planned_config",
           "read_manifest", "record_plan", "resolve_variant", "unit_kind", "validate", "verify",
           "verify_unless", "write_manifest", "PROVIDERS", "make_session", "provider_unit", "resolve_providers", "MM_TOLERANCE",
           "NORMALIZED_TOLERANCE", "PERTURB_CONF", "PERTURB_PX", "SENSITIVITY_SAFETY", "TOLERANCE_RULE", "Agreement",
           "agreement", "check_graph_vectors", "feeds", "output_tolerance", "read_vectors", "write_vectors"]
