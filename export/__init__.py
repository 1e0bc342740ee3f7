"""torch -> ONNX export of the three deployment graphs, parity proofs, and the deployment bundle."""
from .bundle import write_bundle
from .graphs import OPSET, export_graph, graph_specs
from .parity import ParityError, format_parity
from .verify import BundleError, verify_bundle

__all__ = ["OPSET", "BundleError", "ParityError", "export_graph", "format_parity", "graph_specs", "verify_bundle",
           "write_bundle"]
