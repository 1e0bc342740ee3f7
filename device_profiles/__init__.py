"""Device profiles for head-mounted targets and a profiler for bundles (or any ONNX graph) on
them, fitted to published on-device measurements (measured.py, fit.py, zoo.py).

    from device_profiles import load_profile, cost_bundle, cost_model, profile_pipeline
    report = profile_pipeline(cost_bundle("out/bundle_small"), load_profile("xr2_gen2"))
    report = profile_pipeline(cost_model("model.onnx", "int8"), load_profile("xr2_gen2"), precision="int8")
"""
from .costs import OP_CLASSES, GraphCost, GraphCostError, NodeCost, graph_cost
from .profiler import BundleError, cost_bundle, cost_model, estimate_graph, format_report, profile_pipeline, verdict
from .schema import DeviceProfile, ProfileError, load_all, load_profile, parse_profile, profile_names

__all__ = ["OP_CLASSES", "GraphCost", "GraphCostError", "NodeCost", "graph_cost", "BundleError", "cost_bundle", "cost_model",
           "estimate_graph", "format_report", "profile_pipeline", "verdict", "DeviceProfile", "ProfileError",
           "load_all", "load_profile", "parse_profile", "profile_names"]
