"""torch -> ONNX export of the three deployment graphs, parity proofs, and the deployment bundle
(whose format the `bundle` package owns)."""
from .bundle import write_bundle
from .graphs import OPSET, export_graph, graph_specs
from .parity import ParityError, format_parity

__all__ = ["OPSET", "ParityError", "export_graph", "format_parity", "graph_specs", "write_bundle"]
