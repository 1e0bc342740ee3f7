"""ONNX Runtime Mobile packaging of a bundle's variants (ONNX Runtime's own tools, no torch).

For each variant, `package_mobile` writes `ort/<variant>/<graph>.ort` (ORT format, fixed
optimisations for the CPU provider) and `ort/<variant>/required_operators.config`, the
operator list an ONNX Runtime minimal build (`--minimal_build --include_ops_by_config`)
is built from, and records in the manifest (`variants.<name>.ort`):

- each graph's `.ort` file (hashed like every bundle file) and that every one of them
  reproduced the variant's conformance vectors when packaged (`runtime conformance`
  checks them again);
- the operators by domain and opset, and their count;
- per graph (`variants.<name>.graphs.<graph>.mobile`), which nodes the NNAPI and CoreML
  (ML Program) providers would take: ONNX Runtime's usability checker on the graph after
  its basic optimisations, with the number of partitions, the operators that fall back
  to the CPU, and the checker's verdict (YES / MAYBE / NO).

The size of a minimal build is not recorded: it takes building ONNX Runtime from source
for the target, which this toolchain does not do.
"""
from __future__ import annotations

import contextlib
import io
import shutil
import tempfile
from pathlib import Path

import onnxruntime

import bundle as fmt

__all__ = ["package_mobile", "mobile_usability", "read_operator_config", "ORT_DIR"]

ORT_DIR = "ort"
CONFIG = "required_operators.config"


def read_operator_config(path: Path) -> dict[str, list[str]]:
    """`domain;opset;Op1,Op2` lines of a required-operators file -> {"domain;opset": [ops]}."""
    ops = {}
    for line in Path(path).read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        domain, opset, names = line.split(";", 2)
        ops[f"{domain};{opset}"] = sorted(n for n in names.split(",") if n)
    return ops


def _partitions(info, graph) -> dict:
    """The checker's figures, and each node it leaves to the CPU with the reason."""
    taken = {id(n) for group in info.supported_groups for n in group}
    cpu_nodes = [{"node": n.name, "op": n.op_type,
                  "why": (f"{n.op_type} is not in the provider's operator list (or not with these attributes)"
                          if not info.supported_ops_checker.is_op_supported(n)
                          else "an input without a static shape, or of a rank the provider does not take")}
                 for n in graph.node if id(n) not in taken]
    return {"nodes": int(info.num_nodes), "supported_nodes": int(info.num_supported_nodes),
            "partitions": int(info.num_partitions), "cpu_ops": sorted(info.unsupported_ops),
            "cpu_nodes": cpu_nodes, "suitability": info.suitability().name}


def mobile_usability(path: Path) -> dict:
    """What NNAPI and CoreML (ML Program) would take of one ONNX graph, per ONNX Runtime's
    usability checker after the basic optimisations the ORT converter also applies."""
    from onnxruntime.tools.mobile_helpers import usability_checker as uc
    from onnxruntime.tools.onnx_model_utils import ModelProtoWithShapeInfo, optimize_model

    with tempfile.TemporaryDirectory() as tmp:
        opt = Path(tmp) / Path(path).name
        optimize_model(Path(path), opt, use_external_initializers=True)
        model = ModelProtoWithShapeInfo(opt).model_with_shape_info
        return {"nnapi": _partitions(uc.check_nnapi_partitions(model, require_fixed_input_sizes=True), model.graph),
                "coreml_mlprogram": _partitions(uc.check_coreml_partitions(
                    model, True, "coreml_supported_mlprogram_ops.md"), model.graph)}


def _convert(sources: dict[str, Path], out_dir: Path) -> None:
    """The graphs (name -> ONNX path) as `<name>.ort` plus one operator config in out_dir."""
    from onnxruntime.tools.convert_onnx_models_to_ort import OptimizationStyle, convert_onnx_models_to_ort

    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "in", Path(tmp) / "out"
        src.mkdir()
        for name, path in sources.items():
            shutil.copyfile(path, src / f"{name}.onnx")
        with contextlib.redirect_stdout(io.StringIO()):  # it prints every step
            convert_onnx_models_to_ort(src, output_dir=dst, optimization_styles=[OptimizationStyle.Fixed])
        out_dir.mkdir(parents=True, exist_ok=True)
        for name in sources:
            shutil.copyfile(dst / f"{name}.ort", out_dir / f"{name}.ort")
        shutil.copyfile(dst / CONFIG, out_dir / CONFIG)


def package_mobile(root: str | Path, variants: list[str] | None = None, log=print) -> dict:
    """Write the `.ort` files, operator config and usability of each variant (default: all)
    into the bundle and its manifest; a `.ort` file that does not reproduce its variant's
    conformance vectors raises BundleError and nothing is recorded. Returns the manifest."""
    root = Path(root)
    manifest = fmt.read_manifest(root)
    fmt.verify(root, manifest)
    names = variants or list(manifest["variants"])
    for name in names:
        if name not in manifest["variants"]:
            raise fmt.BundleError(f"{root / fmt.MANIFEST}: variants.{name}: no such variant "
                                  f"(the bundle has {', '.join(manifest['variants'])})")
    for name in names:
        v = manifest["variants"][name]
        rel_dir = f"{ORT_DIR}/{name}"
        _convert({g: root / v["graphs"][g]["file"] for g in fmt.GRAPHS}, root / rel_dir)
        graphs = {}
        for g in fmt.GRAPHS:
            entry = {**v["graphs"][g], "file": f"{rel_dir}/{g}.ort"}
            checks = fmt.check_graph_vectors(root, g, manifest["graphs"][g], entry, variant=name)
            bad = [(output, a) for output, _, a in checks if not a.passed]
            if bad:
                raise fmt.BundleError(f"{root / entry['file']}: output {bad[0][0]} differs from the "
                                      f"conformance vectors ({bad[0][1].ratio:.2f} x tolerance)")
            graphs[g] = {"file": entry["file"], "conformance_ratio": max(a.ratio for _, _, a in checks)}
            v["graphs"][g]["mobile"] = mobile_usability(root / v["graphs"][g]["file"])
            m = v["graphs"][g]["mobile"]
            log(f"{name}/{g}: {g}.ort reproduces the vectors ({graphs[g]['conformance_ratio']:.2f} x tolerance); "
                f"NNAPI takes {m['nnapi']['supported_nodes']} of {m['nnapi']['nodes']} nodes in "
                f"{m['nnapi']['partitions']} partition(s) ({m['nnapi']['suitability']}), CoreML "
                f"{m['coreml_mlprogram']['supported_nodes']} in {m['coreml_mlprogram']['partitions']} "
                f"({m['coreml_mlprogram']['suitability']})")
            for ep in ("nnapi", "coreml_mlprogram"):
                for n in m[ep]["cpu_nodes"]:
                    log(f"  {name}/{g}: {ep} leaves {n['node']} ({n['op']}) to the CPU: {n['why']}")
        ops = read_operator_config(root / rel_dir / CONFIG)
        v["ort"] = {"graphs": graphs, "required_operators": f"{rel_dir}/{CONFIG}", "operators": ops,
                    "operator_count": sum(len(o) for o in ops.values()),
                    "optimization": "fixed, all optimisations for the CPU execution provider",
                    "onnxruntime": onnxruntime.__version__}
        log(f"{name}: {v['ort']['operator_count']} operators for a minimal build in {rel_dir}/{CONFIG}")
    return fmt.write_manifest(root, manifest)
